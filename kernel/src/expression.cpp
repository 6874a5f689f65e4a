// Expressions in x, y, z (<gq/kernel/expression.hpp>): a recursive-descent parser to a postfix
// program, and one evaluator over six number types: double, Interval, BigInterval, and forward-mode
// dual numbers (value and three partials) over each.
#include <gq/kernel/expression.hpp>

#include <gq/kernel/error.hpp>

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <numbers>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "detail/interval_functions.hpp"
#include "detail/upward.hpp"

namespace gq {

namespace {

using Op = Expression::Op;
using Kind = Op::Kind;

// --- Parsing --------------------------------------------------------------------------------------

class Parser {
 public:
  Parser(std::string_view text, std::string_view variables) : s_(text), vars_(variables) {}

  std::vector<Op> run() {
    sum();
    skip();
    if (i_ != s_.size()) fail("an operator or the end");
    return std::move(out_);
  }

 private:
  [[noreturn]] void fail(const std::string& expected) const {
    const std::string found = i_ < s_.size() ? "'" + std::string(1, s_[i_]) + "'" : "the end";
    throw Error("expression \"" + std::string(s_) + "\": at position " + std::to_string(i_ + 1) + ", expected " +
                expected + ", found " + found);
  }
  void skip() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_])) != 0) ++i_;
  }
  bool eat(char c) {
    skip();
    if (i_ < s_.size() && s_[i_] == c) {
      ++i_;
      return true;
    }
    return false;
  }
  void emit(Kind k, double number = 0) { out_.push_back({k, number}); }

  void sum() {
    product();
    for (;;) {
      if (eat('+')) {
        product();
        emit(Kind::add);
      } else if (eat('-')) {
        product();
        emit(Kind::sub);
      } else {
        return;
      }
    }
  }
  void product() {
    unary();
    for (;;) {
      if (eat('*')) {
        unary();
        emit(Kind::mul);
      } else if (eat('/')) {
        unary();
        emit(Kind::div);
      } else {
        return;
      }
    }
  }
  void unary() {
    if (eat('-')) {
      unary();
      emit(Kind::neg);
    } else if (eat('+')) {
      unary();
    } else {
      power();
    }
  }
  void power() {
    atom();
    if (!eat('^')) return;
    const std::size_t before = out_.size();
    unary();
    if (!integer_power(before)) emit(Kind::pow);
  }
  // An integer constant exponent (2, -2, (-2)) just emitted after position `before`: repeated
  // multiplication instead, defined for every base. Returns whether it was.
  bool integer_power(std::size_t before) {
    double n = 0;
    if (out_.size() == before + 1 && out_.back().kind == Kind::constant) {
      n = out_.back().number;
    } else if (out_.size() == before + 2 && out_[before].kind == Kind::constant && out_.back().kind == Kind::neg) {
      n = -out_[before].number;
    } else {
      return false;
    }
    if (!(n == std::nearbyint(n) && std::fabs(n) <= 1024)) return false;
    out_.resize(before);
    emit(Kind::ipow, n);
    return true;
  }
  void atom() {
    skip();
    if (i_ >= s_.size()) fail("a number, a variable, a function or '('");
    const char c = s_[i_];
    if (std::isdigit(static_cast<unsigned char>(c)) != 0 || c == '.') {
      number();
      return;
    }
    if (std::isalpha(static_cast<unsigned char>(c)) != 0) {
      const std::size_t start = i_;
      while (i_ < s_.size() && std::isalnum(static_cast<unsigned char>(s_[i_])) != 0) ++i_;
      const std::string_view name = s_.substr(start, i_ - start);
      const bool variable = name.size() == 1 && vars_.find(name[0]) != std::string_view::npos;
      if (variable && name == "x") return emit(Kind::x);
      if (variable && name == "y") return emit(Kind::y);
      if (variable && name == "z") return emit(Kind::z);
      if (name == "pi") return emit(Kind::pi);
      if (name == "e") return emit(Kind::e);
      static const std::pair<std::string_view, Kind> one[] = {
          {"sqrt", Kind::sqrt}, {"sin", Kind::sin}, {"cos", Kind::cos},     {"tan", Kind::tan},  {"exp", Kind::exp},
          {"log", Kind::log},   {"abs", Kind::abs}, {"floor", Kind::floor}, {"ceil", Kind::ceil}};
      static const std::pair<std::string_view, Kind> two[] = {
          {"min", Kind::min}, {"max", Kind::max}, {"pow", Kind::pow}, {"hypot", Kind::hypot}};
      for (const auto& [fname, kind] : one)
        if (name == fname) {
          if (!eat('(')) fail("'(' after " + std::string(name));
          sum();
          if (!eat(')')) fail("')'");
          return emit(kind);
        }
      for (const auto& [fname, kind] : two)
        if (name == fname) {
          if (!eat('(')) fail("'(' after " + std::string(name));
          sum();
          if (!eat(',')) fail("',' (" + std::string(name) + " takes two arguments)");
          const std::size_t before = out_.size();
          sum();
          if (!eat(')')) fail("')'");
          if (kind == Kind::pow && integer_power(before)) return;  // pow(x, 2) as x^2
          return emit(kind);
        }
      i_ = start;
      std::string names;
      for (const char v : vars_) names += std::string(1, v) + ", ";
      fail(names + "pi, e or a function (not '" + std::string(name) + "')");
    }
    if (eat('(')) {
      sum();
      if (!eat(')')) fail("')'");
      return;
    }
    fail("a number, a variable, a function or '('");
  }
  void number() {
    const std::string rest(s_.substr(i_));
    char* end = nullptr;
    const double v = std::strtod(rest.c_str(), &end);
    if (end == rest.c_str() || !std::isfinite(v)) fail("a finite number");
    i_ += static_cast<std::size_t>(end - rest.c_str());
    emit(Kind::constant, v);
  }

  std::string_view s_, vars_;
  std::size_t i_ = 0;
  std::vector<Op> out_;
};

