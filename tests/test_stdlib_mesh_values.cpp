// Mesh values of the stdlib (stdlib/objects.h): a stitched mesh is planned when `stitch` is
// evaluated and built only when something needs the whole mesh; its patch's figures come from
// the plan, the same bits as measuring the built mesh; stitches into one target share the cut
// of an unchanged boundary, so a radius change re-stitches without cutting again.

#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "geom/mesh/surface_point.h"
#include "geom/method/backbone.h"
#include "geom/method/grid.h"
#include "geom/method/ribs.h"
#include "geom/metrics/metrics.h"
#include "geom/shapes/shapes.h"
#include "geom/stitch/stitch.h"
#include "lang/diagnostics.h"
#include "lang/effects.h"
#include "lang/interpreter.h"
#include "lang/modules.h"
#include "stdlib/objects.h"
#include "stdlib/stdlib.h"
#include "stdlib/stitch_steps.h"
#include "tests/stdlib_session.h"

using namespace fishbone;

namespace {

const char* const script = R"(use "profiles"
param radius = 0.25
part   = blend_box(size = (4, 2, 2), blend = 0.3, faces = 20000, sampling = "random", seed = 7)
spine  = backbone(part, through = [(-1.5, 0.95, 0.95), (0, 0.96, 0.95), (1.5, 0.95, 0.95)])
ribs   = cut(part, spine, count = 40, reach = 0.8)
crest  = trajectory(ribs, crest())
left   = trajectory(ribs, offset(-0.5, from = crest))
right  = trajectory(ribs, offset( 0.5, from = crest))
grid   = resample(ribs, left, right, samples = 13)
inner  = [trajectory(ribs, offset(-0.375, from = crest)), trajectory(ribs, offset(0.375, from = crest))]
edited = reshape(grid, inner[0], inner[1], fillet(radius))
result = stitch(part, edited)
report noise(part, grid), noise(result, edited)
)";

struct Session : fishbone::test::StdlibSession {
  explicit Session(const char* text = script) : StdlibSession("values.fish", text) {}
};

// A random 6000-face blend box as a script's value.
std::shared_ptr<const stdlib::MeshObject> small_blend_box() {
  geom::ShapeOptions shape_options;
  shape_options.faces = 6000;
  shape_options.sampling = geom::Sampling::random;
  shape_options.seed = 3;
  return std::make_shared<const stdlib::MeshObject>(
      std::make_shared<const geom::Mesh>(geom::blend_box({}, shape_options).mesh), nullptr,
      "blend_box");
}

}  // namespace

TEST_CASE("stdlib: a stitched mesh is built only when the whole mesh is needed") {
  Session s;
  REQUIRE(s.interpreter.run(s.host, s.diagnostics));
  const auto result = s.object<stdlib::MeshObject>("result");
  // The run reported the patch's noise without building the result.
  CHECK_FALSE(result->built());
  const std::size_t vertices = result->vertex_count(), faces = result->face_count();
  CHECK(result->describe() == "<mesh stitch: " + std::to_string(vertices) + " vertices, " +
                                  std::to_string(faces) + " faces>");
  CHECK_FALSE(result->built());
  const auto noise = s.object<stdlib::MetricsObject>("noise(result, edited)");
  const auto edited = s.object<stdlib::GridObject>("edited");

  // Built: the sizes it announced, and the patch's figures measured on the built mesh are the
  // figures the plan gave, bit for bit.
  const geom::Mesh& mesh = result->mesh();
  CHECK(result->built());
  CHECK(mesh.n_vertices() == vertices);
  CHECK(mesh.n_faces() == faces);
  const stdlib::Region* region = result->region_of(*edited);
  REQUIRE(region != nullptr);
  CHECK(noise->metrics().noise == geom::normal_noise(mesh, region->faces));
  CHECK(noise->metrics().quality == geom::triangle_quality(mesh, region->faces));
  CHECK(noise->metrics().noise.faces == region->faces.size());
}

