#include "geom/stitch/stitch.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "geom/mesh/errors.h"
#include "geom/mesh/number_format.h"
#include "geom/method/rib_range.h"
#include "geom/stitch/mesh_cut.h"
#include "geom/stitch/mesh_edit.h"
#include "geom/stitch/stitch_seam.h"
#include "geom/stitch/surface_path.h"

namespace fishbone::geom {

namespace {

// A boundary sample with its column as walked: on a ring grid, column m - 1 stands for column 0
// where the loop steps across the seam, so u is continuous along the step.
struct Sample {
  std::size_t i = 0, j = 0;
};

struct Step {
  Sample from, to;
};

// The boundary loops as steps between consecutive samples.
std::vector<std::vector<Step>> boundary_steps(const Grid& grid) {
  const std::size_t m = grid.sample_count;
  std::vector<std::vector<Step>> loops;
  for (const auto& loop : patch_boundary(grid)) {
    std::vector<Step> steps;
    for (std::size_t k = 0; k < loop.size(); ++k) {
      const std::size_t a = loop[k], b = loop[(k + 1) % loop.size()];
      Sample from{a / m, a % m}, to{b / m, b % m};
      if (grid.ring && from.i == to.i && (from.j > to.j ? from.j - to.j : to.j - from.j) > 1)
        (from.j == 0 ? from.j : to.j) = m - 1;
      steps.push_back(Step{from, to});
    }
    loops.push_back(std::move(steps));
  }
  return loops;
}

std::string describe(const Grid& grid, const Step& step) {
  const std::size_t m = grid.sample_count;
  if (step.from.i == step.to.i) {
    const char* which = step.from.i == 0 ? "the first rib" : "the last rib";
    const std::size_t lo = std::min(step.from.j, step.to.j) % (grid.ring ? m - 1 : m);
    const std::size_t hi = std::max(step.from.j, step.to.j) % (grid.ring ? m - 1 : m);
    return fmt::format("{} (rib {}) between samples {} and {}", which, step.from.i, lo, hi);
  }
  const char* which = step.from.j == 0 ? "trajectory a" : "trajectory b";
  return fmt::format("{} between ribs {} and {}", which, std::min(step.from.i, step.to.i),
                     std::max(step.from.i, step.to.i));
}

std::string describe(const Grid& grid, const Sample& sample) {
  const std::size_t n = grid.rib_count, m = grid.sample_count;
  if (!grid.loop && (sample.i == 0 || sample.i == n - 1))
    return fmt::format("rib {}, sample {}", sample.i, grid.ring ? sample.j % (m - 1) : sample.j);
  return fmt::format("rib {}, trajectory {}", sample.i, sample.j == 0 ? "a" : "b");
}

// ---------------------------------------------------------------------------------------------
// Boundary samples and end ribs on the target

struct TargetSample {
  SurfacePoint where;
  double u = 0;  // end-rib samples: u on the target's end rib (unwrapped along the loop)
};

struct TargetFrame {
  MeshIdentity identity;  // the target's
  bool same = true;
  Rib first, last;  // end ribs on the target
  double farthest = 0;
  // Target point of each sample, by (i, j) (non-canonical j) where it is a boundary sample.
  std::map<std::pair<std::size_t, std::size_t>, TargetSample> samples;
  const Rib& end_rib(std::size_t i) const { return i == 0 ? first : last; }
};

double default_max_distance(const Grid& grid, const std::vector<std::vector<Step>>& loops) {
  double sum = 0;
  std::size_t count = 0;
  for (const auto& loop : loops)
    for (const Step& step : loop) {
      sum += (grid.at(step.to.i, step.to.j).position - grid.at(step.from.i, step.from.j).position)
                 .norm();
      ++count;
    }
  return count > 0 ? 0.5 * sum / static_cast<double>(count) : 0.0;
}

// Barycentric coordinates of p (in the face's plane) in face f, clamped into the triangle.
Vec3 barycentric_of(const Mesh& mesh, FaceHandle f, const Vec3& p) {
  const auto c = face_corners(mesh, f);
  const Vec3 a = mesh.point(c[0]), b = mesh.point(c[1]), d = mesh.point(c[2]);
  const Vec3 e1 = b - a, e2 = d - a, q = p - a;
  const double m11 = OpenMesh::dot(e1, e1), m12 = OpenMesh::dot(e1, e2),
               m22 = OpenMesh::dot(e2, e2);
  const double r1 = OpenMesh::dot(q, e1), r2 = OpenMesh::dot(q, e2);
  const double det = m11 * m22 - m12 * m12;
  double w1 = det != 0 ? (r1 * m22 - r2 * m12) / det : 1.0 / 3;
  double w2 = det != 0 ? (r2 * m11 - r1 * m12) / det : 1.0 / 3;
  w1 = std::max(w1, 0.0);
  w2 = std::max(w2, 0.0);
  double w0 = std::max(1.0 - w1 - w2, 0.0);
  const double sum = w0 + w1 + w2;
  return Vec3(w0 / sum, w1 / sum, w2 / sum);
}

[[noreturn]] void not_contained(const Grid& grid, const Sample& sample, double distance,
                                double limit) {
  const Vec3& p = grid.at(sample.i, sample.j).position;
  const std::string how =
      std::isfinite(distance)
          ? fmt::format("is {:.4g} from the target in its rib's plane", distance)
          : std::string("has no target surface in its rib's plane");
  throw GeometryError(fmt::format(
      "the target mesh does not contain the region: boundary sample ({}) at {} {}; at most "
      "{:.4g} is allowed (max_distance)",
      describe(grid, sample), format_point(p), how, limit));
}

Rib retrace_end_rib(const Mesh& target, const FaceLocator& locator, const Grid& grid,
                    std::size_t i) {
  const Rib& source = i == 0 ? grid.first_rib : grid.last_rib;
  try {
    return trace_rib(target, {grid.planes[i], grid.stations[i], source.tangent_at(0), FaceHandle(),
                              grid.reach, &locator});
  } catch (const GeometryError& error) {
    throw GeometryError(fmt::format(
        "the target mesh does not contain the region: {} (rib {}) cannot be re-traced on it: {}",
        i == 0 ? "the first rib" : "the last rib", i, error.what()));
  }
}

// u on the target's end rib of each sample of that rib, unwrapped so that it runs the same way
// as the source's u (on a closed target rib, the representative nearest the predicted step).
void project_end_rib(const Grid& grid, std::size_t i, const Rib& rib, double limit,
                     TargetFrame& frame, const Mesh& target) {
  const std::size_t m = grid.sample_count;
  const std::size_t columns = grid.ring ? m - 1 : m;
  std::vector<double> u(m, 0.0);
  for (std::size_t j = 0; j < columns; ++j) {
    const Vec3& p = grid.at(i, j).position;
    double v = rib.nearest_u(p);
    if (j > 0 && rib.closed) {
      const double predicted = u[j - 1] + (grid.at(i, j).u - grid.at(i, j - 1).u);
      v += rib.length() * std::round((predicted - v) / rib.length());
    }
    u[j] = v;
    const double distance = (rib.position_at(v) - p).norm();
    frame.farthest = std::max(frame.farthest, distance);
    if (distance > limit) not_contained(grid, Sample{i, j}, distance, limit);
  }
  if (grid.ring) {
    if (!rib.closed)
      throw GeometryError(fmt::format(
          "the target mesh does not contain the region: rib {} is closed on the source but open "
          "on the target (the target's surface has a hole or a boundary near {})",
          i, format_point(rib.position_at(rib.u_max()))));
    u[m - 1] = u[0] + rib.length();
  }
  for (std::size_t j = 0; j < m; ++j) {
    const SurfacePoint where = surface_point_at(target, rib, u[j]);
    frame.samples[{i, j}] = TargetSample{where, u[j]};
  }
}

TargetFrame target_frame(const Mesh& target, const Grid& grid,
                         const std::vector<std::vector<Step>>& loops,
                         const StitchOptions& options) {
  TargetFrame frame;
  frame.identity = options.target_identity ? *options.target_identity : identify(target);
  frame.same = frame.identity == grid.source;
  const std::size_t n = grid.rib_count;
  if (frame.same) {
    frame.first = grid.first_rib;
    frame.last = grid.last_rib;
    for (const auto& loop : loops)
      for (const Step& step : loop)
        for (const Sample& s : {step.from, step.to})
          frame.samples[{s.i, s.j}] = TargetSample{grid.at(s.i, s.j).where, grid.at(s.i, s.j).u};
    return frame;
  }
  const double limit =
      options.max_distance > 0 ? options.max_distance : default_max_distance(grid, loops);
  std::optional<FaceLocator> built;
  if (options.locator == nullptr) built.emplace(target);
  const FaceLocator& locator = options.locator != nullptr ? *options.locator : *built;
  // A loop grid (round a closed backbone) has no end ribs: every boundary sample is on a
  // trajectory and projected as one.
  if (!grid.loop) {
    frame.first = retrace_end_rib(target, locator, grid, 0);
    frame.last = retrace_end_rib(target, locator, grid, n - 1);
    project_end_rib(grid, 0, frame.first, limit, frame, target);
    project_end_rib(grid, n - 1, frame.last, limit, frame, target);
  }
  for (const auto& loop : loops)
    for (const Step& step : loop) {
      const Sample& s = step.from;
      if (!grid.loop && (s.i == 0 || s.i == n - 1)) continue;
      const Vec3& p = grid.at(s.i, s.j).position;
      const auto hit = locator.nearest_crossing(target, grid.planes[s.i], p, limit);
      if (!hit) {
        const auto any = locator.nearest_crossing(target, grid.planes[s.i], p);
        not_contained(grid, s, any ? any->distance : std::numeric_limits<double>::infinity(),
                      limit);
      }
      frame.farthest = std::max(frame.farthest, hit->distance);
      frame.samples[{s.i, s.j}] = TargetSample{
          SurfacePoint::in_face(hit->face, barycentric_of(target, hit->face, hit->nearest)), 0.0};
    }
  return frame;
}

// ---------------------------------------------------------------------------------------------
// The boundary path as cut loops

struct LoopLayout {
  std::vector<CutPoint> points;
  std::vector<std::size_t> step_start;  // index in points of each step's first sample
};

// Barycentric / edge-parameter tolerance of the snap before tracing: rounding only.
constexpr double kTraceSnap = 1e-9;

LoopLayout lay_out_loop(const Mesh& target, const Grid& grid, const std::vector<Step>& steps,
                        const TargetFrame& frame, std::size_t first_piece) {
  LoopLayout layout;
  const std::size_t n = grid.rib_count;
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const Step& step = steps[k];
    const std::size_t piece = first_piece + k;
    const TargetSample& from = frame.samples.at({step.from.i, step.from.j});
    const TargetSample& to = frame.samples.at({step.to.i, step.to.j});
    // Samples within rounding of an edge or a vertex are put on it before tracing, so that the
    // trace starts and ends in faces that hold them; the cut snaps further where it may.
    const SurfacePoint a = snap_point(target, from.where, kTraceSnap);
    const SurfacePoint b = snap_point(target, to.where, kTraceSnap);
    const Vec3& pa = grid.at(step.from.i, step.from.j).position;
    const Vec3& pb = grid.at(step.to.i, step.to.j).position;
    layout.step_start.push_back(layout.points.size());
    layout.points.push_back(CutPoint{a, pa, piece});
    const bool end_rib = step.from.i == step.to.i && (step.from.i == 0 || step.from.i == n - 1);
    if (end_rib) {
      const Rib& rib = frame.end_rib(step.from.i);
      for (const RibStep& r : rib_points_between(rib, from.u, to.u))
        layout.points.push_back(
            CutPoint{rib.points[r.point].where, rib.points[r.point].position, piece});
      continue;
    }
    // Traced between the samples' points on the target (on another target the grid's
    // positions lie off its surface by the projection distance).
    const PlanePath path = trace_plane_path(target, a, position(target, a), b, position(target, b));
    if (!path.reached)
      throw GeometryError(fmt::format(
          "{}: the plane cut from {} does not reach {} on the target (it stops at {}); the "
          "trajectory may leave the surface there, or the ribs are too far apart for the "
          "target's faces",
          describe(grid, step), format_point(pa), format_point(pb), format_point(path.stopped_at)));
    for (const SurfacePoint& crossing : path.crossings)
      layout.points.push_back(CutPoint{crossing, position(target, crossing), piece});
  }
  return layout;
}

// The whole boundary: one cut loop per boundary loop, and a name per step for the errors.
StitchBoundary embed_boundary(const Mesh& target, const Grid& grid,
                              const std::vector<std::vector<Step>>& loops,
                              const TargetFrame& frame) {
  StitchBoundary boundary;
  for (const auto& steps : loops) {
    LoopLayout layout = lay_out_loop(target, grid, steps, frame, boundary.pieces.size());
    for (const Step& step : steps) boundary.pieces.push_back(describe(grid, step));
    boundary.loops.push_back(std::move(layout.points));
    boundary.step_start.push_back(std::move(layout.step_start));
  }
  boundary.same_mesh = frame.same;
  boundary.max_projection_distance = frame.farthest;
  return boundary;
}

// ---------------------------------------------------------------------------------------------
// The patch, welded and fanned

// Splits each patch triangle holding a boundary edge (a -> b) with crossings q1..qr between into
// the fan (a, q1, c), (q1, q2, c), ..., (qr, b, c) around the opposite corner c. A triangle with
// two such edges is split again (the work list), so every crossing ends up in the patch.
std::vector<Triangle> fan_split(const std::vector<Triangle>& triangles,
                                const std::map<std::pair<int, int>, std::vector<int>>& crossings) {
  std::vector<Triangle> result;
  std::vector<Triangle> work(triangles.rbegin(), triangles.rend());
  while (!work.empty()) {
    const Triangle t = work.back();
    work.pop_back();
    bool split = false;
    for (int e = 0; e < 3 && !split; ++e) {
      const int a = t[static_cast<std::size_t>(e)], b = t[static_cast<std::size_t>((e + 1) % 3)];
      const int c = t[static_cast<std::size_t>((e + 2) % 3)];
      const auto it = crossings.find({a, b});
      if (it == crossings.end() || it->second.empty()) continue;
      std::vector<int> chain{a};
      chain.insert(chain.end(), it->second.begin(), it->second.end());
      chain.push_back(b);
      for (std::size_t k = chain.size() - 1; k-- > 0;) work.push_back({chain[k], chain[k + 1], c});
      split = true;
    }
    if (!split) result.push_back(t);
  }
  return result;
}

struct Welded {
  std::map<std::pair<int, int>, std::vector<int>> crossings;  // boundary edge -> fan points
  std::vector<seam::SeamStep> steps;                          // the same, in loop order
  std::vector<int> vertex;  // per canonical sample: its vertex, -1 for interior samples
};

Welded weld(const Grid& grid, const std::vector<std::vector<Step>>& loops,
            const std::vector<std::vector<std::size_t>>& step_start, const RegionCut& cut) {
  Welded welded;
  welded.vertex.assign(grid.samples.size(), -1);
  std::map<int, Sample> owner;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const auto& ids = cut.loop_vertices[l];
    const auto& starts = step_start[l];
    for (std::size_t k = 0; k < loops[l].size(); ++k) {
      const Step& step = loops[l][k];
      const int a = ids[starts[k]];
      const std::size_t end = k + 1 < starts.size() ? starts[k + 1] : ids.size();
      const int b = ids[k + 1 < starts.size() ? starts[k + 1] : 0];
      const std::size_t canonical = grid.ring && step.from.j == grid.sample_count - 1
                                        ? grid.index(step.from.i, 0)
                                        : grid.index(step.from.i, step.from.j);
      const auto [it, inserted] = owner.emplace(a, step.from);
      if (!inserted)
        throw GeometryError(fmt::format(
            "boundary samples ({}) and ({}) fall on the same point {} of the target: the grid is "
            "finer there than the target's faces can hold (use fewer samples or ribs, or a "
            "smaller snap)",
            describe(grid, it->second), describe(grid, step.from),
            format_point(grid.at(step.from.i, step.from.j).position)));
      welded.vertex[canonical] = a;
      std::vector<int> between;
      for (std::size_t p = starts[k] + 1; p < end; ++p) {
        const int v = ids[p];
        if (v == a || v == b || (!between.empty() && between.back() == v)) continue;
        between.push_back(v);
      }
      welded.steps.push_back(seam::SeamStep{a, b, between});
      welded.crossings[{a, b}] = std::move(between);
    }
  }
  return welded;
}

