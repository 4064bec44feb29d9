// The stdlib modules written in .fish, embedded into the binary at build time
// (stdlib/CMakeLists.txt generates embedded_modules.inc from stdlib/*.fish).
#include <string_view>
#include <utility>

#include "stdlib/stdlib.h"

namespace fishbone::stdlib {
namespace {
#include "embedded_modules.inc"
}  // namespace

lang::MapModuleProvider embedded_modules() {
  lang::MapModuleProvider provider;
  for (const auto& [name, text] : embedded_module_texts)
    if (!name.empty()) provider.add(std::string(name), std::string(text));
  return provider;
}

}  // namespace fishbone::stdlib
