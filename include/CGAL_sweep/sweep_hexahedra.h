// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_SWEEP_HEXAHEDRA_H
#define CGAL_SWEEP_SWEEP_HEXAHEDRA_H

/// \file sweep_hexahedra.h
/// One-to-one sweeping: the hexahedra of every one-to-one sweepable volume from the quad meshes of
/// its surfaces (the source all-quad, the linking surfaces structured, the target the source mesh
/// morphed onto it).
///
/// Per volume (Cai & Tautges 2014, §3 and Algorithm 1, line 8, "OneToOneSwept"):
///  1. layers from topology: layer 0 is the source's boundary; walking the structured linking
///     quads away from the source gives the boundary loops of layer k (the k-th rows), down to the
///     target; the target's interior nodes are matched to the source's by walking both meshes;
///  2. interior nodes of layer k: the source's interior nodes are bound once to the source loops,
///     projected onto the plane of the outer loop's pseudo-area normal (eqs. 3-5), and morphed with
///     layer k's projected loops by harmonic coordinates (eqs. 6-7); the same from the target; the
///     two are blended with the weight of the layer's position between source and target (the mean
///     arc-length fraction of the linking columns, k/n for evenly spaced layers), so that the first
///     layers follow the source and the last ones the target. The cage of a layer may be its loops
///     as they are or filtered: the least-squares affine image of the source loops plus the part
///     of the remaining deviation that is smooth along the loops, which drops the node-scale
///     wobble of the rows of a faceted linking surface (a hole wall triangulated coarser than the
///     mesh); the volume keeps the one whose sample layers have the better worst quad.
///     `Sweep_placement::LEAST_SQUARES` uses the least-squares affine map between the projected
///     loops instead (Shepherd et al. 2000, §3.1.1; Roca, Sarrate & Huerta 2005);
///  3. validity, not hope: every hexahedron is checked (all eight corner Jacobians > 0, the scaled
///     Jacobian above the quality threshold); inverted ones are repaired by untangling the interior
///     nodes of their layer against the neighbour layers, then checked again; a volume that stays
///     inverted is reported with the reason and the layer, and gets no hexahedra in the mesh.
/// Boundary nodes are the surface meshes' nodes (they lie on the input triangulation); the sweep
/// adds interior nodes only (owner dimension 3).
///
/// Assemblies: volumes are swept in the order given (sweep-group order with the overload taking an
/// `Assembly_detection`); a surface shared by two volumes has one mesh, so their hexahedra share
/// its nodes. Volumes are swept on several threads and joined to the mesh in that order: the
/// output does not depend on the number of threads.

#include <CGAL_sweep/Error.h>
#include <CGAL_sweep/Sweep_mesh.h>
#include <CGAL_sweep/Sweep_parameters.h>
#include <CGAL_sweep/detect_assembly.h>
#include <CGAL_sweep/internal/sweep/layer_maps.h>
#include <CGAL_sweep/internal/sweep/sweep_layers.h>
#include <CGAL_sweep/internal/sweep/swept_block.h>
#include <CGAL_sweep/mesh_quality.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep {

/// How the interior nodes of a sweep layer are placed.
enum class Sweep_placement
{
  HARMONIC,      ///< harmonic-coordinate cage morph (Cai & Tautges 2014, eqs. 6-7); default
  LEAST_SQUARES  ///< least-squares affine map between the loops (Shepherd et al. 2000, §3.1.1)
};

inline const char* to_string(Sweep_placement p) { return p == Sweep_placement::HARMONIC ? "harmonic" : "least-squares"; }

/// Outcome of sweeping one volume.
enum class Hex_status
{
  MESHED,           ///< hexahedra added, all valid and above the quality threshold
  NOT_SWEEPABLE,    ///< detection found no sweep
  MULTISWEEP,       ///< many-to-one or many-to-many: swept by multisweep_hexahedra(), or not imprinted (reason in Surface_meshing::skipped)
  NO_SURFACE_MESH,  ///< a bounding surface has no quads
  SURFACE_MISMATCH, ///< the surface meshes do not make a sweep (not structured, target not the morphed source)
  PLACEMENT_FAILED, ///< the interior nodes could not be placed (source not projectable onto its plane)
  INVERTED,         ///< an inverted hexahedron remained after repair
  LOW_QUALITY       ///< valid, but a hexahedron stays below the quality threshold after repair
};

