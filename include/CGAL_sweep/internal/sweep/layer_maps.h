// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_INTERNAL_SWEEP_LAYER_MAPS_H
#define CGAL_SWEEP_INTERNAL_SWEEP_LAYER_MAPS_H

/// \file layer_maps.h
/// Maps from a reference sweep layer (the source or the target: boundary loops and interior nodes)
/// to another layer given by its boundary loops only. Both project every layer onto the plane of
/// its outer loop's pseudo-area normal (Cai & Tautges 2014, §3.2, eqs. 3-5) and keep each point's
/// height above that plane:
///  - `Harmonic_layer_map`: harmonic coordinates on the multiply-connected cage of the reference
///    loops (Cai & Tautges 2014, §3.3, eqs. 6-7), bound once, one Laplace solve per layer for the
///    in-plane coordinates and the change of height;
///  - `Mean_value_layer_map`: mean value coordinates of the reference loops (Hormann & Floater
///    2006, eq. 11), in closed form: no domain mesh to refine and factor, a pass over the loops'
///    vertices per point; for small moves of small layers (they can be negative on non-convex
///    loops, and nothing bounds a large move's fold);
///  - `Affine_layer_map`: the least-squares affine map between the two sets of loops (the "matrix
///    method" of Shepherd et al. 2000, §3.1.1, after Knupp 1998; least-squares form of Roca,
///    Sarrate & Huerta 2005), in the projected planes: a 2x3 matrix for (u, v) and an affine change
///    of height.
/// All reproduce rigid motions (translations, rotations, the layers of revolved and twisted sweeps)
/// and affine maps of planar layers exactly.

#include <CGAL_sweep/Harmonic_cage_2.h>
#include <CGAL_sweep/Mean_value_cage_2.h>
#include <CGAL_sweep/project_loops_to_plane.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>
#include <vector>

namespace CGAL {
namespace Sweep {
namespace internal {

template <class Kernel>
std::size_t outer_loop_index(const std::vector<std::vector<typename Kernel::Point_3> >& loops)
{
  std::size_t best = 0;
  double area = -1;
  for(std::size_t l = 0; l < loops.size(); ++l) {
    const double a = CGAL::to_double(pseudo_area_vector<Kernel>(loops[l]).squared_length());
    if(a > area) { area = a; best = l; }
  }
  return best;
}

/// Cage options for the slab maps of a multisweep's imprinting (the positions of its columns in the
/// arrangement, Layer_frame_map in imprint_multisweep.h): the domain's triangles no
/// finer than half the cage's mean edge. The boundary data is linear along the cage edges, and the
/// default bound (a fiftieth of the outer loop's diagonal, whatever the loops) put some 2500
/// vertices, 8 ms of Delaunay refinement and factorisation, into the cage of a boss top of 16
/// nodes. `loops[0]` is the outer loop.
template <class Point_2>
Cage_options slab_cage_options(const std::vector<std::vector<Point_2> >& loops)
{
  Cage_options options;
  double perimeter = 0;
  std::size_t edges = 0;
  for(const auto& L : loops) {
    for(std::size_t i = 0; i < L.size(); ++i) perimeter += std::sqrt(CGAL::to_double(CGAL::squared_distance(L[i], L[(i + 1) % L.size()])));
    edges += L.size();
  }
  if(loops.empty() || loops[0].empty() || edges == 0) return options;
  CGAL::Bbox_2 box;
  for(const auto& p : loops[0]) box += p.bbox();
  options.max_edge_length = (std::max)(std::hypot(box.xmax() - box.xmin(), box.ymax() - box.ymin()) / 50., 0.5 * perimeter / double(edges));
  return options;
}

/// Common part: the reference layer's loops in the plane of its outer loop, with heights, and the
/// interior points the same way. Loops are reordered so that the outer one comes first.
template <class Kernel>
class Layer_map_base
{
public:
  typedef typename Kernel::Point_2 Point_2;
  typedef typename Kernel::Point_3 Point_3;
  typedef std::vector<std::vector<Point_3> > Loops_3;

