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
// of up to report_list_rows of them get a row per field (`profile.name`,
// `profile.elements[1].radius_min`). A longer list, or one whose text would pass
// report_cell_width characters (a trajectory's `u`, a ribs' per-rib records), shows a summary in
// its cell ("60 numbers, -0.5 to 0.5", "60 records") and gets a table of its own below, one row
// per element: lists of numbers or points of every column side by side, a list of records with a
// column per field. A list of records reported on its own (`report features(part)`) is such a
// table. Cells never hold a long list or record: inside a table row they are summarised too.
// Numbers in cells have up to 6 significant digits (JSON keeps every digit), -0 shows as 0; a
// field missing from a value shows "-". Ends in a newline.
std::string format_report(const std::vector<ReportItem>& items);

// The longest list that stays in one cell (or is spread into rows, for records), and the longest
// text of a list or record in a cell.
inline constexpr std::size_t report_list_rows = 8;
inline constexpr std::size_t report_cell_width = 60;

// A number as a report cell shows it: 6 significant digits, -0 as 0.
std::string format_cell_number(double number);

}  // namespace fishbone::lang