inline const char* to_string(Hex_status s)
{
  switch(s) {
    case Hex_status::MESHED: return "meshed";
    case Hex_status::NOT_SWEEPABLE: return "not_sweepable";
    case Hex_status::MULTISWEEP: return "multisweep";
    case Hex_status::NO_SURFACE_MESH: return "no_surface_mesh";
    case Hex_status::SURFACE_MISMATCH: return "surface_mismatch";
    case Hex_status::PLACEMENT_FAILED: return "placement_failed";
    case Hex_status::INVERTED: return "inverted";
    default: return "low_quality";
  }
}

inline std::ostream& operator<<(std::ostream& os, Hex_status s) { return os << to_string(s); }
inline std::ostream& operator<<(std::ostream& os, Sweep_placement p) { return os << to_string(p); }

/// Result for one volume.
struct Volume_hexahedra
{
  int volume = 0;
  Hex_status status = Hex_status::NOT_SWEEPABLE;
  std::string reason;             ///< why not meshed (empty when meshed)
  int layer = -1;                 ///< the hexahedron layer (0 = at the source) where it failed, or -1
  int source = 0, target = 0;     ///< surface ids of a one-to-one sweep
  std::size_t layers = 0;         ///< hexahedron layers
  std::size_t hexahedra = 0;      ///< hexahedra added to the mesh (0 unless meshed)
  std::size_t interior_nodes = 0; ///< nodes added inside the volume
  std::size_t repaired_nodes = 0; ///< node moves made by the repair
  std::size_t inverted_before_repair = 0; ///< hexahedra inverted or below the threshold before repair
  std::size_t pieces = 0;         ///< multisweep volumes: the one-to-one sweeps they were split into
  std::vector<int> imprinted_surfaces; ///< multisweep volumes: the caps split by imprints
  Quality_histogram quality;      ///< scaled Jacobians of the volume's hexahedra (also when not meshed)
  bool meshed() const { return status == Hex_status::MESHED; }
  double min_scaled_jacobian() const { return quality.count ? quality.min : 0.; }
  double mean_scaled_jacobian() const { return quality.mean(); }
};

/// Result of sweep_hexahedra(): one entry per volume in the order swept, and all hexahedra added.
struct Sweep_hexahedra_result
{
  std::vector<Volume_hexahedra> volumes;
  Quality_histogram quality;  ///< over the hexahedra added
  std::size_t hexahedra = 0;
  std::size_t number_meshed() const
  {
    std::size_t n = 0;
    for(const auto& v : volumes) n += v.meshed();
    return n;
  }
  const Volume_hexahedra* volume(int id) const
  {
    for(const auto& v : volumes)
      if(v.volume == id) return &v;
    return nullptr;
  }
};

/// Progress report: called when a volume starts (`layer == 0`), after each layer is placed and
/// when it is done (`layer == layers`). Called from the sweeping threads: make it thread-safe.
typedef std::function<void(int volume, std::size_t layer, std::size_t layers)> Sweep_progress;

namespace internal_np {
enum sweep_placement_t { sweep_placement };
enum quality_threshold_t { quality_threshold };
enum sweep_progress_t { sweep_progress };
} // namespace internal_np