// The patch's triangles on the result's vertices: boundary samples are the cut's loop
// vertices, interior samples new points appended to the soup's new points (vertex index
// first_new + k is soup.points[k]).
std::vector<Triangle> welded_patch(const Grid& grid, const PatchOptions& options, Welded& welded,
                                   IndexedTriangles& soup, int first_new) {
  for (std::size_t k = 0; k < grid.samples.size(); ++k) {
    if (welded.vertex[k] >= 0 || (grid.ring && k % grid.sample_count == grid.sample_count - 1))
      continue;
    welded.vertex[k] = first_new + static_cast<int>(soup.points.size());
    soup.points.push_back(grid.samples[k].position);
  }
  std::vector<Triangle> patch;
  for (const PatchTriangle& t : patch_triangles(grid, options))
    patch.push_back({welded.vertex[t[0]], welded.vertex[t[1]], welded.vertex[t[2]]});
  return patch;
}

// Takes the crossings off the seam where that is safe (geom/stitch/stitch_seam.h); the ones that
// stay are left in welded.crossings for the fans.
void mend_seam(const Mesh& target, RegionCut& cut, const std::vector<Triangle>& patch,
               Welded& welded) {
  std::vector<std::pair<int, int>> patch_edges;
  for (const Triangle& t : patch)
    for (int e = 0; e < 3; ++e)
      patch_edges.emplace_back(t[static_cast<std::size_t>(e)],
                               t[static_cast<std::size_t>((e + 1) % 3)]);
  const auto remaining = seam::remove_crossings(target, cut, welded.steps, patch_edges);
  for (std::size_t k = 0; k < welded.steps.size(); ++k)
    welded.crossings[{welded.steps[k].from, welded.steps[k].to}] = remaining[k];
}

