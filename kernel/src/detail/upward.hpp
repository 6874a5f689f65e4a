// Interval arithmetic with the FPU rounding upward, for the certified solvers' fast path: the
// rounding mode is switched once per solve (RoundUpward), and then every bound costs one operation.
//
// An Up holds -lo and hi; with rounding toward +inf, a + b rounds hi up, and -lo_a + -lo_b rounds
// -lo up, that is lo down, so both bounds of every operation are rounded outward by the hardware.
// Products and quotients pick each bound's operands by the operands' signs (one operation each,
// rounded up). sqrt's lower bound steps one ulp down from the upward sqrt. The elementary functions
// (sin, cos, exp, log, tan) switch back to rounding to nearest for the C library (whose accuracy is
// documented there) and use gq::Interval's versions.
//
// Only code between a RoundUpward's construction and destruction may compute with Up, and that code
// must be compiled with -frounding-math (the kernel is: kernel/CMakeLists.txt), so that the compiler
// neither folds nor moves floating-point operations across the mode switch.
#pragma once

#include <cfenv>
#include <cmath>
#include <limits>

#include <array>

#include <gq/kernel/interval.hpp>
#include <gq/kernel/surface.hpp>

#include "interval_functions.hpp"

namespace gq::detail {

// The rounding mode is upward while an object lives (the previous mode is restored).
class RoundUpward {
 public:
  RoundUpward() noexcept : saved_(std::fegetround()) { std::fesetround(FE_UPWARD); }
  ~RoundUpward() { std::fesetround(saved_); }
  RoundUpward(const RoundUpward&) = delete;
  RoundUpward& operator=(const RoundUpward&) = delete;

 private:
  int saved_;
};

// Rounding to nearest while an object lives (inside a RoundUpward: for the C library's functions).
class RoundNearest {
 public:
  RoundNearest() noexcept { std::fesetround(FE_TONEAREST); }
  ~RoundNearest() { std::fesetround(FE_UPWARD); }
  RoundNearest(const RoundNearest&) = delete;
  RoundNearest& operator=(const RoundNearest&) = delete;
};

class Up {
 public:
  constexpr Up() noexcept = default;
  Up(double x) noexcept : n_(-x), h_(x) {  // NOLINT: implicit, a double is exact
    if (x != x) *this = whole();
  }
  Up(double lo, double hi) noexcept : n_(-lo), h_(hi) {
    if (!(lo <= hi)) *this = whole();
  }
  explicit Up(const Interval& x) noexcept : n_(-x.lo()), h_(x.hi()) {}

  static Up whole() noexcept { return bounds(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()); }

  double lo() const noexcept { return -n_; }
  double hi() const noexcept { return h_; }
  // The same interval as a gq::Interval (exact).
  Interval interval() const noexcept { return Interval(-n_, h_); }
  UncertainSign sign() const noexcept { return interval().sign(); }

