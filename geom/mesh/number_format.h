#pragma once
// The one number formatter of fishbone (DESIGN.md, "Numbers are written by one formatter with
// round-trip precision"): the shortest decimal text that reads back as the same double, bit for
// bit, independent of the C/C++ locale. Integer-valued doubles print without a fraction ("1",
// "-0", "1e+16"); every string it produces is accepted by `std::from_chars` and by `parse_number`.

#include <optional>
#include <string>
#include <string_view>

#include <OpenMesh/Core/Geometry/VectorT.hh>

namespace fishbone::geom {

// Shortest round-trip text of `value` ("0.1", "1", "-2.5e-310", "nan", "inf", "-inf").
std::string format_number(double value);

// Appends `format_number(value)` to `out` without a temporary string (used by the mesh writers).
void append_number(std::string& out, double value);

// Writes `format_number(value)` at `out`, which must have room for 32 characters (the longest
// text is 24); returns the character after it. For writers that build a line in a buffer.
char* write_number(char* out, double value);

// Shortest round-trip text of a float (STL is single precision by format).
void append_number(std::string& out, float value);

// A point in a message: "(0.5, -1, 2.333)", 4 significant digits per coordinate, a negative
// zero printed as "0" (a reader looks for the place, not the sign of a zero). The one point
// formatter of the messages; files write coordinates with format_number.
std::string format_point(const OpenMesh::Vec3d& point);

// The whole of `text` as a double (a leading '+' is accepted; surrounding blanks are not).
// Empty when `text` is not a number or its value is outside the range of double. "nan" and
// "inf" parse (the caller decides whether non-finite values are allowed).
std::optional<double> parse_number(std::string_view text);

}  // namespace fishbone::geom
