// STL, ascii and binary. STL stores every triangle with its own three single-precision corners,
// so the reader welds corners into shared vertices: exactly equal points by default, points
// within ReadOptions::weld_tolerance when it is set. Written coordinates are rounded to float.

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <unordered_map>

#include "geom/mesh/io_detail.h"
#include "geom/mesh/number_format.h"

namespace fishbone::geom::io_detail {

namespace {

constexpr std::size_t header_bytes = 80;
constexpr std::size_t triangle_bytes = 50;

bool starts_with_solid(std::string_view bytes) {
  std::size_t start = 0;
  while (start < bytes.size() && (is_blank(bytes[start]) || bytes[start] == '\n')) ++start;
  return bytes.substr(start, 5) == "solid" &&
         (bytes.size() == start + 5 || is_blank(bytes[start + 5]) || bytes[start + 5] == '\n');
}

// Calls `corner(point)` for every corner of a binary STL in file order.
template <typename Corner>
void for_each_binary_corner(std::string_view bytes, const std::string& name, std::uint32_t count,
                            Corner&& corner) {
  const bool swap = !host_is_little_endian();
  const char* triangle = bytes.data() + header_bytes + 4;
  for (std::uint32_t t = 0; t < count; ++t, triangle += triangle_bytes) {
    for (int k = 0; k < 3; ++k) {
      double xyz[3];
      for (int axis = 0; axis < 3; ++axis) {
        // 12 bytes of facet normal come first; the normal is recomputed, never read.
        const float value = load_bytes<float>(triangle + 12 + 12 * k + 4 * axis, swap);
        if (!std::isfinite(value))
          throw MeshFileError(name, 0,
                              fmt::format("triangle {}: coordinate is not finite ({})", t,
                                          format_number(static_cast<double>(value))));
        xyz[axis] = static_cast<double>(value);
      }
      corner(Vec3(xyz[0], xyz[1], xyz[2]));
    }
  }
}

std::vector<Vec3> read_binary_corners(std::string_view bytes, const std::string& name,
                                      std::uint32_t count) {
  std::vector<Vec3> corners;
  corners.reserve(3 * std::size_t{count});
  for_each_binary_corner(bytes, name, count, [&](const Vec3& p) { corners.push_back(p); });
  return corners;
}

class AsciiStlReader {
 public:
  AsciiStlReader(std::string_view bytes, const std::string& name) : scanner_(bytes, name) {}

  std::vector<Vec3> read() {
    std::string_view word = next_word();
    while (!word.empty()) {
      if (word != "solid")
        scanner_.fail(fmt::format("expected 'solid', found '{}'", clipped(word)));
      scanner_.rest_of_line();  // the solid's name
      for (word = next_word(); word == "facet"; word = next_word()) read_facet();
      if (word != "endsolid")
        scanner_.fail(word.empty() ? std::string("file ends before 'endsolid'")
                                   : fmt::format("expected 'facet' or 'endsolid', found '{}'",
                                                 clipped(word)));
      scanner_.rest_of_line();
      word = next_word();  // several solids may follow each other
    }
    return std::move(corners_);
  }

 private:
  // The next token, on this line or a later one; empty at the end of the text.
  std::string_view next_word() {
    for (;;) {
      const std::string_view word = scanner_.token();
      if (!word.empty()) return word;
      if (!scanner_.next_line()) return {};
    }
  }

  void expect(std::string_view keyword) {
    const std::string_view word = next_word();
    if (word != keyword)
      scanner_.fail(word.empty()
                        ? fmt::format("file ends where '{}' was expected", keyword)
                        : fmt::format("expected '{}', found '{}'", keyword, clipped(word)));
  }

  void read_facet() {
    expect("normal");
    for (int axis = 0; axis < 3; ++axis)  // recomputed from the corners, so not parsed
      if (scanner_.token().empty()) scanner_.fail("expected 3 normal components");
    expect("outer");
    expect("loop");
    for (int k = 0; k < 3; ++k) {
      expect("vertex");
      const float x = scanner_.float_number("x coordinate");
      const float y = scanner_.float_number("y coordinate");
      const float z = scanner_.float_number("z coordinate");
      corners_.emplace_back(static_cast<double>(x), static_cast<double>(y), static_cast<double>(z));
    }
    expect("endloop");
    expect("endfacet");
  }

