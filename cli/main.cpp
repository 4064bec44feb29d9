// The fishbone command: a thin client over stdlib (see cli/app.h).
#include <iostream>

#include "cli/app.h"
#include "geom/mesh/output_files.h"

int main(int argc, char** argv) {
  fishbone::geom::install_output_cleanup_handlers();  // temporaries go on SIGINT/SIGTERM
  fishbone::cli::Console console{std::cout, std::cerr};
  return fishbone::cli::run(argc, argv, console);
}
