#include "lang/report.h"

#include <algorithm>
#include <limits>

#include <fmt/format.h>

namespace fishbone::lang {
namespace {

std::optional<Record> fields_of(const Value& value) {
  if (value.is_record()) return value.as_record();
  if (value.is_object()) return value.as_object()->to_record();
  return std::nullopt;
}

bool is_list_of_records(const Value& value) {
  return value.is_list() && !value.as_list().empty() &&
         std::all_of(value.as_list().begin(), value.as_list().end(),
                     [](const Value& element) { return fields_of(element).has_value(); });
}

// "12 numbers, -0.000889 to 0.0102", "23 points", "60 records": what a long list holds.
std::string summary(const List& list) {
  const auto all = [&](auto test) { return std::all_of(list.begin(), list.end(), test); };
  if (all([](const Value& v) { return v.is_number(); })) {
    double low = list.front().as_number(), high = low;
    for (const Value& v : list) {
      low = std::min(low, v.as_number());
      high = std::max(high, v.as_number());
    }
    return fmt::format("{} numbers, {} to {}", list.size(), format_cell_number(low),
                       format_cell_number(high));
  }
  if (all([](const Value& v) { return v.is_vector(); }))
    return fmt::format("{} points", list.size());
  if (all([](const Value& v) { return fields_of(v).has_value(); }))
    return fmt::format("{} records", list.size());
  if (all([](const Value& v) { return v.is_list(); })) return fmt::format("{} lists", list.size());
  return fmt::format("{} values", list.size());
}

// A value's one-line text with numbers to 6 significant digits: `(1.91216, -0.9226, 0.95)`.
// Stops once it passes `limit` bytes (a value sharing its nodes can be exponentially long as
// text): the caller only needs to know whether it fits a cell.
void append_short_text(std::string& text, const Value& value, std::size_t limit) {
  if (text.size() > limit) return;
  if (value.is_number()) {
    text += format_cell_number(value.as_number());
  } else if (value.is_string()) {
    text += value.as_string();
  } else if (value.is_vector()) {
    text += "(";
    for (std::size_t k = 0; k < value.as_vector().size() && text.size() <= limit; ++k) {
      if (k > 0) text += ", ";
      text += format_cell_number(value.as_vector()[k]);
    }
    text += ")";
  } else if (value.is_list()) {
    text += "[";
    for (std::size_t k = 0; k < value.as_list().size() && text.size() <= limit; ++k) {
      if (k > 0) text += ", ";
      append_short_text(text, value.as_list()[k], limit);
    }
    text += "]";
  } else if (auto record = fields_of(value)) {
    text += "{";
    for (std::size_t k = 0; k < record->fields().size() && text.size() <= limit; ++k) {
      text += fmt::format("{}{} = ", k > 0 ? ", " : "", record->fields()[k].first);
      append_short_text(text, record->fields()[k].second, limit);
    }
    text += "}";
  } else {
    text += to_display(value, limit);
  }
}

std::string short_text(const Value& value, std::size_t limit = report_cell_width) {
  std::string text;
  append_short_text(text, value, limit);
  return text;
}

// A cell: the value's short text, or a summary of a list (record) too long for one.
std::string cell(const Value& value) {
  if (value.is_list() && !value.as_list().empty() &&
      (value.as_list().size() > report_list_rows || is_list_of_records(value) ||
       short_text(value).size() > report_cell_width))
    return summary(value.as_list());
  if ((value.is_record() || value.is_object()) && fields_of(value)) {
    std::string text = short_text(value);
    if (text.size() > report_cell_width)
      return fmt::format("{} fields", fields_of(value)->fields().size());
    return text;
  }
  // Numbers, strings, vectors: their whole text (a vector's size is bounded by the elements
  // limit).
  return short_text(value, std::numeric_limits<std::size_t>::max());
}

// A list that gets its own table below (one row per element): longer than report_list_rows,
// or too long for a cell.
bool is_long_list(const Value& value) {
  return value.is_list() && !value.as_list().empty() &&
         (value.as_list().size() > report_list_rows ||
          short_text(value).size() > report_cell_width);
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

// A long list shown as its own table: its name, and its value in each reported column (absent
// where a column has no such field).
struct Detached {
  std::string name;
  std::vector<std::optional<Value>> columns;
};

// One row per element. Lists of records: a column per field (of the one column that has the
// list; several columns get one table each). Other lists: a column per reported value.
std::string element_table(const std::string& name, const std::vector<std::string>& labels,
                          const std::vector<std::optional<Value>>& columns) {
  std::string text;
  std::vector<std::size_t> scalar_columns;
  for (std::size_t c = 0; c < columns.size(); ++c) {
    if (!columns[c]) continue;
    if (!is_list_of_records(*columns[c])) {
      scalar_columns.push_back(c);
      continue;
    }
    const List& list = columns[c]->as_list();
    std::vector<std::string> fields;
    for (const Value& element : list) {
      const Record record = *fields_of(element);
      for (const auto& field : record.fields())
        if (std::find(fields.begin(), fields.end(), field.first) == fields.end())
          fields.push_back(field.first);
    }
    std::vector<Row> rows;
    Row header{labels.size() > 1 ? fmt::format("{} of {}", name, labels[c]) : name};
    header.insert(header.end(), fields.begin(), fields.end());
    rows.push_back(header);
    for (std::size_t k = 0; k < list.size(); ++k) {
      const Record record = *fields_of(list[k]);
      Row row{std::to_string(k)};
      for (const auto& field : fields) {
        const Value* value = record.find(field);
        row.push_back(value ? cell(*value) : "-");
      }
      rows.push_back(row);
    }
    text += '\n';
    text += layout(rows);
  }
  if (!scalar_columns.empty()) {
    std::size_t length = 0;
    for (std::size_t c : scalar_columns)
      length = std::max(length, columns[c]->is_list() ? columns[c]->as_list().size() : 0);
    std::vector<Row> rows;
    Row header{name};
    for (std::size_t c : scalar_columns) header.push_back(labels[c]);
    rows.push_back(header);
    for (std::size_t k = 0; k < length; ++k) {
      Row row{std::to_string(k)};
      for (std::size_t c : scalar_columns) {
        const Value& value = *columns[c];
        row.push_back(value.is_list() && k < value.as_list().size() ? cell(value.as_list()[k])
                                                                    : "-");
      }
      rows.push_back(row);
    }
    text += '\n';
    text += layout(rows);
  }
  return text;
}

// A record's fields with nested records and short lists of records spread into their own rows:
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
    if (is_list_of_records(value) && value.as_list().size() <= report_list_rows) {
      const List& list = value.as_list();
      for (std::size_t k = 0; k < list.size(); ++k)
        flatten(*fields_of(list[k]), fmt::format("{}[{}].", key, k), out);
      continue;
    }
    out.set(key, value);
  }
}

std::vector<std::string> labels_of(const std::vector<ReportItem>& items) {
  std::vector<std::string> labels;
  for (const auto& item : items) labels.push_back(item.label);
  return labels;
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
  std::vector<Detached> detached;
  for (const auto& name : names) {
    Row row{name};
    Detached list{name, {}};
    bool long_list = false;
    for (const Record& record : records) {
      const Value* value = record.find(name);
      row.push_back(value ? cell(*value) : "-");
      list.columns.push_back(value ? std::optional<Value>(*value) : std::nullopt);
      long_list |= value && is_long_list(*value);
    }
    rows.push_back(row);
    if (long_list) detached.push_back(std::move(list));
  }
  std::string text = layout(rows);
  for (const Detached& list : detached)
    text += element_table(list.name, labels_of(items), list.columns);
  return text;
}

}  // namespace

