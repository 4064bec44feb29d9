#include "cli/line_reader.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <istream>

#ifdef FISHBONE_HAVE_LIBEDIT
#include <histedit.h>
#endif

namespace fishbone::cli {
namespace {

class PlainReader : public LineReader {
 public:
  PlainReader(std::istream& in, bool prompts) : in_(in), prompts_(prompts) {}
  ReadResult read(const std::string& prompt) override {
    if (prompts_) std::cout << prompt << std::flush;
    std::string line;
    if (!std::getline(in_, line)) return {ReadResult::Status::end, {}};
    if (!line.empty() && line.back() == '\r') line.pop_back();
    return {ReadResult::Status::line, std::move(line)};
  }
  void remember(const std::string&) override {}
  bool interactive() const override { return prompts_; }

 private:
  std::istream& in_;
  bool prompts_;
};

#ifdef FISHBONE_HAVE_LIBEDIT

class EditReader : public LineReader {
 public:
  EditReader(std::filesystem::path history_file, Completer completer)
      : history_file_(std::move(history_file)), completer_(std::move(completer)) {
    editor_ = el_init("fishbone", stdin, stdout, stderr);
    history_ = history_init();
    history(history_, &event_, H_SETSIZE, 1000);
    history(history_, &event_, H_SETUNIQUE, 1);
    if (!history_file_.empty()) history(history_, &event_, H_LOAD, history_file_.c_str());
    el_set(editor_, EL_CLIENTDATA, this);
    el_set(editor_, EL_EDITOR, "emacs");
    el_set(editor_, EL_PROMPT, &EditReader::prompt_of);
    el_set(editor_, EL_HIST, history, history_);
    el_set(editor_, EL_ADDFN, "fishbone-complete", "complete a name or command",
           &EditReader::complete);
    el_set(editor_, EL_BIND, "^I", "fishbone-complete", nullptr);
    el_source(editor_, nullptr);  // ~/.editrc, as every libedit program
  }
  ~EditReader() override {
    el_end(editor_);
    history_end(history_);
  }
  EditReader(const EditReader&) = delete;
  EditReader& operator=(const EditReader&) = delete;

  ReadResult read(const std::string& prompt) override {
    prompt_ = prompt;
    int count = 0;
    errno = 0;
    const char* line = el_gets(editor_, &count);
    if (!line || count <= 0) {
      if (errno == EINTR) {
        el_reset(editor_);
        std::fputs("\n", stdout);
        return {ReadResult::Status::interrupted, {}};
      }
      std::fputs("\n", stdout);
      return {ReadResult::Status::end, {}};
    }
    std::string text(line, static_cast<std::size_t>(count));
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    return {ReadResult::Status::line, std::move(text)};
  }

  void remember(const std::string& entry) override {
    if (entry.empty()) return;
    history(history_, &event_, H_ENTER, entry.c_str());
    if (history_file_.empty()) return;
    std::error_code ignored;
    std::filesystem::create_directories(history_file_.parent_path(), ignored);
    history(history_, &event_, H_SAVE, history_file_.c_str());
  }
  bool interactive() const override { return true; }

 private:
  static EditReader& self(EditLine* editor) {
    void* data = nullptr;
    el_get(editor, EL_CLIENTDATA, &data);
    return *static_cast<EditReader*>(data);
  }
  static char* prompt_of(EditLine* editor) { return self(editor).prompt_.data(); }

  static unsigned char complete(EditLine* editor, int) {
    EditReader& reader = self(editor);
    const LineInfo* info = el_line(editor);
    const std::string before(info->buffer, static_cast<std::size_t>(info->cursor - info->buffer));
    const Completions found = reader.completer_(before);
    if (found.candidates.empty() || found.word_begin > before.size()) return CC_ERROR;
    const std::string typed = before.substr(found.word_begin);
    const std::string prefix = common_prefix(found.candidates);
    if (prefix.size() > typed.size() && prefix.compare(0, typed.size(), typed) == 0) {
      std::string rest = prefix.substr(typed.size());
      if (found.candidates.size() == 1) rest += found.candidates.front().back() == '=' ? "" : " ";
      el_insertstr(editor, rest.c_str());
      return CC_REFRESH;
    }
    if (found.candidates.size() == 1) return CC_REFRESH_BEEP;
    std::string listing = "\n";
    std::size_t column = 0;
    for (const auto& candidate : found.candidates) {
      if (column + candidate.size() + 2 > 78 && column > 0) {
        listing += "\n";
        column = 0;
      }
      listing += candidate + "  ";
      column += candidate.size() + 2;
    }
    listing += "\n";
    std::fputs(listing.c_str(), stdout);
    return CC_REDISPLAY;
  }

  EditLine* editor_ = nullptr;
  History* history_ = nullptr;
  HistEvent event_{};
  std::string prompt_;
  std::filesystem::path history_file_;
  Completer completer_;
};

#endif

}  // namespace

std::unique_ptr<LineReader> make_plain_reader(std::istream& in) {
  return std::make_unique<PlainReader>(in, false);
}

std::unique_ptr<LineReader> make_terminal_reader(std::filesystem::path history_file,
                                                 Completer completer) {
#ifdef FISHBONE_HAVE_LIBEDIT
  return std::make_unique<EditReader>(std::move(history_file), std::move(completer));
#else
  (void)history_file;
  (void)completer;
  return std::make_unique<PlainReader>(std::cin, true);
#endif
}

std::filesystem::path default_history_file() {
  const char* state = std::getenv("XDG_STATE_HOME");
  if (state && *state) return std::filesystem::path(state) / "fishbone" / "history";
  const char* home = std::getenv("HOME");
  if (home && *home)
    return std::filesystem::path(home) / ".local" / "state" / "fishbone" / "history";
  return {};
}

std::string common_prefix(const std::vector<std::string>& words) {
  if (words.empty()) return {};
  std::string prefix = words.front();
  for (const auto& word : words) {
    std::size_t n = 0;
    while (n < prefix.size() && n < word.size() && prefix[n] == word[n]) ++n;
    prefix.resize(n);
  }
  return prefix;
}

}  // namespace fishbone::cli
