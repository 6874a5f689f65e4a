// Parametric patches, boundary curves, and their certified solvers (<gq/kernel/patch.hpp>).
//
// Solver 1 on a patch: F(u, v, s) = P(u, v) - o - s n = 0, three unknowns. With o and n enclosed
// in boxes from the exact points, F(W) and the Jacobian J(W) = [P_u, P_v, -n] are enclosed over a
// box W. For a double point m in W and any double matrix Y (an approximate inverse of J at m),
// Krawczyk's operator
//     K(W) = m - Y F(m) + (I - Y J(W)) (W - m)
// holds every root of F in W; K(W) strictly inside W proves exactly one root in W (for every o, n
// in their boxes, so for the exact ones), and K(W) disjoint from W proves none. Over the whole
// search window, ||I - Y J(W)||_inf < 1 proves every matrix in J(W) nonsingular, so F is
// one-to-one on the (convex) window: at most one root there.
//
// Solver 2: h(s) = |C(s) - p|^2 - |C(s) - q|^2 = 2 C(s) . (q - p) + |p|^2 - |q|^2, one unknown, by
// the interval Newton search of detail/root_search.hpp.
//
// Both repeat in MPFR intervals at 128, 256, 512 and 1024 bits when double intervals cannot decide.
#include <gq/kernel/patch.hpp>

#include <gq/kernel/error.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "detail/center_line.hpp"
#include "detail/formulas.hpp"
#include "detail/interval_face.hpp"
#include "detail/interval_functions.hpp"
#include "detail/root_search.hpp"
#include "detail/upward.hpp"

