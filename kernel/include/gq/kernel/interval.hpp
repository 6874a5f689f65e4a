// Certified interval arithmetic over double, and the sign-with-certainty it yields.
//
// An Interval [lo, hi] encloses a real number. Every operation returns an interval that contains
// every result of the operation on numbers from its operands (outward rounding), so a chain of
// operations encloses the exact value of the expression. Rounding is emulated under the default
// round-to-nearest mode, so no rounding-mode switch (and no -frounding-math) is needed:
//   + and -   use the exact error of two_sum to round each bound in the right direction, so point
//             operands whose sum is representable stay exact points;
//   * / sqrt  round to nearest and step one ulp outward (the rounding error of round-to-nearest is
//             at most half an ulp, including underflow to subnormals and overflow to infinity);
//             a zero point operand of * gives an exact zero.
// Empty intervals do not exist; NaN operands give the whole line [-inf, inf] (nothing certified).
// Bounds are never NaN, so min and max below are plain comparisons (no libm fmin/fmax calls).
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <iosfwd>
#include <limits>

#include <gq/predicates/config.hpp>

namespace gq {

/// The sign of a quantity known exactly.
enum class Sign : int { negative = -1, zero = 0, positive = 1 };

/// The sign of a quantity known to lie in an interval: certain (negative, zero, positive) or
/// uncertain when the interval straddles or touches zero without being [0, 0].
enum class UncertainSign : int { negative = -1, zero = 0, positive = 1, uncertain = 2 };

/// Writes "negative", "zero", "positive" (and "uncertain").
std::ostream& operator<<(std::ostream& out, Sign s);
std::ostream& operator<<(std::ostream& out, UncertainSign s);

constexpr Sign operator-(Sign s) noexcept { return static_cast<Sign>(-static_cast<int>(s)); }
constexpr Sign operator*(Sign a, Sign b) noexcept {
  return static_cast<Sign>(static_cast<int>(a) * static_cast<int>(b));
}
constexpr int to_int(Sign s) noexcept { return static_cast<int>(s); }
constexpr Sign sign_of(int s) noexcept { return s > 0 ? Sign::positive : (s < 0 ? Sign::negative : Sign::zero); }

/// The next double above x (+inf stays +inf, -inf goes to -DBL_MAX, NaN stays NaN).
inline double next_up(double x) noexcept {
  if (std::isnan(x) || x == std::numeric_limits<double>::infinity()) return x;
  if (x == 0.0) return std::numeric_limits<double>::denorm_min();
  const auto bits = std::bit_cast<std::uint64_t>(x);
  return std::bit_cast<double>(x > 0.0 ? bits + 1 : bits - 1);
}
/// The next double below x.
inline double next_down(double x) noexcept { return -next_up(-x); }

class Interval {
 public:
  /// [0, 0].
  constexpr Interval() noexcept = default;
  /// The point [x, x]; x must not be NaN (a NaN gives the whole line).
  constexpr Interval(double x) noexcept  // NOLINT: implicit on purpose, a double is exact
      : lo_(x == x ? x : -std::numeric_limits<double>::infinity()),
        hi_(x == x ? x : std::numeric_limits<double>::infinity()) {}
  /// [lo, hi]. Pre: lo <= hi (otherwise, or with a NaN, the whole line).
  constexpr Interval(double lo, double hi) noexcept : lo_(lo), hi_(hi) {
    if (!(lo <= hi)) *this = whole();
  }

  static constexpr Interval whole() noexcept {
    Interval r;
    r.lo_ = -std::numeric_limits<double>::infinity();
    r.hi_ = std::numeric_limits<double>::infinity();
    return r;
  }

  constexpr double lo() const noexcept { return lo_; }
  constexpr double hi() const noexcept { return hi_; }
  constexpr bool is_point() const noexcept { return lo_ == hi_; }
  constexpr bool contains(double x) const noexcept { return lo_ <= x && x <= hi_; }
  /// hi - lo rounded up (an upper bound on the width).
  double width() const noexcept { return next_up(hi_ - lo_); }
  /// The largest distance from x to a point of the interval, rounded up. Pre: x finite.
  double max_distance(double x) const noexcept {
    const double d = std::max(hi_ - x, x - lo_);
    return next_up(d);
  }

  /// Positive or negative when the whole interval is; zero only for [0, 0]; otherwise uncertain.
  constexpr UncertainSign sign() const noexcept {
    if (lo_ > 0.0) return UncertainSign::positive;
    if (hi_ < 0.0) return UncertainSign::negative;
    if (lo_ == 0.0 && hi_ == 0.0) return UncertainSign::zero;
    return UncertainSign::uncertain;
  }

