// Random implicit surfaces in the grammar of <gq/kernel/expression.hpp>, for the random tests and
// the fuzz target of the surface circumcenter (tests/kernel/surface_random.cpp, fuzz/fuzz_surface.cpp).
//
// A surface is a small expression DAG (ExpressionDag: nodes refer to earlier nodes only, so a
// shared subexpression such as a coordinate u_i is evaluated once). It prints itself as text for
// gq::expression_surface, and evaluates itself with first derivatives (forward mode, Jet) in doubles
// and in MPFR at 266 bits, sharing nothing with the library's parser or evaluator. Constants are
// printed so that the parser reads back the very double the DAG holds: hex floats (%a) or 17
// significant digits (%.17g, which strtod rounds back to the same double). pi and e are the true
// constants in MPFR (the library encloses them), so the surface is the same exact function.
//
// random_surface() builds F(p) = k * (B(u) + sum of perturbations) * (a positive factor), with
//   u = M (p - c)   a random translation c, scale 2^-8..2^9, optionally anisotropic and rotated;
//   B             a closed base surface of size about 1 in u: sphere (also as nested hypot),
//                 ellipsoid, superquadric u1^p + u2^p + u3^p = 1 (p = 4, 6), torus in polynomial form,
//                 torus as hypot(hypot(u1, u2) - 1, u3) - r, a blob of two Gaussians;
//   perturbations up to three small smooth terms (sin * cos waves, a Gaussian bump, sin of a product,
//                 sqrt / hypot cones, pow with a non-integer exponent, log(2 + cos), a cubic,
//                 sin(pi k u)), each with its slope a few per cent of B's on the surface, so that
//                 the surface stays a smooth perturbation of B with a non-zero gradient;
//   the factor    sometimes 1 + w u_j^2, 1 / (1 + w u_j^2) or exp(w sin u_j): F changes, the
//                 surface does not; k a random constant of either sign.
// Every function is continuous and defined everywhere (sqrt, log and pow only of positive
// arguments), so a sign change of F along a line proves a root there.
//
// random_triangle() takes a random point of the surface, three points around it in the tangent
// plane at a given size relative to the surface's, and projects each onto F = 0 (Newton along the
// gradient in doubles, finished in MPFR at 103 bits along the last gradient), rounded to doubles.
//
// The random source is any type with unit() in [0, 1), symmetric() in [-1, 1), small(lo, hi) an
// int in [lo, hi] and sign() +-1: gq::test::Rng (test_rng.hpp), or the fuzz target's byte reader.
// Every draw is a statement of its own, never one of several in an argument list (whose order of
// evaluation is unspecified), so that the same source gives the same surface with every compiler:
// a fuzz input found with clang replays with g++.
#pragma once

#include <gq/kernel/geometry.hpp>

#include <boost/multiprecision/mpfr.hpp>

#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

namespace gq::testing {

/// 80 decimal digits: 266 bits, on the stack (no allocation per number). The oracles' precision.
using Big = boost::multiprecision::number<
    boost::multiprecision::mpfr_float_backend<80, boost::multiprecision::allocate_stack>,
    boost::multiprecision::et_off>;
/// 30 decimal digits (103 bits): enough to put a point on the surface before rounding it to doubles.
using Medium = boost::multiprecision::number<
    boost::multiprecision::mpfr_float_backend<30, boost::multiprecision::allocate_stack>,
    boost::multiprecision::et_off>;

/// A value with N first derivatives (N = 0: the value; 1: d/dt along a line; 3: the gradient).
template <class T, std::size_t N>
struct Jet {
  T v{};
  std::array<T, N> d{};
};

enum class Op : std::uint8_t {
  constant, pi, e, x, y, z, add, sub, mul, div, neg, ipow, sqrt, sin, cos, exp, log, hypot, pow
};

namespace detail {

template <class T>
T pi_constant() {
  if constexpr (std::is_same_v<T, double>) {
    return std::numbers::pi;
  } else {
    return boost::math::constants::pi<T>();
  }
}
template <class T>
T e_constant() {
  if constexpr (std::is_same_v<T, double>) {
    return std::numbers::e;
  } else {
    return boost::math::constants::e<T>();
  }
}
inline double hypot2(double a, double b) { return std::hypot(a, b); }
template <class T>
T hypot2(const T& a, const T& b) {
  return sqrt(a * a + b * b);
}

inline std::string format_double(double v, bool hex) {
  char buf[48];
  std::snprintf(buf, sizeof buf, hex ? "%a" : "%.17g", v);
  return buf;
}

}  // namespace detail

/// An expression as a DAG whose nodes refer only to earlier nodes.
class ExpressionDag {
 public:
  using Id = std::int32_t;

