// bench_detection [--gmsh PATH] [--sweep-detect PATH] [--runs N] MODEL.msh...
// Times each stage of detection (read, B-rep, classification, detection) on each model (wall, and
// user + system CPU time), then the whole `sweep_detect --json` and `gmsh MODEL -parse_and_exit` as
// child processes, N times alternating (default 7), and prints the medians side by side: wall time,
// user and system time, peak resident memory. On a shared machine the CPU times (user + system)
// are the figures to compare; wall time includes waiting for a core. Models:
// benchmark/models/make_models.sh.
#include <CGAL_sweep/IO/read_gmsh.h>
#include <CGAL_sweep/detect_sweep.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fcntl.h>
#include <iomanip>
#include <iostream>
#include <sstream>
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
  double wall = -1, user = -1, sys = -1;
  double peak_mb = -1;
  int status = -1;
  double cpu() const { return user + sys; }
};

static double tv(const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); }

// user and system CPU time of this process so far
static std::pair<double, double> cpu_now()
{
  struct rusage ru;
  getrusage(RUSAGE_SELF, &ru);
  return {tv(ru.ru_utime), tv(ru.ru_stime)};
}

static double median(std::vector<double> v)
{
  std::sort(v.begin(), v.end());
  return v.empty() ? -1 : v[v.size() / 2];
}

// the run of median CPU time (user + system) among `runs`
static Child median_run(std::vector<Child> runs)
{
  std::sort(runs.begin(), runs.end(), [](const Child& a, const Child& b) { return a.cpu() < b.cpu(); });
  Child m = runs[runs.size() / 2];
  std::vector<double> w;
  for(const Child& c : runs) w.push_back(c.wall);
  m.wall = median(w);
  return m;
}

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
  c.user = tv(ru.ru_utime);
  c.sys = tv(ru.ru_stime);
  c.peak_mb = double(ru.ru_maxrss) / 1024.0;
  c.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return c;
}

int main(int argc, char** argv)
{
  std::string gmsh = "gmsh", detect = "";
  int runs = 7;
  std::vector<std::string> files;
  for(int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if(a == "--gmsh" && i + 1 < argc) gmsh = argv[++i];
    else if(a == "--sweep-detect" && i + 1 < argc) detect = argv[++i];
    else if(a == "--runs" && i + 1 < argc) runs = (std::max)(1, std::atoi(argv[++i]));
    else files.push_back(a);
  }
  if(detect.empty()) {
    // next to this program: build/benchmark/.. /examples/sweep_detect
    std::string self = argv[0];
    std::size_t s = self.find_last_of('/');
    detect = (s == std::string::npos ? std::string(".") : self.substr(0, s)) + "/../examples/sweep_detect";
  }
  if(files.empty()) {
    std::cerr << "usage: bench_detection [--gmsh PATH] [--sweep-detect PATH] [--runs N] MODEL.msh...\n"
                 "models: sh benchmark/models/make_models.sh OUTDIR\n";
    return 2;
  }
  std::cout << std::fixed << std::setprecision(3);
  std::cout << "stages in process: wall s (user + sys CPU s); whole processes: median of " << runs
            << " alternating runs, wall / user / sys s, peak MB; ratio of CPU times (user + sys)\n";
  std::cout << "triangles  read               brep               classify+detect  | sweep_detect --json           "
               "gmsh -parse_and_exit          | CPU ratio  wall ratio  memory ratio\n";
  std::vector<std::pair<double, double>> per_tri;
  for(const std::string& f : files) {
    try {
      auto t0 = Clock::now();
      auto c0 = cpu_now();
      SW::Triangle_soup soup = SW::read_gmsh_triangle_soup(f);
      auto t1 = Clock::now();
      auto c1 = cpu_now();
      std::size_t ntri = soup.triangles.size();
      SW::Faceted_brep b = SW::build_faceted_brep(soup);
      auto t2 = Clock::now();
      auto c2 = cpu_now();
      std::vector<SW::Surface_classification> sc = SW::classify_surfaces(b);
      std::size_t sweepable = 0;
      for(SW::Index v = 0; v < b.volumes.size(); ++v) sweepable += SW::detect_sweep(b, v, sc).sweep.has_sweep();
      auto t4 = Clock::now();
      auto c4 = cpu_now();
      double total = seconds(t0, t4);
      std::vector<Child> ours, ref;
      for(int r = 0; r < runs; ++r) {
        ours.push_back(run({detect, f, "--json"}));
        ref.push_back(run({gmsh, f, "-parse_and_exit"}));
      }
      Child o = median_run(ours), g = median_run(ref);
      std::vector<double> ratios;
      for(int r = 0; r < runs; ++r) ratios.push_back(ours[r].cpu() / ref[r].cpu());
      per_tri.emplace_back(double(ntri), total);
      auto stage = [](double wall, std::pair<double, double> a, std::pair<double, double> b) {
        std::ostringstream os;
        os << std::fixed << std::setprecision(3) << wall << " (" << b.first - a.first << " + " << b.second - a.second << ")";
        return os.str();
      };
      auto proc = [](const Child& c) {
        std::ostringstream os;
        os << std::fixed << std::setprecision(3) << c.wall << " / " << c.user << " / " << c.sys << ", "
           << std::setprecision(0) << c.peak_mb << " MB";
        return os.str();
      };
      std::cout << std::setw(9) << ntri << "  " << std::setw(17) << std::left << stage(seconds(t0, t1), c0, c1) << "  "
                << std::setw(17) << stage(seconds(t1, t2), c1, c2) << "  " << std::setw(15) << stage(seconds(t2, t4), c2, c4)
                << "  | " << std::setw(28) << proc(o) << "  " << std::setw(28) << proc(g) << std::right << "  | "
                << o.cpu() / g.cpu() << "      " << o.wall / g.wall << "       " << o.peak_mb / g.peak_mb
                << (o.status != 0 ? "  (sweep_detect failed)" : "") << (g.status != 0 ? "  (gmsh failed)" : "")
                << "   [" << sweepable << " sweepable]\n";
      std::sort(ratios.begin(), ratios.end());
      std::cout << "           CPU ratio per run pair: min " << ratios.front() << ", median " << ratios[ratios.size() / 2]
                << ", max " << ratios.back() << "\n";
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
