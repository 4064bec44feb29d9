#pragma once
// What `fishbone run`, `check` and `repl` share: the builtin table, the module providers
// (the script's folder first, then the embedded stdlib modules) and loading a script file into
// an interpreter.

#include <memory>
#include <string>
#include <vector>

#include "lang/builtins.h"
#include "lang/diagnostics.h"
#include "lang/interpreter.h"
#include "lang/modules.h"

namespace fishbone::cli {

// Finds modules through `next` and remembers the files it found (for `fishbone watch`).
class TrackingModuleProvider : public lang::ModuleProvider {
 public:
  explicit TrackingModuleProvider(lang::ModuleProvider& next) : next_(next) {}
  std::optional<lang::ModuleSource> find(std::string_view name,
                                         const std::string& from_folder) override;
  std::vector<std::string> available(const std::string& from_folder) const override {
    return next_.available(from_folder);
  }
  // The module files found so far (embedded modules are not files), sorted, each once.
  const std::vector<std::string>& files() const { return files_; }

 private:
  lang::ModuleProvider& next_;
  std::vector<std::string> files_;
};

class ScriptSession {
 public:
  explicit ScriptSession(lang::InterpreterOptions options = {});
  lang::Interpreter& interpreter() { return *interpreter_; }
  const lang::BuiltinTable& builtins() const { return *builtins_; }
  const std::string& text() const { return text_; }
  // The module files the interpreter has read (script folders' .fish files).
  const std::vector<std::string>& module_files() const { return tracked_.files(); }

  // Reads and parses the script file. Throws InputError when the file cannot be read; returns
  // false with diagnostics for syntax errors.
  bool load_file(const std::string& path, lang::Diagnostics& diagnostics);

 private:
  std::unique_ptr<lang::BuiltinTable> builtins_;
  lang::MapModuleProvider embedded_;
  lang::FolderModuleProvider modules_;
  TrackingModuleProvider tracked_;
  std::unique_ptr<lang::Interpreter> interpreter_;
  std::string text_;
};

// Every diagnostic, formatted, with a final count line when there are errors.
std::string format_diagnostics(const lang::Diagnostics& diagnostics);

// The whole file; throws InputError when it cannot be read.
std::string read_text_file(const std::string& path);

// A 64-bit FNV-1a hash of the text, as 16 hex digits (provenance of outputs).
std::string text_hash(const std::string& text);

}  // namespace fishbone::cli
