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
#include <gq/kernel/predicates.hpp>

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

// The built-in surfaces' enclosures are written once over the interval type I (Interval or
// BigInterval).
class Sphere final : public ImplicitSurface {
 public:
  Sphere(double r, const Point3& c) : r_(r), c_(c) {}
  double value(const Point3& p) const override {
    const double x = p.x - c_.x, y = p.y - c_.y, z = p.z - c_.z;
    return x * x + y * y + z * z - r_ * r_;
  }
  Vector3 gradient(const Point3& p) const override { return {2 * (p.x - c_.x), 2 * (p.y - c_.y), 2 * (p.z - c_.z)}; }
  Interval value(const IntervalBox3& b) const override { return value_of(b); }
  std::array<Interval, 3> gradient(const IntervalBox3& b) const override { return gradient_of(b); }
  bool has_big_enclosures() const override { return true; }
  BigInterval value(const BigIntervalBox3& b) const override { return value_of(b); }
  std::array<BigInterval, 3> gradient(const BigIntervalBox3& b) const override { return gradient_of(b); }
  std::string describe() const override { return "sphere(" + number(r_) + ")"; }

 private:
  template <class I>
  I value_of(const IBox3<I>& b) const {
    return square(b.x - I(c_.x)) + square(b.y - I(c_.y)) + square(b.z - I(c_.z)) - I(r_) * I(r_);
  }
  template <class I>
  std::array<I, 3> gradient_of(const IBox3<I>& b) const {
    return {I(2.0) * (b.x - I(c_.x)), I(2.0) * (b.y - I(c_.y)), I(2.0) * (b.z - I(c_.z))};
  }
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
  Interval value(const IntervalBox3& b) const override { return value_of(b); }
  std::array<Interval, 3> gradient(const IntervalBox3& b) const override { return gradient_of(b); }
  bool has_big_enclosures() const override { return true; }
  BigInterval value(const BigIntervalBox3& b) const override { return value_of(b); }
  std::array<BigInterval, 3> gradient(const BigIntervalBox3& b) const override { return gradient_of(b); }
  std::string describe() const override { return "ellipsoid(" + number(a_) + "," + number(b_) + "," + number(c_) + ")"; }

 private:
  template <class I>
  I value_of(const IBox3<I>& b) const {
    return square(b.x / I(a_)) + square(b.y / I(b_)) + square(b.z / I(c_)) - I(1.0);
  }
  template <class I>
  std::array<I, 3> gradient_of(const IBox3<I>& b) const {
    const I two(2.0);
    return {two * b.x / square(I(a_)), two * b.y / square(I(b_)), two * b.z / square(I(c_))};
  }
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
  Interval value(const IntervalBox3& b) const override { return value_of(b); }
  std::array<Interval, 3> gradient(const IntervalBox3& b) const override { return gradient_of(b); }
  bool has_big_enclosures() const override { return true; }
  BigInterval value(const BigIntervalBox3& b) const override { return value_of(b); }
  std::array<BigInterval, 3> gradient(const BigIntervalBox3& b) const override { return gradient_of(b); }
  std::string describe() const override { return "torus(" + number(big_) + "," + number(small_) + ")"; }

 private:
  template <class I>
  I value_of(const IBox3<I>& b) const {
    const I xy = square(b.x) + square(b.y);
    const I s = xy + square(b.z) + square(I(big_)) - square(I(small_));
    return square(s) - I(4.0) * square(I(big_)) * xy;
  }
  template <class I>
  std::array<I, 3> gradient_of(const IBox3<I>& b) const {
    const I s = square(b.x) + square(b.y) + square(b.z) + square(I(big_)) - square(I(small_));
    const I k = I(4.0) * s - I(8.0) * square(I(big_));
    return {k * b.x, k * b.y, I(4.0) * s * b.z};
  }
  double big_, small_;
};

