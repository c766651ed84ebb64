// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_IMPRINT_MULTISWEEP_H
#define CGAL_SWEEP_IMPRINT_MULTISWEEP_H

/// \file imprint_multisweep.h
/// S-T imprinting of many-to-one and many-to-many volumes: the sources and targets ("caps") of
/// such a volume are partitioned, virtually, into pieces that are one-to-one sweeps, and the caps
/// get their quad meshes (Cai & Tautges 2014, Algorithm 1 and Algorithms 3-5; Shepherd et al.
/// 2000, §3.1 "multisweeping").
///
/// The steps, on the surface meshes of the volume's linking surfaces (structured, from
/// mesh_mapped_surfaces.h) and the curve meshes of its caps:
///  1. **Sweep layers** ("buildLayers", Cai & Tautges 2014, Algorithm 1, line 2): walking the
///     linking quads from each cap's boundary gives every node of the linking meshes a layer index
///     and links the nodes into columns (a column: the nodes one above the other along the
///     linking surfaces). Every cap lies on one layer; layer 0 is the lowest cap, the layers grow
///     away from the first target.
///  2. **Edge patches and their propagation** (Algorithm 2): every column is one node of the
///     *arrangement*, a plane across the sweep direction; every boundary edge of a cap is one of
///     its edges. A cap loop therefore appears in the arrangement at every layer, including those
///     where it is not a curve of the model: that is the imprint of the loop on the other caps
///     (target to source and source to target at once, Algorithm 3). A column's position in the
///     arrangement is propagated slab by slab (SrcToTgt and TgtToSrc): the slab its loop is
///     imprinted on maps the column's end node there into the arrangement by the displacement of
///     the slab's boundary loops (Layer_frame_map: harmonic coordinates inside the slab's cage, mean
///     value coordinates outside it). Composed, the maps take every cap layer into one frame, so
///     loops of caps on different layers keep their nesting where the linking surfaces taper,
///     lean or are drafted. Where the linking surfaces are parallel to the sweep every map is the
///     identity and a column sits where its lowest node projects.
///  3. **Intersection processing** (Algorithm 4): the faces of the arrangement are the regions
///     between the projected loops (a constrained Delaunay triangulation of the columns with the
///     edges as constraints, flooded between constraints). Nested and disjoint loops and loops
///     sharing edges are handled. Loops whose projections cross are handled where they are the
///     outlines of two periodic linking surfaces along the sweep on disjoint levels (blind holes
///     from both sides): the interval assignment found the crossing points on the B-rep and put a
///     lattice column of each wall there (Interval_assignment::crossing_nodes), and the two
///     columns are one node of the arrangement (`same_columns`), so the loops meet at a node.
///     The same holds for a mapped wall whose two sides across the sweep are one curve each (a side
///     of a pocket or a slot over a hole from the other side): its sides are cut at the crossing
///     points; and for a tapered or drafted wall, whose crossing points are taken on its loop
///     nearer the other wall, where the linking surfaces between the two are along the sweep, or
///     carried there by the affine or else the harmonic map of the cross-sections between the two
///     (internal::multisweep_wall_crossings()). An outline that passes
///     close by another's vertex without crossing it gets a column there (internal::Wall_near_point).
///     Other crossings are refused: they would need new curve nodes.
///  4. **Surface matching** (Algorithm 5): a face of the arrangement is inside the material
///     between a cap facing up (the volume above it) and the next cap over it facing down; each
///     such stretch of layers is one one-to-one sweep, a *piece*. Caps must alternate along every
///     face, and where two neighbouring faces differ the edge between them must be a linking
///     surface over those layers; otherwise the volume is refused with the face and the layer.
///  5. **Meshes**: each face with material is meshed once, all-quad, in the plane (the mesher of
///     mesh_source_surfaces.h; every loop even, Shepherd et al. 2000, §3.1.3). The mesh of a cap
///     is the union of the meshes of the faces it covers, its nodes placed by the harmonic cage of
///     the layer (below) and projected onto the cap's triangulation along the sweep (Cap_along_sweep):
///     conformal along imprints by construction. A cap meshed earlier by another volume is kept when
///     it covers one face. Caps may be tilted or curved (a cone, a chamfer, a drafted floor): a cap
///     is imprinted in its own geometry as long as it is a height field over the plane across the
///     sweep (every triangle within max_cap_tilt_degrees of the sweep, is_height_field()); the
///     cage of a cap layer is then the cap's own loops, in the plane of their pseudo-area normal.
/// The nodes of a piece inside a layer are placed per *slab* (the layers between two successive
/// cap layers, over which the cross-section does not change): harmonic coordinates on the cage of
/// the slab's boundary loops in the arrangement's plane, morphed with the loops of each layer
/// (Cai & Tautges 2014, §3.3, eqs. 6-7, after the projection of eqs. 3-5). On a cap layer, the caps
/// and the part inside the volume are each bounded by curves of the model on that layer, and each
/// is placed by its own cage. The hexahedra are built
/// by multisweep_hexahedra() (multisweep_hexahedra.h).
///
/// The arrangement's plane is one plane for the whole volume, normal to the direction from the
/// first target into the volume, or, where that cap is tilted against the linking surfaces by more
/// than 15 degrees (a cone or a chamfer as the target), normal to the direction the linking
/// surfaces are most nearly parallel to. The frame of the arrangement is the cap layer with the
/// most cap-loop nodes; the other layers are mapped into it by the chained slab maps (SrcToTgt above
/// it, TgtToSrc below it). Where the pieces swept in that frame leave an inverted hexahedron, the
/// volume is imprinted again in the frame of the bottom layer (imprint_volume_checked() in
/// multisweep_hexahedra.h). Multisweeps whose layers turn (revolved many-to-one volumes) are refused
/// by the checks above rather than meshed wrongly.

#include <CGAL_sweep/Error.h>
#include <CGAL_sweep/Sweep_mesh.h>
#include <CGAL_sweep/detect_sweep.h>
#include <CGAL_sweep/internal/parallel.h>
#include <CGAL_sweep/internal/surface_geometry.h>
#include <CGAL_sweep/internal/surface_measures.h>
#include <CGAL_sweep/internal/union_find.h>
#include <CGAL_sweep/internal/sweep/layer_maps.h>
#include <CGAL_sweep/internal/sweep/sweep_layers.h>
#include <CGAL_sweep/mesh_curves.h>
#include <CGAL_sweep/mesh_source_surfaces.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep {

/// One one-to-one piece of a multisweep volume: a face of the arrangement swept between two caps.
struct Imprint_piece
{
  std::size_t face = 0;                        ///< face of the arrangement
  std::size_t first_layer = 0, last_layer = 0; ///< node layers of its bottom and top caps
  int bottom = 0, top = 0;                     ///< the surface ids of those caps
  std::size_t quads = 0;                       ///< quads of its cross-section
};

/// The imprinted partition of a multisweep volume and the data its hexahedra are swept from.
struct Imprinted_volume
{
  typedef Faceted_brep::Vector_3 Vector_3;
  int volume = 0;
  std::vector<int> sources, targets, linking;
  std::size_t layers = 0;                               ///< hexahedron layers, bottom cap to top cap
  std::vector<std::pair<int, std::size_t>> cap_layers;  ///< (surface id, node layer) of every cap
  std::vector<Imprint_piece> pieces;                    ///< the one-to-one sweeps it is made of
  std::vector<int> imprinted_surfaces;                  ///< caps split by imprints into several faces

  // The arrangement (used by multisweep_hexahedra()).
  Vector_3 up, e1, e2;                      ///< sweep direction and the plane's axes
  std::vector<internal::SPoint_2> uv;       ///< arrangement nodes: the columns first, then face nodes
  std::size_t number_of_columns = 0;
  std::vector<std::array<std::uint32_t, 4>> quads;  ///< counter-clockwise in (u, v)
  std::vector<std::uint32_t> quad_face;
  /// Loops of every face (arrangement nodes, the face on the left).
  std::vector<std::vector<std::vector<std::uint32_t>>> face_loops;
  /// occupied[f][k]: face f is inside the volume between node layers k and k + 1.
  std::vector<std::vector<char>> occupied;
  std::vector<std::size_t> transitions;     ///< node layers of the caps, increasing (0 and `layers` included)
  /// The node layer whose frame the arrangement is in (the other layers are mapped into it).
  std::size_t frame_layer = 0;
  /// Whether a face's mesh may differ from the plain split's (Paving_options::adaptive_split: a
  /// corner quad, or a first split below 0.3 whose alternatives were tried).
  bool adapted_paving = false;
  /// Mesh node of arrangement node a on node layer k, `invalid` where the sweep places one.
  std::vector<Mesh_node_index> node_at;
  static constexpr Mesh_node_index invalid = Mesh_node_index(-1);

  Mesh_node_index node(std::size_t a, std::size_t k) const { return node_at[a * (layers + 1) + k]; }
  Mesh_node_index& node(std::size_t a, std::size_t k) { return node_at[a * (layers + 1) + k]; }
  std::size_t number_of_pieces() const { return pieces.size(); }
};

