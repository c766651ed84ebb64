// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_INTERNAL_VERIFICATION_IP_H
#define CGAL_SWEEP_INTERNAL_VERIFICATION_IP_H

// The integer program proposed as a backup of the pigeonhole loop (Shepherd et al., "Methods for
// multisweep automation", §6 "Future directions", second paragraph): every linking-surface vertex
// type is an integer variable in [-2, 1]; each loop's turning sum and each vertex's goal sum is an
// equality; the objective is the total fuzziness added to the angle-based types,
//   minimise  sum_i ( |180 - 90 t_i - angle_i| / tol  +  eps |t_i - t0_i| ),
// linearised with one continuous variable per absolute value (both terms are convex in t_i, so
// the linearisation is exact). Solved with GLPK through CGAL::GLPK_mixed_integer_program_traits.
//
// Trap: CGAL's GLPK wrapper returns true whenever glp_intopt() returns 0, which GLPK also does
// when the relaxation is feasible but no integer solution exists (glp_mip_status() == GLP_NOFEAS).
// We therefore check every constraint on the rounded solution ourselves.

#include <CGAL_sweep/internal/verification_problem.h>

#ifdef CGAL_USE_GLPK
#include <CGAL/GLPK_mixed_integer_program_traits.h>
#endif

#include <cmath>
#include <vector>