class Callables final : public ImplicitSurface {
 public:
  explicit Callables(ImplicitCallables f) : f_(std::move(f)) {}
  double value(const Point3& p) const override { return f_.value(p); }
  Vector3 gradient(const Point3& p) const override { return f_.gradient(p); }
  Interval value(const IntervalBox3& b) const override { return f_.value_box(b); }
  std::array<Interval, 3> gradient(const IntervalBox3& b) const override { return f_.gradient_box(b); }
  bool has_big_enclosures() const override { return f_.value_big && f_.gradient_big; }
  BigInterval value(const BigIntervalBox3& b) const override {
    if (!f_.value_big) return ImplicitSurface::value(b);
    return f_.value_big(b);
  }
  std::array<BigInterval, 3> gradient(const BigIntervalBox3& b) const override {
    if (!f_.gradient_big) return ImplicitSurface::gradient(b);
    return f_.gradient_big(b);
  }
  std::string describe() const override { return f_.name; }

 private:
  ImplicitCallables f_;
};

// --- The interval types' common face -------------------------------------------------------------

bool zero_in(const Interval& x) { return !(x.lo() > 0.0 || x.hi() < 0.0); }
bool zero_in(const BigInterval& x) { return x.contains_zero(); }
bool inside(const Interval& inner, const Interval& outer) {
  return outer.lo() < inner.lo() && inner.hi() < outer.hi();
}
bool inside(const BigInterval& inner, const BigInterval& outer) { return inner.strictly_inside(outer); }
bool overlap(const Interval& a, const Interval& b) { return a.lo() <= b.hi() && b.lo() <= a.hi(); }
bool overlap(const BigInterval& a, const BigInterval& b) { return a.overlaps(b); }
// The common part. Pre: overlap(a, b).
Interval common(const Interval& a, const Interval& b) {
  return Interval(std::max(a.lo(), b.lo()), std::min(a.hi(), b.hi()));
}
BigInterval common(const BigInterval& a, const BigInterval& b) { return a.meet(b); }
bool unbounded(const Interval& x) { return !(std::isfinite(x.lo()) && std::isfinite(x.hi())); }
bool unbounded(const BigInterval& x) { return !(std::isfinite(x.lo_down()) && std::isfinite(x.hi_up())); }
double width_of(const Interval& x) { return x.width(); }
double width_of(const BigInterval& x) { return x.width_up(); }
Interval outward(const Interval& x) { return x; }
Interval outward(const BigInterval& x) { return x.to_interval(); }
// A point of x near its middle (x itself if it has no point strictly between its bounds).
Interval middle_of(const Interval& x) {
  const double m = x.lo() / 2 + x.hi() / 2;
  return Interval(m >= x.lo() && m <= x.hi() ? m : x.lo());
}
BigInterval middle_of(const BigInterval& x) { return x.middle(); }
// The two halves; false when x is too narrow to split at its precision.
bool halves(const Interval& x, Interval& left, Interval& right) {
  const double m = x.lo() / 2 + x.hi() / 2;
  if (!(m > x.lo() && m < x.hi())) return false;
  left = Interval(x.lo(), m);
  right = Interval(m, x.hi());
  return true;
}
bool halves(const BigInterval& x, BigInterval& left, BigInterval& right) {
  x.split(left, right);
  return left.width_up() < x.width_up() && right.width_up() < x.width_up();
}
// x widened by pad on both sides, within `range`.
Interval padded(const Interval& x, double pad, const Interval& range) {
  return Interval(std::max(range.lo(), x.lo() - pad), std::min(range.hi(), x.hi() + pad));
}
BigInterval padded(const BigInterval& x, double pad, const BigInterval& range) {
  return (x + BigInterval(-pad, pad)).meet(range);
}
// The smallest |u| over x, rounded down.
double nearest(const Interval& x) {
  return zero_in(x) ? 0.0 : std::min(std::fabs(x.lo()), std::fabs(x.hi()));
}
double nearest(const BigInterval& x) { return x.magnitude_low(); }

// --- The line of centers -----------------------------------------------------------------------------

// The line of centers o + u n, with o and n enclosed in I from the exact points.
template <class I>
struct Line {
  detail::Vec3<I> o, n;
  I den;  // 2 |n|^2: positive (proven) unless the enclosure is too wide
};

