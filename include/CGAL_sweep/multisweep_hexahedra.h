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
/// pseudo-normal projection of eqs. 3-5). On a cap layer the slab on the material side places them
/// (the caps' nodes are placed when the caps are meshed); a node between two slabs is placed by
/// the slab above. Every hexahedron is checked (all eight corner Jacobians > 0, scaled Jacobian above
/// the quality threshold); a volume with one that is not is reported with the layer, and gets no
/// hexahedra.

#include <CGAL_sweep/imprint_multisweep.h>
#include <CGAL_sweep/sweep_hexahedra.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Sweep {

namespace internal {

inline Volume_hexahedra sweep_imprinted_volume(const Imprinted_volume& iv, Sweep_mesh& mesh, double threshold)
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
    for(std::size_t s = 0; s + 1 < iv.transitions.size(); ++s) {
      const std::size_t t0 = iv.transitions[s], t1 = iv.transitions[s + 1];
      // nodes at t1 used by the slab above are placed there
      std::vector<char> above(iv.uv.size(), 0);
      if(t1 < K)
        for(std::size_t q = 0; q < iv.quads.size(); ++q)
          if(iv.occupied[iv.quad_face[q]][t1])
            for(U a : iv.quads[q]) above[a] = 1;
      for(const Slab_component& c : slab_components(iv, s)) {
        if(c.movable.empty()) continue;
        std::vector<std::size_t> ks;
        for(std::size_t k = t0; k <= t1; ++k) ks.push_back(k);
        const std::vector<std::vector<SPoint_3>> pos = morph_slab_component(iv, c, mesh, ks);
        for(std::size_t i = 0; i < ks.size(); ++i)
          for(std::size_t j = 0; j < c.movable.size(); ++j) {
            const U a = c.movable[j];
            if(slot(a, ks[i]) != NONE || (ks[i] == t1 && above[a])) continue;
            slot(a, ks[i]) = base + Mesh_node_index(extra.size());
            extra.push_back(pos[i][j]);
          }
      }
    }
  } catch(const std::exception& e) {
    r.status = Hex_status::PLACEMENT_FAILED;
    r.reason = std::string("interior nodes not placed: ") + e.what();
    return r;
  }
  auto point = [&](Mesh_node_index n) -> const SPoint_3& { return n < base ? mesh.nodes[n] : extra[n - base]; };
  std::vector<Sweep_mesh::Hexahedron> hexes;
  std::size_t inverted = 0, low = 0;
  for(std::size_t k = 0; k < K; ++k)
    for(std::size_t q = 0; q < iv.quads.size(); ++q) {
      if(!iv.occupied[iv.quad_face[q]][k]) continue;
      Sweep_mesh::Hexahedron h;
      std::array<SPoint_3, 8> x;
      for(std::size_t i = 0; i < 4; ++i) {
        h[i] = slot(iv.quads[q][i], k);
        h[i + 4] = slot(iv.quads[q][i], k + 1);
        if(h[i] == NONE || h[i + 4] == NONE) {
          r.status = Hex_status::PLACEMENT_FAILED;
          r.reason = "a node of layer " + std::to_string(h[i] == NONE ? k : k + 1) + " was not placed";
          r.layer = int(k);
          return r;
        }
        x[i] = point(h[i]);
        x[i + 4] = point(h[i + 4]);
      }
      double det, sj;
      hex_jacobians(x, det, sj);
      r.quality.add(sj);
      const bool inv = !(det > 0);
      if((inv || !(sj > threshold)) && r.layer < 0) r.layer = int(k);
      inverted += inv;
      low += !inv && !(sj > threshold);
      hexes.push_back(h);
    }
  r.inverted_before_repair = inverted + low;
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
