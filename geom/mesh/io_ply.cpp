// Stanford PLY: ascii, binary_little_endian and binary_big_endian. The "vertex" element's x, y,
// z (any scalar type) and the "face" element's "vertex_indices" (or "vertex_index") list (any
// integer count and index types) are read; every other property and element is skipped by its
// declared layout. Written: double x, y, z and "list uchar int vertex_indices".

#include <fmt/format.h>
#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>

#include "geom/mesh/io_detail.h"
#include "geom/mesh/number_format.h"

namespace fishbone::geom::io_detail {

namespace {

enum class PlyType { int8, uint8, int16, uint16, int32, uint32, float32, float64 };
enum class PlyEncoding { ascii, little_endian, big_endian };

std::optional<PlyType> ply_type(std::string_view name) {
  struct Named {
    std::string_view name;
    PlyType type;
  };
  static constexpr Named types[] = {
      {"char", PlyType::int8},      {"int8", PlyType::int8},       {"uchar", PlyType::uint8},
      {"uint8", PlyType::uint8},    {"short", PlyType::int16},     {"int16", PlyType::int16},
      {"ushort", PlyType::uint16},  {"uint16", PlyType::uint16},   {"int", PlyType::int32},
      {"int32", PlyType::int32},    {"uint", PlyType::uint32},     {"uint32", PlyType::uint32},
      {"float", PlyType::float32},  {"float32", PlyType::float32}, {"double", PlyType::float64},
      {"float64", PlyType::float64}};
  for (const auto& entry : types)
    if (entry.name == name) return entry.type;
  return std::nullopt;
}

std::size_t type_size(PlyType type) {
  switch (type) {
    case PlyType::int8:
    case PlyType::uint8:
      return 1;
    case PlyType::int16:
    case PlyType::uint16:
      return 2;
    case PlyType::int32:
    case PlyType::uint32:
    case PlyType::float32:
      return 4;
    case PlyType::float64:
      return 8;
  }
  return 0;
}

bool is_integer_type(PlyType type) {
  return type != PlyType::float32 && type != PlyType::float64;
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::float32;  // of the items, for a list
  bool list = false;
  PlyType count_type = PlyType::uint8;
};

struct PlyElement {
  std::string name;
  long long count = 0;
  std::vector<PlyProperty> properties;
  int line = 0;  // of its "element" header line
};

struct PlyHeader {
  PlyEncoding encoding = PlyEncoding::ascii;
  std::vector<PlyElement> elements;
  std::size_t data_offset = 0;
};

// What the reader takes from the two elements it knows, as property positions.
struct PlyLayout {
  int vertex_element = -1;
  int coordinate[3] = {-1, -1, -1};  // property index of x, y, z
  int face_element = -1;
  int indices = -1;  // property index of the vertex index list
  long long vertex_count = 0;
};

void read_format_line(TextScanner& scanner, PlyHeader& header) {
  const std::string_view encoding = scanner.token();
  if (encoding == "ascii")
    header.encoding = PlyEncoding::ascii;
  else if (encoding == "binary_little_endian")
    header.encoding = PlyEncoding::little_endian;
  else if (encoding == "binary_big_endian")
    header.encoding = PlyEncoding::big_endian;
  else
    scanner.fail(fmt::format("unknown PLY format '{}'", clipped(encoding)));
  if (scanner.token() != "1.0") scanner.fail("unsupported PLY version (expected 1.0)");
}

PlyType read_type(TextScanner& scanner) {
  const std::string_view name = scanner.token();
  const auto type = ply_type(name);
  if (!type) scanner.fail(fmt::format("unknown PLY property type '{}'", clipped(name)));
  return *type;
}

PlyHeader read_header(TextScanner& scanner) {
  PlyHeader header;
  if (!scanner.next_line() || scanner.rest_of_line() != "ply")
    scanner.fail("not a PLY file (the first line must be 'ply')");
  bool has_format = false;
  while (scanner.next_line()) {
    const std::string_view keyword = scanner.token();
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "format") {
      read_format_line(scanner, header);
      has_format = true;
    } else if (keyword == "element") {
      PlyElement element;
      element.name = std::string(scanner.token());
      element.line = scanner.line();
      element.count = scanner.integer("the element count");
      if (element.count > std::numeric_limits<int>::max())
        scanner.fail(fmt::format("element count {} is too large (at most {})", element.count,
                                 std::numeric_limits<int>::max()));
      if (element.name.empty() || element.count < 0)
        scanner.fail("bad element line (expected 'element <name> <count>')");
      header.elements.push_back(std::move(element));
    } else if (keyword == "property") {
      if (header.elements.empty()) scanner.fail("'property' before any 'element'");
      PlyProperty property;
      std::string_view type = scanner.token();
      if (type == "list") {
        property.list = true;
        property.count_type = read_type(scanner);
        if (!is_integer_type(property.count_type))
          scanner.fail("a list count must be an integer type");
        property.type = read_type(scanner);
      } else {
        const auto scalar = ply_type(type);
        if (!scalar) scanner.fail(fmt::format("unknown PLY property type '{}'", clipped(type)));
        property.type = *scalar;
      }
      property.name = std::string(scanner.token());
      if (property.name.empty()) scanner.fail("property without a name");
      header.elements.back().properties.push_back(std::move(property));
    } else if (keyword == "end_header") {
      if (!has_format) scanner.fail("no 'format' line before 'end_header'");
      header.data_offset = scanner.offset_after_line();
      return header;
    } else {
      scanner.fail(fmt::format("unknown PLY header line '{}'", clipped(keyword)));
    }
  }
  scanner.fail("file ends before 'end_header'");
}

PlyLayout find_layout(const TextScanner& scanner, const PlyHeader& header) {
  PlyLayout layout;
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const PlyElement& element = header.elements[e];
    if (element.name == "vertex" && layout.vertex_element < 0) {
      layout.vertex_element = static_cast<int>(e);
      layout.vertex_count = element.count;
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const PlyProperty& property = element.properties[p];
        const int axis = property.name == "x"   ? 0
                         : property.name == "y" ? 1
                         : property.name == "z" ? 2
                                                : -1;
        if (axis >= 0 && !property.list && layout.coordinate[axis] < 0)
          layout.coordinate[axis] = static_cast<int>(p);
      }
      for (int axis = 0; axis < 3; ++axis)
        if (layout.coordinate[axis] < 0)
          throw MeshFileError(
              scanner.name(), element.line,
              fmt::format("the vertex element has no scalar property '{}'", "xyz"[axis]));
    } else if (element.name == "face" && layout.face_element < 0) {
      layout.face_element = static_cast<int>(e);
      for (std::size_t p = 0; p < element.properties.size(); ++p) {
        const PlyProperty& property = element.properties[p];
        if (property.list && is_integer_type(property.type) &&
            (property.name == "vertex_indices" || property.name == "vertex_index")) {
          layout.indices = static_cast<int>(p);
          break;
        }
      }
      if (layout.indices < 0 && element.count > 0)
        throw MeshFileError(scanner.name(), element.line,
                            "the face element has no integer list 'vertex_indices'");
    }
  }
  if (layout.vertex_element < 0)
    throw MeshFileError(scanner.name(), scanner.line(), "no 'vertex' element in the PLY header");
  return layout;
}

