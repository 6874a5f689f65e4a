// gq_bench_surface: the certified surface circumcenter (gq::surface_circumcenter, Chew's Solver 1)
// against plain double Newton, measured in the same run on the same random triangles.
//
//   gq_bench_surface [--reps R] [--count N] [--case NAME] [--step H] [--seed S]
//
// --case runs one surface (sphere, torus, expression, cylinder-patch, torus-patch, wing-patch) or
// one case (sphere/0.001); --step H replaces the two size classes by the parameter step H.
//
// Surfaces: the implicit sphere_surface(1), torus_surface(1, 0.3) and expression_surface("x^2 + y^2
// + z^2 - 1") (the unit sphere as text), and the parametric patches cylinder_patch(1, 1),
// torus_patch(1, 0.3) and wing_patch(2412, 1, 3) (<gq/kernel/patch.hpp>).
// Triangles: N per case (default 100,000) of random shape, with vertices on the surface at the
// parameters p, p + h (cos a, sin a), p + h (cos b, sin b) (p random, b - a between 60 and 120
// degrees), for the parameter steps h = 1e-3 and h = 0.05: the implicit surfaces through their usual
// parametrization (the sphere by polar angle, kept 0.3 rad away from the poles, and azimuth; the
// torus by its two angles), the patches at their own parameters (kept 2h inside the domain).
// Per case:
//   plain      Newton in doubles on the line of centers, o and n = (b - a) x (c - a) computed in
//              doubles (o the center of the circle through a, b, c). Implicit: g(t) = F(o + t n) by
//              the surface's double value() and gradient(), from t = 0, at most 60 steps. Patch: the
//              3 unknowns of P(u, v) - o - t n = 0, each step a 3x3 solve by Cramer's rule, from the
//              mean of the vertices' parameters and t = 0, at most 60 steps. Both stop by the
//              library's own rules (the step at rounding level, or no longer shrinking).
//   certified  gq::surface_circumcenter(surface, triangle) (implicit), or
//              gq::surface_circumcenter(patch, triangle, params) (patch), range_factor 1.
// The two loops alternate, R times each (default 3), in thread CPU time; each reports its minimum.
// "ratio, certified in doubles" times the solves certified in double intervals alone (the issue's
// figure: when double intervals suffice). The case plane-flat has nearly collinear triangles under
// the plane z = 1/4 (an expression), which mostly only the MPFR retry decides. "MPFR" are
// the solves decided only in MPFR intervals (SurfaceCenter::precision > 53, status not
// uncertain); their mean cost is timed again on their own (the same alternating minimum). The
// median bound is over the certified solves; "plain off" counts the certified solves whose plain
// Newton point is more than 1e-9 (absolute) from the certified point, or not finite. For the
// solves not certified, the info lines say how often plain Newton nevertheless ended on the surface
// within the range |t| |n| <= R, and how many of those at patch parameters outside the domain.
//
// Output: a markdown table on stdout and the machine's line; the checksum on stderr.
#include <gq/kernel/error.hpp>
#include <gq/kernel/expression.hpp>
#include <gq/kernel/geometry.hpp>
#include <gq/kernel/patch.hpp>
#include <gq/kernel/surface.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "bench_util.hpp"

