// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_ASSIGN_SURFACE_SCHEMES_H
#define CGAL_SWEEP_ASSIGN_SURFACE_SCHEMES_H

/// \file assign_surface_schemes.h
/// Surface meshing schemes map / submap / periodic / pave from the vertex types, and the i/j
/// parameter direction of every curve on mapped and submapped surfaces (White & Tautges 2000,
/// §2 "Submapped mesh", "Link" and Figure 3; §4 step 1).

#include <CGAL_sweep/classify_vertex_types.h>
#include <CGAL_sweep/internal/surface_measures.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Sweep {

enum class Surface_scheme { MAP, SUBMAP, PERIODIC, PAVE };

inline const char* to_string(Surface_scheme s)
{
  switch(s) {
    case Surface_scheme::MAP: return "map";
    case Surface_scheme::SUBMAP: return "submap";
    case Surface_scheme::PERIODIC: return "periodic";
    default: return "pave";
  }
}

inline std::ostream& operator<<(std::ostream& os, Surface_scheme s) { return os << to_string(s); }

/// Parameter directions of curves on a surface: 0 = +i, 1 = +j, 2 = -i, 3 = -j.
/// A direction's parameter is `d % 2` (i or j) and its sign `d / 2`.
inline const char* direction_name(int d)
{
  static const char* names[] = {"+i", "+j", "-i", "-j"};
  return (d >= 0 && d < 4) ? names[d] : "none";
}

/// Scheme of one surface, with its vertex types and the direction of each curve use.
struct Surface_classification
{
  Surface_scheme scheme = Surface_scheme::PAVE;
  Surface_vertex_types vertex_types;
  /// Per loop, per curve use: the parameter direction (0..3) on map / submap surfaces; on periodic
  /// surfaces 0 for the uses of the first loop summing to 0 and 2 for those of the second (both
  /// bound layers of the periodic parameter i), and on holes the turning directions, oriented so
  /// that +j runs from the first flat loop towards the second; -1 on paved surfaces.
  std::vector<std::vector<int>> directions;
  /// Index of the outer loop (the one whose type sum is 4) on submapped surfaces.
  Index outer_loop = invalid_index;

  bool mappable() const { return scheme != Surface_scheme::PAVE; }
};

