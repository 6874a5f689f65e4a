// The exact stages behind the inline filters of <gq/predicates.hpp>.
//
// Each predicate runs, on a copy of its input rescaled into the exponent window of range.hpp:
//   stage DD  the determinant of the exact coordinate differences in double-double arithmetic
//             (double_double.hpp), with a proven error bound E = c P (P the permanent). Its sign is
//             the answer when it exceeds E; and since the exact determinant is an integer multiple
//             of Q = 2^(k lsb) (every coordinate is a multiple of 2^lsb, the determinant a degree-k
//             polynomial with integer coefficients), it is exactly zero when |DD| + E < Q. That
//             settles nearly-degenerate input and exact degeneracies of input with few significant
//             bits (integer grids, lattices, scaled or translated) at double-double cost.
//   stage D   the exact determinant as an expansion (Shewchuk's arithmetic, expansion.hpp).
// Inputs that no power of two brings into the window go to the GMP stage (exact_gmp.cpp), as does
// insphere's stage D. docs/robustness.md derives every constant.
#include <gq/predicates.hpp>

#include <bit>
#include <cstdint>

#include "double_double.hpp"
#include "expansion.hpp"
#include "range.hpp"

namespace gq::detail {

int orient2d_gmp(const double* a, const double* b, const double* c) noexcept;
int orient3d_gmp(const double* a, const double* b, const double* c, const double* d) noexcept;
int incircle_gmp(const double* a, const double* b, const double* c, const double* d) noexcept;
int insphere_gmp(const double* a, const double* b, const double* c, const double* d,
                 const double* e) noexcept;

namespace {

constexpr double u = 0x1p-53;
// Bounds on the double-double evaluation error, as multiples of the permanent: ((1 + 9u^2)^D - 1)
// for an evaluation of depth D, rounded up generously (D = 2, 5, 5, 8).
constexpr double orient2d_dd = 20.0 * u * u;
constexpr double orient3d_dd = 48.0 * u * u;
constexpr double incircle_dd = 48.0 * u * u;
constexpr double insphere_dd = 80.0 * u * u;

constexpr int undecided = 2;

// 2^e for a normal exponent e.
inline double pow2(int e) noexcept {
  return std::bit_cast<double>(static_cast<std::uint64_t>(e + 1023) << 52);
}

// The sign of the exact determinant, given its double-double value det with |det - exact| <= bound
// and the knowledge that exact is an integer multiple of quantum; undecided if neither test settles
// it. The factors (1 +- 4u) absorb the rounding of these comparisons and |det.lo| <= u |det.hi|.
inline int dd_decide(DD det, double bound, double quantum) noexcept {
  const double h = std::fabs(det.hi);
  if (h > bound * (1.0 + 4.0 * u)) return (det.hi > 0.0) - (det.hi < 0.0);
  if (h * (1.0 + 4.0 * u) + bound < quantum * (1.0 - 4.0 * u)) return 0;
  return undecided;
}

// ---------------------------------------------------------------------------------------------
// The integer stage's determinants (range.hpp, integer_differences): exact in 128-bit integers for
// differences below 2^B, B = 62, 41, 30, 24 (each bound keeps every intermediate below 2^127).

#if defined(__SIZEOF_INT128__)
#define GQ_HAVE_INT128 1
__extension__ typedef __int128 i128;  // __extension__: a GNU type, outside ISO C++ (-Wpedantic)

inline int sign128(i128 v) noexcept { return (v > 0) - (v < 0); }
inline i128 mul(std::int64_t a, std::int64_t b) noexcept { return static_cast<i128>(a) * b; }

int orient2d_integer(const std::int64_t (&d)[2][2]) noexcept {
  return sign128(mul(d[0][0], d[1][1]) - mul(d[0][1], d[1][0]));
}

int orient3d_integer(const std::int64_t (&d)[3][3]) noexcept {
  // adz (bdx cdy - cdx bdy) + bdz (cdx ady - adx cdy) + cdz (adx bdy - bdx ady); minors < 2^83.
  const i128 bc = mul(d[1][0], d[2][1]) - mul(d[2][0], d[1][1]);
  const i128 ca = mul(d[2][0], d[0][1]) - mul(d[0][0], d[2][1]);
  const i128 ab = mul(d[0][0], d[1][1]) - mul(d[1][0], d[0][1]);
  return sign128(bc * d[0][2] + ca * d[1][2] + ab * d[2][2]);
}

int incircle_integer(const std::int64_t (&d)[3][2]) noexcept {
  // lifts and minors < 2^61, products < 2^122.
  const i128 bc = mul(d[1][0], d[2][1]) - mul(d[2][0], d[1][1]);
  const i128 ca = mul(d[2][0], d[0][1]) - mul(d[0][0], d[2][1]);
  const i128 ab = mul(d[0][0], d[1][1]) - mul(d[1][0], d[0][1]);
  const i128 la = mul(d[0][0], d[0][0]) + mul(d[0][1], d[0][1]);
  const i128 lb = mul(d[1][0], d[1][0]) + mul(d[1][1], d[1][1]);
  const i128 lc = mul(d[2][0], d[2][0]) + mul(d[2][1], d[2][1]);
  return sign128(la * bc + lb * ca + lc * ab);
}

int insphere_integer(const std::int64_t (&d)[4][3]) noexcept {
  // 2x2 minors < 2^49, 3x3 minors < 2^75, lifts < 2^50, products < 2^125, their sum < 2^127.
  const std::int64_t(&a)[3] = d[0];
  const std::int64_t(&b)[3] = d[1];
  const std::int64_t(&c)[3] = d[2];
  const std::int64_t(&e)[3] = d[3];
  const i128 ab = mul(a[0], b[1]) - mul(b[0], a[1]), bc = mul(b[0], c[1]) - mul(c[0], b[1]);
  const i128 cd = mul(c[0], e[1]) - mul(e[0], c[1]), da = mul(e[0], a[1]) - mul(a[0], e[1]);
  const i128 ac = mul(a[0], c[1]) - mul(c[0], a[1]), bd = mul(b[0], e[1]) - mul(e[0], b[1]);
  const i128 abc = (bc * a[2] - ac * b[2]) + ab * c[2];
  const i128 bcd = (cd * b[2] - bd * c[2]) + bc * e[2];
  const i128 cda = (da * c[2] + ac * e[2]) + cd * a[2];
  const i128 dab = (ab * e[2] + bd * a[2]) + da * b[2];
  auto lift = [](const std::int64_t(&p)[3]) { return mul(p[0], p[0]) + mul(p[1], p[1]) + mul(p[2], p[2]); };
  return sign128((lift(e) * abc - lift(c) * dab) + (lift(b) * cda - lift(a) * bcd));
}
#endif  // __SIZEOF_INT128__

// ---------------------------------------------------------------------------------------------
// orient2d

int orient2d_in_window(const double* a, const double* b, const double* c, int lsb) noexcept {
  const DD acx = dd_diff(a[0], c[0]), bcx = dd_diff(b[0], c[0]);
  const DD acy = dd_diff(a[1], c[1]), bcy = dd_diff(b[1], c[1]);
  const DD det = dd_sub(dd_mul(acx, bcy), dd_mul(acy, bcx));
  const double permanent = std::fabs(acx.hi * bcy.hi) + std::fabs(acy.hi * bcx.hi);
  const int s = dd_decide(det, orient2d_dd * permanent, pow2(2 * lsb));
  if (s != undecided) return s;

  // Stage D: (acx+acxt)(bcy+bcyt) - (acy+acyt)(bcx+bcxt) = B + u + v + w, each exact.
  double bexp[4], e1[4], e2[4], e3[4], s1[8], s2[12], fin[16];
  const int nb = two_two_product_diff(acx.hi, bcy.hi, acy.hi, bcx.hi, bexp);
  const int n1 = two_two_product_diff(acx.lo, bcy.hi, acy.lo, bcx.hi, e1);
  const int n2 = two_two_product_diff(acx.hi, bcy.lo, acy.hi, bcx.lo, e2);
  const int n3 = two_two_product_diff(acx.lo, bcy.lo, acy.lo, bcx.lo, e3);
  const int m1 = expansion_sum(nb, bexp, n1, e1, s1);
  const int m2 = expansion_sum(m1, s1, n2, e2, s2);
  const int m3 = expansion_sum(m2, s2, n3, e3, fin);
  return sign_of(m3, fin);
}

// ---------------------------------------------------------------------------------------------
// Helpers shared by the 3x3 and 4x4 cases.

// h = sum of three expansions.
inline int sum3(int alen, const double* x, int blen, const double* y, int clen, const double* z,
                double* scratch, double* h) noexcept {
  const int n = expansion_sum(alen, x, blen, y, scratch);
  return expansion_sum(n, scratch, clen, z, h);
}

// O(p,q,r) = det [px py 1; qx qy 1; rx ry 1] from the 2x2 minors m_pq + m_qr + m_rp.
struct Minor {
  double v[4];
  int n;
};
inline Minor minor2(const double* p, const double* q) noexcept {  // px*qy - qx*py
  Minor m;
  m.n = two_two_product_diff(p[0], q[1], q[0], p[1], m.v);
  return m;
}
inline Minor neg(Minor m) noexcept {
  negate(m.n, m.v);
  return m;
}
inline int orient_from_minors(const Minor& x, const Minor& y, const Minor& z, double* h) noexcept {
  double t[8];
  return sum3(x.n, x.v, y.n, y.v, z.n, z.v, t, h);  // h holds 12
}

// ---------------------------------------------------------------------------------------------
// orient3d

// Exact det4 [x y z 1] of raw coordinates: az*O(b,c,d) - bz*O(a,c,d) + cz*O(a,b,d) - dz*O(a,b,c).
int orient3d_stage_d(const double* a, const double* b, const double* c, const double* d) noexcept {
  const Minor ab = minor2(a, b), bc = minor2(b, c), cd = minor2(c, d);
  const Minor da = minor2(d, a), ac = minor2(a, c), bd = minor2(b, d);
  double obcd[12], oacd[12], oabd[12], oabc[12];
  const int nbcd = orient_from_minors(bc, cd, neg(bd), obcd);
  const int nacd = orient_from_minors(ac, cd, da, oacd);
  const int nabd = orient_from_minors(ab, bd, da, oabd);
  const int nabc = orient_from_minors(ab, bc, neg(ac), oabc);
  double ta[24], tb[24], tc[24], td[24];
  const int na = scale_expansion(nbcd, obcd, a[2], ta);
  const int nb = scale_expansion(nacd, oacd, -b[2], tb);
  const int nc = scale_expansion(nabd, oabd, c[2], tc);
  const int nd = scale_expansion(nabc, oabc, -d[2], td);
  double s1[48], s2[48], fin[96];
  const int n1 = expansion_sum(na, ta, nb, tb, s1);
  const int n2 = expansion_sum(nc, tc, nd, td, s2);
  const int n = expansion_sum(n1, s1, n2, s2, fin);
  return sign_of(n, fin);
}

int orient3d_in_window(const double* a, const double* b, const double* c, const double* d, int lsb) noexcept {
  const DD adx = dd_diff(a[0], d[0]), bdx = dd_diff(b[0], d[0]), cdx = dd_diff(c[0], d[0]);
  const DD ady = dd_diff(a[1], d[1]), bdy = dd_diff(b[1], d[1]), cdy = dd_diff(c[1], d[1]);
  const DD adz = dd_diff(a[2], d[2]), bdz = dd_diff(b[2], d[2]), cdz = dd_diff(c[2], d[2]);
  // adz (bdx cdy - cdx bdy) + bdz (cdx ady - adx cdy) + cdz (adx bdy - bdx ady): depth 5.
  const DD bc = dd_sub(dd_mul(bdx, cdy), dd_mul(cdx, bdy));
  const DD ca = dd_sub(dd_mul(cdx, ady), dd_mul(adx, cdy));
  const DD ab = dd_sub(dd_mul(adx, bdy), dd_mul(bdx, ady));
  const DD det = dd_add(dd_add(dd_mul(adz, bc), dd_mul(bdz, ca)), dd_mul(cdz, ab));
  const double permanent =
      (std::fabs(bdx.hi * cdy.hi) + std::fabs(cdx.hi * bdy.hi)) * std::fabs(adz.hi) +
      (std::fabs(cdx.hi * ady.hi) + std::fabs(adx.hi * cdy.hi)) * std::fabs(bdz.hi) +
      (std::fabs(adx.hi * bdy.hi) + std::fabs(bdx.hi * ady.hi)) * std::fabs(cdz.hi);
  const int s = dd_decide(det, orient3d_dd * permanent, pow2(3 * lsb));
  if (s != undecided) return s;
  return orient3d_stage_d(a, b, c, d);
}

// ---------------------------------------------------------------------------------------------
// incircle

// lift(p) * x as an expansion: (px^2 + py^2) * x. h holds 8 * xlen.
inline int lift2_times(const double* p, int xlen, const double* x, double* h) noexcept {
  double scratch[48], hx[96], hy[96];
  const int nx = scale_expansion_twice(xlen, x, p[0], scratch, hx);
  const int ny = scale_expansion_twice(xlen, x, p[1], scratch, hy);
  return expansion_sum(nx, hx, ny, hy, h);
}

// Exact det4 [x y x^2+y^2 1] of raw coordinates:
//   a^2 O(b,c,d) - b^2 O(a,c,d) + c^2 O(a,b,d) - d^2 O(a,b,c).
int incircle_stage_d(const double* a, const double* b, const double* c, const double* d) noexcept {
  const Minor ab = minor2(a, b), bc = minor2(b, c), cd = minor2(c, d);
  const Minor da = minor2(d, a), ac = minor2(a, c), bd = minor2(b, d);
  double obcd[12], oacd[12], oabd[12], oabc[12];
  const int nbcd = orient_from_minors(bc, cd, neg(bd), obcd);
  int nacd = orient_from_minors(ac, cd, da, oacd);
  const int nabd = orient_from_minors(ab, bd, da, oabd);
  int nabc = orient_from_minors(ab, bc, neg(ac), oabc);
  negate(nacd, oacd);
  negate(nabc, oabc);
  double ta[96], tb[96], tc[96], td[96];
  const int na = lift2_times(a, nbcd, obcd, ta);
  const int nb = lift2_times(b, nacd, oacd, tb);
  const int nc = lift2_times(c, nabd, oabd, tc);
  const int nd = lift2_times(d, nabc, oabc, td);
  double s1[192], s2[192], fin[384];
  const int n1 = expansion_sum(na, ta, nb, tb, s1);
  const int n2 = expansion_sum(nc, tc, nd, td, s2);
  const int n = expansion_sum(n1, s1, n2, s2, fin);
  return sign_of(n, fin);
}

int incircle_in_window(const double* a, const double* b, const double* c, const double* d, int lsb) noexcept {
  const DD adx = dd_diff(a[0], d[0]), bdx = dd_diff(b[0], d[0]), cdx = dd_diff(c[0], d[0]);
  const DD ady = dd_diff(a[1], d[1]), bdy = dd_diff(b[1], d[1]), cdy = dd_diff(c[1], d[1]);
  // alift (bdx cdy - cdx bdy) + blift (cdx ady - adx cdy) + clift (adx bdy - bdx ady): depth 5.
  const DD bc = dd_sub(dd_mul(bdx, cdy), dd_mul(cdx, bdy));
  const DD ca = dd_sub(dd_mul(cdx, ady), dd_mul(adx, cdy));
  const DD ab = dd_sub(dd_mul(adx, bdy), dd_mul(bdx, ady));
  const DD alift = dd_add(dd_mul(adx, adx), dd_mul(ady, ady));
  const DD blift = dd_add(dd_mul(bdx, bdx), dd_mul(bdy, bdy));
  const DD clift = dd_add(dd_mul(cdx, cdx), dd_mul(cdy, cdy));
  const DD det = dd_add(dd_add(dd_mul(alift, bc), dd_mul(blift, ca)), dd_mul(clift, ab));
  const double permanent =
      (std::fabs(bdx.hi * cdy.hi) + std::fabs(cdx.hi * bdy.hi)) * alift.hi +
      (std::fabs(cdx.hi * ady.hi) + std::fabs(adx.hi * cdy.hi)) * blift.hi +
      (std::fabs(adx.hi * bdy.hi) + std::fabs(bdx.hi * ady.hi)) * clift.hi;
  const int s = dd_decide(det, incircle_dd * permanent, pow2(4 * lsb));
  if (s != undecided) return s;
  return incircle_stage_d(a, b, c, d);
}

// ---------------------------------------------------------------------------------------------
// insphere

int insphere_in_window(const double* a, const double* b, const double* c, const double* d, const double* e,
                       int lsb) noexcept {
  const DD aex = dd_diff(a[0], e[0]), bex = dd_diff(b[0], e[0]), cex = dd_diff(c[0], e[0]),
           dex = dd_diff(d[0], e[0]);
  const DD aey = dd_diff(a[1], e[1]), bey = dd_diff(b[1], e[1]), cey = dd_diff(c[1], e[1]),
           dey = dd_diff(d[1], e[1]);
  const DD aez = dd_diff(a[2], e[2]), bez = dd_diff(b[2], e[2]), cez = dd_diff(c[2], e[2]),
           dez = dd_diff(d[2], e[2]);
  // (dlift abc - clift dab) + (blift cda - alift bcd), abc = (aez bc - bez ac) + cez ab, ...: depth 8.
  const DD ab = dd_sub(dd_mul(aex, bey), dd_mul(bex, aey));
  const DD bc = dd_sub(dd_mul(bex, cey), dd_mul(cex, bey));
  const DD cd = dd_sub(dd_mul(cex, dey), dd_mul(dex, cey));
  const DD da = dd_sub(dd_mul(dex, aey), dd_mul(aex, dey));
  const DD ac = dd_sub(dd_mul(aex, cey), dd_mul(cex, aey));
  const DD bd = dd_sub(dd_mul(bex, dey), dd_mul(dex, bey));
  const DD abc = dd_add(dd_sub(dd_mul(aez, bc), dd_mul(bez, ac)), dd_mul(cez, ab));
  const DD bcd = dd_add(dd_sub(dd_mul(bez, cd), dd_mul(cez, bd)), dd_mul(dez, bc));
  const DD cda = dd_add(dd_add(dd_mul(cez, da), dd_mul(dez, ac)), dd_mul(aez, cd));
  const DD dab = dd_add(dd_add(dd_mul(dez, ab), dd_mul(aez, bd)), dd_mul(bez, da));
  const DD alift = dd_add(dd_add(dd_mul(aex, aex), dd_mul(aey, aey)), dd_mul(aez, aez));
  const DD blift = dd_add(dd_add(dd_mul(bex, bex), dd_mul(bey, bey)), dd_mul(bez, bez));
  const DD clift = dd_add(dd_add(dd_mul(cex, cex), dd_mul(cey, cey)), dd_mul(cez, cez));
  const DD dlift = dd_add(dd_add(dd_mul(dex, dex), dd_mul(dey, dey)), dd_mul(dez, dez));
  const DD det = dd_add(dd_sub(dd_mul(dlift, abc), dd_mul(clift, dab)),
                        dd_sub(dd_mul(blift, cda), dd_mul(alift, bcd)));

  const double az = std::fabs(aez.hi), bz = std::fabs(bez.hi), cz = std::fabs(cez.hi), dz = std::fabs(dez.hi);
  const double p_ab = std::fabs(aex.hi * bey.hi) + std::fabs(bex.hi * aey.hi);
  const double p_bc = std::fabs(bex.hi * cey.hi) + std::fabs(cex.hi * bey.hi);
  const double p_cd = std::fabs(cex.hi * dey.hi) + std::fabs(dex.hi * cey.hi);
  const double p_da = std::fabs(dex.hi * aey.hi) + std::fabs(aex.hi * dey.hi);
  const double p_ac = std::fabs(aex.hi * cey.hi) + std::fabs(cex.hi * aey.hi);
  const double p_bd = std::fabs(bex.hi * dey.hi) + std::fabs(dex.hi * bey.hi);
  const double permanent = ((p_cd * bz + p_bd * cz) + p_bc * dz) * alift.hi +
                           ((p_da * cz + p_ac * dz) + p_cd * az) * blift.hi +
                           ((p_ab * dz + p_bd * az) + p_da * bz) * clift.hi +
                           ((p_bc * az + p_ac * bz) + p_ab * cz) * dlift.hi;
  const int s = dd_decide(det, insphere_dd * permanent, pow2(5 * lsb));
  if (s != undecided) return s;
  return insphere_gmp(a, b, c, d, e);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Entry points from the inline filters.

// Everything after the zero certificate, kept out of orient2d_slow so that the certificate's path
// does not pay for this function's frame.
[[gnu::noinline]] static int orient2d_stages(const double* a, const double* b, const double* c) noexcept {
  const double* const in[3] = {a, b, c};
#if GQ_HAVE_INT128
  {
    std::int64_t q[2][2];
    if (integer_differences<3, 2, 62>(in, q)) return orient2d_integer(q);
  }
#endif
  double p[6];
  int lsb = 0;
  switch (gate<3, 2>(in, window_for_degree(2), p, &lsb)) {
    case Range::nonfinite:
    case Range::zero: return 0;
    case Range::too_wide: return orient2d_gmp(a, b, c);
    case Range::in_window: break;
  }
  return orient2d_in_window(p, p + 2, p + 4, lsb);
}

int orient2d_slow(const double* a, const double* b, const double* c, double det,
                 double bound) noexcept {
  const double* const in[3] = {a, b, c};
  if (certified_zero<3, 2>(in, 2, det, bound)) return 0;
  return orient2d_stages(a, b, c);
}

int orient2d_exact(const double* a, const double* b, const double* c) noexcept {
  const FilterValue v = orient2d_value(a, b, c);
  return v.decided() ? v.sign() : orient2d_slow(a, b, c, v.det, v.bound);
}

// Everything after the zero certificate, kept out of orient3d_slow so that the certificate's path
// does not pay for this function's frame.
[[gnu::noinline]] static int orient3d_stages(const double* a, const double* b, const double* c, const double* d) noexcept {
  const double* const in[4] = {a, b, c, d};
#if GQ_HAVE_INT128
  {
    std::int64_t q[3][3];
    if (integer_differences<4, 3, 41>(in, q)) return orient3d_integer(q);
  }
#endif
  double p[12];
  int lsb = 0;
  switch (gate<4, 3>(in, window_for_degree(3), p, &lsb)) {
    case Range::nonfinite:
    case Range::zero: return 0;
    case Range::too_wide: return orient3d_gmp(a, b, c, d);
    case Range::in_window: break;
  }
  return orient3d_in_window(p, p + 3, p + 6, p + 9, lsb);
}

int orient3d_slow(const double* a, const double* b, const double* c, const double* d, double det,
                 double bound) noexcept {
  const double* const in[4] = {a, b, c, d};
  if (certified_zero<4, 3>(in, 3, det, bound)) return 0;
  return orient3d_stages(a, b, c, d);
}

int orient3d_exact(const double* a, const double* b, const double* c, const double* d) noexcept {
  const FilterValue v = orient3d_value(a, b, c, d);
  return v.decided() ? v.sign() : orient3d_slow(a, b, c, d, v.det, v.bound);
}

// Everything after the zero certificate, kept out of incircle_slow so that the certificate's path
// does not pay for this function's frame.
[[gnu::noinline]] static int incircle_stages(const double* a, const double* b, const double* c, const double* d) noexcept {
  const double* const in[4] = {a, b, c, d};
#if GQ_HAVE_INT128
  {
    std::int64_t q[3][2];
    if (integer_differences<4, 2, 30>(in, q)) return incircle_integer(q);
  }
#endif
  double p[8];
  int lsb = 0;
  switch (gate<4, 2>(in, window_for_degree(4), p, &lsb)) {
    case Range::nonfinite:
    case Range::zero: return 0;
    case Range::too_wide: return incircle_gmp(a, b, c, d);
    case Range::in_window: break;
  }
  return incircle_in_window(p, p + 2, p + 4, p + 6, lsb);
}

int incircle_slow(const double* a, const double* b, const double* c, const double* d, double det,
                 double bound) noexcept {
  const double* const in[4] = {a, b, c, d};
  if (certified_zero<4, 2>(in, 4, det, bound)) return 0;
  return incircle_stages(a, b, c, d);
}

int incircle_exact(const double* a, const double* b, const double* c, const double* d) noexcept {
  const FilterValue v = incircle_value(a, b, c, d);
  return v.decided() ? v.sign() : incircle_slow(a, b, c, d, v.det, v.bound);
}

// Everything after the zero certificate, kept out of insphere_slow so that the certificate's path
// does not pay for this function's frame.
[[gnu::noinline]] static int insphere_stages(const double* a, const double* b, const double* c, const double* d, const double* e) noexcept {
  const double* const in[5] = {a, b, c, d, e};
#if GQ_HAVE_INT128
  {
    std::int64_t q[4][3];
    if (integer_differences<5, 3, 24>(in, q)) return insphere_integer(q);
  }
#endif
  double p[15];
  int lsb = 0;
  switch (gate<5, 3>(in, window_for_degree(5), p, &lsb)) {
    case Range::nonfinite:
    case Range::zero: return 0;
    case Range::too_wide: return insphere_gmp(a, b, c, d, e);
    case Range::in_window: break;
  }
  return insphere_in_window(p, p + 3, p + 6, p + 9, p + 12, lsb);
}

int insphere_slow(const double* a, const double* b, const double* c, const double* d, const double* e, double det,
                 double bound) noexcept {
  const double* const in[5] = {a, b, c, d, e};
  if (certified_zero<5, 3>(in, 5, det, bound)) return 0;
  return insphere_stages(a, b, c, d, e);
}

int insphere_exact(const double* a, const double* b, const double* c, const double* d,
                   const double* e) noexcept {
  const FilterValue v = insphere_value(a, b, c, d, e);
  return v.decided() ? v.sign() : insphere_slow(a, b, c, d, e, v.det, v.bound);
}

}  // namespace gq::detail
