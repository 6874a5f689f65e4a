// Deterministic input generators for the predicate suites. Every suite seeds its own Rng with a fixed
// number, so a run is reproducible on every platform: the engine's output is specified by the
// standard, and the conversions to doubles below are written out rather than left to the library's
// distributions (whose algorithms are not).
#pragma once

#include "harness.hpp"
#include "test_rng.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

namespace gq::test {


// x moved by |ulps| units in the last place, towards +inf for ulps > 0.
inline double nudge(double x, int ulps) {
  const double to = ulps > 0 ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  for (int i = 0; i < std::abs(ulps); ++i) x = std::nextafter(x, to);
  return x;
}

template <class P>
using Points = typename P::Points;
template <class P>
using Point = std::array<double, static_cast<std::size_t>(P::dim)>;

template <class P>
double& coord(Points<P>& x, int point, int axis) {
  return x[static_cast<std::size_t>(point * P::dim + axis)];
}

template <class P>
void set_point(Points<P>& x, int i, const Point<P>& p) {
  for (int j = 0; j < P::dim; ++j) coord<P>(x, i, j) = p[static_cast<std::size_t>(j)];
}

// The points of x in the order perm (perm[i] = the index in x of the i-th point).
template <class P>
Points<P> permuted(const Points<P>& x, const std::array<int, P::count>& perm) {
  Points<P> out;
  for (int i = 0; i < P::count; ++i)
    for (int j = 0; j < P::dim; ++j)
      out[static_cast<std::size_t>(i * P::dim + j)] = x[static_cast<std::size_t>(perm[static_cast<std::size_t>(i)] * P::dim + j)];
  return out;
}

// +1 for an even permutation, -1 for an odd one (by counting inversions).
template <std::size_t N>
int parity(const std::array<int, N>& perm) {
  int inversions = 0;
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = i + 1; j < N; ++j)
      if (perm[i] > perm[j]) ++inversions;
  return inversions % 2 == 0 ? 1 : -1;
}

template <class P>
Points<P> shuffled(const Points<P>& x, Rng& rng) {
  std::array<int, P::count> perm;
  for (int i = 0; i < P::count; ++i) perm[static_cast<std::size_t>(i)] = i;
  for (int i = P::count - 1; i > 0; --i) std::swap(perm[static_cast<std::size_t>(i)], perm[static_cast<std::size_t>(rng.small(0, i))]);
  return permuted<P>(x, perm);
}

// ---------------------------------------------------------------------------------------------
// Uniform random input.

template <class P>
Points<P> uniform_points(Rng& rng) {
  Points<P> x;
  for (double& v : x) v = rng.symmetric();
  return x;
}

// ---------------------------------------------------------------------------------------------
// Near-degenerate input: points on a line (orient2d), circle (incircle), plane (orient3d) or
// sphere (insphere), computed in double arithmetic, so they lie within rounding of the manifold but
// rarely on it; then a few coordinates moved by up to 3 ulps (often by none).

template <class P>
Point<P> random_direction(Rng& rng) {
  for (;;) {
    Point<P> v;
    double norm2 = 0.0;
    for (double& c : v) {
      c = rng.symmetric();
      norm2 += c * c;
    }
    if (norm2 < 0.0625 || norm2 > 1.0) continue;
    const double norm = std::sqrt(norm2);
    for (double& c : v) c /= norm;
    return v;
  }
}

