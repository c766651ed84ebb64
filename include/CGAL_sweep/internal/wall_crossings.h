// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_INTERNAL_WALL_CROSSINGS_H
#define CGAL_SWEEP_INTERNAL_WALL_CROSSINGS_H

/// \file wall_crossings.h
/// The points where the imprints of two walls of a multisweep cross (Cai & Tautges 2014,
/// Algorithm 4, intersection processing): two linking surfaces of one many-to-one or many-to-many
/// volume on disjoint levels (a blind hole from the top and one from the bottom; a pocket from the
/// top and a hole from the bottom; either of them tapered or drafted, or both in a drafted block)
/// whose outlines, seen along the sweep, cross. A wall is a periodic surface (its outline a closed
/// loop) or a mapped one with its two flat sides one curve each (its outline that curve: a side of
/// a pocket or a slot). Each
/// crossing point must be a node of both loops in the arrangement, so it is found on the B-rep's
/// polylines before the interval assignment, which puts a lattice column of each wall there
/// (internal::periodic_hole_sectors(), internal::mapped_wall_sectors()).

#include <CGAL_sweep/Faceted_brep.h>
#include <CGAL_sweep/Harmonic_cage_2.h>
#include <CGAL_sweep/detect_sweep.h>
#include <CGAL_sweep/internal/surface_measures.h>