// --- The number types -------------------------------------------------------------------------------

// double
double from_constant(double v, double) { return v; }
// x^n by squaring for 0 <= n <= 64 (a few roundings, like the interval versions, and several times
// faster than std::pow); the rest by std::pow.
double ipow(double a, int n) {
  if (n < 0 || n > 64) return std::pow(a, n);
  double r = 1, b = a;
  for (unsigned m = static_cast<unsigned>(n); m != 0; m >>= 1) {
    if ((m & 1) != 0) r *= b;
    if (m > 1) b *= b;
  }
  return r;
}
double fpow(double a, double b) { return std::pow(a, b); }

// Interval: libm results widened by one ulp each way (see the header).
Interval from_constant(double v, const Interval&) { return Interval(v); }
using detail::icos;
using detail::iexp;
using detail::ilog;
using detail::isin;
using detail::isqrt;
using detail::widen;
Interval ipow(const Interval& a, int n) { return detail::power_by_squaring(a, n); }
Interval fpow(const Interval& a, const Interval& b) { return iexp(b * ilog(a)); }
// tan over [lo, hi]: increasing between its poles at pi/2 + k pi; the whole line across one.
Interval itan(const Interval& a) {
  const double lo = a.lo(), hi = a.hi();
  if (!(std::isfinite(lo) && std::isfinite(hi)) || hi - lo >= 3.0 || std::fabs(lo) > 1e8 || std::fabs(hi) > 1e8)
    return Interval::whole();
  const double margin = 1e-7, phase = std::numbers::pi / 2;
  const double k = std::ceil((lo - margin - phase) / std::numbers::pi);
  if (phase + k * std::numbers::pi <= hi + margin) return Interval::whole();
  return widen(std::tan(lo), std::tan(hi));
}
Interval ifloor(const Interval& a) { return Interval(std::floor(a.lo()), std::floor(a.hi())); }
Interval iceil(const Interval& a) { return Interval(std::ceil(a.lo()), std::ceil(a.hi())); }
Interval imin(const Interval& a, const Interval& b) {
  return Interval(std::min(a.lo(), b.lo()), std::min(a.hi(), b.hi()));
}
Interval imax(const Interval& a, const Interval& b) {
  return Interval(std::max(a.lo(), b.lo()), std::max(a.hi(), b.hi()));
}
Interval ihypot(const Interval& a, const Interval& b) { return sqrt(square(a) + square(b)); }

