#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <unistd.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>

#include "geom/mesh/io.h"
#include "geom/mesh/io_detail.h"
#include "geom/mesh/number_format.h"
#include "geom/mesh/output_files.h"
#include "tests/mesh_fixtures.h"

using namespace fishbone::geom;
using fishbone::test::cube;
namespace fs = std::filesystem;

namespace {

// A folder of its own per test case, removed at the end.
class ScratchFolder {
 public:
  explicit ScratchFolder(const std::string& tag)
      : path_(fs::temp_directory_path() /
              ("fishbone-test-io-" + tag + "-" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~ScratchFolder() { fs::remove_all(path_); }
  const fs::path& path() const { return path_; }
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(path_))
      names.push_back(entry.path().filename());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  fs::path path_;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::uint64_t bits(double value) {
  return std::bit_cast<std::uint64_t>(value);
}

// Doubles of every kind: random bit patterns (all exponents), subnormals, extremes, -0.
double awkward_double(std::mt19937_64& engine) {
  static const double specials[] = {0.0,
                                    -0.0,
                                    1.0,
                                    -1.0,
                                    0.1,
                                    1e16,
                                    123456789.0,
                                    5e-324,
                                    -4.9406564584124654e-324,
                                    2.2250738585072009e-308,
                                    std::numeric_limits<double>::max(),
                                    -std::numeric_limits<double>::max(),
                                    1.0 / 3.0,
                                    -2.5e-310};
  const std::uint64_t pick = engine() % 4;
  if (pick == 0) return specials[engine() % std::size(specials)];
  if (pick == 1) {  // a plain coordinate-like value
    return static_cast<double>(static_cast<std::int64_t>(engine() % 2000001) - 1000000) /
           static_cast<double>(1 + engine() % 997);
  }
  for (;;) {
    const double value = std::bit_cast<double>(engine());
    if (std::isfinite(value)) return value;
  }
}

// A strip of triangles whose x coordinates are awkward doubles. The y and z coordinates
// (k, k^2) keep every triangle's area non-zero whatever x is, so nothing is repaired away.
Mesh awkward_strip(std::uint64_t seed, int vertices) {
  std::mt19937_64 engine(seed);
  Mesh mesh;
  std::vector<VertexHandle> handles;
  for (int k = 0; k < vertices; ++k)
    handles.push_back(mesh.add_vertex(Vec3(awkward_double(engine), k, double(k) * k)));
  for (int k = 0; k + 2 < vertices; ++k) {
    const auto u = static_cast<std::size_t>(k);
    if (k % 2 == 0)
      mesh.add_face(handles[u], handles[u + 1], handles[u + 2]);
    else
      mesh.add_face(handles[u + 1], handles[u], handles[u + 2]);
  }
  return mesh;
}

void require_same_points(const Mesh& written, const Mesh& read) {
  REQUIRE(read.n_vertices() == written.n_vertices());
  for (auto vertex : written.vertices())
    for (int axis = 0; axis < 3; ++axis)
      REQUIRE(bits(read.point(VertexHandle(vertex.idx()))[axis]) ==
              bits(written.point(vertex)[axis]));
}

std::string error_of(std::string_view bytes, MeshFormat format, const ReadOptions& options = {}) {
  try {
    read_mesh_from_string(bytes, format, "broken", options);
  } catch (const MeshFileError& error) {
    return error.what();
  }
  return "no error";
}

}  // namespace

TEST_CASE("io: format_number is shortest round-trip and parse_number reads it back exactly") {
  CHECK(format_number(1.0) == "1");
  CHECK(format_number(-0.0) == "-0");
  CHECK(format_number(0.1) == "0.1");
  CHECK(format_number(1e16) == "1e+16");
  CHECK(format_number(5e-324) == "5e-324");
  CHECK(parse_number("+2.5") == 2.5);
  CHECK(!parse_number("1,5"));
  CHECK(!parse_number("1e999"));
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    std::mt19937_64 engine(seed);
    for (int i = 0; i < 20000; ++i) {
      const double value = awkward_double(engine);
      const auto back = parse_number(format_number(value));
      REQUIRE(back);
      REQUIRE(bits(*back) == bits(value));
    }
  }
}

TEST_CASE("io: format_point writes 4 significant digits and never \"-0\"") {
  CHECK(format_point(Vec3(0.5, -1, 2.0 / 3)) == "(0.5, -1, 0.6667)");
  CHECK(format_point(Vec3(-0.0, 0.0, -0.0)) == "(0, 0, 0)");
  CHECK(format_point(Vec3(-1e-20, 12345.678, -0.0)) == "(-1e-20, 1.235e+04, 0)");
}

TEST_CASE("io: format from extension, any case") {
  CHECK(format_from_extension("a/b.OBJ") == MeshFormat::obj);
  CHECK(format_from_extension("b.Off") == MeshFormat::off);
  CHECK(format_from_extension("b.ply") == MeshFormat::ply);
  CHECK(format_from_extension("b.sTl") == MeshFormat::stl);
  CHECK(!format_from_extension("b.txt"));
  CHECK(!format_from_extension("obj"));
  CHECK_THROWS_WITH(read_mesh("mesh.xyz"), Catch::Contains("unknown mesh format '.xyz'"));
}

TEST_CASE("io: OBJ, OFF and ascii/binary PLY keep doubles bit for bit and rewrite the same bytes") {
  const std::pair<MeshFormat, bool> cases[] = {{MeshFormat::obj, false},
                                               {MeshFormat::off, false},
                                               {MeshFormat::ply, false},
                                               {MeshFormat::ply, true}};
  for (std::uint64_t seed : {11u, 12u, 13u, 14u}) {
    const Mesh mesh = awkward_strip(seed, 400);
    for (const auto& [format, binary] : cases) {
      INFO("seed " << seed << ", " << format_name(format) << (binary ? " binary" : " ascii"));
      const WriteOptions options{"round trip test", binary};
      const std::string first = format_mesh(mesh, format, options);
      const LoadedMesh loaded = read_mesh_from_string(first, format, "strip");
      require_same_points(mesh, loaded.mesh);
      REQUIRE(loaded.mesh.n_faces() == mesh.n_faces());
      CHECK(loaded.warnings == std::vector<std::string>{"1 hole (boundary loop of 400 edges)"});
      CHECK(format_mesh(loaded.mesh, format, options) == first);
    }
  }
}

TEST_CASE("io: files written and read back through the file system") {
  ScratchFolder folder("files");
  const Mesh mesh = cube(0.1);
  for (const char* name : {"a.obj", "b.OFF", "c.ply", "d.stl"}) {
    const fs::path path = folder.path() / name;
    write_mesh(mesh, path);
    const LoadedMesh loaded = read_mesh(path);
    CHECK(loaded.mesh.n_faces() == mesh.n_faces());
  }
  CHECK(folder.entries() == std::vector<std::string>{"a.obj", "b.OFF", "c.ply", "d.stl"});
}

TEST_CASE("io: binary PLY in float, big-endian, with unknown properties and elements") {
  // Two triangles on four float vertices, each vertex with an extra uchar and a list, a
  // face element with ushort counts and uint indices and a trailing flag, and an unknown
  // "edge" element between them, all big-endian.
  const float points[4][3] = {
      {0.1f, 0.2f, 0.3f}, {1.5f, -2.25f, 3.0f}, {1e-30f, 4.0f, 0.0f}, {7.0f, 8.0f, 9.5f}};
  for (bool big : {true, false}) {
    std::string bytes = std::string("ply\nformat ") +
                        (big ? "binary_big_endian" : "binary_little_endian") +
                        " 1.0\ncomment made by the test\n"
                        "element vertex 4\nproperty float x\nproperty uchar red\n"
                        "property float y\nproperty list uchar short junk\nproperty float z\n"
                        "element edge 1\nproperty int vertex1\nproperty int vertex2\n"
                        "element face 2\nproperty list ushort uint vertex_indices\n"
                        "property int flags\nend_header\n";
    const bool swap = big == (std::endian::native == std::endian::little);
    auto put = [&](auto value) {
      char raw[sizeof value];
      std::memcpy(raw, &value, sizeof value);
      if (swap) std::reverse(raw, raw + sizeof value);
      bytes.append(raw, sizeof value);
    };
    for (const auto& p : points) {
      put(p[0]);
      put(std::uint8_t{200});
      put(p[1]);
      put(std::uint8_t{2});
      put(std::int16_t{-7});
      put(std::int16_t{300});
      put(p[2]);
    }
    put(std::int32_t{0});
    put(std::int32_t{1});
    for (const auto& face : {std::array<std::uint32_t, 3>{0, 1, 2}, {0, 2, 3}}) {
      put(std::uint16_t{3});
      for (auto index : face) put(index);
      put(std::int32_t{-1});
    }
    const LoadedMesh loaded = read_mesh_from_string(bytes, MeshFormat::ply, "float.ply");
    REQUIRE(loaded.mesh.n_vertices() == 4);
    REQUIRE(loaded.mesh.n_faces() == 2);
    for (int v = 0; v < 4; ++v)
      for (int axis = 0; axis < 3; ++axis)
        CHECK(loaded.mesh.point(VertexHandle(v))[axis] == static_cast<double>(points[v][axis]));
    CHECK(loaded.warnings == std::vector<std::string>{"1 hole (boundary loop of 4 edges)"});
    // Cut short inside the faces: an error naming the element (binary: no line).
    CHECK(error_of(std::string_view(bytes).substr(0, bytes.size() - 5), MeshFormat::ply) ==
          "broken: file ends after 1 of 2 'face' elements");
  }
}

namespace {

// Binary PLY bytes of `points` and `polygons` in a chosen layout: float or double coordinates,
// int or uint indices, either byte order, and with `extra` an extra property in each element
// (which takes the reader off its direct loops for the common layouts).
struct PlyLayoutChoice {
  bool big = false, floats = false, unsigned_indices = false, extra = false;
};

std::string binary_ply(const std::vector<Vec3>& points,
                       const std::vector<std::vector<std::int64_t>>& polygons,
                       const PlyLayoutChoice& layout) {
  const char* real = layout.floats ? "float" : "double";
  std::string bytes = std::string("ply\nformat ") +
                      (layout.big ? "binary_big_endian" : "binary_little_endian") +
                      " 1.0\nelement vertex " + std::to_string(points.size()) + "\nproperty " +
                      real + " x\nproperty " + real + " y\nproperty " + real + " z\n" +
                      (layout.extra ? "property uchar red\n" : "") + "element face " +
                      std::to_string(polygons.size()) + "\nproperty list uchar " +
                      (layout.unsigned_indices ? "uint" : "int") + " vertex_indices\n" +
                      (layout.extra ? "property short flags\n" : "") + "end_header\n";
  const bool swap = layout.big == (std::endian::native == std::endian::little);
  auto put = [&](auto value) {
    char raw[sizeof value];
    std::memcpy(raw, &value, sizeof value);
    if (swap) std::reverse(raw, raw + sizeof value);
    bytes.append(raw, sizeof value);
  };
  for (const Vec3& p : points) {
    for (int axis = 0; axis < 3; ++axis) {
      if (layout.floats)
        put(static_cast<float>(p[axis]));
      else
        put(p[axis]);
    }
    if (layout.extra) put(std::uint8_t{7});
  }
  for (const auto& polygon : polygons) {
    put(static_cast<std::uint8_t>(polygon.size()));
    for (std::int64_t index : polygon) {
      if (layout.unsigned_indices)
        put(static_cast<std::uint32_t>(index));
      else
        put(static_cast<std::int32_t>(index));
    }
    if (layout.extra) put(std::int16_t{-3});
  }
  return bytes;
}

}  // namespace

TEST_CASE("io: binary PLY in the common layouts reads as in any other layout") {
  // The reader takes "double (or float) x y z" vertices and "list uchar int (or uint)" faces
  // without its per-property dispatch; a quad among the triangles, or any extra property,
  // goes the general way. Every layout must read the same mesh and fail with the same message.
  const std::vector<Vec3> points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}};
  const std::vector<std::vector<std::int64_t>> polygons = {
      {0, 1, 4}, {1, 2, 4}, {0, 3, 2, 1}, {2, 3, 4}, {3, 0, 4}};
  for (int choice = 0; choice < 16; ++choice) {
    const PlyLayoutChoice layout{(choice & 1) != 0, (choice & 2) != 0, (choice & 4) != 0,
                                 (choice & 8) != 0};
    INFO("layout " << choice);
    const std::string bytes = binary_ply(points, polygons, layout);
    const LoadedMesh loaded = read_mesh_from_string(bytes, MeshFormat::ply, "layout.ply");
    REQUIRE(loaded.mesh.n_vertices() == points.size());
    for (int v = 0; v < 5; ++v) CHECK(loaded.mesh.point(VertexHandle(v)) == points[std::size_t(v)]);
    const IndexedTriangles arrays = io_detail::mesh_arrays(loaded.mesh);
    CHECK(arrays.triangles ==
          std::vector<Triangle>{{0, 1, 4}, {1, 2, 4}, {0, 3, 2}, {0, 2, 1}, {2, 3, 4}, {3, 0, 4}});
    CHECK(loaded.warnings ==
          std::vector<std::string>{
              "1 polygon with more than 3 vertices fan-triangulated into 2 triangles"});
    // Errors: the same words whatever the layout.
    const std::size_t vertex_bytes = (layout.floats ? 12 : 24) + (layout.extra ? 1 : 0);
    const std::size_t header =
        bytes.size() - 5 * vertex_bytes - (layout.extra ? 5 * 2 : 0) - 5 - 4 * 4 * 3 - 4 * 4;
    CHECK(error_of(std::string_view(bytes).substr(0, header + 2 * vertex_bytes + 5),
                   MeshFormat::ply) == "broken: file ends after 2 of 5 'vertex' elements");
    CHECK(error_of(std::string_view(bytes).substr(0, bytes.size() - 3), MeshFormat::ply) ==
          "broken: file ends after 4 of 5 'face' elements");
    std::vector<Vec3> bad_points = points;
    bad_points[3][1] = std::numeric_limits<double>::infinity();
    CHECK(error_of(binary_ply(bad_points, polygons, layout), MeshFormat::ply) ==
          "broken: vertex 3: y coordinate is not finite (inf)");
    for (std::int64_t index : {std::int64_t{5}, std::int64_t{-1}}) {
      auto bad_polygons = polygons;
      bad_polygons[3][2] = index;
      const std::string shown =
          layout.unsigned_indices && index < 0 ? "4294967295" : std::to_string(index);
      CHECK(error_of(binary_ply(points, bad_polygons, layout), MeshFormat::ply) ==
            "broken: face 3: vertex index " + shown + " out of range (5 vertices)");
    }
  }
}