// The fewest bytes one item of the element takes: binary, its scalars and list counts; ascii,
// a character and a separator per value. What a header's count may reserve is bounded by it.
std::size_t smallest_item_bytes(const PlyElement& element, PlyEncoding encoding) {
  std::size_t bytes = 0;
  for (const auto& property : element.properties)
    bytes += encoding == PlyEncoding::ascii ? 2
             : property.list                ? type_size(property.count_type)
                                            : type_size(property.type);
  return bytes;
}

// At most `count` items, and no more than `data_bytes` can hold.
std::size_t reservation(const PlyElement& element, PlyEncoding encoding, std::size_t data_bytes) {
  const std::size_t item = smallest_item_bytes(element, encoding);
  if (item == 0) return 0;
  return std::min(static_cast<std::size_t>(element.count), data_bytes / item);
}

std::string element_items(long long count, const std::string& name) {
  return fmt::format("{} '{}' {}", count, name, count == 1 ? "element" : "elements");
}

constexpr std::string_view coordinate_names[] = {"x coordinate", "y coordinate", "z coordinate"};

// ---- ascii data -----------------------------------------------------------------------------

class AsciiPlyReader {
 public:
  AsciiPlyReader(TextScanner& scanner, const PlyHeader& header, const PlyLayout& layout)
      : scanner_(scanner), header_(header), layout_(layout) {}