double dsqrt(double a) { return std::sqrt(a); }
double dsin(double a) { return std::sin(a); }
double dcos(double a) { return std::cos(a); }
double dexp(double a) { return std::exp(a); }
double dlog(double a) { return std::log(a); }
double dabs(double a) { return std::fabs(a); }
double dtan(double a) { return std::tan(a); }
double dfloor(double a) { return std::floor(a); }
double dceil(double a) { return std::ceil(a); }
double dmin(double a, double b) { return std::fmin(a, b); }
double dmax(double a, double b) { return std::fmax(a, b); }
double dhypot(double a, double b) { return std::hypot(a, b); }
// The slope of floor and ceil: 0 between jumps (and, in doubles, taken as 0 at one).
double step_slope(double) { return 0.0; }
// Which argument min or max takes: -1 the first, +1 the second, 0 either (intervals that overlap).
int choice(double a, double b, bool minimum) { return (minimum ? a <= b : a >= b) ? -1 : 1; }
double dsign(double a) { return a > 0 ? 1.0 : a < 0 ? -1.0 : 0.0; }
Interval dsqrt(const Interval& a) { return isqrt(a); }
Interval dsin(const Interval& a) { return isin(a); }
Interval dcos(const Interval& a) { return icos(a); }
Interval dexp(const Interval& a) { return iexp(a); }
Interval dlog(const Interval& a) { return ilog(a); }
Interval dabs(const Interval& a) { return abs(a); }
Interval dtan(const Interval& a) { return itan(a); }
Interval dfloor(const Interval& a) { return ifloor(a); }
Interval dceil(const Interval& a) { return iceil(a); }
Interval dmin(const Interval& a, const Interval& b) { return imin(a, b); }
Interval dmax(const Interval& a, const Interval& b) { return imax(a, b); }
Interval dhypot(const Interval& a, const Interval& b) { return ihypot(a, b); }
Interval step_slope(const Interval& a) {
  return std::floor(a.lo()) == std::floor(a.hi()) && std::ceil(a.lo()) == std::ceil(a.hi()) ? Interval(0.0)
                                                                                          : Interval::whole();
}
int choice(const Interval& a, const Interval& b, bool minimum) {
  if (minimum ? a.hi() < b.lo() : a.lo() > b.hi()) return -1;
  if (minimum ? b.hi() < a.lo() : b.lo() > a.hi()) return 1;
  return 0;
}
double hull_of(double a, double) { return a; }
Interval hull_of(const Interval& a, const Interval& b) { return hull(a, b); }
Interval dsign(const Interval& a) {
  if (a.lo() > 0) return Interval(1.0);
  if (a.hi() < 0) return Interval(-1.0);
  return Interval(-1.0, 1.0);  // (the derivative's hull where abs is not differentiable)
}

