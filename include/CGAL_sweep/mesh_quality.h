// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_MESH_QUALITY_H
#define CGAL_SWEEP_MESH_QUALITY_H

/// \file mesh_quality.h
/// Element quality of quadrilaterals and hexahedra: the scaled Jacobian as defined by the Verdict
/// library (Stimpson, Ernst, Knupp, Pébay & Thompson, *The Verdict geometric quality library*,
/// Sandia report SAND2007-1751, 2007, §"quadrilateral scaled Jacobian" and §"hexahedral scaled
/// Jacobian"), and the validity test used before a mesh is called valid: every corner Jacobian of
/// every element strictly positive.

#include <CGAL_sweep/Sweep_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Sweep {

namespace internal {

inline double unit_triple(const Faceted_brep::Vector_3& a, const Faceted_brep::Vector_3& b,
                          const Faceted_brep::Vector_3& c, bool scaled)
{
  double d = CGAL::determinant(a, b, c);
  if(!scaled) return d;
  double l = std::sqrt(a.squared_length() * b.squared_length() * c.squared_length());
  return l > 0 ? d / l : 0.;
}

// For each corner of a hexahedron (gmsh/VTK order), its three edge neighbours in right-handed order.
inline const std::array<std::array<int, 4>, 8>& hex_corner_frames()
{
  static const std::array<std::array<int, 4>, 8> f = {{{{0, 1, 3, 4}}, {{1, 2, 0, 5}}, {{2, 3, 1, 6}},
                                                      {{3, 0, 2, 7}}, {{4, 7, 5, 0}}, {{5, 4, 6, 1}},
                                                      {{6, 5, 7, 2}}, {{7, 6, 4, 3}}}};
  return f;
}

template <class P>
double hex_jacobian(const std::array<P, 8>& x, bool scaled)
{
  double m = (std::numeric_limits<double>::max)();
  for(const auto& f : hex_corner_frames())
    m = (std::min)(m, unit_triple(x[f[1]] - x[f[0]], x[f[2]] - x[f[0]], x[f[3]] - x[f[0]], scaled));
  if(scaled) {  // Verdict also takes the principal axes at the centre
    auto X1 = (x[1] - x[0]) + (x[2] - x[3]) + (x[5] - x[4]) + (x[6] - x[7]);
    auto X2 = (x[3] - x[0]) + (x[2] - x[1]) + (x[7] - x[4]) + (x[6] - x[5]);
    auto X3 = (x[4] - x[0]) + (x[5] - x[1]) + (x[6] - x[2]) + (x[7] - x[3]);
    m = (std::min)(m, unit_triple(X1, X2, X3, true));
  }
  return m;
}

} // namespace internal

/// Scaled Jacobian of a hexahedron with corners in gmsh/VTK order: the minimum over the eight
/// corners and the centre of the determinant of the unit edge vectors (Verdict, hexahedral scaled
/// Jacobian). 1 for a cube, <= 0 for an inverted or degenerate element.
template <class Point_3>
double hex_scaled_jacobian(const std::array<Point_3, 8>& x)
{
  return internal::hex_jacobian(x, true);
}

/// The smallest of the eight corner Jacobians (unnormalised determinants) of a hexahedron: the
/// element is valid when it is strictly positive.
template <class Point_3>
double hex_min_corner_jacobian(const std::array<Point_3, 8>& x)
{
  return internal::hex_jacobian(x, false);
}

/// Scaled Jacobian of a quadrilateral `q0 q1 q2 q3` with respect to the unit normal `n` of the
/// surface it lies on: the minimum over the four corners of `(e1 x e2) . n / (|e1| |e2|)` with
/// `e1`, `e2` the edges leaving the corner (Verdict, quadrilateral scaled Jacobian, with the
/// surface's normal as the reference). 1 for a square, <= 0 for a folded or inverted quad.
template <class Point_3, class Vector_3>
double quad_scaled_jacobian(const std::array<Point_3, 4>& x, const Vector_3& n)
{
  double m = (std::numeric_limits<double>::max)();
  for(int i = 0; i < 4; ++i) {
    Vector_3 a = x[(i + 1) % 4] - x[i], b = x[(i + 3) % 4] - x[i];
    double l = std::sqrt(a.squared_length() * b.squared_length());
    m = (std::min)(m, l > 0 ? (CGAL::cross_product(a, b) * n) / l : 0.);
  }
  return m;
}

/// Scaled Jacobian of a quadrilateral with respect to its own mean normal (the normalised sum of
/// its corner cross products); use the overload with a normal for quads on a known surface.
template <class Point_3>
double quad_scaled_jacobian(const std::array<Point_3, 4>& x)
{
  auto n = CGAL::cross_product(x[1] - x[0], x[3] - x[0]) + CGAL::cross_product(x[2] - x[1], x[0] - x[1]) +
           CGAL::cross_product(x[3] - x[2], x[1] - x[2]) + CGAL::cross_product(x[0] - x[3], x[2] - x[3]);
  double l = std::sqrt(n.squared_length());
  if(!(l > 0)) return 0.;
  return quad_scaled_jacobian(x, n / l);
}

/// Corner points of element `e` of a mesh.
template <std::size_t N>
std::array<Sweep_mesh::Point_3, N> element_points(const Sweep_mesh& m, const std::array<Mesh_node_index, N>& e)
{
  std::array<Sweep_mesh::Point_3, N> p;
  for(std::size_t i = 0; i < N; ++i) p[i] = m.nodes[e[i]];
  return p;
}

} // namespace Sweep
} // namespace CGAL

#endif
