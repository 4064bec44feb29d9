#include "geom/method/trajectory.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>

#include "geom/mesh/errors.h"
#include "geom/mesh/number_format.h"
#include "geom/method/backbone.h"
#include "geom/method/plane_cut.h"

namespace fishbone::geom {

namespace {

const char* end_reason(RibEnd end) {
  return end == RibEnd::boundary ? "the mesh boundary" : "the reach";
}

void check_rib_count(const Ribs& ribs, const Trajectory& trajectory, const char* what) {
  if (trajectory.u.size() != ribs.ribs.size())
    throw ArgumentError("trajectory", fmt::format("{}: the trajectory has {} values for {} ribs",
                                                  what, trajectory.u.size(), ribs.ribs.size()));
}

// ---------------------------------------------------------------------------------------------
// offset

std::string offset_name(const Offset& offset) {
  if (!offset.from) return fmt::format("offset({:.6g})", offset.distance);
  const std::string& from = offset.from->criterion;
  return fmt::format("offset({:.6g}, from = {})", offset.distance,
                     from.empty() ? std::string("a trajectory") : from);
}

// The offsets d that fit on every open rib, given the base u of each rib.
struct OffsetRange {
  double low = -std::numeric_limits<double>::infinity();
  double high = std::numeric_limits<double>::infinity();
};

OffsetRange fitting_offsets(const Ribs& ribs, const std::vector<double>& base) {
  OffsetRange range;
  for (std::size_t i = 0; i < ribs.ribs.size(); ++i) {
    const Rib& rib = ribs.ribs[i];
    if (rib.closed) continue;
    range.low = std::max(range.low, rib.u_min() - base[i]);
    range.high = std::min(range.high, rib.u_max() - base[i]);
  }
  return range;
}

[[noreturn]] void throw_off_rib(const Ribs& ribs, const std::vector<double>& base,
                                const std::string& name, std::size_t i, double u) {
  const Rib& rib = ribs.ribs[i];
  const RibEnd end = u > rib.u_max() ? rib.end : rib.start;
  const OffsetRange range = fitting_offsets(ribs, base);
  const std::string fits =
      range.low <= range.high
          ? fmt::format("offsets in [{:.4g}, {:.4g}] fit on every rib", range.low, range.high)
          : std::string("no offset fits on every rib");
  throw GeometryError(fmt::format(
      "{}: rib {} does not reach u = {:.4g} (its u range is [{:.4g}, {:.4g}], ending at {}); "
      "{}: use a smaller |d|{}",
      name, i, u, rib.u_min(), rib.u_max(), end_reason(end), fits,
      end == RibEnd::boundary ? "" : " or a larger reach"));
}

// An offset from a crest goes at most this fraction of the way to another feature beside it.
constexpr double kClampReach = 0.75;
// Below this fraction of |d| the squeezed offset would be no grid side any more: an error.
constexpr double kClampLeast = 0.25;

// The offset d stopped short of `limit` (> 0): unchanged up to limit / 2, then bending off
// smoothly (C1) towards the limit, which it never reaches. Monotone in d, so offsets keep their
// order on a clamped rib (a reshape's inner trajectories stay inside the grid's sides).
double soft_clamp(double d, double limit) {
  const double half = 0.5 * limit;
  const double a = std::abs(d);
  if (a <= half) return d;
  const double clamped = half + half * (1 - std::exp(-(a - half) / half));
  return d < 0 ? -clamped : clamped;
}

// Offsets of a crest that would run into another feature beside it (Trajectory::neighbour_*)
// stop before it; the ribs are recorded. Where even the stop would squeeze the offset below
// kClampLeast of |d|, GeometryError names the rib and the feature.
void stop_before_neighbours(const Ribs& ribs, const Trajectory& from, double d,
                            Trajectory& trajectory) {
  trajectory.neighbour_below = from.neighbour_below;
  trajectory.neighbour_above = from.neighbour_above;
  if (d == 0) return;
  for (std::size_t i = 0; i < ribs.ribs.size(); ++i) {
    // The nearer feature on either side limits both sides alike, so that offsets -d and +d stay
    // symmetric about the crest and a grid between them keeps its middle column on the crest.
    const double below = from.u[i] - from.neighbour_below[i];
    const double above = from.neighbour_above[i] - from.u[i];
    const double neighbour = below < above ? from.neighbour_below[i] : from.neighbour_above[i];
    if (!std::isfinite(neighbour)) continue;
    const double clearance = std::abs(neighbour - from.u[i]);
    const double limit = kClampReach * clearance;
    if (std::abs(d) <= 0.5 * limit) continue;
    if (limit < kClampLeast * std::abs(d)) {
      const Vec3 at = ribs.ribs[i].position_at(neighbour);
      throw GeometryError(fmt::format(
          "{}: rib {}: another feature (a bend at u = {:.4g}, at {}) lies {:.4g} from {}, too "
          "close to stop the offset before it (it would keep less than a quarter of |d|); use "
          "|d| <= {:.4g}, or move the backbone along that feature",
          trajectory.criterion, i, neighbour, format_point(at), clearance,
          from.criterion.empty() ? std::string("the trajectory") : from.criterion, 0.5 * limit));
    }
    trajectory.u[i] = from.u[i] + soft_clamp(d, limit);
    trajectory.clamped.push_back(i);
  }
}

// ---------------------------------------------------------------------------------------------
// orthogonal

struct RibLocation {
  std::size_t rib = 0;
  double u = 0;
};

// The nearest rib point of the nearest rib (ties: the lower rib index; Rib::nearest_u breaks
// ties within a rib towards the smaller u).
RibLocation project_seed(const Ribs& ribs, const Vec3& p) {
  RibLocation best;
  double best_distance = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < ribs.ribs.size(); ++i) {
    const double u = ribs.ribs[i].nearest_u(p);
    const double distance = (ribs.ribs[i].position_at(u) - p).norm();
    if (distance < best_distance) {
      best_distance = distance;
      best = {i, u};
    }
  }
  return best;
}

RibLocation seed_location(const Ribs& ribs, const std::variant<Vec3, RibSeed>& seed) {
  if (const Vec3* point = std::get_if<Vec3>(&seed)) {
    if (!std::isfinite((*point)[0]) || !std::isfinite((*point)[1]) || !std::isfinite((*point)[2]))
      throw ArgumentError("seed", "orthogonal: the seed point must be finite");
    return project_seed(ribs, *point);
  }
  const RibSeed& given = std::get<RibSeed>(seed);
  if (given.rib >= ribs.ribs.size())
    throw ArgumentError(
        "seed", fmt::format("orthogonal: seed rib {} does not exist (there are {} ribs)", given.rib,
                            ribs.ribs.size()));
  const Rib& rib = ribs.ribs[given.rib];
  if (!std::isfinite(given.u) || !rib.contains(given.u))
    throw ArgumentError(
        "seed",
        fmt::format(
            "orthogonal: seed u = {:.4g} is not on rib {} (its u range is [{:.4g}, {:.4g}])",
            given.u, given.rib, rib.u_min(), rib.u_max()));
  return {given.rib, given.u};
}

// Whether q lies past the end of the open rib `rib` that its nearest rib point `v` sits on.
bool past_open_end(const Rib& rib, double v, const Vec3& q, double tolerance) {
  if (rib.closed) return false;
  if (v >= rib.u_max())
    return OpenMesh::dot(q - rib.points.back().position, rib.tangent_at(rib.u_max())) > tolerance;
  if (v <= rib.u_min())
    return OpenMesh::dot(q - rib.points.front().position, rib.tangent_at(rib.u_min())) < -tolerance;
  return false;
}

// One step of the orthogonal march: from (rib `from`, u) along g = N x r to the plane of rib
// `to`, then the nearest point of that rib. The sign of g does not matter: the line meets the
// plane at one point.
double orthogonal_step(const Mesh& mesh, const Ribs& ribs, std::size_t from, double u,
                       std::size_t to) {
  const Rib& a = ribs.ribs[from];
  const Rib& b = ribs.ribs[to];
  const Vec3 p = a.position_at(u);
  const Vec3 normal = face_normal(mesh, a.faces[a.segment_at(u)]);
  Vec3 g = OpenMesh::cross(normal, a.tangent_at(u));
  const double g_norm = g.norm();
  const double denominator = g_norm > 0 ? OpenMesh::dot(g / g_norm, b.plane.normal) : 0.0;
  if (std::abs(denominator) < 1e-9)
    throw GeometryError(fmt::format(
        "orthogonal: rib {}: the direction orthogonal to rib {} at u = {:.4g} runs parallel to "
        "rib {}'s plane (or the surface there is degenerate); more stations, closer together, "
        "would help",
        to, from, u, to));
  g /= g_norm;
  const Vec3 q = p - (b.plane.signed_distance(p) / denominator) * g;
  const double v = b.nearest_u(q);
  const double distance = (b.position_at(v) - q).norm();
  if (past_open_end(b, v, q, 1e-9 * ribs.reach)) {
    const RibEnd end = v >= b.u_max() ? b.end : b.start;
    throw GeometryError(fmt::format(
        "orthogonal: rib {}: the trajectory leaves the rib: the step orthogonal to rib {} (from "
        "u = {:.4g}) meets rib {}'s plane at {}, past its end at u = {:.4g} (its u range is "
        "[{:.4g}, {:.4g}], ending at {}); seed the trajectory nearer the backbone{}",
        to, from, u, to, format_point(q), v, b.u_min(), b.u_max(), end_reason(end),
        end == RibEnd::boundary ? "" : " or use a larger reach"));
  }
  if (distance > ribs.reach)
    throw GeometryError(fmt::format(
        "orthogonal: rib {}: the step orthogonal to rib {} (from u = {:.4g}) meets rib {}'s "
        "plane at {}, {:.4g} from the rib (more than the reach {:.4g}); seed the trajectory "
        "nearer the backbone",
        to, from, u, to, format_point(q), distance, ribs.reach));
  return v;
}

// ---------------------------------------------------------------------------------------------
// crest

// A corner of the rib polyline: a distinct rib point with a segment on both sides, and its
// signed turning angle about the rib plane's normal.
struct Corner {
  double u = 0;
  double turning = 0;
};

double signed_turning(const Vec3& in, const Vec3& out, const Vec3& axis) {
  return std::atan2(OpenMesh::dot(OpenMesh::cross(in, out), axis), OpenMesh::dot(in, out));
}

// Corners in u order. Coincident rib points (the plane through a vertex: zero-length segments)
// count once; a closed rib's corners run around the whole loop.
std::vector<Corner> rib_corners(const Rib& rib) {
  const auto& points = rib.points;
  std::vector<std::size_t> distinct;
  const std::size_t count = rib.closed ? points.size() - 1 : points.size();
  for (std::size_t k = 0; k < count; ++k)
    if (distinct.empty() || points[k].position != points[distinct.back()].position)
      distinct.push_back(k);
  if (rib.closed && distinct.size() > 1 &&
      points[distinct.back()].position == points[distinct.front()].position)
    distinct.pop_back();
  const std::size_t m = distinct.size();
  std::vector<Corner> corners;
  if (m < 3) return corners;
  const auto at = [&](std::size_t j) { return points[distinct[j % m]].position; };
  const std::size_t first = rib.closed ? 0 : 1;
  const std::size_t last = rib.closed ? m : m - 1;
  for (std::size_t j = first; j < last; ++j) {
    const Vec3 in = at(j + m - 1) - at(j);
    const Vec3 out = at(j + 1) - at(j);
    corners.push_back({points[distinct[j]].u, signed_turning(-in, out, rib.plane.normal)});
  }
  return corners;
}

struct CrestWindow {
  double low = 0;
  double high = 0;
  std::vector<Corner> corners;  // inside [low, high], u unwrapped, in u order
};

CrestWindow crest_window(const Rib& rib, const std::vector<Corner>& corners, double centre,
                         double half_width) {
  CrestWindow window;
  if (!rib.closed) {
    window.low = std::max(centre - half_width, rib.u_min());
    window.high = std::min(centre + half_width, rib.u_max());
    for (const Corner& corner : corners)
      if (corner.u >= window.low && corner.u <= window.high) window.corners.push_back(corner);
    return window;
  }
  const double perimeter = rib.length();
  const double c = rib.normalize(centre);
  const double w = std::min(half_width, 0.5 * perimeter);
  window.low = c - w;
  window.high = c + w;
  // Half-open [low, high), so a window of the whole loop counts each corner once.
  for (int turn = -1; turn <= 1; ++turn)
    for (const Corner& corner : corners) {
      const double u = corner.u + turn * perimeter;
      if (u >= window.low && u < window.high) window.corners.push_back({u, corner.turning});
    }
  std::sort(window.corners.begin(), window.corners.end(),
            [](const Corner& a, const Corner& b) { return a.u < b.u; });
  return window;
}

double total_turning(const CrestWindow& window) {
  double total = 0;
  for (const Corner& corner : window.corners) total += corner.turning;
  return total;
}

// The accumulated turning G(u): each corner's turning spread uniformly over
// [u_k - spread, u_k + spread] (a step at u_k when spread = 0), so G is piecewise linear with
// knots at u_k +- spread, 0 before the first ramp and the total after the last. Returns the
// midpoint of the first and the last u where G reaches `level`.
double half_turning_point(const CrestWindow& window, double level, double spread) {
  // Knots as (u, slope change); a zero-width ramp is a jump, handled as its own event.
  struct Event {
    double u;
    double slope;  // change of dG/du at u (ramps)
    double jump;   // jump of G at u (steps)
  };
  std::vector<Event> events;
  for (const Corner& corner : window.corners) {
    if (spread > 0) {
      events.push_back({corner.u - spread, corner.turning / (2 * spread), 0});
      events.push_back({corner.u + spread, -corner.turning / (2 * spread), 0});
    } else {
      events.push_back({corner.u, 0, corner.turning});
    }
  }
  std::stable_sort(events.begin(), events.end(),
                   [](const Event& a, const Event& b) { return a.u < b.u; });
  double first = std::numeric_limits<double>::infinity();
  double last = -std::numeric_limits<double>::infinity();
  const auto hit = [&](double u) {
    first = std::min(first, u);
    last = std::max(last, u);
  };
  double g = 0, slope = 0;
  double u = events.empty() ? window.low : events.front().u;
  for (const Event& event : events) {
    // The linear piece [u, event.u] with G from g to g + slope * (event.u - u).
    const double g_end = g + slope * (event.u - u);
    if (g == level) hit(u);
    if (g_end == level) hit(event.u);
    if ((g < level && g_end > level) || (g > level && g_end < level))
      hit(u + (level - g) / (g_end - g) * (event.u - u));
    // Then the event itself: a jump across the level is reached at event.u.
    const double g_after = g_end + event.jump;
    if ((g_end < level && g_after > level) || (g_end > level && g_after < level)) hit(event.u);
    g = g_after;
    slope += event.slope;
    u = event.u;
  }
  if (g == level) hit(u);
  return 0.5 * (first + last);
}

// The default spread: the mean distance between the corners in the window times `factor` (the
// noise of a faceted rib lives at the scale of its segments).
double default_spread(const CrestWindow& window, double factor) {
  if (window.corners.size() < 2) return 0;
  const double span = window.corners.back().u - window.corners.front().u;
  return factor * span / static_cast<double>(window.corners.size() - 1);
}

// A corner turning by less than this fraction of min_turning is planar (to rounding, on a CAD
// tessellation's flat faces).
constexpr double kFlatFraction = 0.01;
// A corner turning by this much or more is a sharp edge, a feature of its own (the usual CAD
// threshold for a sharp dihedral angle).
constexpr double kSharpTurning = 60.0 * M_PI / 180.0;

// The bends of a window: its corners split at the planar stretches (one or more consecutive
// planar corners) that separate two bends. A stretch separates when a corner bounding it is
// sharp (a narrow face between two sharp edges: each edge is its own feature), or when it is
// longer than `separation` (two bends whose default spread ramps would not overlap: G has a
// plateau between them). It does not separate the strips of a faceted blend (a planar corner
// inside a strip, between two corners turning by a few degrees) nor a chamfer-like straddling
// quad of an aliased crease (two corners under 60 degrees). The separating corners belong to
// no bend.
std::vector<CrestWindow> bends_of(const CrestWindow& window, double flat, double separation) {
  std::vector<CrestWindow> bends;
  CrestWindow current;
  std::vector<Corner> planar;  // the planar corners since the last turning one
  const auto close = [&] {
    if (current.corners.empty()) return;
    current.low = current.corners.front().u;
    current.high = current.corners.back().u;
    bends.push_back(std::move(current));
    current = CrestWindow{};
  };
  const auto sharp = [](const Corner& corner) { return std::abs(corner.turning) >= kSharpTurning; };
  for (const Corner& corner : window.corners) {
    if (std::abs(corner.turning) < flat) {
      planar.push_back(corner);
      continue;
    }
    if (!current.corners.empty()) {
      const Corner& last = current.corners.back();
      const bool separated =
          !planar.empty() && (sharp(corner) || sharp(last) || corner.u - last.u > separation);
      if (separated)
        close();
      else
        current.corners.insert(current.corners.end(), planar.begin(), planar.end());
    }
    planar.clear();
    current.corners.push_back(corner);
  }
  close();
  return bends;
}

double distance_to(const CrestWindow& bend, double u) {
  return u < bend.low ? bend.low - u : u > bend.high ? u - bend.high : 0.0;
}

// A neighbouring bend counts as another feature when it turns by at least this fraction of
// the crest's bend (and by min_turning) within a gap's length (concentrated_turning): the
// gentle facets of a curved face beside an edge are no feature a grid would alias.
constexpr double kNeighbourFraction = 0.25;

// A corner turning by less than this fraction of the window's net turning (or half of
// min_turning, if more) is insignificant: the rounding of a nearly planar face, the facet noise
// of a flat stretch between two features.
constexpr double kSignificantFraction = 0.01;
// Two significant corners farther apart than this many mean corner spacings of the window, with
// only insignificant corners (or none: one long segment across a face) between them, lie on two
// bends: a flat stretch that long does not occur inside one bend (an aligned blend has a turning
// corner every strip, two segments apart; a remeshed blend one every segment).
constexpr double kGapSpacings = 3.0;

// The thresholds that split a window (or a whole rib) into bends.
struct BendSplit {
  double flat = 0;         // planar corners (the CAD rule of bends_of)
  double separation = 0;   // planar stretches longer than this separate (bends_of)
  double significant = 0;  // corners turning by less are insignificant
  double gap = 0;          // flat gaps longer than this separate
};

BendSplit bend_split(const CrestWindow& window, double min_turning) {
  const double net = std::abs(total_turning(window));
  BendSplit split;
  split.flat = kFlatFraction * min_turning;
  split.separation = 2 * default_spread(window, default_crest_spread);
  split.significant = std::max(0.5 * min_turning, kSignificantFraction * net);
  split.gap = default_spread(window, kGapSpacings);
  return split;
}

// Splits each bend further at its flat gaps: consecutive significant corners more than
// split.gap apart. The insignificant corners of a gap belong to no bend; a bend without a gap
// is kept as it is (with its leading and trailing insignificant corners).
std::vector<CrestWindow> split_at_gaps(std::vector<CrestWindow> bends, const BendSplit& split) {
  std::vector<CrestWindow> result;
  const auto piece = [&](const CrestWindow& bend, std::size_t begin, std::size_t end) {
    if (end <= begin) return;
    CrestWindow part;
    part.corners.assign(bend.corners.begin() + static_cast<std::ptrdiff_t>(begin),
                        bend.corners.begin() + static_cast<std::ptrdiff_t>(end));
    part.low = bend.corners[begin].u;
    part.high = bend.corners[end - 1].u;
    result.push_back(std::move(part));
  };
  for (CrestWindow& bend : bends) {
    // The gaps: (index of the significant corner before, index of the one after).
    std::vector<std::pair<std::size_t, std::size_t>> gaps;
    std::optional<std::size_t> last;
    for (std::size_t k = 0; k < bend.corners.size(); ++k) {
      if (std::abs(bend.corners[k].turning) < split.significant) continue;
      if (last && bend.corners[k].u - bend.corners[*last].u > split.gap)
        gaps.emplace_back(*last, k);
      last = k;
    }
    // A gap separates two features: both sides turn by a sharp angle or more (two gentle
    // creases a face apart are the facets of one blend; an aliased sharp edge is a run of
    // staircase corners that add up to its angle). The bends are split on the whole rib, so the
    // window cannot cut the other feature short. Accepted from the first gap on, each side
    // summed from the last accepted gap, or to the end of the bend.
    // Or the groups on both sides of the gap (up to the neighbouring gaps) turn the opposite
    // ways, each by a quarter of a sharp angle or more: a concave step beside a convex edge is
    // two features (their turnings cancel in the window's total, which then looked flat:
    // fandisk_remeshed's step x = 0.003 near its corner, reach 0.12), and noise alternating in
    // sign never leaves a flat gap.
    std::vector<std::pair<std::size_t, std::size_t>> accepted;
    std::size_t from = 0;
    const auto signed_turning_of = [&](std::size_t begin, std::size_t end) {
      double sum = 0;
      for (std::size_t k = begin; k < end; ++k) sum += bend.corners[k].turning;
      return sum;
    };
    for (std::size_t g = 0; g < gaps.size(); ++g) {
      const auto [before, after] = gaps[g];
      const double left = std::abs(signed_turning_of(from, before + 1));
      const double right = std::abs(signed_turning_of(after, bend.corners.size()));
      const double left_group = signed_turning_of(g == 0 ? 0 : gaps[g - 1].second, before + 1);
      const double right_group = signed_turning_of(
          after, g + 1 < gaps.size() ? gaps[g + 1].first + 1 : bend.corners.size());
      const bool opposite = left_group * right_group < 0 &&
                            std::abs(left_group) >= kNeighbourFraction * kSharpTurning &&
                            std::abs(right_group) >= kNeighbourFraction * kSharpTurning;
      if ((left >= kSharpTurning && right >= kSharpTurning) || opposite) {
        accepted.emplace_back(before, after);
        from = after;
      }
    }
    gaps = std::move(accepted);
    if (gaps.empty()) {
      result.push_back(std::move(bend));
      continue;
    }
    std::size_t begin = 0;
    for (const auto& [before, after] : gaps) {
      piece(bend, begin, before + 1);
      begin = after;
    }
    piece(bend, begin, bend.corners.size());
  }
  return result;
}

std::vector<CrestWindow> bends_in(const CrestWindow& window, const BendSplit& split) {
  return split_at_gaps(bends_of(window, split.flat, split.separation), split);
}

// The corners of `bend` inside the window (an empty bend when none are).
CrestWindow clipped_to(const CrestWindow& bend, const CrestWindow& window) {
  CrestWindow part;
  for (const Corner& corner : bend.corners)
    if (corner.u >= window.low && corner.u <= window.high) part.corners.push_back(corner);
  if (!part.corners.empty()) {
    part.low = part.corners.front().u;
    part.high = part.corners.back().u;
  }
  return part;
}

struct ChosenBend {
  CrestWindow bend;                        // what the crest is the middle of
  std::optional<std::size_t> whole_index;  // its bend of the whole rib, when the split chose
};

// The bend the crest is the middle of. The whole rib's corners are split into bends (planar
// stretches, flat gaps: a CAD edge with another feature a face's width away), each bend clipped
// to the window; where two or more of them reach into the window, the one nearest the centre
// that turns by at least min_turning inside it (ties: the one turning more); otherwise the
// whole window, as where nothing separates anything (blends, scans). Splitting the whole rib,
// not the window, sees a neighbouring feature whole where the window cuts it.
ChosenBend nearest_bend(const CrestWindow& window, const std::vector<CrestWindow>& whole_bends,
                        double centre, double min_turning) {
  std::vector<std::pair<CrestWindow, std::size_t>> inside;
  for (std::size_t k = 0; k < whole_bends.size(); ++k) {
    CrestWindow part = clipped_to(whole_bends[k], window);
    if (!part.corners.empty()) inside.emplace_back(std::move(part), k);
  }
  if (inside.size() < 2) return {window, std::nullopt};
  const std::pair<CrestWindow, std::size_t>* best = nullptr;
  for (const auto& candidate : inside) {
    const CrestWindow& bend = candidate.first;
    const double turning = std::abs(total_turning(bend));
    if (!(turning >= min_turning)) continue;
    if (best == nullptr || distance_to(bend, centre) < distance_to(best->first, centre) ||
        (distance_to(bend, centre) == distance_to(best->first, centre) &&
         turning > std::abs(total_turning(best->first))))
      best = &candidate;
  }
  if (best == nullptr) return {window, std::nullopt};
  return {best->first, best->second};
}

// The neighbours of an isolated sharp corner (those within the spread) turn by less than this
// fraction of it, each and in sum.
constexpr double kIsolation = 0.25;

// The sharp edge of a bend, if it has one: a corner turning by kSharpTurning or more whose
// neighbours within `reach` turn little (see kIsolation); of several, the nearest the centre.
// A sharp corner next to a curved, faceted face (a concave edge where a cone meets a plate) is
// the crest itself: the half-turning point would be pulled off it by the face's turning within
// the spread. The facet noise of a random blend (alternating turns of up to about 50 degrees
// at close corners) is never isolated: a large turn there has a large neighbour.
std::optional<double> isolated_sharp_corner(const CrestWindow& bend, double centre, double reach) {
  std::optional<double> best;
  const auto& corners = bend.corners;
  for (std::size_t k = 0; k < corners.size(); ++k) {
    const double turning = std::abs(corners[k].turning);
    if (turning < kSharpTurning) continue;
    double sum = 0, largest = 0;
    for (std::size_t j = 0; j < corners.size(); ++j)
      if (j != k && std::abs(corners[j].u - corners[k].u) <= reach) {
        sum += corners[j].turning;
        largest = std::max(largest, std::abs(corners[j].turning));
      }
    if (!(std::abs(sum) < kIsolation * turning && largest < kIsolation * turning)) continue;
    if (!best || std::abs(corners[k].u - centre) < std::abs(*best - centre)) best = corners[k].u;
  }
  return best;
}

// Degrees for a message: rounding-level turning (a flat rib) prints as 0.
std::string format_degrees(double degrees) {
  return degrees < 1e-6 ? std::string("0") : fmt::format("{:.3g}", degrees);
}

struct CrestOnRib {
  double u = 0;
  double below = -std::numeric_limits<double>::infinity();  // Trajectory::neighbour_below
  double above = std::numeric_limits<double>::infinity();   // Trajectory::neighbour_above
};

// The largest |turning| of the corners of a bend within any stretch of u no longer than
// `length`: a feature turns within a short stretch (a sharp edge at one corner, an aliased one
// over its staircase), a faceted curved face a few degrees per facet over its whole width.
double concentrated_turning(const CrestWindow& bend, double length) {
  double best = 0, sum = 0;
  std::size_t begin = 0;
  const auto& corners = bend.corners;
  for (std::size_t end = 0; end < corners.size(); ++end) {
    sum += corners[end].turning;
    while (corners[end].u - corners[begin].u > length) sum -= corners[begin++].turning;
    // The signed sum of a stretch: the largest |sum| over the stretches ending here is not
    // always the one from `begin`, so look at each shorter one too (bends are small).
    double partial = sum;
    for (std::size_t k = begin; k <= end; ++k) {
      best = std::max(best, std::abs(partial));
      partial -= corners[k].turning;
    }
  }
  return best;
}

// The other features of the whole rib: the nearest bend below the crest's own bend of the whole
// rib and the nearest above it that turn by kNeighbourFraction of the crest's bend within a
// gap's length, in the window's u frame (unwrapped around its centre on a closed rib).
void find_neighbours(const std::vector<CrestWindow>& whole_bends, const ChosenBend& chosen,
                     const BendSplit& split, double min_turning, CrestOnRib& result) {
  if (whole_bends.empty()) return;
  std::size_t own = 0;
  if (chosen.whole_index) {
    own = *chosen.whole_index;
  } else {
    for (std::size_t k = 1; k < whole_bends.size(); ++k)
      if (distance_to(whole_bends[k], result.u) < distance_to(whole_bends[own], result.u)) own = k;
  }
  const CrestWindow& bend = whole_bends[own];
  const double least =
      std::max(min_turning, kNeighbourFraction * std::abs(total_turning(chosen.bend)));
  for (std::size_t k = 0; k < whole_bends.size(); ++k) {
    const CrestWindow& other = whole_bends[k];
    if (k == own || !(concentrated_turning(other, split.gap) >= least)) continue;
    // A bend within a gap's length of the crest's own is the rest of its staircase (an aliased
    // edge whose corners a planar corner split), not another feature.
    if (other.high < bend.low - split.gap) result.below = std::max(result.below, other.high);
    if (other.low > bend.high + split.gap) result.above = std::min(result.above, other.low);
  }
}

CrestOnRib crest_on_rib(const Ribs& ribs, std::size_t i, double centre, double half_width,
                        const Crest& crest) {
  const double min_turning_degrees = crest.min_turning_degrees;
  const double min_turning = min_turning_degrees * M_PI / 180.0;
  const Rib& rib = ribs.ribs[i];
  const std::vector<Corner> corners = rib_corners(rib);
  const CrestWindow window = crest_window(rib, corners, centre, half_width);
  // The window's u are unwrapped around the normalised centre on a closed rib.
  const double c = rib.closed ? rib.normalize(centre) : centre;
  const BendSplit split = bend_split(window, min_turning);
  // The whole rib around the window's own centre (a closed rib's u unwrapped as the window's).
  const double everything =
      rib.closed ? 0.5 * rib.length() : std::numeric_limits<double>::infinity();
  const std::vector<CrestWindow> whole_bends =
      window.high > window.low ? bends_in(crest_window(rib, corners, centre, everything), split)
                               : std::vector<CrestWindow>{};
  const ChosenBend chosen = nearest_bend(window, whole_bends, c, min_turning);
  const CrestWindow& bend = chosen.bend;
  // No bend: the window's turning (or, where features of both signs cancel in it, that of its
  // nearest bend) is less than min_turning.
  const double total_degrees = std::abs(total_turning(window)) * 180.0 / M_PI;
  if (!(window.high > window.low) ||
      !(std::abs(total_turning(bend)) * 180.0 / M_PI >= min_turning_degrees))
    throw GeometryError(fmt::format(
        "crest: rib {}: no bend within the search window u in [{:.4g}, {:.4g}]; the backbone is "
        "not near a feature there (the rib turns by {} degrees in the window, less than "
        "min_turning {:.3g})",
        i, window.high > window.low ? window.low : centre - half_width,
        window.high > window.low ? window.high : centre + half_width, format_degrees(total_degrees),
        min_turning_degrees));
  const double spread = crest.spread ? *crest.spread : default_spread(window, default_crest_spread);
  const double neighbourhood = std::max(spread, default_spread(window, default_crest_spread));
  CrestOnRib result;
  if (const auto sharp = isolated_sharp_corner(bend, c, neighbourhood))
    result.u = *sharp;
  else
    result.u = half_turning_point(bend, 0.5 * total_turning(bend), spread);
  find_neighbours(whole_bends, chosen, split, min_turning, result);
  return result;
}

// ---------------------------------------------------------------------------------------------
// through

// The curve sampled finely in arc length: every root of the plane distance in a sampling
// interval shows up as a sign change, unless two roots fall within one interval (a curve
// grazing the plane, which then is no meaningful crossing anyway).
struct CurveSamples {
  std::vector<double> s;
  std::vector<Vec3> positions;
};

CurveSamples sample_curve(const Backbone& curve, std::size_t points) {
  const std::size_t intervals = std::max<std::size_t>(256, 64 * (points - 1));
  CurveSamples samples;
  samples.s.reserve(intervals + 1);
  samples.positions.reserve(intervals + 1);
  for (std::size_t k = 0; k <= intervals; ++k) {
    const double s = curve.length() * (static_cast<double>(k) / static_cast<double>(intervals));
    samples.s.push_back(s);
    samples.positions.push_back(curve.position(s));
  }
  return samples;
}

// Bisection on [a, b] with f(a) and f(b) of different signs (or one of them zero).
Vec3 refine_root(const Backbone& curve, const Plane& plane, double a, double b) {
  double fa = plane.signed_distance(curve.position(a));
  for (int iteration = 0; iteration < 100 && b - a > 0; ++iteration) {
    const double m = 0.5 * (a + b);
    if (m <= a || m >= b) break;
    const double fm = plane.signed_distance(curve.position(m));
    if (fm == 0) return curve.position(m);
    if ((fm < 0) == (fa < 0)) {
      a = m;
      fa = fm;
    } else {
      b = m;
    }
  }
  const Vec3 pa = curve.position(a);
  const Vec3 pb = curve.position(b);
  return std::abs(plane.signed_distance(pa)) <= std::abs(plane.signed_distance(pb)) ? pa : pb;
}

// The curve's crossing of the rib's plane nearest the station, if any.
std::optional<Vec3> plane_crossing(const Backbone& curve, const CurveSamples& samples,
                                   const Rib& rib) {
  std::optional<Vec3> best;
  double best_distance = std::numeric_limits<double>::infinity();
  double f_previous = rib.plane.signed_distance(samples.positions[0]);
  for (std::size_t k = 0; k < samples.s.size(); ++k) {
    const double f = rib.plane.signed_distance(samples.positions[k]);
    std::optional<Vec3> root;
    if (f == 0)
      root = samples.positions[k];
    else if (k > 0 && f_previous != 0 && (f < 0) != (f_previous < 0))
      root = refine_root(curve, rib.plane, samples.s[k - 1], samples.s[k]);
    f_previous = f;
    if (!root) continue;
    const double distance = (*root - rib.station).norm();
    if (distance < best_distance) {
      best_distance = distance;
      best = root;
    }
  }
  return best;
}

}  // namespace

