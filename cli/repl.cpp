#include "cli/repl.h"

#include <fmt/format.h>
#include <algorithm>
#include <csignal>
#include <filesystem>
#include <map>
#include <ostream>

#include "cli/run_support.h"
#include "geom/mesh/io.h"
#include "geom/metrics/metrics.h"
#include "lang/effects.h"
#include "lang/parser.h"
#include "lang/report.h"
#include "lang/splitter.h"
#include "lang/suggest.h"
#include "stdlib/file_host.h"
#include "stdlib/objects.h"

namespace fishbone::cli {
namespace {

std::atomic<bool> interrupted{false};

extern "C" void on_interrupt(int) {
  interrupted.store(true);
}

using Clock = std::chrono::steady_clock;

double milliseconds(std::chrono::nanoseconds duration) {
  return std::chrono::duration<double, std::milli>(duration).count();
}

std::string trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return {};
  const auto last = text.find_last_not_of(" \t\r\n");
  return std::string(text.substr(first, last - first + 1));
}

bool identifier_char(char c, bool first) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' ||
         (!first && c >= '0' && c <= '9');
}

// The identifier at `at`, if one starts there.
std::string identifier_at(std::string_view text, std::size_t at) {
  std::size_t end = at;
  while (end < text.size() && identifier_char(text[end], end == at)) ++end;
  return std::string(text.substr(at, end - at));
}

std::size_t skip_blanks(std::string_view text, std::size_t at) {
  while (at < text.size() && (text[at] == ' ' || text[at] == '\t')) ++at;
  return at;
}

const std::vector<std::string> keywords = {"use",   "param", "fn",     "if",     "then", "else",
                                           "let",   "in",    "and",    "or",     "not",  "true",
                                           "false", "save",  "render", "report", "to"};

// `name = value` (not `==`, not `=>`): the name; empty for anything else.
std::string bound_name(std::string_view text) {
  const std::size_t begin = skip_blanks(text, 0);
  const std::string name = identifier_at(text, begin);
  if (name.empty() || std::find(keywords.begin(), keywords.end(), name) != keywords.end())
    return {};
  const std::size_t equals = skip_blanks(text, begin + name.size());
  if (equals >= text.size() || text[equals] != '=') return {};
  if (equals + 1 < text.size() && (text[equals + 1] == '=' || text[equals + 1] == '>')) return {};
  return name;
}

std::string first_word(std::string_view text) {
  return identifier_at(text, skip_blanks(text, 0));
}

bool is_statement(std::string_view text) {
  static const std::vector<std::string> starts = {"use", "param", "fn", "save", "render", "report"};
  const std::string word = first_word(text);
  return std::find(starts.begin(), starts.end(), word) != starts.end() || !bound_name(text).empty();
}

bool is_effect_text(std::string_view text) {
  const std::string word = first_word(text);
  return word == "save" || word == "render" || word == "report";
}

// The definitions of a script's text by name, with their statements as written.
std::map<std::string, std::string> definitions_of(const std::string& text) {
  lang::Diagnostics ignored;
  const lang::Script script = lang::parse_script(lang::make_source("<session>", text), ignored);
  std::map<std::string, std::string> definitions;
  for (const auto& statement : script.statements) {
    if (const auto* binding = std::get_if<lang::BindingStatement>(&statement->node)) {
      definitions[binding->name.name] = std::string(statement->range.text());
    } else if (const auto* fn = std::get_if<lang::FnStatement>(&statement->node)) {
      definitions[fn->name.name] = std::string(statement->range.text());
    }
  }
  return definitions;
}

// The parameter names of the session's fn `name` (none when there is no such fn).
std::vector<std::string> fn_parameters(const std::string& text, const std::string& name) {
  lang::Diagnostics ignored;
  const lang::Script script = lang::parse_script(lang::make_source("<session>", text), ignored);
  std::vector<std::string> names;
  for (const auto& statement : script.statements) {
    const auto* fn = std::get_if<lang::FnStatement>(&statement->node);
    if (!fn || fn->name.name != name) continue;
    for (const auto& parameter : std::get<lang::LambdaExpr>(fn->function->node).parameters)
      names.push_back(parameter.name.name);
  }
  return names;
}

