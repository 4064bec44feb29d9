// The editor grammars of editors/ checked against the language's lexical structure
// (docs/language.md, "Lexical structure"): every comment, string, number and keyword of the
// bundled scripts gets its class from the VS Code TextMate grammar (run by a small TextMate
// tokeniser below: match, begin/end, captures, includes) and from the Vim syntax file (Vim in
// batch mode). Both key on the first-line marker `#!fishbone`, not on the extension the fish
// shell's files share.

#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <optional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

std::string read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

// ---- A small JSON reader (enough for the grammar files).
struct Json {
  enum class Kind { null, boolean, number, string, array, object } kind = Kind::null;
  std::string text;
  std::vector<Json> items;
  std::vector<std::pair<std::string, Json>> fields;
  const Json* get(const std::string& key) const {
    for (const auto& [name, value] : fields)
      if (name == key) return &value;
    return nullptr;
  }
  // The field `key`, which must be there.
  const Json& at(const std::string& key) const {
    const Json* value = get(key);
    if (!value) throw std::runtime_error("JSON: no field " + key);
    return *value;
  }
};

class JsonReader {
 public:
  explicit JsonReader(std::string text) : text_(std::move(text)) {}
  Json read() {
    Json value = next();
    skip();
    if (at_ != text_.size()) throw std::runtime_error("JSON: trailing text");
    return value;
  }

 private:
  void skip() {
    while (at_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[at_]))) ++at_;
  }
  char peek() {
    skip();
    if (at_ >= text_.size()) throw std::runtime_error("JSON: unexpected end");
    return text_[at_];
  }
  void expect(char c) {
    if (peek() != c) throw std::runtime_error(std::string("JSON: expected ") + c);
    ++at_;
  }
  std::string string() {
    expect('"');
    std::string out;
    while (at_ < text_.size() && text_[at_] != '"') {
      char c = text_[at_++];
      if (c == '\\') {
        const char e = text_[at_++];
        switch (e) {
          case 'n':
            c = '\n';
            break;
          case 't':
            c = '\t';
            break;
          case 'u':
            throw std::runtime_error("JSON: \\u escapes are not used in the grammars");
          default:
            c = e;  // \\ \" \/
        }
      }
      out += c;
    }
    expect('"');
    return out;
  }
  Json next() {
    Json value;
    const char c = peek();
    if (c == '{') {
      value.kind = Json::Kind::object;
      ++at_;
      while (peek() != '}') {
        std::string key = string();
        expect(':');
        value.fields.emplace_back(std::move(key), next());
        if (peek() == ',') ++at_;
      }
      ++at_;
    } else if (c == '[') {
      value.kind = Json::Kind::array;
      ++at_;
      while (peek() != ']') {
        value.items.push_back(next());
        if (peek() == ',') ++at_;
      }
      ++at_;
    } else if (c == '"') {
      value.kind = Json::Kind::string;
      value.text = string();
    } else {
      const std::size_t begin = at_;
      while (at_ < text_.size() && std::string(",]} \n\r\t").find(text_[at_]) == std::string::npos)
        ++at_;
      value.text = text_.substr(begin, at_ - begin);
      value.kind = value.text == "true" || value.text == "false" ? Json::Kind::boolean
                   : value.text == "null"                        ? Json::Kind::null
                                                                 : Json::Kind::number;
    }
    return value;
  }
  std::string text_;
  std::size_t at_ = 0;
};

// ---- A TextMate tokeniser: every byte of a line gets its scopes, outermost first.
class TextMate {
 public:
  explicit TextMate(const Json& grammar) : grammar_(grammar) { root_ = compile(grammar); }