TEST_CASE("io: ascii PLY with int coordinates, quads and an unknown element") {
  const std::string text =
      "ply\r\nformat ascii 1.0\r\nobj_info x\r\nelement vertex 4\r\nproperty int x\r\n"
      "property int y\r\nproperty int z\r\nproperty float confidence\r\n"
      "element material 1\r\nproperty list uchar float stuff\r\n"
      "element face 1\r\nproperty list uchar int vertex_index\r\nend_header\r\n"
      "0 0 0 0.5\r\n1 0 0 0.5\r\n1 1 0 0.5\r\n0 1 0 0.5\r\n2 1.5 2.5\r\n4 0 1 2 3\r\n";
  const LoadedMesh loaded = read_mesh_from_string(text, MeshFormat::ply, "quad.ply");
  CHECK(loaded.mesh.n_faces() == 2);
  CHECK(loaded.warnings ==
        std::vector<std::string>{
            "1 polygon with more than 3 vertices fan-triangulated into 2 triangles",
            "1 hole (boundary loop of 4 edges)"});
  CHECK(loaded.mesh.point(VertexHandle(2)) == Vec3(1, 1, 0));
}

TEST_CASE("io: STL ascii and binary round trip a cube, welded to 8 vertices and closed") {
  for (bool binary : {true, false}) {
    const std::string bytes =
        format_mesh(cube(0.1), MeshFormat::stl, {"cube\nsecond line", binary});
    CHECK(bytes.starts_with(binary ? "cube" : "solid cube\n"));
    const LoadedMesh loaded = read_mesh_from_string(bytes, MeshFormat::stl, "cube.stl");
    CHECK(loaded.mesh.n_vertices() == 8);
    CHECK(loaded.mesh.n_faces() == 12);
    CHECK(loaded.report.closed);
    CHECK(loaded.report.genus == 0);
    CHECK(loaded.warnings.empty());
    // Single precision by format: 0.1 comes back as the float nearest 0.1.
    bool has_point = false;
    for (auto v : loaded.mesh.vertices())
      has_point = has_point || loaded.mesh.point(v) == Vec3(0, static_cast<double>(0.1f), 0);
    CHECK(has_point);
    CHECK(format_mesh(loaded.mesh, MeshFormat::stl, {"cube\nsecond line", binary}) == bytes);
  }
  // A binary header must not look like ascii STL.
  CHECK(format_mesh(cube(), MeshFormat::stl, {"solid thing", true}).starts_with("# solid thing"));
}