std::string joined(const std::vector<std::string>& words) {
  std::string text;
  for (const auto& word : words) text += (text.empty() ? "" : ", ") + word;
  return text.empty() ? "(nothing)" : text;
}

struct Command {
  const char* name;
  const char* usage;
  const char* help;
  bool (Repl::*run)(const std::string&);
};

}  // namespace

std::atomic<bool>& interrupt_flag() {
  return interrupted;
}

ReplInterrupts::ReplInterrupts() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = 0;  // no SA_RESTART: a blocking read returns, so Ctrl-C cancels the line
  sigaction(SIGINT, &action, &previous_);
}

ReplInterrupts::~ReplInterrupts() {
  sigaction(SIGINT, &previous_, nullptr);
}

Repl::Repl(ScriptSession& session, Console& console, ReplOptions options)
    : session_(session), console_(console), options_(std::move(options)) {
  lang::Diagnostics ignored;
  session_.interpreter().load("repl.fish", "", ".", ignored);
}

std::string Repl::script_name() const {
  return script_path_.empty() ? "repl.fish" : script_path_;
}

std::string Repl::provenance() const {
  // The session as the script :save writes: `fishbone run` of that file writes the same bytes.
  return cli::provenance(script_name(), session_.interpreter().script_text(), {});
}

void Repl::print_diagnostics(const lang::Diagnostics& diagnostics) {
  lang::Diagnostics shown;
  bool skipping = false;
  const lang::Diagnostics summary = lang::summarised(diagnostics);
  for (const auto& entry : summary.entries()) {
    if (entry.severity == lang::Severity::warning) {
      skipping = !shown_warnings_.insert(lang::diagnostic_header(entry)).second;
    } else if (entry.severity == lang::Severity::error) {
      skipping = false;
    } else if (entry.severity == lang::Severity::remark) {
      skipping = options_.quiet;
    }
    if (!skipping) shown.add(entry);
  }
  if (!shown.empty()) console_.err << format_diagnostics(shown);
}

void Repl::print_value(const std::string& label, const lang::Value& value) {
  if (const auto mesh = value.as<stdlib::MeshObject>()) {
    const geom::NoiseMetrics noise = geom::normal_noise(mesh->mesh());
    console_.out << fmt::format("{} normal noise {:.6g}, roughness {:.6g}\n", mesh->describe(),
                                noise.normal_noise, noise.roughness);
  } else if (value.is_record() || value.as<stdlib::MetricsObject>()) {
    console_.out << lang::format_report({{label, value}});
  } else {
    console_.out << lang::to_display(value) << '\n';
  }
}

bool Repl::define(const std::string& assignment) {
  lang::Diagnostics diagnostics;
  const bool ok = session_.interpreter().set_param(assignment, diagnostics);
  print_diagnostics(diagnostics);
  return ok;
}

bool Repl::load(const std::string& path) {
  auto& interpreter = session_.interpreter();
  const auto before = interpreter.snapshot();
  lang::Diagnostics diagnostics;
  bool ok = false;
  try {
    ok = session_.load_file(path, diagnostics);
  } catch (const InputError& error) {
    console_.err << "fishbone: error: " << error.message << '\n';
    return false;
  }
  if (ok) ok = interpreter.check(diagnostics);
  print_diagnostics(diagnostics);
  if (!ok) {
    interpreter.restore(before);
    if (!script_path_.empty()) console_.err << "kept " << script_path_ << " as it was\n";
    return false;
  }
  script_path_ = path;
  return true;
}

bool Repl::evaluate() {
  auto& interpreter = session_.interpreter();
  lang::Diagnostics diagnostics;
  interrupted.store(false);
  const auto start = Clock::now();
  state_ok_ = interpreter.evaluate_all(diagnostics);
  last_total_ = Clock::now() - start;
  last_records_ = interpreter.records();
  print_diagnostics(diagnostics);
  if (!options_.quiet || !state_ok_) {
    std::size_t computed = 0;
    for (const auto& record : interpreter.records())
      computed += record.outcome == lang::EvaluationRecord::Outcome::computed;
    console_.out << fmt::format("{}evaluated {} node{} in {:.1f} ms{}\n",
                                script_path_.empty() ? "" : script_path_ + ": ", computed,
                                computed == 1 ? "" : "s", milliseconds(last_total_),
                                state_ok_ ? "" : " (with errors)");
  }
  return state_ok_;
}