  using Scopes = std::vector<std::string>;
  // One line (no newline); `stack` carries open begin/end rules across lines.
  std::vector<Scopes> tokenise(const std::string& line) {
    line_begin_ = line.begin();
    std::vector<Scopes> scopes(line.size());
    std::size_t at = 0;
    while (at <= line.size()) {
      const Rule* open = stack_.empty() ? nullptr : stack_.back();
      const auto& candidates = open ? patterns(*open) : patterns(*root_);
      std::optional<std::smatch> end;
      if (open) end = search(*open->end, line, at);
      const Rule* best = nullptr;
      std::smatch best_match;
      for (const Rule* rule : candidates) {
        const auto found = search(rule->match ? *rule->match : *rule->begin, line, at);
        if (!found) continue;
        if (!best || found->position(0) < best_match.position(0)) {
          best = rule;
          best_match = *found;
        }
      }
      // The bytes before the next match have the scopes that are open.
      const std::size_t next =
          at + static_cast<std::size_t>(std::min(end ? end->position(0) : line.size(),
                                                 best ? best_match.position(0) : line.size()));
      for (std::size_t i = at; i < next && i < line.size(); ++i) scopes[i] = current();
      if (end && (!best || end->position(0) <= best_match.position(0))) {
        paint(scopes, *end, current(), open->name, {});
        stack_.pop_back();
        at = advance(at, *end);
        continue;
      }
      if (!best) break;
      if (best->match) {
        paint(scopes, best_match, current(), best->name, best->captures);
      } else {
        paint(scopes, best_match, current(), best->name, best->captures);
        stack_.push_back(best);
      }
      at = advance(at, best_match);
    }
    // Bytes no rule matched take the scopes that are open.
    for (auto& s : scopes)
      if (s.empty()) s = current();
    return scopes;
  }

 private:
  struct Rule {
    std::string name;
    std::optional<std::regex> match, begin, end;
    std::map<std::size_t, std::string> captures;
    std::vector<std::string> includes;  // "#key"
    std::vector<std::unique_ptr<Rule>> children;
  };

  std::unique_ptr<Rule> compile(const Json& json) {
    auto rule = std::make_unique<Rule>();
    if (const Json* name = json.get("name")) rule->name = name->text;
    if (const Json* match = json.get("match")) rule->match.emplace(match->text);
    if (const Json* begin = json.get("begin")) rule->begin.emplace(begin->text);
    if (const Json* end = json.get("end")) rule->end.emplace(end->text);
    if (const Json* captures = json.get("captures")) {
      for (const auto& [index, capture] : captures->fields)
        rule->captures[std::stoul(index)] = capture.at("name").text;
    }
    if (const Json* include = json.get("include")) rule->includes.push_back(include->text);
    if (const Json* list = json.get("patterns")) {
      for (const Json& item : list->items) rule->children.push_back(compile(item));
    }
    return rule;
  }

  const Rule& repository(const std::string& include) {
    REQUIRE(include.rfind('#', 0) == 0);
    const std::string key = include.substr(1);
    if (!repository_.count(key)) {
      repository_[key] = compile(grammar_.at("repository").at(key));
    }
    return *repository_[key];
  }

  // The match and begin rules a rule's patterns offer, includes and groups expanded, in order.
  const std::vector<const Rule*>& patterns(const Rule& rule) {
    auto& found = flattened_[&rule];
    if (!found.empty()) return found;
    std::vector<const Rule*> out;
    for (const auto& child : rule.children) expand(*child, out);
    found = out;
    return found;
  }
  void expand(const Rule& rule, std::vector<const Rule*>& out) {
    for (const auto& include : rule.includes) expand(repository(include), out);
    if (rule.match || rule.begin) {
      out.push_back(&rule);
      return;
    }
    for (const auto& child : rule.children) expand(*child, out);
  }

  Scopes current() const {
    Scopes scopes{"source.fishbone"};
    for (const Rule* rule : stack_)
      if (!rule->name.empty()) scopes.push_back(rule->name);
    return scopes;
  }

  static std::optional<std::smatch> search(const std::regex& regex, const std::string& line,
                                           std::size_t at) {
    std::smatch match;
    const auto flags =
        at > 0 ? std::regex_constants::match_prev_avail : std::regex_constants::match_default;
    if (!std::regex_search(line.begin() + static_cast<std::ptrdiff_t>(at), line.end(), match, regex,
                           flags))
      return std::nullopt;
    return match;  // positions relative to `at`
  }

