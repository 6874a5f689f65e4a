// What the construction suites share: deterministic generators, independent exact oracles for the
// constructed points (GMP rationals, mpq_class, from textbook formulas that differ from the
// kernel's), a 266-bit MPFR type for the irrational ones, containment checks, and a tally of the
// ratio bound / true error.
//
// The oracles deliberately share no code with kernel/src/constructions.cpp: circumcenters solve the
// perpendicular-bisector equations by Cramer's rule on absolute coordinates (the kernel works
// relative to a vertex), crossings intersect implicit line equations (the kernel parametrizes),
// splits form ((den - num) a + num b) / den.
#pragma once

#include <boost/multiprecision/mpfr.hpp>
#include <boost/test/unit_test.hpp>

#include <gmpxx.h>

#include <gq/kernel/constructions.hpp>
#include <gq/kernel/error.hpp>
#include <gq/kernel/filtered.hpp>

#include <exact_oracle.hpp>
#include <test_rng.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace gq::test {

// ---------------------------------------------------------------------------------------------
// Random input. The engine's output is fixed by the standard; the conversions are written out.

// Random points in [-1, 1)^2 and [-1, 1)^3.
inline Point2 random_point(Rng& rng) { return {rng.symmetric(), rng.symmetric()}; }
inline Point3 random_point3(Rng& rng) { return {rng.symmetric(), rng.symmetric(), rng.symmetric()}; }

// x moved by |ulps| units in the last place, towards +inf for ulps > 0.
inline double nudge(double x, int ulps) {
  const double to = ulps > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  for (int i = 0; i < std::abs(ulps); ++i) x = std::nextafter(x, to);
  return x;
}

inline Point2 scaled(const Point2& p, int s) { return {std::ldexp(p.x, s), std::ldexp(p.y, s)}; }
inline Point3 scaled(const Point3& p, int s) { return {std::ldexp(p.x, s), std::ldexp(p.y, s), std::ldexp(p.z, s)}; }
inline Triangle2 scaled(const Triangle2& t, int s) { return {scaled(t.a, s), scaled(t.b, s), scaled(t.c, s)}; }

// Multiplies t by 2^s if that is exact for every coordinate (returns false and leaves t otherwise).
inline bool scale_exactly(Triangle2& t, int s) {
  const Triangle2 u = scaled(t, s);
  const double in[6] = {t.a.x, t.a.y, t.b.x, t.b.y, t.c.x, t.c.y}, out[6] = {u.a.x, u.a.y, u.b.x, u.b.y, u.c.x, u.c.y};
  for (int i = 0; i < 6; ++i)
    if (!std::isfinite(out[i]) || std::ldexp(out[i], -s) != in[i]) return false;
  t = u;
  return true;
}
inline Triangle3 scaled(const Triangle3& t, int s) { return {scaled(t.a, s), scaled(t.b, s), scaled(t.c, s)}; }
inline Segment2 scaled(const Segment2& s, int e) { return {scaled(s.a, e), scaled(s.b, e)}; }

inline int oracle_orientation(const Point2& a, const Point2& b, const Point2& c) {
  return gq::testing::oracle_orient2d(a.data(), b.data(), c.data());
}
inline bool degenerate(const Triangle2& t) { return oracle_orientation(t.a, t.b, t.c) == 0; }

// The smallest angle in degrees, in double (for sorting inputs into categories only).
inline double oracle_smallest_angle_degrees(const Triangle2& t) {
  const auto angle = [](const Point2& o, const Point2& p, const Point2& q) {
    const double ux = p.x - o.x, uy = p.y - o.y, vx = q.x - o.x, vy = q.y - o.y;
    return std::atan2(std::fabs(ux * vy - uy * vx), ux * vx + uy * vy) * (180.0 / 3.14159265358979323846);
  };
  return std::min({angle(t.a, t.b, t.c), angle(t.b, t.c, t.a), angle(t.c, t.a, t.b)});
}

