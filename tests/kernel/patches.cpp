// Parametric patches and boundary curves (<gq/kernel/patch.hpp>) against an independent oracle in
// MPFR at 266 bits. The line of centers o + t n is computed from the exact double inputs; the center
// is then found without the patch's parametrization where possible:
//   - cylinder and wing (surfaces swept along z): the profile (X(u), Y(u)) meets the line's shadow,
//     phi(u) = (Y(u) - o_y) n_x - (X(u) - o_x) n_y = 0, solved by Newton in MPFR and confirmed by a
//     sign change of phi on both sides; the wing's profile is the textbook NACA formula (thickness
//     from sqrt(x), the sign by surface, the angle by atan), written here apart from the library's;
//   - torus patch: the torus's implicit quartic along the line, Newton and a sign change.
// For every certified answer the oracle's center lies within the returned bound. Solver 2 (the
// equidistant curve point) is checked the same way on a sphere circle, an airfoil section and
// iso-parameter lines of a torus patch.
#define BOOST_TEST_MODULE kernel_patches
#include <boost/test/unit_test.hpp>

#include <gq/kernel/error.hpp>
#include <gq/kernel/patch.hpp>

#include <boost/multiprecision/mpfr.hpp>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "test_rng.hpp"

namespace gq::test {
namespace {

using Big = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<80>>;  // >= 266 bits

#if defined(__SANITIZE_ADDRESS__)
constexpr std::size_t count_divisor = 40;
#else
constexpr std::size_t count_divisor = 1;
#endif

struct BV {
  Big x, y, z;
};
BV bv(const Point3& p) { return {Big(p.x), Big(p.y), Big(p.z)}; }
BV sub(const BV& a, const BV& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
BV crossb(const BV& a, const BV& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }
Big dotb(const BV& a, const BV& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

struct BigLine {
  BV o, n;
  Big R;  // the circumradius
};

BigLine big_line(const Triangle3& t) {
  const BV a = bv(t.a), b = sub(bv(t.b), a), c = sub(bv(t.c), a);
  const BV n = crossb(b, c);
  const Big den = 2 * dotb(n, n);
  const BV nb = crossb(n, b), cn = crossb(c, n);
  const Big b2 = dotb(b, b), c2 = dotb(c, c);
  const BV u{(c2 * nb.x + b2 * cn.x) / den, (c2 * nb.y + b2 * cn.y) / den, (c2 * nb.z + b2 * cn.z) / den};
  return {{a.x + u.x, a.y + u.y, a.z + u.z}, n, sqrt(dotb(u, u))};
}

Big distance(const Point3& p, const BV& q) {
  const BV d = sub(bv(p), q);
  return sqrt(dotb(d, d));
}

// Newton on f from x0 (central-difference slope), then a sign change across x* -+ eps: the root.
bool big_root(const std::function<Big(const Big&)>& f, Big x0, Big scale, Big& root) {
  const Big h = Big("1e-45") * scale;
  for (int k = 0; k < 40; ++k) {
    const Big d = (f(x0 + h) - f(x0 - h)) / (2 * h);
    if (d == 0) return false;
    const Big step = f(x0) / d;
    x0 -= step;
    if (abs(step) < Big("1e-75") * scale) break;
  }
  const Big eps = Big("1e-70") * scale;
  const Big a = f(x0 - eps), b = f(x0 + eps);
  if (!((a <= 0 && b >= 0) || (a >= 0 && b <= 0))) return false;
  root = x0;
  return true;
}

// --- The profiles, in MPFR ------------------------------------------------------------------------------

void naca_profile(int naca, double chord, const Big& u, Big& X, Big& Y) {
  const Big m = Big((naca / 1000) / 100.0), p = Big(((naca / 100) % 10) / 10.0), t = Big((naca % 100) / 100.0);
  const Big x = u * u;
  const Big yt = 5 * t * (Big(0.2969) * sqrt(x) - Big(0.1260) * x - Big(0.3516) * x * x + Big(0.2843) * x * x * x -
                          Big(0.1036) * x * x * x * x);
  Big yc = 0, slope = 0;
  if (m != 0) {
    if (x < p) {
      yc = m / (p * p) * (2 * p * x - x * x);
      slope = 2 * m / (p * p) * (p - x);
    } else {
      yc = m / ((1 - p) * (1 - p)) * ((1 - 2 * p) + 2 * p * x - x * x);
      slope = 2 * m / ((1 - p) * (1 - p)) * (p - x);
    }
  }
  const Big theta = atan(slope);
  const int sign = u >= 0 ? 1 : -1;
  X = Big(chord) * (x - sign * yt * sin(theta));
  Y = Big(chord) * (yc + sign * yt * cos(theta));
}

// The oracle's center for a swept surface with profile(u) -> (X, Y), from the returned u.
bool swept_center(const BigLine& l, const std::function<void(const Big&, Big&, Big&)>& profile, double u, BV& center) {
  if (abs(l.n.x) + abs(l.n.y) == 0) return false;
  const auto phi = [&](const Big& w) -> Big {
    Big X, Y;
    profile(w, X, Y);
    return (Y - l.o.y) * l.n.x - (X - l.o.x) * l.n.y;
  };
  Big root;
  if (!big_root(phi, Big(u), Big(1), root)) return false;
  Big X, Y;
  profile(root, X, Y);
  const Big s = abs(l.n.x) >= abs(l.n.y) ? (X - l.o.x) / l.n.x : (Y - l.o.y) / l.n.y;
  center = {X, Y, l.o.z + s * l.n.z};
  return true;
}

bool torus_center(const BigLine& l, double R, double r, double t, BV& center) {
  const Big R2 = Big(R) * Big(R), r2 = Big(r) * Big(r);
  const auto g = [&](const Big& s) -> Big {
    const Big x = l.o.x + s * l.n.x, y = l.o.y + s * l.n.y, z = l.o.z + s * l.n.z;
    const Big q = x * x + y * y + z * z + R2 - r2;
    return q * q - 4 * R2 * (x * x + y * y);
  };
  Big root;
  if (!big_root(g, Big(t), Big(1) / sqrt(dotb(l.n, l.n)), root)) return false;
  center = {l.o.x + root * l.n.x, l.o.y + root * l.n.y, l.o.z + root * l.n.z};
  return true;
}

struct PatchCase {
  const char* name;
  std::shared_ptr<const ParametricPatch> patch;
  double u0, u1, v0, v1;  // where the triangles are drawn
  double certified_up_to;  // the largest size class whose triangles of 20 degrees or more must be certified
  std::function<bool(const BigLine&, const SurfaceCenter&, BV&)> oracle;
};

std::vector<PatchCase> patch_cases() {
  std::vector<PatchCase> cases;
  cases.push_back({"cylinder(1,2)", cylinder_patch(1, 2), 0.1, 6.1, 0.2, 1.8, 0.05,
                   [](const BigLine& l, const SurfaceCenter& c, BV& out) {
                     return swept_center(l, [](const Big& u, Big& X, Big& Y) { X = cos(u); Y = sin(u); },
                                         c.parameters.x, out);
                   }});
  cases.push_back({"torus_patch(1,0.3)", torus_patch(1, 0.3), 0.1, 6.1, 0.1, 6.1, 0.05,
                   [](const BigLine& l, const SurfaceCenter& c, BV& out) { return torus_center(l, 1, 0.3, c.t, out); }});
  cases.push_back({"wing(2412,1,3)", wing_patch(2412, 1, 3), -0.95, 0.95, 0.2, 2.8, 1e-3,
                   [](const BigLine& l, const SurfaceCenter& c, BV& out) {
                     return swept_center(l, [](const Big& u, Big& X, Big& Y) { naca_profile(2412, 1, u, X, Y); },
                                         c.parameters.x, out);
                   }});
  cases.push_back({"wing(0012,2,1)", wing_patch(12, 2, 1), -0.95, 0.95, 0.1, 0.9, 1e-3,
                   [](const BigLine& l, const SurfaceCenter& c, BV& out) {
                     return swept_center(l, [](const Big& u, Big& X, Big& Y) { naca_profile(12, 2, u, X, Y); },
                                         c.parameters.x, out);
                   }});
  return cases;
}

double smallest_angle_degrees(const Triangle3& t) {
  const Vector3 e[3] = {t.b - t.a, t.c - t.b, t.a - t.c};
  double best = 180;
  for (int i = 0; i < 3; ++i) {
    const Vector3 u = e[i], w = -1.0 * e[(i + 2) % 3];
    best = std::min(best, std::atan2(length(cross(u, w)), dot(u, w)) * 180 / std::numbers::pi);
  }
  return best;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(patch_circumcenter_contains_the_true_center)

// Random triangles at four parameter sizes on every built-in patch (10^5 per class and patch, a
// tenth under AddressSanitizer): every certified center holds the oracle's within its bound.
// Triangles of 20 degrees or more are certified in the classes up to 0.05 on the cylinder and the
// torus, and up to 1e-3 on the wings (whose leading edge has a radius of curvature near 0.016
// chord: a step of 0.05 in u there is larger than the surface's feature size, and its line may
// rightly miss it or cross it twice).
BOOST_AUTO_TEST_CASE(random_triangles) {
  Rng rng(41);
  for (const PatchCase& pc : patch_cases()) {
    for (const double size : {1e-6, 1e-3, 0.05, 0.3}) {
      const std::size_t n = 100000 / count_divisor;
      std::size_t certified = 0, outside = 0, missing = 0, shapely_other = 0, by[4] = {}, mpfr = 0;
      std::vector<double> relative;
      for (std::size_t i = 0; i < n; ++i) {
        const double u = pc.u0 + (pc.u1 - pc.u0) * rng.unit(), v = pc.v0 + (pc.v1 - pc.v0) * rng.unit();
        const double du = size * (0.5 + rng.unit()), dv = size * (0.5 + rng.unit()), turn = 6.283185307179586 * rng.unit();
        const std::array<Point2, 3> params{Point2{u, v}, Point2{u + du, v}, Point2{u + dv * std::cos(turn), v + dv * std::sin(turn)}};
        const Triangle3 t{pc.patch->point(params[0].x, params[0].y), pc.patch->point(params[1].x, params[1].y),
                          pc.patch->point(params[2].x, params[2].y)};
        SurfaceCenter c;
        try {
          c = surface_circumcenter(*pc.patch, t, params);
        } catch (const Error&) {
          continue;  // (collinear after rounding)
        }
        ++by[static_cast<int>(c.status)];
        if (c.precision > 53) ++mpfr;
        if (c.status != CenterStatus::certified) {
          if (size <= pc.certified_up_to && smallest_angle_degrees(t) >= 20) ++shapely_other;
          continue;
        }
        ++certified;
        const BigLine l = big_line(t);
        BV center;
        if (!pc.oracle(l, c, center)) {
          if (++missing <= 3) BOOST_ERROR(pc.name << ": the oracle found no root near a certified center");
          continue;
        }
        const Big d = distance(c.point, center);
        if (!(d <= Big(c.bound))) {
          if (++outside <= 5)
            BOOST_ERROR(pc.name << " size " << size << ": the true center lies " << static_cast<double>(d)
                                << " from the point, beyond the bound " << c.bound);
        }
        relative.push_back(c.bound / static_cast<double>(l.R));
      }
      std::sort(relative.begin(), relative.end());
      BOOST_TEST_MESSAGE(pc.name << " size " << size << ": " << certified << " certified, " << by[1] << " no root, "
                                 << by[2] << " several roots, " << by[3] << " uncertain (" << mpfr
                                 << " decided in MPFR); median bound / circumradius "
                                 << (relative.empty() ? 0.0 : relative[relative.size() / 2]));
      BOOST_TEST(outside == 0u, pc.name << " size " << size);
      BOOST_TEST(missing == 0u, pc.name << " size " << size);
      BOOST_TEST(shapely_other == 0u, pc.name << " size " << size << ": " << shapely_other
                                              << " triangles of 20 degrees or more not certified");
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(patch_statuses)

BOOST_AUTO_TEST_CASE(hard_cases) {
  const auto cyl = cylinder_patch(1, 2);
  // A large triangle round the cylinder: its circle is about the unit circle, its line of centers
  // the axis, which never meets the cylinder: no root, proven over the whole window.
  const std::array<Point2, 3> round{Point2{0, 0.5}, Point2{2.2, 0.5}, Point2{4.1, 0.5001}};
  const Triangle3 t{cyl->point(0, 0.5), cyl->point(2.2, 0.5), cyl->point(4.1, 0.5001)};
  BOOST_TEST((surface_circumcenter(*cyl, t, round).status == CenterStatus::no_root));
  // A triangle on the wing with a range of 100 circumradii: its line crosses the thin airfoil twice
  // (upper and lower surfaces, u = 0.51 and u = -0.51) within the window (u from -1 to 1 then; at
  // 40 circumradii the window stops at u = -0.508, and the answer is rightly certified).
  const auto wing = wing_patch(12, 1, 1);
  const std::array<Point2, 3> on_top{Point2{0.5, 0.3}, Point2{0.52, 0.3}, Point2{0.51, 0.32}};
  const Triangle3 top{wing->point(0.5, 0.3), wing->point(0.52, 0.3), wing->point(0.51, 0.32)};
  const SurfaceCenter two = surface_circumcenter(*wing, top, on_top, 100.0);
  BOOST_TEST_MESSAGE("wing, range 100 R: " << to_string(two.status));
  BOOST_TEST((two.status == CenterStatus::several_roots));
  // The same triangle with the default range: one root, certified, near the surface.
  const SurfaceCenter one = surface_circumcenter(*wing, top, on_top);
  BOOST_TEST((one.status == CenterStatus::certified));
  BOOST_TEST(one.bound < 1e-13);
  BOOST_TEST(one.parameters.x > 0.49);
  BOOST_TEST(one.parameters.x < 0.53);
  // Bad input.
  BOOST_CHECK_THROW(cylinder_patch(-1, 1), Error);
  BOOST_CHECK_THROW(wing_patch(2400, 1, 1), Error);
  BOOST_CHECK_THROW(wing_patch(2012, 1, 1), Error);
  BOOST_CHECK_THROW(torus_patch(0.3, 1), Error);
  BOOST_CHECK_THROW(surface_circumcenter(*cyl, {cyl->point(0, 0), cyl->point(0, 1), cyl->point(0, 2)},
                                         {Point2{0, 0}, Point2{0, 1}, Point2{0, 2}}),
                    Error);
  BOOST_TEST(wing->describe() == "wing(0012,1,1)");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(equidistant_points)

// h(s) = |C(s) - p|^2 - |C(s) - q|^2 in MPFR from the curve's formula; the oracle's root near the
// returned s, confirmed by a sign change.
void check_curve(const char* name, const SurfaceCurve& c, const std::function<BV(const Big&)>& big_curve, double s0,
                 double s1, std::size_t n, std::uint64_t seed) {
  Rng rng(seed);
  std::size_t certified = 0, outside = 0, missing = 0, other = 0;
  std::vector<double> bounds;
  for (std::size_t i = 0; i < n / count_divisor; ++i) {
    const double a = s0 + (s1 - s0) * rng.unit();
    const double gap = std::pow(10.0, -6 * rng.unit()) * (s1 - s0) / 4;
    const double b = std::min(s1, a + gap);
    if (!(b > a)) continue;
    const Point3 p = c.point(a), q = c.point(b);
    if (p == q) continue;
    const CurvePoint got = equidistant_point(c, p, q, a, b);
    if (got.status != CenterStatus::certified) {
      ++other;
      continue;
    }
    ++certified;
    const BV P = bv(p), Q = bv(q);
    const auto h = [&](const Big& s) -> Big {
      const BV x = big_curve(s);
      const BV dp = sub(x, P), dq = sub(x, Q);
      return dotb(dp, dp) - dotb(dq, dq);
    };
    Big root;
    if (!big_root(h, Big(got.s), Big(1), root)) {
      if (++missing <= 3) BOOST_ERROR(name << ": the oracle found no root near s = " << got.s);
      continue;
    }
    const Big d = distance(got.point, big_curve(root));
    if (!(d <= Big(got.bound)) && ++outside <= 5)
      BOOST_ERROR(name << ": the true point lies " << static_cast<double>(d) << " away, beyond " << got.bound);
    bounds.push_back(got.bound);
  }
  std::sort(bounds.begin(), bounds.end());
  BOOST_TEST_MESSAGE(name << ": " << certified << " certified, " << other << " other; median bound "
                          << (bounds.empty() ? 0.0 : bounds[bounds.size() / 2]));
  BOOST_TEST(outside == 0u, name);
  BOOST_TEST(missing == 0u, name);
  BOOST_TEST(other == 0u, name);
}

BOOST_AUTO_TEST_CASE(random_pairs_contain_the_true_point) {
  const double theta = 0.7;
  const auto circle = sphere_circle(2.0, theta);
  const double rs = 2.0 * std::sin(theta), rc = 2.0 * std::cos(theta);
  check_curve("circle on sphere(2)", *circle, [&](const Big& s) { return BV{Big(rs) * cos(s), Big(rs) * sin(s), Big(rc)}; },
              0, 6.2, 20000, 51);
  const auto section = airfoil_section(2412, 1, 3, 1.5);
  check_curve("airfoil section 2412 at z = 1.5", *section,
              [](const Big& u) {
                Big X, Y;
                naca_profile(2412, 1, u, X, Y);
                return BV{X, Y, Big(1.5)};
              },
              -0.98, 0.98, 20000, 52);
  const auto torus = torus_patch(1, 0.3);
  const auto meridian = iso_u_line(torus, 0.8), parallel = iso_v_line(torus, 2.0);
  check_curve("torus u = 0.8", *meridian,
              [](const Big& v) {
                const Big ring = 1 + Big(0.3) * cos(v);
                return BV{ring * cos(Big(0.8)), ring * sin(Big(0.8)), Big(0.3) * sin(v)};
              },
              0.05, 6.2, 20000, 53);
  check_curve("torus v = 2", *parallel,
              [](const Big& u) {
                const Big ring = 1 + Big(0.3) * cos(Big(2.0));
                return BV{ring * cos(u), ring * sin(u), Big(0.3) * sin(Big(2.0))};
              },
              0.05, 6.2, 20000, 54);
}

BOOST_AUTO_TEST_CASE(statuses) {
  const auto circle = sphere_circle(1.0, 1.0);
  const Point3 p = circle->point(0.0), q = circle->point(1.0);
  // The whole circle: the perpendicular bisector plane cuts it twice.
  BOOST_TEST((equidistant_point(*circle, p, q, 0.0, 6.28).status == CenterStatus::several_roots));
  // A range away from both crossings (at 0.5 and 0.5 + pi): none.
  BOOST_TEST((equidistant_point(*circle, p, q, 1.5, 3.0).status == CenterStatus::no_root));
  const CurvePoint mid = equidistant_point(*circle, p, q, 0.0, 1.0);
  BOOST_TEST((mid.status == CenterStatus::certified));
  BOOST_TEST(std::fabs(mid.s - 0.5) < 1e-12);
  BOOST_CHECK_THROW(equidistant_point(*circle, p, p, 0.0, 1.0), Error);
  BOOST_CHECK_THROW(equidistant_point(*circle, p, q, 1.0, 1.0), Error);
  BOOST_CHECK_THROW(sphere_circle(1.0, 0.0), Error);
  BOOST_CHECK_THROW(airfoil_section(2412, 1, 3, 4.0), Error);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::test
