// Build with segments (and insert_segment): crossings counted against an exact rational count,
// crossing vertices equal to the rounded exact crossing, every segment a chain of constrained edges
// carrying its id and staying within a few ulps of the segment, vertices on segments, collinear
// overlaps, duplicate and zero-length segments, bad input, nearly concurrent segments and grids of
// crossing segments.
#include "mesher_oracle.hpp"

#include <numbers>

namespace gq::test {
namespace {

struct Case {
  std::vector<Point2> points;
  SegmentList segments;
};

// The exact crossings of the segments (pairs crossing properly), as rational points.
struct ExactCrossing {
  std::size_t s, t;
  std::pair<mpq_class, mpq_class> x;
};

std::vector<ExactCrossing> exact_crossings(const Case& c) {
  std::vector<ExactCrossing> out;
  for (std::size_t i = 0; i < c.segments.size(); ++i)
    for (std::size_t j = i + 1; j < c.segments.size(); ++j) {
      const Point2 &a = c.points[c.segments[i][0]], &b = c.points[c.segments[i][1]];
      const Point2 &u = c.points[c.segments[j][0]], &w = c.points[c.segments[j][1]];
      if (q_proper_crossing(a, b, u, w)) out.push_back({i, j, q_line_crossing(a, b, u, w)});
    }
  return out;
}

int q_orient_point(const Point2& a, const Point2& b, const std::pair<mpq_class, mpq_class>& p) {
  return sgn((q(b.x) - q(a.x)) * (p.second - q(a.y)) - (q(b.y) - q(a.y)) * (p.first - q(a.x)));
}

// General position for counting: no input point on another segment, no three segments through one
// crossing, no two segments sharing an endpoint (so every crossing is a proper one of two segments),
// all crossing points distinct after rounding.
bool general_position(const Case& c, const std::vector<ExactCrossing>& xs) {
  for (const auto& s : c.segments)
    for (std::size_t k = 0; k < c.points.size(); ++k)
      if (k != s[0] && k != s[1] && q_strictly_between(c.points[s[0]], c.points[k], c.points[s[1]])) return false;
  for (std::size_t i = 0; i < c.segments.size(); ++i)
    for (std::size_t j = i + 1; j < c.segments.size(); ++j)
      for (const std::uint32_t e : c.segments[i])
        if (e == c.segments[j][0] || e == c.segments[j][1]) return false;
  std::set<std::pair<double, double>> rounded;
  for (const auto& x : xs) {
    for (std::size_t k = 0; k < c.segments.size(); ++k) {
      if (k == x.s || k == x.t) continue;
      if (q_orient_point(c.points[c.segments[k][0]], c.points[c.segments[k][1]], x.x) == 0) return false;
    }
    if (!rounded.insert({nearest_double(x.x.first), nearest_double(x.x.second)}).second) return false;
  }
  return true;
}

Case random_case(Rng& rng, std::size_t n, std::size_t m, double max_length = 10.0) {
  Case c;
  for (std::size_t i = 0; i < n; ++i) c.points.push_back({rng.symmetric(), rng.symmetric()});
  std::set<std::pair<std::uint32_t, std::uint32_t>> used;
  std::vector<int> degree(n, 0);
  std::size_t tries = 0;
  while (c.segments.size() < m && ++tries < 100 * m) {
    const auto a = static_cast<std::uint32_t>(rng.integer(0, static_cast<std::int64_t>(n - 1)));
    const auto b = static_cast<std::uint32_t>(rng.integer(0, static_cast<std::int64_t>(n - 1)));
    if (a == b || degree[a] > 0 || degree[b] > 0) continue;  // disjoint endpoints
    if (length(c.points[a] - c.points[b]) > max_length) continue;
    if (!used.insert({std::min(a, b), std::max(a, b)}).second) continue;
    ++degree[a];
    ++degree[b];
    c.segments.push_back({a, b});
  }
  return c;
}

std::size_t count_kind(const Triangulation& t, VertexKind k) {
  std::size_t n = 0;
  for (VertexId v = 0; v < t.vertex_count(); ++v) n += t.is_live(v) && t.kind(v) == k;
  return n;
}

std::vector<SegmentId> segs_of_edge(const Triangulation& t, VertexId a, VertexId b) {
  const CornerId c = t.find_edge(a, b);
  if (c == no_index) return {};
  return t.segments_of(c);
}

// BuildReport::vertices_on_segments counts the input vertices found in a segment's interior: at
// least once per such vertex, at most once per (vertex, segment) incidence.
void check_vertices_on_segments_count(const Case& c, const BuildReport& rep, const std::string& what) {
  std::size_t incidences = 0;
  std::set<std::size_t> vertices;
  for (const auto& s : c.segments)
    for (std::size_t k = 0; k < c.points.size(); ++k)
      if (q_strictly_between(c.points[s[0]], c.points[k], c.points[s[1]])) {
        ++incidences;
        vertices.insert(k);
      }
  BOOST_CHECK_MESSAGE(rep.vertices_on_segments >= vertices.size() && rep.vertices_on_segments <= incidences,
                      what << ": vertices_on_segments " << rep.vertices_on_segments << ", but " << vertices.size()
                           << " input vertices lie inside segments (" << incidences << " incidences)");
}

}  // namespace

BOOST_AUTO_TEST_SUITE(segment_constraints)

BOOST_AUTO_TEST_CASE(random_segment_crossings_match_an_exact_count) {
  Rng rng(301);
  int cases = 0;
  std::size_t all_crossings = 0, all_missing = 0;
  double all_worst_ulps = 0.0;
  std::string first_example;
  for (int attempt = 0; attempt < 40 && cases < 12; ++attempt) {
    const Case c = random_case(rng, 60, static_cast<std::size_t>(rng.small(2, 28)));
    const auto xs = exact_crossings(c);
    if (!general_position(c, xs)) continue;
    ++cases;
    const std::string what = "random segments case " + std::to_string(cases);
    BuildReport rep;
    const Triangulation t = Triangulation::build(c.points, c.segments, &rep);
    check_cdt_exact(t, c.points, c.segments, what);
    BOOST_CHECK_MESSAGE(rep.crossings == xs.size(),
                        what << ": BuildReport::crossings " << rep.crossings << ", exact count " << xs.size());
    BOOST_CHECK_EQUAL(count_kind(t, VertexKind::crossing), xs.size());
    BOOST_CHECK_EQUAL(t.live_vertex_count(), c.points.size() + xs.size());
    // Every exact crossing is a vertex at its rounded position (the double nearest to the exact
    // crossing of the two input segments), on both segments' chains.
    const auto vmap = vertex_map(t, what);
    double worst = 0.0, worst_miss_ulps = 0.0;
    std::size_t missing = 0;
    std::string example;
    for (const auto& x : xs) {
      const Point2 r{nearest_double(x.x.first), nearest_double(x.x.second)};
      const mpq_class ex = q(r.x) - x.x.first, ey = q(r.y) - x.x.second;
      worst = std::max(worst, std::sqrt(mpq_class(ex * ex + ey * ey).get_d()));
      const auto it = vmap.find({r.x, r.y});
      if (it == vmap.end()) {
        // How far is the nearest crossing vertex on both chains from the exact crossing?
        const auto c0 = t.segment_chain(static_cast<SegmentId>(x.s)), c1 = t.segment_chain(static_cast<SegmentId>(x.t));
        double best = std::numeric_limits<double>::infinity();
        for (const VertexId v : c0)
          if (std::find(c1.begin(), c1.end(), v) != c1.end()) {
            const mpq_class dx = q(t.point(v).x) - x.x.first, dy = q(t.point(v).y) - x.x.second;
            best = std::min(best, std::sqrt(mpq_class(dx * dx + dy * dy).get_d()) / ulp(std::max(std::fabs(r.x), std::fabs(r.y))));
          }
        if (++missing == 1)
          example = "segments " + std::to_string(x.s) + ", " + std::to_string(x.t) + ": rounded exact crossing " + describe(r);
        worst_miss_ulps = std::max(worst_miss_ulps, best);
        continue;
      }
      BOOST_CHECK(t.kind(it->second) == VertexKind::crossing);
      // The vertex is the exact crossing itself (mpq, independent of the library's arithmetic).
      {
        const ExactPoint2 e = t.exact_point(it->second);
        BOOST_CHECK_MESSAGE(q(e.x()) == x.x.first && q(e.y()) == x.x.second,
                            what << ": crossing vertex of " << x.s << " and " << x.t << " is not the exact crossing");
      }
      for (const std::size_t k : {x.s, x.t}) {
        const auto chain = t.segment_chain(static_cast<SegmentId>(k));
        BOOST_CHECK_MESSAGE(std::find(chain.begin(), chain.end(), it->second) != chain.end(),
                            what << ": crossing of " << x.s << " and " << x.t << " not on the chain of " << k);
      }
    }
    all_crossings += xs.size();
    all_missing += missing;
    all_worst_ulps = std::max(all_worst_ulps, worst_miss_ulps);
    if (first_example.empty() && !example.empty()) first_example = what + ", " + example;
    // The report's largest rounding (to the exact crossing of the pieces it was computed from) is
    // within half an ulp per coordinate of points in [-1, 1]^2, and not zero when something was
    // rounded.
    {
      Triangulation r = t;
      const RoundingReport rr = r.round_to_doubles();
      BOOST_CHECK_LE(rr.max_displacement, 0x1p-53);
      if (worst > 0) BOOST_CHECK_GT(rr.max_displacement, 0.0);
      BOOST_CHECK_EQUAL(rr.displaced + rr.merged, 0u);
    }
    // Each segment's chain has its crossings as its interior vertices.
    for (std::size_t s = 0; s < c.segments.size(); ++s) {
      std::size_t k = 0;
      for (const auto& x : xs) k += x.s == s || x.t == s;
      BOOST_CHECK_EQUAL(t.segment_chain(static_cast<SegmentId>(s)).size(), k + 2);
    }
  }
  // VertexKind::crossing is "the rounded crossing point of two input segments".
  BOOST_CHECK_MESSAGE(all_missing == 0, all_missing << " of " << all_crossings
                                                    << " crossing vertices are not the double nearest to the exact "
                                                       "crossing of their two input segments; the vertex the two chains "
                                                       "share is up to "
                                                    << all_worst_ulps << " ulps from the exact crossing (first: "
                                                    << first_example << ")");
  BOOST_TEST_MESSAGE(cases << " random cases in general position");
  BOOST_CHECK_GE(cases, 6);
}

BOOST_AUTO_TEST_CASE(crossing_vertices_are_the_rounded_exact_crossings) {
  // One long segment crossed by two short ones (found by a random search): the second crossing
  // vertex must be the double nearest to the exact crossing of the input segments 0 and 2, not
  // the rounded crossing of segment 2 with the piece of segment 0 that starts at the first
  // (rounded) crossing vertex.
  const std::vector<Point2> pts{{-0x1p+0, 0x1.37d2002e5a445p-4},           {0x1p+0, -0x1.878cda29ac35p-4},
                                {-0x1.3f1a6280dbaep-2, -0x1p-1},          {-0x1.62cc68037154cp-2, 0x1p-1},
                                {-0x1.f1cacca4560ddp-2, -0x1p-1},         {-0x1.f8ff20325ef5bp-2, 0x1p-1}};
  const SegmentList segs{{0, 1}, {2, 3}, {4, 5}};
  BuildReport rep;
  const Triangulation t = Triangulation::build(pts, segs, &rep);
  check_cdt_exact(t, pts, segs, "two crossings on one segment");
  BOOST_CHECK_EQUAL(rep.crossings, 2u);
  const auto vmap = vertex_map(t, "two crossings on one segment");
  for (const std::size_t k : {1u, 2u}) {
    const auto x = q_line_crossing(pts[0], pts[1], pts[2 * k], pts[2 * k + 1]);
    const Point2 r{nearest_double(x.first), nearest_double(x.second)};
    const auto it = vmap.find({r.x, r.y});
    BOOST_CHECK_MESSAGE(it != vmap.end() && t.kind(it->second) == VertexKind::crossing,
                        "no crossing vertex at " << std::hexfloat << r.x << ", " << r.y << std::defaultfloat
                                                 << ", the double nearest to the crossing of segments 0 and " << k);
  }
}

BOOST_AUTO_TEST_CASE(many_random_segments_give_a_valid_cdt) {
  Rng rng(302);
  for (const double max_length : {0.1, 0.5, 3.0}) {
    Case c = random_case(rng, sized(2000, 300), sized(400, 60), max_length);
    // Plus segments sharing endpoints (a path through some of the points).
    for (std::uint32_t i = 0; i + 1 < 30; ++i) c.segments.push_back({i, i + 1});
    BuildReport rep;
    const Triangulation t = Triangulation::build(c.points, c.segments, &rep);
    BOOST_TEST_MESSAGE("max length " << max_length << ": " << c.segments.size() << " segments, " << rep.crossings
                                     << " crossings, " << t.live_vertex_count() << " vertices");
    check_cdt_exact(t, c.points, c.segments, "many random segments, length <= " + std::to_string(max_length));
  }
}

BOOST_AUTO_TEST_CASE(vertices_exactly_on_a_segment_split_it) {
  Case c;
  for (int k = 0; k <= 10; ++k) c.points.push_back({static_cast<double>(k), 0.0});           // 0..10
  for (int k = 1; k <= 8; ++k) c.points.push_back({static_cast<double>(k), static_cast<double>(k)});  // 11..18
  c.points.push_back({0.25, -0.75});  // 19: on (0,0)-(1,-3)
  c.points.push_back({1.0, -3.0});    // 20
  c.points.push_back({5.0, -3.0});    // 21
  c.points.push_back({-2.0, 5.0});    // 22
  // Shuffle the points so the interior vertices are not inserted in order.
  Rng rng(303);
  std::vector<std::uint32_t> perm(c.points.size());
  for (std::uint32_t i = 0; i < perm.size(); ++i) perm[i] = i;
  for (std::size_t i = perm.size() - 1; i > 0; --i)
    std::swap(perm[i], perm[static_cast<std::size_t>(rng.integer(0, static_cast<std::int64_t>(i)))]);
  Case s;
  s.points.resize(c.points.size());
  for (std::size_t i = 0; i < perm.size(); ++i) s.points[perm[i]] = c.points[i];
  s.segments = {{perm[0], perm[10]}, {perm[0], perm[18]}, {perm[0], perm[20]}};
  BuildReport rep;
  const Triangulation t = Triangulation::build(s.points, s.segments, &rep);
  check_cdt_exact(t, s.points, s.segments, "vertices on segments");
  BOOST_CHECK_EQUAL(rep.vertices_on_segments, 9u + 7u + 1u);
  BOOST_CHECK_EQUAL(rep.crossings, 0u);
  std::vector<VertexId> expect;
  for (int k = 0; k <= 10; ++k) expect.push_back(t.input_vertex(perm[static_cast<std::size_t>(k)]));
  const auto chain = t.segment_chain(0);
  BOOST_CHECK_EQUAL_COLLECTIONS(chain.begin(), chain.end(), expect.begin(), expect.end());
  BOOST_CHECK_EQUAL(t.segment_chain(1).size(), 9u);
  BOOST_CHECK_EQUAL(t.segment_chain(2).size(), 3u);
}

BOOST_AUTO_TEST_CASE(collinear_overlapping_segments_share_edges) {
  // (0,0)-(4,0) and (2,0)-(6,0) on the integer points 0..6 of the x axis.
  Case c;
  for (int k = 0; k <= 6; ++k) c.points.push_back({static_cast<double>(k), 0.0});
  c.points.push_back({3.0, 2.0});
  c.points.push_back({3.0, -2.5});
  c.segments = {{0, 4}, {2, 6}};
  BuildReport rep;
  const Triangulation t = Triangulation::build(c.points, c.segments, &rep);
  check_cdt_exact(t, c.points, c.segments, "overlap (0,0)-(4,0) / (2,0)-(6,0)");
  auto v = [&](std::size_t i) { return t.input_vertex(i); };
  using Ids = std::vector<SegmentId>;
  const Ids only0{0}, only1{1}, both{0, 1};
  for (std::size_t k = 0; k < 6; ++k) {
    const Ids expect = k < 2 ? only0 : k < 4 ? both : only1;
    for (const auto& got : {segs_of_edge(t, v(k), v(k + 1)), segs_of_edge(t, v(k + 1), v(k))})
      BOOST_CHECK_MESSAGE(got == expect, "edge " << k << "-" << k + 1 << " carries " << got.size() << " segments");
  }
  BOOST_TEST_MESSAGE("overlap report: overlapping_segments " << rep.overlapping_segments << ", vertices_on_segments "
                                                             << rep.vertices_on_segments);
  BOOST_CHECK_GE(rep.overlapping_segments, 1u);
  check_vertices_on_segments_count(c, rep, "overlap (0,0)-(4,0) / (2,0)-(6,0)");

  // The smallest case: (0,0)-(4,0) and (2,0)-(6,0) with only the endpoints as vertices. (2,0) is
  // inside the first segment, (4,0) inside the second: both split a segment.
  {
    Case e;
    e.points = {{0, 0}, {2, 0}, {4, 0}, {6, 0}, {3, 1}};
    e.segments = {{0, 2}, {1, 3}};
    BuildReport r;
    const Triangulation x = Triangulation::build(e.points, e.segments, &r);
    check_cdt_exact(x, e.points, e.segments, "minimal overlap");
    BOOST_CHECK((x.segment_chain(1) == std::vector<VertexId>{x.input_vertex(1), x.input_vertex(2), x.input_vertex(3)}));
    check_vertices_on_segments_count(e, r, "minimal overlap (0,0)-(4,0) / (2,0)-(6,0)");
  }
  // Only the endpoints: (0,0), (2,0), (4,0), (6,0); one segment inside another; opposite directions.
  Case d;
  for (int k = 0; k <= 3; ++k) d.points.push_back({2.0 * k, 0.0});
  d.points.push_back({3.0, 1.0});
  d.segments = {{0, 2}, {3, 1}, {0, 3}, {2, 1}};
  BuildReport r2;
  const Triangulation u = Triangulation::build(d.points, d.segments, &r2);
  check_cdt_exact(u, d.points, d.segments, "overlap with endpoints only");
  auto w = [&](std::size_t i) { return u.input_vertex(i); };
  BOOST_CHECK((segs_of_edge(u, w(0), w(1)) == Ids{0, 2}));
  BOOST_CHECK((segs_of_edge(u, w(1), w(2)) == Ids{0, 1, 2, 3}));
  BOOST_CHECK((segs_of_edge(u, w(2), w(3)) == Ids{1, 2}));
  const auto chain1 = u.segment_chain(1);
  BOOST_CHECK((chain1 == std::vector<VertexId>{w(3), w(2), w(1)}));
  BOOST_TEST_MESSAGE("endpoints-only overlap report: overlapping_segments " << r2.overlapping_segments
                                                                            << ", vertices_on_segments " << r2.vertices_on_segments
                                                                            << ", duplicate_segments " << r2.duplicate_segments);
  check_vertices_on_segments_count(d, r2, "overlap with endpoints only");
}

BOOST_AUTO_TEST_CASE(duplicate_and_zero_length_segments_are_reported) {
  Case c;
  c.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {1, 0}, {0.25, 0.6}};
  c.segments = {{0, 2}, {2, 0}, {0, 2}, {4, 4}, {1, 5}, {1, 3}, {6, 6}};
  BuildReport rep;
  const Triangulation t = Triangulation::build(c.points, c.segments, &rep);
  check_valid(t, "duplicates and zero-length");
  BOOST_CHECK_EQUAL(rep.duplicate_vertices, 1u);
  BOOST_CHECK_EQUAL(rep.duplicate_segments, 2u);
  BOOST_CHECK_EQUAL(rep.zero_length_segments, 3u);
  std::string all;
  for (const auto& w : rep.warnings) all += w + "\n";
  BOOST_TEST_MESSAGE("warnings:\n" << all);
  for (const char* text : {"vertex 5", "segment 1", "segment 2", "segment 3", "segment 4", "segment 6"})
    BOOST_CHECK_MESSAGE(all.find(text) != std::string::npos, "no warning names " << text);
  BOOST_CHECK(all.find("zero length") != std::string::npos);
  BOOST_CHECK(t.segment_chain(3).empty());
  BOOST_CHECK(t.segment_chain(4).empty());
  BOOST_CHECK(t.segment_chain(6).empty());
  BOOST_CHECK((t.segment_ids() == std::vector<SegmentId>{0, 1, 2, 5}));
  const VertexId a = t.input_vertex(0), m = t.input_vertex(4), b = t.input_vertex(2);
  BOOST_CHECK((t.segment_chain(0) == std::vector<VertexId>{a, m, b}));
  BOOST_CHECK((t.segment_chain(1) == std::vector<VertexId>{b, m, a}));
  BOOST_CHECK((t.segment_chain(2) == std::vector<VertexId>{a, m, b}));
  BOOST_CHECK((segs_of_edge(t, a, m) == std::vector<SegmentId>{0, 1, 2}));
  BOOST_CHECK((segs_of_edge(t, b, m) == std::vector<SegmentId>{0, 1, 2}));
  BOOST_CHECK((t.segment_endpoints(1) == std::array<VertexId, 2>{b, a}));
  // Segment 5 crosses the diagonal at (0.5, 0.5), the vertex there: no crossing vertex.
  BOOST_CHECK_EQUAL(rep.crossings, 0u);
  BOOST_CHECK((t.segment_chain(5) == std::vector<VertexId>{t.input_vertex(1), m, t.input_vertex(3)}));
}

