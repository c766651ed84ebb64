// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_GROUP_SWEEPS_H
#define CGAL_SWEEP_GROUP_SWEEPS_H

/// \file group_sweeps.h
/// Automatic sweep grouping of assemblies (White & Tautges 2000, §5, Table II) with the source
/// and target alignment of Shepherd et al. 2000, §3.2: a surface shared by two sweepable volumes
/// that is a source or target of both must be the target of one and a source of the other; the
/// one whose target it is is meshed first. Groups are ordered with `boost::topological_sort`.

#include <CGAL_sweep/detect_sweep.h>
#include <CGAL_sweep/internal/union_find.h>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/compressed_sparse_row_graph.hpp>
#include <boost/graph/strong_components.hpp>
#include <boost/graph/topological_sort.hpp>

#include <algorithm>
#include <iterator>
#include <limits>
#include <map>
#include <numeric>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep {

/// A dependency cycle among sweepable volumes (every volume of it must be meshed before the
/// next one). `resolved` when it was broken at a one-to-one volume, which is then swept last onto
/// the already meshed target surfaces listed in `surfaces_premeshed`.
struct Sweep_cycle
{
  std::vector<int> volumes;   ///< volume ids in the cycle, sorted
  std::vector<int> surfaces;  ///< the shared surfaces that make the dependencies, sorted
  bool resolved = false;
  int broken_at = 0;                    ///< volume swept onto an existing target mesh (0 if unresolved)
  std::vector<int> surfaces_premeshed;  ///< its target surfaces that are meshed before it
};

/// One sweep group: volumes that depend on each other through shared source/target surfaces,
/// in meshing order (from the uppermost sources down to the lowest targets).
struct Sweep_group
{
  std::vector<int> order;
};

/// Result of group_sweeps().
struct Sweep_grouping
{
  /// Independent groups (connected components), each can be meshed concurrently with the others;
  /// listed by their first volume's id.
  std::vector<Sweep_group> groups;
  std::vector<Sweep_cycle> cycles;
  /// Volumes without a sweep; they join no group.
  std::vector<int> not_sweepable;
  /// Volumes whose source and target lists were swapped to make their group consistent.
  std::vector<int> flipped;
  /// Shared surfaces that stay inconsistent (a source, or a target, of both volumes, neither of
  /// which may be flipped): one message each, naming the surface and the volumes.
  std::vector<std::string> conflicts;
};


