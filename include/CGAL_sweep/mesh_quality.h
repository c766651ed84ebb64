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
#include <cstdio>
#include <string>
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

/// Both measures of a hexahedron at once (the determinants are computed once): the smallest
/// corner Jacobian `min_corner` and the scaled Jacobian `scaled`.
template <class P>
void hex_jacobians(const std::array<P, 8>& x, double& min_corner, double& scaled)
{
  min_corner = scaled = (std::numeric_limits<double>::max)();
  for(const auto& f : internal::hex_corner_frames()) {
    const auto a = x[f[1]] - x[f[0]], b = x[f[2]] - x[f[0]], c = x[f[3]] - x[f[0]];
    const double d = CGAL::determinant(a, b, c);
    const double l = std::sqrt(a.squared_length() * b.squared_length() * c.squared_length());
    min_corner = (std::min)(min_corner, d);
    scaled = (std::min)(scaled, l > 0 ? d / l : 0.);
  }
  auto X1 = (x[1] - x[0]) + (x[2] - x[3]) + (x[5] - x[4]) + (x[6] - x[7]);
  auto X2 = (x[3] - x[0]) + (x[2] - x[1]) + (x[7] - x[4]) + (x[6] - x[5]);
  auto X3 = (x[4] - x[0]) + (x[5] - x[1]) + (x[6] - x[2]) + (x[7] - x[3]);
  scaled = (std::min)(scaled, internal::unit_triple(X1, X2, X3, true));
}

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

/// Volume of a hexahedron (gmsh/VTK corner order): each face split into four triangles at its
/// centre, each triangle coned to the element's centroid (exact for planar faces; for warped
/// faces it is the volume enclosed by the triangulated faces). Negative for an inverted element.
template <class Point_3>
double hex_volume(const std::array<Point_3, 8>& x)
{
  static const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  double cx = 0, cy = 0, cz = 0;
  for(const auto& p : x) { cx += p.x(); cy += p.y(); cz += p.z(); }
  const Point_3 c(cx / 8, cy / 8, cz / 8);
  double v = 0;
  for(const auto& face : f) {
    double fx = 0, fy = 0, fz = 0;
    for(int i : face) { fx += x[i].x(); fy += x[i].y(); fz += x[i].z(); }
    const Point_3 m(fx / 4, fy / 4, fz / 4);
    for(int i = 0; i < 4; ++i)
      v += CGAL::determinant(x[face[i]] - m, x[face[(i + 1) % 4]] - m, m - c);
  }
  return v / 6;
}

/// Corner points of element `e` of a mesh.
template <std::size_t N>
std::array<Sweep_mesh::Point_3, N> element_points(const Sweep_mesh& m, const std::array<Mesh_node_index, N>& e)
{
  std::array<Sweep_mesh::Point_3, N> p;
  for(std::size_t i = 0; i < N; ++i) p[i] = m.nodes[e[i]];
  return p;
}

/// Distribution of a quality measure in [-1, 1] (scaled Jacobians): one bin for the invalid values
/// (<= 0) and ten bins of width 0.1 over (0, 1], with the count, minimum and mean.
struct Quality_histogram
{
  static const int number_of_bins = 11;
  std::array<std::size_t, number_of_bins> bins{};  ///< bins[0]: <= 0; bins[i]: ((i-1)/10, i/10]
  std::size_t count = 0;
  double min = (std::numeric_limits<double>::max)();
  double max = -(std::numeric_limits<double>::max)();
  double sum = 0;

  static int bin_of(double q)
  {
    if(!(q > 0)) return 0;
    const int b = int(std::ceil(q * 10 - 1e-12));
    return (std::max)(1, (std::min)(10, b));
  }
  void add(double q)
  {
    ++bins[std::size_t(bin_of(q))];
    ++count;
    min = (std::min)(min, q);
    max = (std::max)(max, q);
    sum += q;
  }
  void add(const Quality_histogram& h)
  {
    for(int i = 0; i < number_of_bins; ++i) bins[std::size_t(i)] += h.bins[std::size_t(i)];
    count += h.count;
    min = (std::min)(min, h.min);
    max = (std::max)(max, h.max);
    sum += h.sum;
  }
  double mean() const { return count ? sum / double(count) : 0.; }
  /// Lower and upper bound of bin i.
  static double lower(int i) { return i == 0 ? -1. : (i - 1) / 10.; }
  static double upper(int i) { return i == 0 ? 0. : i / 10.; }
};

/// Prints a histogram as a text table with bars (one line per non-empty bin, plus the extremes).
template <class Ostream>
Ostream& write_histogram(Ostream& os, const Quality_histogram& h, int width = 40)
{
  std::size_t top = 1;
  for(std::size_t b : h.bins) top = (std::max)(top, b);
  char line[160];
  for(int i = 0; i < Quality_histogram::number_of_bins; ++i) {
    const std::size_t b = h.bins[std::size_t(i)];
    if(b == 0) continue;
    const int bar = int((double(b) * width + double(top) - 1) / double(top));
    if(i == 0) std::snprintf(line, sizeof line, "  [ -1.0, 0.0] %10zu  ", b);
    else std::snprintf(line, sizeof line, "  ( %.1f, %.1f] %10zu  ", Quality_histogram::lower(i), Quality_histogram::upper(i), b);
    os << line << std::string(std::size_t(bar), '#') << "\n";
  }
  if(h.count) {
    std::snprintf(line, sizeof line, "  %zu elements, min %.4f, mean %.4f, max %.4f\n", h.count, h.min, h.mean(), h.max);
    os << line;
  }
  return os;
}

/// Scaled Jacobians of the hexahedra of volume `id` of a mesh (empty histogram when it has none).
inline Quality_histogram hex_quality(const Sweep_mesh& m, int id)
{
  Quality_histogram h;
  if(const Sweep_mesh::Volume_block* v = m.volume(id))
    for(const auto& e : v->hexahedra) h.add(hex_scaled_jacobian(element_points(m, e)));
  return h;
}

/// Scaled Jacobians of all hexahedra of a mesh.
inline Quality_histogram hex_quality(const Sweep_mesh& m)
{
  Quality_histogram h;
  for(const auto& v : m.volumes) h.add(hex_quality(m, v.id));
  return h;
}

/// True when every corner Jacobian of every hexahedron of the mesh is strictly positive.
inline bool all_hexahedra_valid(const Sweep_mesh& m)
{
  for(const auto& v : m.volumes)
    for(const auto& e : v.hexahedra)
      if(!(hex_min_corner_jacobian(element_points(m, e)) > 0)) return false;
  return true;
}

} // namespace Sweep
} // namespace CGAL

#endif
