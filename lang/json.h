#pragma once
// Values as JSON, for `save RECORD to "x.json"`. Deterministic: record fields in insertion order,
// numbers in their shortest round-trip form (format_number), no whitespace variation.

#include <cstdint>
#include <string>

#include "lang/value.h"

namespace fishbone::lang {

// `value` as JSON text without a trailing newline. Vectors and lists are arrays, records and
// objects with fields (Object::to_record) are objects; NaN and infinities are written as null.
// With `indent` > 0 records and nested lists are spread over lines; lists of numbers, strings
// and bools stay on one line. With `indent` <= 0 the text is one line.
// Strings are written as valid UTF-8: a byte that is not part of a well-formed UTF-8 sequence
// becomes U+FFFD ("\ufffd"); control characters are escaped.
// Throws ValueError for functions and objects without fields, and for a text longer than
// `max_bytes` (the string_bytes limit, lang/limits.h; a value sharing its nodes can be
// exponentially long as text): the writer stops as soon as it passes the limit.
std::string to_json(const Value& value, int indent, std::uint64_t max_bytes);
std::string to_json(const Value& value, int indent = 2);  // the default string_bytes limit

}  // namespace fishbone::lang
