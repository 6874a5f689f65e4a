// Double-double ("double-word") arithmetic for the predicates' middle stage: a value hi + lo with
// |lo| <= 2^-53 |hi|, about 106 bits. Each operation below has a proven relative error bound
// (u = 2^-53), valid when nothing overflows or underflows, which range.hpp guarantees:
//   dd_add  Joldes, Muller & Popescu's AccurateDWPlusDW (ACM TOMS 44(2), 2017, Algorithm 6):
//           relative error at most 3u^2 / (1 - 4u), even under cancellation;
//   dd_mul  exact hi*hi product plus the two cross terms, rounded: at most 9u^2 (derivation in
//           docs/robustness.md; the lo*lo term, the cross products' and their sums' roundings).
// We use 9u^2 for both, so an expression of depth D has error at most ((1 + 9u^2)^D - 1) P, where
// P is its permanent (the same expression with every term made non-negative).
#pragma once

#include "expansion.hpp"

namespace gq::detail {

struct DD {
  double hi, lo;
};

// a - b exactly.
inline DD dd_diff(double a, double b) noexcept {
  DD r;
  two_diff(a, b, r.hi, r.lo);
  return r;
}

inline DD dd_add(DD x, DD y) noexcept {
  double sh, sl, th, tl;
  two_sum(x.hi, y.hi, sh, sl);
  two_sum(x.lo, y.lo, th, tl);
  double vh, vl;
  fast_two_sum(sh, sl + th, vh, vl);
  DD r;
  fast_two_sum(vh, tl + vl, r.hi, r.lo);
  return r;
}

inline DD dd_neg(DD x) noexcept { return {-x.hi, -x.lo}; }

inline DD dd_sub(DD x, DD y) noexcept { return dd_add(x, dd_neg(y)); }

inline DD dd_mul(DD x, DD y) noexcept {
  double ch, cl;
  two_product(x.hi, y.hi, ch, cl);
  const double cross = x.hi * y.lo + x.lo * y.hi;
  DD r;
  fast_two_sum(ch, cl + cross, r.hi, r.lo);
  return r;
}

}  // namespace gq::detail
