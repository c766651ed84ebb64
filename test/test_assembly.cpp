// Assemblies: shared surfaces, sweep grouping and meshing order on conformal gmsh
// assemblies (data/geo/assembly, data/cad), a non-conformal one, a cycle built on purpose, and
// the CGAL route with one face graph per volume.
#define BOOST_TEST_MODULE assembly
#include <boost/test/unit_test.hpp>

#include <CGAL_sweep/IO/read_gmsh.h>
#include <CGAL_sweep/IO/write_json.h>
#include <CGAL_sweep/build_faceted_brep.h>
#include <CGAL_sweep/detect_assembly.h>

#include <CGAL/Surface_mesh.h>

#include <sstream>

namespace SW = CGAL::Sweep;
typedef CGAL::Surface_mesh<SW::Faceted_brep::Point_3> Mesh;
typedef std::vector<int> Ids;

namespace {

const std::string data = CGAL_SWEEP_DATA_DIR "/";

struct Assembly
{
  SW::Faceted_brep brep;
  SW::Assembly_detection a;
  const SW::Sweep_scheme& sweep(int id) const { return a.detection.volumes.at(brep.volume_index(id)).sweep; }
  std::vector<Ids> groups() const
  {
    std::vector<Ids> g;
    for(const auto& x : a.grouping.groups) g.push_back(x.order);
    return g;
  }
};

Assembly load(const std::string& f)
{
  Assembly r;
  r.brep = SW::read_gmsh(data + f);
  r.a = SW::detect_assembly(r.brep);
  return r;
}

// every shared surface that is a source or target of two grouped volumes is the target of the
// one meshed first and a source of the other
void check_order_is_consistent(const Assembly& m)
{
  for(const auto& g : m.a.grouping.groups)
    for(std::size_t i = 0; i < g.order.size(); ++i)
      for(std::size_t j = i + 1; j < g.order.size(); ++j) {
        const SW::Sweep_scheme &a = m.sweep(g.order[i]), &b = m.sweep(g.order[j]);
        for(int s : b.targets) BOOST_TEST(std::count(a.sources.begin(), a.sources.end(), s) == 0);
        for(int s : a.sources) BOOST_TEST(std::count(b.targets.begin(), b.targets.end(), s) == 0);
      }
}

} // namespace

