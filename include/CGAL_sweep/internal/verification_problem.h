// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_INTERNAL_VERIFICATION_PROBLEM_H
#define CGAL_SWEEP_INTERNAL_VERIFICATION_PROBLEM_H

// The combinatorial core of Sweep Verification (Shepherd et al., "Methods for multisweep
// automation", §2.2.1 steps 3 and 5): integer vertex types on the loops of the linking surfaces,
// one equation per loop (the turning sum) and one per vertex (the goal sum over the linking
// surfaces). Kept free of the B-rep so that the greedy pigeonhole loop and the integer program
// (internal/verification_ip.h) work on the same data and can be tested on their own.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep {
namespace internal {

// Type values follow Angle_type: End 1, Side 0, Corner -1, Reversal -2; the ideal angle of value
// t is 180 - 90 t degrees. The paper's "vertex type" (number of quadrilaterals) is 2 - t.
struct Vp_variable
{
  double angle = 180;     // interior angle in degrees
  int initial = 0;        // the angle-based type (classify_angle)
  int value = 0;          // current value
  int lo = -2, hi = 1;    // admissible range
  bool hard = false;      // set by the user: never changed
  std::size_t loop = 0;   // index into Verification_problem::loops
  std::size_t vertex = 0; // index into Verification_problem::vertices
};

struct Vp_constraint
{
  std::vector<std::size_t> vars;
  int goal = 0;         // required sum of the values
  bool active = true;   // false: no constraint (a vertex without a goal)
};

struct Verification_problem
{
  std::vector<Vp_variable> vars;
  std::vector<Vp_constraint> loops;     // turning sum per loop: 4 outer, -4 hole, 0 flat
  std::vector<Vp_constraint> vertices;  // goal sum per vertex, in type values: 2 n - goal(quads)
  double tolerance = 45;                // fuzzy range half-width (degrees), normalises costs

  // Fuzziness of value t for variable i: distance from the angle to t's ideal angle over the
  // tolerance (the fuzziness of classify_angle, extended to every type).
  double fuzziness(std::size_t i, int t) const
  {
    return std::abs(180.0 - 90.0 * t - vars[i].angle) / tolerance;
  }
  // How much fuzzier value t is than the angle-based type: the cost minimised by both solvers.
  double cost(std::size_t i, int t) const { return fuzziness(i, t) - fuzziness(i, vars[i].initial); }

