// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_IO_WRITE_JSON_H
#define CGAL_SWEEP_IO_WRITE_JSON_H

/// \file IO/write_json.h
/// Writes detection results as the JSON documented in the README:
/// `{"volumes":[...],"surfaces":[...],"curves":[...]}`.

#include <CGAL_sweep/IO/import_cad.h>
#include <CGAL_sweep/IO/internal/json.h>
#include <CGAL_sweep/detect_assembly.h>
#include <CGAL_sweep/verify_sweep.h>

#include <cstdio>
#include <map>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep {
namespace internal {

inline std::string json_adjusted_types(const std::vector<Adjusted_type>& v)
{
  std::string s = "[";
  for(std::size_t i = 0; i < v.size(); ++i) {
    const Adjusted_type& a = v[i];
    s += i ? "," : "";
    if(a.curve != 0) s += "{\"curve\":" + std::to_string(a.curve);
    else s += "{\"surface\":" + std::to_string(a.surface) + ",\"vertex\":" + std::to_string(a.vertex);
    s += ",\"angle\":" + json_angle(a.angle) + ",\"from\":\"" + to_string(a.from) + "\",\"to\":\"" + to_string(a.to) + "\"}";
  }
  return s + "]";
}

// The JSON volume entry: to_json(Sweep_scheme); for a forged sweep also "adjusted_types"; for a
// volume whose forged sweep was not accepted, "suggestion": the forged sweep with its adjusted types.
inline std::string json_volume(const Volume_detection& d)
{
  std::string s = to_json(d.sweep);
  if(d.sweep.forged) {
    s.pop_back();
    s += ",\"adjusted_types\":" + json_adjusted_types(d.adjusted_types) + "}";
  } else if(d.suggestion.has_sweep()) {
    std::string g = to_json(d.suggestion);
    g.pop_back();
    s.pop_back();
    s += ",\"suggestion\":" + g + ",\"adjusted_types\":" + json_adjusted_types(d.adjusted_types) + "}}";
  }
  return s;
}

} // namespace internal

/// Writes the whole detection result of `brep`. A volume entry is to_json(Sweep_scheme); a sweep
/// forged by sweep verification has `"forged":true` and `"adjusted_types":[{"curve":C,"angle":A,
/// "from":T,"to":T} or {"surface":S,"vertex":V,...}]`; a not_sweepable volume whose forged sweep
/// failed check_forged_sweep() has `"suggestion":{...the forged sweep...,"forged":true,
/// "adjusted_types":[...]}`. With `grouping`, also
/// `"groups":[{"order":[3,2,1]},...]` (meshing order of each independent group) and
/// `"warnings":["..."]`, and the volumes' sources and targets are the aligned ones. The defects
/// and repairs of the triangulation (`brep.defects`) are always in `warnings`. Surfaces and curves are listed by increasing id;
/// `vertex_types` lists each vertex occurrence of the surface's loops in loop order; a curve's
/// `types` lists, per volume, the type and the min and max interior dihedral angle in degrees.
inline void write_json(std::ostream& os, const Faceted_brep& brep, const Detection_result& r,
                       const Sweep_grouping* grouping = nullptr, const std::vector<std::string>* warnings = nullptr)
{
  using namespace internal;
  os << "{\"volumes\":[";
  for(std::size_t i = 0; i < r.volumes.size(); ++i) os << (i ? ",\n  " : "\n  ") << json_volume(r.volumes[i]);
  os << "],\n \"surfaces\":[";
  std::vector<Index> order(brep.surfaces.size());
  for(Index s = 0; s < order.size(); ++s) order[s] = s;
  std::sort(order.begin(), order.end(), [&](Index a, Index b) { return brep.surfaces[a].id < brep.surfaces[b].id; });
  bool first = true;
  for(Index s : order) {
    const Surface_classification& sc = r.surfaces[s];
    os << (first ? "\n  " : ",\n  ") << "{\"id\":" << brep.surfaces[s].id << ",\"scheme\":\"" << to_string(sc.scheme)
       << "\",\"vertex_types\":[";
    first = false;
    bool fv = true;
    for(const auto& loop : sc.vertex_types.loops)
      for(const auto& v : loop) {
        os << (fv ? "" : ",") << "[" << brep.vertices[v.vertex].id << ",\"" << to_string(v.type) << "\"]";
        fv = false;
      }
    os << "]}";
  }
  os << "],\n \"curves\":[";
  std::map<int, std::string> curves;
  for(const Volume_detection& vd : r.volumes)
    for(const Curve_classification& c : vd.curves) {
      std::string& e = curves[brep.curves[c.curve].id];
      e += (e.empty() ? "" : ",") + std::string("[") + std::to_string(brep.volumes[vd.volume].id) + ",\"" +
           to_string(c.type) + "\"," + json_angle(c.min_angle) + "," + json_angle(c.max_angle) + "]";
    }
  first = true;
  for(const auto& c : curves) {
    os << (first ? "\n  " : ",\n  ") << "{\"id\":" << c.first << ",\"types\":[" << c.second << "]}";
    first = false;
  }
  os << "]";
  if(grouping) {
    os << ",\n \"groups\":[";
    for(std::size_t i = 0; i < grouping->groups.size(); ++i)
      os << (i ? ",\n  " : "\n  ") << "{\"order\":" << json_ids(grouping->groups[i].order) << "}";
    os << "]";
  }
  if(warnings || !brep.defects.empty()) {
    // defects of the triangulation (and repairs) first, then the detection's warnings
    os << ",\n \"warnings\":[";
    std::size_t i = 0;
    for(const Faceted_brep::Defect& d : brep.defects) os << (i++ ? ",\n  " : "\n  ") << json_string(d.message);
    if(warnings)
      for(const std::string& w : *warnings) os << (i++ ? ",\n  " : "\n  ") << json_string(w);
    os << "]";
  }
  os << "}\n";
}

