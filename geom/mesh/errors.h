#pragma once
// Exceptions thrown by the geometry core. Every message is complete on its own (it says what
// went wrong in geometric terms and, where it can, what would work); callers add the script
// position, never rephrase the message.

#include <stdexcept>
#include <string>

namespace fishbone::geom {

// An input or a geometric situation that the algorithm cannot handle (no rib within reach,
// a radius too large for a rib, a mesh without the needed surface, ...).
class GeometryError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A mesh file that cannot be read or written. `line` is 0 where no line applies
// (binary formats, a missing file, a failed rename).
class MeshFileError : public std::runtime_error {
 public:
  MeshFileError(std::string path, int line, const std::string& message)
      : std::runtime_error(line > 0 ? path + ":" + std::to_string(line) + ": " + message
                                    : path + ": " + message),
        path_(std::move(path)),
        line_(line) {}
  const std::string& path() const { return path_; }
  int line() const { return line_; }

 private:
  std::string path_;
  int line_;
};

}  // namespace fishbone::geom
