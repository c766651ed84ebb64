// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_CHECK_FORGED_SWEEP_H
#define CGAL_SWEEP_CHECK_FORGED_SWEEP_H

/// \file check_forged_sweep.h
/// The acceptance test of a forged sweep: before automatic detection reports a sweep that Sweep
/// Verification (Shepherd, Mitchell, Knupp & White 2000, §2.2.1 and §6) made by adjusting curve
/// and vertex types, it asks for a geometric argument that the layers of hexahedra exist:
///
/// 1. **Per type**: every adjusted type's ideal angle lies within `max_type_deviation` of the
///    measured angle (default 1.5 times the angle tolerance: 67.5 degrees, i.e. at most half a
///    fuzzy range beyond the type the angle gives). A tangency forged to End (a curve between a
///    source or target and a linking surface whose dihedral angle is within `tangent_tolerance` of
///    180 degrees, or no farther from 180 than the facets of its surfaces bend next to it: a
///    smooth curve meshed coarsely) is the paper's own rule (Shepherd et al. 2000, §2.2.1 step 2
///    and Figure 16) and is exempt, like a Side vertex forged to End at the end of such a curve.
/// 2. **Per surface**: on every surface, the fuzziness added by the adjusted types on it (its
///    vertex types and its curves, tangencies excepted) sums to at most `max_surface_change` (in
///    units of the angle tolerance; default 1: 45 degrees of distortion per surface).
/// 3. **Strips without a fold**: on every linking surface, every curve along the sweep (a curve of
///    the forged scheme that is not a layer curve), walked from the source side to the target side,
///    advances along its chord (its projection on the chord never falls back by more than 2 % of the
///    chord), and no such chord points against the mean of all of them: each linking surface is a
///    strip from the sources to the targets that does not turn back.
///
/// A forged sweep that fails is not a sweep: detection reports the volume `not_sweepable` and keeps
/// the forged sweep as a suggestion (detect_sweep_with_verification.h).

#include <CGAL_sweep/Verification_result.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep {

/// Result of check_forged_sweep().
struct Forged_sweep_check
{
  bool accepted = false;
  /// Why the forged sweep is not accepted (names the test and the entity); empty when accepted.
  std::string reason;
  /// Largest distance (degrees) from a measured angle to its adjusted type's ideal angle, over the
  /// adjusted types that are not tangencies.
  double max_type_deviation = 0;
  /// Largest per-surface sum of fuzziness added (units of the angle tolerance), and its surface id.
  double max_surface_change = 0;
  int max_surface = 0;
  /// Adjusted types exempt as tangencies.
  std::size_t tangencies = 0;
  /// Uses of curves along the sweep on linking surfaces that the strip test walked.
  std::size_t strip_curves = 0;
};

namespace internal {

inline std::string format_degrees(double a)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", a);
  return buf;
}

// Strip test on one linking surface (step 3 of check_forged_sweep()): the curves along the sweep
// of `s`, oriented from the source side to the target side, as chord vectors; false and `why` on
// a curve that falls back along its own chord.
inline bool along_sweep_chords(const Faceted_brep& brep, Index s, const Surface_classification& sc, int layer,
                               int source_side, std::vector<std::pair<int, Faceted_brep::Vector_3>>& chords,
                               std::string& why)
{
  typedef Faceted_brep::Vector_3 Vector_3;
  const auto& loops = brep.surfaces[s].loops;
  for(Index l = 0; l < loops.size(); ++l)
    for(std::size_t k = 0; k < loops[l].uses.size(); ++k) {
      const int d = sc.directions[l][k];
      if(d < 0 || d % 2 == layer) continue;
      const Faceted_brep::Curve_use& u = loops[l].uses[k];
      const Faceted_brep::Curve& c = brep.curves[u.curve];
      if(c.nodes.size() < 2 || c.closed()) continue;
      // walking the loop's use goes with the sweep iff (d / 2) ^ source_side ^ layer == 0 (see
      // Sweep_traversal::check()); the use walks the curve's nodes backwards when reversed
      const bool forward = (((d / 2) ^ source_side ^ layer) == 0) != u.reversed;
      std::vector<Faceted_brep::Point_3> p;
      for(Node_index n : c.nodes) p.push_back(brep.points[n]);
      if(!forward) std::reverse(p.begin(), p.end());
      Vector_3 chord = p.back() - p.front();
      const double len2 = chord.squared_length();
      if(!(len2 > 0)) continue;
      const double len = std::sqrt(len2);
      double best = 0;
      for(const auto& q : p) {
        const double h = ((q - p.front()) * chord) / len;
        if(h < best - 0.02 * len) {
          why = "curve " + std::to_string(c.id) + " along the sweep of linking surface " +
                std::to_string(brep.surfaces[s].id) + " turns back (a fold): the strip from the sources to the targets "
                "is not monotone";
          return false;
        }
        best = (std::max)(best, h);
      }
      chords.emplace_back(c.id, chord / len);
    }
  return true;
}

