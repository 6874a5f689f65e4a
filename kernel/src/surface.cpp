// Implicit surfaces and the certified surface circumcenter (<gq/kernel/surface.hpp>).
//
// The proof. With o and n enclosed in boxes Io and In (from the exact points, outward rounded),
// let G(U) enclose F(o + u n) and D(U) enclose d/du F(o + u n) = grad F(o + u n) . n for every u in
// the interval U and every o in Io, n in In. For each such (o, n):
//   - 0 not in G(U): no root in U;
//   - 0 not in D(U): g is strictly monotone on U, so at most one root;
//   - interval Newton N = m - G(m) / D(U) inside U (m a double in U): exactly one root in U, and
//     it lies in N (mean value theorem).
// So the exact center (exact o and n) lies in the box Io + N In, and the returned bound is the
// distance from the returned point to that box's farthest corner, rounded up. Roots beyond the
// range |u| |n| <= range_factor R are not looked for.
//
// Compiled with -ffp-contract=off like the rest of the kernel: the interval operations are
// correctly outward rounded only if every double operation is rounded once.
#include <gq/kernel/surface.hpp>

#include <gq/kernel/error.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "detail/formulas.hpp"

namespace gq {

namespace {

using detail::norm_up;
using detail::Vec3;

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw Error(what);
}

class Sphere final : public ImplicitSurface {
 public:
  Sphere(double r, const Point3& c) : r_(r), c_(c) {}
  double value(const Point3& p) const override {
    const double x = p.x - c_.x, y = p.y - c_.y, z = p.z - c_.z;
    return x * x + y * y + z * z - r_ * r_;
  }
  Vector3 gradient(const Point3& p) const override { return {2 * (p.x - c_.x), 2 * (p.y - c_.y), 2 * (p.z - c_.z)}; }
  Interval value(const IntervalBox3& b) const override {
    return square(b.x - c_.x) + square(b.y - c_.y) + square(b.z - c_.z) - Interval(r_) * Interval(r_);
  }
  std::array<Interval, 3> gradient(const IntervalBox3& b) const override {
    return {Interval(2.0) * (b.x - c_.x), Interval(2.0) * (b.y - c_.y), Interval(2.0) * (b.z - c_.z)};
  }
  std::string describe() const override { return "sphere(" + number(r_) + ")"; }

 private:
  double r_;
  Point3 c_;
};

class Ellipsoid final : public ImplicitSurface {
 public:
  Ellipsoid(double a, double b, double c) : a_(a), b_(b), c_(c) {}
  double value(const Point3& p) const override {
    const double x = p.x / a_, y = p.y / b_, z = p.z / c_;
    return x * x + y * y + z * z - 1;
  }
  Vector3 gradient(const Point3& p) const override {
    return {2 * p.x / (a_ * a_), 2 * p.y / (b_ * b_), 2 * p.z / (c_ * c_)};
  }
  Interval value(const IntervalBox3& b) const override {
    return square(b.x / a_) + square(b.y / b_) + square(b.z / c_) - Interval(1.0);
  }
  std::array<Interval, 3> gradient(const IntervalBox3& b) const override {
    const Interval two(2.0);
    return {two * b.x / square(Interval(a_)), two * b.y / square(Interval(b_)), two * b.z / square(Interval(c_))};
  }
  std::string describe() const override { return "ellipsoid(" + number(a_) + "," + number(b_) + "," + number(c_) + ")"; }

 private:
  double a_, b_, c_;
};

class Torus final : public ImplicitSurface {
 public:
  Torus(double big, double small) : big_(big), small_(small) {}
  double value(const Point3& p) const override {
    const double s = p.x * p.x + p.y * p.y + p.z * p.z + big_ * big_ - small_ * small_;
    return s * s - 4 * big_ * big_ * (p.x * p.x + p.y * p.y);
  }
  Vector3 gradient(const Point3& p) const override {
    const double s = p.x * p.x + p.y * p.y + p.z * p.z + big_ * big_ - small_ * small_;
    const double r2 = 8 * big_ * big_;
    return {4 * s * p.x - r2 * p.x, 4 * s * p.y - r2 * p.y, 4 * s * p.z};
  }
  Interval value(const IntervalBox3& b) const override {
    const Interval xy = square(b.x) + square(b.y);
    const Interval s = xy + square(b.z) + square(Interval(big_)) - square(Interval(small_));
    return square(s) - Interval(4.0) * square(Interval(big_)) * xy;
  }
  std::array<Interval, 3> gradient(const IntervalBox3& b) const override {
    const Interval s = square(b.x) + square(b.y) + square(b.z) + square(Interval(big_)) - square(Interval(small_));
    const Interval k = Interval(4.0) * s - Interval(8.0) * square(Interval(big_));
    return {k * b.x, k * b.y, Interval(4.0) * s * b.z};
  }
  std::string describe() const override { return "torus(" + number(big_) + "," + number(small_) + ")"; }

