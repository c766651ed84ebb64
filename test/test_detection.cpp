// Tests of the B-rep, classification, chains and automatic sweep detection on gmsh
// models built for the purpose (data/geo) and on public CAD models (data/cad, licences in
// data/cad/LICENSES.md). The expected sources, targets and linking surfaces were derived
// independently from the geometry (data/EXPECTED.md); where several sweeps are valid (boxes and
// other volumes whose surfaces all map), the deterministic choice of detect_sweep() is asserted
// and the alternative is named in a comment.
#define BOOST_TEST_MODULE detection
#include <boost/test/unit_test.hpp>

#include <CGAL_sweep/IO/read_gmsh.h>
#include <CGAL_sweep/IO/write_json.h>
#include <CGAL_sweep/build_faceted_brep.h>
#include <CGAL_sweep/detect_sweep.h>

#include <CGAL/Aff_transformation_3.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Surface_mesh.h>

#include <map>
#include <memory>
#include <set>
#include <sstream>

namespace SW = CGAL::Sweep;
typedef CGAL::Surface_mesh<SW::Faceted_brep::Point_3> Mesh;

namespace {

const std::string data = CGAL_SWEEP_DATA_DIR "/";

struct Model
{
  SW::Faceted_brep brep;
  SW::Detection_result result;
};

const Model& model(const std::string& file)
{
  static std::map<std::string, std::unique_ptr<Model>> cache;
  auto& m = cache[file];
  if(!m) {
    m.reset(new Model);
    m->brep = SW::read_gmsh(data + file);
    m->result = SW::detect_sweeps(m->brep);
  }
  return *m;
}

const SW::Sweep_scheme& sweep(const Model& m, int volume_id)
{
  SW::Index v = m.brep.volume_index(volume_id);
  BOOST_REQUIRE(v != SW::invalid_index);
  return m.result.volumes[v].sweep;
}

// type of curve `curve_id` in volume `volume_id`
const SW::Curve_classification& curve(const Model& m, int volume_id, int curve_id)
{
  SW::Index v = m.brep.volume_index(volume_id), c = m.brep.curve_index(curve_id);
  BOOST_REQUIRE(v != SW::invalid_index);
  BOOST_REQUIRE(c != SW::invalid_index);
  const SW::Curve_classification* cc = SW::find_curve(m.result.volumes[v].curves, c);
  BOOST_REQUIRE(cc != nullptr);
  return *cc;
}

// vertex types of vertex `vertex_id` in surface `surface_id` (one per occurrence)
std::vector<SW::Vertex_classification> vertex(const Model& m, int surface_id, int vertex_id)
{
  SW::Index s = m.brep.surface_index(surface_id), v = m.brep.vertex_index(vertex_id);
  BOOST_REQUIRE(s != SW::invalid_index);
  BOOST_REQUIRE(v != SW::invalid_index);
  std::vector<SW::Vertex_classification> r;
  for(const auto& loop : m.result.surfaces[s].vertex_types.loops)
    for(const auto& vc : loop)
      if(vc.vertex == v) r.push_back(vc);
  BOOST_REQUIRE(!r.empty());
  return r;
}

SW::Surface_scheme scheme(const Model& m, int surface_id)
{
  SW::Index s = m.brep.surface_index(surface_id);
  BOOST_REQUIRE(s != SW::invalid_index);
  return m.result.surfaces[s].scheme;
}

struct Expected
{
  const char* file;
  int volume;
  const char* scheme;
  const char* variety;
  std::vector<int> sources, targets, linking;
  const char* reason;  // prefix of the reason of a rejected volume
};

} // namespace