namespace {

using gq::Point2;
using gq::Point3;
using gq::Triangle3;
using gq::Vector3;

constexpr double pi = std::numbers::pi;

// --- The line of centers in doubles -----------------------------------------------------------------

struct LineD {
  Point3 o;
  Vector3 n;
};

// o = a + (|u|^2 (v x n) + |v|^2 (n x u)) / (2 |n|^2), u = b - a, v = c - a, n = u x v.
LineD line_of_centers(const Triangle3& t) {
  const Vector3 u = t.b - t.a, v = t.c - t.a, n = gq::cross(u, v);
  const double k = 0.5 / gq::dot(n, n);
  const Vector3 w = gq::dot(u, u) * gq::cross(v, n) + gq::dot(v, v) * gq::cross(n, u);
  return {t.a + k * w, n};
}

// Plain Newton on g(t) = F(o + t n) from t = 0; returns t (NaN when a step is not finite).
// The stopping rule is the library's (kernel/src/surface.cpp): the step at the rounding of the
// point's coordinates, 2^-51 (max |o_i| / |n| + |t|), or no longer shrinking after three steps.
double plain_implicit(const gq::ImplicitSurface& s, const LineD& l) {
  const double scale = std::max({std::fabs(l.o.x), std::fabs(l.o.y), std::fabs(l.o.z)}) / std::sqrt(gq::dot(l.n, l.n));
  double t = 0.0, last = INFINITY;
  for (int k = 0; k < 60; ++k) {
    const Point3 p = l.o + t * l.n;
    const double step = s.value(p) / gq::dot(s.gradient(p), l.n);
    if (!std::isfinite(step)) return std::numeric_limits<double>::quiet_NaN();
    t -= step;
    const double size = std::fabs(step);
    if (size <= 0x1p-51 * (scale + std::fabs(t)) || (k >= 3 && size > 0.5 * last)) break;
    last = size;
  }
  return t;
}

struct PlainPatch {
  double u, v, t;
};

// Plain Newton on P(u, v) - o - t n = 0 with the Jacobian [P_u, P_v, -n], solved by Cramer's rule.
PlainPatch plain_patch(const gq::ParametricPatch& s, const LineD& l, const std::array<Point2, 3>& q) {
  double u = (q[0].x + q[1].x + q[2].x) / 3, v = (q[0].y + q[1].y + q[2].y) / 3, t = 0.0, last = INFINITY;
  const Vector3 m{-l.n.x, -l.n.y, -l.n.z};
  for (int k = 0; k < 60; ++k) {
    const gq::PatchJet<double> j = s.jet(u, v);
    const Vector3 pu{j.pu[0], j.pu[1], j.pu[2]}, pv{j.pv[0], j.pv[1], j.pv[2]};
    const Vector3 r{j.p[0] - l.o.x - t * l.n.x, j.p[1] - l.o.y - t * l.n.y, j.p[2] - l.o.z - t * l.n.z};
    // Columns pu, pv, m: det = pu . (pv x m); the solution's components replace one column by r.
    const Vector3 pv_m = gq::cross(pv, m), m_pu = gq::cross(m, pu), pu_pv = gq::cross(pu, pv);
    const double det = gq::dot(pu, pv_m);
    const double du = gq::dot(r, pv_m) / det, dv = gq::dot(r, m_pu) / det, dt = gq::dot(r, pu_pv) / det;
    if (!(std::isfinite(du) && std::isfinite(dv) && std::isfinite(dt))) {
      const double nan = std::numeric_limits<double>::quiet_NaN();
      return {nan, nan, nan};
    }
    u -= du;
    v -= dv;
    t -= dt;
    // The library's rule (kernel/src/patch.cpp): every step below 2^-50 relative to 1 + |value|,
    // or the largest no longer shrinking after three steps.
    const double change = std::max({std::fabs(du) / (1 + std::fabs(u)), std::fabs(dv) / (1 + std::fabs(v)),
                                    std::fabs(dt) / (1 + std::fabs(t))});
    if (change <= 0x1p-50 || (k >= 3 && change > 0.5 * last)) break;
    last = change;
  }
  return {u, v, t};
}

// --- Cases -------------------------------------------------------------------------------------------

struct Case {
  std::string surface;  // "sphere", ..., "wing-patch"
  double h = 0.0;       // the parameter step
  std::shared_ptr<const gq::ImplicitSurface> implicit;  // one of these two
  std::shared_ptr<const gq::ParametricPatch> patch;
  std::function<Point3(double, double)> param;  // implicit: the parametrization
  gq::PatchDomain domain;                       // the parameters to draw from (before the margin)
  bool flat = false;  // three points h apart along a parameter line: nearly collinear (the MPFR retry)
  std::string name() const {
    char buf[32];
    std::snprintf(buf, sizeof buf, "/%g", h);
    return surface + buf;
  }
};

Point3 on_sphere(double theta, double phi) {
  return {std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta)};
}
Point3 on_torus(double u, double v) {
  const double ring = 1.0 + 0.3 * std::cos(v);
  return {ring * std::cos(u), ring * std::sin(u), 0.3 * std::sin(v)};
}

struct Triangles {
  std::vector<Triangle3> tri;
  std::vector<std::array<Point2, 3>> params;
};