TEST_CASE("stdlib: a radius change re-stitches along the cut the first stitch made") {
  Session s;
  REQUIRE(s.interpreter.run(s.host, s.diagnostics));
  const auto part_value = s.interpreter.evaluate("part", s.diagnostics);
  REQUIRE(part_value.has_value());
  const auto part = part_value->as<stdlib::MeshObject>();
  const auto grid = s.object<stdlib::GridObject>("grid");
  // noise(part, grid) cut the grid's boundary; stitch(part, edited) found the same boundary
  // (the reshape keeps the grid's outer columns and end ribs) in the call memo, and so does
  // every radius: the cut is a value of its own there, keyed by the target and the boundary.
  const auto part_fingerprint = s.interpreter.call_memo().fingerprint(*part_value);
  REQUIRE(part_fingerprint.has_value());
  geom::StitchOptions options;
  const geom::StitchBoundary first_boundary = geom::stitch_boundary(part->mesh(), grid->grid());
  const auto key = stdlib::cut_key(*part_fingerprint, first_boundary, options.snap);
  // The seam mended round that cut: the same for every radius (the grid's shape and the patch's
  // triangles do not change), another with another diagonal, fan, cut or step.
  const auto seam = stdlib::seam_key(key, grid->grid(), first_boundary, options);
  geom::StitchOptions backward;
  backward.patch.diagonal = geom::Diagonal::backward;
  CHECK_FALSE(stdlib::seam_key(key, grid->grid(), first_boundary, backward) == seam);
  geom::StitchOptions fanned;
  fanned.fan_crossings = true;
  CHECK_FALSE(stdlib::seam_key(key, grid->grid(), first_boundary, fanned) == seam);
  CHECK_FALSE(stdlib::seam_key(lang::Fingerprint{1, 2}, grid->grid(), first_boundary, options) ==
              seam);
  geom::StitchBoundary shifted = first_boundary;
  REQUIRE(shifted.step_start.at(0).size() > 1);
  shifted.step_start[0][1] += 1;
  CHECK_FALSE(stdlib::seam_key(key, grid->grid(), shifted, options) == seam);
  const std::size_t hits = s.interpreter.call_memo().hits();
  CHECK(hits >= 1);
  for (const char* radius : {"radius=0.3", "radius=0.2"}) {
    REQUIRE(s.interpreter.set_param(radius, s.diagnostics));
    REQUIRE(s.interpreter.check(s.diagnostics));
    REQUIRE(s.interpreter.run(s.host, s.diagnostics));
    const auto edited = s.object<stdlib::GridObject>("edited");
    const geom::StitchBoundary boundary = geom::stitch_boundary(part->mesh(), edited->grid());
    CHECK(stdlib::cut_key(*part_fingerprint, boundary, options.snap) == key);
    CHECK(stdlib::seam_key(key, edited->grid(), boundary, options) == seam);
  }
  // Each radius: the stitch's cut, its mended seam and its layout came from the memo, and so did
  // the two `line()` of fillet (profiles.fish), and nothing else (the other bindings are the
  // evaluation cache's; the calls with the new radius are new).
  CHECK(s.interpreter.call_memo().hits() == hits + 2 * 5);
  // The variant's mesh is the mesh a fresh interpreter stitches with the same radius.
  const auto reused = s.object<stdlib::MeshObject>("result");
  Session fresh;
  REQUIRE(fresh.interpreter.set_param("radius=0.2", fresh.diagnostics));
  REQUIRE(fresh.interpreter.check(fresh.diagnostics));
  const auto direct = fresh.object<stdlib::MeshObject>("result");
  REQUIRE(reused->mesh().n_vertices() == direct->mesh().n_vertices());
  REQUIRE(reused->mesh().n_faces() == direct->mesh().n_faces());
  std::size_t differ = 0;
  for (const geom::VertexHandle v : reused->mesh().vertices())
    differ += reused->mesh().point(v) != direct->mesh().point(v);
  for (const geom::FaceHandle f : reused->mesh().faces())
    differ += geom::face_corners(reused->mesh(), f) != geom::face_corners(direct->mesh(), f);
  CHECK(differ == 0);
}

