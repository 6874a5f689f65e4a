// The floor: each predicate's determinant in plain double arithmetic, the same formula as the
// inline filter of <gq/predicates.hpp> but without the error bound, the barriers or the exact
// fallback. Compiled without auto-vectorisation (see CMakeLists.txt): a mesher calls one predicate
// at a time, so the per-call scalar cost is the meaningful floor.
#include "kernels.hpp"

namespace gqbench {

namespace {

inline int sign(double x) { return (x > 0.0) - (x < 0.0); }

inline int orient2d(const double* a, const double* b, const double* c) {
  const double acx = a[0] - c[0], bcx = b[0] - c[0];
  const double acy = a[1] - c[1], bcy = b[1] - c[1];
  return sign(acx * bcy - acy * bcx);
}

inline int orient3d(const double* a, const double* b, const double* c, const double* d) {
  const double adx = a[0] - d[0], bdx = b[0] - d[0], cdx = c[0] - d[0];
  const double ady = a[1] - d[1], bdy = b[1] - d[1], cdy = c[1] - d[1];
  const double adz = a[2] - d[2], bdz = b[2] - d[2], cdz = c[2] - d[2];
  return sign(adz * (bdx * cdy - cdx * bdy) + bdz * (cdx * ady - adx * cdy) + cdz * (adx * bdy - bdx * ady));
}

inline int incircle(const double* a, const double* b, const double* c, const double* d) {
  const double adx = a[0] - d[0], bdx = b[0] - d[0], cdx = c[0] - d[0];
  const double ady = a[1] - d[1], bdy = b[1] - d[1], cdy = c[1] - d[1];
  const double alift = adx * adx + ady * ady, blift = bdx * bdx + bdy * bdy, clift = cdx * cdx + cdy * cdy;
  return sign(alift * (bdx * cdy - cdx * bdy) + blift * (cdx * ady - adx * cdy) +
              clift * (adx * bdy - bdx * ady));
}

inline int insphere(const double* a, const double* b, const double* c, const double* d, const double* e) {
  const double aex = a[0] - e[0], bex = b[0] - e[0], cex = c[0] - e[0], dex = d[0] - e[0];
  const double aey = a[1] - e[1], bey = b[1] - e[1], cey = c[1] - e[1], dey = d[1] - e[1];
  const double aez = a[2] - e[2], bez = b[2] - e[2], cez = c[2] - e[2], dez = d[2] - e[2];
  const double ab = aex * bey - bex * aey, bc = bex * cey - cex * bey, cd = cex * dey - dex * cey;
  const double da = dex * aey - aex * dey, ac = aex * cey - cex * aey, bd = bex * dey - dex * bey;
  const double abc = (aez * bc - bez * ac) + cez * ab;
  const double bcd = (bez * cd - cez * bd) + dez * bc;
  const double cda = (cez * da + dez * ac) + aez * cd;
  const double dab = (dez * ab + aez * bd) + bez * da;
  const double alift = aex * aex + aey * aey + aez * aez, blift = bex * bex + bey * bey + bez * bez;
  const double clift = cex * cex + cey * cey + cez * cez, dlift = dex * dex + dey * dey + dez * dez;
  return sign((dlift * abc - clift * dab) + (blift * cda - alift * bcd));
}


}  // namespace

std::int64_t run_plain(Pred p, const double* d, std::size_t n) {
  switch (p) {
    case Pred::orient2d: return run_loop(p, d, n, [](const double* c) { return orient2d(c, c + 2, c + 4); });
    case Pred::incircle:
      return run_loop(p, d, n, [](const double* c) { return incircle(c, c + 2, c + 4, c + 6); });
    case Pred::orient3d:
      return run_loop(p, d, n, [](const double* c) { return orient3d(c, c + 3, c + 6, c + 9); });
    case Pred::insphere:
      return run_loop(p, d, n, [](const double* c) { return insphere(c, c + 3, c + 6, c + 9, c + 12); });
  }
  return 0;
}

void signs_plain(Pred p, const double* d, std::size_t n, std::int8_t* out) {
  switch (p) {
    case Pred::orient2d:
      return run_signs(p, d, n, out, [](const double* c) { return orient2d(c, c + 2, c + 4); });
    case Pred::incircle:
      return run_signs(p, d, n, out, [](const double* c) { return incircle(c, c + 2, c + 4, c + 6); });
    case Pred::orient3d:
      return run_signs(p, d, n, out, [](const double* c) { return orient3d(c, c + 3, c + 6, c + 9); });
    case Pred::insphere:
      return run_signs(p, d, n, out, [](const double* c) { return insphere(c, c + 3, c + 6, c + 9, c + 12); });
  }
}

}  // namespace gqbench
