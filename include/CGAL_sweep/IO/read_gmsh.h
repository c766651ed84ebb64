// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_IO_READ_GMSH_H
#define CGAL_SWEEP_IO_READ_GMSH_H

/// \file IO/read_gmsh.h
/// Reader for gmsh MSH 4.1 files (ASCII and binary) that carry the B-rep in `$Entities`, as
/// written by `gmsh MODEL -2 -format msh41 -save_all`. Ids of the resulting B-rep are gmsh's
/// entity tags. gmsh lists a volume's surfaces without orientation: the builder computes it.

#include <CGAL_sweep/Error.h>
#include <CGAL_sweep/Triangle_soup.h>
#include <CGAL_sweep/build_faceted_brep.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <limits>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <fcntl.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#endif

namespace CGAL {
namespace Sweep {
namespace internal {

class Msh_parser
{
public:
  Msh_parser(std::string_view text, std::string name) : s(text), name(std::move(name)) {}

  Triangle_soup parse()
  {
    Triangle_soup soup;
    soup.source_name = name;
    bool have_format = false, have_entities = false, have_nodes = false, have_elements = false;
    for(;;) {
      skip_space();
      if(pos >= s.size()) break;
      std::string section = word();
      if(section.size() < 2 || section[0] != '$') fail_here("expected a section header such as $Nodes, found '" + section + "'");
      if(section == "$MeshFormat") { read_format(); have_format = true; }
      else if(!have_format) fail_here("the file does not start with $MeshFormat: not a gmsh MSH file");
      else if(section == "$Entities") { read_entities(); have_entities = true; }
      else if(section == "$PartitionedEntities") fail_here("partitioned meshes are not supported");
      else if(section == "$Nodes") { read_nodes(soup); have_nodes = true; }
      else if(section == "$Elements") {
        if(!have_nodes) fail_here("$Elements comes before $Nodes");
        read_elements(soup);
        have_elements = true;
      } else skip_section(section);
    }
    if(!have_format) fail_at(0, "empty file or not a gmsh MSH file");
    if(!have_entities)
      fail_at(pos, "no $Entities section: the B-rep is missing (write the file with "
                   "'gmsh MODEL -2 -format msh41 -save_all')");
    if(!have_nodes) fail_at(pos, "no $Nodes section");
    if(!have_elements) fail_at(pos, "no $Elements section");
    if(soup.triangles.empty()) fail_at(pos, "the file has no surface triangles or quadrangles");
    for(const auto& v : volume_surfaces) soup.volumes.emplace_back(v.first, v.second);
    std::sort(soup.volumes.begin(), soup.volumes.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    return soup;
  }

private:
  std::string_view s;
  std::string name;
  std::size_t pos = 0;
  bool binary = false;
  std::vector<std::pair<int, std::vector<int>>> volume_surfaces;
  // node tag -> index: none while the tags are 1, 2, 3, ... in file order (gmsh writes them so),
  // then dense when the tags are compact, else a hash map
  bool identity = true;
  std::size_t identity_nodes = 0;
  static constexpr Node_index no_node = (std::numeric_limits<Node_index>::max)();
  std::vector<Node_index> dense;
  std::unordered_map<long, Node_index> sparse;
  long min_tag = 0;

  [[noreturn]] void fail_at(std::size_t p, const std::string& what) const
  {
    long line = 1 + long(std::count(s.begin(), s.begin() + long((std::min)(p, s.size())), '\n'));
    throw Input_error(what, name, line);
  }
  [[noreturn]] void fail_here(const std::string& what) const { fail_at(pos, what); }

  void skip_space()
  {
    while(pos < s.size() && (s[pos] == ' ' || s[pos] == '\n' || s[pos] == '\r' || s[pos] == '\t')) ++pos;
  }
  std::string word()
  {
    skip_space();
    std::size_t b = pos;
    while(pos < s.size() && !std::isspace(static_cast<unsigned char>(s[pos]))) ++pos;
    return std::string(s.substr(b, pos - b));
  }
  void need_more(const char* what)
  {
    if(pos >= s.size()) fail_here(std::string("unexpected end of file while reading ") + what);
  }
  template <class T>
  T integer(const char* what)
  {
    if(binary) return binary_value<T>(what);
    skip_space();
    need_more(what);
    {
      // fast path: a plain decimal of up to 18 digits followed by a space
      const char *p = s.data() + pos, *e = s.data() + s.size(), *q = p;
      std::uint64_t u = 0;
      while(q < e && q - p < 18 && static_cast<unsigned>(*q - '0') < 10u) u = 10 * u + std::uint64_t(*q++ - '0');
      if(q > p && (q == e || *q == ' ' || *q == '\n' || *q == '\r' || *q == '\t') &&
         u <= std::uint64_t((std::numeric_limits<T>::max)())) {
        pos = std::size_t(q - s.data());
        return T(u);
      }
    }
    T v{};
    auto r = std::from_chars(s.data() + pos, s.data() + s.size(), v);
    if(r.ec != std::errc() || (r.ptr < s.data() + s.size() && !std::isspace(static_cast<unsigned char>(*r.ptr))))
      fail_here(std::string("expected an integer (") + what + "), found '" + std::string(s.substr(pos, 16)) + "'");
    pos = std::size_t(r.ptr - s.data());
    return v;
  }
  double real(const char* what)
  {
    if(binary) return binary_value<double>(what);
    skip_space();
    need_more(what);
    double v = 0;
    auto r = std::from_chars(s.data() + pos, s.data() + s.size(), v);
    if(r.ec == std::errc::result_out_of_range) fail_here(std::string("number out of range (") + what + ")");
    if(r.ec != std::errc() || (r.ptr < s.data() + s.size() && !std::isspace(static_cast<unsigned char>(*r.ptr)))) {
      // accept nan/inf spelled by printf so that the B-rep builder reports them by node
      std::string w(s.substr(pos, 4));
      if(w.rfind("nan", 0) == 0 || w.rfind("-nan", 0) == 0 || w.rfind("inf", 0) == 0 || w.rfind("-inf", 0) == 0) {
        word();
        return std::numeric_limits<double>::quiet_NaN();
      }
      fail_here(std::string("expected a number (") + what + "), found '" + std::string(s.substr(pos, 16)) + "'");
    }
    pos = std::size_t(r.ptr - s.data());
    return v;
  }
  template <class T>
  T binary_value(const char* what)
  {
    if(pos + sizeof(T) > s.size()) fail_here(std::string("unexpected end of file while reading ") + what);
    T v;
    std::memcpy(&v, s.data() + pos, sizeof(T));
    pos += sizeof(T);
    return v;
  }
  // counts are size_t in binary files, decimal integers in ASCII files
  std::size_t count(const char* what, std::size_t limit)
  {
    std::size_t n = binary ? binary_value<std::uint64_t>(what) : integer<std::size_t>(what);
    if(n > limit) fail_here(std::string("implausible count ") + std::to_string(n) + " (" + what + ")");
    return n;
  }
  int tag(const char* what) { return binary ? binary_value<std::int32_t>(what) : integer<int>(what); }

  void end_section(const char* name_)
  {
    bool was_binary = binary;
    binary = false;
    std::string w = word();
    binary = was_binary;
    if(w != std::string("$End") + name_)
      fail_here(std::string("expected $End") + name_ + ", found '" + w.substr(0, 32) + "'");
  }

  void skip_section(const std::string& section)
  {
    std::string end = "$End" + section.substr(1);
    std::size_t p = s.find(end, pos);
    if(p == std::string_view::npos) fail_here("unterminated section " + section);
    pos = p + end.size();
  }

  void read_format()
  {
    std::string version = word();
    int file_type = integer<int>("file type");
    int data_size = integer<int>("data size");
    if(version != "4.1")
      fail_here("unsupported MSH version " + version + " (CGAL_sweep reads MSH 4.1; convert with "
                "'gmsh FILE -save -format msh41')");
    if(data_size != 8) fail_here("unsupported data size " + std::to_string(data_size));
    if(file_type == 1) {
      // binary: one int 1 to detect endianness, after the newline
      while(pos < s.size() && s[pos] != '\n') ++pos;
      ++pos;
      binary = true;
      int one = binary_value<std::int32_t>("endianness mark");
      if(one != 1) fail_here("binary MSH file with foreign endianness is not supported");
      binary = false;
    } else if(file_type != 0) fail_here("unknown MSH file type " + std::to_string(file_type));
    end_section("MeshFormat");
    binary = (file_type == 1);
  }

  void skip_binary_newline()
  {
    if(binary && pos < s.size() && s[pos] == '\n') ++pos;
  }

  void read_entities()
  {
    skip_binary_newline();
    const std::size_t limit = s.size();
    std::size_t np = count("number of points", limit), nc = count("number of curves", limit),
                ns = count("number of surfaces", limit), nv = count("number of volumes", limit);
    for(std::size_t i = 0; i < np; ++i) {
      tag("point tag");
      for(int k = 0; k < 3; ++k) real("point coordinate");
      std::size_t nphys = count("number of physical tags", limit);
      for(std::size_t k = 0; k < nphys; ++k) tag("physical tag");
    }
    auto bounded = [&](std::size_t n, const char* what, std::vector<std::pair<int, std::vector<int>>>* keep) {
      for(std::size_t i = 0; i < n; ++i) {
        int t = tag(what);
        for(int k = 0; k < 6; ++k) real("bounding box");
        std::size_t nphys = count("number of physical tags", limit);
        for(std::size_t k = 0; k < nphys; ++k) tag("physical tag");
        std::size_t nb = count("number of bounding entities", limit);
        std::vector<int> b;
        for(std::size_t k = 0; k < nb; ++k) b.push_back(std::abs(tag("bounding entity tag")));
        if(keep) keep->emplace_back(t, std::move(b));
      }
    };
    bounded(nc, "curve tag", nullptr);
    bounded(ns, "surface tag", nullptr);
    bounded(nv, "volume tag", &volume_surfaces);
    skip_binary_newline();
    end_section("Entities");
  }

  Node_index node(long t, const char* what)
  {
    if(identity) {
      if(t >= 1 && std::size_t(t) <= identity_nodes) return Node_index(t - 1);
    } else if(!dense.empty()) {
      long k = t - min_tag;
      if(k >= 0 && std::size_t(k) < dense.size() && dense[std::size_t(k)] != no_node) return dense[std::size_t(k)];
    } else {
      auto it = sparse.find(t);
      if(it != sparse.end()) return it->second;
    }
    fail_here(std::string(what) + " refers to node " + std::to_string(t) + ", which is not in $Nodes");
  }

  void read_nodes(Triangle_soup& soup)
  {
    skip_binary_newline();
    const std::size_t limit = s.size();
    std::size_t nblocks = count("number of node blocks", limit);
    std::size_t nnodes = count("number of nodes", limit);
    long tmin = binary ? long(binary_value<std::uint64_t>("min node tag")) : integer<long>("min node tag");
    long tmax = binary ? long(binary_value<std::uint64_t>("max node tag")) : integer<long>("max node tag");
    soup.points.reserve(nnodes);
    soup.node_vertex_id.reserve(nnodes);
    min_tag = tmin;
    const bool compact = tmin >= 0 && tmax >= tmin && std::size_t(tmax) - std::size_t(tmin) < 4 * nnodes + 16;
    identity = soup.points.empty();
    // leaves the identity numbering: the tags so far were 1..n
    auto leave_identity = [&]() {
      identity = false;
      const std::size_t n = soup.points.size();
      soup.node_tag.reserve(nnodes);
      for(std::size_t i = 0; i < n; ++i) soup.node_tag.push_back(long(i + 1));
      if(compact) {
        dense.assign(std::size_t(tmax) - std::size_t(tmin) + 1, no_node);
        for(std::size_t i = 0; i < n; ++i) {
          long k = long(i + 1) - min_tag;
          if(k < 0 || std::size_t(k) >= dense.size()) fail_here("node tag " + std::to_string(i + 1) + " outside the announced range");
          dense[std::size_t(k)] = Node_index(i);
        }
      } else
        for(std::size_t i = 0; i < n; ++i) sparse.emplace(long(i + 1), Node_index(i));
    };
    if(!identity) leave_identity();
    std::vector<long> tags;
    for(std::size_t b = 0; b < nblocks; ++b) {
      int dim = tag("entity dimension");
      int etag = tag("entity tag");
      int parametric = tag("parametric flag");
      std::size_t n = count("number of nodes in block", limit);
      if(dim < 0 || dim > 3) fail_here("invalid entity dimension " + std::to_string(dim));
      tags.resize(n);
      for(std::size_t i = 0; i < n; ++i)
        tags[i] = binary ? long(binary_value<std::uint64_t>("node tag")) : integer<long>("node tag");
      for(std::size_t i = 0; i < n; ++i) {
        double x = real("x"), y = real("y"), z = real("z");
        if(parametric)
          for(int k = 0; k < dim && k < 2; ++k) real("parametric coordinate");
        Node_index idx = Node_index(soup.points.size());
        long t = tags[i];
        if(identity && t != long(idx) + 1) leave_identity();
        if(identity) {
          if(!(t >= tmin && t <= tmax)) fail_here("node tag " + std::to_string(t) + " outside the announced range");
        } else if(!dense.empty()) {
          long k = t - min_tag;
          if(k < 0 || std::size_t(k) >= dense.size()) fail_here("node tag " + std::to_string(t) + " outside the announced range");
          if(dense[std::size_t(k)] != no_node) fail_here("node " + std::to_string(t) + " is defined twice");
          dense[std::size_t(k)] = idx;
        } else if(!sparse.emplace(t, idx).second)
          fail_here("node " + std::to_string(t) + " is defined twice");
        soup.points.emplace_back(x, y, z);
        if(!identity) soup.node_tag.push_back(t);
        soup.node_vertex_id.push_back(dim == 0 ? etag : 0);
      }
    }
    identity_nodes = soup.points.size();
    if(soup.points.size() != nnodes)
      fail_here("$Nodes announces " + std::to_string(nnodes) + " nodes but holds " + std::to_string(soup.points.size()));
    skip_binary_newline();
    end_section("Nodes");
  }

  static int nodes_per_element(int type)
  {
    switch(type) {
      case 1: return 2;  case 2: return 3;  case 3: return 4;  case 4: return 4;  case 5: return 8;
      case 6: return 6;  case 7: return 5;  case 8: return 3;  case 9: return 6;  case 10: return 9;
      case 11: return 10; case 12: return 27; case 13: return 18; case 14: return 14; case 15: return 1;
      case 16: return 8; case 17: return 20; case 18: return 15; case 19: return 13; case 20: return 9;
      case 21: return 10; case 26: return 4; case 27: return 5; case 28: return 6; case 29: return 20;
      case 36: return 16; case 37: return 25;
      default: return -1;
    }
  }

  void read_elements(Triangle_soup& soup)
  {
    skip_binary_newline();
    const std::size_t limit = s.size();
    std::size_t nblocks = count("number of element blocks", limit);
    std::size_t nelems = count("number of elements", limit);
    if(binary) { binary_value<std::uint64_t>("min element tag"); binary_value<std::uint64_t>("max element tag"); }
    else { integer<long>("min element tag"); integer<long>("max element tag"); }
    soup.triangles.reserve(nelems);
    soup.triangle_surface_id.reserve(nelems);
    long nodes[32];
    std::size_t seen = 0;
    for(std::size_t b = 0; b < nblocks; ++b) {
      int dim = tag("entity dimension");
      int etag = tag("entity tag");
      int type = tag("element type");
      std::size_t n = count("number of elements in block", limit);
      int nn = nodes_per_element(type);
      if(nn < 0) fail_here("unsupported element type " + std::to_string(type));
      seen += n;
      for(std::size_t i = 0; i < n; ++i) {
        long et = binary ? long(binary_value<std::uint64_t>("element tag")) : integer<long>("element tag");
        for(int k = 0; k < nn; ++k)
          nodes[k] = binary ? long(binary_value<std::uint64_t>("element node")) : integer<long>("element node");
        if(dim == 2 && (type == 2 || type == 9 || type == 20 || type == 21)) {
          soup.add_triangle(node(nodes[0], "triangle"), node(nodes[1], "triangle"), node(nodes[2], "triangle"), etag, et);
        } else if(dim == 2 && (type == 3 || type == 10 || type == 16 || type == 36 || type == 37)) {
          soup.add_quadrangle(node(nodes[0], "quadrangle"), node(nodes[1], "quadrangle"), node(nodes[2], "quadrangle"),
                              node(nodes[3], "quadrangle"), etag, et);
        } else if(dim == 1 && (type == 1 || type == 8 || type == 26 || type == 27 || type == 28)) {
          soup.curve_edges.push_back({{node(nodes[0], "line"), node(nodes[1], "line")}, etag});
        }
      }
    }
    if(seen != nelems)
      fail_here("$Elements announces " + std::to_string(nelems) + " elements but holds " + std::to_string(seen));
    skip_binary_newline();
    end_section("Elements");
  }
};

} // namespace internal

/// Reads a gmsh MSH 4.1 file (ASCII or binary) into a triangle soup with surface tags, gmsh
/// point tags per node, curve tags per line element and the volumes of `$Entities`.
/// \throws Input_error naming the file and line for malformed or unsupported files.
inline Triangle_soup read_gmsh_triangle_soup(const std::string& filename)
{
#if defined(__unix__) || defined(__APPLE__)
  // mapped, not copied: the parser reads the page cache directly (a 57 MB file costs no 57 MB
  // buffer of our own and no copy)
  int fd = ::open(filename.c_str(), O_RDONLY);
  if(fd < 0) throw Input_error("cannot open file", filename);
  struct stat st;
  if(::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw Input_error("cannot read file (not a regular file)", filename);
  }
  const std::size_t size = std::size_t(st.st_size);
  if(size == 0) {
    ::close(fd);
    return internal::Msh_parser(std::string_view(), filename).parse();
  }
#ifdef MAP_POPULATE
  const int flags = MAP_PRIVATE | MAP_POPULATE;
#else
  const int flags = MAP_PRIVATE;
#endif
  void* map = ::mmap(nullptr, size, PROT_READ, flags, fd, 0);
  ::close(fd);
  if(map == MAP_FAILED) throw Input_error("cannot read file", filename);
  ::madvise(map, size, MADV_SEQUENTIAL);
  struct Unmap
  {
    void* p;
    std::size_t n;
    ~Unmap() { ::munmap(p, n); }
  } unmap{map, size};
  return internal::Msh_parser(std::string_view(static_cast<const char*>(map), size), filename).parse();
#else
  std::ifstream f(filename, std::ios::binary);
  if(!f) throw Input_error("cannot open file", filename);
  std::string text;
  f.seekg(0, std::ios::end);
  std::streamoff size = f.tellg();
  if(size < 0) throw Input_error("cannot read file", filename);
  text.resize(std::size_t(size));
  f.seekg(0);
  f.read(&text[0], size);
  if(!f) throw Input_error("cannot read file", filename);
  return internal::Msh_parser(text, filename).parse();
#endif
}

/// Reads a gmsh MSH 4.1 file and builds its faceted B-rep (ids are gmsh entity tags).
/// \throws Input_error for malformed files and for geometry that is not a set of closed volumes.
inline Faceted_brep read_gmsh(const std::string& filename)
{
  Triangle_soup soup = read_gmsh_triangle_soup(filename);
  return build_faceted_brep(soup);
}

} // namespace Sweep
} // namespace CGAL

#endif
