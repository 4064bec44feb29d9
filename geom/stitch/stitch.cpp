#include "geom/stitch/stitch.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

#include "geom/mesh/errors.h"
#include "geom/stitch/mesh_edit.h"
#include "geom/stitch/mesh_cut.h"
#include "geom/method/rib_range.h"
#include "geom/stitch/stitch_seam.h"
#include "geom/stitch/surface_path.h"

namespace fishbone::geom {

namespace {

std::string format_point(const Vec3& p) {
  return fmt::format("({:.4g}, {:.4g}, {:.4g})", p[0], p[1], p[2]);
}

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
  const double m11 = OpenMesh::dot(e1, e1), m12 = OpenMesh::dot(e1, e2), m22 = OpenMesh::dot(e2, e2);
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
  const std::string how = std::isfinite(distance)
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
    return trace_rib(target, locator, grid.planes[i], grid.stations[i], source.tangent_at(0),
                     FaceHandle(), grid.reach);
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
      frame.samples[{s.i, s.j}] =
          TargetSample{SurfacePoint::in_face(hit->face, barycentric_of(target, hit->face, hit->nearest)),
                       0.0};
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
struct BoundaryPath {
  std::vector<LoopLayout> layouts;
  std::vector<std::vector<CutPoint>> loops;
  std::vector<std::string> pieces;
};

BoundaryPath embed_boundary(const Mesh& target, const Grid& grid,
                            const std::vector<std::vector<Step>>& loops, const TargetFrame& frame) {
  BoundaryPath path;
  for (const auto& steps : loops) {
    path.layouts.push_back(lay_out_loop(target, grid, steps, frame, path.pieces.size()));
    for (const Step& step : steps) path.pieces.push_back(describe(grid, step));
    path.loops.push_back(path.layouts.back().points);
  }
  return path;
}

// ---------------------------------------------------------------------------------------------
// The patch, welded and fanned

using Triangle = std::array<int, 3>;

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
            const std::vector<LoopLayout>& layouts, const RegionCut& cut) {
  Welded welded;
  welded.vertex.assign(grid.samples.size(), -1);
  std::map<int, Sample> owner;
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const auto& ids = cut.loop_vertices[l];
    const auto& starts = layouts[l].step_start;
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

// Takes the crossings off the seam where that is safe (geom/stitch/stitch_seam.h); the ones that stay
// are left in welded.crossings for the fans.
void mend_seam(const Mesh& target, RegionCut& cut, const std::vector<Triangle>& patch,
               Welded& welded) {
  std::vector<std::pair<int, int>> patch_edges;
  for (const Triangle& t : patch)
    for (int e = 0; e < 3; ++e)
      patch_edges.emplace_back(t[static_cast<std::size_t>(e)], t[static_cast<std::size_t>((e + 1) % 3)]);
  const int first_new = static_cast<int>(target.n_vertices());
  const auto remaining = seam::remove_crossings(cut.outside, cut.cut_triangles, first_new, target,
                                                cut.replaced_faces, welded.steps, patch_edges);
  for (std::size_t k = 0; k < welded.steps.size(); ++k)
    welded.crossings[{welded.steps[k].from, welded.steps[k].to}] = remaining[k];
}

void check_options(const Mesh& target, const Grid& grid, const StitchOptions& options) {
  if (!(options.snap >= 0 && options.snap <= 0.1))
    throw std::invalid_argument(
        fmt::format("stitch: snap must be in [0, 0.1], got {:.4g}", options.snap));
  if (!(options.max_distance >= 0))
    throw std::invalid_argument("stitch: max_distance must be >= 0");
  if (grid.rib_count < 2 || grid.sample_count < 2 || target.n_faces() == 0)
    throw GeometryError("stitch: needs a grid of at least 2 x 2 samples and a target with faces");
}

// Steps 1-4: the boundary embedded in the target and the target cut along it (only the cut
// pieces listed: build() edits a copy of the target).
struct Embedded {
  std::vector<std::vector<Step>> loops;
  TargetFrame frame;
  BoundaryPath path;
  RegionCut cut;
};

Embedded embed_and_cut(const Mesh& target, const Grid& grid, const StitchOptions& options) {
  check_options(target, grid, options);
  Embedded e;
  e.loops = boundary_steps(grid);
  e.frame = target_frame(target, grid, e.loops, options);
  e.path = embed_boundary(target, grid, e.loops, e.frame);
  RegionCutOptions cut_options;
  cut_options.snap = options.snap;
  cut_options.describe_piece = [&](std::size_t piece) { return e.path.pieces.at(piece); };
  cut_options.extra_points = grid.samples.size();
  cut_options.extra_triangles = 4 * grid.rib_count * grid.sample_count;  // patch, fans, seam
  cut_options.list_untouched = false;
  const auto compute = [&] { return cut_region(target, e.path.loops, cut_options); };
  e.cut = options.memo != nullptr
              ? options.memo->cut(e.frame.identity, e.path.loops, options.snap, compute)
              : compute();
  return e;
}

}  // namespace

std::vector<FaceHandle> stitch_region(const Mesh& target, const Grid& grid,
                                      const StitchOptions& options) {
  return embed_and_cut(target, grid, options).cut.removed_faces;
}

namespace {

// The plan but its layout (plan_stitch adds it; stitch builds at once, and replace_faces lays
// out the edit as it builds it).
StitchPlan plan_edit(const Mesh& target, const Grid& grid, const StitchOptions& options,
                     MeshIdentity& identity) {
  Embedded embedded = embed_and_cut(target, grid, options);
  identity = embedded.frame.identity;
  const auto& loops = embedded.loops;
  const TargetFrame& frame = embedded.frame;
  const BoundaryPath& path = embedded.path;
  RegionCut& cut = embedded.cut;

  Welded welded = weld(grid, loops, path.layouts, cut);
  IndexedTriangles& soup = cut.outside;
  const std::vector<Triangle> patch =
      welded_patch(grid, options.patch, welded, soup, static_cast<int>(target.n_vertices()));
  std::size_t crossings = 0;
  for (const auto& step : welded.steps) crossings += step.crossings.size();
  if (!options.fan_crossings) mend_seam(target, cut, patch, welded);
  std::size_t fanned = 0;
  for (const auto& [edge, list] : welded.crossings) fanned += list.size();
  const std::size_t patch_from = soup.triangles.size();
  for (const Triangle& t : fan_split(patch, welded.crossings)) soup.triangles.push_back(t);

  // The result is the target with the replaced faces swapped for the soup's triangles (the cut
  // pieces, then from `patch_from` on the patch), edited locally (geom/stitch/mesh_edit.h). Points the
  // triangles do not use are left out.
  StitchPlan plan;
  plan.edit.removed = cut.replaced_faces;
  plan.edit.new_points = std::move(soup.points);  // the new vertices only (list_untouched is off)
  plan.edit.new_triangles = std::move(soup.triangles);
  plan.patch_from = patch_from;
  plan.removed_faces = std::move(cut.removed_faces);
  plan.same_mesh = frame.same;
  plan.boundary_crossings = crossings;
  plan.fanned_crossings = fanned;
  plan.snapped_points = cut.snapped_points;
  plan.max_projection_distance = frame.farthest;
  return plan;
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

StitchPlan plan_stitch(const Mesh& target, const Grid& grid, const StitchOptions& options) {
  MeshIdentity identity;
  StitchPlan plan = plan_edit(target, grid, options, identity);
  const auto compute = [&] { return plan_replace_faces(target, plan.edit); };
  plan.layout = internal([&] {
    return options.memo != nullptr ? options.memo->layout(identity, plan.edit, compute) : compute();
  });
  return plan;
}

void build_stitch(const Mesh& target, const StitchPlan& plan, Mesh& result) {
  internal([&] { return replace_faces(target, plan.edit, result); });
}

StitchResult stitch(const Mesh& target, const Grid& grid, const StitchOptions& options) {
  MeshIdentity identity;
  StitchPlan plan = plan_edit(target, grid, options, identity);
  StitchResult result;
  // Laid out while built: one pass of the edit's planning, not two.
  plan.layout = internal([&] { return replace_faces(target, plan.edit, result.mesh); });
  result.patch_faces = plan.patch_faces();
  result.removed_faces = std::move(plan.removed_faces);
  result.same_mesh = plan.same_mesh;
  result.boundary_crossings = plan.boundary_crossings;
  result.fanned_crossings = plan.fanned_crossings;
  result.snapped_points = plan.snapped_points;
  result.max_projection_distance = plan.max_projection_distance;
  return result;
}

struct StitchMemo::CutEntry {
  MeshIdentity target;
  std::vector<std::vector<CutPoint>> loops;
  double snap = 0;
  RegionCut cut;
};

struct StitchMemo::LayoutEntry {
  MeshIdentity target;
  std::vector<FaceHandle> removed;
  std::size_t new_points = 0;
  std::vector<std::array<int, 3>> new_triangles;
  ReplacedMesh layout;
};

namespace {

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

bool same_bits(const Vec3& a, const Vec3& b) {
  return same_bits(a[0], b[0]) && same_bits(a[1], b[1]) && same_bits(a[2], b[2]);
}

bool same_bits(const CutPoint& a, const CutPoint& b) {
  return a.piece == b.piece && same_bits(a.position, b.position) && a.where.kind == b.where.kind &&
         a.where.vertex == b.where.vertex && a.where.edge == b.where.edge &&
         a.where.face == b.where.face && same_bits(a.where.t, b.where.t) &&
         same_bits(a.where.barycentric, b.where.barycentric);
}

bool same_bits(const std::vector<std::vector<CutPoint>>& a, const std::vector<std::vector<CutPoint>>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t l = 0; l < a.size(); ++l) {
    if (a[l].size() != b[l].size()) return false;
    for (std::size_t k = 0; k < a[l].size(); ++k)
      if (!same_bits(a[l][k], b[l][k])) return false;
  }
  return true;
}

// Keeps at most `capacity` entries, the most recently used first.
template <typename Entry>
void remember(std::list<Entry>& entries, Entry entry, std::size_t capacity) {
  entries.push_front(std::move(entry));
  while (entries.size() > capacity) entries.pop_back();
}

}  // namespace

StitchMemo::StitchMemo(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 1)) {}
StitchMemo::~StitchMemo() = default;

RegionCut StitchMemo::cut(const MeshIdentity& target,
                          const std::vector<std::vector<CutPoint>>& loops, double snap,
                          const std::function<RegionCut()>& compute) {
  for (auto it = cuts_.begin(); it != cuts_.end(); ++it)
    if (it->target == target && same_bits(it->snap, snap) && same_bits(it->loops, loops)) {
      ++cut_hits_;
      cuts_.splice(cuts_.begin(), cuts_, it);
      return cuts_.front().cut;
    }
  RegionCut cut = compute();
  remember(cuts_, CutEntry{target, loops, snap, cut}, capacity_);
  return cut;
}

ReplacedMesh StitchMemo::layout(const MeshIdentity& target, const FaceReplacement& edit,
                                const std::function<ReplacedMesh()>& compute) {
  for (auto it = layouts_.begin(); it != layouts_.end(); ++it)
    if (it->target == target && it->new_points == edit.new_points.size() &&
        it->removed == edit.removed && it->new_triangles == edit.new_triangles) {
      ++layout_hits_;
      layouts_.splice(layouts_.begin(), layouts_, it);
      return layouts_.front().layout;
    }
  ReplacedMesh layout = compute();
  remember(layouts_, LayoutEntry{target, edit.removed, edit.new_points.size(), edit.new_triangles, layout},
           capacity_);
  return layout;
}

std::vector<FaceHandle> StitchPlan::patch_faces() const {
  return {layout.new_faces.begin() + static_cast<std::ptrdiff_t>(patch_from), layout.new_faces.end()};
}

}  // namespace fishbone::geom
