// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_INTERNAL_MEAN_VALUE_MAP_H
#define CGAL_SWEEP_INTERNAL_MEAN_VALUE_MAP_H

// One-to-one planar charts of a triangulated surface of a faceted B-rep by the mean value
// parameterization (Floater 2003, "Mean value coordinates", Computer Aided Geometric Design 20,
// §5-6): the boundary vertices are placed on a convex polygon and every interior vertex is the
// mean value combination of its neighbours, w_ij = (tan(a_ij / 2) + tan(b_ij / 2)) / |x_j - x_i|
// with a_ij, b_ij the angles at x_i of the two triangles at the edge ij. The weights are
// positive, so the map of a disk onto a convex polygon is one-to-one (Floater 2003, Corollary 6.2
// after Tutte's theorem). solve_mean_value_map() is the solve for any fixed boundary (the unit
// square of a strongly curved mapped surface, mesh_mapped_surfaces.h); mean_value_disk_map()
// charts a curved disk-like face for the all-quad mesher when the face does not project
// one-to-one onto the plane of its loop (a dome past its equator, a sheet bent round more than
// half a turn), on a polygon inscribed in the unit circle with the boundary's corners as vertices.

#include <CGAL_sweep/Faceted_brep.h>

#include <Eigen/Sparse>
#include <Eigen/SparseLU>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <unordered_map>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep {
namespace internal {

// The vertices of a surface's triangles numbered 0..n-1 in the order of first use, and each
// triangle's corners in that numbering.
struct Surface_vertices
{
  std::vector<Node_index> global;
  std::unordered_map<Node_index, std::size_t> local;
  std::vector<std::array<std::size_t, 3>> triangles; // as brep.surfaces[s].triangles

