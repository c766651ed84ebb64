// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_COMPOSITE_SLIVER_CAPS_H
#define CGAL_SWEEP_COMPOSITE_SLIVER_CAPS_H

/// \file composite_sliver_caps.h
/// Composite caps (virtual topology): a source or target of a sweep that is split by a curve of
/// the model into a sliver face, whose corner at that curve is a few degrees, has no good quad
/// mesh, whatever the mesher: some quad has a corner of at most that angle, and the scaled
/// Jacobian of a quad corner is the sine of its angle (so are those of the hexahedra swept from
/// it). CAD models have such faces where a Boolean or a slicing plane ran nearly along an edge of a
/// face. The curve between the sliver and its neighbour cap is no feature of the sweep: both faces
/// are caps facing the same way in every sweep they bound, and nearly flat across the curve.
/// Meshing them as one surface, a *composite*, removes the corner. It is the virtual geometry with
/// which Shepherd et al. 2000 (§3.1, step 3) partition the caps of a multisweep, used the other
/// way, to join caps (Cubit's composite surfaces); their smart seaming (§3.1.2) avoids the sliver
/// faces an imprint would make, and a composite removes those the model already has.
///
/// composite_sliver_caps() finds such caps in a detected model, rebuilds the B-rep with each
/// composite as one surface (its curves inside the composite dropped; the user's model is kept
/// in the result) and detects the sweeps again. restore_composite_surfaces() gives every quad and
/// node of a mesh of that B-rep back to the user's surface it lies on, so that the written mesh
/// names only the entities of the user's model.

#include <CGAL_sweep/Faceted_brep.h>
#include <CGAL_sweep/Sweep_mesh.h>
#include <CGAL_sweep/Triangle_soup.h>
#include <CGAL_sweep/build_faceted_brep.h>
#include <CGAL_sweep/detect_assembly.h>
#include <CGAL_sweep/internal/surface_geometry.h>
#include <CGAL_sweep/internal/union_find.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep {

/// When two caps are one composite surface (composite_sliver_caps()).
struct Composite_options
{
  /// A cap corner at the curve between two caps below this angle (degrees) makes them a
  /// composite: sin 10 degrees = 0.17, under the least scaled Jacobian a mesh should have.
  double sliver_angle_degrees = 10;
  /// The most the caps' normals may turn across the curve between them (degrees): a composite
  /// is meshed as one chart, so it may fold across its inner curves as much as a chamfer, no more.
  double max_crease_degrees = 45;
  /// Volumes (ids) whose caps are also joined where they meet tangentially, whatever their
  /// corners: a fillet between two caps, or a face split without a crease, is no feature of the
  /// sweep either, but its curve may matter to the user (a boundary condition's patch), so these
  /// joins are made only for the volumes named here (sweep_mesh names those it could not mesh
  /// without them).
  std::vector<int> tangent_volumes;
};

/// One composite surface: user surfaces meshed as one.
struct Composite_surface
{
  int id = 0;                 ///< the id it has in the composite B-rep: that of its largest member
  std::vector<int> members;   ///< the user's surfaces it is made of (ids, sorted; `id` among them)
  std::vector<int> curves;    ///< the user's curves inside it, dropped from the composite B-rep
  /// the sharpest cap corner below Composite_options::sliver_angle_degrees it removes (degrees),
  /// 360 when it joins caps across tangent curves only
  double sliver_angle = 360;
  bool tangent = false;       ///< some of its members are joined across a tangent curve
};

/// What composite_sliver_caps() did. `original` is the user's B-rep when `composites` is not
/// empty (the B-rep passed in then holds the composite one), and empty otherwise.
struct Composite_caps
{
  std::vector<Composite_surface> composites;
  Faceted_brep original;
  /// the composite each surface of `original` is a member of (index into `composites`), or -1
  std::vector<int> composite_of;
  bool empty() const { return composites.empty(); }
};

