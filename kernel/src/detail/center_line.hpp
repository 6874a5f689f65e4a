// The line of sphere centers of a triangle in space, o + u n (o the center of its circle, n =
// (b - a) x (c - a)), in doubles and enclosed in intervals from the exact points: shared by the
// certified solvers on implicit surfaces (surface.cpp) and on patches (patch.cpp).
#pragma once

#include <cmath>
#include <string>

#include <gq/kernel/error.hpp>
#include <gq/kernel/geometry.hpp>
#include <gq/kernel/predicates.hpp>
#include <gq/kernel/surface.hpp>

#include "formulas.hpp"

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


// The line in doubles, and the range of u: |u| |n| <= range_factor R (R the circumradius).
struct DoubleLine {
  Point3 o{};
  Vector3 n{};
  double reach = 0.0;
  bool ok = false;  // o, n and the range are finite
};

// Checks the input (throwing gq::Error naming `who`) and computes the line in doubles. Collinear
// vertices are rejected by require_not_collinear (below), which the solvers call only when the
// enclosure of 2 |n|^2 is not proven positive (a proven positive one rules collinearity out).
inline DoubleLine double_line(const Triangle3& t, double range_factor, const char* who) {
  const std::string w(who);
  if (!(range_factor > 0 && std::isfinite(range_factor))) throw Error(w + ": range_factor must be positive");
  if (!(is_finite(t.a) && is_finite(t.b) && is_finite(t.c))) throw Error(w + ": a vertex is not finite");
  DoubleLine l;
  const Point3 &a = t.a, &b = t.b, &c = t.c;
  const Vec3<double> db{b.x - a.x, b.y - a.y, b.z - a.z}, dc{c.x - a.x, c.y - a.y, c.z - a.z};
  double den = 0;
  const Vec3<double> du = circumcenter_offset(db, dc, den);
  l.o = {a.x + du.x, a.y + du.y, a.z + du.z};
  const Vec3<double> dn = cross(db, dc);
  l.n = {dn.x, dn.y, dn.z};
  l.reach = next_up(next_up(range_factor * std::hypot(du.x, du.y, du.z)) / std::hypot(l.n.x, l.n.y, l.n.z));
  l.ok = std::isfinite(l.reach) && l.reach > 0 && is_finite(l.o);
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
