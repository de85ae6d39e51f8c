add_subdirectory(steady-otg)
if(STEADY_BUILD_SIM AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/steady-sim/CMakeLists.txt)
  add_subdirectory(steady-sim)
endif()
