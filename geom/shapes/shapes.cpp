// Shared pieces of the shape generators: sampling names, parameter checks, grid counts for a
// face budget, and the mesh assembly helpers of geom/shapes/shape_detail.h.

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "geom/mesh/errors.h"
#include "geom/shapes/shape_detail.h"
#include "geom/shapes/shapes.h"

namespace fishbone::geom {

Sampling parse_sampling(std::string_view name) {
  if (name == "aligned") return Sampling::aligned;
  if (name == "random") return Sampling::random;
  if (name == "decimated") return Sampling::decimated;
  throw ArgumentError(
      "sampling",
      fmt::format("unknown sampling '{}': expected aligned, random or decimated", name));
}

std::string_view sampling_name(Sampling sampling) {
  switch (sampling) {
    case Sampling::aligned:
      return "aligned";
    case Sampling::random:
      return "random";
    case Sampling::decimated:
      return "decimated";
  }
  return "aligned";
}

namespace detail {

void require_positive(std::string_view shape, std::string_view name, double value) {
  if (!(std::isfinite(value) && value > 0)) {
    throw ArgumentError(std::string(name.substr(0, name.find('['))),
                        fmt::format("{}: {} must be > 0 (got {})", shape, name, value));
  }
}

void require_budget(std::string_view shape, const ShapeOptions& options) {
  if (options.faces < min_face_budget || options.faces > max_face_budget) {
    throw ArgumentError("faces", fmt::format("{}: face budget must be in [{}, {}] (got {})", shape,
                                             min_face_budget, max_face_budget, options.faces));
  }
}

double along_stretch(Sampling sampling) {
  return sampling == Sampling::decimated ? decimated_stretch : 1.0;
}

double jitter(RandomEngine& engine) {
  return uniform(engine, -random_jitter, random_jitter);
}

double shifted_index(int index, double phase) {
  return index + phase - 0.5;
}

namespace {

// The valid count of the given parity nearest to `wanted`, at least `minimum`.
long nearest_count(double wanted, long minimum, Parity parity) {
  auto fits = [parity](long value) {
    if (parity == Parity::even) return value % 2 == 0;
    if (parity == Parity::odd) return value % 2 == 1;
    return true;
  };
  while (!fits(minimum)) ++minimum;
  long value = std::lround(std::max(wanted, 0.0));
  if (!fits(value))
    value =
        (std::abs(wanted - (value - 1)) <= std::abs(wanted - (value + 1))) ? value - 1 : value + 1;
  return std::max(value, minimum);
}

struct CandidateRange {
  long low;
  long high;
};

// Counts within [ideal / 1.25, ideal * 1.25] and at most 2000 away from the ideal.
CandidateRange candidates_near(double ideal, long minimum) {
  const double low = std::max(ideal / 1.25, ideal - 2000.0);
  const double high = std::min(ideal * 1.25, ideal + 2000.0);
  const long first = std::max(minimum, static_cast<long>(std::floor(low)));
  return {first, std::max(first, static_cast<long>(std::ceil(high))) + 1};
}

}  // namespace

GridCounts choose_grid(double cells, double ideal_first, double ideal_second, long min_first,
                       long min_second, Parity second_parity) {
  const double ideal_aspect = ideal_first / ideal_second;
  GridCounts best;
  bool best_in_tolerance = false;
  double best_score = std::numeric_limits<double>::infinity();
  auto consider = [&](long first, long second) {
    const double error =
        std::abs(static_cast<double>(first) * static_cast<double>(second) - cells) / cells;
    const double aspect =
        std::abs(std::log(static_cast<double>(first) / static_cast<double>(second) / ideal_aspect));
    const bool in_tolerance = error <= 0.02;
    const double score = in_tolerance ? aspect : error;
    if ((in_tolerance && !best_in_tolerance) ||
        (in_tolerance == best_in_tolerance && score < best_score)) {
      best = {first, second};
      best_in_tolerance = in_tolerance;
      best_score = score;
    }
  };
  const CandidateRange firsts = candidates_near(ideal_first, min_first);
  for (long first = firsts.low; first <= firsts.high; ++first) {
    consider(first, nearest_count(cells / static_cast<double>(first), min_second, second_parity));
  }
  const CandidateRange seconds = candidates_near(ideal_second, min_second);
  for (long second = seconds.low; second <= seconds.high; ++second) {
    const long valid = nearest_count(static_cast<double>(second), min_second, second_parity);
    if (valid != second) continue;
    consider(std::max(min_first, std::lround(cells / static_cast<double>(second))), second);
  }
  return best;
}

double fit_spacing(std::size_t budget, double initial,
                   const std::function<std::size_t(double)>& count_faces) {
  double fine = initial;    // count_faces(fine) >= budget once bracketed
  double coarse = initial;  // count_faces(coarse) <= budget once bracketed
  for (int step = 0; step < 64 && count_faces(fine) < budget; ++step) fine /= 2;
  for (int step = 0; step < 64 && count_faces(coarse) > budget; ++step) coarse *= 2;
  for (int step = 0; step < 60; ++step) {
    const double middle = std::sqrt(fine * coarse);
    (count_faces(middle) >= budget ? fine : coarse) = middle;
  }
  auto miss = [&](double spacing) {
    const double faces = static_cast<double>(count_faces(spacing));
    return std::abs(faces - static_cast<double>(budget));
  };
  return miss(fine) <= miss(coarse) ? fine : coarse;
}

BlendFit fit_blend(std::size_t budget, int min_segments, double ideal_segments, double arc_length,
                   double stretch, const std::function<std::size_t(int, double)>& count_faces) {
  const double target = static_cast<double>(budget);
  const int first = std::max(min_segments, static_cast<int>(std::floor(ideal_segments / 3)));
  const double last = std::max(static_cast<double>(first), 3 * ideal_segments + 2);
  BlendFit best{first, stretch * arc_length / first};
  bool best_in_tolerance = false;
  double best_score = std::numeric_limits<double>::infinity();
  for (int segments = first; segments <= last; ++segments) {
    const double coarsest =
        static_cast<double>(count_faces(segments, std::numeric_limits<double>::max()));
    if (segments > first && coarsest > 1.1 * target) break;
    const double ideal = stretch * arc_length / segments;
    const double spacing =
        fit_spacing(budget, ideal, [&](double h) { return count_faces(segments, h); });
    const double error =
        std::abs(static_cast<double>(count_faces(segments, spacing)) - target) / target;
    const bool in_tolerance = error <= 0.10;
    const double score = in_tolerance ? std::abs(std::log(spacing / ideal)) + 10 * error : error;
    if ((in_tolerance && !best_in_tolerance) ||
        (in_tolerance == best_in_tolerance && score < best_score)) {
      best = {segments, spacing};
      best_in_tolerance = in_tolerance;
      best_score = score;
    }
  }
  return best;
}

void add_triangle(Mesh& mesh, VertexHandle a, VertexHandle b, VertexHandle c, bool flip) {
  const FaceHandle face = flip ? mesh.add_face(a, c, b) : mesh.add_face(a, b, c);
  if (!face.is_valid()) {
    throw GeometryError(fmt::format("shape generator: OpenMesh refused triangle ({}, {}, {})",
                                    a.idx(), b.idx(), c.idx()));
  }
}

void add_quad(Mesh& mesh, VertexHandle p00, VertexHandle p10, VertexHandle p11, VertexHandle p01,
              bool other_diagonal, bool flip) {
  if (other_diagonal) {
    add_triangle(mesh, p00, p10, p01, flip);
    add_triangle(mesh, p10, p11, p01, flip);
  } else {
    add_triangle(mesh, p00, p10, p11, flip);
    add_triangle(mesh, p00, p11, p01, flip);
  }
}

namespace {

double doubled_area(const Point2& a, const Point2& b, const Point2& c) {
  return (b.u - a.u) * (c.v - a.v) - (b.v - a.v) * (c.u - a.u);
}

// The split's triangles as corner indices: along p00-p11 (`other` false) or p10-p01.
std::array<std::array<std::size_t, 3>, 2> split(bool other) {
  if (other) return {{{0, 1, 3}, {1, 2, 3}}};
  return {{{0, 1, 2}, {0, 2, 3}}};
}

bool split_is_positive(const std::array<Point2, 4>& domain, bool other) {
  for (const auto& triangle : split(other)) {
    if (!(doubled_area(domain[triangle[0]], domain[triangle[1]], domain[triangle[2]]) > 0)) {
      return false;
    }
  }
  return true;
}

// The smallest cosine between a split triangle's oriented unit normal and the exact normal at
// one of its corners (1 without normals).
double split_agreement(const Mesh& mesh, const std::array<VertexHandle, 4>& corners, bool other,
                       bool flip, const std::optional<std::array<Vec3, 4>>& normals) {
  if (!normals) return 1;
  double smallest = 1;
  for (const auto& triangle : split(other)) {
    const Vec3& a = mesh.point(corners[triangle[0]]);
    Vec3 normal =
        OpenMesh::cross(mesh.point(corners[triangle[1]]) - a, mesh.point(corners[triangle[2]]) - a);
    const double length = normal.norm();
    if (!(length > 0)) return -1;
    normal *= (flip ? -1.0 : 1.0) / length;
    for (std::size_t corner : triangle) {
      smallest = std::min(smallest, OpenMesh::dot(normal, (*normals)[corner]));
    }
  }
  return smallest;
}

}  // namespace

void add_jittered_quad(Mesh& mesh, const std::array<VertexHandle, 4>& corners,
                       const std::array<Point2, 4>& domain, bool other_diagonal, bool flip,
                       const std::optional<std::array<Vec3, 4>>& normals) {
  const std::array<bool, 2> choices{other_diagonal, !other_diagonal};
  constexpr double invalid = -std::numeric_limits<double>::infinity();
  std::array<double, 2> agreement{invalid, invalid};
  for (std::size_t c = 0; c < 2; ++c) {
    if (split_is_positive(domain, choices[c])) {
      agreement[c] = split_agreement(mesh, corners, choices[c], flip, normals);
    }
  }
  if (agreement[0] == invalid && agreement[1] == invalid) {
    throw GeometryError("shape generator: a jittered cell folded over (no valid split)");
  }
  // The preferred split if it agrees with the surface; else the other if it does; else (a
  // very coarse grid on a curved patch) the split that disagrees least.
  const bool keep = agreement[0] > 0 || !(agreement[1] > agreement[0]);
  add_quad(mesh, corners[0], corners[1], corners[2], corners[3], choices[keep ? 0 : 1], flip);
}

void zip_open(Mesh& mesh, const Row& lower, const Row& upper, bool flip) {
  std::size_t i = 0;
  std::size_t j = 0;
  while (i + 1 < lower.size() || j + 1 < upper.size()) {
    const bool can_lower = i + 1 < lower.size();
    const bool can_upper = j + 1 < upper.size();
    const bool advance_lower =
        can_lower && (!can_upper || lower[i + 1].parameter <= upper[j + 1].parameter);
    if (advance_lower) {
      add_triangle(mesh, lower[i].vertex, lower[i + 1].vertex, upper[j].vertex, flip);
      ++i;
    } else {
      add_triangle(mesh, lower[i].vertex, upper[j + 1].vertex, upper[j].vertex, flip);
      ++j;
    }
  }
}

namespace {

// `ring` as an open row starting near `start` (within half a period) and closed by repeating
// its first point one period later, with parameters unwrapped to increase.
Row unrolled_ring(const Row& ring, double start, double period) {
  std::size_t first = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t index = 0; index < ring.size(); ++index) {
    const double offset = std::remainder(ring[index].parameter - start, period);
    if (std::abs(offset) < nearest) {
      nearest = std::abs(offset);
      first = index;
    }
  }
  Row row;
  row.reserve(ring.size() + 1);
  double previous = start + std::remainder(ring[first].parameter - start, period);
  row.push_back({ring[first].vertex, previous});
  for (std::size_t step = 1; step <= ring.size(); ++step) {
    const RowPoint& point = ring[(first + step) % ring.size()];
    double parameter = previous + std::remainder(point.parameter - previous, period);
    if (parameter <= previous) parameter += period;
    row.push_back({point.vertex, parameter});
    previous = parameter;
  }
  return row;
}

}  // namespace

void zip_closed(Mesh& mesh, const Row& lower, const Row& upper, double period, bool flip) {
  const Row lower_row = unrolled_ring(lower, lower.front().parameter, period);
  const Row upper_row = unrolled_ring(upper, lower.front().parameter, period);
  zip_open(mesh, lower_row, upper_row, flip);
}

void fan(Mesh& mesh, VertexHandle centre, const Row& ring, bool flip) {
  for (std::size_t index = 0; index < ring.size(); ++index) {
    const RowPoint& next = ring[(index + 1) % ring.size()];
    add_triangle(mesh, centre, next.vertex, ring[index].vertex, flip);
  }
}

}  // namespace detail
}  // namespace fishbone::geom
