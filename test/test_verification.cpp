// Tests of Sweep Verification (Shepherd, Mitchell, Knupp & White 2000, "Methods for multisweep
// automation", §2 and §6): user-named sources and targets, forged curve and vertex types with their
// firmness, the pigeonhole loop and the integer program, bad requests, automatic detection that
// falls back on verification, and the geometric acceptance test of forged sweeps. Models: data/geo/verify/*.geo (built for these tests) and public CAD models
// (data/cad, licences in data/cad/LICENSES.md). Surface ids were read from the .geo construction
// and the surfaces' centroids and mean normals.
#define BOOST_TEST_MODULE verification
#include <boost/test/unit_test.hpp>

#include <CGAL_sweep/IO/read_gmsh.h>
#include <CGAL_sweep/IO/write_json.h>
#include <CGAL_sweep/detect_sweep_with_verification.h>
#include <CGAL_sweep/verify_sweep.h>

#include <map>
#include <memory>
#include <set>
#include <sstream>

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
  std::string j = SW::to_json(r);
  BOOST_CHECK(contains(j, "\"scheme\":\"sweep\",\"variety\":\"many_to_many\",\"sources\":[4,7,11,12,15,19,20,23,26]"));
  BOOST_CHECK(contains(j, "\"verified\":true"));
  BOOST_CHECK(contains(j, "\"soft\""));
}

// ---------------------------------------------------------------------------------------------
// Shepherd et al. 2000, Figure 16, "Sweep Verification forced a surface tangency to be treated as a 90 degree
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
// Shepherd et al. 2000, Figure 17, "Sweep Verification forced the corners of the curved linking surface to be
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

// ---------------------------------------------------------------------------------------------
// A user-set hard vertex type is respected and reported as hard. tangent_edge, z sweep: the tool
// itself makes P1 End and P3 Side on S1; the user fixes P1 on S1 to End and P8 on S7 to Side.
BOOST_AUTO_TEST_CASE(hard_vertex_type_is_respected)
{
  SW::Verification_settings st;
  st.vertex_types[std::make_pair(1, 1)] = Angle_type::END;
  st.vertex_types[std::make_pair(7, 8)] = Angle_type::SIDE;
  st.curve_types[7] = Angle_type::END;
  SW::Verification_result r = verify("geo/verify/tangent_edge.msh", 1, {5, 3}, {4}, st);
  BOOST_REQUIRE(r.ok);
  BOOST_CHECK_EQUAL(vtypes(r, 1, 1)[0].type, Angle_type::END);
  BOOST_CHECK_EQUAL(vtypes(r, 1, 1)[0].firmness, Firmness::HARD);
  BOOST_CHECK_EQUAL(vtypes(r, 7, 8)[0].type, Angle_type::SIDE);
  BOOST_CHECK_EQUAL(vtypes(r, 7, 8)[0].firmness, Firmness::HARD);
  BOOST_CHECK_EQUAL(vtypes(r, 1, 3)[0].firmness, Firmness::SOFT);
  BOOST_CHECK_EQUAL(r.curve_type(7)->firmness, Firmness::HARD);
  BOOST_CHECK_EQUAL(r.curve_type(9)->firmness, Firmness::SOFT);
  for(const auto& s : r.surfaces)
    if(s.role != SW::Sweep_role::LINKING) BOOST_CHECK_EQUAL(s.firmness, Firmness::HARD);  // named by the user
  std::string j = SW::to_json(r);
  BOOST_CHECK(contains(j, "[1,1,\"end\",\"hard\""));
  BOOST_CHECK(contains(j, "[7,\"end\",\"hard\""));
}

