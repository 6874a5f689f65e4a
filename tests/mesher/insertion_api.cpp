// Insert: single points with validate() after each, duplicates returning the existing vertex,
// non-finite points rejected, batch insertion with its output mapping, and cancellation by the
// vertex budget and by the progress callback leaving a valid triangulation.
#include "mesher_oracle.hpp"

namespace gq::test {
namespace {

std::vector<Point2> mixed_points(Rng& rng, std::size_t n) {
  std::vector<Point2> p;
  for (std::size_t i = 0; i < n; ++i) {
    switch (rng.small(0, 3)) {
      case 0: p.push_back({rng.symmetric(), rng.symmetric()}); break;
      case 1: p.push_back({static_cast<double>(rng.small(-4, 4)), static_cast<double>(rng.small(-4, 4))}); break;
      case 2: p.push_back({rng.small(-8, 8) / 8.0, 0.5}); break;  // a collinear row
      default: p.push_back(p.empty() ? Point2{0.0, 0.0} : p[static_cast<std::size_t>(rng.integer(0, static_cast<std::int64_t>(p.size() - 1)))]);
    }
  }
  return p;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(insertion_api)

BOOST_AUTO_TEST_CASE(single_insertions_keep_the_triangulation_valid_after_each_point) {
  Rng rng(201);
  for (int rep = 0; rep < 4; ++rep) {
    const std::vector<Point2> p = mixed_points(rng, sized(160, 80));
    Triangulation t;
    std::vector<Point2> so_far;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const VertexId v = t.insert(p[i]);
      so_far.push_back(p[i]);
      BOOST_REQUIRE(t.is_live(v));
      BOOST_CHECK(t.point(v) == p[i]);
      BOOST_CHECK(t.kind(v) == VertexKind::input);
      if (!check_valid(t, "insertion " + std::to_string(i) + " of run " + std::to_string(rep))) break;
      BOOST_CHECK_EQUAL(t.live_vertex_count(), distinct_points(so_far).size());
    }
    check_delaunay_exact(t, p, "incremental run " + std::to_string(rep));
  }
}

BOOST_AUTO_TEST_CASE(single_insertions_starting_with_collinear_points) {
  // Collinear points first (no triangle yet), in an order that puts points beyond both ends and
  // between them, then one point off the line, then more on the line's extension.
  Triangulation t;
  std::vector<Point2> p;
  for (const int i : {0, 10, 5, -5, 15, 3, -20, 7, 30, 1}) p.push_back({static_cast<double>(i), 2.0 * i});
  for (const Point2& x : p) {
    t.insert(x);
    check_valid(t, "collinear prefix");
    BOOST_CHECK_EQUAL(t.real_triangle_count(), 0u);
  }
  BOOST_CHECK_EQUAL(t.live_vertex_count(), p.size());
  p.push_back({1.0, -4.0});
  t.insert(p.back());
  check_delaunay_exact(t, p, "collinear prefix plus apex");
  for (const int i : {40, -30, 12, 100}) {
    p.push_back({static_cast<double>(i), 2.0 * i});
    t.insert(p.back());
    check_delaunay_exact(t, p, "collinear extension " + std::to_string(i));
  }
}

BOOST_AUTO_TEST_CASE(insert_returns_the_existing_vertex_for_a_duplicate) {
  Triangulation t;
  // While collinear (pending), and after.
  const VertexId a = t.insert({1.0, 1.0});
  BOOST_CHECK_EQUAL(t.insert({1.0, 1.0}), a);
  const VertexId b = t.insert({2.0, 2.0});
  BOOST_CHECK_EQUAL(t.insert({2.0, 2.0}), b);
  BOOST_CHECK_EQUAL(t.live_vertex_count(), 2u);
  const VertexId c = t.insert({0.0, 5.0});
  const VertexId z = t.insert({0.0, 0.0});
  BOOST_CHECK_EQUAL(t.insert({1.0, 1.0}), a);
  BOOST_CHECK_EQUAL(t.insert({0.0, 5.0}), c);
  BOOST_CHECK_EQUAL(t.insert({-0.0, -0.0}), z);
  BOOST_CHECK_EQUAL(t.insert({0.0, 0.0}, VertexKind::free), z);
  BOOST_CHECK(t.kind(z) == VertexKind::input);
  BOOST_CHECK_EQUAL(t.live_vertex_count(), 4u);
  BOOST_CHECK_EQUAL(t.vertex_count(), 4u);
  Rng rng(202);
  std::vector<Point2> p{{1.0, 1.0}, {2.0, 2.0}, {0.0, 5.0}, {0.0, 0.0}};
  for (int i = 0; i < 100; ++i) {
    p.push_back({rng.symmetric() * 3, rng.symmetric() * 3});
    const VertexId v = t.insert(p.back());
    BOOST_CHECK_EQUAL(t.insert(p.back()), v);
    const Point2 old = p[static_cast<std::size_t>(rng.integer(0, static_cast<std::int64_t>(p.size() - 1)))];
    const std::size_t before = t.vertex_count();
    const VertexId w = t.insert(old);
    BOOST_CHECK(t.point(w) == old);
    BOOST_CHECK_EQUAL(t.insert(old), w);
    BOOST_CHECK_EQUAL(t.vertex_count(), before);
  }
  check_delaunay_exact(t, p, "after duplicates");
  BOOST_CHECK_EQUAL(t.vertex_count(), distinct_points(p).size());
}

BOOST_AUTO_TEST_CASE(non_finite_points_throw_input_error) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  Triangulation t;
  const std::vector<Point2> bad{{nan, 0.0}, {0.0, nan}, {inf, 0.0}, {0.0, -inf}, {nan, inf}};
  for (const Point2& p : bad) BOOST_CHECK_THROW(t.insert(p), gq::InputError);  // empty triangulation
  BOOST_CHECK_EQUAL(t.vertex_count(), 0u);
  for (const Point2& p : {Point2{0, 0}, Point2{1, 0}, Point2{0, 1}, Point2{1, 1}}) t.insert(p);
  for (const Point2& p : bad) BOOST_CHECK_THROW(t.insert(p), gq::InputError);
  BOOST_CHECK_EQUAL(t.vertex_count(), 4u);
  check_valid(t, "after rejected points");
  // Batch: rejected as a whole, naming the index.
  std::vector<Point2> batch{{0.5, 0.25}, {0.25, 0.5}, {0.75, 0.5}, {nan, 0.5}, {0.1, 0.1}};
  try {
    t.insert(batch);
    BOOST_ERROR("batch with a NaN was accepted");
  } catch (const gq::InputError& e) {
    BOOST_CHECK_MESSAGE(std::string(e.what()).find("vertex 3") != std::string::npos, "message: " << e.what());
  }
  BOOST_CHECK_EQUAL(t.vertex_count(), 4u);
  check_valid(t, "after rejected batch");
}

BOOST_AUTO_TEST_CASE(batch_insert_fills_the_output_mapping) {
  Rng rng(203);
  for (const std::size_t n : {std::size_t{5}, std::size_t{300}, sized(20000, 2000)}) {
    Triangulation t;
    std::vector<Point2> first = mixed_points(rng, 20);
    t.insert(first);
    std::vector<Point2> p = mixed_points(rng, n);
    for (int i = 0; i < 10; ++i) p.push_back(first[static_cast<std::size_t>(i)]);  // already present
    std::vector<VertexId> out(p.size(), no_index);
    t.insert(p, out, VertexKind::free);
    for (std::size_t i = 0; i < p.size(); ++i) {
      BOOST_REQUIRE(out[i] != no_index);
      BOOST_REQUIRE(t.is_live(out[i]));
      if (!(t.point(out[i]) == p[i])) BOOST_ERROR("out[" << i << "] is at " << describe(t.point(out[i])));
    }
    // Equal points map to one vertex; first's points keep their kind, the new ones are free.
    std::map<std::pair<double, double>, VertexId> seen;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const auto [it, fresh] = seen.emplace(std::make_pair(p[i].x, p[i].y), out[i]);
      if (!fresh) BOOST_CHECK_EQUAL(it->second, out[i]);
    }
    for (std::size_t i = 0; i < p.size(); ++i) {
      const bool old = std::find(first.begin(), first.end(), p[i]) != first.end();
      if ((t.kind(out[i]) == VertexKind::input) != old) {
        BOOST_ERROR("vertex kind of out[" << i << "] wrong");
        break;
      }
    }
    std::vector<Point2> all = first;
    all.insert(all.end(), p.begin(), p.end());
    ExactCheckOptions opt;
    opt.brute_force_delaunay = all.size() <= 400;
    check_delaunay_exact(t, all, "batch n=" + std::to_string(n), opt);
    // An output span of the wrong size is refused.
    std::vector<VertexId> short_out(2);
    BOOST_CHECK_THROW(t.insert(p, short_out), gq::Error);
  }
}

