// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_IO_WRITE_VTU_H
#define CGAL_SWEEP_IO_WRITE_VTU_H

/// \file IO/write_vtu.h
/// Writes a Sweep_mesh as a VTK unstructured grid (`.vtu`, ASCII) for ParaView: quadrilaterals
/// (VTK type 9) and hexahedra (VTK type 12) with two cell arrays, `entity` (the surface or volume
/// id) and `scaled_jacobian` (Verdict's scaled Jacobian: of a quad against its own mean normal, of
/// a hexahedron over its eight corners), and `dimension` (2 or 3).

#include <CGAL_sweep/Error.h>
#include <CGAL_sweep/Sweep_mesh.h>
#include <CGAL_sweep/IO/internal/text_writer.h>
#include <CGAL_sweep/mesh_quality.h>

#include <fstream>
#include <ostream>
#include <string>

namespace CGAL {
namespace Sweep {

inline void write_vtu(std::ostream& os, const Sweep_mesh& mesh)
{
  // Buffered writer (std::to_chars): ostream formatting of millions of numbers costs seconds.
  internal::Text_writer w(os);
  std::size_t nc = mesh.number_of_quads() + mesh.number_of_hexahedra();
  w << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "<UnstructuredGrid>\n<Piece NumberOfPoints=\"" << mesh.nodes.size() << "\" NumberOfCells=\"" << nc << "\">\n"
    << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
  for(const auto& p : mesh.nodes) w << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  w << "</DataArray>\n</Points>\n<Cells>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for(const auto& s : mesh.surfaces)
    for(const auto& q : s.quads) w << q[0] << ' ' << q[1] << ' ' << q[2] << ' ' << q[3] << '\n';
  for(const auto& v : mesh.volumes)
    for(const auto& h : v.hexahedra)
      for(int k = 0; k < 8; ++k) w << h[std::size_t(k)] << (k < 7 ? ' ' : '\n');
  w << "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  std::size_t off = 0;
  for(const auto& s : mesh.surfaces)
    for(std::size_t i = 0; i < s.quads.size(); ++i) w << (off += 4) << '\n';
  for(const auto& v : mesh.volumes)
    for(std::size_t i = 0; i < v.hexahedra.size(); ++i) w << (off += 8) << '\n';
  w << "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for(const auto& s : mesh.surfaces)
    for(std::size_t i = 0; i < s.quads.size(); ++i) w << "9\n";
  for(const auto& v : mesh.volumes)
    for(std::size_t i = 0; i < v.hexahedra.size(); ++i) w << "12\n";
  w << "</DataArray>\n</Cells>\n<CellData Scalars=\"scaled_jacobian\">\n"
    << "<DataArray type=\"Int32\" Name=\"entity\" format=\"ascii\">\n";
  for(const auto& s : mesh.surfaces)
    for(std::size_t i = 0; i < s.quads.size(); ++i) w << s.id << '\n';
  for(const auto& v : mesh.volumes)
    for(std::size_t i = 0; i < v.hexahedra.size(); ++i) w << v.id << '\n';
  w << "</DataArray>\n<DataArray type=\"Int32\" Name=\"dimension\" format=\"ascii\">\n";
  for(const auto& s : mesh.surfaces)
    for(std::size_t i = 0; i < s.quads.size(); ++i) w << "2\n";
  for(const auto& v : mesh.volumes)
    for(std::size_t i = 0; i < v.hexahedra.size(); ++i) w << "3\n";
  w << "</DataArray>\n<DataArray type=\"Float64\" Name=\"scaled_jacobian\" format=\"ascii\">\n";
  for(const auto& s : mesh.surfaces)
    for(const auto& q : s.quads) w << quad_scaled_jacobian(element_points(mesh, q)) << '\n';
  for(const auto& v : mesh.volumes)
    for(const auto& h : v.hexahedra) w << hex_scaled_jacobian(element_points(mesh, h)) << '\n';
  w << "</DataArray>\n</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
  w.flush();
}

/// Same, to a file. \throws Input_error when the file cannot be written.
inline void write_vtu(const std::string& filename, const Sweep_mesh& mesh)
{
  std::ofstream os(filename);
  if(!os) throw Input_error("cannot open the file for writing", filename);
  write_vtu(os, mesh);
  if(!os) throw Input_error("write error", filename);
}

} // namespace Sweep
} // namespace CGAL

#endif
