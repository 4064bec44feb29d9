#include "cli/check_json.h"

#include <ostream>

#include "cli/app.h"
#include "cli/script_session.h"
#include "lang/json.h"
#include "lang/value.h"

namespace fishbone::cli {
namespace {

lang::Value number(std::size_t n) {
  return lang::Value(static_cast<double>(n));
}

lang::Record entry(const lang::Diagnostic& diagnostic) {
  const lang::SourceRange& range = diagnostic.range;
  const bool valid = range.valid();
  lang::Record record;
  record.set("severity", lang::severity_name(diagnostic.severity));
  record.set("file", valid ? range.file->name() : std::string());
  record.set("line", number(valid ? range.begin.line : 0));
  record.set("column", number(valid ? range.begin.column : 0));
  record.set("end_line", number(valid ? range.end.line : 0));
  record.set("end_column", number(valid ? range.end.column : 0));
  record.set("message", diagnostic.message);
  return record;
}

}  // namespace

std::string diagnostics_json(const std::string& script, bool ok,
                             const lang::Diagnostics& diagnostics) {
  lang::List list;
  lang::Record current;
  lang::List notes;
  bool open = false;
  const auto close = [&] {
    if (!open) return;
    current.set("notes", lang::Value::list(notes));
    list.push_back(lang::Value::record(current));
    notes.clear();
    open = false;
  };
  for (const auto& diagnostic : diagnostics.entries()) {
    if (diagnostic.severity == lang::Severity::note && open) {
      lang::Record note = entry(diagnostic);
      notes.push_back(lang::Value::record(note));
      continue;
    }
    close();
    current = entry(diagnostic);
    open = true;
  }
  close();
  lang::Record root;
  root.set("script", script);
  root.set("ok", ok);
  root.set("errors", number(diagnostics.error_count()));
  root.set("warnings", number(diagnostics.warning_count()));
  root.set("diagnostics", lang::Value::list(list));
  return lang::to_json(lang::Value::record(root)) + "\n";
}

int check_as_json(const std::string& script, const std::vector<std::string>& defines,
                  std::ostream& out) {
  ScriptSession session;
  lang::Diagnostics diagnostics;
  bool ok = false;
  try {
    ok = session.load_file(script, diagnostics);
  } catch (const InputError& error) {
    diagnostics.error({}, error.message);
  }
  if (ok) {
    session.interpreter().clear_params();
    for (const auto& assignment : defines)
      ok = ok && session.interpreter().set_param(assignment, diagnostics);
  }
  if (ok) ok = session.interpreter().check(diagnostics);
  out << diagnostics_json(script, ok, diagnostics);
  return ok ? exit_done : exit_error;
}

}  // namespace fishbone::cli