TEST_CASE("io: STL weld tolerance merges corners that are near but not equal") {
  // Each corner of each triangle moved by its own amount below 1e-6.
  const Mesh mesh = cube();
  std::string text = "solid jitter\n";
  std::mt19937_64 engine(5);
  for (auto face : mesh.faces()) {
    text += "facet normal 0 0 0\nouter loop\n";
    for (auto vertex : mesh.fv_range(face)) {
      text += "vertex";
      for (int axis = 0; axis < 3; ++axis) {
        text += ' ';
        text += format_number(mesh.point(vertex)[axis] + double(engine() % 1000) * 1e-9);
      }
      text += "\n";
    }
    text += "endloop\nendfacet\n";
  }
  text += "endsolid jitter\n";
  const LoadedMesh exact = read_mesh_from_string(text, MeshFormat::stl, "jitter.stl");
  CHECK(exact.mesh.n_vertices() > 8);
  CHECK(!exact.report.closed);
  ReadOptions options;
  options.weld_tolerance = 1e-5;
  const LoadedMesh welded = read_mesh_from_string(text, MeshFormat::stl, "jitter.stl", options);
  CHECK(welded.mesh.n_vertices() == 8);
  CHECK(welded.mesh.n_faces() == 12);
  CHECK(welded.report.closed);
  CHECK(welded.warnings.empty());
  // Too large a tolerance collapses the cube: every face degenerate, reported, not a crash.
  options.weld_tolerance = 10;
  const LoadedMesh collapsed = read_mesh_from_string(text, MeshFormat::stl, "jitter.stl", options);
  CHECK(collapsed.mesh.n_faces() == 0);
  CHECK(collapsed.report.degenerate_faces == 12);
  options.weld_tolerance = -1;
  CHECK_THROWS_AS(read_mesh_from_string(text, MeshFormat::stl, "x", options), ArgumentError);
  CHECK_THROWS_WITH(read_mesh_from_string(text, MeshFormat::stl, "x", options),
                    "weld_tolerance must be finite and >= 0, not -1");
}

