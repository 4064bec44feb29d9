#include "geom/mesh/io.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>
#include <algorithm>
#include <bit>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>

#include "geom/mesh/io_detail.h"
#include "geom/mesh/number_format.h"
#include "geom/mesh/output_files.h"

namespace fishbone::geom {

namespace {

std::string lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

std::string system_error_text(int error) {
  return std::strerror(error);
}

// Closes a POSIX file descriptor on every path out of a scope.
class FileDescriptor {
 public:
  explicit FileDescriptor(int descriptor) : descriptor_(descriptor) {}
  ~FileDescriptor() { close(); }
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  int get() const { return descriptor_; }
  bool valid() const { return descriptor_ >= 0; }
  // Returns 0 or the errno of a failed close (a delayed write error shows up here).
  int close() {
    if (descriptor_ < 0) return 0;
    const int result = ::close(descriptor_);
    descriptor_ = -1;
    return result == 0 ? 0 : errno;
  }

 private:
  int descriptor_;
};

// The whole file in one buffer, left uninitialised before the read (a mesh file can be
// hundreds of megabytes; zero-filling it first costs as much as reading it).
struct FileBytes {
  std::unique_ptr<char[]> data;
  std::size_t size = 0;
  std::string_view view() const { return {data.get(), size}; }
};

FileBytes read_file_bytes(const std::filesystem::path& path) {
  const std::string name = path.string();
  // O_NONBLOCK: opening a FIFO must not wait for a writer (it is refused just below).
  FileDescriptor file(::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK));
  if (!file.valid())
    throw MeshFileError(name, 0, "cannot open file (" + system_error_text(errno) + ")");
  struct stat info {};
  if (::fstat(file.get(), &info) != 0)
    throw MeshFileError(name, 0, "cannot read file (" + system_error_text(errno) + ")");
  if (S_ISDIR(info.st_mode)) throw MeshFileError(name, 0, "cannot read file (it is a folder)");
  // A device, FIFO or socket has no size to trust and may never end (/dev/zero).
  if (!S_ISREG(info.st_mode)) throw MeshFileError(name, 0, "cannot read file (not a regular file)");
  // One byte more than the size, so that a file that grew is noticed and read whole.
  std::size_t capacity = static_cast<std::size_t>(std::max<off_t>(info.st_size, 0)) + 1;
  FileBytes bytes{std::unique_ptr<char[]>(new char[capacity]), 0};
  for (;;) {
    if (bytes.size == capacity) {
      std::unique_ptr<char[]> larger(new char[2 * capacity]);
      std::memcpy(larger.get(), bytes.data.get(), bytes.size);
      bytes.data = std::move(larger);
      capacity *= 2;
    }
    const ssize_t count = ::read(file.get(), bytes.data.get() + bytes.size, capacity - bytes.size);
    if (count < 0 && errno == EINTR) continue;
    if (count < 0)
      throw MeshFileError(name, 0, "cannot read file (" + system_error_text(errno) + ")");
    if (count == 0) break;
    bytes.size += static_cast<std::size_t>(count);
  }
  return bytes;
}

io_detail::ParsedMesh parse(std::string_view bytes, MeshFormat format, const std::string& name,
                            const ReadOptions& options) {
  switch (format) {
    case MeshFormat::obj:
      return io_detail::parse_obj(bytes, name);
    case MeshFormat::off:
      return io_detail::parse_off(bytes, name);
    case MeshFormat::ply:
      return io_detail::parse_ply(bytes, name);
    case MeshFormat::stl:
      return io_detail::parse_stl(bytes, name, options.weld_tolerance);
  }
  throw MeshFileError(name, 0, "unknown mesh format");
}

MeshFormat require_format(const std::filesystem::path& path) {
  const auto format = format_from_extension(path);
  if (!format)
    throw MeshFileError(path.string(), 0,
                        "unknown mesh format '" + path.extension().string() +
                            "' (expected .obj, .off, .ply or .stl)");
  return *format;
}

}  // namespace