// BigInterval: MPFR's correctly rounded functions (<gq/kernel/big_interval.hpp>).
BigInterval from_constant(double v, const BigInterval&) { return BigInterval(v); }
BigInterval fpow(const BigInterval& a, const BigInterval& b) { return exp(b * log(a)); }
BigInterval dsqrt(const BigInterval& a) { return sqrt(a); }
BigInterval dsin(const BigInterval& a) { return sin(a); }
BigInterval dcos(const BigInterval& a) { return cos(a); }
BigInterval dexp(const BigInterval& a) { return exp(a); }
BigInterval dlog(const BigInterval& a) { return log(a); }
BigInterval dabs(const BigInterval& a) { return abs(a); }
BigInterval dtan(const BigInterval& a) { return tan(a); }
BigInterval dfloor(const BigInterval& a) { return floor(a); }
BigInterval dceil(const BigInterval& a) { return ceil(a); }
BigInterval dmin(const BigInterval& a, const BigInterval& b) { return min(a, b); }
BigInterval dmax(const BigInterval& a, const BigInterval& b) { return max(a, b); }
BigInterval dhypot(const BigInterval& a, const BigInterval& b) { return sqrt(square(a) + square(b)); }
BigInterval step_slope(const BigInterval& a) {
  const Interval f = floor(a).to_interval(), c = ceil(a).to_interval();
  return f.is_point() && c.is_point() ? BigInterval(0.0) : BigInterval::whole();
}
int choice(const BigInterval& a, const BigInterval& b, bool minimum) {
  if (minimum ? mpfr_less_p(a.hi(), b.lo()) != 0 : mpfr_greater_p(a.lo(), b.hi()) != 0) return -1;
  if (minimum ? mpfr_less_p(b.hi(), a.lo()) != 0 : mpfr_greater_p(b.lo(), a.hi()) != 0) return 1;
  return 0;
}
BigInterval hull_of(const BigInterval& a, const BigInterval& b) { return hull(a, b); }
BigInterval dsign(const BigInterval& a) {
  switch (a.sign()) {
    case UncertainSign::positive: return BigInterval(1.0);
    case UncertainSign::negative: return BigInterval(-1.0);
    default: return BigInterval(-1.0, 1.0);
  }
}
BigInterval pi_of(const BigInterval&) { return BigInterval::pi(); }
BigInterval e_of(const BigInterval&) { return BigInterval::e(); }

double pi_of(double) { return std::numbers::pi; }
double e_of(double) { return std::numbers::e; }
Interval pi_of(const Interval&) { return widen(std::numbers::pi, std::numbers::pi); }
Interval e_of(const Interval&) { return widen(std::numbers::e, std::numbers::e); }

// Up (detail/upward.hpp: the rounding mode is upward while these run): + - * / square sqrt abs min
// max with the hardware's upward rounding; the rest through gq::Interval's versions with rounding
// to nearest (the exact conversions keep the enclosures).
using detail::Up;
Up from_constant(double v, const Up&) { return Up(v); }
Up ipow(const Up& a, int n) { return detail::power_by_squaring(a, n); }
using detail::in_nearest;
Up fpow(const Up& a, const Up& b) {
  const detail::RoundNearest nearest;
  return Up(fpow(a.interval(), b.interval()));
}
Up dsqrt(const Up& a) { return a.lo() < 0 ? Up::whole() : sqrt(a); }
Up dsin(const Up& a) { return in_nearest(isin, a); }
Up dcos(const Up& a) { return in_nearest(icos, a); }
Up dexp(const Up& a) { return in_nearest(iexp, a); }
Up dlog(const Up& a) { return in_nearest(ilog, a); }
Up dabs(const Up& a) { return abs(a); }
Up dtan(const Up& a) { return in_nearest(itan, a); }
Up dfloor(const Up& a) { return in_nearest(ifloor, a); }
Up dceil(const Up& a) { return in_nearest(iceil, a); }
Up dmin(const Up& a, const Up& b) { return min(a, b); }
Up dmax(const Up& a, const Up& b) { return max(a, b); }
Up dhypot(const Up& a, const Up& b) { return sqrt(square(a) + square(b)); }
Up step_slope(const Up& a) {
  const Interval s = step_slope(a.interval());  // (comparisons only: no rounding)
  return Up(s);
}
int choice(const Up& a, const Up& b, bool minimum) { return choice(a.interval(), b.interval(), minimum); }
Up hull_of(const Up& a, const Up& b) { return hull(a, b); }
Up dsign(const Up& a) { return Up(dsign(a.interval())); }
Up pi_of(const Up&) { return Up(pi_of(Interval())); }
Up e_of(const Up&) { return Up(e_of(Interval())); }