// ---------------------------------------------------------------------------------------------

Vec3 trajectory_point(const Ribs& ribs, const Trajectory& trajectory, std::size_t i) {
  check_rib_count(ribs, trajectory, "trajectory_point");
  if (i >= ribs.ribs.size())
    throw ArgumentError(
        "i", fmt::format("trajectory_point: rib {} does not exist (there are {} ribs)", i,
                         ribs.ribs.size()));
  return ribs.ribs[i].position_at(trajectory.u[i]);
}

std::vector<Vec3> trajectory_points(const Ribs& ribs, const Trajectory& trajectory) {
  check_rib_count(ribs, trajectory, "trajectory_points");
  std::vector<Vec3> points;
  points.reserve(ribs.ribs.size());
  for (std::size_t i = 0; i < ribs.ribs.size(); ++i)
    points.push_back(ribs.ribs[i].position_at(trajectory.u[i]));
  return points;
}

SurfacePoint trajectory_surface_point(const Mesh& mesh, const Ribs& ribs,
                                      const Trajectory& trajectory, std::size_t i) {
  check_rib_count(ribs, trajectory, "trajectory_surface_point");
  if (i >= ribs.ribs.size())
    throw ArgumentError(
        "i", fmt::format("trajectory_surface_point: rib {} does not exist (there are {} ribs)", i,
                         ribs.ribs.size()));
  return surface_point_at(mesh, ribs.ribs[i], trajectory.u[i]);
}

