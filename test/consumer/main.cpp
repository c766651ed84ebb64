// Built by the consumer_find_package test against an installed CGAL_sweep: detection on a .msh,
// an integer program through the exported GLPK dependency, and CAD import through CGAL_sweep::gmsh.
#include <CGAL_sweep/IO/read_gmsh.h>
#include <CGAL_sweep/detect_sweep.h>
#ifdef CGAL_SWEEP_USE_GMSH
#include <CGAL_sweep/IO/import_cad.h>
#endif
#if defined(CONSUMER_EXPECTS_GLPK) && !defined(CGAL_USE_GLPK)
#error "CGAL_sweep was built with GLPK but the exported target does not carry it"
#endif
#ifdef CGAL_USE_GLPK
#include <CGAL/GLPK_mixed_integer_program_traits.h>
#endif

#include <cmath>
#include <iostream>

int main(int argc, char** argv)
{
  if(argc < 3) return 2;
  CGAL::Sweep::Faceted_brep b = CGAL::Sweep::read_gmsh(argv[1]);
  CGAL::Sweep::Detection_result r = CGAL::Sweep::detect_sweeps(b);
  std::cout << r.volumes.at(0).sweep << "\n";
  if(r.volumes.at(0).sweep.scheme != CGAL::Sweep::Volume_scheme::SWEEP) return 1;
#ifdef CGAL_USE_GLPK
  // min x + y with 2x + 3y >= 7, x, y integer in [0, 10]: optimum 3
  typedef CGAL::GLPK_mixed_integer_program_traits<double> MIP;
  MIP ip;
  MIP::Variable* x = ip.create_variable(MIP::Variable::INTEGER, 0, 10);
  MIP::Variable* y = ip.create_variable(MIP::Variable::INTEGER, 0, 10);
  MIP::Linear_constraint* c = ip.create_constraint(7, MIP::Variable::infinity());
  c->add_coefficient(x, 2);
  c->add_coefficient(y, 3);
  MIP::Linear_objective* o = ip.create_objective(MIP::Linear_objective::MINIMIZE);
  o->add_coefficient(x, 1);
  o->add_coefficient(y, 1);
  if(!ip.solve() || std::lround(ip.solution()[0] + ip.solution()[1]) != 3) return 3;
  std::cout << "glpk: integer program solved\n";
#endif
#ifdef CGAL_SWEEP_USE_GMSH
  CGAL::Sweep::Faceted_brep cad = CGAL::Sweep::import_cad(argv[2]);
  std::cout << "cad: " << cad.volumes.size() << " volumes\n";
  if(cad.volumes.empty()) return 4;
#endif
  return 0;
}
