// Interval arithmetic over MPFR at a chosen precision, with directed rounding: the high-precision
// retry of the certified surface solvers (<gq/kernel/surface.hpp>) when double intervals are too
// wide to prove an answer.
//
// A BigInterval [lo, hi] holds two MPFR numbers. Every operation rounds its lower bound toward -inf
// and its upper bound toward +inf (MPFR's correctly rounded operations with MPFR_RNDD / MPFR_RNDU),
// so a chain of operations encloses the exact value, as gq::Interval does in doubles. The transcendental
// functions (sqrt, exp, log, sin, cos, tan) are MPFR's, correctly rounded in the stated direction: no
// assumption about a C library is needed here. The precision of new results is the calling thread's
// working precision, set with BigInterval::Precision (default 128 bits); doubles convert exactly at
// any precision of 53 bits or more. NaN operands and undefined operations (a division by an interval
// holding 0, sqrt or log of a negative interval) give the whole line, so nothing can be proven from
// them.
#pragma once

#include <mpfr.h>

#include <gq/kernel/interval.hpp>

namespace gq {

class BigInterval {
 public:
  /// The working precision (bits) of new results on this thread while an object lives (RAII).
  class Precision {
   public:
    explicit Precision(int bits) noexcept;
    ~Precision();
    Precision(const Precision&) = delete;
    Precision& operator=(const Precision&) = delete;

   private:
    int saved_;
  };
  /// The calling thread's working precision.
  static int precision() noexcept;

  /// [0, 0].
  BigInterval();
  /// The point [x, x] (exact); NaN gives the whole line.
  BigInterval(double x);  // NOLINT: implicit on purpose, like gq::Interval
  /// [lo, hi] (exact). Pre: lo <= hi, otherwise the whole line.
  BigInterval(double lo, double hi);
  /// The enclosure of a double interval (exact).
  explicit BigInterval(const Interval& x);
  BigInterval(const BigInterval& o);
  BigInterval(BigInterval&& o) noexcept;
  BigInterval& operator=(const BigInterval& o);
  BigInterval& operator=(BigInterval&& o) noexcept;
  ~BigInterval();

  static BigInterval whole();
  /// pi and e enclosed at the working precision.
  static BigInterval pi();
  static BigInterval e();

  /// The double interval holding this one (bounds rounded outward).
  Interval to_interval() const noexcept;
  /// The bounds rounded down / up to doubles.
  double lo_down() const noexcept;
  double hi_up() const noexcept;
  /// A point inside the interval near its middle (for Newton steps); the interval itself if a bound is infinite.
  BigInterval middle() const;
  /// The two halves (they share the middle point). Pre: finite bounds.
  void split(BigInterval& left, BigInterval& right) const;

  bool is_whole() const noexcept;
  bool contains_zero() const noexcept;
  /// Every point of *this lies strictly inside o.
  bool strictly_inside(const BigInterval& o) const noexcept;
  bool overlaps(const BigInterval& o) const noexcept;
  /// The common part of two overlapping intervals. Pre: overlaps(o).
  BigInterval meet(const BigInterval& o) const;
  /// hi - lo, rounded up to a double.
  double width_up() const noexcept;
  /// min |x| over the interval, rounded down to a double.
  double magnitude_low() const noexcept;
  /// The largest distance from the double x to a point of the interval, rounded up. Pre: x finite.
  double max_distance(double x) const noexcept;
  UncertainSign sign() const noexcept;

  friend BigInterval operator+(const BigInterval& a, const BigInterval& b);
  friend BigInterval operator-(const BigInterval& a, const BigInterval& b);
  friend BigInterval operator-(const BigInterval& a);
  friend BigInterval operator*(const BigInterval& a, const BigInterval& b);
  friend BigInterval operator/(const BigInterval& a, const BigInterval& b);
  BigInterval& operator+=(const BigInterval& b) { return *this = *this + b; }
  BigInterval& operator-=(const BigInterval& b) { return *this = *this - b; }
  BigInterval& operator*=(const BigInterval& b) { return *this = *this * b; }
  BigInterval& operator/=(const BigInterval& b) { return *this = *this / b; }

  friend BigInterval square(const BigInterval& a);
  friend BigInterval sqrt(const BigInterval& a);
  friend BigInterval exp(const BigInterval& a);
  friend BigInterval log(const BigInterval& a);
  friend BigInterval sin(const BigInterval& a);
  friend BigInterval cos(const BigInterval& a);
  friend BigInterval tan(const BigInterval& a);
  friend BigInterval abs(const BigInterval& a);
  friend BigInterval floor(const BigInterval& a);
  friend BigInterval ceil(const BigInterval& a);
  friend BigInterval min(const BigInterval& a, const BigInterval& b);
  friend BigInterval max(const BigInterval& a, const BigInterval& b);
  friend BigInterval hull(const BigInterval& a, const BigInterval& b);
  /// a^n for an integer n (repeated squaring; exact signs).
  friend BigInterval ipow(const BigInterval& a, int n);

  /// The bounds, for reading (MPFR numbers of this interval's precision).
  mpfr_srcptr lo() const noexcept { return lo_; }
  mpfr_srcptr hi() const noexcept { return hi_; }

 private:
  struct Uninit {};
  explicit BigInterval(Uninit);
  void set_whole() noexcept;
  mpfr_t lo_, hi_;
};

}  // namespace gq
