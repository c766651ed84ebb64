// detect_from_triangle_mesh [MESH.off|.ply|.obj] [SHARP_ANGLE_DEG]
// The CGAL route: a plain triangle mesh, segmented into surfaces at its sharp edges, then swept.
#include <CGAL_sweep/build_faceted_brep.h>
#include <CGAL_sweep/detect_sweep.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace SW = CGAL::Sweep;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : CGAL_SWEEP_DATA_DIR "/mesh/box_blind_hole.off";
  const double sharp_angle = argc > 2 ? std::atof(argv[2]) : 60.0;
  Mesh mesh;
  if(!PMP::IO::read_polygon_mesh(file, mesh) || is_empty(mesh)) {
    std::cerr << "error: cannot read a polygon mesh from " << file << "\n";
    return 1;
  }
  // surfaces = patches bounded by edges sharper than sharp_angle (patch ids start at 1)
  auto is_sharp = mesh.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  auto patch = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch", 0).first;
  std::size_t n = PMP::sharp_edges_segmentation(mesh, sharp_angle, is_sharp, patch);
  std::cout << file << ": " << num_faces(mesh) << " faces, " << n << " surfaces\n";
  try {
    SW::Faceted_brep brep = SW::build_faceted_brep(mesh, patch);
    SW::Detection_result r = SW::detect_sweeps(brep);
    for(const SW::Volume_detection& v : r.volumes) std::cout << v.sweep << "\n";
  } catch(const SW::Input_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
