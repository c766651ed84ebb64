// sweep_detect MODEL [--json] [--angle-tolerance DEG]
// Detects which volumes of a CAD model can be swept, and from which surfaces to which.
#include <CGAL_sweep/IO/read_model.h>
#include <CGAL_sweep/IO/write_json.h>
#include <CGAL_sweep/detect_assembly.h>

#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <string>

namespace SW = CGAL::Sweep;

static std::string ids(const std::vector<int>& v)
{
  std::string r;
  for(std::size_t i = 0; i < v.size(); ++i) r += (i ? "," : "") + std::to_string(v[i]);
  return r.empty() ? "-" : r;
}

int main(int argc, char** argv)
{
  std::string file = CGAL_SWEEP_DATA_DIR "/geo/box_blind_hole.msh";
  bool json = false, details = false;
  double tolerance = SW::default_angle_tolerance;
  for(int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if(a == "--json") json = true;
    else if(a == "--details") details = true;
    else if(a == "--angle-tolerance" && i + 1 < argc) {
      char* end = nullptr;
      tolerance = std::strtod(argv[++i], &end);
      if(*end != '\0' || !(tolerance > 0 && tolerance <= 45)) {
        std::cerr << "sweep_detect: --angle-tolerance needs a number of degrees in (0, 45]\n";
        return 2;
      }
    } else if(a == "-h" || a == "--help") {
      std::cout << "usage: sweep_detect MODEL [--json] [--details] [--angle-tolerance DEG]\n"
                   "--details: also print every surface's loops (curve, i/j direction, vertex type and angle)\n"
                   "           and every curve's type per volume\n"
                   "MODEL: .msh (gmsh MSH 4.1 with $Entities), or .step/.stp/.brep/.igs/.iges/.geo\n";
      return 0;
    } else if(!a.empty() && a[0] == '-') {
      std::cerr << "sweep_detect: unknown option " << a << "\n";
      return 2;
    } else file = a;
  }
  try {
    SW::Faceted_brep brep = SW::read_model(file);
    SW::Assembly_detection a = SW::detect_assembly(brep, SW::parameters::angle_tolerance(tolerance));
    const SW::Detection_result& r = a.detection;
    for(const std::string& w : a.warnings) std::cerr << "sweep_detect: warning: " << w << "\n";
    if(json) {
      SW::write_json(std::cout, brep, a);
      return 0;
    }
    std::cout << file << ": " << brep.volumes.size() << " volume(s), " << brep.surfaces.size() << " surfaces, "
              << brep.curves.size() << " curves, " << brep.vertices.size() << " vertices, "
              << brep.number_of_triangles() << " triangles\n\n";
    std::cout << std::left << std::setw(7) << "volume" << std::setw(14) << "scheme" << std::setw(14) << "variety"
              << std::setw(16) << "sources" << std::setw(16) << "targets" << "linking\n";
    for(const SW::Volume_detection& vd : r.volumes) {
      const SW::Sweep_scheme& s = vd.sweep;
      std::cout << std::setw(7) << s.volume << std::setw(14) << SW::to_string(s.scheme) << std::setw(14)
                << SW::to_string(s.variety) << std::setw(16) << ids(s.sources) << std::setw(16) << ids(s.targets)
                << ids(s.linking) << "\n";
      if(!s.reason.empty()) std::cout << "       reason: " << s.reason << "\n";
    }
    if(brep.volumes.size() > 1) {
      std::cout << "\nsweep groups (meshing order; independent groups can be meshed concurrently)\n";
      for(std::size_t g = 0; g < a.grouping.groups.size(); ++g)
        std::cout << "  group " << g + 1 << ": " << ids(a.grouping.groups[g].order) << "\n";
      if(!a.grouping.not_sweepable.empty())
        std::cout << "  not sweepable: " << ids(a.grouping.not_sweepable) << "\n";
      if(!a.grouping.flipped.empty()) std::cout << "  flipped to align: " << ids(a.grouping.flipped) << "\n";
    }
    if(details) {
      std::cout << "\nsurfaces (loop: curve/direction, then the vertex at its start: id type angle)\n";
      for(SW::Index i = 0; i < brep.surfaces.size(); ++i) {
        const SW::Surface_classification& sc = r.surfaces[i];
        std::cout << "  surface " << brep.surfaces[i].id << " " << SW::to_string(sc.scheme) << "\n";
        for(SW::Index l = 0; l < brep.surfaces[i].loops.size(); ++l) {
          std::cout << "    loop " << l << " (sum " << sc.vertex_types.loop_sums[l] << "):";
          const auto& uses = brep.surfaces[i].loops[l].uses;
          for(std::size_t k = 0; k < uses.size(); ++k) {
            const auto& v = sc.vertex_types.loops[l][k];
            std::cout << "  [v" << brep.vertices[v.vertex].id << " " << SW::to_string(v.type) << " "
                      << std::fixed << std::setprecision(1) << v.angle << "] c" << brep.curves[uses[k].curve].id
                      << (uses[k].reversed ? "-" : "+") << " " << SW::direction_name(sc.directions[l][k]);
          }
          std::cout << "\n";
        }
      }
      std::cout << "curves (volume: type mean [min, max])\n";
      for(const SW::Volume_detection& vd : r.volumes)
        for(const SW::Curve_classification& c : vd.curves)
          std::cout << "  curve " << brep.curves[c.curve].id << " volume " << brep.volumes[vd.volume].id << ": "
                    << SW::to_string(c.type) << " " << c.angle << " [" << c.min_angle << ", " << c.max_angle
                    << "] surfaces " << brep.surfaces[c.surfaces[0]].id << "," << brep.surfaces[c.surfaces[1]].id
                    << "\n";
    }
    return 0;
  } catch(const SW::Input_error& e) {
    std::cerr << "sweep_detect: error: " << e.what() << "\n";
    return 1;
  } catch(const std::exception& e) {
    std::cerr << "sweep_detect: internal error: " << e.what() << "\n";
    return 3;
  }
}