void check_options(const Mesh& target, const Grid& grid, const StitchOptions& options) {
  if (!(options.snap >= 0 && options.snap <= 0.1))
    throw ArgumentError("snap",
                        fmt::format("stitch: snap must be in [0, 0.1], got {:.4g}", options.snap));
  if (!(options.max_distance >= 0))
    throw ArgumentError("max_distance", "stitch: max_distance must be >= 0");
  if (grid.rib_count < 2 || grid.sample_count < 2 || target.n_faces() == 0)
    throw GeometryError("stitch: needs a grid of at least 2 x 2 samples and a target with faces");
}

// The edit is made from the cut's own lists: any complaint about it is a bug here, not bad
// input.
template <typename Body>
auto internal(Body&& body) -> decltype(body()) {
  try {
    return body();
  } catch (const std::exception& error) {
    throw GeometryError(fmt::format("stitch: internal error: {}", error.what()));
  }
}

}  // namespace

StitchBoundary stitch_boundary(const Mesh& target, const Grid& grid, const StitchOptions& options) {
  check_options(target, grid, options);
  const std::vector<std::vector<Step>> loops = boundary_steps(grid);
  return embed_boundary(target, grid, loops, target_frame(target, grid, loops, options));
}

RegionCut cut_boundary(const Mesh& target, const Grid& grid, const StitchBoundary& boundary,
                       const StitchOptions& options) {
  check_options(target, grid, options);
  RegionCutOptions cut_options;
  cut_options.snap = options.snap;
  cut_options.describe_piece = [&](std::size_t piece) { return boundary.pieces.at(piece); };
  cut_options.extra_points = grid.samples.size();
  cut_options.extra_triangles = 4 * grid.rib_count * grid.sample_count;  // patch, fans, seam
  cut_options.list_untouched = false;  // the edit is made on a copy of the target
  return cut_region(target, boundary.loops, cut_options);
}

