# Tests of steady::sim (GoogleTest, run by ctest).
#
#   ctest --test-dir build -L sim            every simulation test
#   ctest --test-dir build -L integration    the paper scenarios and the determinism test
#
# One program per source file of src/sim; test_simulation runs the paper's two experiments
# end to end (supervisor on and off) and checks determinism.

find_package(GTest REQUIRED)
include(GoogleTest)

function(steady_sim_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "LABELS" ${ARGN})
  add_executable(steady_sim_${name} ${name}.cpp)
  target_link_libraries(steady_sim_${name} PRIVATE steady::sim GTest::gtest_main
                        $<BUILD_INTERFACE:steady_warnings>)
  # The models and scenarios of the source tree.
  target_compile_definitions(steady_sim_${name} PRIVATE
    STEADY_SIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  gtest_discover_tests(steady_sim_${name}
    TEST_PREFIX "sim."
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "sim;${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT})
endfunction()

steady_sim_test(test_arm_description)
steady_sim_test(test_arm_dynamics)
steady_sim_test(test_cartesian)
steady_sim_test(test_cartesian_to_joint)
steady_sim_test(test_contact_screen)
steady_sim_test(test_faults)
steady_sim_test(test_joint_controller)
steady_sim_test(test_log)
steady_sim_test(test_mujoco_arm)
steady_sim_test(test_scenario)
steady_sim_test(test_sensor_channels)
steady_sim_test(test_sensors)
steady_sim_test(test_takeover_limits)
steady_sim_test(test_simulation TIMEOUT 300 LABELS integration)
steady_sim_test(test_video)
target_link_libraries(steady_sim_test_video PRIVATE steady_sim_video)