  static std::size_t advance(std::size_t at, const std::smatch& match) {
    const std::size_t end = static_cast<std::size_t>(match[0].second - match[0].first) +
                            static_cast<std::size_t>(match.position(0)) + at;
    return end > at ? end : at + 1;
  }

  void paint(std::vector<Scopes>& scopes, const std::smatch& match, const Scopes& base,
             const std::string& name, const std::map<std::size_t, std::string>& captures) {
    const auto line_begin = line_begin_;
    auto set = [&](std::size_t from, std::size_t to, const std::string& scope) {
      for (std::size_t i = from; i < to && i < scopes.size(); ++i) {
        if (scopes[i].empty()) scopes[i] = base;
        if (!name.empty() && (scopes[i].size() == base.size())) scopes[i].push_back(name);
        if (!scope.empty()) scopes[i].push_back(scope);
      }
    };
    const std::size_t from = static_cast<std::size_t>(match[0].first - line_begin);
    const std::size_t to = static_cast<std::size_t>(match[0].second - line_begin);
    set(from, to, "");
    for (const auto& [index, scope] : captures) {
      if (index >= match.size() || !match[index].matched) continue;
      set(static_cast<std::size_t>(match[index].first - line_begin),
          static_cast<std::size_t>(match[index].second - line_begin), scope);
    }
  }
  const Json& grammar_;
  std::unique_ptr<Rule> root_;
  std::map<std::string, std::unique_ptr<Rule>> repository_;
  std::map<const Rule*, std::vector<const Rule*>> flattened_;
  std::vector<const Rule*> stack_;
  std::string::const_iterator line_begin_;
};

// ---- The reference: the language's lexical classes, byte by byte.
enum class Class { other, comment, string, number, keyword, name };

const std::set<std::string> keywords = {"use",   "param", "fn",     "if",     "then", "else",
                                        "let",   "in",    "and",    "or",     "not",  "true",
                                        "false", "save",  "render", "report", "to"};

bool word_char(char c) {
  return std::isalnum(static_cast<unsigned char>(c)) || c == '_';
}

std::vector<Class> reference(const std::string& line) {
  std::vector<Class> classes(line.size(), Class::other);
  std::size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    if (c == '#') {
      std::fill(classes.begin() + static_cast<std::ptrdiff_t>(i), classes.end(), Class::comment);
      break;
    }
    if (c == '"') {
      std::size_t j = i + 1;
      while (j < line.size() && line[j] != '"') j += line[j] == '\\' ? 2 : 1;
      j = std::min(j + 1, line.size());
      std::fill(classes.begin() + static_cast<std::ptrdiff_t>(i),
                classes.begin() + static_cast<std::ptrdiff_t>(j), Class::string);
      i = j;
      continue;
    }
    if (word_char(c)) {
      std::size_t j = i;
      while (j < line.size() && word_char(line[j])) ++j;
      Class kind = Class::name;
      if (std::isdigit(static_cast<unsigned char>(c))) {
        kind = Class::number;
        j = i;
        while (j < line.size() && std::isdigit(static_cast<unsigned char>(line[j]))) ++j;
        if (j + 1 < line.size() && line[j] == '.' &&
            std::isdigit(static_cast<unsigned char>(line[j + 1]))) {
          ++j;
          while (j < line.size() && std::isdigit(static_cast<unsigned char>(line[j]))) ++j;
        }
        if (j < line.size() && (line[j] == 'e' || line[j] == 'E')) {
          std::size_t k = j + 1;
          if (k < line.size() && (line[k] == '+' || line[k] == '-')) ++k;
          if (k < line.size() && std::isdigit(static_cast<unsigned char>(line[k]))) {
            j = k;
            while (j < line.size() && std::isdigit(static_cast<unsigned char>(line[j]))) ++j;
          }
        }
      } else if (keywords.count(line.substr(i, j - i))) {
        kind = Class::keyword;
      }
      std::fill(classes.begin() + static_cast<std::ptrdiff_t>(i),
                classes.begin() + static_cast<std::ptrdiff_t>(j), kind);
      i = j;
      continue;
    }
    ++i;
  }
  return classes;
}

