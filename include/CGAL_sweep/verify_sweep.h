// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_VERIFY_SWEEP_H
#define CGAL_SWEEP_VERIFY_SWEEP_H

/// \file verify_sweep.h
/// Sweep Verification (Shepherd, Mitchell, Knupp & White, "Methods for multisweep automation",
/// §2 "Sweep forging"): the user names the sources and targets of a volume; the library sets the
/// curve types, the linking surface schemes and the linking surfaces' vertex types so that the
/// sweep layers are well formed, without touching the geometry (two curves meeting at 180 degrees
/// may be classified as meeting at 90). The greedy pigeonhole loop of §2.2.1 runs first; when it
/// fails, the integer program of §6 (internal/verification_ip.h, needs GLPK). The result is then
/// checked by the Table I traversal of White & Tautges with the forged types, so that a verified
/// volume satisfies the same Lemma 3 / Theorem 1 conditions as one found by detect_sweep().
///
/// Firmness (§2.1): types named by the user are HARD and never changed; types set here are SOFT;
/// vertex types on sources and targets are irrelevant to sweeping and are not set.

#include <CGAL_sweep/Error.h>
#include <CGAL_sweep/Verification_result.h>
#include <CGAL_sweep/detect_sweep.h>
#include <CGAL_sweep/internal/verification_ip.h>
#include <CGAL_sweep/internal/verification_problem.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep {

namespace internal {

inline std::string join_ids(const std::vector<int>& v)
{
  std::string r;
  for(std::size_t i = 0; i < v.size(); ++i) r += (i ? "," : "") + std::to_string(v[i]);
  return r;
}

// Sweep Verification of one volume, one member function per step of Shepherd et al. 2000, §2.2.1
// (the surface classification by angles and the volume's curve types are given).
class Sweep_verifier
{
public:
  Sweep_verifier(const Faceted_brep& b, Index vol, const Verification_settings& st,
                 const std::vector<Surface_classification>& asc, const std::vector<Curve_classification>& acc, double t)
    : brep(b), v(vol), V(b.volumes[vol]), view(b, vol), settings(st), angle_sc(asc), angle_cc(acc), tol(t),
      vol_name("volume " + std::to_string(b.volumes[vol].id)), role(b.surfaces.size(), Sweep_role::NONE)
  {
    R.sweep.volume = V.id;
    R.sweep.scheme = Volume_scheme::NOT_SWEEPABLE;
    P.tolerance = tol;
    for(const auto& vs : V.surfaces) order.push_back(vs.surface);
    std::sort(order.begin(), order.end(), [&](Index x, Index y) { return sid(x) < sid(y); });
  }

  Verification_result run(const std::vector<int>& source_ids, const std::vector<int>& target_ids)
  {
    assign_roles(source_ids, target_ids);
    check_settings();
    forge_curve_types();
    build_vertex_problem();
    set_vertex_goals();
    check_hard_vertex_types();
    if(solve_vertex_problem()) check_forged_types();
    return R;
  }

private:
  const Faceted_brep& brep;
  const Index v;
  const Faceted_brep::Volume& V;
  const Faceted_brep::Volume_view view;
  const Verification_settings& settings;
  const std::vector<Surface_classification>& angle_sc;
  const std::vector<Curve_classification>& angle_cc;
  const double tol;
  const std::string vol_name;
  Verification_result R;
  std::vector<Sweep_role> role;        // per surface of the model
  std::vector<Index> order;            // the volume's surfaces by id
  std::vector<Curve_classification> forged_cc;
  // the vertex-type problem (steps 3-5)
  Verification_problem P, initial;
  Vp_failure fail;
  std::map<Index, std::size_t> vertex_slot;      // brep vertex -> P.vertices index
  std::vector<Index> slot_vertex;
  struct Occ { Index surface, loop, use; };
  std::vector<Occ> occ;                          // P.vars index -> occurrence
  std::vector<std::pair<Index, Index>> loop_of;  // P.loops index -> (surface, loop)

  int vid(Index x) const { return brep.vertices[x].id; }
  int sid(Index s) const { return brep.surfaces[s].id; }
  int cid(Index c) const { return brep.curves[c].id; }
  bool is_link(Index s) const { return role[s] == Sweep_role::LINKING; }
  const char* role_name(Index s) const { return to_string(role[s]); }

