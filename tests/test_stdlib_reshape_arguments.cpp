// reshape's tangent fit and tangent length as named arguments (geom/profile/reshape.h,
// ReshapeOptions): the defaults are the parabola over the whole outer part; on flat outer parts
// the two fits agree, on curved ones (inside the box's blend) they differ; bad values are errors
// at the argument. sharp()'s sides (straight by default; curved ones follow the rib's curvature).

#include <catch2/catch.hpp>

#include <cmath>
#include <memory>
#include <string>

#include "lang/diagnostics.h"
#include "lang/interpreter.h"
#include "lang/modules.h"
#include "stdlib/objects.h"
#include "stdlib/stdlib.h"
#include "tests/stdlib_session.h"

using namespace fishbone;

namespace {

// Outer parts from offset 0.5 to 0.375 lie on the box's flat faces (the blend of radius 0.3 is
// 0.47 long across); from 0.5 to 0.15 they reach into the blend.
const char* const script = R"(use "profiles"
part   = blend_box(size = (4, 2, 2), blend = 0.3, faces = 20000, sampling = "random", seed = 7)
spine  = backbone(part, through = [(-1.5, 0.95, 0.95), (0, 0.96, 0.95), (1.5, 0.95, 0.95)])
ribs   = cut(part, spine, count = 20, reach = 0.8)
crest  = trajectory(ribs, crest())
grid   = resample(ribs, trajectory(ribs, offset(-0.5, from = crest)), trajectory(ribs, offset(0.5, from = crest)), samples = 15)
flat   = [trajectory(ribs, offset(-0.375, from = crest)), trajectory(ribs, offset(0.375, from = crest))]
curved = [trajectory(ribs, offset(-0.15, from = crest)), trajectory(ribs, offset(0.15, from = crest))]
fn edit(inner, fit = "parabola", length = 0) = reshape(grid, inner[0], inner[1], fillet(0.2), tangent_fit = fit, tangent_length = length)
)";

struct Session : fishbone::test::StdlibSession {
  Session() : StdlibSession("reshape.fish", script) {}
};

// The largest distance between the samples of two grids of the same shape.
double largest_difference(const geom::Grid& a, const geom::Grid& b) {
  REQUIRE(a.samples.size() == b.samples.size());
  double largest = 0;
  for (std::size_t k = 0; k < a.samples.size(); ++k)
    largest = std::max(largest, (a.samples[k].position - b.samples[k].position).norm());
  return largest;
}

}  // namespace

TEST_CASE("stdlib: reshape's tangent fit defaults to the parabola over the whole outer part") {
  Session session;
  const auto plain =
      session.object<stdlib::GridObject>("reshape(grid, curved[0], curved[1], fillet(0.2))");
  const auto spelled = session.object<stdlib::GridObject>("edit(curved, \"parabola\", 0)");
  CHECK(largest_difference(plain->grid(), spelled->grid()) == 0.0);
}

TEST_CASE(
    "stdlib: reshape's two tangent fits agree on flat outer parts and differ on curved ones") {
  Session session;
  const double flat =
      largest_difference(session.object<stdlib::GridObject>("edit(flat, \"parabola\")")->grid(),
                         session.object<stdlib::GridObject>("edit(flat, \"line\")")->grid());
  const double curved =
      largest_difference(session.object<stdlib::GridObject>("edit(curved, \"parabola\")")->grid(),
                         session.object<stdlib::GridObject>("edit(curved, \"line\")")->grid());
  const double shorter = largest_difference(
      session.object<stdlib::GridObject>("edit(curved, \"line\")")->grid(),
      session.object<stdlib::GridObject>("edit(curved, \"line\", 0.05)")->grid());
  INFO("flat " << flat << ", curved " << curved << ", shorter " << shorter);
  CHECK(flat < 1e-3);
  CHECK(curved > 10 * flat);
  CHECK(curved > 1e-3);
  CHECK(shorter > 1e-3);  // the line over the last 0.05 is nearer the tangent than the chord
}

