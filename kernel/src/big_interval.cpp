// MPFR intervals with directed rounding (<gq/kernel/big_interval.hpp>).
#include <gq/kernel/big_interval.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include "detail/interval_functions.hpp"

namespace gq {

namespace {

thread_local int working_precision = 128;

// r = min / max of four products of bounds, each rounded in the direction that keeps the enclosure.
using Op2 = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_srcptr, mpfr_rnd_t);

bool any_nan(const BigInterval& a) { return mpfr_nan_p(a.lo()) != 0 || mpfr_nan_p(a.hi()) != 0; }

}  // namespace

BigInterval::Precision::Precision(int bits) noexcept : saved_(working_precision) {
  working_precision = std::clamp(bits, 53, 1 << 16);
}
BigInterval::Precision::~Precision() { working_precision = saved_; }
int BigInterval::precision() noexcept { return working_precision; }

BigInterval::BigInterval(Uninit) {
  mpfr_init2(lo_, working_precision);
  mpfr_init2(hi_, working_precision);
}

BigInterval::BigInterval() : BigInterval(Uninit{}) {
  mpfr_set_zero(lo_, 1);
  mpfr_set_zero(hi_, 1);
}

BigInterval::BigInterval(double x) : BigInterval(Uninit{}) {
  if (std::isnan(x)) {
    set_whole();
    return;
  }
  mpfr_set_d(lo_, x, MPFR_RNDD);
  mpfr_set_d(hi_, x, MPFR_RNDU);
}

BigInterval::BigInterval(double lo, double hi) : BigInterval(Uninit{}) {
  if (!(lo <= hi)) {
    set_whole();
    return;
  }
  mpfr_set_d(lo_, lo, MPFR_RNDD);
  mpfr_set_d(hi_, hi, MPFR_RNDU);
}

BigInterval::BigInterval(const Interval& x) : BigInterval(x.lo(), x.hi()) {}

BigInterval::BigInterval(const BigInterval& o) {
  mpfr_init2(lo_, mpfr_get_prec(o.lo_));
  mpfr_init2(hi_, mpfr_get_prec(o.hi_));
  mpfr_set(lo_, o.lo_, MPFR_RNDD);
  mpfr_set(hi_, o.hi_, MPFR_RNDU);
}

BigInterval::BigInterval(BigInterval&& o) noexcept : BigInterval(o) {}

BigInterval& BigInterval::operator=(const BigInterval& o) {
  if (this != &o) {
    mpfr_set_prec(lo_, mpfr_get_prec(o.lo_));
    mpfr_set_prec(hi_, mpfr_get_prec(o.hi_));
    mpfr_set(lo_, o.lo_, MPFR_RNDD);
    mpfr_set(hi_, o.hi_, MPFR_RNDU);
  }
  return *this;
}

BigInterval& BigInterval::operator=(BigInterval&& o) noexcept {
  if (this != &o) {
    mpfr_swap(lo_, o.lo_);
    mpfr_swap(hi_, o.hi_);
  }
  return *this;
}

BigInterval::~BigInterval() {
  mpfr_clear(lo_);
  mpfr_clear(hi_);
}

void BigInterval::set_whole() noexcept {
  mpfr_set_inf(lo_, -1);
  mpfr_set_inf(hi_, 1);
}

BigInterval BigInterval::whole() {
  BigInterval r{Uninit{}};
  r.set_whole();
  return r;
}

BigInterval BigInterval::pi() {
  BigInterval r{Uninit{}};
  mpfr_const_pi(r.lo_, MPFR_RNDD);
  mpfr_const_pi(r.hi_, MPFR_RNDU);
  return r;
}

BigInterval BigInterval::e() {
  BigInterval r{Uninit{}};
  mpfr_t one;
  mpfr_init2(one, 53);
  mpfr_set_ui(one, 1, MPFR_RNDN);
  mpfr_exp(r.lo_, one, MPFR_RNDD);
  mpfr_exp(r.hi_, one, MPFR_RNDU);
  mpfr_clear(one);
  return r;
}