  // Step 1: the named surfaces are the sources and targets, every other surface is linking.
  void assign_roles(const std::vector<int>& source_ids, const std::vector<int>& target_ids)
  {
    if(source_ids.empty()) throw Input_error("sweep verification of " + vol_name + ": no source surface given");
    if(target_ids.empty()) throw Input_error("sweep verification of " + vol_name + ": no target surface given");
    for(int pass = 0; pass < 2; ++pass)
      for(int id : pass == 0 ? source_ids : target_ids) {
        Index s = brep.surface_index(id);
        const char* what = pass == 0 ? "source" : "target";
        if(s == invalid_index || !view.contains(s))
          throw Input_error("sweep verification of " + vol_name + ": surface " + std::to_string(id) + " named as a " +
                            what + " is not a surface of " + vol_name);
        Sweep_role want = pass == 0 ? Sweep_role::SOURCE : Sweep_role::TARGET;
        if(role[s] != Sweep_role::NONE && role[s] != want)
          throw Input_error("sweep verification of " + vol_name + ": surface " + std::to_string(id) +
                            " is named both source and target");
        role[s] = want;
      }
    for(const auto& vs : V.surfaces)
      if(role[vs.surface] == Sweep_role::NONE) role[vs.surface] = Sweep_role::LINKING;
  }

  // The settings refer to entities of this volume.
  void check_settings()
  {
    for(const auto& e : settings.vertex_types) {
      Index s = brep.surface_index(e.first.first), x = brep.vertex_index(e.first.second);
      if(s == invalid_index || !view.contains(s))
        throw Input_error("sweep verification of " + vol_name + ": vertex type set on surface " +
                          std::to_string(e.first.first) + ", which is not a surface of " + vol_name);
      bool found = false;
      for(const auto& loop : brep.surfaces[s].loops)
        for(const auto& u : loop.uses) found = found || u.start_vertex == x;
      if(x == invalid_index || !found)
        throw Input_error("sweep verification of " + vol_name + ": vertex type set for vertex " +
                          std::to_string(e.first.second) + " on surface " + std::to_string(e.first.first) +
                          ", but the vertex is not on that surface's loops");
    }
    for(const auto& e : settings.surface_schemes) {
      Index s = brep.surface_index(e.first);
      if(s == invalid_index || !view.contains(s))
        throw Input_error("sweep verification of " + vol_name + ": scheme set on surface " + std::to_string(e.first) +
                          ", which is not a surface of " + vol_name);
      if(is_link(s) && e.second == Surface_scheme::PAVE)
        throw Input_error("sweep verification of " + vol_name + ": surface " + std::to_string(e.first) +
                          " is a linking surface and cannot be paved (hard scheme pave)");
      if(is_link(s) && e.second == Surface_scheme::PERIODIC && brep.surfaces[s].loops.size() != 2)
        throw Input_error("sweep verification of " + vol_name + ": surface " + std::to_string(e.first) +
                          " is set periodic but has " + std::to_string(brep.surfaces[s].loops.size()) +
                          " loops (periodic needs 2)");
    }
  }

