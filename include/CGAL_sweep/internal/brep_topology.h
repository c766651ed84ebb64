// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_INTERNAL_BREP_TOPOLOGY_H
#define CGAL_SWEEP_INTERNAL_BREP_TOPOLOGY_H

// First job of build_faceted_brep(): from a triangle soup to surfaces, curves, vertices and
// oriented loops, on the checked triangulation of internal/soup_triangulation.h. A surface whose
// triangulation is unusable is left out of the topology (no loops, on no curve), so that every
// other surface is built as usual.

#include <CGAL_sweep/internal/soup_triangulation.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep {
namespace internal {

inline double corner_angle(const Faceted_brep::Point_3& p, const Faceted_brep::Point_3& a,
                           const Faceted_brep::Point_3& b)
{
  Faceted_brep::Vector_3 u = a - p, v = b - p;
  double c = CGAL::cross_product(u, v).squared_length();
  return std::atan2(std::sqrt(c), u * v);
}

class Brep_topology : private Soup_triangulation
{
public:
  Brep_topology(Triangle_soup& soup, Faceted_brep& result) : Soup_triangulation(soup, result) {}

  /// Fills `out` except its volumes; moves the points and triangles of the soup into it (the
  /// triangles of re-oriented surfaces flipped).
  void run()
  {
    out.source_name = in.source_name;
    check_input();
    make_surfaces();
    find_degenerate_triangles();
    // Each pass either succeeds or finds new defective surfaces (or re-orients some) and starts
    // again without them: a clean model takes one pass.
    for(;;) {
      reset();
      build_stars();
      if(match_edges()) continue;
      if(find_folds()) continue;
      make_curves();
      if(make_loops()) break;
    }
    Buffer<std::array<float, 3>>().swap(unit_normal);
    out.points = std::move(in.points);
    out.triangles = std::move(in.triangles);
  }

private:
  // feature edges: where the set of surfaces changes
  struct Feature_edge
  {
    Node_index a, b;
    std::vector<Index> half_edges;  // one per surface, sorted by surface index
    std::vector<Index> surfaces;
    Index curve = invalid_index, position = 0;
  };
  std::vector<Feature_edge> features;

  void reset()
  {
    features.clear();
    out.curves.clear();
    out.vertices.clear();
    vertex_node_map.clear();
    for(Faceted_brep::Surface& sf : out.surfaces) sf.loops.clear();
    needs_orientation.assign(out.surfaces.size(), 0);
  }

  // Pairs the half-edges of each surface into twins and collects the feature edges (where the
  // surfaces change). Returns true when it found new defective surfaces or re-oriented some: the
  // caller starts again.
  bool match_edges()
  {
    const Index nh = 3 * in.triangles.size();
    link.assign(nh, no_twin);
    const std::size_t defects_before = out.defects.size();
    std::vector<Index> group;
    for(Index h = 0; h < nh; ++h) {
      if(link[h] != no_twin || excluded(h / 3)) continue;  // matched from its twin, or left out
      Node_index a = tail(h), b = head(h);
      // half-edges a->b (same direction) and b->a (opposite) on this edge
      const std::uint32_t sh = std::uint32_t(tri_surface[h / 3]);
      std::uint32_t other = no_twin, n_other = 0, other_surface = 0;
      bool first = true, other_same_direction = false;
      for(std::uint32_t i = out_offset[a]; i < out_offset[a + 1]; ++i)
        if(out_star[i].head == b && out_he[i] != h) {
          other = out_he[i];
          other_surface = out_star[i].surface;
          other_same_direction = true;
          ++n_other;
          first = first && other > h;
        }
      for(std::uint32_t i = out_offset[b]; i < out_offset[b + 1]; ++i)
        if(out_star[i].head == a) {
          other = out_he[i];
          other_surface = out_star[i].surface;
          other_same_direction = false;
          ++n_other;
          first = first && other > h;
        }
      if(!first) continue;  // handled from the smallest half-edge of the edge
      if(n_other == 1 && other_surface == sh) {  // an interior edge of the surface
        if(other_same_direction) needs_orientation[sh] = 1;
        link[h] = other;
        link[other] = std::uint32_t(h);
        continue;
      }
      group.clear();
      group.push_back(h);
      for(std::uint32_t i = out_offset[a]; i < out_offset[a + 1]; ++i)
        if(out_star[i].head == b && out_he[i] != h) group.push_back(out_he[i]);
      for(std::uint32_t i = out_offset[b]; i < out_offset[b + 1]; ++i)
        if(out_star[i].head == a) group.push_back(out_he[i]);
      Feature_edge fe;
      fe.a = (std::min)(a, b);
      fe.b = (std::max)(a, b);
      std::sort(group.begin(), group.end(),
                [&](Index x, Index y) { return tri_surface[x / 3] < tri_surface[y / 3]; });
      bool bad = false;
      for(std::size_t i = 0; i < group.size(); ++i) {
        Index s = tri_surface[group[i] / 3];
        if(i > 0 && tri_surface[group[i - 1] / 3] == s) {
          if(!out.surfaces[s].defective) {
            std::size_t k = std::size_t(std::count_if(group.begin(), group.end(), [&](Index g) { return tri_surface[g / 3] == s; }));
            surface_defect(s, Defect_kind::NON_MANIFOLD_EDGE, {a, b},
                           "non-manifold " + edge_name(a, b) + ": " +
                               (k == group.size() ? std::to_string(k) + " of its triangles share it"
                                                  : std::to_string(k) + " of its triangles meet there, and other surfaces too") +
                               " (the triangulation folds onto itself)");
          }
          bad = true;
          continue;
        }
        fe.surfaces.push_back(s);
        fe.half_edges.push_back(group[i]);
      }
      if(bad) continue;
      for(Index g : group) link[g] = feature_bit | std::uint32_t(features.size());
      features.push_back(std::move(fe));
    }
    if(out.defects.size() != defects_before) return true;
    bool flipped = false;
    for(Index s = 0; s < out.surfaces.size(); ++s)
      if(needs_orientation[s]) {
        if(reoriented[s])  // cannot happen after a successful pass; a guard against looping
          surface_defect(s, Defect_kind::NOT_ORIENTABLE, {}, "its triangles cannot be oriented consistently");
        else
          orient_surface(s);
        reoriented[s] = 1;
        flipped = true;
      }
    return flipped;
  }


