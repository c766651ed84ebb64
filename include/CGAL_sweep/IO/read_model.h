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

/// Reads `filename` into a faceted B-rep, choosing the reader by extension.
/// \throws Input_error for an unknown extension or a file the reader rejects.
inline Faceted_brep read_model(const std::string& filename, const Cad_import_options& opt = {})
{
  const std::string e = file_extension(filename);
  if(e == ".msh") return read_gmsh(filename);
  if(e == ".step" || e == ".stp" || e == ".brep" || e == ".igs" || e == ".iges" || e == ".geo")
    return import_cad(filename, opt);
  throw Input_error("unknown file extension '" + e + "' (expected .msh, .step, .stp, .brep, .igs, .iges or .geo)",
                    filename);
}

} // namespace Sweep
} // namespace CGAL

#endif
