// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_MESH_CURVES_H
#define CGAL_SWEEP_MESH_CURVES_H

/// \file mesh_curves.h
/// Curve meshes: the nodes of every curve placed by arc length on the curve's polyline of the
/// faceted B-rep, with the counts of an Interval_assignment (evenly, or evenly within each of the
/// curve's pieces, Interval_assignment::curve_pieces). Each B-rep vertex is one mesh node,
/// each curve is meshed once (the surfaces that share it share its nodes), a closed curve starts
/// and ends at its one vertex, and every node lies exactly on the input triangulation (on a
/// polyline edge, stored with the edge and its parameter).

#include <CGAL_sweep/Sweep_mesh.h>
#include <CGAL_sweep/assign_intervals.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Sweep {

/// Where a curve node lies on the curve's polyline: edge (nodes[edge], nodes[edge + 1]) at
/// parameter t in [0, 1].
struct Curve_node_location
{
  std::size_t edge = 0;
  double t = 0;
};

/// The nodes of every curve and vertex in a Sweep_mesh.
struct Curve_meshes
{
  /// By vertex index: the mesh node of the vertex.
  std::vector<Mesh_node_index> vertex_nodes;
  /// By curve index: the mesh nodes from the source vertex to the target vertex (intervals + 1
  /// nodes; for a closed curve front() == back()).
  std::vector<std::vector<Mesh_node_index>> curve_nodes;
  /// By curve index: the location of each node of curve_nodes on the polyline.
  std::vector<std::vector<Curve_node_location>> locations;

  /// The nodes of one curve use, in the direction of the use (reversed uses read backwards).
  std::vector<Mesh_node_index> use_nodes(const Faceted_brep::Curve_use& u) const
  {
    std::vector<Mesh_node_index> n = curve_nodes[u.curve];
    if(u.reversed) std::reverse(n.begin(), n.end());
    return n;
  }
  /// The nodes of a loop, each once, starting at the start vertex of its first use.
  std::vector<Mesh_node_index> loop_nodes(const Faceted_brep::Loop& L) const
  {
    std::vector<Mesh_node_index> r;
    for(const auto& u : L.uses) {
      std::vector<Mesh_node_index> n = use_nodes(u);
      r.insert(r.end(), n.begin(), n.end() - 1);
    }
    return r;
  }
};

/// Meshes every curve of `brep` with the counts of `ia` into `mesh` (vertex nodes first, owner
/// dimension 0, then each curve's interior nodes, owner dimension 1). Curves with a count of 0
/// (infeasible assignment) get no interior node.
inline Curve_meshes mesh_curves(const Faceted_brep& brep, const Interval_assignment& ia, Sweep_mesh& mesh)
{
  Curve_meshes cm;
  cm.vertex_nodes.resize(brep.vertices.size());
  for(Index v = 0; v < brep.vertices.size(); ++v)
    cm.vertex_nodes[v] = mesh.add_node(brep.points[brep.vertices[v].node], Mesh_node_owner{0, brep.vertices[v].id});
  cm.curve_nodes.resize(brep.curves.size());
  cm.locations.resize(brep.curves.size());
  for(Index c = 0; c < brep.curves.size(); ++c) {
    const Faceted_brep::Curve& C = brep.curves[c];
    const int n = c < ia.curve_intervals.size() ? ia.curve_intervals[c] : 0;
    std::vector<double> acc(C.nodes.size(), 0);
    for(std::size_t k = 1; k < C.nodes.size(); ++k)
      acc[k] = acc[k - 1] + std::sqrt(CGAL::squared_distance(brep.points[C.nodes[k - 1]], brep.points[C.nodes[k]]));
    const double len = acc.back();
    auto& out = cm.curve_nodes[c];
    auto& loc = cm.locations[c];
    out.push_back(cm.vertex_nodes[C.source_vertex]);
    loc.push_back(Curve_node_location{0, 0});
    // arc-length positions of the interior nodes: even, or even within each piece
    std::vector<double> at;
    const std::vector<std::pair<double, int>>* pieces = c < ia.curve_pieces.size() ? &ia.curve_pieces[c] : nullptr;
    int in_pieces = 0;
    if(pieces)
      for(const auto& pc : *pieces) in_pieces += pc.second;
    if(pieces && !pieces->empty() && in_pieces == n) {
      double from = 0;
      for(std::size_t p = 0; p < pieces->size(); ++p) {
        const double to = (*pieces)[p].first;
        const int m = (*pieces)[p].second;
        for(int i = 1; i <= m; ++i)
          if(p + 1 < pieces->size() || i < m) at.push_back(len * (from + (to - from) * i / m));
        from = to;
      }
    } else
      for(int i = 1; i < n; ++i) at.push_back(len * i / n);
    std::size_t e = 0;
    for(double s : at) {
      while(e + 2 < C.nodes.size() && acc[e + 1] < s) ++e;
      const double el = acc[e + 1] - acc[e];
      double t = el > 0 ? (s - acc[e]) / el : 0;
      t = (std::min)(1.0, (std::max)(0.0, t));
      const auto& a = brep.points[C.nodes[e]];
      const auto& b = brep.points[C.nodes[e + 1]];
      out.push_back(mesh.add_node(a + t * (b - a), Mesh_node_owner{1, C.id}));
      loc.push_back(Curve_node_location{e, t});
    }
    out.push_back(cm.vertex_nodes[C.target_vertex]);
    loc.push_back(Curve_node_location{C.nodes.size() >= 2 ? C.nodes.size() - 2 : 0, 1});
  }
  return cm;
}

} // namespace Sweep
} // namespace CGAL

#endif
