// Split: a constrained edge split at 1/2, 1/3, 2/3 gets a VertexKind::split vertex at the double
// nearest to the exact point, in order in its segments' chains; repeated halving; bad fractions
// and unconstrained edges refused; split_at a point slightly off the edge.
#include "mesher_oracle.hpp"

namespace gq::test {
namespace {

struct Mesh {
  std::vector<Point2> points;
  SegmentList segments;
};

// A square domain with boundary segments, interior points and one interior segment A-B whose
// thirds are not exact doubles (segment 4).
Mesh square_mesh(Rng& rng) {
  Mesh m;
  m.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.1, 0.2}, {0.9, 0.7}};
  m.segments = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}};
  for (int i = 0; i < 40; ++i) {
    Point2 p{0.05 + 0.9 * rng.unit(), 0.05 + 0.9 * rng.unit()};
    // Keep them away from the segments' lines so the split points are the only vertices there.
    if (std::fabs((p.y - 0.2) * 0.8 - (p.x - 0.1) * 0.5) < 0.05) continue;
    m.points.push_back(p);
  }
  return m;
}

// The double nearest to a + num/den (b - a), coordinatewise.
Point2 exact_fraction_point(const Point2& a, const Point2& b, int num, int den) {
  const mpq_class f(num, den);
  const mpq_class x = q(a.x) + f * (q(b.x) - q(a.x)), y = q(a.y) + f * (q(b.y) - q(a.y));
  return {nearest_double(x), nearest_double(y)};
}

bool has_segment(const Triangulation& t, VertexId a, VertexId b, SegmentId s) {
  const CornerId c = t.find_edge(a, b);
  if (c == no_index || !t.is_constrained(c)) return false;
  const auto so = t.segments_of(c);
  return std::find(so.begin(), so.end(), s) != so.end();
}

}  // namespace

BOOST_AUTO_TEST_SUITE(split_edges)

BOOST_AUTO_TEST_CASE(split_at_halves_and_thirds_puts_the_nearest_double_into_the_chain) {
  Rng rng(501);
  const Mesh m = square_mesh(rng);
  for (const auto& [num, den] : {std::pair{1, 2}, std::pair{1, 3}, std::pair{2, 3}}) {
    for (const bool from_b : {false, true}) {
      Triangulation t = Triangulation::build(m.points, m.segments);
      const VertexId a = t.input_vertex(4), b = t.input_vertex(5);
      BOOST_REQUIRE((t.segment_chain(4) == std::vector<VertexId>{a, b}));
      const VertexId first = from_b ? b : a, second = from_b ? a : b;
      const CornerId c = t.find_edge(first, second);
      BOOST_REQUIRE(c != no_index);
      BOOST_REQUIRE(t.vertex(Triangulation::next(c)) == first);
      const VertexId v = t.split(c, num, den);
      const std::string what = "split " + std::to_string(num) + "/" + std::to_string(den) + (from_b ? " from B" : " from A");
      check_valid(t, what);
      BOOST_CHECK(t.kind(v) == VertexKind::split);
      const Point2 expect = exact_fraction_point(t.point(first), t.point(second), num, den);
      BOOST_CHECK_MESSAGE(t.point(v) == expect, what << ": split vertex at " << describe(t.point(v)) << ", nearest double "
                                                     << describe(expect));
      BOOST_CHECK((t.segment_chain(4) == std::vector<VertexId>{a, v, b}));
      BOOST_CHECK(has_segment(t, a, v, 4) && has_segment(t, v, b, 4) && has_segment(t, b, v, 4));
      BOOST_CHECK(t.find_edge(a, b) == no_index);
      check_cdt_exact(t, m.points, m.segments, what);
    }
  }
  // An edge carrying two segments (a duplicate): both chains get the vertex.
  Mesh d = m;
  d.segments.push_back({5, 4});
  Triangulation t = Triangulation::build(d.points, d.segments);
  const VertexId a = t.input_vertex(4), b = t.input_vertex(5);
  const VertexId v = t.split(t.find_edge(a, b), 1, 3);
  check_cdt_exact(t, d.points, d.segments, "split of a shared edge");
  BOOST_CHECK((t.segment_chain(4) == std::vector<VertexId>{a, v, b}));
  BOOST_CHECK((t.segment_chain(5) == std::vector<VertexId>{b, v, a}));
  BOOST_CHECK(has_segment(t, a, v, 5) && has_segment(t, v, b, 5));
}

