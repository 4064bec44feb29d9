// The "core" module: pure language builtins (math, vectors, lists, strings). Angles are in
// degrees, as everywhere in .fish. Geometry builtins come from stdlib, never from here.

#include <algorithm>
#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "lang/builtins.h"

namespace fishbone::lang {
namespace {

constexpr double pi = std::numbers::pi;

// The angle reduced to [0, 360). Multiples of 30 degrees with a rational sine or cosine are
// exact (sin(30) is 0.5, not 0.49999999999999994; cos(90) is 0).
double reduce_degrees(double degrees) {
  double reduced = std::fmod(degrees, 360.0);
  if (reduced < 0) reduced += 360.0;
  return reduced;
}

// The sine of a multiple of 30 degrees when it is rational (0, 1/2, 1), exactly.
std::optional<double> exact_sin(double reduced) {
  if (std::fmod(reduced, 30.0) != 0) return std::nullopt;
  switch (static_cast<int>(reduced / 30.0)) {
    case 0:
    case 6:
      return 0.0;
    case 1:
    case 5:
      return 0.5;
    case 3:
      return 1.0;
    case 7:
    case 11:
      return -0.5;
    case 9:
      return -1.0;
    default:
      return std::nullopt;
  }
}

double sin_degrees(double degrees) {
  const double reduced = reduce_degrees(degrees);
  if (const auto exact = exact_sin(reduced)) return *exact;
  return std::sin(reduced * pi / 180.0);
}

double cos_degrees(double degrees) {
  const double reduced = reduce_degrees(degrees);
  if (std::fmod(reduced, 30.0) == 0) {
    if (const auto exact = exact_sin(reduce_degrees(reduced + 90.0))) return *exact;
  }
  return std::cos(reduced * pi / 180.0);
}

Builtin math1(std::string name, std::string doc, double (*function)(double)) {
  return Builtin{std::move(name),
                 {required_param("x", Type::number())},
                 Type::number(),
                 [function](CallContext&, const Arguments& args) -> Value {
                   return function(args.number("x"));
                 },
                 std::move(doc)};
}

// The numbers of a rest parameter that takes numbers or one list of numbers.
std::vector<double> numbers_of(const Arguments& args, std::string_view name) {
  const List& values = args.list(name);
  std::vector<double> numbers;
  if (values.size() == 1 && values[0].is_list()) {
    for (const Value& v : values[0].as_list()) numbers.push_back(v.as_number());
  } else {
    for (const Value& v : values) numbers.push_back(v.as_number());
  }
  if (numbers.empty())
    args.fail(name, fmt::format("'{}' needs at least one number", args.builtin().name));
  return numbers;
}

const Type numbers_or_list = Type::number() | Type::list_of(Type::number());

void add_math(BuiltinModule& core) {
  core.add_constant(
      {"pi", std::numbers::pi, "the ratio of a circle's circumference to its diameter"});
  core.add(Builtin{"sqrt",
                   {required_param("x", Type::number())},
                   Type::number(),
                   [](CallContext&, const Arguments& args) -> Value {
                     const double x = args.number("x");
                     if (x < 0)
                       args.fail("x",
                                 fmt::format("sqrt of a negative number ({})", format_number(x)));
                     return std::sqrt(x);
                   },
                   "square root"});
  core.add(math1("abs", "absolute value", [](double x) { return std::fabs(x); }));
  core.add(
      math1("floor", "largest whole number not above x", [](double x) { return std::floor(x); }));
  core.add(
      math1("ceil", "smallest whole number not below x", [](double x) { return std::ceil(x); }));
  core.add(math1("round", "nearest whole number, halves away from zero",
                 [](double x) { return std::round(x); }));
  core.add(math1("exp", "e to the power x", [](double x) { return std::exp(x); }));
  core.add(Builtin{"log",
                   {required_param("x", Type::number())},
                   Type::number(),
                   [](CallContext&, const Arguments& args) -> Value {
                     const double x = args.number("x");
                     if (x <= 0)
                       args.fail("x", fmt::format("log of a number that is not positive ({})",
                                                  format_number(x)));
                     return std::log(x);
                   },
                   "natural logarithm"});
  core.add(Builtin{"pow",
                   {required_param("x", Type::number()), required_param("y", Type::number())},
                   Type::number(),
                   [](CallContext&, const Arguments& args) -> Value {
                     return std::pow(args.number("x"), args.number("y"));
                   },
                   "x to the power y"});
  core.add(math1("sin", "sine of an angle in degrees", sin_degrees));
  core.add(math1("cos", "cosine of an angle in degrees", cos_degrees));
  core.add(Builtin{"tan",
                   {required_param("x", Type::number())},
                   Type::number(),
                   [](CallContext&, const Arguments& args) -> Value {
                     const double x = args.number("x");
                     const double c = cos_degrees(x);
                     if (c == 0)
                       args.fail("x", fmt::format("tan({}) is infinite", format_number(x)));
                     return sin_degrees(x) / c;
                   },
                   "tangent of an angle in degrees"});
  auto inverse = [](std::string name, std::string doc, double (*function)(double)) {
    return Builtin{name,
                   {required_param("x", Type::number())},
                   Type::number(),
                   [name, function](CallContext&, const Arguments& args) -> Value {
                     const double x = args.number("x");
                     if (x < -1 || x > 1) {
                       args.fail("x", fmt::format("{} needs a number in [-1, 1], not {}", name,
                                                  format_number(x)));
                     }
                     return function(x) * 180.0 / pi;
                   },
                   std::move(doc)};
  };
  core.add(inverse("asin", "inverse sine, in degrees", [](double x) { return std::asin(x); }));
  core.add(inverse("acos", "inverse cosine, in degrees", [](double x) { return std::acos(x); }));
  core.add(math1("atan", "inverse tangent, in degrees",
                 [](double x) { return std::atan(x) * 180.0 / pi; }));
  core.add(Builtin{"atan2",
                   {required_param("y", Type::number()), required_param("x", Type::number())},
                   Type::number(),
                   [](CallContext&, const Arguments& args) -> Value {
                     return std::atan2(args.number("y"), args.number("x")) * 180.0 / pi;
                   },
                   "angle of the point (x, y), in degrees"});
  core.add(math1("radians", "degrees to radians", [](double x) { return x * pi / 180.0; }));
  core.add(math1("degrees", "radians to degrees", [](double x) { return x * 180.0 / pi; }));
  core.add(Builtin{"min",
                   {rest_param("values", numbers_or_list)},
                   Type::number(),
                   [](CallContext&, const Arguments& args) -> Value {
                     const auto numbers = numbers_of(args, "values");
                     return *std::min_element(numbers.begin(), numbers.end());
                   },
                   "smallest of the numbers (or of one list of numbers)"});
  core.add(Builtin{"max",
                   {rest_param("values", numbers_or_list)},
                   Type::number(),
                   [](CallContext&, const Arguments& args) -> Value {
                     const auto numbers = numbers_of(args, "values");
                     return *std::max_element(numbers.begin(), numbers.end());
                   },
                   "largest of the numbers (or of one list of numbers)"});
  core.add(Builtin{"clamp",
                   {required_param("x", Type::number()), required_param("low", Type::number()),
                    required_param("high", Type::number())},
                   Type::number(),
                   [](CallContext&, const Arguments& args) -> Value {
                     const double low = args.number("low");
                     const double high = args.number("high");
                     if (low > high) args.fail("high", "'high' must not be below 'low'");
                     return std::clamp(args.number("x"), low, high);
                   },
                   "x limited to [low, high]"});
  core.add(Builtin{
      "lerp",
      {required_param("a", Type::number() | Type::vector()),
       required_param("b", Type::number() | Type::vector()), required_param("t", Type::number())},
      Type::number() | Type::vector(),
      [](CallContext&, const Arguments& args) -> Value {
        const double t = args.number("t");
        const Value& a = args.get("a");
        const Value& b = args.get("b");
        if (a.is_number() && b.is_number()) return a.as_number() * (1 - t) + b.as_number() * t;
        if (!a.is_vector() || !b.is_vector() || a.as_vector().size() != b.as_vector().size()) {
          args.fail("b", "'a' and 'b' must be two numbers or two vectors of one size");
        }
        Vector out;
        for (std::size_t i = 0; i < a.as_vector().size(); ++i) {
          out.push_back(a.as_vector()[i] * (1 - t) + b.as_vector()[i] * t);
        }
        return Value::vector(std::move(out));
      },
      "a + (b - a) * t"});
}

double dot(const Vector& a, const Vector& b) {
  double sum = 0;
  for (std::size_t i = 0; i < a.size(); ++i) sum += a[i] * b[i];
  return sum;
}

void same_size(const Arguments& args, const char* first, const char* second) {
  if (args.vector(first).size() != args.vector(second).size()) {
    args.fail(second,
              fmt::format("'{}' and '{}' must have the same number of components ({} and {})",
                          first, second, args.vector(first).size(), args.vector(second).size()));
  }
}

void add_vectors(BuiltinModule& core) {
  const Type vector = Type::vector();
  core.add(Builtin{"dot",
                   {required_param("a", vector), required_param("b", vector)},
                   Type::number(),
                   [](CallContext&, const Arguments& args) -> Value {
                     same_size(args, "a", "b");
                     return dot(args.vector("a"), args.vector("b"));
                   },
                   "dot product"});
  core.add(Builtin{"cross",
                   {required_param("a", Type::vector(3)), required_param("b", Type::vector(3))},
                   Type::vector(3),
                   [](CallContext&, const Arguments& args) -> Value {
                     const Vector& a = args.vector("a");
                     const Vector& b = args.vector("b");
                     return Value::vector({a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                                           a[0] * b[1] - a[1] * b[0]});
                   },
                   "cross product of two 3D vectors"});
  core.add(Builtin{"length",
                   {required_param("v", vector)},
                   Type::number(),
                   [](CallContext&, const Arguments& args) -> Value {
                     return std::sqrt(dot(args.vector("v"), args.vector("v")));
                   },
                   "Euclidean length"});
  core.add(Builtin{"distance",
                   {required_param("a", vector), required_param("b", vector)},
                   Type::number(),
                   [](CallContext&, const Arguments& args) -> Value {
                     same_size(args, "a", "b");
                     double sum = 0;
                     for (std::size_t i = 0; i < args.vector("a").size(); ++i) {
                       const double d = args.vector("a")[i] - args.vector("b")[i];
                       sum += d * d;
                     }
                     return std::sqrt(sum);
                   },
                   "distance between two points"});
  core.add(Builtin{"normalize",
                   {required_param("v", vector)},
                   vector,
                   [](CallContext&, const Arguments& args) -> Value {
                     Vector v = args.vector("v");
                     const double length = std::sqrt(dot(v, v));
                     if (length == 0) args.fail("v", "cannot normalize a zero vector");
                     for (double& c : v) c /= length;
                     return Value::vector(std::move(v));
                   },
                   "the vector scaled to length 1"});
}

std::size_t generated_length(const Arguments& args, double count, const char* parameter,
                             const ResourceLimits& limits) {
  if (!(count <= static_cast<double>(limits.elements))) {
    args.fail(parameter,
              limit_message(fmt::format("'{}' would make {} elements", args.builtin().name,
                                        std::isfinite(count) ? format_number(count) : "endless"),
                            "elements", limits.elements));
  }
  return count > 0 ? static_cast<std::size_t>(count) : 0;
}

Value range_builtin(const Arguments& args, const ResourceLimits& limits) {
  double start = 0;
  double stop = args.number("a");
  if (args.has("b")) {
    start = stop;
    stop = args.number("b");
  }
  const double step = args.number("step");
  if (step == 0 || !std::isfinite(step)) args.fail("step", "'step' must be a nonzero number");
  const std::size_t count =
      generated_length(args, std::ceil((stop - start) / step), "step", limits);
  List values;
  for (std::size_t i = 0; i < count; ++i)
    values.emplace_back(start + static_cast<double>(i) * step);
  return Value::list(std::move(values));
}

Value linspace_builtin(const Arguments& args, const ResourceLimits& limits) {
  const std::int64_t count = args.integer("count");
  if (count < 2) args.fail("count", "'count' must be at least 2");
  generated_length(args, static_cast<double>(count), "count", limits);
  const double start = args.number("start");
  const double stop = args.number("stop");
  List values;
  for (std::int64_t i = 0; i < count; ++i) {
    const double t = static_cast<double>(i) / static_cast<double>(count - 1);
    values.emplace_back(i + 1 == count ? stop : start + (stop - start) * t);
  }
  return Value::list(std::move(values));
}

bool less_than(const Value& a, const Value& b) {
  return a.is_number() ? a.as_number() < b.as_number() : a.as_string() < b.as_string();
}

void add_lists(BuiltinModule& core) {
  const Type list = Type::list();
  const Type function = Type::function();
  core.add(Builtin{"len",
                   {required_param("x", list | Type::string() | Type::vector())},
                   Type::number(),
                   [](CallContext&, const Arguments& args) -> Value {
                     const Value& x = args.get("x");
                     if (x.is_list()) return x.as_list().size();
                     if (x.is_vector()) return x.as_vector().size();
                     return x.as_string().size();
                   },
                   "number of elements (of a list or vector) or bytes (of a string)"});
  core.add(Builtin{"range",
                   {required_param("a", Type::number()), optional_param("b", Type::number()),
                    default_param("step", Type::number(), 1)},
                   Type::list_of(Type::number()),
                   [](CallContext& context, const Arguments& args) -> Value {
                     return range_builtin(args, context.limits());
                   },
                   "range(n): 0, 1, ..., n-1; range(a, b, step): a, a+step, ... below b"});
  core.add(Builtin{"linspace",
                   {required_param("start", Type::number()), required_param("stop", Type::number()),
                    required_param("count", Type::number())},
                   Type::list_of(Type::number()),
                   [](CallContext& context, const Arguments& args) -> Value {
                     return linspace_builtin(args, context.limits());
                   },
                   "count numbers evenly spaced from start to stop, both included"});
  core.add(Builtin{"map",
                   {required_param("list", list), required_param("f", function)},
                   list,
                   [](CallContext& context, const Arguments& args) -> Value {
                     List out;
                     for (const Value& x : args.list("list"))
                       out.push_back(context.call(args.function("f"), {x}));
                     return Value::list(std::move(out));
                   },
                   "[f(x) for each x]"});
  core.add(Builtin{"filter",
                   {required_param("list", list), required_param("f", function)},
                   list,
                   [](CallContext& context, const Arguments& args) -> Value {
                     List out;
                     for (const Value& x : args.list("list")) {
                       const Value keep = context.call(args.function("f"), {x});
                       if (!keep.is_bool()) {
                         throw BuiltinError(fmt::format(
                             "the function passed to 'filter' must return a bool, not {}",
                             with_article(type_name(keep))));
                       }
                       if (keep.as_bool()) out.push_back(x);
                     }
                     return Value::list(std::move(out));
                   },
                   "the elements x for which f(x) is true"});
  core.add(Builtin{"fold",
                   {required_param("list", list), required_param("initial", Type::any()),
                    required_param("f", function)},
                   Type::any(),
                   [](CallContext& context, const Arguments& args) -> Value {
                     Value accumulated = args.get("initial");
                     for (const Value& x : args.list("list"))
                       accumulated = context.call(args.function("f"), {accumulated, x});
                     return accumulated;
                   },
                   "f(...f(f(initial, x0), x1)..., xn)"});
  core.add(Builtin{"sum",
                   {required_param("list", Type::list_of(Type::number()))},
                   Type::number(),
                   [](CallContext&, const Arguments& args) -> Value {
                     double total = 0;
                     for (const Value& x : args.list("list")) total += x.as_number();
                     return total;
                   },
                   "sum of a list of numbers, added in order"});
  core.add(Builtin{"reverse",
                   {required_param("list", list)},
                   list,
                   [](CallContext&, const Arguments& args) -> Value {
                     List out(args.list("list").rbegin(), args.list("list").rend());
                     return Value::list(std::move(out));
                   },
                   "the list in reverse order"});
  core.add(Builtin{
      "sort",
      {required_param("list", Type::list_of(Type::number()) | Type::list_of(Type::string()))},
      list,
      [](CallContext&, const Arguments& args) -> Value {
        List out = args.list("list");
        const bool numbers = out.empty() || out.front().is_number();
        if (!std::all_of(out.begin(), out.end(),
                         [&](const Value& v) { return v.is_number() == numbers; })) {
          args.fail("list", "'sort' needs a list of numbers or a list of strings");
        }
        std::stable_sort(out.begin(), out.end(), less_than);
        return Value::list(std::move(out));
      },
      "a list of numbers or of strings in ascending order"});
}

void add_others(BuiltinModule& core) {
  core.add(Builtin{"str",
                   {required_param("x", Type::any())},
                   Type::string(),
                   [](CallContext& context, const Arguments& args) -> Value {
                     const Value& x = args.get("x");
                     return x.is_string() ? x.as_string()
                                          : to_display(x, context.limits().string_bytes);
                   },
                   "the value as text (strings unchanged)"});
  core.add(
      Builtin{"has",
              {required_param("record", Type::record()), required_param("field", Type::string())},
              Type::boolean(),
              [](CallContext&, const Arguments& args) -> Value {
                return args.record("record").contains(args.string("field"));
              },
              "whether the record has the field"});
  core.add(Builtin{"fail",
                   {required_param("message", Type::string())},
                   Type::any(),
                   [](CallContext&, const Arguments& args) -> Value {
                     throw BuiltinError(args.string("message"));
                   },
                   "stops the run with an error at this call"});
}

}  // namespace

BuiltinModule core_module() {
  BuiltinModule core("core");
  add_math(core);
  add_vectors(core);
  add_lists(core);
  add_others(core);
  return core;
}

}  // namespace fishbone::lang