// Forward-mode dual numbers over T: a value and its three partial derivatives.
template <class T>
struct Dual {
  T v;
  T d[3];
};

template <class T>
Dual<T> make(T v, T d0, T d1, T d2) {
  return {v, {d0, d1, d2}};
}

// The evaluator, over T in {double, Interval} (plain) and Dual<T>.
template <class T>
T apply(Kind k, const T& a, const T& b, double number) {
  switch (k) {
    case Kind::add: return a + b;
    case Kind::sub: return a - b;
    case Kind::mul: return a * b;
    case Kind::div: return a / b;
    case Kind::neg: return T(0.0) - a;
    case Kind::ipow: return ipow(a, static_cast<int>(number));
    case Kind::pow: return fpow(a, b);
    case Kind::sqrt: return dsqrt(a);
    case Kind::sin: return dsin(a);
    case Kind::cos: return dcos(a);
    case Kind::exp: return dexp(a);
    case Kind::log: return dlog(a);
    case Kind::abs: return dabs(a);
    case Kind::tan: return dtan(a);
    case Kind::floor: return dfloor(a);
    case Kind::ceil: return dceil(a);
    case Kind::min: return dmin(a, b);
    case Kind::max: return dmax(a, b);
    case Kind::hypot: return dhypot(a, b);
    default: return a;
  }
}

template <class T>
Dual<T> apply(Kind k, const Dual<T>& a, const Dual<T>& b, double number) {
  Dual<T> r{};
  auto chain = [&](const T& value, const T& slope) {  // r = f(a), f'(a) = slope
    r.v = value;
    for (int i = 0; i < 3; ++i) r.d[i] = slope * a.d[i];
  };
  switch (k) {
    case Kind::add:
      r.v = a.v + b.v;
      for (int i = 0; i < 3; ++i) r.d[i] = a.d[i] + b.d[i];
      return r;
    case Kind::sub:
      r.v = a.v - b.v;
      for (int i = 0; i < 3; ++i) r.d[i] = a.d[i] - b.d[i];
      return r;
    case Kind::mul:
      r.v = a.v * b.v;
      for (int i = 0; i < 3; ++i) r.d[i] = a.d[i] * b.v + a.v * b.d[i];
      return r;
    case Kind::div:
      r.v = a.v / b.v;
      for (int i = 0; i < 3; ++i) r.d[i] = (a.d[i] - r.v * b.d[i]) / b.v;
      return r;
    case Kind::neg:
      r.v = T(0.0) - a.v;
      for (int i = 0; i < 3; ++i) r.d[i] = T(0.0) - a.d[i];
      return r;
    case Kind::ipow: {
      const int n = static_cast<int>(number);
      chain(ipow(a.v, n), n == 0 ? T(0.0) : T(static_cast<double>(n)) * ipow(a.v, n - 1));
      return r;
    }
    case Kind::pow: {
      // a^b = exp(b log a): d = a^b (b' log a + b a' / a).
      const T la = dlog(a.v);
      r.v = fpow(a.v, b.v);
      for (int i = 0; i < 3; ++i) r.d[i] = r.v * (b.d[i] * la + b.v * a.d[i] / a.v);
      return r;
    }
    case Kind::sqrt: {
      const T s = dsqrt(a.v);
      chain(s, T(1.0) / (T(2.0) * s));
      return r;
    }
    case Kind::sin: chain(dsin(a.v), dcos(a.v)); return r;
    case Kind::cos: chain(dcos(a.v), T(0.0) - dsin(a.v)); return r;
    case Kind::exp: {
      const T v = dexp(a.v);
      chain(v, v);
      return r;
    }
    case Kind::log: chain(dlog(a.v), T(1.0) / a.v); return r;
    case Kind::abs: chain(dabs(a.v), dsign(a.v)); return r;
    case Kind::tan: {
      const T t = dtan(a.v);
      chain(t, T(1.0) + t * t);
      return r;
    }
    case Kind::floor: chain(dfloor(a.v), step_slope(a.v)); return r;
    case Kind::ceil: chain(dceil(a.v), step_slope(a.v)); return r;
    case Kind::min:
    case Kind::max: {
      const bool minimum = k == Kind::min;
      r.v = minimum ? dmin(a.v, b.v) : dmax(a.v, b.v);
      const int c = choice(a.v, b.v, minimum);
      for (int i = 0; i < 3; ++i) r.d[i] = c < 0 ? a.d[i] : c > 0 ? b.d[i] : hull_of(a.d[i], b.d[i]);
      return r;
    }
    case Kind::hypot:
      r.v = dhypot(a.v, b.v);
      for (int i = 0; i < 3; ++i) r.d[i] = (a.v * a.d[i] + b.v * b.d[i]) / r.v;
      return r;
    default: return a;
  }
}

