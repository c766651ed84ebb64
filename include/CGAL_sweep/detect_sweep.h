// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_DETECT_SWEEP_H
#define CGAL_SWEEP_DETECT_SWEEP_H

/// \file detect_sweep.h
/// Automatic sweep detection for single volumes (White & Tautges 2000, §3 Theorems 1-3 and §4):
/// classify surfaces, find chains, classify curves, then the source/target/linking traversal of
/// Table I, checked against Lemma 3, Theorem 1(b)/(c) and Theorem 2, with the sweep variety of
/// Theorem 3.

#include <CGAL_sweep/assign_surface_schemes.h>
#include <CGAL_sweep/classify_curve_types.h>
#include <CGAL_sweep/find_chains.h>
#include <CGAL_sweep/internal/parallel.h>
#include <CGAL_sweep/internal/surface_measures.h>
#include <CGAL_sweep/internal/union_find.h>

#include <algorithm>
#include <numeric>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Sweep {

enum class Volume_scheme { SWEEP, SUBMAP, NOT_SWEEPABLE };
enum class Sweep_variety { NONE, ONE_TO_ONE, MANY_TO_ONE, MANY_TO_MANY };

inline const char* to_string(Volume_scheme s)
{
  return s == Volume_scheme::SWEEP ? "sweep" : s == Volume_scheme::SUBMAP ? "submap" : "not_sweepable";
}
inline const char* to_string(Sweep_variety v)
{
  switch(v) {
    case Sweep_variety::ONE_TO_ONE: return "one_to_one";
    case Sweep_variety::MANY_TO_ONE: return "many_to_one";
    case Sweep_variety::MANY_TO_MANY: return "many_to_many";
    default: return "none";
  }
}

inline std::ostream& operator<<(std::ostream& os, Volume_scheme s) { return os << to_string(s); }
inline std::ostream& operator<<(std::ostream& os, Sweep_variety v) { return os << to_string(v); }

/// The role of a surface in a sweep; NONE for a surface not (yet) given one.
enum class Sweep_role { NONE, SOURCE, TARGET, LINKING };
inline const char* to_string(Sweep_role r)
{
  return r == Sweep_role::SOURCE ? "source" : r == Sweep_role::TARGET ? "target" : r == Sweep_role::LINKING ? "linking" : "none";
}
inline std::ostream& operator<<(std::ostream& os, Sweep_role r) { return os << to_string(r); }

/// The sweep found for one volume: scheme, variety and the surface ids of sources, targets and
/// linking surfaces (sorted). A submappable volume still carries a sweep when one exists (then
/// `variety != NONE`). For a rejected volume, `reason` names the theorem and the entities.
/// When one side has several surfaces and the other one, the several are the sources.
struct Sweep_scheme
{
  int volume = 0;
  Volume_scheme scheme = Volume_scheme::NOT_SWEEPABLE;
  Sweep_variety variety = Sweep_variety::NONE;
  std::vector<int> sources, targets, linking;
  std::string reason;
  /// true when the sweep exists only with curve or vertex types adjusted by sweep verification
  /// (Shepherd et al. 2000, §2.2.1); Volume_detection::adjusted_types lists them.
  bool forged = false;

  bool has_sweep() const { return variety != Sweep_variety::NONE; }
  bool operator==(const Sweep_scheme& o) const
  {
    return volume == o.volume && scheme == o.scheme && variety == o.variety && sources == o.sources &&
           targets == o.targets && linking == o.linking && reason == o.reason && forged == o.forged;
  }
  bool operator!=(const Sweep_scheme& o) const { return !(*this == o); }
};

inline std::ostream& operator<<(std::ostream& os, const Sweep_scheme& s)
{
  auto list = [&](const std::vector<int>& v) {
    os << "[";
    for(std::size_t i = 0; i < v.size(); ++i) os << (i ? "," : "") << v[i];
    os << "]";
  };
  os << "volume " << s.volume << ": " << to_string(s.scheme) << (s.forged ? " (forged)" : "") << " "
     << to_string(s.variety) << " S=";
  list(s.sources);
  os << " T=";
  list(s.targets);
  os << " L=";
  list(s.linking);
  if(!s.reason.empty()) os << " (" << s.reason << ")";
  return os;
}