namespace {

// Steps 5-6 up to the seam: the cut checked against the boundary and the grid, the patch welded
// to the cut's loop vertices, its interior samples appended to cut.outside.points.
struct Welding {
  Welded welded;
  std::vector<Triangle> patch;
  std::size_t crossings = 0;  // path vertices between boundary samples
};

Welding weld_patch(const Mesh& target, const Grid& grid, const StitchBoundary& boundary,
                   RegionCut& cut, const StitchOptions& options) {
  check_options(target, grid, options);
  const std::vector<std::vector<Step>> loops = boundary_steps(grid);
  bool fits = boundary.step_start.size() == loops.size() && boundary.loops.size() == loops.size() &&
              cut.loop_vertices.size() == loops.size();
  for (std::size_t l = 0; fits && l < loops.size(); ++l)
    fits = boundary.step_start[l].size() == loops[l].size() &&
           cut.loop_vertices[l].size() == boundary.loops[l].size() &&
           std::all_of(boundary.step_start[l].begin(), boundary.step_start[l].end(),
                       [&](std::size_t k) { return k < boundary.loops[l].size(); });
  // Each step starts at its grid sample, at the sample's position (lay_out_loop).
  for (std::size_t l = 0; fits && l < loops.size(); ++l)
    for (std::size_t k = 0; fits && k < loops[l].size(); ++k) {
      const Sample& from = loops[l][k].from;
      fits =
          boundary.loops[l][boundary.step_start[l][k]].position == grid.at(from.i, from.j).position;
    }
  if (!fits) throw ArgumentError("cut", "plan_stitch: the boundary or the cut is not this grid's");
  Welding welding;
  welding.welded = weld(grid, loops, boundary.step_start, cut);
  welding.patch = welded_patch(grid, options.patch, welding.welded, cut.outside,
                               static_cast<int>(target.n_vertices()));
  for (const auto& step : welding.welded.steps) welding.crossings += step.crossings.size();
  return welding;
}

}  // namespace