// The faceting resolution next to curve `c`: the largest bend (degrees, 0 for coplanar) between a
// triangle of one of the curve's surfaces that has a node on the curve and its neighbours inside
// the same surface. A curved surface meshed coarsely bends by that much from facet to facet, and a
// smooth (tangent) curve between two such surfaces then measures up to that much away from 180.
inline double facet_bend_at_curve(const Faceted_brep& brep, Index c)
{
  const Faceted_brep::Curve& cu = brep.curves[c];
  std::vector<Node_index> on_curve(cu.nodes.begin(), cu.nodes.end());
  std::sort(on_curve.begin(), on_curve.end());
  auto touches = [&](Index t) {
    for(int e = 0; e < 3; ++e)
      if(std::binary_search(on_curve.begin(), on_curve.end(), brep.triangles[t][e])) return true;
    return false;
  };
  double bend = 0;
  for(Index s : cu.surfaces) {
    std::map<std::pair<Node_index, Node_index>, std::vector<Index>> edges;
    for(Index t : brep.surfaces[s].triangles)
      for(int e = 0; e < 3; ++e) {
        Node_index a = brep.triangles[t][e], b = brep.triangles[t][(e + 1) % 3];
        edges[std::make_pair((std::min)(a, b), (std::max)(a, b))].push_back(t);
      }
    for(Index t : brep.surfaces[s].triangles) {
      if(!touches(t)) continue;
      const Faceted_brep::Vector_3 n = brep.triangle_normal(t);
      for(int e = 0; e < 3; ++e) {
        Node_index a = brep.triangles[t][e], b = brep.triangles[t][(e + 1) % 3];
        for(Index u : edges[std::make_pair((std::min)(a, b), (std::max)(a, b))])
          if(u != t) {
            const double cosang = (std::max)(-1.0, (std::min)(1.0, n * brep.triangle_normal(u)));
            bend = (std::max)(bend, std::acos(cosang) * 180.0 / CGAL_PI);
          }
      }
    }
  }
  return bend;
}

} // namespace internal

