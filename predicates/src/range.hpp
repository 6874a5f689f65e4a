// The exponent-range gate in front of the expansion stages.
//
// Expansion arithmetic is exact as long as no operation overflows or underflows. Every quantity the
// adaptive stages compute for a predicate of degree k (2 for orient2d, 3 orient3d, 4 incircle,
// 5 insphere) is a polynomial of degree at most k in the coordinates. If u is the smallest unit in the
// last place among the nonzero coordinates and M bounds their magnitude, every such quantity is an
// integer multiple of u^k (or of u^j, j <= k, itself a multiple of u^k when u < 1) and is at most a
// few hundred times (2M)^k in magnitude. So with
//     u^k >= 2^-900         (every nonzero quantity, and every error bound, is a normal double)
//     2^10 (2M)^k <= 2^980  (no overflow, and Dekker's split cannot overflow)
// each operation is exact or has the relative error the bounds assume. Inputs outside that window are
// first scaled by an exact power of two; when no power of two fits (the coordinates span more than
// the window allows), the predicate is evaluated with GMP integers instead.
#pragma once

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "expansion.hpp"

namespace gq::detail {

enum class Range {
  nonfinite,  // some coordinate is NaN or Inf
  zero,       // every coordinate is zero
  in_window,  // scaled copy written; run the expansion stages on it
  too_wide,   // no power of two fits; use the GMP stage
};

struct ExponentSpan {
  int top = std::numeric_limits<int>::min();  // every |x| < 2^top
  int lsb = std::numeric_limits<int>::max();  // every x is a multiple of 2^lsb
  bool nonfinite = false;
};

inline void widen(ExponentSpan& s, double x) noexcept {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  const auto biased = static_cast<int>((bits >> 52) & 0x7ff);
  std::uint64_t mant = bits & ((std::uint64_t{1} << 52) - 1);
  if (biased == 0x7ff) {
    s.nonfinite = true;
    return;
  }
  if (biased == 0 && mant == 0) return;  // zero constrains nothing
  int scale;                             // x = mant * 2^scale
  if (biased == 0) {
    scale = -1074;
  } else {
    mant |= std::uint64_t{1} << 52;
    scale = biased - 1075;
  }
  const int low = scale + std::countr_zero(mant);
  const int high = scale + static_cast<int>(std::bit_width(mant));
  if (low < s.lsb) s.lsb = low;
  if (high > s.top) s.top = high;
}

// 2^e for -1022 <= e <= 1023, from its bits.
inline double power_of_two(int e) noexcept {
  return std::bit_cast<double>(static_cast<std::uint64_t>(e + 1023) << 52);
}

// The filter-level zero certificate, for exact degeneracies of input with few significant bits
// (integer grids, lattices): the filter's value det has |det - D| <= bound for the exact determinant
// D, a polynomial of degree k with integer coefficients in the coordinates. With s = |det| + bound
// and T = 2^t the smallest power of two with T^k > 2 s: if every coordinate is a multiple of T, D is
// a multiple of T^k > 2 s >= |D|, so D = 0. "x is a multiple of T" is tested as (x + C) - C == x with
// C = 1.5 * 2^(52 + t), which rounds x to the multiples of T, for |x| < 2^(51 + t); larger
// coordinates simply fail the test. False means "no certificate", never "nonzero".
// Pairs of doubles, for the certificate's per-coordinate test (GCC and Clang vector extensions:
// SSE2 on x86-64, NEON on AArch64, plain scalar code elsewhere). Element-wise arithmetic is
// IEEE arithmetic, each operation rounded once, as for scalars.
using Pair = double __attribute__((vector_size(16)));
using PairMask = long long __attribute__((vector_size(16)));

inline Pair load_pair(const double* p) noexcept { return Pair{p[0], p[1]}; }

// Lanes where |x| < limit and x is a multiple of T (see certified_zero): all ones, else zero.
inline PairMask lattice_lanes(Pair x, Pair c, Pair limit) noexcept {
  const PairMask abs_bits = reinterpret_cast<PairMask>(x) & PairMask{0x7fffffffffffffffLL, 0x7fffffffffffffffLL};
  const Pair ax = reinterpret_cast<Pair>(abs_bits);
  return (ax < limit) & (((x + c) - c) == x);
}

template <std::size_t N, std::size_t Dim>
bool certified_zero(const double* const (&in)[N], int k, double det, double bound) noexcept {
  static_assert(Dim == 2 || Dim == 3);
  const double s = std::fabs(det) + bound;
  if (!(s < 0x1p900 && s >= 0x1p-1000)) return false;  // NaN, Inf, or out of the useful range
  const int es = static_cast<int>(std::bit_cast<std::uint64_t>(s) >> 52) - 1023;  // s < 2^(es+1)
  // k t >= es + 2, so T^k >= 2^(es + 2) > 2 s.
  const int num = es + 2;
  // t = ceil(num / k), without a branch on the sign of num (it varies with the input's scale, and a
  // mispredicted branch costs as much as the rest of the test): num > -1200, so the biased
  // numerator is positive and the division truncates like a floor.
  const int t = (num + 1200 * k + k - 1) / k - 1200;
  // c = 1.5 * 2^(52 + t) and limit = 2^(51 + t), built from their bits (a short dependency chain:
  // this test is the whole cost of an exactly degenerate call).
  const auto biased = static_cast<std::uint64_t>(t + 1023 + 51);
  const double c = std::bit_cast<double>(((biased + 1) << 52) | (std::uint64_t{1} << 51));
  const double limit = std::bit_cast<double>(biased << 52);
  const Pair cc{c, c}, ll{limit, limit};
  PairMask ok = {-1, -1};
  if constexpr (Dim == 2) {
    for (std::size_t i = 0; i < N; ++i) ok &= lattice_lanes(load_pair(in[i]), cc, ll);
  } else {
    for (std::size_t i = 0; i < N; ++i) ok &= lattice_lanes(load_pair(in[i]), cc, ll);
    for (std::size_t i = 0; i + 1 < N; i += 2) ok &= lattice_lanes(Pair{in[i][2], in[i + 1][2]}, cc, ll);
    if constexpr (N % 2 == 1) ok &= lattice_lanes(Pair{in[N - 1][2], in[N - 1][2]}, cc, ll);
  }
#if defined(__SSE2__)
  return _mm_movemask_pd(reinterpret_cast<__m128d>(ok)) == 3;
#else
  return (ok[0] & ok[1]) != 0;
#endif
}

// The integer stage, for exact degeneracies of input whose coordinate differences have few
// significant bits even when the coordinates are large (a small lattice far from the origin). With
// m the largest |difference| (to the last point) and T = 2^t the power of two with m < 2^B T: if
// every difference was computed exactly (zero two_diff tail) and is an integer multiple of T, the
// differences divided by T are integers below 2^B, and the determinant of them, evaluated exactly in
// 128-bit integers (B is chosen per predicate so nothing overflows), has the sign of the real one
// (it is the real one divided by T^k > 0). Writes the integers to out and returns true; false means
// "not applicable", never a sign.
template <std::size_t N, std::size_t Dim, int B>
bool integer_differences(const double* const (&in)[N], std::int64_t (&out)[N - 1][Dim]) noexcept {
  double d[N - 1][Dim];
  double m = 0.0;
  bool exact = true;
  for (std::size_t i = 0; i + 1 < N; ++i)
    for (std::size_t j = 0; j < Dim; ++j) {
      const double a = in[i][j], b = in[N - 1][j];
      const double x = a - b;
      exact &= two_diff_tail(a, b, x) == 0.0;
      const double ax = std::fabs(x);
      m = ax > m ? ax : m;
      d[i][j] = x;
    }
  if (!exact || !(m > 0.0 && m < 0x1p1000)) return false;  // also rejects NaN and Inf
  const int e = static_cast<int>(std::bit_cast<std::uint64_t>(m) >> 52) - 1023;  // m < 2^(e+1)
  // 1/T = 2^(B - 1 - e) must be a normal double: tiny differences are left to the later stages.
  if (e < B - 1000) return false;
  const double inv_t = power_of_two(B - 1 - e);
  for (std::size_t i = 0; i + 1 < N; ++i)
    for (std::size_t j = 0; j < Dim; ++j) {
      const double y = d[i][j] * inv_t;  // exact: a power of two, no overflow, |y| < 2^B
      const auto n = static_cast<std::int64_t>(y);
      if (static_cast<double>(n) != y || (n == 0 && d[i][j] != 0.0)) return false;
      out[i][j] = n;
    }
  return true;
}

// Window for a predicate of degree k: lsb >= lo and top <= hi after scaling.
struct Window {
  int lo, hi;
};
constexpr Window window_for_degree(int k) { return {-(900 / k), 980 / k - 12}; }

// Copies the n coordinates in[i] (pointers to dim doubles each) into out, scaled by a power of two
// that puts them in the window. Returns what the caller should do next. On in_window, *lsb is the
// exponent of the smallest unit in the last place of the scaled coordinates: each is an integer
// multiple of 2^*lsb.
template <std::size_t N, std::size_t Dim>
Range gate(const double* const (&in)[N], Window w, double* out, int* lsb) noexcept {
  ExponentSpan s;
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < Dim; ++j) widen(s, in[i][j]);
  if (s.nonfinite) return Range::nonfinite;
  if (s.top == std::numeric_limits<int>::min()) return Range::zero;
  if (s.top - s.lsb > w.hi - w.lo) return Range::too_wide;
  int shift = 0;
  if (s.lsb < w.lo) {
    shift = w.lo - s.lsb;
  } else if (s.top > w.hi) {
    shift = w.hi - s.top;
  }
  // Multiplying by a power of two is exact here (every result is a normal number inside the
  // window) and, unlike ldexp, stays fast on subnormal input. |shift| can exceed the exponent range
  // of one double (up to 1074 + 450), so the factor is applied in two steps whose intermediate
  // results stay normal or exact.
  const int first = shift > 900 ? 900 : (shift < -900 ? -900 : shift);
  const double f1 = power_of_two(first), f2 = power_of_two(shift - first);
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < Dim; ++j) out[i * Dim + j] = (in[i][j] * f1) * f2;
  *lsb = s.lsb + shift;
  return Range::in_window;
}

}  // namespace gq::detail