BOOST_AUTO_TEST_CASE(stack_of_three_cylinders_is_ordered_from_the_top_down)
{
  Assembly m = load("geo/assembly/cylinder_stack.msh");
  BOOST_TEST(m.brep.volumes.size() == 3u);
  // top tier (volume 3, radius 0.8) is one-to-one; the two lower tiers have their top split into
  // the contact disk and an annulus: many-to-one with the two top surfaces as sources
  BOOST_TEST(m.sweep(3).variety == SW::Sweep_variety::ONE_TO_ONE);
  BOOST_TEST(m.sweep(3).sources == Ids({8}), boost::test_tools::per_element());
  BOOST_TEST(m.sweep(3).targets == Ids({9}), boost::test_tools::per_element());
  BOOST_TEST(m.sweep(2).sources == Ids({9, 14}), boost::test_tools::per_element());
  BOOST_TEST(m.sweep(2).targets == Ids({6}), boost::test_tools::per_element());
  BOOST_TEST(m.sweep(1).sources == Ids({6, 11}), boost::test_tools::per_element());
  BOOST_TEST(m.sweep(1).targets == Ids({12}), boost::test_tools::per_element());
  BOOST_TEST(m.groups() == std::vector<Ids>({{3, 2, 1}}));
  BOOST_TEST(m.a.grouping.cycles.empty());
  BOOST_TEST(m.a.warnings.empty());
  check_order_is_consistent(m);
  std::ostringstream os;
  SW::write_json(os, m.brep, m.a);
  BOOST_TEST(os.str().find("\"groups\":[\n  {\"order\":[3,2,1]}]") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(four_volumes_of_figure_10)
{
  Assembly m = load("geo/assembly/four_blocks.msh");
  // the slab keeps its two contact faces as sources; the three blocks are flipped to sweep down
  BOOST_TEST(m.sweep(1).variety == SW::Sweep_variety::MANY_TO_ONE);
  BOOST_TEST(m.sweep(1).sources == Ids({6, 7}), boost::test_tools::per_element());
  BOOST_TEST(m.sweep(2).targets == Ids({6}), boost::test_tools::per_element());
  BOOST_TEST(m.sweep(4).targets == Ids({7}), boost::test_tools::per_element());
  BOOST_TEST(m.sweep(3).targets == m.sweep(2).sources, boost::test_tools::per_element());
  BOOST_TEST(m.a.grouping.flipped == Ids({2, 3, 4}), boost::test_tools::per_element());
  // the paper's order is 3, 4, 2, 1; 3, 2, 4, 1 is equivalent (4 is independent of 3 and 2)
  BOOST_TEST(m.groups() == std::vector<Ids>({{3, 2, 4, 1}}));
  check_order_is_consistent(m);
}

BOOST_AUTO_TEST_CASE(independent_volumes_are_separate_groups)
{
  BOOST_TEST(load("cad/meshkit/msh/three_bricks.msh").groups() == std::vector<Ids>({{1}, {2}, {3}}));
  BOOST_TEST(load("cad/meshkit/msh/cylcube.msh").groups() == std::vector<Ids>({{1}, {2}}));
  // conformal gmsh examples: the shared surfaces are linking surfaces, which set no order
  Assembly e = load("cad/gmsh/msh/examples/boolean/extrude.msh");
  BOOST_TEST(e.groups() == std::vector<Ids>({{1}, {2}, {3}, {4}, {5}}));
  BOOST_TEST(e.sweep(2).linking == Ids({9, 13, 17, 18, 19, 20}), boost::test_tools::per_element());
  BOOST_TEST(e.a.warnings.empty());
  Assembly c = load("cad/gmsh/msh/examples/boolean/compsolid.msh");
  BOOST_TEST(c.groups() == std::vector<Ids>({{1}, {2}}));
  BOOST_TEST(std::count(c.sweep(1).linking.begin(), c.sweep(1).linking.end(), 2) == 1);
  BOOST_TEST(std::count(c.sweep(2).linking.begin(), c.sweep(2).linking.end(), 2) == 1);
}

BOOST_AUTO_TEST_CASE(non_conformal_assembly_reports_touching_surfaces)
{
  Assembly m = load("cad/meshkit/msh/assygen_default.msh");
  std::vector<std::pair<int, int>> pairs;
  for(const auto& c : m.a.coincident) pairs.emplace_back(c.surface_a, c.surface_b);
  // the duct ring's inner walls against the block's outer walls, the pins against their holes
  const std::vector<std::pair<int, int>> expected = {{7, 20}, {8, 17}, {9, 18}, {10, 22}, {11, 23}, {14, 24}};
  BOOST_TEST(pairs.size() == expected.size());
  for(std::size_t i = 0; i < expected.size() && i < pairs.size(); ++i) {
    BOOST_TEST(pairs[i].first == expected[i].first);
    BOOST_TEST(pairs[i].second == expected[i].second);
  }
  BOOST_TEST(m.a.coincident[0].volume_a == 1);
  BOOST_TEST(m.a.coincident[0].volume_b == 4);
  BOOST_TEST(m.a.warnings.size() == 6u);
  BOOST_TEST(m.a.warnings[0].find("surfaces 7 (volume 1) and 20 (volume 4) touch but are not merged") == 0);
  // treated as separate volumes
  BOOST_TEST(m.groups() == std::vector<Ids>({{1}, {2}, {3}, {4}}));
}

BOOST_AUTO_TEST_CASE(cyclic_dependency_is_detected_and_resolved)
{
  Assembly m = load("geo/assembly/ring_cycle.msh");
  BOOST_REQUIRE(m.a.grouping.cycles.size() == 1u);
  const SW::Sweep_cycle& c = m.a.grouping.cycles[0];
  BOOST_TEST(c.volumes == Ids({30, 31, 32, 33}), boost::test_tools::per_element());
  BOOST_TEST(c.surfaces == Ids({3, 5, 9, 14}), boost::test_tools::per_element());
  BOOST_TEST(c.resolved);
  BOOST_TEST(c.broken_at == 30);
  BOOST_TEST(c.surfaces_premeshed == Ids({5}), boost::test_tools::per_element());
  // every sector sweeps around the ring, from one cut face to the next
  for(int v : {30, 31, 32, 33}) {
    BOOST_TEST(m.sweep(v).sources.size() == 1u);
    BOOST_TEST(m.sweep(v).linking.size() == 4u);
  }
  BOOST_TEST(m.groups() == std::vector<Ids>({{33, 32, 31, 30}}));
  BOOST_TEST(m.a.warnings.size() == 1u);
  BOOST_TEST(m.a.warnings[0].find("sweep dependency cycle among volumes 30,31,32,33 (surfaces 3,5,9,14): resolved") == 0);
}

BOOST_AUTO_TEST_CASE(sweepable_and_non_sweepable_volumes)
{
  Assembly m = load("geo/assembly/mixed.msh");
  BOOST_TEST(m.a.grouping.not_sweepable == Ids({3}), boost::test_tools::per_element());  // the cone
  BOOST_TEST(m.groups() == std::vector<Ids>({{2, 1}}));
  BOOST_TEST(m.sweep(1).variety == SW::Sweep_variety::MANY_TO_ONE);
  Assembly t20 = load("cad/gmsh/msh/tutorials/t20.msh");
  // V4 and V6 are many-to-one sweeps (their cut faces are six-sided submapped linking surfaces);
  // for V1, V2, V3 and V5 sweep verification forges a sweep that the geometric test refuses
  // (check_forged_sweep.h): they stay not sweepable, with the forged sweep as a suggestion
  BOOST_TEST(t20.a.grouping.not_sweepable == Ids({1, 2, 3, 5}), boost::test_tools::per_element());
  BOOST_TEST(t20.groups() == std::vector<Ids>({{4}, {6}}));
  BOOST_TEST(t20.a.verified.empty());
  for(int v : {1, 2, 3, 5}) {
    const SW::Volume_detection& d = t20.a.detection.volumes[t20.brep.volume_index(v)];
    BOOST_TEST(d.suggestion.forged);
    BOOST_TEST(!d.sweep.has_sweep());
  }
}

BOOST_AUTO_TEST_CASE(lattice_and_parallel_detection)
{
  SW::Faceted_brep b = SW::read_gmsh(data + "geo/assembly/lattice_3.msh");
  BOOST_TEST(b.volumes.size() == 27u);
  SW::Detection_result serial = SW::detect_sweeps(b, SW::parameters::number_of_threads(1));
  SW::Detection_result parallel = SW::detect_sweeps(b, SW::parameters::number_of_threads(4));
  for(std::size_t v = 0; v < b.volumes.size(); ++v) BOOST_TEST(serial.volumes[v].sweep == parallel.volumes[v].sweep);
  SW::Sweep_grouping g = SW::group_sweeps(b, serial);
  BOOST_TEST(g.groups.size() == 9u);  // the columns
  for(std::size_t i = 0; i < g.groups.size(); ++i)
    BOOST_TEST(g.groups[i].order == Ids({int(i + 1), int(i + 10), int(i + 19)}), boost::test_tools::per_element());
  BOOST_TEST(g.cycles.empty());
  BOOST_TEST(g.conflicts.empty());
}

namespace {

// one Surface_mesh per volume of `b`, faces oriented out of their volume, with surface ids
void split_into_meshes(const SW::Faceted_brep& b, std::vector<Mesh>& meshes,
                       std::vector<Mesh::Property_map<Mesh::Face_index, int>>& ids)
{
  meshes.reserve(b.volumes.size());  // property maps point into their mesh: no reallocation
  for(const auto& vol : b.volumes) {
    meshes.emplace_back();
    Mesh& m = meshes.back();
    ids.push_back(m.add_property_map<Mesh::Face_index, int>("f:surface", 0).first);
    std::map<SW::Node_index, Mesh::Vertex_index> vmap;
    auto vertex = [&](SW::Node_index n) {
      auto it = vmap.find(n);
      if(it != vmap.end()) return it->second;
      return vmap[n] = m.add_vertex(b.points[n]);
    };
    for(const auto& vs : vol.surfaces)
      for(SW::Index t : b.surfaces[vs.surface].triangles) {
        const auto& tr = b.triangles[t];
        bool flip = vs.orientation < 0;
        Mesh::Face_index f = m.add_face(vertex(tr[0]), vertex(tr[flip ? 2 : 1]), vertex(tr[flip ? 1 : 2]));
        BOOST_REQUIRE(f != Mesh::null_face());
        ids.back()[f] = b.surfaces[vs.surface].id;
      }
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(cgal_route_with_one_mesh_per_volume)
{
  Assembly ref = load("geo/assembly/cylinder_stack.msh");
  std::vector<Mesh> meshes;
  std::vector<Mesh::Property_map<Mesh::Face_index, int>> ids;
  split_into_meshes(ref.brep, meshes, ids);
  SW::Faceted_brep b = SW::build_faceted_brep(meshes, ids);
  BOOST_TEST(b.surfaces.size() == ref.brep.surfaces.size());
  SW::Assembly_detection a = SW::detect_assembly(b);
  for(int v : {1, 2, 3}) {
    const SW::Sweep_scheme& s = a.detection.volumes[std::size_t(v - 1)].sweep;
    BOOST_TEST(s.sources == ref.sweep(v).sources, boost::test_tools::per_element());
    BOOST_TEST(s.targets == ref.sweep(v).targets, boost::test_tools::per_element());
  }
  BOOST_TEST(a.grouping.groups.size() == 1u);
  BOOST_TEST(a.grouping.groups[0].order == Ids({3, 2, 1}), boost::test_tools::per_element());
  // a shared surface triangulated differently in the two meshes is refused
  std::vector<Mesh> bad;
  std::vector<Mesh::Property_map<Mesh::Face_index, int>> bad_ids;
  split_into_meshes(ref.brep, bad, bad_ids);
  Mesh& m1 = bad[1];
  for(auto f : faces(m1))
    if(bad_ids[1][f] == 6) {  // the disk shared with the bottom tier: flip one of its edges
      auto h = halfedge(f, m1);
      for(int k = 0; k < 3; ++k, h = next(h, m1))
        if(!is_border(opposite(h, m1), m1) && bad_ids[1][face(opposite(h, m1), m1)] == 6) {
          CGAL::Euler::flip_edge(h, m1);
          k = 3;
        }
      break;
    }
  BOOST_CHECK_EXCEPTION(SW::build_faceted_brep(bad, bad_ids), SW::Input_error, [](const SW::Input_error& e) {
    return std::string(e.what()).find("surface 6 is shared by meshes 0 and 1 but is not triangulated identically") !=
           std::string::npos;
  });
}

BOOST_AUTO_TEST_CASE(overlapping_volumes_are_refused)
{
  SW::Faceted_brep b = SW::read_gmsh(data + "geo/box.msh");
  SW::Triangle_soup t;
  t.points = b.points;
  t.triangles = b.triangles;
  for(SW::Index i = 0; i < b.triangles.size(); ++i) t.triangle_surface_id.push_back(b.surfaces[b.triangle_surface[i]].id);
  t.volumes = {{1, {1, 2, 3, 4, 5, 6}}, {2, {1, 2, 3, 4, 5, 6}}};
  BOOST_CHECK_EXCEPTION(SW::build_faceted_brep(t), SW::Input_error, [](const SW::Input_error& e) {
    return std::string(e.what()) == "volumes 1 and 2 overlap: both lie on the same side of their shared surface 1";
  });
}
