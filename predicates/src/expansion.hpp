// Expansion arithmetic (Shewchuk 1997, section 2): a real number held exactly as a sum of doubles
// e[0] + e[1] + ... + e[n-1], nonoverlapping and ordered by increasing magnitude. Every operation
// here is exact provided no intermediate result overflows or underflows; predicates.cpp guarantees
// that by rescaling its input by a power of two before calling them (see range_gate there).
//
// This file is compiled with -ffp-contract=off: each function relies on every operation being
// rounded separately, except where std::fma is called on purpose.
#pragma once

#include <cmath>
#include <cstddef>

namespace gq::detail {

// x + y = a + b exactly, with x = fl(a + b).
inline void two_sum(double a, double b, double& x, double& y) noexcept {
  x = a + b;
  const double bv = x - a;
  const double av = x - bv;
  y = (a - av) + (b - bv);
}

// The same when |a| >= |b| (or a == 0).
inline void fast_two_sum(double a, double b, double& x, double& y) noexcept {
  x = a + b;
  y = b - (x - a);
}

// x + y = a - b exactly.
inline void two_diff(double a, double b, double& x, double& y) noexcept {
  x = a - b;
  const double bv = a - x;
  const double av = x + bv;
  y = (a - av) + (bv - b);
}

// The rounding error of x = fl(a - b): a - b = x + two_diff_tail(a, b, x).
inline double two_diff_tail(double a, double b, double x) noexcept {
  const double bv = a - x;
  const double av = x + bv;
  return (a - av) + (bv - b);
}

// x + y = a * b exactly, with x = fl(a * b).
inline void two_product(double a, double b, double& x, double& y) noexcept {
  x = a * b;
#if defined(__FMA__) || defined(__ARM_FEATURE_FMA)
  y = std::fma(a, b, -x);
#else
  // Dekker's split: a = ahi + alo with both halves of at most 26 significant bits.
  constexpr double splitter = 134217729.0;  // 2^27 + 1
  const double ca = splitter * a, cb = splitter * b;
  const double ahi = ca - (ca - a), bhi = cb - (cb - b);
  const double alo = a - ahi, blo = b - bhi;
  y = alo * blo - (((x - ahi * bhi) - alo * bhi) - ahi * blo);
#endif
}

// h = a*b - c*d exactly, as an expansion of up to 4 components (zeros removed). Returns the length.
inline int two_two_product_diff(double a, double b, double c, double d, double* h) noexcept;

// h = e + f. Both nonoverlapping and increasing; h too (zeros removed). h must hold elen + flen
// doubles and must not alias e or f. Returns the length of h.
int expansion_sum(int elen, const double* e, int flen, const double* f, double* h) noexcept;

// h = e * b. h must hold 2 * elen doubles and must not alias e. Returns the length of h.
int scale_expansion(int elen, const double* e, double b, double* h) noexcept;

// h = e * b * b (twice scale_expansion, through the caller's scratch of 2 * elen doubles).
// h must hold 4 * elen doubles.
int scale_expansion_twice(int elen, const double* e, double b, double* scratch, double* h) noexcept;

// Negates e in place.
inline void negate(int elen, double* e) noexcept {
  for (int i = 0; i < elen; ++i) e[i] = -e[i];
}

// The exact sign of the value: the sign of its largest (last) component, 0 for the empty expansion.
inline int sign_of(int elen, const double* e) noexcept {
  if (elen == 0) return 0;
  return e[elen - 1] > 0.0 ? 1 : (e[elen - 1] < 0.0 ? -1 : 0);
}

inline int two_two_product_diff(double a, double b, double c, double d, double* h) noexcept {
  double p1, p0, q1, q0;
  two_product(a, b, p1, p0);
  two_product(c, d, q1, q0);
  const double e[2] = {p0, p1};
  const double f[2] = {-q0, -q1};
  return expansion_sum(2, e, 2, f, h);
}

}  // namespace gq::detail
