// sweep_mesh MODEL -o OUT.msh|OUT.vtu [--size H] [--intervals CURVE=N]... [--surfaces-only] [--json]
//            [--method harmonic|least-squares] [--threads N] [--min-quality Q] [--quiet]
// Meshes the surfaces of every one-to-one sweepable volume of a model with quadrilaterals, ready
// to be swept: interval assignment, curve meshes, structured linking surfaces, all-quad sources,
// targets morphed from the sources; then, unless --surfaces-only, sweeps them into hexahedra
// (sweep_hexahedra.h): every volume it can mesh, the others listed with their reason.
// Writes gmsh MSH 4.1 or VTU (by the extension of OUT).
// Exit status: 0 when the model was read (volumes that cannot be meshed are listed), 1 for bad
// input (unreadable model, infeasible interval counts are NOT an error: they are reported), 2 for
// a bad command line.
#include <CGAL_sweep/IO/read_model.h>
#include <CGAL_sweep/IO/write_gmsh_mesh.h>
#include <CGAL_sweep/IO/write_vtu.h>
#include <CGAL_sweep/composite_sliver_caps.h>
#include <CGAL_sweep/detect_assembly.h>
#include <CGAL_sweep/mesh_surfaces.h>
#include <CGAL_sweep/multisweep_hexahedra.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <thread>
#include <string>

namespace SW = CGAL::Sweep;

static void usage(std::ostream& os)
{
  os << "usage: sweep_mesh MODEL -o OUT.msh|OUT.vtu [--size H] [--intervals CURVE=N]... [--surfaces-only] [--json]\n"
        "  MODEL            .msh (gmsh MSH 4.1 with $Entities) or, with gmsh, .step/.stp/.brep/.igs/.iges/.geo\n"
        "  -o FILE          output mesh: .msh (gmsh MSH 4.1 ASCII) or .vtu (ParaView)\n"
        "  --size H         target mesh size (default: bounding-box diagonal / 20)\n"
        "  --intervals C=N  hard interval count N on curve C (repeatable)\n"
        "  --surfaces-only  write the quadrilaterals of the surfaces only\n"
        "  --json           print the result as JSON (every curve's interval count)\n"
        "  --method M       interior nodes of the sweep layers: harmonic (default) or least-squares\n"
        "  --threads N      threads for the surfaces and the sweeps (default: all cores; the output does not depend on it)\n"
        "  --min-quality Q  smallest accepted scaled Jacobian of a hexahedron (default 0: valid)\n"
        "  --quiet          no progress on stderr\n"
        "  --timings        seconds per stage on stderr (read, detect, surfaces, hexahedra, write)\n";
}

