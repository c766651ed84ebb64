// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_INTERNAL_BUILD_BREP_FROM_SOUP_H
#define CGAL_SWEEP_INTERNAL_BUILD_BREP_FROM_SOUP_H

// The one place where topology is derived from triangles: every reader (gmsh files, the gmsh
// API, CGAL face graphs) fills a Triangle_soup and calls build_brep_from_soup().

#include <CGAL_sweep/Error.h>
#include <CGAL_sweep/Faceted_brep.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <numeric>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep {

/// Input of the B-rep builder: a triangle soup with a surface id per triangle, plus what a
/// reader may know beyond the triangles.
struct Triangle_soup
{
  std::vector<Faceted_brep::Point_3> points;
  std::vector<std::array<Node_index, 3>> triangles;
  std::vector<int> triangle_surface_id;
  /// Optional: a name per triangle for messages (gmsh element tags); empty means "index + 1".
  std::vector<long> triangle_tag;
  /// Optional: per node, the id of an input vertex (gmsh point) placed there, 0 if none.
  std::vector<int> node_vertex_id;
  /// Optional: mesh edges with the id of the input curve they lie on (gmsh line elements).
  std::vector<std::pair<std::array<Node_index, 2>, int>> curve_edges;
  /// Optional: volumes as (id, surface ids). Empty: one volume per connected set of surfaces.
  std::vector<std::pair<int, std::vector<int>>> volumes;
  /// Optional: per node, a name for messages (gmsh node tags); empty means "index + 1".
  std::vector<long> node_tag;
  std::string source_name;
  /// How triangles are called in messages ("triangle" for gmsh elements, "face" for face graphs).
  std::string element_word = "triangle";
};

namespace internal {

inline double corner_angle(const Faceted_brep::Point_3& p, const Faceted_brep::Point_3& a,
                           const Faceted_brep::Point_3& b)
{
  Faceted_brep::Vector_3 u = a - p, v = b - p;
  double c = CGAL::cross_product(u, v).squared_length();
  return std::atan2(std::sqrt(c), u * v);
}

class Brep_builder
{
  typedef Faceted_brep::Point_3 Point_3;

public:
  explicit Brep_builder(Triangle_soup& soup) : in(soup) {}

  Faceted_brep run()
  {
    out.source_name = in.source_name;
    check_input();
    make_surfaces();
    build_stars();
    match_edges();
    make_curves();
    make_loops();
    make_volumes();
    out.points = std::move(in.points);
    out.triangles = std::move(in.triangles);
    return std::move(out);
  }

private:
  Triangle_soup& in;
  Faceted_brep out;
  // node -> outgoing half-edges (CSR), with their heads stored alongside for cache-friendly scans;
  // every triangle at a node has exactly one half-edge leaving it
  std::vector<std::uint32_t> out_offset, out_he, out_head;
  static constexpr std::uint32_t no_twin = 0xffffffffu;
  std::vector<std::uint32_t> twin;        // half-edge -> opposite half-edge in the same surface, no_twin on features
  std::vector<std::uint32_t> he_feature;  // half-edge -> feature edge + 1, 0 if interior
  struct Feature_edge
  {
    Node_index a, b;
    std::vector<Index> half_edges;  // one per surface, sorted by surface index
    std::vector<Index> surfaces;
    Index curve = invalid_index, position = 0;
  };
  std::vector<Feature_edge> features;
  std::vector<Index> tri_surface;

  [[noreturn]] void fail(const std::string& what) const { throw Input_error(what, in.source_name); }