/// A curve or vertex type that sweep verification set against the measured angle.
struct Adjusted_type
{
  int curve = 0;                ///< curve id (0 for a vertex type)
  int surface = 0, vertex = 0;  ///< for a vertex type: the linking surface and the vertex (ids)
  double angle = 0;             ///< measured angle, degrees
  Angle_type from = Angle_type::SIDE, to = Angle_type::SIDE;
};

/// Everything detection computed for one volume.
struct Volume_detection
{
  Index volume = invalid_index;
  Sweep_scheme sweep;
  std::vector<Curve_classification> curves;  ///< sorted by curve index
  Chain_set chains;
  /// For a submappable volume: every distinct sweep found (by sources and targets), best first;
  /// `sweep` is the first. Assemblies choose among them (group_sweeps()).
  std::vector<Sweep_scheme> alternatives;
  /// With the sweep verification fallback (detect_sweep_with_verification()): for a volume whose
  /// forged sweep failed check_forged_sweep(), that sweep (`suggestion.forged`; `sweep` stays
  /// not_sweepable). Empty (`!suggestion.has_sweep()`) otherwise.
  Sweep_scheme suggestion;
  /// The types adjusted for the forged `sweep`, or for the `suggestion`.
  std::vector<Adjusted_type> adjusted_types;
};

/// Detection on a whole model: surface classifications (shared by all volumes) and one entry
/// per volume, in the order of `Faceted_brep::volumes`.
struct Detection_result
{
  std::vector<Surface_classification> surfaces;
  std::vector<Volume_detection> volumes;
};

namespace internal {

inline Sweep_role opposite(Sweep_role q) { return q == Sweep_role::SOURCE ? Sweep_role::TARGET : Sweep_role::SOURCE; }

inline std::string type_name(Angle_type t) { return to_string(t); }

// One run of the Table I traversal from a start surface.
class Sweep_traversal
{
public:
  Sweep_traversal(const Faceted_brep& b, Index v, const std::vector<Surface_classification>& s,
                  const std::vector<Curve_classification>& c, const Chain_set& ch, double tol)
    : brep(b), vol(v), sc(s), cc(c), chains(ch), tolerance(tol), view(b, v), role(view.size(), Sweep_role::NONE),
      layer(view.size(), -1), src_side(view.size(), -1)
  {}

  Sweep_role role_of(Index s) const { return role[view.local(s)]; }
  /// For a linking surface after a successful run: the parameter (0 = i, 1 = j) of its layer
  /// curves, and the side (0 or 1, the `direction / 2` of its layer curves) that faces the sources.
  int layer_of(Index s) const { return layer[view.local(s)]; }
  int source_side_of(Index s) const { return src_side[view.local(s)]; }

  // Returns true and fills S/T/L on success; on failure `reason` says why.
  bool run(Index start)
  {
    tasks.push_back(Task{PROP, start, invalid_index, Sweep_role::SOURCE, 0});
    while(!tasks.empty() && reason.empty()) {
      Task t = tasks.back();
      tasks.pop_back();
      if(t.kind == PROP) prop(t.surface, t.list);
      else link(t.surface, t.curve, t.list, t.bit);
    }
    if(!reason.empty()) return false;
    return check();
  }