namespace internal {

// The volumes (indices) each surface bounds, and its orientation in each.
inline std::vector<std::vector<std::pair<Index, int>>> surface_volumes(const Faceted_brep& brep)
{
  std::vector<std::vector<std::pair<Index, int>>> r(brep.surfaces.size());
  for(Index v = 0; v < brep.volumes.size(); ++v)
    for(const auto& vs : brep.volumes[v].surfaces) r[vs.surface].push_back({v, vs.orientation});
  return r;
}

// The group (index) every surface of curve `c` is in, by `group_of` (a group per surface, -1 for
// none), or -1 where they are not all in one: the curves a composite surface drops.
inline int inner_group(const Faceted_brep::Curve& c, const std::vector<int>& group_of)
{
  if(c.surfaces.empty()) return -1;
  const int g = group_of[c.surfaces.front()];
  for(Index s : c.surfaces)
    if(group_of[s] != g) return -1;
  return g;
}

// The B-rep with the surfaces of each group (surface indices of `brep`) as one surface: the
// groups' triangles take the id of the group's first surface, those of a member oriented against
// it in their volumes are reversed; the curves inside a group are left out of the curve edges,
// the vertices on no remaining curve out of the named vertices.
inline Faceted_brep composite_brep(const Faceted_brep& brep, const std::vector<std::vector<Index>>& groups,
                                   const std::vector<char>& reversed)
{
  std::vector<int> new_id(brep.surfaces.size());
  std::vector<int> group_of(brep.surfaces.size(), -1);
  for(Index s = 0; s < brep.surfaces.size(); ++s) new_id[s] = brep.surfaces[s].id;
  for(std::size_t g = 0; g < groups.size(); ++g)
    for(Index s : groups[g]) {
      new_id[s] = brep.surfaces[groups[g].front()].id;
      group_of[s] = int(g);
    }
  Triangle_soup soup;
  soup.points = brep.points;
  soup.source_name = brep.source_name;
  soup.triangles.reserve(brep.triangles.size());
  soup.triangle_surface_id.reserve(brep.triangles.size());
  for(Index t = 0; t < brep.triangles.size(); ++t) {
    const Index s = brep.triangle_surface[t];
    auto tri = brep.triangles[t];
    if(reversed[s]) std::swap(tri[1], tri[2]);
    soup.triangles.push_back(tri);
    soup.triangle_surface_id.push_back(new_id[s]);
  }
  std::vector<char> on_curve(brep.vertices.size(), 0);
  for(const auto& c : brep.curves) {
    if(inner_group(c, group_of) >= 0) continue;
    for(std::size_t k = 0; k + 1 < c.nodes.size(); ++k) soup.curve_edges.push_back({{c.nodes[k], c.nodes[k + 1]}, c.id});
    if(c.source_vertex != invalid_index) on_curve[c.source_vertex] = 1;
    if(c.target_vertex != invalid_index) on_curve[c.target_vertex] = 1;
  }
  soup.node_vertex_id.assign(brep.points.size(), 0);
  for(Index v = 0; v < brep.vertices.size(); ++v)
    if(on_curve[v]) soup.node_vertex_id[brep.vertices[v].node] = brep.vertices[v].id;
  for(const auto& vol : brep.volumes) {
    std::vector<int> ids;
    for(const auto& vs : vol.surfaces) ids.push_back(new_id[vs.surface]);
    std::sort(ids.begin(), ids.end());
    ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
    soup.volumes.push_back({vol.id, ids});
  }
  return build_faceted_brep(soup);
}

} // namespace internal

