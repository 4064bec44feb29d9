// Builtins of feature modeling (paper, section 5): profile elements (`line`, `arc`, `free`),
// `profile`, and `reshape`, which solves the profile's Hermite problem on every rib of a grid.
// The generic profiles (fillet, sharp, chamfer, three_arc) are written in .fish on top of these:
// stdlib/profiles.fish.
//
// A parameter of an element is a number, a function of the station parameter t in [0, 1]
// (`arc(t => 0.1 + 0.2 * t)`: a radius varying along the feature, evaluated on every rib), or
// `free(link)`: solved per rib; free parameters with the same link are one unknown.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include <fmt/format.h>

#include "geom/mesh/errors.h"
#include "geom/profile/profile.h"
#include "geom/profile/reshape.h"
#include "stdlib/builtin_support.h"
#include "stdlib/stdlib.h"

namespace fishbone::stdlib {

using lang::Arguments;
using lang::Builtin;
using lang::CallContext;
using lang::Type;
using lang::Value;

namespace {

const Type free_type = Type::object("free");
const Type element_type = Type::object("element");
const Type profile_type = Type::object("profile");
const Type parameter_type = Type::number() | Type::function() | free_type;

class FreeObject : public lang::Object {
 public:
  explicit FreeObject(std::string link) : link_(std::move(link)) {}
  std::string_view type_name() const override { return "free"; }
  std::string describe() const override {
    return link_.empty() ? "free()" : fmt::format("free(\"{}\")", link_);
  }
  const std::string& link() const { return link_; }

 private:
  std::string link_;
};

// One element spec whose parameters may still be functions of t.
struct ElementTemplate {
  geom::ElementKind kind = geom::ElementKind::line;
  Value length;  // line
  Value radius;  // arc
  Value turn;    // arc, degrees
};

class ElementObject : public lang::Object {
 public:
  explicit ElementObject(ElementTemplate element) : element_(std::move(element)) {}
  std::string_view type_name() const override { return "element"; }
  std::string describe() const override {
    if (element_.kind == geom::ElementKind::line)
      return fmt::format("line({})", lang::to_display(element_.length));
    return fmt::format("arc({}, turn = {})", lang::to_display(element_.radius),
                       lang::to_display(element_.turn));
  }
  const ElementTemplate& element() const { return element_; }

 private:
  ElementTemplate element_;
};

class ProfileObject : public lang::Object {
 public:
  ProfileObject(std::string name, std::vector<ElementTemplate> elements,
                geom::SideShape first_side = geom::SideShape::straight,
                geom::SideShape last_side = geom::SideShape::straight)
      : name_(std::move(name)),
        elements_(std::move(elements)),
        first_side_(first_side),
        last_side_(last_side) {}
  std::string_view type_name() const override { return "profile"; }
  std::string describe() const override {
    return fmt::format("<profile {} of {} elements>", name_, elements_.size());
  }
  const std::string& name() const { return name_; }
  const std::vector<ElementTemplate>& elements() const { return elements_; }
  geom::SideShape first_side() const { return first_side_; }
  geom::SideShape last_side() const { return last_side_; }

