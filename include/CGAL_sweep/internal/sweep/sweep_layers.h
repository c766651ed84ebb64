// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_INTERNAL_SWEEP_SWEEP_LAYERS_H
#define CGAL_SWEEP_INTERNAL_SWEEP_SWEEP_LAYERS_H

/// \file sweep_layers.h
/// The layers of a one-to-one sweep, read from the topology of its surface meshes alone: layer 0
/// is the boundary of the source mesh; walking the structured quads of the linking surfaces away
/// from the source row by row gives the boundary loops of layer k, down to the target (the
/// "buildLayers" step of Cai & Tautges 2014, Algorithm 1, line 2). Submapped linking surfaces work
/// the same way: only the quads and their edges are used, not the surfaces' logical rectangles.
/// The interior nodes of the target are matched to those of the source by walking both quad meshes
/// from the matched boundary (the target is the source mesh morphed onto it, so the two are
/// isomorphic).

#include <CGAL_sweep/Sweep_mesh.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <deque>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep {
namespace internal {

/// A reason why a volume cannot be swept from its surface meshes (caught by sweep_hexahedra()).
struct Sweep_failure : std::runtime_error
{
  explicit Sweep_failure(const std::string& s, int layer_ = -1) : std::runtime_error(s), layer(layer_) {}
  int layer;
};

inline std::uint64_t edge_key(Mesh_node_index a, Mesh_node_index b)
{
  if(a > b) std::swap(a, b);
  return (std::uint64_t(a) << 32) | std::uint64_t(b);
}

/// Up to two quads on one mesh edge (more is a non-manifold mesh and an error).
struct Edge_quads
{
  std::uint32_t q[2] = {std::uint32_t(-1), std::uint32_t(-1)};
  int count = 0;
};

typedef std::unordered_map<std::uint64_t, Edge_quads> Edge_quad_map;

template <class Quads>
Edge_quad_map edge_quads(const Quads& quads, const std::string& what)
{
  Edge_quad_map m;
  m.reserve(quads.size() * 2 + 8);
  for(std::uint32_t i = 0; i < quads.size(); ++i)
    for(int c = 0; c < 4; ++c) {
      Edge_quads& e = m[edge_key(quads[i][c], quads[i][(c + 1) % 4])];
      if(e.count == 2)
        throw Sweep_failure("the mesh of " + what + " is not manifold: mesh edge (" + std::to_string(quads[i][c]) +
                            ", " + std::to_string(quads[i][(c + 1) % 4]) + ") has more than two quads");
      e.q[e.count++] = i;
    }
  return m;
}

/// The other corner of quad `q` adjacent to corner node `a`, not `b` (`b` adjacent to `a`).
inline Mesh_node_index across(const Sweep_mesh::Quad& q, Mesh_node_index a, Mesh_node_index b)
{
  for(int c = 0; c < 4; ++c)
    if(q[c] == a) return q[(c + 1) % 4] == b ? q[(c + 3) % 4] : q[(c + 1) % 4];
  return Mesh_node_index(-1);
}

/// The layers of one one-to-one sweep. Source nodes are numbered locally: the boundary nodes loop
/// by loop first (`loop_begin`), then the interior nodes.
struct Sweep_layers
{
  std::vector<Mesh_node_index> source_nodes;        ///< local -> mesh node
  std::vector<std::array<std::uint32_t, 4> > source_quads;  ///< local numbering, as in the mesh
  std::vector<std::size_t> loop_begin;              ///< loop l = boundary nodes [loop_begin[l], loop_begin[l+1])
  std::size_t number_of_boundary_nodes = 0;
  std::size_t number_of_layers = 0;                 ///< hexahedron layers n (node layers 0..n)
  /// Boundary node i of node layer k: `boundary[k * number_of_boundary_nodes + i]`.
  std::vector<Mesh_node_index> boundary;
  /// Target node of each interior source node (local index - number_of_boundary_nodes).
  std::vector<Mesh_node_index> target_interior;

