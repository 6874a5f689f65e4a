// The adaptive stages behind the inline filters of <gq/predicates.hpp>.
//
// Each predicate runs, on a copy of its input rescaled into the exponent window of range.hpp:
//   stage B  the exact determinant of the rounded coordinate differences (expansion arithmetic),
//            accepted when it exceeds Shewchuk's bound B on what the rounding of the differences can
//            change;
//   stage C  B plus a floating-point first-order correction for those roundings ("tails"), accepted
//            against bound C;
//   stage D  the exact determinant, as an expansion.
// Inputs that no power of two brings into the window go to the GMP stage (exact_gmp.cpp), as does
// insphere's stage D.
//
// The constants are Shewchuk's (Robust Adaptive Floating-Point Geometric Predicates, 1997, section
// 4), with eps = 2^-53. They hold for the operation order written here, which is his.
#include <gq/predicates.hpp>

#include "expansion.hpp"
#include "range.hpp"

namespace gq::detail {

int orient2d_gmp(const double* a, const double* b, const double* c) noexcept;
int orient3d_gmp(const double* a, const double* b, const double* c, const double* d) noexcept;
int incircle_gmp(const double* a, const double* b, const double* c, const double* d) noexcept;
int insphere_gmp(const double* a, const double* b, const double* c, const double* d,
                 const double* e) noexcept;

namespace {

constexpr double eps = 0x1p-53;
constexpr double result_err = (3.0 + 8.0 * eps) * eps;
constexpr double orient2d_b = (2.0 + 12.0 * eps) * eps;
constexpr double orient2d_c = (9.0 + 64.0 * eps) * eps * eps;
constexpr double orient3d_b = (3.0 + 28.0 * eps) * eps;
constexpr double orient3d_c = (26.0 + 288.0 * eps) * eps * eps;
constexpr double incircle_b = (4.0 + 48.0 * eps) * eps;
constexpr double incircle_c = (44.0 + 576.0 * eps) * eps * eps;
constexpr double insphere_b = (5.0 + 72.0 * eps) * eps;
constexpr double insphere_c = (71.0 + 1408.0 * eps) * eps * eps;

inline int sign(double x) noexcept { return (x > 0.0) - (x < 0.0); }

// True when |det| is certainly larger than the error bound, i.e. det's sign is the answer.
inline bool decided(double det, double bound) noexcept { return det >= bound || -det >= bound; }

// ---------------------------------------------------------------------------------------------
// orient2d

int orient2d_adapt(const double* a, const double* b, const double* c) noexcept {
  const double acx = a[0] - c[0], bcx = b[0] - c[0];
  const double acy = a[1] - c[1], bcy = b[1] - c[1];

  // Stage B.
  double bexp[4];
  const int blen = two_two_product_diff(acx, bcy, acy, bcx, bexp);
  double det = estimate(blen, bexp);
  const double detsum = std::fabs(acx * bcy) + std::fabs(acy * bcx);
  if (decided(det, orient2d_b * detsum)) return sign(det);

  const double acxt = two_diff_tail(a[0], c[0], acx), bcxt = two_diff_tail(b[0], c[0], bcx);
  const double acyt = two_diff_tail(a[1], c[1], acy), bcyt = two_diff_tail(b[1], c[1], bcy);
  if (acxt == 0.0 && acyt == 0.0 && bcxt == 0.0 && bcyt == 0.0) return sign(det);

  // Stage C.
  const double bound = orient2d_c * detsum + result_err * std::fabs(det);
  det += (acx * bcyt + bcy * acxt) - (acy * bcxt + bcx * acyt);
  if (decided(det, bound)) return sign(det);

  // Stage D: (acx+acxt)(bcy+bcyt) - (acy+acyt)(bcx+bcxt) = B + u + v + w.
  double u[4], v[4], w[4], s1[8], s2[12], d[16];
  const int ulen = two_two_product_diff(acxt, bcy, acyt, bcx, u);
  const int vlen = two_two_product_diff(acx, bcyt, acy, bcxt, v);
  const int wlen = two_two_product_diff(acxt, bcyt, acyt, bcxt, w);
  const int n1 = expansion_sum(blen, bexp, ulen, u, s1);
  const int n2 = expansion_sum(n1, s1, vlen, v, s2);
  const int n3 = expansion_sum(n2, s2, wlen, w, d);
  return sign_of(n3, d);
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

int orient3d_adapt(const double* a, const double* b, const double* c, const double* d) noexcept {
  const double adx = a[0] - d[0], bdx = b[0] - d[0], cdx = c[0] - d[0];
  const double ady = a[1] - d[1], bdy = b[1] - d[1], cdy = c[1] - d[1];
  const double adz = a[2] - d[2], bdz = b[2] - d[2], cdz = c[2] - d[2];

  // Stage B: adz*(bdx cdy - cdx bdy) + bdz*(cdx ady - adx cdy) + cdz*(adx bdy - bdx ady).
  double bc[4], ca[4], ab[4];
  const int nbc = two_two_product_diff(bdx, cdy, cdx, bdy, bc);
  const int nca = two_two_product_diff(cdx, ady, adx, cdy, ca);
  const int nab = two_two_product_diff(adx, bdy, bdx, ady, ab);
  double ta[8], tb[8], tc[8], t[16], fin[24];
  const int na = scale_expansion(nbc, bc, adz, ta);
  const int nb = scale_expansion(nca, ca, bdz, tb);
  const int nc = scale_expansion(nab, ab, cdz, tc);
  const int n = sum3(na, ta, nb, tb, nc, tc, t, fin);
  double det = estimate(n, fin);
  const double permanent = (std::fabs(bdx * cdy) + std::fabs(cdx * bdy)) * std::fabs(adz) +
                           (std::fabs(cdx * ady) + std::fabs(adx * cdy)) * std::fabs(bdz) +
                           (std::fabs(adx * bdy) + std::fabs(bdx * ady)) * std::fabs(cdz);
  if (decided(det, orient3d_b * permanent)) return sign(det);

  const double adxt = two_diff_tail(a[0], d[0], adx), bdxt = two_diff_tail(b[0], d[0], bdx),
               cdxt = two_diff_tail(c[0], d[0], cdx);
  const double adyt = two_diff_tail(a[1], d[1], ady), bdyt = two_diff_tail(b[1], d[1], bdy),
               cdyt = two_diff_tail(c[1], d[1], cdy);
  const double adzt = two_diff_tail(a[2], d[2], adz), bdzt = two_diff_tail(b[2], d[2], bdz),
               cdzt = two_diff_tail(c[2], d[2], cdz);
  if (adxt == 0.0 && bdxt == 0.0 && cdxt == 0.0 && adyt == 0.0 && bdyt == 0.0 && cdyt == 0.0 &&
      adzt == 0.0 && bdzt == 0.0 && cdzt == 0.0)
    return sign(det);

  // Stage C: the first-order change of det under the tails.
  const double bound = orient3d_c * permanent + result_err * std::fabs(det);
  det += (adz * ((bdx * cdyt + cdy * bdxt) - (bdy * cdxt + cdx * bdyt)) + adzt * (bdx * cdy - bdy * cdx)) +
         (bdz * ((cdx * adyt + ady * cdxt) - (cdy * adxt + adx * cdyt)) + bdzt * (cdx * ady - cdy * adx)) +
         (cdz * ((adx * bdyt + bdy * adxt) - (ady * bdxt + bdx * adyt)) + cdzt * (adx * bdy - ady * bdx));
  if (decided(det, bound)) return sign(det);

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

int incircle_adapt(const double* a, const double* b, const double* c, const double* d) noexcept {
  const double adx = a[0] - d[0], bdx = b[0] - d[0], cdx = c[0] - d[0];
  const double ady = a[1] - d[1], bdy = b[1] - d[1], cdy = c[1] - d[1];

  // Stage B: alift*(bdx cdy - cdx bdy) + blift*(cdx ady - adx cdy) + clift*(adx bdy - bdx ady), with
  // lift(p) = pdx^2 + pdy^2, all exact in the rounded differences.
  double bc[4], ca[4], ab[4];
  const int nbc = two_two_product_diff(bdx, cdy, cdx, bdy, bc);
  const int nca = two_two_product_diff(cdx, ady, adx, cdy, ca);
  const int nab = two_two_product_diff(adx, bdy, bdx, ady, ab);
  const double pa[2] = {adx, ady}, pb[2] = {bdx, bdy}, pc[2] = {cdx, cdy};
  double ta[32], tb[32], tc[32], t[64], fin[96];
  const int na = lift2_times(pa, nbc, bc, ta);
  const int nb = lift2_times(pb, nca, ca, tb);
  const int nc = lift2_times(pc, nab, ab, tc);
  const int n = sum3(na, ta, nb, tb, nc, tc, t, fin);
  double det = estimate(n, fin);
  const double alift = adx * adx + ady * ady, blift = bdx * bdx + bdy * bdy, clift = cdx * cdx + cdy * cdy;
  const double permanent = (std::fabs(bdx * cdy) + std::fabs(cdx * bdy)) * alift +
                           (std::fabs(cdx * ady) + std::fabs(adx * cdy)) * blift +
                           (std::fabs(adx * bdy) + std::fabs(bdx * ady)) * clift;
  if (decided(det, incircle_b * permanent)) return sign(det);

  const double adxt = two_diff_tail(a[0], d[0], adx), bdxt = two_diff_tail(b[0], d[0], bdx),
               cdxt = two_diff_tail(c[0], d[0], cdx);
  const double adyt = two_diff_tail(a[1], d[1], ady), bdyt = two_diff_tail(b[1], d[1], bdy),
               cdyt = two_diff_tail(c[1], d[1], cdy);
  if (adxt == 0.0 && bdxt == 0.0 && cdxt == 0.0 && adyt == 0.0 && bdyt == 0.0 && cdyt == 0.0)
    return sign(det);

  // Stage C: d(lift) * minor + lift * d(minor), summed over a, b, c.
  const double bound = incircle_c * permanent + result_err * std::fabs(det);
  det += ((adx * adx + ady * ady) * ((bdx * cdyt + cdy * bdxt) - (bdy * cdxt + cdx * bdyt)) +
          2.0 * (adx * adxt + ady * adyt) * (bdx * cdy - bdy * cdx)) +
         ((bdx * bdx + bdy * bdy) * ((cdx * adyt + ady * cdxt) - (cdy * adxt + adx * cdyt)) +
          2.0 * (bdx * bdxt + bdy * bdyt) * (cdx * ady - cdy * adx)) +
         ((cdx * cdx + cdy * cdy) * ((adx * bdyt + bdy * adxt) - (ady * bdxt + bdx * adyt)) +
          2.0 * (cdx * cdxt + cdy * cdyt) * (adx * bdy - ady * bdx));
  if (decided(det, bound)) return sign(det);

  return incircle_stage_d(a, b, c, d);
}

// ---------------------------------------------------------------------------------------------
// insphere

// (px^2 + py^2 + pz^2) * x. h holds 12 * xlen; x is compressed first to keep the products short.
inline int lift3_times(const double* p, int xlen, double* x, double* h) noexcept {
  xlen = compress(xlen, x);
  double scratch[48], hx[96], hy[96], hz[96], hxy[192];
  const int nx = scale_expansion_twice(xlen, x, p[0], scratch, hx);
  const int ny = scale_expansion_twice(xlen, x, p[1], scratch, hy);
  const int nz = scale_expansion_twice(xlen, x, p[2], scratch, hz);
  const int nxy = expansion_sum(nx, hx, ny, hy, hxy);
  return expansion_sum(nxy, hxy, nz, hz, h);
}

// sum of three scaled 2x2 minors: x*p + y*q + z*r (each minor up to 4 components). h holds 24.
inline int three_scaled(int np, const double* p, double x, int nq, const double* q, double y, int nr,
                        const double* r, double z, double* h) noexcept {
  double tp[8], tq[8], tr[8], t[16];
  const int a = scale_expansion(np, p, x, tp);
  const int b = scale_expansion(nq, q, y, tq);
  const int c = scale_expansion(nr, r, z, tr);
  return sum3(a, tp, b, tq, c, tr, t, h);
}

int insphere_adapt(const double* a, const double* b, const double* c, const double* d,
                   const double* e) noexcept {
  const double aex = a[0] - e[0], bex = b[0] - e[0], cex = c[0] - e[0], dex = d[0] - e[0];
  const double aey = a[1] - e[1], bey = b[1] - e[1], cey = c[1] - e[1], dey = d[1] - e[1];
  const double aez = a[2] - e[2], bez = b[2] - e[2], cez = c[2] - e[2], dez = d[2] - e[2];

  // Stage B: (dlift abc - clift dab) + (blift cda - alift bcd) in the rounded differences, with
  // abc = aez bc - bez ac + cez ab and so on, bc = bex cey - cex bey and so on.
  double ab[4], bc[4], cd[4], da[4], ac[4], bd[4];
  const int nab = two_two_product_diff(aex, bey, bex, aey, ab);
  const int nbc = two_two_product_diff(bex, cey, cex, bey, bc);
  const int ncd = two_two_product_diff(cex, dey, dex, cey, cd);
  const int nda = two_two_product_diff(dex, aey, aex, dey, da);
  const int nac = two_two_product_diff(aex, cey, cex, aey, ac);
  const int nbd = two_two_product_diff(bex, dey, dex, bey, bd);
  double abc[24], bcd[24], cda[24], dab[24];
  const int nabc = three_scaled(nbc, bc, aez, nac, ac, -bez, nab, ab, cez, abc);
  const int nbcd = three_scaled(ncd, cd, bez, nbd, bd, -cez, nbc, bc, dez, bcd);
  const int ncda = three_scaled(nda, da, cez, nac, ac, dez, ncd, cd, aez, cda);
  const int ndab = three_scaled(nab, ab, dez, nbd, bd, aez, nda, da, bez, dab);
  const double pa[3] = {aex, aey, aez}, pb[3] = {bex, bey, bez}, pc[3] = {cex, cey, cez},
               pd[3] = {dex, dey, dez};
  double td[288], tc[288], tb[288], ta[288];
  const int nd = lift3_times(pd, nabc, abc, td);
  const int nc = lift3_times(pc, ndab, dab, tc);
  const int nb = lift3_times(pb, ncda, cda, tb);
  const int na = lift3_times(pa, nbcd, bcd, ta);
  negate(nc, tc);
  negate(na, ta);
  double s1[576], s2[576], fin[1152];
  const int n1 = expansion_sum(nd, td, nc, tc, s1);
  const int n2 = expansion_sum(nb, tb, na, ta, s2);
  const int n = expansion_sum(n1, s1, n2, s2, fin);
  double det = estimate(n, fin);

  const double az = std::fabs(aez), bz = std::fabs(bez), cz = std::fabs(cez), dz = std::fabs(dez);
  const double p_ab = std::fabs(aex * bey) + std::fabs(bex * aey), p_bc = std::fabs(bex * cey) + std::fabs(cex * bey);
  const double p_cd = std::fabs(cex * dey) + std::fabs(dex * cey), p_da = std::fabs(dex * aey) + std::fabs(aex * dey);
  const double p_ac = std::fabs(aex * cey) + std::fabs(cex * aey), p_bd = std::fabs(bex * dey) + std::fabs(dex * bey);
  const double alift = aex * aex + aey * aey + aez * aez, blift = bex * bex + bey * bey + bez * bez;
  const double clift = cex * cex + cey * cey + cez * cez, dlift = dex * dex + dey * dey + dez * dez;
  const double permanent = ((p_cd * bz + p_bd * cz) + p_bc * dz) * alift +
                           ((p_da * cz + p_ac * dz) + p_cd * az) * blift +
                           ((p_ab * dz + p_bd * az) + p_da * bz) * clift +
                           ((p_bc * az + p_ac * bz) + p_ab * cz) * dlift;
  if (decided(det, insphere_b * permanent)) return sign(det);

  const double aext = two_diff_tail(a[0], e[0], aex), aeyt = two_diff_tail(a[1], e[1], aey),
               aezt = two_diff_tail(a[2], e[2], aez);
  const double bext = two_diff_tail(b[0], e[0], bex), beyt = two_diff_tail(b[1], e[1], bey),
               bezt = two_diff_tail(b[2], e[2], bez);
  const double cext = two_diff_tail(c[0], e[0], cex), ceyt = two_diff_tail(c[1], e[1], cey),
               cezt = two_diff_tail(c[2], e[2], cez);
  const double dext = two_diff_tail(d[0], e[0], dex), deyt = two_diff_tail(d[1], e[1], dey),
               dezt = two_diff_tail(d[2], e[2], dez);
  if (aext == 0.0 && aeyt == 0.0 && aezt == 0.0 && bext == 0.0 && beyt == 0.0 && bezt == 0.0 &&
      cext == 0.0 && ceyt == 0.0 && cezt == 0.0 && dext == 0.0 && deyt == 0.0 && dezt == 0.0)
    return sign(det);

  // Stage C: first-order change of det under the tails. With m(p,q) = pex qey - qex pey and its
  // first-order change dm, and each 3x3 minor T = sum(z * m), dT = sum(z * dm + zt * m):
  //   d det = sum over p of +-(lift(p) dT_p + 2 (p . pt) T_p).
  const double ab3 = estimate(nab, ab), bc3 = estimate(nbc, bc), cd3 = estimate(ncd, cd);
  const double da3 = estimate(nda, da), ac3 = estimate(nac, ac), bd3 = estimate(nbd, bd);
  const double abeps = (aex * beyt + bey * aext) - (aey * bext + bex * aeyt);
  const double bceps = (bex * ceyt + cey * bext) - (bey * cext + cex * beyt);
  const double cdeps = (cex * deyt + dey * cext) - (cey * dext + dex * ceyt);
  const double daeps = (dex * aeyt + aey * dext) - (dey * aext + aex * deyt);
  const double aceps = (aex * ceyt + cey * aext) - (aey * cext + cex * aeyt);
  const double bdeps = (bex * deyt + dey * bext) - (bey * dext + dex * beyt);
  const double bound = insphere_c * permanent + result_err * std::fabs(det);
  det += (((bex * bex + bey * bey + bez * bez) *
               ((cez * daeps + dez * aceps + aez * cdeps) + (cezt * da3 + dezt * ac3 + aezt * cd3)) +
           (dex * dex + dey * dey + dez * dez) *
               ((aez * bceps - bez * aceps + cez * abeps) + (aezt * bc3 - bezt * ac3 + cezt * ab3))) -
          ((aex * aex + aey * aey + aez * aez) *
               ((bez * cdeps - cez * bdeps + dez * bceps) + (bezt * cd3 - cezt * bd3 + dezt * bc3)) +
           (cex * cex + cey * cey + cez * cez) *
               ((dez * abeps + aez * bdeps + bez * daeps) + (dezt * ab3 + aezt * bd3 + bezt * da3)))) +
         2.0 * (((bex * bext + bey * beyt + bez * bezt) * (cez * da3 + dez * ac3 + aez * cd3) +
                 (dex * dext + dey * deyt + dez * dezt) * (aez * bc3 - bez * ac3 + cez * ab3)) -
                ((aex * aext + aey * aeyt + aez * aezt) * (bez * cd3 - cez * bd3 + dez * bc3) +
                 (cex * cext + cey * ceyt + cez * cezt) * (dez * ab3 + aez * bd3 + bez * da3)));
  if (decided(det, bound)) return sign(det);

  return insphere_gmp(a, b, c, d, e);
}

}  // namespace

// ---------------------------------------------------------------------------------------------
// Entry points from the inline filters.

int orient2d_exact(const double* a, const double* b, const double* c) noexcept {
  const double* const in[3] = {a, b, c};
  double p[6];
  switch (gate<3, 2>(in, window_for_degree(2), p)) {
    case Range::nonfinite:
    case Range::zero: return 0;
    case Range::too_wide: return orient2d_gmp(a, b, c);
    case Range::in_window: break;
  }
  return orient2d_adapt(p, p + 2, p + 4);
}

int orient3d_exact(const double* a, const double* b, const double* c, const double* d) noexcept {
  const double* const in[4] = {a, b, c, d};
  double p[12];
  switch (gate<4, 3>(in, window_for_degree(3), p)) {
    case Range::nonfinite:
    case Range::zero: return 0;
    case Range::too_wide: return orient3d_gmp(a, b, c, d);
    case Range::in_window: break;
  }
  return orient3d_adapt(p, p + 3, p + 6, p + 9);
}

int incircle_exact(const double* a, const double* b, const double* c, const double* d) noexcept {
  const double* const in[4] = {a, b, c, d};
  double p[8];
  switch (gate<4, 2>(in, window_for_degree(4), p)) {
    case Range::nonfinite:
    case Range::zero: return 0;
    case Range::too_wide: return incircle_gmp(a, b, c, d);
    case Range::in_window: break;
  }
  return incircle_adapt(p, p + 2, p + 4, p + 6);
}

int insphere_exact(const double* a, const double* b, const double* c, const double* d,
                   const double* e) noexcept {
  const double* const in[5] = {a, b, c, d, e};
  double p[15];
  switch (gate<5, 3>(in, window_for_degree(5), p)) {
    case Range::nonfinite:
    case Range::zero: return 0;
    case Range::too_wide: return insphere_gmp(a, b, c, d, e);
    case Range::in_window: break;
  }
  return insphere_adapt(p, p + 3, p + 6, p + 9, p + 12);
}

}  // namespace gq::detail
