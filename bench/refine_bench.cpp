// gq_bench_refine: gqmesh's quality refinement (gq::refine, Chew's Algorithm A) side by side with
// CGAL's 2D Delaunay mesher (Mesh_2), measured in the same run on the same PSLGs.
//
//   gq_bench_refine [--target-triangles N] [--side-target N] [--reps R] [--case NAME] [--angle A] [--size none|area|edge]
//                   [--variant cc|off|fewest] [--impl gq|cgal] [--area A] [--edge S] [--seed S] [--wall]
//                   [--cap N] [--cap-unsized N] [--no-check]
//
// Inputs (built in code, deterministic):
//   holes-polyline  the square [0, 10]^2 with 6 circular holes (polygons of 24..48 segments, radii
//                   0.45..0.9, placed at random from the seed without touching) and an open wavy
//                   polyline of 20 segments across the middle (the main case)
//   lake-like       a wavy shore (48 segments), a hexagonal island (a hole), three piers leaving the
//                   shore at 20, 30 and 45 degrees and a spit of two segments meeting at 10 degrees:
//                   small input angles, where gqmesh exempts the triangles the input forces
//   square          the square [0, 10]^2 (four segments)
// Configurations, for each input and each smallest-angle bound (20.7 = asin(sqrt(1/8)) degrees,
// CGAL's default B = 0.125; 30; 33; 34):
//   none   no size bound (the triangle-count comparison)
//   area   gqmesh: QualityOptions::max_area = A; CGAL: the edge bound S (CGAL has no area bound)
//   edge   gqmesh: QualityOptions::too_big = "longest edge > S" (CGAL's size criterion); CGAL: S
// each with gqmesh's circumcenters (cc) and Üngör's off-centers (off, QualityOptions::off_centers,
// which take the skinniest triangle first), and without a size bound also off-centers followed by
// the coarsening pass (fewest: QualityOptions::coarsen; with a size bound only on --variant fewest).
// A and S are calibrated (untimed) so that the 30-degree mesh of holes-polyline has about
// --target-triangles triangles (default 1,000,000), that of the other inputs about --side-target
// (default: the same; at most the target): A with gqmesh at 30 degrees, S with CGAL at 30
// degrees (with gqmesh's edge criterion when CGAL is absent), each from a mesh of 1/16 the target,
// scaled (triangles ~ 1 / A ~ 1 / S^2). --area and --edge set them instead.
// gqmesh: gq::Triangulation::build(points, segments), gq::classify_domain(tr, {holes}),
// gq::refine(tr, domain, q): "gq ms" times all three, "gq refine ms" refine() alone; gq::validate()
// and an independent check of the kept triangles (angles and sizes in doubles) run on the first
// repetition (untimed). CGAL: see refine_cgal.cpp; "CGAL ms" times the CDT and the mesher, "CGAL
// refine ms" the mesher alone. CGAL's refinement is not guaranteed to terminate above 20.7 degrees:
// it stops at --cap vertices (default 4 x target) with a size bound, --cap-unsized (default 500,000)
// without; such runs read "capped". gqmesh gets the same limit as QualityOptions::max_steiner.
// Each repetition runs the gqmesh variants of a group (input, angle, with or without a size bound)
// and then CGAL (alternating, so that a disturbance hits both), R times (default 3); the minimum is
// reported. Only construction is timed, not the destruction or the checks.
//
// --wall times with std::chrono::steady_clock instead of the thread's CPU time; --impl gq|cgal runs
// one implementation only (for profiling with perf, and for a peak-memory figure of each: the
// process's peak RSS, getrusage ru_maxrss, is printed at the end; the calibration meshes are 1/16
// the size). "mesh MiB" is the growth of the resident set from before a run to just before its
// destruction. --no-check skips validate() and the check of the kept triangles (for profiling; with
// --area and --edge no calibration runs either, so that only the timed runs are profiled).
//
// Output: markdown tables on stdout, then PASS/FAIL/info against the issue's targets. Exit status 1
// if gqmesh threw or failed its checks on any run, 0 otherwise.
#include <gq/kernel/error.hpp>
#include <gq/mesher/domain.hpp>
#include <gq/mesher/refine.hpp>
#include <gq/mesher/triangulation.hpp>
#include <gq/mesher/validate.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <fstream>
#include <functional>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#include <time.h>
#include <unistd.h>
#endif

#include "bench_util.hpp"
#include "refine_cgal.hpp"

