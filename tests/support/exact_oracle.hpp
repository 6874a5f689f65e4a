// The exact oracle the tests and fuzz targets compare the predicates with: the same determinants,
// evaluated in GMP rationals (mpq_class) straight from their textbook definitions. Converting a finite
// double to mpq_class is exact, so these signs are the truth. Deliberately simple and slow: no
// filters, no expansions, nothing shared with the code under test.
#pragma once

#include <gmpxx.h>

namespace gq::testing {

namespace detail {
inline mpq_class det3(const mpq_class m[3][3]) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}
}  // namespace detail

/// Exact sign of det[a-c; b-c] (2x2). Pre: all coordinates finite.
inline int oracle_orient2d(const double* a, const double* b, const double* c) {
  const mpq_class acx = mpq_class(a[0]) - c[0], acy = mpq_class(a[1]) - c[1];
  const mpq_class bcx = mpq_class(b[0]) - c[0], bcy = mpq_class(b[1]) - c[1];
  return sgn(acx * bcy - acy * bcx);
}

/// Exact sign of det[a-d; b-d; c-d] (3x3). Pre: all coordinates finite.
inline int oracle_orient3d(const double* a, const double* b, const double* c, const double* d) {
  mpq_class m[3][3];
  const double* p[3] = {a, b, c};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m[i][j] = mpq_class(p[i][j]) - d[j];
  return sgn(detail::det3(m));
}

/// Exact sign of det[(p-d), |p-d|^2] for p = a, b, c (3x3). Pre: all coordinates finite.
inline int oracle_incircle(const double* a, const double* b, const double* c, const double* d) {
  mpq_class m[3][3];
  const double* p[3] = {a, b, c};
  for (int i = 0; i < 3; ++i) {
    m[i][0] = mpq_class(p[i][0]) - d[0];
    m[i][1] = mpq_class(p[i][1]) - d[1];
    m[i][2] = m[i][0] * m[i][0] + m[i][1] * m[i][1];
  }
  return sgn(detail::det3(m));
}

/// Exact sign of det[(p-e), |p-e|^2] for p = a, b, c, d (4x4). Pre: all coordinates finite.
inline int oracle_insphere(const double* a, const double* b, const double* c, const double* d, const double* e) {
  mpq_class m[4][4];
  const double* p[4] = {a, b, c, d};
  for (int i = 0; i < 4; ++i) {
    m[i][3] = 0;
    for (int j = 0; j < 3; ++j) {
      m[i][j] = mpq_class(p[i][j]) - e[j];
      m[i][3] += m[i][j] * m[i][j];
    }
  }
  mpq_class det = 0;
  for (int col = 0; col < 4; ++col) {
    mpq_class minor[3][3];
    for (int r = 1; r < 4; ++r)
      for (int c2 = 0, k = 0; c2 < 4; ++c2)
        if (c2 != col) minor[r - 1][k++] = m[r][c2];
    const mpq_class term = m[0][col] * detail::det3(minor);
    if (col % 2 == 0) {
      det += term;
    } else {
      det -= term;
    }
  }
  return sgn(det);
}

}  // namespace gq::testing