BOOST_AUTO_TEST_CASE(sources_targets_linking_of_every_model)
{
  const std::vector<Expected> table = {
  {"geo/blind_holes_both_sides.msh", 4, "sweep", "many_to_many", {3,9}, {5,10}, {1,2,4,6,7,8}, ""},
  {"geo/box.msh", 1, "submap", "one_to_one", {1}, {2}, {3,4,5,6}, ""},
  {"geo/box_blind_hole.msh", 3, "sweep", "many_to_one", {3,8}, {5}, {1,2,4,6,7}, ""},
  {"geo/box_blind_hole_cs025.msh", 3, "sweep", "many_to_one", {3,8}, {5}, {1,2,4,6,7}, ""},
  {"geo/box_blind_hole_cs2.msh", 3, "sweep", "many_to_one", {3,8}, {5}, {1,2,4,6,7}, ""},
  {"geo/box_through_hole.msh", 3, "sweep", "one_to_one", {3}, {5}, {1,2,4,6,7}, ""},
  {"geo/cone.msh", 1, "not_sweepable", "none", {}, {}, {}, "Theorem 1(a)"},
  {"geo/cylinder.msh", 1, "sweep", "one_to_one", {2}, {3}, {1}, ""},
  {"geo/extruded_profile.msh", 1, "sweep", "one_to_one", {10}, {19}, {11,12,13,14,15,16,17,18}, ""},
  {"geo/extruded_profile_cs025.msh", 1, "sweep", "one_to_one", {10}, {19}, {11,12,13,14,15,16,17,18}, ""},
  {"geo/extruded_profile_cs2.msh", 1, "sweep", "one_to_one", {10}, {19}, {11,12,13,14,15,16,17,18}, ""},
  {"geo/revolved_profile.msh", 1, "sweep", "one_to_one", {3}, {9}, {4,5,6,7,8}, ""},
  {"geo/rotated_box_blind_hole.msh", 3, "sweep", "many_to_one", {3,8}, {5}, {1,2,4,6,7}, ""},
  {"geo/sphere.msh", 1, "not_sweepable", "none", {}, {}, {}, "Theorem 1(a)"},
  {"geo/stepped.msh", 4, "submap", "many_to_one", {3,11,16}, {5}, {1,2,4,6,7,8,9,10,12,13,14,15}, ""},
  {"geo/tetrahedron.msh", 1, "not_sweepable", "none", {}, {}, {}, "Theorem 1(a)"},
  // a cylinder (surfaces 9, 10, 11) and a sphere (12) inside the material, shells of their own
  {"geo/block_cavities.msh", 5, "not_sweepable", "none", {}, {}, {}, "the volume has 2 cavities (closed shells inside it that no curve joins to its outer boundary; surfaces 9, 10, 11; 12)"},
  {"cad/gmsh/msh/benchmarks/brep/cylinder2.msh", 1, "sweep", "many_to_many", {1,5}, {3,7}, {2,4,6}, ""},
  {"cad/gmsh/msh/examples/boolean/compsolid.msh", 1, "submap", "one_to_one", {4}, {5}, {1,2,3,6,7}, ""},
  {"cad/gmsh/msh/examples/boolean/compsolid.msh", 2, "submap", "one_to_one", {10}, {11}, {2,8,9,12,13}, ""},
  {"cad/gmsh/msh/examples/boolean/extrude.msh", 1, "sweep", "one_to_one", {1}, {16}, {6,7,8,9,10,11,12,13,14,15}, ""},
  {"cad/gmsh/msh/examples/boolean/extrude.msh", 2, "sweep", "one_to_one", {2}, {21}, {9,13,17,18,19,20}, ""},
  {"cad/gmsh/msh/examples/boolean/extrude.msh", 3, "submap", "one_to_one", {3}, {23}, {17,18,19,22}, ""},
  {"cad/gmsh/msh/examples/boolean/extrude.msh", 4, "submap", "one_to_one", {4}, {24}, {10,11,12,22}, ""},
  {"cad/gmsh/msh/examples/boolean/extrude.msh", 5, "sweep", "one_to_one", {5}, {27}, {20,25,26}, ""},
  {"cad/gmsh/msh/examples/boolean/transfinite.msh", 3, "submap", "one_to_one", {1}, {6}, {2,3,4,5,7}, ""},
  {"cad/gmsh/msh/tutorials/t20.msh", 1, "not_sweepable", "none", {}, {}, {}, "Theorem 1(a)"},
  {"cad/gmsh/msh/tutorials/t20.msh", 2, "not_sweepable", "none", {}, {}, {}, "Theorem 1(a)"},
  {"cad/gmsh/msh/tutorials/t20.msh", 3, "not_sweepable", "none", {}, {}, {}, "Theorem 1(a)"},
  // V4 and V6: slices whose cut face (S17, S32) is a six-sided linking surface meeting the three
  // source surfaces along one side (White & Tautges 2000, many-to-one: several layer curves on the
  // same side of a submapped linking surface)
  {"cad/gmsh/msh/tutorials/t20.msh", 4, "sweep", "many_to_one", {41,42,43,44}, {47}, {17,45,46}, ""},
  {"cad/gmsh/msh/tutorials/t20.msh", 5, "not_sweepable", "none", {}, {}, {}, "Theorem 1(a)"},
  {"cad/gmsh/msh/tutorials/t20.msh", 6, "sweep", "many_to_one", {60,61,62,63}, {65}, {32,64,66}, ""},
  {"cad/hexme/msh/i01o_m1.msh", 1, "sweep", "many_to_one", {4,8,42}, {3}, {1,2,5,6,7,9,10,11,12,13,14,15,16,17,18,19,20,21,22,23,24,25,26,27,28,29,30,31,32,33,34,35,36,37,38,39,40,41}, ""},
  // the outer cylinder S3 is periodic with two holes (the footprints of the block and the lugs): see
  // doc/detection.md, "i15o_s8"
  {"cad/hexme/msh/i15o_s8.msh", 1, "submap", "many_to_many", {4,10,14,21,24}, {16,17,18,22,23}, {1,2,3,5,6,7,8,9,11,12,13,15,19,20,25,26,27,28,29,30,31,32,33,34}, ""},
  {"cad/hexme/msh/n04o_transition_prism.msh", 1, "sweep", "one_to_one", {3}, {5}, {1,2,4}, ""},
  {"cad/hexme/msh/s01o_cube.msh", 1, "submap", "one_to_one", {1}, {3}, {2,4,5,6}, ""},
  {"cad/hexme/msh/s02o_prism.msh", 1, "sweep", "one_to_one", {1}, {5}, {2,3,4}, ""},
  {"cad/hexme/msh/s03o_pentagon.msh", 1, "sweep", "one_to_one", {1}, {2}, {3,4,5,6,7}, ""},
  {"cad/hexme/msh/s07o_notch.msh", 1, "sweep", "many_to_one", {6,7}, {1}, {2,3,4,5,8}, ""},
  {"cad/hexme/msh/s08o_cross_cyls_dr.msh", 1, "not_sweepable", "none", {}, {}, {}, "Theorem 1(a)"},
  {"cad/hexme/msh/s16o_torus.msh", 1, "not_sweepable", "none", {}, {}, {}, "Theorem 1(a)"},
  {"cad/mambo/msh/B0.msh", 1, "sweep", "one_to_one", {2}, {4}, {1,3,5,6,7,8,9}, ""},
  {"cad/mambo/msh/S39.msh", 1, "not_sweepable", "none", {}, {}, {}, "Theorem 1(a)"},
  {"cad/meshkit/msh/assygen_default.msh", 1, "submap", "one_to_one", {3}, {5}, {1,2,4,6,7,8,9,10}, ""},
  {"cad/meshkit/msh/assygen_default.msh", 2, "sweep", "one_to_one", {12}, {13}, {11}, ""},
  {"cad/meshkit/msh/assygen_default.msh", 3, "sweep", "one_to_one", {15}, {16}, {14}, ""},
  {"cad/meshkit/msh/assygen_default.msh", 4, "sweep", "one_to_one", {19}, {21}, {17,18,20,22,23,24}, ""},
  {"cad/meshkit/msh/brick.msh", 1, "submap", "one_to_one", {1}, {2}, {3,4,5,6}, ""},
  {"cad/meshkit/msh/brickHole.msh", 1, "submap", "one_to_one", {5}, {6}, {1,2,3,4,7,8,9,10}, ""},
  {"cad/meshkit/msh/cylcube.msh", 1, "submap", "one_to_one", {1}, {2}, {3,4,5,6}, ""},
  {"cad/meshkit/msh/cylcube.msh", 2, "sweep", "one_to_one", {9}, {10}, {7,8}, ""},
  {"cad/meshkit/msh/dice.msh", 1, "not_sweepable", "none", {}, {}, {}, "Theorem 1(a)"},
  {"cad/meshkit/msh/three_bricks.msh", 1, "submap", "one_to_one", {1}, {2}, {3,4,5,6}, ""},
  {"cad/meshkit/msh/three_bricks.msh", 2, "submap", "one_to_one", {7}, {8}, {9,10,11,12}, ""},
  {"cad/meshkit/msh/three_bricks.msh", 3, "submap", "one_to_one", {13}, {14}, {15,16,17,18}, ""},
  {"cad/meshkit/msh/threeholecube.msh", 1, "not_sweepable", "none", {}, {}, {}, "Theorem 1(a)"},  };
  // Alternatives that are valid too, where every surface maps: box, brick, three_bricks, cylcube V1,
  // s01o_cube (any pair of opposite faces); compsolid (z or x sweeps); transfinite (the y sweep
  // S2 -> S4 along the cylinder's axis is valid as well as the x sweep chosen here).
  std::set<std::string> files;
  for(const Expected& e : table) {
    BOOST_TEST_CONTEXT(e.file << " volume " << e.volume)
    {
      files.insert(e.file);
      const Model& m = model(e.file);
      const SW::Sweep_scheme& s = sweep(m, e.volume);
      BOOST_TEST(SW::to_string(s.scheme) == std::string(e.scheme));
      BOOST_TEST(SW::to_string(s.variety) == std::string(e.variety));
      BOOST_TEST(s.sources == e.sources, boost::test_tools::per_element());
      BOOST_TEST(s.targets == e.targets, boost::test_tools::per_element());
      BOOST_TEST(s.linking == e.linking, boost::test_tools::per_element());
      BOOST_TEST(s.reason.rfind(e.reason, 0) == 0, "reason: '" << s.reason << "'");
      if(std::string(e.scheme) != "not_sweepable") BOOST_TEST(s.reason.empty());
    }
  }
  // every volume of every model is in the table
  std::size_t volumes = 0;
  for(const std::string& f : files) volumes += model(f).brep.volumes.size();
  BOOST_TEST(volumes == table.size());
  BOOST_TEST(files.size() >= 39u);
}

