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
#include <cstring>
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
  // the same with a known point of the triangles near p and its triangle (e.g. the last
  // projection of a node that moved a little): the search starts from a sphere through it
  // instead of the nearest triangle corner, which prunes the tree far more
  std::pair<SPoint_3, std::size_t> closest(const SPoint_3& p, const std::pair<SPoint_3, std::size_t>& hint) const
  {
    auto r = tree_->closest_point_and_primitive(p, std::make_pair(hint.first, tris_.begin() + std::ptrdiff_t(hint.second)));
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
    // a planar surface (all triangle normals equal to rounding) has one normal everywhere
    planar_ = !brep.surfaces[s].triangles.empty();
    for(Index f : brep.surfaces[s].triangles) {
      const SVector_3 n = brep.triangle_normal(f);
      if(f == brep.surfaces[s].triangles.front()) normal_ = n;
      else if((n - normal_).squared_length() > 1e-20) { planar_ = false; break; }
    }
  }

  const Faceted_brep& brep() const { return *brep_; }
  // true when all the surface's triangles have the same normal (normal_at() is then that one)
  bool is_planar() const { return planar_; }
  Index surface() const { return s_; }

  SPoint_3 project(const SPoint_3& p) const { return proj_.closest(p).first; }
  // closest point and the position of its triangle in the surface's triangle list, optionally
  // from a hint (Triangle_projector::closest())
  std::pair<SPoint_3, std::size_t> closest(const SPoint_3& p) const { return proj_.closest(p); }
  std::pair<SPoint_3, std::size_t> closest(const SPoint_3& p, const std::pair<SPoint_3, std::size_t>& hint) const
  {
    return proj_.closest(p, hint);
  }
  // unit normal of the triangle at position t of the surface's triangle list
  SVector_3 triangle_normal(std::size_t t) const { return brep_->triangle_normal(brep_->surfaces[s_].triangles[t]); }
  // position, in the surface's triangle list, of the triangle closest to p
  std::size_t closest_triangle(const SPoint_3& p) const { return proj_.closest(p).second; }
  // unit normal of the surface (its triangles' orientation) at the point of the surface closest to p
  SVector_3 normal_at(const SPoint_3& p) const
  {
    if(planar_) return normal_;
    return brep_->triangle_normal(brep_->surfaces[s_].triangles[proj_.closest(p).second]);
  }
  double distance(const SPoint_3& p) const { return std::sqrt(CGAL::squared_distance(p, project(p))); }

  // ---- planar chart -----------------------------------------------------------------------
  // Builds the chart on the plane `pl`. Returns false when the projection of the surface's
  // triangles onto the plane is not one-to-one (a triangle flips or degenerates).
  bool build_chart(const Loop_plane_3<SK>& pl)
  {
    plane_ = pl;
    chart_uv_.clear();
    std::vector<std::array<SPoint_2, 3>> uv;
    for(Index f : brep_->surfaces[s_].triangles) {
      const auto& tr = brep_->triangles[f];
      uv.push_back({pl.to_2(brep_->points[tr[0]]), pl.to_2(brep_->points[tr[1]]), pl.to_2(brep_->points[tr[2]])});
    }
    return set_chart(uv);
  }
  // Builds the chart from given chart positions of the corners of each of the surface's
  // triangles (e.g. mean_value_disk_map()); to_chart() then maps a point through the barycentric
  // coordinates of its closest triangle. Returns false when a chart triangle flips or degenerates.
  bool build_chart(const std::vector<std::array<SPoint_2, 3>>& uv)
  {
    chart_uv_ = uv;
    return set_chart(uv) && uv.size() == brep_->surfaces[s_].triangles.size();
  }
  bool has_chart() const { return has_chart_; }
  const Loop_plane_3<SK>& plane() const { return plane_; }
  // +1 when counter-clockwise in the chart is the surface's orientation
  int chart_orientation() const { return chart_orientation_; }
  SPoint_2 to_chart(const SPoint_3& p) const
  {
    if(chart_uv_.empty()) return plane_.to_2(p);
    const auto r = proj_.closest(p);
    const auto& T = proj_.triangle(r.second);
    // barycentric coordinates of the closest point in its triangle, from the sub-areas
    const SVector_3 n = CGAL::cross_product(T[1] - T[0], T[2] - T[0]);
    const double d = n.squared_length();
    double l[3] = {1, 0, 0};
    if(d > 0) {
      l[1] = CGAL::cross_product(r.first - T[0], T[2] - T[0]) * n / d;
      l[2] = CGAL::cross_product(T[1] - T[0], r.first - T[0]) * n / d;
      l[0] = 1 - l[1] - l[2];
    }
    const auto& c = chart_uv_[r.second];
    return SPoint_2(l[0] * c[0].x() + l[1] * c[1].x() + l[2] * c[2].x(), l[0] * c[0].y() + l[1] * c[1].y() + l[2] * c[2].y());
  }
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
  // The chart's triangles and orientation (the sign of most triangles' areas); true when no
  // triangle has the other sign or degenerates (below 1e-12 of the largest area).
  bool set_chart(const std::vector<std::array<SPoint_2, 3>>& uv)
  {
    std::vector<SK::Triangle_3> t2;
    int pos = 0, neg = 0;
    double amax = 0;
    std::vector<double> areas;
    for(const auto& c : uv) {
      const double ar = CGAL::area(c[0], c[1], c[2]);
      areas.push_back(ar);
      amax = (std::max)(amax, std::abs(ar));
      t2.emplace_back(SPoint_3(c[0].x(), c[0].y(), 0), SPoint_3(c[1].x(), c[1].y(), 0), SPoint_3(c[2].x(), c[2].y(), 0));
    }
    for(double ar : areas) {
      if(ar > 1e-12 * amax) ++pos;
      else if(ar < -1e-12 * amax) ++neg;
    }
    chart_orientation_ = pos >= neg ? 1 : -1;
    chart_.build(std::move(t2));
    has_chart_ = true;
    return (pos >= neg ? neg : pos) == 0;
  }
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
  bool planar_ = false;
  SVector_3 normal_;
  std::vector<std::array<SPoint_2, 3>> chart_uv_; // a parameterized chart's triangles, else empty
};