namespace internal {

/// The faces of one slab (between two successive cap layers) that touch each other, with the
/// boundary loops of their union (arrangement nodes, the material on the left) and the nodes
/// the sweep moves.
struct Slab_component
{
  std::vector<std::size_t> faces;
  std::vector<std::vector<std::uint32_t>> loops;
  std::vector<std::uint32_t> movable;
};

/// The face of the arrangement on the left of every directed loop edge (a, b).
typedef std::map<std::pair<std::uint32_t, std::uint32_t>, std::size_t> Loop_edge_faces;

inline Loop_edge_faces loop_edge_faces(const Imprinted_volume& iv)
{
  Loop_edge_faces half;
  for(std::size_t f = 0; f < iv.face_loops.size(); ++f)
    for(const auto& L : iv.face_loops[f])
      for(std::size_t i = 0; i < L.size(); ++i) half[std::make_pair(L[i], L[(i + 1) % L.size()])] = f;
  return half;
}

/// The connected parts of the faces for which `in(f)` holds (faces touching along an edge), with
/// the boundary loops of each part. `where` names the layer in messages.
template <class In>
std::vector<Slab_component> face_components(const Imprinted_volume& iv, const In& in, const std::string& where, int layer)
{
  const std::size_t nf = iv.face_loops.size();
  const Loop_edge_faces half = loop_edge_faces(iv);
  auto occ = [&](std::size_t f) { return f < nf && in(f); };
  std::vector<std::size_t> comp(nf, std::size_t(-1));
  std::vector<Slab_component> out;
  for(std::size_t f0 = 0; f0 < nf; ++f0) {
    if(!occ(f0) || comp[f0] != std::size_t(-1)) continue;
    const std::size_t c = out.size();
    out.emplace_back();
    std::vector<std::size_t> stack(1, f0);
    comp[f0] = c;
    while(!stack.empty()) {
      const std::size_t f = stack.back();
      stack.pop_back();
      out[c].faces.push_back(f);
      for(const auto& L : iv.face_loops[f])
        for(std::size_t i = 0; i < L.size(); ++i) {
          auto it = half.find(std::make_pair(L[(i + 1) % L.size()], L[i]));
          if(it != half.end() && occ(it->second) && comp[it->second] == std::size_t(-1)) {
            comp[it->second] = c;
            stack.push_back(it->second);
          }
        }
    }
    std::sort(out[c].faces.begin(), out[c].faces.end());
    // boundary half-edges of the union, chained into loops
    std::map<std::uint32_t, std::uint32_t> next;
    for(std::size_t f : out[c].faces)
      for(const auto& L : iv.face_loops[f])
        for(std::size_t i = 0; i < L.size(); ++i) {
          const std::uint32_t a = L[i], b = L[(i + 1) % L.size()];
          auto it = half.find(std::make_pair(b, a));
          if(it != half.end() && occ(it->second)) continue;
          if(!next.emplace(a, b).second)
            throw Sweep_failure("the cross-section " + where + " pinches at a column (two loops touch)", layer);
        }
    std::vector<char> on_cage;
    while(!next.empty()) {
      std::vector<std::uint32_t> loop;
      std::uint32_t v = next.begin()->first;
      while(true) {
        auto it = next.find(v);
        if(it == next.end()) break;
        loop.push_back(v);
        v = it->second;
        next.erase(it);
      }
      out[c].loops.push_back(loop);
    }
    std::vector<char> cage(iv.uv.size(), 0), seen(iv.uv.size(), 0);
    for(const auto& L : out[c].loops)
      for(std::uint32_t a : L) cage[a] = 1;
    for(std::size_t q = 0; q < iv.quads.size(); ++q)
      if(comp[iv.quad_face[q]] == c)
        for(std::uint32_t a : iv.quads[q])
          if(!cage[a] && !seen[a]) { seen[a] = 1; out[c].movable.push_back(a); }
    std::sort(out[c].movable.begin(), out[c].movable.end());
  }
  return out;
}

/// The parts of the cross-section inside slab `slab` (between node layers transitions[slab] and
/// transitions[slab + 1]).
inline std::vector<Slab_component> slab_components(const Imprinted_volume& iv, std::size_t slab)
{
  const std::size_t k = iv.transitions[slab];
  return face_components(iv, [&](std::size_t f) { return iv.occupied[f][k] != 0; },
                         "between layers " + std::to_string(k) + " and " + std::to_string(iv.transitions[slab + 1]), int(k));
}

/// The parts of node layer `t` (a cap layer) with material above only (`side` +1: the caps facing
/// down), below only (-1: the caps facing up) or on both sides (0: inside the volume). Each part is
/// bounded by curves of the model at that layer, so its nodes are placed by its own cage.
inline std::vector<Slab_component> transition_components(const Imprinted_volume& iv, std::size_t t, int side)
{
  auto above = [&](std::size_t f) { return t < iv.layers && iv.occupied[f][t] != 0; };
  auto below = [&](std::size_t f) { return t > 0 && iv.occupied[f][t - 1] != 0; };
  return face_components(iv,
                         [&](std::size_t f) {
                           return side > 0 ? above(f) && !below(f) : side < 0 ? below(f) && !above(f) : above(f) && below(f);
                         },
                         "on layer " + std::to_string(t), int(t));
}

/// The maps of slab components that morph_slab_component() has bound, by the components' loops
/// and movable nodes: one sweep meets the same component on several slabs and cap layers (a
/// cross-section that a cap beside it does not change) and binds it once. A map's nodes depend on
/// its input alone, so they are those of a map bound for each call.
struct Slab_map_cache
{
  typedef std::pair<std::vector<std::vector<std::uint32_t>>, std::vector<std::uint32_t>> Key;
  std::map<Key, std::unique_ptr<Harmonic_layer_map<SK>>> harmonic;
  std::map<Key, std::unique_ptr<Mean_value_layer_map<SK>>> mean_value;
};

/// Positions of the movable nodes of a slab component on node layers `ks` (each in the slab):
/// harmonic coordinates on the component's cage in the arrangement's plane, morphed with the
/// loops of each layer (Cai & Tautges 2014, eqs. 3-7); mean value coordinates for a small
/// component of one convex loop that the layers move little (below). \throws Sweep_failure, Input_error.
inline std::vector<std::vector<SPoint_3>> morph_slab_component(const Imprinted_volume& iv, const Slab_component& c,
                                                                 const Sweep_mesh& mesh, const std::vector<std::size_t>& ks,
                                                                 Slab_map_cache* cache = nullptr)
{
  typedef std::vector<std::vector<SPoint_3>> Loops_3;
  auto lift = [&](std::uint32_t a) { return SPoint_3(iv.uv[a].x(), iv.uv[a].y(), 0.); };
  Loops_3 ref;
  for(const auto& L : c.loops) {
    ref.emplace_back();
    for(std::uint32_t a : L) ref.back().push_back(lift(a));
  }
  std::vector<SPoint_3> inner;
  for(std::uint32_t a : c.movable) inner.push_back(lift(a));
  std::vector<Loops_3> layers;
  for(std::size_t k : ks) {
    layers.emplace_back();
    for(const auto& L : c.loops) {
      layers.back().emplace_back();
      for(std::uint32_t a : L) {
        const Mesh_node_index n = iv.node(a, k);
        if(n == Imprinted_volume::invalid)
          throw Sweep_failure("layer " + std::to_string(k) + " of the cross-section is not bounded by linking surfaces", int(k));
        layers.back().back().push_back(mesh.nodes[n]);
      }
    }
  }
  std::vector<std::vector<SPoint_3>> out;
  if(inner.empty()) { out.assign(ks.size(), std::vector<SPoint_3>()); return out; }
  // How far the loops of the layers are from their places in the arrangement, across the sweep
  // (tapered or leaning linking surfaces), against the mean loop edge there.
  typedef Faceted_brep::Vector_3 Vector_3;
  const Vector_3 up = iv.up / std::sqrt(iv.up.squared_length()), e1 = iv.e1 / std::sqrt(iv.e1.squared_length()),
                 e2 = iv.e2 / std::sqrt(iv.e2.squared_length());
  double drift = 0, edges = 0, shortest = std::numeric_limits<double>::max();
  std::size_t nedges = 0;
  for(std::size_t i = 0; i < ks.size(); ++i)
    for(std::size_t l = 0; l < c.loops.size(); ++l)
      for(std::size_t j = 0; j < c.loops[l].size(); ++j) {
        const Vector_3 p = layers[i][l][j] - CGAL::ORIGIN;
        const SPoint_2& a = iv.uv[c.loops[l][j]];
        drift = (std::max)(drift, std::sqrt(CGAL::square(p * e1 - a.x()) + CGAL::square(p * e2 - a.y())));
        if(i == 0) {
          const double e = std::sqrt(CGAL::squared_distance(a, iv.uv[c.loops[l][(j + 1) % c.loops[l].size()]]));
          edges += e;
          shortest = (std::min)(shortest, e);
          ++nedges;
        }
      }
  const double edge = nedges ? edges / double(nedges) : 0;
  const int steps = drift > 0.5 * edge ? int((std::min)(16., std::ceil(drift / (0.5 * edge)))) : 1;
  if(steps == 1) {
    // A small convex part moved by less than a tenth of its loop's shortest edge (a round boss's
    // top, a rectangular pocket's floor, on walls along the sweep): mean value coordinates, as the
    // slab maps do for such moves (Layer_frame_map), without the cage's refinement and
    // factorisation, which cost more than the closed form below 2e5 pairs of a node and a loop
    // vertex. Only one convex loop: its mean value coordinates are positive (Floater 2003); on
    // other loops they are not, and the nodes they place near a reflex corner or a hole are worse.
    auto convex = [&]() {
      if(c.loops.size() != 1) return false;
      const auto& L = c.loops[0];
      int sign = 0;
      for(std::size_t j = 0; j < L.size(); ++j) {
        const SPoint_2 &p = iv.uv[L[(j + L.size() - 1) % L.size()]], &q = iv.uv[L[j]], &r = iv.uv[L[(j + 1) % L.size()]];
        const double ax = q.x() - p.x(), ay = q.y() - p.y(), bx = r.x() - q.x(), by = r.y() - q.y();
        const double turn = ax * by - ay * bx, scale = std::sqrt((ax * ax + ay * ay) * (bx * bx + by * by));
        if(std::abs(turn) <= 1e-9 * scale) continue;
        const int t = turn > 0 ? 1 : -1;
        if(sign && t != sign) return false;
        sign = t;
      }
      return true;
    };
    // without a cache, the map is bound in one of this call's own
    Slab_map_cache own;
    Slab_map_cache& maps = cache ? *cache : own;
    auto bound = [&](auto& table) {
      auto& slot = table[Slab_map_cache::Key(c.loops, c.movable)];
      if(!slot) slot.reset(new typename std::decay<decltype(*slot)>::type(ref, inner));
      slot->map(layers, out);
    };
    if(drift <= 0.1 * shortest && double(inner.size()) * double(nedges) <= 2e5 && convex()) bound(maps.mean_value);
    else bound(maps.harmonic);
    return out;
  }
  // Large moves: the positions are propagated (Cai & Tautges 2014, Algorithm 2) through steps of
  // at most half the mean edge, from the arrangement to the first layer (the loops moved a
  // fraction of the way each step), then layer to layer: one harmonic morph of a large move folds
  // where a loop grows or shrinks much against its distance to the others (a strongly tapered
  // hole); a chain of small ones stays a bijection.
  out.resize(ks.size());
  const std::size_t n0 = ks.size();
  Loops_3 from(c.loops.size());
  std::vector<SPoint_3> at(inner.size());
  {
    // The start is the arrangement itself, flat at the loops' mean height: loops and interior in one
    // plane, so that the interior is inside the cage and at height 0 over it. On a tilted layer (a
    // tilted cap, the rows of the walls under it) loops at their real heights around a flat interior
    // would put the interior off the loops' plane, and the morphs keep that offset on every layer.
    double height = 0;
    std::size_t count = 0;
    for(std::size_t l = 0; l < c.loops.size(); ++l)
      for(std::size_t j = 0; j < c.loops[l].size(); ++j) {
        height += (layers[0][l][j] - CGAL::ORIGIN) * up;
        ++count;
      }
    height /= double(count);
    for(std::size_t l = 0; l < c.loops.size(); ++l)
      for(std::size_t j = 0; j < c.loops[l].size(); ++j) {
        const SPoint_2& a = iv.uv[c.loops[l][j]];
        from[l].push_back(CGAL::ORIGIN + a.x() * e1 + a.y() * e2 + height * up);
      }
    for(std::size_t j = 0; j < inner.size(); ++j) {
      const SPoint_2& a = iv.uv[c.movable[j]];
      at[j] = CGAL::ORIGIN + a.x() * e1 + a.y() * e2 + height * up;
    }
  }
  const Loops_3 start = from;
  for(std::size_t i = 0; i < n0; ++i) {
    const int m = i == 0 ? steps : 1;
    for(int s = 1; s <= m; ++s) {
      Loops_3 to = layers[i];
      if(s < m)
        for(std::size_t l = 0; l < to.size(); ++l)
          for(std::size_t j = 0; j < to[l].size(); ++j)
            to[l][j] = start[l][j] + (double(s) / double(m)) * (layers[i][l][j] - start[l][j]);
      Harmonic_layer_map<SK> map(from, at);
      std::vector<std::vector<SPoint_3>> next;
      map.map(std::vector<Loops_3>(1, to), next);
      at = next[0];
      from = to;
    }
    out[i] = at;
  }
  return out;
}

/// The quads of part `comp` of the cross-section on one node layer as a chart in the plane across
/// the sweep (e1, e2): `at(a, p)` gives the position `p` of arrangement node `a` on that layer
/// (false: none, and the chart is empty), `fixed(a)` whether the node stays. `nodes` receives the
/// arrangement node of each chart node, `in_frame` the worst quad of the part in the arrangement.
template <class At, class Fixed>
Chart_quad_mesh part_chart(const Imprinted_volume& iv, const Slab_component& comp, const At& at, const Fixed& fixed,
                           std::vector<std::uint32_t>& nodes, double& in_frame)
{
  typedef std::uint32_t U;
  const Faceted_brep::Vector_3 e1 = iv.e1 / std::sqrt(iv.e1.squared_length()), e2 = iv.e2 / std::sqrt(iv.e2.squared_length());
  Chart_quad_mesh cq;
  std::unordered_map<U, std::size_t> local;
  nodes.clear();
  in_frame = 1;
  SPoint_2 x[4];
  for(std::size_t q = 0; q < iv.quads.size(); ++q) {
    if(!std::binary_search(comp.faces.begin(), comp.faces.end(), std::size_t(iv.quad_face[q]))) continue;
    std::array<std::size_t, 4> lq;
    for(int k = 0; k < 4; ++k) {
      const U a = iv.quads[q][std::size_t(k)];
      x[k] = iv.uv[a];
      auto it = local.find(a);
      if(it == local.end()) {
        SPoint_3 p;
        if(!at(a, p)) return Chart_quad_mesh();
        it = local.emplace(a, cq.uv.size()).first;
        cq.uv.push_back(SPoint_2((p - CGAL::ORIGIN) * e1, (p - CGAL::ORIGIN) * e2));
        cq.fixed.push_back(fixed(a));
        nodes.push_back(a);
      }
      lq[std::size_t(k)] = it->second;
    }
    in_frame = (std::min)(in_frame, quad_sj_2(x));
    cq.quads.push_back(lq);
  }
  return cq;
}

/// Smooths chart `cq` (part_chart()) with the smoothers of the arrangement's faces,
/// smooth_chart_mesh() and lift_worst_spots(); calls `move(i, d)` with the shift `d` across the
/// sweep of every free chart node `i` and returns true where that leaves fewer folded quads, or as
/// many and a better worst quad (a quad fixed by its loops can set the worst), else leaves it and
/// returns false.
template <class Move>
bool smooth_part_chart(const Imprinted_volume& iv, const Chart_quad_mesh& cq, int iterations, const Move& move)
{
  if(cq.quads.empty()) return false;
  const Faceted_brep::Vector_3 e1 = iv.e1 / std::sqrt(iv.e1.squared_length()), e2 = iv.e2 / std::sqrt(iv.e2.squared_length());
  auto folds = [](const Chart_quad_mesh& m) {
    std::size_t n = 0;
    SPoint_2 x[4];
    for(const auto& q : m.quads) {
      for(int k = 0; k < 4; ++k) x[k] = m.uv[q[std::size_t(k)]];
      n += !(quad_sj_2(x, 0) > 0);
    }
    return n;
  };
  Chart_quad_mesh s = cq;
  smooth_chart_mesh(s, iterations);
  lift_worst_spots(s, iterations);
  const std::size_t f0 = folds(cq), f1 = folds(s);
  if(!(f1 < f0 || (f1 == f0 && min_chart_quality(s) > min_chart_quality(cq)))) return false;
  for(std::size_t i = 0; i < s.uv.size(); ++i)
    if(!s.fixed[i]) move(i, (s.uv[i].x() - cq.uv[i].x()) * e1 + (s.uv[i].y() - cq.uv[i].y()) * e2);
  return true;
}

/// Smooths the nodes of a cap part (the caps facing one way on cap layer `t`) again where the
/// morph of the arrangement onto that layer (morph_slab_component(), positions `pos` of
/// `comp.movable`) folds or squeezes its quads. The harmonic morph of Cai & Tautges 2014 (§3.2,
/// eqs. 3-7) is a bijection of the part's cage, but a face of the arrangement far thinner than the
/// part (a sliver cap, its corners imprinted where the linking surfaces' columns drift unevenly)
/// can leave the quads inside it folded on a layer where they were fine in the arrangement. The
/// caps are height fields over the plane across the sweep (is_height_field()) and their nodes are
/// projected onto them along the sweep, so a quad folds on the cap exactly where it folds in that
/// plane. Where the worst quad of the part in the plane is below 0.2 and below half its worst in
/// the arrangement, the movable nodes are smoothed in the plane from the morphed positions, with
/// the part's loop nodes (and any node already on the layer) fixed (smooth_part_chart()); they
/// move across the sweep only. Returns whether they moved. (The layers inside the slabs are left
/// to the sweep's check and repair, multisweep_hexahedra.h: they need not be flat, and a quad
/// folded in that plane can be a valid face of hexahedra on a layer that tilts.)
inline bool smooth_cap_part(const Imprinted_volume& iv, const Slab_component& comp, std::size_t t, const Sweep_mesh& mesh,
                            int iterations, std::vector<SPoint_3>& pos)
{
  std::unordered_map<std::uint32_t, std::size_t> movable;
  for(std::size_t j = 0; j < comp.movable.size(); ++j)
    if(iv.node(comp.movable[j], t) == Imprinted_volume::invalid) movable[comp.movable[j]] = j;
  std::vector<std::uint32_t> nodes;
  double in_frame = 1;
  const Chart_quad_mesh cq = part_chart(
      iv, comp,
      [&](std::uint32_t a, SPoint_3& p) {
        auto it = movable.find(a);
        const Mesh_node_index n = iv.node(a, t);
        if(it == movable.end() && n == Imprinted_volume::invalid) return false;
        p = it != movable.end() ? pos[it->second] : mesh.nodes[n];
        return true;
      },
      [&](std::uint32_t a) { return movable.count(a) == 0; }, nodes, in_frame);
  const double on_layer = min_chart_quality(cq);
  if(cq.quads.empty() || !(on_layer < 0.2 && on_layer < 0.5 * in_frame)) return false;
  return smooth_part_chart(iv, cq, iterations, [&](std::size_t i, const Faceted_brep::Vector_3& d) {
    SPoint_3& p = pos[movable.at(nodes[i])];
    p = p + d;
  });
}

/// The map of one cap layer into the arrangement's plane (Cai & Tautges 2014, Algorithm 2,
/// SrcToTgt / TgtToSrc: the imprint of a loop on the next layer is its image under the harmonic
/// cage that maps the boundary loops of one layer onto those of the next). It is built per slab
/// from the slab's boundary loops at one of its cap layers (the columns' nodes there, projected
/// across the sweep) and the positions of the same columns in the arrangement, which the slabs
/// nearer the frame's layer have already mapped: composing the slab maps takes every layer into
/// the frame of that one (Arrangement_frame). A point of the layer moves by the interpolated displacement of the loops: harmonic
/// coordinates on the multiply-connected cage of the slab's cross-section (Cai & Tautges 2014,
/// §3.3, eqs. 6-7) inside it, mean value coordinates of all its loops (Hormann & Floater 2006,
/// eq. 11) outside it, where no cage holds the point (a cap facing down over the slab, a hole).
/// Both interpolate the loops and reproduce affine maps. Where no column moves across the sweep
/// (linking surfaces parallel to it) the map is the identity; where they move by less than a
/// tenth of the loops' shortest edge (the facets of a cylinder's wall along the sweep), mean value
/// coordinates inside too, without a cage (the cage's Delaunay refinement and factorisation were
/// half of the imprinting's time on such parts).
class Layer_frame_map
{
public:
  typedef std::vector<std::vector<SPoint_2>> Loops;

