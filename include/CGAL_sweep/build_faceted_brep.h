// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_BUILD_FACETED_BREP_H
#define CGAL_SWEEP_BUILD_FACETED_BREP_H

/// \file build_faceted_brep.h
/// Builds the faceted B-rep from a Triangle_soup, the one place where topology is derived, and
/// from any CGAL face graph (`Surface_mesh`, `Polyhedron_3`, ...) whose faces carry a surface id
/// through a property map, for example the patch ids written by
/// `CGAL::Polygon_mesh_processing::sharp_edges_segmentation()`.

#include <CGAL_sweep/Sweep_parameters.h>
#include <CGAL_sweep/Triangle_soup.h>
#include <CGAL_sweep/internal/brep_topology.h>
#include <CGAL_sweep/internal/orient_volumes.h>

#include <CGAL/boost/graph/graph_concepts.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Kernel_traits.h>

#include <boost/concept_check.hpp>

#include <array>
#include <map>
#include <vector>

namespace CGAL {
namespace Sweep {

/// Builds the faceted B-rep from a triangle soup with surface ids: surfaces, curves, vertices and
/// oriented loops (internal/brep_topology.h), then the volumes, each surface oriented out of or
/// into each volume it bounds (internal/orient_volumes.h). The soup's points and triangles are
/// moved into the result.
///
/// Defects of the triangulation are local (see `Faceted_brep::defects`): a surface with a
/// degenerate or folded triangle, a non-manifold edge or node, or triangles that cannot be
/// oriented consistently is left out of the topology and makes the volumes it bounds defective;
/// so does a volume that is not closed or not orientable. Triangles of one surface listed with
/// mixed orientation are re-oriented (a repaired defect).
/// \throws Input_error for what makes the whole input unusable: no triangles, non-finite
///         coordinates, triangles that refer to missing nodes, a surface listed twice by a volume
///         or claimed by three, overlapping volumes.
inline Faceted_brep build_faceted_brep(Triangle_soup& soup)
{
  Faceted_brep brep;
  internal::Brep_topology(soup, brep).run();
  try {
    internal::Volume_orienter(brep, soup.volumes).run();
  } catch(...) {
    soup.points = std::move(brep.points);  // leave the soup as it came when the build fails
    soup.triangles = std::move(brep.triangles);
    throw;
  }
  return brep;
}

/// Builds the faceted B-rep of a face graph.
///
/// \tparam FaceListGraph a model of `FaceListGraph` (faces with three or more vertices; polygons
///         are split into triangle fans, so non-convex polygons must be triangulated first)
/// \tparam SurfaceIdMap a readable property map from `face_descriptor` to an integer surface id
/// \param np optional named parameters:
///   - `vertex_point_map`: the points of the vertices (default: the graph's `vertex_point` map)
///   - `vertex_index_map`: indices of the vertices (default: the graph's, initialized on demand)
///   - `face_index_map`: indices of the faces, used to name faces in error messages
///   - `geom_traits`: the traits whose `compute_x_3_object()` etc. read the coordinates
///     (default: the kernel of the point type)
///
/// Surfaces keep the ids of `surface_ids`; curves and vertices are numbered from 1 in a
/// deterministic order; every connected set of surfaces (through shared curves) is one volume,
/// numbered from 1. Defects are local as for the soup overload.
/// \throws Input_error for non-finite points and faces with fewer than three vertices.
template <class FaceListGraph, class SurfaceIdMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Faceted_brep build_faceted_brep(const FaceListGraph& g, SurfaceIdMap surface_ids,
                                const NamedParameters& np = CGAL::parameters::default_values())
{
  BOOST_CONCEPT_ASSERT((CGAL::concepts::FaceListGraph<FaceListGraph>));
  BOOST_CONCEPT_ASSERT((boost::ReadablePropertyMapConcept<
                        SurfaceIdMap, typename boost::graph_traits<FaceListGraph>::face_descriptor>));
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef typename GetVertexPointMap<FaceListGraph, NamedParameters>::const_type VPM;
  typedef typename GetGeomTraits<FaceListGraph, NamedParameters>::type Traits;
  VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(vertex_point, g));
  Traits traits = choose_parameter<Traits>(get_parameter(np, CGAL::internal_np::geom_traits));
  auto vim = CGAL::get_initialized_vertex_index_map(g, np);
  auto fim = CGAL::get_initialized_face_index_map(g, np);