std::optional<MeshFormat> format_from_extension(const std::filesystem::path& path) {
  const std::string extension = lowercase(path.extension().string());
  if (extension == ".obj") return MeshFormat::obj;
  if (extension == ".off") return MeshFormat::off;
  if (extension == ".ply") return MeshFormat::ply;
  if (extension == ".stl") return MeshFormat::stl;
  return std::nullopt;
}

std::string_view format_name(MeshFormat format) {
  switch (format) {
    case MeshFormat::obj:
      return "obj";
    case MeshFormat::off:
      return "off";
    case MeshFormat::ply:
      return "ply";
    case MeshFormat::stl:
      return "stl";
  }
  return "unknown";
}

namespace {

void check_read_options(const ReadOptions& options) {
  if (!std::isfinite(options.weld_tolerance) || options.weld_tolerance < 0)
    throw ArgumentError("weld_tolerance",
                        fmt::format("weld_tolerance must be finite and >= 0, not {}",
                                    format_number(options.weld_tolerance)));
}

// Validates and builds the parsed mesh; the parser's warnings come first.
LoadedMesh build_parsed(io_detail::ParsedMesh parsed, const std::string& name,
                        const ReadOptions& options) {
  LoadedMesh loaded = build_mesh(std::move(parsed.triangles));
  loaded.warnings.insert(loaded.warnings.begin(), parsed.warnings.begin(), parsed.warnings.end());
  if (options.strict && !loaded.warnings.empty()) {
    std::string message = "strict reading refuses the file: ";
    for (std::size_t i = 0; i < loaded.warnings.size(); ++i)
      message += (i > 0 ? "; " : "") + loaded.warnings[i];
    throw MeshFileError(name, 0, message);
  }
  return loaded;
}

}  // namespace

LoadedMesh read_mesh_from_string(std::string_view bytes, MeshFormat format,
                                 std::string_view display_name, const ReadOptions& options) {
  check_read_options(options);
  const std::string name(display_name);
  return build_parsed(parse(bytes, format, name, options), name, options);
}

std::string read_input_file(const std::filesystem::path& path) {
  const FileBytes bytes = read_file_bytes(path);
  return std::string(bytes.view());
}

LoadedMesh read_mesh(const std::filesystem::path& path, const ReadOptions& options) {
  const MeshFormat format = require_format(path);
  const std::string name = path.string();
  io_detail::ParsedMesh parsed;
  {
    // The file's bytes are released once parsed, before the Mesh is built: the memory can
    // serve the analysis instead of fresh pages.
    const FileBytes bytes = read_file_bytes(path);
    check_read_options(options);
    parsed = parse(bytes.view(), format, name, options);
  }
  return build_parsed(std::move(parsed), name, options);
}

std::string format_mesh(const Mesh& mesh, MeshFormat format, const WriteOptions& options) {
  if (format == MeshFormat::ply && options.binary)
    return io_detail::format_binary_ply(mesh, options);
  const IndexedTriangles arrays = io_detail::mesh_arrays(mesh);
  switch (format) {
    case MeshFormat::obj:
      return io_detail::format_obj(arrays, options);
    case MeshFormat::off:
      return io_detail::format_off(arrays, options);
    case MeshFormat::ply:
      return io_detail::format_ply(arrays, options);
    case MeshFormat::stl:
      return io_detail::format_stl(arrays, options);
  }
  throw ArgumentError("format", "unknown mesh format");
}

void format_mesh_to(const Mesh& mesh, MeshFormat format, const WriteOptions& options,
                    const ChunkWriter& write, FormatCache* cache) {
  if (format == MeshFormat::ply && options.binary) {
    io_detail::write_binary_ply(mesh, options, write);
    return;
  }
  const IndexedTriangles arrays = io_detail::mesh_arrays(mesh);
  switch (format) {
    case MeshFormat::obj:
      return io_detail::write_obj(arrays, options, write, cache);
    case MeshFormat::off:
      return io_detail::write_off(arrays, options, write, cache);
    case MeshFormat::ply:
      return io_detail::write_ascii_ply(arrays, options, write, cache);
    case MeshFormat::stl:
      return io_detail::write_stl(arrays, options, write);
  }
  throw ArgumentError("format", "unknown mesh format");
}

