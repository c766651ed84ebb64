// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_IO_INTERNAL_JSON_H
#define CGAL_SWEEP_IO_INTERNAL_JSON_H

// JSON pieces shared by IO/write_json.h and verify_sweep.h: string escaping, id lists, angles,
// and the JSON entry of one volume's sweep.

#include <CGAL_sweep/detect_sweep.h>

#include <cstdio>
#include <string>
#include <vector>

namespace CGAL {
namespace Sweep {

namespace internal {

inline std::string json_string(const std::string& s)
{
  std::string r = "\"";
  for(char c : s) {
    if(c == '"' || c == '\\') { r += '\\'; r += c; }
    else if(c == '\n') r += "\\n";
    else if(static_cast<unsigned char>(c) < 0x20) {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\u%04x", c);
      r += buf;
    } else r += c;
  }
  return r + "\"";
}

inline std::string json_ids(const std::vector<int>& v)
{
  std::string r = "[";
  for(std::size_t i = 0; i < v.size(); ++i) r += (i ? "," : "") + std::to_string(v[i]);
  return r + "]";
}

inline std::string json_angle(double a)
{
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", a);
  return buf;
}

} // namespace internal

/// JSON of one volume's sweep: `{"id":..,"scheme":..,"variety":..,"sources":[..],"targets":[..],
/// "linking":[..],"reason":".."}`, with `"forged":true` last for a sweep that exists only with
/// adjusted types (Sweep_scheme::forged).
inline std::string to_json(const Sweep_scheme& s)
{
  using namespace internal;
  return "{\"id\":" + std::to_string(s.volume) + ",\"scheme\":\"" + to_string(s.scheme) + "\",\"variety\":\"" +
         to_string(s.variety) + "\",\"sources\":" + json_ids(s.sources) + ",\"targets\":" + json_ids(s.targets) +
         ",\"linking\":" + json_ids(s.linking) + ",\"reason\":" + json_string(s.reason) +
         (s.forged ? ",\"forged\":true}" : "}");
}

} // namespace Sweep
} // namespace CGAL

#endif
