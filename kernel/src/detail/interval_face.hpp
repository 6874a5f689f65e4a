// The common face of gq::Interval and gq::BigInterval that the certified solvers are written over
// (surface.cpp, patch.cpp): one name per operation, so that a proof is written once as a template.
#pragma once

#include <algorithm>
#include <cmath>

#include <gq/kernel/big_interval.hpp>
#include <gq/kernel/interval.hpp>

namespace gq::detail::face {

inline bool zero_in(const Interval& x) { return !(x.lo() > 0.0 || x.hi() < 0.0); }
inline bool zero_in(const BigInterval& x) { return x.contains_zero(); }
inline bool inside(const Interval& inner, const Interval& outer) {
  return outer.lo() < inner.lo() && inner.hi() < outer.hi();
}
inline bool inside(const BigInterval& inner, const BigInterval& outer) { return inner.strictly_inside(outer); }
inline bool overlap(const Interval& a, const Interval& b) { return a.lo() <= b.hi() && b.lo() <= a.hi(); }
inline bool overlap(const BigInterval& a, const BigInterval& b) { return a.overlaps(b); }
// The common part. Pre: overlap(a, b).
inline Interval common(const Interval& a, const Interval& b) {
  return Interval(std::max(a.lo(), b.lo()), std::min(a.hi(), b.hi()));
}
inline BigInterval common(const BigInterval& a, const BigInterval& b) { return a.meet(b); }
inline bool unbounded(const Interval& x) { return !(std::isfinite(x.lo()) && std::isfinite(x.hi())); }
inline bool unbounded(const BigInterval& x) { return !(std::isfinite(x.lo_down()) && std::isfinite(x.hi_up())); }
inline double width_of(const Interval& x) { return x.width(); }
inline double width_of(const BigInterval& x) { return x.width_up(); }
inline Interval outward(const Interval& x) { return x; }
inline Interval outward(const BigInterval& x) { return x.to_interval(); }
// A point of x near its middle (x itself if it has no point strictly between its bounds).
inline Interval middle_of(const Interval& x) {
  const double m = x.lo() / 2 + x.hi() / 2;
  return Interval(m >= x.lo() && m <= x.hi() ? m : x.lo());
}
inline BigInterval middle_of(const BigInterval& x) { return x.middle(); }
// The two halves; false when x is too narrow to split at its precision.
inline bool halves(const Interval& x, Interval& left, Interval& right) {
  const double m = x.lo() / 2 + x.hi() / 2;
  if (!(m > x.lo() && m < x.hi())) return false;
  left = Interval(x.lo(), m);
  right = Interval(m, x.hi());
  return true;
}
inline bool halves(const BigInterval& x, BigInterval& left, BigInterval& right) {
  x.split(left, right);
  return left.width_up() < x.width_up() && right.width_up() < x.width_up();
}
// x widened by pad on both sides, within `range`.
inline Interval padded(const Interval& x, double pad, const Interval& range) {
  return Interval(std::max(range.lo(), x.lo() - pad), std::min(range.hi(), x.hi() + pad));
}
inline BigInterval padded(const BigInterval& x, double pad, const BigInterval& range) {
  return (x + BigInterval(-pad, pad)).meet(range);
}
// The smallest |u| over x, rounded down.
inline double nearest(const Interval& x) {
  return zero_in(x) ? 0.0 : std::min(std::fabs(x.lo()), std::fabs(x.hi()));
}
inline double nearest(const BigInterval& x) { return x.magnitude_low(); }

}  // namespace gq::detail::face