namespace parameters {

#define CGAL_SWEEP_NAMED_PARAMETER(NAME, TYPE)                                                                     \
  inline CGAL::Named_function_parameters<TYPE, internal_np::NAME##_t> NAME(const TYPE& v)                          \
  {                                                                                                                \
    return CGAL::Named_function_parameters<TYPE, internal_np::NAME##_t>(v);                                        \
  }                                                                                                                \
  template <class T, class Tag, class Base>                                                                        \
  CGAL::Named_function_parameters<TYPE, internal_np::NAME##_t, CGAL::Named_function_parameters<T, Tag, Base> > NAME( \
      const TYPE& v, const CGAL::Named_function_parameters<T, Tag, Base>& np)                                      \
  {                                                                                                                \
    return CGAL::Named_function_parameters<TYPE, internal_np::NAME##_t, CGAL::Named_function_parameters<T, Tag, Base> >( \
        v, np);                                                                                                    \
  }

/// Placement of the interior nodes (default `Sweep_placement::HARMONIC`). Appends to other named
/// parameters as `sweep_placement(p, number_of_threads(2))`.
CGAL_SWEEP_NAMED_PARAMETER(sweep_placement, Sweep_placement)
/// Smallest acceptable scaled Jacobian (default 0: every hexahedron valid). Hexahedra at or below
/// it are repaired; a volume that keeps one is reported `LOW_QUALITY` (or `INVERTED`) and not meshed.
CGAL_SWEEP_NAMED_PARAMETER(quality_threshold, double)
/// Progress callback (default none), see `Sweep_progress`.
CGAL_SWEEP_NAMED_PARAMETER(sweep_progress, Sweep_progress)

#undef CGAL_SWEEP_NAMED_PARAMETER

} // namespace parameters

