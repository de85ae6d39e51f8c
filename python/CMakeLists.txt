# The Python package `steady` (pybind11 from Debian: pybind11-dev, python3-pybind11), for the
# interpreter Python3_EXECUTABLE (default /usr/bin/python3). The extension steady._steady holds
# the three layers as steady._steady.{otg,control,sim}; python/steady/ re-exports them as
# steady.otg, steady.control and steady.sim, with type stubs (*.pyi).
#
# In the build tree, PYTHONPATH=<build>/python imports it; `cmake --install` puts it in
# <prefix>/${STEADY_PYTHON_INSTALL_DIR}/steady. setup.py (pip install .) builds the same target.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 2.10 CONFIG REQUIRED)

# Debian's interpreter looks in /usr/local/lib/python3.X/dist-packages: with CMake's default
# prefix (/usr/local) the installed package imports without PYTHONPATH.
set(STEADY_PYTHON_INSTALL_DIR
    "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages" CACHE PATH
    "Where cmake --install puts the package steady, relative to the prefix")
# setup.py asks for the extension in its own folder.
set(STEADY_PYTHON_OUTPUT_DIR "${CMAKE_CURRENT_BINARY_DIR}/steady" CACHE PATH
    "Folder the extension module is written to")

set(steady_python_sources src/module.cpp src/otg.cpp src/control.cpp)
if(TARGET steady_sim)
  list(APPEND steady_python_sources src/sim.cpp)
endif()
# NO_EXTRAS: no link-time optimization (minutes of linking on a small machine).
pybind11_add_module(steady_python MODULE NO_EXTRAS ${steady_python_sources})
set_target_properties(steady_python PROPERTIES OUTPUT_NAME _steady
                      LIBRARY_OUTPUT_DIRECTORY ${STEADY_PYTHON_OUTPUT_DIR})
target_link_libraries(steady_python PRIVATE steady::otg steady::control steady_warnings)
if(TARGET steady_sim)
  target_link_libraries(steady_python PRIVATE steady::sim)
  target_compile_definitions(steady_python PRIVATE STEADY_PYTHON_SIM=1
    STEADY_PLOT_SIM_SOURCE="${PROJECT_SOURCE_DIR}/apps/steady-sim/plot_sim.py")
endif()
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  # The same false positive as in examples/ (GCC bug 80635) on the optionals of the input.
  target_compile_options(steady_python PRIVATE -Wno-maybe-uninitialized)
endif()

# The pure-Python part next to the extension, so that PYTHONPATH=<build>/python works.
file(GLOB steady_python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/steady/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/steady/*.pyi ${CMAKE_CURRENT_SOURCE_DIR}/steady/py.typed)
if(TARGET steady_sim)
  # steady.sim draws the figures with it (figures=True).
  list(APPEND steady_python_files ${PROJECT_SOURCE_DIR}/apps/steady-sim/plot_sim.py)
endif()
set(steady_python_copies)
foreach(file IN LISTS steady_python_files)
  get_filename_component(name ${file} NAME)
  add_custom_command(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/steady/${name}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${file}
                             ${CMAKE_CURRENT_BINARY_DIR}/steady/${name}
                     DEPENDS ${file})
  list(APPEND steady_python_copies ${CMAKE_CURRENT_BINARY_DIR}/steady/${name})
endforeach()
add_custom_target(steady_python_files ALL DEPENDS ${steady_python_copies})
add_dependencies(steady_python steady_python_files)

install(TARGETS steady_python LIBRARY DESTINATION ${STEADY_PYTHON_INSTALL_DIR}/steady)
install(FILES ${steady_python_files} DESTINATION ${STEADY_PYTHON_INSTALL_DIR}/steady)

# Tests (pytest, Debian python3-pytest) and the Python examples, with the build tree's package.
if(STEADY_BUILD_TESTS)
  set(steady_python_env "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}" "MPLBACKEND=Agg"
      "STEADY_OTG=$<TARGET_FILE:steady-otg>" "STEADY_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
      "STEADY_SHARED_DIR=${STEADY_SHARED_DIR}")
  if(TARGET steady-sim)
    list(APPEND steady_python_env "STEADY_SIM=$<TARGET_FILE:steady-sim>")
  endif()
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${PROJECT_SOURCE_DIR}/tests/python
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python.pytest PROPERTIES LABELS python ENVIRONMENT "${steady_python_env}")
  file(GLOB steady_python_examples CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/python/*.py)
  foreach(example IN LISTS steady_python_examples)
    get_filename_component(name ${example} NAME_WE)
    if(name MATCHES "sim" AND NOT TARGET steady_sim)
      continue()
    endif()
    add_test(NAME python.example.${name}
             COMMAND ${Python3_EXECUTABLE} ${example} --out ${CMAKE_CURRENT_BINARY_DIR}/examples
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
    # 77: skipped (no matplotlib, or no MuJoCo layer).
    set_tests_properties(python.example.${name} PROPERTIES LABELS "python;example"
                         ENVIRONMENT "${steady_python_env}" SKIP_RETURN_CODE 77)
  endforeach()
endif()

# The README shows examples/python/control_loop.py verbatim.
if(STEADY_BUILD_TESTS)
  add_test(NAME python.readme_in_sync
           COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                   -DEXAMPLE=${PROJECT_SOURCE_DIR}/examples/python/control_loop.py -DFENCE=python
                   -P ${PROJECT_SOURCE_DIR}/examples/check_readme.cmake)
  set_tests_properties(python.readme_in_sync PROPERTIES LABELS "python;example")
endif()