BOOST_AUTO_TEST_CASE(rejection_reasons_name_the_entities)
{
  BOOST_TEST(sweep(model("cad/hexme/msh/s08o_cross_cyls_dr.msh"), 1).reason ==
             "Theorem 1(a): surface 2 (pave) is reached from a source surface across curve 2 (type end), so it "
             "must be a linking surface, but it is not mappable");
  BOOST_TEST(sweep(model("cad/hexme/msh/n10o_qtorus_cyl.msh"), 1).reason ==
             "Theorem 1(a): surface 2 (pave) is reached from a source surface across curve 1 (type end), so it "
             "must be a linking surface, but it is not mappable");
  BOOST_TEST(sweep(model("geo/sphere.msh"), 1).reason == "Theorem 1(a): the volume has no chain of mappable surfaces");
}

// Stepped blocks whose side faces are staircase polygons spanning every level (submapped linking
// surfaces with several layer curves on the source side), with through holes and blind pockets on
// different steps, in both orientations of the staircase: textbook many-to-one sweeps (White &
// Tautges 2000, §3, the many-to-one definition and the Table I traversal). data/geo/stairs/*.geo
// say which surface is which; the ids below were read from the .msh $Entities.
BOOST_AUTO_TEST_CASE(staircases_many_to_one)
{
  const std::vector<Expected> table = {
  // 4 steps, through hole S13 from tread S9 (z=2), square pocket (floor S18) in tread S7 (z=3)
  {"geo/stairs/stair4_holes.msh", 8, "sweep", "many_to_one", {5,7,9,11,18}, {3}, {1,2,4,6,8,10,12,13,14,15,16,17}, ""},
  // upside down: treads S3 (z=0), S8 (z=1), S6 (z=2) and the pocket ceiling S16 face -z; target the top S5
  {"geo/stairs/stair3_inverted.msh", 7, "sweep", "many_to_one", {3,6,8,16}, {5}, {1,2,4,7,9,10,11,12,13,14,15}, ""},
  // stepped on two sides (S1 x=0 and S2 y=0 are staircases), L-shaped treads, hole S16, pocket floor S21
  {"geo/stairs/stair4_sides.msh", 8, "sweep", "many_to_one", {5,7,9,11,21}, {3}, {1,2,4,6,8,10,12,13,14,15,16,17,18,19,20}, ""},
  // 5 steps rising towards -x, blind hole (floor S17) in the lowest tread, through hole S16 in the fourth
  {"geo/stairs/stair5_mirrored.msh", 9, "sweep", "many_to_one", {3,7,9,11,13,17}, {5}, {1,2,4,6,8,10,12,14,15,16}, ""},
  };
  for(const Expected& e : table) {
    BOOST_TEST_CONTEXT(e.file << " volume " << e.volume)
    {
      const SW::Sweep_scheme& s = sweep(model(e.file), e.volume);
      BOOST_TEST(SW::to_string(s.scheme) == std::string(e.scheme));
      BOOST_TEST(SW::to_string(s.variety) == std::string(e.variety));
      BOOST_TEST(s.sources == e.sources, boost::test_tools::per_element());
      BOOST_TEST(s.targets == e.targets, boost::test_tools::per_element());
      BOOST_TEST(s.linking == e.linking, boost::test_tools::per_element());
      BOOST_TEST(s.reason.empty(), "reason: '" << s.reason << "'");
    }
  }
  // 3 steps without holes: every surface maps, so the volume is submappable; the one-to-one sweep
  // across the staircase faces (y: S2 -> S3) comes first, the many-to-one sweep from the treads
  // S6 (z=1), S8 (z=2), S9 (z=3) to the bottom S4 is among the alternatives
  const Model& m = model("geo/stairs/stair3.msh");
  const SW::Volume_detection& d = m.result.volumes[0];
  BOOST_TEST(SW::to_string(d.sweep.scheme) == std::string("submap"));
  BOOST_TEST(d.sweep.sources == std::vector<int>({2}), boost::test_tools::per_element());
  BOOST_TEST(d.sweep.targets == std::vector<int>({3}), boost::test_tools::per_element());
  bool z = false;
  for(const SW::Sweep_scheme& a : d.alternatives)
    z = z || (a.sources == std::vector<int>({6, 8, 9}) && a.targets == std::vector<int>({4}) &&
              a.variety == SW::Sweep_variety::MANY_TO_ONE);
  BOOST_TEST(z);
}