/// Checks whether the sweep that verification forged in `r` (which must have `r.ok`) is backed by
/// the geometric argument stated at the top of this file. `brep` and `v` are those given to
/// verify_sweep(); the limits are in `settings` (`max_type_deviation`, `max_surface_change`,
/// `tangent_tolerance`). Named parameters: `angle_tolerance` (degrees, default 45).
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
Forged_sweep_check check_forged_sweep(const Faceted_brep& brep, Index v, const Verification_result& r,
                                      const Verification_settings& settings = Verification_settings(),
                                      const NamedParameters& np = CGAL::parameters::default_values())
{
  (void)v;
  typedef Faceted_brep::Vector_3 Vector_3;
  Forged_sweep_check out;
  if(!r.ok) {
    out.reason = "the verification failed: " + r.sweep.reason;
    return out;
  }
  const double tol = get_angle_tolerance(np);
  const double max_dev = settings.max_type_deviation > 0 ? settings.max_type_deviation : 1.5 * tol;
  std::map<int, double> change;  // surface id -> fuzziness added
  std::map<int, Sweep_role> role;
  for(const Verified_surface& s : r.surfaces) role[s.surface] = s.role;
  std::map<int, char> tangent_vertex;  // vertex id -> on a tangent curve
  // 1. curves
  for(const Verified_curve_type& c : r.curve_types) {
    if(!c.adjusted()) continue;
    const bool st_link = (role[c.surfaces[0]] == Sweep_role::LINKING) != (role[c.surfaces[1]] == Sweep_role::LINKING);
    const double off = std::abs(c.angle - 180.0);
    if(st_link && c.type == Angle_type::END &&
       (off <= settings.tangent_tolerance || off <= internal::facet_bend_at_curve(brep, brep.curve_index(c.curve)))) {
      ++out.tangencies;
      const Faceted_brep::Curve& cu = brep.curves[brep.curve_index(c.curve)];
      tangent_vertex[brep.vertices[cu.source_vertex].id] = 1;
      tangent_vertex[brep.vertices[cu.target_vertex].id] = 1;
      continue;
    }
    const double dev = std::abs(c.angle - internal::ideal_angle(c.type));
    out.max_type_deviation = (std::max)(out.max_type_deviation, dev);
    if(dev > max_dev && out.reason.empty())
      out.reason = "curve " + std::to_string(c.curve) + " (between surfaces " + std::to_string(c.surfaces[0]) + " and " +
                   std::to_string(c.surfaces[1]) + ") measures " + internal::format_degrees(c.angle) +
                   " degrees but was forged to " + to_string(c.type) + " (" +
                   internal::format_degrees(internal::ideal_angle(c.type)) + "): " + internal::format_degrees(dev) +
                   " degrees off, more than " + internal::format_degrees(max_dev);
    const double f = std::abs(internal::ideal_angle(c.type) - c.angle) / tol -
                     std::abs(internal::ideal_angle(c.angle_type) - c.angle) / tol;
    change[c.surfaces[0]] += (std::max)(0.0, f);
    change[c.surfaces[1]] += (std::max)(0.0, f);
  }
  // 1. vertices of linking surfaces
  for(const Verified_vertex_type& x : r.vertex_types) {
    if(!x.adjusted()) continue;
    if(x.type == Angle_type::END && x.angle_type == Angle_type::SIDE && tangent_vertex.count(x.vertex) &&
       std::abs(x.angle - 180.0) <= settings.tangent_tolerance) {
      ++out.tangencies;
      continue;
    }
    const double dev = std::abs(x.angle - internal::ideal_angle(x.type));
    out.max_type_deviation = (std::max)(out.max_type_deviation, dev);
    if(dev > max_dev && out.reason.empty())
      out.reason = "vertex " + std::to_string(x.vertex) + " of linking surface " + std::to_string(x.surface) +
                   " measures " + internal::format_degrees(x.angle) + " degrees but was forged to " + to_string(x.type) +
                   " (" + internal::format_degrees(internal::ideal_angle(x.type)) + "): " +
                   internal::format_degrees(dev) + " degrees off, more than " + internal::format_degrees(max_dev);
    change[x.surface] += x.fuzziness_change;
  }
  // 2. per surface
  for(const auto& e : change)
    if(e.second > out.max_surface_change) {
      out.max_surface_change = e.second;
      out.max_surface = e.first;
    }
  if(out.reason.empty() && out.max_surface_change > settings.max_surface_change + 1e-9)
    out.reason = "the types adjusted on surface " + std::to_string(out.max_surface) + " add a fuzziness of " +
                 internal::format_degrees(out.max_surface_change) + " angle tolerances, more than " +
                 internal::format_degrees(settings.max_surface_change);
  // 3. strips
  if(out.reason.empty()) {
    std::vector<std::pair<int, Vector_3>> chords;
    for(const Verified_surface& s : r.surfaces) {
      if(s.role != Sweep_role::LINKING || s.layer < 0) continue;
      Index si = brep.surface_index(s.surface);
      std::string why;
      if(!internal::along_sweep_chords(brep, si, r.surface_classes[si], s.layer, s.source_side, chords, why)) {
        out.reason = why;
        break;
      }
    }
    out.strip_curves = chords.size();
    Vector_3 mean(0, 0, 0);
    for(const auto& c : chords) mean = mean + c.second;
    if(out.reason.empty() && mean.squared_length() > 0)
      for(const auto& c : chords)
        if(c.second * mean < 0) {
          out.reason = "curve " + std::to_string(c.first) +
                       " along the sweep runs against the mean sweep direction of the volume (a fold)";
          break;
        }
  }
  if(!out.reason.empty()) out.reason = "forged sweep refused (no geometric argument that the layers exist): " + out.reason;
  out.accepted = out.reason.empty();
  return out;
}

} // namespace Sweep
} // namespace CGAL

#endif