// ---------------------------------------------------------------------------------------------
// A case the pigeonhole loop cannot solve and the integer program can, built as the verification
// problem itself (two linking loops of five vertices, seven vertex equations; found by a random
// search over such problems and traced by hand):
//   loop 0 (sum 4): x0 170, x1 130, x2 120, x3 180, x4 180 degrees (by angle S E E S S)
//   loop 1 (sum 4): x5 140, x6 130, x7 130, x8 180, x9 130 degrees (by angle S E E S E)
//   vertex goals (type values): x2 = 1; x4 + x6 = 1; x8 = 1; x0 + x3 = 2; x7 = 1; x5 + x9 = 2; x1 = 0.
// Step 3 lifts x0 and x3 (loop 0) and x5 (loop 1, the cheapest, 10/45). The vertex loop then
// fixes x8 = End (its vertex has one free type), so loop 1 must give one unit back: every free
// candidate (x5, x6, x7, x9) breaks its vertex, and the cheapest is to undo x5, which leaves the
// vertex {x5, x9} with no free type and a sum of 1 instead of 2: failure. The solution lowers x6
// instead and repairs its vertex through x4 on the other loop - a two-step look-ahead that the
// greedy loop does not have, and exactly what the integer program sees at once.
namespace {
SW::internal::Verification_problem pigeonhole_trap()
{
  using namespace SW::internal;
  Verification_problem p;
  const double angles[10] = {170, 130, 120, 180, 180, 140, 130, 130, 180, 130};
  for(int i = 0; i < 10; ++i) {
    Vp_variable v;
    v.angle = angles[i];
    v.initial = v.value = SW::type_value(SW::classify_angle(angles[i]).type);
    v.loop = i / 5;
    p.vars.push_back(v);
  }
  p.loops.resize(2);
  for(std::size_t i = 0; i < 10; ++i) p.loops[i / 5].vars.push_back(i);
  p.loops[0].goal = p.loops[1].goal = 4;
  const std::vector<std::pair<std::vector<std::size_t>, int>> vx = {
    {{2}, 1}, {{4, 6}, 1}, {{8}, 1}, {{0, 3}, 2}, {{7}, 1}, {{5, 9}, 2}, {{1}, 0}};
  for(const auto& e : vx) {
    Vp_constraint c;
    c.vars = e.first;
    c.goal = e.second;
    for(std::size_t i : c.vars) p.vars[i].vertex = p.vertices.size();
    p.vertices.push_back(c);
  }
  return p;
}
} // namespace

BOOST_AUTO_TEST_CASE(pigeonhole_fails_integer_program_solves)
{
  using namespace SW::internal;
  Verification_problem p = pigeonhole_trap();
  BOOST_CHECK(!p.satisfied());
  Verification_problem a = p;
  Vp_failure f = solve_pigeonhole(a);
  BOOST_CHECK(f.failed());
  BOOST_CHECK(f.vertices == std::vector<std::size_t>({5}));  // the vertex {x5, x9}
  BOOST_CHECK_EQUAL(a.vars[5].value, 0);                     // x5 was given back
#ifdef CGAL_USE_GLPK
  Verification_problem b = p;
  BOOST_REQUIRE(solve_verification_ip(b, std::vector<char>(), std::vector<char>()));
  BOOST_CHECK(b.satisfied());
  const int expected[10] = {1, 0, 1, 1, 1, 1, 0, 1, 1, 1};
  for(int i = 0; i < 10; ++i) BOOST_CHECK_EQUAL(b.vars[i].value, expected[i]);
  // minimal total fuzziness added: x0 170->End 70/45, x1 130->Side 10/45, x3, x4 180->End 90/45
  // each, x5 140->End 10/45, x6 130->Side 10/45, x8 180->End 90/45
  BOOST_CHECK_CLOSE(b.total_cost(), (70 + 10 + 90 + 90 + 10 + 10 + 90) / 45.0, 1e-6);
#endif
  // the user's way out without the integer program (Shepherd et al. 2000, §2.2.1 step 5: "it is usually easy
  // for him to set the correct ... types by hand"): x6 set hard to Side
  Verification_problem c = p;
  c.vars[6].hard = true;
  c.vars[6].value = 0;
  BOOST_CHECK(!solve_pigeonhole(c).failed());
  BOOST_CHECK(c.satisfied());
  BOOST_CHECK_EQUAL(c.vars[6].value, 0);
}

