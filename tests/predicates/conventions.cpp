// The documented meaning of the signs, on configurations whose answer the geometry makes plain (each
// also checked against the oracle), and the documented answer 0 for NaN and infinite input.
#include "generators.hpp"

#include <iterator>
#include <numbers>

namespace gq::test {
namespace {

using Point2 = std::array<double, 2>;
using Point3 = std::array<double, 3>;

// Three points on the circle (centre, r) at increasing angles at least 0.3 rad apart: a fat
// counterclockwise triangle.
std::array<Point2, 3> counterclockwise_on_circle(Rng& rng, Point2 centre, double r) {
  const double two_pi = 2.0 * std::numbers::pi;
  const double t0 = two_pi * rng.unit();
  const double g1 = 0.3 + 2.2 * rng.unit();
  const double g2 = 0.3 + (two_pi - 0.6 - g1) * rng.unit();
  std::array<Point2, 3> p;
  const double angles[3] = {t0, t0 + g1, t0 + g1 + g2};
  for (std::size_t i = 0; i < 3; ++i) p[i] = {centre[0] + r * std::cos(angles[i]), centre[1] + r * std::sin(angles[i])};
  return p;
}

Point2 random_point2(Rng& rng, double extent) { return {extent * rng.symmetric(), extent * rng.symmetric()}; }

Orient2d::Points pack(const Point2& a, const Point2& b, const Point2& c) { return {a[0], a[1], b[0], b[1], c[0], c[1]}; }
Incircle::Points pack(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  return {a[0], a[1], b[0], b[1], c[0], c[1], d[0], d[1]};
}
Orient3d::Points pack(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  return {a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2], d[0], d[1], d[2]};
}
Insphere::Points pack(const Point3& a, const Point3& b, const Point3& c, const Point3& d, const Point3& e) {
  return {a[0], a[1], a[2], b[0], b[1], b[2], c[0], c[1], c[2], d[0], d[1], d[2], e[0], e[1], e[2]};
}

constexpr int random_configs = 2000;

}  // namespace

BOOST_AUTO_TEST_SUITE(documented_sign_conventions)

BOOST_AUTO_TEST_CASE(orient2d_positive_for_counterclockwise_points) {
  Tally t("orient2d: +1 counterclockwise, -1 clockwise, 0 collinear");
  expect_obvious<Orient2d>(t, {0, 0, 1, 0, 0, 1}, +1);
  expect_obvious<Orient2d>(t, {0, 0, 0, 1, 1, 0}, -1);
  expect_obvious<Orient2d>(t, {0, 0, 1, 1, 2, 2}, 0);
  Rng rng(101);
  for (int i = 0; i < random_configs; ++i) {
    const auto [a, b, c] = counterclockwise_on_circle(rng, random_point2(rng, 10.0), 0.01 + 10.0 * rng.unit());
    expect_obvious<Orient2d>(t, pack(a, b, c), +1);
    expect_obvious<Orient2d>(t, pack(b, c, a), +1);
    expect_obvious<Orient2d>(t, pack(b, a, c), -1);
    expect_obvious<Orient2d>(t, pack(a, c, b), -1);
  }
  t.finish(3 + 4 * random_configs);
}