namespace gq {

namespace {

using namespace detail::face;

constexpr int retry_bits[] = {128, 256, 512, 1024};

void require(bool ok, const std::string& what) {
  if (!ok) throw Error(what);
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

// --- Elementary functions over double, Interval and BigInterval ------------------------------------

double fsin(double x) { return std::sin(x); }
double fcos(double x) { return std::cos(x); }
double fsqrt(double x) { return std::sqrt(x); }
double fabs_of(double x) { return std::fabs(x); }
Interval fsqrt(const Interval& x) { return detail::isqrt(x); }
Interval fabs_of(const Interval& x) { return abs(x); }
BigInterval fsin(const BigInterval& x) { return sin(x); }
BigInterval fcos(const BigInterval& x) { return cos(x); }
BigInterval fsqrt(const BigInterval& x) { return sqrt(x); }
BigInterval fabs_of(const BigInterval& x) { return abs(x); }

using detail::Up;
Up fsqrt(const Up& x) { return x.lo() < 0 ? Up::whole() : sqrt(x); }
Up fabs_of(const Up& x) { return abs(x); }

using detail::UpwardPatch;

// sin and cos of x together: for Up with one switch to rounding to nearest (the C library's
// functions assume it), not one per function.
template <class T>
void sin_cos(const T& x, T& s, T& c) {
  s = fsin(x);
  c = fcos(x);
}
void sin_cos(const Interval& x, Interval& s, Interval& c) { detail::isincos(x, s, c); }
void sin_cos(const Up& x, Up& s, Up& c) {
  const detail::RoundNearest nearest;
  Interval si, ci;
  detail::isincos(x.interval(), si, ci);
  s = Up(si);
  c = Up(ci);
}
// The same for two arguments.
template <class T>
void sin_cos(const T& x, const T& y, T& sx, T& cx, T& sy, T& cy) {
  sin_cos(x, sx, cx);
  sin_cos(y, sy, cy);
}
void sin_cos(const Up& x, const Up& y, Up& sx, Up& cx, Up& sy, Up& cy) {
  const detail::RoundNearest nearest;
  Interval a, b, c, d;
  detail::isincos(x.interval(), a, b);
  detail::isincos(y.interval(), c, d);
  sx = Up(a);
  cx = Up(b);
  sy = Up(c);
  cy = Up(d);
}

// Which side of p the number x is on: -1 below, +1 at or above, 0 both (an interval across p).
int side(double x, double p) { return x < p ? -1 : 1; }
int side(const Interval& x, double p) { return x.hi() < p ? -1 : x.lo() >= p ? 1 : 0; }
int side(const BigInterval& x, double p) { return side(x.to_interval(), p); }
int side(const Up& x, double p) { return side(x.interval(), p); }
double join(double a, double) { return a; }
Interval join(const Interval& a, const Interval& b) { return hull(a, b); }
BigInterval join(const BigInterval& a, const BigInterval& b) { return hull(a, b); }
Up join(const Up& a, const Up& b) { return hull(a, b); }

// --- The patches -------------------------------------------------------------------------------------

// The built-in patches' jets are written once over the number type T (double, Interval,
// BigInterval, Up), as Derived's jet_of; this base forwards every jet the solvers ask for to it.
template <class Derived>
class BuiltinPatch : public ParametricPatch, public UpwardPatch {
 public:
  PatchJet<double> jet(double u, double v) const override { return self().jet_of(u, v); }
  PatchJet<Interval> jet(const Interval& u, const Interval& v) const override { return self().jet_of(u, v); }
  bool has_big_enclosures() const override { return true; }
  PatchJet<BigInterval> jet(const BigInterval& u, const BigInterval& v) const override { return self().jet_of(u, v); }
  PatchJet<Up> up_jet(const Up& u, const Up& v) const override { return self().jet_of(u, v); }
  const UpwardPatch* upward() const noexcept override { return this; }

 private:
  const Derived& self() const { return static_cast<const Derived&>(*this); }
};

class Cylinder final : public BuiltinPatch<Cylinder> {
 public:
  Cylinder(double r, double h) : r_(r), h_(h) {}
  PatchDomain domain() const override { return {0, 2 * std::numbers::pi, 0, h_, true, false}; }
  std::string describe() const override { return "cylinder(" + number(r_) + "," + number(h_) + ")"; }

 public:  // (for BuiltinPatch)
  template <class T>
  PatchJet<T> jet_of(const T& u, const T& v) const {
    T s, c;
    sin_cos(u, s, c);
    const T r(r_), zero(0.0);
    return {{r * c, r * s, v}, {zero - r * s, r * c, zero}, {zero, zero, T(1.0)}};
  }

 private:
  double r_, h_;
};

class TorusPatch final : public BuiltinPatch<TorusPatch> {
 public:
  TorusPatch(double big, double small, PatchDomain d) : big_(big), small_(small), d_(d) {}
  PatchDomain domain() const override { return d_; }
  std::string describe() const override { return "torus_patch(" + number(big_) + "," + number(small_) + ")"; }

 public:  // (for BuiltinPatch)
  template <class T>
  PatchJet<T> jet_of(const T& u, const T& v) const {
    T su, cu, sv, cv;
    sin_cos(u, v, su, cu, sv, cv);
    const T R(big_), r(small_), zero(0.0);
    const T ring = R + r * cv;
    return {{ring * cu, ring * su, r * sv},
            {zero - ring * su, ring * cu, zero},
            {zero - r * sv * cu, zero - r * sv * su, r * cv}};
  }

 private:
  double big_, small_;
  PatchDomain d_;
};

// The NACA 4-digit wing (see the header). With xi = u^2 and the signed thickness
// ts = 5 t (0.2969 u - u|u| Q(xi)), Q = 0.1260 + 0.3516 xi - 0.2843 xi^2 + 0.1036 xi^3 (u|u| is
// sign(u) xi, so ts is sign(u) times the thickness y_t(xi)), the camber line yc(xi) with slope g:
//   x = xi - ts sin(theta),  y = yc + ts cos(theta),  tan(theta) = g,
// and their derivatives in u by the chain rule (d(u|u|)/du = 2|u|). The camber is piecewise at
// xi = p (two parabolas meeting with equal slope); an interval across p takes both pieces' hull.
class Wing final : public BuiltinPatch<Wing> {
 public:
  Wing(int naca, double chord, double span)
      : naca_(naca), m_((naca / 1000) / 100.0), p_(((naca / 100) % 10) / 10.0), t_((naca % 100) / 100.0),
        chord_(chord), span_(span) {}
  PatchDomain domain() const override { return {-1, 1, 0, span_}; }
  std::string describe() const override {
    char code[8];
    std::snprintf(code, sizeof code, "%04d", naca_);
    return "wing(" + std::string(code) + "," + number(chord_) + "," + number(span_) + ")";
  }

 private:
  // yc, its slope g and g' (all in xi), for one piece: k (p - xi) slope form.
  template <class T>
  void piece(const T& xi, bool front, T& yc, T& g, T& gp) const {
    if (m_ == 0.0) {
      yc = g = gp = T(0.0);
      return;
    }
    const double k = front ? m_ / (p_ * p_) : m_ / ((1 - p_) * (1 - p_));
    const T K(k), P(p_);
    yc = front ? K * (T(2.0) * P * xi - xi * xi) : K * (T(1.0) - T(2.0) * P + T(2.0) * P * xi - xi * xi);
    g = T(2.0) * K * (P - xi);
    gp = T(0.0) - T(2.0) * K;
  }
 public:  // (for BuiltinPatch)
  template <class T>
  PatchJet<T> jet_of(const T& u, const T& v) const {
    const T zero(0.0), one(1.0), two(2.0), c(chord_);
    const T xi = u * u, au = fabs_of(u);
    const T Q = T(0.1260) + xi * (T(0.3516) + xi * (T(-0.2843) + xi * T(0.1036)));
    const T dQ = T(0.3516) + xi * (T(-0.5686) + xi * T(0.3108));
    const T five_t(5 * t_);
    const T ts = five_t * (T(0.2969) * u - u * au * Q);
    const T dts = five_t * (T(0.2969) - two * au * Q - two * xi * au * dQ);
    T yc, g, gp;
    const int at = p_ == 0.0 ? 1 : side(xi, p_);
    if (at != 0) {
      piece(xi, at < 0, yc, g, gp);
    } else {
      T yc2, g2, gp2;
      piece(xi, true, yc, g, gp);
      piece(xi, false, yc2, g2, gp2);
      yc = join(yc, yc2);
      g = join(g, g2);
      gp = join(gp, gp2);
    }
    const T ci = one / fsqrt(one + g * g), si = g * ci;  // cos and sin of theta
    const T dg = gp * two * u;                            // dg/du
    const T ci3 = ci * ci * ci;
    const T dci = zero - g * dg * ci3, dsi = dg * ci3;
    const T x = xi - ts * si, y = yc + ts * ci;
    const T dx = two * u - dts * si - ts * dsi, dy = two * u * g + dts * ci + ts * dci;
    return {{c * x, c * y, v}, {c * dx, c * dy, zero}, {zero, zero, one}};
  }

 private:
  int naca_;
  double m_, p_, t_, chord_, span_;
};

// --- The curves ----------------------------------------------------------------------------------------

class SphereCircle final : public SurfaceCurve {
 public:
  SphereCircle(double r, double theta) : r_(r), theta_(theta), rs_(r * std::sin(theta)), rc_(r * std::cos(theta)) {}
  CurveJet<double> jet(double s) const override { return jet_of(s); }
  CurveJet<Interval> jet(const Interval& s) const override { return jet_of(s); }
  bool has_big_enclosures() const override { return true; }
  CurveJet<BigInterval> jet(const BigInterval& s) const override { return jet_of(s); }
  std::array<double, 2> domain() const override { return {0, 2 * std::numbers::pi}; }
  std::string describe() const override { return "circle(sphere(" + number(r_) + ")," + number(theta_) + ")"; }

 private:
  // The circle's radius and height are the doubles r sin(theta) and r cos(theta): the curve is that
  // circle (on the sphere of radius hypot of the two, within an ulp of r).
  template <class T>
  CurveJet<T> jet_of(const T& s) const {
    T sn, c;
    sin_cos(s, sn, c);
    const T a(rs_), zero(0.0);
    return {{a * c, a * sn, T(rc_)}, {zero - a * sn, a * c, zero}};
  }
  double r_, theta_, rs_, rc_;
};

class IsoLine final : public SurfaceCurve {
 public:
  IsoLine(std::shared_ptr<const ParametricPatch> patch, bool fixed_u, double at)
      : patch_(std::move(patch)), fixed_u_(fixed_u), at_(at) {}
  CurveJet<double> jet(double s) const override { return jet_of(s); }
  CurveJet<Interval> jet(const Interval& s) const override { return jet_of(s); }
  bool has_big_enclosures() const override { return patch_->has_big_enclosures(); }
  CurveJet<BigInterval> jet(const BigInterval& s) const override {
    if (!patch_->has_big_enclosures()) return SurfaceCurve::jet(s);
    return jet_of(s);
  }
  std::array<double, 2> domain() const override {
    const PatchDomain d = patch_->domain();
    return fixed_u_ ? std::array<double, 2>{d.v0, d.v1} : std::array<double, 2>{d.u0, d.u1};
  }
  std::string describe() const override {
    return (fixed_u_ ? "u=" : "v=") + number(at_) + " on " + patch_->describe();
  }

 private:
  template <class T>
  CurveJet<T> jet_of(const T& s) const {
    const PatchJet<T> j = fixed_u_ ? patch_->jet(T(at_), s) : patch_->jet(s, T(at_));
    return {j.p, fixed_u_ ? j.pv : j.pu};
  }
  std::shared_ptr<const ParametricPatch> patch_;
  bool fixed_u_;
  double at_;
};

// --- 3-vectors and 3x3 matrices over I --------------------------------------------------------------

template <class T>
using V3 = std::array<T, 3>;
template <class T>
using M3 = std::array<std::array<T, 3>, 3>;

// The inverse of a double matrix by the adjugate (nullopt: singular or not finite).
std::optional<M3<double>> inverse(const M3<double>& a) {
  M3<double> c;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      const std::size_t i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      c[j][i] = a[i1][j1] * a[i2][j2] - a[i1][j2] * a[i2][j1];  // transposed cofactor
    }
  const double det = a[0][0] * c[0][0] + a[0][1] * c[1][0] + a[0][2] * c[2][0];
  if (!(std::isfinite(det) && det != 0.0)) return std::nullopt;
  for (auto& row : c)
    for (double& x : row) x /= det;
  return c;
}

// The patch's jet over I: the virtual jet() for double, Interval and BigInterval, and the
// internal upward-rounding one for Up (the built-in patches).
template <class I>
PatchJet<I> patch_jet(const ParametricPatch& p, const I& u, const I& v) {
  return p.jet(u, v);
}
PatchJet<detail::Up> patch_jet(const ParametricPatch& p, const detail::Up& u, const detail::Up& v) {
  return detail::Upward::of(p)->up_jet(u, v);  // (only for patches that have it: the fast path's)
}

// The patch system's residual and Jacobian over the box w = (u, v, s), for the line l.
template <class I>
struct PatchSystem {
  const ParametricPatch& patch;
  const detail::Line<I>& line;
  V3<I> residual(const V3<I>& w) const {
    const PatchJet<I> j = patch_jet(patch, w[0], w[1]);
    return {j.p[0] - line.o.x - w[2] * line.n.x, j.p[1] - line.o.y - w[2] * line.n.y,
            j.p[2] - line.o.z - w[2] * line.n.z};
  }
  M3<I> jacobian(const V3<I>& w) const {
    const PatchJet<I> j = patch_jet(patch, w[0], w[1]);
    const I zero(0.0);
    return {{{j.pu[0], j.pv[0], zero - line.n.x}, {j.pu[1], j.pv[1], zero - line.n.y}, {j.pu[2], j.pv[2], zero - line.n.z}}};
  }
};

template <class I>
M3<double> middle_matrix(const M3<I>& a) {
  M3<double> m;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      const Interval x = outward(a[i][j]);
      m[i][j] = x.lo() / 2 + x.hi() / 2;
    }
  return m;
}

// E = I - Y J, and its infinity norm rounded up.
template <class I>
M3<I> defect(const M3<double>& y, const M3<I>& jac) {
  M3<I> e;
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j) {
      I sum(i == j ? 1.0 : 0.0);
      for (std::size_t k = 0; k < 3; ++k) sum = sum - I(y[i][k]) * jac[k][j];
      e[i][j] = sum;
    }
  return e;
}

