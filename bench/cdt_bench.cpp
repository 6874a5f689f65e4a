// gq_bench_cdt: gqmesh's Delaunay and constrained Delaunay triangulation (gq::Triangulation::build)
// side by side with CGAL, measured in the same run on the same pre-generated input.
//
//   gq_bench_cdt [--n N] [--reps R] [--case NAME] [--segments M] [--seed S] [--wall] [--impl gq|cgal]
//   gq_bench_cdt --write-node FILE [--n N] [--seed S]
//
// Cases (--case takes a name or a prefix: "dt" runs the four Delaunay cases, "cdt" the three
// constrained ones):
//   dt-uniform           N points uniform in the unit square
//   dt-circle-perturbed  N points at random angles on the unit circle, radius 1 + 1e-10 * [-1, 1)
//   dt-circle-exact      N points (cos t, sin t) at random angles t, rounded to doubles
//   dt-clustered         N points in 100 Gaussian clusters (sigma 1e-3) with centers uniform in the square
//   cdt-noncrossing      N uniform points and M (default 50,000) non-crossing segments: edges of the
//                        Delaunay triangulation (built with CGAL, untimed) of the first 2M points,
//                        for M of those points in random order the shortest edge not yet taken;
//                        each crosses a few edges of the triangulation of all N points
//   cdt-crossing         364 segments alone (728 endpoints): 300 with endpoints uniform in the unit
//                        square, 64 nearly concurrent ones (through within 1e-12 of one point,
//                        endpoints on a circle of radius 0.45 around it)
//   cdt-crossing-dense   the same 364 segments (from cdt-crossing's seed) with N uniform points
// gqmesh: gq::Triangulation::build(points, segments, &report), then round_to_doubles() (the exact
// crossing vertices to doubles, as the CLI writes them; timed with the build); gq::validate() runs
// on the first repetition (untimed) and must pass. CGAL: Delaunay_triangulation_2<Epick> with a range insert;
// Constrained_Delaunay_triangulation_2 with Epick and No_constraint_intersection_requiring_constructions_tag
// (cdt-noncrossing) or Epeck and Exact_intersections_tag (the crossing cases), insert_constraints.
// Each repetition times gqmesh then CGAL (alternating, so a disturbance hits both), R times (default
// 3); the minimum is reported. Only construction is timed, not the destruction or the checks.
// On the first repetition the triangles of both are compared (as input-index triples) where the
// result is unique (no constructed vertices), and the crossings are counted exactly (GMP rationals,
// all pairs) and printed beside gqmesh's BuildReport::crossings and CGAL's vertex count increase.
//
// --wall times with std::chrono::steady_clock instead of the thread's CPU time; --impl gq|cgal runs
// one implementation only (for profiling with perf; the other's columns read n/a).
// --write-node FILE writes N points uniform in the unit square as a Triangle .node file (1-based,
// no attributes, no markers, shortest round-trip decimals), for bench/cli_bench.sh.
//
// Output: markdown tables on stdout, then pass/fail against the targets. Exit status 1 if gqmesh
// threw or failed validate() on any case, 0 otherwise.
#include <gq/kernel/error.hpp>
#include <gq/mesher/triangulation.hpp>
#include <gq/mesher/validate.hpp>

#include <gmpxx.h>
#include <mpfr.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <fstream>
#include <numbers>
#include <span>
#include <string>
#include <utility>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <time.h>
#endif

#include "bench_util.hpp"
#include "cdt_cgal.hpp"

