#include "geom/mesh/output_files.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fmt/format.h>
#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <climits>
#include <cstring>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "geom/mesh/errors.h"

namespace fishbone::geom {

namespace {

// ---- the registry the signal handler reads ------------------------------------------------
//
// Fixed-size, lock-free: the handler only loads pointers and calls unlink/rename, which are
// async-signal-safe. Entries are made and freed with SIGINT/SIGTERM blocked, so the handler
// never sees one half-made or freed.

enum class Stage : int {
  written,   // the temporary exists; the target is untouched
  renaming,  // the temporary is (being) renamed onto the target
  committed  // the target holds the new bytes; only the `.old` link is left to remove
};

struct Pending {
  std::string temporary;
  std::string target;
  std::string backup;  // empty: there was no old file
  std::atomic<Stage> stage{Stage::written};
};

constexpr std::size_t registry_slots = 1024;
std::array<std::atomic<Pending*>, registry_slots> registry{};

// Blocks SIGINT and SIGTERM for the life of the object.
class SignalBlock {
 public:
  SignalBlock() {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, &previous_);
  }
  ~SignalBlock() { pthread_sigmask(SIG_SETMASK, &previous_, nullptr); }
  SignalBlock(const SignalBlock&) = delete;
  SignalBlock& operator=(const SignalBlock&) = delete;

 private:
  sigset_t previous_;
};

// Puts the target back as it was (or removes the temporary), as far as `stage` says.
void undo(const Pending& pending) {
  switch (pending.stage.load()) {
    case Stage::written:
      ::unlink(pending.temporary.c_str());
      return;
    case Stage::renaming:
      ::unlink(pending.temporary.c_str());  // when the rename had not happened yet
      if (!pending.backup.empty())
        ::rename(pending.backup.c_str(), pending.target.c_str());
      else
        ::unlink(pending.target.c_str());
      return;
    case Stage::committed:
      if (!pending.backup.empty()) ::unlink(pending.backup.c_str());
      return;
  }
}

extern "C" void remove_outputs_and_die(int signal_number) {
  for (auto& slot : registry)
    if (const Pending* pending = slot.load()) undo(*pending);
  ::signal(signal_number, SIG_DFL);
  ::raise(signal_number);  // delivered when the handler returns: the usual death by signal
}

// Owns one registered entry; unregisters and frees it when it dies.
class Registration {
 public:
  Registration() = default;
  Registration(const Registration&) = delete;
  Registration& operator=(const Registration&) = delete;
  ~Registration() { release(); }

  // With signals blocked by the caller.
  void hold(std::unique_ptr<Pending> pending) {
    pending_ = std::move(pending);
    for (std::size_t i = 0; i < registry_slots; ++i) {
      Pending* expected = nullptr;
      if (registry[i].compare_exchange_strong(expected, pending_.get())) {
        slot_ = i;
        return;
      }
    }
    // Every slot taken (a thousand files pending at once): written without signal cleanup.
  }
  Pending& get() const { return *pending_; }
  Pending* get_if() const { return pending_.get(); }

  void release() {
    if (!pending_) return;
    const SignalBlock block;
    if (slot_ < registry_slots) registry[slot_].store(nullptr);
    slot_ = registry_slots;
    pending_.reset();
  }