/// For every submappable volume with several possible sweeps, picks the one that agrees best with
/// its neighbours across their shared surfaces: a shared surface that is a source or target of
/// both (and can be the target of one and a source of the other) or linking in both scores; one
/// that is linking in one and a source or target in the other, or a source of both that neither
/// can flip, counts against. A box in a stack thus sweeps along the stack, and volumes extruded side
/// by side keep a common direction. Ties keep the volume's own preference. The first pass scores a
/// free neighbour by its best alternative, the second by its current choice.
inline void choose_sweep_alternatives(Detection_result& result)
{
  bool any = false;
  for(const auto& d : result.volumes) any = any || d.alternatives.size() > 1;
  if(!any) return;
  // surface id -> volumes bounded by it (from the sweeps: sources, targets and linking)
  std::vector<std::pair<int, std::size_t>> bounded;
  for(std::size_t v = 0; v < result.volumes.size(); ++v) {
    const Sweep_scheme& s = result.volumes[v].sweep;
    if(!s.has_sweep()) continue;
    for(const auto* l : {&s.sources, &s.targets, &s.linking})
      for(int id : *l) bounded.emplace_back(id, v);
  }
  std::sort(bounded.begin(), bounded.end());
  auto role = [](const Sweep_scheme& s, int id) {
    if(std::find(s.sources.begin(), s.sources.end(), id) != s.sources.end()) return Sweep_role::SOURCE;
    if(std::find(s.targets.begin(), s.targets.end(), id) != s.targets.end()) return Sweep_role::TARGET;
    if(std::find(s.linking.begin(), s.linking.end(), id) != s.linking.end()) return Sweep_role::LINKING;
    return Sweep_role::NONE;
  };
  auto fixed = [](const Sweep_scheme& s) { return s.variety == Sweep_variety::MANY_TO_ONE; };
  // agreement of `a` and `b` on shared surface `id`
  auto agree = [&](const Sweep_scheme& a, const Sweep_scheme& b, int id) {
    Sweep_role ra = role(a, id), rb = role(b, id);
    if(ra == Sweep_role::NONE || rb == Sweep_role::NONE) return 0;
    if(ra == Sweep_role::LINKING && rb == Sweep_role::LINKING) return 1;
    if(ra == Sweep_role::LINKING || rb == Sweep_role::LINKING) return -1;
    if(ra == rb && fixed(a) && fixed(b)) return -2;  // both keep it as a source (or target)
    return 2;
  };
  for(int pass = 0; pass < 2; ++pass)
    for(std::size_t v = 0; v < result.volumes.size(); ++v) {
      Volume_detection& d = result.volumes[v];
      if(d.alternatives.size() < 2) continue;
      auto score = [&](const Sweep_scheme& s) {
        int n = 0;
        for(const auto* l : {&s.sources, &s.targets, &s.linking})
          for(int id : *l) {
            auto it = std::lower_bound(bounded.begin(), bounded.end(), std::make_pair(id, std::size_t(0)));
            for(; it != bounded.end() && it->first == id; ++it) {
              if(it->second == v) continue;
              const Volume_detection& o = result.volumes[it->second];
              if(o.alternatives.size() < 2 || pass > 0) n += agree(s, o.sweep, id);
              else {
                int best = -3;
                for(const auto& x : o.alternatives) best = (std::max)(best, agree(s, x, id));
                n += best;
              }
            }
          }
        return n;
      };
      std::size_t best = 0;
      int best_score = std::numeric_limits<int>::min();
      for(std::size_t i = 0; i < d.alternatives.size(); ++i) {
        int sc = score(d.alternatives[i]);
        if(sc > best_score) { best_score = sc; best = i; }
      }
      d.sweep = d.alternatives[best];
    }
}