namespace internal {

// Orientation of the hole loops of a submapped surface relative to the outer loop: the turning
// rule fixes directions inside each loop only up to a rotation; pick the rotation that best
// matches the geometric direction of the hole's curves in the surface's mean plane.
inline void orient_hole_directions(const Faceted_brep& brep, Index s, Surface_classification& sc)
{
  const Faceted_brep::Surface& surf = brep.surfaces[s];
  const Faceted_brep::Vector_3 n = mean_normal(brep, s);
  if(!(n.squared_length() > 0)) return;
  Faceted_brep::Vector_3 a = std::abs(n.x()) < 0.9 ? Faceted_brep::Vector_3(1, 0, 0) : Faceted_brep::Vector_3(0, 1, 0);
  Faceted_brep::Vector_3 u = CGAL::cross_product(n, a);
  u = u / std::sqrt(u.squared_length());
  Faceted_brep::Vector_3 w = CGAL::cross_product(n, u);
  auto chord_angle = [&](const Faceted_brep::Curve_use& cu, double& weight) {
    const Faceted_brep::Curve& c = brep.curves[cu.curve];
    Faceted_brep::Point_3 p = brep.points[c.nodes.front()], q = brep.points[c.nodes.back()];
    if(c.closed()) q = brep.points[c.nodes[1]];
    Faceted_brep::Vector_3 d = cu.reversed ? p - q : q - p;
    weight = std::sqrt(d.squared_length());
    return std::atan2(d * w, d * u);
  };
  // reference angle of +i from the outer loop (circular mean)
  double cx = 0, cy = 0;
  const auto& outer = surf.loops[sc.outer_loop];
  for(std::size_t k = 0; k < outer.uses.size(); ++k) {
    double wt;
    double b = chord_angle(outer.uses[k], wt) - sc.directions[sc.outer_loop][k] * CGAL_PI / 2;
    cx += wt * std::cos(b);
    cy += wt * std::sin(b);
  }
  double alpha = std::atan2(cy, cx);
  for(Index l = 0; l < surf.loops.size(); ++l) {
    if(l == sc.outer_loop) continue;
    int best = 0;
    double best_cost = 1e300;
    for(int k = 0; k < 4; ++k) {
      double cost = 0;
      for(std::size_t j = 0; j < surf.loops[l].uses.size(); ++j) {
        double wt;
        double b = chord_angle(surf.loops[l].uses[j], wt);
        cost += wt * (1 - std::cos(b - alpha - (sc.directions[l][j] + k) * CGAL_PI / 2));
      }
      if(cost < best_cost - 1e-12) { best_cost = cost; best = k; }
    }
    for(int& d : sc.directions[l]) d = (d + best) % 4;
  }
}

// Orientation of the hole loops of a periodic surface (two flat loops and holes). There the
// parameter i runs along the flat loops (the first walks +i, the second -i) and j across them,
// from the first towards the second: j follows the axis A between the centres of the flat loops
// (a cylinder side or a cone). A use walks +j or -j when its chord runs along +A or -A, and +i when
// the surface lies on its +A side (the surface is on the left of every use), -i otherwise. The
// rotation of each hole's turning directions that best matches this is kept. Returns false when
// the loops' centres coincide (an annulus: no axis).
inline bool orient_periodic_hole_directions(const Faceted_brep& brep, Index s, Index flat0, Index flat1,
                                            Surface_classification& sc)
{
  typedef Faceted_brep::Vector_3 Vector_3;
  const Faceted_brep::Surface& surf = brep.surfaces[s];
  auto centre = [&](Index l) {
    Vector_3 c(0, 0, 0);
    std::size_t n = 0;
    for(const auto& u : surf.loops[l].uses)
      for(Node_index q : brep.curves[u.curve].nodes) {
        c = c + (brep.points[q] - CGAL::ORIGIN);
        ++n;
      }
    return n ? c / double(n) : c;
  };
  Vector_3 axis = centre(flat1) - centre(flat0);
  double al = std::sqrt(axis.squared_length());
  double size = 0;
  for(const auto& u : surf.loops[flat0].uses) {
    const auto& c = brep.curves[u.curve];
    for(std::size_t k = 1; k < c.nodes.size(); ++k)
      size += std::sqrt((brep.points[c.nodes[k]] - brep.points[c.nodes[k - 1]]).squared_length());
  }
  if(!(al > 1e-3 * size)) return false;
  axis = axis / al;
  // per use: chord (walk direction, length-weighted) and the surface's normal at the curve's middle
  auto measure = [&](const Faceted_brep::Curve_use& cu, double& along, double& left, double& weight) {
    const Faceted_brep::Curve& c = brep.curves[cu.curve];
    Vector_3 d = brep.points[c.nodes.back()] - brep.points[c.nodes.front()];
    if(c.closed()) d = brep.points[c.nodes[1]] - brep.points[c.nodes.front()];
    if(cu.reversed) d = -d;
    weight = std::sqrt(d.squared_length());
    along = left = 0;
    if(!(weight > 0)) return;
    d = d / weight;
    Vector_3 n(0, 0, 0);
    const std::size_t mid = c.nodes.size() / 2;
    for(std::size_t k = 0; k < c.surfaces.size(); ++k)
      if(c.surfaces[k] == s && mid < c.node_normals.size()) n = c.node_normals[mid][k];
    along = d * axis;
    left = CGAL::cross_product(n, d) * axis;
  };
  for(Index l = 0; l < surf.loops.size(); ++l) {
    if(l == flat0 || l == flat1) continue;
    int best = 0;
    double best_cost = 1e300;
    for(int k = 0; k < 4; ++k) {
      double cost = 0;
      for(std::size_t j = 0; j < surf.loops[l].uses.size(); ++j) {
        double along, left, wt;
        measure(surf.loops[l].uses[j], along, left, wt);
        const int d = (sc.directions[l][j] + k) % 4;
        // +i: left along +A; -i: left along -A; +j: chord along +A; -j: chord along -A
        const double m = d % 2 == 0 ? left : along;
        cost += wt * (1 - (d / 2 == 0 ? m : -m));
      }
      if(cost < best_cost - 1e-12) { best_cost = cost; best = k; }
    }
    for(int& d : sc.directions[l]) d = (d + best) % 4;
  }
  return true;
}

} // namespace internal