BOOST_AUTO_TEST_CASE(bad_input_throws_input_error_naming_the_item) {
  const std::vector<Point2> pts{{0, 0}, {1, 0}, {0, 1}, {1, 1}, {0.5, 0.2}, {0.3, 0.3}};
  const SegmentList bad{{0, 1}, {1, 2}, {2, 6}};
  try {
    (void)Triangulation::build(pts, bad);
    BOOST_ERROR("a segment index out of range was accepted");
  } catch (const gq::InputError& e) {
    BOOST_TEST_MESSAGE("out of range: " << e.what());
    BOOST_CHECK_MESSAGE(std::string(e.what()).find("segment 2") != std::string::npos, e.what());
    BOOST_CHECK_EQUAL(e.item(), "segment 2");
  }
  const SegmentList huge{{0, 0xffffffffu}};
  BOOST_CHECK_THROW((void)Triangulation::build(pts, huge), gq::InputError);
  for (const double badv : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    std::vector<Point2> p = pts;
    p[5].y = badv;
    try {
      (void)Triangulation::build(p, SegmentList{{0, 1}});
      BOOST_ERROR("a non-finite coordinate was accepted");
    } catch (const gq::InputError& e) {
      BOOST_TEST_MESSAGE("non-finite: " << e.what());
      BOOST_CHECK_MESSAGE(std::string(e.what()).find("vertex 5") != std::string::npos, e.what());
      BOOST_CHECK_EQUAL(e.item(), "vertex 5");
    }
  }
}

