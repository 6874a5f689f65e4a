// The deterministic random source of the test suites. The engine's output is fixed by the C++
// standard, and the conversions to doubles are written out rather than left to the library's
// distributions (whose algorithms are not specified), so a seed gives the same cases everywhere.
#pragma once

#include <cstdint>
#include <random>

namespace gq::test {

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  /// Uniform in [0, 1), a multiple of 2^-53.
  double unit() { return static_cast<double>(engine_() >> 11) * 0x1p-53; }
  /// Uniform in [-1, 1), exactly: 2u is a multiple of 2^-52 in [0, 2).
  double symmetric() { return 2.0 * unit() - 1.0; }
  /// Uniform integer in [lo, hi].
  std::int64_t integer(std::int64_t lo, std::int64_t hi) {
    return lo + static_cast<std::int64_t>(engine_() % static_cast<std::uint64_t>(hi - lo + 1));
  }
  int small(int lo, int hi) { return static_cast<int>(integer(lo, hi)); }
  double sign() { return (engine_() & 1) != 0 ? 1.0 : -1.0; }

 private:
  std::mt19937_64 engine_;
};

}  // namespace gq::test
