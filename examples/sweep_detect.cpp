// sweep_detect MODEL [--json] [--details] [--angle-tolerance DEG] [--mesh-size H] [--curvature-segments N]
// sweep_detect MODEL --volume V --source 1,2 --target 3,4 [--vertex-type SURF:VERT=end]...
//              [--curve-type CURVE=corner]... [--json]
// Detects which volumes of a CAD model can be swept, from which surfaces to which, and in which
// order an assembly's volumes are meshed; or verifies (forges) the sweep the user names.
#include <CGAL_sweep/IO/read_model.h>
#include <CGAL_sweep/IO/write_json.h>
#include <CGAL_sweep/detect_assembly.h>
#include <CGAL_sweep/verify_sweep.h>

#include <dlfcn.h>
#include <unistd.h>

#include <cctype>
#include <climits>
#include <cmath>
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

// Command-line specs (--volume, --source/--target, --vertex-type, --curve-type); each throws
// SW::Input_error with the offending spec and leaves the settings unchanged.

/// Parses a type name: end, side, corner, reversal (case-insensitive).
static SW::Angle_type parse_angle_type(const std::string& name)
{
  std::string s;
  for(char ch : name) s += char(std::tolower(static_cast<unsigned char>(ch)));
  if(s == "end") return SW::Angle_type::END;
  if(s == "side") return SW::Angle_type::SIDE;
  if(s == "corner") return SW::Angle_type::CORNER;
  if(s == "reversal") return SW::Angle_type::REVERSAL;
  throw SW::Input_error("unknown type '" + name + "' (expected end, side, corner or reversal)");
}

static int parse_id(const std::string& s, const std::string& spec, const char* what)
{
  std::size_t pos = 0;
  long x = 0;
  bool ok = !s.empty();
  try {
    x = std::stol(s, &pos);
  } catch(...) {
    ok = false;
  }
  if(!ok || pos != s.size() || x <= 0 || x > 2147483647L)
    throw SW::Input_error("'" + spec + "': " + what + " '" + s + "' is not a positive integer id");
  return int(x);
}

/// Parses a list of ids "1,2,5" (the --source / --target argument).
static std::vector<int> parse_id_list(const std::string& spec)
{
  std::vector<int> r;
  std::size_t b = 0;
  for(;;) {
    std::size_t e = spec.find(',', b);
    r.push_back(parse_id(spec.substr(b, e == std::string::npos ? std::string::npos : e - b), spec, "id"));
    if(e == std::string::npos) break;
    b = e + 1;
  }
  return r;
}

/// Parses "SURF:VERT=type" (the --vertex-type argument) into a HARD vertex type of `settings`.
/// Setting the same vertex twice to different types is an error; `settings` is unchanged on error.
static void parse_vertex_type_spec(const std::string& spec, SW::Verification_settings& settings)
{
  std::size_t colon = spec.find(':'), eq = spec.find('=');
  if(colon == std::string::npos || eq == std::string::npos || eq < colon)
    throw SW::Input_error("'" + spec + "': a vertex type is SURFACE:VERTEX=TYPE, e.g. 3:7=end");
  int s = parse_id(spec.substr(0, colon), spec, "surface");
  int v = parse_id(spec.substr(colon + 1, eq - colon - 1), spec, "vertex");
  SW::Angle_type t = parse_angle_type(spec.substr(eq + 1));
  auto it = settings.vertex_types.find(std::make_pair(s, v));
  if(it != settings.vertex_types.end() && it->second != t)
    throw SW::Input_error("contradictory hard vertex types: vertex " + std::to_string(v) + " on surface " + std::to_string(s) +
                      " is set to both " + SW::to_string(it->second) + " and " + SW::to_string(t));
  settings.vertex_types[std::make_pair(s, v)] = t;
}

/// Parses "CURVE=type" (the --curve-type argument) into a HARD curve type of `settings`.
static void parse_curve_type_spec(const std::string& spec, SW::Verification_settings& settings)
{
  std::size_t eq = spec.find('=');
  if(eq == std::string::npos) throw SW::Input_error("'" + spec + "': a curve type is CURVE=TYPE, e.g. 12=corner");
  int c = parse_id(spec.substr(0, eq), spec, "curve");
  SW::Angle_type t = parse_angle_type(spec.substr(eq + 1));
  auto it = settings.curve_types.find(c);
  if(it != settings.curve_types.end() && it->second != t)
    throw SW::Input_error("contradictory hard curve types: curve " + std::to_string(c) + " is set to both " +
                      SW::to_string(it->second) + " and " + SW::to_string(t));
  settings.curve_types[c] = t;
}


/// Parses the --volume argument: one positive id.
static int parse_volume_id(const std::string& spec)
{
  if(spec.find(',') != std::string::npos)
    throw SW::Input_error("'" + spec + "': --volume takes one volume id (verification works on one volume at a time)");
  return parse_id(spec, spec, "volume");
}