  std::string reason;
  Sweep_variety variety = Sweep_variety::NONE;

private:
  enum Kind { PROP, LINK };
  // PROP: surface and list (SOURCE or TARGET). LINK: surface, entry curve, the list of the surface
  // the traversal came from (for messages) and the source-side bit (see link()).
  struct Task
  {
    Kind kind;
    Index surface, curve;
    Sweep_role list;
    int bit;
  };
  const Faceted_brep& brep;
  Index vol;
  const std::vector<Surface_classification>& sc;
  const std::vector<Curve_classification>& cc;
  const Chain_set& chains;
  double tolerance;
  Faceted_brep::Volume_view view;
  std::vector<Sweep_role> role;  // per surface of the volume (view.local())
  std::vector<int> layer, src_side;
  std::vector<Task> tasks;
  Sweep_role& R(Index s) { return role[view.local(s)]; }
  int& Lay(Index s) { return layer[view.local(s)]; }

  std::string sid(Index s) const { return std::to_string(brep.surfaces[s].id); }
  std::string cid(Index c) const { return std::to_string(brep.curves[c].id); }
  const Curve_classification& ctype(Index c) const { return *find_curve(cc, c); }
  static const char* list_name(Sweep_role q) { return to_string(q); }

  int direction(Index s, Index c) const { return curve_direction(brep, sc, s, c); }

  bool reversed(Index s, Index c) const
  {
    for(const auto& loop : brep.surfaces[s].loops)
      for(const auto& u : loop.uses)
        if(u.curve == c) return u.reversed;
    return false;
  }

  // Table I, prop_to_next_src_tgt. A linking surface entered across an End or Corner curve gets
  // the task's `bit` [q is a target] ^ [the curve is a Corner]; see link().
  void prop(Index r, Sweep_role q)
  {
    if(R(r) != Sweep_role::NONE) return;
    R(r) = q;
    for(const auto& loop : brep.surfaces[r].loops)
      for(const auto& u : loop.uses) {
        Index s = view.other_surface(u.curve, r);
        if(s == invalid_index || R(s) != Sweep_role::NONE) continue;
        Angle_type t = ctype(u.curve).type;
        if(t == Angle_type::END || t == Angle_type::CORNER)
          tasks.push_back(Task{LINK, s, u.curve, q, (q == Sweep_role::TARGET ? 1 : 0) ^ (t == Angle_type::CORNER ? 1 : 0)});
        else if(t == Angle_type::SIDE) tasks.push_back(Task{PROP, s, invalid_index, q, 0});
        else tasks.push_back(Task{PROP, s, invalid_index, opposite(q), 0});
      }
  }

  // Table I, link_to_next_src_tgt. The linking surface r is entered across its layer curve e; its
  // source side (the side, 0 or 1, of its layer curves that face the sources) is `bit ^ side(r, e)`.
  // Every other layer curve f then leads to a target iff side(r, f) ^ [f is a Corner] differs from
  // the source side (Lemma 7: a Corner flips). On a four-sided map the exit curve lies on the far
  // side and this is the paper's next_type rule (End-Corner keeps the list, End-End switches it);
  // on a submapped linking surface spanning several levels, several layer curves lie on the same
  // side (the treads of a staircase) and lead to surfaces of the same list. Across a Side curve
  // to a stacked linking surface the sweep passes on, across a Reversal it folds back.
  void link(Index r, Index e, Sweep_role q, int bit)
  {
    if(R(r) != Sweep_role::NONE) return;
    if(!sc[r].mappable()) {
      reason = "Theorem 1(a): surface " + sid(r) + " (" + to_string(sc[r].scheme) +
               ") is reached from a " + list_name(q) + " surface across curve " + cid(e) + " (type " + type_name(ctype(e).type) +
               "), so it must be a linking surface, but it is not mappable";
      return;
    }
    int p = direction(r, e) % 2;
    if(chains.chain(r, p) < 0) {
      reason = "Theorem 1(a): linking surface " + sid(r) + " (entered across curve " + cid(e) +
               ") is not part of a chain: traversing it along the sweep ends on a surface that is not mappable";
      return;
    }
    R(r) = Sweep_role::LINKING;
    Lay(r) = p;
    const int source_side = bit ^ side_of(r, e);
    src_side[view.local(r)] = source_side;
    for(Index l = 0; l < brep.surfaces[r].loops.size(); ++l) {
      const auto& loop = brep.surfaces[r].loops[l];
      for(std::size_t k = 0; k < loop.uses.size(); ++k) {
        const int d = sc[r].directions[l][k];
        if(d % 2 != p) continue;
        Index f = loop.uses[k].curve;
        Index s = view.other_surface(f, r);
        if(s == invalid_index || R(s) != Sweep_role::NONE) continue;
        Angle_type t = ctype(f).type;
        const int side = d / 2;
        if(t == Angle_type::SIDE || t == Angle_type::REVERSAL)
          tasks.push_back(Task{LINK, s, f, q, source_side ^ side ^ (t == Angle_type::REVERSAL ? 0 : 1)});
        else
          tasks.push_back(Task{PROP, s, invalid_index, (side ^ (t == Angle_type::CORNER ? 1 : 0)) != source_side ? Sweep_role::TARGET : Sweep_role::SOURCE, 0});
      }
    }
  }

