#pragma once
// What the method's tests share: the samplings and seeds of the property tests, ribs cut along
// a backbone, the meshes of mesh_fixtures.h, the crease's measures, the message of a
// geometry error and the parameter an argument error names.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "geom/mesh/errors.h"
#include "geom/mesh/mesh.h"
#include "geom/method/backbone.h"
#include "geom/method/ribs.h"
#include "geom/shapes/shapes.h"
#include "tests/mesh_fixtures.h"

namespace fishbone::test {

inline constexpr std::array<geom::Sampling, 3> samplings{
    geom::Sampling::aligned, geom::Sampling::random, geom::Sampling::decimated};
inline constexpr std::array<std::uint64_t, 3> seeds{1, 2, 12345};

// `count` ribs of the given reach along the backbone (or the interpolating backbone through
// the points).
inline geom::Ribs cut_along(const geom::Mesh& mesh, const geom::Backbone& backbone,
                            std::size_t count, double reach) {
  geom::CutOptions options;
  options.stations = geom::StationSpec::by_count(count);
  options.reach = reach;
  return geom::cut(mesh, backbone, options);
}
inline geom::Ribs cut_along(const geom::Mesh& mesh, const std::vector<geom::Vec3>& through,
                            std::size_t count, double reach) {
  return cut_along(mesh, geom::make_backbone(through, {}), count, reach);
}

// Ribs across a cylinder of radius 1 round the z axis, planes z = const between -1.5 and 1.5.
inline geom::Ribs cylinder_ribs(const geom::Mesh& mesh, std::size_t count) {
  return cut_along(mesh, {geom::Vec3(1, 0, -1.5), geom::Vec3(1, 0, 1.5)}, count, 4);
}

// A backbone a bit off a crease's line (the x axis), neither parallel to it nor on the surface.
inline const std::vector<geom::Vec3> off_crease{
    {-0.9, 0.05, 0.02}, {0, -0.03, 0.01}, {0.9, 0.04, -0.03}};

inline double distance_to_x_axis(const geom::Vec3& p) {
  return std::hypot(p[1], p[2]);
}

// The largest distance from the crease line of the vertices of triangles that straddle it
// (corners on both sides of y = 0): the width of the staircase an aliased crease leaves.
inline double staircase_width(const geom::Mesh& mesh) {
  double width = 0;
  for (const geom::FaceHandle face : mesh.faces()) {
    bool below = false, above = false;
    for (const geom::VertexHandle v : mesh.fv_range(face)) {
      below = below || mesh.point(v)[1] < 0;
      above = above || mesh.point(v)[1] > 0;
    }
    if (below && above)
      for (const geom::VertexHandle v : mesh.fv_range(face))
        width = std::max(width, distance_to_x_axis(mesh.point(v)));
  }
  return width;
}

// The message of the GeometryError the call throws, or "(no error)".
inline std::string geometry_error_of(const auto& call) {
  try {
    call();
  } catch (const geom::GeometryError& error) {
    return error.what();
  }
  return "(no error)";
}

// The parameter the ArgumentError of the call names, or "(no error)".
inline std::string bad_parameter_of(const auto& call) {
  try {
    call();
  } catch (const geom::ArgumentError& error) {
    return error.parameter();
  }
  return "(no error)";
}

}  // namespace fishbone::test
