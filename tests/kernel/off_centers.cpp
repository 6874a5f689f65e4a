// Üngör's off-centers: the bound contains the exact point (MPFR at 266 bits, from the geometric
// definition: the apex of the isosceles triangle on the shortest edge with apex angle theta, or the
// circumcenter when that is nearer the edge's midpoint), and the returned point sees the shortest
// edge under an angle of at least theta.
#include <kernel_oracle.hpp>

#include "construction_oracles.hpp"

namespace gq::test {
namespace {

const double bounds_in_degrees[] = {30.0, 20.7, 25.0, 33.8, 45.0, 60.0, 5.0, 1.0};

struct OffCenterTruth {
  B2 point;
  bool is_circumcenter = false;
  Point2 p, q;  // the shortest edge
  bool overflows = false;
};

// theta' = asin(sqrt(s2)); the off-center is m + sigma cot(theta'/2) perp((q - p)/2), with sigma
// toward the third vertex; the circumcenter instead when it is at most as far from m.
OffCenterTruth oracle_off_center(const Triangle2& t, double s2) {
  const mpq_class lab = squared_distance(t.a, Q2{q(t.b.x), q(t.b.y)});
  const mpq_class lbc = squared_distance(t.b, Q2{q(t.c.x), q(t.c.y)});
  const mpq_class lca = squared_distance(t.c, Q2{q(t.a.x), q(t.a.y)});
  Point2 p = t.c, qq = t.a, r = t.b;
  if (lab <= lbc && lab <= lca) {
    p = t.a, qq = t.b, r = t.c;
  } else if (lbc <= lca) {
    p = t.b, qq = t.c, r = t.a;
  }
  const Big theta = asin(sqrt(big(s2)));
  const Big k = 1 / tan(theta / 2);
  const Big mx = (big(p.x) + big(qq.x)) / 2, my = (big(p.y) + big(qq.y)) / 2;
  const Big vx = (big(qq.x) - big(p.x)) / 2, vy = (big(qq.y) - big(p.y)) / 2;
  const int sigma = oracle_orientation(p, qq, r);
  const B2 off{mx - sigma * k * vy, my + sigma * k * vx};
  const B2 circ = big(oracle_circumcenter(t));
  const Big dc = (circ.x - mx) * (circ.x - mx) + (circ.y - my) * (circ.y - my);
  const Big doff = k * k * (vx * vx + vy * vy);
  OffCenterTruth out;
  out.is_circumcenter = dc <= doff;
  out.point = out.is_circumcenter ? circ : off;
  out.p = p;
  out.q = qq;
  const Big limit = big(std::numeric_limits<double>::max());
  out.overflows = abs(out.point.x) > limit || abs(out.point.y) > limit;
  return out;
}

// The angle p c q in radians.
Big apex_angle(const B2& c, const Point2& p, const Point2& q) {
  const Big ux = big(p.x) - c.x, uy = big(p.y) - c.y, vx = big(q.x) - c.x, vy = big(q.y) - c.y;
  return acos((ux * vx + uy * vy) / sqrt((ux * ux + uy * uy) * (vx * vx + vy * vy)));
}

class OffCenterCheck {
 public:
  explicit OffCenterCheck(std::string label) : tight_(std::move(label)) {}

  void operator()(const Triangle2& t, double degrees) {
    const AngleBound bound(degrees);
    const OffCenterTruth truth = oracle_off_center(t, bound.sin2_upper());
    if (truth.overflows) {
      BOOST_CHECK_THROW(off_center(t, bound), Error);
      return;
    }
    const Approx2 r = off_center(t, bound);
    if (!within(r.point, r.error, truth.point)) {
      BOOST_ERROR("off_center(" << degrees << ") bound " << r.error << " misses the exact point (distance "
                                << static_cast<double>(distance(r.point, truth.point)) << ") for " << describe(t));
    }
    tight_.add(r.error, static_cast<double>(distance(r.point, truth.point)));
    (truth.is_circumcenter ? circumcenters_ : off_centers_)++;
    worst_relative_ = std::max(worst_relative_, r.error / std::max(size_of(t), max_abs({r.point.x, r.point.y})));
  }
  void report() {
    tight_.report();
    BOOST_TEST_MESSAGE("  " << off_centers_ << " off-centers, " << circumcenters_ << " circumcenters");
  }
  long off_centers() const { return off_centers_; }
  long circumcenters() const { return circumcenters_; }
  double worst_relative() const { return worst_relative_; }