  Layer_frame_map() {}

  /// `loops`: the slab's boundary loops on the layer; `frame`: the same points in the arrangement.
  /// Displacements up to `tolerance` are ignored (the identity). \throws Input_error for loops that
  /// are no cage (crossing, touching).
  Layer_frame_map(const Loops& loops, const Loops& frame, double tolerance)
  {
    for(std::size_t l = 0; l < loops.size(); ++l)
      for(std::size_t i = 0; i < loops[l].size(); ++i) drift_ = (std::max)(drift_, std::sqrt(CGAL::squared_distance(loops[l][i], frame[l][i])));
    loops_ = loops;
    if(!(drift_ > tolerance)) return;
    identity_ = false;
    shift_.resize(loops.size());
    for(std::size_t l = 0; l < loops.size(); ++l)
      for(std::size_t i = 0; i < loops[l].size(); ++i)
        shift_[l].push_back({{frame[l][i].x() - loops[l][i].x(), frame[l][i].y() - loops[l][i].y()}});
    // nesting depth: even for outer loops (counter-clockwise), odd for holes (clockwise)
    const std::size_t n = loops_.size();
    std::vector<int> depth(n, 0);
    for(std::size_t l = 0; l < n; ++l)
      for(std::size_t m = 0; m < n; ++m)
        if(m != l && inside(loops_[m], loops_[l][0])) ++depth[l];
    for(std::size_t l = 0; l < n; ++l)
      if((area(loops_[l]) > 0) != (depth[l] % 2 == 0)) {
        std::reverse(loops_[l].begin(), loops_[l].end());
        std::reverse(shift_[l].begin(), shift_[l].end());
      }
    // a drift under a tenth of the loops' shortest edge (the facets of a cylinder's wall): mean
    // value coordinates everywhere, no cage; both interpolate the loops, and the displacement
    // there is too small for their difference to matter
    double shortest = std::numeric_limits<double>::max();
    for(const auto& L : loops_)
      for(std::size_t i = 0; i < L.size(); ++i) shortest = (std::min)(shortest, std::sqrt(CGAL::squared_distance(L[i], L[(i + 1) % L.size()])));
    if(drift_ <= 0.1 * shortest) return;
    for(std::size_t o = 0; o < n; ++o) {
      if(depth[o] % 2) continue;
      std::vector<std::size_t> ids(1, o);
      for(std::size_t h = 0; h < n; ++h)
        if(depth[h] == depth[o] + 1 && inside(loops_[o], loops_[h][0])) ids.push_back(h);
      Loops cl;
      for(std::size_t l : ids) cl.push_back(loops_[l]);
      Cage c;
      c.cage.reset(new Harmonic_cage_2<SK>(cl, slab_cage_options(cl)));
      c.values.resize(Eigen::Index(c.cage->number_of_cage_vertices()), 2);
      for(std::size_t j = 0; j < ids.size(); ++j)
        for(std::size_t i = 0; i < loops_[ids[j]].size(); ++i) {
          const Eigen::Index row = Eigen::Index(c.cage->cage_vertex_index(j, i));
          c.values(row, 0) = shift_[ids[j]][i][0];
          c.values(row, 1) = shift_[ids[j]][i][1];
        }
      cages_.push_back(std::move(c));
    }
  }

  bool is_identity() const { return identity_; }
  /// True when `p` is inside the slab's cross-section on the layer (inside an odd number of loops).
  bool covers(const SPoint_2& p) const
  {
    bool in = false;
    for(const auto& L : loops_) in = in != inside(L, p);
    return in;
  }
  /// The largest displacement of a loop point (also when it is ignored).
  double drift() const { return drift_; }

