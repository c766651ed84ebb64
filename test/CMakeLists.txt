# One Boost.Test executable per feature; each suite is registered with ctest.
function(cgal_sweep_add_test name)
  cgal_sweep_add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE Boost::unit_test_framework)
  target_compile_definitions(${name} PRIVATE BOOST_TEST_DYN_LINK)
  add_test(NAME ${name} COMMAND ${name} --log_level=test_suite)
endfunction()

# B-rep, classification, chains and sweep detection.
cgal_sweep_add_test(test_detection test_detection.cpp)
# Readers, bad input, local defects and repairs of the triangulation.
cgal_sweep_add_test(test_io test_io.cpp)
if(CGAL_SWEEP_HAVE_GMSH)
  target_link_libraries(test_io PRIVATE CGAL_sweep::gmsh)
endif()
# Every CAD model of data/cad, from its CAD file (with gmsh) and its .msh: one table of expectations.
cgal_sweep_add_test(test_real_models test_real_models.cpp)
if(CGAL_SWEEP_HAVE_GMSH)
  target_link_libraries(test_real_models PRIVATE CGAL_sweep::gmsh)
endif()
# Assemblies: grouping and meshing order.
cgal_sweep_add_test(test_assembly test_assembly.cpp)
# Harmonic-coordinate cage morphing.
cgal_sweep_add_test(test_harmonic_cage test_harmonic_cage.cpp)
# Sweep verification and forging.
cgal_sweep_add_test(test_verification test_verification.cpp)
# One-to-one sweeping into hexahedra.
cgal_sweep_add_test(test_sweep_hexahedra test_sweep_hexahedra.cpp)
if(CGAL_SWEEP_HAVE_GMSH)
  target_link_libraries(test_sweep_hexahedra PRIVATE CGAL_sweep::gmsh)  # gmsh reads the hexahedra back
endif()

# libFuzzer target for the MSH reader (not in CI): cmake -DCGAL_SWEEP_BUILD_FUZZER=ON -DCMAKE_CXX_COMPILER=clang++
if(CGAL_SWEEP_BUILD_FUZZER)
  add_executable(fuzz_read_gmsh fuzz_read_gmsh.cpp)
  target_link_libraries(fuzz_read_gmsh PRIVATE CGAL_sweep::CGAL_sweep)
  target_compile_options(fuzz_read_gmsh PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_options(fuzz_read_gmsh PRIVATE -fsanitize=fuzzer,address,undefined)
endif()

# find_package(CGAL_sweep) from a downstream project, against the installed package.
add_test(NAME consumer_find_package
         COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer -DMODEL=${CGAL_SWEEP_DATA_DIR}/geo/box_blind_hole.msh
                 -DCAD=${CGAL_SWEEP_DATA_DIR}/cad/meshkit/brick.stp
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)

# The main example's command line: JSON, groups, verification, exit codes, CAD input.
if(TARGET sweep_detect)
  add_test(NAME sweep_detect_cli
           COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:sweep_detect> -DDATA=${CGAL_SWEEP_DATA_DIR}
                   -DHAVE_GMSH=${CGAL_SWEEP_HAVE_GMSH} -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/run_cli.cmake)
endif()
# Surface meshes: intervals, curve meshes, linking / source / target meshes, writers.
cgal_sweep_add_test(test_meshing_surfaces test_meshing_surfaces.cpp)
