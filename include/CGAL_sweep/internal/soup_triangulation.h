// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_INTERNAL_SOUP_TRIANGULATION_H
#define CGAL_SWEEP_INTERNAL_SOUP_TRIANGULATION_H

// The triangulation of a triangle soup as the B-rep builder sees it: surfaces, the half-edges
// around each node, and the checks and repairs of each surface's triangles (degenerate and folded
// triangles, re-orientation of triangles listed with mixed orientation). A defective surface is
// recorded in Faceted_brep::defects and left out of the half-edge structure; the topology on top
// of it (internal/brep_topology.h) then treats its neighbours' edges there as boundary.

#include <CGAL_sweep/Error.h>
#include <CGAL_sweep/Faceted_brep.h>
#include <CGAL_sweep/Triangle_soup.h>
#include <CGAL_sweep/internal/large_buffer_allocator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep {
namespace internal {

class Soup_triangulation
{
protected:
  typedef Faceted_brep::Point_3 Point_3;
  typedef Faceted_brep::Defect_kind Defect_kind;

  Soup_triangulation(Triangle_soup& soup, Faceted_brep& result)
    : in(soup), out(result), tri_surface(result.triangle_surface)
  {}

  Triangle_soup& in;
  Faceted_brep& out;

  // node -> outgoing half-edges (CSR), with their heads stored alongside for cache-friendly scans;
  // every triangle at a node has exactly one half-edge leaving it
  template <class T>
  using Buffer = std::vector<T, Large_buffer_allocator<T>>;
  Buffer<std::uint32_t> out_offset, out_he;
  struct Star_entry
  {
    Node_index head;        // head of the half-edge
    std::uint32_t surface;  // surface of its triangle
  };
  Buffer<Star_entry> out_star;  // parallel to out_he: an edge is matched without touching the triangles
  static constexpr std::uint32_t no_twin = 0xffffffffu;
  // half-edge -> the opposite half-edge in the same surface, or feature_bit | its feature edge;
  // no_twin while unmatched (and for the triangles of defective surfaces)
  static constexpr std::uint32_t feature_bit = 0x80000000u;
  Buffer<std::uint32_t> link;
  bool has_twin(Index h) const { return (link[h] & feature_bit) == 0; }
  bool is_feature(Index h) const { return link[h] != no_twin && (link[h] & feature_bit) != 0; }
  Index feature_of(Index h) const { return link[h] & ~feature_bit; }
  const std::vector<Index>& tri_surface;  // = out.triangle_surface
  std::vector<char> needs_orientation;  // per surface: found two of its triangles listed in the same direction
  std::vector<char> reoriented;         // per surface: orient_surface() ran

  bool excluded(Index t) const { return out.surfaces[tri_surface[t]].defective; }
  std::string sid(Index s) const { return std::to_string(out.surfaces[s].id); }

  // Records a defect of surface s (the first of each surface rejects it; later ones are not
  // searched for, since the surface is left out from then on).
  void surface_defect(Index s, Defect_kind kind, std::vector<Node_index> nodes, const std::string& what)
  {
    Faceted_brep::Defect d;
    d.kind = kind;
    d.surface = s;
    for(Node_index n : nodes) d.nodes.push_back(in.node_tag.empty() ? long(n + 1) : in.node_tag[n]);
    d.message = "surface " + sid(s) + ": " + what;
    if(kind != Defect_kind::REORIENTED_TRIANGLES) {
      d.message += "; re-mesh finer";
      out.surfaces[s].defective = true;
    }
    out.defects.push_back(std::move(d));
  }

  [[noreturn]] void fail(const std::string& what) const { throw Input_error(what, in.source_name); }

  std::string tri_name(Index t) const
  {
    return in.element_word + " " +
           std::to_string(in.triangle_tag.empty() ? long(t + 1) + in.triangle_tag_offset : in.triangle_tag[t]);
  }
  std::string node_name(Node_index n) const
  {
    return std::to_string(in.node_tag.empty() ? long(n + 1) : in.node_tag[n]);
  }
  std::string edge_name(Node_index a, Node_index b) const
  {
    return "edge (nodes " + node_name(a) + ", " + node_name(b) + ")";
  }

