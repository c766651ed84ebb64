// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_INTERNAL_DISK_PARAMETERIZATION_H
#define CGAL_SWEEP_INTERNAL_DISK_PARAMETERIZATION_H

// A planar chart of a curved, disk-like surface of a faceted B-rep, for the all-quad mesher when
// the surface does not project one-to-one onto the plane of its loop (a dome past its equator, a
// cylindrical sheet bent round more than half a turn): the mean value parameterization (Floater
// 2003, "Mean value coordinates", Computer Aided Geometric Design 20, §5-6). The boundary of the
// triangulation goes onto the unit circle by arc length and every interior vertex is the mean
// value combination of its neighbours, w_ij = (tan(a_ij / 2) + tan(b_ij / 2)) / |x_j - x_i| with
// a_ij, b_ij the angles at x_i of the two triangles at the edge ij. The weights are positive, so
// the map of a disk onto a convex polygon is one-to-one (Floater 2003, Corollary 6.2 after Tutte's
// theorem); the polygon is inscribed in the unit circle with the boundary's corners as vertices.

#include <CGAL_sweep/Faceted_brep.h>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep {
namespace internal {

// Maps the triangles of surface `s` onto the unit disk. `uv[t]` are the chart positions of the
// corners of the surface's t-th triangle (`brep.surfaces[s].triangles[t]`). Returns false with
// `why` when the triangles do not form a topological disk (one boundary cycle, Euler
// characteristic 1) or the solve fails.
inline bool mean_value_disk_map(const Faceted_brep& brep, Index s, std::vector<std::array<Faceted_brep::Kernel::Point_2, 3>>& uv,
                                std::string& why)
{
  typedef Faceted_brep::Point_3 P3;
  const auto& tris = brep.surfaces[s].triangles;
  uv.clear();
  if(tris.empty()) { why = "no triangle"; return false; }
  // local vertices
  std::map<Index, int> local;
  std::vector<Index> global;
  std::vector<std::array<int, 3>> t;
  for(Index f : tris) {
    std::array<int, 3> l;
    for(int k = 0; k < 3; ++k) {
      auto it = local.emplace(brep.triangles[f][k], int(global.size()));
      if(it.second) global.push_back(brep.triangles[f][k]);
      l[k] = it.first->second;
    }
    t.push_back(l);
  }
  const int n = int(global.size());
  // edges: count and orientation; boundary edges are used once, as (a, b) in a triangle's order
  std::map<std::pair<int, int>, int> use;
  for(const auto& l : t)
    for(int k = 0; k < 3; ++k) {
      const int a = l[k], b = l[(k + 1) % 3];
      ++use[{(std::min)(a, b), (std::max)(a, b)}];
    }
  std::vector<int> next(std::size_t(n), -1);
  std::size_t nboundary = 0;
  for(const auto& l : t)
    for(int k = 0; k < 3; ++k) {
      const int a = l[k], b = l[(k + 1) % 3];
      const int c = use[{(std::min)(a, b), (std::max)(a, b)}];
      if(c > 2) { why = "an edge of the triangulation is shared by more than two triangles"; return false; }
      if(c == 1) {
        if(next[std::size_t(a)] >= 0) { why = "the boundary of the triangulation touches itself"; return false; }
        next[std::size_t(a)] = b;
        ++nboundary;
      }
    }
  if(nboundary < 3) { why = "the triangulation has no boundary (a closed surface)"; return false; }
  if(long(n) - long(use.size()) + long(t.size()) != 1) { why = "the triangulation is not a disk (it has holes or handles)"; return false; }
  int start = -1;
  for(int v = 0; v < n && start < 0; ++v)
    if(next[std::size_t(v)] >= 0) start = v;
  std::vector<int> cycle;
  for(int v = start; cycle.size() <= nboundary;) {
    cycle.push_back(v);
    v = next[std::size_t(v)];
    if(v < 0) { why = "the boundary of the triangulation is open"; return false; }
    if(v == start) break;
  }
  if(cycle.size() != nboundary) { why = "the boundary of the triangulation has more than one cycle"; return false; }
  // boundary on the unit circle by arc length
  std::vector<double> u(std::size_t(n), 0), w(std::size_t(n), 0);
  std::vector<char> fixed(std::size_t(n), 0);
  double total = 0;
  std::vector<double> at(cycle.size(), 0);
  for(std::size_t k = 0; k < cycle.size(); ++k) {
    at[k] = total;
    total += std::sqrt(CGAL::squared_distance(brep.points[global[std::size_t(cycle[k])]],
                                              brep.points[global[std::size_t(cycle[(k + 1) % cycle.size()])]]));
  }
  if(!(total > 0)) { why = "the boundary has no length"; return false; }
  // the boundary's corners (an angle below 150 degrees between its edges in space) go onto the
  // circle by arc length and the nodes between two corners onto the chord between them, so that
  // the chart keeps the corners' angles open (a convex polygon inscribed in the circle); with
  // fewer than three corners, every boundary node goes onto the circle
  const std::size_t nc = cycle.size();
  auto point = [&](std::size_t k) { return brep.points[global[std::size_t(cycle[k % nc])]]; };
  std::vector<std::size_t> corner;
  for(std::size_t k = 0; k < nc; ++k) {
    const auto a = point(k + nc - 1) - point(k), b = point(k + 1) - point(k);
    const double c = (a * b) / std::sqrt(a.squared_length() * b.squared_length());
    if(c > std::cos(150 * CGAL_PI / 180)) corner.push_back(k);
  }
  auto on_circle = [&](double t) { return std::make_pair(std::cos(2 * CGAL_PI * t / total), std::sin(2 * CGAL_PI * t / total)); };
  for(std::size_t k = 0; k < nc; ++k) {
    std::pair<double, double> x = on_circle(at[k]);
    if(corner.size() >= 3) {
      // the corners before and after k along the cycle
      std::size_t i = corner.size() - 1;
      for(std::size_t c = 0; c < corner.size(); ++c)
        if(corner[c] <= k) i = c;
      const std::size_t c0 = corner[i], c1 = corner[(i + 1) % corner.size()];
      double t0 = at[c0], t1 = at[c1], t = at[k];
      if(t1 <= t0) t1 += total;
      if(t < t0) t += total;
      const auto p0 = on_circle(t0), p1 = on_circle(t1);
      const double f = t1 > t0 ? (t - t0) / (t1 - t0) : 0;
      x = {p0.first + f * (p1.first - p0.first), p0.second + f * (p1.second - p0.second)};
    }
    u[std::size_t(cycle[k])] = x.first;
    w[std::size_t(cycle[k])] = x.second;
    fixed[std::size_t(cycle[k])] = 1;
  }
  // the mean value weights, assembled triangle by triangle: the corner i of a triangle (i, j, k)
  // gives tan(angle_i / 2) / |x_j - x_i| to w_ij and the same over |x_k - x_i| to w_ik
  std::vector<int> row(std::size_t(n), -1);
  int m = 0;
  for(int v = 0; v < n; ++v)
    if(!fixed[std::size_t(v)]) row[std::size_t(v)] = m++;
  if(m > 0) {
    std::vector<Eigen::Triplet<double>> trip;
    Eigen::VectorXd bu = Eigen::VectorXd::Zero(m), bv = Eigen::VectorXd::Zero(m);
    std::vector<double> diag(std::size_t(m), 0);
    for(const auto& l : t)
      for(int c = 0; c < 3; ++c) {
        const int i = l[c], j = l[(c + 1) % 3], k = l[(c + 2) % 3];
        if(fixed[std::size_t(i)]) continue;
        const P3 &xi = brep.points[global[std::size_t(i)]], &xj = brep.points[global[std::size_t(j)]],
                 &xk = brep.points[global[std::size_t(k)]];
        const auto a = xj - xi, b = xk - xi;
        const double la = std::sqrt(a.squared_length()), lb = std::sqrt(b.squared_length());
        if(!(la > 0) || !(lb > 0)) { why = "a degenerate triangle"; return false; }
        const double ang = std::atan2(std::sqrt(CGAL::cross_product(a, b).squared_length()), a * b);
        const double h = std::tan(ang / 2);
        const int r = row[std::size_t(i)];
        for(const auto& e : {std::make_pair(j, h / la), std::make_pair(k, h / lb)}) {
          diag[std::size_t(r)] += e.second;
          if(fixed[std::size_t(e.first)]) {
            bu[r] += e.second * u[std::size_t(e.first)];
            bv[r] += e.second * w[std::size_t(e.first)];
          } else
            trip.emplace_back(r, row[std::size_t(e.first)], -e.second);
        }
      }
    for(int r = 0; r < m; ++r) trip.emplace_back(r, r, diag[std::size_t(r)]);
    Eigen::SparseMatrix<double> A(m, m);
    A.setFromTriplets(trip.begin(), trip.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(A);
    if(lu.info() != Eigen::Success) { why = "the mean value system could not be factored"; return false; }
    const Eigen::VectorXd xu = lu.solve(bu), xv = lu.solve(bv);
    if(lu.info() != Eigen::Success || !xu.allFinite() || !xv.allFinite()) { why = "the mean value system could not be solved"; return false; }
    for(int v = 0; v < n; ++v)
      if(!fixed[std::size_t(v)]) {
        u[std::size_t(v)] = xu[row[std::size_t(v)]];
        w[std::size_t(v)] = xv[row[std::size_t(v)]];
      }
  }
  for(const auto& l : t)
    uv.push_back({Faceted_brep::Kernel::Point_2(u[std::size_t(l[0])], w[std::size_t(l[0])]),
                  Faceted_brep::Kernel::Point_2(u[std::size_t(l[1])], w[std::size_t(l[1])]),
                  Faceted_brep::Kernel::Point_2(u[std::size_t(l[2])], w[std::size_t(l[2])])});
  return true;
}

} // namespace internal
} // namespace Sweep
} // namespace CGAL

#endif
