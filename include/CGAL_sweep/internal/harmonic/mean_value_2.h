// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_INTERNAL_HARMONIC_MEAN_VALUE_2_H
#define CGAL_SWEEP_INTERNAL_HARMONIC_MEAN_VALUE_2_H

/// \file mean_value_2.h
/// Closed-form mean value coordinates for a set of loops (Hormann & Floater, "Mean value
/// coordinates for arbitrary planar polygons", ACM TOG 25(4), 2006, eq. 11 with signed angles).
/// A single loop goes through CGAL's `mean_value_coordinates_2`; several loops (holes) use the same
/// closed form summed over all loops, with the outer loop counter-clockwise and inner loops
/// clockwise so that the domain is on the left of every edge.

#include <CGAL/Barycentric_coordinates_2/Mean_value_coordinates_2.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Sweep {
namespace internal {

/// Oriented loops in doubles: `x[l][i]`, `y[l][i]`, with `reversed[l]` true where the stored order
/// is the reverse of the caller's. `offset[l]` is the global index of the caller's point 0.
struct Mv_loops
{
  std::vector<std::vector<double> > x, y;
  std::vector<std::vector<std::size_t> > id; // global cage index of each stored point
};

/// Mean value coordinates of (qx, qy) w.r.t. all loops; writes `n` values into `out` (zeroed
/// first). On a cage edge or vertex it returns the linear boundary coordinates.
inline void mean_value_multi_loop_2(const Mv_loops& L, double qx, double qy, double* out, std::size_t n,
                                    double eps)
{
  for(std::size_t i = 0; i < n; ++i) out[i] = 0;
  // Edge cases first: on a vertex or on an edge, coordinates are linear along the edge.
  for(std::size_t l = 0; l < L.x.size(); ++l) {
    const std::size_t m = L.x[l].size();
    for(std::size_t i = 0; i < m; ++i) {
      const std::size_t j = (i + 1) % m;
      const double sx = L.x[l][i] - qx, sy = L.y[l][i] - qy;
      const double tx = L.x[l][j] - qx, ty = L.y[l][j] - qy;
      const double ri = std::sqrt(sx * sx + sy * sy), rj = std::sqrt(tx * tx + ty * ty);
      const double A = sx * ty - sy * tx, D = sx * tx + sy * ty;
      if(ri <= eps) { out[L.id[l][i]] = 1; return; }
      if(std::abs(A) <= eps * (ri + rj) && D < 0) {
        const double t = ri / (ri + rj);
        out[L.id[l][i]] = 1 - t;
        out[L.id[l][j]] = t;
        return;
      }
    }
  }
  double W = 0;
  for(std::size_t l = 0; l < L.x.size(); ++l) {
    const std::size_t m = L.x[l].size();
    std::vector<double> r(m), tanh(m);
    for(std::size_t i = 0; i < m; ++i) {
      const double sx = L.x[l][i] - qx, sy = L.y[l][i] - qy;
      r[i] = std::sqrt(sx * sx + sy * sy);
    }
    for(std::size_t i = 0; i < m; ++i) {
      const std::size_t j = (i + 1) % m;
      const double sx = L.x[l][i] - qx, sy = L.y[l][i] - qy;
      const double tx = L.x[l][j] - qx, ty = L.y[l][j] - qy;
      const double A = sx * ty - sy * tx, D = sx * tx + sy * ty;
      // tan(alpha_i / 2) = (r_i r_{i+1} - D_i) / A_i, stable form: A_i / (r_i r_{i+1} + D_i).
      const double rr = r[i] * r[j];
      tanh[i] = (rr + D > 0.5 * rr) ? A / (rr + D) : (rr - D) / A;
    }
    for(std::size_t i = 0; i < m; ++i) {
      const std::size_t im = (i + m - 1) % m;
      const double w = (tanh[im] + tanh[i]) / r[i];
      out[L.id[l][i]] += w;
      W += w;
    }
  }
  for(std::size_t i = 0; i < n; ++i) out[i] /= W;
}

} // namespace internal
} // namespace Sweep
} // namespace CGAL

#endif