  // layer side (0 or 1) of curve c on linking surface s
  int side_of(Index s, Index c) const { return direction(s, c) / 2; }

  // the sweep direction of the linking surfaces as a parity problem (Theorem 1(b)/(c)); element
  // surfaces.size() is the ground (the orientation of the sources and targets)
  Parity_union_find uf;
  bool unite(Index a, Index b, int p) { return uf.unite(a, b, p); }

  bool fail(const std::string& r)
  {
    reason = r;
    return false;
  }

  // the shells of the volume: its surfaces grouped by chains of shared curves, each sorted, in
  // the order of their first surface in the volume's list
  std::vector<std::vector<Index>> shells() const
  {
    const Faceted_brep::Volume& V = brep.volumes[vol];
    Union_find uf(brep.surfaces.size());
    std::vector<char> in_volume(brep.surfaces.size(), 0);
    for(const auto& vs : V.surfaces) in_volume[vs.surface] = 1;
    for(const auto& vs : V.surfaces)
      for(const auto& loop : brep.surfaces[vs.surface].loops)
        for(const auto& u : loop.uses)
          for(Index t : brep.curves[u.curve].surfaces)
            if(in_volume[t]) uf.unite(vs.surface, t);
    std::vector<std::vector<Index>> out;
    std::vector<std::size_t> shell_of(brep.surfaces.size(), std::size_t(-1));
    for(const auto& vs : V.surfaces) {
      std::size_t& k = shell_of[uf.find(vs.surface)];
      if(k == std::size_t(-1)) { k = out.size(); out.emplace_back(); }
      out[k].push_back(vs.surface);
    }
    for(auto& sh : out) std::sort(sh.begin(), sh.end());
    return out;
  }