TEST_CASE("stdlib: a built stitched mesh lets go of its target, so a chain holds one mesh") {
  auto base = small_blend_box();
  const double c = 0.7 + 0.3 / std::sqrt(2.0);
  geom::CutOptions cut_options;
  cut_options.stations = geom::StationSpec::by_count(20);
  cut_options.reach = 0.8;
  geom::Ribs ribs = geom::cut(
      base->mesh(), geom::make_backbone({geom::Vec3(-1.5, c, c), geom::Vec3(1.5, c, c)}, {}),
      cut_options);
  const std::vector<double> a(ribs.ribs.size(), -0.5), b(ribs.ribs.size(), 0.5);
  geom::Grid grid = geom::make_grid(base->mesh(), ribs, a, b, {9});
  auto ribs_object =
      std::make_shared<const stdlib::RibsObject>(base, std::move(ribs), cut_options.stations);
  auto grid_object = std::make_shared<const stdlib::GridObject>(ribs_object, std::move(grid),
                                                                stdlib::GridOrigin::resample);

  // Stitch the grid's patch into the mesh, then again into the result (another target: the
  // boundary samples are projected onto it), and so on.
  const auto stitched_into = [&](const std::shared_ptr<const stdlib::MeshObject>& target) {
    geom::StitchOptions options;
    options.target_identity = target->identity();
    auto plan = std::make_shared<const geom::StitchPlan>(
        geom::plan_stitch(target->mesh(), grid_object->grid(), options));
    return std::make_shared<const stdlib::MeshObject>(target, std::move(plan), grid_object);
  };
  auto first = stitched_into(base);
  auto second = stitched_into(first);  // builds `first`: the plan needs its whole mesh
  CHECK(first->built());
  CHECK_FALSE(second->built());
  std::weak_ptr<const stdlib::MeshObject> watch = first;
  first.reset();
  CHECK_FALSE(watch.expired());  // `second` holds it until it is built
  const auto noise_before = geom::normal_noise(*second->patch_neighbourhood(*grid_object));
  const geom::Mesh& mesh = second->mesh();
  CHECK(watch.expired());
  // Built, its patch is measured on the mesh: the same bits as from the plan.
  CHECK(geom::normal_noise(*second->patch_neighbourhood(*grid_object)) == noise_before);
  CHECK(second->vertex_count() == mesh.n_vertices());
  CHECK(second->face_count() == mesh.n_faces());
}

TEST_CASE("stdlib: the stitch's memo keys differ for another target, snap or bit") {
  const std::vector<std::vector<geom::CutPoint>> loops{
      {geom::CutPoint{geom::SurfacePoint::at_vertex(geom::VertexHandle(1)), geom::Vec3(0, 1, 2), 0},
       geom::CutPoint{geom::SurfacePoint::on_edge(geom::EdgeHandle(4), 0.25), geom::Vec3(0.0, 1, 2),
                      1},
       geom::CutPoint{geom::SurfacePoint::in_face(geom::FaceHandle(7), geom::Vec3(0.2, 0.3, 0.5)),
                      geom::Vec3(1, 1, 2), 2}}};
  geom::StitchBoundary boundary;
  boundary.loops = loops;
  const lang::Fingerprint target{10, 20};
  const auto key = stdlib::cut_key(target, boundary, 1e-3);
  CHECK(stdlib::cut_key(target, boundary, 1e-3) == key);
  geom::StitchBoundary renamed = boundary;
  renamed.pieces = {"a", "b", "c"};  // names only word the messages
  CHECK(stdlib::cut_key(target, renamed, 1e-3) == key);
  CHECK_FALSE(stdlib::cut_key(lang::Fingerprint{10, 21}, boundary, 1e-3) == key);  // another mesh
  CHECK_FALSE(stdlib::cut_key(target, boundary, 2e-3) == key);                     // another snap
  geom::StitchBoundary negative = boundary;
  negative.loops[0][1].position[0] = -0.0;  // == 0.0, but not the same bits
  CHECK_FALSE(stdlib::cut_key(target, negative, 1e-3) == key);
  geom::StitchBoundary moved = boundary;
  moved.loops[0][2].where.barycentric[0] = std::nextafter(0.2, 1.0);
  CHECK_FALSE(stdlib::cut_key(target, moved, 1e-3) == key);
  geom::StitchBoundary other_piece = boundary;
  other_piece.loops[0][2].piece = 3;
  CHECK_FALSE(stdlib::cut_key(target, other_piece, 1e-3) == key);

  geom::FaceReplacement edit;
  edit.removed = {geom::FaceHandle(3)};
  edit.new_points = {geom::Vec3(0, 0, 0)};
  edit.new_triangles = {{0, 1, 10}};
  const auto layout = stdlib::layout_key(target, edit);
  geom::FaceReplacement moved_point = edit;
  moved_point.new_points[0] = geom::Vec3(5, 5, 5);  // positions do not change a layout
  CHECK(stdlib::layout_key(target, moved_point) == layout);
  geom::FaceReplacement more_points = edit;
  more_points.new_points.push_back(geom::Vec3(1, 1, 1));
  CHECK_FALSE(stdlib::layout_key(target, more_points) == layout);
  geom::FaceReplacement other_triangle = edit;
  other_triangle.new_triangles[0] = {1, 0, 10};
  CHECK_FALSE(stdlib::layout_key(target, other_triangle) == layout);
  geom::FaceReplacement other_face = edit;
  other_face.removed = {geom::FaceHandle(4)};
  CHECK_FALSE(stdlib::layout_key(target, other_face) == layout);
  CHECK_FALSE(stdlib::layout_key(lang::Fingerprint{10, 21}, edit) == layout);
  CHECK_FALSE(stdlib::layout_key(target, edit) == key);
}

