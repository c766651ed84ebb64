// face_normals: for each surface of a volume in a gmsh MSH 4.1 ASCII file, print the area-weighted
// mean OUTWARD unit normal (outward w.r.t. that volume) and whether the surface is planar.
// Outwardness is decided per triangle by a ray-parity point-in-solid test against all triangles
// of the volume's surfaces (independent of gmsh's triangle orientation).
// Ground-truth helper only (not detection code). Build: g++ -O2 -o face_normals face_normals.cpp
// Usage: face_normals FILE.msh [VOLUME_TAG]
#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>
using V = std::array<double, 3>;
static V sub(V a, V b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
static V cross(V a, V b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
static double dot(V a, V b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
struct Tri { V a, b, c; int surf; };
// Moller-Trumbore, ray o + t d, t > 0
static bool hit(const V& o, const V& d, const Tri& t) {
  V e1 = sub(t.b, t.a), e2 = sub(t.c, t.a), p = cross(d, e2);
  double det = dot(e1, p);
  if (std::fabs(det) < 1e-300) return false;
  double inv = 1 / det; V s = sub(o, t.a);
  double u = dot(s, p) * inv; if (u < 0 || u > 1) return false;
  V q = cross(s, e1); double v = dot(d, q) * inv; if (v < 0 || u + v > 1) return false;
  return dot(e2, q) * inv > 0;
}
int main(int argc, char** argv) {
  if (argc < 2) { std::cerr << "usage: face_normals FILE.msh [VOLUME_TAG]\n"; return 1; }
  std::ifstream in(argv[1]); std::string line;
  std::map<int, std::vector<int>> volSurfs; std::map<std::size_t, V> nodes; std::vector<Tri> tris;
  std::vector<std::array<std::size_t, 4>> raw;  // n1 n2 n3 surf
  while (std::getline(in, line)) {
    if (line == "$Entities") {
      std::getline(in, line); std::istringstream h(line); std::size_t np, nc, ns, nv; h >> np >> nc >> ns >> nv;
      for (std::size_t i = 0; i < np + nc + ns; ++i) std::getline(in, line);
      for (std::size_t i = 0; i < nv; ++i) {
        std::getline(in, line); std::istringstream s(line); int tag; double bb[6]; std::size_t nph, nb; s >> tag;
        for (double& x : bb) s >> x; s >> nph; for (std::size_t k = 0; k < nph; ++k) { int p; s >> p; }
        s >> nb; for (std::size_t k = 0; k < nb; ++k) { int f; s >> f; volSurfs[tag].push_back(std::abs(f)); }
      }
    } else if (line == "$Nodes") {
      std::size_t nb, nn, mn, mx; in >> nb >> nn >> mn >> mx;
      for (std::size_t b = 0; b < nb; ++b) {
        int dim, tag, param; std::size_t n; in >> dim >> tag >> param >> n;
        std::vector<std::size_t> ids(n); for (auto& id : ids) in >> id;
        for (std::size_t k = 0; k < n; ++k) { V p; in >> p[0] >> p[1] >> p[2];
          if (param) { double u; for (int d = 0; d < dim; ++d) in >> u; } nodes[ids[k]] = p; }
      }
    } else if (line == "$Elements") {
      std::size_t nb, ne, mn, mx; in >> nb >> ne >> mn >> mx;
      for (std::size_t b = 0; b < nb; ++b) {
        int dim, tag, type; std::size_t n; in >> dim >> tag >> type >> n; std::getline(in, line);
        for (std::size_t k = 0; k < n; ++k) { std::getline(in, line);
          if (dim == 2 && type == 2) { std::istringstream s(line); std::size_t id, a, bb, c; s >> id >> a >> bb >> c;
            raw.push_back({a, bb, c, (std::size_t)tag}); } }
      }
    }
  }
  for (auto& r : raw) tris.push_back({nodes[r[0]], nodes[r[1]], nodes[r[2]], (int)r[3]});
  int only = argc > 2 ? std::atoi(argv[2]) : 0;
  const V dir = {0.5773, 0.5737, 0.5812};  // oblique ray direction, avoids axis-aligned degeneracies
  for (auto& [vol, surfs] : volSurfs) {
    if (only && vol != only) continue;
    std::vector<const Tri*> vt; std::map<int, bool> inVol; for (int s : surfs) inVol[s] = true;
    double diag = 0; V lo = {1e300, 1e300, 1e300}, hi = {-1e300, -1e300, -1e300};
    for (auto& t : tris) if (inVol.count(t.surf)) { vt.push_back(&t);
      for (const V* p : {&t.a, &t.b, &t.c}) for (int d = 0; d < 3; ++d) { lo[d] = std::min(lo[d], (*p)[d]); hi[d] = std::max(hi[d], (*p)[d]); } }
    diag = std::sqrt(dot(sub(hi, lo), sub(hi, lo)));
    std::printf("volume %d (%zu surfaces)\n", vol, surfs.size());
    for (int s : surfs) {
      V acc = {0, 0, 0}; double area = 0, devmax = 0; int bad = 0, cnt = 0; std::vector<V> ns;
      for (auto* t : vt) { if (t->surf != s) continue;
        V n = cross(sub(t->b, t->a), sub(t->c, t->a)); double a2 = std::sqrt(dot(n, n)); if (a2 == 0) continue;
        V c = {(t->a[0] + t->b[0] + t->c[0]) / 3, (t->a[1] + t->b[1] + t->c[1]) / 3, (t->a[2] + t->b[2] + t->c[2]) / 3};
        double eps = 1e-5 * diag; V p = {c[0] + eps * n[0] / a2, c[1] + eps * n[1] / a2, c[2] + eps * n[2] / a2};
        int h = 0; for (auto* u : vt) h += hit(p, dir, *u);
        double sg = (h % 2) ? -1 : 1;  // p inside -> n points inward
        V un = {sg * n[0] / a2, sg * n[1] / a2, sg * n[2] / a2}; ns.push_back(un); ++cnt;
        for (int d = 0; d < 3; ++d) acc[d] += sg * n[d] / 2; area += a2 / 2; }
      double L = std::sqrt(dot(acc, acc)); V m = {0, 0, 0}; if (L > 0) m = {acc[0] / L, acc[1] / L, acc[2] / L};
      V nlo = {1, 1, 1}, nhi = {-1, -1, -1};
      for (auto& un : ns) for (int d = 0; d < 3; ++d) { nlo[d] = std::min(nlo[d], un[d]); nhi[d] = std::max(nhi[d], un[d]); }
      for (auto& un : ns) { double dv = std::acos(std::max(-1.0, std::min(1.0, dot(un, m)))) * 180 / M_PI; devmax = std::max(devmax, dv); if (dv > 90) ++bad; }
      std::printf("  S%-4d mean outward n = (%+.4f %+.4f %+.4f)  |sum n dA|/A = %.3f  max dev %.1f deg%s  (%d tri)  n ranges x[%+.2f,%+.2f] y[%+.2f,%+.2f] z[%+.2f,%+.2f]\n", s, m[0], m[1], m[2],
                  area > 0 ? L / area : 0, devmax, devmax < 1 ? "  PLANAR" : "", cnt, nlo[0], nhi[0], nlo[1], nhi[1], nlo[2], nhi[2]);
    }
  }
}