  bool check()
  {
    const Faceted_brep::Volume& V = brep.volumes[vol];
    int ns = 0, nt = 0, nl = 0;
    for(const auto& vs : V.surfaces) {
      Sweep_role r = R(vs.surface);
      if(r == Sweep_role::NONE) {
        // a surface the traversal cannot reach from the others: where no chain of curves joins it
        // to them, it bounds a cavity inside the material (a closed inner shell), which no sweep
        // of the volume's layers can mesh
        std::vector<std::vector<Index>> shells = this->shells();
        if(shells.size() > 1) {
          // the shell with the most surfaces is taken as the outer boundary, the others as cavities
          std::stable_sort(shells.begin(), shells.end(),
                           [](const std::vector<Index>& x, const std::vector<Index>& y) { return x.size() > y.size(); });
          std::string ids;
          for(std::size_t k = 1; k < shells.size(); ++k) {
            ids += k > 1 ? "; " : "";
            for(std::size_t m = 0; m < shells[k].size(); ++m) ids += (m ? ", " : "") + sid(shells[k][m]);
          }
          return fail("the volume has " + std::to_string(shells.size() - 1) + " cavit" + (shells.size() > 2 ? "ies" : "y") +
                      " (closed shells inside it that no curve joins to its outer boundary; surfaces " + ids +
                      "): a void in the material cannot be swept");
        }
        return fail("Table I: surface " + sid(vs.surface) + " is not reached by the traversal");
      }
      ns += r == Sweep_role::SOURCE;
      nt += r == Sweep_role::TARGET;
      nl += r == Sweep_role::LINKING;
    }
    if(nt == 0 || nl == 0)
      return fail("Theorem 1(a): no linking surfaces lead from the source surfaces to a target");
    // ground node = index surfaces.size()
    const Index ground = brep.surfaces.size();
    uf.reset(ground + 1);
    bool corner_st_l = false, reversal_st = false, reversal_ll = false;
    for(const Curve_classification& c : cc) {
      Index a = c.surfaces[0], b = c.surfaces[1];
      Sweep_role ra = R(a), rb = R(b);
      const std::string cname = cid(c.curve);
      if(!c.within_tolerance)
        return fail("curve " + cname + ": interior dihedral angle " + std::to_string(int(std::lround(c.angle))) +
                    " deg lies outside every fuzzy range (angle tolerance " + std::to_string(tolerance) + ")");
      // Theorem 2 angle limits
      if(c.min_angle <= 0.0 || c.max_angle >= 360.0 || (c.type == Angle_type::END && c.max_angle >= 180.0))
        return fail("Theorem 2: curve " + cname + " (type " + type_name(c.type) + ") has dihedral angles from " +
                    std::to_string(c.min_angle) + " to " + std::to_string(c.max_angle) + " deg");
      if(ra != Sweep_role::LINKING && rb != Sweep_role::LINKING) {
        if(ra == rb && c.type != Angle_type::SIDE)
          return fail("Lemma 3(b) / Theorem 1(b): " + std::string(list_name(ra)) + " surfaces " + sid(a) + " and " +
                      sid(b) + " meet at curve " + cname + " of type " + type_name(c.type) + " (must be side)");
        if(ra != rb && c.type != Angle_type::REVERSAL)
          return fail("Lemma 3(b) / Theorem 1(c): surface " + sid(ra == Sweep_role::SOURCE ? a : b) + " is a source and " +
                      sid(ra == Sweep_role::SOURCE ? b : a) + " a target, but they meet at curve " + cname + " of type " +
                      type_name(c.type) + " (must be reversal)");
        if(ra != rb) reversal_st = true;
        continue;
      }
      if(ra == Sweep_role::LINKING && rb == Sweep_role::LINKING) {
        bool la = direction(a, c.curve) % 2 == Lay(a), lb = direction(b, c.curve) % 2 == Lay(b);
        if(la != lb)
          return fail("Theorem 1(b): curve " + cname + " bounds a layer on linking surface " + sid(la ? a : b) +
                      " but runs along the sweep on linking surface " + sid(la ? b : a));
        if(la) {
          // stacked linking surfaces: a Side curve passes the sweep on, a Reversal folds it back
          int p = side_of(a, c.curve) ^ side_of(b, c.curve) ^ (c.type == Angle_type::REVERSAL ? 0 : 1);
          if(c.type == Angle_type::REVERSAL) reversal_ll = true;
          if(!unite(a, b, p))
            return fail("Theorem 1(b)/(c): the sweep direction on linking surfaces " + sid(a) + " and " + sid(b) +
                        " is inconsistent at curve " + cname);
        } else {
          // a curve along the sweep: both surfaces must sweep along it the same way. On a surface
          // with layer parameter p and source side `bit`, a traversed curve of direction d is walked
          // by the surface's loop with the sweep iff (d / 2) ^ bit ^ p == 0; the loops of a and b
          // walk the curve in the same or in opposite directions (their `reversed` flags).
          int da = direction(a, c.curve), db = direction(b, c.curve);
          int flip = reversed(a, c.curve) != reversed(b, c.curve) ? 1 : 0;
          if(!unite(a, b, (da / 2) ^ (db / 2) ^ Lay(a) ^ Lay(b) ^ flip))
            return fail("Theorem 1(b)/(c): linking surfaces " + sid(a) + " and " + sid(b) +
                        " cannot be given one consistent sweep direction along curve " + cname);
        }
        continue;
      }
      // a source or target surface against a linking surface
      Index l = ra == Sweep_role::LINKING ? a : b, o = ra == Sweep_role::LINKING ? b : a;
      if(c.type != Angle_type::END && c.type != Angle_type::CORNER)
        return fail("Lemma 3(a): curve " + cname + " between " + list_name(R(o)) + " surface " + sid(o) +
                    " and linking surface " + sid(l) + " has type " + type_name(c.type) + " (must be end or corner)");
      if(direction(l, c.curve) % 2 != Lay(l))
        return fail("Theorem 1(b): curve " + cname + " between " + list_name(R(o)) + " surface " + sid(o) +
                    " and linking surface " + sid(l) + " runs along the sweep direction of the linking surface");
      if(c.type == Angle_type::CORNER) corner_st_l = true;
      // the source side of l: its side at c for a source across an End curve; flipped for a target
      // and for a Corner curve (Lemma 7)
      int src = side_of(l, c.curve) ^ (R(o) == Sweep_role::TARGET ? 1 : 0) ^ (c.type == Angle_type::CORNER ? 1 : 0);
      if(!unite(l, ground, src))
        return fail("Theorem 1(b)/(c): traversing from the " + std::string(list_name(R(o))) + " surfaces over curve " +
                    cname + " (type " + type_name(c.type) + ") enters linking surface " + sid(l) +
                    " in the direction opposite to the other source/target curves");
    }
    // Theorem 3
    if(reversal_st || (ns > 1 && nt > 1)) variety = Sweep_variety::MANY_TO_MANY;
    else if(corner_st_l || reversal_ll || ns > 1 || nt > 1) variety = Sweep_variety::MANY_TO_ONE;
    else variety = Sweep_variety::ONE_TO_ONE;
    return true;
  }
};

// The convention of Sweep_scheme: the many side are the sources; for equal counts the side with
// the lowest surface id.
inline void put_many_side_first(Sweep_scheme& s)
{
  if(s.targets.size() > s.sources.size() ||
     (s.targets.size() == s.sources.size() && !s.targets.empty() && !s.sources.empty() &&
      s.targets.front() < s.sources.front()))
    std::swap(s.sources, s.targets);
}

} // namespace internal