// ---------------------------------------------------------------------------------------------
// An impossible request: the block with a sideways through hole (along x), swept from the top S3
// to the bottom S4. The holed faces S1 (x = 0) and S7 (x = 4) become linking surfaces whose hole
// loop (the circle, one vertex) would have to sum to -4: a single vertex reaches -2 at most.
BOOST_AUTO_TEST_CASE(impossible_request_sideways_through_hole)
{
  const std::string f = "geo/verify/sideways_hole.msh";
  SW::Verification_result r = verify(f, 3, {3}, {4});
  BOOST_TEST_MESSAGE(r.sweep.reason);
  BOOST_CHECK(!r.ok);
  BOOST_CHECK_EQUAL(r.sweep.scheme, SW::Volume_scheme::NOT_SWEEPABLE);
  BOOST_CHECK_EQUAL(r.sweep.variety, SW::Sweep_variety::NONE);
  BOOST_CHECK(contains(r.sweep.reason, "loop 1 must sum to -4"));
  BOOST_CHECK(contains(r.sweep.reason, "surface 1 ") || contains(r.sweep.reason, "surface 7 "));
  BOOST_CHECK(!r.conflict_surfaces.empty());
  for(int s : r.conflict_surfaces) BOOST_CHECK(s == 1 || s == 7);
  BOOST_CHECK(contains(SW::to_json(r), "\"verified\":false"));
  BOOST_CHECK(contains(SW::to_json(r), "\"conflict\":{\"surfaces\":["));
  // the same block swept along the hole (x) is fine
  SW::Verification_result x = verify(f, 3, {1}, {7});
  BOOST_CHECK(x.ok);
  BOOST_CHECK(x.sweep.linking == std::vector<int>({2, 3, 4, 5, 6}));
}

