// An independent check of gq::surface_circumcenter on a RandomSurface (random_expressions.hpp), in
// MPFR at 266 bits, shared by tests/kernel/surface_random.cpp and fuzz/fuzz_surface.cpp.
//
// The line of centers o + t n is computed from the exact double vertices (o the exact circumcenter
// in space, n = (b - a) x (c - a)), rounded only at 266 bits; the range is |t| |n| <= factor R with
// R the exact circumradius. Then, for the solver's answer:
//   certified, several_roots  Newton's method in MPFR from the returned t converges to a root r;
//             a sign change of F at r - eps and r + eps (eps 1e-26 of the range) proves a root
//             there, and both o + (r -+ eps) n lie within `bound` of the returned point (so the
//             root's center does: the distance is convex in t). r must be in range (up to 1e-9).
//             F is sampled at 64 points of the range in doubles, and a sign change there that MPFR
//             confirms at the same two parameters proves another root: wrong for certified
//             (which promises exactly one root in range), and for several_roots if that root is
//             nearer the plane than r.
//   no_root   F sampled at 64 points of the range in MPFR: a sign change proves the answer wrong.
//   uncertain nothing is promised.
// The ends of the range are ambiguous within a relative 1e-9 (the solver computes R and |n| in
// doubles), so samples stop there.
#pragma once

#include <gq/kernel/surface.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "random_expressions.hpp"

namespace gq::testing {

struct BigVector {
  Big x, y, z;
};

inline BigVector big_sub(const BigVector& a, const BigVector& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline BigVector big_cross(const BigVector& a, const BigVector& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline Big big_dot(const BigVector& a, const BigVector& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline BigVector big_point(const Point3& p) { return {Big(p.x), Big(p.y), Big(p.z)}; }

/// The line of sphere centers of a triangle, and its range.
struct BigLine {
  BigVector o, n;
  Big radius;  // the circumradius R
  Big reach;   // range_factor R / |n|: the range is |t| <= reach
};

/// o = a + (|c'|^2 (n x b') + |b'|^2 (c' x n)) / (2 |n|^2) with b' = b - a, c' = c - a, n = b' x c'.
inline BigLine big_line(const Triangle3& t, double range_factor) {
  const BigVector a = big_point(t.a), b = big_sub(big_point(t.b), a), c = big_sub(big_point(t.c), a);
  BigLine l;
  l.n = big_cross(b, c);
  const Big n2 = big_dot(l.n, l.n), b2 = big_dot(b, b), c2 = big_dot(c, c);
  const BigVector nb = big_cross(l.n, b), cn = big_cross(c, l.n);
  const Big den = 2 * n2;
  const BigVector off{(c2 * nb.x + b2 * cn.x) / den, (c2 * nb.y + b2 * cn.y) / den, (c2 * nb.z + b2 * cn.z) / den};
  l.o = {a.x + off.x, a.y + off.y, a.z + off.z};
  l.radius = sqrt(big_dot(off, off));
  l.reach = Big(range_factor) * l.radius / sqrt(n2);
  return l;
}

/// g(t) = F(o + t n) and g'(t).
inline Jet<Big, 1> big_g(const RandomSurface& s, const BigLine& l, const Big& t) {
  return s.at(std::array<Jet<Big, 1>, 3>{{{l.o.x + t * l.n.x, {l.n.x}}, {l.o.y + t * l.n.y, {l.n.y}}, {l.o.z + t * l.n.z, {l.n.z}}}});
}
inline Big big_g_value(const RandomSurface& s, const BigLine& l, const Big& t) {
  return s.at(std::array<Jet<Big, 0>, 3>{{{l.o.x + t * l.n.x, {}}, {l.o.y + t * l.n.y, {}}, {l.o.z + t * l.n.z, {}}}}).v;
}

/// The solver's answer for a triangle, and the case, printed for a failure report.
inline std::string describe_case(const RandomSurface& s, const Triangle3& t, const SurfaceCenter& c, double range_factor) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "  surface %s\n  triangle {%a, %a, %a}, {%a, %a, %a}, {%a, %a, %a}, range factor %a\n"
                "  answer %s, t = %a, point {%a, %a, %a}, bound %a, precision %d\n",
                s.name.c_str(), t.a.x, t.a.y, t.a.z, t.b.x, t.b.y, t.b.z, t.c.x, t.c.y, t.c.z, range_factor,
                to_string(c.status), c.t, c.point.x, c.point.y, c.point.z, c.bound, c.precision);
  return std::string(buf) + "  F = " + s.text + "\n";
}

/// The oracle's verdict: ok, or what is wrong.
struct Verdict {
  bool ok = true;
  std::string problem;
  double relative_bound = 0;  // bound / R, for certified and several_roots
  double used = 0;            // the true center's distance from the returned point / bound (<= 1)
};

namespace detail {

inline Verdict wrong(std::string what) {
  Verdict v;
  v.ok = false;
  v.problem = std::move(what);
  return v;
}

// |p - (o + t n)|^2 <= bound^2, exactly at 266 bits (bound^2 of a double is exact there).
inline bool within(const Point3& p, const BigLine& l, const Big& t, double bound) {
  const Big dx = Big(p.x) - (l.o.x + t * l.n.x), dy = Big(p.y) - (l.o.y + t * l.n.y), dz = Big(p.z) - (l.o.z + t * l.n.z);
  const Big b(bound);
  return dx * dx + dy * dy + dz * dz <= b * b;
}

inline bool opposite(const Big& a, const Big& b) { return (a <= 0 && b >= 0) || (a >= 0 && b <= 0); }

}  // namespace detail

/// Checks the answer `c` of gq::surface_circumcenter(surface of s, t, range_factor).
inline Verdict check_surface_center(const RandomSurface& s, const Triangle3& t, const SurfaceCenter& c,
                                    double range_factor) {
  const BigLine l = big_line(t, range_factor);
  const double reach = static_cast<double>(l.reach);
  const double inner = reach * (1 - 1e-9);  // the samples stay within the unambiguous range
  constexpr int samples = 64;
  auto sample_t = [&](int k) { return -inner + 2 * inner * k / (samples - 1); };

  if (c.status == CenterStatus::uncertain) return {};
  if (c.status == CenterStatus::no_root) {
    Big previous = big_g_value(s, l, Big(sample_t(0)));
    for (int k = 1; k < samples; ++k) {
      const Big next = big_g_value(s, l, Big(sample_t(k)));
      if (detail::opposite(previous, next)) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "no_root, but F changes sign between t = %a and %a (the range is |t| <= %a)",
                      sample_t(k - 1), sample_t(k), reach);
        return detail::wrong(buf);
      }
      previous = next;
    }
    return {};
  }