void check_finite_points(const Mesh& mesh) {
  for (auto vertex : mesh.vertices()) io_detail::check_finite(vertex, mesh.point(vertex));
}

void write_mesh(const Mesh& mesh, const std::filesystem::path& path, const WriteOptions& options) {
  const MeshFormat format = require_format(path);
  OutputFile file{path, {}, [&](const ChunkWriter& write) {
                    try {
                      format_mesh_to(mesh, format, options, write);
                    } catch (const GeometryError& error) {
                      throw MeshFileError(path.string(), 0, error.what());
                    }
                  }};
  write_files_atomically(std::span<const OutputFile>(&file, 1));
}

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  const OutputFile file{path, bytes};
  write_files_atomically(std::span<const OutputFile>(&file, 1));
}

// ---- shared reader/writer helpers -----------------------------------------------------------

namespace io_detail {

bool host_is_little_endian() {
  return std::endian::native == std::endian::little;
}

void append_int(std::string& out, long long value) {
  char buffer[24];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

void append_point_line(std::string& out, std::string_view keyword, const Vec3& point) {
  char line[16 + 3 * 33];  // a short keyword, three numbers of at most 24 characters, blanks
  char* end =
      std::copy(keyword.begin(), keyword.begin() + std::min<std::size_t>(keyword.size(), 15), line);
  for (int axis = 0; axis < 3; ++axis) {
    if (axis > 0 || !keyword.empty()) *end++ = ' ';
    end = write_number(end, point[axis]);
  }
  *end++ = '\n';
  out.append(line, end);
}

void append_triangle_line(std::string& out, std::string_view keyword, const Triangle& triangle,
                          long long offset) {
  char line[16 + 3 * 21];
  char* end =
      std::copy(keyword.begin(), keyword.begin() + std::min<std::size_t>(keyword.size(), 15), line);
  for (int index : triangle) {
    *end++ = ' ';
    end = std::to_chars(end, line + sizeof line, index + offset).ptr;
  }
  *end++ = '\n';
  out.append(line, end);
}

std::vector<std::string_view> comment_lines(std::string_view comment) {
  std::vector<std::string_view> lines;
  while (!comment.empty()) {
    const std::size_t end = std::min(comment.find('\n'), comment.size());
    std::string_view line = comment.substr(0, end);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    comment.remove_prefix(std::min(end + 1, comment.size()));
  }
  return lines;
}

void add_polygon(ParsedMesh& parsed, std::span<const int> polygon) {
  auto& triangles = parsed.triangles.triangles;
  for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
    triangles.push_back({polygon[0], polygon[i], polygon[i + 1]});
  if (polygon.size() > 3) {
    ++parsed.polygons_split;
    parsed.polygon_triangles += static_cast<int>(polygon.size() - 2);
  }
}

void finish_polygons(ParsedMesh& parsed) {
  if (parsed.polygons_split == 0) return;
  parsed.warnings.push_back(fmt::format(
      "{} {} with more than 3 vertices fan-triangulated into {} triangles", parsed.polygons_split,
      parsed.polygons_split == 1 ? "polygon" : "polygons", parsed.polygon_triangles));
}

void check_finite(VertexHandle vertex, const Vec3& point) {
  for (int axis = 0; axis < 3; ++axis)
    if (!std::isfinite(point[axis]))
      throw GeometryError(fmt::format("vertex {} has a coordinate that is not finite ({})",
                                      vertex.idx(), format_number(point[axis])));
}

namespace {

// write_point_lines and write_triangle_lines: `append_line(text, element)` appends an element's
// line.
template <typename Element, typename AppendLine>
void write_lines(std::span<const Element> elements, const std::string& kind,
                 FormatCache::Lines* cache, const ChunkWriter& write, AppendLine append_line) {
  constexpr std::size_t chunk = 4096;
  const std::size_t chunks = (elements.size() + chunk - 1) / chunk;
  if (cache != nullptr) {
    if (cache->kind != kind) *cache = FormatCache::Lines{kind, {}, {}};
    cache->input.resize(chunks);
    cache->text.resize(chunks);
  }
  std::string scratch;
  for (std::size_t c = 0; c < chunks; ++c) {
    const auto part = elements.subspan(c * chunk, std::min(chunk, elements.size() - c * chunk));
    const std::string_view bytes(reinterpret_cast<const char*>(part.data()), part.size_bytes());
    std::string& text = cache != nullptr ? cache->text[c] : scratch;
    if (cache == nullptr || cache->input[c] != bytes) {
      // The input is set last: a chunk left half made (an exception) matches no elements.
      if (cache != nullptr) cache->input[c].clear();
      text.clear();
      for (const Element& element : part) append_line(text, element);
      if (cache != nullptr) cache->input[c].assign(bytes);
    }
    write(text);
  }
}

}  // namespace

void write_point_lines(std::span<const Vec3> points, std::string_view keyword,
                       FormatCache::Lines* cache, const ChunkWriter& write) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "points compared as their doubles' bytes");
  write_lines(
      points, fmt::format("points '{}'", keyword), cache, write,
      [&](std::string& text, const Vec3& point) { append_point_line(text, keyword, point); });
}