BOOST_AUTO_TEST_CASE(nearly_concurrent_segments) {
  Rng rng(304);
  const Point2 center{0.3, 0.7};
  for (const double perturb : {1e-2, 1e-6, 1e-10, 1e-14, 0.0}) {
    Case c;
    for (int k = 0; k < 64; ++k) {
      const double a = std::numbers::pi * k / 64.0 + perturb * rng.symmetric();
      const double b = a + std::numbers::pi + perturb * rng.symmetric();
      c.points.push_back({center.x + std::cos(a), center.y + std::sin(a)});
      c.points.push_back({center.x + std::cos(b), center.y + std::sin(b)});
      c.segments.push_back({static_cast<std::uint32_t>(2 * k), static_cast<std::uint32_t>(2 * k + 1)});
    }
    const std::size_t exact = exact_crossings(c).size();
    std::ostringstream name;
    name << "64 nearly concurrent segments, perturbation " << perturb;
    const std::string what = name.str();
    BuildReport rep;
    Triangulation t;
    try {
      t = Triangulation::build(c.points, c.segments, &rep);
    } catch (const gq::Error& e) {
      BOOST_ERROR(what << ": build threw: " << e.what());
      continue;
    }
    BOOST_TEST_MESSAGE(what << ": " << exact << " exact proper crossings, report " << rep.crossings << ", "
                            << count_kind(t, VertexKind::crossing) << " crossing vertices");
    check_cdt_exact(t, c.points, c.segments, what);
    // Rounded for output: what the repair did, and how far it moved anything (a few ulps of 1).
    {
      Triangulation r = t;
      const RoundingReport rr = r.round_to_doubles();
      BOOST_TEST_MESSAGE(what << ": rounded " << rr.rounded << ", displaced " << rr.displaced << ", merged " << rr.merged
                              << ", rebuilds " << rr.rebuilds << ", max displacement " << rr.max_displacement);
      BOOST_CHECK_LE(rr.max_displacement, 8 * 0x1p-52);
      BOOST_CHECK_EQUAL(r.live_vertex_count() + rr.merged, t.live_vertex_count());
      if (perturb >= 1e-10) BOOST_CHECK_EQUAL(rr.displaced + rr.merged + rr.rebuilds, 0u);
    }
    // "crossings: crossing points inserted": every one a new crossing vertex.
    BOOST_CHECK_MESSAGE(rep.crossings == count_kind(t, VertexKind::crossing),
                        what << ": BuildReport::crossings " << rep.crossings << " but " << count_kind(t, VertexKind::crossing)
                             << " crossing vertices");
  }
  // Exactly concurrent: dyadic endpoints symmetric about (0.5, 0.5), all through that point.
  Case c;
  for (int k = 0; k < 32; ++k) {
    const double dx = rng.small(-1 << 20, 1 << 20) * 0x1p-21, dy = rng.small(-1 << 20, 1 << 20) * 0x1p-21;
    c.points.push_back({0.5 + dx, 0.5 + dy});
    c.points.push_back({0.5 - dx, 0.5 - dy});
    c.segments.push_back({static_cast<std::uint32_t>(2 * k), static_cast<std::uint32_t>(2 * k + 1)});
  }
  BuildReport rep;
  const Triangulation t = Triangulation::build(c.points, c.segments, &rep);
  check_cdt_exact(t, c.points, c.segments, "32 exactly concurrent segments", 0.0);
  BOOST_CHECK_EQUAL(count_kind(t, VertexKind::crossing), 1u);
  const auto vmap = vertex_map(t, "concurrent");
  const auto it = vmap.find({0.5, 0.5});
  BOOST_REQUIRE(it != vmap.end());
  for (SegmentId s = 0; s < 32; ++s) BOOST_CHECK((t.segment_chain(s).size() == 3 && t.segment_chain(s)[1] == it->second));
  BOOST_TEST_MESSAGE("exactly concurrent: report crossings " << rep.crossings);
}

