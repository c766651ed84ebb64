// Tests of Sweep Verification (issue 4; Shepherd et al., "Methods for multisweep automation", §2
// and §6): user-named sources and targets, forged curve and vertex types with their firmness, the
// pigeonhole loop and the integer program, bad requests, and automatic detection that falls back
// on verification. Models: data/geo/verify/*.geo (built for these tests) and public CAD models
// (data/cad, licences in data/cad/LICENSES.md). Surface ids were read from the .geo construction
// and the surfaces' centroids and mean normals.
#define BOOST_TEST_MODULE verification
#include <boost/test/unit_test.hpp>

#include <CGAL_sweep/IO/read_gmsh.h>
#include <CGAL_sweep/detect_sweep_with_verification.h>
#include <CGAL_sweep/verify_sweep.h>

#include <map>
#include <memory>
#include <set>

namespace SW = CGAL::Sweep;
using SW::Angle_type;
using SW::Firmness;

namespace {

const std::string data = CGAL_SWEEP_DATA_DIR "/";

const SW::Faceted_brep& model(const std::string& file)
{
  static std::map<std::string, std::unique_ptr<SW::Faceted_brep>> cache;
  auto& m = cache[file];
  if(!m) m.reset(new SW::Faceted_brep(SW::read_gmsh(data + file)));
  return *m;
}

SW::Verification_result verify(const std::string& file, int volume_id, const std::vector<int>& s,
                               const std::vector<int>& t,
                               const SW::Verification_settings& settings = SW::Verification_settings())
{
  const SW::Faceted_brep& b = model(file);
  SW::Index v = b.volume_index(volume_id);
  BOOST_REQUIRE(v != SW::invalid_index);
  return SW::verify_sweep(b, v, s, t, settings);
}

std::vector<int> sorted(std::vector<int> v)
{
  std::sort(v.begin(), v.end());
  return v;
}

// every type of vertex `vertex` on surface `surface` (one per occurrence)
std::vector<SW::Verified_vertex_type> vtypes(const SW::Verification_result& r, int surface, int vertex)
{
  std::vector<SW::Verified_vertex_type> out;
  for(const auto& v : r.vertex_types)
    if(v.surface == surface && v.vertex == vertex) out.push_back(v);
  BOOST_REQUIRE(!out.empty());
  return out;
}

bool contains(const std::string& s, const std::string& what) { return s.find(what) != std::string::npos; }

} // namespace