template <class P>
Points<P> on_manifold(Rng& rng) {
  Points<P> x;
  if constexpr (P::count == P::dim + 1) {
    // orient2d, orient3d: the last point is an affine combination of the others.
    for (int i = 0; i < P::dim; ++i)
      for (int j = 0; j < P::dim; ++j) coord<P>(x, i, j) = rng.symmetric();
    double w[P::dim];
    for (int i = 1; i < P::dim; ++i) w[i] = 3.0 * rng.unit() - 1.0;  // in [-1, 2)
    for (int j = 0; j < P::dim; ++j) {
      double v = coord<P>(x, 0, j);
      for (int i = 1; i < P::dim; ++i) v += w[i] * (coord<P>(x, i, j) - coord<P>(x, 0, j));
      coord<P>(x, P::dim, j) = v;
    }
  } else {
    // incircle, insphere: every point is centre + r * (unit vector).
    Point<P> centre;
    for (double& c : centre) c = rng.symmetric();
    const double r = 0.0625 + rng.unit();
    for (int i = 0; i < P::count; ++i) {
      const Point<P> u = random_direction<P>(rng);
      for (int j = 0; j < P::dim; ++j)
        coord<P>(x, i, j) = centre[static_cast<std::size_t>(j)] + r * u[static_cast<std::size_t>(j)];
    }
  }
  return shuffled<P>(x, rng);
}

// Moves 0, 1, 2 or dim randomly chosen coordinates by -3 ... +3 ulps each.
template <class P>
Points<P> nudged(Points<P> x, Rng& rng) {
  const int choices[4] = {0, 1, 2, P::dim};
  const int moves = choices[rng.small(0, 3)];
  for (int m = 0; m < moves; ++m) {
    double& v = coord<P>(x, rng.small(0, P::count - 1), rng.small(0, P::dim - 1));
    v = nudge(v, rng.small(-3, 3));
  }
  return x;
}

template <class P>
Points<P> near_degenerate(Rng& rng) {
  return nudged<P>(on_manifold<P>(rng), rng);
}

// ---------------------------------------------------------------------------------------------
// Scaling and translation.

template <class P>
bool all_finite(const Points<P>& x) {
  return std::all_of(x.begin(), x.end(), [](double v) { return std::isfinite(v); });
}

// Every coordinate multiplied by 2^s, rounded where it must be (ldexp).
template <class P>
Points<P> scaled(Points<P> x, int s) {
  for (double& v : x) v = std::ldexp(v, s);
  return x;
}

// Multiplies x by 2^s if that is exact for every coordinate (no overflow, no lost bits in the
// subnormal range) and returns true; otherwise leaves x alone and returns false.
template <class P>
bool scale_exactly(Points<P>& x, int s) {
  const Points<P> y = scaled<P>(x, s);
  for (std::size_t i = 0; i < x.size(); ++i)
    if (!std::isfinite(y[i]) || std::ldexp(y[i], -s) != x[i]) return false;
  x = y;
  return true;
}

// Per-axis scaling by 2^s[axis]. It multiplies the orientation determinants by a positive power of
// two, so their signs are unchanged when it is exact.
template <class P>
bool scale_axes_exactly(Points<P>& x, const std::array<int, P::dim>& s) {
  Points<P> y = x;
  for (int i = 0; i < P::count; ++i)
    for (int j = 0; j < P::dim; ++j) {
      double& v = coord<P>(y, i, j);
      const double orig = v;
      v = std::ldexp(v, s[static_cast<std::size_t>(j)]);
      if (!std::isfinite(v) || std::ldexp(v, -s[static_cast<std::size_t>(j)]) != orig) return false;
    }
  x = y;
  return true;
}

template <class P>
Points<P> translated(Points<P> x, const Point<P>& t) {
  for (int i = 0; i < P::count; ++i)
    for (int j = 0; j < P::dim; ++j) coord<P>(x, i, j) += t[static_cast<std::size_t>(j)];
  return x;
}

// ---------------------------------------------------------------------------------------------
// Exactly degenerate input on integer lattices: collinear or coplanar lattice points, and lattice
// points on the circles x^2 + y^2 = R^2 (R = 5, 25, 65) and spheres x^2 + y^2 + z^2 = R^2 (R = 3, 5,
// 13), translated by integer offsets (degenerate_lattice: every coordinate an integer below 2^21) or
// also stretched (wide_lattice: below 2^52).

