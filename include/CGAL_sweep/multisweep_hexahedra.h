// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_MULTISWEEP_HEXAHEDRA_H
#define CGAL_SWEEP_MULTISWEEP_HEXAHEDRA_H

/// \file multisweep_hexahedra.h
/// The hexahedra of many-to-one and many-to-many volumes from their imprinted partition
/// (imprint_multisweep.h): every piece is a one-to-one sweep of its face of the arrangement between
/// its bottom and top caps (Cai & Tautges 2014, Algorithm 1, lines 9-11: the matched source and
/// target sub-surfaces are swept one to one). The pieces of a volume share their nodes where they
/// touch, so the volume gets one conformal hex mesh.
///
/// Per slab (the layers between two successive cap layers), the nodes inside the cross-section
/// are placed by harmonic coordinates on the cage of the slab's boundary loops in the plane of the
/// arrangement, morphed with the loops of each layer (Cai & Tautges 2014, §3.3, eqs. 6-7, after the
/// pseudo-normal projection of eqs. 3-5). On a cap layer, the part of the cross-section with
/// material on both sides is bounded by curves of the model on that layer (the caps' loops and the
/// linking surfaces' rows) and is placed by its own cage the same way; the caps' nodes were placed
/// so when the caps were meshed. Every hexahedron is checked (all eight corner Jacobians > 0, scaled Jacobian above
/// the quality threshold); the nodes placed by the sweep around the poor ones (scaled Jacobian at or
/// below 0.2 or the threshold) are untangled locally, and a volume that still has an inverted
/// hexahedron (or one at or below the threshold) is reported with the layer, and gets no hexahedra.

#include <CGAL_sweep/imprint_multisweep.h>
#include <CGAL_sweep/sweep_hexahedra.h>

#include <exception>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep {

