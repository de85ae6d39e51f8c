find_package(benchmark REQUIRED)

add_executable(bench_otg bench_otg.cpp)
target_link_libraries(bench_otg PRIVATE steady::otg benchmark::benchmark steady_warnings)
# The problems of a batch file (STEADY_BENCH_FILE), read with the CLI's parser.
if(TARGET steady_otg_json)
  target_link_libraries(bench_otg PRIVATE steady_otg_json)
  target_compile_definitions(bench_otg PRIVATE STEADY_BENCH_WITH_JSON)
endif()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench_control.cpp AND TARGET steady_control)
  add_executable(bench_control bench_control.cpp)
  target_link_libraries(bench_control PRIVATE steady::control benchmark::benchmark steady_warnings)
endif()

# real_roots alone, on calls recorded from the position solver (an internal header of steady_otg).
add_executable(bench_polynomial bench_polynomial.cpp)
target_include_directories(bench_polynomial PRIVATE ${PROJECT_SOURCE_DIR}/src/otg)
target_link_libraries(bench_polynomial PRIVATE steady::otg benchmark::benchmark steady_warnings)