MendedSeam mend_seam(const Mesh& target, const Grid& grid, const StitchBoundary& boundary,
                     RegionCut cut, const StitchOptions& options) {
  Welding welding = weld_patch(target, grid, boundary, cut, options);
  if (!options.fan_crossings) mend_seam(target, cut, welding.patch, welding.welded);
  MendedSeam seam;
  for (const auto& step : welding.welded.steps)
    seam.remaining.push_back(welding.welded.crossings.at({step.from, step.to}));
  seam.outside = std::move(cut.outside.triangles);
  return seam;
}

StitchPlan plan_stitch(const Mesh& target, const Grid& grid, const StitchBoundary& boundary,
                       RegionCut cut, const StitchOptions& options) {
  const MendedSeam seam = mend_seam(target, grid, boundary, cut, options);
  return plan_stitch(target, grid, boundary, std::move(cut), seam, options);
}

StitchPlan plan_stitch(const Mesh& target, const Grid& grid, const StitchBoundary& boundary,
                       RegionCut cut, const MendedSeam& seam, const StitchOptions& options) {
  Welding welding = weld_patch(target, grid, boundary, cut, options);
  Welded& welded = welding.welded;
  if (seam.remaining.size() != welded.steps.size())
    throw ArgumentError("seam", "plan_stitch: the mended seam is not this cut's");
  IndexedTriangles& soup = cut.outside;
  soup.triangles = seam.outside;
  for (std::size_t k = 0; k < welded.steps.size(); ++k)
    welded.crossings[{welded.steps[k].from, welded.steps[k].to}] = seam.remaining[k];
  std::size_t fanned = 0;
  for (const auto& [edge, list] : welded.crossings) fanned += list.size();
  const std::size_t patch_from = soup.triangles.size();
  for (const Triangle& t : fan_split(welding.patch, welded.crossings)) soup.triangles.push_back(t);

  // The result is the target with the replaced faces swapped for the soup's triangles (the cut
  // pieces, then from `patch_from` on the patch), edited locally (geom/stitch/mesh_edit.h).
  // Points the triangles do not use are left out.
  StitchPlan plan;
  plan.edit.removed = cut.replaced_faces;
  plan.edit.new_points = std::move(soup.points);  // the new vertices only (list_untouched is off)
  plan.edit.new_triangles = std::move(soup.triangles);
  plan.patch_from = patch_from;
  plan.removed_faces = std::move(cut.removed_faces);
  plan.same_mesh = boundary.same_mesh;
  plan.boundary_crossings = welding.crossings;
  plan.fanned_crossings = fanned;
  plan.snapped_points = cut.snapped_points;
  plan.max_projection_distance = boundary.max_projection_distance;
  return plan;
}

