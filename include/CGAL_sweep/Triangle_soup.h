// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_TRIANGLE_SOUP_H
#define CGAL_SWEEP_TRIANGLE_SOUP_H

/// \file Triangle_soup.h
/// The input of the B-rep builder (build_faceted_brep.h): triangles with a surface id each, plus
/// what a reader knows beyond the triangles. Every reader (gmsh files, the gmsh API, CGAL face
/// graphs) fills one; users may fill one themselves.

#include <CGAL_sweep/Faceted_brep.h>

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Sweep {

/// A triangle soup with a surface id per triangle, plus optional reader knowledge.
struct Triangle_soup
{
  std::vector<Faceted_brep::Point_3> points;
  std::vector<std::array<Node_index, 3>> triangles;
  std::vector<int> triangle_surface_id;
  /// Optional: a name per triangle for messages (gmsh element tags); empty means
  /// "index + 1 + triangle_tag_offset" (the MSH reader's case when the tags are consecutive).
  std::vector<long> triangle_tag;
  long triangle_tag_offset = 0;
  /// Optional: per node, the id of an input vertex (gmsh point) placed there, 0 if none.
  std::vector<int> node_vertex_id;
  /// Optional: mesh edges with the id of the input curve they lie on (gmsh line elements).
  std::vector<std::pair<std::array<Node_index, 2>, int>> curve_edges;
  /// Optional: volumes as (id, surface ids). Empty: one volume per connected set of surfaces.
  std::vector<std::pair<int, std::vector<int>>> volumes;
  /// Optional: per node, a name for messages (gmsh node tags); empty means "index + 1" (the MSH
  /// reader's case when the tags are 1, 2, 3, ... in file order).
  std::vector<long> node_tag;
  std::string source_name;
  /// How triangles are called in messages ("triangle" for gmsh elements, "face" for face graphs).
  std::string element_word = "triangle";

  /// Appends triangle (a, b, c) of surface `surface_id`, named `tag` in messages.
  void add_triangle(Node_index a, Node_index b, Node_index c, int surface_id, long tag)
  {
    if(triangle_tag.empty() && !triangles.empty() && tag != long(triangles.size()) + 1 + triangle_tag_offset)
      for(std::size_t t = 0; t < triangles.size(); ++t) triangle_tag.push_back(long(t) + 1 + triangle_tag_offset);
    if(triangles.empty() && triangle_tag.empty()) triangle_tag_offset = tag - 1;
    triangles.push_back({a, b, c});
    triangle_surface_id.push_back(surface_id);
    if(!triangle_tag.empty()) triangle_tag.push_back(tag);
  }
  /// Appends quadrangle (a, b, c, d) as the triangles (a, b, c) and (a, c, d), both named `tag`.
  void add_quadrangle(Node_index a, Node_index b, Node_index c, Node_index d, int surface_id, long tag)
  {
    add_triangle(a, b, c, surface_id, tag);
    add_triangle(a, c, d, surface_id, tag);
  }
};

} // namespace Sweep
} // namespace CGAL

#endif
