// The line of sphere centers of a triangle in space, o + u n (o the center of its circle, n =
// (b - a) x (c - a)), in doubles and enclosed in intervals from the exact points: shared by the
// certified solvers on implicit surfaces (surface.cpp) and on patches (patch.cpp).
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <string>

#include <gq/kernel/error.hpp>
#include <gq/kernel/geometry.hpp>
#include <gq/kernel/number_types.hpp>
#include <gq/kernel/predicates.hpp>
#include <gq/kernel/surface.hpp>

#include "formulas.hpp"
#include "upward.hpp"

namespace gq::detail {

// The line of centers o + u n, with o and n enclosed in I from the exact points.
template <class I>
struct Line {
  Vec3<I> o, n;
  I den;  // 2 |n|^2: positive (proven) unless the enclosure is too wide
};

template <class I>
Line<I> enclose_line(const Triangle3& t) {
  const Point3 &a = t.a, &b = t.b, &c = t.c;
  const Vec3<I> ib{I(b.x) - I(a.x), I(b.y) - I(a.y), I(b.z) - I(a.z)};
  const Vec3<I> ic{I(c.x) - I(a.x), I(c.y) - I(a.y), I(c.z) - I(a.z)};
  // o = a + (|c'|^2 (n x b') + |b'|^2 (c' x n)) / (2 |n|^2), n = b' x c' (circumcenter_offset's
  // formula), written as a + ((|b'|^2 c' - |c'|^2 b') x n) / (2 |n|^2): one cross product fewer.
  Line<I> l;
  l.n = cross(ib, ic);
  const I n2 = norm2(l.n), b2 = norm2(ib), c2 = norm2(ic);
  l.den = n2 + n2;
  const Vec3<I> w{b2 * ic.x - c2 * ib.x, b2 * ic.y - c2 * ib.y, b2 * ic.z - c2 * ib.z};
  const Vec3<I> wn = cross(w, l.n);
  l.o = {I(a.x) + wn.x / l.den, I(a.y) + wn.y / l.den, I(a.z) + wn.z / l.den};
  return l;
}

// The box o + u n over the interval u.
template <class I>
IBox3<I> along(const Line<I>& l, const I& u) {
  return {l.o.x + u * l.n.x, l.o.y + u * l.n.y, l.o.z + u * l.n.z};
}

// Collinear vertices, decided exactly: every projection to a coordinate plane is degenerate.
inline bool collinear(const Triangle3& t) {
  const auto projected = [&](double Point3::*u, double Point3::*v) {
    return orientation(Point2{t.a.*u, t.a.*v}, Point2{t.b.*u, t.b.*v}, Point2{t.c.*u, t.c.*v}) == Sign::zero;
  };
  return projected(&Point3::x, &Point3::y) && projected(&Point3::y, &Point3::z) && projected(&Point3::z, &Point3::x);
}


// The line in doubles, the range of u: |u| |n| <= range_factor R (R the circumradius), and proven
// bounds on the rounding in o and n.
struct DoubleLine {
  Point3 o;
  Vector3 n;
  double reach;
  bool ok;  // o, n and the range are finite
  // |o - o*| <= eo and |n - n*| <= en (norms, so every coordinate too), o* and n* the exact line of the exact
  // vertices, when `bounded` (see double_line: not for extreme coordinates or a nearly
  // collinear triangle); den = 2 |n|^2 within eden of the exact one. (No member initializers:
  // double_line sets what it computes, and zeroing the rest cost a tenth of a solve.)
  bool bounded;
  double eo, en;
  double n_len;  // at least |n|
  double den, eden;
};

// Whether x is 0 or within [2^-108, 2^100) in magnitude (its exponent field within [915, 1122]):
// then it is a multiple of 2^-160, and double_line's products cannot underflow or overflow (see
// there). Branch-free, for the nine coordinates together.
inline unsigned moderate(double x) noexcept {  // 1 or 0 (a number, so that nine combine by &)
  const std::uint64_t m = std::bit_cast<std::uint64_t>(x) << 1;  // without the sign
  return static_cast<unsigned>(m == 0) | static_cast<unsigned>(m - (std::uint64_t{915} << 53) < (std::uint64_t{208} << 53));
}

// double_line's bounds (see its comment, below), from its intermediate results; false when the triangle is too
// nearly collinear for them (E_den above 2^-20 den).
inline bool add_bounds(DoubleLine& l, double b2, double c2, double n2, double den, double inv, double rn,
                       double& du_relative) {
  constexpr double u = 0x1p-53;
  const double lb = std::sqrt(b2), lc = std::sqrt(c2), ln = std::sqrt(n2), bc = lb * lc;
  const double e_n = 5 * u * bc;
  const double e_den = 2 * (e_n * (2 * ln + e_n) + 3 * u * n2);
  if (!(e_den <= 0x1p-20 * den)) return false;
  const double lw = bc * (lb + lc);  // (an upper bound on |w|)
  const double e_w = 10 * u * lw;
  const double e_wn = lw * e_n + e_w * (ln + e_n) + 3 * u * lw * ln;
  const double ldu = rn * ln;  // |du| = (|du| / |n|) |n|
  constexpr double grow = 1 + 0x1p-17;
  const double e_du = (ldu * e_den + e_wn) * inv + 2 * u * ldu;
  const double lo = std::fabs(l.o.x) + std::fabs(l.o.y) + std::fabs(l.o.z);  // (at least |o|)
  l.eo = (e_du + u * lo) * grow + 0x1p-1020;
  l.en = e_n * grow;
  l.n_len = ln * grow;
  l.den = den;
  l.eden = e_den * grow;
  l.bounded = std::isfinite(e_du) && std::isfinite(e_n);
  du_relative = e_du / ldu;  // (bounds the relative error of R in doubles, to first order)
  return l.bounded;
}

// range_factor R / |n| from the exact points, a little above: R^2 / |n|^2 = |w x n|^2 / (4 |n|^6)
// (double_line's names) enclosed in intervals, or computed in rationals when that enclosure is
// wider than 2^-40 of itself; `fallback` (the doubles' value) if neither is finite.
inline double careful_reach(const Triangle3& t, double range_factor, double fallback) {
  const Line<Interval> il = enclose_line<Interval>(t);
  const Interval dx = il.o.x - Interval(t.a.x), dy = il.o.y - Interval(t.a.y), dz = il.o.z - Interval(t.a.z);
  const Interval q = (square(dx) + square(dy) + square(dz)) / norm2(il.n);
  double r2n2 = q.hi();
  if (!(q.lo() > 0 && std::isfinite(q.hi()) && q.hi() <= q.lo() * (1 + 0x1p-40))) {
    const Rational ax = to_rational(t.a.x), ay = to_rational(t.a.y), az = to_rational(t.a.z);
    const Rational bx = to_rational(t.b.x) - ax, by = to_rational(t.b.y) - ay, bz = to_rational(t.b.z) - az;
    const Rational cx = to_rational(t.c.x) - ax, cy = to_rational(t.c.y) - ay, cz = to_rational(t.c.z) - az;
    const Rational nx = by * cz - bz * cy, ny = bz * cx - bx * cz, nz = bx * cy - by * cx;
    const Rational b2 = bx * bx + by * by + bz * bz, c2 = cx * cx + cy * cy + cz * cz, n2 = nx * nx + ny * ny + nz * nz;
    if (n2 == 0) return fallback;
    const Rational wx = b2 * cx - c2 * bx, wy = b2 * cy - c2 * by, wz = b2 * cz - c2 * bz;
    const Rational mx = wy * nz - wz * ny, my = wz * nx - wx * nz, mz = wx * ny - wy * nx;
    r2n2 = next_up(to_double_nearest(Rational((mx * mx + my * my + mz * mz) / (4 * n2 * n2 * n2))));
  }
  const double reach = range_factor * next_up(std::sqrt(r2n2)) * (1 + 0x1p-50);
  return std::isfinite(reach) && reach > 0 ? reach : fallback;
}

// Checks the input (throwing gq::Error naming `who`) and computes the line in doubles. Collinear
// vertices are rejected by require_not_collinear (below), which the solvers call only when the
// enclosure of 2 |n|^2 is not proven positive (a proven positive one rules collinearity out).
//
// The line, from B = b - a and C = c - a:
//   n = B x C,   o = a + (w x n) (1 / den),   w = |B|^2 C - |C|^2 B,   den = 2 |n|^2,
// with proven bounds from a running error analysis in Euclidean norms, written out per quantity.
// For a computed vector or number x and its exact value x*, E_x bounds |x - x*|; u = 2^-53. Each
// operation rounds by at most u times its result (rounding to nearest, no underflow: below); a
// fused multiply-add rounds once where the bounds count two roundings, so they hold with or
// without contraction. |x y| <= |x| |y| for cross products, so x y - x* y* is within
// |x| E_y + E_x (|y| + E_y), and the rounding of a computed cross product, 2u (|x_j| |y_k| +
// |x_k| |y_j|) per coordinate, is within 2 sqrt(2) u |x| |y| in norm. So
//   E_B = u |B|, E_C = u |C|
//   E_n   = 5u |B| |C|                       (2u propagated, 2 sqrt(2) u rounded: 4.83u)
//   E_b2  = 6u |B|^2,  E_c2 = 6u |C|^2       (2u propagated, 3u rounded)
//   E_den = 2 (E_n (2 |n| + E_n) + 3u |n|^2)
//   E_w   = 10u |B| |C| (|B| + |C|)          (b2 |C| + c2 |B|, times u + 6u + 2u)
//   E_wn  = |w| E_n + E_w (|n| + E_n) + 3u |w| |n|,   |w| <= |B| |C| (|B| + |C|)
//   E_du  = (|du| E_den + E_wn) / den + 2u |du|,   du = (w x n) (1 / den)
//   E_o   = E_du + u |o|                     (o = a + du rounded per coordinate)
// Each line is the exact propagation of the ones before up to factors 1 + O(u) (the constants
// leave room for them), except the quotient's, which is exact when divided by 1 - E_den / den: the
// bounds exist only when E_den <= 2^-20 den. So they are multiplied by 1 + 2^-17 at the end, which
// also covers their own rounding and the norms' (a few dozen operations). Every coordinate 0 or
// within [2^-108, 2^100) in magnitude (moderate()) makes every coordinate a multiple of 2^-160,
// and every product up to w x n a multiple of 2^-800 or 0 and below 2^510: nothing underflows or
// overflows before the quotient. Its underflow (at most 2^-1075) is covered by adding 2^-1021 to
// E_o. The bounds are norms', so they bound every coordinate. tests/kernel/surfaces.cpp checks the bounds against the exact line in rationals.
inline DoubleLine double_line(const Triangle3& t, double range_factor, const char* who) {
  if (!(range_factor > 0 && std::isfinite(range_factor))) throw Error(std::string(who) + ": range_factor must be positive");
  const Point3 &a = t.a, &b = t.b, &c = t.c;
  // (Moderate coordinates are finite; the others are checked.)
  const bool all_moderate = (moderate(a.x) & moderate(a.y) & moderate(a.z) & moderate(b.x) & moderate(b.y) &
                             moderate(b.z) & moderate(c.x) & moderate(c.y) & moderate(c.z)) != 0;
  if (!all_moderate && !(is_finite(a) && is_finite(b) && is_finite(c)))
    throw Error(std::string(who) + ": a vertex is not finite");
  DoubleLine l;
  l.bounded = false;
  const double bx = b.x - a.x, by = b.y - a.y, bz = b.z - a.z;
  const double cx = c.x - a.x, cy = c.y - a.y, cz = c.z - a.z;
  const double nx = by * cz - bz * cy, ny = bz * cx - bx * cz, nz = bx * cy - by * cx;
  const double b2 = bx * bx + by * by + bz * bz, c2 = cx * cx + cy * cy + cz * cz;
  const double n2 = nx * nx + ny * ny + nz * nz, den = n2 + n2;
  const double wx = b2 * cx - c2 * bx, wy = b2 * cy - c2 * by, wz = b2 * cz - c2 * bz;
  const double inv = 1 / den;
  const double dux = (wy * nz - wz * ny) * inv, duy = (wz * nx - wx * nz) * inv, duz = (wx * ny - wy * nx) * inv;
  l.o = {a.x + dux, a.y + duy, a.z + duz};
  l.n = {nx, ny, nz};
  const double r2 = dux * dux + duy * duy + duz * duz;
  // range_factor R / |n|, rounded up; the norms by hypot where their squares leave the normal range.
  double rn = std::sqrt(2 * r2 * inv);
  if (!(r2 > 0x1p-1000 && n2 > 0x1p-1000 && r2 < 0x1p1000 && n2 < 0x1p1000))
    rn = std::hypot(dux, duy, duz) / std::hypot(nx, ny, nz);
  l.reach = range_factor * rn * (1 + 0x1p-50);  // range_factor R / |n| in doubles, a little above
  l.ok = std::isfinite(l.reach) && l.reach > 0 && is_finite(l.o);
  if (!l.ok) return l;
  double du_relative = INFINITY;
  if (!(all_moderate && add_bounds(l, b2, c2, n2, den, inv, rn, du_relative))) l.bounded = false;
  // The doubles' R may be far off without the bounds (a nearly collinear triangle: o's rounding is
  // then of the order of R itself), and with it the range: it is then taken from the exact points.
  if (!(du_relative <= 0x1p-40)) l.reach = careful_reach(t, range_factor, l.reach);
  return l;
}

// The line enclosed from double_line's bounds (bounded), as Up intervals: under a RoundUpward.
inline Line<Up> bounded_line(const DoubleLine& d) {
  Line<Up> l;  // (every number finite: bounded)
  l.o = {Up::around(d.o.x, d.eo), Up::around(d.o.y, d.eo), Up::around(d.o.z, d.eo)};
  l.n = {Up::around(d.n.x, d.en), Up::around(d.n.y, d.en), Up::around(d.n.z, d.en)};
  l.den = Up::around(d.den, d.eden);
  return l;
}

// The middle of the box b (three coordinate intervals).
inline Point3 box_middle(const Interval b[3]) {
  return {b[0].lo() / 2 + b[0].hi() / 2, b[1].lo() / 2 + b[1].hi() / 2, b[2].lo() / 2 + b[2].hi() / 2};
}
// p, unless it is not finite or outside the box b: then b's middle. The solvers' returned point.
inline Point3 inside_or_middle(const Interval b[3], const Point3& p) {
  if (is_finite(p) && b[0].contains(p.x) && b[1].contains(p.y) && b[2].contains(p.z)) return p;
  return box_middle(b);
}
// The largest distance from p to a point of the box b, rounded up: the solvers' proven bound
// when b holds the exact answer.
inline double farthest_in_box(const Interval b[3], const Point3& p) {
  return norm_up(b[0].max_distance(p.x), b[1].max_distance(p.y), b[2].max_distance(p.z));
}

// Throws gq::Error naming `who` if the vertices are collinear (decided exactly).
inline void require_not_collinear(const Triangle3& t, const char* who) {
  if (collinear(t)) throw Error(std::string(who) + ": the triangle is degenerate (its vertices are collinear)");
}

}  // namespace gq::detail
