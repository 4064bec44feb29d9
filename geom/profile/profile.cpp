// Profile specs, their validation, the rib plane mapping and the dispatch between the closed
// forms and the general Newton solver (paper section 5).

#include "geom/profile/profile.h"

#include <cmath>
#include <map>
#include <optional>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "geom/mesh/errors.h"
#include "geom/profile/profile_internal.h"

namespace fishbone::geom {

using namespace profile_detail;

// ---------------------------------------------------------------------------------------------
// Rib plane.

namespace {

bool unit(const Vec3& v) {
  return std::abs(v.norm() - 1.0) <= 1e-9;
}

}  // namespace

RibPlane rib_plane(const Vec3& origin, const Vec3& axis_u, const Vec3& axis_v) {
  if (!unit(axis_u) || !unit(axis_v) || std::abs(axis_u.dot(axis_v)) > 1e-9) {
    throw ArgumentError("axis_u", "rib plane: the two in-plane axes must be unit and orthogonal");
  }
  return RibPlane{origin, axis_u, axis_v};
}

RibPlane rib_plane_from_normal(const Vec3& origin, const Vec3& normal, const Vec3& in_plane_hint) {
  double length = normal.norm();
  if (!(length > 0) || !std::isfinite(length)) {
    throw ArgumentError("normal", "rib plane: the normal must be a non-zero finite vector");
  }
  Vec3 n = normal / length;
  Vec3 u = in_plane_hint - in_plane_hint.dot(n) * n;
  double u_length = u.norm();
  if (!(u_length > 1e-9 * in_plane_hint.norm())) {
    throw ArgumentError("in_plane_hint",
                        "rib plane: the in-plane hint is (nearly) parallel to the normal");
  }
  u /= u_length;
  return RibPlane{origin, u, OpenMesh::cross(n, u)};
}

Vec2 to_plane_point(const RibPlane& plane, const Vec3& point) {
  Vec3 offset = point - plane.origin;
  return Vec2(offset.dot(plane.axis_u), offset.dot(plane.axis_v));
}

Vec2 to_plane_direction(const RibPlane& plane, const Vec3& direction) {
  return Vec2(direction.dot(plane.axis_u), direction.dot(plane.axis_v));
}

Vec3 to_space_point(const RibPlane& plane, const Vec2& point) {
  return plane.origin + (point[0] * plane.axis_u + point[1] * plane.axis_v);
}

Vec3 to_space_direction(const RibPlane& plane, const Vec2& direction) {
  return direction[0] * plane.axis_u + direction[1] * plane.axis_v;
}

std::vector<Vec3> to_space_points(const RibPlane& plane, std::span<const Vec2> points) {
  std::vector<Vec3> result;
  result.reserve(points.size());
  for (const Vec2& point : points) result.push_back(to_space_point(plane, point));
  return result;
}

namespace {

Vec2 in_plane_unit(const RibPlane& plane, const Vec3& direction, const char* which) {
  Vec2 projected = to_plane_direction(plane, direction);
  double length = projected.norm();
  if (!(length > 1e-9 * direction.norm())) {
    throw GeometryError(fmt::format(
        "the {} tangent is (almost) perpendicular to the rib plane: it has no direction in it",
        which));
  }
  return projected / length;
}

}  // namespace

HermiteProblem hermite_problem(const RibPlane& plane, const Vec3& start,
                               const Vec3& start_direction, const Vec3& end,
                               const Vec3& end_direction) {
  return HermiteProblem{to_plane_point(plane, start),
                        in_plane_unit(plane, start_direction, "start"), to_plane_point(plane, end),
                        in_plane_unit(plane, end_direction, "end")};
}

double corner_turn(const HermiteProblem& problem) {
  return std::atan2(cross(problem.start_direction, problem.end_direction),
                    dot(problem.start_direction, problem.end_direction));
}

// ---------------------------------------------------------------------------------------------
// Specs.

Parameter Parameter::fixed(double value) {
  return Parameter{false, value, {}};
}
Parameter Parameter::free(std::string link) {
  return Parameter{true, 0, std::move(link)};
}

ElementSpec line_element() {
  return line_element(Parameter::free());
}
ElementSpec line_element(double length) {
  return line_element(Parameter::fixed(length));
}
ElementSpec line_element(Parameter length) {
  ElementSpec spec;
  spec.kind = ElementKind::line;
  spec.length = std::move(length);
  return spec;
}
ElementSpec arc_element(double radius) {
  return arc_element(Parameter::fixed(radius), Parameter::free());
}
ElementSpec arc_element(double radius, double turn_degrees) {
  return arc_element(Parameter::fixed(radius), Parameter::fixed(turn_degrees));
}
ElementSpec arc_element(Parameter radius, Parameter turn_degrees) {
  ElementSpec spec;
  spec.kind = ElementKind::arc;
  spec.radius = std::move(radius);
  spec.turn_degrees = std::move(turn_degrees);
  return spec;
}

namespace profile_detail {

std::string number(double value) {
  return fmt::format("{:.6g}", value);
}

namespace {

// What is wrong with a fixed parameter ("its radius must be >= 0 (got -1)"), if anything.
std::optional<std::string> fixed_problem(double value, const char* what, UnknownKind kind) {
  if (!std::isfinite(value)) return fmt::format("its {} is not a finite number", what);
  if (kind == UnknownKind::scale && value < 0)
    return fmt::format("its {} must be >= 0 (got {})", what, number(value));
  return std::nullopt;
}

// Assigns unknown indices to the free parameters of a profile, one parameter at a time.
class LayoutBuilder {
 public:
  explicit LayoutBuilder(const Profile& profile) : profile_(profile) {}