double BigInterval::lo_down() const noexcept {
  return mpfr_nan_p(lo_) != 0 ? -std::numeric_limits<double>::infinity() : mpfr_get_d(lo_, MPFR_RNDD);
}
double BigInterval::hi_up() const noexcept {
  return mpfr_nan_p(hi_) != 0 ? std::numeric_limits<double>::infinity() : mpfr_get_d(hi_, MPFR_RNDU);
}
Interval BigInterval::to_interval() const noexcept { return Interval(lo_down(), hi_up()); }

BigInterval BigInterval::middle() const {
  BigInterval r{Uninit{}};
  if (mpfr_number_p(lo_) == 0 || mpfr_number_p(hi_) == 0) return *this;
  mpfr_add(r.lo_, lo_, hi_, MPFR_RNDN);
  mpfr_div_2ui(r.lo_, r.lo_, 1, MPFR_RNDN);
  // Rounding may leave the interval only if it has no point between its bounds at this precision.
  if (mpfr_less_p(r.lo_, lo_) != 0) mpfr_set(r.lo_, lo_, MPFR_RNDN);
  if (mpfr_greater_p(r.lo_, hi_) != 0) mpfr_set(r.lo_, hi_, MPFR_RNDN);
  mpfr_set(r.hi_, r.lo_, MPFR_RNDN);
  return r;
}

void BigInterval::split(BigInterval& left, BigInterval& right) const {
  const BigInterval m = middle();
  left = *this;
  right = *this;
  mpfr_set(left.hi_, m.hi_, MPFR_RNDU);
  mpfr_set(right.lo_, m.lo_, MPFR_RNDD);
}

bool BigInterval::is_whole() const noexcept {
  return (mpfr_inf_p(lo_) != 0 && mpfr_inf_p(hi_) != 0) || any_nan(*this);
}
bool BigInterval::contains_zero() const noexcept {
  return any_nan(*this) || (mpfr_sgn(lo_) <= 0 && mpfr_sgn(hi_) >= 0);
}
bool BigInterval::strictly_inside(const BigInterval& o) const noexcept {
  return !any_nan(*this) && !any_nan(o) && mpfr_less_p(o.lo_, lo_) != 0 && mpfr_less_p(hi_, o.hi_) != 0;
}
bool BigInterval::overlaps(const BigInterval& o) const noexcept {
  return !any_nan(*this) && !any_nan(o) && mpfr_lessequal_p(lo_, o.hi_) != 0 && mpfr_lessequal_p(o.lo_, hi_) != 0;
}
BigInterval BigInterval::meet(const BigInterval& o) const {
  BigInterval r = *this;
  if (mpfr_less_p(r.lo_, o.lo_) != 0) {
    mpfr_set_prec(r.lo_, mpfr_get_prec(o.lo_));
    mpfr_set(r.lo_, o.lo_, MPFR_RNDD);
  }
  if (mpfr_greater_p(r.hi_, o.hi_) != 0) {
    mpfr_set_prec(r.hi_, mpfr_get_prec(o.hi_));
    mpfr_set(r.hi_, o.hi_, MPFR_RNDU);
  }
  return r;
}
double BigInterval::width_up() const noexcept {
  if (any_nan(*this)) return std::numeric_limits<double>::infinity();
  mpfr_t w;
  mpfr_init2(w, 64);
  mpfr_sub(w, hi_, lo_, MPFR_RNDU);
  const double d = mpfr_get_d(w, MPFR_RNDU);
  mpfr_clear(w);
  return d;
}
double BigInterval::magnitude_low() const noexcept {
  if (contains_zero()) return 0.0;
  return mpfr_sgn(lo_) > 0 ? mpfr_get_d(lo_, MPFR_RNDD) : -mpfr_get_d(hi_, MPFR_RNDU);
}
double BigInterval::max_distance(double x) const noexcept {
  if (any_nan(*this)) return std::numeric_limits<double>::infinity();
  mpfr_t a, b;
  mpfr_init2(a, 64);
  mpfr_init2(b, 64);
  mpfr_d_sub(a, x, lo_, MPFR_RNDU);
  mpfr_sub_d(b, hi_, x, MPFR_RNDU);
  mpfr_max(a, a, b, MPFR_RNDU);
  const double d = mpfr_get_d(a, MPFR_RNDU);
  mpfr_clear(a);
  mpfr_clear(b);
  return d;
}
UncertainSign BigInterval::sign() const noexcept {
  if (any_nan(*this)) return UncertainSign::uncertain;
  if (mpfr_sgn(lo_) > 0) return UncertainSign::positive;
  if (mpfr_sgn(hi_) < 0) return UncertainSign::negative;
  if (mpfr_zero_p(lo_) != 0 && mpfr_zero_p(hi_) != 0) return UncertainSign::zero;
  return UncertainSign::uncertain;
}

