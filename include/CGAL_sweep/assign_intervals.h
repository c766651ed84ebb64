// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_ASSIGN_INTERVALS_H
#define CGAL_SWEEP_ASSIGN_INTERVALS_H

/// \file assign_intervals.h
/// Interval assignment: the number of mesh edges on every curve of a model (or assembly), from one
/// integer program over all curves, so that every surface can be meshed by its scheme and every
/// sweep can be swept (White & Tautges 2000, §2 "Map", "Submap", "Link"; Shepherd et al. 2000, §6
/// names interval matching after forging as future work).
///
/// Variables: one integer n_c >= 1 per curve; one integer per periodic surface (the intervals
/// across it, from one loop to the other); an integer half-sum per loop of a paved surface; a
/// continuous "level" per vertex of every sweep (how many layers above the sweep's first layer).
/// Constraints, grouped by the entity they come from (for the conflict report):
///  - map and submap surfaces: on every loop, for i and for j, the + side sum equals the - side
///    sum (a loop closes in the (i, j) space of White & Tautges, Figure 3; for a map this is
///    "opposite sides equal");
///  - periodic surfaces: the two loops have equal sums;
///  - paved surfaces: every loop even (the all-quad mesher of mesh_source_surfaces.h needs each
///    loop even, which implies the boundary total even) and at least 6;
///  - sweeps: the vertices of a source or target are on one level; along every linking surface the
///    sweep-direction curves climb from the source side to the target side, so every linking chain
///    between a source and a target has the same count;
///  - hard counts (user): n_c = N.
/// Objective: the weighted relative deviation sum_c |n_c - g_c| / g_c from the goals
/// g_c = length_c / size, linearised with one continuous variable per absolute value.
///
/// The integer program splits into independent components (curves tied by constraints); each is
/// solved with GLPK (branch and cut, `glp_intopt`). An infeasible component is reduced to an
/// irreducible set of conflicting constraint groups by a deletion filter (Chinneck), reported as
/// surfaces, sweeps (volume + linking surface) and hard counts.

#include <CGAL_sweep/detect_sweep.h>
#include <CGAL_sweep/internal/union_find.h>

#ifdef CGAL_USE_GLPK
#include <glpk.h>
#endif

#include <algorithm>
#include <cmath>
#include <limits>
#include <array>
#include <map>
#include <set>
#include <numeric>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep {

/// Options of assign_intervals().
struct Interval_options
{
  /// Target mesh size; 0 = default_mesh_size(brep) (a twentieth of the bounding-box diagonal).
  double size = 0;
  /// Hard interval counts: curve id -> count (`sweep_mesh --intervals CURVE=N`).
  std::map<int, int> hard_counts;
  /// Add the constraints of sweeps (every variety); false: surfaces only.
  bool sweep_constraints = true;
  /// Only the sweeps of one-to-one volumes (the ones meshed in this stage).
  bool one_to_one_only = false;
  /// Objective cost of an odd side (the curves between two corners, angle off 180 degrees by more
  /// than 30) on a paved or submapped surface: the all-quad mesher puts every other boundary node on
  /// a coarse polygon, and an odd side leaves a corner off it. A soft constraint: 0 disables it.
  double odd_side_cost = 0.5;
  /// Seconds GLPK may spend on one component; the best solution found by then is kept (a
  /// component without any solution by then is reported as such, without a conflict search).
  double time_limit = 0.5;
  /// Make every curve of a paved loop even instead of each loop even (stronger, but without the
  /// loop parity the program is nearly totally unimodular and solves at once). Set automatically
  /// for a retry when a component finds no solution within the time limit.
  bool even_paved_curves = false;
  /// Integer programs the deletion filter may solve per infeasible component.
  std::size_t max_conflict_solves = 300;
};

/// Result of assign_intervals().
struct Interval_assignment
{
  bool feasible = false;
  double size = 0;                  ///< the target size used
  std::vector<int> curve_intervals; ///< by curve index (0 where infeasible)
  std::vector<double> curve_goals;  ///< length / size, by curve index
  std::vector<double> curve_lengths;
  std::vector<int> surface_layers;  ///< by surface index: intervals across a periodic surface, else 0
  /// When infeasible: an irreducible (or, after max_conflict_solves, a small) set of conflicting
  /// constraint groups: surfaces (their scheme), sweeps (volume id, linking or cap surface id) and
  /// hard counts (curve ids).
  std::vector<int> conflict_surfaces;
  std::vector<std::pair<int, int>> conflict_sweeps;
  std::vector<int> conflict_curves;
  std::string message;
  std::size_t number_of_variables = 0, number_of_constraints = 0, number_of_components = 0;