// Random triangles with smallest angle at least min_degrees, in [-1, 1)^2.
inline Triangle2 well_shaped_triangle(Rng& rng, double min_degrees = 10.0) {
  for (;;) {
    const Triangle2 t{random_point(rng), random_point(rng), random_point(rng)};
    if (!degenerate(t) && oracle_smallest_angle_degrees(t) >= min_degrees) return t;
  }
}

// Skinny triangles: c at a random point of the line ab, then moved off it by a relative 10^-d for d
// in [2, 14], or by 1 to 3 ulps in one coordinate (nearly collinear); or two vertices very close
// (a needle). Never exactly degenerate.
inline Triangle2 skinny_triangle(Rng& rng) {
  for (;;) {
    const Point2 a = random_point(rng), b = random_point(rng);
    const double f = 3.0 * rng.unit() - 1.0;
    Point2 c{a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)};
    Triangle2 t;
    switch (rng.small(0, 2)) {
      case 0: {
        const double off = std::pow(10.0, -rng.small(2, 14));
        c = {c.x - off * (b.y - a.y), c.y + off * (b.x - a.x)};
        t = {a, b, c};
        break;
      }
      case 1: {
        const int ulps = rng.small(1, 3) * (rng.small(0, 1) ? 1 : -1);
        if (rng.small(0, 1)) c.x = nudge(c.x, ulps);
        else c.y = nudge(c.y, ulps);
        t = {a, b, c};
        break;
      }
      default: {
        const double d = std::pow(10.0, -rng.small(4, 12));
        t = {a, {a.x + d * rng.symmetric(), a.y + d * rng.symmetric()}, b};
        break;
      }
    }
    if (!degenerate(t)) return t;
  }
}

// Small integer lattice triangles times 2^-1074: every coordinate subnormal.
inline Triangle2 subnormal_triangle(Rng& rng) {
  for (;;) {
    const auto p = [&] {
      return Point2{rng.small(-1000, 1000) * std::numeric_limits<double>::denorm_min(),
                    rng.small(-1000, 1000) * std::numeric_limits<double>::denorm_min()};
    };
    const Triangle2 t{p(), p(), p()};
    if (!degenerate(t)) return t;
  }
}

// A triangle of extent about 1 around a random point near (2^40, 2^40) (coordinates rounded to
// the doubles there, spaced 2^-12).
inline Triangle2 far_triangle(Rng& rng) {
  for (;;) {
    const Point2 o{0x1p40 * (1.0 + rng.unit()), 0x1p40 * (1.0 + rng.unit())};
    const Triangle2 w = well_shaped_triangle(rng);
    const Triangle2 t{{o.x + w.a.x, o.y + w.a.y}, {o.x + w.b.x, o.y + w.b.y}, {o.x + w.c.x, o.y + w.c.y}};
    if (!degenerate(t)) return t;
  }
}

inline double max_abs(std::initializer_list<double> xs) {
  double m = 0.0;
  for (const double x : xs) m = std::max(m, std::fabs(x));
  return m;
}
inline double size_of(const Triangle2& t) { return max_abs({t.a.x, t.a.y, t.b.x, t.b.y, t.c.x, t.c.y}); }

// ---------------------------------------------------------------------------------------------
// Exact oracles.

struct Q2 {
  mpq_class x, y;
};
struct Q3 {
  mpq_class x, y, z;
};

inline mpq_class q(double x) { return mpq_class(x); }

// The circumcenter from 2 (b - a) . x = |b|^2 - |a|^2 and 2 (c - a) . x = |c|^2 - |a|^2.
inline Q2 oracle_circumcenter(const Triangle2& t) {
  const mpq_class ax = q(t.a.x), ay = q(t.a.y), bx = q(t.b.x), by = q(t.b.y), cx = q(t.c.x), cy = q(t.c.y);
  const mpq_class m11 = 2 * (bx - ax), m12 = 2 * (by - ay), m21 = 2 * (cx - ax), m22 = 2 * (cy - ay);
  const mpq_class r1 = bx * bx + by * by - ax * ax - ay * ay, r2 = cx * cx + cy * cy - ax * ax - ay * ay;
  const mpq_class det = m11 * m22 - m12 * m21;
  return {(r1 * m22 - m12 * r2) / det, (m11 * r2 - r1 * m21) / det};
}

