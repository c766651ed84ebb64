// Tests of the surface meshing stages (interval assignment, curve meshes, structured linking
// meshes, all-quad sources, morphed targets, writers) on the repository's models: data/geo (our
// gmsh models, data/geo/meshing for this stage) and data/cad (public CAD models, licences in
// data/cad/LICENSES.md). Every one-to-one sweepable volume must get: every bounding surface
// all-quad, conformal along every curve (each mesh edge of the volume boundary used exactly twice),
// every node on the input triangulation, no folded or inverted quad (scaled Jacobian at every
// corner against the input triangle nearest to the corner, in the surface's own orientation),
// and a minimum scaled Jacobian of at least 0.3.
#define BOOST_TEST_MODULE meshing_surfaces
#include <boost/test/unit_test.hpp>

#include <CGAL_sweep/IO/read_gmsh.h>
#include <CGAL_sweep/IO/write_gmsh_mesh.h>
#include <CGAL_sweep/IO/write_vtu.h>
#include <CGAL_sweep/detect_assembly.h>
#include <CGAL_sweep/mesh_surfaces.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <memory>
#include <set>
#include <sstream>

namespace SW = CGAL::Sweep;

namespace {

const std::string data = CGAL_SWEEP_DATA_DIR "/";

struct Meshed
{
  SW::Faceted_brep brep;
  SW::Assembly_detection detection;
  SW::Surface_meshing result;
};

const Meshed& meshed(const std::string& file)
{
  static std::map<std::string, std::unique_ptr<Meshed>> cache;
  auto& m = cache[file];
  if(!m) {
    m.reset(new Meshed);
    m->brep = SW::read_gmsh(data + file);
    m->detection = SW::detect_assembly(m->brep);
    m->result = SW::mesh_surfaces(m->brep, m->detection);
  }
  return *m;
}

double diagonal(const SW::Faceted_brep& b)
{
  return SW::default_mesh_size(b) * 20;
}

// Checks one meshed volume; returns its minimum corner scaled Jacobian.
double check_volume(const Meshed& M, const SW::Swept_volume_surfaces& v)
{
  const SW::Faceted_brep& b = M.brep;
  const SW::Sweep_mesh& mesh = M.result.mesh;
  const SW::Index vi = b.volume_index(v.volume);
  BOOST_REQUIRE(vi != SW::invalid_index);
  const double tol = 1e-6 * diagonal(b);
  std::map<std::pair<SW::Mesh_node_index, SW::Mesh_node_index>, int> uses;
  double min_sj = 1;
  for(const auto& vs : b.volumes[vi].surfaces) {
    const int sid = b.surfaces[vs.surface].id;
    const SW::Sweep_mesh::Surface_patch* p = mesh.surface(sid);
    BOOST_REQUIRE_MESSAGE(p != nullptr, "volume " << v.volume << ": surface " << sid << " has no mesh");
    BOOST_CHECK_MESSAGE(!p->quads.empty(), "surface " << sid << " has no quad");
    SW::internal::Meshed_surface_geometry geo(b, vs.surface);
    for(const auto& q : p->quads) {
      for(int k = 0; k < 4; ++k) {
        SW::Mesh_node_index a = q[k], c = q[(k + 1) % 4];
        BOOST_CHECK(a != c);
        ++uses[std::make_pair((std::min)(a, c), (std::max)(a, c))];
        // on the triangulation of this surface
        const auto& x = mesh.nodes[a];
        BOOST_CHECK_MESSAGE(geo.distance(x) <= tol, "surface " << sid << ": node " << a << " is " << geo.distance(x)
                                                                 << " off the triangulation");
        // corner scaled Jacobian against the nearest triangle's normal (surface orientation)
        const auto e1 = mesh.nodes[q[(k + 1) % 4]] - x, e2 = mesh.nodes[q[(k + 3) % 4]] - x;
        const double l = std::sqrt(e1.squared_length() * e2.squared_length());
        const double j = l > 0 ? CGAL::cross_product(e1, e2) * geo.normal_at(x) / l : 0;
        min_sj = (std::min)(min_sj, j);
      }
    }
  }
  for(const auto& u : uses)
    BOOST_CHECK_MESSAGE(u.second == 2, "volume " << v.volume << ": mesh edge " << u.first.first << "-" << u.first.second
                                                 << " used " << u.second << " time(s)");
  BOOST_CHECK_MESSAGE(min_sj > 0, "volume " << v.volume << ": folded or inverted quad (scaled Jacobian " << min_sj << ")");
  // layers: loops of equal length on every layer, layer 0 on the source, the last on the target
  BOOST_REQUIRE_EQUAL(v.layer_loops.size(), v.layers + 1);
  BOOST_CHECK(v.layers >= 1);
  const SW::Index ts = b.surface_index(v.target);
  std::set<SW::Mesh_node_index> target_nodes;
  for(const auto& L : b.surfaces[ts].loops) {
    auto n = M.result.curves.loop_nodes(L);
    target_nodes.insert(n.begin(), n.end());
  }
  for(const auto& layer : v.layer_loops) {
    BOOST_REQUIRE_EQUAL(layer.size(), v.layer_loops[0].size());
    for(std::size_t l = 0; l < layer.size(); ++l) BOOST_CHECK_EQUAL(layer[l].size(), v.layer_loops[0][l].size());
  }
  for(const auto& L : v.layer_loops.back())
    for(SW::Mesh_node_index n : L) BOOST_CHECK(target_nodes.count(n));
  return min_sj;
}

// Every one-to-one volume of the model is meshed, `expected` of them, each passing check_volume
// with a minimum scaled Jacobian of at least `min_quality`.
void check_model(const std::string& file, std::size_t expected, double min_quality = 0.3)
{
  BOOST_TEST_CONTEXT(file)
  {
    const Meshed& M = meshed(file);
    BOOST_REQUIRE_MESSAGE(M.result.intervals.feasible, M.result.intervals.message);
    std::set<int> one_to_one, done;
    for(const auto& vd : M.detection.detection.volumes)
      if(vd.sweep.variety == SW::Sweep_variety::ONE_TO_ONE) one_to_one.insert(vd.sweep.volume);
    for(const auto& v : M.result.volumes) done.insert(v.volume);
    BOOST_CHECK_EQUAL(done.size(), expected);
    for(int v : one_to_one) BOOST_CHECK_MESSAGE(done.count(v), "one-to-one volume " << v << " was not meshed");
    for(const auto& v : M.result.volumes) {
      double q = check_volume(M, v);
      BOOST_CHECK_MESSAGE(q >= min_quality, "volume " << v.volume << ": min scaled Jacobian " << q << " < " << min_quality);
    }
    for(const auto& r : M.result.surfaces) BOOST_CHECK_MESSAGE(r.meshed, "surface " << r.surface << ": " << r.reason);
  }
}

} // namespace

BOOST_AUTO_TEST_SUITE(surface_meshes)

BOOST_AUTO_TEST_CASE(generated_models)
{
  check_model("geo/box.msh", 1);
  check_model("geo/cylinder.msh", 1);
  check_model("geo/box_through_hole.msh", 1);
  check_model("geo/extruded_profile.msh", 1);
  check_model("geo/extruded_profile_cs025.msh", 1);
  check_model("geo/revolved_profile.msh", 1);  // 120 degrees: the hole wall is a torus section
}

BOOST_AUTO_TEST_CASE(meshing_models)
{
  check_model("geo/meshing/plate_three_holes.msh", 1);
  check_model("geo/meshing/l_profile.msh", 1);  // reflex corner, oblique sweep
  check_model("geo/meshing/tube.msh", 1);        // annular (periodic) caps
  check_model("geo/meshing/stacked_cylinders.msh", 2);
}

// A one-to-one volume whose caps' sharpest corners differ: the sharper cap is paved (its corner
// of angle a caps any quad mesh at sin a, which the paver reaches) and its mesh is morphed onto the
// blunter cap, whichever of them is the sweep's target.
BOOST_AUTO_TEST_CASE(the_cap_with_the_sharper_corner_is_paved_and_the_other_morphed)
{
  struct Case
  {
    std::string file;
    int sharp, blunt;       // surface ids
    double corner_degrees;  // the sharp cap's sharpest corner
  };
  for(const Case& c : {Case{"geo/meshing/triangle_loft.msh", 5, 4, 20}, Case{"cad/hexme/msh/n04o_transition_prism.msh", 5, 3, 15}})
    BOOST_TEST_CONTEXT(c.file)
    {
      const double bound = std::sin(c.corner_degrees * CGAL_PI / 180);
      check_model(c.file, 1, (std::min)(0.3, bound - 1e-3));  // 0.3 where the corners allow it
      const Meshed& M = meshed(c.file);
      const SW::Sweep_scheme& sw = M.detection.detection.volumes.at(0).sweep;
      BOOST_TEST(sw.targets.at(0) == c.sharp);  // the sweep still runs from the blunt cap
      const SW::Surface_mesh_report* s = M.result.report(c.sharp);
      const SW::Surface_mesh_report* b = M.result.report(c.blunt);
      BOOST_REQUIRE(s != nullptr);
      BOOST_REQUIRE(b != nullptr);
      BOOST_TEST(std::string(SW::to_string(s->method)) == "pave");
      BOOST_TEST(std::string(SW::to_string(b->method)) == "morph");
      BOOST_TEST(s->quads == b->quads);
      BOOST_TEST(s->min_scaled_jacobian <= bound + 1e-3);
      BOOST_TEST(s->min_scaled_jacobian > bound - 1e-3);
      BOOST_TEST(b->min_scaled_jacobian > 0.29);  // 0.309 and 0.472 (paving the blunt cap left 0.305 and 0.258 on the sharp one)
    }
}

BOOST_AUTO_TEST_CASE(cad_models)
{
  check_model("cad/meshkit/msh/brick.msh", 1);
  check_model("cad/meshkit/msh/brickHole.msh", 1);
  check_model("cad/meshkit/msh/cylcube.msh", 2);
  check_model("cad/meshkit/msh/three_bricks.msh", 3);
  check_model("cad/meshkit/msh/assygen_default.msh", 4);
  check_model("cad/mambo/msh/B0.msh", 1);
  check_model("cad/hexme/msh/s01o_cube.msh", 1);
  check_model("cad/hexme/msh/s02o_prism.msh", 1);
  check_model("cad/hexme/msh/s03o_pentagon.msh", 1);
  // n04o_transition_prism (a loft from a triangle with 50-degree to one with 15-degree corners):
  // the_cap_with_the_sharper_corner_is_paved_and_the_other_morphed
}

