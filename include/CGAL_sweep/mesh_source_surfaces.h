// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_MESH_SOURCE_SURFACES_H
#define CGAL_SWEEP_MESH_SOURCE_SURFACES_H

/// \file mesh_source_surfaces.h
/// All-quad meshes of source surfaces (paved surfaces with any number of holes) and the target
/// meshes of one-to-one sweeps morphed from them.
///
/// **All-quad meshing.** The surface is charted on the pseudo-area plane of its outer loop (Cai &
/// Tautges 2014, eqs. 3-5; exact for planar surfaces, a projection for near-planar ones; refused
/// when the projection of the triangulation is not one-to-one). Every loop has an even number of
/// curve nodes (the interval assignment makes it so): every other node is a corner of a coarse
/// boundary polygon (the parity that puts the sharpest corners on it), which CGAL's constrained
/// Delaunay triangulation meshes with Delaunay refinement that never splits a boundary edge
/// (`Delaunay_mesher_no_edge_refinement_2`, angles >= 20.7 degrees). Each triangle is then split
/// into three quads through its centroid and its edge midpoints; on a boundary edge the "midpoint"
/// is the skipped curve node, so the boundary nodes are exactly the curve nodes and every quad
/// corner angle is an angle of a triangle or of the split (scaled Jacobian >= sin 20.7 = 0.35
/// before smoothing for a straight boundary). The triangulation is smoothed first (guarded
/// Laplacian). A node with k quads shares its angle among them, which caps their scaled Jacobian
/// at sin(angle / k) whatever the smoothing does (four quads on a straight boundary: 0.71), so
/// the crowded nodes are relieved by quad edge rotations (relieve_crowded_nodes()). Then the quads
/// are smoothed in the chart: a guarded Laplacian (a move is kept only if it does not lower the
/// worst scaled Jacobian of the quads around the node), a descent of the corner condition numbers
/// (Knupp 2001) and a pattern search on the worst quads, then, at the mesh's worst spots, a joint
/// descent of a soft minimum of the corner scaled Jacobians (where the pattern search stops
/// because lifting the worst quad needs two nodes to move together); the nodes are then mapped
/// onto the triangulation (barycentric in the chart). A domain of 3000 free nodes or more is
/// smoothed in bands across its chart whose nodes share no quad, on several threads
/// (`Paving_options::number_of_threads`; Freitag, Jones & Plassmann 1999), the nodes of the quads
/// across two bands after them: the mesh does not depend on the number of threads.
/// A sharp corner (below 120 degrees) that falls on a skipped node (the loop's parity cannot put
/// every corner on the coarse polygon) is cut by its coarse edge: its two quads would share its
/// angle (at most sin(t / 2)) and the coarse vertex next to it would keep a quad of nearly 180
/// degrees; the corner gets a quad of its own instead, whose fourth node takes the corner's place
/// on the coarse edge.
/// Compared with matching triangle pairs (Blossom-quad, gmsh's recombination), the split needs no
/// matching and cannot leave a triangle; its quads are smaller (3 per triangle), so the triangles
/// are made twice as large. Where the split fails (a loop of fewer than 6 nodes, or a corner on a
/// skipped node whose quad folds), pave_chart_by_matching() pairs the triangles of a triangulation
/// of every boundary node instead.
///
/// **Targets.** The target of a one-to-one sweep gets the source mesh: its interior nodes are moved
/// by the harmonic cage from the source loops to the target loops (Cai & Tautges 2014, §3.3,
/// Algorithm 1 step 8), both charted on their pseudo-area planes, then mapped onto the target's
/// triangulation and smoothed like a source.

#include <CGAL_sweep/Harmonic_cage_2.h>
#include <CGAL_sweep/internal/mean_value_map.h>
#include <CGAL_sweep/internal/parallel.h>
#include <CGAL_sweep/internal/surface_geometry.h>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_no_edge_refinement_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/max_cardinality_matching.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <list>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Sweep {

/// Options of the all-quad mesher.
struct Paving_options
{
  /// Triangle edge bound of the refinement relative to the mean boundary edge (the split halves
  /// the edges).
  double triangle_size_factor = 2.2;
  /// Shape bound of the Delaunay refinement (0.125: angles >= 20.7 degrees).
  double shape_bound = 0.125;
  int smoothing_iterations = 12;
  /// The split adapted to its boundary: a sharp corner (below 120 degrees) on a node the coarse
  /// polygon skips gets a quad of its own; where the first split leaves a quad at or below 0.3,
  /// the split with the corners cut, a split with sizes graded from the boundary's fine edges,
  /// the triangle pairs and finer splits are tried too and the best kept. False: the split as
  /// before, its corners cut, kept from 0.05 on.
  bool adaptive_split = true;
  /// Threads for paving several domains at once (0: all cores): the paved source of a one-to-one
  /// volume while its linking surfaces are meshed (mesh_surfaces()), the faces of a multisweep's
  /// arrangement (imprint_multisweep.h); and for smoothing the bands of one domain of 3000 free
  /// nodes or more (Chart_node_order). The meshes do not depend on it.
  unsigned number_of_threads = 0;
};

namespace internal {

// A quad mesh in a chart: local nodes (uv), fixed flags, quads (local indices, ccw in the chart).
struct Chart_quad_mesh
{
  std::vector<SPoint_2> uv;
  std::vector<char> fixed;
  std::vector<std::array<std::size_t, 4>> quads;
};

// Scaled Jacobian of the corner p of a planar quad whose next corner is a and previous one b
// (0 where an edge has no length).
inline double corner_sj_2(const SPoint_2& p, const SPoint_2& a, const SPoint_2& b)
{
  const double ax = a.x() - p.x(), ay = a.y() - p.y(), bx = b.x() - p.x(), by = b.y() - p.y();
  const double l = std::sqrt((ax * ax + ay * ay) * (bx * bx + by * by));
  return l > 0 ? (ax * by - ay * bx) / l : 0.;
}

// Scaled Jacobian of a planar quad (the least of its four corners). With `bound`, it returns as
// soon as a corner is at or below `bound` (the caller only asks whether the quad is above it).
inline double quad_sj_2(const SPoint_2* x, double bound = -2)
{
  double m = 1;
  for(int i = 0; i < 4; ++i) {
    m = (std::min)(m, corner_sj_2(x[i], x[(i + 1) % 4], x[(i + 3) % 4]));
    if(m <= bound) return m;
  }
  return m;
}

// The quads around each node of a chart mesh and its edge neighbours (sorted), for the smoothers
// that move one node at a time; the quads do not change, the nodes' uv may.
struct Chart_adjacency
{
  const Chart_quad_mesh& m;
  std::vector<std::vector<std::size_t>> vq;  // quads of a node
  std::vector<std::vector<std::size_t>> nb;  // edge neighbours of a node

  explicit Chart_adjacency(const Chart_quad_mesh& mesh) : m(mesh), vq(mesh.uv.size()), nb(mesh.uv.size())
  {
    for(std::size_t q = 0; q < m.quads.size(); ++q)
      for(int k = 0; k < 4; ++k) {
        vq[m.quads[q][k]].push_back(q);
        nb[m.quads[q][k]].push_back(m.quads[q][(k + 1) % 4]);
        nb[m.quads[q][(k + 1) % 4]].push_back(m.quads[q][k]);
      }
    for(auto& v : nb) { std::sort(v.begin(), v.end()); v.erase(std::unique(v.begin(), v.end()), v.end()); }
  }
  // the worst scaled Jacobian of the quads of v; it returns as soon as one is at or below
  // `bound` (the smoothers only ask whether a move keeps the quality above a bound)
  double star_quality(std::size_t v, double bound = -2) const
  {
    double w = 1;
    SPoint_2 x[4];
    for(std::size_t q : vq[v]) {
      for(int k = 0; k < 4; ++k) x[k] = m.uv[m.quads[q][k]];
      w = (std::min)(w, quad_sj_2(x, bound));
      if(w <= bound) return w;
    }
    return w;
  }
  // corner k of quad Q, as quad_sj_2() computes it
  double corner_quality(const std::array<std::size_t, 4>& Q, int k) const
  {
    return corner_sj_2(m.uv[Q[std::size_t(k)]], m.uv[Q[std::size_t((k + 1) % 4)]], m.uv[Q[std::size_t((k + 3) % 4)]]);
  }
  int corner_of(const std::array<std::size_t, 4>& Q, std::size_t v) const
  {
    int kv = 0;
    while(Q[std::size_t(kv)] != v) ++kv;
    return kv;
  }
  // The worst corner opposite v in the quads of v (1 where there is none): the one corner of each
  // quad that does not move with v. star_quality(v) is the least of it and moving_quality(v),
  // so a move of v never lifts star_quality(v) above it.
  double opposite_corner_quality(std::size_t v) const
  {
    double w = 1;
    for(std::size_t q : vq[v]) w = (std::min)(w, corner_quality(m.quads[q], (corner_of(m.quads[q], v) + 2) % 4));
    return w;
  }
  // The worst of the other corners of the quads of v (three per quad), returning as soon as one
  // is at or below `bound`, like star_quality(); the smoothers that move v alone compute only
  // these (a quarter of the corners fewer).
  double moving_quality(std::size_t v, double bound = -2) const
  {
    double w = 1;
    for(std::size_t q : vq[v]) {
      const int kv = corner_of(m.quads[q], v);
      for(int k : {kv, (kv + 1) % 4, (kv + 3) % 4}) {
        w = (std::min)(w, corner_quality(m.quads[q], k));
        if(w <= bound) return w;
      }
    }
    return w;
  }
  // Calls f(role, ux, uy, wx, wy) for every corner of the quads of v whose term moves with v, u =
  // a - p and w = b - p being the edge vectors from the corner p to its next (a) and previous (b)
  // corners: role 0 where v is p (u and w both move by -dv), 1 where v is a, 2 where v is b. The
  // smoothers' gradients with respect to v follow by the chain rule.
  template <class F>
  void for_each_corner_moving_with(std::size_t v, const F& f) const
  {
    SPoint_2 x[4];
    for(std::size_t q : vq[v]) {
      int kv = 0;
      for(int k = 0; k < 4; ++k) {
        x[k] = m.uv[m.quads[q][k]];
        if(m.quads[q][k] == v) kv = k;
      }
      for(int k = 0; k < 4; ++k) {
        const int role = k == kv ? 0 : (k + 1) % 4 == kv ? 1 : (k + 3) % 4 == kv ? 2 : -1;
        if(role < 0) continue;
        const SPoint_2 &p = x[k], &a = x[(k + 1) % 4], &b = x[(k + 3) % 4];
        f(role, a.x() - p.x(), a.y() - p.y(), b.x() - p.x(), b.y() - p.y());
      }
    }
  }
};

// The order in which the smoothers below visit the nodes of a chart mesh. A mesh of fewer than
// 3000 free nodes is one band: its nodes in increasing order. A larger one is cut across the
// longer side of its chart into an even number of bands (2 to 8) of as many free nodes each; a
// node all of whose quads lie in its band is visited with its band, the nodes of the quads
// across two bands (the seams) after all bands, in increasing order. Nodes of two bands share no
// quad, so the bands are smoothed at once on several threads (the independent sets of Freitag,
// Jones & Plassmann 1999, "A parallel algorithm for mesh smoothing", SIAM J. Sci. Comput. 20(6),
// §3), one thread per band at a time, each band in increasing order. The bands depend on the mesh
// alone, so the smoothed mesh does not depend on the number of threads.
struct Chart_node_order
{
  std::vector<std::vector<std::size_t>> bands;
  std::vector<std::size_t> seams;