TEST_CASE("io: STL errors") {
  CHECK(error_of("hello", MeshFormat::stl) ==
        "broken: not an STL file (too short for binary STL, no 'solid' keyword)");
  CHECK(error_of("solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                 "vertex 0 nan 0\nendloop\nendfacet\nendsolid\n",
                 MeshFormat::stl) == "broken:6: y coordinate is not finite (nan)");
  CHECK(error_of("solid x\nfacet normal 0 0 0\nouter loop\nvertex 0 0 0\nendloop\n",
                 MeshFormat::stl) == "broken:5: expected 'vertex', found 'endloop'");
  // A binary file whose header says "solid" and that lost its last byte: still binary.
  std::string solid_header = format_mesh(cube(), MeshFormat::stl);
  solid_header.replace(0, 5, "solid");
  CHECK(read_mesh_from_string(solid_header, MeshFormat::stl, "s").mesh.n_faces() == 12);
  CHECK(error_of(std::string_view(solid_header).substr(0, solid_header.size() - 1),
                 MeshFormat::stl) ==
        "broken: binary STL of 12 triangles needs 684 bytes, the file has 683 (truncated or not "
        "STL)");
  std::string binary = format_mesh(cube(), MeshFormat::stl);
  CHECK(error_of(std::string_view(binary).substr(0, binary.size() - 1), MeshFormat::stl) ==
        "broken: binary STL of 12 triangles needs 684 bytes, the file has 683 (truncated or not "
        "STL)");
}

TEST_CASE("io: OBJ corner forms, negative indices, ignored statements and polygons") {
  const std::string text =
      "# a comment\nmtllib x.mtl\no thing\ng group\ns off\nusemtl red\n"
      "v 0 0 0\nv 1 0 0\nv 1 1 0 1.0\nv 0 1 0 0.5 0.5 0.5 # colours\n"
      "vt 0 0\nvn 0 0 1\n"
      "f 1/1/1 2//1 -2/1\n"
      "f -4 3 4\n"
      "v 2 0 0\nv 2 1 0\nv 3 1 0\nv 3 0 0\n"
      "f 5 8 7 6\n";
  const LoadedMesh loaded = read_mesh_from_string(text, MeshFormat::obj, "forms.obj");
  CHECK(loaded.mesh.n_vertices() == 8);
  CHECK(loaded.mesh.n_faces() == 4);
  CHECK(loaded.warnings ==
        std::vector<std::string>{
            "1 polygon with more than 3 vertices fan-triangulated into 2 triangles",
            "2 holes (boundary loops of 4 and 4 edges)", "2 components"});
  CHECK(loaded.mesh.point(VertexHandle(3)) == Vec3(0, 1, 0));
}

TEST_CASE("io: OFF variants: keyword optional, COFF/NOFF extra columns skipped, comments") {
  const std::string body = "0 0 0 {}\n1 0 0 {}\n0 1 0 {}\n# comment line\n3 0 1 2 {}\n";
  const std::string variants[] = {
      "3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
      "OFF 3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
      "# leading comment\n\nOFF\n# after header\n3 1 0  # counts\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n",
      "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n3 0 1 2 1 1 1\n",
      "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n",
      "STCNOFF\n3 1 0\n0 0 0 0 0 1 1 1 1 1 0 0\n1 0 0 0 0 1 1 1 1 1 0 0\n0 1 0 0 0 1 1 1 1 1 0 0\n"
      "3 0 1 2\n"};
  for (const auto& text : variants) {
    INFO(text);
    const LoadedMesh loaded = read_mesh_from_string(text, MeshFormat::off, "t.off");
    CHECK(loaded.mesh.n_faces() == 1);
    CHECK(loaded.mesh.point(VertexHandle(1)) == Vec3(1, 0, 0));
  }
  CHECK(error_of("4OFF\n1 0 0\n0 0 0 0\n", MeshFormat::off) ==
        "broken:1: 4OFF (not 3-dimensional) is not supported");
  CHECK(error_of("OFF BINARY\n", MeshFormat::off) == "broken:1: binary OFF is not supported");
  CHECK(error_of("", MeshFormat::off) == "broken: empty file (no OFF header)");
}

