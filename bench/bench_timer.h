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

// "0.123 s wall, 0.118 s cpu" since `start`.
inline std::string elapsed(const Timer& start) {
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start.wall).count();
  const double cpu = static_cast<double>(std::clock() - start.processor) / CLOCKS_PER_SEC;
  char text[64];
  std::snprintf(text, sizeof text, "%.3f s wall, %.3f s cpu", wall, cpu);
  return text;
}

}  // namespace fishbone::bench