// ---------------------------------------------------------------------------------------------
// Rounded block: every edge of a 4 x 3 x 2 box rounded with radius 0.4 (26 surfaces). Top layer:
// top S11, fillets S4 (x=0) S15 (y=0) S19 (y=3) S20 (x=4), corner patches S7 S12 S23 S26. Bottom
// layer: S9, fillets S3 S14 S17 S18, corners S6 S10 S22 S25. Middle: sides S1 S8 S13 S24 and
// vertical fillets S2 S5 S16 S21.
BOOST_AUTO_TEST_CASE(rounded_block_top_layer_to_bottom_layer)
{
  const std::string f = "geo/verify/rounded_block.msh";
  // automatic detection alone refuses it: every curve between the layers is a tangency (Side)
  {
    const SW::Faceted_brep& b = model(f);
    SW::Detection_result d = SW::detect_sweeps(b);
    BOOST_CHECK_EQUAL(d.volumes[0].sweep.scheme, SW::Volume_scheme::NOT_SWEEPABLE);
  }
  const std::vector<int> top = {4, 7, 11, 12, 15, 19, 20, 23, 26}, bottom = {3, 6, 9, 10, 14, 17, 18, 22, 25};
  SW::Verification_result r = verify(f, 1, top, bottom);
  BOOST_TEST_MESSAGE(r.sweep);
  BOOST_REQUIRE(r.ok);
  BOOST_CHECK_EQUAL(r.sweep.scheme, SW::Volume_scheme::SWEEP);
  BOOST_CHECK_EQUAL(r.sweep.variety, SW::Sweep_variety::MANY_TO_MANY);  // 9 sources, 9 targets
  BOOST_CHECK(r.sweep.sources == top);
  BOOST_CHECK(r.sweep.targets == bottom);
  BOOST_CHECK(r.sweep.linking == std::vector<int>({1, 2, 5, 8, 13, 16, 21, 24}));
  BOOST_CHECK(!r.used_integer_program);
  // the tangent curves between layers are forced to End (soft): every curve between a layer and
  // a middle surface is a tangency, Side by its angle
  int forced = 0;
  for(const auto& c : r.curve_types) {
    bool a = std::count(top.begin(), top.end(), c.surfaces[0]) || std::count(bottom.begin(), bottom.end(), c.surfaces[0]);
    bool b = std::count(top.begin(), top.end(), c.surfaces[1]) || std::count(bottom.begin(), bottom.end(), c.surfaces[1]);
    if(a != b) {
      BOOST_CHECK_EQUAL(c.type, Angle_type::END);
      BOOST_CHECK_EQUAL(c.angle_type, Angle_type::SIDE);
      // a faceted tangency: 158-166 degrees with this triangulation
      BOOST_CHECK(c.angle > 150 && c.angle < 190);
      BOOST_CHECK_EQUAL(c.firmness, Firmness::SOFT);
      ++forced;
    } else if(a && b) {
      BOOST_CHECK_EQUAL(c.type, Angle_type::SIDE);  // inside one layer
    }
  }
  BOOST_CHECK_EQUAL(forced, 16);  // 8 linking surfaces, each tangent to one layer above and below
  BOOST_CHECK_EQUAL(r.adjusted_curve_types, 16u);
  // the linking surfaces are rectangles: 4 End each, nothing to adjust
  BOOST_CHECK_EQUAL(r.adjusted_vertex_types, 0u);
  BOOST_CHECK_EQUAL(r.vertex_types.size(), 32u);
  for(const auto& v : r.vertex_types) {
    BOOST_CHECK_EQUAL(v.type, Angle_type::END);
    BOOST_CHECK_EQUAL(v.firmness, Firmness::SOFT);
  }
  for(const auto& s : r.surfaces)
    if(s.role == SW::Sweep_role::LINKING) BOOST_CHECK_EQUAL(s.scheme, SW::Surface_scheme::MAP);
  // vertex goals: two linking surfaces meet the top layer at each of the 16 vertices: 1 + 1 quads
  BOOST_CHECK_EQUAL(r.vertex_goals.size(), 16u);
  for(const auto& g : r.vertex_goals) {
    BOOST_CHECK_EQUAL(g.goal, 2);
    BOOST_CHECK_EQUAL(g.sum, 2);
  }
  // the JSON entry carries the detection fields, then the types and their firmness
  std::string j = SW::to_json(r, model(f));
  BOOST_CHECK(contains(j, "\"scheme\":\"sweep\",\"variety\":\"many_to_many\",\"sources\":[4,7,11,12,15,19,20,23,26]"));
  BOOST_CHECK(contains(j, "\"verified\":true"));
  BOOST_CHECK(contains(j, "\"soft\""));
}