bool Repl::settle(const lang::Interpreter::Snapshot& before, const char* what) {
  auto& interpreter = session_.interpreter();
  lang::Diagnostics diagnostics;
  interrupted.store(false);
  const auto start = Clock::now();
  const bool ok = interpreter.evaluate_all(diagnostics);
  last_total_ = Clock::now() - start;
  last_records_ = interpreter.records();
  print_diagnostics(diagnostics);
  if (!ok && state_ok_) {
    interpreter.restore(before);
    console_.err << fmt::format("the {} failed; the state is as it was\n", what);
    return false;
  }
  state_ok_ = ok;
  std::size_t cached = 0;
  for (const auto& record : interpreter.records())
    cached += record.outcome == lang::EvaluationRecord::Outcome::cached;
  const std::string computed = computed_summary(interpreter);
  if (computed.empty()) {
    console_.out << fmt::format("nothing to re-evaluate ({} from the cache)\n", cached);
  } else {
    console_.out << fmt::format("re-evaluated {} (total {:.1f} ms, {} from the cache)\n", computed,
                                milliseconds(last_total_), cached);
  }
  return ok;
}

bool Repl::handle(const std::string& input) {
  const std::string text = trim(input);
  interrupted.store(false);
  if (text.empty() || text.front() == '#') return true;
  if (text.front() == ':') return command(text);
  if (is_statement(text)) return statement(text);
  return expression(text);
}

bool Repl::statement(const std::string& text) {
  auto& interpreter = session_.interpreter();
  const auto before = interpreter.snapshot();
  const std::string name = bound_name(text);
  const auto params = interpreter.params();
  if (!name.empty() && std::any_of(params.begin(), params.end(),
                                   [&](const lang::ParamInfo& p) { return p.name == name; })) {
    // A param's new value is an override: kept by :reload, written by :save as the param's value.
    return cmd_set(name + "=" + text.substr(text.find('=') + 1));
  }
  lang::Diagnostics diagnostics;
  if (is_effect_text(text)) {
    stdlib::FileHostOptions host = host_options(provenance(), options_.quiet, options_.view);
    if (!options_.out.empty()) {
      std::error_code error;
      std::filesystem::create_directories(options_.out, error);
      host.output_folder = options_.out;
    }
    host.format_caches = format_caches_;
    host.render_caches = render_caches_;
    stdlib::FileEffectHost files(host, console_.out);
    bool ok = false;
    try {
      ok = interpreter.execute(text, files, diagnostics);
    } catch (const std::exception& error) {  // a file that cannot be written (nothing was)
      diagnostics.error({}, error.what());
    }
    print_diagnostics(diagnostics);
    return ok;
  }
  lang::NullEffectHost none;
  const bool ok = interpreter.execute(text, none, diagnostics);
  print_diagnostics(diagnostics);
  if (!ok) return false;
  return settle(before, "statement");
}

bool Repl::expression(const std::string& text) {
  lang::Diagnostics diagnostics;
  const auto value = session_.interpreter().evaluate(text, diagnostics);
  print_diagnostics(diagnostics);
  if (!value) return false;
  try {
    print_value(lang::one_line(text), *value);
  } catch (const std::exception& error) {
    console_.err << "fishbone: error: " << error.what() << '\n';
    return false;
  }
  return true;
}

namespace {

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"help", ":help [COMMAND]", "the commands, or one command's help", &Repl::cmd_help},
      {"load", ":load FILE", "load a script instead of the session's (overrides cleared)",
       &Repl::cmd_load},
      {"reload", ":reload",
       "read the script again, keeping the overrides; show what changed and was recomputed",
       &Repl::cmd_reload},
      {"set", ":set NAME=VALUE", "override a param (as -D) and re-evaluate what it reaches",
       &Repl::cmd_set},
      {"show", ":show [NAME]", "a definition and its value, a builtin's signature, or the session",
       &Repl::cmd_show},
      {"deps", ":deps NAME", "what NAME reads, what reads it, and what a change of it re-evaluates",
       &Repl::cmd_deps},
      {"time", ":time", "the timings of the last evaluation of the state", &Repl::cmd_time},
      {"save", ":save FILE", "write the session as a script that replays to the same state",
       &Repl::cmd_save},
      {"quit", ":quit", "leave (as Ctrl-D)", &Repl::cmd_quit},
  };
  return table;
}

