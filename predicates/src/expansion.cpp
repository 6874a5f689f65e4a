// Expansion arithmetic; see expansion.hpp.
#include "expansion.hpp"

namespace gq::detail {

int expansion_sum(int elen, const double* e, int flen, const double* f, double* h) noexcept {
  // Merge e and f into h by increasing magnitude, then sweep once with two_sum, keeping the nonzero
  // roundoff terms. The sweep writes h[k] only after reading h[i] with i > k, so it runs in place.
  int i = 0, j = 0, n = 0;
  while (i < elen && j < flen) {
    if (std::fabs(e[i]) <= std::fabs(f[j])) {
      h[n++] = e[i++];
    } else {
      h[n++] = f[j++];
    }
  }
  while (i < elen) h[n++] = e[i++];
  while (j < flen) h[n++] = f[j++];
  if (n == 0) return 0;
  double q = h[0];
  int k = 0;
  for (int m = 1; m < n; ++m) {
    double sum, err;
    if (m == 1) {
      fast_two_sum(h[1], q, sum, err);  // |h[1]| >= |h[0]|
    } else {
      two_sum(q, h[m], sum, err);
    }
    q = sum;
    if (err != 0.0) h[k++] = err;
  }
  if (q != 0.0) h[k++] = q;
  return k;
}

int scale_expansion(int elen, const double* e, double b, double* h) noexcept {
  if (elen == 0 || b == 0.0) return 0;
  double q, err;
  two_product(e[0], b, q, err);
  int k = 0;
  if (err != 0.0) h[k++] = err;
  for (int i = 1; i < elen; ++i) {
    double p1, p0, sum;
    two_product(e[i], b, p1, p0);
    two_sum(q, p0, sum, err);
    if (err != 0.0) h[k++] = err;
    fast_two_sum(p1, sum, q, err);
    if (err != 0.0) h[k++] = err;
  }
  if (q != 0.0) h[k++] = q;
  return k;
}

int scale_expansion_twice(int elen, const double* e, double b, double* scratch, double* h) noexcept {
  const int n = scale_expansion(elen, e, b, scratch);
  return scale_expansion(n, scratch, b, h);
}

}  // namespace gq::detail