  Chart_node_order(const Chart_quad_mesh& m, const Chart_adjacency& adj)
  {
    const std::size_t n = m.uv.size();
    std::size_t free_nodes = 0;
    double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    double hi[2] = {-lo[0], -lo[1]};
    for(std::size_t v = 0; v < n; ++v) {
      if(m.fixed[v]) continue;
      ++free_nodes;
      lo[0] = (std::min)(lo[0], m.uv[v].x()); hi[0] = (std::max)(hi[0], m.uv[v].x());
      lo[1] = (std::min)(lo[1], m.uv[v].y()); hi[1] = (std::max)(hi[1], m.uv[v].y());
    }
    const std::size_t k = free_nodes < 3000 ? 1 : (std::max<std::size_t>)(2, (std::min<std::size_t>)(8, (free_nodes / 3000) & ~std::size_t(1)));
    bands.resize(k);
    if(k == 1) {
      for(std::size_t v = 0; v < n; ++v) bands[0].push_back(v);
      return;
    }
    const int axis = hi[1] - lo[1] > hi[0] - lo[0] ? 1 : 0;
    auto coord = [&](std::size_t v) { return axis ? m.uv[v].y() : m.uv[v].x(); };
    std::vector<double> t;
    for(std::size_t v = 0; v < n; ++v)
      if(!m.fixed[v]) t.push_back(coord(v));
    std::sort(t.begin(), t.end());
    std::vector<double> cuts;
    for(std::size_t b = 1; b < k; ++b) cuts.push_back(t[b * t.size() / k]);
    std::vector<std::size_t> band(n);
    for(std::size_t v = 0; v < n; ++v) band[v] = std::size_t(std::upper_bound(cuts.begin(), cuts.end(), coord(v)) - cuts.begin());
    for(std::size_t v = 0; v < n; ++v) {
      bool seam = false;
      for(std::size_t q : adj.vq[v])
        for(std::size_t u : m.quads[q]) seam = seam || band[u] != band[v];
      (seam ? seams : bands[band[v]]).push_back(v);
    }
  }
  // f(v) for every node: the bands on `threads` threads, then the seams
  template <class F>
  void visit(unsigned threads, const F& f) const
  {
    if(bands.size() == 1) for(std::size_t v : bands[0]) f(v);
    else parallel_for(bands.size(), threads, [&](std::size_t b) { for(std::size_t v : bands[b]) f(v); });
    for(std::size_t v : seams) f(v);
  }
};

// Guarded Laplacian smoothing of the free nodes: a node moves to the mean of its edge
// neighbours (or halfway) only when the worst scaled Jacobian of its quads does not drop. The
// nodes are visited in the order of Chart_node_order (on `threads` threads for large meshes).
inline void smooth_chart_mesh(Chart_quad_mesh& m, int iterations, unsigned threads = 1)
{
  const std::size_t n = m.uv.size();
  const Chart_adjacency adj(m);
  const Chart_node_order order(m, adj);
  const auto& vq = adj.vq;
  const auto& nb = adj.nb;
  // Each pass below is deterministic in a node's position and in the nodes of its quads: a node
  // that a pass left where it was is skipped by the next passes of the same kind until it or one
  // of the nodes of its quads moves (`settled`), which gives the same result at a fraction of
  // the work. (A node of a band unsettles only nodes of its band and its seams.)
  std::vector<char> settled(n, 0);
  auto unsettle = [&](std::size_t v) {
    for(std::size_t q : vq[v])
      for(std::size_t u : m.quads[q]) settled[u] = 0;
  };
  for(int it = 0; it < iterations; ++it) {
    order.visit(threads, [&](std::size_t v) {
      if(m.fixed[v] || nb[v].empty() || settled[v]) return;
      double sx = 0, sy = 0;
      for(std::size_t u : nb[v]) { sx += m.uv[u].x(); sy += m.uv[u].y(); }
      const SPoint_2 old = m.uv[v], target(sx / nb[v].size(), sy / nb[v].size());
      // (the corners opposite v are at or above q0 and do not move: the moving ones decide)
      const double q0 = adj.star_quality(v);
      m.uv[v] = target;
      if(adj.moving_quality(v, std::nextafter(q0, -3.)) >= q0) { unsettle(v); return; }
      m.uv[v] = SPoint_2((old.x() + target.x()) / 2, (old.y() + target.y()) / 2);
      if(adj.moving_quality(v, std::nextafter(q0, -3.)) >= q0) { unsettle(v); return; }
      m.uv[v] = old;
      settled[v] = 1;
    });
  }
  // then the quads below 0.9: each of their free corners moves down the gradient of the sum of
  // the condition numbers of the corner Jacobians of its quads, (|a|^2 + |b|^2) / (2 det[a b])
  // for the edge vectors a, b of a corner (Knupp 2001, "Algebraic mesh quality metrics", §5): a
  // barrier (no move inverts a corner) that is 1 for a square corner and grows with skew and with
  // stretch, so that the angles a node's quads share open evenly and no edge collapses
  // Only the terms of the corners that move with v are summed (the corner opposite v in each of
  // its quads does not: the line search compares sums of the others); infinite where a corner
  // is inverted or nearly flat (det < 1e-6 |a| |b|), the opposite ones too with `all_corners`.
  auto energy = [&](std::size_t v, bool all_corners) {
    double e = 0;
    for(std::size_t q : vq[v]) {
      const auto& Q = m.quads[q];
      const int ko = (adj.corner_of(Q, v) + 2) % 4;
      for(int k = 0; k < 4; ++k) {
        if(k == ko && !all_corners) continue;
        const SPoint_2 &p = m.uv[Q[std::size_t(k)]], &a = m.uv[Q[std::size_t((k + 1) % 4)]], &b = m.uv[Q[std::size_t((k + 3) % 4)]];
        const double ax = a.x() - p.x(), ay = a.y() - p.y(), bx = b.x() - p.x(), by = b.y() - p.y();
        const double la = ax * ax + ay * ay, lb = bx * bx + by * by, det = ax * by - ay * bx;
        if(!(la * lb > 0) || det < 0 || det * det < 1e-12 * la * lb) return std::numeric_limits<double>::infinity();
        if(k != ko) e += (la + lb) / (2 * det);
      }
    }
    return e;
  };
  // its gradient at v: v is the corner p of one corner term (|a|^2 + |b|^2) / (2 det[a b]) with
  // a = x_next - p, b = x_prev - p, the next corner of one and the previous corner of another
  auto gradient = [&](std::size_t v, double* g) {
    g[0] = g[1] = 0;
    adj.for_each_corner_moving_with(v, [&](int role, double ux, double uy, double wx, double wy) {
      const double en = ux * ux + uy * uy + wx * wx + wy * wy, det = ux * wy - uy * wx;
      if(!(det > 0)) return;
      double dn[2], dd[2];
      if(role == 0) { dn[0] = -2 * (ux + wx); dn[1] = -2 * (uy + wy); dd[0] = uy - wy; dd[1] = wx - ux; }
      else if(role == 1) { dn[0] = 2 * ux; dn[1] = 2 * uy; dd[0] = wy; dd[1] = -wx; }
      else { dn[0] = 2 * wx; dn[1] = 2 * wy; dd[0] = -uy; dd[1] = ux; }
      for(int i = 0; i < 2; ++i) g[i] += dn[i] / (2 * det) - en * dd[i] / (2 * det * det);
    });
  };
  std::fill(settled.begin(), settled.end(), 0);
  for(int it = 0; it < iterations; ++it) {
    std::atomic<bool> moved(false);
    std::vector<char> cand(n, 0);
    SPoint_2 x[4];
    for(const auto& q : m.quads) {
      for(int k = 0; k < 4; ++k) x[k] = m.uv[q[k]];
      if(quad_sj_2(x, 0.9) < 0.9)
        for(std::size_t v : q) cand[v] = !m.fixed[v];
    }
    order.visit(threads, [&](std::size_t v) {
      if(!cand[v] || settled[v]) return;
      settled[v] = 1;
      double len = 0;
      for(std::size_t u : nb[v]) len += std::sqrt(CGAL::squared_distance(m.uv[u], m.uv[v]));
      len /= double(nb[v].size());
      const SPoint_2 c = m.uv[v];
      const double e0 = energy(v, true);
      if(!std::isfinite(e0)) return;
      double g[2];
      gradient(v, g);
      const double gl = std::sqrt(g[0] * g[0] + g[1] * g[1]);
      if(!(gl > 0)) return;
      for(double t = 0.25 * len; t > 0.004 * len; t /= 2) {
        m.uv[v] = SPoint_2(c.x() - t * g[0] / gl, c.y() - t * g[1] / gl);
        if(energy(v, false) < e0 - 1e-12) { moved.store(true, std::memory_order_relaxed); unsettle(v); break; }
        m.uv[v] = c;
      }
    });
    if(!moved) break;
  }
  // then the worst quads: a pattern search on each free corner of a quad below 0.8 maximises the
  // worst scaled Jacobian around the node (Laplacian smoothing alone cannot untangle or open a
  // squeezed quad next to a short boundary edge)
  std::fill(settled.begin(), settled.end(), 0);
  for(int round = 0; round < 2 * iterations; ++round) {
    std::vector<char> cand(n, 0);
    bool any = false;
    SPoint_2 x[4];
    for(const auto& q : m.quads) {
      for(int k = 0; k < 4; ++k) x[k] = m.uv[q[k]];
      if(quad_sj_2(x, 0.8) < 0.8)
        for(std::size_t v : q)
          if(!m.fixed[v]) cand[v] = 1, any = true;
    }
    if(!any) break;
    std::atomic<bool> moved(false);
    order.visit(threads, [&](std::size_t v) {
      if(!cand[v] || settled[v]) return;
      settled[v] = 1;
      double len = 0;
      for(std::size_t u : nb[v]) len += std::sqrt(CGAL::squared_distance(m.uv[u], m.uv[v]));
      len /= double(nb[v].size());
      double best = adj.star_quality(v);
      // a quad of v whose corner opposite v is at or below the bound: no move of v lifts it
      const double still = adj.opposite_corner_quality(v);
      if(still <= best + 1e-6) return;
      for(double d = 0.25 * len; d > 0.01 * len; d /= 2) {
        bool improved = true;
        while(improved) {
          improved = false;
          const SPoint_2 c = m.uv[v];
          static const double dir[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {0.7071, 0.7071}, {-0.7071, 0.7071}, {0.7071, -0.7071}, {-0.7071, -0.7071}};
          for(const auto& dd : dir) {
            m.uv[v] = SPoint_2(c.x() + d * dd[0], c.y() + d * dd[1]);
            const double q = (std::min)(still, adj.moving_quality(v, best + 1e-6));
            if(q > best + 1e-6) { best = q; improved = true; moved.store(true, std::memory_order_relaxed); unsettle(v); break; }
            m.uv[v] = c;
          }
        }
      }
    });
    if(!moved) break;
  }
}

// The smallest scaled Jacobian of the quads of a chart mesh (<= 0: a fold).
inline double min_chart_quality(const Chart_quad_mesh& m)
{
  double w = 1;
  SPoint_2 x[4];
  for(const auto& q : m.quads) {
    for(int k = 0; k < 4; ++k) x[k] = m.uv[q[std::size_t(k)]];
    w = (std::min)(w, quad_sj_2(x));
  }
  return w;
}

// The worst spots of a smoothed chart mesh (pave_chart() and morph_source_mesh() call it once on
// the mesh they keep). smooth_chart_mesh()'s pattern search improves one node at a time and stops
// where the worst quads of a node tie with each other (raising one lowers another): a corner
// shared out unevenly among the quads of a boundary node stays so when lifting it needs two
// nodes to move together. Around the quads within 0.05 of the worst, a coordinate descent of the
// soft minimum sum exp(-beta sj) over the corners of a node's quads (a smooth surrogate of the
// max-min whose minimisers are joint optima, not node-wise ones; each node steps down its analytic
// gradient, halving the step from a tenth of its mean edge) moves them together; a move is
// kept only when it keeps the node's quads above the mesh's worst quad, and the whole step is
// undone unless it raises the mesh's worst quad; repeated while it does (the next worst spot,
// four at most).
inline void lift_worst_spots(Chart_quad_mesh& m, int iterations)
{
  const std::size_t n = m.uv.size();
  const Chart_adjacency adj(m);
  const auto& vq = adj.vq;
  const auto& nb = adj.nb;
  for(int spot = 0; spot < 4; ++spot) {
    const double qmin = min_chart_quality(m);
    SPoint_2 x[4];
    if(!(qmin > 0) || qmin >= 0.9) return;
    std::vector<std::pair<double, std::size_t>> worst;
    for(std::size_t q = 0; q < m.quads.size(); ++q) {
      for(int k = 0; k < 4; ++k) x[k] = m.uv[m.quads[q][k]];
      const double sj = quad_sj_2(x, qmin + 0.05);
      if(sj < qmin + 0.05) worst.emplace_back(sj, q);
    }
    // the 24 worst quads at most: a spot, not a smoothing of the whole mesh
    if(worst.size() > 24) {
      std::nth_element(worst.begin(), worst.begin() + 24, worst.end());
      worst.resize(24);
    }
    std::vector<std::size_t> patch;
    std::vector<char> in(n, 0);
    for(const auto& wq : worst) {
      const auto& q = m.quads[wq.second];
      for(std::size_t v : q)
        for(std::size_t u : nb[v])
          for(std::size_t w : {u, v})
            if(!m.fixed[w] && !in[w]) { in[w] = 1; patch.push_back(w); }
    }
    std::sort(patch.begin(), patch.end());
    const double beta = 40;
    auto soft = [&](std::size_t v) {
      double f = 0;
      for(std::size_t q : vq[v]) {
        for(int k = 0; k < 4; ++k) x[k] = m.uv[m.quads[q][k]];
        for(int i = 0; i < 4; ++i) {
          const SPoint_2 &p = x[i], &a = x[(i + 1) % 4], &b = x[(i + 3) % 4];
          const double ax = a.x() - p.x(), ay = a.y() - p.y(), bx = b.x() - p.x(), by = b.y() - p.y();
          const double l = std::sqrt((ax * ax + ay * ay) * (bx * bx + by * by));
          const double sj = l > 0 ? (ax * by - ay * bx) / l : -1;
          f += std::exp(-beta * (sj - qmin));
        }
      }
      return f;
    };
    // its gradient at v: d sj / du = (w_y, -w_x) / (|u| |w|) - sj u / |u|^2 and d sj / dw =
    // (-u_y, u_x) / (|u| |w|) - sj w / |w|^2 for the edge vectors u = a - p, w = b - p of a
    // corner p; v is p (both move by -dv), a or b of the corners of its quads
    auto soft_gradient = [&](std::size_t v, double* g) {
      g[0] = g[1] = 0;
      adj.for_each_corner_moving_with(v, [&](int role, double ux, double uy, double wx, double wy) {
        const double la2 = ux * ux + uy * uy, lb2 = wx * wx + wy * wy, l = std::sqrt(la2 * lb2);
        if(!(l > 0)) return;
        const double sj = (ux * wy - uy * wx) / l, e = -beta * std::exp(-beta * (sj - qmin));
        const double gu[2] = {wy / l - sj * ux / la2, -wx / l - sj * uy / la2};
        const double gw[2] = {-uy / l - sj * wx / lb2, ux / l - sj * wy / lb2};
        for(int c = 0; c < 2; ++c) g[c] += e * (role == 0 ? -(gu[c] + gw[c]) : role == 1 ? gu[c] : gw[c]);
      });
    };
    std::vector<SPoint_2> before(patch.size());
    for(std::size_t k = 0; k < patch.size(); ++k) before[k] = m.uv[patch[k]];
    // a node's search depends only on the nodes of its quads: one that found no move is skipped
    // until one of them moves (the same result as searching it again)
    std::vector<char> settled(n, 0);
    for(int round = 0; round < 4 * iterations; ++round) {
      bool moved = false;
      for(std::size_t v : patch) {
        if(settled[v]) continue;
        settled[v] = 1;
        double len = 0;
        for(std::size_t u : nb[v]) len += std::sqrt(CGAL::squared_distance(m.uv[u], m.uv[v]));
        len /= double(nb[v].size());
        double f0 = soft(v), g[2] = {0, 0};
        bool fresh = false;  // g is the gradient at the node's position
        // down the gradient, steps from a tenth of the node's mean edge halved
        for(double d = 0.1 * len; d > 0.002 * len; d /= 2) {
          if(!fresh) {
            soft_gradient(v, g);
            const double gl = std::sqrt(g[0] * g[0] + g[1] * g[1]);
            if(!(gl > 0)) break;
            g[0] /= gl;
            g[1] /= gl;
            fresh = true;
          }
          const SPoint_2 c = m.uv[v];
          m.uv[v] = SPoint_2(c.x() - d * g[0], c.y() - d * g[1]);
          const double f = soft(v);
          if(f < f0 * (1 - 1e-9) && adj.star_quality(v, qmin) > qmin) {
            f0 = f;
            moved = true;
            fresh = false;
            for(std::size_t q : vq[v])
              for(std::size_t u : m.quads[q]) settled[u] = 0;
          } else
            m.uv[v] = c;
        }
      }
      if(!moved) break;
    }
    const double after = min_chart_quality(m);
    if(!(after > qmin + 1e-4)) {
      if(!(after > qmin))
        for(std::size_t k = 0; k < patch.size(); ++k) m.uv[patch[k]] = before[k];
      return;
    }
  }
}

// The index of the loop with the largest pseudo-area (the outer loop).
inline std::size_t outer_loop_index(const Sweep_mesh& mesh, const std::vector<std::vector<Mesh_node_index>>& loops)
{
  std::size_t best = 0;
  double ba = -1;
  for(std::size_t l = 0; l < loops.size(); ++l) {
    std::vector<SPoint_3> p;
    for(Mesh_node_index n : loops[l]) p.push_back(mesh.nodes[n]);
    double a = pseudo_area_vector<SK>(p).squared_length();
    if(a > ba) { ba = a; best = l; }
  }
  return best;
}

// The constrained Delaunay triangulation of the planar meshers (vertex info: the chart node).
struct Chart_triangulation
{
  typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, SK> Vbi;
  typedef CGAL::Delaunay_mesh_vertex_base_2<SK, Vbi> Vb;
  typedef CGAL::Delaunay_mesh_face_base_2<SK> Fb;
  typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
  typedef CGAL::Constrained_Delaunay_triangulation_2<SK, Tds, CGAL::Exact_predicates_tag> CDT;
  typedef CGAL::Delaunay_mesh_size_criteria_2<CDT> Criteria;
};

// Delaunay refinement criteria with a graded size bound (the shape bound as in
// CGAL::Delaunay_mesh_size_criteria_2): a triangle is too large where its longest edge exceeds
// size(centroid) = min(bound, min_i (h_i + grading |p - x_i|)) over the boundary nodes x_i with
// their local sizes h_i. Near a finely spaced part of the boundary the triangles stay as small as
// its edges and grow away from it, instead of one size for the whole domain.
template <class CDT>
class Graded_size_criteria_2
{
public:
  typedef typename CDT::Geom_traits Geom_traits;
  typedef typename CDT::Face_handle Face_handle;
  typedef typename CGAL::Delaunay_mesh_size_criteria_2<CDT>::Quality Quality;
  struct Size_field
  {
    std::vector<SPoint_2> x;
    std::vector<double> h;
    double bound = 0, grading = 0.5;
    double operator()(const SPoint_2& p) const
    {
      double s = bound;
      for(std::size_t i = 0; i < x.size(); ++i) {
        const double dx = p.x() - x[i].x(), dy = p.y() - x[i].y();
        const double near = h[i] + grading * std::sqrt(dx * dx + dy * dy);
        if(near < s) s = near;
      }
      return s;
    }
  };