// A periodic surface with holes (Shepherd et al. 2000, §2.2.1: "two flat loops, and any number of
// interior loops"): i15o_s8's outer cylinder S3, flat loops C18 (x = 32) and C12 (x = -32), and the
// footprint holes of the top block and the lugs. Its hole curves along x (the block's sides, e.g.
// C22 and C24) are j curves, the arcs at x = +-19 and x = +-5 (e.g. C21, C23) i curves.
BOOST_AUTO_TEST_CASE(periodic_surface_with_holes)
{
  const Model& m = model("cad/hexme/msh/i15o_s8.msh");
  BOOST_TEST(scheme(m, 3) == SW::Surface_scheme::PERIODIC);
  const SW::Index s = m.brep.surface_index(3);
  auto dir = [&](int curve) { return SW::curve_direction(m.brep, m.result.surfaces, s, m.brep.curve_index(curve)); };
  BOOST_TEST(dir(12) % 2 == 0);
  BOOST_TEST(dir(18) % 2 == 0);
  BOOST_TEST(dir(12) != dir(18));
  for(int c : {20, 22, 24, 15, 26, 10, 29, 6}) BOOST_TEST(dir(c) % 2 == 1, "curve " << c);
  for(int c : {21, 23, 25, 14, 16, 19, 27, 28, 30, 31}) BOOST_TEST(dir(c) % 2 == 0, "curve " << c);
  // the block's -x arcs (C23 against S4, C31 against S10) lie on the same side as the x = -32 circle
  // seen from the sources: the Table I check then accepts the sweep
  BOOST_TEST(sweep(m, 1).has_sweep());
}