// Sweeps along curved paths: the layer count across a periodic linking surface follows the length
// of the sweep path (area / mean loop length), not the straight distance between the end loops,
// which is a fraction of it on a bent tube (one sixth on gmsh's helix pipe, a third on a ring
// revolved 270 degrees); a quad measured against the surface under its corners, not the closest
// point of its centroid, which lies inside a thin tube.
void check_layers(const std::string& file, int volume, double path_length)
{
  BOOST_TEST_CONTEXT(file << ", volume " << volume)
  {
    const Meshed& M = meshed(file);
    const SW::Swept_volume_surfaces* v = nullptr;
    for(const auto& x : M.result.volumes)
      if(x.volume == volume) v = &x;
    BOOST_REQUIRE(v != nullptr);
    const double goal = path_length / M.result.intervals.size;
    BOOST_TEST(double(v->layers) >= 0.85 * goal);
    BOOST_TEST(double(v->layers) <= 1.15 * goal);
  }
}

BOOST_AUTO_TEST_CASE(sweeps_along_curved_paths)
{
  // gmsh's pipe: a disk (radius 0.1) and a rounded rectangle swept along a helix (radius 1, one
  // turn rising 1; its spline stops at 19/20 of the turn)
  check_model("cad/gmsh/msh/examples/boolean/pipe.msh", 2);
  check_layers("cad/gmsh/msh/examples/boolean/pipe.msh", 1, std::sqrt(std::pow(2 * M_PI * 0.95, 2) + 0.95 * 0.95));
  // a tube revolved 270 degrees at 1.2 (two periodic torus walls), a square bar revolved 90
  // degrees (mapped cylinder and annulus sectors)
  check_model("geo/meshing/bent_tube.msh", 2);
  check_layers("geo/meshing/bent_tube.msh", 1, 1.2 * 1.5 * M_PI);
  // a round bar bent 90 degrees one way, 90 the other, then 60 out of the plane
  check_model("geo/meshing/s_bend.msh", 3);
  check_layers("geo/meshing/s_bend.msh", 1, M_PI / 2);
  check_layers("geo/meshing/s_bend.msh", 3, 1.2 * M_PI / 3);
  // a D-shaped bar revolved 270 degrees: its half-torus wall is one mapped surface, where the
  // interpolation in 3-D folds and the one in the mean value map onto the square does not
  check_model("geo/meshing/half_torus.msh", 1);
  const Meshed& H = meshed("geo/meshing/half_torus.msh");
  bool map_wall = false;
  for(const auto& r : H.result.surfaces)
    if(r.method == SW::Surface_mesh_method::MAP && r.meshed && r.quads >= 100) {
      map_wall = true;
      BOOST_TEST(r.min_scaled_jacobian > 0.9);
    }
  BOOST_TEST(map_wall);
}