  void make_curves()
  {
    const std::size_t n = in.points.size();
    // node -> incident feature edges (CSR over the nodes that have some)
    Buffer<std::uint32_t> off(n + 1, 0);
    for(const Feature_edge& f : features) {
      ++off[f.a + 1];
      ++off[f.b + 1];
    }
    for(std::size_t i = 0; i < n; ++i) off[i + 1] += off[i];
    std::vector<std::uint32_t> adj(off[n]);
    {
      std::vector<std::uint32_t> fill(off.begin(), off.end() - 1);
      for(std::uint32_t e = 0; e < features.size(); ++e) {
        adj[fill[features[e].a]++] = e;
        adj[fill[features[e].b]++] = e;
      }
    }
    Buffer<Index> vertex_of(n, invalid_index);
    auto is_vertex_node = [&](Node_index v) {
      std::uint32_t d = off[v + 1] - off[v];
      if(d == 0) return false;
      if(d != 2) return true;
      if(!in.node_vertex_id.empty() && in.node_vertex_id[v] != 0) return true;
      return features[adj[off[v]]].surfaces != features[adj[off[v] + 1]].surfaces;
    };
    auto add_vertex = [&](Node_index v) {
      vertex_of[v] = out.vertices.size();
      out.vertices.push_back(Faceted_brep::Vertex{0, v});
    };
    for(Node_index v = 0; v < n; ++v)
      if(is_vertex_node(v)) add_vertex(v);

    auto walk = [&](Node_index start, std::uint32_t e0) {
      Faceted_brep::Curve c;
      c.id = 0;
      c.surfaces = features[e0].surfaces;
      c.source_vertex = vertex_of[start];
      c.nodes.push_back(start);
      Node_index v = start;
      std::uint32_t e = e0;
      const Index ci = out.curves.size();
      for(;;) {
        Feature_edge& f = features[e];
        f.curve = ci;
        f.position = c.nodes.size() - 1;
        Node_index w = (f.a == v) ? f.b : f.a;
        c.nodes.push_back(w);
        v = w;
        if(vertex_of[v] != invalid_index) break;
        // degree 2 and same surfaces: continue on the other feature edge
        std::uint32_t e1 = adj[off[v]], e2 = adj[off[v] + 1];
        e = (e1 == e) ? e2 : e1;
        if(features[e].curve != invalid_index) break;  // safety
      }
      c.target_vertex = vertex_of[v];
      out.curves.push_back(std::move(c));
    };
    for(std::uint32_t e = 0; e < features.size(); ++e) {
      if(features[e].curve != invalid_index) continue;
      const Feature_edge& f = features[e];
      if(vertex_of[f.a] != invalid_index) walk(f.a, e);
      else if(vertex_of[f.b] != invalid_index) walk(f.b, e);
    }
    // Closed curves without a vertex: one vertex at the input's vertex if any, else the lowest node.
    for(std::uint32_t e = 0; e < features.size(); ++e) {
      if(features[e].curve != invalid_index) continue;
      Node_index best = features[e].a;
      std::uint32_t best_edge = e;
      Node_index v = features[e].a;
      std::uint32_t cur = e;
      do {
        const Feature_edge& f = features[cur];
        Node_index w = (f.a == v) ? f.b : f.a;
        if(w < best) { best = w; }
        std::uint32_t e1 = adj[off[w]], e2 = adj[off[w] + 1];
        cur = (e1 == cur) ? e2 : e1;
        v = w;
      } while(cur != e);
      for(std::uint32_t i = off[best]; i < off[best + 1]; ++i) best_edge = adj[i];
      add_vertex(best);
      walk(best, best_edge);
    }
    // edge triangles
    for(Faceted_brep::Curve& c : out.curves) c.edge_triangles.resize(c.nodes.size() - 1);
    for(const Feature_edge& f : features) {
      auto& et = out.curves[f.curve].edge_triangles[f.position];
      for(Index h : f.half_edges) et.push_back(h / 3);
    }
    // angle-weighted normals of each surface at each curve node
    for(Faceted_brep::Curve& c : out.curves) {
      c.node_normals.assign(c.nodes.size(), std::vector<Faceted_brep::Vector_3>(c.surfaces.size(), Faceted_brep::Vector_3(0, 0, 0)));
      for(std::size_t k = 0; k < c.nodes.size(); ++k) {
        Node_index v = c.nodes[k];
        for(std::uint32_t i = out_offset[v]; i < out_offset[v + 1]; ++i) {
          Index t = out_he[i] / 3;
          auto it = std::find(c.surfaces.begin(), c.surfaces.end(), tri_surface[t]);
          if(it == c.surfaces.end()) continue;
          const auto& tr = in.triangles[t];
          int kv = tr[0] == v ? 0 : tr[1] == v ? 1 : 2;
          const Point_3 &p = in.points[v], &a = in.points[tr[(kv + 1) % 3]], &b = in.points[tr[(kv + 2) % 3]];
          Faceted_brep::Vector_3 n = CGAL::cross_product(a - p, b - p);
          double l = std::sqrt(n.squared_length());
          if(l > 0) c.node_normals[k][std::size_t(it - c.surfaces.begin())] = c.node_normals[k][std::size_t(it - c.surfaces.begin())] + n * (corner_angle(p, a, b) / l);
        }
        for(auto& n : c.node_normals[k]) {
          double l = std::sqrt(n.squared_length());
          if(l > 0) n = n / l;
        }
      }
    }
    assign_ids();
  }

