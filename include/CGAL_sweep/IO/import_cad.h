// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_IO_IMPORT_CAD_H
#define CGAL_SWEEP_IO_IMPORT_CAD_H

/// \file IO/import_cad.h
/// STEP / BREP / IGES / gmsh `.geo` input through gmsh's C++ API (optional: link
/// `CGAL_sweep::gmsh`, which defines `CGAL_SWEEP_USE_GMSH`). The model is imported with
/// OpenCASCADE, its volumes are fragmented so that touching volumes share surfaces, the surfaces
/// are meshed with sizes chosen from the model's geometry, every surface's triangulation is
/// checked, and the same Triangle_soup as for MSH files is filled from the API.

#include <CGAL_sweep/Error.h>
#include <CGAL_sweep/Triangle_soup.h>
#include <CGAL_sweep/build_faceted_brep.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <vector>

#ifdef CGAL_SWEEP_USE_GMSH
#include <gmsh.h>
#include <unordered_map>
#endif

namespace CGAL {
namespace Sweep {

/// Options of import_cad(). The default sizes come from the model: a maximum size of 5 % of its
/// bounding-box diagonal, each curve and surface refined to `curvature_segments` segments per full
/// turn of its largest curvature (computed from the geometry through gmsh's API, not with
/// gmsh's Mesh.MeshSizeFromCurvature), and each surface to at least two elements across.
struct Cad_import_options
{
  double mesh_size = 0;           ///< largest mesh size; 0: 5 % of the model's bounding-box diagonal
  int curvature_segments = 12;    ///< segments per full circle of curvature; 0: no curvature refinement
  double mesh_size_factor = 1.0;  ///< scales every size (gmsh's Mesh.MeshSizeFactor, -clscale)
  int max_tries = 4;              ///< meshings at other sizes when a surface's triangulation is defective
  bool fragment = true;           ///< fragment the volumes so that touching ones share surfaces
  bool verbose = false;           ///< let gmsh print its messages
};

/// What import_cad() did, so that a run can be repeated (sweep_detect --json writes it as "mesh").
struct Cad_import_report
{
  double diagonal = 0;            ///< the model's bounding-box diagonal
  double mesh_size = 0;           ///< the largest mesh size of the meshing kept
  double min_size = 0;            ///< the smallest size the curvature asked for in that meshing
  int curvature_segments = 0;
  int tries = 0;                  ///< number of meshings
  std::vector<std::string> log;   ///< one line per meshing: its sizes and its defective surfaces
};

/// True when this build can read CAD files (gmsh's API is linked).
inline bool cad_import_available()
{
#ifdef CGAL_SWEEP_USE_GMSH
  return true;
#else
  return false;
#endif
}

#ifdef CGAL_SWEEP_USE_GMSH
namespace internal {
struct Gmsh_session
{
  Gmsh_session(bool verbose)
  {
    gmsh::initialize();
    gmsh::option::setNumber("General.Terminal", verbose ? 1 : 0);
  }
  ~Gmsh_session()
  {
    gmsh::model::mesh::removeSizeCallback();
    gmsh::finalize();
  }
};

// Largest curvature of entity (dim, tag) at the parameters `t` (pairs u, v on surfaces); 0 when gmsh
// cannot evaluate it (discrete or built-in-kernel entities).
inline double max_curvature(int dim, int tag, const std::vector<double>& t)
{
  if(t.empty()) return 0;
  std::vector<double> k;
  try {
    gmsh::model::getCurvature(dim, tag, t, k);
  } catch(...) {
    return 0;
  }
  double m = 0;
  for(double x : k)
    if(std::isfinite(x)) m = (std::max)(m, std::abs(x));
  return m;
}

// Mesh sizes per curve and per surface from the geometry: 2 pi / (N kappa_max) for curvature
// kappa_max (N segments per full circle), evaluated on the curve's whole parameter range and at
// the interior nodes of a first meshing (which lie inside the trimmed face); a surface also gets at
// most half its bounding-box diagonal, and its boundary curves' sizes when it has too few nodes.
struct Cad_sizes
{
  std::map<std::pair<int, int>, double> size;  // (dim, tag) -> size
  double min_size = 0;
};

inline Cad_sizes curvature_sizes(double hmax, int segments)
{
  Cad_sizes r;
  r.min_size = hmax;
  const double two_pi = 2 * 3.14159265358979323846;
  auto from_curvature = [&](double k) { return (segments > 0 && k > 0) ? two_pi / (double(segments) * k) : hmax; };
  std::vector<std::pair<int, int>> curves, surfaces;
  gmsh::model::getEntities(curves, 1);
  gmsh::model::getEntities(surfaces, 2);
  for(const auto& c : curves) {
    std::vector<double> lo, hi, t;
    try {
      gmsh::model::getParametrizationBounds(1, c.second, lo, hi);
    } catch(...) {
    }
    if(lo.size() == 1 && hi.size() == 1)
      for(int i = 0; i <= 32; ++i) t.push_back(lo[0] + (hi[0] - lo[0]) * i / 32.0);
    std::vector<std::size_t> nt;
    std::vector<double> xyz, p;
    gmsh::model::mesh::getNodes(nt, xyz, p, 1, c.second, false, true);
    t.insert(t.end(), p.begin(), p.end());
    double h = (std::min)(hmax, from_curvature(max_curvature(1, c.second, t)));
    r.size[{1, c.second}] = h;
    r.min_size = (std::min)(r.min_size, h);
  }
  for(const auto& s : surfaces) {
    std::vector<std::size_t> nt;
    std::vector<double> xyz, uv;
    gmsh::model::mesh::getNodes(nt, xyz, uv, 2, s.second, false, true);
    double h = (std::min)(hmax, from_curvature(max_curvature(2, s.second, uv)));
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(2, s.second, x0, y0, z0, x1, y1, z1);
    double d = std::sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0) + (z1 - z0) * (z1 - z0));
    if(d > 0) h = (std::min)(h, d / 2);
    if(nt.size() < 3) {
      std::vector<std::pair<int, int>> b;
      gmsh::model::getBoundary({s}, b, false, false, false);
      for(const auto& c : b) {
        auto it = r.size.find({1, std::abs(c.second)});
        if(it != r.size.end()) h = (std::min)(h, it->second);
      }
    }
    r.size[{2, s.second}] = h;
    r.min_size = (std::min)(r.min_size, h);
  }
  return r;
}

// Meshes the surfaces with the largest size `hmax` and the entity sizes `sizes` (both scaled).
inline void mesh_surfaces(double hmax, const Cad_sizes* sizes, double scale)
{
  gmsh::model::mesh::clear();
  gmsh::option::setNumber("Mesh.MeshSizeMax", hmax * scale);
  gmsh::option::setNumber("Mesh.MeshSizeMin", 0);
  gmsh::model::mesh::removeSizeCallback();
  if(sizes) {
    const Cad_sizes s = *sizes;
    gmsh::model::mesh::setSizeCallback([s, hmax, scale](int dim, int tag, double, double, double) {
      auto it = s.size.find({dim, tag});
      return scale * (it == s.size.end() ? hmax : it->second);
    });
  }
  gmsh::model::mesh::generate(2);
}

// The triangle soup of gmsh's current mesh, with gmsh's entity tags as ids.
inline Triangle_soup soup_from_gmsh(const std::string& filename)
{
  Triangle_soup soup;
  soup.source_name = filename;
  std::vector<std::size_t> tags;
  std::vector<double> coord, param;
  gmsh::model::mesh::getNodes(tags, coord, param, -1, -1, true, false);
  std::unordered_map<std::size_t, Node_index> index;
  for(std::size_t i = 0; i < tags.size(); ++i) {
    if(index.count(tags[i])) continue;
    index[tags[i]] = Node_index(soup.points.size());
    soup.points.emplace_back(coord[3 * i], coord[3 * i + 1], coord[3 * i + 2]);
    soup.node_tag.push_back(long(tags[i]));
  }
  soup.node_vertex_id.assign(soup.points.size(), 0);
  std::vector<std::pair<int, int>> ents;
  gmsh::model::getEntities(ents, 0);
  for(const auto& e : ents) {
    std::vector<std::size_t> nt;
    std::vector<double> c, p;
    gmsh::model::mesh::getNodes(nt, c, p, 0, e.second, false, false);
    for(std::size_t t : nt) soup.node_vertex_id[index.at(t)] = e.second;
  }
  auto elements = [&](int dim) {
    std::vector<std::pair<int, int>> es;
    gmsh::model::getEntities(es, dim);
    for(const auto& e : es) {
      std::vector<int> types;
      std::vector<std::vector<std::size_t>> etags, enodes;
      gmsh::model::mesh::getElements(types, etags, enodes, dim, e.second);
      for(std::size_t k = 0; k < types.size(); ++k) {
        std::string name;
        int d, order, nn, npr;
        std::vector<double> lc;
        gmsh::model::mesh::getElementProperties(types[k], name, d, order, nn, lc, npr);
        for(std::size_t j = 0; j < etags[k].size(); ++j) {
          const std::size_t* n = &enodes[k][j * std::size_t(nn)];
          if(dim == 1) soup.curve_edges.push_back({{index.at(n[0]), index.at(n[1])}, e.second});
          else if(npr == 3)
            soup.add_triangle(index.at(n[0]), index.at(n[1]), index.at(n[2]), e.second, long(etags[k][j]));
          else if(npr == 4)
            soup.add_quadrangle(index.at(n[0]), index.at(n[1]), index.at(n[2]), index.at(n[3]), e.second,
                                long(etags[k][j]));
        }
      }
    }
  };
  elements(1);
  elements(2);
  std::vector<std::pair<int, int>> vols;
  gmsh::model::getEntities(vols, 3);
  for(const auto& v : vols) {
    std::vector<std::pair<int, int>> bnd;
    gmsh::model::getBoundary({v}, bnd, false, false, false);
    std::vector<int> surfs;
    for(const auto& b : bnd) surfs.push_back(std::abs(b.second));
    soup.volumes.emplace_back(v.second, surfs);
  }
  return soup;
}

// Ids of the surfaces whose triangulation is defective, or whose loops do not use the curves gmsh
// bounds them with (seams aside).
inline std::vector<int> bad_surfaces(Triangle_soup soup)
{
  std::vector<int> bad;
  std::set<int> meshed;
  for(const auto& ce : soup.curve_edges) meshed.insert(ce.second);
  Faceted_brep b;
  try {
    b = build_faceted_brep(soup);
  } catch(const Input_error&) {
    return {0};
  }
  for(const Faceted_brep::Surface& s : b.surfaces) {
    if(s.defective) {
      bad.push_back(s.id);
      continue;
    }
    std::vector<std::pair<int, int>> bnd;
    gmsh::model::getBoundary({{2, s.id}}, bnd, false, false, false);
    std::map<int, int> expected, found;
    for(const auto& c : bnd)
      if(meshed.count(std::abs(c.second))) ++expected[std::abs(c.second)];  // degenerate curves (poles) have no edges
    for(const auto& l : s.loops)
      for(const auto& u : l.uses) ++found[b.curves[u.curve].id];
    for(auto it = expected.begin(); it != expected.end();)
      it = (it->second > 1) ? expected.erase(it) : std::next(it);  // a seam: interior to the surface
    for(const auto& e : expected)
      if(!found.count(e.first)) {
        bad.push_back(s.id);
        break;
      }
  }
  for(const Faceted_brep::Volume& v : b.volumes)
    for(Index d : v.defects)
      if(b.defects[d].surface == invalid_index) bad.push_back(-v.id);  // a volume defect: not closed
  return bad;
}
} // namespace internal
#endif

