// Parametric patches P(u, v) and boundary curves on surfaces, with their certified solvers:
// Solver 1 (the surface circumcenter) on a patch, by Krawczyk's operator on the three unknowns
// (u, v, t) of P(u, v) = o + t n, and Solver 2 (the point of a boundary curve equidistant from two
// of its points: Algorithm B's curved split), by interval Newton. Both repeat the proof in MPFR
// intervals (128 to 1024 bits) when double intervals cannot decide, as surface_circumcenter does
// on implicit surfaces (<gq/kernel/surface.hpp>).
#pragma once

#include <array>
#include <memory>
#include <string>

#include <gq/kernel/big_interval.hpp>
#include <gq/kernel/geometry.hpp>
#include <gq/kernel/interval.hpp>
#include <gq/kernel/surface.hpp>

namespace gq {

/// A point of a patch and its two partial derivatives (P, dP/du, dP/dv), over a number type.
template <class T>
struct PatchJet {
  std::array<T, 3> p, pu, pv;
};

/// The parameter rectangle [u0, u1] x [v0, v1] of a patch. A periodic direction (the patch closes
/// on itself: P(u0, v) = P(u1, v)) is not a boundary: the solvers' search windows extend across it.
struct PatchDomain {
  double u0 = 0, u1 = 1, v0 = 0, v1 = 1;
  bool u_periodic = false, v_periodic = false;
};

namespace detail {
class UpwardPatch;
struct Upward;
}  // namespace detail

/// A smooth parametric patch with its partial derivatives, evaluable in doubles, over intervals
/// (outward rounded: the proofs rest on them) and, optionally, over MPFR intervals.
class ParametricPatch {
 public:
  virtual ~ParametricPatch() = default;
  virtual PatchJet<double> jet(double u, double v) const = 0;
  virtual PatchJet<Interval> jet(const Interval& u, const Interval& v) const = 0;
  /// Whether the MPFR version below is available (the built-in patches have it).
  virtual bool has_big_enclosures() const { return false; }
  /// The default throws gq::Error.
  virtual PatchJet<BigInterval> jet(const BigInterval& u, const BigInterval& v) const;
  virtual PatchDomain domain() const = 0;
  virtual std::string describe() const = 0;
  /// P(u, v) in doubles.
  Point3 point(double u, double v) const;

 private:
  friend struct detail::Upward;
  // The library's own patches also evaluate with the rounding mode upward (the certified solvers'
  // fast path); others return null.
  virtual const detail::UpwardPatch* upward() const noexcept { return nullptr; }
};

/// The cylinder of radius r around the z axis: P = (r cos u, r sin u, v), u in [0, 2 pi]
/// (periodic), v in [0, height]. Throws gq::Error unless r > 0 and height > 0 (finite).
std::shared_ptr<const ParametricPatch> cylinder_patch(double r, double height);
/// A patch of the torus around the z axis, radii R > r > 0: P = ((R + r cos v) cos u,
/// (R + r cos v) sin u, r sin v) over the given rectangle (default: the whole torus, periodic in
/// both). A direction spanning 2 pi or more is made periodic.
std::shared_ptr<const ParametricPatch> torus_patch(double R, double r,
                                                   PatchDomain d = {0, 6.283185307179586, 0, 6.283185307179586, true, true});
/// A wing: the NACA 4-digit airfoil `naca` (e.g. 2412: 2% camber at 40% chord, 12% thick) of the
/// given chord, swept along z from 0 to span (the paper's figure 4). u in [-1, 1] runs around the
/// section: x = chord u^2 from the trailing edge (u = -1, lower surface) through the leading edge
/// (u = 0) back to it (u = 1, upper surface), so that sqrt(x) is |u| and P is smooth at the leading
/// edge; v in [0, span] is z. The thickness is the standard polynomial with the closed trailing
/// edge (-0.1036 x^4), laid perpendicular to the mean camber line. Throws gq::Error for a code
/// outside 0001..9999 (thickness 1..99%, a camber with its position 1..9), chord or span <= 0.
std::shared_ptr<const ParametricPatch> wing_patch(int naca, double chord, double span);

/// Solver 1 on a patch: the surface circumcenter of t, whose vertices are near P at the parameters
/// `params` (used to start Newton's method and to place the search window). The answer is the
/// solution (u, v, s) of P(u, v) = o + s n nearest the triangle's plane among those in the window:
/// |s| |n| <= range_factor R, and (u, v) in the parameter box of `params` grown on every side by
/// its own extent plus (1 + range_factor) R / |dP/du| (in u) and (1 + range_factor) R / |dP/dv|
/// (in v), at the parameters' mean, clipped to the domain in its non-periodic directions. `bound` is proven by Krawczyk's operator (the
/// statuses as for implicit surfaces); `parameters` holds (u, v) of the returned point.
SurfaceCenter surface_circumcenter(const ParametricPatch& s, const Triangle3& t, const std::array<Point2, 3>& params,
                                   double range_factor = 1.0);

/// A point of a curve and its derivative, over a number type.
template <class T>
struct CurveJet {
  std::array<T, 3> p, dp;
};

/// A smooth curve C(s), s in [s0, s1], on a surface: the boundary curves of Algorithm B.
class SurfaceCurve {
 public:
  virtual ~SurfaceCurve() = default;
  virtual CurveJet<double> jet(double s) const = 0;
  virtual CurveJet<Interval> jet(const Interval& s) const = 0;
  virtual bool has_big_enclosures() const { return false; }
  /// The default throws gq::Error.
  virtual CurveJet<BigInterval> jet(const BigInterval& s) const;
  virtual std::array<double, 2> domain() const = 0;
  virtual std::string describe() const = 0;
  /// C(s) in doubles.
  Point3 point(double s) const;
};

/// The circle of sphere(r) at polar angle theta from +z: C(s) = r (sin theta cos s, sin theta
/// sin s, cos theta), s in [0, 2 pi] (the boundary of cap(r, theta)). Pre: 0 < theta < pi.
std::shared_ptr<const SurfaceCurve> sphere_circle(double r, double theta);
/// The iso-parameter lines of a patch: u fixed (s = v) or v fixed (s = u).
std::shared_ptr<const SurfaceCurve> iso_u_line(std::shared_ptr<const ParametricPatch> patch, double u);
std::shared_ptr<const SurfaceCurve> iso_v_line(std::shared_ptr<const ParametricPatch> patch, double v);
/// The airfoil section of wing_patch(naca, chord, span) at the span station z (an iso-v line).
std::shared_ptr<const SurfaceCurve> airfoil_section(int naca, double chord, double span, double z);

/// Solver 2's answer: the curve point equidistant from two points.
struct CurvePoint {
  Point3 point{};      ///< the point (NaN coordinates unless certified or several_roots)
  double bound = 0.0;  ///< proven distance from point to the exact equidistant curve point
  CenterStatus status = CenterStatus::uncertain;
  double s = 0.0;      ///< its curve parameter
  int iterations = 0;  ///< Newton steps in doubles
  int precision = 53;  ///< the bits of the interval arithmetic that decided it
};

/// Solver 2: the point C(s) with s between sp and sq that is equidistant from p and q (the two
/// points, exact as given, usually near C(sp) and C(sq)): the root of |C(s) - p|^2 - |C(s) - q|^2,
/// proven by interval Newton. several_roots: two or more in the range (the point is the one
/// nearest the middle of [sp, sq]). Throws gq::Error for non-finite input, p == q or sp == sq.
CurvePoint equidistant_point(const SurfaceCurve& c, const Point3& p, const Point3& q, double sp, double sq);

}  // namespace gq
