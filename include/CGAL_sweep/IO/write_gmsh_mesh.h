// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_IO_WRITE_GMSH_MESH_H
#define CGAL_SWEEP_IO_WRITE_GMSH_MESH_H

/// \file IO/write_gmsh_mesh.h
/// Writes a Sweep_mesh as gmsh MSH 4.1 ASCII: `$Entities` from the faceted B-rep (points, curves
/// with their signed bounding points, surfaces with their signed bounding curves, volumes with
/// their signed surfaces), `$Nodes` in one block per entity the nodes lie on, `$Elements` with the
/// quadrilaterals (type 3) of each surface on the surface entity whose tag is the input surface id
/// and the hexahedra (type 5) of each volume on its volume entity. gmsh reads it back.

#include <CGAL_sweep/Error.h>
#include <CGAL_sweep/Faceted_brep.h>
#include <CGAL_sweep/Sweep_mesh.h>
#include <CGAL_sweep/IO/internal/text_writer.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <fstream>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep {

/// Writes `mesh` on the entities of `brep` to `os` (MSH 4.1 ASCII).
inline void write_gmsh_mesh(std::ostream& os, const Faceted_brep& brep, const Sweep_mesh& mesh)
{
  os.precision(17);
  os << "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n";
  typedef Faceted_brep::Point_3 P;
  auto bbox_of = [&](const std::vector<Node_index>& nodes) {
    std::array<double, 6> b = {{1e300, 1e300, 1e300, -1e300, -1e300, -1e300}};
    for(Node_index n : nodes)
      for(int k = 0; k < 3; ++k) {
        b[k] = (std::min)(b[k], brep.points[n][k]);
        b[k + 3] = (std::max)(b[k + 3], brep.points[n][k]);
      }
    return b;
  };
  auto write_box = [&](const std::array<double, 6>& b) {
    for(int k = 0; k < 6; ++k) os << (b[k] > 1e299 || b[k] < -1e299 ? 0.0 : b[k]) << " ";
  };
  std::vector<std::array<double, 6>> sbox(brep.surfaces.size());
  os << "$Entities\n"
     << brep.vertices.size() << " " << brep.curves.size() << " " << brep.surfaces.size() << " " << brep.volumes.size() << "\n";
  for(const auto& v : brep.vertices) {
    const P& p = brep.points[v.node];
    os << v.id << " " << p.x() << " " << p.y() << " " << p.z() << " 0\n";
  }
  for(const auto& c : brep.curves) {
    os << c.id << " ";
    write_box(bbox_of(c.nodes));
    os << "0 2 " << brep.vertices[c.source_vertex].id << " " << -brep.vertices[c.target_vertex].id << "\n";
  }
  for(std::size_t s = 0; s < brep.surfaces.size(); ++s) {
    const auto& S = brep.surfaces[s];
    std::vector<Node_index> nodes;
    for(Index t : S.triangles)
      for(Node_index n : brep.triangles[t]) nodes.push_back(n);
    sbox[s] = bbox_of(nodes);
    std::vector<int> bc;
    for(const auto& L : S.loops)
      for(const auto& u : L.uses) bc.push_back(u.reversed ? -brep.curves[u.curve].id : brep.curves[u.curve].id);
    os << S.id << " ";
    write_box(sbox[s]);
    os << "0 " << bc.size();
    for(int c : bc) os << " " << c;
    os << "\n";
  }
  for(const auto& V : brep.volumes) {
    std::array<double, 6> b = {{1e300, 1e300, 1e300, -1e300, -1e300, -1e300}};
    for(const auto& vs : V.surfaces)
      for(int k = 0; k < 3; ++k) {
        b[k] = (std::min)(b[k], sbox[vs.surface][k]);
        b[k + 3] = (std::max)(b[k + 3], sbox[vs.surface][k + 3]);
      }
    os << V.id << " ";
    write_box(b);
    os << "0 " << V.surfaces.size();
    for(const auto& vs : V.surfaces) os << " " << vs.orientation * brep.surfaces[vs.surface].id;
    os << "\n";
  }
  os << "$EndEntities\n";
  // Nodes by entity, in order of (dimension, id): a counting sort of the node indices by block.
  // Nodes and elements go through a buffered writer (std::to_chars): ostream formatting of
  // millions of numbers costs seconds.
  std::map<std::pair<int, int>, std::size_t> block_of;
  for(const Mesh_node_owner& o : mesh.node_owners) block_of.emplace(std::make_pair(o.dimension, o.id), 0);
  std::size_t nb = 0;
  for(auto& b : block_of) b.second = nb++;
  std::vector<std::size_t> start(nb + 1, 0);
  std::vector<std::uint32_t> node_block(mesh.nodes.size());
  {
    auto hint = block_of.begin();
    for(Mesh_node_index n = 0; n < mesh.nodes.size(); ++n) {
      const auto key = std::make_pair(mesh.node_owners[n].dimension, mesh.node_owners[n].id);
      if(hint == block_of.end() || hint->first != key) hint = block_of.find(key);
      node_block[n] = std::uint32_t(hint->second);
      ++start[hint->second + 1];
    }
  }
  for(std::size_t b = 0; b < nb; ++b) start[b + 1] += start[b];
  std::vector<Mesh_node_index> order(mesh.nodes.size());
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for(Mesh_node_index n = 0; n < mesh.nodes.size(); ++n) order[fill[node_block[n]]++] = n;
  }
  std::vector<std::uint32_t>().swap(node_block);
  os.flush();
  internal::Text_writer w(os);
  w << "$Nodes\n" << nb << ' ' << mesh.nodes.size() << ' ' << (mesh.nodes.empty() ? 0 : 1) << ' ' << mesh.nodes.size() << '\n';
  for(const auto& b : block_of) {
    const std::size_t b0 = start[b.second], b1 = start[b.second + 1];
    w << b.first.first << ' ' << b.first.second << " 0 " << (b1 - b0) << '\n';
    for(std::size_t i = b0; i < b1; ++i) w << order[i] + 1 << '\n';
    for(std::size_t i = b0; i < b1; ++i) {
      const auto& p = mesh.nodes[order[i]];
      w << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
    }
  }
  w << "$EndNodes\n";
  std::size_t nblocks = 0, nelem = 0;
  for(const auto& s : mesh.surfaces)
    if(!s.quads.empty()) { ++nblocks; nelem += s.quads.size(); }
  for(const auto& v : mesh.volumes)
    if(!v.hexahedra.empty()) { ++nblocks; nelem += v.hexahedra.size(); }
  w << "$Elements\n" << nblocks << ' ' << nelem << ' ' << (nelem ? 1 : 0) << ' ' << nelem << '\n';
  std::size_t tag = 0;
  for(const auto& s : mesh.surfaces) {
    if(s.quads.empty()) continue;
    w << "2 " << s.id << " 3 " << s.quads.size() << '\n';
    for(const auto& q : s.quads) w << ++tag << ' ' << q[0] + 1 << ' ' << q[1] + 1 << ' ' << q[2] + 1 << ' ' << q[3] + 1 << '\n';
  }
  for(const auto& v : mesh.volumes) {
    if(v.hexahedra.empty()) continue;
    w << "3 " << v.id << " 5 " << v.hexahedra.size() << '\n';
    for(const auto& h : v.hexahedra) {
      w << ++tag;
      for(Mesh_node_index n : h) w << ' ' << n + 1;
      w << '\n';
    }
  }
  w.flush();
  os << "$EndElements\n";
}

/// Same, to a file. \throws Input_error when the file cannot be written.
inline void write_gmsh_mesh(const std::string& filename, const Faceted_brep& brep, const Sweep_mesh& mesh)
{
  std::ofstream os(filename);
  if(!os) throw Input_error("cannot open the file for writing", filename);
  write_gmsh_mesh(os, brep, mesh);
  if(!os) throw Input_error("write error", filename);
}

} // namespace Sweep
} // namespace CGAL

#endif
