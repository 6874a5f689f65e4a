// Instrumentation for the bench: which calls pass gqmesh's inline filter and which go on to the
// out-of-line stages (and of those, which go straight to GMP). The library keeps no counters; the
// filter stage is public as gq::orient2d_filter & co. (the same code gq::orient2d runs first), so
// the bench simply calls it once more per case, outside the timed loops.
#include <gq/predicates.hpp>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "kernels.hpp"

namespace gqbench {

namespace {

// A copy of the exponent gate of predicates/src/range.hpp: the out-of-line stages rescale the
// input by a power of two into a window of exponents; when the coordinates span more exponents
// than the window (for a predicate of degree k: (980/k - 12) + 900/k bits between the highest set
// bit and the lowest), the call goes to the GMP stage.
bool too_wide(const double* c, std::size_t count, int degree) {
  int top = std::numeric_limits<int>::min(), lsb = std::numeric_limits<int>::max();
  for (std::size_t i = 0; i < count; ++i) {
    const auto bits = std::bit_cast<std::uint64_t>(c[i]);
    const auto biased = static_cast<int>((bits >> 52) & 0x7ff);
    std::uint64_t mant = bits & ((std::uint64_t{1} << 52) - 1);
    if (biased == 0x7ff) return false;
    if (biased == 0 && mant == 0) continue;
    int scale = -1074;
    if (biased != 0) {
      mant |= std::uint64_t{1} << 52;
      scale = biased - 1075;
    }
    lsb = std::min(lsb, scale + std::countr_zero(mant));
    top = std::max(top, scale + static_cast<int>(std::bit_width(mant)));
  }
  if (top == std::numeric_limits<int>::min()) return false;
  const int lo = -(900 / degree), hi = 980 / degree - 12;
  return top - lsb > hi - lo;
}

}  // namespace

int filter_sign(Pred p, const double* c) {
  switch (p) {
    case Pred::orient2d: return gq::orient2d_filter(c, c + 2, c + 4);
    case Pred::incircle: return gq::incircle_filter(c, c + 2, c + 4, c + 6);
    case Pred::orient3d: return gq::orient3d_filter(c, c + 3, c + 6, c + 9);
    case Pred::insphere: return gq::insphere_filter(c, c + 3, c + 6, c + 9, c + 12);
  }
  return 0;
}

bool goes_to_gmp(Pred p, const double* c) { return too_wide(c, stride_of(p), degree_of(p)); }

}  // namespace gqbench
