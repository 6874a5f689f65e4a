// Exact oracles for the kernel's predicates and constructions, in GMP rationals, written from the
// definitions and sharing no code with the kernel. Used by tests/kernel and fuzz/fuzz_kernel.
#pragma once

#include <gmpxx.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace gq::testing {

struct QPoint {
  mpq_class x, y;
};
inline bool operator==(const QPoint& a, const QPoint& b) { return a.x == b.x && a.y == b.y; }
inline QPoint qpoint(const double* p) { return {mpq_class(p[0]), mpq_class(p[1])}; }

/// sign((a - b) . (c - b))
inline int oracle_dot(const QPoint& a, const QPoint& b, const QPoint& c) {
  return sgn((a.x - b.x) * (c.x - b.x) + (a.y - b.y) * (c.y - b.y));
}

inline mpq_class squared_distance(const QPoint& a, const QPoint& b) {
  return (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y);
}

/// The common points of two closed segments: count 0 (none), 1 (the point p) or 2 (infinitely many).
struct CommonPoints {
  int count = 0;
  QPoint p;
};

/// By parametrising both segments with rationals (Cramer's rule), and for parallel or degenerate
/// ones by collecting the endpoints that lie on the other segment.
inline CommonPoints common_points(const QPoint& a, const QPoint& b, const QPoint& c, const QPoint& d) {
  auto on = [](const QPoint& p, const QPoint& u, const QPoint& v) {  // p on the closed segment uv
    const mpq_class cr = (u.x - p.x) * (v.y - p.y) - (u.y - p.y) * (v.x - p.x);
    const mpq_class dt = (u.x - p.x) * (v.x - p.x) + (u.y - p.y) * (v.y - p.y);
    return cr == 0 && dt <= 0;
  };
  CommonPoints out;
  const mpq_class rx = b.x - a.x, ry = b.y - a.y, sx = d.x - c.x, sy = d.y - c.y;
  const mpq_class den = rx * sy - ry * sx;
  if (den != 0) {
    const mpq_class t = ((c.x - a.x) * sy - (c.y - a.y) * sx) / den;
    const mpq_class u = ((c.x - a.x) * ry - (c.y - a.y) * rx) / den;
    if (t >= 0 && t <= 1 && u >= 0 && u <= 1) {
      out.count = 1;
      out.p = {a.x + t * rx, a.y + t * ry};
    }
    return out;
  }
  std::vector<QPoint> pts;
  for (const QPoint& p : {a, b})
    if (on(p, c, d)) pts.push_back(p);
  for (const QPoint& p : {c, d})
    if (on(p, a, b)) pts.push_back(p);
  for (const QPoint& p : pts) {
    if (out.count == 0) {
      out.count = 1;
      out.p = p;
    } else if (!(p == out.p)) {
      out.count = 2;
    }
  }
  return out;
}

/// sin^2 of the smallest angle of abc as num / den = D^2 shortest / (La Lb Lc), with D twice the
/// signed area, La, Lb, Lc the squared edge lengths and shortest the least of them (sin A = |BC| / 2R
/// and R = |BC| |CA| |AB| / (2 |D|)).
struct SmallestAngleSine2 {
  mpq_class num, den;
};
inline SmallestAngleSine2 smallest_angle_sine2(const QPoint& a, const QPoint& b, const QPoint& c) {
  const mpq_class D = (a.x - c.x) * (b.y - c.y) - (a.y - c.y) * (b.x - c.x);
  const mpq_class la = squared_distance(b, c), lb = squared_distance(a, c), lc = squared_distance(a, b);
  mpq_class shortest = la;
  if (lb < shortest) shortest = lb;
  if (lc < shortest) shortest = lc;
  return {D * D * shortest, la * lb * lc};
}

/// "The smallest angle of abc is below 30 degrees": sin^2 < 1/4; degenerate triangles (D = 0) are below.
inline bool oracle_below_30(const QPoint& a, const QPoint& b, const QPoint& c) {
  const SmallestAngleSine2 s = smallest_angle_sine2(a, b, c);
  return s.num == 0 || 4 * s.num < s.den;
}

/// The smallest angle of abc in degrees, in long double (atan2 of the cross and dot products at
/// each corner): for the angle bounds other than 30 degrees, which have no rational test.
inline long double smallest_angle_long(const double* a, const double* b, const double* c) {
  const double* p[3] = {a, b, c};
  long double best = 180;
  for (int i = 0; i < 3; ++i) {
    const double *o = p[i], *u = p[(i + 1) % 3], *w = p[(i + 2) % 3];
    const long double ux = static_cast<long double>(u[0]) - o[0], uy = static_cast<long double>(u[1]) - o[1];
    const long double wx = static_cast<long double>(w[0]) - o[0], wy = static_cast<long double>(w[1]) - o[1];
    best = std::min(best, std::atan2(std::fabs(ux * wy - uy * wx), ux * wx + uy * wy) * 180 / 3.141592653589793238462643383279L);
  }
  return best;
}

/// The circumcenter by Cramer's rule on absolute coordinates: |x - a|^2 = |x - b|^2 = |x - c|^2 is
/// the linear system 2 (b - a) . x = |b|^2 - |a|^2, 2 (c - a) . x = |c|^2 - |a|^2. Pre: not collinear.
inline QPoint oracle_circumcenter(const QPoint& a, const QPoint& b, const QPoint& c) {
  const mpq_class a11 = 2 * (b.x - a.x), a12 = 2 * (b.y - a.y), a21 = 2 * (c.x - a.x), a22 = 2 * (c.y - a.y);
  const mpq_class r1 = b.x * b.x + b.y * b.y - a.x * a.x - a.y * a.y;
  const mpq_class r2 = c.x * c.x + c.y * c.y - a.x * a.x - a.y * a.y;
  const mpq_class det = a11 * a22 - a12 * a21;
  return {(r1 * a22 - r2 * a12) / det, (a11 * r2 - a21 * r1) / det};
}

}  // namespace gq::testing