namespace internal {

struct Swept_volume
{
  Volume_hexahedra result;
  std::unique_ptr<Sweep_layers> layers;
  std::unique_ptr<Swept_block> block;
  std::vector<Sweep_mesh::Point_3> storage;  ///< interior nodes when not placed in the mesh
  bool ready() const { return block != nullptr; }
};

template <class Kernel, class Map>
void place_layers(Swept_block& B, const Sweep_mesh& mesh, const Sweep_progress& progress, int volume)
{
  typedef typename Kernel::Point_3 Point_3;
  const Sweep_layers& L = *B.L;
  const std::size_t n = L.number_of_layers, nb = L.number_of_boundary_nodes, ni = L.number_of_interior_nodes();
  auto loops = [&](std::size_t k) {
    std::vector<std::vector<Point_3> > r(L.number_of_loops());
    for(std::size_t l = 0; l < r.size(); ++l)
      for(std::size_t i = L.loop_begin[l]; i < L.loop_begin[l + 1]; ++i) r[l].push_back(mesh.nodes[L.boundary_node(k, i)]);
    return r;
  };
  std::vector<Point_3> src(ni), tgt(ni);
  for(std::size_t j = 0; j < ni; ++j) {
    src[j] = mesh.nodes[L.source_nodes[nb + j]];
    tgt[j] = mesh.nodes[L.target_interior[j]];
  }
  // Blending weight of node layer k: mean arc-length fraction along the linking columns.
  std::vector<double> w(n + 1, 0.), total(nb, 0.), run(nb, 0.);
  for(std::size_t i = 0; i < nb; ++i)
    for(std::size_t k = 1; k <= n; ++k)
      total[i] += std::sqrt(CGAL::squared_distance(mesh.nodes[L.boundary_node(k, i)], mesh.nodes[L.boundary_node(k - 1, i)]));
  for(std::size_t k = 1; k <= n; ++k) {
    double sum = 0;
    for(std::size_t i = 0; i < nb; ++i) {
      run[i] += std::sqrt(CGAL::squared_distance(mesh.nodes[L.boundary_node(k, i)], mesh.nodes[L.boundary_node(k - 1, i)]));
      sum += total[i] > 0 ? run[i] / total[i] : double(k) / double(n);
    }
    w[k] = sum / double(nb);
  }
  if(ni == 0 || n < 2) return;
  // The cage of layer k as the maps see it: the least-squares affine image of the source loops
  // (a rigid or affine sweep, exact) plus the part of the remaining deviation that is smooth along
  // the loops (a curved or tapered sweep). What is dropped is the node-scale wobble of the rows of
  // linking surfaces triangulated coarser than the mesh: on a faceted hole wall the section at each
  // height is another polygon (its vertices staggered against the caps'), so the rows lie up to a
  // facet's sagitta off the straight columns. The interior cannot follow such a wobble (its
  // harmonic extension dies within one element) and following it part way distorts the first rings
  // of quads; leaving it to the boundary nodes alone keeps the interior the source's.
  // Low-pass: `passes` rounds of the (1, 2, 1) / 4 filter along each loop (a Gaussian of about
  // 1.6 edges), which removes a wobble of 4 edges' wavelength to 3 % and keeps 80 % of one of 16.
  const std::size_t nl = L.number_of_loops();
  std::vector<Point_3> p0(nb);
  for(std::size_t i = 0; i < nb; ++i) p0[i] = mesh.nodes[L.boundary_node(0, i)];
  Eigen::Vector3d c0 = Eigen::Vector3d::Zero();
  for(const Point_3& p : p0) c0 += Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  c0 /= double(nb);
  std::vector<Eigen::Vector3d> q0(nb);
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for(std::size_t i = 0; i < nb; ++i) {
    q0[i] = Eigen::Vector3d(CGAL::to_double(p0[i].x()), CGAL::to_double(p0[i].y()), CGAL::to_double(p0[i].z())) - c0;
    C += q0[i] * q0[i].transpose();
  }
  // Planar source loops make C singular; the fitted values at the loop nodes do not depend on the
  // regularisation.
  const Eigen::LDLT<Eigen::Matrix3d> fit(C + (1e-9 * C.trace() + 1e-300) * Eigen::Matrix3d::Identity());
  const int passes = 5;
  std::vector<Eigen::Vector3d> pk(nb), f(nb), r(nb), t(nb);
  auto cage = [&](std::size_t k) {
    Eigen::Vector3d ck = Eigen::Vector3d::Zero();
    for(std::size_t i = 0; i < nb; ++i) {
      const Point_3& p = mesh.nodes[L.boundary_node(k, i)];
      pk[i] = Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
      ck += pk[i];
    }
    ck /= double(nb);
    Eigen::Matrix3d Bm = Eigen::Matrix3d::Zero();
    for(std::size_t i = 0; i < nb; ++i) Bm += q0[i] * (pk[i] - ck).transpose();
    const Eigen::Matrix3d Mt = fit.solve(Bm);  // p_k ~ ck + Mt^T (p_0 - c0)
    for(std::size_t i = 0; i < nb; ++i) {
      f[i] = ck + Mt.transpose() * q0[i];
      r[i] = pk[i] - f[i];
    }
    std::vector<std::vector<Point_3> > out(nl);
    for(std::size_t l = 0; l < nl; ++l) {
      const std::size_t b = L.loop_begin[l], e = L.loop_begin[l + 1], m = e - b;
      if(m >= 5)
        for(int it = 0; it < passes; ++it) {
          for(std::size_t i = 0; i < m; ++i) t[b + i] = 0.25 * (r[b + (i + m - 1) % m] + 2 * r[b + i] + r[b + (i + 1) % m]);
          for(std::size_t i = b; i < e; ++i) r[i] = t[i];
        }
      for(std::size_t i = b; i < e; ++i) {
        const Eigen::Vector3d x = f[i] + r[i];
        out[l].push_back(Point_3(x[0], x[1], x[2]));
      }
    }
    return out;
  };
  Map from_source(loops(0), src), from_target(loops(n), tgt);
  // Layers in blocks: one solve per block and side, the block small enough (about 2 MiB of
  // coordinates) for its buffers to be reused rather than page-faulted in again.
  const std::size_t block = (std::max)(std::size_t(1), std::min<std::size_t>(32, (std::size_t(1) << 18) / (3 * ni + 1)));
  // Smallest scaled Jacobian of the quads of node layer k with the interior nodes at `in`.
  auto layer_quality = [&](std::size_t k, const Point_3* in) {
    double m = 2;
    for(const auto& q : L.source_quads) {
      std::array<Point_3, 4> x;
      for(int c = 0; c < 4; ++c) x[std::size_t(c)] = q[std::size_t(c)] < nb ? mesh.nodes[L.boundary_node(k, q[std::size_t(c)])] : in[q[std::size_t(c)] - nb];
      m = (std::min)(m, quad_scaled_jacobian(x));
    }
    return m;
  };
  std::vector<std::vector<std::vector<Point_3> > > cages;
  std::vector<std::vector<Point_3> > a, b;
  // Which cage: the filtered one drops the wobble of a faceted wall, the raw one follows
  // deviations that are features of the sweep. Both are tried on sample layers (the first, the
  // middle and the last inner one: a few solves per volume, not per layer) and the volume keeps
  // the cage whose sampled layers have the better worst quad.
  bool use_filtered = false;
  {
    std::vector<std::size_t> sample = {1, n / 2, n - 1};
    sample.erase(std::unique(sample.begin(), sample.end()), sample.end());
    double best[2] = {2, 2};
    std::vector<Point_3> x(ni);
    for(int f = 0; f < 2; ++f) {
      cages.clear();
      for(std::size_t k : sample) cages.push_back(f ? cage(k) : loops(k));
      from_source.map(cages, a);
      from_target.map(cages, b);
      for(std::size_t i = 0; i < sample.size(); ++i) {
        const std::size_t k = sample[i];
        for(std::size_t j = 0; j < ni; ++j) x[j] = a[i][j] + w[k] * (b[i][j] - a[i][j]);
        best[f] = (std::min)(best[f], layer_quality(k, x.data()));
      }
    }
    use_filtered = best[1] > best[0];
  }
  for(std::size_t k0 = 1; k0 < n; k0 += block) {
    const std::size_t k1 = (std::min)(n, k0 + block);
    cages.clear();
    for(std::size_t k = k0; k < k1; ++k) cages.push_back(use_filtered ? cage(k) : loops(k));
    from_source.map(cages, a);
    from_target.map(cages, b);
    for(std::size_t k = k0; k < k1; ++k) {
      const std::vector<Point_3>& pa = a[k - k0];
      const std::vector<Point_3>& pb = b[k - k0];
      Point_3* out = B.interior + (k - 1) * ni;
      for(std::size_t j = 0; j < ni; ++j) out[j] = pa[j] + w[k] * (pb[j] - pa[j]);
      if(progress) progress(volume, k, n);
    }
  }
}

// Phase 1: the layers of a volume from its surface meshes (no geometry yet).
inline Swept_volume prepare_volume(const Sweep_mesh& mesh, const Sweep_scheme& s)
{
  Swept_volume out;
  Volume_hexahedra& r = out.result;
  r.volume = s.volume;
  if(!s.has_sweep()) {
    r.status = Hex_status::NOT_SWEEPABLE;
    r.reason = s.reason.empty() ? "no sweep" : s.reason;
    return out;
  }
  if(s.variety != Sweep_variety::ONE_TO_ONE || s.sources.size() != 1 || s.targets.size() != 1) {
    r.status = Hex_status::MULTISWEEP;
    r.reason = std::string(to_string(s.variety)) + " sweep (" + std::to_string(s.sources.size()) + " source(s), " +
               std::to_string(s.targets.size()) + " target(s)): left to the multisweep stage";
    return out;
  }
  r.source = s.sources[0];
  r.target = s.targets[0];
  std::vector<int> all = {r.source, r.target};
  all.insert(all.end(), s.linking.begin(), s.linking.end());
  for(int id : all) {
    const Sweep_mesh::Surface_patch* p = mesh.surface(id);
    if(p == nullptr || p->quads.empty()) {
      r.status = Hex_status::NO_SURFACE_MESH;
      r.reason = (id == r.source ? "source surface " : id == r.target ? "target surface " : "linking surface ") +
                 std::to_string(id) + " has no quads";
      return out;
    }
  }
  try {
    out.layers.reset(new Sweep_layers(extract_sweep_layers(mesh, r.source, r.target, s.linking)));
  } catch(const Sweep_failure& e) {
    r.status = Hex_status::SURFACE_MISMATCH;
    r.reason = e.what();
    r.layer = e.layer;
    return out;
  }
  r.layers = out.layers->number_of_layers;
  out.block.reset(new Swept_block(mesh, *out.layers));
  r.interior_nodes = out.block->number_of_interior_points();
  return out;
}

// Phase 2: interior nodes (into `B.interior`, set by the caller), orientation, check and repair.
template <class Kernel>
void place_volume(const Sweep_mesh& mesh, Swept_volume& v, Sweep_placement placement, double threshold,
                  const Sweep_progress& progress, unsigned threads)
{
  Volume_hexahedra& r = v.result;
  Swept_block& B = *v.block;
  const Sweep_layers& L = *v.layers;
  if(progress) progress(r.volume, 0, L.number_of_layers);
  try {
    if(placement == Sweep_placement::HARMONIC) place_layers<Kernel, Harmonic_layer_map<Kernel> >(B, mesh, progress, r.volume);
    else place_layers<Kernel, Affine_layer_map<Kernel> >(B, mesh, progress, r.volume);
  } catch(const Input_error& e) {
    r.status = Hex_status::PLACEMENT_FAILED;
    r.reason = std::string("interior nodes not placed: ") + e.what();
    return;
  }
  B.flip = B.orientation_vote() < 0;
  // Check every hexahedron (layers in parallel, merged in layer order). Hexahedra below
  // max(threshold, 0.2) are improved by the repair; acceptance stays `threshold`. A repair that
  // leaves an inverted hexahedron is undone, so that the report describes the placement itself.
  const double repair_below = (std::max)(threshold, 0.2);
  const std::size_t n = L.number_of_layers;
  std::size_t inverted = 0, low = 0, poor = 0;
  int first_bad = -1;
  auto check = [&]() {
    std::vector<Quality_histogram> h(n);
    std::vector<std::array<std::size_t, 3> > counts(n, std::array<std::size_t, 3>{{0, 0, 0}});
    parallel_for(n, threads, [&](std::size_t k) {
      for(std::size_t q = 0; q < L.source_quads.size(); ++q) {
        double det, sj;
        hex_jacobians(B.hex_points(k, q), det, sj);
        h[k].add(sj);
        const bool inv = !(det > 0);
        counts[k][0] += inv;
        counts[k][1] += !inv && !(sj > threshold);
        counts[k][2] += !(sj > repair_below) || inv;
      }
    });
    r.quality = Quality_histogram();
    inverted = low = poor = 0;
    first_bad = -1;
    for(std::size_t k = 0; k < n; ++k) {
      r.quality.add(h[k]);
      inverted += counts[k][0];
      low += counts[k][1];
      poor += counts[k][2];
      if(first_bad < 0 && counts[k][0] + counts[k][1] > 0) first_bad = int(k);
    }
  };
  check();
  r.inverted_before_repair = inverted + low;
  if(poor > 0) {
    const std::vector<Sweep_mesh::Point_3> placed(B.interior, B.interior + B.number_of_interior_points());
    const int first_placed = first_bad;
    r.repaired_nodes = B.repair(repair_below);
    check();
    if(inverted > 0) {
      std::copy(placed.begin(), placed.end(), B.interior);
      r.repaired_nodes = 0;
      check();
      first_bad = first_placed;
    }
  }
  if(inverted > 0) {
    r.status = Hex_status::INVERTED;
    r.layer = first_bad;
    r.reason = std::to_string(inverted) + " hexahedra inverted after repair, the first in layer " + std::to_string(first_bad) +
               " of " + std::to_string(n) + " (from source surface " + std::to_string(r.source) + ")";
  } else if(low > 0) {
    r.status = Hex_status::LOW_QUALITY;
    r.layer = first_bad;
    r.reason = std::to_string(low) + " hexahedra with a scaled Jacobian at or below the threshold " +
               std::to_string(threshold) + " after repair, the first in layer " + std::to_string(first_bad);
  } else {
    r.status = Hex_status::MESHED;
    r.hexahedra = B.number_of_hexahedra();
  }
  if(progress) progress(r.volume, n, n);
}

/// One volume on its own (the interior nodes in the result's own storage).
template <class Kernel>
Swept_volume sweep_volume(const Sweep_mesh& mesh, const Sweep_scheme& s, Sweep_placement placement, double threshold,
                          const Sweep_progress& progress, unsigned threads = 1)
{
  Swept_volume v = prepare_volume(mesh, s);
  if(!v.ready()) return v;
  v.storage.resize(v.block->number_of_interior_points());
  v.block->interior = v.storage.data();
  place_volume<Kernel>(mesh, v, placement, threshold, progress, threads);
  return v;
}

// Adds a swept volume's hexahedra to the mesh; its interior nodes are at `base`.
inline void join_swept_volume(Sweep_mesh& mesh, Swept_volume& v, Mesh_node_index base)
{
  const Swept_block& B = *v.block;
  const Sweep_layers& L = *v.layers;
  auto node = [&](std::size_t k, std::uint32_t s) -> Mesh_node_index {
    if(s < B.nb) return L.boundary_node(k, s);
    if(k == 0) return L.source_nodes[s];
    if(k == B.n) return L.target_interior[s - B.nb];
    return base + Mesh_node_index((k - 1) * B.ni + (s - B.nb));
  };
  auto it = std::lower_bound(mesh.volumes.begin(), mesh.volumes.end(), v.result.volume,
                             [](const Sweep_mesh::Volume_block& b, int id) { return b.id < id; });
  if(it == mesh.volumes.end() || it->id != v.result.volume) {
    Sweep_mesh::Volume_block b;
    b.id = v.result.volume;
    it = mesh.volumes.insert(it, b);
  }
  std::vector<Sweep_mesh::Hexahedron>& hex = it->hexahedra;
  hex.reserve(hex.size() + B.number_of_hexahedra());
  for(std::size_t k = 0; k < B.n; ++k)
    for(std::size_t q = 0; q < L.source_quads.size(); ++q) {
      const auto c = B.quad(q);
      Sweep_mesh::Hexahedron h;
      for(std::size_t i = 0; i < 4; ++i) {
        h[i] = node(k, c[i]);
        h[i + 4] = node(k + 1, c[i]);
      }
      hex.push_back(h);
    }
}

} // namespace internal

