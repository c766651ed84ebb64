// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_FIND_COINCIDENT_SURFACES_H
#define CGAL_SWEEP_FIND_COINCIDENT_SURFACES_H

/// \file find_coincident_surfaces.h
/// Non-conformal assemblies: surfaces of different volumes that touch (coincide over some area
/// with opposite normals) without being merged into one shared surface, as in most STEP
/// assemblies before `Coherence` / `occ::fragment`. Such volumes are treated as separate; the
/// pairs are reported so that the user can imprint and merge them.

#include <CGAL_sweep/Faceted_brep.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Sweep {

/// Two surfaces of different volumes that touch over some area.
struct Coincident_surfaces
{
  int surface_a, volume_a, surface_b, volume_b;  ///< ids; surface_a < surface_b
  bool operator==(const Coincident_surfaces& o) const
  {
    return surface_a == o.surface_a && surface_b == o.surface_b && volume_a == o.volume_a && volume_b == o.volume_b;
  }
};

/// Finds the touching surface pairs among the surfaces that bound exactly one volume. Two
/// surfaces touch when a triangle centroid of one lies within `relative_tolerance` times the
/// model's bounding-box diagonal of a triangle of the other whose normal is opposite (within 5
/// degrees), in either direction. Pairs are sorted by surface ids.
inline std::vector<Coincident_surfaces> find_coincident_surfaces(const Faceted_brep& brep,
                                                                 double relative_tolerance = 1e-6)
{
  typedef Faceted_brep::Point_3 P;
  const std::size_t ns = brep.surfaces.size();
  std::vector<int> owners(ns, 0), owner(ns, -1);
  std::vector<int> orient(ns, 1);
  for(const auto& v : brep.volumes)
    for(const auto& vs : v.surfaces) {
      ++owners[vs.surface];
      owner[vs.surface] = v.id;
      orient[vs.surface] = vs.orientation;
    }
  CGAL::Bbox_3 all;
  for(const P& p : brep.points) all += p.bbox();
  const double diag = std::sqrt(CGAL::square(all.xmax() - all.xmin()) + CGAL::square(all.ymax() - all.ymin()) +
                                CGAL::square(all.zmax() - all.zmin()));
  const double tol = relative_tolerance * diag;
  auto inflate = [tol](const CGAL::Bbox_3& b) {
    return CGAL::Bbox_3(b.xmin() - tol, b.ymin() - tol, b.zmin() - tol, b.xmax() + tol, b.ymax() + tol, b.zmax() + tol);
  };
  struct Box { CGAL::Bbox_3 box; Index s; };
  std::vector<Box> boxes;
  for(Index s = 0; s < ns; ++s) {
    if(owners[s] != 1) continue;
    CGAL::Bbox_3 b;
    for(Index t : brep.surfaces[s].triangles)
      for(int k = 0; k < 3; ++k) b += brep.points[brep.triangles[t][k]].bbox();
    boxes.push_back(Box{inflate(b), s});
  }
  std::sort(boxes.begin(), boxes.end(), [](const Box& a, const Box& b) { return a.box.xmin() < b.box.xmin(); });
  // does some centroid of a lie on b, with opposite outward normals?
  auto touches = [&](Index a, Index b, const CGAL::Bbox_3& bb) {
    const auto& ta = brep.surfaces[a].triangles;
    const std::size_t step = ta.size() / 64 == 0 ? 1 : ta.size() / 64;
    for(std::size_t i = 0; i < ta.size(); i += step) {
      const auto& tr = brep.triangles[ta[i]];
      P c = CGAL::centroid(brep.points[tr[0]], brep.points[tr[1]], brep.points[tr[2]]);
      if(!CGAL::do_overlap(c.bbox(), bb)) continue;
      Faceted_brep::Vector_3 na = brep.triangle_normal(ta[i]) * double(orient[a]);
      for(Index t : brep.surfaces[b].triangles) {
        const auto& u = brep.triangles[t];
        Faceted_brep::Kernel::Triangle_3 tri(brep.points[u[0]], brep.points[u[1]], brep.points[u[2]]);
        if(!CGAL::do_overlap(c.bbox(), inflate(tri.bbox()))) continue;
        if(CGAL::squared_distance(c, tri) > tol * tol) continue;
        Faceted_brep::Vector_3 nb = brep.triangle_normal(t) * double(orient[b]);
        if(na * nb < -0.996) return true;
      }
    }
    return false;
  };
  std::vector<Coincident_surfaces> result;
  for(std::size_t i = 0; i < boxes.size(); ++i)
    for(std::size_t j = i + 1; j < boxes.size() && boxes[j].box.xmin() <= boxes[i].box.xmax(); ++j) {
      Index a = boxes[i].s, b = boxes[j].s;
      if(owner[a] == owner[b] || !CGAL::do_overlap(boxes[i].box, boxes[j].box)) continue;
      if(touches(a, b, boxes[j].box) || touches(b, a, boxes[i].box)) {
        Coincident_surfaces c{brep.surfaces[a].id, owner[a], brep.surfaces[b].id, owner[b]};
        if(c.surface_a > c.surface_b) c = Coincident_surfaces{c.surface_b, c.volume_b, c.surface_a, c.volume_a};
        result.push_back(c);
      }
    }
  std::sort(result.begin(), result.end(), [](const Coincident_surfaces& x, const Coincident_surfaces& y) {
    return x.surface_a < y.surface_a || (x.surface_a == y.surface_a && x.surface_b < y.surface_b);
  });
  return result;
}

} // namespace Sweep
} // namespace CGAL

#endif
