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
// When double intervals are too wide to decide (a very flat triangle, two roots a few ulps apart),
// the proof is repeated in MPFR intervals (<gq/kernel/big_interval.hpp>) at 128, 256, 512 and 1024
// bits, for surfaces that provide MPFR enclosures (the built-in ones and expressions do); only
// then is the answer `uncertain`.
#pragma once

#include <array>
#include <functional>
#include <limits>
#include <memory>
#include <string>

#include <gq/kernel/big_interval.hpp>
#include <gq/kernel/geometry.hpp>
#include <gq/kernel/interval.hpp>

namespace gq {

/// A box of space: the three coordinates as intervals.
template <class I>
struct IBox3 {
  I x, y, z;
};
using IntervalBox3 = IBox3<Interval>;
using BigIntervalBox3 = IBox3<BigInterval>;

namespace detail {
class UpwardSurface;
struct Upward;
}  // namespace detail

/// An implicit surface F(p) = 0 (F smooth near the surface, its gradient non-zero on it),
/// evaluable in doubles and over boxes in intervals. The interval versions must enclose every
/// value of F and of its gradient over the box (outward rounding): the proofs rest on them.
class ImplicitSurface {
 public:
  virtual ~ImplicitSurface() = default;
  virtual double value(const Point3& p) const = 0;
  virtual Vector3 gradient(const Point3& p) const = 0;
  /// Both at once, for Newton's method (the default calls the two above; a surface that gets the
  /// value with the gradient, as by automatic differentiation, overrides it).
  virtual double value_and_gradient(const Point3& p, Vector3& g) const {
    g = gradient(p);
    return value(p);
  }
  virtual Interval value(const IntervalBox3& b) const = 0;
  virtual std::array<Interval, 3> gradient(const IntervalBox3& b) const = 0;
  /// What the surface is, for messages: "sphere(1)".
  virtual std::string describe() const = 0;
  /// Whether the MPFR enclosures below are available (the default: no, and the solvers then stop
  /// at double intervals).
  virtual bool has_big_enclosures() const { return false; }
  /// Enclosures in MPFR intervals at the working precision (BigInterval::Precision). The
  /// defaults throw gq::Error; override them together with has_big_enclosures().
  virtual BigInterval value(const BigIntervalBox3& b) const;
  virtual std::array<BigInterval, 3> gradient(const BigIntervalBox3& b) const;

 private:
  friend struct detail::Upward;
  // The library's own surfaces also evaluate with the rounding mode upward (the certified
  // solvers' fast path); others return null.
  virtual const detail::UpwardSurface* upward() const noexcept { return nullptr; }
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
  /// Optional: the same enclosures in MPFR intervals, for the precision retry.
  std::function<BigInterval(const BigIntervalBox3&)> value_big;
  std::function<std::array<BigInterval, 3>(const BigIntervalBox3&)> gradient_big;
  std::string name = "implicit";
};
std::shared_ptr<const ImplicitSurface> implicit_surface(ImplicitCallables f);

/// What surface_circumcenter() could prove.
enum class CenterStatus {
  certified,      ///< exactly one root in range, and the exact center lies within `bound` of `point`
  no_root,        ///< proven: the line of centers does not meet the surface within range
  several_roots,  ///< proven: at least two roots in range (`point`, `bound` are for the nearest)
  uncertain,      ///< not decided at 1024 bits (a tangent line, a double root), or at double
                  ///< precision for a surface without MPFR enclosures
};

/// The surface circumcenter of a triangle, with what proves it.
struct SurfaceCenter {
  Point3 point{};       ///< the center (NaN coordinates for no_root and uncertain)
  double bound = 0.0;   ///< proven distance from point to the exact center (infinite unless certified or several_roots)
  CenterStatus status = CenterStatus::uncertain;
  int iterations = 0;   ///< Newton steps in doubles
  int precision = 53;   ///< the bits of the interval arithmetic that decided it (53: doubles; the
                        ///< MPFR retry: 128 to 1024; uncertain: the last precision tried)
  double t = 0.0;       ///< the line parameter of the center: point = o + t n (n unnormalized)
  /// On a parametric patch (<gq/kernel/patch.hpp>): the (u, v) of the center; NaN otherwise.
  Point2 parameters{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
};

/// The surface circumcenter of t on s: the root of g(u) = F(o + u n) nearest the triangle among
/// those with |u| |n| <= range_factor R (R the circumradius of t in space), with a proven bound.
/// Throws gq::Error if t is degenerate (collinear vertices, decided exactly) or not finite, or
/// range_factor <= 0.
SurfaceCenter surface_circumcenter(const ImplicitSurface& s, const Triangle3& t, double range_factor = 1.0);

/// "certified", "no root in range", "several roots in range", "uncertain".
const char* to_string(CenterStatus s) noexcept;

/// How surface_incircle() decided.
enum class InCircleHow {
  doubles,    ///< from the center's double-interval enclosure
  mpfr,       ///< from an MPFR enclosure of the center (128 to 1024 bits)
  tie,        ///< undecided at 1024 bits: d is on the circle as far as that precision tells
  no_center,  ///< the center is not certified (no root, uncertain): nothing decided
};

/// The surface in-circle test's answer.
struct SurfaceInCircle {
  /// positive: d is strictly inside the surface circumcircle of a, b, c (nearer the exact surface
  /// circumcenter than a is); negative: strictly outside; zero: a tie or no center (see how).
  Sign sign = Sign::zero;
  InCircleHow how = InCircleHow::no_center;
  int precision = 53;    ///< the bits of the arithmetic that decided it (the last tried for a tie)
  SurfaceCenter center;  ///< the center of a, b, c (surface_circumcenter's answer)
  /// The flip rule's reading: inside only when proven. A tie counts as not inside, so that an edge
  /// between cocircular points is never flipped (both diagonals stay legal and flipping stops).
  bool inside() const noexcept { return sign == Sign::positive; }
};

/// Is d inside the surface circumcircle of a, b, c (the part of the surface within the sphere
/// through them about their surface circumcenter)? Decided from the certified center: the sign of
/// |a - c|^2 - |d - c|^2 over the center's enclosure c; when that enclosure straddles, the center
/// is enclosed again in MPFR intervals at 128, 256, 512 and 1024 bits (surfaces with MPFR
/// enclosures); what is still undecided is reported as a tie. For several roots in range the
/// nearest is used, as by surface_circumcenter. Throws as surface_circumcenter does, and if d is
/// not finite.
SurfaceInCircle surface_incircle(const ImplicitSurface& s, const Point3& a, const Point3& b, const Point3& c,
                                 const Point3& d, double range_factor = 1.0);

/// The same test with the center of t known: `center` must be surface_circumcenter(s, t,
/// range_factor)'s answer (a mesher keeps it per triangle and tests several points against it).
SurfaceInCircle surface_incircle(const ImplicitSurface& s, const Triangle3& t, const SurfaceCenter& center,
                                 const Point3& d, double range_factor = 1.0);

/// "decided in double intervals", "decided in MPFR intervals", "tie", "no certified center".
const char* to_string(InCircleHow h) noexcept;

}  // namespace gq
