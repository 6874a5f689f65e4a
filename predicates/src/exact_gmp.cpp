// The last stage: exact evaluation with GMP integers, for inputs whose exponents spread too widely
// for expansion arithmetic within the double range (and for insphere's rare stage D).
//
// Every finite double is m * 2^s with an integer m of at most 53 bits. Shifting all coordinates of a
// call by the same -min(s) makes them integers; the determinant is then multiplied by a positive power
// of two, so its sign is unchanged. The integers have at most about 2100 bits; the determinant is
// computed from their differences by cofactor expansion. This stage allocates (GMP does); it is only
// reached for extreme inputs.
#include <gmp.h>

#include <bit>
#include <cstdint>
#include <limits>

namespace gq::detail {

namespace {

// A minimal owner for an mpz_t.
class Integer {
 public:
  Integer() { mpz_init(v_); }
  ~Integer() { mpz_clear(v_); }
  Integer(const Integer&) = delete;
  Integer& operator=(const Integer&) = delete;
  mpz_ptr get() { return v_; }
  mpz_srcptr get() const { return v_; }

 private:
  mpz_t v_;
};

// x = mant * 2^scale, mant a signed integer of at most 53 bits; zero gives mant 0.
struct Decomposed {
  std::int64_t mant;
  int scale;
};

Decomposed decompose(double x) {
  const auto bits = std::bit_cast<std::uint64_t>(x);
  const auto biased = static_cast<int>((bits >> 52) & 0x7ff);
  std::uint64_t m = bits & ((std::uint64_t{1} << 52) - 1);
  int scale = -1074;
  if (biased != 0) {
    m |= std::uint64_t{1} << 52;
    scale = biased - 1075;
  }
  auto mant = static_cast<std::int64_t>(m);
  if (bits >> 63) mant = -mant;
  return {mant, scale};
}

// Sign of the determinant of the n x n matrix m (row-major, entries owned by the caller), by cofactor
// expansion along the first row. n <= 4.
void determinant(int n, const Integer* const* m, Integer& out) {
  if (n == 1) {
    mpz_set(out.get(), m[0]->get());
    return;
  }
  if (n == 2) {
    Integer t;
    mpz_mul(out.get(), m[0]->get(), m[3]->get());
    mpz_mul(t.get(), m[1]->get(), m[2]->get());
    mpz_sub(out.get(), out.get(), t.get());
    return;
  }
  mpz_set_ui(out.get(), 0);
  const Integer* sub[9];
  Integer cof, term;
  for (int col = 0; col < n; ++col) {
    int k = 0;
    for (int r = 1; r < n; ++r)
      for (int c = 0; c < n; ++c)
        if (c != col) sub[k++] = m[r * n + c];
    determinant(n - 1, sub, cof);
    mpz_mul(term.get(), m[col]->get(), cof.get());
    if (col % 2 == 0) {
      mpz_add(out.get(), out.get(), term.get());
    } else {
      mpz_sub(out.get(), out.get(), term.get());
    }
  }
}

// Sign of det of the (npts-1) x dim matrix of differences p_i - p_last, with an extra column of
// squared lengths when lifted. dim + lifted == npts - 1.
int difference_determinant_sign(const double* const* pts, int npts, int dim, bool lifted) {
  int min_scale = std::numeric_limits<int>::max();
  for (int i = 0; i < npts; ++i)
    for (int j = 0; j < dim; ++j) {
      const Decomposed d = decompose(pts[i][j]);
      if (d.mant != 0 && d.scale < min_scale) min_scale = d.scale;
    }
  if (min_scale == std::numeric_limits<int>::max()) return 0;

  Integer coord[5][3];
  for (int i = 0; i < npts; ++i)
    for (int j = 0; j < dim; ++j) {
      const Decomposed d = decompose(pts[i][j]);
      mpz_set_si(coord[i][j].get(), static_cast<long>(d.mant));
      if (d.mant != 0) mpz_mul_2exp(coord[i][j].get(), coord[i][j].get(), static_cast<mp_bitcnt_t>(d.scale - min_scale));
    }
  const int n = npts - 1;
  Integer entry[4][4];
  const Integer* m[16];
  Integer sq;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < dim; ++j) {
      mpz_sub(entry[i][j].get(), coord[i][j].get(), coord[n][j].get());
      m[i * n + j] = &entry[i][j];
    }
    if (lifted) {
      mpz_set_ui(entry[i][dim].get(), 0);
      for (int j = 0; j < dim; ++j) {
        mpz_mul(sq.get(), entry[i][j].get(), entry[i][j].get());
        mpz_add(entry[i][dim].get(), entry[i][dim].get(), sq.get());
      }
      m[i * n + dim] = &entry[i][dim];
    }
  }
  Integer det;
  determinant(n, m, det);
  return mpz_sgn(det.get());
}

}  // namespace

int orient2d_gmp(const double* a, const double* b, const double* c) noexcept {
  const double* const p[3] = {a, b, c};
  return difference_determinant_sign(p, 3, 2, false);
}

int orient3d_gmp(const double* a, const double* b, const double* c, const double* d) noexcept {
  const double* const p[4] = {a, b, c, d};
  return difference_determinant_sign(p, 4, 3, false);
}

int incircle_gmp(const double* a, const double* b, const double* c, const double* d) noexcept {
  const double* const p[4] = {a, b, c, d};
  return difference_determinant_sign(p, 4, 2, true);
}

int insphere_gmp(const double* a, const double* b, const double* c, const double* d,
                 const double* e) noexcept {
  const double* const p[5] = {a, b, c, d, e};
  return difference_determinant_sign(p, 5, 3, true);
}

}  // namespace gq::detail
