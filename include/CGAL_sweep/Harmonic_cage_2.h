// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_HARMONIC_CAGE_2_H
#define CGAL_SWEEP_HARMONIC_CAGE_2_H

/// \file Harmonic_cage_2.h
/// Cage-based morphing between sweep layers (Cai & Tautges, "Surface mesh generation based on
/// imprinting of S-T edge patches", IMR 2014, §3, eqs. 1-2 and 6-7).
///
/// `Harmonic_cage_2` computes harmonic coordinates (Joshi et al. 2007) on a multiply-connected
/// 2-D cage: an outer loop and any number of inner loops (holes or embedded loops). The domain is
/// triangulated with CGAL's constrained Delaunay triangulation and Delaunay refinement, the
/// cotangent Laplacian is assembled and factored once (`Eigen_solver_traits` with
/// `SimplicialLDLT`), and coordinates are evaluated by point location and linear interpolation.
///
/// Two ways to morph:
///  - `bind(points)` then `morph(deformed, binding)`: the full phi matrix (points x cage
///    vertices), eqs. (6)-(7). Cost: min(cage vertices, 3 x points) back-substitutions.
///  - `morph(deformed, points)`: the fast path. Because x(p) = sum_i phi_i(p) v'_i is itself the
///    harmonic function with boundary data v' (piecewise linear along cage edges), it is ONE solve
///    with two right-hand sides, whatever the cage size. No phi is stored.
///
/// `Mean_value_cage_2` has the same interface with closed-form mean value coordinates (CGAL's
/// `mean_value_coordinates_2` for one loop, Hormann & Floater 2006 for several).
///
/// Requires Eigen 3 (link `CGAL::Eigen3_support`).

#include <CGAL_sweep/Cage_options.h>
#include <CGAL_sweep/Error.h>
#include <CGAL_sweep/internal/harmonic/Cage_loops_2.h>
#include <CGAL_sweep/internal/harmonic/validate_loops_2.h>

#include <Eigen/Core>
#include <CGAL/Eigen_solver_traits.h>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/property_map.h>
#include <CGAL/spatial_sort.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep {

namespace internal {
/// Per-vertex data of the domain triangulation.
struct Harmonic_vertex_info
{
  std::size_t id = std::size_t(-1);   // domain vertex index
  std::size_t cage = std::size_t(-1); // global cage vertex index, or -1
  std::size_t edge = std::size_t(-1); // Steiner point: global index of the start vertex of its cage edge
  std::size_t edge_end = std::size_t(-1);
  double t = 0;                       // Steiner point: parameter along the cage edge
};
} // namespace internal

/// Where a point lies in the discretised domain: up to three domain vertices and weights (the
/// barycentric coordinates in the located triangle, or the linear weights on a cage edge).
struct Domain_location_2
{
  std::array<std::size_t, 3> vertex{{0, 0, 0}};
  std::array<double, 3> weight{{0, 0, 0}};
};

/// Harmonic coordinates on a multiply-connected cage (Cai & Tautges 2014, §3.3, eq. 6, computed by
/// solving Laplace's equation as in its refs. [13, 19]).
///
/// \tparam Kernel a CGAL kernel, e.g. `Exact_predicates_inexact_constructions_kernel`
/// \tparam SolverTraits a model of CGAL's `SparseLinearAlgebraWithFactorTraits_d`, by default
/// `Eigen_solver_traits<Eigen::SimplicialLDLT<Eigen_sparse_matrix<double>::EigenType> >`
template <class Kernel,
          class SolverTraits = CGAL::Eigen_solver_traits<
            Eigen::SimplicialLDLT<typename CGAL::Eigen_sparse_matrix<double>::EigenType> > >
class Harmonic_cage_2 : private internal::Cage_loops_2<Kernel>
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
  typedef std::vector<Domain_location_2> Located_points;