  // Step 2: curve types from the dihedral angles and the surface roles.
  void forge_curve_types()
  {
    std::map<int, Angle_type> hard_curves = settings.curve_types;
    for(const auto& e : hard_curves) {
      Index c = brep.curve_index(e.first);
      if(c == invalid_index || !find_curve(angle_cc, c))
        throw Input_error("sweep verification of " + vol_name + ": curve type set on curve " + std::to_string(e.first) +
                          ", which is not a curve between two surfaces of " + vol_name);
    }
    forged_cc = angle_cc;
    for(Curve_classification& cc : forged_cc) {
      const Index a = cc.surfaces[0], b = cc.surfaces[1];
      Verified_curve_type vc;
      vc.curve = cid(cc.curve);
      vc.surfaces[0] = sid(a);
      vc.surfaces[1] = sid(b);
      vc.angle = cc.angle;
      vc.angle_type = cc.type;
      Angle_type t;
      bool ll = false;
      std::string need;  // what a hard type must be
      if(!is_link(a) && !is_link(b)) {
        t = role[a] == role[b] ? Angle_type::SIDE : Angle_type::REVERSAL;
        need = role[a] == role[b] ? "side (two " + std::string(role_name(a)) + "s)" : "reversal (a source and a target)";
      } else if(is_link(a) != is_link(b)) {
        const bool tangent = std::abs(cc.angle - 180.0) <= settings.tangent_tolerance;
        t = (cc.angle < 180.0 || tangent) ? Angle_type::END : Angle_type::CORNER;
        need = "end or corner (a " + std::string(role_name(is_link(a) ? b : a)) + " against a linking surface)";
      } else {
        ll = true;
        t = cc.angle > 315.0 ? Angle_type::REVERSAL : Angle_type::SIDE;
        vc.relevant = t == Angle_type::REVERSAL;
      }
      auto h = hard_curves.find(vc.curve);
      if(h != hard_curves.end()) {
        bool allowed = ll || (!is_link(a) && !is_link(b) ? h->second == t
                                                          : (h->second == Angle_type::END || h->second == Angle_type::CORNER));
        if(!allowed)
          throw Input_error("sweep verification of " + vol_name + ": curve " + std::to_string(vc.curve) +
                            " between surfaces " + std::to_string(vc.surfaces[0]) + " and " + std::to_string(vc.surfaces[1]) +
                            " is set hard to " + to_string(h->second) + ", but with these sources and targets it must be " + need);
        t = h->second;
        vc.firmness = Firmness::HARD;
        vc.relevant = !ll || t == Angle_type::REVERSAL;
      }
      vc.type = t;
      // the Table I traversal sees a linking/linking curve only as Side (passes the sweep on) or
      // Reversal (folds it back)
      cc.type = (ll && t != Angle_type::REVERSAL) ? Angle_type::SIDE : t;
      cc.within_tolerance = true;
      cc.fuzziness = 0;
      cc.min_angle = cc.max_angle = ideal_angle(cc.type);  // forged: Theorem 2 sees the ideal angle
      if(vc.adjusted()) {
        ++R.adjusted_curve_types;
        double f = std::abs(ideal_angle(t) - vc.angle) / tol - std::abs(ideal_angle(vc.angle_type) - vc.angle) / tol;
        R.fuzziness_change += (std::max)(0.0, f);
      }
      R.curve_types.push_back(vc);
    }
    std::sort(R.curve_types.begin(), R.curve_types.end(),
              [](const Verified_curve_type& x, const Verified_curve_type& y) { return x.curve < y.curve; });
  }

  // Step 3: the problem of vertex types on the linking surfaces, one loop equation per loop.
  void build_vertex_problem()
  {
    P.tolerance = tol;
    for(Index s : order) {
      Verified_surface vsurf;
      vsurf.surface = sid(s);
      vsurf.role = role[s];
      vsurf.firmness = is_link(s) ? Firmness::SOFT : settings.source_target_firmness;
      auto hs = settings.surface_schemes.find(sid(s));
      if(hs != settings.surface_schemes.end()) vsurf.firmness = Firmness::HARD;
      if(!is_link(s)) {
        vsurf.scheme = Surface_scheme::PAVE;  // sources and targets: unstructured
        R.surfaces.push_back(vsurf);
        continue;
      }
      const auto& loops = brep.surfaces[s].loops;
      // loop goals (in type values, the negative of the paper's turning types): the outer loop 4,
      // holes -4, the two flat loops of a periodic surface 0. Which loop is which comes from the
      // real-valued turning sum sum (180 - angle) / 90 (about 4, -4 and 0 on flat and developable
      // surfaces).
      std::vector<double> turn(loops.size(), 0);
      for(Index l = 0; l < loops.size(); ++l)
        for(const auto& u : loops[l].uses) turn[l] += (180.0 - u.start_angle) / 90.0;
      // periodic: two flat loops (turning about 0) and any holes (about -4)
      std::size_t nflat = 0, nholes = 0;
      for(double t : turn) {
        nflat += std::abs(t) < 2 ? 1 : 0;
        nholes += t < -2 ? 1 : 0;
      }
      bool periodic = nflat == 2 && nflat + nholes == loops.size();
      if(hs != settings.surface_schemes.end()) periodic = hs->second == Surface_scheme::PERIODIC;
      Index outer = 0;
      for(Index l = 1; l < loops.size(); ++l)
        if(turn[l] > turn[outer]) outer = l;
      const bool map_only = hs != settings.surface_schemes.end() && hs->second == Surface_scheme::MAP;
      if(map_only && loops.size() != 1)
        throw Input_error("sweep verification of " + vol_name + ": surface " + std::to_string(sid(s)) +
                          " is set to map but has " + std::to_string(loops.size()) + " loops (map needs 1)");
      for(Index l = 0; l < loops.size(); ++l) {
        Vp_constraint c;
        c.goal = periodic ? (std::abs(turn[l]) < 2 ? 0 : -4) : (l == outer ? 4 : -4);
        vsurf.loop_goals.push_back(c.goal);
        for(std::size_t k = 0; k < loops[l].uses.size(); ++k) {
          const auto& vc = angle_sc[s].vertex_types.loops[l][k];
          Vp_variable var;
          var.angle = vc.angle;
          var.initial = var.value = type_value(vc.type);
          if(map_only) { var.lo = 0; var.hi = 1; }
          auto hv = settings.vertex_types.find(std::make_pair(sid(s), vid(vc.vertex)));
          if(hv != settings.vertex_types.end()) {
            var.hard = true;
            var.value = type_value(hv->second);
            if(var.value < var.lo || var.value > var.hi)
              throw Input_error("sweep verification of " + vol_name + ": vertex " + std::to_string(vid(vc.vertex)) +
                                " on surface " + std::to_string(sid(s)) + " is set hard to " + to_string(hv->second) +
                                ", but the surface is set hard to map (only end and side)");
          }
          var.loop = P.loops.size();
          auto it = vertex_slot.find(vc.vertex);
          if(it == vertex_slot.end()) {
            it = vertex_slot.emplace(vc.vertex, P.vertices.size()).first;
            P.vertices.emplace_back();
            slot_vertex.push_back(vc.vertex);
          }
          var.vertex = it->second;
          P.vertices[var.vertex].vars.push_back(P.vars.size());
          c.vars.push_back(P.vars.size());
          P.vars.push_back(var);
          occ.push_back(Occ{s, l, k});
        }
        P.loops.push_back(c);
        loop_of.emplace_back(s, l);
      }
      R.surfaces.push_back(vsurf);
    }
  }