namespace gqbench::cdt {

bool g_wall_clock = false;

namespace {

// --- Input ---------------------------------------------------------------------------------------


struct Input {
  std::vector<XY> points;
  std::vector<Seg> segs;
};

std::vector<XY> uniform_points(std::size_t n, Rng& r) {
  std::vector<XY> p(n);
  for (XY& q : p) q = {r.uniform(), r.uniform()};
  return p;
}

std::vector<XY> circle_points(std::size_t n, Rng& r, double perturbation) {
  std::vector<XY> p(n);
  for (XY& q : p) {
    const double t = 2.0 * std::numbers::pi * r.uniform();
    const double rad = perturbation == 0.0 ? 1.0 : 1.0 + perturbation * r.symmetric();
    q = {rad * std::cos(t), rad * std::sin(t)};
  }
  return p;
}

std::vector<XY> clustered_points(std::size_t n, Rng& r) {
  constexpr int clusters = 100;
  constexpr double sigma = 1e-3;
  std::vector<XY> centers(clusters);
  for (XY& c : centers) c = {r.uniform(), r.uniform()};
  std::vector<XY> p(n);
  for (XY& q : p) {
    const XY& c = centers[r.below(clusters)];
    q = {c.x + sigma * r.normal(), c.y + sigma * r.normal()};
  }
  return p;
}

// M non-crossing segments among the first 2M points: Delaunay edges of those points (edges of one
// triangulation never cross), for M of them in random order the shortest incident edge not yet used.
std::vector<Seg> noncrossing_segments(const std::vector<XY>& points, std::size_t m, Rng& r) {
  const std::size_t k = std::min(points.size(), 2 * m);
  if (k < 3 || m == 0) return {};
  const std::vector<XY> sub(points.begin(), points.begin() + static_cast<std::ptrdiff_t>(k));
  const std::vector<Seg> edges = cgal_delaunay_edges(sub);
  // Adjacency (CSR) over edge indices.
  std::vector<std::uint32_t> start(k + 1, 0), adj(2 * edges.size());
  for (const Seg& e : edges) ++start[e[0] + 1], ++start[e[1] + 1];
  for (std::size_t i = 0; i < k; ++i) start[i + 1] += start[i];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < edges.size(); ++i)
    for (const std::uint32_t v : edges[i]) adj[fill[v]++] = static_cast<std::uint32_t>(i);
  std::vector<std::uint32_t> order(k);
  for (std::size_t i = 0; i < k; ++i) order[i] = static_cast<std::uint32_t>(i);
  for (std::size_t i = k - 1; i > 0; --i) std::swap(order[i], order[r.below(i + 1)]);
  std::vector<std::uint8_t> used(edges.size(), 0);
  std::vector<Seg> out;
  out.reserve(m);
  auto len2 = [&](const Seg& e) {
    const double dx = sub[e[0]].x - sub[e[1]].x, dy = sub[e[0]].y - sub[e[1]].y;
    return dx * dx + dy * dy;
  };
  for (std::size_t pass = 0; pass < 4 && out.size() < m; ++pass)
    for (const std::uint32_t v : order) {
      if (out.size() >= m) break;
      std::uint32_t best = 0xffffffffu;
      for (std::uint32_t j = start[v]; j < start[v + 1]; ++j) {
        const std::uint32_t e = adj[j];
        if (!used[e] && (best == 0xffffffffu || len2(edges[e]) < len2(edges[best]))) best = e;
      }
      if (best == 0xffffffffu) continue;
      used[best] = 1;
      // Random direction, so that neither implementation benefits from a consistent orientation.
      const Seg& e = edges[best];
      out.push_back((r.next() & 1) != 0 ? Seg{e[0], e[1]} : Seg{e[1], e[0]});
    }
  return out;
}

// 300 segments with endpoints uniform in the unit square and 64 nearly concurrent ones, appended
// to points (each segment's endpoints are two new points).
constexpr std::size_t random_crossing = 300, concurrent = 64;

void add_crossing_segments(Input& in, Rng& r) {
  auto add = [&](XY a, XY b) {
    const auto i = static_cast<std::uint32_t>(in.points.size());
    in.points.push_back(a);
    in.points.push_back(b);
    in.segs.push_back({i, i + 1});
  };
  for (std::size_t i = 0; i < random_crossing; ++i) {
    const XY a{r.uniform(), r.uniform()};
    const XY b{r.uniform(), r.uniform()};
    add(a, b);
  }
  const XY c{0.5 + 0.01 * r.symmetric(), 0.5 + 0.01 * r.symmetric()};
  constexpr double radius = 0.45, offset = 1e-12;
  for (std::size_t k = 0; k < concurrent; ++k) {
    const double t = std::numbers::pi * (static_cast<double>(k) + 0.5 * r.uniform()) / static_cast<double>(concurrent);
    const double dx = std::cos(t), dy = std::sin(t);
    const double o = offset * r.symmetric();  // the line's distance from c (plus rounding)
    const XY m{c.x - o * dy, c.y + o * dx};
    add(XY{m.x + radius * dx, m.y + radius * dy}, XY{m.x - radius * dx, m.y - radius * dy});
  }
}

std::size_t distinct_points(const std::vector<XY>& p) {
  std::vector<std::pair<double, double>> v(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) v[i] = {p[i].x, p[i].y};
  std::sort(v.begin(), v.end());
  return static_cast<std::size_t>(std::unique(v.begin(), v.end()) - v.begin());
}

// --- Exact crossing count (GMP rationals, independent of both implementations) ------------------

struct ExactCrossings {
  std::size_t proper_pairs = 0;     // interiors cross at one point
  std::size_t distinct_points = 0;  // distinct exact crossing points of those pairs
  std::size_t touching_pairs = 0;   // meet at one point that is an endpoint of one of them (not shared)
  std::size_t overlapping_pairs = 0;  // collinear, sharing more than a point
  /// The exact crossing points rounded to the nearest doubles (MPFR, round to nearest even), sorted
  /// and unique: where a triangulation in doubles should put its crossing vertices.
  std::vector<std::pair<double, double>> rounded;
  std::size_t rounded_on_input = 0;  // rounded crossing points equal to an input point
  double ms = 0.0;
};

int sign(const mpq_class& q) { return sgn(q); }

mpq_class orient(const mpq_class& ax, const mpq_class& ay, const mpq_class& bx, const mpq_class& by,
                 const mpq_class& cx, const mpq_class& cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

ExactCrossings count_crossings(const std::vector<XY>& points, const std::vector<Seg>& segs) {
  const double t0 = now_wall_ns();
  ExactCrossings out;
  const std::size_t m = segs.size();
  std::vector<mpq_class> x(2 * m), y(2 * m);
  std::vector<std::array<double, 4>> box(m);
  for (std::size_t i = 0; i < m; ++i) {
    const XY a = points[segs[i][0]], b = points[segs[i][1]];
    x[2 * i] = a.x, y[2 * i] = a.y, x[2 * i + 1] = b.x, y[2 * i + 1] = b.y;
    box[i] = {std::min(a.x, b.x), std::max(a.x, b.x), std::min(a.y, b.y), std::max(a.y, b.y)};
  }
  std::vector<std::pair<mpq_class, mpq_class>> pts;
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t j = i + 1; j < m; ++j) {
      // Closed boxes that do not meet (an exact comparison of doubles): no intersection.
      if (box[i][1] < box[j][0] || box[j][1] < box[i][0] || box[i][3] < box[j][2] || box[j][3] < box[i][2]) continue;
      const std::size_t p = 2 * i, q = 2 * j;
      const int o1 = sign(orient(x[p], y[p], x[p + 1], y[p + 1], x[q], y[q]));
      const int o2 = sign(orient(x[p], y[p], x[p + 1], y[p + 1], x[q + 1], y[q + 1]));
      const int o3 = sign(orient(x[q], y[q], x[q + 1], y[q + 1], x[p], y[p]));
      const int o4 = sign(orient(x[q], y[q], x[q + 1], y[q + 1], x[p + 1], y[p + 1]));
      if (o1 == 0 && o2 == 0) {
        // Collinear (boxes meet): overlapping unless they only share an endpoint.
        const bool share = (segs[i][0] == segs[j][0] || segs[i][0] == segs[j][1] || segs[i][1] == segs[j][0] ||
                            segs[i][1] == segs[j][1]);
        if (!share) ++out.overlapping_pairs;
        continue;
      }
      if (o1 * o2 < 0 && o3 * o4 < 0) {
        ++out.proper_pairs;
        // p + t (p' - p) with t = orient(q, q', p) / (orient(q, q', p) - orient(q, q', p')).
        const mpq_class a3 = orient(x[q], y[q], x[q + 1], y[q + 1], x[p], y[p]);
        const mpq_class a4 = orient(x[q], y[q], x[q + 1], y[q + 1], x[p + 1], y[p + 1]);
        const mpq_class t = a3 / (a3 - a4);
        pts.emplace_back(x[p] + t * (x[p + 1] - x[p]), y[p] + t * (y[p + 1] - y[p]));
        continue;
      }
      if (o1 * o2 <= 0 && o3 * o4 <= 0) ++out.touching_pairs;  // one of the signs is zero
    }
  std::sort(pts.begin(), pts.end());
  out.distinct_points = static_cast<std::size_t>(std::unique(pts.begin(), pts.end()) - pts.begin());
  mpfr_t f;
  mpfr_init2(f, 53);
  auto nearest = [&](const mpq_class& q) {
    mpfr_set_q(f, q.get_mpq_t(), MPFR_RNDN);
    return mpfr_get_d(f, MPFR_RNDN);
  };
  for (std::size_t i = 0; i < out.distinct_points; ++i) out.rounded.emplace_back(nearest(pts[i].first), nearest(pts[i].second));
  mpfr_clear(f);
  std::sort(out.rounded.begin(), out.rounded.end());
  out.rounded.erase(std::unique(out.rounded.begin(), out.rounded.end()), out.rounded.end());
  std::vector<std::pair<double, double>> in(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) in[i] = {points[i].x, points[i].y};
  std::sort(in.begin(), in.end());
  for (const auto& q : out.rounded)
    if (std::binary_search(in.begin(), in.end(), q)) ++out.rounded_on_input;
  out.ms = (now_wall_ns() - t0) * 1e-6;
  return out;
}

// --- gqmesh -------------------------------------------------------------------------------------

struct GqRun {
  double cpu_ms = 0.0, wall_ms = 0.0;
  std::size_t vertices = 0, triangles = 0;
  gq::BuildReport report;
  gq::RoundingReport rounding;
  std::vector<Tri> tris;
  std::vector<std::pair<double, double>> crossing_vertices;  // the points of VertexKind::crossing vertices
  bool validated = false, valid = false;
  std::string validation;  // summary when invalid
  std::string error;       // what() of an exception
};

GqRun run_gq(const std::vector<gq::Point2>& pts, const std::vector<Seg>& segs, bool check) {
  GqRun r;
  try {
    const double c0 = now_cpu_ns(), w0 = now_wall_ns();
    gq::Triangulation t = gq::Triangulation::build(pts, segs, &r.report);
    // What would be written: the exact crossing vertices rounded to doubles (timed too).
    r.rounding = t.round_to_doubles();
    r.cpu_ms = (now_cpu_ns() - c0) * 1e-6;
    r.wall_ms = (now_wall_ns() - w0) * 1e-6;
    r.vertices = t.live_vertex_count();
    r.triangles = t.real_triangle_count();
    if (check) {
      const gq::ValidationReport v = gq::validate(t);
      r.validated = true;
      r.valid = v.ok();
      if (!r.valid) r.validation = v.summary();
      std::vector<std::uint32_t> input_of(t.vertex_count(), not_input);
      for (std::size_t i = 0; i < pts.size(); ++i) {
        const gq::VertexId v_i = t.input_vertex(i);
        if (input_of[v_i] == not_input) input_of[v_i] = static_cast<std::uint32_t>(i);
      }
      const auto tv = t.triangles();
      r.tris.reserve(tv.size());
      for (const auto& tri : tv) {
        const std::uint32_t a = input_of[tri[0]], b = input_of[tri[1]], c = input_of[tri[2]];
        if (b < a && b < c)
          r.tris.push_back({b, c, a});
        else if (c < a && c < b)
          r.tris.push_back({c, a, b});
        else
          r.tris.push_back({a, b, c});
      }
      std::sort(r.tris.begin(), r.tris.end());
      for (gq::VertexId u = 0; u < t.vertex_count(); ++u)
        if (t.is_live(u) && t.kind(u) == gq::VertexKind::crossing) r.crossing_vertices.emplace_back(t.point(u).x, t.point(u).y);
    }
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  return r;
}

// --- Cases --------------------------------------------------------------------------------------

enum class Kind { dt, cdt_noncrossing, cdt_crossing };

struct CaseDef {
  const char* name;
  Kind kind;
  const char* what;
};

constexpr CaseDef all_cases[] = {
    {"dt-uniform", Kind::dt, "uniform in the unit square"},
    {"dt-circle-perturbed", Kind::dt, "unit circle, radius 1 + 1e-10 * [-1, 1)"},
    {"dt-circle-exact", Kind::dt, "(cos t, sin t) rounded to doubles"},
    {"dt-clustered", Kind::dt, "100 Gaussian clusters, sigma 1e-3"},
    {"cdt-noncrossing", Kind::cdt_noncrossing, "uniform points, non-crossing Delaunay edges of a subset"},
    {"cdt-crossing", Kind::cdt_crossing, "300 random + 64 nearly concurrent segments, endpoints only"},
    {"cdt-crossing-dense", Kind::cdt_crossing, "the same 364 segments with N uniform points"},
};

struct Options {
  std::size_t n = 1000000;
  std::size_t segments = 50000;
  int reps = 3;
  std::uint64_t seed = 20261212;
  std::string only;
  std::string impl;  // when set (gq or cgal), only that implementation runs (for profiling)
  std::string write_node;
};

struct Result {
  const CaseDef* def = nullptr;
  std::uint64_t seed = 0;
  std::size_t points = 0, distinct = 0, segs = 0;
  std::string cgal_desc;
  std::vector<double> gq_cpu, gq_wall, cgal_cpu, cgal_wall;
  GqRun gq_first;
  CgalRun cgal_first;
  std::string compare;  // "identical", "n differ", "n/a ..."
  bool compared_equal = false, compared = false;
  bool crossing = false;
  ExactCrossings exact;
  std::size_t gq_crossing_vertices = 0, gq_crossing_rounded_exact = 0;  // and how many are a rounded exact crossing
  std::vector<std::string> gq_failures;  // one line per failure (case, seed, repetition, message)
  std::vector<std::string> cgal_failures;
};

// Case k runs with seed base + 1000 k; cdt-crossing-dense takes its segments from cdt-crossing's seed.
std::uint64_t case_seed(const Options& o, std::size_t k) { return o.seed + 1000 * k; }
std::uint64_t crossing_seed(const Options& o) {
  for (std::size_t k = 0; k < std::size(all_cases); ++k)
    if (std::strcmp(all_cases[k].name, "cdt-crossing") == 0) return case_seed(o, k);
  return o.seed;
}

double min_of(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }

Input make_input(const CaseDef& d, const Options& o, std::uint64_t seed) {
  Rng r{seed};
  Input in;
  const std::string name = d.name;
  if (name == "dt-uniform") {
    in.points = uniform_points(o.n, r);
  } else if (name == "dt-circle-perturbed") {
    in.points = circle_points(o.n, r, 1e-10);
  } else if (name == "dt-circle-exact") {
    in.points = circle_points(o.n, r, 0.0);
  } else if (name == "dt-clustered") {
    in.points = clustered_points(o.n, r);
  } else if (name == "cdt-noncrossing") {
    in.points = uniform_points(o.n, r);
    in.segs = noncrossing_segments(in.points, o.segments, r);
  } else if (name == "cdt-crossing") {
    add_crossing_segments(in, r);
  } else if (name == "cdt-crossing-dense") {
    in.points = uniform_points(o.n, r);
    Rng rs{crossing_seed(o)};  // the segments of cdt-crossing
    add_crossing_segments(in, rs);
  }
  return in;
}

std::string fail_line(const Result& res, int rep, const std::string& msg) {
  char head[160];
  std::snprintf(head, sizeof head, "%s (seed %llu, repetition %d): ", res.def->name,
                static_cast<unsigned long long>(res.seed), rep + 1);
  std::string m = msg;
  for (char& ch : m)
    if (ch == '\n') ch = ';';
  return head + m;
}

Result run_case(const CaseDef& d, std::uint64_t seed, const Options& o) {
  Result res;
  res.def = &d;
  res.seed = seed;
  std::fprintf(stderr, "%s: generating ...\n", d.name);
  const Input in = make_input(d, o, seed);
  res.points = in.points.size();
  res.segs = in.segs.size();
  res.distinct = distinct_points(in.points);
  res.crossing = d.kind == Kind::cdt_crossing;
  std::vector<gq::Point2> gpts(in.points.size());
  for (std::size_t i = 0; i < in.points.size(); ++i) gpts[i] = {in.points[i].x, in.points[i].y};

  std::unique_ptr<CgalCase> cgal;
  if (d.kind == Kind::dt)
    cgal = make_cgal_delaunay(in.points);
  else
    cgal = make_cgal_cdt(res.crossing ? CdtKernel::epeck_exact_intersections : CdtKernel::epick_no_constructions,
                         in.points, in.segs);
  res.cgal_desc = cgal->description();
  if (res.crossing) {
    std::fprintf(stderr, "%s: counting crossings exactly ...\n", d.name);
    res.exact = count_crossings(in.points, in.segs);
  }

  for (int rep = 0; rep < o.reps; ++rep) {
    const bool first = rep == 0;
    std::fprintf(stderr, "%s: repetition %d/%d: gqmesh ...\n", d.name, rep + 1, o.reps);
    GqRun g;
    if (o.impl != "cgal") g = run_gq(gpts, in.segs, first);
    if (o.impl == "cgal") {
      g.error = "not run (--impl cgal)";
    } else if (!g.error.empty()) {
      res.gq_failures.push_back(fail_line(res, rep, "threw: " + g.error));
    } else {
      res.gq_cpu.push_back(g.cpu_ms);
      res.gq_wall.push_back(g.wall_ms);
      if (g.validated && !g.valid) res.gq_failures.push_back(fail_line(res, rep, "validate() failed: " + g.validation));
    }
    std::fprintf(stderr, "%s: repetition %d/%d: CGAL ...\n", d.name, rep + 1, o.reps);
    CgalRun c;
    if (o.impl != "gq") c = cgal->run(first && !res.crossing);
    if (o.impl == "gq") {
      c.error = "not run (--impl gq)";
    } else if (!c.error.empty()) {
      res.cgal_failures.push_back(fail_line(res, rep, "CGAL threw: " + c.error));
    } else {
      res.cgal_cpu.push_back(c.cpu_ms);
      res.cgal_wall.push_back(c.wall_ms);
    }
    if (first) {
      if (res.crossing) {
        res.compare = "n/a (constructed vertices)";
      } else if (!g.error.empty() || !c.error.empty()) {
        res.compare = "n/a (a run failed)";
      } else {
        res.compared = true;
        res.compared_equal = g.tris == c.tris;
        if (res.compared_equal) {
          res.compare = "identical";
        } else {
          std::vector<Tri> only_gq, only_cgal;
          std::set_difference(g.tris.begin(), g.tris.end(), c.tris.begin(), c.tris.end(), std::back_inserter(only_gq));
          std::set_difference(c.tris.begin(), c.tris.end(), g.tris.begin(), g.tris.end(),
                              std::back_inserter(only_cgal));
          res.compare = std::to_string(only_gq.size()) + " only gq, " + std::to_string(only_cgal.size()) + " only CGAL";
        }
      }
      res.gq_crossing_vertices = g.crossing_vertices.size();
      for (const auto& q : g.crossing_vertices)
        if (std::binary_search(res.exact.rounded.begin(), res.exact.rounded.end(), q)) ++res.gq_crossing_rounded_exact;
      g.tris.clear();
      g.tris.shrink_to_fit();
      c.tris.clear();
      c.tris.shrink_to_fit();
      res.gq_first = std::move(g);
      res.cgal_first = std::move(c);
    }
  }
  return res;
}

// --- Output -------------------------------------------------------------------------------------

std::string validate_str(const GqRun& g) {
  if (!g.error.empty()) return "threw";
  if (!g.validated) return "not run";
  return g.valid ? "ok" : "FAILED";
}

// Primary clock (CPU or wall) and the other one.
const std::vector<double>& prim(const Result& r, bool gq) {
  return g_wall_clock ? (gq ? r.gq_wall : r.cgal_wall) : (gq ? r.gq_cpu : r.cgal_cpu);
}
const std::vector<double>& other(const Result& r, bool gq) {
  return g_wall_clock ? (gq ? r.gq_cpu : r.cgal_cpu) : (gq ? r.gq_wall : r.cgal_wall);
}

void print_dt_table(const std::vector<Result>& rs) {
  bool any = false;
  for (const Result& r : rs) any = any || r.def->kind == Kind::dt;
  if (!any) return;
  std::printf("\n### Delaunay triangulation: ms (minimum over repetitions)\n\n");
  std::printf("| case | points | gq ms | CGAL ms | gq/CGAL | gq/CGAL (%s) | gq triangles | CGAL triangles | same triangles "
              "| gq validate | seed |\n",
              g_wall_clock ? "CPU" : "wall");
  std::printf("|---|--:|--:|--:|--:|--:|--:|--:|---|---|--:|\n");
  for (const Result& r : rs) {
    if (r.def->kind != Kind::dt) continue;
    const double g = min_of(prim(r, true)), c = min_of(prim(r, false));
    std::printf("| %s | %zu | %s | %s | %s | %s | %zu | %zu | %s | %s | %llu |\n", r.def->name, r.points,
                ms_str(g).c_str(), ms_str(c).c_str(), ratio_str(g, c).c_str(),
                ratio_str(min_of(other(r, true)), min_of(other(r, false))).c_str(), r.gq_first.triangles,
                r.cgal_first.triangles, r.compare.c_str(), validate_str(r.gq_first).c_str(),
                static_cast<unsigned long long>(r.seed));
  }
}

void print_cdt_table(const std::vector<Result>& rs) {
  bool any = false;
  for (const Result& r : rs) any = any || r.def->kind != Kind::dt;
  if (!any) return;
  std::printf("\n### Constrained Delaunay triangulation: ms (minimum over repetitions)\n\n");
  std::printf("| case | points | segments | CGAL kernel | gq ms | CGAL ms | gq/CGAL | gq/CGAL (%s) | gq vertices "
              "| CGAL vertices | gq triangles | CGAL triangles | same triangles | gq validate | seed |\n",
              g_wall_clock ? "CPU" : "wall");
  std::printf("|---|--:|--:|---|--:|--:|--:|--:|--:|--:|--:|--:|---|---|--:|\n");
  for (const Result& r : rs) {
    if (r.def->kind == Kind::dt) continue;
    const double g = min_of(prim(r, true)), c = min_of(prim(r, false));
    std::printf("| %s | %zu | %zu | %s | %s | %s | %s | %s | %zu | %zu | %zu | %zu | %s | %s | %llu |\n", r.def->name,
                r.points, r.segs, r.crossing ? "Epeck, Exact_intersections_tag" : "Epick, No_constraint_intersection_requiring_constructions_tag",
                ms_str(g).c_str(), ms_str(c).c_str(), ratio_str(g, c).c_str(),
                ratio_str(min_of(other(r, true)), min_of(other(r, false))).c_str(), r.gq_first.vertices,
                r.cgal_first.vertices, r.gq_first.triangles, r.cgal_first.triangles, r.compare.c_str(),
                validate_str(r.gq_first).c_str(), static_cast<unsigned long long>(r.seed));
  }
}

void print_crossing_table(const std::vector<Result>& rs) {
  bool any = false;
  for (const Result& r : rs) any = any || r.crossing;
  if (!any) return;
  std::printf("\n### Crossings: exact count (GMP rationals, all pairs) against gqmesh and CGAL\n\n");
  std::printf("| case | segments | exact crossing pairs | exact distinct crossing points | distinct after rounding to "
              "doubles | touching pairs | overlapping pairs | gq BuildReport::crossings | gq new vertices | gq crossing "
              "vertices = a rounded exact crossing | gq rounding (rounded / displaced / merged / rebuilds; max displacement) | CGAL new vertices |\n");
  std::printf("|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n");
  for (const Result& r : rs) {
    if (!r.crossing) continue;
    const GqRun& g = r.gq_first;
    if (r.exact.rounded_on_input > 0)
      std::fprintf(stderr, "%s: %zu rounded crossing points coincide with input points\n", r.def->name,
                   r.exact.rounded_on_input);
    const bool gok = g.error.empty(), cok = r.cgal_first.error.empty();
    const std::string gnew = gok ? std::to_string(static_cast<long long>(g.vertices) - static_cast<long long>(r.distinct)) : "threw";
    const std::string cnew =
        cok ? std::to_string(static_cast<long long>(r.cgal_first.vertices) - static_cast<long long>(r.distinct)) : "threw";
    char rounding[96];
    std::snprintf(rounding, sizeof rounding, "%zu / %zu / %zu / %zu; %.3g", g.rounding.rounded, g.rounding.displaced,
                  g.rounding.merged, g.rounding.rebuilds, g.rounding.max_displacement);
    const std::string match =
        gok ? std::to_string(r.gq_crossing_rounded_exact) + " of " + std::to_string(r.gq_crossing_vertices) : "-";
    std::printf("| %s | %zu | %zu | %zu | %zu | %zu | %zu | %s | %s | %s | %s | %s |\n", r.def->name, r.segs,
                r.exact.proper_pairs, r.exact.distinct_points, r.exact.rounded.size(), r.exact.touching_pairs,
                r.exact.overlapping_pairs, gok ? std::to_string(g.report.crossings).c_str() : "threw", gnew.c_str(),
                match.c_str(), gok ? rounding : "-", cnew.c_str());
  }
}

void print_all_runs(const std::vector<Result>& rs) {
  std::printf("\n### Every repetition (ms, %s)\n\n", g_wall_clock ? "wall" : "thread CPU");
  std::printf("| case | gq | CGAL |\n|---|---|---|\n");
  for (const Result& r : rs) {
    auto join = [](const std::vector<double>& v) {
      std::string s;
      for (double x : v) s += (s.empty() ? "" : ", ") + ms_str(x);
      return s.empty() ? std::string("-") : s;
    };
    std::printf("| %s | %s | %s |\n", r.def->name, join(prim(r, true)).c_str(), join(prim(r, false)).c_str());
  }
}


void print_verdicts(const std::vector<Result>& rs) {
  std::printf("\n### Targets\n\n");
  Verdicts v;
  for (const Result& r : rs) {
    const std::string cell = r.def->name;
    char buf[256];
    if (!r.gq_failures.empty()) {
      v.check(false, cell + ": gqmesh ran and validate() passed (" + std::to_string(r.gq_failures.size()) +
                         " failure(s), see below)");
    } else {
      v.check(true, cell + ": gqmesh ran and validate() passed");
    }
    const double g = min_of(prim(r, true)), c = min_of(prim(r, false));
    if (g > 0.0 && c > 0.0) {
      std::snprintf(buf, sizeof buf, ": gq/CGAL = %.2f (target <= 1.0)", g / c);
      v.check(g <= c, cell + buf);
      if (r.def->kind == Kind::dt)
        std::printf("- info %s: aim 0.5x %s\n", cell.c_str(), g <= 0.5 * c ? "met" : "not met");
    } else {
      v.check(false, cell + ": no successful timing of both implementations");
    }
    if (r.compared) v.check(r.compared_equal, cell + ": same triangles as CGAL (" + r.compare + ")");
    if (r.crossing && r.gq_first.error.empty()) {
      const long long gnew = static_cast<long long>(r.gq_first.vertices) - static_cast<long long>(r.distinct);
      v.check(r.gq_crossing_vertices == r.exact.rounded.size() && r.gq_crossing_rounded_exact == r.gq_crossing_vertices,
              cell + ": gq's crossing vertices are exactly the exact crossing points rounded to doubles (" +
                  std::to_string(r.gq_crossing_rounded_exact) + " of " + std::to_string(r.gq_crossing_vertices) +
                  " match, " + std::to_string(r.exact.rounded.size()) + " expected)");
      std::snprintf(buf, sizeof buf,
                    "- info %s: exact distinct crossing points %zu, gq crossings %zu (new vertices %lld), CGAL new "
                    "vertices %lld\n",
                    cell.c_str(), r.exact.distinct_points, r.gq_first.report.crossings, gnew,
                    static_cast<long long>(r.cgal_first.vertices) - static_cast<long long>(r.distinct));
      std::printf("%s", buf);
    }
  }
  std::printf("\n%d passed, %d failed\n", v.pass, v.fail);
}

// --- --write-node --------------------------------------------------------------------------------

int write_node(const Options& o) {
  std::FILE* f = std::fopen(o.write_node.c_str(), "wb");
  if (f == nullptr) {
    std::fprintf(stderr, "gq_bench_cdt: cannot open %s for writing\n", o.write_node.c_str());
    return 1;
  }
  Rng r{o.seed};
  std::vector<char> buf(1 << 16);
  std::size_t used = 0;
  auto flush = [&] {
    std::fwrite(buf.data(), 1, used, f);
    used = 0;
  };
  used = static_cast<std::size_t>(std::snprintf(buf.data(), buf.size(), "%zu 2 0 0\n", o.n));
  for (std::size_t i = 0; i < o.n; ++i) {
    if (buf.size() - used < 128) flush();
    char* p = buf.data() + used;
    char* const end = buf.data() + buf.size();
    p = std::to_chars(p, end, i + 1).ptr;
    *p++ = ' ';
    p = std::to_chars(p, end, r.uniform()).ptr;
    *p++ = ' ';
    p = std::to_chars(p, end, r.uniform()).ptr;
    *p++ = '\n';
    used = static_cast<std::size_t>(p - buf.data());
  }
  flush();
  const bool ok = std::fclose(f) == 0;
  if (!ok) std::fprintf(stderr, "gq_bench_cdt: error writing %s\n", o.write_node.c_str());
  else std::fprintf(stderr, "gq_bench_cdt: wrote %zu points to %s (seed %llu)\n", o.n, o.write_node.c_str(),
                    static_cast<unsigned long long>(o.seed));
  return ok ? 0 : 1;
}

// A case name selects that case alone; otherwise a prefix selects a group ("dt": dt-*, "cdt": cdt-*).
bool selected(const Options& o, const std::string& name) {
  if (o.only.empty()) return true;
  for (const CaseDef& d : all_cases)
    if (o.only == d.name) return name == o.only;
  return name.rfind(o.only + "-", 0) == 0;
}

int run(const Options& o) {
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  std::printf("## gqmesh triangulation benchmark (gq_bench_cdt)\n\n");
  std::printf("- date: %s\n- machine: %s\n- compiler: %s\n- CGAL: %s\n", date, machine().c_str(), __VERSION__,
              cgal_version());
  std::printf("- clock: %s; construction only (not destruction or checks); minimum of %d repetitions, gqmesh and "
              "CGAL alternating\n",
              g_wall_clock ? "wall time (std::chrono::steady_clock)"
                           : "thread CPU time, user + system (clock_gettime(CLOCK_THREAD_CPUTIME_ID))",
              o.reps);
  std::printf("- N = %zu, M = %zu non-crossing segments, %zu + %zu crossing segments, base seed %llu\n", o.n,
              o.segments, random_crossing, concurrent, static_cast<unsigned long long>(o.seed));
  std::printf("- gqmesh: gq::Triangulation::build(points, segments, &report) and round_to_doubles() (timed "
              "together), gq::validate() on the first repetition\n");
  std::printf("- CGAL Delaunay: Delaunay_triangulation_2<Epick>, dt.insert(first, last)\n");
  std::printf("- CGAL CDT: Constrained_Delaunay_triangulation_2<K, Default, Itag>, insert_constraints(points, "
              "index pairs)\n");

  std::vector<Result> results;
  for (std::size_t k = 0; k < std::size(all_cases); ++k) {
    const CaseDef& d = all_cases[k];
    if (!selected(o, d.name)) continue;
    results.push_back(run_case(d, case_seed(o, k), o));
  }
  if (results.empty()) {
    std::fprintf(stderr, "gq_bench_cdt: no case named '%s'; cases:", o.only.c_str());
    for (const CaseDef& d : all_cases) std::fprintf(stderr, " %s", d.name);
    std::fprintf(stderr, "\n");
    return 2;
  }

  std::printf("\n### Cases\n\n| case | input | points | distinct | segments | seed |\n|---|---|--:|--:|--:|--:|\n");
  for (const Result& r : results)
    std::printf("| %s | %s | %zu | %zu | %zu | %llu |\n", r.def->name, r.def->what, r.points, r.distinct, r.segs,
                static_cast<unsigned long long>(r.seed));
  print_dt_table(results);
  print_cdt_table(results);
  print_crossing_table(results);
  print_all_runs(results);
  print_verdicts(results);

  bool gq_ok = true;
  std::vector<std::string> gq_fail, cgal_fail;
  for (const Result& r : results) {
    gq_ok = gq_ok && r.gq_failures.empty();
    gq_fail.insert(gq_fail.end(), r.gq_failures.begin(), r.gq_failures.end());
    cgal_fail.insert(cgal_fail.end(), r.cgal_failures.begin(), r.cgal_failures.end());
  }
  print_failures("gqmesh failures", gq_fail);
  print_failures("CGAL failures", cgal_fail);
  return gq_ok ? 0 : 1;
}

}  // namespace
}  // namespace gqbench::cdt

