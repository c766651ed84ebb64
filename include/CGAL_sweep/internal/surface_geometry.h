// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_INTERNAL_SURFACE_GEOMETRY_H
#define CGAL_SWEEP_INTERNAL_SURFACE_GEOMETRY_H

// Geometry of one surface of the faceted B-rep for the surface meshers: closest-point projection
// onto its triangles (CGAL AABB_tree; the tree holds only this surface's triangles, so a projected
// node stays in the surface), a planar chart (the pseudo-area plane of Cai & Tautges 2014, eqs.
// 3-5) with the inverse map from the chart to the triangulation (barycentric in the triangle that
// contains the chart point), and the quality of quads measured against the surface's normal.

#include <CGAL_sweep/Faceted_brep.h>
#include <CGAL_sweep/Sweep_mesh.h>
#include <CGAL_sweep/mesh_curves.h>
#include <CGAL_sweep/mesh_quality.h>
#include <CGAL_sweep/project_loops_to_plane.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <array>
#include <cmath>
#include <memory>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Sweep {
namespace internal {

typedef Faceted_brep::Kernel SK;
typedef SK::Point_2 SPoint_2;
typedef SK::Point_3 SPoint_3;
typedef SK::Vector_3 SVector_3;

// Closest-point projection onto the triangles of a list.
class Triangle_projector
{
public:
  typedef std::vector<SK::Triangle_3>::const_iterator Iterator;
  typedef CGAL::AABB_triangle_primitive<SK, Iterator> Primitive;
  typedef CGAL::AABB_traits<SK, Primitive> Traits;
  typedef CGAL::AABB_tree<Traits> Tree;

  void build(std::vector<SK::Triangle_3> tris)
  {
    tris_ = std::move(tris);
    tree_.reset(new Tree(tris_.begin(), tris_.end()));
    tree_->accelerate_distance_queries();
  }
  bool empty() const { return tris_.empty(); }
  // closest point and the index of its triangle
  std::pair<SPoint_3, std::size_t> closest(const SPoint_3& p) const
  {
    auto r = tree_->closest_point_and_primitive(p);
    return {r.first, std::size_t(r.second - tris_.begin())};
  }
  const SK::Triangle_3& triangle(std::size_t i) const { return tris_[i]; }

private:
  std::vector<SK::Triangle_3> tris_;
  std::unique_ptr<Tree> tree_;
};

// One surface: projection in 3-D and an optional planar chart.
class Meshed_surface_geometry
{
public:
  Meshed_surface_geometry(const Faceted_brep& brep, Index s) : brep_(&brep), s_(s)
  {
    std::vector<SK::Triangle_3> t;
    for(Index f : brep.surfaces[s].triangles) {
      const auto& tr = brep.triangles[f];
      t.emplace_back(brep.points[tr[0]], brep.points[tr[1]], brep.points[tr[2]]);
    }
    proj_.build(std::move(t));
  }

  const Faceted_brep& brep() const { return *brep_; }
  Index surface() const { return s_; }

  SPoint_3 project(const SPoint_3& p) const { return proj_.closest(p).first; }
  // position, in the surface's triangle list, of the triangle closest to p
  std::size_t closest_triangle(const SPoint_3& p) const { return proj_.closest(p).second; }
  // unit normal of the surface (its triangles' orientation) at the point of the surface closest to p
  SVector_3 normal_at(const SPoint_3& p) const
  {
    return brep_->triangle_normal(brep_->surfaces[s_].triangles[proj_.closest(p).second]);
  }
  double distance(const SPoint_3& p) const { return std::sqrt(CGAL::squared_distance(p, project(p))); }

