// Copyright (c) 2026 CGAL_sweep contributors. LGPL-3.0-or-later.
#ifndef CGAL_SWEEP_ERROR_H
#define CGAL_SWEEP_ERROR_H

/// \file Error.h
/// The error types every stage of CGAL_sweep throws. Each carries where the problem is
/// (file and line for readers, entity ids for topology), so that a caller can report it
/// without parsing the message.

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Sweep {

/// Thrown for malformed or unsupported input: a file that cannot be parsed, a mesh that is not a
/// closed 2-manifold where one is needed, coordinates that are not finite, invalid arguments.
/// `file()` is empty and `line()` is 0 when the input did not come from a file.
class Input_error : public std::runtime_error
{
public:
  Input_error(const std::string& what, std::string file = std::string(), long line = 0)
    : std::runtime_error(compose(what, file, line)), file_(std::move(file)), line_(line)
  {}
  const std::string& file() const { return file_; }
  long line() const { return line_; }

private:
  static std::string compose(const std::string& what, const std::string& file, long line)
  {
    std::string s;
    if(!file.empty()) {
      s += file;
      if(line > 0) s += ":" + std::to_string(line);
      s += ": ";
    }
    return s + what;
  }
  std::string file_;
  long line_;
};

} // namespace Sweep
} // namespace CGAL

#endif