  std::string tri_name(Index t) const
  {
    return in.element_word + " " + std::to_string(in.triangle_tag.empty() ? long(t + 1) : in.triangle_tag[t]);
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
    for(std::size_t t = 0; t < in.triangles.size(); ++t) {
      const auto& tr = in.triangles[t];
      for(int k = 0; k < 3; ++k)
        if(tr[k] >= n) fail(tri_name(t) + " refers to a node that does not exist");
      if(tr[0] == tr[1] || tr[1] == tr[2] || tr[2] == tr[0])
        fail("degenerate " + tri_name(t) + " on surface " + std::to_string(in.triangle_surface_id[t]) +
             ": a node is repeated");
      const Point_3 &a = in.points[tr[0]], &b = in.points[tr[1]], &c = in.points[tr[2]];
      double area2 = CGAL::cross_product(b - a, c - a).squared_length();
      double scale = (std::max)({(b - a).squared_length(), (c - a).squared_length(), (c - b).squared_length()});
      if(!(area2 > 1e-24 * scale * scale))
        fail("degenerate " + tri_name(t) + " on surface " + std::to_string(in.triangle_surface_id[t]) +
             ": zero area");
    }
  }

  void make_surfaces()
  {
    std::vector<int> ids = in.triangle_surface_id;
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    out.surfaces.resize(ids.size());
    std::unordered_map<int, Index> index_of;
    for(Index i = 0; i < ids.size(); ++i) {
      out.surfaces[i].id = ids[i];
      index_of[ids[i]] = i;
    }
    tri_surface.resize(in.triangles.size());
    std::vector<std::size_t> count(ids.size(), 0);
    for(std::size_t t = 0; t < in.triangles.size(); ++t) {
      Index s = (ids.size() == 1) ? 0 : index_of[in.triangle_surface_id[t]];
      tri_surface[t] = s;
      ++count[s];
    }
    for(Index s = 0; s < ids.size(); ++s) out.surfaces[s].triangles.reserve(count[s]);
    for(std::size_t t = 0; t < in.triangles.size(); ++t) out.surfaces[tri_surface[t]].triangles.push_back(t);
    out.triangle_surface = tri_surface;
  }

  void build_stars()
  {
    const std::size_t n = in.points.size();
    if(3 * in.triangles.size() >= no_twin) fail("too many triangles");
    out_offset.assign(n + 1, 0);
    for(const auto& tr : in.triangles)
      for(int k = 0; k < 3; ++k) ++out_offset[tr[k] + 1];
    for(std::size_t i = 0; i < n; ++i) out_offset[i + 1] += out_offset[i];
    out_he.resize(out_offset[n]);
    out_head.resize(out_offset[n]);
    std::vector<std::uint32_t> fill(out_offset.begin(), out_offset.end() - 1);
    for(Index t = 0; t < in.triangles.size(); ++t)
      for(int k = 0; k < 3; ++k) {
        std::uint32_t at = fill[in.triangles[t][k]]++;
        out_he[at] = std::uint32_t(3 * t + k);
        out_head[at] = in.triangles[t][(k + 1) % 3];
      }
  }

  Node_index tail(Index h) const { return in.triangles[h / 3][h % 3]; }
  Node_index head(Index h) const { return in.triangles[h / 3][(h % 3 + 1) % 3]; }
  static Index next(Index h) { return 3 * (h / 3) + (h % 3 + 1) % 3; }

