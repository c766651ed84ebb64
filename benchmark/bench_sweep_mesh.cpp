// bench_sweep_mesh [--quick] [--threads N] [--gmsh PATH] [--work DIR] [--max-hexes N]
// End-to-end hexahedral meshing against gmsh's own extrusion of the same part, in one run.
//
// 1. Side by side (benchmark/models/bracket_brep.geo, gmsh_extrude_bracket.geo: a 4 x 2 plate with
//    rounded corners and two holes, extruded 1.5): gmsh quad-meshes the profile and extrudes it
//    (`Extrude{Layers{60}; Recombine;}`, h = 0.025); `sweep_mesh` gets the part as a triangulated
//    B-rep (h = 0.025, and a second run on a coarse one, h = 0.1) and `--size 0.025`. Both are child processes timed from start to written
//    file, peak memory (max RSS) from wait4(); both output files are read back here and their
//    hexahedra measured with the same scaled Jacobian.
// 2. Growth of time and memory with the hex count (sizes from about 0.1 M to 10 M hexahedra).
// 3. Harmonic against least-squares placement (min / mean scaled Jacobian, inverted hexahedra
//    before the repair) on twisted and revolved sweeps of data/geo.
#include <CGAL_sweep/IO/read_gmsh.h>
#include <CGAL_sweep/detect_assembly.h>
#include <CGAL_sweep/mesh_quality.h>
#include <CGAL_sweep/mesh_surfaces.h>
#include <CGAL_sweep/sweep_hexahedra.h>

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace SW = CGAL::Sweep;
typedef std::chrono::steady_clock Clock;

#ifndef CGAL_SWEEP_SWEEP_MESH_EXE
#define CGAL_SWEEP_SWEEP_MESH_EXE "sweep_mesh"
#endif
#ifndef CGAL_SWEEP_BENCH_MODELS
#define CGAL_SWEEP_BENCH_MODELS "benchmark/models"
#endif

