// Mesh IO speed: fishbone's exact readers/writers against OpenMesh's own IO, per format and
// direction, on a generated torus of ~N faces (argv[1], default 1000000). Both read the same
// file (the one fishbone wrote); each writes its own. fishbone's read includes validation and
// building the Mesh; OpenMesh's read includes building its mesh. fishbone's write_mesh is
// atomic (a temporary file, fsync, rename); OpenMesh's writer is not, so the "plain" column
// times fishbone's format_mesh_to (the bytes write_mesh writes, in the same pieces) into fwrite,
// like with like. Prints figures, asserts nothing.

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Core/System/omstream.hh>

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <functional>
#include <string>

#include "geom/mesh/io.h"

namespace fs = std::filesystem;
using fishbone::geom::Mesh;
using fishbone::geom::Vec3;
using OpenMeshTriMesh = OpenMesh::TriMesh_ArrayKernelT<>;  // float points: what its IO keeps

namespace {

// A torus grid with irrational-looking double coordinates, 2 * n * m faces.
Mesh make_torus(long faces) {
  const int m =
      std::max(3, static_cast<int>(std::lround(std::sqrt(static_cast<double>(faces) / 8))));
  const int n = std::max(3, static_cast<int>(faces / (2 * m)));
  Mesh mesh;
  mesh.reserve(static_cast<std::size_t>(n) * m, 3 * static_cast<std::size_t>(n) * m,
               2 * static_cast<std::size_t>(n) * m);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      const double u = 2 * M_PI * i / n, v = 2 * M_PI * j / m;
      const double r = 1.7 + 0.6 * std::cos(v);
      mesh.add_vertex(
          Vec3(r * std::cos(u) + 0.1234567, r * std::sin(u) - 3.3333333, 0.6 * std::sin(v)));
    }
  auto id = [&](int i, int j) { return Mesh::VertexHandle(((i + n) % n) * m + (j + m) % m); };
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < m; ++j) {
      mesh.add_face(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      mesh.add_face(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return mesh;
}

OpenMeshTriMesh to_openmesh(const Mesh& mesh) {
  OpenMeshTriMesh out;
  for (auto v : mesh.vertices()) {
    const Vec3& p = mesh.point(v);
    out.add_vertex(OpenMeshTriMesh::Point(static_cast<float>(p[0]), static_cast<float>(p[1]),
                                          static_cast<float>(p[2])));
  }
  for (auto f : mesh.faces()) {
    std::vector<OpenMeshTriMesh::VertexHandle> corners;
    for (auto v : mesh.fv_range(f)) corners.emplace_back(v.idx());
    out.add_face(corners);
  }
  return out;
}

// CPU time of this process (user + system), best of `repeats` runs: the machine is shared, so
// wall-clock time would measure the neighbours.
double seconds(const std::function<void()>& work, int repeats) {
  double best = 0;
  for (int run = 0; run < repeats; ++run) {
    timespec start{}, stop{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &start);
    work();
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &stop);
    const double elapsed = static_cast<double>(stop.tv_sec - start.tv_sec) +
                           1e-9 * static_cast<double>(stop.tv_nsec - start.tv_nsec);
    best = run == 0 ? elapsed : std::min(best, elapsed);
  }
  return best;
}

struct Case {
  const char* label;
  const char* extension;
  bool binary;
};

}  // namespace

int main(int argc, char** argv) {
  const long faces = argc > 1 ? std::atol(argv[1]) : 1000000;
  const int repeats = faces <= 300000 ? 3 : 1;
  // Reads are the shorter runs and the more disturbed by the neighbours on a shared machine:
  // best of 3 at every size (for both readers alike).
  const int read_repeats = 3;
  omlog().disable();  // OpenMesh's writers log every file they write
  const fs::path folder =
      fs::temp_directory_path() / ("fishbone-bench-io-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  const Mesh mesh = make_torus(faces);
  const OpenMeshTriMesh om_mesh = to_openmesh(mesh);
  std::printf(
      "torus: %zu vertices, %zu faces; CPU seconds, writes best of %d, reads best of %d\n\n",
      mesh.n_vertices(), mesh.n_faces(), repeats, read_repeats);
  std::printf("%-11s %-6s %10s %10s %8s %10s %8s %10s\n", "format", "dir", "fishbone", "OpenMesh",
              "ratio", "size MB", "plain", "ratio");
  const Case cases[] = {{"obj", ".obj", false},       {"off", ".off", false},
                        {"ply binary", ".ply", true}, {"ply ascii", ".ply", false},
                        {"stl binary", ".stl", true}, {"stl ascii", ".stl", false}};
  for (const Case& c : cases) {
    const fs::path ours = folder / (std::string("fishbone") + c.extension);
    const fs::path theirs = folder / (std::string("openmesh") + c.extension);
    const std::string plain = (folder / (std::string("plain") + c.extension)).string();
    OpenMesh::IO::Options options;
    if (c.binary) options += OpenMesh::IO::Options::Binary;
    const double write_ours = seconds(
        [&] {
          fishbone::geom::write_mesh(mesh, ours, {"bench", c.binary});
        },
        repeats);
    const double write_plain = seconds(
        [&] {
          std::FILE* file = std::fopen(plain.c_str(), "wb");
          if (file == nullptr) {
            std::perror("bench_io: plain write");
            return;
          }
          fishbone::geom::format_mesh_to(
              mesh, *fishbone::geom::format_from_extension(ours), {"bench", c.binary},
              [&](std::string_view bytes) {
                if (std::fwrite(bytes.data(), 1, bytes.size(), file) != bytes.size())
                  std::perror("bench_io: plain write");
              });
          std::fclose(file);
        },
        repeats);
    const double write_theirs =
        seconds([&] { OpenMesh::IO::write_mesh(om_mesh, theirs.string(), options); }, repeats);
    std::size_t read_faces = 0, om_faces = 0;
    const double read_ours =
        seconds([&] { read_faces = fishbone::geom::read_mesh(ours).mesh.n_faces(); }, read_repeats);
    const double read_theirs = seconds(
        [&] {
          OpenMeshTriMesh loaded;
          OpenMesh::IO::Options read_options = options;
          OpenMesh::IO::read_mesh(loaded, ours.string(), read_options);
          om_faces = loaded.n_faces();
        },
        read_repeats);
    const double megabytes = static_cast<double>(fs::file_size(ours)) / 1e6;
    std::printf("%-11s %-6s %9.3fs %9.3fs %8.2f %10.1f %7.3fs %10.2f\n", c.label, "write",
                write_ours, write_theirs, write_ours / write_theirs, megabytes, write_plain,
                write_plain / write_theirs);
    std::printf("%-11s %-6s %9.3fs %9.3fs %8.2f %10s   (faces read: %zu / %zu)\n", c.label, "read",
                read_ours, read_theirs, read_ours / read_theirs, "", read_faces, om_faces);
  }
  fs::remove_all(folder);
  return 0;
}
