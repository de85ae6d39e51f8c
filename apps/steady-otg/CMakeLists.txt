find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)

# The JSON <-> generator conversion of the batch contract (design.md), shared by the CLI, its
# tests and the fuzz target.
add_library(steady_otg_json STATIC json_io.cpp batch.cpp)
target_include_directories(steady_otg_json PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(steady_otg_json PUBLIC steady::otg nlohmann_json::nlohmann_json
                      PRIVATE steady_warnings)

add_executable(steady-otg main.cpp commands.cpp)
target_link_libraries(steady-otg PRIVATE steady_otg_json CLI11::CLI11 steady_warnings)
# Where `plan --plot` finds its script: the installed copy first, then the source tree.
target_compile_definitions(steady-otg PRIVATE
  STEADY_PLOT_SCRIPT_SOURCE="${CMAKE_CURRENT_SOURCE_DIR}/plot_plan.py"
  STEADY_PLOT_SCRIPT_INSTALLED="${CMAKE_INSTALL_DATADIR}/steady/plot_plan.py")

install(TARGETS steady-otg RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(PROGRAMS plot_plan.py DESTINATION ${CMAKE_INSTALL_DATADIR}/steady)
