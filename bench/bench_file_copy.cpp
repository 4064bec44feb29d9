// Whether a replay's file could be written as a copy of the last one plus its changed chunks
// (issue 15, part 4: "writing only what changed where a format allows"; docs/benchmarks.md,
// section 3). On the folder's file system, for a file of `megabytes` MB (default 47: the OBJ of
// bench_reevaluate's million faces), the processor time of making the new file
//  - by write(2) from memory, as the file host does (its chunks are in memory, formatted or kept);
//  - by copy_file_range(2) from the old file (kernel-side; a reflink where the file system shares
//    extents, a copy in the kernel otherwise);
//  - and of what a copy needs first to trust the old file: reading it back and comparing it;
// then fsync and the removal of the file, for either. Prints figures, asserts nothing.
//
//   bench_file_copy [folder = the temporary folder] [megabytes = 47] [repetitions = 5]

#include <fcntl.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

namespace {

double cpu_ms() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const auto ms = [](const timeval& t) { return 1e3 * double(t.tv_sec) + double(t.tv_usec) / 1e3; };
  return ms(usage.ru_utime) + ms(usage.ru_stime);
}

bool write_all(int descriptor, const std::string& bytes) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t count = ::write(descriptor, bytes.data() + done, bytes.size() - done);
    if (count <= 0) return false;
    done += static_cast<std::size_t>(count);
  }
  return true;
}

bool copy_all(int from, int to, std::size_t size) {
  loff_t in = 0, out = 0;
  while (size > 0) {
    const ssize_t count = ::copy_file_range(from, &in, to, &out, size, 0);
    if (count <= 0) return false;
    size -= static_cast<std::size_t>(count);
  }
  return true;
}

bool same_as(int descriptor, const std::string& bytes) {
  std::vector<char> buffer(1 << 20);
  std::size_t at = 0;
  for (;;) {
    const ssize_t count = ::read(descriptor, buffer.data(), buffer.size());
    if (count < 0) return false;
    if (count == 0) return at == bytes.size();
    const auto n = static_cast<std::size_t>(count);
    if (at + n > bytes.size() || std::memcmp(buffer.data(), bytes.data() + at, n) != 0)
      return false;
    at += n;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::filesystem::path folder =
      argc > 1 ? std::filesystem::path(argv[1]) : std::filesystem::temp_directory_path();
  const std::size_t megabytes = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 47;
  const int repetitions = argc > 3 ? std::atoi(argv[3]) : 5;
  // Text like an OBJ's lines (digits, blanks, signs, newlines), not a run of one byte.
  std::string bytes(megabytes << 20, ' ');
  const char alphabet[] = "0123456789 .\n-v0123456789 e\nf ";
  for (std::size_t i = 0; i < bytes.size(); ++i)
    bytes[i] = alphabet[(i * 2654435761u >> 7) % (sizeof alphabet - 1)];
  const std::string old_file = (folder / "bench_file_copy.old").string();
  const std::string new_file = (folder / "bench_file_copy.new").string();
  int descriptor = ::open(old_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (descriptor < 0 || !write_all(descriptor, bytes) || ::fsync(descriptor) != 0) {
    std::fprintf(stderr, "bench_file_copy: cannot write %s\n", old_file.c_str());
    return 1;
  }
  ::close(descriptor);
  std::printf("bench_file_copy: %zu MB in %s, processor time (user + system) per file, ms\n",
              megabytes, folder.string().c_str());
  std::printf("  %-8s %-8s %-8s | %-15s %-8s %-8s | %-10s\n", "write", "fsync", "unlink",
              "copy_file_range", "fsync", "unlink", "read+cmp");
  bool ok = true;
  for (int r = 0; r < repetitions && ok; ++r) {
    double t[8];
    t[0] = cpu_ms();
    descriptor = ::open(new_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ok = descriptor >= 0 && write_all(descriptor, bytes);
    t[1] = cpu_ms();
    ok = ok && ::fsync(descriptor) == 0;
    ::close(descriptor);
    t[2] = cpu_ms();
    ::unlink(new_file.c_str());
    t[3] = cpu_ms();
    const int from = ::open(old_file.c_str(), O_RDONLY);
    descriptor = ::open(new_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ok = ok && from >= 0 && descriptor >= 0 && copy_all(from, descriptor, bytes.size());
    t[4] = cpu_ms();
    ok = ok && ::fsync(descriptor) == 0;
    ::close(descriptor);
    t[5] = cpu_ms();
    ::unlink(new_file.c_str());
    t[6] = cpu_ms();
    ok = ok && ::lseek(from, 0, SEEK_SET) == 0 && same_as(from, bytes);
    ::close(from);
    t[7] = cpu_ms();
    std::printf("  %-8.1f %-8.1f %-8.1f | %-15.1f %-8.1f %-8.1f | %-10.1f\n", t[1] - t[0],
                t[2] - t[1], t[3] - t[2], t[4] - t[3], t[5] - t[4], t[6] - t[5], t[7] - t[6]);
  }
  ::unlink(old_file.c_str());
  if (!ok) std::fprintf(stderr, "bench_file_copy: a write, copy or read failed\n");
  return ok ? 0 : 1;
}