// The infinity norm of D^-1 E D, rounded up, D = diag(d) (d > 0): the unknowns measured in units of
// d, so that the test does not depend on their scales (t is in units of 1 / |n|, which may be
// 1e12 times u's). I - D^-1 Y J D = D^-1 (I - Y J) D, so a norm below 1 still proves every
// matrix of J regular.
template <class I>
double norm_inf_up(const M3<I>& e, const V3<double>& d) {
  double best = 0;
  for (std::size_t i = 0; i < 3; ++i) {
    Interval sum(0.0);
    for (std::size_t j = 0; j < 3; ++j) {
      const Interval o = outward(e[i][j]);
      sum = sum + Interval(std::max(std::fabs(o.lo()), std::fabs(o.hi()))) * Interval(d[j]) / Interval(d[i]);
    }
    best = std::max(best, sum.hi());
  }
  return std::isnan(best) ? INFINITY : best;
}

// Krawczyk's operator over the box w about its middle point.
template <class I>
std::optional<V3<I>> krawczyk(const PatchSystem<I>& f, const V3<I>& w) {
  V3<I> m;
  V3<double> md;
  for (std::size_t i = 0; i < 3; ++i) {
    m[i] = middle_of(w[i]);
    const Interval o = outward(m[i]);
    md[i] = o.lo() / 2 + o.hi() / 2;
    m[i] = I(md[i]);
  }
  const M3<I> jac = f.jacobian(w);
  const std::optional<M3<double>> y = inverse(middle_matrix(jac));
  if (!y) return std::nullopt;
  const V3<I> fm = f.residual(m);
  const M3<I> e = defect(*y, jac);
  V3<I> k;
  for (std::size_t i = 0; i < 3; ++i) {
    I sum = m[i];
    for (std::size_t j = 0; j < 3; ++j) sum = sum - I((*y)[i][j]) * fm[j] + e[i][j] * (w[j] - m[j]);
    k[i] = sum;
  }
  return k;
}

template <class I>
bool box_inside(const V3<I>& a, const V3<I>& b) {
  return inside(a[0], b[0]) && inside(a[1], b[1]) && inside(a[2], b[2]);
}
template <class I>
bool box_overlap(const V3<I>& a, const V3<I>& b) {
  return overlap(a[0], b[0]) && overlap(a[1], b[1]) && overlap(a[2], b[2]);
}
template <class I>
V3<I> box_common(const V3<I>& a, const V3<I>& b) {
  return {common(a[0], b[0]), common(a[1], b[1]), common(a[2], b[2])};
}
template <class I>
V3<I> box_hull(const V3<I>& a, const V3<I>& b) {
  return {hull(a[0], b[0]), hull(a[1], b[1]), hull(a[2], b[2])};
}
// At most one root in the box: the Jacobian's enclosure is regular there.
template <class I>
bool one_to_one(const PatchSystem<I>& f, const V3<I>& w) {
  const M3<I> jac = f.jacobian(w);
  const std::optional<M3<double>> y = inverse(middle_matrix(jac));
  V3<double> d;
  for (std::size_t i = 0; i < 3; ++i) {
    d[i] = width_of(w[i]);
    if (!(d[i] > 0 && std::isfinite(d[i]))) return false;
  }
  return y && norm_inf_up(defect(*y, jac), d) < 1.0;
}

enum class BoxVerdict { none, one, unknown };

// What Krawczyk proves about the box w: no root, exactly one (its enclosure in root), or unknown;
// a few steps w <- K(w) n w first when the box shrinks.
template <class I>
BoxVerdict classify_box(const PatchSystem<I>& f, V3<I> w, V3<I>& root) {
  const V3<I> fw = f.residual(w);
  if (!zero_in(fw[0]) || !zero_in(fw[1]) || !zero_in(fw[2])) return BoxVerdict::none;
  for (int step = 0; step < 6; ++step) {
    const std::optional<V3<I>> k = krawczyk(f, w);
    if (!k || unbounded((*k)[0]) || unbounded((*k)[1]) || unbounded((*k)[2])) return BoxVerdict::unknown;
    if (box_inside(*k, w)) {
      root = *k;
      // Tighten while it shrinks: each K of a box holding the root holds it (and Krawczyk's
      // operator contracts quadratically once the box is small).
      for (int j = 0; j < 30; ++j) {
        const std::optional<V3<I>> again = krawczyk(f, root);
        if (!again || !box_overlap(*again, root)) break;
        const V3<I> next = box_common(*again, root);
        bool smaller = false;
        for (std::size_t i = 0; i < 3; ++i) smaller = smaller || width_of(next[i]) < width_of(root[i]);
        root = next;
        if (!smaller) break;
      }
      return BoxVerdict::one;
    }
    if (!box_overlap(*k, w)) return BoxVerdict::none;
    const V3<I> both = box_common(*k, w);
    double shrink = 0;
    for (std::size_t i = 0; i < 3; ++i) shrink = std::max(shrink, width_of(both[i]) / std::max(width_of(w[i]), 1e-300));
    w = both;
    if (shrink > 0.9) return BoxVerdict::unknown;
  }
  return BoxVerdict::unknown;
}

template <class I>
struct BoxRoots {
  std::vector<V3<I>> found;
  bool undecided = false;
  bool capped = false;
  double undecided_nearest = INFINITY;  // as in detail::Roots
  double best_far = INFINITY;
};

