// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_MESH_SURFACES_H
#define CGAL_SWEEP_MESH_SURFACES_H

/// \file mesh_surfaces.h
/// The surface meshes of a whole model or assembly, ready to be swept: interval assignment (one
/// integer program), curve meshes, then the volumes in the meshing order of their sweep groups
/// (White & Tautges 2000, §5; Shepherd et al. 2000, §3.2). For each one-to-one volume:
///  1. its linking surfaces get structured meshes (map, submap or periodic, periodic with holes;
///     mesh_mapped_surfaces.h);
///  2. its source gets an all-quad mesh (structured when the source is a map, submap or periodic
///     surface; a submapped source that cannot be submapped, e.g. a hole that does not fit the
///     lattice, is paved with a warning; otherwise mesh_paved_surface()), unless an earlier volume
///     meshed it already. A paved source needs only its curve meshes: with two threads or more it is
///     paved on a copy of the mesh while step 1 runs, and its new nodes are appended after those of
///     the linking surfaces, so the mesh is the serial one;
///  3. its target gets the source mesh morphed by the harmonic cage (morph_source_mesh()). Where
///     both caps are paved surfaces not meshed yet and the target has the sharper corner (a quad at
///     a corner of angle a < 90 degrees scores at most sin a), the roles swap: the target is paved
///     and its mesh is morphed onto the source, which has the room to take that topology;
///  4. the layers of the sweep are read off the linking quads (internal::linking_columns(), which
///     follows columns across submapped linking surfaces too): `Swept_volume_surfaces::layer_loops`
///     gives, for each layer k = 0 (source) .. L (target), the boundary loops of the layer, node m of
///     loop l at layer k above node m at layer k - 1. This is what the hexahedral sweep needs.
/// A surface shared by volumes is meshed once: the target mesh of an earlier volume is the source
/// mesh of a later one. Many-to-one and many-to-many volumes get their linking surfaces the same way,
/// then their sources and targets are imprinted and meshed piece by piece (imprint_multisweep.h);
/// they are listed in `imprinted`. Volumes whose surfaces could not be meshed are skipped (listed
/// with the reason).

#include <CGAL_sweep/assign_intervals.h>
#include <CGAL_sweep/detect_assembly.h>
#include <CGAL_sweep/imprint_multisweep.h>
#include <CGAL_sweep/internal/parallel.h>
#include <CGAL_sweep/internal/sweep/sweep_layers.h>
#include <CGAL_sweep/mesh_curves.h>
#include <CGAL_sweep/mesh_mapped_surfaces.h>
#include <CGAL_sweep/mesh_source_surfaces.h>
#include <CGAL_sweep/multisweep_hexahedra.h>

#include <algorithm>
#include <future>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace CGAL {
namespace Sweep {

/// Options of mesh_surfaces().
struct Surface_meshing_options
{
  Interval_options intervals;
  Paving_options paving;
  int smoothing_iterations = 20;  ///< structured meshes
};

/// How a surface was meshed.
enum class Surface_mesh_method { MAP, PERIODIC, PAVE, MORPH, IMPRINT, SUBMAP };

inline const char* to_string(Surface_mesh_method m)
{
  switch(m) {
    case Surface_mesh_method::MAP: return "map";
    case Surface_mesh_method::PERIODIC: return "periodic";
    case Surface_mesh_method::PAVE: return "pave";
    case Surface_mesh_method::IMPRINT: return "imprint";
    case Surface_mesh_method::SUBMAP: return "submap";
    default: return "morph";
  }
}

/// One surface's mesh in the summary.
struct Surface_mesh_report
{
  int surface = 0;
  int volume = 0;  ///< the volume whose pass meshed it
  Surface_mesh_method method = Surface_mesh_method::PAVE;
  bool meshed = false;
  std::size_t quads = 0;
  double min_scaled_jacobian = 0;
  std::string reason;  ///< why not meshed
};

/// The surface meshes of one one-to-one volume, arranged for sweeping.
struct Swept_volume_surfaces
{
  int volume = 0;
  int source = 0, target = 0;
  std::vector<int> linking;
  std::size_t layers = 0;  ///< intervals along the sweep
  /// layer_loops[k][l]: loop l of layer k (k = 0 on the source, k = layers on the target); loop 0
  /// is the source's outer loop, in the source's loop orientation; node m of every layer's loop l
  /// lies above node m of the layer below.
  std::vector<std::vector<std::vector<Mesh_node_index>>> layer_loops;
};

/// A volume left out, with the reason.
struct Skipped_volume
{
  int volume = 0;
  std::string reason;
};

/// Result of mesh_surfaces().
struct Surface_meshing
{
  Sweep_mesh mesh;
  Interval_assignment intervals;
  Curve_meshes curves;
  std::vector<Surface_mesh_report> surfaces;          ///< by increasing surface id
  std::vector<Structured_surface_mesh> structured;    ///< by increasing surface id
  std::vector<Swept_volume_surfaces> volumes;         ///< in meshing order
  /// The many-to-one and many-to-many volumes whose caps were imprinted and meshed (imprint_multisweep.h),
  /// in meshing order; multisweep_hexahedra() sweeps them.
  std::vector<Imprinted_volume> imprinted;
  std::vector<Skipped_volume> skipped;                ///< by increasing volume id
  std::vector<std::string> warnings;

