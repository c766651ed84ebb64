// mesh_face_graph [MESH.off|.ply|.obj] [SHARP_ANGLE_DEG] [OUT.vtu]
// A plain triangle mesh meshed end to end with hexahedra: surfaces from its sharp edges, sweep
// detection, sliver caps joined into composite surfaces, interval assignment and surface meshes,
// one-to-one sweeping and multisweep, a VTU file for ParaView.
#include <CGAL_sweep/IO/write_vtu.h>
#include <CGAL_sweep/build_faceted_brep.h>
#include <CGAL_sweep/composite_sliver_caps.h>
#include <CGAL_sweep/detect_assembly.h>
#include <CGAL_sweep/mesh_surfaces.h>
#include <CGAL_sweep/multisweep_hexahedra.h>
#include <CGAL_sweep/sweep_hexahedra.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace SW = CGAL::Sweep;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : CGAL_SWEEP_DATA_DIR "/mesh/box_through_hole.off";
  const double sharp_angle = argc > 2 ? std::atof(argv[2]) : 60.0;
  const std::string out = argc > 3 ? argv[3] : "mesh_face_graph.vtu";
  Mesh mesh;
  if(!PMP::IO::read_polygon_mesh(file, mesh) || is_empty(mesh)) {
    std::cerr << "error: cannot read a polygon mesh from " << file << "\n";
    return 1;
  }
  auto is_sharp = mesh.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  auto patch = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch", 0).first;
  PMP::sharp_edges_segmentation(mesh, sharp_angle, is_sharp, patch);
  try {
    SW::Faceted_brep brep = SW::build_faceted_brep(mesh, patch);
    SW::Assembly_detection detection = SW::detect_assembly(brep);
    // caps split off as slivers become one surface with their neighbour (brep and detection are
    // replaced; the model as built is in caps.original)
    const SW::Composite_caps caps = SW::composite_sliver_caps(brep, detection);
    SW::Surface_meshing m = SW::mesh_surfaces(brep, detection);
    SW::Sweep_hexahedra_result r = SW::sweep_hexahedra(brep, detection, m.mesh);
    SW::multisweep_hexahedra(m.imprinted, m.mesh, r);  // many-to-one and many-to-many volumes
    SW::restore_composite_surfaces(caps, m.mesh);       // quads back on the surfaces as built
    for(const SW::Volume_hexahedra& v : r.volumes)
      std::cout << "volume " << v.volume << ": " << v.status << ", " << v.hexahedra << " hexahedra, min scaled Jacobian "
                << v.min_scaled_jacobian() << (v.reason.empty() ? "" : " (" + v.reason + ")") << "\n";
    SW::write_histogram(std::cout, r.quality);
    SW::write_vtu(out, m.mesh);
    std::cout << "written " << out << "\n";
  } catch(const SW::Input_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