  // certified or several_roots: the root near the returned t.
  if (!(c.bound >= 0) || !std::isfinite(c.bound) || !is_finite(c.point) || !std::isfinite(c.t))
    return detail::wrong("a certified answer with a non-finite point, t or bound");
  const Big scale = abs(Big(c.t)) + l.reach;
  // Newton's method until a step is below 1e-14 of the scale: then (quadratic convergence) r is
  // within about 1e-28 of it, inside the bracket r -+ 1e-26. Should the sign change still not
  // show (a large second derivative), more steps and a wider bracket.
  Big r(c.t);
  auto newton = [&](const Big& small, int steps) {
    for (int k = 0; k < steps; ++k) {
      const Jet<Big, 1> j = big_g(s, l, r);
      if (j.d[0] == 0 || isnan(j.d[0]) || isnan(j.v)) return false;
      const Big step = j.v / j.d[0];
      r -= step;
      if (abs(step) <= small) return true;
    }
    return false;
  };
  if (!newton(scale * Big(1e-14), 60)) return detail::wrong("MPFR Newton from the returned t does not converge");
  Big eps = scale * Big(1e-26), lo = r - eps, hi = r + eps;
  bool bracketed = detail::opposite(big_g_value(s, l, lo), big_g_value(s, l, hi));
  if (!bracketed && newton(scale * Big(1e-40), 10)) {
    eps = scale * Big(1e-34);
    lo = r - eps;
    hi = r + eps;
    bracketed = detail::opposite(big_g_value(s, l, lo), big_g_value(s, l, hi));
  }
  char buf[256];
  if (!bracketed) {
    std::snprintf(buf, sizeof buf, "MPFR Newton from the returned t reaches t = %.17g, but F does not change sign there",
                  static_cast<double>(r));
    return detail::wrong(buf);
  }
  const BigVector d{Big(c.point.x) - (l.o.x + r * l.n.x), Big(c.point.y) - (l.o.y + r * l.n.y),
                    Big(c.point.z) - (l.o.z + r * l.n.z)};
  const double distance = static_cast<double>(sqrt(big_dot(d, d)));
  if (!detail::within(c.point, l, lo, c.bound) || !detail::within(c.point, l, hi, c.bound)) {
    std::snprintf(buf, sizeof buf, "the true center (t = %.17g) lies %.6g from the returned point, beyond the bound %.6g",
                  static_cast<double>(r), distance, c.bound);
    return detail::wrong(buf);
  }
  if (abs(r) > l.reach * (1 + Big(1e-9))) {
    std::snprintf(buf, sizeof buf, "the proven root t = %.17g lies beyond the range |t| <= %.17g", static_cast<double>(r),
                  reach);
    return detail::wrong(buf);
  }

  // Other roots: a sign change between samples in doubles, confirmed in MPFR at the same t.
  const Point3 od{static_cast<double>(l.o.x), static_cast<double>(l.o.y), static_cast<double>(l.o.z)};
  const Vector3 nd{static_cast<double>(l.n.x), static_cast<double>(l.n.y), static_cast<double>(l.n.z)};
  auto g_double = [&](double u) {
    const Point3 p = od + u * nd;
    return s.value(p);
  };
  double previous = g_double(sample_t(0));
  for (int k = 1; k < samples; ++k) {
    const double t0 = sample_t(k - 1), t1 = sample_t(k), next = g_double(t1);
    const bool change = (previous <= 0 && next >= 0) || (previous >= 0 && next <= 0);
    previous = next;
    if (!change) continue;
    if (!(Big(t1) < lo || Big(t0) > hi)) continue;  // the root found
    if (!detail::opposite(big_g_value(s, l, Big(t0)), big_g_value(s, l, Big(t1)))) continue;
    const bool nearer = std::max(std::fabs(t0), std::fabs(t1)) < abs(r) - eps;
    if (c.status == CenterStatus::certified || nearer) {
      std::snprintf(buf, sizeof buf, "%s with the root t = %.17g, but F changes sign between t = %a and %a (range %a)",
                    to_string(c.status), static_cast<double>(r), t0, t1, reach);
      return detail::wrong(buf);
    }
  }
  Verdict v;
  v.relative_bound = c.bound / static_cast<double>(l.radius);
  v.used = c.bound > 0 ? distance / c.bound : 0.0;
  return v;
}

}  // namespace gq::testing