template <class I>
Line<I> enclose_line(const Triangle3& t) {
  const Point3 &a = t.a, &b = t.b, &c = t.c;
  const detail::Vec3<I> ib{I(b.x) - I(a.x), I(b.y) - I(a.y), I(b.z) - I(a.z)};
  const detail::Vec3<I> ic{I(c.x) - I(a.x), I(c.y) - I(a.y), I(c.z) - I(a.z)};
  Line<I> l;
  const detail::Vec3<I> iu = detail::circumcenter_offset(ib, ic, l.den);
  l.o = {I(a.x) + iu.x, I(a.y) + iu.y, I(a.z) + iu.z};
  l.n = detail::cross(ib, ic);
  return l;
}

// The box o + u n over the interval u.
template <class I>
IBox3<I> along(const Line<I>& l, const I& u) {
  return {l.o.x + u * l.n.x, l.o.y + u * l.n.y, l.o.z + u * l.n.z};
}

template <class I>
I g_of(const ImplicitSurface& s, const Line<I>& l, const I& u) {
  return s.value(along(l, u));
}

template <class I>
I dg_of(const ImplicitSurface& s, const Line<I>& l, const I& u) {
  const std::array<I, 3> gr = s.gradient(along(l, u));
  return gr[0] * l.n.x + gr[1] * l.n.y + gr[2] * l.n.z;
}

// One interval Newton step on u (about a point near its middle); unbounded when the slope's
// enclosure holds 0.
template <class I>
I newton_step(const ImplicitSurface& s, const Line<I>& l, const I& u) {
  const I m = middle_of(u);
  const I d = dg_of(s, l, u);
  if (zero_in(d)) return I::whole();
  return m - g_of(s, l, m) / d;
}

enum class Piece { none, one, unknown };

// What interval Newton proves about u: no root, exactly one (its enclosure in `root`), or unknown.
template <class I>
Piece classify(const ImplicitSurface& s, const Line<I>& l, I u, I& root) {
  if (!zero_in(g_of(s, l, u))) return Piece::none;
  for (int k = 0; k < 8; ++k) {
    const I n = newton_step(s, l, u);
    if (unbounded(n)) return Piece::unknown;
    if (inside(n, u)) {
      // Proven; a few more steps tighten the enclosure (each stays proven: it is inside the last).
      root = n;
      for (int j = 0; j < 4; ++j) {
        const I next = newton_step(s, l, root);
        if (!overlap(next, root)) break;
        I both = common(next, root);
        if (!(width_of(both) < width_of(root))) break;
        root = std::move(both);
      }
      return Piece::one;
    }
    if (!overlap(n, u)) return Piece::none;
    I both = common(n, u);
    if (!(width_of(both) < width_of(u))) return Piece::unknown;
    u = std::move(both);
  }
  return Piece::unknown;
}

// The roots of g in the range, each in an enclosure that holds exactly one.
template <class I>
struct Roots {
  std::vector<I> found;
  bool undecided = false;  // a piece was left unknown
  bool capped = false;     // ... because the piece budget ran out (more precision will not help)
};