namespace internal {

/// Local untangling of the nodes the sweep placed (Knupp 2001, "Hexahedral and tetrahedral mesh
/// untangling", node by node): each movable node of a hexahedron at or below `below`, and a ring of
/// movable nodes around it, is moved by a pattern search that maximises the smallest scaled Jacobian
/// of its hexahedra. Nodes `n >= base` are movable (positions in `extra`). Returns the moves made.
inline std::size_t untangle_placed_nodes(const std::vector<Sweep_mesh::Hexahedron>& hexes, const Sweep_mesh& mesh,
                                         Mesh_node_index base, std::vector<SPoint_3>& extra, double below, int rounds = 6)
{
  auto point = [&](Mesh_node_index n) -> const SPoint_3& { return n < base ? mesh.nodes[n] : extra[n - base]; };
  auto quality = [&](std::size_t h) {
    std::array<SPoint_3, 8> x;
    for(std::size_t i = 0; i < 8; ++i) x[i] = point(hexes[h][i]);
    return hex_scaled_jacobian(x);
  };
  std::vector<std::vector<std::uint32_t>> around(extra.size());
  for(std::uint32_t h = 0; h < hexes.size(); ++h)
    for(Mesh_node_index n : hexes[h])
      if(n >= base) around[n - base].push_back(h);
  // the worst hexahedron around node j; with `bound`, as soon as one is at or below it (the pattern
  // search only asks whether a move beats its best)
  auto local = [&](std::size_t j, double bound = -3) {
    double w = 1;
    for(std::uint32_t h : around[j]) {
      w = (std::min)(w, quality(h));
      if(w <= bound) return w;
    }
    return w;
  };
  std::size_t moves = 0;
  std::size_t last_bad = std::size_t(-1);
  for(int r = 0; r < rounds; ++r) {
    std::vector<char> mark(extra.size(), 0);
    std::vector<std::size_t> nodes;
    std::size_t bad = 0;
    for(std::size_t h = 0; h < hexes.size(); ++h)
      if(!(quality(h) > below)) {
        ++bad;
        for(Mesh_node_index n : hexes[h])
          if(n >= base && !mark[n - base]) { mark[n - base] = 1; nodes.push_back(n - base); }
      }
    if(bad == 0 || bad >= last_bad) break;
    last_bad = bad;
    for(int ring = 0; ring < 1 + r / 2; ++ring) {
      const std::size_t m = nodes.size();
      for(std::size_t i = 0; i < m; ++i)
        for(std::uint32_t h : around[nodes[i]])
          for(Mesh_node_index n : hexes[h])
            if(n >= base && !mark[n - base]) { mark[n - base] = 1; nodes.push_back(n - base); }
    }
    std::sort(nodes.begin(), nodes.end());
    for(int pass = 0; pass < 3; ++pass)
      for(std::size_t j : nodes) {
        double len = 0;
        std::size_t cnt = 0;
        for(std::uint32_t h : around[j])
          for(Mesh_node_index n : hexes[h]) {
            len += std::sqrt(CGAL::squared_distance(point(n), extra[j]));
            ++cnt;
          }
        len = cnt ? len / double(cnt) : 0;
        double best = local(j);
        for(double d = 0.25 * len; d > 0.01 * len; d /= 2) {
          bool improved = true;
          while(improved) {
            improved = false;
            const SPoint_3 c = extra[j];
            static const double dir[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
            for(const auto& dd : dir) {
              extra[j] = SPoint_3(c.x() + d * dd[0], c.y() + d * dd[1], c.z() + d * dd[2]);
              const double q = local(j, best + 1e-6);
              if(q > best + 1e-6) { best = q; improved = true; ++moves; break; }
              extra[j] = c;
            }
          }
        }
      }
  }
  return moves;
}

/// The hexahedra of one imprinted volume; with `commit` false, the verdict only (`mesh` is left as
/// it is).
inline Volume_hexahedra sweep_imprinted_volume(const Imprinted_volume& iv, Sweep_mesh& mesh, double threshold, bool commit = true)
{
  typedef std::uint32_t U;
  const Mesh_node_index NONE = Imprinted_volume::invalid;
  Volume_hexahedra r;
  r.volume = iv.volume;
  r.layers = iv.layers;
  r.pieces = iv.pieces.size();
  r.imprinted_surfaces = iv.imprinted_surfaces;
  const std::size_t K = iv.layers;
  std::vector<Mesh_node_index> table = iv.node_at;
  auto slot = [&](std::size_t a, std::size_t k) -> Mesh_node_index& { return table[a * (K + 1) + k]; };
  const Mesh_node_index base = Mesh_node_index(mesh.nodes.size());
  std::vector<SPoint_3> extra;
  try {
    Slab_map_cache maps;
    auto place = [&](const Slab_component& c, const std::vector<std::size_t>& ks) {
      if(c.movable.empty() || ks.empty()) return;
      const std::vector<std::vector<SPoint_3>> pos = morph_slab_component(iv, c, mesh, ks, &maps);
      for(std::size_t i = 0; i < ks.size(); ++i)
        for(std::size_t j = 0; j < c.movable.size(); ++j) {
          const U a = c.movable[j];
          if(slot(a, ks[i]) != NONE) continue;
          slot(a, ks[i]) = base + Mesh_node_index(extra.size());
          extra.push_back(pos[i][j]);
        }
    };
    // inside the slabs
    for(std::size_t s = 0; s + 1 < iv.transitions.size(); ++s) {
      std::vector<std::size_t> ks;
      for(std::size_t k = iv.transitions[s] + 1; k < iv.transitions[s + 1]; ++k) ks.push_back(k);
      for(const Slab_component& c : slab_components(iv, s)) place(c, ks);
    }
    // on the cap layers, inside the volume (the caps' own nodes are in the mesh already)
    for(std::size_t t : iv.transitions)
      for(const Slab_component& c : transition_components(iv, t, 0)) place(c, std::vector<std::size_t>(1, t));
  } catch(const std::exception& e) {
    r.status = Hex_status::PLACEMENT_FAILED;
    r.reason = std::string("interior nodes not placed: ") + e.what();
    return r;
  }
  auto point = [&](Mesh_node_index n) -> const SPoint_3& { return n < base ? mesh.nodes[n] : extra[n - base]; };
  std::vector<Sweep_mesh::Hexahedron> hexes;
  std::vector<std::size_t> hex_layer;
  for(std::size_t k = 0; k < K; ++k)
    for(std::size_t q = 0; q < iv.quads.size(); ++q) {
      if(!iv.occupied[iv.quad_face[q]][k]) continue;
      Sweep_mesh::Hexahedron h;
      for(std::size_t i = 0; i < 4; ++i) {
        h[i] = slot(iv.quads[q][i], k);
        h[i + 4] = slot(iv.quads[q][i], k + 1);
        if(h[i] == NONE || h[i + 4] == NONE) {
          r.status = Hex_status::PLACEMENT_FAILED;
          r.reason = "a node of layer " + std::to_string(h[i] == NONE ? k : k + 1) + " was not placed";
          r.layer = int(k);
          return r;
        }
      }
      hexes.push_back(h);
      hex_layer.push_back(k);
    }
  std::size_t inverted = 0, low = 0, poor = 0;
  const double repair_below = (std::max)(threshold, 0.2);
  auto check = [&]() {
    r.quality = Quality_histogram();
    inverted = low = poor = 0;
    r.layer = -1;
    for(std::size_t i = 0; i < hexes.size(); ++i) {
      std::array<SPoint_3, 8> x;
      for(std::size_t c = 0; c < 8; ++c) x[c] = point(hexes[i][c]);
      double det, sj;
      hex_jacobians(x, det, sj);
      r.quality.add(sj);
      const bool inv = !(det > 0);
      if((inv || !(sj > threshold)) && r.layer < 0) r.layer = int(hex_layer[i]);
      inverted += inv;
      low += !inv && !(sj > threshold);
      poor += inv || !(sj > repair_below);
    }
  };
  check();
  r.inverted_before_repair = inverted + low;
  if(poor > 0) {
    const std::vector<SPoint_3> placed = extra;
    const std::size_t before = inverted;
    r.repaired_nodes = untangle_placed_nodes(hexes, mesh, base, extra, repair_below);
    check();
    if(inverted > before || (inverted > 0 && before == 0)) {  // keep the placement when the repair made it worse
      extra = placed;
      r.repaired_nodes = 0;
      check();
    }
  }
  if(inverted > 0) {
    r.status = Hex_status::INVERTED;
    r.reason = std::to_string(inverted) + " hexahedra inverted, the first in layer " + std::to_string(r.layer) + " of " +
               std::to_string(K) + " (" + std::to_string(iv.pieces.size()) + " pieces)";
    return r;
  }
  if(low > 0) {
    r.status = Hex_status::LOW_QUALITY;
    r.reason = std::to_string(low) + " hexahedra with a scaled Jacobian at or below the threshold " + std::to_string(threshold) +
               ", the first in layer " + std::to_string(r.layer);
    return r;
  }
  if(!commit) {
    r.status = Hex_status::MESHED;
    r.hexahedra = hexes.size();
    return r;
  }
  mesh.nodes.insert(mesh.nodes.end(), extra.begin(), extra.end());
  mesh.node_owners.insert(mesh.node_owners.end(), extra.size(), Mesh_node_owner{3, iv.volume});
  auto it = std::lower_bound(mesh.volumes.begin(), mesh.volumes.end(), iv.volume,
                             [](const Sweep_mesh::Volume_block& b, int id) { return b.id < id; });
  if(it == mesh.volumes.end() || it->id != iv.volume) {
    Sweep_mesh::Volume_block b;
    b.id = iv.volume;
    it = mesh.volumes.insert(it, b);
  }
  it->hexahedra.insert(it->hexahedra.end(), hexes.begin(), hexes.end());
  r.status = Hex_status::MESHED;
  r.hexahedra = hexes.size();
  r.interior_nodes = extra.size();
  return r;
}

/// Imprints volume `vi` (imprint_volume()) with the arrangement in the frame of its finest cap
/// layer (`first`) and, where that frame is not the bottom layer and the sweep of the pieces leaves
/// an inverted hexahedron (or cannot place a node), again in the frame of the bottom layer, every
/// column mapped from the slab below it first (the placement before the frame choice). The first
/// of the two whose sweep is valid is kept; where neither is, the first (its hexahedra are then
/// refused, with the reason, by multisweep_hexahedra()). Where the faces' meshes used the adaptive
/// split (`paving.adaptive_split`: a corner quad, or a graded or other retried split), the volume
/// is imprinted with the plain split too and the imprint whose trial sweep has the higher minimum
/// scaled Jacobian is kept (the adaptive one on a tie). \throws Sweep_failure as imprint_volume()
/// (the first frame's reason when both fail). `same_columns` as for imprint_volume().
inline Imprinted_volume imprint_volume_checked(const Faceted_brep& brep, Index vi, const Sweep_scheme& sw, const Curve_meshes& cm,
                                               Sweep_mesh& mesh, std::vector<std::vector<Sweep_mesh::Quad>>& surface_quads,
                                               const Paving_options& paving, Arrangement_frame first = Arrangement_frame::FINEST_CAP_LAYER,
                                               std::size_t first_layer = 0,
                                               const std::vector<std::pair<Mesh_node_index, Mesh_node_index>>& same_columns = {})
{
  std::vector<Index> caps;
  for(int id : sw.sources) caps.push_back(brep.surface_index(id));
  for(int id : sw.targets) caps.push_back(brep.surface_index(id));
  std::vector<char> empty(caps.size());
  for(std::size_t c = 0; c < caps.size(); ++c) empty[c] = surface_quads[caps[c]].empty();
  const std::size_t n0 = mesh.nodes.size();
  // what an imprint added: the new cap nodes (at the end of the mesh) and the caps' quads
  struct Added
  {
    std::vector<SPoint_3> nodes;
    std::vector<Mesh_node_owner> owners;
    std::vector<std::vector<Sweep_mesh::Quad>> quads;
  };
  auto take_back = [&]() {
    Added a;
    a.nodes.assign(mesh.nodes.begin() + std::ptrdiff_t(n0), mesh.nodes.end());
    a.owners.assign(mesh.node_owners.begin() + std::ptrdiff_t(n0), mesh.node_owners.end());
    mesh.nodes.resize(n0);
    mesh.node_owners.resize(n0);
    for(std::size_t c = 0; c < caps.size(); ++c) {
      a.quads.emplace_back();
      if(empty[c]) std::swap(a.quads.back(), surface_quads[caps[c]]);
    }
    return a;
  };
  auto put_back = [&](Added& a) {
    mesh.nodes.insert(mesh.nodes.end(), a.nodes.begin(), a.nodes.end());
    mesh.node_owners.insert(mesh.node_owners.end(), a.owners.begin(), a.owners.end());
    for(std::size_t c = 0; c < caps.size(); ++c)
      if(empty[c]) std::swap(a.quads[c], surface_quads[caps[c]]);
  };
  // Runs `first`, rated by `rate(iv, true)` while its additions are in the mesh; keeps it where
  // the rating is infinite. Otherwise its additions are taken back, `second` is run and kept where
  // the first threw or `rate(iv, false)` rates it higher; else the first is put back. Where both
  // throw, the first's exception is rethrown.
  auto first_or_second = [&](auto&& first, auto&& second, auto&& rate) {
    Imprinted_volume a;
    std::exception_ptr why;
    double qa = 0;
    try {
      a = first();
    } catch(const std::exception&) {
      why = std::current_exception();
    }
    Added kept;
    if(!why) {
      qa = rate(a, true);
      if(qa == std::numeric_limits<double>::infinity()) return a;
      kept = take_back();
    }
    try {
      Imprinted_volume b = second();
      if(why || rate(b, false) > qa) return b;
      take_back();
    } catch(const std::exception&) {
      if(why) std::rethrow_exception(why);
    }
    put_back(kept);
    return a;
  };
  const double keep = std::numeric_limits<double>::infinity();
  // the first frame (kept where it is the bottom layer or its sweep is valid), else the bottom layer's
  auto in_frames = [&](const Paving_options& pv) {
    return first_or_second([&]() { return imprint_volume(brep, vi, sw, cm, mesh, surface_quads, pv, first, first_layer, same_columns); },
                           [&]() {
                             return imprint_volume(brep, vi, sw, cm, mesh, surface_quads, pv, Arrangement_frame::LOWEST_LAYER, 0,
                                                   same_columns);
                           },
                           [&](const Imprinted_volume& iv, bool is_first) {
                             if(is_first && iv.frame_layer == 0) return keep;
                             const Volume_hexahedra h = sweep_imprinted_volume(iv, mesh, 0., false);
                             const bool valid = h.status != Hex_status::INVERTED && h.status != Hex_status::PLACEMENT_FAILED;
                             return valid ? (is_first ? keep : 1.) : 0.;
                           });
  };
  if(!paving.adaptive_split) return in_frames(paving);
  // The faces' meshes of the adaptive split and of the plain one (Paving_options::adaptive_split)
  // are both swept, and the one whose hexahedra are the better kept: the quality of a face's
  // quads in the plane does not tell how its hexahedra fare where the layers move across the
  // sweep (curved or leaning linking surfaces).
  Paving_options plain = paving;
  plain.adaptive_split = false;
  return first_or_second([&]() { return in_frames(paving); }, [&]() { return in_frames(plain); },
                         [&](const Imprinted_volume& iv, bool is_first) {
                           if(is_first && !iv.adapted_paving) return keep;  // the plain split's meshes
                           const Volume_hexahedra h = sweep_imprinted_volume(iv, mesh, 0., false);
                           return h.status == Hex_status::MESHED ? h.min_scaled_jacobian() : -2.;
                         });
}

} // namespace internal

/// Sweeps the pieces of every imprinted volume (`Surface_meshing::imprinted`, from mesh_surfaces())
/// and adds the hexahedra of those that are valid to `mesh`. Each volume's entry of `result`
/// (status `MULTISWEEP` from sweep_hexahedra()) is replaced by its outcome, or appended when it has
/// none; `result`'s totals are updated.
///
/// Named parameters: `quality_threshold` (default 0: every hexahedron valid).
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
void multisweep_hexahedra(const std::vector<Imprinted_volume>& volumes, Sweep_mesh& mesh, Sweep_hexahedra_result& result,
                          const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const double threshold = choose_parameter(get_parameter(np, internal_np::quality_threshold), 0.);
  for(const Imprinted_volume& iv : volumes) {
    Volume_hexahedra v = internal::sweep_imprinted_volume(iv, mesh, threshold);
    if(v.meshed()) {
      result.quality.add(v.quality);
      result.hexahedra += v.hexahedra;
    }
    bool replaced = false;
    for(auto& e : result.volumes)
      if(e.volume == v.volume) { e = v; replaced = true; }
    if(!replaced) result.volumes.push_back(v);
  }
}

} // namespace Sweep
} // namespace CGAL

#endif
