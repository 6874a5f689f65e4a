// Curved surfaces (Chew 1993, section 3) and the certified surface circumcenter.
//
// The surface circumcircle of three surface points a, b, c is the surface's intersection with the
// sphere through them whose center lies on the surface; that center, the surface circumcenter, is
// where the line of sphere centers o + t n (o the center of the circle through a, b, c in space,
// n = (b - a) x (c - a) the triangle's normal) meets the surface. surface_circumcenter() finds it by
// Newton's method in doubles and proves it by interval Newton in outward-rounded interval
// arithmetic (<gq/kernel/interval.hpp>), with o and n themselves enclosed in intervals, so the
// bound it returns holds for the exact center of the exact input points.
//
// This is the first part of the curved-surface kernel: implicit surfaces (sphere, ellipsoid,
// torus, any user surface that can be evaluated in doubles and intervals, and expressions:
// <gq/kernel/expression.hpp>) and their circumcenter. Not yet here: parametric patches (and
// Krawczyk's operator for them),
// boundary curves and their equidistant point, the surface in-circle test, and the MPFR retry
// when double intervals cannot prove an answer (status `uncertain` until then).
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <string>

#include <gq/kernel/geometry.hpp>
#include <gq/kernel/interval.hpp>

namespace gq {

/// A box of space: the three coordinates as intervals.
struct IntervalBox3 {
  Interval x, y, z;
};

/// An implicit surface F(p) = 0 (F smooth near the surface, its gradient non-zero on it),
/// evaluable in doubles and over boxes in intervals. The interval versions must enclose every
/// value of F and of its gradient over the box (outward rounding): the proofs rest on them.
class ImplicitSurface {
 public:
  virtual ~ImplicitSurface() = default;
  virtual double value(const Point3& p) const = 0;
  virtual Vector3 gradient(const Point3& p) const = 0;
  virtual Interval value(const IntervalBox3& b) const = 0;
  virtual std::array<Interval, 3> gradient(const IntervalBox3& b) const = 0;
  /// What the surface is, for messages: "sphere(1)".
  virtual std::string describe() const = 0;
};

/// The sphere |p - center| = r: F = |p - center|^2 - r^2. Throws gq::Error unless r > 0 and
/// everything is finite.
std::shared_ptr<const ImplicitSurface> sphere_surface(double r, const Point3& center = {0, 0, 0});
/// The ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 (F that minus 1). Pre: a, b, c > 0 and finite.
std::shared_ptr<const ImplicitSurface> ellipsoid_surface(double a, double b, double c);
/// The torus around the z axis with radii R > r > 0: F = (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + y^2).
std::shared_ptr<const ImplicitSurface> torus_surface(double R, double r);

/// A user surface from four callables: F and its gradient in doubles, and their enclosures over a
/// box (outward rounded; gq::Interval's operations are).
struct ImplicitCallables {
  std::function<double(const Point3&)> value;
  std::function<Vector3(const Point3&)> gradient;
  std::function<Interval(const IntervalBox3&)> value_box;
  std::function<std::array<Interval, 3>(const IntervalBox3&)> gradient_box;
  std::string name = "implicit";
};
std::shared_ptr<const ImplicitSurface> implicit_surface(ImplicitCallables f);

/// What surface_circumcenter() could prove.
enum class CenterStatus {
  certified,      ///< exactly one root in range, and the exact center lies within `bound` of `point`
  no_root,        ///< proven: the line of centers does not meet the surface within range
  several_roots,  ///< proven: at least two roots in range (`point`, `bound` are for the nearest)
  uncertain,      ///< double intervals could not decide (tangent line, roots too close)
};

/// The surface circumcenter of a triangle, with what proves it.
struct SurfaceCenter {
  Point3 point{};       ///< the center (NaN coordinates for no_root and uncertain)
  double bound = 0.0;   ///< proven distance from point to the exact center (infinite unless certified or several_roots)
  CenterStatus status = CenterStatus::uncertain;
  int iterations = 0;   ///< Newton steps in doubles
  int precision = 53;   ///< the bits of the arithmetic that proved it (53: double intervals)
  double t = 0.0;       ///< the line parameter of the center: point = o + t n (n unnormalized)
};

/// The surface circumcenter of t on s: the root of g(u) = F(o + u n) nearest the triangle among
/// those with |u| |n| <= range_factor R (R the circumradius of t in space), with a proven bound.
/// Throws gq::Error if t is degenerate (collinear vertices) or not finite, or range_factor <= 0.
SurfaceCenter surface_circumcenter(const ImplicitSurface& s, const Triangle3& t, double range_factor = 1.0);

/// "certified", "no root in range", "several roots in range", "uncertain".
const char* to_string(CenterStatus s) noexcept;

}  // namespace gq
