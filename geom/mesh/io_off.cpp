// Object File Format: an optional keyword line ("OFF", "COFF", "NOFF", "CNOFF", "STOFF", ...),
// the counts "vertices faces edges", one vertex per line, one polygon per line
// ("n i0 ... i(n-1)", 0-based). Extra columns (colours, normals, texture coordinates) are
// skipped; '#' starts a comment. 4D ("4OFF"), n-dimensional ("nOFF") and binary OFF are refused.

#include <fmt/format.h>
#include <algorithm>
#include <charconv>
#include <limits>

#include "geom/mesh/io_detail.h"
#include "geom/mesh/number_format.h"

namespace fishbone::geom::io_detail {

namespace {

bool is_integer(std::string_view token) {
  long long value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  return !token.empty() && error == std::errc() && end == token.data() + token.size();
}

// Checks the keyword; the letters before "OFF" name per-vertex extras, which are skipped.
void check_keyword(TextScanner& scanner, std::string_view keyword) {
  if (keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF")
    scanner.fail(
        fmt::format("expected the OFF keyword or the counts line, found '{}'", clipped(keyword)));
  std::string_view prefix = keyword.substr(0, keyword.size() - 3);
  if (prefix.starts_with("ST")) prefix.remove_prefix(2);
  if (prefix.starts_with("C")) prefix.remove_prefix(1);
  if (prefix.starts_with("N")) prefix.remove_prefix(1);
  if (prefix == "4" || prefix == "n")
    scanner.fail(fmt::format("{} (not 3-dimensional) is not supported", keyword));
  if (!prefix.empty()) scanner.fail(fmt::format("unknown OFF variant '{}'", clipped(keyword)));
}

class OffReader {
 public:
  OffReader(std::string_view bytes, const std::string& name) : scanner_(bytes, name, '#') {}

  ParsedMesh read() {
    read_header();
    auto& points = parsed_.triangles.points;
    // The counts are the header's word: reserve no more than the file can hold (a vertex
    // line has at least 6 bytes, "0 0 0\n", a face at least 8, "3 0 1 2\n").
    const auto most = [&](long long count, std::size_t line_bytes) {
      return std::min(static_cast<std::size_t>(count), scanner_.bytes_left() / line_bytes);
    };
    points.reserve(most(vertex_count_, 6));
    parsed_.triangles.triangles.reserve(most(face_count_, 8));
    for (long long i = 0; i < vertex_count_; ++i) {
      if (!scanner_.next_nonblank_line())
        scanner_.fail(fmt::format("file ends after {} of {} vertices", i, vertex_count_));
      const double x = scanner_.number("x coordinate");
      const double y = scanner_.number("y coordinate");
      const double z = scanner_.number("z coordinate");
      points.emplace_back(x, y, z);
    }
    for (long long i = 0; i < face_count_; ++i) {
      if (!scanner_.next_nonblank_line())
        scanner_.fail(fmt::format("file ends after {} of {} faces", i, face_count_));
      read_face();
    }
    count_trailing_lines();
    finish_polygons(parsed_);
    return std::move(parsed_);
  }

 private:
  void read_header() {
    if (!scanner_.next_nonblank_line()) scanner_.fail("empty file (no OFF header)");
    std::string_view first = scanner_.token();
    if (!is_integer(first)) {
      check_keyword(scanner_, first);
      if (scanner_.line_done() && !scanner_.next_nonblank_line())
        scanner_.fail("file ends before the counts line");
      std::string_view next = scanner_.token();
      if (next == "BINARY") scanner_.fail("binary OFF is not supported");
      first = next;
    }
    vertex_count_ = count(first, "vertex count");
    face_count_ = count(scanner_.token(), "face count");
    if (!scanner_.line_done()) count(scanner_.token(), "edge count");  // unused, but a number
  }

  long long count(std::string_view token, std::string_view what) {
    long long value = -1;
    const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
    const bool whole = !token.empty() && end == token.data() + token.size();
    if (whole && (error == std::errc::result_out_of_range ||
                  (error == std::errc() && value > std::numeric_limits<int>::max())))
      scanner_.fail(fmt::format("the {} '{}' is too large (at most {})", what, clipped(token),
                                std::numeric_limits<int>::max()));
    if (!whole || error != std::errc() || value < 0)
      scanner_.fail(fmt::format("expected the {}, found '{}'", what, clipped(token)));
    return value;
  }

  void read_face() {
    const long long corners = scanner_.integer("the face's vertex count");
    if (corners < 3)
      scanner_.fail(fmt::format("face with {} vertices (at least 3 needed)", corners));
    polygon_.clear();
    for (long long k = 0; k < corners; ++k) {
      const long long index = scanner_.integer("a vertex index");
      if (index < 0 || index >= vertex_count_)
        scanner_.fail(
            fmt::format("vertex index {} out of range ({} vertices)", index, vertex_count_));
      polygon_.push_back(static_cast<int>(index));
    }
    add_polygon(parsed_, polygon_);  // colour columns after the indices are skipped
  }

  void count_trailing_lines() {
    const int first_extra = scanner_.line() + 1;
    int extra = 0;
    while (scanner_.next_nonblank_line()) ++extra;
    if (extra > 0)
      parsed_.warnings.push_back(fmt::format(
          "{} {} after the last face ignored (from line {}; the header promises {} vertices "
          "and {} faces)",
          extra, extra == 1 ? "line" : "lines", first_extra, vertex_count_, face_count_));
  }

  TextScanner scanner_;
  ParsedMesh parsed_;
  long long vertex_count_ = 0;
  long long face_count_ = 0;
  std::vector<int> polygon_;
};

}  // namespace

ParsedMesh parse_off(std::string_view bytes, const std::string& name) {
  return OffReader(bytes, name).read();
}

void write_off(const IndexedTriangles& mesh, const WriteOptions& options, const ChunkWriter& write,
               FormatCache* cache) {
  std::string header = "OFF\n";
  append_int(header, static_cast<long long>(mesh.points.size()));
  header += ' ';
  append_int(header, static_cast<long long>(mesh.triangles.size()));
  header += " 0\n";
  write(header);
  write_point_lines(mesh.points, "", cache ? &cache->points : nullptr, write);
  write_triangle_lines(mesh.triangles, "3", 0, cache ? &cache->triangles : nullptr, write);
  // The comment goes last: OpenMesh's OFF reader (and others) stop at '#' lines between the
  // header and the data, silently reading an empty mesh; all accept them at the end.
  std::string comment;
  for (std::string_view line : comment_lines(options.comment)) {
    comment += line.empty() ? "#" : "# ";
    comment += line;
    comment += '\n';
  }
  if (!comment.empty()) write(comment);
}

std::string format_off(const IndexedTriangles& mesh, const WriteOptions& options) {
  return collect(mesh.points.size() * 64 + mesh.triangles.size() * 24 + options.comment.size() + 64,
                 [&](const ChunkWriter& write) { write_off(mesh, options, write, nullptr); });
}

}  // namespace fishbone::geom::io_detail
