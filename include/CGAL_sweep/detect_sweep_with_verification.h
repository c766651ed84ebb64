// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_DETECT_SWEEP_WITH_VERIFICATION_H
#define CGAL_SWEEP_DETECT_SWEEP_WITH_VERIFICATION_H

/// \file detect_sweep_with_verification.h
/// Automatic detection that falls back on Sweep Verification (Shepherd et al., "Methods for
/// multisweep automation", §6 first paragraph: "modify Sweep Verification to return a measure of
/// how much the curve and vertex types needed to be adjusted, so that automatic volume scheme
/// selection can use that measure to select sources and targets"). When detect_sweep() finds no
/// sweep, candidate source/target sets are generated, each is verified, and the one needing the
/// least adjustment is accepted.

#include <CGAL_sweep/check_forged_sweep.h>
#include <CGAL_sweep/detect_sweep.h>
#include <CGAL_sweep/verify_sweep.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Sweep {

/// A candidate split of a volume's surfaces into sources and targets (ids, sorted); every other
/// surface is linking. `origin` says where it came from ("axis (x,y,z)" or "chain k").
struct Sweep_candidate
{
  std::vector<int> sources, targets;
  std::string origin;
};

/// Detection of one volume with the verification fallback.
struct Verified_volume_detection
{
  /// As detect_sweep() returns it, except that `detection.sweep` is the verified sweep when
  /// verification accepted a candidate.
  Volume_detection detection;
  /// What detect_sweep() alone decided.
  Sweep_scheme automatic;
  /// true when detect_sweep() found no sweep, verification accepted a candidate and the forged
  /// sweep passed check_forged_sweep().
  bool by_verification = false;
  /// The accepted candidate's verification (adjustment counts, forged types); when none was
  /// accepted, the best verified candidate that failed check_forged_sweep() (the suggestion), or
  /// else the verification of the first candidate (its reason says why it fails).
  Verification_result verification;
  Sweep_candidate candidate;
  /// check_forged_sweep() of `verification` (when a candidate was verified).
  Forged_sweep_check check;
  std::size_t candidates_tried = 0, candidates_verified = 0;
};

namespace internal {

struct Surface_geometry
{
  Faceted_brep::Vector_3 normal{0, 0, 0};  // area-weighted outward normal (unit), zero if none
  double area = 0;
  bool planar = false;
};

inline Surface_geometry surface_geometry(const Faceted_brep& brep, Index s, int orientation)
{
  Surface_geometry g;
  g.normal = mean_normal(brep, s) * double(orientation);
  g.area = surface_area(brep, s);
  g.planar = is_planar(brep, s);
  return g;
}

// Candidates from directions: each planar surface's normal is a candidate sweep axis d. A surface
// whose triangle normals are all orthogonal to d (within `parallel_deg`) is linking; every other
// surface is a source when its mean outward normal points along +d, a target along -d.
inline std::vector<Sweep_candidate> axis_candidates(const Faceted_brep& brep, Index v, double parallel_deg = 10.0)
{
  typedef Faceted_brep::Vector_3 Vector_3;
  const Faceted_brep::Volume& V = brep.volumes[v];
  std::vector<Surface_geometry> geo;
  for(const auto& vs : V.surfaces) geo.push_back(surface_geometry(brep, vs.surface, vs.orientation));
  std::vector<Vector_3> axes;
  // largest planar surfaces first: their axes are tried first
  std::vector<std::size_t> order(V.surfaces.size());
  for(std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return geo[a].area > geo[b].area; });
  const double same = std::cos(5.0 * CGAL_PI / 180.0);
  for(std::size_t i : order) {
    if(!geo[i].planar || geo[i].normal.squared_length() < 0.5) continue;
    bool dup = false;
    for(const Vector_3& a : axes) dup = dup || std::abs(a * geo[i].normal) > same;
    if(!dup) axes.push_back(geo[i].normal);
  }
  const double limit = std::sin(parallel_deg * CGAL_PI / 180.0);
  std::vector<Sweep_candidate> out;
  for(const Vector_3& d : axes) {
    Sweep_candidate c;
    bool any_link = false;
    for(std::size_t i = 0; i < V.surfaces.size(); ++i) {
      Index s = V.surfaces[i].surface;
      bool parallel = true;
      for(Index t : brep.surfaces[s].triangles)
        if(std::abs(brep.triangle_normal(t) * d) > limit) { parallel = false; break; }
      if(parallel) { any_link = true; continue; }
      double dn = geo[i].normal * d;
      (dn >= 0 ? c.sources : c.targets).push_back(brep.surfaces[s].id);
    }
    if(!any_link || c.sources.empty() || c.targets.empty()) continue;
    std::sort(c.sources.begin(), c.sources.end());
    std::sort(c.targets.begin(), c.targets.end());
    char buf[96];
    std::snprintf(buf, sizeof buf, "axis (%.2f,%.2f,%.2f)", d.x(), d.y(), d.z());
    c.origin = buf;
    out.push_back(c);
  }
  return out;
}