BOOST_AUTO_TEST_CASE(three_nearly_concurrent_segments_converge) {
  // Three segments whose pairwise crossings lie within about 1e-14 of (0.3, 0.7) (taken from the
  // 64-segment case above, perturbation 1e-14, reduced). Whatever the order, the build must end
  // with a valid CDT whose chains stay near their segments.
  const std::vector<Point2> pts{{-0x1.7c79f35e6a625p-2, 0x1.70e22c4688b05p+0}, {0x1.f1702ce268616p-1, -0x1.4f78bc044969p-5},
                                {-0x1.a0e0999cb4471p-2, 0x1.683826672d116p+0}, {0x1.01d1c000c6aa1p+0, -0x1.d1c000c6ac5p-8},
                                {-0x1.3f6d23598f3ap-1, 0x1.152abdcdedd9bp+0}, {0x1.39502b4661367p+0, 0x1.44eea261e2314p-2}};
  const SegmentList segs{{0, 1}, {2, 3}, {4, 5}};
  Case c{pts, segs};
  BOOST_CHECK_EQUAL(exact_crossings(c).size(), 3u);
  BuildReport rep;
  try {
    const Triangulation t = Triangulation::build(pts, segs, &rep);
    check_cdt_exact(t, pts, segs, "three nearly concurrent segments");
  } catch (const gq::Error& e) {
    BOOST_ERROR("three nearly concurrent segments: build threw after counting " << rep.crossings << " crossings: " << e.what());
  }
}

