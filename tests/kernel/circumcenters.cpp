// Circumcenters and circumradii, in the plane and in space: the bound contains the exact value
// (rational oracle for the centers, MPFR and exact squares for the radii) on random, skinny, nearly
// collinear, tiny, huge, subnormal and far-translated triangles; the exact circumcenter is
// equidistant from the vertices; the bounds are tight on well-shaped triangles.
#include "construction_oracles.hpp"

namespace gq::test {
namespace {

// The overflow threshold: rationals at least this large round to infinity.
const mpq_class& overflow_threshold() {
  static const mpq_class t = q(std::numeric_limits<double>::max()) + q(0x1p970);
  return t;
}
bool overflows(const mpq_class& x) { return abs(x) >= overflow_threshold(); }

// 2D circumcenter: circumcenter() within its bound of the oracle, circumcenter_exact() equal to it,
// or both throwing when the exact center overflows.
class CenterCheck {
 public:
  explicit CenterCheck(std::string label) : tight_(std::move(label)) {}
  void operator()(const Triangle2& t) {
    const Q2 e = oracle_circumcenter(t);
    const ExactPoint2 x = circumcenter_exact(t);
    if (!equal(x, e)) BOOST_ERROR("circumcenter_exact differs from the oracle for " << describe(t));
    if (overflows(e.x) || overflows(e.y)) {
      BOOST_CHECK_THROW(circumcenter(t), Error);
      ++overflowing_;
      return;
    }
    const Approx2 r = circumcenter(t);
    if (!within(r.point, r.error, e)) {
      BOOST_ERROR("circumcenter bound " << r.error << " does not contain the exact center (true error "
                                        << true_error(r.point, e) << ") for " << describe(t));
    }
    const double err = true_error(r.point, e);
    tight_.add(r.error, err);
    worst_relative_ = std::max(worst_relative_, r.error / std::max(size_of(t), max_abs({r.point.x, r.point.y})));
  }
  void report() { tight_.report(); }
  double worst_relative() const { return worst_relative_; }
  Tightness& tightness() { return tight_; }
  long overflowing() const { return overflowing_; }

 private:
  Tightness tight_;
  double worst_relative_ = 0.0;
  long overflowing_ = 0;
};

// 2D circumradius: the MPFR radius within the bound, and the same checked exactly with squares:
// (v - err)^2 <= R^2 <= (v + err)^2.
class RadiusCheck {
 public:
  explicit RadiusCheck(std::string label) : tight_(std::move(label)) {}
  void operator()(const Triangle2& t) {
    const Q2 e = oracle_circumcenter(t);
    const mpq_class r2 = (e.x - q(t.a.x)) * (e.x - q(t.a.x)) + (e.y - q(t.a.y)) * (e.y - q(t.a.y));
    const Big exact = sqrt(big(r2));
    if (exact > big(std::numeric_limits<double>::max())) {
      BOOST_CHECK_THROW(circumradius(t), Error);
      return;
    }
    const Approx r = circumradius(t);
    if (!within(r.value, r.error, exact))
      BOOST_ERROR("circumradius bound " << r.error << " misses the MPFR radius for " << describe(t));
    const mpq_class lo = q(r.value) - q(r.error), hi = q(r.value) + q(r.error);
    if (!((lo <= 0 || lo * lo <= r2) && r2 <= hi * hi))
      BOOST_ERROR("circumradius bound " << r.error << " misses the exact radius for " << describe(t));
    tight_.add(r.error, std::fabs(static_cast<double>(Big(big(r.value) - exact))));
  }
  void report() { tight_.report(); }