  int add(const Parameter& parameter, std::size_t element, const char* what, UnknownKind kind) {
    if (!parameter.is_free) {
      check_fixed(parameter.value, element, what, kind);
      return -1;
    }
    if (!parameter.link.empty()) {
      auto found = links_.find(parameter.link);
      if (found != links_.end()) {
        if (layout_.kinds[static_cast<std::size_t>(found->second)] != kind) {
          fail(element,
               fmt::format("link '{}' ties a length or radius to a turn angle", parameter.link));
        }
        return found->second;
      }
    }
    int index = static_cast<int>(layout_.kinds.size());
    layout_.kinds.push_back(kind);
    if (!parameter.link.empty()) links_.emplace(parameter.link, index);
    return index;
  }

  UnknownLayout finish() {
    std::size_t count = layout_.kinds.size();
    if (count != 3) {
      throw ArgumentError("elements",
                          fmt::format("{}: a profile needs exactly 3 free parameters (the Hermite "
                                      "conditions are 3 equations: "
                                      "end point x, y and end direction), this one has {}",
                                      profile_.name, count));
    }
    bool has_turn = false;
    for (UnknownKind kind : layout_.kinds) has_turn = has_turn || kind == UnknownKind::turn;
    if (!has_turn) {
      throw ArgumentError(
          "elements",
          fmt::format(
              "{}: a profile needs a free turn angle, or it cannot follow the corner's turning",
              profile_.name));
    }
    return std::move(layout_);
  }

  UnknownLayout& layout() { return layout_; }

 private:
  void check_fixed(double value, std::size_t element, const char* what, UnknownKind kind) const {
    if (const auto problem = fixed_problem(value, what, kind)) fail(element, *problem);
  }

  [[noreturn]] void fail(std::size_t element, const std::string& message) const {
    const ElementSpec& spec = profile_.elements[element];
    throw ArgumentError("elements",
                        fmt::format("{}: element {} ({}): {}", profile_.name, element + 1,
                                    spec.kind == ElementKind::line ? "line" : "arc", message));
  }

