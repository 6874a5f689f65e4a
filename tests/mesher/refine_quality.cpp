// Refinement (Chew's Algorithm A, gq::refine): the angle bound checked exactly in GMP rationals on
// every kept triangle (for 30 degrees: the shortest edge at least the circumradius, that is
// 4 s^2 cross^2 >= a^2 b^2 c^2), exemptions only at input corners under 60 degrees (checked
// geometrically: the exempt triangle has vertices on both segments of the corner), size bounds
// (area, size function, regional limits), the budget and the edge floor, off-centers, tiny, huge and
// far-off coordinates, determinism and cancellation; validate() after every refinement.
#include <gq/kernel/constructions.hpp>
#include <gq/mesher/refine.hpp>

#include <cmath>
#include <numbers>

#include <kernel_oracle.hpp>

#include "mesher_oracle.hpp"

namespace gq::test {
namespace {

struct Pslg {
  std::vector<Point2> points;
  SegmentList segments;
  std::vector<Point2> holes;
  std::vector<RegionSeed> regions;
  double area = 0.0;  // of the domain (0: not known)
};

double shoelace(const std::vector<Point2>& pts) {
  long double a = 0;
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Point2 &u = pts[i], &w = pts[(i + 1) % pts.size()];
    a += static_cast<long double>(u.x) * w.y - static_cast<long double>(w.x) * u.y;
  }
  return static_cast<double>(std::fabs(a) / 2);
}

Pslg closed_polygon(std::vector<Point2> pts) {
  Pslg p;
  p.area = shoelace(pts);
  p.points = std::move(pts);
  for (std::uint32_t i = 0; i < p.points.size(); ++i) p.segments.push_back({i, static_cast<std::uint32_t>((i + 1) % p.points.size())});
  return p;
}

// b inside a, as a hole when `hole` (the area is a's less b's) or as a region.
Pslg append(Pslg a, const Pslg& b, bool hole = false) {
  a.area = hole ? a.area - b.area : a.area;
  const auto off = static_cast<std::uint32_t>(a.points.size());
  a.points.insert(a.points.end(), b.points.begin(), b.points.end());
  for (const auto& s : b.segments) a.segments.push_back({s[0] + off, s[1] + off});
  return a;
}

Pslg transformed(Pslg p, double scale, double dx, double dy) {
  p.area *= scale * scale;
  for (Point2& q : p.points) q = {q.x * scale + dx, q.y * scale + dy};
  for (Point2& q : p.holes) q = {q.x * scale + dx, q.y * scale + dy};
  for (RegionSeed& r : p.regions) r.point = {r.point.x * scale + dx, r.point.y * scale + dy};
  return p;
}

// The unit square with a square hole.
Pslg square_with_hole() {
  Pslg p = append(closed_polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), closed_polygon({{0.4, 0.4}, {0.6, 0.4}, {0.6, 0.6}, {0.4, 0.6}}),
                  true);
  p.holes = {{0.5, 0.5}};
  return p;
}

// A comb: thin teeth (width 0.02) with narrow gaps.
Pslg comb() {
  std::vector<Point2> pts = {{0, 0}, {1, 0}};
  for (int k = 0; k < 10; ++k) {
    const double x0 = 1 - 0.1 * k;
    pts.push_back({x0, 0.5});
    pts.push_back({x0 - 0.02, 0.5});
    pts.push_back({x0 - 0.02, 0.1});
    if (k < 9) pts.push_back({x0 - 0.1, 0.1});
  }
  pts.push_back({0, 0.1});
  return closed_polygon(pts);
}