// The roots in the window: the fast path (the window one-to-one, Krawczyk next to Newton's
// point), else boxes proven empty, proven to hold one root, or split along their widest side.
template <class I>
BoxRoots<I> find_patch_roots(const PatchSystem<I>& f, const V3<I>& window, const V3<double>& newton,
                             bool newton_ok, const V3<double>& scale, std::size_t max_boxes, int bits) {
  BoxRoots<I> r;
  const auto in_window = [&](const V3<double>& w) {
    for (std::size_t i = 0; i < 3; ++i)
      if (!outward(window[i]).contains(w[i])) return false;
    return true;
  };
  if (newton_ok && in_window(newton) && one_to_one(f, window)) {
    // One Krawczyk step on a small box about Newton's point proves the root when K lies strictly
    // inside the box (and K is then about as tight as F's enclosure at the point).
    double k = 0x1p-40;
    for (int step = 0; step < 10; ++step, k *= 64) {
      V3<I> near;
      for (std::size_t i = 0; i < 3; ++i) near[i] = padded(I(newton[i]), k * scale[i], window[i]);
      const std::optional<V3<I>> kw = krawczyk(f, near);
      if (!kw) break;
      if (box_inside(*kw, near)) {
        r.found.push_back(*kw);
        r.best_far = detail::far_from((*kw)[2], 0.0);
        return r;
      }
    }
  }
  // Nearest to the triangle's plane (|t| smallest) first; with two roots found, boxes farther than
  // the nearest root are not examined (as in detail::find_roots).
  std::vector<V3<I>> todo{window};
  const double narrowest = std::ldexp(1.0, bits <= 53 ? -40 : 13 - bits);
  std::size_t best = 0;
  for (std::size_t boxes = 0; !todo.empty(); ++boxes) {
    std::size_t next = 0;
    double key = INFINITY;
    for (std::size_t i = 0; i < todo.size(); ++i) {
      const double k = detail::near_to(todo[i][2], 0.0);
      if (k < key || i == 0) {
        key = k;
        next = i;
      }
    }
    if (r.found.size() >= 2 && key > r.best_far) break;
    if (boxes > max_boxes) {
      r.undecided = r.capped = true;
      r.undecided_nearest = std::min(r.undecided_nearest, key);
      break;
    }
    const V3<I> box = std::move(todo[next]);
    todo.erase(todo.begin() + static_cast<std::ptrdiff_t>(next));
    V3<I> wide;
    for (std::size_t i = 0; i < 3; ++i) wide[i] = padded(box[i], width_of(box[i]) / 64, window[i]);
    V3<I> root;
    const BoxVerdict v = classify_box(f, wide, root);
    if (v == BoxVerdict::none) continue;
    if (v == BoxVerdict::one) {
      bool known = false;
      for (V3<I>& k : r.found)
        if (box_overlap(k, root)) {
          known = true;
          if (one_to_one(f, box_hull(k, root))) {
            k = box_common(k, root);
          } else {
            r.undecided = true;
            r.undecided_nearest = std::min(r.undecided_nearest, detail::near_to(root[2], 0.0));
          }
        }
      if (!known) r.found.push_back(root);
      for (std::size_t i = 0; i < r.found.size(); ++i)
        if (best >= r.found.size() || detail::near_to(r.found[i][2], 0.0) < detail::near_to(r.found[best][2], 0.0))
          best = i;
      r.best_far = detail::far_from(r.found[best][2], 0.0);
      continue;
    }
    // Split the side widest relative to the window.
    std::size_t side_i = 0;
    double widest = -1;
    for (std::size_t i = 0; i < 3; ++i) {
      const double rel = width_of(box[i]) / scale[i];
      if (rel > widest) {
        widest = rel;
        side_i = i;
      }
    }
    I left, right;
    if (widest <= narrowest || !halves(box[side_i], left, right)) {
      r.undecided = true;
      r.undecided_nearest = std::min(r.undecided_nearest, key);
      continue;
    }
    V3<I> a = box, b = box;
    a[side_i] = left;
    b[side_i] = right;
    todo.push_back(std::move(b));
    todo.push_back(std::move(a));
  }
  return r;
}

// The answer from a proven root enclosure (U, V, S) and the center's box (the common part of
// o + S n and P(U, V)), `roots` roots in all.
void patch_answer_from(const ParametricPatch& patch, const Interval box[3], const Interval& U, const Interval& V,
                       const Interval& S, std::size_t roots, const V3<double>& newton, bool newton_ok,
                       SurfaceCenter& out) {
  Point3 p{NAN, NAN, NAN};
  Point2 uv{U.lo() / 2 + U.hi() / 2, V.lo() / 2 + V.hi() / 2};
  double s = S.lo() / 2 + S.hi() / 2;
  if (newton_ok && U.contains(newton[0]) && V.contains(newton[1]) && S.contains(newton[2])) {
    p = patch.point(newton[0], newton[1]);
    uv = {newton[0], newton[1]};
    s = newton[2];
  }
  p = detail::inside_or_middle(box, p);
  out.bound = detail::farthest_in_box(box, p);
  if (!std::isfinite(out.bound)) {
    out.bound = INFINITY;
    out.status = CenterStatus::uncertain;
    return;
  }
  out.point = p;
  out.parameters = uv;
  out.t = s;
  out.status = roots >= 2 ? CenterStatus::several_roots : CenterStatus::certified;
}

// The center's box from a root enclosure: the common part of o + S n and P(U, V) (false: they
// do not meet, which rounding cannot cause; nothing is claimed then).
template <class I>
bool center_box(const ParametricPatch& patch, const detail::Line<I>& l, const V3<I>& root, Interval box[3]) {
  const IBox3<I> on_line = detail::along(l, root[2]);
  const PatchJet<I> j = patch_jet(patch, root[0], root[1]);
  const I* line_c[3] = {&on_line.x, &on_line.y, &on_line.z};
  for (std::size_t i = 0; i < 3; ++i) {
    const Interval a = outward(*line_c[i]), b = outward(j.p[i]);
    if (!overlap(a, b)) return false;
    box[i] = common(a, b);
  }
  return true;
}

// The answer from decided roots: the one nearest the triangle's plane (smallest |s|).
template <class I>
void patch_answer(const ParametricPatch& patch, const detail::Line<I>& l, const BoxRoots<I>& r,
                  const V3<double>& newton, bool newton_ok, SurfaceCenter& out) {
  if (r.found.empty()) {
    out.status = CenterStatus::no_root;
    return;
  }
  const V3<I>* best = &r.found.front();
  for (const V3<I>& f : r.found)
    if (nearest(f[2]) < nearest((*best)[2])) best = &f;
  Interval box[3];
  if (!center_box(patch, l, *best, box)) {
    out.status = CenterStatus::uncertain;
    return;
  }
  patch_answer_from(patch, box, outward((*best)[0]), outward((*best)[1]), outward((*best)[2]), r.found.size(), newton,
                    newton_ok, out);
}

// No root of f in the box w, proven by subdividing it into boxes whose residual enclosure misses 0
// (at most `budget` boxes, none narrower than `finest` times w's widths).
template <class I>
bool exclude(const PatchSystem<I>& f, const V3<I>& w, std::size_t& budget, double finest) {
  std::vector<V3<I>> todo{w};
  V3<double> full;
  for (std::size_t i = 0; i < 3; ++i) full[i] = width_of(w[i]);
  while (!todo.empty()) {
    if (budget == 0) return false;
    --budget;
    const V3<I> box = std::move(todo.back());
    todo.pop_back();
    const V3<I> r = f.residual(box);
    if (!zero_in(r[0]) || !zero_in(r[1]) || !zero_in(r[2])) continue;
    std::size_t side = 0;
    double widest = -1;
    for (std::size_t i = 0; i < 3; ++i) {
      const double rel = full[i] > 0 ? width_of(box[i]) / full[i] : 0;
      if (rel > widest) {
        widest = rel;
        side = i;
      }
    }
    if (widest <= finest) return false;
    const double mid = box[side].lo() / 2 + box[side].hi() / 2;
    if (!(mid > box[side].lo() && mid < box[side].hi())) return false;
    V3<I> a = box, b = box;
    a[side] = I(box[side].lo(), mid);
    b[side] = I(mid, box[side].hi());
    todo.push_back(std::move(a));
    todo.push_back(std::move(b));
  }
  return true;
}