Triangles make_triangles(const Case& c, std::size_t count, std::uint64_t seed) {
  gqbench::Rng rng{seed};
  Triangles out;
  out.tri.reserve(count);
  out.params.reserve(count);
  const double m = 2 * c.h;
  const gq::PatchDomain& d = c.domain;
  while (out.tri.size() < count) {
    const Point2 p{rng.between(d.u0 + m, d.u1 - m), rng.between(d.v0 + m, d.v1 - m)};
    const double a = rng.between(0, 2 * pi), b = a + rng.between(pi / 3, 2 * pi / 3);
    std::array<Point2, 3> q{p, Point2{p.x + c.h * std::cos(a), p.y + c.h * std::sin(a)},
                            Point2{p.x + c.h * std::cos(b), p.y + c.h * std::sin(b)}};
    std::array<Point3, 3> v;
    for (std::size_t i = 0; i < 3; ++i) v[i] = c.patch ? c.patch->point(q[i].x, q[i].y) : c.param(q[i].x, q[i].y);
    if (c.flat) {  // (0, 0, 0.2), b, and 2 b moved one ulp in x: collinear but for one ulp
      const double bx = rng.between(0.1, 1), by = rng.between(0.1, 1);
      const double cx = rng.between(0, 1) < 0.5 ? std::nextafter(2 * bx, 10.0) : std::nextafter(2 * bx, -10.0);
      v = {Point3{0, 0, 0.2}, Point3{bx, by, 0.2}, Point3{cx, 2 * by, 0.2}};
    }
    const Triangle3 t{v[0], v[1], v[2]};
    const Vector3 n = gq::cross(t.b - t.a, t.c - t.a);
    if (!(gq::dot(n, n) > 0)) continue;  // (never for these steps; keeps the solvers' precondition)
    if (c.flat) {  // rounded onto a line: degenerate, which the solver rejects (gq::Error)
      try {
        (void)gq::surface_circumcenter(*c.implicit, t);
      } catch (const gq::Error&) {
        continue;
      }
    }
    out.tri.push_back(t);
    out.params.push_back(q);
  }
  return out;
}

std::vector<Case> all_cases(const std::vector<double>& steps) {
  const gq::PatchDomain sphere_d{0, 2 * pi, 0.3, pi - 0.3};  // (u = azimuth, v = polar angle)
  const auto sphere_p = [](double u, double v) { return on_sphere(v, u); };
  const std::vector<Case> surfaces{
      {"sphere", 0, gq::sphere_surface(1), nullptr, sphere_p, sphere_d},
      {"torus", 0, gq::torus_surface(1, 0.3), nullptr, on_torus, gq::PatchDomain{0, 2 * pi, 0, 2 * pi}},
      {"expression", 0, gq::expression_surface("x^2 + y^2 + z^2 - 1"), nullptr, sphere_p, sphere_d},
      {"cylinder-patch", 0, nullptr, gq::cylinder_patch(1, 1), nullptr, {}},
      {"torus-patch", 0, nullptr, gq::torus_patch(1, 0.3), nullptr, {}},
      {"wing-patch", 0, nullptr, gq::wing_patch(2412, 1, 3), nullptr, {}}};
  std::vector<Case> cs;
  for (Case c : surfaces) {
    if (c.patch) c.domain = c.patch->domain();
    for (const double h : steps) {
      c.h = h;
      cs.push_back(c);
    }
  }
  // Nearly collinear triangles (collinear but for one ulp) under the plane z = 1/4, given as an
  // expression: the cross product cancels, double intervals cannot prove 2 |n|^2 > 0, and the MPFR
  // retry decides (as in the tests' flat triangles).
  Case flat = surfaces[2];
  flat.surface = "plane-flat";
  flat.implicit = gq::expression_surface("z - 0.25");
  flat.h = 0;
  flat.flat = true;
  cs.push_back(flat);
  return cs;
}

// --- Timing ------------------------------------------------------------------------------------------

struct Row {
  std::string name;
  bool patch = false;
  std::size_t count = 0;
  double plain_ns = 0, cert_ns = 0;
  std::size_t certified = 0, mpfr = 0, uncertain = 0, no_root = 0, several = 0, plain_off = 0;
  std::size_t plain_in_range = 0;  // no root or uncertain, yet plain Newton ended on the surface in range
  std::size_t plain_outside = 0;   // of those, at parameters outside the patch's domain
  double mpfr_plain_ns = 0, mpfr_ns = 0;
  double fast_plain_ns = 0, fast_ns = 0;  // the solves certified in double intervals, timed alone
  double median_bound = 0;
};

bool in_domain(const gq::PatchDomain& d, const Point2& q) {
  return d.u0 <= q.x && q.x <= d.u1 && d.v0 <= q.y && q.y <= d.v1;
}

// ns per solve of the loop over idx.
template <class F>
double time_loop(const std::vector<std::size_t>& idx, F&& f) {
  const double t0 = gqbench::now_cpu_ns();
  for (const std::size_t i : idx) f(i);
  const double t1 = gqbench::now_cpu_ns();
  return (t1 - t0) / static_cast<double>(idx.size());
}

