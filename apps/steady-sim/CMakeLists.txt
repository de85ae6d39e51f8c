find_package(CLI11 REQUIRED)

add_executable(steady-sim main.cpp)
target_link_libraries(steady-sim PRIVATE steady::sim steady_sim_video CLI11::CLI11 steady_warnings)
# Where the figures' script is: the installed copy first, then the source tree.
target_compile_definitions(steady-sim PRIVATE
  STEADY_SIM_PLOT_SCRIPT_SOURCE="${CMAKE_CURRENT_SOURCE_DIR}/plot_sim.py"
  STEADY_SIM_PLOT_SCRIPT_INSTALLED="${CMAKE_INSTALL_PREFIX}/${CMAKE_INSTALL_DATADIR}/steady/plot_sim.py")

install(TARGETS steady-sim RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS plot_sim.py DESTINATION ${CMAKE_INSTALL_DATADIR}/steady)