  int intervals(const Faceted_brep& brep, int curve_id) const
  {
    Index c = brep.curve_index(curve_id);
    return c == invalid_index || c >= curve_intervals.size() ? 0 : curve_intervals[c];
  }
};

/// Default mesh size of a model: its bounding-box diagonal / 20.
inline double default_mesh_size(const Faceted_brep& brep)
{
  if(brep.points.empty()) return 1;
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for(const auto& p : brep.points)
    for(int k = 0; k < 3; ++k) { lo[k] = (std::min)(lo[k], p[k]); hi[k] = (std::max)(hi[k], p[k]); }
  double d = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
  return d > 0 ? d / 20 : 1;
}

/// Length of a curve's polyline.
inline double curve_length(const Faceted_brep& brep, Index c)
{
  const auto& n = brep.curves[c].nodes;
  double l = 0;
  for(std::size_t k = 0; k + 1 < n.size(); ++k) l += std::sqrt(CGAL::squared_distance(brep.points[n[k]], brep.points[n[k + 1]]));
  return l;
}

namespace internal {

// The integer program in a solver-neutral form.
struct Iv_program
{
  enum Group_kind { SURFACE = 0, SWEEP = 1, HARD = 2 };
  struct Var { double lo, hi; bool integer; double goal; double cost; };  // goal < 0: no goal; cost: linear objective
  struct Row { std::vector<std::pair<std::size_t, double>> terms; double lo, hi; std::size_t group; };
  struct Group { Group_kind kind; int a, b; };  // SURFACE: surface id; SWEEP: volume id, surface id; HARD: curve id
  std::vector<Var> vars;
  std::vector<Row> rows;
  std::vector<Group> groups;