// CAD files go through a module that links gmsh, loaded only here (gmsh and OpenCASCADE cost
// about 0.1 s and 40 MB at start-up, which .msh input does not need).
static SW::Faceted_brep read_cad(const std::string& file, const SW::Cad_import_options& options,
                                  SW::Cad_import_report& report)
{
#ifdef CGAL_SWEEP_CAD_MODULE
  std::string dir = ".";
  char self[PATH_MAX];
  ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if(n > 0) {
    self[n] = '\0';
    dir = std::string(self);
    dir = dir.substr(0, dir.find_last_of('/'));
  }
  void* module = dlopen((dir + "/" + CGAL_SWEEP_CAD_MODULE).c_str(), RTLD_NOW | RTLD_LOCAL);
  if(!module) module = dlopen(CGAL_SWEEP_CAD_MODULE, RTLD_NOW | RTLD_LOCAL);
  if(!module) throw SW::Input_error(std::string("cannot load the CAD import module: ") + dlerror(), file);
  typedef int (*Import)(const char*, const SW::Cad_import_options*, SW::Triangle_soup*, SW::Cad_import_report*,
                        std::string*, long*);
  Import import = reinterpret_cast<Import>(dlsym(module, "cgal_sweep_import_cad"));
  if(!import) throw SW::Input_error("the CAD import module has no entry point", file);
  SW::Triangle_soup soup;
  std::string error;
  long line = 0;
  if(import(file.c_str(), &options, &soup, &report, &error, &line) != 0) throw SW::Input_error(error);
  return SW::build_faceted_brep(soup);
#else
  (void)options;
  (void)report;
  throw SW::Input_error("this build of sweep_detect cannot read CAD files (configure with gmsh: libgmsh-dev)", file);
#endif
}

static void usage(std::ostream& os)
{
  os << "usage: sweep_detect MODEL [--json] [--details] [--angle-tolerance DEG] [--mesh-size H]\n"
        "                    [--curvature-segments N]\n"
        "       sweep_detect MODEL --volume V --source IDS --target IDS [--vertex-type SURF:VERT=TYPE]...\n"
        "                    [--curve-type CURVE=TYPE]... [--json]\n"
        "MODEL: .msh (gmsh MSH 4.1 with $Entities), or .step/.stp/.brep/.igs/.iges/.geo (read with gmsh)\n"
        "--mesh-size, --curvature-segments (CAD input): the largest mesh size (default 5 % of the\n"
        "           bounding-box diagonal) and the segments per full circle of curvature (default 12, 0: off)\n"
        "--details: also print every surface's loops (curve, i/j direction, vertex type and angle)\n"
        "           and every curve's type per volume\n"
        "--volume/--source/--target: verify the sweep of volume V from the given surfaces (comma lists);\n"
        "           --vertex-type and --curve-type fix types by hand (end, side, corner, reversal: hard)\n";
}

