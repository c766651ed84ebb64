// bench_surface_mesh quality                       min scaled Jacobian: ours vs gmsh's all-quad meshes
// bench_surface_mesh intervals MODEL.msh [--repeat N] [--even-curves] [--node-limit N]
//                                                      interval assignment time (e.g. the lattice)
// bench_surface_mesh paving [QUADS] [--no-gmsh]    all-quad meshing of about QUADS quads (default
//                                                  1 000 000) on a plate with three holes, vs gmsh 2-D
//
// Quality: every model is meshed by sweep_mesh's pipeline at its default size h (bounding-box
// diagonal / 20) and by gmsh from its CAD file (`-2 -setnumber Mesh.RecombineAll 1 -setnumber
// Mesh.SubdivisionAlgorithm 1`, Mesh.MeshSizeMax = 2h since the subdivision halves the edges), on
// the surfaces of the one-to-one volumes. Both sides use the same measure: the scaled Jacobian of
// each quad against its own mean normal (Verdict). gmsh's boundary nodes are its own (its
// subdivision splits every boundary edge), so "same boundary nodes" is not possible with gmsh's
// command line: the sizes match instead.
// Models: benchmark/models/lattice.geo (see its header), data/geo, data/cad.
#include <CGAL_sweep/IO/read_gmsh.h>
#include <CGAL_sweep/detect_assembly.h>
#include <CGAL_sweep/mesh_surfaces.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

namespace SW = CGAL::Sweep;
typedef std::chrono::steady_clock Clock;

