#include "lang/report.h"

#include <algorithm>

#include <fmt/format.h>

namespace fishbone::lang {
namespace {

std::optional<Record> fields_of(const Value& value) {
  if (value.is_record()) return value.as_record();
  if (value.is_object()) return value.as_object()->to_record();
  return std::nullopt;
}

std::string cell(const Value& value) {
  if (value.is_number()) return fmt::format("{:.6g}", value.as_number());
  if (value.is_string()) return value.as_string();
  return to_display(value);
}

using Row = std::vector<std::string>;

// Column 0 left-aligned, the others right-aligned, two blanks between columns.
std::string layout(const std::vector<Row>& rows) {
  std::vector<std::size_t> widths;
  for (const Row& row : rows) {
    widths.resize(std::max(widths.size(), row.size()), 0);
    for (std::size_t c = 0; c < row.size(); ++c) widths[c] = std::max(widths[c], row[c].size());
  }
  std::string text;
  for (const Row& row : rows) {
    std::string line;
    for (std::size_t c = 0; c < row.size(); ++c) {
      if (c == 0) {
        line += fmt::format("{:<{}}", row[c], widths[c]);
      } else {
        line += fmt::format("  {:>{}}", row[c], widths[c]);
      }
    }
    while (!line.empty() && line.back() == ' ') line.pop_back();
    text += line + '\n';
  }
  return text;
}

// A record's fields with nested records and lists of records spread into their own rows:
// `profile.name`, `profile.elements[1].radius_min`. Other lists stay one cell.
void flatten(const Record& record, const std::string& prefix, Record& out) {
  for (const auto& [name, value] : record.fields()) {
    const std::string key = prefix + name;
    if (value.is_record() || value.is_object()) {
      if (auto fields = fields_of(value)) {  // an object with fields reads as its record
        flatten(*fields, key + ".", out);
        continue;
      }
    }
    if (value.is_list() && !value.as_list().empty() &&
        std::all_of(value.as_list().begin(), value.as_list().end(),
                    [](const Value& element) { return fields_of(element).has_value(); })) {
      const List& list = value.as_list();
      for (std::size_t k = 0; k < list.size(); ++k)
        flatten(*fields_of(list[k]), fmt::format("{}[{}].", key, k), out);
      continue;
    }
    out.set(key, value);
  }
}

std::string field_table(const std::vector<ReportItem>& items, const std::vector<Record>& nested) {
  std::vector<Record> records;
  for (const Record& record : nested) {
    Record flat;
    flatten(record, "", flat);
    records.push_back(std::move(flat));
  }
  std::vector<std::string> names;
  for (const Record& record : records) {
    for (const auto& field : record.fields()) {
      if (std::find(names.begin(), names.end(), field.first) == names.end())
        names.push_back(field.first);
    }
  }
  std::vector<Row> rows;
  Row header{""};
  for (const auto& item : items) header.push_back(item.label);
  rows.push_back(header);
  for (const auto& name : names) {
    Row row{name};
    for (const Record& record : records) {
      const Value* value = record.find(name);
      row.push_back(value ? cell(*value) : "-");
    }
    rows.push_back(row);
  }
  return layout(rows);
}

}  // namespace

std::string format_report(const std::vector<ReportItem>& items) {
  std::vector<Record> records;
  for (const auto& item : items) {
    if (auto fields = fields_of(item.value)) records.push_back(std::move(*fields));
  }
  if (!items.empty() && records.size() == items.size()) return field_table(items, records);
  std::vector<Row> rows;
  for (const auto& item : items) rows.push_back({item.label, cell(item.value)});
  return layout(rows);
}

}  // namespace fishbone::lang
