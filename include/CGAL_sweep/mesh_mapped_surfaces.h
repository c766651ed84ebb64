// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_MESH_MAPPED_SURFACES_H
#define CGAL_SWEEP_MESH_MAPPED_SURFACES_H

/// \file mesh_mapped_surfaces.h
/// Structured quad meshes of mapped and periodic surfaces (the linking surfaces of sweeps;
/// White & Tautges 2000, §2 "Map", "Link"): the boundary nodes come from the curve meshes, the
/// interior nodes from transfinite interpolation in the (i, j) space of the scheme, each projected
/// onto the surface's triangulation (closest point on this surface's triangles only), then
/// smoothed with the grid structure kept (Laplacian in index space, projected after each sweep,
/// an iteration kept only when the minimum scaled Jacobian does not drop). The result is checked
/// for folds (scaled Jacobian <= 0 against the surface normal).
///
/// Periodic surfaces (two loops, e.g. a cylinder side) are meshed as rings of columns between the
/// loops; the rows are marched from one loop to the other (each row moves a fraction of the
/// remaining way and is projected), which follows curved surfaces such as revolved hole walls.

#include <CGAL_sweep/assign_surface_schemes.h>
#include <CGAL_sweep/internal/surface_geometry.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <functional>
#include <queue>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Sweep {

/// A structured mesh of one surface: a grid of mesh nodes in the (i, j) space of its scheme.
/// `nodes[j * columns() + i]`; for a mapped surface i = 0..ni, j = 0..nj with row j = 0 on the
/// loop's +i side; for a periodic surface i = 0..ni-1 wraps around (column ni is column 0), row
/// 0 is loop `first_loop` and row nj the other loop. Quads (i, j), (i+1, j), (i+1, j+1), (i, j+1)
/// follow the surface's orientation unless `flipped`.
struct Structured_surface_mesh
{
  int surface = 0;
  bool periodic = false;
  std::size_t ni = 0, nj = 0;
  int first_loop = 0;
  bool flipped = false;
  std::vector<Mesh_node_index> nodes;

  std::size_t columns() const { return periodic ? ni : ni + 1; }
  Mesh_node_index at(std::size_t i, std::size_t j) const { return nodes[j * columns() + (periodic ? i % ni : i)]; }
  std::vector<Mesh_node_index> row(std::size_t j) const
  {
    return std::vector<Mesh_node_index>(nodes.begin() + j * columns(), nodes.begin() + (j + 1) * columns());
  }
  std::vector<Mesh_node_index> column(std::size_t i) const
  {
    std::vector<Mesh_node_index> c;
    for(std::size_t j = 0; j <= nj; ++j) c.push_back(at(i, j));
    return c;
  }
};