// Candidates from chains (White & Tautges §2): the surfaces of one chain are linking; the other
// surfaces must fall into exactly two connected groups (adjacent through curves), the sources
// and the targets.
inline std::vector<Sweep_candidate> chain_candidates(const Faceted_brep& brep, Index v, const Chain_set& chains)
{
  const Faceted_brep::Volume_view view(brep, v);
  std::vector<Sweep_candidate> out;
  for(std::size_t k = 0; k < chains.chains.size(); ++k) {
    std::vector<char> link(brep.surfaces.size(), 0);
    for(const Surface_side& sd : chains.chains[k]) link[sd.surface] = 1;
    std::vector<int> comp(brep.surfaces.size(), -1);
    int ncomp = 0;
    for(const auto& vs : brep.volumes[v].surfaces) {
      if(link[vs.surface] || comp[vs.surface] >= 0) continue;
      std::vector<Index> stack{vs.surface};
      comp[vs.surface] = ncomp;
      while(!stack.empty()) {
        Index s = stack.back();
        stack.pop_back();
        for(const auto& loop : brep.surfaces[s].loops)
          for(const auto& u : loop.uses) {
            Index t = view.other_surface(u.curve, s);
            if(t == invalid_index || link[t] || comp[t] >= 0) continue;
            comp[t] = ncomp;
            stack.push_back(t);
          }
      }
      ++ncomp;
    }
    if(ncomp != 2) continue;
    Sweep_candidate c;
    for(const auto& vs : brep.volumes[v].surfaces)
      if(!link[vs.surface]) (comp[vs.surface] == 0 ? c.sources : c.targets).push_back(brep.surfaces[vs.surface].id);
    std::sort(c.sources.begin(), c.sources.end());
    std::sort(c.targets.begin(), c.targets.end());
    if(c.sources.front() > c.targets.front()) std::swap(c.sources, c.targets);
    c.origin = "chain " + std::to_string(k);
    out.push_back(c);
  }
  return out;
}

} // namespace internal

/// The candidate source/target sets of volume `v` that detect_sweep_with_verification() tries:
/// one per direction given by a planar surface (surfaces parallel to it are linking, the others
/// sources or targets by the side they face), then one per chain whose complement falls into two
/// connected groups. Duplicates are removed; the order is the order of trial.
inline std::vector<Sweep_candidate> sweep_candidates(const Faceted_brep& brep, Index v, const Chain_set& chains)
{
  std::vector<Sweep_candidate> all = internal::axis_candidates(brep, v), ch = internal::chain_candidates(brep, v, chains);
  all.insert(all.end(), ch.begin(), ch.end());
  std::vector<Sweep_candidate> out;
  std::set<std::pair<std::vector<int>, std::vector<int>>> seen;
  for(const Sweep_candidate& c : all) {
    auto key = c.sources < c.targets ? std::make_pair(c.sources, c.targets) : std::make_pair(c.targets, c.sources);
    if(seen.insert(key).second) out.push_back(c);
  }
  return out;
}

/// Automatic detection of volume `v` with Sweep Verification as the fallback (Shepherd et al. 2000, §6, first
/// paragraph): runs detect_sweep(); when it finds no sweep, verifies every candidate of
/// sweep_candidates() (sources and targets SOFT) and accepts the one with the smallest
/// fuzziness change, then the fewest adjusted types, then without the integer program, then the
/// fewest sources and targets, then the first tried.
/// Named parameters: `angle_tolerance` (degrees, default 45).
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
Verified_volume_detection detect_sweep_with_verification(const Faceted_brep& brep, Index v,
                                                         const std::vector<Surface_classification>& sc,
                                                         const Verification_settings& settings = Verification_settings(),
                                                         const NamedParameters& np = CGAL::parameters::default_values())
{
  return detect_sweep_with_verification(brep, v, sc, detect_sweep(brep, v, sc, np), settings, np);
}