  void assign_ids()
  {
    // vertices
    int max_id = 0;
    for(int id : in.node_vertex_id) max_id = (std::max)(max_id, id);
    std::unordered_map<int, int> used;
    for(Faceted_brep::Vertex& v : out.vertices) {
      int id = in.node_vertex_id.empty() ? 0 : in.node_vertex_id[v.node];
      if(id > 0 && used.emplace(id, 1).second) v.id = id;
      else v.id = 0;
    }
    int next = in.node_vertex_id.empty() ? 1 : max_id + 1;
    for(Faceted_brep::Vertex& v : out.vertices)
      if(v.id == 0) v.id = next++;
    // curves: majority id of their edges
    if(in.curve_edges.empty()) {
      for(Index i = 0; i < out.curves.size(); ++i) out.curves[i].id = int(i + 1);
      return;
    }
    std::unordered_map<std::uint64_t, int> edge_id;
    edge_id.reserve(in.curve_edges.size() * 2);
    int max_curve = 0;
    for(const auto& ce : in.curve_edges) {
      Node_index a = (std::min)(ce.first[0], ce.first[1]), b = (std::max)(ce.first[0], ce.first[1]);
      edge_id[(std::uint64_t(a) << 32) | b] = ce.second;
      max_curve = (std::max)(max_curve, ce.second);
    }
    used.clear();
    for(Faceted_brep::Curve& c : out.curves) {
      std::map<int, int> votes;
      for(std::size_t k = 0; k + 1 < c.nodes.size(); ++k) {
        Node_index a = (std::min)(c.nodes[k], c.nodes[k + 1]), b = (std::max)(c.nodes[k], c.nodes[k + 1]);
        auto it = edge_id.find((std::uint64_t(a) << 32) | b);
        if(it != edge_id.end()) ++votes[it->second];
      }
      int best = 0, best_votes = 0;
      for(const auto& vo : votes)
        if(vo.second > best_votes) { best = vo.first; best_votes = vo.second; }
      c.id = (best > 0 && used.emplace(best, 1).second) ? best : 0;
    }
    int nc = max_curve + 1;
    for(Faceted_brep::Curve& c : out.curves)
      if(c.id == 0) c.id = nc++;
  }