TEST_CASE("stdlib: reshape rejects an unknown tangent fit and a negative tangent length") {
  Session session;
  CHECK(session.error("edit(flat, \"spline\")")
            .find("tangent_fit must be \"parabola\", \"line\" or \"automatic\", not \"spline\"") !=
        std::string::npos);
  CHECK(session.error("edit(flat, \"line\", -1)").find("tangent_length must be >= 0") !=
        std::string::npos);
}

TEST_CASE("stdlib: sharp()'s sides: straight by default, curved ones follow the blend") {
  Session session;
  const auto plain =
      session.object<stdlib::GridObject>("reshape(grid, curved[0], curved[1], sharp())");
  const auto straight = session.object<stdlib::GridObject>(
      "reshape(grid, curved[0], curved[1], sharp(sides = \"straight\"))");
  CHECK(largest_difference(plain->grid(), straight->grid()) == 0.0);
  // The outer parts from 0.15 to 0.5 lie in the blend: curved sides bend the profile away from
  // the tangent lines; on the flat outer parts the sides stay (nearly) the tangent lines.
  const auto bent = session.object<stdlib::GridObject>(
      "reshape(grid, curved[0], curved[1], sharp(sides = \"curved\"))");
  const auto flat_plain =
      session.object<stdlib::GridObject>("reshape(grid, flat[0], flat[1], sharp())");
  const auto flat_curved = session.object<stdlib::GridObject>(
      "reshape(grid, flat[0], flat[1], sharp(sides = \"curved a\"))");
  const double curved_change = largest_difference(plain->grid(), bent->grid());
  const double flat_change = largest_difference(flat_plain->grid(), flat_curved->grid());
  INFO("curved " << curved_change << ", flat " << flat_change);
  CHECK(curved_change > 1e-2);
  CHECK(flat_change < 1e-2 * curved_change);
}

TEST_CASE("stdlib: profile sides: an unknown name and a structure other than sharp()'s") {
  Session session;
  CHECK(session.error("sharp(sides = \"wavy\")")
            .find("sides must be \"straight\", \"curved\", \"curved a\" or \"curved b\", not "
                  "\"wavy\"") != std::string::npos);
  CHECK(session.error("profile([line(), arc(0.1), line()], sides = \"curved\")")
            .find("curved sides are for sharp()'s structure only") != std::string::npos);
}

TEST_CASE("stdlib: stitch(edited_only = true) stitches the reshaped columns only") {
  // Columns 0 and 1 of the 15 lie outside trajectory a (0.5 -> 0.375 of the half-width 0.5 is
  // 1.75 of the 14 intervals, rounded to 2): stitched whole, column 1's samples are vertices of
  // the result; with edited_only the mesh keeps its own faces there.
  Session session;
  const auto edited = session.object<stdlib::GridObject>("edit(flat)");
  const auto whole = session.object<stdlib::MeshObject>("stitch(part, edit(flat))");
  const auto part =
      session.object<stdlib::MeshObject>("stitch(part, edit(flat), edited_only = true)");
  const auto has_vertex = [](const geom::Mesh& mesh, const geom::Vec3& p) {
    for (const geom::VertexHandle v : mesh.vertices())
      if (mesh.point(v) == p) return true;
    return false;
  };
  const geom::Grid& g = edited->grid();
  for (const std::size_t i : {std::size_t{5}, std::size_t{10}}) {
    CHECK(has_vertex(whole->mesh(), g.at(i, 1).position));
    CHECK_FALSE(has_vertex(part->mesh(), g.at(i, 1).position));
    CHECK(has_vertex(part->mesh(), g.at(i, 2).position));  // trajectory a, the seam
    CHECK(has_vertex(part->mesh(), g.at(i, 7).position));  // the edited middle
  }
}

TEST_CASE("stdlib: stitch(edited_only = true) of a grid reshape did not make is an error") {
  Session session;
  const std::string message = session.error("stitch(part, grid, edited_only = true)");
  CHECK(message.find("edited_only = true stitches the columns a reshape edited, but this grid "
                     "comes from resample") != std::string::npos);
}