  Layer_map_base(const Loops_3& loops, const std::vector<Point_3>& interior)
  {
    outer_ = outer_loop_index<Kernel>(loops);
    order_.push_back(outer_);
    for(std::size_t l = 0; l < loops.size(); ++l)
      if(l != outer_) order_.push_back(l);
    const Projected_loops_2<Kernel> p = project_loops_to_plane<Kernel>(reordered(loops), 0);
    plane_ = p.plane;
    loops_ = p.loops;
    heights_ = p.heights;
    for(const Point_3& x : interior) {
      points_.push_back(plane_.to_2(x));
      point_heights_.push_back(plane_.height(x));
    }
  }

protected:
  Loops_3 reordered(const Loops_3& loops) const
  {
    Loops_3 r;
    r.reserve(loops.size());
    for(std::size_t l : order_) r.push_back(loops[l]);
    return r;
  }
  /// The layer's loops in the plane of its own outer loop: (u', v') and h' - h (change of height
  /// against the reference), one row per cage vertex, loops in cage order.
  Eigen::MatrixXd cage_values(const Loops_3& layer, Loop_plane_3<Kernel>& plane) const
  {
    const Loops_3 r = reordered(layer);
    plane = pseudo_area_plane<Kernel>(r[0], 0);
    std::size_t n = 0;
    for(const auto& l : r) n += l.size();
    Eigen::MatrixXd V(n, 3);
    std::size_t row = 0;
    for(std::size_t l = 0; l < r.size(); ++l)
      for(std::size_t i = 0; i < r[l].size(); ++i, ++row) {
        const Point_2 q = plane.to_2(r[l][i]);
        V(row, 0) = CGAL::to_double(q.x());
        V(row, 1) = CGAL::to_double(q.y());
        V(row, 2) = plane.height(r[l][i]) - heights_[l][i];
      }
    return V;
  }
  template <class Matrix>
  void lift(const Loop_plane_3<Kernel>& plane, const Matrix& X, std::vector<Point_3>& out) const
  {
    out.resize(points_.size());
    for(std::size_t j = 0; j < points_.size(); ++j)
      out[j] = plane.lift(Point_2(X(Eigen::Index(j), 0), X(Eigen::Index(j), 1)), point_heights_[j] + X(Eigen::Index(j), 2));
  }

  std::size_t outer_ = 0;
  std::vector<std::size_t> order_;
  Loop_plane_3<Kernel> plane_;
  std::vector<std::vector<Point_2> > loops_;
  std::vector<std::vector<double> > heights_;
  std::vector<Point_2> points_;
  std::vector<double> point_heights_;
};

/// Harmonic-coordinate morph of the interior nodes (Cai & Tautges 2014, eqs. 6-7).
template <class Kernel>
class Harmonic_layer_map : public Layer_map_base<Kernel>
{
  typedef Layer_map_base<Kernel> Base;

public:
  typedef typename Base::Point_3 Point_3;
  typedef typename Base::Loops_3 Loops_3;

  /// \throws Input_error when the projected reference loops are not a valid cage or an interior
  /// point projects outside it (a source too curved for its plane).
  Harmonic_layer_map(const Loops_3& loops, const std::vector<Point_3>& interior) : Base(loops, interior)
  {
    if(this->points_.empty()) return;
    cage_.reset(new Harmonic_cage_2<Kernel>(this->loops_));
    located_ = cage_->locate(this->points_);
  }

