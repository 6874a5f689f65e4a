#include "cases.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <utility>

namespace gqbench {

const char* name_of(Pred p) {
  switch (p) {
    case Pred::orient2d: return "orient2d";
    case Pred::incircle: return "incircle";
    case Pred::orient3d: return "orient3d";
    case Pred::insphere: return "insphere";
  }
  return "?";
}

const char* name_of(Category c) {
  switch (c) {
    case Category::random: return "random";
    case Category::near_degenerate: return "near-degenerate";
    case Category::exact_degenerate: return "exactly degenerate";
    case Category::extreme: return "extreme scales";
    case Category::mixed_exponents: return "mixed exponents (extra)";
  }
  return "?";
}

const char* name_of(Extreme e) {
  switch (e) {
    case Extreme::uniform_scale: return "extreme: uniform 2^-1000..2^1000";
    case Extreme::subnormal: return "extreme: subnormal";
    case Extreme::mixed_scale: return "mixed: per-point 2^-1000..2^1000";
    case Extreme::tiny_offset: return "mixed: huge lattice + 2^-1074 offset";
  }
  return "?";
}

namespace {

using Rng = std::mt19937_64;
using Case = std::vector<double>;  // one case, stride_of(pred) doubles

double uniform(Rng& r, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(r); }
int uniform_int(Rng& r, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(r); }
std::int64_t uniform_i64(Rng& r, std::int64_t lo, std::int64_t hi) {
  return std::uniform_int_distribution<std::int64_t>(lo, hi)(r);
}

// x moved by 0..3 ulps in a random direction.
double nudge(Rng& r, double x) {
  const int k = uniform_int(r, 0, 3);
  const double to = (r() & 1) != 0 ? std::numeric_limits<double>::infinity()
                                   : -std::numeric_limits<double>::infinity();
  for (int i = 0; i < k; ++i) x = std::nextafter(x, to);
  return x;
}

// Puts the points of a case in a random order, so that the special point (the nudged one, the
// one moved off) is not always the pivot of one implementation or the other.
void shuffle_points(Rng& r, Pred p, Case& c) {
  const auto np = static_cast<std::size_t>(points_of(p)), d = static_cast<std::size_t>(dim_of(p));
  for (std::size_t i = np - 1; i > 0; --i) {
    const auto j = static_cast<std::size_t>(uniform_i64(r, 0, static_cast<std::int64_t>(i)));
    for (std::size_t k = 0; k < d; ++k) std::swap(c[i * d + k], c[j * d + k]);
  }
}

// ---------------------------------------------------------------------------------------------
// random

Case random_case(Rng& r, Pred p) {
  Case c(stride_of(p));
  for (double& x : c) x = uniform(r, -1.0, 1.0);
  return c;
}

// ---------------------------------------------------------------------------------------------
// near-degenerate: the last point computed in double on the line / plane / circle / sphere of the
// others, then nudged by 0..3 ulps per coordinate.

Case near_case(Rng& r, Pred p) {
  Case c(stride_of(p));
  switch (p) {
    case Pred::orient2d: {
      for (int i = 0; i < 4; ++i) c[static_cast<std::size_t>(i)] = uniform(r, -1.0, 1.0);
      const double t = uniform(r, -0.5, 1.5);
      for (int k = 0; k < 2; ++k) {
        const auto ku = static_cast<std::size_t>(k);
        c[4 + ku] = nudge(r, c[ku] + t * (c[2 + ku] - c[ku]));
      }
      break;
    }
    case Pred::orient3d: {
      for (int i = 0; i < 9; ++i) c[static_cast<std::size_t>(i)] = uniform(r, -1.0, 1.0);
      const double s = uniform(r, -0.5, 1.5), t = uniform(r, -0.5, 1.5);
      for (std::size_t k = 0; k < 3; ++k)
        c[9 + k] = nudge(r, c[k] + s * (c[3 + k] - c[k]) + t * (c[6 + k] - c[k]));
      break;
    }
    case Pred::incircle: {
      const double cx = uniform(r, -1.0, 1.0), cy = uniform(r, -1.0, 1.0), rad = uniform(r, 0.01, 1.0);
      for (std::size_t i = 0; i < 4; ++i) {
        const double th = uniform(r, 0.0, 2.0 * std::numbers::pi);
        c[2 * i] = cx + rad * std::cos(th);
        c[2 * i + 1] = cy + rad * std::sin(th);
      }
      c[6] = nudge(r, c[6]);
      c[7] = nudge(r, c[7]);
      break;
    }
    case Pred::insphere: {
      const double cx = uniform(r, -1.0, 1.0), cy = uniform(r, -1.0, 1.0), cz = uniform(r, -1.0, 1.0);
      const double rad = uniform(r, 0.01, 1.0);
      std::normal_distribution<double> g;
      for (std::size_t i = 0; i < 5; ++i) {
        double v[3], n2 = 0.0;
        do {
          n2 = 0.0;
          for (double& x : v) {
            x = g(r);
            n2 += x * x;
          }
        } while (n2 < 1e-6);
        const double s = rad / std::sqrt(n2);
        c[3 * i] = cx + s * v[0];
        c[3 * i + 1] = cy + s * v[1];
        c[3 * i + 2] = cz + s * v[2];
      }
      for (std::size_t k = 12; k < 15; ++k) c[k] = nudge(r, c[k]);
      break;
    }
  }
  shuffle_points(r, p, c);
  return c;
}

// ---------------------------------------------------------------------------------------------
// exactly degenerate: integer lattice points on a line / plane, integer points on circles
// x^2+y^2=R^2 and spheres x^2+y^2+z^2=R^2, translated by an integer vector and scaled by 2^s.

std::vector<std::array<std::int64_t, 2>> circle_points(std::int64_t rad) {
  std::vector<std::array<std::int64_t, 2>> pts;
  for (std::int64_t x = -rad; x <= rad; ++x) {
    const std::int64_t y2 = rad * rad - x * x;
    const auto y = static_cast<std::int64_t>(std::llround(std::sqrt(static_cast<double>(y2))));
    if (y * y != y2) continue;
    pts.push_back({x, y});
    if (y != 0) pts.push_back({x, -y});
  }
  return pts;
}

std::vector<std::array<std::int64_t, 3>> sphere_points(std::int64_t rad) {
  std::vector<std::array<std::int64_t, 3>> pts;
  for (std::int64_t x = -rad; x <= rad; ++x)
    for (std::int64_t y = -rad; y <= rad; ++y) {
      const std::int64_t z2 = rad * rad - x * x - y * y;
      if (z2 < 0) continue;
      const auto z = static_cast<std::int64_t>(std::llround(std::sqrt(static_cast<double>(z2))));
      if (z * z != z2) continue;
      pts.push_back({x, y, z});
      if (z != 0) pts.push_back({x, y, -z});
    }
  return pts;
}

struct Lattices {
  std::vector<std::vector<std::array<std::int64_t, 2>>> circles;
  std::vector<std::vector<std::array<std::int64_t, 3>>> spheres;
  Lattices() {
    for (std::int64_t rad : {5, 25, 65, 325, 1105}) circles.push_back(circle_points(rad));
    for (std::int64_t rad : {3, 7, 9, 13, 15, 21, 25}) spheres.push_back(sphere_points(rad));
  }
};

const Lattices& lattices() {
  static const Lattices l;
  return l;
}

// k distinct indices in [0, n).
std::vector<std::size_t> pick_distinct(Rng& r, std::size_t n, std::size_t k) {
  std::vector<std::size_t> idx(n);
  for (std::size_t i = 0; i < n; ++i) idx[i] = i;
  for (std::size_t i = 0; i < k; ++i) {
    const auto j = static_cast<std::size_t>(uniform_i64(r, static_cast<std::int64_t>(i),
                                                        static_cast<std::int64_t>(n - 1)));
    std::swap(idx[i], idx[j]);
  }
  idx.resize(k);
  return idx;
}

std::int64_t random_magnitude_int(Rng& r, int max_bits) {
  const int bits = uniform_int(r, 0, max_bits);
  const std::int64_t m = std::int64_t{1} << bits;
  return uniform_i64(r, -m, m);
}

// Integer-valued degenerate case (before scaling). Coordinates stay below 2^40 in magnitude.
Case lattice_case(Rng& r, Pred p) {
  Case c(stride_of(p));
  const auto np = static_cast<std::size_t>(points_of(p)), d = static_cast<std::size_t>(dim_of(p));
  std::array<std::int64_t, 3> base{};
  for (std::size_t k = 0; k < d; ++k) base[k] = random_magnitude_int(r, 30);
  switch (p) {
    case Pred::orient2d:
    case Pred::orient3d: {
      // base + i u (+ j v) with small integer u, v, i, j: collinear / coplanar.
      std::array<std::int64_t, 3> u{}, v{};
      for (std::size_t k = 0; k < d; ++k) {
        u[k] = random_magnitude_int(r, 10);
        v[k] = random_magnitude_int(r, 10);
      }
      for (std::size_t i = 0; i < np; ++i) {
        const std::int64_t si = uniform_i64(r, -1000, 1000), ti = uniform_i64(r, -1000, 1000);
        for (std::size_t k = 0; k < d; ++k)
          c[i * d + k] = static_cast<double>(base[k] + si * u[k] + (p == Pred::orient3d ? ti * v[k] : 0));
      }
      break;
    }
    case Pred::incircle: {
      const auto& set = lattices().circles[static_cast<std::size_t>(
          uniform_int(r, 0, static_cast<int>(lattices().circles.size()) - 1))];
      const auto idx = pick_distinct(r, set.size(), np);
      for (std::size_t i = 0; i < np; ++i)
        for (std::size_t k = 0; k < 2; ++k) c[i * 2 + k] = static_cast<double>(base[k] + set[idx[i]][k]);
      break;
    }
    case Pred::insphere: {
      const auto& set = lattices().spheres[static_cast<std::size_t>(
          uniform_int(r, 0, static_cast<int>(lattices().spheres.size()) - 1))];
      const auto idx = pick_distinct(r, set.size(), np);
      for (std::size_t i = 0; i < np; ++i)
        for (std::size_t k = 0; k < 3; ++k) c[i * 3 + k] = static_cast<double>(base[k] + set[idx[i]][k]);
      break;
    }
  }
  shuffle_points(r, p, c);
  return c;
}

void scale(Case& c, int s) {
  for (double& x : c) x = std::ldexp(x, s);
}

Case exact_case(Rng& r, Pred p) {
  Case c = lattice_case(r, p);
  scale(c, uniform_int(r, -20, 20));
  return c;
}

// ---------------------------------------------------------------------------------------------
// extreme scales

int max_exponent(const Case& c) {
  int e = std::numeric_limits<int>::min();
  for (double x : c)
    if (x != 0.0) e = std::max(e, std::ilogb(x));
  return e == std::numeric_limits<int>::min() ? 0 : e;
}

Case any_base_case(Rng& r, Pred p) {
  switch (uniform_int(r, 0, 2)) {
    case 0: return random_case(r, p);
    case 1: return near_case(r, p);
    default: return exact_case(r, p);
  }
}

Case extreme_case(Rng& r, Pred p, Extreme e) {
  switch (e) {
    case Extreme::uniform_scale: {
      Case c = any_base_case(r, p);
      scale(c, std::min(uniform_int(r, -1000, 1000), 1020 - max_exponent(c)));  // stay finite
      return c;
    }
    case Extreme::subnormal: {
      Case c = any_base_case(r, p);
      scale(c, uniform_int(r, -1070, -1023) - max_exponent(c));
      return c;
    }
    case Extreme::mixed_scale: {
      Case c = random_case(r, p);
      const auto np = static_cast<std::size_t>(points_of(p)), d = static_cast<std::size_t>(dim_of(p));
      const bool per_coordinate = (r() & 1) != 0;
      for (std::size_t i = 0; i < np; ++i) {
        const int s = uniform_int(r, -1000, 1000);
        for (std::size_t k = 0; k < d; ++k)
          c[i * d + k] = std::ldexp(c[i * d + k], per_coordinate ? uniform_int(r, -1000, 1000) : s);
      }
      return c;
    }
    case Extreme::tiny_offset: {
      Case c = lattice_case(r, p);
      const auto np = static_cast<std::size_t>(points_of(p)), d = static_cast<std::size_t>(dim_of(p));
      // Translate point 0 to the origin (exact: integers below 2^41), scale up, then move point 0
      // off by a tiny amount in one or all coordinates.
      Case o(c.begin(), c.begin() + static_cast<std::ptrdiff_t>(d));
      for (std::size_t i = 0; i < np; ++i)
        for (std::size_t k = 0; k < d; ++k) c[i * d + k] -= o[k];
      scale(c, uniform_int(r, 0, 1000 - 2 - max_exponent(c)));
      const bool all = (r() & 1) != 0;
      const auto which = static_cast<std::size_t>(uniform_int(r, 0, dim_of(p) - 1));
      for (std::size_t k = 0; k < d; ++k)
        if (all || k == which)
          c[k] = std::ldexp(static_cast<double>(uniform_int(r, 1, 3) * ((r() & 1) != 0 ? 1 : -1)),
                            uniform_int(r, -1074, -1000));
      shuffle_points(r, p, c);
      return c;
    }
  }
  return random_case(r, p);
}

void append(CaseSet& s, const Case& c) { s.coords.insert(s.coords.end(), c.begin(), c.end()); }

}  // namespace

CaseSet make_cases(Pred p, Category cat, std::size_t n, std::uint64_t seed) {
  Rng r(seed);
  CaseSet s;
  s.name = std::string(name_of(cat));
  s.pred = p;
  s.coords.reserve(n * stride_of(p));
  for (std::size_t i = 0; i < n; ++i) {
    switch (cat) {
      case Category::random: append(s, random_case(r, p)); break;
      case Category::near_degenerate: append(s, near_case(r, p)); break;
      case Category::exact_degenerate: append(s, exact_case(r, p)); break;
      case Category::extreme:
        append(s, extreme_case(r, p, (r() & 1) != 0 ? Extreme::uniform_scale : Extreme::subnormal));
        break;
      case Category::mixed_exponents:
        append(s, extreme_case(r, p, (r() & 1) != 0 ? Extreme::mixed_scale : Extreme::tiny_offset));
        break;
    }
  }
  return s;
}

CaseSet make_extreme(Pred p, Extreme e, std::size_t n, std::uint64_t seed) {
  Rng r(seed);
  CaseSet s;
  s.name = std::string(name_of(e));
  s.pred = p;
  s.coords.reserve(n * stride_of(p));
  for (std::size_t i = 0; i < n; ++i) append(s, extreme_case(r, p, e));
  return s;
}

CaseSet subset(const CaseSet& s, const std::vector<std::uint8_t>& keep, std::string name) {
  CaseSet out;
  out.name = std::move(name);
  out.pred = s.pred;
  const std::size_t st = s.stride();
  for (std::size_t i = 0; i < s.size(); ++i)
    if (keep[i] != 0) out.coords.insert(out.coords.end(), s[i], s[i] + st);
  return out;
}

}  // namespace gqbench
