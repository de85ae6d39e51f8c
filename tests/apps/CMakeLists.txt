# Tests of the steady-otg CLI's library part (the batch contract).
foreach(name json_io batch)
  add_executable(steady_otg_${name}_test ${name}_test.cpp)
  target_link_libraries(steady_otg_${name}_test PRIVATE steady_otg_json GTest::gtest_main
                        steady_warnings)
  gtest_discover_tests(steady_otg_${name}_test PROPERTIES LABELS cli)
endforeach()

# The executable end to end: one result line per input line, malformed lines included.
add_test(NAME steady_otg_cli.batch_lines
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/batch_lines.sh $<TARGET_FILE:steady-otg>)
set_tests_properties(steady_otg_cli.batch_lines PROPERTIES LABELS cli)
