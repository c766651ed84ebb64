// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_CLASSIFY_VERTEX_TYPES_H
#define CGAL_SWEEP_CLASSIFY_VERTEX_TYPES_H

/// \file classify_vertex_types.h
/// Surface vertex types End / Side / Corner / Reversal from the interior angle of the surface at
/// each vertex of its loops (White & Tautges 2000, §2, "(Surface) vertex type" and the fuzzy
/// ranges of §3 before Theorem 2).

#include <CGAL_sweep/Faceted_brep.h>
#include <CGAL_sweep/Sweep_parameters.h>

#include <cmath>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep {

/// The four topological types of a vertex in a surface, or of a curve in a volume (White &
/// Tautges 2000, §2): the number of quadrilaterals (hexahedra) sharing it is 1, 2, 3 or 4.
/// The enumerator's value is the integer the paper assigns to the type.
enum class Angle_type : int { END = 1, SIDE = 0, CORNER = -1, REVERSAL = -2 };
typedef Angle_type Vertex_type;
typedef Angle_type Curve_type;

inline int type_value(Angle_type t) { return static_cast<int>(t); }

inline const char* to_string(Angle_type t)
{
  switch(t) {
    case Angle_type::END: return "end";
    case Angle_type::SIDE: return "side";
    case Angle_type::CORNER: return "corner";
    default: return "reversal";
  }
}

inline std::ostream& operator<<(std::ostream& os, Angle_type t) { return os << to_string(t); }

/// The type of an angle and how far it is from the type's ideal angle.
struct Angle_classification
{
  Angle_type type = Angle_type::SIDE;
  double angle = 180.;     ///< degrees
  /// |angle - ideal| / tolerance: 0 at the ideal angle (90, 180, 270, 360), 1 at the edge of the
  /// fuzzy range. Larger than 1 when the angle lies outside every range.
  double fuzziness = 0.;
  /// false when the angle is farther than the tolerance from every ideal angle.
  bool within_tolerance = true;
};

/// Classifies an angle (degrees) by its nearest multiple of 90 degrees, between 90 (End) and
/// 360 (Reversal); `tolerance` is the half-width of the fuzzy range (default 45).
inline Angle_classification classify_angle(double degrees, double tolerance = default_angle_tolerance)
{
  Angle_classification r;
  r.angle = degrees;
  int k = int(std::lround(degrees / 90.0));
  if(k < 1) k = 1;
  if(k > 4) k = 4;
  r.type = static_cast<Angle_type>(2 - k);
  double dev = std::abs(degrees - 90.0 * k);
  r.fuzziness = tolerance > 0 ? dev / tolerance : (dev > 0 ? 2. : 0.);
  // End covers every angle below 90 and Reversal every angle above 360: no other type is nearer
  r.within_tolerance = dev <= tolerance + 1e-9 || (k == 1 && degrees < 90.0) || (k == 4 && degrees > 360.0);
  return r;
}

/// Classification of one vertex occurrence on a surface loop: the vertex at the start of
/// `Faceted_brep::Loop::uses[k]`.
struct Vertex_classification : Angle_classification
{
  Index vertex = invalid_index;
};

/// Vertex types of one surface, parallel to its loops and their curve uses.
struct Surface_vertex_types
{
  std::vector<std::vector<Vertex_classification>> loops;
  /// Sum of the type values of each loop.
  std::vector<int> loop_sums;
};

/// Classifies the vertices of surface `s` of `brep` (see classify_vertex_types()).
inline Surface_vertex_types classify_surface_vertex_types(const Faceted_brep& brep, Index s,
                                                          double tolerance = default_angle_tolerance)
{
  Surface_vertex_types r;
  for(const Faceted_brep::Loop& loop : brep.surfaces[s].loops) {
    std::vector<Vertex_classification> vl;
    int sum = 0;
    for(const Faceted_brep::Curve_use& u : loop.uses) {
      Vertex_classification vc;
      static_cast<Angle_classification&>(vc) = classify_angle(u.start_angle, tolerance);
      vc.vertex = u.start_vertex;
      sum += type_value(vc.type);
      vl.push_back(vc);
    }
    r.loops.push_back(std::move(vl));
    r.loop_sums.push_back(sum);
  }
  return r;
}

/// Classifies the vertices of every surface of `brep` from the interior angle of the surface at
/// each vertex of its loops (the sum of the surface's triangle angles in the corner's fan, with
/// the chords of curved curves replaced by their tangents; the angle in the tangent plane for
/// flat surfaces and the geodesic angle on curved ones).
/// Named parameters: `angle_tolerance` (degrees, default 45).
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<Surface_vertex_types>
classify_vertex_types(const Faceted_brep& brep, const NamedParameters& np = CGAL::parameters::default_values())
{
  const double tol = get_angle_tolerance(np);
  std::vector<Surface_vertex_types> result(brep.surfaces.size());
  for(Index s = 0; s < brep.surfaces.size(); ++s) result[s] = classify_surface_vertex_types(brep, s, tol);
  return result;
}

} // namespace Sweep
} // namespace CGAL

#endif
