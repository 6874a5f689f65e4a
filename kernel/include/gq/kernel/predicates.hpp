// The exact predicates the mesher asks, on the kernel's double types. Every answer is exact for all
// finite input. NaN or Inf coordinates never crash or hang; the signs are then zero (orientation,
// incircle, dot_sign, compare_squared_distance) and the derived tests answer accordingly: reject such
// coordinates at your input. Each predicate is a filtered predicate (filtered.hpp) with its own StageCounters.
#pragma once

#include <gq/kernel/error.hpp>
#include <gq/kernel/filtered.hpp>
#include <gq/kernel/geometry.hpp>
#include <gq/predicates.hpp>

namespace gq {

namespace counters {
extern StageCounters orient2d, incircle, orient3d, insphere;
}

/// +1 (positive) if a, b, c are counterclockwise, negative if clockwise, zero if collinear.
inline Sign orientation(const Point2& a, const Point2& b, const Point2& c) noexcept {
  return filtered_value(
      counters::orient2d, detail::orient2d_value(a.data(), b.data(), c.data()),
      [&](double det, double bound) { return sign_of(detail::orient2d_slow(a.data(), b.data(), c.data(), det, bound)); });
}

/// For counterclockwise a, b, c: positive if d is inside their circumcircle, negative outside,
/// zero on it (reversed for clockwise a, b, c).
inline Sign incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) noexcept {
  return filtered_value(
      counters::incircle, detail::incircle_value(a.data(), b.data(), c.data(), d.data()), [&](double det, double bound) {
        return sign_of(detail::incircle_slow(a.data(), b.data(), c.data(), d.data(), det, bound));
      });
}

/// Positive if d lies below the plane of a, b, c (seen counterclockwise from above), negative
/// above, zero if coplanar: the sign of det[a-d; b-d; c-d].
inline Sign orientation(const Point3& a, const Point3& b, const Point3& c, const Point3& d) noexcept {
  return filtered_value(
      counters::orient3d, detail::orient3d_value(a.data(), b.data(), c.data(), d.data()), [&](double det, double bound) {
        return sign_of(detail::orient3d_slow(a.data(), b.data(), c.data(), d.data(), det, bound));
      });
}

/// For positively oriented a, b, c, d: positive if e is inside their circumsphere, negative outside,
/// zero on it.
inline Sign insphere(const Point3& a, const Point3& b, const Point3& c, const Point3& d, const Point3& e) noexcept {
  return filtered_value(
      counters::insphere, detail::insphere_value(a.data(), b.data(), c.data(), d.data(), e.data()),
      [&](double det, double bound) {
        return sign_of(detail::insphere_slow(a.data(), b.data(), c.data(), d.data(), e.data(), det, bound));
      });
}

/// The sign of the dot product (a - b) . (c - b): positive when the angle abc is acute, zero when
/// it is right (or a or c equals b), negative when obtuse.
Sign dot_sign(const Point2& a, const Point2& b, const Point2& c);

/// True when b lies in the open segment between a and c: collinear with them, different from both,
/// and between them. False for a == c.
bool strictly_between(const Point2& a, const Point2& b, const Point2& c);

/// The sign of |p - q|^2 - |r - s|^2.
Sign compare_squared_distance(const Point2& p, const Point2& q, const Point2& r, const Point2& s);

/// True when p lies in the closed diametral disk of the segment (the disk whose diameter it is):
/// exactly when the angle a p b is at least 90 degrees, or p is an endpoint.
bool in_diametral_circle(const Point2& p, const Segment2& s);

/// How two closed segments meet.
enum class SegmentRelation {
  disjoint,           // no common point
  proper_crossing,    // one common point, interior to both
  shared_endpoint,    // they meet only at endpoints they share (not collinear-overlapping)
  endpoint_interior,  // an endpoint of one lies in the interior of the other (not collinear)
  collinear_overlap,  // collinear, sharing more than one point
};

/// The relation, and for endpoint_interior and collinear_overlap which endpoints lie strictly
/// inside the other segment (bit 0: s.a in t, 1: s.b in t, 2: t.a in s, 3: t.b in s), and for
/// shared endpoints which coincide (bit 0: s.a == t.a, 1: s.a == t.b, 2: s.b == t.a, 3: s.b == t.b).
struct SegmentContact {
  SegmentRelation relation = SegmentRelation::disjoint;
  unsigned interior = 0;
  unsigned shared = 0;
};

/// Classifies two segments exactly. Degenerate segments (a == b) are treated as points.
SegmentContact classify(const Segment2& s, const Segment2& t);

/// An angle bound for smallest_angle_below: theta in degrees, 0 < theta <= 60.
class AngleBound {
 public:
  /// Throws gq::Error unless 0 < degrees <= 60.
  explicit AngleBound(double degrees);
  double degrees() const noexcept { return degrees_; }
  /// An upper bound on sin^2(theta) (exactly 1/4 for 30 degrees, 3/4 for 60).
  double sin2_upper() const noexcept { return sin2_; }

 private:
  double degrees_;
  double sin2_;
};

/// True when the smallest angle of the triangle is below the bound. For 30 degrees (and 60) this is
/// exact: "the shortest edge is shorter than the circumradius". For other bounds sin^2(theta) is
/// rounded up, so a triangle may be called too small when its smallest angle is within about 1e-15
/// of the bound, but never well-shaped wrongly. Degenerate triangles are below every bound.
bool smallest_angle_below(const Triangle2& t, const AngleBound& bound);

}  // namespace gq
