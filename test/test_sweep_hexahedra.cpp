// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
// One-to-one sweeping into hexahedra (sweep_hexahedra.h): layers from the linking quads, interior
// nodes by harmonic cage or least squares, validity check and repair, assemblies, threads.
#define BOOST_TEST_MODULE test_sweep_hexahedra
#include <boost/test/unit_test.hpp>

#include <CGAL_sweep/IO/read_gmsh.h>
#include <CGAL_sweep/IO/write_gmsh_mesh.h>
#include <CGAL_sweep/composite_sliver_caps.h>
#include <CGAL_sweep/internal/surface_geometry.h>
#include <CGAL_sweep/mesh_surfaces.h>
#include <CGAL_sweep/multisweep_hexahedra.h>

#ifdef CGAL_SWEEP_USE_GMSH
#include <gmsh.h>
#endif

#include <algorithm>
#include <cstdio>
#include <string>

#include <cmath>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <set>
#include <vector>

using namespace CGAL::Sweep;
typedef Sweep_mesh::Point_3 Point_3;
typedef Faceted_brep::Vector_3 Vector_3;

namespace {

const double pi = 3.14159265358979323846;

// A planar quad mesh (x, y) with counter-clockwise quads.
struct Quad_mesh_2
{
  std::vector<std::array<double, 2> > p;
  std::vector<std::array<std::uint32_t, 4> > q;
};

// Annulus r0..r1 with nr rings of quads and nt sectors.
Quad_mesh_2 annulus(double r0, double r1, int nr, int nt)
{
  Quad_mesh_2 m;
  for(int i = 0; i <= nr; ++i)
    for(int j = 0; j < nt; ++j) {
      const double r = r0 + (r1 - r0) * i / nr, a = 2 * pi * j / nt;
      m.p.push_back({{r * std::cos(a), r * std::sin(a)}});
    }
  for(int i = 0; i < nr; ++i)
    for(int j = 0; j < nt; ++j) {
      const std::uint32_t a = std::uint32_t(i * nt + j), b = std::uint32_t(i * nt + (j + 1) % nt);
      m.q.push_back({{a, a + std::uint32_t(nt), b + std::uint32_t(nt), b}});
    }
  return m;
}

// O-grid disk of radius R: an m x m square block in the middle, nr rings around it (nodes of
// valence 3 at the block's corners).
Quad_mesh_2 o_grid_disk(double R, int m, int nr)
{
  Quad_mesh_2 g;
  const double h = 0.35 * R;
  std::map<std::pair<int, int>, std::uint32_t> grid;
  for(int i = 0; i <= m; ++i)
    for(int j = 0; j <= m; ++j) {
      grid[{i, j}] = std::uint32_t(g.p.size());
      g.p.push_back({{-h + 2 * h * i / m, -h + 2 * h * j / m}});
    }
  for(int i = 0; i < m; ++i)
    for(int j = 0; j < m; ++j) g.q.push_back({{grid[{i, j}], grid[{i + 1, j}], grid[{i + 1, j + 1}], grid[{i, j + 1}]}});
  // Boundary of the square, counter-clockwise, 4m nodes.
  std::vector<std::uint32_t> ring;
  for(int i = 0; i < m; ++i) ring.push_back(grid[{i, 0}]);
  for(int j = 0; j < m; ++j) ring.push_back(grid[{m, j}]);
  for(int i = m; i > 0; --i) ring.push_back(grid[{i, m}]);
  for(int j = m; j > 0; --j) ring.push_back(grid[{0, j}]);
  const int nt = int(ring.size());
  std::vector<std::uint32_t> prev = ring;
  for(int k = 1; k <= nr; ++k) {
    std::vector<std::uint32_t> cur;
    for(int j = 0; j < nt; ++j) {
      const auto& s = g.p[ring[std::size_t(j)]];
      const double a = std::atan2(s[1], s[0]), t = double(k) / nr;
      cur.push_back(std::uint32_t(g.p.size()));
      g.p.push_back({{(1 - t) * s[0] + t * R * std::cos(a), (1 - t) * s[1] + t * R * std::sin(a)}});
    }
    for(int j = 0; j < nt; ++j) {
      const int jn = (j + 1) % nt;
      g.q.push_back({{prev[std::size_t(j)], cur[std::size_t(j)], cur[std::size_t(jn)], prev[std::size_t(jn)]}});
    }
    prev = cur;
  }
  return g;
}

double area(const Quad_mesh_2& m)
{
  double a = 0;
  for(const auto& q : m.q)
    for(int i = 0; i < 4; ++i) {
      const auto& u = m.p[q[i]];
      const auto& v = m.p[q[(i + 1) % 4]];
      a += 0.5 * (u[0] * v[1] - u[1] * v[0]);
    }
  return a;
}

typedef std::function<Point_3(double t, double x, double y)> Sweep_path;

// The surface meshes of the sweep of `m` along `path` with n layers, in `mesh`: source surface
// s0 (t = 0), target s0 + 1 (t = 1), one linking surface per boundary loop (s0 + 2, ...). Returns
// the scheme and, in `expected`, the exact position of every (layer, 2-D node).
Sweep_scheme make_sweep(Sweep_mesh& mesh, int volume, int s0, const Quad_mesh_2& m, const Sweep_path& path, int n,
                        std::vector<std::vector<Point_3> >* expected = nullptr)
{
  // boundary edges of the 2-D mesh and their loops
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  for(const auto& q : m.q)
    for(int i = 0; i < 4; ++i) ++edges[{(std::min)(q[i], q[(i + 1) % 4]), (std::max)(q[i], q[(i + 1) % 4])}];
  std::map<std::uint32_t, std::uint32_t> next;
  for(const auto& q : m.q)
    for(int i = 0; i < 4; ++i)
      if(edges[{(std::min)(q[i], q[(i + 1) % 4]), (std::max)(q[i], q[(i + 1) % 4])}] == 1) next[q[i]] = q[(i + 1) % 4];
  std::vector<std::vector<std::uint32_t> > loops;
  std::set<std::uint32_t> seen;
  for(const auto& e : next) {
    if(seen.count(e.first)) continue;
    loops.emplace_back();
    std::uint32_t v = e.first;
    do { seen.insert(v); loops.back().push_back(v); v = next[v]; } while(v != e.first);
  }
  const std::size_t np = m.p.size();
  std::vector<std::vector<Mesh_node_index> > id(std::size_t(n) + 1, std::vector<Mesh_node_index>(np, Mesh_node_index(-1)));
  if(expected) expected->assign(std::size_t(n) + 1, std::vector<Point_3>(np));
  for(int k = 0; k <= n; ++k)
    for(std::size_t i = 0; i < np; ++i) {
      const Point_3 x = path(double(k) / n, m.p[i][0], m.p[i][1]);
      if(expected) (*expected)[std::size_t(k)][i] = x;
      const bool bnd = seen.count(std::uint32_t(i)) > 0;
      if(k == 0 || k == n || bnd) {
        id[std::size_t(k)][i] = mesh.add_node(x, Mesh_node_owner{bnd ? 1 : 2, k == 0 ? s0 : k == n ? s0 + 1 : s0 + 2});
      }
    }
  Sweep_mesh::Surface_patch src, tgt;
  src.id = s0;
  tgt.id = s0 + 1;
  for(const auto& q : m.q) {
    src.quads.push_back({{id[0][q[0]], id[0][q[3]], id[0][q[2]], id[0][q[1]]}});  // facing out (down)
    tgt.quads.push_back({{id[std::size_t(n)][q[0]], id[std::size_t(n)][q[1]], id[std::size_t(n)][q[2]], id[std::size_t(n)][q[3]]}});
  }
  mesh.surfaces.push_back(src);
  mesh.surfaces.push_back(tgt);
  Sweep_scheme s;
  s.volume = volume;
  s.scheme = Volume_scheme::SWEEP;
  s.variety = Sweep_variety::ONE_TO_ONE;
  s.sources = {s0};
  s.targets = {s0 + 1};
  for(std::size_t l = 0; l < loops.size(); ++l) {
    Sweep_mesh::Surface_patch lp;
    lp.id = s0 + 2 + int(l);
    const auto& L = loops[l];
    for(int k = 0; k < n; ++k)
      for(std::size_t i = 0; i < L.size(); ++i) {
        const std::uint32_t a = L[i], b = L[(i + 1) % L.size()];
        lp.quads.push_back({{id[std::size_t(k)][a], id[std::size_t(k)][b], id[std::size_t(k) + 1][b], id[std::size_t(k) + 1][a]}});
      }
    mesh.surfaces.push_back(lp);
    s.linking.push_back(lp.id);
  }
  return s;
}

Faceted_brep brep_with_volumes(std::vector<int> ids)
{
  Faceted_brep b;
  for(int id : ids) {
    Faceted_brep::Volume v;
    v.id = id;
    b.volumes.push_back(v);
  }
  return b;
}

double mesh_volume(const Sweep_mesh& m, int id)
{
  double v = 0;
  for(const auto& h : m.volume(id)->hexahedra) v += hex_volume(element_points(m, h));
  return v;
}

// Largest distance between the hexahedra's corners and the exact positions of the sweep
// (hexahedron (k, q) has the nodes of quad q on layers k and k + 1, in some rotation).
double placement_error(const Sweep_mesh& m, int id, const Quad_mesh_2& g, const std::vector<std::vector<Point_3> >& x)
{
  const auto& hex = m.volume(id)->hexahedra;
  const std::size_t nq = g.q.size();
  double err = 0;
  for(std::size_t h = 0; h < hex.size(); ++h) {
    const std::size_t k = h / nq, q = h % nq;
    for(int c = 0; c < 8; ++c) {
      const std::size_t kk = k + (c >= 4);
      double best = 1e300;
      for(int i = 0; i < 4; ++i) best = (std::min)(best, CGAL::squared_distance(m.nodes[hex[h][c]], x[kk][g.q[q][i]]));
      err = (std::max)(err, std::sqrt(best));
    }
  }
  return err;
}

Sweep_path twist(double angle, double height)
{
  return [=](double t, double x, double y) {
    const double a = angle * t;
    return Point_3(std::cos(a) * x - std::sin(a) * y, std::sin(a) * x + std::cos(a) * y, height * t);
  };
}

// Revolution of the profile (x, y) placed at radius R0 + x, height y, by `angle` about the z axis.
Sweep_path revolve(double angle, double R0)
{
  return [=](double t, double x, double y) {
    const double a = angle * t, r = R0 + x;
    return Point_3(r * std::cos(a), r * std::sin(a), y);
  };
}

} // namespace

BOOST_AUTO_TEST_CASE(twisted_annulus_and_o_grid_are_exact_with_both_placements)
{
  for(Sweep_placement method : {Sweep_placement::HARMONIC, Sweep_placement::LEAST_SQUARES})
    for(int shape = 0; shape < 2; ++shape) {
      const Quad_mesh_2 g = shape == 0 ? annulus(1, 2, 4, 32) : o_grid_disk(1.5, 4, 3);
      Sweep_mesh mesh;
      std::vector<std::vector<Point_3> > x;
      const int n = 12;
      const Sweep_scheme s = make_sweep(mesh, 1, 1, g, twist(pi / 2, 3.0), n, &x);
      const Faceted_brep b = brep_with_volumes({1});
      const auto r = sweep_hexahedra(b, std::vector<Sweep_scheme>{s}, mesh,
                                     parameters::sweep_placement(method, parameters::number_of_threads(1)));
      BOOST_TEST_CONTEXT(to_string(method) << " shape " << shape)
      {
        BOOST_REQUIRE_EQUAL(r.volumes.size(), 1u);
        BOOST_TEST(r.volumes[0].reason == "");
        BOOST_REQUIRE(r.volumes[0].meshed());
        BOOST_TEST(r.volumes[0].layers == std::size_t(n));
        BOOST_TEST(r.hexahedra == g.q.size() * std::size_t(n));
        BOOST_TEST(mesh.number_of_hexahedra() == g.q.size() * std::size_t(n));
        BOOST_TEST(all_hexahedra_valid(mesh));
        // rigid layers: both placements reproduce them exactly
        BOOST_TEST(placement_error(mesh, 1, g, x) < 1e-9);
        // a twisted prism keeps the profile's area at every height
        const double exact = area(g) * 3.0;
        BOOST_TEST(std::abs(mesh_volume(mesh, 1) - exact) < 0.02 * exact);
        BOOST_TEST(r.volumes[0].min_scaled_jacobian() > 0.3);
        BOOST_TEST(r.volumes[0].inverted_before_repair == 0u);
        // every interior node is new and owned by the volume
        std::size_t inside = 0;
        for(const auto& o : mesh.node_owners) inside += o.dimension == 3 && o.id == 1;
        BOOST_TEST(inside == r.volumes[0].interior_nodes);
      }
    }
}