// All integer points with |p|^2 == r2 in Dim dimensions.
template <std::size_t Dim>
std::vector<std::array<int, Dim>> lattice_points_at(int r2) {
  std::vector<std::array<int, Dim>> out;
  const int r = static_cast<int>(std::lround(std::sqrt(static_cast<double>(r2))));
  std::array<int, Dim> p;
  if constexpr (Dim == 2) {
    for (p[0] = -r; p[0] <= r; ++p[0])
      for (p[1] = -r; p[1] <= r; ++p[1])
        if (p[0] * p[0] + p[1] * p[1] == r2) out.push_back(p);
  } else {
    for (p[0] = -r; p[0] <= r; ++p[0])
      for (p[1] = -r; p[1] <= r; ++p[1])
        for (p[2] = -r; p[2] <= r; ++p[2])
          if (p[0] * p[0] + p[1] * p[1] + p[2] * p[2] == r2) out.push_back(p);
  }
  return out;
}

template <class P>
const std::vector<std::vector<std::array<int, P::dim>>>& lattice_spheres() {
  static const auto spheres = [] {
    std::vector<std::vector<std::array<int, P::dim>>> s;
    if constexpr (P::dim == 2) {
      for (const int r : {5, 25, 65}) s.push_back(lattice_points_at<2>(r * r));
    } else {
      for (const int r : {3, 5, 13}) s.push_back(lattice_points_at<3>(r * r));
    }
    return s;
  }();
  return spheres;
}

// Degenerate lattice points around the origin, every coordinate an integer of magnitude <= 2^11.
template <class P>
Points<P> lattice_shape(Rng& rng) {
  Points<P> x;
  if constexpr (P::count == P::dim + 1) {
    // sum_k t_k v_k with dim - 1 integer direction vectors v_k.
    std::array<std::array<int, P::dim>, P::dim - 1> dirs;
    for (auto& v : dirs)
      for (int& c : v) c = rng.small(-32, 32);
    for (int i = 0; i < P::count; ++i) {
      std::array<int, P::dim - 1> t;
      for (int& c : t) c = rng.small(-32, 32);
      for (int j = 0; j < P::dim; ++j) {
        int v = 0;
        for (std::size_t k = 0; k < t.size(); ++k) v += t[k] * dirs[k][static_cast<std::size_t>(j)];
        coord<P>(x, i, j) = v;
      }
    }
  } else {
    const auto& spheres = lattice_spheres<P>();
    const auto& pts = spheres[static_cast<std::size_t>(rng.small(0, static_cast<int>(spheres.size()) - 1))];
    std::array<std::size_t, P::count> pick;
    for (std::size_t i = 0; i < pick.size(); ++i) {
      do {
        pick[i] = static_cast<std::size_t>(rng.small(0, static_cast<int>(pts.size()) - 1));
      } while (std::find(pick.begin(), pick.begin() + static_cast<std::ptrdiff_t>(i), pick[i]) !=
               pick.begin() + static_cast<std::ptrdiff_t>(i));
      for (int j = 0; j < P::dim; ++j) coord<P>(x, static_cast<int>(i), j) = pts[pick[i]][static_cast<std::size_t>(j)];
    }
  }
  return x;
}

// A lattice shape translated by an integer offset of up to 2^20.
template <class P>
Points<P> degenerate_lattice(Rng& rng) {
  Point<P> offset;
  for (double& c : offset) c = static_cast<double>(rng.integer(-(1 << 20), 1 << 20));
  return translated<P>(lattice_shape<P>(rng), offset);
}

// A lattice shape stretched by a random odd integer of up to 2^40 (so the coordinates carry many
// significant bits) and translated by an integer offset of up to 2^51: still exactly degenerate,
// with coordinates (and differences) anywhere from 1 to 2^52.
template <class P>
Points<P> wide_lattice(Rng& rng) {
  const std::int64_t m = 2 * rng.integer(0, std::int64_t{1} << rng.small(0, 39)) + 1;
  Points<P> x = lattice_shape<P>(rng);
  for (double& v : x) v *= static_cast<double>(m);
  Point<P> offset;
  for (double& c : offset) {
    const std::int64_t limit = std::int64_t{1} << rng.small(0, 51);
    c = static_cast<double>(rng.integer(-limit, limit));
  }
  return translated<P>(x, offset);
}