/// Groups the sweepable volumes of `brep`, aligns their source and target lists and orders each
/// group. `result` is updated in place: the sources and targets of flipped volumes are swapped.
///
/// Flipping rules: a one-to-one or many-to-many volume may be flipped; a many-to-one volume keeps
/// its several sources as sources. Among the consistent alignments of a group, the one flipping
/// the fewest volumes is kept (then the one keeping the lowest volume id unflipped).
/// A dependency cycle is broken at its lowest-id one-to-one volume, which is then swept last
/// onto existing target meshes (a one-to-one sweep can map onto a target of the same topology);
/// a cycle without one-to-one volume is reported unresolved and broken at its lowest-id volume.
inline Sweep_grouping group_sweeps(const Faceted_brep& brep, Detection_result& result)
{
  Sweep_grouping g;
  const std::size_t nv = brep.volumes.size();
  choose_sweep_alternatives(result);
  std::vector<Sweep_scheme*> sw(nv, nullptr);
  for(std::size_t v = 0; v < nv; ++v) {
    Sweep_scheme& s = result.volumes[v].sweep;
    if(s.has_sweep()) sw[v] = &s;
    else g.not_sweepable.push_back(s.volume);
  }
  std::sort(g.not_sweepable.begin(), g.not_sweepable.end());
  // (surface id, volume, role) for the sources (role 0) and targets (role 1), sorted by surface
  struct Use
  {
    int surface;
    std::size_t volume;
    int role;
    bool operator<(const Use& o) const { return surface < o.surface || (surface == o.surface && volume < o.volume); }
  };
  std::vector<Use> uses;
  for(std::size_t v = 0; v < nv; ++v) {
    if(!sw[v]) continue;
    for(int id : sw[v]->sources) uses.push_back(Use{id, v, 0});
    for(int id : sw[v]->targets) uses.push_back(Use{id, v, 1});
  }
  std::sort(uses.begin(), uses.end());
  // 1. alignment: bit(v) = 1 means "flip v"; node nv is the ground ("not flipped")
  internal::Parity_union_find uf(nv + 1);
  for(std::size_t v = 0; v < nv; ++v)
    if(sw[v] && sw[v]->variety == Sweep_variety::MANY_TO_ONE) uf.unite(v, nv, 0);  // keeps its many sources
  struct Shared
  {
    int surface;
    std::size_t a, b;
  };
  std::vector<Shared> shared;
  for(std::size_t i = 0; i < uses.size();) {
    std::size_t j = i;
    while(j < uses.size() && uses[j].surface == uses[i].surface) ++j;
    if(j - i == 2 && uses[i].volume != uses[i + 1].volume) {
      const Use &a = uses[i], &b = uses[i + 1];
      shared.push_back(Shared{a.surface, a.volume, b.volume});
      // after flipping, the roles must differ: role_a ^ bit_a != role_b ^ bit_b
      if(!uf.unite(a.volume, b.volume, (a.role ^ b.role) ^ 1))
        g.conflicts.push_back("surface " + std::to_string(a.surface) + " is a " + (a.role ? "target" : "source") +
                              " of volume " + std::to_string(sw[a.volume]->volume) + " and a " +
                              (b.role ? "target" : "source") + " of volume " + std::to_string(sw[b.volume]->volume) +
                              ", and the group cannot be aligned so that it is the target of one and a source of the other");
    }
    i = j;
  }
  // free components: the parity that flips fewest volumes (ties: the root, the lowest index, unflipped)
  std::vector<std::pair<int, int>> votes(nv + 1, {0, 0});  // per root: members with parity 0, parity 1
  for(std::size_t v = 0; v < nv; ++v)
    if(sw[v]) {
      auto r = uf.find(v);
      (r.second ? votes[r.first].second : votes[r.first].first)++;
    }
  const auto ground = uf.find(nv);  // bit(ground root) = ground.second, as bit(nv) = 0
  for(std::size_t v = 0; v < nv; ++v) {
    if(!sw[v]) continue;
    auto r = uf.find(v);
    int root_bit = r.first == ground.first ? ground.second : (votes[r.first].second > votes[r.first].first ? 1 : 0);
    if(root_bit ^ r.second) {
      std::swap(sw[v]->sources, sw[v]->targets);
      g.flipped.push_back(sw[v]->volume);
    }
  }

  // 2. dependencies: target of `from` -> source of `to`
  struct Dependency
  {
    std::size_t from, to;
    int surface;
    bool operator<(const Dependency& o) const
    {
      return from < o.from || (from == o.from && (to < o.to || (to == o.to && surface < o.surface)));
    }
  };
  std::vector<Dependency> deps;
  internal::Union_find comp(nv);  // the groups: volumes joined by a dependency
  auto find = [&](std::size_t x) { return comp.find(x); };
  auto has = [](const std::vector<int>& l, int id) { return std::find(l.begin(), l.end(), id) != l.end(); };
  for(const Shared& sh : shared) {
    if(has(sw[sh.a]->targets, sh.surface) && has(sw[sh.b]->sources, sh.surface)) deps.push_back(Dependency{sh.a, sh.b, sh.surface});
    else if(has(sw[sh.b]->targets, sh.surface) && has(sw[sh.a]->sources, sh.surface)) deps.push_back(Dependency{sh.b, sh.a, sh.surface});
    else continue;  // reported as a conflict
    comp.unite(sh.a, sh.b);
  }
  std::sort(deps.begin(), deps.end());
  typedef boost::adjacency_list<boost::vecS, boost::vecS, boost::directedS> Graph;
  // volume v is dag vertex nv - 1 - v: boost::topological_sort starts its depth-first searches
  // at vertex 0, and the reversed numbering puts lower volume ids first among independent volumes
  auto vx = [nv](std::size_t v) { return nv - 1 - v; };
  // distinct edges, by source, each source's targets in the order of `deps` (decreasing vertex)
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  edges.reserve(deps.size());
  for(std::size_t i = 0; i < deps.size(); ++i)
    if(i == 0 || deps[i].from != deps[i - 1].from || deps[i].to != deps[i - 1].to)
      edges.emplace_back(vx(deps[i].from), vx(deps[i].to));
  std::stable_sort(edges.begin(), edges.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  auto surfaces_of = [&](std::size_t from, std::size_t to) {
    std::vector<int> r;
    auto it = std::lower_bound(deps.begin(), deps.end(), Dependency{from, to, std::numeric_limits<int>::min()});
    for(; it != deps.end() && it->from == from && it->to == to; ++it) r.push_back(it->surface);
    return r;
  };

  // 3. order: boost::topological_sort writes the reverse order and throws on a cycle. The common
  // acyclic case runs on a compressed sparse row graph built in one go; on a cycle, the strongly
  // connected components of the adjacency list are found and broken, and the sort is run again.
  std::vector<std::size_t> rev;
  {
    boost::compressed_sparse_row_graph<boost::directedS> csr(boost::edges_are_sorted, edges.begin(), edges.end(), nv);
    try {
      boost::topological_sort(csr, std::back_inserter(rev));
    } catch(const boost::not_a_dag&) {
      rev.clear();
    }
  }
  Graph dag(rev.size() == nv ? 0 : nv);
  if(rev.size() != nv)
    for(const auto& e : edges) boost::add_edge(e.first, e.second, dag);
  for(; rev.size() != nv;) {
    rev.clear();
    try {
      boost::topological_sort(dag, std::back_inserter(rev));
      break;
    } catch(const boost::not_a_dag&) {
    }
    std::vector<int> scc(nv);
    int nscc = boost::strong_components(dag, boost::make_iterator_property_map(scc.begin(), get(boost::vertex_index, dag)));
    std::vector<std::vector<std::size_t>> members(static_cast<std::size_t>(nscc));
    for(std::size_t v = 0; v < nv; ++v) members[std::size_t(scc[vx(v)])].push_back(v);
    for(const auto& m : members) {
      if(m.size() < 2) continue;
      const int id = scc[vx(m[0])];
      Sweep_cycle cy;
      for(std::size_t v : m) cy.volumes.push_back(sw[v]->volume);
      std::sort(cy.volumes.begin(), cy.volumes.end());
      for(const Dependency& d : deps)
        if(scc[vx(d.from)] == id && scc[vx(d.to)] == id) cy.surfaces.push_back(d.surface);
      std::sort(cy.surfaces.begin(), cy.surfaces.end());
      // break at the lowest-id one-to-one volume, else at the lowest-id volume
      std::size_t breaker = m[0];
      bool found = false;
      for(std::size_t v : m)
        if(sw[v]->variety == Sweep_variety::ONE_TO_ONE && (!found || sw[v]->volume < sw[breaker]->volume)) {
          breaker = v;
          found = true;
        }
      if(!found)
        for(std::size_t v : m)
          if(sw[v]->volume < sw[breaker]->volume) breaker = v;
      cy.resolved = found;
      cy.broken_at = sw[breaker]->volume;
      // the breaker is swept after the volumes that need its targets: it sweeps onto their meshes
      std::vector<std::size_t> outs;
      for(auto e : boost::make_iterator_range(out_edges(vx(breaker), dag)))
        if(scc[target(e, dag)] == id) outs.push_back(vx(target(e, dag)));
      for(std::size_t t : outs) {
        boost::remove_edge(vx(breaker), vx(t), dag);
        std::vector<int> es = surfaces_of(breaker, t);
        cy.surfaces_premeshed.insert(cy.surfaces_premeshed.end(), es.begin(), es.end());
        boost::add_edge(vx(t), vx(breaker), dag);
      }
      std::sort(cy.surfaces_premeshed.begin(), cy.surfaces_premeshed.end());
      g.cycles.push_back(std::move(cy));
    }
  }
  std::sort(g.cycles.begin(), g.cycles.end(),
            [](const Sweep_cycle& a, const Sweep_cycle& b) { return a.volumes.front() < b.volumes.front(); });

  // 4. groups: connected components, each in topological order, listed by their first volume
  std::vector<std::vector<int>> by_root(nv);
  for(auto it = rev.rbegin(); it != rev.rend(); ++it) {
    std::size_t v = vx(*it);
    if(sw[v]) by_root[find(v)].push_back(sw[v]->volume);
  }
  for(auto& c : by_root)
    if(!c.empty()) g.groups.push_back(Sweep_group{std::move(c)});
  std::sort(g.groups.begin(), g.groups.end(),
            [](const Sweep_group& a, const Sweep_group& b) { return a.order.front() < b.order.front(); });
  std::sort(g.flipped.begin(), g.flipped.end());
  return g;
}

} // namespace Sweep
} // namespace CGAL

#endif