TEST_CASE("stdlib: ribs cut twice in a fn are the same ribs (issue 12)") {
  // Before the call memo, each cut(...) made its own ribs, and resample refused a trajectory
  // "marched on other ribs".
  Session s(
      R"(part  = blend_box(size = (4, 2, 2), blend = 0.3, faces = 4000, sampling = "random", seed = 7)
spine = backbone(part, through = [(-1.5, 0.95, 0.95), (1.5, 0.95, 0.95)])
fn ribs_of(mesh, curve) = cut(mesh, curve, count = 12, reach = 0.8)
fn grid_of(mesh, curve) = resample(ribs_of(mesh, curve),
                                   trajectory(ribs_of(mesh, curve), offset(-0.4)),
                                   trajectory(cut(mesh, curve, count = 12, reach = 0.8), offset(0.4)),
                                   samples = 7)
grid  = grid_of(part, spine)
again = resample(cut(part, spine, reach = 0.8, count = 12),
                 trajectory(cut(part, spine, count = 12, reach = 0.8), offset(-0.4)),
                 trajectory(ribs_of(part, spine), offset(0.4)), samples = 7)
other = cut(part, spine, count = 13, reach = 0.8)
report noise(stitch(part, grid), grid)
)");
  REQUIRE(s.interpreter.run(s.host, s.diagnostics));
  INFO(s.diagnostics.format());
  CHECK_FALSE(s.diagnostics.has_errors());
  const auto grid = s.object<stdlib::GridObject>("grid");
  CHECK(s.object<stdlib::GridObject>("again") == grid);
  CHECK(grid->grid().rib_count == 12);
  CHECK(s.object<stdlib::RibsObject>("ribs_of(part, spine)") == grid->ribs());
  CHECK(s.object<stdlib::RibsObject>("other") != grid->ribs());
}

namespace {

// A mesh's points and faces, to compare a mesh with itself later or with another.
struct MeshContents {
  std::vector<geom::Vec3> points;
  std::vector<std::array<geom::VertexHandle, 3>> faces;  // corners
  bool operator==(const MeshContents&) const = default;
};

MeshContents contents(const geom::Mesh& mesh) {
  MeshContents c;
  for (const geom::VertexHandle v : mesh.vertices()) c.points.push_back(mesh.point(v));
  for (const geom::FaceHandle f : mesh.faces()) c.faces.push_back(geom::face_corners(mesh, f));
  return c;
}

// The stitched result of a fresh interpreter at this radius (built by build_stitch, no spare).
MeshContents fresh_result(const std::string& radius) {
  Session fresh;
  REQUIRE(fresh.interpreter.set_param("radius=" + radius, fresh.diagnostics));
  REQUIRE(fresh.interpreter.check(fresh.diagnostics));
  const auto direct = fresh.object<stdlib::MeshObject>("result");
  CHECK_FALSE(direct->recycled());
  return contents(direct->mesh());
}

}  // namespace

namespace {
// A host whose save needs the whole mesh, as the file host's does: it builds it during the run.
struct BuildingHost : lang::NullEffectHost {
  std::vector<std::shared_ptr<const stdlib::MeshObject>> saved;
  void save(const lang::Value& value, const std::string&, const lang::EffectContext&) override {
    auto mesh = value.as<stdlib::MeshObject>();
    REQUIRE(mesh != nullptr);
    mesh->mesh();
    saved.push_back(std::move(mesh));
  }
};
}  // namespace

TEST_CASE("stdlib: a radius change reuses a dead variant's mesh, the same mesh a build makes") {
  Session s(std::string(script).append("save result to \"result.obj\"\n").c_str());
  BuildingHost host;
  const auto run = [&](const std::string& radius) {
    REQUIRE(s.interpreter.set_param("radius=" + radius, s.diagnostics));
    REQUIRE(s.interpreter.check(s.diagnostics));
    REQUIRE(s.interpreter.run(host, s.diagnostics));
    REQUIRE(host.saved.size() == 1);
    auto result = std::move(host.saved.back());
    host.saved.clear();
    return result;
  };
  const auto part = s.object<stdlib::MeshObject>("part");
  // A run lets go of the last variant's values once the effects' values are evaluated, before
  // the effects run: the save builds the new mesh from the last variant's, which died then.
  CHECK_FALSE(run("0.25")->recycled());
  CHECK_FALSE(part->has_spare());  // the run's result holds it (the cache, as a binding)
  for (const std::string radius : {"0.3", "0.2", "0.35", "0.25"}) {
    const auto result = run(radius);
    CHECK(result->recycled());
    CHECK_FALSE(part->has_spare());  // one mesh at a time
    CHECK(contents(result->mesh()) == fresh_result(radius));
  }
  // A run whose values fail keeps the last state: no variant dies, nothing is reused.
  REQUIRE(s.interpreter.set_param("radius=-1", s.diagnostics));
  REQUIRE(s.interpreter.check(s.diagnostics));
  CHECK_FALSE(s.interpreter.run(host, s.diagnostics));
  CHECK(host.saved.empty());
  CHECK_FALSE(part->has_spare());
}