// The distinct corner nodes of a list of quads, each quad's corners as positions in that list,
// and a surface normal per node: the scaled Jacobians of the quads against the normalised sum of
// their corners' normals (quad_surface_normal()) without a normal query per quad corner. The
// closest-point searches of the last take_normals() are kept, so that taking the normals again
// after some nodes moved (smoothing) searches again only where the result can differ.
struct Quad_normal_frame
{
  std::vector<Mesh_node_index> nodes;             // sorted
  std::vector<std::array<std::uint32_t, 4>> local; // per quad
  std::vector<SVector_3> normals;                 // per node

  Quad_normal_frame() = default;
  explicit Quad_normal_frame(const std::vector<Sweep_mesh::Quad>& quads) { set_quads(quads); }
  // binds the frame to `quads` (kept by reference); where their corners are the nodes of the
  // last binding (the same quads turned the other way), the normals and searches are kept
  void set_quads(const std::vector<Sweep_mesh::Quad>& quads)
  {
    quads_ = &quads;
    std::vector<Mesh_node_index> corners;
    for(const auto& q : quads) corners.insert(corners.end(), q.begin(), q.end());
    std::sort(corners.begin(), corners.end());
    corners.erase(std::unique(corners.begin(), corners.end()), corners.end());
    if(corners != nodes) {
      nodes.swap(corners);
      normals.assign(nodes.size(), SVector_3(0, 0, 0));
      hits_.clear();
      at_.clear();
    }
    local.clear();
    local.reserve(quads.size());
    for(const auto& q : quads) {
      std::array<std::uint32_t, 4> l;
      for(int k = 0; k < 4; ++k) l[k] = std::uint32_t(std::lower_bound(nodes.begin(), nodes.end(), q[k]) - nodes.begin());
      local.push_back(l);
    }
  }
  // takes each node's normal from the surface (Meshed_surface_geometry::normal_at()); the
  // nodes go in index order, which follows the mesh closely, so each search starts from the
  // last one's result. A search is a function of its point and its start: taken again with the
  // same geometry, a node at the place of the last take (bit for bit) whose start is the last
  // take's keeps its result, which gives the normals of a fresh take
  template <class Geometry>
  void take_normals(const Sweep_mesh& m, const Geometry& g)
  {
    if(nodes.empty()) return;
    if(g.is_planar()) {
      std::fill(normals.begin(), normals.end(), g.normal_at(m.nodes[nodes.front()]));
      return;
    }
    const bool again = geometry_ == static_cast<const void*>(&g) && hits_.size() == nodes.size();
    geometry_ = &g;
    hits_.resize(nodes.size());
    at_.resize(nodes.size());
    bool same_start = true;  // the start of node k's search is the last take's
    std::pair<SPoint_3, std::size_t> h;
    for(std::size_t k = 0; k < nodes.size(); ++k) {
      const SPoint_3& p = m.nodes[nodes[k]];
      if(again && same_start && same_bits(p, at_[k])) h = hits_[k];
      else {
        h = k == 0 ? g.closest(p) : g.closest(p, h);
        same_start = again && same_bits(h.first, hits_[k].first) && h.second == hits_[k].second;
        hits_[k] = h;
        at_[k] = p;
      }
      normals[k] = g.triangle_normal(h.second);
    }
  }
  // the normalised sum of the normals of quad i's corners
  SVector_3 quad_normal(std::size_t i) const
  {
    SVector_3 n(0, 0, 0);
    for(std::uint32_t k : local[i]) n = n + normals[k];
    const double l = std::sqrt(n.squared_length());
    return l > 0 ? n / l : n;
  }
  double min_quality(const Sweep_mesh& m, std::size_t* folded = nullptr) const
  {
    double q = 1;
    std::size_t nf = 0;
    for(std::size_t i = 0; i < local.size(); ++i) {
      const double j = quad_scaled_jacobian(element_points(m, (*quads_)[i]), quad_normal(i));
      if(j <= 0) ++nf;
      q = (std::min)(q, j);
    }
    if(folded) *folded = nf;
    return local.empty() ? 0 : q;
  }

private:
  static bool same_bits(const SPoint_3& a, const SPoint_3& b)
  {
    for(int i = 0; i < 3; ++i) {
      const double x = a[i], y = b[i];
      if(std::memcmp(&x, &y, sizeof(double)) != 0) return false;
    }
    return true;
  }

  const std::vector<Sweep_mesh::Quad>* quads_ = nullptr;
  const void* geometry_ = nullptr;                     // of the kept searches
  std::vector<std::pair<SPoint_3, std::size_t>> hits_; // the last take's search per node
  std::vector<SPoint_3> at_;                           // and the node's place then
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
// The surface normals are taken once per node (each node is a corner of up to four quads).
inline double min_quad_quality(const Sweep_mesh& m, const std::vector<Sweep_mesh::Quad>& quads, const Meshed_surface_geometry& g,
                               std::size_t* folded = nullptr)
{
  Quad_normal_frame f(quads);
  f.take_normals(m, g);
  return f.min_quality(m, folded);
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