Trajectory offset_trajectory(const Ribs& ribs, const Offset& offset) {
  if (!std::isfinite(offset.distance))
    throw ArgumentError("distance", "offset: the distance must be finite");
  if (offset.from) check_rib_count(ribs, *offset.from, "offset");
  const std::size_t n = ribs.ribs.size();
  const std::vector<double> base = offset.from ? offset.from->u : std::vector<double>(n, 0.0);
  Trajectory trajectory;
  trajectory.criterion = offset_name(offset);
  trajectory.u.resize(n);
  for (std::size_t i = 0; i < n; ++i) trajectory.u[i] = base[i] + offset.distance;
  if (offset.from && offset.from->neighbour_below.size() == n &&
      offset.from->neighbour_above.size() == n)
    stop_before_neighbours(ribs, *offset.from, offset.distance, trajectory);
  for (std::size_t i = 0; i < n; ++i)
    if (!ribs.ribs[i].contains(trajectory.u[i]))
      throw_off_rib(ribs, base, trajectory.criterion, i, trajectory.u[i]);
  return trajectory;
}

Trajectory orthogonal_trajectory(const Mesh& mesh, const Ribs& ribs, const Orthogonal& orthogonal) {
  if (ribs.ribs.empty()) throw ArgumentError("ribs", "orthogonal: there are no ribs");
  const RibLocation seed = seed_location(ribs, orthogonal.seed);
  Trajectory trajectory;
  trajectory.criterion = "orthogonal";
  trajectory.u.assign(ribs.ribs.size(), 0.0);
  trajectory.u[seed.rib] = seed.u;
  const std::size_t n = ribs.ribs.size();
  if (ribs.loop) {
    // Round a loop: half the ribs marched forward from the seed, the rest backward, wrapping;
    // the two marches meet opposite the seed.
    const std::size_t ahead = n / 2;
    for (std::size_t k = 1; k <= ahead; ++k) {
      const std::size_t from = (seed.rib + k - 1) % n, to = (seed.rib + k) % n;
      trajectory.u[to] = orthogonal_step(mesh, ribs, from, trajectory.u[from], to);
    }
    for (std::size_t k = 1; k < n - ahead; ++k) {
      const std::size_t from = (seed.rib + n - k + 1) % n, to = (seed.rib + n - k) % n;
      trajectory.u[to] = orthogonal_step(mesh, ribs, from, trajectory.u[from], to);
    }
    return trajectory;
  }
  for (std::size_t i = seed.rib + 1; i < n; ++i)
    trajectory.u[i] = orthogonal_step(mesh, ribs, i - 1, trajectory.u[i - 1], i);
  for (std::size_t i = seed.rib; i-- > 0;)
    trajectory.u[i] = orthogonal_step(mesh, ribs, i + 1, trajectory.u[i + 1], i);
  return trajectory;
}