/// The same, for a volume that detect_sweep() has already processed (`detected`, e.g. an entry of
/// detect_sweeps()): its chains and curve types are reused.
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
Verified_volume_detection detect_sweep_with_verification(const Faceted_brep& brep, Index v,
                                                         const std::vector<Surface_classification>& sc,
                                                         const Volume_detection& detected,
                                                         const Verification_settings& settings = Verification_settings(),
                                                         const NamedParameters& np = CGAL::parameters::default_values())
{
  Verified_volume_detection r;
  r.detection = detected;
  r.automatic = r.detection.sweep;
  if(r.detection.sweep.has_sweep() || !brep.volumes[v].defects.empty()) return r;
  Verification_settings vs = settings;
  vs.source_target_firmness = Firmness::SOFT;
  vs.find_conflicts = false;
  std::vector<Sweep_candidate> cands = sweep_candidates(brep, v, r.detection.chains);
  // the best verified candidate that passes check_forged_sweep(), and the best one overall
  typedef std::tuple<double, std::size_t, int, std::size_t, std::size_t> Key;
  bool found = false, suggested = false;
  Key best, best_suggestion;
  Verification_result suggestion;
  Sweep_candidate suggestion_candidate;
  Forged_sweep_check suggestion_check;
  bool failure_kept = false;
  Verification_result failure;
  Sweep_candidate failure_candidate;
  for(std::size_t i = 0; i < cands.size(); ++i) {
    ++r.candidates_tried;
    Verification_result vr;
    try {
      vr = internal::verify_sweep_impl(brep, v, cands[i].sources, cands[i].targets, vs, sc, r.detection.curves, np);
    } catch(const Input_error&) {
      continue;  // a user setting that does not fit this candidate
    }
    if(!vr.ok) {
      if(!failure_kept) {
        failure = vr;
        failure_candidate = cands[i];
        failure_kept = true;
      }
      continue;
    }
    ++r.candidates_verified;
    Key key = std::make_tuple(std::round(vr.fuzziness_change * 1e6) / 1e6,
                              vr.adjusted_vertex_types + vr.adjusted_curve_types, vr.used_integer_program ? 1 : 0,
                              cands[i].sources.size() + cands[i].targets.size(), i);
    Forged_sweep_check chk = check_forged_sweep(brep, v, vr, vs, np);
    if(chk.accepted) {
      if(!found || key < best) {
        best = key;
        found = true;
        r.verification = vr;
        r.candidate = cands[i];
        r.check = chk;
      }
    } else if(!suggested || key < best_suggestion) {
      best_suggestion = key;
      suggested = true;
      suggestion = vr;
      suggestion_candidate = cands[i];
      suggestion_check = chk;
    }
  }
  auto adjusted = [](const Verification_result& vr) {
    std::vector<Adjusted_type> out;
    for(const Verified_curve_type& c : vr.curve_types)
      if(c.adjusted()) {
        Adjusted_type a;
        a.curve = c.curve;
        a.angle = c.angle;
        a.from = c.angle_type;
        a.to = c.type;
        out.push_back(a);
      }
    for(const Verified_vertex_type& x : vr.vertex_types)
      if(x.adjusted()) {
        Adjusted_type a;
        a.surface = x.surface;
        a.vertex = x.vertex;
        a.angle = x.angle;
        a.from = x.angle_type;
        a.to = x.type;
        out.push_back(a);
      }
    return out;
  };
  if(found) {
    r.by_verification = true;
    r.detection.sweep = r.verification.sweep;
    r.detection.sweep.forged = true;
    internal::put_many_side_first(r.detection.sweep);
    r.detection.adjusted_types = adjusted(r.verification);
  } else if(suggested) {
    r.verification = suggestion;
    r.candidate = suggestion_candidate;
    r.check = suggestion_check;
    r.detection.suggestion = suggestion.sweep;
    r.detection.suggestion.forged = true;
    internal::put_many_side_first(r.detection.suggestion);
    r.detection.adjusted_types = adjusted(suggestion);
    r.detection.sweep.reason += "; sweep verification forged a sweep (" + suggestion_candidate.origin + ", " +
                                std::to_string(suggestion.adjusted_curve_types) + " curve and " +
                                std::to_string(suggestion.adjusted_vertex_types) +
                                " vertex type(s) adjusted), reported as a suggestion only: " + suggestion_check.reason;
  } else if(cands.empty())
    r.detection.sweep.reason += "; sweep verification: no candidate sources and targets";
  else {
    r.verification = failure;
    r.candidate = failure_candidate;
    r.detection.sweep.reason += "; sweep verification refused all " + std::to_string(cands.size()) +
                                " candidates (first: " + r.candidate.origin + ": " + r.verification.sweep.reason + ")";
  }
  return r;
}

/// detect_sweep_with_verification() on every volume of `brep`, with one surface classification.
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<Verified_volume_detection>
detect_sweeps_with_verification(const Faceted_brep& brep, const Verification_settings& settings = Verification_settings(),
                                const NamedParameters& np = CGAL::parameters::default_values())
{
  std::vector<Surface_classification> sc = classify_surfaces(brep, np);
  std::vector<Verified_volume_detection> r;
  for(Index v = 0; v < brep.volumes.size(); ++v) r.push_back(detect_sweep_with_verification(brep, v, sc, settings, np));
  return r;
}

} // namespace Sweep
} // namespace CGAL

#endif
