// Exact geometric predicates for every finite double.
//
//   orient2d(a,b,c)        > 0  when a, b, c are in counterclockwise order, < 0 clockwise, 0 collinear.
//   incircle(a,b,c,d)      > 0  when d lies inside the circle through a, b, c (given counterclockwise),
//                         < 0 outside, 0 on it. For clockwise a, b, c the sign is reversed.
//   orient3d(a,b,c,d)      > 0  when d lies below the plane through a, b, c, where "below" is the side
//                         from which a, b, c appear clockwise (they appear counterclockwise from above);
//                         < 0 above, 0 coplanar. Equivalently the sign of det[a-d; b-d; c-d].
//   insphere(a,b,c,d,e)    > 0  when e lies inside the sphere through a, b, c, d, given
//                         orient3d(a,b,c,d) > 0; < 0 outside, 0 on it. Reversed for negative orientation.
//
// Points are arrays of 2 (orient2d, incircle) or 3 (orient3d, insphere) doubles. The result is +1, 0
// or -1 and is the exact sign of the determinant of the real numbers the doubles represent: for random,
// nearly degenerate and exactly degenerate input alike, and at every scale from the smallest subnormal
// (2^-1074) to DBL_MAX, even when the products involved would underflow or overflow in floating point.
// No initialisation call is needed and the functions are thread-safe.
//
// Non-finite input: if any coordinate is NaN or +-Inf the result is 0. That is a documented answer,
// not a geometric one: callers must reject such coordinates at their input (the upper layers of gqmesh
// do, with an error naming the item).
//
// Each predicate P also has P_filter with the same arguments: only the inline floating-point filter,
// returning +1 or -1 when it proves the sign and 0 when it cannot decide (it never certifies a zero).
// The kernel's filtered-predicate counters use it; most callers want P itself.
//
// How: each predicate first evaluates its determinant in floating point and compares it with a proven
// bound on the rounding error (the filter below, inline so that it costs a few nanoseconds). Only
// when the sign is in doubt does it call the out-of-line adaptive stages: Shewchuk's expansion
// arithmetic (exact within the double exponent range, after an exact power-of-two rescaling), and, for
// inputs whose exponent spread no rescaling can fit, an exact integer evaluation with GMP.
// docs/robustness.md derives the bounds.
#pragma once

#include <cmath>

#include <gq/predicates/config.hpp>