BOOST_AUTO_TEST_CASE(integer_grid_of_crossing_segments) {
  for (const int n : {2, 5, 12, 30}) {
    Case c;
    auto add = [&](double x, double y) {
      c.points.push_back({x, y});
      return static_cast<std::uint32_t>(c.points.size() - 1);
    };
    const double N = n;
    add(0, 0), add(N, 0), add(N, N), add(0, N);
    for (int k = 1; k < n; ++k) {
      const double K = k;
      c.segments.push_back({add(0, K), add(N, K)});
      c.segments.push_back({add(K, 0), add(K, N)});
    }
    BuildReport rep;
    const Triangulation t = Triangulation::build(c.points, c.segments, &rep);
    const std::string what = "grid of crossing segments n=" + std::to_string(n);
    check_cdt_exact(t, c.points, c.segments, what, 0.0);
    const auto crossings = static_cast<std::size_t>((n - 1) * (n - 1));
    BOOST_CHECK_EQUAL(rep.crossings, crossings);
    BOOST_CHECK_EQUAL(count_kind(t, VertexKind::crossing), crossings);
    BOOST_CHECK(!t.has_exact_vertices());
    for (VertexId v = 0; v < t.vertex_count(); ++v)
      if (t.kind(v) == VertexKind::crossing)
        BOOST_CHECK(t.point(v).x == std::floor(t.point(v).x) && t.point(v).y == std::floor(t.point(v).y));
    for (SegmentId s = 0; s < c.segments.size(); ++s) BOOST_CHECK_EQUAL(t.segment_chain(s).size(), static_cast<std::size_t>(n + 1));
    // Every grid cell is split into two triangles: 2 n^2 triangles.
    BOOST_CHECK_EQUAL(t.real_triangle_count(), static_cast<std::size_t>(2 * n * n));
    // Diagonals through the grid: they cross at grid points (already vertices) and cell centres.
    Case d = c;
    d.segments.push_back({0, 2});
    d.segments.push_back({1, 3});
    BuildReport r2;
    const Triangulation u = Triangulation::build(d.points, d.segments, &r2);
    check_cdt_exact(u, d.points, d.segments, what + " with diagonals", 0.0);
  }
}