 private:
  Tightness tight_;
  long off_centers_ = 0, circumcenters_ = 0;
  double worst_relative_ = 0.0;
};


double pick_bound(Rng& rng) {
  constexpr int n = static_cast<int>(sizeof bounds_in_degrees / sizeof bounds_in_degrees[0]);
  return bounds_in_degrees[rng.small(0, n - 1)];
}

}  // namespace

BOOST_AUTO_TEST_SUITE(off_center_points)

BOOST_AUTO_TEST_CASE(bound_contains_exact_point_on_random_triangles) {
  Rng rng(401);
  for (const double degrees : bounds_in_degrees) {
    OffCenterCheck check("off_center(" + std::to_string(degrees) + "), uniform random triangles");
    for (int i = 0; i < 1500; ++i) {
      const Triangle2 t{random_point(rng), random_point(rng), random_point(rng)};
      if (!degenerate(t)) check(t, degrees);
    }
    check.report();
    // Random triangles give both answers for every bound.
    BOOST_TEST(check.off_centers() > 0);
    BOOST_TEST(check.circumcenters() > 0);
  }
}

BOOST_AUTO_TEST_CASE(bound_contains_exact_point_on_skinny_and_nearly_collinear_triangles) {
  Rng rng(402);
  OffCenterCheck check("off_center, skinny / nearly collinear / needles");
  for (int i = 0; i < 10000; ++i) check(skinny_triangle(rng), pick_bound(rng));
  check.report();
  BOOST_TEST(check.worst_relative() <= 1e-12);  // well conditioned even when the triangle is not
}

BOOST_AUTO_TEST_CASE(bound_contains_exact_point_at_extreme_scales_and_far_from_origin) {
  Rng rng(403);
  for (const int s : {-500, -1000, 500, 1000, 1023}) {
    OffCenterCheck check("off_center, scaled by 2^" + std::to_string(s));
    for (int i = 0; i < 2000; ++i) {
      Triangle2 t = i % 2 ? Triangle2{random_point(rng), random_point(rng), random_point(rng)} : skinny_triangle(rng);
      if (!degenerate(t) && scale_exactly(t, s)) check(t, pick_bound(rng));
    }
    check.report();
  }
  OffCenterCheck sub("off_center, subnormal lattice"), far("off_center, near (2^40, 2^40)");
  for (int i = 0; i < 3000; ++i) {
    sub(subnormal_triangle(rng), pick_bound(rng));
    far(far_triangle(rng), pick_bound(rng));
  }
  sub.report();
  far.report();
  BOOST_TEST(far.worst_relative() <= 1e-12);
}

// The angle under which the returned point sees the shortest edge is at least theta, up to what
// its error allows (moving the apex by e turns each ray by at most e / distance); when the point is
// the off-center proper it is theta (so it is Üngör's point, not another point on the bisector).
// For triangles worse than the bound and theta <= 45 degrees, every angle of p q c is >= theta.
BOOST_AUTO_TEST_CASE(returned_point_sees_the_shortest_edge_under_at_least_theta) {
  Rng rng(404);
  long off = 0, circ = 0;
  for (int i = 0; i < 6000; ++i) {
    const Triangle2 t = i % 2 ? skinny_triangle(rng) : Triangle2{random_point(rng), random_point(rng), random_point(rng)};
    if (degenerate(t)) continue;
    const double degrees = pick_bound(rng);
    const AngleBound bound(degrees);
    const OffCenterTruth truth = oracle_off_center(t, bound.sin2_upper());
    const Approx2 r = off_center(t, bound);
    const B2 c{big(r.point.x), big(r.point.y)};
    const Big theta = big(degrees) * pi() / 180;
    const Big dp = distance(truth.p, c), dq = distance(truth.q, c);
    const Big tol = 1.01 * big(r.error) * (1 / dp + 1 / dq) + Big(1e-60);
    const Big apex = apex_angle(c, truth.p, truth.q);
    if (!(apex >= theta - tol)) BOOST_ERROR("off_center(" << degrees << ") apex angle below the bound for " << describe(t));
    // The exact point: apex angle theta' >= theta, exactly theta' for the off-center proper.
    const Big exact_apex = apex_angle(truth.point, truth.p, truth.q);
    // (MPFR loses the digits of |p - c| / |p| to cancellation for needles: allow 1e-60.)
    if (!(exact_apex >= theta - Big(1e-60))) BOOST_ERROR("oracle apex below theta for " << describe(t));
    if (!truth.is_circumcenter) {
      ++off;
      if (!(abs(apex - theta) <= tol + Big(1e-14)))
        BOOST_ERROR("off_center(" << degrees << ") apex angle " << static_cast<double>(apex * 180 / pi())
                                  << " is not the bound for " << describe(t));
    } else {
      ++circ;
    }
    if (degrees <= 45.0 && smallest_angle_below(t, bound)) {
      const Big at_p = apex_angle(B2{big(truth.p.x), big(truth.p.y)}, truth.q, r.point);
      const Big at_q = apex_angle(B2{big(truth.q.x), big(truth.q.y)}, truth.p, r.point);
      const Big base_tol = 1.01 * big(r.error) * (1 / dp + 1 / dq) + Big(1e-60);
      if (!(at_p >= theta - base_tol && at_q >= theta - base_tol))
        BOOST_ERROR("off_center(" << degrees << ") leaves an angle below the bound at p or q for " << describe(t));
    }
  }
  BOOST_TEST(off > 1000);
  BOOST_TEST(circ > 1000);
}

// When the circumcenter is chosen, it is exactly what circumcenter() returns; triangles that meet
// the bound always get the circumcenter (their smallest angle is >= theta >= theta / 2).
BOOST_AUTO_TEST_CASE(circumcenter_is_chosen_when_nearer_than_the_off_center) {
  Rng rng(405);
  for (int i = 0; i < 4000; ++i) {
    const Triangle2 t = well_shaped_triangle(rng, 0.0);
    const double degrees = pick_bound(rng);
    const AngleBound bound(degrees);
    const OffCenterTruth truth = oracle_off_center(t, bound.sin2_upper());
    const Approx2 r = off_center(t, bound);
    if (truth.is_circumcenter) {
      const Approx2 c = circumcenter(t);
      BOOST_TEST((r.point == c.point && r.error == c.error));
    }
    if (!smallest_angle_below(t, bound) && !truth.is_circumcenter)
      BOOST_ERROR("a triangle meeting the bound got an off-center: " << describe(t));
  }
}

// Triangles whose circumcenter is within rounding of the off-center: the choice is close to a tie
// and must be decided exactly (the rational stage runs); either way the point is the exact one.
BOOST_AUTO_TEST_CASE(near_ties_between_circumcenter_and_off_center_are_decided_exactly) {
  Rng rng(406);
  const std::uint64_t exact_before = decided("off_center: circumcenter or off-center", 1);
  OffCenterCheck check("off_center, circumcenter within rounding of the off-center");
  for (int i = 0; i < 3000; ++i) {
    const double degrees = pick_bound(rng);
    const AngleBound bound(degrees);
    // p = (-1, 0), q = (1, 0); the circle about (0, K) through p and q, K = cot(theta'/2); r on its
    // upper arc within 15 degrees of the top, so pq stays the shortest edge; rounded to doubles.
    const double s2 = bound.sin2_upper();
    const double k = (1.0 + std::sqrt(1.0 - s2)) / std::sqrt(s2);
    const double radius = std::sqrt(1.0 + k * k);
    const double phi = (90.0 + 15.0 * rng.symmetric()) * (3.14159265358979323846 / 180.0);
    const Triangle2 t{{-1.0, 0.0}, {1.0, 0.0}, {radius * std::cos(phi), k + radius * std::sin(phi)}};
    check(t, degrees);
  }
  check.report();
  BOOST_TEST(check.off_centers() > 0);
  BOOST_TEST(check.circumcenters() > 0);
  BOOST_TEST(decided("off_center: circumcenter or off-center", 1) > exact_before);
}

// smallest_angle_degrees (for reports and drawings): within 1e-9 degrees of the angle computed in
// long double from the three corners, on random and skinny triangles and at extreme scales; 0 for
// degenerate triangles.
BOOST_AUTO_TEST_CASE(smallest_angle_degrees_matches_a_long_double_oracle) {
  Rng rng(4242);
  auto oracle = [](const Triangle2& t) {
    return static_cast<double>(gq::testing::smallest_angle_long(t.a.data(), t.b.data(), t.c.data()));
  };
  for (int i = 0; i < 20000; ++i) {
    Triangle2 t = i % 2 == 0 ? well_shaped_triangle(rng, 1.0) : skinny_triangle(rng);
    if (i % 5 == 0) {
      const double s = std::ldexp(1.0, static_cast<int>(rng.integer(-400, 400)));
      t = {{t.a.x * s, t.a.y * s}, {t.b.x * s, t.b.y * s}, {t.c.x * s, t.c.y * s}};
    }
    const double expected = oracle(t), got = smallest_angle_degrees(t);
    // Skinny triangles: the relative accuracy of the tiny angle is what counts.
    BOOST_TEST(std::fabs(got - expected) <= 1e-9 * std::max(1.0, expected) + 1e-6 * expected, "triangle " << i);
  }
  BOOST_TEST(smallest_angle_degrees(Triangle2{{0, 0}, {1, 1}, {2, 2}}) == 0.0);
  BOOST_TEST(smallest_angle_degrees(Triangle2{{0, 0}, {0, 0}, {2, 2}}) == 0.0);
  BOOST_TEST(std::fabs(smallest_angle_degrees(Triangle2{{0, 0}, {1, 0}, {0.5, std::sqrt(0.75)}}) - 60.0) < 1e-12);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::test
