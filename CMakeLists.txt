cmake_minimum_required(VERSION 3.16)
project(CGAL_sweep VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CGAL_SWEEP_WITH_GMSH "Read STEP/BREP/IGES/.geo through gmsh's C++ API" ON)
option(CGAL_SWEEP_BUILD_EXAMPLES "Build the example programs" ON)
option(CGAL_SWEEP_BUILD_BENCHMARKS "Build the benchmark programs" ON)
option(CGAL_SWEEP_BUILD_FUZZER "Build the libFuzzer target for the MSH reader (clang only)" OFF)

# CGAL declares BUILD_TESTING OFF: CTest must come first (see shared/docs/NOTES.md).
include(CTest)
find_package(CGAL REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
find_package(Threads REQUIRED)
# GLPK (optional): the integer programs of sweep verification and interval assignment.
find_package(GLPK)
set(CGAL_SWEEP_HAVE_GLPK OFF)
if(GLPK_FOUND)
  include(CGAL_GLPK_support)
  set(CGAL_SWEEP_HAVE_GLPK ON)
endif()
if(BUILD_TESTING)
  find_package(Boost 1.70 REQUIRED COMPONENTS unit_test_framework)
endif()

# The library: header only.
add_library(CGAL_sweep INTERFACE)
add_library(CGAL_sweep::CGAL_sweep ALIAS CGAL_sweep)
target_include_directories(CGAL_sweep INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(CGAL_sweep INTERFACE cxx_std_17)
target_link_libraries(CGAL_sweep INTERFACE CGAL::CGAL CGAL::Eigen3_support Threads::Threads)
if(CGAL_SWEEP_HAVE_GLPK)
  target_link_libraries(CGAL_sweep INTERFACE CGAL::GLPK_support)
endif()

# Optional gmsh C++ API (no CMake config in Debian: find the header and the library).
set(CGAL_SWEEP_HAVE_GMSH OFF)
if(CGAL_SWEEP_WITH_GMSH)
  find_path(GMSH_INCLUDE_DIR gmsh.h)
  find_library(GMSH_LIBRARY gmsh)
  if(GMSH_INCLUDE_DIR AND GMSH_LIBRARY)
    set(CGAL_SWEEP_HAVE_GMSH ON)
    add_library(CGAL_sweep_gmsh INTERFACE)
    add_library(CGAL_sweep::gmsh ALIAS CGAL_sweep_gmsh)
    set_target_properties(CGAL_sweep_gmsh PROPERTIES EXPORT_NAME gmsh)
    target_include_directories(CGAL_sweep_gmsh INTERFACE ${GMSH_INCLUDE_DIR})
    target_link_libraries(CGAL_sweep_gmsh INTERFACE ${GMSH_LIBRARY})
    target_compile_definitions(CGAL_sweep_gmsh INTERFACE CGAL_SWEEP_USE_GMSH)
  else()
    message(WARNING "gmsh.h / libgmsh not found: STEP/BREP/IGES/.geo input disabled")
  endif()
endif()
find_program(GMSH_EXECUTABLE gmsh)

set(CGAL_SWEEP_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# An executable of this project (example, test or benchmark): the library (with Eigen, and GLPK
# when found) and the shipped data folder.
function(cgal_sweep_add_executable name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE CGAL_sweep::CGAL_sweep)
  target_compile_definitions(${name} PRIVATE CGAL_SWEEP_DATA_DIR="${CGAL_SWEEP_DATA_DIR}")
endfunction()

if(CGAL_SWEEP_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(BUILD_TESTING)
  add_subdirectory(test)
endif()
if(CGAL_SWEEP_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()

# Install and export so that a downstream find_package(CGAL_sweep) works.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/CGAL_sweep DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS CGAL_sweep EXPORT CGAL_sweepTargets)
if(CGAL_SWEEP_HAVE_GMSH)
  install(TARGETS CGAL_sweep_gmsh EXPORT CGAL_sweepTargets)
endif()
install(EXPORT CGAL_sweepTargets NAMESPACE CGAL_sweep::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_sweep)
configure_package_config_file(cmake/CGAL_sweepConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/CGAL_sweepConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_sweep)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/CGAL_sweepConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/CGAL_sweepConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/CGAL_sweepConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_sweep)