Row run_case(const Case& c, std::size_t count, int reps, std::uint64_t seed, double& sink) {
  const Triangles tr = make_triangles(c, count, seed);
  Row row;
  row.name = c.name();
  row.patch = c.patch != nullptr;
  row.count = count;

  std::vector<Point3> plain_point(count);
  std::vector<double> plain_t(count);
  std::vector<Point2> plain_uv(count);  // patches
  std::vector<gq::SurfaceCenter> cert(count);
  // The plain answer is o + t n on both kinds of surface (on a patch, P(u, v) to rounding).
  const auto plain = [&](std::size_t i) {
    const LineD l = line_of_centers(tr.tri[i]);
    if (c.patch) {
      const PlainPatch r = plain_patch(*c.patch, l, tr.params[i]);
      plain_t[i] = r.t;
      plain_uv[i] = {r.u, r.v};
    } else {
      plain_t[i] = plain_implicit(*c.implicit, l);
    }
    plain_point[i] = l.o + plain_t[i] * l.n;
  };
  const auto certified = [&](std::size_t i) {
    cert[i] = c.patch ? gq::surface_circumcenter(*c.patch, tr.tri[i], tr.params[i])
                      : gq::surface_circumcenter(*c.implicit, tr.tri[i]);
  };

  std::vector<std::size_t> all(count);
  for (std::size_t i = 0; i < count; ++i) all[i] = i;
  row.plain_ns = row.cert_ns = 1e300;
  for (int r = 0; r < reps; ++r) {
    row.plain_ns = std::min(row.plain_ns, time_loop(all, plain));
    row.cert_ns = std::min(row.cert_ns, time_loop(all, certified));
  }

  std::vector<std::size_t> mpfr, fast;
  std::vector<double> bounds;
  for (std::size_t i = 0; i < count; ++i) {
    const gq::SurfaceCenter& s = cert[i];
    switch (s.status) {
      case gq::CenterStatus::certified: ++row.certified; bounds.push_back(s.bound); break;
      case gq::CenterStatus::uncertain: ++row.uncertain; break;
      case gq::CenterStatus::no_root: ++row.no_root; break;
      case gq::CenterStatus::several_roots: ++row.several; break;
    }
    if (s.precision > 53 && s.status != gq::CenterStatus::uncertain) mpfr.push_back(i);
    if (s.precision == 53 && s.status == gq::CenterStatus::certified) fast.push_back(i);
    if (s.status == gq::CenterStatus::no_root || s.status == gq::CenterStatus::uncertain) {
      // Did plain Newton reach a point of the surface on the line within the range |t| |n| <= R?
      const LineD l = line_of_centers(tr.tri[i]);
      const Point3& p = plain_point[i];
      const bool on_surface = c.patch ? gq::length(c.patch->point(plain_uv[i].x, plain_uv[i].y) - p) <= 1e-9
                                      : std::fabs(c.implicit->value(p)) <= 1e-9 * gq::length(c.implicit->gradient(p));
      if (gq::is_finite(p) && on_surface &&
          std::fabs(plain_t[i]) * gq::length(l.n) <= gq::length(tr.tri[i].a - l.o)) {
        ++row.plain_in_range;
        if (c.patch && !in_domain(c.domain, plain_uv[i])) ++row.plain_outside;
      }
    }
    if (s.status == gq::CenterStatus::certified) {
      const Point3& p = plain_point[i];
      const double d = gq::length(p - s.point);
      if (!(d <= 1e-9)) ++row.plain_off;
    }
    if (s.status == gq::CenterStatus::certified || s.status == gq::CenterStatus::several_roots)
      sink += s.point.x + s.point.y + s.point.z + s.bound;
    if (gq::is_finite(plain_point[i])) sink += plain_point[i].x + plain_point[i].y + plain_point[i].z;
  }
  row.mpfr = mpfr.size();
  if (!mpfr.empty()) {
    row.mpfr_plain_ns = row.mpfr_ns = 1e300;
    for (int r = 0; r < reps; ++r) {
      row.mpfr_plain_ns = std::min(row.mpfr_plain_ns, time_loop(mpfr, plain));
      row.mpfr_ns = std::min(row.mpfr_ns, time_loop(mpfr, certified));
    }
    for (const std::size_t i : mpfr) sink += cert[i].bound + plain_point[i].x;
  }
  if (!fast.empty()) {
    row.fast_plain_ns = row.fast_ns = 1e300;
    for (int r = 0; r < reps; ++r) {
      row.fast_plain_ns = std::min(row.fast_plain_ns, time_loop(fast, plain));
      row.fast_ns = std::min(row.fast_ns, time_loop(fast, certified));
    }
  }
  if (!bounds.empty()) {
    auto mid = bounds.begin() + static_cast<std::ptrdiff_t>(bounds.size() / 2);
    std::nth_element(bounds.begin(), mid, bounds.end());
    row.median_bound = *mid;
  }
  return row;
}

