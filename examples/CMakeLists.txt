# Numbered examples; each builds and runs in CI.
foreach(example 01_control_loop)
  add_executable(example_${example} ${example}.cpp)
  target_link_libraries(example_${example} PRIVATE steady::otg steady_warnings)
  # GCC 12 warns that the disengaged std::optional min_velocity of a stack-local
  # InputParameters<N> "may be used uninitialized" once update() is inlined (GCC bug 80635,
  # a false positive); until generator.hpp reads the optionals another way.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(example_${example} PRIVATE -Wno-maybe-uninitialized)
  endif()
  if(STEADY_BUILD_TESTS)
    add_test(NAME example.${example} COMMAND example_${example})
    set_tests_properties(example.${example} PROPERTIES LABELS example)
  endif()
endforeach()

# The README shows examples/01_control_loop.cpp verbatim; this keeps the two the same.
if(STEADY_BUILD_TESTS)
  add_test(NAME example.readme_in_sync
           COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md
                   -DEXAMPLE=${CMAKE_CURRENT_SOURCE_DIR}/01_control_loop.cpp
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_readme.cmake)
  set_tests_properties(example.readme_in_sync PROPERTIES LABELS example)
endif()
