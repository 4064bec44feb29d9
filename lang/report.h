#pragma once
// The readable table that `report A, B, ...` prints. Lang only formats it; the host (EffectHost)
// decides where it goes.

#include <string>
#include <vector>

#include "lang/value.h"

namespace fishbone::lang {

// One reported expression: its source text (the column or row label) and its value.
struct ReportItem {
  std::string label;
  Value value;
};

// When every value has fields (records, or objects such as metrics), a table with one row per
// field and one column per value:
//
//                  noise(part, grid)  noise(result, edited)
//   normal_noise             0.04121              0.0011342
//   faces                      20000                    960
//
// otherwise one row per value: `label  value`. Nested records (and objects with fields) and lists
// of them get a row per field (`profile.name`, `profile.elements[1].radius_min`); other lists
// stay in one cell. Numbers in cells have up to 6 significant digits
// (JSON keeps every digit); a field missing from a value shows "-". Ends in a newline.
std::string format_report(const std::vector<ReportItem>& items);

}  // namespace fishbone::lang
