#pragma once
// Internals shared by the mesh readers and writers (geom/mesh/io_*.cpp); not part of the API.

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/mesh/io.h"
#include "geom/mesh/validate.h"

namespace fishbone::geom::io_detail {

// What a reader hands to validation: the triangle list plus the reader's own warnings.
struct ParsedMesh {
  IndexedTriangles triangles;
  std::vector<std::string> warnings;
  int polygons_split = 0;     // polygons with more than 3 corners
  int polygon_triangles = 0;  // triangles made from them
};

ParsedMesh parse_obj(std::string_view bytes, const std::string& name);
ParsedMesh parse_off(std::string_view bytes, const std::string& name);
ParsedMesh parse_ply(std::string_view bytes, const std::string& name);
ParsedMesh parse_stl(std::string_view bytes, const std::string& name, double weld_tolerance);

// A Mesh as arrays, deleted elements left out, vertices renumbered in index order.
// Throws GeometryError for a non-finite coordinate.
IndexedTriangles mesh_arrays(const Mesh& mesh);
// Throws GeometryError("vertex 3 has a coordinate that is not finite (nan)") unless all three
// coordinates of the vertex's point are finite.
void check_finite(VertexHandle vertex, const Vec3& point);

std::string format_obj(const IndexedTriangles& mesh, const WriteOptions& options);
std::string format_off(const IndexedTriangles& mesh, const WriteOptions& options);
std::string format_ply(const IndexedTriangles& mesh, const WriteOptions& options);
// The same bytes in pieces (format_mesh_to), the vertex and face lines by chunks from `cache`
// where it has them (null: no cache).
void write_obj(const IndexedTriangles& mesh, const WriteOptions& options, const ChunkWriter& write,
               FormatCache* cache);
void write_off(const IndexedTriangles& mesh, const WriteOptions& options, const ChunkWriter& write,
               FormatCache* cache);
void write_ascii_ply(const IndexedTriangles& mesh, const WriteOptions& options,
                     const ChunkWriter& write, FormatCache* cache);

// The lines "<keyword> x y z\n" of `points` (append_point_line) and "<keyword> a b c\n" of
// `triangles` (append_triangle_line) handed to `write` by chunks of 4096 lines, each chunk
// from `cache` when its elements are the bytes the kept chunk was made from (the cache is
// brought up to date as it goes; null: no cache).
void write_point_lines(std::span<const Vec3> points, std::string_view keyword,
                       FormatCache::Lines* cache, const ChunkWriter& write);
void write_triangle_lines(std::span<const Triangle> triangles, std::string_view keyword,
                          long long offset, FormatCache::Lines* cache, const ChunkWriter& write);

// The bytes of a writer that hands its pieces to `write`, collected into one string of at least
// `reserve` bytes of capacity.
template <typename Writer>
std::string collect(std::size_t reserve, Writer&& writer) {
  std::string out;
  out.reserve(reserve);
  writer([&](std::string_view bytes) { out += bytes; });
  return out;
}
// Binary PLY straight from the Mesh, without the arrays' copy: the same bytes as
// format_ply(mesh_arrays(mesh), options) with options.binary. Throws GeometryError as
// mesh_arrays does.
std::string format_binary_ply(const Mesh& mesh, const WriteOptions& options);
// The same bytes handed to `write` in pieces (the header, then a ChunkBuffer's pieces). Throws
// GeometryError as format_binary_ply, possibly after some pieces.
void write_binary_ply(const Mesh& mesh, const WriteOptions& options, const ChunkWriter& write);
std::string format_stl(const IndexedTriangles& mesh, const WriteOptions& options);
// Binary STL (options.binary) in pieces, as write_binary_ply; ascii STL whole.
void write_stl(const IndexedTriangles& mesh, const WriteOptions& options, const ChunkWriter& write);

// The comment split into lines ('\n'; a trailing '\r' is dropped). Empty comment: no lines.
std::vector<std::string_view> comment_lines(std::string_view comment);

// Appends the polygon, fan-triangulated from its first corner when it has more than 3.
// Precondition: polygon.size() >= 3.
void add_polygon(ParsedMesh& parsed, std::span<const int> polygon);

// Adds the "polygons fan-triangulated" warning when there were any.
void finish_polygons(ParsedMesh& parsed);

void append_int(std::string& out, long long value);

// Appends one line "<keyword> x y z\n" (keyword empty: "x y z\n"), the coordinates in
// format_number's text, with one append (the writers' inner loop).
void append_point_line(std::string& out, std::string_view keyword, const Vec3& point);

// Appends one line "<keyword> a b c\n" with the indices plus `offset`, with one append.
void append_triangle_line(std::string& out, std::string_view keyword, const Triangle& triangle,
                          long long offset);

// The first `bytes` bytes of `text` (all of it when shorter) for a message, never cutting a
// UTF-8 character in two: a cut inside one moves back to its first byte.
inline std::string_view clipped(std::string_view text, std::size_t bytes = 40) {
  if (text.size() <= bytes) return text;
  std::size_t end = bytes;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
  return text.substr(0, end);
}

// Line-by-line scanner over a text buffer: a line at a time, blank-separated tokens inside it.
// Errors name the file and the current line.
class TextScanner {
 public:
  // `comment`: a character that starts a comment running to the end of the line ('\0': none).
  TextScanner(std::string_view text, const std::string& name, char comment = '\0');