namespace internal {

// Builds the quads of a grid and sets `flipped` so that they follow the surface orientation.
inline std::vector<Sweep_mesh::Quad> grid_quads(const Sweep_mesh& m, Structured_surface_mesh& g, const Meshed_surface_geometry& geo)
{
  std::vector<Sweep_mesh::Quad> q;
  const std::size_t ci = g.periodic ? g.ni : g.ni;
  for(std::size_t j = 0; j < g.nj; ++j)
    for(std::size_t i = 0; i < ci; ++i) q.push_back({g.at(i, j), g.at(i + 1, j), g.at(i + 1, j + 1), g.at(i, j + 1)});
  // orientation vote against the surface normal
  double s = 0;
  for(const auto& f : q) {
    auto x = element_points(m, f);
    auto n = CGAL::cross_product(x[2] - x[0], x[3] - x[1]);
    s += n * geo.normal_at(CGAL::centroid(x[0], x[1], x[2], x[3]));
  }
  g.flipped = s < 0;
  if(g.flipped)
    for(auto& f : q) std::swap(f[1], f[3]);
  return q;
}

// Laplacian smoothing of the grid's interior nodes in index space, projected onto the surface.
// Each iteration is kept only while the minimum quality does not decrease.
inline void smooth_grid(Sweep_mesh& m, const Structured_surface_mesh& g, const std::vector<Sweep_mesh::Quad>& quads,
                        const Meshed_surface_geometry& geo, int iterations)
{
  if(g.nj < 2 || (!g.periodic && g.ni < 2)) return;
  double best = min_quad_quality(m, quads, geo);
  const std::size_t i0 = g.periodic ? 0 : 1, i1 = g.periodic ? g.ni : g.ni;
  std::vector<SPoint_3> save, next;
  for(int it = 0; it < iterations; ++it) {
    save.clear();
    next.clear();
    for(std::size_t j = 1; j < g.nj; ++j)
      for(std::size_t i = i0; i < i1; ++i) {
        std::size_t im = g.periodic ? (i + g.ni - 1) % g.ni : i - 1;
        const SPoint_3 &a = m.nodes[g.at(im, j)], &b = m.nodes[g.at(i + 1, j)], &c = m.nodes[g.at(i, j - 1)],
                       &d = m.nodes[g.at(i, j + 1)];
        SPoint_3 avg((a.x() + b.x() + c.x() + d.x()) / 4, (a.y() + b.y() + c.y() + d.y()) / 4, (a.z() + b.z() + c.z() + d.z()) / 4);
        save.push_back(m.nodes[g.at(i, j)]);
        next.push_back(geo.project(avg));
      }
    std::size_t k = 0;
    for(std::size_t j = 1; j < g.nj; ++j)
      for(std::size_t i = i0; i < i1; ++i) m.nodes[g.at(i, j)] = next[k++];
    double q = min_quad_quality(m, quads, geo);
    if(q + 1e-9 < best) {
      k = 0;
      for(std::size_t j = 1; j < g.nj; ++j)
        for(std::size_t i = i0; i < i1; ++i) m.nodes[g.at(i, j)] = save[k++];
      break;
    }
    best = q;
  }
}

} // namespace internal

/// Meshes a mapped surface (one loop, four sides by the curve directions of `sc`) with
/// transfinite interpolation. Returns false with `reason` when the sides do not match (an
/// interval assignment that does not satisfy the map constraints).
inline bool mesh_map_surface(const Faceted_brep& brep, Index s, const Surface_classification& sc, const Curve_meshes& cm,
                             Sweep_mesh& mesh, Structured_surface_mesh& out, std::vector<Sweep_mesh::Quad>& quads,
                             std::string& reason, int smoothing_iterations = 20)
{
  typedef internal::SPoint_3 P3;
  const auto& S = brep.surfaces[s];
  out = Structured_surface_mesh();
  out.surface = S.id;
  if(S.loops.size() != 1) { reason = "a mapped surface has one loop"; return false; }
  const auto& L = S.loops[0];
  const auto& dir = sc.directions[0];
  const std::size_t nu = L.uses.size();
  std::size_t start = nu;
  for(std::size_t k = 0; k < nu; ++k)
    if(dir[k] == 0 && dir[(k + nu - 1) % nu] != 0) { start = k; break; }
  if(start == nu) { reason = "no +i side in the loop"; return false; }
  std::vector<Mesh_node_index> side[4];
  for(std::size_t t = 0; t < nu; ++t) {
    std::size_t k = (start + t) % nu;
    int d = dir[k];
    if(d < 0 || d > 3) { reason = "curve without a direction"; return false; }
    std::vector<Mesh_node_index> n = cm.use_nodes(L.uses[k]);
    auto& sd = side[d];
    if(sd.empty()) sd = n;
    else sd.insert(sd.end(), n.begin() + 1, n.end());
  }
  if(side[0].size() != side[2].size() || side[1].size() != side[3].size() || side[0].size() < 2 || side[1].size() < 2) {
    reason = "opposite sides have different interval counts (" + std::to_string(side[0].size() - 1) + "/" +
             std::to_string(side[2].size() - 1) + ", " + std::to_string(side[1].size() - 1) + "/" +
             std::to_string(side[3].size() - 1) + ")";
    return false;
  }
  const std::size_t ni = side[0].size() - 1, nj = side[1].size() - 1;
  out.ni = ni;
  out.nj = nj;
  out.nodes.assign((ni + 1) * (nj + 1), 0);
  auto set = [&](std::size_t i, std::size_t j, Mesh_node_index v) { out.nodes[j * (ni + 1) + i] = v; };
  for(std::size_t i = 0; i <= ni; ++i) { set(i, 0, side[0][i]); set(i, nj, side[2][ni - i]); }
  for(std::size_t j = 0; j <= nj; ++j) { set(ni, j, side[1][j]); set(0, j, side[3][nj - j]); }
  internal::Meshed_surface_geometry geo(brep, s);
  // arc-length fractions along the four sides
  auto fractions = [&](const std::vector<Mesh_node_index>& v, bool rev) {
    std::vector<double> f(v.size(), 0);
    for(std::size_t k = 1; k < v.size(); ++k) f[k] = f[k - 1] + std::sqrt(CGAL::squared_distance(mesh.nodes[v[k - 1]], mesh.nodes[v[k]]));
    for(double& x : f) x = f.back() > 0 ? x / f.back() : 0;
    if(rev) { std::reverse(f.begin(), f.end()); for(double& x : f) x = 1 - x; }
    return f;
  };
  std::vector<double> ub = fractions(side[0], false), ut = fractions(side[2], true), vr = fractions(side[1], false),
                      vl = fractions(side[3], true);
  const P3 P00 = mesh.nodes[out.at(0, 0)], P10 = mesh.nodes[out.at(ni, 0)], P01 = mesh.nodes[out.at(0, nj)],
           P11 = mesh.nodes[out.at(ni, nj)];
  for(std::size_t j = 1; j < nj; ++j)
    for(std::size_t i = 1; i < ni; ++i) {
      const double du = ut[i] - ub[i], dv = vr[j] - vl[j];
      const double den = 1 - du * dv;
      const double u = (ub[i] + vl[j] * du) / den, v = (vl[j] + ub[i] * dv) / den;
      const P3 &B = mesh.nodes[out.at(i, 0)], &T = mesh.nodes[out.at(i, nj)], &Lf = mesh.nodes[out.at(0, j)],
               &R = mesh.nodes[out.at(ni, j)];
      double c[3];
      for(int k = 0; k < 3; ++k)
        c[k] = (1 - v) * B[k] + v * T[k] + (1 - u) * Lf[k] + u * R[k] -
               ((1 - u) * (1 - v) * P00[k] + u * (1 - v) * P10[k] + (1 - u) * v * P01[k] + u * v * P11[k]);
      set(i, j, mesh.add_node(geo.project(P3(c[0], c[1], c[2])), Mesh_node_owner{2, S.id}));
    }
  quads = internal::grid_quads(mesh, out, geo);
  internal::smooth_grid(mesh, out, quads, geo, smoothing_iterations);
  std::size_t folded = 0;
  internal::min_quad_quality(mesh, quads, geo, &folded);
  if(folded) { reason = std::to_string(folded) + " folded quad(s) after transfinite interpolation"; return false; }
  return true;
}

