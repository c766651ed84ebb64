// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_MEAN_VALUE_CAGE_2_H
#define CGAL_SWEEP_MEAN_VALUE_CAGE_2_H

/// \file Mean_value_cage_2.h
/// Cage morphing between sweep layers with closed-form mean value coordinates, behind the same
/// interface as `Harmonic_cage_2` (Cai & Tautges 2014, §3, eqs. 1-2 and 6-7, with mean value
/// instead of harmonic coordinates). A reference for the harmonic cage: cheaper to bind, but not
/// local and negative on non-convex cages.

#include <CGAL_sweep/Cage_options.h>
#include <CGAL_sweep/Error.h>
#include <CGAL_sweep/internal/harmonic/Cage_loops_2.h>
#include <CGAL_sweep/internal/harmonic/mean_value_2.h>

#include <Eigen/Core>

#include <cstddef>
#include <iterator>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep {

/// Mean value coordinates behind the interface of `Harmonic_cage_2` (closed form, no domain
/// mesh): CGAL's `mean_value_coordinates_2` for a single loop (Floater 2003), Hormann & Floater
/// 2006 (eq. 11, signed angles, outer loop counter-clockwise and inner loops clockwise) for
/// several. Cheaper to bind than harmonic coordinates but not local and can be negative on
/// non-convex cages. Embedded inner loops enter the closed form like holes.
template <class Kernel>
class Mean_value_cage_2 : private internal::Cage_loops_2<Kernel>
{
  typedef internal::Cage_loops_2<Kernel> Base;

public:
  /// \name The cage (loop 0 first, then loop 1, ...)
  /// @{
  using Base::number_of_loops;
  using Base::number_of_cage_vertices;
  using Base::cage_vertex_index;
  using Base::loops;
  using Base::options;
  /// @}

public:
  typedef Kernel Geom_traits;
  typedef typename Kernel::Point_2 Point_2;
  typedef std::vector<std::vector<Point_2> > Loops;

  /// Same input and errors as `Harmonic_cage_2` (`max_edge_length` and `shape_bound` unused).
  explicit Mean_value_cage_2(const Loops& loops, const Cage_options& options = Cage_options())
    : Base(loops, options, "Mean_value_cage_2")
  {
    m_mv.x.resize(loops.size());
    m_mv.y.resize(loops.size());
    m_mv.id.resize(loops.size());
    for(std::size_t l = 0; l < loops.size(); ++l) {
      const bool ccw = internal::signed_area_2(loops[l]) > 0;
      const bool want_ccw = (l == 0);
      const std::size_t n = loops[l].size();
      for(std::size_t k = 0; k < n; ++k) {
        const std::size_t i = (ccw == want_ccw) ? k : n - 1 - k;
        m_mv.x[l].push_back(CGAL::to_double(loops[l][i].x()));
        m_mv.y[l].push_back(CGAL::to_double(loops[l][i].y()));
        m_mv.id[l].push_back(this->cage_vertex_index(l, i));
      }
    }
  }

  bool is_in_domain(const Point_2& p) const
  {
    if(this->outside_reason(p).empty()) return true;
    std::size_t c0, c1;
    double t;
    return this->outside_tolerance() > 0 && this->nearest_boundary(p, c0, c1, t) <= this->outside_tolerance();
  }

  /// Mean value coordinates of one point. \throws Input_error when `p` is outside the domain.
  std::vector<double> coordinates(const Point_2& p) const
  {
    std::vector<double> c(this->number_of_cage_vertices(), 0.);
    evaluate(0, p, c.data());
    return c;
  }

  /// Binding (Cai & Tautges 2014, eq. 6) with mean value coordinates. \throws Input_error naming the first
  /// point outside the domain.
  Cage_binding_2 bind(const std::vector<Point_2>& points) const
  {
    Cage_binding_2 b;
    const std::size_t n = this->number_of_cage_vertices();
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> phi(points.size(), n);
    for(std::size_t k = 0; k < points.size(); ++k) evaluate(k, points[k], phi.row(k).data());
    b.phi = phi;
    return b;
  }

  using Base::morph;

  /// Eqs. (2)/(7) without storing the binding: each point is bound and moved in turn.
  std::vector<Point_2> morph(const Loops& deformed, const std::vector<Point_2>& points) const
  {
    const Eigen::MatrixXd V = this->values_of(deformed);
    std::vector<double> c(this->number_of_cage_vertices());
    std::vector<Point_2> out;
    out.reserve(points.size());
    for(std::size_t k = 0; k < points.size(); ++k) {
      evaluate(k, points[k], c.data());
      double x = 0, y = 0;
      for(std::size_t i = 0; i < c.size(); ++i) { x += c[i] * V(i, 0); y += c[i] * V(i, 1); }
      out.push_back(Point_2(x, y));
    }
    return out;
  }

private:
  void evaluate(std::size_t index, const Point_2& p, double* out) const
  {
    const std::size_t n = this->number_of_cage_vertices();
    const std::string reason = this->outside_reason(p);
    if(!reason.empty()) {
      std::size_t c0 = 0, c1 = 0;
      double t = 0;
      const double d = this->nearest_boundary(p, c0, c1, t);
      if(this->outside_tolerance() > 0 && d <= this->outside_tolerance()) {
        for(std::size_t i = 0; i < n; ++i) out[i] = 0;
        out[c0] += 1 - t;
        out[c1] += t;
        return;
      }
      throw this->outside_error(index, p, reason, d);
    }
    if(this->number_of_loops() == 1) {
      m_buffer.clear();
      CGAL::Barycentric_coordinates::mean_value_coordinates_2(this->loops()[0], p, std::back_inserter(m_buffer),
                                                               Kernel());
      for(std::size_t i = 0; i < n; ++i) out[i] = CGAL::to_double(m_buffer[i]);
      return;
    }
    internal::mean_value_multi_loop_2(m_mv, CGAL::to_double(p.x()), CGAL::to_double(p.y()), out, n,
                                      1e-14 * this->diagonal());
  }

  internal::Mv_loops m_mv;
  mutable std::vector<typename Kernel::FT> m_buffer;
};

} // namespace Sweep
} // namespace CGAL

#endif