// The fast path, with the rounding mode upward (detail/upward.hpp): one Krawczyk step on a small box
// about Newton's point, strictly inside that box, proves a root X. The window holds no other when
// its Jacobian enclosure is regular (at most one root); otherwise, when a box B around X is regular
// and the rest of the window, cut into six boxes around B, is proven free of roots. Writes the
// center's box and the root's enclosure (exact conversions); false leaves it to the general search.
bool fast_patch_proof(const ParametricPatch& s, const Triangle3& t, const detail::DoubleLine& dl,
                      const V3<double>& lo, const V3<double>& hi, const V3<double>& newton, const V3<double>& scale,
                      Interval box[3], Interval root[3]) {
  const detail::RoundUpward upward;
  const detail::Line<Up> l = dl.bounded ? detail::bounded_line(dl) : detail::enclose_line<Up>(t);
  if (l.den.sign() != UncertainSign::positive) return false;
  const PatchSystem<Up> f{s, l};
  const V3<Up> window{Up(lo[0], hi[0]), Up(lo[1], hi[1]), Up(lo[2], hi[2])};
  // newton -+ k scale within the window.
  const auto around = [&](double k) {
    V3<Up> b;
    for (std::size_t i = 0; i < 3; ++i)
      b[i] = Up(std::max(lo[i], -((-newton[i]) + k * scale[i])), std::min(hi[i], newton[i] + k * scale[i]));
    return b;
  };
  std::optional<V3<Up>> found;
  double k = 0x1p-40;
  for (int step = 0; step < 10 && !found; ++step, k *= 64) {
    const V3<Up> near = around(k);
    const std::optional<V3<Up>> kw = krawczyk(f, near);
    if (!kw) return false;
    if (box_inside(*kw, near)) found = kw;
  }
  if (!found) return false;
  if (!one_to_one(f, window)) {
    // The largest regular box about Newton's point, growing by 4 from the proof's box.
    V3<Up> regular = around(k / 64);
    for (double g = k / 16; g < 1; g *= 4) {
      const V3<Up> next = around(g);
      if (!one_to_one(f, next)) break;
      regular = next;
    }
    if (!one_to_one(f, regular) || !box_inside(*found, regular)) return false;
    // The window less the regular box: below and above it along u, then along v within its u
    // range, then along t within its u and v ranges.
    std::size_t budget = 200;
    V3<Up> rest = window;
    for (std::size_t i = 0; i < 3; ++i) {
      if (window[i].lo() < regular[i].lo()) {
        V3<Up> below = rest;
        below[i] = Up(window[i].lo(), regular[i].lo());
        if (!exclude(f, below, budget, 1.0 / 64)) return false;
      }
      if (regular[i].hi() < window[i].hi()) {
        V3<Up> above = rest;
        above[i] = Up(regular[i].hi(), window[i].hi());
        if (!exclude(f, above, budget, 1.0 / 64)) return false;
      }
      rest[i] = regular[i];
    }
  }
  if (!center_box(s, l, *found, box)) return false;
  for (std::size_t i = 0; i < 3; ++i) root[i] = (*found)[i].interval();
  return true;
}

// The equidistance system of the fast path (with the rounding mode upward): the center is the
// point P(u, v) equidistant from a, b and c (|P - a|^2 - |P - b|^2 = 2B . (P - a) - |B|^2), the
// root of
//   H(u, v) = (2B . (P - a) - |B|^2, 2C . (P - a) - |C|^2),   B = b - a, C = c - a (exact data),
// with Jacobian J = [2B . P_u, 2B . P_v; 2C . P_u, 2C . P_v]. Y is the inverse of J's middle at
// Newton's w0 = (u0, v0); Krawczyk's operator over a box X holding w0 is
//   K(X) = w0 - Y H(w0) + (I - Y J(X)) (X - w0).
// By the mean value form, every root in X lies in K(X); K(X) strictly inside X proves exactly one
// root in X.
struct Equidistant {
  const ParametricPatch& patch;
  Up ax, ay, az;
  V3<Up> B, C;
  Up b2, c2;
  double w0[2];
  double y[2][2];
  Up z[2];  // Y H(w0)

  Equidistant(const ParametricPatch& s, const Triangle3& t, double u0, double v0)
      : patch(s), ax(t.a.x), ay(t.a.y), az(t.a.z), B{Up(t.b.x) - ax, Up(t.b.y) - ay, Up(t.b.z) - az},
        C{Up(t.c.x) - ax, Up(t.c.y) - ay, Up(t.c.z) - az}, b2(square(B[0]) + square(B[1]) + square(B[2])),
        c2(square(C[0]) + square(C[1]) + square(C[2])), w0{u0, v0}, y{}, z{} {}
  static Up dot(const V3<Up>& x, const Up& p0, const Up& p1, const Up& p2) { return x[0] * p0 + x[1] * p1 + x[2] * p2; }
  static double mid(const Up& x) { return x.lo() / 2 + x.hi() / 2; }
  // H over the box of the jet j (from its P).
  std::array<Up, 2> residual(const PatchJet<Up>& j) const {
    const Up dx = j.p[0] - ax, dy = j.p[1] - ay, dz = j.p[2] - az;
    const Up hb = dot(B, dx, dy, dz), hc = dot(C, dx, dy, dz);
    return {(hb + hb) - b2, (hc + hc) - c2};
  }
  // Y and Y H(w0) from the jet at w0; false when J's middle is singular.
  bool prepare(const PatchJet<Up>& j0) {
    const double pu[3] = {mid(j0.pu[0]), mid(j0.pu[1]), mid(j0.pu[2])}, pv[3] = {mid(j0.pv[0]), mid(j0.pv[1]), mid(j0.pv[2])};
    const double bm[3] = {mid(B[0]), mid(B[1]), mid(B[2])}, cm[3] = {mid(C[0]), mid(C[1]), mid(C[2])};
    const double j00 = 2 * (bm[0] * pu[0] + bm[1] * pu[1] + bm[2] * pu[2]), j01 = 2 * (bm[0] * pv[0] + bm[1] * pv[1] + bm[2] * pv[2]);
    const double j10 = 2 * (cm[0] * pu[0] + cm[1] * pu[1] + cm[2] * pu[2]), j11 = 2 * (cm[0] * pv[0] + cm[1] * pv[1] + cm[2] * pv[2]);
    const double det = j00 * j11 - j01 * j10;
    if (!(std::isfinite(det) && det != 0.0)) return false;
    y[0][0] = j11 / det, y[0][1] = -j01 / det, y[1][0] = -j10 / det, y[1][1] = j00 / det;
    const std::array<Up, 2> h = residual(j0);
    z[0] = scaled(h[0], y[0][0]) + scaled(h[1], y[0][1]);
    z[1] = scaled(h[0], y[1][0]) + scaled(h[1], y[1][1]);
    return true;
  }
  // K over the box (U, V) (holding w0) from the jet j over it, and q = ||I - Y J(X)||_inf.
  void krawczyk(const Up& U, const Up& V, const PatchJet<Up>& j, Up& k0, Up& k1, double& q) const {
    const Up a00 = dot(B, j.pu[0], j.pu[1], j.pu[2]), a01 = dot(B, j.pv[0], j.pv[1], j.pv[2]);
    const Up a10 = dot(C, j.pu[0], j.pu[1], j.pu[2]), a11 = dot(C, j.pv[0], j.pv[1], j.pv[2]);
    const Up J00 = a00 + a00, J01 = a01 + a01, J10 = a10 + a10, J11 = a11 + a11;
    const Up m00 = Up(1.0) - (scaled(J00, y[0][0]) + scaled(J10, y[0][1]));
    const Up m01 = Up(0.0) - (scaled(J01, y[0][0]) + scaled(J11, y[0][1]));
    const Up m10 = Up(0.0) - (scaled(J00, y[1][0]) + scaled(J10, y[1][1]));
    const Up m11 = Up(1.0) - (scaled(J01, y[1][0]) + scaled(J11, y[1][1]));
    const Up du = U - Up(w0[0]), dv = V - Up(w0[1]);
    k0 = Up(w0[0]) - z[0] + (m00 * du + m01 * dv);
    k1 = Up(w0[1]) - z[1] + (m10 * du + m11 * dv);
    const auto mag = [](const Up& x) { return std::max(std::fabs(x.lo()), std::fabs(x.hi())); };
    q = std::max(mag(m00) + mag(m01), mag(m10) + mag(m11));
  }
  // No root in the box (U, V): H's enclosure misses 0, first as evaluated over the box, then in
  // the mean value form H(m) + J(box) (box - m) about the box's middle m; else the box is cut in
  // halves (along the side widest relative to `extent`), up to `budget` jets in all.
  bool exclude(const Up& U, const Up& V, const double extent[2], int& budget) const {
    std::vector<std::array<Up, 2>> todo{{U, V}};
    while (!todo.empty()) {
      if ((budget -= 2) < 0) return false;
      const std::array<Up, 2> box = todo.back();
      todo.pop_back();
      const PatchJet<Up> j = patch_jet(patch, box[0], box[1]);
      const std::array<Up, 2> h = residual(j);
      if (!detail::zero_in(h[0]) || !detail::zero_in(h[1])) continue;
      const double mu = mid(box[0]), mv = mid(box[1]);
      const std::array<Up, 2> hm = residual(patch_jet(patch, Up(mu), Up(mv)));
      const Up du = box[0] - Up(mu), dv = box[1] - Up(mv);
      const Up a00 = dot(B, j.pu[0], j.pu[1], j.pu[2]), a01 = dot(B, j.pv[0], j.pv[1], j.pv[2]);
      const Up a10 = dot(C, j.pu[0], j.pu[1], j.pu[2]), a11 = dot(C, j.pv[0], j.pv[1], j.pv[2]);
      const Up c0 = hm[0] + (a00 + a00) * du + (a01 + a01) * dv, c1 = hm[1] + (a10 + a10) * du + (a11 + a11) * dv;
      if (!detail::zero_in(c0) || !detail::zero_in(c1)) continue;
      const std::size_t side = width_of(box[0]) / extent[0] >= width_of(box[1]) / extent[1] ? 0 : 1;
      const double m = mid(box[side]);
      if (!(m > box[side].lo() && m < box[side].hi())) return false;
      std::array<Up, 2> a = box, b = box;
      a[side] = Up(box[side].lo(), m);
      b[side] = Up(m, box[side].hi());
      todo.push_back(a);
      todo.push_back(b);
    }
    return true;
  }
};

