// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_MESH_MAPPED_SURFACES_H
#define CGAL_SWEEP_MESH_MAPPED_SURFACES_H

/// \file mesh_mapped_surfaces.h
/// Structured quad meshes of mapped, submapped and periodic surfaces (the linking surfaces of
/// sweeps; White & Tautges 2000, §2 "Map", "Submapped mesh", "Link"): the boundary nodes come from
/// the curve meshes, the interior nodes from transfinite interpolation in the (i, j) space of the
/// scheme (map), or from the discrete Laplace equation on the (i, j) lattice of a rectilinear
/// polygon (submap; Whiteley, White, Benzley & Blacker 1996), each projected onto the surface's
/// triangulation (closest point on this surface's triangles only), then smoothed with the grid
/// structure kept (Laplacian in index space, projected after each sweep, an iteration kept only
/// when the minimum scaled Jacobian does not drop). The result is checked for folds (scaled
/// Jacobian <= 0 against the surface normal under the quad: the mean of the normals at its
/// corners, internal::quad_surface_normal()). Where the transfinite interpolation of a map in 3-D
/// folds or is poor (a strongly curved surface such as a half torus, which the blend of its sides
/// cuts through), it is done again in a one-to-one map of the surface onto the unit square (mean
/// value weights, Floater 2003) and lifted back onto the triangulation; the better mesh is kept.
///
/// Periodic surfaces (two loops, e.g. a cylinder side or a bent tube) are meshed as rings of
/// columns between the loops: each column traced from a node of loop 0 up the gradient of the
/// harmonic function that is 0 on loop 0 and 1 on loop 1, paired with a node of loop 1, and its
/// rows placed at equal arc-length fractions along it, which follows curved surfaces such as
/// revolved hole walls and tubes swept along bent paths. A periodic surface with holes (a cylinder
/// wall with windows) is the submap of a periodic lattice (mesh_periodic_surface_with_holes()).

#include <CGAL_sweep/assign_surface_schemes.h>
#include <CGAL_sweep/internal/mean_value_map.h>
#include <CGAL_sweep/internal/surface_geometry.h>

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseLU>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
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
///
/// A submapped surface (`submap`) is a rectilinear polygon of the (i, j) lattice, possibly with
/// rectilinear holes: the grid is the lattice's bounding box, i = 0..ni, j = 0..nj, with
/// `nodes` = `none` at the lattice points outside the surface and `cells[j * ni + i]` = 1 for the
/// lattice cells inside it (each one quad). A cell whose four corners are nodes may still lie
/// outside (a notch one interval wide), hence the cell mask. Its rows and columns may hold `none`:
/// the layers of a sweep across submapped linking surfaces are read from the quads
/// (internal::linking_columns() of mesh_surfaces.h), not from grid rows.
struct Structured_surface_mesh
{
  static constexpr Mesh_node_index none = Mesh_node_index(-1);

  int surface = 0;
  bool periodic = false;
  bool submap = false;
  std::size_t ni = 0, nj = 0;
  int first_loop = 0;
  bool flipped = false;
  std::vector<Mesh_node_index> nodes;
  std::vector<char> cells;  ///< submapped surfaces only: ni * nj, 1 inside

  /// Whether lattice cell (i, j) (corners (i, j) .. (i+1, j+1)) is a quad of the surface.
  bool has_cell(std::size_t i, std::size_t j) const { return cells.empty() || cells[j * ni + i] != 0; }
  std::size_t number_of_cells() const
  {
    if(cells.empty()) return ni * nj;
    return std::size_t(std::count(cells.begin(), cells.end(), char(1)));
  }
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

// Builds the quads of a grid in `q` and sets `flipped` so that they follow the surface
// orientation. `frame` ends bound to `q` with the surface normals at the nodes as they are (those
// of the orientation vote), for smooth_stencils() and grid_quality().
inline void grid_quads(const Sweep_mesh& m, Structured_surface_mesh& g, const Meshed_surface_geometry& geo,
                       std::vector<Sweep_mesh::Quad>& q, Quad_normal_frame& frame)
{
  q.clear();
  const std::size_t ci = g.periodic ? g.ni : g.ni;
  for(std::size_t j = 0; j < g.nj; ++j)
    for(std::size_t i = 0; i < ci; ++i)
      if(g.has_cell(i, j)) q.push_back({g.at(i, j), g.at(i + 1, j), g.at(i + 1, j + 1), g.at(i, j + 1)});
  // orientation vote against the surface normal
  frame.set_quads(q);
  frame.take_normals(m, geo);
  double s = 0;
  for(std::size_t i = 0; i < q.size(); ++i) {
    auto x = element_points(m, q[i]);
    auto n = CGAL::cross_product(x[2] - x[0], x[3] - x[1]);
    s += n * frame.quad_normal(i);
  }
  g.flipped = s < 0;
  if(g.flipped) {
    for(auto& f : q) std::swap(f[1], f[3]);
    frame.set_quads(q);  // the same nodes: their normals stay
  }
}

// min_quad_quality() of the quads of `frame` (grid_quads()), the normals taken again for the
// nodes as they are now (only the searches that can differ are repeated).
inline double grid_quality(const Sweep_mesh& m, Quad_normal_frame& frame, const Meshed_surface_geometry& geo,
                           std::size_t* folded = nullptr)
{
  frame.take_normals(m, geo);
  return frame.min_quality(m, folded);
}

// One interior node of a structured mesh and its four lattice neighbours (-i, +i, -j, +j).
typedef std::array<Mesh_node_index, 5> Lattice_stencil;

// Laplacian smoothing of structured interior nodes in index space (each node to the mean of its
// four lattice neighbours), projected onto the surface. Each iteration is kept only while the
// minimum quality does not decrease; the smoothing stops when no node moves by more than 1e-9 of
// the mesh's extent (a fixed point: a map of a plane or a cylinder by equal steps is one). Each
// node's projection starts from its last one (a near hint) and gives the surface normal under it
// for the quality, so an iteration costs one short tree search per node. `frame`: the quads with
// the normals at the nodes as they are (grid_quads()); the smoothing moves its own copy's.
inline void smooth_stencils(Sweep_mesh& m, const std::vector<Lattice_stencil>& st, Quad_normal_frame frame,
                            const Meshed_surface_geometry& geo, int iterations)
{
  if(st.empty()) return;
  CGAL::Bbox_3 box;
  for(Mesh_node_index v : frame.nodes) box += m.nodes[v].bbox();
  const double still = 1e-9 * std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                        CGAL::square(box.zmax() - box.zmin()));
  // the stencils' centres in the frame (a centre that is no quad corner is left out of the
  // quality, as it has no quad)
  std::vector<std::ptrdiff_t> centre(st.size(), -1);
  std::vector<std::pair<SPoint_3, std::size_t>> hint(st.size());
  for(std::size_t k = 0; k < st.size(); ++k) {
    auto it = std::lower_bound(frame.nodes.begin(), frame.nodes.end(), st[k][0]);
    if(it != frame.nodes.end() && *it == st[k][0]) centre[k] = it - frame.nodes.begin();
    hint[k] = k == 0 ? geo.closest(m.nodes[st[k][0]]) : geo.closest(m.nodes[st[k][0]], hint[k - 1]);
  }
  double best = frame.min_quality(m);
  std::vector<SPoint_3> save;
  std::vector<std::pair<SPoint_3, std::size_t>> next(st.size());
  std::vector<SVector_3> save_normal(st.size());
  for(int it = 0; it < iterations; ++it) {
    save.clear();
    double moved = 0;
    for(std::size_t k = 0; k < st.size(); ++k) {
      const Lattice_stencil& c = st[k];
      const SPoint_3 &a = m.nodes[c[1]], &b = m.nodes[c[2]], &d = m.nodes[c[3]], &e = m.nodes[c[4]];
      SPoint_3 avg((a.x() + b.x() + d.x() + e.x()) / 4, (a.y() + b.y() + d.y() + e.y()) / 4, (a.z() + b.z() + d.z() + e.z()) / 4);
      save.push_back(m.nodes[c[0]]);
      next[k] = geo.closest(avg, hint[k]);
      moved = (std::max)(moved, CGAL::squared_distance(next[k].first, m.nodes[c[0]]));
    }
    if(std::sqrt(moved) <= still) break;
    for(std::size_t k = 0; k < st.size(); ++k) {
      m.nodes[st[k][0]] = next[k].first;
      if(centre[k] >= 0) {
        save_normal[k] = frame.normals[std::size_t(centre[k])];
        frame.normals[std::size_t(centre[k])] = geo.triangle_normal(next[k].second);
      }
    }
    double q = frame.min_quality(m);
    if(q + 1e-9 < best) {
      for(std::size_t k = 0; k < st.size(); ++k) {
        m.nodes[st[k][0]] = save[k];
        if(centre[k] >= 0) frame.normals[std::size_t(centre[k])] = save_normal[k];
      }
      break;
    }
    for(std::size_t k = 0; k < st.size(); ++k) hint[k] = next[k];
    best = q;
  }
}

