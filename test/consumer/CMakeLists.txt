# A downstream project: finds the installed CGAL_sweep and builds against it.
cmake_minimum_required(VERSION 3.16)
project(CGAL_sweep_consumer CXX)
find_package(CGAL_sweep REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE CGAL_sweep::CGAL_sweep)