  void check_input()
  {
    if(in.triangle_surface_id.size() != in.triangles.size())
      fail("the number of surface ids (" + std::to_string(in.triangle_surface_id.size()) +
           ") differs from the number of triangles (" + std::to_string(in.triangles.size()) + ")");
    if(in.triangles.empty()) fail("the model has no triangles");
    if(in.points.size() >= std::numeric_limits<Node_index>::max()) fail("too many nodes");
    for(std::size_t i = 0; i < in.points.size(); ++i) {
      const Point_3& p = in.points[i];
      if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
        fail("node " + node_name(Node_index(i)) + " has a non-finite coordinate");
    }
    const std::size_t n = in.points.size();
    for(std::size_t t = 0; t < in.triangles.size(); ++t)
      for(int k = 0; k < 3; ++k)
        if(in.triangles[t][k] >= n) fail(tri_name(t) + " refers to a node that does not exist");
  }

  // A repeated node or a zero area rejects the triangle's surface. Also stores the unit normals
  // (single precision is plenty for the fold test).
  Buffer<std::array<float, 3>> unit_normal;
  void find_degenerate_triangles()
  {
    unit_normal.assign(in.triangles.size(), {0.f, 0.f, 0.f});
    for(std::size_t t = 0; t < in.triangles.size(); ++t) {
      const Index s = tri_surface[t];
      if(out.surfaces[s].defective) continue;
      const auto& tr = in.triangles[t];
      if(tr[0] == tr[1] || tr[1] == tr[2] || tr[2] == tr[0]) {
        surface_defect(s, Defect_kind::ZERO_AREA_TRIANGLE, {tr[0], tr[1], tr[2]},
                       "degenerate " + tri_name(t) + " (a node is repeated)");
        continue;
      }
      const Point_3 &a = in.points[tr[0]], &b = in.points[tr[1]], &c = in.points[tr[2]];
      const Faceted_brep::Vector_3 n = CGAL::cross_product(b - a, c - a);
      double area2 = n.squared_length();
      double scale = (std::max)({(b - a).squared_length(), (c - a).squared_length(), (c - b).squared_length()});
      if(area2 > 0) {
        const double l = std::sqrt(area2);
        unit_normal[t] = {float(n.x() / l), float(n.y() / l), float(n.z() / l)};
      }
      if(!(area2 > 1e-24 * scale * scale))
        surface_defect(s, Defect_kind::ZERO_AREA_TRIANGLE, {tr[0], tr[1], tr[2]},
                       "degenerate " + tri_name(t) + " (zero area, nodes " + node_name(tr[0]) + ", " +
                           node_name(tr[1]) + ", " + node_name(tr[2]) + ")");
    }
  }

  void make_surfaces()
  {
    // the distinct ids, found in runs (readers list a surface's triangles together), sorted
    std::vector<int> ids;
    {
      std::unordered_map<int, char> seen;
      int last = 0;
      for(std::size_t t = 0; t < in.triangle_surface_id.size(); ++t) {
        const int id = in.triangle_surface_id[t];
        if((t > 0 && id == last) || !seen.emplace(id, 1).second) {
          last = id;
          continue;
        }
        last = id;
        ids.push_back(id);
      }
      std::sort(ids.begin(), ids.end());
    }
    out.surfaces.resize(ids.size());
    std::unordered_map<int, Index> index_of;
    for(Index i = 0; i < ids.size(); ++i) {
      out.surfaces[i].id = ids[i];
      index_of[ids[i]] = i;
    }
    std::vector<Index>& ts = out.triangle_surface;  // filled in place: the builder reads it as tri_surface
    ts.resize(in.triangles.size());
    std::vector<std::size_t> count(ids.size(), 0);
    int last_id = ids.front();
    Index last_s = 0;
    for(std::size_t t = 0; t < in.triangles.size(); ++t) {
      const int id = in.triangle_surface_id[t];
      if(id != last_id) {
        last_id = id;
        last_s = index_of[id];
      }
      ts[t] = last_s;
      ++count[last_s];
    }
    for(Index s = 0; s < ids.size(); ++s) out.surfaces[s].triangles.reserve(count[s]);
    for(std::size_t t = 0; t < in.triangles.size(); ++t) out.surfaces[ts[t]].triangles.push_back(t);
    reoriented.assign(ids.size(), 0);
  }

