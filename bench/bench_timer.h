#pragma once
// Wall and processor time of one step of a benchmark: on a shared machine the processor time is
// the figure to compare.

#include <chrono>
#include <cstdio>
#include <ctime>
#include <string>

namespace fishbone::bench {

struct Timer {
  std::chrono::steady_clock::time_point wall = std::chrono::steady_clock::now();
  std::clock_t processor = std::clock();
};

// Milliseconds of wall and processor time since `start`.
struct Elapsed {
  double wall_ms = 0;
  double cpu_ms = 0;
};
inline Elapsed elapsed_ms(const Timer& start) {
  return {std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start.wall)
              .count(),
          1000.0 * static_cast<double>(std::clock() - start.processor) / CLOCKS_PER_SEC};
}

// "0.123 s wall, 0.118 s cpu" since `start`.
inline std::string elapsed(const Timer& start) {
  const Elapsed time = elapsed_ms(start);
  char text[64];
  std::snprintf(text, sizeof text, "%.3f s wall, %.3f s cpu", time.wall_ms / 1000,
                time.cpu_ms / 1000);
  return text;
}

}  // namespace fishbone::bench
