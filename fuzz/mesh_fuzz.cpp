// Fuzz target: one mesh reader (FISHBONE_FUZZ_FORMAT: obj, off, ply or stl) on bytes in memory,
// then validation and repair. MeshFileError is the expected answer to a bad file; anything else
// escaping (or a crash, a sanitizer report, a hang) is a finding.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "geom/mesh/io.h"

#define FISHBONE_STRINGIFY2(x) #x
#define FISHBONE_STRINGIFY(x) FISHBONE_STRINGIFY2(x)

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace fishbone::geom;
  const auto format =
      format_from_extension(std::string_view("x." FISHBONE_STRINGIFY(FISHBONE_FUZZ_FORMAT)));
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  ReadOptions options;
  // STL: the last byte, when there is one, also picks a weld tolerance (0 or 1e-3).
  if (*format == MeshFormat::stl && size > 0)
    options.weld_tolerance = data[size - 1] % 2 ? 0 : 1e-3;
  try {
    const LoadedMesh loaded = read_mesh_from_string(bytes, *format, "fuzz", options);
    (void)format_mesh(loaded.mesh, *format);  // what was read can be written
  } catch (const MeshFileError&) {
  }
  return 0;
}