void check_criterion(const Crest& crest) {
  if (!std::isfinite(crest.window) || crest.window < 0)
    throw ArgumentError(
        "window",
        fmt::format("crest: the window must be >= 0 (0: the default), got {:.4g}", crest.window));
  if (!std::isfinite(crest.min_turning_degrees) || crest.min_turning_degrees < 0)
    throw ArgumentError("min_turning",
                        fmt::format("crest: min_turning must be >= 0 degrees, got {:.4g}",
                                    crest.min_turning_degrees));
  if (crest.spread && (!std::isfinite(*crest.spread) || *crest.spread < 0))
    throw ArgumentError("spread",
                        fmt::format("crest: spread must be >= 0, got {:.4g}", *crest.spread));
}

Trajectory crest_trajectory(const Ribs& ribs, const Crest& crest, Trajectory* partial) {
  check_criterion(crest);
  const double half_width = crest.window > 0 ? crest.window : default_crest_window * ribs.reach;
  Trajectory trajectory;
  trajectory.criterion = "crest()";
  trajectory.u.reserve(ribs.ribs.size());
  double centre = 0;
  for (std::size_t i = 0; i < ribs.ribs.size(); ++i) {
    CrestOnRib found;
    try {
      found = crest_on_rib(ribs, i, centre, half_width, crest);
    } catch (const GeometryError&) {
      if (partial != nullptr) *partial = trajectory;  // the crests of ribs 0 .. i - 1
      throw;
    }
    centre = found.u;
    trajectory.u.push_back(found.u);
    trajectory.neighbour_below.push_back(found.below);
    trajectory.neighbour_above.push_back(found.above);
  }
  return trajectory;
}

