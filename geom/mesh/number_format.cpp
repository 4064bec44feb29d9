#include "geom/mesh/number_format.h"

#include <fmt/compile.h>
#include <fmt/format.h>
#include <charconv>

namespace fishbone::geom {

namespace {

// fmt 9's "{}" for floating point is Dragonbox shortest round-trip and never uses the locale;
// FMT_COMPILE parses the format string once, at compile time. The longest text it produces is
// 24 characters ("-2.2250738585072014e-308"), so the unchecked format_to into 32 is safe.
template <typename Real>
void append_shortest(std::string& out, Real value) {
  char buffer[32];
  char* end = fmt::format_to(buffer, FMT_COMPILE("{}"), value);
  out.append(buffer, end);
}

}  // namespace

std::string format_number(double value) {
  std::string text;
  append_shortest(text, value);
  return text;
}

char* write_number(char* out, double value) {
  return fmt::format_to(out, FMT_COMPILE("{}"), value);
}

void append_number(std::string& out, double value) {
  append_shortest(out, value);
}

void append_number(std::string& out, float value) {
  append_shortest(out, value);
}

std::string format_point(const OpenMesh::Vec3d& point) {
  // x + 0.0 is +0 for x = -0 (IEEE 754 round to nearest) and x otherwise.
  return fmt::format("({:.4g}, {:.4g}, {:.4g})", point[0] + 0.0, point[1] + 0.0, point[2] + 0.0);
}

std::optional<double> parse_number(std::string_view text) {
  const char* first = text.data();
  const char* last = first + text.size();
  // from_chars rejects a leading '+', which some mesh writers emit.
  if (first != last && *first == '+' && last - first > 1 && first[1] != '-') ++first;
  double value = 0;
  const auto [end, error] = std::from_chars(first, last, value);
  if (error != std::errc() || end != last) return std::nullopt;
  return value;
}

}  // namespace fishbone::geom
