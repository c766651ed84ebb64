function(cgal_sweep_add_benchmark name)
  cgal_sweep_add_executable(${name} ${ARGN})
endfunction()

cgal_sweep_add_benchmark(bench_detection bench_detection.cpp)
cgal_sweep_add_benchmark(bench_harmonic_cage bench_harmonic_cage.cpp)
cgal_sweep_add_benchmark(bench_verification bench_verification.cpp)
cgal_sweep_add_benchmark(bench_assembly bench_assembly.cpp)
# Surface meshing: quality against gmsh's all-quad meshes, interval assignment, all-quad paving.
cgal_sweep_add_benchmark(bench_surface_mesh bench_surface_mesh.cpp)
# End-to-end hexahedral meshing (sweep_mesh) against gmsh's extrusion, growth, placement methods.
if(TARGET sweep_mesh)
  cgal_sweep_add_benchmark(bench_sweep_mesh bench_sweep_mesh.cpp)
  target_compile_definitions(bench_sweep_mesh PRIVATE CGAL_SWEEP_SWEEP_MESH_EXE="$<TARGET_FILE:sweep_mesh>"
                             CGAL_SWEEP_BENCH_MODELS="${CMAKE_CURRENT_SOURCE_DIR}/models")
  add_dependencies(bench_sweep_mesh sweep_mesh)
endif()
# Multisweep: the cost of imprinting against the sweep of the same many-to-many volume.
cgal_sweep_add_benchmark(bench_multisweep bench_multisweep.cpp)
target_compile_definitions(bench_multisweep PRIVATE CGAL_SWEEP_BENCH_MODELS="${CMAKE_CURRENT_SOURCE_DIR}/models")