TEST_CASE("io: unusable files throw MeshFileError naming the file and the line") {
  ScratchFolder folder("errors");
  const fs::path missing = folder.path() / "missing.off";
  CHECK_THROWS_WITH(read_mesh(missing),
                    missing.string() + ": cannot open file (No such file or directory)");
  CHECK_THROWS_WITH(read_mesh(folder.path() / "dir.obj"), Catch::Contains("cannot open file"));
  fs::create_directory(folder.path() / "folder.off");
  CHECK_THROWS_WITH(read_mesh(folder.path() / "folder.off"),
                    Catch::Contains("cannot read file (it is a folder)"));

  const std::string off_head = "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n";
  // Syntax errors, with the line where they are.
  CHECK(error_of(off_head + "0 0 x\n3 0 1 2\n3 0 2 3\n", MeshFormat::off) ==
        "broken:6: expected z coordinate, found 'x'");
  CHECK(error_of("v 0 0 0\nv 1 0 0\n\nv 0 1\nf 1 2 3\n", MeshFormat::obj) ==
        "broken:4: expected z coordinate, found the end of the line");
  CHECK(error_of("v 0 0 0\nvv 1 0 0\n", MeshFormat::obj) == "broken:2: unknown OBJ statement 'vv'");
  CHECK(error_of("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2\n", MeshFormat::obj) ==
        "broken:4: face with 2 vertices (at least 3 needed)");
  CHECK(error_of("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                 "property float z\nend_header\n0 0 zero\n",
                 MeshFormat::ply) == "broken:8: expected z coordinate, found 'zero'");
  CHECK(error_of("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n",
                 MeshFormat::ply) == "broken:3: the vertex element has no scalar property 'y'");
  // Index out of range.
  CHECK(error_of(off_head + "0 0 1\n3 0 1 2\n3 0 2 4\n", MeshFormat::off) ==
        "broken:8: vertex index 4 out of range (4 vertices)");
  CHECK(error_of("v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\nf 1 2 5\n", MeshFormat::obj) ==
        "broken:5: vertex index 5 out of range (3 vertices)");
  CHECK(error_of("v 0 0 0\nf 1 -2 1\n", MeshFormat::obj) ==
        "broken:2: vertex index -2 out of range (1 vertices defined so far)");
  CHECK(error_of("v 0 0 0\nf 0 1 1\n", MeshFormat::obj) ==
        "broken:2: vertex index 0 (OBJ indices start at 1)");
  // Non-finite coordinates.
  CHECK(error_of(off_head + "0 nan 1\n3 0 1 2\n3 0 2 3\n", MeshFormat::off) ==
        "broken:6: y coordinate is not finite (nan)");
  CHECK(error_of("v 0 0 inf\n", MeshFormat::obj) == "broken:1: z coordinate is not finite (inf)");
  CHECK(error_of("v 0 0 1e999\n", MeshFormat::obj) ==
        "broken:1: z coordinate '1e999' is out of range");
  // Truncated: fewer lines than the header promises.
  CHECK(error_of(off_head, MeshFormat::off) == "broken:5: file ends after 3 of 4 vertices");
  CHECK(error_of(off_head + "0 0 1\n3 0 1 2\n", MeshFormat::off) ==
        "broken:7: file ends after 1 of 2 faces");
  CHECK(error_of("ply\nformat ascii 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
                 "property double z\nelement face 1\nproperty list uchar int vertex_indices\n"
                 "end_header\n0 0 0\n1 0 0\n",
                 MeshFormat::ply) == "broken:11: file ends after 2 of 3 'vertex' elements");
  CHECK(error_of("ply\nformat ascii 1.0\nelement vertex 3\n", MeshFormat::ply) ==
        "broken:3: file ends before 'end_header'");
  const std::string binary_ply = format_mesh(cube(), MeshFormat::ply);
  CHECK(error_of(std::string_view(binary_ply).substr(0, binary_ply.size() - 100),
                 MeshFormat::ply) == "broken: file ends after 4 of 12 'face' elements");
  CHECK(error_of(std::string_view(binary_ply).substr(0, 250), MeshFormat::ply) ==
        "broken: file ends after 3 of 8 'vertex' elements");
}

TEST_CASE("io: lines beyond the header's counts are a warning") {
  const std::string text = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 1 2\n\n";
  const LoadedMesh loaded = read_mesh_from_string(text, MeshFormat::off, "extra.off");
  CHECK(loaded.warnings.front() ==
        "1 line after the last face ignored (from line 7; the header promises 3 vertices and 1 "
        "faces)");
}

TEST_CASE("io: strict reading turns a warning into an error") {
  const std::string open = "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  ReadOptions strict;
  strict.strict = true;
  CHECK(read_mesh_from_string(open, MeshFormat::off, "open.off").warnings.size() == 1);
  CHECK(error_of(open, MeshFormat::off, strict) ==
        "broken: strict reading refuses the file: 1 hole (boundary loop of 3 edges)");
  const std::string closed = format_mesh(cube(), MeshFormat::off);
  CHECK(read_mesh_from_string(closed, MeshFormat::off, "cube.off", strict).report.closed);
}

TEST_CASE("io: the provenance comment is written in every format and ignored on reading") {
  const std::string comment = "made by fishbone test\nscript: x.fish\r\n\nparameter r = 2";
  const Mesh mesh = cube(2.0);
  for (MeshFormat format : {MeshFormat::obj, MeshFormat::off, MeshFormat::ply, MeshFormat::stl})
    for (bool binary : {true, false}) {
      INFO(format_name(format) << " binary " << binary);
      const std::string bytes = format_mesh(mesh, format, {comment, binary});
      const LoadedMesh loaded = read_mesh_from_string(bytes, format, "c");
      CHECK(loaded.mesh.n_vertices() == 8);
      CHECK(loaded.warnings.empty());
      CHECK(bytes.find("made by fishbone test") != std::string::npos);
      if (format == MeshFormat::stl) {
        CHECK(bytes.find("script") == std::string::npos);
        continue;
      }
      const char* prefix = format == MeshFormat::ply ? "comment " : "# ";
      for (const char* line : {"made by fishbone test", "script: x.fish", "parameter r = 2"}) {
        const bool found =
            bytes.find(std::string("\n") + prefix + line + "\n") != std::string::npos ||
            bytes.starts_with(std::string(prefix) + line + "\n");
        CHECK(found);
      }
      CHECK(bytes.find('\r') == std::string::npos);
      CHECK(format_mesh(mesh, format, {comment, binary}) == bytes);  // no clock in the bytes
    }
  // OFF: after the last face, where every OFF reader (OpenMesh's too) accepts comments.
  const std::string off = format_mesh(mesh, MeshFormat::off, {comment, true});
  CHECK(off.starts_with("OFF\n8 12 0\n"));
  CHECK(off.ends_with(
      "\n3 1 7 5\n# made by fishbone test\n# script: x.fish\n#\n# parameter r = 2\n"));
}