ReplacedMesh stitch_layout(const Mesh& target, const StitchPlan& plan) {
  return internal([&] { return plan_replace_faces(target, plan.edit); });
}

std::vector<FaceHandle> stitch_region(const Mesh& target, const Grid& grid,
                                      const StitchOptions& options) {
  return cut_boundary(target, grid, stitch_boundary(target, grid, options), options).removed_faces;
}

StitchPlan plan_stitch(const Mesh& target, const Grid& grid, const StitchOptions& options) {
  const StitchBoundary boundary = stitch_boundary(target, grid, options);
  StitchPlan plan =
      plan_stitch(target, grid, boundary, cut_boundary(target, grid, boundary, options), options);
  plan.layout = stitch_layout(target, plan);
  return plan;
}

std::unique_ptr<Mesh> build_stitch(const Mesh& target, const StitchPlan& plan) {
  auto result = std::make_unique<Mesh>();
  internal([&] { return replace_faces(target, plan.edit, *result); });
  return result;
}

StitchResult stitch(const Mesh& target, const Grid& grid, const StitchOptions& options) {
  const StitchBoundary boundary = stitch_boundary(target, grid, options);
  StitchPlan plan =
      plan_stitch(target, grid, boundary, cut_boundary(target, grid, boundary, options), options);
  StitchResult result;
  // Laid out while built: one pass of the edit's planning, not two.
  plan.layout = internal([&] { return replace_faces(target, plan.edit, result.mesh); });
  result.patch_faces = plan.patch_faces();
  static_cast<StitchReport&>(result) = std::move(static_cast<StitchReport&>(plan));
  return result;
}

std::vector<FaceHandle> StitchPlan::patch_faces() const {
  return {layout.new_faces.begin() + static_cast<std::ptrdiff_t>(patch_from),
          layout.new_faces.end()};
}

}  // namespace fishbone::geom
