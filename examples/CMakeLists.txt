function(cgal_sweep_add_example name)
  cgal_sweep_add_executable(${name} ${ARGN})
endfunction()

# Detection: the command-line tool and the face-graph examples.
cgal_sweep_add_example(sweep_detect sweep_detect.cpp)
target_link_libraries(sweep_detect PRIVATE ${CMAKE_DL_LIBS})
if(CGAL_SWEEP_HAVE_GMSH)
  # CAD input through a module loaded on demand (see cad_import_plugin.cpp)
  add_library(cgal_sweep_cad MODULE cad_import_plugin.cpp)
  target_link_libraries(cgal_sweep_cad PRIVATE CGAL_sweep::CGAL_sweep CGAL_sweep::gmsh)
  add_dependencies(sweep_detect cgal_sweep_cad)
  target_compile_definitions(sweep_detect PRIVATE CGAL_SWEEP_CAD_MODULE="$<TARGET_FILE_NAME:cgal_sweep_cad>")
endif()
cgal_sweep_add_example(detect_from_triangle_mesh detect_from_triangle_mesh.cpp)
cgal_sweep_add_example(detect_assembly_from_meshes detect_assembly_from_meshes.cpp)
# Harmonic-coordinate cage morphing of a plate with holes.
cgal_sweep_add_example(morph_plate_with_holes morph_plate_with_holes.cpp)
# Surface and hexahedral meshes of the sweepable volumes.
cgal_sweep_add_example(sweep_mesh sweep_mesh.cpp)
if(CGAL_SWEEP_HAVE_GMSH)
  target_link_libraries(sweep_mesh PRIVATE CGAL_sweep::gmsh)
endif()
# A face graph meshed end to end with hexahedra.
cgal_sweep_add_example(mesh_face_graph mesh_face_graph.cpp)