BOOST_AUTO_TEST_CASE(multisweep_caps_are_imprinted_and_unsweepable_volumes_skipped)
{
  // box with a blind hole: sources top (3) and hole floor (8), target bottom (5); the hole's circle
  // is imprinted on the bottom, whose mesh is then the top's and the floor's side by side
  const Meshed& M = meshed("geo/box_blind_hole.msh");
  BOOST_CHECK(M.result.volumes.empty());
  BOOST_CHECK(M.result.skipped.empty());
  BOOST_REQUIRE_EQUAL(M.result.imprinted.size(), 1u);
  const SW::Imprinted_volume& iv = M.result.imprinted[0];
  BOOST_CHECK_EQUAL(iv.volume, 3);
  BOOST_CHECK_EQUAL(iv.pieces.size(), 2u);
  BOOST_CHECK(iv.imprinted_surfaces == std::vector<int>{5});
  for(int id : {3, 5, 8}) {
    const SW::Surface_mesh_report* r = M.result.report(id);
    BOOST_REQUIRE(r != nullptr);
    BOOST_CHECK(r->meshed);
    BOOST_CHECK(r->method == SW::Surface_mesh_method::IMPRINT);
    BOOST_CHECK_GT(r->min_scaled_jacobian, 0.5);
  }
  BOOST_CHECK_EQUAL(M.result.report(5)->quads, M.result.report(3)->quads + M.result.report(8)->quads);
  // the bottom's nodes on the hole's imprint lie on the bottom's triangulation, not on a curve
  std::size_t on_bottom = 0;
  for(const auto& q : M.result.mesh.surface(5)->quads)
    for(auto n : q) on_bottom += M.result.mesh.node_owners[n] == SW::Mesh_node_owner{2, 5};
  BOOST_CHECK_GT(on_bottom, 0u);
  const Meshed& S = meshed("geo/sphere.msh");
  BOOST_REQUIRE_EQUAL(S.result.skipped.size(), 1u);
  BOOST_CHECK(S.result.skipped[0].reason.find("not sweepable") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(shared_surface_meshed_once)
{
  // stacked cylinders: the disk between them is the target of the volume meshed first and the
  // source of the other; its nodes are the same for both volumes
  const Meshed& M = meshed("geo/meshing/stacked_cylinders.msh");
  BOOST_REQUIRE_EQUAL(M.result.volumes.size(), 2u);
  const auto& first = M.result.volumes[0];
  const auto& second = M.result.volumes[1];
  BOOST_CHECK_EQUAL(first.target, second.source);
  std::size_t patches = 0;
  for(const auto& p : M.result.mesh.surfaces) patches += p.id == first.target;
  BOOST_CHECK_EQUAL(patches, 1u);
  BOOST_CHECK(first.layer_loops.back() == second.layer_loops.front());
}

BOOST_AUTO_TEST_CASE(structured_linking_meshes)
{
  // box: 6 map surfaces, every linking grid has the layer count of the sweep
  const Meshed& M = meshed("geo/box.msh");
  BOOST_REQUIRE_EQUAL(M.result.volumes.size(), 1u);
  const auto& v = M.result.volumes[0];
  for(int id : v.linking) {
    const SW::Structured_surface_mesh* g = M.result.structured_mesh(id);
    BOOST_REQUIRE(g != nullptr);
    BOOST_CHECK(!g->periodic);
    BOOST_CHECK(g->ni == v.layers || g->nj == v.layers);
    BOOST_CHECK_EQUAL(M.result.mesh.surface(id)->quads.size(), g->ni * g->nj);
  }
  // cylinder side: periodic, as many columns as curve intervals on its loops
  const Meshed& C = meshed("geo/cylinder.msh");
  const SW::Structured_surface_mesh* g = C.result.structured_mesh(1);
  BOOST_REQUIRE(g != nullptr);
  BOOST_CHECK(g->periodic);
  BOOST_CHECK_EQUAL(g->nj, C.result.volumes.at(0).layers);
  BOOST_CHECK_EQUAL(int(g->ni), C.result.intervals.intervals(C.brep, C.brep.curves[C.brep.surfaces[C.brep.surface_index(1)].loops[0].uses[0].curve].id));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(intervals)

// The solved counts satisfy every surface scheme's constraint and every sweep's chain equality.
// A cap of a many-to-one or many-to-many sweep that bounds one volume is meshed by the
// imprinting: it satisfies a paved surface's constraints whatever its scheme (i15o_s8's caps 4,
// 10, 22 and 23 are mapped, 14 and 16 periodic: their opposite sides or loops differ).
void check_constraints(const std::string& file)
{
  BOOST_TEST_CONTEXT(file)
  {
    const Meshed& M = meshed(file);
    const SW::Faceted_brep& b = M.brep;
    const SW::Interval_assignment& ia = M.result.intervals;
    BOOST_REQUIRE(ia.feasible);
    for(SW::Index c = 0; c < b.curves.size(); ++c) BOOST_CHECK(ia.curve_intervals[c] >= 1);
    const std::vector<int> bounded = SW::internal::bounding_volume_counts(b);
    std::vector<char> imprinted_cap(b.surfaces.size(), 0);
    for(const auto& vd : M.detection.detection.volumes)
      if(vd.sweep.has_sweep() && vd.sweep.variety != SW::Sweep_variety::ONE_TO_ONE)
        for(const std::vector<int>* caps : {&vd.sweep.sources, &vd.sweep.targets})
          for(int id : *caps) imprinted_cap[b.surface_index(id)] = bounded[b.surface_index(id)] == 1;
    for(SW::Index s = 0; s < b.surfaces.size(); ++s) {
      const auto& S = b.surfaces[s];
      const auto& sc = M.detection.detection.surfaces[s];
      if(imprinted_cap[s]) {
        for(const auto& L : S.loops) {
          int a = 0;
          for(const auto& u : L.uses) a += ia.curve_intervals[u.curve];
          BOOST_CHECK_MESSAGE(a % 2 == 0 && a >= 6, "imprinted cap " << S.id << ": loop with " << a << " intervals");
        }
      } else if(sc.scheme == SW::Surface_scheme::MAP || sc.scheme == SW::Surface_scheme::SUBMAP) {
        for(SW::Index l = 0; l < S.loops.size(); ++l) {
          int sum[4] = {0, 0, 0, 0};
          for(std::size_t k = 0; k < S.loops[l].uses.size(); ++k) sum[sc.directions[l][k]] += ia.curve_intervals[S.loops[l].uses[k].curve];
          BOOST_CHECK_MESSAGE(sum[0] == sum[2] && sum[1] == sum[3], "surface " << S.id << ": +i " << sum[0] << " -i " << sum[2]
                                                                             << " +j " << sum[1] << " -j " << sum[3]);
        }
      } else if(sc.scheme == SW::Surface_scheme::PERIODIC && S.loops.size() == 2) {
        int a = 0, c = 0;
        for(const auto& u : S.loops[0].uses) a += ia.curve_intervals[u.curve];
        for(const auto& u : S.loops[1].uses) c += ia.curve_intervals[u.curve];
        BOOST_CHECK_MESSAGE(a == c, "periodic surface " << S.id << ": loops " << a << " and " << c);
        BOOST_CHECK(ia.surface_layers[s] >= 1);
      } else if(sc.scheme == SW::Surface_scheme::PERIODIC) {
        // with holes: the flat loops (all +i, all -i) equal; each hole closes in (i, j), narrower
        // than the flat loops, on rows strictly between them
        int flat[2] = {0, 0}, nflat = 0;
        BOOST_REQUIRE_EQUAL(ia.surface_hole_rows.at(s).size(), S.loops.size());
        for(SW::Index l = 0; l < S.loops.size(); ++l) {
          const auto& d = sc.directions[l];
          int sum[4] = {0, 0, 0, 0};
          for(std::size_t k = 0; k < d.size(); ++k) sum[d[k]] += ia.curve_intervals[S.loops[l].uses[k].curve];
          if(sum[1] == 0 && sum[3] == 0 && (sum[0] == 0 || sum[2] == 0)) {
            flat[sum[0] ? 0 : 1] = sum[0] + sum[2];
            ++nflat;
            BOOST_CHECK_EQUAL(ia.surface_hole_rows[s][l], -1);
            continue;
          }
          BOOST_CHECK_MESSAGE(sum[0] == sum[2] && sum[1] == sum[3], "periodic surface " << S.id << ", hole " << l << ": +i " << sum[0]
                                                                    << " -i " << sum[2] << " +j " << sum[1] << " -j " << sum[3]);
          int row = ia.surface_hole_rows[s][l], lo = row, hi = row;
          for(std::size_t k = 0; k < d.size(); ++k) {
            if(d[k] % 2) row += (d[k] == 1 ? 1 : -1) * ia.curve_intervals[S.loops[l].uses[k].curve];
            lo = (std::min)(lo, row);
            hi = (std::max)(hi, row);
          }
          BOOST_CHECK_MESSAGE(lo >= 1 && hi <= ia.surface_layers[s] - 1, "periodic surface " << S.id << ", hole " << l << ": rows " << lo
                                                                          << " .. " << hi << " of " << ia.surface_layers[s]);
        }
        BOOST_CHECK_EQUAL(nflat, 2);
        BOOST_CHECK_MESSAGE(flat[0] == flat[1], "periodic surface " << S.id << ": flat loops " << flat[0] << " and " << flat[1]);
      } else {  // paved
        for(const auto& L : S.loops) {
          int a = 0;
          for(const auto& u : L.uses) a += ia.curve_intervals[u.curve];
          BOOST_CHECK_MESSAGE(a % 2 == 0 && a >= 6, "paved surface " << S.id << ": loop with " << a << " intervals");
        }
      }
    }
    // chains: every linking surface of a meshed volume spans the same number of layers
    for(const auto& v : M.result.volumes)
      for(int id : v.linking) {
        const SW::Structured_surface_mesh* g = M.result.structured_mesh(id);
        BOOST_REQUIRE(g != nullptr);
        BOOST_CHECK_MESSAGE(g->nj == v.layers || (!g->periodic && g->ni == v.layers),
                            "volume " << v.volume << ": linking surface " << id << " is " << g->ni << " x " << g->nj
                                      << ", the sweep has " << v.layers << " layers");
      }
  }
}

BOOST_AUTO_TEST_CASE(solved_counts_satisfy_the_constraints)
{
  for(const char* f : {"geo/box.msh", "geo/box_through_hole.msh", "geo/extruded_profile.msh", "geo/revolved_profile.msh",
                       "geo/stepped.msh", "geo/box_blind_hole.msh", "geo/meshing/plate_three_holes.msh",
                       "cad/meshkit/msh/assygen_default.msh", "cad/mambo/msh/B0.msh", "cad/hexme/msh/i15o_s8.msh"})
    check_constraints(f);
}

BOOST_AUTO_TEST_CASE(goals_follow_the_size)
{
  const Meshed& M = meshed("geo/box.msh");  // 2 x 2.5 x 3 (diagonal 4.39)
  SW::Interval_options o;
  o.size = 0.25;
  SW::Interval_assignment a = SW::assign_intervals(M.brep, M.detection.detection, o);
  BOOST_REQUIRE(a.feasible);
  for(SW::Index c = 0; c < M.brep.curves.size(); ++c)
    BOOST_CHECK_EQUAL(a.curve_intervals[c], int(std::lround(a.curve_lengths[c] / 0.25)));
}

BOOST_AUTO_TEST_CASE(hard_counts)
{
  const Meshed& M = meshed("geo/box.msh");
  const SW::Faceted_brep& b = M.brep;
  // two opposite curves of a map surface
  const SW::Index s = 0;
  const auto& L = b.surfaces[s].loops[0];
  const auto& dir = M.detection.detection.surfaces[s].directions[0];
  int c0 = 0, c2 = 0;
  for(std::size_t k = 0; k < L.uses.size(); ++k) {
    if(dir[k] == 0) c0 = b.curves[L.uses[k].curve].id;
    if(dir[k] == 2) c2 = b.curves[L.uses[k].curve].id;
  }
  BOOST_REQUIRE(c0 != 0 && c2 != 0);
  SW::Interval_options o;
  o.hard_counts[c0] = 9;
  SW::Interval_assignment a = SW::assign_intervals(b, M.detection.detection, o);
  BOOST_REQUIRE(a.feasible);
  BOOST_CHECK_EQUAL(a.intervals(b, c0), 9);
  BOOST_CHECK_EQUAL(a.intervals(b, c2), 9);
  // conflicting hard counts: the conflict names both curves and the surface between them
  o.hard_counts[c2] = 4;
  SW::Interval_assignment x = SW::assign_intervals(b, M.detection.detection, o);
  BOOST_CHECK(!x.feasible);
  BOOST_CHECK(std::count(x.conflict_curves.begin(), x.conflict_curves.end(), c0) == 1);
  BOOST_CHECK(std::count(x.conflict_curves.begin(), x.conflict_curves.end(), c2) == 1);
  BOOST_CHECK_EQUAL(x.conflict_surfaces.size() + x.conflict_sweeps.size(), 1u);
  if(!x.conflict_surfaces.empty()) BOOST_CHECK_EQUAL(x.conflict_surfaces[0], b.surfaces[s].id);
  BOOST_CHECK(x.message.find("curve " + std::to_string(c0)) != std::string::npos);
  // a curve that does not exist is bad input
  SW::Interval_options bad;
  bad.hard_counts[9999] = 3;
  BOOST_CHECK_THROW(SW::assign_intervals(b, M.detection.detection, bad), SW::Input_error);
  // an infeasible assignment meshes nothing and says why
  SW::Surface_meshing_options mo;
  mo.intervals = o;
  SW::Surface_meshing r = SW::mesh_surfaces(b, M.detection, mo);
  BOOST_CHECK(r.volumes.empty());
  BOOST_REQUIRE_EQUAL(r.skipped.size(), 1u);
  BOOST_CHECK(r.skipped[0].reason.find("interval assignment") != std::string::npos);
}

// A multisweep's caps keep the order of their heights: in stair5_mirrored (five steps over a
// bottom at z = 0, a blind hole whose floor is at z = 0.4 under the first tread at z = 1) the
// floor needs a layer between the bottom's and the tread's, so the first step's wall (curve 1,
// height 1) gets 2 intervals at size 0.87, where its goal is 1.15. A hard count of 1 on that wall
// leaves no room for that layer: the order rows give way (their group is dropped) and the
// assignment stays feasible, as without them, rather than refusing the whole model.
BOOST_AUTO_TEST_CASE(multisweep_caps_keep_their_order)
{
  const Meshed& M = meshed("geo/stairs/stair5_mirrored.msh");
  SW::Interval_options o;
  o.size = 0.87;
  const SW::Interval_assignment a = SW::assign_intervals(M.brep, M.detection.detection, o);
  BOOST_REQUIRE(a.feasible);
  BOOST_CHECK_EQUAL(a.intervals(M.brep, 1), 2);
  o.hard_counts[1] = 1;
  const SW::Interval_assignment h = SW::assign_intervals(M.brep, M.detection.detection, o);
  BOOST_REQUIRE_MESSAGE(h.feasible, h.message);
  BOOST_CHECK_EQUAL(h.intervals(M.brep, 1), 1);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(output)

BOOST_AUTO_TEST_CASE(curve_nodes_by_arc_length)
{
  const Meshed& M = meshed("geo/cylinder.msh");
  const SW::Faceted_brep& b = M.brep;
  for(SW::Index c = 0; c < b.curves.size(); ++c) {
    const auto& n = M.result.curves.curve_nodes[c];
    BOOST_REQUIRE_EQUAL(int(n.size()), M.result.intervals.curve_intervals[c] + 1);
    if(b.curves[c].closed()) BOOST_CHECK_EQUAL(n.front(), n.back());
    // equal chords on a circle sampled by arc length
    double lo = 1e300, hi = 0;
    for(std::size_t k = 0; k + 1 < n.size(); ++k) {
      double d = std::sqrt(CGAL::squared_distance(M.result.mesh.nodes[n[k]], M.result.mesh.nodes[n[k + 1]]));
      lo = (std::min)(lo, d);
      hi = (std::max)(hi, d);
    }
    BOOST_CHECK_LT(hi - lo, 0.02 * hi);
  }
}

BOOST_AUTO_TEST_CASE(deterministic)
{
  const Meshed& M = meshed("geo/box_through_hole.msh");
  SW::Surface_meshing again = SW::mesh_surfaces(M.brep, M.detection);
  BOOST_REQUIRE_EQUAL(again.mesh.nodes.size(), M.result.mesh.nodes.size());
  for(std::size_t k = 0; k < again.mesh.nodes.size(); ++k) BOOST_CHECK(again.mesh.nodes[k] == M.result.mesh.nodes[k]);
  BOOST_CHECK_EQUAL(again.mesh.number_of_quads(), M.result.mesh.number_of_quads());
}

BOOST_AUTO_TEST_CASE(msh_and_vtu_written_and_read_back)
{
  const Meshed& M = meshed("geo/extruded_profile.msh");
  std::ostringstream os;
  SW::write_gmsh_mesh(os, M.brep, M.result.mesh);
  const std::string s = os.str();
  BOOST_CHECK(s.find("$MeshFormat\n4.1 0 8\n") == 0);
  // element blocks: one per surface, type 3 on the input surface tag
  std::istringstream is(s.substr(s.find("$Elements")));
  std::string line;
  std::getline(is, line);
  std::size_t nb, ne, lo, hi;
  is >> nb >> ne >> lo >> hi;
  BOOST_CHECK_EQUAL(nb, M.result.mesh.surfaces.size());
  BOOST_CHECK_EQUAL(ne, M.result.mesh.number_of_quads());
  for(std::size_t k = 0; k < nb; ++k) {
    int dim, tag, type;
    std::size_t n;
    is >> dim >> tag >> type >> n;
    BOOST_CHECK_EQUAL(dim, 2);
    BOOST_CHECK_EQUAL(type, 3);
    BOOST_REQUIRE(M.result.mesh.surface(tag) != nullptr);
    BOOST_CHECK_EQUAL(n, M.result.mesh.surface(tag)->quads.size());
    for(std::size_t i = 0; i < n; ++i) std::getline(is >> std::ws, line);
  }
  std::ostringstream vs;
  SW::write_vtu(vs, M.result.mesh);
  BOOST_CHECK(vs.str().find("NumberOfCells=\"" + std::to_string(M.result.mesh.number_of_quads()) + "\"") != std::string::npos);
  // gmsh reads the file back (when gmsh is installed)
  if(std::system("command -v gmsh > /dev/null 2>&1") == 0) {
    const std::string file = "test_meshing_surfaces_out.msh";
    SW::write_gmsh_mesh(file, M.brep, M.result.mesh);
    const std::string log = "test_meshing_surfaces_out.log";
    int rc = std::system(("gmsh " + file + " -parse_and_exit > " + log + " 2>&1").c_str());
    BOOST_CHECK_EQUAL(rc, 0);
    std::ifstream in(log);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    BOOST_CHECK(text.find("Error") == std::string::npos);
    BOOST_CHECK(text.find(std::to_string(M.result.mesh.number_of_quads()) + " elements") != std::string::npos);
    std::remove(file.c_str());
    std::remove(log.c_str());
  } else
    BOOST_TEST_MESSAGE("gmsh not found: read-back skipped");
}

BOOST_AUTO_TEST_SUITE_END()

// Submapped surfaces (White & Tautges 2000, §2 "Submapped mesh"; Whiteley et al. 1996): L, U and T
// shaped planar faces (linking surfaces of a sweep whose side is split by a staircase curve, and
// the sources of extruded profiles), L-shaped faces on a cylinder (linking surfaces of a rotational
// sweep), and rectangular frames (sources with a hole).
BOOST_AUTO_TEST_SUITE(submapped_surfaces)

// Cells of the (i, j) lattice inside a submapped surface, from the interval counts and the curve
// directions alone: the signed (shoelace) area of each loop walked with one lattice step per
// interval; holes run clockwise and subtract.
long lattice_cells(const Meshed& M, SW::Index s)
{
  const auto& S = M.brep.surfaces[s];
  const auto& sc = M.detection.detection.surfaces[s];
  long twice = 0;
  for(SW::Index l = 0; l < S.loops.size(); ++l) {
    long x = 0, y = 0;
    for(std::size_t k = 0; k < S.loops[l].uses.size(); ++k) {
      const long n = M.result.intervals.curve_intervals[S.loops[l].uses[k].curve];
      const int d = sc.directions[l][k];
      const long nx = x + (d == 0 ? n : d == 2 ? -n : 0), ny = y + (d == 1 ? n : d == 3 ? -n : 0);
      twice += x * ny - nx * y;
      x = nx;
      y = ny;
    }
    BOOST_CHECK_MESSAGE(x == 0 && y == 0, "surface " << S.id << ", loop " << l << " does not close");
  }
  return twice / 2;
}

// One submapped surface of a meshed model: all quads, one per lattice cell, every node on the
// surface's triangulation, oriented like the surface without fold (corner scaled Jacobian against
// the nearest triangle's normal) and at least `min_quality`, its boundary edges exactly the edges
// of its curve meshes (conformal with its neighbours), every inner edge on two quads. Returns the
// minimum corner scaled Jacobian.
double check_submap(const std::string& file, int sid, double min_quality, bool structured_source = false)
{
  double min_sj = 1;
  BOOST_TEST_CONTEXT(file << ", surface " << sid)
  {
    const Meshed& M = meshed(file);
    const SW::Faceted_brep& b = M.brep;
    const SW::Index s = b.surface_index(sid);
    BOOST_REQUIRE(s != SW::invalid_index);
    BOOST_REQUIRE(M.detection.detection.surfaces[s].scheme == SW::Surface_scheme::SUBMAP);
    const SW::Surface_mesh_report* rep = M.result.report(sid);
    BOOST_REQUIRE(rep != nullptr);
    BOOST_REQUIRE_MESSAGE(rep->meshed, rep->reason);
    BOOST_CHECK(rep->method == SW::Surface_mesh_method::SUBMAP);
    const SW::Structured_surface_mesh* g = M.result.structured_mesh(sid);
    BOOST_REQUIRE(g != nullptr);
    BOOST_CHECK(g->submap);
    const SW::Sweep_mesh& mesh = M.result.mesh;
    const SW::Sweep_mesh::Surface_patch* p = mesh.surface(sid);
    BOOST_REQUIRE(p != nullptr);
    const long cells = lattice_cells(M, s);
    BOOST_CHECK(cells > 0);
    BOOST_CHECK_EQUAL(long(p->quads.size()), cells);
    BOOST_CHECK_EQUAL(g->number_of_cells(), p->quads.size());
    SW::internal::Meshed_surface_geometry geo(b, s);
    const double tol = 1e-6 * diagonal(b);
    std::map<std::pair<SW::Mesh_node_index, SW::Mesh_node_index>, int> uses;
    double far = 0;
    for(const auto& q : p->quads) {
      BOOST_CHECK_EQUAL(std::set<SW::Mesh_node_index>(q.begin(), q.end()).size(), 4u);
      for(int k = 0; k < 4; ++k) {
        const SW::Mesh_node_index a = q[k], c = q[(k + 1) % 4];
        ++uses[std::make_pair((std::min)(a, c), (std::max)(a, c))];
        const auto& x = mesh.nodes[a];
        far = (std::max)(far, geo.distance(x));
        const auto e1 = mesh.nodes[q[(k + 1) % 4]] - x, e2 = mesh.nodes[q[(k + 3) % 4]] - x;
        const double l = std::sqrt(e1.squared_length() * e2.squared_length());
        min_sj = (std::min)(min_sj, l > 0 ? CGAL::cross_product(e1, e2) * geo.normal_at(x) / l : -1.0);
      }
    }
    BOOST_CHECK_LE(far, tol);
    BOOST_CHECK_MESSAGE(min_sj > 0, "folded or inverted quad (scaled Jacobian " << min_sj << ")");
    BOOST_CHECK_MESSAGE(min_sj >= min_quality, "min scaled Jacobian " << min_sj << " < " << min_quality);
    std::set<std::pair<SW::Mesh_node_index, SW::Mesh_node_index>> boundary, curves;
    for(const auto& u : uses) {
      BOOST_CHECK(u.second == 1 || u.second == 2);
      if(u.second == 1) boundary.insert(u.first);
    }
    for(const auto& L : b.surfaces[s].loops)
      for(const auto& cu : L.uses) {
        const auto n = M.result.curves.use_nodes(cu);
        for(std::size_t k = 0; k + 1 < n.size(); ++k) curves.insert(std::make_pair((std::min)(n[k], n[k + 1]), (std::max)(n[k], n[k + 1])));
      }
    BOOST_CHECK(boundary == curves);
    // a submapped source is submapped, not paved (no warning that it fell back to paving)
    if(structured_source)
      for(const auto& w : M.result.warnings) BOOST_CHECK(w.find("surface " + std::to_string(sid) + ":") == std::string::npos);
    BOOST_TEST_MESSAGE(file << " surface " << sid << ": " << p->quads.size() << " quads, " << g->ni << " x " << g->nj
                            << " lattice box, min scaled Jacobian " << min_sj);
  }
  return min_sj;
}

// Thresholds: the measured minimum (0.92, 0.98, 0.98, 0.95, 1.00, 0.97; 0.97, 0.94; 1.00, 0.91,
// 0.97) less about 0.05.
BOOST_AUTO_TEST_CASE(planar_l_u_and_t_faces)
{
  check_submap("geo/meshing/stair_box.msh", 3, 0.87);  // L, linking
  check_submap("geo/meshing/stair_box.msh", 4, 0.93);  // L, linking
  check_submap("geo/meshing/u_profile.msh", 1, 0.93, true);
  check_submap("geo/meshing/t_profile.msh", 1, 0.9, true);
  check_submap("geo/meshing/l_profile.msh", 1, 0.95, true);
  check_submap("geo/stairs/stair3.msh", 2, 0.92, true);  // a three-step staircase
}

BOOST_AUTO_TEST_CASE(l_faces_on_a_cylinder)
{
  check_submap("geo/meshing/stair_sector.msh", 1, 0.92);
  check_submap("geo/meshing/stair_sector.msh", 2, 0.89);
}

BOOST_AUTO_TEST_CASE(frames_with_a_hole)
{
  check_submap("cad/meshkit/msh/brickHole.msh", 5, 0.95, true);
  check_submap("cad/meshkit/msh/assygen_default.msh", 3, 0.85, true);  // off-centre hole
  check_submap("geo/revolved_frame.msh", 3, 0.92, true);
}

// Does every loop of submapped surface s walk a simple polygon of the (i, j) lattice with the
// solved counts (each lattice point visited once)?
bool simple_lattice_loops(const Meshed& M, SW::Index s)
{
  const auto& S = M.brep.surfaces[s];
  const auto& sc = M.detection.detection.surfaces[s];
  for(SW::Index l = 0; l < S.loops.size(); ++l) {
    std::set<std::pair<long, long>> seen;
    long x = 0, y = 0;
    for(std::size_t k = 0; k < S.loops[l].uses.size(); ++k) {
      const int d = sc.directions[l][k];
      for(long t = 0; t < M.result.intervals.curve_intervals[S.loops[l].uses[k].curve]; ++t) {
        if(!seen.insert({x, y}).second) return false;
        x += d == 0 ? 1 : d == 2 ? -1 : 0;
        y += d == 1 ? 1 : d == 3 ? -1 : 0;
      }
    }
  }
  return true;
}

// Sums of the solved counts of the curves with the given ids.
int count_of(const Meshed& M, std::initializer_list<int> ids)
{
  int n = 0;
  for(int id : ids) n += M.result.intervals.intervals(M.brep, id);
  return n;
}

// Notches whose depth rounds to the height of the part at the default size (u_deep_notch: one
// notch 1.42 deep in a profile 1.55 high, both 4 intervals by rounding; meander: two notches from
// opposite sides, 3.9 and 4.45 sizes): the facing sides (each notch's bottom and the opposite
// side) stay one interval apart, so the sources stay submapped (a touching lattice polygon used to
// fall back to paving) and the sweep is meshed. HexMe i15o_s8's linking surface 2 (a notch 12.4
// deep in a side 38.4 high whose counts the sweep pulls down to 2) likewise.
BOOST_AUTO_TEST_CASE(facing_sides_of_notches_stay_apart)
{
  for(const char* f : {"geo/meshing/u_deep_notch.msh", "geo/meshing/meander.msh", "geo/meshing/u_profile.msh",
                       "geo/meshing/t_profile.msh", "geo/meshing/l_profile.msh", "geo/meshing/stair_box.msh",
                       "geo/meshing/stair_sector.msh", "geo/stairs/stair3.msh", "cad/hexme/msh/i15o_s8.msh"}) {
    const Meshed& M = meshed(f);
    BOOST_REQUIRE_MESSAGE(M.result.intervals.feasible, f << ": " << M.result.intervals.message);
    for(SW::Index s = 0; s < M.brep.surfaces.size(); ++s)
      if(M.detection.detection.surfaces[s].scheme == SW::Surface_scheme::SUBMAP)
        BOOST_CHECK_MESSAGE(simple_lattice_loops(M, s), f << ": submapped surface " << M.brep.surfaces[s].id
                                                          << " walks a lattice polygon that touches itself");
  }
  // the floor under the notch (u_deep_notch: height curves 2 and 8, notch walls 4 and 6) and the
  // bar on the other side of each notch (meander: height 6 and 12, walls 2, 4, 8, 10)
  const Meshed& U = meshed("geo/meshing/u_deep_notch.msh");
  BOOST_CHECK_GE(count_of(U, {2}) - count_of(U, {4}), 1);
  BOOST_CHECK_GE(count_of(U, {8}) - count_of(U, {6}), 1);
  const Meshed& Z = meshed("geo/meshing/meander.msh");
  for(int wall : {2, 4, 8, 10}) BOOST_CHECK_GE(count_of(Z, {6}) - count_of(Z, {wall}), 1);
  // thresholds: the measured 0.98 and 0.38 less about 0.05 (the meander's floors are a third of
  // the size thick)
  check_submap("geo/meshing/u_deep_notch.msh", 1, 0.93, true);
  check_submap("geo/meshing/meander.msh", 1, 0.33, true);
  check_model("geo/meshing/u_deep_notch.msh", 1);
  check_model("geo/meshing/meander.msh", 1);
  // i15o_s8: surface 2 (the notched side, linking) is a lattice box less its notch: 28 quads
  // (14 while the mapped caps kept their equal opposite sides; 18 quads, 0.886, before every
  // loop of a multisweep's caps had at least 6 intervals: the solution moves with the caps' rows)
  const Meshed& H = meshed("cad/hexme/msh/i15o_s8.msh");
  BOOST_CHECK_GE(count_of(H, {5}) - count_of(H, {7}), 1);  // side height, notch wall
  check_submap("cad/hexme/msh/i15o_s8.msh", 2, 0.85);
  const SW::Sweep_mesh::Surface_patch* p = H.result.mesh.surface(2);
  BOOST_REQUIRE(p != nullptr);
  BOOST_CHECK_EQUAL(p->quads.size(), 28u);
}

// Hard counts that make a notch as deep as its profile: the conflict names the submapped source (its
// simple-loop rows) and both hard counts.
BOOST_AUTO_TEST_CASE(a_notch_that_must_touch_is_a_conflict)
{
  const Meshed& U = meshed("geo/meshing/u_deep_notch.msh");
  SW::Interval_options o;
  o.hard_counts[2] = 4;  // the profile's right side
  o.hard_counts[4] = 4;  // the notch's wall next to it
  const SW::Interval_assignment a = SW::assign_intervals(U.brep, U.detection.detection, o);
  BOOST_CHECK(!a.feasible);
  BOOST_CHECK(std::count(a.conflict_curves.begin(), a.conflict_curves.end(), 2) == 1);
  BOOST_CHECK(std::count(a.conflict_curves.begin(), a.conflict_curves.end(), 4) == 1);
  BOOST_CHECK_MESSAGE(std::count(a.conflict_surfaces.begin(), a.conflict_surfaces.end(), 1) == 1, a.message);
  // one interval of floor is enough
  o.hard_counts[2] = 5;
  const SW::Interval_assignment b = SW::assign_intervals(U.brep, U.detection.detection, o);
  BOOST_REQUIRE_MESSAGE(b.feasible, b.message);
  BOOST_CHECK_EQUAL(b.intervals(U.brep, 8) - b.intervals(U.brep, 6), 1);
}

BOOST_AUTO_TEST_CASE(models_with_submapped_surfaces_are_meshed_end_to_end)
{
  check_model("geo/meshing/stair_box.msh", 1);     // columns cross the staircase between the two L's
  check_model("geo/meshing/stair_sector.msh", 1);
  check_model("geo/meshing/u_profile.msh", 1);
  check_model("geo/meshing/t_profile.msh", 1);
  // the sweep's layers run through both linking L's: every source boundary node has a column
  const Meshed& M = meshed("geo/meshing/stair_box.msh");
  BOOST_REQUIRE_EQUAL(M.result.volumes.size(), 1u);
  const auto& v = M.result.volumes[0];
  std::size_t n = 0;
  for(const auto& L : v.layer_loops[0]) n += L.size();
  std::set<SW::Mesh_node_index> seen;
  for(const auto& layer : v.layer_loops)
    for(const auto& L : layer) seen.insert(L.begin(), L.end());
  BOOST_CHECK_EQUAL(seen.size(), n * (v.layers + 1));  // no node on two layers or two columns
}

// Curve meshes that do not make a simple lattice polygon are refused with the surface and the
// loop named, and leave the mesh as it was.
BOOST_AUTO_TEST_CASE(bad_lattices_are_refused)
{
  const Meshed& M = meshed("geo/meshing/u_profile.msh");
  const SW::Faceted_brep& b = M.brep;
  const SW::Index s = b.surface_index(1);
  const auto& sc = M.detection.detection.surfaces[s];
  const auto& L = b.surfaces[s].loops[0];
  SW::Sweep_mesh mesh = M.result.mesh;
  const std::size_t nodes = mesh.nodes.size();
  SW::Structured_surface_mesh g;
  std::vector<SW::Sweep_mesh::Quad> quads;
  std::string why;
  // one more interval on one +j curve only: the loop does not close
  SW::Curve_meshes cm = M.result.curves;
  SW::Index up = SW::invalid_index, down = SW::invalid_index;
  for(std::size_t k = 0; k < L.uses.size(); ++k) {
    // the notch: the two j curves that do not touch the lattice's bounding box sides
    const auto& c = b.curves[L.uses[k].curve];
    const auto& p = b.points[c.nodes.front()];
    const auto& q = b.points[c.nodes.back()];
    if(std::abs(p.x() - q.x()) < 1e-9 && p.x() > 0.5 && p.x() < 2.5) (sc.directions[0][k] == 1 ? up : down) = L.uses[k].curve;
  }
  BOOST_REQUIRE(up != SW::invalid_index && down != SW::invalid_index);
  auto lengthen = [&](SW::Curve_meshes& m, SW::Index c, int extra) {
    auto& n = m.curve_nodes[c];
    for(int e = 0; e < extra; ++e) n.insert(n.begin() + 1, mesh.add_node(mesh.nodes[n[1]], SW::Mesh_node_owner{1, b.curves[c].id}));
  };
  const std::size_t with_extra = nodes + 1;
  lengthen(cm, up, 1);
  BOOST_CHECK(!SW::mesh_submap_surface(b, s, sc, cm, mesh, g, quads, why));
  BOOST_CHECK_MESSAGE(why.find("submapped surface 1, loop 0 does not close") != std::string::npos, why);
  BOOST_CHECK(quads.empty());
  BOOST_CHECK_EQUAL(mesh.nodes.size(), with_extra);
  // the notch twice as deep (both its sides lengthened): the loop closes but crosses itself
  SW::Curve_meshes deep = M.result.curves;
  int depth = 0;  // more than the U is high
  for(const auto& cu : L.uses) depth += M.result.intervals.curve_intervals[cu.curve];
  lengthen(deep, up, depth);
  lengthen(deep, down, depth);
  BOOST_CHECK(!SW::mesh_submap_surface(b, s, sc, deep, mesh, g, quads, why));
  BOOST_CHECK_MESSAGE(why.find("submapped surface 1") != std::string::npos && why.find("touch or cross") != std::string::npos, why);
  BOOST_CHECK_EQUAL(mesh.nodes.size(), with_extra + 2 * std::size_t(depth));
  // the real curve meshes give the U
  SW::Sweep_mesh again = M.result.mesh;
  BOOST_CHECK(SW::mesh_submap_surface(b, s, sc, M.result.curves, again, g, quads, why));
  BOOST_CHECK_EQUAL(long(quads.size()), lattice_cells(M, s));
  // a frame whose hole is made as wide as the outer loop (its two i curves lengthened): no room
  const Meshed& F = meshed("cad/meshkit/msh/brickHole.msh");
  const SW::Index fs = F.brep.surface_index(5);
  const auto& fc = F.detection.detection.surfaces[fs];
  BOOST_REQUIRE_EQUAL(F.brep.surfaces[fs].loops.size(), 2u);
  const SW::Index hole = fc.outer_loop == 0 ? 1 : 0;
  SW::Sweep_mesh fm = F.result.mesh;
  SW::Curve_meshes wide = F.result.curves;
  int width = 0;
  for(const auto& cu : F.brep.surfaces[fs].loops[fc.outer_loop].uses) width += F.result.intervals.curve_intervals[cu.curve];
  const auto& H = F.brep.surfaces[fs].loops[hole];
  for(std::size_t k = 0; k < H.uses.size(); ++k)
    if(fc.directions[hole][k] % 2 == 0) {
      auto& n = wide.curve_nodes[H.uses[k].curve];
      for(int e = 0; e < width; ++e) n.insert(n.begin() + 1, fm.add_node(fm.nodes[n[1]], SW::Mesh_node_owner{1, 0}));
    }
  const std::size_t before = fm.nodes.size();
  BOOST_CHECK(!SW::mesh_submap_surface(F.brep, fs, fc, wide, fm, g, quads, why));
  BOOST_CHECK_MESSAGE(why.find("submapped surface 5, loop " + std::to_string(hole) + ": the hole") != std::string::npos &&
                          why.find("does not fit") != std::string::npos,
                      why);
  BOOST_CHECK_EQUAL(fm.nodes.size(), before);
}

BOOST_AUTO_TEST_SUITE_END()

// Periodic linking surfaces with holes (Shepherd et al. 2000, §2.2.1), meshed as the submap of a
// periodic lattice: a cylinder wall with a window on its seam (cylinder_window: 36 columns, the
// window 4 x 5 intervals) and with two windows on overlapping levels (cylinder_two_windows). The
// quads are the lattice cells outside the holes, the holes' nodes are none, every hole's rows lie
// strictly between the rims.
BOOST_AUTO_TEST_CASE(periodic_surfaces_with_holes_are_submapped_around)
{
  struct Case { const char* file; int surface; std::size_t holes; double min_quality; };
  for(const Case& c : {Case{"geo/multisweep/cylinder_window.msh", 5, 1, 0.9}, Case{"geo/multisweep/cylinder_two_windows.msh", 11, 2, 0.85}})
    BOOST_TEST_CONTEXT(c.file)
    {
      const Meshed& M = meshed(c.file);
      const SW::Index s = M.brep.surface_index(c.surface);
      BOOST_REQUIRE_EQUAL(M.brep.surfaces[s].loops.size(), 2 + c.holes);
      BOOST_REQUIRE(M.detection.detection.surfaces[s].scheme == SW::Surface_scheme::PERIODIC);
      const SW::Surface_mesh_report* rep = M.result.report(c.surface);
      BOOST_REQUIRE(rep != nullptr);
      BOOST_REQUIRE_MESSAGE(rep->meshed, rep->reason);
      BOOST_CHECK(rep->method == SW::Surface_mesh_method::PERIODIC);
      BOOST_CHECK_GT(rep->min_scaled_jacobian, c.min_quality);
      const SW::Structured_surface_mesh* g = M.result.structured_mesh(c.surface);
      BOOST_REQUIRE(g != nullptr);
      BOOST_CHECK(g->periodic && g->submap);
      BOOST_CHECK_EQUAL(int(g->nj), M.result.intervals.surface_layers[s]);
      std::size_t holes = 0, inner_none = 0;
      for(std::size_t j = 0; j < g->nj; ++j)
        for(std::size_t i = 0; i < g->ni; ++i) holes += !g->has_cell(i, j);
      for(std::size_t j = 1; j < g->nj; ++j)
        for(std::size_t i = 0; i < g->ni; ++i) inner_none += g->at(i, j) == SW::Structured_surface_mesh::none;
      BOOST_CHECK_GT(holes, 0u);
      BOOST_CHECK_EQUAL(rep->quads, g->ni * g->nj - holes);
      BOOST_CHECK_EQUAL(M.result.mesh.surface(c.surface)->quads.size(), rep->quads);
      // the window's interior lattice points (hole width - 1) x (height - 1) each
      std::size_t expected_none = 0;
      const auto& L = M.brep.surfaces[s].loops;
      for(SW::Index l = 0; l < L.size(); ++l) {
        const auto& d = M.detection.detection.surfaces[s].directions[l];
        int sum[4] = {0, 0, 0, 0};
        for(std::size_t k = 0; k < d.size(); ++k) sum[d[k]] += M.result.intervals.curve_intervals[L[l].uses[k].curve];
        if(sum[1] > 0) expected_none += std::size_t(sum[0] - 1) * std::size_t(sum[1] - 1);
      }
      BOOST_CHECK_EQUAL(inner_none, expected_none);
    }
  // the rows of the two windows follow their heights: the one on the seam (z 5.5 .. 8.5) higher
  // than the other (z 3 .. 7), both tied to the layers of the caps
  const Meshed& T = meshed("geo/multisweep/cylinder_two_windows.msh");
  BOOST_CHECK(T.result.intervals.feasible);
  BOOST_CHECK(T.result.warnings.empty());
}

// A face whose boundary spacing changes sharply (graded_ring.geo: the face between two imprinted
// loops of HexMe i01o's multisweep, one line per mesh edge): the split at the default size folds a
// quad and the triangle pairs leave triangles that cannot be joined (or, on this chart, a quad of
// scaled Jacobian 1e-16); the finer split meshes it.
BOOST_AUTO_TEST_CASE(graded_face_is_paved_by_a_finer_split)
{
  namespace I = SW::internal;
  const SW::Faceted_brep b = SW::read_gmsh(data + "geo/meshing/graded_ring.msh");
  BOOST_REQUIRE_EQUAL(b.surfaces.size(), 1u);
  BOOST_REQUIRE_EQUAL(b.surfaces[0].loops.size(), 2u);
  SW::Interval_assignment ia;
  ia.feasible = true;
  ia.curve_intervals.assign(b.curves.size(), 1);
  SW::Sweep_mesh mesh;
  const SW::Curve_meshes cm = SW::mesh_curves(b, ia, mesh);
  // the chart: the plate lies in z = 0; loops counter-clockwise around the face
  I::Chart_quad_mesh cq;
  std::vector<std::vector<std::size_t>> loops;
  double outer_area = 0, hole_area = 0;
  for(const auto& L : b.surfaces[0].loops) {
    loops.emplace_back();
    const std::vector<SW::Mesh_node_index> n = cm.loop_nodes(L);
    double a = 0;
    for(std::size_t k = 0; k < n.size(); ++k) {
      const auto &p = mesh.nodes[n[k]], &q = mesh.nodes[n[(k + 1) % n.size()]];
      a += 0.5 * (p.x() * q.y() - p.y() * q.x());
      loops.back().push_back(cq.uv.size());
      cq.uv.emplace_back(p.x(), p.y());
      cq.fixed.push_back(1);
    }
    if(std::abs(a) > std::abs(outer_area)) {
      hole_area = outer_area;
      outer_area = a;
    } else
      hole_area = a;
  }
  BOOST_REQUIRE_EQUAL(loops[0].size(), 24u);
  BOOST_REQUIRE_EQUAL(loops[1].size(), 24u);
  BOOST_REQUIRE(outer_area * hole_area < 0);  // the loops turn opposite ways
  const double orientation = outer_area > 0 ? 1. : -1.;
  const I::Chart_quad_mesh boundary = cq;
  std::string why;
  const bool split = I::pave_chart_by_split(cq, loops, orientation, SW::Paving_options(), why);
  BOOST_CHECK(!split || !(I::min_chart_quality(cq) > 0));
  cq = boundary;
  const bool matched = I::pave_chart_by_matching(cq, loops, SW::Paving_options(), why);
  BOOST_CHECK(!matched || I::min_chart_quality(cq) < 0.05);  // a nearly degenerate quad at best
  cq = boundary;
  BOOST_REQUIRE_MESSAGE(I::pave_chart(cq, loops, orientation, SW::Paving_options(), why), why);
  BOOST_CHECK_GT(I::min_chart_quality(cq), 0.15);
  for(std::size_t k = 0; k < boundary.uv.size(); ++k) BOOST_CHECK(cq.uv[k] == boundary.uv[k]);
  double area = 0;
  for(const auto& q : cq.quads)
    for(int k = 0; k < 4; ++k) {
      const auto &p0 = cq.uv[q[std::size_t(k)]], &p1 = cq.uv[q[std::size_t((k + 1) % 4)]];
      area += 0.5 * (p0.x() * p1.y() - p0.y() * p1.x());
    }
  BOOST_CHECK_CLOSE(area, std::abs(outer_area) - std::abs(hole_area), 1e-6);
  BOOST_CHECK_GT(cq.quads.size(), 48u);
  // the same through the surface mesher: all quads, valid on the plate
  std::vector<SW::Sweep_mesh::Quad> quads;
  BOOST_REQUIRE_MESSAGE(SW::mesh_paved_surface(b, 0, cm, mesh, quads, why), why);
  I::Meshed_surface_geometry geo(b, 0);
  std::size_t folded = 0;
  BOOST_CHECK_GT(I::min_quad_quality(mesh, quads, geo, &folded), 0.15);
  BOOST_CHECK_EQUAL(folded, 0u);
}

namespace {
// The signed area of a chart mesh's quads (positive where they run counter-clockwise).
double chart_area(const SW::internal::Chart_quad_mesh& m)
{
  double a = 0;
  for(const auto& q : m.quads)
    for(int k = 0; k < 4; ++k) {
      const auto &u = m.uv[q[std::size_t(k)]], &w = m.uv[q[std::size_t((k + 1) % 4)]];
      a += 0.5 * (u.x() * w.y() - u.y() * w.x());
    }
  return a;
}
} // namespace

// The planar all-quad mesher: the split of the coarse triangulation needs loops of 6 nodes or more
// and folds where a corner falls on a skipped node; the triangle-pair matching takes over there.
BOOST_AUTO_TEST_CASE(planar_all_quad_mesher_falls_back_on_triangle_pairs)
{
  namespace I = SW::internal;
  // a chart of one loop through `loop`, its nodes fixed
  auto load = [](const std::vector<I::SPoint_2>& loop, I::Chart_quad_mesh& cq) {
    cq = I::Chart_quad_mesh();
    std::vector<std::vector<std::size_t>> loops(1);
    for(const auto& p : loop) {
      loops[0].push_back(cq.uv.size());
      cq.uv.push_back(p);
      cq.fixed.push_back(1);
    }
    return loops;
  };
  auto run = [&](const std::vector<I::SPoint_2>& loop, I::Chart_quad_mesh& cq, std::string& why) {
    return I::pave_chart(cq, load(loop, cq), 1., SW::Paving_options(), why);
  };
  I::Chart_quad_mesh cq;
  std::string why;
  // a unit square with its four corners only: one quad, the square itself
  BOOST_REQUIRE(run({{0, 0}, {1, 0}, {1, 1}, {0, 1}}, cq, why));
  BOOST_CHECK_EQUAL(cq.quads.size(), 1u);
  BOOST_CHECK_EQUAL(cq.uv.size(), 4u);
  BOOST_CHECK_CLOSE(I::min_chart_quality(cq), 1., 1e-9);
  // an L of six unit edges around a reflex corner, with every other node a corner: the split
  // would skip three corners; the result is all quads, no fold, the boundary nodes unchanged
  const std::vector<I::SPoint_2> L = {{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}, {0, 1}};
  BOOST_REQUIRE(run(L, cq, why));
  BOOST_CHECK_GT(I::min_chart_quality(cq), 0.3);
  for(std::size_t k = 0; k < L.size(); ++k) BOOST_CHECK(cq.uv[k] == L[k]);
  BOOST_CHECK_CLOSE(chart_area(cq), 3., 1e-9);
  // a loop of at most 10 nodes is cut along chords into quads without inner nodes where the worst
  // quad is better so (best_small_quadrangulation()): the L is three unit squares, and a 2 x 1
  // rectangle of 6 nodes (a pocket's floor) two, where the general meshers put an inner node
  BOOST_CHECK_EQUAL(cq.quads.size(), 3u);
  BOOST_CHECK_EQUAL(cq.uv.size(), L.size());
  BOOST_CHECK_CLOSE(I::min_chart_quality(cq), 1., 1e-9);
  BOOST_REQUIRE(run({{0, 0}, {1, 0}, {2, 0}, {2, 1}, {1, 1}, {0, 1}}, cq, why));
  BOOST_CHECK_EQUAL(cq.quads.size(), 2u);
  BOOST_CHECK_EQUAL(cq.uv.size(), 6u);
  BOOST_CHECK_CLOSE(I::min_chart_quality(cq), 1., 1e-9);
  // the same rectangle walked clockwise: the quads are still counter-clockwise in the chart
  BOOST_REQUIRE(run({{0, 0}, {0, 1}, {1, 1}, {2, 1}, {2, 0}, {1, 0}}, cq, why));
  BOOST_CHECK_EQUAL(cq.quads.size(), 2u);
  BOOST_CHECK_CLOSE(I::min_chart_quality(cq), 1., 1e-9);
  // the split with two quads at a reflex corner on a skipped node (the last resort of
  // pave_chart_general(), for reflex corners an odd number of edges apart): the L with its reflex
  // corner (1, 1) skipped (parity 1) has no fold, its area, and its boundary nodes unchanged
  {
    const auto loops = load(L, cq);
    const std::vector<int> parity = {1};
    BOOST_REQUIRE(I::pave_chart_by_split(cq, loops, 1., SW::Paving_options(), why, &parity, false, 0, nullptr, true));
    BOOST_CHECK_GT(I::min_chart_quality(cq), 0.3);
    for(std::size_t k = 0; k < L.size(); ++k) BOOST_CHECK(cq.uv[k] == L[k]);
    BOOST_CHECK_CLOSE(chart_area(cq), 3., 1e-9);
  }
  // a triangle with three more nodes on one straight side (a face of keyway_holes' arrangement at
  // size 0.7): the split's coarse polygon of one parity is those collinear nodes, a triangulation
  // without faces, which the split refuses (it read past the triangulation before); the other
  // meshers give it quads without a fold, its area, its boundary nodes unchanged
  {
    const std::vector<I::SPoint_2> T = {{0.4, 0.758725}, {0.684392, 1.20004}, {0.4, 1.64174},
                                        {0.4, 1.42099},  {0.4, 1.20023},     {0.4, 0.97948}};
    const auto loops = load(T, cq);
    const std::vector<int> parity = {0};
    BOOST_CHECK(!I::pave_chart_by_split(cq, loops, 1., SW::Paving_options(), why, &parity));
    BOOST_CHECK(why.find("collinear") != std::string::npos);
    BOOST_REQUIRE_MESSAGE(run(T, cq, why), why);
    BOOST_CHECK_GT(I::min_chart_quality(cq), 0.1);
    for(std::size_t k = 0; k < T.size(); ++k) BOOST_CHECK(cq.uv[k] == T[k]);
    const double area = 0.5 * (T[2].y() - T[0].y()) * (T[1].x() - T[0].x());
    BOOST_CHECK_CLOSE(chart_area(cq), area, 0.5);
  }
  // degenerate boundaries are refused with the reason before any mesher builds its triangulation
  // (four collinear nodes: a loop that turns back on itself; it failed a precondition of CGAL's
  // constrained triangulation before)
  BOOST_CHECK(!run({{0, 0}, {1, 0}, {2, 0}, {3, 0}}, cq, why));
  BOOST_CHECK(why.find("turns back on itself") != std::string::npos);
  BOOST_CHECK(!run({{0, 0}, {1, 0}, {1, 0}, {1, 1}}, cq, why));
  BOOST_CHECK(why.find("two consecutive nodes at one point") != std::string::npos);
  // an odd loop has no all-quad mesh: refused by both, with both reasons
  BOOST_CHECK(!run({{0, 0}, {1, 0}, {2, 0}, {1, 1}, {0, 1}}, cq, why));
  BOOST_CHECK(why.find("by triangle pairs") != std::string::npos);
}

// The worst spot of the bracket's paved profile (benchmark/models/bracket_brep.geo triangulated at
// h = 0.025, sweep_mesh --size 0.025; the 63 quads within 0.1 of (1.262, 1.446), on the large hole,
// their outer ring fixed): a boundary node whose three quads share its angle as 94 / 44 / 44
// degrees, worst quad 0.700. One-node-at-a-time smoothing stops at 0.707 (raising one of the 44s
// lowers the other); the joint soft-minimum descent at the worst quads (lift_worst_spots())
// lifts it above 0.74.
// Fixed nodes stay, the quads and the area are unchanged.
BOOST_AUTO_TEST_CASE(the_worst_spot_of_a_paved_mesh_is_lifted_jointly)
{
  namespace I = SW::internal;
  // 80 nodes (x, y, fixed) and 63 quads (counter-clockwise)
  const double node[][3] = {
      {1.3577868998367395, 1.4214300585386743, 1}, {1.3343316649507626, 1.4294822508457783, 1}, {1.31046846921336, 1.4362301196726992, 1},
      {1.2862697843656825, 1.441653171963588, 1}, {1.261809101018284, 1.4457349380868763, 1}, {1.2371607054625497, 1.448463021853001, 1},
      {1.212399454065673, 1.449829138161228, 1}, {1.1876005459343273, 1.449829138161228, 1}, {1.1628392945374506, 1.4484630218530008, 1},
      {1.2455876777442043, 1.522347426467776, 0}, {1.2868839163022563, 1.4939672065849936, 0}, {1.346987386016217, 1.461830624779171, 1},
      {1.1854449441995902, 1.4909018302233472, 1}, {1.3335017519912118, 1.5005433252017422, 1}, {1.2756328386751157, 1.5236387249354229, 0},
      {1.2298120778653021, 1.4880840690069406, 0}, {1.2593798373070932, 1.5065186456308903, 0}, {1.2146696282147036, 1.517574951933613, 1},
      {1.311459350407582, 1.470989303834088, 0}, {1.3083922252158313, 1.5219171440775163, 1}, {1.2020278283061918, 1.5238609899556343, 1},
      {1.2205978959798878, 1.5315574024087384, 1}, {1.17581001935985, 1.4669595872884214, 1}, {1.3455715415282579, 1.478706397403696, 1},
      {1.273140247129635, 1.5398150015474419, 1}, {1.2894406646572896, 1.5379037316019653, 1}, {1.2827551291232866, 1.5428555720942487, 1},
      {1.355410921629775, 1.4399035960222224, 1}, {1.3255871986438728, 1.4822297485848825, 0}, {1.3272423060984795, 1.4675099007685528, 0},
      {1.3304882026408498, 1.4764856218949656, 0}, {1.2361012455251197, 1.5052815980433822, 0}, {1.2297549098514373, 1.5207399026884976, 0},
      {1.2176952966411707, 1.5040978262302551, 0}, {1.22919905273723, 1.5097591511456245, 0}, {1.1966740498616086, 1.4709572271166051, 0},
      {1.2198579442665802, 1.4667939124929024, 0}, {1.2098402827731944, 1.486824022616474, 0}, {1.2086719582526522, 1.4757579318711915, 0},
      {1.2696699765337072, 1.4879299900699103, 0}, {1.2845449834203437, 1.4953167027083971, 0}, {1.2612527428810354, 1.4941099307395658, 0},
      {1.2698835896074108, 1.4886343925175336, 0}, {1.3105765630243555, 1.4940668422804304, 0}, {1.2973712473746923, 1.4813676289720255, 0},
      {1.3097437271524837, 1.488470645612313, 0}, {1.2842162280078044, 1.5086854097486941, 0}, {1.301212542375555, 1.5112526492285019, 0},
      {1.2929923116547943, 1.521475728186279, 0}, {1.2943595243221664, 1.5140853728999333, 0}, {1.3072165775361626, 1.5345700154677886, 1},
      {1.2955385112237767, 1.5314210961049581, 1}, {1.3303643110362928, 1.4502393238211329, 0}, {1.3103847420508143, 1.4502051034254564, 0},
      {1.3250950861942243, 1.4548547746413616, 0}, {1.338064303418703, 1.4397666458471234, 0}, {1.1860480045260149, 1.4623223637805989, 0},
      {1.2370547668079832, 1.5363250679663256, 1}, {1.2280017422061884, 1.5288270404125983, 1}, {1.3183470185519568, 1.5113365325824133, 1},
      {1.255594547377421, 1.538662159362252, 1}, {1.263795231660633, 1.5240138373684535, 0}, {1.2632840447511162, 1.5335082586653763, 1},
      {1.265894217150522, 1.511587138909562, 0}, {1.2826439398538145, 1.5072430618059967, 0}, {1.2357242187069388, 1.4822388376540312, 0},
      {1.228032863795266, 1.4656017307811682, 0}, {1.2547719782633209, 1.5093002342920652, 0}, {1.2632882812403987, 1.5131489108008584, 0},
      {1.2474633283834975, 1.4933193065391832, 0}, {1.2456628571568407, 1.502139978033441, 0}, {1.255737025604561, 1.487530592079709, 0},
      {1.2447807412300238, 1.5419935365270798, 1}, {1.2002122133335582, 1.5040197146678245, 1}, {1.1960785317188232, 1.5127852872268837, 1},
      {1.210834998473875, 1.4997953698636788, 0}, {1.290135312645892, 1.4655275304962592, 0}, {1.289356963077963, 1.473541633671084, 0},
      {1.2963770515792459, 1.452448817881689, 0}, {1.3109980351335067, 1.5066761223753293, 0},
  };
  const std::size_t quad[][4] = {
      {14, 25, 26, 24}, {11, 23, 30, 29}, {13, 28, 30, 23}, {18, 29, 30, 28}, {15, 31, 34, 33}, {9, 32, 34, 31},
      {17, 33, 34, 32}, {12, 35, 38, 37}, {6, 36, 38, 35}, {15, 37, 38, 36}, {39, 42, 41, 71}, {10, 40, 42, 39},
      {16, 41, 42, 40}, {13, 43, 45, 28}, {10, 44, 45, 43}, {18, 28, 45, 44}, {14, 46, 49, 48}, {10, 47, 49, 46},
      {19, 48, 49, 47}, {14, 48, 51, 25}, {19, 50, 51, 48}, {2, 52, 54, 53}, {11, 29, 54, 52}, {18, 53, 54, 29},
      {2, 1, 55, 52}, {0, 27, 55, 1}, {11, 52, 55, 27}, {8, 7, 56, 22}, {6, 35, 56, 7}, {12, 22, 56, 35},
      {9, 57, 58, 32}, {17, 32, 58, 21}, {9, 61, 62, 60}, {14, 24, 62, 61}, {10, 46, 64, 40}, {14, 63, 64, 46},
      {16, 40, 64, 63}, {6, 5, 66, 36}, {71, 5, 4, 39}, {15, 36, 66, 65}, {14, 61, 68, 63}, {9, 67, 68, 61},
      {16, 63, 68, 67}, {9, 31, 70, 67}, {15, 69, 70, 31}, {16, 67, 70, 69}, {15, 65, 71, 69}, {71, 65, 66, 5},
      {16, 69, 71, 41}, {9, 60, 72, 57}, {17, 20, 74, 73}, {12, 37, 75, 73}, {15, 33, 75, 37}, {17, 73, 75, 33},
      {10, 39, 77, 44}, {4, 76, 77, 39}, {18, 44, 77, 76}, {4, 3, 78, 76}, {2, 53, 78, 3}, {18, 76, 78, 53},
      {10, 43, 79, 47}, {13, 59, 79, 43}, {19, 47, 79, 59},
  };
  I::Chart_quad_mesh m;
  for(const auto& v : node) {
    m.uv.emplace_back(v[0], v[1]);
    m.fixed.push_back(char(v[2] != 0));
  }
  for(const auto& q : quad) m.quads.push_back({q[0], q[1], q[2], q[3]});
  const I::Chart_quad_mesh before = m;
  BOOST_CHECK_CLOSE(I::min_chart_quality(m), 0.6999, 0.05);
  I::smooth_chart_mesh(m, SW::Paving_options().smoothing_iterations);
  BOOST_CHECK_LT(I::min_chart_quality(m), 0.71);
  I::lift_worst_spots(m, SW::Paving_options().smoothing_iterations);
  BOOST_CHECK_GT(I::min_chart_quality(m), 0.74);
  BOOST_CHECK_EQUAL(m.quads.size(), before.quads.size());
  for(std::size_t k = 0; k < m.uv.size(); ++k)
    if(m.fixed[k]) BOOST_CHECK(m.uv[k] == before.uv[k]);
  BOOST_CHECK_CLOSE(chart_area(m), chart_area(before), 1e-9);
  BOOST_CHECK_GT(chart_area(m), 0.);
}

// A large face (a 4 x 2 plate with a hole of radius 0.5, 360 + 96 boundary nodes: about 20 000
// free nodes) is smoothed in bands of nodes that share no quad (Chart_node_order), on several
// threads: the bands partition the nodes, no quad spans two bands, and the mesh is the same, node
// for node, on one thread and on two.
BOOST_AUTO_TEST_CASE(large_faces_are_smoothed_in_bands_whatever_the_threads)
{
  namespace I = SW::internal;
  I::Chart_quad_mesh boundary;
  std::vector<std::vector<std::size_t>> loops(2);
  auto add = [&](std::size_t l, double x, double y) {
    loops[l].push_back(boundary.uv.size());
    boundary.uv.emplace_back(x, y);
    boundary.fixed.push_back(1);
  };
  for(int i = 0; i < 120; ++i) add(0, 4. * i / 120, 0.);
  for(int i = 0; i < 60; ++i) add(0, 4., 2. * i / 60);
  for(int i = 0; i < 120; ++i) add(0, 4. - 4. * i / 120, 2.);
  for(int i = 0; i < 60; ++i) add(0, 0., 2. - 2. * i / 60);
  for(int i = 0; i < 96; ++i) add(1, 1. + 0.5 * std::cos(-2 * CGAL_PI * i / 96), 1. + 0.5 * std::sin(-2 * CGAL_PI * i / 96));
  SW::Paving_options one, two;
  one.number_of_threads = 1;
  two.number_of_threads = 2;
  I::Chart_quad_mesh a = boundary, b = boundary;
  std::string why;
  BOOST_REQUIRE_MESSAGE(I::pave_chart(a, loops, 1., one, why), why);
  BOOST_REQUIRE_MESSAGE(I::pave_chart(b, loops, 1., two, why), why);
  BOOST_REQUIRE_EQUAL(a.uv.size(), b.uv.size());
  BOOST_REQUIRE_EQUAL(a.quads.size(), b.quads.size());
  std::size_t same = 0;
  for(std::size_t k = 0; k < a.uv.size(); ++k) same += a.uv[k] == b.uv[k];
  BOOST_CHECK_EQUAL(same, a.uv.size());
  for(std::size_t q = 0; q < a.quads.size(); ++q) BOOST_CHECK(a.quads[q] == b.quads[q]);
  std::size_t free_nodes = 0;
  for(char f : a.fixed) free_nodes += !f;
  BOOST_CHECK_GT(free_nodes, 18000u);
  BOOST_CHECK_LT(free_nodes, 21000u);
  BOOST_CHECK_GT(I::min_chart_quality(a), 0.65);
  BOOST_CHECK_CLOSE(chart_area(a), 8. - 96 * 0.5 * 0.25 * std::sin(2 * CGAL_PI / 96), 1e-6);  // the plate less the polygonal hole
  // the bands of the final mesh: 2 to 8, every node in one band or the seams, no quad across two
  const I::Chart_adjacency adj(a);
  const I::Chart_node_order order(a, adj);
  BOOST_CHECK_EQUAL(order.bands.size(), 6u);  // an even number, a band per 3000 free nodes
  std::vector<int> band(a.uv.size(), -2);
  std::size_t visited = order.seams.size();
  for(std::size_t v : order.seams) band[v] = -1;
  for(std::size_t k = 0; k < order.bands.size(); ++k) {
    visited += order.bands[k].size();
    BOOST_CHECK_GT(order.bands[k].size(), free_nodes / order.bands.size() / 2);
    for(std::size_t v : order.bands[k]) band[v] = int(k);
  }
  BOOST_CHECK_EQUAL(visited, a.uv.size());
  BOOST_CHECK_LT(order.seams.size(), a.uv.size() / 10);
  std::size_t across = 0;
  for(const auto& q : a.quads) {
    int seen = -1;
    for(std::size_t v : q)
      if(band[v] >= 0) {
        across += seen >= 0 && seen != band[v];
        seen = band[v];
      }
  }
  BOOST_CHECK_EQUAL(across, 0u);
  // a small face is one band, its nodes in order (the smoothing as on one thread)
  I::Chart_quad_mesh small;
  const std::vector<std::vector<std::size_t>> square_loop(1, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11});
  const double square[12][2] = {{0, 0}, {1, 0}, {2, 0}, {3, 0}, {3, 1}, {3, 2}, {3, 3}, {2, 3}, {1, 3}, {0, 3}, {0, 2}, {0, 1}};
  for(const auto& p : square) small.uv.emplace_back(p[0], p[1]);
  small.fixed.assign(12, 1);
  BOOST_REQUIRE_MESSAGE(I::pave_chart(small, square_loop, 1., two, why), why);
  const I::Chart_adjacency small_adj(small);
  const I::Chart_node_order small_order(small, small_adj);
  BOOST_CHECK_EQUAL(small_order.bands.size(), 1u);
  BOOST_CHECK(small_order.seams.empty());
  BOOST_CHECK_EQUAL(small_order.bands[0].size(), small.uv.size());
}

// A curved face that projects onto no plane one-to-one (a sheet bent round three quarters of a
// turn, data/geo/meshing/curved_sheet.geo) gets its all-quad mesh in its mean value disk chart:
// all quads, none folded, the boundary nodes the curve nodes, every node on the face, the face's
// area.
BOOST_AUTO_TEST_CASE(curved_faces_are_paved_in_their_disk_chart)
{
  namespace I = SW::internal;
  const Meshed& M = meshed("geo/meshing/curved_sheet.msh");
  const SW::Faceted_brep& b = M.brep;
  const SW::Index s = b.surface_index(1);
  BOOST_REQUIRE(s != SW::invalid_index);
  BOOST_REQUIRE_EQUAL(b.surfaces[s].loops.size(), 1u);
  SW::Sweep_mesh mesh = M.result.mesh;
  const std::vector<SW::Mesh_node_index> loop = M.result.curves.loop_nodes(b.surfaces[s].loops[0]);
  {
    I::Meshed_surface_geometry plane_chart(b, s);
    BOOST_CHECK(!plane_chart.build_chart(I::loop_plane(mesh, loop)));
  }
  std::vector<SW::Sweep_mesh::Quad> quads;
  std::string why;
  BOOST_REQUIRE_MESSAGE(SW::mesh_paved_surface(b, s, M.result.curves, mesh, quads, why), why);
  BOOST_CHECK_GT(quads.size(), 100u);
  I::Meshed_surface_geometry geo(b, s);
  std::size_t folded = 1;
  const double q = I::min_quad_quality(mesh, quads, geo, &folded);
  BOOST_CHECK_EQUAL(folded, 0u);
  BOOST_CHECK_GT(q, 0.3);
  BOOST_TEST_MESSAGE("curved sheet: " << quads.size() << " quads, min scaled Jacobian " << q);
  // edges: the loop's edges once, every other edge twice
  std::map<std::pair<SW::Mesh_node_index, SW::Mesh_node_index>, int> use;
  double area = 0;
  for(const auto& f : quads) {
    for(int k = 0; k < 4; ++k) {
      SW::Mesh_node_index a = f[std::size_t(k)], c = f[std::size_t((k + 1) % 4)];
      ++use[{(std::min)(a, c), (std::max)(a, c)}];
      BOOST_CHECK_LT(geo.distance(mesh.nodes[a]), 1e-9);
    }
    const auto x = SW::element_points(mesh, f);
    area += 0.5 * std::sqrt(CGAL::cross_product(x[2] - x[0], x[3] - x[1]).squared_length());
  }
  std::set<std::pair<SW::Mesh_node_index, SW::Mesh_node_index>> boundary;
  for(std::size_t k = 0; k < loop.size(); ++k) {
    SW::Mesh_node_index a = loop[k], c = loop[(k + 1) % loop.size()];
    boundary.insert({(std::min)(a, c), (std::max)(a, c)});
  }
  std::size_t once = 0;
  for(const auto& e : use) {
    BOOST_CHECK_EQUAL(e.second, boundary.count(e.first) ? 1 : 2);
    once += e.second == 1;
  }
  BOOST_CHECK_EQUAL(once, boundary.size());
  // the face: three quarters of a cylinder of radius 1 and height 1.2 (faceted: within 2 %)
  BOOST_CHECK_CLOSE(area, 1.5 * CGAL_PI * 1.2, 2.);
}