BOOST_AUTO_TEST_CASE(vertex_budget_cancels_and_leaves_a_valid_triangulation) {
  Rng rng(204);
  Triangulation t;
  std::vector<Point2> start;
  for (int i = 0; i < 10; ++i) start.push_back({rng.symmetric(), rng.symmetric()});
  t.insert(start);
  std::vector<Point2> more;
  for (int i = 0; i < 500; ++i) more.push_back({rng.symmetric(), rng.symmetric()});
  Budget budget;
  budget.max_vertices = 100;
  BOOST_CHECK_THROW(t.insert(more, {}, VertexKind::input, budget), gq::Cancelled);
  BOOST_TEST_MESSAGE("vertex budget 100: stopped with " << t.vertex_count() << " vertices");
  BOOST_CHECK_LE(t.vertex_count(), 100u);
  BOOST_CHECK_GT(t.vertex_count(), 10u);
  check_valid(t, "after the vertex budget ran out");
  // The triangulation is usable afterwards: the rest goes in without a budget.
  t.insert(more);
  std::vector<Point2> all = start;
  all.insert(all.end(), more.begin(), more.end());
  check_delaunay_exact(t, all, "completed after cancellation");
  // Build with a budget.
  BOOST_CHECK_THROW((void)Triangulation::build(more, {}, nullptr, budget), gq::Cancelled);
  budget.max_vertices = 1000;
  const Triangulation ok = Triangulation::build(more, {}, nullptr, budget);
  check_delaunay_exact(ok, more, "build within the budget");
}

