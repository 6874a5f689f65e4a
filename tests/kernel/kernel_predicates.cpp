// The kernel's exact predicates, number conversions and interval arithmetic, each checked against an
// independent exact computation in GMP rationals (mpq_class) written here.
#define BOOST_TEST_MODULE gqmesh kernel predicates
#include <boost/test/unit_test.hpp>

#include <gq/kernel/exact_point.hpp>
#include <gq/kernel/interval.hpp>
#include <gq/kernel/number_types.hpp>
#include <gq/kernel/predicates.hpp>

#include <gmpxx.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "exact_oracle.hpp"
#include "kernel_oracle.hpp"
#include "test_rng.hpp"

namespace {

using gq::Point2;
using gq::Segment2;
using gq::Sign;

// The shared Rng, plus a nudge of -3..3 ulps.
class Rng : public gq::test::Rng {
 public:
  using gq::test::Rng::Rng;
  double nudge(double x) {
    const int k = small(-3, 3);
    for (int i = 0; i < std::abs(k); ++i) x = std::nextafter(x, k > 0 ? 1e308 : -1e308);
    return x;
  }
};

mpq_class q(double x) { return mpq_class(x); }
int sgn_q(const mpq_class& v) { return sgn(v); }
int si(Sign s) { return gq::to_int(s); }

int oracle_dot(const Point2& a, const Point2& b, const Point2& c) {
  return sgn_q((q(a.x) - q(b.x)) * (q(c.x) - q(b.x)) + (q(a.y) - q(b.y)) * (q(c.y) - q(b.y)));
}
int oracle_sqdist(const Point2& p, const Point2& r, const Point2& s, const Point2& t) {
  const mpq_class d1 = (q(p.x) - q(r.x)) * (q(p.x) - q(r.x)) + (q(p.y) - q(r.y)) * (q(p.y) - q(r.y));
  const mpq_class d2 = (q(s.x) - q(t.x)) * (q(s.x) - q(t.x)) + (q(s.y) - q(t.y)) * (q(s.y) - q(t.y));
  return sgn_q(d1 - d2);
}

// Points from one of several families: random, small integer grid, scaled grid, nudged.
Point2 pick(Rng& rng, int family) {
  switch (family) {
    case 0: return {rng.symmetric(), rng.symmetric()};
    case 1: return {static_cast<double>(rng.small(-3, 3)), static_cast<double>(rng.small(-3, 3))};
    case 2: return {std::ldexp(rng.small(-3, 3), -1060), std::ldexp(rng.small(-3, 3), -1060)};
    case 3: return {std::ldexp(rng.small(-3, 3), 1000), std::ldexp(rng.small(-3, 3), 1000)};
    default: return {rng.nudge(static_cast<double>(rng.small(-3, 3)) * 0.1), rng.nudge(static_cast<double>(rng.small(-3, 3)) * 0.1)};
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(kernel_predicates_match_rational_oracle)

BOOST_AUTO_TEST_CASE(orientation_and_incircle_on_points) {
  Rng rng(11);
  for (int i = 0; i < 20000; ++i) {
    const int f = i % 5;
    const Point2 a = pick(rng, f), b = pick(rng, f), c = pick(rng, f), d = pick(rng, f);
    BOOST_REQUIRE_EQUAL(si(gq::orientation(a, b, c)), gq::testing::oracle_orient2d(a.data(), b.data(), c.data()));
    BOOST_REQUIRE_EQUAL(si(gq::incircle(a, b, c, d)),
                        gq::testing::oracle_incircle(a.data(), b.data(), c.data(), d.data()));
  }
}

BOOST_AUTO_TEST_CASE(dot_sign_exact_including_right_angles) {
  Rng rng(12);
  int zeros = 0;
  for (int i = 0; i < 20000; ++i) {
    const int f = i % 5;
    Point2 a = pick(rng, f), b = pick(rng, f), c = pick(rng, f);
    if (i % 3 == 0) {  // a right angle at b, exactly, then perhaps nudged
      const double ux = c.x - b.x, uy = c.y - b.y;
      a = {b.x - uy, b.y + ux};
      if (i % 2) a.x = rng.nudge(a.x);
    }
    const int expect = oracle_dot(a, b, c);
    zeros += expect == 0;
    BOOST_REQUIRE_EQUAL(si(gq::dot_sign(a, b, c)), expect);
  }
  BOOST_TEST(zeros > 1000);
}

BOOST_AUTO_TEST_CASE(compare_squared_distance_exact_including_ties) {
  Rng rng(13);
  int ties = 0;
  for (int i = 0; i < 20000; ++i) {
    const int f = i % 5;
    Point2 p = pick(rng, f), r = pick(rng, f), s = pick(rng, f), t = pick(rng, f);
    if (i % 3 == 0) t = {s.x + (r.y - p.y), s.y - (r.x - p.x)};  // same length, rotated
    const int expect = oracle_sqdist(p, r, s, t);
    ties += expect == 0;
    BOOST_REQUIRE_EQUAL(si(gq::compare_squared_distance(p, r, s, t)), expect);
  }
  BOOST_TEST(ties > 1000);
}

BOOST_AUTO_TEST_CASE(strictly_between_and_diametral_circle) {
  Rng rng(14);
  for (int i = 0; i < 20000; ++i) {
    const int f = i % 5;
    const Point2 a = pick(rng, f), c = pick(rng, f);
    Point2 b = pick(rng, f);
    if (i % 2) b = {(a.x + c.x) / 2, (a.y + c.y) / 2};  // the midpoint, exact on these grids
    const bool collinear = gq::testing::oracle_orient2d(a.data(), b.data(), c.data()) == 0;
    const bool between = !(a == c) && !(b == a) && !(b == c) && collinear && oracle_dot(a, b, c) < 0;
    BOOST_REQUIRE_EQUAL(gq::strictly_between(a, b, c), between);
    // Closed diametral disk of ac: angle a b c >= 90 degrees.
    BOOST_REQUIRE_EQUAL(gq::in_diametral_circle(b, Segment2{a, c}), oracle_dot(a, b, c) <= 0);
  }
  // Thales: (3,4) is on the circle with diameter (-5,0)-(5,0); closed disk contains it.
  BOOST_TEST(gq::in_diametral_circle({3, 4}, Segment2{{-5, 0}, {5, 0}}));
  BOOST_TEST(!gq::in_diametral_circle({3, std::nextafter(4.0, 5.0)}, Segment2{{-5, 0}, {5, 0}}));
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------
// Segment classification against a brute-force rational oracle.

namespace {
using gq::testing::QPoint;
using Common = gq::testing::CommonPoints;
Common common_points(const Segment2& s, const Segment2& t) {
  return gq::testing::common_points(gq::testing::qpoint(s.a.data()), gq::testing::qpoint(s.b.data()),
                                    gq::testing::qpoint(t.a.data()), gq::testing::qpoint(t.b.data()));
}
}  // namespace

BOOST_AUTO_TEST_SUITE(segment_classification)

BOOST_AUTO_TEST_CASE(classify_agrees_with_rational_intersection_on_a_grid) {
  // Every pair of segments with endpoints on a 4x4 grid (degenerate ones included), twice: as is and
  // scaled by 2^-1070 (subnormal, every product underflows).
  std::vector<Point2> grid;
  for (int x = 0; x < 4; ++x)
    for (int y = 0; y < 4; ++y) grid.push_back({static_cast<double>(x), static_cast<double>(y)});
  int seen[5] = {0, 0, 0, 0, 0};
  for (const double scale : {1.0, 0x1p-1070}) {
    for (std::size_t i = 0; i < grid.size(); ++i)
      for (std::size_t j = 0; j < grid.size(); ++j)
        for (std::size_t k = 0; k < grid.size(); k += 3)
          for (std::size_t l = 0; l < grid.size(); ++l) {
            auto sc = [&](Point2 p) { return Point2{p.x * scale, p.y * scale}; };
            const Segment2 s{sc(grid[i]), sc(grid[j])}, t{sc(grid[k]), sc(grid[l])};
            const gq::SegmentContact got = gq::classify(s, t);
            const Common truth = common_points(s, t);
            seen[static_cast<int>(got.relation)]++;
            const QPoint sa{q(s.a.x), q(s.a.y)}, sb{q(s.b.x), q(s.b.y)}, ta{q(t.a.x), q(t.a.y)}, tb{q(t.b.x), q(t.b.y)};
            switch (got.relation) {
              case gq::SegmentRelation::disjoint: BOOST_REQUIRE_EQUAL(truth.count, 0); break;
              case gq::SegmentRelation::collinear_overlap: BOOST_REQUIRE_EQUAL(truth.count, 2); break;
              case gq::SegmentRelation::proper_crossing: {
                BOOST_REQUIRE_EQUAL(truth.count, 1);
                BOOST_REQUIRE(!(truth.p == sa) && !(truth.p == sb) && !(truth.p == ta) && !(truth.p == tb));
                break;
              }
              case gq::SegmentRelation::shared_endpoint: {
                BOOST_REQUIRE_EQUAL(truth.count, 1);
                const bool on_s_end = truth.p == sa || truth.p == sb, on_t_end = truth.p == ta || truth.p == tb;
                BOOST_REQUIRE(on_s_end && on_t_end);
                break;
              }
              case gq::SegmentRelation::endpoint_interior: {
                BOOST_REQUIRE_EQUAL(truth.count, 1);
                const bool on_s_end = truth.p == sa || truth.p == sb, on_t_end = truth.p == ta || truth.p == tb;
                BOOST_REQUIRE(on_s_end != on_t_end);
                break;
              }
            }
          }
  }
  for (int r = 0; r < 5; ++r) BOOST_TEST(seen[r] > 0);  // every relation occurs
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------

BOOST_AUTO_TEST_SUITE(smallest_angle)

BOOST_AUTO_TEST_CASE(thirty_degrees_is_shortest_edge_below_circumradius) {
  // Oracle: shortest^2 < R^2 = La Lb Lc / (4 D^2), i.e. 4 D^2 shortest^2 < La Lb Lc.
  Rng rng(21);
  int below = 0, above = 0;
  for (int i = 0; i < 20000; ++i) {
    const int f = i % 5;
    gq::Triangle2 t{pick(rng, f), pick(rng, f), pick(rng, f)};
    if (i % 4 == 0) {  // near 30 degrees at a: b = a + (1, 0), c = a + r(cos 30, sin 30), nudged
      const double r = 0.5 + rng.unit();
      t.b = {t.a.x + 1.0, t.a.y};
      t.c = {rng.nudge(t.a.x + r * 0.8660254037844386), rng.nudge(t.a.y + r * 0.5)};
    }
    const bool expect = gq::testing::oracle_below_30(gq::testing::qpoint(t.a.data()), gq::testing::qpoint(t.b.data()),
                                                     gq::testing::qpoint(t.c.data()));
    (expect ? below : above)++;
    BOOST_REQUIRE_EQUAL(gq::smallest_angle_below(t, gq::AngleBound(30.0)), expect);
  }
  BOOST_TEST(below > 1000);
  BOOST_TEST(above > 1000);
}

// Every bound, against the same test evaluated in rationals with the bound's own sin^2 (so the
// answer must be identical, not just safe): random, near-isosceles (the two shortest edges within
// a few ulps of each other, where a double filter could pick the wrong shortest edge), near the
// bound (an apex angle of theta, nudged), nearly degenerate and exactly degenerate triangles, at
// ordinary and extreme scales.
BOOST_AUTO_TEST_CASE(every_bound_matches_the_rational_test_exactly) {
  Rng rng(23);
  auto qd = [](double v) { return mpq_class(v); };
  for (const double deg : {20.0, 20.7, 25.0, 30.0, 33.0, 34.0, 45.0, 60.0}) {
    const gq::AngleBound bound(deg);
    const mpq_class s2 = qd(bound.sin2_upper());
    const double th = deg * 3.14159265358979323846 / 180.0;
    for (int i = 0; i < 6000; ++i) {
      gq::Triangle2 t{pick(rng, i % 5), pick(rng, i % 5), pick(rng, i % 5)};
      const int kind = i % 6;
      if (kind == 1 || kind == 2) {  // apex angle theta at a (kind 2: isosceles), nudged
        const double r1 = 0.5 + rng.unit(), r2 = kind == 2 ? r1 : 0.5 + rng.unit();
        t.b = {rng.nudge(t.a.x + r1), t.a.y};
        t.c = {rng.nudge(t.a.x + r2 * std::cos(th)), rng.nudge(t.a.y + r2 * std::sin(th))};
      } else if (kind == 3) {  // nearly degenerate: c near the line ab
        const double f = rng.unit();
        t.c = {rng.nudge(t.a.x + f * (t.b.x - t.a.x)), rng.nudge(t.a.y + f * (t.b.y - t.a.y))};
      } else if (kind == 4) {  // exactly degenerate
        t.c = {2 * t.b.x - t.a.x, 2 * t.b.y - t.a.y};
        if (!std::isfinite(t.c.x) || !std::isfinite(t.c.y)) t.c = t.b;
      }
      if (i % 7 == 0) {  // an extreme scale
        const double sc = std::ldexp(1.0, static_cast<int>(rng.integer(-600, 600)));
        t = {{t.a.x * sc, t.a.y * sc}, {t.b.x * sc, t.b.y * sc}, {t.c.x * sc, t.c.y * sc}};
        if (!std::isfinite(t.a.x + t.a.y + t.b.x + t.b.y + t.c.x + t.c.y)) continue;
      }
      const mpq_class ax = qd(t.a.x), ay = qd(t.a.y), bx = qd(t.b.x), by = qd(t.b.y), cx = qd(t.c.x), cy = qd(t.c.y);
      const mpq_class lab = (bx - ax) * (bx - ax) + (by - ay) * (by - ay), lbc = (cx - bx) * (cx - bx) + (cy - by) * (cy - by),
                      lca = (ax - cx) * (ax - cx) + (ay - cy) * (ay - cy);
      const mpq_class cross = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
      // The two edges at the vertex facing the shortest one (equal shortest edges face equal angles).
      mpq_class la = lbc, lb = lca;
      if (lbc <= lab && lbc <= lca) la = lab, lb = lca;
      else if (lca <= lab && lca <= lbc) la = lab, lb = lbc;
      const bool expect = cross == 0 || s2 * la * lb - cross * cross > 0;
      BOOST_REQUIRE_MESSAGE(gq::smallest_angle_below(t, bound) == expect,
                            "bound " << deg << ", case " << i << ": " << std::hexfloat << t.a.x << " " << t.a.y << " "
                                     << t.b.x << " " << t.b.y << " " << t.c.x << " " << t.c.y);
    }
  }
}

BOOST_AUTO_TEST_CASE(other_bounds_never_call_a_bad_triangle_good) {
  // For theta != 30, 60: if the test says "not below" then the smallest angle really is >= theta,
  // checked with sin^2 computed to high precision by a rational lower bound of sin^2(theta).
  Rng rng(22);
  for (const double deg : {20.0, 25.0, 33.0, 34.0, 45.0}) {
    const gq::AngleBound bound(deg);
    const double s = std::sin(deg * 3.14159265358979323846 / 180.0);
    const mpq_class s2_low = q(s * s * (1.0 - 1e-14));
    for (int i = 0; i < 4000; ++i) {
      gq::Triangle2 t{pick(rng, 0), pick(rng, 0), pick(rng, 0)};
      if (gq::smallest_angle_below(t, bound)) continue;
      const gq::testing::SmallestAngleSine2 s2 = gq::testing::smallest_angle_sine2(
          gq::testing::qpoint(t.a.data()), gq::testing::qpoint(t.b.data()), gq::testing::qpoint(t.c.data()));
      BOOST_REQUIRE(s2.num >= s2_low * s2.den);  // sin^2(min angle) >= sin^2(theta) > s2_low
    }
  }
  BOOST_CHECK_THROW(gq::AngleBound(0.0), gq::Error);
  BOOST_CHECK_THROW(gq::AngleBound(61.0), gq::Error);
  BOOST_CHECK_THROW(gq::AngleBound(std::nan("")), gq::Error);
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------

BOOST_AUTO_TEST_SUITE(constructed_points)

BOOST_AUTO_TEST_CASE(predicates_on_rational_points_match_oracle) {
  Rng rng(31);
  auto rational_point = [&](int f) {
    // Denominators 3, 7, 10: not representable in binary.
    const int den[3] = {3, 7, 10};
    const Point2 p = pick(rng, f % 2);
    return gq::ExactPoint2(gq::Rational(p.x) / den[rng.small(0, 2)], gq::Rational(p.y) / den[rng.small(0, 2)]);
  };
  for (int i = 0; i < 5000; ++i) {
    const gq::ExactPoint2 a = rational_point(i), b = rational_point(i), c(pick(rng, i % 2));
    gq::ExactPoint2 d = rational_point(i);
    if (i % 3 == 0) d = gq::ExactPoint2((a.x() + b.x()) / 2, (a.y() + b.y()) / 2);  // collinear with a, b
    auto mq = [](const gq::Rational& r) { return mpq_class(r.backend().data()); };
    const mpq_class ax = mq(a.x()), ay = mq(a.y()), bx = mq(b.x()), by = mq(b.y()), cx = mq(c.x()), cy = mq(c.y()),
                    dx = mq(d.x()), dy = mq(d.y());
    const int o = sgn_q((ax - dx) * (by - dy) - (ay - dy) * (bx - dx));
    BOOST_REQUIRE_EQUAL(si(gq::orientation(a, b, d)), o);
    const mpq_class adx = ax - dx, ady = ay - dy, bdx = bx - dx, bdy = by - dy, cdx = cx - dx, cdy = cy - dy;
    const int ic = sgn_q((adx * adx + ady * ady) * (bdx * cdy - cdx * bdy) + (bdx * bdx + bdy * bdy) * (cdx * ady - adx * cdy) +
                         (cdx * cdx + cdy * cdy) * (adx * bdy - bdx * ady));
    BOOST_REQUIRE_EQUAL(si(gq::incircle(a, b, c, d)), ic);
    // Mixed with a plain double point.
    const Point2 e = pick(rng, 0);
    const mpq_class ex = q(e.x), ey = q(e.y);
    BOOST_REQUIRE_EQUAL(si(gq::orientation(a, e, b)), sgn_q((ax - bx) * (ey - by) - (ay - by) * (ex - bx)));
  }
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------

BOOST_AUTO_TEST_SUITE(number_conversions_and_intervals)

BOOST_AUTO_TEST_CASE(to_double_nearest_rounds_correctly) {
  // Oracle: r is nearest iff |x - r| <= |x - r'| for both neighbours r' (ties to the even one).
  Rng rng(41);
  auto check = [](const mpq_class& x) {
    const double r = gq::to_double_nearest(gq::Rational(x.get_mpq_t()));
    BOOST_REQUIRE(std::isfinite(r));
    const mpq_class err = abs(x - q(r));
    const mpq_class eu = abs(x - q(std::nextafter(r, 1e308))), ed = abs(x - q(std::nextafter(r, -1e308)));
    BOOST_REQUIRE(err <= eu);
    BOOST_REQUIRE(err <= ed);
    if (err == eu || err == ed) {  // a tie: r must be even
      std::uint64_t bits;
      std::memcpy(&bits, &r, sizeof bits);
      BOOST_REQUIRE((bits & 1u) == 0u);
    }
    const gq::Interval iv = gq::to_interval(gq::Rational(x.get_mpq_t()));
    BOOST_REQUIRE(q(iv.lo()) <= x && x <= q(iv.hi()));
    if (!(iv.is_point() ? q(iv.lo()) == x : std::nextafter(iv.lo(), 1e308) == iv.hi()))
      BOOST_FAIL("to_interval not tightest for " << x.get_str() << ": [" << iv.lo() << ", " << iv.hi() << "]");
  };
  for (int i = 0; i < 20000; ++i) {
    const int e = rng.small(-1100, 1000);
    mpq_class x(static_cast<long>(rng.small(-1000000, 1000000)), static_cast<unsigned long>(rng.small(1, 999999)));
    x.canonicalize();
    if (e >= 0) x *= mpq_class(mpz_class(1) << static_cast<unsigned>(e)); else x /= mpq_class(mpz_class(1) << static_cast<unsigned>(-e));
    check(x);
    // Exact midpoints between neighbouring doubles: ties.
    const double d = std::ldexp(rng.symmetric(), rng.small(-1070, 1000));
    check((q(d) + q(std::nextafter(d, 1e308))) / 2);
  }
  BOOST_TEST(std::isinf(gq::to_double_nearest(gq::Rational(q(1e308).get_mpq_t()) * 10)));
}

BOOST_AUTO_TEST_CASE(interval_operations_enclose_exact_results) {
  Rng rng(42);
  for (int i = 0; i < 20000; ++i) {
    auto pick_iv = [&] {
      const double a = std::ldexp(rng.symmetric(), rng.small(-1074, 60));
      const double b = (i % 3 == 0) ? a : a + std::ldexp(rng.unit(), rng.small(-1074, 60));
      return gq::Interval(std::fmin(a, b), std::fmax(a, b));
    };
    const gq::Interval x = pick_iv(), y = pick_iv();
    const gq::Interval s = x + y, d = x - y, p = x * y;
    // lo <= v <= hi, where an infinite bound holds trivially.
    auto holds = [](const gq::Interval& iv, const mpq_class& v) {
      return (!std::isfinite(iv.lo()) || q(iv.lo()) <= v) && (!std::isfinite(iv.hi()) || v <= q(iv.hi()));
    };
    for (const double u : {x.lo(), x.hi()})
      for (const double v : {y.lo(), y.hi()}) {
        BOOST_REQUIRE(holds(s, q(u) + q(v)));
        BOOST_REQUIRE(holds(d, q(u) - q(v)));
        BOOST_REQUIRE(holds(p, q(u) * q(v)));
        if (!(y.lo() <= 0.0 && y.hi() >= 0.0)) BOOST_REQUIRE(holds(x / y, q(u) / q(v)));
      }
    if (x.lo() >= 0.0) {  // sqrt: lo^2 <= x.lo and x.hi <= hi^2
      const gq::Interval r = sqrt(x);
      BOOST_REQUIRE(q(r.lo()) * q(r.lo()) <= q(x.lo()));
      BOOST_REQUIRE(q(x.hi()) <= q(r.hi()) * q(r.hi()));
    }
  }
  // Point sums that are representable stay exact points; their sign is certain.
  BOOST_TEST((gq::Interval(0.5) + gq::Interval(0.25)).is_point());
  BOOST_TEST((gq::Interval(1.0) - gq::Interval(1.0)).sign() == gq::UncertainSign::zero);
  BOOST_TEST((gq::Interval(1.0) + gq::Interval(0x1p-60)).sign() == gq::UncertainSign::positive);
  BOOST_TEST(gq::Interval(-1.0, 1.0).sign() == gq::UncertainSign::uncertain);
  BOOST_TEST((gq::Interval(1e308) + gq::Interval(1e308)).hi() == std::numeric_limits<double>::infinity());
  BOOST_TEST((gq::Interval(1e308) + gq::Interval(1e308)).lo() == std::numeric_limits<double>::max());
}

BOOST_AUTO_TEST_SUITE_END()
