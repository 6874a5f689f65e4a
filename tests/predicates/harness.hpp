// What the predicate suites share: one descriptor per predicate (the function under test, the mpq
// oracle, a naive double evaluation), and a tally that compares the first two case by case.
//
// A failing case is printed in the format of `gqmesh predicates` (name, then every coordinate as a
// hexadecimal float), so it can be pasted into a case file as it is.
#pragma once

#include <boost/test/unit_test.hpp>

#include <gq/predicates.hpp>

#include <exact_oracle.hpp>

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <utility>

namespace gq::test {

inline int sign_of(double x) { return (x > 0.0) - (x < 0.0); }

// Determinant of the n x n row-major matrix m in plain double arithmetic, by cofactor expansion
// (n <= 4). Only used to show how often rounding alone gets a category of cases wrong.
inline double naive_det(const double* m, int n) {
  if (n == 1) return m[0];
  double sub[9];
  double det = 0.0;
  for (int col = 0; col < n; ++col) {
    int k = 0;
    for (int r = 1; r < n; ++r)
      for (int c = 0; c < n; ++c)
        if (c != col) sub[k++] = m[r * n + c];
    const double term = m[col] * naive_det(sub, n - 1);
    det += col % 2 == 0 ? term : -term;
  }
  return det;
}

// Dim coordinates per point, Count points per call.
template <int Dim, int Count, bool Lifted>
struct Shape {
  static constexpr int dim = Dim;
  static constexpr int count = Count;
  static constexpr std::size_t size = static_cast<std::size_t>(Dim * Count);
  using Points = std::array<double, size>;

  static const double* point(const Points& x, int i) { return x.data() + i * Dim; }

  // sign of det[(p_i - p_last), |p_i - p_last|^2 if Lifted], in double.
  static int naive(const Points& x) {
    constexpr int n = Count - 1;
    double m[16];
    for (int i = 0; i < n; ++i) {
      double lift = 0.0;
      for (int j = 0; j < Dim; ++j) {
        const double d = point(x, i)[j] - point(x, n)[j];
        m[i * n + j] = d;
        lift += d * d;
      }
      if (Lifted) m[i * n + Dim] = lift;
    }
    return sign_of(naive_det(m, n));
  }
};

struct Orient2d : Shape<2, 3, false> {
  static constexpr std::string_view name = "orient2d";
  static int predicate(const Points& x) { return gq::orient2d(point(x, 0), point(x, 1), point(x, 2)); }
  static int oracle(const Points& x) {
    return gq::testing::oracle_orient2d(point(x, 0), point(x, 1), point(x, 2));
  }
};

struct Incircle : Shape<2, 4, true> {
  static constexpr std::string_view name = "incircle";
  static int predicate(const Points& x) {
    return gq::incircle(point(x, 0), point(x, 1), point(x, 2), point(x, 3));
  }
  static int oracle(const Points& x) {
    return gq::testing::oracle_incircle(point(x, 0), point(x, 1), point(x, 2), point(x, 3));
  }
};

struct Orient3d : Shape<3, 4, false> {
  static constexpr std::string_view name = "orient3d";
  static int predicate(const Points& x) {
    return gq::orient3d(point(x, 0), point(x, 1), point(x, 2), point(x, 3));
  }
  static int oracle(const Points& x) {
    return gq::testing::oracle_orient3d(point(x, 0), point(x, 1), point(x, 2), point(x, 3));
  }
};

struct Insphere : Shape<3, 5, true> {
  static constexpr std::string_view name = "insphere";
  static int predicate(const Points& x) {
    return gq::insphere(point(x, 0), point(x, 1), point(x, 2), point(x, 3), point(x, 4));
  }
  static int oracle(const Points& x) {
    return gq::testing::oracle_insphere(point(x, 0), point(x, 1), point(x, 2), point(x, 3), point(x, 4));
  }
};

// "orient2d 0x1p+0 -0x1.8p-3 ...": the case as a line of a `gqmesh predicates` file.
template <class P>
std::string describe(const typename P::Points& x) {
  std::string out(P::name);
  char buf[40];
  for (const double v : x) {
    std::snprintf(buf, sizeof buf, " %a", v);
    out += buf;
  }
  return out;
}

// Counts the cases of one category and reports each disagreement (the first few in full).
class Tally {
 public:
  explicit Tally(std::string category) : category_(std::move(category)) {}

  // Checks that the predicate gives `want` on x; returns want.
  template <class P>
  int expect(const typename P::Points& x, int want) {
    const int got = P::predicate(x);
    ++cases_;
    if (want == 0) ++zeros_;
    if (P::naive(x) != want) ++naive_wrong_;
    if (got != want && ++mismatches_ <= max_reported)
      BOOST_ERROR(category_ << ": expected " << want << ", got " << got << " for\n  " << describe<P>(x));
    return want;
  }

  // Checks the predicate against the oracle on x; returns the oracle's sign.
  template <class P>
  int check(const typename P::Points& x) {
    for (const double v : x)  // GMP raises SIGFPE on converting them
      if (!std::isfinite(v)) BOOST_FAIL("test error: the oracle cannot judge " << describe<P>(x));
    return expect<P>(x, P::oracle(x));
  }

  long cases() const { return cases_; }
  long zeros() const { return zeros_; }
  long naive_wrong() const { return naive_wrong_; }
  long mismatches() const { return mismatches_; }

  // Final verdict: no disagreement, and at least min_cases cases were run (so a generator that
  // silently produced nothing cannot pass).
  void finish(long min_cases) const {
    BOOST_TEST_MESSAGE(category_ << ": " << cases_ << " cases, " << zeros_ << " exactly degenerate, "
                                 << naive_wrong_ << " where plain double arithmetic gets the sign wrong");
    BOOST_TEST(mismatches_ == 0, category_ << ": " << mismatches_ << " of " << cases_ << " cases disagree");
    BOOST_TEST(cases_ >= min_cases, category_ << ": only " << cases_ << " cases, expected " << min_cases);
  }

 private:
  static constexpr long max_reported = 10;
  std::string category_;
  long cases_ = 0, zeros_ = 0, naive_wrong_ = 0, mismatches_ = 0;
};

// A seed per (suite, predicate), so that the predicates do not all see the same stream.
template <class P>
std::uint64_t seed(std::uint64_t suite) {
  return 0x9e3779b97f4a7c15ULL * suite + P::size;
}

// "orient2d <category>": the name a tally reports under.
template <class P>
std::string label(std::string_view category) {
  return std::string(P::name) + " " + std::string(category);
}

// Where the geometry makes the sign obvious: checks that the oracle agrees, then the predicate.
template <class P>
void expect_obvious(Tally& t, const typename P::Points& x, int sign) {
  const int truth = P::oracle(x);
  if (truth != sign)
    BOOST_ERROR("the oracle gives " << truth << " where the geometry says " << sign << ":\n  " << describe<P>(x));
  t.expect<P>(x, sign);
}

// BOOST_AUTO_TEST_CASE(orient2d_<name>) ... for the four predicates, each running name<P>().
#define GQ_TEST_EACH_PREDICATE(name)                         \
  BOOST_AUTO_TEST_CASE(orient2d_##name) { name<Orient2d>(); } \
  BOOST_AUTO_TEST_CASE(incircle_##name) { name<Incircle>(); } \
  BOOST_AUTO_TEST_CASE(orient3d_##name) { name<Orient3d>(); } \
  BOOST_AUTO_TEST_CASE(insphere_##name) { name<Insphere>(); }

}  // namespace gq::test
