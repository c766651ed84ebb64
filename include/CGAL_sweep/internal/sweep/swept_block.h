// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_INTERNAL_SWEEP_SWEPT_BLOCK_H
#define CGAL_SWEEP_INTERNAL_SWEEP_SWEPT_BLOCK_H

/// \file swept_block.h
/// The hexahedra of one swept volume before they join the mesh: node layers 0..n over the source
/// quads (hexahedron (k, q) = source quad q on node layer k below, on layer k+1 above), the
/// positions of the new interior nodes, the validity check (every corner Jacobian positive) and
/// the repair of inverted hexahedra by local untangling of the interior nodes of a layer against
/// its two neighbour layers (node by node, maximising the smallest scaled Jacobian of the
/// hexahedra around the node; a local version of the optimisation-based untangling of Knupp 2001,
/// "Hexahedral and tetrahedral mesh untangling").

#include <CGAL_sweep/internal/sweep/sweep_layers.h>
#include <CGAL_sweep/mesh_quality.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Sweep {
namespace internal {

class Swept_block
{
public:
  typedef Sweep_mesh::Point_3 Point_3;
  typedef Faceted_brep::Vector_3 Vector_3;

  Swept_block(const Sweep_mesh& m, const Sweep_layers& l) : mesh(&m), L(&l)
  {
    ni = L->number_of_interior_nodes();
    nb = L->number_of_boundary_nodes;
    n = L->number_of_layers;
    // Source node -> quads (CSR).
    adj_begin.assign(L->source_nodes.size() + 1, 0);
    for(const auto& q : L->source_quads)
      for(auto s : q) ++adj_begin[s + 1];
    for(std::size_t i = 1; i < adj_begin.size(); ++i) adj_begin[i] += adj_begin[i - 1];
    adj.resize(adj_begin.back());
    std::vector<std::uint32_t> fill(adj_begin.begin(), adj_begin.end() - 1);
    for(std::uint32_t qi = 0; qi < L->source_quads.size(); ++qi)
      for(auto s : L->source_quads[qi]) adj[fill[s]++] = qi;
  }

  const Sweep_mesh* mesh;
  const Sweep_layers* L;
  std::size_t ni = 0, nb = 0, n = 0;
  /// Interior node j of node layer k (0 < k < n) at `interior[(k - 1) * ni + j]`: storage the
  /// caller provides (`number_of_interior_points()` points), e.g. the mesh's own node array.
  Point_3* interior = nullptr;
  std::size_t number_of_interior_points() const { return ni * (n > 0 ? n - 1 : 0); }
  /// True when the source quads face away from the volume: the hexahedra take them reversed.
  bool flip = false;
  std::vector<std::uint32_t> adj_begin, adj;

  bool movable(std::size_t k, std::uint32_t s) const { return s >= nb && k > 0 && k < n; }
  Point_3& interior_point(std::size_t k, std::uint32_t s) { return interior[(k - 1) * ni + (s - nb)]; }

  const Point_3& point(std::size_t k, std::uint32_t s) const
  {
    if(s < nb) return mesh->nodes[L->boundary_node(k, s)];
    if(k == 0) return mesh->nodes[L->source_nodes[s]];
    if(k == n) return mesh->nodes[L->target_interior[s - nb]];
    return interior[(k - 1) * ni + (s - nb)];
  }

  /// Source quad `q` in the corner order of the hexahedra's bottom face.
  std::array<std::uint32_t, 4> quad(std::size_t q) const
  {
    const auto& a = L->source_quads[q];
    return flip ? std::array<std::uint32_t, 4>{{a[0], a[3], a[2], a[1]}} : a;
  }

  std::array<Point_3, 8> hex_points(std::size_t k, std::size_t q) const
  {
    const auto c = quad(q);
    std::array<Point_3, 8> x;
    for(int i = 0; i < 4; ++i) {
      x[i] = point(k, c[i]);
      x[i + 4] = point(k + 1, c[i]);
    }
    return x;
  }

  std::size_t number_of_hexahedra() const { return n * L->source_quads.size(); }

  /// Sum over the source quads of (quad area vector) . (displacement to the first layer): positive
  /// when the source quads, as given, face into the volume.
  double orientation_vote() const
  {
    double s = 0;
    for(const auto& q : L->source_quads) {
      Vector_3 a(0, 0, 0), d(0, 0, 0);
      for(int i = 0; i < 4; ++i) {
        a = a + CGAL::cross_product(point(0, q[i]) - CGAL::ORIGIN, point(0, q[(i + 1) % 4]) - CGAL::ORIGIN);
        d = d + (point(1, q[i]) - point(0, q[i]));
      }
      s += a * d;
    }
    return s;
  }