  void read(ParsedMesh& parsed) {
    for (std::size_t e = 0; e < header_.elements.size(); ++e) {
      const PlyElement& element = header_.elements[e];
      for (long long i = 0; i < element.count; ++i) {
        if (!scanner_.next_nonblank_line())
          scanner_.fail(fmt::format("file ends after {} of {}", i,
                                    element_items(element.count, element.name)));
        if (static_cast<int>(e) == layout_.vertex_element)
          read_vertex(element, parsed);
        else if (static_cast<int>(e) == layout_.face_element)
          read_face(element, parsed);
        else
          for (const auto& property : element.properties) skip(property);
        if (!scanner_.line_done())
          scanner_.fail(fmt::format("more values than the '{}' element declares", element.name));
      }
    }
    int extra = 0;
    const int first_extra = scanner_.line() + 1;
    while (scanner_.next_nonblank_line()) ++extra;
    if (extra > 0)
      parsed.warnings.push_back(fmt::format("{} {} after the last element ignored (from line {})",
                                            extra, extra == 1 ? "line" : "lines", first_extra));
  }

 private:
  void skip(const PlyProperty& property) {
    const long long items = property.list ? list_count() : 1;
    for (long long k = 0; k < items; ++k)
      if (scanner_.token().empty())
        scanner_.fail(fmt::format("expected a value for property '{}', found the end of the line",
                                  property.name));
  }

  long long list_count() {
    const long long count = scanner_.integer("a list count");
    if (count < 0) scanner_.fail(fmt::format("negative list count {}", count));
    return count;
  }

  void read_vertex(const PlyElement& element, ParsedMesh& parsed) {
    double xyz[3] = {0, 0, 0};
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      int axis = -1;
      for (int a = 0; a < 3; ++a)
        if (layout_.coordinate[a] == static_cast<int>(p)) axis = a;
      if (axis < 0)
        skip(element.properties[p]);
      else
        xyz[axis] = scanner_.number(coordinate_names[axis]);
    }
    parsed.triangles.points.emplace_back(xyz[0], xyz[1], xyz[2]);
  }

  void read_face(const PlyElement& element, ParsedMesh& parsed) {
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      if (static_cast<int>(p) != layout_.indices) {
        skip(element.properties[p]);
        continue;
      }
      const long long corners = list_count();
      if (corners < 3)
        scanner_.fail(fmt::format("face with {} vertices (at least 3 needed)", corners));
      polygon_.clear();
      for (long long k = 0; k < corners; ++k) {
        const long long index = scanner_.integer("a vertex index");
        if (index < 0 || index >= layout_.vertex_count)
          scanner_.fail(fmt::format("vertex index {} out of range ({} vertices)", index,
                                    layout_.vertex_count));
        polygon_.push_back(static_cast<int>(index));
      }
      add_polygon(parsed, polygon_);
    }
  }

  TextScanner& scanner_;
  const PlyHeader& header_;
  const PlyLayout& layout_;
  std::vector<int> polygon_;
};

// ---- binary data ----------------------------------------------------------------------------

struct EndOfData {};  // thrown by ByteReader, turned into a MeshFileError with context

class ByteReader {
 public:
  ByteReader(std::string_view bytes, std::size_t offset, bool swap)
      : bytes_(bytes), position_(offset), swap_(swap) {}

  // The next value of the given type, as a double (coordinates) or an integer (indices and
  // list counts: the header admits no float type for those).
  double scalar(PlyType type) { return read<double>(type); }
  long long integer(PlyType type) { return read<long long>(type); }

  void skip(std::size_t count) {
    if (bytes_.size() - position_ < count) throw EndOfData{};
    position_ += count;
  }

  std::size_t remaining() const { return bytes_.size() - position_; }

  // The next `count` bytes, or null when fewer remain; nothing is consumed.
  const char* peek(std::size_t count) const {
    return bytes_.size() - position_ < count ? nullptr : bytes_.data() + position_;
  }

  // A value of type T stored at `bytes` in the file's byte order.
  template <typename T>
  T value_at(const char* bytes) const {
    return load_bytes<T>(bytes, swap_);
  }

 private:
  // Loads a value of the C++ type `type` names, converted to R.
  template <typename R>
  R read(PlyType type) {
    switch (type) {
      case PlyType::int8:
        return static_cast<R>(load<std::int8_t>());
      case PlyType::uint8:
        return static_cast<R>(load<std::uint8_t>());
      case PlyType::int16:
        return static_cast<R>(load<std::int16_t>());
      case PlyType::uint16:
        return static_cast<R>(load<std::uint16_t>());
      case PlyType::int32:
        return static_cast<R>(load<std::int32_t>());
      case PlyType::uint32:
        return static_cast<R>(load<std::uint32_t>());
      case PlyType::float32:
        return static_cast<R>(load<float>());
      case PlyType::float64:
        return static_cast<R>(load<double>());
    }
    return R{};
  }