BOOST_AUTO_TEST_CASE(points_inserted_into_a_cdt_keep_it_valid) {
  Rng rng(305);
  Case c = random_case(rng, 200, 40, 0.6);
  // Axis-parallel segments with dyadic coordinates, whose midpoints are exactly on them.
  for (int k = 0; k < 6; ++k) {
    const double y = -0.875 + 0.25 * k;
    c.points.push_back({-0.75, y});
    c.points.push_back({0.75, y});
    c.segments.push_back({static_cast<std::uint32_t>(c.points.size() - 2), static_cast<std::uint32_t>(c.points.size() - 1)});
  }
  Triangulation t = Triangulation::build(c.points, c.segments);
  check_cdt_exact(t, c.points, c.segments, "before insertions");
  for (int i = 0; i < 300; ++i) {
    Point2 p{rng.symmetric(), rng.symmetric()};
    if (i % 3 == 0) p = {rng.small(-24, 24) / 32.0, -0.875 + 0.25 * rng.small(0, 5)};  // on an axis segment
    const VertexId v = t.insert(p, VertexKind::free);
    BOOST_CHECK(t.point(v) == p);
    if (i % 25 == 0 && !check_valid(t, "insertion " + std::to_string(i))) break;
  }
  check_cdt_exact(t, c.points, c.segments, "after 300 insertions");
}