// The command `word` names, exactly or as an unambiguous abbreviation; nullptr and a message
// otherwise.
const Command* find_command(const std::string& word, std::string& problem) {
  std::vector<const Command*> matches;
  for (const auto& command : commands()) {
    if (word == command.name) return &command;
    if (!word.empty() && std::string_view(command.name).substr(0, word.size()) == word)
      matches.push_back(&command);
  }
  if (matches.size() == 1) return matches.front();
  if (matches.empty()) {
    std::vector<std::string> names;
    for (const auto& command : commands()) names.push_back(command.name);
    problem = fmt::format("unknown command ':{}'{}; :help lists the commands", word,
                          lang::did_you_mean(word, names));
  } else {
    std::vector<std::string> names;
    for (const Command* command : matches) names.push_back(std::string(":") + command->name);
    problem = fmt::format("':{}' is ambiguous: {}", word, joined(names));
  }
  return nullptr;
}

}  // namespace

bool Repl::command(const std::string& text) {
  const std::size_t end = text.find_first_of(" \t", 1);
  const std::string word = text.substr(1, end == std::string::npos ? std::string::npos : end - 1);
  const std::string argument = end == std::string::npos ? std::string() : trim(text.substr(end));
  std::string problem;
  const Command* found = find_command(word, problem);
  if (!found) {
    console_.err << "fishbone: error: " << problem << '\n';
    return false;
  }
  return (this->*found->run)(argument);
}

bool Repl::cmd_help(const std::string& argument) {
  if (!argument.empty()) {
    std::string problem;
    const std::string word = argument.front() == ':' ? argument.substr(1) : argument;
    const Command* found = find_command(word, problem);
    if (!found) {
      console_.err << "fishbone: error: " << problem << '\n';
      return false;
    }
    console_.out << fmt::format("{}\n  {}\n", found->usage, found->help);
    return true;
  }
  console_.out << "A statement (name = expr, param, fn, use, save, render, report) changes the\n"
                  "session and re-evaluates what it reaches; an expression prints its value.\n"
                  "Commands (any unambiguous abbreviation, e.g. :q):\n";
  for (const auto& command : commands())
    console_.out << fmt::format("  {:<18} {}\n", command.usage, command.help);
  console_.out << "Tab completes, Ctrl-C cancels the line or the evaluation, Ctrl-D leaves.\n";
  return true;
}

bool Repl::cmd_load(const std::string& argument) {
  if (argument.empty()) {
    console_.err << "fishbone: error: :load needs a file: :load FILE\n";
    return false;
  }
  auto& interpreter = session_.interpreter();
  const auto before = interpreter.snapshot();
  interpreter.clear_params();
  if (!load(argument)) {
    interpreter.restore(before);
    return false;
  }
  evaluate();
  return true;
}

bool Repl::cmd_reload(const std::string& argument) {
  if (!argument.empty()) {
    console_.err << "fishbone: error: :reload takes no argument (:load FILE loads another)\n";
    return false;
  }
  if (script_path_.empty()) {
    console_.err << "fishbone: error: no script to reload; :load FILE first\n";
    return false;
  }
  auto& interpreter = session_.interpreter();
  const auto before = interpreter.snapshot();
  const auto old_definitions = definitions_of(interpreter.script_text());
  if (!load(script_path_)) return false;
  const auto new_definitions = definitions_of(interpreter.script_text());
  std::vector<std::string> changed, added, removed;
  for (const auto& [name, text] : new_definitions) {
    const auto old = old_definitions.find(name);
    if (old == old_definitions.end()) {
      added.push_back(name);
    } else if (old->second != text) {
      changed.push_back(name);
    }
  }
  for (const auto& [name, text] : old_definitions)
    if (!new_definitions.count(name)) removed.push_back(name);
  if (changed.empty() && added.empty() && removed.empty()) {
    console_.out << "no definition changed\n";
  } else {
    std::string summary;
    if (!changed.empty()) summary += "changed: " + joined(changed);
    if (!added.empty()) summary += (summary.empty() ? "" : "; ") + ("added: " + joined(added));
    if (!removed.empty())
      summary += (summary.empty() ? "" : "; ") + ("removed: " + joined(removed));
    console_.out << summary << '\n';
  }
  std::vector<std::string> kept;
  for (const auto& param : interpreter.params())
    if (param.overridden) kept.push_back(param.name + "=" + param.value);
  if (!kept.empty()) console_.out << "kept the overrides: " << joined(kept) << '\n';
  // The file is the truth: an error in it is reported, and the state is the file's.
  state_ok_ = false;
  return settle(before, "reload");
}