BOOST_AUTO_TEST_CASE(revolved_annulus_is_exact)
{
  const Quad_mesh_2 g = annulus(0.3, 0.8, 3, 24);
  for(Sweep_placement method : {Sweep_placement::HARMONIC, Sweep_placement::LEAST_SQUARES}) {
    Sweep_mesh mesh;
    std::vector<std::vector<Point_3> > x;
    const Sweep_scheme s = make_sweep(mesh, 7, 10, g, revolve(2 * pi / 3, 2.0), 20, &x);
    const auto r = sweep_hexahedra(brep_with_volumes({7}), std::vector<Sweep_scheme>{s}, mesh, parameters::sweep_placement(method));
    BOOST_REQUIRE(r.volumes[0].meshed());
    BOOST_TEST(placement_error(mesh, 7, g, x) < 1e-9);
    BOOST_TEST(all_hexahedra_valid(mesh));
    // Pappus: area x path length of the centroid (the annulus' centroid is at radius R0)
    const double exact = area(g) * 2.0 * 2 * pi / 3;
    BOOST_TEST(std::abs(mesh_volume(mesh, 7) - exact) < 0.02 * exact);
  }
}

BOOST_AUTO_TEST_CASE(bulged_bent_sweep_is_valid_with_both_placements)
{
  // Not affine from layer to layer: the outline bulges with three lobes and the axis bends.
  const Sweep_path path = [](double t, double x, double y) {
    const double r = std::hypot(x, y), a = std::atan2(y, x);
    const double s = (1 + 0.5 * t) * (1 + 0.6 * t * (1 - t) * std::cos(3 * a) * r / 2);
    return Point_3(s * x + 0.8 * t * t, s * y, 3 * t);
  };
  for(Sweep_placement method : {Sweep_placement::HARMONIC, Sweep_placement::LEAST_SQUARES})
    for(int shape = 0; shape < 2; ++shape) {
      const Quad_mesh_2 g = shape == 0 ? annulus(1, 2, 4, 32) : o_grid_disk(1.5, 4, 3);
      Sweep_mesh mesh;
      const Sweep_scheme s = make_sweep(mesh, 1, 1, g, path, 10);
      const auto r = sweep_hexahedra(brep_with_volumes({1}), std::vector<Sweep_scheme>{s}, mesh, parameters::sweep_placement(method));
      BOOST_TEST_CONTEXT(to_string(method) << " shape " << shape)
      {
        BOOST_TEST(r.volumes[0].meshed());
        BOOST_TEST(all_hexahedra_valid(mesh));
        // the affine map cannot follow the lobes (the repair has to untangle it); the cage can
        if(method == Sweep_placement::HARMONIC) {
          BOOST_TEST(r.volumes[0].min_scaled_jacobian() > 0.2);
          BOOST_TEST(r.volumes[0].inverted_before_repair == 0u);
        }
        BOOST_TEST(r.volumes[0].min_scaled_jacobian() > 0);
        BOOST_TEST(r.quality.count == r.hexahedra);
      }
    }
}

BOOST_AUTO_TEST_CASE(inverted_nodes_are_repaired)
{
  const Quad_mesh_2 g = o_grid_disk(1.5, 4, 3);
  Sweep_mesh mesh;
  const Sweep_scheme s = make_sweep(mesh, 1, 1, g, twist(pi / 3, 3.0), 8);
  internal::Swept_volume v = internal::sweep_volume<Faceted_brep::Kernel>(mesh, s, Sweep_placement::HARMONIC, 0., Sweep_progress());
  BOOST_REQUIRE(v.result.meshed());
  internal::Swept_block& B = *v.block;
  BOOST_REQUIRE(B.bad_hexahedra(0).empty());
  // Push three interior nodes of layer 4 past layer 5 and one sideways across its neighbours.
  const std::uint32_t s0 = std::uint32_t(B.nb);
  for(std::uint32_t s = s0; s < s0 + 3; ++s) B.interior_point(4, s) = B.point(6, s);
  B.interior_point(3, s0 + 5) = B.point(3, s0 + 5) + 2.0 * (B.point(3, s0 + 7) - B.point(3, s0 + 5));
  const std::size_t bad = B.bad_hexahedra(0).size();
  BOOST_TEST(bad >= 6u);
  const std::size_t moves = B.repair(0);
  BOOST_TEST(moves > 0u);
  BOOST_TEST(B.bad_hexahedra(0).empty());
  double worst = 1;
  for(std::size_t k = 0; k < B.n; ++k)
    for(std::size_t q = 0; q < g.q.size(); ++q) worst = (std::min)(worst, hex_scaled_jacobian(B.hex_points(k, q)));
  BOOST_TEST(worst > 0.05);
}

BOOST_AUTO_TEST_CASE(a_layer_below_its_predecessor_is_reported_inverted_with_its_layer)
{
  // Layer heights 0, 1, 0.8, 3: the boundary of layer 1 lies above layer 2, no interior node can help.
  const Sweep_path path = [](double t, double x, double y) {
    const double z = t < 0.2 ? 0 : t < 0.5 ? 1.0 : t < 0.9 ? 0.8 : 3.0;
    return Point_3(x, y, z);
  };
  const Quad_mesh_2 g = annulus(1, 2, 3, 16);
  Sweep_mesh mesh;
  const Sweep_scheme s = make_sweep(mesh, 4, 1, g, path, 3);
  const auto r = sweep_hexahedra(brep_with_volumes({4}), std::vector<Sweep_scheme>{s}, mesh);
  BOOST_TEST(r.volumes[0].status == Hex_status::INVERTED);
  BOOST_TEST(r.volumes[0].layer == 1);
  BOOST_TEST(r.volumes[0].reason.find("layer 1 of 3") != std::string::npos);
  BOOST_TEST(r.volumes[0].hexahedra == 0u);
  BOOST_TEST(mesh.number_of_hexahedra() == 0u);  // never written as valid
  BOOST_TEST(r.volumes[0].inverted_before_repair > 0u);
}

BOOST_AUTO_TEST_CASE(statuses_of_volumes_that_are_not_swept)
{
  const Quad_mesh_2 g = annulus(1, 2, 2, 12);
  Sweep_mesh mesh;
  Sweep_scheme s = make_sweep(mesh, 1, 1, g, twist(0, 1.0), 4);
  Sweep_scheme many = s, none;
  many.volume = 2;
  many.variety = Sweep_variety::MANY_TO_ONE;
  many.sources = {1, 3};
  none.volume = 3;
  none.reason = "Theorem 1(b): no chain";
  const Faceted_brep b = brep_with_volumes({1, 2, 3});
  // high threshold: valid but too poor
  auto r = sweep_hexahedra(b, std::vector<Sweep_scheme>{s, many, none}, mesh, parameters::quality_threshold(0.999));
  BOOST_TEST(r.volumes[0].status == Hex_status::LOW_QUALITY);
  BOOST_TEST(r.volumes[1].status == Hex_status::MULTISWEEP);
  BOOST_TEST(r.volumes[1].reason.find("multisweep") != std::string::npos);
  BOOST_TEST(r.volumes[2].status == Hex_status::NOT_SWEEPABLE);
  BOOST_TEST(r.volumes[2].reason == "Theorem 1(b): no chain");
  BOOST_TEST(mesh.number_of_hexahedra() == 0u);
  // unknown volume
  Sweep_scheme bad = s;
  bad.volume = 99;
  BOOST_CHECK_THROW(sweep_hexahedra(b, std::vector<Sweep_scheme>{bad}, mesh), Input_error);
  // a linking quad missing: not structured
  Sweep_mesh m2;
  Sweep_scheme s2 = make_sweep(m2, 1, 1, g, twist(0.3, 1.0), 4);
  m2.surface(s2.linking[0])->quads.erase(m2.surface(s2.linking[0])->quads.begin() + 13);
  r = sweep_hexahedra(b, std::vector<Sweep_scheme>{s2}, m2);
  BOOST_TEST(r.volumes[0].status == Hex_status::SURFACE_MISMATCH);
  BOOST_TEST(r.volumes[0].reason.find("structured") != std::string::npos);
  // a target quad missing: the target is not the source mesh morphed
  Sweep_mesh m3;
  Sweep_scheme s3 = make_sweep(m3, 1, 1, annulus(1, 2, 3, 12), twist(0.3, 1.0), 4);
  auto& tq = m3.surface(s3.targets[0])->quads;
  tq.erase(tq.begin() + 12 + 3);  // a quad of the middle ring: the target's boundary is intact
  r = sweep_hexahedra(b, std::vector<Sweep_scheme>{s3}, m3);
  BOOST_TEST(r.volumes[0].status == Hex_status::SURFACE_MISMATCH);
  BOOST_TEST(r.volumes[0].reason.find("is not the mesh of source surface 1 morphed") != std::string::npos);
  // no quads on the target
  Sweep_mesh m4;
  Sweep_scheme s4 = make_sweep(m4, 1, 1, g, twist(0.3, 1.0), 4);
  m4.surface(s4.targets[0])->quads.clear();
  r = sweep_hexahedra(b, std::vector<Sweep_scheme>{s4}, m4);
  BOOST_TEST(r.volumes[0].status == Hex_status::NO_SURFACE_MESH);
}

BOOST_AUTO_TEST_CASE(threads_give_the_serial_mesh)
{
  auto build = [](unsigned threads) {
    Sweep_mesh mesh;
    std::vector<Sweep_scheme> s;
    s.push_back(make_sweep(mesh, 1, 1, annulus(1, 2, 3, 24), twist(pi / 4, 2.0), 9));
    s.push_back(make_sweep(mesh, 2, 10, o_grid_disk(1.5, 4, 3), revolve(pi / 2, 4.0), 11));
    s.push_back(make_sweep(mesh, 3, 20, o_grid_disk(1.0, 2, 2), twist(pi, 5.0), 7));
    std::vector<int> order;
    sweep_hexahedra(brep_with_volumes({1, 2, 3}), s, mesh,
                    parameters::number_of_threads(threads, parameters::sweep_progress([&](int v, std::size_t, std::size_t) {
                      static std::mutex m;
                      std::lock_guard<std::mutex> lock(m);
                      order.push_back(v);
                    })));
    BOOST_TEST(order.size() >= 6u);
    return mesh;
  };
  const Sweep_mesh a = build(1), b = build(3);
  BOOST_TEST(a.number_of_hexahedra() == 24u * 3 * 9 + 48u * 0 + a.volume(2)->hexahedra.size() + a.volume(3)->hexahedra.size());
  BOOST_REQUIRE(a.nodes.size() == b.nodes.size());
  bool same = true;
  for(std::size_t i = 0; i < a.nodes.size(); ++i) same = same && a.nodes[i] == b.nodes[i] && a.node_owners[i] == b.node_owners[i];
  BOOST_TEST(same);
  BOOST_REQUIRE(a.volumes.size() == 3u);
  for(std::size_t v = 0; v < 3; ++v) BOOST_TEST(a.volumes[v].hexahedra == b.volumes[v].hexahedra);
}

BOOST_AUTO_TEST_CASE(quality_histogram_bins)
{
  Quality_histogram h;
  for(double q : {-0.5, 0.0, 0.05, 0.1, 0.15, 0.95, 1.0}) h.add(q);
  BOOST_TEST(h.count == 7u);
  BOOST_TEST(h.bins[0] == 2u);
  BOOST_TEST(h.bins[1] == 2u);  // (0, 0.1]
  BOOST_TEST(h.bins[2] == 1u);
  BOOST_TEST(h.bins[10] == 2u);
  BOOST_TEST(h.min == -0.5);
  std::ostringstream os;
  write_histogram(os, h);
  BOOST_TEST(os.str().find("[ -1.0, 0.0]          2") != std::string::npos);
  // unit cube: scaled Jacobian 1, volume 1
  std::array<Point_3, 8> c = {{Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(1, 1, 0), Point_3(0, 1, 0), Point_3(0, 0, 1),
                               Point_3(1, 0, 1), Point_3(1, 1, 1), Point_3(0, 1, 1)}};
  BOOST_TEST(std::abs(hex_scaled_jacobian(c) - 1) < 1e-12);
  BOOST_TEST(std::abs(hex_volume(c) - 1) < 1e-12);
  std::swap(c[0], c[4]);
  std::swap(c[1], c[5]);
  std::swap(c[2], c[6]);
  std::swap(c[3], c[7]);
  BOOST_TEST(hex_volume(c) < 0);
  BOOST_TEST(hex_min_corner_jacobian(c) < 0);
}

