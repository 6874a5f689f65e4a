// The number types of the exact and high-precision paths, and exact conversions between them and
// doubles and intervals.
//
//   Rational      exact rationals: Boost.Multiprecision's gmp_rational (GMP mpq_t) backend.
//   mpfr_float    MPFR floats whose precision is chosen at run time (Boost.Multiprecision).
//   MpfrFloat<D>  MPFR floats with D decimal digits fixed at compile time.
#pragma once

#include <boost/multiprecision/gmp.hpp>
#include <boost/multiprecision/mpfr.hpp>

#include <gq/kernel/interval.hpp>

namespace gq {

using Rational = boost::multiprecision::mpq_rational;
using Integer = boost::multiprecision::mpz_int;
using boost::multiprecision::mpfr_float;
template <unsigned Digits10>
using MpfrFloat = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<Digits10>>;

/// The rational equal to x. Pre: x finite (throws gq::Error otherwise).
Rational to_rational(double x);

/// The double nearest to q (ties to even), as IEEE round-to-nearest would give it: subnormal
/// results are rounded once, at their own precision; beyond DBL_MAX the result is +-inf.
double to_double_nearest(const Rational& q);

/// The smallest interval of doubles containing q (a point exactly when q is a double).
Interval to_interval(const Rational& q);

/// The exact sign of q.
inline Sign sign_of(const Rational& q) { return sign_of(q.sign()); }

}  // namespace gq
