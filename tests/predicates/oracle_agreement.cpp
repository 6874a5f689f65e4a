// Every predicate against the mpq oracle, category by category: uniform random input, nearly
// degenerate input, exactly degenerate lattice input, the same at extreme scales, and calls that mix
// tiny and huge coordinates.
#include "generators.hpp"

#include <iterator>

namespace gq::test {
namespace {

constexpr long cases_per_category = 10000;

// The oracle's orientation of the first dim + 1 points of x (a, b, c for incircle, a, b, c, d for
// insphere).
template <class P>
int orientation_of_first(const Points<P>& x) {
  if constexpr (P::dim == 2) {
    return gq::testing::oracle_orient2d(P::point(x, 0), P::point(x, 1), P::point(x, 2));
  } else {
    return gq::testing::oracle_orient3d(P::point(x, 0), P::point(x, 1), P::point(x, 2), P::point(x, 3));
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(exact_on_random_input)

template <class P>
void exact_on_uniform_random_input() {
  Rng rng(seed<P>(1));
  Tally t(label<P>("uniform in [-1,1)"));
  for (long i = 0; i < cases_per_category; ++i) t.check<P>(uniform_points<P>(rng));
  t.finish(cases_per_category);
}
GQ_TEST_EACH_PREDICATE(exact_on_uniform_random_input)

// Small integers make exact degeneracies (repeated, collinear, cocircular points) common.
template <class P>
void exact_on_random_small_integers() {
  Rng rng(seed<P>(2));
  Tally t(label<P>("integers in [-4,4]"));
  for (long i = 0; i < cases_per_category; ++i) {
    Points<P> x;
    for (double& v : x) v = static_cast<double>(rng.small(-4, 4));
    t.check<P>(x);
  }
  t.finish(cases_per_category);
  BOOST_TEST(t.zeros() > 0);
}
GQ_TEST_EACH_PREDICATE(exact_on_random_small_integers)

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(exact_near_degeneracy)

// Points computed in double on a line / circle / plane / sphere, some coordinates then moved by up
// to 3 ulps. Plain double arithmetic must get some of these wrong, or the category tests nothing.
template <class P>
void exact_near_degeneracy() {
  Rng rng(seed<P>(3));
  Tally unmoved(label<P>("on the manifold, rounded, 0 ulps"));
  Tally moved(label<P>("on the manifold, rounded, then 0..3 ulps"));
  for (long i = 0; i < cases_per_category / 2; ++i) unmoved.check<P>(on_manifold<P>(rng));
  for (long i = 0; i < cases_per_category; ++i) moved.check<P>(near_degenerate<P>(rng));
  unmoved.finish(cases_per_category / 2);
  moved.finish(cases_per_category);
  BOOST_TEST(unmoved.naive_wrong() > 0);
  BOOST_TEST(moved.naive_wrong() > 0);
}
GQ_TEST_EACH_PREDICATE(exact_near_degeneracy)

// The configurations of Kettner et al., "Classroom examples of robustness problems in geometric
// computations" (2008): p on a 64 x 64 grid of neighbouring doubles, q and r far along the diagonal,
// in the three rotations of the argument order.
BOOST_AUTO_TEST_CASE(orient2d_exact_on_kettner_grids) {
  struct Config {
    double p[2], q[2], r[2];
  };
  const Config configs[] = {
      {{0.5, 0.5}, {12.0, 12.0}, {24.0, 24.0}},
      {{0.50000000000002531, 0.5000000000000171}, {17.300000000000001, 17.300000000000001},
       {24.00000000000005, 24.0000000000000053}},
      {{0.5, 0.5}, {8.8000000000000007, 8.8000000000000007}, {12.1, 12.1}},
  };
  Tally t("orient2d near the diagonal (Kettner grids)");
  for (const Config& c : configs)
    for (int i = 0; i < 64; ++i)
      for (int j = 0; j < 64; ++j) {
        const double p[2] = {nudge(c.p[0], i), nudge(c.p[1], j)};
        t.check<Orient2d>({p[0], p[1], c.q[0], c.q[1], c.r[0], c.r[1]});
        t.check<Orient2d>({c.q[0], c.q[1], c.r[0], c.r[1], p[0], p[1]});
        t.check<Orient2d>({c.r[0], c.r[1], p[0], p[1], c.q[0], c.q[1]});
      }
  t.finish(3 * 3 * 64 * 64);
  BOOST_TEST(t.zeros() > 0);
  BOOST_TEST(t.naive_wrong() > 0);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(exact_on_degenerate_lattices)

// Scales at which the lattice cases are also run; every lattice coordinate is an integer below 2^21,
// so all of these are exact.
constexpr int lattice_scales[] = {-1074, -1073, -1050, -1000, -600, -537, -100, -1, 0, 1, 100, 537, 600, 900, 1000};

// Collinear / cocircular / coplanar / cospherical lattice points, translated by integers and scaled
// by powers of two: the determinant is exactly zero. One coordinate moved by 1 makes them (usually)
// non-degenerate, with a determinant small next to the coordinates.
template <class P>
void exact_on_degenerate_lattices() {
  Rng rng(seed<P>(4));
  Tally zero(label<P>("degenerate lattice points, translated and scaled"));
  Tally off(label<P>("lattice points moved by 1, translated and scaled"));
  constexpr long configs = 700;
  long scalings = 0;
  for (long i = 0; i < configs; ++i) {
    const Points<P> x = degenerate_lattice<P>(rng);
    const Points<P> y = off_by_one<P>(x, rng);
    for (const int s : lattice_scales) {
      Points<P> xs = x, ys = y;
      if (!scale_exactly<P>(xs, s) || !scale_exactly<P>(ys, s)) continue;
      ++scalings;
      expect_obvious<P>(zero, shuffled<P>(xs, rng), 0);
      off.check<P>(shuffled<P>(ys, rng));
    }
  }
  BOOST_TEST(scalings == configs * static_cast<long>(std::size(lattice_scales)));
  zero.finish(scalings);
  off.finish(scalings);
  BOOST_TEST(off.zeros() < off.cases());
}
GQ_TEST_EACH_PREDICATE(exact_on_degenerate_lattices)

// The same lattice shapes stretched by odd integers of up to 2^40 and translated by up to 2^51:
// many significant bits, differences from 1 to 2^52, still exactly degenerate.
template <class P>
void exact_on_wide_lattices() {
  Rng rng(seed<P>(5));
  Tally zero(label<P>("lattices stretched by odd integers, coordinates up to 2^52"));
  Tally off(label<P>("the same moved by 1"));
  for (long i = 0; i < cases_per_category; ++i) {
    const Points<P> x = wide_lattice<P>(rng);
    expect_obvious<P>(zero, shuffled<P>(x, rng), 0);
    off.check<P>(off_by_one<P>(x, rng));
  }
  zero.finish(cases_per_category);
  off.finish(cases_per_category);
  BOOST_TEST(off.zeros() < off.cases());
}
GQ_TEST_EACH_PREDICATE(exact_on_wide_lattices)

// Integer matrices of determinant 0, +-1, +-2 with entries up to 2^52 at offsets up to 2^52, as
// they are and scaled by a random power of two: the smallest nonzero determinants next to the
// largest permanents, where a certificate of exact zero (or an error bound) that is off by a factor
// would show.
template <class P>
void exact_for_determinants_of_0_1_and_2() {
  Rng rng(seed<P>(6));
  Tally t(label<P>("integer points with determinant 0, +-1 or +-2"));
  long scaled_cases = 0;
  for (long i = 0; i < cases_per_category; ++i) {
    int det = 0;
    const Points<P> x = small_determinant<P>(rng, &det);
    const int sign = (det > 0) - (det < 0);
    expect_obvious<P>(t, x, sign);
    Points<P> y = x;
    if (scale_exactly<P>(y, rng.small(-1074, 970))) {
      expect_obvious<P>(t, y, sign);
      ++scaled_cases;
    }
  }
  t.finish(cases_per_category + scaled_cases);
  BOOST_TEST(scaled_cases > cases_per_category / 2);
}

BOOST_AUTO_TEST_CASE(orient2d_exact_for_determinants_of_0_1_and_2) {
  exact_for_determinants_of_0_1_and_2<Orient2d>();
}

BOOST_AUTO_TEST_CASE(orient3d_exact_for_determinants_of_0_1_and_2) {
  exact_for_determinants_of_0_1_and_2<Orient3d>();
}

// Every ordered choice of four of the twelve lattice points on x^2 + y^2 = 25, at several scales:
// always cocircular. The centre is inside, so the sign there is the orientation of a, b, c; (5,5)
// is outside, giving the opposite sign.
BOOST_AUTO_TEST_CASE(incircle_zero_for_every_quadruple_on_the_circle_of_radius_5) {
  const auto pts = lattice_points_at<2>(25);
  BOOST_TEST(pts.size() == 12u);
  Tally on(label<Incircle>("four of the 12 lattice points of x^2+y^2=25"));
  Tally inside(label<Incircle>("three lattice points of x^2+y^2=25 and the centre or (5,5)"));
  for (const int s : {-1074, -1, 0, 1000}) {
    const auto at = [s](int v) { return std::ldexp(static_cast<double>(v), s); };
    for (std::size_t a = 0; a < pts.size(); ++a)
      for (std::size_t b = 0; b < pts.size(); ++b)
        for (std::size_t c = 0; c < pts.size(); ++c) {
          if (a == b || b == c || a == c) continue;
          const Orient2d::Points abc{at(pts[a][0]), at(pts[a][1]), at(pts[b][0]), at(pts[b][1]), at(pts[c][0]), at(pts[c][1])};
          const int orientation = Orient2d::oracle(abc);
          BOOST_TEST(orientation != 0);
          for (std::size_t d = 0; d < pts.size(); ++d) {
            if (d == a || d == b || d == c) continue;
            expect_obvious<Incircle>(on, {abc[0], abc[1], abc[2], abc[3], abc[4], abc[5], at(pts[d][0]), at(pts[d][1])}, 0);
          }
          expect_obvious<Incircle>(inside, {abc[0], abc[1], abc[2], abc[3], abc[4], abc[5], 0.0, 0.0}, orientation);
          expect_obvious<Incircle>(inside, {abc[0], abc[1], abc[2], abc[3], abc[4], abc[5], at(5), at(5)}, -orientation);
        }
  }
  on.finish(4 * 12 * 11 * 10 * 9);
  inside.finish(4 * 2 * 12 * 11 * 10);
}

// The points named in the issue, (3,4,12) on x^2 + y^2 + z^2 = 169 and its relatives.
BOOST_AUTO_TEST_CASE(insphere_zero_on_the_sphere_of_radius_13) {
  const auto pts = lattice_points_at<3>(169);
  BOOST_TEST((std::find(pts.begin(), pts.end(), std::array<int, 3>{3, 4, 12}) != pts.end()));
  Rng rng(7);
  Tally t(label<Insphere>("five lattice points of x^2+y^2+z^2=169"));
  for (int i = 0; i < 2000; ++i) {
    Insphere::Points x;
    for (int k = 0; k < 5; ++k) {
      const auto& p = pts[static_cast<std::size_t>(rng.small(0, static_cast<int>(pts.size()) - 1))];
      for (int j = 0; j < 3; ++j) coord<Insphere>(x, k, j) = std::ldexp(static_cast<double>(p[static_cast<std::size_t>(j)]), 7 * (i % 3) - 7);
    }
    expect_obvious<Insphere>(t, x, 0);
  }
  t.finish(2000);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(exact_at_extreme_scales)

// Random, nearly degenerate and lattice input scaled by 2^s for each s: ldexp may round the first two
// (they are new inputs then, judged by the oracle); the lattice cases scale exactly where they can.
template <class P>
void run_at_scales(std::uint64_t suite, const char* what, std::initializer_list<int> scales) {
  Rng rng(seed<P>(suite));
  Tally t(label<P>(what));
  Tally zero(label<P>(std::string(what) + ", degenerate lattices"));
  long expected = 0;
  for (const int s : scales) {
    BOOST_TEST_CONTEXT("scale 2^" << s) {
      // Near DBL_MAX some scaled coordinates overflow; those cases are left out (the non-finite
      // suite covers infinities).
      for (int i = 0; i < 400; ++i)
        if (const Points<P> x = scaled<P>(uniform_points<P>(rng), s); all_finite<P>(x)) t.check<P>(x);
      for (int i = 0; i < 400; ++i)
        if (const Points<P> x = scaled<P>(near_degenerate<P>(rng), s); all_finite<P>(x)) t.check<P>(x);
      for (int i = 0; i < 200; ++i) {
        Points<P> x = degenerate_lattice<P>(rng);
        Points<P> y = off_by_one<P>(x, rng);
        if (scale_exactly<P>(x, s)) expect_obvious<P>(zero, x, 0);
        if (scale_exactly<P>(y, s)) t.check<P>(y);
      }
      expected += 600;
    }
  }
  t.finish(expected);
  BOOST_TEST(t.naive_wrong() > 0);
  zero.finish(200);
}

template <class P>
void exact_at_subnormal_scale() {
  run_at_scales<P>(10, "at subnormal scales 2^-1074 ... 2^-1023",
                   {-1074, -1073, -1072, -1070, -1065, -1060, -1050, -1040, -1030, -1023});
}
GQ_TEST_EACH_PREDICATE(exact_at_subnormal_scale)

// Products (orient2d) or higher-degree terms underflow in plain double arithmetic.
template <class P>
void exact_where_products_underflow() {
  run_at_scales<P>(11, "at scales 2^-1000 ... 2^-200",
                   {-1000, -900, -800, -700, -600, -540, -520, -512, -400, -300, -250, -200});
}
GQ_TEST_EACH_PREDICATE(exact_where_products_underflow)

template <class P>
void exact_at_moderate_scales() {
  run_at_scales<P>(12, "at scales 2^-100 ... 2^100", {-100, -30, -1, 0, 1, 30, 100});
}
GQ_TEST_EACH_PREDICATE(exact_at_moderate_scales)

template <class P>
void exact_where_products_overflow() {
  run_at_scales<P>(13, "at scales 2^200 ... 2^900", {200, 250, 300, 400, 512, 520, 540, 600, 700, 800, 900});
}
GQ_TEST_EACH_PREDICATE(exact_where_products_overflow)

// Coordinates up to DBL_MAX; their differences overflow too.
template <class P>
void exact_near_dbl_max() {
  run_at_scales<P>(14, "at scales 2^960 ... 2^1023 (up to DBL_MAX)", {960, 1000, 1010, 1020, 1021, 1022, 1023});
}
GQ_TEST_EACH_PREDICATE(exact_near_dbl_max)

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(exact_on_mixed_magnitudes)

// Each coordinate one of 0, the smallest subnormals, DBL_MIN, 1e-300, 1, 1e300, DBL_MAX, ...
template <class P>
void exact_on_extreme_value_mixtures() {
  Rng rng(seed<P>(20));
  Tally t(label<P>("coordinates from {0, 2^-1074, DBL_MIN, 1e-300, 1, 1e300, DBL_MAX, ...}"));
  for (long i = 0; i < cases_per_category; ++i) {
    Points<P> x;
    for (double& v : x) v = extreme_value(rng);
    t.check<P>(x);
  }
  t.finish(cases_per_category);
  BOOST_TEST(t.zeros() > 0);
}
GQ_TEST_EACH_PREDICATE(exact_on_extreme_value_mixtures)

// Each coordinate with its own random exponent in [-1074, 1023].
template <class P>
void exact_with_random_exponents() {
  Rng rng(seed<P>(21));
  Tally t(label<P>("each coordinate at a random exponent"));
  for (long i = 0; i < cases_per_category / 2; ++i) {
    Points<P> x;
    for (double& v : x) v = random_magnitude(rng);
    t.check<P>(x);
  }
  t.finish(cases_per_category / 2);
}
GQ_TEST_EACH_PREDICATE(exact_with_random_exponents)

// Orientation: degenerate (and off-by-one) lattice points scaled per axis by independent powers of
// two in [2^-1074, 2^1000]. Positive diagonal scaling keeps the orientation's sign, so the lattice
// cases stay exactly degenerate while their coordinates span the whole exponent range, and the
// off-by-one cases keep the sign of the unscaled points.
template <class P>
void orientation_exact_with_tiny_and_huge_coordinates() {
  Rng rng(seed<P>(22));
  Tally zero(label<P>("degenerate lattices, axes scaled apart by up to 2^2074"));
  Tally off(label<P>("off-by-one lattices, axes scaled apart by up to 2^2074"));
  long wide = 0;
  for (long i = 0; i < cases_per_category / 2; ++i) {
    const Points<P> x = degenerate_lattice<P>(rng);
    const Points<P> y = off_by_one<P>(x, rng);
    std::array<int, P::dim> s;
    for (int& e : s) e = rng.small(-1074, 1000);
    Points<P> xs = x, ys = y;
    if (!scale_axes_exactly<P>(xs, s) || !scale_axes_exactly<P>(ys, s)) continue;
    if (*std::max_element(s.begin(), s.end()) - *std::min_element(s.begin(), s.end()) > 1000) ++wide;
    expect_obvious<P>(zero, xs, 0);
    const int unscaled = P::oracle(y);
    off.check<P>(ys);
    if (P::oracle(ys) != unscaled) BOOST_ERROR("oracle sign changed under diagonal scaling: " << describe<P>(ys));
  }
  zero.finish(cases_per_category / 4);
  off.finish(cases_per_category / 4);
  BOOST_TEST(wide > cases_per_category / 8);
}

BOOST_AUTO_TEST_CASE(orient2d_exact_with_tiny_and_huge_coordinates) {
  orientation_exact_with_tiny_and_huge_coordinates<Orient2d>();
  // The example: 1e300 next to 1e-300. b = -a and c = 0 are collinear; moving c is not.
  Tally t("orient2d 1e300 next to 1e-300");
  Rng rng(23);
  for (int i = 0; i < 200; ++i) {
    const double a[2] = {1e300 * rng.sign(), nudge(1e-300, rng.small(0, 50)) * rng.sign()};
    expect_obvious<Orient2d>(t, {a[0], a[1], -a[0], -a[1], 0.0, 0.0}, 0);
    t.check<Orient2d>({a[0], a[1], -a[0], -a[1], 0x1p-1074 * rng.sign(), 0x1p-1074 * rng.sign()});
    t.check<Orient2d>({a[0], a[1], -a[0], nudge(-a[1], rng.small(-2, 2)), 0.0, 0.0});
  }
  t.finish(600);
}

BOOST_AUTO_TEST_CASE(orient3d_exact_with_tiny_and_huge_coordinates) {
  orientation_exact_with_tiny_and_huge_coordinates<Orient3d>();
}

// In- tests: the circle (sphere) of radius R = 2^m through the origin with centre (R, 0[, 0]), and a
// last point (x, y[, z]) with y^2 + z^2 = 2Rx exactly. Its squared distance from the centre is
// R^2 + x^2, so it lies just outside: by x^2, which is about 2^-4000 times the other terms when
// R = 2^1000 and x = 2^-1001. The sign is then minus the orientation of the others. Moving the last
// point by a few ulps lets the oracle decide.
template <class P>
void in_test_exact_with_tiny_and_huge_coordinates() {
  Rng rng(seed<P>(24));
  Tally outside(label<P>("just outside a circle/sphere of radius 2^-1000 .. 2^1000 through 0"));
  Tally moved(label<P>("the same, last point moved by 1..3 ulps"));
  // Large |m| spreads the exponents beyond any rescaling window; small |m| with small j keeps them
  // inside it, where the determinant is still far below the double-double error bound.
  constexpr int m_choices[] = {1000, 900, 700, 500, 100, 60, 30, 8, -8, -30, -100, -500, -700, -900, -1000};
  constexpr int nm = static_cast<int>(std::size(m_choices));
  for (long i = 0; i < cases_per_category / 2; ++i) {
    const int m = m_choices[rng.small(0, nm - 1)];
    const double r = std::ldexp(1.0, m);
    // Points of the circle/sphere: the origin, (2R,0,0), (R,+-R,0), (R,0,+-R).
    std::vector<Point<P>> on;
    if constexpr (P::dim == 2) {
      on = {{0.0, 0.0}, {2 * r, 0.0}, {r, r}, {r, -r}};
    } else {
      on = {{0.0, 0.0, 0.0}, {2 * r, 0.0, 0.0}, {r, r, 0.0}, {r, -r, 0.0}, {r, 0.0, r}, {r, 0.0, -r}};
    }
    Points<P> x;
    std::vector<std::size_t> pick;
    do {
      pick.clear();
      while (pick.size() < static_cast<std::size_t>(P::count - 1)) {
        const auto k = static_cast<std::size_t>(rng.small(0, static_cast<int>(on.size()) - 1));
        if (std::find(pick.begin(), pick.end(), k) == pick.end()) pick.push_back(k);
      }
      for (int k = 0; k < P::count - 1; ++k) set_point<P>(x, k, on[pick[static_cast<std::size_t>(k)]]);
    } while (orientation_of_first<P>(x) == 0);
    const int orientation = orientation_of_first<P>(x);
    // y = k1 2^j, z = k2 2^j, x = (k1^2 + k2^2) 2^(2j-m-1): all exact, k1, k2 < 2^20.
    const std::int64_t k1 = rng.integer(1, 1 << 20), k2 = P::dim == 3 ? rng.integer(0, 1 << 20) : 0;
    const int jlo = std::max(-1074, (m + 1 - 1074 + 1) / 2 + 1), jhi = std::min(1000, (m + 1 + 980) / 2);
    const int j = i % 2 == 0 ? rng.small(jlo, jhi) : rng.small(std::max(jlo, -20), std::min(jhi, 20));
    Point<P> last;
    last[0] = std::ldexp(static_cast<double>(k1 * k1 + k2 * k2), 2 * j - m - 1);
    last[1] = rng.sign() * std::ldexp(static_cast<double>(k1), j);
    if constexpr (P::dim == 3) last[2] = rng.sign() * std::ldexp(static_cast<double>(k2), j);
    set_point<P>(x, P::count - 1, last);
    expect_obvious<P>(outside, x, -orientation);
    for (int axis = 0; axis < P::dim; ++axis) {
      Points<P> y = x;
      double& v = coord<P>(y, P::count - 1, axis);
      v = nudge(v, rng.sign() > 0 ? rng.small(1, 3) : -rng.small(1, 3));
      moved.check<P>(y);
    }
  }
  outside.finish(cases_per_category / 2);
  moved.finish(cases_per_category / 2 * P::dim);
}

BOOST_AUTO_TEST_CASE(incircle_exact_with_tiny_and_huge_coordinates) {
  in_test_exact_with_tiny_and_huge_coordinates<Incircle>();
}

BOOST_AUTO_TEST_CASE(insphere_exact_with_tiny_and_huge_coordinates) {
  in_test_exact_with_tiny_and_huge_coordinates<Insphere>();
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::test