BOOST_AUTO_TEST_CASE(incircle_positive_inside_counterclockwise_circle) {
  Tally t("incircle: +1 inside the circle of counterclockwise a, b, c, reversed for clockwise");
  expect_obvious<Incircle>(t, {1, 0, 0, 1, -1, 0, 0, 0}, +1);
  expect_obvious<Incircle>(t, {1, 0, 0, 1, -1, 0, 3, 3}, -1);
  expect_obvious<Incircle>(t, {1, 0, 0, 1, -1, 0, 0, -1}, 0);
  expect_obvious<Incircle>(t, {0, 1, 1, 0, -1, 0, 0, 0}, -1);
  Rng rng(102);
  for (int i = 0; i < random_configs; ++i) {
    const Point2 centre = random_point2(rng, 10.0);
    const double r = 0.01 + 10.0 * rng.unit();
    const auto [a, b, c] = counterclockwise_on_circle(rng, centre, r);
    const double theta = 2.0 * std::numbers::pi * rng.unit();
    const double near = 0.9 * rng.unit(), far = 1.1 + 3.0 * rng.unit();
    const Point2 in{centre[0] + near * r * std::cos(theta), centre[1] + near * r * std::sin(theta)};
    const Point2 out{centre[0] + far * r * std::cos(theta), centre[1] + far * r * std::sin(theta)};
    expect_obvious<Incircle>(t, pack(a, b, c, in), +1);
    expect_obvious<Incircle>(t, pack(a, b, c, out), -1);
    expect_obvious<Incircle>(t, pack(b, a, c, in), -1);
    expect_obvious<Incircle>(t, pack(b, a, c, out), +1);
  }
  t.finish(4 + 4 * random_configs);
}

BOOST_AUTO_TEST_CASE(orient3d_positive_below_counterclockwise_plane) {
  Tally t("orient3d: +1 when d is below the plane of a, b, c (counterclockwise from above)");
  expect_obvious<Orient3d>(t, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, -1}, +1);
  expect_obvious<Orient3d>(t, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}, -1);
  expect_obvious<Orient3d>(t, {0, 0, 0, 1, 0, 0, 0, 1, 0, 0.5, 0.25, 0}, 0);
  Rng rng(103);
  for (int i = 0; i < random_configs; ++i) {
    // A triangle counterclockwise in the xy-plane, lifted to the plane z = h + alpha x + beta y;
    // d sits at least 0.25 below or above that plane.
    const auto tri = counterclockwise_on_circle(rng, random_point2(rng, 2.0), 0.5 + rng.unit());
    const double h = 4.0 * rng.symmetric(), alpha = 0.5 * rng.symmetric(), beta = 0.5 * rng.symmetric();
    const auto plane = [&](double x, double y) { return h + alpha * x + beta * y; };
    std::array<Point3, 3> p;
    for (std::size_t k = 0; k < 3; ++k) p[k] = {tri[k][0], tri[k][1], plane(tri[k][0], tri[k][1])};
    const Point2 q = random_point2(rng, 3.0);
    const double delta = 0.25 + 2.0 * rng.unit();
    const Point3 below{q[0], q[1], plane(q[0], q[1]) - delta}, above{q[0], q[1], plane(q[0], q[1]) + delta};
    expect_obvious<Orient3d>(t, pack(p[0], p[1], p[2], below), +1);
    expect_obvious<Orient3d>(t, pack(p[0], p[1], p[2], above), -1);
    expect_obvious<Orient3d>(t, pack(p[1], p[0], p[2], below), -1);
    expect_obvious<Orient3d>(t, pack(p[1], p[2], p[0], above), -1);
  }
  t.finish(3 + 4 * random_configs);
}