/// Detects the sweep of volume `v` (White & Tautges 2000, §4): chains (step 2), curve types
/// (step 3) and the Table I traversal (step 4), started from the lowest-id paved surface. When
/// every surface is mappable the volume is `SUBMAP` and every surface is tried as a start; the
/// sweep kept is the one with the fewest curved sources and targets, then the fewest sources and
/// targets, then the lowest-id start.
/// Named parameters: `angle_tolerance` (degrees, default 45).
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
Volume_detection detect_sweep(const Faceted_brep& brep, Index v, const std::vector<Surface_classification>& sc,
                              const NamedParameters& np = CGAL::parameters::default_values())
{
  Volume_detection d;
  d.volume = v;
  const Faceted_brep::Volume& V = brep.volumes[v];
  d.sweep.volume = V.id;
  if(!V.defects.empty()) {  // the volume's triangulation is unusable (Faceted_brep::defects)
    d.sweep.scheme = Volume_scheme::NOT_SWEEPABLE;
    d.sweep.reason = brep.volume_defect_reason(v);
    return d;
  }
  d.chains = find_chains(brep, v, sc);
  d.curves = classify_curve_types(brep, v, np);
  const double tol = get_angle_tolerance(np);

  std::vector<Index> order;
  for(const auto& vs : V.surfaces) order.push_back(vs.surface);
  std::sort(order.begin(), order.end(), [&](Index a, Index b) { return brep.surfaces[a].id < brep.surfaces[b].id; });
  std::vector<Index> paved;
  for(Index s : order)
    if(!sc[s].mappable()) paved.push_back(s);
  const bool all_mappable = paved.empty();
  d.sweep.scheme = all_mappable ? Volume_scheme::SUBMAP : Volume_scheme::NOT_SWEEPABLE;
  if(d.chains.chains.empty()) {
    d.sweep.reason = "Theorem 1(a): the volume has no chain of mappable surfaces";
    return d;
  }
  const std::vector<Index>& starts = all_mappable ? order : paved;
  bool found = false;
  std::tuple<int, std::size_t, std::size_t> best_key;
  std::vector<std::pair<std::tuple<int, std::size_t, std::size_t>, Sweep_scheme>> candidates;
  std::vector<signed char> planar(order.size(), -1);  // per entry of `order`, computed once, on demand
  std::string first_reason;
  for(std::size_t i = 0; i < starts.size(); ++i) {
    internal::Sweep_traversal tr(brep, v, sc, d.curves, d.chains, tol);
    if(!tr.run(starts[i])) {
      if(first_reason.empty()) first_reason = tr.reason;
      if(!all_mappable) break;  // a paved surface must be a source or target: no other start helps
      continue;
    }
    Sweep_scheme s;
    s.volume = V.id;
    int curved = 0;
    for(std::size_t k = 0; k < order.size(); ++k) {
      Sweep_role r = tr.role_of(order[k]);
      int id = brep.surfaces[order[k]].id;
      if(r == Sweep_role::LINKING) s.linking.push_back(id);
      else {
        (r == Sweep_role::SOURCE ? s.sources : s.targets).push_back(id);
        if(all_mappable) {  // only compared between candidates
          if(planar[k] < 0) planar[k] = internal::is_planar(brep, order[k]) ? 1 : 0;
          curved += planar[k] ? 0 : 1;
        }
      }
    }
    internal::put_many_side_first(s);
    s.variety = tr.variety;
    s.scheme = all_mappable ? Volume_scheme::SUBMAP : Volume_scheme::SWEEP;
    auto key = std::make_tuple(curved, s.sources.size() + s.targets.size(), i);
    if(!found || key < best_key) {
      best_key = key;
      d.sweep = s;
      found = true;
    }
    if(!all_mappable) break;
    bool seen = false;
    for(const auto& a : candidates) seen = seen || (a.second.sources == s.sources && a.second.targets == s.targets);
    if(!seen) candidates.emplace_back(key, s);
  }
  if(all_mappable && found) {
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for(auto& c : candidates) d.alternatives.push_back(std::move(c.second));
  }
  if(!found) {
    d.sweep.scheme = all_mappable ? Volume_scheme::SUBMAP : Volume_scheme::NOT_SWEEPABLE;
    d.sweep.reason = all_mappable ? "every surface is mappable, but no sweep exists: " + first_reason : first_reason;
  }
  return d;
}


/// Detection on every volume of `brep`: surface classification once, then detect_sweep() per
/// volume, on several threads for assemblies (the result is the same as the serial run's).
/// Named parameters: `angle_tolerance` (degrees, default 45), `number_of_threads` (default: the
/// hardware's).
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
Detection_result detect_sweeps(const Faceted_brep& brep, const NamedParameters& np = CGAL::parameters::default_values())
{
  Detection_result r;
  const unsigned threads = get_number_of_threads(np);
  const double tol = get_angle_tolerance(np);
  r.surfaces.resize(brep.surfaces.size());
  r.volumes.resize(brep.volumes.size());
  internal::parallel_two_phases(
      brep.volumes.size() > 1 ? threads : 1u, brep.surfaces.size(),
      [&](std::size_t s) { r.surfaces[s] = assign_surface_scheme(brep, s, classify_surface_vertex_types(brep, s, tol)); },
      brep.volumes.size(), [&](std::size_t v) { r.volumes[v] = detect_sweep(brep, v, r.surfaces, np); });
  return r;
}

} // namespace Sweep
} // namespace CGAL

#endif
