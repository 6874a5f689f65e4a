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
#if defined(__x86_64__) && defined(__SSE2_MATH__)
#include <xmmintrin.h>
#endif
#include <cmath>
#include <limits>

#include <array>

#include <gq/kernel/interval.hpp>
#include <gq/kernel/patch.hpp>
#include <gq/kernel/surface.hpp>

#include "interval_functions.hpp"

namespace gq::detail {

// The rounding mode of double arithmetic. On x86-64 that arithmetic is SSE's, whose mode is MXCSR's
// rounding field: it is read and written directly (a few cycles, where fegetround and fesetround
// also handle the x87 unit's mode, which no double operation here uses; the C library's functions
// run between a RoundNearest's construction and destruction, in rounding to nearest on both).
// Elsewhere, <cfenv>.
#if defined(__x86_64__) && defined(__SSE2_MATH__)
inline unsigned read_mode() noexcept { return _mm_getcsr(); }
inline void write_mode(unsigned m) noexcept {
  _mm_setcsr(m);
  asm volatile("" ::: "memory");  // no load is moved across the switch
}
inline unsigned upward_mode(unsigned m) noexcept { return (m & ~0x6000u) | 0x4000u; }   // RC = 10b
inline unsigned nearest_mode(unsigned m) noexcept { return m & ~0x6000u; }              // RC = 00b
#else
inline unsigned read_mode() noexcept { return static_cast<unsigned>(std::fegetround()); }
inline void write_mode(unsigned m) noexcept {
  std::fesetround(static_cast<int>(m));
  asm volatile("" ::: "memory");
}
inline unsigned upward_mode(unsigned) noexcept { return FE_UPWARD; }
inline unsigned nearest_mode(unsigned) noexcept { return FE_TONEAREST; }
#endif

// Values computed before a switch of the rounding mode and used after it: passing each through an
// empty asm statement that "changes" it makes every operation on it come after the switch (the
// compiler may otherwise move arithmetic on values in registers across it).
template <class T>
inline void after_switch_one(T& x) noexcept {
  asm volatile("" : "+m"(x));
}
template <class... T>
inline void after_switch(T&... x) noexcept {
  (after_switch_one(x), ...);
}

// The rounding mode is upward while an object lives (the previous mode is restored).
class RoundUpward {
 public:
  RoundUpward() noexcept : saved_(read_mode()) { write_mode(upward_mode(saved_)); }
  ~RoundUpward() { write_mode(saved_); }
  RoundUpward(const RoundUpward&) = delete;
  RoundUpward& operator=(const RoundUpward&) = delete;

 private:
  unsigned saved_;
};

// Rounding to nearest while an object lives (inside a RoundUpward: for the C library's functions).
class RoundNearest {
 public:
  RoundNearest() noexcept : saved_(read_mode()) { write_mode(nearest_mode(saved_)); }
  ~RoundNearest() { write_mode(saved_); }
  RoundNearest(const RoundNearest&) = delete;
  RoundNearest& operator=(const RoundNearest&) = delete;

 private:
  unsigned saved_;
};

// Neither bound is ever -inf as stored (n = -lo and hi are each rounded up, so an overflow makes
// them +inf or -DBL_MAX, never -inf; the constructors take care of their arguments). So a sum of
// bounds is never inf - inf, and + and - need no NaN check; products with an infinite bound take
// the checked path by the operands' signs.
class Up {
 public:
  constexpr Up() noexcept = default;
  Up(double x) noexcept : n_(-x), h_(x) {  // NOLINT: implicit, a double is exact
    if (!(std::fabs(x) <= std::numeric_limits<double>::max())) *this = whole();
  }
  Up(double lo, double hi) noexcept : n_(-lo), h_(hi) {
    if (!(lo <= hi && lo < std::numeric_limits<double>::infinity() && hi > -std::numeric_limits<double>::infinity()))
      *this = whole();
  }
  explicit Up(const Interval& x) noexcept
      : n_(x.lo() == std::numeric_limits<double>::infinity() ? -std::numeric_limits<double>::max() : -x.lo()),
        h_(x.hi() == -std::numeric_limits<double>::infinity() ? -std::numeric_limits<double>::max() : x.hi()) {}

  static Up whole() noexcept { return bounds(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()); }

