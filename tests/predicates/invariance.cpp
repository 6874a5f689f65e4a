// Symmetries of the determinants, checked against the oracle: the sign flips under an odd
// permutation of the points and is unchanged under an even one; it is unchanged when every coordinate
// is multiplied by the same power of two, and when every point is translated by the same vector, as
// long as the new coordinates are exactly representable.
#include "generators.hpp"

#include <iterator>

namespace gq::test {
namespace {

// Base cases for the symmetry tests: hard and easy, degenerate and not, tame and extreme. Cycles
// through the families so that every one is represented.
template <class P>
Points<P> mixed_base_case(Rng& rng, long i) {
  switch (i % 6) {
    case 0: return near_degenerate<P>(rng);
    case 1: return degenerate_lattice<P>(rng);
    case 2: return off_by_one<P>(degenerate_lattice<P>(rng), rng);
    case 3: return uniform_points<P>(rng);
    case 4: {
      Points<P> x;
      for (double& v : x) v = extreme_value(rng);
      return x;
    }
    default: return scaled<P>(near_degenerate<P>(rng), rng.small(-1074, 1023));
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(sign_follows_permutation_parity)

// About 10^4 permuted calls per predicate: orient2d has 6 orders, incircle and orient3d 24,
// insphere 120.
template <class P>
void sign_follows_permutation_parity() {
  std::array<int, P::count> identity;
  for (int i = 0; i < P::count; ++i) identity[static_cast<std::size_t>(i)] = i;
  long orders = 1;
  for (int i = 2; i <= P::count; ++i) orders *= i;
  const long bases = 10000 / orders;

  Rng rng(seed<P>(101));
  Tally t(label<P>("permuted: sign times the parity of the permutation"));
  long nonzero = 0;
  for (long i = 0; i < bases; ++i) {
    const Points<P> x = mixed_base_case<P>(rng, i);
    const int base = P::oracle(x);
    if (base != 0) ++nonzero;
    std::array<int, P::count> perm = identity;
    do {
      const Points<P> y = permuted<P>(x, perm);
      const int want = parity(perm) * base;
      t.expect<P>(y, want);
      // The derived expectation is the oracle's too (spot check: the oracle is the slow part).
      if (i % 8 == 0 && P::oracle(y) != want) BOOST_ERROR("oracle does not follow the parity: " << describe<P>(y));
    } while (std::next_permutation(perm.begin(), perm.end()));
  }
  t.finish(bases * orders);
  // Zero signs make the property vacuous; most bases must be non-degenerate.
  BOOST_TEST(nonzero > bases / 2);
}
GQ_TEST_EACH_PREDICATE(sign_follows_permutation_parity)

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(invariant_under_power_of_two_scaling)

// Each base case scaled by 2^k for random k in [-1100, 1100] and for the extremes, where the scaling
// is exact: the sign must be the oracle's sign of the unscaled points.
template <class P>
void invariant_under_power_of_two_scaling() {
  Rng rng(seed<P>(102));
  Tally t(label<P>("scaled by 2^k exactly"));
  long attempts = 0;
  constexpr long bases = 1500;
  for (long i = 0; i < bases; ++i) {
    const Points<P> x = mixed_base_case<P>(rng, i % 4);  // families that scale exactly often
    const int base = P::oracle(x);
    for (const int k : {rng.small(-1100, 1100), rng.small(-1100, 1100), rng.small(-1100, 1100),
                        rng.small(-1100, 1100), rng.small(-600, 600), rng.small(-60, 60), -1074, 1000}) {
      Points<P> y = x;
      ++attempts;
      if (scale_exactly<P>(y, k)) t.expect<P>(y, base);
    }
  }
  BOOST_TEST_MESSAGE(t.cases() << " of " << attempts << " scalings were exact");
  t.finish(attempts / 2);
  BOOST_TEST(t.zeros() < t.cases());
}
GQ_TEST_EACH_PREDICATE(invariant_under_power_of_two_scaling)

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(invariant_under_exact_translation)

// Integer configurations (random, nearly degenerate, exactly degenerate, off-by-one) translated by
// integer vectors of up to 2^40, then all scaled by the same 2^s: every coordinate is an integer
// below 2^42 times 2^s, so exact at every scale used. The sign must be the oracle's sign of the
// untranslated, unscaled points.
template <class P>
Points<P> integer_base_case(Rng& rng, long i) {
  switch (i % 4) {
    case 0: {
      Points<P> x;
      for (double& v : x) v = static_cast<double>(rng.integer(-(1 << 20), 1 << 20));
      return x;
    }
    case 1: {  // near a line / circle / plane / sphere: the rounded points of a manifold of size 2^20
      Points<P> x = on_manifold<P>(rng);
      for (double& v : x) v = std::nearbyint(std::ldexp(v, 20));
      return x;
    }
    case 2: return degenerate_lattice<P>(rng);
    default: return off_by_one<P>(degenerate_lattice<P>(rng), rng);
  }
}

template <class P>
void invariant_under_exact_translation() {
  Rng rng(seed<P>(103));
  Tally t(label<P>("integer points translated by integers, then scaled by 2^s"));
  constexpr int scales[] = {-1074, -1000, -500, 0, 500, 960};
  constexpr long bases = 600;
  for (long i = 0; i < bases; ++i) {
    const Points<P> x = integer_base_case<P>(rng, i);
    const int base = P::oracle(x);
    for (int k = 0; k < 3; ++k) {
      Point<P> shift;
      for (double& c : shift) c = static_cast<double>(rng.integer(-(std::int64_t{1} << 40), std::int64_t{1} << 40));
      const Points<P> moved = translated<P>(x, shift);
      for (const int s : scales) {
        Points<P> y = moved;
        if (!scale_exactly<P>(y, s)) BOOST_FAIL("a translated integer grid did not scale exactly: " << describe<P>(moved) << " by 2^" << s);
        t.expect<P>(y, base);
      }
    }
  }
  t.finish(bases * 3 * static_cast<long>(std::size(scales)));
  BOOST_TEST(t.zeros() < t.cases());
}
GQ_TEST_EACH_PREDICATE(invariant_under_exact_translation)

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::test
