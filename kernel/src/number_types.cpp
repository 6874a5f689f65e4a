#include <gq/kernel/error.hpp>
#include <gq/kernel/number_types.hpp>

#include <gmpxx.h>

#include <cmath>
#include <limits>

namespace gq {

Rational to_rational(double x) {
  if (!std::isfinite(x)) throw Error("to_rational: coordinate is not finite");
  return Rational(x);  // mpq_set_d: exact for every finite double
}

namespace {

// The positive rational n/d as (q + f) 2^e with an integer q of at most 53 bits (fewer only at the
// subnormal exponent e = -1074) and 0 <= f < 1: the truncated double and what was cut off, from
// which nearest and directed rounding follow.
struct Split {
  mpz_class q;
  long e;
  int half_cmp;  // sign of (f - 1/2)
  bool exact;    // f == 0
};

Split split(mpz_srcptr n, mpz_srcptr d) {
  const long nb = static_cast<long>(mpz_sizeinbase(n, 2)), db = static_cast<long>(mpz_sizeinbase(d, 2));
  // n/d lies in [2^(nb-db-1), 2^(nb-db+1)); choose e so that n/d / 2^e has 53 or 54 bits, then fix up.
  long e = nb - db - 53;
  if (e < -1074) e = -1074;
  mpz_class num, den, q, r;
  for (int pass = 0; pass < 2; ++pass) {
    mpz_set(num.get_mpz_t(), n);
    mpz_set(den.get_mpz_t(), d);
    if (e < 0) {
      mpz_mul_2exp(num.get_mpz_t(), num.get_mpz_t(), static_cast<mp_bitcnt_t>(-e));
    } else {
      mpz_mul_2exp(den.get_mpz_t(), den.get_mpz_t(), static_cast<mp_bitcnt_t>(e));
    }
    mpz_tdiv_qr(q.get_mpz_t(), r.get_mpz_t(), num.get_mpz_t(), den.get_mpz_t());
    if (mpz_sizeinbase(q.get_mpz_t(), 2) > 53 && mpz_sgn(q.get_mpz_t()) != 0) {
      ++e;  // one bit too many: shift once more (only possible on the first pass)
      continue;
    }
    break;
  }
  Split s;
  s.q = q;
  s.e = e;
  s.exact = mpz_sgn(r.get_mpz_t()) == 0;
  mpz_class twice_r = r * 2;
  s.half_cmp = mpz_cmp(twice_r.get_mpz_t(), den.get_mpz_t());
  s.half_cmp = (s.half_cmp > 0) - (s.half_cmp < 0);
  return s;
}

double assemble(const mpz_class& q, long e) {
  // q < 2^54 after a round-up; ldexp of an exact integer by e is exact unless it overflows.
  const double m = q.get_d();
  return std::ldexp(m, static_cast<int>(e));
}

}  // namespace

double to_double_nearest(const Rational& q) {
  const mpq_srcptr v = q.backend().data();
  const int sg = mpq_sgn(v);
  if (sg == 0) return 0.0;
  mpz_class n(mpq_numref(v));
  if (sg < 0) n = -n;
  Split s = split(n.get_mpz_t(), mpq_denref(v));
  if (s.half_cmp > 0 || (s.half_cmp == 0 && mpz_odd_p(s.q.get_mpz_t()))) s.q += 1;
  const double r = assemble(s.q, s.e);
  return sg < 0 ? -r : r;
}

Interval to_interval(const Rational& q) {
  const mpq_srcptr v = q.backend().data();
  const int sg = mpq_sgn(v);
  if (sg == 0) return {};
  mpz_class n(mpq_numref(v));
  if (sg < 0) n = -n;
  const Split s = split(n.get_mpz_t(), mpq_denref(v));
  const double down = assemble(s.q, s.e);  // truncated magnitude: a lower bound, exact when s.exact
  if (!std::isfinite(down)) {
    constexpr double big = std::numeric_limits<double>::max(), inf = std::numeric_limits<double>::infinity();
    return sg < 0 ? Interval(-inf, -big) : Interval(big, inf);
  }
  if (s.exact) return sg < 0 ? Interval(-down) : Interval(down);
  const double up = next_up(down);
  return sg < 0 ? Interval(-up, -down) : Interval(down, up);
}

}  // namespace gq