TEST_CASE("io: atomic writes leave no partial or temporary file") {
  ScratchFolder folder("atomic");
  const Mesh mesh = cube();
  // Into a folder that does not exist.
  const fs::path nowhere = folder.path() / "no-such-folder" / "out.obj";
  CHECK_THROWS_AS(write_mesh(mesh, nowhere), MeshFileError);
  CHECK_THROWS_WITH(write_file_atomically(nowhere, "x"),
                    nowhere.string() + ": cannot create file (No such file or directory)");
  // Onto a folder: the temporary file is made, the rename fails, the temporary is removed.
  fs::create_directory(folder.path() / "taken.off");
  CHECK_THROWS_WITH(write_mesh(mesh, folder.path() / "taken.off"),
                    Catch::Contains("cannot write file"));
  // A mesh that cannot be formatted (NaN): nothing written, the old file kept.
  const fs::path target = folder.path() / "kept.ply";
  write_mesh(mesh, target);
  const std::string before = slurp(target);
  Mesh bad = cube();
  bad.set_point(VertexHandle(3), Vec3(0, std::nan(""), 0));
  CHECK_THROWS_WITH(write_mesh(bad, target),
                    target.string() + ": vertex 3 has a coordinate that is not finite (nan)");
  CHECK(slurp(target) == before);
  CHECK_THROWS_WITH(write_mesh(mesh, folder.path() / "x.txt"),
                    Catch::Contains("unknown mesh format"));
  CHECK(folder.entries() == std::vector<std::string>{"kept.ply", "taken.off"});
  // An existing file is replaced whole.
  write_file_atomically(target, "new");
  CHECK(slurp(target) == "new");
  CHECK(folder.entries() == std::vector<std::string>{"kept.ply", "taken.off"});
}

TEST_CASE("io: integers in a file are parsed with overflow checks") {
  const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";
  // -LLONG_MIN does not exist: the index is compared, never negated.
  CHECK(error_of(triangle + "f 1 2 -9223372036854775808\n", MeshFormat::obj) ==
        "broken:4: vertex index -9223372036854775808 out of range (3 vertices defined so far)");
  CHECK(error_of(triangle + "f 1 2 99999999999999999999\n", MeshFormat::obj) ==
        "broken:4: vertex index '99999999999999999999' out of range");
  CHECK(error_of(triangle + "f 1 2 9223372036854775807\n", MeshFormat::obj) ==
        "broken:4: vertex index 9223372036854775807 out of range");
  CHECK(error_of("OFF\n3 99999999999999999999 0\n", MeshFormat::off) ==
        "broken:2: the face count '99999999999999999999' is too large (at most 2147483647)");
  CHECK(error_of("OFF\n2147483648 1 0\n", MeshFormat::off) ==
        "broken:2: the vertex count '2147483648' is too large (at most 2147483647)");
  CHECK(
      error_of("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 -9223372036854775809\n", MeshFormat::off) ==
      "broken:6: a vertex index '-9223372036854775809' is out of range");
  CHECK(error_of("ply\nformat ascii 1.0\nelement vertex 9999999999\n", MeshFormat::ply) ==
        "broken:3: element count 9999999999 is too large (at most 2147483647)");
}

TEST_CASE("io: quoted tokens in messages are cut on a UTF-8 character boundary") {
  // 39 ASCII bytes, then a 2-byte character across the 40-byte cut.
  const std::string statement = std::string(39, 'a') + "\xc3\xa9" + "bbb";
  CHECK(error_of(statement + " 1\n", MeshFormat::obj) ==
        "broken:1: unknown OBJ statement '" + std::string(39, 'a') + "'");
  const std::string four = std::string(38, 'a') + "\xf0\x9f\x90\x9f" + "b";  // a 4-byte fish
  CHECK(error_of("v 0 0 " + four + "\n", MeshFormat::obj) ==
        "broken:1: expected z coordinate, found '" + std::string(38, 'a') + "...'");
}

TEST_CASE("io: counts in a header are never trusted for memory or time") {
  // Each would reserve gigabytes (or loop 2^31 times) if the header were believed.
  CHECK(error_of("OFF\n2147483647 2147483647 0\n0 0 0\n", MeshFormat::off) ==
        "broken:3: file ends after 1 of 2147483647 vertices");
  CHECK(error_of("ply\nformat ascii 1.0\nelement vertex 2147483647\nproperty float x\n"
                 "property float y\nproperty float z\nend_header\n0 0 0\n",
                 MeshFormat::ply) == "broken:8: file ends after 1 of 2147483647 'vertex' elements");
  const std::string binary_head =
      "ply\nformat binary_little_endian 1.0\nelement vertex 2147483647\nproperty double x\n"
      "property double y\nproperty double z\nelement face 2147483647\n"
      "property list uchar int vertex_indices\nend_header\n";
  CHECK(error_of(binary_head + std::string(24, '\0'), MeshFormat::ply) ==
        "broken: file ends after 1 of 2147483647 'vertex' elements");
  // Elements without properties hold no bytes: 2^31-1 of them cost nothing.
  std::string empty_elements =
      "ply\nformat binary_little_endian 1.0\nelement junk 2147483647\nelement other 2147483647\n"
      "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n";
  const float corners[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  empty_elements.append(reinterpret_cast<const char*>(corners), sizeof corners);
  const std::int32_t face[3] = {0, 1, 2};
  empty_elements += '\3';
  empty_elements.append(reinterpret_cast<const char*>(face), sizeof face);
  if (std::endian::native == std::endian::little) {
    const LoadedMesh loaded = read_mesh_from_string(empty_elements, MeshFormat::ply, "junk");
    CHECK(loaded.mesh.n_faces() == 1);
  }
}

TEST_CASE("io: a tiny weld tolerance welds like an exact weld (and is not quadratic)") {
  // 1e-300 once clamped every grid cell index to one cell, so each corner was compared with
  // every vertex made so far. Cells are now at least 2^-30 of the extent.
  Mesh mesh;
  std::vector<VertexHandle> grid;
  const int n = 60;
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) grid.push_back(mesh.add_vertex(Vec3(i * 0.1, j * 0.1, 0.25)));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const auto at = [&](int a, int b) { return grid[static_cast<std::size_t>(a * (n + 1) + b)]; };
      mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  const std::string stl = format_mesh(mesh, MeshFormat::stl);
  ReadOptions tiny;
  tiny.weld_tolerance = 1e-300;
  const LoadedMesh exact = read_mesh_from_string(stl, MeshFormat::stl, "grid");
  const LoadedMesh welded = read_mesh_from_string(stl, MeshFormat::stl, "grid", tiny);
  CHECK(welded.mesh.n_vertices() == exact.mesh.n_vertices());
  CHECK(welded.mesh.n_vertices() == static_cast<std::size_t>((n + 1) * (n + 1)));
  CHECK(format_mesh(welded.mesh, MeshFormat::obj) == format_mesh(exact.mesh, MeshFormat::obj));
}