/// Assigns a scheme to surface `s` from its vertex types (White & Tautges 2000, §4 step 1):
/// - **map**: one loop, four End vertices, all others Side;
/// - **submap**: one loop whose type sum is 4, or one loop summing to 4 and every other loop
///   summing to -4 (holes turn the other way);
/// - **periodic**: two loops that each sum to 0 (a cylinder side, an annulus), and any number of
///   holes summing to -4 (Shepherd et al. 2000, §2.2.1: "two flat loops, and any number of interior
///   loops"); with holes, the centres of the two flat loops must differ (the holes' directions are
///   oriented along the axis between them);
/// - **pave** otherwise, and whenever a vertex angle lies outside every fuzzy range.
/// On map and submap surfaces each curve use gets a parameter direction by walking its loop and
/// turning by the type value at each vertex (Figure 3).
inline Surface_classification assign_surface_scheme(const Faceted_brep& brep, Index s, const Surface_vertex_types& vt)
{
  Surface_classification sc;
  sc.vertex_types = vt;
  const auto& loops = brep.surfaces[s].loops;
  sc.directions.resize(loops.size());
  for(Index l = 0; l < loops.size(); ++l) sc.directions[l].assign(loops[l].uses.size(), -1);
  bool all_within = true;
  for(const auto& l : vt.loops)
    for(const auto& v : l) all_within = all_within && v.within_tolerance;
  const auto& sums = vt.loop_sums;
  sc.scheme = Surface_scheme::PAVE;
  if(!all_within || loops.empty()) return sc;
  // periodic: two flat loops (sum 0), and any number of holes (sum -4)
  std::vector<Index> flat;
  bool holes_only = true;
  for(Index l = 0; l < loops.size(); ++l) {
    if(sums[l] == 0) flat.push_back(l);
    else holes_only = holes_only && sums[l] == -4;
  }
  if(flat.size() == 2 && holes_only) {
    sc.scheme = Surface_scheme::PERIODIC;
    sc.directions[flat[0]].assign(loops[flat[0]].uses.size(), 0);
    sc.directions[flat[1]].assign(loops[flat[1]].uses.size(), 2);
    if(loops.size() == 2) return sc;
    for(Index l = 0; l < loops.size(); ++l) {
      if(sums[l] == 0) continue;
      int d = 0;
      for(std::size_t k = 0; k < loops[l].uses.size(); ++k) {
        if(k > 0) d = ((d + type_value(vt.loops[l][k].type)) % 4 + 4) % 4;
        sc.directions[l][k] = d;
      }
    }
    if(!internal::orient_periodic_hole_directions(brep, s, flat[0], flat[1], sc)) {
      sc.scheme = Surface_scheme::PAVE;
      for(auto& d : sc.directions) d.assign(d.size(), -1);
    }
    return sc;
  }
  Index outer = invalid_index;
  for(Index l = 0; l < loops.size(); ++l) {
    if(sums[l] == 4 && outer == invalid_index) outer = l;
    else if(sums[l] != -4) return sc;
  }
  if(outer == invalid_index) return sc;
  sc.outer_loop = outer;
  int ends = 0, others = 0;
  for(const auto& v : vt.loops[outer]) {
    if(v.type == Angle_type::END) ++ends;
    else if(v.type != Angle_type::SIDE) ++others;
  }
  sc.scheme = (loops.size() == 1 && ends == 4 && others == 0) ? Surface_scheme::MAP : Surface_scheme::SUBMAP;
  for(Index l = 0; l < loops.size(); ++l) {
    int d = 0;
    for(std::size_t k = 0; k < loops[l].uses.size(); ++k) {
      if(k > 0) d = ((d + type_value(vt.loops[l][k].type)) % 4 + 4) % 4;
      sc.directions[l][k] = d;
    }
  }
  if(loops.size() > 1) internal::orient_hole_directions(brep, s, sc);
  return sc;
}

/// assign_surface_scheme() for every surface.
inline std::vector<Surface_classification>
assign_surface_schemes(const Faceted_brep& brep, const std::vector<Surface_vertex_types>& vt)
{
  std::vector<Surface_classification> result(brep.surfaces.size());
  for(Index s = 0; s < brep.surfaces.size(); ++s) result[s] = assign_surface_scheme(brep, s, vt[s]);
  return result;
}

/// The parameter direction (0..3) of curve `c` on surface `s`, from its first use in the surface's
/// loops; -1 when the surface is paved or does not contain the curve.
inline int curve_direction(const Faceted_brep& brep, const std::vector<Surface_classification>& sc, Index s, Index c)
{
  const auto& loops = brep.surfaces[s].loops;
  for(Index l = 0; l < loops.size(); ++l)
    for(std::size_t k = 0; k < loops[l].uses.size(); ++k)
      if(loops[l].uses[k].curve == c) return sc[s].directions[l][k];
  return -1;
}

/// Vertex types and schemes of all surfaces in one call. Named parameters: `angle_tolerance`.
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<Surface_classification>
classify_surfaces(const Faceted_brep& brep, const NamedParameters& np = CGAL::parameters::default_values())
{
  return assign_surface_schemes(brep, classify_vertex_types(brep, np));
}

} // namespace Sweep
} // namespace CGAL

#endif