// smooth_stencils() on the interior nodes of a map or periodic grid.
inline void smooth_grid(Sweep_mesh& m, const Structured_surface_mesh& g, const Quad_normal_frame& frame,
                        const Meshed_surface_geometry& geo, int iterations)
{
  if(g.nj < 2 || (!g.periodic && g.ni < 2)) return;
  const std::size_t i0 = g.periodic ? 0 : 1, i1 = g.ni;
  std::vector<Lattice_stencil> st;
  for(std::size_t j = 1; j < g.nj; ++j)
    for(std::size_t i = i0; i < i1; ++i) {
      const std::size_t im = g.periodic ? (i + g.ni - 1) % g.ni : i - 1;
      st.push_back({{g.at(i, j), g.at(im, j), g.at(i + 1, j), g.at(i, j - 1), g.at(i, j + 1)}});
    }
  smooth_stencils(m, st, frame, geo, iterations);
}

// A point (i, j) of the lattice of a submapped grid.
typedef std::array<long, 2> Lattice_point;

// Walks loop `L` with one lattice step per curve interval along its curves' directions `dir`
// (+i, +j, -i, -j) from (0, 0), appending its nodes to `ln` and their lattice points to `lc`
// (each curve's last node is the next curve's first), the intervals per direction in `sum`.
// Returns why it cannot, named `lname` (a curve without a direction, a loop that does not close
// in (i, j) space); empty when it can.
inline std::string walk_lattice_loop(const Faceted_brep& brep, const Faceted_brep::Loop& L, const std::vector<int>& dir,
                                     const Curve_meshes& cm, const std::string& lname, std::vector<Mesh_node_index>& ln,
                                     std::vector<Lattice_point>& lc, long* sum)
{
  static const long step[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  std::fill(sum, sum + 4, 0L);
  Lattice_point p = {{0, 0}};
  for(std::size_t k = 0; k < L.uses.size(); ++k) {
    const int d = dir[k];
    if(d < 0 || d > 3) return lname + ": curve " + std::to_string(brep.curves[L.uses[k].curve].id) + " has no i/j direction";
    const std::vector<Mesh_node_index> n = cm.use_nodes(L.uses[k]);
    sum[d] += long(n.size()) - 1;
    for(std::size_t t = 0; t + 1 < n.size(); ++t) {
      ln.push_back(n[t]);
      lc.push_back(p);
      p[0] += step[d][0];
      p[1] += step[d][1];
    }
  }
  if(sum[0] != sum[2] || sum[1] != sum[3])
    return lname + " does not close in (i, j) space: +i " + std::to_string(sum[0]) + ", -i " + std::to_string(sum[2]) + ", +j " +
           std::to_string(sum[1]) + ", -j " + std::to_string(sum[3]) + " intervals";
  return std::string();
}

// The winding numbers `w[j * wi + i]` of the lattice cells (i0 + i, j0 + j), i < wi, j < wj,
// about the closed lattice loops `loops`: a ray from a cell's centre towards +i crosses the
// loops' +j steps with +1, their -j steps with -1.
inline std::vector<int> lattice_windings(const std::vector<const std::vector<Lattice_point>*>& loops, long i0, long j0,
                                         std::size_t wi, std::size_t wj)
{
  std::vector<int> w(wi * wj, 0), crossings((wi + 1) * wj, 0);
  for(const std::vector<Lattice_point>* l : loops)
    for(std::size_t k = 0; k < l->size(); ++k) {
      const Lattice_point &p = (*l)[k], &q = (*l)[(k + 1) % l->size()];
      if(p[0] == q[0]) crossings[std::size_t((std::min)(p[1], q[1]) - j0) * (wi + 1) + std::size_t(p[0] - i0)] += q[1] > p[1] ? 1 : -1;
    }
  for(std::size_t j = 0; j < wj; ++j) {
    int acc = 0;
    for(std::size_t i = wi; i-- > 0;) {
      acc += crossings[j * (wi + 1) + i + 1];
      w[j * wi + i] = acc;
    }
  }
  return w;
}

// What the submap meshers (mesh_submap_surface(), mesh_periodic_surface_with_holes()) share: the
// grid, started empty; the undo of a failure (`reason` set, the nodes added since the start
// removed, the quads and the grid cleared, so that `mesh` is as it was); the lattice points once
// the cells and loop nodes are set; and the end once every lattice point has its node: the quads,
// the smoothing of the interior points with the lattice kept (smooth_stencils()), the fold check.
class Lattice_surface_mesher
{
public:
  Lattice_surface_mesher(const std::string& name, int surface, bool periodic, Sweep_mesh& mesh, Structured_surface_mesh& out,
                         std::vector<Sweep_mesh::Quad>& quads, std::string& reason)
    : name_(name), mesh_(mesh), out_(out), quads_(quads), reason_(reason)
  {
    out = Structured_surface_mesh();
    out.surface = surface;
    out.periodic = periodic;
    out.submap = true;
    quads.clear();
    first_new_ = mesh.nodes.size();
  }
  const std::string& name() const { return name_; }
  bool fail(const std::string& why) const
  {
    reason_ = why;
    mesh_.nodes.resize(first_new_);
    mesh_.node_owners.resize(first_new_);
    quads_.clear();
    out_.nodes.clear();
    out_.cells.clear();
    return false;
  }
  // Lattice cell (i, j) is inside (i wraps around on a periodic grid).
  bool cell(long i, long j) const
  {
    const long ni = long(out_.ni);
    if(j < 0 || j >= long(out_.nj) || (!out_.periodic && (i < 0 || i >= ni))) return false;
    return out_.cells[std::size_t(j) * out_.ni + std::size_t(out_.periodic ? ((i % ni) + ni) % ni : i)] != 0;
  }
  // The lattice points with all four cells inside and no loop node (`inner`) and the loop nodes
  // with three (`reflex`), in lattice order. Returns why a point is neither well inside nor on
  // the border (a loop node on no cell inside; a point on the border of `inside`, on no loop);
  // empty when none is.
  std::string lattice_points(const std::string& inside, std::vector<Lattice_point>& inner, std::vector<Lattice_point>& reflex) const
  {
    const std::size_t w = out_.columns();
    for(std::size_t j = 0; j <= out_.nj; ++j)
      for(std::size_t i = 0; i < w; ++i) {
        const long li = long(i), lj = long(j);
        const int around = int(cell(li - 1, lj - 1)) + int(cell(li, lj - 1)) + int(cell(li - 1, lj)) + int(cell(li, lj));
        const bool boundary = out_.nodes[j * w + i] != Structured_surface_mesh::none;
        auto at = [&] { return "(" + std::to_string(li) + ", " + std::to_string(lj) + ")"; };
        if(boundary && around == 0) return name_ + ": boundary lattice point " + at() + " is on no cell inside the surface";
        if(!boundary && around != 0 && around != 4)
          return name_ + ": lattice point " + at() + " is on the border of " + inside + " but on no loop";
        if(boundary && around == 3) reflex.push_back({{li, lj}});
        if(!boundary && around == 4) inner.push_back({{li, lj}});
      }
    return std::string();
  }
  // the quads, the smoothing of the points `inner` (lattice_points()), the fold check
  bool finish(const Meshed_surface_geometry& geo, const std::vector<Lattice_point>& inner, int smoothing_iterations) const
  {
    static const int nb[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
    Quad_normal_frame frame;
    grid_quads(mesh_, out_, geo, quads_, frame);
    const long w = long(out_.columns());
    auto node = [&](long i, long j) { return out_.nodes[std::size_t(j * w + (out_.periodic ? ((i % w) + w) % w : i))]; };
    std::vector<Lattice_stencil> st;
    for(const Lattice_point& c : inner) {
      Lattice_stencil t;
      t[0] = node(c[0], c[1]);
      for(int k = 0; k < 4; ++k) t[std::size_t(k) + 1] = node(c[0] + nb[k][0], c[1] + nb[k][1]);
      st.push_back(t);
    }
    smooth_stencils(mesh_, st, frame, geo, smoothing_iterations);
    std::size_t folded = 0;
    grid_quality(mesh_, frame, geo, &folded);
    if(folded) return fail(name_ + ": " + std::to_string(folded) + " folded quad(s) after placing the lattice");
    return true;
  }

private:
  std::string name_;
  Sweep_mesh& mesh_;
  Structured_surface_mesh& out_;
  std::vector<Sweep_mesh::Quad>& quads_;
  std::string& reason_;
  std::size_t first_new_ = 0;
};

// A map of a disk-like surface onto the unit square (u, v) in [0, 1]^2: the loop's four sides
// (the curve directions of its scheme: +i, +j, -i, -j) go to the square's sides by arc length,
// the interior nodes of the surface's triangulation solve the linear system of Floater's mean
// value weights (Floater 2003, "Mean value coordinates", eq. 5.1). With a convex boundary the map
// is one-to-one (Tutte's theorem as extended by Floater), whatever the surface's curvature, so a
// transfinite interpolation in (u, v) lifted back onto the triangulation stays on the surface and
// keeps its order, where one in 3-D can fall through a strongly curved surface (a half torus).
class Square_map
{
public:
  // `sides[d]`: the triangulation nodes of side d in order (side 0 from (0,0) to (1,0), side 1
  // from (1,0) to (1,1), side 2 from (1,1) to (0,1), side 3 from (0,1) to (0,0)).
  bool build(const Faceted_brep& brep, Index s, const std::array<std::vector<Node_index>, 4>& sides)
  {
    const Surface_vertices sv(brep, s);
    std::vector<SPoint_2> p(sv.size(), SPoint_2(0, 0));
    std::vector<char> fixed(sv.size(), 0);
    for(int d = 0; d < 4; ++d) {
      const auto& n = sides[std::size_t(d)];
      if(n.size() < 2) return false;
      std::vector<double> f(n.size(), 0);
      for(std::size_t k = 1; k < n.size(); ++k) f[k] = f[k - 1] + std::sqrt(CGAL::squared_distance(brep.points[n[k - 1]], brep.points[n[k]]));
      if(!(f.back() > 0)) return false;
      for(std::size_t k = 0; k < n.size(); ++k) {
        auto it = sv.local.find(n[k]);
        if(it == sv.local.end()) return false;
        const double t = f[k] / f.back();
        const SPoint_2 q = d == 0 ? SPoint_2(t, 0) : d == 1 ? SPoint_2(1, t) : d == 2 ? SPoint_2(1 - t, 1) : SPoint_2(0, 1 - t);
        if(!fixed[it->second]) p[it->second] = q;  // a corner keeps the first side's value (the same point)
        fixed[it->second] = 1;
      }
    }
    if(!solve_mean_value_map(brep, sv, p, fixed)) return false;
    std::vector<std::array<SPoint_2, 3>> uv;
    for(const auto& l : sv.triangles) uv.push_back({p[l[0]], p[l[1]], p[l[2]]});
    chart_.reset(new Meshed_surface_geometry(brep, s));
    chart_->build_chart(uv);
    return true;
  }
  // (u, v) -> point of the triangulation (barycentric in the (u, v) triangle nearest to it)
  SPoint_3 lift(double u, double v) const { return chart_->lift(SPoint_2(u, v)); }

private:
  std::unique_ptr<Meshed_surface_geometry> chart_;
};

// Arc-length fractions along the polyline `line` of points `p` lying on it, in order.
inline std::vector<double> polyline_fractions(const std::vector<SPoint_3>& line, const std::vector<SPoint_3>& p)
{
  std::vector<double> cum(line.size(), 0);
  for(std::size_t k = 1; k < line.size(); ++k) cum[k] = cum[k - 1] + std::sqrt(CGAL::squared_distance(line[k - 1], line[k]));
  std::vector<double> f;
  std::size_t seg = 0;
  for(const SPoint_3& q : p) {
    // the nearest segment at or after the previous one
    double best = 1e300, at = 0;
    for(std::size_t k = seg; k + 1 < line.size(); ++k) {
      const SVector_3 e = line[k + 1] - line[k];
      const double l2 = e.squared_length();
      const double t = l2 > 0 ? (std::max)(0.0, (std::min)(1.0, ((q - line[k]) * e) / l2)) : 0;
      const double d = CGAL::squared_distance(q, line[k] + t * e);
      if(d < best) { best = d; at = cum[k] + t * std::sqrt(l2); seg = k; }
    }
    f.push_back(cum.back() > 0 ? at / cum.back() : 0);
  }
  return f;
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
  // the grid line intersection of transfinite interpolation in (u, v) for boundary fractions
  auto tfi_uv = [](double b, double t, double l, double r, double& u, double& v) {
    const double du = t - b, dv = r - l;
    const double den = 1 - du * dv;
    u = (b + l * du) / den;
    v = (l + b * dv) / den;
  };
  for(std::size_t j = 1; j < nj; ++j)
    for(std::size_t i = 1; i < ni; ++i) {
      double u, v;
      tfi_uv(ub[i], ut[i], vl[j], vr[j], u, v);
      const P3 &B = mesh.nodes[out.at(i, 0)], &T = mesh.nodes[out.at(i, nj)], &Lf = mesh.nodes[out.at(0, j)],
               &R = mesh.nodes[out.at(ni, j)];
      double c[3];
      for(int k = 0; k < 3; ++k)
        c[k] = (1 - v) * B[k] + v * T[k] + (1 - u) * Lf[k] + u * R[k] -
               ((1 - u) * (1 - v) * P00[k] + u * (1 - v) * P10[k] + (1 - u) * v * P01[k] + u * v * P11[k]);
      set(i, j, mesh.add_node(geo.project(P3(c[0], c[1], c[2])), Mesh_node_owner{2, S.id}));
    }
  internal::Quad_normal_frame frame;
  internal::grid_quads(mesh, out, geo, quads, frame);
  internal::smooth_grid(mesh, out, frame, geo, smoothing_iterations);
  std::size_t folded = 0;
  const double quality = internal::grid_quality(mesh, frame, geo, &folded);
  // On a strongly curved surface (a half torus) the interpolation in 3-D falls through the
  // surface and its projection folds: interpolate in a one-to-one map of the surface onto the
  // unit square instead (internal::Square_map) and keep the better of the two meshes.
  if((folded > 0 || quality < 0.3) && ni > 1 && nj > 1) {
    std::array<std::vector<Node_index>, 4> tside;
    for(std::size_t t = 0; t < nu; ++t) {
      const std::size_t k = (start + t) % nu;
      std::vector<Node_index> n = brep.curves[L.uses[k].curve].nodes;
      if(L.uses[k].reversed) std::reverse(n.begin(), n.end());
      auto& sd = tside[std::size_t(dir[k])];
      sd.insert(sd.end(), sd.empty() ? n.begin() : n.begin() + 1, n.end());
    }
    internal::Square_map sq;
    if(sq.build(brep, s, tside)) {
      auto fr = [&](int d, const std::vector<Mesh_node_index>& v, bool rev) {
        std::vector<P3> line, p;
        for(Node_index q : tside[std::size_t(d)]) line.push_back(brep.points[q]);
        for(Mesh_node_index q : v) p.push_back(mesh.nodes[q]);
        std::vector<double> f = internal::polyline_fractions(line, p);
        if(rev) { std::reverse(f.begin(), f.end()); for(double& x : f) x = 1 - x; }
        return f;
      };
      const std::vector<double> ub2 = fr(0, side[0], false), ut2 = fr(2, side[2], true), vr2 = fr(1, side[1], false),
                                vl2 = fr(3, side[3], true);
      std::vector<P3> keep;
      for(std::size_t j = 1; j < nj; ++j)
        for(std::size_t i = 1; i < ni; ++i) {
          keep.push_back(mesh.nodes[out.at(i, j)]);
          double u, v;
          tfi_uv(ub2[i], ut2[i], vl2[j], vr2[j], u, v);
          mesh.nodes[out.at(i, j)] = sq.lift(u, v);
        }
      const bool keep_flipped = out.flipped;
      std::vector<Sweep_mesh::Quad> keep_quads = quads;
      internal::grid_quads(mesh, out, geo, quads, frame);
      internal::smooth_grid(mesh, out, frame, geo, smoothing_iterations);
      std::size_t folded2 = 0;
      const double quality2 = internal::grid_quality(mesh, frame, geo, &folded2);
      if(folded2 < folded || (folded2 == folded && quality2 > quality)) folded = folded2;
      else {
        std::size_t k = 0;
        for(std::size_t j = 1; j < nj; ++j)
          for(std::size_t i = 1; i < ni; ++i) mesh.nodes[out.at(i, j)] = keep[k++];
        out.flipped = keep_flipped;
        quads = keep_quads;
      }
    }
  }
  if(folded) { reason = std::to_string(folded) + " folded quad(s) after transfinite interpolation"; return false; }
  return true;
}

/// Meshes a submapped surface (White & Tautges 2000, §2 "Submapped mesh"; Whiteley, White, Benzley
/// & Blacker 1996, "submapping"): every boundary node gets integer (i, j) coordinates by walking
/// each loop with one lattice step per curve interval along the curve's direction in `sc` (+i, +j,
/// -i, -j); the surface is then a rectilinear polygon of the lattice (with rectilinear holes), and
/// every lattice cell inside it is one quad. A hole's place in the lattice is not fixed by the
/// interval counts: it is where the least-squares affine map from the outer loop's pseudo-area plane
/// (Cai & Tautges 2014, eqs. 3-4) to its lattice coordinates sends the hole's nodes, rounded; so
/// holes need a surface that projects one-to-one onto that plane (planar or mildly curved). The
/// cuts along i, then along j, from the reflex lattice points split the polygon into logical
/// rectangles; their nodes go on the straight line between the cut's ends, the other interior lattice points solve
/// the discrete Laplace equation on the lattice graph (each the mean of its four neighbours,
/// boundary and cuts fixed, solved in 3-D); all are projected onto the surface's triangulation,
/// then smoothed with the lattice kept (smooth_stencils()). Fails with `reason`
/// (naming the surface and the loop) and leaves `mesh` as it was when a loop does not close in
/// (i, j) space (the + and - interval sums of a direction differ), when the loops are not a simple
/// rectilinear polygon (they touch, cross or overlap, or a hole falls outside), or when a quad
/// folds.
inline bool mesh_submap_surface(const Faceted_brep& brep, Index s, const Surface_classification& sc, const Curve_meshes& cm,
                                Sweep_mesh& mesh, Structured_surface_mesh& out, std::vector<Sweep_mesh::Quad>& quads,
                                std::string& reason, int smoothing_iterations = 20)
{
  typedef internal::SPoint_3 P3;
  typedef internal::Lattice_point IJ;
  const Mesh_node_index none = Structured_surface_mesh::none;
  const auto& S = brep.surfaces[s];
  const internal::Lattice_surface_mesher lattice("submapped surface " + std::to_string(S.id), S.id, false, mesh, out, quads, reason);
  const std::string& name = lattice.name();
  const Index outer = sc.outer_loop;
  if(outer >= S.loops.size() || sc.directions.size() != S.loops.size()) return lattice.fail(name + ": no outer loop");
  // 1. lattice coordinates of the boundary nodes, loop by loop
  std::vector<std::vector<Mesh_node_index>> ln(S.loops.size());
  std::vector<std::vector<IJ>> lc(S.loops.size());
  for(Index l = 0; l < S.loops.size(); ++l) {
    long sum[4];
    const std::string why = internal::walk_lattice_loop(brep, S.loops[l], sc.directions[l], cm, name + ", loop " + std::to_string(l),
                                                        ln[l], lc[l], sum);
    if(!why.empty()) return lattice.fail(why);
  }
  // winding numbers of the lattice cells (i0 + i, j0 + j), i < wi, j < wj, about the loops `which`
  auto windings = [&](const std::vector<Index>& which, long i0, long j0, std::size_t wi, std::size_t wj) {
    std::vector<const std::vector<IJ>*> loops;
    for(Index l : which) loops.push_back(&lc[l]);
    return internal::lattice_windings(loops, i0, j0, wi, wj);
  };
  auto box_of = [&](Index l, long* lo, long* hi) {
    lo[0] = hi[0] = lc[l][0][0];
    lo[1] = hi[1] = lc[l][0][1];
    for(const IJ& c : lc[l])
      for(int d = 0; d < 2; ++d) { lo[d] = (std::min)(lo[d], c[d]); hi[d] = (std::max)(hi[d], c[d]); }
  };
  auto point_name = [](long i, long j) { return "(" + std::to_string(i) + ", " + std::to_string(j) + ")"; };
  long lo[2], hi[2];
  box_of(outer, lo, hi);
  // 2. the holes' places. The interval counts do not fix them: the least-squares affine map from
  //    the outer loop's plane to its lattice coordinates predicts each hole's offset, and the hole
  //    goes to the nearest offset where all its nodes are lattice points strictly inside the outer
  //    loop, apart from the holes placed before it.
  if(S.loops.size() > 1) {
    const Loop_plane_3<internal::SK> pl = internal::loop_plane(mesh, ln[outer]);
    Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
    Eigen::Matrix<double, 3, 2> R = Eigen::Matrix<double, 3, 2>::Zero();
    for(std::size_t k = 0; k < ln[outer].size(); ++k) {
      const internal::SPoint_2 q = pl.to_2(mesh.nodes[ln[outer][k]]);
      const Eigen::Vector3d x(q.x(), q.y(), 1);
      N += x * x.transpose();
      R += x * Eigen::RowVector2d(double(lc[outer][k][0]), double(lc[outer][k][1]));
    }
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(N);
    if(!lu.isInvertible()) return lattice.fail(name + ": its outer loop is degenerate (no plane to place the holes in)");
    const Eigen::Matrix<double, 3, 2> C = lu.solve(R);
    const std::size_t wi = std::size_t(hi[0] - lo[0]), wj = std::size_t(hi[1] - lo[1]);
    const std::vector<int> w = windings(std::vector<Index>(1, outer), lo[0], lo[1], wi, wj);
    // taken[p]: 1 on the outer loop or outside it, 2 on a hole placed before
    std::vector<char> taken((wi + 1) * (wj + 1), 0);
    for(std::size_t j = 0; j <= wj; ++j)
      for(std::size_t i = 0; i <= wi; ++i) {
        bool in = i > 0 && j > 0 && i < wi && j < wj;
        for(std::size_t c = 0; in && c < 4; ++c) in = w[(j - c / 2) * wi + (i - c % 2)] == 1;
        taken[j * (wi + 1) + i] = in ? 0 : 1;
      }
    for(Index l = 0; l < S.loops.size(); ++l) {
      if(l == outer) continue;
      double o[2] = {0, 0};
      for(std::size_t k = 0; k < ln[l].size(); ++k) {
        const internal::SPoint_2 q = pl.to_2(mesh.nodes[ln[l][k]]);
        const Eigen::RowVector2d x = Eigen::RowVector3d(q.x(), q.y(), 1) * C;
        o[0] += (x[0] - double(lc[l][k][0])) / double(ln[l].size());
        o[1] += (x[1] - double(lc[l][k][1])) / double(ln[l].size());
      }
      long hlo[2], hhi[2];
      box_of(l, hlo, hhi);
      std::vector<std::pair<double, IJ>> candidates;
      for(long oj = lo[1] + 1 - hlo[1]; oj + hhi[1] <= hi[1] - 1; ++oj)
        for(long oi = lo[0] + 1 - hlo[0]; oi + hhi[0] <= hi[0] - 1; ++oi)
          candidates.push_back({CGAL::square(double(oi) - o[0]) + CGAL::square(double(oj) - o[1]), IJ{{oi, oj}}});
      std::stable_sort(candidates.begin(), candidates.end(),
                       [](const std::pair<double, IJ>& x, const std::pair<double, IJ>& y) { return x.first < y.first; });
      bool placed = false;
      for(const auto& cand : candidates) {
        bool free = true;
        for(std::size_t k = 0; free && k < lc[l].size(); ++k)
          free = !taken[std::size_t(lc[l][k][1] + cand.second[1] - lo[1]) * (wi + 1) + std::size_t(lc[l][k][0] + cand.second[0] - lo[0])];
        if(!free) continue;
        for(IJ& c : lc[l]) {
          c[0] += cand.second[0];
          c[1] += cand.second[1];
          taken[std::size_t(c[1] - lo[1]) * (wi + 1) + std::size_t(c[0] - lo[0])] = 2;
        }
        placed = true;
        break;
      }
      if(!placed)
        return lattice.fail(name + ", loop " + std::to_string(l) + ": the hole (" + std::to_string(hhi[0] - hlo[0]) + " x " +
                    std::to_string(hhi[1] - hlo[1]) + " intervals) does not fit inside the outer loop (" +
                    std::to_string(wi) + " x " + std::to_string(wj) + ") in (i, j) space");
    }
  }
  // 3. the lattice's bounding box; every boundary node at its own lattice point
  for(auto& v : lc)
    for(IJ& c : v) { c[0] -= lo[0]; c[1] -= lo[1]; }
  const std::size_t ni = std::size_t(hi[0] - lo[0]), nj = std::size_t(hi[1] - lo[1]);
  if(ni < 1 || nj < 1) return lattice.fail(name + ": its lattice polygon is flat (" + std::to_string(ni) + " x " + std::to_string(nj) + ")");
  out.ni = ni;
  out.nj = nj;
  out.nodes.assign((ni + 1) * (nj + 1), none);
  auto id = [&](std::size_t i, std::size_t j) { return j * (ni + 1) + i; };
  for(Index l = 0; l < S.loops.size(); ++l)
    for(std::size_t k = 0; k < ln[l].size(); ++k) {
      Mesh_node_index& slot = out.nodes[id(std::size_t(lc[l][k][0]), std::size_t(lc[l][k][1]))];
      if(slot != none)
        return lattice.fail(name + ", loop " + std::to_string(l) + ": its loops touch or cross at lattice point " +
                    point_name(lc[l][k][0], lc[l][k][1]) + " (the interval counts do not make a simple rectilinear polygon)");
      slot = ln[l][k];
    }
  // 4. cells inside: winding number 1; 0 outside; anything else an overlap
  std::vector<Index> all(S.loops.size());
  for(Index l = 0; l < S.loops.size(); ++l) all[l] = l;
  const std::vector<int> w = windings(all, 0, 0, ni, nj);
  out.cells.assign(ni * nj, 0);
  for(std::size_t c = 0; c < w.size(); ++c) {
    if(w[c] != 0 && w[c] != 1)
      return lattice.fail(name + ": its loops overlap in (i, j) space at cell " + point_name(long(c % ni), long(c / ni)) +
                  " (loops turning the wrong way)");
    out.cells[c] = char(w[c]);
  }
  if(out.number_of_cells() == 0) return lattice.fail(name + ": no lattice cell inside its loops");
  // 5. interior lattice points: all four cells around them inside; reflex boundary points: three
  std::vector<IJ> inner, reflex;
  auto cell = [&](long ci, long cj) { return lattice.cell(ci, cj); };
  {
    const std::string why = lattice.lattice_points("the surface", inner, reflex);
    if(!why.empty()) return lattice.fail(why);
  }
  // 6. placement. The cuts along i from every reflex point to the boundary split the polygon into
  //    logical rectangles (the submap's decomposition, Whiteley et al. 1996), the cuts along j from
  //    every reflex point to the boundary or the first i cut split them further; cut nodes are
  //    placed on the straight line between the cut's two ends, projected. The other interior
  //    points solve the discrete Laplace equation on the lattice graph (each the mean of its four
  //    neighbours) with the boundary and the cuts fixed, in 3-D, then are projected; in a
  //    rectangle with evenly spaced sides this is its bilinear grid.
  internal::Meshed_surface_geometry geo(brep, s);
  std::vector<P3> cut_point(out.nodes.size());
  std::vector<char> on_cut(out.nodes.size(), 0);
  for(const IJ& r : reflex)
    for(long di : {-1L, 1L}) {
      const long ci = di > 0 ? r[0] : r[0] - 1;
      if(!cell(ci, r[1] - 1) || !cell(ci, r[1])) continue;  // the edge towards di is not inside
      long e = r[0] + di;
      while(out.nodes[id(std::size_t(e), std::size_t(r[1]))] == none) e += di;
      const P3 &a = mesh.nodes[out.nodes[id(std::size_t(r[0]), std::size_t(r[1]))]], &b = mesh.nodes[out.nodes[id(std::size_t(e), std::size_t(r[1]))]];
      const double m = double(std::labs(e - r[0]));
      for(long i = r[0] + di; i != e; i += di) {
        const std::size_t v = id(std::size_t(i), std::size_t(r[1]));
        if(on_cut[v]) continue;
        on_cut[v] = 1;
        cut_point[v] = geo.project(a + (double(std::labs(i - r[0])) / m) * (b - a));
      }
    }
  // then along j, from every reflex point to the boundary or to the first cut point along i
  auto fixed_point = [&](std::size_t v) -> const P3& { return on_cut[v] ? cut_point[v] : mesh.nodes[out.nodes[v]]; };
  for(const IJ& r : reflex)
    for(long dj : {-1L, 1L}) {
      const long cj = dj > 0 ? r[1] : r[1] - 1;
      if(!cell(r[0] - 1, cj) || !cell(r[0], cj)) continue;
      long e = r[1] + dj;
      while(out.nodes[id(std::size_t(r[0]), std::size_t(e))] == none && !on_cut[id(std::size_t(r[0]), std::size_t(e))]) e += dj;
      const P3 a = fixed_point(id(std::size_t(r[0]), std::size_t(r[1]))), b = fixed_point(id(std::size_t(r[0]), std::size_t(e)));
      const double m = double(std::labs(e - r[1]));
      for(long j = r[1] + dj; j != e; j += dj) {
        const std::size_t v = id(std::size_t(r[0]), std::size_t(j));
        on_cut[v] = 1;
        cut_point[v] = geo.project(a + (double(std::labs(j - r[1])) / m) * (b - a));
      }
    }
  static const int nb[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  std::vector<long> unk(out.nodes.size(), -1);
  std::vector<IJ> free_points;
  for(const IJ& c : inner)
    if(!on_cut[id(std::size_t(c[0]), std::size_t(c[1]))]) {
      unk[id(std::size_t(c[0]), std::size_t(c[1]))] = long(free_points.size());
      free_points.push_back(c);
    }
  Eigen::MatrixXd x;
  if(!free_points.empty()) {
    const Eigen::Index nu = Eigen::Index(free_points.size());
    std::vector<Eigen::Triplet<double>> trip;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nu, 3);
    for(Eigen::Index u = 0; u < nu; ++u) {
      trip.emplace_back(u, u, 4.0);
      for(const auto& d : nb) {
        const std::size_t v = id(std::size_t(free_points[std::size_t(u)][0] + d[0]), std::size_t(free_points[std::size_t(u)][1] + d[1]));
        if(unk[v] >= 0) trip.emplace_back(u, Eigen::Index(unk[v]), -1.0);
        else {
          const P3& q = on_cut[v] ? cut_point[v] : mesh.nodes[out.nodes[v]];
          rhs(u, 0) += q.x();
          rhs(u, 1) += q.y();
          rhs(u, 2) += q.z();
        }
      }
    }
    Eigen::SparseMatrix<double> A(nu, nu);
    A.setFromTriplets(trip.begin(), trip.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
    if(solver.info() != Eigen::Success) return lattice.fail(name + ": the lattice Laplacian could not be factorised");
    x = solver.solve(rhs);
  }
  for(const IJ& c : inner) {  // in lattice order
    const std::size_t v = id(std::size_t(c[0]), std::size_t(c[1]));
    const P3 p = on_cut[v] ? cut_point[v]
                           : geo.project(P3(x(unk[v], 0), x(unk[v], 1), x(unk[v], 2)));
    out.nodes[v] = mesh.add_node(p, Mesh_node_owner{2, S.id});
  }
  return lattice.finish(geo, inner, smoothing_iterations);
}

/// Meshes a periodic surface (two loops with equal interval counts) with `layers` rows of quads
/// between them. Column 0 of loop 1 is the node that best matches column 0 of loop 0. A periodic
/// surface with holes: mesh_periodic_surface_with_holes().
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
  // u and its gradient at a point of the surface (closest triangle); `near` is the walk's last
  // closest point, from which the tree's search starts (the result is the exact closest point:
  // the hint only bounds the search, so that a column's steps cost short searches)
  std::pair<P3, std::size_t> near;
  auto closest = [&](const P3& p) {
    near = geo.closest(p, near);
    return near.first;
  };
  auto eval = [&](const P3& p, double& val, internal::SVector_3& grad) {
    const Index t = S.triangles[(near = geo.closest(p, near)).second];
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
  std::vector<std::vector<P3>> rows_of(n), path(n);
  std::vector<P3> landing(n);
  for(std::size_t c = 0; c < n; ++c) {
    P3 p = mesh.nodes[A[c]];
    near = geo.closest(p);
    path[c].push_back(p);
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
      P3 q = closest(p + (step / gl) * g);
      double uq;
      internal::SVector_3 gq;
      eval(q, uq, gq);
      if(uq <= uv) { q = p + (step / gl) * g; uq = uv + step * gl; }
      while(rc.size() + 1 < m && uq >= double(rc.size() + 1) / double(m)) {
        const double target = double(rc.size() + 1) / double(m);
        const double w = uq > uv ? (target - uv) / (uq - uv) : 1;
        rc.push_back(closest(p + w * (q - p)));
      }
      p = q;
      path[c].push_back(p);
      up = uq;
    }
    (void)up;
    // continue to loop 1 for the landing point
    for(std::size_t it = 0; it < max_steps; ++it) {
      eval(p, uv, g);
      const double gl = std::sqrt(g.squared_length());
      if(!(gl > 0) || uv >= 1 - 1e-9) break;
      const double step = (std::min)(hmean, (1 - uv) / gl) / 4 + 1e-12;
      P3 q = closest(p + (step / gl) * g);
      if(CGAL::squared_distance(q, p) < 1e-24) break;
      p = q;
      path[c].push_back(p);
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
    // The rows at equal arc-length fractions of the traced column (on a cylinder or a bent tube
    // each row's nodes are then a fixed fraction of the way along their columns, which the level
    // sets of the piecewise-linear harmonic function are only up to the triangulation's error:
    // rows that wobble along a straight hole), then the gap between the column's landing point
    // and its paired node of loop 1 spread over the rows.
    std::vector<P3> col = path[c];
    if(col.size() < 2) col.assign(2, mesh.nodes[A[c]]);
    const internal::SVector_3 gap = mesh.nodes[B[c]] - landing[c];
    std::vector<double> cum(col.size(), 0);
    for(std::size_t k = 1; k < col.size(); ++k) cum[k] = cum[k - 1] + std::sqrt(CGAL::squared_distance(col[k - 1], col[k]));
    std::size_t seg = 0;
    for(std::size_t r = 1; r < m; ++r) {
      const double at = cum.back() * double(r) / double(m);
      while(seg + 2 < col.size() && cum[seg + 1] < at) ++seg;
      const double len = cum[seg + 1] - cum[seg];
      const double w = len > 0 ? (std::min)(1.0, (std::max)(0.0, (at - cum[seg]) / len)) : 0;
      P3 q = cum.back() > 0 ? col[seg] + w * (col[seg + 1] - col[seg])
                            : mesh.nodes[A[c]] + (double(r) / double(m)) * (mesh.nodes[B[c]] - mesh.nodes[A[c]]);
      q = geo.project(q + (double(r) / double(m)) * gap);
      out.nodes[r * n + c] = mesh.add_node(q, Mesh_node_owner{2, S.id});
    }
  }
  internal::Quad_normal_frame frame;
  internal::grid_quads(mesh, out, geo, quads, frame);
  internal::smooth_grid(mesh, out, frame, geo, smoothing_iterations);
  std::size_t folded = 0;
  internal::grid_quality(mesh, frame, geo, &folded);
  if(folded) { reason = std::to_string(folded) + " folded quad(s)"; return false; }
  return true;
}

/// Meshes a periodic surface with holes (Shepherd et al. 2000, §2.2.1: "two flat loops, and any
/// number of interior loops"; a cylinder wall with windows, a boss's side with a notch): the
/// submap of a periodic lattice (White & Tautges 2000, §2 "Submapped mesh", with i wrapping
/// around). Column i = 0..n-1 runs along the flat loop walked +i (row 0), the other flat loop is
/// row `layers`, paired by angle about the axis between the two loops' centres; every hole node
/// gets lattice coordinates by walking its loop with one step per curve interval along its
/// curves' directions in `sc` (as mesh_submap_surface() does), the hole's column from the angles
/// of its nodes about the axis (the nearest whole offset), its row `hole_rows[l]` from the interval
/// assignment (which ties it to the sweep's layers), or, where that is -1, from the nodes' places
/// along the axis. The lattice cells inside a hole are left out (winding numbers, as for a submap),
/// the other cells are one quad each. Interior lattice points solve the discrete Laplace equation
/// on the lattice graph in (column, axial fraction) space with the loop nodes fixed at their own
/// coordinates there, are lifted onto the cylinder (or cone) through the two flat loops' mean
/// radii and projected onto the surface's triangulation, then smoothed with the lattice kept
/// (smooth_stencils()). Fails with `reason` and leaves `mesh` as it was when the flat loops do not
/// wind once about the axis or differ in interval counts, when a hole does not close in (i, j),
/// turns the wrong way, leaves the rows strictly between the flat loops or overlaps another hole,
/// or when a quad folds.
inline bool mesh_periodic_surface_with_holes(const Faceted_brep& brep, Index s, const Surface_classification& sc, int layers,
                                             const std::vector<int>& hole_rows, const Curve_meshes& cm, Sweep_mesh& mesh,
                                             Structured_surface_mesh& out, std::vector<Sweep_mesh::Quad>& quads,
                                             std::string& reason, int smoothing_iterations = 20)
{
  typedef internal::SPoint_3 P3;
  typedef internal::SVector_3 V3;
  typedef internal::Lattice_point IJ;
  const Mesh_node_index none = Structured_surface_mesh::none;
  const auto& S = brep.surfaces[s];
  const internal::Lattice_surface_mesher lattice("periodic surface " + std::to_string(S.id), S.id, true, mesh, out, quads, reason);
  const std::string& name = lattice.name();
  // 1. the flat loops: all +i (row 0) and all -i (row `layers`)
  Index f0 = invalid_index, f1 = invalid_index;
  for(Index l = 0; l < S.loops.size() && l < sc.directions.size(); ++l) {
    const auto& d = sc.directions[l];
    if(d.empty()) continue;
    if(f0 == invalid_index && std::all_of(d.begin(), d.end(), [](int x) { return x == 0; })) f0 = l;
    else if(f1 == invalid_index && std::all_of(d.begin(), d.end(), [](int x) { return x == 2; })) f1 = l;
  }
  if(f0 == invalid_index || f1 == invalid_index || sc.directions.size() != S.loops.size())
    return lattice.fail(name + ": no two flat loops (+i and -i) in its scheme");
  if(layers < 2) return lattice.fail(name + ": " + std::to_string(layers) + " layer(s) across it leave no row for its holes");
  std::vector<Mesh_node_index> A = cm.loop_nodes(S.loops[f0]), B = cm.loop_nodes(S.loops[f1]);
  if(A.size() != B.size() || A.size() < 3)
    return lattice.fail(name + ": the two flat loops have different interval counts (" + std::to_string(A.size()) + "/" +
                std::to_string(B.size()) + ")");
  std::reverse(B.begin(), B.end());  // walked -i: reversed it runs +i
  const std::size_t n = A.size(), m = std::size_t(layers);
  // 2. cylindrical coordinates about the axis between the flat loops' centres
  V3 c0v(0, 0, 0), c1v(0, 0, 0);
  for(std::size_t c = 0; c < n; ++c) { c0v = c0v + (mesh.nodes[A[c]] - CGAL::ORIGIN); c1v = c1v + (mesh.nodes[B[c]] - CGAL::ORIGIN); }
  const P3 c0 = CGAL::ORIGIN + c0v / double(n), c1 = CGAL::ORIGIN + c1v / double(n);
  V3 ax = c1 - c0;
  const double len = std::sqrt(ax.squared_length());
  double perimeter = 0;
  for(std::size_t c = 0; c < n; ++c) perimeter += std::sqrt(CGAL::squared_distance(mesh.nodes[A[c]], mesh.nodes[A[(c + 1) % n]]));
  if(!(len > 1e-3 * perimeter)) return lattice.fail(name + ": the centres of its flat loops coincide (no axis to place its holes about)");
  ax = ax / len;
  V3 e1(0, 0, 0);
  for(std::size_t c = 0; c < n && !(e1.squared_length() > 0); ++c) {
    const V3 d = mesh.nodes[A[c]] - c0;
    e1 = d - (d * ax) * ax;
  }
  if(!(e1.squared_length() > 0)) return lattice.fail(name + ": its first flat loop lies on the axis");
  e1 = e1 / std::sqrt(e1.squared_length());
  const V3 e2 = CGAL::cross_product(ax, e1);
  auto angle = [&](const P3& p) {
    const V3 d = p - c0;
    return std::atan2(d * e2, d * e1);
  };
  auto axial = [&](const P3& p) { return ((p - c0) * ax) / len; };
  auto radius = [&](const P3& p) {
    const V3 d = p - c0;
    return std::sqrt((d - (d * ax) * ax).squared_length());
  };
  auto wrap = [](double x) { return x - 2 * CGAL_PI * std::floor((x + CGAL_PI) / (2 * CGAL_PI)); };  // to [-pi, pi)
  // unwrapped angles along each flat loop; each must wind once, the same way
  auto unwrapped = [&](const std::vector<Mesh_node_index>& L, std::vector<double>& th) {
    th.assign(L.size() + 1, angle(mesh.nodes[L[0]]));
    for(std::size_t c = 1; c <= L.size(); ++c) {
      const double d = wrap(angle(mesh.nodes[L[c % L.size()]]) - angle(mesh.nodes[L[c - 1]]));
      th[c] = th[c - 1] + d;
    }
    return th.back() - th.front();
  };
  std::vector<double> thA, thB;
  const double windA = unwrapped(A, thA);
  const double sigma = windA > 0 ? 1.0 : -1.0;
  if(std::abs(std::abs(windA) - 2 * CGAL_PI) > 1e-3) return lattice.fail(name + ": its flat loop does not wind once about the axis between the loops");
  for(std::size_t c = 1; c <= n; ++c)
    if(!((thA[c] - thA[c - 1]) * sigma > 0)) return lattice.fail(name + ": its flat loop turns back about the axis");
  // pair the other flat loop by angle
  {
    std::size_t best = 0;
    double bc = 1e300;
    for(std::size_t o = 0; o < n; ++o) {
      double cost = 0;
      for(std::size_t c = 0; c < n; ++c) cost += CGAL::square(wrap(angle(mesh.nodes[B[(c + o) % n]]) - thA[c]));
      if(cost < bc) { bc = cost; best = o; }
    }
    std::rotate(B.begin(), B.begin() + long(best), B.end());
  }
  const double windB = unwrapped(B, thB);
  if(std::abs(windB - windA) > 1e-3) return lattice.fail(name + ": its flat loops wind about the axis in opposite senses");
  // the fractional column of an angle (by the angles of the nodes of the first flat loop)
  auto column_of = [&](double th) {
    const double x = std::fmod(sigma * (th - thA[0]), 2 * CGAL_PI);
    const double v = x < 0 ? x + 2 * CGAL_PI : x;
    for(std::size_t c = 0; c < n; ++c) {
      const double a = sigma * (thA[c] - thA[0]), b = sigma * (thA[c + 1] - thA[0]);
      if(v >= a && v < b) return double(c) + (v - a) / (b - a);
    }
    return double(n) - 1e-9;
  };
  // 3. lattice coordinates of the holes, walked, then placed
  out.ni = n;
  out.nj = m;
  out.nodes.assign(n * (m + 1), none);
  out.cells.assign(n * m, 1);
  auto id = [&](long i, long j) { return std::size_t(j) * n + std::size_t(((i % long(n)) + long(n)) % long(n)); };
  std::vector<double> pu(out.nodes.size(), 0), pv(out.nodes.size(), 0);  // (column, axial fraction) of fixed nodes
  for(std::size_t c = 0; c < n; ++c) {
    out.nodes[id(long(c), 0)] = A[c];
    out.nodes[id(long(c), long(m))] = B[c];
    pu[id(long(c), 0)] = double(c);
    pu[id(long(c), long(m))] = double(c) + sigma * wrap(angle(mesh.nodes[B[c]]) - thA[c]) * double(n) / (2 * CGAL_PI);
    pv[id(long(c), 0)] = axial(mesh.nodes[A[c]]);
    pv[id(long(c), long(m))] = axial(mesh.nodes[B[c]]);
  }
  for(Index l = 0; l < S.loops.size(); ++l) {
    if(l == f0 || l == f1) continue;
    const std::string lname = name + ", loop " + std::to_string(l);
    std::vector<Mesh_node_index> ln;
    std::vector<IJ> lc;
    long sum[4];
    {
      const std::string why = internal::walk_lattice_loop(brep, S.loops[l], sc.directions[l], cm, lname, ln, lc, sum);
      if(!why.empty()) return lattice.fail(why);
    }
    if(sum[0] >= long(n)) return lattice.fail(lname + ": the hole is as wide as the flat loops (" + std::to_string(sum[0]) + " intervals)");
    // column offset: the circular mean of (column of the node's angle - walked i); row offset
    double cx = 0, cy = 0, row = 0;
    for(std::size_t k = 0; k < ln.size(); ++k) {
      const double ph = 2 * CGAL_PI * (column_of(angle(mesh.nodes[ln[k]])) - double(lc[k][0])) / double(n);
      cx += std::cos(ph);
      cy += std::sin(ph);
      row += axial(mesh.nodes[ln[k]]) * double(m) - double(lc[k][1]);
    }
    const long oi = std::lround(std::atan2(cy, cx) * double(n) / (2 * CGAL_PI));
    const long oj = l < hole_rows.size() && hole_rows[l] >= 0 ? long(hole_rows[l]) : std::lround(row / double(ln.size()));
    long lo[2] = {lc[0][0] + oi, lc[0][1] + oj}, hi[2] = {lo[0], lo[1]};
    for(IJ& c : lc) {
      c[0] += oi;
      c[1] += oj;
      for(int d = 0; d < 2; ++d) { lo[d] = (std::min)(lo[d], c[d]); hi[d] = (std::max)(hi[d], c[d]); }
    }
    if(lo[1] < 1 || hi[1] > long(m) - 1)
      return lattice.fail(lname + ": the hole spans rows " + std::to_string(lo[1]) + " .. " + std::to_string(hi[1]) +
                  ", not strictly between the flat loops (rows 0 and " + std::to_string(m) + ")");
    for(std::size_t k = 0; k < ln.size(); ++k) {
      const std::size_t v = id(lc[k][0], lc[k][1]);
      if(out.nodes[v] != none) return lattice.fail(lname + ": it touches another loop at lattice point (" + std::to_string(lc[k][0]) + ", " + std::to_string(lc[k][1]) + ")");
      out.nodes[v] = ln[k];
      double u = column_of(angle(mesh.nodes[ln[k]]));
      const long col = ((lc[k][0] % long(n)) + long(n)) % long(n);
      while(u - double(col) > double(n) / 2) u -= double(n);
      while(double(col) - u > double(n) / 2) u += double(n);
      pu[v] = u;
      pv[v] = axial(mesh.nodes[ln[k]]);
    }
    // cells inside the hole: winding number -1 about it (a ray towards +i crosses its j steps)
    const std::size_t wi = std::size_t(hi[0] - lo[0]), wj = std::size_t(hi[1] - lo[1]);
    const std::vector<int> w = internal::lattice_windings({&lc}, lo[0], lo[1], wi, wj);
    for(std::size_t j = 0; j < wj; ++j)
      for(std::size_t i = wi; i-- > 0;) {
        const int acc = w[j * wi + i];
        if(acc == 0) continue;
        if(acc != -1) return lattice.fail(lname + ": the hole turns the wrong way in (i, j) space (its directions do not match the flat loops')");
        char& cell = out.cells[std::size_t(lo[1]) * n + j * n + std::size_t((((lo[0] + long(i)) % long(n)) + long(n)) % long(n))];
        if(!cell) return lattice.fail(lname + ": it overlaps another hole in (i, j) space");
        cell = 0;
      }
  }
  // 4. lattice points: loop nodes on a cell inside; interior points with all four cells inside
  std::vector<IJ> inner, reflex;
  {
    const std::string why = lattice.lattice_points("a hole", inner, reflex);
    if(!why.empty()) return lattice.fail(why);
  }
  // 5. placement: the discrete Laplace equation in (column, axial fraction), lifted, projected
  static const int nb[4][2] = {{-1, 0}, {1, 0}, {0, -1}, {0, 1}};
  std::vector<long> unk(out.nodes.size(), -1);
  for(std::size_t k = 0; k < inner.size(); ++k) unk[id(inner[k][0], inner[k][1])] = long(k);
  internal::Meshed_surface_geometry geo(brep, s);
  if(!inner.empty()) {
    const Eigen::Index nu = Eigen::Index(inner.size());
    std::vector<Eigen::Triplet<double>> trip;
    Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(nu, 2);
    for(Eigen::Index u = 0; u < nu; ++u) {
      trip.emplace_back(u, u, 4.0);
      for(const auto& d : nb) {
        const long ri = inner[std::size_t(u)][0] + d[0], rj = inner[std::size_t(u)][1] + d[1];
        const std::size_t v = id(ri, rj);
        const double shift = double(ri - (((ri % long(n)) + long(n)) % long(n)));  // across the wrap
        if(unk[v] >= 0) {
          trip.emplace_back(u, Eigen::Index(unk[v]), -1.0);
          rhs(u, 0) += shift;
        } else {
          rhs(u, 0) += pu[v] + shift;
          rhs(u, 1) += pv[v];
        }
      }
    }
    Eigen::SparseMatrix<double> M(nu, nu);
    M.setFromTriplets(trip.begin(), trip.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(M);
    if(solver.info() != Eigen::Success) return lattice.fail(name + ": the lattice Laplacian could not be factorised");
    const Eigen::MatrixXd x = solver.solve(rhs);
    double rA = 0, rB = 0;
    for(std::size_t c = 0; c < n; ++c) { rA += radius(mesh.nodes[A[c]]) / double(n); rB += radius(mesh.nodes[B[c]]) / double(n); }
    for(std::size_t k = 0; k < inner.size(); ++k) {
      const double u = x(Eigen::Index(k), 0), v = x(Eigen::Index(k), 1);
      const double f = u - double(n) * std::floor(u / double(n));
      const std::size_t c = (std::min)(std::size_t(f), n - 1);
      const double th = thA[c] + (f - double(c)) * (thA[c + 1] - thA[c]);
      const double r = (1 - v) * rA + v * rB;
      const P3 q = c0 + (v * len) * ax + (r * std::cos(th)) * e1 + (r * std::sin(th)) * e2;
      out.nodes[id(inner[k][0], inner[k][1])] = mesh.add_node(geo.project(q), Mesh_node_owner{2, S.id});
    }
  }
  return lattice.finish(geo, inner, smoothing_iterations);
}

} // namespace Sweep
} // namespace CGAL

#endif