 private:
  std::string name_;
  std::vector<ElementTemplate> elements_;
  geom::SideShape first_side_;
  geom::SideShape last_side_;
};

Value free_value(std::string link = {}) {
  return Value::object(std::make_shared<const FreeObject>(std::move(link)));
}

// A number as written in an element, anything else (a function of t, free) as free: the
// element's fixed numbers are checked where they are written (geom::check_element); a function
// of t is checked on every rib when reshape makes the profile.
geom::Parameter as_written(const Value& value) {
  return value.is_number() ? geom::Parameter::fixed(value.as_number()) : geom::Parameter::free();
}

// The parameter on the rib at station parameter t.
geom::Parameter resolve(CallContext& context, const Value& value, double t) {
  if (auto free = value.as<FreeObject>()) return geom::Parameter::free(free->link());
  if (value.is_function()) return geom::Parameter::fixed(context.call_number(value, {Value(t)}));
  return geom::Parameter::fixed(value.as_number());
}

geom::Profile resolve(CallContext& context, const ProfileObject& profile, double t) {
  std::vector<geom::ElementSpec> elements;
  for (const auto& element : profile.elements()) {
    geom::ElementSpec spec;
    spec.kind = element.kind;
    if (element.kind == geom::ElementKind::line) {
      spec.length = resolve(context, element.length, t);
    } else {
      spec.radius = resolve(context, element.radius, t);
      spec.turn_degrees = resolve(context, element.turn, t);
    }
    elements.push_back(spec);
  }
  return geom::with_sides(geom::make_profile(std::move(elements), profile.name()),
                          profile.first_side(), profile.last_side());
}

// `sides` of profile(): which sides follow the rib's curvature (a: before trajectory a, b:
// after trajectory b).
struct Sides {
  geom::SideShape a = geom::SideShape::straight;
  geom::SideShape b = geom::SideShape::straight;
};

std::optional<Sides> parse_sides(const std::string& text) {
  using geom::SideShape;
  if (text == "straight") return Sides{SideShape::straight, SideShape::straight};
  if (text == "curved") return Sides{SideShape::curved, SideShape::curved};
  if (text == "curved a") return Sides{SideShape::curved, SideShape::straight};
  if (text == "curved b") return Sides{SideShape::straight, SideShape::curved};
  return std::nullopt;
}

// Whether the templates have sharp()'s structure (curved sides need it): a free line, a corner
// arc(0) with a free turn, a free line.
bool sharp_structure(const std::vector<ElementTemplate>& e) {
  const auto is_free = [](const Value& v) { return static_cast<bool>(v.as<FreeObject>()); };
  return e.size() == 3 && e[0].kind == geom::ElementKind::line && is_free(e[0].length) &&
         e[1].kind == geom::ElementKind::arc && e[1].radius.is_number() &&
         e[1].radius.as_number() == 0 && is_free(e[1].turn) &&
         e[2].kind == geom::ElementKind::line && is_free(e[2].length);
}

void add_elements(lang::BuiltinModule& module) {
  module.add(
      Builtin{"free",
              {lang::default_param("link", Type::string(), "",
                                   "free parameters with the same link are one unknown")},
              free_type,
              [](CallContext&, const Arguments& args) { return free_value(args.string("link")); },
              "a profile parameter solved on every rib"});
  module.add(Builtin{"line",
                     {lang::optional_param("length", parameter_type, "default: free")},
                     element_type,
                     [](CallContext&, const Arguments& args) {
                       ElementTemplate element;
                       element.kind = geom::ElementKind::line;
                       element.length = args.has("length") ? args.get("length") : free_value();
                       geom::check_element(geom::line_element(as_written(element.length)));
                       return Value::object(
                           std::make_shared<const ElementObject>(std::move(element)));
                     },
                     "a straight profile element"});
  module.add(Builtin{"arc",
                     {lang::required_param("radius", parameter_type, "0: a corner"),
                      lang::optional_param("turn", parameter_type,
                                           "degrees, in the corner's sense; default: free")},
                     element_type,
                     [](CallContext&, const Arguments& args) {
                       ElementTemplate element;
                       element.kind = geom::ElementKind::arc;
                       element.radius = args.get("radius");
                       element.turn = args.has("turn") ? args.get("turn") : free_value();
                       geom::check_element(
                           geom::arc_element(as_written(element.radius), as_written(element.turn)));
                       return Value::object(
                           std::make_shared<const ElementObject>(std::move(element)));
                     },
                     "a circular-arc profile element"});
  module.add(Builtin{
      "profile",
      {lang::required_param("elements", Type::list_of(element_type), "line and arc elements"),
       lang::default_param("name", Type::string(), "profile", "used in messages"),
       lang::default_param("sides", Type::string(), "straight",
                           "\"straight\" | \"curved\" | \"curved a\" | \"curved b\": the sides "
                           "(before trajectory a, after b) extended along the rib's curvature "
                           "there instead of its tangent line; sharp()'s structure only")},
      profile_type,
      [](CallContext&, const Arguments& args) {
        std::vector<ElementTemplate> elements;
        for (const auto& item : args.list("elements"))
          elements.push_back(item.as<ElementObject>()->element());
        if (elements.empty()) args.fail("elements", "a profile needs at least one element");
        const std::string& text = args.string("sides");
        const std::optional<Sides> sides = parse_sides(text);
        if (!sides)
          args.fail("sides",
                    "sides must be \"straight\", \"curved\", \"curved a\" or "
                    "\"curved b\", not \"" +
                        text + "\"");
        if (text != "straight" && !sharp_structure(elements))
          args.fail("sides",
                    "curved sides are for sharp()'s structure only ([line(), arc(0), line()]): "
                    "the side's line becomes the arc of the rib's curvature; use sides = "
                    "\"straight\" for this profile");
        return Value::object(std::make_shared<const ProfileObject>(
            args.string("name"), std::move(elements), sides->a, sides->b));
      },
      "a Hermite profile: elements with exactly 3 free parameters, solved on every rib"});
}

// The solved profile over the ribs that follow it fully (weight 1), for the grid's record.
ProfileSummary summarise(const geom::ReshapeResult& result) {
  ProfileSummary summary;
  // The name, the element kinds and their columns are the same on every rib.
  if (!result.solutions.empty()) {
    const geom::ProfileSolution& any = result.solutions.front();
    summary.name = any.profile_name;
    for (std::size_t k = 0; k < any.elements.size(); ++k) {
      ProfileSummary::Element element;
      element.kind = any.elements[k].kind == geom::ElementKind::arc ? "arc" : "line";
      element.first_column = result.element_columns[k];
      element.last_column = result.element_columns[k + 1];
      summary.elements.push_back(element);
    }
  }
  bool first = true;
  for (std::size_t i = 0; i < result.solutions.size(); ++i) {
    if (result.weights[i] != 1.0) continue;
    const geom::ProfileSolution& solution = result.solutions[i];
    for (std::size_t k = 0; k < solution.elements.size(); ++k) {
      const geom::SolvedElement& solved = solution.elements[k];
      ProfileSummary::Element& e = summary.elements[k];
      const double turn = solved.turn * 180 / std::numbers::pi;
      const auto widen = [first](double& low, double& high, double value) {
        low = first ? value : std::min(low, value);
        high = first ? value : std::max(high, value);
      };
      widen(e.radius_min, e.radius_max, solved.radius);
      widen(e.length_min, e.length_max, solved.length);
      widen(e.turn_min, e.turn_max, turn);
    }
    first = false;
    ++summary.ribs;
  }
  return summary;
}

void add_reshape(lang::BuiltinModule& module) {
  module.add(Builtin{
      "reshape",
      {lang::required_param("grid", grid_type), lang::required_param("a", trajectory_type),
       lang::required_param("b", trajectory_type), lang::required_param("profile", profile_type),
       lang::default_param("taper", Type::number(), 1,
                           "ribs at each end over which the edit fades in; the end ribs stay "
                           "the grid's unless 0 (stitch needs them on the mesh); a grid round "
                           "a closed backbone has no ends"),
       lang::default_param("tangent_fit", Type::string(), "parabola",
                           "\"parabola\" (follows a curved outer part) | \"line\" (the least "
                           "noisy: for scans with flat outer parts) | \"automatic\" (the "
                           "parabola where its quadratic term is significant, else the line)"),
       lang::default_param("tangent_length", Type::number(), 0,
                           "arc length of the outer part, ending at the trajectory, over which "
                           "each tangent is fitted; 0 = the whole outer part")},
      grid_type,
      [](CallContext& context, const Arguments& args) {
        const auto grid = args.object<GridObject>("grid");
        const auto& ribs = grid->ribs();
        const auto a = trajectory_on(args, "a", *ribs);
        const auto b = trajectory_on(args, "b", *ribs);
        const auto profile = args.object<ProfileObject>("profile");
        std::vector<geom::Profile> profiles;
        try {
          for (double t : grid->grid().t) profiles.push_back(resolve(context, *profile, t));
        } catch (const geom::ArgumentError& error) {
          args.fail("profile", error.what());
        }
        geom::ReshapeOptions options;
        options.taper = count_argument(args, "taper");
        const std::string& fit = args.string("tangent_fit");
        if (fit == "parabola")
          options.tangent_fit = geom::TangentFit::parabola;
        else if (fit == "line")
          options.tangent_fit = geom::TangentFit::line;
        else if (fit == "automatic")
          options.tangent_fit = geom::TangentFit::automatic;
        else
          args.fail(
              "tangent_fit",
              "tangent_fit must be \"parabola\", \"line\" or \"automatic\", not \"" + fit + "\"");
        options.tangent_length = args.number("tangent_length");  // the core checks it
        options.mesh_identity = ribs->mesh()->identity();        // kept in the mesh value
        geom::ReshapeResult result =
            geom::reshape(ribs->mesh()->mesh(), ribs->ribs(), grid->grid(), a->trajectory().u,
                          b->trajectory().u, profiles, options);
        ProfileSummary summary = summarise(result);
        return Value::object(std::make_shared<const GridObject>(
            ribs, std::move(result.grid), GridOrigin::reshape, std::move(summary)));
      },
      "the grid with its rib segments between trajectories a and b following the profile"});
}

}  // namespace

lang::BuiltinModule profile_module() {
  lang::BuiltinModule module("profiles");
  add_elements(module);
  add_reshape(module);
  return module;
}

}  // namespace fishbone::stdlib