BigInterval operator+(const BigInterval& a, const BigInterval& b) {
  BigInterval r{BigInterval::Uninit{}};
  mpfr_add(r.lo_, a.lo_, b.lo_, MPFR_RNDD);
  mpfr_add(r.hi_, a.hi_, b.hi_, MPFR_RNDU);
  if (any_nan(r)) r.set_whole();  // inf - inf
  return r;
}

BigInterval operator-(const BigInterval& a, const BigInterval& b) {
  BigInterval r{BigInterval::Uninit{}};
  mpfr_sub(r.lo_, a.lo_, b.hi_, MPFR_RNDD);
  mpfr_sub(r.hi_, a.hi_, b.lo_, MPFR_RNDU);
  if (any_nan(r)) r.set_whole();
  return r;
}

BigInterval operator-(const BigInterval& a) {
  BigInterval r{BigInterval::Uninit{}};
  mpfr_neg(r.lo_, a.hi_, MPFR_RNDD);
  mpfr_neg(r.hi_, a.lo_, MPFR_RNDU);
  return r;
}

namespace {

// r's bounds: the smallest of op(x_i, y_j) rounded down and the largest rounded up.
void corners(BigInterval& r, mpfr_ptr lo, mpfr_ptr hi, const BigInterval& a, const BigInterval& b, Op2 op) {
  mpfr_t t;
  mpfr_init2(t, mpfr_get_prec(lo));
  mpfr_srcptr xs[2] = {a.lo(), a.hi()}, ys[2] = {b.lo(), b.hi()};
  bool first = true;
  bool nan = false;
  for (mpfr_srcptr x : xs)
    for (mpfr_srcptr y : ys) {
      op(t, x, y, MPFR_RNDD);
      nan = nan || mpfr_nan_p(t) != 0;
      if (first || mpfr_less_p(t, lo) != 0) mpfr_set(lo, t, MPFR_RNDD);
      op(t, x, y, MPFR_RNDU);
      nan = nan || mpfr_nan_p(t) != 0;
      if (first || mpfr_greater_p(t, hi) != 0) mpfr_set(hi, t, MPFR_RNDU);
      first = false;
    }
  mpfr_clear(t);
  if (nan) {
    mpfr_set_inf(lo, -1);
    mpfr_set_inf(hi, 1);
  }
  (void)r;
}

bool is_zero_point(const BigInterval& a) { return mpfr_zero_p(a.lo()) != 0 && mpfr_zero_p(a.hi()) != 0; }

}  // namespace

BigInterval operator*(const BigInterval& a, const BigInterval& b) {
  BigInterval r{BigInterval::Uninit{}};
  if (is_zero_point(a) || is_zero_point(b)) {
    mpfr_set_zero(r.lo_, 1);
    mpfr_set_zero(r.hi_, 1);
    return r;
  }
  if (any_nan(a) || any_nan(b)) return BigInterval::whole();
  corners(r, r.lo_, r.hi_, a, b, &mpfr_mul);
  return r;
}

BigInterval operator/(const BigInterval& a, const BigInterval& b) {
  if (b.contains_zero() || any_nan(a)) return BigInterval::whole();
  BigInterval r{BigInterval::Uninit{}};
  if (is_zero_point(a)) {
    mpfr_set_zero(r.lo_, 1);
    mpfr_set_zero(r.hi_, 1);
    return r;
  }
  corners(r, r.lo_, r.hi_, a, b, &mpfr_div);
  return r;
}