  std::size_t number_of_loops() const { return loop_begin.size() - 1; }
  std::size_t number_of_interior_nodes() const { return source_nodes.size() - number_of_boundary_nodes; }
  Mesh_node_index boundary_node(std::size_t k, std::size_t i) const { return boundary[k * number_of_boundary_nodes + i]; }
};

/// Reads the layers of a sweep from the quads of its source, target and linking surfaces.
/// \throws Sweep_failure naming the surface and the mesh edge when the meshes do not make a sweep
/// (a source boundary edge on no linking quad, linking quads that are not structured rows, a
/// target that is not the source mesh morphed onto it).
inline Sweep_layers extract_sweep_layers(const Sweep_mesh& mesh, int source, int target, const std::vector<int>& linking)
{
  const Sweep_mesh::Surface_patch* sp = mesh.surface(source);
  const Sweep_mesh::Surface_patch* tp = mesh.surface(target);
  if(sp == nullptr || sp->quads.empty()) throw Sweep_failure("source surface " + std::to_string(source) + " has no quads");
  if(tp == nullptr || tp->quads.empty()) throw Sweep_failure("target surface " + std::to_string(target) + " has no quads");
  const std::string sname = "source surface " + std::to_string(source);
  const std::string tname = "target surface " + std::to_string(target);
  const Edge_quad_map sedges = edge_quads(sp->quads, sname);
  const Edge_quad_map tedges = edge_quads(tp->quads, tname);
  std::vector<Sweep_mesh::Quad> lquads;
  for(int id : linking) {
    const Sweep_mesh::Surface_patch* lp = mesh.surface(id);
    if(lp == nullptr || lp->quads.empty()) throw Sweep_failure("linking surface " + std::to_string(id) + " has no quads");
    lquads.insert(lquads.end(), lp->quads.begin(), lp->quads.end());
  }
  const Edge_quad_map ledges = edge_quads(lquads, "the linking surfaces");

  Sweep_layers L;
  // Boundary loops of the source: boundary edges in the quads' direction, one successor per node.
  std::unordered_map<Mesh_node_index, Mesh_node_index> next;
  std::vector<Mesh_node_index> starts;
  for(const auto& q : sp->quads)
    for(int c = 0; c < 4; ++c)
      if(sedges.at(edge_key(q[c], q[(c + 1) % 4])).count == 1) {
        if(!next.emplace(q[c], q[(c + 1) % 4]).second)
          throw Sweep_failure("the mesh of " + sname + " is pinched at node " + std::to_string(q[c]) +
                              " (two boundary loops touch)");
        starts.push_back(q[c]);
      }
  std::unordered_map<Mesh_node_index, std::uint32_t> local;
  local.reserve(sp->quads.size() * 2);
  L.loop_begin.push_back(0);
  for(Mesh_node_index s : starts) {
    if(local.count(s)) continue;
    Mesh_node_index v = s;
    do {
      local.emplace(v, std::uint32_t(L.source_nodes.size()));
      L.source_nodes.push_back(v);
      auto it = next.find(v);
      if(it == next.end()) throw Sweep_failure("the boundary of " + sname + " is not closed at node " + std::to_string(v));
      v = it->second;
    } while(v != s);
    L.loop_begin.push_back(L.source_nodes.size());
  }
  L.number_of_boundary_nodes = L.source_nodes.size();
  for(const auto& q : sp->quads) {
    std::array<std::uint32_t, 4> lq;
    for(int c = 0; c < 4; ++c) {
      auto r = local.emplace(q[c], std::uint32_t(L.source_nodes.size()));
      if(r.second) L.source_nodes.push_back(q[c]);
      lq[c] = r.first->second;
    }
    L.source_quads.push_back(lq);
  }

  // Walk the linking quads row by row, each loop on its own; all loops must reach the target
  // after the same number of rows.
  const std::size_t nb = L.number_of_boundary_nodes;
  std::vector<std::vector<Mesh_node_index> > rows(1, L.source_nodes);
  rows[0].resize(nb);
  std::vector<std::uint32_t> prev(nb, std::uint32_t(-1)), cur(nb);
  for(std::size_t step = 0;; ++step) {
    if(step > lquads.size())
      throw Sweep_failure("the linking quads do not lead from " + sname + " to " + tname + " (they close on themselves)");
    const std::vector<Mesh_node_index>& row = rows.back();
    std::size_t ended = 0;
    for(std::size_t l = 0; l + 1 < L.loop_begin.size(); ++l)
      for(std::size_t i = L.loop_begin[l]; i < L.loop_begin[l + 1]; ++i) {
        const std::size_t j = i + 1 == L.loop_begin[l + 1] ? L.loop_begin[l] : i + 1;
        auto it = ledges.find(edge_key(row[i], row[j]));
        std::uint32_t q = std::uint32_t(-1);
        if(it != ledges.end())
          for(int c = 0; c < it->second.count; ++c)
            if(it->second.q[c] != prev[i]) q = it->second.q[c];
        if(q == std::uint32_t(-1) && step == 0)
          throw Sweep_failure("mesh edge (" + std::to_string(row[i]) + ", " + std::to_string(row[j]) + ") of the boundary of " +
                              sname + " lies on no linking quad");
        cur[i] = q;
        if(q == std::uint32_t(-1)) ++ended;
      }
    if(ended == nb) break;
    if(ended != 0)
      throw Sweep_failure("the linking quads are not structured rows between " + sname + " and " + tname +
                              ": some columns reach the target after " + std::to_string(step) + " layers, others do not",
                          int(step));
    std::vector<Mesh_node_index> up(nb, Mesh_node_index(-1));
    for(std::size_t l = 0; l + 1 < L.loop_begin.size(); ++l)
      for(std::size_t i = L.loop_begin[l]; i < L.loop_begin[l + 1]; ++i) {
        const std::size_t j = i + 1 == L.loop_begin[l + 1] ? L.loop_begin[l] : i + 1;
        const Sweep_mesh::Quad& q = lquads[cur[i]];
        const Mesh_node_index ui = across(q, row[i], row[j]), uj = across(q, row[j], row[i]);
        for(auto pr : {std::make_pair(i, ui), std::make_pair(j, uj)}) {
          if(up[pr.first] != Mesh_node_index(-1) && up[pr.first] != pr.second)
            throw Sweep_failure("the linking quads are not structured at node " + std::to_string(row[pr.first]) +
                                    " (layer " + std::to_string(step) + "): the quads on its two sides lead to different nodes",
                                int(step));
          up[pr.first] = pr.second;
        }
      }
    prev = cur;
    rows.push_back(std::move(up));
  }
  L.number_of_layers = rows.size() - 1;
  if(L.number_of_layers == 0) throw Sweep_failure(sname + " has no linking quads");
  // The last row must be the boundary of the target.
  const std::vector<Mesh_node_index>& last = rows.back();
  for(std::size_t l = 0; l + 1 < L.loop_begin.size(); ++l)
    for(std::size_t i = L.loop_begin[l]; i < L.loop_begin[l + 1]; ++i) {
      const std::size_t j = i + 1 == L.loop_begin[l + 1] ? L.loop_begin[l] : i + 1;
      auto it = tedges.find(edge_key(last[i], last[j]));
      if(it == tedges.end() || it->second.count != 1)
        throw Sweep_failure("the linking quads from " + sname + " end at mesh edge (" + std::to_string(last[i]) + ", " +
                                std::to_string(last[j]) + "), which is not on the boundary of " + tname,
                            int(L.number_of_layers));
    }
  L.boundary.reserve(rows.size() * nb);
  for(const auto& r : rows) L.boundary.insert(L.boundary.end(), r.begin(), r.end());

  // Match the target mesh to the source mesh quad by quad, from the boundary inwards.
  const std::size_t ns = L.source_nodes.size();
  std::vector<Mesh_node_index> to_target(ns, Mesh_node_index(-1));
  for(std::size_t i = 0; i < nb; ++i) to_target[i] = last[i];
  const Edge_quad_map& S = sedges;
  std::vector<std::uint32_t> match(sp->quads.size(), std::uint32_t(-1));
  std::vector<char> tused(tp->quads.size(), 0);
  std::deque<std::pair<std::uint32_t, std::uint32_t> > queue;
  auto fail = [&](const std::string& why) {
    return Sweep_failure("the mesh of " + tname + " is not the mesh of " + sname + " morphed onto it: " + why);
  };
  auto try_match = [&](std::uint32_t sq, std::uint32_t tq) {
    if(match[sq] != std::uint32_t(-1)) {
      if(match[sq] != tq) throw fail("source quad " + std::to_string(sq) + " meets two target quads");
      return;
    }
    if(tused[tq]) throw fail("target quad " + std::to_string(tq) + " meets two source quads");
    match[sq] = tq;
    tused[tq] = 1;
    queue.emplace_back(sq, tq);
  };
  auto seed = [&](std::uint32_t sq, const std::uint64_t skey, const std::uint64_t tkey, std::uint32_t from_t) {
    (void)skey;
    auto it = tedges.find(tkey);
    if(it == tedges.end()) throw fail("no target quad on a mapped edge");
    for(int c = 0; c < it->second.count; ++c)
      if(it->second.q[c] != from_t) { try_match(sq, it->second.q[c]); return; }
    throw fail("a target edge has fewer quads than its source edge");
  };
  for(std::uint32_t sq = 0; sq < sp->quads.size(); ++sq) {
    const auto& lq = L.source_quads[sq];
    for(int c = 0; c < 4; ++c) {
      const std::uint32_t a = lq[c], b = lq[(c + 1) % 4];
      if(a < nb && b < nb && S.at(edge_key(sp->quads[sq][c], sp->quads[sq][(c + 1) % 4])).count == 1) {
        seed(sq, 0, edge_key(to_target[a], to_target[b]), std::uint32_t(-1));
        break;
      }
    }
  }
  while(!queue.empty()) {
    const std::uint32_t sq = queue.front().first, tq = queue.front().second;
    queue.pop_front();
    const auto& lq = L.source_quads[sq];
    const Sweep_mesh::Quad& T = tp->quads[tq];
    // Align: find a corner of sq whose target is known and whose next corner's too.
    int c0 = -1, pa = -1, dir = 0;
    for(int c = 0; c < 4 && c0 < 0; ++c) {
      const Mesh_node_index A = to_target[lq[c]], B = to_target[lq[(c + 1) % 4]];
      if(A == Mesh_node_index(-1) || B == Mesh_node_index(-1)) continue;
      for(int t = 0; t < 4 && c0 < 0; ++t)
        if(T[t] == A) {
          const int d = T[(t + 1) % 4] == B ? 1 : T[(t + 3) % 4] == B ? 3 : 0;
          if(d) { c0 = c; pa = t; dir = d; }
        }
    }
    if(c0 < 0) throw fail("source quad " + std::to_string(sq) + " and target quad " + std::to_string(tq) + " share no mapped edge");
    for(int k = 0; k < 4; ++k) {
      const std::uint32_t s = lq[(c0 + k) % 4];
      const Mesh_node_index t = T[(pa + dir * k) % 4];
      if(to_target[s] == Mesh_node_index(-1)) to_target[s] = t;
      else if(to_target[s] != t)
        throw fail("source node " + std::to_string(L.source_nodes[s]) + " maps to two target nodes");
    }
    for(int c = 0; c < 4; ++c) {
      const Sweep_mesh::Quad& Q = sp->quads[sq];
      const Edge_quads& se = S.at(edge_key(Q[c], Q[(c + 1) % 4]));
      if(se.count < 2) continue;
      const std::uint32_t other = se.q[0] == sq ? se.q[1] : se.q[0];
      if(match[other] != std::uint32_t(-1)) continue;
      seed(other, 0, edge_key(to_target[lq[c]], to_target[lq[(c + 1) % 4]]), tq);
    }
  }
  for(std::uint32_t sq = 0; sq < match.size(); ++sq)
    if(match[sq] == std::uint32_t(-1)) throw fail("source quad " + std::to_string(sq) + " has no target quad");
  if(tp->quads.size() != sp->quads.size())
    throw fail(std::to_string(sp->quads.size()) + " source quads, " + std::to_string(tp->quads.size()) + " target quads");
  L.target_interior.assign(to_target.begin() + std::ptrdiff_t(nb), to_target.end());
  return L;
}

} // namespace internal
} // namespace Sweep
} // namespace CGAL

#endif