  int sum(const Vp_constraint& c) const
  {
    int s = 0;
    for(std::size_t i : c.vars) s += vars[i].value;
    return s;
  }
  bool satisfied() const
  {
    for(const auto& c : loops)
      if(c.active && sum(c) != c.goal) return false;
    for(const auto& c : vertices)
      if(c.active && sum(c) != c.goal) return false;
    return true;
  }
  double total_cost() const
  {
    double s = 0;
    for(std::size_t i = 0; i < vars.size(); ++i) s += cost(i, vars[i].value);
    return s;
  }
};

// Outcome of one solver run: which constraints could not be met (indices into loops / vertices).
struct Vp_failure
{
  std::vector<std::size_t> loops, vertices;
  std::string what;
  bool failed() const { return !what.empty(); }
};

// Step 3 as a subroutine (Shepherd et al. 2000, §2.2.1, step 3, "fuzzy_up"): brings the sum of loop `l` to its
// goal by moving the free, unfixed variables one unit at a time, each time the one whose
// fuzziness grows least among those whose vertex goal gains most (see `rank`; with no vertex
// goals set yet, as in step 3 proper, this is the paper's rule). Returns false (values unchanged) when the goal cannot be reached.
// Moved variables are marked in `moved` when it is not null.
inline bool adjust_loop(Verification_problem& p, std::size_t l, const std::vector<char>& fixed,
                        std::vector<std::size_t>* moved = nullptr)
{
  const Vp_constraint& c = p.loops[l];
  if(!c.active) return true;
  std::vector<std::pair<std::size_t, int>> saved;
  for(std::size_t i : c.vars) saved.emplace_back(i, p.vars[i].value);
  int delta = c.goal - p.sum(c);
  while(delta != 0) {
    const int dir = delta > 0 ? 1 : -1;
    std::size_t best = std::numeric_limits<std::size_t>::max();
    double best_cost = 0;
    int best_rank = 0;
    for(std::size_t i : c.vars) {
      const Vp_variable& v = p.vars[i];
      if(fixed[i] || v.hard) continue;
      int t = v.value + dir;
      if(t < v.lo || t > v.hi) continue;
      double inc = p.cost(i, t) - p.cost(i, v.value);
      // our addition to the paper's fuzzy_up rule: a move that brings its vertex's goal sum
      // closer comes first, one that leaves it alone next, one that breaks it last
      int rank = 1;
      if(v.vertex < p.vertices.size() && p.vertices[v.vertex].active) {
        int miss = p.vertices[v.vertex].goal - p.sum(p.vertices[v.vertex]);
        rank = miss * dir > 0 ? 0 : 2;
      }
      if(best == std::numeric_limits<std::size_t>::max() || rank < best_rank ||
         (rank == best_rank && inc < best_cost - 1e-12)) {
        best = i;
        best_cost = inc;
        best_rank = rank;
      }
    }
    if(best == std::numeric_limits<std::size_t>::max()) {
      for(const auto& s : saved) p.vars[s.first].value = s.second;
      return false;
    }
    p.vars[best].value += dir;
    if(moved) moved->push_back(best);
    delta -= dir;
  }
  return true;
}

// For a constraint whose free variables can meet the goal in exactly one way, that way: all at
// their upper bound, all at their lower bound, or a single free variable. Returns 0 when not
// forced, 1 when forced (values written to `values`), -1 when the goal is out of reach.
inline int forced_values(const Verification_problem& p, const Vp_constraint& c, const std::vector<char>& fixed,
                         std::vector<std::pair<std::size_t, int>>& values)
{
  values.clear();
  int rest = c.goal, lo = 0, hi = 0;
  std::vector<std::size_t> free;
  for(std::size_t i : c.vars) {
    if(fixed[i] || p.vars[i].hard) rest -= p.vars[i].value;
    else {
      free.push_back(i);
      lo += p.vars[i].lo;
      hi += p.vars[i].hi;
    }
  }
  if(rest < lo || rest > hi) return -1;
  if(free.empty()) return 0;
  if(rest == hi) for(std::size_t i : free) values.emplace_back(i, p.vars[i].hi);
  else if(rest == lo) for(std::size_t i : free) values.emplace_back(i, p.vars[i].lo);
  else if(free.size() == 1) values.emplace_back(free[0], rest);
  else return 0;
  return 1;
}

// Step 5 of Shepherd et al. 2000, §2.2.1: the pigeonhole verification loop. Every loop first gets its turning
// sum by step 3; then, until every type is fixed, (1) surfaces whose free types are forced are
// fixed, (2) vertices whose free types are forced by the goal sum are fixed (and their loops
// rebalanced by step 3), and when neither applies the unsatisfied vertex with the least freedom
// is adjusted, trying its candidate types from the cheapest change up, each followed by step 3 on
// its loop. Adjusted types are fixed. Returns the failure (empty `what` on success).
inline Vp_failure solve_pigeonhole(Verification_problem& p)
{
  Vp_failure f;
  const std::size_t n = p.vars.size();
  std::vector<char> fixed(n, 0);
  for(std::size_t i = 0; i < n; ++i) fixed[i] = p.vars[i].hard;
  // step 3 on every loop
  for(std::size_t l = 0; l < p.loops.size(); ++l)
    if(!adjust_loop(p, l, fixed)) {
      f.loops.push_back(l);
      f.what = "loop";
      return f;
    }
  std::vector<std::pair<std::size_t, int>> values;
  auto fix_and_rebalance = [&](std::size_t i, int t) -> bool {
    int old = p.vars[i].value;
    p.vars[i].value = t;
    fixed[i] = 1;
    if(old == t) return true;
    std::vector<std::size_t> moved;
    if(!adjust_loop(p, p.vars[i].loop, fixed, &moved)) {
      p.vars[i].value = old;
      fixed[i] = 0;
      return false;
    }
    for(std::size_t m : moved) fixed[m] = 1;
    return true;
  };
  for(;;) {
    bool changed = false;
    // loop 1: surfaces (their loops) whose free types are forced
    for(std::size_t l = 0; l < p.loops.size(); ++l) {
      if(!p.loops[l].active) continue;
      int r = forced_values(p, p.loops[l], fixed, values);
      if(r < 0) {
        f.loops.push_back(l);
        f.what = "loop";
        return f;
      }
      if(r > 0)
        for(const auto& v : values) {
          // the loop sum is kept at its goal, so forced values are the current ones
          p.vars[v.first].value = v.second;
          fixed[v.first] = 1;
          changed = true;
        }
    }
    // loop 2: vertices whose free types are forced by the goal sum
    for(std::size_t x = 0; x < p.vertices.size(); ++x) {
      const Vp_constraint& c = p.vertices[x];
      if(!c.active) continue;
      int r = forced_values(p, c, fixed, values);
      if(r < 0) {
        f.vertices.push_back(x);
        f.what = "vertex";
        return f;
      }
      if(r == 0) continue;
      for(const auto& v : values) {
        if(!fix_and_rebalance(v.first, v.second)) {
          f.vertices.push_back(x);
          f.loops.push_back(p.vars[v.first].loop);
          f.what = "vertex";
          return f;
        }
        changed = true;
      }
    }
    if(changed) continue;
    // nothing forced: adjust the unsatisfied vertex with the least freedom
    std::size_t pick = std::numeric_limits<std::size_t>::max(), pick_free = 0;
    for(std::size_t x = 0; x < p.vertices.size(); ++x) {
      const Vp_constraint& c = p.vertices[x];
      if(!c.active || p.sum(c) == c.goal) continue;
      std::size_t nf = 0;
      for(std::size_t i : c.vars) nf += fixed[i] ? 0 : 1;
      if(pick == std::numeric_limits<std::size_t>::max() || nf < pick_free) {
        pick = x;
        pick_free = nf;
      }
    }
    if(pick == std::numeric_limits<std::size_t>::max()) break;  // every goal met
    const Vp_constraint& c = p.vertices[pick];
    const int dir = c.goal > p.sum(c) ? 1 : -1;
    std::vector<std::pair<double, std::size_t>> cand;
    for(std::size_t i : c.vars) {
      const Vp_variable& v = p.vars[i];
      if(fixed[i] || v.value + dir < v.lo || v.value + dir > v.hi) continue;
      cand.emplace_back(p.cost(i, v.value + dir) - p.cost(i, v.value), i);
    }
    std::sort(cand.begin(), cand.end());
    bool done = false;
    for(const auto& cd : cand)
      if(fix_and_rebalance(cd.second, p.vars[cd.second].value + dir)) {
        done = true;
        break;
      }
    if(!done) {
      f.vertices.push_back(pick);
      for(const auto& cd : cand) f.loops.push_back(p.vars[cd.second].loop);
      std::sort(f.loops.begin(), f.loops.end());
      f.loops.erase(std::unique(f.loops.begin(), f.loops.end()), f.loops.end());
      f.what = "vertex";
      return f;
    }
  }
  if(!p.satisfied()) f.what = "unsatisfied";
  return f;
}

} // namespace internal
} // namespace Sweep
} // namespace CGAL

#endif
