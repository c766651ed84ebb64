# A downstream project: finds the installed CGAL_sweep and builds against it, with the integer
# program (GLPK) and CAD import (gmsh) when the package was built with them.
cmake_minimum_required(VERSION 3.16)
project(CGAL_sweep_consumer CXX)
find_package(CGAL_sweep REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE CGAL_sweep::CGAL_sweep)
if(CGAL_sweep_HAVE_GLPK)
  target_compile_definitions(consumer PRIVATE CONSUMER_EXPECTS_GLPK)
endif()
if(TARGET CGAL_sweep::gmsh)
  target_link_libraries(consumer PRIVATE CGAL_sweep::gmsh)
endif()