const char* class_name(Class c) {
  switch (c) {
    case Class::comment:
      return "comment";
    case Class::string:
      return "string";
    case Class::number:
      return "number";
    case Class::keyword:
      return "keyword";
    case Class::name:
      return "name";
    case Class::other:
      return "other";
  }
  return "other";
}

Class textmate_class(const TextMate::Scopes& scopes) {
  for (const auto& scope : scopes) {
    if (scope.rfind("comment", 0) == 0) return Class::comment;
    if (scope.rfind("string", 0) == 0) return Class::string;
  }
  const std::string& inner = scopes.back();
  if (inner.rfind("constant.numeric", 0) == 0) return Class::number;
  for (const char* prefix : {"keyword.control", "keyword.other", "keyword.declaration",
                             "keyword.operator.logical", "constant.language"}) {
    if (inner.rfind(prefix, 0) == 0) return Class::keyword;
  }
  if (inner.rfind("keyword.operator", 0) == 0) return Class::other;
  return Class::name;
}

Class vim_class(const std::string& group) {
  static const std::map<std::string, Class> groups = {
      {"fishboneComment", Class::comment},     {"fishboneMarker", Class::comment},
      {"fishboneTodo", Class::comment},        {"fishboneString", Class::string},
      {"fishboneEscape", Class::string},       {"fishboneNumber", Class::number},
      {"fishboneInclude", Class::keyword},     {"fishboneConditional", Class::keyword},
      {"fishboneLet", Class::keyword},         {"fishboneEffect", Class::keyword},
      {"fishboneDeclaration", Class::keyword}, {"fishboneLogical", Class::keyword},
      {"fishboneBoolean", Class::keyword},     {"fishboneOperator", Class::other},
  };
  const auto found = groups.find(group);
  return found == groups.end() ? Class::name : found->second;
}

// Where the classes of a line disagree with the reference (names and other bytes may be
// anything but a comment, string, number or keyword); empty when they agree.
template <typename Classify>
std::string disagreement(const std::string& line, std::size_t count, Classify classify) {
  const auto expected = reference(line);
  for (std::size_t i = 0; i < line.size() && i < count; ++i) {
    const Class got = classify(i);
    const Class want = expected[i];
    const bool plain = want == Class::name || want == Class::other;
    const bool ok = plain ? (got == Class::name || got == Class::other) : got == want;
    if (!ok) {
      return "column " + std::to_string(i + 1) + ": " + class_name(got) + " instead of " +
             class_name(want) + " in: " + line;
    }
  }
  return {};
}

std::vector<fs::path> scripts() {
  std::vector<fs::path> files;
  for (const char* folder :
       {"examples", "stdlib", "tests/lang_scripts", "tests/lang_scripts/modules"}) {
    for (const auto& entry : fs::directory_iterator(fs::path(FISHBONE_SOURCE_DIR) / folder))
      if (entry.path().extension() == ".fish") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

const std::string editors = FISHBONE_SOURCE_DIR "/editors";

// Runs Vim in batch mode on `file` with editors/vim on its runtime path; the dump's lines. The
// scripts of the language tests have no marker (their diagnostics' line numbers are pinned):
// `force` sets their filetype.
std::vector<std::string> vim_dump(const fs::path& file, bool force = false) {
  const fs::path dump = fs::temp_directory_path() / ("fishbone-vim-" + std::to_string(::getpid()));
  const std::string command =
      "DUMP='" + dump.string() + "' vim -N -u NONE -i NONE -es --cmd 'set rtp^=" + editors +
      "/vim' -c 'filetype on' -c 'syntax on' -c 'edit " + file.string() + "' -c '" +
      (force ? "set filetype=fishbone" : "") +
      "' -c 'source " FISHBONE_SOURCE_DIR "/tests/editors/syntax_dump.vim' -c 'qa!' < /dev/null";
  REQUIRE(std::system(command.c_str()) == 0);
  auto lines = lines_of(read(dump));
  fs::remove(dump);
  return lines;
}

std::vector<std::string> split(const std::string& text, char separator) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(text);
  while (std::getline(in, part, separator)) parts.push_back(part);
  if (!text.empty() && text.back() == separator) parts.push_back("");
  return parts;
}

}  // namespace