bool Repl::cmd_set(const std::string& argument) {
  if (argument.find('=') == std::string::npos) {
    console_.err << "fishbone: error: :set needs name=value\n";
    return false;
  }
  auto& interpreter = session_.interpreter();
  const auto before = interpreter.snapshot();
  lang::Diagnostics diagnostics;
  if (!interpreter.set_param(argument, diagnostics) || !interpreter.check(diagnostics)) {
    print_diagnostics(diagnostics);
    interpreter.restore(before);
    return false;
  }
  print_diagnostics(diagnostics);
  return settle(before, "override");
}

bool Repl::cmd_show(const std::string& argument) {
  auto& interpreter = session_.interpreter();
  if (argument.empty()) {
    const std::string text = interpreter.script_text();
    console_.out << (text.empty() ? "(the session is empty)\n" : text);
    return true;
  }
  const auto definitions = definitions_of(interpreter.script_text());
  if (const auto found = definitions.find(argument); found != definitions.end()) {
    console_.out << found->second << '\n';
    if (first_word(found->second) == "fn") return true;
    return expression(argument);
  }
  if (const lang::Builtin* builtin = session_.builtins().find_function(argument)) {
    console_.out << fmt::format("{} -> {} (builtin)\n  {}\n", signature(*builtin),
                                builtin->result.describe(), builtin->doc);
    return true;
  }
  if (session_.builtins().find_constant(argument)) return expression(argument);
  const auto names = interpreter.names();
  if (std::binary_search(names.begin(), names.end(), argument)) return expression(argument);
  console_.err << fmt::format("fishbone: error: nothing named '{}'{}\n", argument,
                              lang::did_you_mean(argument, names));
  return false;
}

bool Repl::cmd_deps(const std::string& argument) {
  auto& interpreter = session_.interpreter();
  const auto definitions = definitions_of(interpreter.script_text());
  if (!definitions.count(argument)) {
    std::vector<std::string> names;
    for (const auto& [name, text] : definitions) names.push_back(name);
    console_.err << fmt::format(
        "fishbone: error: :deps needs a definition of the session{}\n",
        argument.empty()
            ? std::string()
            : fmt::format(", not '{}'{}", argument, lang::did_you_mean(argument, names)));
    return false;
  }
  // Everything downstream, breadth first, each once.
  std::vector<std::string> reach;
  std::vector<std::string> queue = interpreter.dependents(argument);
  for (std::size_t i = 0; i < queue.size(); ++i) {
    if (std::find(reach.begin(), reach.end(), queue[i]) != reach.end()) continue;
    reach.push_back(queue[i]);
    for (auto& next : interpreter.dependents(queue[i])) queue.push_back(next);
  }
  std::sort(reach.begin(), reach.end());
  console_.out << fmt::format("{} reads: {}\n", argument,
                              joined(interpreter.dependencies(argument)));
  console_.out << fmt::format("read by: {}\n", joined(interpreter.dependents(argument)));
  console_.out << fmt::format("a change re-evaluates: {}\n", joined(reach));
  return true;
}

bool Repl::cmd_time(const std::string&) {
  if (last_records_.empty()) {
    console_.out << "nothing evaluated yet\n";
    return true;
  }
  print_timings(last_records_, console_.out);
  console_.out << fmt::format("  {:<28} {:>8} {:>10.3f} ms\n", "(total, wall)", "",
                              milliseconds(last_total_));
  return true;
}

bool Repl::cmd_save(const std::string& argument) {
  if (argument.empty()) {
    console_.err << "fishbone: error: :save needs a file: :save FILE\n";
    return false;
  }
  try {
    geom::write_file_atomically(argument, session_.interpreter().script_text());
  } catch (const std::exception& error) {
    console_.err << "fishbone: error: " << error.what() << '\n';
    return false;
  }
  console_.out << "wrote " << argument << '\n';
  return true;
}