 private:
  std::unique_ptr<Pending> pending_;
  std::size_t slot_ = registry_slots;
};

// ---- names -----------------------------------------------------------------------------------

std::atomic<unsigned long> name_counter{0};

std::string error_text(int error) {
  return std::strerror(error);
}

// The file name cut to at most `bytes` bytes, not inside a UTF-8 sequence.
std::string cut_name(const std::string& name, std::size_t bytes) {
  if (name.size() <= bytes) return name;
  std::size_t end = bytes;
  while (end > 0 && (static_cast<unsigned char>(name[end]) & 0xC0) == 0x80) --end;
  return name.substr(0, end);
}

// `.<name>.<pid>.<n><suffix>` beside `path`, the name shortened so the whole fits in a
// file name; the pid and the counter keep it unique.
std::filesystem::path side_name(const std::filesystem::path& path, std::string_view suffix) {
  const std::string tail = fmt::format(".{}.{}{}", ::getpid(), name_counter.fetch_add(1), suffix);
  const std::string name =
      cut_name(path.filename().string(), max_file_name_bytes - 1 - tail.size());
  return path.parent_path() / ("." + name + tail);
}

void check_name(const std::filesystem::path& path) {
  const std::string name = path.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw MeshFileError(path.string(), 0, "the output path does not name a file");
  if (name.size() > max_file_name_bytes)
    throw MeshFileError(path.string(), 0,
                        fmt::format("the file name is {} bytes long; the limit is {} bytes",
                                    name.size(), max_file_name_bytes));
}

// ---- writing ---------------------------------------------------------------------------------

int write_all(int descriptor, std::string_view bytes) {
  while (!bytes.empty()) {
    const ssize_t count = ::write(descriptor, bytes.data(), bytes.size());
    if (count < 0 && errno == EINTR) continue;
    if (count < 0) return errno;
    bytes.remove_prefix(static_cast<std::size_t>(count));
  }
  return 0;
}

// Phase 1 for one file: a new temporary beside the target with the bytes, synced and closed.
void write_temporary(const OutputFile& file, Registration& registration) {
  int descriptor = -1;
  std::filesystem::path temporary;
  {
    const SignalBlock block;  // created and registered together, so a signal cannot orphan it
    for (int attempt = 0; descriptor < 0; ++attempt) {
      temporary = side_name(file.path, ".tmp");
      descriptor =
          ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
      if (descriptor < 0 && (errno != EEXIST || attempt >= 1000))
        throw MeshFileError(file.path.string(), 0,
                            "cannot create file (" + error_text(errno) + ")");
    }
    auto pending = std::make_unique<Pending>();
    pending->temporary = temporary.string();
    pending->target = file.path.string();
    registration.hold(std::move(pending));
  }
  const auto fail = [&](int error) {
    throw MeshFileError(file.path.string(), 0, "cannot write file (" + error_text(error) + ")");
  };
  int error = 0;
  if (file.produce) {
    try {
      file.produce([&](std::string_view bytes) {
        if (const int failed = write_all(descriptor, bytes)) fail(failed);
      });
    } catch (...) {
      ::close(descriptor);  // the caller removes the temporary
      throw;
    }
  } else {
    error = write_all(descriptor, file.bytes);
  }
  if (error == 0 && ::fsync(descriptor) != 0 && errno != EINVAL) error = errno;
  if (::close(descriptor) != 0 && error == 0) error = errno;
  if (error != 0) fail(error);
}

// Phase 2 for one file: the old file linked aside, the temporary renamed onto the target.
void rename_into_place(const OutputFile& file, Pending& pending) {
  struct stat info {};
  if (::lstat(pending.target.c_str(), &info) == 0) {
    if (S_ISDIR(info.st_mode))
      throw MeshFileError(file.path.string(), 0, "cannot write file (it is a folder)");
    const std::string backup = side_name(file.path, ".old").string();
    int error = 0;
    {
      // Linked aside and recorded together, so a signal cannot orphan the `.old` link.
      const SignalBlock block;
      bool kept = ::link(pending.target.c_str(), backup.c_str()) == 0;
      // A file system without hard links: the old file is moved aside instead.
      if (!kept && errno != ENOENT) kept = ::rename(pending.target.c_str(), backup.c_str()) == 0;
      if (kept)
        pending.backup = backup;
      else
        error = errno;
    }
    if (error != 0 && error != ENOENT)
      throw MeshFileError(file.path.string(), 0,
                          "cannot keep the old file aside (" + error_text(error) + ")");
  } else if (errno != ENOENT) {
    throw MeshFileError(file.path.string(), 0, "cannot write file (" + error_text(errno) + ")");
  }
  pending.stage.store(Stage::renaming);
  if (::rename(pending.temporary.c_str(), pending.target.c_str()) != 0) {
    const int error = errno;
    if (!pending.backup.empty() && ::access(pending.target.c_str(), F_OK) != 0)
      ::rename(pending.backup.c_str(), pending.target.c_str());  // moved aside: move it back
    else if (!pending.backup.empty())
      ::unlink(pending.backup.c_str());
    pending.backup.clear();
    pending.stage.store(Stage::written);  // the temporary is still there, to be removed
    throw MeshFileError(file.path.string(), 0,
                        "cannot rename into place (" + error_text(error) + ")");
  }
}

void sync_folder(const std::filesystem::path& folder) {
  const std::string name = folder.empty() ? std::string(".") : folder.string();
  const int descriptor = ::open(name.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (descriptor < 0) return;
  ::fsync(descriptor);  // best effort: some file systems refuse to sync a folder
  ::close(descriptor);
}

}  // namespace

void write_files_atomically(std::span<const OutputFile> files) {
  // The last of several files with one path wins.
  std::vector<const OutputFile*> unique;
  for (std::size_t i = 0; i < files.size(); ++i) {
    const bool later =
        std::any_of(files.begin() + static_cast<std::ptrdiff_t>(i) + 1, files.end(),
                    [&](const OutputFile& other) { return other.path == files[i].path; });
    if (!later) unique.push_back(&files[i]);
  }
  for (const OutputFile* file : unique) check_name(file->path);
  std::vector<Registration> registrations(unique.size());
  try {
    for (std::size_t i = 0; i < unique.size(); ++i) write_temporary(*unique[i], registrations[i]);
    for (std::size_t i = 0; i < unique.size(); ++i)
      rename_into_place(*unique[i], registrations[i].get());
  } catch (...) {
    // Back to front: what this call renamed gets its old bytes back (or goes, when there were
    // none), the other files lose their temporaries.
    for (std::size_t i = registrations.size(); i-- > 0;) {
      const SignalBlock block;
      if (Pending* pending = registrations[i].get_if()) undo(*pending);
      registrations[i].release();
    }
    throw;
  }
  std::set<std::filesystem::path> folders;
  for (const OutputFile* file : unique) folders.insert(file->path.parent_path());
  for (const auto& folder : folders) sync_folder(folder);
  {
    // All at once: a signal between two files must not undo some of them and keep others.
    const SignalBlock block;
    for (auto& registration : registrations) registration.get().stage.store(Stage::committed);
  }
  for (auto& registration : registrations) {
    const SignalBlock block;
    undo(registration.get());  // removes the `.old` link
    registration.release();
  }
}

void install_output_cleanup_handlers() {
  static const bool installed = [] {
    struct sigaction action {};
    action.sa_handler = remove_outputs_and_die;
    sigemptyset(&action.sa_mask);
    sigaddset(&action.sa_mask, SIGINT);
    sigaddset(&action.sa_mask, SIGTERM);
    for (int signal_number : {SIGINT, SIGTERM}) {
      struct sigaction previous {};
      // A signal the parent set to be ignored stays ignored (as a shell's `nohup` expects).
      if (::sigaction(signal_number, nullptr, &previous) == 0 && previous.sa_handler == SIG_IGN)
        continue;
      ::sigaction(signal_number, &action, nullptr);
    }
    return true;
  }();
  (void)installed;
}

}  // namespace fishbone::geom
