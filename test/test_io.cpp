// Readers and bad input: every malformed file gives an Input_error that names the file and the
// line or the entity, never a crash; 200 mutated files exercise the reader and builder. Defects of
// the triangulation are local: they reject the volumes of the defective surface, and repairs
// (re-oriented triangles) change nothing else.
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
  // a local defect: surface 1 is rejected, and with it the volume it bounds
  std::string f = write_temp("degenerate.msh", d);
  SW::Faceted_brep br = SW::read_gmsh(f);
  std::remove(f.c_str());
  BOOST_REQUIRE(br.defects.size() == 1u);
  BOOST_TEST(int(br.defects[0].kind) == int(SW::Faceted_brep::Defect_kind::ZERO_AREA_TRIANGLE));
  BOOST_TEST(br.surfaces[br.defects[0].surface].id == 1);
  BOOST_TEST(br.defects[0].message == "surface 1: degenerate triangle " + std::to_string(tag) +
                                         " (a node is repeated); re-mesh finer");
  BOOST_TEST(br.defects[0].nodes == (std::vector<long>{a, a, c}));
  SW::Detection_result r = SW::detect_sweeps(br);
  BOOST_TEST(r.volumes[0].sweep.scheme == SW::Volume_scheme::NOT_SWEEPABLE);
  BOOST_TEST(r.volumes[0].sweep.reason == br.defects[0].message);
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
  // a local defect of volume 3 (the only one here), named by the curve that bounds one surface
  std::string f = write_temp("open.msh", o);
  SW::Faceted_brep b = SW::read_gmsh(f);
  std::remove(f.c_str());
  BOOST_REQUIRE(b.defects.size() == 1u);
  BOOST_TEST(int(b.defects[0].kind) == int(SW::Faceted_brep::Defect_kind::OPEN_VOLUME));
  BOOST_TEST(b.defects[0].message.find("volume 3 is not closed: curve") == 0, b.defects[0].message);
  BOOST_TEST(b.volumes[0].defects == std::vector<SW::Index>{0});
  BOOST_TEST(SW::detect_sweeps(b).volumes[0].sweep.reason == b.defects[0].message);
}

BOOST_AUTO_TEST_CASE(non_manifold_edge)
{
  // a triangle soup where three triangles of one surface share an edge
  SW::Triangle_soup s;
  s.source_name = "soup";
  s.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}};
  s.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  s.triangle_surface_id = {1, 1, 1};
  SW::Faceted_brep nm = SW::build_faceted_brep(s);
  BOOST_REQUIRE(nm.defects.size() == 1u);
  BOOST_TEST(nm.defects[0].message ==
             "surface 1: non-manifold edge (nodes 1, 2): 3 of its triangles share it (the triangulation folds onto "
             "itself); re-mesh finer");
  BOOST_TEST(nm.surfaces[0].defective);
  BOOST_TEST(nm.surfaces[0].loops.empty());
  BOOST_REQUIRE(nm.volumes.size() == 1u);
  BOOST_TEST(nm.volumes[0].defects == std::vector<SW::Index>{0});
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
  t.volumes = {{7, {1, 2, 3, 4, 5}}, {8, {1, 2, 3, 4, 5, 6, 9}}};
  SW::Faceted_brep open = SW::build_faceted_brep(t);
  BOOST_REQUIRE(open.defects.size() == 2u);
  BOOST_TEST(open.defects[1].message == "volume 8: surface 9 has no triangles (it was not meshed); re-mesh finer");
  BOOST_TEST(open.volume_defect_reason(0).find("volume 7 is not closed: curve") == 0);
  BOOST_TEST(open.volume_defect_reason(1) == open.defects[1].message);
}