/// Sweeps every volume of `sweeps`, in that order, and adds the hexahedra of those that mesh to
/// `mesh`, whose surfaces must carry the quad meshes of every source, target and linking surface of
/// the one-to-one volumes (the interval assignment is read from them: a volume gets as many layers
/// as its linking columns have quads).
///
/// Named parameters: `sweep_placement` (default HARMONIC), `quality_threshold` (default 0),
/// `number_of_threads` (default: the hardware's; the result does not depend on it),
/// `sweep_progress` (default none).
/// \throws Input_error when a volume id of `sweeps` is not in `brep`.
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
Sweep_hexahedra_result sweep_hexahedra(const Faceted_brep& brep, const std::vector<Sweep_scheme>& sweeps, Sweep_mesh& mesh,
                                       const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const Sweep_placement placement = choose_parameter(get_parameter(np, internal_np::sweep_placement), Sweep_placement::HARMONIC);
  const double threshold = choose_parameter(get_parameter(np, internal_np::quality_threshold), 0.);
  const Sweep_progress progress = choose_parameter(get_parameter(np, internal_np::sweep_progress), Sweep_progress());
  const unsigned threads = get_number_of_threads(np);
  for(const Sweep_scheme& s : sweeps)
    if(brep.volume_index(s.volume) == invalid_index)
      throw Input_error("sweep_hexahedra: volume " + std::to_string(s.volume) + " is not in " +
                        (brep.source_name.empty() ? std::string("the B-rep") : brep.source_name));
  // Phase 1: layers of every volume (topology only).
  std::vector<internal::Swept_volume> swept(sweeps.size());
  internal::parallel_for(sweeps.size(), threads, [&](std::size_t i) { swept[i] = internal::prepare_volume(mesh, sweeps[i]); });
  // The interior nodes go straight into the mesh's node array, volume after volume in order.
  const std::size_t first = mesh.nodes.size();
  std::size_t total = first;
  std::vector<std::size_t> base(sweeps.size(), 0);
  std::size_t ready = 0;
  for(std::size_t i = 0; i < swept.size(); ++i)
    if(swept[i].ready()) {
      base[i] = total;
      total += swept[i].block->number_of_interior_points();
      ++ready;
    }
  if(total > std::size_t((std::numeric_limits<Mesh_node_index>::max)()))
    throw Input_error("sweep_hexahedra: more than 2^32 nodes");
  mesh.nodes.resize(total);
  for(std::size_t i = 0; i < swept.size(); ++i)
    if(swept[i].ready()) swept[i].block->interior = mesh.nodes.data() + base[i];
  // Phase 2: geometry, check, repair; volumes in parallel, and the layers of a volume when there
  // are more threads than volumes.
  const unsigned inner = ready > 0 && ready < threads ? unsigned(threads / ready) : 1u;
  internal::parallel_for(sweeps.size(), threads, [&](std::size_t i) {
    if(swept[i].ready())
      internal::place_volume<Faceted_brep::Kernel>(mesh, swept[i], placement, threshold, progress, inner);
  });
  // Join in order; the nodes of volumes that failed are dropped (the later ones move down).
  Sweep_hexahedra_result result;
  std::size_t end = first;
  mesh.node_owners.reserve(total);
  for(std::size_t i = 0; i < swept.size(); ++i) {
    internal::Swept_volume& v = swept[i];
    if(v.ready() && v.result.meshed()) {
      const std::size_t m = v.block->number_of_interior_points();
      if(end != base[i]) std::copy(mesh.nodes.begin() + std::ptrdiff_t(base[i]), mesh.nodes.begin() + std::ptrdiff_t(base[i] + m),
                                   mesh.nodes.begin() + std::ptrdiff_t(end));
      mesh.node_owners.insert(mesh.node_owners.end(), m, Mesh_node_owner{3, v.result.volume});
      internal::join_swept_volume(mesh, v, Mesh_node_index(end));
      end += m;
      result.quality.add(v.result.quality);
      result.hexahedra += v.result.hexahedra;
    } else {
      v.result.interior_nodes = 0;
    }
    v.block.reset();
    v.layers.reset();
    result.volumes.push_back(std::move(v.result));
  }
  mesh.nodes.resize(end);
  if(end < total) mesh.nodes.shrink_to_fit();
  return result;
}

/// Same for an assembly: the volumes in sweep-group order (`grouping.groups`, each group from its
/// uppermost sources down), then the volumes without a sweep (reported, not meshed).
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
Sweep_hexahedra_result sweep_hexahedra(const Faceted_brep& brep, const Assembly_detection& a, Sweep_mesh& mesh,
                                       const NamedParameters& np = CGAL::parameters::default_values())
{
  std::vector<Sweep_scheme> order;
  std::vector<char> seen(brep.volumes.size(), 0);
  auto add = [&](int id) {
    const Index v = brep.volume_index(id);
    if(v == invalid_index || seen[v]) return;
    seen[v] = 1;
    order.push_back(a.detection.volumes[v].sweep);
  };
  for(const Sweep_group& g : a.grouping.groups)
    for(int id : g.order) add(id);
  for(const Faceted_brep::Volume& v : brep.volumes) add(v.id);
  return sweep_hexahedra(brep, order, mesh, np);
}

} // namespace Sweep
} // namespace CGAL

#endif