int main(int argc, char** argv)
{
  std::string file, out;
  bool json = false, surfaces_only = false, quiet = false, timings = false;
  SW::Sweep_placement method = SW::Sweep_placement::HARMONIC;
  unsigned threads = 0;
  double min_quality = 0;
  SW::Surface_meshing_options opt;
  try {
    for(int i = 1; i < argc; ++i) {
      std::string a = argv[i];
      auto value = [&]() -> std::string {
        if(i + 1 >= argc) throw SW::Input_error("option " + a + " needs a value");
        return argv[++i];
      };
      if(a == "--json") json = true;
      else if(a == "--surfaces-only") surfaces_only = true;
      else if(a == "-o") out = value();
      else if(a == "--quiet") quiet = true;
      else if(a == "--timings") timings = true;
      else if(a == "--method") {
        const std::string v = value();
        if(v == "harmonic") method = SW::Sweep_placement::HARMONIC;
        else if(v == "least-squares") method = SW::Sweep_placement::LEAST_SQUARES;
        else throw SW::Input_error("--method needs harmonic or least-squares, not '" + v + "'");
      } else if(a == "--threads") {
        const std::string v = value();
        char* end = nullptr;
        const long t = std::strtol(v.c_str(), &end, 10);
        if(*end != '\0' || t < 1 || t > 1024) throw SW::Input_error("--threads needs a count from 1 to 1024, not '" + v + "'");
        threads = unsigned(t);
      } else if(a == "--min-quality") {
        const std::string v = value();
        char* end = nullptr;
        min_quality = std::strtod(v.c_str(), &end);
        if(*end != '\0' || !(min_quality >= 0 && min_quality < 1))
          throw SW::Input_error("--min-quality needs a number in [0, 1), not '" + v + "'");
      }
      else if(a == "--size") {
        std::string v = value();
        char* end = nullptr;
        opt.intervals.size = std::strtod(v.c_str(), &end);
        if(*end != '\0' || !(opt.intervals.size > 0)) throw SW::Input_error("--size needs a positive number, not '" + v + "'");
      } else if(a == "--intervals") {
        std::string v = value();
        std::size_t eq = v.find('=');
        char *e1 = nullptr, *e2 = nullptr;
        long c = eq == std::string::npos ? 0 : std::strtol(v.substr(0, eq).c_str(), &e1, 10);
        long n = eq == std::string::npos ? 0 : std::strtol(v.substr(eq + 1).c_str(), &e2, 10);
        if(eq == std::string::npos || eq == 0 || *e1 != '\0' || *e2 != '\0' || n < 1)
          throw SW::Input_error("--intervals needs CURVE=N with N >= 1, not '" + v + "'");
        opt.intervals.hard_counts[int(c)] = int(n);
      } else if(a == "-h" || a == "--help") {
        usage(std::cout);
        return 0;
      } else if(!a.empty() && a[0] == '-') throw SW::Input_error("unknown option " + a);
      else if(file.empty()) file = a;
      else throw SW::Input_error("more than one model: '" + file + "' and '" + a + "'");
    }
    if(file.empty()) throw SW::Input_error("no model given");
    if(out.empty()) throw SW::Input_error("no output file given (-o OUT.msh or OUT.vtu)");
    const std::string e = SW::file_extension(out);
    if(e != ".msh" && e != ".vtu") throw SW::Input_error("the output must end in .msh or .vtu, not '" + out + "'");
  } catch(const SW::Input_error& e) {
    std::cerr << "sweep_mesh: " << e.what() << "\n";
    usage(std::cerr);
    return 2;
  }
  try {
    auto clock = std::chrono::steady_clock::now();
    auto stage = [&](const char* name) {
      const auto now = std::chrono::steady_clock::now();
      if(timings) std::cerr << "sweep_mesh: time " << name << " " << std::chrono::duration<double>(now - clock).count() << " s\n";
      clock = now;
    };
    SW::Faceted_brep brep = SW::read_model(file);
    stage("read");
    for(const auto& h : opt.intervals.hard_counts)
      if(brep.curve_index(h.first) == SW::invalid_index)
        throw SW::Input_error("--intervals: the model has no curve " + std::to_string(h.first), file);
    SW::Assembly_detection a = SW::detect_assembly(brep);
    opt.paving.number_of_threads = threads;  // 0: all cores
    // Caps split off as slivers are meshed together with their neighbour cap
    // (composite_sliver_caps.h): `brep` and `a` become the composite model, `composites.original`
    // keeps the user's, and the mesh is given back to its surfaces before it is written.
    // mesh_model(): the surfaces and hexahedra of the model in `b`, detected in `d`.
    SW::Composite_caps composites;
    SW::Surface_meshing m;
    SW::Sweep_hexahedra_result hex;
    auto mesh_model = [&](SW::Faceted_brep& b, SW::Assembly_detection& d, SW::Surface_meshing& ms, SW::Sweep_hexahedra_result& hx) {
      SW::Surface_meshing_options o = opt;
      for(auto h = o.intervals.hard_counts.begin(); h != o.intervals.hard_counts.end();)
        if(b.curve_index(h->first) == SW::invalid_index) h = o.intervals.hard_counts.erase(h);  // warned below
        else ++h;
      ms = SW::mesh_surfaces(b, d, o);
      stage("surfaces");
      // Hexahedra: every one-to-one volume whose surfaces are meshed, in sweep-group order.
      hx = SW::Sweep_hexahedra_result();
      if(surfaces_only) return;
      std::mutex progress_mutex;
      const std::size_t total_quads = ms.mesh.number_of_quads();
      SW::Sweep_progress progress;
      if(!quiet && total_quads > 20000)  // long runs only: one line per volume and every tenth layer
        progress = [&](int v, std::size_t k, std::size_t n) {
          std::lock_guard<std::mutex> lock(progress_mutex);
          if(k == 0) std::cerr << "sweep_mesh: volume " << v << ": sweeping " << n << " layers\n";
          else if(k == n) std::cerr << "sweep_mesh: volume " << v << ": done\n";
          else if(k % 10 == 0) std::cerr << "sweep_mesh: volume " << v << ": layer " << k << " of " << n << "\n";
        };
      const unsigned nt = threads ? threads : (std::max)(1u, std::thread::hardware_concurrency());
      hx = SW::sweep_hexahedra(b, d, ms.mesh,
                               SW::parameters::sweep_placement(method, SW::parameters::number_of_threads(nt,
                                 SW::parameters::quality_threshold(min_quality, SW::parameters::sweep_progress(progress)))));
      // many-to-one and many-to-many volumes: their imprinted pieces
      SW::multisweep_hexahedra(ms.imprinted, ms.mesh, hx, SW::parameters::quality_threshold(min_quality));
      stage("hexahedra");
    };
    const SW::Assembly_detection user_detection = a;
    composites = SW::composite_sliver_caps(brep, a);
    stage("detect");
    mesh_model(brep, a, m, hex);
    // Volumes with a sweep that were not meshed: once more with their caps joined where they meet
    // tangentially too (a block with rounded edges: its top, fillets and corner patches are one
    // cap), kept where that meshes more volumes.
    {
      SW::Composite_options tangent;
      for(const auto& k : m.skipped)
        if(a.detection.volumes[brep.volume_index(k.volume)].sweep.has_sweep()) tangent.tangent_volumes.push_back(k.volume);
      for(const SW::Volume_hexahedra& v : hex.volumes)
        if(!v.meshed() && v.status != SW::Hex_status::NOT_SWEEPABLE &&
           std::find(tangent.tangent_volumes.begin(), tangent.tangent_volumes.end(), v.volume) == tangent.tangent_volumes.end())
          tangent.tangent_volumes.push_back(v.volume);
      if(!tangent.tangent_volumes.empty()) {
        SW::Faceted_brep b2 = composites.empty() ? brep : composites.original;
        SW::Assembly_detection d2 = user_detection;
        SW::Composite_caps c2 = SW::composite_sliver_caps(b2, d2, tangent);
        bool joined = false;
        for(const auto& cs : c2.composites) joined = joined || cs.tangent;
        SW::Surface_meshing m2;
        SW::Sweep_hexahedra_result hex2;
        if(joined) mesh_model(b2, d2, m2, hex2);
        // kept where it meshes more volumes and every volume the first mesh had
        bool better = surfaces_only ? m2.skipped.size() < m.skipped.size() : hex2.number_meshed() > hex.number_meshed();
        if(joined && better && !surfaces_only)
          for(const SW::Volume_hexahedra& v : hex.volumes) {
            const SW::Volume_hexahedra* w = hex2.volume(v.volume);
            better = better && (!v.meshed() || (w && w->meshed()));
          }
        if(joined && better) {
          brep = std::move(b2);
          a = std::move(d2);
          composites = std::move(c2);
          m = std::move(m2);
          hex = std::move(hex2);
        }
      }
    }
    for(const auto& h : opt.intervals.hard_counts)
      if(brep.curve_index(h.first) == SW::invalid_index)
        std::cerr << "sweep_mesh: warning: --intervals: curve " << h.first << " is inside a composite surface and has no mesh\n";
    for(const std::string& w : a.warnings) std::cerr << "sweep_mesh: warning: " << w << "\n";
    for(const std::string& w : m.warnings) std::cerr << "sweep_mesh: warning: " << w << "\n";
    SW::restore_composite_surfaces(composites, m.mesh);
    if(SW::file_extension(out) == ".vtu") SW::write_vtu(out, m.mesh);
    else SW::write_gmsh_mesh(out, composites.empty() ? brep : composites.original, m.mesh);
    stage("write");
    if(json) {
      std::cout << "{\"model\":\"" << file << "\",\"size\":" << m.intervals.size
                << ",\"intervals_feasible\":" << (m.intervals.feasible ? "true" : "false");
      if(!m.intervals.feasible) {
        std::string msg;
        for(char c : m.intervals.message) msg += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
        std::cout << ",\"intervals_message\":\"" << msg << "\"";
      }
      std::cout << ",\"composites\":[";
      for(std::size_t k = 0; k < composites.composites.size(); ++k) {
        const SW::Composite_surface& c = composites.composites[k];
        auto list = [](const std::vector<int>& ids) {
          std::string r;
          for(int id : ids) r += (r.empty() ? "" : ",") + std::to_string(id);
          return "[" + r + "]";
        };
        std::cout << (k ? "," : "") << "{\"id\":" << c.id << ",\"members\":" << list(c.members)
                  << ",\"curves\":" << list(c.curves) << ",\"sliver_angle\":" << c.sliver_angle
                  << ",\"tangent\":" << (c.tangent ? "true" : "false") << "}";
      }
      std::cout << "],\"curves\":[";
      for(std::size_t c = 0; c < brep.curves.size(); ++c)
        std::cout << (c ? "," : "") << "{\"id\":" << brep.curves[c].id << ",\"intervals\":" << m.intervals.curve_intervals[c]
                  << ",\"length\":" << m.intervals.curve_lengths[c] << "}";
      std::cout << "],\"surfaces\":[";
      for(std::size_t k = 0; k < m.surfaces.size(); ++k) {
        const auto& s = m.surfaces[k];
        std::cout << (k ? "," : "") << "{\"id\":" << s.surface << ",\"volume\":" << s.volume << ",\"method\":\""
                  << SW::to_string(s.method) << "\",\"meshed\":" << (s.meshed ? "true" : "false") << ",\"quads\":" << s.quads
                  << ",\"min_scaled_jacobian\":" << s.min_scaled_jacobian << "}";
      }
      std::cout << "],\"volumes\":[";
      for(std::size_t k = 0; k < m.volumes.size(); ++k)
        std::cout << (k ? "," : "") << "{\"id\":" << m.volumes[k].volume << ",\"source\":" << m.volumes[k].source
                  << ",\"target\":" << m.volumes[k].target << ",\"layers\":" << m.volumes[k].layers << "}";
      std::cout << "],\"skipped\":[";
      for(std::size_t k = 0; k < m.skipped.size(); ++k) {
        std::string msg;
        for(char c : m.skipped[k].reason) msg += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
        std::cout << (k ? "," : "") << "{\"id\":" << m.skipped[k].volume << ",\"reason\":\"" << msg << "\"}";
      }
      if(!surfaces_only) {
        std::cout << "],\"hexahedra\":[";
        for(std::size_t k = 0; k < hex.volumes.size(); ++k) {
          const SW::Volume_hexahedra& v = hex.volumes[k];
          std::string msg;
          for(char c : v.reason) msg += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
          std::cout << (k ? "," : "") << "{\"id\":" << v.volume << ",\"status\":\"" << SW::to_string(v.status)
                    << "\",\"hexahedra\":" << v.hexahedra << ",\"layers\":" << v.layers
                    << ",\"min_scaled_jacobian\":" << v.min_scaled_jacobian() << ",\"mean_scaled_jacobian\":"
                    << v.mean_scaled_jacobian() << ",\"repaired_nodes\":" << v.repaired_nodes << ",\"pieces\":" << v.pieces
                    << ",\"reason\":\"" << msg << "\"}";
        }
      }
      std::cout << "],\"nodes\":" << m.mesh.number_of_nodes() << ",\"quads\":" << m.mesh.number_of_quads()
                << ",\"hexahedra_total\":" << m.mesh.number_of_hexahedra() << "}\n";
      return 0;
    }
    std::cout << file << ": size " << m.intervals.size << ", " << brep.curves.size() << " curves, "
              << m.mesh.number_of_nodes() << " nodes, " << m.mesh.number_of_quads() << " quads -> " << out << "\n";
    if(!m.intervals.feasible) std::cout << "interval assignment: " << m.intervals.message << "\n";
    for(const auto& c : composites.composites) {
      std::cout << "composite surface " << c.id << ": surfaces";
      for(int id : c.members) std::cout << " " << id;
      const auto precision = std::cout.precision(3);
      std::cout << " meshed as one (";
      if(c.sliver_angle < 360) std::cout << "a sliver corner of " << c.sliver_angle << " degrees between them";
      if(c.tangent) std::cout << (c.sliver_angle < 360 ? ", " : "") << "tangent caps of a volume not meshed without";
      std::cout << "; curves";
      std::cout.precision(precision);
      for(int id : c.curves) std::cout << " " << id;
      std::cout << " not meshed)\n";
    }
    std::cout << "\n" << std::left << std::setw(9) << "surface" << std::setw(8) << "volume" << std::setw(10) << "scheme"
              << std::setw(9) << "quads" << "min scaled Jacobian\n";
    for(const auto& s : m.surfaces) {
      std::cout << std::setw(9) << s.surface << std::setw(8) << s.volume << std::setw(10) << SW::to_string(s.method);
      if(s.meshed) std::cout << std::setw(9) << s.quads << std::fixed << std::setprecision(3) << s.min_scaled_jacobian << "\n";
      else std::cout << "not meshed: " << s.reason << "\n";
      std::cout.unsetf(std::ios::fixed);
    }
    for(const auto& v : m.volumes)
      std::cout << "volume " << v.volume << ": source " << v.source << " -> target " << v.target << ", " << v.layers << " layers\n";
    for(const auto& v : m.imprinted) {
      std::cout << "volume " << v.volume << ": multisweep, " << v.cap_layers.size() << " caps on "
                << v.transitions.size() << " layers, imprinted into " << v.number_of_pieces() << " one-to-one pieces, "
                << v.layers << " layers; caps split by imprints:";
      for(int id : v.imprinted_surfaces) std::cout << " " << id;
      std::cout << (v.imprinted_surfaces.empty() ? " none\n" : "\n");
    }
    for(const auto& v : m.skipped) std::cout << "volume " << v.volume << " skipped: " << v.reason << "\n";
    if(!surfaces_only) {
      std::cout << "\n" << hex.number_meshed() << " of " << hex.volumes.size() << " volumes swept into " << hex.hexahedra
                << " hexahedra (" << SW::to_string(method) << " placement)\n"
                << std::setw(8) << "volume" << std::setw(18) << "status" << std::setw(11) << "hexahedra" << std::setw(8)
                << "layers" << std::setw(9) << "min SJ" << std::setw(9) << "mean SJ" << "\n";
      for(const SW::Volume_hexahedra& v : hex.volumes) {
        std::cout << std::setw(8) << v.volume << std::setw(18) << SW::to_string(v.status) << std::setw(11) << v.hexahedra
                  << std::setw(8) << v.layers;
        if(v.quality.count)
          std::cout << std::fixed << std::setprecision(3) << std::setw(9) << v.min_scaled_jacobian() << std::setw(9)
                    << v.mean_scaled_jacobian();
        std::cout.unsetf(std::ios::fixed);
        if(!v.meshed()) {
          std::cout << "  " << v.reason;
          if(v.status == SW::Hex_status::NO_SURFACE_MESH || v.status == SW::Hex_status::MULTISWEEP)
            for(const auto& k : m.skipped)
              if(k.volume == v.volume) std::cout << " (surfaces: " << k.reason << ")";
        }
        else {
          // a multisweep's pieces, and what the repair did (node moves; the hexahedra inverted or
          // below the check's threshold before it, where there were any)
          std::string note;
          if(v.pieces) note = "multisweep: " + std::to_string(v.pieces) + " one-to-one pieces";
          if(v.repaired_nodes) {
            note += (note.empty() ? "" : "; ") + std::string("repair: ") + std::to_string(v.repaired_nodes) + " node moves";
            if(v.inverted_before_repair) note += ", " + std::to_string(v.inverted_before_repair) + " hexahedra inverted or below the threshold before it";
          }
          if(!note.empty()) std::cout << "  (" << note << ")";
        }
        std::cout << "\n";
      }
      if(hex.quality.count) {
        std::cout << "scaled Jacobian of the hexahedra:\n";
        SW::write_histogram(std::cout, hex.quality);
      }
    }
    return 0;
  } catch(const SW::Input_error& e) {
    std::cerr << "sweep_mesh: error: " << e.what() << "\n";
    return 1;
  } catch(const std::exception& e) {
    std::cerr << "sweep_mesh: internal error: " << e.what() << "\n";
    return 1;
  }
}