namespace {

// The five-volume conformal model of gmsh's examples/boolean/extrude.geo (volumes 1-5, surface 22
// shared by volumes 3 and 4, surface 27 the target of volume 5 only).
const std::string extrude = data + "cad/gmsh/msh/examples/boolean/extrude.msh";

// Indices of the soup's triangles on surface `id`, and a node inside that surface (on no other).
std::vector<SW::Index> triangles_of(const SW::Triangle_soup& s, int id)
{
  std::vector<SW::Index> r;
  for(SW::Index t = 0; t < s.triangles.size(); ++t)
    if(s.triangle_surface_id[t] == id) r.push_back(t);
  return r;
}
SW::Node_index interior_node(const SW::Triangle_soup& s, int id)
{
  std::vector<int> owner(s.points.size(), 0);  // 0 unseen, the surface id, -1 several surfaces
  for(SW::Index t = 0; t < s.triangles.size(); ++t)
    for(SW::Node_index n : s.triangles[t]) owner[n] = (owner[n] == 0 || owner[n] == s.triangle_surface_id[t]) ? s.triangle_surface_id[t] : -1;
  for(const auto& ce : s.curve_edges) owner[ce.first[0]] = owner[ce.first[1]] = -1;
  for(SW::Node_index n = 0; n < owner.size(); ++n)
    if(owner[n] == id) return n;
  BOOST_FAIL("surface " << id << " has no interior node");
  return 0;
}

// Detection of every volume except `rejected` must be exactly that of the clean model; the
// rejected ones must name the defective surface and the defect.
void check_local_rejection(const SW::Faceted_brep& b, const std::vector<int>& rejected, const std::string& surface,
                           const std::string& defect)
{
  static const SW::Detection_result clean = SW::detect_sweeps(SW::read_gmsh(extrude));
  SW::Detection_result r = SW::detect_sweeps(b);
  BOOST_REQUIRE(r.volumes.size() == 5u);
  for(std::size_t v = 0; v < 5; ++v) {
    const SW::Sweep_scheme& s = r.volumes[v].sweep;
    if(std::find(rejected.begin(), rejected.end(), s.volume) != rejected.end()) {
      BOOST_TEST(s.scheme == SW::Volume_scheme::NOT_SWEEPABLE);
      BOOST_TEST(s.reason.find("surface " + surface + ": " + defect) == 0, s.reason);
      BOOST_TEST(s.reason.find("re-mesh finer") != std::string::npos);
    } else {
      BOOST_TEST(s == clean.volumes[v].sweep, "volume " << s.volume);
      BOOST_TEST(s.has_sweep());
    }
  }
  // the defects are also warnings of the JSON output
  std::ostringstream os;
  SW::write_json(os, b, SW::detect_assembly(b));
  BOOST_TEST(os.str().find("\"warnings\":[\n  \"surface " + surface + ": " + defect) != std::string::npos);
}

} // namespace

BOOST_AUTO_TEST_CASE(a_folded_surface_rejects_only_its_volume)
{
  // reflect an interior node of surface 27 across the opposite edge of one of its triangles:
  // that triangle folds over onto its neighbour
  SW::Triangle_soup s = SW::read_gmsh_triangle_soup(extrude);
  SW::Node_index n = interior_node(s, 27);
  for(SW::Index t : triangles_of(s, 27)) {
    const auto& tr = s.triangles[t];
    int k = tr[0] == n ? 0 : tr[1] == n ? 1 : tr[2] == n ? 2 : -1;
    if(k < 0) continue;
    const auto &a = s.points[tr[(k + 1) % 3]], &c = s.points[tr[(k + 2) % 3]];
    const auto ab = c - a;
    const auto foot = a + ab * (((s.points[n] - a) * ab) / ab.squared_length());
    s.points[n] = foot + (foot - s.points[n]);
    break;
  }
  SW::Faceted_brep b = SW::build_faceted_brep(s);
  BOOST_REQUIRE(b.defects.size() == 1u);
  BOOST_TEST(int(b.defects[0].kind) == int(SW::Faceted_brep::Defect_kind::FOLDED_TRIANGLE));
  BOOST_TEST(b.defects[0].nodes.size() == 2u);
  BOOST_TEST(b.volumes[b.volume_index(5)].defects.size() == 1u);
  check_local_rejection(b, {5}, "27", "triangle ");
}