  /// A constant, printed as a hex float or as 17 significant digits (both read back exactly).
  Id constant(double v, bool hex = true) { return push({Op::constant, -1, -1, v, 0, hex}); }
  Id variable(int axis) { return push({axis == 0 ? Op::x : axis == 1 ? Op::y : Op::z, -1, -1, 0.0, 0, true}); }
  Id pi() { return push({Op::pi, -1, -1, 0.0, 0, true}); }
  Id e() { return push({Op::e, -1, -1, 0.0, 0, true}); }
  /// neg, sqrt, sin, cos, exp, log.
  Id unary(Op op, Id a) { return push({op, a, -1, 0.0, 0, true}); }
  /// add, sub, mul, div, hypot, pow.
  Id binary(Op op, Id a, Id b) { return push({op, a, b, 0.0, 0, true}); }
  /// a^n by repeated multiplication, n >= 0 (the parser's integer power); `style` picks how the
  /// exponent is written: 0 "3", 1 "3.0", 2 a hex float.
  Id power(Id a, int n, int style = 0) { return push({Op::ipow, a, -1, static_cast<double>(n), style, true}); }

  Id add(Id a, Id b) { return binary(Op::add, a, b); }
  Id sub(Id a, Id b) { return binary(Op::sub, a, b); }
  Id mul(Id a, Id b) { return binary(Op::mul, a, b); }
  Id div(Id a, Id b) { return binary(Op::div, a, b); }

  std::size_t size() const noexcept { return nodes_.size(); }

  /// The text of the subexpression at `root`, fully parenthesized.
  std::string text(Id root) const {
    std::string out;
    print(root, out);
    return out;
  }