  // Step 4: the goal sum per vertex over its linking surfaces.
  void set_vertex_goals()
  {
    // adjoining curves and surfaces of each vertex in the volume
    std::map<Index, std::vector<Index>> vertex_curves;
    for(const Curve_classification& cc : forged_cc) {
      const Faceted_brep::Curve& c = brep.curves[cc.curve];
      vertex_curves[c.source_vertex].push_back(cc.curve);
      if(c.target_vertex != c.source_vertex) vertex_curves[c.target_vertex].push_back(cc.curve);
    }
    auto curve_verified = [&](Index c) { return R.curve_type(cid(c))->type; };
    for(std::size_t x = 0; x < P.vertices.size(); ++x) {
      const Index vx = slot_vertex[x];
      Vp_constraint& c = P.vertices[x];
      const int n = int(c.vars.size());
      Vertex_goal g;
      g.vertex = vid(vx);
      for(std::size_t i : c.vars) g.linking_surfaces.push_back(sid(occ[i].surface));
      bool has_st = false;
      int ends = 0, corners = 0, rev_ll = 0, rev_st = 0;
      for(Index ci : vertex_curves[vx]) {
        const Curve_classification* cc = find_curve(forged_cc, ci);
        bool la = is_link(cc->surfaces[0]), lb = is_link(cc->surfaces[1]);
        if(!la || !lb) has_st = true;
        Angle_type t = curve_verified(ci);
        if(la != lb) {
          if(t == Angle_type::END) ++ends;
          if(t == Angle_type::CORNER) ++corners;
        }
        if(t == Angle_type::REVERSAL) (la && lb ? rev_ll : rev_st)++;
      }
      int goal;
      if(rev_ll + rev_st == 0 || (rev_st == 0 && has_st)) {
        if(!has_st) { goal = 4; g.rule = "all adjoining surfaces linking: 4"; }
        else if(n == 1) { goal = 2; g.rule = "one linking surface: 2"; }
        else if(ends > 0 && corners > 0) { goal = 4; g.rule = "end and corner curves to sources/targets: 4"; }
        else { goal = 2; g.rule = corners ? "only corner curves to sources/targets: 2" : "only end curves to sources/targets: 2"; }
        if(rev_ll) g.rule += " (reversal along the sweep)";
      } else if(rev_ll == 1 && rev_st == 0 && !has_st) {
        goal = 6;
        g.rule = "a single reversal between linking surfaces, a degenerate source: 6";
      } else {
        // the cases the paper does not enumerate: keep the angle sum, made even
        double a = 0;
        for(std::size_t i : c.vars) a += P.vars[i].angle;
        goal = 2 * int(std::lround(a / 180.0));
        goal = (std::max)(goal, 2 * ((n + 1) / 2));
        goal = (std::min)(goal, 4 * n - (4 * n) % 2);
        g.rule = "other reversal case: the angle sum made even";
      }
      g.goal = goal;
      c.goal = 2 * n - goal;  // sum of (2 - t) = goal
      g.initial_sum = 0;
      for(std::size_t i : c.vars) g.initial_sum += 2 - P.vars[i].initial;
      R.vertex_goals.push_back(g);
    }
  }

