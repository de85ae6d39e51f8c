# cmake -DREADME=README.md -DEXAMPLE=examples/01_control_loop.cpp [-DFENCE=python] -P check_readme.cmake
# Fails unless the README's ```cpp (or ```FENCE) block that starts with the example's first line
# is the example file, byte for byte.
if(NOT DEFINED FENCE)
  set(FENCE cpp)
endif()
file(READ ${README} readme)
file(READ ${EXAMPLE} example)
string(FIND "${readme}" "```${FENCE}\n${example}```" at)
if(at EQUAL -1)
  message(FATAL_ERROR "README.md does not show ${EXAMPLE} verbatim in a ```${FENCE} block")
endif()
