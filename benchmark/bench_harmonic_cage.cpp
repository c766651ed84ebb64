// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
// Benchmark: bind and morph time of Harmonic_cage_2 against cage size and domain size,
// side by side with CGAL's Harmonic_coordinates_2 on the same simple polygon and refinement.
//
//   bench_harmonic_cage [--quick]
//
// Ours:  build  = constrained Delaunay + refinement + cotangent Laplacian + LDLT factorisation
//        fast   = morph(deformed, points): locate + ONE solve (2 right-hand sides) + interpolation
//        bind   = bind(points) (dense phi, min(n, 3m) back-substitutions) + morph(deformed, binding)
// CGAL:  Delaunay_domain_2::create + Harmonic_coordinates_2::compute (n right-hand sides)
//        + evaluation at the points + sum phi_i v'_i.
// The last line is `ratio_to_cgal: X` = (ours build + fast) / CGAL total, on the largest cage case
// that both ran.

#include <CGAL_sweep/Harmonic_cage_2.h>

#include <CGAL/Barycentric_coordinates_2/Delaunay_domain_2.h>
#include <CGAL/Barycentric_coordinates_2/Harmonic_coordinates_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <random>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef std::vector<Point_2> Loop;
typedef std::vector<Loop> Loops;

namespace {

const double pi = 3.14159265358979323846;

double now()
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

// Wavy circle r = 1 + 0.15 sin(5 t): simple, non-convex.
Loop wavy(int n)
{
  Loop l;
  for(int k = 0; k < n; ++k) {
    const double t = 2 * pi * k / n, r = 1 + 0.15 * std::sin(5 * t);
    l.push_back(Point_2(r * std::cos(t), r * std::sin(t)));
  }
  return l;
}

Loop deform(const Loop& in)
{
  Loop out;
  for(const auto& p : in)
    out.push_back(Point_2(1.3 * p.x() + 0.1 * p.y() * p.y(), 0.8 * p.y() + 0.05 * std::sin(3 * p.x())));
  return out;
}

std::vector<Point_2> queries(int m)
{
  std::mt19937 gen(42);
  std::uniform_real_distribution<double> u(-0.8, 0.8); // inside r >= 0.85 everywhere
  std::vector<Point_2> q;
  while(int(q.size()) < m) {
    const Point_2 p(u(gen), u(gen));
    if(p.x() * p.x() + p.y() * p.y() < 0.8 * 0.8) q.push_back(p);
  }
  return q;
}

struct Row
{
  int n = 0;
  double h = 0;
  std::size_t N = 0;
  double build = 0, fast = 0, bind = 0;
  double cgal = -1;
  double err = -1; // max |ours fast - CGAL| over moved points
};

Row run_once(int n, double h, int m, bool with_cgal, bool with_bind)
{
  Row r;
  r.n = n;
  r.h = h;
  const Loop poly = wavy(n);
  const Loops deformed = {deform(poly)};
  const auto q = queries(m);
  CGAL::Sweep::Cage_options o;
  o.max_edge_length = h;

  double t0 = now();
  CGAL::Sweep::Harmonic_cage_2<K> cage(Loops{poly}, o);
  r.build = now() - t0;
  r.N = cage.number_of_domain_vertices();
  t0 = now();
  const auto moved = cage.morph(deformed, q);
  r.fast = now() - t0;
  if(with_bind) {
    t0 = now();
    const auto b = cage.bind(q);
    const auto moved_b = cage.morph(deformed, b);
    r.bind = now() - t0;
    (void)moved_b;
  }

  if(with_cgal) {
    typedef CGAL::Barycentric_coordinates::Delaunay_domain_2<Loop, K> Domain;
    typedef CGAL::Barycentric_coordinates::Harmonic_coordinates_2<Loop, Domain, K> HMC;
    t0 = now();
    Domain domain(poly);
    domain.create(h, std::vector<Point_2>(1, Point_2(0, 0)));
    HMC hm(poly, domain);
    hm.compute();
    std::vector<double> c;
    c.reserve(n);
    double err = 0;
    for(std::size_t k = 0; k < q.size(); ++k) {
      c.clear();
      hm(q[k], std::back_inserter(c));
      double x = 0, y = 0;
      for(int i = 0; i < n; ++i) { x += c[i] * deformed[0][i].x(); y += c[i] * deformed[0][i].y(); }
      err = (std::max)(err, std::hypot(x - moved[k].x(), y - moved[k].y()));
    }
    r.cgal = now() - t0;
    r.err = err;
  }
  return r;
}

// Best of three runs for cases that take less than half a second (timer noise, caches).
Row run(int n, double h, int m, bool with_cgal, bool with_bind)
{
  Row best = run_once(n, h, m, with_cgal, with_bind);
  if(best.build + best.fast + best.bind + best.cgal > 0.5) return best;
  for(int k = 0; k < 2; ++k) {
    const Row r = run_once(n, h, m, with_cgal, with_bind);
    best.build = (std::min)(best.build, r.build);
    best.fast = (std::min)(best.fast, r.fast);
    best.bind = (std::min)(best.bind, r.bind);
    best.cgal = (std::min)(best.cgal, r.cgal);
  }
  return best;
}

void print(const Row& r)
{
  std::printf("%6d %9.5f %9zu %10.4f %10.4f %10.4f %10.4f %11.4f %10.2e %9.3f\n", r.n, r.h, r.N, r.build, r.fast,
              r.build + r.fast, r.bind, r.cgal, r.err, r.cgal > 0 ? (r.build + r.fast) / r.cgal : -1.);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
  const int m = 2000;
  std::printf("# Harmonic_cage_2 vs CGAL::Barycentric_coordinates::Harmonic_coordinates_2 (%s), %d query points\n",
              quick ? "quick" : "full", m);
  std::printf("# times in seconds; ours = build + fast morph; bind = bind(points) + morph(binding);\n");
  std::printf("# cgal = domain + compute + evaluate + morph; err = max |ours - cgal| of the moved points\n");
  run_once(64, 0.05, m, true, true); // warm-up
  const char* head = "%6s %9s %9s %10s %10s %10s %10s %11s %10s %9s\n";

  std::printf("\n## cage size (fixed refinement h = 0.05)\n");
  std::printf(head, "n", "h", "N", "build", "fast", "ours", "bind", "cgal", "err", "ours/cgal");
  std::vector<int> sizes = {16, 64, 256, 1024, 4096};
  if(quick) sizes = {16, 64, 256, 1024};
  Row last;
  for(int n : sizes) {
    const Row r = run(n, 0.05, m, true, true);
    print(r);
    last = r;
  }

  std::printf("\n## domain size (cage n = 64)\n");
  std::printf(head, "n", "h", "N", "build", "fast", "ours", "bind", "cgal", "err", "ours/cgal");
  std::vector<double> hs = {0.1, 0.05, 0.025, 0.0125, 0.00625, 0.003125};
  if(quick) hs = {0.1, 0.05, 0.025, 0.0125};
  std::vector<Row> rows;
  for(double h : hs) {
    const Row r = run(64, h, m, true, true);
    print(r);
    rows.push_back(r);
  }
  std::printf("\n## growth: ours / (N log2 N) in microseconds, should stay roughly flat\n");
  for(const auto& r : rows)
    std::printf("N = %9zu  ours/(N log N) = %.4f us  build/(N log N) = %.4f us  fast/(N log N) = %.4f us\n", r.N,
                1e6 * (r.build + r.fast) / (r.N * std::log2(double(r.N))), 1e6 * r.build / (r.N * std::log2(double(r.N))),
                1e6 * r.fast / (r.N * std::log2(double(r.N))));

  std::printf("\nlargest common case: n = %d, N = %zu: ours %.4f s (bind path %.4f s), CGAL %.4f s\n", last.n, last.N,
              last.build + last.fast, last.build + last.bind, last.cgal);
  std::printf("ratio_to_cgal: %.4f\n", (last.build + last.fast) / last.cgal);
  return 0;
}
