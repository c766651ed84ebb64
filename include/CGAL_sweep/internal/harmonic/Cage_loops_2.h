// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_INTERNAL_HARMONIC_CAGE_LOOPS_2_H
#define CGAL_SWEEP_INTERNAL_HARMONIC_CAGE_LOOPS_2_H

/// \file Cage_loops_2.h
/// What every cage-coordinate class shares: the validated loops, the global numbering of cage
/// vertices (loop 0 first, then loop 1, ...), the inside/outside test with a readable reason, the
/// snap of points that are outside by less than a tolerance, and the product of eq. (2).

#include <CGAL_sweep/Cage_options.h>
#include <CGAL_sweep/Error.h>
#include <CGAL_sweep/internal/harmonic/validate_loops_2.h>

#include <CGAL/Polygon_2_algorithms.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep {

namespace internal {

template <class K>
class Cage_loops_2
{
public:
  typedef typename K::Point_2 Point_2;
  typedef std::vector<std::vector<Point_2> > Loops;

  Cage_loops_2(const Loops& loops, const Cage_options& opt, const std::string& who)
    : m_loops(loops), m_options(opt), m_who(who)
  {
    validate_cage_loops_2<K>(loops, opt.inner_loop_roles, who);
    m_offsets.push_back(0);
    for(const auto& l : loops) {
      m_sizes.push_back(l.size());
      m_offsets.push_back(m_offsets.back() + l.size());
    }
    CGAL::Bbox_2 b;
    for(const auto& p : loops[0]) b += p.bbox();
    m_diagonal = std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()));
    m_tolerance = opt.outside_tolerance < 0 ? 1e-9 * m_diagonal : opt.outside_tolerance;
  }

  std::size_t number_of_loops() const { return m_loops.size(); }
  std::size_t number_of_cage_vertices() const { return m_offsets.back(); }
  /// Global index of point `i` of loop `l`.
  std::size_t cage_vertex_index(std::size_t l, std::size_t i) const { return m_offsets[l] + i; }
  const Loops& loops() const { return m_loops; }
  const Cage_options& options() const { return m_options; }
  Loop_role role(std::size_t l) const
  {
    return (l == 0 || l - 1 >= m_options.inner_loop_roles.size()) ? Loop_role::HOLE
                                                                   : m_options.inner_loop_roles[l - 1];
  }
  double diagonal() const { return m_diagonal; }
  double outside_tolerance() const { return m_tolerance; }

  /// Empty when `p` is in the closed domain (inside loop 0, not strictly inside a hole);
  /// otherwise why not.
  std::string outside_reason(const Point_2& p) const
  {
    K k;
    if(CGAL::bounded_side_2(m_loops[0].begin(), m_loops[0].end(), p, k) == CGAL::ON_UNBOUNDED_SIDE)
      return "outside the outer loop 0";
    for(std::size_t l = 1; l < m_loops.size(); ++l)
      if(role(l) == Loop_role::HOLE &&
         CGAL::bounded_side_2(m_loops[l].begin(), m_loops[l].end(), p, k) == CGAL::ON_BOUNDED_SIDE)
        return "inside hole loop " + std::to_string(l);
    return std::string();
  }

  /// Nearest point of the cage boundary: the edge from global vertex c0 to c1 and the parameter
  /// t in [0,1]; returns the distance.
  double nearest_boundary(const Point_2& p, std::size_t& c0, std::size_t& c1, double& t) const
  {
    const double px = CGAL::to_double(p.x()), py = CGAL::to_double(p.y());
    double best = std::numeric_limits<double>::infinity();
    for(std::size_t l = 0; l < m_loops.size(); ++l) {
      const std::size_t n = m_loops[l].size();
      for(std::size_t i = 0; i < n; ++i) {
        const Point_2& a = m_loops[l][i];
        const Point_2& b = m_loops[l][(i + 1) % n];
        const double ax = CGAL::to_double(a.x()), ay = CGAL::to_double(a.y());
        const double dx = CGAL::to_double(b.x()) - ax, dy = CGAL::to_double(b.y()) - ay;
        double s = ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy);
        s = (std::min)(1., (std::max)(0., s));
        const double d = std::hypot(ax + s * dx - px, ay + s * dy - py);
        if(d < best) { best = d; c0 = m_offsets[l] + i; c1 = m_offsets[l] + (i + 1) % n; t = s; }
      }
    }
    return best;
  }

  Input_error outside_error(std::size_t index, const Point_2& p, const std::string& reason, double dist) const
  {
    std::ostringstream os;
    os.precision(17);
    os << m_who << ": query point " << index << " (" << CGAL::to_double(p.x()) << ", "
       << CGAL::to_double(p.y()) << ") is outside the domain: " << reason << ", at distance " << dist
       << " from the cage (tolerance " << m_tolerance << ")";
    return Input_error(os.str());
  }

  /// Deformed cage as an n x 2 matrix, in global vertex order (checked against the cage's shape).
  Eigen::MatrixXd values_of(const Loops& deformed) const
  {
    validate_same_shape(deformed, m_sizes, m_who);
    Eigen::MatrixXd V(number_of_cage_vertices(), 2);
    for(std::size_t l = 0; l < deformed.size(); ++l)
      for(std::size_t i = 0; i < deformed[l].size(); ++i) {
        V(m_offsets[l] + i, 0) = CGAL::to_double(deformed[l][i].x());
        V(m_offsets[l] + i, 1) = CGAL::to_double(deformed[l][i].y());
      }
    return V;
  }

  /// Cai & Tautges 2014, eqs. (2) and (7): eta' = sum_i phi_i(eta) v'_i, for all bound points at once.
  std::vector<Point_2> morph(const Loops& deformed, const Cage_binding_2& binding) const
  {
    if(binding.number_of_cage_vertices() != number_of_cage_vertices()) {
      std::ostringstream os;
      os << m_who << ": binding has " << binding.number_of_cage_vertices() << " coordinates per point, the cage has "
         << number_of_cage_vertices() << " vertices";
      throw Input_error(os.str());
    }
    const Eigen::MatrixXd X = binding.phi * values_of(deformed);
    std::vector<Point_2> out;
    out.reserve(std::size_t(X.rows()));
    for(Eigen::Index r = 0; r < X.rows(); ++r) out.push_back(Point_2(X(r, 0), X(r, 1)));
    return out;
  }

protected:
  Loops m_loops;
  Cage_options m_options;
  std::string m_who;
  std::vector<std::size_t> m_sizes, m_offsets;
  double m_diagonal = 0, m_tolerance = 0;
};

} // namespace internal
} // namespace Sweep
} // namespace CGAL

#endif