static double seconds_since(Clock::time_point t0)
{
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// quads of a gmsh MSH 4.1 ASCII file: surface tag -> min scaled Jacobian, and the total count
static bool read_gmsh_quads(const std::string& file, std::map<int, double>& min_sj, std::size_t& count)
{
  std::ifstream in(file);
  if(!in) return false;
  std::string line;
  std::map<std::size_t, SW::Faceted_brep::Point_3> X;
  count = 0;
  while(std::getline(in, line)) {
    if(line == "$Nodes") {
      std::size_t nb, nn, a, b;
      in >> nb >> nn >> a >> b;
      for(std::size_t k = 0; k < nb; ++k) {
        int dim, tag, param;
        std::size_t n;
        in >> dim >> tag >> param >> n;
        std::vector<std::size_t> tags(n);
        for(auto& t : tags) in >> t;
        for(auto t : tags) {
          double x, y, z;
          in >> x >> y >> z;
          if(param) { double u; for(int p = 0; p < dim; ++p) in >> u; }
          X[t] = SW::Faceted_brep::Point_3(x, y, z);
        }
      }
    } else if(line == "$Elements") {
      std::size_t nb, ne, a, b;
      in >> nb >> ne >> a >> b;
      for(std::size_t k = 0; k < nb; ++k) {
        int dim, tag, type;
        std::size_t n;
        in >> dim >> tag >> type >> n;
        std::getline(in, line);
        for(std::size_t i = 0; i < n; ++i) {
          std::getline(in, line);
          if(type != 3) continue;
          std::istringstream is(line);
          std::size_t e, q[4];
          is >> e >> q[0] >> q[1] >> q[2] >> q[3];
          std::array<SW::Faceted_brep::Point_3, 4> p = {X[q[0]], X[q[1]], X[q[2]], X[q[3]]};
          double j = SW::quad_scaled_jacobian(p);
          auto it = min_sj.find(tag);
          if(it == min_sj.end()) min_sj[tag] = j;
          else it->second = (std::min)(it->second, j);
          ++count;
        }
      }
    }
  }
  return true;
}

static int quality()
{
  const std::string d = CGAL_SWEEP_DATA_DIR "/";
  struct M { const char* msh; const char* cad; };
  const M models[] = {
      {"geo/box_through_hole.msh", "geo/box_through_hole.geo"},
      {"geo/extruded_profile.msh", "geo/extruded_profile.geo"},
      {"geo/revolved_profile.msh", "geo/revolved_profile.geo"},
      {"geo/cylinder.msh", "geo/cylinder.geo"},
      {"geo/meshing/plate_three_holes.msh", "geo/meshing/plate_three_holes.geo"},
      {"geo/meshing/l_profile.msh", "geo/meshing/l_profile.geo"},
      {"geo/meshing/tube.msh", "geo/meshing/tube.geo"},
      {"cad/hexme/msh/s02o_prism.msh", "cad/hexme/s02o_prism.geo"},
      {"cad/hexme/msh/s03o_pentagon.msh", "cad/hexme/s03o_pentagon.geo"},
      {"cad/hexme/msh/n04o_transition_prism.msh", "cad/hexme/n04o_transition_prism.geo"},
      {"cad/mambo/msh/B0.msh", "cad/mambo/B0.step"},
      {"cad/meshkit/msh/brickHole.msh", "cad/meshkit/brickHole.stp"},
  };
  const bool have_gmsh = std::system("command -v gmsh > /dev/null 2>&1") == 0;
  std::cout << std::left << std::setw(34) << "model" << std::setw(8) << "size" << std::setw(10) << "quads" << std::setw(12)
            << "ours min SJ" << std::setw(10) << "gmsh quads" << std::setw(12) << "gmsh min SJ" << "\n";
  for(const M& m : models) {
    SW::Faceted_brep b = SW::read_gmsh(d + m.msh);
    SW::Assembly_detection a = SW::detect_assembly(b);
    SW::Surface_meshing r = SW::mesh_surfaces(b, a);
    std::set<int> surfaces;
    for(const auto& v : r.volumes)
      for(const auto& vs : b.volumes[b.volume_index(v.volume)].surfaces) surfaces.insert(b.surfaces[vs.surface].id);
    double ours = 1;
    std::size_t nq = 0;
    for(int s : surfaces)
      for(const auto& q : r.mesh.surface(s)->quads) {
        ours = (std::min)(ours, SW::quad_scaled_jacobian(SW::element_points(r.mesh, q)));
        ++nq;
      }
    std::cout << std::setw(34) << m.msh << std::setw(8) << std::setprecision(3) << r.intervals.size << std::setw(10) << nq
              << std::setw(12) << std::fixed << std::setprecision(3) << ours;
    std::cout.unsetf(std::ios::fixed);
    if(have_gmsh) {
      std::ostringstream cmd;
      cmd << "gmsh " << d << m.cad << " -2 -format msh41 -setnumber Mesh.RecombineAll 1 -setnumber Mesh.SubdivisionAlgorithm 1"
          << " -setnumber Mesh.MeshSizeMax " << 2 * r.intervals.size << " -o bench_gmsh_quads.msh > bench_gmsh_quads.log 2>&1";
      std::map<int, double> g;
      std::size_t gq = 0;
      if(std::system(cmd.str().c_str()) == 0 && read_gmsh_quads("bench_gmsh_quads.msh", g, gq)) {
        double gm = 1;
        std::size_t gn = 0;
        for(int s : surfaces)
          if(g.count(s)) gm = (std::min)(gm, g[s]);
        for(auto& x : g) (void)x, ++gn;
        std::cout << std::setw(10) << gq << std::fixed << std::setprecision(3) << gm;
        std::cout.unsetf(std::ios::fixed);
      } else
        std::cout << "gmsh failed";
    }
    std::cout << "\n";
  }
  return 0;
}

static int intervals(const std::string& file, int repeat, const SW::Interval_options& o)
{
  Clock::time_point t0 = Clock::now();
  SW::Faceted_brep b = SW::read_gmsh(file);
  double tread = seconds_since(t0);
  t0 = Clock::now();
  SW::Assembly_detection a = SW::detect_assembly(b);
  double tdet = seconds_since(t0);
  std::vector<double> t;
  SW::Interval_assignment ia;
  for(int k = 0; k < repeat; ++k) {
    t0 = Clock::now();
    ia = SW::assign_intervals(b, a.detection, o);
    t.push_back(seconds_since(t0));
  }
  std::sort(t.begin(), t.end());
  std::size_t one = 0;
  for(const auto& vd : a.detection.volumes) one += vd.sweep.variety == SW::Sweep_variety::ONE_TO_ONE;
  std::cout << file << ": " << b.volumes.size() << " volumes (" << one << " one-to-one), " << b.surfaces.size() << " surfaces, "
            << b.curves.size() << " curves; read " << tread << " s, detection " << tdet << " s\n"
            << "interval assignment: " << (ia.feasible ? "feasible" : "INFEASIBLE") << ", " << ia.number_of_variables
            << " variables, " << ia.number_of_constraints << " constraints, " << ia.number_of_components
            << " components (" << ia.number_of_stopped_components << " stopped at the node limit, "
            << ia.number_of_improved_starts << " kept the improved even start), objective " << std::setprecision(10) << ia.objective
            << std::setprecision(6) << "; time median " << t[t.size() / 2] << " s, min " << t.front() << " s, max " << t.back() << " s ("
            << repeat << " runs)\n";
  return ia.feasible ? 0 : 1;
}

static int paving(std::size_t quads, bool with_gmsh)
{
  const std::string d = CGAL_SWEEP_DATA_DIR "/";
  SW::Faceted_brep b = SW::read_gmsh(d + "geo/meshing/plate_three_holes.msh");
  SW::Assembly_detection a = SW::detect_assembly(b);
  // the plate's source: the planar face at z = 0 (surface 1), area 10 - pi (0.25 + 0.0625 + 0.0144)
  const double area = 10 - CGAL_PI * (0.25 + 0.0625 + 0.0144);
  // the split gives quads of about h^2 * 0.8 for boundary edges h
  const double h = std::sqrt(0.8 * area / double(quads));
  SW::Interval_options o;
  o.size = h;
  Clock::time_point t0 = Clock::now();
  SW::Interval_assignment ia = SW::assign_intervals(b, a.detection, o);
  SW::Sweep_mesh mesh;
  SW::Curve_meshes cm = SW::mesh_curves(b, ia, mesh);
  double tcurves = seconds_since(t0);
  std::vector<SW::Sweep_mesh::Quad> q;
  std::string why;
  t0 = Clock::now();
  bool ok = SW::mesh_paved_surface(b, b.surface_index(1), cm, mesh, q, why);
  double tpave = seconds_since(t0);
  double msj = 1;
  for(const auto& f : q) msj = (std::min)(msj, SW::quad_scaled_jacobian(SW::element_points(mesh, f)));
  std::cout << "ours: size " << h << ", " << q.size() << " quads in " << tpave << " s (" << q.size() / tpave
            << " quads/s; intervals + curves " << tcurves << " s), min scaled Jacobian " << msj << (ok ? "" : " FAILED: " + why) << "\n";
  if(!with_gmsh || std::system("command -v gmsh > /dev/null 2>&1") != 0) return ok ? 0 : 1;
  // gmsh 2-D of the same plate with recombination and subdivision, edges 2h before subdivision
  {
    std::ofstream g("bench_plate2d.geo");
    g << "SetFactory(\"OpenCASCADE\");\nRectangle(1) = {0, 0, 0, 4, 2.5};\nDisk(2) = {1, 1.2, 0, 0.5};\n"
         "Disk(3) = {2.5, 0.8, 0, 0.25};\nDisk(4) = {3.2, 1.8, 0, 0.12};\n"
         "BooleanDifference{ Surface{1}; Delete; }{ Surface{2, 3, 4}; Delete; }\n";
  }
  std::ostringstream cmd;
  cmd << "gmsh bench_plate2d.geo -2 -format msh41 -setnumber Mesh.RecombineAll 1 -setnumber Mesh.SubdivisionAlgorithm 1"
      << " -setnumber Mesh.MeshSizeMax " << 2 * h << " -setnumber Mesh.MeshSizeMin " << 2 * h
      << " -o bench_plate2d.msh > bench_plate2d.log 2>&1";
  t0 = Clock::now();
  int rc = std::system(cmd.str().c_str());
  double tg = seconds_since(t0);
  std::map<int, double> gs;
  std::size_t gq = 0;
  read_gmsh_quads("bench_plate2d.msh", gs, gq);
  double gm = 1;
  for(auto& x : gs) gm = (std::min)(gm, x.second);
  std::cout << "gmsh: " << gq << " quads in " << tg << " s wall, whole command (" << gq / tg << " quads/s), min scaled Jacobian "
            << gm << (rc ? " (gmsh failed)" : "") << "\n";
  return ok ? 0 : 1;
}

int main(int argc, char** argv)
{
  const std::string mode = argc > 1 ? argv[1] : "quality";
  try {
    if(mode == "quality") return quality();
    if(mode == "intervals" && argc > 2) {
      int repeat = 5;
      SW::Interval_options o;
      for(int i = 3; i < argc; ++i) {
        if(std::string(argv[i]) == "--repeat" && i + 1 < argc) repeat = std::atoi(argv[i + 1]);
        if(std::string(argv[i]) == "--even-curves") o.even_paved_curves = true;
        if(std::string(argv[i]) == "--node-limit" && i + 1 < argc) o.node_limit = std::atoi(argv[i + 1]);
      }
      return intervals(argv[2], (std::max)(1, repeat), o);
    }
    if(mode == "paving") {
      std::size_t n = 1000000;
      bool g = true;
      for(int i = 2; i < argc; ++i) {
        std::string a = argv[i];
        if(a == "--no-gmsh") g = false;
        else n = std::size_t(std::atol(argv[i]));
      }
      return paving(n, g);
    }
    std::cerr << "usage: bench_surface_mesh quality | intervals MODEL.msh [--repeat N] [--even-curves] [--node-limit N] | paving [QUADS] [--no-gmsh]\n";
    return 2;
  } catch(const std::exception& e) {
    std::cerr << "bench_surface_mesh: " << e.what() << "\n";
    return 1;
  }
}