  /// The value (with derivatives) at `root` given x, y, z as jets.
  template <class T, std::size_t N>
  Jet<T, N> evaluate(Id root, const std::array<Jet<T, N>, 3>& xyz) const {
    using std::cos;
    using std::exp;
    using std::log;
    using std::sin;
    using std::sqrt;
    // One buffer per thread and number type, reused (MPFR numbers are costly to construct).
    thread_local std::vector<Jet<T, N>> val;
    const std::size_t count = static_cast<std::size_t>(root) + 1;
    if (val.size() < count) val.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
      const Node& n = nodes_[i];
      Jet<T, N>& r = val[i];
      const Jet<T, N>* a = n.a >= 0 ? &val[static_cast<std::size_t>(n.a)] : nullptr;
      const Jet<T, N>* b = n.b >= 0 ? &val[static_cast<std::size_t>(n.b)] : nullptr;
      switch (n.op) {
        case Op::constant:
        case Op::pi:
        case Op::e:
          r.v = n.op == Op::constant ? T(n.number) : n.op == Op::pi ? detail::pi_constant<T>() : detail::e_constant<T>();
          for (std::size_t k = 0; k < N; ++k) r.d[k] = 0;
          break;
        case Op::x: r = xyz[0]; break;
        case Op::y: r = xyz[1]; break;
        case Op::z: r = xyz[2]; break;
        case Op::add:
          r.v = a->v + b->v;
          for (std::size_t k = 0; k < N; ++k) r.d[k] = a->d[k] + b->d[k];
          break;
        case Op::sub:
          r.v = a->v - b->v;
          for (std::size_t k = 0; k < N; ++k) r.d[k] = a->d[k] - b->d[k];
          break;
        case Op::mul:
          r.v = a->v * b->v;
          for (std::size_t k = 0; k < N; ++k) r.d[k] = a->d[k] * b->v + a->v * b->d[k];
          break;
        case Op::div:
          r.v = a->v / b->v;
          for (std::size_t k = 0; k < N; ++k) r.d[k] = (a->d[k] - r.v * b->d[k]) / b->v;
          break;
        case Op::neg:
          r.v = -a->v;
          for (std::size_t k = 0; k < N; ++k) r.d[k] = -a->d[k];
          break;
        case Op::ipow: {
          const int e = static_cast<int>(n.number);
          T below(1.0);  // a^(e-1)
          for (int j = 1; j < e; ++j) below = below * a->v;
          r.v = e == 0 ? T(1.0) : below * a->v;
          const T slope = e == 0 ? T(0.0) : T(static_cast<double>(e)) * below;
          for (std::size_t k = 0; k < N; ++k) r.d[k] = slope * a->d[k];
          break;
        }
        case Op::sqrt:
          r.v = sqrt(a->v);
          for (std::size_t k = 0; k < N; ++k) r.d[k] = a->d[k] / (2 * r.v);
          break;
        case Op::sin: {
          r.v = sin(a->v);
          if constexpr (N > 0) {
            const T c = cos(a->v);
            for (std::size_t k = 0; k < N; ++k) r.d[k] = c * a->d[k];
          }
          break;
        }
        case Op::cos: {
          r.v = cos(a->v);
          if constexpr (N > 0) {
            const T s = sin(a->v);
            for (std::size_t k = 0; k < N; ++k) r.d[k] = -s * a->d[k];
          }
          break;
        }
        case Op::exp:
          r.v = exp(a->v);
          for (std::size_t k = 0; k < N; ++k) r.d[k] = r.v * a->d[k];
          break;
        case Op::log:
          r.v = log(a->v);
          for (std::size_t k = 0; k < N; ++k) r.d[k] = a->d[k] / a->v;
          break;
        case Op::hypot:
          r.v = detail::hypot2(a->v, b->v);
          for (std::size_t k = 0; k < N; ++k) r.d[k] = (a->v * a->d[k] + b->v * b->d[k]) / r.v;
          break;
        case Op::pow: {  // a^b = exp(b log a), a > 0
          const T la = log(a->v);
          r.v = exp(b->v * la);
          for (std::size_t k = 0; k < N; ++k) r.d[k] = r.v * (b->d[k] * la + b->v * a->d[k] / a->v);
          break;
        }
      }
    }
    return val[count - 1];
  }

 private:
  struct Node {
    Op op;
    Id a, b;
    double number;  // constant: the value; ipow: the exponent
    int style;      // ipow: how the exponent is written
    bool hex;       // constant: hex float or decimal
  };

  Id push(const Node& n) {
    nodes_.push_back(n);
    return static_cast<Id>(nodes_.size() - 1);
  }

  void print(Id id, std::string& out) const {
    const Node& n = nodes_[static_cast<std::size_t>(id)];
    auto binary_op = [&](const char* op) {
      out += '(';
      print(n.a, out);
      out += op;
      print(n.b, out);
      out += ')';
    };
    auto function = [&](const char* name) {
      out += name;
      out += '(';
      print(n.a, out);
      if (n.b >= 0) {
        out += ", ";
        print(n.b, out);
      }
      out += ')';
    };
    switch (n.op) {
      case Op::constant:
        // A negative constant is the negation of its magnitude (exact).
        if (std::signbit(n.number)) {
          out += "(-" + detail::format_double(-n.number, n.hex) + ")";
        } else {
          out += detail::format_double(n.number, n.hex);
        }
        return;
      case Op::pi: out += "pi"; return;
      case Op::e: out += "e"; return;
      case Op::x: out += "x"; return;
      case Op::y: out += "y"; return;
      case Op::z: out += "z"; return;
      case Op::add: return binary_op(" + ");
      case Op::sub: return binary_op(" - ");
      case Op::mul: return binary_op(" * ");
      case Op::div: return binary_op(" / ");
      case Op::neg:
        out += "(-";
        print(n.a, out);
        out += ')';
        return;
      case Op::ipow: {
        // "(a)^3": the base an atom, the exponent a constant (so the parser makes it ipow; a
        // negative exponent would be "-" applied to a constant, a general pow: not generated).
        const int e = static_cast<int>(n.number);
        out += "((";
        print(n.a, out);
        out += ")^";
        out += n.style == 1 ? std::to_string(e) + ".0" : n.style == 2 ? detail::format_double(n.number, true) : std::to_string(e);
        out += ')';
        return;
      }
      case Op::sqrt: return function("sqrt");
      case Op::sin: return function("sin");
      case Op::cos: return function("cos");
      case Op::exp: return function("exp");
      case Op::log: return function("log");
      case Op::hypot: return function("hypot");
      case Op::pow: return function("pow");
    }
  }

