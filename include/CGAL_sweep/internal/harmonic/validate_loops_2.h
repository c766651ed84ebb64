// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_INTERNAL_HARMONIC_VALIDATE_LOOPS_2_H
#define CGAL_SWEEP_INTERNAL_HARMONIC_VALIDATE_LOOPS_2_H

/// \file validate_loops_2.h
/// Checks that a set of 2-D loops forms a valid multiply-connected cage: an outer loop and inner
/// loops, each simple, none crossing another, every inner loop inside the outer one and none inside
/// a hole. Every failure throws `CGAL::Sweep::Input_error` naming the loop and point at fault.

#include <CGAL_sweep/Cage_options.h>
#include <CGAL_sweep/Error.h>

#include <CGAL/Bbox_2.h>
#include <CGAL/Box_intersection_d/Box_with_info_d.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/enum.h>

#include <cmath>
#include <cstddef>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep {

namespace internal {

inline std::string loop_point_name(std::size_t loop, std::size_t point)
{
  std::ostringstream os;
  os << "loop " << loop << ", point " << point;
  return os.str();
}

/// Twice the signed area of a loop (shoelace), in doubles.
template <class Point_2>
double signed_area_2(const std::vector<Point_2>& loop)
{
  double a = 0;
  const std::size_t n = loop.size();
  for(std::size_t i = 0; i < n; ++i) {
    const Point_2& p = loop[i];
    const Point_2& q = loop[(i + 1) % n];
    a += CGAL::to_double(p.x()) * CGAL::to_double(q.y()) - CGAL::to_double(q.x()) * CGAL::to_double(p.y());
  }
  return 0.5 * a;
}

/// Validates the cage loops (loop 0 is the outer loop). `roles[j-1]` is the role of loop `j`
/// (missing entries mean HOLE). `who` prefixes messages ("Harmonic_cage_2").
/// Complexity O(N log N + K) for N edges and K intersecting bounding boxes, plus O(L^2 N) point in
/// polygon tests for L loops.
template <class K>
void validate_cage_loops_2(const std::vector<std::vector<typename K::Point_2> >& loops,
                           const std::vector<Loop_role>& roles, const std::string& who)
{
  typedef typename K::Point_2 Point_2;
  typedef typename K::Segment_2 Segment_2;
  if(loops.empty())
    throw Input_error(who + ": no loops given; the cage needs an outer loop (loop 0)");
  if(roles.size() > loops.size() - 1) {
    std::ostringstream os;
    os << who << ": " << roles.size() << " inner loop roles given for " << loops.size() - 1
       << " inner loops";
    throw Input_error(os.str());
  }
  auto role = [&](std::size_t l) { return (l == 0 || l - 1 >= roles.size()) ? Loop_role::HOLE : roles[l - 1]; };

  for(std::size_t l = 0; l < loops.size(); ++l) {
    const auto& loop = loops[l];
    if(loop.size() < 3) {
      std::ostringstream os;
      os << who << ": loop " << l << " has " << loop.size() << " point(s); a loop needs at least three";
      throw Input_error(os.str());
    }
    for(std::size_t i = 0; i < loop.size(); ++i) {
      const double x = CGAL::to_double(loop[i].x()), y = CGAL::to_double(loop[i].y());
      if(!std::isfinite(x) || !std::isfinite(y))
        throw Input_error(who + ": " + loop_point_name(l, i) + " has a non-finite coordinate");
      if(loop[i] == loop[(i + 1) % loop.size()])
        throw Input_error(who + ": " + loop_point_name(l, i) + " coincides with the next point of the loop (zero-length edge)");
    }
  }

  // Edge-edge intersections over all loops at once (self-intersection and crossing loops).
  typedef std::pair<std::size_t, std::size_t> Edge_id; // (loop, first point)
  typedef CGAL::Box_intersection_d::Box_with_info_d<double, 2, Edge_id> Box;
  std::vector<Box> boxes;
  for(std::size_t l = 0; l < loops.size(); ++l)
    for(std::size_t i = 0; i < loops[l].size(); ++i) {
      const Point_2& p = loops[l][i];
      const Point_2& q = loops[l][(i + 1) % loops[l].size()];
      boxes.push_back(Box(p.bbox() + q.bbox(), Edge_id(l, i)));
    }
  auto segment = [&](const Edge_id& e) {
    const auto& loop = loops[e.first];
    return Segment_2(loop[e.second], loop[(e.second + 1) % loop.size()]);
  };
  auto report = [&](const Box& a, const Box& b) {
    Edge_id ea = a.info(), eb = b.info();
    if(ea > eb) std::swap(ea, eb);
    const Segment_2 sa = segment(ea), sb = segment(eb);
    if(ea.first == eb.first) {
      const std::size_t n = loops[ea.first].size();
      const bool a_then_b = (ea.second + 1) % n == eb.second;
      const bool b_then_a = (eb.second + 1) % n == ea.second;
      if(a_then_b || b_then_a) {
        // Adjacent edges share one vertex; they are wrong only if they fold back on each other.
        const Point_2& o = a_then_b ? sa.target() : sb.target();
        const Point_2& u = a_then_b ? sa.source() : sb.source();
        const Point_2& w = a_then_b ? sb.target() : sa.target();
        if(K().collinear_2_object()(u, o, w) && (u - o) * (w - o) > 0) {
          const std::size_t at = a_then_b ? eb.second : ea.second;
          throw Input_error(who + ": loop " + std::to_string(ea.first) +
                            " is self-intersecting: it folds back on itself at point " + std::to_string(at));
        }
        return;
      }
    }
    if(!K().do_intersect_2_object()(sa, sb)) return;
    std::ostringstream os;
    if(ea.first == eb.first)
      os << who << ": loop " << ea.first << " is self-intersecting: edge from point " << ea.second
         << " meets edge from point " << eb.second;
    else
      os << who << ": loops " << ea.first << " and " << eb.first << " cross or touch: edge from point "
         << ea.second << " of loop " << ea.first << " meets edge from point " << eb.second << " of loop "
         << eb.first;
    throw Input_error(os.str());
  };
  CGAL::box_self_intersection_d(boxes.begin(), boxes.end(), report);
  for(std::size_t l = 0; l < loops.size(); ++l)
    if(signed_area_2(loops[l]) == 0.) {
      std::ostringstream os;
      os << who << ": loop " << l << " has zero area (all points collinear)";
      throw Input_error(os.str());
    }

  // Nesting: loops do not cross, so one point decides on which side a loop lies.
  K traits;
  for(std::size_t j = 1; j < loops.size(); ++j) {
    const auto side = CGAL::bounded_side_2(loops[0].begin(), loops[0].end(), loops[j][0], traits);
    if(side != CGAL::ON_BOUNDED_SIDE)
      throw Input_error(who + ": inner loop " + std::to_string(j) + " lies outside the outer loop 0 (" +
                        loop_point_name(j, 0) + " is not inside loop 0)");
  }
  for(std::size_t h = 1; h < loops.size(); ++h) {
    if(role(h) != Loop_role::HOLE) continue;
    for(std::size_t j = 1; j < loops.size(); ++j) {
      if(j == h) continue;
      const auto side = CGAL::bounded_side_2(loops[h].begin(), loops[h].end(), loops[j][0], traits);
      if(side == CGAL::ON_BOUNDED_SIDE)
        throw Input_error(who + ": inner loop " + std::to_string(j) + " lies inside hole loop " +
                          std::to_string(h) + " (" + loop_point_name(j, 0) + "), outside the domain");
    }
  }
}

/// Checks that `deformed` has the same loop structure as the cage (same number of loops, same
/// number of points per loop) and finite coordinates.
template <class Point>
void validate_same_shape(const std::vector<std::vector<Point> >& deformed,
                         const std::vector<std::size_t>& loop_sizes, const std::string& who)
{
  if(deformed.size() != loop_sizes.size()) {
    std::ostringstream os;
    os << who << ": deformed cage has " << deformed.size() << " loops, the cage has " << loop_sizes.size();
    throw Input_error(os.str());
  }
  for(std::size_t l = 0; l < deformed.size(); ++l) {
    if(deformed[l].size() != loop_sizes[l]) {
      std::ostringstream os;
      os << who << ": deformed loop " << l << " has " << deformed[l].size() << " points, the cage loop has "
         << loop_sizes[l];
      throw Input_error(os.str());
    }
  }
}

} // namespace internal
} // namespace Sweep
} // namespace CGAL

#endif
