// The kernel's formulas written once over double, Interval, BigInterval and Rational (constructions.cpp and
// surface.cpp evaluate them in each).
#pragma once

#include <cmath>

#include <gq/kernel/big_interval.hpp>
#include <gq/kernel/interval.hpp>
#include <gq/kernel/number_types.hpp>

namespace gq::detail {

inline double sq(double x) noexcept { return x * x; }
inline Interval sq(const Interval& x) noexcept { return square(x); }
inline Rational sq(const Rational& x) { return Rational(x * x); }
inline BigInterval sq(const BigInterval& x) { return square(x); }

template <class T>
struct Vec2 {
  T x, y;
};

template <class T>
struct Vec3 {
  T x, y, z;
};

// The circumcenter of a, b, c relative to a, from b' = b - a and c' = c - a:
//   u = (c'y |b'|^2 - b'y |c'|^2, b'x |c'|^2 - c'x |b'|^2) / d,   d = 2 cross(b', c').
// d is returned too, for the caller's check that it is not zero.
template <class T>
Vec2<T> circumcenter_offset(const Vec2<T>& b, const Vec2<T>& c, T& d) {
  const T b2 = sq(b.x) + sq(b.y), c2 = sq(c.x) + sq(c.y);
  const T cr = b.x * c.y - b.y * c.x;
  d = cr + cr;
  return {T((c.y * b2 - b.y * c2) / d), T((b.x * c2 - c.x * b2) / d)};
}

template <class T>
Vec3<T> cross(const Vec3<T>& a, const Vec3<T>& b) {
  return {T(a.y * b.z - a.z * b.y), T(a.z * b.x - a.x * b.z), T(a.x * b.y - a.y * b.x)};
}

template <class T>
T norm2(const Vec3<T>& a) {
  return sq(a.x) + sq(a.y) + sq(a.z);
}

// The center of the circle through a, b, c in space, relative to a (b' = b - a, c' = c - a):
//   u = (|c'|^2 (n x b') + |b'|^2 (c' x n)) / (2 |n|^2),   n = b' x c'.
// den = 2 |n|^2 is returned too.
template <class T>
Vec3<T> circumcenter_offset(const Vec3<T>& b, const Vec3<T>& c, T& den) {
  const Vec3<T> n = cross(b, c);
  const T n2 = norm2(n), b2 = norm2(b), c2 = norm2(c);
  den = n2 + n2;
  const Vec3<T> nb = cross(n, b), cn = cross(c, n);
  return {T((c2 * nb.x + b2 * cn.x) / den), T((c2 * nb.y + b2 * cn.y) / den), T((c2 * nb.z + b2 * cn.z) / den)};
}

// An upper bound on sqrt(x^2 + y^2) for x, y >= 0, as max * sqrt(1 + (min/max)^2): no square of a
// tiny or huge number is formed, so it is tight at every scale.
inline double norm_up(double x, double y) noexcept {
  if (std::isnan(x) || std::isnan(y)) return INFINITY;
  const double hi = std::fmax(x, y), lo = std::fmin(x, y);
  if (hi == 0.0) return 0.0;
  if (std::isinf(hi)) return INFINITY;
  const double r = next_up(lo / hi);
  const double t = next_up(std::sqrt(next_up(1.0 + next_up(r * r))));
  return next_up(hi * t);
}

inline double norm_up(double x, double y, double z) noexcept { return norm_up(norm_up(x, y), z); }

}  // namespace gq::detail
