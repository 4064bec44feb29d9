#pragma once
// The REPL's input, a line at a time, behind a small interface: line editing with libedit (BSD;
// history, completion, Ctrl-C cancels the line) when stdin is a terminal, plain reading
// otherwise (no prompt, no colour), so that sessions can be piped in and tested.

#include <filesystem>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace fishbone::cli {

// Completion: for the text before the cursor, where the word being completed begins and the
// words it may become (each whole, sorted).
struct Completions {
  std::size_t word_begin = 0;
  std::vector<std::string> candidates;
};
using Completer = std::function<Completions(std::string_view before_cursor)>;

struct ReadResult {
  enum class Status { line, interrupted, end };  // a line; Ctrl-C; end of input (Ctrl-D)
  Status status = Status::end;
  std::string text;  // the line, without its newline
};

class LineReader {
 public:
  virtual ~LineReader() = default;
  virtual ReadResult read(const std::string& prompt) = 0;
  // Adds a whole entry (possibly several lines) to the history.
  virtual void remember(const std::string& entry) = 0;
  // Whether prompts, messages for the user and line editing apply.
  virtual bool interactive() const = 0;
};

// Reads `in` line by line; no prompt, no history.
std::unique_ptr<LineReader> make_plain_reader(std::istream& in);

// Line editing on the terminal (stdin/stdout) with the history in `history_file` (loaded now,
// appended to on every entry; an unwritable file is ignored) and `completer` on Tab. Without
// libedit (not found at build time): plain reading with prompts.
std::unique_ptr<LineReader> make_terminal_reader(std::filesystem::path history_file,
                                                 Completer completer);

// $XDG_STATE_HOME/fishbone/history, or ~/.local/state/fishbone/history; empty when neither
// XDG_STATE_HOME nor HOME is set.
std::filesystem::path default_history_file();

// The longest common prefix of `words` (empty for none).
std::string common_prefix(const std::vector<std::string>& words);

}  // namespace fishbone::cli
