// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_FACETED_BREP_H
#define CGAL_SWEEP_FACETED_BREP_H

/// \file Faceted_brep.h
/// The faceted boundary representation every stage of CGAL_sweep works on: a triangulated
/// surface mesh whose triangles are grouped into surfaces, with the curves (polylines of mesh
/// edges between surfaces), vertices, oriented loops and volumes derived from it.
///
/// Definitions (White & Tautges 2000, §2): a *curve* is a maximal chain of mesh edges along which
/// the same set of surfaces meet; a *vertex* is a node where three or more surfaces meet, where the
/// set of surfaces changes, or a node the input names as a vertex (a gmsh point); a closed curve
/// gets exactly one vertex. Seam edges of periodic surfaces (both sides on the same surface) are
/// interior edges, so a cylinder side is an annulus with two loops.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep {

/// Index types. Node and triangle indices are 32 bit: models of up to 4 G triangles.
typedef std::uint32_t Node_index;
typedef std::size_t Index;
const Index invalid_index = (std::numeric_limits<Index>::max)();

/// The faceted B-rep. Geometry is evaluated in double precision (`CGAL::Epick`).
/// Entities are stored in vectors; `id` members are the user-visible ids (gmsh entity tags for
/// gmsh input, surface ids of the patch map and 1-based numbering for face graphs).
class Faceted_brep
{
public:
  typedef CGAL::Epick Kernel;
  typedef Kernel::Point_3 Point_3;
  typedef Kernel::Vector_3 Vector_3;

  /// One traversal of a curve inside a loop. `reversed` is true when the loop runs against the
  /// curve's node order. The loop's vertex at the start of this use is `start_vertex`.
  struct Curve_use
  {
    Index curve;
    bool reversed;
    Index start_vertex;
    /// Interior angle (degrees) of the surface at `start_vertex`, between the previous use and
    /// this one, measured as the sum of the surface's triangle angles in the corner's fan.
    double start_angle;
  };

  /// A boundary loop of a surface, oriented with the surface on its left (seen from the side the
  /// surface's triangles face).
  struct Loop
  {
    std::vector<Curve_use> uses;
  };

  struct Surface
  {
    int id;
    std::vector<Index> triangles;
    std::vector<Loop> loops;
    /// true when the surface's triangulation is unusable (see `defects`): it then has no loops and
    /// lies on no curve, and the volumes it bounds are not processed.
    bool defective = false;
  };

  struct Curve
  {
    int id;
    std::vector<Node_index> nodes;  ///< polyline; for a closed curve front() == back()
    Index source_vertex, target_vertex;
    std::vector<Index> surfaces;    ///< surfaces meeting along the curve, sorted by index
    /// For each edge of the polyline (nodes[k], nodes[k+1]): the triangles meeting there, one per
    /// entry of `surfaces` in the same order (invalid_index if that surface has no triangle there).
    std::vector<std::vector<Index>> edge_triangles;
    /// For each node of the polyline: the unit normal of each entry of `surfaces` there (the
    /// angle-weighted mean of the surface's triangle normals around the node, in the surface's
    /// own orientation). Estimates the tangent planes at the curve better than one triangle.
    std::vector<std::vector<Vector_3>> node_normals;
    bool closed() const { return nodes.size() > 2 && nodes.front() == nodes.back(); }
  };

  struct Vertex
  {
    int id;
    Node_index node;
  };

  /// A surface bounding a volume; orientation +1 when the surface's triangles face out of the
  /// volume, -1 when they face in.
  struct Volume_surface
  {
    Index surface;
    int orientation;
  };

  struct Volume
  {
    int id;
    std::vector<Volume_surface> surfaces;
    /// Entries of Faceted_brep::defects that make this volume unusable (a defective surface of it,
    /// or the volume itself not closed / not orientable); empty for a valid volume.
    std::vector<Index> defects;
  };