BOOST_AUTO_TEST_CASE(a_duplicated_triangle_rejects_the_two_volumes_of_its_surface)
{
  // surface 22 is shared by volumes 3 and 4: a second copy of one of its triangles makes three
  // of its triangles meet at each of that triangle's edges
  SW::Triangle_soup s = SW::read_gmsh_triangle_soup(extrude);
  SW::Index t = triangles_of(s, 22).at(3);
  s.add_triangle(s.triangles[t][0], s.triangles[t][1], s.triangles[t][2], 22, 99999);
  SW::Faceted_brep b = SW::build_faceted_brep(s);
  BOOST_REQUIRE(b.defects.size() == 1u);
  BOOST_TEST(int(b.defects[0].kind) == int(SW::Faceted_brep::Defect_kind::NON_MANIFOLD_EDGE));
  BOOST_TEST(b.surfaces[b.defects[0].surface].id == 22);
  check_local_rejection(b, {3, 4}, "22", "non-manifold edge (nodes ");
}

BOOST_AUTO_TEST_CASE(triangles_listed_with_mixed_orientation_are_reoriented)
{
  // flip every third triangle of surfaces 6 and 27: the B-rep and the detection are those of the
  // clean model, with one repair per surface reported
  SW::Triangle_soup s = SW::read_gmsh_triangle_soup(extrude);
  std::size_t flipped = 0;
  for(int id : {6, 27}) {
    std::vector<SW::Index> ts = triangles_of(s, id);
    for(std::size_t i = 0; i < ts.size(); i += 3, ++flipped) std::swap(s.triangles[ts[i]][1], s.triangles[ts[i]][2]);
  }
  SW::Faceted_brep b = SW::build_faceted_brep(s), clean = SW::read_gmsh(extrude);
  BOOST_REQUIRE(b.defects.size() == 2u);
  for(const auto& d : b.defects) BOOST_TEST(d.repaired());
  BOOST_TEST(b.defects[0].message.find("surface 6: ") == 0);
  BOOST_TEST(b.curves.size() == clean.curves.size());
  for(const auto& v : b.volumes) BOOST_TEST(v.defects.empty());
  SW::Detection_result r = SW::detect_sweeps(b), rc = SW::detect_sweeps(clean);
  for(std::size_t v = 0; v < 5; ++v) BOOST_TEST(r.volumes[v].sweep == rc.volumes[v].sweep);
  BOOST_TEST(flipped > 10u);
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

namespace {

// Positions (begin, end) of the element lines of the surface triangle blocks of an MSH 4.1 text.
std::vector<std::pair<std::size_t, std::size_t>> triangle_lines(const std::string& m)
{
  std::vector<std::pair<std::size_t, std::size_t>> r;
  std::size_t p = m.find('\n', m.find("$Elements")) + 1;  // counts line
  p = m.find('\n', p) + 1;
  while(m.compare(p, 12, "$EndElements") != 0) {
    std::size_t e = m.find('\n', p);
    std::istringstream h(m.substr(p, e - p));
    int dim, tag, type;
    std::size_t n;
    h >> dim >> tag >> type >> n;
    p = e + 1;
    for(std::size_t i = 0; i < n; ++i, p = m.find('\n', p) + 1)
      if(dim == 2 && type == 2) r.emplace_back(p, m.find('\n', p));
  }
  return r;
}

} // namespace

BOOST_AUTO_TEST_CASE(mutated_triangles_are_repaired_or_rejected_locally)
{
  // 60 mutants of the triangles of box.msh that the reader accepts: two nodes of a triangle
  // swapped (repaired: the detection is that of the clean file), a triangle replaced by a copy of
  // the next one (a non-manifold edge) or given a repeated node (zero area): the volume is
  // rejected with the surface and the defect, never the whole file
  const std::string base = slurp(data + "geo/box.msh");
  const SW::Sweep_scheme clean = SW::detect_sweeps(SW::read_gmsh(data + "geo/box.msh")).volumes[0].sweep;
  const auto lines = triangle_lines(base);
  BOOST_REQUIRE(lines.size() > 20u);
  std::mt19937 rng(4242);
  for(int i = 0; i < 60; ++i) {
    std::size_t k = rng() % (lines.size() - 1);
    std::istringstream is(base.substr(lines[k].first, lines[k].second - lines[k].first));
    std::istringstream next(base.substr(lines[k + 1].first, lines[k + 1].second - lines[k + 1].first));
    long tag, a, b, c, ntag, na, nb, nc;
    is >> tag >> a >> b >> c;
    next >> ntag >> na >> nb >> nc;
    const int kind = i % 3;
    std::string line = std::to_string(tag) + " " +
                       (kind == 0 ? std::to_string(a) + " " + std::to_string(c) + " " + std::to_string(b)
                        : kind == 1 ? std::to_string(na) + " " + std::to_string(nb) + " " + std::to_string(nc)
                                    : std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(a));
    std::string m = base;
    m.replace(lines[k].first, lines[k].second - lines[k].first, line);
    std::string f = write_temp("mutant_tri.msh", m);
    try {
      SW::Faceted_brep br = SW::read_gmsh(f);
      SW::Detection_result r = SW::detect_sweeps(br);
      BOOST_REQUIRE(!br.defects.empty());
      if(kind == 0) {
        BOOST_TEST(br.defects[0].repaired(), "mutant " << i);
        BOOST_TEST(r.volumes[0].sweep == clean, "mutant " << i);
      } else {
        BOOST_TEST(!br.defects[0].repaired(), "mutant " << i);
        BOOST_TEST(r.volumes[0].sweep.scheme == SW::Volume_scheme::NOT_SWEEPABLE);
        BOOST_TEST(r.volumes[0].sweep.reason.find("re-mesh finer") != std::string::npos, r.volumes[0].sweep.reason);
        BOOST_TEST(r.volumes[0].sweep.reason.find("surface ") == 0, r.volumes[0].sweep.reason);
      }
    } catch(const std::exception& e) {
      BOOST_ERROR("mutant " << i << ": unexpected " << e.what());
    }
    std::remove(f.c_str());
  }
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

BOOST_AUTO_TEST_CASE(cad_import_sizes_come_from_the_model_and_defects_are_remeshed)
{
  const std::string crank = data + "cad/gmsh/benchmarks/statreport/Kurbelwelle.stp";
  // default: 5 % of the bounding-box diagonal, curvature-refined; one clean meshing
  SW::Cad_import_report r;
  SW::Faceted_brep b = SW::read_model(crank, SW::Cad_import_options(), &r);
  BOOST_TEST(r.tries == 1);
  BOOST_TEST(r.mesh_size == 0.05 * r.diagonal, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(r.min_size < r.mesh_size / 4);  // small fillets and bores
  BOOST_TEST(b.defects.empty());
  BOOST_TEST(r.log.at(0).find("every surface valid") != std::string::npos, r.log[0]);
  // gmsh folds two half-cylinders onto one chord at this size without curvature refinement: the
  // model is meshed again at other sizes (each logged); what stays defective is local
  SW::Cad_import_options coarse;
  coarse.mesh_size = 10;
  coarse.curvature_segments = 0;
  SW::Cad_import_report rc;
  SW::Faceted_brep bc = SW::read_model(crank, coarse, &rc);
  BOOST_TEST(rc.tries == 4);
  BOOST_REQUIRE(rc.log.size() == 4u);
  BOOST_TEST(rc.log[0].find("2 defective surface(s)") != std::string::npos, rc.log[0]);
  BOOST_TEST(rc.log[1].find("largest size 7.0") != std::string::npos, rc.log[1]);
  BOOST_REQUIRE(bc.volumes.size() == 1u);
  BOOST_TEST(!bc.volumes[0].defects.empty());
  BOOST_TEST(SW::detect_sweeps(bc).volumes[0].sweep.reason.find("re-mesh finer") != std::string::npos);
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
