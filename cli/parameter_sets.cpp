#include "cli/parameter_sets.h"

#include <fmt/format.h>
#include <cctype>
#include <map>
#include <optional>
#include <set>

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
      if (c == '\\' && i + 1 < text.size())
        current += text[++i];
      else if (c == '"')
        quoted = false;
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

// A JSON value of a parameter-set file: an object, a string or a scalar (number, boolean).
struct JsonNode {
  enum class Kind { object, string, scalar } kind = Kind::scalar;
  std::string text;           // string contents or scalar text
  struct Field;               // a member: its key and its value (JsonNode is incomplete here)
  std::vector<Field> fields;  // object members in file order
};
struct JsonNode::Field {
  std::string key;
  JsonNode value;
};

// A minimal JSON reader for parameter-set files: objects, strings, numbers, booleans.
class JsonReader {
 public:
  JsonReader(const std::string& text, std::string path, std::uint64_t max_depth)
      : text_(text), path_(std::move(path)), max_depth_(max_depth) {}

  using Node = JsonNode;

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
        if (e == 'u') {
          append_utf8(out, code_point());
          continue;
        }
        c = e == 'n'   ? '\n'
            : e == 't' ? '\t'
            : e == 'r' ? '\r'
            : e == 'b' ? '\b'
            : e == 'f' ? '\f'
                       : e;
      }
      out += c;
    }
    if (position_ >= text_.size()) fail("unterminated string");
    ++position_;
    return out;
  }
  // The four hex digits after "\u" (and a low surrogate's after a high one) as a code point;
  // a lone surrogate becomes U+FFFD.
  std::uint32_t code_point() {
    const auto hex4 = [&]() -> std::uint32_t {
      if (text_.size() - position_ < 4) fail("\\u needs four hex digits");
      std::uint32_t value = 0;
      for (int k = 0; k < 4; ++k) {
        const char h = text_[position_++];
        const int digit = std::isdigit(static_cast<unsigned char>(h)) ? h - '0'
                          : (h >= 'a' && h <= 'f')                    ? h - 'a' + 10
                          : (h >= 'A' && h <= 'F')                    ? h - 'A' + 10
                                                                      : -1;
        if (digit < 0) fail("\\u needs four hex digits");
        value = value * 16 + static_cast<std::uint32_t>(digit);
      }
      return value;
    };
    const std::uint32_t first = hex4();
    if (first >= 0xD800 && first <= 0xDBFF && text_.compare(position_, 2, "\\u") == 0) {
      position_ += 2;
      const std::uint32_t second = hex4();
      if (second >= 0xDC00 && second <= 0xDFFF)
        return 0x10000 + ((first - 0xD800) << 10) + (second - 0xDC00);
      return 0xFFFD;
    }
    return first >= 0xD800 && first <= 0xDFFF ? 0xFFFD : first;
  }
  static void append_utf8(std::string& out, std::uint32_t code) {
    if (code < 0x80) {
      out += static_cast<char>(code);
    } else if (code < 0x800) {
      out += static_cast<char>(0xC0 | (code >> 6));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else if (code < 0x10000) {
      out += static_cast<char>(0xE0 | (code >> 12));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    } else {
      out += static_cast<char>(0xF0 | (code >> 18));
      out += static_cast<char>(0x80 | ((code >> 12) & 0x3F));
      out += static_cast<char>(0x80 | ((code >> 6) & 0x3F));
      out += static_cast<char>(0x80 | (code & 0x3F));
    }
  }

  Node value() {
    skip_space();
    if (position_ >= text_.size()) fail("unexpected end of file");
    Node node;
    if (text_[position_] == '{') {
      // Objects nest by recursion: bounded, so a hostile file cannot overflow the stack.
      if (++depth_ > max_depth_)
        fail(lang::limit_message(fmt::format("the JSON nests deeper than {} levels", max_depth_),
                                 "json_depth", max_depth_));
      struct Leave {
        std::uint64_t& depth;
        ~Leave() { --depth; }
      } leave{depth_};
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
        Node member = value();
        node.fields.push_back({std::move(key), std::move(member)});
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
    while (position_ < text_.size() &&
           (std::isalnum(static_cast<unsigned char>(text_[position_])) ||
            std::string_view("+-.").find(text_[position_]) != std::string_view::npos))
      ++position_;
    node.text = text_.substr(start, position_ - start);
    if (node.text.empty()) fail("expected a value");
    if (node.text == "null") fail("null is not a parameter value");
    return node;
  }

  const std::string& text_;
  std::string path_;
  std::uint64_t max_depth_;
  std::uint64_t depth_ = 0;
  std::size_t position_ = 0;
};

// Makes the folder names of `variants` distinct: a later variant whose name is taken gets
// "_2", "_3", ... (so two sweep values that sanitise alike never overwrite each other).
void make_names_unique(std::vector<Variant>& variants) {
  std::set<std::string> taken;
  for (auto& variant : variants) {
    std::string name = variant.name;
    for (int k = 2; taken.contains(name); ++k) name = fmt::format("{}_{}", variant.name, k);
    taken.insert(name);
    variant.name = std::move(name);
  }
}

void check_variant_count(double count, const lang::ResourceLimits& limits, const char* what) {
  if (count > static_cast<double>(limits.variants))
    throw InputError{
        lang::limit_message(fmt::format("{} make {} variants", what, lang::format_number(count)),
                            "variants", limits.variants)};
}

std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t hash = 1469598103934665603ull;
  for (unsigned char c : text) hash = (hash ^ c) * 1099511628211ull;
  return hash;
}

}  // namespace

std::string folder_name(const std::string& text) {
  std::string name;
  for (unsigned char c : text)
    name += (std::isalnum(c) ||
             std::string_view(".,=+-_").find(static_cast<char>(c)) != std::string_view::npos)
                ? static_cast<char>(c)
                : '_';
  // Never ".", "..", a hidden folder or an empty name; short enough for any file system.
  if (name.empty() || name.front() == '.') name.insert(name.begin(), '_');
  constexpr std::size_t longest = 120;
  if (name.size() > longest)
    name = fmt::format("{}_{:016x}", name.substr(0, longest - 17), fnv1a(text));
  return name;
}

std::vector<Variant> sweep_variants(const std::vector<std::string>& sweeps,
                                    const lang::ResourceLimits& limits) {
  double count = 1;  // counted first: three sweeps of 1000 values would be 10^9 variants
  for (const auto& sweep : sweeps)
    count *= static_cast<double>(split_values(sweep.substr(sweep.find('=') + 1)).size());
  check_variant_count(count, limits, "the sweeps");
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
  make_names_unique(variants);
  return variants;
}

std::vector<Variant> parameter_set_variants(const std::string& path, const std::string& only,
                                            const lang::ResourceLimits& limits) {
  return parameter_sets_from_text(read_text_file(path), path, only, limits);
}

std::vector<Variant> parameter_sets_from_text(const std::string& text, const std::string& path,
                                              const std::string& only,
                                              const lang::ResourceLimits& limits) {
  JsonReader reader(text, path, limits.json_depth);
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
    throw InputError{path + ": no parameter set named \"" + only + "\" (the file has: " + known +
                     ")"};
  }
  if (variants.empty()) throw InputError{path + ": no parameter sets"};
  check_variant_count(static_cast<double>(variants.size()), limits, "the parameter sets");
  make_names_unique(variants);
  return variants;
}

}  // namespace fishbone::cli