private:
  typedef CGAL::Triangulation_vertex_base_with_info_2<internal::Harmonic_vertex_info, Kernel> Vb;
  typedef CGAL::Delaunay_mesh_face_base_2<Kernel> Fb;
  typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
  typedef CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag> CDT;
  typedef CGAL::Delaunay_mesh_size_criteria_2<CDT> Criteria;
  typedef typename CDT::Vertex_handle Vertex_handle;
  typedef typename CDT::Face_handle Face_handle;
  typedef Eigen::SparseMatrix<double> Sparse;
  typedef typename SolverTraits::Matrix Solver_matrix;

public:
  /// Builds the domain and factors the Laplacian. `loops[0]` is the outer loop, `loops[j]` for
  /// j >= 1 the inner loops (role from `options.inner_loop_roles`, HOLE by default). Loops may be
  /// given in either orientation; point `i` of loop `l` is cage vertex `cage_vertex_index(l, i)`.
  /// \throws Input_error for fewer than three points, repeated points, self-intersecting or
  /// crossing loops, inner loops outside the outer loop or inside a hole (the message names the
  /// loop and point).
  explicit Harmonic_cage_2(const Loops& loops, const Cage_options& options = Cage_options())
    : Base(loops, options, "Harmonic_cage_2")
  {
    build();
  }

  Harmonic_cage_2(const Harmonic_cage_2&) = delete; // the solver keeps a pointer to m_A
  Harmonic_cage_2& operator=(const Harmonic_cage_2&) = delete;

  /// \name Discretised domain
  /// @{
  std::size_t number_of_domain_vertices() const { return m_points.size(); }
  std::size_t number_of_interior_vertices() const { return m_num_interior; }
  std::size_t number_of_domain_triangles() const { return m_triangles.size(); }
  const std::vector<Point_2>& domain_points() const { return m_points; }
  const std::vector<std::array<std::size_t, 3> >& domain_triangles() const { return m_triangles; }
  /// The edge-length bound actually used by the refinement.
  double max_edge_length() const { return m_h; }
  /// @}

  /// True when `p` lies in the closed domain (or within the outside tolerance of it).
  bool is_in_domain(const Point_2& p) const
  {
    Domain_location_2 loc;
    Face_handle hint;
    return try_locate(p, hint, loc);
  }

  /// Locates a batch of points (spatially sorted internally, each location used as the hint for the
  /// next). \throws Input_error naming the first point outside the domain.
  Located_points locate(const std::vector<Point_2>& points) const
  {
    Located_points out(points.size());
    std::vector<std::size_t> order(points.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    typedef CGAL::Pointer_property_map<Point_2> Pmap;
    typedef CGAL::Spatial_sort_traits_adapter_2<Kernel, typename Pmap::const_type> Sort_traits;
    if(!points.empty())
      CGAL::spatial_sort(order.begin(), order.end(), Sort_traits(CGAL::make_property_map(points)));
    Face_handle hint;
    for(std::size_t k : order)
      if(!try_locate(points[k], hint, out[k])) throw outside(k, points[k]);
    return out;
  }

  /// Harmonic coordinates of one point (one value per cage vertex, global numbering).
  /// \throws Input_error when `p` is outside the domain.
  std::vector<double> coordinates(const Point_2& p)
  {
    const Cage_binding_2 b = bind(std::vector<Point_2>(1, p));
    return std::vector<double>(b.phi.data(), b.phi.data() + b.phi.size());
  }

  /// Binding (Cai & Tautges 2014, §3.1 step 2, eq. 6): the coordinates of every point, as a dense
  /// points x cage-vertices matrix. Uses one factorisation and min(n, s) back-substitutions,
  /// n = cage vertices, s = interior domain vertices of the triangles holding the points (adjoint
  /// solve when s < n). \throws Input_error when a point is outside the domain.
  Cage_binding_2 bind(const std::vector<Point_2>& points)
  {
    const Located_points loc = locate(points);
    const std::size_t n = this->number_of_cage_vertices();
    // Interior unknowns needed.
    std::vector<std::size_t> slot(m_num_interior, std::size_t(-1));
    std::vector<std::size_t> needed;
    for(const auto& l : loc)
      for(int k = 0; k < 3; ++k) {
        const long d = m_dof[l.vertex[k]];
        if(l.weight[k] != 0 && d >= 0 && slot[std::size_t(d)] == std::size_t(-1)) {
          slot[std::size_t(d)] = needed.size();
          needed.push_back(std::size_t(d));
        }
      }
    const std::size_t s = needed.size();
    Eigen::MatrixXd phiS(s, n);
    const std::size_t bs = (std::max)(std::size_t(1), this->options().block_size);
    if(s > 0) {
      if(s < n) {
        // Adjoint: rows of A^-1 (B G) = (A^-1 E_S)^T (B G) since A is symmetric.
        for(std::size_t k0 = 0; k0 < s; k0 += bs) {
          const std::size_t kb = (std::min)(bs, s - k0);
          Eigen::MatrixXd E = Eigen::MatrixXd::Zero(m_num_interior, kb);
          for(std::size_t k = 0; k < kb; ++k) E(needed[k0 + k], k) = 1;
          const Eigen::MatrixXd W = solve(E);
          phiS.middleRows(k0, kb) = (m_BG.transpose() * W).transpose();
        }
      } else {
        for(std::size_t c0 = 0; c0 < n; c0 += bs) {
          const std::size_t cb = (std::min)(bs, n - c0);
          const Eigen::MatrixXd R = Eigen::MatrixXd(m_BG.middleCols(c0, cb));
          const Eigen::MatrixXd X = solve(R);
          for(std::size_t k = 0; k < s; ++k) phiS.block(k, c0, 1, cb) = X.row(needed[k]);
        }
      }
    }
    Cage_binding_2 out;
    out.phi = Eigen::MatrixXd::Zero(points.size(), n);
    for(std::size_t p = 0; p < loc.size(); ++p)
      for(int k = 0; k < 3; ++k) {
        const double w = loc[p].weight[k];
        if(w == 0) continue;
        const long d = m_dof[loc[p].vertex[k]];
        if(d >= 0) {
          out.phi.row(p) += w * phiS.row(slot[std::size_t(d)]);
        } else {
          const std::size_t b = std::size_t(-1 - d);
          out.phi(p, m_bnd_c0[b]) += w * (1 - m_bnd_t[b]);
          out.phi(p, m_bnd_c1[b]) += w * m_bnd_t[b];
        }
      }
    return out;
  }

  /// Harmonic extension of per-cage-vertex values (n x d, global numbering) to all domain vertices
  /// (N x d): boundary data piecewise linear along cage edges, one solve with d right-hand sides.
  Eigen::MatrixXd harmonic_extension(const Eigen::MatrixXd& cage_values)
  {
    if(std::size_t(cage_values.rows()) != this->number_of_cage_vertices())
      throw Input_error("Harmonic_cage_2: " + std::to_string(cage_values.rows()) +
                        " cage values given for " + std::to_string(this->number_of_cage_vertices()) +
                        " cage vertices");
    const Eigen::MatrixXd g = m_G * cage_values;
    Eigen::MatrixXd uI;
    if(m_num_interior > 0) uI = solve(Eigen::MatrixXd(m_B * g));
    Eigen::MatrixXd out(m_points.size(), cage_values.cols());
    for(std::size_t v = 0; v < m_points.size(); ++v) {
      const long d = m_dof[v];
      if(d >= 0) out.row(v) = uI.row(d);
      else out.row(v) = g.row(-1 - d);
    }
    return out;
  }

  /// Values at located points of the harmonic function with the given cage values (m x d).
  Eigen::MatrixXd interpolate(const Eigen::MatrixXd& cage_values, const Located_points& loc)
  {
    const Eigen::MatrixXd ext = harmonic_extension(cage_values);
    Eigen::MatrixXd out(Eigen::Index(loc.size()), cage_values.cols());
    // column by column: both matrices are column-major, and callers pass many columns at once
    // (e.g. three per sweep layer for a block of layers)
    for(Eigen::Index c = 0; c < out.cols(); ++c) {
      const double* e = ext.col(c).data();
      double* x = out.col(c).data();
      for(std::size_t p = 0; p < loc.size(); ++p) {
        const Domain_location_2& l = loc[p];
        x[p] = l.weight[0] * e[l.vertex[0]] + l.weight[1] * e[l.vertex[1]] + l.weight[2] * e[l.vertex[2]];
      }
    }
    return out;
  }

  /// Eqs. (2)/(7) with a stored binding.
  using Base::morph;

  /// Fast path of eqs. (2)/(7): moved positions of located points for the deformed cage (same loop
  /// structure as the cage), with one Laplace solve and no phi matrix.
  std::vector<Point_2> morph(const Loops& deformed, const Located_points& loc)
  {
    const Eigen::MatrixXd X = interpolate(this->values_of(deformed), loc);
    std::vector<Point_2> out;
    out.reserve(loc.size());
    for(Eigen::Index r = 0; r < X.rows(); ++r) out.push_back(Point_2(X(r, 0), X(r, 1)));
    return out;
  }

  /// Fast path: locate then morph. \throws Input_error when a point is outside the domain.
  std::vector<Point_2> morph(const Loops& deformed, const std::vector<Point_2>& points)
  {
    return morph(deformed, locate(points));
  }

  /// Moved positions of all domain vertices (e.g. to draw the deformed triangulation).
  std::vector<Point_2> morph_domain(const Loops& deformed)
  {
    const Eigen::MatrixXd X = harmonic_extension(this->values_of(deformed));
    std::vector<Point_2> out;
    out.reserve(m_points.size());
    for(Eigen::Index r = 0; r < X.rows(); ++r) out.push_back(Point_2(X(r, 0), X(r, 1)));
    return out;
  }

private:
  // Back-substitution through the solver traits' own interface (`linear_solver` after `factor`,
  // as in CGAL's Heat_method_3), one right-hand side at a time, so that any model of
  // `SparseLinearAlgebraWithFactorTraits_d` works.
  Eigen::MatrixXd solve(const Eigen::MatrixXd& rhs)
  {
    typedef typename SolverTraits::Vector Solver_vector;
    const int n = int(rhs.rows());
    Eigen::MatrixXd X(rhs.rows(), rhs.cols());
    Solver_vector b(n), x(n);
    for(Eigen::Index c = 0; c < rhs.cols(); ++c) {
      for(int i = 0; i < n; ++i) b[i] = rhs(i, c);
      if(!m_solver.linear_solver(b, x))
        throw std::runtime_error("Harmonic_cage_2: sparse back-substitution failed");
      for(int i = 0; i < n; ++i) X(i, c) = x[i];
    }
    return X;
  }

  static bool in_domain(const CDT& cdt, Face_handle f) { return !cdt.is_infinite(f) && f->is_in_domain(); }

  Input_error outside(std::size_t k, const Point_2& p) const
  {
    std::size_t c0 = 0, c1 = 0;
    double t = 0;
    const double d = this->nearest_boundary(p, c0, c1, t);
    std::string reason = this->outside_reason(p);
    if(reason.empty()) reason = "on the boundary but not in a triangle of the domain";
    return this->outside_error(k, p, reason, d);
  }

  bool try_locate(const Point_2& p, Face_handle& hint, Domain_location_2& loc) const
  {
    typename CDT::Locate_type lt;
    int li = 0;
    const Face_handle f = m_cdt.locate(p, lt, li, hint);
    Face_handle g;
    if(lt == CDT::FACE || lt == CDT::EDGE) {
      if(in_domain(m_cdt, f)) g = f;
      else if(lt == CDT::EDGE && in_domain(m_cdt, f->neighbor(li))) g = f->neighbor(li);
    } else if(lt == CDT::VERTEX) {
      auto fc = m_cdt.incident_faces(f->vertex(li)), done = fc;
      do {
        if(in_domain(m_cdt, fc)) { g = fc; break; }
      } while(++fc != done);
    }
    if(g != Face_handle()) {
      hint = g;
      const Point_2* q[3] = {&g->vertex(0)->point(), &g->vertex(1)->point(), &g->vertex(2)->point()};
      auto area = [](const Point_2& a, const Point_2& b, const Point_2& c) {
        return (CGAL::to_double(b.x()) - CGAL::to_double(a.x())) * (CGAL::to_double(c.y()) - CGAL::to_double(a.y())) -
               (CGAL::to_double(b.y()) - CGAL::to_double(a.y())) * (CGAL::to_double(c.x()) - CGAL::to_double(a.x()));
      };
      double w[3] = {area(p, *q[1], *q[2]), area(*q[0], p, *q[2]), area(*q[0], *q[1], p)};
      double sum = 0;
      for(double& x : w) { x = (std::max)(0., x); sum += x; }
      for(int k = 0; k < 3; ++k) {
        loc.vertex[k] = g->vertex(k)->info().id;
        loc.weight[k] = w[k] / sum;
      }
      return true;
    }
    // Outside: snap to the nearest cage edge when within the tolerance.
    std::size_t c0 = 0, c1 = 0;
    double t = 0;
    const double d = this->nearest_boundary(p, c0, c1, t);
    if(!(d <= this->outside_tolerance())) return false; // also rejects every d > 0 when strict (0)
    loc.vertex = {{m_cage_vertex[c0], m_cage_vertex[c1], m_cage_vertex[c1]}};
    loc.weight = {{1 - t, t, 0}};
    return true;
  }

  void build()
  {
    const Loops& loops = this->loops();
    const Cage_options& opt = this->options();
    m_h = opt.max_edge_length > 0 ? opt.max_edge_length : this->diagonal() / 50.;
    if(!(opt.shape_bound > 0) || opt.shape_bound > 0.25)
      throw Input_error("Harmonic_cage_2: shape_bound must be in (0, 0.25], got " + std::to_string(opt.shape_bound));

    // 1. Constrained Delaunay triangulation of all loops.
    std::vector<std::vector<Vertex_handle> > vh(loops.size());
    Vertex_handle hint;
    for(std::size_t l = 0; l < loops.size(); ++l)
      for(std::size_t i = 0; i < loops[l].size(); ++i) {
        hint = m_cdt.insert(loops[l][i], hint == Vertex_handle() ? Face_handle() : hint->face());
        hint->info().cage = this->cage_vertex_index(l, i);
        vh[l].push_back(hint);
      }
    for(std::size_t l = 0; l < loops.size(); ++l)
      for(std::size_t i = 0; i < loops[l].size(); ++i)
        m_cdt.insert_constraint(vh[l][i], vh[l][(i + 1) % loops[l].size()]);

    // 2. Seeds in the holes: the centroid of the triangle on the hole side of its first edge.
    std::vector<Point_2> seeds;
    for(std::size_t l = 1; l < loops.size(); ++l) {
      if(this->role(l) != Loop_role::HOLE) continue;
      Face_handle f;
      int i = 0;
      if(!m_cdt.is_edge(vh[l][0], vh[l][1], f, i))
        throw std::logic_error("Harmonic_cage_2: constraint of hole loop " + std::to_string(l) + " was split");
      const bool ccw = internal::signed_area_2(loops[l]) > 0;
      const bool f_left = f->vertex(f->ccw(i)) == vh[l][0];
      const Face_handle inside = (f_left == ccw) ? f : f->neighbor(i);
      seeds.push_back(CGAL::centroid(inside->vertex(0)->point(), inside->vertex(1)->point(), inside->vertex(2)->point()));
    }

    // 3. Delaunay refinement; seeds mark the components that are not meshed.
    CGAL::refine_Delaunay_mesh_2(m_cdt, seeds.begin(), seeds.end(), Criteria(opt.shape_bound, m_h), false);

    // 4. Number the vertices, find on which cage edge each Steiner point of a constraint lies.
    for(auto v = m_cdt.finite_vertices_begin(); v != m_cdt.finite_vertices_end(); ++v) {
      v->info().id = m_points.size();
      m_points.push_back(v->point());
    }
    m_cage_vertex.assign(this->number_of_cage_vertices(), 0);
    for(std::size_t l = 0; l < loops.size(); ++l)
      for(std::size_t i = 0; i < loops[l].size(); ++i) m_cage_vertex[this->cage_vertex_index(l, i)] = vh[l][i]->info().id;
    for(std::size_t l = 0; l < loops.size(); ++l)
      for(std::size_t i = 0; i < loops[l].size(); ++i)
        mark_steiner_points(vh[l][i], vh[l][(i + 1) % loops[l].size()], this->cage_vertex_index(l, i),
                            this->cage_vertex_index(l, (i + 1) % loops[l].size()));

    // 5. Degrees of freedom: interior unknowns >= 0, boundary (Dirichlet) -1-b.
    m_dof.assign(m_points.size(), 0);
    std::vector<bool> used(m_points.size(), false);
    for(auto f = m_cdt.finite_faces_begin(); f != m_cdt.finite_faces_end(); ++f) {
      if(!f->is_in_domain()) continue;
      m_triangles.push_back({{f->vertex(0)->info().id, f->vertex(1)->info().id, f->vertex(2)->info().id}});
      for(int k = 0; k < 3; ++k) used[f->vertex(k)->info().id] = true;
    }
    for(auto v = m_cdt.finite_vertices_begin(); v != m_cdt.finite_vertices_end(); ++v) {
      const auto& in = v->info();
      if(in.cage != std::size_t(-1) || in.edge != std::size_t(-1)) {
        m_dof[in.id] = -1 - long(m_bnd_c0.size());
        m_bnd_c0.push_back(in.cage != std::size_t(-1) ? in.cage : in.edge);
        m_bnd_c1.push_back(in.cage != std::size_t(-1) ? in.cage : in.edge_end);
        m_bnd_t.push_back(in.cage != std::size_t(-1) ? 0. : in.t);
      } else if(used[in.id]) {
        m_dof[in.id] = long(m_num_interior++);
      } else {
        throw std::logic_error("Harmonic_cage_2: a refinement vertex lies outside the domain");
      }
    }

    // 6. Cotangent Laplacian: A (interior x interior, SPD) and B (interior x boundary) with
    //    A u_I = B g for Dirichlet data g; G maps cage values to g (linear along cage edges).
    std::vector<Eigen::Triplet<double> > ta, tb, tg;
    for(const auto& t : m_triangles) {
      for(int k = 0; k < 3; ++k) {
        const std::size_t a = t[(k + 1) % 3], b = t[(k + 2) % 3];
        const Point_2& pk = m_points[t[k]];
        const double e1x = CGAL::to_double(m_points[a].x()) - CGAL::to_double(pk.x());
        const double e1y = CGAL::to_double(m_points[a].y()) - CGAL::to_double(pk.y());
        const double e2x = CGAL::to_double(m_points[b].x()) - CGAL::to_double(pk.x());
        const double e2y = CGAL::to_double(m_points[b].y()) - CGAL::to_double(pk.y());
        const double w = 0.5 * (e1x * e2x + e1y * e2y) / std::abs(e1x * e2y - e1y * e2x);
        const long da = m_dof[a], db = m_dof[b];
        if(da >= 0) ta.emplace_back(int(da), int(da), w);
        if(db >= 0) ta.emplace_back(int(db), int(db), w);
        if(da >= 0 && db >= 0) {
          ta.emplace_back(int(da), int(db), -w);
          ta.emplace_back(int(db), int(da), -w);
        } else if(da >= 0) {
          tb.emplace_back(int(da), int(-1 - db), w);
        } else if(db >= 0) {
          tb.emplace_back(int(db), int(-1 - da), w);
        }
      }
    }
    const std::size_t nb = m_bnd_c0.size();
    for(std::size_t b = 0; b < nb; ++b) {
      tg.emplace_back(int(b), int(m_bnd_c0[b]), 1 - m_bnd_t[b]);
      if(m_bnd_t[b] != 0) tg.emplace_back(int(b), int(m_bnd_c1[b]), m_bnd_t[b]);
    }
    m_B.resize(m_num_interior, nb);
    m_B.setFromTriplets(tb.begin(), tb.end());
    m_G.resize(nb, this->number_of_cage_vertices());
    m_G.setFromTriplets(tg.begin(), tg.end());
    m_BG = m_B * m_G;
    m_BG.makeCompressed();
    if(m_num_interior > 0) {
      // The Laplacian is assembled in the solver traits' own matrix type (`add_coef`).
      m_A = Solver_matrix(int(m_num_interior), int(m_num_interior));
      for(const auto& e : ta) m_A.add_coef(e.row(), e.col(), e.value());
      double D = 0;
      if(!m_solver.factor(m_A, D))
        throw std::runtime_error("Harmonic_cage_2: factorisation of the cotangent Laplacian failed");
    }
  }

  // Walks the chain of constrained edges from cage vertex a to cage vertex b.
  void mark_steiner_points(Vertex_handle a, Vertex_handle b, std::size_t ca, std::size_t cb)
  {
    const double ax = CGAL::to_double(a->point().x()), ay = CGAL::to_double(a->point().y());
    const double dx = CGAL::to_double(b->point().x()) - ax, dy = CGAL::to_double(b->point().y()) - ay;
    const double len2 = dx * dx + dy * dy;
    auto dist_to_ab = [&](const Point_2& p, double& t) {
      const double px = CGAL::to_double(p.x()) - ax, py = CGAL::to_double(p.y()) - ay;
      t = (px * dx + py * dy) / len2;
      const double s = (std::min)(1., (std::max)(0., t));
      return std::hypot(px - s * dx, py - s * dy);
    };
    Vertex_handle prev, cur = a;
    for(std::size_t guard = 0; guard <= m_points.size(); ++guard) {
      Vertex_handle best;
      double best_d = std::numeric_limits<double>::infinity(), best_t = 0;
      auto ec = m_cdt.incident_edges(cur), done = ec;
      do {
        if(m_cdt.is_infinite(*ec) || !m_cdt.is_constrained(*ec)) continue;
        const Face_handle f = ec->first;
        Vertex_handle w = f->vertex(f->cw(ec->second));
        if(w == cur) w = f->vertex(f->ccw(ec->second));
        if(w == prev) continue;
        double t = 0;
        const double d = dist_to_ab(w->point(), t);
        if(t > 0 && d < best_d) { best_d = d; best = w; best_t = t; }
      } while(++ec != done);
      if(best == Vertex_handle())
        throw std::logic_error("Harmonic_cage_2: lost the constraint chain of a cage edge");
      if(best == b) return;
      if(best->info().cage != std::size_t(-1))
        throw std::logic_error("Harmonic_cage_2: a cage edge passes through another cage vertex");
      best->info().edge = ca;
      best->info().edge_end = cb;
      best->info().t = (std::min)(1., (std::max)(0., best_t));
      prev = cur;
      cur = best;
    }
    throw std::logic_error("Harmonic_cage_2: constraint chain does not end");
  }

  CDT m_cdt;
  double m_h = 0;
  std::vector<Point_2> m_points;
  std::vector<std::array<std::size_t, 3> > m_triangles;
  std::vector<long> m_dof;
  std::vector<std::size_t> m_cage_vertex; // cage vertex -> domain vertex
  std::vector<std::size_t> m_bnd_c0, m_bnd_c1;
  std::vector<double> m_bnd_t;
  std::size_t m_num_interior = 0;
  Sparse m_B, m_G, m_BG;
  Solver_matrix m_A;
  SolverTraits m_solver;
};

} // namespace Sweep
} // namespace CGAL

#endif