BOOST_AUTO_TEST_CASE(vertex_budget_counts_the_crossing_vertices_of_build) {
  // A 12 x 12 grid of crossing segments: 48 input points, 121 crossing vertices. A budget of 100
  // vertices runs out while the segments go in.
  std::vector<Point2> pts;
  SegmentList segs;
  auto add = [&](double x, double y) {
    pts.push_back({x, y});
    return static_cast<std::uint32_t>(pts.size() - 1);
  };
  for (int k = 1; k < 12; ++k) {
    segs.push_back({add(0, k), add(12, k)});
    segs.push_back({add(k, 0), add(k, 12)});
  }
  add(0, 0), add(12, 0), add(12, 12), add(0, 12);
  Budget budget;
  budget.max_vertices = 100;
  std::size_t vertices = 0;
  try {
    const Triangulation t = Triangulation::build(pts, segs, nullptr, budget);
    vertices = t.vertex_count();
    BOOST_ERROR("build with a budget of 100 vertices made " << vertices << " vertices without gq::Cancelled");
  } catch (const gq::Cancelled&) {
  }
  budget.max_vertices = pts.size() + 121;
  const Triangulation t = Triangulation::build(pts, segs, nullptr, budget);
  BOOST_CHECK_EQUAL(t.vertex_count(), pts.size() + 121);
  check_cdt_exact(t, pts, segs, "grid within its budget", 0.0);
}

BOOST_AUTO_TEST_CASE(progress_callback_returning_false_cancels) {
  Rng rng(205);
  std::vector<Point2> p;
  for (std::size_t i = 0; i < sized(40000, 4000); ++i) p.push_back({rng.symmetric(), rng.symmetric()});
  // Stop at the first report.
  {
    Triangulation t;
    t.insert(std::vector<Point2>{{0, 0}, {1, 0}, {0, 1}});
    Budget b;
    int calls = 0;
    b.progress = [&](double) {
      ++calls;
      return false;
    };
    BOOST_CHECK_THROW(t.insert(p, {}, VertexKind::input, b), gq::Cancelled);
    BOOST_CHECK_EQUAL(calls, 1);
    check_valid(t, "cancelled at the first report");
  }
  // Stop at a later report: some work was done and kept.
  {
    Triangulation t;
    Budget b;
    std::vector<double> seen;
    b.progress = [&](double f) {
      seen.push_back(f);
      return seen.size() < 2;
    };
    try {
      t.insert(p, {}, VertexKind::input, b);
      BOOST_TEST_MESSAGE("the callback was called " << seen.size() << " times and never stopped the insertion");
      BOOST_CHECK_LT(seen.size(), 2u);
    } catch (const gq::Cancelled&) {
      BOOST_CHECK_EQUAL(seen.size(), 2u);
      BOOST_CHECK_GT(t.vertex_count(), 0u);
      BOOST_CHECK_LT(t.vertex_count(), p.size());
    }
    check_valid(t, "cancelled at a later report");
  }
  // A callback that never stops sees fractions in [0, 1], not decreasing.
  {
    Triangulation t;
    Budget b;
    std::vector<double> seen;
    b.progress = [&](double f) {
      seen.push_back(f);
      return true;
    };
    t.insert(p, {}, VertexKind::input, b);
    BOOST_CHECK(!seen.empty());
    BOOST_CHECK(std::is_sorted(seen.begin(), seen.end()));
    for (const double f : seen) BOOST_CHECK(f >= 0.0 && f <= 1.0);
    check_valid(t, "with a progress callback");
  }
  // Build cancelled by the callback.
  Budget stop;
  stop.progress = [](double) { return false; };
  BOOST_CHECK_THROW((void)Triangulation::build(p, {}, nullptr, stop), gq::Cancelled);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::test
