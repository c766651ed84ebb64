// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_FIND_CHAINS_H
#define CGAL_SWEEP_FIND_CHAINS_H

/// \file find_chains.h
/// Chains of mappable surfaces around a volume (White & Tautges 2000, §2 "Chain", §4 step 2):
/// the connected sets of surface sides joined across mapped, submapped and periodic surfaces (a
/// breadth-first traversal from one side to the opposite side(s), branching through submapped
/// surfaces).

#include <CGAL_sweep/assign_surface_schemes.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/breadth_first_search.hpp>

#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep {

/// A side of a surface: the surface traversed across the curves of one parameter. `layer` is
/// the parameter (0 = i, 1 = j) of the curves NOT traversed; in a sweep these are the curves that
/// bound a layer (shared with sources, targets or stacked linking surfaces), while the traversed
/// curves run along the sweep direction.
struct Surface_side
{
  Index surface;
  int layer;
  bool operator<(const Surface_side& o) const
  {
    return surface < o.surface || (surface == o.surface && layer < o.layer);
  }
  bool operator==(const Surface_side& o) const { return surface == o.surface && layer == o.layer; }
};

/// The chains of one volume.
struct Chain_set
{
  /// Valid chains: every traversal path came back to a side already traversed.
  std::vector<std::vector<Surface_side>> chains;

  /// The chain of side (s, layer), -1 for a side whose traversal ended on a surface that is not
  /// mappable (or on a curve the traversal cannot cross), or that is not a side of the volume.
  int chain(Index s, int layer) const
  {
    auto it = std::lower_bound(surfaces.begin(), surfaces.end(), s);
    if(it == surfaces.end() || *it != s || layer < 0 || layer > 1) return -1;
    return chain_of[2 * std::size_t(it - surfaces.begin()) + std::size_t(layer)];
  }

  /// the volume's surfaces, sorted, and the chain of each of their two sides (-1: none)
  std::vector<Index> surfaces;
  std::vector<int> chain_of;
};

namespace internal {

// Records the vertices (surface sides) a breadth-first visit discovers: one connected component.
struct Chain_bfs_visitor : boost::default_bfs_visitor
{
  std::vector<std::size_t>* component;
  explicit Chain_bfs_visitor(std::vector<std::size_t>* c) : component(c) {}
  template <class V, class G>
  void discover_vertex(V v, const G&) const { component->push_back(v); }
};

} // namespace internal

/// Finds the chains of volume `v`: builds the graph whose nodes are the sides of the volume's
/// mappable surfaces and whose edges join two sides through a curve that both traverse, then
/// runs `boost::breadth_first_visit` from every side not yet discovered (with one colour map for
/// all runs), collecting the sides its visitor discovers: these are the connected components of
/// the graph. A connected set of sides is a chain when none of its traversed curves leads to a
/// non-mappable surface.
inline Chain_set find_chains(const Faceted_brep& brep, Index v, const std::vector<Surface_classification>& sc)
{
  typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS> Graph;
  const Faceted_brep::Volume_view view(brep, v);
  Chain_set result;
  for(const auto& vs : brep.volumes[v].surfaces) result.surfaces.push_back(vs.surface);
  std::sort(result.surfaces.begin(), result.surfaces.end());
  result.chain_of.assign(2 * result.surfaces.size(), -1);
  // graph node of side (s, layer), or -1
  std::vector<std::int64_t> node(2 * result.surfaces.size(), -1);
  std::vector<Surface_side> sides;
  for(std::size_t i = 0; i < result.surfaces.size(); ++i) {
    Index s = result.surfaces[i];
    if(!sc[s].mappable()) continue;
    for(int layer = 0; layer < (sc[s].scheme == Surface_scheme::PERIODIC ? 1 : 2); ++layer) {
      node[2 * i + std::size_t(layer)] = std::int64_t(sides.size());
      sides.push_back(Surface_side{s, layer});
    }
  }
  auto node_of = [&](Index s, int layer) -> std::int64_t {
    Index l = view.local(s);
    return l == invalid_index ? -1 : node[2 * l + std::size_t(layer)];
  };
  Graph g(sides.size());
  std::vector<char> dead(sides.size(), 0);
  for(std::size_t i = 0; i < sides.size(); ++i) {
    const Surface_side& sd = sides[i];
    const auto& loops = brep.surfaces[sd.surface].loops;
    for(Index l = 0; l < loops.size(); ++l)
      for(std::size_t k = 0; k < loops[l].uses.size(); ++k) {
        int d = sc[sd.surface].directions[l][k];
        if(d % 2 == sd.layer) continue;  // a layer curve: not traversed
        Index c = loops[l].uses[k].curve;
        Index t = view.other_surface(c, sd.surface);
        if(t == invalid_index || !sc[t].mappable()) { dead[i] = 1; continue; }
        int dt = curve_direction(brep, sc, t, c);
        if(dt < 0) { dead[i] = 1; continue; }
        // the curve is traversed on t too: t's layer parameter is the other one (a periodic surface
        // has only layer 0: its flat loops are layer curves, its holes' j curves are traversed)
        std::int64_t j = node_of(t, 1 - dt % 2);
        if(j < 0) { dead[i] = 1; continue; }
        if(std::size_t(j) > i) boost::add_edge(i, std::size_t(j), g);
      }
  }
  std::vector<boost::default_color_type> color(sides.size(), boost::white_color);
  auto cmap = boost::make_iterator_property_map(color.begin(), boost::get(boost::vertex_index, g));
  for(std::size_t i = 0; i < sides.size(); ++i) {
    if(color[i] != boost::white_color) continue;
    std::vector<std::size_t> comp;
    boost::breadth_first_visit(g, i, boost::visitor(internal::Chain_bfs_visitor(&comp)).color_map(cmap));
    bool valid = true;
    for(std::size_t n : comp) valid = valid && !dead[n];
    int id = -1;
    if(valid) {
      id = int(result.chains.size());
      std::vector<Surface_side> chain;
      for(std::size_t n : comp) chain.push_back(sides[n]);
      std::sort(chain.begin(), chain.end());
      result.chains.push_back(std::move(chain));
    }
    for(std::size_t n : comp) result.chain_of[2 * view.local(sides[n].surface) + std::size_t(sides[n].layer)] = id;
  }
  return result;
}

} // namespace Sweep
} // namespace CGAL

#endif