  std::size_t add_var(double lo, double hi, bool integer, double goal = -1, double cost = 0)
  {
    vars.push_back(Var{lo, hi, integer, goal, cost});
    return vars.size() - 1;
  }
  std::size_t add_group(Group_kind k, int a, int b = 0)
  {
    groups.push_back(Group{k, a, b});
    return groups.size() - 1;
  }
  Row& add_row(double lo, double hi, std::size_t group)
  {
    rows.push_back(Row{{}, lo, hi, group});
    return rows.back();
  }
};

// Solves the component given by `vars` / `rows` with the groups flagged in `off` disabled.
// Hard groups that are off relax their variable to [1, inf). Writes the values on success.
inline bool solve_iv_component(const Iv_program& P, const std::vector<std::size_t>& vars, const std::vector<std::size_t>& rows,
                               const std::vector<char>& off, const std::vector<std::size_t>& hard_group_of_var,
                               std::vector<double>& value, double gap = 0.02, bool* timed_out = nullptr,
                               double time_limit = 10)
{
#ifndef CGAL_USE_GLPK
  (void)P; (void)vars; (void)rows; (void)off; (void)hard_group_of_var; (void)value; (void)gap; (void)timed_out; (void)time_limit;
  return false;
#else
  glp_term_out(GLP_OFF);
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MIN);
  std::map<std::size_t, int> col;  // program var -> GLPK column (1-based)
  std::size_t ngoal = 0;
  for(std::size_t v : vars) if(P.vars[v].goal >= 0) ++ngoal;
  const int ncols = int(vars.size() + ngoal);
  glp_add_cols(lp, ncols);
  auto set_bounds = [&](int j, double lo, double hi) {
    const bool flo = lo > -1e300, fhi = hi < 1e300;
    if(flo && fhi) glp_set_col_bnds(lp, j, lo == hi ? GLP_FX : GLP_DB, lo, hi);
    else if(flo) glp_set_col_bnds(lp, j, GLP_LO, lo, 0);
    else if(fhi) glp_set_col_bnds(lp, j, GLP_UP, 0, hi);
    else glp_set_col_bnds(lp, j, GLP_FR, 0, 0);
  };
  int j = 0;
  for(std::size_t v : vars) {
    col[v] = ++j;
    double lo = P.vars[v].lo, hi = P.vars[v].hi;
    if(hard_group_of_var[v] != std::size_t(-1) && off[hard_group_of_var[v]]) { lo = 1; hi = 1e301; }
    set_bounds(j, lo, hi);
    if(P.vars[v].integer) glp_set_col_kind(lp, j, GLP_IV);
    if(P.vars[v].cost != 0) glp_set_obj_coef(lp, j, P.vars[v].cost);
  }
  // deviation variables d >= |x - g|, objective d / g
  std::vector<int> ia(1, 0), ja(1, 0);
  std::vector<double> ar(1, 0);
  std::vector<std::array<double, 3>> dev_rows;  // (x col, d col, g)
  for(std::size_t v : vars) {
    const double g = P.vars[v].goal;
    if(g < 0) continue;
    ++j;
    glp_set_col_bnds(lp, j, GLP_LO, 0, 0);
    glp_set_obj_coef(lp, j, 1.0 / (std::max)(g, 1e-3));
    dev_rows.push_back({double(col[v]), double(j), g});
  }
  int nrows = 0;
  for(std::size_t r : rows) if(!off[P.rows[r].group]) ++nrows;
  nrows += int(2 * dev_rows.size());
  if(nrows > 0) glp_add_rows(lp, nrows);
  int i = 0;
  for(std::size_t r : rows) {
    const Iv_program::Row& R = P.rows[r];
    if(off[R.group]) continue;
    ++i;
    const bool flo = R.lo > -1e300, fhi = R.hi < 1e300;
    if(flo && fhi) glp_set_row_bnds(lp, i, R.lo == R.hi ? GLP_FX : GLP_DB, R.lo, R.hi);
    else if(flo) glp_set_row_bnds(lp, i, GLP_LO, R.lo, 0);
    else glp_set_row_bnds(lp, i, GLP_UP, 0, R.hi);
    // merge repeated variables
    std::map<int, double> t;
    for(const auto& q : R.terms) t[col[q.first]] += q.second;
    for(const auto& q : t)
      if(q.second != 0) { ia.push_back(i); ja.push_back(q.first); ar.push_back(q.second); }
  }
  for(const auto& d : dev_rows) {
    // d - x >= -g ; d + x >= g
    ++i;
    glp_set_row_bnds(lp, i, GLP_LO, -d[2], 0);
    ia.push_back(i); ja.push_back(int(d[1])); ar.push_back(1);
    ia.push_back(i); ja.push_back(int(d[0])); ar.push_back(-1);
    ++i;
    glp_set_row_bnds(lp, i, GLP_LO, d[2], 0);
    ia.push_back(i); ja.push_back(int(d[1])); ar.push_back(1);
    ia.push_back(i); ja.push_back(int(d[0])); ar.push_back(1);
  }
  glp_load_matrix(lp, int(ia.size() - 1), ia.data(), ja.data(), ar.data());
  glp_iocp parm;
  glp_init_iocp(&parm);
  parm.presolve = GLP_ON;
  parm.msg_lev = GLP_MSG_OFF;
  // the parity variables make the branch and bound long on large assemblies while a solution
  // within a few percent of the optimum is found at once: accept a 2 % gap, with the feasibility
  // pump and cuts; a time limit per component (the best solution found by then is kept)
  parm.mip_gap = gap;
  parm.fp_heur = GLP_ON;
  parm.gmi_cuts = GLP_ON;
  parm.mir_cuts = GLP_ON;
  parm.tm_lim = int(1000 * time_limit);
  int ret = glp_intopt(lp, &parm);
  int st = glp_mip_status(lp);
  bool ok = (ret == 0 || ret == GLP_ETMLIM || ret == GLP_EMIPGAP) && (st == GLP_OPT || st == GLP_FEAS);
  if(timed_out) *timed_out = ret == GLP_ETMLIM && !ok;
  if(ok) {
    for(std::size_t v : vars) {
      double x = glp_mip_col_val(lp, col[v]);
      value[v] = P.vars[v].integer ? std::round(x) : x;
    }
    // GLPK may report success on a relaxation only: check every enabled row
    for(std::size_t r : rows) {
      const Iv_program::Row& R = P.rows[r];
      if(off[R.group]) continue;
      double s = 0;
      for(const auto& q : R.terms) s += q.second * value[q.first];
      if(s < R.lo - 1e-6 || s > R.hi + 1e-6) { ok = false; break; }
    }
  }
  glp_delete_prob(lp);
  return ok;
#endif
}

} // namespace internal