/// Meshes a periodic surface (two loops with equal interval counts) with `layers` rows of quads
/// between them. Column 0 of loop 1 is the node that best matches column 0 of loop 0.
inline bool mesh_periodic_surface(const Faceted_brep& brep, Index s, int layers, const Curve_meshes& cm, Sweep_mesh& mesh,
                                  Structured_surface_mesh& out, std::vector<Sweep_mesh::Quad>& quads, std::string& reason,
                                  int smoothing_iterations = 20)
{
  typedef internal::SPoint_3 P3;
  const auto& S = brep.surfaces[s];
  out = Structured_surface_mesh();
  out.surface = S.id;
  out.periodic = true;
  if(S.loops.size() != 2) { reason = "a periodic surface has two loops"; return false; }
  std::vector<Mesh_node_index> A = cm.loop_nodes(S.loops[0]), B = cm.loop_nodes(S.loops[1]);
  if(A.size() != B.size() || A.size() < 3) {
    reason = "the two loops have different interval counts (" + std::to_string(A.size()) + "/" + std::to_string(B.size()) + ")";
    return false;
  }
  if(layers < 1) { reason = "no layer count across the surface"; return false; }
  const std::size_t n = A.size(), m = std::size_t(layers);
  // The columns follow the gradient of the harmonic function u on the surface with u = 0 on loop
  // 0 and u = 1 on loop 1 (cotangent Laplacian on the triangulation); its level sets give the rows.
  // On a surface of revolution u is linear in the angle, so the columns follow the revolution where
  // a straight chord or a geodesic would cut across the hole; on a cylinder they are generators.
  internal::Meshed_surface_geometry geo(brep, s);
  std::unordered_map<Node_index, std::size_t> lid;
  std::vector<Node_index> pts;
  for(Index t : S.triangles)
    for(Node_index q : brep.triangles[t])
      if(lid.emplace(q, pts.size()).second) pts.push_back(q);
  std::vector<double> u(pts.size(), 0);
  std::vector<int> fixed(pts.size(), -1);
  for(int l = 0; l < 2; ++l)
    for(const auto& cu : S.loops[l].uses)
      for(Node_index q : brep.curves[cu.curve].nodes) { fixed[lid[q]] = l; u[lid[q]] = l; }
  {
    std::vector<std::size_t> unk(pts.size(), std::size_t(-1));
    std::size_t nu = 0;
    for(std::size_t k = 0; k < pts.size(); ++k)
      if(fixed[k] < 0) unk[k] = nu++;
    if(nu > 0) {
      std::vector<Eigen::Triplet<double>> trip;
      Eigen::VectorXd rhs = Eigen::VectorXd::Zero(Eigen::Index(nu));
      for(Index t : S.triangles) {
        const auto& tr = brep.triangles[t];
        for(int k = 0; k < 3; ++k) {
          const Node_index i = tr[k], j = tr[(k + 1) % 3], o = tr[(k + 2) % 3];
          const internal::SVector_3 e1 = brep.points[i] - brep.points[o], e2 = brep.points[j] - brep.points[o];
          const double cr = std::sqrt(CGAL::cross_product(e1, e2).squared_length());
          const double w = cr > 1e-300 ? 0.5 * (e1 * e2) / cr : 0;  // cot of the angle at o / 2
          const std::size_t a = lid[i], b = lid[j];
          for(int pass = 0; pass < 2; ++pass) {
            const std::size_t x = pass ? b : a, y = pass ? a : b;
            if(unk[x] == std::size_t(-1)) continue;
            trip.emplace_back(Eigen::Index(unk[x]), Eigen::Index(unk[x]), w);
            if(unk[y] != std::size_t(-1)) trip.emplace_back(Eigen::Index(unk[x]), Eigen::Index(unk[y]), -w);
            else rhs[Eigen::Index(unk[x])] += w * u[y];
          }
        }
      }
      Eigen::SparseMatrix<double> L(static_cast<Eigen::Index>(nu), static_cast<Eigen::Index>(nu));
      L.setFromTriplets(trip.begin(), trip.end());
      Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(L);
      if(solver.info() != Eigen::Success) { reason = "harmonic function across the surface: factorisation failed"; return false; }
      Eigen::VectorXd x = solver.solve(rhs);
      for(std::size_t k = 0; k < pts.size(); ++k)
        if(unk[k] != std::size_t(-1)) u[k] = (std::min)(1.0, (std::max)(0.0, x[Eigen::Index(unk[k])]));
    }
  }
  // u and its gradient at a point of the surface (closest triangle)
  auto eval = [&](const P3& p, double& val, internal::SVector_3& grad) {
    const Index t = S.triangles[geo.closest_triangle(p)];
    const auto& tr = brep.triangles[t];
    const P3 &a = brep.points[tr[0]], &b = brep.points[tr[1]], &c = brep.points[tr[2]];
    const double ua = u[lid[tr[0]]], ub = u[lid[tr[1]]], uc = u[lid[tr[2]]];
    const internal::SVector_3 nrm = CGAL::cross_product(b - a, c - a);
    const double n2 = nrm.squared_length();
    if(!(n2 > 0)) { val = (ua + ub + uc) / 3; grad = internal::SVector_3(0, 0, 0); return; }
    grad = (ua * CGAL::cross_product(nrm, c - b) + ub * CGAL::cross_product(nrm, a - c) + uc * CGAL::cross_product(nrm, b - a)) / n2;
    const double l1 = (CGAL::cross_product(c - b, p - b) * nrm) / n2, l2 = (CGAL::cross_product(a - c, p - c) * nrm) / n2;
    val = l1 * ua + l2 * ub + (1 - l1 - l2) * uc;
  };
  // trace each column from loop 0 up the gradient
  double hmean = 0;
  for(std::size_t c = 0; c < n; ++c) hmean += std::sqrt(CGAL::squared_distance(mesh.nodes[A[c]], mesh.nodes[A[(c + 1) % n]]));
  hmean /= double(n);
  std::vector<std::vector<P3>> rows_of(n);
  std::vector<P3> landing(n);
  for(std::size_t c = 0; c < n; ++c) {
    P3 p = mesh.nodes[A[c]];
    double up = 0, uv;
    internal::SVector_3 g;
    std::vector<P3>& rc = rows_of[c];
    const std::size_t max_steps = 400 * (m + 1);
    // step: a fraction of the row spacing expected from the gradient
    for(std::size_t it = 0; it < max_steps && rc.size() + 1 < m; ++it) {
      eval(p, uv, g);
      const double gl = std::sqrt(g.squared_length());
      if(!(gl > 0)) break;
      const double step = (std::min)(hmean, 1.0 / (gl * double(m))) / 8;
      P3 q = geo.project(p + (step / gl) * g);
      double uq;
      internal::SVector_3 gq;
      eval(q, uq, gq);
      if(uq <= uv) { q = p + (step / gl) * g; uq = uv + step * gl; }
      while(rc.size() + 1 < m && uq >= double(rc.size() + 1) / double(m)) {
        const double target = double(rc.size() + 1) / double(m);
        const double w = uq > uv ? (target - uv) / (uq - uv) : 1;
        rc.push_back(geo.project(p + w * (q - p)));
      }
      p = q;
      up = uq;
    }
    (void)up;
    // continue to loop 1 for the landing point
    for(std::size_t it = 0; it < max_steps; ++it) {
      eval(p, uv, g);
      const double gl = std::sqrt(g.squared_length());
      if(!(gl > 0) || uv >= 1 - 1e-9) break;
      const double step = (std::min)(hmean, (1 - uv) / gl) / 4 + 1e-12;
      P3 q = geo.project(p + (step / gl) * g);
      if(CGAL::squared_distance(q, p) < 1e-24) break;
      p = q;
      if((1 - uv) / gl < 1e-3 * hmean) break;
    }
    landing[c] = p;
  }
  // pairing: each column votes for the loop-1 node it lands next to
  std::vector<std::size_t> votes(2 * n, 0);
  for(std::size_t c = 0; c < n; ++c) {
    std::size_t k = 0;
    double bd = 1e300;
    for(std::size_t i = 0; i < n; ++i) {
      double d = CGAL::squared_distance(landing[c], mesh.nodes[B[i]]);
      if(d < bd) { bd = d; k = i; }
    }
    ++votes[(k + n - c % n) % n];                      // same sense: final[c] = B[(c + o) % n]
    ++votes[n + (2 * n - 1 - k - c % n) % n];          // reversed: final[c] = B[n - 1 - (c + o) % n]
  }
  std::size_t best = 0;
  for(std::size_t v = 1; v < 2 * n; ++v)
    if(votes[v] > votes[best]) best = v;
  const bool best_rev = best >= n;
  const std::size_t best_o = best % n;
  if(best_rev) std::reverse(B.begin(), B.end());
  std::rotate(B.begin(), B.begin() + best_o, B.end());
  out.ni = n;
  out.nj = m;
  out.nodes.assign(n * (m + 1), 0);
  for(std::size_t c = 0; c < n; ++c) { out.nodes[c] = A[c]; out.nodes[m * n + c] = B[c]; }
  for(std::size_t c = 0; c < n; ++c) {
    // spread the gap between the landing point and the paired node over the column
    const internal::SVector_3 gap = mesh.nodes[B[c]] - landing[c];
    for(std::size_t r = 1; r < m; ++r) {
      P3 q = r - 1 < rows_of[c].size() ? rows_of[c][r - 1]
                                      : mesh.nodes[A[c]] + (double(r) / double(m)) * (mesh.nodes[B[c]] - mesh.nodes[A[c]]);
      q = geo.project(q + (double(r) / double(m)) * gap);
      out.nodes[r * n + c] = mesh.add_node(q, Mesh_node_owner{2, S.id});
    }
  }
  quads = internal::grid_quads(mesh, out, geo);
  internal::smooth_grid(mesh, out, quads, geo, smoothing_iterations);
  std::size_t folded = 0;
  internal::min_quad_quality(mesh, quads, geo, &folded);
  if(folded) { reason = std::to_string(folded) + " folded quad(s)"; return false; }
  return true;
}

} // namespace Sweep
} // namespace CGAL

#endif