std::string percent(std::size_t k, std::size_t n) {
  char buf[32];
  const double f = 100.0 * static_cast<double>(k) / static_cast<double>(n);
  std::snprintf(buf, sizeof buf, k == 0 ? "0%%" : f >= 0.01 ? "%.2f%%" : "%.4f%%", f);
  return buf;
}

std::string ns_str(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v < 100 ? "%.1f" : "%.0f", v);
  return buf;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t count = 100000;
  int reps = 3;
  std::uint64_t seed = 6;
  std::string only;
  std::vector<double> steps{1e-3, 0.05};
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    const bool has_value = i + 1 < argc;
    if (std::strcmp(a, "--reps") == 0 && has_value) {
      reps = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(a, "--count") == 0 && has_value) {
      count = std::max<std::size_t>(1, std::strtoull(argv[++i], nullptr, 0));
    } else if (std::strcmp(a, "--case") == 0 && has_value) {
      only = argv[++i];
    } else if (std::strcmp(a, "--step") == 0 && has_value) {
      steps = {std::strtod(argv[++i], nullptr)};
      if (!(steps[0] > 0 && steps[0] < 0.5)) {
        std::fprintf(stderr, "--step: a parameter step in (0, 0.5)\n");
        return 2;
      }
    } else if (std::strcmp(a, "--seed") == 0 && has_value) {
      seed = std::strtoull(argv[++i], nullptr, 0);
    } else {
      std::fprintf(stderr, "usage: %s [--reps R] [--count N] [--case NAME] [--step H] [--seed S]\n", argv[0]);
      return 2;
    }
  }

  double sink = 0;
  std::vector<Row> rows;
  std::vector<std::string> failures;
  std::uint64_t k = 0;
  for (const Case& c : all_cases(steps)) {
    ++k;
    if (!only.empty() && only != c.surface && only != c.name()) continue;
    try {
      rows.push_back(run_case(c, count, reps, seed * 1000 + k, sink));
    } catch (const std::exception& e) {
      failures.push_back(c.name() + ": " + e.what());
    }
  }

  if (rows.empty() && failures.empty()) {
    std::fprintf(stderr, "--case %s: no such case\n", only.c_str());
    return 2;
  }
  std::printf("## Surface circumcenter: certified against plain double Newton (%zu triangles per case, min of %d "
              "alternating runs, thread CPU time)\n\n",
              count, reps);
  std::printf("| case | plain ns | certified ns | ratio | ratio, certified in doubles | certified | MPFR-decided | "
              "MPFR ns (plain ns) | median bound | plain off |\n|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n");
  for (const Row& r : rows) {
    std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %.2g | %s |\n", r.name.c_str(), ns_str(r.plain_ns).c_str(),
                ns_str(r.cert_ns).c_str(), gqbench::ratio_str(r.cert_ns, r.plain_ns, 1).c_str(),
                r.fast_ns > 0 ? gqbench::ratio_str(r.fast_ns, r.fast_plain_ns, 1).c_str() : "-",
                percent(r.certified, r.count).c_str(), percent(r.mpfr, r.count).c_str(),
                r.mpfr == 0 ? "-" : (ns_str(r.mpfr_ns) + " (" + ns_str(r.mpfr_plain_ns) + ")").c_str(), r.median_bound,
                percent(r.plain_off, r.count).c_str());
  }
  std::printf("\n");
  for (const Row& r : rows)
    if (r.uncertain + r.no_root + r.several > 0)
      gqbench::Verdicts::info(r.name + ": not certified: " + std::to_string(r.no_root) + " no root, " +
                              std::to_string(r.several) + " several roots, " + std::to_string(r.uncertain) +
                              " uncertain; of the no-root and uncertain ones, plain Newton ended on the surface within "
                              "range in " + std::to_string(r.plain_in_range) +
                              (r.patch ? " (" + std::to_string(r.plain_outside) +
                                             " of them at parameters outside the patch's domain)"
                                       : std::string()));
  gqbench::print_failures("Errors", failures);
  std::printf("\nMachine: %s\n", gqbench::machine().c_str());
  std::fflush(stdout);
  std::fprintf(stderr, "(checksum %.17g)\n", sink);
  return failures.empty() ? 0 : 1;
}