// ---------------------------------------------------------------------------------------------
// The repository's models, end to end: detection, surface meshes, sweep.

namespace {

const std::string data_dir = std::string(CGAL_SWEEP_DATA_DIR) + "/";

// Volume enclosed by a volume's surfaces (divergence theorem over the triangles, outward).
double model_volume(const Faceted_brep& b, Index v)
{
  double vol = 0;
  for(const auto& vs : b.volumes[v].surfaces)
    for(Index t : b.surfaces[vs.surface].triangles) {
      const auto& T = b.triangles[t];
      vol += vs.orientation * CGAL::determinant(b.points[T[0]] - CGAL::ORIGIN, b.points[T[1]] - CGAL::ORIGIN,
                                                b.points[T[2]] - CGAL::ORIGIN) / 6;
    }
  return vol;
}

struct Model_run
{
  Faceted_brep brep;
  Assembly_detection detection;
  Surface_meshing surfaces;
  Sweep_hexahedra_result hex;
};

// `size`: the target mesh size (0: the default, the bounding box's diagonal / 20).
std::unique_ptr<Model_run> run_model(const std::string& file, Sweep_placement method, unsigned threads = 1, double size = 0)
{
  std::unique_ptr<Model_run> r(new Model_run);
  r->brep = read_gmsh(data_dir + file);
  r->detection = detect_assembly(r->brep, parameters::number_of_threads(1));
  Surface_meshing_options opt;
  opt.intervals.size = size;
  r->surfaces = mesh_surfaces(r->brep, r->detection, opt);
  r->hex = sweep_hexahedra(r->brep, r->detection, r->surfaces.mesh,
                           parameters::sweep_placement(method, parameters::number_of_threads(threads)));
  multisweep_hexahedra(r->surfaces.imprinted, r->surfaces.mesh, r->hex);
  return r;
}

typedef std::array<Mesh_node_index, 4> Face_key;
Face_key face_key(std::array<Mesh_node_index, 4> f)
{
  std::sort(f.begin(), f.end());
  return f;
}

// The checks of a meshed volume: every corner Jacobian positive, the boundary faces of its
// hexahedra are exactly the quads of its surfaces (conformal with the surface meshes, hence with
// every neighbour sharing a surface), their nodes on the input triangulation, the volume of the
// hexahedra within 2 % of the model's.
void check_volume(const Model_run& r, const Volume_hexahedra& vr, const internal::Triangle_projector& input, double diag)
{
  const Sweep_mesh& m = r.surfaces.mesh;
  const Index v = r.brep.volume_index(vr.volume);
  const Sweep_mesh::Volume_block* blk = m.volume(vr.volume);
  BOOST_REQUIRE(blk != nullptr);
  BOOST_TEST(blk->hexahedra.size() == vr.hexahedra);
  std::size_t inverted = 0;
  double vol = 0;
  std::map<Face_key, int> faces;
  static const int hf[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  for(const auto& h : blk->hexahedra) {
    const auto x = element_points(m, h);
    inverted += !(hex_min_corner_jacobian(x) > 0);
    vol += hex_volume(x);
    for(const auto& f : hf) ++faces[face_key({{h[std::size_t(f[0])], h[std::size_t(f[1])], h[std::size_t(f[2])], h[std::size_t(f[3])]}})];
  }
  BOOST_TEST(inverted == 0u);
  std::set<Face_key> boundary, surface_quads;
  std::size_t non_manifold = 0;
  for(const auto& f : faces) {
    if(f.second == 1) boundary.insert(f.first);
    non_manifold += f.second > 2;
  }
  BOOST_TEST(non_manifold == 0u);
  for(const auto& vs : r.brep.volumes[v].surfaces)
    for(const auto& q : m.surface(r.brep.surfaces[vs.surface].id)->quads) surface_quads.insert(face_key(q));
  BOOST_TEST(boundary.size() == surface_quads.size());
  BOOST_TEST((boundary == surface_quads));
  double far = 0;
  std::set<Mesh_node_index> bnodes;
  for(const auto& f : boundary) bnodes.insert(f.begin(), f.end());
  for(Mesh_node_index n : bnodes) far = (std::max)(far, std::sqrt(CGAL::squared_distance(m.nodes[n], input.closest(m.nodes[n]).first)));
  BOOST_TEST(far <= 1e-6 * diag);
  // Volume: 2 % plus twice the chordal volume the boundary faces explain (area x distance of the
  // face centre from the input), so a coarse mesh of a curved part is judged fairly.
  double chordal = 0;
  for(const auto& vs : r.brep.volumes[v].surfaces)
    for(const auto& q : m.surface(r.brep.surfaces[vs.surface].id)->quads) {
      const auto x = element_points(m, q);
      const Point_3 c = CGAL::centroid(x[0], x[1], x[2], x[3]);
      const double a = 0.5 * std::sqrt(CGAL::cross_product(x[2] - x[0], x[3] - x[1]).squared_length());
      chordal += a * std::sqrt(CGAL::squared_distance(c, input.closest(c).first));
    }
  const double exact = model_volume(r.brep, v);
  BOOST_TEST(std::abs(vol - exact) <= 0.02 * std::abs(exact) + 2 * chordal);
  // No crack: distinct nodes of the volume's hexahedra are at distinct places.
  std::vector<std::pair<std::array<double, 3>, Mesh_node_index> > pos;
  std::set<Mesh_node_index> used;
  for(const auto& h : blk->hexahedra) used.insert(h.begin(), h.end());
  for(Mesh_node_index n : used) pos.push_back({{{m.nodes[n].x(), m.nodes[n].y(), m.nodes[n].z()}}, n});
  std::sort(pos.begin(), pos.end());
  std::size_t cracks = 0;
  for(std::size_t i = 1; i < pos.size(); ++i) cracks += pos[i].first == pos[i - 1].first;
  BOOST_TEST(cracks == 0u);
  BOOST_TEST(vr.min_scaled_jacobian() > 0);
}

// The model's whole triangulation in `input`; returns its bounding-box diagonal.
double input_triangulation(const Faceted_brep& b, internal::Triangle_projector& input)
{
  std::vector<internal::SK::Triangle_3> tris;
  CGAL::Bbox_3 box;
  for(const auto& t : b.triangles) {
    tris.emplace_back(b.points[t[0]], b.points[t[1]], b.points[t[2]]);
    box += tris.back().bbox();
  }
  input.build(tris);
  return std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                   CGAL::square(box.zmax() - box.zmin()));
}

struct Expected_model
{
  std::string file;
  std::vector<int> meshed;  // volumes that must be meshed
};

} // namespace

BOOST_AUTO_TEST_CASE(every_one_to_one_volume_of_the_models_is_swept_validly)
{
  const std::vector<Expected_model> models = {
      {"geo/box.msh", {1}},
      {"geo/cylinder.msh", {1}},
      {"geo/box_through_hole.msh", {3}},
      {"geo/extruded_profile.msh", {1}},
      {"geo/twisted_plate.msh", {1}},
      {"geo/twisted_plate_180.msh", {1}},
      {"geo/revolved_frame.msh", {1}},
      {"geo/revolved_plate.msh", {}},
      {"geo/revolved_profile.msh", {}},
      {"geo/assembly/four_blocks.msh", {3, 4}},
      {"geo/assembly/cylinder_stack.msh", {3}},
      {"cad/meshkit/msh/brick.msh", {1}},
      {"cad/meshkit/msh/brickHole.msh", {1}},
      {"cad/meshkit/msh/cylcube.msh", {1, 2}},
      {"cad/meshkit/msh/three_bricks.msh", {1, 2, 3}},
      {"cad/mambo/msh/B0.msh", {1}},
      {"cad/hexme/msh/s01o_cube.msh", {1}},
      {"cad/hexme/msh/s02o_prism.msh", {1}},
      {"cad/hexme/msh/s03o_pentagon.msh", {1}},
      {"cad/gmsh/msh/examples/boolean/extrude.msh", {1, 2, 3, 4, 5}},
      {"cad/gmsh/msh/examples/boolean/pipe.msh", {1, 2}},  // along a helix
      {"geo/meshing/bent_tube.msh", {1, 2}},
      {"geo/meshing/s_bend.msh", {1, 2, 3}},
      {"geo/meshing/half_torus.msh", {1}},
      // accepted by sweep verification: its curved linking surface is meshed with the forged
      // corner types (detect_assembly() gives it their map scheme)
      {"geo/verify/curved_link.msh", {3}},
  };
  std::size_t total = 0;
  for(const Expected_model& em : models)
    BOOST_TEST_CONTEXT(em.file)
    {
      const auto r = run_model(em.file, Sweep_placement::HARMONIC);
      internal::Triangle_projector input;
      const double diag = input_triangulation(r->brep, input);
      BOOST_TEST(r->hex.volumes.size() == r->brep.volumes.size());
      for(int id : em.meshed) {
        const Volume_hexahedra* v = r->hex.volume(id);
        BOOST_REQUIRE(v != nullptr);
        BOOST_TEST_CONTEXT("volume " << id) { BOOST_TEST(v->reason == ""); BOOST_TEST(v->meshed()); }
      }
      for(const Volume_hexahedra& v : r->hex.volumes) {
        BOOST_TEST_CONTEXT("volume " << v.volume << " " << to_string(v.status) << " " << v.reason)
        {
          const Sweep_scheme& s = r->detection.detection.volumes[r->brep.volume_index(v.volume)].sweep;
          // a one-to-one volume whose surfaces are meshed is swept; others say why not
          if(s.variety == Sweep_variety::ONE_TO_ONE && v.status != Hex_status::NO_SURFACE_MESH) BOOST_TEST(v.meshed());
          if(s.variety == Sweep_variety::MANY_TO_ONE || s.variety == Sweep_variety::MANY_TO_MANY)
            BOOST_TEST((v.meshed() ? v.pieces > 1 : v.status != Hex_status::MESHED));
          if(!s.has_sweep()) BOOST_TEST(v.status == Hex_status::NOT_SWEEPABLE);
          if(!v.meshed()) {
            BOOST_TEST(!v.reason.empty());
            BOOST_TEST(r->surfaces.mesh.volume(v.volume) == nullptr);
            continue;
          }
          check_volume(*r, v, input, diag);
          total += v.hexahedra;
        }
      }
    }
  BOOST_TEST(total > 20000u);
}

// Sweeps with submapped surfaces (White & Tautges 2000, §2 "Submapped mesh"): linking surfaces
// that are two planar L's, the columns of the sweep crossing the staircase curve between them, or
// two L's on a cylinder (a rotational sweep); sources that are a submapped U, T or L.
BOOST_AUTO_TEST_CASE(sweeps_with_submapped_surfaces_are_valid)
{
  for(const std::string f : {"geo/meshing/stair_box.msh", "geo/meshing/stair_sector.msh", "geo/meshing/u_profile.msh",
                             "geo/meshing/t_profile.msh", "geo/meshing/l_profile.msh"})
    BOOST_TEST_CONTEXT(f)
    {
      const auto r = run_model(f, Sweep_placement::HARMONIC);
      internal::Triangle_projector input;
      const double diag = input_triangulation(r->brep, input);
      std::size_t submapped = 0;
      for(const auto& rep : r->surfaces.surfaces) submapped += rep.meshed && rep.method == Surface_mesh_method::SUBMAP;
      BOOST_TEST(submapped >= 1u);
      BOOST_REQUIRE(r->hex.volumes.size() == 1u);
      const Volume_hexahedra& v = r->hex.volumes[0];
      BOOST_TEST_CONTEXT("volume " << v.volume << " " << v.reason)
      {
        BOOST_REQUIRE(v.meshed());
        check_volume(*r, v, input, diag);
        BOOST_TEST_MESSAGE(f << ": " << v.hexahedra << " hexahedra, min scaled Jacobian " << v.min_scaled_jacobian());
      }
    }
}