#include <CGAL/Polygon_2_algorithms.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <memory>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep {
namespace internal {

/// One crossing point of two walls' outlines: the walls (surface indices) and the point on each
/// wall's outline (its first flat loop; a tapered wall's loop nearer the other wall; a polyline in
/// space) whose projection along the sweep, carried by the affine map of the heights between the
/// walls where there is one, is the crossing.
struct Wall_crossing
{
  Index wall[2];
  Faceted_brep::Point_3 point[2];
};

/// A point of a wall's outline nearest a vertex of another wall's outline, on disjoint levels,
/// that comes within a quarter of an interval of it without crossing it (a hole's circle that
/// passes by a pocket's corner): a column of the wall there puts a node across the narrow gap
/// from the vertex, so that the face of the arrangement between the two loops can be meshed
/// through it with one short edge instead of a sliver.
struct Wall_near_point
{
  Index wall;
  Faceted_brep::Point_3 point;
};

/// The polyline of loop `l` of surface `s`, closed implicitly (the first node is not repeated).
inline std::vector<Node_index> loop_polyline(const Faceted_brep& brep, Index s, Index l)
{
  std::vector<Node_index> p;
  for(const auto& u : brep.surfaces[s].loops[l].uses) {
    std::vector<Node_index> nn = brep.curves[u.curve].nodes;
    if(u.reversed) std::reverse(nn.begin(), nn.end());
    for(std::size_t t = 0; t + 1 < nn.size(); ++t) p.push_back(nn[t]);
  }
  return p;
}

/// The two sides of a mapped surface across one of its parameters: surface `s` is mapped
/// (Surface_scheme::MAP), of one loop whose sides of directions `p` and `p + 2` (p = 0: the i
/// sides, 1: the j sides) are one curve each; `first` gets the nodes of the side of direction `p`
/// and `second` those of direction `p + 2`, both in the loop's order. False otherwise.
inline bool mapped_wall_sides(const Faceted_brep& brep, const Detection_result& det, Index s, int p, std::vector<Node_index>& first,
                              std::vector<Node_index>& second)
{
  const auto& S = brep.surfaces[s];
  if(det.surfaces[s].scheme != Surface_scheme::MAP || S.loops.size() != 1 || det.surfaces[s].directions.size() != 1) return false;
  const auto& d = det.surfaces[s].directions[0];
  if(d.size() != S.loops[0].uses.size() || std::count(d.begin(), d.end(), p) != 1 || std::count(d.begin(), d.end(), p + 2) != 1)
    return false;
  for(int side : {p, p + 2}) {
    const auto& u = S.loops[0].uses[std::size_t(std::find(d.begin(), d.end(), side) - d.begin())];
    std::vector<Node_index> nn = brep.curves[u.curve].nodes;
    if(u.reversed) std::reverse(nn.begin(), nn.end());
    if(nn.size() < 2) return false;
    (side == p ? first : second) = nn;
  }
  return true;
}

/// The crossings of the outlines of the walls of every multisweep volume of `det`: its periodic
/// linking surfaces with two flat loops (all-i loops of the detection's directions) and its mapped
/// linking surfaces of one loop whose two sides across the sweep are one curve each, taken in
/// pairs on disjoint levels. A wall is *along* the sweep where its flat loops or sides project
/// onto each other (every node of the second within `0.1 size` of the first's projected
/// polyline: a hole, a boss or a pocket with walls parallel to the sweep); its outline is then its
/// first flat loop (closed) or the first of its two sides across the sweep (mapped_wall_sides(),
/// open). A tapered or drafted wall (a cone frustum, a drafted pocket's side) has columns that
/// move across the sweep, but each column still meets its loops at one node each: its outline
/// against the other wall of a pair is its loop nearer to that wall, which the other's imprint
/// reaches straight along the sweep where every linking surface at the heights between the two
/// walls is along it (the slab maps of the imprinting are then the identity there). Where they
/// are not, but move together by one affine map of the plane (a block drafted on every side), the
/// lower wall's near loop is carried up by that map (the slab maps reproduce affine motions) and
/// compared with the upper one's. Where no affine map fits (the drafted block's sides move inward
/// and a straight through hole beside the walls does not), it is carried up by the harmonic map of
/// the cross-sections between the two heights, which is what the slab maps are up to their
/// discretisation; where that map cannot be built either (a surface over the heights that ends
/// between them, or that is neither along the sweep nor a wall with two flat loops), two walls
/// along the sweep are compared as projected straight along it and a tapered one gives no
/// crossing. Such a pair needs both near loops flat across the sweep (within `0.1 size`) and gives
/// no crossing otherwise. A pair gives
/// none where its outlines meet at less than 10 degrees (outlines that run together), where two
/// closed outlines meet an odd number of times (a tangency), or where a
/// crossing is within `size / 16` of an end of an open outline (it would be a vertex of the wall,
/// not a column inside it). With `near`, a pair whose outlines do not cross gives a
/// Wall_near_point on one outline wherever a vertex of the other (an end of an open outline; a
/// vertex of the B-rep where a closed one turns by 30 degrees or more) comes within `size / 4` of
/// it, away from its ends: at that distance the coarse polygon of the all-quad mesher
/// (mesh_source_surfaces.h: every other boundary node, edges of two intervals) would have an edge
/// passing the vertex with angles under 14 degrees at its ends, below what Delaunay refinement
/// keeps (20.7) and cannot mend without splitting the boundary. The sweep direction is the first
/// target's normal. Deterministic: volumes, walls and segments in order.
inline std::vector<Wall_crossing> multisweep_wall_crossings(const Faceted_brep& brep, const Detection_result& det, double size,
                                                            std::vector<Wall_near_point>* near = nullptr)
{
  typedef Faceted_brep::Vector_3 V3;
  typedef std::pair<double, double> P2;
  std::vector<Wall_crossing> out;
  std::set<std::pair<Index, Index>> done;
  for(const Volume_detection& vd : det.volumes) {
    const Sweep_scheme& sw = vd.sweep;
    if(!sw.has_sweep() || sw.variety == Sweep_variety::ONE_TO_ONE || sw.targets.empty()) continue;
    const Index vi = brep.volume_index(sw.volume), ts = brep.surface_index(sw.targets[0]);
    if(vi == invalid_index || ts == invalid_index) continue;
    int o = 1;
    for(const auto& vs : brep.volumes[vi].surfaces)
      if(vs.surface == ts) o = vs.orientation;
    const V3 up = mean_normal(brep, ts) * double(o);
    if(!(up.squared_length() > 0)) continue;
    const V3 t = std::abs(up.x()) < 0.6 ? V3(1, 0, 0) : V3(0, 1, 0);
    V3 e1 = CGAL::cross_product(up, t);
    e1 = e1 / std::sqrt(e1.squared_length());
    const V3 e2 = CGAL::cross_product(up, e1);
    auto project = [&](Node_index q) {
      const V3 p = brep.points[q] - CGAL::ORIGIN;
      return P2(p * e1, p * e2);
    };
    // the squared distance from v to polyline uv (closed: around), with the segment and its
    // parameter at the nearest point
    auto nearest_on = [](const std::vector<P2>& uv, bool closed, const P2& v, std::size_t& seg, double& at) {
      double best = 1e300;
      for(std::size_t k = 0; k + (closed ? 0 : 1) < uv.size(); ++k) {
        const P2 &a = uv[k], &b = uv[(k + 1) % uv.size()];
        const double dx = b.first - a.first, dy = b.second - a.second, l2 = dx * dx + dy * dy;
        double u = l2 > 0 ? ((v.first - a.first) * dx + (v.second - a.second) * dy) / l2 : 0;
        u = (std::min)(1.0, (std::max)(0.0, u));
        const double d2 = CGAL::square(a.first + u * dx - v.first) + CGAL::square(a.second + u * dy - v.second);
        if(d2 < best) { best = d2; at = u; seg = k; }
      }
      return best;
    };
    // a wall: its two flat loops (or sides) `loop[0]`, `loop[1]` and their heights along the sweep;
    // `along` where the second projects onto the first
    struct Wall { Index s; std::vector<Node_index> loop[2]; std::vector<P2> uv[2]; double level[2], lo, hi; bool closed, along, flat[2]; };
    std::vector<Wall> walls;
    // per linking surface (in the order of sw.linking, unknown ids skipped): its surface index, the
    // heights of its loops, its wall (if it is one) and whether it stands along the sweep
    std::vector<Index> linking_index;
    std::vector<std::pair<double, double>> spans;
    std::vector<std::size_t> wall_of;
    std::vector<char> straight;
    auto height = [&](Node_index q) { return (brep.points[q] - CGAL::ORIGIN) * up; };
    for(int id : sw.linking) {
      const Index s = brep.surface_index(id);
      if(s == invalid_index) continue;
      double lo = 1e300, hi = -1e300;
      for(const auto& L : brep.surfaces[s].loops)
        for(const auto& u : L.uses)
          for(Node_index q : brep.curves[u.curve].nodes) {
            lo = (std::min)(lo, height(q));
            hi = (std::max)(hi, height(q));
          }
      linking_index.push_back(s);
      spans.emplace_back(lo, hi);
      wall_of.push_back(std::size_t(-1));
      straight.push_back(0);
      Wall w;
      w.s = s;
      std::vector<Node_index> other;
      // a mapped wall's flat sides: the pair of opposite sides whose first one keeps its height
      // along the sweep best (the detection's i and j are either way round on a linking surface)
      bool mapped = false;
      double flattest = 1e300;
      for(int p : {0, 1}) {
        std::vector<Node_index> a, b;
        if(!mapped_wall_sides(brep, det, s, p, a, b)) continue;
        double lo = 1e300, hi = -1e300;
        for(Node_index q : a) {
          const double h = (brep.points[q] - CGAL::ORIGIN) * up;
          lo = (std::min)(lo, h);
          hi = (std::max)(hi, h);
        }
        if(hi - lo < flattest) {
          flattest = hi - lo;
          w.loop[0] = a;
          other = b;
          mapped = true;
        }
      }
      if(mapped && !(flattest <= 0.1 * size * std::sqrt(up.squared_length()))) continue;  // no side across the sweep
      if(!mapped) {
        if(det.surfaces[s].scheme != Surface_scheme::PERIODIC || brep.surfaces[s].loops.size() != 2) continue;
        const auto& dirs = det.surfaces[s].directions;
        if(dirs.size() != 2) continue;
        bool flat = true;
        for(const auto& d : dirs)
          flat = flat && !d.empty() && (std::all_of(d.begin(), d.end(), [](int x) { return x == 0; }) ||
                                        std::all_of(d.begin(), d.end(), [](int x) { return x == 2; }));
        if(!flat) continue;
        w.loop[0] = loop_polyline(brep, s, 0);
        other = loop_polyline(brep, s, 1);
        if(w.loop[0].size() < 3 || other.size() < 3) continue;
      }
      w.closed = det.surfaces[s].scheme == Surface_scheme::PERIODIC;
      w.loop[1] = other;
      for(int k = 0; k < 2; ++k) {
        double h = 0, lo = 1e300, hi = -1e300;
        for(Node_index q : w.loop[k]) {
          w.uv[k].push_back(project(q));
          h += height(q);
          lo = (std::min)(lo, height(q));
          hi = (std::max)(hi, height(q));
        }
        w.level[k] = h / double(w.loop[k].size());
        w.flat[k] = hi - lo <= 0.1 * size * std::sqrt(up.squared_length());
      }
      // along the sweep: every node of the other loop on the projected polyline of this one
      const double tol2 = CGAL::square(0.1 * size);
      bool along = true;
      for(Node_index q : other) {
        std::size_t seg = 0;
        double at = 0;
        if(nearest_on(w.uv[0], w.closed, project(q), seg, at) > tol2) { along = false; break; }
      }
      w.along = along;
      straight.back() = along;
      w.lo = spans.back().first;
      w.hi = spans.back().second;
      wall_of.back() = walls.size();
      walls.push_back(w);
    }
    // a linking surface that is no wall stands along the sweep where every triangle is within a
    // degree of it (a wall with a window, a side split by a vertex)
    for(std::size_t k = 0; k < linking_index.size(); ++k) {
      if(wall_of[k] != std::size_t(-1)) continue;
      const auto& S = brep.surfaces[linking_index[k]];
      bool upright = !S.triangles.empty();
      const double ul = std::sqrt(up.squared_length());
      for(Index t : S.triangles) {
        const auto& tr = brep.triangles[t];
        const V3 n = CGAL::cross_product(brep.points[tr[1]] - brep.points[tr[0]], brep.points[tr[2]] - brep.points[tr[0]]);
        const double nl = std::sqrt(n.squared_length());
        if(nl > 0 && std::abs(n * up) > std::sin(CGAL_PI / 180) * nl * ul) { upright = false; break; }
      }
      straight[k] = upright ? 1 : 0;
    }
    // every linking surface along the sweep over the open heights (lo, hi)
    auto clear_between = [&](double lo, double hi, double eps) {
      for(std::size_t k = 0; k < spans.size(); ++k)
        if(!straight[k] && spans[k].first < hi - eps && spans[k].second > lo + eps) return false;
      return true;
    };
    // the point of polyline `uv` at arc-length fraction t (closed: around)
    auto at_fraction = [](const std::vector<P2>& uv, bool closed, double t) {
      const std::size_t n = uv.size(), m = closed ? n : n - 1;
      double total = 0;
      for(std::size_t i = 0; i < m; ++i) total += std::hypot(uv[(i + 1) % n].first - uv[i].first, uv[(i + 1) % n].second - uv[i].second);
      double goal = t * total;
      for(std::size_t i = 0; i < m; ++i) {
        const P2 &a = uv[i], &b = uv[(i + 1) % n];
        const double l = std::hypot(b.first - a.first, b.second - a.second);
        if(goal <= l || i + 1 == m) {
          const double u = l > 0 ? (std::min)(1.0, goal / l) : 0.0;
          return P2(a.first + u * (b.first - a.first), a.second + u * (b.second - a.second));
        }
        goal -= l;
      }
      return uv.front();
    };
    // the point of closed polyline `uv` in direction th from c
    auto at_angle = [](const std::vector<P2>& uv, const P2& c, double th, P2& out) {
      const double dx = std::cos(th), dy = std::sin(th);
      double best = -1;
      for(std::size_t i = 0; i < uv.size(); ++i) {
        const P2 &a = uv[i], &b = uv[(i + 1) % uv.size()];
        const double ex = b.first - a.first, ey = b.second - a.second, den = dx * ey - dy * ex;
        if(!(std::abs(den) > 0)) continue;
        const double wx = a.first - c.first, wy = a.second - c.second;
        const double r = (wx * ey - wy * ex) / den, u = (wx * dy - wy * dx) / den;
        if(u >= 0 && u <= 1 && r > best) { best = r; out = P2(c.first + r * dx, c.second + r * dy); }
      }
      return best > 0;
    };
    auto centroid = [](const std::vector<P2>& uv) {
      double x = 0, y = 0;
      for(const P2& p : uv) { x += p.first; y += p.second; }
      return P2(x / double(uv.size()), y / double(uv.size()));
    };
    // A tapered wall's column at parameter `at` (a periodic wall: the angle about its flat loops'
    // centroids; a mapped one: the arc-length fraction along its first flat side, the second side
    // running the opposite way in the loop): its ends `a` and `b` on the two flat loops or sides.
    auto column_ends = [&](const Wall& W, double at, P2& a, P2& b) {
      if(W.closed) return at_angle(W.uv[0], centroid(W.uv[0]), at, a) && at_angle(W.uv[1], centroid(W.uv[1]), at, b);
      a = at_fraction(W.uv[0], false, at);
      b = at_fraction(W.uv[1], false, 1.0 - at);
      return true;
    };
    // the point at height h of the column of W with ends a and b
    auto column_at = [](const Wall& W, const P2& a, const P2& b, double h) {
      const double f = (h - W.level[0]) / (W.level[1] - W.level[0]);
      return P2(a.first + f * (b.first - a.first), a.second + f * (b.second - a.second));
    };
    // The affine map of the plane that takes the cross-section at height g0 to the one at g1 where
    // the linking surfaces over those heights move so (a block drafted on every side): the slab
    // maps of the imprinting reproduce affine motions of their loops (harmonic and mean value
    // coordinates), so an imprint crosses the heights between two walls by that map. Fitted by
    // least squares on points of every linking surface over the heights: a wall along the sweep
    // stays put, a tapered wall's points move along its columns (a mapped wall's two flat sides
    // paired at equal fractions of their lengths, a periodic wall's two flat loops at equal
    // angles about their centroids). False where a surface over those heights is no wall with two
    // flat loops spanning them, or where the fit misses a point by more than `0.05 size`.
    struct Affine { double a[2][3]; P2 operator()(const P2& p) const { return P2(a[0][0] * p.first + a[0][1] * p.second + a[0][2], a[1][0] * p.first + a[1][1] * p.second + a[1][2]); } };
    auto gap_map = [&](double g0, double g1, double eps, Affine& M) {
      std::vector<std::pair<P2, P2>> pairs;
      for(std::size_t k = 0; k < spans.size(); ++k) {
        if(!(spans[k].first < g1 - eps && spans[k].second > g0 + eps)) continue;
        if(wall_of[k] == std::size_t(-1)) {
          if(!straight[k]) return false;
          const Index s = linking_index[k];
          for(const auto& L : brep.surfaces[s].loops)
            for(const auto& u : L.uses) {
              const P2 p = project(brep.curves[u.curve].nodes.front());
              pairs.emplace_back(p, p);
            }
          continue;
        }
        const Wall& W = walls[wall_of[k]];
        if(W.along) {
          for(const P2& p : W.uv[0]) pairs.emplace_back(p, p);
          continue;
        }
        if(!W.flat[0] || !W.flat[1] || !(std::abs(W.level[1] - W.level[0]) > 0) ||
           (std::min)(W.level[0], W.level[1]) > g0 + eps || (std::max)(W.level[0], W.level[1]) < g1 - eps)
          return false;
        const int n = 16;
        for(int t = 0; t < (W.closed ? n : n + 1); ++t) {
          P2 p0, p1;
          if(!column_ends(W, W.closed ? 2 * CGAL_PI * t / n : double(t) / n, p0, p1)) return false;
          pairs.emplace_back(column_at(W, p0, p1, g0), column_at(W, p0, p1, g1));
        }
      }
      if(pairs.size() < 3) return false;
      // least squares, centred: q - mq = L (p - mp), so that the test of the normal matrix does
      // not depend on where the part lies or on its scale
      double mp[2] = {0, 0}, mq[2] = {0, 0};
      for(const auto& pr : pairs) {
        mp[0] += pr.first.first; mp[1] += pr.first.second;
        mq[0] += pr.second.first; mq[1] += pr.second.second;
      }
      for(int i = 0; i < 2; ++i) { mp[i] /= double(pairs.size()); mq[i] /= double(pairs.size()); }
      double C[2][2] = {{0, 0}, {0, 0}}, B[2][2] = {{0, 0}, {0, 0}};  // sum d d^T, sum e d^T
      for(const auto& pr : pairs) {
        const double d[2] = {pr.first.first - mp[0], pr.first.second - mp[1]}, e[2] = {pr.second.first - mq[0], pr.second.second - mq[1]};
        for(int i = 0; i < 2; ++i)
          for(int j = 0; j < 2; ++j) { C[i][j] += d[i] * d[j]; B[i][j] += e[i] * d[j]; }
      }
      const double det = C[0][0] * C[1][1] - C[0][1] * C[1][0];
      if(!(det > 1e-12 * CGAL::square(C[0][0] + C[1][1]))) return false;
      const double Ci[2][2] = {{C[1][1] / det, -C[0][1] / det}, {-C[1][0] / det, C[0][0] / det}};
      for(int r = 0; r < 2; ++r) {
        for(int c = 0; c < 2; ++c) M.a[r][c] = B[r][0] * Ci[0][c] + B[r][1] * Ci[1][c];
        M.a[r][2] = mq[r] - M.a[r][0] * mp[0] - M.a[r][1] * mp[1];
      }
      for(const auto& pr : pairs) {
        const P2 q = M(pr.first);
        if(std::hypot(q.first - pr.second.first, q.second - pr.second.second) > 0.05 * size) return false;
      }
      return true;
    };
    // Where no affine map fits (a drafted block's sides move inward and a straight through hole
    // beside the walls stays put), the harmonic map of the cross-sections: the slab maps of the
    // imprinting are harmonic maps of the layers' loops (Cai & Tautges 2014, §3, eqs. 6-7), so an
    // imprint crosses the heights between two walls by the harmonic map that takes the
    // cross-section at g0 to the one at g1, the boundary moved as above (a wall along the sweep
    // stays put, a tapered wall's points move along its columns). The cross-section's loops are the
    // linking surfaces sliced at mid-height; each point of the slice is carried to g0 and to g1,
    // and the harmonic cage on the g0 loops (Harmonic_cage_2) morphs `in` (points at g0) onto the
    // g1 loops. It differs from the imprinting's own maps by their discretisation only: the
    // imprinting unites the columns of a crossing within a quarter of its shortest edge
    // (mesh_surfaces.h, internal::same_arrangement_columns()). False where a surface over the
    // heights does not span them, is no wall with two flat loops there and does not stand along the
    // sweep, or where the slice does not close into loops holding `in`.
    typedef Faceted_brep::Kernel CK;
    struct Gap_cage { std::unique_ptr<Harmonic_cage_2<CK>> cage; Harmonic_cage_2<CK>::Loops at1; };
    std::map<std::array<double, 3>, Gap_cage> gap_cages;  // by (g0, g1, eps): each gap's cage once, for all pairs across it
    auto gap_cage = [&](double g0, double g1, double eps, const std::vector<P2>& in, std::vector<P2>& out) {
      auto morph = [&](Gap_cage& G) {
        if(!G.cage) return false;
        try {
          std::vector<CK::Point_2> q;
          for(const P2& p : in) q.emplace_back(p.first, p.second);
          const std::vector<CK::Point_2> moved = G.cage->morph(G.at1, q);
          out.clear();
          for(const auto& m : moved) out.emplace_back(m.x(), m.y());
        } catch(const std::exception&) {
          return false;  // a point of `in` outside the cross-section
        }
        return true;
      };
      const std::array<double, 3> key = {{g0, g1, eps}};
      auto known = gap_cages.find(key);
      if(known != gap_cages.end()) return morph(known->second);
      Gap_cage& G = gap_cages[key];  // no cage until one is built below
      const double gm = 0.5 * (g0 + g1);
      // per slicing surface: how a point of its slice at gm moves to heights g0 and g1
      struct Slicer { Index s; std::size_t wall; };
      std::vector<Slicer> slicers;
      for(std::size_t k = 0; k < spans.size(); ++k) {
        if(!(spans[k].first < g1 - eps && spans[k].second > g0 + eps)) continue;
        if(!(spans[k].first <= g0 + eps && spans[k].second >= g1 - eps)) return false;  // a level between
        std::size_t w = wall_of[k];
        if(w == std::size_t(-1) || walls[w].along) {
          if(w == std::size_t(-1) && !straight[k]) return false;
          w = std::size_t(-1);
        } else {
          const Wall& W = walls[w];
          if(!W.flat[0] || !W.flat[1] || !(std::abs(W.level[1] - W.level[0]) > 0) ||
             (std::min)(W.level[0], W.level[1]) > g0 + eps || (std::max)(W.level[0], W.level[1]) < g1 - eps)
            return false;
        }
        slicers.push_back(Slicer{linking_index[k], w});
      }
      // a point p of wall W's slice at gm, carried along W's column to heights h0 and h1
      auto carry_on_wall = [&](const Wall& W, const P2& p, P2& q0, P2& q1) {
        // p's column: its angle about the centroids' axis at gm, or the fraction along the sides
        // whose column passes nearest p at gm
        double at = 0;
        if(W.closed) {
          const P2 c = column_at(W, centroid(W.uv[0]), centroid(W.uv[1]), gm);
          at = std::atan2(p.second - c.second, p.first - c.first);
        } else {
          const int n = 256;
          double best = 1e300;
          for(int i = 0; i <= n; ++i) {
            P2 a, b;
            column_ends(W, double(i) / n, a, b);
            const P2 m = column_at(W, a, b, gm);
            const double d2 = CGAL::square(m.first - p.first) + CGAL::square(m.second - p.second);
            if(d2 < best) { best = d2; at = double(i) / n; }
          }
        }
        P2 a, b;
        if(!column_ends(W, at, a, b)) return false;
        q0 = column_at(W, a, b, g0);
        q1 = column_at(W, a, b, g1);
        return true;
      };
      // the slice: a point on every triangle edge crossing gm, a segment per triangle
      std::map<std::pair<Node_index, Node_index>, std::size_t> point_of_edge;
      std::vector<P2> pt;
      std::vector<std::size_t> pt_slicer;
      std::vector<std::vector<std::size_t>> seg_of_point;
      std::vector<std::array<std::size_t, 2>> segs;
      for(std::size_t si = 0; si < slicers.size(); ++si)
        for(Index t : brep.surfaces[slicers[si].s].triangles) {
          const auto& tr = brep.triangles[t];
          std::size_t ends[2], ne = 0;
          for(int e = 0; e < 3; ++e) {
            const Node_index a = tr[e], b = tr[(e + 1) % 3];
            const double ha = height(a), hb = height(b);
            if((ha >= gm) == (hb >= gm)) continue;
            const auto key = std::make_pair((std::min)(a, b), (std::max)(a, b));
            auto it = point_of_edge.find(key);
            if(it == point_of_edge.end()) {
              const double f = (gm - ha) / (hb - ha);
              const P2 pa = project(a), pb = project(b);
              it = point_of_edge.emplace(key, pt.size()).first;
              pt.emplace_back(pa.first + f * (pb.first - pa.first), pa.second + f * (pb.second - pa.second));
              pt_slicer.push_back(si);
              seg_of_point.emplace_back();
            }
            if(ne < 2) ends[ne] = it->second;
            ++ne;
          }
          if(ne != 2) continue;
          seg_of_point[ends[0]].push_back(segs.size());
          seg_of_point[ends[1]].push_back(segs.size());
          segs.push_back({ends[0], ends[1]});
        }
      for(const auto& sp : seg_of_point)
        if(sp.size() != 2) return false;  // the slice does not close
      typedef Harmonic_cage_2<CK>::Loops Cage_loops;
      Cage_loops at0, at1;
      std::vector<char> used(segs.size(), 0);
      for(std::size_t s0 = 0; s0 < segs.size(); ++s0) {
        if(used[s0]) continue;
        std::vector<std::size_t> loop;
        std::size_t s = s0, p = segs[s0][0];
        while(!used[s]) {
          used[s] = 1;
          loop.push_back(p);
          p = segs[s][0] == p ? segs[s][1] : segs[s][0];
          s = seg_of_point[p][0] == s ? seg_of_point[p][1] : seg_of_point[p][0];
        }
        at0.emplace_back();
        at1.emplace_back();
        for(std::size_t q : loop) {
          P2 q0 = pt[q], q1 = pt[q];
          const std::size_t w = slicers[pt_slicer[q]].wall;
          if(w != std::size_t(-1) && !carry_on_wall(walls[w], pt[q], q0, q1)) return false;
          // points closer than 1e-6 size are one cage vertex
          if(!at0.back().empty() && std::hypot(at0.back().back().x() - q0.first, at0.back().back().y() - q0.second) < 1e-6 * size)
            continue;
          at0.back().emplace_back(q0.first, q0.second);
          at1.back().emplace_back(q1.first, q1.second);
        }
        while(at0.back().size() > 1 && CGAL::squared_distance(at0.back().front(), at0.back().back()) < CGAL::square(1e-6 * size)) {
          at0.back().pop_back();
          at1.back().pop_back();
        }
        if(at0.back().size() < 3) return false;
      }
      if(at0.empty()) return false;
      // the outer loop first: the largest area
      std::size_t outer = 0;
      double largest = -1;
      for(std::size_t l = 0; l < at0.size(); ++l) {
        const double a = std::abs(CGAL::polygon_area_2(at0[l].begin(), at0[l].end(), CK()));
        if(a > largest) { largest = a; outer = l; }
      }
      std::swap(at0[0], at0[outer]);
      std::swap(at1[0], at1[outer]);
      try {
        G.cage.reset(new Harmonic_cage_2<CK>(at0));
        G.at1 = at1;
      } catch(const std::exception&) {
        G.cage.reset();
        return false;  // loops that cross or touch
      }
      return morph(G);
    };
    std::set<Node_index> vertex_node;
    if(near)
      for(const auto& v : brep.vertices) vertex_node.insert(v.node);
    for(std::size_t i = 0; i < walls.size(); ++i)
      for(std::size_t j = i + 1; j < walls.size(); ++j) {
        const Wall &A = walls[i], &B = walls[j];
        const double eps = 1e-6 * (std::max)(A.hi - A.lo, B.hi - B.lo);
        // overlapping levels: walls that cannot cross without meeting in space; two along the sweep
        // may still pass close by (a thin rib between two pockets): their near points only
        const bool overlapping = !(A.hi <= B.lo + eps || B.hi <= A.lo + eps);
        // walls stacked on one loop (a countersink's cone on its bore) meet there in space: one
        // outline seen along the sweep, whose facets would cross at their nodes
        bool stacked = false;
        for(const auto& LA : brep.surfaces[A.s].loops)
          for(const auto& ua : LA.uses)
            for(const auto& LB : brep.surfaces[B.s].loops)
              for(const auto& ub : LB.uses) stacked = stacked || ua.curve == ub.curve;
        if(stacked) continue;
        if(overlapping && (!near || !A.along || !B.along)) continue;
        // the outlines compared: the first loops of walls along the sweep; of a tapered (drafted)
        // wall, its loop nearer the other wall, which the other's imprint reaches straight along
        // the sweep where every linking surface between them is along it (the slab maps are the
        // identity there), else carried up by the affine map of the heights between (gap_map());
        // the crossing point is then on that loop, and the column through it is the wall's there
        int ka = 0, kb = 0;
        const bool below = A.hi <= B.lo + eps;  // A under B
        const double g0 = below ? A.hi : B.hi, g1 = below ? B.lo : A.lo;
        const bool clear = overlapping || clear_between(g0, g1, eps);
        Affine M;
        bool carry = false, caged = false;
        std::vector<P2> carried;  // the lower wall's outline at the upper wall's height
        if(!overlapping && (!A.along || !B.along || !clear)) {
          // a wall along the sweep keeps its first loop (the same outline seen along it)
          ka = A.along ? 0 : (A.level[1] > A.level[0]) == below ? 1 : 0;
          kb = B.along ? 0 : (B.level[1] > B.level[0]) == below ? 0 : 1;
          if(!A.flat[ka] || !B.flat[kb]) continue;
          carry = !clear && gap_map(g0, g1, eps, M);
          // over a gap with no affine map: carried by the harmonic map of the gap; where that
          // fails, two walls along the sweep are projected straight along it, and a tapered one
          // gives no crossing
          if(!clear && !carry) {
            caged = gap_cage(g0, g1, eps, below ? A.uv[ka] : B.uv[kb], carried);
            if(!caged && (!A.along || !B.along)) continue;
          }
        }
        if(!done.insert(std::make_pair((std::min)(A.s, B.s), (std::max)(A.s, B.s))).second) continue;
        std::vector<Wall_crossing> found;
        bool grazing = false;
        if(carry)
          for(const P2& p : (below ? A.uv[ka] : B.uv[kb])) carried.push_back(M(p));
        const std::vector<P2>&Au = (carry || caged) && below ? carried : A.uv[ka], &Bu = (carry || caged) && !below ? carried : B.uv[kb];
        const std::vector<Node_index>&Al = A.loop[ka], &Bl = B.loop[kb];
        const std::size_t na = Au.size(), nb = Bu.size();
        // how far along an open outline a crossing is, from either end
        auto near_end = [&](const Wall& W, const std::vector<P2>& uv, std::size_t seg, double t) {
          if(W.closed) return false;
          double before = 0, total = 0;
          for(std::size_t i = 0; i + 1 < uv.size(); ++i) {
            const double l = std::hypot(uv[i + 1].first - uv[i].first, uv[i + 1].second - uv[i].second);
            if(i < seg) before += l;
            if(i == seg) before += t * l;
            total += l;
          }
          return (std::min)(before, total - before) < 0.0625 * size;
        };
        for(std::size_t a = 0; !overlapping && a + (A.closed ? 0 : 1) < na; ++a) {
          const P2 &p0 = Au[a], &p1 = Au[(a + 1) % na];
          for(std::size_t b = 0; b + (B.closed ? 0 : 1) < nb; ++b) {
            const P2 &q0 = Bu[b], &q1 = Bu[(b + 1) % nb];
            const double rx = p1.first - p0.first, ry = p1.second - p0.second, sx = q1.first - q0.first, sy = q1.second - q0.second;
            const double den = rx * sy - ry * sx;
            if(!(std::abs(den) > 0)) continue;
            const double wx = q0.first - p0.first, wy = q0.second - p0.second;
            const double s = (wx * sy - wy * sx) / den, u = (wx * ry - wy * rx) / den;
            if(!(s >= 0 && s < 1 && u >= 0 && u < 1)) continue;  // half-open: a crossing at a node once
            // outlines that run together (the same circle on two levels, a groove) touch at grazing
            // angles where their facets differ: no crossing of the pair is taken then
            if(std::abs(den) < std::sin(10 * CGAL_PI / 180) * std::sqrt((rx * rx + ry * ry) * (sx * sx + sy * sy))) {
              grazing = true;
              continue;
            }
            if(near_end(A, Au, a, s) || near_end(B, Bu, b, u)) {  // at a vertex of a mapped wall, or too close to one
              grazing = true;
              continue;
            }
            const Faceted_brep::Point_3 &x0 = brep.points[Al[a]], &x1 = brep.points[Al[(a + 1) % na]];
            const Faceted_brep::Point_3 &y0 = brep.points[Bl[b]], &y1 = brep.points[Bl[(b + 1) % nb]];
            Wall_crossing c;
            c.wall[0] = A.s;
            c.wall[1] = B.s;
            c.point[0] = x0 + s * (x1 - x0);
            c.point[1] = y0 + u * (y1 - y0);
            found.push_back(c);
          }
        }
        if(!grazing && (found.size() % 2 == 0 || !A.closed || !B.closed)) out.insert(out.end(), found.begin(), found.end());
        if(!near || !found.empty() || grazing) continue;
        // outlines that do not cross: a vertex of one within a quarter of an interval of the other
        for(int side = 0; side < 2; ++side) {
          const Wall& W = side ? B : A;
          const Wall& O = side ? A : B;
          const std::vector<P2>& Wu = side ? Bu : Au;
          const std::vector<P2>& Ou = side ? Au : Bu;
          const std::vector<Node_index>& Ol = side ? Al : Bl;
          const std::size_t nw = Wu.size(), no = Ou.size();
          for(std::size_t i = 0; i < nw; ++i) {
            // a vertex: an end of an open outline, or a vertex of the B-rep where a closed one turns
            // by 30 degrees or more (not a facet node of a small circle)
            if(W.closed || (i != 0 && i + 1 != nw)) {
              if(!W.closed || !vertex_node.count((side ? Bl : Al)[i])) continue;
              const P2 &a = Wu[(i + nw - 1) % nw], &b = Wu[i], &c = Wu[(i + 1) % nw];
              const double ux = b.first - a.first, uy = b.second - a.second, vx = c.first - b.first, vy = c.second - b.second;
              const double lu = std::hypot(ux, uy), lv = std::hypot(vx, vy);
              if(!(lu > 0 && lv > 0) || (ux * vx + uy * vy) / (lu * lv) > std::cos(30 * CGAL_PI / 180)) continue;
            }
            double at = 0;
            std::size_t seg = 0;
            const double best = nearest_on(Ou, O.closed, Wu[i], seg, at);
            if(!(std::sqrt(best) < 0.25 * size) || near_end(O, Ou, seg, at)) continue;
            const Faceted_brep::Point_3 &y0 = brep.points[Ol[seg]], &y1 = brep.points[Ol[(seg + 1) % no]];
            const Faceted_brep::Point_3 x = y0 + at * (y1 - y0);
            // once per point (a corner ends two sides of a pocket)
            if(std::none_of(near->begin(), near->end(), [&](const Wall_near_point& q) {
                 return q.wall == O.s && CGAL::squared_distance(q.point, x) < CGAL::square(0.0625 * size);
               }))
              near->push_back(Wall_near_point{O.s, x});
          }
        }
      }
  }
  return out;
}

} // namespace internal
} // namespace Sweep
} // namespace CGAL

#endif
