#pragma once
// The exceptions of the geometry core: one family (after pmp-library's exceptions.h), one kind
// per thing a caller must tell apart.
//
//   Error               anything the core throws on purpose; catch this one to catch them all
//   +- ArgumentError    a parameter outside what the function accepts; names the parameter
//   +- GeometryError    valid parameters, but geometry the method cannot solve (no rib within
//   |                   reach, a radius too large for a rib, a mesh without the needed surface)
//   +- MeshFileError    a file that cannot be read or written (path, and line where one applies)
//   +- InternalError    a broken invariant: a bug in fishbone, never the caller's input
//
// Every message is complete on its own (it says what went wrong in geometric terms and, where
// it can, what would work); callers add the script position, never rephrase the message. Each
// precondition is checked in one place, the function that needs it: callers (the language's
// builtins, the command line) do not check it again, they point the ArgumentError at the
// argument it names.

#include <stdexcept>
#include <string>
#include <utility>

namespace fishbone::geom {

class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A parameter the function does not accept. `parameter` is its name as the caller writes it
// (a function parameter or an options field: "reach", "tolerance", "faces"); the language's
// builtins use the same names, so the error points at that argument of a script call. The
// message names the parameter too: ArgumentError("reach", "reach must be > 0, got -1").
class ArgumentError : public Error {
 public:
  ArgumentError(std::string parameter, const std::string& message)
      : Error(message), parameter_(std::move(parameter)) {}
  const std::string& parameter() const { return parameter_; }

 private:
  std::string parameter_;
};

class GeometryError : public Error {
 public:
  using Error::Error;
};

// A mesh file that cannot be read or written. `line` is 0 where no line applies
// (binary formats, a missing file, a failed rename).
class MeshFileError : public Error {
 public:
  MeshFileError(std::string path, int line, const std::string& message)
      : Error(line > 0 ? path + ":" + std::to_string(line) + ": " + message
                       : path + ": " + message),
        path_(std::move(path)),
        line_(line) {}
  const std::string& path() const { return path_; }
  int line() const { return line_; }

 private:
  std::string path_;
  int line_;
};

// what() reads "internal error: <message>".
class InternalError : public Error {
 public:
  explicit InternalError(const std::string& message) : Error("internal error: " + message) {}
};

}  // namespace fishbone::geom
