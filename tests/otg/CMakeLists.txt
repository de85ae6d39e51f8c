# Tests of steady::otg (GoogleTest, run by ctest).
#
#   ctest --test-dir build -L otg            every OTG test
#   ctest --test-dir build -L property       the seeded random property tests only
#
# Property-test count: `--count N` on steady_otg_test_property or STEADY_PROPERTY_COUNT=N
# (total trajectories over all property tests; see test_property.cpp for the campaign).

find_package(GTest REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
include(GoogleTest)

# The independent checker, shared by the tests and steady_otg_check.
add_library(steady_otg_checker STATIC checker.cpp)
target_include_directories(steady_otg_checker PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(steady_otg_checker
  PUBLIC steady::otg nlohmann_json::nlohmann_json
  PRIVATE steady_warnings)

# steady_otg_check CASES RESULTS: the fallback of the oracle check without ../shared.
add_executable(steady_otg_check check_main.cpp)
target_link_libraries(steady_otg_check PRIVATE steady_otg_checker steady_warnings)

# One GoogleTest program per test file.
function(steady_otg_test name)
  cmake_parse_arguments(ARG "OWN_MAIN" "TIMEOUT" "LABELS" ${ARGN})
  add_executable(steady_otg_${name} ${name}.cpp)
  if(ARG_OWN_MAIN)
    target_link_libraries(steady_otg_${name} PRIVATE GTest::gtest)
  else()
    target_link_libraries(steady_otg_${name} PRIVATE GTest::gtest_main)
  endif()
  target_link_libraries(steady_otg_${name} PRIVATE steady_otg_checker Threads::Threads
                        steady_warnings)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  gtest_discover_tests(steady_otg_${name}
    TEST_PREFIX "otg."
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "otg;${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
endfunction()

steady_otg_test(test_checker)
steady_otg_test(test_profile)
steady_otg_test(test_result)
steady_otg_test(test_feasible_durations)
steady_otg_test(test_problem)
steady_otg_test(test_position_solver)
steady_otg_test(test_polynomial)
target_include_directories(steady_otg_test_polynomial PRIVATE ${PROJECT_SOURCE_DIR}/src/otg)
steady_otg_test(test_velocity_solver)
target_include_directories(steady_otg_test_velocity_solver PRIVATE ${PROJECT_SOURCE_DIR}/src/otg)
steady_otg_test(test_brake)
target_include_directories(steady_otg_test_brake PRIVATE ${PROJECT_SOURCE_DIR}/src/otg)
steady_otg_test(test_calculator)
steady_otg_test(test_direct_paths)
target_include_directories(steady_otg_test_direct_paths PRIVATE ${PROJECT_SOURCE_DIR}/src/otg)
steady_otg_test(test_exactness)
target_include_directories(steady_otg_test_exactness PRIVATE ${PROJECT_SOURCE_DIR}/src/otg)
steady_otg_test(test_second_order LABELS property)
steady_otg_test(test_first_order LABELS property)
steady_otg_test(test_zero_limits)
steady_otg_test(test_generator)
steady_otg_test(test_synchronization TIMEOUT 300 LABELS property)
target_include_directories(steady_otg_test_synchronization PRIVATE ${PROJECT_SOURCE_DIR}/src/otg)
steady_otg_test(test_offline)
steady_otg_test(test_queries)
# The optional Eigen header (include/steady/otg/eigen.hpp), where Eigen is installed.
find_package(Eigen3 3.3 QUIET NO_MODULE)
if(Eigen3_FOUND)
  steady_otg_test(test_eigen)
  target_link_libraries(steady_otg_test_eigen PRIVATE Eigen3::Eigen steady_allocation_counter)
endif()
steady_otg_test(test_allocation)
target_link_libraries(steady_otg_test_allocation PRIVATE steady_allocation_counter)
steady_otg_test(test_property OWN_MAIN TIMEOUT 900 LABELS property)
steady_otg_test(test_position_limits OWN_MAIN TIMEOUT 900 LABELS property)
target_compile_definitions(steady_otg_test_property PRIVATE
  STEADY_OTG_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
