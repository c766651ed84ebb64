// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_IO_WRITE_JSON_H
#define CGAL_SWEEP_IO_WRITE_JSON_H

/// \file IO/write_json.h
/// Writes detection results as the JSON documented in the README:
/// `{"volumes":[...],"surfaces":[...],"curves":[...]}`.

#include <CGAL_sweep/IO/internal/json.h>
#include <CGAL_sweep/detect_assembly.h>

#include <cstdio>
#include <map>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep {
/// Writes the whole detection result of `brep`; with `assembly`, also
/// `"groups":[{"order":[3,2,1]},...]` (meshing order of each independent group) and
/// `"warnings":["..."]`, and the volumes' sources and targets are the aligned ones. Surfaces and curves are listed by increasing id;
/// `vertex_types` lists each vertex occurrence of the surface's loops in loop order; a curve's
/// `types` lists, per volume, the type and the min and max interior dihedral angle in degrees.
inline void write_json(std::ostream& os, const Faceted_brep& brep, const Detection_result& r,
                       const Sweep_grouping* grouping = nullptr, const std::vector<std::string>* warnings = nullptr)
{
  using namespace internal;
  os << "{\"volumes\":[";
  for(std::size_t i = 0; i < r.volumes.size(); ++i) os << (i ? ",\n  " : "\n  ") << to_json(r.volumes[i].sweep);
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
  if(warnings) {
    os << ",\n \"warnings\":[";
    for(std::size_t i = 0; i < warnings->size(); ++i) os << (i ? ",\n  " : "\n  ") << json_string((*warnings)[i]);
    os << "]";
  }
  os << "}\n";
}

/// Writes the result of detect_assembly(): volumes (aligned), surfaces, curves, groups, warnings.
inline void write_json(std::ostream& os, const Faceted_brep& brep, const Assembly_detection& a)
{
  write_json(os, brep, a.detection, &a.grouping, &a.warnings);
}

} // namespace Sweep
} // namespace CGAL

#endif