int main(int argc, char** argv)
{
  std::string file = CGAL_SWEEP_DATA_DIR "/geo/box_blind_hole.msh";
  SW::Cad_import_options cad;
  bool json = false, details = false;
  double tolerance = SW::default_angle_tolerance;
  int volume = 0;
  std::vector<int> sources, targets;
  SW::Verification_settings settings;
  try {
    for(int i = 1; i < argc; ++i) {
      std::string a = argv[i];
      auto value = [&]() -> std::string {
        if(i + 1 >= argc) throw SW::Input_error("option " + a + " needs a value");
        return argv[++i];
      };
      if(a == "--json") json = true;
      else if(a == "--details") details = true;
      else if(a == "--angle-tolerance") {
        std::string v = value();
        char* end = nullptr;
        tolerance = std::strtod(v.c_str(), &end);
        if(*end != '\0' || !(tolerance > 0 && tolerance <= 45))
          throw SW::Input_error("--angle-tolerance needs a number of degrees in (0, 45], not '" + v + "'");
      } else if(a == "--mesh-size") {
        std::string v = value();
        char* end = nullptr;
        cad.mesh_size = std::strtod(v.c_str(), &end);
        if(*end != '\0' || !(cad.mesh_size > 0) || !std::isfinite(cad.mesh_size))
          throw SW::Input_error("--mesh-size needs a positive length, not '" + v + "'");
      } else if(a == "--curvature-segments") {
        std::string v = value();
        char* end = nullptr;
        long n = std::strtol(v.c_str(), &end, 10);
        if(*end != '\0' || n < 0 || n > 1000)
          throw SW::Input_error("--curvature-segments needs an integer in [0, 1000], not '" + v + "'");
        cad.curvature_segments = int(n);
      } else if(a == "--volume") volume = parse_volume_id(value());
      else if(a == "--source") sources = parse_id_list(value());
      else if(a == "--target") targets = parse_id_list(value());
      else if(a == "--vertex-type") parse_vertex_type_spec(value(), settings);
      else if(a == "--curve-type") parse_curve_type_spec(value(), settings);
      else if(a == "-h" || a == "--help") {
        usage(std::cout);
        return 0;
      } else if(!a.empty() && a[0] == '-') throw SW::Input_error("unknown option " + a);
      else file = a;
    }
    if((volume != 0 || !sources.empty() || !targets.empty()) && (volume == 0 || sources.empty() || targets.empty()))
      throw SW::Input_error("verification needs --volume, --source and --target together");
  } catch(const SW::Input_error& e) {
    std::cerr << "sweep_detect: " << e.what() << "\n";
    usage(std::cerr);
    return 2;
  }
  try {
    SW::Cad_import_report report;
    const bool is_cad = SW::is_cad_file(file);
    SW::Faceted_brep brep = is_cad ? read_cad(file, cad, report) : SW::read_model(file);
    for(const std::string& l : report.log) std::cerr << "sweep_detect: " << l << "\n";
    const auto np = SW::parameters::angle_tolerance(tolerance);
    if(volume != 0) {
      SW::Index v = brep.volume_index(volume);
      if(v == SW::invalid_index) throw SW::Input_error("the model has no volume " + std::to_string(volume), file);
      if(!brep.volumes[v].defects.empty()) {  // the model was read; this volume cannot be swept
        std::cerr << "sweep_detect: volume " << volume << " cannot be verified: " << brep.volume_defect_reason(v) << "\n";
        return 4;
      }
      SW::Verification_result r = SW::verify_sweep(brep, v, sources, targets, settings, np);
      if(json) std::cout << "{\"volumes\":[" << SW::to_json(r) << "]}\n";
      else {
        std::cout << r.sweep << "\n";
        for(const auto& c : r.curve_types)
          std::cout << "  curve " << c.curve << ": " << SW::to_string(c.type) << " (" << SW::to_string(c.firmness) << ")\n";
        for(const auto& t : r.vertex_types)
          std::cout << "  surface " << t.surface << " vertex " << t.vertex << ": " << SW::to_string(t.type) << " ("
                    << SW::to_string(t.firmness) << ")\n";
      }
      return r.ok ? 0 : 4;
    }
    SW::Assembly_detection a = SW::detect_assembly(brep, np);
    const SW::Detection_result& r = a.detection;
    for(const SW::Faceted_brep::Defect& d : brep.defects) std::cerr << "sweep_detect: warning: " << d.message << "\n";
    for(const std::string& w : a.warnings) std::cerr << "sweep_detect: warning: " << w << "\n";
    if(json) {
      SW::write_json(std::cout, brep, a, is_cad ? &report : nullptr);
      return 0;
    }
    std::cout << file << ": " << brep.volumes.size() << " volume(s), " << brep.surfaces.size() << " surfaces, "
              << brep.curves.size() << " curves, " << brep.vertices.size() << " vertices, "
              << brep.number_of_triangles() << " triangles\n\n";
    std::cout << std::left << std::setw(7) << "volume" << std::setw(14) << "scheme" << std::setw(14) << "variety"
              << std::setw(16) << "sources" << std::setw(16) << "targets" << "linking\n";
    for(const SW::Volume_detection& vd : r.volumes) {
      const SW::Sweep_scheme& s = vd.sweep;
      std::cout << std::setw(7) << s.volume << std::setw(14)
                << (std::string(SW::to_string(s.scheme)) + (s.forged ? "(forged)" : "")) << std::setw(14)
                << SW::to_string(s.variety) << std::setw(15) << ids(s.sources) << " " << std::setw(15)
                << ids(s.targets) << " " << ids(s.linking) << "\n";
      if(!s.reason.empty()) std::cout << "       reason: " << s.reason << "\n";
      if(vd.suggestion.has_sweep())
        std::cout << "       suggestion (forged, not accepted): " << SW::to_string(vd.suggestion.variety)
                  << " sources " << ids(vd.suggestion.sources) << " targets " << ids(vd.suggestion.targets) << " linking "
                  << ids(vd.suggestion.linking) << ", " << vd.adjusted_types.size() << " type(s) adjusted\n";
      else if(s.forged)
        std::cout << "       forged: " << vd.adjusted_types.size()
                  << " type(s) adjusted by sweep verification, accepted by the geometric test\n";
    }
    if(brep.volumes.size() > 1) {
      std::cout << "\nsweep groups (meshing order; independent groups can be meshed concurrently)\n";
      for(std::size_t g = 0; g < a.grouping.groups.size(); ++g)
        std::cout << "  group " << g + 1 << ": " << ids(a.grouping.groups[g].order) << "\n";
      if(!a.grouping.not_sweepable.empty()) std::cout << "  not sweepable: " << ids(a.grouping.not_sweepable) << "\n";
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
            std::cout << "  [v" << brep.vertices[v.vertex].id << " " << SW::to_string(v.type) << " " << std::fixed
                      << std::setprecision(1) << v.angle << "] c" << brep.curves[uses[k].curve].id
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
                    << "] surfaces " << brep.surfaces[c.surfaces[0]].id << "," << brep.surfaces[c.surfaces[1]].id << "\n";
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
