// Delete: free vertices removed one by one (validate() after each) give back the CDT built without
// them; input, crossing, split, hull vertices and vertices on constrained edges are refused;
// cocircular stars (a free vertex at the centre of cocircular points) are removed correctly.
#include "mesher_oracle.hpp"

namespace gq::test {
namespace {

struct Domain {
  std::vector<Point2> points;
  SegmentList segments;
};

// A square hull with random interior points and random segments (some crossing).
Domain random_domain(Rng& rng, std::size_t n, std::size_t m) {
  Domain d;
  d.points = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  for (std::size_t i = 0; i < n; ++i) d.points.push_back({0.95 * rng.symmetric(), 0.95 * rng.symmetric()});
  for (std::size_t k = 0; k < m; ++k) {
    const auto a = static_cast<std::uint32_t>(rng.integer(4, static_cast<std::int64_t>(d.points.size() - 1)));
    const auto b = static_cast<std::uint32_t>(rng.integer(4, static_cast<std::int64_t>(d.points.size() - 1)));
    if (a != b && length(d.points[a] - d.points[b]) < 0.8) d.segments.push_back({a, b});
  }
  return d;
}

void shuffle(std::vector<VertexId>& v, Rng& rng) {
  for (std::size_t i = v.size(); i > 1; --i) std::swap(v[i - 1], v[static_cast<std::size_t>(rng.integer(0, static_cast<std::int64_t>(i - 1)))]);
}

// Removes the vertex, expecting success, and validates.
bool remove_and_check(Triangulation& t, VertexId v, const std::string& what) {
  try {
    t.remove(v);
  } catch (const gq::Error& e) {
    BOOST_ERROR(what << ": remove(" << v << ") at " << describe(t.point(v)) << " threw: " << e.what());
    return false;
  }
  BOOST_CHECK(!t.is_live(v));
  BOOST_CHECK(t.kind(v) == VertexKind::removed);
  return check_valid(t, what);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(delete_vertices)

BOOST_AUTO_TEST_CASE(removing_all_free_vertices_gives_back_the_cdt_without_them) {
  Rng rng(401);
  for (int rep = 0; rep < 5; ++rep) {
    const Domain d = random_domain(rng, 60, 20);
    const Triangulation reference = Triangulation::build(d.points, d.segments);
    check_cdt_exact(reference, d.points, d.segments, "reference");
    Triangulation t = Triangulation::build(d.points, d.segments);
    std::vector<VertexId> free;
    for (int i = 0; i < 80; ++i) {
      const VertexId v = t.insert({0.9 * rng.symmetric(), 0.9 * rng.symmetric()}, VertexKind::free);
      BOOST_CHECK(t.kind(v) == VertexKind::free);
      free.push_back(v);
    }
    check_cdt_exact(t, d.points, d.segments, "with free vertices");
    shuffle(free, rng);
    const std::string what = "removal run " + std::to_string(rep);
    bool ok = true;
    for (std::size_t k = 0; k < free.size() && ok; ++k) ok = remove_and_check(t, free[k], what + ", removal " + std::to_string(k));
    if (!ok) continue;
    check_cdt_exact(t, d.points, d.segments, what + ", all removed");
    BOOST_CHECK_EQUAL(t.live_vertex_count(), reference.live_vertex_count());
    BOOST_CHECK_EQUAL(t.real_triangle_count(), reference.real_triangle_count());
    BOOST_CHECK_MESSAGE(triangle_set(t) == triangle_set(reference), what << ": the triangles differ from the CDT built without the free vertices");
  }
  // Larger, validate every so often.
  const Domain d = random_domain(rng, sized(2000, 300), sized(200, 40));
  const Triangulation reference = Triangulation::build(d.points, d.segments);
  Triangulation t = Triangulation::build(d.points, d.segments);
  std::vector<Point2> extra;
  for (std::size_t i = 0; i < sized(3000, 300); ++i) extra.push_back({0.9 * rng.symmetric(), 0.9 * rng.symmetric()});
  std::vector<VertexId> free(extra.size());
  t.insert(extra, free, VertexKind::free);
  shuffle(free, rng);
  for (std::size_t k = 0; k < free.size(); ++k) {
    try {
      t.remove(free[k]);
    } catch (const gq::Error& e) {
      BOOST_ERROR("large removal " << k << " threw: " << e.what());
      break;
    }
    if (k % 500 == 0 && !check_valid(t, "large removal " + std::to_string(k))) break;
  }
  check_cdt_exact(t, d.points, d.segments, "large, all removed");
  BOOST_CHECK_MESSAGE(triangle_set(t) == triangle_set(reference), "large: the triangles differ from the CDT built without the free vertices");
}

BOOST_AUTO_TEST_CASE(remove_refuses_vertices_that_are_not_free_interior_vertices) {
  std::vector<Point2> pts{{0, 0}, {8, 0}, {8, 8}, {0, 8}, {2, 4}, {6, 4}, {4, 2}, {4, 6}};
  const SegmentList segs{{4, 5}, {6, 7}};  // crossing at (4, 4)
  Triangulation t = Triangulation::build(pts, segs);
  check_valid(t, "setup");
  const std::size_t live = t.live_vertex_count();
  auto refused = [&](VertexId v, const std::string& what) {
    BOOST_CHECK_THROW(t.remove(v), gq::Error);
    BOOST_CHECK_EQUAL(t.live_vertex_count(), live);
    check_valid(t, "after refusing to remove " + what);
  };
  refused(t.input_vertex(0), "an input hull vertex");
  refused(t.input_vertex(4), "an input vertex");
  VertexId crossing = no_index;
  for (VertexId v = 0; v < t.vertex_count(); ++v)
    if (t.kind(v) == VertexKind::crossing) crossing = v;
  BOOST_REQUIRE(crossing != no_index);
  refused(crossing, "a crossing vertex");
  // A free vertex exactly on a constrained edge (it splits the edge).
  const VertexId on_edge = t.insert({3, 4}, VertexKind::free);
  BOOST_CHECK(t.kind(on_edge) == VertexKind::free);
  const std::size_t live2 = t.live_vertex_count();
  BOOST_CHECK_THROW(t.remove(on_edge), gq::Error);
  BOOST_CHECK_EQUAL(t.live_vertex_count(), live2);
  check_valid(t, "after refusing a vertex on a constrained edge");
  // Free vertices on the hull: outside it, and on a hull edge.
  const VertexId outside = t.insert({9, 3}, VertexKind::free);
  BOOST_CHECK_THROW(t.remove(outside), gq::Error);
  const VertexId on_hull = t.insert({3, 0}, VertexKind::free);
  BOOST_CHECK_THROW(t.remove(on_hull), gq::Error);
  check_valid(t, "after refusing hull vertices");
  // A split vertex.
  const CornerId c = real_corner_of_edge(t, t.input_vertex(6), crossing);
  BOOST_REQUIRE(c != no_index);
  const VertexId sv = t.split(c, 1, 2);
  BOOST_CHECK_THROW(t.remove(sv), gq::Error);
  // Removed twice, and an id that does not exist.
  const VertexId f = t.insert({1.25, 6.5}, VertexKind::free);
  t.remove(f);
  BOOST_CHECK_THROW(t.remove(f), gq::Error);
  BOOST_CHECK_THROW(t.remove(static_cast<VertexId>(t.vertex_count() + 5)), gq::Error);
  check_valid(t, "after all refusals");
}

BOOST_AUTO_TEST_CASE(removing_the_centre_of_cocircular_points) {
  // Eight integer points on x^2 + y^2 = 25 around a free centre.
  const std::vector<Point2> octagon{{5, 0}, {3, 4}, {0, 5}, {-3, 4}, {-5, 0}, {-3, -4}, {0, -5}, {3, -4}};
  const std::vector<Point2> twelve{{5, 0}, {4, 3}, {3, 4}, {0, 5}, {-3, 4}, {-4, 3}, {-5, 0}, {-4, -3}, {-3, -4}, {0, -5}, {3, -4}, {4, -3}};
  const std::vector<Point2> square{{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
  const std::vector<Point2> diamond{{1, 0}, {0, 1}, {-1, 0}, {0, -1}};
  const std::vector<Point2> ring3x3{{-1, -1}, {0, -1}, {1, -1}, {1, 0}, {1, 1}, {0, 1}, {-1, 1}, {-1, 0}};
  const std::vector<Point2> hexagonish{{2, 0}, {1, 2}, {-1, 2}, {-2, 0}, {-1, -2}, {1, -2}};
  struct Named {
    const char* name;
    const std::vector<Point2>* points;
  };
  for (const Named& c : {Named{"octagon on x^2+y^2=25", &octagon}, Named{"12 points on x^2+y^2=25", &twelve},
                         Named{"square", &square}, Named{"diamond", &diamond}, Named{"3x3 grid ring", &ring3x3},
                         Named{"hexagon with opposite pairs", &hexagonish}}) {
    for (const Point2 centre : {Point2{0, 0}, Point2{0.25, 0.125}}) {
      Triangulation t = Triangulation::build(*c.points, {});
      const VertexId v = t.insert(centre, VertexKind::free);
      const std::string what = std::string(c.name) + ", centre " + describe(centre);
      check_valid(t, what + ", inserted");
      if (remove_and_check(t, v, what)) check_delaunay_exact(t, *c.points, what + ", removed");
    }
  }
  // The centre of a lattice circle with constraints on the rim (a constrained polygon).
  std::vector<Point2> rim = twelve;
  SegmentList segs;
  for (std::uint32_t i = 0; i < rim.size(); ++i) segs.push_back({i, (i + 1) % static_cast<std::uint32_t>(rim.size())});
  Triangulation t = Triangulation::build(rim, segs);
  const VertexId v = t.insert({0, 0}, VertexKind::free);
  if (remove_and_check(t, v, "centre of a constrained 12-gon")) check_cdt_exact(t, rim, segs, "constrained 12-gon");
  // Free vertices on an integer grid inside a larger grid: every star has cocircular neighbours.
  std::vector<Point2> grid;
  for (int i = 0; i <= 8; i += 2)
    for (int j = 0; j <= 8; j += 2) grid.push_back({static_cast<double>(i), static_cast<double>(j)});
  Triangulation g = Triangulation::build(grid, {});
  std::vector<VertexId> free;
  for (int i = 1; i < 8; ++i)
    for (int j = 1; j < 8; ++j)
      if ((i + j) % 2 == 1 || (i % 2 == 1 && j % 2 == 1)) free.push_back(g.insert({static_cast<double>(i), static_cast<double>(j)}, VertexKind::free));
  check_valid(g, "grid with free vertices");
  Rng rng(402);
  shuffle(free, rng);
  bool ok = true;
  for (std::size_t k = 0; k < free.size() && ok; ++k) ok = remove_and_check(g, free[k], "grid removal " + std::to_string(k));
  if (ok) check_delaunay_exact(g, grid, "grid, all free vertices removed");
}

BOOST_AUTO_TEST_CASE(removing_a_vertex_on_the_line_between_two_neighbours) {
  // The star of (1,6) is (2,4), (4,6), (0,8), (0,0): the quadrilateral is reflex at (2,4) and
  // (1,6) lies on its only diagonal (2,4)-(0,8), so no spoke can be flipped away; the removal must
  // still give the CDT without the vertex.
  const std::vector<Point2> pts{{0, 0}, {8, 0}, {8, 8}, {0, 8}, {2, 4}, {6, 4}, {4, 2}, {4, 6}};
  const SegmentList segs{{4, 5}, {6, 7}};
  Triangulation t = Triangulation::build(pts, segs);
  const Triangulation reference = Triangulation::build(pts, segs);
  const VertexId v = t.insert({1, 6}, VertexKind::free);
  check_valid(t, "(1,6) inserted");
  if (remove_and_check(t, v, "(1,6) removed")) {
    check_cdt_exact(t, pts, segs, "(1,6) removed");
    BOOST_CHECK_EQUAL(t.real_triangle_count(), reference.real_triangle_count());
  }
}

BOOST_AUTO_TEST_CASE(removing_a_pending_free_vertex_and_reinserting_points) {
  Triangulation t;
  t.insert({0, 0});
  t.insert({1, 0});
  const VertexId f = t.insert({2, 0}, VertexKind::free);  // all collinear: no triangle yet
  BOOST_CHECK_EQUAL(t.real_triangle_count(), 0u);
  t.remove(f);
  BOOST_CHECK(!t.is_live(f));
  BOOST_CHECK_EQUAL(t.live_vertex_count(), 2u);
  t.insert({0, 1});
  check_delaunay_exact(t, {{0, 0}, {1, 0}, {0, 1}}, "after removing a pending vertex");
  // Remove and insert the same point again: a new id, the old one stays removed.
  const VertexId g = t.insert({0.25, 0.25}, VertexKind::free);
  t.remove(g);
  const VertexId h = t.insert({0.25, 0.25}, VertexKind::free);
  BOOST_CHECK_NE(g, h);
  BOOST_CHECK(!t.is_live(g));
  BOOST_CHECK(t.is_live(h));
  check_delaunay_exact(t, {{0, 0}, {1, 0}, {0, 1}, {0.25, 0.25}}, "after reinsertion");
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::test
