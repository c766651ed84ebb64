// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_IO_READ_MODEL_H
#define CGAL_SWEEP_IO_READ_MODEL_H

/// \file IO/read_model.h
/// Reads a model by its file extension: `.msh` (gmsh MSH 4.1) directly; `.step`, `.stp`,
/// `.brep`, `.igs`, `.iges`, `.geo` through gmsh's API when the build has it.

#include <CGAL_sweep/IO/import_cad.h>
#include <CGAL_sweep/IO/read_gmsh.h>

#include <algorithm>
#include <cctype>
#include <iterator>
#include <string>

namespace CGAL {
namespace Sweep {

inline std::string file_extension(const std::string& filename)
{
  std::size_t dot = filename.find_last_of('.');
  std::size_t slash = filename.find_last_of("/\\");
  if(dot == std::string::npos || (slash != std::string::npos && dot < slash)) return "";
  std::string e = filename.substr(dot);
  std::transform(e.begin(), e.end(), e.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return e;
}

/// True when `filename` has the extension of a CAD file read through gmsh's API (.step, .stp,
/// .brep, .igs, .iges, .geo).
inline bool is_cad_file(const std::string& filename)
{
  static const char* const cad[] = {".step", ".stp", ".brep", ".igs", ".iges", ".geo"};
  const std::string e = file_extension(filename);
  return std::find(std::begin(cad), std::end(cad), e) != std::end(cad);
}

/// Reads `filename` into a faceted B-rep, choosing the reader by extension; `report` (CAD files
/// only) receives the mesh sizes used.
/// \throws Input_error for an unknown extension or a file the reader rejects.
inline Faceted_brep read_model(const std::string& filename, const Cad_import_options& opt = {},
                               Cad_import_report* report = nullptr)
{
  const std::string e = file_extension(filename);
  if(e == ".msh") return read_gmsh(filename);
  if(is_cad_file(filename)) return import_cad(filename, opt, report);
  throw Input_error("unknown file extension '" + e + "' (expected .msh, .step, .stp, .brep, .igs, .iges or .geo)",
                    filename);
}

} // namespace Sweep
} // namespace CGAL

#endif
