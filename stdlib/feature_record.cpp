// Detected features as language values, text and an editable repair script (feature_record.h).
#include "stdlib/feature_record.h"

#include "geom/mesh/number_format.h"
#include "stdlib/builtin_support.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include <fmt/format.h>

namespace fishbone::stdlib {

namespace {

double finite_or(double value, double cap) {
  return std::isfinite(value) ? value : cap;
}

lang::Record end_record(const geom::FeatureEnd& end) {
  lang::List meets;
  for (int other : end.meets) meets.emplace_back(other);
  return {{"corner", end.corner},
          {"point", point_value(end.point)},
          {"meets", lang::Value::list(std::move(meets))},
          {"mitre", point_value(end.mitre)}};
}

// The unit direction in which feature f leaves its end nearest to `corner`: towards its first
// polyline point at least `away` from that end (or its other end).
geom::Vec3 leaving(const geom::Feature& f, const geom::Vec3& corner, double away) {
  const bool from_start = (f.points.front() - corner).norm() <= (f.points.back() - corner).norm();
  const geom::Vec3 end = from_start ? f.points.front() : f.points.back();
  geom::Vec3 direction = (from_start ? f.points.back() : f.points.front()) - end;
  for (std::size_t k = 1; k < f.points.size(); ++k) {
    const geom::Vec3 p = f.points[from_start ? k : f.points.size() - 1 - k];
    if ((p - end).norm() >= away) {
      direction = p - end;
      break;
    }
  }
  const double length = direction.norm();
  return length > 0 ? direction / length : direction;
}

// How far from a corner end the backbone stops: a grid's half-width w, and where another
// feature leaves the corner at an angle a below 90 degrees to this one, the distance
// 2 w / tan(a) beyond which a rib of reach 2 w (stdlib/repair.fish) no longer reaches it; at
// most a third of the feature.
double corner_trim(const geom::Feature& f, const geom::FeatureEnd& end,
                   const std::vector<geom::Feature>& all) {
  double trim = f.width;
  if (!end.corner) return trim;
  // A join to the corner that turns off the feature's line (a corner point off it, where the
  // feature runs into a slanted face) is trimmed whole, and the half-width beyond it.
  const bool at_start = &end == &f.start;
  const std::size_t n = f.points.size();
  if (n >= 3) {
    const geom::Vec3 a = at_start ? f.points[0] : f.points[n - 1];
    const geom::Vec3 b = at_start ? f.points[1] : f.points[n - 2];
    const geom::Vec3 c = at_start ? f.points[2] : f.points[n - 3];
    const double join = (b - a).norm(), before = (c - b).norm();
    if (join > 0 && before > 0 &&
        OpenMesh::dot(b - a, c - b) < std::cos(20 * std::numbers::pi / 180) * join * before)
      trim += join;
  }
  const geom::Vec3 own = leaving(f, end.point, 2 * f.width);
  for (int other : end.meets) {
    if (other < 0 || static_cast<std::size_t>(other) >= all.size()) continue;
    const geom::Vec3 theirs = leaving(all[other], end.point, 2 * f.width);
    const double cosine = OpenMesh::dot(own, theirs);
    if (cosine <= 0) continue;
    const double sine = std::sqrt(std::max(0.0, 1 - cosine * cosine));
    trim = std::max(trim, sine > 0 ? 2 * f.width * cosine / sine : f.length);
  }
  return std::min(trim, f.length / 3);
}

// The points a backbone should run through: the polyline less a grid's half-width at each end
// (next to a corner a grid would run into the other feature's faces, and further where another
// feature leaves the corner at an acute angle: corner_trim; at a free end the feature fades
// out: docs/features.md, "Ends").
// With `to_corners`, the feature's `to_corners` instead, not trimmed at its mitred ends.
std::vector<geom::Vec3> backbone_points(const geom::Feature& f,
                                        const std::vector<geom::Feature>& all,
                                        bool to_corners = false) {
  if (f.closed) return f.points;
  const bool mitred[2] = {to_corners && f.start.mitre != geom::Vec3(0, 0, 0),
                          to_corners && f.end.mitre != geom::Vec3(0, 0, 0)};
  std::vector<geom::Vec3> points = to_corners && !f.to_corners.empty() ? f.to_corners : f.points;
  const double start_trim = mitred[0] ? 0 : corner_trim(f, f.start, all);
  const double end_trim = mitred[1] ? 0 : corner_trim(f, f.end, all);
  const auto trim = [&](bool at_start) {
    double left = at_start ? start_trim : end_trim;
    while (points.size() > 2 && left > 0) {
      const geom::Vec3 a = at_start ? points[0] : points[points.size() - 1];
      const geom::Vec3 b = at_start ? points[1] : points[points.size() - 2];
      const double length = (b - a).norm();
      if (length > left) {
        const geom::Vec3 cut = a + (left / length) * (b - a);
        (at_start ? points.front() : points.back()) = cut;
        return;
      }
      left -= length;
      if (at_start)
        points.erase(points.begin());
      else
        points.pop_back();
    }
  };
  trim(true);
  trim(false);
  return points;
}

}  // namespace

bool mitred(const geom::Feature& f) {
  return f.start.mitre != geom::Vec3(0, 0, 0) || f.end.mitre != geom::Vec3(0, 0, 0);
}

bool free_ended(const geom::Feature& f) {
  return !f.closed && (!f.start.corner || !f.end.corner);
}

lang::Value features_value(const std::vector<geom::Feature>& features, double size) {
  lang::List list;
  for (std::size_t i = 0; i < features.size(); ++i) {
    const geom::Feature& f = features[i];
    lang::List points;
    for (const geom::Vec3& p : f.points) points.push_back(point_value(p));
    lang::List through;
    for (const geom::Vec3& p : backbone_points(f, features)) through.push_back(point_value(p));
    lang::List to_corners;
    for (const geom::Vec3& p : backbone_points(f, features, true))
      to_corners.push_back(point_value(p));
    list.push_back(lang::Value::record({{"index", static_cast<double>(i)},
                                        {"kind", geom::feature_kind_name(f.kind)},
                                        {"points", lang::Value::list(std::move(points))},
                                        {"through", lang::Value::list(std::move(through))},
                                        {"to_corners", lang::Value::list(std::move(to_corners))},
                                        {"closed", f.closed},
                                        {"length", f.length},
                                        {"angle", f.angle},
                                        {"convex", f.convex},
                                        {"radius", f.radius},
                                        {"residual", f.residual},
                                        {"start", lang::Value::record(end_record(f.start))},
                                        {"end", lang::Value::record(end_record(f.end))},
                                        {"room_left", finite_or(f.room_left, size)},
                                        {"room_right", finite_or(f.room_right, size)},
                                        {"spacing", f.spacing},
                                        {"width", f.width},
                                        {"score", f.score}}));
  }
  return lang::Value::list(std::move(list));
}

std::string features_text(const std::vector<geom::Feature>& features) {
  std::string text =
      fmt::format("{} feature{}\n", features.size(), features.size() == 1 ? "" : "s");
  if (features.empty()) return text;
  text += "   #  kind    length   angle  radius  ends            room (left right)  width\n";
  for (std::size_t i = 0; i < features.size(); ++i) {
    const geom::Feature& f = features[i];
    const auto end_name = [](const geom::FeatureEnd& end) {
      return end.corner ? std::string("corner") : std::string("free");
    };
    const std::string ends = f.closed ? "closed" : end_name(f.start) + "-" + end_name(f.end);
    const auto room = [](double r) {
      return std::isfinite(r) ? fmt::format("{:.4g}", r) : std::string("-");
    };
    text += fmt::format(
        "{:>4}  {:<6} {:>7.4g} {:>7.1f} {:>7} {:<15} {:>8} {:>8}   {:>7.3g}\n", i,
        geom::feature_kind_name(f.kind), f.length, f.angle,
        f.kind == geom::FeatureKind::blend ? fmt::format("{:.3g}", f.radius) : std::string("-"),
        ends, room(f.room_left), room(f.room_right), f.width);
  }
  return text;
}

std::string repair_script(const std::string& mesh_path, const std::string& arguments,
                          const std::vector<geom::Feature>& features,
                          const std::map<std::size_t, FallbackRepair>& fallbacks,
                          const std::string& corners_error) {
  std::string text = fmt::format(
      "#!fishbone\n"
      "# Repairs the {} features fishbone found on {} (`fishbone features --fish`).\n"
      "# One binding per feature, each stitched into the result of the one before: change\n"
      "# `sharpen` to `anti_alias(m, f)` or `blend(m, f, radius)` where a feature should stay\n"
      "# smooth, or give a grid half-width (`sharpen(m, f, width = 0.02)`); replay with\n"
      "# `fishbone run` (stdlib/repair.fish; docs/features.md).\n"
      "{}"
      "use \"repair\"\n\n"
      "part  = load(\"{}\")\n"
      "found = features(part{})\n\n",
      features.size(), std::filesystem::path(mesh_path).filename().string(),
      mesh_path.rfind("..", 0) == 0 || std::filesystem::path(mesh_path).is_absolute()
          ? "# The mesh lies outside this script's folder: run it with --allow-path FOLDER (the "
            "mesh's).\n"
          : "",
      mesh_path, arguments);
  std::string previous = "part";
  for (std::size_t i = 0; i < features.size(); ++i) {
    const geom::Feature& f = features[i];
    const std::string name = fmt::format("repaired_{}", i);
    const std::string how = f.kind == geom::FeatureKind::crease ? "sharpen" : "anti_alias";
    const auto fallback = fallbacks.find(i);
    const Fallback kind = fallback == fallbacks.end() ? Fallback::skipped : fallback->second.how;
    // Mitred where the feature has a mitred end, unless that failed (stdlib/repair.fish).
    std::string options = mitred(f) ? ", mitred = true" : "";
    // Up to its free ends, unless that failed (free_ends_trimmed) or another fallback is used.
    if (free_ended(f) && fallback == fallbacks.end()) options += ", free_ends = true";
    if (fallback != fallbacks.end() && (kind == Fallback::narrower || kind == Fallback::narrowest))
      options += fmt::format(
          ", width = {} * found[{}].width",
          geom::format_number(kind == Fallback::narrower ? narrower_width : narrowest_width), i);
    if (fallback != fallbacks.end() && kind == Fallback::short_of_corners) options = "";
    if (fallback != fallbacks.end() && kind == Fallback::tangents_outside)
      options += fmt::format(", inner = {}", geom::format_number(outer_inner));
    const std::string line = fmt::format(
        "{} = {}({}, found[{}]{})   # {}, length {:.4g}, angle {:.1f}{}\n", name, how, previous, i,
        options, geom::feature_kind_name(f.kind), f.length, f.angle,
        f.kind == geom::FeatureKind::blend ? fmt::format(", radius {:.3g}", f.radius) : "");
    if (fallback == fallbacks.end())
      text += line;
    else if (kind == Fallback::free_ends_trimmed)
      text += fmt::format(
          "# Stopping a half-width short of its free ends: up to them it failed when fishbone\n"
          "# wrote this script ({}).\n{}",
          fallback->second.why, line);
    else if (kind == Fallback::tangents_outside)
      text += fmt::format(
          "# Its middle rebuilt from tangents read farther out: with the default `inner` it\n"
          "# failed when fishbone wrote this script ({}).\n{}",
          fallback->second.why, line);
    else if (kind == Fallback::narrower || kind == Fallback::narrowest)
      text += fmt::format(
          "# On a narrower grid: at its own half-width, with mitred corner ends{}, it failed when\n"
          "# fishbone wrote this script ({}).\n{}",
          free_ended(f) ? " (and up to its free ends)" : "", fallback->second.why, line);
    else if (kind == Fallback::short_of_corners)
      text += fmt::format(
          "# Repaired short of its corners: with mitred corner ends{} it failed when\n"
          "# fishbone wrote this script ({}).\n{}",
          free_ended(f) ? " (and up to its free ends)" : "", fallback->second.why, line);
    else
      text += fmt::format(
          "# Skipped: the repair of feature {} failed when fishbone wrote this script ({}).\n"
          "# Give it a width or a different repair and uncomment the line to try it.\n"
          "# {}{} = {}\n",
          i, fallback->second.why, line, name, previous);
    previous = name;
  }
  // The corner points rebuilt from the sharpened sides, where features meet at corners.
  const bool corners = std::any_of(features.begin(), features.end(), [](const geom::Feature& f) {
    return !f.closed && (f.start.corner || f.end.corner);
  });
  if (corners) {
    const std::string line = fmt::format("repaired = sharpen_corners({}, found)\n", previous);
    text += "\n# The corner points rebuilt from the sharpened sides (docs/corners.md).\n";
    if (corners_error.empty())
      text += line;
    else
      text += fmt::format(
          "# Skipped: it failed when fishbone wrote this script ({}).\n# {}repaired = {}\n",
          corners_error, line, previous);
    previous = "repaired";
  }
  const std::string stem = std::filesystem::path(mesh_path).stem().string();
  text += fmt::format("\nsave {} to \"{}_repaired.off\"\n", previous, stem);
  text += fmt::format("report noise(part), noise({})\n", previous);
  return text;
}

}  // namespace fishbone::stdlib