  void match_edges()
  {
    const Index nh = 3 * in.triangles.size();
    twin.assign(nh, no_twin);
    he_feature.assign(nh, 0);
    std::vector<Index> group;
    for(Index h = 0; h < nh; ++h) {
      if(twin[h] != no_twin) continue;  // matched from its twin
      Node_index a = tail(h), b = head(h);
      // half-edges a->b (same direction) and b->a (opposite) on this edge
      group.clear();
      group.push_back(h);
      bool first = true;
      for(std::uint32_t i = out_offset[a]; i < out_offset[a + 1]; ++i)
        if(out_head[i] == b && out_he[i] != h) {
          group.push_back(out_he[i]);
          first = first && out_he[i] > h;
        }
      for(std::uint32_t i = out_offset[b]; i < out_offset[b + 1]; ++i)
        if(out_head[i] == a) {
          group.push_back(out_he[i]);
          first = first && out_he[i] > h;
        }
      if(!first) continue;  // handled from the smallest half-edge of the edge
      if(group.size() == 2 && tri_surface[group[0] / 3] == tri_surface[group[1] / 3]) {
        if(tail(group[1]) != b)
          fail("surface " + std::to_string(out.surfaces[tri_surface[h / 3]].id) +
               ": triangles are not consistently oriented at " + edge_name(a, b) + " (" +
               tri_name(group[0] / 3) + ", " + tri_name(group[1] / 3) + ")");
        twin[group[0]] = std::uint32_t(group[1]);
        twin[group[1]] = std::uint32_t(group[0]);
        continue;
      }
      Feature_edge fe;
      fe.a = (std::min)(a, b);
      fe.b = (std::max)(a, b);
      std::sort(group.begin(), group.end(),
                [&](Index x, Index y) { return tri_surface[x / 3] < tri_surface[y / 3]; });
      if(tri_surface[group.front() / 3] == tri_surface[group.back() / 3] && group.size() > 2)
        fail("non-manifold " + edge_name(a, b) + ": " + std::to_string(group.size()) +
             " triangles of surface " + std::to_string(out.surfaces[tri_surface[h / 3]].id) + " share it");
      for(std::size_t i = 0; i < group.size(); ++i) {
        Index s = tri_surface[group[i] / 3];
        if(i > 0 && tri_surface[group[i - 1] / 3] == s)
          fail("non-manifold " + edge_name(a, b) + ": surface " + std::to_string(out.surfaces[s].id) +
               " has " + std::to_string(std::count_if(group.begin(), group.end(), [&](Index g) {
                 return tri_surface[g / 3] == s;
               })) + " triangles there, while other surfaces meet along it too");
        fe.surfaces.push_back(s);
        fe.half_edges.push_back(group[i]);
      }
      for(Index g : group) he_feature[g] = std::uint32_t(features.size() + 1);
      features.push_back(std::move(fe));
    }
  }