BOOST_AUTO_TEST_CASE(curve_types_on_chosen_curves)
{
  const Model& bh = model("geo/box_blind_hole.msh");
  // hole rim (top face / hole wall): convex; hole floor edge: re-entrant
  BOOST_TEST(curve(bh, 3, 10).type == SW::Angle_type::END);
  BOOST_TEST(curve(bh, 3, 10).min_angle == 90.0, boost::test_tools::tolerance(1.0));
  BOOST_TEST(curve(bh, 3, 10).max_angle == 90.0, boost::test_tools::tolerance(1.0));
  BOOST_TEST(curve(bh, 3, 15).type == SW::Angle_type::CORNER);
  BOOST_TEST(curve(bh, 3, 15).angle == 270.0, boost::test_tools::tolerance(0.01));
  BOOST_TEST(curve(bh, 3, 7).type == SW::Angle_type::END);
  BOOST_TEST(curve(bh, 3, 1).type == SW::Angle_type::END);

  const Model& st = model("geo/stepped.msh");
  BOOST_TEST(curve(st, 4, 2).type == SW::Angle_type::END);
  BOOST_TEST(curve(st, 4, 10).type == SW::Angle_type::CORNER);
  BOOST_TEST(curve(st, 4, 18).type == SW::Angle_type::END);
  BOOST_TEST(curve(st, 4, 25).type == SW::Angle_type::CORNER);
  BOOST_TEST(curve(st, 4, 25).max_angle == 270.0, boost::test_tools::tolerance(0.001));

  const Model& bb = model("geo/blind_holes_both_sides.msh");
  BOOST_TEST(curve(bb, 4, 10).type == SW::Angle_type::END);
  BOOST_TEST(curve(bb, 4, 16).type == SW::Angle_type::CORNER);
  BOOST_TEST(curve(bb, 4, 14).type == SW::Angle_type::END);
  BOOST_TEST(curve(bb, 4, 17).type == SW::Angle_type::CORNER);

  const Model& ep = model("geo/extruded_profile.msh");
  // tangent fillet lines: Side, with min and max on both sides of 180 within the fuzzy range
  BOOST_TEST(curve(ep, 1, 9).type == SW::Angle_type::SIDE);
  BOOST_TEST(curve(ep, 1, 12).type == SW::Angle_type::SIDE);
  BOOST_TEST(curve(ep, 1, 9).min_angle > 160.0);
  BOOST_TEST(curve(ep, 1, 9).max_angle < 200.0);
  BOOST_TEST(curve(ep, 1, 14).type == SW::Angle_type::END);
  BOOST_TEST(curve(ep, 1, 7).type == SW::Angle_type::END);

  const Model& rp = model("geo/revolved_profile.msh");
  for(int c : {1, 2, 5, 10, 6}) BOOST_TEST(curve(rp, 1, c).type == SW::Angle_type::END, "curve " << c);

  const Model& notch = model("cad/hexme/msh/s07o_notch.msh");
  BOOST_TEST(curve(notch, 1, 18).type == SW::Angle_type::CORNER);
  BOOST_TEST(curve(notch, 1, 17).type == SW::Angle_type::END);
}