// The pieces of the range: each proven empty, proven to hold one root, or split. `u` is the
// double Newton point (NaN if none); `min_width` the narrowest piece that is still split.
template <class I>
Roots<I> find_roots(const ImplicitSurface& s, const Line<I>& l, const I& range, double u, double min_width,
                    std::size_t max_pieces) {
  Roots<I> r;
  const Interval outer = outward(range);
  if (std::isfinite(u) && outer.contains(u) && !zero_in(dg_of(s, l, range))) {
    // Monotone over the whole range: at most one root. Look for it next to Newton's point first.
    double w = std::max(std::fabs(u) * 0x1p-40, outer.hi() * 0x1p-45);
    for (int k = 0; k < 12 && r.found.empty(); ++k, w *= 64) {
      I root;
      if (classify(s, l, padded(I(u), w, range), root) == Piece::one) r.found.push_back(std::move(root));
    }
    if (!r.found.empty()) return r;
  }
  std::vector<I> todo;
  todo.push_back(range);
  for (std::size_t pieces = 0; !todo.empty() && r.found.size() < 2; ++pieces) {
    if (pieces > max_pieces) {
      r.undecided = r.capped = true;
      break;
    }
    const I piece = std::move(todo.back());
    todo.pop_back();
    // Each piece is examined widened by 1/64 of its width on both sides (within the range), so
    // that a root on a split point is inside some piece; a root found twice is merged below.
    const I wide = padded(piece, width_of(piece) / 64, range);
    I root;
    const Piece p = classify(s, l, wide, root);
    if (p == Piece::none) continue;
    if (p == Piece::one && !zero_in(dg_of(s, l, wide))) {
      // An enclosure overlapping one found before holds the same root if g is monotone over both
      // (then the root is in their common part); otherwise this is left to more precision.
      bool known = false;
      for (I& f : r.found)
        if (overlap(root, f)) {
          known = true;
          if (zero_in(dg_of(s, l, hull(root, f))))
            r.undecided = true;
          else
            f = common(f, root);
        }
      if (!known) r.found.push_back(std::move(root));
      continue;
    }
    // Unknown (or one root found where others may remain): split, unless too narrow to split.
    I left, right;
    if (width_of(piece) <= min_width || !halves(piece, left, right)) {
      r.undecided = true;
      continue;
    }
    todo.push_back(std::move(right));
    todo.push_back(std::move(left));
  }
  return r;
}

// Whether the roots decide an answer: two or more found (several), or none left unknown.
template <class I>
bool decided(const Roots<I>& r) {
  return r.found.size() >= 2 || !r.undecided;
}

// The answer from decided roots: the root nearest the triangle's plane, its box in space, and
// the point (Newton's when its parameter is in the root's enclosure, else the box's middle).
template <class I>
void answer(const Line<I>& l, const Roots<I>& r, double u, const Point3& o, const Vector3& n, SurfaceCenter& out) {
  if (r.found.empty()) {
    out.status = CenterStatus::no_root;
    return;
  }
  const I* best = &r.found.front();
  for (const I& f : r.found)
    if (nearest(f) < nearest(*best)) best = &f;
  const IBox3<I> box = along(l, *best);
  const Interval bx = outward(box.x), by = outward(box.y), bz = outward(box.z);
  const Interval t = outward(*best);
  Point3 p = o + u * n;
  double pt = u;
  if (!(std::isfinite(u) && t.contains(u) && is_finite(p))) {
    p = {bx.lo() / 2 + bx.hi() / 2, by.lo() / 2 + by.hi() / 2, bz.lo() / 2 + bz.hi() / 2};
    pt = t.lo() / 2 + t.hi() / 2;
  }
  out.bound = norm_up(bx.max_distance(p.x), by.max_distance(p.y), bz.max_distance(p.z));
  if (!std::isfinite(out.bound) || !is_finite(p)) {
    out.bound = std::numeric_limits<double>::infinity();
    out.status = CenterStatus::uncertain;
    return;
  }
  out.point = p;
  out.t = pt;
  out.status = r.found.size() >= 2 ? CenterStatus::several_roots : CenterStatus::certified;
}

// Collinear vertices, decided exactly: every projection to a coordinate plane is degenerate.
bool collinear(const Triangle3& t) {
  const auto projected = [&](double Point3::*u, double Point3::*v) {
    return orientation(Point2{t.a.*u, t.a.*v}, Point2{t.b.*u, t.b.*v}, Point2{t.c.*u, t.c.*v}) == Sign::zero;
  };
  return projected(&Point3::x, &Point3::y) && projected(&Point3::y, &Point3::z) && projected(&Point3::z, &Point3::x);
}

}  // namespace

BigInterval ImplicitSurface::value(const BigIntervalBox3&) const {
  throw Error(describe() + ": no MPFR enclosure of the surface is available");
}
std::array<BigInterval, 3> ImplicitSurface::gradient(const BigIntervalBox3&) const {
  throw Error(describe() + ": no MPFR enclosure of the surface's gradient is available");
}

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