  [[gnu::always_inline]] friend Up operator+(const Up& a, const Up& b) noexcept {
    return checked(a.n_ + b.n_, a.h_ + b.h_);
  }
  friend Up operator-(const Up& a) noexcept { return bounds(a.h_, a.n_); }
  [[gnu::always_inline]] friend Up operator-(const Up& a, const Up& b) noexcept {
    return checked(a.n_ + b.h_, a.h_ + b.n_);
  }
  // Products: with finite bounds, the largest of the four candidates for each bound, each one
  // multiplication rounded up (for -lo the candidates are (-x) y: negation is exact); no branch on
  // the operands' signs, whose cases are as likely as not in a solve. Infinite bounds (0 * inf)
  // take the sign cases below.
  [[gnu::always_inline]] friend Up operator*(const Up& a, const Up& b) noexcept {
    const double al = -a.n_, bl = -b.n_;
    if (std::fabs(a.n_) + std::fabs(a.h_) + std::fabs(b.n_) + std::fabs(b.h_) <= std::numeric_limits<double>::max())
        [[likely]] {
      const double h = hi_of(hi_of(al * bl, al * b.h_), hi_of(a.h_ * bl, a.h_ * b.h_));
      const double n = hi_of(hi_of(a.n_ * bl, a.n_ * b.h_), hi_of((-a.h_) * bl, (-a.h_) * b.h_));
      return bounds(n, h);
    }
    return product_by_signs(a, b);
  }
  // The same by the signs of the operands, each bound one operation (for infinite bounds).
  static Up product_by_signs(const Up& a, const Up& b) noexcept {
    if ((a.n_ == 0.0 && a.h_ == 0.0) || (b.n_ == 0.0 && b.h_ == 0.0)) return Up(0.0);
    double n, h;
    if (a.n_ <= 0.0) {         // 0 <= a.lo
      if (b.n_ <= 0.0) {       // 0 <= b.lo: [al bl, ah bh]
        n = a.n_ * (-b.n_);
        h = a.h_ * b.h_;
      } else if (b.h_ <= 0.0) {  // b.hi <= 0: [ah bl, al bh]
        n = a.h_ * b.n_;
        h = (-a.n_) * b.h_;
      } else {                 // b holds 0: [ah bl, ah bh]
        n = a.h_ * b.n_;
        h = a.h_ * b.h_;
      }
    } else if (a.h_ <= 0.0) {  // a.hi <= 0
      if (b.n_ <= 0.0) {       // [al bh, ah bl]
        n = a.n_ * b.h_;
        h = a.h_ * (-b.n_);
      } else if (b.h_ <= 0.0) {  // [ah bh, al bl]
        n = (-a.h_) * b.h_;
        h = a.n_ * b.n_;
      } else {                 // [al bh, al bl]
        n = a.n_ * b.h_;
        h = a.n_ * b.n_;
      }
    } else {                   // a holds 0
      if (b.n_ <= 0.0) {       // [al bh, ah bh]
        n = a.n_ * b.h_;
        h = a.h_ * b.h_;
      } else if (b.h_ <= 0.0) {  // [ah bl, al bl]
        n = a.h_ * b.n_;
        h = a.n_ * b.n_;
      } else {                 // both hold 0
        n = larger(a.n_ * b.h_, a.h_ * b.n_);
        h = larger(a.n_ * b.n_, a.h_ * b.h_);
      }
    }
    return checked(n, h);
  }
  friend Up operator/(const Up& a, const Up& b) noexcept {
    if (b.n_ >= 0.0 && b.h_ >= 0.0) return whole();  // b holds 0
    if (a.n_ == 0.0 && a.h_ == 0.0) return Up(0.0);
    double n, h;
    if (b.n_ < 0.0) {          // 0 < b.lo
      if (a.n_ <= 0.0) {       // 0 <= a.lo: [al / bh, ah / bl]
        n = a.n_ / b.h_;
        h = a.h_ / (-b.n_);
      } else if (a.h_ <= 0.0) {  // [al / bl, ah / bh]
        n = a.n_ / (-b.n_);
        h = a.h_ / b.h_;
      } else {                 // [al / bl, ah / bl]
        n = a.n_ / (-b.n_);
        h = a.h_ / (-b.n_);
      }
    } else {                   // b.hi < 0
      if (a.n_ <= 0.0) {       // [ah / bh, al / bl]
        n = a.h_ / (-b.h_);
        h = a.n_ / b.n_;
      } else if (a.h_ <= 0.0) {  // [ah / bl, al / bh]
        n = a.h_ / b.n_;
        h = a.n_ / (-b.h_);
      } else {                 // [ah / bh, al / bh]
        n = a.h_ / (-b.h_);
        h = a.n_ / (-b.h_);
      }
    }
    return checked(n, h);
  }
  Up& operator+=(const Up& b) noexcept { return *this = *this + b; }
  Up& operator-=(const Up& b) noexcept { return *this = *this - b; }
  Up& operator*=(const Up& b) noexcept { return *this = *this * b; }
  Up& operator/=(const Up& b) noexcept { return *this = *this / b; }