bool Repl::cmd_quit(const std::string&) {
  quit_ = true;
  return true;
}

Completions Repl::complete(std::string_view before) {
  Completions found;
  std::size_t begin = before.size();
  while (begin > 0 && identifier_char(before[begin - 1], false)) --begin;
  found.word_begin = begin;
  const std::string typed(before.substr(begin));
  std::vector<std::string> pool;
  const std::string line = trim(before);
  if (!line.empty() && line.front() == ':') {
    const bool first = line.find_first_of(" \t") == std::string::npos;
    if (first) {
      found.word_begin = before.find(':');
      for (const auto& command : commands()) pool.push_back(std::string(":") + command.name);
      const std::string word = ":" + typed;
      std::erase_if(pool, [&](const std::string& c) { return c.rfind(word, 0) != 0; });
      found.candidates = pool;
      return found;
    }
    std::string problem;
    const std::size_t space = line.find_first_of(" \t");
    const Command* command = find_command(line.substr(1, space - 1), problem);
    if (!command) return found;
    const std::string name = command->name;
    if (name == "set") {
      for (const auto& param : session_.interpreter().params()) pool.push_back(param.name);
    } else if (name == "show" || name == "deps") {
      for (const auto& [definition, text] : definitions_of(session_.interpreter().script_text()))
        pool.push_back(definition);
      if (name == "show") {
        for (const auto& builtin : session_.builtins().names()) pool.push_back(builtin);
      }
    }
  } else {
    // Named arguments of the builtin whose call is open at the cursor.
    std::vector<std::size_t> open;
    bool in_string = false;
    for (std::size_t i = 0; i < begin; ++i) {
      const char c = before[i];
      if (in_string) {
        if (c == '\\')
          ++i;
        else if (c == '"')
          in_string = false;
      } else if (c == '"') {
        in_string = true;
      } else if (c == '(' || c == '[' || c == '{') {
        open.push_back(i);
      } else if ((c == ')' || c == ']' || c == '}') && !open.empty()) {
        open.pop_back();
      }
    }
    if (!open.empty() && before[open.back()] == '(') {
      std::size_t callee = open.back();
      while (callee > 0 && identifier_char(before[callee - 1], false)) --callee;
      const std::string name(before.substr(callee, open.back() - callee));
      if (const lang::Builtin* builtin = session_.builtins().find_function(name)) {
        for (const auto& parameter : builtin->parameters) pool.push_back(parameter.name + " =");
      } else {
        for (auto& parameter : fn_parameters(session_.interpreter().script_text(), name))
          pool.push_back(std::move(parameter) + " =");
      }
    }
    if (!typed.empty()) {
      for (auto& name : session_.interpreter().names()) pool.push_back(std::move(name));
      pool.insert(pool.end(), keywords.begin(), keywords.end());
    }
  }
  std::erase_if(pool, [&](const std::string& c) { return c.rfind(typed, 0) != 0; });
  std::sort(pool.begin(), pool.end());
  pool.erase(std::unique(pool.begin(), pool.end()), pool.end());
  found.candidates = std::move(pool);
  return found;
}

int Repl::loop(LineReader& reader) {
  std::size_t failures = 0;
  std::string buffer;
  while (!quit_) {
    const ReadResult read = reader.read(buffer.empty() ? "fishbone> " : "     ...> ");
    if (read.status == ReadResult::Status::interrupted) {
      buffer.clear();
      interrupted.store(false);
      continue;
    }
    if (read.status == ReadResult::Status::end) {
      if (!trim(buffer).empty() && !handle(buffer)) ++failures;
      break;
    }
    buffer += (buffer.empty() ? "" : "\n") + read.text;
    if (lang::needs_continuation(buffer)) continue;
    reader.remember(buffer);
    bool ok = false;
    try {
      ok = handle(buffer);
    } catch (const std::exception& error) {  // reported; the session goes on
      console_.err << "fishbone: error: " << error.what() << '\n';
    }
    if (!ok) ++failures;
    console_.out.flush();
    console_.err.flush();
    buffer.clear();
  }
  return !reader.interactive() && failures > 0 ? exit_error : exit_done;
}

}  // namespace fishbone::cli