  Triangle_soup soup;
  soup.source_name = "face graph";
  soup.element_word = "face";
  soup.points.resize(num_vertices(g));
  auto cx = traits.compute_x_3_object();
  auto cy = traits.compute_y_3_object();
  auto cz = traits.compute_z_3_object();
  for(auto v : vertices(g)) {
    const auto& p = get(vpm, v);
    std::size_t i = std::size_t(get(vim, v));
    if(i >= soup.points.size()) throw Input_error("vertex index map is not in [0, num_vertices)", soup.source_name);
    soup.points[i] = Faceted_brep::Point_3(CGAL::to_double(cx(p)), CGAL::to_double(cy(p)), CGAL::to_double(cz(p)));
  }
  for(auto f : faces(g)) {
    std::vector<Node_index> poly;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, g), g)) poly.push_back(Node_index(get(vim, target(h, g))));
    long tag = long(get(fim, f));
    if(poly.size() < 3)
      throw Input_error("face " + std::to_string(tag) + " has fewer than three vertices", soup.source_name);
    int sid = int(get(surface_ids, f));
    for(std::size_t k = 1; k + 1 < poly.size(); ++k) soup.add_triangle(poly[0], poly[k], poly[k + 1], sid, tag);
  }
  return build_faceted_brep(soup);
}

/// Builds the faceted B-rep of an assembly given as one closed face graph per volume: volume k
/// (numbered from 1) is bounded by the faces of `meshes[k-1]`, with surface ids from
/// `surface_ids[k-1]`. Equal surface ids in two meshes mean a surface shared by the two volumes:
/// its triangles must be the same in both (the points are welded by exact coordinates).
/// Named parameters as for the single-graph overload (applied to every mesh).
/// \throws Input_error when a shared surface is not triangulated identically in both meshes, and
///         for the errors of the single-graph overload.
template <class FaceListGraph, class SurfaceIdMap,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Faceted_brep build_faceted_brep(const std::vector<FaceListGraph>& meshes, const std::vector<SurfaceIdMap>& surface_ids,
                                const NamedParameters& np = CGAL::parameters::default_values())
{
  if(meshes.size() != surface_ids.size())
    throw Input_error("build_faceted_brep: " + std::to_string(meshes.size()) + " meshes but " +
                      std::to_string(surface_ids.size()) + " surface id maps");
  Triangle_soup soup;
  soup.source_name = "assembly of face graphs";
  soup.element_word = "face";
  std::map<std::array<double, 3>, Node_index> weld;
  // surface id -> (mesh, sorted triangles) of its first mesh
  std::map<int, std::pair<std::size_t, std::vector<std::array<Node_index, 3>>>> owner;
  std::map<int, std::vector<std::array<Node_index, 3>>> second;
  std::map<int, std::size_t> second_mesh;
  long tag = 0;
  for(std::size_t m = 0; m < meshes.size(); ++m) {
    Faceted_brep part = build_faceted_brep(meshes[m], surface_ids[m], np);  // validates each volume
    std::vector<Node_index> node(part.points.size());
    for(std::size_t i = 0; i < part.points.size(); ++i) {
      const auto& p = part.points[i];
      auto it = weld.emplace(std::array<double, 3>{p.x(), p.y(), p.z()}, Node_index(soup.points.size()));
      if(it.second) soup.points.push_back(p);
      node[i] = it.first->second;
    }
    std::vector<int> ids;
    for(const auto& sf : part.surfaces) ids.push_back(sf.id);
    soup.volumes.emplace_back(int(m + 1), ids);
    for(Index t = 0; t < part.triangles.size(); ++t) {
      int sid = part.surfaces[part.triangle_surface[t]].id;
      std::array<Node_index, 3> tr{node[part.triangles[t][0]], node[part.triangles[t][1]], node[part.triangles[t][2]]};
      std::array<Node_index, 3> key = tr;
      std::sort(key.begin(), key.end());
      auto o = owner.find(sid);
      if(o == owner.end() || o->second.first == m) {
        owner[sid].first = m;
        owner[sid].second.push_back(key);
        soup.add_triangle(tr[0], tr[1], tr[2], sid, tag);
      } else {
        second[sid].push_back(key);
        second_mesh[sid] = m;
      }
      ++tag;
    }
  }
  for(auto& sc : second) {
    auto& first = owner[sc.first].second;
    std::sort(first.begin(), first.end());
    std::sort(sc.second.begin(), sc.second.end());
    if(first != sc.second)
      throw Input_error("surface " + std::to_string(sc.first) + " is shared by meshes " +
                        std::to_string(owner[sc.first].first) + " and " + std::to_string(second_mesh[sc.first]) +
                        " but is not triangulated identically in both (the assembly is not conformal there)",
                        soup.source_name);
  }
  return build_faceted_brep(soup);
}

} // namespace Sweep
} // namespace CGAL

#endif
