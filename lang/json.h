#pragma once
// Values as JSON, for `save RECORD to "x.json"`. Deterministic: record fields in insertion order,
// numbers in their shortest round-trip form (format_number), no whitespace variation.

#include <string>

#include "lang/value.h"

namespace fishbone::lang {

// `value` as JSON text without a trailing newline. Vectors and lists are arrays, records and
// objects with fields (Object::to_record) are objects; NaN and infinities are written as null.
// With `indent` > 0 records and nested lists are spread over lines; lists of numbers, strings
// and bools stay on one line. With `indent` <= 0 the text is one line.
// Throws ValueError for functions and objects without fields.
std::string to_json(const Value& value, int indent = 2);

}  // namespace fishbone::lang