// An extruded plate with round holes whose triangulation (h = 0.1) is coarser than the hex size
// (0.03): the hole walls are faceted, each height's section another polygon, so the rows of the
// linking meshes lie up to a facet's sagitta (0.004) off the straight columns. The interior
// nodes must not follow that wobble (they did: min scaled Jacobian 0.59, the source's wall quads
// sheared in the first rings); with the wobble dropped from the cage they stay the source's.
BOOST_AUTO_TEST_CASE(faceted_hole_walls_do_not_shear_the_interior_layers)
{
  std::unique_ptr<Model_run> r(new Model_run);
  r->brep = read_gmsh(data_dir + "geo/meshing/faceted_holes_plate.msh");
  r->detection = detect_assembly(r->brep, parameters::number_of_threads(1));
  Surface_meshing_options opt;
  opt.intervals.size = 0.03;
  r->surfaces = mesh_surfaces(r->brep, r->detection, opt);
  r->hex = sweep_hexahedra(r->brep, r->detection, r->surfaces.mesh, parameters::number_of_threads(1));
  BOOST_REQUIRE(r->hex.volumes.size() == 1u);
  const Volume_hexahedra& v = r->hex.volumes[0];
  BOOST_REQUIRE(v.meshed());
  BOOST_TEST(v.layers == 20u);
  internal::Triangle_projector input;
  const double diag = input_triangulation(r->brep, input);
  check_volume(*r, v, input, diag);
  const Surface_mesh_report* src = r->surfaces.report(v.source);
  BOOST_REQUIRE(src != nullptr);
  BOOST_TEST_MESSAGE("faceted holes: source min scaled Jacobian " << src->min_scaled_jacobian << ", hexahedra "
                                                                 << v.min_scaled_jacobian());
  BOOST_TEST(v.min_scaled_jacobian() > 0.63);
}

BOOST_AUTO_TEST_CASE(twisted_and_revolved_models_with_least_squares_and_threads)
{
  for(const std::string f : {"geo/twisted_plate_180.msh", "geo/revolved_frame.msh", "cad/gmsh/msh/examples/boolean/extrude.msh"})
    BOOST_TEST_CONTEXT(f)
    {
      const auto h = run_model(f, Sweep_placement::HARMONIC, 1);
      const auto l = run_model(f, Sweep_placement::LEAST_SQUARES, 1);
      const auto t = run_model(f, Sweep_placement::HARMONIC, 3);
      BOOST_TEST(l->hex.number_meshed() == h->hex.number_meshed());
      BOOST_TEST(l->hex.hexahedra == h->hex.hexahedra);
      BOOST_TEST(all_hexahedra_valid(l->surfaces.mesh));
      // three threads: the same mesh as one
      BOOST_TEST(t->surfaces.mesh.nodes == h->surfaces.mesh.nodes);
      BOOST_REQUIRE(t->surfaces.mesh.volumes.size() == h->surfaces.mesh.volumes.size());
      for(std::size_t i = 0; i < h->surfaces.mesh.volumes.size(); ++i)
        BOOST_TEST(t->surfaces.mesh.volumes[i].hexahedra == h->surfaces.mesh.volumes[i].hexahedra);
    }
}

BOOST_AUTO_TEST_CASE(gmsh_reads_the_hexahedra_back)
{
  for(const std::string f : {"geo/twisted_plate.msh", "cad/gmsh/msh/examples/boolean/extrude.msh"}) {
    const auto r = run_model(f, Sweep_placement::HARMONIC);
    BOOST_REQUIRE(r->hex.hexahedra > 0u);
    const std::string out = "test_sweep_hexahedra_out.msh";
    write_gmsh_mesh(out, r->brep, r->surfaces.mesh);
#ifdef CGAL_SWEEP_USE_GMSH
    gmsh::initialize();
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::open(out);
    std::size_t hexes = 0;
    for(const Sweep_mesh::Volume_block& b : r->surfaces.mesh.volumes) {
      std::vector<int> types;
      std::vector<std::vector<std::size_t> > tags, nodes;
      gmsh::model::mesh::getElements(types, tags, nodes, 3, b.id);
      BOOST_REQUIRE(types.size() == 1u);
      BOOST_TEST(types[0] == 5);  // 8-node hexahedron
      BOOST_TEST(tags[0].size() == b.hexahedra.size());
      hexes += tags[0].size();
      // the same corners in the same order (gmsh's node tags are ours + 1)
      BOOST_TEST(nodes[0][0] == std::size_t(b.hexahedra[0][0]) + 1);
      BOOST_TEST(nodes[0][7] == std::size_t(b.hexahedra[0][7]) + 1);
    }
    BOOST_TEST(hexes == r->hex.hexahedra);
    gmsh::finalize();
#else
    BOOST_TEST_MESSAGE("gmsh API not available: read-back skipped");
#endif
    std::remove(out.c_str());
  }
}

namespace {

struct Expected_multisweep
{
  std::string file;
  int volume;
  std::size_t pieces;                   // one-to-one pieces after imprinting
  std::vector<int> imprinted;           // caps split by the imprints
  double min_quality;                   // measured minimum scaled Jacobian, minus a margin
  std::size_t hexahedra = 0;            // when not 0, the hexahedra counted on the mesh
};

// The checks of one row: volume `em.volume` of the model run `r` meshed without a reason, with
// the expected pieces, imprinted caps, hexahedra (when given) and at least the expected quality,
// and valid as check_volume() has it. Returns the volume's result for further checks.
const Volume_hexahedra& check_multisweep_row(const Model_run& r, const Expected_multisweep& em)
{
  internal::Triangle_projector input;
  const double diag = input_triangulation(r.brep, input);
  const Volume_hexahedra* v = r.hex.volume(em.volume);
  BOOST_REQUIRE(v != nullptr);
  BOOST_TEST(v->reason == "");
  BOOST_REQUIRE(v->meshed());
  BOOST_TEST(v->pieces == em.pieces);
  BOOST_TEST(v->imprinted_surfaces == em.imprinted);
  if(em.hexahedra) BOOST_TEST(v->hexahedra == em.hexahedra);
  BOOST_TEST(v->min_scaled_jacobian() >= em.min_quality);
  check_volume(r, *v, input, diag);
  return *v;
}

} // namespace

// Many-to-one and many-to-many volumes: imprinted, split into one-to-one pieces, swept into one
// conformal valid hex mesh per volume. The pieces and imprinted caps were counted by hand from the
// geometry (the .geo comments), e.g. the boss on a plate: its circle imprinted on the bottom, two
// pieces; the stepped block with a pocket and a blind hole: five pieces on the bottom.
BOOST_AUTO_TEST_CASE(every_multisweep_volume_of_the_models_is_swept_validly)
{
  const std::vector<Expected_multisweep> models = {
      {"geo/box_blind_hole.msh", 3, 2, {5}, 0.55},
      {"geo/rotated_box_blind_hole.msh", 3, 2, {5}, 0.6},
      {"geo/stepped.msh", 4, 3, {5}, 0.5},
      {"geo/blind_holes_both_sides.msh", 4, 3, {3, 5}, 0.6},
      {"geo/multisweep/boss_on_plate.msh", 3, 2, {5}, 0.6},
      {"geo/multisweep/stepped_pocket.msh", 7, 5, {5}, 0.22},
      {"geo/multisweep/two_bosses_through_hole.msh", 7, 4, {2, 3}, 0.38},
      // a block drafted on every side with one straight hole from the bottom (many-to-one): the
      // hole's imprint carried up through the shrinking cross-section to the top (0.659 measured)
      {"geo/multisweep/drafted_block_hole.msh", 4, 2, {4}, 0.6, 2778},
      // a hole from the bottom whose circle passes the boss's foot 0.0025 outside it (0.327 measured)
      {"geo/multisweep/boss_grazing_hole.msh", 5, 3, {3, 5}, 0.3, 4326},
      {"geo/assembly/cylinder_stack.msh", 1, 2, {12}, 0.38},
      {"geo/assembly/cylinder_stack.msh", 2, 2, {6}, 0.5},
      {"geo/assembly/mixed.msh", 1, 2, {14}, 0.6},
      {"geo/assembly/four_blocks.msh", 1, 2, {5}, 0.95},
      // submapped linking surfaces (stairs flush on one side)
      {"geo/stairs/stair4_holes.msh", 8, 5, {3}, 0.5},
      // a pocket of 1 x 1 intervals in a tread: every loop of a cap gets at least 6 intervals
      // (its imprint is a hole of the bottom's arrangement), its floor is two quads; 0.293
      // measured (0.342 while the mapped treads kept their scheme's equal opposite sides)
      {"geo/stairs/stair4_sides.msh", 8, 5, {3}, 0.27},
      // a corner of a face on a skipped node: meshed by the triangle-pair fallback
      {"geo/stairs/stair3_inverted.msh", 7, 4, {5}, 0.32},
      {"geo/stairs/stair5_mirrored.msh", 9, 6, {5}, 0.4},  // 0.41 (0.47 before the fold check measured quads against the normals at their corners)
      // real CAD: a box with a blind quarter-cylinder notch (HexMe s07o), a coaxial cylinder with a
      // groove whose top and bottom circles are one column of the arrangement (gmsh benchmark)
      {"cad/hexme/msh/s07o_notch.msh", 1, 2, {1}, 0.6},
      {"cad/gmsh/msh/benchmarks/brep/cylinder2.msh", 1, 3, {1, 7}, 0.6},
      // linking surfaces not parallel to the sweep: the caps' loops placed in the arrangement by
      // the slabs' cage maps. The block's outline overhangs the lower outline of the drafted plate
      // (refused as a projection); drafted walls on three levels; a drafted blind hole
      {"geo/multisweep/overhang_step.msh", 3, 2, {2}, 0.25},
      {"geo/multisweep/drafted_steps.msh", 4, 3, {2}, 0.45},
      {"geo/multisweep/drafted_hole.msh", 3, 2, {5}, 0.3},
      // a strongly tapered blind hole (r 0.5 to 0.9 over 1.4): the arrangement in the frame of the
      // top, where the hole is widest
      {"geo/multisweep/tapered_hole.msh", 3, 2, {5}, 0.22},
      // tilted caps (35 degrees to the sweep), imprinted in their own geometry: the bosses' tops cut
      // by one tilted plane; a plate's bottom cut by a tilted plane, the boss circles imprinted on it
      {"geo/multisweep/tilted_bosses.msh", 6, 3, {5}, 0.4, 1224},
      {"geo/multisweep/tilted_floor.msh", 6, 3, {5}, 0.45, 762},
      // walls between two caps facing the same way (a counterbore's from the top down to its
      // floor, the step between two pocket floors): their counts tie the caps' levels; without
      // them the nut's top was put on two layers (5 by its sides, 6 by the bore and the
      // counterbore) and the pockets' floors on wrong ones
      {"geo/multisweep/counterbored_hex_nut.msh", 12, 2, {4}, 0.6, 1497},
      {"geo/multisweep/two_level_pocket_holes.msh", 8, 5, {3, 5, 21}, 0.35, 2454},
      // HexMe i15o_s8 (MAMBO S8): ten caps on six layers along x. The outlines of the block's two
      // ends (x = -19, 19), of the lugs' (x = -5, 5) and the cylinder's rims are one curve each
      // seen along the sweep; the T-bars' tapered ends make their columns lean and the slabs'
      // maps put them up to 0.5 apart (edges of 4.5 and more): one loop each of the arrangement
      // (refused before: the loops crossed at 8 points); 0.519 measured
      {"cad/hexme/msh/i15o_s8.msh", 1, 5, {}, 0.45, 856},
      // flat annuli as caps (periodic): meshed by the imprinting, each circle keeps its own
      // count (the boss's rim, the counterbore and the bore all had the bore's 6: min 0.009)
      {"geo/multisweep/boss_counterbore_slot.msh", 9, 3, {5}, 0.33, 939},
      // the hub's rims above and below the disc: one loop of the arrangement (their polygons,
      // placed 0.03 apart by the slabs' maps, crossed at 3 points)
      // 0.337 since the walls' layers are at the caps' heights (0.592 before): the hub's face has
      // another split there, a quad with three nodes on the hub's circle (160 degrees)
      {"geo/multisweep/pulley_hub_keyway.msh", 6, 2, {}, 0.3, 997},
  };

  std::string last;
  std::unique_ptr<Model_run> r;
  for(const Expected_multisweep& em : models)
    BOOST_TEST_CONTEXT(em.file << " volume " << em.volume)
    {
      if(em.file != last) { r = run_model(em.file, Sweep_placement::HARMONIC); last = em.file; }
      const Volume_hexahedra& v = check_multisweep_row(*r, em);
      BOOST_TEST(v.min_scaled_jacobian() >= 0.2);
      // every cap has quads on it, and the layers of the pieces end on caps
      const Sweep_scheme& s = r->detection.detection.volumes[r->brep.volume_index(em.volume)].sweep;
      const Imprinted_volume* iv = nullptr;
      for(const auto& x : r->surfaces.imprinted)
        if(x.volume == em.volume) iv = &x;
      BOOST_REQUIRE(iv != nullptr);
      BOOST_TEST(iv->cap_layers.size() == s.sources.size() + s.targets.size());
      for(const auto& p : iv->pieces) {
        BOOST_TEST(p.first_layer < p.last_layer);
        BOOST_TEST(p.quads > 0u);
        BOOST_TEST(std::count(s.targets.begin(), s.targets.end(), p.bottom) + std::count(s.sources.begin(), s.sources.end(), p.bottom) == 1);
      }
    }
  // the same mesh on a second run
  const auto a = run_model("geo/multisweep/two_bosses_through_hole.msh", Sweep_placement::HARMONIC);
  const auto b = run_model("geo/multisweep/two_bosses_through_hole.msh", Sweep_placement::HARMONIC);
  BOOST_TEST(a->surfaces.mesh.nodes == b->surfaces.mesh.nodes);
  BOOST_TEST(a->surfaces.mesh.volumes[0].hexahedra == b->surfaces.mesh.volumes[0].hexahedra);
}

