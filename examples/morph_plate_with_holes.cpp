// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
// Morphs a plate with two holes between two differently shaped outlines with harmonic coordinates
// (and, for comparison, mean value coordinates), and writes before/after as SVG and VTK.
//
//   morph_plate_with_holes [output_dir]      (default: current directory)
//
// Writes morph_plate_with_holes.svg (three panels: before, harmonic, mean value) and
// morph_plate_before.vtk, morph_plate_harmonic.vtk, morph_plate_mean_value.vtk.

#include <CGAL_sweep/Harmonic_cage_2.h>
#include <CGAL_sweep/Mean_value_cage_2.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <array>
#include <cmath>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef std::vector<std::vector<Point_2> > Loops;
typedef std::vector<std::array<std::size_t, 3> > Triangles;

namespace {
const double pi = 3.14159265358979323846;

std::vector<Point_2> circle(double cx, double cy, double rx, double ry, double rot, int n)
{
  std::vector<Point_2> l;
  for(int k = 0; k < n; ++k) {
    const double a = -2 * pi * k / n; // clockwise: holes
    const double x = rx * std::cos(a), y = ry * std::sin(a);
    l.push_back(Point_2(cx + std::cos(rot) * x - std::sin(rot) * y, cy + std::sin(rot) * x + std::cos(rot) * y));
  }
  return l;
}

std::vector<Point_2> outline(double bend, double taper)
{
  // The 10 x 6 rectangle, 10 points per long side and 6 per short side, bent and tapered.
  std::vector<Point_2> l;
  auto map = [&](double x, double y) {
    const double s = 1 - taper * x / 10; // narrower to the right
    return Point_2(x, 3 + (y - 3) * s + bend * std::sin(pi * x / 10));
  };
  for(int k = 0; k < 10; ++k) l.push_back(map(k, 0));
  for(int k = 0; k < 6; ++k) l.push_back(map(10, k));
  for(int k = 10; k > 0; --k) l.push_back(map(k, 6));
  for(int k = 6; k > 0; --k) l.push_back(map(0, k));
  return l;
}

double min_signed_area(const std::vector<Point_2>& p, const Triangles& t)
{
  double m = 1e300;
  for(const auto& f : t) m = (std::min)(m, CGAL::area(p[f[0]], p[f[1]], p[f[2]]));
  return m;
}

void write_vtk(const std::string& file, const std::vector<Point_2>& p, const Triangles& t)
{
  std::ofstream os(file);
  os << "# vtk DataFile Version 3.0\nmorph_plate_with_holes\nASCII\nDATASET POLYDATA\nPOINTS " << p.size() << " double\n";
  for(const auto& q : p) os << q.x() << " " << q.y() << " 0\n";
  os << "POLYGONS " << t.size() << " " << 4 * t.size() << "\n";
  for(const auto& f : t) os << "3 " << f[0] << " " << f[1] << " " << f[2] << "\n";
}

void svg_panel(std::ostream& os, const std::vector<Point_2>& p, const Triangles& t, const Loops& cage,
               double dx, const std::string& title)
{
  const double s = 50, oy = 400; // 50 px per unit, y up
  auto X = [&](const Point_2& q) { return dx + 20 + s * q.x(); };
  auto Y = [&](const Point_2& q) { return oy - s * q.y(); };
  os << "<text x='" << dx + 20 << "' y='30' font-size='18' font-family='sans-serif'>" << title << "</text>\n";
  os << "<g stroke='#7a8fa6' stroke-width='0.5' fill='#e8eef5'>\n";
  for(const auto& f : t) {
    const bool flipped = CGAL::orientation(p[f[0]], p[f[1]], p[f[2]]) != CGAL::LEFT_TURN;
    os << "<polygon" << (flipped ? " fill='#e34a33'" : "") << " points='";
    for(int k = 0; k < 3; ++k) os << X(p[f[k]]) << "," << Y(p[f[k]]) << " ";
    os << "'/>\n";
  }
  os << "</g>\n<g stroke='#08306b' stroke-width='2' fill='none'>\n";
  for(const auto& l : cage) {
    os << "<polygon points='";
    for(const auto& q : l) os << X(q) << "," << Y(q) << " ";
    os << "'/>\n";
  }
  os << "</g>\n";
}
} // namespace

int main(int argc, char** argv)
{
  const std::string dir = argc > 1 ? std::string(argv[1]) + "/" : std::string();

  // Cage of layer k: rectangle with a round and an elliptic hole. Deformed cage (layer k+1): bent,
  // tapered outline; the round hole moved up and shrunk, the elliptic one rotated.
  const Loops cage = {outline(0, 0), circle(3, 3, 1, 1, 0, 16), circle(7, 3, 1.2, 0.8, 0, 16)};
  const Loops deformed = {outline(0.8, 0.3), circle(3.3, 3.5, 0.8, 0.8, 0, 16), circle(7.2, 3.3, 1.1, 0.7, 0.5, 16)};

  CGAL::Sweep::Cage_options options;
  options.max_edge_length = 0.35;
  CGAL::Sweep::Harmonic_cage_2<K> harmonic(cage, options);
  CGAL::Sweep::Mean_value_cage_2<K> mean_value(cage);

  const auto& before = harmonic.domain_points();
  const auto& tri = harmonic.domain_triangles();
  const std::vector<Point_2> after_h = harmonic.morph_domain(deformed);  // one Laplace solve
  const std::vector<Point_2> after_m = mean_value.morph(deformed, before); // closed form
  std::cout << "cage: " << harmonic.number_of_cage_vertices() << " vertices in " << cage.size() << " loops\n"
            << "domain: " << harmonic.number_of_domain_vertices() << " vertices, " << tri.size() << " triangles\n"
            << "smallest triangle area: before " << min_signed_area(before, tri) << ", harmonic "
            << min_signed_area(after_h, tri) << ", mean value " << min_signed_area(after_m, tri)
            << " (negative = folded)\n";

  write_vtk(dir + "morph_plate_before.vtk", before, tri);
  write_vtk(dir + "morph_plate_harmonic.vtk", after_h, tri);
  write_vtk(dir + "morph_plate_mean_value.vtk", after_m, tri);
  std::ofstream svg(dir + "morph_plate_with_holes.svg");
  svg << "<svg xmlns='http://www.w3.org/2000/svg' width='1620' height='440'>\n<rect width='100%' height='100%' fill='white'/>\n";
  svg_panel(svg, before, tri, cage, 0, "layer k (cage and domain)");
  svg_panel(svg, after_h, tri, deformed, 540, "layer k+1, harmonic coordinates");
  svg_panel(svg, after_m, tri, deformed, 1080, "layer k+1, mean value coordinates");
  svg << "</svg>\n";
  std::cout << "wrote " << dir << "morph_plate_with_holes.svg and " << dir << "morph_plate_{before,harmonic,mean_value}.vtk\n";
  return 0;
}
