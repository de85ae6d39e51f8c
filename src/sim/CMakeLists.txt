# steady::sim: the MuJoCo arm, its sensors and faults, the controller-side model, the joint
# controllers, scenario files and logs. Needs libmujoco-dev (and libqhull-dev for its CMake
# package), libeigen3-dev, libyaml-cpp-dev and liborocos-kdl-dev.
if(NOT STEADY_BUILD_SIM)
  return()
endif()

find_package(mujoco REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(orocos_kdl REQUIRED)

add_library(steady_sim
  arm_description.cpp
  arm_dynamics.cpp
  cartesian.cpp
  cartesian_to_joint.cpp
  chain_kinematics.cpp
  contact_screen.cpp
  faults.cpp
  joint_controller.cpp
  log.cpp
  mujoco_arm.cpp
  newton_euler.cpp
  scenario.cpp
  sensor_channels.cpp
  sensors.cpp
  simulation.cpp
  takeover_limits.cpp)
add_library(steady::sim ALIAS steady_sim)
set_target_properties(steady_sim PROPERTIES EXPORT_NAME sim OUTPUT_NAME steady_sim
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(steady_sim PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(steady_sim SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_compile_features(steady_sim PUBLIC cxx_std_20)
target_link_libraries(steady_sim
  PUBLIC steady::control steady::otg mujoco::mujoco Eigen3::Eigen yaml-cpp
  PRIVATE ${orocos_kdl_LIBRARIES} $<BUILD_INTERFACE:steady_warnings>)

# The view of the arm (steady-sim run --video, its tests): MuJoCo's renderer in an off-screen
# OSMesa context (libosmesa6-dev), frames piped into ffmpeg. Not part of the installed
# library, so that steady::sim users need no OpenGL.
# libOSMesa is opened at run time (dlopen, video.cpp) by the first renderer: linked, it
# loads LLVM into every steady-sim process, rendering or not (about 40 ms of CPU each).
find_path(STEADY_OSMESA_INCLUDE_DIR GL/osmesa.h REQUIRED)
find_library(STEADY_OSMESA_LIBRARY OSMesa REQUIRED)  # checked at configure, not linked
add_library(steady_sim_video STATIC video.cpp)
target_include_directories(steady_sim_video SYSTEM PRIVATE ${STEADY_OSMESA_INCLUDE_DIR})
target_link_libraries(steady_sim_video PUBLIC steady_sim ${CMAKE_DL_LIBS}
                      PRIVATE $<BUILD_INTERFACE:steady_warnings>)