BOOST_AUTO_TEST_CASE(vertex_types_and_surface_schemes)
{
  const Model& bh = model("geo/box_blind_hole.msh");
  BOOST_TEST(vertex(bh, 3, 1).size() == 1u);
  BOOST_TEST(vertex(bh, 3, 1)[0].type == SW::Angle_type::END);
  BOOST_TEST(vertex(bh, 3, 1)[0].angle == 90.0, boost::test_tools::tolerance(0.01));
  BOOST_TEST(vertex(bh, 3, 8)[0].type == SW::Angle_type::SIDE);  // the hole loop's only vertex
  BOOST_TEST(scheme(bh, 3) == SW::Surface_scheme::PAVE);         // 4 End + a Side loop: no submap
  BOOST_TEST(scheme(bh, 7) == SW::Surface_scheme::PERIODIC);     // hole wall, seam dropped
  BOOST_TEST(scheme(bh, 8) == SW::Surface_scheme::PAVE);         // disk
  BOOST_TEST(scheme(bh, 1) == SW::Surface_scheme::MAP);
  SW::Index s7 = bh.brep.surface_index(7);
  BOOST_TEST(bh.brep.surfaces[s7].loops.size() == 2u);

  const Model& st = model("geo/stepped.msh");
  BOOST_TEST(vertex(st, 3, 1)[0].type == SW::Angle_type::END);
  BOOST_TEST(vertex(st, 3, 9)[0].type == SW::Angle_type::CORNER);
  BOOST_TEST(vertex(st, 3, 9)[0].angle == 270.0, boost::test_tools::tolerance(0.01));
  BOOST_TEST(scheme(st, 3) == SW::Surface_scheme::SUBMAP);  // outer loop sums to 4, the hole to -4
  SW::Index s3 = st.brep.surface_index(3);
  BOOST_TEST(st.result.surfaces[s3].vertex_types.loop_sums[0] == 4);
  BOOST_TEST(st.result.surfaces[s3].vertex_types.loop_sums[1] == -4);

  const Model& ep = model("geo/extruded_profile.msh");
  for(int v : {2, 4}) BOOST_TEST(vertex(ep, 10, v)[0].type == SW::Angle_type::END, "vertex " << v);
  for(int v : {1, 3, 5, 6, 7, 8}) BOOST_TEST(vertex(ep, 10, v)[0].type == SW::Angle_type::SIDE, "vertex " << v);
  BOOST_TEST(scheme(ep, 10) == SW::Surface_scheme::PAVE);
  BOOST_TEST(scheme(ep, 12) == SW::Surface_scheme::MAP);  // fillet, linking
  BOOST_TEST(scheme(ep, 17) == SW::Surface_scheme::PERIODIC);
  // i/j directions of the fillet: opposite curves have opposite directions
  SW::Index s12 = ep.brep.surface_index(12);
  const auto& d = ep.result.surfaces[s12].directions[0];
  BOOST_TEST(d.size() == 4u);
  BOOST_TEST((d[0] + 2) % 4 == d[2]);
  BOOST_TEST((d[1] + 2) % 4 == d[3]);

  const Model& rp = model("geo/revolved_profile.msh");
  for(int v : {1, 2, 3, 4}) BOOST_TEST(vertex(rp, 3, v)[0].type == SW::Angle_type::END, "vertex " << v);
  BOOST_TEST(vertex(rp, 3, 5)[0].type == SW::Angle_type::SIDE);
}

BOOST_AUTO_TEST_CASE(chains)
{
  // a box has three chains of four faces
  const Model& box = model("geo/box.msh");
  const SW::Chain_set& c = box.result.volumes[0].chains;
  BOOST_TEST(c.chains.size() == 3u);
  for(const auto& ch : c.chains) BOOST_TEST(ch.size() == 4u);
  // face 1 (x = 0) is in two of them, one per parameter
  BOOST_TEST(c.chain(box.brep.surface_index(1), 0) >= 0);
  BOOST_TEST(c.chain(box.brep.surface_index(1), 1) >= 0);
  BOOST_TEST(c.chain(box.brep.surface_index(1), 0) != c.chain(box.brep.surface_index(1), 1));
  // a cylinder has one: its side; a through hole adds the hole wall to the ring of sides
  const Model& cyl = model("geo/cylinder.msh");
  BOOST_TEST(cyl.result.volumes[0].chains.chains.size() == 1u);
  const Model& th = model("geo/box_through_hole.msh");
  const SW::Chain_set& tc = th.result.volumes[0].chains;
  BOOST_TEST(tc.chains.size() == 2u);
  SW::Index wall = th.brep.surface_index(7);
  BOOST_TEST(tc.chain(wall, 0) >= 0);
  std::size_t four = 0;
  for(const auto& ch : tc.chains) four += ch.size() == 4u;
  BOOST_TEST(four == 1u);
}