BOOST_AUTO_TEST_CASE(insphere_positive_inside_positively_oriented_sphere) {
  Tally t("insphere: +1 inside the sphere of a, b, c, d with orient3d > 0, reversed otherwise");
  // (0,0,0), (1,0,0), (0,1,0), (0,0,-1): orient3d +1; sphere centre (1/2, 1/2, -1/2), r^2 = 3/4.
  const Point3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0}, d{0, 0, -1};
  expect_obvious<Orient3d>(t, pack(a, b, c, d), +1);
  expect_obvious<Insphere>(t, pack(a, b, c, d, {0.25, 0.25, -0.25}), +1);
  expect_obvious<Insphere>(t, pack(a, b, c, d, {5, 5, 5}), -1);
  expect_obvious<Insphere>(t, pack(a, b, c, d, {1, 1, 0}), 0);
  expect_obvious<Insphere>(t, pack(b, a, c, d, {0.25, 0.25, -0.25}), -1);
  Rng rng(104);
  int made = 0;
  while (made < random_configs) {
    const Point3 centre{2.0 * rng.symmetric(), 2.0 * rng.symmetric(), 2.0 * rng.symmetric()};
    const double r = 0.1 + 4.0 * rng.unit();
    std::array<Point3, 4> p;
    for (auto& v : p) {
      const auto u = random_direction<Insphere>(rng);
      v = {centre[0] + r * u[0], centre[1] + r * u[1], centre[2] + r * u[2]};
    }
    // Fat tetrahedra only: |det| at least r^3 / 20, so that rounding the points onto the sphere
    // cannot move its circumsphere noticeably.
    Orient3d::Points tet = pack(p[0], p[1], p[2], p[3]);
    double m[9];
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j) m[3 * k + j] = p[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)] - p[3][static_cast<std::size_t>(j)];
    if (std::fabs(naive_det(m, 3)) < r * r * r / 20.0) continue;
    if (Orient3d::oracle(tet) < 0) std::swap(p[0], p[1]);
    tet = pack(p[0], p[1], p[2], p[3]);
    expect_obvious<Orient3d>(t, tet, +1);
    const auto u = random_direction<Insphere>(rng);
    const double near = 0.9 * rng.unit(), far = 1.1 + 3.0 * rng.unit();
    const Point3 in{centre[0] + near * r * u[0], centre[1] + near * r * u[1], centre[2] + near * r * u[2]};
    const Point3 out{centre[0] + far * r * u[0], centre[1] + far * r * u[1], centre[2] + far * r * u[2]};
    expect_obvious<Insphere>(t, pack(p[0], p[1], p[2], p[3], in), +1);
    expect_obvious<Insphere>(t, pack(p[0], p[1], p[2], p[3], out), -1);
    expect_obvious<Insphere>(t, pack(p[1], p[0], p[2], p[3], in), -1);
    expect_obvious<Insphere>(t, pack(p[1], p[0], p[2], p[3], out), +1);
    ++made;
  }
  t.finish(5 + 5 * random_configs);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(nonfinite_input_gives_zero)

// NaN (quiet, negative, signalling) or +-Inf in any one position, in pairs of opposite infinities,
// and everywhere, over base cases from every family: the answer is 0, and it comes back (a hang
// would hit the CTest timeout).
template <class P>
void nonfinite_coordinate_gives_zero() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  const double bad[] = {std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::quiet_NaN(),
                        std::numeric_limits<double>::signaling_NaN(), inf, -inf};
  Rng rng(P::size);
  Tally t(std::string(P::name) + " with a NaN or infinite coordinate");
  long expected = 0;
  for (int i = 0; i < 60; ++i) {
    Points<P> base;
    switch (i % 6) {
      case 0: base.fill(0.0); break;
      case 1: base = uniform_points<P>(rng); break;
      case 2: base = degenerate_lattice<P>(rng); break;
      case 3: base = near_degenerate<P>(rng); break;
      case 4: base.fill(rng.sign() * DBL_MAX); break;
      default:
        for (double& v : base) v = extreme_value(rng);
    }
    for (std::size_t pos = 0; pos < base.size(); ++pos)
      for (const double b : bad) {
        Points<P> x = base;
        x[pos] = b;
        t.expect<P>(x, 0);
        ++expected;
      }
    Points<P> x = base;
    x[static_cast<std::size_t>(rng.small(0, static_cast<int>(P::size) - 1))] = inf;
    x[static_cast<std::size_t>(rng.small(0, static_cast<int>(P::size) - 1))] = -inf;
    t.expect<P>(x, 0);
    for (const double b : bad) {
      x.fill(b);
      t.expect<P>(x, 0);
    }
    expected += 1 + static_cast<long>(std::size(bad));
  }
  t.finish(expected);
}
GQ_TEST_EACH_PREDICATE(nonfinite_coordinate_gives_zero)

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::test
