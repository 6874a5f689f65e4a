// Constructions of <gq/kernel/constructions.hpp>: each result in double with a proven error bound.
//
// Two ways to a bound:
//   - Evaluated twice (circumcenters and circumradii in the fast path, off-centers, splits at 2^k):
//     the formula in double gives the returned value, the same formula in Interval (outward-rounded,
//     interval.hpp) an enclosure of the exact value; the bound is the distance from the double to
//     the farthest corner of the enclosure, every operation rounded up.
//   - Rational results (segment crossings, split points, exact circumcenters): computed exactly in
//     Rational, rounded to nearest, and the bound is |rounded - exact| per coordinate, evaluated
//     exactly and rounded up, combined into a Euclidean distance rounded up.
//
// Differences far from magnitude 1 are scaled by a power of two (exactly, or with outward rounding
// where the scaling itself is inexact) so that no square or product overflows or underflows at any
// input scale. When
// the interval enclosure of a circumcenter is unusable (the triangle is nearly collinear, so the
// denominator's enclosure contains zero or the enclosure is wider than max_relative_width of the
// result, or something overflowed), circumcenter() and circumradius() fall back to the exact
// rational circumcenter. Compiled with -ffp-contract=off: each double operation is rounded once.
#include <gq/kernel/constructions.hpp>
#include <gq/kernel/error.hpp>
#include <gq/kernel/number_types.hpp>

#include "detail/formulas.hpp"

#include <gmp.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <utility>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string>

