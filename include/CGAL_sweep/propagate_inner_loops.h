// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_PROPAGATE_INNER_LOOPS_H
#define CGAL_SWEEP_PROPAGATE_INNER_LOOPS_H

/// \file propagate_inner_loops.h
/// Cai & Tautges, IMR 2014, §4.1, Algorithm 2: propagate the edge patches of
/// sweep layer k to layer k+1 (or k-1). The bounding patches dS^b (connected to linking surfaces)
/// are propagated by the caller through the linking surfaces' (i, j, k) space (Algorithm 2, lines
/// 6-10); this file does lines 11-14: with dS^b on layer k as the undeformed cage and dS'^b on
/// the next layer as the deformed cage, the interior patches dS^c are moved by eq. (2).

#include <CGAL_sweep/Error.h>
#include <CGAL_sweep/Harmonic_cage_2.h>
#include <CGAL_sweep/project_loops_to_plane.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Sweep {

namespace internal {
template <class Point>
std::vector<Point> flatten_loops(const std::vector<std::vector<Point> >& loops)
{
  std::vector<Point> out;
  for(const auto& l : loops) out.insert(out.end(), l.begin(), l.end());
  return out;
}
template <class Point>
std::vector<std::vector<Point> > unflatten_like(const std::vector<Point>& flat,
                                                const std::vector<std::vector<Point> >& shape)
{
  std::vector<std::vector<Point> > out(shape.size());
  std::size_t k = 0;
  for(std::size_t l = 0; l < shape.size(); ++l)
    for(std::size_t i = 0; i < shape[l].size(); ++i) out[l].push_back(flat[k++]);
  return out;
}
} // namespace internal

/// Cai & Tautges 2014, Algorithm 2, lines 11-14, in the plane: `cage_now` are the bounding loops dS^b of
/// layer k (loop 0 outer), `cage_next` the same loops propagated to the next layer, `inner_now`
/// the interior loops dS^c of layer k (open or closed point lists). Returns dS'^c, the interior
/// loops on the next layer (same shape as `inner_now`).
/// \tparam Cage `Harmonic_cage_2<Kernel>` (default) or `Mean_value_cage_2<Kernel>`.
/// \throws Input_error for an invalid cage, a `cage_next` with another shape, or an interior point
/// outside the cage of layer k (the message names the flattened point index).
template <class Kernel, class Cage = Harmonic_cage_2<Kernel> >
std::vector<std::vector<typename Kernel::Point_2> >
propagate_inner_loops_2(const std::vector<std::vector<typename Kernel::Point_2> >& cage_now,
                        const std::vector<std::vector<typename Kernel::Point_2> >& cage_next,
                        const std::vector<std::vector<typename Kernel::Point_2> >& inner_now,
                        const Cage_options& options = Cage_options())
{
  Cage cage(cage_now, options);
  const auto moved = cage.morph(cage_next, internal::flatten_loops(inner_now));
  return internal::unflatten_like(moved, inner_now);
}

/// Cai & Tautges 2014, Algorithm 2 for non-planar 3-D layers (§3.2 and §3.3): the loops of layer k are
/// projected onto the pseudo-area plane of `cage_now[0]` (eqs. 3-5), those of the next layer onto
/// the plane of `cage_next[0]`; the in-plane coordinates are morphed by harmonic coordinates
/// (eq. 2). Each interior point keeps its own height above the plane plus the change of height
/// interpolated by the same coordinates, h' = h + sum_i phi_i (h'_i - h_i); then it is lifted in the
/// next layer's plane. Exact for rigid motions of any layer and for affine motions of planar
/// layers; height changes that are harmonic over the plane are followed up to the discretisation
/// error. \throws Input_error as `propagate_inner_loops_2` and `pseudo_area_plane`.
template <class Kernel>
std::vector<std::vector<typename Kernel::Point_3> >
propagate_inner_loops_3(const std::vector<std::vector<typename Kernel::Point_3> >& cage_now,
                        const std::vector<std::vector<typename Kernel::Point_3> >& cage_next,
                        const std::vector<std::vector<typename Kernel::Point_3> >& inner_now,
                        const Cage_options& options = Cage_options())
{
  typedef typename Kernel::Point_2 Point_2;
  const Projected_loops_2<Kernel> now = project_loops_to_plane<Kernel>(cage_now, 0);
  const Projected_loops_2<Kernel> next = project_loops_to_plane<Kernel>(cage_next, 0);
  const Projected_loops_2<Kernel> inner = project_loops_to_plane<Kernel>(inner_now, now.plane);
  Harmonic_cage_2<Kernel> cage(now.loops, options);
  internal::validate_same_shape(next.loops, [&] {
    std::vector<std::size_t> s;
    for(const auto& l : now.loops) s.push_back(l.size());
    return s;
  }(), "propagate_inner_loops_3");
  // Values on the deformed cage: (u', v', h') in the next layer's frame.
  Eigen::MatrixXd V(cage.number_of_cage_vertices(), 3);
  for(std::size_t l = 0; l < next.loops.size(); ++l)
    for(std::size_t i = 0; i < next.loops[l].size(); ++i) {
      const std::size_t g = cage.cage_vertex_index(l, i);
      V(g, 0) = CGAL::to_double(next.loops[l][i].x());
      V(g, 1) = CGAL::to_double(next.loops[l][i].y());
      V(g, 2) = next.heights[l][i] - now.heights[l][i];
    }
  const std::vector<Point_2> flat = internal::flatten_loops(inner.loops);
  const std::vector<double> h_now = internal::flatten_loops(inner.heights);
  const Eigen::MatrixXd X = cage.interpolate(V, cage.locate(flat));
  std::vector<typename Kernel::Point_3> moved;
  moved.reserve(flat.size());
  for(Eigen::Index r = 0; r < X.rows(); ++r)
    moved.push_back(next.plane.lift(Point_2(X(r, 0), X(r, 1)), h_now[std::size_t(r)] + X(r, 2)));
  return internal::unflatten_like(moved, inner_now);
}

} // namespace Sweep
} // namespace CGAL

#endif
