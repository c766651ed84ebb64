// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_IO_IMPORT_CAD_H
#define CGAL_SWEEP_IO_IMPORT_CAD_H

/// \file IO/import_cad.h
/// STEP / BREP / IGES / gmsh `.geo` input through gmsh's C++ API (optional: link
/// `CGAL_sweep::gmsh`, which defines `CGAL_SWEEP_USE_GMSH`). The model is imported with
/// OpenCASCADE, its volumes are fragmented so that touching volumes share surfaces, the surfaces
/// are meshed, and the same Triangle_soup as for MSH files is filled from the API.

#include <CGAL_sweep/Error.h>
#include <CGAL_sweep/internal/build_brep_from_soup.h>

#include <string>

#ifdef CGAL_SWEEP_USE_GMSH
#include <gmsh.h>
#include <unordered_map>
#endif

namespace CGAL {
namespace Sweep {

/// Options of import_cad().
struct Cad_import_options
{
  double mesh_size_factor = 1.0;  ///< gmsh's Mesh.MeshSizeFactor (-clscale)
  bool fragment = true;           ///< fragment the volumes so that touching ones share surfaces
  bool verbose = false;           ///< let gmsh print its messages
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
  ~Gmsh_session() { gmsh::finalize(); }
};
} // namespace internal
#endif

/// Imports a CAD file and returns its triangle soup, with gmsh's entity tags as ids.
/// \throws Input_error when the file cannot be imported or the build has no gmsh API.
inline Triangle_soup import_cad_triangle_soup(const std::string& filename, const Cad_import_options& opt = {})
{
#ifndef CGAL_SWEEP_USE_GMSH
  (void)opt;
  throw Input_error("this build of CGAL_sweep cannot read CAD files (configure with "
                    "-DCGAL_SWEEP_WITH_GMSH=ON and libgmsh-dev installed)", filename);
#else
  internal::Gmsh_session session(opt.verbose);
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
    gmsh::option::setNumber("Mesh.MeshSizeFactor", opt.mesh_size_factor);
    gmsh::model::mesh::generate(2);
  } catch(const std::exception& e) {
    throw Input_error(std::string("gmsh could not import and mesh the model: ") + e.what(), filename);
  } catch(...) {
    throw Input_error("gmsh could not import and mesh the model", filename);
  }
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
          else if(npr == 3) {
            soup.triangles.push_back({index.at(n[0]), index.at(n[1]), index.at(n[2])});
            soup.triangle_surface_id.push_back(e.second);
            soup.triangle_tag.push_back(long(etags[k][j]));
          } else if(npr == 4) {
            Node_index q[4] = {index.at(n[0]), index.at(n[1]), index.at(n[2]), index.at(n[3])};
            soup.triangles.push_back({q[0], q[1], q[2]});
            soup.triangles.push_back({q[0], q[2], q[3]});
            for(int r = 0; r < 2; ++r) {
              soup.triangle_surface_id.push_back(e.second);
              soup.triangle_tag.push_back(long(etags[k][j]));
            }
          }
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
  if(soup.triangles.empty()) throw Input_error("the model has no surfaces to mesh", filename);
  return soup;
#endif
}

/// Imports a CAD file (STEP, BREP, IGES, .geo) and builds its faceted B-rep.
inline Faceted_brep import_cad(const std::string& filename, const Cad_import_options& opt = {})
{
  Triangle_soup soup = import_cad_triangle_soup(filename, opt);
  return build_faceted_brep(soup);
}

} // namespace Sweep
} // namespace CGAL

#endif
