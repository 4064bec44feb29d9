#pragma once
// Writing output files all or nothing (docs/mesh-io.md, "Atomic output").
//
// write_files_atomically writes a set of files in two phases:
//   1. every file's bytes go to a new temporary file beside it, `.<name>.<pid>.<n>.tmp`
//      (created with O_CREAT | O_EXCL | O_NOFOLLOW, so an existing file or a planted symlink is
//      never opened; <n> is a per-process counter), which is written, fsync'ed and closed;
//   2. each existing target is hard-linked aside to `.<name>.<pid>.<n>.old` and the temporary
//      renamed onto it (rename is atomic: a reader sees the old bytes or the new ones, never a
//      mix). When a rename fails, the files renamed before it in this call are put back (the
//      old bytes from their link, or removed when there was none). When all succeed, the
//      folders are fsync'ed and the `.old` links removed.
// A failure in either phase leaves no temporary file, every target as it was, and throws
// MeshFileError(path, 0, reason).
//
// SIGINT and SIGTERM: install_output_cleanup_handlers() makes the process, on those signals,
// remove its temporaries, put back what a commit in progress had renamed, and then die of the
// signal as it would have. The registry it reads is the one piece of process-wide state in
// geom: a signal handler cannot be handed an object.

#include <filesystem>
#include <functional>
#include <span>
#include <string_view>

namespace fishbone::geom {

// Takes the next piece of a file's bytes (a writer that formats in pieces calls it repeatedly).
using ChunkWriter = std::function<void(std::string_view)>;

struct OutputFile {
  std::filesystem::path path;
  std::string_view bytes;
  // When set, the bytes instead: called once in phase 1, it hands the file's bytes in order to
  // the writer it is given (which writes them to the temporary file, so no whole copy of the file
  // is ever held in memory). An exception out of it fails the call as a failed write does.
  std::function<void(const ChunkWriter&)> produce = {};
};

// The longest output file name (one path component, in bytes): what Linux file systems allow.
// Temporary and `.old` names are shortened to fit; the pid and the counter keep them unique.
inline constexpr std::size_t max_file_name_bytes = 255;

// Writes every file or none (see above). A path naming the same file twice: the last wins.
// Throws MeshFileError for a name longer than max_file_name_bytes, a missing folder, a folder
// at a target, no permission, a full disk.
void write_files_atomically(std::span<const OutputFile> files);

// Installs the SIGINT/SIGTERM handlers described above (once; later calls do nothing).
void install_output_cleanup_handlers();

}  // namespace fishbone::geom