namespace {

// The line in doubles (for Newton's method and the range |u| |n| <= range_factor R) and Newton's
// point on it.
struct Start {
  Point3 o{};
  Vector3 n{};
  double reach = 0.0;  // the range of u
  bool line_ok = false;
  double u = std::numeric_limits<double>::quiet_NaN();  // Newton's point (NaN: none)
  int iterations = 0;
};

Start start(const ImplicitSurface& s, const Triangle3& t, double range_factor) {
  require(range_factor > 0 && std::isfinite(range_factor), "surface_circumcenter: range_factor must be positive");
  require(is_finite(t.a) && is_finite(t.b) && is_finite(t.c), "surface_circumcenter: a vertex is not finite");
  require(!collinear(t), "surface_circumcenter: the triangle is degenerate (its vertices are collinear)");
  Start st;
  const Point3 &a = t.a, &b = t.b, &c = t.c;
  const Vec3<double> db{b.x - a.x, b.y - a.y, b.z - a.z}, dc{c.x - a.x, c.y - a.y, c.z - a.z};
  double den = 0;
  const Vec3<double> du = detail::circumcenter_offset(db, dc, den);
  st.o = {a.x + du.x, a.y + du.y, a.z + du.z};
  const Vec3<double> dn = detail::cross(db, dc);
  st.n = {dn.x, dn.y, dn.z};
  st.reach = next_up(next_up(range_factor * std::hypot(du.x, du.y, du.z)) / std::hypot(st.n.x, st.n.y, st.n.z));
  st.line_ok = std::isfinite(st.reach) && st.reach > 0 && is_finite(st.o);
  if (!st.line_ok) return st;
  // Newton in doubles from the triangle's plane.
  double u = 0.0;
  for (int k = 0; k < 60; ++k) {
    const Point3 p = st.o + u * st.n;
    const double step = s.value(p) / dot(s.gradient(p), st.n);
    if (!std::isfinite(step)) break;
    u -= step;
    ++st.iterations;
    if (std::fabs(step) <= 0x1p-50 * std::max(std::fabs(u), 0x1p-30 * st.reach)) break;
  }
  st.u = u;
  return st;
}

// The proof in MPFR intervals at the working precision. False when the line's enclosure or the
// range cannot be formed at this precision.
bool big_roots(const ImplicitSurface& s, const Triangle3& t, double range_factor, const Start& st,
               Line<BigInterval>& bl, Roots<BigInterval>& r) {
  bl = enclose_line<BigInterval>(t);
  if (bl.den.sign() != UncertainSign::positive) return false;
  double reach = st.reach;
  if (!st.line_ok) {  // the range from the enclosures: range_factor R / |n|
    const BigInterval r2 = square(bl.o.x - BigInterval(t.a.x)) + square(bl.o.y - BigInterval(t.a.y)) +
                           square(bl.o.z - BigInterval(t.a.z));
    const BigInterval n2 = square(bl.n.x) + square(bl.n.y) + square(bl.n.z);
    reach = next_up(range_factor * next_up(sqrt(r2 / n2).hi_up()));
    if (!(std::isfinite(reach) && reach > 0)) return false;
  }
  r = find_roots(s, bl, BigInterval(-reach, reach), st.line_ok ? st.u : std::numeric_limits<double>::quiet_NaN(),
                 std::ldexp(reach, 13 - BigInterval::precision()), 1000);
  return true;
}

constexpr int retry_bits[] = {128, 256, 512, 1024};

}  // namespace

SurfaceCenter surface_circumcenter(const ImplicitSurface& s, const Triangle3& t, double range_factor) {
  const Start st = start(s, t, range_factor);
  SurfaceCenter out;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out.point = {nan, nan, nan};
  out.bound = std::numeric_limits<double>::infinity();
  out.iterations = st.iterations;

  // The proof in double intervals.
  const Line<Interval> il = enclose_line<Interval>(t);
  if (st.line_ok && il.den.sign() == UncertainSign::positive) {
    const Roots<Interval> r = find_roots(s, il, Interval(-st.reach, st.reach), st.u, st.reach * 0x1p-40, 4000);
    if (decided(r)) {
      answer(il, r, st.u, st.o, st.n, out);
      return out;
    }
    // Undecided (the budget of pieces may run out where the enclosures are too wide: every piece
    // near a root pair a few ulps apart is unknown down to the narrowest split).
  }
  if (!s.has_big_enclosures()) return out;

  // The retry in MPFR intervals at growing precision.
  for (const int bits : retry_bits) {
    const BigInterval::Precision scope(bits);
    out.precision = bits;
    Line<BigInterval> bl;
    Roots<BigInterval> r;
    if (!big_roots(s, t, range_factor, st, bl, r)) continue;
    if (decided(r)) {
      answer(bl, r, st.line_ok ? st.u : nan, st.o, st.n, out);
      return out;
    }
    if (r.capped) break;  // at this precision the pieces are many for another reason than width
  }
  return out;
}

