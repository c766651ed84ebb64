// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_DETECT_ASSEMBLY_H
#define CGAL_SWEEP_DETECT_ASSEMBLY_H

/// \file detect_assembly.h
/// The whole automatic pipeline on an assembly: per-volume detection (in parallel), the check
/// for touching but unmerged surfaces, and sweep grouping with meshing order.

#include <CGAL_sweep/detect_sweep.h>
#include <CGAL_sweep/find_coincident_surfaces.h>
#include <CGAL_sweep/group_sweeps.h>

#include <string>
#include <vector>

namespace CGAL {
namespace Sweep {

/// Result of detect_assembly(). `detection` holds the aligned sources and targets.
struct Assembly_detection
{
  Detection_result detection;
  Sweep_grouping grouping;
  std::vector<Coincident_surfaces> coincident;
  /// Human-readable warnings: touching unmerged surfaces, dependency cycles, alignment conflicts.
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
