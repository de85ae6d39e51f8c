# A project outside steady that uses its installed package: find_package(steady) => steady::otg.
cmake_minimum_required(VERSION 3.25)
project(steady_consumer LANGUAGES CXX)

find_package(steady 0.1 REQUIRED COMPONENTS otg)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE steady::otg)
# The control layer, when the installed steady has it: its umbrella header compiles and links.
if(TARGET steady::control)
  add_executable(consumer_control control.cpp)
  target_link_libraries(consumer_control PRIVATE steady::control)
endif()