  double lo() const noexcept { return -n_; }
  double hi() const noexcept { return h_; }
  // The same interval as a gq::Interval (exact).
  Interval interval() const noexcept { return Interval(-n_, h_); }
  UncertainSign sign() const noexcept { return interval().sign(); }

  [[gnu::always_inline]] friend Up operator+(const Up& a, const Up& b) noexcept {
    return bounds(a.n_ + b.n_, a.h_ + b.h_);
  }
  friend Up operator-(const Up& a) noexcept { return bounds(a.h_, a.n_); }
  [[gnu::always_inline]] friend Up operator-(const Up& a, const Up& b) noexcept {
    return bounds(a.n_ + b.h_, a.h_ + b.n_);
  }
  // Products: with finite bounds, the largest of the four candidates for each bound, each one
  // multiplication rounded up (for -lo the candidates are (-x) y: negation is exact); no branch on
  // the operands' signs, whose cases are as likely as not in a solve. Infinite bounds (0 * inf)
  // take the sign cases below.
  [[gnu::always_inline]] friend Up operator*(const Up& a, const Up& b) noexcept {
    const double al = -a.n_, bl = -b.n_;
    // (Both widths finite: no bound is infinite. An infinite bound, or a NaN from [+inf, +inf],
    // fails the comparison.)
    if ((a.n_ + a.h_) + (b.n_ + b.h_) <= std::numeric_limits<double>::max()) [[likely]] {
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
  // a x for a finite double x: two multiplications (the bounds swap when x < 0); no NaN, as x = 0
  // is taken first.
  [[gnu::always_inline]] friend Up scaled(const Up& a, double x) noexcept {
    if (x == 0.0) return Up();
    const double m = std::fabs(x), n = x >= 0.0 ? a.n_ : a.h_, h = x >= 0.0 ? a.h_ : a.n_;
    return bounds(m * n, m * h);
  }
  // a [-r, r] for a finite r >= 0: [-|a| r, |a| r], |a| the largest magnitude in a.
  [[gnu::always_inline]] friend Up times_symmetric(const Up& a, double r) noexcept {
    if (r == 0.0) return Up();
    const double m = hi_of(std::fabs(a.n_), std::fabs(a.h_)) * r;
    return bounds(m, m);
  }
  // [x - e, x + e] for finite x and e >= 0 (no checks).
  [[gnu::always_inline]] static Up around(double x, double e) noexcept { return bounds(e - x, x + e); }
  Up& operator+=(const Up& b) noexcept { return *this = *this + b; }
  Up& operator-=(const Up& b) noexcept { return *this = *this - b; }
  Up& operator*=(const Up& b) noexcept { return *this = *this * b; }
  Up& operator/=(const Up& b) noexcept { return *this = *this / b; }

  [[gnu::always_inline]] friend Up square(const Up& a) noexcept {
    if (a.n_ >= 0.0 && a.h_ >= 0.0) {  // holds 0
      const double m = hi_of(a.n_, a.h_);
      return bounds(-0.0, m * m);
    }
    // 0 < lo: [lo^2, hi^2], with -lo^2 = (-n) n rounded up; hi < 0: [hi^2, lo^2], -hi^2 = (-h) h.
    if (a.n_ < 0.0) return bounds((-a.n_) * a.n_, a.h_ * a.h_);
    return bounds((-a.h_) * a.h_, a.n_ * a.n_);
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
    return bounds(-0.0, hi_of(a.n_, a.h_));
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
  // The gradient over one box and the value over another in one call (the fast path's pair).
  virtual void up_gradient_and_value(const IBox3<Up>& gb, const IBox3<Up>& vb, std::array<Up, 3>& gradient,
                                     Up& value) const {
    gradient = up_gradient(gb);
    value = up_value(vb);
  }

 protected:
  ~UpwardSurface() = default;
};

// The same for patches (the built-in ones).
class UpwardPatch {
 public:
  virtual PatchJet<Up> up_jet(const Up& u, const Up& v) const = 0;

 protected:
  ~UpwardPatch() = default;
};

// A surface's or a patch's upward-rounding evaluation, or null (the virtual upward(), private to
// the public classes): one virtual call where a dynamic_cast across the hierarchy costs tens of ns.
struct Upward {
  static const UpwardSurface* of(const ImplicitSurface& s) noexcept { return s.upward(); }
  static const UpwardPatch* of(const ParametricPatch& p) noexcept { return p.upward(); }
};

}  // namespace gq::detail