// The fast path, with the rounding mode upward, on the window W x T (W the (u, v) box):
//   - K(W) strictly inside W: one root in W (when K is not inside, every root is still in K, so W
//     shrinks to K's common part with it and the test repeats, a few times while it shrinks);
//   - otherwise a box R about w0 with K(R) strictly inside R (the largest of w0 -+ 0.35 2^-k W's
//     extent, k = 0, 1, 2, ...: one root in R), and the rest of W, in four boxes around R, proven
//     free of roots (exclude()).
// With the root w* in the proven box X and q = ||I - Y J(X)||_inf < 1, the mean value form
// w* - w0 = -Y H(w0) + (I - Y J~)(w* - w0) gives |w* - w0|_inf <= |Y H(w0)|_inf / (1 - q) =: delta
// (else delta from K(X) itself). Every root of H in W is the (u, v) of one center in W x R (a center
// is on the line), so W x T holds exactly that center when its t = n* . (x* - o*) / |n*|^2,
// enclosed over the center's box, lies strictly inside T. The center's box: P(w0)'s enclosure
// grown by (|P_u| + |P_v|) delta per coordinate (over X). Two jets (at w0 and over W) when K(W) is
// inside W at once. Writes the answer; false leaves it to the general search.
[[gnu::flatten]] bool fast_equidistant(const ParametricPatch& s, const Triangle3& t, const detail::DoubleLine& dl,
                                       const V3<double>& lo, const V3<double>& hi, const V3<double>& newton,
                                       SurfaceCenter& out) {
  if (!dl.bounded) return false;
  const detail::RoundUpward upward;
  Equidistant e(s, t, newton[0], newton[1]);
  const PatchJet<Up> j0 = patch_jet(s, Up(newton[0]), Up(newton[1]));
  if (!e.prepare(j0)) return false;
  const auto holds_w0 = [&](double ul, double uh, double vl, double vh) {
    return ul <= newton[0] && newton[0] <= uh && vl <= newton[1] && newton[1] <= vh;
  };
  Up U(lo[0], hi[0]), V(lo[1], hi[1]), k0, k1;
  PatchJet<Up> jx = patch_jet(s, U, V);
  double q = INFINITY;
  bool proven = false;
  for (int round = 0; round < 4; ++round) {
    e.krawczyk(U, V, jx, k0, k1, q);
    if (detail::inside(k0, U) && detail::inside(k1, V)) {
      proven = true;
      break;
    }
    const double ul = std::max(U.lo(), k0.lo()), uh = std::min(U.hi(), k0.hi());
    const double vl = std::max(V.lo(), k1.lo()), vh = std::min(V.hi(), k1.hi());
    if (!holds_w0(ul, uh, vl, vh)) return false;
    if (uh - ul > 0.9 * (U.hi() - U.lo()) && vh - vl > 0.9 * (V.hi() - V.lo())) break;  // not shrinking
    U = Up(ul, uh);
    V = Up(vl, vh);
    jx = patch_jet(s, U, V);
  }
  if (!proven) {
    // A regular box R about w0, then the rest of the window (U, V) excluded.
    const double extent[2] = {U.hi() - U.lo(), V.hi() - V.lo()};
    Up RU, RV;
    for (double k = 0.35; k > 0x1p-30 && !proven; k *= 0.5) {
      RU = Up(std::max(U.lo(), -((-newton[0]) + k * extent[0])), std::min(U.hi(), newton[0] + k * extent[0]));
      RV = Up(std::max(V.lo(), -((-newton[1]) + k * extent[1])), std::min(V.hi(), newton[1] + k * extent[1]));
      jx = patch_jet(s, RU, RV);
      e.krawczyk(RU, RV, jx, k0, k1, q);
      proven = detail::inside(k0, RU) && detail::inside(k1, RV);
    }
    if (!proven) return false;
    int budget = 32;
    if (U.lo() < RU.lo() && !e.exclude(Up(U.lo(), RU.lo()), V, extent, budget)) return false;
    if (RU.hi() < U.hi() && !e.exclude(Up(RU.hi(), U.hi()), V, extent, budget)) return false;
    if (V.lo() < RV.lo() && !e.exclude(RU, Up(V.lo(), RV.lo()), extent, budget)) return false;
    if (RV.hi() < V.hi() && !e.exclude(RU, Up(RV.hi(), V.hi()), extent, budget)) return false;
  }
  // delta: from q when below 1, else from K itself.
  const auto mag = [](const Up& x) { return std::max(std::fabs(x.lo()), std::fabs(x.hi())); };
  double delta = std::max({k0.hi() - newton[0], newton[0] - k0.lo(), k1.hi() - newton[1], newton[1] - k1.lo()});
  if (q < 1) delta = std::min(delta, std::max(mag(e.z[0]), mag(e.z[1])) / (-(q - 1)));  // (-(q - 1) <= 1 - q)
  // The center's box (jx is over the proven box, which holds w0 and w*), and t over it.
  Up x[3];
  for (std::size_t i = 0; i < 3; ++i) {
    const double reach = (mag(jx.pu[i]) + mag(jx.pv[i])) * delta;
    x[i] = j0.p[i] + Up(-reach, reach);
  }
  const detail::Line<Up> l = detail::bounded_line(dl);
  const Up num = l.n.x * (x[0] - l.o.x) + l.n.y * (x[1] - l.o.y) + l.n.z * (x[2] - l.o.z);
  const Up tt = num / (square(l.n.x) + square(l.n.y) + square(l.n.z));
  if (!(detail::inside(tt, Up(lo[2], hi[2])))) return false;
  // The point: P(w0)'s middle (inside the box); the bound: the farthest corner, rounded up.
  const Point3 p{Equidistant::mid(j0.p[0]), Equidistant::mid(j0.p[1]), Equidistant::mid(j0.p[2])};
  double far[3];
  for (std::size_t i = 0; i < 3; ++i) {
    const double pi = (&p.x)[i];
    if (!(x[i].lo() <= pi && pi <= x[i].hi())) return false;
    far[i] = std::max(x[i].hi() - pi, pi - x[i].lo());
  }
  const double bound = std::sqrt(far[0] * far[0] + far[1] * far[1] + far[2] * far[2]);
  if (!std::isfinite(bound)) return false;
  out.point = p;
  out.bound = bound;
  out.parameters = {newton[0], newton[1]};
  out.t = newton[2];
  out.status = CenterStatus::certified;
  return true;
}