namespace {

struct Run
{
  int status = -1;
  double seconds = 0;
  double peak_mib = 0;
};

// Runs a command (argv) with stdout and stderr to `log`; wall time and peak resident memory.
Run run(const std::vector<std::string>& args, const std::string& log)
{
  std::vector<char*> argv;
  for(const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  Run r;
  pid_t pid;
  const auto t0 = Clock::now();
  if(posix_spawnp(&pid, argv[0], &fa, nullptr, argv.data(), environ) != 0) {
    posix_spawn_file_actions_destroy(&fa);
    return r;
  }
  int st = 0;
  struct rusage ru;
  wait4(pid, &st, 0, &ru);
  r.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  r.peak_mib = double(ru.ru_maxrss) / 1024.;
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  posix_spawn_file_actions_destroy(&fa);
  return r;
}

// The hexahedra of an MSH 4.1 ASCII file: count and scaled Jacobians.
struct Hex_file
{
  std::size_t hexahedra = 0;
  SW::Quality_histogram quality;
  bool ok = false;
};

Hex_file read_hexahedra(const std::string& file)
{
  Hex_file h;
  std::ifstream in(file);
  if(!in) return h;
  std::string line;
  std::vector<SW::Sweep_mesh::Point_3> nodes;
  std::vector<std::size_t> tags;
  while(std::getline(in, line)) {
    if(line == "$Nodes") {
      std::size_t nb, nn, mn, mx;
      in >> nb >> nn >> mn >> mx;
      nodes.assign(mx + 1, SW::Sweep_mesh::Point_3(0, 0, 0));
      for(std::size_t b = 0; b < nb; ++b) {
        int dim, ent, par;
        std::size_t n;
        in >> dim >> ent >> par >> n;
        tags.resize(n);
        for(std::size_t i = 0; i < n; ++i) in >> tags[i];
        in.ignore(1);
        for(std::size_t i = 0; i < n; ++i) {
          std::getline(in, line);
          char* e = &line[0];
          const double x = std::strtod(e, &e), y = std::strtod(e, &e), z = std::strtod(e, &e);
          nodes[tags[i]] = SW::Sweep_mesh::Point_3(x, y, z);
        }
      }
    } else if(line == "$Elements") {
      std::size_t nb, ne, mn, mx;
      in >> nb >> ne >> mn >> mx;
      in.ignore(1);
      for(std::size_t b = 0; b < nb; ++b) {
        std::getline(in, line);
        int dim, ent, type;
        std::size_t n;
        std::istringstream hs(line);
        hs >> dim >> ent >> type >> n;
        for(std::size_t i = 0; i < n; ++i) {
          std::getline(in, line);
          if(type != 5) continue;
          char* e = &line[0];
          std::strtoul(e, &e, 10);
          std::array<SW::Sweep_mesh::Point_3, 8> x;
          for(int k = 0; k < 8; ++k) x[std::size_t(k)] = nodes[std::strtoul(e, &e, 10)];
          h.quality.add(SW::hex_scaled_jacobian(x));
          ++h.hexahedra;
        }
      }
      h.ok = true;
    }
  }
  return h;
}

bool exists(const std::string& f)
{
  struct stat st;
  return stat(f.c_str(), &st) == 0;
}

std::string fmt(double v, int p)
{
  std::ostringstream os;
  os << std::fixed << std::setprecision(p) << v;
  return os.str();
}

struct Side
{
  Run run;
  Hex_file hex;
  double rate() const { return run.seconds > 0 ? double(hex.hexahedra) / run.seconds : 0; }
  double bytes_per_hex() const { return hex.hexahedra ? run.peak_mib * 1048576. / double(hex.hexahedra) : 0; }
};

void print_side(const std::string& who, const Side& s)
{
  std::cout << std::left << std::setw(12) << who << std::right << std::setw(11) << s.hex.hexahedra << std::setw(9)
            << fmt(s.run.seconds, 2) << std::setw(12) << fmt(s.rate() / 1000., 1) << std::setw(10) << fmt(s.run.peak_mib, 0)
            << std::setw(10) << fmt(s.bytes_per_hex(), 0) << std::setw(9) << fmt(s.hex.quality.count ? s.hex.quality.min : 0, 3)
            << std::setw(9) << fmt(s.hex.quality.mean(), 3) << (s.run.status == 0 ? "" : "  FAILED (exit status)") << "\n";
}

void header()
{
  std::cout << std::left << std::setw(12) << "" << std::right << std::setw(11) << "hexahedra" << std::setw(9) << "s"
            << std::setw(12) << "k hex/s" << std::setw(10) << "peak MiB" << std::setw(10) << "B/hex" << std::setw(9)
            << "min SJ" << std::setw(9) << "mean SJ" << "\n";
}

Side ours(const std::string& exe, const std::string& brep, double h, unsigned threads, const std::string& out,
          const std::string& log, const std::string& method = "harmonic")
{
  Side s;
  s.run = run({exe, brep, "--size", fmt(h, 5), "-o", out, "--quiet", "--threads", std::to_string(threads), "--method", method},
              log);
  s.hex = read_hexahedra(out);
  return s;
}

Side gmsh_extrude(const std::string& gmsh, const std::string& geo, double h, int layers, const std::string& out,
                  const std::string& log)
{
  Side s;
  s.run = run({gmsh, geo, "-setnumber", "h", fmt(h, 5), "-setnumber", "nl", std::to_string(layers), "-3", "-format", "msh41",
               "-o", out},
              log);
  s.hex = read_hexahedra(out);
  return s;
}

// Harmonic vs least squares in process, on the repository's twisted and revolved models.
void compare_placements(const std::string& data, double size_scale)
{
  std::cout << "\n## Harmonic vs least-squares placement (min / mean scaled Jacobian; inverted or below 0 before repair)\n"
            << std::left << std::setw(34) << "model" << std::right << std::setw(8) << "layers" << std::setw(10) << "hexahedra"
            << std::setw(22) << "harmonic min/mean" << std::setw(7) << "inv" << std::setw(22) << "least-sq min/mean"
            << std::setw(7) << "inv" << "\n";
  for(const char* f : {"geo/twisted_plate.msh", "geo/twisted_plate_180.msh", "geo/revolved_frame.msh", "geo/revolved_plate.msh",
                       "geo/extruded_profile.msh", "cad/meshkit/msh/brickHole.msh"}) {
    try {
      const SW::Faceted_brep b = SW::read_gmsh(data + "/" + f);
      const SW::Assembly_detection a = SW::detect_assembly(b, SW::parameters::number_of_threads(1));
      SW::Surface_meshing_options opt;
      opt.intervals.size = SW::default_mesh_size(b) * size_scale;
      SW::Surface_meshing m = SW::mesh_surfaces(b, a, opt);
      SW::Sweep_mesh m2 = m.mesh;
      const auto h = SW::sweep_hexahedra(b, a, m.mesh, SW::parameters::sweep_placement(SW::Sweep_placement::HARMONIC));
      const auto l = SW::sweep_hexahedra(b, a, m2, SW::parameters::sweep_placement(SW::Sweep_placement::LEAST_SQUARES));
      for(std::size_t i = 0; i < h.volumes.size(); ++i) {
        const SW::Volume_hexahedra &vh = h.volumes[i], &vl = l.volumes[i];
        if(vh.status == SW::Hex_status::NOT_SWEEPABLE || vh.status == SW::Hex_status::MULTISWEEP ||
           vh.status == SW::Hex_status::NO_SURFACE_MESH) {
          std::cout << std::left << std::setw(34) << (std::string(f) + " V" + std::to_string(vh.volume)) << "  " << vh.reason << "\n";
          continue;
        }
        std::cout << std::left << std::setw(34) << (std::string(f) + " V" + std::to_string(vh.volume)) << std::right
                  << std::setw(8) << vh.layers << std::setw(10) << vh.quality.count << std::setw(22)
                  << (fmt(vh.min_scaled_jacobian(), 3) + " / " + fmt(vh.mean_scaled_jacobian(), 3)) << std::setw(7)
                  << vh.inverted_before_repair << std::setw(22)
                  << (fmt(vl.min_scaled_jacobian(), 3) + " / " + fmt(vl.mean_scaled_jacobian(), 3)) << std::setw(7)
                  << vl.inverted_before_repair << (vh.meshed() && vl.meshed() ? "" : "  (not both meshed)") << "\n";
      }
    } catch(const std::exception& e) {
      std::cout << f << ": " << e.what() << "\n";
    }
  }
}

} // namespace

int main(int argc, char** argv)
{
  bool quick = false;
  unsigned threads = 2;
  std::string gmsh = "gmsh", work = "bench_sweep_mesh_work", exe = CGAL_SWEEP_SWEEP_MESH_EXE, models = CGAL_SWEEP_BENCH_MODELS;
  std::size_t max_hexes = 10000000;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : std::string(); };
    if(a == "--quick") quick = true;
    else if(a == "--threads") threads = unsigned(std::max(1, std::atoi(value().c_str())));
    else if(a == "--gmsh") gmsh = value();
    else if(a == "--work") work = value();
    else if(a == "--exe") exe = value();
    else if(a == "--models") models = value();
    else if(a == "--max-hexes") max_hexes = std::size_t(std::atof(value().c_str()));
    else {
      std::cerr << "usage: bench_sweep_mesh [--quick] [--threads N] [--gmsh PATH] [--exe SWEEP_MESH] [--models DIR] "
                   "[--work DIR] [--max-hexes N]\n";
      return 2;
    }
  }
  mkdir(work.c_str(), 0755);
  // The part as a faceted B-rep, triangulated at the meshing size (its circles' sagitta is then 1 %
  // of an element, so that nodes on the input triangulation lie on the part gmsh extrudes), and at
  // 0.1 (a coarse input: the sagitta, 0.004 on the small hole, is 16 % of an element, and the
  // hexahedra at the hole walls follow the facets).
  const std::string brep = work + "/bracket.msh", coarse = work + "/bracket_coarse.msh";
  for(const auto& b : {std::make_pair(brep, "0.025"), std::make_pair(coarse, "0.1")}) {
    Run g = run({gmsh, models + "/bracket_brep.geo", "-setnumber", "h", b.second, "-2", "-format", "msh41", "-save_all", "-o", b.first},
                work + "/gmsh_brep.log");
    if(g.status != 0 || !exists(b.first)) {
      std::cerr << "bench_sweep_mesh: gmsh could not triangulate " << models << "/bracket_brep.geo (see " << work << "/gmsh_brep.log)\n";
      return 1;
    }
  }
  std::cout << "# bench_sweep_mesh: " << exe << " (" << threads << " threads) against " << gmsh
            << " Extrude{Layers; Recombine}, same part; end to end (start to written file), peak = max RSS\n";
  // 1. Side by side at the reference size.
  std::cout << "\n## Side by side: h = 0.025, 60 layers over 1.5 (sweep_mesh: B-rep triangulated at 0.025; last row at 0.1)\n";
  header();
  const Side G = gmsh_extrude(gmsh, models + "/gmsh_extrude_bracket.geo", 0.025, 60, work + "/gmsh.msh", work + "/gmsh.log");
  const Side O = ours(exe, brep, 0.025, threads, work + "/ours.msh", work + "/ours.log");
  const Side C = ours(exe, coarse, 0.025, threads, work + "/ours_coarse.msh", work + "/ours_coarse.log");
  print_side("gmsh", G);
  print_side("sweep_mesh", O);
  print_side("(B-rep 0.1)", C);
  std::remove((work + "/ours_coarse.msh").c_str());
  if(G.rate() > 0 && O.rate() > 0)
    std::cout << "ratios (ours / gmsh): hexahedra per second " << fmt(O.rate() / G.rate(), 2) << " (target >= 5), peak memory per hexahedron "
              << fmt(O.bytes_per_hex() / G.bytes_per_hex(), 2) << " (target <= 0.33), min scaled Jacobian "
              << fmt(O.hex.quality.min, 3) << " vs " << fmt(G.hex.quality.min, 3) << " (target >= gmsh's)\n";
  std::cout << "scaled Jacobian, sweep_mesh:\n";
  SW::write_histogram(std::cout, O.hex.quality);
  std::cout << "scaled Jacobian, gmsh:\n";
  SW::write_histogram(std::cout, G.hex.quality);
  // 2. Growth.
  std::cout << "\n## Growth with the hex count (sweep_mesh; gmsh at the same size and layers 1.5 / h)\n";
  std::cout << std::left << std::setw(10) << "h";
  header();
  std::vector<double> sizes = quick ? std::vector<double>{0.068, 0.046} : std::vector<double>{0.068, 0.046, 0.031, 0.0215, 0.0175, 0.0146};
  for(double h : sizes) {
    const Side o = ours(exe, brep, h, threads, work + "/growth.msh", work + "/growth.log");
    std::cout << std::left << std::setw(10) << fmt(h, 4);
    print_side("sweep_mesh", o);
    if(o.hex.hexahedra < 4000000 || !quick) {
      const Side gg = gmsh_extrude(gmsh, models + "/gmsh_extrude_bracket.geo", h, int(std::lround(1.5 / h)), work + "/growth_gmsh.msh",
                                   work + "/growth_gmsh.log");
      std::cout << std::left << std::setw(10) << "";
      print_side("gmsh", gg);
    }
    std::remove((work + "/growth.msh").c_str());
    std::remove((work + "/growth_gmsh.msh").c_str());
    if(o.hex.hexahedra > max_hexes) break;
  }
  // 3. Placement methods.
  compare_placements(CGAL_SWEEP_DATA_DIR, 1.0);
  if(!quick) compare_placements(CGAL_SWEEP_DATA_DIR, 0.5);
  return 0;
}