  friend Interval operator+(Interval a, Interval b) noexcept {
    const double lo = a.lo_ + b.lo_, hi = a.hi_ + b.hi_;
    constexpr double big = std::numeric_limits<double>::max();
    if (!(std::fabs(lo) <= big && std::fabs(hi) <= big)) [[unlikely]]
      return {add_down(a.lo_, b.lo_), add_up(a.hi_, b.hi_)};  // infinite bounds or overflow
    // The exact errors of the two rounded sums (two_sum): a bound steps one ulp outward only where
    // rounding moved it inward. A sum that rounds to 0 is exact, so a stepped bound is not 0.
    const double vl = lo - a.lo_, el = (a.lo_ - (lo - vl)) + (b.lo_ - vl);
    const double vh = hi - a.hi_, eh = (a.hi_ - (hi - vh)) + (b.hi_ - vh);
    return from_bounds(el < 0.0 ? -step_out(-lo) : lo, eh > 0.0 ? step_out(hi) : hi);
  }
  friend Interval operator-(Interval a) noexcept { return from_bounds(-a.hi_, -a.lo_); }
  friend Interval operator-(Interval a, Interval b) noexcept { return a + (-b); }
  friend Interval operator*(Interval a, Interval b) noexcept {
    if ((a.lo_ == 0.0 && a.hi_ == 0.0) || (b.lo_ == 0.0 && b.hi_ == 0.0)) return {};
    const double p1 = a.lo_ * b.lo_, p2 = a.lo_ * b.hi_, p3 = a.hi_ * b.lo_, p4 = a.hi_ * b.hi_;
    if (std::isnan(p1) || std::isnan(p2) || std::isnan(p3) || std::isnan(p4)) return whole();  // 0 * inf
    return from_bounds(next_down(std::min(std::min(p1, p2), std::min(p3, p4))),
                       next_up(std::max(std::max(p1, p2), std::max(p3, p4))));
  }
  /// Division; whole() when b contains zero.
  friend Interval operator/(Interval a, Interval b) noexcept {
    if (b.lo_ <= 0.0 && b.hi_ >= 0.0) return whole();
    if (a.lo_ == 0.0 && a.hi_ == 0.0) return {};
    const double q1 = a.lo_ / b.lo_, q2 = a.lo_ / b.hi_, q3 = a.hi_ / b.lo_, q4 = a.hi_ / b.hi_;
    if (std::isnan(q1) || std::isnan(q2) || std::isnan(q3) || std::isnan(q4)) return whole();
    return from_bounds(next_down(std::min(std::min(q1, q2), std::min(q3, q4))),
                       next_up(std::max(std::max(q1, q2), std::max(q3, q4))));
  }
  Interval& operator+=(Interval b) noexcept { return *this = *this + b; }
  Interval& operator-=(Interval b) noexcept { return *this = *this - b; }
  Interval& operator*=(Interval b) noexcept { return *this = *this * b; }
  Interval& operator/=(Interval b) noexcept { return *this = *this / b; }

  /// x^2, tighter than x * x when x straddles zero (the result is never negative).
  friend Interval square(Interval a) noexcept {
    const double l = std::fabs(a.lo_), h = std::fabs(a.hi_);
    const double mx = std::max(l, h);
    const double mn = (a.lo_ <= 0.0 && a.hi_ >= 0.0) ? 0.0 : std::min(l, h);
    if (mx == 0.0) return {};
    const double lo2 = mn * mn;
    return from_bounds(lo2 == 0.0 ? 0.0 : std::max(0.0, next_down(lo2)), next_up(mx * mx));
  }
  /// sqrt over the non-negative part of a; whole() if a is entirely negative.
  friend Interval sqrt(Interval a) noexcept {
    if (a.hi_ < 0.0) return whole();
    const double l = a.lo_ <= 0.0 ? 0.0 : std::max(0.0, next_down(std::sqrt(a.lo_)));
    const double h = a.hi_ == 0.0 ? 0.0 : next_up(std::sqrt(a.hi_));
    return from_bounds(l, h);
  }
  friend Interval abs(Interval a) noexcept {
    if (a.lo_ >= 0.0) return a;
    if (a.hi_ <= 0.0) return -a;
    return from_bounds(0.0, std::max(-a.lo_, a.hi_));
  }
  /// The smallest interval holding both.
  friend Interval hull(Interval a, Interval b) noexcept {
    return from_bounds(std::min(a.lo_, b.lo_), std::max(a.hi_, b.hi_));
  }

 private:
  static constexpr Interval from_bounds(double lo, double hi) noexcept {
    Interval r;
    r.lo_ = lo;
    r.hi_ = hi;
    return r;
  }
  // The next double above the finite, nonzero x.
  static double step_out(double x) noexcept {
    const auto bits = std::bit_cast<std::uint64_t>(x);
    return std::bit_cast<double>(x > 0.0 ? bits + 1 : bits - 1);
  }
  // a + b rounded toward -inf / +inf, via the exact error of the rounded sum.
  static double add_down(double a, double b) noexcept {
    const double s = a + b;
    if (!std::isfinite(s)) {
      if (std::isnan(s)) return -std::numeric_limits<double>::infinity();
      return (s > 0.0 && std::isfinite(a) && std::isfinite(b)) ? std::numeric_limits<double>::max() : s;
    }
    const double bv = s - a, av = s - bv;
    const double err = (a - av) + (b - bv);
    return err < 0.0 ? next_down(s) : s;
  }
  static double add_up(double a, double b) noexcept { return -add_down(-a, -b); }

  double lo_ = 0.0, hi_ = 0.0;
};

}  // namespace gq
