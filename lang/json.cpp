#include "lang/json.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "lang/errors.h"
#include "lang/limits.h"

namespace fishbone::lang {
namespace {

// The length of the well-formed UTF-8 sequence at text[i], or 0 when the bytes there are not
// one (a stray continuation byte, a truncated or overlong sequence, a surrogate, > U+10FFFF).
std::size_t utf8_sequence(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char lead = byte(i);
  if (lead < 0x80) return 1;
  std::size_t length = 0;
  unsigned char low = 0x80, high = 0xBF;  // the allowed range of the second byte
  if (lead >= 0xC2 && lead <= 0xDF) {
    length = 2;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    length = 3;
    if (lead == 0xE0) low = 0xA0;   // no overlong forms
    if (lead == 0xED) high = 0x9F;  // no surrogates
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    length = 4;
    if (lead == 0xF0) low = 0x90;
    if (lead == 0xF4) high = 0x8F;  // at most U+10FFFF
  } else {
    return 0;
  }
  if (i + length > text.size()) return 0;
  if (byte(i + 1) < low || byte(i + 1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return length;
}

// A JSON string literal; bytes that are not UTF-8 become U+FFFD (as "\ufffd"), so the text is
// always valid UTF-8 and valid JSON.
void append_json_string(std::string& out, std::string_view text) {
  out += '"';
  for (std::size_t i = 0; i < text.size();) {
    const char c = text[i];
    const std::size_t length = utf8_sequence(text, i);
    if (length == 0) {
      out += "\\ufffd";
      ++i;
      continue;
    }
    if (length > 1) {
      out.append(text.substr(i, length));
      i += length;
      continue;
    }
    ++i;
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
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f)
          out += fmt::format("\\u{:04x}", static_cast<unsigned>(c));
        else
          out += c;
    }
  }
  out += '"';
}

bool is_scalar(const Value& value) {
  return value.is_number() || value.is_string() || value.is_bool();
}

// Writes into one string and refuses to pass `max_bytes` (a value sharing its nodes can be
// exponentially long as text), so it stops after at most that much work.
class JsonWriter {
 public:
  JsonWriter(int indent, std::uint64_t max_bytes) : indent_(indent), max_bytes_(max_bytes) {}

  void write(const Value& value, int level) {
    check_size();
    switch (value.kind()) {
      case ValueKind::number:
        out_ += std::isfinite(value.as_number()) ? format_number(value.as_number()) : "null";
        return;
      case ValueKind::string:
        append_json_string(out_, value.as_string());
        return;
      case ValueKind::boolean:
        out_ += value.as_bool() ? "true" : "false";
        return;
      case ValueKind::vector: {
        List components(value.as_vector().begin(), value.as_vector().end());
        array(components, level);
        return;
      }
      case ValueKind::list:
        array(value.as_list(), level);
        return;
      case ValueKind::record:
        object(value.as_record(), level);
        return;
      case ValueKind::function:
        throw ValueError(
            fmt::format("{} cannot be written as JSON", value.as_function()->describe()));
      case ValueKind::object: {
        const auto fields = value.as_object()->to_record();
        if (!fields) {
          throw ValueError(fmt::format("{} cannot be written as JSON",
                                       with_article(value.as_object()->type_name())));
        }
        object(*fields, level);
        return;
      }
    }
  }

  std::string take() {
    check_size();
    return std::move(out_);
  }

 private:
  void check_size() const {
    if (out_.size() > max_bytes_)
      throw ValueError(limit_message("the JSON text is too long", "string_bytes", max_bytes_));
  }

  void newline(int level) {
    if (indent_ <= 0) return;
    out_ += '\n';
    out_.append(static_cast<std::size_t>(indent_ * level), ' ');
  }

  void array(const List& elements, int level) {
    if (elements.empty()) {
      out_ += "[]";
      return;
    }
    const bool inline_ = indent_ <= 0 || std::all_of(elements.begin(), elements.end(), is_scalar);
    out_ += '[';
    for (std::size_t i = 0; i < elements.size(); ++i) {
      if (i > 0) out_ += inline_ ? ", " : ",";
      if (!inline_) newline(level + 1);
      write(elements[i], level + 1);
    }
    if (!inline_) newline(level);
    out_ += ']';
  }

  void object(const Record& record, int level) {
    if (record.size() == 0) {
      out_ += "{}";
      return;
    }
    out_ += '{';
    for (std::size_t i = 0; i < record.fields().size(); ++i) {
      const auto& [name, field] = record.fields()[i];
      if (i > 0) out_ += indent_ > 0 ? "," : ", ";
      newline(level + 1);
      append_json_string(out_, name);
      out_ += ": ";
      write(field, level + 1);
    }
    newline(level);
    out_ += '}';
  }

  int indent_;
  std::uint64_t max_bytes_;
  std::string out_;
};

}  // namespace

std::string to_json(const Value& value, int indent, std::uint64_t max_bytes) {
  JsonWriter writer(indent, max_bytes);
  writer.write(value, 0);
  return writer.take();
}

std::string to_json(const Value& value, int indent) {
  return to_json(value, indent, default_limits().string_bytes);
}

}  // namespace fishbone::lang