/// Finds the composite caps of `brep` (see the file comment) from its detection `a`: two caps
/// that share a curve, bound the same volumes, are caps facing the same way (both sources or both
/// targets) in every sweep of those volumes (and a sweep of one of them), turn by at most
/// `max_crease_degrees` across the curve, and have a corner below `sliver_angle_degrees` at one of
/// its ends, or, where every volume they bound is in `tangent_volumes`, meet tangentially there (at every edge of the
/// curve its two triangles turn by no more than the surfaces bend from them to their neighbours,
/// plus 3 degrees). Such pairs are joined into groups; each group becomes one surface with the id of its
/// member of most triangles (the smaller id on a tie). `brep` and `a` are then replaced by the
/// composite B-rep and its detection (detect_assembly() with `np`). A group is given up where two
/// of its members share another curve that fails the tests but the corner's (a sharp or a closed
/// one), and, with every group on
/// the same volume (the B-rep rebuilt without them), where a volume it bounds loses its sweep. The
/// user's B-rep is moved into the result. Nothing changes when no group is found, nor for a model
/// with a defect other than a repair (Faceted_brep::defects).
/// \throws Input_error as build_faceted_brep() (not expected: the composite B-rep is built from a
///         valid one).
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
Composite_caps composite_sliver_caps(Faceted_brep& brep, Assembly_detection& a, const Composite_options& opt = Composite_options(),
                                     const NamedParameters& np = CGAL::parameters::default_values())
{
  Composite_caps result;
  const std::size_t ns = brep.surfaces.size();
  // a model with a defect other than a repair is left as it is: the rebuilt B-rep would find the
  // defect again but name its nodes and triangles by position instead of by the input's tags
  for(const auto& d : brep.defects)
    if(!d.repaired()) return result;
  const auto vols = internal::surface_volumes(brep);
  // the role of a surface in the sweep of volume v: +1 source, -1 target, 0 neither
  auto role = [&](Index v, Index s) {
    const Sweep_scheme& sw = a.detection.volumes[v].sweep;
    const int id = brep.surfaces[s].id;
    if(std::find(sw.sources.begin(), sw.sources.end(), id) != sw.sources.end()) return 1;
    if(std::find(sw.targets.begin(), sw.targets.end(), id) != sw.targets.end()) return -1;
    return 0;
  };
  // the least corner of surface s at the ends of its uses of curve c
  auto corner_at = [&](Index s, Index c) {
    double least = 360;
    for(const auto& L : brep.surfaces[s].loops)
      for(std::size_t u = 0; u < L.uses.size(); ++u)
        if(L.uses[u].curve == c) {
          least = (std::min)(least, L.uses[u].start_angle);
          least = (std::min)(least, L.uses[(u + 1) % L.uses.size()].start_angle);
        }
    return least;
  };
  // the triangles at each node, for the bend of a surface next to a curve
  std::vector<std::vector<Index>> node_triangles;
  auto angle = [](const Faceted_brep::Vector_3& x, const Faceted_brep::Vector_3& y) {
    const double l = std::sqrt(x.squared_length() * y.squared_length());
    return l > 0 ? std::acos((std::max)(-1., (std::min)(1., (x * y) / l))) * 180 / CGAL_PI : 0.;
  };
  // the most the surface of triangle t bends from t to its neighbours in it (degrees)
  auto bend = [&](Index t) {
    const Index s = brep.triangle_surface[t];
    const Faceted_brep::Vector_3 n = brep.triangle_normal(t);
    double b = 0;
    for(Node_index v : brep.triangles[t])
      for(Index u : node_triangles[v])
        if(u != t && brep.triangle_surface[u] == s) b = (std::max)(b, angle(n, brep.triangle_normal(u)));
    return b;
  };
  // Tangent across curve C (G1 as far as the triangulation shows): at every edge of C the two
  // triangles there turn by no more than the surfaces bend from them to their neighbours, plus
  // 3 degrees: a fillet running into a face, not a crease
  auto smooth_across = [&](const Faceted_brep::Curve& C, int os, int ot) {
    if(node_triangles.empty()) {
      node_triangles.resize(brep.points.size());
      for(Index t = 0; t < brep.triangles.size(); ++t)
        for(Node_index v : brep.triangles[t]) node_triangles[v].push_back(t);
    }
    for(const auto& et : C.edge_triangles) {
      if(et.size() != 2 || et[0] == invalid_index || et[1] == invalid_index) return false;
      const double turn = angle(brep.triangle_normal(et[0]) * double(os), brep.triangle_normal(et[1]) * double(ot));
      if(turn > (std::max)(bend(et[0]), bend(et[1])) + 3) return false;
    }
    return true;
  };
  struct Pair
  {
    Index s, t, curve;
    double corner;  // the least corner at the curve, or 360 for a tangent join
  };
  std::vector<Pair> pairs;
  std::vector<char> joinable(brep.curves.size(), 0);  // the caps' tests and the crease's passed
  for(Index c = 0; c < brep.curves.size(); ++c) {
    const Faceted_brep::Curve& C = brep.curves[c];
    if(C.surfaces.size() != 2 || C.closed()) continue;
    const Index s = C.surfaces[0], t = C.surfaces[1];
    if(brep.surfaces[s].defective || brep.surfaces[t].defective || vols[s].empty() || vols[s].size() != vols[t].size()) continue;
    bool same = true, swept = false;
    for(std::size_t k = 0; k < vols[s].size() && same; ++k) {
      const Index v = vols[s][k].first;
      if(vols[t][k].first != v || !brep.volumes[v].defects.empty()) { same = false; break; }
      if(!a.detection.volumes[v].sweep.has_sweep()) continue;
      const int rs = role(v, s);
      same = rs != 0 && rs == role(v, t);
      swept = true;
    }
    if(!same || !swept) continue;
    // the turn across the curve, with both normals out of the first volume
    const int os = vols[s][0].second, ot = vols[t][0].second;
    double crease = 0;
    for(const auto& nn : C.node_normals) crease = (std::max)(crease, angle(nn[0] * double(os), nn[1] * double(ot)));
    if(crease > opt.max_crease_degrees) continue;
    joinable[c] = 1;
    const double corner = (std::min)(corner_at(s, c), corner_at(t, c));
    if(corner < opt.sliver_angle_degrees) { pairs.push_back({s, t, c, corner}); continue; }
    bool named = true;  // every volume the caps bound
    for(const auto& vo : vols[s])
      named = named && std::find(opt.tangent_volumes.begin(), opt.tangent_volumes.end(), brep.volumes[vo.first].id) !=
                         opt.tangent_volumes.end();
    if(named && smooth_across(C, os, ot)) pairs.push_back({s, t, c, 360.});
  }
  if(pairs.empty()) return result;

  std::vector<char> dropped(pairs.size(), 0);
  Faceted_brep composite;
  Assembly_detection detected;
  std::vector<std::vector<Index>> groups;
  std::vector<std::size_t> group_of_pair;
  std::vector<char> reversed(ns, 0);
  for(;;) {
    internal::Union_find uf(ns);
    for(std::size_t p = 0; p < pairs.size(); ++p)
      if(!dropped[p]) uf.unite(pairs[p].s, pairs[p].t);
    std::map<std::size_t, std::vector<Index>> by_root;
    for(std::size_t p = 0; p < pairs.size(); ++p)
      if(!dropped[p]) {
        by_root[uf.find(pairs[p].s)].push_back(pairs[p].s);
        by_root[uf.find(pairs[p].s)].push_back(pairs[p].t);
      }
    groups.clear();
    for(auto& g : by_root) {
      std::vector<Index> m = g.second;
      std::sort(m.begin(), m.end());
      m.erase(std::unique(m.begin(), m.end()), m.end());
      // the member of most triangles first (the smaller id on a tie)
      std::stable_sort(m.begin(), m.end(), [&](Index x, Index y) {
        const std::size_t nx = brep.surfaces[x].triangles.size(), ny = brep.surfaces[y].triangles.size();
        return nx != ny ? nx > ny : brep.surfaces[x].id < brep.surfaces[y].id;
      });
      groups.push_back(m);
    }
    if(groups.empty()) return result;
    // every curve inside a group must pass the tests of a pair but the corner's (a split line of
    // two curves, one with the sliver's corner); two members may share another curve, a sharp
    // one, or a closed one: then the group is given up
    std::vector<int> gof(ns, -1);
    for(std::size_t g = 0; g < groups.size(); ++g)
      for(Index s : groups[g]) gof[s] = int(g);
    std::vector<char> refused(groups.size(), 0);
    bool refuse = false;
    for(Index c = 0; c < brep.curves.size(); ++c) {
      const int g = internal::inner_group(brep.curves[c], gof);
      if(g >= 0 && !joinable[c]) refuse = refused[std::size_t(g)] = 1;
    }
    if(refuse) {
      for(std::size_t p = 0; p < pairs.size(); ++p)
        if(!dropped[p] && refused[std::size_t(gof[pairs[p].s])]) dropped[p] = 1;
      continue;
    }
    std::fill(reversed.begin(), reversed.end(), 0);
    for(const auto& g : groups)
      for(Index s : g) reversed[s] = vols[s][0].second != vols[g.front()][0].second;
    composite = internal::composite_brep(brep, groups, reversed);
    detected = detect_assembly(composite, np);
    // a volume that had a sweep must keep one
    std::map<int, Index> composite_volume;  // by id
    for(Index v = 0; v < composite.volumes.size(); ++v) composite_volume[composite.volumes[v].id] = v;
    bool changed = false;
    for(std::size_t p = 0; p < pairs.size(); ++p) {
      if(dropped[p]) continue;
      for(const auto& vo : vols[pairs[p].s]) {
        const Index v = vo.first;
        const auto cv = composite_volume.find(brep.volumes[v].id);
        if(a.detection.volumes[v].sweep.has_sweep() &&
           (cv == composite_volume.end() || !detected.detection.volumes[cv->second].sweep.has_sweep())) {
          dropped[p] = 1;
          changed = true;
        }
      }
    }
    if(!changed) break;
  }
  result.composite_of.assign(ns, -1);
  for(const auto& g : groups) {
    Composite_surface cs;
    cs.id = brep.surfaces[g.front()].id;
    for(Index s : g) {
      cs.members.push_back(brep.surfaces[s].id);
      result.composite_of[s] = int(result.composites.size());
    }
    std::sort(cs.members.begin(), cs.members.end());
    result.composites.push_back(cs);
  }
  for(std::size_t p = 0; p < pairs.size(); ++p)
    if(!dropped[p]) {
      Composite_surface& cs = result.composites[std::size_t(result.composite_of[pairs[p].s])];
      cs.sliver_angle = (std::min)(cs.sliver_angle, pairs[p].corner);
      cs.tangent = cs.tangent || pairs[p].corner >= 360;
    }
  for(const auto& c : brep.curves) {
    const int g = internal::inner_group(c, result.composite_of);
    if(g >= 0) result.composites[std::size_t(g)].curves.push_back(c.id);
  }
  for(auto& cs : result.composites) std::sort(cs.curves.begin(), cs.curves.end());
  result.original = std::move(brep);
  brep = std::move(composite);
  a = std::move(detected);
  return result;
}