template <class I>
V3<I> window_of(const V3<double>& lo, const V3<double>& hi) {
  return {I(lo[0], hi[0]), I(lo[1], hi[1]), I(lo[2], hi[2])};
}

}  // namespace

PatchJet<BigInterval> ParametricPatch::jet(const BigInterval&, const BigInterval&) const {
  throw Error(describe() + ": no MPFR enclosure of the patch is available");
}
Point3 ParametricPatch::point(double u, double v) const {
  const PatchJet<double> j = jet(u, v);
  return {j.p[0], j.p[1], j.p[2]};
}
CurveJet<BigInterval> SurfaceCurve::jet(const BigInterval&) const {
  throw Error(describe() + ": no MPFR enclosure of the curve is available");
}
Point3 SurfaceCurve::point(double s) const {
  const CurveJet<double> j = jet(s);
  return {j.p[0], j.p[1], j.p[2]};
}

std::shared_ptr<const ParametricPatch> cylinder_patch(double r, double height) {
  require(r > 0 && height > 0 && std::isfinite(r) && std::isfinite(height),
          "cylinder: the radius and the height must be positive and finite");
  return std::make_shared<Cylinder>(r, height);
}

std::shared_ptr<const ParametricPatch> torus_patch(double R, double r, PatchDomain d) {
  require(R > r && r > 0 && std::isfinite(R), "torus_patch: the radii must satisfy R > r > 0 and be finite");
  require(d.u0 < d.u1 && d.v0 < d.v1 && std::isfinite(d.u0) && std::isfinite(d.u1) && std::isfinite(d.v0) &&
              std::isfinite(d.v1),
          "torus_patch: the parameter rectangle must be finite and not empty");
  const double turn = 2 * std::numbers::pi;
  if (d.u1 - d.u0 >= turn) d.u_periodic = true;
  if (d.v1 - d.v0 >= turn) d.v_periodic = true;
  return std::make_shared<TorusPatch>(R, r, d);
}

std::shared_ptr<const ParametricPatch> wing_patch(int naca, double chord, double span) {
  require(naca >= 1 && naca <= 9999 && naca % 100 != 0, "wing: the NACA code must be 0001..9999 with a thickness");
  const int m = naca / 1000, p = (naca / 100) % 10;
  require((m == 0) == (p == 0), "wing: a NACA code with camber needs its position (the second digit), and only then");
  require(chord > 0 && span > 0 && std::isfinite(chord) && std::isfinite(span),
          "wing: the chord and the span must be positive and finite");
  return std::make_shared<Wing>(naca, chord, span);
}

std::shared_ptr<const SurfaceCurve> sphere_circle(double r, double theta) {
  require(r > 0 && std::isfinite(r) && theta > 0 && theta < std::numbers::pi,
          "sphere circle: the radius must be positive and the angle strictly between 0 and pi");
  return std::make_shared<SphereCircle>(r, theta);
}

std::shared_ptr<const SurfaceCurve> iso_u_line(std::shared_ptr<const ParametricPatch> patch, double u) {
  require(patch != nullptr && std::isfinite(u), "iso_u_line: a patch and a finite u are needed");
  return std::make_shared<IsoLine>(std::move(patch), true, u);
}

std::shared_ptr<const SurfaceCurve> iso_v_line(std::shared_ptr<const ParametricPatch> patch, double v) {
  require(patch != nullptr && std::isfinite(v), "iso_v_line: a patch and a finite v are needed");
  return std::make_shared<IsoLine>(std::move(patch), false, v);
}

std::shared_ptr<const SurfaceCurve> airfoil_section(int naca, double chord, double span, double z) {
  require(z >= 0 && z <= span, "airfoil section: the station must lie within the span");
  return iso_v_line(wing_patch(naca, chord, span), z);
}

SurfaceCenter surface_circumcenter(const ParametricPatch& s, const Triangle3& t, const std::array<Point2, 3>& params,
                                   double range_factor) {
  const detail::DoubleLine dl = detail::double_line(t, range_factor, "surface_circumcenter");
  for (const Point2& q : params)
    require(std::isfinite(q.x) && std::isfinite(q.y), "surface_circumcenter: a parameter is not finite");
  SurfaceCenter out;
  out.point = {NAN, NAN, NAN};
  out.bound = INFINITY;
  if (!dl.ok) {  // (a triangle too flat for doubles: no window can be formed)
    detail::require_not_collinear(t, "surface_circumcenter");
    return out;
  }

  // Newton in doubles on (u, v, s) from the parameters' mean and the triangle's plane.
  const PatchDomain d = s.domain();
  V3<double> w{(params[0].x + params[1].x + params[2].x) / 3, (params[0].y + params[1].y + params[2].y) / 3, 0.0};
  const PatchJet<double> at_mean = s.jet(w[0], w[1]);
  bool newton_ok = false;
  double last = INFINITY;
  for (int k = 0; k < 40; ++k) {
    const PatchJet<double> j = k == 0 ? at_mean : s.jet(w[0], w[1]);
    const M3<double> jac{{{j.pu[0], j.pv[0], -dl.n.x}, {j.pu[1], j.pv[1], -dl.n.y}, {j.pu[2], j.pv[2], -dl.n.z}}};
    const V3<double> res{j.p[0] - dl.o.x - w[2] * dl.n.x, j.p[1] - dl.o.y - w[2] * dl.n.y, j.p[2] - dl.o.z - w[2] * dl.n.z};
    const std::optional<M3<double>> y = inverse(jac);
    if (!y) break;
    double change = 0;
    for (std::size_t i = 0; i < 3; ++i) {
      const double step = (*y)[i][0] * res[0] + (*y)[i][1] * res[1] + (*y)[i][2] * res[2];
      w[i] -= step;
      change = std::max(change, std::fabs(step) / (1 + std::fabs(w[i])));
    }
    ++out.iterations;
    if (!(std::isfinite(w[0]) && std::isfinite(w[1]) && std::isfinite(w[2]))) break;
    // Converged: the steps at the rounding, or no longer shrinking (rounding noise).
    if (change <= 0x1p-50 || (k >= 3 && change > 0.5 * last)) {
      newton_ok = true;
      break;
    }
    last = change;
  }

  // The window: the parameters' box grown by its extent plus (1 + range_factor) R / |P_u| (|P_v|):
  // the center is within range_factor R of o, which is R from every vertex.
  // (The norms by sqrt, by hypot where a square may leave the normal range.)
  const auto norm = [](double x, double y, double z) {
    const double q = x * x + y * y + z * z;
    return q > 0x1p-1000 && q < 0x1p1000 ? std::sqrt(q) : std::hypot(x, y, z);
  };
  const double R = dl.reach * norm(dl.n.x, dl.n.y, dl.n.z);  // range_factor R
  const double R0 = R / range_factor;                        // R
  const double su = norm(at_mean.pu[0], at_mean.pu[1], at_mean.pu[2]), sv = norm(at_mean.pv[0], at_mean.pv[1], at_mean.pv[2]);
  const double umin = std::min({params[0].x, params[1].x, params[2].x}), umax = std::max({params[0].x, params[1].x, params[2].x});
  const double vmin = std::min({params[0].y, params[1].y, params[2].y}), vmax = std::max({params[0].y, params[1].y, params[2].y});
  const double gu = (umax - umin) + (R + R0) / su, gv = (vmax - vmin) + (R + R0) / sv;
  const V3<double> lo{d.u_periodic ? umin - gu : std::max(d.u0, umin - gu),
                      d.v_periodic ? vmin - gv : std::max(d.v0, vmin - gv), -dl.reach};
  const V3<double> hi{d.u_periodic ? umax + gu : std::min(d.u1, umax + gu),
                      d.v_periodic ? vmax + gv : std::min(d.v1, vmax + gv), dl.reach};
  if (!(lo[0] < hi[0] && lo[1] < hi[1] && std::isfinite(gu) && std::isfinite(gv))) return out;
  const V3<double> scale{hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]};

  // The fast path (the built-in patches evaluate with the rounding mode upward).
  if (newton_ok && detail::Upward::of(s) != nullptr) {
    bool in_window = true;
    for (std::size_t i = 0; i < 3; ++i) in_window = in_window && lo[i] <= w[i] && w[i] <= hi[i];
    Interval box[3], root[3];
    if (in_window && fast_equidistant(s, t, dl, lo, hi, w, out)) return out;
    if (in_window && fast_patch_proof(s, t, dl, lo, hi, w, scale, box, root)) {
      patch_answer_from(s, box, root[0], root[1], root[2], 1, w, newton_ok, out);
      return out;
    }
  }

  const detail::Line<Interval> il = detail::enclose_line<Interval>(t);
  if (il.den.sign() != UncertainSign::positive) detail::require_not_collinear(t, "surface_circumcenter");
  if (il.den.sign() == UncertainSign::positive) {
    const PatchSystem<Interval> f{s, il};
    const BoxRoots<Interval> r = find_patch_roots(f, window_of<Interval>(lo, hi), w, newton_ok, scale, 3000, 53);
    if (r.found.size() >= 2 ? r.undecided_nearest > r.best_far : !r.undecided) {
      patch_answer(s, il, r, w, newton_ok, out);
      return out;
    }
  }
  if (!s.has_big_enclosures()) return out;
  for (const int bits : retry_bits) {
    const BigInterval::Precision scope(bits);
    out.precision = bits;
    const detail::Line<BigInterval> bl = detail::enclose_line<BigInterval>(t);
    if (bl.den.sign() != UncertainSign::positive) continue;
    const PatchSystem<BigInterval> f{s, bl};
    const BoxRoots<BigInterval> r = find_patch_roots(f, window_of<BigInterval>(lo, hi), w, newton_ok, scale, 600, bits);
    if (r.found.size() >= 2 ? r.undecided_nearest > r.best_far : !r.undecided) {
      patch_answer(s, bl, r, w, newton_ok, out);
      return out;
    }
    if (r.capped) break;
  }
  return out;
}

