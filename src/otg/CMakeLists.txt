add_library(steady_otg
  brake.cpp
  calculator.cpp
  exactness.cpp
  extremal_profiles.cpp
  feasible_durations.cpp
  first_order.cpp
  lower_order.cpp
  polynomial.cpp
  position_limits.cpp
  position_step1.cpp
  position_step2.cpp
  problem.cpp
  profile.cpp
  queries.cpp
  result.cpp
  second_order.cpp
  steps.cpp
  synchronization.cpp
  velocity_solver.cpp
  zero_limits.cpp)
add_library(steady::otg ALIAS steady_otg)
set_target_properties(steady_otg PROPERTIES EXPORT_NAME otg OUTPUT_NAME steady_otg
                      POSITION_INDEPENDENT_CODE ON)
target_include_directories(steady_otg PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(steady_otg PUBLIC cxx_std_20)
target_link_libraries(steady_otg PRIVATE $<BUILD_INTERFACE:steady_warnings>)
# errno is never read: sqrt compiles to the instruction alone, without a branch to the
# library call that would set errno for a negative argument (results are unchanged).
target_compile_options(steady_otg PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-fno-math-errno>)