  [[gnu::always_inline]] friend Up square(const Up& a) noexcept {
    if (a.n_ >= 0.0 && a.h_ >= 0.0) {  // holds 0
      const double m = hi_of(a.n_, a.h_);
      return checked(-0.0, m * m);
    }
    // 0 < lo: [lo^2, hi^2], with -lo^2 = (-n) n rounded up; hi < 0: [hi^2, lo^2], -hi^2 = (-h) h.
    if (a.n_ < 0.0) return checked((-a.n_) * a.n_, a.h_ * a.h_);
    return checked((-a.h_) * a.h_, a.n_ * a.n_);
  }
  friend Up sqrt(const Up& a) noexcept {
    if (a.h_ < 0.0) return whole();
    const double h = std::sqrt(a.h_);
    const double l = a.n_ >= 0.0 ? 0.0 : hi_of(0.0, next_down(std::sqrt(-a.n_)));
    return checked(-l, h);
  }
  friend Up abs(const Up& a) noexcept {
    if (a.n_ <= 0.0) return a;    // lo >= 0
    if (a.h_ <= 0.0) return -a;   // hi <= 0
    return checked(-0.0, hi_of(a.n_, a.h_));
  }
  friend Up hull(const Up& a, const Up& b) noexcept { return bounds(hi_of(a.n_, b.n_), hi_of(a.h_, b.h_)); }
  friend Up min(const Up& a, const Up& b) noexcept { return bounds(hi_of(a.n_, b.n_), lo_of(a.h_, b.h_)); }
  friend Up max(const Up& a, const Up& b) noexcept { return bounds(lo_of(a.n_, b.n_), hi_of(a.h_, b.h_)); }

 private:
  static Up bounds(double n, double h) noexcept {
    Up r;
    r.n_ = n;
    r.h_ = h;
    return r;
  }
  // NaN bounds (inf - inf, 0 * inf) give the whole line.
  static Up checked(double n, double h) noexcept {
    if (n != n || h != h) return whole();
    return bounds(n, h);
  }
  // The larger of two; NaN if either is (checked() then gives the whole line).
  static double larger(double a, double b) noexcept {
    if (a != a || b != b) return std::numeric_limits<double>::quiet_NaN();
    return a > b ? a : b;
  }
  // Bounds are never NaN: plain comparisons (no calls to fmax and fmin).
  static double hi_of(double a, double b) noexcept { return a > b ? a : b; }
  static double lo_of(double a, double b) noexcept { return a < b ? a : b; }
  double n_ = 0.0, h_ = 0.0;
};

// f, a function over gq::Interval (which assumes rounding to nearest), applied to a with rounding
// to nearest for the while: the elementary functions.
template <class F>
Up in_nearest(F f, const Up& a) {
  const RoundNearest nearest;
  return Up(f(a.interval()));
}
inline Up up_sin(const Up& a) { return in_nearest(isin, a); }
inline Up up_cos(const Up& a) { return in_nearest(icos, a); }
inline Up up_exp(const Up& a) { return in_nearest(iexp, a); }
inline Up up_log(const Up& a) { return in_nearest(ilog, a); }

inline Up sq(const Up& x) noexcept { return square(x); }
inline Interval outward(const Up& x) noexcept { return x.interval(); }
inline double width_of(const Up& x) noexcept { return x.hi() - x.lo(); }  // (rounded up: the mode is)
inline Up middle_of(const Up& x) noexcept {
  const double m = x.lo() / 2 + x.hi() / 2;
  return Up(m >= x.lo() && m <= x.hi() ? m : x.lo());
}
inline bool zero_in(const Up& x) noexcept { return x.lo() <= 0.0 && x.hi() >= 0.0; }
inline bool inside(const Up& inner, const Up& outer) noexcept {
  return outer.lo() < inner.lo() && inner.hi() < outer.hi();
}

// A surface that can also be evaluated with Up (the built-in ones and expressions): the fast path
// of surface_circumcenter uses it when available.
class UpwardSurface {
 public:
  virtual Up up_value(const IBox3<Up>& b) const = 0;
  virtual std::array<Up, 3> up_gradient(const IBox3<Up>& b) const = 0;

 protected:
  ~UpwardSurface() = default;
};

}  // namespace gq::detail
