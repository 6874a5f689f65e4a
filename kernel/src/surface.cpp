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

#include "detail/center_line.hpp"
#include "detail/formulas.hpp"
#include "detail/interval_face.hpp"
#include "detail/root_search.hpp"
#include "detail/upward.hpp"

namespace gq {

namespace {

using detail::Vec3;
using namespace detail::face;
using detail::decided;
using detail::find_roots;
using detail::Roots;
using detail::Line;
using detail::enclose_line;
using detail::along;
using detail::collinear;

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw Error(what);
}

// The built-in surfaces' enclosures are written once over the interval type I (Interval,
// BigInterval, detail::Up), as Derived's value_of and gradient_of; this base forwards every
// enclosure the solvers ask for to them.
template <class Derived>
class BuiltinSurface : public ImplicitSurface, public detail::UpwardSurface {
 public:
  using ImplicitSurface::gradient;
  using ImplicitSurface::value;
  Interval value(const IntervalBox3& b) const override { return self().value_of(b); }
  std::array<Interval, 3> gradient(const IntervalBox3& b) const override { return self().gradient_of(b); }
  bool has_big_enclosures() const override { return true; }
  BigInterval value(const BigIntervalBox3& b) const override { return self().value_of(b); }
  std::array<BigInterval, 3> gradient(const BigIntervalBox3& b) const override { return self().gradient_of(b); }
  detail::Up up_value(const IBox3<detail::Up>& b) const override { return self().value_of(b); }
  std::array<detail::Up, 3> up_gradient(const IBox3<detail::Up>& b) const override { return self().gradient_of(b); }
  void up_gradient_and_value(const IBox3<detail::Up>& gb, const IBox3<detail::Up>& vb, std::array<detail::Up, 3>& gradient,
                             detail::Up& value) const override {
    gradient = self().gradient_of(gb);
    value = self().value_of(vb);
  }
  const detail::UpwardSurface* upward() const noexcept override { return this; }

 private:
  const Derived& self() const { return static_cast<const Derived&>(*this); }
};

class Sphere final : public BuiltinSurface<Sphere> {
 public:
  using BuiltinSurface::gradient;  // (the enclosures' overloads, next to the doubles' below)
  using BuiltinSurface::value;
  Sphere(double r, const Point3& c) : r_(r), c_(c) {}
  double value(const Point3& p) const override {
    const double x = p.x - c_.x, y = p.y - c_.y, z = p.z - c_.z;
    return x * x + y * y + z * z - r_ * r_;
  }
  Vector3 gradient(const Point3& p) const override { return {2 * (p.x - c_.x), 2 * (p.y - c_.y), 2 * (p.z - c_.z)}; }
  std::string describe() const override { return "sphere(" + number(r_) + ")"; }

 public:  // (for BuiltinSurface)
  template <class I>
  I value_of(const IBox3<I>& b) const {
    return square(b.x - I(c_.x)) + square(b.y - I(c_.y)) + square(b.z - I(c_.z)) - square(I(r_));
  }
  template <class I>
  std::array<I, 3> gradient_of(const IBox3<I>& b) const {
    const I x = b.x - I(c_.x), y = b.y - I(c_.y), z = b.z - I(c_.z);
    return {x + x, y + y, z + z};  // (doubling is exact)
  }

 private:
  double r_;
  Point3 c_;
};

class Ellipsoid final : public BuiltinSurface<Ellipsoid> {
 public:
  using BuiltinSurface::gradient;  // (the enclosures' overloads, next to the doubles' below)
  using BuiltinSurface::value;
  Ellipsoid(double a, double b, double c) : a_(a), b_(b), c_(c) {}
  double value(const Point3& p) const override {
    const double x = p.x / a_, y = p.y / b_, z = p.z / c_;
    return x * x + y * y + z * z - 1;
  }
  Vector3 gradient(const Point3& p) const override {
    return {2 * p.x / (a_ * a_), 2 * p.y / (b_ * b_), 2 * p.z / (c_ * c_)};
  }
  std::string describe() const override { return "ellipsoid(" + number(a_) + "," + number(b_) + "," + number(c_) + ")"; }

