// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_PROJECT_LOOPS_TO_PLANE_H
#define CGAL_SWEEP_PROJECT_LOOPS_TO_PLANE_H

/// \file project_loops_to_plane.h
/// Planar projection of 3-D loops by the pseudo-area normal and its inverse (Cai & Tautges,
/// IMR 2014, §3.2, eqs. 3-5, after Ruiz-Girones et al.). A sweep layer whose
/// loops are not planar is mapped to 2-D computational coordinates (u, v) plus a height h along
/// the pseudo-normal; the height is kept so that the projection can be lifted back exactly.

#include <CGAL_sweep/Error.h>

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep {

/// A plane with an orthonormal frame: origin, unit normal n, and in-plane axes u, v with
/// u x v = n. `to_2` and `height` are eq. (5) written in the frame; `lift` is their inverse.
template <class Kernel>
struct Loop_plane_3
{
  typedef typename Kernel::Point_2 Point_2;
  typedef typename Kernel::Point_3 Point_3;
  typedef typename Kernel::Vector_3 Vector_3;

  Point_3 origin;
  Vector_3 normal, u, v;

  /// Eq. (5): the in-plane part of x - origin, in (u, v) coordinates.
  Point_2 to_2(const Point_3& p) const
  {
    const Vector_3 d = p - origin;
    return Point_2(d * u, d * v);
  }
  /// The removed component <x - origin, n>.
  double height(const Point_3& p) const { return CGAL::to_double((p - origin) * normal); }
  /// Inverse of (to_2, height).
  Point_3 lift(const Point_2& q, double h = 0) const
  {
    return origin + q.x() * u + q.y() * v + h * normal;
  }
};

/// Pseudo-area vector of a loop, Cai & Tautges 2014, eq. (3): a = sum_i x_i x x_{i+1} (twice the vector
/// area; independent of the origin for a closed loop).
template <class Kernel>
typename Kernel::Vector_3 pseudo_area_vector(const std::vector<typename Kernel::Point_3>& loop)
{
  typedef typename Kernel::Vector_3 Vector_3;
  Vector_3 a(0, 0, 0);
  const std::size_t n = loop.size();
  if(n == 0) return a;
  // Relative to the first point: same sum for a closed loop, smaller round-off.
  const auto o = loop[0];
  for(std::size_t i = 0; i < n; ++i)
    a = a + CGAL::cross_product(loop[i] - o, loop[(i + 1) % n] - o);
  return a;
}

/// The plane of a loop: pseudo-normal n = a / |a| (Cai & Tautges 2014, eq. 4) through the centroid of the
/// loop points. \throws Input_error (naming `loop_index`) for fewer than three points or a
/// pseudo-area that vanishes relative to the loop size.
template <class Kernel>
Loop_plane_3<Kernel> pseudo_area_plane(const std::vector<typename Kernel::Point_3>& loop,
                                       std::size_t loop_index = 0)
{
  typedef typename Kernel::Vector_3 Vector_3;
  typedef typename Kernel::Point_3 Point_3;
  if(loop.size() < 3)
    throw Input_error("pseudo_area_plane: loop " + std::to_string(loop_index) + " has " +
                      std::to_string(loop.size()) + " point(s); a loop needs at least three");
  double cx = 0, cy = 0, cz = 0, r2 = 0;
  for(std::size_t i = 0; i < loop.size(); ++i) {
    const Point_3& p = loop[i];
    if(!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
       !std::isfinite(CGAL::to_double(p.z())))
      throw Input_error("pseudo_area_plane: loop " + std::to_string(loop_index) + ", point " + std::to_string(i) +
                        " has a non-finite coordinate");
    cx += CGAL::to_double(p.x()); cy += CGAL::to_double(p.y()); cz += CGAL::to_double(p.z());
  }
  const double m = double(loop.size());
  const Point_3 c(cx / m, cy / m, cz / m);
  for(const Point_3& p : loop) r2 = (std::max)(r2, CGAL::to_double(CGAL::squared_distance(p, c)));
  const Vector_3 a = pseudo_area_vector<Kernel>(loop);
  const double len = std::sqrt(CGAL::to_double(a.squared_length()));
  if(!(len > 1e-12 * r2))
    throw Input_error("pseudo_area_plane: loop " + std::to_string(loop_index) +
                      " has a vanishing pseudo-area vector (eq. 3); its plane is undefined");
  Loop_plane_3<Kernel> P;
  P.origin = c;
  P.normal = a / len;
  // u: the coordinate axis least aligned with n, made orthogonal to n.
  const double nx = std::abs(CGAL::to_double(P.normal.x())), ny = std::abs(CGAL::to_double(P.normal.y())),
               nz = std::abs(CGAL::to_double(P.normal.z()));
  const Vector_3 axis = (nx <= ny && nx <= nz) ? Vector_3(1, 0, 0) : (ny <= nz ? Vector_3(0, 1, 0) : Vector_3(0, 0, 1));
  Vector_3 u = axis - (axis * P.normal) * P.normal;
  u = u / std::sqrt(CGAL::to_double(u.squared_length()));
  P.u = u;
  P.v = CGAL::cross_product(P.normal, u);
  return P;
}

/// Loops of a layer in the plane of one of them, with the heights removed by eq. (5).
template <class Kernel>
struct Projected_loops_2
{
  Loop_plane_3<Kernel> plane;
  std::vector<std::vector<typename Kernel::Point_2> > loops;
  std::vector<std::vector<double> > heights;
};

/// Projects loops onto a given plane (eq. 5).
template <class Kernel>
Projected_loops_2<Kernel> project_loops_to_plane(const std::vector<std::vector<typename Kernel::Point_3> >& loops,
                                                 const Loop_plane_3<Kernel>& plane)
{
  Projected_loops_2<Kernel> out;
  out.plane = plane;
  out.loops.resize(loops.size());
  out.heights.resize(loops.size());
  for(std::size_t l = 0; l < loops.size(); ++l)
    for(const auto& p : loops[l]) {
      out.loops[l].push_back(plane.to_2(p));
      out.heights[l].push_back(plane.height(p));
    }
  return out;
}

/// Projects every loop of a layer onto the plane of `loops[reference]` (Cai & Tautges 2014, §3.2,
/// eqs. 3-5). \throws Input_error as `pseudo_area_plane` for the reference loop.
template <class Kernel>
Projected_loops_2<Kernel> project_loops_to_plane(const std::vector<std::vector<typename Kernel::Point_3> >& loops,
                                                 std::size_t reference = 0)
{
  if(reference >= loops.size())
    throw Input_error("project_loops_to_plane: reference loop " + std::to_string(reference) + " does not exist (" +
                      std::to_string(loops.size()) + " loops)");
  Projected_loops_2<Kernel> out;
  out.plane = pseudo_area_plane<Kernel>(loops[reference], reference);
  return project_loops_to_plane<Kernel>(loops, out.plane);
}

/// Inverse of the projection: lifts 2-D points with heights back to 3-D.
template <class Kernel>
std::vector<typename Kernel::Point_3> lift_points_from_plane(const Loop_plane_3<Kernel>& plane,
                                                             const std::vector<typename Kernel::Point_2>& points,
                                                             const std::vector<double>& heights)
{
  if(heights.size() != points.size())
    throw Input_error("lift_points_from_plane: " + std::to_string(points.size()) + " points but " +
                      std::to_string(heights.size()) + " heights");
  std::vector<typename Kernel::Point_3> out;
  out.reserve(points.size());
  for(std::size_t i = 0; i < points.size(); ++i) out.push_back(plane.lift(points[i], heights[i]));
  return out;
}

} // namespace Sweep
} // namespace CGAL

#endif
