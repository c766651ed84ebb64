// libFuzzer target for the MSH 4.1 reader and the B-rep builder (not part of CI).
//   cmake -S . -B build-fuzz -DCGAL_SWEEP_BUILD_FUZZER=ON -DCMAKE_CXX_COMPILER=clang++ -DBUILD_TESTING=ON
//   cmake --build build-fuzz --target fuzz_read_gmsh && ./build-fuzz/test/fuzz_read_gmsh data/geo -max_total_time=600
// Anything but a clean return or CGAL::Sweep::Input_error is a bug.
#include <CGAL_sweep/IO/read_gmsh.h>
#include <CGAL_sweep/detect_sweep.h>

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::string text(reinterpret_cast<const char*>(data), size);
  try {
    CGAL::Sweep::Triangle_soup soup = CGAL::Sweep::internal::Msh_parser(text, "fuzz").parse();
    CGAL::Sweep::Faceted_brep b = CGAL::Sweep::build_faceted_brep(soup);
    CGAL::Sweep::detect_sweeps(b);
  } catch(const CGAL::Sweep::Input_error&) {
  }
  return 0;
}