  // --- Untangling ---------------------------------------------------------------------------

  /// The quality values of the hexahedra around node (k, s) with the node at `y`: with `scaled`,
  /// the scaled Jacobian of each hexahedron; otherwise the corner Jacobians that depend on the
  /// node, divided by len^3 (each is an affine function of `y`, so their minimum is concave).
  void node_values(std::size_t k, std::uint32_t s, const Point_3& y, bool scaled, double len, std::vector<double>& v) const
  {
    v.clear();
    const auto& frames = hex_corner_frames();
    const double l3 = len * len * len;
    for(std::size_t h = k - 1; h <= k; ++h)
      for(std::uint32_t a = adj_begin[s]; a < adj_begin[s + 1]; ++a) {
        std::array<Point_3, 8> p = hex_points(h, adj[a]);
        const auto c = quad(adj[a]);
        int at = -1;
        for(int i = 0; i < 4; ++i)
          if(c[std::size_t(i)] == s) at = h == k ? i : i + 4;
        p[std::size_t(at)] = y;
        if(scaled) { v.push_back(hex_scaled_jacobian(p)); continue; }
        for(const auto& f : frames)
          if(f[0] == at || f[1] == at || f[2] == at || f[3] == at)
            v.push_back(CGAL::determinant(p[std::size_t(f[1])] - p[std::size_t(f[0])], p[std::size_t(f[2])] - p[std::size_t(f[0])],
                                          p[std::size_t(f[3])] - p[std::size_t(f[0])]) / l3);
      }
  }

  /// Smallest scaled Jacobian of the hexahedra around node (k, s) with the node at `x`.
  double node_quality(std::size_t k, std::uint32_t s, const Point_3& x) const
  {
    std::vector<double> v;
    node_values(k, s, x, true, 1., v);
    return *std::min_element(v.begin(), v.end());
  }

  /// Moves node (k, s) to raise the smallest value around it: first, while a corner Jacobian around
  /// it is not positive, the smallest corner Jacobian (untangling: a concave objective), then the
  /// smallest scaled Jacobian. Steepest ascent on a soft minimum (gradient by central differences),
  /// a step accepted only when the true minimum grows, the softness reduced when no step is found.
  /// Returns the smallest scaled Jacobian around the node.
  double optimise_node(std::size_t k, std::uint32_t s)
  {
    Point_3& x = interior_point(k, s);
    // Length scale: mean distance to the node's neighbours along the hexahedra's edges.
    double len = 0;
    int cnt = 0;
    for(std::uint32_t a = adj_begin[s]; a < adj_begin[s + 1]; ++a) {
      const auto c = L->source_quads[adj[a]];
      for(int i = 0; i < 4; ++i)
        if(c[std::size_t(i)] == s) {
          len += std::sqrt(CGAL::squared_distance(x, point(k, c[std::size_t(i + 1) % 4])));
          len += std::sqrt(CGAL::squared_distance(x, point(k, c[std::size_t(i + 3) % 4])));
          cnt += 2;
        }
    }
    len += std::sqrt(CGAL::squared_distance(x, point(k - 1, s))) + std::sqrt(CGAL::squared_distance(x, point(k + 1, s)));
    cnt += 2;
    len /= cnt;
    if(!(len > 0)) return node_quality(k, s, x);
    std::vector<double> v;
    auto minimum = [&](const Point_3& y, bool scaled) {
      node_values(k, s, y, scaled, len, v);
      return *std::min_element(v.begin(), v.end());
    };
    auto soft = [&](const Point_3& y, bool scaled, double tau) {
      node_values(k, s, y, scaled, len, v);
      const double m = *std::min_element(v.begin(), v.end());
      double e = 0;
      for(double w : v) e += std::exp(-(w - m) / tau);
      return m - tau * std::log(e);
    };
    for(int phase = 0; phase < 2; ++phase) {
      const bool scaled = phase == 1;
      if(!scaled && minimum(x, false) > 0) continue;
      if(scaled && !(minimum(x, false) > 0)) break;
      double f = minimum(x, scaled), tau = 0.05, step = 0.25 * len;
      for(int it = 0; it < 200; ++it) {
        const double d = 1e-5 * len;
        Vector_3 g(soft(x + Vector_3(d, 0, 0), scaled, tau) - soft(x - Vector_3(d, 0, 0), scaled, tau),
                   soft(x + Vector_3(0, d, 0), scaled, tau) - soft(x - Vector_3(0, d, 0), scaled, tau),
                   soft(x + Vector_3(0, 0, d), scaled, tau) - soft(x - Vector_3(0, 0, d), scaled, tau));
        const double gl = std::sqrt(g.squared_length());
        bool moved = false;
        if(gl > 0) {
          g = g / gl;
          for(; step > 1e-5 * len; step *= 0.5) {
            const Point_3 y = x + step * g;
            const double fy = minimum(y, scaled);
            if(fy > f) {
              x = y;
              f = fy;
              moved = true;
              step = (std::min)(len, step * 1.5);
              break;
            }
          }
        }
        if(!scaled && f > 0.05) break;  // untangled: improve the shape next
        if(!moved) {
          if(tau < 1e-4) break;
          tau *= 0.25;
          step = 0.05 * len;
        }
      }
    }
    return node_quality(k, s, x);
  }

