// Segment constructions: crossings (exact, and rounded with their error), split points at
// fractions, splits at distance 2^k and the concentric-shell exponent, each against an independent
// oracle (rationals, or MPFR for the irrational split at 2^k), at every scale.
#include "construction_oracles.hpp"

#include <gq/kernel/exact_point.hpp>

#include <climits>

namespace gq::test {
namespace {

const double dmax = std::numeric_limits<double>::max();
const double tiny = std::numeric_limits<double>::denorm_min();

// Half an ulp of x, the largest error of rounding to nearest at x (for |x| in the normal range, and
// 2^-1075 below it).
double half_ulp(double x) {
  const double a = std::fabs(x);
  if (a < 0x1p-1022) return tiny;  // 2^-1075 is not a double; an ulp bounds it
  return (std::nextafter(a, std::numeric_limits<double>::infinity()) - a) / 2.0;
}

bool scale_exactly(Segment2& s, int e) {
  const Segment2 u = scaled(s, e);
  const double in[4] = {s.a.x, s.a.y, s.b.x, s.b.y}, out[4] = {u.a.x, u.a.y, u.b.x, u.b.y};
  for (int i = 0; i < 4; ++i)
    if (!std::isfinite(out[i]) || std::ldexp(out[i], -e) != in[i]) return false;
  s = u;
  return true;
}

// A segment through m (rounded) at a direction near that of s, so it crosses s at a small angle.
Segment2 nearly_parallel(const Segment2& s, Rng& rng) {
  const double eps = std::pow(10.0, -rng.small(3, 15));
  const Point2 m{0.5 * (s.a.x + s.b.x), 0.5 * (s.a.y + s.b.y)};
  const double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  return {{m.x - dx - eps * dy, m.y - dy + eps * dx}, {m.x + dx + eps * dy, m.y + dy - eps * dx}};
}

// Checks a segment pair: a crossing must equal the oracle exactly and lie on both lines
// (orientation on PointRef2, which exercises the constructed-point predicates), and the rounded
// crossing must be within its bound and within half an ulp per coordinate. Returns the relation.
SegmentRelation check_pair(const Segment2& s, const Segment2& t, Tightness& tight) {
  const SegmentContact c = classify(s, t);
  const std::optional<ExactPoint2> x = intersection_exact(s, t);
  const std::optional<Approx2> r = intersection(s, t);
  const bool expect = c.relation == SegmentRelation::proper_crossing || c.relation == SegmentRelation::endpoint_interior;
  if (x.has_value() != expect || r.has_value() != expect) {
    BOOST_ERROR("intersection presence wrong for " << describe(s) << " / " << describe(t));
    return c.relation;
  }
  if (!expect) return c.relation;
  // Independent check of the relation for crossings: opposite strict sides both ways.
  if (c.relation == SegmentRelation::proper_crossing &&
      !(oracle_orientation(s.a, s.b, t.a) * oracle_orientation(s.a, s.b, t.b) < 0 &&
        oracle_orientation(t.a, t.b, s.a) * oracle_orientation(t.a, t.b, s.b) < 0))
    BOOST_ERROR("classify calls a non-crossing proper: " << describe(s) << " / " << describe(t));
  const Q2 e = oracle_line_crossing(s, t);
  if (!equal(*x, e)) BOOST_ERROR("intersection_exact differs from the oracle for " << describe(s) << " / " << describe(t));
  if (orientation(PointRef2(s.a), PointRef2(s.b), PointRef2(*x)) != Sign::zero ||
      orientation(PointRef2(t.a), PointRef2(t.b), PointRef2(*x)) != Sign::zero)
    BOOST_ERROR("intersection_exact is not on both lines for " << describe(s) << " / " << describe(t));
  if (!within(r->point, r->error, e))
    BOOST_ERROR("intersection bound " << r->error << " misses the exact crossing for " << describe(s) << " / " << describe(t));
  if (r->point != x->rounded()) BOOST_ERROR("intersection is not the rounded exact crossing");
  // At most half an ulp per coordinate, and the bound no larger than that (plus its own rounding).
  if (!(r->error <= 1.0000001 * std::hypot(half_ulp(r->point.x), half_ulp(r->point.y)) + 2 * tiny))
    BOOST_ERROR("intersection bound " << r->error << " exceeds half an ulp per coordinate");
  tight.add(r->error, true_error(r->point, e));
  return c.relation;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(segment_intersection)

BOOST_AUTO_TEST_CASE(crossings_are_exact_on_random_and_nearly_parallel_segments) {
  Rng rng(501);
  Tightness random("intersection, random segments"), parallel("intersection, nearly parallel");
  long crossings = 0;
  for (int i = 0; i < 20000; ++i) {
    const Segment2 s{random_point(rng), random_point(rng)}, t{random_point(rng), random_point(rng)};
    if (check_pair(s, t, random) == SegmentRelation::proper_crossing) ++crossings;
    if (check_pair(s, nearly_parallel(s, rng), parallel) == SegmentRelation::proper_crossing) ++crossings;
  }
  random.report();
  parallel.report();
  BOOST_TEST(crossings > 20000);
}

BOOST_AUTO_TEST_CASE(crossings_are_exact_at_extreme_scales_and_far_from_origin) {
  Rng rng(502);
  for (const int e : {-500, -1000, -1021, 500, 1000, 1022}) {
    Tightness tight("intersection, scaled by 2^" + std::to_string(e));
    long crossings = 0;
    for (int i = 0; i < 3000; ++i) {
      Segment2 s{random_point(rng), random_point(rng)}, t = i % 2 ? Segment2{random_point(rng), random_point(rng)} : nearly_parallel(s, rng);
      if (scale_exactly(s, e) && scale_exactly(t, e) && check_pair(s, t, tight) == SegmentRelation::proper_crossing)
        ++crossings;
    }
    tight.report();
    BOOST_TEST(crossings > 300);
  }
  Tightness sub("intersection, subnormal lattice");
  long sub_crossings = 0;
  for (int i = 0; i < 5000; ++i) {
    const auto p = [&] { return Point2{rng.small(-999, 999) * tiny, rng.small(-999, 999) * tiny}; };
    if (check_pair({p(), p()}, {p(), p()}, sub) == SegmentRelation::proper_crossing) ++sub_crossings;
  }
  sub.report();
  BOOST_TEST(sub_crossings > 300);
  Tightness far("intersection, near (2^40, 2^40)");
  for (int i = 0; i < 5000; ++i) {
    const Point2 o{0x1p40 * (1.0 + rng.unit()), 0x1p40 * (1.0 + rng.unit())};
    const auto near = [&] {
      const Point2 d = random_point(rng);
      return Point2{o.x + d.x, o.y + d.y};
    };
    check_pair({near(), near()}, {near(), near()}, far);
  }
  far.report();
}

// An endpoint of one segment in the interior of the other: the crossing is that endpoint, exactly.
BOOST_AUTO_TEST_CASE(endpoint_in_interior_gives_that_endpoint) {
  Rng rng(503);
  Tightness tight("intersection, T-junctions");
  for (int i = 0; i < 5000; ++i) {
    // s from a lattice point over 2m steps of (dx, dy); its lattice point after m steps is interior.
    const int m = rng.small(1, 50), dx = rng.small(-20, 20), dy = rng.small(-20, 20);
    if (dx == 0 && dy == 0) continue;
    const Point2 a{static_cast<double>(rng.small(-100, 100)), static_cast<double>(rng.small(-100, 100))};
    const Point2 mid{a.x + m * dx, a.y + m * dy};
    Segment2 s{a, {a.x + 2 * m * dx, a.y + 2 * m * dy}};
    Segment2 t{mid, {mid.x + rng.small(-50, 50), mid.y + rng.small(-50, 50)}};
    if (t.a == t.b || oracle_orientation(s.a, s.b, t.b) == 0) continue;
    const int e = rng.small(-1000, 1000);
    if (!scale_exactly(s, e) || !scale_exactly(t, e)) continue;
    if (i % 2) std::swap(s, t);
    if (i % 3 == 0) std::swap(t.a, t.b);
    BOOST_TEST((classify(s, t).relation == SegmentRelation::endpoint_interior));
    check_pair(s, t, tight);
    const std::optional<ExactPoint2> x = intersection_exact(s, t);
    BOOST_TEST((x && x->is_representable() && x->rounded() == scaled(mid, e)));
    const std::optional<Approx2> r = intersection(s, t);
    BOOST_TEST((r && r->error == 0.0));
  }
}

BOOST_AUTO_TEST_CASE(other_relations_give_no_point) {
  const Segment2 s{{0, 0}, {4, 0}};
  BOOST_TEST(!intersection_exact(s, {{0, 1}, {4, 1}}).has_value());    // parallel
  BOOST_TEST(!intersection_exact(s, {{5, -1}, {5, 1}}).has_value());   // disjoint
  BOOST_TEST(!intersection_exact(s, {{4, 0}, {5, 3}}).has_value());    // shared endpoint
  BOOST_TEST(!intersection_exact(s, {{2, 0}, {6, 0}}).has_value());    // collinear overlap
  BOOST_TEST(!intersection_exact(s, {{0, 0}, {4, 0}}).has_value());    // identical
  BOOST_TEST(!intersection_exact(s, {{5, 0}, {6, 0}}).has_value());    // collinear, disjoint
  BOOST_TEST(!intersection(s, {{0, 1}, {4, 1}}).has_value());
  BOOST_TEST(intersection_exact(s, {{1, -1}, {2, 1}}).has_value());    // proper: (1.5, 0)
  BOOST_TEST((intersection(s, {{1, -1}, {2, 1}})->point == Point2{1.5, 0.0}));
  // A degenerate segment (a point) inside the other: the point itself.
  const std::optional<ExactPoint2> x = intersection_exact(s, {{3, 0}, {3, 0}});
  BOOST_TEST((x && x->rounded() == Point2{3.0, 0.0}));
  // The example of the docs: (0,0)-(1,1) and (0,1)-(3,0) cross at (3/4, 3/4).
  const std::optional<ExactPoint2> y = intersection_exact({{0, 0}, {1, 1}}, {{0, 1}, {3, 0}});
  BOOST_TEST((y && y->x() == Rational(3) / 4 && y->y() == Rational(3) / 4));
  // A crossing at 1/3: not representable, half-ulp error.
  const std::optional<Approx2> z = intersection({{0, 0}, {1, 0}}, {{1.0 / 3.0 + 0.0, -1}, {1.0 / 3.0, 1}});
  BOOST_TEST((z && z->error == 0.0));  // the vertical line is at the double 1/3 exactly
  const std::optional<Approx2> w = intersection({{0, 0}, {3, 3}}, {{0, 1}, {1, 0}});  // (1/2, 1/2)
  BOOST_TEST((w && w->point == Point2{0.5, 0.5} && w->error == 0.0));
  const std::optional<Approx2> v = intersection({{0, 0}, {3, 1}}, {{1, -1}, {1, 1}});  // (1, 1/3)
  BOOST_TEST((v && v->point.y == 1.0 / 3.0 && v->error > 0.0 && v->error <= 0x1p-54));
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------

BOOST_AUTO_TEST_SUITE(split_points)

BOOST_AUTO_TEST_CASE(split_points_are_exact_rounded_at_every_scale) {
  Rng rng(601);
  const int fractions[][2] = {{1, 2}, {1, 3}, {2, 3}, {1, 4}, {3, 4}, {0, 1}, {1, 1}, {5, 7}, {0, 5}, {9, 9}};
  for (const int e : {0, -500, -1000, -1074, 500, 1000, 1023}) {
    Tightness tight("split_point, scaled by 2^" + std::to_string(e));
    for (int i = 0; i < 3000; ++i) {
      Segment2 s{random_point(rng), random_point(rng)};
      if (e == -1074) s = {{rng.small(-999, 999) * tiny, rng.small(-999, 999) * tiny}, {rng.small(-999, 999) * tiny, 0.0}};
      else if (!scale_exactly(s, e)) continue;
      int num, den;
      if (i % 2) {
        const auto& f = fractions[rng.small(0, 9)];
        num = f[0], den = f[1];
      } else {
        den = rng.small(1, 1000), num = rng.small(0, den);
      }
      const Q2 want = oracle_split(s, num, den);
      const ExactPoint2 x = split_point_exact(s, num, den);
      if (!equal(x, want)) BOOST_ERROR("split_point_exact differs from the oracle for " << describe(s));
      // On the segment: exactly on its line (constructed-point orientation) and within its box.
      if (s.a != s.b && orientation(PointRef2(s.a), PointRef2(s.b), PointRef2(x)) != Sign::zero)
        BOOST_ERROR("split_point_exact is not on the segment's line for " << describe(s));
      const Approx2 r = split_point(s, num, den);
      if (!within(r.point, r.error, want)) BOOST_ERROR("split_point bound misses the exact point for " << describe(s));
      if (r.point != x.rounded()) BOOST_ERROR("split_point is not the rounded exact point");
      if (!bounding_box(s).contains(r.point)) BOOST_ERROR("split_point leaves the segment's box for " << describe(s));
      tight.add(r.error, true_error(r.point, want));
    }
    tight.report();
  }
}

// Halves of segments whose midpoint is representable (lattice points with even sums, scaled by any
// exact power of two): the split point is that midpoint, with error 0, exactly on the segment.
BOOST_AUTO_TEST_CASE(halves_of_representable_segments_lie_exactly_on_the_segment) {
  Rng rng(602);
  for (int i = 0; i < 5000; ++i) {
    const int x0 = rng.small(-1000, 1000), y0 = rng.small(-1000, 1000);
    const int x1 = x0 + 2 * rng.small(-500, 500), y1 = y0 + 2 * rng.small(-500, 500);
    Segment2 s{{static_cast<double>(x0), static_cast<double>(y0)}, {static_cast<double>(x1), static_cast<double>(y1)}};
    const int e = rng.small(-1074, 1010);
    if (!scale_exactly(s, e)) continue;
    const Approx2 r = split_point(s, 1, 2);
    const Point2 mid = scaled(Point2{(x0 + x1) / 2.0, (y0 + y1) / 2.0}, e);
    BOOST_TEST((r.point == mid && r.error == 0.0));
    if (s.a != s.b) {
      BOOST_TEST((orientation(s.a, r.point, s.b) == Sign::zero));
      BOOST_TEST((r.point == s.a || r.point == s.b || strictly_between(s.a, r.point, s.b)));
    }
  }
  // A generic segment: when the rounded half happens to be exact, it too lies on the segment.
  long exact = 0;
  for (int i = 0; i < 5000; ++i) {
    const Segment2 s{random_point(rng), random_point(rng)};
    const Approx2 r = split_point(s, 1, 2);
    if (r.error != 0.0) continue;
    ++exact;
    BOOST_TEST(oracle_orientation(s.a, r.point, s.b) == 0);
    BOOST_TEST(strictly_between(s.a, r.point, s.b));
  }
  BOOST_TEST(exact > 100);
}

BOOST_AUTO_TEST_CASE(bad_fractions_throw) {
  const Segment2 s{{0, 0}, {1, 1}};
  BOOST_CHECK_THROW(split_point(s, 1, 0), Error);
  BOOST_CHECK_THROW(split_point(s, 0, 0), Error);
  BOOST_CHECK_THROW(split_point(s, 1, -2), Error);
  BOOST_CHECK_THROW(split_point(s, -1, 2), Error);
  BOOST_CHECK_THROW(split_point(s, 3, 2), Error);
  BOOST_CHECK_THROW(split_point_exact(s, 3, 2), Error);
  BOOST_CHECK_THROW(split_point_exact(s, 0, -1), Error);
  BOOST_CHECK_THROW(split_point_exact(s, INT_MIN, INT_MAX), Error);
  BOOST_CHECK_NO_THROW(split_point(s, INT_MAX, INT_MAX));
  BOOST_CHECK_NO_THROW(split_point(s, 0, INT_MAX));
  // A degenerate segment splits to its point.
  BOOST_TEST((split_point({{2, 3}, {2, 3}}, 1, 3).point == Point2{2, 3}));
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------

namespace {

// The exact split point a + 2^k (b - a) / |ab| in MPFR.
B2 oracle_power_split(const Segment2& s, int k) {
  const mpq_class dx = q(s.b.x) - q(s.a.x), dy = q(s.b.y) - q(s.a.y);
  const Big len = sqrt(big(mpq_class(dx * dx + dy * dy)));
  const Big f = ldexp(Big(1), k) / len;
  return {big(s.a.x) + f * big(dx), big(s.a.y) + f * big(dy)};
}

// The k with |ab| / 3 < 2^k <= 2 |ab| / 3, by scanning around a double estimate; exactly one k in
// the scanned range must qualify.
int oracle_shell_exponent(const Segment2& s) {
  const mpq_class dx = q(s.b.x) - q(s.a.x), dy = q(s.b.y) - q(s.a.y);
  const mpq_class l2 = dx * dx + dy * dy;
  const Big est = log2(big(l2)) / 2 + log2(Big(2) / 3);
  const int k0 = static_cast<int>(std::floor(static_cast<double>(est)));
  int found = INT_MIN, count = 0;
  for (int k = k0 - 4; k <= k0 + 4; ++k) {
    mpq_class p4 = 9;
    if (2 * k >= 0) mpq_mul_2exp(p4.get_mpq_t(), p4.get_mpq_t(), static_cast<mp_bitcnt_t>(2 * k));
    else mpq_div_2exp(p4.get_mpq_t(), p4.get_mpq_t(), static_cast<mp_bitcnt_t>(-2 * k));
    if (l2 < p4 && p4 <= 4 * l2) {
      found = k;
      ++count;
    }
  }
  BOOST_TEST(count == 1);
  return found;
}

Segment2 random_segment(Rng& rng, int category) {
  for (;;) {
    Segment2 s{random_point(rng), random_point(rng)};
    switch (category) {
      case 0: break;
      case 1: if (!scale_exactly(s, rng.small(-1000, 1000))) continue; break;
      case 2: s = {{rng.small(-999, 999) * tiny, rng.small(-999, 999) * tiny}, {rng.small(-999, 999) * tiny, rng.small(-999, 999) * tiny}}; break;
      case 3: if (!scale_exactly(s, 1023)) continue; break;  // differences may overflow
      default: {
        const Point2 o{0x1p40 * (1.0 + rng.unit()), 0x1p40 * (1.0 + rng.unit())};
        s = {{o.x + s.a.x, o.y + s.a.y}, {o.x + s.b.x, o.y + s.b.y}};
        break;
      }
    }
    if (s.a != s.b) return s;
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(power_of_two_splits)

BOOST_AUTO_TEST_CASE(bound_contains_exact_point_at_every_scale) {
  Rng rng(701);
  const char* names[] = {"random", "scaled by 2^-1000..2^1000", "subnormal", "scaled by 2^1023", "near (2^40, 2^40)"};
  for (int category = 0; category < 5; ++category) {
    Tightness tight(std::string("split_at_power_of_two, ") + names[category]);
    double worst = 0.0;
    for (int i = 0; i < 3000; ++i) {
      const Segment2 s = random_segment(rng, category);
      const int k = shell_exponent(s) - (i % 4 == 0 ? rng.small(0, 30) : 0);
      const Approx2 r = split_at_power_of_two(s, k);
      const B2 want = oracle_power_split(s, k);
      if (!within(r.point, r.error, want))
        BOOST_ERROR("split_at_power_of_two(" << k << ") bound " << r.error << " misses the exact point for " << describe(s));
      // At distance 2^k from a, within the bound.
      const Big d = distance(r.point, B2{big(s.a.x), big(s.a.y)});
      if (!(abs(d - ldexp(Big(1), k)) <= big(r.error) + slack(d))) BOOST_ERROR("split point not at distance 2^k");
      tight.add(r.error, static_cast<double>(distance(r.point, want)));
      worst = std::max(worst, r.error / max_abs({s.a.x, s.a.y, s.b.x, s.b.y}));
    }
    tight.report();
    if (category != 2) BOOST_TEST(worst <= 1e-12);
  }
}

// |ab| = 2^j exactly (axis-aligned): k = j is refused, k = j - 1 gives the exact midpoint region.
BOOST_AUTO_TEST_CASE(exactly_two_to_the_k_is_refused_and_just_below_is_accepted) {
  Rng rng(702);
  for (int i = 0; i < 2000; ++i) {
    const int j = rng.small(-1000, 1000);
    const Point2 a{std::ldexp(static_cast<double>(rng.small(-50, 50)), j), std::ldexp(static_cast<double>(rng.small(-50, 50)), j)};
    const double len = std::ldexp(1.0, j);
    const Segment2 s = i % 2 ? Segment2{a, {a.x + len, a.y}} : Segment2{a, {a.x, a.y - len}};
    BOOST_CHECK_THROW(split_at_power_of_two(s, j), Error);
    BOOST_CHECK_THROW(split_at_power_of_two(s, j + 1), Error);
    const Approx2 r = split_at_power_of_two(s, j - 1);
    const Point2 mid = i % 2 ? Point2{a.x + len / 2, a.y} : Point2{a.x, a.y - len / 2};
    const B2 want{big(mid.x), big(mid.y)};
    BOOST_TEST(within(r.point, r.error, want));
    BOOST_TEST(r.error <= 0x1p-50 * (max_abs({a.x, a.y}) + len));
    // A hair longer: 2^j is now shorter than the segment.
    const Segment2 longer = i % 2 ? Segment2{a, {std::nextafter(a.x + len, dmax), a.y}}
                                  : Segment2{a, {a.x, std::nextafter(a.y - len, -dmax)}};
    BOOST_CHECK_NO_THROW(split_at_power_of_two(longer, j));
  }
  BOOST_CHECK_THROW(split_at_power_of_two({{0, 0}, {1, 1}}, INT_MAX), Error);
  BOOST_CHECK_THROW(split_at_power_of_two({{0, 0}, {1, 1}}, 1), Error);  // 2 > sqrt(2)
  BOOST_CHECK_NO_THROW(split_at_power_of_two({{0, 0}, {1, 1}}, 0));     // 1 < sqrt(2)
  // Far below the segment's length: the offset rounds away, the bound still holds it.
  const Approx2 r = split_at_power_of_two({{1, 1}, {2, 3}}, INT_MIN);
  BOOST_TEST((r.point == Point2{1, 1} && r.error > 0.0 && r.error <= 0x1p-51));
  const Approx2 r2 = split_at_power_of_two({{1, 1}, {2, 3}}, -1200);
  BOOST_TEST(within(r2.point, r2.error, oracle_power_split({{1, 1}, {2, 3}}, -1200)));
  // The widest segment: the offset 2^1024 is beyond DBL_MAX though the point is not.
  const Segment2 wide{{-dmax, 0}, {dmax, 0}};
  const Approx2 w = split_at_power_of_two(wide, 1024);
  BOOST_TEST(within(w.point, w.error, oracle_power_split(wide, 1024)));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(shell_exponents)

BOOST_AUTO_TEST_CASE(shell_exponent_matches_the_oracle_at_every_scale) {
  Rng rng(801);
  for (int category = 0; category < 5; ++category) {
    for (int i = 0; i < 3000; ++i) {
      const Segment2 s = random_segment(rng, category);
      const int k = shell_exponent(s);
      if (k != oracle_shell_exponent(s)) BOOST_ERROR("shell_exponent wrong for " << describe(s));
      // The shell radius is shorter than the segment, so splitting there is allowed.
      BOOST_CHECK_NO_THROW(split_at_power_of_two(s, k));
    }
  }
  const Segment2 widest{{-dmax, -dmax}, {dmax, dmax}};
  BOOST_TEST(shell_exponent(widest) == oracle_shell_exponent(widest));
  const Segment2 shortest{{0, 0}, {tiny, 0}};
  BOOST_TEST(shell_exponent(shortest) == oracle_shell_exponent(shortest));
  BOOST_TEST(shell_exponent(shortest) == -1075);  // 2^-1075 in (2^-1074 / 3, 2^-1073 / 3]
}

// The interval is half-open: |ab| = 3 2^j gives 2^(j+1) = 2|ab|/3 (included), never 2^j = |ab|/3.
BOOST_AUTO_TEST_CASE(shell_interval_is_open_below_and_closed_above) {
  Rng rng(802);
  for (int i = 0; i < 2000; ++i) {
    const int j = rng.small(-1000, 1000);
    const Point2 a{std::ldexp(static_cast<double>(rng.small(-50, 50)), j), std::ldexp(static_cast<double>(rng.small(-50, 50)), j)};
    const Segment2 s{a, {a.x + std::ldexp(3.0, j), a.y}};
    BOOST_TEST(shell_exponent(s) == j + 1);
    const Segment2 shorter{a, {std::nextafter(a.x + std::ldexp(3.0, j), -dmax), a.y}};
    BOOST_TEST(shell_exponent(shorter) == j);
    const Segment2 longer{a, {std::nextafter(a.x + std::ldexp(3.0, j), dmax), a.y}};
    BOOST_TEST(shell_exponent(longer) == j + 1);
  }
  BOOST_TEST(shell_exponent({{0, 0}, {3, 4}}) == 1);    // |ab| = 5: 2 in (5/3, 10/3]
  BOOST_TEST(shell_exponent({{0, 0}, {6, 8}}) == 2);    // |ab| = 10: 4 in (10/3, 20/3]
  BOOST_TEST(shell_exponent({{0, 0}, {1.5, 0}}) == 0);  // 1 in (1/2, 1]
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::test
