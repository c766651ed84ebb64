// bench_detection [--gmsh PATH] [--sweep-detect PATH] MODEL.msh...
// Times each stage of detection (read, B-rep, classification, detection) on each model, then the
// whole `sweep_detect --json` and `gmsh MODEL -parse_and_exit` as child processes (wall time and
// peak resident memory), and prints them side by side. Models: benchmark/models/make_models.sh.
#include <CGAL_sweep/IO/read_gmsh.h>
#include <CGAL_sweep/detect_sweep.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <iomanip>
#include <iostream>
#include <string>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

namespace SW = CGAL::Sweep;
typedef std::chrono::steady_clock Clock;

static double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

struct Child
{
  double wall = -1;
  double peak_mb = -1;
  int status = -1;
};

// runs argv with stdout/stderr to /dev/null; wall time and peak RSS (ru_maxrss of the child)
static Child run(const std::vector<std::string>& args)
{
  Child c;
  std::vector<char*> argv;
  for(const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  auto t0 = Clock::now();
  pid_t pid = fork();
  if(pid == 0) {
    int fd = open("/dev/null", O_WRONLY);
    dup2(fd, 1);
    dup2(fd, 2);
    execvp(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  struct rusage ru;
  wait4(pid, &status, 0, &ru);
  c.wall = seconds(t0, Clock::now());
  c.peak_mb = double(ru.ru_maxrss) / 1024.0;
  c.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return c;
}

int main(int argc, char** argv)
{
  std::string gmsh = "gmsh", detect = "";
  std::vector<std::string> files;
  for(int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if(a == "--gmsh" && i + 1 < argc) gmsh = argv[++i];
    else if(a == "--sweep-detect" && i + 1 < argc) detect = argv[++i];
    else files.push_back(a);
  }
  if(detect.empty()) {
    // next to this program: build/benchmark/.. /examples/sweep_detect
    std::string self = argv[0];
    std::size_t s = self.find_last_of('/');
    detect = (s == std::string::npos ? std::string(".") : self.substr(0, s)) + "/../examples/sweep_detect";
  }
  if(files.empty()) {
    std::cerr << "usage: bench_detection [--gmsh PATH] [--sweep-detect PATH] MODEL.msh...\n"
                 "models: sh benchmark/models/make_models.sh OUTDIR\n";
    return 2;
  }
  std::cout << std::fixed << std::setprecision(3);
  std::cout << "triangles   read    brep   classify  detect  | total  us/tri | sweep_detect --json  gmsh -parse_and_exit | time ratio  memory ratio\n";
  std::vector<std::pair<double, double>> per_tri;
  for(const std::string& f : files) {
    try {
      auto t0 = Clock::now();
      SW::Triangle_soup soup = SW::read_gmsh_triangle_soup(f);
      auto t1 = Clock::now();
      std::size_t ntri = soup.triangles.size();
      SW::Faceted_brep b = SW::build_faceted_brep(soup);
      auto t2 = Clock::now();
      std::vector<SW::Surface_classification> sc = SW::classify_surfaces(b);
      auto t3 = Clock::now();
      std::size_t sweepable = 0;
      for(SW::Index v = 0; v < b.volumes.size(); ++v) sweepable += SW::detect_sweep(b, v, sc).sweep.has_sweep();
      auto t4 = Clock::now();
      double total = seconds(t0, t4);
      Child ours = run({detect, f, "--json"});
      Child ref = run({gmsh, f, "-parse_and_exit"});
      per_tri.emplace_back(double(ntri), total);
      std::cout << std::setw(9) << ntri << "  " << seconds(t0, t1) << "  " << seconds(t1, t2) << "  " << seconds(t2, t3)
                << "     " << seconds(t3, t4) << "   | " << total << "  " << std::setprecision(2)
                << 1e6 * total / double(ntri) << std::setprecision(3) << "        | " << ours.wall << " s "
                << std::setprecision(0) << ours.peak_mb << " MB" << std::setprecision(3) << "       " << ref.wall
                << " s " << std::setprecision(0) << ref.peak_mb << " MB" << std::setprecision(3) << "     | "
                << (ref.wall > 0 ? ours.wall / ref.wall : 0) << "       " << (ref.peak_mb > 0 ? ours.peak_mb / ref.peak_mb : 0)
                << (ours.status != 0 ? "  (sweep_detect failed)" : "") << (ref.status != 0 ? "  (gmsh failed)" : "")
                << "   [" << sweepable << " sweepable]\n";
    } catch(const SW::Input_error& e) {
      std::cerr << "error: " << e.what() << "\n";
      return 1;
    }
  }
  if(per_tri.size() >= 2) {
    // growth exponent between the smallest and the largest model: 1 is linear
    double k = std::log(per_tri.back().second / per_tri.front().second) / std::log(per_tri.back().first / per_tri.front().first);
    std::cout << "growth exponent (time ~ triangles^k): k = " << std::setprecision(2) << k << "\n";
  }
  return 0;
}