namespace gqbench::refine {

bool g_wall_clock = false;

double smallest_angle_degrees(const XY& a, const XY& b, const XY& c) {
  const XY p[3] = {a, b, c};
  double best = 180.0;
  for (int i = 0; i < 3; ++i) {
    const XY& o = p[i];
    const XY& u = p[(i + 1) % 3];
    const XY& w = p[(i + 2) % 3];
    const double ux = u.x - o.x, uy = u.y - o.y, wx = w.x - o.x, wy = w.y - o.y;
    best = std::min(best, std::atan2(std::fabs(ux * wy - uy * wx), ux * wx + uy * wy) * 180.0 / std::numbers::pi);
  }
  return best;
}

namespace {

// --- Inputs --------------------------------------------------------------------------------------


struct Input {
  const char* name = "";
  const char* what = "";
  std::vector<XY> points;
  std::vector<Seg> segs;
  std::vector<XY> holes;  // hole seeds
  double area = 0.0;      // of the domain
  std::uint64_t seed = 0;
  bool seeded = false;
  std::size_t small_angles = 0;  // pairs of segments meeting at an input vertex at under 60 degrees
};

double ring_area(const std::vector<XY>& ring) {
  double a = 0.0;
  for (std::size_t i = 0; i < ring.size(); ++i) {
    const XY& p = ring[i];
    const XY& q = ring[(i + 1) % ring.size()];
    a += p.x * q.y - p.y * q.x;
  }
  return 0.5 * std::fabs(a);
}

std::uint32_t add_point(Input& in, XY p) {
  in.points.push_back(p);
  return static_cast<std::uint32_t>(in.points.size() - 1);
}

void add_ring(Input& in, const std::vector<XY>& ring) {
  const auto first = static_cast<std::uint32_t>(in.points.size());
  for (const XY& p : ring) add_point(in, p);
  const auto n = static_cast<std::uint32_t>(ring.size());
  for (std::uint32_t i = 0; i < n; ++i) in.segs.push_back({first + i, first + (i + 1) % n});
}

void add_chain(Input& in, const std::vector<XY>& chain) {
  const auto first = static_cast<std::uint32_t>(in.points.size());
  for (const XY& p : chain) add_point(in, p);
  for (std::uint32_t i = 0; i + 1 < chain.size(); ++i) in.segs.push_back({first + i, first + i + 1});
}

std::vector<XY> square_ring(double side) { return {{0, 0}, {side, 0}, {side, side}, {0, side}}; }

std::vector<XY> circle_ring(XY c, double r, std::size_t n, double phase) {
  std::vector<XY> ring(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double t = phase + 2.0 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(n);
    ring[i] = {c.x + r * std::cos(t), c.y + r * std::sin(t)};
  }
  return ring;
}

// The pairs of segments at a common endpoint that meet at under 60 degrees.
std::size_t count_small_angles(const Input& in) {
  std::vector<std::vector<std::uint32_t>> around(in.points.size());
  for (const Seg& s : in.segs) around[s[0]].push_back(s[1]), around[s[1]].push_back(s[0]);
  std::size_t n = 0;
  for (std::size_t v = 0; v < around.size(); ++v)
    for (std::size_t i = 0; i < around[v].size(); ++i)
      for (std::size_t j = i + 1; j < around[v].size(); ++j) {
        const XY& o = in.points[v];
        const XY& a = in.points[around[v][i]];
        const XY& b = in.points[around[v][j]];
        const double ux = a.x - o.x, uy = a.y - o.y, wx = b.x - o.x, wy = b.y - o.y;
        if (std::atan2(std::fabs(ux * wy - uy * wx), ux * wx + uy * wy) < std::numbers::pi / 3) ++n;
      }
  return n;
}

constexpr double side = 10.0;

Input holes_polyline(std::uint64_t seed) {
  Input in;
  in.name = "holes-polyline";
  in.what = "[0,10]^2, 6 circular holes (24..48 segments each), an open 20-segment polyline";
  in.seed = seed;
  in.seeded = true;
  add_ring(in, square_ring(side));
  in.area = side * side;
  // The polyline: y = 5 + 0.35 sin(2 pi x / 3.3) for x in [0.5, 9.5], 21 vertices.
  std::vector<XY> chain;
  for (int i = 0; i <= 20; ++i) {
    const double x = 0.5 + 9.0 * i / 20.0;
    chain.push_back({x, 5.0 + 0.35 * std::sin(2.0 * std::numbers::pi * x / 3.3)});
  }
  add_chain(in, chain);
  // Holes, alternately below and above the polyline, none closer than 0.3 to the boundary, the
  // polyline's band (|y - 5| <= 0.35) or another hole.
  Rng r{seed};
  struct Circle {
    XY c;
    double r;
  };
  std::vector<Circle> placed;
  for (int k = 0, tries = 0; k < 6 && tries < 100000; ++tries) {
    const double rad = r.between(0.45, 0.9);
    const bool low = k % 2 == 0;
    const XY c{r.between(rad + 0.3, side - rad - 0.3),
               low ? r.between(rad + 0.3, 5.0 - 0.35 - 0.3 - rad) : r.between(5.0 + 0.35 + 0.3 + rad, side - rad - 0.3)};
    bool ok = true;
    for (const Circle& o : placed) ok = ok && std::hypot(c.x - o.c.x, c.y - o.c.y) >= rad + o.r + 0.3;
    if (!ok) continue;
    placed.push_back({c, rad});
    const std::size_t n = 24 + r.below(25);
    const std::vector<XY> ring = circle_ring(c, rad, n, 2.0 * std::numbers::pi * r.uniform());
    add_ring(in, ring);
    in.holes.push_back(c);
    in.area -= ring_area(ring);
    ++k;
  }
  in.small_angles = count_small_angles(in);
  return in;
}

Input lake_like() {
  Input in;
  in.name = "lake-like";
  in.what = "wavy shore, an island (hole), piers at 20/30/45 degrees, a 10-degree spit";
  // The shore: r = 5 + 0.6 sin(3 t), 48 vertices, counterclockwise.
  std::vector<XY> shore(48);
  for (std::size_t k = 0; k < shore.size(); ++k) {
    const double t = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(shore.size());
    const double rad = 5.0 + 0.6 * std::sin(3.0 * t);
    shore[k] = {rad * std::cos(t), rad * std::sin(t)};
  }
  add_ring(in, shore);
  in.area = ring_area(shore);
  // Piers from the three bulges (t = pi/6 + 2 pi j / 3: vertices 4, 20, 36), length 1, turned
  // inward from the shore edge that follows by 20, 30 and 45 degrees.
  const std::size_t at[3] = {4, 20, 36};
  const double deg[3] = {20.0, 30.0, 45.0};
  for (int j = 0; j < 3; ++j) {
    const XY p = shore[at[j]], q = shore[(at[j] + 1) % shore.size()];
    const double base = std::atan2(q.y - p.y, q.x - p.x) + deg[j] * std::numbers::pi / 180.0;
    const std::uint32_t v = add_point(in, {p.x + std::cos(base), p.y + std::sin(base)});
    in.segs.push_back({static_cast<std::uint32_t>(at[j]), v});
  }
  // The island: a hexagon around (1.5, 1.8), radius 0.8.
  const std::vector<XY> island = circle_ring({1.5, 1.8}, 0.8, 6, 0.1);
  add_ring(in, island);
  in.holes.push_back({1.5, 1.8});
  in.area -= ring_area(island);
  // The spit: two segments of length 2 from (-1.5, -1) at 0 and 10 degrees.
  const XY q{-1.5, -1.0};
  const std::uint32_t apex = add_point(in, q);
  const double ten = 10.0 * std::numbers::pi / 180.0;
  const std::uint32_t s1 = add_point(in, {q.x + 2.0, q.y});
  const std::uint32_t s2 = add_point(in, {q.x + 2.0 * std::cos(ten), q.y + 2.0 * std::sin(ten)});
  in.segs.push_back({apex, s1});
  in.segs.push_back({apex, s2});
  in.small_angles = count_small_angles(in);
  return in;
}

Input square() {
  Input in;
  in.name = "square";
  in.what = "[0,10]^2, four segments";
  add_ring(in, square_ring(side));
  in.area = side * side;
  return in;
}

// --- Configurations ------------------------------------------------------------------------------

enum class Size { none, area, edge };
const char* name_of(Size s) { return s == Size::none ? "none" : s == Size::area ? "area" : "edge"; }

struct Angle {
  double degrees;
  const char* label;
};
const std::vector<Angle>& angles() {
  static const std::vector<Angle> a = {
      {std::asin(std::sqrt(0.125)) * 180.0 / std::numbers::pi, "20.7"}, {30.0, "30"}, {33.0, "33"}, {34.0, "34"}};
  return a;
}

struct Options {
  std::size_t target = 1000000;
  std::size_t side_target = 0;  // the inputs other than holes-polyline (0: the target; at most the target)
  int reps = 3;
  std::uint64_t seed = 20261212;
  std::string only, angle, size, variant, impl;
  double area = 0.0, edge = 0.0;  // > 0: given, not calibrated
  std::size_t cap = 0;            // 0: 4 x target
  std::size_t cap_unsized = 500000;
  bool check = true;  // validate() and the independent check on the first repetition
  bool run_gq() const { return impl != "cgal"; }
  bool run_cgal() const { return impl != "gq"; }
  std::size_t cap_sized() const { return cap > 0 ? cap : 4 * target; }
  std::size_t target_of(const char* input) const {
    return std::strcmp(input, "holes-polyline") == 0 || side_target == 0 ? target : std::min(target, side_target);
  }
};

// --- gqmesh ---------------------------------------------------------------------------------------

struct GqConfig {
  double angle = 30.0;
  Size size = Size::none;
  bool off_centers = false, coarsen = false;
  double area = 0.0, edge = 0.0;
  std::size_t max_steiner = 0;
};

struct GqRun {
  double cpu_ms = 0.0, wall_ms = 0.0, refine_cpu_ms = 0.0, refine_wall_ms = 0.0;
  std::size_t triangles = 0, vertices = 0, exempt = 0, unrefined = 0, corners = 0;
  std::size_t inserted = 0, split = 0, deleted = 0;
  double smallest = 60.0, smallest_all = 60.0;
  std::size_t rss_growth = 0;
  bool budget_hit = false;  // unrefined for the Steiner budget
  // First repetition: validate() and the independent check of the kept triangles.
  bool checked = false, valid = false;
  std::string validation;
  std::size_t check_kept = 0;          // kept triangles counted from the domain
  std::size_t shape_violations = 0;    // kept, not exempt, not unrefined, smallest angle < bound - 1e-7
  std::size_t size_violations = 0;     // kept, not unrefined, over the size bound
  double check_smallest = 60.0;        // over the kept triangles that are not exempt
  std::string error;
};

GqRun run_gq(const std::vector<gq::Point2>& pts, const Input& in, const GqConfig& cfg, bool check) {
  GqRun r;
  try {
    gq::QualityOptions q;
    q.min_angle = cfg.angle;
    q.off_centers = cfg.off_centers;
    q.coarsen = cfg.coarsen;
    q.max_steiner = cfg.max_steiner;
    const double s2 = cfg.edge * cfg.edge;
    if (cfg.size == Size::area) q.max_area = cfg.area;
    if (cfg.size == Size::edge)
      q.too_big = [s2](const gq::Point2& a, const gq::Point2& b, const gq::Point2& c) {
        const double ab = (a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y);
        const double bc = (b.x - c.x) * (b.x - c.x) + (b.y - c.y) * (b.y - c.y);
        const double ca = (c.x - a.x) * (c.x - a.x) + (c.y - a.y) * (c.y - a.y);
        return std::max({ab, bc, ca}) > s2;
      };
    gq::DomainOptions dopt;
    for (const XY& h : in.holes) dopt.holes.push_back({h.x, h.y});

    const std::size_t rss0 = resident_bytes();
    const double c0 = now_cpu_ns(), w0 = now_wall_ns();
    gq::Triangulation tr = gq::Triangulation::build(pts, in.segs);
    const gq::Domain domain = gq::classify_domain(tr, dopt);
    const double c1 = now_cpu_ns(), w1 = now_wall_ns();
    const gq::RefineReport rep = gq::refine(tr, domain, q);
    const double c2 = now_cpu_ns(), w2 = now_wall_ns();
    r.cpu_ms = (c2 - c0) * 1e-6;
    r.wall_ms = (w2 - w0) * 1e-6;
    r.refine_cpu_ms = (c2 - c1) * 1e-6;
    r.refine_wall_ms = (w2 - w1) * 1e-6;
    const std::size_t rss1 = resident_bytes();
    r.rss_growth = rss1 > rss0 ? rss1 - rss0 : 0;

    r.triangles = rep.domain.kept;
    r.vertices = tr.live_vertex_count();
    r.exempt = rep.exempt.size();
    r.unrefined = rep.unrefined.size();
    r.corners = rep.corners.size();
    r.inserted = rep.inserted;
    r.split = rep.split_vertices;
    r.deleted = rep.deleted;
    r.smallest = rep.smallest_angle;
    r.smallest_all = rep.smallest_angle_all;
    for (const auto& u : rep.unrefined)
      r.budget_hit = r.budget_hit || u.reason == gq::UnrefinedTriangle::Reason::steiner_budget;

    if (check) {
      r.checked = true;
      const gq::ValidationReport v = gq::validate(tr);
      r.valid = v.ok();
      if (!r.valid) r.validation = v.summary();
      std::vector<std::uint8_t> flag(tr.triangle_slots(), 0);  // 1 exempt, 2 unrefined
      for (const auto& e : rep.exempt)
        if (e.triangle < flag.size()) flag[e.triangle] |= 1;
      for (const auto& u : rep.unrefined)
        if (u.triangle < flag.size()) flag[u.triangle] |= 2;
      for (gq::TriangleId t = 0; t < tr.triangle_slots(); ++t) {
        if (!rep.domain.is_inside(t)) continue;
        if (!tr.is_real(t)) {
          r.valid = false;
          r.validation += "; the domain keeps a slot that is not a real triangle";
          continue;
        }
        ++r.check_kept;
        XY p[3];
        for (gq::CornerId i = 0; i < 3; ++i) {
          const gq::Point2& g = tr.point(tr.vertex(3 * t + i));
          p[i] = {g.x, g.y};
        }
        const double a = smallest_angle_degrees(p[0], p[1], p[2]);
        const std::uint8_t f = flag[t];
        if ((f & 1) == 0) r.check_smallest = std::min(r.check_smallest, a);
        if (f != 0) continue;
        if (a < cfg.angle - 1e-7) ++r.shape_violations;
        if (cfg.size == Size::area) {
          const double area =
              0.5 * std::fabs((p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[1].y - p[0].y) * (p[2].x - p[0].x));
          if (area > cfg.area * (1.0 + 1e-9)) ++r.size_violations;
        } else if (cfg.size == Size::edge) {
          const gq::Point2 a0{p[0].x, p[0].y}, a1{p[1].x, p[1].y}, a2{p[2].x, p[2].y};
          if (q.too_big(a0, a1, a2)) ++r.size_violations;
        }
      }
      if (r.check_kept != rep.domain.kept) {
        r.valid = false;
        r.validation += "; domain.kept = " + std::to_string(rep.domain.kept) + " but " + std::to_string(r.check_kept) +
                        " slots are inside";
      }
    }
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

// --- Calibration ---------------------------------------------------------------------------------

struct Bounds {
  double area = 0.0, edge = 0.0;
  std::string area_how, edge_how;
};

std::string fmt(const char* f, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, v);
  return buf;
}

Bounds calibrate(const Input& in, const std::vector<gq::Point2>& pts, CgalMesher* cgal, const Options& o) {
  Bounds b;
  const double target = static_cast<double>(o.target_of(in.name));
  const double n_cal = std::max(2000.0, target / 16.0);
  if (o.area > 0.0) {
    b.area = o.area;
    b.area_how = "given (--area)";
  } else {
    GqConfig c;
    c.size = Size::area;
    c.area = 1.2 * in.area / n_cal;
    c.max_steiner = o.cap_sized();
    const GqRun r = run_gq(pts, in, c, false);
    if (!r.error.empty() || r.triangles == 0) throw gq::Error(std::string("calibration of A failed: ") + r.error);
    b.area = c.area * static_cast<double>(r.triangles) / target;
    b.area_how = "gq 30 deg, A0 = " + fmt("%.4g", c.area) + ": " + std::to_string(r.triangles) + " triangles";
  }
  if (o.edge > 0.0) {
    b.edge = o.edge;
    b.edge_how = "given (--edge)";
  } else {
    const double s0 = std::sqrt(4.0 / std::sqrt(3.0) * 1.6 * in.area / n_cal);
    std::size_t n = 0;
    if (cgal != nullptr) {
      const double s30 = std::sin(30.0 * std::numbers::pi / 180.0);
      const CgalRun r = cgal->run({s30 * s30, s0, o.cap_sized()}, 30.0);
      if (!r.error.empty() || r.faces_in_domain == 0) throw gq::Error("calibration of S failed: CGAL: " + r.error);
      n = r.faces_in_domain;
      b.edge_how = "CGAL 30 deg, S0 = " + fmt("%.4g", s0) + ": " + std::to_string(n) + " triangles";
    } else {
      GqConfig c;
      c.size = Size::edge;
      c.edge = s0;
      c.max_steiner = o.cap_sized();
      const GqRun r = run_gq(pts, in, c, false);
      if (!r.error.empty() || r.triangles == 0) throw gq::Error("calibration of S failed: " + r.error);
      n = r.triangles;
      b.edge_how = "gq too_big 30 deg (no CGAL), S0 = " + fmt("%.4g", s0) + ": " + std::to_string(n) + " triangles";
    }
    b.edge = s0 * std::sqrt(static_cast<double>(n) / target);
  }
  return b;
}

// --- Runs ----------------------------------------------------------------------------------------

// The gqmesh variants: circumcenters, off-centers, off-centers and coarsening.
const char* variant_key(int v) { return v == 0 ? "cc" : v == 1 ? "off" : "fewest"; }
const char* variant_name(int v) { return v == 0 ? "circumcenters" : v == 1 ? "off-centers" : "off-centers + coarsen"; }

struct Row {
  std::size_t group = 0;
  Size size = Size::none;
  int variant = 0;
  std::vector<double> cpu, wall, rcpu, rwall;
  GqRun first;
  std::vector<std::string> failures;
};

struct Group {
  const Input* in = nullptr;
  std::size_t angle = 0;
  bool sized = false;
  Bounds bounds;
  bool cgal_ran = false;
  std::vector<double> cpu, wall, rcpu, rwall;
  CgalRun first;
  std::vector<std::string> failures;
};

double min_of(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }

bool selected_case(const Options& o, const std::string& name) {
  return o.only.empty() || name == o.only || name.rfind(o.only, 0) == 0;
}

std::string one_line(std::string m) {
  for (char& ch : m)
    if (ch == '\n') ch = ';';
  return m;
}

void run_group(Group& g, std::vector<Row>& rows, const std::vector<std::size_t>& mine,
               const std::vector<gq::Point2>& pts, CgalMesher* cgal, const Options& o) {
  const Angle& ang = angles()[g.angle];
  const std::size_t cap = g.sized ? o.cap_sized() : o.cap_unsized;
  for (int rep = 0; rep < o.reps; ++rep) {
    const bool first = rep == 0;
    if (o.run_gq())
      for (const std::size_t ri : mine) {
        Row& row = rows[ri];
        GqConfig c;
        c.angle = ang.degrees;
        c.size = row.size;
        c.off_centers = row.variant >= 1;
        c.coarsen = row.variant == 2;
        c.area = g.bounds.area;
        c.edge = g.bounds.edge;
        c.max_steiner = cap;
        std::fprintf(stderr, "%s %s deg %s %s: repetition %d/%d: gqmesh ...\n", g.in->name, ang.label,
                     name_of(row.size), variant_key(row.variant), rep + 1, o.reps);
        GqRun r = run_gq(pts, *g.in, c, first && o.check);
        char head[160];
        std::snprintf(head, sizeof head, "%s, %s deg, size %s, %s (repetition %d): ", g.in->name, ang.label,
                      name_of(row.size), variant_name(row.variant), rep + 1);
        if (!r.error.empty()) {
          row.failures.push_back(head + one_line("threw: " + r.error));
        } else {
          row.cpu.push_back(r.cpu_ms);
          row.wall.push_back(r.wall_ms);
          row.rcpu.push_back(r.refine_cpu_ms);
          row.rwall.push_back(r.refine_wall_ms);
          if (r.checked && !r.valid) row.failures.push_back(head + one_line("validate() failed: " + r.validation));
          if (r.checked && r.shape_violations > 0)
            row.failures.push_back(head + std::to_string(r.shape_violations) +
                                   " kept triangles neither exempt nor unrefined are below the angle bound");
          if (r.checked && r.size_violations > 0)
            row.failures.push_back(head + std::to_string(r.size_violations) +
                                   " kept triangles that are not unrefined are over the size bound");
        }
        if (first) row.first = std::move(r);
      }
    if (o.run_cgal() && cgal != nullptr) {
      std::fprintf(stderr, "%s %s deg %s: repetition %d/%d: CGAL ...\n", g.in->name, ang.label,
                   g.sized ? "sized" : "none", rep + 1, o.reps);
      const double sine = std::sin(ang.degrees * std::numbers::pi / 180.0);
      // At 20.7 degrees, CGAL's default bound exactly.
      const double b = g.angle == 0 ? 0.125 : sine * sine;
      CgalRun r = cgal->run({b, g.sized ? g.bounds.edge : 0.0, cap}, ang.degrees);
      if (!r.error.empty()) {
        g.failures.push_back(std::string(g.in->name) + ", " + ang.label + " deg: CGAL threw: " + one_line(r.error));
      } else {
        g.cgal_ran = true;
        g.cpu.push_back(r.cpu_ms);
        g.wall.push_back(r.wall_ms);
        g.rcpu.push_back(r.refine_cpu_ms);
        g.rwall.push_back(r.refine_wall_ms);
      }
      if (first) g.first = std::move(r);
    }
  }
}

// --- Output --------------------------------------------------------------------------------------

std::string ratio3(double a, double b) { return ratio_str(a, b, 3); }

std::string mib_str(std::size_t bytes) { return fmt("%.1f", static_cast<double>(bytes) / (1024.0 * 1024.0)); }

const std::vector<double>& prim(const Row& r, bool refine_only) {
  return refine_only ? (g_wall_clock ? r.rwall : r.rcpu) : (g_wall_clock ? r.wall : r.cpu);
}
const std::vector<double>& prim(const Group& g, bool refine_only) {
  return refine_only ? (g_wall_clock ? g.rwall : g.rcpu) : (g_wall_clock ? g.wall : g.cpu);
}

bool gq_ok(const Row& r) { return !r.cpu.empty(); }
bool cgal_ok(const Group& g) { return g.cgal_ran; }

std::string gq_ms(const Row& r, bool refine_only) { return gq_ok(r) ? ms_str(min_of(prim(r, refine_only))) : "n/a"; }
std::string cgal_ms(const Group& g, bool refine_only) {
  if (!cgal_ok(g)) return "n/a";
  return (g.first.capped ? ">" : "") + ms_str(min_of(prim(g, refine_only))) + (g.first.capped ? " (capped)" : "");
}

std::string validate_str(const Row& r) {
  if (r.cpu.empty()) return r.failures.empty() ? "not run" : "threw";
  if (!r.first.checked) return "not run";
  if (!r.first.valid) return "FAILED";
  if (r.first.shape_violations > 0 || r.first.size_violations > 0) return "ok, CHECK FAILED";
  return "ok";
}

void print_main_table(const std::vector<Row>& rows, const std::vector<Group>& groups) {
  std::printf("\n### Refinement: ms (minimum over repetitions), triangles, smallest angles\n\n");
  std::printf("| case | angle | size bound | gq | gq ms | CGAL ms | gq/CGAL | gq refine ms | CGAL refine ms | gq/CGAL "
              "refine | gq triangles | CGAL triangles | gq/CGAL triangles | gq smallest (non-exempt) | gq smallest "
              "(all) | CGAL smallest | gq exempt | gq unrefined | gq checks |\n");
  std::printf("|---|--:|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|---|\n");
  for (const Row& r : rows) {
    const Group& g = groups[r.group];
    const bool gk = gq_ok(r), ck = cgal_ok(g);
    const double gt = min_of(prim(r, false)), ct = min_of(prim(g, false));
    const double grt = min_of(prim(r, true)), crt = min_of(prim(g, true));
    const std::string gtri = gk ? std::to_string(r.first.triangles) : "n/a";
    const std::string ctri = ck ? std::to_string(g.first.faces_in_domain) : "n/a";
    const std::string tri_ratio = gk && ck ? ratio3(static_cast<double>(r.first.triangles),
                                                       static_cast<double>(g.first.faces_in_domain))
                                           : "n/a";
    std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
                g.in->name, angles()[g.angle].label, name_of(r.size), variant_name(r.variant),
                gq_ms(r, false).c_str(), cgal_ms(g, false).c_str(), gk && ck ? ratio3(gt, ct).c_str() : "n/a",
                gq_ms(r, true).c_str(), cgal_ms(g, true).c_str(), gk && ck ? ratio3(grt, crt).c_str() : "n/a",
                gtri.c_str(), ctri.c_str(), tri_ratio.c_str(), gk ? fmt("%.2f", r.first.smallest).c_str() : "n/a",
                gk ? fmt("%.2f", r.first.smallest_all).c_str() : "n/a",
                ck ? fmt("%.2f", g.first.smallest_angle).c_str() : "n/a",
                gk ? std::to_string(r.first.exempt).c_str() : "n/a", gk ? std::to_string(r.first.unrefined).c_str() : "n/a",
                validate_str(r).c_str());
  }
}

void print_detail_table(const std::vector<Row>& rows, const std::vector<Group>& groups) {
  std::printf("\n### Details (first repetition)\n\n");
  std::printf("| case | angle | size bound | gq | gq vertices | inserted | split | deleted | corners | gq mesh MiB | "
              "CGAL vertices | CGAL faces below bound | CGAL longest edge | CGAL mesh MiB |\n");
  std::printf("|---|--:|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n");
  for (const Row& r : rows) {
    const Group& g = groups[r.group];
    const bool gk = gq_ok(r), ck = cgal_ok(g);
    auto n = [](bool ok, std::size_t v) { return ok ? std::to_string(v) : std::string("n/a"); };
    std::printf("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", g.in->name,
                angles()[g.angle].label, name_of(r.size), variant_name(r.variant),
                n(gk, r.first.vertices).c_str(), n(gk, r.first.inserted).c_str(), n(gk, r.first.split).c_str(),
                n(gk, r.first.deleted).c_str(), n(gk, r.first.corners).c_str(),
                gk ? mib_str(r.first.rss_growth).c_str() : "n/a", n(ck, g.first.vertices).c_str(),
                n(ck, g.first.below_bound).c_str(), ck ? fmt("%.4g", g.first.longest_edge).c_str() : "n/a",
                ck ? mib_str(g.first.rss_growth).c_str() : "n/a");
  }
}


const Row* find_row(const std::vector<Row>& rows, const std::vector<Group>& groups, const char* input,
                    const char* angle, Size size, int variant) {
  for (const Row& r : rows) {
    const Group& g = groups[r.group];
    if (std::strcmp(g.in->name, input) == 0 && std::strcmp(angles()[g.angle].label, angle) == 0 && r.size == size &&
        r.variant == variant)
      return &r;
  }
  return nullptr;
}

void print_verdicts(const std::vector<Row>& rows, const std::vector<Group>& groups, const Options& o) {
  std::printf("\n### Targets\n\n");
  Verdicts v;
  char buf[512];
  // (a) The ~1M-triangle main case at 30 degrees with the area bound: gq time <= 0.15 x CGAL.
  for (const int off : {0, 1, 2}) {
    const Row* r = find_row(rows, groups, "holes-polyline", "30", Size::area, off);
    if (r == nullptr) continue;
    const Group& g = groups[r->group];
    const char* variant = variant_name(off);
    if (!gq_ok(*r) || !cgal_ok(g)) {
      Verdicts::info(std::string("(a) holes-polyline, 30 deg, area bound, ") + variant +
                     ": not both implementations timed (n/a)");
      continue;
    }
    const double gt = min_of(prim(*r, false)), ct = min_of(prim(g, false));
    std::snprintf(buf, sizeof buf,
                  "(a) holes-polyline, 30 deg, area bound (gq %zu triangles, CGAL %zu), %s: gq/CGAL time = %.3f "
                  "(build + refine; target <= 0.15)%s",
                  r->first.triangles, g.first.faces_in_domain, variant, gt / ct, g.first.capped ? " [CGAL capped]" : "");
    if (off)
      Verdicts::info(buf);
    else
      v.check(gt <= 0.15 * ct, buf);
    std::snprintf(buf, sizeof buf, "(a) %s: refine alone gq/CGAL = %.3f", variant,
                  min_of(prim(*r, true)) / min_of(prim(g, true)));
    Verdicts::info(buf);
  }
  if (const Row* r = find_row(rows, groups, "holes-polyline", "30", Size::edge, 0); r && gq_ok(*r) && cgal_ok(groups[r->group])) {
    const Group& g = groups[r->group];
    std::snprintf(buf, sizeof buf,
                  "(a) apples to apples, holes-polyline, 30 deg, both longest edge <= S = %.4g: gq/CGAL time = %.3f, "
                  "triangles gq %zu / CGAL %zu",
                  g.bounds.edge, min_of(prim(*r, false)) / min_of(prim(g, false)), r->first.triangles,
                  g.first.faces_in_domain);
    Verdicts::info(buf);
  }
  // (b) 30 degrees, no size bound: gq triangles <= 0.85 x CGAL's, gq smallest (non-exempt) >= 30.
  for (const int off : {0, 1, 2}) {
    const Row* r = find_row(rows, groups, "holes-polyline", "30", Size::none, off);
    if (r == nullptr) continue;
    const Group& g = groups[r->group];
    const char* variant = variant_name(off);
    if (!gq_ok(*r) || !cgal_ok(g)) {
      Verdicts::info(std::string("(b) holes-polyline, 30 deg, no size bound, ") + variant + ": n/a");
      continue;
    }
    const double ratio = static_cast<double>(r->first.triangles) / static_cast<double>(g.first.faces_in_domain);
    std::snprintf(buf, sizeof buf,
                  "(b) holes-polyline, 30 deg, no size bound, %s: gq %zu / CGAL %zu triangles = %.3f (target <= 0.85)%s",
                  variant, r->first.triangles, g.first.faces_in_domain, ratio, g.first.capped ? " [CGAL capped]" : "");
    if (off == 0)
      Verdicts::info(buf);  // (the target is for off-centers, as Triangle's figure is)
    else
      v.check(ratio <= 0.85, buf);
    std::snprintf(buf, sizeof buf,
                  "(b) holes-polyline, 30 deg, no size bound, %s: gq smallest angle (non-exempt) %.4f (report), %.4f "
                  "(recomputed), %zu exempt, %zu unrefined (target >= 30)",
                  variant, r->first.smallest, r->first.check_smallest, r->first.exempt, r->first.unrefined);
    v.check(r->first.smallest >= 30.0 - 1e-7 && r->first.shape_violations == 0 && r->first.unrefined == 0, buf);
  }
  // Every gq run: validate(), the independent check, nothing unrefined.
  std::size_t ran = 0, bad = 0, unrefined_rows = 0;
  for (const Row& r : rows) {
    if (!o.run_gq()) break;
    ++ran;
    if (!r.failures.empty()) ++bad;
    if (gq_ok(r) && r.first.unrefined > 0) ++unrefined_rows;
  }
  if (ran > 0) {
    std::snprintf(buf, sizeof buf,
                  "every gq run (%zu configurations): no exception, validate() passed, every kept triangle that is "
                  "neither exempt nor unrefined meets the angle and size bounds (%zu failing, see below)",
                  ran, bad);
    v.check(bad == 0, buf);
    std::snprintf(buf, sizeof buf, "configurations where gq left triangles unrefined: %zu", unrefined_rows);
    Verdicts::info(buf);
    std::size_t budget_rows = 0;
    for (const Row& r : rows)
      if (gq_ok(r) && r.first.budget_hit) ++budget_rows;
    std::snprintf(buf, sizeof buf,
                  "every gq run terminated before the Steiner budget (max_steiner = the CGAL cap): %zu of %zu hit it",
                  budget_rows, ran);
    v.check(budget_rows == 0, buf);
  }
  for (const Group& g : groups)
    if (cgal_ok(g) && g.first.capped) {
      std::snprintf(buf, sizeof buf, "CGAL did not finish %s, %s deg, %s: stopped at %zu vertices (cap)", g.in->name,
                    angles()[g.angle].label, g.sized ? "size bound S" : "no size bound", g.first.vertices);
      Verdicts::info(buf);
    }
  for (const Row& r : rows)
    if (gq_ok(r) && r.first.budget_hit) {
      const Group& g = groups[r.group];
      std::snprintf(buf, sizeof buf, "gq hit the Steiner budget on %s, %s deg, %s, %s", g.in->name,
                    angles()[g.angle].label, name_of(r.size), variant_name(r.variant));
      Verdicts::info(buf);
    }
  std::printf("\n%d passed, %d failed\n", v.pass, v.fail);
}

int run(const Options& o) {
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  const char* cv = cgal_version();
  std::printf("## gqmesh quality refinement benchmark (gq_bench_refine)\n\n");
  std::printf("- date: %s\n- machine: %s\n- compiler: %s\n- CGAL: %s\n", date, machine().c_str(), __VERSION__,
              cv != nullptr ? cv : "not found (gqmesh alone)");
  std::printf("- clock: %s; minimum of %d repetitions, gqmesh and CGAL alternating%s\n",
              g_wall_clock ? "wall time (std::chrono::steady_clock)"
                           : "thread CPU time, user + system (clock_gettime(CLOCK_THREAD_CPUTIME_ID))",
              o.reps, o.impl.empty() ? "" : (", --impl " + o.impl + " only").c_str());
  std::printf("- target: %zu triangles at 30 degrees with a size bound for holes-polyline, %zu for the other inputs; "
              "CGAL vertex cap %zu (size bound) / %zu (none), the same as gq's max_steiner; base seed %llu\n",
              o.target, o.target_of("other"), o.cap_sized(), o.cap_unsized,
              static_cast<unsigned long long>(o.seed));
  std::printf("- gqmesh: Triangulation::build + classify_domain(holes) + refine(QualityOptions{min_angle, max_area | "
              "too_big, off_centers}); \"gq ms\" all three, \"gq refine ms\" refine() alone; validate() and a check of "
              "every kept triangle on the first repetition\n");
  std::printf("- CGAL: Constrained_Delaunay_triangulation_2<Epick, Delaunay_mesh_{vertex,face}_base_2>, "
              "insert_constraints; Delaunay_mesher_2 + Delaunay_mesh_size_criteria_2(B = sin^2(angle), S), "
              "set_seeds(holes, mark = false); \"CGAL ms\" both, \"CGAL refine ms\" the mesher alone\n");
  std::printf("- size bound rows: \"area\" = gq max_area A against CGAL's edge bound S (similar triangle counts); "
              "\"edge\" = gq too_big(longest edge > S) against CGAL's S (the same criterion); CGAL's columns are "
              "the same run for both\n");

  std::vector<Input> inputs;
  inputs.push_back(holes_polyline(o.seed));
  inputs.push_back(lake_like());
  inputs.push_back(square());

  std::vector<Group> groups;
  std::vector<Row> rows;
  std::vector<const Input*> ran_inputs;
  std::vector<Bounds> ran_bounds;
  for (const Input& in : inputs) {
    if (!selected_case(o, in.name)) continue;
    std::vector<gq::Point2> pts(in.points.size());
    for (std::size_t i = 0; i < in.points.size(); ++i) pts[i] = {in.points[i].x, in.points[i].y};
    const std::unique_ptr<CgalMesher> cgal = make_cgal_mesher(in.points, in.segs, in.holes);
    const bool want_sized = o.size.empty() || o.size != "none";
    Bounds bounds;
    if (want_sized) {
      std::fprintf(stderr, "%s: calibrating the size bounds ...\n", in.name);
      bounds = calibrate(in, pts, cgal.get(), o);
    }
    ran_inputs.push_back(&in);
    ran_bounds.push_back(bounds);
    for (std::size_t a = 0; a < angles().size(); ++a) {
      if (!o.angle.empty() && o.angle != angles()[a].label) continue;
      for (const bool sized : {false, true}) {
        if (!o.size.empty() && (o.size == "none") == sized) continue;
        Group g;
        g.in = &in;
        g.angle = a;
        g.sized = sized;
        g.bounds = bounds;
        groups.push_back(g);
        std::vector<std::size_t> mine;
        for (const Size s : {Size::none, Size::area, Size::edge}) {
          if ((s != Size::none) != sized) continue;
          if (!o.size.empty() && o.size != name_of(s)) continue;
          for (const int variant : {0, 1, 2}) {
            if (!o.variant.empty() && o.variant != variant_key(variant)) continue;
            if (o.variant.empty() && variant == 2 && sized) continue;
            Row r;
            r.group = groups.size() - 1;
            r.size = s;
            r.variant = variant;
            mine.push_back(rows.size());
            rows.push_back(std::move(r));
          }
        }
        run_group(groups.back(), rows, mine, pts, cgal.get(), o);
      }
    }
  }
  if (ran_inputs.empty()) {
    std::fprintf(stderr, "gq_bench_refine: no case named '%s'; cases:", o.only.c_str());
    for (const Input& in : inputs) std::fprintf(stderr, " %s", in.name);
    std::fprintf(stderr, "\n");
    return 2;
  }

  std::printf("\n### Cases\n\n| case | input | points | segments | holes | domain area | input angles < 60 deg | "
              "A (gq max_area) | S (longest edge) | calibration of A | calibration of S | seed |\n"
              "|---|---|--:|--:|--:|--:|--:|--:|--:|---|---|--:|\n");
  for (std::size_t i = 0; i < ran_inputs.size(); ++i) {
    const Input& in = *ran_inputs[i];
    const Bounds& b = ran_bounds[i];
    std::printf("| %s | %s | %zu | %zu | %zu | %.4f | %zu | %s | %s | %s | %s | %s |\n", in.name, in.what,
                in.points.size(), in.segs.size(), in.holes.size(), in.area, in.small_angles,
                b.area > 0 ? fmt("%.4g", b.area).c_str() : "-", b.edge > 0 ? fmt("%.4g", b.edge).c_str() : "-",
                b.area_how.empty() ? "-" : b.area_how.c_str(), b.edge_how.empty() ? "-" : b.edge_how.c_str(),
                in.seeded ? std::to_string(in.seed).c_str() : "- (fixed)");
  }
  print_main_table(rows, groups);
  print_detail_table(rows, groups);
  print_verdicts(rows, groups, o);

#if defined(__unix__) || defined(__APPLE__)
  rusage ru{};
  getrusage(RUSAGE_SELF, &ru);
  std::printf("\n- peak RSS of this process (getrusage ru_maxrss): %.1f MiB%s\n", static_cast<double>(ru.ru_maxrss) / 1024.0,
              o.impl.empty() ? " (both implementations; run with --impl gq or --impl cgal for each alone)" : "");
#endif

  bool ok = true;
  std::vector<std::string> gq_fail, cgal_fail;
  for (const Row& r : rows) {
    ok = ok && r.failures.empty();
    gq_fail.insert(gq_fail.end(), r.failures.begin(), r.failures.end());
  }
  for (const Group& g : groups) cgal_fail.insert(cgal_fail.end(), g.failures.begin(), g.failures.end());
  print_failures("gqmesh failures", gq_fail);
  print_failures("CGAL failures", cgal_fail);
  return ok ? 0 : 1;
}

}  // namespace
}  // namespace gqbench::refine

