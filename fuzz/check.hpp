// The differential check every fuzz target runs: decode the input (decode.hpp), take the exact sign
// from the GMP oracle (tests/support/exact_oracle.hpp), and require it from the public predicate,
// from its out-of-line exact stages (called directly, so that they are tested on inputs the inline
// filter would have decided) and, unless it abstains, from the filter; on the input and on
// transformed copies whose exact sign follows from the input's:
//   swap of the first two points, a permutation chosen by a byte   sign times the parity
//   negation of one axis, exchange of two axes                     sign flips
//   scaling every coordinate by 2^k, when that is exact            sign unchanged
// For input with a NaN or Inf coordinate every answer must be 0 (the documented contract).
//
// On a mismatch the arguments are printed as hex floats (%a), ready to paste into a regression test,
// and the process aborts, so libFuzzer saves the input and a replay run points at it.
//
// A target describes its predicate with a traits type:
//   struct P {
//     static constexpr const char* name;           // "orient2d"
//     static constexpr std::size_t dim, npoints;   // 2 and 3 for orient2d
//     static constexpr Shape shape;                // where the nudge mode builds degenerate input
//     static int predicate(const Points<dim, npoints>&);  // the public function
//     static int filter(const Points<dim, npoints>&);     // its filter stage: +-1, or 0 to abstain
//     static int exact(const Points<dim, npoints>&);      // gq::detail::*_exact
//     static int oracle(const Points<dim, npoints>&);     // the GMP oracle; finite input only
//   };
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "decode.hpp"

namespace gq::fuzz {

namespace detail {

template <class P>
using PointsOf = Points<P::dim, P::npoints>;

template <std::size_t Dim, std::size_t N>
void print_points(const char* title, const Points<Dim, N>& p) {
  std::fprintf(stderr, "  %s:\n", title);
  for (std::size_t i = 0; i < N; ++i) {
    std::fprintf(stderr, "    const double %c[] = {", static_cast<char>('a' + i));
    for (std::size_t j = 0; j < Dim; ++j)
      std::fprintf(stderr, "%s%a", j == 0 ? "" : ", ", p[i][j]);
    std::fprintf(stderr, "};\n");
  }
}

// One check: the call under test, the arguments it was given and the sign required of it.
template <class P>
class Checker {
 public:
  Checker(const PointsOf<P>& input, Mode mode, int truth) noexcept
      : input_(input), mode_(mode), truth_(truth) {}

  // Requires predicate(p) == exact(p) == expected, where p is the input transformed as check says,
  // and filter(p) == expected or 0 (the filter never certifies a zero).
  void expect(const char* check, const PointsOf<P>& p, int expected) const {
    const int got_filter = P::filter(p);
    if (got_filter != 0 && got_filter != expected) fail(check, "gq::", "_filter", p, expected, got_filter);
    const int got = P::predicate(p);
    if (got != expected) fail(check, "gq::", "", p, expected, got);
    const int got_exact = P::exact(p);
    if (got_exact != expected) fail(check, "gq::detail::", "_exact", p, expected, got_exact);
  }

 private:
  [[noreturn]] void fail(const char* check, const char* prefix, const char* suffix, const PointsOf<P>& p,
                         int expected, int got) const {
    std::fprintf(stderr, "\ngq fuzz: %s: WRONG SIGN (check: %s; input decoded in mode %s)\n", P::name, check,
                 mode_name(mode_));
    std::fprintf(stderr, "  expected %+d (%s), got %+d from %s%s%s\n", expected,
                 all_finite(input_) ? "exact oracle" : "non-finite input", got, prefix, P::name, suffix);
    print_points<P::dim, P::npoints>("arguments", p);
    if (p != input_) {
      std::fprintf(stderr, "  (the oracle's sign for the original input is %+d)\n", truth_);
      print_points<P::dim, P::npoints>("original input", input_);
    }
    std::fflush(stderr);
    std::abort();
  }

  const PointsOf<P>& input_;
  Mode mode_;
  int truth_;
};

// Permutation number b (mod N!) of 0..N-1, and its parity as +1 / -1.
template <std::size_t N>
std::pair<std::array<std::size_t, N>, int> permutation(unsigned b) noexcept {
  std::array<std::size_t, N> perm{};
  for (std::size_t i = 0; i < N; ++i) perm[i] = i;
  for (std::size_t i = N - 1; i > 0; --i) {
    std::swap(perm[i], perm[b % (i + 1)]);
    b = static_cast<unsigned>(b / (i + 1));
  }
  int parity = 1;
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = i + 1; j < N; ++j)
      if (perm[i] > perm[j]) parity = -parity;
  return {perm, parity};
}

// Writes p * 2^k into out and returns true when every coordinate scales exactly (NaN and Inf stay).
template <std::size_t Dim, std::size_t N>
bool scale_exactly(const Points<Dim, N>& p, int k, Points<Dim, N>& out) noexcept {
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < Dim; ++j) {
      const double x = p[i][j];
      const double y = std::ldexp(x, k);
      if (!std::isnan(x) && (std::ldexp(y, -k) != x || std::isfinite(x) != std::isfinite(y))) return false;
      out[i][j] = y;
    }
  return true;
}

}  // namespace detail

/// Runs the checks for predicate P on one fuzzer input. Aborts on a wrong sign; returns 0.
template <class P>
int run_one(const std::uint8_t* data, std::size_t size) {
  using Pts = detail::PointsOf<P>;
  constexpr std::size_t n = P::npoints;
  constexpr std::size_t dim = P::dim;

  ByteReader in(data, size);
  const Decoded<P::dim, P::npoints> d = decode<P::dim, P::npoints>(in, P::shape);
  const Pts& p = d.points;
  int truth = 0;
  if (all_finite(p)) {
    const int s = P::oracle(p);
    truth = (s > 0) - (s < 0);
  }
  const detail::Checker<P> check(p, d.mode, truth);
  check.expect("the input itself", p, truth);

  Pts q = p;
  std::swap(q[0], q[1]);
  check.expect("points 0 and 1 exchanged", q, -truth);

  char name[64];
  char order[n + 1];
  const auto [perm, parity] = detail::permutation<P::npoints>(in.u8());
  for (std::size_t i = 0; i < n; ++i) {
    q[i] = p[perm[i]];
    order[i] = static_cast<char>('0' + perm[i]);  // n <= 5: one digit each
  }
  order[n] = '\0';
  std::snprintf(name, sizeof name, "points permuted to order %s", order);
  check.expect(name, q, parity * truth);

  const std::uint8_t axes = in.u8();
  const std::size_t neg = axes % dim;
  q = p;
  for (auto& pt : q) pt[neg] = -pt[neg];
  std::snprintf(name, sizeof name, "axis %zu negated", neg);
  check.expect(name, q, -truth);

  const std::size_t s0 = (axes / dim) % dim, s1 = (s0 + 1 + (axes / (dim * dim)) % (dim - 1)) % dim;
  q = p;
  for (auto& pt : q) std::swap(pt[s0], pt[s1]);
  std::snprintf(name, sizeof name, "axes %zu and %zu exchanged", s0, s1);
  check.expect(name, q, -truth);

  const int k = 9 * static_cast<int>(in.s8());  // up to +-1152: across the whole exponent range
  if (k != 0 && detail::scale_exactly<P::dim, P::npoints>(p, k, q)) {
    std::snprintf(name, sizeof name, "every coordinate scaled by 2^%d", k);
    check.expect(name, q, truth);
  }
  return 0;
}

}  // namespace gq::fuzz