  template <typename T>
  T load() {
    if (bytes_.size() - position_ < sizeof(T)) throw EndOfData{};
    const T value = load_bytes<T>(bytes_.data() + position_, swap_);
    position_ += sizeof(T);
    return value;
  }

  std::string_view bytes_;
  std::size_t position_;
  bool swap_;
};

class BinaryPlyReader {
 public:
  BinaryPlyReader(std::string_view bytes, const std::string& name, const PlyHeader& header,
                  const PlyLayout& layout)
      : reader_(bytes, header.data_offset,
                (header.encoding == PlyEncoding::little_endian) != host_is_little_endian()),
        name_(name),
        header_(header),
        layout_(layout) {}

  void read(ParsedMesh& parsed) {
    for (std::size_t e = 0; e < header_.elements.size(); ++e) {
      const PlyElement& element = header_.elements[e];
      // Items without properties hold no bytes: nothing to read, however many are declared.
      if (element.properties.empty()) continue;
      long long i = 0;
      try {
        if (static_cast<int>(e) == layout_.vertex_element)
          read_vertices(element, i, parsed);
        else if (static_cast<int>(e) == layout_.face_element)
          read_faces(element, i, parsed);
        else
          for (; i < element.count; ++i)
            for (const auto& property : element.properties) skip(property);
      } catch (const EndOfData&) {
        throw MeshFileError(
            name_, 0,
            fmt::format("file ends after {} of {}", i, element_items(element.count, element.name)));
      }
    }
    if (reader_.remaining() > 0)
      parsed.warnings.push_back(
          fmt::format("{} bytes after the last element ignored", reader_.remaining()));
  }

 private:
  void skip(const PlyProperty& property) {
    const long long items = property.list ? reader_.integer(property.count_type) : 1;
    if (items < 0) throw MeshFileError(name_, 0, fmt::format("negative list count {}", items));
    reader_.skip(static_cast<std::size_t>(items) * type_size(property.type));
  }

  // The vertices from item `i` on (advanced as they are read). The layout nearly every file has,
  // exactly x, y, z as doubles or floats, is read without the per-property dispatch; an item
  // it cannot take (too few bytes left) goes the general way, which reports it.
  void read_vertices(const PlyElement& element, long long& i, ParsedMesh& parsed) {
    const auto& p = element.properties;
    const bool plain = p.size() == 3 && layout_.coordinate[0] == 0 && layout_.coordinate[1] == 1 &&
                       layout_.coordinate[2] == 2 && p[0].type == p[1].type &&
                       p[1].type == p[2].type;
    if (plain && p[0].type == PlyType::float64)
      read_plain_vertices<double>(i, element.count, parsed);
    else if (plain && p[0].type == PlyType::float32)
      read_plain_vertices<float>(i, element.count, parsed);
    for (; i < element.count; ++i) read_vertex(element, i, parsed);
  }

  template <typename T>
  void read_plain_vertices(long long& i, long long count, ParsedMesh& parsed) {
    for (; i < count; ++i) {
      const char* bytes = reader_.peek(3 * sizeof(T));
      if (bytes == nullptr) return;
      double xyz[3];
      for (int axis = 0; axis < 3; ++axis) {
        xyz[axis] = static_cast<double>(reader_.value_at<T>(bytes + axis * sizeof(T)));
        if (!std::isfinite(xyz[axis])) not_finite(i, axis, xyz[axis]);
      }
      reader_.skip(3 * sizeof(T));
      parsed.triangles.points.emplace_back(xyz[0], xyz[1], xyz[2]);
    }
  }

  [[noreturn]] void not_finite(long long item, int axis, double value) const {
    throw MeshFileError(name_, 0,
                        fmt::format("vertex {}: {} coordinate is not finite ({})", item,
                                    "xyz"[axis], format_number(value)));
  }