  SPoint_2 operator()(const SPoint_2& p) const
  {
    if(is_identity()) return p;
    for(const Cage& c : cages_)
      if(c.cage->is_in_domain(p)) {
        const Eigen::MatrixXd d = c.cage->interpolate(c.values, c.cage->locate(std::vector<SPoint_2>(1, p)));
        return SPoint_2(p.x() + d(0, 0), p.y() + d(0, 1));
      }
    // mean value coordinates, signed angles (tan(a/2) = A / (r r' + D))
    double W = 0, sx = 0, sy = 0;
    for(std::size_t l = 0; l < loops_.size(); ++l) {
      const auto& L = loops_[l];
      const std::size_t m = L.size();
      std::vector<double> r(m), t(m);
      for(std::size_t i = 0; i < m; ++i) {
        r[i] = std::sqrt(CGAL::squared_distance(L[i], p));
        if(r[i] == 0) return SPoint_2(p.x() + shift_[l][i][0], p.y() + shift_[l][i][1]);
      }
      for(std::size_t i = 0; i < m; ++i) {
        const std::size_t j = (i + 1) % m;
        const double ax = L[i].x() - p.x(), ay = L[i].y() - p.y(), bx = L[j].x() - p.x(), by = L[j].y() - p.y();
        const double den = r[i] * r[j] + ax * bx + ay * by;
        t[i] = den > 1e-14 * r[i] * r[j] ? (ax * by - ay * bx) / den : 0;
      }
      for(std::size_t i = 0; i < m; ++i) {
        const double w = (t[(i + m - 1) % m] + t[i]) / r[i];
        W += w;
        sx += w * shift_[l][i][0];
        sy += w * shift_[l][i][1];
      }
    }
    if(!(std::abs(W) > 1e-12)) {  // degenerate: inverse-distance weights
      W = sx = sy = 0;
      for(std::size_t l = 0; l < loops_.size(); ++l)
        for(std::size_t i = 0; i < loops_[l].size(); ++i) {
          const double w = 1. / CGAL::squared_distance(loops_[l][i], p);
          W += w;
          sx += w * shift_[l][i][0];
          sy += w * shift_[l][i][1];
        }
    }
    return SPoint_2(p.x() + sx / W, p.y() + sy / W);
  }

private:
  static double area(const std::vector<SPoint_2>& L)
  {
    double a = 0;
    for(std::size_t i = 0, j = L.size() - 1; i < L.size(); j = i++) a += L[j].x() * L[i].y() - L[i].x() * L[j].y();
    return a / 2;
  }
  static bool inside(const std::vector<SPoint_2>& L, const SPoint_2& p)
  {
    bool in = false;
    for(std::size_t i = 0, j = L.size() - 1; i < L.size(); j = i++)
      if((L[i].y() > p.y()) != (L[j].y() > p.y()) &&
         p.x() < (L[j].x() - L[i].x()) * (p.y() - L[i].y()) / (L[j].y() - L[i].y()) + L[i].x())
        in = !in;
    return in;
  }
  struct Cage
  {
    std::unique_ptr<Harmonic_cage_2<SK>> cage;
    Eigen::MatrixXd values;  // displacement of every cage vertex
  };
  Loops loops_;
  std::vector<std::vector<std::array<double, 2>>> shift_;
  std::vector<Cage> cages_;
  double drift_ = 0;
  bool identity_ = true;
};

/// Largest angle between a cap's triangles and the plane across the sweep (`up` the unit direction
/// the cap faces): a cap up to it is imprinted in its own geometry, its nodes placed along the sweep
/// onto it (Cai & Tautges 2014, §3.2: the projection of a layer along the sweep).
constexpr double max_cap_tilt_degrees = 75;

/// Whether surface `s` is a height field over the plane across the sweep: every triangle faces
/// along `up` (its normal, in the surface's orientation, at most max_cap_tilt_degrees from it), so
/// that the projection along the sweep is one to one and the cap can be imprinted in its own
/// geometry. Otherwise `why` says which triangle folds or stands across the sweep.
inline bool is_height_field(const Faceted_brep& brep, Index s, const Faceted_brep::Vector_3& up, std::string& why)
{
  const double lim = std::cos(max_cap_tilt_degrees * CGAL_PI / 180);
  const double mean = mean_normal(brep, s) * up;
  auto degrees = [](double c) { return std::to_string(int(std::acos((std::max)(-1., (std::min)(1., c))) * 180 / CGAL_PI + 0.5)); };
  if(!(mean >= lim)) {
    why = "does not face along the sweep direction (its mean outward normal is at " + degrees(mean) +
          " degrees to it, more than " + degrees(lim) + "): a tilted cap is not a height field over the plane across the sweep";
    return false;
  }
  for(Index t : brep.surfaces[s].triangles) {
    const double c = brep.triangle_normal(t) * up;
    if(!(c >= lim)) {
      why = "is not a height field over the plane across the sweep (its triangle " + std::to_string(t) + " is at " + degrees(c) +
            " degrees to the sweep, more than " + degrees(lim) + "): a tilted cap that " +
            (c > 0 ? "stands almost along" : "folds back over") + " the sweep cannot be imprinted along it";
      return false;
    }
  }
  return true;
}

/// The points of a height-field cap (is_height_field()) along the sweep: the point of the cap's
/// triangulation over or under a point of space, along `up` (Cai & Tautges 2014, §3.2: a layer's
/// nodes are projected onto the cap along the sweep, not to the closest point, which moves them
/// across it on a tilted or curved cap and breaks the imprinted mesh's layout). Points whose
/// projection is on no triangle (round-off at the cap's boundary) go to the closest point.
class Cap_along_sweep
{
public:
  Cap_along_sweep(const Faceted_brep& brep, Index s, const Faceted_brep::Vector_3& up) : geo_(brep, s)
  {
    up_ = up / std::sqrt(up.squared_length());
    const Faceted_brep::Vector_3 t = std::abs(up_.x()) < 0.6 ? Faceted_brep::Vector_3(1, 0, 0) : Faceted_brep::Vector_3(0, 1, 0);
    e1_ = CGAL::cross_product(up_, t);
    e1_ = e1_ / std::sqrt(e1_.squared_length());
    e2_ = CGAL::cross_product(up_, e1_);
    for(Index t : brep.surfaces[s].triangles) {
      std::array<SPoint_3, 3> x;
      for(int j = 0; j < 3; ++j) x[std::size_t(j)] = brep.points[brep.triangles[t][std::size_t(j)]];
      tris_.push_back(x);
    }
    for(const auto& x : tris_)
      for(const auto& p : x) box_ += to_2(p).bbox();
    n_ = std::size_t(std::max(1., std::sqrt(double(tris_.size()))));
    cells_.resize(n_ * n_);
    for(std::size_t i = 0; i < tris_.size(); ++i) {
      CGAL::Bbox_2 b;
      for(const auto& p : tris_[i]) b += to_2(p).bbox();
      const std::size_t x0 = cell(b.xmin(), 0), x1 = cell(b.xmax(), 0), y0 = cell(b.ymin(), 1), y1 = cell(b.ymax(), 1);
      for(std::size_t y = y0; y <= y1; ++y)
        for(std::size_t x = x0; x <= x1; ++x) cells_[y * n_ + x].push_back(i);
    }
  }