// --- Solver 2 -----------------------------------------------------------------------------------------

namespace {

// h(s) = 2 C(s) . (q - p) + |p|^2 - |q|^2 and its slope 2 C'(s) . (q - p), p and q exact.
template <class I>
struct Equidistance {
  const SurfaceCurve& c;
  V3<I> qp;  // q - p
  I k;       // |p|^2 - |q|^2
  Equidistance(const SurfaceCurve& curve, const Point3& p, const Point3& q) : c(curve) {
    qp = {I(q.x) - I(p.x), I(q.y) - I(p.y), I(q.z) - I(p.z)};
    k = (square(I(p.x)) + square(I(p.y)) + square(I(p.z))) - (square(I(q.x)) + square(I(q.y)) + square(I(q.z)));
  }
  I value(const I& s) const {
    const CurveJet<I> j = c.jet(s);
    return I(2.0) * (j.p[0] * qp[0] + j.p[1] * qp[1] + j.p[2] * qp[2]) + k;
  }
  I slope(const I& s) const {
    const CurveJet<I> j = c.jet(s);
    return I(2.0) * (j.dp[0] * qp[0] + j.dp[1] * qp[1] + j.dp[2] * qp[2]);
  }
};

// The answer from decided roots: the root nearest the middle of the range.
template <class I>
void curve_answer(const SurfaceCurve& c, const detail::Roots<I>& r, double mid, double newton, CurvePoint& out) {
  if (r.found.empty()) {
    out.status = CenterStatus::no_root;
    return;
  }
  const I* best = &r.found.front();
  const auto distance_to_mid = [&](const I& x) { return nearest(x - I(mid)); };
  for (const I& f : r.found)
    if (distance_to_mid(f) < distance_to_mid(*best)) best = &f;
  const CurveJet<I> j = c.jet(*best);
  const Interval box[3] = {outward(j.p[0]), outward(j.p[1]), outward(j.p[2])};
  const Interval S = outward(*best);
  double s = S.lo() / 2 + S.hi() / 2;
  if (std::isfinite(newton) && S.contains(newton)) s = newton;
  const Point3 p = detail::inside_or_middle(box, c.point(s));
  out.bound = detail::farthest_in_box(box, p);
  if (!std::isfinite(out.bound)) {
    out.bound = INFINITY;
    out.status = CenterStatus::uncertain;
    return;
  }
  out.point = p;
  out.s = s;
  out.status = r.found.size() >= 2 ? CenterStatus::several_roots : CenterStatus::certified;
}

}  // namespace

CurvePoint equidistant_point(const SurfaceCurve& c, const Point3& p, const Point3& q, double sp, double sq) {
  require(is_finite(p) && is_finite(q) && std::isfinite(sp) && std::isfinite(sq),
          "equidistant_point: the points and parameters must be finite");
  require(!(p == q), "equidistant_point: the two points are the same");
  require(sp != sq, "equidistant_point: the two parameters are the same");
  CurvePoint out;
  out.point = {NAN, NAN, NAN};
  out.bound = INFINITY;
  const double lo = std::min(sp, sq), hi = std::max(sp, sq), mid = lo / 2 + hi / 2;
  // Newton in doubles from the middle.
  double s = mid;
  const Vector3 qp = q - p;
  const double k = dot(p - Point3{0, 0, 0}, p - Point3{0, 0, 0}) - dot(q - Point3{0, 0, 0}, q - Point3{0, 0, 0});
  for (int i = 0; i < 60; ++i) {
    const CurveJet<double> j = c.jet(s);
    const double h = 2 * (j.p[0] * qp.x + j.p[1] * qp.y + j.p[2] * qp.z) + k;
    const double dh = 2 * (j.dp[0] * qp.x + j.dp[1] * qp.y + j.dp[2] * qp.z);
    const double step = h / dh;
    if (!std::isfinite(step)) break;
    s -= step;
    ++out.iterations;
    if (std::fabs(step) <= 0x1p-50 * std::max(std::fabs(s), hi - lo)) break;
  }
  if (!std::isfinite(s)) s = NAN;
  {
    const Equidistance<Interval> f(c, p, q);
    const detail::Roots<Interval> r = detail::find_roots(f, Interval(lo, hi), s, (hi - lo) * 0x1p-40, 4000, mid);
    if (detail::decided(r)) {
      curve_answer(c, r, mid, s, out);
      return out;
    }
  }
  if (!c.has_big_enclosures()) return out;
  for (const int bits : retry_bits) {
    const BigInterval::Precision scope(bits);
    out.precision = bits;
    const Equidistance<BigInterval> f(c, p, q);
    const detail::Roots<BigInterval> r =
        detail::find_roots(f, BigInterval(lo, hi), s, std::ldexp(hi - lo, 13 - bits), 1000, mid);
    if (detail::decided(r)) {
      curve_answer(c, r, mid, s, out);
      return out;
    }
    if (r.capped) break;
  }
  return out;
}

}  // namespace gq