 private:
  double big_, small_;
};

class Callables final : public ImplicitSurface {
 public:
  explicit Callables(ImplicitCallables f) : f_(std::move(f)) {}
  double value(const Point3& p) const override { return f_.value(p); }
  Vector3 gradient(const Point3& p) const override { return f_.gradient(p); }
  Interval value(const IntervalBox3& b) const override { return f_.value_box(b); }
  std::array<Interval, 3> gradient(const IntervalBox3& b) const override { return f_.gradient_box(b); }
  std::string describe() const override { return f_.name; }

 private:
  ImplicitCallables f_;
};

// The line of centers, enclosed: o and n as interval boxes, and in doubles.
struct CenterLine {
  Vec3<Interval> io{}, in{};
  Point3 o{};
  Vector3 n{};
  double radius = 0.0;  // the circumradius in space (approximate)
};

CenterLine center_line(const Triangle3& t) {
  const Point3 &a = t.a, &b = t.b, &c = t.c;
  require(is_finite(a) && is_finite(b) && is_finite(c), "surface_circumcenter: a vertex is not finite");
  CenterLine l;
  const Vec3<Interval> ib{Interval(b.x) - a.x, Interval(b.y) - a.y, Interval(b.z) - a.z};
  const Vec3<Interval> ic{Interval(c.x) - a.x, Interval(c.y) - a.y, Interval(c.z) - a.z};
  Interval iden;
  const Vec3<Interval> iu = detail::circumcenter_offset(ib, ic, iden);
  require(iden.sign() == UncertainSign::positive,
          "surface_circumcenter: the triangle is degenerate (or too flat for double intervals)");
  l.io = {Interval(a.x) + iu.x, Interval(a.y) + iu.y, Interval(a.z) + iu.z};
  l.in = detail::cross(ib, ic);
  const Vec3<double> db{b.x - a.x, b.y - a.y, b.z - a.z}, dc{c.x - a.x, c.y - a.y, c.z - a.z};
  double den = 0;
  const Vec3<double> u = detail::circumcenter_offset(db, dc, den);
  l.o = {a.x + u.x, a.y + u.y, a.z + u.z};
  const Vec3<double> n = detail::cross(db, dc);
  l.n = {n.x, n.y, n.z};
  l.radius = std::hypot(u.x, u.y, u.z);
  require(is_finite(l.o) && std::isfinite(l.n.x) && std::isfinite(l.n.y) && std::isfinite(l.n.z) &&
              std::isfinite(l.radius),
          "surface_circumcenter: the triangle is too large or too flat for doubles");
  return l;
}

// The box o + u n over the interval u.
IntervalBox3 along(const CenterLine& l, const Interval& u) {
  return {l.io.x + u * l.in.x, l.io.y + u * l.in.y, l.io.z + u * l.in.z};
}

Interval g_of(const ImplicitSurface& s, const CenterLine& l, const Interval& u) { return s.value(along(l, u)); }

Interval dg_of(const ImplicitSurface& s, const CenterLine& l, const Interval& u) {
  const std::array<Interval, 3> gr = s.gradient(along(l, u));
  return gr[0] * l.in.x + gr[1] * l.in.y + gr[2] * l.in.z;
}

bool contains_zero(const Interval& x) { return !(x.lo() > 0.0 || x.hi() < 0.0); }

bool strictly_inside(const Interval& inner, const Interval& outer) {
  return outer.lo() < inner.lo() && inner.hi() < outer.hi();
}

// The intersection of two intervals (nullopt: empty).
std::optional<Interval> meet(const Interval& a, const Interval& b) {
  const double lo = std::max(a.lo(), b.lo()), hi = std::min(a.hi(), b.hi());
  if (!(lo <= hi)) return std::nullopt;
  return Interval(lo, hi);
}

// One interval Newton step on u (m its midpoint, a double inside it).
Interval newton_step(const ImplicitSurface& s, const CenterLine& l, const Interval& u) {
  double m = u.lo() / 2 + u.hi() / 2;
  if (!(m >= u.lo() && m <= u.hi())) m = u.lo();
  const Interval d = dg_of(s, l, u);
  if (contains_zero(d)) return Interval::whole();
  return Interval(m) - g_of(s, l, Interval(m)) / d;
}

enum class Piece { none, one, unknown };

// What interval Newton proves about u: no root, exactly one (its enclosure in `root`), or unknown.
Piece classify(const ImplicitSurface& s, const CenterLine& l, Interval u, Interval& root) {
  if (!contains_zero(g_of(s, l, u))) return Piece::none;
  for (int k = 0; k < 8; ++k) {
    const Interval n = newton_step(s, l, u);
    if (n.lo() == -std::numeric_limits<double>::infinity() && n.hi() == std::numeric_limits<double>::infinity())
      return Piece::unknown;
    if (strictly_inside(n, u)) {
      // Proven; a few more steps tighten the enclosure (each stays proven: it is inside the last).
      root = n;
      for (int j = 0; j < 4; ++j) {
        const std::optional<Interval> both = meet(newton_step(s, l, root), root);
        if (!both || !(both->width() < root.width())) break;
        root = *both;
      }
      return Piece::one;
    }
    const std::optional<Interval> both = meet(n, u);
    if (!both) return Piece::none;
    if (!(both->width() < u.width())) return Piece::unknown;
    u = *both;
  }
  return Piece::unknown;
}

}  // namespace