void check_criterion(const Through& through) {
  if (through.points.size() < 2)
    throw ArgumentError(
        "points", fmt::format("through: needs at least 2 points (got {})", through.points.size()));
}

Trajectory through_trajectory(const Ribs& ribs, const Through& through) {
  check_criterion(through);
  // Round a loop of ribs the curve is closed too (at least 3 points).
  if (ribs.loop && through.points.size() < 3)
    throw GeometryError(fmt::format(
        "through: the ribs go round a closed backbone, so the curve through the points is closed "
        "too and needs at least 3 points all round the loop (got {})",
        through.points.size()));
  BackboneOptions curve_options;
  curve_options.closed = ribs.loop;
  const Backbone curve = [&] {
    try {
      return make_backbone(through.points, curve_options);
    } catch (const GeometryError& error) {
      if (!ribs.loop) throw;
      throw GeometryError(fmt::format("through (round the loop of ribs): {}", error.what()));
    }
  }();
  const CurveSamples samples = sample_curve(curve, through.points.size());
  Trajectory trajectory;
  trajectory.criterion = fmt::format("through({} points)", through.points.size());
  trajectory.u.reserve(ribs.ribs.size());
  for (std::size_t i = 0; i < ribs.ribs.size(); ++i) {
    const Rib& rib = ribs.ribs[i];
    const std::optional<Vec3> crossing = plane_crossing(curve, samples, rib);
    if (!crossing)
      throw GeometryError(fmt::format(
          "through: rib {}: the curve through the {} points (from {} to {}) does not meet the "
          "rib's plane; add points beyond rib {}",
          i, through.points.size(), format_point(through.points.front()),
          format_point(through.points.back()), i));
    const double u = rib.nearest_u(*crossing);
    const double distance = (rib.position_at(u) - *crossing).norm();
    if (distance > ribs.reach)
      throw GeometryError(fmt::format(
          "through: rib {}: the curve meets the rib's plane at {}, {:.4g} from the rib (more "
          "than the reach {:.4g}); pick the points near the surface",
          i, format_point(*crossing), distance, ribs.reach));
    trajectory.u.push_back(u);
  }
  return trajectory;
}