  TextScanner scanner_;
  std::vector<Vec3> corners_;
};

struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};

struct CellHash {
  std::size_t operator()(const CellKey& key) const {
    std::uint64_t h = static_cast<std::uint64_t>(key.x) * 0x9E3779B97F4A7C15ULL;
    h ^= static_cast<std::uint64_t>(key.y) + 0x7F4A7C159E3779B9ULL + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(key.z) + 0x94D049BB133111EBULL + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h ^ (h >> 31));
  }
};

// Exact weld: the bit patterns of the coordinates (with -0 taken as +0) are the key. The map
// is only looked up, never iterated, so vertex numbers follow the file order.
CellKey exact_key(const Vec3& p) {
  CellKey key{};
  std::int64_t* fields[3] = {&key.x, &key.y, &key.z};
  for (int axis = 0; axis < 3; ++axis) {
    const double value = p[axis] == 0 ? 0.0 : p[axis];
    std::memcpy(fields[axis], &value, sizeof(double));
  }
  return key;
}

std::int64_t cell_of(double value, double size) {
  constexpr double limit = 4.0e18;  // clamped cells merge: slower, never wrong
  const double cell = std::floor(value / size);
  return static_cast<std::int64_t>(std::clamp(cell, -limit, limit));
}

// Open addressing over the vertices made so far (linear probing; grown at half full): only
// looked up, never iterated, so vertex numbers follow the file order.
class ExactWeld {
 public:
  explicit ExactWeld(std::size_t expected) {
    std::size_t size = 64;
    while (size < 2 * expected) size *= 2;
    slots_.assign(size, -1);
  }

  // The vertex at `point` (exactly; -0 as +0), made (appended to `points`) if new.
  int vertex(const Vec3& point, std::vector<Vec3>& points) {
    const CellKey key = exact_key(point);
    std::size_t slot = first_slot(key);
    for (;; slot = (slot + 1) & (slots_.size() - 1)) {
      const int found = slots_[slot];
      if (found < 0) break;
      if (exact_key(points[static_cast<std::size_t>(found)]) == key) return found;
    }
    const int made = static_cast<int>(points.size());
    points.push_back(point);
    slots_[slot] = made;
    if (2 * points.size() > slots_.size()) grow(points);
    return made;
  }

 private:
  // The key's hash, its high bits mixed into the low ones the mask keeps (whole-number
  // coordinates have all-zero low mantissa bits).
  std::size_t first_slot(const CellKey& key) const {
    std::uint64_t h = CellHash{}(key);
    h ^= h >> 33;
    h *= 0xFF51AFD7ED558CCDULL;
    h ^= h >> 33;
    return static_cast<std::size_t>(h) & (slots_.size() - 1);
  }

  void grow(const std::vector<Vec3>& points) {
    slots_.assign(2 * slots_.size(), -1);
    for (std::size_t v = 0; v < points.size(); ++v) {
      std::size_t slot = first_slot(exact_key(points[v]));
      while (slots_[slot] >= 0) slot = (slot + 1) & (slots_.size() - 1);
      slots_[slot] = static_cast<int>(v);
    }
  }

  std::vector<int> slots_;
};

IndexedTriangles weld_exact(const std::vector<Vec3>& corners) {
  IndexedTriangles mesh;
  // A closed mesh has about one vertex per six corners.
  ExactWeld weld(corners.size() / 6 + 1);
  mesh.points.reserve(corners.size() / 6 + 1);
  mesh.triangles.resize(corners.size() / 3);
  for (std::size_t c = 0; c < corners.size(); ++c)
    mesh.triangles[c / 3][c % 3] = weld.vertex(corners[c], mesh.points);
  return mesh;
}

