add_library(steady_control
  events.cpp
  signals.cpp
  submodule.cpp
  supervisor.cpp
  reachable.cpp
  tracking.cpp
  controllers/distance_control.cpp
  controllers/force_control.cpp
  controllers/otg_submodule.cpp
  controllers/visual_servo.cpp
  detectors/amplitude.cpp
  detectors/combinators.cpp
  detectors/detector.cpp
  detectors/frequency.cpp
  detectors/malfunction.cpp
  detectors/predicate.cpp
  detectors/saturation.cpp
  detectors/sensor_range.cpp
  detectors/switching_rate.cpp
  detectors/workspace.cpp)
add_library(steady::control ALIAS steady_control)
set_target_properties(steady_control PROPERTIES EXPORT_NAME control OUTPUT_NAME steady_control
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(steady_control PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(steady_control PUBLIC cxx_std_20)
target_link_libraries(steady_control PUBLIC steady::otg PRIVATE $<BUILD_INTERFACE:steady_warnings>)