  SPoint_3 operator()(const SPoint_3& p) const
  {
    const SPoint_2 q = to_2(p);
    if(q.x() >= box_.xmin() && q.x() <= box_.xmax() && q.y() >= box_.ymin() && q.y() <= box_.ymax())
      for(std::size_t i : cells_[cell(q.y(), 1) * n_ + cell(q.x(), 0)]) {
        const auto& x = tris_[i];
        const SPoint_2 a = to_2(x[0]), b = to_2(x[1]), c = to_2(x[2]);
        const double area = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
        if(!(std::abs(area) > 0)) continue;
        const double l1 = ((c.x() - q.x()) * (a.y() - q.y()) - (c.y() - q.y()) * (a.x() - q.x())) / area;
        const double l2 = ((a.x() - q.x()) * (b.y() - q.y()) - (a.y() - q.y()) * (b.x() - q.x())) / area;
        const double l0 = 1 - l1 - l2;
        const double eps = -1e-9;
        if(l0 < eps || l1 < eps || l2 < eps) continue;
        const double h = l0 * ((x[0] - CGAL::ORIGIN) * up_) + l1 * ((x[1] - CGAL::ORIGIN) * up_) + l2 * ((x[2] - CGAL::ORIGIN) * up_);
        return p + (h - (p - CGAL::ORIGIN) * up_) * up_;
      }
    return geo_.project(p);
  }

private:
  SPoint_2 to_2(const SPoint_3& p) const { return SPoint_2((p - CGAL::ORIGIN) * e1_, (p - CGAL::ORIGIN) * e2_); }
  std::size_t cell(double v, int axis) const
  {
    const double lo = axis ? box_.ymin() : box_.xmin(), hi = axis ? box_.ymax() : box_.xmax();
    const double f = hi > lo ? (v - lo) / (hi - lo) : 0;
    return std::size_t((std::min)(double(n_ - 1), (std::max)(0., std::floor(f * double(n_)))));
  }
  Meshed_surface_geometry geo_;
  Faceted_brep::Vector_3 up_, e1_, e2_;
  std::vector<std::array<SPoint_3, 3>> tris_;
  CGAL::Bbox_2 box_;
  std::size_t n_ = 1;
  std::vector<std::vector<std::size_t>> cells_;
};

/// The layer whose frame the arrangement is in (Cai & Tautges 2014, Algorithm 2: the loops of the
/// other layers are mapped into it by the chained SrcToTgt / TgtToSrc slab maps).
enum class Arrangement_frame
{
  FINEST_CAP_LAYER,  ///< the cap layer with the most cap-loop nodes (ties: the lowest)
  LOWEST_LAYER,      ///< the bottom cap layer, every column mapped from the slab below it first
  GIVEN_LAYER        ///< the cap layer `frame_layer` of imprint_volume()
};

/// Seconds spent by imprint_volume() in its two parts (a diagnostic for benchmarks): the
/// imprinting proper (steps 1-4 of the file comment: the layers, the columns mapped through the
/// slabs, the arrangement and its pieces; Cai & Tautges 2014, Algorithms 1, 3, 4 and 5) and the
/// quad meshes of the pieces' caps (step 5: the all-quad meshes of the arrangement's faces and
/// their nodes on every cap, the counterpart of a one-to-one sweep's source and target meshes).
struct Imprint_timings
{
  double imprinting = 0;
  double cap_meshes = 0;
};

/// Builds the imprinted partition of volume `vi` (steps 1-5 of the file comment) from the quads
/// of its linking surfaces (`surface_quads`, by surface index) and the curve meshes of its caps.
/// Caps with quads already (`surface_quads` not empty) keep them. On success the new cap nodes
/// are added to `mesh` and the caps' quads to `surface_quads`.
/// `same_columns`: pairs of nodes of the linking surfaces that lie on one lattice column of a
/// periodic surface with holes, below and above a hole (mesh_periodic_surface_with_holes()): the
/// rim under a window and the rim over it are one circle, so their columns are one node of the
/// arrangement even where the faceted input puts their nodes a little apart (a column is merged
/// only within a quarter of the shortest edge of the caps' loops); also the nodes of two walls'
/// loops where the walls' outlines cross (Interval_assignment::crossing_nodes).
/// \throws Sweep_failure with the reason when the volume cannot be imprinted.
/// `frame_choice` (and `frame_layer`): the layer whose frame the arrangement is in. `timings`,
/// where given, gets the seconds of the two parts (Imprint_timings).
inline Imprinted_volume imprint_volume(const Faceted_brep& brep, Index vi, const Sweep_scheme& sw, const Curve_meshes& cm,
                                       Sweep_mesh& mesh, std::vector<std::vector<Sweep_mesh::Quad>>& surface_quads,
                                       const Paving_options& paving, Arrangement_frame frame_choice = Arrangement_frame::FINEST_CAP_LAYER,
                                       std::size_t frame_layer = 0,
                                       const std::vector<std::pair<Mesh_node_index, Mesh_node_index>>& same_columns = {},
                                       Imprint_timings* timings = nullptr)
{
  const auto start = std::chrono::steady_clock::now();
  typedef Faceted_brep::Vector_3 Vector_3;
  typedef std::uint32_t U;
  const Mesh_node_index NONE = Imprinted_volume::invalid;
  Imprinted_volume iv;
  iv.volume = sw.volume;
  iv.sources = sw.sources;
  iv.targets = sw.targets;
  iv.linking = sw.linking;
  const Faceted_brep::Volume& V = brep.volumes[vi];
  auto orientation = [&](Index s) {
    for(const auto& vs : V.surfaces)
      if(vs.surface == s) return vs.orientation;
    return 1;
  };
  auto name = [&](Index s) { return "surface " + std::to_string(brep.surfaces[s].id); };

  // caps and their boundary edges
  std::vector<Index> caps;
  for(int id : sw.targets) caps.push_back(brep.surface_index(id));
  for(int id : sw.sources) caps.push_back(brep.surface_index(id));
  std::vector<std::vector<std::vector<Mesh_node_index>>> cap_loops(caps.size());
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cap_edge;  // the caps on a mesh edge
  for(std::size_t c = 0; c < caps.size(); ++c)
    for(const auto& L : brep.surfaces[caps[c]].loops) {
      cap_loops[c].push_back(cm.loop_nodes(L));
      const auto& l = cap_loops[c].back();
      for(std::size_t i = 0; i < l.size(); ++i) cap_edge[edge_key(l[i], l[(i + 1) % l.size()])].push_back(c);
    }
  std::vector<Sweep_mesh::Quad> lquads;
  for(int id : sw.linking) {
    const Index s = brep.surface_index(id);
    if(surface_quads[s].empty()) throw Sweep_failure("linking surface " + std::to_string(id) + " has no quads");
    lquads.insert(lquads.end(), surface_quads[s].begin(), surface_quads[s].end());
  }
  const Edge_quad_map ledges = edge_quads(lquads, "the linking surfaces");

  // 1. layers and columns
  iv.up = -(mean_normal(brep, caps[0]) * double(orientation(caps[0])));
  if(iv.up.squared_length() == 0) throw Sweep_failure(name(caps[0]) + " has no area");
  {
    const Vector_3 t = std::abs(iv.up.x()) < 0.6 ? Vector_3(1, 0, 0) : Vector_3(0, 1, 0);
    iv.e1 = CGAL::cross_product(iv.up, t);
    iv.e1 = iv.e1 / std::sqrt(iv.e1.squared_length());
    iv.e2 = CGAL::cross_product(iv.up, iv.e1);
  }
  std::unordered_map<Mesh_node_index, long> layer;
  std::unordered_map<Mesh_node_index, Mesh_node_index> up_of, down_of;
  std::vector<long> cap_layer(caps.size(), 0);
  std::vector<char> cap_seen(caps.size(), 0);
  auto set_layer = [&](Mesh_node_index n, long k) {
    auto r = layer.emplace(n, k);
    if(!r.second && r.first->second != k)
      throw Sweep_failure("the linking surfaces put mesh node " + std::to_string(n) + " on two layers (" +
                          std::to_string(r.first->second) + " and " + std::to_string(k) + "): the caps are not layers of one sweep");
  };
  auto link = [&](Mesh_node_index lo, Mesh_node_index hi) {
    auto a = up_of.emplace(lo, hi), b = down_of.emplace(hi, lo);
    if((!a.second && a.first->second != hi) || (!b.second && b.first->second != lo))
      throw Sweep_failure("the linking quads are not structured columns at mesh node " + std::to_string(lo));
  };
  std::vector<std::size_t> queue(1, 0);
  cap_seen[0] = 1;
  for(std::size_t qi = 0; qi < queue.size(); ++qi) {
    const std::size_t c = queue[qi];
    for(const auto& l : cap_loops[c])
      for(std::size_t i = 0; i < l.size(); ++i) {
        Mesh_node_index a = l[i], b = l[(i + 1) % l.size()];
        set_layer(a, cap_layer[c]);
        auto it = ledges.find(edge_key(a, b));
        if(it == ledges.end()) {
          // two caps side by side (a cap split by a curve, e.g. where another volume touches it):
          // the same layer, no column between them
          const std::vector<std::size_t>& on = cap_edge.at(edge_key(a, b));
          for(std::size_t c2 : on) {
            if(c2 == c) continue;
            if(!cap_seen[c2]) { cap_seen[c2] = 1; cap_layer[c2] = cap_layer[c]; queue.push_back(c2); }
            else if(cap_layer[c2] != cap_layer[c])
              throw Sweep_failure(name(caps[c]) + " and " + name(caps[c2]) + " meet along a curve but lie on layers " +
                                  std::to_string(cap_layer[c]) + " and " + std::to_string(cap_layer[c2]));
          }
          if(on.size() == 2) continue;
        }
        if(it == ledges.end() || it->second.count != 1)
          throw Sweep_failure("mesh edge (" + std::to_string(a) + ", " + std::to_string(b) + ") of the boundary of " + name(caps[c]) +
                              " is on " + std::to_string(it == ledges.end() ? 0 : it->second.count) + " linking quads, not 1");
        std::uint32_t q = it->second.q[0];
        int sigma = 0;
        long k = cap_layer[c];
        for(std::size_t step = 0;; ++step) {
          if(step > lquads.size()) throw Sweep_failure("the linking quads from " + name(caps[c]) + " close on themselves");
          const Mesh_node_index a2 = across(lquads[q], a, b), b2 = across(lquads[q], b, a);
          if(sigma == 0) {
            const Vector_3 d = (CGAL::midpoint(mesh.nodes[a2], mesh.nodes[b2]) - CGAL::midpoint(mesh.nodes[a], mesh.nodes[b]));
            const double along = d * iv.up, len = std::sqrt(d.squared_length());
            if(!(std::abs(along) > 0.2 * len))
              throw Sweep_failure("the linking surface at mesh edge (" + std::to_string(a) + ", " + std::to_string(b) + ") of " +
                                  name(caps[c]) + " does not advance across the caps (layers that turn: not supported)");
            sigma = along > 0 ? 1 : -1;
          }
          k += sigma;
          set_layer(a2, k);
          set_layer(b2, k);
          if(sigma > 0) { link(a, a2); link(b, b2); }
          else { link(a2, a); link(b2, b); }
          auto ce = cap_edge.find(edge_key(a2, b2));
          if(ce != cap_edge.end()) {
            const std::size_t c2 = ce->second[0];
            if(!cap_seen[c2]) { cap_seen[c2] = 1; cap_layer[c2] = k; queue.push_back(c2); }
            else if(cap_layer[c2] != k)
              throw Sweep_failure("the linking surfaces put " + name(caps[c2]) + " on two layers (" + std::to_string(cap_layer[c2]) +
                                  " and " + std::to_string(k) + ")");
            break;
          }
          auto nx = ledges.find(edge_key(a2, b2));
          std::uint32_t q2 = std::uint32_t(-1);
          if(nx != ledges.end())
            for(int j = 0; j < nx->second.count; ++j)
              if(nx->second.q[j] != q) q2 = nx->second.q[j];
          if(q2 == std::uint32_t(-1))
            throw Sweep_failure("the linking quads from " + name(caps[c]) + " end at mesh edge (" + std::to_string(a2) + ", " +
                                std::to_string(b2) + "), which is on no cap");
          q = q2;
          a = a2;
          b = b2;
        }
      }
  }
  for(std::size_t c = 0; c < caps.size(); ++c)
    if(!cap_seen[c]) throw Sweep_failure(name(caps[c]) + " is not reached through the linking surfaces");
  long lo = 0, hi = 0;
  for(long k : cap_layer) { lo = (std::min)(lo, k); hi = (std::max)(hi, k); }
  iv.layers = std::size_t(hi - lo);
  if(iv.layers == 0) throw Sweep_failure("all caps lie on one layer");
  for(std::size_t c = 0; c < caps.size(); ++c) {
    cap_layer[c] -= lo;
    iv.cap_layers.emplace_back(brep.surfaces[caps[c]].id, std::size_t(cap_layer[c]));
    iv.transitions.push_back(std::size_t(cap_layer[c]));
  }
  std::sort(iv.transitions.begin(), iv.transitions.end());
  iv.transitions.erase(std::unique(iv.transitions.begin(), iv.transitions.end()), iv.transitions.end());

  // columns, in the order of the caps' loops (deterministic)
  std::unordered_map<Mesh_node_index, U> column_index;
  std::vector<std::vector<Mesh_node_index>> columns;
  std::vector<std::size_t> column_low;
  for(std::size_t c = 0; c < caps.size(); ++c)
    for(const auto& l : cap_loops[c])
      for(Mesh_node_index n : l) {
        if(column_index.count(n)) continue;
        Mesh_node_index b = n;
        for(auto it = down_of.find(b); it != down_of.end(); it = down_of.find(b)) b = it->second;
        std::vector<Mesh_node_index> col(1, b);
        for(auto it = up_of.find(b); it != up_of.end(); it = up_of.find(b)) { b = it->second; col.push_back(b); }
        const U id = U(columns.size());
        for(Mesh_node_index m : col) column_index[m] = id;
        column_low.push_back(std::size_t(layer.at(col[0]) - lo));
        columns.push_back(col);
      }
  // arrangement nodes: the columns' projections; columns that project onto the same point (the same
  // circle of the part on two levels not joined by a linking surface, e.g. a groove) are one node
  // (the position of a column is that of its lowest node, a curve node of a cap: on the input's
  // curve, where the column's other nodes may sit on the facets of a curved linking surface)
  // The sweep direction: the first target's normal, unless that cap is tilted against the linking
  // surfaces (a cone or a chamfer as the target): then the direction to which the linking surfaces
  // are most nearly parallel (the least eigenvector of their area-weighted normal tensor).
  {
    Eigen::Matrix3d T = Eigen::Matrix3d::Zero();
    for(const auto& Q : lquads) {
      const Vector_3 n = CGAL::cross_product(mesh.nodes[Q[2]] - mesh.nodes[Q[0]], mesh.nodes[Q[3]] - mesh.nodes[Q[1]]);
      const double len = std::sqrt(n.squared_length());
      if(!(len > 0)) continue;
      const Eigen::Vector3d e(n.x(), n.y(), n.z());
      T += e * e.transpose() / len;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(T);
    const Eigen::Vector3d d = es.eigenvectors().col(0);
    Vector_3 axis(d(0), d(1), d(2));
    const double cosine = (axis * iv.up) / std::sqrt(iv.up.squared_length());
    if(es.eigenvalues()(0) < 0.25 * es.eigenvalues()(1) && std::abs(cosine) < std::cos(15 * CGAL_PI / 180)) {
      iv.up = cosine > 0 ? axis : -axis;
      const Vector_3 t = std::abs(iv.up.x()) < 0.6 ? Vector_3(1, 0, 0) : Vector_3(0, 1, 0);
      iv.e1 = CGAL::cross_product(iv.up, t);
      iv.e1 = iv.e1 / std::sqrt(iv.e1.squared_length());
      iv.e2 = CGAL::cross_product(iv.up, iv.e1);
    }
  }
  // Positions of the columns in the arrangement: the projection of a node of each, mapped layer by
  // layer into the frame of the arrangement's layer (Arrangement_frame) by the cages of the slabs
  // between (Cai & Tautges 2014, Algorithm 2; Layer_frame_map). Where the linking surfaces are parallel to the sweep every map is
  // the identity and a column is where its lowest node projects.
  auto project = [&](Mesh_node_index n) {
    const Vector_3 p = mesh.nodes[n] - CGAL::ORIGIN;
    return SPoint_2(p * iv.e1, p * iv.e2);
  };
  // frames[2 s] and frames[2 s + 1]: slab s's maps on its lower and upper cap layers
  const std::size_t nslabs = iv.transitions.size() - 1;
  std::vector<Layer_frame_map> frames(2 * nslabs);
  std::vector<char> frame_built(2 * nslabs, 0);
  std::vector<SPoint_2> column_uv(columns.size());
  {
    double scale = 0;
    {
      CGAL::Bbox_3 box;
      for(const auto& col : columns) box += mesh.nodes[col[0]].bbox();
      scale = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) + CGAL::square(box.zmax() - box.zmin()));
    }
    auto layer_of = [&](Mesh_node_index n) {
      auto it = layer.find(n);
      return it == layer.end() ? long(-1) : it->second - lo;
    };
    auto slab_of = [&](std::size_t k) {  // the slab whose lower layer is k
      return std::size_t(std::lower_bound(iv.transitions.begin(), iv.transitions.end(), k) - iv.transitions.begin());
    };
    // the boundary loops of slab s on its lower (side 0) or upper (side 1) layer: the rows of the
    // linking quads of the slab there
    auto slab_loops = [&](std::size_t s, int side, std::vector<std::vector<Mesh_node_index>>& out) {
      const long t = long(iv.transitions[s + std::size_t(side)]), inner = side ? t - 1 : t + 1;
      std::map<Mesh_node_index, std::vector<Mesh_node_index>> adj;
      for(const auto& Q : lquads) {
        std::vector<Mesh_node_index> row;
        int other = 0;
        for(Mesh_node_index n : Q) {
          const long k = layer_of(n);
          if(k == t) row.push_back(n);
          else if(k == inner) ++other;
        }
        if(row.size() == 2 && other == 2) {
          adj[row[0]].push_back(row[1]);
          adj[row[1]].push_back(row[0]);
        }
      }
      std::map<Mesh_node_index, char> done;
      for(const auto& a : adj) {
        if(done.count(a.first)) continue;
        out.emplace_back();
        Mesh_node_index prev = NONE, v = a.first;
        do {
          const auto& nb = adj.at(v);
          if(nb.size() != 2 || done.count(v)) throw Sweep_failure("the rows of layer " + std::to_string(t) + " are not loops", int(t));
          done[v] = 1;
          out.back().push_back(v);
          const Mesh_node_index w = nb[0] != prev ? nb[0] : nb[1];
          prev = v;
          v = w;
        } while(v != a.first);
      }
    };
    std::vector<std::vector<std::vector<Mesh_node_index>>> walls(2 * nslabs);
    std::vector<char> walls_ok(2 * nslabs, 0);
    for(std::size_t s = 0; s < nslabs; ++s)
      for(int side = 0; side < 2; ++side) {
        try {
          slab_loops(s, side, walls[2 * s + std::size_t(side)]);
          walls_ok[2 * s + std::size_t(side)] = !walls[2 * s + std::size_t(side)].empty();
        } catch(const Sweep_failure&) {}
      }
    auto frames_covers = [&](const std::vector<std::vector<Mesh_node_index>>& loops, const SPoint_2& p) {
      bool in = false;
      for(const auto& L : loops)
        for(std::size_t i = 0, j = L.size() - 1; i < L.size(); j = i++) {
          const SPoint_2 a = project(L[i]), b = project(L[j]);
          if((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) in = !in;
        }
      return in;
    };
    std::vector<char> assigned(columns.size(), 0);
    // the map of slab s on one side, once the columns of its walls have their positions
    auto frame = [&](std::size_t f) -> const Layer_frame_map* {
      if(frame_built[f]) return &frames[f];
      if(!walls_ok[f]) { frame_built[f] = 1; return &frames[f]; }  // identity
      Layer_frame_map::Loops loops, uv;
      for(const auto& L : walls[f]) {
        loops.emplace_back();
        uv.emplace_back();
        for(Mesh_node_index n : L) {
          auto it = column_index.find(n);
          if(it == column_index.end()) { walls_ok[f] = 0; frame_built[f] = 1; return &frames[f]; }
          if(!assigned[it->second]) return nullptr;
          loops.back().push_back(project(n));
          uv.back().push_back(column_uv[it->second]);
        }
      }
      try {
        frames[f] = Layer_frame_map(loops, uv, 1e-9 * scale);
      } catch(const std::exception&) {
        frames[f] = Layer_frame_map();
      }
      frame_built[f] = 1;
      return &frames[f];
    };
    // Each column takes its position from the slab its loop is imprinted on: the slab below its
    // lowest node where that node is inside it (SrcToTgt), else the slab above its highest node
    // where that one is inside (TgtToSrc), else the slab below it as an outside point (a cap facing
    // down over the slab). Passes until every column is placed; a cycle is broken at the lowest
    // column by the projection of its lowest node.
    // The frame of the arrangement is the cap layer with the most cap-loop nodes (ties: the lowest):
    // the layer whose imprints are finest is then mapped exactly, and the others, with fewer or
    // larger loops, through the chained maps (where tiny caps, a chamfer's corners, sit on a layer
    // whose walls lean, mapping them into another layer's frame distorts them most).
    // (cap_layer is counted from the bottom cap here.) With LOWEST_LAYER, the placement
    // before the frame choice: every column through the slab below its lowest node first.
    const bool lowest = frame_choice == Arrangement_frame::LOWEST_LAYER;
    std::size_t ref = 0;
    if(frame_choice == Arrangement_frame::FINEST_CAP_LAYER) {
      std::map<std::size_t, std::size_t> nodes_on;
      for(std::size_t c = 0; c < caps.size(); ++c)
        for(const auto& l : cap_loops[c]) nodes_on[std::size_t(cap_layer[c])] += l.size();
      std::size_t best = 0;
      for(const auto& x : nodes_on)
        if(x.second > best) { best = x.second; ref = x.first; }
    } else if(!lowest) {
      ref = std::size_t(frame_layer);
      if(!std::binary_search(iv.transitions.begin(), iv.transitions.end(), ref))
        throw Sweep_failure("the arrangement's frame, layer " + std::to_string(ref) + ", is no cap layer");
    }
    iv.frame_layer = ref;
    std::vector<U> order(columns.size());
    for(U c = 0; c < columns.size(); ++c) order[c] = c;
    auto distance_to_ref = [&](U c) {
      const std::size_t klo = column_low[c], khi = klo + columns[c].size() - 1;
      return klo > ref ? klo - ref : khi < ref ? ref - khi : std::size_t(0);
    };
    if(lowest) std::stable_sort(order.begin(), order.end(), [&](U x, U y) { return column_low[x] < column_low[y]; });
    else std::stable_sort(order.begin(), order.end(), [&](U x, U y) { return distance_to_ref(x) < distance_to_ref(y); });
    std::size_t left = columns.size();
    while(left > 0) {
      bool progress = false;
      for(U c : order) {
        if(assigned[c]) continue;
        const std::size_t klo = column_low[c], khi = klo + columns[c].size() - 1;
        const SPoint_2 plo = project(columns[c].front()), phi = project(columns[c].back());
        const std::size_t sb = slab_of(klo);  // klo is the lower layer of slab sb: the slab below is sb - 1
        const std::size_t sa = slab_of(khi);  // the slab above the highest node
        const bool has_below = klo > 0 && sb > 0 && iv.transitions[sb] == klo;
        const bool has_above = sa < nslabs && iv.transitions[sa] == khi;
        const bool in_below = has_below && walls_ok[2 * (sb - 1) + 1] && frames_covers(walls[2 * (sb - 1) + 1], plo);
        const bool in_above = has_above && walls_ok[2 * sa] && frames_covers(walls[2 * sa], phi);
        const Layer_frame_map* F = nullptr;
        SPoint_2 p = plo;
        if(lowest) {
          if(in_below || (!in_above && has_below)) F = frame(2 * (sb - 1) + 1);
          else if(in_above) { F = frame(2 * sa); p = phi; }
          else { column_uv[c] = plo; assigned[c] = 1; --left; progress = true; continue; }
          if(!F) continue;
          column_uv[c] = (*F)(p);  // the identity gives p
          assigned[c] = 1; --left; progress = true; continue;
        }
        if(klo <= ref && ref <= khi) { column_uv[c] = project(columns[c][ref - klo]); assigned[c] = 1; --left; progress = true; continue; }
        const bool down = khi < ref;  // below the frame's layer: TgtToSrc first
        if(!down && (in_below || (!in_above && has_below))) F = frame(2 * (sb - 1) + 1);
        else if(!down && in_above) { F = frame(2 * sa); p = phi; }
        else if(down && (in_above || (!in_below && has_above))) { F = frame(2 * sa); p = phi; }
        else if(down && in_below) F = frame(2 * (sb - 1) + 1);
        else { column_uv[c] = down ? phi : plo; assigned[c] = 1; --left; progress = true; continue; }
        if(!F) continue;
        column_uv[c] = (*F)(p);  // the identity gives p
        assigned[c] = 1;
        --left;
        progress = true;
      }
      if(!progress)
        for(U c : order)
          if(!assigned[c]) { column_uv[c] = project(columns[c].front()); assigned[c] = 1; --left; break; }
    }
    for(std::size_t f = 0; f < frames.size(); ++f) frame(f);  // for the caps meshed before
  }
  double shortest = std::numeric_limits<double>::max();
  for(std::size_t c = 0; c < caps.size(); ++c)
    for(const auto& l : cap_loops[c])
      for(std::size_t i = 0; i < l.size(); ++i) {
        const double d = std::sqrt(CGAL::squared_distance(column_uv[column_index[l[i]]], column_uv[column_index[l[(i + 1) % l.size()]]]));
        if(d > 0) shortest = (std::min)(shortest, d);
      }
  const double snap = shortest < std::numeric_limits<double>::max() ? 1e-3 * shortest : 0.;
  std::vector<U> anode(columns.size());
  std::vector<U> first_column;
  {
    std::vector<U> order(columns.size());
    for(U i = 0; i < order.size(); ++i) order[i] = i;
    std::sort(order.begin(), order.end(), [&](U x, U y) {
      return column_uv[x].x() < column_uv[y].x() || (column_uv[x].x() == column_uv[y].x() && x < y);
    });
    std::vector<U> rep(columns.size(), U(-1));
    for(std::size_t i = 0; i < order.size(); ++i) {
      const U x = order[i];
      for(std::size_t j = i; j-- > 0;) {
        const U y = order[j];
        if(column_uv[x].x() - column_uv[y].x() > snap) break;
        if(std::abs(column_uv[x].y() - column_uv[y].y()) <= snap) { rep[x] = rep[y] != U(-1) ? rep[y] : y; break; }
      }
    }
    Union_find same(columns.size());
    for(U c = 0; c < columns.size(); ++c)
      if(rep[c] != U(-1)) same.unite(c, rep[c]);
    for(const auto& ab : same_columns) {
      auto ia = column_index.find(ab.first), ib = column_index.find(ab.second);
      if(ia == column_index.end() || ib == column_index.end()) continue;
      if(CGAL::squared_distance(column_uv[ia->second], column_uv[ib->second]) <= CGAL::square(0.25 * shortest))
        same.unite(ia->second, ib->second);
    }
    // Two caps' loops that are one curve seen along the sweep (a hub's rim above a disc and its
    // rim below it, the outlines of a bar's two ends, each on walls of their own): with as many
    // nodes each and every node within a quarter of the loops' shortest edge of its partner,
    // walking both the same way or opposite ways, they are one loop of the arrangement (Cai &
    // Tautges 2014, Algorithm 4: the union of coincident patches). Where the linking surfaces
    // lean a little (facets of a curved wall, a bar's tapered end), the slabs' maps place one of
    // them a little off the other, and the two polygons would cross at every edge; loops that
    // close are no two curves the all-quad mesher could mesh between anyway.
    {
      std::vector<std::vector<U>> cl;
      for(std::size_t c = 0; c < caps.size(); ++c)
        for(const auto& l : cap_loops[c]) {
          cl.emplace_back();
          for(Mesh_node_index n : l) cl.back().push_back(column_index[n]);
        }
      auto shortest_edge = [&](const std::vector<U>& L) {
        double e = std::numeric_limits<double>::max();
        for(std::size_t k = 0; k < L.size(); ++k) e = (std::min)(e, CGAL::squared_distance(column_uv[L[k]], column_uv[L[(k + 1) % L.size()]]));
        return std::sqrt(e);
      };
      for(std::size_t a = 0; a < cl.size(); ++a)
        for(std::size_t b = a + 1; b < cl.size(); ++b) {
          const std::size_t n = cl[a].size();
          if(n < 3 || cl[b].size() != n) continue;
          const double tol = 0.25 * (std::min)(shortest_edge(cl[a]), shortest_edge(cl[b]));
          if(!(tol > 0)) continue;
          std::size_t j0 = 0;
          for(std::size_t j = 1; j < n; ++j)
            if(CGAL::squared_distance(column_uv[cl[a][0]], column_uv[cl[b][j]]) < CGAL::squared_distance(column_uv[cl[a][0]], column_uv[cl[b][j0]]))
              j0 = j;
          for(int dir : {1, -1}) {
            auto partner = [&](std::size_t k) { return cl[b][dir > 0 ? (j0 + k) % n : (j0 + n - k) % n]; };
            bool all = true;
            for(std::size_t k = 0; k < n && all; ++k) all = CGAL::squared_distance(column_uv[cl[a][k]], column_uv[partner(k)]) <= tol * tol;
            if(!all) continue;
            for(std::size_t k = 0; k < n; ++k) same.unite(cl[a][k], partner(k));
            break;
          }
        }
    }
    std::vector<U> id_of(columns.size(), U(-1));
    for(U c = 0; c < columns.size(); ++c) {
      const U r = U(same.find(c));
      if(id_of[r] == U(-1)) {
        id_of[r] = U(first_column.size());
        first_column.push_back(c);
        iv.uv.push_back(column_uv[c]);
      }
      anode[c] = id_of[r];
    }
  }
  std::unordered_map<Mesh_node_index, U> column_of;  // mesh node -> arrangement node
  for(const auto& p : column_index) column_of[p.first] = anode[p.second];
  iv.number_of_columns = iv.uv.size();

  // 2-3. the arrangement: columns and cap edges in a constrained Delaunay triangulation
  typedef CGAL::Triangulation_vertex_base_with_info_2<U, SK> Vbi;
  typedef CGAL::Constrained_triangulation_face_base_2<SK> Fb;
  typedef CGAL::Triangulation_data_structure_2<Vbi, Fb> Tds;
  typedef CGAL::Constrained_Delaunay_triangulation_2<SK, Tds, CGAL::Exact_predicates_tag> CDT;
  CDT cdt;
  const std::size_t nnodes = iv.uv.size();
  std::vector<CDT::Vertex_handle> vh(nnodes);
  for(U a = 0; a < nnodes; ++a) {
    vh[a] = cdt.insert(iv.uv[a]);
    if(cdt.number_of_vertices() != std::size_t(a) + 1)
      throw Sweep_failure("two columns project onto one point of the plane across the sweep (mesh nodes " +
                          std::to_string(columns[first_column[a]][0]) + " and " +
                          std::to_string(columns[first_column[vh[a]->info()]][0]) +
                          "): a cap is not flat across the sweep (caps meeting at an angle, or a tilted cap)");
    vh[a]->info() = a;
  }
  for(std::size_t c = 0; c < caps.size(); ++c)
    for(const auto& l : cap_loops[c])
      for(std::size_t i = 0; i < l.size(); ++i) cdt.insert_constraint(vh[column_of[l[i]]], vh[column_of[l[(i + 1) % l.size()]]]);
  if(cdt.number_of_vertices() != nnodes) {
    // how far the columns move across the sweep: far for tapered linking surfaces
    double drift = 0;
    for(const auto& col : columns)
      for(Mesh_node_index m : col) {
        const Vector_3 p = mesh.nodes[m] - mesh.nodes[col[0]];
        drift = (std::max)(drift, std::sqrt(CGAL::square(p * iv.e1) + CGAL::square(p * iv.e2)));
      }
    std::string why = "the projections of the caps' loops cross each other (" + std::to_string(cdt.number_of_vertices() - nnodes) +
                      " crossing points): ";
    if(drift > 0.25 * shortest)
      why += "the linking surfaces are not parallel to the sweep (the columns move up to " + std::to_string(drift) +
             " across it): a tapered wall's imprint crosses another wall's only at the columns put where its loop nearer "
             "that wall crosses the other's outline, the other's carried up by the map of the cross-sections between the "
             "two (internal::multisweep_wall_crossings(): straight, affine or harmonic; no map where a linking surface "
             "between them ends there or is neither along the sweep nor a wall with two flat loops), and there only "
             "where the slab maps meet the crossing within a quarter of the arrangement's shortest edge; other "
             "crossings of tapered or turning layers are not supported";
    else
      why += "imprints cross away from the columns that the interval assignment puts where the outlines of two walls "
             "along the sweep cross (internal::multisweep_wall_crossings(): periodic linking surfaces, or mapped ones whose "
             "sides across the sweep are one curve each, on disjoint levels; none is put within a sixteenth of an interval "
             "of a wall's vertex or of another crossing); other crossings need new curve nodes, not supported";
    throw Sweep_failure(why);
  }
  // regions: triangles connected without crossing a constraint
  std::map<CDT::Face_handle, int> region;
  int nregions = 0;
  for(auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) {
    CDT::Face_handle start = f;
    if(region.count(start)) continue;
    const int id = nregions++;
    std::vector<CDT::Face_handle> stack(1, start);
    region[start] = id;
    while(!stack.empty()) {
      CDT::Face_handle h = stack.back();
      stack.pop_back();
      for(int i = 0; i < 3; ++i)
        if(!cdt.is_constrained(CDT::Edge(h, i)) && region.emplace(h->neighbor(i), id).second) stack.push_back(h->neighbor(i));
    }
  }
  // regions that contain an infinite face are outside
  std::vector<char> outside(std::size_t(nregions), 0);
  for(auto& p : region)
    if(cdt.is_infinite(p.first)) outside[std::size_t(p.second)] = 1;
  // faces: loops of constrained half-edges, region on the left
  std::vector<int> face_of_region(std::size_t(nregions), -1);
  std::vector<std::map<U, U>> nexts;
  std::vector<SPoint_2> sample;
  for(auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    const int rg = region.at(f);
    if(outside[std::size_t(rg)]) continue;
    if(face_of_region[std::size_t(rg)] < 0) {
      face_of_region[std::size_t(rg)] = int(nexts.size());
      nexts.emplace_back();
      sample.push_back(CGAL::centroid(f->vertex(0)->point(), f->vertex(1)->point(), f->vertex(2)->point()));
    }
    auto& nx = nexts[std::size_t(face_of_region[std::size_t(rg)])];
    for(int i = 0; i < 3; ++i)
      if(cdt.is_constrained(CDT::Edge(f, i))) {
        const U a = f->vertex(cdt.ccw(i))->info(), b = f->vertex(cdt.cw(i))->info();
        if(region.at(f->neighbor(i)) == rg)
          throw Sweep_failure("a cap curve ends inside a face of the arrangement (at column of mesh node " +
                              std::to_string(columns[first_column[a]][0]) + ")");
        if(!nx.emplace(a, b).second)
          throw Sweep_failure("loops of the caps touch at the column of mesh node " + std::to_string(columns[first_column[a]][0]) +
                              " (in the plane across the sweep)");
      }
  }
  const std::size_t nf = nexts.size();
  iv.face_loops.resize(nf);
  for(std::size_t f = 0; f < nf; ++f) {
    auto nx = nexts[f];
    while(!nx.empty()) {
      std::vector<U> loop;
      U v = nx.begin()->first;
      for(auto it = nx.find(v); it != nx.end(); it = nx.find(v)) {
        loop.push_back(v);
        v = it->second;
        nx.erase(it);
      }
      iv.face_loops[f].push_back(loop);
    }
  }

  // 4. occupancy: the caps over each face, alternating up-facing (material above) and down-facing
  const std::size_t K = iv.layers;
  iv.occupied.assign(nf, std::vector<char>(K, 0));
  auto inside_cap = [&](std::size_t c, const SPoint_2& p) {
    bool in = false;
    for(const auto& l : cap_loops[c])
      for(std::size_t i = 0, j = l.size() - 1; i < l.size(); j = i++) {
        const SPoint_2 &a = iv.uv[column_of[l[i]]], &b = iv.uv[column_of[l[j]]];
        if((a.y() > p.y()) != (b.y() > p.y()) && p.x() < (b.x() - a.x()) * (p.y() - a.y()) / (b.y() - a.y()) + a.x()) in = !in;
      }
    return in;
  };
  std::vector<std::vector<std::size_t>> cap_faces(caps.size());
  std::vector<int> cap_faces_up(caps.size(), 0);
  for(std::size_t c = 0; c < caps.size(); ++c) {
    const double dir = (mean_normal(brep, caps[c]) * double(orientation(caps[c]))) * iv.up;
    cap_faces_up[c] = dir > 0 ? 1 : -1;  // +1: outward normal up, the material below
    std::string why;
    if(!is_height_field(brep, caps[c], double(cap_faces_up[c] * orientation(caps[c])) * iv.up, why))
      throw Sweep_failure(name(caps[c]) + " " + why);
  }
  for(std::size_t f = 0; f < nf; ++f) {
    std::vector<std::pair<std::size_t, std::size_t>> ev;  // (layer, cap)
    for(std::size_t c = 0; c < caps.size(); ++c)
      if(inside_cap(c, sample[f])) {
        ev.emplace_back(std::size_t(cap_layer[c]), c);
        cap_faces[c].push_back(f);
      }
    std::sort(ev.begin(), ev.end());
    for(std::size_t e = 0; e < ev.size(); e += 2) {
      const std::size_t c0 = ev[e].second;
      if(e + 1 >= ev.size() || cap_faces_up[c0] != -1 || cap_faces_up[ev[e + 1].second] != 1 || ev[e + 1].first <= ev[e].first) {
        std::string list;
        for(const auto& x : ev) list += (list.empty() ? "" : ", ") + name(caps[x.second]) + " at layer " + std::to_string(x.first);
        throw Sweep_failure("face " + std::to_string(f) + " of the arrangement is not between caps facing each other (" + list + ")",
                            int(ev[e].first));
      }
      Imprint_piece p;
      p.face = f;
      p.first_layer = ev[e].first;
      p.last_layer = ev[e + 1].first;
      p.bottom = brep.surfaces[caps[c0]].id;
      p.top = brep.surfaces[caps[ev[e + 1].second]].id;
      for(std::size_t k = p.first_layer; k < p.last_layer; ++k) iv.occupied[f][k] = 1;
      iv.pieces.push_back(p);
    }
  }
  for(std::size_t c = 0; c < caps.size(); ++c) {
    if(cap_faces[c].empty()) throw Sweep_failure(name(caps[c]) + " covers no face of the arrangement");
    if(cap_faces[c].size() > 1) iv.imprinted_surfaces.push_back(brep.surfaces[caps[c]].id);
  }
  std::sort(iv.imprinted_surfaces.begin(), iv.imprinted_surfaces.end());
  // node table: the columns
  iv.node_at.assign(nnodes * (K + 1), NONE);
  for(std::size_t c = 0; c < columns.size(); ++c)
    for(std::size_t j = 0; j < columns[c].size(); ++j) {
      Mesh_node_index& slot = iv.node(anode[c], column_low[c] + j);
      if(slot != NONE)
        throw Sweep_failure("two columns meet at one point of layer " + std::to_string(column_low[c] + j) + " (mesh nodes " +
                            std::to_string(slot) + " and " + std::to_string(columns[c][j]) + ")", int(column_low[c] + j));
      slot = columns[c][j];
    }
  // where two neighbouring faces differ, the edge between them is a linking surface
  {
    const Loop_edge_faces half = loop_edge_faces(iv);
    for(const auto& h : half) {
      auto tw = half.find(std::make_pair(h.first.second, h.first.first));
      for(std::size_t k = 0; k < K; ++k) {
        const bool a = iv.occupied[h.second][k] != 0, b = tw != half.end() && iv.occupied[tw->second][k] != 0;
        if(a == b) continue;
        const U p = h.first.first, q = h.first.second;
        const Mesh_node_index p0 = iv.node(p, k), p1 = iv.node(p, k + 1), q0 = iv.node(q, k), q1 = iv.node(q, k + 1);
        bool wall = p0 != NONE && p1 != NONE && q0 != NONE && q1 != NONE;
        if(wall) {
          auto it = ledges.find(edge_key(p0, q0));
          wall = false;
          if(it != ledges.end())
            for(int j = 0; j < it->second.count; ++j) {
              const auto& Q = lquads[it->second.q[j]];
              wall = wall || (std::count(Q.begin(), Q.end(), p1) && std::count(Q.begin(), Q.end(), q1));
            }
        }
        if(!wall)
          throw Sweep_failure("the pieces are open between layers " + std::to_string(k) + " and " + std::to_string(k + 1) +
                              " along the column of mesh node " + std::to_string(columns[first_column[p]][0]) +
                              ": no linking surface bounds the material there", int(k));
      }
    }
  }

  const auto imprinted = std::chrono::steady_clock::now();
  // 5. meshes of the faces with material: a cap meshed before keeps its mesh when it covers one face
  std::vector<int> face_done(nf, 0);
  std::vector<std::pair<U, Mesh_node_index>> premeshed;  // (arrangement node, mesh node at its cap's layer)
  std::vector<std::size_t> premeshed_layer;
  for(std::size_t c = 0; c < caps.size(); ++c) {
    const Index s = caps[c];
    if(surface_quads[s].empty()) continue;
    if(cap_faces[c].size() != 1)
      throw Sweep_failure(name(s) + " was meshed before without the imprints of this volume (" + std::to_string(cap_faces[c].size()) +
                          " faces)");
    const std::size_t f = cap_faces[c][0];
    if(face_done[f]) continue;
    face_done[f] = 1;
    std::unordered_map<Mesh_node_index, U> local;
    for(const auto& Q : surface_quads[s]) {
      std::array<U, 4> a;
      for(int j = 0; j < 4; ++j) {
        const Mesh_node_index n = Q[j];
        auto col = column_of.find(n);
        if(col != column_of.end()) { a[j] = col->second; continue; }
        auto it = local.find(n);
        if(it == local.end()) {
          it = local.emplace(n, U(iv.uv.size())).first;
          // the cap's own slab: below it for a cap facing up, above it for one facing down
          const std::size_t t = std::size_t(cap_layer[c]);
          const std::size_t j = std::size_t(std::lower_bound(iv.transitions.begin(), iv.transitions.end(), t) - iv.transitions.begin());
          const std::size_t f = cap_faces_up[c] > 0 ? (j > 0 ? 2 * (j - 1) + 1 : std::size_t(-1)) : (j < nslabs ? 2 * j : std::size_t(-1));
          iv.uv.push_back(f < frames.size() && frame_built[f] ? frames[f](project(n)) : project(n));
          premeshed.emplace_back(it->second, n);
          premeshed_layer.push_back(std::size_t(cap_layer[c]));
        }
        a[j] = it->second;
      }
      const bool faces_up = (mean_normal(brep, s) * iv.up) > 0;
      if(!faces_up) std::swap(a[1], a[3]);
      iv.quads.push_back(a);
      iv.quad_face.push_back(U(f));
    }
  }
  // the faces are paved independently (on several threads), then taken in their order
  struct Face_paving
  {
    std::size_t face;
    Chart_quad_mesh cq;
    std::vector<U> global;
    std::vector<std::vector<std::size_t>> loops;
    std::string why;
    bool done = false, adapted = false;
    std::exception_ptr error;
  };
  std::vector<Face_paving> pavings;
  for(std::size_t f = 0; f < nf; ++f) {
    bool any = false;
    for(char o : iv.occupied[f]) any = any || o;
    if(!any || face_done[f]) continue;
    pavings.emplace_back();
    Face_paving& fp = pavings.back();
    fp.face = f;
    for(const auto& L : iv.face_loops[f]) {
      fp.loops.emplace_back();
      for(U a : L) {
        fp.loops.back().push_back(fp.cq.uv.size());
        fp.cq.uv.push_back(iv.uv[a]);
        fp.cq.fixed.push_back(1);
        fp.global.push_back(a);
      }
    }
  }
  {
    // the largest faces first, so that the threads finish together
    std::vector<std::size_t> by_size(pavings.size());
    for(std::size_t k = 0; k < by_size.size(); ++k) by_size[k] = k;
    std::stable_sort(by_size.begin(), by_size.end(),
                     [&](std::size_t x, std::size_t y) { return pavings[x].cq.uv.size() > pavings[y].cq.uv.size(); });
    const unsigned threads = internal::threads_or_all_cores(paving.number_of_threads);
    parallel_for(by_size.size(), threads, [&](std::size_t k) {
      Face_paving& fp = pavings[by_size[k]];
      try {
        fp.done = pave_chart(fp.cq, fp.loops, 1., paving, fp.why, &fp.adapted);
      } catch(...) { fp.error = std::current_exception(); }
    });
  }
  for(Face_paving& fp : pavings) {
    const std::size_t f = fp.face;
    iv.adapted_paving = iv.adapted_paving || fp.adapted;
    if(fp.error) std::rethrow_exception(fp.error);
    Chart_quad_mesh& cq = fp.cq;
    std::vector<U>& global = fp.global;
    if(!fp.done)
      throw Sweep_failure("face " + std::to_string(f) + " of the arrangement (between " + std::to_string(fp.loops.size()) +
                          " imprinted loops): " + fp.why);
    const double worst = min_chart_quality(cq);
    if(!(worst > 0))
      throw Sweep_failure("the all-quad mesh of face " + std::to_string(f) + " of the arrangement folds (scaled Jacobian " +
                          std::to_string(worst) + "; its boundary is too uneven for the mesher: try a smaller --size)");
    for(std::size_t k = global.size(); k < cq.uv.size(); ++k) {
      global.push_back(U(iv.uv.size()));
      iv.uv.push_back(cq.uv[k]);
    }
    for(const auto& q : cq.quads) {
      iv.quads.push_back({{global[q[0]], global[q[1]], global[q[2]], global[q[3]]}});
      iv.quad_face.push_back(U(f));
    }
  }
  for(auto& p : iv.pieces)
    for(std::size_t q = 0; q < iv.quads.size(); ++q) p.quads += iv.quad_face[q] == p.face;
  {
    std::vector<Mesh_node_index> table(iv.uv.size() * (K + 1), NONE);
    for(std::size_t a = 0; a < nnodes; ++a)
      for(std::size_t k = 0; k <= K; ++k) table[a * (K + 1) + k] = iv.node_at[a * (K + 1) + k];
    iv.node_at.swap(table);
  }
  for(std::size_t i = 0; i < premeshed.size(); ++i) iv.node(premeshed[i].first, premeshed_layer[i]) = premeshed[i].second;

  // the caps' meshes: on each cap layer, the parts with material on one side only are the caps
  // facing that way; their nodes are placed by the harmonic cage of the part's own loops there
  std::vector<std::pair<std::size_t, SPoint_3>> new_nodes;  // (table slot, position)
  std::vector<int> new_owner;
  std::vector<std::unique_ptr<Cap_along_sweep>> geo(caps.size());
  std::unordered_map<U, std::vector<std::size_t>> node_faces;  // the faces of the arrangement around every node
  for(std::size_t q = 0; q < iv.quads.size(); ++q)
    for(U a : iv.quads[q]) {
      auto& fs = node_faces[a];
      if(std::find(fs.begin(), fs.end(), std::size_t(iv.quad_face[q])) == fs.end()) fs.push_back(std::size_t(iv.quad_face[q]));
    }
  // The parts are independent: their cages are solved on several threads (the largest first),
  // then taken in their order.
  struct Cap_part
  {
    std::size_t t;
    int side;
    Slab_component comp;
    std::vector<std::vector<SPoint_3>> pos;
    std::exception_ptr error;
  };
  std::vector<Cap_part> parts;
  for(std::size_t t : iv.transitions)
    for(int side : {1, -1})
      for(Slab_component& comp : transition_components(iv, t, side)) {
        // Several caps side by side on a layer (a flat top and a chamfer) are one part: each
        // node is placed along the sweep onto the cap over its own face.
        if(std::none_of(comp.movable.begin(), comp.movable.end(), [&](U a) { return iv.node(a, t) == NONE; })) continue;
        parts.push_back(Cap_part{t, side, std::move(comp), {}, nullptr});
      }
  {
    std::vector<std::size_t> by_size(parts.size());
    for(std::size_t k = 0; k < by_size.size(); ++k) by_size[k] = k;
    std::stable_sort(by_size.begin(), by_size.end(),
                     [&](std::size_t x, std::size_t y) { return parts[x].comp.movable.size() > parts[y].comp.movable.size(); });
    parallel_for(by_size.size(), internal::threads_or_all_cores(paving.number_of_threads), [&](std::size_t k) {
      Cap_part& cp = parts[by_size[k]];
      try {
        cp.pos = morph_slab_component(iv, cp.comp, mesh, std::vector<std::size_t>(1, cp.t));
        smooth_cap_part(iv, cp.comp, cp.t, mesh, paving.smoothing_iterations, cp.pos[0]);
      } catch(...) { cp.error = std::current_exception(); }
    });
  }
  for(const Cap_part& cp : parts) {
    if(cp.error) std::rethrow_exception(cp.error);
    const std::size_t t = cp.t;
    const Slab_component& comp = cp.comp;
    auto cap_over = [&](std::size_t f) {
      for(std::size_t c = 0; c < caps.size(); ++c)
        if(std::size_t(cap_layer[c]) == t && cap_faces_up[c] == -cp.side && std::count(cap_faces[c].begin(), cap_faces[c].end(), f))
          return c;
      throw Sweep_failure("internal: no cap over face " + std::to_string(f) + " on layer " + std::to_string(t));
    };
    for(std::size_t j = 0; j < comp.movable.size(); ++j)
      if(iv.node(comp.movable[j], t) == NONE) {
        std::size_t f = comp.faces[0];
        for(std::size_t g : node_faces[comp.movable[j]])
          if(std::binary_search(comp.faces.begin(), comp.faces.end(), g)) { f = g; break; }
        const std::size_t c = cap_over(f);
        if(!geo[c]) geo[c].reset(new Cap_along_sweep(brep, caps[c], iv.up));
        new_nodes.emplace_back(comp.movable[j] * (K + 1) + t, (*geo[c])(cp.pos[0][j]));
        new_owner.push_back(brep.surfaces[caps[c]].id);
      }
  }
  // join: new nodes, then the caps' quads (oriented like the caps' triangles)
  for(std::size_t i = 0; i < new_nodes.size(); ++i)
    iv.node_at[new_nodes[i].first] = mesh.add_node(new_nodes[i].second, Mesh_node_owner{2, new_owner[i]});
  for(std::size_t c = 0; c < caps.size(); ++c) {
    const Index s = caps[c];
    if(!surface_quads[s].empty()) continue;
    const std::size_t t = std::size_t(cap_layer[c]);
    const bool faces_up = (mean_normal(brep, s) * iv.up) > 0;
    for(std::size_t q = 0; q < iv.quads.size(); ++q)
      if(std::count(cap_faces[c].begin(), cap_faces[c].end(), std::size_t(iv.quad_face[q]))) {
        Sweep_mesh::Quad Q;
        for(int j = 0; j < 4; ++j) Q[std::size_t(j)] = iv.node(iv.quads[q][std::size_t(j)], t);
        if(!faces_up) std::swap(Q[1], Q[3]);
        surface_quads[s].push_back(Q);
      }
  }
  if(timings) {
    const auto end = std::chrono::steady_clock::now();
    timings->imprinting = std::chrono::duration<double>(imprinted - start).count();
    timings->cap_meshes = std::chrono::duration<double>(end - imprinted).count();
  }
  return iv;
}

} // namespace internal
} // namespace Sweep
} // namespace CGAL

#endif