int main(int argc, char** argv) {
  gqbench::refine::Options opt;
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    const bool has_value = i + 1 < argc;
    if ((std::strcmp(a, "--target-triangles") == 0 || std::strcmp(a, "--n") == 0) && has_value) {
      opt.target = std::max<std::size_t>(100, std::strtoull(argv[++i], nullptr, 0));
    } else if (std::strcmp(a, "--side-target") == 0 && has_value) {
      opt.side_target = std::strtoull(argv[++i], nullptr, 0);
      if (opt.side_target != 0) opt.side_target = std::max<std::size_t>(100, opt.side_target);
    } else if (std::strcmp(a, "--reps") == 0 && has_value) {
      opt.reps = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(a, "--seed") == 0 && has_value) {
      opt.seed = std::strtoull(argv[++i], nullptr, 0);
    } else if (std::strcmp(a, "--case") == 0 && has_value) {
      opt.only = argv[++i];
    } else if (std::strcmp(a, "--angle") == 0 && has_value) {
      opt.angle = argv[++i];
    } else if (std::strcmp(a, "--size") == 0 && has_value) {
      opt.size = argv[++i];
    } else if (std::strcmp(a, "--variant") == 0 && has_value) {
      opt.variant = argv[++i];
    } else if (std::strcmp(a, "--impl") == 0 && has_value) {
      opt.impl = argv[++i];
    } else if (std::strcmp(a, "--area") == 0 && has_value) {
      opt.area = std::strtod(argv[++i], nullptr);
    } else if (std::strcmp(a, "--edge") == 0 && has_value) {
      opt.edge = std::strtod(argv[++i], nullptr);
    } else if (std::strcmp(a, "--cap") == 0 && has_value) {
      opt.cap = std::strtoull(argv[++i], nullptr, 0);
    } else if (std::strcmp(a, "--cap-unsized") == 0 && has_value) {
      opt.cap_unsized = std::strtoull(argv[++i], nullptr, 0);
    } else if (std::strcmp(a, "--no-check") == 0) {
      opt.check = false;
    } else if (std::strcmp(a, "--wall") == 0) {
      gqbench::refine::g_wall_clock = true;
    } else {
      std::fprintf(stderr,
                   "usage: %s [--target-triangles N] [--side-target N] [--reps R] [--case NAME] [--angle 20.7|30|33|34] "
                   "[--size none|area|edge] [--variant cc|off|fewest] [--impl gq|cgal] [--area A] [--edge S] [--seed S] "
                   "[--cap N] [--cap-unsized N] [--no-check] [--wall]\n"
                   "cases: holes-polyline lake-like square\n",
                   argv[0]);
      return 2;
    }
  }
  const bool bad_impl = !opt.impl.empty() && opt.impl != "gq" && opt.impl != "cgal";
  const bool bad_size = !opt.size.empty() && opt.size != "none" && opt.size != "area" && opt.size != "edge";
  const bool bad_variant = !opt.variant.empty() && opt.variant != "cc" && opt.variant != "off" &&
                           opt.variant != "fewest";
  if (bad_impl || bad_size || bad_variant) {
    std::fprintf(stderr, "gq_bench_refine: --impl takes gq or cgal, --size none, area or edge, --variant cc, off or fewest\n");
    return 2;
  }
  try {
    return gqbench::refine::run(opt);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gq_bench_refine: %s\n", e.what());
    return 1;
  }
}