  // Returns false when a surface's boundary cannot be walked (it is then defective: start again).
  bool make_loops()
  {
    // boundary half-edges (on feature edges), numbered compactly: b_index[h]
    std::vector<Index> boundary;
    for(const Feature_edge& f : features) boundary.insert(boundary.end(), f.half_edges.begin(), f.half_edges.end());
    std::sort(boundary.begin(), boundary.end());
    std::unordered_map<Index, std::uint32_t> b_index;
    b_index.reserve(2 * boundary.size());
    for(std::uint32_t i = 0; i < boundary.size(); ++i) b_index[boundary[i]] = i;
    std::vector<double> head_angle(boundary.size(), 0.);
    std::vector<Index> next_boundary(boundary.size(), invalid_index);
    std::unordered_map<Index, Faceted_brep::Vector_3> head_normal;  // at B-rep vertices only
    // Fan walk around the head of each boundary half-edge inside its surface: finds the next
    // boundary half-edge and the surface's interior angle at that corner.
    for(std::uint32_t bi = 0; bi < boundary.size(); ++bi) {
      const Index h = boundary[bi];
      Node_index b = head(h);
      double angle = 0;
      const bool at_vertex = is_brep_vertex(b);
      Faceted_brep::Vector_3 normal(0, 0, 0);
      Index cur = h;
      std::size_t guard = out_offset[b + 1] - out_offset[b] + 1;
      for(;;) {
        const auto& tr = in.triangles[cur / 3];
        int kb = (cur % 3 + 1) % 3;
        angle += corner_angle(in.points[b], in.points[tr[(kb + 1) % 3]], in.points[tr[(kb + 2) % 3]]);
        if(at_vertex)
          normal = normal + CGAL::cross_product(in.points[tr[(kb + 1) % 3]] - in.points[b],
                                                in.points[tr[(kb + 2) % 3]] - in.points[b]);
        Index oh = next(cur);
        if(is_feature(oh)) { next_boundary[bi] = oh; break; }
        if(!has_twin(oh) || --guard == 0) {
          surface_defect(tri_surface[h / 3], Defect_kind::NON_MANIFOLD_VERTEX, {b},
                         "cannot walk around node " + node_name(b) + " (broken triangle fan)");
          return false;
        }
        cur = Index(link[oh]);
      }
      head_angle[bi] = angle * 180.0 / CGAL_PI;
      if(at_vertex) head_normal[h] = normal;
    }
    std::vector<char> done(boundary.size(), 0);
    for(Index s = 0; s < out.surfaces.size(); ++s) {
      for(Index t : out.surfaces[s].triangles)
        for(int k = 0; k < 3; ++k) {
          Index h0 = 3 * t + k;
          if(!is_feature(h0) || done[b_index.at(h0)]) continue;
          // collect the cycle
          std::vector<Index> cycle;
          Index h = h0;
          do {
            std::uint32_t bi = b_index.at(h);
            if(done[bi]) {
              surface_defect(s, Defect_kind::NON_MANIFOLD_VERTEX, {tail(h)},
                             "its boundary loops cross at node " + node_name(tail(h)));
              return false;
            }
            done[bi] = 1;
            cycle.push_back(h);
            h = next_boundary[bi];
          } while(h != h0);
          // rotate so the cycle starts at a vertex
          std::size_t start = 0;
          while(start < cycle.size() && !is_brep_vertex(tail(cycle[start]))) ++start;
          if(start == cycle.size()) {
            surface_defect(s, Defect_kind::NON_MANIFOLD_VERTEX, {tail(cycle[0])},
                           "a boundary loop through node " + node_name(tail(cycle[0])) + " has no vertex");
            return false;
          }
          std::rotate(cycle.begin(), cycle.begin() + start, cycle.end());
          std::vector<double> cycle_angle(cycle.size());
          for(std::size_t i = 0; i < cycle.size(); ++i) cycle_angle[i] = head_angle[b_index.at(cycle[i])];
          correct_vertex_angles(cycle, cycle_angle, head_normal);
          Faceted_brep::Loop loop;
          for(std::size_t i = 0; i < cycle.size(); ++i) {
            Index he = cycle[i];
            if(i == 0 || is_brep_vertex(tail(he))) {
              const Feature_edge& f = features[feature_of(he)];
              const Faceted_brep::Curve& c = out.curves[f.curve];
              bool forward = c.nodes[f.position] == tail(he);
              loop.uses.push_back(Faceted_brep::Curve_use{
                  f.curve, !forward, vertex_at(tail(he)), cycle_angle[(i + cycle.size() - 1) % cycle.size()]});
            }
          }
          out.surfaces[s].loops.push_back(std::move(loop));
        }
    }
    return true;
  }