// ---------------------------------------------------------------------------------------------
// Bad requests: clear errors naming the ids; nothing else changes.
BOOST_AUTO_TEST_CASE(bad_requests)
{
  const std::string f = "geo/verify/tangent_edge.msh";
  auto message = [&](const std::vector<int>& s, const std::vector<int>& t, const SW::Verification_settings& st) {
    try {
      verify(f, 1, s, t, st);
    } catch(const SW::Input_error& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  SW::Verification_settings none;
  BOOST_CHECK(contains(message({99}, {4}, none), "surface 99 named as a source is not a surface of volume 1"));
  BOOST_CHECK(contains(message({5}, {77}, none), "surface 77 named as a target is not a surface of volume 1"));
  BOOST_CHECK(contains(message({5, 3}, {3, 4}, none), "surface 3 is named both source and target"));
  BOOST_CHECK(contains(message({}, {4}, none), "no source surface"));
  // contradictory hard types: P3 on S1 is where the fillet meets the top; S1 is the only linking
  // surface there (2 quadrilaterals: Side), so End is impossible
  SW::Verification_settings st;
  st.vertex_types[std::make_pair(1, 3)] = Angle_type::END;
  std::string m = message({5, 3}, {4}, st);
  BOOST_TEST_MESSAGE(m);
  BOOST_CHECK(contains(m, "contradictory hard vertex types: vertex 3 on surface 1 = end"));
  // a hard curve type that the roles forbid: C9 joins the two sources S3 and S5
  SW::Verification_settings sc;
  sc.curve_types[9] = Angle_type::END;
  BOOST_CHECK(contains(message({5, 3}, {4}, sc), "curve 9 between surfaces 3 and 5 is set hard to end"));
  // settings on entities the volume does not have
  SW::Verification_settings sv;
  sv.vertex_types[std::make_pair(2, 3)] = Angle_type::END;  // vertex 3 is not on surface 2
  BOOST_CHECK(contains(message({5, 3}, {4}, sv), "vertex 3 on surface 2, but the vertex is not on that surface"));
  SW::Verification_settings sx;
  sx.curve_types[1234] = Angle_type::END;
  BOOST_CHECK(contains(message({5, 3}, {4}, sx), "curve 1234"));
  // the command-line specs (--vertex-type 1:1=end ...) are parsed and checked by sweep_detect
  // (test/cli/run_cli.cmake)
}

// ---------------------------------------------------------------------------------------------
// Detection that falls back on verification (Shepherd et al. 2000, §6, first paragraph).
BOOST_AUTO_TEST_CASE(detection_with_verification_generated_models)
{
  {
    const SW::Faceted_brep& b = model("geo/verify/rounded_block.msh");
    std::vector<SW::Verified_volume_detection> r = SW::detect_sweeps_with_verification(b);
    BOOST_REQUIRE_EQUAL(r.size(), 1u);
    BOOST_CHECK(!r[0].automatic.has_sweep());
    BOOST_CHECK(r[0].by_verification);
    BOOST_TEST_MESSAGE(r[0].detection.sweep << " via " << r[0].candidate.origin);
    // x, y and z all work with 16 tangent curves forced to End; the first direction tried wins
    // (an axis of the largest planar face, the top or bottom: z)
    BOOST_CHECK_EQUAL(r[0].detection.sweep.variety, SW::Sweep_variety::MANY_TO_MANY);
    BOOST_CHECK(r[0].detection.sweep.linking == std::vector<int>({1, 2, 5, 8, 13, 16, 21, 24}));
    BOOST_CHECK_EQUAL(r[0].verification.adjusted_curve_types, 16u);
    BOOST_CHECK_EQUAL(r[0].verification.adjusted_vertex_types, 0u);
    BOOST_CHECK(r[0].candidates_verified >= 3u);
    for(const auto& s : r[0].verification.surfaces)
      if(s.role != SW::Sweep_role::LINKING) BOOST_CHECK_EQUAL(s.firmness, Firmness::SOFT);  // chosen by the tool
  }
  {
    const SW::Faceted_brep& b = model("geo/verify/curved_link.msh");
    std::vector<SW::Verified_volume_detection> r = SW::detect_sweeps_with_verification(b);
    BOOST_CHECK(r[0].by_verification);
    BOOST_CHECK(r[0].detection.sweep.sources == std::vector<int>({3}));
    BOOST_CHECK(r[0].detection.sweep.targets == std::vector<int>({5}));
    BOOST_CHECK_EQUAL(r[0].verification.adjusted_vertex_types, 2u);
  }
  {
    // detection already finds a sweep: verification is not asked
    const SW::Faceted_brep& b = model("geo/verify/tangent_edge.msh");
    std::vector<SW::Verified_volume_detection> r = SW::detect_sweeps_with_verification(b);
    BOOST_CHECK(!r[0].by_verification);
    BOOST_CHECK_EQUAL(r[0].candidates_tried, 0u);
    BOOST_CHECK(r[0].detection.sweep == r[0].automatic);
  }
}

// ---------------------------------------------------------------------------------------------
// Forged sweeps need a geometric argument (check_forged_sweep.h): a bound on how far each adjusted
// type is from its measured angle, a bound per surface, and linking strips without a fold.
// Models: data/geo/forging/*.geo.
BOOST_AUTO_TEST_CASE(forged_sweeps_need_a_geometric_argument)
{
  auto detect = [](const std::string& f) {
    std::vector<SW::Verified_volume_detection> r = SW::detect_sweeps_with_verification(model(f));
    BOOST_REQUIRE_EQUAL(r.size(), 1u);
    BOOST_TEST_MESSAGE(f << ": " << r[0].detection.sweep << "; suggestion " << r[0].detection.suggestion);
    return r[0];
  };
  {
    // a hemisphere on a cube face: verification makes the dome and the top face one source across
    // the 262 degree fold (curve 10) - refused, kept as a suggestion
    SW::Verified_volume_detection r = detect("geo/forging/hemisphere_on_cube.msh");
    BOOST_CHECK(!r.automatic.has_sweep());
    BOOST_CHECK(!r.by_verification);
    BOOST_CHECK(!r.detection.sweep.has_sweep());
    BOOST_CHECK(!r.check.accepted);
    BOOST_CHECK(contains(r.check.reason, "curve 10 (between surfaces 3 and 7) measures 262.4 degrees but was forged to side"));
    BOOST_CHECK(r.detection.suggestion.forged);
    BOOST_CHECK(r.detection.suggestion.sources == std::vector<int>({3, 7}));
    BOOST_CHECK(r.detection.suggestion.targets == std::vector<int>({5}));
    BOOST_REQUIRE_EQUAL(r.detection.adjusted_types.size(), 1u);
    BOOST_CHECK_EQUAL(r.detection.adjusted_types[0].curve, 10);
    BOOST_CHECK_EQUAL(r.detection.adjusted_types[0].from, Angle_type::CORNER);
    BOOST_CHECK_EQUAL(r.detection.adjusted_types[0].to, Angle_type::SIDE);
    BOOST_CHECK(contains(r.detection.sweep.reason, "reported as a suggestion only"));
  }
  {
    // a body with wings, tailplane, fin, a canopy and two spherical nacelles: verification forges
    // 68 curve types into one sweep with 30 sources and a single target (the canopy S26) - refused
    // at the first 270 degree junction forged to Side
    SW::Verified_volume_detection r = detect("geo/forging/wing_body.msh");
    BOOST_CHECK(!r.by_verification);
    BOOST_CHECK(!r.detection.sweep.has_sweep());
    BOOST_CHECK(r.detection.suggestion.has_sweep());
    BOOST_CHECK_EQUAL(r.detection.suggestion.sources.size(), 30u);
    BOOST_CHECK(r.detection.suggestion.targets == std::vector<int>({26}));
    BOOST_CHECK_EQUAL(r.verification.adjusted_curve_types, 68u);
    BOOST_CHECK(r.check.max_type_deviation > 85.0);
  }
  {
    // a cube with its four top edges chamfered at 45 degrees: the bevels' 135 degree curves sit on
    // the border of the fuzzy ranges; the forged sweep is accepted
    SW::Verified_volume_detection r = detect("geo/forging/chamfered_cube.msh");
    BOOST_CHECK(r.by_verification);
    BOOST_CHECK(r.check.accepted);
    BOOST_CHECK(r.detection.sweep.forged);
    BOOST_CHECK(r.check.max_type_deviation <= 67.5);
    BOOST_CHECK_EQUAL(r.detection.sweep.variety, SW::Sweep_variety::MANY_TO_MANY);
    BOOST_CHECK(r.detection.sweep.sources == std::vector<int>({1, 3}));
    BOOST_CHECK(r.detection.sweep.targets == std::vector<int>({6, 10}));
  }
  {
    // the rounded block: 16 tangencies (158.8-166 degrees with this triangulation, within the
    // fillets' own facet bend) forced to End by the paper's rule, nothing else: accepted
    SW::Verified_volume_detection r = detect("geo/verify/rounded_block.msh");
    BOOST_CHECK(r.by_verification);
    BOOST_CHECK(r.check.accepted);
    BOOST_CHECK_EQUAL(r.check.tangencies, 16u);
    // the strip test walked the two vertical curves of each of the 8 linking surfaces
    BOOST_CHECK_EQUAL(r.check.strip_curves, 16u);
    BOOST_CHECK_EQUAL(r.check.max_type_deviation, 0.0);
    BOOST_CHECK_EQUAL(r.detection.adjusted_types.size(), 16u);
  }
  {
    // the curved linking surface: two 140 degree corners made End (50 degrees off) and the two
    // planar linking faces' 140 degree curves to the tilted target: accepted
    SW::Verified_volume_detection r = detect("geo/verify/curved_link.msh");
    BOOST_CHECK(r.by_verification);
    BOOST_CHECK(r.check.accepted);
    BOOST_CHECK_CLOSE(r.check.max_type_deviation, 50.1, 2.0);
    BOOST_CHECK(r.check.max_surface_change < 1.0);
    // detect_assembly() gives the accepted volume's own linking surface (1) the forged corner
    // types' scheme, map, which the meshing reads; by its angles alone it is paved
    const SW::Faceted_brep& b = model("geo/verify/curved_link.msh");
    const SW::Index s1 = b.surface_index(1);
    BOOST_CHECK_EQUAL(SW::classify_surfaces(b)[s1].scheme, SW::Surface_scheme::PAVE);
    const SW::Assembly_detection a = SW::detect_assembly(b);
    BOOST_CHECK(a.verified == std::vector<int>({3}));
    BOOST_CHECK_EQUAL(a.detection.surfaces[s1].scheme, SW::Surface_scheme::MAP);
  }
  // the strip test: the curved link's verified sweep with one linking surface turned round (its
  // source side flipped) runs against the others and is refused as a fold
  {
    const SW::Faceted_brep& b = model("geo/verify/curved_link.msh");
    SW::Verification_result r = SW::verify_sweep(b, 0, {3}, {5});
    BOOST_REQUIRE(r.ok);
    BOOST_CHECK(SW::check_forged_sweep(b, 0, r).accepted);
    for(auto& s : r.surfaces)
      if(s.surface == 2) s.source_side = 1 - s.source_side;
    SW::Forged_sweep_check c = SW::check_forged_sweep(b, 0, r);
    BOOST_CHECK(!c.accepted);
    BOOST_CHECK(contains(c.reason, "against the mean sweep direction of the volume (a fold)"));
  }
  // the same tests with a tighter per-type bound refuse the curved link
  {
    const SW::Faceted_brep& b = model("geo/verify/curved_link.msh");
    SW::Verification_settings st;
    st.max_type_deviation = 45.0;
    SW::Verified_volume_detection r = SW::detect_sweep_with_verification(b, 0, SW::classify_surfaces(b), st);
    BOOST_CHECK(!r.by_verification);
    BOOST_CHECK(contains(r.check.reason, "more than 45.0"));
  }
  // the JSON marks forged sweeps and suggestions
  {
    const SW::Faceted_brep& b = model("geo/forging/hemisphere_on_cube.msh");
    std::ostringstream os;
    SW::write_json(os, b, SW::detect_assembly(b));
    BOOST_CHECK(contains(os.str(), "\"suggestion\":{\"id\":3,\"scheme\":\"sweep\",\"variety\":\"many_to_one\",\"sources\":[3,7],"
                                   "\"targets\":[5],\"linking\":[1,2,4,6],\"reason\":\"\",\"forged\":true,\"adjusted_types\":"
                                   "[{\"curve\":10,\"angle\":262.4,\"from\":\"corner\",\"to\":\"side\"}]}"));
  }
}

// ---------------------------------------------------------------------------------------------
// Real models (data/cad, licences in data/cad/LICENSES.md). Every volume that detect_sweep()
// refuses is refused by detection with verification too; where verification forges a sweep, the
// geometric test refuses it and it is only a suggestion. The reasons, model by model:
//  (a) no straight sweep exists at all: spheres, tori and quarter tori (primitives V1 V4 V19 V48
//      V53, s16o_torus, n10o_qtorus_cyl: at best a rotational sweep, and our candidates are
//      straight axes), crossing holes in two or three directions (threeholecube,
//      s08o_cross_cyls_dr), BSpline slices (t20 V1 V2 V3 V5: verification forges a sweep along y
//      by making a 111 degree curve between two sources Side, 69 degrees off: refused);
//  (b) a feature in a second direction (i11o_s1, i14o_s7, i23o_s31, S39: "decomposable into 2+
//      sweeps"; primitives V56, a wedge cut in two directions): in every candidate direction some
//      linking surface carries a hole loop (a hole or boss wall seen sideways, as in sideways_hole
//      above) whose few vertices cannot make the turning sum -4, or a loop that no type assignment
//      brings to 4 - which forging types cannot fix, only decomposition;
//  (c) dice (meshkit): it is our rounded_block with spherical pips on every face; the pips on the
//      four linking faces are one-vertex hole loops, so (b) again. Without the pips it is
//      accepted (rounded_block_top_layer_to_bottom_layer).
// i15o_s8 is swept by detection itself (doc/detection.md, "i15o_s8").
BOOST_AUTO_TEST_CASE(real_models_refused_before_and_after_step_4)
{
  struct Case { const char* file; std::vector<int> volumes; const char* must_mention; bool suggestion; };
  const std::vector<Case> cases = {
    {"meshkit/msh/dice.msh", {1}, "", false},
    {"hexme/msh/i11o_s1.msh", {1}, "must sum to -4", false},
    {"hexme/msh/i14o_s7.msh", {1}, "", false},
    {"hexme/msh/i23o_s31.msh", {1}, "", false},
    {"mambo/msh/S39.msh", {1}, "", false},
    {"meshkit/msh/threeholecube.msh", {1}, "", false},
    {"hexme/msh/s08o_cross_cyls_dr.msh", {1}, "", false},
    {"hexme/msh/n10o_qtorus_cyl.msh", {1}, "", false},
    {"hexme/msh/s16o_torus.msh", {1}, "", false},
    {"gmsh/msh/tutorials/t20.msh", {1, 2, 3, 5}, "forged to side", true},
    {"gmsh/msh/examples/boolean/primitives.msh", {1, 4, 19, 48, 53, 56}, "", false},
  };
  int checked = 0;
  for(const Case& c : cases) {
    SW::Faceted_brep b = SW::read_gmsh(data + "cad/" + c.file);
    std::vector<SW::Surface_classification> sc = SW::classify_surfaces(b);
    for(int vid : c.volumes) {
      SW::Index v = b.volume_index(vid);
      BOOST_REQUIRE(v != SW::invalid_index);
      SW::Verified_volume_detection r = SW::detect_sweep_with_verification(b, v, sc);
      BOOST_TEST_MESSAGE(c.file << " V" << vid << ": " << r.candidates_tried << " candidates; "
                                << r.detection.sweep.reason.substr(0, 300));
      BOOST_CHECK_MESSAGE(!r.automatic.has_sweep(), c.file << " V" << vid << " is now detected: revisit this test");
      BOOST_CHECK_MESSAGE(!r.by_verification, c.file << " V" << vid << " is now accepted by verification: "
                                                     << r.detection.sweep << " via " << r.candidate.origin);
      BOOST_CHECK(!r.detection.sweep.has_sweep());
      BOOST_CHECK_EQUAL(r.detection.suggestion.has_sweep(), c.suggestion);
      if(!c.suggestion) BOOST_CHECK_EQUAL(r.candidates_verified, 0u);
      // the reason quotes the first candidate's failure, or the geometric test's
      if(*c.must_mention) BOOST_CHECK(contains(r.detection.sweep.reason, c.must_mention));
      if(r.candidates_tried > 0)
        BOOST_CHECK(contains(r.detection.sweep.reason,
                             c.suggestion ? "reported as a suggestion only" : "sweep verification refused all"));
      ++checked;
    }
  }
  BOOST_CHECK_EQUAL(checked, 19);
}