template <class T>
T leaf(Kind k, double number, const T vars[3]) {
  switch (k) {
    case Kind::x: return vars[0];
    case Kind::y: return vars[1];
    case Kind::z: return vars[2];
    case Kind::pi: return pi_of(vars[0]);
    case Kind::e: return e_of(vars[0]);
    default: return from_constant(number, vars[0]);
  }
}

template <class T>
Dual<T> leaf(Kind k, double number, const Dual<T> vars[3]) {
  switch (k) {
    case Kind::x: return vars[0];
    case Kind::y: return vars[1];
    case Kind::z: return vars[2];
    default: {
      const T zero(0.0);
      return make(leaf<T>(k, number, std::array<T, 3>{vars[0].v, vars[1].v, vars[2].v}.data()), zero, zero, zero);
    }
  }
}

bool is_leaf(Kind k) {
  return k == Kind::constant || k == Kind::pi || k == Kind::e || k == Kind::x || k == Kind::y || k == Kind::z;
}
bool is_unary(Kind k) {
  return k == Kind::neg || k == Kind::ipow || k == Kind::sqrt || k == Kind::sin || k == Kind::cos || k == Kind::tan ||
         k == Kind::exp || k == Kind::log || k == Kind::abs || k == Kind::floor || k == Kind::ceil;
}

template <class T>
T run_on(const std::vector<Op>& program, const T vars[3], T* stack) {
  std::size_t top = 0;  // the stack's size
  for (const Op& op : program) {
    if (is_leaf(op.kind)) {
      stack[top++] = leaf(op.kind, op.number, vars);
    } else if (is_unary(op.kind)) {
      stack[top - 1] = apply(op.kind, stack[top - 1], stack[top - 1], op.number);
    } else {
      --top;
      stack[top - 1] = apply(op.kind, stack[top - 1], stack[top], op.number);
    }
  }
  return stack[top - 1];
}

// The stack holds at most one value per operation: on the machine stack for the plain types and
// short programs (no allocation per evaluation: the mesher evaluates millions of times), else on
// the heap.
template <class T>
T run(const std::vector<Op>& program, const T vars[3]) {
  if constexpr (std::is_trivially_copyable_v<T>) {
    if (program.size() <= 64) {
      T stack[64];
      return run_on(program, vars, stack);
    }
  }
  std::vector<T> stack(program.size());
  return run_on(program, vars, stack.data());
}

}  // namespace

Expression Expression::parse(std::string_view text, std::string_view variables) {
  Expression e;
  e.text_ = std::string(text);
  e.program_ = Parser(text, variables).run();
  return e;
}

