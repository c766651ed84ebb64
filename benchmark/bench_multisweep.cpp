// bench_multisweep [--gmsh PATH] [--models DIR] [--work DIR] [--sizes H1,H2,...] [--model FILE.msh]
// Multisweep: the cost of S-T imprinting against the cost of sweeping the same volume.
//
// The part (benchmark/models/multisweep_part.geo: a block with three bosses of different heights,
// two blind holes from below and a pocket; one many-to-many volume, eight caps on seven levels) is
// triangulated once by gmsh (h = 0.3), then meshed at each mesh size:
//  - "surfaces": mesh_surfaces() (interval assignment, curve meshes, linking meshes, imprinting);
//  - "imprint": imprint_volume() alone, run again on the linking meshes of the first run, in its
//    two parts (Imprint_timings): "imprinting" (the layers, the columns mapped through the slabs,
//    the arrangement and its pieces: Cai & Tautges 2014, Algorithms 1, 3, 4 and 5) and "caps"
//    (the all-quad meshes of the arrangement's faces and their nodes on every cap);
//  - "sweep": multisweep_hexahedra() (the nodes inside the pieces, the check, the repair).
// The target is that imprinting costs at most the sweep of the same volume. The one-to-one
// sweeper's time (bench_sweep_mesh) includes the meshes of the source and the target, so the
// ratio is printed both ways: imprinting / (caps + sweep), the imprinting against the meshing of
// the pieces it makes, and the stricter imprint / sweep, with the caps' meshes counted as
// imprinting. Times are the minimum of three runs.
#include <CGAL_sweep/IO/read_gmsh.h>
#include <CGAL_sweep/detect_assembly.h>
#include <CGAL_sweep/mesh_surfaces.h>
#include <CGAL_sweep/multisweep_hexahedra.h>

#include <chrono>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <vector>

namespace SW = CGAL::Sweep;
typedef std::chrono::steady_clock Clock;

#ifndef CGAL_SWEEP_BENCH_MODELS
#define CGAL_SWEEP_BENCH_MODELS "benchmark/models"
#endif

namespace {
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
} // namespace

int main(int argc, char** argv)
{
  std::string gmsh = "gmsh", models = CGAL_SWEEP_BENCH_MODELS, work = "bench_multisweep_work", model;
  std::vector<double> sizes = {0.3, 0.15, 0.1, 0.07, 0.05};
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string { return i + 1 < argc ? argv[++i] : std::string(); };
    if(a == "--gmsh") gmsh = value();
    else if(a == "--models") models = value();
    else if(a == "--work") work = value();
    else if(a == "--model") model = value();  // a triangulated .msh instead of the part (its first imprinted volume)
    else if(a == "--sizes") {
      sizes.clear();
      std::stringstream ss(value());
      for(std::string t; std::getline(ss, t, ',');) sizes.push_back(std::atof(t.c_str()));
    } else {
      std::cerr << "usage: bench_multisweep [--gmsh PATH] [--models DIR] [--work DIR] [--sizes H1,H2,...] [--model FILE.msh]\n";
      return 2;
    }
  }
  mkdir(work.c_str(), 0755);
  const std::string part = model.empty() ? work + "/multisweep_part.msh" : model;
  const std::string cmd = gmsh + " " + models + "/multisweep_part.geo -setnumber h 0.3 -2 -format msh41 -save_all -o " + part +
                          " > " + work + "/gmsh.log 2>&1";
  if(model.empty() && std::system(cmd.c_str()) != 0) {
    std::cerr << "bench_multisweep: gmsh could not triangulate the part (see " << work << "/gmsh.log)\n";
    return 1;
  }
  const SW::Faceted_brep brep = SW::read_gmsh(part);
  const SW::Assembly_detection a = SW::detect_assembly(brep);
  std::cout << "# bench_multisweep: " << part << ", " << brep.number_of_triangles() << " triangles\n"
            << std::left << std::setw(8) << "size" << std::setw(11) << "hexahedra" << std::setw(8) << "pieces" << std::setw(8)
            << "layers" << std::setw(12) << "surfaces s" << std::setw(11) << "imprint s" << std::setw(14) << "imprinting s"
            << std::setw(8) << "caps s" << std::setw(10) << "sweep s" << std::setw(24) << "imprinting/(caps+sweep)"
            << std::setw(16) << "imprint/sweep" << "min SJ\n";
  for(double h : sizes) {
    SW::Surface_meshing_options opt;
    opt.intervals.size = h;
    double t_surf = 1e300, t_imp = 1e300, t_sweep = 1e300, t_imprinting = 1e300, t_caps = 1e300;
    SW::Sweep_hexahedra_result hex;
    SW::Surface_meshing m;
    for(int rep = 0; rep < 3; ++rep) {
      auto t0 = Clock::now();
      m = SW::mesh_surfaces(brep, a, opt);
      t_surf = (std::min)(t_surf, since(t0));
      if(m.imprinted.empty()) {
        std::cerr << "bench_multisweep: size " << h << ": not imprinted: " << (m.skipped.empty() ? "" : m.skipped[0].reason) << "\n";
        return 1;
      }
      // imprinting alone, again, on the linking meshes of this run
      std::vector<std::vector<SW::Sweep_mesh::Quad>> quads(brep.surfaces.size());
      for(const auto& p : m.mesh.surfaces) quads[brep.surface_index(p.id)] = p.quads;
      const SW::Imprinted_volume& iv = m.imprinted[0];
      const SW::Index vi = brep.volume_index(iv.volume);
      const SW::Sweep_scheme& sw = a.detection.volumes[vi].sweep;
      for(int id : sw.sources) quads[brep.surface_index(id)].clear();
      for(int id : sw.targets) quads[brep.surface_index(id)].clear();
      SW::Sweep_mesh copy = m.mesh;
      t0 = Clock::now();
      SW::internal::Imprint_timings parts;
      SW::internal::imprint_volume(brep, vi, sw, m.curves, copy, quads, opt.paving, SW::internal::Arrangement_frame::FINEST_CAP_LAYER,
                                   0, {}, &parts);
      t_imp = (std::min)(t_imp, since(t0));
      t_imprinting = (std::min)(t_imprinting, parts.imprinting);
      t_caps = (std::min)(t_caps, parts.cap_meshes);
      hex = SW::Sweep_hexahedra_result();
      t0 = Clock::now();
      SW::multisweep_hexahedra(std::vector<SW::Imprinted_volume>(1, iv), m.mesh, hex);
      t_sweep = (std::min)(t_sweep, since(t0));
    }
    const SW::Volume_hexahedra& v = hex.volumes.at(0);
    std::cout << std::setw(8) << h << std::setw(11) << v.hexahedra << std::setw(8) << v.pieces << std::setw(8) << v.layers
              << std::setw(12) << std::setprecision(3) << t_surf << std::setw(11) << t_imp << std::setw(14) << t_imprinting
              << std::setw(8) << t_caps << std::setw(10) << t_sweep << std::setw(24) << t_imprinting / (t_caps + t_sweep)
              << std::setw(16) << t_imp / t_sweep << (v.meshed() ? std::to_string(v.min_scaled_jacobian()) : SW::to_string(v.status))
              << std::endl;
  }
  return 0;
}