// A regular polygon with n vertices (a dense boundary when n is large).
Pslg regular_polygon(int n, double r) {
  std::vector<Point2> pts;
  for (int k = 0; k < n; ++k) {
    const double t = 2 * std::numbers::pi * k / n;
    pts.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return closed_polygon(pts);
}

// A five-pointed star (corners of 36 degrees), a thin wedge, and two segments at one degree with a
// vertex a nanometre from one of them, inside a square.
Pslg star() {
  std::vector<Point2> pts;
  for (int k = 0; k < 10; ++k) {
    const double r = k % 2 == 0 ? 1 : 0.38, t = std::numbers::pi / 2 + k * std::numbers::pi / 5;
    pts.push_back({r * std::cos(t), r * std::sin(t)});
  }
  return closed_polygon(pts);
}
Pslg wedge(double degrees) {
  const double a = degrees * std::numbers::pi / 180;
  return closed_polygon({{0, 0}, {1, 0}, {std::cos(a), std::sin(a)}});
}
Pslg sliver() {
  Pslg p = closed_polygon({{-1, -1}, {2, -1}, {2, 2}, {-1, 2}});
  const double a = std::numbers::pi / 180;
  p.points.push_back({0, 0});
  p.points.push_back({1.5, 0});
  p.points.push_back({1.5 * std::cos(a), 1.5 * std::sin(a)});
  p.points.push_back({0.7, 1e-9});
  p.segments.push_back({4, 5});
  p.segments.push_back({4, 6});
  p.area = 9.0;  // meshed with the convex hull
  return p;
}

// The square [0, 10]^2 with round holes (regular polygons of 24 to 40 sides) and an open wavy
// polyline across the middle: short boundary edges in a large domain, where 34 degrees runs away
// without the second phase's stop.
Pslg square_with_round_holes() {
  Pslg p = closed_polygon({{0, 0}, {10, 0}, {10, 10}, {0, 10}});
  const std::array<std::array<double, 4>, 5> holes = {
      {{2.5, 2.5, 0.9, 40}, {7.0, 2.0, 0.5, 24}, {5.0, 8.3, 0.6, 32}, {2.0, 7.5, 0.45, 24}, {7.5, 7.5, 0.8, 36}}};
  for (const auto& h : holes) {
    const Pslg hole = transformed(regular_polygon(static_cast<int>(h[3]), h[2]), 1.0, h[0], h[1]);
    p = append(p, hole, true);
    p.holes.push_back({h[0], h[1]});
  }
  const auto first = static_cast<std::uint32_t>(p.points.size());
  for (int i = 0; i <= 20; ++i) {
    const double x = 0.5 + 0.45 * i;
    p.points.push_back({x, 5 + 0.35 * std::sin(2 * std::numbers::pi * x / 3.3)});
    if (i > 0) p.segments.push_back({first + static_cast<std::uint32_t>(i) - 1, first + static_cast<std::uint32_t>(i)});
  }
  return p;
}

// Nested regions with their own area limits: an outer square and an inner one.
Pslg nested_regions() {
  Pslg p = append(closed_polygon({{0, 0}, {4, 0}, {4, 4}, {0, 4}}), closed_polygon({{1, 1}, {3, 1}, {3, 3}, {1, 3}}));
  p.regions = {{{0.5, 0.5}, 1.0, 0.5}, {{2, 2}, 2.0, 0.02}};
  return p;
}

struct Refined {
  Triangulation tr;
  RefineReport report;
};

Refined mesh(const Pslg& p, const QualityOptions& q, bool convex_hull = false) {
  Refined r;
  r.tr = Triangulation::build(p.points, p.segments);
  DomainOptions d;
  d.convex_hull = convex_hull;
  d.holes = p.holes;
  d.regions = p.regions;
  const Domain domain = classify_domain(r.tr, d);
  r.report = refine(r.tr, domain, q);
  return r;
}

// The oracles of tests/support: 30 degrees exactly in rationals, other bounds in long double.
bool q_at_least_30(const Point2& a, const Point2& b, const Point2& c) {
  using namespace gq::testing;
  return !oracle_below_30(qpoint(a.data()), qpoint(b.data()), qpoint(c.data()));
}
long double smallest_angle(const Point2& a, const Point2& b, const Point2& c) {
  return gq::testing::smallest_angle_long(a.data(), b.data(), c.data());
}

// The kept triangles as point triples.
std::vector<std::array<Point2, 3>> kept(const Refined& r) {
  std::vector<std::array<Point2, 3>> out;
  for (TriangleId t = 0; t < r.tr.triangle_slots(); ++t)
    if (r.report.domain.is_inside(t))
      out.push_back({r.tr.point(r.tr.vertex(3 * t)), r.tr.point(r.tr.vertex(3 * t + 1)), r.tr.point(r.tr.vertex(3 * t + 2))});
  return out;
}

// The quality rules on the output, independently of the library: every kept triangle at least
// `degrees`, except exempt ones, and each exempt triangle has a vertex on each of two input
// segments that meet at the exempt triangle's corner at under 60 degrees (or is the corner).
void check_quality(const Refined& r, const Pslg& p, double degrees, const std::string& what) {
  BOOST_TEST_CONTEXT(what) {
    BOOST_TEST(check_valid(r.tr, what));
    std::set<TriangleId> exempt;
    for (const ExemptTriangle& e : r.report.exempt) {
      exempt.insert(e.triangle);
      const Point2 apex = r.tr.point(e.corner);
      // Two input segments through the apex, each with a vertex of the triangle on its chain (the
      // chains are checked by validate(); a split vertex is the double nearest to its point).
      std::vector<std::vector<VertexId>> at_apex;
      for (SegmentId s = 0; s < p.segments.size(); ++s) {
        const std::vector<VertexId> chain = r.tr.segment_chain(s);
        if (std::find(chain.begin(), chain.end(), e.corner) != chain.end()) at_apex.push_back(chain);
      }
      const std::array<VertexId, 3> v = {r.tr.vertex(3 * e.triangle), r.tr.vertex(3 * e.triangle + 1), r.tr.vertex(3 * e.triangle + 2)};
      bool found = false;
      for (std::size_t i = 0; i < at_apex.size() && !found; ++i)
        for (std::size_t j = 0; j < at_apex.size() && !found; ++j) {
          if (i == j) continue;
          int on_i = 0, on_j = 0;
          for (const VertexId x : v) {
            if (x == e.corner) continue;
            on_i += std::find(at_apex[i].begin(), at_apex[i].end(), x) != at_apex[i].end() ? 1 : 0;
            on_j += std::find(at_apex[j].begin(), at_apex[j].end(), x) != at_apex[j].end() ? 1 : 0;
          }
          found = on_i > 0 && on_j > 0;
        }
      BOOST_TEST(found, "exempt triangle " << e.triangle << " has no vertex on both segments of corner " << describe(apex));
      BOOST_TEST(e.corner_degrees < 60.0);
    }
    std::size_t below = 0;
    for (TriangleId t = 0; t < r.tr.triangle_slots(); ++t) {
      if (!r.report.domain.is_inside(t) || exempt.count(t) != 0) continue;
      const Point2 a = r.tr.point(r.tr.vertex(3 * t)), b = r.tr.point(r.tr.vertex(3 * t + 1)), c = r.tr.point(r.tr.vertex(3 * t + 2));
      const bool ok = degrees == 30.0 ? q_at_least_30(a, b, c) : smallest_angle(a, b, c) >= degrees - 1e-9;
      if (!ok && below++ < 5)
        BOOST_ERROR("triangle " << describe(a) << " " << describe(b) << " " << describe(c) << " is below " << degrees
                                << " degrees: " << static_cast<double>(smallest_angle(a, b, c)));
    }
    BOOST_TEST(below == 0u);
    BOOST_TEST(r.report.unrefined.empty());
    BOOST_TEST(r.report.domain.kept > 0u);
    // The kept triangles cover the domain: their area (exact) is the domain's (split points are
    // doubles near the segments, hence the tolerance).
    if (p.area > 0) {
      mpq_class area2 = 0;
      for (const auto& t : kept(r)) area2 += q_area2(t[0], t[1], t[2]);
      const double area = area2.get_d() / 2;
      double m = 0;
      for (const Point2& v : p.points) m = std::max({m, std::fabs(v.x), std::fabs(v.y)});
      const double tolerance = 1e-12 * p.area + 1e4 * ulp(m) * std::sqrt(p.area);
      BOOST_TEST(std::fabs(area - p.area) <= tolerance, "kept area " << area << ", domain area " << p.area);
    }
  }
}

BOOST_AUTO_TEST_SUITE(refine_quality)

BOOST_AUTO_TEST_CASE(no_triangle_below_30_degrees_without_small_input_corners) {
  QualityOptions q;
  const std::vector<std::pair<std::string, Pslg>> inputs = {
      {"square with a hole", square_with_hole()},
      {"comb", comb()},
      {"dense polygon (200 sides)", regular_polygon(200, 1.0)},
      {"nested regions", nested_regions()},
  };
  for (const auto& [name, p] : inputs) {
    const Refined r = mesh(p, q);
    check_quality(r, p, 30.0, name);
    BOOST_TEST(r.report.exempt.empty(), name);
    BOOST_TEST(r.report.corners.empty(), name);
  }
}

BOOST_AUTO_TEST_CASE(tiny_huge_and_far_coordinates) {
  QualityOptions q;
  const Pslg base = square_with_hole();
  for (const auto& [scale, dx, dy] : std::vector<std::tuple<double, double, double>>{
           {1e-150, 0, 0}, {1e150, 0, 0}, {1, 1e6, -1e6}, {1e-3, 12345.678, 0.5}, {0x1p-1000, 0x1p-1000, 0}}) {
    const Pslg p = transformed(base, scale, dx, dy);
    check_quality(mesh(p, q), p, 30.0, "scale " + std::to_string(scale) + " offset " + std::to_string(dx));
  }
}

BOOST_AUTO_TEST_CASE(small_input_angles_terminate_and_exempt_only_their_corners) {
  QualityOptions q;
  const std::vector<std::pair<std::string, Pslg>> inputs = {
      {"star (36 degree points)", star()}, {"wedge 10 degrees", wedge(10)}, {"wedge 1 degree", wedge(1)},
      {"segments at 1 degree, a vertex 1e-9 from one", sliver()}};
  for (const auto& [name, p] : inputs) {
    const Refined r = mesh(p, q, name.rfind("segments", 0) == 0);
    check_quality(r, p, 30.0, name);
    BOOST_TEST(!r.report.corners.empty(), name);
  }
}

BOOST_AUTO_TEST_CASE(other_angle_bounds_and_off_centers) {
  const Pslg p = append(square_with_hole(), Pslg{});
  std::size_t plain_count = 0;
  for (const double degrees : {20.0, 25.0, 30.0, 33.0, 34.0}) {
    for (const bool off : {false, true}) {
      QualityOptions q;
      q.min_angle = degrees;
      q.off_centers = off;
      const Refined r = mesh(comb(), q);
      check_quality(r, comb(), degrees, std::to_string(degrees) + (off ? " off-centers" : ""));
      if (degrees == 30.0 && !off) plain_count = r.report.domain.kept;
      if (degrees == 30.0 && off) BOOST_TEST(r.report.domain.kept <= plain_count);
    }
  }
  QualityOptions bad;
  bad.min_angle = 35;
  Triangulation tr = Triangulation::build(p.points, p.segments);
  BOOST_CHECK_THROW(refine(tr, classify_domain(tr, {}), bad), Error);
}

// Every order, with and without off-centers and coarsening: the same rules on the output; the
// report's counts add up (the live free vertices are those inserted less those deleted and
// coarsened away); coarsening never leaves more triangles and removes some somewhere.
BOOST_AUTO_TEST_CASE(orders_off_centers_and_coarsening) {
  const std::vector<std::pair<std::string, Pslg>> inputs = {
      {"square with a hole", square_with_hole()}, {"comb", comb()}, {"nested regions", nested_regions()},
      {"star", star()}, {"round holes", square_with_round_holes()}};
  std::size_t coarsened = 0;
  for (const auto& [name, p] : inputs)
    for (const RefineOrder order : {RefineOrder::automatic, RefineOrder::largest_circumcircle, RefineOrder::worst_shape})
      for (const bool off : {false, true}) {
        std::size_t without = 0;
        for (const bool coarsen : {false, true}) {
          QualityOptions q;
          q.order = order;
          q.off_centers = off;
          q.coarsen = coarsen;
          const Refined r = mesh(p, q);
          const std::string what = name + ", order " + std::to_string(static_cast<int>(order)) +
                                   (off ? ", off-centers" : "") + (coarsen ? ", coarsen" : "");
          check_quality(r, p, 30.0, what);
          std::size_t free = 0;
          for (VertexId v = 0; v < r.tr.vertex_count(); ++v) free += r.tr.is_live(v) && r.tr.kind(v) == VertexKind::free;
          BOOST_TEST(free + r.report.deleted + r.report.coarsened == r.report.inserted, what);
          BOOST_TEST(r.tr.vertex_count() == p.points.size() + r.report.inserted + r.report.split_vertices + r.report.restored,
                     what);
          if (!coarsen) {
            BOOST_TEST(r.report.coarsened == 0u, what);
            without = r.report.domain.kept;
          } else {
            BOOST_TEST(r.report.domain.kept <= without, what);
            coarsened += r.report.coarsened;
          }
        }
      }
  BOOST_TEST(coarsened > 0u);
}

// Above 30 degrees: 34 on round holes terminates well inside a generous budget; whatever is left
// below 34 degrees is reported as angle_unreachable and is at least 30 degrees (exactly), and every
// other kept triangle is at least 34.
BOOST_AUTO_TEST_CASE(above_30_degrees_reports_rather_than_runs_away) {
  const Pslg p = square_with_round_holes();
  for (const bool off : {false, true}) {
    QualityOptions q;
    q.min_angle = 34;
    q.off_centers = off;
    q.max_steiner = 200000;
    const Refined r = mesh(p, q);
    const std::string what = off ? "off-centers" : "circumcenters";
    BOOST_TEST(check_valid(r.tr, what));
    BOOST_TEST(r.report.inserted + r.report.split_vertices < 20000u, what);
    std::set<TriangleId> left;
    for (const UnrefinedTriangle& u : r.report.unrefined) {
      BOOST_TEST((u.reason == UnrefinedTriangle::Reason::angle_unreachable), what);
      const Point2 a = r.tr.point(r.tr.vertex(3 * u.triangle)), b = r.tr.point(r.tr.vertex(3 * u.triangle + 1)),
                   c = r.tr.point(r.tr.vertex(3 * u.triangle + 2));
      BOOST_TEST(q_at_least_30(a, b, c), what << ": unrefined triangle below 30 degrees");
      left.insert(u.triangle);
    }
    BOOST_TEST(left.size() * 100 <= r.report.domain.kept, what << ": " << left.size() << " left");
    std::size_t below = 0;
    for (TriangleId t = 0; t < r.tr.triangle_slots(); ++t) {
      if (!r.report.domain.is_inside(t) || left.count(t) != 0) continue;
      const Point2 a = r.tr.point(r.tr.vertex(3 * t)), b = r.tr.point(r.tr.vertex(3 * t + 1)), c = r.tr.point(r.tr.vertex(3 * t + 2));
      below += smallest_angle(a, b, c) < 34 - 1e-9 ? 1u : 0u;
    }
    BOOST_TEST(below == 0u, what);
  }
}

// Curved boundaries: a disk with a round hole, each circle given as a few segments that stand for
// arcs. Refined, every vertex of the boundary chains lies on its circle (to rounding), the kept
// area approaches the annulus's (the polygons' area is far off), and the quality rules hold.
BOOST_AUTO_TEST_CASE(curved_boundaries_follow_their_curves) {
  Pslg p;
  QualityOptions q;
  q.max_area = 0.002;
  q.curves = {circular_arc({0, 0}, 1.0), circular_arc({0.1, 0}, 0.3)};
  add_curve(p.points, p.segments, q.curved_segments, 0, q.curves[0], 0.0, 2 * std::numbers::pi, 8, true);
  const std::size_t outer = p.segments.size();
  add_curve(p.points, p.segments, q.curved_segments, 1, q.curves[1], 0.0, 2 * std::numbers::pi, 6, true);
  p.holes = {{0.1, 0}};
  Triangulation tr = Triangulation::build(p.points, p.segments);
  DomainOptions d;
  d.holes = p.holes;
  const Domain domain = classify_domain(tr, d);
  const RefineReport rep = refine(tr, domain, q);
  Refined r{std::move(tr), rep};
  p.area = 0;  // checked below, with the curves' tolerance
  check_quality(r, p, 30.0, "disk with a round hole");
  std::size_t on_curve = 0;
  for (SegmentId s = 0; s < p.segments.size(); ++s) {
    const bool is_outer = s < outer;
    const Point2 c = is_outer ? Point2{0, 0} : Point2{0.1, 0};
    const double radius = is_outer ? 1.0 : 0.3;
    for (const VertexId v : r.tr.segment_chain(s)) {
      const Point2 x = r.tr.point(v);
      BOOST_TEST(std::fabs(std::hypot(x.x - c.x, x.y - c.y) - radius) <= 1e-14, "vertex " << describe(x) << " is off its circle");
      ++on_curve;
    }
  }
  BOOST_TEST(on_curve > 100u);  // the circles were split many times
  mpq_class area2 = 0;
  for (const auto& t : kept(r)) area2 += q_area2(t[0], t[1], t[2]);
  const double annulus = std::numbers::pi * (1.0 - 0.09);
  const double polygons = 4 * std::sqrt(2.0) * 1.0 - 1.5 * std::sqrt(3.0) * 0.09;  // the 8-gon less the hexagon
  BOOST_TEST(std::fabs(area2.get_d() / 2 - annulus) < 0.01 * annulus);
  BOOST_TEST(std::fabs(polygons - annulus) > 0.05 * annulus);  // (so the test means something)
  // A bad curve index is refused.
  QualityOptions bad = q;
  bad.curved_segments[0].curve = 7;
  Triangulation t2 = Triangulation::build(p.points, p.segments);
  BOOST_CHECK_THROW(refine(t2, classify_domain(t2, d), bad), Error);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(refine_size_and_budget)

BOOST_AUTO_TEST_CASE(area_bounds_global_and_per_region) {
  QualityOptions q;
  q.max_area = 0.01;
  const Pslg p = square_with_hole();
  const Refined r = mesh(p, q);
  check_quality(r, p, 30.0, "max area 0.01");
  for (const auto& t : kept(r)) BOOST_TEST(q_area2(t[0], t[1], t[2]) <= mpq_class(0.02));
  // Regions: the outer ring below 0.5, the inner square below 0.02.
  QualityOptions qr;
  qr.min_angle = 0;
  const Pslg n = nested_regions();
  const Refined rn = mesh(n, qr);
  BOOST_TEST(check_valid(rn.tr, "nested regions"));
  std::size_t inner = 0;
  for (TriangleId t = 0; t < rn.tr.triangle_slots(); ++t) {
    if (!rn.report.domain.is_inside(t)) continue;
    const Point2 a = rn.tr.point(rn.tr.vertex(3 * t)), b = rn.tr.point(rn.tr.vertex(3 * t + 1)), c = rn.tr.point(rn.tr.vertex(3 * t + 2));
    const double attribute = rn.report.domain.attribute[t];
    BOOST_TEST((attribute == 1.0 || attribute == 2.0));
    BOOST_TEST(q_area2(a, b, c) <= mpq_class(attribute == 2.0 ? 0.04 : 1.0));
    if (attribute == 2.0) ++inner;
  }
  BOOST_TEST(inner >= 200u);  // 4 / 0.02
}

BOOST_AUTO_TEST_CASE(size_function_and_user_test) {
  QualityOptions q;
  // Finer toward the origin: circumradius at most 0.02 + 0.2 |x|.
  q.size = [](const Point2& c) { return 0.02 + 0.2 * std::hypot(c.x, c.y); };
  const Pslg p = regular_polygon(40, 1.0);
  const Refined r = mesh(p, q);
  check_quality(r, p, 30.0, "size function");
  for (const auto& t : kept(r)) {
    const Approx2 cc = circumcenter(Triangle2{t[0], t[1], t[2]});
    const double radius = std::hypot(cc.point.x - t[0].x, cc.point.y - t[0].y);
    BOOST_TEST(radius <= (0.02 + 0.2 * std::hypot(cc.point.x, cc.point.y)) * (1 + 1e-12));
  }
  // A user test: no triangle with an edge longer than 0.1.
  QualityOptions u;
  u.too_big = [](const Point2& a, const Point2& b, const Point2& c) {
    return std::max({std::hypot(a.x - b.x, a.y - b.y), std::hypot(b.x - c.x, b.y - c.y), std::hypot(c.x - a.x, c.y - a.y)}) > 0.1;
  };
  const Refined ru = mesh(p, u);
  check_quality(ru, p, 30.0, "user test");
  for (const auto& t : kept(ru))
    BOOST_TEST(std::max({std::hypot(t[0].x - t[1].x, t[0].y - t[1].y), std::hypot(t[1].x - t[2].x, t[1].y - t[2].y),
                         std::hypot(t[2].x - t[0].x, t[2].y - t[0].y)}) <= 0.1);
}

BOOST_AUTO_TEST_CASE(budget_and_floor_leave_a_valid_cdt_and_say_why) {
  QualityOptions q;
  q.max_area = 1e-4;
  q.max_steiner = 25;
  const Pslg p = square_with_hole();
  const Refined r = mesh(p, q);
  BOOST_TEST(check_valid(r.tr, "budget"));
  BOOST_TEST(r.report.inserted + r.report.split_vertices <= 25u);
  BOOST_TEST(!r.report.unrefined.empty());
  for (const auto& u : r.report.unrefined) BOOST_TEST((u.reason == UnrefinedTriangle::Reason::steiner_budget));
  // Every input vertex and segment is still there (validate() checks the chains).
  for (std::size_t i = 0; i < p.points.size(); ++i) BOOST_TEST((r.tr.point(r.tr.input_vertex(i)) == p.points[i]));
  // -S0: nothing added at all.
  QualityOptions none;
  none.max_steiner = 0;
  const Refined r0 = mesh(p, none);
  BOOST_TEST(r0.report.inserted + r0.report.split_vertices == 0u);
  BOOST_TEST(r0.tr.vertex_count() == p.points.size());
  // A floor above what the bound needs: refinement stops there and reports the floor.
  QualityOptions f;
  f.min_edge = 0.3;
  const Refined rf = mesh(sliver(), f, true);
  BOOST_TEST(check_valid(rf.tr, "floor"));
  BOOST_TEST(!rf.report.unrefined.empty());
  for (const auto& u : rf.report.unrefined) BOOST_TEST((u.reason == UnrefinedTriangle::Reason::edge_floor));
  // No Steiner points on segments (-Y): nothing split.
  QualityOptions y;
  y.split_segments = false;
  const Refined ry = mesh(comb(), y);
  BOOST_TEST(check_valid(ry.tr, "no segment splits"));
  BOOST_TEST(ry.report.split_vertices == 0u);
}

BOOST_AUTO_TEST_CASE(deterministic_and_cancelable) {
  QualityOptions q;
  q.max_area = 0.001;
  const Refined a = mesh(comb(), q), b = mesh(comb(), q);
  BOOST_TEST(a.tr.triangles() == b.tr.triangles());
  BOOST_TEST(a.report.domain.inside == b.report.domain.inside);
  QualityOptions c = q;
  c.max_area = 1e-5;
  int calls = 0;
  c.progress = [&calls](double) { return ++calls < 2; };
  Triangulation tr = Triangulation::build(comb().points, comb().segments);
  const Domain d = classify_domain(tr, {});
  BOOST_CHECK_THROW(refine(tr, d, c), Cancelled);
  BOOST_TEST(check_valid(tr, "cancelled"));
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace
}  // namespace gq::test