// Cylinders with windows in their walls (cylinder_window.geo: one window on the wall's seam;
// cylinder_two_windows.geo: two windows on overlapping levels; cylinder_t_window.geo: a T-shaped
// window whose bar's top arc runs over three arcs below it): each wall is a periodic linking
// surface with holes (mesh_periodic_surface_with_holes()) whose columns stand at the angles of the
// windows' vertices (Interval_options::hole_columns), so a rim under a window and the rim over it
// are one loop of the arrangement and the windows' arcs lie on the rims' columns. Valid,
// conformal (measured min scaled Jacobians 0.753, 0.663, 0.623; 0.465 and 0.017 for the first two
// before a sharp corner on a node the all-quad split skips got a quad of its own: the corner of a
// window's imprint on the bottom's circle, cut by the coarse polygon, left a quad of 168 degrees
// next to it in every layer; before the sector columns the first was 0.050 and the other two
// were refused: their imprints crossed).
// HexMe i01o_m1 (MAMBO M1): the face of the arrangement between two imprinted loops whose spacing
// differs sharply (graded_ring.geo in data/geo/meshing is that face) is meshed by the split with
// sizes graded from the boundary's fine edges; three pieces, valid (0.264 measured; 0.179 with the
// finer uniform splits).
BOOST_AUTO_TEST_CASE(multisweeps_with_a_windowed_wall_and_a_graded_face_are_valid)
{
  const std::vector<Expected_multisweep> models = {
      {"geo/multisweep/cylinder_window.msh", 1, 3, {9, 11}, 0.68},  // 0.698 (0.704 while small drifts of the slab maps had harmonic cages)
      {"geo/multisweep/cylinder_two_windows.msh", 1, 5, {15, 17}, 0.6},
      {"geo/multisweep/cylinder_t_window.msh", 1, 7, {8, 9, 13}, 0.5},
      {"cad/hexme/msh/i01o_m1.msh", 1, 3, {3}, 0.25},
  };
  for(const Expected_multisweep& em : models)
    BOOST_TEST_CONTEXT(em.file)
    {
      const auto r = run_model(em.file, Sweep_placement::HARMONIC);
      check_multisweep_row(*r, em);
    }
}

// The frame of the arrangement (Cai & Tautges 2014, Algorithm 2): the cap layer with the most
// cap-loop nodes, counted from the bottom cap. cylinder_window: the bottom (36 nodes, as many as
// the top; the lowest wins; the notch's floor and ceiling have 10 each), although step 1 counts its
// layers from another cap; a given cap layer (the notch's ceiling, layer 9) is kept where its sweep
// is valid, and a layer that is no cap layer is refused. gmsh's t20 volume 4: the finest cap layer
// is the top (layer 10), whose frame inverts hexahedra next to the cone; imprint_volume_checked()
// imprints again in the frame of the bottom layer, which sweeps validly, and the mesh keeps the
// nodes and quads of that imprint only (those of a direct imprint in that frame, with the faces'
// meshes of the split it kept, Paving_options::adaptive_split).
BOOST_AUTO_TEST_CASE(an_arrangement_frame_that_inverts_hexahedra_falls_back_to_the_bottom_layer)
{
  struct Setup
  {
    Faceted_brep brep;
    Assembly_detection det;
    Surface_meshing sm;
    Index vi = 0;
    std::vector<std::vector<Sweep_mesh::Quad>> quads;  // the surface meshes before the caps were imprinted
  };
  auto setup = [](const std::string& file, int volume) {
    auto u = std::make_unique<Setup>();
    u->brep = read_gmsh(data_dir + file);
    u->det = detect_assembly(u->brep, parameters::number_of_threads(1));
    u->sm = mesh_surfaces(u->brep, u->det);
    u->vi = u->brep.volume_index(volume);
    const Sweep_scheme& sw = u->det.detection.volumes[u->vi].sweep;
    u->quads.assign(u->brep.surfaces.size(), {});
    for(const auto& p : u->sm.mesh.surfaces) u->quads[u->brep.surface_index(p.id)] = p.quads;
    for(int id : sw.sources) u->quads[u->brep.surface_index(id)].clear();
    for(int id : sw.targets) u->quads[u->brep.surface_index(id)].clear();
    return u;
  };
  const Paving_options paving = Surface_meshing_options().paving;
  {
    const auto u = setup("geo/multisweep/cylinder_window.msh", 1);
    const Sweep_scheme& sw = u->det.detection.volumes[u->vi].sweep;
    BOOST_REQUIRE(sw.variety == Sweep_variety::MANY_TO_MANY);
    Sweep_mesh m0 = u->sm.mesh;
    auto q0 = u->quads;
    // the rims under and over the window on one column, as mesh_surfaces() imprints it
    const auto same = internal::same_arrangement_columns(u->sm, sw);
    BOOST_TEST(!same.empty());
    const Imprinted_volume finest = internal::imprint_volume(u->brep, u->vi, sw, u->sm.curves, m0, q0, paving,
                                                             internal::Arrangement_frame::FINEST_CAP_LAYER, 0, same);
    BOOST_TEST(finest.frame_layer == 0u);
    BOOST_TEST((finest.transitions == std::vector<std::size_t>{0, 4, 9, 12}));
    BOOST_TEST(internal::sweep_imprinted_volume(finest, m0, 0., false).meshed());
    Sweep_mesh m1 = u->sm.mesh;
    auto q1 = u->quads;
    const Imprinted_volume ceiling =
        internal::imprint_volume_checked(u->brep, u->vi, sw, u->sm.curves, m1, q1, paving, internal::Arrangement_frame::GIVEN_LAYER, 9);
    BOOST_TEST(ceiling.frame_layer == 9u);
    BOOST_TEST(m1.nodes.size() > u->sm.mesh.nodes.size());  // the new cap nodes
    BOOST_TEST(internal::sweep_imprinted_volume(ceiling, m1, 0., false).meshed());
    Sweep_mesh m3 = u->sm.mesh;
    auto q3 = u->quads;
    BOOST_CHECK_THROW(internal::imprint_volume(u->brep, u->vi, sw, u->sm.curves, m3, q3, paving, internal::Arrangement_frame::GIVEN_LAYER, 5),
                      internal::Sweep_failure);
  }
  {
    const auto u = setup("cad/gmsh/msh/tutorials/t20.msh", 4);
    const Sweep_scheme& sw = u->det.detection.volumes[u->vi].sweep;
    Sweep_mesh m0 = u->sm.mesh;
    auto q0 = u->quads;
    const Imprinted_volume top = internal::imprint_volume(u->brep, u->vi, sw, u->sm.curves, m0, q0, paving);
    BOOST_TEST(top.frame_layer == 10u);
    const Volume_hexahedra h0 = internal::sweep_imprinted_volume(top, m0, 0., false);
    BOOST_TEST(h0.status == Hex_status::INVERTED);
    Sweep_mesh m2 = u->sm.mesh;
    auto q2 = u->quads;
    const Imprinted_volume checked = internal::imprint_volume_checked(u->brep, u->vi, sw, u->sm.curves, m2, q2, paving);
    Paving_options kept = paving;
    kept.adaptive_split = checked.adapted_paving;
    Sweep_mesh m1 = u->sm.mesh;
    auto q1 = u->quads;
    const Imprinted_volume bottom =
        internal::imprint_volume(u->brep, u->vi, sw, u->sm.curves, m1, q1, kept, internal::Arrangement_frame::LOWEST_LAYER);
    BOOST_TEST(checked.frame_layer == 0u);
    BOOST_TEST(m2.nodes.size() == m1.nodes.size());
    BOOST_TEST(m2.node_owners.size() == m2.nodes.size());
    BOOST_TEST(q2 == q1);
    const Volume_hexahedra h2 = internal::sweep_imprinted_volume(checked, m2, 0.);
    BOOST_TEST(h2.reason == "");
    BOOST_TEST(h2.meshed());
    BOOST_TEST(h2.min_scaled_jacobian() > 0.02);
  }
}

// The sector columns of a windowed wall (cylinder_t_window.geo, axis z): the T window's vertices
// lie at four angles about the axis; on every lattice column of the wall the nodes of the
// window's arcs stand at the angle of the rim's node of that column (the columns are straight),
// and the curves that cross a sector break are meshed piece by piece.
BOOST_AUTO_TEST_CASE(windowed_walls_have_columns_at_the_windows_vertices)
{
  const auto r = run_model("geo/multisweep/cylinder_t_window.msh", Sweep_placement::HARMONIC);
  const Sweep_mesh& m = r->surfaces.mesh;
  const Index s = r->brep.surface_index(7);
  BOOST_REQUIRE(s != invalid_index);
  BOOST_REQUIRE_EQUAL(r->brep.surfaces[s].loops.size(), 3u);
  const Structured_surface_mesh* g = r->surfaces.structured_mesh(7);
  BOOST_REQUIRE(g != nullptr);
  BOOST_REQUIRE(g->periodic && g->submap);
  auto angle = [&](Mesh_node_index q) { return std::atan2(m.nodes[q].y(), m.nodes[q].x()); };
  std::set<Mesh_node_index> hole_nodes;
  for(const auto& L : r->brep.surfaces[s].loops)
    for(const auto& u : L.uses) {
      const auto& cn = r->surfaces.curves.curve_nodes[u.curve];
      if(std::abs(m.nodes[cn.front()].z() - m.nodes[cn.back()].z()) > 1e-9 || m.nodes[cn.front()].z() < 1 || m.nodes[cn.front()].z() > 9) continue;
      hole_nodes.insert(cn.begin(), cn.end());  // the window's arcs (z 3, 6, 8)
    }
  BOOST_TEST(hole_nodes.size() >= 10u);
  std::size_t checked = 0, vertices = 0;
  for(std::size_t i = 0; i < g->ni; ++i)
    for(std::size_t j = 1; j < g->nj; ++j) {
      const Mesh_node_index q = g->at(i, j);
      if(q == Structured_surface_mesh::none || !hole_nodes.count(q)) continue;
      double d = angle(q) - angle(g->at(i, 0));
      d -= 2 * CGAL_PI * std::floor((d + CGAL_PI) / (2 * CGAL_PI));
      // a corner exactly; the arcs' other nodes within 1 % of a column (even spacing by arc length
      // on the arcs' and the rim's polylines, whose facets differ)
      const bool corner = m.node_owners[q].dimension == 0;
      const double tol = corner ? 1e-5 : 0.01 * 2 * CGAL_PI / double(g->ni);
      BOOST_TEST(std::abs(d) < tol, "column " << i << " row " << j << ": " << d << " rad off the rim's node");
      ++checked;
      vertices += corner;
    }
  BOOST_TEST(checked == hole_nodes.size());
  BOOST_TEST(vertices == 8u);  // the window's eight corners
  // the bar's top arc (z 8) has as many intervals as the three arcs under it (z 6, 3, 6) together,
  // and each of those as many as the rim's nodes between the same angles
  const auto& ia = r->surfaces.intervals;
  BOOST_TEST(ia.feasible);
  std::size_t pieced = 0;
  for(Index c = 0; c < r->brep.curves.size(); ++c) pieced += ia.curve_pieces[c].size() > 1;
  BOOST_TEST(pieced >= 3u);  // both rims and the bar's top arc cross sector breaks
}

