# cmake -DREADME=README.md -DEXAMPLE=examples/01_control_loop.cpp -P check_readme.cmake
# Fails unless the README's ```cpp block that starts with the example's first line is the
# example file, byte for byte.
file(READ ${README} readme)
file(READ ${EXAMPLE} example)
string(FIND "${readme}" "```cpp\n${example}```" at)
if(at EQUAL -1)
  message(FATAL_ERROR "README.md does not show ${EXAMPLE} verbatim in a ```cpp block")
endif()