/// Assigns the number of intervals of every curve of `brep` (see the file comment for the integer
/// program). `det` gives the surface schemes and the sweeps (take `Assembly_detection::detection`
/// for assemblies: aligned sources and targets). Needs GLPK (`CGAL_USE_GLPK`); without it every
/// count is its rounded goal and `feasible` says whether the constraints hold.
inline Interval_assignment assign_intervals(const Faceted_brep& brep, const Detection_result& det,
                                            const Interval_options& opt = Interval_options())
{
  typedef internal::Iv_program P_t;
  Interval_assignment r;
  r.size = opt.size > 0 ? opt.size : default_mesh_size(brep);
  const std::size_t nc = brep.curves.size(), ns = brep.surfaces.size();
  P_t P;
  r.curve_goals.resize(nc);
  r.curve_lengths.resize(nc);
  std::vector<std::size_t> hard_group_of_var;
  for(Index c = 0; c < nc; ++c) {
    r.curve_lengths[c] = curve_length(brep, c);
    r.curve_goals[c] = (std::max)(r.curve_lengths[c] / r.size, 1.0);
    P.add_var(1, 1e301, true, r.curve_goals[c]);
  }
  hard_group_of_var.assign(nc, std::size_t(-1));
  for(const auto& h : opt.hard_counts) {
    Index c = brep.curve_index(h.first);
    if(c == invalid_index) throw Input_error("--intervals: curve " + std::to_string(h.first) + " does not exist", brep.source_name);
    if(h.second < 1) throw Input_error("--intervals: curve " + std::to_string(h.first) + " needs at least 1 interval", brep.source_name);
    P.vars[c].lo = P.vars[c].hi = h.second;
    hard_group_of_var[c] = P.add_group(P_t::HARD, h.first);
  }
  // loop helpers
  auto loop_end_vertex = [&](const Faceted_brep::Loop& L, std::size_t k) {
    return L.uses[(k + 1) % L.uses.size()].start_vertex;
  };
  std::vector<std::size_t> periodic_var(ns, std::size_t(-1));
  auto loop_distance = [&](Index s) {
    // mean distance across the surface between its two loops: its area over the mean length of
    // the loops, exact for a surface swept by a loop of constant length along a path (Pappus:
    // cylinder, cone frustum, annulus, torus sector, bent tube). A straight-line distance between
    // the loops is far too short on a bent tube, whose end loops can be close in space.
    const auto& S = brep.surfaces[s];
    double area = 0, len = 0;
    for(Index t : S.triangles) {
      const auto& tr = brep.triangles[t];
      area += std::sqrt(CGAL::squared_area(brep.points[tr[0]], brep.points[tr[1]], brep.points[tr[2]]));
    }
    for(int l = 0; l < 2; ++l)
      for(const auto& u : S.loops[l].uses) len += r.curve_lengths[u.curve];
    return len > 0 ? area / (len / 2) : 0.0;
  };
  // surface constraints
  std::vector<std::size_t> surface_group(ns, 0);
  for(Index s = 0; s < ns; ++s) {
    const auto& S = brep.surfaces[s];
    const Surface_classification& sc = det.surfaces[s];
    const std::size_t g = P.add_group(P_t::SURFACE, S.id);
    surface_group[s] = g;
    if(S.loops.empty()) continue;
    if(sc.scheme == Surface_scheme::MAP || sc.scheme == Surface_scheme::SUBMAP) {
      for(Index l = 0; l < S.loops.size(); ++l)
        for(int p = 0; p < 2; ++p) {
          P_t::Row& row = P.add_row(0, 0, g);
          for(std::size_t k = 0; k < S.loops[l].uses.size(); ++k) {
            int d = sc.directions[l][k];
            if(d == p) row.terms.emplace_back(S.loops[l].uses[k].curve, 1.0);
            else if(d == p + 2) row.terms.emplace_back(S.loops[l].uses[k].curve, -1.0);
          }
          if(row.terms.empty()) P.rows.pop_back();
        }
    } else if(sc.scheme == Surface_scheme::PERIODIC && S.loops.size() == 2) {
      P_t::Row& row = P.add_row(0, 0, g);
      for(int l = 0; l < 2; ++l)
        for(const auto& u : S.loops[l].uses) row.terms.emplace_back(u.curve, l ? -1.0 : 1.0);
      for(int l = 0; l < 2; ++l) {
        P_t::Row& lb = P.add_row(3, 1e301, g);
        for(const auto& u : S.loops[l].uses) lb.terms.emplace_back(u.curve, 1.0);
      }
      periodic_var[s] = P.add_var(1, 1e301, true, (std::max)(1.0, loop_distance(s) / r.size));
      hard_group_of_var.push_back(std::size_t(-1));
    } else {  // paved; also a periodic surface with holes, which the structured mesher does not mesh
      for(const auto& L : S.loops) {
        if(opt.even_paved_curves)
          for(const auto& u : L.uses) {
            std::size_t k = P.add_var(0, 1e301, true);
            hard_group_of_var.push_back(std::size_t(-1));
            P_t::Row& row = P.add_row(0, 0, g);
            row.terms.emplace_back(u.curve, 1.0);
            row.terms.emplace_back(k, -2.0);
          }
        else {
          std::size_t k = P.add_var(0, 1e301, true);
          hard_group_of_var.push_back(std::size_t(-1));
          P_t::Row& row = P.add_row(0, 0, g);
          for(const auto& u : L.uses) row.terms.emplace_back(u.curve, 1.0);
          row.terms.emplace_back(k, -2.0);
        }
        P_t::Row& lb = P.add_row(6, 1e301, g);
        for(const auto& u : L.uses) lb.terms.emplace_back(u.curve, 1.0);
      }
    }
  }
  // soft: even sides between corners on the surfaces the all-quad mesher meshes
  if(opt.odd_side_cost > 0 && !opt.even_paved_curves)
    for(Index s = 0; s < ns; ++s) {
      const Surface_scheme sch = det.surfaces[s].scheme;
      if(sch != Surface_scheme::PAVE && sch != Surface_scheme::SUBMAP) continue;
      const std::size_t g = surface_group[s];
      for(const auto& L : brep.surfaces[s].loops) {
        std::vector<std::size_t> corners;
        for(std::size_t k = 0; k < L.uses.size(); ++k)
          if(std::abs(L.uses[k].start_angle - 180) > 30) corners.push_back(k);
        if(corners.size() < 2) continue;
        for(std::size_t c = 0; c < corners.size(); ++c) {
          const std::size_t b = corners[c], e = corners[(c + 1) % corners.size()];
          P_t::Row& row = P.add_row(0, 0, g);
          for(std::size_t k = b; k != e; k = (k + 1) % L.uses.size()) row.terms.emplace_back(L.uses[k].curve, 1.0);
          std::size_t half = P.add_var(0, 1e301, true);
          std::size_t odd = P.add_var(0, 1, true, -1, opt.odd_side_cost);
          hard_group_of_var.push_back(std::size_t(-1));
          hard_group_of_var.push_back(std::size_t(-1));
          P.rows.back().terms.emplace_back(half, -2.0);
          P.rows.back().terms.emplace_back(odd, -1.0);
        }
      }
    }
  // sweep constraints: levels
  if(opt.sweep_constraints)
    for(const Volume_detection& vd : det.volumes) {
      const Sweep_scheme& sw = vd.sweep;
      if(!sw.has_sweep()) continue;
      if(opt.one_to_one_only && sw.variety != Sweep_variety::ONE_TO_ONE) continue;
      std::map<Index, std::size_t> level;  // vertex -> var
      auto lv = [&](Index v) {
        auto it = level.find(v);
        if(it != level.end()) return it->second;
        std::size_t x = P.add_var(-1e302, 1e301, false);
        hard_group_of_var.push_back(std::size_t(-1));
        level[v] = x;
        return x;
      };
      std::vector<char> on_source(nc, 0), on_target(nc, 0);
      for(int pass = 0; pass < 2; ++pass)
        for(int id : pass ? sw.targets : sw.sources) {
          Index s = brep.surface_index(id);
          const std::size_t g = P.add_group(P_t::SWEEP, sw.volume, id);
          std::size_t cap = P.add_var(-1e302, 1e301, false);
          hard_group_of_var.push_back(std::size_t(-1));
          for(const auto& L : brep.surfaces[s].loops)
            for(const auto& u : L.uses) {
              (pass ? on_target : on_source)[u.curve] = 1;
              P_t::Row& row = P.add_row(0, 0, g);
              row.terms.emplace_back(lv(u.start_vertex), 1.0);
              row.terms.emplace_back(cap, -1.0);
            }
        }
      for(int id : sw.linking) {
        Index s = brep.surface_index(id);
        const auto& S = brep.surfaces[s];
        const Surface_classification& sc = det.surfaces[s];
        const std::size_t g = P.add_group(P_t::SWEEP, sw.volume, id);
        if(sc.scheme == Surface_scheme::MAP || sc.scheme == Surface_scheme::SUBMAP) {
          int p = -1, ds = -1;
          bool consistent = true;
          for(Index l = 0; l < S.loops.size(); ++l)
            for(std::size_t k = 0; k < S.loops[l].uses.size(); ++k) {
              Index c = S.loops[l].uses[k].curve;
              int d = sc.directions[l][k];
              if(d < 0 || (!on_source[c] && !on_target[c])) continue;
              int side = on_source[c] ? d : (d + 2) % 4;
              if(p < 0) { p = d % 2; ds = side; }
              else if(p != d % 2 || ds != side) consistent = false;
            }
          if(p < 0 || !consistent) continue;  // a stacked linking surface, or both sides on sources (multisweep)
          const int q = 1 - p;
          const double sigma = ((p == 0 && ds == 0) || (p == 1 && ds == 3)) ? 1.0 : -1.0;
          for(Index l = 0; l < S.loops.size(); ++l)
            for(std::size_t k = 0; k < S.loops[l].uses.size(); ++k) {
              int d = sc.directions[l][k];
              if(d < 0 || d % 2 != q) continue;
              const auto& u = S.loops[l].uses[k];
              P_t::Row& row = P.add_row(0, 0, g);
              row.terms.emplace_back(lv(loop_end_vertex(S.loops[l], k)), 1.0);
              row.terms.emplace_back(lv(u.start_vertex), -1.0);
              row.terms.emplace_back(u.curve, d == q ? -sigma : sigma);
            }
        } else if(sc.scheme == Surface_scheme::PERIODIC && periodic_var[s] != std::size_t(-1)) {
          int near_loop = -1;
          bool consistent = true;
          for(int l = 0; l < 2; ++l)
            for(const auto& u : S.loops[l].uses) {
              if(!on_source[u.curve] && !on_target[u.curve]) continue;
              int nl = on_source[u.curve] ? l : 1 - l;
              if(near_loop < 0) near_loop = nl;
              else if(near_loop != nl) consistent = false;
            }
          if(near_loop < 0 || !consistent) continue;
          const auto& Ln = S.loops[near_loop];
          const auto& Lf = S.loops[1 - near_loop];
          std::size_t base = lv(Ln.uses[0].start_vertex);
          for(std::size_t k = 1; k < Ln.uses.size(); ++k) {
            P_t::Row& row = P.add_row(0, 0, g);
            row.terms.emplace_back(lv(Ln.uses[k].start_vertex), 1.0);
            row.terms.emplace_back(base, -1.0);
          }
          for(const auto& u : Lf.uses) {
            P_t::Row& row = P.add_row(0, 0, g);
            row.terms.emplace_back(lv(u.start_vertex), 1.0);
            row.terms.emplace_back(base, -1.0);
            row.terms.emplace_back(periodic_var[s], -1.0);
          }
        }
      }
    }
  r.number_of_variables = P.vars.size();
  r.number_of_constraints = P.rows.size();
  // components by union-find over the rows
  const std::size_t nv = P.vars.size();
  internal::Union_find components(nv);
  auto find = [&](std::size_t x) { return components.find(x); };
  for(const auto& R : P.rows)
    for(std::size_t t = 1; t < R.terms.size(); ++t) components.unite(R.terms[0].first, R.terms[t].first);
  std::vector<std::size_t> comp_of(nv, std::size_t(-1));
  std::vector<std::vector<std::size_t>> comp_vars, comp_rows;
  for(std::size_t v = 0; v < nv; ++v) {
    std::size_t root = find(v);
    if(comp_of[root] == std::size_t(-1)) {
      comp_of[root] = comp_vars.size();
      comp_vars.emplace_back();
      comp_rows.emplace_back();
    }
    comp_of[v] = comp_of[root];
    comp_vars[comp_of[v]].push_back(v);
  }
  for(std::size_t k = 0; k < P.rows.size(); ++k)
    if(!P.rows[k].terms.empty()) comp_rows[comp_of[P.rows[k].terms[0].first]].push_back(k);
  r.number_of_components = comp_vars.size();
  std::vector<double> value(nv, 0);
  std::vector<char> off(P.groups.size(), 0);
  bool all_ok = true;
  std::set<std::size_t> conflict_groups;
  for(std::size_t k = 0; k < comp_vars.size(); ++k) {
    if(comp_rows[k].empty()) {
      for(std::size_t v : comp_vars[k]) {
        const auto& V = P.vars[v];
        double x = V.goal >= 0 ? std::round(V.goal) : 0;
        value[v] = (std::min)(V.hi, (std::max)(V.lo, x));
      }
      continue;
    }
#ifndef CGAL_USE_GLPK
    all_ok = false;
    r.message = "interval assignment needs GLPK (CGAL_USE_GLPK is not defined: link CGAL::GLPK_support)";
    break;
#else
    bool timed_out = false;
    if(internal::solve_iv_component(P, comp_vars[k], comp_rows[k], off, hard_group_of_var, value, 0.02, &timed_out, opt.time_limit)) continue;
    all_ok = false;
    if(timed_out) {
      if(!opt.even_paved_curves) {
        Interval_options o2 = opt;
        o2.even_paved_curves = true;
        o2.time_limit = (std::max)(opt.time_limit, 10.0);
        Interval_assignment r2 = assign_intervals(brep, det, o2);
        r2.message = "no solution within the time limit with even paved loops; solved with even curves on paved "
                     "loops" + (r2.message.empty() ? std::string() : ": " + r2.message);
        return r2;
      }
      r.message = "the integer program found no solution within its time limit (" + std::to_string(comp_vars[k].size()) +
                  " variables in one component)";
      break;
    }
    // deletion filter over the groups of this component
    std::vector<std::size_t> groups;
    for(std::size_t rr : comp_rows[k]) groups.push_back(P.rows[rr].group);
    for(std::size_t v : comp_vars[k])
      if(hard_group_of_var[v] != std::size_t(-1)) groups.push_back(hard_group_of_var[v]);
    std::sort(groups.begin(), groups.end());
    groups.erase(std::unique(groups.begin(), groups.end()), groups.end());
    // the filter keeps an irreducible set that depends on the order of deletion: run it forwards
    // and backwards and keep the smaller set
    std::vector<double> tmp(nv, 0);
    std::size_t solves = 0;
    std::vector<std::size_t> best_set;
    for(int pass = 0; pass < 2; ++pass) {
      std::vector<char> toff(P.groups.size(), 0);
      std::vector<std::size_t> order = groups;
      if(pass) std::reverse(order.begin(), order.end());
      for(std::size_t g : order) {
        if(solves >= opt.max_conflict_solves) break;
        toff[g] = 1;
        ++solves;
        if(internal::solve_iv_component(P, comp_vars[k], comp_rows[k], toff, hard_group_of_var, tmp)) toff[g] = 0;
      }
      std::vector<std::size_t> set;
      for(std::size_t g : groups)
        if(!toff[g]) set.push_back(g);
      if(pass == 0 || set.size() < best_set.size()) best_set = set;
    }
    conflict_groups.insert(best_set.begin(), best_set.end());
#endif
  }
  r.curve_intervals.assign(nc, 0);
  r.surface_layers.assign(ns, 0);
  r.feasible = all_ok;
  if(all_ok) {
    for(Index c = 0; c < nc; ++c) r.curve_intervals[c] = int(std::lround(value[c]));
    for(Index s = 0; s < ns; ++s)
      if(periodic_var[s] != std::size_t(-1)) r.surface_layers[s] = int(std::lround(value[periodic_var[s]]));
    return r;
  }
  for(std::size_t g : conflict_groups) {
    const auto& G = P.groups[g];
    if(G.kind == P_t::SURFACE) r.conflict_surfaces.push_back(G.a);
    else if(G.kind == P_t::SWEEP) r.conflict_sweeps.emplace_back(G.a, G.b);
    else r.conflict_curves.push_back(G.a);
  }
  if(r.message.empty()) {
    std::ostringstream os;
    os << "no interval assignment satisfies these constraints together:";
    for(int s : r.conflict_surfaces) {
      Index si = brep.surface_index(s);
      os << " surface " << s << " (" << to_string(det.surfaces[si].scheme) << ")";
    }
    for(const auto& w : r.conflict_sweeps) os << " sweep of volume " << w.first << " across surface " << w.second << ";";
    for(int c : r.conflict_curves) os << " hard count on curve " << c << ";";
    r.message = os.str();
  }
  return r;
}

} // namespace Sweep
} // namespace CGAL

#endif
