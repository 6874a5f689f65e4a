// Constructed points kept exactly, and the predicates on them.
//
// A segment-segment crossing has rational coordinates that doubles cannot hold. The CDT keeps such a
// point as an ExactPoint2 (its rational coordinates, an interval enclosure and the nearest double
// point) and asks orientation and incircle questions of it exactly, mixed freely with ordinary
// double points through PointRef2. Filtered: plain doubles go to <gq/predicates.hpp>; otherwise an
// interval evaluation, then exact rationals.
#pragma once

#include <gq/kernel/filtered.hpp>
#include <gq/kernel/geometry.hpp>
#include <gq/kernel/interval.hpp>
#include <gq/kernel/number_types.hpp>

namespace gq {

/// A point with exact rational coordinates.
class ExactPoint2 {
 public:
  /// The origin.
  ExactPoint2() = default;
  /// Exactly p. Pre: p finite (throws gq::Error otherwise).
  explicit ExactPoint2(const Point2& p);
  /// (x, y) exactly.
  ExactPoint2(Rational x, Rational y);

  const Rational& x() const noexcept { return x_; }
  const Rational& y() const noexcept { return y_; }
  /// The tightest double intervals containing x and y.
  const Interval& ix() const noexcept { return ix_; }
  const Interval& iy() const noexcept { return iy_; }
  /// The nearest double point (each coordinate rounded to nearest, ties to even).
  const Point2& rounded() const noexcept { return rounded_; }
  /// True when rounded() is the point itself.
  bool is_representable() const noexcept { return ix_.is_point() && iy_.is_point(); }

  friend bool operator==(const ExactPoint2& a, const ExactPoint2& b) { return a.x_ == b.x_ && a.y_ == b.y_; }

 private:
  void refresh();
  Rational x_, y_;
  Interval ix_, iy_;
  Point2 rounded_;
};

/// Either a double point or an exact one, by reference (the referenced point must outlive it).
class PointRef2 {
 public:
  PointRef2(const Point2& p) noexcept : plain_(&p) {}         // NOLINT: implicit on purpose
  PointRef2(const ExactPoint2& p) noexcept : exact_(&p) {}    // NOLINT: implicit on purpose

  bool is_exact() const noexcept { return exact_ != nullptr; }
  /// Pre: !is_exact().
  const Point2& plain() const noexcept { return *plain_; }
  /// Pre: is_exact().
  const ExactPoint2& exact() const noexcept { return *exact_; }
  Interval ix() const noexcept { return exact_ ? exact_->ix() : Interval(plain_->x); }
  Interval iy() const noexcept { return exact_ ? exact_->iy() : Interval(plain_->y); }
  Rational rx() const { return exact_ ? exact_->x() : Rational(plain_->x); }
  Rational ry() const { return exact_ ? exact_->y() : Rational(plain_->y); }
  /// The double point (rounded for exact points).
  Point2 approx() const noexcept { return exact_ ? exact_->rounded() : *plain_; }

 private:
  const Point2* plain_ = nullptr;
  const ExactPoint2* exact_ = nullptr;
};

namespace counters {
extern StageCounters orient2d_constructed, incircle_constructed;
}

/// Exact orientation of three points, any of them constructed (same signs as orientation()).
Sign orientation(PointRef2 a, PointRef2 b, PointRef2 c);

/// Exact in-circle test, any of the points constructed (same signs as incircle()).
Sign incircle(PointRef2 a, PointRef2 b, PointRef2 c, PointRef2 d);

}  // namespace gq
