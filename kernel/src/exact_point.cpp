#include <gq/kernel/error.hpp>
#include <gq/kernel/exact_point.hpp>
#include <gq/kernel/predicates.hpp>

#include <cmath>
#include <utility>

namespace gq {

ExactPoint2::ExactPoint2(const Point2& p) : x_(to_rational(p.x)), y_(to_rational(p.y)) { refresh(); }

ExactPoint2::ExactPoint2(Rational x, Rational y) : x_(std::move(x)), y_(std::move(y)) { refresh(); }

namespace {
// The tightest double interval around q, from its nearest double r (one comparison instead of a
// second division): [r, r] when q == r, else the interval between r and its neighbour on q's side.
Interval enclosure(const Rational& q, double r) {
  if (!std::isfinite(r)) return to_interval(q);
  const int c = q.compare(Rational(r));
  if (c == 0) return Interval(r);
  return c > 0 ? Interval(r, next_up(r)) : Interval(next_down(r), r);
}
}  // namespace

void ExactPoint2::refresh() {
  rounded_ = {to_double_nearest(x_), to_double_nearest(y_)};
  ix_ = enclosure(x_, rounded_.x);
  iy_ = enclosure(y_, rounded_.y);
}

namespace counters {
StageCounters orient2d_constructed("orient2d (constructed points)", {"double predicates", "interval", "rational"});
StageCounters incircle_constructed("incircle (constructed points)", {"double predicates", "interval", "rational"});
}  // namespace counters

namespace {

// A plain point with a NaN or Inf coordinate: the rational stage cannot take it (GMP traps), and the
// answer for it is zero, as for the predicates of <gq/predicates.hpp>.
bool any_nonfinite(std::initializer_list<PointRef2> ps) {
  for (const PointRef2& p : ps)
    if (!p.is_exact() && !is_finite(p.plain())) return true;
  return false;
}

bool all_plain(std::initializer_list<PointRef2> ps) {
  for (const PointRef2& p : ps)
    if (p.is_exact() && !p.exact().is_representable()) return false;
  return true;
}

// The determinants are written once, over any number type, in the same form as the oracle's.
template <class T>
T orient_det(const T& ax, const T& ay, const T& bx, const T& by, const T& cx, const T& cy) {
  return (ax - cx) * (by - cy) - (ay - cy) * (bx - cx);
}

template <class T, class Sq>
T incircle_det(const T& ax, const T& ay, const T& bx, const T& by, const T& cx, const T& cy, const T& dx,
               const T& dy, Sq sq) {
  const T adx = ax - dx, ady = ay - dy, bdx = bx - dx, bdy = by - dy, cdx = cx - dx, cdy = cy - dy;
  const T alift = sq(adx) + sq(ady), blift = sq(bdx) + sq(bdy), clift = sq(cdx) + sq(cdy);
  return alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) + clift * (adx * bdy - bdx * ady);
}

}  // namespace

Sign orientation(PointRef2 a, PointRef2 b, PointRef2 c) {
  return filtered(
      counters::orient2d_constructed,
      [&] {
        if (!all_plain({a, b, c})) return UncertainSign::uncertain;
        return static_cast<UncertainSign>(to_int(orientation(a.approx(), b.approx(), c.approx())));
      },
      [&] { return orient_det(a.ix(), a.iy(), b.ix(), b.iy(), c.ix(), c.iy()).sign(); },
      [&] {
        if (any_nonfinite({a, b, c})) return Sign::zero;
        return sign_of(Rational(orient_det(a.rx(), a.ry(), b.rx(), b.ry(), c.rx(), c.ry())));
      });
}

Sign incircle(PointRef2 a, PointRef2 b, PointRef2 c, PointRef2 d) {
  return filtered(
      counters::incircle_constructed,
      [&] {
        if (!all_plain({a, b, c, d})) return UncertainSign::uncertain;
        return static_cast<UncertainSign>(to_int(incircle(a.approx(), b.approx(), c.approx(), d.approx())));
      },
      [&] {
        return incircle_det(a.ix(), a.iy(), b.ix(), b.iy(), c.ix(), c.iy(), d.ix(), d.iy(),
                            [](const Interval& v) { return square(v); })
            .sign();
      },
      [&] {
        if (any_nonfinite({a, b, c, d})) return Sign::zero;
        return sign_of(incircle_det(a.rx(), a.ry(), b.rx(), b.ry(), c.rx(), c.ry(), d.rx(), d.ry(),
                                    [](const Rational& v) { return Rational(v * v); }));
      });
}

}  // namespace gq