BOOST_AUTO_TEST_CASE(repeated_halving_of_a_boundary_segment) {
  Rng rng(502);
  const Mesh m = square_mesh(rng);
  // (0,0)-(1,0): the first piece halved 100 times, toward (0,0): 2^-k are exact.
  {
    Triangulation t = Triangulation::build(m.points, m.segments);
    const VertexId a = t.input_vertex(0);
    for (int k = 1; k <= 100; ++k) {
      const auto chain = t.segment_chain(0);
      BOOST_REQUIRE(chain.size() == static_cast<std::size_t>(k + 1));
      const CornerId c = t.find_edge(a, chain[1]);
      BOOST_REQUIRE(c != no_index);
      VertexId v = no_index;
      try {
        v = t.split(c, 1, 2);
      } catch (const gq::Error& e) {
        BOOST_ERROR("halving " << k << " threw: " << e.what());
        break;
      }
      BOOST_CHECK(t.point(v) == (Point2{std::ldexp(1.0, -k), 0.0}));
      const auto after = t.segment_chain(0);
      BOOST_REQUIRE(after.size() >= 2);
      BOOST_CHECK_EQUAL(after[1], v);
      if (!check_valid(t, "halving " + std::to_string(k))) break;
    }
    check_cdt_exact(t, m.points, m.segments, "after 100 halvings", 0.0);
  }
  // (1,1)-(0,1) halved toward (1,1): after 53 halvings the piece is one ulp long and the next
  // midpoint rounds onto an endpoint, which must be refused with gq::Error, the mesh intact.
  {
    Triangulation t = Triangulation::build(m.points, m.segments);
    const VertexId a = t.input_vertex(2);
    int done = 0;
    for (int k = 1; k <= 100; ++k) {
      const auto chain = t.segment_chain(2);
      const CornerId c = t.find_edge(a, chain[1]);
      try {
        t.split(c, 1, 2);
        ++done;
      } catch (const gq::Error& e) {
        BOOST_TEST_MESSAGE("halving toward (1,1) stopped after " << done << ": " << e.what());
        break;
      }
    }
    BOOST_CHECK_EQUAL(done, 53);
    check_cdt_exact(t, m.points, m.segments, "halvings toward (1,1)", 0.0);
  }
  // A slanted interior segment cut in thirds repeatedly (rounded points, off the exact line).
  {
    Triangulation t = Triangulation::build(m.points, m.segments);
    const VertexId a = t.input_vertex(4);
    for (int k = 0; k < 25; ++k) {  // 3^-25 of the length is still about 10^5 ulps
      const auto chain = t.segment_chain(4);
      t.split(t.find_edge(a, chain[1]), 1, 3);
      if (!check_valid(t, "thirds " + std::to_string(k))) break;
    }
    BOOST_CHECK_EQUAL(t.segment_chain(4).size(), 27u);
    check_cdt_exact(t, m.points, m.segments, "after 25 thirds");
  }
}