  // The faces from item `i` on (advanced as they are read). The layout nearly every file has,
  // one list of a uchar count and int or uint indices, is read without the per-property
  // dispatch while the items are triangles; any other item goes the general way.
  void read_faces(const PlyElement& element, long long& i, ParsedMesh& parsed) {
    const auto& p = element.properties;
    const bool plain = p.size() == 1 && layout_.indices == 0 && p[0].count_type == PlyType::uint8;
    for (; i < element.count; ++i) {
      if (plain && p[0].type == PlyType::int32 && read_plain_triangle<std::int32_t>(i, parsed))
        continue;
      if (plain && p[0].type == PlyType::uint32 && read_plain_triangle<std::uint32_t>(i, parsed))
        continue;
      read_face(element, i, parsed);
    }
  }

  // One item "3 a b c" (false, nothing read, when the item is not that or the bytes run out).
  template <typename T>
  bool read_plain_triangle(long long item, ParsedMesh& parsed) {
    const char* bytes = reader_.peek(1 + 3 * sizeof(T));
    if (bytes == nullptr || *bytes != 3) return false;
    Triangle triangle;
    for (std::size_t k = 0; k < 3; ++k) {
      const auto index = static_cast<long long>(reader_.value_at<T>(bytes + 1 + k * sizeof(T)));
      if (index < 0 || index >= layout_.vertex_count) out_of_range(item, index);
      triangle[k] = static_cast<int>(index);
    }
    reader_.skip(1 + 3 * sizeof(T));
    parsed.triangles.triangles.push_back(triangle);
    return true;
  }

  [[noreturn]] void out_of_range(long long item, long long index) const {
    throw MeshFileError(name_, 0,
                        fmt::format("face {}: vertex index {} out of range ({} vertices)", item,
                                    index, layout_.vertex_count));
  }

  void read_vertex(const PlyElement& element, long long item, ParsedMesh& parsed) {
    double xyz[3] = {0, 0, 0};
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      int axis = -1;
      for (int a = 0; a < 3; ++a)
        if (layout_.coordinate[a] == static_cast<int>(p)) axis = a;
      if (axis < 0) {
        skip(element.properties[p]);
        continue;
      }
      xyz[axis] = reader_.scalar(element.properties[p].type);
      if (!std::isfinite(xyz[axis])) not_finite(item, axis, xyz[axis]);
    }
    parsed.triangles.points.emplace_back(xyz[0], xyz[1], xyz[2]);
  }

  void read_face(const PlyElement& element, long long item, ParsedMesh& parsed) {
    for (std::size_t p = 0; p < element.properties.size(); ++p) {
      const PlyProperty& property = element.properties[p];
      if (static_cast<int>(p) != layout_.indices) {
        skip(property);
        continue;
      }
      const long long corners = reader_.integer(property.count_type);
      if (corners < 3)
        throw MeshFileError(name_, 0,
                            fmt::format("face {}: {} vertices (at least 3 needed)", item, corners));
      polygon_.clear();
      for (long long k = 0; k < corners; ++k) {
        const long long index = reader_.integer(property.type);
        if (index < 0 || index >= layout_.vertex_count) out_of_range(item, index);
        polygon_.push_back(static_cast<int>(index));
      }
      add_polygon(parsed, polygon_);
    }
  }

  ByteReader reader_;
  const std::string& name_;
  const PlyHeader& header_;
  const PlyLayout& layout_;
  std::vector<int> polygon_;
};

void write_header(std::string& out, std::size_t vertices, std::size_t faces,
                  const WriteOptions& options) {
  out += "ply\nformat ";
  out += options.binary ? "binary_little_endian" : "ascii";
  out += " 1.0\n";
  for (std::string_view line : comment_lines(options.comment)) {
    out += line.empty() ? "comment" : "comment ";
    out += line;
    out += '\n';
  }
  out += "element vertex ";
  append_int(out, static_cast<long long>(vertices));
  out += "\nproperty double x\nproperty double y\nproperty double z\nelement face ";
  append_int(out, static_cast<long long>(faces));
  out += "\nproperty list uchar int vertex_indices\nend_header\n";
}

}  // namespace

ParsedMesh parse_ply(std::string_view bytes, const std::string& name) {
  TextScanner scanner(bytes, name);
  const PlyHeader header = read_header(scanner);
  const PlyLayout layout = find_layout(scanner, header);
  ParsedMesh parsed;
  const std::size_t data_bytes = bytes.size() - std::min(header.data_offset, bytes.size());
  parsed.triangles.points.reserve(
      reservation(header.elements[static_cast<std::size_t>(layout.vertex_element)], header.encoding,
                  data_bytes));
  if (layout.face_element >= 0)
    parsed.triangles.triangles.reserve(
        reservation(header.elements[static_cast<std::size_t>(layout.face_element)], header.encoding,
                    data_bytes));
  if (header.encoding == PlyEncoding::ascii)
    AsciiPlyReader(scanner, header, layout).read(parsed);
  else
    BinaryPlyReader(bytes, name, header, layout).read(parsed);
  finish_polygons(parsed);
  return parsed;
}