  // Contradictory hard types: an equation that the hard values alone make impossible.
  void check_hard_vertex_types()
  {
    {
      std::vector<char> none(P.vars.size(), 0);
      std::vector<std::pair<std::size_t, int>> tmp;
      auto check = [&](const Vp_constraint& c, const std::string& where) {
        bool any_hard = false;
        for(std::size_t i : c.vars) any_hard = any_hard || P.vars[i].hard;
        if(!any_hard || forced_values(P, c, none, tmp) >= 0) return;
        std::string hv;
        for(std::size_t i : c.vars)
          if(P.vars[i].hard)
            hv += std::string(hv.empty() ? "" : ", ") + "vertex " + std::to_string(vid(slot_vertex[P.vars[i].vertex])) +
                  " on surface " + std::to_string(sid(occ[i].surface)) + " = " +
                  to_string(static_cast<Angle_type>(P.vars[i].value));
        throw Input_error("sweep verification of " + vol_name + ": contradictory hard vertex types: " + hv +
                          " make " + where + " impossible");
      };
      for(std::size_t l = 0; l < P.loops.size(); ++l)
        check(P.loops[l], "the type sum " + std::to_string(P.loops[l].goal) + " of loop " +
                              std::to_string(loop_of[l].second) + " of surface " + std::to_string(sid(loop_of[l].first)));
      for(std::size_t x = 0; x < P.vertices.size(); ++x)
        check(P.vertices[x], "the goal sum " + std::to_string(R.vertex_goals[x].goal) + " at vertex " +
                                 std::to_string(vid(slot_vertex[x])) + " (" + R.vertex_goals[x].rule + ")");
    }
  }

  // Step 5: the pigeonhole loop, then the integer program (§6). On failure the reason and the
  // conflicting entities are in R.
  bool solve_vertex_problem()
  {
    initial = P;
    bool solved = false;
    if(settings.use_pigeonhole) {
      fail = solve_pigeonhole(P);
      solved = !fail.failed();
    } else
      fail.what = "pigeonhole not run";
    if(!solved && settings.use_integer_program && verification_ip_available) {
      Verification_problem Q = initial;
      if(solve_verification_ip(Q, std::vector<char>(), std::vector<char>())) {
        P = Q;
        solved = true;
        R.used_integer_program = true;
      }
    }
    if(!solved) {
      std::string why;
      if(settings.use_integer_program && verification_ip_available) {
        Vp_failure conflict;
        if(settings.find_conflicts) conflict = find_verification_conflict(initial, fail, settings.max_conflict_solves);
        why = "Sweep verification (Shepherd et al. 2000, §2.2.1 step 5 and the §6 integer program): no vertex types meet every "
              "loop and vertex sum; " +
              std::string(conflict.what == "irreducible" ? "these conflict"
                          : conflict.failed() ? "the conflict (not minimal) includes" : "the pigeonhole loop failed at") +
              ": " + describe(conflict.failed() ? conflict : fail);
      } else {
        why = "Sweep verification (Shepherd et al. 2000, §2.2.1 step 5): the pigeonhole loop failed at " + describe(fail);
        if(!verification_ip_available) why += "; the integer program is not available (built without GLPK)";
      }
      R.sweep.reason = why + ". Set a vertex or curve type there by hand, or name other sources and targets";
      return false;
    }
    return true;
  }