  const Surface_mesh_report* report(int surface_id) const
  {
    for(const auto& r : surfaces)
      if(r.surface == surface_id) return &r;
    return nullptr;
  }
  const Structured_surface_mesh* structured_mesh(int surface_id) const
  {
    for(const auto& r : structured)
      if(r.surface == surface_id) return &r;
    return nullptr;
  }
};

namespace internal {

// The pairs of nodes of a multisweep's linking meshes that stand on one column of its arrangement
// (the `same_columns` of imprint_volume()): on a periodic linking surface with holes, the lattice
// nodes under and over a hole on one lattice column; on two hole walls whose outlines cross, their
// curve nodes at a crossing point (Interval_assignment::crossing_nodes). `r` holds the structured
// meshes of the volume's linking surfaces.
inline std::vector<std::pair<Mesh_node_index, Mesh_node_index>> same_arrangement_columns(const Surface_meshing& r, const Sweep_scheme& sw)
{
  std::vector<std::pair<Mesh_node_index, Mesh_node_index>> same_columns;
  for(int id : sw.linking) {
    const Structured_surface_mesh* gp = r.structured_mesh(id);
    if(!gp || !gp->periodic || !gp->submap) continue;
    const Structured_surface_mesh& g = *gp;
    for(std::size_t i = 0; i < g.ni; ++i) {
      Mesh_node_index below = Structured_surface_mesh::none;
      bool gap = false;
      for(std::size_t j = 0; j <= g.nj; ++j) {
        const Mesh_node_index q = g.at(i, j);
        if(q == Structured_surface_mesh::none) { gap = true; continue; }
        if(gap && below != Structured_surface_mesh::none) same_columns.emplace_back(below, q);
        below = q;
        gap = false;
      }
    }
  }
  for(const auto& cn : r.intervals.crossing_nodes)
    for(std::size_t k = 1; k < cn.size(); ++k)
      same_columns.emplace_back(r.curves.curve_nodes[cn[0].first][cn[0].second], r.curves.curve_nodes[cn[k].first][cn[k].second]);
  return same_columns;
}

// The columns of a sweep through its linking quads (stacked and submapped linking surfaces
// included): for every node of the source loops, the nodes above it layer by layer, walking the
// quads away from the source (Cai & Tautges 2014, Algorithm 1, line 2), up to the target's
// boundary (`target_nodes`). Every column has `layers` + 1 nodes.
inline std::unordered_map<Mesh_node_index, std::vector<Mesh_node_index>>
linking_columns(const std::vector<Sweep_mesh::Quad>& quads, const std::vector<std::vector<Mesh_node_index>>& source_loops,
                const std::unordered_set<Mesh_node_index>& target_nodes, std::size_t& layers)
{
  const Edge_quad_map edges = edge_quads(quads, "the linking surfaces");
  std::unordered_map<Mesh_node_index, std::vector<Mesh_node_index>> column;
  layers = 0;
  for(const auto& l : source_loops)
    for(std::size_t i = 0; i < l.size(); ++i) {
      std::vector<Mesh_node_index> ca(1, l[i]), cb(1, l[(i + 1) % l.size()]);
      std::uint32_t prev = std::uint32_t(-1);
      for(std::size_t step = 0;; ++step) {
        if(step > quads.size()) throw Sweep_failure("the linking quads close on themselves");
        auto it = edges.find(edge_key(ca.back(), cb.back()));
        std::uint32_t q = std::uint32_t(-1);
        if(it != edges.end())
          for(int c = 0; c < it->second.count; ++c)
            if(it->second.q[c] != prev) q = it->second.q[c];
        if(q == std::uint32_t(-1)) break;
        const Mesh_node_index a = across(quads[q], ca.back(), cb.back()), b = across(quads[q], cb.back(), ca.back());
        ca.push_back(a);
        cb.push_back(b);
        prev = q;
      }
      if(ca.size() == 1)
        throw Sweep_failure("mesh edge (" + std::to_string(l[i]) + ", " + std::to_string(l[(i + 1) % l.size()]) +
                            ") of the source's boundary lies on no linking quad");
      if(!target_nodes.count(ca.back()) || !target_nodes.count(cb.back()))
        throw Sweep_failure("the linking quads from the source end at mesh node " + std::to_string(ca.back()) +
                            ", which is not on the target's boundary");
      if(layers == 0) layers = ca.size() - 1;
      if(ca.size() - 1 != layers)
        throw Sweep_failure("the linking surfaces do not have the same number of layers (" + std::to_string(layers) + " and " +
                            std::to_string(ca.size() - 1) + ")");
      for(auto* c : {&ca, &cb}) {
        auto r = column.emplace(c->front(), *c);
        if(!r.second && r.first->second != *c)
          throw Sweep_failure("the linking quads are not structured columns at mesh node " + std::to_string(c->front()));
      }
    }
  return column;
}

} // namespace internal

/// Meshes the surfaces of every one-to-one sweepable volume of `brep` (see the file comment).
/// `a` is the assembly detection (detect_assembly()); the interval assignment covers the whole
/// model. When it is infeasible, nothing is meshed and `intervals.message` names the conflict.
inline Surface_meshing mesh_surfaces(const Faceted_brep& brep, const Assembly_detection& a,
                                     const Surface_meshing_options& opt = Surface_meshing_options())
{
  Surface_meshing r;
  const Detection_result& det = a.detection;
  r.intervals = assign_intervals(brep, det, opt.intervals);
  if(!r.intervals.feasible && opt.intervals.sweep_constraints && !opt.intervals.one_to_one_only) {
    // the multisweep volumes may be what conflicts: retry with the one-to-one sweeps only
    Interval_options o = opt.intervals;
    o.one_to_one_only = true;
    Interval_assignment b = assign_intervals(brep, det, o);
    if(b.feasible) {
      r.warnings.push_back("interval assignment with every sweep is infeasible (" + r.intervals.message +
                           "); solved with the one-to-one sweeps only");
      r.intervals = b;
    }
  }
  if(!r.intervals.feasible) {
    for(const auto& vd : det.volumes) r.skipped.push_back(Skipped_volume{vd.sweep.volume, "interval assignment: " + r.intervals.message});
    return r;
  }
  r.curves = mesh_curves(brep, r.intervals, r.mesh);
  // the curve nodes come first; a paver reads no other node
  const std::size_t curve_nodes = r.mesh.nodes.size();
  const std::size_t ns = brep.surfaces.size();
  const unsigned threads = internal::threads_or_all_cores(opt.paving.number_of_threads);
  std::vector<int> state(ns, 0);  // 0 not meshed, 1 meshed, -1 failed
  std::vector<std::vector<Sweep_mesh::Quad>> quads(ns);
  std::vector<int> grid_of(ns, -1);
  std::map<int, Surface_mesh_report> reports;
  auto record = [&](Index s, int volume, Surface_mesh_method m, bool ok, const std::string& why) {
    Surface_mesh_report rep;
    rep.surface = brep.surfaces[s].id;
    rep.volume = volume;
    rep.method = m;
    rep.meshed = ok;
    rep.reason = why;
    if(ok) {
      internal::Meshed_surface_geometry geo(brep, s);
      rep.quads = quads[s].size();
      rep.min_scaled_jacobian = internal::min_quad_quality(r.mesh, quads[s], geo);
    }
    reports[rep.surface] = rep;
    state[s] = ok ? 1 : -1;
  };
  // the smallest interior angle (degrees) at the vertices of a surface's loops
  auto sharpest_corner = [&](Index s) {
    double a = 360;
    for(const auto& L : brep.surfaces[s].loops)
      for(const auto& u : L.uses) a = (std::min)(a, u.start_angle);
    return a;
  };
  // structured mesh of a map / submap / periodic surface
  auto mesh_structured = [&](Index s, int volume, std::string& why) {
    const Surface_classification& sc = det.surfaces[s];
    Structured_surface_mesh g;
    bool ok = false;
    Surface_mesh_method m = Surface_mesh_method::MAP;
    if(sc.scheme == Surface_scheme::MAP)
      ok = mesh_map_surface(brep, s, sc, r.curves, r.mesh, g, quads[s], why, opt.smoothing_iterations);
    else if(sc.scheme == Surface_scheme::PERIODIC) {
      m = Surface_mesh_method::PERIODIC;
      if(brep.surfaces[s].loops.size() > 2)
        ok = mesh_periodic_surface_with_holes(brep, s, sc, r.intervals.surface_layers[s],
                                              s < r.intervals.surface_hole_rows.size() ? r.intervals.surface_hole_rows[s] : std::vector<int>(),
                                              r.curves, r.mesh, g, quads[s], why, opt.smoothing_iterations);
      else
        ok = mesh_periodic_surface(brep, s, r.intervals.surface_layers[s], r.curves, r.mesh, g, quads[s], why,
                                   opt.smoothing_iterations);
    } else if(sc.scheme == Surface_scheme::SUBMAP) {
      m = Surface_mesh_method::SUBMAP;
      ok = mesh_submap_surface(brep, s, sc, r.curves, r.mesh, g, quads[s], why, opt.smoothing_iterations);
    } else
      why = std::string("no structured mesh for ") + to_string(sc.scheme) + " surfaces";
    if(ok) {
      grid_of[s] = int(r.structured.size());
      r.structured.push_back(g);
    }
    record(s, volume, m, ok, why);
    return ok;
  };
  // volume order: the sweep groups, then the other volumes by id
  std::vector<int> order;
  std::set<int> seen;
  for(const Sweep_group& g : a.grouping.groups)
    for(int v : g.order)
      if(seen.insert(v).second) order.push_back(v);
  for(const auto& vd : det.volumes)
    if(seen.insert(vd.sweep.volume).second) order.push_back(vd.sweep.volume);
  for(int vid : order) {
    const Index vi = brep.volume_index(vid);
    const Sweep_scheme& sw = det.volumes[vi].sweep;
    auto skip = [&](const std::string& why) { r.skipped.push_back(Skipped_volume{vid, why}); };
    if(!sw.has_sweep()) { skip("not sweepable" + (sw.reason.empty() ? std::string() : ": " + sw.reason)); continue; }
    std::string why;
    // 2 (early). a paved source, on a copy of the curve nodes while the linking surfaces are meshed
    struct Paved_source
    {
      Sweep_mesh mesh;
      std::vector<Sweep_mesh::Quad> quads;
      std::string why;
      bool done = false;
    };
    // the cap that is paved: the source, or the target where both caps are paved surfaces not meshed
    // yet and the target has the sharper corner (by more than 5 degrees): a quad at a corner of angle
    // a < 90 degrees scores at most sin a, so the sharper cap is paved for itself and the morph
    // carries its topology to the blunter one, which has the room to take it
    bool pave_target = false;
    if(sw.variety == Sweep_variety::ONE_TO_ONE && sw.sources.size() == 1 && sw.targets.size() == 1) {
      const Index s0 = brep.surface_index(sw.sources[0]), t0 = brep.surface_index(sw.targets[0]);
      pave_target = state[s0] == 0 && state[t0] == 0 && det.surfaces[s0].scheme == Surface_scheme::PAVE &&
                    det.surfaces[t0].scheme == Surface_scheme::PAVE && sharpest_corner(t0) < sharpest_corner(s0) - 5;
    }
    std::future<Paved_source> early;
    if(threads > 1 && sw.variety == Sweep_variety::ONE_TO_ONE && sw.sources.size() == 1) {
      const Index pc = brep.surface_index(pave_target ? sw.targets[0] : sw.sources[0]);
      if(state[pc] == 0 && det.surfaces[pc].scheme == Surface_scheme::PAVE) {
        // the curve nodes are copied here, before the linking surfaces' meshes below add nodes to
        // r.mesh (which may move its storage while the paving thread would still be reading it)
        Paved_source init;
        init.mesh.nodes.assign(r.mesh.nodes.begin(), r.mesh.nodes.begin() + std::ptrdiff_t(curve_nodes));
        init.mesh.node_owners.assign(r.mesh.node_owners.begin(), r.mesh.node_owners.begin() + std::ptrdiff_t(curve_nodes));
        early = std::async(std::launch::async, [&brep, &r, &opt, pc, p = std::move(init)]() mutable {
          p.done = mesh_paved_surface(brep, pc, r.curves, p.mesh, p.quads, p.why, opt.paving);
          return std::move(p);
        });
      }
    }
    // 1. linking surfaces
    bool ok = true;
    for(int id : sw.linking) {
      Index s = brep.surface_index(id);
      if(state[s] == 1 && grid_of[s] >= 0) continue;
      if(state[s] == 1) { why = "linking surface " + std::to_string(id) + " was meshed unstructured by an earlier volume"; ok = false; break; }
      if(state[s] == -1 || !mesh_structured(s, vid, why)) {
        why = "linking surface " + std::to_string(id) + ": " + (why.empty() ? reports[id].reason : why);
        ok = false;
        break;
      }
    }
    if(!ok) { skip(why); continue; }
    if(sw.variety != Sweep_variety::ONE_TO_ONE) {
      // many-to-one, many-to-many: imprint the caps, mesh them (imprint_multisweep.h)
      std::vector<Index> caps;
      for(int id : sw.sources) caps.push_back(brep.surface_index(id));
      for(int id : sw.targets) caps.push_back(brep.surface_index(id));
      std::vector<char> before(caps.size());
      for(std::size_t c = 0; c < caps.size(); ++c) before[c] = state[caps[c]] == 1;
      const auto same_columns = internal::same_arrangement_columns(r, sw);
      try {
        Imprinted_volume iv = internal::imprint_volume_checked(brep, vi, sw, r.curves, r.mesh, quads, opt.paving,
                                                               internal::Arrangement_frame::FINEST_CAP_LAYER, 0, same_columns);
        for(std::size_t c = 0; c < caps.size(); ++c)
          if(!before[c]) record(caps[c], vid, Surface_mesh_method::IMPRINT, true, "");
        r.imprinted.push_back(std::move(iv));
      } catch(const std::exception& e) {
        for(Index c : caps)
          if(state[c] != 1) quads[c].clear();
        skip(std::string(to_string(sw.variety)) + " sweep, imprinting: " + e.what());
      }
      continue;
    }
    const Index ss = brep.surface_index(sw.sources[0]), ts = brep.surface_index(sw.targets[0]);
    const Index pc = pave_target ? ts : ss;
    const int pc_id = pave_target ? sw.targets[0] : sw.sources[0];
    // 2. source (or the target, pave_target)
    if(early.valid()) {
      Paved_source p = early.get();
      const Mesh_node_index shift = Mesh_node_index(r.mesh.nodes.size() - curve_nodes);
      r.mesh.nodes.insert(r.mesh.nodes.end(), p.mesh.nodes.begin() + std::ptrdiff_t(curve_nodes), p.mesh.nodes.end());
      r.mesh.node_owners.insert(r.mesh.node_owners.end(), p.mesh.node_owners.begin() + std::ptrdiff_t(curve_nodes),
                                p.mesh.node_owners.end());
      for(auto& q : p.quads)
        for(Mesh_node_index& n : q)
          if(n >= curve_nodes) n += shift;
      quads[pc] = std::move(p.quads);
      record(pc, vid, Surface_mesh_method::PAVE, p.done, p.why);
      why = p.why;
    } else if(pave_target) {
      bool done = mesh_paved_surface(brep, ts, r.curves, r.mesh, quads[ts], why, opt.paving);
      record(ts, vid, Surface_mesh_method::PAVE, done, why);
    } else if(state[ss] == 0) {
      const Surface_scheme sch = det.surfaces[ss].scheme;
      if(sch == Surface_scheme::MAP || sch == Surface_scheme::PERIODIC) mesh_structured(ss, vid, why);
      else if(!(sch == Surface_scheme::SUBMAP && mesh_structured(ss, vid, why))) {
        if(sch == Surface_scheme::SUBMAP) {  // mesh_submap_surface() left the mesh as it was
          r.warnings.push_back("source surface " + std::to_string(sw.sources[0]) + ": " + why + "; paved instead");
          why.clear();
        }
        bool done = mesh_paved_surface(brep, ss, r.curves, r.mesh, quads[ss], why, opt.paving);
        record(ss, vid, Surface_mesh_method::PAVE, done, why);
      }
    }
    if(state[pc] != 1) {
      skip(std::string(pave_target ? "target" : "source") + " surface " + std::to_string(pc_id) + ": " + reports[pc_id].reason);
      continue;
    }
    // 4 (first). layers from the linking meshes
    std::vector<std::vector<Mesh_node_index>> sloops;
    for(const auto& L : brep.surfaces[ss].loops) sloops.push_back(r.curves.loop_nodes(L));
    {
      std::size_t outer = internal::outer_loop_index(r.mesh, sloops);
      std::swap(sloops[0], sloops[outer]);
    }
    std::unordered_map<Mesh_node_index, std::vector<Mesh_node_index>> column;
    std::size_t layers = 0;
    {
      std::unordered_set<Mesh_node_index> target_nodes;
      for(const auto& L : brep.surfaces[ts].loops) {
        const auto n = r.curves.loop_nodes(L);
        target_nodes.insert(n.begin(), n.end());
      }
      std::vector<Sweep_mesh::Quad> lq;
      for(int id : sw.linking) {
        const auto& q = quads[brep.surface_index(id)];
        lq.insert(lq.end(), q.begin(), q.end());
      }
      try {
        column = internal::linking_columns(lq, sloops, target_nodes, layers);
      } catch(const internal::Sweep_failure& e) { ok = false; why = e.what(); }
    }
    if(!ok) { skip(why); continue; }
    // 3. target (or the source, pave_target): the paved cap's mesh morphed onto the other cap
    const Index mc = pave_target ? ss : ts;
    const int mc_id = pave_target ? sw.sources[0] : sw.targets[0];
    std::unordered_map<Mesh_node_index, Mesh_node_index> image;  // paved cap's boundary -> the other's
    for(const auto& c : column) {
      if(pave_target) image[c.second.back()] = c.first;
      else image[c.first] = c.second.back();
    }
    if(state[mc] == 0) {
      bool done = morph_source_mesh(brep, pc, mc, r.curves, r.mesh, quads[pc], image, quads[mc], why, opt.paving.smoothing_iterations);
      record(mc, vid, Surface_mesh_method::MORPH, done, why);
    } else if(state[mc] == 1)
      r.warnings.push_back("volume " + std::to_string(vid) + ": target surface " + std::to_string(sw.targets[0]) +
                           " was meshed before (dependency cycle): the sweep must end on that mesh");
    if(state[mc] != 1) {
      skip(std::string(pave_target ? "source" : "target") + " surface " + std::to_string(mc_id) + ": " + reports[mc_id].reason);
      continue;
    }
    Swept_volume_surfaces sv;
    sv.volume = vid;
    sv.source = sw.sources[0];
    sv.target = sw.targets[0];
    sv.linking = sw.linking;
    sv.layers = layers;
    sv.layer_loops.assign(layers + 1, std::vector<std::vector<Mesh_node_index>>(sloops.size()));
    for(std::size_t l = 0; l < sloops.size(); ++l)
      for(Mesh_node_index n : sloops[l]) {
        const auto& col = column[n];
        for(std::size_t k = 0; k <= layers; ++k) sv.layer_loops[k][l].push_back(col[k]);
      }
    r.volumes.push_back(sv);
  }
  for(Index s = 0; s < ns; ++s)
    if(state[s] == 1) r.mesh.surfaces.push_back(Sweep_mesh::Surface_patch{brep.surfaces[s].id, quads[s]});
  std::sort(r.mesh.surfaces.begin(), r.mesh.surfaces.end(),
            [](const Sweep_mesh::Surface_patch& x, const Sweep_mesh::Surface_patch& y) { return x.id < y.id; });
  for(auto& p : reports) r.surfaces.push_back(p.second);
  std::sort(r.structured.begin(), r.structured.end(),
            [](const Structured_surface_mesh& x, const Structured_surface_mesh& y) { return x.surface < y.surface; });
  std::sort(r.skipped.begin(), r.skipped.end(), [](const Skipped_volume& x, const Skipped_volume& y) { return x.volume < y.volume; });
  return r;
}

} // namespace Sweep
} // namespace CGAL

#endif
