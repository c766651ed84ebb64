// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_DETECT_ASSEMBLY_H
#define CGAL_SWEEP_DETECT_ASSEMBLY_H

/// \file detect_assembly.h
/// The whole automatic pipeline on an assembly: per-volume detection (in parallel), the check
/// for touching but unmerged surfaces, and sweep grouping with meshing order.

#include <CGAL_sweep/detect_sweep.h>
#include <CGAL_sweep/detect_sweep_with_verification.h>
#include <CGAL_sweep/find_coincident_surfaces.h>
#include <CGAL_sweep/group_sweeps.h>
#include <CGAL_sweep/internal/surface_measures.h>

#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep {

/// Result of detect_assembly(). `detection` holds the aligned sources and targets.
struct Assembly_detection
{
  /// The detection of every volume; its surface classifications are the angle-based ones, except
  /// for the linking surfaces of a volume in `verified` that bound no other volume: those have the
  /// schemes of the forged vertex types.
  Detection_result detection;
  Sweep_grouping grouping;
  std::vector<Coincident_surfaces> coincident;
  /// Volumes (ids) that local detection rejected and sweep verification accepted, with the
  /// adjustment it needed (also reported in `warnings`).
  std::vector<int> verified;
  /// Human-readable warnings: volumes accepted by verification, touching unmerged surfaces,
  /// dependency cycles, alignment conflicts.
  std::vector<std::string> warnings;
};

/// Detects the sweeps of every volume of `brep` (White & Tautges 2000, §4), finds touching
/// surfaces that are not shared (non-conformal assemblies: the volumes are treated as separate),
/// then groups and orders the sweepable volumes (§5, Table II; Shepherd et al. 2000, §3.2).
/// Named parameters: `angle_tolerance`, `number_of_threads`.
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
Assembly_detection detect_assembly(const Faceted_brep& brep, const NamedParameters& np = CGAL::parameters::default_values())
{
  Assembly_detection a;
  a.detection = detect_sweeps(brep, np);
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  if(choose_parameter(get_parameter(np, internal_np::use_sweep_verification), true)) {
    // Shepherd et al. 2000, §6: verify candidate sources and targets of the rejected volumes,
    // reusing their chains and curve types
    std::vector<Index> rejected;
    for(Index v = 0; v < brep.volumes.size(); ++v)
      if(!a.detection.volumes[v].sweep.has_sweep()) rejected.push_back(v);
    std::vector<Verified_volume_detection> vd(rejected.size());
    internal::parallel_for(rejected.size(), get_number_of_threads(np), [&](std::size_t i) {
      vd[i] = detect_sweep_with_verification(brep, rejected[i], a.detection.surfaces, a.detection.volumes[rejected[i]],
                                             Verification_settings(), np);
    });
    std::vector<int> bounded;  // internal::bounding_volume_counts(), once a verified volume needs it
    for(std::size_t i = 0; i < rejected.size(); ++i) {
      Volume_detection& d = a.detection.volumes[rejected[i]];
      if(!vd[i].by_verification) {
        if(!vd[i].detection.suggestion.has_sweep()) continue;
        // a forged sweep without the geometric argument (check_forged_sweep.h): a suggestion
        d.suggestion = vd[i].detection.suggestion;
        d.adjusted_types = vd[i].detection.adjusted_types;
        d.sweep.reason = vd[i].detection.sweep.reason;
        a.warnings.push_back("volume " + std::to_string(d.sweep.volume) +
                             " is not sweepable; sweep verification suggests a forged sweep that is not accepted: " +
                             vd[i].check.reason);
        continue;
      }
      d.sweep = vd[i].detection.sweep;
      d.adjusted_types = vd[i].detection.adjusted_types;
      d.alternatives.clear();
      const Verification_result& r = vd[i].verification;
      // The linking surfaces take the schemes and (i, j) directions of the forged vertex types
      // (Shepherd et al. 2000, §2.2.1), which the interval assignment and the structured meshes
      // read: with the angle-based ones a linking surface whose corner was forged stays paved and
      // has no structured mesh. Only a surface of this volume alone: a surface shared with
      // another volume keeps the classification that volume was detected with.
      if(r.surface_classes.size() == brep.surfaces.size()) {
        if(bounded.empty()) bounded = internal::bounding_volume_counts(brep);
        for(int id : d.sweep.linking) {
          const Index s = brep.surface_index(id);
          if(bounded[s] == 1 && r.surface_classes[s].mappable()) a.detection.surfaces[s] = r.surface_classes[s];
        }
      }
      a.verified.push_back(d.sweep.volume);
      std::ostringstream os;
      os << "volume " << d.sweep.volume << " was accepted by sweep verification (local detection: "
         << vd[i].automatic.reason << "); adjusted " << r.adjusted_curve_types << " curve type(s) and "
         << r.adjusted_vertex_types << " vertex type(s), total fuzziness change " << r.fuzziness_change;
      a.warnings.push_back(os.str());
    }
  }
  if(brep.volumes.size() > 1) a.coincident = find_coincident_surfaces(brep);
  a.grouping = group_sweeps(brep, a.detection);
  for(const Coincident_surfaces& c : a.coincident)
    a.warnings.push_back("surfaces " + std::to_string(c.surface_a) + " (volume " + std::to_string(c.volume_a) + ") and " +
                         std::to_string(c.surface_b) + " (volume " + std::to_string(c.volume_b) +
                         ") touch but are not merged: the assembly is not conformal there, the volumes are treated "
                         "as separate (imprint and merge them, e.g. with gmsh Coherence)");
  auto list = [](const std::vector<int>& v) {
    std::string r;
    for(int x : v) r += (r.empty() ? "" : ",") + std::to_string(x);
    return r;
  };
  for(const Sweep_cycle& c : a.grouping.cycles)
    a.warnings.push_back("sweep dependency cycle among volumes " + list(c.volumes) + " (surfaces " + list(c.surfaces) +
                         "): " + (c.resolved ? "resolved, volume " : "unresolved (no one-to-one volume), broken at volume ") +
                         std::to_string(c.broken_at) + " is swept last onto the existing mesh of surface(s) " +
                         list(c.surfaces_premeshed));
  for(const std::string& s : a.grouping.conflicts) a.warnings.push_back(s);
  return a;
}

} // namespace Sweep
} // namespace CGAL

#endif