/// The JSON volume entry of a verification: the fields of to_json(const Sweep_scheme&) (id,
/// scheme, variety, sources, targets, linking, reason), then "verified", "used_integer_program",
/// "adjusted_vertex_types", "adjusted_curve_types", "fuzziness_change", "vertex_types"
/// ([surface, vertex, type, firmness, angle] per linking-surface occurrence), "curve_types"
/// ([curve, type, firmness, angle]), "surfaces" ([surface, role, scheme, firmness]) and, on
/// failure, "conflict" ({"surfaces":[..],"vertices":[..],"curves":[..]}).
inline std::string to_json(const Verification_result& r)
{
  using namespace internal;
  std::string s = to_json(r.sweep);
  s.pop_back();  // '}'
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3f", r.fuzziness_change);
  s += ",\"verified\":" + std::string(r.ok ? "true" : "false") +
       ",\"used_integer_program\":" + (r.used_integer_program ? "true" : "false") +
       ",\"adjusted_vertex_types\":" + std::to_string(r.adjusted_vertex_types) +
       ",\"adjusted_curve_types\":" + std::to_string(r.adjusted_curve_types) + ",\"fuzziness_change\":" + buf;
  s += ",\"vertex_types\":[";
  for(std::size_t i = 0; i < r.vertex_types.size(); ++i) {
    const auto& v = r.vertex_types[i];
    s += std::string(i ? "," : "") + "[" + std::to_string(v.surface) + "," + std::to_string(v.vertex) + ",\"" +
         to_string(v.type) + "\",\"" + to_string(v.firmness) + "\"," + json_angle(v.angle) + "]";
  }
  s += "],\"curve_types\":[";
  for(std::size_t i = 0; i < r.curve_types.size(); ++i) {
    const auto& c = r.curve_types[i];
    s += std::string(i ? "," : "") + "[" + std::to_string(c.curve) + ",\"" + to_string(c.type) + "\",\"" +
         to_string(c.firmness) + "\"," + json_angle(c.angle) + "]";
  }
  s += "],\"surfaces\":[";
  for(std::size_t i = 0; i < r.surfaces.size(); ++i) {
    const auto& x = r.surfaces[i];
    s += std::string(i ? "," : "") + "[" + std::to_string(x.surface) + ",\"" + to_string(x.role) + "\",\"" +
         to_string(x.scheme) + "\",\"" + to_string(x.firmness) + "\"]";
  }
  s += "]";
  if(!r.ok)
    s += ",\"conflict\":{\"surfaces\":" + json_ids(r.conflict_surfaces) + ",\"vertices\":" +
         json_ids(r.conflict_vertices) + ",\"curves\":" + json_ids(r.conflict_curves) + "}";
  return s + "}";
}

/// Writes the result of detect_assembly(): volumes (aligned), surfaces, curves, groups, warnings;
/// with `mesh` (CAD input), also `"mesh":{"diagonal":..,"mesh_size":..,"min_size":..,
/// "curvature_segments":..,"tries":..,"log":[..]}`, the sizes import_cad() used.
inline void write_json(std::ostream& os, const Faceted_brep& brep, const Assembly_detection& a,
                       const Cad_import_report* mesh = nullptr)
{
  if(!mesh) {
    write_json(os, brep, a.detection, &a.grouping, &a.warnings);
    return;
  }
  auto number = [](double x) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", x);
    return std::string(b);
  };
  std::ostringstream body;
  write_json(body, brep, a.detection, &a.grouping, &a.warnings);
  std::string s = body.str();
  s.erase(s.find_last_of('}'));  // reopen the object
  os << s << ",\n \"mesh\":{\"diagonal\":" << number(mesh->diagonal)
     << ",\"mesh_size\":" << number(mesh->mesh_size) << ",\"min_size\":" << number(mesh->min_size)
     << ",\"curvature_segments\":" << mesh->curvature_segments << ",\"tries\":" << mesh->tries << ",\"log\":[";
  for(std::size_t i = 0; i < mesh->log.size(); ++i) os << (i ? "," : "") << internal::json_string(mesh->log[i]);
  os << "]}}\n";
}

} // namespace Sweep
} // namespace CGAL

#endif