int main(int argc, char** argv) {
  gqbench::cdt::Options opt;
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    const bool has_value = i + 1 < argc;
    if (std::strcmp(a, "--n") == 0 && has_value) {
      opt.n = std::strtoull(argv[++i], nullptr, 0);
    } else if (std::strcmp(a, "--reps") == 0 && has_value) {
      opt.reps = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(a, "--segments") == 0 && has_value) {
      opt.segments = std::strtoull(argv[++i], nullptr, 0);
    } else if (std::strcmp(a, "--seed") == 0 && has_value) {
      opt.seed = std::strtoull(argv[++i], nullptr, 0);
    } else if (std::strcmp(a, "--case") == 0 && has_value) {
      opt.only = argv[++i];
    } else if (std::strcmp(a, "--impl") == 0 && has_value) {
      opt.impl = argv[++i];
    } else if (std::strcmp(a, "--write-node") == 0 && has_value) {
      opt.write_node = argv[++i];
    } else if (std::strcmp(a, "--wall") == 0) {
      gqbench::cdt::g_wall_clock = true;
    } else {
      std::fprintf(stderr,
                   "usage: %s [--n N] [--reps R] [--case NAME] [--segments M] [--seed S] [--wall] [--impl gq|cgal]\n"
                   "       %s --write-node FILE [--n N] [--seed S]\n"
                   "cases: dt-uniform dt-circle-perturbed dt-circle-exact dt-clustered cdt-noncrossing cdt-crossing "
                   "cdt-crossing-dense (or a prefix: dt, cdt)\n",
                   argv[0], argv[0]);
      return 2;
    }
  }
  if (!opt.write_node.empty()) return gqbench::cdt::write_node(opt);
  if (opt.n < 3) opt.n = 3;
  try {
    return gqbench::cdt::run(opt);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gq_bench_cdt: %s\n", e.what());
    return 1;
  }
}