  // Moves to the next line; false at the end of the text.
  bool next_line();
  // Moves to the next line holding a token; false at the end of the text.
  bool next_nonblank_line();
  // The next token of the current line; empty at the end of the line.
  std::string_view token();
  // True when only blanks remain on the current line.
  bool line_done();
  // The rest of the current line, blanks trimmed at both ends.
  std::string_view rest_of_line();

  // The next token as a finite double / float / integer; `what` names it in the error.
  double number(std::string_view what);
  float float_number(std::string_view what);
  long long integer(std::string_view what);

  int line() const { return line_; }
  const std::string& name() const { return name_; }
  // Byte offset just past the current line (where binary data after a header starts).
  std::size_t offset_after_line() const { return next_; }
  // Bytes after the current line: a bound for what a header's counts may reserve.
  std::size_t bytes_left() const { return text_.size() - std::min(next_, text_.size()); }

  [[noreturn]] void fail(const std::string& message) const;

 private:
  std::string_view text_;
  std::string name_;
  char comment_;
  std::size_t next_ = 0;  // start of the next line
  const char* cursor_ = nullptr;
  const char* line_end_ = nullptr;
  int line_ = 0;
};

inline bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
}

// Little-endian byte order on the host?
bool host_is_little_endian();

template <typename T>
T load_bytes(const char* bytes, bool swap) {
  char buffer[sizeof(T)];
  std::memcpy(buffer, bytes, sizeof(T));
  if (swap)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(buffer[i], buffer[sizeof(T) - 1 - i]);
  T value;
  std::memcpy(&value, buffer, sizeof(T));
  return value;
}

// A binary writer's bytes handed to a ChunkWriter in pieces from one reused buffer of 64 KiB,
// which stays in the cache: a fresh buffer of the whole file (25 MB for a million faces in
// binary PLY) costs its page faults and cache misses. Usage: `at = out.room(n)`, write at most
// n bytes from `at`, `out.done(end)`; `flush()` at the end.
class ChunkBuffer {
 public:
  static constexpr std::size_t capacity = std::size_t{1} << 16;
  explicit ChunkBuffer(const ChunkWriter& write) : write_(write), data_(new char[capacity]) {}
  // Where the next `bytes` (<= capacity) go; what was written before may be flushed first.
  char* room(std::size_t bytes) {
    if (size_ + bytes > capacity) flush();
    return data_.get() + size_;
  }
  void done(const char* end) { size_ = static_cast<std::size_t>(end - data_.get()); }
  void flush() {
    if (size_ > 0) write_(std::string_view(data_.get(), size_));
    size_ = 0;
  }

 private:
  const ChunkWriter& write_;
  std::unique_ptr<char[]> data_;
  std::size_t size_ = 0;
};

// Writes `value` at `out` (byte order swapped when `swap`); returns the byte after it.
template <typename T>
char* put_bytes(char* out, T value, bool swap) {
  char buffer[sizeof(T)];
  std::memcpy(buffer, &value, sizeof(T));
  if (swap)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(buffer[i], buffer[sizeof(T) - 1 - i]);
  std::memcpy(out, buffer, sizeof(T));
  return out + sizeof(T);
}

template <typename T>
void store_bytes(std::string& out, T value, bool swap) {
  char buffer[sizeof(T)];
  std::memcpy(buffer, &value, sizeof(T));
  if (swap)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(buffer[i], buffer[sizeof(T) - 1 - i]);
  out.append(buffer, sizeof(T));
}

}  // namespace fishbone::geom::io_detail