inline mpq_class det3(const mpq_class m[3][3]) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

// The center of the circle through a, b, c in space: equidistant from a and b, from a and c, and in
// the plane n . x = n . a with n = (b - a) x (c - a); Cramer's rule.
inline Q3 oracle_circumcenter(const Triangle3& t) {
  const mpq_class a[3] = {q(t.a.x), q(t.a.y), q(t.a.z)}, b[3] = {q(t.b.x), q(t.b.y), q(t.b.z)},
                  c[3] = {q(t.c.x), q(t.c.y), q(t.c.z)};
  mpq_class u[3], v[3];
  for (int i = 0; i < 3; ++i) {
    u[i] = b[i] - a[i];
    v[i] = c[i] - a[i];
  }
  const mpq_class n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  mpq_class m[3][3], r[3];
  r[0] = r[1] = r[2] = 0;
  for (int i = 0; i < 3; ++i) {
    m[0][i] = 2 * u[i];
    m[1][i] = 2 * v[i];
    m[2][i] = n[i];
    r[0] += b[i] * b[i] - a[i] * a[i];
    r[1] += c[i] * c[i] - a[i] * a[i];
    r[2] += n[i] * a[i];
  }
  const mpq_class det = det3(m);
  mpq_class out[3];
  for (int col = 0; col < 3; ++col) {
    mpq_class mc[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) mc[i][j] = j == col ? r[i] : m[i][j];
    out[col] = det3(mc) / det;
  }
  return {out[0], out[1], out[2]};
}

// The crossing of the supporting lines, from A x + B y = C for each. Pre: not parallel.
inline Q2 oracle_line_crossing(const Segment2& s, const Segment2& t) {
  const mpq_class a1 = q(s.b.y) - q(s.a.y), b1 = q(s.a.x) - q(s.b.x), c1 = a1 * q(s.a.x) + b1 * q(s.a.y);
  const mpq_class a2 = q(t.b.y) - q(t.a.y), b2 = q(t.a.x) - q(t.b.x), c2 = a2 * q(t.a.x) + b2 * q(t.a.y);
  const mpq_class det = a1 * b2 - a2 * b1;
  return {(c1 * b2 - c2 * b1) / det, (a1 * c2 - a2 * c1) / det};
}

inline Q2 oracle_split(const Segment2& s, int num, int den) {
  return {((den - num) * q(s.a.x) + num * q(s.b.x)) / den, ((den - num) * q(s.a.y) + num * q(s.b.y)) / den};
}

inline bool equal(const ExactPoint2& p, const Q2& e) {
  // Rational (Boost over mpq_t) and mpq_class hold the same canonical mpq_t.
  return mpq_equal(p.x().backend().data(), e.x.get_mpq_t()) != 0 && mpq_equal(p.y().backend().data(), e.y.get_mpq_t()) != 0;
}

inline Q2 to_q(const ExactPoint2& p) {
  Q2 r;
  mpq_set(r.x.get_mpq_t(), p.x().backend().data());
  mpq_set(r.y.get_mpq_t(), p.y().backend().data());
  return r;
}

// |p - e|^2 and the check |p - e| <= err, exactly.
inline mpq_class squared_distance(const Point2& p, const Q2& e) {
  const mpq_class dx = q(p.x) - e.x, dy = q(p.y) - e.y;
  return dx * dx + dy * dy;
}
inline mpq_class squared_distance(const Point3& p, const Q3& e) {
  const mpq_class dx = q(p.x) - e.x, dy = q(p.y) - e.y, dz = q(p.z) - e.z;
  return dx * dx + dy * dy + dz * dz;
}
template <class P, class E>
bool within(const P& p, double err, const E& e) {
  return err >= 0.0 && squared_distance(p, e) <= q(err) * q(err);
}