BOOST_AUTO_TEST_CASE(bad_fraction_and_unconstrained_edge_throw) {
  Rng rng(503);
  const Mesh m = square_mesh(rng);
  Triangulation t = Triangulation::build(m.points, m.segments);
  const VertexId a = t.input_vertex(4), b = t.input_vertex(5);
  const CornerId c = t.find_edge(a, b);
  for (const auto& [num, den] : {std::pair{0, 2}, std::pair{2, 2}, std::pair{3, 2}, std::pair{1, 0}, std::pair{-1, 2},
                                 std::pair{1, -2}, std::pair{-1, -2}})
    BOOST_CHECK_THROW(t.split(c, num, den), gq::Error);
  // An unconstrained edge: any edge at a that is not constrained.
  CornerId free_edge = no_index;
  for (TriangleId k = 0; k < t.triangle_slots() && free_edge == no_index; ++k)
    if (t.is_real(k))
      for (CornerId cc = 3 * k; cc < 3 * k + 3; ++cc)
        if (!t.is_constrained(cc)) free_edge = cc;
  BOOST_REQUIRE(free_edge != no_index);
  BOOST_CHECK_THROW(t.split(free_edge, 1, 2), gq::Error);
  BOOST_CHECK_THROW(t.split_at(free_edge, t.point(t.vertex(Triangulation::next(free_edge)))), gq::Error);
  BOOST_CHECK_THROW(t.split(static_cast<CornerId>(3 * t.triangle_slots() + 7), 1, 2), gq::Error);
  // split_at an endpoint, or a non-finite point.
  BOOST_CHECK_THROW(t.split_at(c, t.point(a)), gq::Error);
  BOOST_CHECK_THROW(t.split_at(c, Point2{std::numeric_limits<double>::quiet_NaN(), 0.5}), gq::InputError);
  check_cdt_exact(t, m.points, m.segments, "after refused splits");
  // A constrained hull edge split from its ghost side works too.
  const VertexId p0 = t.input_vertex(0), p1 = t.input_vertex(1);
  const CornerId g = t.find_edge(p1, p0);  // the outside is left of (1,0) -> (0,0)
  BOOST_REQUIRE(g != no_index);
  BOOST_CHECK(!t.is_real(g / 3));
  const VertexId v = t.split(g, 1, 4);
  BOOST_CHECK(t.point(v) == (Point2{0.75, 0.0}));
  check_cdt_exact(t, m.points, m.segments, "split from the ghost side", 0.0);
}

BOOST_AUTO_TEST_CASE(split_at_a_point_slightly_off_the_edge_keeps_the_chain) {
  Rng rng(504);
  const Mesh m = square_mesh(rng);
  for (const double e : {1e-15, 1e-9, 1e-4}) {
    for (const double side : {1.0, -1.0}) {
      // Interior segment 4: the midpoint pushed off the line along its normal (-0.5, 0.8).
      {
        Triangulation t = Triangulation::build(m.points, m.segments);
        const VertexId a = t.input_vertex(4), b = t.input_vertex(5);
        const Point2 p{0.5 - side * e * 0.5, 0.45 + side * e * 0.8};
        const VertexId v = t.split_at(t.find_edge(a, b), p);
        const std::string what = "split_at off segment 4 by " + std::to_string(side * e);
        check_valid(t, what);
        BOOST_CHECK(t.point(v) == p);
        BOOST_CHECK(t.kind(v) == VertexKind::split);
        BOOST_CHECK((t.segment_chain(4) == std::vector<VertexId>{a, v, b}));
        BOOST_CHECK(has_segment(t, a, v, 4) && has_segment(t, v, b, 4));
        check_cdt_exact(t, m.points, m.segments, what, 1e300);
      }
      // Boundary segment 0 on y = 0: the point inside (side > 0) or outside the square.
      {
        Triangulation t = Triangulation::build(m.points, m.segments);
        const VertexId a = t.input_vertex(0), b = t.input_vertex(1);
        const Point2 p{0.375, side * e};
        const VertexId v = t.split_at(t.find_edge(a, b), p);
        const std::string what = "split_at off boundary segment 0 by " + std::to_string(side * e);
        check_valid(t, what);
        BOOST_CHECK(t.point(v) == p);
        BOOST_CHECK((t.segment_chain(0) == std::vector<VertexId>{a, v, b}));
        check_cdt_exact(t, m.points, m.segments, what, 1e300);
      }
    }
  }
  // One ulp off, near the middle of a long edge between big coordinates.
  Triangulation t = Triangulation::build(m.points, m.segments);
  const VertexId a = t.input_vertex(4), b = t.input_vertex(5);
  const Point2 mid = exact_fraction_point(t.point(a), t.point(b), 1, 2);
  const Point2 p{mid.x, std::nextafter(mid.y, 2.0)};
  const VertexId v = t.split_at(t.find_edge(a, b), p);
  check_valid(t, "split_at one ulp off");
  BOOST_CHECK((t.segment_chain(4) == std::vector<VertexId>{a, v, b}));
  check_cdt_exact(t, m.points, m.segments, "split_at one ulp off", 8.0);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::test