  void build_stars()
  {
    const std::size_t n = in.points.size();
    if(3 * in.triangles.size() >= feature_bit) fail("too many triangles");
    out_offset.assign(n + 1, 0);
    for(Index t = 0; t < in.triangles.size(); ++t)
      if(!excluded(t))
        for(int k = 0; k < 3; ++k) ++out_offset[in.triangles[t][k] + 1];
    for(std::size_t i = 0; i < n; ++i) out_offset[i + 1] += out_offset[i];
    out_he.resize(out_offset[n]);
    out_star.resize(out_offset[n]);
    Buffer<std::uint32_t> fill(out_offset.begin(), out_offset.end() - 1);
    for(Index t = 0; t < in.triangles.size(); ++t)
      for(int k = 0; k < 3 && !excluded(t); ++k) {
        std::uint32_t at = fill[in.triangles[t][k]]++;
        out_he[at] = std::uint32_t(3 * t + k);
        out_star[at] = Star_entry{in.triangles[t][(k + 1) % 3], std::uint32_t(tri_surface[t])};
      }
  }

  Node_index tail(Index h) const { return in.triangles[h / 3][h % 3]; }
  Node_index head(Index h) const { return in.triangles[h / 3][(h % 3 + 1) % 3]; }
  static Index next(Index h) { return 3 * (h / 3) + (h % 3 + 1) % 3; }

  Faceted_brep::Vector_3 triangle_cross(Index t) const
  {
    const auto& tr = in.triangles[t];
    return CGAL::cross_product(in.points[tr[1]] - in.points[tr[0]], in.points[tr[2]] - in.points[tr[0]]);
  }

  // Re-orients the triangles of surface s consistently across its interior edges, as
  // CGAL::Polygon_mesh_processing::orient_polygon_soup() does for a soup: a breadth-first pass
  // per connected part, which keeps the orientation of the larger area. A part that cannot be
  // oriented (a Moebius band) makes the surface defective.
  void orient_surface(Index s)
  {
    const std::vector<Index>& tris = out.surfaces[s].triangles;
    std::unordered_map<Index, signed char> flip;  // triangle -> 0/1, set when reached
    flip.reserve(2 * tris.size());
    std::size_t flipped = 0;
    std::vector<Index> part, queue;
    for(Index t0 : tris) {
      if(flip.count(t0)) continue;
      part.clear();
      queue.assign(1, t0);
      flip[t0] = 0;
      for(std::size_t qi = 0; qi < queue.size(); ++qi) {
        const Index t = queue[qi];
        part.push_back(t);
        for(int k = 0; k < 3; ++k) {
          const Index h = 3 * t + k;
          if(!has_twin(h)) continue;
          const Index u = link[h] / 3;
          const int rel = (tail(link[h]) == tail(h)) ? 1 : 0;  // listed in the same direction
          auto it = flip.find(u);
          if(it == flip.end()) {
            flip[u] = static_cast<signed char>(flip[t] ^ rel);
            queue.push_back(u);
          } else if(it->second != (flip[t] ^ rel)) {
            surface_defect(s, Defect_kind::NOT_ORIENTABLE, {tail(h), head(h)},
                           "its triangles cannot be oriented consistently (non-orientable at " +
                               edge_name(tail(h), head(h)) + ")");
            return;
          }
        }
      }
      double keep = 0, turn = 0;
      for(Index t : part) (flip[t] ? turn : keep) += std::sqrt(triangle_cross(t).squared_length());
      const signed char flip_value = turn > keep ? 0 : 1;
      for(Index t : part)
        if(flip[t] == flip_value) {
          std::swap(in.triangles[t][1], in.triangles[t][2]);
          for(float& x : unit_normal[t]) x = -x;
          ++flipped;
        }
    }
    surface_defect(s, Defect_kind::REORIENTED_TRIANGLES, {},
                   std::to_string(flipped) + " triangle(s) listed against the orientation of the others were re-oriented");
  }

  // Two neighbouring triangles of one surface whose normals are more than 150 degrees apart: the
  // triangulation folds back onto itself (a smooth face meshed this coarsely is not usable either).
  bool find_folds()
  {
    const std::size_t defects_before = out.defects.size();
    const float c = -0.8660254f;  // cos(150 degrees)
    for(Index h = 0; h < link.size(); ++h) {
      if(!has_twin(h) || link[h] < h) continue;
      const Index t = h / 3, u = link[h] / 3;
      const auto &n1 = unit_normal[t], &n2 = unit_normal[u];
      if(n1[0] * n2[0] + n1[1] * n2[1] + n1[2] * n2[2] >= c || out.surfaces[tri_surface[t]].defective) continue;
      surface_defect(tri_surface[t], Defect_kind::FOLDED_TRIANGLE, {tail(h), head(h)},
                     tri_name(t) + " and " + tri_name(u) + " are folded onto each other at " +
                         edge_name(tail(h), head(h)));
    }
    return out.defects.size() != defects_before;
  }

};

} // namespace internal
} // namespace Sweep
} // namespace CGAL

#endif