void write_triangle_lines(std::span<const Triangle> triangles, std::string_view keyword,
                          long long offset, FormatCache::Lines* cache, const ChunkWriter& write) {
  static_assert(sizeof(Triangle) == 3 * sizeof(int), "triangles compared as their indices' bytes");
  write_lines(triangles, fmt::format("triangles '{}' {}", keyword, offset), cache, write,
              [&](std::string& text, const Triangle& triangle) {
                append_triangle_line(text, keyword, triangle, offset);
              });
}

namespace {
// Whether no element of this kind is deleted or hidden (what the mesh's skipping iterators leave
// out): then the i-th element the iterators give is element i.
template <typename Handle>
bool all_visible(const Mesh& mesh, std::size_t count) {
  constexpr unsigned skipped = OpenMesh::Attributes::DELETED | OpenMesh::Attributes::HIDDEN;
  for (std::size_t i = 0; i < count; ++i)
    if (mesh.status(Handle(static_cast<int>(i))).bits() & skipped) return false;
  return true;
}
}  // namespace

IndexedTriangles mesh_arrays(const Mesh& mesh) {
  IndexedTriangles arrays;
  const std::size_t vertices = mesh.n_vertices(), faces = mesh.n_faces();
  if (all_visible<VertexHandle>(mesh, vertices) && all_visible<FaceHandle>(mesh, faces)) {
    // Every mesh fishbone builds: the points as they are, the corners without renumbering. The
    // same arrays as below, in the same order (and the same error for the same vertex).
    arrays.points.assign(mesh.points(), mesh.points() + vertices);
    for (std::size_t i = 0; i < vertices; ++i)
      check_finite(VertexHandle(static_cast<int>(i)), arrays.points[i]);
    arrays.triangles.resize(faces);
    for (std::size_t i = 0; i < faces; ++i) {
      const HalfedgeHandle first = mesh.halfedge_handle(FaceHandle(static_cast<int>(i)));
      const HalfedgeHandle second = mesh.next_halfedge_handle(first);
      const HalfedgeHandle third = mesh.next_halfedge_handle(second);
      arrays.triangles[i] = {mesh.to_vertex_handle(first).idx(),
                             mesh.to_vertex_handle(second).idx(),
                             mesh.to_vertex_handle(third).idx()};
    }
    return arrays;
  }
  std::vector<int> index(mesh.n_vertices(), -1);
  arrays.points.reserve(mesh.n_vertices());
  for (auto vertex : mesh.vertices()) {
    const Vec3& point = mesh.point(vertex);
    check_finite(vertex, point);
    index[static_cast<std::size_t>(vertex.idx())] = static_cast<int>(arrays.points.size());
    arrays.points.push_back(point);
  }
  arrays.triangles.reserve(mesh.n_faces());
  for (auto face : mesh.faces()) {
    // The corners in the order of OpenMesh's face-vertex circulator, without its objects.
    const HalfedgeHandle first = mesh.halfedge_handle(face);
    const HalfedgeHandle second = mesh.next_halfedge_handle(first);
    const HalfedgeHandle third = mesh.next_halfedge_handle(second);
    const auto corner = [&](HalfedgeHandle halfedge) {
      return index[static_cast<std::size_t>(mesh.to_vertex_handle(halfedge).idx())];
    };
    arrays.triangles.push_back({corner(first), corner(second), corner(third)});
  }
  return arrays;
}