namespace CGAL {
namespace Sweep {
namespace internal {

#ifdef CGAL_USE_GLPK
const bool verification_ip_available = true;
#else
const bool verification_ip_available = false;
#endif

// Solves the integer program on the constraints not masked out (`use_loop`, `use_vertex`; empty
// means all). On success writes the values into p.vars and returns true. Without GLPK returns
// false and sets `*error`.
inline bool solve_verification_ip(Verification_problem& p, const std::vector<char>& use_loop,
                                  const std::vector<char>& use_vertex, std::string* error = nullptr)
{
#ifndef CGAL_USE_GLPK
  (void)p; (void)use_loop; (void)use_vertex;
  if(error) *error = "the integer program needs GLPK (CGAL_USE_GLPK is not defined: link CGAL::GLPK_support)";
  return false;
#else
  typedef CGAL::GLPK_mixed_integer_program_traits<double> MIP;
  typedef MIP::Variable Variable;
  typedef MIP::Linear_constraint Constraint;
  MIP mip;
  const double eps = 1e-3;
  std::vector<Variable*> t(p.vars.size());
  MIP::Linear_objective* obj = mip.create_objective(MIP::Linear_objective::MINIMIZE);
  for(std::size_t i = 0; i < p.vars.size(); ++i) {
    const Vp_variable& v = p.vars[i];
    const double lo = v.hard ? v.value : v.lo, hi = v.hard ? v.value : v.hi;
    t[i] = mip.create_variable(Variable::INTEGER, lo, hi);
    if(v.hard) continue;
    // d >= +-(180 - 90 t - angle) / tol, e >= +-(t - t0)
    Variable* d = mip.create_variable(Variable::CONTINUOUS, 0, Variable::infinity());
    Variable* e = mip.create_variable(Variable::CONTINUOUS, 0, Variable::infinity());
    const double a = (180.0 - v.angle) / p.tolerance, b = 90.0 / p.tolerance;
    Constraint* c1 = mip.create_constraint(a, Variable::infinity());  // d + b t >= a
    c1->add_coefficient(d, 1);
    c1->add_coefficient(t[i], b);
    Constraint* c2 = mip.create_constraint(-a, Variable::infinity());  // d - b t >= -a
    c2->add_coefficient(d, 1);
    c2->add_coefficient(t[i], -b);
    Constraint* c3 = mip.create_constraint(-v.initial, Variable::infinity());  // e - t >= -t0
    c3->add_coefficient(e, 1);
    c3->add_coefficient(t[i], -1);
    Constraint* c4 = mip.create_constraint(v.initial, Variable::infinity());  // e + t >= t0
    c4->add_coefficient(e, 1);
    c4->add_coefficient(t[i], 1);
    obj->add_coefficient(d, 1);
    obj->add_coefficient(e, eps);
  }
  auto add_equalities = [&](const std::vector<Vp_constraint>& cs, const std::vector<char>& use) {
    for(std::size_t k = 0; k < cs.size(); ++k) {
      if(!cs[k].active || (!use.empty() && !use[k])) continue;
      Constraint* c = mip.create_constraint(cs[k].goal, cs[k].goal);
      // a variable can appear twice in a vertex constraint (a vertex met twice by one loop)
      std::vector<std::pair<std::size_t, int>> coeff;
      for(std::size_t i : cs[k].vars) {
        bool found = false;
        for(auto& q : coeff)
          if(q.first == i) { ++q.second; found = true; }
        if(!found) coeff.emplace_back(i, 1);
      }
      for(const auto& q : coeff) c->add_coefficient(t[q.first], q.second);
    }
  };
  add_equalities(p.loops, use_loop);
  add_equalities(p.vertices, use_vertex);
  if(!mip.solve()) {
    if(error) *error = mip.error_message();
    return false;
  }
  const std::vector<double>& x = mip.solution();
  std::vector<int> old(p.vars.size());
  for(std::size_t i = 0; i < p.vars.size(); ++i) {
    old[i] = p.vars[i].value;
    p.vars[i].value = int(std::lround(x[t[i]->index()]));
  }
  // GLPK may report success without an integer-feasible point: check every used constraint
  auto ok = [&](const std::vector<Vp_constraint>& cs, const std::vector<char>& use) {
    for(std::size_t k = 0; k < cs.size(); ++k)
      if(cs[k].active && (use.empty() || use[k]) && p.sum(cs[k]) != cs[k].goal) return false;
    return true;
  };
  bool feasible = ok(p.loops, use_loop) && ok(p.vertices, use_vertex);
  for(std::size_t i = 0; i < p.vars.size() && feasible; ++i)
    feasible = p.vars[i].value >= p.vars[i].lo && p.vars[i].value <= p.vars[i].hi;
  if(!feasible) {
    for(std::size_t i = 0; i < p.vars.size(); ++i) p.vars[i].value = old[i];
    if(error) *error = "integer program infeasible";
    return false;
  }
  return true;
#endif
}

// A small set of constraints that cannot hold together, by the deletion filter (Chinneck): drop
// each constraint in turn and keep it out when the rest stays infeasible. What remains is an
// irreducible infeasible subset when the filter runs to the end; after `max_solves` integer
// programs it stops and returns the (still infeasible, maybe not minimal) set. The candidates are
// first narrowed to the constraints sharing variables with `seed_*` (the pigeonhole failure) when
// those alone are infeasible.
inline Vp_failure find_verification_conflict(const Verification_problem& p0, const Vp_failure& seed,
                                             std::size_t max_solves = 400)
{
  Vp_failure f;
  Verification_problem p = p0;
  std::vector<char> use_loop(p.loops.size(), 1), use_vertex(p.vertices.size(), 1);
  std::size_t solves = 0;
  auto infeasible = [&]() {
    ++solves;
    Verification_problem q = p;
    return !solve_verification_ip(q, use_loop, use_vertex);
  };
  if(!verification_ip_available || !infeasible()) return f;
  // neighbourhood of the seed: constraints touching the variables of the seed constraints, grown
  // twice; if that is already infeasible, filter only inside it
  if(!seed.loops.empty() || !seed.vertices.empty()) {
    std::vector<char> nl(p.loops.size(), 0), nv(p.vertices.size(), 0);
    for(std::size_t l : seed.loops) nl[l] = 1;
    for(std::size_t x : seed.vertices) nv[x] = 1;
    for(int round = 0; round < 2; ++round) {
      std::vector<char> var(p.vars.size(), 0);
      for(std::size_t l = 0; l < nl.size(); ++l)
        if(nl[l]) for(std::size_t i : p.loops[l].vars) var[i] = 1;
      for(std::size_t x = 0; x < nv.size(); ++x)
        if(nv[x]) for(std::size_t i : p.vertices[x].vars) var[i] = 1;
      for(std::size_t i = 0; i < var.size(); ++i)
        if(var[i]) { nl[p.vars[i].loop] = 1; nv[p.vars[i].vertex] = 1; }
    }
    std::vector<char> sl = use_loop, sv = use_vertex;
    use_loop = nl;
    use_vertex = nv;
    if(!infeasible()) { use_loop = sl; use_vertex = sv; }
  }
  for(std::size_t l = 0; l < use_loop.size() && solves < max_solves; ++l) {
    if(!use_loop[l]) continue;
    use_loop[l] = 0;
    if(!infeasible()) use_loop[l] = 1;
  }
  for(std::size_t x = 0; x < use_vertex.size() && solves < max_solves; ++x) {
    if(!use_vertex[x]) continue;
    use_vertex[x] = 0;
    if(!infeasible()) use_vertex[x] = 1;
  }
  for(std::size_t l = 0; l < use_loop.size(); ++l)
    if(use_loop[l] && p.loops[l].active) f.loops.push_back(l);
  for(std::size_t x = 0; x < use_vertex.size(); ++x)
    if(use_vertex[x] && p.vertices[x].active) f.vertices.push_back(x);
  f.what = solves < max_solves ? "irreducible" : "not minimal";
  return f;
}

} // namespace internal
} // namespace Sweep
} // namespace CGAL

#endif