  const Profile& profile_;
  UnknownLayout layout_;
  std::map<std::string, int> links_;
};

}  // namespace

UnknownLayout layout_unknowns(const Profile& profile) {
  if (profile.elements.empty()) {
    throw ArgumentError("elements", profile.name + ": a profile needs at least one element");
  }
  LayoutBuilder builder(profile);
  for (std::size_t i = 0; i < profile.elements.size(); ++i) {
    const ElementSpec& spec = profile.elements[i];
    bool line = spec.kind == ElementKind::line;
    int length = line ? builder.add(spec.length, i, "length", UnknownKind::scale) : -1;
    int radius = line ? -1 : builder.add(spec.radius, i, "radius", UnknownKind::scale);
    int turn = line ? -1 : builder.add(spec.turn_degrees, i, "turn angle", UnknownKind::turn);
    builder.layout().length.push_back(length);
    builder.layout().radius.push_back(radius);
    builder.layout().turn.push_back(turn);
  }
  return builder.finish();
}

}  // namespace profile_detail

void check_element(const ElementSpec& element) {
  const auto check = [&](const Parameter& parameter, const char* name, const char* what,
                         UnknownKind kind) {
    if (parameter.is_free) return;
    if (const auto problem = fixed_problem(parameter.value, what, kind))
      throw ArgumentError(
          name, fmt::format("{} element: {}", element.kind == ElementKind::line ? "line" : "arc",
                            *problem));
  };
  if (element.kind == ElementKind::line) {
    check(element.length, "length", "length", UnknownKind::scale);
  } else {
    check(element.radius, "radius", "radius", UnknownKind::scale);
    check(element.turn_degrees, "turn", "turn angle", UnknownKind::turn);
  }
}

Profile make_profile(std::vector<ElementSpec> elements, std::string name) {
  Profile profile{std::move(name), std::move(elements)};
  layout_unknowns(profile);
  return profile;
}

namespace {

void check_non_negative(double value, const char* parameter, const char* what) {
  if (!std::isfinite(value) || value < 0) {
    throw ArgumentError(
        parameter, fmt::format("{} must be a finite number >= 0 (got {})", what, number(value)));
  }
}

}  // namespace

Profile fillet(double radius) {
  check_non_negative(radius, "radius", "fillet radius");
  return make_profile({line_element(), arc_element(radius), line_element()}, "fillet");
}

Profile sharp() {
  return make_profile({line_element(), arc_element(0.0), line_element()}, "sharp");
}

Profile with_sides(Profile profile, SideShape first, SideShape last) {
  if (first == SideShape::curved || last == SideShape::curved) {
    const std::vector<ElementSpec>& e = profile.elements;
    const bool sharp_structure =
        e.size() == 3 && e[0].kind == ElementKind::line && e[0].length.is_free &&
        e[1].kind == ElementKind::arc && !e[1].radius.is_free && e[1].radius.value == 0 &&
        e[1].turn_degrees.is_free && e[2].kind == ElementKind::line && e[2].length.is_free;
    if (!sharp_structure)
      throw ArgumentError(
          "sides",
          fmt::format("{}: curved sides are for sharp()'s structure only (a free line, a corner "
                      "arc(0) with a free turn, a free line); use straight sides for this profile",
                      profile.name));
  }
  profile.first_side = first;
  profile.last_side = last;
  return profile;
}

bool has_curved_side(const Profile& profile) {
  return profile.first_side == SideShape::curved || profile.last_side == SideShape::curved;
}

Profile chamfer(double width) {
  check_non_negative(width, "width", "chamfer width");
  Parameter side = Parameter::free("corner");
  return make_profile({line_element(), arc_element(Parameter::fixed(0), side), line_element(width),
                       arc_element(Parameter::fixed(0), side), line_element()},
                      "chamfer");
}

Profile three_arc(double r1, double r2, double angle_degrees) {
  check_non_negative(r1, "r1", "three_arc r1");
  check_non_negative(r2, "r2", "three_arc r2");
  if (!(angle_degrees >= 0 && angle_degrees < 180)) {
    throw ArgumentError("angle_degrees",
                        fmt::format("three_arc opening angle must be in [0, 180) degrees (got {})",
                                    number(angle_degrees)));
  }
  Parameter side = Parameter::free("side");
  return make_profile(
      {line_element(), arc_element(Parameter::fixed(r1), side), arc_element(r2, angle_degrees),
       arc_element(Parameter::fixed(r1), side), line_element()},
      "three_arc");
}

// ---------------------------------------------------------------------------------------------
// Solving.

namespace {

// The closed forms a profile's element structure matches, whatever built it.
enum class Form { general, fillet, chamfer, three_arc };

struct Recognised {
  Form form = Form::general;
  double a = 0;  // fillet radius, chamfer width, three_arc r1
  double b = 0;  // three_arc r2
  double c = 0;  // three_arc opening angle (degrees)
};

bool free_line(const ElementSpec& spec) {
  return spec.kind == ElementKind::line && spec.length.is_free;
}
bool arc_with_free_turn(const ElementSpec& spec) {
  return spec.kind == ElementKind::arc && !spec.radius.is_free && spec.turn_degrees.is_free;
}

Recognised recognise(const Profile& profile, const UnknownLayout& layout) {
  const std::vector<ElementSpec>& e = profile.elements;
  if (e.size() == 3 && free_line(e[0]) && arc_with_free_turn(e[1]) && free_line(e[2])) {
    return {Form::fillet, e[1].radius.value, 0, 0};
  }
  if (e.size() != 5 || !free_line(e[0]) || !free_line(e[4]) || !arc_with_free_turn(e[1]) ||
      !arc_with_free_turn(e[3]) || layout.turn[1] != layout.turn[3] ||
      e[1].radius.value != e[3].radius.value) {
    return {};
  }
  const ElementSpec& middle = e[2];
  if (middle.kind == ElementKind::line && !middle.length.is_free && e[1].radius.value == 0) {
    return {Form::chamfer, middle.length.value, 0, 0};
  }
  if (middle.kind == ElementKind::arc && !middle.radius.is_free && !middle.turn_degrees.is_free &&
      middle.turn_degrees.value >= 0) {
    return {Form::three_arc, e[1].radius.value, middle.radius.value, middle.turn_degrees.value};
  }
  return {};
}

}  // namespace

ProfileSolution solve_profile(const Profile& profile, const HermiteProblem& given) {
  UnknownLayout layout = layout_unknowns(profile);
  HermiteProblem problem = checked_problem(given);
  if (has_curved_side(profile))
    return solve_curved_sharp(
        problem, profile.first_side == SideShape::curved ? problem.start_curvature : 0.0,
        profile.last_side == SideShape::curved ? problem.end_curvature : 0.0, profile.name);
  Recognised shape = recognise(profile, layout);
  switch (shape.form) {
    case Form::fillet:
      return solve_fillet(problem, shape.a, profile.name);
    case Form::chamfer:
      return solve_chamfer(problem, shape.a, profile.name);
    case Form::three_arc:
      return solve_three_arc(problem, shape.a, shape.b, shape.c, profile.name);
    case Form::general:
      break;
  }
  return solve_profile_newton(profile, problem);
}

std::optional<ProfileLimit> profile_limit(const Profile& profile, const HermiteProblem& problem) {
  Recognised shape = recognise(profile, layout_unknowns(profile));
  switch (shape.form) {
    case Form::fillet:
      return ProfileLimit{"radius", max_fillet_radius(problem)};
    case Form::chamfer:
      return ProfileLimit{"width", max_chamfer_width(problem)};
    case Form::three_arc:
      return ProfileLimit{"r1", max_three_arc_r1(problem, shape.b, shape.c)};
    case Form::general:
      break;
  }
  return std::nullopt;
}

// ---------------------------------------------------------------------------------------------
// Solved elements.

namespace {

bool is_corner_or_point(const SolvedElement& element) {
  return element.kind == ElementKind::arc && (element.radius == 0 || element.turn == 0);
}

}  // namespace

Vec2 element_point(const SolvedElement& element, double fraction) {
  if (fraction == 0) return element.start;
  if (element.kind == ElementKind::line) {
    return element.start + (fraction * element.length) * element.direction;
  }
  if (is_corner_or_point(element)) return element.start;
  return element.centre + rotate(element.start - element.centre, fraction * element.turn);
}

Vec2 element_direction(const SolvedElement& element, double fraction) {
  if (element.kind == ElementKind::line || fraction == 0) return element.direction;
  return rotate(element.direction, fraction * element.turn);
}

double profile_length(const ProfileSolution& solution) {
  double length = 0;
  for (const SolvedElement& element : solution.elements) length += element.length;
  return length;
}

}  // namespace fishbone::geom