  /// Interior node positions on the layers whose boundary loops are `layers` (one Laplace solve
  /// with three right-hand sides per layer, all layers at once).
  void map(const std::vector<Loops_3>& layers, std::vector<std::vector<Point_3> >& out)
  {
    out.assign(layers.size(), std::vector<Point_3>());
    if(this->points_.empty() || layers.empty()) return;
    std::vector<Loop_plane_3<Kernel> > planes(layers.size());
    Eigen::MatrixXd V(Eigen::Index(cage_->number_of_cage_vertices()), Eigen::Index(3 * layers.size()));
    for(std::size_t k = 0; k < layers.size(); ++k) V.middleCols(Eigen::Index(3 * k), 3) = this->cage_values(layers[k], planes[k]);
    // One harmonic extension for all layers' cage values, interpolated at the located points.
    const Eigen::MatrixXd X = cage_->interpolate(V, located_);
    for(std::size_t k = 0; k < layers.size(); ++k) this->lift(planes[k], X.middleCols(Eigen::Index(3 * k), 3), out[k]);
  }

private:
  std::unique_ptr<Harmonic_cage_2<Kernel> > cage_;
  typename Harmonic_cage_2<Kernel>::Located_points located_;
};

/// Mean value morph of the interior nodes (Hormann & Floater 2006, eq. 11), same interface as
/// Harmonic_layer_map.
template <class Kernel>
class Mean_value_layer_map : public Layer_map_base<Kernel>
{
  typedef Layer_map_base<Kernel> Base;

public:
  typedef typename Base::Point_3 Point_3;
  typedef typename Base::Loops_3 Loops_3;

  /// \throws Input_error when the projected reference loops are not a valid cage or an interior
  /// point projects outside it.
  Mean_value_layer_map(const Loops_3& loops, const std::vector<Point_3>& interior) : Base(loops, interior)
  {
    if(this->points_.empty()) return;
    const Mean_value_cage_2<Kernel> cage(this->loops_);
    phi_ = cage.bind(this->points_).phi;
  }

  void map(const std::vector<Loops_3>& layers, std::vector<std::vector<Point_3> >& out)
  {
    out.assign(layers.size(), std::vector<Point_3>());
    if(this->points_.empty()) return;
    for(std::size_t k = 0; k < layers.size(); ++k) {
      Loop_plane_3<Kernel> plane;
      const Eigen::MatrixXd X = phi_ * this->cage_values(layers[k], plane);
      this->lift(plane, X, out[k]);
    }
  }

private:
  Eigen::MatrixXd phi_;
};

/// Least-squares affine map between the reference loops and a layer's loops, in their planes.
template <class Kernel>
class Affine_layer_map : public Layer_map_base<Kernel>
{
  typedef Layer_map_base<Kernel> Base;

public:
  typedef typename Base::Point_3 Point_3;
  typedef typename Base::Loops_3 Loops_3;

  Affine_layer_map(const Loops_3& loops, const std::vector<Point_3>& interior) : Base(loops, interior)
  {
    std::size_t n = 0;
    for(const auto& l : this->loops_) n += l.size();
    P_.resize(n, 3);
    std::size_t row = 0;
    for(const auto& l : this->loops_)
      for(const auto& p : l) {
        P_(row, 0) = CGAL::to_double(p.x());
        P_(row, 1) = CGAL::to_double(p.y());
        P_(row++, 2) = 1;
      }
    // Centred for conditioning: the normal matrix of the fit, factored once.
    centre_ = P_.leftCols(2).colwise().mean();
    P_.col(0).array() -= centre_(0);
    P_.col(1).array() -= centre_(1);
    solver_.compute(P_.transpose() * P_);
  }

  void map(const std::vector<Loops_3>& layers, std::vector<std::vector<Point_3> >& out)
  {
    out.assign(layers.size(), std::vector<Point_3>());
    if(this->points_.empty()) return;
    for(std::size_t k = 0; k < layers.size(); ++k) {
      Loop_plane_3<Kernel> plane;
      const Eigen::MatrixXd V = this->cage_values(layers[k], plane);
      const Eigen::Matrix3d M = solver_.solve(P_.transpose() * V);  // rows: u, v, 1
      Eigen::MatrixXd X(this->points_.size(), 3);
      for(std::size_t j = 0; j < this->points_.size(); ++j) {
        const Eigen::RowVector3d p(CGAL::to_double(this->points_[j].x()) - centre_(0),
                                   CGAL::to_double(this->points_[j].y()) - centre_(1), 1.);
        X.row(Eigen::Index(j)) = p * M;
      }
      this->lift(plane, X, out[k]);
    }
  }

private:
  Eigen::MatrixXd P_;
  Eigen::RowVector2d centre_;
  Eigen::LDLT<Eigen::Matrix3d> solver_;
};

} // namespace internal
} // namespace Sweep
} // namespace CGAL

#endif
