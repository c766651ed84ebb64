// A loadable module around CGAL::Sweep::import_cad_triangle_soup() (gmsh's C++ API), so that
// sweep_detect links gmsh and OpenCASCADE only when it reads a CAD file: their start-up costs
// about 0.1 s and 40 MB, a fifth of the whole run on a 1 M-triangle .msh file.
#include <CGAL_sweep/IO/import_cad.h>

#include <string>

extern "C" int cgal_sweep_import_cad(const char* file, const CGAL::Sweep::Cad_import_options* options,
                                     CGAL::Sweep::Triangle_soup* soup, CGAL::Sweep::Cad_import_report* report,
                                     std::string* error, long* line)
{
  try {
    *soup = CGAL::Sweep::import_cad_triangle_soup(file, *options, report);
    return 0;
  } catch(const CGAL::Sweep::Input_error& e) {
    *error = e.what();
    *line = e.line();
    return 1;
  } catch(const std::exception& e) {
    *error = std::string(file) + ": " + e.what();
    return 1;
  }
}
