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
///    "opposite sides equal"); on a submapped loop, the lattice polygon walked from the counts must
///    also be simple (Whiteley, White, Benzley & Blacker 1996): every two parallel sides that face
///    each other, across the inside or across a notch outside, in the loop walked with the goal
///    lengths stay at least one interval apart in the same order (facing_lattice_sides(): a partial
///    sum of the perpendicular sides' signed counts >= 1). These rows are a group of their own per
///    surface and are added only to components whose solution without them has a submapped loop
///    that touches itself (then solved again), so the solutions that are already simple do not
///    change;
///  - periodic surfaces: the two flat loops have equal sums; a hole of a periodic surface (a loop
///    of holes summing to -4, Shepherd et al. 2000, §2.2.1) closes in (i, j) space like a submapped
///    loop, is narrower than the flat loops and lies strictly between them: its row (the lattice j
///    of its first vertex, an integer variable with the goal of its place along the axis between
///    the flat loops) and the j walked along it stay within 1 .. layers - 1. The angles about the
///    axis of the loops' vertices cut a periodic surface into sectors, one integer count each, and
///    every curve along i is the sum of the sectors it spans (internal::periodic_hole_sectors(),
///    Interval_options::hole_columns; a group of its own, dropped where its component has no
///    solution with it), so that the columns stand at the windows' vertices; the points where the
///    outlines of two walls of a multisweep cross, seen along the sweep, cut both walls too, and
///    every arc of their loops between two such points is even (Interval_assignment::crossing_nodes),
///    and where two walls cross at two points every pair of their arcs has at least 6;
///  - mapped walls of a multisweep whose outline crosses another wall's (a side of a pocket over a
///    hole from the other side): their two flat sides are cut at the crossing points into sectors
///    with one count each (internal::mapped_wall_sectors()), and every arc of a cap's loop between
///    two successive such points, across the curves of several walls, is even;
///  - a wall whose outline passes within a quarter of an interval of a vertex of another wall's
///    outline without crossing it (a hole's circle by a pocket's corner) is cut at its point
///    nearest the vertex as at a crossing point, without the even arcs (internal::Wall_near_point;
///    all of a wall's near points are dropped where one of them does not fit its other breaks);
///  - paved surfaces: every loop even (the all-quad mesher of mesh_source_surfaces.h needs each
///    loop even, which implies the boundary total even) and at least 6;
///  - a cap of a multisweep that bounds no other volume: the rows of a paved surface instead of
///    its scheme's (the imprinting meshes it, the faces of its arrangement paved);
///  - the caps of a multisweep, whatever their scheme: every loop at least 6 (its loops are
///    imprinted onto the other caps, where a small one, a pocket's 1 x 1 floor, becomes a hole of a
///    face of the arrangement that the all-quad mesher meets; a hole of 4 nodes folds its quads);
///    a group of its own per cap, enabled only where the solution without it has a loop below 6, and
///    dropped (before the sector columns) where its component has no solution with it;
///  - sweeps: the vertices of a source or target are on one level; along every linking surface the
///    sweep-direction curves climb from the source side to the target side, so every linking chain
///    between a source and a target has the same count (in a multisweep also a wall between two
///    caps facing the same way, a counterbore's, climbing along the sweep direction); the caps of
///    a many-to-one or many-to-many sweep keep the order of their heights (a cap wholly beyond
///    another along the sweep is at least one level further; dropped after the sector columns
///    where its component has no solution with it);
///  - hard counts (user): n_c = N.
/// After the solve, the straight curves along the sweep of a multisweep's walls are cut at the
/// heights of the caps' levels they pass (Interval_assignment::curve_pieces), one piece per pair
/// of successive levels with their difference as its count.
/// Objective: the weighted relative deviation sum_c |n_c - g_c| / g_c from the goals
/// g_c = length_c / size, linearised with one continuous variable per absolute value.
///
/// The integer program splits into independent components (curves tied by constraints); each is
/// solved with GLPK (branch and cut, `glp_intopt`), a large one after an exact reduction
/// (solve_iv_component()). The loop parities make a branch and bound whose relaxation ignores
/// them; one that stops at `Interval_options::node_limit` is answered by the component solved
/// with every paved curve even, improved by parity-keeping moves (improve_loop_parities()), or by
/// GLPK's incumbent where that is better. An infeasible component is reduced to an
/// irreducible set of conflicting constraint groups by a deletion filter (Chinneck), reported as
/// surfaces, sweeps (volume + linking surface) and hard counts.

#include <CGAL_sweep/Error.h>
#include <CGAL_sweep/detect_sweep.h>
#include <CGAL_sweep/internal/surface_measures.h>
#include <CGAL_sweep/internal/union_find.h>
#include <CGAL_sweep/internal/wall_crossings.h>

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
  /// On a periodic surface with holes, put a column at the angle about the axis of every vertex
  /// of its loops (internal::periodic_hole_sectors(): the holes' sides along the axis become
  /// column lines and the arcs over each other get equal counts, sector by sector); on a periodic
  /// surface without holes only where it links a multisweep (whose imprints need straight
  /// columns). Where the component has no solution with these rows it is solved without them.
  bool hole_columns = true;
  /// Seconds GLPK may spend on one component; the best solution found by then is kept (a
  /// component without any solution by then is reported as such, without a conflict search).
  double time_limit = 0.5;
  /// Make every curve of a paved loop even instead of each loop even (stronger, but without the
  /// loop parity the program is nearly totally unimodular and solves at once). Set automatically
  /// for a retry when a component finds no solution within the time limit.
  bool even_paved_curves = false;
  /// Work GLPK's branch and bound may spend per component before it stops, in subproblems times
  /// columns of the (reduced) program: it stops after max(10, node_limit / columns) subproblems
  /// (deterministic, unlike `time_limit`; 10 subproblems on the 1000-volume lattice's program of
  /// about 1000 columns, hundreds on small ones). A component stopped by it or by the time limit
  /// is solved again with every curve of a paved loop even, that solution improved by
  /// parity-preserving moves (internal::improve_loop_parities()), and the better of the two kept.
  /// 0: no limit.
  int node_limit = 10000;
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
  /// by surface index and loop: on a periodic surface with holes, the lattice row (j, 0 on the flat
  /// loop walked +i) of the first vertex of each hole loop; -1 on the flat loops; empty elsewhere.
  std::vector<std::vector<int>> surface_hole_rows;
  /// by curve index: empty where the curve's nodes are spaced evenly by arc length; else its
  /// pieces in the curve's node order, each (arc-length fraction of the curve at the piece's end,
  /// intervals in the piece), the counts summing to curve_intervals: the curves along the sectors
  /// of a periodic surface with holes (Interval_options::hole_columns), and the flat sides of a
  /// mapped wall cut at crossing points, are meshed sector by sector; the straight curves along
  /// the sweep of a multisweep's walls level by level, a node at the height of every cap level
  /// they pass (so that each cap's layer is at the cap's height on every wall).
  std::vector<std::vector<std::pair<double, int>>> curve_pieces;
  /// The points where the outlines of two walls of a multisweep cross, seen along the sweep
  /// (internal::multisweep_wall_crossings(): periodic or mapped linking surfaces along the sweep on
  /// disjoint levels, a blind hole from the top over one from the bottom, a pocket's side over a
  /// hole). Each wall gets a lattice column
  /// there (a sector break), and every arc of its loops between two successive crossing points has
  /// an even count, so that every face of the imprinted arrangement has an even boundary (Shepherd
  /// et al. 2000, §3.1.3). Per point: the curve nodes there, each (curve index, index of the node
  /// in the curve's mesh: Curve_meshes::curve_nodes), on the loops of both walls; empty where the
  /// sectors of a wall were dropped (its component had no solution with them).
  std::vector<std::vector<std::pair<Index, std::size_t>>> crossing_nodes;
  /// When infeasible: an irreducible (or, after max_conflict_solves, a small) set of conflicting
  /// constraint groups: surfaces (their scheme), sweeps (volume id, linking or cap surface id) and
  /// hard counts (curve ids).
  std::vector<int> conflict_surfaces;
  std::vector<std::pair<int, int>> conflict_sweeps;
  std::vector<int> conflict_curves;
  std::string message;
  std::size_t number_of_variables = 0, number_of_constraints = 0, number_of_components = 0;
  /// The objective of the solution (sum over curves of |n - g| / g, plus the odd-side costs).
  double objective = 0;
  /// Components whose branch and bound stopped at the node or time limit (their solution may not
  /// be optimal), and how many of them kept the even-curve start improved by moves.
  std::size_t number_of_stopped_components = 0, number_of_improved_starts = 0;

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
  // kind: PLAIN; LOOP_PARITY (a paved loop's sum - 2 half = 0); SIDE_PARITY (a side's sum - 2 half - odd = 0)
  enum Row_kind { PLAIN = 0, LOOP_PARITY = 1, SIDE_PARITY = 2 };
  struct Row { std::vector<std::pair<std::size_t, double>> terms; double lo, hi; std::size_t group; int kind; };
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
    rows.push_back(Row{{}, lo, hi, group, PLAIN});
    return rows.back();
  }
};

// The sides of a loop of a map / submap surface: maximal runs of curve uses with one direction
// (0 = +i, 1 = +j, 2 = -i, 3 = -j), in loop order; empty when a use has no direction, when the
// loop has one direction only, or when two consecutive sides run in opposite directions (a
// reversal: no simple lattice polygon has one).
struct Lattice_side { int d; std::vector<std::size_t> uses; };

inline std::vector<Lattice_side> lattice_sides(const std::vector<int>& dir)
{
  std::vector<Lattice_side> sides;
  const std::size_t n = dir.size();
  for(int d : dir) if(d < 0 || d > 3) return sides;
  std::size_t k0 = n;
  for(std::size_t k = 0; k < n; ++k)
    if(dir[k] != dir[(k + n - 1) % n]) { k0 = k; break; }
  if(k0 == n) return sides;
  for(std::size_t t = 0; t < n; ++t) {
    const std::size_t k = (k0 + t) % n;
    if(sides.empty() || sides.back().d != dir[k]) sides.push_back(Lattice_side{dir[k], {}});
    sides.back().uses.push_back(k);
  }
  for(std::size_t r = 0; r < sides.size(); ++r)
    if((sides[r].d + 2) % 4 == sides[(r + 1) % sides.size()].d) return std::vector<Lattice_side>();
  return sides;
}