 public:  // (for BuiltinSurface)
  template <class I>
  I value_of(const IBox3<I>& b) const {
    return square(b.x / I(a_)) + square(b.y / I(b_)) + square(b.z / I(c_)) - I(1.0);
  }
  template <class I>
  std::array<I, 3> gradient_of(const IBox3<I>& b) const {
    const I two(2.0);
    return {two * b.x / square(I(a_)), two * b.y / square(I(b_)), two * b.z / square(I(c_))};
  }

 private:
  double a_, b_, c_;
};

class Torus final : public BuiltinSurface<Torus> {
 public:
  using BuiltinSurface::gradient;  // (the enclosures' overloads, next to the doubles' below)
  using BuiltinSurface::value;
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
  std::string describe() const override { return "torus(" + number(big_) + "," + number(small_) + ")"; }

 public:  // (for BuiltinSurface)
  template <class I>
  I value_of(const IBox3<I>& b) const {
    const I xy = square(b.x) + square(b.y);
    const I big2 = square(I(big_));
    const I s = xy + square(b.z) + big2 - square(I(small_));
    return square(s) - times4(big2) * xy;
  }
  template <class I>
  std::array<I, 3> gradient_of(const IBox3<I>& b) const {
    const I big2 = square(I(big_));
    const I s = square(b.x) + square(b.y) + square(b.z) + big2 - square(I(small_));
    const I k = times4(s - (big2 + big2));  // 4 s - 8 R^2
    return {k * b.x, k * b.y, times4(s) * b.z};
  }
  // 4 x, by two exact doublings.
  template <class I>
  static I times4(const I& x) {
    const I d = x + x;
    return d + d;
  }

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

// --- The line of centers -----------------------------------------------------------------------------

template <class I>
I g_of(const ImplicitSurface& s, const Line<I>& l, const I& u) {
  return s.value(along(l, u));
}

template <class I>
I dg_of(const ImplicitSurface& s, const Line<I>& l, const I& u) {
  const std::array<I, 3> gr = s.gradient(along(l, u));
  return gr[0] * l.n.x + gr[1] * l.n.y + gr[2] * l.n.z;
}

// g(u) = F(o + u n) and its slope, for the root search.
template <class I>
struct LineFunction {
  const ImplicitSurface& s;
  const Line<I>& l;
  I value(const I& u) const { return g_of(s, l, u); }
  I slope(const I& u) const { return dg_of(s, l, u); }
};

// The answer from the proven enclosure t of the root (the nearest of `roots` roots) and the box it
// gives in space: the point (Newton's when u is in t, else the box's middle) and the bound.
void answer_from(const Interval box[3], const Interval& t, std::size_t roots, double u, const Point3& o,
                 const Vector3& n, SurfaceCenter& out) {
  Point3 p = o + u * n;
  double pt = u;
  if (!(std::isfinite(u) && t.contains(u) && is_finite(p))) {
    p = detail::box_middle(box);
    pt = t.lo() / 2 + t.hi() / 2;
  }
  out.bound = detail::farthest_in_box(box, p);
  if (!std::isfinite(out.bound) || !is_finite(p)) {
    out.bound = std::numeric_limits<double>::infinity();
    out.status = CenterStatus::uncertain;
    return;
  }
  out.point = p;
  out.t = pt;
  out.status = roots >= 2 ? CenterStatus::several_roots : CenterStatus::certified;
}

// The answer from decided roots: the root nearest the triangle's plane.
template <class I>
void answer(const Line<I>& l, const Roots<I>& r, double u, const Point3& o, const Vector3& n, SurfaceCenter& out) {
  if (r.found.empty()) {
    out.status = CenterStatus::no_root;
    return;
  }
  const I* best = &r.found.front();
  for (const I& f : r.found)
    if (nearest(f) < nearest(*best)) best = &f;
  const IBox3<I> b = along(l, *best);
  const Interval box[3] = {outward(b.x), outward(b.y), outward(b.z)};
  answer_from(box, outward(*best), r.found.size(), u, o, n, out);
}

// The fast path, with the rounding mode upward for its interval arithmetic (detail/upward.hpp).
// With o* within e_o of o and n* within e_n of n (the exact line's, in boxes O and N), and
// g(t) = F(o* + t n*):
//   - g' over the whole range |t| <= reach lies in D = grad F(O + [-reach, reach] N) . N; when D
//     excludes 0, g is monotone there: at most one root;
//   - |g(u)| <= G, the largest magnitude in F(O + u N);
//   - so the root t* is within delta = G / min |D| of u (the mean value theorem), and when
//     |u| + delta < reach it exists (g changes sign across [u - delta, u + delta]) and is the only
//     one in range. When D is much wider than its least magnitude, delta is taken again from the
//     slope over [u - delta, u + delta] alone.
// The center x* = o* + t* n* is then within
//   |o* - o| + delta (|n| + e_n) + |u| e_n + 2u (|u| |n| + |p|_1)
// of p = o + u n (the last term: p's rounding, |p|_1 >= |p|), every term rounded up. Returns false (nothing
// proven) to leave it to the general search.
[[gnu::flatten]] bool fast_proof(const detail::UpwardSurface& s, const Triangle3& t, const detail::DoubleLine& dl,
                                 double u, const Point3& p, double& bound) {
  using detail::Up;
  double reach = dl.reach;
  const detail::RoundUpward upward;
  detail::after_switch(reach, u);
  // The boxes O and N, n as a double and a radius per coordinate (nm, nr), and e_o, e_n.
  Line<Up> l;
  double nm[3] = {dl.n.x, dl.n.y, dl.n.z}, nr[3], e_o, e_n, ln;
  if (dl.bounded) {
    l = detail::bounded_line(dl);
    nr[0] = nr[1] = nr[2] = e_n = dl.en;
    e_o = dl.eo;
    ln = dl.n_len;
  } else {
    l = enclose_line<Up>(t);
    if (l.den.sign() != UncertainSign::positive) return false;
    const auto farthest = [](const Up& x, double c) { return std::max(x.hi() - c, c - x.lo()); };
    for (int i = 0; i < 3; ++i) nr[i] = farthest((&l.n.x)[i], nm[i]);
    const double ox = farthest(l.o.x, dl.o.x), oy = farthest(l.o.y, dl.o.y), oz = farthest(l.o.z, dl.o.z);
    e_o = std::sqrt(ox * ox + oy * oy + oz * oz);
    e_n = std::sqrt(nr[0] * nr[0] + nr[1] * nr[1] + nr[2] * nr[2]);
    ln = std::sqrt(nm[0] * nm[0] + nm[1] * nm[1] + nm[2] * nm[2]);
  }
  // grad . N for a gradient enclosure, N = nm + [-nr, nr] per coordinate.
  const auto slope_of = [&](const std::array<Up, 3>& gr) {
    return (scaled(gr[0], nm[0]) + times_symmetric(gr[0], nr[0])) + (scaled(gr[1], nm[1]) + times_symmetric(gr[1], nr[1])) +
           (scaled(gr[2], nm[2]) + times_symmetric(gr[2], nr[2]));
  };
  const auto least_of = [](const Up& d) { return d.lo() > 0 ? d.lo() : -d.hi(); };  // (D excludes 0)
  std::array<Up, 3> gr;
  Up g;
  s.up_gradient_and_value({l.o.x + times_symmetric(l.n.x, reach), l.o.y + times_symmetric(l.n.y, reach),
                           l.o.z + times_symmetric(l.n.z, reach)},
                          {l.o.x + scaled(l.n.x, u), l.o.y + scaled(l.n.y, u), l.o.z + scaled(l.n.z, u)}, gr, g);
  const Up d = slope_of(gr);
  if (detail::zero_in(d)) return false;
  const double most_g = std::max(std::fabs(g.lo()), std::fabs(g.hi()));
  const double least = least_of(d), most = std::max(std::fabs(d.lo()), std::fabs(d.hi()));
  double delta = most_g / least;
  if (!(std::fabs(u) + delta < reach)) return false;
  if (most > 1.25 * least) {  // the slope near u only (the root is within delta of u)
    const Up near(-((-u) + delta), u + delta);
    const Up dn = slope_of(s.up_gradient(along(l, near)));
    if (!detail::zero_in(dn)) delta = std::min(delta, most_g / least_of(dn));
  }
  const double lp = std::fabs(p.x) + std::fabs(p.y) + std::fabs(p.z), au = std::fabs(u);  // (lp >= |p|)
  bound = e_o + delta * (ln + e_n) + au * e_n + 0x1p-52 * (au * ln + lp);
  return std::isfinite(bound);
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
  detail::DoubleLine line;
  double u = std::numeric_limits<double>::quiet_NaN();  // Newton's point (NaN: none)
  int iterations = 0;
};

Start start(const ImplicitSurface& s, const Triangle3& t, double range_factor) {
  Start st;
  st.line = detail::double_line(t, range_factor, "surface_circumcenter");
  if (!st.line.ok) return st;
  const Point3 o = st.line.o;
  const Vector3 n = st.line.n;
  // Newton in doubles from the triangle's plane, until the step is at the rounding of the point's
  // coordinates, or stops shrinking (then it is rounding noise).
  const double nn = dot(n, n);
  const double length = nn > 0x1p-1000 && nn < 0x1p1000 ? std::sqrt(nn) : std::hypot(n.x, n.y, n.z);
  const double scale = std::max({std::fabs(o.x), std::fabs(o.y), std::fabs(o.z)}) / length;
  double u = 0.0, last = INFINITY;
  int iterations = 0;
  for (int k = 0; k < 60; ++k) {
    const Point3 p = o + u * n;
    Vector3 g;
    const double f = s.value_and_gradient(p, g);
    const double step = f / dot(g, n);
    if (!std::isfinite(step)) break;
    u -= step;
    ++iterations;
    const double size = std::fabs(step);
    if (size <= 0x1p-51 * (scale + std::fabs(u)) || (k >= 3 && size > 0.5 * last)) break;
    last = size;
  }
  st.u = u;
  st.iterations = iterations;
  return st;
}

// The proof in MPFR intervals at the working precision. False when the line's enclosure or the
// range cannot be formed at this precision.
bool big_roots(const ImplicitSurface& s, const Triangle3& t, double range_factor, const Start& st,
               Line<BigInterval>& bl, Roots<BigInterval>& r) {
  bl = enclose_line<BigInterval>(t);
  if (bl.den.sign() != UncertainSign::positive) return false;
  double reach = st.line.reach;
  if (!st.line.ok) {  // the range from the enclosures: range_factor R / |n|
    const BigInterval r2 = square(bl.o.x - BigInterval(t.a.x)) + square(bl.o.y - BigInterval(t.a.y)) +
                           square(bl.o.z - BigInterval(t.a.z));
    const BigInterval n2 = square(bl.n.x) + square(bl.n.y) + square(bl.n.z);
    reach = next_up(range_factor * next_up(sqrt(r2 / n2).hi_up()));
    if (!(std::isfinite(reach) && reach > 0)) return false;
  }
  r = find_roots(LineFunction<BigInterval>{s, bl}, BigInterval(-reach, reach), st.line.ok ? st.u : std::numeric_limits<double>::quiet_NaN(),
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

  // The fast path (surfaces that evaluate with the rounding mode upward).
  if (st.line.ok && std::isfinite(st.u) && std::fabs(st.u) < st.line.reach) {
    if (const auto* up = detail::Upward::of(s)) {
      const Point3 p = st.line.o + st.u * st.line.n;
      double bound = 0;
      if (is_finite(p) && fast_proof(*up, t, st.line, st.u, p, bound)) {
        out.point = p;
        out.t = st.u;
        out.bound = bound;
        out.status = CenterStatus::certified;
        return out;
      }
    }
  }

  // The proof in double intervals.
  const Line<Interval> il = enclose_line<Interval>(t);
  if (il.den.sign() != UncertainSign::positive) detail::require_not_collinear(t, "surface_circumcenter");
  if (st.line.ok && il.den.sign() == UncertainSign::positive) {
    const Roots<Interval> r = find_roots(LineFunction<Interval>{s, il}, Interval(-st.line.reach, st.line.reach), st.u, st.line.reach * 0x1p-40, 4000);
    if (decided(r)) {
      answer(il, r, st.u, st.line.o, st.line.n, out);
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
      answer(bl, r, st.line.ok ? st.u : nan, st.line.o, st.line.n, out);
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
  return surface_incircle(s, {a, b, c}, surface_circumcenter(s, {a, b, c}, range_factor), d, range_factor);
}

SurfaceInCircle surface_incircle(const ImplicitSurface& s, const Triangle3& t, const SurfaceCenter& center,
                                 const Point3& d, double range_factor) {
  require(is_finite(d), "surface_incircle: d is not finite");
  const Point3& a = t.a;
  SurfaceInCircle out;
  out.center = center;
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