TEST_CASE("io: only regular files are read: a FIFO or a device is a clear error") {
  ScratchFolder folder("special");
  const fs::path fifo = folder.path() / "pipe.off";
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  // Refused at once, without waiting for a writer.
  CHECK_THROWS_WITH(read_mesh(fifo), fifo.string() + ": cannot read file (not a regular file)");
  CHECK_THROWS_WITH(read_input_file("/dev/zero"),
                    "/dev/zero: cannot read file (not a regular file)");
  const fs::path link = folder.path() / "zero.stl";
  fs::create_symlink("/dev/zero", link);
  CHECK_THROWS_WITH(read_mesh(link), link.string() + ": cannot read file (not a regular file)");
  const fs::path text = folder.path() / "text.obj";
  write_file_atomically(text, "v 0 0 0\n");
  CHECK(read_input_file(text) == "v 0 0 0\n");
}

TEST_CASE("io: a set of files is written all or nothing") {
  ScratchFolder folder("all-or-nothing");
  const fs::path a = folder.path() / "a.obj", b = folder.path() / "b.json";
  write_file_atomically(a, "old a");
  fs::create_directory(folder.path() / "c.json");
  // a is renamed first, then c is found to be a folder: a gets its old bytes back.
  const std::string new_a = "new a", new_b = "new b", new_c = "new c";
  const OutputFile files[] = {{a, new_a}, {b, new_b}, {folder.path() / "c.json", new_c}};
  CHECK_THROWS_WITH(write_files_atomically(files),
                    (folder.path() / "c.json").string() + ": cannot write file (it is a folder)");
  CHECK(slurp(a) == "old a");
  CHECK(!fs::exists(b));
  CHECK(folder.entries() == std::vector<std::string>{"a.obj", "c.json"});
  // Without the folder in the way all three are written, and nothing else is left.
  fs::remove(folder.path() / "c.json");
  write_files_atomically(files);
  CHECK(slurp(a) == "new a");
  CHECK(slurp(b) == "new b");
  CHECK(folder.entries() == std::vector<std::string>{"a.obj", "b.json", "c.json"});
  // The same path twice: the last one wins.
  const OutputFile twice[] = {{a, new_b}, {a, new_c}};
  write_files_atomically(twice);
  CHECK(slurp(a) == "new c");
}

TEST_CASE("io: a symlink planted at a temporary name is not followed") {
  ScratchFolder folder("symlinks");
  const fs::path victim = folder.path() / "victim.txt";
  write_file_atomically(victim, "precious");
  // Every name the next writes of this process could pick for out.obj.
  const std::string prefix = ".out.obj." + std::to_string(::getpid()) + ".";
  for (int n = 0; n < 400; ++n)
    fs::create_symlink(victim, folder.path() / (prefix + std::to_string(n) + ".tmp"));
  for (int i = 0; i < 3; ++i) write_file_atomically(folder.path() / "out.obj", "written");
  CHECK(slurp(victim) == "precious");
  CHECK(slurp(folder.path() / "out.obj") == "written");
  CHECK(fs::is_regular_file(fs::symlink_status(folder.path() / "out.obj")));
}

TEST_CASE("io: long output names: up to 255 bytes written, longer a clear error") {
  ScratchFolder folder("long-names");
  for (std::size_t length : {200, 240, 241, 250, 255}) {
    const fs::path path = folder.path() / (std::string(length - 4, 'n') + ".obj");
    write_file_atomically(path, "x");
    CHECK(slurp(path) == "x");
  }
  // A multi-byte character at the cut of the temporary name is not split (it must still open).
  std::string accented;
  while (accented.size() < 248) accented += "\xc3\xa9";
  write_file_atomically(folder.path() / (accented + ".obj"), "y");
  CHECK(folder.entries().size() == 6);
  const fs::path too_long = folder.path() / (std::string(300, 'n') + ".obj");
  CHECK_THROWS_WITH(
      write_file_atomically(too_long, "x"),
      too_long.string() + ": the file name is 304 bytes long; the limit is 255 bytes");
  CHECK(folder.entries().size() == 6);
}

TEST_CASE("io: deleted elements are left out when writing") {
  Mesh mesh = cube();
  mesh.delete_face(FaceHandle(0), true);
  const LoadedMesh loaded =
      read_mesh_from_string(format_mesh(mesh, MeshFormat::obj), MeshFormat::obj, "d");
  CHECK(loaded.mesh.n_faces() == 11);
  CHECK(loaded.mesh.n_vertices() == 8);
  CHECK(loaded.warnings == std::vector<std::string>{"1 hole (boundary loop of 3 edges)"});
}

TEST_CASE("io: binary PLY written straight from the Mesh is the bytes of its arrays") {
  for (int deleted = -1; deleted < 8; ++deleted) {
    INFO("deleted vertex " << deleted);
    Mesh mesh = cube();
    if (deleted >= 0) mesh.delete_vertex(VertexHandle(deleted), false);  // left as garbage
    const WriteOptions options{"a comment\nover two lines", true};
    const std::string direct = format_mesh(mesh, MeshFormat::ply, options);
    CHECK(direct == io_detail::format_ply(io_detail::mesh_arrays(mesh), options));
    const LoadedMesh loaded = read_mesh_from_string(direct, MeshFormat::ply, "d.ply");
    CHECK(loaded.mesh.n_vertices() == (deleted >= 0 ? 7U : 8U));
  }
}