/// Gives the quads and surface nodes of `mesh`, a mesh of the composite B-rep of `caps`, back to
/// the user's surfaces: each node on a composite goes to the member whose triangulation is
/// nearest to it, each quad to the member nearest to its centroid (reversed where that member is
/// oriented against the composite), and `mesh.surfaces` lists the members instead of the
/// composite. Volume, curve and vertex nodes are unchanged (the composite B-rep keeps the user's
/// ids for them). Nothing changes when `caps` is empty.
inline void restore_composite_surfaces(const Composite_caps& caps, Sweep_mesh& mesh)
{
  if(caps.empty()) return;
  const Faceted_brep& b = caps.original;
  typedef Faceted_brep::Point_3 P;
  const auto vols = internal::surface_volumes(b);
  std::map<int, std::size_t> composite_index;
  for(std::size_t g = 0; g < caps.composites.size(); ++g) composite_index[caps.composites[g].id] = g;
  // the triangles of each composite's members, in an AABB tree each
  std::vector<std::vector<Index>> member_of(caps.composites.size());
  std::vector<std::vector<internal::SK::Triangle_3>> tris(caps.composites.size());
  for(Index t = 0; t < b.triangles.size(); ++t) {
    const int g = caps.composite_of[b.triangle_surface[t]];
    if(g < 0) continue;
    tris[std::size_t(g)].emplace_back(b.points[b.triangles[t][0]], b.points[b.triangles[t][1]], b.points[b.triangles[t][2]]);
    member_of[std::size_t(g)].push_back(b.triangle_surface[t]);
  }
  std::vector<internal::Triangle_projector> near(caps.composites.size());
  for(std::size_t g = 0; g < near.size(); ++g) near[g].build(tris[g]);
  auto nearest = [&](std::size_t g, const P& p) { return member_of[g][near[g].closest(p).second]; };
  std::map<int, Index> member_index;  // the index in `b` of every member, by id
  for(Index s = 0; s < b.surfaces.size(); ++s)
    if(caps.composite_of[s] >= 0) member_index[b.surfaces[s].id] = s;
  for(std::size_t n = 0; n < mesh.nodes.size(); ++n) {
    Mesh_node_owner& o = mesh.node_owners[n];
    if(o.dimension != 2) continue;
    auto it = composite_index.find(o.id);
    if(it == composite_index.end()) continue;
    o.id = b.surfaces[nearest(it->second, mesh.nodes[n])].id;
  }
  std::vector<Sweep_mesh::Surface_patch> patches;
  std::map<int, std::vector<Sweep_mesh::Quad>> restored;
  for(auto& patch : mesh.surfaces) {
    auto it = composite_index.find(patch.id);
    if(it == composite_index.end()) { patches.push_back(std::move(patch)); continue; }
    const std::size_t g = it->second;
    for(const std::vector<int>::value_type m : caps.composites[g].members) restored[m];
    for(auto q : patch.quads) {
      const P c = CGAL::centroid(mesh.nodes[q[0]], mesh.nodes[q[1]], mesh.nodes[q[2]], mesh.nodes[q[3]]);
      // the member of the quad's nodes on the composite where they agree, else the nearest one
      Index s = invalid_index;
      bool agree = true;
      for(Mesh_node_index n : q)
        if(mesh.node_owners[n].dimension == 2) {
          const auto mi = member_index.find(mesh.node_owners[n].id);
          if(mi == member_index.end() || caps.composite_of[mi->second] != int(g)) continue;
          const Index m = mi->second;
          if(s == invalid_index) s = m;
          else if(m != s) agree = false;
        }
      if(s == invalid_index || !agree) s = nearest(g, c);
      // the member's triangles were reversed in the composite where it faced the other way
      if(vols[s].front().second != vols[member_index.at(caps.composites[g].id)].front().second) std::swap(q[1], q[3]);
      restored[b.surfaces[s].id].push_back(q);
    }
  }
  for(auto& r : restored) {
    Sweep_mesh::Surface_patch p;
    p.id = r.first;
    p.quads = std::move(r.second);
    patches.push_back(std::move(p));
  }
  std::sort(patches.begin(), patches.end(),
            [](const Sweep_mesh::Surface_patch& x, const Sweep_mesh::Surface_patch& y) { return x.id < y.id; });
  mesh.surfaces = std::move(patches);
}

} // namespace Sweep
} // namespace CGAL

#endif