  /// Hexahedra whose scaled Jacobian is at most `threshold` (with an inverted corner when 0),
  /// as (layer, quad) pairs in order.
  std::vector<std::pair<std::size_t, std::uint32_t> > bad_hexahedra(double threshold) const
  {
    std::vector<std::pair<std::size_t, std::uint32_t> > bad;
    for(std::size_t k = 0; k < n; ++k) bad_hexahedra(k, threshold, bad);
    return bad;
  }
  void bad_hexahedra(std::size_t k, double threshold, std::vector<std::pair<std::size_t, std::uint32_t> >& bad) const
  {
    for(std::uint32_t q = 0; q < L->source_quads.size(); ++q) {
      double det, sj;
      hex_jacobians(hex_points(k, q), det, sj);
      if(!(det > 0) || !(sj > threshold)) bad.emplace_back(k, q);
    }
  }

  /// Repairs the hexahedra below `threshold` by untangling their movable nodes, growing the
  /// neighbourhood by one ring per round. Returns the number of node moves.
  std::size_t repair(double threshold, int rounds = 6)
  {
    std::size_t moves = 0;
    std::size_t last_count = 0;
    double last_worst = -2;
    for(int r = 0; r < rounds; ++r) {
      const auto bad = bad_hexahedra(threshold);
      double worst = 1;
      for(const auto& b : bad) worst = (std::min)(worst, hex_scaled_jacobian(hex_points(b.first, b.second)));
      if(r > 0 && bad.size() >= last_count && worst <= last_worst + 1e-3) break;  // no progress
      last_count = bad.size();
      last_worst = worst;
      if(bad.empty()) break;
      // Movable nodes of the bad hexahedra, then r rings around them (in the layer and across).
      std::vector<char> mark((n + 1) * L->source_nodes.size(), 0);
      std::vector<std::pair<std::size_t, std::uint32_t> > nodes;
      auto add = [&](std::size_t k, std::uint32_t s) {
        if(!movable(k, s) || mark[k * L->source_nodes.size() + s]) return;
        mark[k * L->source_nodes.size() + s] = 1;
        nodes.emplace_back(k, s);
      };
      for(const auto& b : bad)
        for(std::size_t k = b.first; k <= b.first + 1; ++k)
          for(auto s : L->source_quads[b.second]) add(k, s);
      for(int ring = 0; ring < r; ++ring) {
        const std::size_t m = nodes.size();
        for(std::size_t i = 0; i < m; ++i) {
          const std::size_t k = nodes[i].first;
          const std::uint32_t s = nodes[i].second;
          add(k - 1, s);
          add(k + 1, s);
          for(std::uint32_t a = adj_begin[s]; a < adj_begin[s + 1]; ++a)
            for(auto t : L->source_quads[adj[a]]) add(k, t);
        }
      }
      std::sort(nodes.begin(), nodes.end());
      for(int sweep = 0; sweep < 3; ++sweep)
        for(const auto& v : nodes) {
          optimise_node(v.first, v.second);
          ++moves;
        }
    }
    return moves;
  }
};

} // namespace internal
} // namespace Sweep
} // namespace CGAL

#endif