/// Imports a CAD file and returns its triangle soup, with gmsh's entity tags as ids.
/// \throws Input_error when the file cannot be imported or the build has no gmsh API.
inline Triangle_soup import_cad_triangle_soup(const std::string& filename, const Cad_import_options& opt = {},
                                             Cad_import_report* report = nullptr)
{
#ifndef CGAL_SWEEP_USE_GMSH
  (void)opt;
  (void)report;
  throw Input_error("this build of CGAL_sweep cannot read CAD files (configure with "
                    "-DCGAL_SWEEP_WITH_GMSH=ON and libgmsh-dev installed)", filename);
#else
  internal::Gmsh_session session(opt.verbose);
  Cad_import_report rep;
  Triangle_soup best;
  try {
    gmsh::open(filename);
    std::vector<std::pair<int, int>> vols;
    gmsh::model::getEntities(vols, 3);
    if(opt.fragment && vols.size() > 1) {
      // only the OpenCASCADE kernel can fragment; .geo files with the built-in kernel stay as they are
      try {
        std::vector<std::pair<int, int>> objects, tools, out;
        std::vector<std::vector<std::pair<int, int>>> map;
        gmsh::model::occ::getEntities(objects, 3);
        if(objects.size() > 1) {
          gmsh::model::occ::fragment(objects, tools, out, map);  // out must not alias objects
          gmsh::model::occ::synchronize();
        }
      } catch(...) {
        // a model from the built-in kernel has no OpenCASCADE entities to fragment: keep it as it is
      }
    }
    double x0, y0, z0, x1, y1, z1;
    gmsh::model::getBoundingBox(-1, -1, x0, y0, z0, x1, y1, z1);
    rep.diagonal = std::sqrt((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0) + (z1 - z0) * (z1 - z0));
    if(!(rep.diagonal > 0) || !std::isfinite(rep.diagonal)) rep.diagonal = 1;
    const double hmax = opt.mesh_size > 0 ? opt.mesh_size : 0.05 * rep.diagonal;
    rep.curvature_segments = opt.curvature_segments;
    gmsh::option::setNumber("Mesh.MeshSizeFactor", opt.mesh_size_factor);
    gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
    // a first meshing at the largest size places nodes inside the trimmed faces for the curvature
    internal::mesh_surfaces(hmax, nullptr, 1.0);
    internal::Cad_sizes sizes;
    if(opt.curvature_segments > 0) sizes = internal::curvature_sizes(hmax, opt.curvature_segments);
    else sizes.min_size = hmax;
    // Meshings at other sizes when a surface is defective (gmsh folds some small faces at one size
    // and not at another): finer first, then coarser; the meshing with the fewest bad surfaces is kept.
    const double scales[] = {1.0, 0.7, 1.4, 0.5, 0.35, 2.0};
    const int tries = (std::max)(1, (std::min)(opt.max_tries, 6));
    std::size_t best_bad = std::numeric_limits<std::size_t>::max();
    for(int i = 0; i < tries; ++i) {
      const double sc = scales[i];
      if(i > 0) internal::mesh_surfaces(hmax, &sizes, sc);
      else if(opt.curvature_segments > 0) internal::mesh_surfaces(hmax, &sizes, sc);
      Triangle_soup soup = internal::soup_from_gmsh(filename);
      std::vector<int> bad = soup.triangles.empty() ? std::vector<int>{0} : internal::bad_surfaces(soup);
      std::string line = "meshing " + std::to_string(i + 1) + ": largest size " + std::to_string(hmax * sc * opt.mesh_size_factor) +
                         ", smallest curvature size " + std::to_string(sizes.min_size * sc * opt.mesh_size_factor) + ", " +
                         std::to_string(soup.triangles.size()) + " triangles, ";
      if(bad.empty()) line += "every surface valid";
      else {
        line += std::to_string(bad.size()) + " defective surface(s) or volume(s) (";
        for(std::size_t k = 0; k < bad.size(); ++k)
          line += (k ? ", " : "") + (bad[k] < 0 ? "volume " + std::to_string(-bad[k]) : "surface " + std::to_string(bad[k]));
        line += ")";
      }
      rep.log.push_back(line);
      rep.tries = i + 1;
      if(bad.size() < best_bad) {
        best_bad = bad.size();
        best = std::move(soup);
        rep.mesh_size = hmax * sc * opt.mesh_size_factor;
        rep.min_size = sizes.min_size * sc * opt.mesh_size_factor;
      }
      if(bad.empty()) break;
    }
  } catch(const std::exception& e) {
    throw Input_error(std::string("gmsh could not import and mesh the model: ") + e.what(), filename);
  } catch(...) {
    throw Input_error("gmsh could not import and mesh the model", filename);
  }
  if(best.triangles.empty()) throw Input_error("the model has no surfaces to mesh", filename);
  if(report) *report = rep;
  return best;
#endif
}

/// Imports a CAD file (STEP, BREP, IGES, .geo) and builds its faceted B-rep.
/// When a surface's triangulation is defective the model is meshed again at other sizes (up to
/// `opt.max_tries` meshings, each logged in `report`); what remains defective after that is a
/// local defect of the B-rep (Faceted_brep::defects).
inline Faceted_brep import_cad(const std::string& filename, const Cad_import_options& opt = {},
                               Cad_import_report* report = nullptr)
{
  Triangle_soup soup = import_cad_triangle_soup(filename, opt, report);
  return build_faceted_brep(soup);
}

} // namespace Sweep
} // namespace CGAL

#endif
