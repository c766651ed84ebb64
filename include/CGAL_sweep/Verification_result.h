// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_VERIFICATION_RESULT_H
#define CGAL_SWEEP_VERIFICATION_RESULT_H

/// \file Verification_result.h
/// The value types of Sweep Verification (Shepherd, Mitchell, Knupp & White 2000, §2): what the
/// user fixes (Verification_settings, with firmness) and what verify_sweep() returns
/// (Verification_result: the sweep, the forged curve and vertex types, the vertex goals, the
/// conflicts of a failure).

#include <CGAL_sweep/assign_surface_schemes.h>
#include <CGAL_sweep/classify_curve_types.h>
#include <CGAL_sweep/detect_sweep.h>
#include <CGAL_sweep/internal/verification_ip.h>

#include <map>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep {

/// Who set a type or scheme (Shepherd et al. 2000, §2.1, "Firmness"): HARD = the user (never
/// changed by any tool), SOFT = a tool.
enum class Firmness { HARD, SOFT };

inline const char* to_string(Firmness f) { return f == Firmness::HARD ? "hard" : "soft"; }
inline std::ostream& operator<<(std::ostream& os, Firmness f) { return os << to_string(f); }

/// What the user fixes before verification. All ids are the user-visible ids of the B-rep.
/// Every entry is a HARD setting.
struct Verification_settings
{
  /// (surface id, vertex id) -> type of that vertex in that surface (every occurrence when the
  /// vertex appears twice in the surface's loops). Only linking surfaces use them.
  std::map<std::pair<int, int>, Angle_type> vertex_types;
  /// curve id -> type of that curve in the volume.
  std::map<int, Angle_type> curve_types;
  /// linking surface id -> MAP, SUBMAP or PERIODIC (PAVE is refused: a linking surface is structured).
  std::map<int, Surface_scheme> surface_schemes;
  /// Step 2: a curve between a non-linking and a linking surface whose dihedral angle is within
  /// this many degrees of 180 is a tangency and counts as End (Shepherd et al. 2000, Figure 16). Default 20.
  double tangent_tolerance = 20.0;
  /// Run the pigeonhole loop (step 5). false: go straight to the integer program.
  bool use_pigeonhole = true;
  /// Fall back to the integer program (§6) when the pigeonhole loop fails. Needs GLPK.
  bool use_integer_program = true;
  /// Firmness given to the sources and targets (HARD when the user named them; the automatic
  /// candidates of detect_sweep_with_verification() are SOFT).
  Firmness source_target_firmness = Firmness::HARD;
  /// On failure, search the smallest conflicting set of loop and vertex equations (deletion
  /// filter: up to `max_conflict_solves` integer programs). Off for the automatic candidates.
  bool find_conflicts = true;
  std::size_t max_conflict_solves = 200;
  /// Acceptance of automatically forged sweeps (check_forged_sweep.h): the largest distance, in
  /// degrees, from a measured angle to the ideal angle of its adjusted type (0: 1.5 times the
  /// angle tolerance), and the largest fuzziness added per surface (units of the angle tolerance).
  double max_type_deviation = 0;
  double max_surface_change = 1.0;
};

/// One vertex occurrence on a linking surface, as verification left it.
struct Verified_vertex_type
{
  int surface = 0, vertex = 0;   ///< ids
  std::size_t loop = 0, use = 0; ///< the vertex at the start of loops[loop].uses[use]
  double angle = 0;              ///< interior angle, degrees
  Angle_type angle_type = Angle_type::SIDE;  ///< from the angle alone (classify_angle)
  Angle_type type = Angle_type::SIDE;        ///< as verified
  Firmness firmness = Firmness::SOFT;
  double fuzziness_change = 0;   ///< fuzziness(type) - fuzziness(angle_type), >= 0
  bool adjusted() const { return type != angle_type; }
};

/// One curve of the volume, as verification left it (Shepherd et al. 2000, §2.2.1 step 2).
struct Verified_curve_type
{
  int curve = 0;
  int surfaces[2] = {0, 0};
  double angle = 180;            ///< mean interior dihedral angle, degrees
  Angle_type angle_type = Angle_type::SIDE;  ///< from the dihedral angle alone
  Angle_type type = Angle_type::SIDE;        ///< as verified
  Firmness firmness = Firmness::SOFT;
  /// true when the type matters for the sweep (a source or target surface on one side, or a
  /// reversal between linking surfaces); between linking surfaces "the actual number of hexes
  /// attached is arbitrary" (§2.2.1 step 2) and the type is Side.
  bool relevant = true;
  bool adjusted() const { return relevant && type != angle_type; }
};

/// One surface of the volume: its role and scheme.
struct Verified_surface
{
  int surface = 0;
  Sweep_role role = Sweep_role::LINKING;
  Surface_scheme scheme = Surface_scheme::PAVE;
  Firmness firmness = Firmness::SOFT;
  /// Per loop: the turning sum required (4 outer, -4 hole, 0 flat; linking surfaces only).
  std::vector<int> loop_goals;
  /// Linking surfaces of a verified sweep: the parameter (0 = i, 1 = j) of the layer curves in
  /// the forged scheme, and which side of them (0 or 1, `direction / 2`) faces the sources; -1
  /// otherwise.
  int layer = -1, source_side = -1;
};

/// Step 4: the goal sum of one vertex, in the paper's units (number of quadrilaterals over the
/// linking surfaces: 2, 4 or 6, always even), and the sum the verified types reach.
struct Vertex_goal
{
  int vertex = 0;
  int goal = 0, sum = 0, initial_sum = 0;
  std::vector<int> linking_surfaces;  ///< ids, one per occurrence
  std::string rule;                   ///< which case of step 4 gave the goal
};

/// Everything Sweep Verification decided for one volume.
struct Verification_result
{
  bool ok = false;
  /// The sweep (same fields as detection); on failure `reason` names what fails.
  Sweep_scheme sweep;
  std::vector<Verified_surface> surfaces;            ///< by surface id
  std::vector<Verified_vertex_type> vertex_types;    ///< linking surfaces only, by surface then loop order
  std::vector<Verified_curve_type> curve_types;      ///< by curve id
  std::vector<Vertex_goal> vertex_goals;             ///< by vertex id
  std::size_t adjusted_vertex_types = 0, adjusted_curve_types = 0;
  /// Sum over vertices and relevant curves of the fuzziness added (angle distance to the new
  /// type's ideal angle minus the distance to the angle-based type, over the angle tolerance).
  double fuzziness_change = 0;
  bool used_integer_program = false;
  bool integer_program_available = internal::verification_ip_available;
  /// Where a failed verification conflicts (ids): the smallest set of loop and vertex equations
  /// found that cannot hold together (integer program + deletion filter), or the pigeonhole
  /// failure when GLPK is not available.
  std::vector<int> conflict_surfaces, conflict_vertices, conflict_curves;
  /// The forged classification (every surface of the B-rep; sources and targets PAVE) and the
  /// forged curve types of the volume, as the Table I check saw them.
  std::vector<Surface_classification> surface_classes;
  std::vector<Curve_classification> curve_classes;

  const Verified_curve_type* curve_type(int curve) const
  {
    for(const auto& c : curve_types)
      if(c.curve == curve) return &c;
    return nullptr;
  }
};

namespace internal {

// The ideal angle of a type: End 90, Side 180, Corner 270, Reversal 360 degrees.
inline double ideal_angle(Angle_type t) { return 180.0 - 90.0 * type_value(t); }

} // namespace internal

} // namespace Sweep
} // namespace CGAL

#endif
