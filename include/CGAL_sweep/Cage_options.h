// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_CAGE_OPTIONS_H
#define CGAL_SWEEP_CAGE_OPTIONS_H

/// \file Cage_options.h
/// The value types shared by the two cage-coordinate classes, `Harmonic_cage_2` and
/// `Mean_value_cage_2` (Cai & Tautges 2014, §3): the role of an inner loop, the options of a cage
/// and the binding of points to a cage (their coordinates, eq. 6).

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Sweep {

/// What an inner loop of a cage is: a hole (the domain stops at it; Cai & Tautges 2014, Fig. 3, loops
/// `dS_1`) or an embedded loop (its points are cage vertices, but the domain continues inside it).
enum class Loop_role { HOLE, EMBEDDED };

/// Options shared by `Harmonic_cage_2` and `Mean_value_cage_2`. Every field has a default, so
/// `Cage_options()` is the common call.
struct Cage_options
{
  /// Upper bound on the edge length of the triangulation of the domain (harmonic coordinates
  /// only). 0 (default) means the bounding-box diagonal of the outer loop divided by 50.
  double max_edge_length = 0;
  /// Shape bound of CGAL's Delaunay refinement (`Delaunay_mesh_size_criteria_2`): 0.125 (default)
  /// guarantees angles of at least about 20.6 degrees.
  double shape_bound = 0.125;
  /// Role of inner loop j (loop index j+1). Missing entries (the default: empty) mean HOLE.
  std::vector<Loop_role> inner_loop_roles;
  /// A query point farther than this outside the domain is an error (`Input_error`); a point
  /// closer is snapped to the nearest cage edge. Negative (default): 1e-9 times the bounding-box
  /// diagonal. 0: strict, every point outside the closed domain is an error.
  double outside_tolerance = -1;
  /// Number of right-hand sides solved at once in `bind()` (memory: interior vertices x block).
  std::size_t block_size = 256;
};

/// Coordinates of a batch of points: `phi(p, i)` is the coordinate of point `p` with respect to
/// cage vertex `i` (global numbering: loop 0 first, then loop 1, ...). Cai & Tautges 2014, eq. (6).
struct Cage_binding_2
{
  Eigen::MatrixXd phi;
  std::size_t number_of_points() const { return std::size_t(phi.rows()); }
  std::size_t number_of_cage_vertices() const { return std::size_t(phi.cols()); }
};

} // namespace Sweep
} // namespace CGAL

#endif