namespace gq {

namespace detail {

// Out-of-line exact evaluation (every stage after the filter, on any input). Same contract as the
// public functions.
int orient2d_exact(const double* a, const double* b, const double* c) noexcept;
int orient3d_exact(const double* a, const double* b, const double* c, const double* d) noexcept;
int incircle_exact(const double* a, const double* b, const double* c, const double* d) noexcept;
int insphere_exact(const double* a, const double* b, const double* c, const double* d,
                   const double* e) noexcept;

// Filter constants. eps = 2^-53 is the unit roundoff. The relative bounds are Shewchuk's (Robust
// Adaptive Floating-Point Geometric Predicates, 1997) plus 8 eps^2 for the one extra rounding of the
// sum below. The absolute terms cover underflow, which Shewchuk's bounds ignore: a product that
// underflows commits an absolute error of up to 2^-1075 instead of a relative one, and a later
// multiplication by a factor f scales it by f. Each absolute term is at least 64 times the sum of all
// such errors (docs/robustness.md), so a determinant that is tiny in absolute terms always goes to the
// exact stages. Overflow needs no term: it makes the bound infinite, and the comparison fails.
inline constexpr double filter_eps = 0x1p-53;
inline constexpr double orient2d_rel = (3.0 + 24.0 * filter_eps) * filter_eps;
inline constexpr double orient3d_rel = (7.0 + 64.0 * filter_eps) * filter_eps;
inline constexpr double incircle_rel = (10.0 + 104.0 * filter_eps) * filter_eps;
inline constexpr double insphere_rel = (16.0 + 232.0 * filter_eps) * filter_eps;
// The absolute terms are kept normal numbers (>= 2^-1022): arithmetic on subnormals takes a slow
// microcode path on common CPUs, and the filter must stay fast for ordinary input.
inline constexpr double orient2d_abs = 0x1p-1022;
inline constexpr double underflow_unit = 0x1p-1000;

// A filter's determinant and its error bound: the sign of det is certain when |det| > bound (NaN
// compares false, so NaN or Inf input is never decided here).
struct FilterValue {
  double det, bound;
  bool decided() const noexcept { return std::fabs(det) > bound; }
  int sign() const noexcept { return decided() ? (det > 0.0 ? 1 : -1) : 0; }
};

// The stages after an undecided filter, given the filter's value (out of line, adaptive.cpp).
int orient2d_slow(const double* a, const double* b, const double* c, double det, double bound) noexcept;
int orient3d_slow(const double* a, const double* b, const double* c, const double* d, double det,
                  double bound) noexcept;
int incircle_slow(const double* a, const double* b, const double* c, const double* d, double det,
                  double bound) noexcept;
int insphere_slow(const double* a, const double* b, const double* c, const double* d, const double* e,
                  double det, double bound) noexcept;

}  // namespace detail

namespace detail {
// The filter of orient2d: its determinant and error bound.
inline FilterValue orient2d_value(const double* a, const double* b, const double* c) noexcept {
  const double acx = a[0] - c[0], bcx = b[0] - c[0];
  const double acy = a[1] - c[1], bcy = b[1] - c[1];
  double left = acx * bcy;
  double right = acy * bcx;
  const double det = left - right;
  const double bound = detail::orient2d_rel * (std::fabs(left) + std::fabs(right)) + detail::orient2d_abs;
  return {det, bound};
}
}  // namespace detail

/// The filter stage of orient2d: +1 or -1 when floating-point evaluation with a proven error bound
/// settles the sign, 0 when it cannot (it never certifies a zero). Same arguments as orient2d.
inline int orient2d_filter(const double* a, const double* b, const double* c) noexcept {
  return detail::orient2d_value(a, b, c).sign();
}

/// Orientation of three points in the plane: +1 if a, b, c are counterclockwise, -1 if clockwise,
/// 0 if collinear (exactly). Pre: a, b, c point to 2 doubles each. Returns 0 if any is NaN or Inf.
inline int orient2d(const double* a, const double* b, const double* c) noexcept {
  const detail::FilterValue v = detail::orient2d_value(a, b, c);
  if (v.decided()) [[likely]] return v.det > 0.0 ? 1 : -1;
  return detail::orient2d_slow(a, b, c, v.det, v.bound);
}

namespace detail {
// The filter of orient3d: its determinant and error bound.
inline FilterValue orient3d_value(const double* a, const double* b, const double* c, const double* d) noexcept {
  const double adx = a[0] - d[0], bdx = b[0] - d[0], cdx = c[0] - d[0];
  const double ady = a[1] - d[1], bdy = b[1] - d[1], cdy = c[1] - d[1];
  const double adz = a[2] - d[2], bdz = b[2] - d[2], cdz = c[2] - d[2];
  double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  double cdxady = cdx * ady, adxcdy = adx * cdy;
  double adxbdy = adx * bdy, bdxady = bdx * ady;
  double ta = adz * (bdxcdy - cdxbdy), tb = bdz * (cdxady - adxcdy), tc = cdz * (adxbdy - bdxady);
  const double det = ta + tb + tc;
  const double az = std::fabs(adz), bz = std::fabs(bdz), cz = std::fabs(cdz);
  double pa = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * az;
  double pb = (std::fabs(cdxady) + std::fabs(adxcdy)) * bz;
  double pc = (std::fabs(adxbdy) + std::fabs(bdxady)) * cz;
  double pz = (az + bz + cz + 1.0) * detail::underflow_unit;
  const double bound = detail::orient3d_rel * (pa + pb + pc) + pz;
  return {det, bound};
}
}  // namespace detail

/// The filter stage of orient3d: +1 or -1 when floating-point evaluation with a proven error bound
/// settles the sign, 0 when it cannot (it never certifies a zero). Same arguments as orient3d.
inline int orient3d_filter(const double* a, const double* b, const double* c, const double* d) noexcept {
  return detail::orient3d_value(a, b, c, d).sign();
}

/// Orientation of four points in space: +1 if d lies below the plane of a, b, c (the side from which
/// a, b, c appear clockwise), -1 above, 0 if coplanar (exactly). The sign of det[a-d; b-d; c-d].
/// Pre: each argument points to 3 doubles. Returns 0 if any is NaN or Inf.
inline int orient3d(const double* a, const double* b, const double* c, const double* d) noexcept {
  const detail::FilterValue v = detail::orient3d_value(a, b, c, d);
  if (v.decided()) [[likely]] return v.det > 0.0 ? 1 : -1;
  return detail::orient3d_slow(a, b, c, d, v.det, v.bound);
}

namespace detail {
// The filter of incircle: its determinant and error bound.
inline FilterValue incircle_value(const double* a, const double* b, const double* c, const double* d) noexcept {
  const double adx = a[0] - d[0], bdx = b[0] - d[0], cdx = c[0] - d[0];
  const double ady = a[1] - d[1], bdy = b[1] - d[1], cdy = c[1] - d[1];
  double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  double cdxady = cdx * ady, adxcdy = adx * cdy;
  double adxbdy = adx * bdy, bdxady = bdx * ady;
  double ax2 = adx * adx, ay2 = ady * ady, bx2 = bdx * bdx, by2 = bdy * bdy, cx2 = cdx * cdx,
         cy2 = cdy * cdy;
  const double alift = ax2 + ay2, blift = bx2 + by2, clift = cx2 + cy2;
  double ta = alift * (bdxcdy - cdxbdy), tb = blift * (cdxady - adxcdy), tc = clift * (adxbdy - bdxady);
  double pa = (std::fabs(bdxcdy) + std::fabs(cdxbdy)) * alift;
  double pb = (std::fabs(cdxady) + std::fabs(adxcdy)) * blift;
  double pc = (std::fabs(adxbdy) + std::fabs(bdxady)) * clift;
  double pl = (alift + blift + clift + 1.0) * detail::underflow_unit;
  const double det = ta + tb + tc;
  const double bound = detail::incircle_rel * (pa + pb + pc) + pl;
  return {det, bound};
}
}  // namespace detail

/// The filter stage of incircle: +1 or -1 when floating-point evaluation with a proven error bound
/// settles the sign, 0 when it cannot (it never certifies a zero). Same arguments as incircle.
inline int incircle_filter(const double* a, const double* b, const double* c, const double* d) noexcept {
  return detail::incircle_value(a, b, c, d).sign();
}

/// In-circle test: for counterclockwise a, b, c, +1 if d lies inside their circumcircle, -1 outside,
/// 0 on it (exactly); the sign is reversed when a, b, c are clockwise, and for collinear a, b, c it
/// is the side of the line (orientation of a, b, d times ...) as the determinant gives it.
/// Pre: each argument points to 2 doubles. Returns 0 if any is NaN or Inf.
inline int incircle(const double* a, const double* b, const double* c, const double* d) noexcept {
  const detail::FilterValue v = detail::incircle_value(a, b, c, d);
  if (v.decided()) [[likely]] return v.det > 0.0 ? 1 : -1;
  return detail::incircle_slow(a, b, c, d, v.det, v.bound);
}

namespace detail {
// The filter of insphere: its determinant and error bound.
inline FilterValue insphere_value(const double* a, const double* b, const double* c, const double* d,
                           const double* e) noexcept {
  const double aex = a[0] - e[0], bex = b[0] - e[0], cex = c[0] - e[0], dex = d[0] - e[0];
  const double aey = a[1] - e[1], bey = b[1] - e[1], cey = c[1] - e[1], dey = d[1] - e[1];
  const double aez = a[2] - e[2], bez = b[2] - e[2], cez = c[2] - e[2], dez = d[2] - e[2];
  double aexbey = aex * bey, bexaey = bex * aey;
  double bexcey = bex * cey, cexbey = cex * bey;
  double cexdey = cex * dey, dexcey = dex * cey;
  double dexaey = dex * aey, aexdey = aex * dey;
  double aexcey = aex * cey, cexaey = cex * aey;
  double bexdey = bex * dey, dexbey = dex * bey;
  const double ab = aexbey - bexaey, bc = bexcey - cexbey, cd = cexdey - dexcey;
  const double da = dexaey - aexdey, ac = aexcey - cexaey, bd = bexdey - dexbey;
  double abc1 = aez * bc, abc2 = bez * ac, abc3 = cez * ab;
  double bcd1 = bez * cd, bcd2 = cez * bd, bcd3 = dez * bc;
  double cda1 = cez * da, cda2 = dez * ac, cda3 = aez * cd;
  double dab1 = dez * ab, dab2 = aez * bd, dab3 = bez * da;
  double ax2 = aex * aex, ay2 = aey * aey, az2 = aez * aez;
  double bx2 = bex * bex, by2 = bey * bey, bz2 = bez * bez;
  double cx2 = cex * cex, cy2 = cey * cey, cz2 = cez * cez;
  double dx2 = dex * dex, dy2 = dey * dey, dz2 = dez * dez;
  const double abc = (abc1 - abc2) + abc3;
  const double bcd = (bcd1 - bcd2) + bcd3;
  const double cda = (cda1 + cda2) + cda3;
  const double dab = (dab1 + dab2) + dab3;
  const double alift = (ax2 + ay2) + az2, blift = (bx2 + by2) + bz2;
  const double clift = (cx2 + cy2) + cz2, dlift = (dx2 + dy2) + dz2;
  double t1 = dlift * abc, t2 = clift * dab, t3 = blift * cda, t4 = alift * bcd;
  const double det = (t1 - t2) + (t3 - t4);

  const double az = std::fabs(aez), bz = std::fabs(bez), cz = std::fabs(cez), dz = std::fabs(dez);
  const double p_ab = std::fabs(aexbey) + std::fabs(bexaey), p_bc = std::fabs(bexcey) + std::fabs(cexbey);
  const double p_cd = std::fabs(cexdey) + std::fabs(dexcey), p_da = std::fabs(dexaey) + std::fabs(aexdey);
  const double p_ac = std::fabs(aexcey) + std::fabs(cexaey), p_bd = std::fabs(bexdey) + std::fabs(dexbey);
  double q_abc = (p_bc * az + p_ac * bz) + p_ab * cz;
  double q_bcd = (p_cd * bz + p_bd * cz) + p_bc * dz;
  double q_cda = (p_da * cz + p_ac * dz) + p_cd * az;
  double q_dab = (p_ab * dz + p_bd * az) + p_da * bz;
  double perm = (dlift * q_abc + clift * q_dab) + (blift * q_cda + alift * q_bcd);
  const double lifts = (alift + blift) + (clift + dlift);
  // Covers L^2, L*Z, L and 1 (L: the lifts, Z: the |z| differences); overflows only where the
  // determinant itself would.
  double pu = ((lifts + (az + bz + cz + dz) + 1.0) * lifts + 1.0) * detail::underflow_unit;
  const double bound = detail::insphere_rel * perm + pu;
  return {det, bound};
}
}  // namespace detail

/// The filter stage of insphere: +1 or -1 when floating-point evaluation with a proven error bound
/// settles the sign, 0 when it cannot (it never certifies a zero). Same arguments as insphere.
inline int insphere_filter(const double* a, const double* b, const double* c, const double* d,
                           const double* e) noexcept {
  return detail::insphere_value(a, b, c, d, e).sign();
}

/// In-sphere test: for a, b, c, d with orient3d(a,b,c,d) > 0, +1 if e lies inside their
/// circumsphere, -1 outside, 0 on it (exactly); the sign is reversed for negative orientation.
/// Pre: each argument points to 3 doubles. Returns 0 if any is NaN or Inf.
inline int insphere(const double* a, const double* b, const double* c, const double* d,
                    const double* e) noexcept {
  const detail::FilterValue v = detail::insphere_value(a, b, c, d, e);
  if (v.decided()) [[likely]] return v.det > 0.0 ? 1 : -1;
  return detail::insphere_slow(a, b, c, d, e, v.det, v.bound);
}

}  // namespace gq