TEST_CASE("io: format_mesh_to hands format_mesh's bytes in pieces, write_mesh writes them") {
  ScratchFolder folder("pieces");
  Mesh strip = awkward_strip(11, 9000);  // binary PLY over 200 KB: several pieces
  strip.delete_vertex(VertexHandle(17), false);
  Mesh in_float_range = strip;  // for STL, single precision by format
  for (VertexHandle vertex : in_float_range.vertices()) {
    Vec3 point = in_float_range.point(vertex);
    point[0] = std::remainder(point[0], 1000.0);
    in_float_range.set_point(vertex, point);
  }
  for (const auto& [format, binary] : {std::pair{MeshFormat::obj, false},
                                       {MeshFormat::off, false},
                                       {MeshFormat::ply, false},
                                       {MeshFormat::ply, true},
                                       {MeshFormat::stl, false},
                                       {MeshFormat::stl, true}}) {
    INFO(format_name(format) << (binary ? " binary" : " ascii"));
    const Mesh& mesh = format == MeshFormat::stl ? in_float_range : strip;
    const WriteOptions options{"provenance", binary};
    std::string joined;
    std::size_t pieces = 0, largest = 0;
    format_mesh_to(mesh, format, options, [&](std::string_view piece) {
      joined += piece;
      ++pieces;
      largest = std::max(largest, piece.size());
    });
    const std::string whole = format_mesh(mesh, format, options);
    CHECK(joined == whole);
    if (binary) {
      CHECK(pieces > 3);
      CHECK(largest <= 65536);
    }
    const fs::path path = folder.path() / (std::string("out.") + std::string(format_name(format)));
    write_mesh(mesh, path, options);
    CHECK(slurp(path) == whole);
  }
}

TEST_CASE("io: a format cache reuses the text of unchanged chunks and never changes the bytes") {
  Mesh mesh = awkward_strip(5, 10000);  // 3 chunks of 4096 points, 3 of triangles
  const auto written = [](const Mesh& m, MeshFormat format, FormatCache* cache) {
    std::string out;
    format_mesh_to(
        m, format, {"c", false}, [&](std::string_view piece) { out += piece; }, cache);
    return out;
  };
  FormatCache cache;
  for (MeshFormat format : {MeshFormat::obj, MeshFormat::off, MeshFormat::ply, MeshFormat::obj}) {
    INFO(format_name(format));
    CHECK(written(mesh, format, &cache) == format_mesh(mesh, format, {"c", false}));
    CHECK(cache.points.text.size() == 3);
    CHECK(cache.triangles.text.size() == 3);
  }
  // A kept chunk is written as kept while its input is the same (here a marker shows it)...
  cache.points.text[1] = "kept\n";
  const std::string reused = written(mesh, MeshFormat::obj, &cache);
  CHECK(reused.find("kept\n") != std::string::npos);
  CHECK(reused.size() < format_mesh(mesh, MeshFormat::obj, {"c", false}).size());
  // ... and made again once one bit of it differs (-0 for +0 too), the others still reused.
  cache.points.text[0] = "kept too\n";
  mesh.set_point(VertexHandle(5000), -mesh.point(VertexHandle(5000)));
  std::string again = written(mesh, MeshFormat::obj, &cache);
  CHECK(again.find("kept\n") == std::string::npos);
  CHECK(again.find("kept too\n") != std::string::npos);
  cache.points.text[0] = cache.points.text[2];  // wrong text, then the right input: made again
  mesh.set_point(VertexHandle(0), -mesh.point(VertexHandle(0)));
  CHECK(written(mesh, MeshFormat::obj, &cache) == format_mesh(mesh, MeshFormat::obj, {"c", false}));
  // Fewer elements: the cache shrinks with them.
  const Mesh small = awkward_strip(5, 100);
  CHECK(written(small, MeshFormat::obj, &cache) ==
        format_mesh(small, MeshFormat::obj, {"c", false}));
  CHECK(cache.points.text.size() == 1);
}

TEST_CASE("io: a file written in pieces that fails part way leaves the old file and no other") {
  ScratchFolder folder("pieces-fail");
  const fs::path target = folder.path() / "out.ply";
  write_file_atomically(target, "old");
  Mesh bad = awkward_strip(3, 9000);
  bad.set_point(VertexHandle(8000), Vec3(1, 2, std::numeric_limits<double>::infinity()));
  CHECK_THROWS_WITH(write_mesh(bad, target),
                    target.string() + ": vertex 8000 has a coordinate that is not finite (inf)");
  const OutputFile files[] = {{folder.path() / "a.json", "a"},
                              {folder.path() / "b.obj", {}, [](const ChunkWriter& write) {
                                 write("first piece");
                                 throw MeshFileError("b.obj", 0, "no more");
                               }}};
  CHECK_THROWS_WITH(write_files_atomically(files), "b.obj: no more");
  CHECK(slurp(target) == "old");
  CHECK(folder.entries() == std::vector<std::string>{"out.ply"});
}

TEST_CASE("io: the real meshes load with no warning, closed, one component") {
  struct Expected {
    const char* file;
    int vertices, faces, genus;
  };
  // Counts from data/README.md; genus found by this reader (fandisk: 0 as expected).
  const Expected meshes[] = {{"fandisk.off", 6475, 12946, 0},
                             {"joint.off", 221, 446, 2},
                             {"part.off", 175, 346, 0},
                             {"anchor_dense.off", 3793, 7598, 4}};
  for (const auto& expected : meshes) {
    INFO(expected.file);
    const LoadedMesh loaded = read_mesh(fs::path(FISHBONE_DATA_DIR) / expected.file);
    CHECK(loaded.warnings.empty());
    CHECK(loaded.report.vertices == expected.vertices);
    CHECK(loaded.report.faces == expected.faces);
    CHECK(loaded.report.closed);
    CHECK(loaded.report.components == 1);
    CHECK(loaded.report.genus == expected.genus);
    // Through our own OFF writer and back: same bytes again.
    const std::string bytes = format_mesh(loaded.mesh, MeshFormat::off);
    const LoadedMesh again = read_mesh_from_string(bytes, MeshFormat::off, "again");
    CHECK(format_mesh(again.mesh, MeshFormat::off) == bytes);
  }
}
