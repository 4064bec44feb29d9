#include "geom/method/grid.h"

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>
#include <string>

#include "geom/mesh/errors.h"
#include "geom/method/grid_folds.h"
#include "geom/method/untangle.h"

namespace fishbone::geom {

namespace {

// FNV-1a over 64-bit words followed by a final avalanche: one multiply per value keeps the
// digest of a million-face mesh cheap; fixed constants, so it is the same everywhere.
std::uint64_t mix(std::uint64_t h, std::uint64_t value) {
  return (h ^ value) * 0x100000001b3ULL;
}

std::uint64_t finish(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

void check_counts(const Ribs& ribs, std::size_t samples, std::size_t min_samples,
                  const char* what) {
  const std::size_t n = ribs.ribs.size();
  if (n < 2) throw ArgumentError("ribs", fmt::format("{}: needs at least 2 ribs, got {}", what, n));
  if (samples < min_samples)
    throw ArgumentError("samples", fmt::format("{}: needs at least {} samples per rib, got {}",
                                               what, min_samples, samples));
}

std::string end_reason(const Rib& rib, double u) {
  const bool low = u < rib.u_min();
  const RibEnd end = low ? rib.start : rib.end;
  if (end == RibEnd::boundary) return "the rib ends at a boundary of the mesh there";
  return fmt::format("the rib ends at its reach there; cut the ribs with reach >= {:.4g}",
                     std::abs(u) * 1.05);
}

void check_on_rib(const Rib& rib, std::size_t i, double u, const char* name) {
  if (rib.contains(u)) return;
  throw GeometryError(fmt::format(
      "trajectory {} runs off rib {} at u = {:.6g}: the rib covers u in [{:.6g}, {:.6g}] ({})",
      name, i, u, rib.u_min(), rib.u_max(), end_reason(rib, u)));
}

// b - a must keep one sign: columns run from a to b, and the patch is oriented once.
void check_span(const Ribs& ribs, std::span<const double> a, std::span<const double> b) {
  const std::size_t n = ribs.ribs.size();
  const bool increasing = b[0] > a[0];
  for (std::size_t i = 0; i < n; ++i) {
    const Rib& rib = ribs.ribs[i];
    if (b[i] == a[i])
      throw GeometryError(fmt::format(
          "trajectories a and b coincide on rib {} (u = {:.6g}): a grid needs a strip of "
          "positive width on every rib",
          i, a[i]));
    if ((b[i] > a[i]) != increasing)
      throw GeometryError(fmt::format(
          "trajectories a and b cross between ribs {} and {} (b - a is {:.4g} on rib {} and "
          "{:.4g} on rib {}): a must lie on the same side of b on every rib",
          i - 1, i, b[i - 1] - a[i - 1], i - 1, b[i] - a[i], i));
    if (rib.closed && std::abs(b[i] - a[i]) > rib.length() * (1 + 1e-12))
      throw GeometryError(fmt::format(
          "trajectories a and b are {:.6g} apart on rib {}, more than its perimeter {:.6g}: "
          "use a ring grid for the whole closed rib",
          std::abs(b[i] - a[i]), i, rib.length()));
  }
}

// DESIGN.md, "Overlap", with geom/method/untangle.h's check (exact for the polylines).
void check_overlaps(const Ribs& ribs, std::span<const double> lo, std::span<const double> hi,
                    std::span<const double> a, std::span<const double> b) {
  const std::vector<RibOverlap> found = overlaps(ribs, lo, hi);
  if (found.empty()) return;
  const std::size_t i = found.front().first, k = ribs.next(i);
  double width = 0;
  for (std::size_t r = 0; r < ribs.ribs.size(); ++r)
    width = std::max({width, std::abs(a[r]), b.empty() ? 0.0 : std::abs(b[r])});
  throw GeometryError(fmt::format(
      "ribs {} and {} overlap within the grid (u in [{:.4g}, {:.4g}] on rib {}; a rib point lies "
      "{:.3g} beyond the other rib's plane; {} overlapping pair{} in all): consecutive ribs must "
      "not cross inside the grid; untangle the ribs (untangle(ribs, width = {:.3g}))",
      i, k, std::min(lo[k], hi[k]), std::max(lo[k], hi[k]), k, found.front().depth, found.size(),
      found.size() == 1 ? "" : "s", width));
}

// An open cut that comes back to where it started (a whole rim picked with an open backbone,
// the first pick repeated at the end or passed): an end station within 0.75 of the mean station
// spacing of a station that is not its neighbour. The patch boundary would cross itself there;
// say what would work instead. O(n).
void check_ends_meet(const Ribs& ribs) {
  const std::size_t n = ribs.ribs.size();
  if (ribs.loop || n < 4) return;
  double spacing = 0;
  for (std::size_t i = 0; i + 1 < n; ++i)
    spacing += (ribs.ribs[i + 1].station - ribs.ribs[i].station).norm();
  spacing /= static_cast<double>(n - 1);
  for (const std::size_t end : {n - 1, std::size_t{0}})
    for (std::size_t i = 0; i < n; ++i) {
      if (i + 1 >= end && i <= end + 1) continue;  // the end itself and its neighbour
      const double gap = (ribs.ribs[end].station - ribs.ribs[i].station).norm();
      if (gap <= 0.75 * spacing)
        throw GeometryError(fmt::format(
            "rib {} lies {:.4g} from rib {} ({:.2g} of the spacing between ribs): the backbone "
            "comes back to where it started; for a closed feature (a rim) make the backbone "
            "closed: backbone(mesh, through = [...], closed = true), with each pick once",
            end, gap, i, gap / spacing));
    }
}

// Area-weighted vote: do the quads (i, j), (i + 1, j), (i + 1, j + 1), (i, j + 1) turn against
// the source's face normals?
bool against_normals(const Mesh& mesh, const Ribs& ribs, const Grid& grid) {
  double vote = 0;
  for (std::size_t i = 0; i + 1 < grid.rib_count; ++i)
    for (std::size_t j = 0; j + 1 < grid.sample_count; ++j) {
      const Vec3 d1 = grid.at(i + 1, j + 1).position - grid.at(i, j).position;
      const Vec3 d2 = grid.at(i, j + 1).position - grid.at(i + 1, j).position;
      const Rib& rib = ribs.ribs[i];
      const Vec3 normal = face_normal(mesh, rib.faces[rib.segment_at(grid.at(i, j).u)]);
      vote += OpenMesh::dot(OpenMesh::cross(d1, d2), normal);
    }
  return vote < 0;
}

GridSample sample_at(const Mesh& mesh, const Rib& rib, double u) {
  return GridSample{u, rib.position_at(u), surface_point_at(mesh, rib, u)};
}

// Everything but the samples and the orientation.
Grid grid_frame(const Mesh& mesh, const Ribs& ribs, std::size_t samples, bool ring) {
  Grid grid;
  grid.rib_count = ribs.ribs.size();
  grid.sample_count = samples;
  grid.ring = ring;
  grid.loop = ribs.loop;
  grid.samples.reserve(grid.rib_count * samples);
  for (std::size_t i = 0; i < grid.rib_count; ++i) {
    const Rib& rib = ribs.ribs[i];
    grid.planes.push_back(rib.plane);
    grid.stations.push_back(rib.station);
    grid.t.push_back(i < ribs.stations.size()
                         ? ribs.stations[i].t
                         : static_cast<double>(i) / static_cast<double>(grid.rib_count - 1));
  }
  grid.first_rib = ribs.ribs.front();
  grid.last_rib = ribs.ribs.back();
  grid.reach = ribs.reach;
  grid.source = identify(mesh);
  return grid;
}

}  // namespace

double column_u(double a, double b, std::size_t j, std::size_t m) {
  if (j == 0) return a;
  if (j + 1 == m) return b;
  const double s = static_cast<double>(j) / static_cast<double>(m - 1);
  return (1.0 - s) * a + s * b;
}

MeshIdentity identify(const Mesh& mesh) {
  MeshIdentity identity;
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const VertexHandle v : mesh.vertices()) {
    ++identity.vertices;
    const Vec3& p = mesh.point(v);
    for (int axis = 0; axis < 3; ++axis) h = mix(h, std::bit_cast<std::uint64_t>(p[axis]));
  }
  for (const FaceHandle f : mesh.faces()) {
    ++identity.faces;
    for (const VertexHandle v : mesh.fv_range(f)) h = mix(h, static_cast<std::uint64_t>(v.idx()));
  }
  identity.digest = finish(h);
  return identity;
}

std::vector<double> Grid::column(std::size_t j) const {
  std::vector<double> u;
  u.reserve(rib_count);
  for (std::size_t i = 0; i < rib_count; ++i) u.push_back(at(i, j).u);
  return u;
}

Grid make_grid(const Mesh& mesh, const Ribs& ribs, std::span<const double> a,
               std::span<const double> b, const GridOptions& options) {
  check_counts(ribs, options.samples, 2, "grid");
  check_trajectory_values(a, ribs.ribs.size(), "a", "grid");
  check_trajectory_values(b, ribs.ribs.size(), "b", "grid");
  for (std::size_t i = 0; i < ribs.ribs.size(); ++i) {
    check_on_rib(ribs.ribs[i], i, a[i], "a");
    check_on_rib(ribs.ribs[i], i, b[i], "b");
  }
  check_span(ribs, a, b);
  check_overlaps(ribs, a, b, a, b);
  check_ends_meet(ribs);

  Grid grid = grid_frame(mesh, ribs, options.samples, false);
  const std::size_t m = options.samples;
  for (std::size_t i = 0; i < grid.rib_count; ++i) {
    const Rib& rib = ribs.ribs[i];
    for (std::size_t j = 0; j < m; ++j)
      grid.samples.push_back(sample_at(mesh, rib, column_u(a[i], b[i], j, m)));
  }
  if (options.surface == GridSurface::smooth) place_on_fit(mesh, ribs, grid, options.fit);
  grid.flip = against_normals(mesh, ribs, grid);
  check_folds(mesh, ribs, grid, "resample");
  return grid;
}

Grid make_ring_grid(const Mesh& mesh, const Ribs& ribs, std::span<const double> start,
                    const GridOptions& options) {
  check_counts(ribs, options.samples, 4, "ring grid");
  if (ribs.loop)
    throw GeometryError(
        "ring grid: the ribs go round a closed backbone and are closed themselves, so the grid "
        "would be a torus, which is not supported; give the grid two trajectories (an annulus "
        "round the loop)");
  check_trajectory_values(start, ribs.ribs.size(), "start", "ring grid");
  std::vector<double> end(start.begin(), start.end());
  for (std::size_t i = 0; i < ribs.ribs.size(); ++i) {
    const Rib& rib = ribs.ribs[i];
    if (!rib.closed)
      throw GeometryError(fmt::format(
          "rib {} is open (it runs over u in [{:.6g}, {:.6g}] and ends at {}): a ring grid needs "
          "closed ribs; increase reach to more than half the rib's perimeter",
          i, rib.u_min(), rib.u_max(),
          rib.start == RibEnd::boundary || rib.end == RibEnd::boundary ? "a boundary of the mesh"
                                                                       : "its reach"));
    end[i] = start[i] + rib.length();
  }
  check_overlaps(ribs, start, end, start, {});

  Grid grid = grid_frame(mesh, ribs, options.samples, true);
  const std::size_t m = options.samples;
  const double last = static_cast<double>(m - 1);
  for (std::size_t i = 0; i < grid.rib_count; ++i) {
    const Rib& rib = ribs.ribs[i];
    for (std::size_t j = 0; j + 1 < m; ++j) {
      const double u = start[i] + rib.length() * (static_cast<double>(j) / last);
      grid.samples.push_back(sample_at(mesh, rib, u));
    }
    // Column m - 1 is column 0 one turn later: the same point, bit for bit.
    GridSample wrap = grid.samples[grid.index(i, 0)];
    wrap.u = end[i];
    grid.samples.push_back(wrap);
  }
  if (options.surface == GridSurface::smooth) place_on_fit(mesh, ribs, grid, options.fit);
  grid.flip = against_normals(mesh, ribs, grid);
  check_folds(mesh, ribs, grid, "resample");
  return grid;
}

void check_trajectory_values(std::span<const double> u, std::size_t rib_count, const char* name,
                             std::string_view stage) {
  if (u.size() != rib_count)
    throw ArgumentError(name, fmt::format("{}: trajectory {} has {} values, one per rib is needed "
                                          "({} ribs)",
                                          stage, name, u.size(), rib_count));
  for (std::size_t i = 0; i < rib_count; ++i)
    if (!std::isfinite(u[i]))
      throw ArgumentError(name,
                          fmt::format("{}: trajectory {} is not finite on rib {}", stage, name, i));
}

void check_grid_sources(const Mesh& mesh, const Ribs& ribs, const Grid& grid,
                        std::string_view stage, const std::optional<MeshIdentity>& mesh_identity) {
  if (ribs.ribs.size() != grid.rib_count)
    throw GeometryError(fmt::format(
        "{}: the grid has {} ribs but {} ribs were given: pass the ribs the grid was made from",
        stage, grid.rib_count, ribs.ribs.size()));
  for (std::size_t i = 0; i < grid.rib_count; ++i) {
    const Plane& given = ribs.ribs[i].plane;
    if (given.point != grid.planes[i].point || given.normal != grid.planes[i].normal)
      throw GeometryError(fmt::format(
          "{}: rib {} is not the rib the grid was made from (another cutting plane): pass the "
          "ribs the grid was made from",
          stage, i));
  }
  if ((mesh_identity ? *mesh_identity : identify(mesh)) != grid.source)
    throw GeometryError(
        fmt::format("{}: the mesh is not the mesh the grid was sampled from", stage));
}

}  // namespace fishbone::geom