namespace {

// the B-rep's triangles as a Surface_mesh with a face -> surface id map
Mesh to_surface_mesh(const SW::Faceted_brep& b, Mesh::Property_map<Mesh::Face_index, int>& ids)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  for(const auto& p : b.points) v.push_back(m.add_vertex(p));
  ids = m.add_property_map<Mesh::Face_index, int>("f:surface", 0).first;
  // gmsh orients each surface on its own: orient them outward of the (single) volume
  std::vector<int> orientation(b.surfaces.size(), 1);
  for(const auto& vs : b.volumes[0].surfaces) orientation[vs.surface] = vs.orientation;
  for(SW::Index t = 0; t < b.triangles.size(); ++t) {
    const auto& tr = b.triangles[t];
    bool flip = orientation[b.triangle_surface[t]] < 0;
    Mesh::Face_index f = m.add_face(v[tr[0]], v[tr[flip ? 2 : 1]], v[tr[flip ? 1 : 2]]);
    BOOST_REQUIRE(f != Mesh::null_face());
    ids[f] = b.surfaces[b.triangle_surface[t]].id;
  }
  return m;
}

// sweep without the volume id, for comparisons across readers
SW::Sweep_scheme anonymous(SW::Sweep_scheme s)
{
  s.volume = 0;
  return s;
}

} // namespace

BOOST_AUTO_TEST_CASE(msh_and_surface_mesh_give_the_same_answer)
{
  for(const char* f : {"geo/box_blind_hole.msh", "geo/stepped.msh", "geo/extruded_profile.msh",
                       "geo/blind_holes_both_sides.msh", "cad/hexme/msh/s07o_notch.msh", "cad/mambo/msh/B0.msh",
                       "geo/sphere.msh"}) {
    BOOST_TEST_CONTEXT(f)
    {
      const Model& m = model(f);
      Mesh::Property_map<Mesh::Face_index, int> ids;
      Mesh mesh = to_surface_mesh(m.brep, ids);
      SW::Faceted_brep b = SW::build_faceted_brep(mesh, ids, CGAL::parameters::vertex_point_map(mesh.points()));
      SW::Detection_result r = SW::detect_sweeps(b);
      BOOST_REQUIRE(r.volumes.size() == 1u);
      BOOST_TEST(anonymous(r.volumes[0].sweep) == anonymous(m.result.volumes[0].sweep));
      BOOST_TEST(b.curves.size() == m.brep.curves.size());
      BOOST_TEST(b.surfaces.size() == m.brep.surfaces.size());
      for(SW::Index s = 0; s < b.surfaces.size(); ++s) BOOST_TEST(r.surfaces[s].scheme == m.result.surfaces[s].scheme);
    }
  }
}

BOOST_AUTO_TEST_CASE(rotated_and_remeshed_models_classify_the_same)
{
  const Model& ref = model("geo/box_blind_hole.msh");
  for(const char* f : {"geo/rotated_box_blind_hole.msh", "geo/box_blind_hole_cs2.msh", "geo/box_blind_hole_cs025.msh"}) {
    BOOST_TEST_CONTEXT(f)
    {
      const Model& m = model(f);
      BOOST_TEST(sweep(m, 3) == sweep(ref, 3));
      for(const SW::Faceted_brep::Surface& s : ref.brep.surfaces) BOOST_TEST(scheme(m, s.id) == scheme(ref, s.id));
      for(const auto& cc : ref.result.volumes[0].curves) {
        int id = ref.brep.curves[cc.curve].id;
        BOOST_TEST(curve(m, 3, id).type == cc.type, "curve " << id);
      }
      for(const SW::Faceted_brep::Surface& s : ref.brep.surfaces)
        for(const auto& loop : s.loops)
          for(const auto& u : loop.uses) {
            int vid = ref.brep.vertices[u.start_vertex].id;
            BOOST_TEST(vertex(m, s.id, vid)[0].type == vertex(ref, s.id, vid)[0].type,
                       "surface " << s.id << " vertex " << vid);
          }
    }
  }
  const Model& ep = model("geo/extruded_profile.msh");
  for(const char* f : {"geo/extruded_profile_cs2.msh", "geo/extruded_profile_cs025.msh"}) {
    const Model& m = model(f);
    BOOST_TEST(sweep(m, 1) == sweep(ep, 1));
    for(const SW::Faceted_brep::Surface& s : ep.brep.surfaces) BOOST_TEST(scheme(m, s.id) == scheme(ep, s.id));
  }
  // a rigid motion of the B-rep in memory changes nothing either
  SW::Faceted_brep moved = ref.brep;
  CGAL::Aff_transformation_3<SW::Faceted_brep::Kernel> rot(0.36, 0.48, -0.8, 5.0, -0.8, 0.6, 0.0, -3.0, 0.48, 0.64,
                                                           0.6, 2.0);
  for(auto& p : moved.points) p = rot.transform(p);
  SW::Detection_result r = SW::detect_sweeps(moved);
  BOOST_TEST(r.volumes[0].sweep == sweep(ref, 3));
}

