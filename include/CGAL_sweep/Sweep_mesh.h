// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_SWEEP_MESH_H
#define CGAL_SWEEP_SWEEP_MESH_H

/// \file Sweep_mesh.h
/// The mesh the meshing stages build and the writers write: nodes classified on the entities of
/// the faceted B-rep they lie on, quadrilaterals per surface and hexahedra per volume.
///
/// The surface stages (curve meshes, structured linking meshes, all-quad source meshes, the
/// target morphed from the source) fill `nodes`, `node_owners` and `surfaces`; the sweeping stage
/// adds the interior nodes of each volume and its `volumes[].hexahedra`. A node lying on a curve or
/// vertex is stored once and shared by every surface (and volume) that uses it, so the boundary of a
/// conformal mesh is found by index comparison alone.
///
/// Element corner orders are gmsh's (and VTK's): a quad `q0 q1 q2 q3` runs around its boundary; a
/// hexahedron is the bottom quad `h0 h1 h2 h3` followed by the top quad `h4 h5 h6 h7` with `h(i+4)`
/// above `h(i)`, the bottom quad counter-clockwise seen from the top (positive Jacobian).

#include <CGAL_sweep/Faceted_brep.h>

#include <array>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Sweep {

/// Index of a mesh node in `Sweep_mesh::nodes`.
typedef std::uint32_t Mesh_node_index;

/// The B-rep entity a mesh node lies on: `dimension` 0 (vertex), 1 (curve), 2 (surface) or
/// 3 (volume interior); `id` is the entity's user-visible id (gmsh tag).
struct Mesh_node_owner
{
  int dimension = 3;
  int id = 0;
  bool operator==(const Mesh_node_owner& o) const { return dimension == o.dimension && id == o.id; }
};

class Sweep_mesh
{
public:
  typedef Faceted_brep::Point_3 Point_3;
  typedef std::array<Mesh_node_index, 4> Quad;
  typedef std::array<Mesh_node_index, 8> Hexahedron;

  /// The quadrilaterals of one surface of the B-rep, oriented like the surface's triangles
  /// (their normal, by the right-hand rule over q0 q1 q2 q3, is the triangles' normal).
  struct Surface_patch
  {
    int id = 0;
    std::vector<Quad> quads;
  };

  /// The hexahedra of one volume of the B-rep.
  struct Volume_block
  {
    int id = 0;
    std::vector<Hexahedron> hexahedra;
  };

  std::vector<Point_3> nodes;
  std::vector<Mesh_node_owner> node_owners;   ///< one per node
  std::vector<Surface_patch> surfaces;        ///< by increasing id
  std::vector<Volume_block> volumes;          ///< by increasing id

  Mesh_node_index add_node(const Point_3& p, Mesh_node_owner owner)
  {
    nodes.push_back(p);
    node_owners.push_back(owner);
    return Mesh_node_index(nodes.size() - 1);
  }

  std::size_t number_of_nodes() const { return nodes.size(); }
  std::size_t number_of_quads() const
  {
    std::size_t n = 0;
    for(const Surface_patch& s : surfaces) n += s.quads.size();
    return n;
  }
  std::size_t number_of_hexahedra() const
  {
    std::size_t n = 0;
    for(const Volume_block& v : volumes) n += v.hexahedra.size();
    return n;
  }

  /// The patch / block with the given id, or nullptr.
  const Surface_patch* surface(int id) const { return find(surfaces, id); }
  Surface_patch* surface(int id) { return find(surfaces, id); }
  const Volume_block* volume(int id) const { return find(volumes, id); }
  Volume_block* volume(int id) { return find(volumes, id); }

private:
  template <class V>
  static auto find(V& v, int id) -> decltype(&v[0])
  {
    for(auto& x : v)
      if(x.id == id) return &x;
    return nullptr;
  }
};

} // namespace Sweep
} // namespace CGAL

#endif
