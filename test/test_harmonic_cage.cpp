// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
// Harmonic-coordinate cage morphing (Cai & Tautges 2014, §3-4).
#define BOOST_TEST_MODULE harmonic_cage
#include <boost/test/unit_test.hpp>

#include <CGAL_sweep/Harmonic_cage_2.h>
#include <CGAL_sweep/Mean_value_cage_2.h>
#include <CGAL_sweep/project_loops_to_plane.h>
#include <CGAL_sweep/propagate_inner_loops.h>
#include <CGAL_sweep/internal/sweep/layer_maps.h>

#include <CGAL/Barycentric_coordinates_2/Delaunay_domain_2.h>
#include <CGAL/Barycentric_coordinates_2/Harmonic_coordinates_2.h>
#include <CGAL/Barycentric_coordinates_2/Mean_value_coordinates_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/SparseLU>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef K::Vector_3 Vector_3;
typedef std::vector<Point_2> Loop;
typedef std::vector<Loop> Loops;
using CGAL::Sweep::Cage_options;
using CGAL::Sweep::Harmonic_cage_2;
using CGAL::Sweep::Input_error;
using CGAL::Sweep::Mean_value_cage_2;

namespace {

const double pi = 3.14159265358979323846;

Loop rectangle(double x0, double y0, double x1, double y1, int per_side, bool ccw = true)
{
  Loop l;
  const Point_2 c[4] = {Point_2(x0, y0), Point_2(x1, y0), Point_2(x1, y1), Point_2(x0, y1)};
  for(int s = 0; s < 4; ++s)
    for(int k = 0; k < per_side; ++k) {
      const double t = double(k) / per_side;
      const Point_2& a = c[s];
      const Point_2& b = c[(s + 1) % 4];
      l.push_back(Point_2(a.x() + t * (b.x() - a.x()), a.y() + t * (b.y() - a.y())));
    }
  if(!ccw) std::reverse(l.begin(), l.end());
  return l;
}

Loop circle(double cx, double cy, double r, int n, bool ccw = true)
{
  Loop l;
  for(int k = 0; k < n; ++k) {
    const double a = 2 * pi * k / n * (ccw ? 1 : -1);
    l.push_back(Point_2(cx + r * std::cos(a), cy + r * std::sin(a)));
  }
  return l;
}

// Plate with two holes: 10 x 6 rectangle, circular holes.
Loops plate() { return {rectangle(0, 0, 10, 6, 7), circle(3, 3, 1, 16, false), circle(7, 3, 1.2, 16, false)}; }

// Star-shaped non-convex simple polygon (CCW).
Loop star(int n, double r0, double r1)
{
  Loop l;
  for(int k = 0; k < n; ++k) {
    const double a = 2 * pi * k / n, r = (k % 2 == 0) ? r0 : r1;
    l.push_back(Point_2(r * std::cos(a), r * std::sin(a)));
  }
  return l;
}

template <class Cage>
std::vector<Point_2> random_points(const Cage& cage, double x0, double y0, double x1, double y1, int n,
                                   unsigned seed = 1)
{
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> ux(x0, x1), uy(y0, y1);
  std::vector<Point_2> pts;
  while(int(pts.size()) < n) {
    const Point_2 p(ux(gen), uy(gen));
    if(cage.is_in_domain(p)) pts.push_back(p);
  }
  return pts;
}

Loops affine(const Loops& in, double a, double b, double c, double d, double tx, double ty)
{
  Loops out = in;
  for(auto& l : out)
    for(auto& p : l) p = Point_2(a * p.x() + b * p.y() + tx, c * p.x() + d * p.y() + ty);
  return out;
}

double dist(const Point_2& a, const Point_2& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

bool message_has(const Input_error& e, const std::vector<std::string>& parts)
{
  const std::string m = e.what();
  for(const auto& p : parts)
    if(m.find(p) == std::string::npos) {
      BOOST_TEST_MESSAGE("message '" << m << "' lacks '" << p << "'");
      return false;
    }
  return true;
}

std::vector<double> cgal_harmonic(const Loop& polygon, double h, const std::vector<Point_2>& queries)
{
  typedef CGAL::Barycentric_coordinates::Delaunay_domain_2<Loop, K> Domain;
  typedef CGAL::Barycentric_coordinates::Harmonic_coordinates_2<Loop, Domain, K> HMC;
  Domain domain(polygon);
  const std::vector<Point_2> seeds(1, Point_2(0, 0));
  domain.create(h, seeds);
  HMC hm(polygon, domain);
  hm.compute();
  std::vector<double> out;
  for(const auto& q : queries) hm(q, std::back_inserter(out));
  return out;
}

} // namespace

BOOST_AUTO_TEST_CASE(partition_of_unity_and_linear_precision)
{
  Harmonic_cage_2<K> hc(plate());
  Mean_value_cage_2<K> mv(plate());
  const auto pts = random_points(hc, 0, 0, 10, 6, 300);
  const auto bh = hc.bind(pts);
  const auto bm = mv.bind(pts);
  BOOST_REQUIRE_EQUAL(bh.number_of_cage_vertices(), std::size_t(28 + 16 + 16));
  double e_sum = 0, e_lin = 0, m_sum = 0, m_lin = 0;
  const auto cage = plate();
  const auto same_h = hc.morph(cage, bh), same_m = mv.morph(cage, bm);
  for(std::size_t p = 0; p < pts.size(); ++p) {
    e_sum = (std::max)(e_sum, std::abs(bh.phi.row(p).sum() - 1));
    m_sum = (std::max)(m_sum, std::abs(bm.phi.row(p).sum() - 1));
    e_lin = (std::max)(e_lin, dist(same_h[p], pts[p]));
    m_lin = (std::max)(m_lin, dist(same_m[p], pts[p]));
  }
  BOOST_TEST(e_sum < 1e-10);
  BOOST_TEST(m_sum < 1e-10);
  BOOST_TEST(e_lin < 1e-9); // eq. (1): the undeformed cage reproduces every point
  BOOST_TEST(m_lin < 1e-9);
}

BOOST_AUTO_TEST_CASE(affine_cage_motion_is_reproduced)
{
  const Loops cage = plate();
  const Loops moved = affine(cage, 1.2, 0.3, -0.2, 0.9, 2, -1);
  Harmonic_cage_2<K> hc(cage);
  Mean_value_cage_2<K> mv(cage);
  const auto pts = random_points(hc, 0, 0, 10, 6, 400, 7);
  const auto fast = hc.morph(moved, pts);
  const auto bound = hc.morph(moved, hc.bind(pts));
  const auto mvm = mv.morph(moved, pts);
  double e_fast = 0, e_bound = 0, e_mv = 0;
  for(std::size_t p = 0; p < pts.size(); ++p) {
    const Point_2 q(1.2 * pts[p].x() + 0.3 * pts[p].y() + 2, -0.2 * pts[p].x() + 0.9 * pts[p].y() - 1);
    e_fast = (std::max)(e_fast, dist(fast[p], q));
    e_bound = (std::max)(e_bound, dist(bound[p], q));
    e_mv = (std::max)(e_mv, dist(mvm[p], q));
  }
  BOOST_TEST(e_fast < 1e-9);
  BOOST_TEST(e_bound < 1e-9);
  BOOST_TEST(e_mv < 1e-9);
}

// The layer maps of the sweeps (internal/sweep/layer_maps.h) on a disc (a boss's top: 24 nodes on
// a circle of radius 1, 60 inner nodes): a layer moved by a rigid motion and a tilt is reproduced
// by both the harmonic and the mean value map; a layer whose nodes wobble by a twentieth of an edge
// (the facets of a cylinder; the inner nodes are within 0.75 of the centre) moves them by less
// than a tenth of the wobble, the two maps within a twentieth of it of each other.
BOOST_AUTO_TEST_CASE(harmonic_and_mean_value_layer_maps_agree_on_a_disc)
{
  typedef K::Point_3 P3;
  typedef std::vector<std::vector<P3>> Loops_3;
  const int n = 24;
  Loops_3 ref(1);
  for(int i = 0; i < n; ++i) ref[0].emplace_back(std::cos(2 * CGAL_PI * i / n), std::sin(2 * CGAL_PI * i / n), 0.);
  std::vector<P3> inner;
  for(int r = 1; r <= 5; ++r)
    for(int j = 0; j < 12; ++j) inner.emplace_back(0.15 * r * std::cos(2 * CGAL_PI * (j + 0.5 * r) / 12), 0.15 * r * std::sin(2 * CGAL_PI * (j + 0.5 * r) / 12), 0.);
  CGAL::Sweep::internal::Harmonic_layer_map<K> hm(ref, inner);
  CGAL::Sweep::internal::Mean_value_layer_map<K> mv(ref, inner);
  // rigid: rotated by 30 degrees about z, lifted by 2 and tilted (z = 2 + 0.1 x)
  auto rigid = [](const P3& p) {
    const double c = std::cos(CGAL_PI / 6), s = std::sin(CGAL_PI / 6);
    const double x = c * p.x() - s * p.y(), y = s * p.x() + c * p.y();
    return P3(x, y, 2 + 0.1 * x);
  };
  const double edge = 2 * std::sin(CGAL_PI / n), wobble = edge / 20;
  std::vector<Loops_3> layers(2, Loops_3(1));
  for(int i = 0; i < n; ++i) {
    layers[0][0].push_back(rigid(ref[0][std::size_t(i)]));
    const double w = 1 + (i % 2 ? wobble : -wobble);
    layers[1][0].emplace_back(w * ref[0][std::size_t(i)].x(), w * ref[0][std::size_t(i)].y(), 1.);
  }
  std::vector<std::vector<P3>> a, b;
  hm.map(layers, a);
  mv.map(layers, b);
  BOOST_REQUIRE_EQUAL(a.size(), 2u);
  BOOST_REQUIRE_EQUAL(b.size(), 2u);
  double rigid_error = 0, moved = 0, apart = 0;
  for(std::size_t j = 0; j < inner.size(); ++j) {
    const P3 q = rigid(inner[j]);
    rigid_error = (std::max)(rigid_error, std::sqrt((std::max)(CGAL::squared_distance(a[0][j], q), CGAL::squared_distance(b[0][j], q))));
    const P3 flat(inner[j].x(), inner[j].y(), 1.);
    moved = (std::max)(moved, std::sqrt((std::max)(CGAL::squared_distance(a[1][j], flat), CGAL::squared_distance(b[1][j], flat))));
    apart = (std::max)(apart, std::sqrt(CGAL::squared_distance(a[1][j], b[1][j])));
  }
  BOOST_TEST(rigid_error < 1e-9);
  BOOST_TEST(moved < 0.1 * wobble);
  BOOST_TEST(apart < 0.05 * wobble);
}

BOOST_AUTO_TEST_CASE(interpolation_at_cage_vertices_and_edges)
{
  const Loops cage = plate();
  Harmonic_cage_2<K> hc(cage);
  Mean_value_cage_2<K> mv(cage);
  double e_h = 0, e_m = 0;
  for(std::size_t l = 0; l < cage.size(); ++l)
    for(std::size_t i = 0; i < cage[l].size(); ++i) {
      const auto ch = hc.coordinates(cage[l][i]);
      const auto cm = mv.coordinates(cage[l][i]);
      const std::size_t g = hc.cage_vertex_index(l, i);
      for(std::size_t j = 0; j < ch.size(); ++j) {
        e_h = (std::max)(e_h, std::abs(ch[j] - (j == g ? 1. : 0.)));
        e_m = (std::max)(e_m, std::abs(cm[j] - (j == g ? 1. : 0.)));
      }
    }
  BOOST_TEST(e_h < 1e-12);
  BOOST_TEST(e_m < 1e-12);
  // On a cage edge the coordinates are linear (3/4 of the way from vertex 3 to 4 of the hole 1).
  const Point_2 a = cage[1][3], b = cage[1][4];
  const Point_2 q(a.x() + 0.75 * (b.x() - a.x()), a.y() + 0.75 * (b.y() - a.y()));
  const auto c = hc.coordinates(q);
  BOOST_TEST(std::abs(c[hc.cage_vertex_index(1, 3)] - 0.25) < 1e-9);
  BOOST_TEST(std::abs(c[hc.cage_vertex_index(1, 4)] - 0.75) < 1e-9);
}

BOOST_AUTO_TEST_CASE(non_negativity_inside_the_domain)
{
  // Plate with holes and a non-convex star.
  Harmonic_cage_2<K> hc(plate());
  const auto b = hc.bind(random_points(hc, 0, 0, 10, 6, 500, 3));
  BOOST_TEST(b.phi.minCoeff() > -1e-12);
  BOOST_TEST(b.phi.maxCoeff() < 1 + 1e-12);
  Harmonic_cage_2<K> hs(Loops{star(14, 1, 0.4)});
  const auto bs = hs.bind(random_points(hs, -1, -1, 1, 1, 500, 4));
  BOOST_TEST(bs.phi.minCoeff() > -1e-12);
  // Mean value coordinates go negative on the same star: the reason harmonic ones are the default.
  Mean_value_cage_2<K> ms(Loops{star(14, 1, 0.4)});
  const auto bm = ms.bind(random_points(hs, -1, -1, 1, 1, 500, 4));
  BOOST_TEST(bm.phi.minCoeff() < -1e-3);
}

BOOST_AUTO_TEST_CASE(agreement_with_cgal_and_convergence)
{
  const Loop poly = star(12, 1, 0.55);
  Harmonic_cage_2<K> probe(Loops{poly});
  const auto q = random_points(probe, -1, -1, 1, 1, 60, 11);
  const std::size_t n = poly.size();
  // Same refinement as CGAL's Delaunay_domain_2: agreement within 1e-3.
  {
    Cage_options o;
    o.max_edge_length = 0.05;
    Harmonic_cage_2<K> hc(Loops{poly}, o);
    const auto ref = cgal_harmonic(poly, 0.05, q);
    const auto b = hc.bind(q);
    double e = 0;
    for(std::size_t p = 0; p < q.size(); ++p)
      for(std::size_t i = 0; i < n; ++i) e = (std::max)(e, std::abs(b.phi(p, i) - ref[p * n + i]));
    BOOST_TEST_MESSAGE("max |ours - CGAL| at h = 0.05: " << e);
    BOOST_TEST(e < 1e-3);
  }
  // Convergence to a fine CGAL solution as the domain is refined.
  const auto fine = cgal_harmonic(poly, 0.0125, q);
  std::vector<double> errors;
  for(double h : {0.4, 0.2, 0.1, 0.05, 0.025}) {
    Cage_options o;
    o.max_edge_length = h;
    Harmonic_cage_2<K> hc(Loops{poly}, o);
    const auto b = hc.bind(q);
    double e = 0;
    for(std::size_t p = 0; p < q.size(); ++p)
      for(std::size_t i = 0; i < n; ++i) e = (std::max)(e, std::abs(b.phi(p, i) - fine[p * n + i]));
    BOOST_TEST_MESSAGE("h = " << h << ": max error " << e << ", " << hc.number_of_domain_vertices() << " vertices");
    errors.push_back(e);
  }
  for(std::size_t k = 1; k < errors.size(); ++k) BOOST_TEST(errors[k] < errors[k - 1]);
  BOOST_TEST(errors.back() < 0.5 * errors.front());
  BOOST_TEST(errors.back() < 5e-3);
}

BOOST_AUTO_TEST_CASE(translated_hole_is_followed)
{
  const Loops cage = {rectangle(0, 0, 10, 6, 10), rectangle(4, 2, 6, 4, 4, false)};
  Loops moved = cage;
  const double tx = 0.8, ty = 0.4;
  for(auto& p : moved[1]) p = Point_2(p.x() + tx, p.y() + ty);
  Harmonic_cage_2<K> hc(cage);
  // Points just outside the hole, and points just inside the outer boundary.
  std::vector<Point_2> near_hole, near_outer;
  for(int k = 0; k < 20; ++k) {
    const double s = 4 + 2. * (k + 0.5) / 20;
    near_hole.push_back(Point_2(s, 1.95));
    near_hole.push_back(Point_2(s, 4.05));
    near_outer.push_back(Point_2(s, 0.05));
    near_outer.push_back(Point_2(s, 5.95));
  }
  const auto mh = hc.morph(moved, near_hole);
  const auto mo = hc.morph(moved, near_outer);
  const double t = std::hypot(tx, ty);
  double min_follow = 1e9, max_outer = 0;
  for(std::size_t k = 0; k < mh.size(); ++k) {
    const double dx = mh[k].x() - near_hole[k].x(), dy = mh[k].y() - near_hole[k].y();
    min_follow = (std::min)(min_follow, (dx * tx + dy * ty) / (t * t));
    max_outer = (std::max)(max_outer, dist(mo[k], near_outer[k]) / t);
  }
  BOOST_TEST(min_follow > 0.9);  // within 0.05 of the hole: moves with it
  BOOST_TEST(max_outer < 0.05);  // within 0.05 of the fixed outer loop: stays
  // Nothing enters the moved hole.
  Harmonic_cage_2<K> after(moved);
  const auto all = hc.morph(moved, random_points(hc, 0, 0, 10, 6, 400, 5));
  for(const auto& p : all) BOOST_TEST(after.is_in_domain(p));
}

BOOST_AUTO_TEST_CASE(locality)
{
  const Loops cage = {circle(0, 0, 1, 64)};
  Loops moved = cage;
  moved[0][0] = Point_2(1.1, 0); // move one cage vertex outwards
  Harmonic_cage_2<K> hc(cage);
  const std::vector<Point_2> pts = {Point_2(0.9, 0), Point_2(0, 0.9), Point_2(-0.9, 0)};
  const auto m = hc.morph(moved, pts);
  const double near = dist(m[0], pts[0]), side = dist(m[1], pts[1]), far = dist(m[2], pts[2]);
  BOOST_TEST_MESSAGE("displacement near " << near << " side " << side << " far " << far);
  BOOST_TEST(near > 0.01);
  BOOST_TEST(side < 0.05 * near);
  BOOST_TEST(far < 0.02 * near);
}

BOOST_AUTO_TEST_CASE(bind_adjoint_and_direct_paths_agree)
{
  Harmonic_cage_2<K> hc(plate());
  const auto pts = random_points(hc, 0, 0, 10, 6, 200, 9);
  const auto many = hc.bind(pts); // more interior unknowns than cage vertices: direct solves
  double e = 0;
  for(std::size_t p = 0; p < 5; ++p) {
    const auto one = hc.coordinates(pts[p]); // three unknowns: adjoint solves
    for(std::size_t i = 0; i < one.size(); ++i) e = (std::max)(e, std::abs(one[i] - many.phi(p, i)));
  }
  BOOST_TEST(e < 1e-10);
  // And the fast path equals the bound morph for a non-affine deformation.
  Loops moved = plate();
  for(auto& p : moved[1]) p = Point_2(p.x() + 0.3 + 0.1 * p.y(), p.y() - 0.2);
  moved[0][3] = Point_2(moved[0][3].x(), moved[0][3].y() - 0.5);
  const auto a = hc.morph(moved, pts), b = hc.morph(moved, many);
  double d = 0;
  for(std::size_t p = 0; p < pts.size(); ++p) d = (std::max)(d, dist(a[p], b[p]));
  BOOST_TEST(d < 1e-10);
}

// The solver is a template parameter: any model of SparseLinearAlgebraWithFactorTraits_d. A sparse
// LU factorisation (not symmetric, other ordering) through CGAL's Eigen_solver_traits must give the
// same coordinates and morph as the default SimplicialLDLT.
BOOST_AUTO_TEST_CASE(second_solver_traits_gives_the_same_morph)
{
  typedef CGAL::Eigen_sparse_matrix<double>::EigenType Eigen_matrix;
  typedef CGAL::Eigen_solver_traits<Eigen::SparseLU<Eigen_matrix, Eigen::COLAMDOrdering<int> > > LU_traits;
  Harmonic_cage_2<K> ldlt(plate());
  Harmonic_cage_2<K, LU_traits> lu(plate());
  BOOST_TEST(lu.number_of_domain_vertices() == ldlt.number_of_domain_vertices());
  const auto pts = random_points(ldlt, 0, 0, 10, 6, 50, 4);
  Loops moved = plate();
  for(auto& p : moved[2]) p = Point_2(p.x() - 0.4, p.y() + 0.2 * p.x() - 1.2);
  const auto a = ldlt.morph(moved, pts), b = lu.morph(moved, pts);
  const auto pa = ldlt.bind(pts), pb = lu.bind(pts);
  double d = 0, e = 0;
  for(std::size_t p = 0; p < pts.size(); ++p) d = (std::max)(d, dist(a[p], b[p]));
  BOOST_TEST(d < 1e-9);
  e = (pa.phi - pb.phi).cwiseAbs().maxCoeff();
  BOOST_TEST(e < 1e-9);
  // the morph really moved the points near the displaced hole
  double moved_most = 0;
  for(std::size_t p = 0; p < pts.size(); ++p) moved_most = (std::max)(moved_most, dist(a[p], pts[p]));
  BOOST_TEST(moved_most > 0.1);
}

BOOST_AUTO_TEST_CASE(embedded_loop_is_part_of_the_cage)
{
  Cage_options o;
  o.inner_loop_roles = {CGAL::Sweep::Loop_role::EMBEDDED};
  const Loops cage = {rectangle(0, 0, 4, 4, 6), rectangle(1, 1, 3, 3, 4)};
  Harmonic_cage_2<K> hc(cage, o);
  BOOST_TEST(hc.is_in_domain(Point_2(2, 2)));
  Loops moved = cage;
  for(auto& p : moved[1]) p = Point_2(p.x() + 0.3, p.y() - 0.2);
  const auto m = hc.morph(moved, std::vector<Point_2>{Point_2(2, 2), Point_2(1.5, 2.5), Point_2(0.5, 0.5)});
  // Inside the embedded loop the harmonic map is the loop's translation, exactly.
  BOOST_TEST(dist(m[0], Point_2(2.3, 1.8)) < 1e-9);
  BOOST_TEST(dist(m[1], Point_2(1.8, 2.3)) < 1e-9);
  // Between the loops it moves partly.
  const double d = dist(m[2], Point_2(0.5, 0.5));
  BOOST_TEST(d > 0.01);
  BOOST_TEST(d < 0.3);
}

BOOST_AUTO_TEST_CASE(mean_value_multi_loop_formula_matches_cgal_on_one_polygon)
{
  const Loop poly = star(10, 1, 0.6);
  CGAL::Sweep::internal::Mv_loops L;
  L.x.resize(1); L.y.resize(1); L.id.resize(1);
  for(std::size_t i = 0; i < poly.size(); ++i) {
    L.x[0].push_back(poly[i].x()); L.y[0].push_back(poly[i].y()); L.id[0].push_back(i);
  }
  Harmonic_cage_2<K> probe(Loops{poly});
  double e = 0;
  for(const auto& q : random_points(probe, -1, -1, 1, 1, 100, 2)) {
    std::vector<double> ref, ours(poly.size());
    CGAL::Barycentric_coordinates::mean_value_coordinates_2(poly, q, std::back_inserter(ref), K());
    CGAL::Sweep::internal::mean_value_multi_loop_2(L, q.x(), q.y(), ours.data(), ours.size(), 1e-14);
    for(std::size_t i = 0; i < ours.size(); ++i) e = (std::max)(e, std::abs(ours[i] - ref[i]));
  }
  BOOST_TEST(e < 1e-12);
}

BOOST_AUTO_TEST_CASE(projection_and_lift)
{
  // A planar loop in a tilted plane: the pseudo-normal is the plane normal, heights are zero,
  // |a| = 2 area (eq. 3), and lift inverts the projection.
  const Vector_3 n0 = Vector_3(1, 2, 2) / 3.;
  const Vector_3 e1 = Vector_3(2, -1, 0) / std::sqrt(5.);
  const Vector_3 e2 = CGAL::cross_product(n0, e1);
  std::vector<Point_3> loop;
  for(const auto& p : rectangle(0, 0, 2, 1, 3)) loop.push_back(Point_3(1, 1, 1) + p.x() * e1 + p.y() * e2);
  const auto a = CGAL::Sweep::pseudo_area_vector<K>(loop);
  BOOST_TEST(std::abs(std::sqrt(a.squared_length()) - 4.) < 1e-12);
  const auto proj = CGAL::Sweep::project_loops_to_plane<K>(std::vector<std::vector<Point_3> >{loop});
  BOOST_TEST(std::sqrt((proj.plane.normal - n0).squared_length()) < 1e-12);
  double hmax = 0, back = 0;
  for(std::size_t i = 0; i < loop.size(); ++i) {
    hmax = (std::max)(hmax, std::abs(proj.heights[0][i]));
    back = (std::max)(back, std::sqrt(CGAL::squared_distance(proj.plane.lift(proj.loops[0][i], proj.heights[0][i]), loop[i])));
  }
  BOOST_TEST(hmax < 1e-12);
  BOOST_TEST(back < 1e-12);
  // In-plane distances are preserved by the projection of a planar loop.
  BOOST_TEST(std::abs(dist(proj.loops[0][0], proj.loops[0][1]) - std::sqrt(CGAL::squared_distance(loop[0], loop[1]))) < 1e-12);
}

namespace {
Point_3 on_saddle(double x, double y, double amp, double z0) { return Point_3(x, y, z0 + amp * (x * x - y * y)); }
// Rotation about (1,1,1)/sqrt3 by 30 degrees, then translation.
Point_3 rigid(const Point_3& p)
{
  const double c = std::cos(pi / 6), s = std::sin(pi / 6);
  const Vector_3 k = Vector_3(1, 1, 1) / std::sqrt(3.);
  const Vector_3 v = p - CGAL::ORIGIN;
  const Vector_3 r = c * v + s * CGAL::cross_product(k, v) + (1 - c) * (k * v) * k;
  return CGAL::ORIGIN + r + Vector_3(0.5, -1, 2);
}
Point_3 rigid_inverse(const Point_3& p)
{
  const double c = std::cos(pi / 6), s = -std::sin(pi / 6);
  const Vector_3 k = Vector_3(1, 1, 1) / std::sqrt(3.);
  const Vector_3 v = p - CGAL::ORIGIN - Vector_3(0.5, -1, 2);
  return CGAL::ORIGIN + c * v + s * CGAL::cross_product(k, v) + (1 - c) * (k * v) * k;
}
} // namespace

BOOST_AUTO_TEST_CASE(non_planar_loop_projected_morphed_lifted_stays_on_surface)
{
  // Layer k: a square cage and an inner circle on the saddle z = 0.1 (x^2 - y^2).
  // Layer k+1: the saddle with twice the amplitude, rotated and translated.
  std::vector<std::vector<Point_3> > cage_now(1), cage_next(1), inner(1);
  for(const auto& p : rectangle(-1, -1, 1, 1, 10)) {
    cage_now[0].push_back(on_saddle(p.x(), p.y(), 0.1, 0));
    cage_next[0].push_back(rigid(on_saddle(p.x(), p.y(), 0.2, 0)));
  }
  for(const auto& p : circle(0.1, 0.05, 0.6, 24)) inner[0].push_back(on_saddle(p.x(), p.y(), 0.1, 0));
  Cage_options o;
  o.max_edge_length = 0.04;
  const auto moved = CGAL::Sweep::propagate_inner_loops_3<K>(cage_now, cage_next, inner, o);
  BOOST_REQUIRE_EQUAL(moved.size(), std::size_t(1));
  BOOST_REQUIRE_EQUAL(moved[0].size(), std::size_t(24));
  double off = 0, slide = 0;
  for(std::size_t i = 0; i < moved[0].size(); ++i) {
    const Point_3 q = rigid_inverse(moved[0][i]);
    off = (std::max)(off, std::abs(q.z() - 0.2 * (q.x() * q.x() - q.y() * q.y())));
    slide = (std::max)(slide, std::hypot(q.x() - inner[0][i].x(), q.y() - inner[0][i].y()));
  }
  BOOST_TEST_MESSAGE("distance to the expected surface " << off << ", in-plane slide " << slide);
  BOOST_TEST(off < 2e-3);  // x^2 - y^2 is harmonic: followed up to the discretisation error
  BOOST_TEST(slide < 1e-9); // the in-plane positions did not change
  // A rigid motion of a non-planar layer is reproduced exactly.
  std::vector<std::vector<Point_3> > cage_rigid(1);
  for(const auto& p : cage_now[0]) cage_rigid[0].push_back(rigid(p));
  const auto r = CGAL::Sweep::propagate_inner_loops_3<K>(cage_now, cage_rigid, inner);
  double e = 0;
  for(std::size_t i = 0; i < r[0].size(); ++i) e = (std::max)(e, std::sqrt(CGAL::squared_distance(r[0][i], rigid(inner[0][i]))));
  BOOST_TEST(e < 1e-9);
}

BOOST_AUTO_TEST_CASE(algorithm_2_in_the_plane)
{
  const Loops cage = plate();
  const Loops next = affine(cage, 0.9, -0.1, 0.15, 1.1, -0.5, 0.25);
  const Loops inner = {circle(3, 3, 1.4, 12), circle(7, 3, 1.6, 12), rectangle(0.5, 0.5, 9.5, 5.5, 5)};
  const auto out = CGAL::Sweep::propagate_inner_loops_2<K>(cage, next, inner);
  const auto expect = affine(inner, 0.9, -0.1, 0.15, 1.1, -0.5, 0.25);
  BOOST_REQUIRE_EQUAL(out.size(), inner.size());
  double e = 0;
  for(std::size_t l = 0; l < out.size(); ++l) {
    BOOST_REQUIRE_EQUAL(out[l].size(), inner[l].size());
    for(std::size_t i = 0; i < out[l].size(); ++i) e = (std::max)(e, dist(out[l][i], expect[l][i]));
  }
  BOOST_TEST(e < 1e-9);
  const auto mvo = CGAL::Sweep::propagate_inner_loops_2<K, Mean_value_cage_2<K> >(cage, next, inner);
  double em = 0;
  for(std::size_t l = 0; l < out.size(); ++l)
    for(std::size_t i = 0; i < out[l].size(); ++i) em = (std::max)(em, dist(mvo[l][i], expect[l][i]));
  BOOST_TEST(em < 1e-9);
}

BOOST_AUTO_TEST_CASE(bad_input_is_reported)
{
  const Loop square = rectangle(0, 0, 1, 1, 2);
  auto has = [](std::vector<std::string> parts) {
    return [parts](const Input_error& e) { return message_has(e, parts); };
  };
  BOOST_CHECK_EXCEPTION(Harmonic_cage_2<K>(Loops{Loop{Point_2(0, 0), Point_2(1, 0)}}), Input_error,
                        has({"loop 0 has 2 point", "at least three"}));
  BOOST_CHECK_EXCEPTION(Harmonic_cage_2<K>(Loops{square, Loop{Point_2(0.2, 0.2), Point_2(0.4, 0.2)}}), Input_error,
                        has({"loop 1 has 2 point"}));
  // Bow tie.
  BOOST_CHECK_EXCEPTION(
    Harmonic_cage_2<K>(Loops{Loop{Point_2(0, 0), Point_2(1, 1), Point_2(1, 0), Point_2(0, 1)}}), Input_error,
    has({"loop 0 is self-intersecting", "point 0", "point 2"}));
  // Repeated point.
  BOOST_CHECK_EXCEPTION(
    Harmonic_cage_2<K>(Loops{Loop{Point_2(0, 0), Point_2(1, 0), Point_2(1, 0), Point_2(0, 1)}}), Input_error,
    has({"loop 0, point 1", "coincides"}));
  // Hole outside the outer loop.
  BOOST_CHECK_EXCEPTION(Harmonic_cage_2<K>(Loops{square, circle(3, 3, 0.5, 8, false)}), Input_error,
                        has({"inner loop 1 lies outside the outer loop 0", "loop 1, point 0"}));
  // Crossing loops.
  BOOST_CHECK_EXCEPTION(Harmonic_cage_2<K>(Loops{square, circle(1, 0.5, 0.2, 8, false)}), Input_error,
                        has({"loops 0 and 1 cross"}));
  BOOST_CHECK_EXCEPTION(Mean_value_cage_2<K>(Loops{square, circle(0.3, 0.5, 0.2, 8), circle(0.6, 0.5, 0.2, 8)}),
                        Input_error, has({"loops 1 and 2 cross"}));
  // Loop inside a hole.
  BOOST_CHECK_EXCEPTION(Harmonic_cage_2<K>(Loops{square, circle(0.5, 0.5, 0.4, 12), circle(0.5, 0.5, 0.1, 6)}),
                        Input_error, has({"inner loop 2 lies inside hole loop 1"}));
  // Query points outside the domain: outside the outer loop, inside a hole.
  Harmonic_cage_2<K> hc(plate());
  Mean_value_cage_2<K> mv(plate());
  BOOST_CHECK_EXCEPTION(hc.coordinates(Point_2(20, 20)), Input_error,
                        has({"query point 0", "outside the outer loop 0"}));
  BOOST_CHECK_EXCEPTION(hc.bind({Point_2(1, 1), Point_2(2, 1), Point_2(3, 3)}), Input_error,
                        has({"query point 2", "inside hole loop 1"}));
  BOOST_CHECK_EXCEPTION(hc.morph(plate(), std::vector<Point_2>{Point_2(7, 3)}), Input_error,
                        has({"query point 0", "inside hole loop 2"}));
  BOOST_CHECK_EXCEPTION(mv.bind({Point_2(1, 1), Point_2(-1, 1)}), Input_error,
                        has({"query point 1", "outside the outer loop 0"}));
  BOOST_TEST(!hc.is_in_domain(Point_2(3, 3)));
  // Deformed cage with another shape.
  Loops wrong = plate();
  wrong[1].pop_back();
  BOOST_CHECK_EXCEPTION(hc.morph(wrong, std::vector<Point_2>{Point_2(1, 1)}), Input_error,
                        has({"deformed loop 1 has 15 points"}));
  // Tolerance: 1e-12 outside is snapped by default (coordinates on the edge), an error when strict.
  const Point_2 just_out(5, -1e-12);
  const auto c = hc.coordinates(just_out);
  double sum = 0;
  for(double x : c) sum += x;
  BOOST_TEST(std::abs(sum - 1) < 1e-12);
  Cage_options strict;
  strict.outside_tolerance = 0;
  Harmonic_cage_2<K> hs(plate(), strict);
  BOOST_CHECK_EXCEPTION(hs.coordinates(just_out), Input_error, has({"query point 0", "outside the outer loop 0"}));
  // Degenerate 3-D loop.
  BOOST_CHECK_EXCEPTION(CGAL::Sweep::pseudo_area_plane<K>({Point_3(0, 0, 0), Point_3(1, 1, 1), Point_3(2, 2, 2)}, 4),
                        Input_error, has({"loop 4", "vanishing pseudo-area"}));
}
