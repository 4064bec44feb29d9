// Wavefront OBJ: "v x y z" and "f a b c ..." with the v, v/vt, v//vn and v/vt/vn corner forms,
// 1-based or negative (relative) indices. Texture coordinates, normals, groups, objects,
// smoothing groups and materials are ignored; polygons are fan-triangulated.

#include <fmt/format.h>
#include <algorithm>
#include <charconv>
#include <limits>

#include "geom/mesh/io_detail.h"
#include "geom/mesh/number_format.h"

namespace fishbone::geom::io_detail {

namespace {

// Statements that carry nothing fishbone uses (attributes, grouping, free-form geometry).
bool is_ignored_statement(std::string_view keyword) {
  static constexpr std::string_view ignored[] = {
      "vt",         "vn",        "vp",    "g",        "o",        "s",      "usemtl",
      "mtllib",     "l",         "p",     "mg",       "maplib",   "usemap", "lod",
      "shadow_obj", "trace_obj", "bevel", "c_interp", "d_interp", "ctech",  "stech",
      "cstype",     "deg",       "bmat",  "step",     "curv",     "curv2",  "surf",
      "parm",       "trim",      "hole",  "scrv",     "sp",       "end",    "con"};
  return std::find(std::begin(ignored), std::end(ignored), keyword) != std::end(ignored);
}

struct ForwardReference {
  int line;
  long long index;  // 0-based
};

class ObjReader {
 public:
  ObjReader(std::string_view bytes, const std::string& name) : scanner_(bytes, name, '#') {}

  ParsedMesh read() {
    while (scanner_.next_line()) {
      const std::string_view keyword = scanner_.token();
      if (keyword.empty()) continue;
      if (keyword == "v")
        read_vertex();
      else if (keyword == "f")
        read_face();
      else if (!is_ignored_statement(keyword))
        scanner_.fail(fmt::format("unknown OBJ statement '{}'", clipped(keyword)));
    }
    check_forward_references();
    finish_polygons(parsed_);
    return std::move(parsed_);
  }

 private:
  void read_vertex() {
    const double x = scanner_.number("x coordinate");
    const double y = scanner_.number("y coordinate");
    const double z = scanner_.number("z coordinate");
    parsed_.triangles.points.emplace_back(x, y, z);  // w and vertex colours are ignored
  }

  void read_face() {
    polygon_.clear();
    for (std::string_view corner = scanner_.token(); !corner.empty(); corner = scanner_.token())
      polygon_.push_back(vertex_index(corner));
    if (polygon_.size() < 3)
      scanner_.fail(fmt::format("face with {} vertices (at least 3 needed)", polygon_.size()));
    add_polygon(parsed_, polygon_);
  }

  // The vertex part of "v", "v/vt", "v//vn" or "v/vt/vn" as a 0-based index.
  int vertex_index(std::string_view corner) {
    const std::string_view text = corner.substr(0, corner.find('/'));
    long long index = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), index);
    if (!text.empty() && error == std::errc::result_out_of_range &&
        end == text.data() + text.size())
      scanner_.fail(fmt::format("vertex index '{}' out of range", clipped(text)));
    if (text.empty() || error != std::errc() || end != text.data() + text.size())
      scanner_.fail(fmt::format("expected a vertex index, found '{}'", clipped(corner)));
    const auto defined = static_cast<long long>(parsed_.triangles.points.size());
    if (index == 0) scanner_.fail("vertex index 0 (OBJ indices start at 1)");
    if (index < 0) {
      if (index < -defined)  // never negated: -LLONG_MIN does not exist
        scanner_.fail(fmt::format("vertex index {} out of range ({} vertices defined so far)",
                                  index, defined));
      return static_cast<int>(defined + index);
    }
    if (index > std::numeric_limits<int>::max())
      scanner_.fail(fmt::format("vertex index {} out of range", index));
    // OBJ lets a face name a vertex defined further down; checked once all are known.
    if (index > defined) forward_.push_back({scanner_.line(), index - 1});
    return static_cast<int>(index - 1);
  }

  void check_forward_references() {
    const auto defined = static_cast<long long>(parsed_.triangles.points.size());
    for (const auto& reference : forward_)
      if (reference.index >= defined)
        throw MeshFileError(scanner_.name(), reference.line,
                            fmt::format("vertex index {} out of range ({} vertices)",
                                        reference.index + 1, defined));
  }

  TextScanner scanner_;
  ParsedMesh parsed_;
  std::vector<int> polygon_;
  std::vector<ForwardReference> forward_;
};

}  // namespace

ParsedMesh parse_obj(std::string_view bytes, const std::string& name) {
  return ObjReader(bytes, name).read();
}

void write_obj(const IndexedTriangles& mesh, const WriteOptions& options, const ChunkWriter& write,
               FormatCache* cache) {
  std::string comment;
  for (std::string_view line : comment_lines(options.comment)) {
    comment += line.empty() ? "#" : "# ";
    comment += line;
    comment += '\n';
  }
  if (!comment.empty()) write(comment);
  write_point_lines(mesh.points, "v", cache ? &cache->points : nullptr, write);
  write_triangle_lines(mesh.triangles, "f", 1, cache ? &cache->triangles : nullptr, write);
}

std::string format_obj(const IndexedTriangles& mesh, const WriteOptions& options) {
  return collect(mesh.points.size() * 64 + mesh.triangles.size() * 24 + options.comment.size() + 64,
                 [&](const ChunkWriter& write) { write_obj(mesh, options, write, nullptr); });
}

}  // namespace fishbone::geom::io_detail
