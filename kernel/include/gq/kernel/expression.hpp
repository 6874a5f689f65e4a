// Functions of x, y and z written as text ("x^2 + y^2 + z^2 - 1"), evaluated by the library itself
// in doubles, in outward-rounded intervals, and with their gradients (forward differentiation),
// so that an implicit surface given as text gets the same certified treatment as a built-in one.
//
// Grammar (whitespace is ignored):
//   sum     = product { ("+" | "-") product }
//   product = unary { ("*" | "/") unary }
//   unary   = ("-" | "+") unary | power
//   power   = atom [ "^" unary ]          (right-associative: 2^3^2 = 2^9)
//   atom    = number | "x" | "y" | "z" | "pi" | "e" | name1 "(" sum ")" | name2 "(" sum "," sum ")"
//             | "(" sum ")"
//   name1   = sqrt | sin | cos | tan | exp | log | abs | floor | ceil
//   name2   = min | max | pow | hypot
// Numbers are decimal (1, 0.5, 2e-3) or hexadecimal floats (0x1p-3), taken exactly when they are
// doubles (a decimal is rounded to the nearest double, and the interval evaluation encloses that
// double, not the decimal). pi and e are enclosed by the two doubles around them. A power with an
// integer constant exponent (x^2, x^-2, x^(-2), pow(x, 2)) is repeated multiplication (exact signs
// for any base); any other exponent is std::pow in doubles and exp(b log a) in intervals, defined
// for a > 0.
//
// The interval versions of sqrt, exp, log, sin, cos and tan take the C library's result widened by one
// ulp on each side. That is sound when the library is off by less than one ulp, which glibc
// documents for these functions on x86_64 (its manual's table of known maximal errors). Where a
// function is undefined on part of an interval (sqrt or log of a negative number, a division by an
// interval holding 0, tan across a pole), the enclosure is the whole line, so no proof can rest on
// it; likewise the derivative of floor and ceil across a jump.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <gq/kernel/geometry.hpp>
#include <gq/kernel/interval.hpp>
#include <gq/kernel/surface.hpp>

namespace gq {

/// A parsed function of x, y, z.
class Expression {
 public:
  /// Parses `text`, whose variables may be those in `variables` (a subset of "xyz"). Throws
  /// gq::Error naming the position (1-based) and what was expected.
  static Expression parse(std::string_view text, std::string_view variables = "xyz");

  double value(const Point3& p) const;
  /// The gradient by forward differentiation (exact derivative rules, rounded arithmetic).
  Vector3 gradient(const Point3& p) const;
  /// The value and the gradient from one pass (the gradient's forward differentiation carries the
  /// value).
  double value_and_gradient(const Point3& p, Vector3& g) const;
  /// Enclosures over a box: every value of the function (of its gradient) at a point of the box.
  Interval value(const IntervalBox3& b) const;
  std::array<Interval, 3> gradient(const IntervalBox3& b) const;
  /// The same in MPFR intervals at the working precision (BigInterval::Precision); here sqrt, exp,
  /// log, sin, cos and tan are MPFR's, correctly rounded, so no libm assumption is involved.
  BigInterval value(const BigIntervalBox3& b) const;
  std::array<BigInterval, 3> gradient(const BigIntervalBox3& b) const;

  /// The text it was parsed from.
  const std::string& text() const noexcept { return text_; }

  /// One step of the program (public for the evaluators; not part of the API's promises).
  struct Op {
    enum class Kind : std::uint8_t {
      constant, pi, e, x, y, z, add, sub, mul, div, neg, ipow, pow, sqrt, sin, cos, tan, exp, log, abs, floor, ceil,
      min, max, hypot
    };
    Kind kind;
    double number = 0;  // constant; ipow: the exponent
  };
  /// The postfix program (public for the evaluators; not part of the API's promises).
  const std::vector<Op>& program() const noexcept { return program_; }

 private:
  std::string text_;
  std::vector<Op> program_;  // postfix
};

/// The implicit surface F = 0 for F given as text (Expression::parse's grammar).
std::shared_ptr<const ImplicitSurface> expression_surface(std::string_view text);

}  // namespace gq