  void make_curves()
  {
    const std::size_t n = in.points.size();
    // node -> incident feature edges (CSR over the nodes that have some)
    std::vector<std::uint32_t> off(n + 1, 0);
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
    std::vector<Index> vertex_of(n, invalid_index);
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

  void make_loops()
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
        if(he_feature[oh]) { next_boundary[bi] = oh; break; }
        if(twin[oh] == no_twin || --guard == 0)
          fail("surface " + std::to_string(out.surfaces[tri_surface[h / 3]].id) +
               ": cannot walk around node " + node_name(b) + " (broken triangle fan)");
        cur = Index(twin[oh]);
      }
      head_angle[bi] = angle * 180.0 / CGAL_PI;
      if(at_vertex) head_normal[h] = normal;
    }
    std::vector<char> done(boundary.size(), 0);
    for(Index s = 0; s < out.surfaces.size(); ++s) {
      for(Index t : out.surfaces[s].triangles)
        for(int k = 0; k < 3; ++k) {
          Index h0 = 3 * t + k;
          if(!he_feature[h0] || done[b_index.at(h0)]) continue;
          // collect the cycle
          std::vector<Index> cycle;
          Index h = h0;
          do {
            std::uint32_t bi = b_index.at(h);
            if(done[bi])
              fail("surface " + std::to_string(out.surfaces[s].id) + ": boundary loops cross at node " +
                   node_name(tail(h)));
            done[bi] = 1;
            cycle.push_back(h);
            h = next_boundary[bi];
          } while(h != h0);
          // rotate so the cycle starts at a vertex
          std::size_t start = 0;
          while(start < cycle.size() && !is_brep_vertex(tail(cycle[start]))) ++start;
          if(start == cycle.size())
            fail("surface " + std::to_string(out.surfaces[s].id) + ": a boundary loop has no vertex");
          std::rotate(cycle.begin(), cycle.begin() + start, cycle.end());
          std::vector<double> cycle_angle(cycle.size());
          for(std::size_t i = 0; i < cycle.size(); ++i) cycle_angle[i] = head_angle[b_index.at(cycle[i])];
          correct_vertex_angles(cycle, cycle_angle, head_normal);
          Faceted_brep::Loop loop;
          for(std::size_t i = 0; i < cycle.size(); ++i) {
            Index he = cycle[i];
            if(i == 0 || is_brep_vertex(tail(he))) {
              const Feature_edge& f = features[he_feature[he] - 1];
              const Faceted_brep::Curve& c = out.curves[f.curve];
              bool forward = c.nodes[f.position] == tail(he);
              loop.uses.push_back(Faceted_brep::Curve_use{
                  f.curve, !forward, vertex_at(tail(he)), cycle_angle[(i + cycle.size() - 1) % cycle.size()]});
            }
          }
          out.surfaces[s].loops.push_back(std::move(loop));
        }
    }
  }

  Index curve_of(Index h) const { return features[he_feature[h] - 1].curve; }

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

  void make_volumes()
  {
    const Index ns = out.surfaces.size();
    std::vector<std::pair<int, std::vector<Index>>> vols;
    if(in.volumes.empty()) {
      // one volume per connected set of surfaces (through shared curves)
      std::vector<Index> parent(ns);
      std::iota(parent.begin(), parent.end(), 0);
      std::function<Index(Index)> find = [&](Index x) {
        while(parent[x] != x) x = parent[x] = parent[parent[x]];
        return x;
      };
      for(const Faceted_brep::Curve& c : out.curves)
        for(std::size_t i = 1; i < c.surfaces.size(); ++i) {
          Index a = find(c.surfaces[0]), b = find(c.surfaces[i]);
          if(a != b) parent[(std::max)(a, b)] = (std::min)(a, b);
        }
      std::map<Index, std::vector<Index>> comp;
      for(Index s = 0; s < ns; ++s) comp[find(s)].push_back(s);
      int id = 1;
      for(auto& c : comp) vols.emplace_back(id++, std::move(c.second));
    } else {
      std::vector<int> claims(ns, 0);
      for(const auto& v : in.volumes) {
        std::vector<Index> list;
        for(int sid : v.second) {
          Index s = out.surface_index(sid);
          if(s == invalid_index)
            fail("volume " + std::to_string(v.first) + " refers to surface " + std::to_string(sid) +
                 ", which has no triangles");
          if(std::find(list.begin(), list.end(), s) != list.end())
            fail("volume " + std::to_string(v.first) + " lists surface " + std::to_string(sid) + " twice");
          if(++claims[s] > 2)
            fail("surface " + std::to_string(sid) + " is claimed by more than two volumes (volume " +
                 std::to_string(v.first) + " is the third)");
          list.push_back(s);
        }
        vols.emplace_back(v.first, std::move(list));
      }
    }
    // signed volume contribution of each surface, about the model's centroid
    double cx = 0, cy = 0, cz = 0;
    for(const Point_3& p : in.points) { cx += p.x(); cy += p.y(); cz += p.z(); }
    const double np = double(in.points.size());
    Point_3 o(cx / np, cy / np, cz / np);
    std::vector<double> sv(ns, 0.);
    for(Index t = 0; t < in.triangles.size(); ++t) {
      const auto& tr = in.triangles[t];
      sv[tri_surface[t]] += CGAL::determinant(in.points[tr[0]] - o, in.points[tr[1]] - o, in.points[tr[2]] - o) / 6.;
    }
    // curve -> uses, reset per volume
    struct Use { Index surface; bool reversed; };
    std::vector<std::vector<Use>> uses(out.curves.size());
    for(auto& v : vols) {
      const int vid = v.first;
      std::vector<Index> touched;
      for(Index s : v.second)
        for(const auto& loop : out.surfaces[s].loops)
          for(const auto& u : loop.uses) {
            if(uses[u.curve].empty()) touched.push_back(u.curve);
            uses[u.curve].push_back(Use{s, u.reversed});
          }
      std::sort(touched.begin(), touched.end());
      for(Index c : touched) {
        const auto& us = uses[c];
        if(us.size() == 1)
          fail("volume " + std::to_string(vid) + " is not closed: curve " + std::to_string(out.curves[c].id) +
               " bounds only surface " + std::to_string(out.surfaces[us[0].surface].id) + " of it");
        if(us.size() > 2) {
          std::string list;
          for(const Use& u : us) list += (list.empty() ? "" : ", ") + std::to_string(out.surfaces[u.surface].id);
          fail("volume " + std::to_string(vid) + " is not a 2-manifold: curve " +
               std::to_string(out.curves[c].id) + " bounds " + std::to_string(us.size()) +
               " of its surfaces (" + list + ")");
        }
      }
      // orient by BFS over shared curves
      std::unordered_map<Index, int> orient;
      std::unordered_map<Index, int> comp_of;
      std::vector<double> comp_volume;
      for(Index s0 : v.second) {
        if(orient.count(s0)) continue;
        int comp = int(comp_volume.size());
        comp_volume.push_back(0.);
        std::vector<Index> queue{s0};
        orient[s0] = 1;
        comp_of[s0] = comp;
        for(std::size_t qi = 0; qi < queue.size(); ++qi) {
          Index s = queue[qi];
          for(const auto& loop : out.surfaces[s].loops)
            for(const auto& u : loop.uses) {
              const auto& us = uses[u.curve];
              const Use& other = (us[0].surface == s) ? us[1] : us[0];
              if(other.surface == s) continue;
              // orientations are consistent when the two uses run in opposite directions
              int want = orient[s] * ((u.reversed == other.reversed) ? -1 : 1);
              auto it = orient.find(other.surface);
              if(it == orient.end()) {
                orient[other.surface] = want;
                comp_of[other.surface] = comp;
                queue.push_back(other.surface);
              } else if(it->second != want)
                fail("volume " + std::to_string(vid) + " is not orientable: surfaces " +
                     std::to_string(out.surfaces[s].id) + " and " + std::to_string(out.surfaces[other.surface].id) +
                     " disagree along curve " + std::to_string(out.curves[u.curve].id));
            }
        }
      }
      for(Index s : v.second) comp_volume[comp_of[s]] += orient[s] * sv[s];
      // the component of largest enclosed volume is the outer shell; the others are voids
      std::size_t outer = 0;
      for(std::size_t c = 1; c < comp_volume.size(); ++c)
        if(std::abs(comp_volume[c]) > std::abs(comp_volume[outer])) outer = c;
      Faceted_brep::Volume vol;
      vol.id = vid;
      for(Index s : v.second) {
        int c = comp_of[s];
        double cv = comp_volume[c];
        int sign = ((std::size_t(c) == outer) == (cv > 0)) ? 1 : -1;
        vol.surfaces.push_back(Faceted_brep::Volume_surface{s, orient[s] * sign});
      }
      if(comp_volume[outer] == 0.)
        fail("volume " + std::to_string(vid) + " encloses no volume");
      for(Index c : touched) uses[c].clear();
      out.volumes.push_back(std::move(vol));
    }
    // a surface shared by two volumes must face out of one and into the other
    std::vector<std::pair<Index, int>> seen(ns, {invalid_index, 0});
    for(Index v = 0; v < out.volumes.size(); ++v)
      for(const auto& vs : out.volumes[v].surfaces) {
        auto& sn = seen[vs.surface];
        if(sn.first == invalid_index) sn = {v, vs.orientation};
        else if(sn.second == vs.orientation)
          fail("volumes " + std::to_string(out.volumes[sn.first].id) + " and " + std::to_string(out.volumes[v].id) +
               " overlap: both lie on the same side of their shared surface " + std::to_string(out.surfaces[vs.surface].id));
      }
  }
};

} // namespace internal

/// Builds the faceted B-rep from a triangle soup with surface ids (see Triangle_soup).
/// \throws Input_error when the triangles are not a valid set of closed, orientable volumes:
///         non-finite coordinates, degenerate triangles, non-manifold edges, open volumes.
inline Faceted_brep build_faceted_brep(Triangle_soup& soup)
{
  return internal::Brep_builder(soup).run();
}

} // namespace Sweep
} // namespace CGAL

#endif
