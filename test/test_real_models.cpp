// Every CAD model of data/cad through the whole automatic pipeline (read, B-rep, detection with
// verification, grouping), from its CAD file when gmsh's API is linked and from its shipped .msh:
// no model-level error, and per model the number of volumes, the number detected sweepable and
// the rejected volumes with a key part of their reason.
//
// The expectations are one table (`expected` below), one row per file, meant to be edited when
// detection changes: run `test_real_models --log_level=message` to print the rows as found.
#define BOOST_TEST_MODULE real_models
#include <boost/test/unit_test.hpp>

#include <CGAL_sweep/IO/read_model.h>
#include <CGAL_sweep/detect_assembly.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace SW = CGAL::Sweep;

namespace {

struct Expected
{
  const char* file;  // relative to data/cad
  std::size_t volumes;
  std::size_t sweepable;
  std::vector<std::pair<int, const char*>> rejected;  // volume id, the start of its reason
};

// clang-format off
const std::vector<Expected> expected = {
// EXPECTED-TABLE-BEGIN
// shipped triangulations (gmsh 4.8.4, default sizes: -clscale 1)
{"gmsh/msh/benchmarks/brep/cylinder2.msh", 1, 1, {}},
{"gmsh/msh/benchmarks/statreport/Kurbelwelle.msh", 1, 0, {{1, "surface 33: non-manifold edge"}}},
{"gmsh/msh/examples/boolean/compsolid.msh", 2, 2, {}},
{"gmsh/msh/examples/boolean/extrude.msh", 5, 5, {}},
{"gmsh/msh/examples/boolean/transfinite.msh", 1, 1, {}},
{"gmsh/msh/tutorials/t20.msh", 6, 2, {{1, "Theorem 1(a): the volume"}, {2, "Theorem 1(a): the volume"}, {3, "Theorem 1(a): the volume"}, {5, "Theorem 1(a): the volume"}}},
{"hexme/msh/i01o_m1.msh", 1, 1, {}},
{"hexme/msh/i07o_m7.msh", 1, 0, {{1, "surface 6: non-manifold edge"}}},
{"hexme/msh/i15o_s8.msh", 1, 1, {}},
{"hexme/msh/n04o_transition_prism.msh", 1, 1, {}},
{"hexme/msh/s01o_cube.msh", 1, 1, {}},
{"hexme/msh/s02o_prism.msh", 1, 1, {}},
{"hexme/msh/s03o_pentagon.msh", 1, 1, {}},
{"hexme/msh/s07o_notch.msh", 1, 1, {}},
{"hexme/msh/s08o_cross_cyls_dr.msh", 1, 0, {{1, "Theorem 1(a): surface 2"}}},
{"hexme/msh/s16o_torus.msh", 1, 0, {{1, "Theorem 1(a): the volume"}}},
{"mambo/msh/B0.msh", 1, 1, {}},
{"mambo/msh/S39.msh", 1, 0, {{1, "Theorem 1(a): surface 16"}}},
{"meshkit/msh/assygen_default.msh", 4, 4, {}},
{"meshkit/msh/brick.msh", 1, 1, {}},
{"meshkit/msh/brickHole.msh", 1, 1, {}},
{"meshkit/msh/cylcube.msh", 2, 2, {}},
{"meshkit/msh/dice.msh", 1, 0, {{1, "Theorem 1(a): the volume"}}},
{"meshkit/msh/three_bricks.msh", 3, 3, {}},
{"meshkit/msh/threeholecube.msh", 1, 0, {{1, "Theorem 1(a): surface 13"}}},
// CAD files, meshed by import_cad() with sizes from the model
{"gmsh/benchmarks/brep/cylinder2.brep", 1, 1, {}},
{"gmsh/benchmarks/statreport/Kurbelwelle.stp", 1, 0, {{1, "Theorem 1(a): surface 6"}}},
{"gmsh/examples/boolean/compsolid.geo", 2, 2, {}},
{"gmsh/examples/boolean/extrude.geo", 5, 5, {}},
{"gmsh/examples/boolean/transfinite.geo", 1, 1, {}},
{"gmsh/tutorials/t20.geo", 6, 2, {{1, "Theorem 1(a): the volume"}, {2, "Theorem 1(a): the volume"}, {3, "Theorem 1(a): the volume"}, {5, "Theorem 1(a): the volume"}}},
{"hexme/i01o_m1.step", 1, 1, {}},
{"hexme/i07o_m7.step", 1, 0, {{1, "Theorem 1(a): linking surface"}}},
{"hexme/i15o_s8.step", 1, 1, {}},
{"hexme/n04o_transition_prism.geo", 1, 1, {}},
{"hexme/s01o_cube.geo", 1, 1, {}},
{"hexme/s02o_prism.geo", 1, 1, {}},
{"hexme/s03o_pentagon.geo", 1, 1, {}},
{"hexme/s07o_notch.geo", 1, 1, {}},
{"hexme/s08o_cross_cyls_dr.geo", 1, 0, {{1, "Theorem 1(a): surface 2"}}},
{"hexme/s16o_torus.stp", 1, 0, {{1, "Theorem 1(a): the volume"}}},
{"mambo/B0.step", 1, 1, {}},
{"mambo/S39.step", 1, 0, {{1, "Theorem 1(a): surface 16"}}},
{"meshkit/assygen_default.brep", 4, 4, {}},
{"meshkit/brick.stp", 1, 1, {}},
{"meshkit/brickHole.stp", 1, 1, {}},
{"meshkit/cylcube.stp", 2, 2, {}},
{"meshkit/dice.stp", 1, 0, {{1, "Theorem 1(a): the volume"}}},
{"meshkit/three_bricks.stp", 3, 3, {}},
{"meshkit/threeholecube.stp", 1, 0, {{1, "Theorem 1(a): the volume"}}},
// EXPECTED-TABLE-END
};
// clang-format on

// The start of a reason up to the second word after its first colon ("surface 33: non-manifold
// edge", "Theorem 1(a): linking surface"), for the printed rows.
std::string reason_key(const std::string& r)
{
  std::size_t c = r.find(": ");
  if(c == std::string::npos) return r.substr(0, 40);
  std::size_t e = r.find(' ', c + 2);
  if(e != std::string::npos) e = r.find_first_of(" (;,", e + 1);
  return r.substr(0, e == std::string::npos ? r.size() : e);
}

void check(const Expected& e)
{
  const std::string file = CGAL_SWEEP_DATA_DIR "/cad/" + std::string(e.file);
  BOOST_TEST_CONTEXT(e.file)
  {
    SW::Faceted_brep b;
    try {
      b = SW::read_model(file);
    } catch(const SW::Input_error& x) {
      BOOST_ERROR("model-level error: " << x.what());
      return;
    }
    SW::Assembly_detection a = SW::detect_assembly(b);
    std::size_t sweepable = 0;
    std::vector<std::pair<int, std::string>> rejected;
    for(const SW::Volume_detection& v : a.detection.volumes) {
      if(v.sweep.has_sweep()) ++sweepable;
      else rejected.emplace_back(v.sweep.volume, v.sweep.reason);
    }
    std::ostringstream row;
    row << "{\"" << e.file << "\", " << b.volumes.size() << ", " << sweepable << ", {";
    for(std::size_t i = 0; i < rejected.size(); ++i)
      row << (i ? ", " : "") << "{" << rejected[i].first << ", \"" << reason_key(rejected[i].second) << "\"}";
    row << "}},";
    BOOST_TEST_MESSAGE(row.str());
    BOOST_TEST(b.volumes.size() == e.volumes);
    BOOST_TEST(a.detection.volumes.size() == b.volumes.size());
    BOOST_TEST(sweepable == e.sweepable);
    BOOST_TEST(rejected.size() == e.rejected.size());
    for(std::size_t i = 0; i < (std::min)(rejected.size(), e.rejected.size()); ++i) {
      BOOST_TEST(rejected[i].first == e.rejected[i].first);
      BOOST_TEST(rejected[i].second.find(e.rejected[i].second) == 0, rejected[i].second);
    }
  }
}

} // namespace

BOOST_AUTO_TEST_CASE(every_shipped_triangulation)
{
  std::size_t n = 0;
  for(const Expected& e : expected)
    if(SW::file_extension(e.file) == ".msh") {
      check(e);
      ++n;
    }
  BOOST_TEST(n == 25u);
}

BOOST_AUTO_TEST_CASE(every_cad_file)
{
  std::size_t n = 0;
  for(const Expected& e : expected)
    if(SW::is_cad_file(e.file)) {
      if(SW::cad_import_available()) check(e);
      ++n;
    }
  BOOST_TEST(n == 25u);
}