  std::vector<Node> nodes_;
};

/// The closed surfaces the random ones perturb.
enum class BaseShape : std::uint8_t { sphere, ellipsoid, superquadric, torus, hypot_torus, blob, count };

inline const char* shape_name(BaseShape s) {
  switch (s) {
    case BaseShape::sphere: return "sphere";
    case BaseShape::ellipsoid: return "ellipsoid";
    case BaseShape::superquadric: return "superquadric";
    case BaseShape::torus: return "torus";
    case BaseShape::hypot_torus: return "hypot-torus";
    case BaseShape::blob: return "blob";
    case BaseShape::count: break;
  }
  return "?";
}

/// A random implicit surface F = 0: the expression, its text, and what is needed to sample it.
struct RandomSurface {
  ExpressionDag dag;
  ExpressionDag::Id root = -1;
  std::string text;  // for gq::expression_surface
  std::string name;  // "torus + 2 perturbations", for messages
  BaseShape shape = BaseShape::sphere;
  double param[3] = {};  // ellipsoid: 1/a^2, 1/b^2, 1/c^2; superquadric: p; tori: r; blob: delta, k, level
  double m[3][3] = {};   // u = m (p - center)
  double inv[3][3] = {}; // approximately m^-1 (for sampling only)
  Point3 center{};
  double size = 1.0;     // the surface's size in space (about the scale of m^-1)

  template <class T, std::size_t N>
  Jet<T, N> at(const std::array<Jet<T, N>, 3>& p) const {
    return dag.evaluate(root, p);
  }
  double value(const Point3& p) const {
    return at(std::array<Jet<double, 0>, 3>{{{p.x, {}}, {p.y, {}}, {p.z, {}}}}).v;
  }
  /// The value and the gradient in doubles.
  Jet<double, 3> value_and_gradient(const Point3& p) const {
    return at(std::array<Jet<double, 3>, 3>{{{p.x, {1, 0, 0}}, {p.y, {0, 1, 0}}, {p.z, {0, 0, 1}}}});
  }
  /// A point of the unperturbed base surface in u coordinates, mapped to space (not on F = 0).
  template <class Source>
  Point3 base_point(Source& rng) const;
};