std::string format_ply(const IndexedTriangles& mesh, const WriteOptions& options) {
  std::string out;
  const bool swap = !host_is_little_endian();
  if (options.binary) {
    // The size is known: one buffer of it, filled in place (no append per value).
    write_header(out, mesh.points.size(), mesh.triangles.size(), options);
    const std::size_t header = out.size();
    out.resize(header + mesh.points.size() * 24 + mesh.triangles.size() * 13);
    char* at = out.data() + header;
    for (const Vec3& point : mesh.points)
      for (int axis = 0; axis < 3; ++axis) at = put_bytes(at, point[axis], swap);
    for (const auto& triangle : mesh.triangles) {
      *at++ = '\3';
      for (int index : triangle) at = put_bytes(at, static_cast<std::int32_t>(index), swap);
    }
    return out;
  }
  return collect(
      400 + options.comment.size() + mesh.points.size() * 64 + mesh.triangles.size() * 24,
      [&](const ChunkWriter& write) { write_ascii_ply(mesh, options, write, nullptr); });
}

void write_ascii_ply(const IndexedTriangles& mesh, const WriteOptions& options,
                     const ChunkWriter& write, FormatCache* cache) {
  std::string header;
  write_header(header, mesh.points.size(), mesh.triangles.size(), options);
  write(header);
  write_point_lines(mesh.points, "", cache ? &cache->points : nullptr, write);
  write_triangle_lines(mesh.triangles, "3", 0, cache ? &cache->triangles : nullptr, write);
}

void write_binary_ply(const Mesh& mesh, const WriteOptions& options, const ChunkWriter& write) {
  // Vertex numbers in the file: index order with the deleted vertices left out (no map at all
  // when nothing is deleted, the usual case).
  std::vector<int> number;
  int vertices = 0;
  for (auto vertex : mesh.vertices()) {
    if (number.empty() && vertex.idx() != vertices) {  // the first gap: from here on, a map
      number.assign(mesh.n_vertices(), -1);
      for (int v = 0; v < vertices; ++v) number[static_cast<std::size_t>(v)] = v;
    }
    if (!number.empty()) number[static_cast<std::size_t>(vertex.idx())] = vertices;
    ++vertices;
  }
  std::size_t faces = 0;
  for ([[maybe_unused]] auto face : mesh.faces()) ++faces;
  std::string header;
  write_header(header, static_cast<std::size_t>(vertices), faces, options);
  write(header);
  ChunkBuffer out(write);
  const bool swap = !host_is_little_endian();
  for (auto vertex : mesh.vertices()) {
    const Vec3& point = mesh.point(vertex);
    for (int axis = 0; axis < 3; ++axis)
      if (!std::isfinite(point[axis]))
        throw GeometryError(fmt::format("vertex {} has a coordinate that is not finite ({})",
                                        vertex.idx(), format_number(point[axis])));
    char* at = out.room(24);
    for (int axis = 0; axis < 3; ++axis) at = put_bytes(at, point[axis], swap);
    out.done(at);
  }
  for (auto face : mesh.faces()) {
    char* at = out.room(13);
    *at++ = '\3';
    // The corners in the order of OpenMesh's face-vertex circulator, as mesh_arrays takes them.
    HalfedgeHandle halfedge = mesh.halfedge_handle(face);
    for (int k = 0; k < 3; ++k, halfedge = mesh.next_halfedge_handle(halfedge)) {
      const int v = mesh.to_vertex_handle(halfedge).idx();
      at = put_bytes(
          at, static_cast<std::int32_t>(number.empty() ? v : number[static_cast<std::size_t>(v)]),
          swap);
    }
    out.done(at);
  }
  out.flush();
}

std::string format_binary_ply(const Mesh& mesh, const WriteOptions& options) {
  std::string out;
  out.reserve(400 + options.comment.size() + mesh.n_vertices() * 24 + mesh.n_faces() * 13);
  write_binary_ply(mesh, options, [&](std::string_view bytes) { out += bytes; });
  return out;
}

}  // namespace fishbone::geom::io_detail