  Index curve_of(Index h) const { return features[feature_of(h)].curve; }

  // Tangent at p0 of the polyline p0, p1, p2 (quadratic through the three points); the chord
  // p0 p1 when there is no p2.
  static Faceted_brep::Vector_3 polyline_tangent(const Point_3& p0, const Point_3& p1, const Point_3* p2)
  {
    Faceted_brep::Vector_3 d1 = p1 - p0;
    if(!p2) return d1;
    double h1 = std::sqrt(d1.squared_length()), h2 = std::sqrt((*p2 - p1).squared_length());
    if(!(h1 > 0) || !(h2 > 0)) return d1;
    return d1 * ((h1 + h2) / (h1 * h2)) - (*p2 - p0) * (h1 / (h2 * (h1 + h2)));
  }
  static double signed_angle(const Faceted_brep::Vector_3& from, const Faceted_brep::Vector_3& to,
                             const Faceted_brep::Vector_3& n)
  {
    return std::atan2(n * CGAL::cross_product(from, to), from * to);
  }

  // The fan sum measures the angle between the first chords of the two curves at a vertex; on a
  // curved curve the chord leaves the vertex at half the segment's turning angle from the
  // tangent (a circle meshed with 5 segments would give a hole loop vertex of 252 degrees
  // instead of 180). Replace the chords by second-order tangents of the polylines.
  void correct_vertex_angles(const std::vector<Index>& cycle, std::vector<double>& cycle_angle,
                             const std::unordered_map<Index, Faceted_brep::Vector_3>& head_normal)
  {
    const std::size_t n = cycle.size();
    for(std::size_t i = 0; i < n; ++i) {
      Index out_he = cycle[i], in_he = cycle[(i + n - 1) % n];
      Node_index v = tail(out_he);
      if(!is_brep_vertex(v)) continue;
      auto it = head_normal.find(in_he);
      if(it == head_normal.end()) continue;
      double nl = std::sqrt(it->second.squared_length());
      if(!(nl > 0)) continue;
      const Faceted_brep::Vector_3 nrm = it->second / nl;
      // outgoing: v -> head(out_he) -> head(cycle[i+1]) if on the same curve
      Index out2 = cycle[(i + 1) % n];
      const Point_3 *p2o = nullptr, *p2i = nullptr;
      if(n > 1 && curve_of(out2) == curve_of(out_he) && !is_brep_vertex(head(out_he))) p2o = &in.points[head(out2)];
      Index in2 = cycle[(i + n - 2) % n];
      if(n > 1 && curve_of(in2) == curve_of(in_he) && !is_brep_vertex(tail(in_he))) p2i = &in.points[tail(in2)];
      const Point_3& pv = in.points[v];
      Faceted_brep::Vector_3 c_out = in.points[head(out_he)] - pv, c_in = in.points[tail(in_he)] - pv;
      Faceted_brep::Vector_3 t_out = polyline_tangent(pv, in.points[head(out_he)], p2o);
      Faceted_brep::Vector_3 t_in = polyline_tangent(pv, in.points[tail(in_he)], p2i);
      double d_out = signed_angle(c_out, t_out, nrm), d_in = signed_angle(c_in, t_in, nrm);
      const std::size_t ip = (i + n - 1) % n;  // cycle_angle[ip] is the angle at the head of in_he
      double corrected = cycle_angle[ip] + (d_in - d_out) * 180.0 / CGAL_PI;
      if(corrected > 0 && corrected < 360.0 + 1e-9) cycle_angle[ip] = corrected;
    }
  }

  std::unordered_map<Node_index, Index> vertex_node_map;
  bool is_brep_vertex(Node_index n)
  {
    if(vertex_node_map.empty())
      for(Index i = 0; i < out.vertices.size(); ++i) vertex_node_map[out.vertices[i].node] = i;
    return vertex_node_map.count(n) != 0;
  }
  Index vertex_at(Node_index n) { return vertex_node_map.at(n); }
};

} // namespace internal
} // namespace Sweep
} // namespace CGAL

#endif