const char* to_string(InCircleHow h) noexcept {
  switch (h) {
    case InCircleHow::doubles: return "decided in double intervals";
    case InCircleHow::mpfr: return "decided in MPFR intervals";
    case InCircleHow::tie: return "tie";
    case InCircleHow::no_center: return "no certified center";
  }
  return "?";
}

namespace {

// phi(c) = |a - c|^2 - |d - c|^2 = |a|^2 - |d|^2 - 2 c . (a - d) over the box c: positive when d is
// nearer the center than a (inside the sphere through a, b, c about c).
template <class I>
UncertainSign nearer(const Point3& a, const Point3& d, const I& cx, const I& cy, const I& cz) {
  const I ax(a.x), ay(a.y), az(a.z), dx(d.x), dy(d.y), dz(d.z);
  const I lhs = (square(ax) + square(ay) + square(az)) - (square(dx) + square(dy) + square(dz));
  const I dot = cx * (ax - dx) + cy * (ay - dy) + cz * (az - dz);
  return (lhs - I(2.0) * dot).sign();
}

Sign decided_sign(UncertainSign u) { return u == UncertainSign::positive ? Sign::positive : Sign::negative; }

}  // namespace

SurfaceInCircle surface_incircle(const ImplicitSurface& s, const Point3& a, const Point3& b, const Point3& c,
                                 const Point3& d, double range_factor) {
  require(is_finite(d), "surface_incircle: d is not finite");
  SurfaceInCircle out;
  out.center = surface_circumcenter(s, {a, b, c}, range_factor);
  out.precision = out.center.precision;
  if (out.center.status != CenterStatus::certified && out.center.status != CenterStatus::several_roots) {
    out.how = InCircleHow::no_center;
    return out;
  }
  // The center's box: every coordinate within `bound` of the point.
  const Point3& p = out.center.point;
  const double e = out.center.bound;
  const auto around = [e](double x) { return Interval(x) + Interval(-e, e); };
  const UncertainSign first = nearer(a, d, around(p.x), around(p.y), around(p.z));
  if (first == UncertainSign::positive || first == UncertainSign::negative) {
    out.sign = decided_sign(first);
    out.how = out.center.precision > 53 ? InCircleHow::mpfr : InCircleHow::doubles;
    return out;
  }
  // The center again, tighter: its enclosure in MPFR intervals at growing precision.
  if (s.has_big_enclosures()) {
    const Triangle3 t{a, b, c};
    const Start st = start(s, t, range_factor);
    for (const int bits : retry_bits) {
      const BigInterval::Precision scope(bits);
      out.precision = bits;
      Line<BigInterval> bl;
      Roots<BigInterval> r;
      if (!big_roots(s, t, range_factor, st, bl, r) || !decided(r) || r.found.empty()) continue;
      const BigInterval* best = &r.found.front();
      for (const BigInterval& f : r.found)
        if (nearest(f) < nearest(*best)) best = &f;
      const IBox3<BigInterval> box = along(bl, *best);
      const UncertainSign sign = nearer(a, d, box.x, box.y, box.z);
      if (sign == UncertainSign::positive || sign == UncertainSign::negative) {
        out.sign = decided_sign(sign);
        out.how = InCircleHow::mpfr;
        return out;
      }
    }
  }
  out.sign = Sign::zero;
  out.how = InCircleHow::tie;
  return out;
}

}  // namespace gq