// The map of a layer into the arrangement (Cai & Tautges 2014, Algorithm 2): the identity where
// no loop point moves; an affine motion of the loops is reproduced inside the cage (harmonic
// coordinates), in its hole and outside it (mean value coordinates).
BOOST_AUTO_TEST_CASE(layer_frame_maps_reproduce_affine_motions_of_the_loops)
{
  typedef internal::SPoint_2 P;
  const internal::Layer_frame_map::Loops loops = {{P(0, 0), P(4, 0), P(4, 3), P(0, 3)}, {P(1.5, 1), P(2.5, 1), P(2.5, 2), P(1.5, 2)}};
  auto affine = [](const P& p) { return P(1.1 * p.x() + 0.2 * p.y() - 0.3, -0.1 * p.x() + 0.9 * p.y() + 0.5); };
  internal::Layer_frame_map::Loops image = loops;
  for(auto& L : image)
    for(auto& p : L) p = affine(p);
  const internal::Layer_frame_map still(loops, loops, 1e-12);
  BOOST_TEST(still.is_identity());
  BOOST_TEST(still(P(0.7, 0.4)) == P(0.7, 0.4));
  const internal::Layer_frame_map f(loops, image, 1e-12);
  BOOST_TEST(!f.is_identity());
  BOOST_TEST(f.drift() > 0.5);
  BOOST_TEST(f.covers(P(0.5, 0.5)));
  BOOST_TEST(!f.covers(P(2, 1.5)));  // in the hole
  BOOST_TEST(!f.covers(P(5, 1)));
  for(const P& p : {P(0.5, 0.5), P(3.2, 2.6), P(1, 1.5), P(2, 1.5), P(5, 1), P(-1, 4)}) {
    const P q = f(p), e = affine(p);
    BOOST_TEST(std::sqrt(CGAL::squared_distance(q, e)) < 1e-6, p << " -> " << q << ", expected " << e);
  }
}

// gmsh's t20 (slabs of a hexagonal part with a conical bottom and a chamfered top): the sweep runs
// along the linking surfaces, not along the first target's normal (a 30-degree cone); the columns
// of the mapped walls lean, and the top caps' loops, mapped through the slab's cage, no longer
// cross. The caps tilted 31 degrees to the sweep (the cone, the chamfer's corners) are height fields
// over the plane across it and are imprinted in their own geometry: four pieces per slab, meshed in
// the frame of the bottom layer (the fallback of imprint_volume_checked()). The
// chamfered cube (swept across, two 45-degree bevels among its four caps) likewise: it is meshed.
BOOST_AUTO_TEST_CASE(tilted_caps_of_t20_and_of_a_chamfered_cube_are_imprinted)
{
  const auto r = run_model("cad/gmsh/msh/tutorials/t20.msh", Sweep_placement::HARMONIC);
  for(const auto& s : r->surfaces.skipped)
    BOOST_TEST((s.volume != 4 && s.volume != 6), "volume " << s.volume << ": " << s.reason);
  int seen = 0;
  for(const auto& iv : r->surfaces.imprinted)
    if(iv.volume == 4 || iv.volume == 6) {
      ++seen;
      BOOST_TEST(iv.pieces.size() == 4u);
      BOOST_TEST(iv.sources.size() == 4u);
      BOOST_TEST(iv.targets.size() == 1u);
      BOOST_TEST(iv.frame_layer == 0u);  // in the top's frame (layer 10), 20 hexahedra next to the cone invert
    }
  BOOST_TEST(seen == 2);
  {
    internal::Triangle_projector input;
    const double diag = input_triangulation(r->brep, input);
    for(int id : {4, 6})
      BOOST_TEST_CONTEXT("t20 volume " << id)
      {
        const Volume_hexahedra* v = r->hex.volume(id);
        BOOST_REQUIRE(v != nullptr);
        BOOST_TEST(v->reason == "");
        BOOST_REQUIRE(v->meshed());
        BOOST_TEST(v->hexahedra == 320u);  // 300 before the sharp corners on skipped nodes got quads of their own
        BOOST_TEST(v->min_scaled_jacobian() > 0.02);  // 0.029: a quad of a sliver cap's 3-degree corner (no composite caps here)
        check_volume(*r, *v, input, diag);
      }
  }
  const auto c = run_model("geo/forging/chamfered_cube.msh", Sweep_placement::HARMONIC);
  BOOST_TEST(c->surfaces.skipped.empty());
  const Volume_hexahedra* v = c->hex.volume(1);
  BOOST_REQUIRE(v != nullptr);
  BOOST_TEST(v->meshed(), v->reason);
  BOOST_TEST(v->pieces == 2u);
  BOOST_TEST(v->min_scaled_jacobian() >= 0.4);  // 0.436 measured
  internal::Triangle_projector input;
  const double diag = input_triangulation(c->brep, input);
  check_volume(*c, *v, input, diag);
}

// Sliver caps (a corner of a few degrees at the curve to a neighbour cap facing the same way) are
// meshed as one composite surface with that neighbour, and the mesh is given back to the user's
// surfaces: t20's top caps (above: 0.029 without composites), a block whose top is split along a
// near-diagonal, a tapered chamfer, a boss plate with a sliver and a blind hole (a multisweep with a
// composite cap), and a split that is no sliver (nothing changes).
BOOST_AUTO_TEST_CASE(sliver_caps_are_meshed_as_composite_surfaces)
{
  struct Case
  {
    const char* file;
    std::vector<Composite_surface> composites;  // id, members, curves (sliver_angle checked below)
    int volume;
    std::size_t pieces;                          // 0: one-to-one
    std::size_t hexahedra;
    double min_quality;
    std::vector<int> tangent_volumes;            // Composite_options::tangent_volumes
    bool tangent;                                // the composites join tangent caps
  };
  const std::vector<Case> cases = {
      {"cad/gmsh/msh/tutorials/t20.msh", {{41, {41, 42, 43, 44}, {91, 92, 93}, 0}, {60, {60, 61, 62, 63}, {119, 120, 121}, 0}}, 4, 0, 180, 0.35},  // 0.383
      {"geo/composite/sliver_split_block.msh", {{6, {6, 7}, {100}, 0}}, 1, 0, 612, 0.95},                  // 0.999
      // the same split line as two curves, one of them with the sliver's corner: both are dropped
      {"geo/composite/sliver_split_polyline.msh", {{6, {6, 7}, {100, 101}, 0}}, 1, 0, 612, 0.95},          // 0.999
      {"geo/composite/sliver_chamfer_block.msh", {{2, {2, 3}, {7}, 0}}, 1, 0, 612, 0.75},                  // 0.799
      {"geo/composite/sliver_split_boss_plate.msh", {{3, {3, 4}, {100}, 0}}, 5, 3, 2070, 0.55},            // 0.625
      {"geo/composite/sliver_split_negative.msh", {}, 1, 2, 1488, 0.3},                                    // 0.351, 20.6-degree corner
      {"geo/composite/cyl_chord_sliver.msh", {{2, {2, 3}, {100}, 0}}, 1, 0, 2583, 0.7},                    // 0.763 (0.050 without)
      {"geo/composite/boss_top_chord.msh", {{8, {8, 9}, {100}, 0}}, 3, 2, 2004, 0.65},                     // 0.706 (inverted without)
      {"geo/composite/both_sides_slivers.msh", {{3, {3, 4}, {100}, 0}, {7, {6, 7}, {101}, 0}}, 3, 2, 1860, 0.6},  // 0.661 (0.050)
      // with tangent joins: the same flat top (one plane), and a block with rounded edges whose top
      // (face, fillets, corner patches) and bottom are one cap each; without, its multisweep is
      // refused (a fillet's triangle stands at 77 degrees to the sweep)
      {"geo/composite/sliver_split_negative.msh", {{6, {6, 7}, {100}, 0}}, 1, 0, 612, 0.95, {1}, true},     // 0.995
      {"geo/verify/rounded_block.msh",
       {{9, {3, 6, 9, 10, 14, 17, 18, 22, 25}, {8, 9, 10, 18, 24, 25, 26, 28, 37, 42, 43, 45}, 0},
        {11, {4, 7, 11, 12, 15, 19, 20, 23, 26}, {11, 12, 13, 20, 29, 30, 31, 33, 38, 46, 47, 49}, 0}},
       1, 0, 1776, 0.2, {1}, true},                                                                        // 0.208
  };
  for(const Case& c : cases)
    BOOST_TEST_CONTEXT(c.file)
    {
      Model_run r;
      r.brep = read_gmsh(data_dir + c.file);
      const std::size_t user_surfaces = r.brep.surfaces.size();
      r.detection = detect_assembly(r.brep, parameters::number_of_threads(1));
      Composite_options copt;
      copt.tangent_volumes = c.tangent_volumes;
      Composite_caps caps = composite_sliver_caps(r.brep, r.detection, copt, parameters::number_of_threads(1));
      BOOST_REQUIRE(caps.composites.size() == c.composites.size());
      for(std::size_t k = 0; k < c.composites.size(); ++k) {
        BOOST_TEST(caps.composites[k].id == c.composites[k].id);
        BOOST_TEST(caps.composites[k].members == c.composites[k].members, boost::test_tools::per_element());
        BOOST_TEST(caps.composites[k].curves == c.composites[k].curves, boost::test_tools::per_element());
        BOOST_TEST(caps.composites[k].tangent == c.tangent);
        BOOST_TEST((caps.composites[k].sliver_angle < 10) == !c.tangent);
        // the composite B-rep has one surface for the members, and none of their inner curves
        for(int m : c.composites[k].members) BOOST_TEST((r.brep.surface_index(m) != invalid_index) == (m == c.composites[k].id));
        for(int id : c.composites[k].curves) BOOST_TEST(r.brep.curve_index(id) == invalid_index);
      }
      std::size_t joined = 0;
      for(const auto& cs : c.composites) joined += cs.members.size() - 1;
      BOOST_TEST(r.brep.surfaces.size() + joined == user_surfaces);
      r.surfaces = mesh_surfaces(r.brep, r.detection, Surface_meshing_options());
      r.hex = sweep_hexahedra(r.brep, r.detection, r.surfaces.mesh, parameters::number_of_threads(1));
      multisweep_hexahedra(r.surfaces.imprinted, r.surfaces.mesh, r.hex);
      const Volume_hexahedra* v = r.hex.volume(c.volume);
      BOOST_REQUIRE(v != nullptr);
      BOOST_REQUIRE(v->meshed());
      BOOST_TEST(v->pieces == c.pieces);
      BOOST_TEST(v->hexahedra == c.hexahedra);
      BOOST_TEST(v->min_scaled_jacobian() >= c.min_quality);
      const std::size_t quads = r.surfaces.mesh.number_of_quads();
      restore_composite_surfaces(caps, r.surfaces.mesh);
      BOOST_TEST(r.surfaces.mesh.number_of_quads() == quads);
      if(!caps.empty()) std::swap(r.brep, caps.original);  // the checks below on the user's B-rep
      // every member has a patch, its quads oriented like its triangles; surface nodes name user surfaces
      for(const auto& cs : c.composites)
        for(int m : cs.members) {
          const Sweep_mesh::Surface_patch* p = r.surfaces.mesh.surface(m);
          BOOST_REQUIRE(p != nullptr);
          // a sliver narrower than the quads may keep none (the quads across it go to its neighbour)
          BOOST_TEST((m != cs.id || !p->quads.empty()), "surface " << m);
          const Index s = r.brep.surface_index(m);
          std::size_t against = 0;
          for(const auto& q : p->quads) {
            const auto x = element_points(r.surfaces.mesh, q);
            const Vector_3 n = CGAL::cross_product(x[2] - x[0], x[3] - x[1]);
            const Point_3 g = CGAL::centroid(x[0], x[1], x[2], x[3]);
            double best = 1e300;
            Index near = invalid_index;
            for(Index t : r.brep.surfaces[s].triangles) {
              const auto& T = r.brep.triangles[t];
              const double d = CGAL::squared_distance(g, internal::SK::Triangle_3(r.brep.points[T[0]], r.brep.points[T[1]], r.brep.points[T[2]]));
              if(d < best) { best = d; near = t; }
            }
            against += n * r.brep.triangle_normal(near) <= 0;
          }
          BOOST_TEST(against == 0u, "surface " << m);
        }
      for(const auto& o : r.surfaces.mesh.node_owners)
        if(o.dimension == 2) BOOST_TEST(r.brep.surface_index(o.id) != invalid_index);
      internal::Triangle_projector input;
      const double diag = input_triangulation(r.brep, input);
      check_volume(r, *v, input, diag);
    }
}

// No composite where the model has a defect other than a repair (the rebuilt B-rep would name its
// nodes by position), nor for tangent caps of volumes that are not named; the model stays as it was.
BOOST_AUTO_TEST_CASE(composite_caps_leave_defective_models_and_unnamed_tangent_caps_alone)
{
  {
    Faceted_brep b = read_gmsh(data_dir + "cad/gmsh/msh/tutorials/t20.msh");
    Assembly_detection a = detect_assembly(b, parameters::number_of_threads(1));
    Faceted_brep::Defect d;
    d.kind = Faceted_brep::Defect_kind::FOLDED_TRIANGLE;
    d.message = "surface 1: folded triangle (a test)";
    b.defects.push_back(d);
    const std::size_t surfaces = b.surfaces.size();
    const Composite_caps caps = composite_sliver_caps(b, a, Composite_options(), parameters::number_of_threads(1));
    BOOST_TEST(caps.empty());
    BOOST_TEST(b.surfaces.size() == surfaces);
    BOOST_TEST(b.surface_index(42) != invalid_index);
    BOOST_TEST(a.detection.volumes[b.volume_index(4)].sweep.sources.size() == 4u);
  }
  {
    Faceted_brep b = read_gmsh(data_dir + "geo/verify/rounded_block.msh");
    Assembly_detection a = detect_assembly(b, parameters::number_of_threads(1));
    Composite_options o;
    o.tangent_volumes = {2};  // not its volume
    const Composite_caps caps = composite_sliver_caps(b, a, o, parameters::number_of_threads(1));
    BOOST_TEST(caps.empty());
    BOOST_TEST(a.detection.volumes[b.volume_index(1)].sweep.sources.size() == 9u);
  }
}

