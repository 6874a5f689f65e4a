// The certified surface circumcenter (gq::surface_circumcenter) against an independent oracle in
// MPFR at 256 bits: the line of centers o + t n computed from the exact double inputs, its
// intersection with the surface solved in closed form for the sphere and the ellipsoid (a
// quadratic in t) and by Newton's method with a checked sign change for the torus (10^5 triangles
// per size class, a tenth under AddressSanitizer). For every
// certified answer the oracle's center must lie within the returned bound, every time; the
// median bound relative to the circumradius is reported. Hard cases: a tangent line, two roots
// close together, a triangle as large as the sphere, a triangle off the surface.
#define BOOST_TEST_MODULE kernel_surfaces
#include <boost/test/unit_test.hpp>

#include <gq/kernel/error.hpp>
#include <gq/kernel/expression.hpp>
#include <gq/kernel/surface.hpp>

#include <boost/multiprecision/mpfr.hpp>

#include <algorithm>
#include <cfenv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "detail/center_line.hpp"  // (kernel/src: the line of centers in doubles with its proven bounds)
#include "detail/upward.hpp"  // (kernel/src: the solvers' internal upward-rounding intervals)
#include <gq/kernel/number_types.hpp>
#include "test_rng.hpp"

namespace gq::test {
namespace {

using Big = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<80>>;  // >= 256 bits

struct BigPoint {
  Big x, y, z;
};

// o and n of the triangle in MPFR: o = a + (|c'|^2 (n x b') + |b'|^2 (c' x n)) / (2 |n|^2).
struct BigLine {
  BigPoint o, n;
};

BigPoint big(const Point3& p) { return {Big(p.x), Big(p.y), Big(p.z)}; }
BigPoint sub(const BigPoint& a, const BigPoint& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
BigPoint crossb(const BigPoint& a, const BigPoint& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
Big dotb(const BigPoint& a, const BigPoint& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

BigLine big_line(const Triangle3& t) {
  const BigPoint a = big(t.a), b = sub(big(t.b), a), c = sub(big(t.c), a);
  const BigPoint n = crossb(b, c);
  const Big n2 = dotb(n, n), b2 = dotb(b, b), c2 = dotb(c, c);
  const BigPoint nb = crossb(n, b), cn = crossb(c, n);
  const Big den = 2 * n2;
  return {{a.x + (c2 * nb.x + b2 * cn.x) / den, a.y + (c2 * nb.y + b2 * cn.y) / den, a.z + (c2 * nb.z + b2 * cn.z) / den},
          n};
}

// The roots t of A t^2 + B t + C (real ones).
std::vector<Big> quadratic_roots(const Big& A, const Big& B, const Big& C) {
  const Big disc = B * B - 4 * A * C;
  if (disc < 0) return {};
  const Big s = sqrt(disc);
  return {(-B - s) / (2 * A), (-B + s) / (2 * A)};
}

// The roots of F(o + t n) for F = sum w_i (x_i - c_i)^2 - k (the sphere and the ellipsoid).
std::vector<Big> quadric_roots(const BigLine& l, const Big w[3], const Big c[3], const Big& k) {
  const Big o[3] = {l.o.x - c[0], l.o.y - c[1], l.o.z - c[2]}, n[3] = {l.n.x, l.n.y, l.n.z};
  Big A = 0, B = 0, C = -k;
  for (int i = 0; i < 3; ++i) {
    A += w[i] * n[i] * n[i];
    B += 2 * w[i] * o[i] * n[i];
    C += w[i] * o[i] * o[i];
  }
  return quadratic_roots(A, B, C);
}

Big torus_g(const BigLine& l, const Big& t, double R, double r, Big* dg) {
  const Big x = l.o.x + t * l.n.x, y = l.o.y + t * l.n.y, z = l.o.z + t * l.n.z;
  const Big R2 = Big(R) * Big(R), r2 = Big(r) * Big(r);
  const Big s = x * x + y * y + z * z + R2 - r2;
  if (dg != nullptr) {
    const Big gx = 4 * s * x - 8 * R2 * x, gy = 4 * s * y - 8 * R2 * y, gz = 4 * s * z;
    *dg = gx * l.n.x + gy * l.n.y + gz * l.n.z;
  }
  return s * s - 4 * R2 * (x * x + y * y);
}

// The distance from the double point p to o + t n, in MPFR (as a double, rounded up a little).
double distance_to(const Point3& p, const BigLine& l, const Big& t) {
  const Big dx = Big(p.x) - (l.o.x + t * l.n.x), dy = Big(p.y) - (l.o.y + t * l.n.y), dz = Big(p.z) - (l.o.z + t * l.n.z);
  return static_cast<double>(sqrt(dx * dx + dy * dy + dz * dz));
}

Point3 on_sphere(double theta, double phi, double r = 1) {
  return {r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi), r * std::cos(theta)};
}

double smallest_angle_degrees(const Triangle3& t) {
  const Vector3 e[3] = {t.b - t.a, t.c - t.b, t.a - t.c};
  double best = 180;
  for (int i = 0; i < 3; ++i) {
    const Vector3 u = e[i], w = -1.0 * e[(i + 2) % 3];  // the two edges at vertex i
    best = std::min(best, std::atan2(length(cross(u, w)), dot(u, w)) * 180 / std::numbers::pi);
  }
  return best;
}

// For the quadrics: no_root means no oracle root within range, several_roots two of them (a root
// within 1e-9 of the range's end may go either way).
bool status_agrees(const Triangle3& t, const SurfaceCenter& c, const std::vector<Big>& roots, const BigLine& l) {
  const Big n = sqrt(dotb(l.n, l.n));
  const Big R = sqrt(dotb(sub(l.o, big(t.a)), sub(l.o, big(t.a))));
  int in = 0, edge = 0;
  for (const Big& r : roots) {
    const Big d = abs(r) * n;
    if (d <= R * (1 - Big(1e-9))) ++in;
    else if (d <= R * (1 + Big(1e-9))) ++edge;
  }
  if (c.status == CenterStatus::no_root) return in == 0;
  if (c.status == CenterStatus::several_roots) return in + edge >= 2;
  return true;  // uncertain: nothing claimed
}

// Under AddressSanitizer (the CI's second run, there for memory errors) each count is a tenth: the
// MPFR oracle allocates on every operation, and the full counts take seven minutes there.
#if defined(__SANITIZE_ADDRESS__)
constexpr std::size_t count_divisor = 10;
#else
constexpr std::size_t count_divisor = 1;
#endif

struct Tally {
  std::size_t certified = 0, other = 0, outside = 0, shapely_other = 0;
  std::size_t by_status[4] = {};
  std::vector<double> relative;  // bound / circumradius
  double median() {
    if (relative.empty()) return 0;
    std::nth_element(relative.begin(), relative.begin() + static_cast<std::ptrdiff_t>(relative.size() / 2), relative.end());
    return relative[relative.size() / 2];
  }
};

// n random triangles of size `size` (parameter steps) on a parametric description of the surface,
// each solved and checked against the oracle's root nearest the plane (closest = the oracle).
void run_class(const char* name, const ImplicitSurface& s, std::size_t n, double size, std::uint64_t seed,
               const std::function<Point3(double, double)>& param, const std::function<bool(const Triangle3&, const SurfaceCenter&, Big&, BigLine&)>& oracle,
               bool all_certified,
               const std::function<bool(const Triangle3&, const SurfaceCenter&)>& check_other = {}) {
  n /= count_divisor;
  Rng rng(seed);
  Tally tally;
  for (std::size_t i = 0; i < n; ++i) {
    const double u = rng.unit() * 6.283185307179586, v = 0.2 + rng.unit() * 2.7;
    const double du = size * (0.5 + rng.unit()), dv = size * (0.5 + rng.unit()), turn = rng.unit() * 6.283185307179586;
    const Triangle3 t{param(u, v), param(u + du, v), param(u + dv * std::cos(turn), v + dv * std::sin(turn))};
    SurfaceCenter c;
    try {
      c = surface_circumcenter(s, t);
    } catch (const Error&) {
      ++tally.other;  // (a degenerate triangle after rounding)
      continue;
    }
    ++tally.by_status[static_cast<int>(c.status)];
    if (c.status != CenterStatus::certified) {
      ++tally.other;
      if (smallest_angle_degrees(t) >= 20) ++tally.shapely_other;
      if (check_other && !check_other(t, c)) {
        if (++tally.outside <= 5) BOOST_ERROR(name << ": the status " << to_string(c.status) << " is wrong");
      }
      continue;
    }
    ++tally.certified;
    Big root;
    BigLine line;
    if (!oracle(t, c, root, line)) {
      ++tally.outside;
      BOOST_ERROR(name << ": the oracle found no root for a certified center");
      continue;
    }
    const double d = distance_to(c.point, line, root);
    if (!(d <= c.bound)) {
      if (++tally.outside <= 5)
        BOOST_ERROR(name << ": the true center lies " << d << " from the returned point, beyond the bound " << c.bound);
    }
    const double R = static_cast<double>(sqrt(dotb(sub(line.o, big(t.a)), sub(line.o, big(t.a)))));
    tally.relative.push_back(c.bound / R);
  }
  BOOST_TEST_MESSAGE(name << " size " << size << ": " << tally.certified << " certified, " << tally.by_status[1]
                          << " no root, " << tally.by_status[2] << " several roots, " << tally.by_status[3]
                          << " uncertain; median bound / circumradius " << tally.median());
  BOOST_TEST(tally.outside == 0u, name << " size " << size);
  // Triangles with an angle under 20 degrees have circumcircles far larger than themselves, whose
  // line of centers may rightly miss the surface or meet it twice within range.
  if (all_certified)
    BOOST_TEST(tally.shapely_other == 0u, name << " size " << size << ": " << tally.shapely_other
                                               << " triangles of 20 degrees or more not certified");
}

constexpr double sizes[] = {1e-6, 1e-3, 0.05, 0.3};


bool nearest(const std::vector<Big>& roots, Big& out) {
  if (roots.empty()) return false;
  out = abs(roots[0]) <= abs(roots[1]) ? roots[0] : roots[1];
  return true;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(surface_circumcenter_contains_the_true_center)

// The sphere and the ellipsoid: F = sum w_i (x_i - c_i)^2 - k, solved in closed form.
struct Quadric {
  Big w[3], c[3], k;
  void run(const char* name, const ImplicitSurface& s, std::size_t n, std::uint64_t seed,
           const std::function<Point3(double, double)>& param) const {
    for (const double size : sizes)
      run_class(name, s, n, size, seed, param,
                [&](const Triangle3& t, const SurfaceCenter&, Big& root, BigLine& line) {
                  line = big_line(t);
                  return nearest(quadric_roots(line, w, c, k), root);
                },
                size <= 0.05,
                [&](const Triangle3& t, const SurfaceCenter& got) {
                  const BigLine line = big_line(t);
                  return status_agrees(t, got, quadric_roots(line, w, c, k), line);
                });
  }
};

BOOST_AUTO_TEST_CASE(sphere) {
  const Quadric q{{1, 1, 1}, {0, 0, 0}, 1};
  q.run("sphere(1)", *sphere_surface(1.0), 100000, 11, [](double u, double v) { return on_sphere(v, u); });
}

BOOST_AUTO_TEST_CASE(sphere_off_the_origin) {
  const Point3 center{3.5, -1.25, 1e3};
  const Quadric q{{1, 1, 1}, {Big(center.x), Big(center.y), Big(center.z)}, 4};
  q.run("sphere(2) at (3.5, -1.25, 1000)", *sphere_surface(2.0, center), 20000, 12, [&](double u, double v) {
    const Point3 p = on_sphere(v, u, 2.0);
    return Point3{p.x + center.x, p.y + center.y, p.z + center.z};
  });
}

BOOST_AUTO_TEST_CASE(ellipsoid) {
  const double a = 1.0, b = 0.7, cc = 0.5;
  const Quadric q{{1 / (Big(a) * Big(a)), 1 / (Big(b) * Big(b)), 1 / (Big(cc) * Big(cc))}, {0, 0, 0}, 1};
  q.run("ellipsoid(1,0.7,0.5)", *ellipsoid_surface(a, b, cc), 100000, 13, [&](double u, double v) {
    return Point3{a * std::sin(v) * std::cos(u), b * std::sin(v) * std::sin(u), cc * std::cos(v)};
  });
}

BOOST_AUTO_TEST_CASE(torus) {
  const double R = 1.0, r = 0.3;
  const auto s = torus_surface(R, r);
  for (const double size : sizes)
    run_class("torus(1,0.3)", *s, 100000, size, 14,
              [&](double u, double v) {
                return Point3{(R + r * std::cos(2 * v)) * std::cos(u), (R + r * std::cos(2 * v)) * std::sin(u),
                              r * std::sin(2 * v)};
              },
              [&](const Triangle3& t, const SurfaceCenter& got, Big& root, BigLine& line) {
                // Newton in MPFR from the solver's parameter, then a sign change around the root
                // proves a root there.
                line = big_line(t);
                Big x = got.t;
                for (int k = 0; k < 40; ++k) {
                  Big d;
                  const Big g = torus_g(line, x, R, r, &d);
                  if (d == 0) return false;
                  const Big step = g / d;
                  x -= step;
                  if (abs(step) <= abs(x) * Big(1e-70) + Big(1e-75)) break;
                }
                const Big eps = abs(x) * Big(1e-60) + Big(1e-70);
                const Big lo = torus_g(line, x - eps, R, r, nullptr), hi = torus_g(line, x + eps, R, r, nullptr);
                root = x;
                return (lo <= 0 && hi >= 0) || (lo >= 0 && hi <= 0);
              },
              size <= 0.05);
}

// The same surfaces given as text: the library's own evaluation of the expression, in doubles and
// intervals with derivatives, against the same oracles.
BOOST_AUTO_TEST_CASE(expression_surfaces) {
  // The oracle's weights are 1 over the doubles the text's 0.49 and 0.25 stand for.
  const double a = 1.0, b = 0.7, cc = 0.5;
  const Quadric q{{Big(1), 1 / Big(0.49), 1 / Big(0.25)}, {0, 0, 0}, 1};
  q.run("implicit(x^2 + y^2/0.49 + z^2/0.25 - 1)", *expression_surface("x^2 + y^2/0.49 + z^2/0.25 - 1"), 20000, 15,
        [&](double u, double v) {
          return Point3{a * std::sin(v) * std::cos(u), b * std::sin(v) * std::sin(u), cc * std::cos(v)};
        });
  const Quadric sphere{{1, 1, 1}, {0, 0, 0}, 1};
  sphere.run("implicit(x*x + y*y + z*z - 1)", *expression_surface("x*x + y*y + z*z - 1"), 20000, 16,
             [](double u, double v) { return on_sphere(v, u); });
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(surface_circumcenter_statuses)

// The line of centers of a circle of radius 0.1 in the plane z = 0 around (x0, 0, 0) is the
// vertical line through it: tangent to the unit sphere for x0 = 1, two roots at +-sqrt(1 - x0^2)
// for x0 < 1, none for x0 > 1.
Triangle3 circle_at(double x0) {
  return {{x0 + 0.1, 0, 0}, {x0 - 0.05, 0.08660254037844387, 0}, {x0 - 0.05, -0.08660254037844387, 0}};
}

BOOST_AUTO_TEST_CASE(tangent_line_and_close_roots_are_never_certified_wrongly) {
  const auto s = sphere_surface(1.0);
  const Big w[3] = {1, 1, 1}, c[3] = {0, 0, 0};
  int decided_beyond_doubles = 0;
  for (const double x0 : {1.0, 1 - 1e-12, 1 - 1e-9, 1 + 1e-12, 1 - 1e-6, 1 - 0x1p-52, 1 - 0x1p-50, 1 - 0x1p-46,
                          1 + 0x1p-52, 1 + 0x1p-50}) {
    const Triangle3 t = circle_at(x0);
    const SurfaceCenter got = surface_circumcenter(*s, t);
    const BigLine line = big_line(t);
    const std::vector<Big> roots = quadric_roots(line, w, c, Big(1));
    BOOST_TEST_MESSAGE("circle at x0 = 1 - " << 1 - x0 << ": " << to_string(got.status) << " at " << got.precision
                                              << " bits, " << roots.size() << " roots");
    if (got.status != CenterStatus::uncertain && got.precision > 53) ++decided_beyond_doubles;
    if (got.status == CenterStatus::certified || got.status == CenterStatus::several_roots) {
      BOOST_TEST_REQUIRE(roots.size() == 2u);
      const double d = std::min(distance_to(got.point, line, roots[0]), distance_to(got.point, line, roots[1]));
      BOOST_TEST(d <= got.bound);
      if (got.status == CenterStatus::certified) BOOST_TEST(roots[0] != roots[1]);
    }
    if (got.status == CenterStatus::no_root) BOOST_TEST(roots.empty());
  }
  // Some of the roots a few ulps apart are decided only by the MPFR retry.
  BOOST_TEST(decided_beyond_doubles > 0);
  // Exactly tangent: the circle through these points has its center exactly at (1, 0, 0), and its
  // line of centers touches the sphere there (a double root). No precision decides it.
  const SurfaceCenter tangent = surface_circumcenter(*s, {{1.5, 0, 0}, {1, 0.5, 0}, {0.5, 0, 0}});
  BOOST_TEST((tangent.status == CenterStatus::uncertain));
  BOOST_TEST(tangent.precision > 53);  // (where the retry stopped: its piece budget ran out)
  // Well apart (x0 = 0.999: roots at +-0.0447): two roots in range, proven.
  const SurfaceCenter two = surface_circumcenter(*s, circle_at(0.999));
  BOOST_TEST((two.status == CenterStatus::several_roots));
  // Beyond the sphere: no root, proven.
  BOOST_TEST((surface_circumcenter(*s, circle_at(1.01)).status == CenterStatus::no_root));
}

BOOST_AUTO_TEST_CASE(large_triangles_and_triangles_off_the_surface) {
  const auto s = sphere_surface(1.0);
  // A triangle on a great circle: o is the sphere's center, the roots at +-1 along the unit normal;
  // with the range twice the circumradius both are in range.
  const Triangle3 great{{1, 0, 0}, {0, 1, 0}, {-0.6, -0.8, 0}};
  BOOST_TEST((surface_circumcenter(*s, great, 2.0).status == CenterStatus::several_roots));
  // Three points far from the sphere: the line of centers misses it.
  const Triangle3 far{{5, 5, 5}, {5.1, 5, 5}, {5, 5.1, 5}};
  BOOST_TEST((surface_circumcenter(*s, far).status == CenterStatus::no_root));
  // A small triangle on the sphere: certified, at the surface, with a tight bound.
  const Triangle3 small{on_sphere(1.0, 0.5), on_sphere(1.001, 0.5), on_sphere(1.0, 0.501)};
  const SurfaceCenter c = surface_circumcenter(*s, small);
  BOOST_TEST((c.status == CenterStatus::certified));
  BOOST_TEST(std::fabs(std::hypot(c.point.x, c.point.y, c.point.z) - 1) < 1e-14);
  BOOST_TEST(c.bound < 1e-14);
  BOOST_TEST(c.precision == 53);
}

// Nearly collinear vertices: the cross product cancels, double intervals cannot prove that 2 |n|^2
// is positive, and the MPFR retry certifies the center (the plane z = 1/4 as an expression: the
// center is o moved to z = 1/4, o about 1e15 away).
BOOST_AUTO_TEST_CASE(flat_triangles_are_decided_in_mpfr) {
  const auto s = expression_surface("z - 0.25");
  Rng rng(77);
  int beyond = 0;
  for (int i = 0; i < 200; ++i) {
    const Point3 b{rng.unit(), rng.unit(), 0.2};
    Point3 c{2 * b.x, 2 * b.y, 0.2};
    c.x = rng.unit() < 0.5 ? std::nextafter(c.x, 10.0) : std::nextafter(c.x, -10.0);
    const Triangle3 t{{0, 0, 0.2}, b, c};
    const SurfaceCenter got = surface_circumcenter(*s, t, 4.0);
    if (got.status == CenterStatus::uncertain) continue;
    BOOST_TEST_REQUIRE((got.status == CenterStatus::certified));
    if (got.precision > 53) ++beyond;
    // The true center: o (exact) with z = 1/4.
    const BigLine line = big_line(t);
    const Big root = (Big(0.25) - line.o.z) / line.n.z;
    const double d = distance_to(got.point, line, root);
    BOOST_TEST(d <= got.bound, "flat triangle " << i << ": " << d << " beyond " << got.bound);
  }
  BOOST_TEST_MESSAGE(beyond << " of 200 flat triangles certified only in MPFR");
  BOOST_TEST(beyond > 100);
  // Without MPFR enclosures (user callables), the same triangles are uncertain, not guessed.
  ImplicitCallables f;
  f.value = [](const Point3& p) { return p.z - 0.25; };
  f.gradient = [](const Point3&) { return Vector3{0, 0, 1}; };
  f.value_box = [](const IntervalBox3& b) { return b.z - 0.25; };
  f.gradient_box = [](const IntervalBox3&) { return std::array<Interval, 3>{0.0, 0.0, 1.0}; };
  const auto plain = implicit_surface(f);
  const Triangle3 t{{0, 0, 0.2}, {1.0 / 3, 1.0 / 7, 0.2}, {std::nextafter(2.0 / 3, 1.0), 2.0 / 7, 0.2}};
  const SurfaceCenter both = surface_circumcenter(*s, t, 4.0);
  const SurfaceCenter only_doubles = surface_circumcenter(*plain, t, 4.0);
  BOOST_TEST((both.status == CenterStatus::certified));
  BOOST_TEST(both.precision > 53);
  BOOST_TEST((only_doubles.status == CenterStatus::uncertain));
}

BOOST_AUTO_TEST_CASE(bad_input_throws) {
  const auto s = sphere_surface(1.0);
  BOOST_CHECK_THROW(surface_circumcenter(*s, {{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}), Error);
  BOOST_CHECK_THROW(surface_circumcenter(*s, {{0, 0, NAN}, {1, 0, 0}, {0, 1, 0}}), Error);
  BOOST_CHECK_THROW(surface_circumcenter(*s, {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, 0.0), Error);
  BOOST_CHECK_THROW(sphere_surface(-1.0), Error);
  BOOST_CHECK_THROW(torus_surface(0.3, 1.0), Error);
  BOOST_CHECK_THROW(ellipsoid_surface(1.0, 0.0, 1.0), Error);
}

BOOST_AUTO_TEST_CASE(user_surfaces) {
  // The plane z = 0.25 as a user surface (F = z - 0.25): the center is on the line at z = 0.25.
  ImplicitCallables f;
  f.value = [](const Point3& p) { return p.z - 0.25; };
  f.gradient = [](const Point3&) { return Vector3{0, 0, 1}; };
  f.value_box = [](const IntervalBox3& b) { return b.z - 0.25; };
  f.gradient_box = [](const IntervalBox3&) { return std::array<Interval, 3>{0.0, 0.0, 1.0}; };
  f.name = "plane";
  const auto s = implicit_surface(f);
  const SurfaceCenter c = surface_circumcenter(*s, {{0, 0, 0.2}, {1, 0, 0.2}, {0, 1, 0.2}}, 1.0);
  BOOST_TEST((c.status == CenterStatus::certified));
  BOOST_TEST(std::fabs(c.point.z - 0.25) <= c.bound + 1e-17);
  BOOST_TEST(std::fabs(c.point.x - 0.5) <= c.bound + 1e-16);
  BOOST_TEST(s->describe() == "plane");
  BOOST_CHECK_THROW(implicit_surface(ImplicitCallables{}), Error);
}

BOOST_AUTO_TEST_SUITE_END()

// --- The surface in-circle test ---------------------------------------------------------------------

namespace {

// The oracle's sign of |a - c|^2 - |d - c|^2 at the exact surface circumcenter c = o + t n of a, b, c
// on the unit sphere (t the quadratic's root of smaller |t| within range, as the solver takes):
// +1 inside, -1 outside, 0 when it cannot tell at 266 bits (|phi| < 1e-70), 2 when no root in range.
int oracle_incircle(const Point3& a, const Point3& b, const Point3& c, const Point3& d) {
  const Triangle3 t{a, b, c};
  const BigLine l = big_line(t);
  const Big w[3] = {1, 1, 1}, z[3] = {0, 0, 0};
  std::vector<Big> roots = quadric_roots(l, w, z, Big(1));
  const Big nlen = sqrt(dotb(l.n, l.n)), R = sqrt(dotb(sub(l.o, big(a)), sub(l.o, big(a))));
  std::erase_if(roots, [&](const Big& r) { return abs(r) * nlen > R; });
  if (roots.empty()) return 2;
  const Big root = roots.size() == 2 && abs(roots[1]) < abs(roots[0]) ? roots[1] : roots[0];
  const BigPoint center{l.o.x + root * l.n.x, l.o.y + root * l.n.y, l.o.z + root * l.n.z};
  const BigPoint da = sub(big(a), center), dd = sub(big(d), center);
  const Big phi = dotb(da, da) - dotb(dd, dd);
  if (abs(phi) < Big(1e-70)) return 0;
  return phi > 0 ? 1 : -1;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(surface_incircle_test)

// Random triangles on the unit sphere and a fourth point near their circumcircle (inside, outside,
// and within 1e-15 of it): every decided sign is the oracle's, and near ties are decided in MPFR.
BOOST_AUTO_TEST_CASE(decided_signs_are_the_oracles) {
  const auto s = sphere_surface(1.0);
  Rng rng(31);
  std::size_t wrong = 0, decided = 0, in_mpfr = 0, ties = 0, no_center = 0;
  const std::size_t n = 20000 / count_divisor;
  for (std::size_t i = 0; i < n; ++i) {
    const double th = 0.3 + 2.5 * rng.unit(), ph = 6.283185307179586 * rng.unit(), h = std::pow(10.0, -4 * rng.unit());
    const Point3 a = on_sphere(th, ph), b = on_sphere(th + h, ph + h * rng.unit()), c = on_sphere(th + h * rng.unit(), ph - h);
    // d: 2 c - a scaled by 2 + push (push from 1e-1 down to 1e-16, either sign) about a, then put
    // on the sphere: near the circle, at every distance from it down to rounding.
    const SurfaceCenter cc = surface_circumcenter(*s, {a, b, c});
    if (cc.status != CenterStatus::certified) continue;
    const Vector3 toward = cc.point - a;
    const double push = (rng.unit() < 0.5 ? -1 : 1) * std::pow(10.0, -1 - 15 * rng.unit());
    Point3 d = a + (2 + push) * dot(toward, toward) / dot(toward, toward) * toward;
    const double len = std::hypot(d.x, d.y, d.z);
    d = {d.x / len, d.y / len, d.z / len};
    const SurfaceInCircle got = surface_incircle(*s, a, b, c, d);
    const int want = oracle_incircle(a, b, c, d);
    if (got.how == InCircleHow::no_center) {
      ++no_center;
      continue;
    }
    if (got.how == InCircleHow::tie) {
      ++ties;
      if (want != 0 && ++wrong <= 5) BOOST_ERROR("a tie where the oracle says " << want);
      continue;
    }
    ++decided;
    if (got.how == InCircleHow::mpfr) ++in_mpfr;
    if (to_int(got.sign) != want && ++wrong <= 5)
      BOOST_ERROR("triangle " << i << ": sign " << to_int(got.sign) << ", the oracle's " << want);
    BOOST_TEST(got.inside() == (got.sign == Sign::positive));
  }
  BOOST_TEST_MESSAGE(decided << " decided (" << in_mpfr << " in MPFR), " << ties << " ties, " << no_center
                             << " without a certified center");
  BOOST_TEST(wrong == 0u);
  BOOST_TEST(in_mpfr > 0u);
  BOOST_TEST(ties == 0u);
}

// Exactly cocircular points (symmetric in their coordinates: phi is identically 0) are a tie at
// 1024 bits, read as not inside; one ulp away it is decided, in MPFR.
BOOST_AUTO_TEST_CASE(exact_ties_and_one_ulp_away) {
  const auto s = sphere_surface(1.0);
  const Point3 a{0.6, 0, 0.8}, b{0.8, 0, 0.6}, c{0, 0.6, 0.8};
  const SurfaceInCircle tie = surface_incircle(*s, a, b, c, {0.6, 0.8, 0});
  BOOST_TEST((tie.how == InCircleHow::tie));
  BOOST_TEST((tie.sign == Sign::zero));
  BOOST_TEST(tie.precision == 1024);
  BOOST_TEST(!tie.inside());
  for (const double y : {std::nextafter(0.8, 1.0), std::nextafter(0.8, 0.0)}) {
    const Point3 d{0.6, y, 0};
    const SurfaceInCircle near = surface_incircle(*s, a, b, c, d);
    BOOST_TEST((near.how == InCircleHow::mpfr));
    BOOST_TEST(to_int(near.sign) == oracle_incircle(a, b, c, d));
  }
  // No center: the line of centers misses the sphere.
  const SurfaceInCircle none = surface_incircle(*s, {5, 5, 5}, {5.1, 5, 5}, {5, 5.1, 5}, {5, 5, 5.1});
  BOOST_TEST((none.how == InCircleHow::no_center));
  BOOST_TEST((none.center.status == CenterStatus::no_root));
  BOOST_CHECK_THROW(surface_incircle(*s, a, b, c, {NAN, 0, 0}), Error);
}

BOOST_AUTO_TEST_SUITE_END()

// --- Expressions -------------------------------------------------------------------------------

namespace {

// Each case: the text, and the same function over Big (MPFR, 266 bits) written by hand (each
// lambda returns Big, not an expression template that would outlive its locals).
struct ExpressionCase {
  const char* text;
  std::function<Big(const Big&, const Big&, const Big&)> f;
  double lo, hi;  // the box the samples come from (each coordinate)
};

const std::vector<ExpressionCase>& expression_cases() {
  using boost::multiprecision::abs;
  static const std::vector<ExpressionCase> cases = {
      {"x^2 + y^2 + z^2 - 1", [](const Big& x, const Big& y, const Big& z) -> Big { return x * x + y * y + z * z - 1; }, -2, 2},
      {"sin(x)*cos(y) + exp(z/3)", [](const Big& x, const Big& y, const Big& z) -> Big { return sin(x) * cos(y) + exp(z / 3); }, -4, 4},
      {"sqrt(x*x + 1) - log(y + 3)", [](const Big& x, const Big& y, const Big&) -> Big { return sqrt(x * x + 1) - log(y + 3); }, -2, 2},
      {"-x^2 + 2^3^2 * y", [](const Big& x, const Big& y, const Big&) -> Big { return -(x * x) + 512 * y; }, -3, 3},
      {"abs(x - y) + x^-2", [](const Big& x, const Big& y, const Big&) -> Big { return abs(x - y) + 1 / (x * x); }, 0.5, 3},
      {"pi*e*z + 0x1p-3*x", [](const Big& x, const Big&, const Big& z) -> Big {
         return boost::math::constants::pi<Big>() * boost::math::constants::e<Big>() * z + x / 8;
       }, -1, 1},
      {"(x + y)^1.5 - z^3", [](const Big& x, const Big& y, const Big& z) -> Big { return pow(x + y, Big(1.5)) - z * z * z; }, 0.25, 2},
      {"tan(x/2) + floor(3*y) * ceil(z) + min(x, y) - max(y, z) + pow(2, x) + hypot(x, z)",
       [](const Big& x, const Big& y, const Big& z) -> Big {
         return tan(x / 2) + floor(3 * y) * ceil(z) + (x < y ? x : y) - (y > z ? y : z) + pow(Big(2), x) +
                sqrt(x * x + z * z);
       }, -1.5, 1.5},
      {"(x^2 + y^2 + z^2 + 0.91)^2 - 4*(x^2 + y^2)", [](const Big& x, const Big& y, const Big& z) -> Big {
         const Big s = x * x + y * y + z * z + Big(0.91);
         return s * s - 4 * (x * x + y * y);
       }, -1.5, 1.5},
  };
  return cases;
}

Big big_of(double v) { return Big(v); }

}  // namespace

// --- The line of centers in doubles and its proven bounds (detail::double_line) ----------------------

namespace {

// The exact line of the exact vertices in rationals, and the worst ratio of double_line's errors
// to its bounds.
struct LineCheck {
  std::size_t bounded = 0, lines = 0, outside = 0;
  double worst = 0.0;  // the largest |x - x*| / bound over o's and n's coordinates

  void operator()(const Triangle3& t, const char* what) {
    detail::DoubleLine l;
    try {
      l = detail::double_line(t, 1.0, "test");
    } catch (const Error&) {
      return;
    }
    ++lines;
    if (!l.ok) return;
    const Rational ax = to_rational(t.a.x), ay = to_rational(t.a.y), az = to_rational(t.a.z);
    const Rational bx = to_rational(t.b.x) - ax, by = to_rational(t.b.y) - ay, bz = to_rational(t.b.z) - az;
    const Rational cx = to_rational(t.c.x) - ax, cy = to_rational(t.c.y) - ay, cz = to_rational(t.c.z) - az;
    const Rational nx = by * cz - bz * cy, ny = bz * cx - bx * cz, nz = bx * cy - by * cx;
    const Rational b2 = bx * bx + by * by + bz * bz, c2 = cx * cx + cy * cy + cz * cz;
    const Rational den = 2 * (nx * nx + ny * ny + nz * nz);
    // o = a + (|c'|^2 (n x b') + |b'|^2 (c' x n)) / (2 |n|^2): the textbook form, not the code's.
    const Rational ox = ax + (c2 * (ny * bz - nz * by) + b2 * (cy * nz - cz * ny)) / den;
    const Rational oy = ay + (c2 * (nz * bx - nx * bz) + b2 * (cz * nx - cx * nz)) / den;
    const Rational oz = az + (c2 * (nx * by - ny * bx) + b2 * (cx * ny - cy * nx)) / den;
    // The range |t| <= reach, reach = R / |n| (range factor 1) within 1e-12, bounded or not.
    const Rational r2 = (ox - ax) * (ox - ax) + (oy - ay) * (oy - ay) + (oz - az) * (oz - az);
    const double ratio = to_double_nearest(Rational(r2 / (den / 2)));  // R^2 / |n|^2
    const double rel = l.reach * l.reach / ratio - 1;
    if (!(std::fabs(rel) <= 1e-12)) {
      if (++outside <= 5)
        BOOST_ERROR(what << ": the range " << l.reach << " is not R / |n| = " << std::sqrt(ratio) << " (relative "
                         << rel << ")");
    }
    if (!l.bounded) return;
    ++bounded;
    const auto check = [&](double got, const Rational& exact, double bound, const char* name) {
      const Rational err = abs(to_rational(got) - exact);
      if (!(err <= to_rational(bound))) {
        if (++outside <= 5)
          BOOST_ERROR(what << ": " << name << " is " << to_double_nearest(err) << " from the exact value, beyond its bound "
                           << bound);
        return;
      }
      if (bound > 0) worst = std::max(worst, to_double_nearest(Rational(err / to_rational(bound))));
    };
    check(l.o.x, ox, l.eo, "o.x");
    check(l.o.y, oy, l.eo, "o.y");
    check(l.o.z, oz, l.eo, "o.z");
    check(l.n.x, nx, l.en, "n.x");
    check(l.n.y, ny, l.en, "n.y");
    check(l.n.z, nz, l.en, "n.z");
    check(l.den, den, l.eden, "2 |n|^2");
  }
  void report(const char* what) const {
    BOOST_TEST_MESSAGE(what << ": " << bounded << " of " << lines << " lines bounded; the largest error is " << worst
                            << " of its bound");
    BOOST_TEST(outside == 0u, what);
  }
};

// x moved by k ulps.
double ulps(double x, int k) {
  for (; k > 0; --k) x = next_up(x);
  for (; k < 0; ++k) x = next_down(x);
  return x;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(line_of_centers_bounds)

// Triangles on the unit sphere of every size class, and at random places, scales and shapes.
BOOST_AUTO_TEST_CASE(random_triangles) {
  Rng rng(61);
  LineCheck on_sphere_check, anywhere;
  const std::size_t n = 100000 / count_divisor;
  for (std::size_t i = 0; i < n; ++i) {
    const double size = std::ldexp(1.0, -static_cast<int>(rng.integer(1, 30)));
    const double u = rng.unit() * 6.283185307179586, v = 0.2 + rng.unit() * 2.7, turn = rng.unit() * 6.283185307179586;
    on_sphere_check({on_sphere(v, u), on_sphere(v, u + size), on_sphere(v + size * std::cos(turn), u + size * std::sin(turn))},
                    "on the sphere");
    // Anywhere: a center at scale 2^e, a triangle at scale 2^f below it, each coordinate at its own scale.
    const int e = static_cast<int>(rng.integer(-100, 90)), f = e - static_cast<int>(rng.integer(0, 60));
    const auto coordinate = [&](double centre) { return centre + std::ldexp(rng.symmetric(), f - static_cast<int>(rng.integer(0, 4))); };
    const Point3 m{std::ldexp(rng.symmetric(), e), std::ldexp(rng.symmetric(), e), rng.unit() < 0.1 ? 0.0 : std::ldexp(rng.symmetric(), e)};
    anywhere({{coordinate(m.x), coordinate(m.y), coordinate(m.z)},
              {coordinate(m.x), coordinate(m.y), coordinate(m.z)},
              {coordinate(m.x), coordinate(m.y), coordinate(m.z)}},
             "anywhere");
  }
  on_sphere_check.report("on the sphere");
  anywhere.report("anywhere");
  BOOST_TEST(on_sphere_check.bounded == on_sphere_check.lines);
  BOOST_TEST(anywhere.bounded > anywhere.lines / 2);
}

// Nearly collinear triangles (c near the line ab), triangles far
// from the origin and ones with coordinates at the ends of the bounded range: the bounds hold, and
// are tight (the worst error is a sizeable part of its bound).
BOOST_AUTO_TEST_CASE(near_degenerate_and_extreme_triangles) {
  Rng rng(62);
  LineCheck flat, far, ends;
  const std::size_t n = 20000 / count_divisor;
  for (std::size_t i = 0; i < n; ++i) {
    const Point3 a{rng.symmetric(), rng.symmetric(), rng.symmetric()}, b{rng.symmetric(), rng.symmetric(), rng.symmetric()};
    // c on the line ab, moved off it by 2^-k (k up to 40: sin of the smallest angle about 2^-40), and
    // by a few ulps.
    const double s = rng.symmetric() * 3, off = std::ldexp(1.0, -static_cast<int>(rng.integer(4, 40)));
    const Point3 c{ulps(a.x + s * (b.x - a.x) + off * rng.symmetric(), rng.small(-3, 3)),
                   ulps(a.y + s * (b.y - a.y) + off * rng.symmetric(), rng.small(-3, 3)),
                   ulps(a.z + s * (b.z - a.z) + off * rng.symmetric(), rng.small(-3, 3))};
    flat({a, b, c}, "nearly collinear");
    const double big = std::ldexp(1.0, static_cast<int>(rng.integer(20, 99))), small = std::ldexp(1.0, static_cast<int>(rng.integer(-40, 0)));
    far({{big + small * a.x, big + small * a.y, big * a.z}, {big + small * b.x, big + small * b.y, big * a.z + small * b.z},
         {big + small * c.x, big + small * c.y, big * a.z + small * a.y}},
        "far from the origin");
    // Coordinates 2^-108 and 2^100 in one triangle, and zeros.
    const double lo = 0x1p-108, hi = 0x1p100;
    const double pick[4] = {0.0, lo * (1 + rng.unit()), hi * rng.unit(), rng.symmetric()};
    ends({{pick[rng.small(0, 3)], pick[rng.small(0, 3)], pick[rng.small(0, 3)]},
          {pick[rng.small(0, 3)], -pick[rng.small(0, 3)], pick[rng.small(0, 3)]},
          {-pick[rng.small(0, 3)], pick[rng.small(0, 3)], -pick[rng.small(0, 3)]}},
         "at the ends of the range");
  }
  flat.report("nearly collinear");
  far.report("far from the origin");
  ends.report("at the ends of the range");
  BOOST_TEST(flat.bounded > 0u);
  BOOST_TEST(far.bounded > 0u);
  BOOST_TEST(ends.bounded > 0u);
  // Tight: a bound 16 times smaller would have failed somewhere.
  BOOST_TEST(std::max({flat.worst, far.worst}) > 1.0 / 16);
}

// Outside the bounded range, or exactly collinear: no bounds (the solvers enclose the line in
// intervals instead).
// Found by fuzz_surface: b and c one ulp apart. The doubles' R is half the true one there, and
// the range was taken from it, so a root at 0.49 of the true range was reported as no root.
BOOST_AUTO_TEST_CASE(the_range_of_a_nearly_collinear_triangle_is_from_the_exact_circumradius) {
  LineCheck check;
  check({{0x1.369ea6395a85dp+5, 0x1.335b1790b6348p+5, -0x1.8adcf5a77efa7p+2},
         {0x1.18305967d9f45p+5, 0x1.34d8e71a181ccp+4, -0x1.1a7c0e17f9f19p+1},
         {0x1.18305967d9f45p+5, 0x1.34d8e71a181ccp+4, -0x1.1a7c0e17f9f1ap+1}},
        "b and c one ulp apart");
  BOOST_TEST(check.lines == 1u);
  BOOST_TEST(check.outside == 0u);
}

BOOST_AUTO_TEST_CASE(no_bounds_where_they_do_not_hold) {
  const auto bounded = [](const Triangle3& t) { return detail::double_line(t, 1.0, "test").bounded; };
  BOOST_TEST(!bounded({{0x1p-120, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  BOOST_TEST(!bounded({{0x1p101, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
  BOOST_TEST(!bounded({{0, 0, 0}, {1, 1, 1}, {2, 2, 2}}));
  BOOST_TEST(!bounded({{0, 0, 0}, {1, 1, 1}, {2, 2, next_up(2.0)}}));  // |n| ~ 2^-51: the guard on 2|n|^2's bound
  BOOST_TEST(bounded({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(expressions)

BOOST_AUTO_TEST_CASE(parse_errors_name_the_position) {
  for (const char* bad : {"", "x +", "foo(x)", "sin x", "(x", "x^", "1e999", "x y", "2 * ", "sqrt(x", "x $ y", "min(x)",
                          "hypot(x, y", "w + 1"}) {
    bool threw = false;
    try {
      (void)Expression::parse(bad);
    } catch (const Error& e) {
      threw = std::string(e.what()).find("position") != std::string::npos;
    }
    BOOST_TEST(threw, "'" << bad << "'");
  }
}

// Values and gradients in doubles near the MPFR ones; interval enclosures of values and gradients
// contain the MPFR value and the MPFR central difference (h = 1e-40, good to about 1e-40) at sample
// points of the box.
BOOST_AUTO_TEST_CASE(values_gradients_and_enclosures) {
  Rng rng(21);
  for (const ExpressionCase& c : expression_cases()) {
    const Expression f = Expression::parse(c.text);
    std::size_t bad_value = 0, bad_gradient = 0, outside = 0;
    for (int k = 0; k < 300; ++k) {
      // A box: a random center in [lo, hi], a random width from 1e-12 to 0.1 of the span.
      const double span = c.hi - c.lo, w = span * std::pow(10.0, -1 - 11 * rng.unit());
      double lo[3], hi[3];
      for (int i = 0; i < 3; ++i) {
        lo[i] = c.lo + (span - w) * rng.unit();
        hi[i] = lo[i] + w;
      }
      const IntervalBox3 box{Interval(lo[0], hi[0]), Interval(lo[1], hi[1]), Interval(lo[2], hi[2])};
      const Interval value = f.value(box);
      const std::array<Interval, 3> grad = f.gradient(box);
      for (int j = 0; j < 8; ++j) {
        const Point3 p{lo[0] + (hi[0] - lo[0]) * rng.unit(), lo[1] + (hi[1] - lo[1]) * rng.unit(),
                       lo[2] + (hi[2] - lo[2]) * rng.unit()};
        const Big X = big_of(p.x), Y = big_of(p.y), Z = big_of(p.z);
        const Big exact = c.f(X, Y, Z);
        if (!(big_of(value.lo()) <= exact && exact <= big_of(value.hi()))) ++outside;
        const double v = f.value(p);
        if (!(abs(Big(v) - exact) <= Big(1e-13) * (1 + abs(exact)))) ++bad_value;
        const Vector3 g = f.gradient(p);
        const double gd[3] = {g.x, g.y, g.z};
        const Big h("1e-40");
        const Big partial[3] = {(c.f(X + h, Y, Z) - c.f(X - h, Y, Z)) / (2 * h),
                                (c.f(X, Y + h, Z) - c.f(X, Y - h, Z)) / (2 * h),
                                (c.f(X, Y, Z + h) - c.f(X, Y, Z - h)) / (2 * h)};
        for (int i = 0; i < 3; ++i) {
          // (The central difference's own error: about 1e-80 / h from MPFR's rounding.)
          const Big slack = Big(1e-30) * (1 + abs(partial[i]));
          if (!(big_of(grad[static_cast<std::size_t>(i)].lo()) <= partial[i] + slack &&
                partial[i] - slack <= big_of(grad[static_cast<std::size_t>(i)].hi())))
            ++outside;
          if (!(abs(Big(gd[i]) - partial[i]) <= Big(1e-11) * (1 + abs(partial[i])))) ++bad_gradient;
        }
      }
    }
    BOOST_TEST(outside == 0u, c.text << ": " << outside << " values outside their enclosures");
    BOOST_TEST(bad_value == 0u, c.text);
    BOOST_TEST(bad_gradient == 0u, c.text);
  }
}

Big big_from(mpfr_srcptr x) {
  Big r;
  mpfr_set(r.backend().data(), x, MPFR_RNDN);  // exact: Big has more bits than any bound here
  return r;
}

// The MPFR evaluation (the precision retry's) at 128 bits: enclosures of the value over boxes
// contain the oracle's values at sample points, and at a point they are as narrow as 128 bits
// allow (relative width under 2^-100), for the value and the gradient.
BOOST_AUTO_TEST_CASE(mpfr_enclosures_contain_the_value_and_are_tight) {
  Rng rng(22);
  const BigInterval::Precision bits(128);
  for (const ExpressionCase& c : expression_cases()) {
    const Expression f = Expression::parse(c.text);
    std::size_t outside = 0, wide = 0;
    for (int k = 0; k < 200; ++k) {
      const double span = c.hi - c.lo, w = span * std::pow(10.0, -1 - 11 * rng.unit());
      double lo[3], hi[3];
      for (int i = 0; i < 3; ++i) {
        lo[i] = c.lo + (span - w) * rng.unit();
        hi[i] = lo[i] + w;
      }
      const BigIntervalBox3 box{BigInterval(lo[0], hi[0]), BigInterval(lo[1], hi[1]), BigInterval(lo[2], hi[2])};
      const BigInterval value = f.value(box);
      const Point3 p{lo[0] + (hi[0] - lo[0]) * rng.unit(), lo[1] + (hi[1] - lo[1]) * rng.unit(),
                     lo[2] + (hi[2] - lo[2]) * rng.unit()};
      const Big X = big_of(p.x), Y = big_of(p.y), Z = big_of(p.z);
      const Big exact = c.f(X, Y, Z);
      if (!(big_from(value.lo()) <= exact && exact <= big_from(value.hi()))) ++outside;
      // At the point itself.
      const BigIntervalBox3 at{BigInterval(p.x), BigInterval(p.y), BigInterval(p.z)};
      const BigInterval v = f.value(at);
      if (!(big_from(v.lo()) <= exact && exact <= big_from(v.hi()))) ++outside;
      if (!(big_from(v.hi()) - big_from(v.lo()) <= Big(0x1p-100) * (1 + abs(exact)))) ++wide;
      const std::array<BigInterval, 3> g = f.gradient(at);
      const Big h("1e-40");
      const Big partial[3] = {(c.f(X + h, Y, Z) - c.f(X - h, Y, Z)) / (2 * h),
                              (c.f(X, Y + h, Z) - c.f(X, Y - h, Z)) / (2 * h),
                              (c.f(X, Y, Z + h) - c.f(X, Y, Z - h)) / (2 * h)};
      for (std::size_t i = 0; i < 3; ++i) {
        const Big slack = Big(1e-30) * (1 + abs(partial[i]));
        if (!(big_from(g[i].lo()) <= partial[i] + slack && partial[i] - slack <= big_from(g[i].hi()))) ++outside;
        if (!(big_from(g[i].hi()) - big_from(g[i].lo()) <= Big(0x1p-90) * (1 + abs(partial[i])))) ++wide;
      }
    }
    BOOST_TEST(outside == 0u, c.text << ": " << outside << " values outside their MPFR enclosures");
    BOOST_TEST(wide == 0u, c.text << ": " << wide << " MPFR enclosures wider than 128 bits allow");
  }
}

// Each operation of BigInterval on its own, at 128 bits: the enclosure of a random point (and of
// random intervals, sampled) holds the oracle's value; a single rounding in the wrong direction
// fails this on about half the points.
BOOST_AUTO_TEST_CASE(mpfr_interval_operations_contain_the_exact_result) {
  using boost::multiprecision::abs;
  Rng rng(23);
  const BigInterval::Precision bits(128);
  using Unary = std::pair<std::function<BigInterval(const BigInterval&)>, std::function<Big(const Big&)>>;
  const std::vector<std::pair<const char*, Unary>> unary = {
      {"sqrt", {[](const BigInterval& a) { return sqrt(a); }, [](const Big& a) -> Big { return sqrt(a); }}},
      {"exp", {[](const BigInterval& a) { return exp(a); }, [](const Big& a) -> Big { return exp(a); }}},
      {"log", {[](const BigInterval& a) { return log(a); }, [](const Big& a) -> Big { return log(a); }}},
      {"sin", {[](const BigInterval& a) { return sin(a); }, [](const Big& a) -> Big { return sin(a); }}},
      {"cos", {[](const BigInterval& a) { return cos(a); }, [](const Big& a) -> Big { return cos(a); }}},
      {"tan", {[](const BigInterval& a) { return tan(a); }, [](const Big& a) -> Big { return tan(a); }}},
      {"square", {[](const BigInterval& a) { return square(a); }, [](const Big& a) -> Big { return a * a; }}},
      {"ipow5", {[](const BigInterval& a) { return ipow(a, 5); }, [](const Big& a) -> Big { return a * a * a * a * a; }}},
      {"ipow-3", {[](const BigInterval& a) { return ipow(a, -3); }, [](const Big& a) -> Big { return 1 / (a * a * a); }}},
      {"pi*", {[](const BigInterval& a) { return BigInterval::pi() * a; },
               [](const Big& a) -> Big { return boost::math::constants::pi<Big>() * a; }}},
      {"e*", {[](const BigInterval& a) { return BigInterval::e() * a; },
              [](const Big& a) -> Big { return boost::math::constants::e<Big>() * a; }}},
  };
  using Binary = std::pair<std::function<BigInterval(const BigInterval&, const BigInterval&)>,
                           std::function<Big(const Big&, const Big&)>>;
  const std::vector<std::pair<const char*, Binary>> binary = {
      {"+", {[](const BigInterval& a, const BigInterval& b) { return a + b; }, [](const Big& a, const Big& b) -> Big { return a + b; }}},
      {"-", {[](const BigInterval& a, const BigInterval& b) { return a - b; }, [](const Big& a, const Big& b) -> Big { return a - b; }}},
      {"*", {[](const BigInterval& a, const BigInterval& b) { return a * b; }, [](const Big& a, const Big& b) -> Big { return a * b; }}},
      {"/", {[](const BigInterval& a, const BigInterval& b) { return a / b; }, [](const Big& a, const Big& b) -> Big { return a / b; }}},
  };
  // Random doubles with full mantissas (1/3-like), then the operands: sums of two, so that they
  // have more than 53 bits.
  const auto draw = [&](double lo, double hi) { return lo + (hi - lo) * rng.unit(); };
  std::size_t outside = 0;
  for (int k = 0; k < 3000; ++k) {
    const double x1 = draw(0.05, 6.0), x2 = draw(-1, 1) * 0x1p-60, y1 = draw(-3.0, 3.0), y2 = draw(-1, 1) * 0x1p-60;
    const BigInterval X = BigInterval(x1) + BigInterval(x2), Y = BigInterval(y1) + BigInterval(y2);
    const Big bx = Big(x1) + Big(x2), by = Big(y1) + Big(y2);
    for (const auto& [name, f] : unary) {
      const BigInterval r = f.first(X);
      const Big exact = f.second(bx);
      if (!(big_from(r.lo()) <= exact && exact <= big_from(r.hi()))) {
        if (++outside <= 5) BOOST_ERROR(name << "(" << x1 << " + " << x2 << ") outside its enclosure");
      }
      // An interval around the point: the value at a sample inside.
      const double w = draw(0, 0.5);
      const BigInterval wide = X + BigInterval(-w, w);
      const double inside = draw(-w, w);
      const Big at = f.second(bx + Big(inside));
      const BigInterval rw = f.first(wide);
      if (isnan(at)) continue;  // (sqrt or log of a negative sample)
      if (!(big_from(rw.lo()) <= at && at <= big_from(rw.hi()))) {
        if (++outside <= 5) BOOST_ERROR(name << " over an interval: a value outside the enclosure");
      }
    }
    for (const auto& [name, f] : binary) {
      const BigInterval r = f.first(X, Y);
      const Big exact = f.second(bx, by);
      if (!(big_from(r.lo()) <= exact && exact <= big_from(r.hi()))) {
        if (++outside <= 5) BOOST_ERROR(x1 << " " << name << " " << y1 << " outside its enclosure");
      }
    }
  }
  BOOST_TEST(outside == 0u);
  // Undefined: the whole line.
  BOOST_TEST((sqrt(BigInterval(-2.0, -1.0)).is_whole()));
  BOOST_TEST((log(BigInterval(-1.0, 1.0)).is_whole()));
  BOOST_TEST(((BigInterval(1.0) / BigInterval(-1.0, 1.0)).is_whole()));
  BOOST_TEST((tan(BigInterval(1.5, 1.6)).is_whole()));
  BOOST_TEST((BigInterval(std::nan("")).is_whole()));
  // sin over a peak reaches 1; the precision guard restores the previous precision.
  BOOST_TEST(sin(BigInterval(1.5, 1.6)).hi_up() == 1.0);
  {
    const BigInterval::Precision more(300);
    BOOST_TEST(BigInterval::precision() == 300);
  }
  BOOST_TEST(BigInterval::precision() == 128);
}

// The solvers' fast-path intervals (kernel/src/detail/upward.hpp), computed with the rounding mode
// upward: every operation on random intervals (both signs, straddling 0, thin and wide, tiny and
// huge magnitudes) holds the oracle's exact results at the ends and at random inner points, and is
// no wider than the exact range plus a few ulps (a bound rounded the wrong way, or a sign case
// mixed up, fails one or the other).
BOOST_AUTO_TEST_CASE(upward_intervals_contain_the_exact_result) {
  using detail::Up;
  Rng rng(24);
  const auto draw = [&]() {
    const double scale = std::ldexp(1.0, static_cast<int>(rng.unit() * 80) - 40);
    const double a = (rng.unit() * 2 - 1) * scale;
    const double kind = rng.unit();
    if (kind < 0.2) return std::pair{a, a};                                   // a point
    if (kind < 0.4) return std::pair{a, std::nextafter(std::nextafter(a, INFINITY), INFINITY)};  // thin
    const double b = a + rng.unit() * scale * (kind < 0.7 ? 1e-6 : 2);        // narrow or wide
    return std::pair{a, b};
  };
  struct Op2 {
    const char* name;
    std::function<Up(const Up&, const Up&)> up;
    std::function<Big(const Big&, const Big&)> big;
  };
  const std::vector<Op2> ops2 = {
      {"+", [](const Up& a, const Up& b) { return a + b; }, [](const Big& a, const Big& b) -> Big { return a + b; }},
      {"-", [](const Up& a, const Up& b) { return a - b; }, [](const Big& a, const Big& b) -> Big { return a - b; }},
      {"*", [](const Up& a, const Up& b) { return a * b; }, [](const Big& a, const Big& b) -> Big { return a * b; }},
      {"/", [](const Up& a, const Up& b) { return a / b; }, [](const Big& a, const Big& b) -> Big { return a / b; }},
      {"min", [](const Up& a, const Up& b) { return min(a, b); },
       [](const Big& a, const Big& b) -> Big { return a < b ? a : b; }},
      {"max", [](const Up& a, const Up& b) { return max(a, b); },
       [](const Big& a, const Big& b) -> Big { return a > b ? a : b; }},
  };
  struct Op1 {
    const char* name;
    std::function<Up(const Up&)> up;
    std::function<Big(const Big&)> big;
  };
  const std::vector<Op1> ops1 = {
      {"square", [](const Up& a) { return square(a); }, [](const Big& a) -> Big { return a * a; }},
      {"sqrt", [](const Up& a) { return sqrt(a); }, [](const Big& a) -> Big { return sqrt(a); }},
      {"abs", [](const Up& a) { return abs(a); }, [](const Big& a) -> Big { return abs(a); }},
      {"-", [](const Up& a) { return -a; }, [](const Big& a) -> Big { return -a; }},
      {"sin", [](const Up& a) { return detail::up_sin(a); }, [](const Big& a) -> Big { return sin(a); }},
      {"cos", [](const Up& a) { return detail::up_cos(a); }, [](const Big& a) -> Big { return cos(a); }},
      {"exp", [](const Up& a) { return detail::up_exp(a); }, [](const Big& a) -> Big { return exp(a); }},
      {"log", [](const Up& a) { return detail::up_log(a); }, [](const Big& a) -> Big { return log(a); }},
  };
  std::size_t outside = 0, wide = 0, tested = 0;
  for (int k = 0; k < 20000; ++k) {
    const auto [al, ah] = draw();
    const auto [bl, bh] = draw();
    const double as[3] = {al, ah, al + (ah - al) * rng.unit()}, bs[3] = {bl, bh, bl + (bh - bl) * rng.unit()};
    for (const Op2& op : ops2) {
      Interval r;
      {
        const detail::RoundUpward upward;
        r = op.up(Up(al, ah), Up(bl, bh)).interval();
      }
      if (op.name[0] == '/' && bl <= 0 && bh >= 0) {
        BOOST_TEST((r.lo() == -INFINITY && r.hi() == INFINITY));
        continue;
      }
      Big lo_exact = 0, hi_exact = 0;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const Big e = op.big(Big(as[i]), Big(bs[j]));
          ++tested;
          if (!(Big(r.lo()) <= e && e <= Big(r.hi())) && ++outside <= 5)
            BOOST_ERROR("[" << al << ", " << ah << "] " << op.name << " [" << bl << ", " << bh << "] misses " << e);
          if (i + j == 0 || e < lo_exact) lo_exact = e;
          if (i + j == 0 || e > hi_exact) hi_exact = e;
        }
      // Not wider than the exact range over the ends (which is the range for + - * / min max over
      // a box's corners) plus four ulps of each bound.
      if (op.name[0] != '/' || true) {
        const double slack_lo = std::ldexp(std::fabs(static_cast<double>(lo_exact)), -50) + 1e-300;
        const double slack_hi = std::ldexp(std::fabs(static_cast<double>(hi_exact)), -50) + 1e-300;
        if ((Big(r.lo()) < lo_exact - Big(slack_lo) || Big(r.hi()) > hi_exact + Big(slack_hi)) && ++wide <= 5)
          BOOST_ERROR(op.name << ": [" << r.lo() << ", " << r.hi() << "] is wider than [" << lo_exact << ", "
                              << hi_exact << "]");
      }
    }
    for (const Op1& op : ops1) {
      if ((op.name == std::string("sqrt") || op.name == std::string("log")) && al <= 0) continue;
      if (op.name == std::string("exp") && ah > 700) continue;
      Interval r;
      {
        const detail::RoundUpward upward;
        r = op.up(Up(al, ah)).interval();
      }
      for (const double x : as) {
        const Big e = op.big(Big(x));
        ++tested;
        if (!(Big(r.lo()) <= e && e <= Big(r.hi())) && ++outside <= 5)
          BOOST_ERROR(op.name << "([" << al << ", " << ah << "]) misses " << e << " at " << x);
      }
    }
  }
  BOOST_TEST_MESSAGE(tested << " exact results checked against the upward intervals");
  BOOST_TEST(outside == 0u);
  BOOST_TEST(wide == 0u);
  // The rounding mode is restored.
  BOOST_TEST(std::fegetround() == FE_TONEAREST);
}

BOOST_AUTO_TEST_CASE(undefined_parts_give_the_whole_line) {
  const Expression f = Expression::parse("sqrt(x) + log(y) + 1/z");
  const Interval v = f.value(IntervalBox3{Interval(-1.0, 1.0), Interval(1.0, 2.0), Interval(1.0, 2.0)});
  BOOST_TEST((v.lo() == -INFINITY && v.hi() == INFINITY));
  const Interval w = f.value(IntervalBox3{Interval(1.0, 2.0), Interval(1.0, 2.0), Interval(-1.0, 1.0)});
  BOOST_TEST((w.lo() == -INFINITY && w.hi() == INFINITY));
  BOOST_TEST(expression_surface("x^2 + y^2 + z^2 - 4")->describe() == "implicit(\"x^2 + y^2 + z^2 - 4\")");
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::test
