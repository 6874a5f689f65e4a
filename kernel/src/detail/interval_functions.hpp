// The elementary functions over gq::Interval, shared by the expression evaluator and the
// parametric patches: the C library's result widened by one ulp each way, which is sound while the
// library is off by less than one ulp (glibc documents this for these functions on x86_64; see
// <gq/kernel/expression.hpp>).
#pragma once

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gq/kernel/interval.hpp>

namespace gq::detail {

// a^n for an integer n over an interval type T (repeated squaring: exact signs for any base; a
// negative n is 1 / a^-n).
template <class T>
T power_by_squaring(const T& a, int n) {
  if (n == 0) return T(1.0);
  if (n < 0) return T(1.0) / power_by_squaring(a, -n);
  if (n == 1) return a;
  const T even = square(power_by_squaring(a, n / 2));
  return n % 2 == 0 ? even : even * a;
}

inline Interval widen(double lo, double hi) { return Interval(next_down(lo), next_up(hi)); }
inline Interval isqrt(const Interval& a) { return a.lo() < 0 ? Interval::whole() : sqrt(a); }
inline Interval iexp(const Interval& a) {
  return Interval(std::max(0.0, next_down(std::exp(a.lo()))), next_up(std::exp(a.hi())));
}
inline Interval ilog(const Interval& a) {
  if (!(a.lo() > 0)) return Interval::whole();
  return widen(std::log(a.lo()), std::log(a.hi()));
}
// sin over [lo, hi]: the ends, and +-1 where the interval may hold a peak (pi/2 + 2k pi) or a
// trough (-pi/2 + 2k pi), located with a margin far above the rounding of the test.
inline Interval isin(const Interval& a) {
  const double lo = a.lo(), hi = a.hi();
  if (!(std::isfinite(lo) && std::isfinite(hi)) || hi - lo >= 6.0 || std::fabs(lo) > 1e8 || std::fabs(hi) > 1e8)
    return Interval(-1.0, 1.0);
  const double s1 = std::sin(lo), s2 = std::sin(hi);
  double bottom = next_down(std::min(s1, s2)), top = next_up(std::max(s1, s2));
  const double two_pi = 2 * std::numbers::pi, margin = 1e-7;
  auto holds = [&](double phase) {  // some phase + 2k pi within [lo - margin, hi + margin]
    const double k = std::ceil((lo - margin - phase) / two_pi);
    return phase + k * two_pi <= hi + margin;
  };
  if (holds(std::numbers::pi / 2)) top = 1.0;
  if (holds(-std::numbers::pi / 2)) bottom = -1.0;
  return Interval(std::max(-1.0, bottom), std::min(1.0, top));
}
inline Interval icos(const Interval& a) {
  // cos(x) = sin(x + pi/2), pi/2 enclosed.
  return isin(a + Interval(next_down(std::numbers::pi / 2), next_up(std::numbers::pi / 2)));
}
// sin and cos over [lo, hi] together, from the C library's sin and cos at the two ends (the
// compiler makes each pair one sincos call), each widened by one ulp, and the peaks and troughs
// in between as in isin: sin's at pi/2 and -pi/2, cos's at 0 and pi (+ 2k pi). A point needs no
// peak test: its sin and cos one ulp either way are the enclosure. Cheaper than isin and icos
// apart (two calls for the ends instead of four).
inline void isincos(const Interval& a, Interval& s, Interval& c) {
  const double lo = a.lo(), hi = a.hi();
  if (!(std::isfinite(lo) && std::isfinite(hi)) || hi - lo >= 6.0 || std::fabs(lo) > 1e8 || std::fabs(hi) > 1e8) {
    s = c = Interval(-1.0, 1.0);
    return;
  }
  const double s1 = std::sin(lo), c1 = std::cos(lo);
  if (lo == hi) {
    s = Interval(std::max(-1.0, next_down(s1)), std::min(1.0, next_up(s1)));
    c = Interval(std::max(-1.0, next_down(c1)), std::min(1.0, next_up(c1)));
    return;
  }
  const double s2 = std::sin(hi), c2 = std::cos(hi);
  const double two_pi = 2 * std::numbers::pi, margin = 1e-7;
  auto holds = [&](double phase) {  // some phase + 2k pi within [lo - margin, hi + margin]
    const double k = std::ceil((lo - margin - phase) / two_pi);
    return phase + k * two_pi <= hi + margin;
  };
  const double s_top = holds(std::numbers::pi / 2) ? 1.0 : next_up(std::max(s1, s2));
  const double s_bottom = holds(-std::numbers::pi / 2) ? -1.0 : next_down(std::min(s1, s2));
  const double c_top = holds(0.0) ? 1.0 : next_up(std::max(c1, c2));
  const double c_bottom = holds(std::numbers::pi) ? -1.0 : next_down(std::min(c1, c2));
  s = Interval(std::max(-1.0, s_bottom), std::min(1.0, s_top));
  c = Interval(std::max(-1.0, c_bottom), std::min(1.0, c_top));
}

}  // namespace gq::detail
