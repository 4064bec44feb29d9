// Fuzz target: the -p parameter-set reader (cli/parameter_sets.cpp) on text in memory. InputError
// is the expected answer to a bad file.
#include <cstddef>
#include <cstdint>
#include <string>

#include "cli/app.h"
#include "cli/parameter_sets.h"

namespace fishbone::cli {
// parameter_sets.cpp also holds the reading of a file, which this target never calls; the
// definition in script_session.cpp would drag in the whole stdlib.
std::string read_text_file(const std::string&) {
  throw InputError{"the fuzz target reads no file"};
}
}  // namespace fishbone::cli

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)fishbone::cli::parameter_sets_from_text(text, "fuzz.json", "");
  } catch (const fishbone::cli::InputError&) {
  }
  return 0;
}
