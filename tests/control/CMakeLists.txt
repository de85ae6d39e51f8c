# Tests of steady::control (GoogleTest, run by ctest).
#
#   ctest --test-dir build -L control          every control test
#   STEADY_FAULT_COUNT=100000 ./steady_control_test_fault_injection   a longer campaign
#
# One program per source file of src/control, plus the plant, the scenarios, the
# randomized fault injection and the allocation count.

find_package(GTest REQUIRED)
include(GoogleTest)

# The synthetic plant of the scenario tests.
add_library(steady_control_plant STATIC plant.cpp)
target_include_directories(steady_control_plant PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(steady_control_plant PUBLIC steady::control
                      PRIVATE $<BUILD_INTERFACE:steady_warnings>)

function(steady_control_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "LABELS" ${ARGN})
  add_executable(steady_control_${name} ${name}.cpp)
  target_link_libraries(steady_control_${name} PRIVATE steady_control_plant GTest::gtest_main
                        $<BUILD_INTERFACE:steady_warnings>)
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  gtest_discover_tests(steady_control_${name}
    TEST_PREFIX "control."
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "control;${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
endfunction()

# Building blocks (header-only parts are tested where they are used most).
steady_control_test(test_signals)
steady_control_test(test_submodule)
steady_control_test(test_tracking)
steady_control_test(test_events)
# Submodules.
steady_control_test(test_force_control)
steady_control_test(test_distance_control)
steady_control_test(test_visual_servo)
steady_control_test(test_otg_submodule)
# Detectors.
steady_control_test(test_detector)
steady_control_test(test_amplitude)
steady_control_test(test_combinators)
steady_control_test(test_frequency)
steady_control_test(test_malfunction)
steady_control_test(test_predicate)
steady_control_test(test_saturation)
steady_control_test(test_sensor_range)
steady_control_test(test_switching_rate)
steady_control_test(test_workspace)
# The supervisor and the system.
steady_control_test(test_supervisor)
steady_control_test(test_guard LABELS property)
steady_control_test(test_plant)
steady_control_test(test_scenarios)
steady_control_test(test_fault_injection TIMEOUT 300 LABELS property)
steady_control_test(test_allocation)
target_link_libraries(steady_control_test_allocation PRIVATE steady_allocation_counter)
steady_control_test(test_docs)
