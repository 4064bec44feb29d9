#include "cli/parameter_sets.h"

#include <cctype>
#include <fmt/format.h>
#include <map>
#include <optional>

#include "cli/app.h"
#include "cli/script_session.h"
#include "lang/value.h"

namespace fishbone::cli {
namespace {

// Splits "0.2,(1, 2),\"a,b\"" at the commas outside brackets and quotes.
std::vector<std::string> split_values(const std::string& text) {
  std::vector<std::string> values;
  std::string current;
  int depth = 0;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      current += c;
      if (c == '\\' && i + 1 < text.size()) current += text[++i];
      else if (c == '"') quoted = false;
      continue;
    }
    if (c == '"') quoted = true;
    if (c == '(' || c == '[' || c == '{') ++depth;
    if (c == ')' || c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      values.push_back(current);
      current.clear();
      continue;
    }
    current += c;
  }
  values.push_back(current);
  return values;
}

std::string trim(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

// A minimal JSON reader for parameter-set files: objects, strings, numbers, booleans.
class JsonReader {
 public:
  JsonReader(const std::string& text, std::string path) : text_(text), path_(std::move(path)) {}

  struct Node {
    enum class Kind { object, string, scalar } kind = Kind::scalar;
    std::string text;                                  // string contents or scalar text
    std::vector<std::pair<std::string, Node>> fields;  // object members in file order
  };

  Node document() {
    Node node = value();
    skip_space();
    if (position_ != text_.size()) fail("unexpected text after the document");
    return node;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    std::size_t line = 1;
    for (std::size_t i = 0; i < position_ && i < text_.size(); ++i) line += text_[i] == '\n';
    throw InputError{fmt::format("{}:{}: {}", path_, line, message)};
  }
  void skip_space() {
    while (position_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[position_])))
      ++position_;
  }
  void expect(char c) {
    skip_space();
    if (position_ >= text_.size() || text_[position_] != c) fail(fmt::format("expected '{}'", c));
    ++position_;
  }
  std::string string() {
    expect('"');
    std::string out;
    while (position_ < text_.size() && text_[position_] != '"') {
      char c = text_[position_++];
      if (c == '\\') {
        if (position_ >= text_.size()) fail("unterminated string");
        const char e = text_[position_++];
        c = e == 'n' ? '\n' : e == 't' ? '\t' : e;  // \" \\ \/ and the common escapes
      }
      out += c;
    }
    if (position_ >= text_.size()) fail("unterminated string");
    ++position_;
    return out;
  }
  Node value() {
    skip_space();
    if (position_ >= text_.size()) fail("unexpected end of file");
    Node node;
    if (text_[position_] == '{') {
      node.kind = Node::Kind::object;
      ++position_;
      skip_space();
      if (position_ < text_.size() && text_[position_] == '}') {
        ++position_;
        return node;
      }
      for (;;) {
        std::string key = string();
        expect(':');
        node.fields.emplace_back(std::move(key), value());
        skip_space();
        if (position_ < text_.size() && text_[position_] == ',') {
          ++position_;
          continue;
        }
        expect('}');
        return node;
      }
    }
    if (text_[position_] == '"') {
      node.kind = Node::Kind::string;
      node.text = string();
      return node;
    }
    const std::size_t start = position_;
    while (position_ < text_.size() && (std::isalnum(static_cast<unsigned char>(text_[position_])) ||
                                        std::string_view("+-.").find(text_[position_]) !=
                                            std::string_view::npos))
      ++position_;
    node.text = text_.substr(start, position_ - start);
    if (node.text.empty()) fail("expected a value");
    if (node.text == "null") fail("null is not a parameter value");
    return node;
  }

  const std::string& text_;
  std::string path_;
  std::size_t position_ = 0;
};

}  // namespace

std::string folder_name(const std::string& text) {
  std::string name;
  for (unsigned char c : text)
    name += (std::isalnum(c) || std::string_view(".,=+-_").find(static_cast<char>(c)) !=
                                    std::string_view::npos)
                ? static_cast<char>(c)
                : '_';
  return name;
}

std::vector<Variant> sweep_variants(const std::vector<std::string>& sweeps) {
  std::vector<Variant> variants{Variant{}};
  for (const auto& sweep : sweeps) {
    const auto equals = sweep.find('=');
    if (equals == std::string::npos || equals == 0)
      throw InputError{"--sweep takes name=value,value,..., not '" + sweep + "'"};
    const std::string name = trim(sweep.substr(0, equals));
    std::vector<Variant> product;
    for (const auto& variant : variants)
      for (const auto& raw : split_values(sweep.substr(equals + 1))) {
        const std::string value = trim(raw);
        if (value.empty()) throw InputError{"--sweep " + name + ": an empty value"};
        Variant next = variant;
        next.assignments.push_back(name + "=" + value);
        if (!next.name.empty()) next.name += '_';
        next.name += folder_name(name + "=" + value);
        product.push_back(std::move(next));
      }
    variants = std::move(product);
  }
  return variants;
}

std::vector<Variant> parameter_set_variants(const std::string& path, const std::string& only) {
  const std::string text = read_text_file(path);
  JsonReader reader(text, path);
  const JsonReader::Node document = reader.document();
  const JsonReader::Node* sets = nullptr;
  if (document.kind == JsonReader::Node::Kind::object)
    for (const auto& [key, node] : document.fields)
      if (key == "parameterSets" && node.kind == JsonReader::Node::Kind::object) sets = &node;
  if (!sets) throw InputError{path + ": no \"parameterSets\" object"};
  std::vector<Variant> variants;
  std::vector<std::string> names;
  for (const auto& [set_name, set] : sets->fields) {
    names.push_back(set_name);
    if (!only.empty() && set_name != only) continue;
    if (set.kind != JsonReader::Node::Kind::object)
      throw InputError{path + ": parameter set \"" + set_name + "\" is not an object"};
    Variant variant{folder_name(set_name), {}};
    for (const auto& [param, value] : set.fields) {
      if (value.kind == JsonReader::Node::Kind::object)
        throw InputError{path + ": \"" + set_name + "\"." + param + " must be a value"};
      variant.assignments.push_back(param + "=" + value.text);
    }
    variants.push_back(std::move(variant));
  }
  if (!only.empty() && variants.empty()) {
    std::string known;
    for (const auto& name : names) known += (known.empty() ? "" : ", ") + name;
    throw InputError{path + ": no parameter set named \"" + only + "\" (the file has: " + known + ")"};
  }
  if (variants.empty()) throw InputError{path + ": no parameter sets"};
  return variants;
}

}  // namespace fishbone::cli