// A cap that is no height field over the plane across the sweep (a hemisphere: its triangles reach
// 90 degrees to the axis) is refused with the triangle and its angle; a tilted planar one is not.
BOOST_AUTO_TEST_CASE(caps_that_are_no_height_field_over_the_sweep_plane_are_refused)
{
  const Faceted_brep b = read_gmsh(data_dir + "geo/forging/hemisphere_on_cube.msh");
  int refused = 0, accepted = 0;
  for(Index s = 0; s < b.surfaces.size(); ++s) {
    const Faceted_brep::Vector_3 n = internal::mean_normal(b, s);
    std::string why;
    if(internal::is_height_field(b, s, n, why)) ++accepted;
    else {
      ++refused;
      BOOST_TEST(why.find("is not a height field") != std::string::npos, why);
      BOOST_TEST(why.find("degrees to the sweep") != std::string::npos, why);
    }
  }
  BOOST_TEST(refused == 1);  // the hemisphere
  BOOST_TEST(accepted == int(b.surfaces.size()) - 1);
  const Faceted_brep f = read_gmsh(data_dir + "geo/multisweep/tilted_floor.msh");
  std::string why;
  BOOST_TEST(internal::is_height_field(f, f.surface_index(5), Faceted_brep::Vector_3(0, 0, -1), why), why);
  BOOST_TEST(!internal::is_height_field(f, f.surface_index(5), Faceted_brep::Vector_3(1, 0, 0), why));  // 90 degrees off
}

// Walls from both sides whose outlines cross, seen along the sweep (Cai & Tautges 2014,
// Algorithm 4): blind_holes_crossing.geo (one hole from the top over one from the bottom: four faces
// in the arrangement, outside, top hole only, bottom hole only, both) and three_holes_crossing.geo
// (two holes from the top, each crossing one from the bottom: six faces); pockets, whose sides are
// mapped walls: a square pocket over a hole crossing two of its sides (pocket_hole_crossing.geo,
// and turned off the axes, pocket_hole_rotated.geo), a hole crossing one side twice
// (hole_under_pocket_side.geo), two pockets (pocket_pocket_crossing.geo: mapped walls on both
// sides), a slot over two holes (slot_over_two_holes.geo: six faces), a hole that cuts off a pocket's
// corner a tenth of an interval from it (hole_near_pocket_corner.geo), a hole across a pocket's
// rounded corners (rounded_pocket_hole.geo: quarter cylinders, mapped), a slot across a disc over two
// holes, one crossing 10 degrees from its circle's seam vertex (keyway_holes.geo), two slots from
// both sides crossing at four points, whose outside face needs the split's quads at reflex corners
// (cross_slots.geo). The interval assignment puts
// a column of both walls at each crossing point (Interval_assignment::crossing_nodes: the rim's and
// the floor's nodes of both walls there), the columns are one node of the arrangement and every
// face is one piece; every cap is split.
BOOST_AUTO_TEST_CASE(multisweeps_whose_wall_outlines_cross_are_meshed)
{
  struct Case { const char* file; int volume; std::size_t crossings, pieces; std::vector<int> imprinted; std::size_t hexahedra; double min_quality; };
  for(const Case& c : {Case{"geo/multisweep/blind_holes_crossing.msh", 4, 2, 4, {3, 5, 9, 10}, 3070, 0.6},
                       Case{"geo/multisweep/three_holes_crossing.msh", 5, 4, 6, {3, 5, 10, 11, 12}, 3493, 0.42},
                       Case{"geo/multisweep/pocket_hole_crossing.msh", 4, 2, 4, {3, 5, 12, 13}, 3335, 0.4},
                       Case{"geo/multisweep/pocket_hole_rotated.msh", 4, 2, 4, {3, 5, 12, 13}, 3498, 0.6},
                       Case{"geo/multisweep/hole_under_pocket_side.msh", 4, 2, 4, {3, 5, 12, 13}, 2940, 0.6},
                       Case{"geo/multisweep/pocket_pocket_crossing.msh", 4, 2, 4, {3, 5, 15, 16}, 3538, 0.6},
                       Case{"geo/multisweep/slot_over_two_holes.msh", 5, 4, 6, {3, 5, 13, 14, 15}, 1648, 0.5},
                       Case{"geo/multisweep/hole_near_pocket_corner.msh", 4, 2, 4, {3, 5, 12, 13}, 3293, 0.3},
                       Case{"geo/multisweep/rounded_pocket_hole.msh", 4, 2, 4, {3, 5, 16, 17}, 3346, 0.5},
                       Case{"geo/multisweep/keyway_holes.msh", 5, 4, 6, {2, 3, 10, 11, 12}, 2506, 0.35},
                       Case{"geo/multisweep/cross_slots.msh", 4, 4, 6, {3, 5, 15, 16}, 3006, 0.45}})
    BOOST_TEST_CONTEXT(c.file)
    {
      const auto r = run_model(c.file, Sweep_placement::HARMONIC);
      const auto& ia = r->surfaces.intervals;
      BOOST_REQUIRE(ia.feasible);
      BOOST_REQUIRE_EQUAL(ia.crossing_nodes.size(), c.crossings);
      const Sweep_mesh& m = r->surfaces.mesh;
      for(const auto& cn : ia.crossing_nodes) {
        BOOST_TEST(cn.size() == 4u);  // the rim and the floor of each wall
        for(const auto& x : cn) {
          const Sweep_mesh::Point_3& p = m.nodes[r->surfaces.curves.curve_nodes[x.first][x.second]];
          const Sweep_mesh::Point_3& q = m.nodes[r->surfaces.curves.curve_nodes[cn[0].first][cn[0].second]];
          BOOST_TEST(std::hypot(p.x() - q.x(), p.y() - q.y()) < 1e-3);  // one point seen along z
        }
      }
      check_multisweep_row(*r, Expected_multisweep{c.file, c.volume, c.pieces, c.imprinted, c.min_quality, c.hexahedra});
    }
}

// Crossing outlines where a wall is tapered or drafted (its columns move across the sweep): a cone
// frustum from the top over a straight hole from the bottom (tapered_holes_crossing.geo) or over a
// slot (tapered_hole_over_slot.geo: mapped walls), a drafted square pocket over a hole
// (drafted_pocket_over_hole.geo: planar walls 11 degrees off the sweep), a tapered boss on a plate
// over a hole from below (tapered_boss_over_hole.geo), a straight hole over a tapered one from
// the bottom (cone_under_hole.geo) and two tapered holes (tapered_holes_both_sides.geo). Each
// crossing is taken on the tapered wall's loop nearer the other wall: of the four nodes of a
// crossing (a node on both loops of each wall), the two on the loops facing each other across the
// heights between the walls are one point seen along z, and the tapered wall's other node is not.
// In a block drafted on every side (tapered_holes_drafted_block.geo: the cone and the hole;
// drafted_block_holes_crossing.geo: two straight holes) the cross-section shrinks between the
// walls, and the two facing nodes stand apart by that shrinking (the lower one carried up by an
// affine map). With a straight through hole beside them no affine map fits (the block's sides move
// inward, the through hole's wall does not): the lower node is carried up by the harmonic map of
// the cross-sections, for two straight holes (steep_drafted_block_through_hole.geo) as for a cone
// and a hole (drafted_block_crossing_through_hole.geo, refused while only affine maps carried the
// outline; drafted_block_cone_under_hole_two_through_holes.geo, the cone from the bottom, two
// through holes; steep_drafted_block_cone_through_hole.geo, the block's sides moving 0.2 inward).
BOOST_AUTO_TEST_CASE(multisweeps_whose_tapered_wall_outlines_cross_are_meshed)
{
  struct Case { const char* file; int volume; std::vector<int> imprinted; std::size_t hexahedra; double min_quality; bool tapered, carried; };
  for(const Case& c : {Case{"geo/multisweep/tapered_holes_crossing.msh", 4, {3, 5, 9, 10}, 3761, 0.35, true, false},
                       Case{"geo/multisweep/tapered_hole_over_slot.msh", 4, {3, 5, 12, 13}, 4230, 0.2, true, false},
                       Case{"geo/multisweep/drafted_pocket_over_hole.msh", 4, {3, 5, 12, 13}, 3718, 0.38, true, false},
                       Case{"geo/multisweep/tapered_boss_over_hole.msh", 5, {3, 5, 9, 10}, 1273, 0.6, true, false},
                       Case{"geo/multisweep/cone_under_hole.msh", 4, {3, 5, 9, 10}, 4019, 0.21, true, false},
                       Case{"geo/multisweep/tapered_holes_both_sides.msh", 4, {3, 5, 9, 10}, 4164, 0.32, true, false},
                       Case{"geo/multisweep/tapered_holes_drafted_block.msh", 4, {2, 4, 9, 10}, 2803, 0.2, true, true},
                       Case{"geo/multisweep/drafted_block_holes_crossing.msh", 4, {2, 4, 9, 10}, 2772, 0.6, false, true},
                       Case{"geo/multisweep/steep_drafted_block_through_hole.msh", 4, {2, 4, 10, 11}, 2412, 0.3, false, true},
                       Case{"geo/multisweep/drafted_block_crossing_through_hole.msh", 4, {2, 4, 10, 11}, 3163, 0.2, true, true},
                       Case{"geo/multisweep/drafted_block_cone_under_hole_two_through_holes.msh", 4, {2, 4, 11, 12}, 3347, 0.2, true, true},
                       Case{"geo/multisweep/steep_drafted_block_cone_through_hole.msh", 4, {2, 4, 10, 11}, 2537, 0.2, true, true}})
    BOOST_TEST_CONTEXT(c.file)
    {
      const auto r = run_model(c.file, Sweep_placement::HARMONIC);
      const auto& ia = r->surfaces.intervals;
      BOOST_REQUIRE(ia.feasible);
      BOOST_REQUIRE_EQUAL(ia.crossing_nodes.size(), 2u);
      const Sweep_mesh& m = r->surfaces.mesh;
      for(const auto& cn : ia.crossing_nodes) {
        BOOST_REQUIRE_EQUAL(cn.size(), 4u);
        std::vector<Sweep_mesh::Point_3> p;
        for(const auto& x : cn) p.push_back(m.nodes[r->surfaces.curves.curve_nodes[x.first][x.second]]);
        std::sort(p.begin(), p.end(), [](const Sweep_mesh::Point_3& a, const Sweep_mesh::Point_3& b) { return a.z() < b.z(); });
        BOOST_TEST(p[2].z() - p[1].z() > 0.3);  // the heights between the walls
        const double facing = std::hypot(p[1].x() - p[2].x(), p[1].y() - p[2].y());
        if(c.carried) {
          BOOST_TEST(facing > 1e-3);
          BOOST_TEST(facing < 0.15);
        } else
          BOOST_TEST(facing < 1e-3);
        // the tapered wall's far node is off the crossing seen along z
        const double off = (std::max)(std::hypot(p[0].x() - p[1].x(), p[0].y() - p[1].y()), std::hypot(p[3].x() - p[2].x(), p[3].y() - p[2].y()));
        if(c.tapered) BOOST_TEST(off > 0.05);
        else BOOST_TEST(off < 1e-3);
      }
      check_multisweep_row(*r, Expected_multisweep{c.file, c.volume, 4, c.imprinted, c.min_quality, c.hexahedra});
    }
}

