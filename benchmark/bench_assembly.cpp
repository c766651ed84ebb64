// bench_assembly [--repeat R] MODEL.msh
// Detection and sweep grouping on a large assembly: per-volume figures, grouping against
// detection, and the parallel run (2 threads) against the serial run. Results must be identical.
// Model: gmsh benchmark/models/lattice.geo -2 -format msh41 -save_all -setnumber N 10 -o lattice_10.msh
#include <CGAL_sweep/IO/read_gmsh.h>
#include <CGAL_sweep/detect_assembly.h>
#include <CGAL_sweep/IO/write_json.h>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>

namespace SW = CGAL::Sweep;
typedef std::chrono::steady_clock Clock;
static double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

int main(int argc, char** argv)
{
  int repeat = 5;
  std::string file;
  for(int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if(a == "--repeat" && i + 1 < argc) repeat = std::atoi(argv[++i]);
    else file = a;
  }
  if(file.empty()) {
    std::cerr << "usage: bench_assembly [--repeat R] MODEL.msh\n";
    return 2;
  }
  try {
    auto t0 = Clock::now();
    SW::Faceted_brep b = SW::read_gmsh(file);
    double read = since(t0);
    std::cout << file << ": " << b.volumes.size() << " volumes, " << b.surfaces.size() << " surfaces, "
              << b.number_of_triangles() << " triangles; read + B-rep " << std::fixed << std::setprecision(3) << read
              << " s\n";
    double serial = 1e300, parallel = 1e300, grouping = 1e300, coincident = 1e300;
    std::string json1, json2;
    for(int r = 0; r < repeat; ++r) {
      auto t = Clock::now();
      SW::Detection_result d1 = SW::detect_sweeps(b, SW::parameters::number_of_threads(1));
      serial = std::min(serial, since(t));
      t = Clock::now();
      SW::Detection_result d2 = SW::detect_sweeps(b, SW::parameters::number_of_threads(2));
      parallel = std::min(parallel, since(t));
      t = Clock::now();
      SW::Sweep_grouping g1 = SW::group_sweeps(b, d1);
      grouping = std::min(grouping, since(t));
      SW::Sweep_grouping g2 = SW::group_sweeps(b, d2);
      t = Clock::now();
      std::vector<SW::Coincident_surfaces> c = SW::find_coincident_surfaces(b);
      coincident = std::min(coincident, since(t));
      if(r == 0) {
        std::ostringstream o1, o2;
        SW::write_json(o1, b, d1, &g1);
        SW::write_json(o2, b, d2, &g2);
        json1 = o1.str();
        json2 = o2.str();
        std::size_t sweepable = 0;
        for(const auto& v : d1.volumes) sweepable += v.sweep.has_sweep();
        std::cout << sweepable << " sweepable volumes in " << g1.groups.size() << " groups, " << g1.cycles.size()
                  << " cycles, " << c.size() << " touching unmerged surface pairs\n";
      }
    }
    const double nv = double(b.volumes.size());
    std::cout << std::setprecision(4);
    std::cout << "detection, 1 thread:   " << serial << " s  (" << 1e6 * serial / nv << " us per volume)\n";
    std::cout << "detection, 2 threads:  " << parallel << " s  (" << 1e6 * parallel / nv << " us per volume)\n";
    std::cout << "grouping:              " << grouping << " s  (" << 1e6 * grouping / nv << " us per volume)\n";
    std::cout << "touching-surface check:" << coincident << " s\n";
    std::cout << "detection + grouping per volume: " << 1e6 * (serial + grouping) / nv << " us (serial)\n";
    std::cout << "grouping / detection: " << std::setprecision(2) << 100.0 * grouping / serial << " %\n";
    std::cout << "speedup 2 threads / 1 thread: " << serial / parallel << "\n";
    std::cout << "parallel result identical to serial: " << (json1 == json2 ? "yes" : "NO") << "\n";
    return json1 == json2 ? 0 : 1;
  } catch(const SW::Input_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}