// Pairs of parallel sides of a rectilinear loop that face each other (Whiteley, White, Benzley &
// Blacker 1996, submapping: the loop must stay a simple polygon of the (i, j) lattice). The
// reference polygon is the loop walked with real side lengths `len` (the goals, scaled per
// direction so that the loop closes). For the sides along one parameter, the line perpendicular
// to them through any point of their common range crosses them in a fixed order; two sides that
// are consecutive on such a line see each other (across the interior or across a notch outside),
// and their lattice distance must stay >= 1 in the same order. Consecutive pairs imply the
// distance of every pair with a common range (their distance is a sum of consecutive ones), so a
// lattice walk that keeps them has no two parallel sides collinear and overlapping, and no side's
// end on a facing side: the notch and step cases of a submapped surface. Returns (lower, upper)
// side indices; empty when the reference polygon is itself not simple (then no order is trusted).
inline std::vector<std::pair<std::size_t, std::size_t>>
facing_lattice_sides(const std::vector<Lattice_side>& sides, std::vector<double> len)
{
  typedef std::pair<std::size_t, std::size_t> Pair;
  std::vector<Pair> pairs;
  const std::size_t m = sides.size();
  if(m < 4) return pairs;
  static const double step[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  double total = 0;
  for(int a = 0; a < 2; ++a) {
    double plus = 0, minus = 0;
    for(std::size_t r = 0; r < m; ++r) {
      if(sides[r].d == a) plus += len[r];
      else if(sides[r].d == a + 2) minus += len[r];
    }
    if(plus <= 0 || minus <= 0) return pairs;
    for(std::size_t r = 0; r < m; ++r) {
      if(sides[r].d == a) len[r] *= (plus + minus) / (2 * plus);
      else if(sides[r].d == a + 2) len[r] *= (plus + minus) / (2 * minus);
    }
    total += plus + minus;
  }
  const double eps = 1e-9 * total;
  std::vector<std::array<double, 2>> v(m + 1, std::array<double, 2>{{0, 0}});
  for(std::size_t r = 0; r < m; ++r)
    for(int c = 0; c < 2; ++c) v[r + 1][c] = v[r][c] + step[sides[r].d][c] * len[r];
  auto lo = [&](std::size_t r, int c) { return (std::min)(v[r][c], v[r + 1][c]); };
  auto hi = [&](std::size_t r, int c) { return (std::max)(v[r][c], v[r + 1][c]); };
  // the reference polygon must be simple: non-adjacent sides disjoint
  for(std::size_t r = 0; r < m; ++r)
    for(std::size_t s = r + 2; s < m; ++s) {
      if(r == 0 && s == m - 1) continue;
      if(lo(r, 0) <= hi(s, 0) + eps && lo(s, 0) <= hi(r, 0) + eps && lo(r, 1) <= hi(s, 1) + eps && lo(s, 1) <= hi(r, 1) + eps)
        return pairs;
    }
  for(int a = 0; a < 2; ++a) {  // sides along parameter a, at a fixed value of parameter 1 - a
    std::vector<std::size_t> par;
    std::vector<double> cuts;
    for(std::size_t r = 0; r < m; ++r)
      if(sides[r].d % 2 == a) {
        par.push_back(r);
        cuts.push_back(lo(r, a));
        cuts.push_back(hi(r, a));
      }
    std::sort(cuts.begin(), cuts.end());
    for(std::size_t t = 0; t + 1 < cuts.size(); ++t) {
      if(cuts[t + 1] - cuts[t] <= eps) continue;
      const double x = 0.5 * (cuts[t] + cuts[t + 1]);
      std::vector<std::pair<double, std::size_t>> on;
      for(std::size_t r : par)
        if(lo(r, a) < x && x < hi(r, a)) on.push_back({v[r][1 - a], r});
      std::sort(on.begin(), on.end());
      for(std::size_t q = 0; q + 1 < on.size(); ++q) pairs.push_back(Pair(on[q].second, on[q + 1].second));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

// Solves the component given by `vars` / `rows` with the groups flagged in `off` disabled.
// Hard groups that are off relax their variable to [1, inf). Writes the values on success.
//
// The program GLPK gets is an exact reduction of the component (a presolve that GLPK's own does
// not do): (1) variables tied by doubleton equalities a x - a y = 0 (the single-curve sides of a
// mapped surface, a periodic surface's two one-curve loops, the vertices of a source on one
// level) become one column, with the deviations of members of equal goals summed into one
// term; (2) rows that are then identical up to their private variables (variables of one row
// only, without goal: a loop's half-sum, a side's half and odd bit) are kept once, the private
// variables' costs summed. On a stack of swept layers every cap's loops and sides repeat the
// layer below, so this divides the program by about the number of layers (the 1000-volume
// lattice: 14 740 columns to about 1 400) and leaves GLPK's branch and bound on the loop parities
// a program it closes at once. The values are expanded back and every enabled row is checked.
inline bool solve_iv_component(const Iv_program& P, const std::vector<std::size_t>& vars, const std::vector<std::size_t>& rows,
                               const std::vector<char>& off, const std::vector<std::size_t>& hard_group_of_var,
                               std::vector<double>& value, double gap = 0.02, bool* timed_out = nullptr,
                               double time_limit = 10, int node_limit = 0, bool* complete = nullptr,
                               double* objective = nullptr)
{
  if(complete) *complete = false;
#ifndef CGAL_USE_GLPK
  (void)P; (void)vars; (void)rows; (void)off; (void)hard_group_of_var; (void)value; (void)gap; (void)timed_out; (void)time_limit;
  (void)node_limit; (void)objective;
  return false;
#else
  typedef std::vector<std::pair<std::size_t, double>> Terms;  // local variable, coefficient
  struct Lrow { Terms t; double lo, hi; };
  const std::size_t n = vars.size();
  std::map<std::size_t, std::size_t> local;
  std::vector<double> vlo(n), vhi(n), cost(n, 0);
  for(std::size_t t = 0; t < n; ++t) {
    const std::size_t v = vars[t];
    local[v] = t;
    vlo[t] = P.vars[v].lo;
    vhi[t] = P.vars[v].hi;
    if(hard_group_of_var[v] != std::size_t(-1) && off[hard_group_of_var[v]]) { vlo[t] = 1; vhi[t] = 1e301; }
  }
  auto merged = [](Terms t) {
    std::sort(t.begin(), t.end());
    Terms m;
    for(const auto& q : t) {
      if(!m.empty() && m.back().first == q.first) m.back().second += q.second;
      else m.push_back(q);
    }
    m.erase(std::remove_if(m.begin(), m.end(), [](const std::pair<std::size_t, double>& q) { return q.second == 0; }), m.end());
    return m;
  };
  std::vector<Lrow> er;
  for(std::size_t r : rows) {
    const Iv_program::Row& R = P.rows[r];
    if(off[R.group]) continue;
    Terms t;
    for(const auto& q : R.terms) t.emplace_back(local[q.first], q.second);
    er.push_back(Lrow{merged(t), R.lo, R.hi});
  }
  // (1) classes of variables tied by a x - a y = 0 (same kind, compatible bounds). Only on large
  //     components: on small ones GLPK gets the program as it is (it solves them at once, and
  //     their solutions, among equal objectives, stay what they were)
  const bool reduce = n >= 1000;
  Union_find uf(n);
  std::vector<char> row_used(er.size(), 0);
  for(std::size_t k = 0; reduce && k < er.size(); ++k) {
    const Lrow& R = er[k];
    if(R.lo != 0 || R.hi != 0 || R.t.size() != 2 || R.t[0].second != -R.t[1].second) continue;
    const std::size_t x = uf.find(R.t[0].first), y = uf.find(R.t[1].first);
    if(x == y) { row_used[k] = 1; continue; }
    if(P.vars[vars[x]].integer != P.vars[vars[y]].integer) continue;
    const double lo = (std::max)(vlo[x], vlo[y]), hi = (std::min)(vhi[x], vhi[y]);
    if(lo > hi) continue;
    uf.unite(x, y);
    const std::size_t z = uf.find(x);
    vlo[z] = lo;
    vhi[z] = hi;
    row_used[k] = 1;
  }
  std::vector<std::size_t> rep(n), members(n, 0);
  for(std::size_t t = 0; t < n; ++t) { rep[t] = uf.find(t); ++members[rep[t]]; }
  for(std::size_t t = 0; t < n; ++t) cost[rep[t]] += P.vars[vars[t]].cost;
  std::vector<Lrow> kr;
  for(std::size_t k = 0; k < er.size(); ++k) {
    if(row_used[k]) continue;
    Terms t;
    for(const auto& q : er[k].t) t.emplace_back(rep[q.first], q.second);
    Lrow R{merged(t), er[k].lo, er[k].hi};
    if(R.t.empty() && reduce) {
      if(R.lo > 0 || R.hi < 0) return false;
      continue;
    }
    kr.push_back(R);
  }
  // (2) rows identical up to their private variables
  std::vector<int> occurrences(n, 0);
  for(const Lrow& R : kr)
    for(const auto& q : R.t) ++occurrences[q.first];
  auto is_private = [&](std::size_t x) {
    return occurrences[x] == 1 && members[x] == 1 && P.vars[vars[x]].goal < 0;
  };
  std::vector<std::size_t> same_as(n, std::size_t(-1));  // a dropped row's private variable -> the kept one's
  std::map<std::vector<double>, std::size_t> key_row;
  std::vector<Lrow> fr;
  std::vector<std::vector<std::size_t>> fr_private;
  for(const Lrow& R : kr) {
    std::vector<double> key{R.lo, R.hi};
    std::vector<std::pair<std::vector<double>, std::size_t>> priv;
    for(const auto& q : R.t) {
      if(is_private(q.first))
        priv.push_back({{q.second, vlo[q.first], vhi[q.first], double(P.vars[vars[q.first]].integer)}, q.first});
      else { key.push_back(double(q.first)); key.push_back(q.second); }
    }
    std::sort(priv.begin(), priv.end());
    key.push_back(-1);
    for(const auto& p : priv) key.insert(key.end(), p.first.begin(), p.first.end());
    auto it = reduce ? key_row.find(key) : key_row.end();
    if(it == key_row.end()) {
      key_row[key] = fr.size();
      fr.push_back(R);
      fr_private.emplace_back();
      for(const auto& p : priv) fr_private.back().push_back(p.second);
    } else
      for(std::size_t p = 0; p < priv.size(); ++p) {
        const std::size_t kept = fr_private[it->second][p];
        same_as[priv[p].second] = kept;
        cost[kept] += cost[priv[p].second];
      }
  }
  // columns: the classes' representatives that are not a dropped row's private variable
  glp_term_out(GLP_OFF);
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MIN);
  std::vector<int> col(n, 0);
  int ncols = 0;
  for(std::size_t t = 0; t < n; ++t)
    if(rep[t] == t && same_as[t] == std::size_t(-1)) col[t] = ++ncols;
  // deviation terms d >= |x - g| of equal (class, goal) summed
  std::map<std::pair<std::size_t, double>, double> dev;
  for(std::size_t t = 0; t < n; ++t) {
    const double g = P.vars[vars[t]].goal;
    if(g >= 0) dev[{rep[t], g}] += 1.0 / (std::max)(g, 1e-3);
  }
  glp_add_cols(lp, ncols + int(dev.size()));
  auto set_bounds = [&](int j, double lo, double hi) {
    const bool flo = lo > -1e300, fhi = hi < 1e300;
    if(flo && fhi) glp_set_col_bnds(lp, j, lo == hi ? GLP_FX : GLP_DB, lo, hi);
    else if(flo) glp_set_col_bnds(lp, j, GLP_LO, lo, 0);
    else if(fhi) glp_set_col_bnds(lp, j, GLP_UP, 0, hi);
    else glp_set_col_bnds(lp, j, GLP_FR, 0, 0);
  };
  for(std::size_t t = 0; t < n; ++t)
    if(col[t]) {
      set_bounds(col[t], vlo[t], vhi[t]);
      if(P.vars[vars[t]].integer) glp_set_col_kind(lp, col[t], GLP_IV);
      if(cost[t] != 0) glp_set_obj_coef(lp, col[t], cost[t]);
    }
  std::vector<int> ia(1, 0), ja(1, 0);
  std::vector<double> ar(1, 0);
  int i = 0;
  const int nrows = int(fr.size() + 2 * dev.size());
  if(nrows > 0) glp_add_rows(lp, nrows);
  for(const Lrow& R : fr) {
    ++i;
    const bool flo = R.lo > -1e300, fhi = R.hi < 1e300;
    if(flo && fhi) glp_set_row_bnds(lp, i, R.lo == R.hi ? GLP_FX : GLP_DB, R.lo, R.hi);
    else if(flo) glp_set_row_bnds(lp, i, GLP_LO, R.lo, 0);
    else glp_set_row_bnds(lp, i, GLP_UP, 0, R.hi);
    for(const auto& q : R.t) { ia.push_back(i); ja.push_back(col[q.first]); ar.push_back(q.second); }
  }
  int j = ncols;
  for(const auto& d : dev) {
    // d - x >= -g ; d + x >= g
    const int x = col[d.first.first];
    const double g = d.first.second;
    ++j;
    glp_set_col_bnds(lp, j, GLP_LO, 0, 0);
    glp_set_obj_coef(lp, j, d.second);
    ++i;
    glp_set_row_bnds(lp, i, GLP_LO, -g, 0);
    ia.push_back(i); ja.push_back(j); ar.push_back(1);
    ia.push_back(i); ja.push_back(x); ar.push_back(-1);
    ++i;
    glp_set_row_bnds(lp, i, GLP_LO, g, 0);
    ia.push_back(i); ja.push_back(j); ar.push_back(1);
    ia.push_back(i); ja.push_back(x); ar.push_back(1);
  }
  glp_load_matrix(lp, int(ia.size() - 1), ia.data(), ja.data(), ar.data());
  // the relaxation first: an infeasible one is answered at once (GLPK's integer presolve was seen
  // not to return on some infeasible programs)
  {
    glp_smcp sp;
    glp_init_smcp(&sp);
    sp.msg_lev = GLP_MSG_OFF;
    sp.presolve = GLP_ON;
    const int sret = glp_simplex(lp, &sp);
    if(sret != 0 || glp_get_status(lp) != GLP_OPT) {
      if(timed_out) *timed_out = false;
      glp_delete_prob(lp);
      return false;
    }
  }
  glp_iocp parm;
  glp_init_iocp(&parm);
  parm.presolve = reduce ? GLP_OFF : GLP_ON;  // off: from the relaxation's optimal basis
  parm.msg_lev = GLP_MSG_OFF;
  // a solution within 2 % of the optimum is accepted, with the feasibility pump and cuts; a time
  // limit per component (the best solution found by then is kept)
  parm.mip_gap = gap;
  parm.fp_heur = GLP_ON;
  parm.gmi_cuts = GLP_ON;
  parm.mir_cuts = GLP_ON;
  parm.tm_lim = int(1000 * time_limit);
  // a node limit (deterministic, unlike the time limit): the branch and bound stops after that many
  // subproblems, keeping the best solution found
  struct Node_limit { int limit; bool hit; } nl{node_limit, false};
  if(node_limit > 0) {
    nl.limit = (std::max)(10, node_limit / (std::max)(1, glp_get_num_cols(lp)));
    parm.cb_info = &nl;
    parm.cb_func = [](glp_tree* T, void* info) {
      Node_limit* n = static_cast<Node_limit*>(info);
      if(glp_ios_reason(T) != GLP_ISELECT) return;
      int a = 0, b = 0, t = 0;
      glp_ios_tree_size(T, &a, &b, &t);
      if(t > n->limit) { n->hit = true; glp_ios_terminate(T); }
    };
  }
  int ret = glp_intopt(lp, &parm);
  int st = glp_mip_status(lp);
  bool ok = (ret == 0 || ret == GLP_ETMLIM || ret == GLP_EMIPGAP || ret == GLP_ESTOP) && (st == GLP_OPT || st == GLP_FEAS);
  // stopped early (time or node limit): with a solution it is kept but not complete; without one,
  // "timed out" (no answer about feasibility)
  if(timed_out) *timed_out = (ret == GLP_ETMLIM || ret == GLP_ESTOP) && !ok;
  if(complete) *complete = ok && ret != GLP_ETMLIM && ret != GLP_ESTOP;
  if(objective) *objective = ok ? glp_mip_obj_val(lp) : 0;
  if(ok) {
    std::vector<double> x(n, 0);
    for(std::size_t t = 0; t < n; ++t)
      if(col[t]) x[t] = glp_mip_col_val(lp, col[t]);
    for(std::size_t t = 0; t < n; ++t) {
      const std::size_t src = same_as[t] != std::size_t(-1) ? same_as[t] : rep[t];
      const std::size_t v = vars[t];
      value[v] = P.vars[v].integer ? std::round(x[src]) : x[src];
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

// The objective of a component's solution: sum |x - g| / g over the variables with a goal, plus
// the linear costs.
inline double iv_objective(const Iv_program& P, const std::vector<std::size_t>& vars, const std::vector<double>& value)
{
  double f = 0;
  for(std::size_t v : vars) {
    const auto& V = P.vars[v];
    if(V.goal >= 0) f += std::abs(value[v] - V.goal) / (std::max)(V.goal, 1e-3);
    f += V.cost * value[v];
  }
  return f;
}

// Improves a solution of one component in which the loop parities hold (e.g. one with every
// curve of a paved loop even) by moves of +-1 on classes of curves that the doubleton equalities
// tie together (the single-curve sides of mapped surfaces): a move is kept when every other row
// still holds, every paved loop stays even and the objective drops. A class that changes the
// parity of some loops is paired with another that changes exactly the same loops (their two
// changes cancel there): the paths of length one of a T-join on the loop graph, enough for the
// loops that a short curve shares with a longer one (a paved corner whose two sides may both
// become odd). Deterministic (classes by their smallest curve, moves in that order).
inline void improve_loop_parities(const Iv_program& P, std::size_t nc, const std::vector<std::size_t>& vars,
                                  const std::vector<std::size_t>& rows, const std::vector<char>& off, std::vector<double>& value)
{
  std::vector<std::size_t> R;
  for(std::size_t r : rows)
    if(!off[P.rows[r].group]) R.push_back(r);
  std::vector<std::size_t> curves;
  for(std::size_t v : vars)
    if(v < nc) curves.push_back(v);
  std::sort(curves.begin(), curves.end());
  std::map<std::size_t, std::size_t> local;
  for(std::size_t t = 0; t < curves.size(); ++t) local[curves[t]] = t;
  std::map<std::size_t, std::vector<std::size_t>> rows_of;
  Union_find uf(curves.size());
  for(std::size_t r : R) {
    const auto& Q = P.rows[r];
    for(const auto& q : Q.terms)
      if(q.first < nc) rows_of[q.first].push_back(r);
    if(Q.kind == Iv_program::PLAIN && Q.lo == 0 && Q.hi == 0 && Q.terms.size() == 2 && Q.terms[0].first < nc &&
       Q.terms[1].first < nc && Q.terms[0].second == -Q.terms[1].second)
      uf.unite(local[Q.terms[0].first], local[Q.terms[1].first]);
  }
  for(auto& x : rows_of) {
    std::sort(x.second.begin(), x.second.end());
    x.second.erase(std::unique(x.second.begin(), x.second.end()), x.second.end());
  }
  std::vector<std::vector<std::size_t>> members;
  {
    std::map<std::size_t, std::size_t> cls;
    for(std::size_t t = 0; t < curves.size(); ++t) {
      const std::size_t root = uf.find(t);
      if(!cls.count(root)) { cls[root] = members.size(); members.emplace_back(); }
      members[cls[root]].push_back(curves[t]);
    }
  }
  auto row_value = [&](std::size_t r, bool curves_only) {
    double x = 0;
    for(const auto& q : P.rows[r].terms)
      if(!curves_only || q.first < nc) x += q.second * value[q.first];
    return x;
  };
  typedef std::pair<std::size_t, int> Move;  // class, +-1
  // exact evaluation of a set of moves: valid? objective change; applied when `apply`
  auto evaluate = [&](const std::vector<Move>& moves, bool apply, std::vector<std::size_t>* flips) {
    std::map<std::size_t, double> dx;
    for(const Move& m : moves)
      for(std::size_t c : members[m.first]) dx[c] += m.second;
    double delta = 0;
    std::set<std::size_t> touched;
    for(const auto& d : dx) {
      const auto& V = P.vars[d.first];
      const double x = value[d.first] + d.second;
      if(x < V.lo - 1e-9 || x > V.hi + 1e-9) return std::make_pair(false, 0.0);
      delta += (std::abs(x - V.goal) - std::abs(value[d.first] - V.goal)) / (std::max)(V.goal, 1e-3);
      auto it = rows_of.find(d.first);
      if(it != rows_of.end()) touched.insert(it->second.begin(), it->second.end());
    }
    std::vector<std::pair<std::size_t, double>> private_changes;
    for(std::size_t r : touched) {
      const auto& Q = P.rows[r];
      double s = 0;
      for(const auto& q : Q.terms) {
        auto it = dx.find(q.first);
        if(it != dx.end()) s += q.second * it->second;
      }
      if(s == 0) continue;
      if(Q.kind == Iv_program::PLAIN) {
        const double x = row_value(r, false) + s;
        if(x < Q.lo - 1e-6 || x > Q.hi + 1e-6) return std::make_pair(false, 0.0);
        continue;
      }
      const double S = row_value(r, true) + s;  // the loop's or side's new sum
      std::size_t half = std::size_t(-1), odd = std::size_t(-1);
      for(const auto& q : Q.terms) {
        if(q.first < nc) continue;
        if(q.second == -2.0) half = q.first;
        else if(q.second == -1.0) odd = q.first;
      }
      const long Si = std::lround(S);
      if(Q.kind == Iv_program::LOOP_PARITY) {
        if(Si % 2 != 0) {
          if(!flips) return std::make_pair(false, 0.0);
          flips->push_back(r);
          continue;
        }
        if(half != std::size_t(-1)) private_changes.push_back({half, double(Si / 2)});
      } else {
        const long o = ((Si % 2) + 2) % 2;
        if(odd != std::size_t(-1)) {
          delta += P.vars[odd].cost * (double(o) - value[odd]);
          private_changes.push_back({odd, double(o)});
        }
        if(half != std::size_t(-1)) private_changes.push_back({half, double((Si - o) / 2)});
      }
    }
    for(const auto& pc : private_changes)
      if(pc.second < P.vars[pc.first].lo - 1e-9 || pc.second > P.vars[pc.first].hi + 1e-9) return std::make_pair(false, 0.0);
    if(flips && !flips->empty()) return std::make_pair(true, delta);
    if(apply) {
      for(const auto& d : dx) value[d.first] += d.second;
      for(const auto& pc : private_changes) value[pc.first] = pc.second;
    }
    return std::make_pair(true, delta);
  };
  for(int pass = 0; pass < 20; ++pass) {
    bool improved = false;
    std::map<std::vector<std::size_t>, std::vector<Move>> by_flips;
    for(std::size_t c = 0; c < members.size(); ++c)
      for(int d : {-1, 1}) {
        std::vector<std::size_t> flips;
        const auto e = evaluate({Move(c, d)}, false, &flips);
        if(!e.first) continue;
        if(flips.empty()) {
          if(e.second < -1e-9 && evaluate({Move(c, d)}, true, nullptr).first) improved = true;
        } else {
          std::sort(flips.begin(), flips.end());
          by_flips[flips].push_back(Move(c, d));
        }
      }
    for(const auto& group : by_flips) {
      const std::vector<Move>& m = group.second;
      const std::size_t n = (std::min<std::size_t>)(m.size(), 64);
      bool done = false;
      for(std::size_t a = 0; a < n && !done; ++a)
        for(std::size_t b = a + 1; b < n && !done; ++b) {
          if(m[a].first == m[b].first) continue;
          const auto e = evaluate({m[a], m[b]}, false, nullptr);
          if(e.first && e.second < -1e-9 && evaluate({m[a], m[b]}, true, nullptr).first) done = improved = true;
        }
    }
    if(!improved) break;
  }
}

// The column structure of a periodic surface with holes (a wall with windows, Shepherd et al.
// 2000, §2.2.1). The columns of a linking surface are the sweep's (Cai & Tautges 2014, Algorithm
// 1: the layers link the caps' nodes into columns), so a column that runs from a flat loop to a
// hole's arc must meet it at the angle about the axis at which it leaves the flat loop, or it
// slants and the imprints of the rim and of the window cross. The angles of the loops' vertices
// (the two ends of a hole's side along the axis, a j curve, as one) cut the surface into `K`
// sectors about the axis; every i curve (of a flat loop or a hole) spans a run of them. Rows
// n_c = sum of the counts of the sectors c spans, and nodes placed sector by sector along each
// curve (Interval_assignment::curve_pieces), put every vertex of a hole on the column of a flat
// loop's node at the same angle and give the arcs over each other equal counts. Returns false
// (the surface keeps the closing rows of its holes only) when a curve has no i/j direction, when
// the two ends of a side along the axis are more than `tol` apart in angle, when an i curve
// spans no sector or several times, or when its turn about the axis does not match its sectors.
// `extra` are more points whose angles cut the surface (where the wall's imprint crosses another
// wall's, internal::multisweep_wall_crossings()); `extra_breaks` gets the break of each. An extra
// point within `tol / 4` of a vertex's break returns false: the break would not stand at it
// (farther, it gets a break of its own, however short its sector); extra points within `tol / 4`
// of each other share one break.
struct Periodic_sector_span
{
  Index curve;
  std::vector<std::size_t> sectors;  // in the curve's node order
  std::vector<double> ends;          // arc-length fraction along the curve at the end of each sector
  std::vector<std::size_t> breaks;   // the break at the start of each sector and at the curve's end
  // to the other node order of the curve
  void reverse()
  {
    std::reverse(sectors.begin(), sectors.end());
    std::reverse(breaks.begin(), breaks.end());
    std::vector<double> e;
    for(std::size_t t = ends.size() - 1; t-- > 0;) e.push_back(1.0 - ends[t]);
    e.push_back(1.0);
    ends = e;
  }
};

inline bool periodic_hole_sectors(const Faceted_brep& brep, Index s, const std::vector<std::vector<int>>& directions,
                                  Index f0, Index f1, double tol, std::vector<double>& widths,
                                  std::vector<Periodic_sector_span>& spans,
                                  const std::vector<Faceted_brep::Point_3>& extra = {},
                                  std::vector<std::size_t>* extra_breaks = nullptr)
{
  typedef Faceted_brep::Vector_3 V3;
  const auto& S = brep.surfaces[s];
  widths.clear();
  spans.clear();
  // the axis through the area centroids of the flat loops' polygons (the mean of their nodes is
  // off the centre where a closed curve's first node is counted twice or the facets are uneven)
  auto centroid = [&](Index l) {
    std::vector<V3> p;
    for(const auto& u : S.loops[l].uses) {
      std::vector<Node_index> nn = brep.curves[u.curve].nodes;
      if(u.reversed) std::reverse(nn.begin(), nn.end());
      for(std::size_t t = 0; t + 1 < nn.size(); ++t) p.push_back(brep.points[nn[t]] - CGAL::ORIGIN);
    }
    V3 nrm(0, 0, 0), mean(0, 0, 0);
    for(std::size_t t = 0; t < p.size(); ++t) { nrm = nrm + CGAL::cross_product(p[t] - p[0], p[(t + 1) % p.size()] - p[0]); mean = mean + p[t]; }
    if(p.empty()) return mean;
    mean = mean / double(p.size());
    if(!(nrm.squared_length() > 0)) return mean;
    nrm = nrm / std::sqrt(nrm.squared_length());
    V3 acc(0, 0, 0);
    double w = 0;
    for(std::size_t t = 1; t + 1 < p.size(); ++t) {
      const double a = CGAL::cross_product(p[t] - p[0], p[t + 1] - p[0]) * nrm;
      acc = acc + (a / 3) * (p[0] + p[t] + p[t + 1]);
      w += a;
    }
    return w > 0 ? acc / w : mean;
  };
  const V3 c0 = centroid(f0), c1 = centroid(f1);
  const double al = std::sqrt((c1 - c0).squared_length());
  if(!(al > 0) || directions.size() != S.loops.size()) return false;
  const V3 ax = (c1 - c0) / al;
  // the flat loops must lie across the axis (a wall of revolution or a prism, not a bent tube,
  // whose end loops are not coaxial and whose columns are not at fixed angles about one axis)
  for(Index l : {f0, f1}) {
    double lo = 1e300, hi = -1e300;
    for(const auto& u : S.loops[l].uses)
      for(Node_index q : brep.curves[u.curve].nodes) {
        const double h = ((brep.points[q] - CGAL::ORIGIN) - c0) * ax;
        lo = (std::min)(lo, h);
        hi = (std::max)(hi, h);
      }
    if(hi - lo > 0.05 * al) return false;
  }
  V3 e1(0, 0, 0);
  for(const auto& L : S.loops)
    for(const auto& u : L.uses) {
      if(e1.squared_length() > 0) break;
      const V3 d = (brep.points[brep.vertices[u.start_vertex].node] - CGAL::ORIGIN) - c0;
      const V3 r = d - (d * ax) * ax;
      if(r.squared_length() > 1e-12 * d.squared_length() && r.squared_length() > 0) e1 = r / std::sqrt(r.squared_length());
    }
  if(!(e1.squared_length() > 0)) return false;
  const V3 e2 = CGAL::cross_product(ax, e1);
  auto angle_at = [&](const Faceted_brep::Point_3& x) {
    const V3 d = (x - CGAL::ORIGIN) - c0;
    return std::atan2(d * e2, d * e1);
  };
  auto angle_of = [&](Node_index q) { return angle_at(brep.points[q]); };
  auto wrap = [](double x) { return x - 2 * CGAL_PI * std::floor((x + CGAL_PI) / (2 * CGAL_PI)); };  // to [-pi, pi)
  // the vertices, joined along the j curves
  std::map<Index, std::size_t> local;
  std::vector<Index> verts;
  for(const auto& L : S.loops)
    for(const auto& u : L.uses)
      if(local.emplace(u.start_vertex, verts.size()).second) verts.push_back(u.start_vertex);
  const std::size_t nv = verts.size(), nx = nv + extra.size();  // the extra points after the vertices
  Union_find uf(nx);
  for(Index l = 0; l < S.loops.size(); ++l) {
    const auto& L = S.loops[l];
    if(directions[l].size() != L.uses.size()) return false;
    for(std::size_t k = 0; k < L.uses.size(); ++k) {
      const int d = directions[l][k];
      if(d < 0 || d > 3) return false;
      if(d % 2 == 1) uf.unite(local[L.uses[k].start_vertex], local[L.uses[(k + 1) % L.uses.size()].start_vertex]);
    }
  }
  // one angle per class (circular mean), classes within `tol` of each other merged
  std::vector<double> vangle(nx);
  for(std::size_t v = 0; v < nv; ++v) vangle[v] = angle_of(brep.vertices[verts[v]].node);
  for(std::size_t v = nv; v < nx; ++v) vangle[v] = angle_at(extra[v - nv]);
  auto class_angles = [&]() {  // (angle, class root), sorted
    std::map<std::size_t, std::pair<double, double>> sum;
    for(std::size_t v = 0; v < nx; ++v) {
      auto& q = sum[uf.find(v)];
      q.first += std::cos(vangle[v]);
      q.second += std::sin(vangle[v]);
    }
    std::vector<std::pair<double, std::size_t>> cls;
    for(const auto& q : sum) cls.emplace_back(std::atan2(q.second.second, q.second.first), q.first);
    std::sort(cls.begin(), cls.end());
    return cls;
  };
  {
    const std::vector<std::pair<double, std::size_t>> cls = class_angles();
    for(std::size_t t = 0; t + 1 < cls.size() + (cls.size() > 2 ? 1 : 0); ++t) {
      const auto& a = cls[t];
      const auto& b = cls[(t + 1) % cls.size()];
      // an extra point only within a quarter of `tol` (a crossing point near a window's corner or
      // a circle's seam vertex keeps a column of its own, with a short sector)
      const bool x = a.second >= nv || b.second >= nv;
      if(std::abs(wrap(b.first - a.first)) < (x ? 0.25 * tol : tol)) uf.unite(a.second, b.second);
    }
  }
  const std::vector<std::pair<double, std::size_t>> breaks = class_angles();
  const std::size_t K = breaks.size();
  std::map<std::size_t, std::size_t> break_of;
  for(std::size_t b = 0; b < K; ++b) break_of[breaks[b].second] = b;
  for(std::size_t v = 0; v < nx; ++v)
    if(std::abs(wrap(vangle[v] - breaks[break_of[uf.find(v)]].first)) > tol) return false;  // a side that turns about the axis
  if(extra_breaks) {
    // an extra point within `tol` of a vertex's break would move off its place: none is taken
    // then; extra points within a quarter of `tol` of each other (one crossing with two walls
    // stacked on one loop, a countersink's cone on its bore) share one break
    std::map<std::size_t, std::size_t> vertices_in;
    for(std::size_t v = 0; v < nv; ++v) ++vertices_in[uf.find(v)];
    for(std::size_t v = nv; v < nx; ++v)
      if(vertices_in[uf.find(v)] > 0) return false;
    extra_breaks->clear();
    for(std::size_t v = nv; v < nx; ++v) extra_breaks->push_back(break_of[uf.find(v)]);
  }
  widths.assign(K, 0);
  for(std::size_t b = 0; b < K; ++b) {
    widths[b] = b + 1 < K ? breaks[b + 1].first - breaks[b].first : breaks[0].first + 2 * CGAL_PI - breaks[b].first;
    if(!(widths[b] > 0)) return false;
  }
  // every i curve: the sectors it spans, walked from its start vertex
  std::set<Index> seen;
  for(Index l = 0; l < S.loops.size(); ++l) {
    const auto& L = S.loops[l];
    for(std::size_t k = 0; k < L.uses.size(); ++k) {
      if(directions[l][k] % 2 != 0) continue;
      const auto& u = L.uses[k];
      if(!seen.insert(u.curve).second) return false;
      std::vector<Node_index> nn = brep.curves[u.curve].nodes;
      if(u.reversed) std::reverse(nn.begin(), nn.end());
      std::vector<double> th(nn.size(), angle_of(nn[0])), acc(nn.size(), 0);
      for(std::size_t t = 1; t < nn.size(); ++t) {
        th[t] = th[t - 1] + wrap(angle_of(nn[t]) - angle_of(nn[t - 1]));
        acc[t] = acc[t - 1] + std::sqrt(CGAL::squared_distance(brep.points[nn[t - 1]], brep.points[nn[t]]));
      }
      const double turn = th.back() - th.front();
      if(!(acc.back() > 0) || turn == 0) return false;
      const int sg = turn > 0 ? 1 : -1;
      const std::size_t a = break_of[uf.find(local[u.start_vertex])];
      const std::size_t b = break_of[uf.find(local[L.uses[(k + 1) % L.uses.size()].start_vertex])];
      std::size_t steps = sg > 0 ? (b + K - a) % K : (a + K - b) % K;
      if(steps == 0) {
        if(std::abs(turn) < CGAL_PI) return false;
        steps = K;
      }
      Periodic_sector_span sp;
      sp.curve = u.curve;
      double covered = 0;
      std::vector<double> cum;  // angle from the start break to the end of each sector
      sp.breaks.push_back(a);
      for(std::size_t t = 0; t < steps; ++t) {
        const std::size_t sec = sg > 0 ? (a + t) % K : (a + K - 1 - t) % K;
        sp.sectors.push_back(sec);
        sp.breaks.push_back(sg > 0 ? (sec + 1) % K : sec);
        covered += widths[sec];
        cum.push_back(covered);
      }
      if(std::abs(covered - std::abs(turn)) > 0.25 * std::abs(turn) + 2 * tol) return false;
      // arc-length fraction where the curve reaches each break (the start break's angle, not the
      // start node's, is the origin)
      const double off = sg * wrap(th[0] - breaks[a].first);  // how far the start node is past its break
      std::size_t seg = 0;
      for(std::size_t t = 0; t + 1 < steps; ++t) {
        const double target = cum[t] - off;  // along sg from th[0]
        while(seg + 2 < nn.size() && sg * (th[seg + 1] - th[0]) < target) ++seg;
        // the point of the segment at the break's angle exactly (a chord is not linear in angle)
        const double ct = std::cos(th[0] + sg * target), st = std::sin(th[0] + sg * target);
        const V3 pa = (brep.points[nn[seg]] - CGAL::ORIGIN) - c0, pb = (brep.points[nn[seg + 1]] - CGAL::ORIGIN) - c0;
        const double ax1 = pa * e1, ay1 = pa * e2, bx1 = pb * e1, by1 = pb * e2;
        const double den = (bx1 - ax1) * st - (by1 - ay1) * ct;
        double w = std::abs(den) > 0 ? (ay1 * ct - ax1 * st) / den : 0.0;
        w = (std::min)(1.0, (std::max)(0.0, w));
        sp.ends.push_back((acc[seg] + w * (acc[seg + 1] - acc[seg])) / acc.back());
      }
      sp.ends.push_back(1.0);
      for(std::size_t t = 1; t < sp.ends.size(); ++t)
        if(!(sp.ends[t] > sp.ends[t - 1])) return false;
      if(!(sp.ends[0] > 0)) return false;
      if(u.reversed) sp.reverse();  // to the curve's node order
      spans.push_back(sp);
    }
  }
  return true;
}

// The sectors of a mapped wall cut at the points `extra` (where its imprint crosses another
// wall's, internal::multisweep_wall_crossings()), which lie within `tol` of one of its two opposite
// sides of one curve each (internal::mapped_wall_sides(): the first; the second is the side
// opposite). In the node order of the first side's curve, break 0 is its first node, break K its
// last, and sector k runs from break k to break k + 1; a point of `extra` is the break after the
// sectors before it. Both sides span every sector, each in its own node order (the second is cut
// where the points are nearest to it), as Periodic_sector_span; `fractions` gets each sector's
// share of the first side's length and `extra_breaks` the break of each point. Returns false
// where two cuts, or a cut and an end of a side, are less than `tol` (a length) apart, or where
// the cuts come in another order along the second side.
inline bool mapped_wall_sectors(const Faceted_brep& brep, const Detection_result& det, Index s,
                                const std::vector<Faceted_brep::Point_3>& extra, double tol, std::vector<double>& fractions,
                                std::vector<Periodic_sector_span>& spans, std::vector<std::size_t>& extra_breaks)
{
  typedef Faceted_brep::Vector_3 V3;
  fractions.clear();
  spans.clear();
  extra_breaks.clear();
  const auto& S = brep.surfaces[s];
  if(extra.empty()) return false;
  // the length along the polyline `nn` to its point closest to x (at the distance `dist`), and
  // the polyline's length
  auto locate = [&](const std::vector<Node_index>& nn, const Faceted_brep::Point_3& x, double& total, double* dist = nullptr) {
    double best = 1e300, at = 0;
    total = 0;
    for(std::size_t t = 0; t + 1 < nn.size(); ++t) {
      const Faceted_brep::Point_3 &a = brep.points[nn[t]], &b = brep.points[nn[t + 1]];
      const V3 ab = b - a;
      const double l2 = ab.squared_length(), l = std::sqrt(l2);
      const double u = l2 > 0 ? (std::min)(1.0, (std::max)(0.0, ((x - a) * ab) / l2)) : 0.0;
      const double d2 = CGAL::squared_distance(a + u * ab, x);
      if(d2 < best) { best = d2; at = total + u * l; }
      total += l;
    }
    if(dist) *dist = std::sqrt(best);
    return at;
  };
  // the pair of sides the points lie on (the first of mapped_wall_sides())
  Index side_curve[2] = {invalid_index, invalid_index};
  double nearest = 1e300;
  for(int p : {0, 1}) {
    std::vector<Node_index> first, second;
    if(!mapped_wall_sides(brep, det, s, p, first, second)) continue;
    double far = 0, len = 0, dist = 0, dist2 = 0;
    for(const auto& x : extra) {  // on either side (a drafted wall's crossing is on its side nearer the other wall)
      locate(first, x, len, &dist);
      locate(second, x, len, &dist2);
      far = (std::max)(far, (std::min)(dist, dist2));
    }
    if(far < nearest) {
      nearest = far;
      const auto& d = det.surfaces[s].directions[0];
      for(int k = 0; k < 2; ++k)
        side_curve[k] = S.loops[0].uses[std::size_t(std::find(d.begin(), d.end(), p + 2 * k) - d.begin())].curve;
    }
  }
  if(side_curve[0] == invalid_index || !(nearest <= tol)) return false;
  const std::size_t m = extra.size(), K = m + 1;
  std::vector<double> at[2], total(2, 0);
  for(int k = 0; k < 2; ++k)
    for(const auto& x : extra) at[k].push_back(locate(brep.curves[side_curve[k]].nodes, x, total[std::size_t(k)]));
  if(!(total[0] > 0) || !(total[1] > 0)) return false;
  std::vector<std::size_t> order(m);
  for(std::size_t k = 0; k < m; ++k) order[k] = k;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return at[0][a] < at[0][b]; });
  // the second side runs the same way as the first where the first's first node is nearer its start
  double t2 = 0;
  const bool same = locate(brep.curves[side_curve[1]].nodes, brep.points[brep.curves[side_curve[0]].nodes.front()], t2) < 0.5 * t2;
  for(int k = 0; k < 2; ++k) {
    std::vector<double> p(1, 0.0);  // the cuts along side k in the order of the first side's node order
    for(std::size_t r = 0; r < m; ++r) p.push_back(at[k][order[r]]);
    p.push_back(total[std::size_t(k)]);
    if(k == 1 && !same)
      for(std::size_t r = 1; r <= m; ++r) p[r] = total[1] - p[r];
    for(std::size_t r = 0; r <= m; ++r)
      if(!(p[r + 1] - p[r] >= tol)) return false;
    if(k == 0)
      for(std::size_t r = 0; r < K; ++r) fractions.push_back((p[r + 1] - p[r]) / total[0]);
    Periodic_sector_span sp;
    sp.curve = side_curve[k];
    for(std::size_t r = 0; r < K; ++r) sp.sectors.push_back(r);
    for(std::size_t r = 0; r <= K; ++r) sp.breaks.push_back(r);
    for(std::size_t r = 1; r <= K; ++r) sp.ends.push_back(p[r] / total[std::size_t(k)]);
    if(k == 1 && !same) sp.reverse();  // to the second side's node order
    spans.push_back(sp);
  }
  extra_breaks.assign(m, 0);
  for(std::size_t r = 0; r < m; ++r) extra_breaks[order[r]] = r + 1;
  return true;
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
  // the flat loops of a periodic surface: the one walked +i (f0, lattice row 0) and the one walked -i
  typedef Faceted_brep::Vector_3 Vector_3;
  Index f0 = invalid_index, f1 = invalid_index;
  auto flat_loops = [&](Index s, Index& a, Index& b) {
    a = b = invalid_index;
    const auto& dirs = det.surfaces[s].directions;
    for(Index l = 0; l < dirs.size(); ++l) {
      if(dirs[l].empty()) continue;
      const bool all0 = std::all_of(dirs[l].begin(), dirs[l].end(), [](int d) { return d == 0; });
      const bool all2 = std::all_of(dirs[l].begin(), dirs[l].end(), [](int d) { return d == 2; });
      if(all0 && a == invalid_index) a = l;
      else if(all2 && b == invalid_index) b = l;
    }
    return a != invalid_index && b != invalid_index;
  };
  auto loop_centre = [&](Index s, Index l) {
    Vector_3 c(0, 0, 0);
    std::size_t n = 0;
    for(const auto& u : brep.surfaces[s].loops[l].uses)
      for(Node_index q : brep.curves[u.curve].nodes) { c = c + (brep.points[q] - CGAL::ORIGIN); ++n; }
    return n ? c / double(n) : c;
  };
  std::vector<std::vector<std::size_t>> hole_row_var(ns);
  // the sector columns of periodic surfaces with holes: group, count variable of each sector,
  // sectors of each i curve; a curve gets the sectors of one surface only
  std::vector<std::size_t> column_group(ns, std::size_t(-1));
  std::vector<std::size_t> order_groups;  // the groups of the multisweeps' cap order rows
  std::vector<std::vector<std::size_t>> sector_vars(ns);
  std::vector<std::vector<internal::Periodic_sector_span>> sector_spans(ns);
  std::vector<char> spanned_curve(nc, 0);
  // the linking surfaces of the many-to-one and many-to-many volumes, and their caps (once each)
  std::vector<char> multisweep_linking(ns, 0), is_multisweep_cap(ns, 0);
  std::vector<Index> multisweep_caps;
  for(const Volume_detection& vd : det.volumes)
    if(vd.sweep.has_sweep() && vd.sweep.variety != Sweep_variety::ONE_TO_ONE) {
      for(int id : vd.sweep.linking) {
        const Index ls = brep.surface_index(id);
        if(ls != invalid_index) multisweep_linking[ls] = 1;
      }
      for(const std::vector<int>* caps : {&vd.sweep.sources, &vd.sweep.targets})
        for(int id : *caps) {
          const Index s = brep.surface_index(id);
          if(s == invalid_index || is_multisweep_cap[s]) continue;
          is_multisweep_cap[s] = 1;
          multisweep_caps.push_back(s);
        }
    }
  // A cap of a multisweep that bounds no other volume is meshed by the imprinting only: it is
  // partitioned by the imprints and the pieces are paved by the all-quad mesher (Cai & Tautges
  // 2014, §4.4 and §5.2), whatever the cap's own scheme. It takes the rows of a paved surface
  // (every loop even, at least 6) instead of those of its scheme: the equal opposite sides of a
  // map or the equal loops of a periodic annulus tie curves that the imprints need free (a boss's
  // rim to the counterbore and the bore inside it, rounded to the bore's count). A cap shared
  // with another volume keeps its scheme's rows: that volume may mesh it first with them.
  std::vector<char> paved_cap(ns, 0);
  {
    const std::vector<int> bounded = internal::bounding_volume_counts(brep);
    for(Index s : multisweep_caps) paved_cap[s] = bounded[s] == 1;
  }
  auto paved_scheme = [&](Index s) { return paved_cap[s] ? Surface_scheme::PAVE : det.surfaces[s].scheme; };
  // where the imprints of two walls of a multisweep cross: more sector breaks on both walls
  std::vector<internal::Wall_near_point> near;
  const std::vector<internal::Wall_crossing> crossings = internal::multisweep_wall_crossings(brep, det, r.size, &near);
  std::vector<std::vector<Faceted_brep::Point_3>> crossing_points(ns), near_points(ns);
  for(const auto& q : near) near_points[q.wall].push_back(q.point);
  std::vector<std::vector<std::size_t>> crossing_ids(ns), crossing_breaks(ns);
  for(std::size_t x = 0; x < crossings.size(); ++x)
    for(int w = 0; w < 2; ++w) {
      crossing_points[crossings[x].wall[w]].push_back(crossings[x].point[w]);
      crossing_ids[crossings[x].wall[w]].push_back(x);
    }
  // cuts wall s by `sectors_at` at its crossing points followed by its near points, then without
  // the near points where that fails; crossing_breaks[s] keeps the breaks of the crossing points
  auto cut_wall = [&](Index s, const auto& sectors_at) {
    for(bool with_near : {true, false}) {
      if(!with_near && near_points[s].empty()) break;
      std::vector<Faceted_brep::Point_3> pts = crossing_points[s];
      if(with_near) pts.insert(pts.end(), near_points[s].begin(), near_points[s].end());
      const bool ok = sectors_at(pts);
      crossing_breaks[s].resize((std::min)(crossing_breaks[s].size(), crossing_points[s].size()));
      if(ok) return true;
    }
    return false;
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
    Index a = 0, b = 1;
    if(S.loops.size() > 2) flat_loops(s, a, b);
    for(Index l : {a, b})
      for(const auto& u : S.loops[l].uses) len += r.curve_lengths[u.curve];
    double d = len > 0 ? area / (len / 2) : 0.0;
    if(S.loops.size() > 2)  // holes take area: not less than the distance between the loops' centres
      d = (std::max)(d, std::sqrt((loop_centre(s, b) - loop_centre(s, a)).squared_length()));
    return d;
  };
  // the sector columns of surface s (periodic walls, mapped walls cut at crossing points): a group
  // of its own, one count per sector (with the goals `goals`), every curve the sum of the sectors
  // it spans
  auto add_sectors = [&](Index s, const std::vector<double>& goals, const std::vector<internal::Periodic_sector_span>& spans) {
    column_group[s] = P.add_group(P_t::SURFACE, brep.surfaces[s].id);
    for(double goal : goals) {
      sector_vars[s].push_back(P.add_var(1, 1e301, true, goal));
      hard_group_of_var.push_back(std::size_t(-1));
    }
    for(const auto& sp : spans) {
      spanned_curve[sp.curve] = 1;
      P_t::Row& R = P.add_row(0, 0, column_group[s]);
      R.terms.emplace_back(sp.curve, 1.0);
      for(std::size_t sec : sp.sectors) R.terms.emplace_back(sector_vars[s][sec], -1.0);
    }
    sector_spans[s] = spans;
  };
  // wall s takes the sectors of the wall o whose sectors span a curve of `spans` (s's own cut, see
  // below): every span of s on a curve that o spans must end where o's does (within 1e-3 of the
  // curve), which maps each sector of s to one of o's; s's other curves get o's counts through
  // that map, and its crossing points o's breaks. False, changing nothing, where they differ.
  auto adopt_sectors = [&](Index s, const std::vector<internal::Periodic_sector_span>& spans) {
    Index o = invalid_index;
    for(const auto& sp : spans)
      if(spanned_curve[sp.curve])
        for(Index w = 0; w < ns && o == invalid_index; ++w)
          for(const auto& q : sector_spans[w])
            if(q.curve == sp.curve) o = w;
    if(o == invalid_index || o == s || column_group[o] == std::size_t(-1)) return false;
    std::map<std::size_t, std::size_t> sector_to, break_to;
    for(const auto& sp : spans) {
      if(!spanned_curve[sp.curve]) continue;
      const internal::Periodic_sector_span* q = nullptr;
      for(const auto& x : sector_spans[o])
        if(x.curve == sp.curve) q = &x;
      if(!q || q->sectors.size() != sp.sectors.size() || q->breaks.size() != sp.breaks.size()) return false;
      for(std::size_t t = 0; t < sp.sectors.size(); ++t) {
        if(!(std::abs(q->ends[t] - sp.ends[t]) <= 1e-3)) return false;
        auto a = sector_to.emplace(sp.sectors[t], q->sectors[t]);
        if(a.first->second != q->sectors[t]) return false;
      }
      for(std::size_t t = 0; t < sp.breaks.size(); ++t) {
        auto a = break_to.emplace(sp.breaks[t], q->breaks[t]);
        if(a.first->second != q->breaks[t]) return false;
      }
    }
    for(const auto& sp : spans)
      for(std::size_t sec : sp.sectors)
        if(!sector_to.count(sec)) return false;
    for(std::size_t b : crossing_breaks[s])
      if(!break_to.count(b)) return false;
    for(internal::Periodic_sector_span sp : spans) {
      if(spanned_curve[sp.curve]) continue;
      for(std::size_t& sec : sp.sectors) sec = sector_to[sec];
      for(std::size_t& b : sp.breaks) b = break_to.count(b) ? break_to[b] : std::size_t(-1);
      spanned_curve[sp.curve] = 1;
      P_t::Row& R = P.add_row(0, 0, column_group[o]);
      R.terms.emplace_back(sp.curve, 1.0);
      for(std::size_t sec : sp.sectors) R.terms.emplace_back(sector_vars[o][sec], -1.0);
      sector_spans[o].push_back(sp);
    }
    for(std::size_t k = 0; k < crossing_breaks[s].size(); ++k) {
      crossing_ids[o].push_back(crossing_ids[s][k]);
      crossing_breaks[o].push_back(break_to[crossing_breaks[s][k]]);
    }
    crossing_breaks[s].clear();
    return true;
  };
  // surface constraints
  std::vector<std::size_t> surface_group(ns, 0), simple_group(ns, std::size_t(-1));
  for(Index s = 0; s < ns; ++s) {
    const auto& S = brep.surfaces[s];
    const Surface_classification& sc = det.surfaces[s];
    const std::size_t g = P.add_group(P_t::SURFACE, S.id);
    surface_group[s] = g;
    if(S.loops.empty()) continue;
    const Surface_scheme scheme = paved_scheme(s);
    if(scheme == Surface_scheme::MAP || scheme == Surface_scheme::SUBMAP) {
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
      // a mapped wall whose imprint crosses another wall's (a pocket's side over a hole from the
      // other side): a column at each crossing point, its flat sides cut there into sectors with
      // one count each (internal::mapped_wall_sectors()); a group of its own like the sectors of
      // the periodic walls below
      if(!crossing_points[s].empty() || !near_points[s].empty()) {
        std::vector<double> fractions;
        std::vector<internal::Periodic_sector_span> spans;
        auto cut = [&](const std::vector<Faceted_brep::Point_3>& pts) {
          return internal::mapped_wall_sectors(brep, det, s, pts, 0.0625 * r.size, fractions, spans, crossing_breaks[s]);
        };
        if(opt.hole_columns && multisweep_linking[s] && cut_wall(s, cut) &&
           std::none_of(spans.begin(), spans.end(), [&](const internal::Periodic_sector_span& sp) { return spanned_curve[sp.curve]; })) {
          std::vector<double> goals;
          for(double f : fractions) goals.push_back((std::max)(1.0, f * r.curve_lengths[spans[0].curve] / r.size));
          add_sectors(s, goals, spans);
        } else
          crossing_breaks[s].clear();
      }
      // submap: every loop a simple lattice polygon (facing_lattice_sides()); a map's four sides
      // are simple with any counts >= 1. These rows form a group of their own, enabled only
      // where the solution without them leaves a loop that touches itself (see below)
      if(scheme == Surface_scheme::SUBMAP)
        for(Index l = 0; l < S.loops.size(); ++l) {
          if(simple_group[s] == std::size_t(-1)) simple_group[s] = P.add_group(P_t::SURFACE, S.id);
          const std::size_t gs = simple_group[s];
          const auto& L = S.loops[l];
          const std::vector<internal::Lattice_side> sides = internal::lattice_sides(sc.directions[l]);
          std::vector<double> len(sides.size(), 0);
          for(std::size_t t = 0; t < sides.size(); ++t)
            for(std::size_t k : sides[t].uses) len[t] += r.curve_goals[L.uses[k].curve];
          for(const auto& pq : internal::facing_lattice_sides(sides, len)) {
            // distance from side p to side q (p below q along the other parameter): the signed
            // counts of the sides between them along the loop, p + 1 .. q - 1
            const int a = sides[pq.first].d % 2, b = 1 - a;
            P_t::Row& row = P.add_row(1, 1e301, gs);
            std::size_t from = pq.first, to = pq.second;
            double sign = 1;
            if(from > to) { std::swap(from, to); sign = -1; }
            for(std::size_t t = from + 1; t < to; ++t)
              if(sides[t].d % 2 == b)
                for(std::size_t k : sides[t].uses) row.terms.emplace_back(L.uses[k].curve, sides[t].d == b ? sign : -sign);
            // a distance of positive counts only is >= 1 already
            bool implied = true;
            for(const auto& q : row.terms) implied = implied && q.second > 0;
            if(implied) P.rows.pop_back();
          }
        }
    } else if(scheme == Surface_scheme::PERIODIC && flat_loops(s, f0, f1)) {
      P_t::Row& row = P.add_row(0, 0, g);
      for(int l = 0; l < 2; ++l)
        for(const auto& u : S.loops[l ? f1 : f0].uses) row.terms.emplace_back(u.curve, l ? -1.0 : 1.0);
      for(int l = 0; l < 2; ++l) {
        P_t::Row& lb = P.add_row(3, 1e301, g);
        for(const auto& u : S.loops[l ? f1 : f0].uses) lb.terms.emplace_back(u.curve, 1.0);
      }
      const double layers_goal = (std::max)(1.0, loop_distance(s) / r.size);
      periodic_var[s] = P.add_var(1, 1e301, true, layers_goal);
      hard_group_of_var.push_back(std::size_t(-1));
      if(S.loops.size() > 2) {
        // holes: closed in (i, j), narrower than the flat loops, rows strictly between them
        hole_row_var[s].assign(S.loops.size(), std::size_t(-1));
        const Vector_3 c0 = loop_centre(s, f0), axis = loop_centre(s, f1) - c0;
        const double al2 = axis.squared_length();
        for(Index l = 0; l < S.loops.size(); ++l) {
          if(l == f0 || l == f1) continue;
          const auto& L = S.loops[l];
          for(int p = 0; p < 2; ++p) {
            P_t::Row& cl = P.add_row(0, 0, g);
            for(std::size_t k = 0; k < L.uses.size(); ++k) {
              const int d = sc.directions[l][k];
              if(d == p) cl.terms.emplace_back(L.uses[k].curve, 1.0);
              else if(d == p + 2) cl.terms.emplace_back(L.uses[k].curve, -1.0);
            }
          }
          P_t::Row& wide = P.add_row(-1e302, -1, g);
          for(std::size_t k = 0; k < L.uses.size(); ++k)
            if(sc.directions[l][k] == 0) wide.terms.emplace_back(L.uses[k].curve, 1.0);
          for(const auto& u : S.loops[f0].uses) wide.terms.emplace_back(u.curve, -1.0);
          const double t = al2 > 0 ? ((brep.points[brep.vertices[L.uses[0].start_vertex].node] - CGAL::ORIGIN) - c0) * axis / al2 : 0.5;
          const std::size_t hr = P.add_var(1, 1e301, true, (std::max)(1.0, t * layers_goal));
          hard_group_of_var.push_back(std::size_t(-1));
          hole_row_var[s][l] = hr;
          for(std::size_t k = 0; k < L.uses.size(); ++k) {  // row of vertex k: hr + prefix_k, in 1 .. layers - 1
            for(int side = 0; side < 2; ++side) {  // >= 1; - layers <= -1
              P_t::Row& R = side ? P.add_row(-1e302, -1, g) : P.add_row(1, 1e301, g);
              R.terms.emplace_back(hr, 1.0);
              for(std::size_t q = 0; q < k; ++q) {
                const int d = sc.directions[l][q];
                if(d == 1 || d == 3) R.terms.emplace_back(L.uses[q].curve, d == 1 ? 1.0 : -1.0);
              }
              if(side) R.terms.emplace_back(periodic_var[s], -1.0);
            }
          }
        }
      }
      // columns at the angles of the loops' vertices (internal::periodic_hole_sectors()): one
      // count per sector, the i curves' counts their sums; a group of its own, dropped where
      // the component has no solution with it. Also without holes: flat loops of several curves
      // whose vertices lie at other angles would otherwise twist the columns; that matters to the
      // imprints of a multisweep only (a one-to-one sweep follows twisted columns, and the uneven
      // spacing of the sectors costs its hexahedra a little quality), so only there.
      double rim = 0;
      for(Index l : {f0, f1})
        for(const auto& u : S.loops[l].uses) rim += r.curve_lengths[u.curve] / 2;
      std::vector<double> widths;
      std::vector<internal::Periodic_sector_span> spans;
      auto sectors = [&](const std::vector<Faceted_brep::Point_3>& pts) {
        return internal::periodic_hole_sectors(brep, s, sc.directions, f0, f1, 0.25 * 2 * CGAL_PI * r.size / rim, widths, spans, pts,
                                               &crossing_breaks[s]);
      };
      const bool cut = opt.hole_columns && rim > 0 && (S.loops.size() > 2 || multisweep_linking[s]) && cut_wall(s, sectors) &&
                       widths.size() > 1;
      if(cut && std::any_of(spans.begin(), spans.end(), [&](const internal::Periodic_sector_span& sp) { return spanned_curve[sp.curve]; })) {
        // a wall stacked on a loop of another wall with sectors (a counterbore's bore under a
        // countersink's cone: the rim is one curve of both): where the two walls cut that curve
        // alike, this wall takes the other's sectors, its other loop spanned by the same counts,
        // so that its columns stand at the same angles (else its own loop's nodes are spaced
        // evenly and its columns twist away from the crossing points on the shared one)
        if(!adopt_sectors(s, spans)) crossing_breaks[s].clear();
      } else if(cut) {
        std::vector<double> goals;
        for(double w : widths) goals.push_back((std::max)(1.0, w / (2 * CGAL_PI) * rim / r.size));
        add_sectors(s, goals, spans);
        // every arc between two successive crossing points even (the faces of the arrangement
        // between the crossing walls are bounded by such arcs and by whole loops)
        std::vector<std::size_t> cb = crossing_breaks[s];
        std::sort(cb.begin(), cb.end());
        cb.erase(std::unique(cb.begin(), cb.end()), cb.end());
        if(cb.size() > 1)
          for(std::size_t t = 0; t < cb.size(); ++t) {
            const std::size_t half = P.add_var(0, 1e301, true);
            hard_group_of_var.push_back(std::size_t(-1));
            P_t::Row& R = P.add_row(0, 0, column_group[s]);
            for(std::size_t sec = cb[t]; sec != cb[(t + 1) % cb.size()]; sec = (sec + 1) % widths.size())
              R.terms.emplace_back(sector_vars[s][sec], 1.0);
            R.terms.emplace_back(half, -2.0);
          }
      } else
        crossing_breaks[s].clear();
    } else {  // paved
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
          row.kind = P_t::LOOP_PARITY;
          for(const auto& u : L.uses) row.terms.emplace_back(u.curve, 1.0);
          row.terms.emplace_back(k, -2.0);
        }
        P_t::Row& lb = P.add_row(6, 1e301, g);
        for(const auto& u : L.uses) lb.terms.emplace_back(u.curve, 1.0);
      }
    }
  }
  // two walls that cross at two points: the four faces around them (both, each only, neither) are
  // each bounded by an arc of one wall and an arc of the other, at least 6 intervals for the
  // all-quad mesher (a small lens would get 2 + 2)
  for(std::size_t x = 0; x + 1 < crossings.size(); ++x) {
    const Index A = crossings[x].wall[0], B = crossings[x].wall[1];
    if((x > 0 && crossings[x - 1].wall[0] == A && crossings[x - 1].wall[1] == B) || crossings[x + 1].wall[0] != A ||
       crossings[x + 1].wall[1] != B || (x + 2 < crossings.size() && crossings[x + 2].wall[0] == A && crossings[x + 2].wall[1] == B))
      continue;  // not a pair that crosses exactly twice
    if(crossing_breaks[A].empty() || crossing_breaks[B].empty()) continue;
    if(det.surfaces[A].scheme != Surface_scheme::PERIODIC || det.surfaces[B].scheme != Surface_scheme::PERIODIC) continue;
    // the two arcs of wall w between its breaks at crossings x and x + 1, as sector lists
    auto arcs = [&](Index w, std::vector<std::vector<std::size_t>>& out) {
      std::size_t b[2] = {0, 0};
      for(std::size_t k = 0; k < crossing_ids[w].size(); ++k)
        for(int e = 0; e < 2; ++e)
          if(crossing_ids[w][k] == x + std::size_t(e)) b[e] = crossing_breaks[w][k];
      if(b[0] == b[1]) return false;
      const std::size_t K = sector_vars[w].size();
      out.assign(2, {});
      for(int e = 0; e < 2; ++e)
        for(std::size_t sec = b[e]; sec != b[1 - e]; sec = (sec + 1) % K) out[std::size_t(e)].push_back(sector_vars[w][sec]);
      return true;
    };
    std::vector<std::vector<std::size_t>> arcs_a, arcs_b;
    if(!arcs(A, arcs_a) || !arcs(B, arcs_b)) continue;
    for(const auto& ea : arcs_a)
      for(const auto& eb : arcs_b) {
        P_t::Row& R = P.add_row(6, 1e301, column_group[A]);
        for(std::size_t v : ea) R.terms.emplace_back(v, 1.0);
        for(std::size_t v : eb) R.terms.emplace_back(v, 1.0);
      }
  }
  // Mapped walls of a multisweep whose outlines run side by side across a gap narrower than a
  // quarter of an interval, seen along the sweep (a slot's side beside a pocket's, from the other
  // side; a thin rib between two pockets): the stretches that face each other, whole flat sides
  // or the sectors between their cuts (the near points above put a column across the gap from
  // each end of the other stretch), get equal counts, so that their nodes face each other across
  // the gap and the all-quad mesher fills it with one row of quads (internal::pave_chart(): a
  // narrow strip) instead of paving a sliver. A group of its own per pair, dropped first where
  // its component has no solution with it.
  // the direction a multisweep's layers climb in: out of its first target (its mean outward
  // normal); zero for a one-to-one sweep
  auto multisweep_up = [&](const Sweep_scheme& sw) {
    if(sw.variety == Sweep_variety::ONE_TO_ONE || sw.targets.empty()) return Vector_3(0, 0, 0);
    const Index ts = brep.surface_index(sw.targets[0]);
    const Index vi = brep.volume_index(sw.volume);
    int o = 1;
    if(vi != invalid_index)
      for(const auto& vs : brep.volumes[vi].surfaces)
        if(vs.surface == ts) o = vs.orientation;
    return internal::mean_normal(brep, ts) * double(o);
  };
  std::vector<std::size_t> facing_groups;
  for(const Volume_detection& vd : det.volumes) {
    const Sweep_scheme& sw = vd.sweep;
    if(!opt.hole_columns || !sw.has_sweep() || sw.variety == Sweep_variety::ONE_TO_ONE || sw.targets.empty()) continue;
    if(brep.volume_index(sw.volume) == invalid_index || brep.surface_index(sw.targets[0]) == invalid_index) continue;
    const Vector_3 up = multisweep_up(sw);
    if(!(up.squared_length() > 0)) continue;
    const Vector_3 u = up / std::sqrt(up.squared_length());
    const Vector_3 t0 = std::abs(u.x()) < 0.6 ? Vector_3(1, 0, 0) : Vector_3(0, 1, 0);
    const Vector_3 e1 = CGAL::cross_product(u, t0) / std::sqrt(CGAL::cross_product(u, t0).squared_length());
    const Vector_3 e2 = CGAL::cross_product(u, e1);
    // a stretch: its count variables and its polyline seen along the sweep
    struct Stretch
    {
      Index wall;
      std::vector<std::size_t> vars;
      std::vector<std::array<double, 2>> line;
      double length;
    };
    std::vector<Stretch> stretches;
    auto flat = [&](const std::vector<Node_index>& nn) {
      double lo = std::numeric_limits<double>::max(), hi = -lo;
      for(Node_index q : nn) {
        const double h = (brep.points[q] - CGAL::ORIGIN) * u;
        lo = (std::min)(lo, h);
        hi = (std::max)(hi, h);
      }
      return hi - lo <= 0.1 * r.size;
    };
    for(int id : sw.linking) {
      const Index s = brep.surface_index(id);
      if(s == invalid_index || paved_scheme(s) != Surface_scheme::MAP) continue;
      for(int p : {0, 1}) {
        std::vector<Node_index> first, second;
        if(!internal::mapped_wall_sides(brep, det, s, p, first, second) || !flat(first) || !flat(second)) continue;
        const auto& d = det.surfaces[s].directions[0];
        const Index c = brep.surfaces[s].loops[0].uses[std::size_t(std::find(d.begin(), d.end(), p) - d.begin())].curve;
        const std::vector<Node_index>& nn = brep.curves[c].nodes;
        std::vector<double> acc(1, 0.0);
        for(std::size_t k = 0; k + 1 < nn.size(); ++k) acc.push_back(acc.back() + std::sqrt(CGAL::squared_distance(brep.points[nn[k]], brep.points[nn[k + 1]])));
        if(!(acc.back() > 0)) continue;
        auto at = [&](double f) {  // the point at arc-length fraction f, seen along the sweep
          const double x = f * acc.back();
          std::size_t k = 0;
          while(k + 2 < acc.size() && acc[k + 1] < x) ++k;
          const double w = acc[k + 1] > acc[k] ? (std::min)(1.0, (std::max)(0.0, (x - acc[k]) / (acc[k + 1] - acc[k]))) : 0.0;
          const Vector_3 v = (brep.points[nn[k]] - CGAL::ORIGIN) * (1 - w) + (brep.points[nn[k + 1]] - CGAL::ORIGIN) * w;
          return std::array<double, 2>{{v * e1, v * e2}};
        };
        auto add = [&](double f0, double f1, std::vector<std::size_t> vars) {
          Stretch st{s, std::move(vars), {}, (f1 - f0) * acc.back()};
          st.line.push_back(at(f0));
          for(std::size_t k = 1; k + 1 < nn.size(); ++k)
            if(acc[k] > f0 * acc.back() && acc[k] < f1 * acc.back()) st.line.push_back(at(acc[k] / acc.back()));
          st.line.push_back(at(f1));
          stretches.push_back(std::move(st));
        };
        const internal::Periodic_sector_span* sp = nullptr;
        if(column_group[s] != std::size_t(-1))
          for(const auto& q : sector_spans[s])
            if(q.curve == c) sp = &q;
        if(sp)
          for(std::size_t k = 0; k < sp->sectors.size(); ++k)
            add(k ? sp->ends[k - 1] : 0.0, sp->ends[k], std::vector<std::size_t>(1, sector_vars[s][sp->sectors[k]]));
        else
          add(0.0, 1.0, std::vector<std::size_t>(1, std::size_t(c)));
        break;
      }
    }
    const double gap = 0.25 * r.size;
    // the distance from point x to polyline L
    auto dist = [](const std::array<double, 2>& x, const std::vector<std::array<double, 2>>& L) {
      double best = std::numeric_limits<double>::max();
      for(std::size_t k = 0; k + 1 < L.size(); ++k) {
        const double ax = L[k + 1][0] - L[k][0], ay = L[k + 1][1] - L[k][1], l2 = ax * ax + ay * ay;
        const double w = l2 > 0 ? (std::min)(1.0, (std::max)(0.0, ((x[0] - L[k][0]) * ax + (x[1] - L[k][1]) * ay) / l2)) : 0.0;
        best = (std::min)(best, std::hypot(x[0] - L[k][0] - w * ax, x[1] - L[k][1] - w * ay));
      }
      return best;
    };
    auto far_from = [&](const Stretch& A, const Stretch& B) {
      double f = 0;
      for(const auto& x : A.line) f = (std::max)(f, dist(x, B.line));
      return f;
    };
    auto apart = [](const std::array<double, 2>& a, const std::array<double, 2>& b) { return std::hypot(a[0] - b[0], a[1] - b[1]); };
    for(std::size_t a = 0; a < stretches.size(); ++a)
      for(std::size_t b = a + 1; b < stretches.size(); ++b) {
        const Stretch &A = stretches[a], &B = stretches[b];
        if(A.wall == B.wall || !(A.length > gap) || !(B.length > gap)) continue;
        const std::array<double, 2> &a0 = A.line.front(), &a1 = A.line.back(), &b0 = B.line.front(), &b1 = B.line.back();
        const double same = (std::max)(apart(a0, b0), apart(a1, b1)), opposite = (std::max)(apart(a0, b1), apart(a1, b0));
        if(!((std::min)(same, opposite) < gap)) continue;
        const double fa = far_from(A, B), fb = far_from(B, A);
        // side by side over the whole stretch, and not one outline (coincident loops are merged)
        if(!(fa < gap && fb < gap) || !((std::max)(fa, fb) > 1e-3 * r.size)) continue;
        const std::size_t g = P.add_group(P_t::SURFACE, brep.surfaces[A.wall].id);
        facing_groups.push_back(g);
        P_t::Row& R = P.add_row(0, 0, g);
        for(std::size_t v : A.vars) R.terms.emplace_back(v, 1.0);
        for(std::size_t v : B.vars) R.terms.emplace_back(v, -1.0);
      }
  }
  // the outlines made of mapped walls with crossing points (a pocket's loop, of several walls):
  // every arc of a multisweep cap's loop between two successive crossing points even, as the arcs
  // of a periodic wall between its crossing breaks above (the arrangement's faces between the
  // crossing walls are bounded by such arcs)
  {
    std::vector<Index> cut_wall(nc, invalid_index);  // the mapped wall whose sectors cut a curve
    std::vector<std::size_t> cut_span(nc, 0);
    for(Index s = 0; s < ns; ++s)
      if(column_group[s] != std::size_t(-1) && det.surfaces[s].scheme == Surface_scheme::MAP && !crossing_breaks[s].empty())
        for(std::size_t k = 0; k < sector_spans[s].size(); ++k) {
          cut_wall[sector_spans[s][k].curve] = s;
          cut_span[sector_spans[s][k].curve] = k;
        }
    for(Index cs : multisweep_caps)
      for(const auto& L : brep.surfaces[cs].loops) {
        // the loop's counts in its order, with the crossing points between them (NONE, the crossing)
        const std::size_t NONE = std::size_t(-1);
        std::vector<std::pair<std::size_t, Index>> seq;
        std::size_t marks = 0;
        for(const auto& u : L.uses) {
          const Index w = cut_wall[u.curve];
          if(w == invalid_index) {
            seq.emplace_back(u.curve, invalid_index);
            continue;
          }
          const internal::Periodic_sector_span& sp = sector_spans[w][cut_span[u.curve]];
          const std::size_t n = sp.sectors.size();
          for(std::size_t t = 0; t < n; ++t) {
            const std::size_t k = u.reversed ? n - 1 - t : t;
            const std::size_t before = u.reversed ? sp.breaks[k + 1] : sp.breaks[k];
            for(std::size_t q = 0; q < crossing_breaks[w].size(); ++q)
              if(t > 0 && crossing_breaks[w][q] == before) {
                seq.emplace_back(NONE, crossing_ids[w][q]);
                ++marks;
              }
            seq.emplace_back(sector_vars[w][sp.sectors[k]], invalid_index);
          }
        }
        if(marks < 2) continue;
        std::size_t first = 0;
        while(seq[first].first != NONE) ++first;
        for(std::size_t t = first; t < first + seq.size();) {
          const std::size_t x = seq[t % seq.size()].second;
          std::vector<std::size_t> arc;
          for(++t; seq[t % seq.size()].first != NONE; ++t) arc.push_back(seq[t % seq.size()].first);
          const std::size_t y = seq[t % seq.size()].second;
          const Index mw = det.surfaces[crossings[x].wall[0]].scheme == Surface_scheme::MAP ? crossings[x].wall[0] : crossings[x].wall[1];
          const std::size_t half = P.add_var(0, 1e301, true);
          hard_group_of_var.push_back(std::size_t(-1));
          P_t::Row& R = P.add_row(0, 0, column_group[mw]);
          for(std::size_t v : arc) R.terms.emplace_back(v, 1.0);
          R.terms.emplace_back(half, -2.0);
          // the arc between two successive crossings with one periodic wall (its two points on a
          // circle): with either arc of that wall between them it bounds a face of the
          // arrangement, at least 6 for the all-quad mesher (a small lens would get 2 + 2)
          auto other = [&](std::size_t c) {
            const Index a = crossings[c].wall[0], b = crossings[c].wall[1];
            return det.surfaces[a].scheme == Surface_scheme::PERIODIC ? a : b;
          };
          const Index B = other(x);
          if(x == y || other(y) != B || det.surfaces[B].scheme != Surface_scheme::PERIODIC || crossing_breaks[B].empty()) continue;
          std::size_t bx = 0, by = 0;
          bool fx = false, fy = false;
          for(std::size_t q = 0; q < crossing_ids[B].size(); ++q) {
            if(crossing_ids[B][q] == x) { bx = crossing_breaks[B][q]; fx = true; }
            if(crossing_ids[B][q] == y) { by = crossing_breaks[B][q]; fy = true; }
          }
          if(!fx || !fy || bx == by) continue;
          const std::size_t K = sector_vars[B].size();
          for(int e = 0; e < 2; ++e) {
            P_t::Row& R6 = P.add_row(6, 1e301, column_group[B]);
            for(std::size_t v : arc) R6.terms.emplace_back(v, 1.0);
            for(std::size_t sec = e ? by : bx; sec != (e ? bx : by); sec = (sec + 1) % K) R6.terms.emplace_back(sector_vars[B][sec], 1.0);
          }
        }
      }
  }
  // the loops of a multisweep's caps: at least 6 each (the arrangement's faces meet them all)
  std::vector<std::size_t> cap_loop_groups;
  for(Index s : multisweep_caps) {
    const std::size_t g = P.add_group(P_t::SURFACE, brep.surfaces[s].id);
    cap_loop_groups.push_back(g);
    for(const auto& L : brep.surfaces[s].loops) {
      P_t::Row& lb = P.add_row(6, 1e301, g);
      for(const auto& u : L.uses) lb.terms.emplace_back(u.curve, 1.0);
    }
  }
  // soft: even sides between corners on the surfaces the all-quad mesher meshes
  if(opt.odd_side_cost > 0 && !opt.even_paved_curves)
    for(Index s = 0; s < ns; ++s) {
      const Surface_scheme sch = paved_scheme(s);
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
          P.rows.back().kind = P_t::SIDE_PARITY;
        }
      }
    }
  // the levels of each multisweep's caps, for the heights of the layers on its walls (below)
  struct Level_profile
  {
    Vector_3 up;
    std::map<Index, std::size_t> level;  // vertex -> var
    std::vector<std::pair<std::size_t, std::array<double, 2>>> caps;  // level var, extent along up
    std::vector<Index> linking;
  };
  std::vector<Level_profile> profiles;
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
      // A multisweep's layers climb along the sweep direction (out of its first target), also on
      // the linking surfaces whose source-side end is the higher one (the wall of a notch, from its
      // floor, a target, up to its ceiling, a source): there the climb is turned round. One-to-one
      // sweeps climb from the source.
      const Vector_3 up = multisweep_up(sw);
      auto height = [&](const std::vector<Index>& cs) {
        double h = 0;
        std::size_t k = 0;
        for(Index c : cs)
          for(Node_index q : brep.curves[c].nodes) { h += (brep.points[q] - CGAL::ORIGIN) * up; ++k; }
        return k ? h / double(k) : 0.0;
      };
      struct Cap_span
      {
        std::size_t var, group;
        double low, high;  // the cap's extent along `up`, the direction the levels grow in
      };
      std::vector<Cap_span> spans;
      for(int pass = 0; pass < 2; ++pass)
        for(int id : pass ? sw.targets : sw.sources) {
          Index s = brep.surface_index(id);
          const std::size_t g = P.add_group(P_t::SWEEP, sw.volume, id);
          std::size_t cap = P.add_var(-1e302, 1e301, false);
          hard_group_of_var.push_back(std::size_t(-1));
          Cap_span span{cap, g, std::numeric_limits<double>::max(), -std::numeric_limits<double>::max()};
          for(const auto& L : brep.surfaces[s].loops)
            for(const auto& u : L.uses) {
              (pass ? on_target : on_source)[u.curve] = 1;
              P_t::Row& row = P.add_row(0, 0, g);
              row.terms.emplace_back(lv(u.start_vertex), 1.0);
              row.terms.emplace_back(cap, -1.0);
              if(up.squared_length() > 0)  // a multisweep's (the order rows below)
                for(Node_index q : brep.curves[u.curve].nodes) {
                  const double h = (brep.points[q] - CGAL::ORIGIN) * up;
                  span.low = (std::min)(span.low, h);
                  span.high = (std::max)(span.high, h);
                }
            }
          spans.push_back(span);
        }
      // A multisweep's caps are on the layers of Cai & Tautges 2014, Algorithm 1 (buildLayers), in
      // the order of their heights: a cap wholly beyond another along `up` is at least one layer
      // further. Without it, a blind hole's floor at less than half an interval above the
      // bottom could be put on the bottom's layer (the rows of the walls fix only differences).
      // Caps whose extents meet (a flat top and a chamfer beside it) may share a layer. A group
      // of its own, dropped (after the sector columns) where its component has no solution with
      // it, as for a sweep whose layers do not follow one direction (the imprinting then says why).
      if(up.squared_length() > 0) {
        double lo = std::numeric_limits<double>::max(), hi = -lo;
        for(const Cap_span& c : spans) { lo = (std::min)(lo, c.low); hi = (std::max)(hi, c.high); }
        const double tol = 1e-3 * (hi - lo);
        const std::size_t og = P.add_group(P_t::SWEEP, sw.volume, sw.targets[0]);
        order_groups.push_back(og);
        for(const Cap_span& a : spans)
          for(const Cap_span& b : spans)
            if(a.low > b.high + tol) {
              P_t::Row& row = P.add_row(1, 1e301, og);
              row.terms.emplace_back(a.var, 1.0);
              row.terms.emplace_back(b.var, -1.0);
            }
      }
      if(up.squared_length() > 0) {
        profiles.emplace_back();
        Level_profile& pr = profiles.back();
        pr.up = up / std::sqrt(up.squared_length());
        for(const Cap_span& c : spans) pr.caps.push_back({c.var, {{c.low, c.high}}});
        for(int id : sw.linking)
          if(brep.surface_index(id) != invalid_index) pr.linking.push_back(brep.surface_index(id));
      }
      for(int id : sw.linking) {
        Index s = brep.surface_index(id);
        const auto& S = brep.surfaces[s];
        const Surface_classification& sc = det.surfaces[s];
        const std::size_t g = P.add_group(P_t::SWEEP, sw.volume, id);
        if(sc.scheme == Surface_scheme::MAP || sc.scheme == Surface_scheme::SUBMAP) {
          int p = -1, ds = -1;
          bool consistent = true, same_side = true;
          for(Index l = 0; l < S.loops.size(); ++l)
            for(std::size_t k = 0; k < S.loops[l].uses.size(); ++k) {
              Index c = S.loops[l].uses[k].curve;
              int d = sc.directions[l][k];
              if(d < 0 || (!on_source[c] && !on_target[c])) continue;
              int side = on_source[c] ? d : (d + 2) % 4;
              if(p < 0) { p = d % 2; ds = side; }
              else if(p != d % 2) consistent = false;
              else if(ds != side) same_side = false;
            }
          // A stacked linking surface (no side on a cap) has no rows. Both sides on sources (or on
          // targets) happens in a multisweep only: a counterbore's wall runs from the top, a source,
          // down to the counterbore's floor, another source. Its climb is then set by the heights
          // below, like every multisweep's; without its rows the floor's level would be tied to the
          // other caps through the other walls alone and could differ from the wall's count.
          if(p < 0 || !consistent || (!same_side && up.squared_length() == 0)) continue;
          const int q = 1 - p;
          double sigma = ((p == 0 && ds == 0) || (p == 1 && ds == 3)) ? 1.0 : -1.0;
          if(up.squared_length() > 0) {
            std::vector<Index> near_side, far_side;
            for(Index l = 0; l < S.loops.size(); ++l)
              for(std::size_t k = 0; k < S.loops[l].uses.size(); ++k) {
                const int d = sc.directions[l][k];
                if(d == ds) near_side.push_back(S.loops[l].uses[k].curve);
                else if(d == (ds + 2) % 4) far_side.push_back(S.loops[l].uses[k].curve);
              }
            if(!near_side.empty() && !far_side.empty() && height(near_side) > height(far_side)) sigma = -sigma;
          }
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
          Index fl[2];
          flat_loops(s, fl[0], fl[1]);
          int near_loop = -1;
          bool consistent = true;
          for(int l = 0; l < 2; ++l)
            for(const auto& u : S.loops[fl[l]].uses) {
              if(!on_source[u.curve] && !on_target[u.curve]) continue;
              int nl = on_source[u.curve] ? l : 1 - l;
              if(near_loop < 0) near_loop = nl;
              else if(near_loop != nl) consistent = false;
            }
          // both flat loops on sources (a counterbore's wall in a multisweep): the heights below
          // set the climb, as for a mapped wall
          if(!consistent && up.squared_length() > 0) { near_loop = 0; consistent = true; }
          if(near_loop < 0 || !consistent) continue;
          if(up.squared_length() > 0) {
            std::vector<Index> cn, cf;
            for(const auto& u : S.loops[fl[near_loop]].uses) cn.push_back(u.curve);
            for(const auto& u : S.loops[fl[1 - near_loop]].uses) cf.push_back(u.curve);
            if(height(cn) > height(cf)) near_loop = 1 - near_loop;
          }
          const auto& Ln = S.loops[fl[near_loop]];
          const auto& Lf = S.loops[fl[1 - near_loop]];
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
          // a hole's vertex k is hr + prefix_k layers above the flat loop walked +i (its row)
          for(Index l = 0; l < hole_row_var[s].size(); ++l) {
            if(hole_row_var[s][l] == std::size_t(-1)) continue;
            const auto& L = S.loops[l];
            const double sg = near_loop == 0 ? 1.0 : -1.0;
            for(std::size_t k = 0; k < L.uses.size(); ++k) {
              P_t::Row& row = P.add_row(0, 0, g);
              row.terms.emplace_back(lv(L.uses[k].start_vertex), 1.0);
              row.terms.emplace_back(base, -1.0);
              if(near_loop != 0) row.terms.emplace_back(periodic_var[s], -1.0);
              row.terms.emplace_back(hole_row_var[s][l], -sg);
              for(std::size_t q = 0; q < k; ++q) {
                const int d = sc.directions[l][q];
                if(d == 1 || d == 3) row.terms.emplace_back(L.uses[q].curve, d == 1 ? -sg : sg);
              }
            }
          }
        }
      }
      if(up.squared_length() > 0) profiles.back().level = level;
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
  for(Index s = 0; s < ns; ++s)
    if(simple_group[s] != std::size_t(-1)) off[simple_group[s]] = 1;
  // the lower bounds of the caps' loops too: enabled only where the solution without them gives a
  // loop fewer than 6 (solutions that meet them already do not change)
  // 1: the group of a cap's lower bounds, 2: one dropped (its component has no solution with it)
  std::vector<char> cap_group(P.groups.size(), 0);
  for(std::size_t g : cap_loop_groups) cap_group[g] = off[g] = 1;
  // the submapped surfaces of each component, for the check that their loops are simple
  std::vector<std::vector<Index>> comp_submaps(comp_vars.size());
  for(Index s = 0; s < ns; ++s)
    if(simple_group[s] != std::size_t(-1) && !brep.surfaces[s].loops.empty() && !brep.surfaces[s].loops[0].uses.empty())
      comp_submaps[comp_of[brep.surfaces[s].loops[0].uses[0].curve]].push_back(s);
  // does the lattice walk of every loop of submapped surface s visit each lattice point once?
  auto simple_loops = [&](Index s) {
    static const long step[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
    const auto& S = brep.surfaces[s];
    for(Index l = 0; l < S.loops.size(); ++l) {
      std::set<std::pair<long, long>> seen;
      long i = 0, j = 0;
      for(std::size_t k = 0; k < S.loops[l].uses.size(); ++k) {
        const int d = det.surfaces[s].directions[l][k];
        if(d < 0 || d > 3) return true;  // not a lattice polygon: the mesher says why
        const long n = std::lround(value[S.loops[l].uses[k].curve]);
        for(long t = 0; t < n; ++t) {
          if(!seen.insert({i, j}).second) return false;
          i += step[d][0];
          j += step[d][1];
        }
      }
    }
    return true;
  };
  bool all_ok = true;
  std::set<std::size_t> conflict_groups;
  for(std::size_t k = 0; k < comp_vars.size(); ++k) {
    if(comp_rows[k].empty()) {
      for(std::size_t v : comp_vars[k]) {
        const auto& V = P.vars[v];
        double x = V.goal >= 0 ? std::round(V.goal) : 0;
        value[v] = (std::min)(V.hi, (std::max)(V.lo, x));
      }
      r.objective += internal::iv_objective(P, comp_vars[k], value);
      continue;
    }
#ifndef CGAL_USE_GLPK
    all_ok = false;
    r.message = "interval assignment needs GLPK (CGAL_USE_GLPK is not defined: link CGAL::GLPK_support)";
    break;
#else
    bool timed_out = false, complete = false, solved = false;
    const int node_limit = opt.even_paved_curves ? 0 : opt.node_limit;
    // the sector columns of periodic surfaces with holes are asked for where they can be had:
    // without a solution with them, the component is solved again without them
    for(;;) {
      for(;;) {
        solved = internal::solve_iv_component(P, comp_vars[k], comp_rows[k], off, hard_group_of_var, value, 0.02, &timed_out,
                                              opt.time_limit, node_limit, &complete);
        // stopped early (the loop parities make a branch and bound that GLPK does not close on large
        // assemblies: their relaxation ignores the parities): solve the component with every curve of
        // its paved loops even (each such curve 2 y, nearly totally unimodular, solved at once), which
        // satisfies the loop parities, improve that by moves that keep them, and keep the better of
        // it and GLPK's incumbent
        if((solved && !complete) || (!solved && timed_out)) {
          ++r.number_of_stopped_components;
          std::vector<std::pair<std::size_t, std::size_t>> even_curves;  // curve, group of its loop
          for(std::size_t rr : comp_rows[k])
            if(P.rows[rr].kind == P_t::LOOP_PARITY && !off[P.rows[rr].group])
              for(const auto& q : P.rows[rr].terms)
                if(q.first < nc) even_curves.push_back({q.first, P.rows[rr].group});
          std::sort(even_curves.begin(), even_curves.end());
          even_curves.erase(std::unique(even_curves.begin(), even_curves.end(),
                                        [](const std::pair<std::size_t, std::size_t>& a, const std::pair<std::size_t, std::size_t>& b) {
                                          return a.first == b.first;
                                        }), even_curves.end());
          if(!even_curves.empty()) {
            const std::size_t nv0 = P.vars.size(), nr0 = P.rows.size();
            std::vector<std::size_t> ev_vars = comp_vars[k], ev_rows = comp_rows[k];
            for(const auto& cg : even_curves) {
              const std::size_t y = P.add_var(0, 1e301, true);
              hard_group_of_var.push_back(std::size_t(-1));
              ev_vars.push_back(y);
              P_t::Row& row = P.add_row(0, 0, cg.second);
              row.terms.emplace_back(cg.first, 1.0);
              row.terms.emplace_back(y, -2.0);
              ev_rows.push_back(P.rows.size() - 1);
            }
            std::vector<double> ev = value;
            ev.resize(P.vars.size(), 0);
            bool ev_timed_out = false;
            if(internal::solve_iv_component(P, ev_vars, ev_rows, off, hard_group_of_var, ev, 0.02, &ev_timed_out,
                                            (std::max)(opt.time_limit, 10.0))) {
              internal::improve_loop_parities(P, nc, comp_vars[k], comp_rows[k], off, ev);
              if(!solved || internal::iv_objective(P, comp_vars[k], ev) < internal::iv_objective(P, comp_vars[k], value) - 1e-9) {
                for(std::size_t v : comp_vars[k]) value[v] = ev[v];
                ++r.number_of_improved_starts;
              }
              solved = true;
            }
            P.vars.resize(nv0);
            P.rows.resize(nr0);
            hard_group_of_var.resize(nv0);
          } else if(!solved)  // no loop parity: the limit only stopped it early; solve again without it
            solved = internal::solve_iv_component(P, comp_vars[k], comp_rows[k], off, hard_group_of_var, value, 0.02, &timed_out,
                                                  opt.time_limit, 0, &complete);
        }
        // submapped loops that touch themselves: enable their surfaces' simplicity rows and solve
        // again (at most once per submapped surface of the component)
        if(!solved) break;
        bool added = false;
        for(Index s : comp_submaps[k])
          if(off[simple_group[s]] && !simple_loops(s)) { off[simple_group[s]] = 0; added = true; }
        for(std::size_t rr : comp_rows[k]) {
          const std::size_t g = P.rows[rr].group;
          if(!off[g] || cap_group[g] != 1) continue;
          double sum = 0;
          for(const auto& q : P.rows[rr].terms) sum += q.second * value[q.first];
          if(sum < P.rows[rr].lo - 0.5) { off[g] = 0; added = true; }
        }
        if(!added) break;
      }
      if(solved || timed_out) break;
      // first the equal counts of facing stretches, then the caps' lower bounds, then the sector
      // columns, then the caps' order
      bool dropped = false;
      for(int stage = -1; stage < 3 && !dropped; ++stage)
        for(std::size_t rr : comp_rows[k]) {
          const std::size_t g = P.rows[rr].group;
          const std::vector<std::size_t>& droppable = stage < 0 ? facing_groups : stage == 1 ? column_group : order_groups;
          if(!off[g] && (stage == 0 ? cap_group[g] != 0 : std::find(droppable.begin(), droppable.end(), g) != droppable.end())) {
            off[g] = 1;
            if(stage == 0) cap_group[g] = 2;
            dropped = true;
          }
        }
      if(!dropped) break;
    }
    if(solved) {
      r.objective += internal::iv_objective(P, comp_vars[k], value);
      continue;
    }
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
    groups.erase(std::remove_if(groups.begin(), groups.end(), [&](std::size_t g) { return off[g] != 0; }), groups.end());
    // the filter keeps an irreducible set that depends on the order of deletion: run it forwards
    // and backwards and keep the smaller set
    std::vector<double> tmp(nv, 0);
    std::size_t solves = 0;
    std::vector<std::size_t> best_set;
    for(int pass = 0; pass < 2; ++pass) {
      std::vector<char> toff = off;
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
    r.surface_hole_rows.assign(ns, std::vector<int>());
    for(Index s = 0; s < ns; ++s)
      for(std::size_t v : hole_row_var[s]) r.surface_hole_rows[s].push_back(v == std::size_t(-1) ? -1 : int(std::lround(value[v])));
    r.curve_pieces.assign(nc, std::vector<std::pair<double, int>>());
    for(Index s = 0; s < ns; ++s) {
      if(column_group[s] == std::size_t(-1) || off[column_group[s]]) continue;
      for(const auto& sp : sector_spans[s]) {
        auto& pc = r.curve_pieces[sp.curve];
        for(std::size_t t = 0; t < sp.sectors.size(); ++t) pc.emplace_back(sp.ends[t], int(std::lround(value[sector_vars[s][sp.sectors[t]]])));
        if(pc.size() < 2) pc.clear();  // one piece: even spacing
      }
    }
    // The curves along the sweep of a multisweep's walls: their nodes at the heights of the caps'
    // levels that they pass, and evenly between (pieces from level to level), so that the layer
    // of a cap is at the cap's height on every wall: two walls side by side across a narrow gap
    // (a slot beside the block's side, a thin rib between pockets of different depths), evenly
    // spaced each, would put one layer at different heights across the gap and shear its
    // hexahedra there. A level's height is that of its caps flat across the sweep (their extent
    // along it within a tenth of the size), dropped where they differ by more; heights must grow
    // with the levels.
    for(const Level_profile& pr : profiles) {
      std::map<long, std::array<double, 4>> at_level;  // level -> lowest, highest and summed heights of its caps, their number
      double base = std::numeric_limits<double>::max();  // levels from the lowest (a free offset)
      for(const auto& c : pr.caps) base = (std::min)(base, value[c.first]);
      for(const auto& c : pr.caps) {
        if(!(c.second[1] - c.second[0] <= 0.1 * r.size)) continue;
        const long L = long(std::lround(value[c.first] - base));
        const double h = (c.second[0] + c.second[1]) / 2;
        auto it = at_level.find(L);
        if(it == at_level.end()) at_level[L] = {{h, h, h, 1}};
        else {
          it->second[0] = (std::min)(it->second[0], h);
          it->second[1] = (std::max)(it->second[1], h);
          it->second[2] += h;
          it->second[3] += 1;
        }
      }
      std::vector<std::pair<long, double>> prof;
      for(const auto& e : at_level)
        if(e.second[1] - e.second[0] <= 0.1 * r.size) prof.emplace_back(e.first, e.second[2] / e.second[3]);
      bool rising = prof.size() > 2;
      for(std::size_t k = 1; k < prof.size(); ++k) rising = rising && prof[k].second > prof[k - 1].second;
      if(!rising) continue;
      std::set<Index> seen;
      for(Index s : pr.linking)
        for(const auto& L : brep.surfaces[s].loops)
          for(const auto& u : L.uses) {
            const Index c = u.curve;
            if(!seen.insert(c).second || !r.curve_pieces[c].empty()) continue;
            const auto& C = brep.curves[c];
            auto ia = pr.level.find(C.source_vertex), ib = pr.level.find(C.target_vertex);
            if(ia == pr.level.end() || ib == pr.level.end()) continue;
            const long La = long(std::lround(value[ia->second] - base)), Lb = long(std::lround(value[ib->second] - base));
            const long n = r.curve_intervals[c];
            if(std::abs(Lb - La) != n || n < 2 || C.nodes.size() < 2) continue;
            // heights and arc lengths along the curve; its heights must grow from its lower level
            const double sg = Lb > La ? 1.0 : -1.0;
            std::vector<double> hh, acc(1, 0.0);
            for(std::size_t k = 0; k < C.nodes.size(); ++k) {
              hh.push_back(sg * ((brep.points[C.nodes[k]] - CGAL::ORIGIN) * pr.up));
              if(k) acc.push_back(acc.back() + std::sqrt(CGAL::squared_distance(brep.points[C.nodes[k - 1]], brep.points[C.nodes[k]])));
            }
            bool monotone = acc.back() > 0;
            for(std::size_t k = 1; k < hh.size() && monotone; ++k) monotone = hh[k] >= hh[k - 1];
            // along the sweep (within a tenth of the size across it: a drafted or tapered wall's
            // columns lean, and the imprints its slab maps carry are placed for even layers),
            bool straight = true;
            for(std::size_t k = 1; k < C.nodes.size() && straight; ++k) {
              const Vector_3 d = brep.points[C.nodes[k]] - brep.points[C.nodes[0]];
              straight = (d - (d * pr.up) * pr.up).squared_length() <= CGAL::square(0.1 * r.size);
            }
            // nor curves of a periodic surface (a window's side in a cylinder's wall: its mesher
            // puts the rows of its lattice evenly)
            for(Index t : C.surfaces) straight = straight && det.surfaces[t].scheme != Surface_scheme::PERIODIC;
            if(!monotone || !straight) continue;
            // the profile's levels strictly between the curve's ends, at the curve's point of that height
            std::vector<std::pair<double, int>> pieces;
            const long lo = (std::min)(La, Lb), hi = (std::max)(La, Lb);
            long last = sg > 0 ? lo : hi;
            double last_f = 0;
            std::vector<std::pair<long, double>> along = prof;  // in the curve's node order
            if(sg < 0) std::reverse(along.begin(), along.end());
            for(const auto& q : along) {
              if(q.first <= lo || q.first >= hi) continue;
              const double h = sg * q.second;  // along the curve's node order
              if(!(h > hh.front() && h < hh.back())) continue;
              std::size_t k = 1;
              while(k + 1 < hh.size() && hh[k] < h) ++k;
              const double w = hh[k] > hh[k - 1] ? (h - hh[k - 1]) / (hh[k] - hh[k - 1]) : 0.0;
              const double f = (acc[k - 1] + w * (acc[k] - acc[k - 1])) / acc.back();
              if(!(f > last_f)) continue;
              pieces.emplace_back(f, int(std::abs(q.first - last)));
              last = q.first;
              last_f = f;
            }
            if(pieces.empty()) continue;
            pieces.emplace_back(1.0, int(std::abs((sg > 0 ? hi : lo) - last)));
            r.curve_pieces[c] = pieces;
          }
    }
    r.crossing_nodes.assign(crossings.size(), std::vector<std::pair<Index, std::size_t>>());
    for(Index s = 0; s < ns; ++s) {
      if(crossing_breaks[s].empty() || column_group[s] == std::size_t(-1) || off[column_group[s]]) continue;
      for(const auto& sp : sector_spans[s]) {
        std::size_t at = 0;  // the node at the start of sector t
        for(std::size_t t = 0; t < sp.breaks.size(); ++t) {
          for(std::size_t k = 0; k < crossing_breaks[s].size(); ++k)
            if(crossing_breaks[s][k] == sp.breaks[t]) r.crossing_nodes[crossing_ids[s][k]].emplace_back(sp.curve, at);
          if(t < sp.sectors.size()) at += std::size_t(std::lround(value[sector_vars[s][sp.sectors[t]]]));
        }
      }
    }
    for(auto& cn : r.crossing_nodes) {
      std::sort(cn.begin(), cn.end());
      cn.erase(std::unique(cn.begin(), cn.end()), cn.end());
    }
    return r;
  }
  for(std::size_t g : conflict_groups) {
    const auto& G = P.groups[g];
    if(G.kind == P_t::SURFACE) {  // a submapped surface has two groups (closing, simple loops)
      if(std::find(r.conflict_surfaces.begin(), r.conflict_surfaces.end(), G.a) == r.conflict_surfaces.end())
        r.conflict_surfaces.push_back(G.a);
    }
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