// orient2d and orient3d: integer points whose determinant det[p_i - p_last] is exactly 0, +-1 or
// +-2 (returned in *det), while the entries of the matrix grow to 2^bits (bits random in [1, 52])
// under random unimodular row and column operations, and the points sit at an integer offset of up
// to 2^52 (so every coordinate is an integer of at most 2^53, exact). The smallest nonzero
// determinants an integer input can have, next to the largest coordinate differences.
template <class P>
Points<P> small_determinant(Rng& rng, int* det) {
  static_assert(P::count == P::dim + 1);
  constexpr std::size_t n = static_cast<std::size_t>(P::dim);
  constexpr int dets[] = {0, 1, -1, 2, -2};
  *det = dets[rng.small(0, 4)];
  std::array<std::array<std::int64_t, n>, n> m{};
  for (std::size_t i = 0; i < n; ++i) m[i][i] = 1;
  m[0][0] = *det;
  const std::int64_t limit = std::int64_t{1} << rng.small(1, 52);
  for (int step = 0; step < 400; ++step) {
    const auto i = static_cast<std::size_t>(rng.small(0, P::dim - 1));
    const auto j = static_cast<std::size_t>(rng.small(0, P::dim - 2));
    const std::size_t k = j >= i ? j + 1 : j;  // k != i
    const std::int64_t t = rng.integer(-3, 3);
    auto next = m;
    const bool rows = rng.sign() > 0;
    for (std::size_t l = 0; l < n; ++l) {
      if (rows) {
        next[i][l] += t * m[k][l];  // row i += t row k
      } else {
        next[l][i] += t * m[l][k];  // column i += t column k
      }
    }
    bool fits = true;
    for (const auto& row : next)
      for (const std::int64_t v : row) fits = fits && v <= limit && v >= -limit;
    if (fits) m = next;
  }
  Points<P> x;
  for (int j = 0; j < P::dim; ++j) {
    const std::int64_t reach = std::int64_t{1} << rng.small(0, 52);
    coord<P>(x, P::dim, j) = static_cast<double>(rng.integer(-reach, reach));
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < n; ++j)
      coord<P>(x, static_cast<int>(i), static_cast<int>(j)) =
          coord<P>(x, P::dim, static_cast<int>(j)) + static_cast<double>(m[i][j]);
  return x;
}

// x with one coordinate moved by +-1: off the lattice manifold, so (usually) not degenerate.
template <class P>
Points<P> off_by_one(Points<P> x, Rng& rng) {
  coord<P>(x, rng.small(0, P::count - 1), rng.small(0, P::dim - 1)) += rng.sign();
  return x;
}

// ---------------------------------------------------------------------------------------------
// Extreme values: each coordinate drawn from a set that includes zero, the smallest subnormals,
// the subnormal/normal boundary, values whose products underflow or overflow, and DBL_MAX.
inline double extreme_value(Rng& rng) {
  static constexpr double values[] = {
      0.0,     0x1p-1074,    0x3p-1074, DBL_MIN - 0x1p-1074, DBL_MIN, 1e-300, 0x1p-600, 0.5, 1.0,
      3.0,     0x1p600,      1e300,     0x1p1023,            0x1.ffffffffffffep1023, DBL_MAX};
  constexpr int n = static_cast<int>(sizeof values / sizeof values[0]);
  return rng.sign() * values[rng.small(0, n - 1)];
}

// A uniform mantissa at a uniformly random binary exponent in [-1074, 1023].
inline double random_magnitude(Rng& rng) { return std::ldexp(rng.symmetric(), rng.small(-1074, 1023)); }

}  // namespace gq::test
