// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_CLASSIFY_CURVE_TYPES_H
#define CGAL_SWEEP_CLASSIFY_CURVE_TYPES_H

/// \file classify_curve_types.h
/// Volume curve types from the interior dihedral angle along each curve of a volume (White &
/// Tautges 2000, §2 "(Volume) edge type", §4 step 3; the angle limits of Theorem 2).

#include <CGAL_sweep/classify_vertex_types.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Sweep {

/// Type of one curve in one volume. The dihedral angle is measured through the volume's material
/// at every mesh edge of the curve: 90 at a convex box edge, 270 at a re-entrant one, 180 where
/// the surfaces are tangent.
struct Curve_classification : Angle_classification
{
  Index curve = invalid_index;
  Index surfaces[2] = {invalid_index, invalid_index};  ///< the two surfaces of the volume along it
  double min_angle = 0, max_angle = 0;                 ///< over the curve's mesh edges, degrees
};

namespace internal {

// Interior dihedral angle (degrees) at the mesh edge (a, b) between triangle t1 of a surface with
// orientation o1 and t2 with orientation o2 relative to the volume.
// The normals are the surfaces' node normals averaged over the edge's two nodes (falling back to
// the triangle normals); the convexity test uses the triangles themselves.
inline double interior_dihedral(const Faceted_brep& brep, Index t1, int o1, Index t2, int o2, Node_index a,
                                Faceted_brep::Vector_3 n1, Faceted_brep::Vector_3 n2)
{
  if(!(n1.squared_length() > 0.5)) n1 = brep.triangle_normal(t1);
  if(!(n2.squared_length() > 0.5)) n2 = brep.triangle_normal(t2);
  n1 = n1 * double(o1);
  n2 = n2 * double(o2);
  Faceted_brep::Vector_3 tn1 = brep.triangle_normal(t1) * double(o1);
  double c = (std::max)(-1.0, (std::min)(1.0, n1 * n2));
  double alpha = std::acos(c) * 180.0 / CGAL_PI;  // angle between outward normals
  // the vertex of t2 off the edge lies behind t1's outward normal at a convex edge
  const auto& tr = brep.triangles[t2];
  const auto& t1r = brep.triangles[t1];
  Node_index off = tr[0];
  for(int k = 0; k < 3; ++k)
    if(tr[k] != t1r[0] && tr[k] != t1r[1] && tr[k] != t1r[2]) off = tr[k];
  double side = tn1 * (brep.points[off] - brep.points[a]);
  return side <= 0 ? 180.0 - alpha : 180.0 + alpha;
}

} // namespace internal

/// Classifies every curve of volume `v` of `brep` by its interior dihedral angle. The type comes
/// from the length-weighted mean angle along the curve; min and max are reported so that a
/// caller can check Theorem 2. The result is sorted by curve index.
/// Named parameters: `angle_tolerance` (degrees, default 45).
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<Curve_classification>
classify_curve_types(const Faceted_brep& brep, Index v,
                     const NamedParameters& np = CGAL::parameters::default_values())
{
  const double tol = get_angle_tolerance(np);
  const Faceted_brep::Volume& vol = brep.volumes[v];
  std::vector<Index> curves;
  for(const auto& vs : vol.surfaces)
    for(const auto& loop : brep.surfaces[vs.surface].loops)
      for(const auto& u : loop.uses) curves.push_back(u.curve);
  std::sort(curves.begin(), curves.end());
  curves.erase(std::unique(curves.begin(), curves.end()), curves.end());
  auto orientation = [&](Index s) {
    for(const auto& vs : vol.surfaces)
      if(vs.surface == s) return vs.orientation;
    return 0;
  };
  std::vector<Curve_classification> result;
  result.reserve(curves.size());
  for(Index ci : curves) {
    const Faceted_brep::Curve& c = brep.curves[ci];
    Curve_classification cc;
    cc.curve = ci;
    std::size_t j1 = c.surfaces.size(), j2 = c.surfaces.size();
    for(std::size_t j = 0; j < c.surfaces.size(); ++j)
      if(orientation(c.surfaces[j]) != 0) {
        if(j1 == c.surfaces.size()) j1 = j;
        else j2 = j;
      }
    if(j2 == c.surfaces.size()) continue;  // not a curve between two surfaces of this volume
    cc.surfaces[0] = c.surfaces[j1];
    cc.surfaces[1] = c.surfaces[j2];
    int o1 = orientation(cc.surfaces[0]), o2 = orientation(cc.surfaces[1]);
    double sum = 0, wsum = 0, mn = 1e300, mx = -1e300;
    for(std::size_t k = 0; k + 1 < c.nodes.size(); ++k) {
      Index t1 = c.edge_triangles[k][j1], t2 = c.edge_triangles[k][j2];
      auto mean = [&](std::size_t j) {
        Faceted_brep::Vector_3 n = c.node_normals[k][j] + c.node_normals[k + 1][j];
        double l = std::sqrt(n.squared_length());
        return l > 0 ? n / l : n;
      };
      double a = internal::interior_dihedral(brep, t1, o1, t2, o2, c.nodes[k], mean(j1), mean(j2));
      double w = std::sqrt((brep.points[c.nodes[k + 1]] - brep.points[c.nodes[k]]).squared_length());
      sum += w * a;
      wsum += w;
      mn = (std::min)(mn, a);
      mx = (std::max)(mx, a);
    }
    double mean = wsum > 0 ? sum / wsum : 180.;
    static_cast<Angle_classification&>(cc) = classify_angle(mean, tol);
    cc.min_angle = mn;
    cc.max_angle = mx;
    result.push_back(cc);
  }
  return result;
}

/// The classification of curve `c` in a result of classify_curve_types(), or nullptr.
inline const Curve_classification* find_curve(const std::vector<Curve_classification>& r, Index c)
{
  auto it = std::lower_bound(r.begin(), r.end(), c,
                             [](const Curve_classification& x, Index y) { return x.curve < y; });
  return (it != r.end() && it->curve == c) ? &*it : nullptr;
}

} // namespace Sweep
} // namespace CGAL

#endif