std::shared_ptr<const ImplicitSurface> sphere_surface(double r, const Point3& center) {
  require(r > 0 && std::isfinite(r) && is_finite(center), "sphere: the radius must be positive and finite");
  return std::make_shared<Sphere>(r, center);
}

std::shared_ptr<const ImplicitSurface> ellipsoid_surface(double a, double b, double c) {
  require(a > 0 && b > 0 && c > 0 && std::isfinite(a) && std::isfinite(b) && std::isfinite(c),
          "ellipsoid: the semi-axes must be positive and finite");
  return std::make_shared<Ellipsoid>(a, b, c);
}

std::shared_ptr<const ImplicitSurface> torus_surface(double R, double r) {
  require(R > r && r > 0 && std::isfinite(R), "torus: the radii must satisfy R > r > 0 and be finite");
  return std::make_shared<Torus>(R, r);
}

std::shared_ptr<const ImplicitSurface> implicit_surface(ImplicitCallables f) {
  require(f.value && f.gradient && f.value_box && f.gradient_box, "implicit_surface: every callable must be given");
  return std::make_shared<Callables>(std::move(f));
}

const char* to_string(CenterStatus s) noexcept {
  switch (s) {
    case CenterStatus::certified: return "certified";
    case CenterStatus::no_root: return "no root in range";
    case CenterStatus::several_roots: return "several roots in range";
    case CenterStatus::uncertain: return "uncertain";
  }
  return "?";
}