 private:
  Tightness tight_;
};


template <class Check>
void run_scales(Check& check, Rng& rng, int s, long count) {
  for (long i = 0; i < count; ++i) {
    Triangle2 t = i % 2 == 0 ? well_shaped_triangle(rng, 1.0) : skinny_triangle(rng);
    if (scale_exactly(t, s)) check(t);
  }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(circumcenter_2d)

BOOST_AUTO_TEST_CASE(bound_contains_exact_center_on_random_triangles) {
  Rng rng(101);
  CenterCheck check("circumcenter, uniform random triangles");
  for (int i = 0; i < 20000; ++i) {
    const Triangle2 t{random_point(rng), random_point(rng), random_point(rng)};
    if (!degenerate(t)) check(t);
  }
  check.report();
}

BOOST_AUTO_TEST_CASE(bound_contains_exact_center_on_skinny_and_nearly_collinear_triangles) {
  Rng rng(102);
  const std::uint64_t exact_before = decided("circumcenter", 1), fast_before = decided("circumcenter", 0);
  CenterCheck check("circumcenter, skinny / nearly collinear / needles");
  for (int i = 0; i < 20000; ++i) check(skinny_triangle(rng));
  check.report();
  // Both paths must have been taken: the interval fast path and the exact fallback.
  BOOST_TEST(decided("circumcenter", 0) > fast_before);
  BOOST_TEST(decided("circumcenter", 1) > exact_before);
  BOOST_TEST_MESSAGE("  decided by intervals " << decided("circumcenter", 0) - fast_before << ", exactly "
                                                 << decided("circumcenter", 1) - exact_before);
}

BOOST_AUTO_TEST_CASE(bound_contains_exact_center_at_tiny_and_huge_scales) {
  Rng rng(103);
  for (const int s : {-500, -1000, 500, 1000, 1020}) {
    CenterCheck check("circumcenter, scaled by 2^" + std::to_string(s));
    run_scales(check, rng, s, 4000);
    check.report();
    if (check.overflowing() > 0) BOOST_TEST_MESSAGE("  " << check.overflowing() << " centers beyond DBL_MAX threw");
  }
  CenterCheck sub("circumcenter, subnormal lattice");
  for (int i = 0; i < 4000; ++i) sub(subnormal_triangle(rng));
  sub.report();
}

BOOST_AUTO_TEST_CASE(bound_contains_exact_center_far_from_origin) {
  Rng rng(104);
  CenterCheck check("circumcenter, extent 1 near (2^40, 2^40)");
  for (int i = 0; i < 10000; ++i) check(far_triangle(rng));
  check.report();
  // The exact center is about 2^40, so rounding alone costs up to 2^-13; the bound stays near that.
  BOOST_TEST(check.worst_relative() <= 1e-12);
}

BOOST_AUTO_TEST_CASE(exact_center_is_equidistant_from_the_vertices) {
  Rng rng(105);
  for (int i = 0; i < 3000; ++i) {
    Triangle2 t = i % 3 == 0 ? skinny_triangle(rng) : well_shaped_triangle(rng, 0.0);
    if (i % 5 == 0) scale_exactly(t, rng.small(-1000, 1000));
    const Q2 c = to_q(circumcenter_exact(t));
    const mpq_class da = squared_distance(t.a, c), db = squared_distance(t.b, c), dc = squared_distance(t.c, c);
    BOOST_TEST((da == db && db == dc), "circumcenter_exact is not equidistant for " << describe(t));
  }
}

BOOST_AUTO_TEST_CASE(approximate_center_is_equidistant_within_its_bound) {
  Rng rng(106);
  for (int i = 0; i < 3000; ++i) {
    const Triangle2 t = i % 3 == 0 ? skinny_triangle(rng) : well_shaped_triangle(rng, 0.0);
    const Approx2 r = circumcenter(t);
    const B2 p{big(r.point.x), big(r.point.y)};
    const Big da = distance(t.a, p), db = distance(t.b, p), dc = distance(t.c, p);
    const Big tol = 2 * big(r.error) + slack(da);
    BOOST_TEST((abs(da - db) <= tol && abs(da - dc) <= tol && abs(db - dc) <= tol),
               "circumcenter is not equidistant within 2 * bound for " << describe(t));
  }
}

BOOST_AUTO_TEST_CASE(bound_is_tight_on_well_shaped_triangles) {
  Rng rng(107);
  CenterCheck check("circumcenter, smallest angle >= 10 degrees");
  const std::uint64_t exact_before = decided("circumcenter", 1);
  for (int i = 0; i < 10000; ++i) check(well_shaped_triangle(rng));
  check.report();
  BOOST_TEST(check.worst_relative() <= 1e-12);
  BOOST_TEST(check.tightness().median() <= 100.0);
  // Well-shaped triangles never need the exact fallback.
  BOOST_TEST(decided("circumcenter", 1) == exact_before);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(circumradius_2d)

BOOST_AUTO_TEST_CASE(bound_contains_exact_radius_on_random_and_skinny_triangles) {
  Rng rng(201);
  RadiusCheck random("circumradius, uniform random triangles"), skinny("circumradius, skinny / nearly collinear");
  for (int i = 0; i < 10000; ++i) {
    const Triangle2 t{random_point(rng), random_point(rng), random_point(rng)};
    if (!degenerate(t)) random(t);
    skinny(skinny_triangle(rng));
  }
  random.report();
  skinny.report();
}

BOOST_AUTO_TEST_CASE(bound_contains_exact_radius_at_extreme_scales_and_far_from_origin) {
  Rng rng(202);
  for (const int s : {-500, -1000, 500, 1000}) {
    RadiusCheck check("circumradius, scaled by 2^" + std::to_string(s));
    run_scales(check, rng, s, 2000);
    check.report();
  }
  RadiusCheck sub("circumradius, subnormal lattice"), far("circumradius, near (2^40, 2^40)");
  for (int i = 0; i < 2000; ++i) {
    sub(subnormal_triangle(rng));
    far(far_triangle(rng));
  }
  sub.report();
  far.report();
}

BOOST_AUTO_TEST_CASE(radius_bound_is_tight_on_well_shaped_triangles) {
  Rng rng(203);
  double worst = 0.0;
  for (int i = 0; i < 5000; ++i) {
    const Triangle2 t = well_shaped_triangle(rng);
    const Approx r = circumradius(t);
    worst = std::max(worst, r.error / r.value);
  }
  BOOST_TEST_MESSAGE("circumradius, well-shaped: largest bound / radius " << worst);
  BOOST_TEST(worst <= 1e-13);
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------

namespace {

bool degenerate(const Triangle3& t) {
  const Q3 u{q(t.b.x) - q(t.a.x), q(t.b.y) - q(t.a.y), q(t.b.z) - q(t.a.z)};
  const Q3 v{q(t.c.x) - q(t.a.x), q(t.c.y) - q(t.a.y), q(t.c.z) - q(t.a.z)};
  return u.y * v.z - u.z * v.y == 0 && u.z * v.x - u.x * v.z == 0 && u.x * v.y - u.y * v.x == 0;
}

Triangle3 skinny_triangle3(Rng& rng) {
  for (;;) {
    const Point3 a = random_point3(rng), b = random_point3(rng);
    const double f = 3.0 * rng.unit() - 1.0;
    Point3 c{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y), a.z + f * (b.z - a.z)};
    if (rng.small(0, 1)) {
      const double off = std::pow(10.0, -rng.small(2, 14));
      const Point3 d = random_point3(rng);
      c = {c.x + off * d.x, c.y + off * d.y, c.z + off * d.z};
    } else {
      double* coordinate[3] = {&c.x, &c.y, &c.z};
      double& v = *coordinate[rng.small(0, 2)];
      v = nudge(v, rng.small(1, 3) * (rng.small(0, 1) ? 1 : -1));
    }
    const Triangle3 t{a, b, c};
    if (!degenerate(t)) return t;
  }
}

class Center3Check {
 public:
  explicit Center3Check(std::string label) : center_(label + ": center"), radius_(label + ": radius") {}
  void operator()(const Triangle3& t) {
    const Q3 e = oracle_circumcenter(t);
    const Approx3 r = circumcenter(t);
    if (!within(r.point, r.error, e))
      BOOST_ERROR("3D circumcenter bound " << r.error << " misses the exact center for " << describe(t));
    center_.add(r.error, true_error(r.point, e));
    worst_relative_ = std::max(worst_relative_, r.error / max_abs({t.a.x, t.a.y, t.a.z, t.b.x, t.b.y, t.b.z, t.c.x,
                                                                   t.c.y, t.c.z, r.point.x, r.point.y, r.point.z}));
    const mpq_class dx = e.x - q(t.a.x), dy = e.y - q(t.a.y), dz = e.z - q(t.a.z);
    const mpq_class r2 = dx * dx + dy * dy + dz * dz;
    const Approx rr = circumradius(t);
    const Big exact = sqrt(big(r2));
    if (!within(rr.value, rr.error, exact))
      BOOST_ERROR("3D circumradius bound " << rr.error << " misses the MPFR radius for " << describe(t));
    radius_.add(rr.error, std::fabs(static_cast<double>(Big(big(rr.value) - exact))));
  }
  void report() {
    center_.report();
    radius_.report();
  }
  double worst_relative() const { return worst_relative_; }

 private:
  Tightness center_, radius_;
  double worst_relative_ = 0.0;
};

}  // namespace

BOOST_AUTO_TEST_SUITE(circumcenter_3d)

BOOST_AUTO_TEST_CASE(bound_contains_exact_center_and_radius_on_random_and_skinny_triangles) {
  Rng rng(301);
  Center3Check random("3D, uniform random triangles"), skinny("3D, skinny / nearly collinear");
  const std::uint64_t exact_before = decided("circumcenter (3D)", 1);
  for (int i = 0; i < 5000; ++i) {
    const Triangle3 t{random_point3(rng), random_point3(rng), random_point3(rng)};
    if (!degenerate(t)) random(t);
    skinny(skinny_triangle3(rng));
  }
  random.report();
  skinny.report();
  BOOST_TEST(decided("circumcenter (3D)", 1) > exact_before);
}

BOOST_AUTO_TEST_CASE(bound_contains_exact_center_at_extreme_scales_and_far_from_origin) {
  Rng rng(302);
  for (const int s : {-500, -1000, 500, 1000}) {
    Center3Check check("3D, scaled by 2^" + std::to_string(s));
    for (int i = 0; i < 2000; ++i) {
      // Coordinates are multiples of 2^-53 in [-1, 1), so these scalings are exact.
      const Triangle3 t = scaled(Triangle3{random_point3(rng), random_point3(rng), random_point3(rng)}, s);
      if (!degenerate(t)) check(t);
    }
    check.report();
  }
  Center3Check far("3D, extent 1 near (2^40, 2^40, 2^40)");
  for (int i = 0; i < 3000; ++i) {
    const Point3 o{0x1p40 * (1.0 + rng.unit()), 0x1p40 * (1.0 + rng.unit()), 0x1p40 * (1.0 + rng.unit())};
    const auto near = [&] {
      const Point3 d = random_point3(rng);
      return Point3{o.x + d.x, o.y + d.y, o.z + d.z};
    };
    const Triangle3 t{near(), near(), near()};
    if (!degenerate(t)) far(t);
  }
  far.report();
}

BOOST_AUTO_TEST_CASE(planar_triangles_agree_with_the_2d_circumcenter) {
  Rng rng(303);
  for (int i = 0; i < 2000; ++i) {
    const Triangle2 t = i % 2 ? well_shaped_triangle(rng, 0.0) : skinny_triangle(rng);
    const double z = rng.symmetric();
    const Triangle3 t3{{t.a.x, t.a.y, z}, {t.b.x, t.b.y, z}, {t.c.x, t.c.y, z}};
    const Q2 e = oracle_circumcenter(t);
    const Approx3 r = circumcenter(t3);
    BOOST_TEST(within(r.point, r.error, Q3{e.x, e.y, q(z)}),
               "3D circumcenter of a planar triangle misses the 2D center for " << describe(t));
  }
}

BOOST_AUTO_TEST_CASE(bound_is_tight_on_well_shaped_triangles_in_space) {
  Rng rng(304);
  Center3Check check("3D, smallest angle >= 10 degrees");
  for (int i = 0; i < 3000; ++i) {
    const Triangle2 t = well_shaped_triangle(rng);
    // A well-shaped planar triangle mapped into space by (x, y) -> (x, -y, x/2 + y/4), a linear map
    // with singular values 1 and 1.15, so its angles stay above about 8 degrees.
    const auto lift = [](const Point2& p) { return Point3{p.x, -p.y, 0.5 * p.x + 0.25 * p.y}; };
    check(Triangle3{lift(t.a), lift(t.b), lift(t.c)});
  }
  check.report();
  BOOST_TEST(check.worst_relative() <= 1e-12);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::test