  Surface_vertices(const Faceted_brep& brep, Index s)
  {
    for(Index f : brep.surfaces[s].triangles) {
      std::array<std::size_t, 3> l;
      for(int k = 0; k < 3; ++k) {
        auto it = local.emplace(brep.triangles[f][k], global.size());
        if(it.second) global.push_back(brep.triangles[f][k]);
        l[std::size_t(k)] = it.first->second;
      }
      triangles.push_back(l);
    }
  }
  std::size_t size() const { return global.size(); }
};

// Places the vertices that are not `fixed` by the mean value weights, the fixed ones staying
// at `uv`. Returns false when the sparse system cannot be factored or solved.
inline bool solve_mean_value_map(const Faceted_brep& brep, const Surface_vertices& sv, std::vector<Faceted_brep::Kernel::Point_2>& uv,
                                 const std::vector<char>& fixed)
{
  const std::size_t n = sv.size();
  std::vector<std::size_t> unk(n, std::size_t(-1));
  std::size_t nu = 0;
  for(std::size_t k = 0; k < n; ++k)
    if(!fixed[k]) unk[k] = nu++;
  if(nu == 0) return true;
  // assembled triangle by triangle: the corner i of a triangle (i, j, k) gives tan(angle_i / 2)
  // / |x_j - x_i| to w_ij and the same over |x_k - x_i| to w_ik
  std::vector<Eigen::Triplet<double>> trip;
  Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(Eigen::Index(nu), 2);
  for(const auto& l : sv.triangles)
    for(int c = 0; c < 3; ++c) {
      const std::size_t i = l[std::size_t(c)], j = l[std::size_t((c + 1) % 3)], k = l[std::size_t((c + 2) % 3)];
      if(unk[i] == std::size_t(-1)) continue;
      const auto& xi = brep.points[sv.global[i]];
      const auto a = brep.points[sv.global[j]] - xi, b = brep.points[sv.global[k]] - xi;
      const double la = std::sqrt(a.squared_length()), lb = std::sqrt(b.squared_length());
      if(!(la > 0) || !(lb > 0)) continue;
      const double h = std::tan(std::atan2(std::sqrt(CGAL::cross_product(a, b).squared_length()), a * b) / 2);
      const std::pair<std::size_t, double> nb[2] = {{j, h / la}, {k, h / lb}};
      for(const auto& e : nb) {
        trip.emplace_back(Eigen::Index(unk[i]), Eigen::Index(unk[i]), e.second);
        if(unk[e.first] != std::size_t(-1)) trip.emplace_back(Eigen::Index(unk[i]), Eigen::Index(unk[e.first]), -e.second);
        else {
          rhs(Eigen::Index(unk[i]), 0) += e.second * uv[e.first].x();
          rhs(Eigen::Index(unk[i]), 1) += e.second * uv[e.first].y();
        }
      }
    }
  Eigen::SparseMatrix<double> A(static_cast<Eigen::Index>(nu), static_cast<Eigen::Index>(nu));
  A.setFromTriplets(trip.begin(), trip.end());
  Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
  lu.compute(A);
  if(lu.info() != Eigen::Success) return false;
  const Eigen::MatrixXd x = lu.solve(rhs);
  if(lu.info() != Eigen::Success || !x.allFinite()) return false;
  for(std::size_t k = 0; k < n; ++k)
    if(unk[k] != std::size_t(-1)) uv[k] = Faceted_brep::Kernel::Point_2(x(Eigen::Index(unk[k]), 0), x(Eigen::Index(unk[k]), 1));
  return true;
}

// Maps the triangles of surface `s` onto the unit disk. `uv[t]` are the chart positions of the
// corners of the surface's t-th triangle (`brep.surfaces[s].triangles[t]`). Returns false with
// `why` when the triangles do not form a topological disk (one boundary cycle, Euler
// characteristic 1) or the solve fails.
inline bool mean_value_disk_map(const Faceted_brep& brep, Index s, std::vector<std::array<Faceted_brep::Kernel::Point_2, 3>>& uv,
                                std::string& why)
{
  typedef Faceted_brep::Kernel::Point_2 P2;
  uv.clear();
  if(brep.surfaces[s].triangles.empty()) { why = "no triangle"; return false; }
  const Surface_vertices sv(brep, s);
  const std::size_t n = sv.size();
  // edges: boundary edges are used once, as (a, b) in their triangle's order
  std::map<std::pair<std::size_t, std::size_t>, int> use;
  for(const auto& l : sv.triangles)
    for(int k = 0; k < 3; ++k) {
      const std::size_t a = l[std::size_t(k)], b = l[std::size_t((k + 1) % 3)];
      ++use[{(std::min)(a, b), (std::max)(a, b)}];
    }
  std::vector<std::size_t> next(n, std::size_t(-1));
  std::size_t nboundary = 0;
  for(const auto& l : sv.triangles)
    for(int k = 0; k < 3; ++k) {
      const std::size_t a = l[std::size_t(k)], b = l[std::size_t((k + 1) % 3)];
      const int c = use[{(std::min)(a, b), (std::max)(a, b)}];
      if(c > 2) { why = "an edge of the triangulation is shared by more than two triangles"; return false; }
      if(c == 1) {
        if(next[a] != std::size_t(-1)) { why = "the boundary of the triangulation touches itself"; return false; }
        next[a] = b;
        ++nboundary;
      }
    }
  if(nboundary < 3) { why = "the triangulation has no boundary (a closed surface)"; return false; }
  if(long(n) - long(use.size()) + long(sv.triangles.size()) != 1) { why = "the triangulation is not a disk (it has holes or handles)"; return false; }
  std::size_t start = 0;
  while(next[start] == std::size_t(-1)) ++start;
  std::vector<std::size_t> cycle;
  for(std::size_t v = start; cycle.size() <= nboundary;) {
    cycle.push_back(v);
    v = next[v];
    if(v == std::size_t(-1)) { why = "the boundary of the triangulation is open"; return false; }
    if(v == start) break;
  }
  if(cycle.size() != nboundary) { why = "the boundary of the triangulation has more than one cycle"; return false; }
  const std::size_t nc = cycle.size();
  auto point = [&](std::size_t k) { return brep.points[sv.global[cycle[k % nc]]]; };
  double total = 0;
  std::vector<double> at(nc, 0);
  for(std::size_t k = 0; k < nc; ++k) {
    at[k] = total;
    total += std::sqrt(CGAL::squared_distance(point(k), point(k + 1)));
  }
  if(!(total > 0)) { why = "the boundary has no length"; return false; }
  // the boundary's corners (an angle below 150 degrees between its edges in space) go onto the
  // circle by arc length and the nodes between two corners onto the chord between them, so that
  // the chart keeps the corners' angles open; with fewer than three corners, every boundary node
  // goes onto the circle
  std::vector<std::size_t> corner;
  for(std::size_t k = 0; k < nc; ++k) {
    const auto a = point(k + nc - 1) - point(k), b = point(k + 1) - point(k);
    if((a * b) / std::sqrt(a.squared_length() * b.squared_length()) > std::cos(150 * CGAL_PI / 180)) corner.push_back(k);
  }
  auto on_circle = [&](double t) { return P2(std::cos(2 * CGAL_PI * t / total), std::sin(2 * CGAL_PI * t / total)); };
  std::vector<P2> p(n, P2(0, 0));
  std::vector<char> fixed(n, 0);
  for(std::size_t k = 0; k < nc; ++k) {
    P2 x = on_circle(at[k]);
    if(corner.size() >= 3) {
      // the corners before and after k along the cycle
      std::size_t i = corner.size() - 1;
      for(std::size_t c = 0; c < corner.size(); ++c)
        if(corner[c] <= k) i = c;
      double t0 = at[corner[i]], t1 = at[corner[(i + 1) % corner.size()]], t = at[k];
      if(t1 <= t0) t1 += total;
      if(t < t0) t += total;
      const P2 p0 = on_circle(t0), p1 = on_circle(t1);
      const double f = t1 > t0 ? (t - t0) / (t1 - t0) : 0;
      x = P2(p0.x() + f * (p1.x() - p0.x()), p0.y() + f * (p1.y() - p0.y()));
    }
    p[cycle[k]] = x;
    fixed[cycle[k]] = 1;
  }
  if(!solve_mean_value_map(brep, sv, p, fixed)) { why = "the mean value system could not be solved"; return false; }
  for(const auto& l : sv.triangles) uv.push_back({p[l[0]], p[l[1]], p[l[2]]});
  return true;
}

} // namespace internal
} // namespace Sweep
} // namespace CGAL

#endif