// ---------------------------------------------------------------------------------------------
// MPFR at 80 decimal digits (266 bits), for the irrational constructions.

using Big = boost::multiprecision::number<boost::multiprecision::mpfr_float_backend<80>>;

inline Big big(const mpq_class& x) {
  Big r;
  mpfr_set_q(r.backend().data(), x.get_mpq_t(), MPFR_RNDN);
  return r;
}
inline Big big(double x) { return Big(x); }

// Relative precision of Big: results accurate to a few units of 2^-266 relative to their
// magnitude, so comparisons allow 2^-240 of it.
inline Big slack(const Big& magnitude) { return abs(magnitude) * Big(0x1p-240) + ldexp(Big(1), -2400); }

// The true error |p - e|, rounded (for the tightness tally; MPFR, so nothing under- or overflows).
template <class P, class E>
double true_error(const P& p, const E& e) {
  return static_cast<double>(Big(sqrt(big(mpq_class(squared_distance(p, e))))));
}

struct B2 {
  Big x, y;
};

inline B2 big(const Q2& p) { return {big(p.x), big(p.y)}; }

inline Big distance(const Point2& p, const B2& e) {
  const Big dx = big(p.x) - e.x, dy = big(p.y) - e.y;
  return sqrt(dx * dx + dy * dy);
}
inline bool within(const Point2& p, double err, const B2& e) {
  return err >= 0.0 && distance(p, e) <= big(err) + slack(abs(e.x) + abs(e.y));
}
inline bool within(double v, double err, const Big& e) { return err >= 0.0 && abs(big(v) - e) <= big(err) + slack(e); }

inline Big pi() {
  Big p;
  mpfr_const_pi(p.backend().data(), MPFR_RNDN);
  return p;
}

// ---------------------------------------------------------------------------------------------
// Tightness: the ratio bound / true error over the cases whose result was not exact.

class Tightness {
 public:
  explicit Tightness(std::string label) : label_(std::move(label)) {}
  void add(double bound, double error) {
    ++cases_;
    if (error > 0.0) {
      ratios_.push_back(bound / error);
    } else {
      ++exact_;
    }
  }
  double median() {
    if (ratios_.empty()) return 0.0;
    std::sort(ratios_.begin(), ratios_.end());
    return ratios_[ratios_.size() / 2];
  }
  // Prints the tally; a category with fewer than min_cases cases tests too little and fails.
  void report(long min_cases = 500) {
    BOOST_TEST(cases_ >= min_cases, label_ << ": only " << cases_ << " cases");
    const double med = median();
    char line[256];
    if (ratios_.empty()) {
      std::snprintf(line, sizeof line, "%ld cases, all exact", cases_);
    } else {
      std::snprintf(line, sizeof line, "%ld cases (%ld with true error 0 as a double): bound / true error min %.3g, median %.3g, 90%% %.3g, max %.3g",
                    cases_, exact_, ratios_.front(), med, ratios_[ratios_.size() * 9 / 10], ratios_.back());
    }
    BOOST_TEST_MESSAGE(label_ << ": " << line);
  }

 private:
  std::string label_;
  long cases_ = 0, exact_ = 0;
  std::vector<double> ratios_;
};

// How often a named StageCounters decided at each stage (0 if none has that name).
inline std::uint64_t decided(const char* name, int stage) {
  for (const StageCounters* c : all_stage_counters())
    if (std::string(c->name()) == name) return c->decided(stage);
  return 0;
}

inline std::string describe(const Point2& p) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%a, %a)", p.x, p.y);
  return buf;
}
inline std::string describe(const Triangle2& t) { return describe(t.a) + " " + describe(t.b) + " " + describe(t.c); }
inline std::string describe(const Segment2& s) { return describe(s.a) + " " + describe(s.b); }
inline std::string describe(const Point3& p) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "(%a, %a, %a)", p.x, p.y, p.z);
  return buf;
}
inline std::string describe(const Triangle3& t) { return describe(t.a) + " " + describe(t.b) + " " + describe(t.c); }

}  // namespace gq::test