// ---------------------------------------------------------------------------------------------
// Seed 001 Figure 16, "Sweep Verification forced a surface tangency to be treated as a 90 degree
// angle": box with one rounded top edge (fillet S3, radius 0.6, between the top S5 and the side
// S2 at y=0). Detection sweeps along x (S1 -> S7); the user wants z: sources {S5, S3}, target S4.
BOOST_AUTO_TEST_CASE(tangency_forced_to_90_degrees)
{
  const std::string f = "geo/verify/tangent_edge.msh";
  SW::Verification_result r = verify(f, 1, {5, 3}, {4});
  BOOST_TEST_MESSAGE(r.sweep);
  BOOST_REQUIRE(r.ok);
  BOOST_CHECK(r.sweep.sources == std::vector<int>({3, 5}));
  BOOST_CHECK(r.sweep.targets == std::vector<int>({4}));
  BOOST_CHECK(r.sweep.linking == std::vector<int>({1, 2, 6, 7}));
  BOOST_CHECK_EQUAL(r.sweep.variety, SW::Sweep_variety::MANY_TO_ONE);
  // C7 joins the fillet S3 (a source) and the side S2 (linking) tangentially (168.7 degrees
  // with this triangulation): Side by its angle, forced to End
  const SW::Verified_curve_type* c = r.curve_type(7);
  BOOST_REQUIRE(c);
  BOOST_CHECK_CLOSE(c->angle, 168.7, 0.5);
  BOOST_CHECK_EQUAL(c->angle_type, Angle_type::SIDE);
  BOOST_CHECK_EQUAL(c->type, Angle_type::END);
  BOOST_CHECK_EQUAL(c->firmness, Firmness::SOFT);
  // C9 joins the two sources S3 and S5 (also tangent): Side
  BOOST_CHECK_EQUAL(r.curve_type(9)->type, Angle_type::SIDE);
  BOOST_CHECK_EQUAL(r.adjusted_curve_types, 1u);  // C7 only
  // The end faces S1 and S7 (x = 0, x = 4) are linking, with 5 vertices: three box corners at
  // 90 and the two ends of the fillet arc at 179 degrees (Side): sum 3, one must become End.
  // Vertex goals decide which: at P1 (arc meets the side S2) the linking surfaces S1 and S2 meet
  // a source along End curves only, so S1 + S2 carry 2 quadrilaterals and S1's type is End; at
  // P3 (arc meets the top) S1 is the only linking surface, 2 quadrilaterals: Side.
  BOOST_CHECK_EQUAL(vtypes(r, 1, 1)[0].angle_type, Angle_type::SIDE);
  BOOST_CHECK_EQUAL(vtypes(r, 1, 1)[0].type, Angle_type::END);
  BOOST_CHECK_EQUAL(vtypes(r, 1, 3)[0].type, Angle_type::SIDE);
  BOOST_CHECK_EQUAL(vtypes(r, 7, 6)[0].type, Angle_type::END);
  BOOST_CHECK_EQUAL(vtypes(r, 7, 8)[0].type, Angle_type::SIDE);
  BOOST_CHECK_EQUAL(r.adjusted_vertex_types, 2u);
  for(const auto& s : r.surfaces)
    if(s.surface == 1 || s.surface == 7) BOOST_CHECK_EQUAL(s.scheme, SW::Surface_scheme::MAP);  // 4 End + 1 Side
}

// ---------------------------------------------------------------------------------------------
// Seed 001 Figure 17, "Sweep Verification forced the corners of the curved linking surface to be
// correct": half cylinder, bottom half disk S3, top cut by a plane tilted 50 degrees (S5). The
// curved linking surface S1 has corners of 90, 90, 140 and 140 degrees... by angle End, End, Side,
// Side: sum 2, so detection finds no chain. Verification sets one of the 140 degree corners to End?
// No: the loop must sum 4, so both become End (fuzzy_up picks the two cheapest, 10/45 each).
BOOST_AUTO_TEST_CASE(corners_of_a_curved_linking_surface)
{
  const std::string f = "geo/verify/curved_link.msh";
  {
    SW::Detection_result d = SW::detect_sweeps(model(f));
    BOOST_CHECK_EQUAL(d.volumes[0].sweep.scheme, SW::Volume_scheme::NOT_SWEEPABLE);
  }
  SW::Verification_result r = verify(f, 3, {3}, {5});
  BOOST_TEST_MESSAGE(r.sweep);
  BOOST_REQUIRE(r.ok);
  BOOST_CHECK(r.sweep.linking == std::vector<int>({1, 2, 4}));
  BOOST_CHECK_EQUAL(r.sweep.variety, SW::Sweep_variety::ONE_TO_ONE);
  for(int vx : {2, 4}) {
    SW::Verified_vertex_type t = vtypes(r, 1, vx)[0];
    BOOST_CHECK_CLOSE(t.angle, 140.1, 1.0);
    BOOST_CHECK_EQUAL(t.angle_type, Angle_type::SIDE);
    BOOST_CHECK_EQUAL(t.type, Angle_type::END);
    BOOST_CHECK_EQUAL(t.firmness, Firmness::SOFT);
    BOOST_CHECK_CLOSE(t.fuzziness_change, 10.1 / 45.0, 5.0);
  }
  BOOST_CHECK_EQUAL(r.adjusted_vertex_types, 2u);
  // C5 and C9 (the planar linking faces S2, S4 against the tilted target, 140 degrees) are End
  BOOST_CHECK_EQUAL(r.curve_type(5)->type, Angle_type::END);
  BOOST_CHECK_EQUAL(r.curve_type(9)->angle_type, Angle_type::SIDE);
  BOOST_CHECK_EQUAL(r.adjusted_curve_types, 2u);
}
