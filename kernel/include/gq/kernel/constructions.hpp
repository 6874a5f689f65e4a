// Constructions: new points and lengths computed from input points, each returned as a double
// result together with a rigorous bound on its distance to the exact value.
//
// The bounds are proven, not estimated: each construction is also evaluated in outward-rounded
// interval arithmetic (interval.hpp), and the bound is the largest distance from the returned double
// to the enclosure, rounded up. Where the exact value is rational it is available too, as an
// ExactPoint2 (the CDT inserts segment crossings that way); the rounded crossings and split points,
// and circumcenters of nearly collinear triangles, are that exact value rounded to nearest, with the
// exact rounding error (rounded up) as the bound.
//
// Every function throws gq::Error for non-finite coordinates, and those returning doubles also when
// the result lies beyond the range of double.
#pragma once

#include <optional>

#include <gq/kernel/exact_point.hpp>
#include <gq/kernel/geometry.hpp>
#include <gq/kernel/predicates.hpp>

namespace gq {

/// A constructed scalar: |value - exact| <= error.
struct Approx {
  double value = 0.0;
  double error = 0.0;
};

/// A constructed planar point: the Euclidean distance from point to the exact point is <= error.
struct Approx2 {
  Point2 point;
  double error = 0.0;
};

/// A constructed point in space: |point - exact| <= error.
struct Approx3 {
  Point3 point;
  double error = 0.0;
};

/// The circumcenter of a triangle. Throws gq::Error if the triangle is degenerate (collinear, exactly).
/// Double and interval arithmetic, unless the enclosure is wider than 2^-26 of the center's offset
/// from a vertex (a nearly collinear triangle): then computed exactly and rounded.
Approx2 circumcenter(const Triangle2& t);
/// The circumcenter exactly (rational). Throws gq::Error if degenerate.
ExactPoint2 circumcenter_exact(const Triangle2& t);
/// The circumradius. Throws gq::Error if degenerate.
Approx circumradius(const Triangle2& t);

/// The center of the circle through the three points of a triangle in space (in its plane).
/// Throws gq::Error if the points are collinear (exactly).
Approx3 circumcenter(const Triangle3& t);
/// The radius of that circle. Throws gq::Error if collinear.
Approx circumradius(const Triangle3& t);

/// Üngör's off-center of a triangle for an angle bound theta. With pq the shortest edge (chosen
/// exactly; ties go to ab, then bc) and m its midpoint: the point c' on the bisector of pq, on the
/// circumcenter's side, such that the triangle p q c' has the angle theta at c' (so its
/// circumradius is |pq| / (2 sin theta)): |c' - m| = |pq| cot(theta / 2) / 2. When the
/// circumcenter is at most as far from m as c' (exactly when the triangle's smallest angle is at
/// least theta / 2; decided exactly), the circumcenter itself, as circumcenter() returns it.
/// Inserting it instead of the circumcenter gives fewer triangles at the same bound.
/// theta is taken as asin(sqrt(bound.sin2_upper())): exactly theta for 30 and 60 degrees, otherwise
/// larger by a relative 1e-14 at most, so the angle at c' is never below the bound. Throws gq::Error
/// if the triangle is degenerate.
Approx2 off_center(const Triangle2& t, const AngleBound& bound);

/// The crossing point of two segments that cross properly or meet at a single interior point of
/// one of them (classify() returns proper_crossing or endpoint_interior); nullopt for every other
/// relation (disjoint, parallel, collinear, sharing an endpoint).
std::optional<ExactPoint2> intersection_exact(const Segment2& s, const Segment2& t);
/// The same point rounded to nearest, with its error (at most half an ulp per coordinate).
std::optional<Approx2> intersection(const Segment2& s, const Segment2& t);

/// The point a + f (b - a) of the segment for the fraction f = num / den (0 <= num <= den, den > 0:
/// halves, thirds, ...), rounded to nearest, with its error; exactly as split_point_exact.
/// Throws gq::Error for a bad fraction.
Approx2 split_point(const Segment2& s, int num, int den);
ExactPoint2 split_point_exact(const Segment2& s, int num, int den);

/// The point of the segment at distance 2^k from s.a toward s.b (for concentric-shell splitting of
/// small input angles). Throws gq::Error if the segment is degenerate or 2^k >= |ab|.
Approx2 split_at_power_of_two(const Segment2& s, int k);

/// The k with 2^k in (|ab| / 3, 2 |ab| / 3]: the shell radius around s.a that splits the segment
/// nearest to its middle (the concentric-shell rule of Ruppert and Shewchuk); there is exactly one.
/// Decided exactly. Throws gq::Error if the segment is degenerate.
int shell_exponent(const Segment2& s);

/// The smallest angle of the triangle in degrees, approximately (a few ulps; for reports, histograms
/// and drawings, not for decisions: smallest_angle_below decides exactly). 0 when degenerate.
double smallest_angle_degrees(const Triangle2& t) noexcept;

}  // namespace gq