BigInterval square(const BigInterval& a) {
  if (any_nan(a)) return BigInterval::whole();
  BigInterval r{BigInterval::Uninit{}};
  if (a.contains_zero()) {
    mpfr_set_zero(r.lo_, 1);
    mpfr_t t;
    mpfr_init2(t, mpfr_get_prec(r.hi_));
    mpfr_sqr(r.hi_, a.lo_, MPFR_RNDU);
    mpfr_sqr(t, a.hi_, MPFR_RNDU);
    mpfr_max(r.hi_, r.hi_, t, MPFR_RNDU);
    mpfr_clear(t);
  } else if (mpfr_sgn(a.lo_) > 0) {
    mpfr_sqr(r.lo_, a.lo_, MPFR_RNDD);
    mpfr_sqr(r.hi_, a.hi_, MPFR_RNDU);
  } else {
    mpfr_sqr(r.lo_, a.hi_, MPFR_RNDD);
    mpfr_sqr(r.hi_, a.lo_, MPFR_RNDU);
  }
  return r;
}

BigInterval sqrt(const BigInterval& a) {
  if (any_nan(a) || mpfr_sgn(a.lo_) < 0) return BigInterval::whole();
  BigInterval r{BigInterval::Uninit{}};
  mpfr_sqrt(r.lo_, a.lo_, MPFR_RNDD);
  mpfr_sqrt(r.hi_, a.hi_, MPFR_RNDU);
  return r;
}

BigInterval exp(const BigInterval& a) {
  if (any_nan(a)) return BigInterval::whole();
  BigInterval r{BigInterval::Uninit{}};
  mpfr_exp(r.lo_, a.lo_, MPFR_RNDD);
  mpfr_exp(r.hi_, a.hi_, MPFR_RNDU);
  return r;
}

BigInterval log(const BigInterval& a) {
  if (any_nan(a) || mpfr_sgn(a.lo_) <= 0) return BigInterval::whole();
  BigInterval r{BigInterval::Uninit{}};
  mpfr_log(r.lo_, a.lo_, MPFR_RNDD);
  mpfr_log(r.hi_, a.hi_, MPFR_RNDU);
  return r;
}

namespace {

// Whether [lo, hi] may hold phase + k period for an integer k: decided with a margin far above
// the rounding of the test at the working precision (a false "yes" only widens the result).
bool may_hold(const BigInterval& a, const BigInterval& phase, const BigInterval& period) {
  // k = ceil((lo - phase) / period) is the first candidate; it is in range if phase + k period <= hi.
  const BigInterval q = (BigInterval(a.lo_down()) - phase) / period;  // lo_down <= lo: may only add candidates
  mpfr_t k;
  mpfr_init2(k, BigInterval::precision());
  mpfr_floor(k, q.lo());  // one below the first candidate, at worst: also tested
  const BigInterval kk(mpfr_get_d(k, MPFR_RNDN));
  mpfr_clear(k);
  for (int j = 0; j < 3; ++j) {
    const BigInterval at = phase + (kk + BigInterval(static_cast<double>(j))) * period;
    // In range if some point of `at` may be in [lo, hi].
    if (mpfr_lessequal_p(at.lo(), a.hi()) != 0 && mpfr_lessequal_p(a.lo(), at.hi()) != 0) return true;
  }
  return false;
}

}  // namespace

BigInterval sin(const BigInterval& a) {
  BigInterval r{BigInterval::Uninit{}};
  const BigInterval two_pi = BigInterval(2.0) * BigInterval::pi();
  if (mpfr_number_p(a.lo_) == 0 || mpfr_number_p(a.hi_) == 0 || a.width_up() >= 6.0 ||
      std::fabs(a.lo_down()) > 1e15 || std::fabs(a.hi_up()) > 1e15) {
    mpfr_set_si(r.lo_, -1, MPFR_RNDD);
    mpfr_set_si(r.hi_, 1, MPFR_RNDU);
    return r;
  }
  mpfr_t t;
  mpfr_init2(t, BigInterval::precision());
  mpfr_sin(r.lo_, a.lo_, MPFR_RNDD);
  mpfr_sin(t, a.hi_, MPFR_RNDD);
  mpfr_min(r.lo_, r.lo_, t, MPFR_RNDD);
  mpfr_sin(r.hi_, a.lo_, MPFR_RNDU);
  mpfr_sin(t, a.hi_, MPFR_RNDU);
  mpfr_max(r.hi_, r.hi_, t, MPFR_RNDU);
  mpfr_clear(t);
  const BigInterval half_pi = BigInterval::pi() / BigInterval(2.0);
  if (may_hold(a, half_pi, two_pi)) mpfr_set_si(r.hi_, 1, MPFR_RNDU);
  if (may_hold(a, -half_pi, two_pi)) mpfr_set_si(r.lo_, -1, MPFR_RNDD);
  return r;
}