// Tolerance weld on a grid of cells of the tolerance's size: a corner joins the nearest vertex
// made so far within the tolerance (ties: the earlier vertex), else it starts a new vertex at
// its own position. The result depends on the file order only.
IndexedTriangles weld_within(const std::vector<Vec3>& corners, double tolerance) {
  IndexedTriangles mesh;
  std::unordered_map<CellKey, int, CellHash> first_in_cell;
  std::vector<int> next_in_cell;
  mesh.triangles.resize(corners.size() / 3);
  const double reach = tolerance * tolerance;
  // Cells are at least 2^-30 of the largest coordinate: any size >= the tolerance finds every
  // neighbour, and a tiny tolerance (1e-300) would otherwise clamp every cell index to one
  // cell and make the search quadratic.
  double extent = 0;
  for (const Vec3& p : corners)
    for (int axis = 0; axis < 3; ++axis) extent = std::max(extent, std::abs(p[axis]));
  const double cell_size = std::max(tolerance, std::ldexp(extent, -30));
  for (std::size_t c = 0; c < corners.size(); ++c) {
    const Vec3& p = corners[c];
    const CellKey cell{cell_of(p[0], cell_size), cell_of(p[1], cell_size),
                       cell_of(p[2], cell_size)};
    int best = -1;
    double best_distance = 0;
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const auto found = first_in_cell.find({cell.x + dx, cell.y + dy, cell.z + dz});
          if (found == first_in_cell.end()) continue;
          for (int v = found->second; v >= 0; v = next_in_cell[static_cast<std::size_t>(v)]) {
            const double distance = (mesh.points[static_cast<std::size_t>(v)] - p).sqrnorm();
            if (distance <= reach &&
                (best < 0 || distance < best_distance || (distance == best_distance && v < best))) {
              best = v;
              best_distance = distance;
            }
          }
        }
    if (best < 0) {
      best = static_cast<int>(mesh.points.size());
      mesh.points.push_back(p);
      auto [entry, added] = first_in_cell.try_emplace(cell, -1);
      next_in_cell.push_back(entry->second);
      entry->second = best;
    }
    mesh.triangles[c / 3][c % 3] = best;
  }
  return mesh;
}

// The first comment line, printable ASCII only, at most 80 bytes.
std::string solid_name(const WriteOptions& options) {
  const auto lines = comment_lines(options.comment);
  std::string name(lines.empty() ? std::string_view() : lines.front().substr(0, header_bytes));
  for (char& c : name)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) == 0x7f) c = ' ';
  return name;
}

float to_float(double value) {
  if (std::abs(value) > static_cast<double>(std::numeric_limits<float>::max()))
    throw GeometryError(fmt::format("coordinate {} is outside the single-precision range of STL",
                                    format_number(value)));
  return static_cast<float>(value);
}

std::array<float, 12> facet_floats(const IndexedTriangles& mesh,
                                   const std::array<int, 3>& triangle) {
  const Vec3& a = mesh.points[static_cast<std::size_t>(triangle[0])];
  const Vec3& b = mesh.points[static_cast<std::size_t>(triangle[1])];
  const Vec3& c = mesh.points[static_cast<std::size_t>(triangle[2])];
  Vec3 normal = OpenMesh::cross(b - a, c - a);
  const double length = normal.norm();
  normal = length > 0 && std::isfinite(length) ? Vec3(normal / length) : Vec3(0, 0, 0);
  std::array<float, 12> values{};
  const Vec3* vectors[4] = {&normal, &a, &b, &c};
  for (std::size_t v = 0; v < 4; ++v)
    for (std::size_t axis = 0; axis < 3; ++axis)
      values[3 * v + axis] = to_float((*vectors[v])[static_cast<int>(axis)]);
  return values;
}

