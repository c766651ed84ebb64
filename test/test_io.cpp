// Readers and bad input (issue 2): every malformed file gives an Input_error that names the file
// and the line or the entity, never a crash; 200 mutated files exercise the reader and builder.
#define BOOST_TEST_MODULE io
#include <boost/test/unit_test.hpp>

#include <CGAL_sweep/IO/read_model.h>
#include <CGAL_sweep/IO/write_json.h>
#include <CGAL_sweep/build_faceted_brep.h>
#include <CGAL_sweep/detect_assembly.h>
#include <CGAL_sweep/detect_sweep.h>

#include <CGAL/Surface_mesh.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>

namespace SW = CGAL::Sweep;

namespace {

const std::string data = CGAL_SWEEP_DATA_DIR "/";

std::string slurp(const std::string& f)
{
  std::ifstream in(f, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string write_temp(const std::string& name, const std::string& text)
{
  std::string f = "cgal_sweep_test_" + name;
  std::ofstream(f, std::ios::binary) << text;
  return f;
}

// Reads `text` as an MSH file and returns the Input_error it raises (fails the test if none).
SW::Input_error read_error(const std::string& name, const std::string& text)
{
  std::string f = write_temp(name, text);
  try {
    SW::Faceted_brep b = SW::read_model(f);
    SW::detect_sweeps(b);
  } catch(const SW::Input_error& e) {
    std::remove(f.c_str());
    return e;
  }
  std::remove(f.c_str());
  BOOST_FAIL("no error for " << name);
  return SW::Input_error("");
}

std::string replace(std::string s, const std::string& from, const std::string& to)
{
  std::size_t p = s.find(from);
  BOOST_REQUIRE(p != std::string::npos);
  return s.replace(p, from.size(), to);
}

long line_of(const std::string& text, const std::string& what)
{
  std::size_t p = text.find(what);
  return 1 + long(std::count(text.begin(), text.begin() + long(p), '\n'));
}

const std::string box = slurp(data + "geo/box_blind_hole.msh");

} // namespace

BOOST_AUTO_TEST_CASE(binary_and_ascii_files_give_the_same_brep)
{
  SW::Faceted_brep a = SW::read_gmsh(data + "geo/box_blind_hole.msh");
  SW::Faceted_brep b = SW::read_gmsh(data + "geo/box_blind_hole_bin.msh");
  BOOST_TEST(a.number_of_triangles() == b.number_of_triangles());
  BOOST_TEST(a.curves.size() == b.curves.size());
  BOOST_TEST(a.vertices.size() == b.vertices.size());
  SW::Detection_result ra = SW::detect_sweeps(a), rb = SW::detect_sweeps(b);
  BOOST_TEST(ra.volumes[0].sweep == rb.volumes[0].sweep);
  for(std::size_t i = 0; i < a.curves.size(); ++i) BOOST_TEST(a.curves[i].id == b.curves[i].id);
}

BOOST_AUTO_TEST_CASE(truncated_file)
{
  std::string t = box.substr(0, box.find("$EndNodes") - 200);
  SW::Input_error e = read_error("truncated.msh", t);
  BOOST_TEST(e.file() == "cgal_sweep_test_truncated.msh");
  BOOST_TEST(e.line() == long(std::count(t.begin(), t.end(), '\n')) + 1);
  BOOST_TEST(std::string(e.what()).find("unexpected end of file while reading") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(garbled_number)
{
  // the x coordinate of node 1 (first node block) becomes a word
  std::string g = replace(box, "\n0 0 2\n", "\n0 zero 2\n");
  SW::Input_error e = read_error("garbled.msh", g);
  BOOST_TEST(e.line() == line_of(g, "0 zero 2"));
  BOOST_TEST(std::string(e.what()).find("expected a number (y), found 'zero") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(unsupported_version)
{
  SW::Input_error e = read_error("v22.msh", replace(box, "4.1 0 8", "2.2 0 8"));
  BOOST_TEST(e.line() == 2);
  BOOST_TEST(std::string(e.what()).find("unsupported MSH version 2.2") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(missing_entities)
{
  std::size_t a = box.find("$Entities"), b = box.find("$EndEntities") + 13;
  std::string m = box.substr(0, a) + box.substr(b);
  SW::Input_error e = read_error("noentities.msh", m);
  BOOST_TEST(std::string(e.what()).find("no $Entities section") != std::string::npos);
  BOOST_TEST(e.line() > 1);
}

BOOST_AUTO_TEST_CASE(unknown_element_type_and_missing_node)
{
  // the first surface block's element type 2 becomes 99
  std::size_t p = box.find("$Elements");
  std::size_t q = box.find("\n2 1 2 ", p);
  BOOST_REQUIRE(q != std::string::npos);
  std::string u = box;
  u.replace(q, 7, "\n2 1 99 ");
  SW::Input_error e = read_error("elemtype.msh", u);
  BOOST_TEST(std::string(e.what()).find("unsupported element type 99") != std::string::npos);
  BOOST_TEST(e.line() == line_of(u, "\n2 1 99 ") + 1);
}

namespace {

// the first triangle line of surface 1 (the line after the block header "2 1 2 N")
std::pair<std::size_t, std::size_t> first_triangle_line(const std::string& s)
{
  std::size_t q = s.find("\n2 1 2 ", s.find("$Elements"));
  std::size_t b = s.find('\n', q + 1) + 1;
  return {b, s.find('\n', b)};
}

} // namespace

BOOST_AUTO_TEST_CASE(degenerate_triangle)
{
  auto l = first_triangle_line(box);
  std::istringstream is(box.substr(l.first, l.second - l.first));
  long tag, a, b, c;
  is >> tag >> a >> b >> c;
  std::string d = box;
  d.replace(l.first, l.second - l.first, std::to_string(tag) + " " + std::to_string(a) + " " + std::to_string(a) +
                                           " " + std::to_string(c));
  SW::Input_error e = read_error("degenerate.msh", d);
  BOOST_TEST(std::string(e.what()).find("degenerate triangle " + std::to_string(tag) + " on surface 1") !=
             std::string::npos);
}

BOOST_AUTO_TEST_CASE(nan_coordinate)
{
  SW::Input_error e = read_error("nan.msh", replace(box, "\n0 0 2\n", "\n0 nan 2\n"));
  BOOST_TEST(std::string(e.what()).find("node 1 has a non-finite coordinate") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(open_volume)
{
  // drop one triangle of surface 1: the volume gets a hole, bounded by a curve of surface 1 only
  auto l = first_triangle_line(box);
  std::string o = box;
  o.erase(l.first, l.second - l.first + 1);
  // keep the counts consistent so that only the geometry is wrong
  std::size_t q = o.find("\n2 1 2 ", o.find("$Elements"));
  std::size_t e1 = o.find('\n', q + 1);
  std::istringstream hdr(o.substr(q + 1, e1 - q - 1));
  long d, t, ty, n;
  hdr >> d >> t >> ty >> n;
  o.replace(q + 1, e1 - q - 1, "2 1 2 " + std::to_string(n - 1));
  std::size_t h = o.find('\n', o.find("$Elements")) + 1, he = o.find('\n', h);
  std::istringstream eh(o.substr(h, he - h));
  long nb, ne, mn, mx;
  eh >> nb >> ne >> mn >> mx;
  o.replace(h, he - h, std::to_string(nb) + " " + std::to_string(ne - 1) + " " + std::to_string(mn) + " " +
                           std::to_string(mx));
  SW::Input_error e = read_error("open.msh", o);
  BOOST_TEST(std::string(e.what()).find("volume 3 is not closed: curve") != std::string::npos, e.what());
}

BOOST_AUTO_TEST_CASE(non_manifold_edge)
{
  // a triangle soup where three triangles of one surface share an edge
  SW::Triangle_soup s;
  s.source_name = "soup";
  s.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  s.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  s.triangle_surface_id = {1, 1, 1};
  try {
    SW::build_faceted_brep(s);
    BOOST_FAIL("no error");
  } catch(const SW::Input_error& e) {
    BOOST_TEST(std::string(e.what()) == "soup: non-manifold edge (nodes 1, 2): 3 triangles of surface 1 share it");
  }
  // a surface claimed by three volumes, a surface listed twice
  SW::Faceted_brep b = SW::read_gmsh(data + "geo/box.msh");
  SW::Triangle_soup t;
  t.points = b.points;
  t.triangles = b.triangles;
  for(SW::Index i = 0; i < b.triangles.size(); ++i) t.triangle_surface_id.push_back(b.surfaces[b.triangle_surface[i]].id);
  t.volumes = {{1, {1, 2, 3, 4, 5, 6}}, {2, {1, 2, 3, 4, 5, 6}}, {3, {1}}};
  BOOST_CHECK_EXCEPTION(SW::build_faceted_brep(t), SW::Input_error, [](const SW::Input_error& e) {
    return std::string(e.what()) == "surface 1 is claimed by more than two volumes (volume 3 is the third)";
  });
  t.volumes = {{7, {1, 2, 3, 4, 5, 6, 2}}};
  BOOST_CHECK_EXCEPTION(SW::build_faceted_brep(t), SW::Input_error, [](const SW::Input_error& e) {
    return std::string(e.what()) == "volume 7 lists surface 2 twice";
  });
  t.volumes = {{7, {1, 2, 3, 4, 5}}};
  BOOST_CHECK_EXCEPTION(SW::build_faceted_brep(t), SW::Input_error, [](const SW::Input_error& e) {
    return std::string(e.what()).find("volume 7 is not closed: curve") == 0;
  });
}

BOOST_AUTO_TEST_CASE(unknown_extension_and_missing_file)
{
  BOOST_CHECK_EXCEPTION(SW::read_model("model.xyz"), SW::Input_error, [](const SW::Input_error& e) {
    return std::string(e.what()) ==
           "model.xyz: unknown file extension '.xyz' (expected .msh, .step, .stp, .brep, .igs, .iges or .geo)";
  });
  BOOST_CHECK_EXCEPTION(SW::read_model("does/not/exist.msh"), SW::Input_error,
                        [](const SW::Input_error& e) { return e.file() == "does/not/exist.msh"; });
}

BOOST_AUTO_TEST_CASE(mutated_files_never_crash)
{
  // 200 deterministic mutations of a small model: byte flips, deleted and duplicated lines,
  // truncations, digit changes. Each read either succeeds (then detection runs) or throws
  // Input_error; any other exception or a crash fails the test.
  const std::string base = slurp(data + "geo/box.msh");
  std::mt19937 rng(12345);
  int ok = 0, rejected = 0;
  for(int i = 0; i < 200; ++i) {
    std::string m = base;
    int kind = i % 5;
    std::uniform_int_distribution<std::size_t> pos(0, m.size() - 1);
    if(kind == 0) {
      for(int k = 0; k < 3; ++k) m[pos(rng)] = char("0123456789 -.\n$e"[rng() % 16]);
    } else if(kind == 1) {
      std::size_t a = m.find('\n', pos(rng));
      if(a != std::string::npos) {
        std::size_t b = m.find('\n', a + 1);
        m.erase(a, (b == std::string::npos ? m.size() : b) - a);
      }
    } else if(kind == 2) {
      std::size_t a = m.find('\n', pos(rng));
      if(a != std::string::npos) {
        std::size_t b = m.find('\n', a + 1);
        m.insert(a, m.substr(a, (b == std::string::npos ? m.size() : b) - a));
      }
    } else if(kind == 3) {
      m.resize(pos(rng));
    } else {
      std::size_t p = pos(rng);
      while(p < m.size() && !std::isdigit(static_cast<unsigned char>(m[p]))) ++p;
      if(p < m.size()) m[p] = char('0' + rng() % 10);
    }
    std::string f = write_temp("mutant.msh", m);
    try {
      SW::Faceted_brep b = SW::read_gmsh(f);
      SW::Detection_result r = SW::detect_sweeps(b);
      std::ostringstream os;
      SW::write_json(os, b, r);
      ++ok;
    } catch(const SW::Input_error& e) {
      ++rejected;
      BOOST_TEST(!std::string(e.what()).empty());
    } catch(const std::exception& e) {
      BOOST_ERROR("mutant " << i << ": unexpected " << typeid(e).name() << ": " << e.what());
    }
    std::remove(f.c_str());
  }
  BOOST_TEST_MESSAGE("mutants: " << ok << " read, " << rejected << " rejected");
  BOOST_TEST(ok + rejected == 200);
  BOOST_TEST(rejected > 50);
}

#ifdef CGAL_SWEEP_USE_GMSH
BOOST_AUTO_TEST_CASE(step_import_matches_the_msh_file)
{
  // gmsh's API imports, fragments and meshes the STEP file; the B-rep has the same ids
  SW::Faceted_brep step = SW::read_model(data + "cad/mambo/B0.step");
  SW::Faceted_brep msh = SW::read_gmsh(data + "cad/mambo/msh/B0.msh");
  BOOST_TEST(step.surfaces.size() == msh.surfaces.size());
  BOOST_TEST(step.curves.size() == msh.curves.size());
  BOOST_TEST(SW::detect_sweeps(step).volumes[0].sweep == SW::detect_sweeps(msh).volumes[0].sweep);
  BOOST_CHECK_EXCEPTION(SW::read_model(data + "EXPECTED.md.step"), SW::Input_error,
                        [](const SW::Input_error& e) { return e.file() == data + "EXPECTED.md.step"; });
}

BOOST_AUTO_TEST_CASE(cad_assembly_is_fragmented_on_import)
{
  // assygen_default's .msh (meshed without fragmenting) has 24 surfaces and six touching pairs
  // (test_assembly); imported through gmsh it is fragmented: the touching faces become shared
  SW::Faceted_brep b = SW::read_model(data + "cad/meshkit/assygen_default.brep");
  BOOST_TEST(b.volumes.size() == 4u);
  BOOST_TEST(b.surfaces.size() == 18u);
  SW::Assembly_detection a = SW::detect_assembly(b);
  BOOST_TEST(a.coincident.empty());
  BOOST_TEST(a.warnings.empty());
  std::size_t shared = 0;
  std::vector<int> owners(b.surfaces.size(), 0);
  for(const auto& v : b.volumes)
    for(const auto& vs : v.surfaces) shared += ++owners[vs.surface] == 2;
  BOOST_TEST(shared == 6u);
  for(const auto& v : a.detection.volumes) BOOST_TEST(v.sweep.has_sweep());
}
#endif