TEST_CASE("stdlib: a mesh still referenced elsewhere is never reused, whatever happens next") {
  Session s;
  const auto run = [&](const std::string& radius) {
    REQUIRE(s.interpreter.set_param("radius=" + radius, s.diagnostics));
    REQUIRE(s.interpreter.check(s.diagnostics));
    REQUIRE(s.interpreter.run(s.host, s.diagnostics));
    const auto result = s.object<stdlib::MeshObject>("result");
    result->mesh();
    return result;
  };
  // As a REPL's history keeps a value: the first variant is held while four others replace it in
  // the bindings, and so is a second binding of the same mesh (`alias = result`, one value).
  auto held = run("0.25");
  const MeshContents before = contents(held->mesh());
  const geom::Mesh* held_mesh = &held->mesh();
  std::vector<std::shared_ptr<const stdlib::MeshObject>> later;
  for (const std::string radius : {"0.3", "0.2", "0.35", "0.4"}) {
    later.push_back(run(radius));
    CHECK(&later.back()->mesh() != held_mesh);
    CHECK(contents(held->mesh()) == before);
  }
  // Each later variant was held here too (nothing died): none was reused.
  for (const auto& variant : later) CHECK_FALSE(variant->recycled());
  CHECK(contents(held->mesh()) == fresh_result("0.25"));
  // Let go of them: the next variants reuse them, and the values still held do not change.
  const MeshContents last = contents(later.back()->mesh());
  const auto kept = later.back();
  later.clear();
  held.reset();
  // The first takes the spare (radius 0.25's, the last value let go; the run let go of radius
  // 0.4's value, which `kept` still holds), the next ones the variant before them.
  for (const std::string radius : {"0.3", "0.2", "0.25"}) {
    const auto result = run(radius);
    CHECK(result->recycled());
    CHECK(&result->mesh() != &kept->mesh());
    CHECK(contents(result->mesh()) == fresh_result(radius));
    CHECK(contents(kept->mesh()) == last);
  }
}

TEST_CASE("stdlib: a spare of another shape is dropped, and the stitch is built afresh") {
  auto base = small_blend_box();
  const double c = 0.7 + 0.3 / std::sqrt(2.0);
  const auto grid_of = [&](double half_width) {
    geom::CutOptions cut_options;
    cut_options.stations = geom::StationSpec::by_count(20);
    cut_options.reach = 0.8;
    geom::Ribs ribs = geom::cut(
        base->mesh(), geom::make_backbone({geom::Vec3(-1.5, c, c), geom::Vec3(1.5, c, c)}, {}),
        cut_options);
    const std::vector<double> a(ribs.ribs.size(), -half_width), b(ribs.ribs.size(), half_width);
    geom::Grid grid = geom::make_grid(base->mesh(), ribs, a, b, {9});
    auto ribs_object =
        std::make_shared<const stdlib::RibsObject>(base, std::move(ribs), cut_options.stations);
    return std::make_shared<const stdlib::GridObject>(ribs_object, std::move(grid),
                                                      stdlib::GridOrigin::resample);
  };
  const auto stitched = [&](const std::shared_ptr<const stdlib::GridObject>& grid) {
    auto plan =
        std::make_shared<const geom::StitchPlan>(geom::plan_stitch(base->mesh(), grid->grid()));
    return std::make_shared<const stdlib::MeshObject>(base, std::move(plan), grid);
  };
  const auto narrow = grid_of(0.4), wide = grid_of(0.5);
  auto first = stitched(narrow);
  first->mesh();
  CHECK_FALSE(base->has_spare());
  first.reset();
  CHECK(base->has_spare());
  // Another boundary: another cut, so the spare does not fit; it is dropped.
  const auto other = stitched(wide);
  const auto built =
      geom::build_stitch(base->mesh(), geom::plan_stitch(base->mesh(), wide->grid()));
  CHECK(contents(other->mesh()) == contents(*built));
  CHECK_FALSE(other->recycled());
  CHECK_FALSE(base->has_spare());
  // A value that is never built leaves nothing.
  auto unbuilt = stitched(narrow);
  unbuilt.reset();
  CHECK_FALSE(base->has_spare());
}