void write_binary(const IndexedTriangles& mesh, const WriteOptions& options,
                  const ChunkWriter& write) {
  std::string header = solid_name(options);
  // Readers that sniff for ascii STL by a leading "solid" would misread the file.
  if (header.starts_with("solid")) header = ("# " + header).substr(0, header_bytes);
  header.resize(header_bytes, '\0');
  const bool swap = !host_is_little_endian();
  header.resize(header_bytes + 4);
  put_bytes(header.data() + header_bytes, static_cast<std::uint32_t>(mesh.triangles.size()), swap);
  write(header);
  ChunkBuffer out(write);
  for (const auto& triangle : mesh.triangles) {
    char* at = out.room(triangle_bytes);
    for (float value : facet_floats(mesh, triangle)) at = put_bytes(at, value, swap);
    out.done(put_bytes(at, std::uint16_t{0}, swap));
  }
  out.flush();
}

std::string format_ascii(const IndexedTriangles& mesh, const WriteOptions& options) {
  const std::string name = solid_name(options);
  const std::string solid_line = name.empty() ? std::string() : " " + name;
  std::string out = "solid" + solid_line + "\n";
  out.reserve(mesh.triangles.size() * 200 + 64);
  for (const auto& triangle : mesh.triangles) {
    const auto values = facet_floats(mesh, triangle);
    for (std::size_t v = 0; v < 4; ++v) {
      out += v == 0 ? "  facet normal" : "      vertex";
      for (std::size_t axis = 0; axis < 3; ++axis) {
        out += ' ';
        append_number(out, values[3 * v + axis]);
      }
      out += v == 0 ? "\n    outer loop\n" : "\n";
    }
    out += "    endloop\n  endfacet\n";
  }
  out += "endsolid" + solid_line + "\n";
  return out;
}

}  // namespace

ParsedMesh parse_stl(std::string_view bytes, const std::string& name, double weld_tolerance) {
  std::vector<Vec3> corners;
  const std::uint32_t count =
      bytes.size() >= header_bytes + 4
          ? load_bytes<std::uint32_t>(bytes.data() + header_bytes, !host_is_little_endian())
          : 0;
  const std::size_t binary_size = header_bytes + 4 + triangle_bytes * std::size_t{count};
  if (bytes.size() >= header_bytes + 4 && bytes.size() == binary_size && weld_tolerance == 0) {
    // Welded as read: no array of every corner (72 bytes a triangle) is made.
    ParsedMesh parsed;
    IndexedTriangles& mesh = parsed.triangles;
    ExactWeld weld(count / 2 + 1);
    mesh.points.reserve(count / 2 + 1);
    mesh.triangles.resize(count);
    std::size_t c = 0;
    for_each_binary_corner(bytes, name, count, [&](const Vec3& p) {
      mesh.triangles[c / 3][c % 3] = weld.vertex(p, mesh.points);
      ++c;
    });
    return parsed;
  }
  if (bytes.size() >= header_bytes + 4 && bytes.size() == binary_size)
    corners = read_binary_corners(bytes, name, count);
  // A binary header may start with "solid" too: text never holds a NUL byte, binary data does.
  else if (starts_with_solid(bytes) && bytes.find('\0') == std::string_view::npos)
    corners = AsciiStlReader(bytes, name).read();
  else if (bytes.size() >= header_bytes + 4)
    throw MeshFileError(name, 0,
                        fmt::format("binary STL of {} triangles needs {} bytes, the file "
                                    "has {} (truncated or not STL)",
                                    count, binary_size, bytes.size()));
  else
    throw MeshFileError(name, 0, "not an STL file (too short for binary STL, no 'solid' keyword)");
  ParsedMesh parsed;
  parsed.triangles =
      weld_tolerance > 0 ? weld_within(corners, weld_tolerance) : weld_exact(corners);
  return parsed;
}

std::string format_stl(const IndexedTriangles& mesh, const WriteOptions& options) {
  if (!options.binary) return format_ascii(mesh, options);
  std::string out;
  out.reserve(header_bytes + 4 + mesh.triangles.size() * triangle_bytes);
  write_binary(mesh, options, [&](std::string_view bytes) { out += bytes; });
  return out;
}

void write_stl(const IndexedTriangles& mesh, const WriteOptions& options,
               const ChunkWriter& write) {
  if (options.binary)
    write_binary(mesh, options, write);
  else
    write(format_ascii(mesh, options));
}

}  // namespace fishbone::geom::io_detail