namespace gq {

namespace {

// The fast circumcenter paths are chains of Interval operations; the compiler leaves them as calls
// unless asked, and inlining them all saves about a sixth of the time.
#if defined(__GNUC__) || defined(__clang__)
#define GQ_INLINE_ALL __attribute__((flatten))
#else
#define GQ_INLINE_ALL
#endif

// The fast circumcenter path is used only when its enclosure is at most this wide relative to the
// circumcenter's offset from a vertex; wider means a nearly collinear triangle, computed exactly.
constexpr double max_relative_width = 0x1p-26;

StageCounters circumcenter_counters("circumcenter", {"interval", "rational"});
StageCounters circumcenter3_counters("circumcenter (3D)", {"interval", "rational"});
StageCounters off_center_counters("off_center: circumcenter or off-center", {"interval", "rational"});

// ---------------------------------------------------------------------------------------------
// Input checks and messages.

[[noreturn]] void fail(const char* what, const char* message) { throw Error(std::string(what) + ": " + message); }

void require_finite(std::initializer_list<Point2> ps, const char* what) {
  for (const Point2& p : ps)
    if (!is_finite(p)) fail(what, "a coordinate is not finite");
}

void require_finite(std::initializer_list<Point3> ps, const char* what) {
  for (const Point3& p : ps)
    if (!is_finite(p)) fail(what, "a coordinate is not finite");
}

void require_triangle(const Triangle2& t, const char* what) {
  require_finite({t.a, t.b, t.c}, what);
  if (orientation(t.a, t.b, t.c) == Sign::zero) fail(what, "the triangle is degenerate (its vertices are collinear)");
}

// Collinear exactly when b' x c' = 0, i.e. when the three coordinate projections are all
// collinear (each orientation is the sign of one component of the cross product).
void require_triangle(const Triangle3& t, const char* what) {
  require_finite({t.a, t.b, t.c}, what);
  const auto xy = [](const Point3& p) { return Point2{p.x, p.y}; };
  const auto yz = [](const Point3& p) { return Point2{p.y, p.z}; };
  const auto zx = [](const Point3& p) { return Point2{p.z, p.x}; };
  if (orientation(xy(t.a), xy(t.b), xy(t.c)) == Sign::zero && orientation(yz(t.a), yz(t.b), yz(t.c)) == Sign::zero &&
      orientation(zx(t.a), zx(t.b), zx(t.c)) == Sign::zero)
    fail(what, "the triangle is degenerate (its vertices are collinear)");
}

void require_segment(const Segment2& s, const char* what) {
  require_finite({s.a, s.b}, what);
  if (s.a == s.b) fail(what, "the segment is degenerate (its endpoints coincide)");
}

// ---------------------------------------------------------------------------------------------
// Scaling by powers of two.

// 2^s for -1022 <= s <= 1023, built from its bits.
double pow2(int s) noexcept { return std::bit_cast<double>(static_cast<std::uint64_t>(s + 1023) << 52); }

// x 2^s rounded to nearest: exact unless the result is subnormal (or overflows).
double scale(double x, int s) noexcept { return (s >= -1022 && s <= 1023) ? x * pow2(s) : std::ldexp(x, s); }

// An interval containing v 2^s. Scaling a bound back undoes it exactly if and only if the scaling
// was exact (scaling up is exact short of overflow), so only inexact bounds step outward.
Interval scale(const Interval& v, int s) noexcept {
  if (s == 0) return v;
  double lo = scale(v.lo(), s), hi = scale(v.hi(), s);
  if (scale(lo, -s) != v.lo()) lo = next_down(lo);
  if (scale(hi, -s) != v.hi()) hi = next_up(hi);
  return {lo, hi};
}

// The binary exponent of the largest |x| (0 if all are zero); scaling by minus it brings that one
// into [1, 2).
int exponent_of_max(std::initializer_list<double> xs) noexcept {
  double m = 0.0;
  for (const double x : xs) m = std::fmax(m, std::fabs(x));
  return m == 0.0 ? 0 : std::ilogb(m);
}

// The same, but 0 when the largest |x| lies in [2^-window, 2^window]: a formula of degree k in such
// numbers (the largest of them) neither overflows nor underflows for k * window < 1000, so the
// common case skips the scaling.
int exponent_outside(std::initializer_list<double> xs, int window) noexcept {
  const int e = exponent_of_max(xs);
  return (e >= -window && e <= window) ? 0 : e;
}

bool finite(const Interval& v) noexcept { return std::isfinite(v.lo()) && std::isfinite(v.hi()); }

// q 2^k, exactly.
Rational times_pow2(const Rational& q, long k) {
  Rational r;
  if (k >= 0) {
    mpq_mul_2exp(r.backend().data(), q.backend().data(), static_cast<mp_bitcnt_t>(k));
  } else {
    mpq_div_2exp(r.backend().data(), q.backend().data(), static_cast<mp_bitcnt_t>(-k));
  }
  return r;
}

// ---------------------------------------------------------------------------------------------
// Error bounds. Each rounded operation is followed by next_up: round-to-nearest is off by at most
// half an ulp (subnormals included), so the next double up is at least the exact value.

using detail::norm_up;

// The largest distance from p to a point of the box ix x iy, rounded up.
double distance_bound(const Point2& p, const Interval& ix, const Interval& iy) noexcept {
  return norm_up(ix.max_distance(p.x), iy.max_distance(p.y));
}

// An upper bound on |x - q|.
double rounding_error(double x, const Rational& q) {
  const Rational d = abs(Rational(Rational(x) - q));
  return to_interval(d).hi();
}

// q to nearest, with the bound. Throws when the point is beyond the double range.
Approx2 rounded(const ExactPoint2& e, const char* what) {
  const Point2 p = e.rounded();
  if (!is_finite(p)) fail(what, "the result lies outside the range of double");
  return {p, norm_up(rounding_error(p.x, e.x()), rounding_error(p.y, e.y()))};
}

// An enclosure of sqrt(q) for q > 0 at any magnitude: q is scaled by an even power of two to about
// 1 (exactly), enclosed, square-rooted, and scaled back.
Interval sqrt_enclosure(const Rational& q) {
  const mpq_srcptr v = q.backend().data();
  const long nb = static_cast<long>(mpz_sizeinbase(mpq_numref(v), 2));
  const long db = static_cast<long>(mpz_sizeinbase(mpq_denref(v), 2));
  const long k = (nb - db) / 2;
  return scale(sqrt(to_interval(times_pow2(q, -2 * k))), static_cast<int>(k));
}

// A radius from its exact square: the midpoint of the enclosure of the square root.
Approx radius_from_square(const Rational& r2, const char* what) {
  const Interval ir = sqrt_enclosure(r2);
  const double r = 0.5 * ir.lo() + 0.5 * ir.hi();
  if (!std::isfinite(r) || !finite(ir)) fail(what, "the result lies outside the range of double");
  return {r, ir.max_distance(r)};
}

// ---------------------------------------------------------------------------------------------
// The formulas (detail/formulas.hpp), written once over double, Interval and Rational.

using detail::circumcenter_offset;
using detail::cross;
using detail::norm2;
using detail::sq;
using detail::Vec2;
using detail::Vec3;

// ---------------------------------------------------------------------------------------------
// Circumcenters.

// The circumcenter's offset from t.a in double and enclosed in intervals, both in units of 2^e.
struct FastOffset2 {
  Vec2<double> u{};
  Vec2<Interval> iu{};
  int e = 0;
};

// False when the enclosure is unusable (see the file comment).
GQ_INLINE_ALL bool fast_offset(const Triangle2& t, FastOffset2& out) noexcept {
  const Point2 &a = t.a, &b = t.b, &c = t.c;
  const double bx = b.x - a.x, by = b.y - a.y, cx = c.x - a.x, cy = c.y - a.y;
  if (!(std::isfinite(bx) && std::isfinite(by) && std::isfinite(cx) && std::isfinite(cy))) return false;
  // Degree 3 over degree 2: scaled unless the differences lie within 2^+-250.
  const int e = exponent_outside({bx, by, cx, cy}, 250), s = -e;
  double d = 0.0;
  out.u = circumcenter_offset(Vec2<double>{scale(bx, s), scale(by, s)}, Vec2<double>{scale(cx, s), scale(cy, s)}, d);
  Interval id;
  out.iu = circumcenter_offset(Vec2<Interval>{scale(Interval(b.x) - a.x, s), scale(Interval(b.y) - a.y, s)},
                               Vec2<Interval>{scale(Interval(c.x) - a.x, s), scale(Interval(c.y) - a.y, s)}, id);
  out.e = e;
  if (id.sign() == UncertainSign::uncertain) return false;
  const double size = std::fabs(out.u.x) + std::fabs(out.u.y);
  return std::isfinite(size) && out.iu.x.width() <= max_relative_width * size &&
         out.iu.y.width() <= max_relative_width * size;
}

ExactPoint2 exact_circumcenter(const Triangle2& t) {
  const Rational ax(t.a.x), ay(t.a.y);
  Rational d;
  const Vec2<Rational> u =
      circumcenter_offset(Vec2<Rational>{Rational(Rational(t.b.x) - ax), Rational(Rational(t.b.y) - ay)},
                          Vec2<Rational>{Rational(Rational(t.c.x) - ax), Rational(Rational(t.c.y) - ay)}, d);
  return ExactPoint2(Rational(ax + u.x), Rational(ay + u.y));
}

struct FastOffset3 {
  Vec3<double> u{};
  Vec3<Interval> iu{};
  int e = 0;
};

GQ_INLINE_ALL bool fast_offset(const Triangle3& t, FastOffset3& out) noexcept {
  const Point3 &a = t.a, &b = t.b, &c = t.c;
  const double d[6] = {b.x - a.x, b.y - a.y, b.z - a.z, c.x - a.x, c.y - a.y, c.z - a.z};
  for (const double v : d)
    if (!std::isfinite(v)) return false;
  // Degree 5 over degree 4: scaled unless the differences lie within 2^+-150.
  const int e = exponent_outside({d[0], d[1], d[2], d[3], d[4], d[5]}, 150), s = -e;
  double den = 0.0;
  out.u = circumcenter_offset(Vec3<double>{scale(d[0], s), scale(d[1], s), scale(d[2], s)},
                              Vec3<double>{scale(d[3], s), scale(d[4], s), scale(d[5], s)}, den);
  Interval iden;
  out.iu = circumcenter_offset(
      Vec3<Interval>{scale(Interval(b.x) - a.x, s), scale(Interval(b.y) - a.y, s), scale(Interval(b.z) - a.z, s)},
      Vec3<Interval>{scale(Interval(c.x) - a.x, s), scale(Interval(c.y) - a.y, s), scale(Interval(c.z) - a.z, s)},
      iden);
  out.e = e;
  if (iden.sign() != UncertainSign::positive) return false;
  const double size = std::fabs(out.u.x) + std::fabs(out.u.y) + std::fabs(out.u.z);
  const double limit = max_relative_width * size;
  return std::isfinite(size) && out.iu.x.width() <= limit && out.iu.y.width() <= limit && out.iu.z.width() <= limit;
}

// The exact offset of the circle center from t.a.
Vec3<Rational> exact_offset(const Triangle3& t) {
  const auto diff = [](const Point3& p, const Point3& q) {
    return Vec3<Rational>{Rational(Rational(p.x) - Rational(q.x)), Rational(Rational(p.y) - Rational(q.y)),
                          Rational(Rational(p.z) - Rational(q.z))};
  };
  Rational den;
  return circumcenter_offset(diff(t.b, t.a), diff(t.c, t.a), den);
}

// ---------------------------------------------------------------------------------------------
// Off-centers.

// Whether off_center() returns the off-center (positive) or the circumcenter (negative), for
// theta = asin(sqrt(s2)). With r
// the vertex opposite the shortest edge pq and alpha its angle (alpha <= 60 degrees, so
// D = (p - r).(q - r) > 0), the circumcenter lies at distance |pq|/2 cot(alpha) from the midpoint
// m, the off-center at |pq|/2 cot(theta/2); the circumcenter is taken when cot(alpha) <=
// cot(theta/2). With X = (p - r) x (q - r), cot^2(alpha) = D^2 / X^2 and cot^2(theta/2) =
// (1 + C) / (1 - C), C = cos(theta) = sqrt(1 - s2), so the condition is A <= C B with A = D^2 - X^2
// and B = D^2 + X^2 > 0: true when A <= 0, else exactly when A^2 <= (1 - s2) B^2. Both sides are
// homogeneous in the differences, so scaled differences give the same sign.
UncertainSign off_center_choice_interval(const Vec2<Interval>& dp, const Vec2<Interval>& dq, double s2) noexcept {
  const Interval d = dp.x * dq.x + dp.y * dq.y, x = dp.x * dq.y - dp.y * dq.x;
  const Interval d2 = square(d), x2 = square(x);
  const Interval a = d2 - x2, b = d2 + x2;
  const Interval f = square(a) - (Interval(1.0) - s2) * square(b);
  if (a.hi() <= 0.0 || f.hi() <= 0.0) return UncertainSign::negative;
  if (a.lo() > 0.0 && f.lo() > 0.0) return UncertainSign::positive;
  return UncertainSign::uncertain;
}

Sign off_center_choice_exact(const Point2& p, const Point2& q, const Point2& r, double s2) {
  const Rational rx(r.x), ry(r.y);
  const Rational dpx = Rational(p.x) - rx, dpy = Rational(p.y) - ry, dqx = Rational(q.x) - rx,
                 dqy = Rational(q.y) - ry;
  const Rational d = dpx * dqx + dpy * dqy, x = dpx * dqy - dpy * dqx;
  const Rational a = d * d - x * x, b = d * d + x * x;
  if (a.sign() <= 0) return Sign::negative;
  const Rational f = a * a - (Rational(1) - Rational(s2)) * b * b;
  return f.sign() > 0 ? Sign::positive : Sign::negative;
}

// ---------------------------------------------------------------------------------------------
// Segments.

Rational squared_length(const Segment2& s) {
  const Rational dx = Rational(s.b.x) - Rational(s.a.x), dy = Rational(s.b.y) - Rational(s.a.y);
  return Rational(dx * dx + dy * dy);
}

// The sign of 4^k - |ab|^2, exactly. Beyond the range of |ab| over finite doubles
// (2^-1074 <= |ab| < 2^1026) the answer is known without arithmetic.
Sign compare_pow4_with_squared_length(const Segment2& s, int k) {
  if (k > 1100) return Sign::positive;
  if (k < -1100) return Sign::negative;
  const Rational p4 = times_pow2(Rational(1), 2L * k);
  return sign_of(p4.compare(squared_length(s)));
}

ExactPoint2 exact_split_point(const Segment2& s, int num, int den) {
  const Rational f = Rational(num) / den;
  const Rational ax(s.a.x), ay(s.a.y);
  return ExactPoint2(Rational(ax + f * (Rational(s.b.x) - ax)), Rational(ay + f * (Rational(s.b.y) - ay)));
}

void require_fraction(int num, int den, const char* what) {
  if (!(den > 0 && num >= 0 && num <= den))
    throw Error(std::string(what) + ": the fraction num/den = " + std::to_string(num) + "/" + std::to_string(den) +
                " must satisfy den > 0 and 0 <= num <= den");
}

}  // namespace

// -------------------------------------------------------------------------------------------------

Approx2 circumcenter(const Triangle2& t) {
  require_triangle(t, "circumcenter");
  FastOffset2 f;
  if (fast_offset(t, f)) {
    const Point2 p{t.a.x + scale(f.u.x, f.e), t.a.y + scale(f.u.y, f.e)};
    const Interval ix = Interval(t.a.x) + scale(f.iu.x, f.e), iy = Interval(t.a.y) + scale(f.iu.y, f.e);
    if (is_finite(p) && finite(ix) && finite(iy)) {
      circumcenter_counters.count(0);
      return {p, distance_bound(p, ix, iy)};
    }
  }
  circumcenter_counters.count(1);
  return rounded(exact_circumcenter(t), "circumcenter");
}

ExactPoint2 circumcenter_exact(const Triangle2& t) {
  require_triangle(t, "circumcenter_exact");
  return exact_circumcenter(t);
}

Approx circumradius(const Triangle2& t) {
  require_triangle(t, "circumradius");
  FastOffset2 f;
  if (fast_offset(t, f)) {
    const double r = scale(std::sqrt(sq(f.u.x) + sq(f.u.y)), f.e);
    const Interval ir = scale(sqrt(square(f.iu.x) + square(f.iu.y)), f.e);
    if (std::isfinite(r) && finite(ir)) return {r, ir.max_distance(r)};
  }
  const ExactPoint2 c = exact_circumcenter(t);
  const Rational dx = c.x() - Rational(t.a.x), dy = c.y() - Rational(t.a.y);
  return radius_from_square(Rational(dx * dx + dy * dy), "circumradius");
}

Approx3 circumcenter(const Triangle3& t) {
  require_triangle(t, "circumcenter");
  FastOffset3 f;
  if (fast_offset(t, f)) {
    const Point3 p{t.a.x + scale(f.u.x, f.e), t.a.y + scale(f.u.y, f.e), t.a.z + scale(f.u.z, f.e)};
    const Interval ix = Interval(t.a.x) + scale(f.iu.x, f.e), iy = Interval(t.a.y) + scale(f.iu.y, f.e),
                   iz = Interval(t.a.z) + scale(f.iu.z, f.e);
    if (is_finite(p) && finite(ix) && finite(iy) && finite(iz)) {
      circumcenter3_counters.count(0);
      return {p, norm_up(ix.max_distance(p.x), iy.max_distance(p.y), iz.max_distance(p.z))};
    }
  }
  circumcenter3_counters.count(1);
  const Vec3<Rational> u = exact_offset(t);
  const Rational x = Rational(t.a.x) + u.x, y = Rational(t.a.y) + u.y, z = Rational(t.a.z) + u.z;
  const Point3 p{to_double_nearest(x), to_double_nearest(y), to_double_nearest(z)};
  if (!is_finite(p)) fail("circumcenter", "the result lies outside the range of double");
  return {p, norm_up(rounding_error(p.x, x), rounding_error(p.y, y), rounding_error(p.z, z))};
}

Approx circumradius(const Triangle3& t) {
  require_triangle(t, "circumradius");
  FastOffset3 f;
  if (fast_offset(t, f)) {
    const double r = scale(std::sqrt(norm2(f.u)), f.e);
    const Interval ir = scale(sqrt(norm2(f.iu)), f.e);
    if (std::isfinite(r) && finite(ir)) return {r, ir.max_distance(r)};
  }
  return radius_from_square(norm2(exact_offset(t)), "circumradius");
}

Approx2 off_center(const Triangle2& t, const AngleBound& bound) {
  require_triangle(t, "off_center");
  // The shortest edge pq, exactly (ties go to ab, then bc); r is the opposite vertex.
  const Point2 &a = t.a, &b = t.b, &c = t.c;
  const Point2 *p = &c, *q = &a, *r = &b;
  if (compare_squared_distance(a, b, b, c) != Sign::positive && compare_squared_distance(a, b, c, a) != Sign::positive) {
    p = &a, q = &b, r = &c;
  } else if (compare_squared_distance(b, c, c, a) != Sign::positive) {
    p = &b, q = &c, r = &a;
  }
  const double s2 = bound.sin2_upper();

  // The off-center c' = m + sigma K perp(v), with m = (p + q)/2, v = (q - p)/2, perp(v) = (-v.y, v.x)
  // (the left normal of p -> q), sigma = +1 when r lies to the left, and
  // K = cot(theta/2) = (1 + cos(theta)) / sin(theta) = (1 + sqrt(1 - s2)) / sqrt(s2).
  const Interval is2(s2);
  const Interval ik0 = (Interval(1.0) + sqrt(Interval(1.0) - is2)) / sqrt(is2);
  const double k0 = (1.0 + std::sqrt(1.0 - s2)) / std::sqrt(s2);

  // Everything is computed for the points scaled by 2^h, h <= 0 chosen so that neither p + q,
  // p - r nor m + K v can overflow (h = 0 unless coordinates exceed about 2^1016 / K).
  const double big = std::max({std::fabs(p->x), std::fabs(p->y), std::fabs(q->x), std::fabs(q->y),
                               std::fabs(r->x), std::fabs(r->y)});
  const int h = std::min(0, 1016 - std::ilogb(big) - std::max(0, std::ilogb(ik0.hi())));
  const Vec2<Interval> ip{scale(Interval(p->x), h), scale(Interval(p->y), h)};
  const Vec2<Interval> iq{scale(Interval(q->x), h), scale(Interval(q->y), h)};
  const Vec2<Interval> ir{scale(Interval(r->x), h), scale(Interval(r->y), h)};

  // Which point: decided exactly (interval filter, then rationals). The differences from r are
  // scaled to magnitude about 1 so that the degree-8 filter expression stays in range.
  const Vec2<Interval> idp0{ip.x - ir.x, ip.y - ir.y}, idq0{iq.x - ir.x, iq.y - ir.y};
  const int s = -exponent_of_max({idp0.x.hi(), idp0.x.lo(), idp0.y.hi(), idp0.y.lo(), idq0.x.hi(), idq0.x.lo(),
                                  idq0.y.hi(), idq0.y.lo()});
  const Vec2<Interval> idp{scale(idp0.x, s), scale(idp0.y, s)}, idq{scale(idq0.x, s), scale(idq0.y, s)};
  const Sign choice = filtered(
      off_center_counters, [&] { return off_center_choice_interval(idp, idq, s2); },
      [&] { return off_center_choice_exact(*p, *q, *r, s2); });
  if (choice == Sign::negative) return circumcenter(t);

  const double px = scale(p->x, h), py = scale(p->y, h), qx = scale(q->x, h), qy = scale(q->y, h);
  const double mx = scale(px + qx, -1), my = scale(py + qy, -1);
  const double vx = scale(qx - px, -1), vy = scale(qy - py, -1);
  const Interval imx = scale(ip.x + iq.x, -1), imy = scale(ip.y + iq.y, -1);
  const Interval ivx = scale(iq.x - ip.x, -1), ivy = scale(iq.y - ip.y, -1);
  const bool left = orientation(*p, *q, *r) == Sign::positive;
  const double k = left ? k0 : -k0;
  const Interval ik = left ? ik0 : -ik0;
  const Point2 cp{scale(mx - k * vy, -h), scale(my + k * vx, -h)};
  const Interval icx = scale(imx - ik * ivy, -h), icy = scale(imy + ik * ivx, -h);
  if (!is_finite(cp) || !finite(icx) || !finite(icy)) fail("off_center", "the result lies outside the range of double");
  return {cp, distance_bound(cp, icx, icy)};
}

std::optional<ExactPoint2> intersection_exact(const Segment2& s, const Segment2& t) {
  require_finite({s.a, s.b, t.a, t.b}, "intersection_exact");
  const SegmentContact contact = classify(s, t);
  if (contact.relation == SegmentRelation::endpoint_interior) {
    const unsigned in = contact.interior;
    return ExactPoint2((in & 1u) ? s.a : (in & 2u) ? s.b : (in & 4u) ? t.a : t.b);
  }
  if (contact.relation != SegmentRelation::proper_crossing) return std::nullopt;
  // s.a + lambda (s.b - s.a) = t.a + mu (t.b - t.a): by Cramer's rule,
  // lambda = ((t.a - s.a) x (t.b - t.a)) / ((s.b - s.a) x (t.b - t.a)), nonzero denominator for a
  // proper crossing.
  const Rational sax(s.a.x), say(s.a.y);
  const Rational rx = Rational(s.b.x) - sax, ry = Rational(s.b.y) - say;
  const Rational qx = Rational(t.b.x) - Rational(t.a.x), qy = Rational(t.b.y) - Rational(t.a.y);
  const Rational wx = Rational(t.a.x) - sax, wy = Rational(t.a.y) - say;
  const Rational lambda = (wx * qy - wy * qx) / (rx * qy - ry * qx);
  return ExactPoint2(Rational(sax + lambda * rx), Rational(say + lambda * ry));
}

std::optional<Approx2> intersection(const Segment2& s, const Segment2& t) {
  require_finite({s.a, s.b, t.a, t.b}, "intersection");
  const std::optional<ExactPoint2> e = intersection_exact(s, t);
  if (!e) return std::nullopt;
  return rounded(*e, "intersection");
}

Approx2 split_point(const Segment2& s, int num, int den) {
  require_finite({s.a, s.b}, "split_point");
  require_fraction(num, den, "split_point");
  return rounded(exact_split_point(s, num, den), "split_point");
}

ExactPoint2 split_point_exact(const Segment2& s, int num, int den) {
  require_finite({s.a, s.b}, "split_point_exact");
  require_fraction(num, den, "split_point_exact");
  return exact_split_point(s, num, den);
}

Approx2 split_at_power_of_two(const Segment2& s, int k) {
  require_segment(s, "split_at_power_of_two");
  if (compare_pow4_with_squared_length(s, k) != Sign::negative)
    throw Error("split_at_power_of_two: 2^" + std::to_string(k) + " is not shorter than the segment");
  // a + 2^k (b - a) / |ab|: the direction from the difference scaled to magnitude about 1 (halves
  // of the endpoints when the difference overflows), then scaled by 2^k. Below 2^-1100 every offset
  // rounds to zero, so k is clamped there (the enclosure still holds the exact offset). For k > 1000
  // the offset alone may overflow while a + offset does not: the sum is formed at half scale (g).
  double dx = s.b.x - s.a.x, dy = s.b.y - s.a.y;
  Interval idx = Interval(s.b.x) - s.a.x, idy = Interval(s.b.y) - s.a.y;
  if (!std::isfinite(dx) || !std::isfinite(dy)) {
    dx = 0.5 * s.b.x - 0.5 * s.a.x;
    dy = 0.5 * s.b.y - 0.5 * s.a.y;
    idx = scale(Interval(s.b.x), -1) - scale(Interval(s.a.x), -1);
    idy = scale(Interval(s.b.y), -1) - scale(Interval(s.a.y), -1);
  }
  const int e = -exponent_of_max({dx, dy});
  dx = scale(dx, e);
  dy = scale(dy, e);
  idx = scale(idx, e);
  idy = scale(idy, e);
  const double len = std::sqrt(dx * dx + dy * dy);
  const Interval ilen = sqrt(square(idx) + square(idy));
  const int kk = std::max(k, -1100), g = k > 1000 ? -1 : 0;
  const Point2 p{scale(scale(s.a.x, g) + scale(dx / len, kk + g), -g),
                 scale(scale(s.a.y, g) + scale(dy / len, kk + g), -g)};
  const Interval ix = scale(scale(Interval(s.a.x), g) + scale(idx / ilen, kk + g), -g);
  const Interval iy = scale(scale(Interval(s.a.y), g) + scale(idy / ilen, kk + g), -g);
  if (!is_finite(p) || !finite(ix) || !finite(iy)) fail("split_at_power_of_two", "the enclosure is not finite");
  return {p, distance_bound(p, ix, iy)};
}

int shell_exponent(const Segment2& s) {
  require_segment(s, "shell_exponent");
  // The k with |ab|^2 < 9 4^k <= 4 |ab|^2. log2 |ab|^2 lies in [t - 1, t + 1) for t the
  // difference of the bit lengths of its numerator and denominator, so floor(t / 2) - 1 is within
  // one or two of k; the loops finish the search exactly.
  const Rational l2 = squared_length(s), l2x4 = times_pow2(l2, 2);
  const mpq_srcptr v = l2.backend().data();
  const long t = static_cast<long>(mpz_sizeinbase(mpq_numref(v), 2)) - static_cast<long>(mpz_sizeinbase(mpq_denref(v), 2));
  long k = (t >= 0 ? t / 2 : -((1 - t) / 2)) - 1;
  const Rational nine(9);
  while (times_pow2(nine, 2 * k) > l2x4) --k;
  while (times_pow2(nine, 2 * k) <= l2) ++k;
  return static_cast<int>(k);
}

double smallest_angle_degrees(const Triangle2& t) noexcept {
  // The angle at the vertex facing the shortest side, as atan2(|u x w|, u . w) of the two sides
  // there, scaled by a power of two so that neither product underflows nor overflows.
  const Point2 p[3] = {t.a, t.b, t.c};
  double shortest = INFINITY;
  int at = 0;
  for (int i = 0; i < 3; ++i) {
    const double l = std::hypot(p[(i + 1) % 3].x - p[(i + 2) % 3].x, p[(i + 1) % 3].y - p[(i + 2) % 3].y);
    if (!(l > 0) || !std::isfinite(l)) return 0.0;
    if (l < shortest) {
      shortest = l;
      at = i;
    }
  }
  const Point2 &o = p[at], &q = p[(at + 1) % 3], &r = p[(at + 2) % 3];
  double ux = q.x - o.x, uy = q.y - o.y, wx = r.x - o.x, wy = r.y - o.y;
  const double m = std::max({std::fabs(ux), std::fabs(uy), std::fabs(wx), std::fabs(wy)});
  const int e = std::ilogb(m);
  ux = std::ldexp(ux, -e);
  uy = std::ldexp(uy, -e);
  wx = std::ldexp(wx, -e);
  wy = std::ldexp(wy, -e);
  const double cross = std::fabs(ux * wy - uy * wx), dot = ux * wx + uy * wy;
  if (!(cross > 0)) return 0.0;
  return std::atan2(cross, dot) * (180.0 / 3.14159265358979323846);
}

}  // namespace gq