  Graded_size_criteria_2(double shape_bound, const Size_field& field) : m_shape(shape_bound), m_field(&field) {}

  class Is_bad
  {
    double m_shape;
    const Size_field* m_field;

  public:
    Is_bad(double shape, const Size_field* field) : m_shape(shape), m_field(field) {}
    CGAL::Mesh_2::Face_badness operator()(const Quality q) const
    {
      if(q.size() > 1) return CGAL::Mesh_2::IMPERATIVELY_BAD;
      return q.sine() < m_shape ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }
    CGAL::Mesh_2::Face_badness operator()(const Face_handle& fh, Quality& q) const
    {
      const SPoint_2 &pa = fh->vertex(0)->point(), &pb = fh->vertex(1)->point(), &pc = fh->vertex(2)->point();
      double l[3] = {CGAL::squared_distance(pb, pc), CGAL::squared_distance(pc, pa), CGAL::squared_distance(pa, pb)};
      std::sort(l, l + 3);
      const double h = (*m_field)(CGAL::centroid(pa, pb, pc));
      q.second = l[2] / (h * h);
      if(q.size() > 1) {
        q.first = 1;
        return CGAL::Mesh_2::IMPERATIVELY_BAD;
      }
      const double area = 2 * CGAL::area(pa, pb, pc);
      q.first = (area * area) / (l[2] * l[1]);
      return q.sine() < m_shape ? CGAL::Mesh_2::BAD : CGAL::Mesh_2::NOT_BAD;
    }
  };
  Is_bad is_bad_object() const { return Is_bad(m_shape, m_field); }

private:
  double m_shape;
  const Size_field* m_field;
};

// Marks the faces of a constrained triangulation inside the domain: those at an odd nesting level
// of the constrained loops (the infinite face at level 0). False, with nothing marked, where the
// triangulation has no face (its points are collinear: loops that enclose no area).
template <class CDT>
bool mark_domain_by_nesting(CDT& cdt)
{
  if(cdt.dimension() < 2) return false;
  for(auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->set_in_domain(false);
  std::unordered_map<typename CDT::Face_handle, int> lev;
  std::list<typename CDT::Edge> border;
  auto flood = [&](typename CDT::Face_handle start, int index) {
    if(lev.count(start)) return;
    std::list<typename CDT::Face_handle> queue;
    queue.push_back(start);
    while(!queue.empty()) {
      typename CDT::Face_handle fh = queue.front();
      queue.pop_front();
      if(lev.count(fh)) continue;
      lev[fh] = index;
      for(int i = 0; i < 3; ++i) {
        typename CDT::Edge e(fh, i);
        typename CDT::Face_handle n = fh->neighbor(i);
        if(!lev.count(n)) {
          if(cdt.is_constrained(e)) border.push_back(e);
          else queue.push_back(n);
        }
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while(!border.empty()) {
    typename CDT::Edge e = border.front();
    border.pop_front();
    typename CDT::Face_handle n = e.first->neighbor(e.second);
    if(!lev.count(n)) flood(n, lev[e.first] + 1);
  }
  for(auto& p : lev)
    if(p.second % 2 == 1) p.first->set_in_domain(true);
  return true;
}

// One step of join_leftover_triangles(): the path from triangle `start` to the nearest other
// triangle; false (nothing changed but new nodes, which the caller drops) when it cannot be cut.
inline bool join_triangle_pair(Chart_quad_mesh& cq, std::vector<std::vector<std::size_t>>& elem,
                               std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>>& on, std::size_t start)
{
  auto key = [](std::size_t a, std::size_t b) { return a < b ? std::make_pair(a, b) : std::make_pair(b, a); };
  // breadth-first search to the nearest other triangle through at least one quad
  std::vector<std::size_t> from(elem.size(), std::size_t(-1));
  std::vector<std::pair<std::size_t, std::size_t>> via(elem.size());
  std::vector<std::size_t> queue(1, start);
  from[start] = start;
  std::size_t goal = std::size_t(-1);
  for(std::size_t qi = 0; qi < queue.size() && goal == std::size_t(-1); ++qi) {
    const std::size_t e = queue[qi];
    for(std::size_t i = 0; i < elem[e].size() && goal == std::size_t(-1); ++i) {
      const auto k = key(elem[e][i], elem[e][(i + 1) % elem[e].size()]);
      const auto& nb = on[k];
      if(nb.size() != 2) continue;
      const std::size_t n = nb[0] == e ? nb[1] : nb[0];
      if(from[n] != std::size_t(-1) || (elem[n].size() == 3 && e == start)) continue;
      from[n] = e;
      via[n] = k;
      if(elem[n].size() == 3) goal = n;
      else queue.push_back(n);
    }
  }
  if(goal == std::size_t(-1)) return false;
  std::vector<std::size_t> path;  // start ... goal
  for(std::size_t e = goal; e != start; e = from[e]) path.push_back(e);
  path.push_back(start);
  std::reverse(path.begin(), path.end());
  // middle nodes on the edges between successive elements of the path
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
  std::vector<std::size_t> mids;  // mids[i]: between path[i] and path[i + 1]
  for(std::size_t i = 1; i < path.size(); ++i) {
    const auto k = via[path[i]];
    mid[k] = cq.uv.size();
    mids.push_back(cq.uv.size());
    cq.uv.push_back(CGAL::midpoint(cq.uv[k.first], cq.uv[k.second]));
    cq.fixed.push_back(0);
  }
  // every middle node needs an edge into the elements (else its two corners sum to 360 degrees).
  // The two triangles take their middle node as a fourth corner (no edge), so the first and the
  // last quads of the path must cut from them; a quad crossed through opposite edges is cut from
  // middle to middle, one crossed through two neighbouring edges from one middle node to the
  // corner opposite it: the entry's when it is not joined yet, else the exit's.
  std::vector<char> joined(cq.uv.size(), 0);
  std::vector<std::vector<std::size_t>> split;
  for(std::size_t i = 1; i + 1 < path.size(); ++i) {
    const auto& E = elem[path[i]];
    std::vector<std::size_t> poly, at;
    for(std::size_t v = 0; v < E.size(); ++v) {
      poly.push_back(E[v]);
      auto it = mid.find(key(E[v], E[(v + 1) % E.size()]));
      if(it != mid.end() && (it->second == mids[i - 1] || it->second == mids[i])) { at.push_back(poly.size()); poly.push_back(it->second); }
    }
    if(poly.size() != 6 || at.size() != 2) return false;
    const std::size_t entry = poly[at[0]] == mids[i - 1] ? at[0] : at[1];
    const std::size_t exit = entry == at[0] ? at[1] : at[0];
    std::size_t from_at, to_at;
    if((at[1] - at[0]) == 3) { from_at = at[0]; to_at = at[1]; joined[poly[at[0]]] = joined[poly[at[1]]] = 1; }
    else {
      const bool last = i + 2 == path.size();
      if(!joined[poly[entry]] && last) return false;  // both need this quad
      const std::size_t pick = joined[poly[entry]] ? exit : entry;
      from_at = pick;
      to_at = (pick + 3) % 6;
      joined[poly[pick]] = 1;
    }
    std::vector<std::size_t> x, y;
    for(std::size_t v = from_at;; v = (v + 1) % 6) { x.push_back(poly[v]); if(v == to_at) break; }
    for(std::size_t v = to_at;; v = (v + 1) % 6) { y.push_back(poly[v]); if(v == from_at) break; }
    split.push_back(x);
    split.push_back(y);
  }
  for(std::size_t m : mids)
    if(!joined[m]) return false;
  for(std::size_t e : {path.front(), path.back()}) {
    const auto& E = elem[e];
    std::vector<std::size_t> poly;
    for(std::size_t v = 0; v < 3; ++v) {
      poly.push_back(E[v]);
      auto it = mid.find(key(E[v], E[(v + 1) % 3]));
      if(it != mid.end()) poly.push_back(it->second);
    }
    if(poly.size() != 4) return false;
    split.push_back(poly);
  }
  std::vector<char> on_path(elem.size(), 0);
  for(std::size_t e : path) on_path[e] = 1;
  std::vector<std::vector<std::size_t>> out;
  for(std::size_t e = 0; e < elem.size(); ++e)
    if(!on_path[e]) out.push_back(elem[e]);
  out.insert(out.end(), split.begin(), split.end());
  elem.swap(out);
  return true;
}

// Removes the triangles a maximum matching leaves over, two at a time: a shortest path of elements
// between two of them (across interior edges, through at least one quad) gets a node in the middle
// of every edge it crosses; each quad along the path is split into two quads by an edge from a
// middle node (to the other one, or to the opposite corner) and the two triangles take their
// middle node as a fourth corner, so that every new node has three edges. Elements
// counter-clockwise. False when a triangle is left that no path reaches.
inline bool join_leftover_triangles(Chart_quad_mesh& cq, std::vector<std::vector<std::size_t>>& elem)
{
  auto key = [](std::size_t a, std::size_t b) { return a < b ? std::make_pair(a, b) : std::make_pair(b, a); };
  for(int guard = 0; guard < 100000; ++guard) {
    std::map<std::pair<std::size_t, std::size_t>, std::vector<std::size_t>> on;
    std::vector<std::size_t> starts;
    for(std::size_t e = 0; e < elem.size(); ++e) {
      if(elem[e].size() == 3) starts.push_back(e);
      for(std::size_t i = 0; i < elem[e].size(); ++i) on[key(elem[e][i], elem[e][(i + 1) % elem[e].size()])].push_back(e);
    }
    if(starts.empty()) return true;
    const std::size_t nodes_before = cq.uv.size();
    bool done = false;
    for(std::size_t start : starts) {
      cq.uv.resize(nodes_before);
      cq.fixed.resize(nodes_before);
      if(join_triangle_pair(cq, elem, on, start)) { done = true; break; }
    }
    if(!done) {
      cq.uv.resize(nodes_before);
      cq.fixed.resize(nodes_before);
      return false;
    }
  }
  return false;
}

/// The second all-quad mesher of a planar domain, for the domains the split of pave_chart() cannot
/// mesh (a loop of 4 nodes, or a corner on a skipped node, whose quad then folds): a constrained
/// Delaunay triangulation of *every* boundary node, refined to the boundary spacing, whose
/// triangles are paired into quads by a maximum cardinality matching of its dual graph (Edmonds'
/// algorithm, `boost::edmonds_augmenting_path_finder`, from a greedy matching of the best quads
/// first: the triangle-pair recombination of Blossom-quad, Remacle et al. 2012, without the
/// subdivision). Succeeds only when the matching is perfect and no quad folds. Same contract as
/// pave_chart().
inline bool pave_chart_by_matching(Chart_quad_mesh& cq, const std::vector<std::vector<std::size_t>>& loops, const Paving_options& opt,
                                   std::string& reason)
{
  typedef Chart_triangulation::CDT CDT;
  typedef Chart_triangulation::Criteria Criteria;
  const std::size_t nboundary = cq.uv.size();
  CDT cdt;
  double mean_edge = 0;
  std::size_t nedges = 0;
  for(const auto& L : loops) {
    if(L.size() % 2 || L.size() < 4) {
      reason = "a loop has " + std::to_string(L.size()) + " intervals; an all-quad mesh needs an even number, at least 4";
      return false;
    }
    std::vector<CDT::Vertex_handle> vh;
    for(std::size_t k : L) {
      vh.push_back(cdt.insert(cq.uv[k]));
      vh.back()->info() = k;
    }
    for(std::size_t k = 0; k < vh.size(); ++k) {
      cdt.insert_constraint(vh[k], vh[(k + 1) % vh.size()]);
      mean_edge += std::sqrt(CGAL::squared_distance(cq.uv[L[k]], cq.uv[L[(k + 1) % L.size()]]));
      ++nedges;
    }
  }
  if(cdt.number_of_vertices() != nboundary) { reason = "coincident or crossing boundary in the chart"; return false; }
  mean_edge /= double(nedges);
  if(!mark_domain_by_nesting(cdt)) {
    reason = "the chart's loops enclose no area (their nodes are collinear)";
    return false;
  }
  {
    Criteria crit(opt.shape_bound, 1.25 * mean_edge);
    CGAL::Delaunay_mesher_no_edge_refinement_2<CDT, Criteria> mesher(cdt, crit);
    mesher.init(true);
    mesher.refine_mesh();
  }
  for(auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    if(!(v->info() < nboundary && cq.uv[v->info()] == v->point())) {
      v->info() = cq.uv.size();
      cq.uv.push_back(v->point());
      cq.fixed.push_back(0);
    }
  // the dual graph, its edges by decreasing quality of the quad the pair makes
  std::unordered_map<CDT::Face_handle, std::size_t> index;
  std::vector<CDT::Face_handle> tris;
  for(auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if(f->is_in_domain()) { index[f] = tris.size(); tris.push_back(f); }
  if(tris.empty() || tris.size() % 2) { reason = "an odd number of triangles"; return false; }
  struct Pair { double q; std::size_t a, b; std::array<std::size_t, 4> quad; };
  std::vector<Pair> pairs;
  for(std::size_t t = 0; t < tris.size(); ++t)
    for(int i = 0; i < 3; ++i) {
      CDT::Face_handle n = tris[t]->neighbor(i);
      if(cdt.is_constrained(CDT::Edge(tris[t], i)) || !n->is_in_domain()) continue;
      const std::size_t u = index.at(n);
      if(u < t) continue;
      // t = (c, a, b) with a, b the shared edge: quad (a, d, b, c), counter-clockwise
      const std::size_t c = tris[t]->vertex(i)->info(), a = tris[t]->vertex(CDT::ccw(i))->info(),
                        b = tris[t]->vertex(CDT::cw(i))->info(), d = n->vertex(n->index(tris[t]))->info();
      std::array<std::size_t, 4> q = {{a, d, b, c}};
      SPoint_2 x[4] = {cq.uv[a], cq.uv[d], cq.uv[b], cq.uv[c]};
      const double w = quad_sj_2(x);
      // a folded pair last (the smoothing may open it), unless its fold is at a boundary node
      // between two boundary nodes, which no smoothing moves
      bool stuck = false;
      for(int k = 0; k < 4 && w <= 0; ++k) {
        const std::size_t p0 = q[std::size_t(k)], p1 = q[std::size_t((k + 1) % 4)], p3 = q[std::size_t((k + 3) % 4)];
        if(!(cq.fixed[p0] && cq.fixed[p1] && cq.fixed[p3])) continue;
        const double ax = cq.uv[p1].x() - cq.uv[p0].x(), ay = cq.uv[p1].y() - cq.uv[p0].y();
        const double bx = cq.uv[p3].x() - cq.uv[p0].x(), by = cq.uv[p3].y() - cq.uv[p0].y();
        stuck = stuck || !(ax * by - ay * bx > 1e-12 * (ax * ax + ay * ay + bx * bx + by * by));
      }
      if(!stuck) pairs.push_back(Pair{w, t, u, q});
    }
  std::stable_sort(pairs.begin(), pairs.end(), [](const Pair& x, const Pair& y) { return x.q > y.q; });
  typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> Graph;
  Graph g(tris.size());
  for(const Pair& p : pairs) boost::add_edge(p.a, p.b, g);
  std::vector<boost::graph_traits<Graph>::vertex_descriptor> mate(tris.size());
  boost::matching<Graph, boost::graph_traits<Graph>::vertex_descriptor*, boost::property_map<Graph, boost::vertex_index_t>::type,
                  boost::edmonds_augmenting_path_finder, boost::greedy_matching, boost::no_matching_verifier>(
      g, mate.data(), boost::get(boost::vertex_index, g));
  std::map<std::pair<std::size_t, std::size_t>, const Pair*> by_pair;
  for(const Pair& p : pairs) by_pair.emplace(std::make_pair(p.a, p.b), &p);
  // elements: the matched pairs, and the triangles left over
  std::vector<std::vector<std::size_t>> elem;
  for(std::size_t t = 0; t < tris.size(); ++t) {
    const auto m = mate[t];
    if(m == boost::graph_traits<Graph>::null_vertex()) {
      elem.push_back({tris[t]->vertex(0)->info(), tris[t]->vertex(1)->info(), tris[t]->vertex(2)->info()});
      continue;
    }
    if(std::size_t(m) > t) {
      const auto& q = by_pair.at(std::make_pair(t, std::size_t(m)))->quad;
      elem.push_back({q[0], q[1], q[2], q[3]});
    }
  }
  if(!join_leftover_triangles(cq, elem)) { reason = "the triangles left over by the matching could not be joined"; return false; }
  cq.quads.clear();
  for(const auto& e : elem) cq.quads.push_back({{e[0], e[1], e[2], e[3]}});
  smooth_chart_mesh(cq, opt.smoothing_iterations, threads_or_all_cores(opt.number_of_threads));
  if(!(min_chart_quality(cq) > 0)) { reason = "a quad of the matched triangles folds"; return false; }
  return true;
}

// The smallest angle (radians) of triangle (a, b, c); negative when it is clockwise or degenerate.
inline double triangle_min_angle_2(const SPoint_2& a, const SPoint_2& b, const SPoint_2& c)
{
  const double area2 = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
  if(!(area2 > 0)) return -1;
  const SPoint_2* p[3] = {&a, &b, &c};
  double m = CGAL_PI;
  for(int k = 0; k < 3; ++k) {
    const SPoint_2 &o = *p[k], &u = *p[(k + 1) % 3], &v = *p[(k + 2) % 3];
    const double ux = u.x() - o.x(), uy = u.y() - o.y(), vx = v.x() - o.x(), vy = v.y() - o.y();
    m = (std::min)(m, std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy));
  }
  return m;
}

// Guarded Laplacian smoothing of the free nodes of the triangulation that pave_chart_by_split()
// cuts into quads (each triangle angle becomes a quad corner): a node moves to the mean of its
// neighbours when its triangles stay counter-clockwise and their smallest angle does not drop.
inline void smooth_chart_triangulation(std::vector<SPoint_2>& uv, const std::vector<char>& fixed,
                                       const std::vector<std::array<std::size_t, 3>>& tri, int iterations)
{
  const std::size_t n = uv.size();
  std::vector<std::vector<std::size_t>> star(n), nb(n);
  for(std::size_t t = 0; t < tri.size(); ++t)
    for(int k = 0; k < 3; ++k) {
      star[tri[t][k]].push_back(t);
      nb[tri[t][k]].push_back(tri[t][(k + 1) % 3]);
      nb[tri[t][k]].push_back(tri[t][(k + 2) % 3]);
    }
  for(auto& v : nb) { std::sort(v.begin(), v.end()); v.erase(std::unique(v.begin(), v.end()), v.end()); }
  auto star_min = [&](std::size_t v) {
    double m = CGAL_PI;
    for(std::size_t t : star[v]) m = (std::min)(m, triangle_min_angle_2(uv[tri[t][0]], uv[tri[t][1]], uv[tri[t][2]]));
    return m;
  };
  for(int it = 0; it < iterations; ++it)
    for(std::size_t v = 0; v < n; ++v) {
      if(fixed[v] || nb[v].empty()) continue;
      double sx = 0, sy = 0;
      for(std::size_t u : nb[v]) { sx += uv[u].x(); sy += uv[u].y(); }
      const SPoint_2 old = uv[v];
      const double q0 = star_min(v);
      uv[v] = SPoint_2(sx / double(nb[v].size()), sy / double(nb[v].size()));
      if(star_min(v) < q0) uv[v] = old;
    }
}

// Relieves the crowded nodes of an all-quad chart mesh by edge rotations (the quad "edge swap"
// of Bunin 2006 and of Canann et al. 1998's topological clean-up). A node with k quads shares its
// angle t among them, so no smoothing lifts their scaled Jacobian there above sin(t / k): four
// quads on a straight boundary (45 degrees) or eight around an interior node cap it at 0.71. The
// two quads on one side of an interior edge a-m form a hexagon (a, p, x, m, y, r); rotating the
// edge to p-y or to x-r leaves a (and m) with one quad fewer and p and y (or x and r) with one
// more. A rotation is made when it raises, in lexicographic order, the sorted bounds sin(t / k)
// of its four nodes, the two new quads are convex and m keeps at least three quads.
// `angle[v]` is the domain's angle at node v (2 pi inside). Quads counter-clockwise.
inline void relieve_crowded_nodes(Chart_quad_mesh& m, const std::vector<double>& angle)
{
  const std::size_t n = m.uv.size();
  std::vector<std::vector<std::size_t>> vq(n);
  for(std::size_t q = 0; q < m.quads.size(); ++q)
    for(int k = 0; k < 4; ++k) vq[m.quads[q][k]].push_back(q);
  auto bound = [&](std::size_t v, int d) {
    const double a = angle[v] / double(vq[v].size() + d);
    return a < CGAL_PI ? std::sin(a) : 0.;
  };
  auto convex = [&](const std::array<std::size_t, 4>& q) {
    SPoint_2 x[4] = {m.uv[q[0]], m.uv[q[1]], m.uv[q[2]], m.uv[q[3]]};
    return quad_sj_2(x);
  };
  auto detach = [&](std::size_t q) {
    for(std::size_t v : m.quads[q]) vq[v].erase(std::find(vq[v].begin(), vq[v].end(), q));
  };
  auto attach = [&](std::size_t q) {
    for(std::size_t v : m.quads[q]) vq[v].push_back(q);
  };
  auto replace = [&](std::size_t qa, std::size_t qb, const std::array<std::size_t, 4>& na, const std::array<std::size_t, 4>& nb) {
    detach(qa);
    detach(qb);
    m.quads[qa] = na;
    m.quads[qb] = nb;
    attach(qa);
    attach(qb);
  };
  const double crowded = std::sin(50 * CGAL_PI / 180);
  for(int pass = 0; pass < 4; ++pass) {
    bool rotated = false;
    for(std::size_t a = 0; a < n; ++a) {
      if(vq[a].size() < 3 || bound(a, 0) >= crowded) continue;
      // the best rotation of an edge a-m, judged after m moves to the mean of its new neighbours
      double best = 0.15;
      std::size_t bqa = 0, bqb = 0, bm = 0;
      std::array<std::size_t, 4> b1{}, b2{};
      SPoint_2 bpos;
      for(std::size_t qa : std::vector<std::size_t>(vq[a])) {
        const auto A = m.quads[qa];
        int i = 0;
        while(A[i] != a) ++i;
        // qa = (a, p, x, mm): the edge mm -> a; qb holds a -> mm
        const std::size_t p = A[(i + 1) % 4], x = A[(i + 2) % 4], mm = A[(i + 3) % 4];
        if(m.fixed[mm] || vq[mm].size() < 4) continue;
        std::size_t qb = qa;
        for(std::size_t c : vq[a]) {
          const auto& B = m.quads[c];
          for(int k = 0; k < 4; ++k)
            if(B[k] == a && B[(k + 1) % 4] == mm) qb = c;
        }
        if(qb == qa) continue;
        const auto B = m.quads[qb];
        int j = 0;
        while(B[j] != a) ++j;
        const std::size_t y = B[(j + 2) % 4], r = B[(j + 3) % 4];
        // hexagon a, p, x, mm, y, r: the diagonal p-y or x-r
        for(int opt = 0; opt < 2; ++opt) {
          const std::size_t u = opt ? x : p, w = opt ? r : y;
          if(u == w) continue;
          std::array<double, 4> q0 = {bound(a, 0), bound(mm, 0), bound(u, 0), bound(w, 0)};
          std::array<double, 4> q1 = {bound(a, -1), bound(mm, -1), bound(u, 1), bound(w, 1)};
          std::sort(q0.begin(), q0.end());
          std::sort(q1.begin(), q1.end());
          int better = 0;
          for(int k = 0; k < 4 && better == 0; ++k)
            if(q1[k] > q0[k] + 1e-9) better = 1;
            else if(q1[k] < q0[k] - 1e-9) better = -1;
          if(better <= 0) continue;
          const std::array<std::size_t, 4> n1 = opt ? std::array<std::size_t, 4>{x, mm, y, r} : std::array<std::size_t, 4>{p, x, mm, y};
          const std::array<std::size_t, 4> n2 = opt ? std::array<std::size_t, 4>{x, r, a, p} : std::array<std::size_t, 4>{p, y, r, a};
          replace(qa, qb, n1, n2);  // try it
          const SPoint_2 old = m.uv[mm];
          double sx = 0, sy = 0;
          int ns = 0;
          for(std::size_t q : vq[mm]) {
            const auto& Q = m.quads[q];
            int k = 0;
            while(Q[k] != mm) ++k;
            for(int e : {1, 3}) { sx += m.uv[Q[(k + e) % 4]].x(); sy += m.uv[Q[(k + e) % 4]].y(); ++ns; }
          }
          m.uv[mm] = SPoint_2(sx / ns, sy / ns);
          double c = 1;
          for(std::size_t v : {a, mm, u, w})
            for(std::size_t q : vq[v]) c = (std::min)(c, convex(m.quads[q]));
          if(c > best) { best = c; bqa = qa; bqb = qb; b1 = n1; b2 = n2; bm = mm; bpos = m.uv[mm]; }
          m.uv[mm] = old;
          replace(qa, qb, A, B);
        }
      }
      if(best <= 0.15) continue;
      m.uv[bm] = bpos;
      replace(bqa, bqb, b1, b2);
      rotated = true;
    }
    if(!rotated) break;
  }
}

/// The split all-quad mesher of a planar domain (see the file comment): `loops` are the boundary loops as
/// indices of `cq.uv` (those nodes fixed), each with an even number of nodes, at least 6;
/// `orientation` is +1 when they run counter-clockwise around the domain (outer loop
/// counter-clockwise, holes clockwise), -1 for the reverse. The new nodes are appended to `cq`
/// (not fixed), the quads run counter-clockwise in the chart. `parities` (optional, per loop: 0 or
/// 1, -1 for the default) forces which nodes of a loop are the coarse polygon's corners. With
/// `reflex_quads`, a skipped node at a reflex corner (over 240 degrees), whose coarse edge would
/// pass outside the domain, gets two quads of its own and an inner coarse vertex on its bisector.
/// Returns false with `reason`.
inline bool pave_chart_by_split(Chart_quad_mesh& cq, const std::vector<std::vector<std::size_t>>& loops, double orientation,
                                const Paving_options& opt, std::string& reason, const std::vector<int>* parities = nullptr,
                                bool cut_corners = false, double grading = 0, bool* corner_quads_made = nullptr,
                                bool reflex_quads = false)
{
  typedef Chart_triangulation::CDT CDT;
  typedef Chart_triangulation::Criteria Criteria;
  for(std::size_t l = 0; l < loops.size(); ++l)
    if(loops[l].size() % 2 || loops[l].size() < 6) {
      reason = "loop " + std::to_string(l) + " has " + std::to_string(loops[l].size()) +
               " intervals; the all-quad mesher needs an even number, at least 6";
      return false;
    }
  double mean_edge = 0;
  std::size_t nedges = 0;
  CDT cdt;
  std::vector<double> node_angle(cq.uv.size(), 2 * CGAL_PI);  // the domain's angle at each node
  std::unordered_map<std::uint64_t, std::size_t> fine_mid;  // coarse pair (local ids) -> skipped node
  // A skipped node of a domain angle t shares it between the two quads of its coarse triangle
  // (scaled Jacobian at most sin(t / 2)); a quad of its own scores up to sin t, better below 120 degrees.
  const double max_cut_corner = (cut_corners || !opt.adaptive_split) ? -1. : 2 * CGAL_PI / 3;
  std::vector<std::array<std::size_t, 4>> corner_quads;
  auto key = [](std::size_t a, std::size_t b) {
    if(a > b) std::swap(a, b);
    return (std::uint64_t(a) << 32) | std::uint64_t(b);
  };
  for(std::size_t li = 0; li < loops.size(); ++li) {
    const auto& L = loops[li];
    const std::size_t n = L.size();
    // parity: put sharp corners (and above all reflex ones) on the coarse polygon
    double score[2] = {0, 0};
    for(std::size_t k = 0; k < n; ++k) {
      const SPoint_2 &p = cq.uv[(L[(k + n - 1) % n])], &c = cq.uv[(L[k])], &q = cq.uv[(L[(k + 1) % n])];
      const double ax = c.x() - p.x(), ay = c.y() - p.y(), bx = q.x() - c.x(), by = q.y() - c.y();
      double turn = std::atan2(ax * by - ay * bx, ax * bx + ay * by) * 180 / CGAL_PI;  // > 0: convex (ccw loop)
      turn *= orientation;
      const double w = turn < -20 ? 3 : (turn > 30 ? 1 : 0);
      score[k % 2] += w;
    }
    std::size_t par = score[1] > score[0] ? 1 : 0;
    if(parities && li < parities->size() && (*parities)[li] >= 0) par = std::size_t((*parities)[li]);
    for(std::size_t k = 0; k < n; ++k) {
      const SPoint_2 &p = cq.uv[(L[(k + n - 1) % n])], &c = cq.uv[(L[k])], &q = cq.uv[(L[(k + 1) % n])];
      const double ax = c.x() - p.x(), ay = c.y() - p.y(), bx = q.x() - c.x(), by = q.y() - c.y();
      node_angle[L[k]] = CGAL_PI - orientation * std::atan2(ax * by - ay * bx, ax * bx + ay * by);
    }
    std::vector<CDT::Vertex_handle> vh;
    for(std::size_t k = par; k < n; k += 2) {
      CDT::Vertex_handle h = cdt.insert(cq.uv[(L[k])]);
      h->info() = (L[k]);
      vh.push_back(h);
    }
    for(std::size_t k = 0; k < vh.size(); ++k) {
      std::size_t a = par + 2 * k, b = (a + 2) % n;
      const std::size_t c = L[(a + 1) % n];
      if(node_angle[c] < max_cut_corner) {
        // A sharp corner on a skipped node: the coarse edge cuts it, and the corner gets a quad
        // of its own, (a, c, b, x), whose fourth node x takes the corner's place on that edge.
        const SPoint_2 m = CGAL::midpoint(cq.uv[L[a]], cq.uv[L[b]]);
        const std::size_t x = cq.uv.size();
        cq.uv.push_back(m + 0.15 * (m - cq.uv[c]));
        cq.fixed.push_back(0);
        node_angle.push_back(2 * CGAL_PI);
        fine_mid[key(L[a], L[b])] = x;
        corner_quads.push_back(orientation > 0 ? std::array<std::size_t, 4>{L[a], c, L[b], x}
                                               : std::array<std::size_t, 4>{L[a], x, L[b], c});
      } else if(reflex_quads && node_angle[c] > 4 * CGAL_PI / 3) {
        // A reflex corner on a skipped node: the coarse edge would pass outside the domain. The
        // corner gets two quads, (a, c, y, x1) and (c, b, x2, y), y on its bisector inside the
        // domain; the coarse polygon runs a, y, b with x1 and x2 the midpoints of its two edges.
        const SPoint_2 &pa = cq.uv[L[a]], &pb = cq.uv[L[b]], &pc = cq.uv[c];
        const double la = std::sqrt(CGAL::squared_distance(pa, pc)), lb = std::sqrt(CGAL::squared_distance(pb, pc));
        if(!(la > 0) || !(lb > 0)) { reason = "coincident boundary nodes in the chart"; return false; }
        SK::Vector_2 bis = -((pa - pc) / la + (pb - pc) / lb);
        if(!(bis.squared_length() > 0)) { reason = "a reflex corner of 360 degrees"; return false; }
        bis = bis / std::sqrt(bis.squared_length()) * (0.25 * (la + lb));
        const std::size_t y = cq.uv.size(), x1 = y + 1, x2 = y + 2;
        cq.uv.push_back(pc + bis);
        cq.uv.push_back(pa + bis);
        cq.uv.push_back(pb + bis);
        for(int t = 0; t < 3; ++t) {
          cq.fixed.push_back(0);
          node_angle.push_back(2 * CGAL_PI);
        }
        CDT::Vertex_handle hy = cdt.insert(cq.uv[y]);
        hy->info() = y;
        fine_mid[key(L[a], y)] = x1;
        fine_mid[key(y, L[b])] = x2;
        corner_quads.push_back(orientation > 0 ? std::array<std::size_t, 4>{L[a], c, y, x1} : std::array<std::size_t, 4>{L[a], x1, y, c});
        corner_quads.push_back(orientation > 0 ? std::array<std::size_t, 4>{c, L[b], x2, y} : std::array<std::size_t, 4>{c, y, x2, L[b]});
        cdt.insert_constraint(vh[k], hy);
        cdt.insert_constraint(hy, vh[(k + 1) % vh.size()]);
        continue;
      } else
        fine_mid[key((L[a]), (L[b]))] = c;
      cdt.insert_constraint(vh[k], vh[(k + 1) % vh.size()]);
    }
    for(std::size_t k = 0; k < n; ++k) {
      mean_edge += std::sqrt(CGAL::squared_distance(cq.uv[(L[k])], cq.uv[(L[(k + 1) % n])]));
      ++nedges;
    }
  }
  mean_edge /= double(nedges);
  for(auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    if(v->info() >= cq.uv.size()) { reason = "coincident boundary nodes in the chart"; return false; }
  if(!mark_domain_by_nesting(cdt)) {
    reason = "the chart's loops enclose no area (their nodes are collinear)";
    return false;
  }
  // With `grading` (> 0), the triangles are graded from the boundary's edges (their size at a
  // point: the local boundary spacing plus `grading` times the distance): where the spacing
  // changes sharply (the faces between imprinted loops of a multisweep: a coarse loop round a fine
  // one), one size for the whole domain leaves the triangles along the fine part long and thin
  // against its edges, and so are their quads.
  typename Graded_size_criteria_2<CDT>::Size_field field;
  field.bound = opt.triangle_size_factor * mean_edge;
  field.grading = grading;
  if(grading > 0)
    for(const auto& L : loops)
      for(std::size_t k = 0; k < L.size(); ++k) {
        const double e = std::sqrt(CGAL::squared_distance(cq.uv[L[k]], cq.uv[L[(k + 1) % L.size()]]));
        const double f = std::sqrt(CGAL::squared_distance(cq.uv[L[k]], cq.uv[L[(k + L.size() - 1) % L.size()]]));
        field.x.push_back(cq.uv[L[k]]);
        field.h.push_back(opt.triangle_size_factor * 0.5 * (e + f));
      }
  if(field.x.empty()) {
    Criteria crit(opt.shape_bound, field.bound);
    CGAL::Delaunay_mesher_no_edge_refinement_2<CDT, Criteria> mesher(cdt, crit);
    mesher.init(true);
    mesher.refine_mesh();
  } else {
    Graded_size_criteria_2<CDT> crit(opt.shape_bound, field);
    CGAL::Delaunay_mesher_no_edge_refinement_2<CDT, Graded_size_criteria_2<CDT>> mesher(cdt, crit);
    mesher.init(true);
    mesher.refine_mesh();
  }
  // new vertices: mark and check that no constrained edge was split
  const std::size_t nboundary = cq.uv.size();
  for(auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v) {
    bool original = v->info() < nboundary && cq.uv[v->info()] == v->point();
    if(!original) {
      v->info() = cq.uv.size();
      cq.uv.push_back(v->point());
      cq.fixed.push_back(0);
    }
  }
  for(auto e = cdt.finite_edges_begin(); e != cdt.finite_edges_end(); ++e) {
    if(!cdt.is_constrained(*e)) continue;
    std::size_t a = e->first->vertex(cdt.cw(e->second))->info(), b = e->first->vertex(cdt.ccw(e->second))->info();
    if(!fine_mid.count(key(a, b))) { reason = "the refinement split a boundary edge"; return false; }
  }
  std::vector<std::array<std::size_t, 3>> tri;
  for(auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f)
    if(f->is_in_domain()) tri.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
  if(tri.empty()) { reason = "empty domain"; return false; }
  smooth_chart_triangulation(cq.uv, cq.fixed, tri, opt.smoothing_iterations);
  // split each triangle into three quads
  std::unordered_map<std::uint64_t, std::size_t> mid;
  auto midpoint = [&](std::size_t a, std::size_t b) {
    std::uint64_t k = key(a, b);
    auto it = fine_mid.find(k);
    if(it != fine_mid.end()) return it->second;
    auto jt = mid.find(k);
    if(jt != mid.end()) return jt->second;
    std::size_t m = cq.uv.size();
    cq.uv.push_back(CGAL::midpoint(cq.uv[a], cq.uv[b]));
    cq.fixed.push_back(0);
    mid[k] = m;
    return m;
  };
  for(const auto& v : tri) {
    std::size_t m01 = midpoint(v[0], v[1]), m12 = midpoint(v[1], v[2]), m20 = midpoint(v[2], v[0]);
    std::size_t g = cq.uv.size();
    cq.uv.push_back(CGAL::centroid(cq.uv[v[0]], cq.uv[v[1]], cq.uv[v[2]]));
    cq.fixed.push_back(0);
    cq.quads.push_back({v[0], m01, g, m20});
    cq.quads.push_back({v[1], m12, g, m01});
    cq.quads.push_back({v[2], m20, g, m12});
  }
  cq.quads.insert(cq.quads.end(), corner_quads.begin(), corner_quads.end());
  if(corner_quads_made) *corner_quads_made = !corner_quads.empty();
  node_angle.resize(cq.uv.size(), 2 * CGAL_PI);
  relieve_crowded_nodes(cq, node_angle);
  smooth_chart_mesh(cq, opt.smoothing_iterations, threads_or_all_cores(opt.number_of_threads));
  // every fine boundary node must be used (else the refinement lost a boundary edge)
  {
    std::vector<char> used(cq.uv.size(), 0);
    for(const auto& q : cq.quads)
      for(std::size_t k : q) used[k] = 1;
    for(std::size_t k = 0; k < nboundary; ++k)
      if(!used[k]) { reason = "a boundary node is not used by the quads"; return false; }
  }
  return true;
}

// The best quadrangulation of a small polygon without inner nodes: every way of cutting it into
// quads along chords between its nodes, the one whose worst quad has the largest scaled Jacobian
// (a 6-node loop, a 2 x 1 rectangle of a pocket's floor, is two quads; the general meshers put an
// inner node in it and leave a quad nearly flat). `poly`: the polygon's nodes, counter-clockwise,
// an even count; at most 10 (the cuts are enumerated). Returns the worst quad's scaled Jacobian (-2
// where there is no cut) and the quads in `out`.
inline double best_small_quadrangulation(const std::vector<SPoint_2>& uv, const std::vector<std::size_t>& poly,
                                         std::vector<std::array<std::size_t, 4>>& out)
{
  const std::size_t n = poly.size();
  out.clear();
  if(n == 2) return 1;
  if(n < 4 || n % 2) return -2;
  if(n == 4) {
    const SPoint_2 x[4] = {uv[poly[0]], uv[poly[1]], uv[poly[2]], uv[poly[3]]};
    out.push_back({poly[0], poly[1], poly[2], poly[3]});
    return quad_sj_2(x);
  }
  // the quad on the edge (poly[0], poly[1]) is (poly[0], poly[1], poly[i], poly[j]); the pieces
  // poly[1..i], poly[i..j] and poly[j..n-1, 0] are each an edge or an even polygon
  double best = -2;
  std::vector<std::array<std::size_t, 4>> qa, qb, qc;
  for(std::size_t i = 2; i + 1 < n; i += 2)
    for(std::size_t j = i + 1; j < n; j += 2) {
      const SPoint_2 x[4] = {uv[poly[0]], uv[poly[1]], uv[poly[i]], uv[poly[j]]};
      double q = quad_sj_2(x, best);
      if(q <= best) continue;
      const std::vector<std::size_t> a(poly.begin() + 1, poly.begin() + std::ptrdiff_t(i) + 1),
          b(poly.begin() + std::ptrdiff_t(i), poly.begin() + std::ptrdiff_t(j) + 1);
      std::vector<std::size_t> c(poly.begin() + std::ptrdiff_t(j), poly.end());
      c.push_back(poly[0]);
      q = (std::min)(q, best_small_quadrangulation(uv, a, qa));
      if(q <= best) continue;
      q = (std::min)(q, best_small_quadrangulation(uv, b, qb));
      if(q <= best) continue;
      q = (std::min)(q, best_small_quadrangulation(uv, c, qc));
      if(q <= best) continue;
      best = q;
      out.assign(1, {poly[0], poly[1], poly[i], poly[j]});
      out.insert(out.end(), qa.begin(), qa.end());
      out.insert(out.end(), qb.begin(), qb.end());
      out.insert(out.end(), qc.begin(), qc.end());
    }
  return best;
}

/// All-quad mesh of a planar domain (see the file comment): the split of the coarse boundary
/// triangulation (pave_chart_by_split()), or, where it made corner quads and the same split with
/// those corners cut is better, that one, kept when its worst quad scores at least 0.3. Below,
/// the best mesh without a fold of these is kept: the split with its sharp corners cut (no corner
/// quads); where the boundary's spacing changes sharply (its longest edge over 4 times its
/// shortest), the split with triangle sizes graded from the boundary's edges (growing by 0.7,
/// 0.5, 0.35 and 0.25 times the distance); the triangle pairs of a perfect matching
/// (pave_chart_by_matching()); and, while none reaches 0.3, the split on finer coarse
/// triangulations (the size bound halved, then quartered), each with every choice of the loops'
/// parities (which nodes are the coarse polygon's corners: every combination up to three loops,
/// each loop's two alone beyond), and where none of these is without a fold, the split with two
/// quads at every reflex corner on a skipped node (reflex corners an odd number of edges apart:
/// no parity puts them all on the coarse polygon). A boundary whose spacing changes sharply along a loop, or
/// between two loops close together (the faces between imprinted loops of a multisweep), leaves
/// the coarse triangles along its fine part too stretched for the split at one size. With
/// `Paving_options::adaptive_split` false, the split without corner quads, kept from 0.05 on,
/// then the matching and the finer splits, as before. `adapted` (optional): false where the kept
/// mesh is the one the plain split would give. Same arguments; `cq` keeps its boundary nodes
/// either way.
inline bool pave_chart_general(Chart_quad_mesh& cq, const std::vector<std::vector<std::size_t>>& loops, double orientation,
                               const Paving_options& opt, std::string& reason, bool* adapted = nullptr)
{
  const double poor = 0.05;  // below: a nearly degenerate quad
  // at or above: the first split is kept; below, the other meshes are tried too
  const double good = opt.adaptive_split ? 0.3 : poor;
  const Chart_quad_mesh boundary = cq;
  Chart_quad_mesh best;
  double best_q = 0;
  auto consider = [&]() {
    const double q = min_chart_quality(cq);
    if(q > best_q) { best_q = q; best = cq; }
    return q;
  };
  bool corners = false;
  if(adapted) *adapted = opt.adaptive_split;
  if(pave_chart_by_split(cq, loops, orientation, opt, reason, nullptr, false, 0, &corners)) consider();
  const bool cut_tried = corners;
  if(corners) {
    // the same split with its sharp corners cut, kept where it is better
    Chart_quad_mesh cut = boundary;
    std::string why;
    if(pave_chart_by_split(cut, loops, orientation, opt, why, nullptr, true)) {
      const double q = min_chart_quality(cut);
      if(q > best_q) {
        best_q = q;
        best = cut;
        corners = false;
      }
    }
  }
  if(best_q >= good) {
    cq = best;
    if(adapted) *adapted = corners;  // else the plain split is this one
    lift_worst_spots(cq, opt.smoothing_iterations);
    return true;
  }
  const std::string first = reason.empty() ? "a quad folds" : reason;
  if(opt.adaptive_split) {
    std::string why;
    cq = boundary;
    if(!cut_tried && pave_chart_by_split(cq, loops, orientation, opt, why, nullptr, true)) consider();
    double shortest = std::numeric_limits<double>::max(), longest = 0;
    for(const auto& L : loops)
      for(std::size_t k = 0; k < L.size(); ++k) {
        const double e = std::sqrt(CGAL::squared_distance(boundary.uv[L[k]], boundary.uv[L[(k + 1) % L.size()]]));
        shortest = (std::min)(shortest, e);
        longest = (std::max)(longest, e);
      }
    // a spacing that changes sharply (longest boundary edge over 4 times the shortest): graded sizes
    if(longest > 4 * shortest)
      for(double grading : {0.7, 0.5, 0.35, 0.25}) {
        cq = boundary;
        if(pave_chart_by_split(cq, loops, orientation, opt, why, nullptr, false, grading)) consider();
      }
  }
  cq = boundary;
  if(pave_chart_by_matching(cq, loops, opt, reason)) consider();
  const std::string second = reason.empty() ? "a quad is nearly degenerate" : reason;
  // finer coarse triangulations, every parity choice
  std::vector<std::vector<int>> choices(1, std::vector<int>(loops.size(), -1));
  if(loops.size() <= 3)
    for(std::size_t mask = 0; mask < (std::size_t(1) << loops.size()); ++mask) {
      std::vector<int> p(loops.size());
      for(std::size_t l = 0; l < loops.size(); ++l) p[l] = int((mask >> l) & 1);
      choices.push_back(p);
    }
  else
    for(std::size_t l = 0; l < loops.size(); ++l)
      for(int v : {0, 1}) {
        std::vector<int> p(loops.size(), -1);
        p[l] = v;
        choices.push_back(p);
      }
  for(double scale : {0.5, 0.25}) {
    if(best_q >= good) break;
    Paving_options o = opt;
    o.triangle_size_factor = opt.triangle_size_factor * scale;
    for(const auto& p : choices) {
      cq = boundary;
      std::string why;
      if(!pave_chart_by_split(cq, loops, orientation, o, why, &p)) continue;
      consider();
    }
  }
  // reflex corners on skipped nodes whatever the parities (corners an odd number of edges apart,
  // the ends of a cross's arms): the split with two quads at each such corner, tried only where
  // nothing above gave a mesh without a fold
  for(const auto& p : choices) {
    if(best_q > 0) break;
    cq = boundary;
    std::string why;
    if(pave_chart_by_split(cq, loops, orientation, opt, why, &p, false, 0, nullptr, true)) consider();
  }
  if(best_q > 0) {
    cq = best;
    lift_worst_spots(cq, opt.smoothing_iterations);
    return true;
  }
  cq = boundary;
  reason = first + "; by triangle pairs: " + second + "; by finer splits: a quad folds at every size and parity";
  return false;
}

// The narrow strips of a planar domain: boundary nodes that face each other in pairs across a
// gap under a quarter of their boundary spacing (each the other's nearest boundary node, not a
// neighbour along its loop, the segment between them inside the domain), two successive pairs
// along both sides making a quad of scaled Jacobian above 0.3: a slot's side beside a pocket's
// seen along a multisweep, a thin rib. The meshers' triangles cannot be that thin (their
// coarse polygon skips every other node), so they fill such a gap with slivers; one row of quads
// between the facing nodes is the mesh a person would make. `strip` gets those quads
// (counter-clockwise in the chart), `rest` the loops of the domain without them, in the
// orientation of `loops` (the outer one first), or none where the strips are the whole domain.
// False where there is no strip, or where the rest is not one domain of even loops (a strip
// across a neck of the domain).
inline bool narrow_strips(const Chart_quad_mesh& cq, const std::vector<std::vector<std::size_t>>& loops, double orientation,
                          std::vector<std::array<std::size_t, 4>>& strip, std::vector<std::vector<std::size_t>>& rest)
{
  const std::size_t NONE = std::size_t(-1), N = cq.uv.size();
  strip.clear();
  rest.clear();
  // the loops with the domain on their left
  std::vector<std::size_t> nxt(N, NONE), prv(N, NONE), nodes;
  for(const auto& L0 : loops) {
    std::vector<std::size_t> L = L0;
    if(orientation < 0) std::reverse(L.begin(), L.end());
    if(L.size() < 3) return false;
    for(std::size_t k = 0; k < L.size(); ++k) {
      if(nxt[L[k]] != NONE) return false;  // a node on two loops
      nxt[L[k]] = L[(k + 1) % L.size()];
      prv[L[(k + 1) % L.size()]] = L[k];
      nodes.push_back(L[k]);
    }
  }
  auto d = [&](std::size_t a, std::size_t b) { return std::sqrt(CGAL::squared_distance(cq.uv[a], cq.uv[b])); };
  std::vector<double> h(N, 0);
  for(std::size_t a : nodes) h[a] = (std::min)(d(a, nxt[a]), d(a, prv[a]));
  // each node's nearest boundary node within a quarter of the spacing of both (nodes by x)
  std::vector<std::size_t> by_x = nodes;
  std::sort(by_x.begin(), by_x.end(), [&](std::size_t a, std::size_t b) { return cq.uv[a].x() < cq.uv[b].x(); });
  std::vector<std::size_t> mate(N, NONE);
  for(std::size_t i = 0; i < by_x.size(); ++i) {
    const std::size_t a = by_x[i];
    double best = 0.25 * h[a];
    for(int dir : {-1, 1})
      for(std::size_t j = i; dir < 0 ? j-- > 0 : ++j < by_x.size();) {
        const std::size_t b = by_x[j];
        if(std::abs(cq.uv[b].x() - cq.uv[a].x()) >= best) break;
        if(b == nxt[a] || b == prv[a]) continue;
        const double e = d(a, b);
        if(e < best && e < 0.25 * h[b]) { best = e; mate[a] = b; }
      }
  }
  // the domain's boundary edges, for the test that a pair's segment is inside it
  auto proper_cross = [](const SPoint_2& p, const SPoint_2& q, const SPoint_2& r, const SPoint_2& t) {
    auto o = [](const SPoint_2& a, const SPoint_2& b, const SPoint_2& c) {
      return (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    };
    return ((o(p, q, r) > 0) != (o(p, q, t) > 0)) && ((o(r, t, p) > 0) != (o(r, t, q) > 0));
  };
  auto inside = [&](const SPoint_2& p) {
    bool in = false;
    for(std::size_t a : nodes) {
      const SPoint_2 &u = cq.uv[a], &v = cq.uv[nxt[a]];
      if((u.y() > p.y()) != (v.y() > p.y()) && p.x() < (v.x() - u.x()) * (p.y() - u.y()) / (v.y() - u.y()) + u.x()) in = !in;
    }
    return in;
  };
  std::vector<char> paired(N, 0);
  for(std::size_t a : nodes) {
    const std::size_t b = mate[a];
    if(b == NONE || mate[b] != a || a > b) continue;
    const SPoint_2 m((cq.uv[a].x() + cq.uv[b].x()) / 2, (cq.uv[a].y() + cq.uv[b].y()) / 2);
    if(!inside(m)) continue;
    bool crosses = false;
    for(std::size_t u : nodes) {
      const std::size_t v = nxt[u];
      if(u == a || u == b || v == a || v == b) continue;
      if(proper_cross(cq.uv[a], cq.uv[b], cq.uv[u], cq.uv[v])) { crosses = true; break; }
    }
    if(!crosses) paired[a] = paired[b] = 1;
  }
  // quads between two successive pairs: (a, next a, previous b, b)
  std::set<std::array<std::size_t, 4>> seen;
  for(std::size_t a : nodes) {
    if(!paired[a]) continue;
    const std::size_t b = mate[a], a2 = nxt[a], b2 = prv[b];
    if(!paired[a2] || mate[a2] != b2 || a2 == b || b2 == a || a2 == b2) continue;
    const SPoint_2 x[4] = {cq.uv[a], cq.uv[a2], cq.uv[b2], cq.uv[b]};
    if(!(quad_sj_2(x) > 0.3)) continue;
    std::array<std::size_t, 4> key = {{a, a2, b2, b}};
    std::sort(key.begin(), key.end());
    if(seen.insert(key).second) strip.push_back({{a, a2, b2, b}});
  }
  if(strip.empty()) return false;
  // the rest's boundary: the domain's edges less those of the strip, and the strip's edges
  // reversed where they are not the domain's (edges shared by two quads of a strip cancel)
  std::set<std::pair<std::size_t, std::size_t>> edges;
  for(std::size_t a : nodes) edges.insert({a, nxt[a]});
  for(const auto& q : strip)
    for(int k = 0; k < 4; ++k) {
      const std::size_t u = q[std::size_t(k)], v = q[std::size_t((k + 1) % 4)];
      if(!edges.erase({u, v})) edges.insert({v, u});
    }
  std::map<std::size_t, std::size_t> out;
  for(const auto& e : edges)
    if(!out.insert({e.first, e.second}).second) { strip.clear(); return false; }  // a node on two loops of the rest
  std::set<std::size_t> done;
  std::size_t outer = NONE;
  for(const auto& e : out) {
    if(done.count(e.first)) continue;
    std::vector<std::size_t> L;
    for(std::size_t v = e.first; !done.count(v); ) {
      done.insert(v);
      L.push_back(v);
      auto it = out.find(v);
      if(it == out.end()) { strip.clear(); rest.clear(); return false; }
      v = it->second;
    }
    double area = 0;
    for(std::size_t k = 0; k < L.size(); ++k) {
      const SPoint_2 &p = cq.uv[L[k]], &q = cq.uv[L[(k + 1) % L.size()]];
      area += p.x() * q.y() - p.y() * q.x();
    }
    if(L.size() < 4 || L.size() % 2 || (area > 0 && outer != NONE)) { strip.clear(); rest.clear(); return false; }
    if(area > 0) outer = rest.size();
    if(orientation < 0) std::reverse(L.begin(), L.end());
    rest.push_back(L);
  }
  if(!rest.empty() && outer == NONE) { strip.clear(); rest.clear(); return false; }
  if(outer != NONE) std::swap(rest[0], rest[outer]);
  return true;
}

/// All-quad mesh of a planar domain: pave_chart_general(); a domain of one loop of at most 10
/// nodes takes the best cut of its polygon into quads (best_small_quadrangulation()) instead
/// where that one's worst quad is better. Same arguments (`adapted` as pave_chart_general() sets
/// it); `cq` keeps its boundary nodes either way.
inline bool pave_chart(Chart_quad_mesh& cq, const std::vector<std::vector<std::size_t>>& loops, double orientation,
                       const Paving_options& opt, std::string& reason, bool* adapted = nullptr, bool strips = true)
{
  // a degenerate boundary has no all-quad mesh (and the meshers' triangulations would be built on
  // coincident or folded constraints): two consecutive nodes at one point, a loop that turns back
  // on itself at a node, a loop without area (twice the signed area of each loop, kept)
  std::vector<double> areas(loops.size(), 0.);
  for(std::size_t l = 0; l < loops.size(); ++l) {
    const auto& L = loops[l];
    const std::size_t n = L.size();
    double& area = areas[l];
    double scale = 0;
    for(std::size_t k = 0; k < n; ++k) {
      const SPoint_2 &p = cq.uv[L[(k + n - 1) % n]], &c = cq.uv[L[k]], &q = cq.uv[L[(k + 1) % n]];
      const double ax = c.x() - p.x(), ay = c.y() - p.y(), bx = q.x() - c.x(), by = q.y() - c.y();
      const double la = std::sqrt(ax * ax + ay * ay), lb = std::sqrt(bx * bx + by * by);
      scale = (std::max)(scale, lb);
      area += c.x() * q.y() - c.y() * q.x();
      if(!(lb > 0)) {
        reason = "loop " + std::to_string(l) + " of the chart has two consecutive nodes at one point";
        return false;
      }
      if(std::abs(ax * by - ay * bx) <= 1e-12 * la * lb && ax * bx + ay * by < 0) {
        reason = "loop " + std::to_string(l) + " of the chart turns back on itself at its node " + std::to_string(k);
        return false;
      }
    }
    if(n > 0 && !(std::abs(area) > 1e-12 * scale * scale)) {
      reason = "loop " + std::to_string(l) + " of the chart encloses no area";
      return false;
    }
  }
  // narrow strips (narrow_strips()): the rest paved alone, kept where its worst quad is better
  std::vector<std::array<std::size_t, 4>> strip;
  std::vector<std::vector<std::size_t>> rest;
  if(strips && narrow_strips(cq, loops, orientation, strip, rest)) {
    const Chart_quad_mesh boundary = cq;
    const bool whole = pave_chart(cq, loops, orientation, opt, reason, adapted, false);
    // the rest on a chart of its own nodes (the meshers take every node of a chart as a node of
    // its boundary), its new nodes then appended
    const std::size_t NONE = std::size_t(-1);
    Chart_quad_mesh sub;
    std::vector<std::size_t> to_cq, local(boundary.uv.size(), NONE);
    std::vector<std::vector<std::size_t>> sub_loops;
    for(const auto& L : rest) {
      sub_loops.emplace_back();
      for(std::size_t v : L) {
        if(local[v] == NONE) {
          local[v] = sub.uv.size();
          sub.uv.push_back(boundary.uv[v]);
          sub.fixed.push_back(boundary.fixed[v]);
          to_cq.push_back(v);
        }
        sub_loops.back().push_back(local[v]);
      }
    }
    std::string why;
    bool cut_adapted = false;
    if(rest.empty() || pave_chart(sub, sub_loops, orientation, opt, why, &cut_adapted, false)) {
      Chart_quad_mesh cut = boundary;
      for(std::size_t k = to_cq.size(); k < sub.uv.size(); ++k) {
        to_cq.push_back(cut.uv.size());
        cut.uv.push_back(sub.uv[k]);
        cut.fixed.push_back(sub.fixed[k]);
      }
      for(const auto& q : sub.quads) cut.quads.push_back({{to_cq[q[0]], to_cq[q[1]], to_cq[q[2]], to_cq[q[3]]}});
      cut.quads.insert(cut.quads.end(), strip.begin(), strip.end());
      const double q = min_chart_quality(cut);
      if(q > 0 && (!whole || q > min_chart_quality(cq))) {
        cq = cut;
        reason.clear();
        if(adapted) *adapted = cut_adapted;
        return true;
      }
    }
    return whole;
  }
  if(loops.size() != 1 || loops[0].size() < 6 || loops[0].size() > 10 || loops[0].size() % 2)
    return pave_chart_general(cq, loops, orientation, opt, reason, adapted);
  std::vector<std::size_t> poly = loops[0];
  if(areas[0] < 0) std::reverse(poly.begin(), poly.end());
  std::vector<std::array<std::size_t, 4>> cut;
  const double cut_q = best_small_quadrangulation(cq.uv, poly, cut);
  const Chart_quad_mesh boundary = cq;
  const bool general = pave_chart_general(cq, loops, orientation, opt, reason, adapted);
  if(cut_q > 0 && (!general || cut_q > min_chart_quality(cq))) {
    cq = boundary;
    cq.quads = cut;
    reason.clear();
    return true;
  }
  return general;
}

} // namespace internal

/// All-quad mesh of surface `s` from the curve nodes of its loops (see the file comment). The
/// new nodes are added to `mesh` (owner: the surface), the quads returned in `quads`, oriented
/// like the surface. Returns false with `reason` (odd or too short loop, surface not chartable on
/// a plane, a boundary edge split, a fold).
inline bool mesh_paved_surface(const Faceted_brep& brep, Index s, const Curve_meshes& cm, Sweep_mesh& mesh,
                               std::vector<Sweep_mesh::Quad>& quads, std::string& reason,
                               const Paving_options& opt = Paving_options())
{
  using namespace internal;

  const auto& S = brep.surfaces[s];
  quads.clear();
  if(S.loops.empty()) { reason = "surface without a loop"; return false; }
  std::vector<std::vector<Mesh_node_index>> loops;
  for(const auto& L : S.loops) loops.push_back(cm.loop_nodes(L));
  const std::size_t outer = outer_loop_index(mesh, loops);
  Meshed_surface_geometry geo(brep, s);
  Loop_plane_3<SK> plane;
  try { plane = loop_plane(mesh, loops[outer]); }
  catch(const Input_error& e) { reason = e.what(); return false; }
  if(!geo.build_chart(plane)) {
    // a curved surface: its mean value parameterization onto the disk, when it is disk-like
    std::vector<std::array<SPoint_2, 3>> uv;
    std::string why;
    if(loops.size() != 1) why = "it has " + std::to_string(loops.size()) + " loops";
    else if(mean_value_disk_map(brep, s, uv, why) && !geo.build_chart(uv)) why = "its parameterization folds";
    if(!why.empty()) {
      reason = "the surface is not one-to-one on the plane of its outer loop and has no disk chart (" + why + ")";
      return false;
    }
  }
  // local nodes: boundary nodes first
  Chart_quad_mesh cq;
  std::unordered_map<Mesh_node_index, std::size_t> local;
  std::vector<Mesh_node_index> global;
  auto local_of = [&](Mesh_node_index g) {
    auto it = local.find(g);
    if(it != local.end()) return it->second;
    std::size_t k = cq.uv.size();
    local[g] = k;
    cq.uv.push_back(geo.to_chart(mesh.nodes[g]));
    cq.fixed.push_back(1);
    global.push_back(g);
    return k;
  };
  std::vector<std::vector<std::size_t>> lloops;
  for(const auto& L : loops) {
    lloops.emplace_back();
    for(Mesh_node_index g : L) lloops.back().push_back(local_of(g));
  }
  const std::size_t nboundary = cq.uv.size();
  if(!pave_chart(cq, lloops, geo.chart_orientation(), opt, reason)) return false;
  global.resize(cq.uv.size(), Mesh_node_index(-1));
  // lift to the triangulation
  for(std::size_t k = nboundary; k < cq.uv.size(); ++k) global[k] = mesh.add_node(geo.lift(cq.uv[k]), Mesh_node_owner{2, S.id});
  for(const auto& q : cq.quads) {
    Sweep_mesh::Quad Q = {global[q[0]], global[q[1]], global[q[2]], global[q[3]]};
    if(geo.chart_orientation() < 0) std::swap(Q[1], Q[3]);
    quads.push_back(Q);
  }
  std::size_t folded = 0;
  min_quad_quality(mesh, quads, geo, &folded);
  if(folded) { reason = std::to_string(folded) + " folded quad(s)"; return false; }
  return true;
}

/// The target mesh of a one-to-one sweep: the quads of the source surface `ss` (`source_quads`)
/// carried onto the target surface `ts`. `image` maps every boundary node of the source to its
/// target boundary node (through the linking surfaces' columns); the interior nodes are moved by
/// the harmonic cage of the source loops (Cai & Tautges 2014, §3.3, Algorithm 1 step 8) and
/// mapped onto the target's triangulation. Returns false with `reason` when a node has no image,
/// the target cannot be charted on a plane, or a quad folds.
inline bool morph_source_mesh(const Faceted_brep& brep, Index ss, Index ts, const Curve_meshes& cm, Sweep_mesh& mesh,
                              const std::vector<Sweep_mesh::Quad>& source_quads,
                              const std::unordered_map<Mesh_node_index, Mesh_node_index>& image,
                              std::vector<Sweep_mesh::Quad>& quads, std::string& reason, int smoothing_iterations = 12)
{
  using namespace internal;
  quads.clear();
  std::vector<std::vector<Mesh_node_index>> loops;
  for(const auto& L : brep.surfaces[ss].loops) loops.push_back(cm.loop_nodes(L));
  const std::size_t outer = outer_loop_index(mesh, loops);
  std::swap(loops[0], loops[outer]);
  std::vector<std::vector<Mesh_node_index>> tloops(loops.size());
  for(std::size_t l = 0; l < loops.size(); ++l)
    for(Mesh_node_index n : loops[l]) {
      auto it = image.find(n);
      if(it == image.end()) { reason = "source boundary node without a target image"; return false; }
      tloops[l].push_back(it->second);
    }
  Loop_plane_3<SK> sp, tp;
  try {
    sp = loop_plane(mesh, loops[0]);
    tp = loop_plane(mesh, tloops[0]);
  } catch(const Input_error& e) { reason = e.what(); return false; }
  std::vector<std::vector<SPoint_2>> cage(loops.size()), deformed(loops.size());
  for(std::size_t l = 0; l < loops.size(); ++l)
    for(std::size_t k = 0; k < loops[l].size(); ++k) {
      cage[l].push_back(sp.to_2(mesh.nodes[loops[l][k]]));
      deformed[l].push_back(tp.to_2(mesh.nodes[tloops[l][k]]));
    }
  // interior nodes of the source mesh
  std::unordered_map<Mesh_node_index, std::size_t> interior;
  std::vector<Mesh_node_index> inodes;
  std::vector<SPoint_2> ipts;
  for(const auto& q : source_quads)
    for(Mesh_node_index n : q)
      if(!image.count(n) && !interior.count(n)) {
        interior[n] = inodes.size();
        inodes.push_back(n);
        ipts.push_back(sp.to_2(mesh.nodes[n]));
      }
  std::vector<SPoint_2> moved;
  try {
    if(!ipts.empty()) {
      Cage_options co;
      Harmonic_cage_2<SK> hc(cage, co);
      moved = hc.morph(deformed, ipts);
    }
  } catch(const std::exception& e) {
    reason = std::string("harmonic cage: ") + e.what();
    return false;
  }
  Meshed_surface_geometry geo(brep, ts);
  const bool chart_ok = geo.build_chart(tp);
  // chart mesh on the target: boundary fixed, interior from the morph
  Chart_quad_mesh cq;
  std::unordered_map<Mesh_node_index, std::size_t> local;
  std::vector<Mesh_node_index> global;
  for(const auto& L : tloops)
    for(Mesh_node_index n : L)
      if(!local.count(n)) { local[n] = cq.uv.size(); cq.uv.push_back(tp.to_2(mesh.nodes[n])); cq.fixed.push_back(1); global.push_back(n); }
  const std::size_t nb = cq.uv.size();
  for(std::size_t k = 0; k < moved.size(); ++k) { cq.uv.push_back(moved[k]); cq.fixed.push_back(0); global.push_back(Mesh_node_index(-1)); }
  auto loc = [&](Mesh_node_index n) {
    auto it = image.find(n);
    if(it != image.end()) return local[it->second];
    return nb + interior[n];
  };
  for(const auto& q : source_quads) cq.quads.push_back({loc(q[0]), loc(q[1]), loc(q[2]), loc(q[3])});
  // the quads are ccw in the source chart; make them ccw in the target chart for the smoother
  bool reversed_in_chart = false;
  {
    double a = 0;
    for(const auto& q : cq.quads)
      for(int k = 0; k < 4; ++k) {
        const SPoint_2 &p = cq.uv[q[k]], &r = cq.uv[q[(k + 1) % 4]];
        a += p.x() * r.y() - p.y() * r.x();
      }
    if(a < 0) {
      reversed_in_chart = true;
      for(auto& q : cq.quads) std::swap(q[1], q[3]);
    }
  }
  // the morph keeps the source's quads where the target is congruent to the source (a
  // translated, rotated or scaled copy) or nearly so: the target is smoothed only where the morph
  // left it worse than the source in its own chart, so that a target is not pulled apart from
  // the source it is swept from (and not smoothed twice at the cost of the source's paving)
  double source_quality = -1;
  {
    Chart_quad_mesh sq;
    sq.uv.resize(cq.uv.size());
    for(std::size_t l = 0; l < loops.size(); ++l)
      for(std::size_t k = 0; k < loops[l].size(); ++k) sq.uv[local[tloops[l][k]]] = cage[l][k];
    for(std::size_t k = 0; k < ipts.size(); ++k) sq.uv[nb + k] = ipts[k];
    sq.quads = cq.quads;
    source_quality = min_chart_quality(sq);
    for(auto& q : sq.quads) std::swap(q[1], q[3]);
    source_quality = (std::max)(source_quality, min_chart_quality(sq));
  }
  if(chart_ok && min_chart_quality(cq) < source_quality - 1e-3) {
    smooth_chart_mesh(cq, smoothing_iterations);
    lift_worst_spots(cq, smoothing_iterations);
  }
  const int ts_id = brep.surfaces[ts].id;
  for(std::size_t k = nb; k < cq.uv.size(); ++k) {
    SPoint_3 p = chart_ok ? geo.lift(cq.uv[k]) : geo.project(tp.lift(cq.uv[k]));
    global[k] = mesh.add_node(p, Mesh_node_owner{2, ts_id});
  }
  for(const auto& q : cq.quads) quads.push_back({global[q[0]], global[q[1]], global[q[2]], global[q[3]]});
  // orientation of the target surface
  double vote = 0;
  for(const auto& f : quads) {
    auto x = element_points(mesh, f);
    vote += CGAL::cross_product(x[2] - x[0], x[3] - x[1]) * geo.normal_at(CGAL::centroid(x[0], x[1], x[2], x[3]));
  }
  if(vote < 0)
    for(auto& f : quads) std::swap(f[1], f[3]);
  (void)reversed_in_chart;
  std::size_t folded = 0;
  min_quad_quality(mesh, quads, geo, &folded);
  if(folded) { reason = std::to_string(folded) + " folded quad(s) after the morph"; return false; }
  return true;
}

} // namespace Sweep
} // namespace CGAL

#endif