std::string clamped_message(const Trajectory& trajectory) {
  const std::vector<std::size_t>& ribs = trajectory.clamped;
  std::string list;
  for (std::size_t k = 0; k < ribs.size();) {
    std::size_t end = k;
    while (end + 1 < ribs.size() && ribs[end + 1] == ribs[end] + 1) ++end;
    if (!list.empty()) list += ", ";
    list += end == k ? fmt::format("{}", ribs[k]) : fmt::format("{}-{}", ribs[k], ribs[end]);
    k = end + 1;
  }
  return fmt::format(
      "{}: stopped before another feature beside it on {} rib{} ({}), which makes the grid "
      "narrower there",
      trajectory.criterion, ribs.size(), ribs.size() == 1 ? "" : "s", list);
}

Trajectory trajectory(const Mesh& mesh, const Ribs& ribs, const Criterion& criterion) {
  struct Dispatch {
    const Mesh& mesh;
    const Ribs& ribs;
    Trajectory operator()(const Offset& c) const { return offset_trajectory(ribs, c); }
    Trajectory operator()(const Orthogonal& c) const {
      return orthogonal_trajectory(mesh, ribs, c);
    }
    Trajectory operator()(const Crest& c) const { return crest_trajectory(ribs, c); }
    Trajectory operator()(const Through& c) const { return through_trajectory(ribs, c); }
  };
  return std::visit(Dispatch{mesh, ribs}, criterion);
}

}  // namespace fishbone::geom