BOOST_AUTO_TEST_CASE(points_inserted_outside_a_constrained_hull) {
  // The square's sides are segments; points go in outside it (the cavity starts in a ghost behind
  // a constrained hull edge), on the lines of its sides, and on the sides themselves.
  Case c;
  c.points = {{0, 0}, {4, 0}, {4, 4}, {0, 4}, {1, 1}, {3, 2}, {2, 3}};
  c.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}};
  Triangulation t = Triangulation::build(c.points, c.segments);
  const std::vector<Point2> outside{{2, -1},  {5, 2},   {2, 5},  {-1, 2}, {6, 0},   {-2, 0}, {0, -3}, {4, 7},
                                    {8, 8},   {-3, -3}, {1, 0},  {4, 3},  {2.5, 4}, {0, 0.5}, {7, -1}, {-5, 9},
                                    {4, -2},  {9, 4},   {4, 10}, {0, 12}, {10, 0},  {-7, 4}, {0.5, -0.25}};
  for (std::size_t i = 0; i < outside.size(); ++i) {
    t.insert(outside[i], VertexKind::free);
    if (!check_valid(t, "outside insertion " + std::to_string(i) + " at " + describe(outside[i]))) break;
  }
  check_cdt_exact(t, c.points, c.segments, "after insertions outside a constrained hull", 0.0);
  // The sides' chains now pass through the points inserted on them.
  BOOST_CHECK_EQUAL(t.segment_chain(0).size(), 3u);  // (1, 0)
  BOOST_CHECK_EQUAL(t.segment_chain(1).size(), 3u);  // (4, 3)
  BOOST_CHECK_EQUAL(t.segment_chain(2).size(), 3u);  // (2.5, 4)
  BOOST_CHECK_EQUAL(t.segment_chain(3).size(), 3u);  // (0, 0.5)
}

