// Built by the consumer_find_package test against an installed CGAL_sweep.
#include <CGAL_sweep/IO/read_gmsh.h>
#include <CGAL_sweep/detect_sweep.h>

#include <iostream>

int main(int argc, char** argv)
{
  if(argc < 2) return 2;
  CGAL::Sweep::Faceted_brep b = CGAL::Sweep::read_gmsh(argv[1]);
  CGAL::Sweep::Detection_result r = CGAL::Sweep::detect_sweeps(b);
  std::cout << r.volumes.at(0).sweep << "\n";
  return r.volumes.at(0).sweep.scheme == CGAL::Sweep::Volume_scheme::SWEEP ? 0 : 1;
}
