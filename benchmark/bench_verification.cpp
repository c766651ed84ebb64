// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
// Benchmark: Sweep Verification time (steps 1-5 of Shepherd et al. §2.2.1 with the
// pigeonhole loop, then the Table I check) and integer-program time (§6, GLPK; the pigeonhole loop
// switched off) against the number of vertex-surface incidences on the linking surfaces.
//
//   bench_verification [--quick]
//
// Generated volumes: a prism over a regular n-gon (radius 1, height 1) whose top is cut by a plane
// tilted 50 degrees, so that on many side faces one top corner lies near 140 degrees (Side by its
// angle) and verification must adjust it. Sources: the bottom; target: the tilted top; the n side
// faces link them: 4 n incidences (n = 25 ... 2500 gives 100 ... 10 000).
// Times are the median of 3 runs, in milliseconds; "classify" is the angle-based classification
// that both include (classify_surfaces + classify_curve_types), given for reference.

#include <CGAL_sweep/build_faceted_brep.h>
#include <CGAL_sweep/verify_sweep.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

namespace SW = CGAL::Sweep;

static SW::Faceted_brep tilted_prism(int n)
{
  SW::Triangle_soup soup;
  typedef SW::Faceted_brep::Point_3 P;
  const double t = std::tan(50.0 * CGAL_PI / 180.0);
  for(int k = 0; k < n; ++k) {
    double a = 2 * CGAL_PI * k / n;
    soup.points.push_back(P(std::cos(a), std::sin(a), 0));
  }
  for(int k = 0; k < n; ++k) {
    double a = 2 * CGAL_PI * k / n;
    soup.points.push_back(P(std::cos(a), std::sin(a), 2 + t * std::sin(a)));
  }
  const SW::Node_index cb = SW::Node_index(soup.points.size());
  soup.points.push_back(P(0, 0, 0));
  const SW::Node_index ct = SW::Node_index(soup.points.size());
  soup.points.push_back(P(0, 0, 2));
  auto tri = [&](SW::Node_index a, SW::Node_index b, SW::Node_index c, int id) {
    soup.triangles.push_back({a, b, c});
    soup.triangle_surface_id.push_back(id);
  };
  for(int k = 0; k < n; ++k) {
    SW::Node_index b0 = k, b1 = (k + 1) % n, t0 = n + k, t1 = n + (k + 1) % n;
    tri(cb, b1, b0, 1);  // bottom, facing -z
    tri(ct, t0, t1, 2);  // top
    tri(b0, b1, t1, 3 + k);
    tri(b0, t1, t0, 3 + k);
  }
  soup.source_name = "tilted prism " + std::to_string(n);
  return SW::build_faceted_brep(soup);
}

template <class F>
static double median_ms(F f, int runs)
{
  std::vector<double> t;
  for(int r = 0; r < runs; ++r) {
    auto a = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - a).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

int main(int argc, char** argv)
{
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const std::vector<int> sizes = quick ? std::vector<int>{25, 250} : std::vector<int>{25, 50, 125, 250, 500, 1250, 2500};
  std::printf("GLPK: %s\n", SW::internal::verification_ip_available ? "yes" : "no (integer program column empty)");
  std::printf("%11s %9s %9s %12s %14s %12s %9s\n", "incidences", "surfaces", "adjusted", "classify_ms",
              "verify_ms", "ip_ms", "ip_same");
  for(int n : sizes) {
    SW::Faceted_brep b = tilted_prism(n);
    std::vector<int> src = {1}, tgt = {2};
    SW::Verification_result r;
    double cl = median_ms([&] {
      auto sc = SW::classify_surfaces(b);
      auto cc = SW::classify_curve_types(b, 0);
      (void)sc; (void)cc;
    }, 3);
    double vt = median_ms([&] { r = SW::verify_sweep(b, 0, src, tgt); }, 3);
    std::size_t inc = r.vertex_types.size();
    double ipt = -1;
    bool same = false;
    if(SW::internal::verification_ip_available) {
      SW::Verification_settings st;
      st.use_pigeonhole = false;
      SW::Verification_result q;
      ipt = median_ms([&] { q = SW::verify_sweep(b, 0, src, tgt, st); }, n > 1000 ? 1 : 3);
      same = q.ok && q.used_integer_program && std::abs(q.fuzziness_change - r.fuzziness_change) < 1e-6;
    }
    if(!r.ok) std::printf("  verification failed: %s\n", r.sweep.reason.c_str());
    std::printf("%11zu %9zu %9zu %12.2f %14.2f %12.2f %9s\n", inc, b.surfaces.size(), r.adjusted_vertex_types, cl, vt,
                ipt, same ? "yes" : "no");
  }
  return 0;
}
