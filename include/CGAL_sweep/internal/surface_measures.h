// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_INTERNAL_SURFACE_MEASURES_H
#define CGAL_SWEEP_INTERNAL_SURFACE_MEASURES_H

// Geometry of one surface of a faceted B-rep, shared by the stages that need it: the area-weighted
// mean normal (in the surface's own orientation), the area, and planarity.

#include <CGAL_sweep/Faceted_brep.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Sweep {
namespace internal {

// Sum of the triangles' area vectors (cross products / 2) of surface `s`: its direction is the
// area-weighted mean normal, its length the projected area (zero for a closed surface).
inline Faceted_brep::Vector_3 surface_area_vector(const Faceted_brep& brep, Index s)
{
  Faceted_brep::Vector_3 n(0, 0, 0);
  for(Index t : brep.surfaces[s].triangles) {
    const auto& tr = brep.triangles[t];
    n = n + CGAL::cross_product(brep.points[tr[1]] - brep.points[tr[0]], brep.points[tr[2]] - brep.points[tr[0]]) / 2;
  }
  return n;
}

// The unit area-weighted mean normal of surface `s`, or the zero vector when it is not defined.
inline Faceted_brep::Vector_3 mean_normal(const Faceted_brep& brep, Index s)
{
  Faceted_brep::Vector_3 n = surface_area_vector(brep, s);
  const double l = std::sqrt(n.squared_length());
  return l > 0 ? n / l : n;
}

inline double surface_area(const Faceted_brep& brep, Index s)
{
  double a = 0;
  for(Index t : brep.surfaces[s].triangles) {
    const auto& tr = brep.triangles[t];
    a += std::sqrt(CGAL::cross_product(brep.points[tr[1]] - brep.points[tr[0]], brep.points[tr[2]] - brep.points[tr[0]])
                       .squared_length()) / 2;
  }
  return a;
}

// Whether every triangle normal of surface `s` lies within 1 degree of its mean normal.
inline bool is_planar(const Faceted_brep& brep, Index s)
{
  const Faceted_brep::Vector_3 n = mean_normal(brep, s);
  if(!(n.squared_length() > 0)) return false;
  const double cos_limit = std::cos(1.0 * CGAL_PI / 180.0);
  for(Index t : brep.surfaces[s].triangles)
    if(brep.triangle_normal(t) * n < cos_limit) return false;
  return true;
}

// How many volumes each surface bounds (1: a surface of one volume alone, 2: one shared by two).
inline std::vector<int> bounding_volume_counts(const Faceted_brep& brep)
{
  std::vector<int> n(brep.surfaces.size(), 0);
  for(const auto& V : brep.volumes)
    for(const auto& vs : V.surfaces) ++n[vs.surface];
  return n;
}

} // namespace internal
} // namespace Sweep
} // namespace CGAL

#endif
