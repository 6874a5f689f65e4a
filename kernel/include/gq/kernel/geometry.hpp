// The kernel's value types over doubles: points, vectors, segments, triangles and bounding boxes.
//
// These are plain aggregates: no invariants beyond what each comment says, trivially copyable, laid
// out as their coordinates (a Point2 is two doubles, so an array of them is an array of x, y pairs
// that the predicates of <gq/predicates.hpp> read directly through data()). Arithmetic on them is
// ordinary rounded double arithmetic; exact questions go through <gq/kernel/predicates.hpp>.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

namespace gq {

/// A displacement in the plane.
struct Vector2 {
  double x = 0.0, y = 0.0;
  friend constexpr bool operator==(const Vector2&, const Vector2&) = default;
};

/// A location in the plane. data() points to {x, y}.
struct Point2 {
  double x = 0.0, y = 0.0;
  const double* data() const noexcept { return &x; }
  friend constexpr bool operator==(const Point2&, const Point2&) = default;
};

/// A displacement in space.
struct Vector3 {
  double x = 0.0, y = 0.0, z = 0.0;
  friend constexpr bool operator==(const Vector3&, const Vector3&) = default;
};

/// A location in space. data() points to {x, y, z}.
struct Point3 {
  double x = 0.0, y = 0.0, z = 0.0;
  const double* data() const noexcept { return &x; }
  friend constexpr bool operator==(const Point3&, const Point3&) = default;
};

static_assert(sizeof(Point2) == 2 * sizeof(double) && sizeof(Point3) == 3 * sizeof(double),
              "points must be laid out as their coordinates");

// Rounded arithmetic (each result is the double nearest to the exact one, coordinatewise).
constexpr Vector2 operator-(const Point2& a, const Point2& b) noexcept { return {a.x - b.x, a.y - b.y}; }
constexpr Point2 operator+(const Point2& a, const Vector2& v) noexcept { return {a.x + v.x, a.y + v.y}; }
constexpr Vector2 operator*(double s, const Vector2& v) noexcept { return {s * v.x, s * v.y}; }
constexpr Vector2 operator+(const Vector2& a, const Vector2& b) noexcept { return {a.x + b.x, a.y + b.y}; }
constexpr Vector3 operator-(const Point3& a, const Point3& b) noexcept { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
constexpr Point3 operator+(const Point3& a, const Vector3& v) noexcept { return {a.x + v.x, a.y + v.y, a.z + v.z}; }
constexpr Vector3 operator*(double s, const Vector3& v) noexcept { return {s * v.x, s * v.y, s * v.z}; }
constexpr Vector3 operator+(const Vector3& a, const Vector3& b) noexcept { return {a.x + b.x, a.y + b.y, a.z + b.z}; }

/// Rounded dot products, cross products and lengths (approximations; see predicates.hpp for exact
/// comparisons).
constexpr double dot(const Vector2& a, const Vector2& b) noexcept { return a.x * b.x + a.y * b.y; }
constexpr double cross(const Vector2& a, const Vector2& b) noexcept { return a.x * b.y - a.y * b.x; }
constexpr double dot(const Vector3& a, const Vector3& b) noexcept { return a.x * b.x + a.y * b.y + a.z * b.z; }
constexpr Vector3 cross(const Vector3& a, const Vector3& b) noexcept {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline double length(const Vector2& v) noexcept { return std::hypot(v.x, v.y); }
inline double length(const Vector3& v) noexcept { return std::hypot(v.x, v.y, v.z); }

/// True when every coordinate is finite (no NaN, no Inf).
inline bool is_finite(const Point2& p) noexcept { return std::isfinite(p.x) && std::isfinite(p.y); }
inline bool is_finite(const Point3& p) noexcept {
  return std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(p.z);
}

/// The closed segment from a to b (a == b is allowed: a degenerate segment, i.e. a point).
struct Segment2 {
  Point2 a, b;
  friend constexpr bool operator==(const Segment2&, const Segment2&) = default;
};

/// A triangle a, b, c in the plane (any orientation; degenerate ones allowed).
struct Triangle2 {
  Point2 a, b, c;
  friend constexpr bool operator==(const Triangle2&, const Triangle2&) = default;
};

/// A triangle a, b, c in space.
struct Triangle3 {
  Point3 a, b, c;
  friend constexpr bool operator==(const Triangle3&, const Triangle3&) = default;
};

/// An axis-aligned closed box. Default-constructed, it is empty (lo > hi), and extend() grows it.
struct Box2 {
  Point2 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  Point2 hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};

  bool empty() const noexcept { return !(lo.x <= hi.x && lo.y <= hi.y); }
  void extend(const Point2& p) noexcept {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  void extend(const Box2& b) noexcept {
    if (b.empty()) return;
    extend(b.lo);
    extend(b.hi);
  }
  /// Closed containment (exact: comparisons of doubles are exact).
  bool contains(const Point2& p) const noexcept { return lo.x <= p.x && p.x <= hi.x && lo.y <= p.y && p.y <= hi.y; }
  /// Closed overlap.
  bool overlaps(const Box2& b) const noexcept {
    return lo.x <= b.hi.x && b.lo.x <= hi.x && lo.y <= b.hi.y && b.lo.y <= hi.y;
  }
};

/// An axis-aligned closed box in space; empty when default-constructed.
struct Box3 {
  Point3 lo{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity()};
  Point3 hi{-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
            -std::numeric_limits<double>::infinity()};

  bool empty() const noexcept { return !(lo.x <= hi.x && lo.y <= hi.y && lo.z <= hi.z); }
  void extend(const Point3& p) noexcept {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  void extend(const Box3& b) noexcept {
    if (b.empty()) return;
    extend(b.lo);
    extend(b.hi);
  }
  bool contains(const Point3& p) const noexcept {
    return lo.x <= p.x && p.x <= hi.x && lo.y <= p.y && p.y <= hi.y && lo.z <= p.z && p.z <= hi.z;
  }
  bool overlaps(const Box3& b) const noexcept {
    return lo.x <= b.hi.x && b.lo.x <= hi.x && lo.y <= b.hi.y && b.lo.y <= hi.y && lo.z <= b.hi.z && b.lo.z <= hi.z;
  }
};

inline Box2 bounding_box(const Segment2& s) noexcept {
  Box2 b;
  b.extend(s.a);
  b.extend(s.b);
  return b;
}
inline Box2 bounding_box(const Triangle2& t) noexcept {
  Box2 b;
  b.extend(t.a);
  b.extend(t.b);
  b.extend(t.c);
  return b;
}
inline Box3 bounding_box(const Triangle3& t) noexcept {
  Box3 b;
  b.extend(t.a);
  b.extend(t.b);
  b.extend(t.c);
  return b;
}

}  // namespace gq
