# A project outside steady that uses its installed package: find_package(steady) => steady::otg.
cmake_minimum_required(VERSION 3.25)
project(steady_consumer LANGUAGES CXX)

find_package(steady 0.1 REQUIRED COMPONENTS otg)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE steady::otg)
if(TARGET steady::control)
  message(STATUS "steady::control is exported too")
endif()
