// The fishbone command: a thin client over stdlib (see cli/app.h).
#include <iostream>

#include "cli/app.h"

int main(int argc, char** argv) {
  fishbone::cli::Console console{std::cout, std::cerr};
  return fishbone::cli::run(argc, argv, console);
}
