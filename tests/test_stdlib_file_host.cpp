// The file host's mesh saves: written straight from the mesh on commit, in pieces, through the
// per-output format cache, with the bytes format_mesh gives.

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <sstream>

#include "geom/mesh/io.h"
#include "stdlib/file_host.h"
#include "stdlib/objects.h"
#include "tests/cli_support.h"
#include "tests/mesh_fixtures.h"

using namespace fishbone;

namespace {

lang::Value mesh_value(const geom::Mesh& mesh) {
  return lang::Value::object(std::make_shared<stdlib::MeshObject>(
      std::make_shared<const geom::Mesh>(mesh), nullptr, "test"));
}

}  // namespace

TEST_CASE("file host: saved meshes are the bytes of format_mesh, commit after commit") {
  test::ScratchFolder folder("file-host");
  stdlib::FileHostOptions options;
  options.output_folder = folder.path();
  options.provenance = "made by a test";
  options.quiet = true;
  std::ostringstream out;
  stdlib::FileEffectHost host(options, out);
  const lang::EffectContext context{folder.path().string(), {}};
  geom::Mesh mesh = test::flat_square(80, 1);  // 6561 vertices: two chunks of lines
  const geom::WriteOptions write{"made by a test", true};
  for (int commit = 0; commit < 4; ++commit) {
    INFO("commit " << commit);
    // Each time one vertex moves: one chunk changes, the others come from the cache.
    geom::Vec3 point = mesh.point(geom::VertexHandle(100 * commit));
    point[2] += 0.125;
    mesh.set_point(geom::VertexHandle(100 * commit), point);
    const lang::Value value = mesh_value(mesh);
    for (const char* name : {"a.obj", "a.off", "a.ply", "a.stl"}) host.save(value, name, context);
    if (commit == 2) host.save(mesh_value(test::cube()), "a.obj", context);  // the last one wins
    host.commit();
    const geom::Mesh& obj = commit == 2 ? test::cube() : mesh;
    CHECK(test::read_file(folder.path() / "a.obj") ==
          geom::format_mesh(obj, geom::MeshFormat::obj, write));
    CHECK(test::read_file(folder.path() / "a.off") ==
          geom::format_mesh(mesh, geom::MeshFormat::off, write));
    CHECK(test::read_file(folder.path() / "a.ply") ==
          geom::format_mesh(mesh, geom::MeshFormat::ply, write));
    CHECK(test::read_file(folder.path() / "a.stl") ==
          geom::format_mesh(mesh, geom::MeshFormat::stl, write));
  }
}

TEST_CASE("file host: hosts made one per run share the caches they are given") {
  // As watch and the REPL make them: a host per run, one FormatCaches for the session. The
  // second host finds the first one's chunks of the same file, and writes format_mesh's bytes.
  test::ScratchFolder folder("file-host-shared");
  stdlib::FileHostOptions options;
  options.output_folder = folder.path();
  options.quiet = true;
  options.format_caches = std::make_shared<stdlib::FormatCaches>();
  const lang::EffectContext context{folder.path().string(), {}};
  geom::Mesh mesh = test::flat_square(80, 1);
  std::ostringstream out;
  for (int run = 0; run < 2; ++run) {
    stdlib::FileEffectHost host(options, out);
    geom::Vec3 point = mesh.point(geom::VertexHandle(7));
    point[2] += 0.25;
    mesh.set_point(geom::VertexHandle(7), point);
    host.save(mesh_value(mesh), "a.obj", context);
    host.commit();
    CHECK(test::read_file(folder.path() / "a.obj") ==
          geom::format_mesh(mesh, geom::MeshFormat::obj, geom::WriteOptions{"", true}));
    REQUIRE(options.format_caches->count(folder.path() / "a.obj") == 1);
    CHECK(options.format_caches->at(folder.path() / "a.obj").points.text.size() == 2);
  }
  // A host without shared caches keeps its own: the shared ones are not touched.
  options.format_caches->clear();
  stdlib::FileHostOptions own = options;
  own.format_caches = nullptr;
  stdlib::FileEffectHost host(own, out);
  host.save(mesh_value(mesh), "b.obj", context);
  host.commit();
  CHECK(options.format_caches->empty());
}

TEST_CASE("file host: a mesh that cannot be written is an error at its save, not at the commit") {
  test::ScratchFolder folder("file-host-errors");
  stdlib::FileHostOptions options;
  options.output_folder = folder.path();
  options.quiet = true;
  std::ostringstream out;
  stdlib::FileEffectHost host(options, out);
  const lang::EffectContext context{folder.path().string(), {}};
  geom::Mesh bad = test::cube();
  bad.set_point(geom::VertexHandle(2), geom::Vec3(std::nan(""), 0, 0));
  for (const char* name : {"b.obj", "b.off", "b.ply", "b.stl"})
    CHECK_THROWS_WITH(host.save(mesh_value(bad), name, context),
                      "vertex 2 has a coordinate that is not finite (nan)");
  host.commit();
  CHECK(std::filesystem::is_empty(folder.path()));
}

TEST_CASE("file host: rendered meshes are the bytes of a full picture, run after run") {
  // One RenderCaches for the session, a host per run (as watch and the REPL): after the first
  // picture, each one is drawn from the cache where the mesh changed, with the same bytes.
  test::ScratchFolder folder("file-host-render");
  stdlib::FileHostOptions options;
  options.output_folder = folder.path();
  options.quiet = true;
  options.render.width = 240;
  options.render.height = 180;
  options.render.wireframe = true;
  options.render_caches = std::make_shared<stdlib::RenderCaches>();
  const lang::EffectContext context{folder.path().string(), {}};
  geom::Mesh mesh = test::flat_square(40, 1);
  std::ostringstream out;
  for (int run = 0; run < 4; ++run) {
    INFO("run " << run);
    stdlib::FileEffectHost host(options, out);
    geom::Vec3 point = mesh.point(geom::VertexHandle(200 + 37 * run));
    point[2] += 0.05;
    mesh.set_point(geom::VertexHandle(200 + 37 * run), point);
    host.render(mesh_value(mesh), "a.png", context);
    host.commit();
    const std::vector<std::uint8_t> png = geom::encode_png(geom::render(mesh, options.render));
    CHECK(test::read_file(folder.path() / "a.png") == std::string(png.begin(), png.end()));
    REQUIRE(options.render_caches->count(folder.path() / "a.png") == 1);
    const stdlib::PictureCache& cache = options.render_caches->at(folder.path() / "a.png");
    CHECK(cache.render.last().incremental == (run > 0));
    CHECK(cache.png.last().incremental == (run > 0));
  }
  // A commit without the picture lets go of its cache.
  stdlib::FileEffectHost host(options, out);
  host.save(mesh_value(mesh), "a.obj", context);
  host.commit();
  CHECK(options.render_caches->empty());
  // A host without caches (a single run) draws whole pictures, the same bytes.
  stdlib::FileHostOptions single = options;
  single.render_caches = nullptr;
  stdlib::FileEffectHost once(single, out);
  once.render(mesh_value(mesh), "b.png", context);
  once.commit();
  const std::vector<std::uint8_t> png = geom::encode_png(geom::render(mesh, options.render));
  CHECK(test::read_file(folder.path() / "b.png") == std::string(png.begin(), png.end()));
  CHECK(options.render_caches->empty());
}
