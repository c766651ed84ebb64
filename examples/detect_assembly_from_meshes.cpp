// detect_assembly_from_meshes
// The CGAL route for assemblies: one closed Surface_mesh per volume, faces tagged with surface
// ids; equal ids in two meshes are a shared surface. Here: a slab carrying two blocks (the slab's
// top is split into the two contact faces; the blocks share their contact face), grouped and
// ordered for conformal sweeping.
#include <CGAL_sweep/build_faceted_brep.h>
#include <CGAL_sweep/detect_assembly.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Property_map<Mesh::Face_index, int> Id_map;
namespace SW = CGAL::Sweep;

// a box [x0,x1]x[y0,y1]x[z0,z1] with surface ids {bottom, top, -y, +y, -x, +x}; when `top2` is
// not 0, the top is split at x = xs into two faces (ids top and top2)
static Mesh box(double x0, double x1, double y0, double y1, double z0, double z1, const int id[6], Id_map& ids,
                double xs = 0, int top2 = 0)
{
  Mesh m;
  ids = m.add_property_map<Mesh::Face_index, int>("f:surface", 0).first;
  std::vector<Mesh::Vertex_index> v;
  for(double z : {z0, z1})
    for(double y : {y0, y1})
      for(double x : {x0, x1}) v.push_back(m.add_vertex(Point(x, y, z)));
  if(top2 != 0) {
    v.push_back(m.add_vertex(Point(xs, y0, z1)));  // 8, 9: the split of the top
    v.push_back(m.add_vertex(Point(xs, y1, z1)));
  }
  auto face = [&](std::vector<int> c, int surface) {
    std::vector<Mesh::Vertex_index> f;
    for(int i : c) f.push_back(v[std::size_t(i)]);
    ids[m.add_face(f)] = surface;
  };
  face({0, 2, 3, 1}, id[0]);  // bottom, outward -z (0..3 bottom: x0y0, x1y0, x0y1, x1y1; 4..7 top)
  face({0, 4, 6, 2}, id[4]);  // -x
  face({1, 3, 7, 5}, id[5]);  // +x
  if(top2 == 0) {
    face({4, 5, 7, 6}, id[1]);
    face({0, 1, 5, 4}, id[2]);
    face({2, 6, 7, 3}, id[3]);
  } else {
    face({4, 8, 9, 6}, id[1]);
    face({8, 5, 7, 9}, top2);
    face({0, 1, 5, 8, 4}, id[2]);
    face({2, 6, 9, 7, 3}, id[3]);
  }
  return m;
}

int main()
{
  std::vector<Mesh> meshes(3);
  std::vector<Id_map> ids(3);
  const int slab[6] = {1, 2, 3, 4, 5, 6};      // top split: 2 (x < 1) and 7 (x > 1)
  const int left[6] = {2, 8, 9, 10, 11, 12};   // bottom = 2, shared with the slab
  const int right[6] = {7, 13, 14, 15, 12, 17};  // -x = 12: shared with the left block's +x
  meshes[0] = box(0, 2, 0, 1, 0, 0.5, slab, ids[0], 1.0, 7);
  meshes[1] = box(0, 1, 0, 1, 0.5, 1.5, left, ids[1]);
  meshes[2] = box(1, 2, 0, 1, 0.5, 1.5, right, ids[2]);
  // the maps refer to the meshes' storage: take them again from the meshes in the vector
  for(std::size_t i = 0; i < meshes.size(); ++i) ids[i] = meshes[i].property_map<Mesh::Face_index, int>("f:surface").first;
  try {
    SW::Faceted_brep brep = SW::build_faceted_brep(meshes, ids);
    SW::Assembly_detection a = SW::detect_assembly(brep);
    for(const auto& v : a.detection.volumes) std::cout << v.sweep << "\n";
    for(const auto& g : a.grouping.groups) {
      std::cout << "group:";
      for(int v : g.order) std::cout << " " << v;
      std::cout << "\n";
    }
    for(const auto& w : a.warnings) std::cout << "warning: " << w << "\n";
  } catch(const SW::Input_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