double Expression::value(const Point3& p) const {
  const double v[3] = {p.x, p.y, p.z};
  return run(program_, v);
}

Vector3 Expression::gradient(const Point3& p) const {
  const Dual<double> v[3] = {make(p.x, 1.0, 0.0, 0.0), make(p.y, 0.0, 1.0, 0.0), make(p.z, 0.0, 0.0, 1.0)};
  const Dual<double> r = run(program_, v);
  return {r.d[0], r.d[1], r.d[2]};
}

double Expression::value_and_gradient(const Point3& p, Vector3& g) const {
  const Dual<double> v[3] = {make(p.x, 1.0, 0.0, 0.0), make(p.y, 0.0, 1.0, 0.0), make(p.z, 0.0, 0.0, 1.0)};
  const Dual<double> r = run(program_, v);
  g = {r.d[0], r.d[1], r.d[2]};
  return r.v;
}

Interval Expression::value(const IntervalBox3& b) const {
  const Interval v[3] = {b.x, b.y, b.z};
  return run(program_, v);
}

std::array<Interval, 3> Expression::gradient(const IntervalBox3& b) const {
  const Interval one(1.0), zero(0.0);
  const Dual<Interval> v[3] = {make(b.x, one, zero, zero), make(b.y, zero, one, zero), make(b.z, zero, zero, one)};
  const Dual<Interval> r = run(program_, v);
  return {r.d[0], r.d[1], r.d[2]};
}

BigInterval Expression::value(const BigIntervalBox3& b) const {
  const BigInterval v[3] = {b.x, b.y, b.z};
  return run(program_, v);
}

std::array<BigInterval, 3> Expression::gradient(const BigIntervalBox3& b) const {
  const BigInterval one(1.0), zero(0.0);
  const Dual<BigInterval> v[3] = {make(b.x, one, zero, zero), make(b.y, zero, one, zero), make(b.z, zero, zero, one)};
  const Dual<BigInterval> r = run(program_, v);
  return {r.d[0], r.d[1], r.d[2]};
}

namespace {

// The surface of an expression: every evaluation the solvers use, the fast path's included.
class ExpressionSurface final : public ImplicitSurface, public detail::UpwardSurface {
 public:
  explicit ExpressionSurface(Expression f) : f_(std::move(f)), name_("implicit(\"" + f_.text() + "\")") {}
  double value(const Point3& p) const override { return f_.value(p); }
  Vector3 gradient(const Point3& p) const override { return f_.gradient(p); }
  double value_and_gradient(const Point3& p, Vector3& g) const override { return f_.value_and_gradient(p, g); }
  Interval value(const IntervalBox3& b) const override { return f_.value(b); }
  std::array<Interval, 3> gradient(const IntervalBox3& b) const override { return f_.gradient(b); }
  bool has_big_enclosures() const override { return true; }
  BigInterval value(const BigIntervalBox3& b) const override { return f_.value(b); }
  std::array<BigInterval, 3> gradient(const BigIntervalBox3& b) const override { return f_.gradient(b); }
  const detail::UpwardSurface* upward() const noexcept override { return this; }
  Up up_value(const IBox3<Up>& b) const override {
    const Up v[3] = {b.x, b.y, b.z};
    return run(f_.program(), v);
  }
  std::array<Up, 3> up_gradient(const IBox3<Up>& b) const override {
    const Up one(1.0), zero(0.0);
    const Dual<Up> v[3] = {make(b.x, one, zero, zero), make(b.y, zero, one, zero), make(b.z, zero, zero, one)};
    const Dual<Up> r = run(f_.program(), v);
    return {r.d[0], r.d[1], r.d[2]};
  }
  std::string describe() const override { return name_; }

 private:
  Expression f_;
  std::string name_;
};

}  // namespace

std::shared_ptr<const ImplicitSurface> expression_surface(std::string_view text) {
  return std::make_shared<ExpressionSurface>(Expression::parse(text));
}

}  // namespace gq