  /// What is wrong with (or was repaired in) the triangulation, found while the B-rep is built.
  enum class Defect_kind
  {
    REORIENTED_TRIANGLES,  ///< repaired: triangles of one surface listed with mixed orientation
    ZERO_AREA_TRIANGLE,    ///< a triangle with a repeated node or no area
    FOLDED_TRIANGLE,       ///< two neighbouring triangles of one surface folded onto each other
    NON_MANIFOLD_EDGE,     ///< more than two triangles of one surface at an edge, or two where other surfaces meet too
    NON_MANIFOLD_VERTEX,   ///< the surface's triangle fans touch at a node (broken fan, crossing boundary loops)
    NOT_ORIENTABLE,        ///< the surface's triangles cannot be oriented consistently
    MISSING_TRIANGLES,     ///< a volume lists a surface that has no triangles
    OPEN_VOLUME,           ///< a curve bounds only one surface of the volume
    NON_MANIFOLD_VOLUME,   ///< a curve bounds more than two surfaces of the volume
    VOLUME_NOT_ORIENTABLE, ///< the volume's surfaces cannot be oriented consistently, or enclose no volume
  };

  /// One defect of the triangulation. Surface defects reject only the volumes the surface bounds;
  /// volume defects only their volume; a repaired defect rejects nothing.
  struct Defect
  {
    Defect_kind kind;
    Index surface = invalid_index;  ///< the defective surface (invalid_index for a volume defect)
    Index volume = invalid_index;   ///< the defective volume (invalid_index for a surface defect)
    std::vector<long> nodes;        ///< mesh nodes where it is, as the input names them (gmsh node tags)
    std::string message;            ///< "surface 33: non-manifold edge (nodes 155, 154): ...; re-mesh finer"
    bool repaired() const { return kind == Defect_kind::REORIENTED_TRIANGLES; }
  };

  std::vector<Point_3> points;
  std::vector<std::array<Node_index, 3>> triangles;
  std::vector<Index> triangle_surface;
  std::vector<Surface> surfaces;
  std::vector<Curve> curves;
  std::vector<Vertex> vertices;
  std::vector<Volume> volumes;
  /// Defects and repairs of the triangulation, in the order found (see Defect).
  std::vector<Defect> defects;
  /// Name of the input (a file name), used in messages.
  std::string source_name;

  /// Why volume `v` cannot be processed (its defects' messages), or "" for a valid volume.
  std::string volume_defect_reason(Index v) const
  {
    std::string r;
    for(Index d : volumes[v].defects) r += (r.empty() ? "" : "; ") + defects[d].message;
    return r;
  }

  std::size_t number_of_triangles() const { return triangles.size(); }

  /// Index of the surface / curve / vertex / volume with the given id, or invalid_index.
  Index surface_index(int id) const { return find_id(surfaces, id); }
  Index curve_index(int id) const { return find_id(curves, id); }
  Index vertex_index(int id) const { return find_id(vertices, id); }
  Index volume_index(int id) const { return find_id(volumes, id); }

  /// Unit normal of a triangle (zero vector for a degenerate one).
  Vector_3 triangle_normal(Index t) const
  {
    const Point_3& a = points[triangles[t][0]];
    const Point_3& b = points[triangles[t][1]];
    const Point_3& c = points[triangles[t][2]];
    Vector_3 n = CGAL::cross_product(b - a, c - a);
    double l = std::sqrt(n.squared_length());
    return l > 0 ? n / l : n;
  }

  /// The surfaces of one volume as a sorted list, for membership tests and compact per-volume
  /// arrays (`local()`), without allocating an array over all surfaces of the model.
  class Volume_view
  {
  public:
    Volume_view(const Faceted_brep& b, Index v) : brep_(&b)
    {
      for(const Volume_surface& vs : b.volumes[v].surfaces) surfaces_.push_back(vs.surface);
      std::sort(surfaces_.begin(), surfaces_.end());
    }
    std::size_t size() const { return surfaces_.size(); }
    /// position of surface `s` in the sorted list, or invalid_index when `s` is not in the volume
    Index local(Index s) const
    {
      auto it = std::lower_bound(surfaces_.begin(), surfaces_.end(), s);
      return (it != surfaces_.end() && *it == s) ? Index(it - surfaces_.begin()) : invalid_index;
    }
    bool contains(Index s) const { return local(s) != invalid_index; }
    /// the other surface of the volume along curve `c`, seen from `s` (invalid_index if none)
    Index other_surface(Index c, Index s) const
    {
      for(Index t : brep_->curves[c].surfaces)
        if(t != s && contains(t)) return t;
      return invalid_index;
    }

  private:
    const Faceted_brep* brep_;
    std::vector<Index> surfaces_;
  };

private:
  template <class Range>
  static Index find_id(const Range& r, int id)
  {
    for(Index i = 0; i < r.size(); ++i)
      if(r[i].id == id) return i;
    return invalid_index;
  }
};

} // namespace Sweep
} // namespace CGAL

#endif