  // The conflict of a failure, in words; sets R.conflict_*.
  std::string describe(const Vp_failure& f)
  {
    std::string s;
    std::set<int> surfs, verts;
    for(std::size_t l : f.loops) {
      surfs.insert(sid(loop_of[l].first));
      s += std::string(s.empty() ? "" : "; ") + "surface " + std::to_string(sid(loop_of[l].first)) + " loop " +
           std::to_string(loop_of[l].second) + " must sum to " + std::to_string(initial.loops[l].goal);
    }
    for(std::size_t x : f.vertices) {
      verts.insert(vid(slot_vertex[x]));
      for(std::size_t i : initial.vertices[x].vars) surfs.insert(sid(occ[i].surface));
      s += std::string(s.empty() ? "" : "; ") + "vertex " + std::to_string(vid(slot_vertex[x])) + " needs " +
           std::to_string(R.vertex_goals[x].goal) + " quadrilaterals over linking surfaces " +
           join_ids(R.vertex_goals[x].linking_surfaces) + " (" + R.vertex_goals[x].rule + ")";
    }
    R.conflict_surfaces.assign(surfs.begin(), surfs.end());
    R.conflict_vertices.assign(verts.begin(), verts.end());
    std::set<int> curves;
    for(Index ci = 0; ci < brep.curves.size(); ++ci) {
      const auto& c = brep.curves[ci];
      if(!find_curve(forged_cc, ci)) continue;
      if(verts.count(vid(c.source_vertex)) || verts.count(vid(c.target_vertex))) curves.insert(cid(ci));
    }
    R.conflict_curves.assign(curves.begin(), curves.end());
    return s;
  }

  // The forged classification, checked by the Table I traversal (White & Tautges 2000).
  bool check_forged_types()
  {
    std::vector<Surface_vertex_types> vts(brep.surfaces.size());
    for(Index s : order) vts[s] = angle_sc[s].vertex_types;
    for(std::size_t i = 0; i < P.vars.size(); ++i) {
      Vertex_classification& vc = vts[occ[i].surface].loops[occ[i].loop][occ[i].use];
      Verified_vertex_type out;
      out.surface = sid(occ[i].surface);
      out.vertex = vid(vc.vertex);
      out.loop = occ[i].loop;
      out.use = occ[i].use;
      out.angle = vc.angle;
      out.angle_type = vc.type;
      out.type = static_cast<Angle_type>(P.vars[i].value);
      out.firmness = P.vars[i].hard ? Firmness::HARD : Firmness::SOFT;
      out.fuzziness_change = (std::max)(0.0, P.cost(i, P.vars[i].value));
      if(out.adjusted()) ++R.adjusted_vertex_types;
      R.fuzziness_change += out.fuzziness_change;
      R.vertex_types.push_back(out);
      vc.type = out.type;
      vc.within_tolerance = true;
      vc.fuzziness = 0;
    }
    for(Index s : order) {
      vts[s].loop_sums.clear();
      for(const auto& l : vts[s].loops) {
        int sum = 0;
        for(const auto& vc : l) sum += type_value(vc.type);
        vts[s].loop_sums.push_back(sum);
      }
    }
    for(std::size_t x = 0; x < P.vertices.size(); ++x) R.vertex_goals[x].sum = 2 * int(P.vertices[x].vars.size()) - P.sum(P.vertices[x]);
    // the forged schemes of the volume's surfaces (the others stay paved: not used)
    std::vector<Surface_classification> sc(brep.surfaces.size());
    for(Index s : order) sc[s] = assign_surface_scheme(brep, s, vts[s]);
    for(Index s : order)
      if(!is_link(s)) {
        sc[s].scheme = Surface_scheme::PAVE;
        for(auto& d : sc[s].directions) d.assign(d.size(), -1);
      }
    for(Verified_surface& vs : R.surfaces) {
      Index s = brep.surface_index(vs.surface);
      if(vs.role == Sweep_role::LINKING) vs.scheme = sc[s].scheme;
    }
    std::sort(R.vertex_goals.begin(), R.vertex_goals.end(),
              [](const Vertex_goal& a, const Vertex_goal& b) { return a.vertex < b.vertex; });
    R.surface_classes = sc;
    R.curve_classes = forged_cc;
    for(Index s : order)
      if(is_link(s) && !sc[s].mappable()) {
        R.conflict_surfaces.push_back(sid(s));
        R.sweep.reason = "Sweep verification: linking surface " + std::to_string(sid(s)) + " has " +
                         std::to_string(brep.surfaces[s].loops.size()) +
                         " loops that no structured scheme covers (one outer loop and holes, or two flat loops and holes)";
        return false;
      }
    Chain_set chains = find_chains(brep, v, sc);
    Index start = invalid_index;
    for(Index s : order)
      if(role[s] == Sweep_role::SOURCE && start == invalid_index) start = s;
    Sweep_traversal tr(brep, v, sc, forged_cc, chains, tol);
    bool ok = tr.run(start);
    if(!ok) {
      R.sweep.reason = "Table I traversal with the verified types (White & Tautges, Theorem 1 / Lemma 3): " + tr.reason;
      return false;
    }
    for(Index s : order)
      if(tr.role_of(s) != role[s]) {
        R.conflict_surfaces.push_back(sid(s));
        const char* got = tr.role_of(s) == Sweep_role::NONE ? "unreached" : to_string(tr.role_of(s));
        R.sweep.reason = "Table I traversal with the verified types: surface " + std::to_string(sid(s)) + " is reached as a " +
                         got + " surface from source " + std::to_string(sid(start)) + ", but it was named " + role_name(s);
        return false;
      }
    for(Verified_surface& vs : R.surfaces)
      if(vs.role == Sweep_role::LINKING) {
        Index s = brep.surface_index(vs.surface);
        vs.layer = tr.layer_of(s);
        vs.source_side = tr.source_side_of(s);
      }
    R.ok = true;
    R.sweep.scheme = Volume_scheme::SWEEP;
    R.sweep.variety = tr.variety;
    for(Index s : order)
      (role[s] == Sweep_role::SOURCE ? R.sweep.sources : role[s] == Sweep_role::TARGET ? R.sweep.targets : R.sweep.linking)
          .push_back(sid(s));
    return true;
  }
};

// The verification of one volume with a precomputed surface classification (angle-based types).
template <class NamedParameters>
Verification_result verify_sweep_impl(const Faceted_brep& brep, Index v, const std::vector<int>& source_ids,
                                      const std::vector<int>& target_ids, const Verification_settings& settings,
                                      const std::vector<Surface_classification>& angle_sc,
                                      const std::vector<Curve_classification>& angle_cc, const NamedParameters& np)
{
  return Sweep_verifier(brep, v, settings, angle_sc, angle_cc, get_angle_tolerance(np)).run(source_ids, target_ids);
}

} // namespace internal