std::string format_cell_number(double number) {
  return fmt::format("{:.6g}", number == 0 ? 0.0 : number);  // -0 prints as 0
}

std::string format_report(const std::vector<ReportItem>& items) {
  // A value whose whole text would pass the string_bytes limit is an error, as for str(): the
  // table summarises it, but its text is what it is (and the check stops after that much work).
  for (const auto& item : items) to_display(item.value);
  std::vector<Record> records;
  for (const auto& item : items) {
    if (auto fields = fields_of(item.value)) records.push_back(std::move(*fields));
  }
  if (!items.empty() && records.size() == items.size()) return field_table(items, records);
  // One row per value; the lists of records and the long lists get their table below.
  std::vector<Row> rows;
  std::vector<std::size_t> detached;
  for (std::size_t k = 0; k < items.size(); ++k) {
    const Value& value = items[k].value;
    if (is_long_list(value) || is_list_of_records(value)) detached.push_back(k);
    rows.push_back({items[k].label, cell(value)});
  }
  if (detached.size() == items.size()) rows.clear();  // only tables: no summary rows above them
  std::string text = layout(rows);
  // Lists of scalars side by side in one table (a row per element), lists of records each in
  // its own.
  std::vector<std::string> labels;
  std::vector<std::optional<Value>> columns;
  for (std::size_t k : detached) {
    if (is_list_of_records(items[k].value)) {
      text += element_table(items[k].label, {items[k].label}, {items[k].value});
      continue;
    }
    labels.push_back(items[k].label);
    columns.push_back(items[k].value);
  }
  if (!columns.empty()) text += element_table("", labels, columns);
  if (text.starts_with("\n")) text.erase(0, 1);
  return text;
}

}  // namespace fishbone::lang