BigInterval cos(const BigInterval& a) { return sin(a + BigInterval::pi() / BigInterval(2.0)); }

BigInterval tan(const BigInterval& a) {
  if (mpfr_number_p(a.lo_) == 0 || mpfr_number_p(a.hi_) == 0 || a.width_up() >= 3.0 ||
      std::fabs(a.lo_down()) > 1e15 || std::fabs(a.hi_up()) > 1e15)
    return BigInterval::whole();
  const BigInterval pi = BigInterval::pi();
  if (may_hold(a, pi / BigInterval(2.0), pi)) return BigInterval::whole();
  BigInterval r{BigInterval::Uninit{}};
  mpfr_tan(r.lo_, a.lo_, MPFR_RNDD);
  mpfr_tan(r.hi_, a.hi_, MPFR_RNDU);
  return r;
}

BigInterval abs(const BigInterval& a) {
  if (any_nan(a)) return BigInterval::whole();
  if (mpfr_sgn(a.lo_) >= 0) return a;
  if (mpfr_sgn(a.hi_) <= 0) return -a;
  BigInterval r{BigInterval::Uninit{}};
  mpfr_set_zero(r.lo_, 1);
  mpfr_neg(r.hi_, a.lo_, MPFR_RNDU);
  mpfr_max(r.hi_, r.hi_, a.hi_, MPFR_RNDU);
  return r;
}

BigInterval floor(const BigInterval& a) {
  if (any_nan(a)) return BigInterval::whole();
  BigInterval r{BigInterval::Uninit{}};
  mpfr_rint_floor(r.lo_, a.lo_, MPFR_RNDD);
  mpfr_rint_floor(r.hi_, a.hi_, MPFR_RNDU);
  return r;
}

BigInterval ceil(const BigInterval& a) {
  if (any_nan(a)) return BigInterval::whole();
  BigInterval r{BigInterval::Uninit{}};
  mpfr_rint_ceil(r.lo_, a.lo_, MPFR_RNDD);
  mpfr_rint_ceil(r.hi_, a.hi_, MPFR_RNDU);
  return r;
}

BigInterval min(const BigInterval& a, const BigInterval& b) {
  if (any_nan(a) || any_nan(b)) return BigInterval::whole();
  BigInterval r{BigInterval::Uninit{}};
  mpfr_min(r.lo_, a.lo_, b.lo_, MPFR_RNDD);
  mpfr_min(r.hi_, a.hi_, b.hi_, MPFR_RNDU);
  return r;
}

BigInterval max(const BigInterval& a, const BigInterval& b) {
  if (any_nan(a) || any_nan(b)) return BigInterval::whole();
  BigInterval r{BigInterval::Uninit{}};
  mpfr_max(r.lo_, a.lo_, b.lo_, MPFR_RNDD);
  mpfr_max(r.hi_, a.hi_, b.hi_, MPFR_RNDU);
  return r;
}

BigInterval hull(const BigInterval& a, const BigInterval& b) {
  if (any_nan(a) || any_nan(b)) return BigInterval::whole();
  BigInterval r{BigInterval::Uninit{}};
  mpfr_min(r.lo_, a.lo_, b.lo_, MPFR_RNDD);
  mpfr_max(r.hi_, a.hi_, b.hi_, MPFR_RNDU);
  return r;
}

BigInterval ipow(const BigInterval& a, int n) { return detail::power_by_squaring(a, n); }

}  // namespace gq