/// Sweep Verification of volume `v` (index into `brep.volumes`) from the surface ids the user names
/// as `sources` and `targets` (Shepherd et al. 2000, §2.2.1 steps 1-5, with the §6 integer
/// program as the backup of step 5):
/// 1. the named surfaces become sources and targets, every other surface of the volume linking;
/// 2. curve types: Side between two sources or two targets, Reversal between a source and a target,
///    End (below 180 degrees, or tangent) or Corner (above) between a non-linking and a linking
///    surface, Reversal (a degenerate source) between linking surfaces above 315 degrees;
/// 3. vertex types of every linking surface from its angles, each loop brought to its turning sum
///    (4 outer, -4 hole, 0 flat in type values) by the fuzzy_up rule;
/// 4. a goal sum per vertex over its linking surfaces (2, 4 or 6 quadrilaterals);
/// 5. the pigeonhole loop, then the integer program when it fails.
/// The forged types are finally checked by the Table I traversal (White & Tautges).
/// Throws Input_error for bad requests (a source that is not a surface of the volume, a surface
/// named both source and target, contradictory hard types), naming the ids; nothing is modified.
/// Named parameters: `angle_tolerance` (degrees, default 45).
template <class NamedParameters = CGAL::parameters::Default_named_parameters>
Verification_result verify_sweep(const Faceted_brep& brep, Index v, const std::vector<int>& sources,
                                 const std::vector<int>& targets,
                                 const Verification_settings& settings = Verification_settings(),
                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  if(v >= brep.volumes.size())
    throw Input_error("sweep verification: volume index " + std::to_string(v) + " out of range (" +
                      std::to_string(brep.volumes.size()) + " volumes)");
  // the angle-based classification of the volume's surfaces only (the others are not used)
  const double tol = get_angle_tolerance(np);
  std::vector<Surface_classification> sc(brep.surfaces.size());
  for(const auto& vs : brep.volumes[v].surfaces)
    sc[vs.surface] = assign_surface_scheme(brep, vs.surface, classify_surface_vertex_types(brep, vs.surface, tol));
  std::vector<Curve_classification> cc = classify_curve_types(brep, v, np);
  return internal::verify_sweep_impl(brep, v, sources, targets, settings, sc, cc, np);
}

} // namespace Sweep
} // namespace CGAL

#endif