  // ---- planar chart -----------------------------------------------------------------------
  // Builds the chart on the plane `pl`. Returns false when the projection of the surface's
  // triangles onto the plane is not one-to-one (a triangle flips or degenerates).
  bool build_chart(const Loop_plane_3<SK>& pl)
  {
    plane_ = pl;
    std::vector<SK::Triangle_3> t2;
    int pos = 0, neg = 0;
    double amax = 0;
    std::vector<double> areas;
    for(Index f : brep_->surfaces[s_].triangles) {
      const auto& tr = brep_->triangles[f];
      SPoint_2 a = pl.to_2(brep_->points[tr[0]]), b = pl.to_2(brep_->points[tr[1]]), c = pl.to_2(brep_->points[tr[2]]);
      double ar = CGAL::area(a, b, c);
      areas.push_back(ar);
      amax = (std::max)(amax, std::abs(ar));
      t2.emplace_back(SPoint_3(a.x(), a.y(), 0), SPoint_3(b.x(), b.y(), 0), SPoint_3(c.x(), c.y(), 0));
    }
    for(double ar : areas) {
      if(ar > 1e-12 * amax) ++pos;
      else if(ar < -1e-12 * amax) ++neg;
    }
    chart_orientation_ = pos >= neg ? 1 : -1;
    const int bad = pos >= neg ? neg : pos;
    chart_.build(std::move(t2));
    has_chart_ = true;
    return bad == 0;
  }
  bool has_chart() const { return has_chart_; }
  const Loop_plane_3<SK>& plane() const { return plane_; }
  // +1 when counter-clockwise in the chart is the surface's orientation
  int chart_orientation() const { return chart_orientation_; }
  SPoint_2 to_chart(const SPoint_3& p) const { return plane_.to_2(p); }
  // chart point -> point of the triangulation (barycentric in the nearest chart triangle)
  SPoint_3 lift(const SPoint_2& q) const
  {
    auto r = chart_.closest(SPoint_3(q.x(), q.y(), 0));
    const auto& T = chart_.triangle(r.second);
    const SPoint_3& x = r.first;
    double l[3];
    barycentric(T, x, l);
    const auto& tr = brep_->triangles[brep_->surfaces[s_].triangles[r.second]];
    const SPoint_3 &A = brep_->points[tr[0]], &B = brep_->points[tr[1]], &C = brep_->points[tr[2]];
    return SPoint_3(l[0] * A.x() + l[1] * B.x() + l[2] * C.x(), l[0] * A.y() + l[1] * B.y() + l[2] * C.y(),
                    l[0] * A.z() + l[1] * B.z() + l[2] * C.z());
  }

private:
  static void barycentric(const SK::Triangle_3& T, const SPoint_3& x, double* l)
  {
    const double ax = T[0].x(), ay = T[0].y(), bx = T[1].x(), by = T[1].y(), cx = T[2].x(), cy = T[2].y();
    const double d = (bx - ax) * (cy - ay) - (cx - ax) * (by - ay);
    if(std::abs(d) < 1e-300) { l[0] = 1; l[1] = l[2] = 0; return; }
    l[1] = ((x.x() - ax) * (cy - ay) - (cx - ax) * (x.y() - ay)) / d;
    l[2] = ((bx - ax) * (x.y() - ay) - (x.x() - ax) * (by - ay)) / d;
    l[0] = 1 - l[1] - l[2];
  }

  const Faceted_brep* brep_;
  Index s_;
  Triangle_projector proj_, chart_;
  Loop_plane_3<SK> plane_;
  bool has_chart_ = false;
  int chart_orientation_ = 1;
};

// Normal of the surface under a quad: the normalised sum of the surface's normals at its four
// corners (the corners lie on the surface; the centroid of a quad on a strongly curved surface,
// e.g. one quarter of a thin tube, lies far inside it, where the closest triangle can be on the
// opposite side).
inline SVector_3 quad_surface_normal(const std::array<SPoint_3, 4>& x, const Meshed_surface_geometry& g)
{
  SVector_3 n(0, 0, 0);
  for(const SPoint_3& p : x) n = n + g.normal_at(p);
  const double l = std::sqrt(n.squared_length());
  return l > 0 ? n / l : n;
}

// Minimum scaled Jacobian of quads against the surface normal under each quad
// (quad_surface_normal()).
inline double min_quad_quality(const Sweep_mesh& m, const std::vector<Sweep_mesh::Quad>& quads, const Meshed_surface_geometry& g,
                               std::size_t* folded = nullptr)
{
  double q = 1;
  std::size_t nf = 0;
  for(const auto& f : quads) {
    auto x = element_points(m, f);
    double j = quad_scaled_jacobian(x, quad_surface_normal(x, g));
    if(j <= 0) ++nf;
    q = (std::min)(q, j);
  }
  if(folded) *folded = nf;
  return quads.empty() ? 0 : q;
}

// Pseudo-area plane (Cai & Tautges 2014, eqs. 3-4) of a loop of mesh nodes.
inline Loop_plane_3<SK> loop_plane(const Sweep_mesh& m, const std::vector<Mesh_node_index>& loop)
{
  std::vector<SPoint_3> p;
  for(Mesh_node_index n : loop) p.push_back(m.nodes[n]);
  return pseudo_area_plane<SK>(p);
}

} // namespace internal
} // namespace Sweep
} // namespace CGAL

#endif