BOOST_AUTO_TEST_CASE(cgal_route_with_sharp_edges_segmentation)
{
  Mesh mesh;
  BOOST_REQUIRE(CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(data + "mesh/box_blind_hole.off", mesh));
  auto sharp = mesh.add_property_map<Mesh::Edge_index, bool>("e:sharp", false).first;
  auto patch = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:patch", 0).first;
  std::size_t n = CGAL::Polygon_mesh_processing::sharp_edges_segmentation(mesh, 60, sharp, patch);
  BOOST_TEST(n == 8u);
  // build_faceted_brep() takes the mesh's named parameters (vertex_point_map, ...), not the
  // classification's angle_tolerance
  SW::Faceted_brep b = SW::build_faceted_brep(mesh, patch, CGAL::parameters::vertex_point_map(mesh.points()));
  SW::Detection_result r = SW::detect_sweeps(b, SW::parameters::angle_tolerance(45));
  BOOST_REQUIRE(r.volumes.size() == 1u);
  const SW::Sweep_scheme& s = r.volumes[0].sweep;
  BOOST_TEST(s.scheme == SW::Volume_scheme::SWEEP);
  BOOST_TEST(s.variety == SW::Sweep_variety::MANY_TO_ONE);
  BOOST_TEST(s.sources.size() == 2u);
  BOOST_TEST(s.targets.size() == 1u);
  BOOST_TEST(s.linking.size() == 5u);
  BOOST_TEST(b.vertices.size() == 10u);
  BOOST_TEST(b.curves.size() == 14u);
}

BOOST_AUTO_TEST_CASE(angle_tolerance_parameter)
{
  BOOST_TEST(SW::classify_angle(100.0).type == SW::Angle_type::END);
  BOOST_TEST(SW::classify_angle(136.0).type == SW::Angle_type::SIDE);
  BOOST_TEST(SW::classify_angle(314.0).type == SW::Angle_type::CORNER);
  BOOST_TEST(SW::classify_angle(316.0).type == SW::Angle_type::REVERSAL);
  BOOST_TEST(SW::classify_angle(20.0).within_tolerance);  // End covers every acute angle
  BOOST_TEST(SW::classify_angle(112.5).fuzziness == 0.5, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(!SW::classify_angle(112.5, 20.0).within_tolerance);
  // a tight tolerance paves the surfaces whose vertices are far from a multiple of 90 degrees
  const SW::Faceted_brep& b = model("cad/gmsh/msh/examples/boolean/extrude.msh").brep;
  auto paved = [&](double tol) {
    std::size_t n = 0;
    for(const auto& sc : SW::classify_surfaces(b, SW::parameters::angle_tolerance(tol)))
      n += sc.scheme == SW::Surface_scheme::PAVE;
    return n;
  };
  BOOST_TEST(paved(10.0) > paved(45.0));
}

BOOST_AUTO_TEST_CASE(json_output)
{
  const Model& m = model("cad/hexme/msh/s07o_notch.msh");
  std::ostringstream os;
  SW::write_json(os, m.brep, m.result);
  const std::string j = os.str();
  BOOST_TEST(j.rfind("{\"volumes\":[", 0) == 0);
  BOOST_TEST(j.find("{\"id\":1,\"scheme\":\"sweep\",\"variety\":\"many_to_one\",\"sources\":[6,7],\"targets\":[1],"
                    "\"linking\":[2,3,4,5,8],\"reason\":\"\"}") != std::string::npos);
  BOOST_TEST(j.find("{\"id\":18,\"types\":[[1,\"corner\",") != std::string::npos);
  BOOST_TEST(j.find("{\"id\":7,\"scheme\":\"pave\",\"vertex_types\":[[9,\"end\"],[11,\"end\"],[8,\"end\"]]}") !=
             std::string::npos);
  // deterministic
  std::ostringstream os2;
  SW::write_json(os2, m.brep, SW::detect_sweeps(m.brep));
  BOOST_TEST(os2.str() == j);
}