SurfaceCenter surface_circumcenter(const ImplicitSurface& s, const Triangle3& t, double range_factor) {
  require(range_factor > 0 && std::isfinite(range_factor), "surface_circumcenter: range_factor must be positive");
  const CenterLine l = center_line(t);
  SurfaceCenter out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.point = {nan, nan, nan};
  out.bound = std::numeric_limits<double>::infinity();
  const double nlen = std::hypot(l.n.x, l.n.y, l.n.z);
  const double reach = next_up(next_up(range_factor * l.radius) / nlen);
  require(std::isfinite(reach) && reach > 0, "surface_circumcenter: the triangle is too flat for doubles");
  const Interval range(-reach, reach);

  // Newton in doubles from the triangle's plane.
  double u = 0.0;
  for (int k = 0; k < 60; ++k) {
    const Point3 p = l.o + u * l.n;
    const Vector3 gr = s.gradient(p);
    const double d = dot(gr, l.n);
    const double step = s.value(p) / d;
    if (!std::isfinite(step)) break;
    u -= step;
    ++out.iterations;
    if (std::fabs(step) <= 0x1p-50 * std::max(std::fabs(u), 0x1p-30 * reach)) break;
  }

  // The roots in range: pieces of the range, each proven empty, proven to hold one root, or split.
  std::vector<Interval> roots, todo;
  bool undecided = false;
  const Interval whole_d = dg_of(s, l, range);
  if (!contains_zero(whole_d) && std::isfinite(u) && range.contains(u)) {
    // Monotone over the whole range: at most one root. Look for it next to Newton's point first.
    Interval root;
    double w = std::max(std::fabs(u) * 0x1p-40, reach * 0x1p-45);
    for (int k = 0; k < 12 && roots.empty(); ++k, w *= 64) {
      const std::optional<Interval> near = meet(Interval(u - w, u + w), range);
      if (near && classify(s, l, *near, root) == Piece::one) roots.push_back(root);
    }
    if (roots.empty()) todo.push_back(range);
  } else {
    todo.push_back(range);
  }
  for (std::size_t pieces = 0; !todo.empty() && roots.size() < 2; ++pieces) {
    const Interval piece = todo.back();
    todo.pop_back();
    if (pieces > 4000) {
      undecided = true;
      break;
    }
    // Each piece is examined widened by 1/64 of its width on both sides (within the range), so
    // that a root on a split point is inside some piece; a root found twice is merged below.
    const double pad = piece.width() / 64;
    const Interval wide(std::max(range.lo(), piece.lo() - pad), std::min(range.hi(), piece.hi() + pad));
    Interval root;
    const Piece p = classify(s, l, wide, root);
    if (p == Piece::none) continue;
    if (p == Piece::one && !contains_zero(dg_of(s, l, wide))) {
      // The same root found from a neighbouring piece has an overlapping enclosure (and two
      // different roots cannot: each enclosure holds exactly one root of the monotone piece).
      bool known = false;
      for (Interval& r : roots)
        if (root.lo() <= r.hi() && r.lo() <= root.hi()) {
          r = Interval(std::max(r.lo(), root.lo()), std::min(r.hi(), root.hi()));  // both hold it
          known = true;
        }
      if (!known) roots.push_back(root);
      continue;
    }
    // Unknown (or one root found where others may remain): split, unless too narrow to split.
    const double mid = piece.lo() / 2 + piece.hi() / 2;
    if (!(mid > piece.lo() && mid < piece.hi()) || piece.width() <= reach * 0x1p-40) {
      undecided = true;
      continue;
    }
    todo.push_back(Interval(mid, piece.hi()));
    todo.push_back(Interval(piece.lo(), mid));
  }
  const std::vector<Interval>& distinct = roots;
  if (distinct.empty()) {
    out.status = undecided ? CenterStatus::uncertain : CenterStatus::no_root;
    return out;
  }
  if (undecided && distinct.size() < 2) {
    out.status = CenterStatus::uncertain;
    return out;
  }
  // The root nearest the triangle's plane.
  const Interval* best = &distinct.front();
  for (const Interval& r : distinct)
    if (std::min(std::fabs(r.lo()), std::fabs(r.hi())) < std::min(std::fabs(best->lo()), std::fabs(best->hi()))) best = &r;
  double m = best->lo() / 2 + best->hi() / 2;
  if (range.contains(u) && best->contains(u)) m = u;  // Newton's point, when it is in the proof's interval
  out.t = m;
  out.point = l.o + m * l.n;
  const IntervalBox3 box = along(l, *best);
  out.bound = norm_up(box.x.max_distance(out.point.x), box.y.max_distance(out.point.y), box.z.max_distance(out.point.z));
  out.status = distinct.size() >= 2 ? CenterStatus::several_roots : CenterStatus::certified;
  if (!std::isfinite(out.bound) || !is_finite(out.point)) {
    out.status = CenterStatus::uncertain;
    out.point = {nan, nan, nan};
    out.bound = std::numeric_limits<double>::infinity();
  }
  return out;
}

}  // namespace gq