TEST_CASE("editors: the TextMate grammar classes every token of the bundled scripts") {
  const Json grammar =
      JsonReader(read(editors + "/vscode/syntaxes/fishbone.tmLanguage.json")).read();
  CHECK(grammar.at("scopeName").text == "source.fishbone");
  std::size_t lines = 0;
  for (const auto& file : scripts()) {
    TextMate textmate(grammar);
    for (const auto& line : lines_of(read(file))) {
      const auto scopes = textmate.tokenise(line);
      INFO(file.filename().string());
      CHECK(disagreement(line, scopes.size(),
                         [&](std::size_t i) { return textmate_class(scopes[i]); }) == "");
      ++lines;
    }
  }
  CHECK(lines > 500);
}

TEST_CASE("editors: the TextMate grammar's finer scopes on one line") {
  const Json grammar =
      JsonReader(read(editors + "/vscode/syntaxes/fishbone.tmLanguage.json")).read();
  TextMate textmate(grammar);
  const std::string line = "fn edit(r = 2) = reshape(grid, a, b, fillet(r), taper = 0) # done";
  const auto scopes = textmate.tokenise(line);
  auto at = [&](const std::string& word) { return scopes[line.find(word)].back(); };
  CHECK(at("fn") == "keyword.declaration.fn.fishbone");
  CHECK(at("edit") == "entity.name.function.fishbone");
  CHECK(at("reshape") == "entity.name.function.call.fishbone");
  CHECK(at("taper") == "variable.parameter.named.fishbone");
  CHECK(at("grid") == "variable.other.fishbone");
  CHECK(at("# done") == "comment.line.number-sign.fishbone");
}

TEST_CASE("editors: the marker #!fishbone, not the extension, selects the language") {
  const Json package = JsonReader(read(editors + "/vscode/package.json")).read();
  const Json& language = package.at("contributes").at("languages").items.at(0);
  CHECK(language.at("id").text == "fishbone");
  CHECK(language.get("extensions") == nullptr);  // .fish belongs to the fish shell too
  const std::regex first_line(language.at("firstLine").text);
  CHECK(std::regex_search("#!fishbone", first_line));
  CHECK(std::regex_search("# fishbone: round the long edge", first_line));
  CHECK_FALSE(std::regex_search("#!/usr/bin/env fish", first_line));
  CHECK_FALSE(std::regex_search("# fishbones are nice", first_line));
  CHECK_FALSE(std::regex_search("function fish_prompt", first_line));
  // Every script of the examples and of the stdlib starts with the marker.
  for (const auto& file : scripts()) {
    if (file.string().find("/tests/") != std::string::npos) continue;
    INFO(file.string());
    CHECK(std::regex_search(lines_of(read(file)).front(), first_line));
  }
}

TEST_CASE("editors: the Vim syntax file classes every token, its ftdetect keys on the marker") {
  REQUIRE(std::system("command -v vim > /dev/null") == 0);  // .ci/setup.sh installs it
  for (const auto& file : scripts()) {
    const bool marked = file.string().find("/tests/") == std::string::npos;
    const auto dump = vim_dump(file, !marked);
    const auto lines = lines_of(read(file));
    INFO(file.filename().string());
    REQUIRE(dump.size() == lines.size() + 1);
    CHECK(dump.front() == "filetype=fishbone");
    for (std::size_t n = 0; n < lines.size(); ++n) {
      const auto groups = split(dump[n + 1], ',');
      CHECK(disagreement(lines[n], groups.size(),
                         [&](std::size_t i) { return vim_class(groups[i]); }) == "");
    }
  }
  // A fish shell script keeps Vim's own filetype.
  const fs::path shell = fs::temp_directory_path() / "fishbone-editors-shell.fish";
  std::ofstream(shell) << "#!/usr/bin/env fish\necho hello\n";
  CHECK(vim_dump(shell).front() == "filetype=fish");
  fs::remove(shell);
}
