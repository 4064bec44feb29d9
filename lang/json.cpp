#include "lang/json.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "lang/errors.h"

namespace fishbone::lang {
namespace {

std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "\\\"";
        break;
      case '\\':
        out += "\\\\";
        break;
      case '\n':
        out += "\\n";
        break;
      case '\t':
        out += "\\t";
        break;
      case '\r':
        out += "\\r";
        break;
      default:
        if (static_cast<unsigned char>(c) < 0x20) {
          out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
        } else {
          out += c;
        }
    }
  }
  return out + '"';
}

std::string json_number(double number) {
  return std::isfinite(number) ? format_number(number) : "null";
}

bool is_scalar(const Value& value) {
  return value.is_number() || value.is_string() || value.is_bool();
}

class JsonWriter {
 public:
  explicit JsonWriter(int indent) : indent_(indent) {}

  std::string write(const Value& value, int level) const {
    switch (value.kind()) {
      case ValueKind::number:
        return json_number(value.as_number());
      case ValueKind::string:
        return json_string(value.as_string());
      case ValueKind::boolean:
        return value.as_bool() ? "true" : "false";
      case ValueKind::vector: {
        List components(value.as_vector().begin(), value.as_vector().end());
        return array(components, level);
      }
      case ValueKind::list:
        return array(value.as_list(), level);
      case ValueKind::record:
        return object(value.as_record(), level);
      case ValueKind::function:
        throw ValueError(
            fmt::format("{} cannot be written as JSON", value.as_function()->describe()));
      case ValueKind::object: {
        const auto fields = value.as_object()->to_record();
        if (!fields) {
          throw ValueError(fmt::format("{} cannot be written as JSON",
                                       with_article(value.as_object()->type_name())));
        }
        return object(*fields, level);
      }
    }
    return "null";
  }

 private:
  std::string newline(int level) const {
    if (indent_ <= 0) return "";
    std::string text(1, '\n');
    text.append(static_cast<std::size_t>(indent_ * level), ' ');
    return text;
  }

  std::string array(const List& elements, int level) const {
    if (elements.empty()) return "[]";
    const bool inline_ = indent_ <= 0 || std::all_of(elements.begin(), elements.end(), is_scalar);
    std::string out = "[";
    for (std::size_t i = 0; i < elements.size(); ++i) {
      if (i > 0) out += inline_ ? ", " : ",";
      if (!inline_) out += newline(level + 1);
      out += write(elements[i], level + 1);
    }
    return out + (inline_ ? "" : newline(level)) + "]";
  }

  std::string object(const Record& record, int level) const {
    if (record.size() == 0) return "{}";
    std::string out = "{";
    for (std::size_t i = 0; i < record.fields().size(); ++i) {
      const auto& [name, field] = record.fields()[i];
      if (i > 0) out += indent_ > 0 ? "," : ", ";
      out += newline(level + 1);
      out += json_string(name) + ": " + write(field, level + 1);
    }
    return out + newline(level) + "}";
  }

  int indent_;
};

}  // namespace

std::string to_json(const Value& value, int indent) {
  return JsonWriter(indent).write(value, 0);
}

}  // namespace fishbone::lang
