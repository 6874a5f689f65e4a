// Exact predicates of <gq/kernel/predicates.hpp> and the stage-counter registry of filtered.hpp.
// Compiled with -ffp-contract=off: the double filters below rely on each operation being rounded
// separately, as their error bounds assume.
#include <gq/kernel/error.hpp>
#include <gq/kernel/number_types.hpp>
#include <gq/kernel/predicates.hpp>

#include <cfloat>
#include <cmath>
#include <mutex>

namespace gq {

// ---------------------------------------------------------------------------------------------
// Stage counters.

namespace {
struct Registry {
  std::mutex mutex;
  std::vector<StageCounters*> all;
};
Registry& registry() {
  static Registry r;
  return r;
}
}  // namespace

StageCounters::StageCounters(const char* name, std::initializer_list<const char*> stage_names,
                             FirstStage first) noexcept
    : name_(name), first_counted_(first == FirstStage::counted || GQ_STAGE_COUNTERS) {
  for (const char* s : stage_names) {
    if (stages_ == max_stages) break;
    stage_names_[static_cast<std::size_t>(stages_++)] = s;
  }
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  r.all.push_back(this);
}

namespace detail {
std::atomic<bool> stage_counting{false};
}

void set_stage_counting(bool on) noexcept { detail::stage_counting.store(on, std::memory_order_relaxed); }

std::uint64_t StageCounters::total() const noexcept {
  std::uint64_t t = 0;
  for (int i = 0; i < stages_; ++i) t += decided(i);
  return t;
}

void StageCounters::reset() noexcept {
  for (auto& c : decided_) c.store(0, std::memory_order_relaxed);
}

std::vector<StageCounters*> all_stage_counters() {
  Registry& r = registry();
  const std::lock_guard<std::mutex> lock(r.mutex);
  return r.all;
}

void reset_stage_counters() noexcept {
  for (StageCounters* c : all_stage_counters()) c->reset();
}

namespace counters {
StageCounters orient2d("orient2d", {"double filter", "exact (predicates/)"}, StageCounters::FirstStage::inline_filter);
StageCounters incircle("incircle", {"double filter", "exact (predicates/)"}, StageCounters::FirstStage::inline_filter);
StageCounters orient3d("orient3d", {"double filter", "exact (predicates/)"}, StageCounters::FirstStage::inline_filter);
StageCounters insphere("insphere", {"double filter", "exact (predicates/)"}, StageCounters::FirstStage::inline_filter);
StageCounters dot_sign("dot_sign", {"double filter", "rational"});
StageCounters squared_distance("compare_squared_distance", {"double filter", "rational"});
StageCounters smallest_angle("smallest_angle_below", {"double filter", "interval", "rational"});
}  // namespace counters

// ---------------------------------------------------------------------------------------------
// Double filters. Both expressions below are sums of products of two rounded differences, the
// shape of orient2d; each operation commits a relative error of at most eps = 2^-53, or, for a
// product that underflows, an absolute error of at most 2^-1075 (see docs/robustness.md).

namespace {

constexpr double eps = 0x1p-53;

// (a-b).(c-b): two products of rounded differences and one sum, the shape of orient2d, so
// orient2d's bound (3 + 24 eps) eps P + 2^-1022 applies.
UncertainSign dot_filter(const Point2& a, const Point2& b, const Point2& c) noexcept {
  const double p1 = (a.x - b.x) * (c.x - b.x), p2 = (a.y - b.y) * (c.y - b.y);
  return sign_beyond(p1 + p2, (3.0 + 24.0 * eps) * eps * (std::fabs(p1) + std::fabs(p2)) + DBL_MIN);
}

Rational rat(double x) { return Rational(x); }

// Non-finite coordinates never reach the rational stages (GMP traps on them): like the predicates
// of <gq/predicates.hpp>, the kernel's answer for them is zero.
bool finite(std::initializer_list<Point2> ps) {
  for (const Point2& p : ps)
    if (!is_finite(p)) return false;
  return true;
}

Sign dot_exact(const Point2& a, const Point2& b, const Point2& c) {
  if (!finite({a, b, c})) return Sign::zero;
  const Rational v = (rat(a.x) - rat(b.x)) * (rat(c.x) - rat(b.x)) + (rat(a.y) - rat(b.y)) * (rat(c.y) - rat(b.y));
  return sign_of(v);
}

// (|p-q|^2) - (|r-s|^2) as (s1 + s2) - (s3 + s4): each square of a rounded difference has relative
// error <= 3 eps + 3 eps^2, each of the three sums eps of its result, so the error is at most
// (5 eps + 8 eps^2) times the sum of the four squares, plus eps of the result; 4 underflowing
// squares add at most 4 * 2^-1075 < 2^-1022.
UncertainSign squared_distance_filter(const Point2& p, const Point2& q, const Point2& r, const Point2& s) noexcept {
  const double dx1 = p.x - q.x, dy1 = p.y - q.y, dx2 = r.x - s.x, dy2 = r.y - s.y;
  const double a = dx1 * dx1 + dy1 * dy1, b = dx2 * dx2 + dy2 * dy2;
  return sign_beyond(a - b, (6.0 * eps + 16.0 * eps * eps) * (a + b) + DBL_MIN);
}

Sign squared_distance_exact(const Point2& p, const Point2& q, const Point2& r, const Point2& s) {
  if (!finite({p, q, r, s})) return Sign::zero;
  const Rational dx1 = rat(p.x) - rat(q.x), dy1 = rat(p.y) - rat(q.y);
  const Rational dx2 = rat(r.x) - rat(s.x), dy2 = rat(r.y) - rat(s.y);
  return sign_of(Rational(dx1 * dx1 + dy1 * dy1 - dx2 * dx2 - dy2 * dy2));
}

}  // namespace

Sign dot_sign(const Point2& a, const Point2& b, const Point2& c) {
  return filtered(counters::dot_sign, [&] { return dot_filter(a, b, c); }, [&] { return dot_exact(a, b, c); });
}

bool strictly_between(const Point2& a, const Point2& b, const Point2& c) {
  if (b == a || b == c || a == c) return false;
  return orientation(a, b, c) == Sign::zero && dot_sign(a, b, c) == Sign::negative;
}

Sign compare_squared_distance(const Point2& p, const Point2& q, const Point2& r, const Point2& s) {
  return filtered(counters::squared_distance, [&] { return squared_distance_filter(p, q, r, s); },
                  [&] { return squared_distance_exact(p, q, r, s); });
}

bool in_diametral_circle(const Point2& p, const Segment2& s) {
  return dot_sign(s.a, p, s.b) != Sign::positive;
}

// ---------------------------------------------------------------------------------------------
// Segment classification.

SegmentContact classify(const Segment2& s, const Segment2& t) {
  SegmentContact out;
  const bool s_point = s.a == s.b, t_point = t.a == t.b;
  out.shared = (s.a == t.a ? 1u : 0u) | (s.a == t.b ? 2u : 0u) | (s.b == t.a ? 4u : 0u) | (s.b == t.b ? 8u : 0u);

  if (s_point || t_point) {
    if (s_point && t_point) {
      out.relation = out.shared ? SegmentRelation::shared_endpoint : SegmentRelation::disjoint;
      return out;
    }
    const Point2& p = s_point ? s.a : t.a;
    const Segment2& seg = s_point ? t : s;
    if (out.shared) {
      out.relation = SegmentRelation::shared_endpoint;
    } else if (strictly_between(seg.a, p, seg.b)) {
      out.relation = SegmentRelation::endpoint_interior;
      out.interior = s_point ? 3u : 12u;  // the point is both endpoints of its segment
    }
    return out;
  }

  const Sign o_ta = orientation(s.a, s.b, t.a), o_tb = orientation(s.a, s.b, t.b);
  if (o_ta == Sign::zero && o_tb == Sign::zero) {
    // Collinear: which endpoints lie strictly inside the other segment?
    out.interior = (strictly_between(t.a, s.a, t.b) ? 1u : 0u) | (strictly_between(t.a, s.b, t.b) ? 2u : 0u) |
                   (strictly_between(s.a, t.a, s.b) ? 4u : 0u) | (strictly_between(s.a, t.b, s.b) ? 8u : 0u);
    const bool same = (out.shared & 9u) == 9u || (out.shared & 6u) == 6u;
    if (out.interior != 0 || same) {
      out.relation = SegmentRelation::collinear_overlap;
    } else if (out.shared) {
      out.relation = SegmentRelation::shared_endpoint;
    }
    return out;
  }
  if (out.shared) {  // not collinear: they meet only at the shared endpoint
    out.relation = SegmentRelation::shared_endpoint;
    return out;
  }
  const Sign o_sa = orientation(t.a, t.b, s.a), o_sb = orientation(t.a, t.b, s.b);
  if (o_ta * o_tb == Sign::negative && o_sa * o_sb == Sign::negative) {
    out.relation = SegmentRelation::proper_crossing;
    return out;
  }
  // At most one endpoint can lie on the other segment's line without the segments being collinear.
  if (o_sa == Sign::zero && strictly_between(t.a, s.a, t.b)) out.interior |= 1u;
  if (o_sb == Sign::zero && strictly_between(t.a, s.b, t.b)) out.interior |= 2u;
  if (o_ta == Sign::zero && strictly_between(s.a, t.a, s.b)) out.interior |= 4u;
  if (o_tb == Sign::zero && strictly_between(s.a, t.b, s.b)) out.interior |= 8u;
  if (out.interior) out.relation = SegmentRelation::endpoint_interior;
  return out;
}

// ---------------------------------------------------------------------------------------------
// Smallest angle.

AngleBound::AngleBound(double degrees) : degrees_(degrees) {
  if (!(degrees > 0.0 && degrees <= 60.0)) throw Error("angle bound must lie in (0, 60] degrees");
  if (degrees == 30.0) {
    sin2_ = 0.25;
  } else if (degrees == 60.0) {
    sin2_ = 0.75;
  } else {
    // sin and the conversion to radians are each within a few eps; 16 eps more and one ulp cover
    // them (the relative error of sin(theta) is at most that of theta for theta <= 60 degrees).
    const double s = std::sin(degrees * (3.14159265358979323846 / 180.0));
    sin2_ = next_up(s * s * (1.0 + 16.0 * eps));
  }
}

namespace {

// With D = twice the signed area and La, Lb the squared lengths of the two edges other than the
// shortest, sin(smallest angle)^2 = D^2 / (La Lb). Below the bound <=> s2 La Lb - D^2 > 0.
UncertainSign angle_interval(const Point2& a, const Point2& b, const Point2& c, const Point2& p, const Point2& q,
                             const Point2& r, double s2) {
  const Interval d = (Interval(a.x) - c.x) * (Interval(b.y) - c.y) - (Interval(a.y) - c.y) * (Interval(b.x) - c.x);
  const Interval la = square(Interval(p.x) - q.x) + square(Interval(p.y) - q.y);
  const Interval lb = square(Interval(q.x) - r.x) + square(Interval(q.y) - r.y);
  return (Interval(s2) * la * lb - square(d)).sign();
}

Sign angle_exact(const Point2& a, const Point2& b, const Point2& c, const Point2& p, const Point2& q, const Point2& r,
                 double s2) {
  if (!finite({a, b, c})) return Sign::zero;
  const Rational d = (rat(a.x) - rat(c.x)) * (rat(b.y) - rat(c.y)) - (rat(a.y) - rat(c.y)) * (rat(b.x) - rat(c.x));
  const Rational la = (rat(p.x) - rat(q.x)) * (rat(p.x) - rat(q.x)) + (rat(p.y) - rat(q.y)) * (rat(p.y) - rat(q.y));
  const Rational lb = (rat(q.x) - rat(r.x)) * (rat(q.x) - rat(r.x)) + (rat(q.y) - rat(r.y)) * (rat(q.y) - rat(r.y));
  return sign_of(Rational(rat(s2) * la * lb - d * d));
}

}  // namespace

namespace {

// The whole test in doubles, with a bound on its rounding error: uncertain unless every square lies
// well inside the range of doubles and the value clears its error bound. For the vertex q facing
// the shortest edge pr: below iff s2 |pq|^2 |qr|^2 - cross^2 > 0. |pq|^2 |qr|^2 is the largest of
// the three products of two squared edge lengths (the shortest edge is in none of the others), so
// no edge has to be told apart: a near tie (isosceles triangles, which refinement makes all the
// time) costs nothing. Each computed squared length is within a relative 4 eps of the exact one,
// each product of two within 9 eps, so their maximum is within 9 eps of the exact maximum, and
// the product with s2 within 10 eps: the 16 eps below covers it.
UncertainSign angle_filter(const Point2& a, const Point2& b, const Point2& c, double s2) noexcept {
  const double abx = b.x - a.x, aby = b.y - a.y, bcx = c.x - b.x, bcy = c.y - b.y, cax = a.x - c.x, cay = a.y - c.y;
  const double lab = abx * abx + aby * aby, lbc = bcx * bcx + bcy * bcy, lca = cax * cax + cay * cay;
  // Within [2^-450, 2^450] every product below is a normal double (or NaN fails the tests).
  constexpr double lo = 0x1p-450, hi = 0x1p450;
  if (!(lab >= lo && lab <= hi && lbc >= lo && lbc <= hi && lca >= lo && lca <= hi)) return UncertainSign::uncertain;
  const double longer = std::max({lab * lbc, lbc * lca, lca * lab});
  // Twice the signed area, with Shewchuk's orient2d bound on its error.
  const double t1 = cax * bcy, t2 = cay * bcx;  // (a - c) x (b - c) = -(c - a) x (b - c)... up to sign
  const double cross = t1 - t2;
  const double cross_err = 4 * DBL_EPSILON * (std::fabs(t1) + std::fabs(t2));
  const double product = s2 * longer, cross2 = cross * cross;
  const double value = product - cross2;
  const double err = 16 * DBL_EPSILON * product + (2 * std::fabs(cross) + cross_err) * cross_err + 4 * DBL_EPSILON * cross2;
  return sign_beyond(value, err);
}

}  // namespace

bool smallest_angle_below(const Triangle2& t, const AngleBound& bound) {
  const Point2 &a = t.a, &b = t.b, &c = t.c;
  {
    const UncertainSign fast = angle_filter(a, b, c, bound.sin2_upper());
    if (fast != UncertainSign::uncertain) {
      counters::smallest_angle.count(0);
      return fast == UncertainSign::positive;
    }
  }
  if (orientation(a, b, c) == Sign::zero) return true;
  // The shortest edge, exactly; the other two edges meet at its opposite vertex q.
  const Sign ab_bc = compare_squared_distance(a, b, b, c);
  const Sign ab_ca = compare_squared_distance(a, b, c, a);
  const Sign bc_ca = compare_squared_distance(b, c, c, a);
  const Point2 *p, *q, *r;  // shortest edge is p-r; the others are p-q and q-r
  if (ab_bc != Sign::positive && ab_ca != Sign::positive) {
    p = &a, r = &b, q = &c;
  } else if (bc_ca != Sign::positive) {
    p = &b, r = &c, q = &a;
  } else {
    p = &c, r = &a, q = &b;
  }
  const double s2 = bound.sin2_upper();
  // (Stage 0, the double filter, was tried above.)
  const Sign s = filtered(
      counters::smallest_angle, [] { return UncertainSign::uncertain; },
      [&] { return angle_interval(a, b, c, *p, *q, *r, s2); }, [&] { return angle_exact(a, b, c, *p, *q, *r, s2); });
  return s == Sign::positive;
}

}  // namespace gq
