// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_IO_INTERNAL_TEXT_WRITER_H
#define CGAL_SWEEP_IO_INTERNAL_TEXT_WRITER_H

/// \file IO/internal/text_writer.h
/// Buffered text output for the mesh writers: numbers formatted with `std::to_chars` (doubles in
/// the shortest form that reads back to the same value) into a 1 MiB buffer flushed to the
/// stream. An `ostream << double` costs several hundred nanoseconds (locale, printf); a mesh of
/// millions of nodes and elements needs about ten times less.

#include <charconv>
#include <cstdint>
#include <cstring>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Sweep {
namespace internal {

class Text_writer
{
public:
  explicit Text_writer(std::ostream& os, std::size_t capacity = std::size_t(1) << 20) : os_(os), buf_(capacity) {}
  ~Text_writer() { flush(); }
  Text_writer(const Text_writer&) = delete;
  Text_writer& operator=(const Text_writer&) = delete;

  Text_writer& operator<<(char c)
  {
    reserve(1);
    buf_[pos_++] = c;
    return *this;
  }
  Text_writer& operator<<(const char* s) { return write(s, std::strlen(s)); }
  Text_writer& operator<<(const std::string& s) { return write(s.data(), s.size()); }
  Text_writer& operator<<(double d)
  {
    reserve(32);
    pos_ = std::size_t(std::to_chars(buf_.data() + pos_, buf_.data() + buf_.size(), d).ptr - buf_.data());
    return *this;
  }
  template <class Int, class = typename std::enable_if<std::is_integral<Int>::value>::type>
  Text_writer& operator<<(Int i)
  {
    reserve(24);
    pos_ = std::size_t(std::to_chars(buf_.data() + pos_, buf_.data() + buf_.size(), i).ptr - buf_.data());
    return *this;
  }
  Text_writer& write(const char* s, std::size_t n)
  {
    if(n > buf_.size() / 2) {
      flush();
      os_.write(s, std::streamsize(n));
      return *this;
    }
    reserve(n);
    std::memcpy(buf_.data() + pos_, s, n);
    pos_ += n;
    return *this;
  }
  void flush()
  {
    if(pos_ > 0) os_.write(buf_.data(), std::streamsize(pos_));
    pos_ = 0;
  }

private:
  void reserve(std::size_t n)
  {
    if(pos_ + n > buf_.size()) flush();
  }
  std::ostream& os_;
  std::vector<char> buf_;
  std::size_t pos_ = 0;
};

} // namespace internal
} // namespace Sweep
} // namespace CGAL

#endif