// Two walls stacked on one loop whose outline crosses another wall's: a countersunk hole from the
// top (a bore under a cone, both crossing a hole from the bottom at the same points;
// countersunk_hole_crossing.geo) or from the bottom (the cone under the bore, a hole from the top;
// countersunk_from_below_crossing_hole.geo). The other hole's wall gets one column at each point
// for both crossings (internal::periodic_hole_sectors(): extra points that close share a break),
// and the bore, whose loop at the cone is a curve that the cone's sectors already cut, takes the
// cone's sectors: every crossing has a node on both of the other hole's loops, on both of the
// bore's and on the cone's far loop (before, the bore's other loop was spaced evenly and its
// columns twisted off the crossing: countersunk_hole_crossing was refused at 0.6 and 1.6 times its
// size). Seen along z the crossing nodes off the cone's far loop stand at two points only. The
// cone and the bore are no pair of crossing outlines: at the loop they share, their facets would
// cross at every node (countersunk_from_below_crossing_hole was refused so).
BOOST_AUTO_TEST_CASE(walls_stacked_on_one_loop_cross_at_shared_columns)
{
  struct Case { const char* file; double size; int volume; double far_z; bool far_above; std::vector<int> imprinted; std::size_t hexahedra; };
  for(const Case& c : {Case{"geo/multisweep/countersunk_hole_crossing.msh", 0, 5, 2.6, true, {3, 5, 10, 11}, 3521},
                       Case{"geo/multisweep/countersunk_hole_crossing.msh", 0.234, 5, 2.6, true, {3, 5, 10, 11}, 15720},
                       Case{"geo/multisweep/countersunk_from_below_crossing_hole.msh", 0, 5, 0.5, false, {3, 5, 9, 11}, 3599}})
    BOOST_TEST_CONTEXT(c.file << " at size " << c.size)
    {
      const auto r = run_model(c.file, Sweep_placement::HARMONIC, 1, c.size);
      const auto& ia = r->surfaces.intervals;
      BOOST_REQUIRE(ia.feasible);
      BOOST_REQUIRE_EQUAL(ia.crossing_nodes.size(), 4u);  // bore x hole and cone x hole, twice each
      const Sweep_mesh& m = r->surfaces.mesh;
      std::vector<std::pair<double, double>> points;
      for(const auto& cn : ia.crossing_nodes) {
        BOOST_TEST(cn.size() == 5u);  // the hole's two loops, the bore's two, the cone's far one
        for(const auto& x : cn) {
          const Sweep_mesh::Point_3& p = m.nodes[r->surfaces.curves.curve_nodes[x.first][x.second]];
          if(c.far_above ? p.z() > c.far_z + 1e-9 : p.z() < c.far_z - 1e-9) continue;  // off the crossing seen along z
          bool seen = false;
          for(const auto& q : points) seen = seen || std::hypot(q.first - p.x(), q.second - p.y()) < 1e-3;
          if(!seen) points.emplace_back(p.x(), p.y());
        }
      }
      BOOST_TEST(points.size() == 2u);
      check_multisweep_row(*r, Expected_multisweep{c.file, c.volume, 4, c.imprinted, 0.2, c.hexahedra});
    }
}

// Outlines that pass close by a vertex without crossing (internal::Wall_near_point): a hole from the
// bottom whose faceted circle passes 0.0085 outside a pocket's corner (hole_grazing_pocket_corner.geo:
// the exact circle cuts the corner 0.01 and 0.004 from it, the facets miss it), and one that passes
// 0.066 outside it (hole_passing_pocket_corner.geo; 0.0785 from the facets). The hole's wall gets a
// column at the circle's point nearest the corner, so the face between the two loops has a node of
// the circle across the gap from the corner: before, the grazing one was refused (the coarse
// polygon's edge passed the corner at 0.0085 and its triangle folded).
BOOST_AUTO_TEST_CASE(outlines_passing_close_by_a_corner_get_a_column_there)
{
  struct Case { const char* file; double gap; std::size_t hexahedra; double min_quality; };
  for(const Case& c : {Case{"geo/multisweep/hole_grazing_pocket_corner.msh", 0.0085, 1884, 0.37},
                       Case{"geo/multisweep/hole_passing_pocket_corner.msh", 0.0785, 3396, 0.32}})
    BOOST_TEST_CONTEXT(c.file)
    {
      const auto r = run_model(c.file, Sweep_placement::HARMONIC);
      BOOST_REQUIRE(r->surfaces.intervals.feasible);
      BOOST_TEST(r->surfaces.intervals.crossing_nodes.empty());
      // the curve node on the hole's floor (z = 1) nearest the pocket's corner (3.2, 1.3), seen along z
      const Sweep_mesh& m = r->surfaces.mesh;
      double nearest = 1e300;
      for(const auto& cn : r->surfaces.curves.curve_nodes)
        for(Mesh_node_index q : cn)
          if(std::abs(m.nodes[q].z() - 1.0) < 1e-9) nearest = (std::min)(nearest, std::hypot(m.nodes[q].x() - 3.2, m.nodes[q].y() - 1.3));
      BOOST_TEST(nearest < c.gap + 0.005);
      BOOST_TEST(nearest > 0.5 * c.gap);  // a node of the circle, not the corner
      check_multisweep_row(*r, Expected_multisweep{c.file, 4, 3, {3, 5}, c.min_quality, c.hexahedra});
    }
}

// Walls whose outlines run side by side across a gap far below the mesh size (0.39), seen along
// the sweep: a slot's side 0.02 beside a pocket's over 0.7 (pocket_corner_by_slot.geo), over the
// whole side 0.05 apart (slot_beside_pocket_rib.geo), two pockets from the top 0.03 apart (a thin
// rib, walls on overlapping levels), a slot 0.04 from the block's side (a thin outer wall), and
// the first turned by 30 degrees. The facing stretches get equal counts and the gap one row of
// quads between facing nodes, so no node of the mesh lies inside the gap: before, the gap was
// paved with slivers (min 0.036 to 0.085; 0.050 for the first). Where the two walls span the same
// heights, their layers are at the caps' heights on both (two_pockets_thin_rib had 0.227 while
// each wall spaced its layers evenly: the strip's hexahedra were sheared).
BOOST_AUTO_TEST_CASE(narrow_gaps_between_walls_get_one_row_of_quads)
{
  struct Case { const char* file; std::size_t pieces; std::vector<int> imprinted; double x0, x1, y0, y1; bool turned; std::size_t hexahedra; double min_quality; };
  for(const Case& c : {Case{"geo/multisweep/pocket_corner_by_slot.msh", 3, {3, 5}, 3.0, 3.02, 1.8, 2.5, false, 2480, 0.65},
                       Case{"geo/multisweep/slot_beside_pocket_rib.msh", 3, {3, 5}, 3.0, 3.05, 1.0, 2.6, false, 2992, 0.65},
                       Case{"geo/multisweep/two_pockets_thin_rib.msh", 3, {5}, 2.97, 3.0, 1.5, 2.5, false, 8263, 0.6},
                       Case{"geo/multisweep/slot_by_outer_wall.msh", 4, {3, 5, 15, 16}, 5.96, 6.0, 1.0, 3.0, false, 2682, 0.6},
                       Case{"geo/multisweep/rotated_slot_by_pocket.msh", 3, {3, 5}, 3.0, 3.03, 1.9, 2.5, true, 1230, 0.6}})
    BOOST_TEST_CONTEXT(c.file)
    {
      const auto r = run_model(c.file, Sweep_placement::HARMONIC);
      BOOST_REQUIRE(r->surfaces.intervals.feasible);
      check_multisweep_row(*r, Expected_multisweep{c.file, 4, c.pieces, c.imprinted, c.min_quality, c.hexahedra});
      // every node of the mesh (caps, walls, inside) outside the gap, seen along z (in the frame
      // of the block before its turn about (3, 2)); the nodes on the two sides face each other
      const double a = c.turned ? -CGAL_PI / 6 : 0;
      std::size_t in_gap = 0;
      std::set<long> side[2], height[2];  // the places along the gap (y) and the heights (z) of the nodes on each side, in 1e-4
      for(const auto& p : r->surfaces.mesh.nodes) {
        const double x = 3 + std::cos(a) * (p.x() - 3) - std::sin(a) * (p.y() - 2), y = 2 + std::sin(a) * (p.x() - 3) + std::cos(a) * (p.y() - 2);
        if(!(y > c.y0 - 1e-6 && y < c.y1 + 1e-6)) continue;
        if(x > c.x0 + 1e-6 && x < c.x1 - 1e-6 && y > c.y0 + 1e-6 && y < c.y1 - 1e-6) ++in_gap;
        for(int k = 0; k < 2; ++k)
          if(std::abs(x - (k ? c.x1 : c.x0)) < 1e-6) {
            side[k].insert(std::lround(y * 1e4));
            height[k].insert(std::lround(p.z() * 1e4));
          }
      }
      BOOST_TEST(in_gap == 0u);
      BOOST_TEST(side[0].size() >= 2u);
      BOOST_TEST(side[0] == side[1]);
      // where both walls span the same heights, their layers are at the same heights (the caps'
      // levels: a slot's ceiling at 1.5 on the block's side too)
      const long lo = (std::max)(*height[0].begin(), *height[1].begin()), hi = (std::min)(*height[0].rbegin(), *height[1].rbegin());
      std::set<long> common[2];
      for(int k = 0; k < 2; ++k)
        for(long z : height[k])
          if(z >= lo && z <= hi) common[k].insert(z);
      if(hi > lo) BOOST_TEST(common[0] == common[1]);
    }
}

// Multisweeps at sizes other than the default, where the imprinting once failed: keyway_holes and
// slot_over_two_holes at 0.7 (a face of the arrangement, a triangle with three more nodes on one
// side, gave the split a collinear coarse polygon and the mesher read past its triangulation: a
// crash), and gmsh's t20 at 1.5 (the target, a 30-degree cone, got the imprints of two sliver
// caps squeezed by the columns' uneven drift, and the cone's quads folded in both frames: the
// cap parts are now smoothed again on their layer, smooth_cap_part()), and stair5_mirrored at 0.87
// (its blind hole's floor, 0.4 above the bottom, was put on the bottom's layer: the walls' rows
// fix only differences of levels; a cap wholly above another is now at least one layer higher).
BOOST_AUTO_TEST_CASE(multisweeps_are_meshed_at_other_sizes)
{
  const std::vector<std::pair<double, Expected_multisweep>> rows = {
      {0.7, {"geo/multisweep/keyway_holes.msh", 5, 6, {2, 3, 10, 11, 12}, 0.35, 364}},
      {0.7, {"geo/multisweep/slot_over_two_holes.msh", 5, 6, {3, 5, 13, 14, 15}, 0.35, 602}},
      {1.5, {"cad/gmsh/msh/tutorials/t20.msh", 4, 4, {47}, 0.025, 1404}},
      {1.5, {"cad/gmsh/msh/tutorials/t20.msh", 6, 4, {65}, 0.025, 1404}},
      {0.87, {"geo/stairs/stair5_mirrored.msh", 9, 6, {5}, 0.45, 348}},  // 0.491 (0.52 before the walls' layers were put at the caps' heights)
      // at 0.275 the walls of the hole and of its counterbore (goals 3.6 and 1.8, rounded 4 and
      // 2) must add up to the plate's sides' count (goal 5.5): the counterbore's wall, between two
      // caps facing down, was left out of the levels and its floor put on two layers
      {0.275, {"geo/multisweep/countersunk_counterbored_plate.msh", 6, 3, {3, 5}, 0.28, 1926}}};
  for(const auto& row : rows)
    BOOST_TEST_CONTEXT(row.second.file << " at size " << row.first << ", volume " << row.second.volume)
    {
      const auto r = run_model(row.second.file, Sweep_placement::HARMONIC, 1, row.first);
      check_multisweep_row(*r, row.second);
    }
}

// What imprinting refuses, with the reason: imprints that cross where no column stands.
// hole_near_pocket_corner at 1.6 times its default size (0.39; meshed there, with a short sector
// at the corner): the hole's circle cuts off the pocket's corner (3.2, 1.3), crossing one side 0.027
// from it, within a sixteenth of an interval (0.039 at size 0.625), where no column is put (it
// would stand at the wall's vertex), so the loops cross between nodes.
BOOST_AUTO_TEST_CASE(multisweep_volumes_that_cannot_be_imprinted_say_why)
{
  struct Case { const char* file; double size; const char* reason; };
  for(const Case& c : {Case{"geo/multisweep/hole_near_pocket_corner.msh", 0.625,
                            "cross each other (1 crossing points): imprints cross away from the columns"}})
    BOOST_TEST_CONTEXT(c.file << " at size " << c.size)
    {
      const auto r = run_model(c.file, Sweep_placement::HARMONIC, 1, c.size);
      BOOST_TEST(r->surfaces.imprinted.empty());
      BOOST_REQUIRE(r->surfaces.skipped.size() == 1u);
      BOOST_TEST(r->surfaces.skipped[0].reason.find(c.reason) != std::string::npos, r->surfaces.skipped[0].reason);
      BOOST_TEST(r->surfaces.mesh.volumes.empty());
      BOOST_TEST(r->hex.volumes[0].status == Hex_status::MULTISWEEP);
    }
}
