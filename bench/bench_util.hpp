// What the side-by-side benches share: their clocks, their random numbers, the machine's name,
// number formats and the PASS/FAIL lines of their targets.
#pragma once

#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>

#if defined(__unix__) || defined(__APPLE__)
#include <time.h>
#include <unistd.h>
#endif

namespace gqbench {

/// steady_clock, in nanoseconds.
inline double now_wall_ns() {
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

/// The thread's CPU time (user + system) where POSIX offers it, so that time slices lost to other
/// processes on a shared machine are not counted; wall time otherwise. In nanoseconds.
inline double now_cpu_ns() {
#if defined(CLOCK_THREAD_CPUTIME_ID)
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e9 + static_cast<double>(ts.tv_nsec);
#else
  return now_wall_ns();
#endif
}

/// Resident set size now, in bytes (/proc/self/statm; 0 where unavailable).
inline std::size_t resident_bytes() {
#if defined(__linux__)
  std::ifstream f("/proc/self/statm");
  std::size_t size = 0, resident = 0;
  if (f >> size >> resident) return resident * static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
#endif
  return 0;
}

/// splitmix64: small, fast and the same on every platform (the std distributions are not).
struct Rng {
  std::uint64_t s;
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1p-53; }  // [0, 1)
  double symmetric() { return 2.0 * uniform() - 1.0; }                     // [-1, 1)
  double between(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }
  double normal() {  // Box-Muller
    const double u = 1.0 - uniform(), v = uniform();
    return std::sqrt(-2.0 * std::log(u)) * std::cos(2.0 * std::numbers::pi * v);
  }
};

/// The CPU's model name (/proc/cpuinfo), or "unknown".
inline std::string machine() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("model name", 0) == 0) {
      const auto p = line.find(':');
      if (p != std::string::npos) return line.substr(p + 2);
    }
  return "unknown";
}

/// Milliseconds with 3 significant digits or so.
inline std::string ms_str(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v < 10.0 ? "%.2f" : v < 100.0 ? "%.1f" : "%.0f", v);
  return buf;
}

/// a / b with `digits` decimals, "n/a" unless both are positive.
inline std::string ratio_str(double a, double b, int digits = 2) {
  if (a <= 0.0 || b <= 0.0) return "n/a";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", digits, a / b);
  return buf;
}

/// The targets' lines: "- PASS what", "- FAIL what", "- info what".
struct Verdicts {
  int pass = 0, fail = 0;
  void check(bool ok, const std::string& what) {
    std::printf("- %s %s\n", ok ? "PASS" : "FAIL", what.c_str());
    (ok ? pass : fail)++;
  }
  static void info(const std::string& what) { std::printf("- info %s\n", what.c_str()); }
};

/// A "### title" section listing `lines` (nothing when there are none).
template <class Lines>
void print_failures(const char* title, const Lines& lines) {
  if (lines.empty()) return;
  std::printf("\n### %s\n\n", title);
  for (const std::string& s : lines) std::printf("- %s\n", s.c_str());
}

}  // namespace gqbench