// ---- TextScanner ----------------------------------------------------------------------------

TextScanner::TextScanner(std::string_view text, const std::string& name, char comment)
    : text_(text), name_(name), comment_(comment) {}

bool TextScanner::next_line() {
  if (next_ >= text_.size()) {
    cursor_ = line_end_ = text_.data() + text_.size();
    return false;
  }
  const char* begin = text_.data() + next_;
  const std::size_t remaining = text_.size() - next_;
  const void* newline = std::memchr(begin, '\n', remaining);
  const char* end = newline ? static_cast<const char*>(newline) : begin + remaining;
  next_ = static_cast<std::size_t>(end - text_.data()) + (newline ? 1 : 0);
  if (comment_ != '\0') {
    const void* mark = std::memchr(begin, comment_, static_cast<std::size_t>(end - begin));
    if (mark) end = static_cast<const char*>(mark);
  }
  cursor_ = begin;
  line_end_ = end;
  if (line_ < std::numeric_limits<int>::max()) ++line_;  // a 2^31-line file: no overflow
  return true;
}

bool TextScanner::next_nonblank_line() {
  while (next_line())
    if (!line_done()) return true;
  return false;
}

bool TextScanner::line_done() {
  while (cursor_ != line_end_ && is_blank(*cursor_)) ++cursor_;
  return cursor_ == line_end_;
}

std::string_view TextScanner::token() {
  if (line_done()) return {};
  const char* begin = cursor_;
  while (cursor_ != line_end_ && !is_blank(*cursor_)) ++cursor_;
  return {begin, static_cast<std::size_t>(cursor_ - begin)};
}

std::string_view TextScanner::rest_of_line() {
  line_done();
  const char* end = line_end_;
  while (end != cursor_ && is_blank(end[-1])) --end;
  std::string_view rest(cursor_, static_cast<std::size_t>(end - cursor_));
  cursor_ = line_end_;
  return rest;
}

namespace {

std::string quoted(std::string_view token) {
  constexpr std::size_t longest = 40;
  if (token.size() > longest) return fmt::format("'{}...'", clipped(token, longest));
  return fmt::format("'{}'", token);
}

template <typename Real>
Real parse_real(TextScanner& scanner, std::string_view token, std::string_view what) {
  if (token.empty()) scanner.fail(fmt::format("expected {}, found the end of the line", what));
  const char* first = token.data();
  const char* last = first + token.size();
  if (*first == '+' && token.size() > 1 && first[1] != '-') ++first;
  Real value = 0;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error == std::errc::result_out_of_range)
    scanner.fail(fmt::format("{} {} is out of range", what, quoted(token)));
  if (error != std::errc() || end != last)
    scanner.fail(fmt::format("expected {}, found {}", what, quoted(token)));
  if (!std::isfinite(value)) scanner.fail(fmt::format("{} is not finite ({})", what, token));
  return value;
}

}  // namespace

double TextScanner::number(std::string_view what) {
  return parse_real<double>(*this, token(), what);
}

float TextScanner::float_number(std::string_view what) {
  return parse_real<float>(*this, token(), what);
}

long long TextScanner::integer(std::string_view what) {
  const std::string_view text = token();
  if (text.empty()) fail(fmt::format("expected {}, found the end of the line", what));
  const char* first = text.data();
  if (*first == '+' && text.size() > 1 && first[1] != '-') ++first;
  long long value = 0;
  const auto [end, error] = std::from_chars(first, text.data() + text.size(), value);
  if (error == std::errc::result_out_of_range && end == text.data() + text.size())
    fail(fmt::format("{} {} is out of range", what, quoted(text)));
  if (error != std::errc() || end != text.data() + text.size())
    fail(fmt::format("expected {}, found {}", what, quoted(text)));
  return value;
}

void TextScanner::fail(const std::string& message) const {
  throw MeshFileError(name_, line_, message);
}

}  // namespace io_detail

}  // namespace fishbone::geom