BOOST_AUTO_TEST_CASE(insert_segment_api) {
  Triangulation t;
  std::vector<VertexId> v;
  for (const Point2& p : {Point2{0, 0}, Point2{4, 0}, Point2{4, 4}, Point2{0, 4}, Point2{2, 1}, Point2{2, 3}})
    v.push_back(t.insert(p));
  BOOST_CHECK(!t.insert_segment(v[0], v[0], 0));
  BOOST_CHECK(t.segment_chain(0).empty());
  BOOST_CHECK(t.insert_segment(v[0], v[2], 0));
  BOOST_CHECK(t.insert_segment(v[4], v[5], 7));
  BOOST_CHECK_THROW(t.insert_segment(v[1], v[3], 0), gq::Error);  // id 0 has other endpoints
  BOOST_CHECK_THROW(t.insert_segment(v[1], 999, 1), gq::Error);   // not a vertex
  BOOST_CHECK(t.insert_segment(v[0], v[2], 0));                   // same again: nothing changes
  BOOST_CHECK((t.segment_ids() == std::vector<SegmentId>{0, 7}));
  BOOST_CHECK((t.segment_endpoints(7) == std::array<VertexId, 2>{v[4], v[5]}));
  check_valid(t, "insert_segment");
  const auto chain = t.segment_chain(0);
  BOOST_CHECK_EQUAL(chain.size(), 3u);  // through the crossing at (2, 2)
  if (chain.size() == 3) {
    BOOST_CHECK(t.point(chain[1]) == (Point2{2, 2}));
    BOOST_CHECK(t.kind(chain[1]) == VertexKind::crossing);
  }
  BOOST_CHECK_EQUAL(t.segment_chain(7).size(), 3u);
  // Segments along the hull, and between cocircular points of a grid.
  Triangulation g;
  std::vector<Point2> pts;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) pts.push_back({static_cast<double>(i), static_cast<double>(j)});
  SegmentList segs{{0, 5}, {5, 35}, {35, 30}, {30, 0}, {7, 14}, {8, 13}, {1, 34}, {6, 29}};
  const Triangulation h = Triangulation::build(pts, segs);
  check_cdt_exact(h, pts, segs, "grid with hull and diagonal segments", 0.0);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::test