namespace detail {

inline Vector3 unit_vector(double x, double y, double z) {
  const double l = std::hypot(x, y, z);
  if (!(l > 1e-3)) return {0, 0, 1};
  return {x / l, y / l, z / l};
}

template <class Source>
Vector3 random_direction(Source& rng) {
  for (int k = 0; k < 8; ++k) {
    const double x = rng.symmetric(), y = rng.symmetric(), z = rng.symmetric();
    const double l = std::hypot(x, y, z);
    if (l > 0.05 && l <= 1) return {x / l, y / l, z / l};
  }
  const double x = rng.symmetric(), y = rng.symmetric();
  return unit_vector(x, y, 1.0);
}

// The 3x3 inverse by cofactors (doubles; only for sampling).
inline void invert(const double m[3][3], double out[3][3]) {
  const double c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1], c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2],
               c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
  const double det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
  out[0][0] = c00 / det;
  out[1][0] = c01 / det;
  out[2][0] = c02 / det;
  out[0][1] = (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det;
  out[1][1] = (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det;
  out[2][1] = (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det;
  out[0][2] = (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det;
  out[1][2] = (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det;
  out[2][2] = (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det;
}

}  // namespace detail

template <class Source>
Point3 RandomSurface::base_point(Source& rng) const {
  const Vector3 d = detail::random_direction(rng);
  double u[3] = {d.x, d.y, d.z};
  switch (shape) {
    case BaseShape::sphere: break;
    case BaseShape::ellipsoid: {
      const double q = std::sqrt(param[0] * d.x * d.x + param[1] * d.y * d.y + param[2] * d.z * d.z);
      for (double& c : u) c /= q;
      break;
    }
    case BaseShape::superquadric: {
      const double p = param[0];
      const double q = std::pow(std::pow(std::fabs(d.x), p) + std::pow(std::fabs(d.y), p) + std::pow(std::fabs(d.z), p), 1 / p);
      for (double& c : u) c /= q;
      break;
    }
    case BaseShape::torus:
    case BaseShape::hypot_torus: {
      const double w = 2 * std::numbers::pi * rng.unit(), v = 2 * std::numbers::pi * rng.unit(), r = param[0];
      u[0] = (1 + r * std::cos(v)) * std::cos(w);
      u[1] = (1 + r * std::cos(v)) * std::sin(w);
      u[2] = r * std::sin(v);
      break;
    }
    case BaseShape::blob: {
      // On the sphere where one Gaussian alone is at the level, around one of the two centers.
      const double rho = std::sqrt(std::log(1 / param[2]) / param[1]);
      for (double& c : u) c *= rho;
      u[0] += rng.sign() * param[0];
      break;
    }
    case BaseShape::count: break;
  }
  return {center.x + inv[0][0] * u[0] + inv[0][1] * u[1] + inv[0][2] * u[2],
          center.y + inv[1][0] * u[0] + inv[1][1] * u[1] + inv[1][2] * u[2],
          center.z + inv[2][0] * u[0] + inv[2][1] * u[1] + inv[2][2] * u[2]};
}

/// A random surface (see the header comment).
template <class Source>
RandomSurface random_surface(Source& rng) {
  using Id = ExpressionDag::Id;
  RandomSurface s;
  ExpressionDag& g = s.dag;
  // A constant's notation follows from its bits (a draw here would sit inside argument lists).
  auto c = [&](double v) { return g.constant(v, std::bit_cast<std::uint64_t>(v) % 5 < 3); };
  // Squares: u^2 (the exponent written three ways), sometimes u*u (which doubles the text).
  auto square = [&](Id a) { return rng.unit() < 0.1 ? g.mul(a, a) : g.power(a, 2, rng.small(0, 2)); };

  // The map u = m (p - center).
  const double mantissa = 1 + rng.unit();
  const double scale = std::ldexp(mantissa, rng.small(-8, 8));
  double axis[3];
  const bool anisotropic = rng.unit() < 0.5;
  for (double& a : axis) a = anisotropic ? scale * (0.6 + 0.8 * rng.unit()) : scale;
  s.size = std::cbrt(axis[0] * axis[1] * axis[2]);
  const int shift = rng.small(0, 6);
  s.center = {std::ldexp(s.size * rng.symmetric(), shift), std::ldexp(s.size * rng.symmetric(), shift),
              std::ldexp(s.size * rng.symmetric(), shift)};
  if (rng.unit() < 0.15) s.center = {0, 0, 0};
  const bool rotated = rng.unit() < 0.35;
  double q[4] = {1, 0, 0, 0};  // a unit quaternion
  if (rotated) {
    double l = 0;
    for (double& x : q) {
      x = rng.symmetric();
      l += x * x;
    }
    l = std::sqrt(l);
    if (l > 0.05) {
      for (double& x : q) x /= l;
    } else {
      q[0] = 1;
      q[1] = q[2] = q[3] = 0;
    }
  }
  const double rot[3][3] = {
      {1 - 2 * (q[2] * q[2] + q[3] * q[3]), 2 * (q[1] * q[2] - q[0] * q[3]), 2 * (q[1] * q[3] + q[0] * q[2])},
      {2 * (q[1] * q[2] + q[0] * q[3]), 1 - 2 * (q[1] * q[1] + q[3] * q[3]), 2 * (q[2] * q[3] - q[0] * q[1])},
      {2 * (q[1] * q[3] - q[0] * q[2]), 2 * (q[2] * q[3] + q[0] * q[1]), 1 - 2 * (q[1] * q[1] + q[2] * q[2])}};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) s.m[i][j] = rotated ? rot[i][j] / axis[i] : (i == j ? 1 / axis[i] : 0.0);
  detail::invert(s.m, s.inv);

  const double center[3] = {s.center.x, s.center.y, s.center.z};
  Id dx[3];
  for (int i = 0; i < 3; ++i) dx[i] = center[i] == 0 ? g.variable(i) : g.sub(g.variable(i), c(center[i]));
  Id u[3];
  for (int i = 0; i < 3; ++i) {
    if (!rotated) {
      // Multiplied by 1/axis or divided by axis (then m is only approximately the map: fine, it
      // serves the sampling alone).
      u[i] = rng.unit() < 0.5 ? g.mul(dx[i], c(s.m[i][i])) : g.div(dx[i], c(axis[i]));
    } else {
      u[i] = g.add(g.add(g.mul(c(s.m[i][0]), dx[0]), g.mul(c(s.m[i][1]), dx[1])), g.mul(c(s.m[i][2]), dx[2]));
    }
  }

  // The base, and its slope on the surface (to size the perturbations).
  s.shape = static_cast<BaseShape>(rng.small(0, static_cast<int>(BaseShape::count) - 1));
  Id f = -1;
  double slope = 1;
  auto sum_of_squares = [&](Id a, Id b, Id d) {
    const Id a2 = square(a), b2 = square(b), d2 = square(d);
    return g.add(g.add(a2, b2), d2);
  };
  switch (s.shape) {
    case BaseShape::sphere:
      if (rng.unit() < 0.3) {
        f = g.sub(g.binary(Op::hypot, g.binary(Op::hypot, u[0], u[1]), u[2]), c(1.0));
        slope = 1;
      } else {
        f = g.sub(sum_of_squares(u[0], u[1], u[2]), c(1.0));
        slope = 2;
      }
      break;
    case BaseShape::ellipsoid: {
      Id terms[3];
      for (int i = 0; i < 3; ++i) {
        const double a = 0.5 + 0.5 * rng.unit();
        s.param[i] = 1 / (a * a);
        terms[i] = g.mul(c(s.param[i]), square(u[i]));
      }
      f = g.sub(g.add(g.add(terms[0], terms[1]), terms[2]), c(1.0));
      slope = 2;
      break;
    }
    case BaseShape::superquadric: {
      const int p = rng.unit() < 0.6 ? 4 : 6;
      s.param[0] = p;
      const Id middle = g.power(u[1], p, rng.small(0, 2));
      f = g.sub(g.add(g.add(g.power(u[0], p), middle), g.power(u[2], p)), c(1.0));
      slope = p / 2.0;
      break;
    }
    case BaseShape::torus: {
      const double r = 0.25 + 0.25 * rng.unit();
      s.param[0] = r;
      const Id x2 = square(u[0]), y2 = square(u[1]), z2 = square(u[2]);
      const Id xy = g.add(x2, y2);
      const Id inner = g.add(g.add(xy, z2), c(1 - r * r));
      f = g.sub(square(inner), g.mul(c(4.0), xy));
      slope = 8 * r * (1 - r);
      break;
    }
    case BaseShape::hypot_torus: {
      const double r = 0.25 + 0.25 * rng.unit();
      s.param[0] = r;
      f = g.sub(g.binary(Op::hypot, g.sub(g.binary(Op::hypot, u[0], u[1]), c(1.0)), u[2]), c(r));
      slope = 1;
      break;
    }
    case BaseShape::blob: {
      const double k = 1.5 + rng.unit(), level = 0.3 + 0.3 * rng.unit();
      const double rho = std::sqrt(std::log(1 / level) / k), delta = rho * (0.3 + 0.6 * rng.unit());
      s.param[0] = delta;
      s.param[1] = k;
      s.param[2] = level;
      auto gaussian = [&](double at) {
        const Id r2 = sum_of_squares(g.sub(u[0], c(at)), u[1], u[2]);
        return g.unary(Op::exp, g.unary(Op::neg, g.mul(c(k), r2)));
      };
      const Id left = gaussian(-delta), right = gaussian(delta);
      f = g.sub(g.sub(c(level), left), right);
      slope = 2 * k * rho * level;
      break;
    }
    case BaseShape::count: break;
  }

  // Perturbations, each with a slope of at most about a tenth of the base's.
  const int terms = rng.small(0, 3);
  for (int j = 0; j < terms; ++j) {
    const Id ui = u[rng.small(0, 2)], uj = u[rng.small(0, 2)];
    const double k = 1 + 3 * rng.unit(), phase = 6 * rng.unit();
    Id term = -1;
    double amplitude = slope * 0.1 * (0.05 + rng.unit());
    switch (rng.small(0, 7)) {
      case 0: {  // a wave
        const double k2 = 1 + 3 * rng.unit();
        term = g.mul(g.unary(Op::sin, g.add(g.mul(c(k), ui), c(phase))),
                     g.unary(Op::cos, g.sub(g.mul(c(k2), uj), c(phase))));
        amplitude /= k + k2;
        break;
      }
      case 1: {  // a Gaussian bump around a point of the base surface
        const Vector3 d = detail::random_direction(rng);
        const double w = 2 + 6 * rng.unit();
        const Id r2 = sum_of_squares(g.sub(u[0], c(d.x)), g.sub(u[1], c(d.y)), g.sub(u[2], c(d.z)));
        term = g.unary(Op::exp, g.mul(c(-w), r2));
        amplitude /= std::sqrt(w);
        break;
      }
      case 2:  // sin of a product
        term = g.unary(Op::sin, g.add(g.mul(c(k), g.mul(ui, uj)), c(phase)));
        amplitude /= 2 * k;
        break;
      case 3:  // a cone, smoothed: sqrt(1 + (k u)^2) - 1 or hypot(k u, 1) - 1
        term = rng.unit() < 0.5 ? g.unary(Op::sqrt, g.add(c(1.0), square(g.mul(c(k), ui))))
                                : g.binary(Op::hypot, g.mul(c(k), ui), c(1.0));
        term = g.sub(term, c(1.0));
        amplitude /= k;
        break;
      case 4: {  // pow with a non-integer exponent, of a positive base
        const double exponents[] = {0x1.8p0, 0.75, 2.5, 1.25};
        const double exponent = exponents[rng.small(0, 3)];
        term = g.binary(Op::pow, g.add(c(1.0), square(ui)), c(exponent));
        amplitude /= 10;
        break;
      }
      case 5:  // log of a positive wave
        term = g.unary(Op::log, g.add(c(2.0), g.unary(Op::cos, g.add(g.mul(c(k), ui), c(phase)))));
        amplitude /= k;
        break;
      case 6:  // a cubic
        term = rng.unit() < 0.5 ? g.power(ui, 3) : g.mul(g.mul(ui, uj), u[rng.small(0, 2)]);
        amplitude /= 7;
        break;
      default: {  // sin(pi k u), or with e
        const int n = rng.small(1, 3);
        term = g.unary(Op::sin, g.mul(g.mul(rng.unit() < 0.7 ? g.pi() : g.e(), c(n)), ui));
        amplitude /= 3.2 * n;
        break;
      }
    }
    term = g.mul(c(amplitude), term);
    f = rng.unit() < 0.5 ? g.add(f, term) : g.sub(f, term);
  }

  // A positive factor (the surface unchanged), and a constant of either sign.
  const Id uk = u[rng.small(0, 2)];
  const int factor = rng.small(0, 5);
  const double w = 0.5 * rng.unit();
  if (factor <= 1) {
    const Id positive = g.add(c(1.0), g.mul(c(w), square(uk)));
    f = factor == 0 ? g.mul(f, positive) : g.div(f, positive);
  } else if (factor == 2) {
    f = g.mul(g.unary(Op::exp, g.mul(c(0.6 * w), g.unary(Op::sin, uk))), f);
  }
  if (rng.unit() < 0.3) {
    const double sign = rng.sign(), m = 1 + rng.unit();
    f = g.mul(c(sign * std::ldexp(m, rng.small(-10, 10))), f);
  }

  s.root = f;
  s.text = g.text(f);
  s.name = std::string(shape_name(s.shape)) + " + " + std::to_string(terms) + " perturbation" + (terms == 1 ? "" : "s");
  return s;
}

/// The point of F = 0 that Newton's method along the gradient reaches from `start` in doubles,
/// then (if `refine`), along the last gradient direction, in MPFR at 103 bits; rounded to doubles.
/// nullopt if it does not converge or strays farther than the surface's size.
inline std::optional<Point3> project_to_surface(const RandomSurface& s, const Point3& start, bool refine = true) {
  Point3 p = start;
  Vector3 dir{};
  double slope = 0;  // |grad F| at p
  bool converged = false;
  for (int k = 0; k < 60 && !converged; ++k) {
    const Jet<double, 3> j = s.value_and_gradient(p);
    const double g2 = j.d[0] * j.d[0] + j.d[1] * j.d[1] + j.d[2] * j.d[2];
    if (!(g2 > 0) || !std::isfinite(g2) || !std::isfinite(j.v)) return std::nullopt;
    slope = std::sqrt(g2);
    dir = {j.d[0] / slope, j.d[1] / slope, j.d[2] / slope};
    const double step = j.v / slope;  // the distance to move along -dir
    p = p + (-step) * dir;
    converged = std::fabs(step) <= 1e-14 * s.size;
  }
  if (!converged || !is_finite(p) || length(p - start) > s.size) return std::nullopt;
  if (!refine) return p;
  // Newton in MPFR on t -> F(p + t dir), with the slope from doubles: from an error of about
  // 1e-16 (relative) one step leaves about 1e-32; a second step only if the first was large.
  const Medium px(p.x), py(p.y), pz(p.z);
  Medium t = 0;
  for (int k = 0; k < 3; ++k) {
    const Medium v =
        s.at(std::array<Jet<Medium, 0>, 3>{{{px + t * dir.x, {}}, {py + t * dir.y, {}}, {pz + t * dir.z, {}}}}).v;
    const Medium step = v / slope;
    t -= step;
    if (abs(step) <= Medium(1e-12 * s.size)) break;
  }
  const Point3 out{static_cast<double>(px + t * dir.x), static_cast<double>(py + t * dir.y),
                   static_cast<double>(pz + t * dir.z)};
  if (!is_finite(out)) return std::nullopt;
  return out;
}

/// A random point of the surface (nullopt after a few failed projections); `refine`: as for
/// project_to_surface.
template <class Source>
std::optional<Point3> random_surface_point(const RandomSurface& s, Source& rng, bool refine = true) {
  for (int attempt = 0; attempt < 6; ++attempt)
    if (const std::optional<Point3> p = project_to_surface(s, s.base_point(rng), refine)) return p;
  return std::nullopt;
}

/// Three points of the surface around a random one, at distance about `relative_size` times the
/// surface's size: mostly well shaped (angles spread around the circle), sometimes any shape.
template <class Source>
std::optional<Triangle3> random_triangle(const RandomSurface& s, Source& rng, double relative_size) {
  for (int attempt = 0; attempt < 4; ++attempt) {
    const std::optional<Point3> p0 = random_surface_point(s, rng, false);  // (only the vertices need MPFR)
    if (!p0) continue;
    const Jet<double, 3> j = s.value_and_gradient(*p0);
    const Vector3 nrm = detail::unit_vector(j.d[0], j.d[1], j.d[2]);
    // A tangent frame: the axis least aligned with the normal, made orthogonal to it.
    const Vector3 axis = std::fabs(nrm.x) <= std::fabs(nrm.y) && std::fabs(nrm.x) <= std::fabs(nrm.z) ? Vector3{1, 0, 0}
                         : std::fabs(nrm.y) <= std::fabs(nrm.z)                                     ? Vector3{0, 1, 0}
                                                                                                    : Vector3{0, 0, 1};
    const Vector3 t1c = cross(nrm, axis);
    const Vector3 t1 = detail::unit_vector(t1c.x, t1c.y, t1c.z);
    const Vector3 t2 = cross(nrm, t1);
    const double h = relative_size * s.size;
    const bool shapely = rng.unit() < 0.75;
    const double turn = 2 * std::numbers::pi * rng.unit();
    Point3 v[3];
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k) {
      const double angle = shapely ? turn + 2 * std::numbers::pi * k / 3 + 0.6 * rng.symmetric()
                                   : 2 * std::numbers::pi * rng.unit();
      const double radius = h * (shapely ? 0.7 + 0.3 * rng.unit() : 0.2 + 0.8 * rng.unit());
      const Point3 start = *p0 + (radius * std::cos(angle)) * t1 + (radius * std::sin(angle)) * t2;
      const std::optional<Point3> q = project_to_surface(s, start);
      if (q) {
        v[k] = *q;
      } else {
        ok = false;
      }
    }
    if (ok) return Triangle3{v[0], v[1], v[2]};
  }
  return std::nullopt;
}

}  // namespace gq::testing
