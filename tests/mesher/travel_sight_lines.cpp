// Travel: the sight line from a vertex to a point, against an exact oracle computed from the whole
// mesh: when no constrained edge is crossed properly by the segment s-d, travel reaches a real
// triangle containing d (closed, exact); otherwise it stops at the first such edge (smallest crossing
// parameter along s -> d, exact); when d is outside the hull it reports the hull edge it leaves
// through. Sight lines through vertices (integer grids) continue.
#include "mesher_oracle.hpp"

namespace gq::test {
namespace {

struct Edge {
  VertexId a, b;
};

std::vector<Edge> constrained_edges(const Triangulation& t) {
  std::vector<Edge> out;
  for (const auto& tr : t.triangles())
    for (std::size_t i = 0; i < 3; ++i) {
      const VertexId a = tr[i], b = tr[(i + 1) % 3];
      const CornerId c = t.find_edge(a, b);
      if (c == no_index || !t.is_constrained(c)) continue;
      // Once per edge: from the side where a < b, or from the only real side (hull edges).
      const CornerId o = t.find_edge(b, a);
      if (a < b || (o != no_index && !t.is_real(o / 3))) out.push_back({a, b});
    }
  return out;
}

bool closed_contains(const Triangulation& t, TriangleId k, const Point2& d) {
  const Point2 &a = t.point(t.vertex(3 * k)), &b = t.point(t.vertex(3 * k + 1)), &c = t.point(t.vertex(3 * k + 2));
  return q_orient(a, b, d) >= 0 && q_orient(b, c, d) >= 0 && q_orient(c, a, d) >= 0;
}

bool inside_mesh(const Triangulation& t, const Point2& d) {
  for (TriangleId k = 0; k < t.triangle_slots(); ++k)
    if (t.is_real(k) && closed_contains(t, k, d)) return true;
  return false;
}

struct Tally {
  std::size_t reached = 0, blocked = 0, outside = 0, errors = 0;
};

// Checks one travel against the oracle.
void check_travel(const Triangulation& t, VertexId s, const Point2& d, const std::vector<Edge>& cons,
                  const std::string& what, Tally& tally) {
  const Point2 ps = t.point(s);
  std::ostringstream id;
  id << what << ": travel from vertex " << s << " " << describe(ps) << " to " << describe(d);
  TravelResult r;
  try {
    r = t.travel(s, d);
  } catch (const gq::Error& e) {
    if (++tally.errors <= 10) BOOST_ERROR(id.str() << " threw: " << e.what());
    return;
  }
  // The first constrained edge crossed properly.
  const Edge* first = nullptr;
  mpq_class best;
  if (!(ps == d))
    for (const Edge& e : cons) {
      const Point2 &a = t.point(e.a), &b = t.point(e.b);
      if (!q_proper_crossing(ps, d, a, b)) continue;
      const mpq_class u = q_crossing_parameter(ps, d, a, b);
      if (first == nullptr || u < best) {
        first = &e;
        best = u;
      }
    }
  auto corner_edge = [&](CornerId c) {
    std::ostringstream s2;
    s2 << "corner " << c;
    if (c != no_index && c < 3 * t.triangle_slots())
      s2 << " facing " << t.vertex(Triangulation::next(c)) << "-" << t.vertex(Triangulation::prev(c));
    return s2.str();
  };
  if (first != nullptr) {
    ++tally.blocked;
    const bool ok = !r.reached && r.corner != no_index && r.corner < 3 * t.triangle_slots() &&
                    ((t.vertex(Triangulation::next(r.corner)) == first->a && t.vertex(Triangulation::prev(r.corner)) == first->b) ||
                     (t.vertex(Triangulation::next(r.corner)) == first->b && t.vertex(Triangulation::prev(r.corner)) == first->a));
    if (!ok && ++tally.errors <= 10)
      BOOST_ERROR(id.str() << ": expected to be blocked by constrained edge " << first->a << "-" << first->b
                           << ", got reached=" << r.reached << " " << corner_edge(r.corner));
    if (ok) BOOST_CHECK(t.is_constrained(r.corner));
    return;
  }
  if (inside_mesh(t, d)) {
    ++tally.reached;
    const bool ok = r.reached && r.triangle != no_index && r.triangle < t.triangle_slots() && t.is_real(r.triangle) &&
                    closed_contains(t, r.triangle, d);
    if (!ok && ++tally.errors <= 10)
      BOOST_ERROR(id.str() << ": expected to reach a triangle containing d, got reached=" << r.reached << " triangle "
                           << r.triangle << " " << corner_edge(r.corner));
    return;
  }
  ++tally.outside;
  // Outside the hull: a real triangle's corner facing a hull edge x -> y that the segment s-d meets,
  // with d strictly outside it.
  bool ok = !r.reached && r.corner != no_index && r.corner < 3 * t.triangle_slots() && t.is_real(r.corner / 3);
  if (ok) {
    const VertexId x = t.vertex(Triangulation::next(r.corner)), y = t.vertex(Triangulation::prev(r.corner));
    const CornerId o = t.opposite(r.corner);
    ok = t.vertex(o) == infinite_vertex && q_orient(ps, d, t.point(x)) * q_orient(ps, d, t.point(y)) <= 0 &&
         q_orient(t.point(x), t.point(y), d) < 0;
  }
  if (!ok && ++tally.errors <= 10)
    BOOST_ERROR(id.str() << ": d is outside the hull; expected a corner facing the hull edge left through, got reached="
                         << r.reached << " " << corner_edge(r.corner));
}

void report(const Tally& t, const std::string& what) {
  BOOST_TEST_MESSAGE(what << ": " << t.reached << " reached, " << t.blocked << " blocked, " << t.outside << " outside, "
                          << t.errors << " wrong");
  BOOST_CHECK_EQUAL(t.errors, 0u);
}

std::vector<VertexId> live_vertices(const Triangulation& t) {
  std::vector<VertexId> v;
  for (VertexId i = 0; i < t.vertex_count(); ++i)
    if (t.is_live(i)) v.push_back(i);
  return v;
}

// An integer grid 0..n x 0..n with some constraints along grid lines and diagonals.
Triangulation grid_mesh(int n, std::vector<Point2>& pts, SegmentList& segs) {
  pts.clear();
  auto id = [n](int i, int j) { return static_cast<std::uint32_t>(i * (n + 1) + j); };
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) pts.push_back({static_cast<double>(i), static_cast<double>(j)});
  segs = {{id(2, 3), id(8, 3)}, {id(5, 1), id(5, 4)}, {id(1, 6), id(4, 9)}, {id(6, 6), id(9, 7)},
          {id(7, 2), id(9, 2)}, {id(0, 0), id(0, n)}, {id(3, 5), id(3, 8)}};
  return Triangulation::build(pts, segs);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(travel_sight_lines)

BOOST_AUTO_TEST_CASE(unobstructed_sight_lines_reach_the_triangle_containing_the_point) {
  Rng rng(601);
  std::vector<Point2> pts;
  for (int i = 0; i < 300; ++i) pts.push_back({rng.symmetric(), rng.symmetric()});
  const Triangulation t = Triangulation::build(pts, {});
  const auto vs = live_vertices(t);
  Tally tally;
  for (int k = 0; k < 1500; ++k) {
    const VertexId s = vs[static_cast<std::size_t>(rng.integer(0, static_cast<std::int64_t>(vs.size() - 1)))];
    Point2 d{1.1 * rng.symmetric(), 1.1 * rng.symmetric()};
    if (k % 5 == 0) d = t.point(vs[static_cast<std::size_t>(rng.integer(0, static_cast<std::int64_t>(vs.size() - 1)))]);
    check_travel(t, s, d, {}, "no constraints", tally);
  }
  report(tally, "no constraints");
  BOOST_CHECK_GT(tally.reached, 100u);
}

BOOST_AUTO_TEST_CASE(constrained_edges_block_the_sight_line) {
  Rng rng(602);
  for (int rep = 0; rep < 3; ++rep) {
    std::vector<Point2> pts;
    for (int i = 0; i < 200; ++i) pts.push_back({rng.symmetric(), rng.symmetric()});
    SegmentList segs;
    for (int k = 0; k < 30; ++k) {
      const auto a = static_cast<std::uint32_t>(rng.integer(0, 199)), b = static_cast<std::uint32_t>(rng.integer(0, 199));
      if (a != b && length(pts[a] - pts[b]) < 0.7) segs.push_back({a, b});
    }
    const Triangulation t = Triangulation::build(pts, segs);
    check_valid(t, "travel mesh");
    const auto cons = constrained_edges(t);
    const auto vs = live_vertices(t);
    Tally tally;
    for (int k = 0; k < 1500; ++k) {
      const VertexId s = vs[static_cast<std::size_t>(rng.integer(0, static_cast<std::int64_t>(vs.size() - 1)))];
      Point2 d{0.98 * rng.symmetric(), 0.98 * rng.symmetric()};
      if (k % 4 == 0) d = t.point(s) + 0.2 * Vector2{rng.symmetric(), rng.symmetric()};
      check_travel(t, s, d, cons, "random CDT " + std::to_string(rep), tally);
    }
    report(tally, "random CDT " + std::to_string(rep));
    BOOST_CHECK_GT(tally.blocked, 50u);
    BOOST_CHECK_GT(tally.reached, 50u);
  }
}

BOOST_AUTO_TEST_CASE(sight_lines_through_grid_vertices_continue) {
  std::vector<Point2> pts;
  SegmentList segs;
  const int n = 10;
  const Triangulation t = grid_mesh(n, pts, segs);
  check_valid(t, "grid mesh");
  const auto cons = constrained_edges(t);
  Tally inside_tally;
  // Along grid lines, diagonals and knight moves, from every vertex, to points inside the grid.
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const VertexId s = t.input_vertex(static_cast<std::size_t>(i * (n + 1) + j));
      for (const auto& [dx, dy] : {std::pair{1, 0}, std::pair{0, 1}, std::pair{-1, 0}, std::pair{0, -1}, std::pair{1, 1},
                                   std::pair{-1, 1}, std::pair{1, -1}, std::pair{-1, -1}, std::pair{2, 1}, std::pair{-1, 2}})
        for (int k = 1; k <= n; ++k) {
          const int x = i + k * dx, y = j + k * dy;
          if (x < 0 || x > n || y < 0 || y > n) break;
          check_travel(t, s, {static_cast<double>(x), static_cast<double>(y)}, cons, "grid, to a vertex", inside_tally);
          // Half a step further: a point on an edge or inside a cell.
          check_travel(t, s, {x + 0.5 * dx, y + 0.5 * dy}, cons, "grid, to a half step", inside_tally);
        }
    }
  report(inside_tally, "grid sight lines");
  BOOST_CHECK_GT(inside_tally.blocked, 20u);
}

BOOST_AUTO_TEST_CASE(destination_equal_to_the_source_or_on_an_edge) {
  Rng rng(603);
  std::vector<Point2> pts;
  SegmentList segs;
  const Triangulation t = grid_mesh(10, pts, segs);
  const auto cons = constrained_edges(t);
  Tally tally;
  for (const VertexId s : live_vertices(t)) {
    check_travel(t, s, t.point(s), cons, "d equal to the source", tally);
    const TravelResult r = t.travel(s, t.point(s));
    BOOST_CHECK(r.reached);
  }
  // Midpoints of every edge (exact on the grid), from random sources.
  const auto vs = live_vertices(t);
  for (const auto& tr : t.triangles())
    for (std::size_t i = 0; i < 3; ++i) {
      const Point2 &a = t.point(tr[i]), &b = t.point(tr[(i + 1) % 3]);
      const Point2 m{0.5 * (a.x + b.x), 0.5 * (a.y + b.y)};
      for (int k = 0; k < 2; ++k)
        check_travel(t, vs[static_cast<std::size_t>(rng.integer(0, static_cast<std::int64_t>(vs.size() - 1)))], m, cons,
                     "d on an edge", tally);
      check_travel(t, tr[i], m, cons, "d on an edge at the source", tally);
    }
  report(tally, "source and edges");
}

BOOST_AUTO_TEST_CASE(destination_outside_the_hull) {
  Rng rng(604);
  std::vector<Point2> pts;
  SegmentList segs;
  const Triangulation t = grid_mesh(10, pts, segs);
  const auto cons = constrained_edges(t);
  Tally interior, hull;
  for (const VertexId s : live_vertices(t)) {
    const Point2 p = t.point(s);
    const bool on_hull = p.x == 0 || p.y == 0 || p.x == 10 || p.y == 10;
    for (int k = 0; k < 6; ++k) {
      Point2 d{5 + 12 * rng.symmetric(), 5 + 12 * rng.symmetric()};
      if (inside_mesh(t, d)) d = {d.x < 5 ? -1.5 : 11.5, d.y};
      check_travel(t, s, d, cons, on_hull ? "from a hull vertex to outside" : "from inside to outside", on_hull ? hull : interior);
    }
  }
  report(interior, "interior sources, d outside");
  report(hull, "hull sources, d outside");
}

BOOST_AUTO_TEST_CASE(from_a_hull_corner_straight_out) {
  // The smallest cases: a unit square, from corner (0,0) to points outside in its exterior angle,
  // along the extension of a hull edge, and beyond the far end of a hull edge.
  const std::vector<Point2> pts{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  const Triangulation t = Triangulation::build(pts, {});
  Tally tally;
  for (const Point2 d : {Point2{-1, -1}, Point2{-1, 0}, Point2{-1, -0.5}, Point2{0, -1}, Point2{2, 0}, Point2{0.5, -1}})
    check_travel(t, t.input_vertex(0), d, {}, "unit square from (0,0)", tally);
  report(tally, "unit square from (0,0)");
}

BOOST_AUTO_TEST_CASE(locate_returns_a_triangle_containing_the_point) {
  Rng rng(605);
  std::vector<Point2> pts;
  SegmentList segs;
  const Triangulation g = grid_mesh(10, pts, segs);
  std::vector<Point2> rp;
  for (int i = 0; i < 200; ++i) rp.push_back({rng.symmetric(), rng.symmetric()});
  const Triangulation r = Triangulation::build(rp, {});
  std::size_t inside = 0, outside = 0;
  for (const Triangulation* t : {&g, &r}) {
    const double lo = t == &g ? -1.0 : -1.1, hi = t == &g ? 11.0 : 1.1;
    for (int k = 0; k < 2000; ++k) {
      Point2 p{lo + (hi - lo) * rng.unit(), lo + (hi - lo) * rng.unit()};
      if (t == &g && k % 2 == 0) p = {0.5 * rng.small(-2, 22), 0.5 * rng.small(-2, 22)};  // vertices, edges
      const TriangleId tri = t->locate(p);
      if (inside_mesh(*t, p)) {
        ++inside;
        if (!(tri != no_index && tri < t->triangle_slots() && t->is_real(tri) && closed_contains(*t, tri, p)))
          BOOST_ERROR("locate(" << describe(p) << ") = " << tri << ", not a real triangle containing it");
      } else {
        ++outside;
        if (tri != no_index) BOOST_ERROR("locate(" << describe(p) << ") = " << tri << " for a point outside the hull");
      }
    }
  }
  BOOST_TEST_MESSAGE("locate: " << inside << " inside, " << outside << " outside");
  BOOST_CHECK_EQUAL(Triangulation().locate({0, 0}), no_index);
}

BOOST_AUTO_TEST_CASE(travel_preconditions) {
  std::vector<Point2> pts{{0, 0}, {1, 0}, {0, 1}};
  Triangulation t = Triangulation::build(pts, {});
  BOOST_CHECK_THROW((void)t.travel(0, Point2{std::numeric_limits<double>::quiet_NaN(), 0}), gq::InputError);
  const VertexId f = t.insert({0.25, 0.25}, VertexKind::free);
  t.remove(f);
  BOOST_CHECK_THROW((void)t.travel(f, Point2{0.1, 0.1}), gq::Error);
  BOOST_CHECK_THROW((void)t.travel(77, Point2{0.1, 0.1}), gq::Error);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::test
