// Determinism: the same input gives the same triangulation (triangles(), vertices, chains), also
// when other triangulations were built in between (no state carried from one to the next).
#include "mesher_oracle.hpp"

namespace gq::test {
namespace {

struct Snapshot {
  std::vector<std::array<VertexId, 3>> triangles;
  std::vector<Point2> points;
  std::vector<std::vector<VertexId>> chains;
  bool operator==(const Snapshot&) const = default;
};

Snapshot snapshot(const Triangulation& t, std::size_t segments) {
  Snapshot s;
  s.triangles = t.triangles();
  for (VertexId v = 0; v < t.vertex_count(); ++v) s.points.push_back(t.point(v));
  for (std::size_t k = 0; k < segments; ++k) s.chains.push_back(t.segment_chain(static_cast<SegmentId>(k)));
  return s;
}

struct Input {
  std::vector<Point2> points;
  SegmentList segments;
};

Input random_input(Rng& rng, std::size_t n, std::size_t m) {
  Input in;
  for (std::size_t i = 0; i < n; ++i) in.points.push_back({rng.symmetric(), rng.symmetric()});
  for (std::size_t i = 0; i < n / 10; ++i) in.points.push_back(in.points[i]);  // duplicates
  for (int i = 0; i < 20; ++i) in.points.push_back({i / 20.0, 0.5});               // a collinear row
  for (std::size_t k = 0; k < m; ++k) {
    const auto a = static_cast<std::uint32_t>(rng.integer(0, static_cast<std::int64_t>(in.points.size() - 1)));
    const auto b = static_cast<std::uint32_t>(rng.integer(0, static_cast<std::int64_t>(in.points.size() - 1)));
    if (length(in.points[a] - in.points[b]) < 0.5) in.segments.push_back({a, b});
  }
  return in;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(determinism)

BOOST_AUTO_TEST_CASE(the_same_input_builds_the_same_triangulation) {
  Rng rng(701);
  const Input a = random_input(rng, sized(5000, 500), sized(300, 60));
  const Input b = random_input(rng, sized(3000, 300), 0);
  const Triangulation ta1 = Triangulation::build(a.points, a.segments);
  const Snapshot sa1 = snapshot(ta1, a.segments.size());
  const Triangulation tb1 = Triangulation::build(b.points, b.segments);
  const Snapshot sb1 = snapshot(tb1, 0);
  // Rebuilt from a copy of the input, after the other builds.
  const Input a2 = a;
  const Triangulation ta2 = Triangulation::build(a2.points, a2.segments);
  BOOST_CHECK(ta1.triangles() == ta2.triangles());
  BOOST_CHECK(snapshot(ta2, a.segments.size()) == sa1);
  const Triangulation tb2 = Triangulation::build(b.points, b.segments);
  BOOST_CHECK(tb1.triangles() == tb2.triangles());
  BOOST_CHECK(snapshot(tb2, 0) == sb1);
  // Non-trivial: there is something to compare.
  BOOST_CHECK_GT(sa1.triangles.size(), 100u);
  BOOST_CHECK(sa1.triangles != sb1.triangles);
}

BOOST_AUTO_TEST_CASE(a_two_thread_spatial_sort_builds_the_same_triangulation) {
  // Budget::threads = 2 sorts a large batch on two threads: the same insertion order, so the same
  // vertex ids and triangles as with one thread.
  Rng rng(702);
  const Input a = random_input(rng, sized(80000, 70000), sized(200, 50));
  Budget two;
  two.threads = 2;
  const Triangulation t1 = Triangulation::build(a.points, a.segments);
  const Triangulation t2 = Triangulation::build(a.points, a.segments, nullptr, two);
  BOOST_CHECK(t1.triangles() == t2.triangles());
  BOOST_CHECK(snapshot(t1, a.segments.size()) == snapshot(t2, a.segments.size()));
  BOOST_CHECK_GT(t1.real_triangle_count(), 100000u);
}

BOOST_AUTO_TEST_CASE(the_same_operations_give_the_same_triangulation) {
  // Build, batch and single insertions, segments, splits and removals, twice.
  auto run = [](std::uint64_t seed) {
    Rng rng(seed);
    const Input in = random_input(rng, 400, 40);
    Triangulation t = Triangulation::build(in.points, in.segments);
    std::vector<Point2> extra;
    for (int i = 0; i < 300; ++i) extra.push_back({0.9 * rng.symmetric(), 0.9 * rng.symmetric()});
    std::vector<VertexId> free(extra.size());
    t.insert(extra, free, VertexKind::free);
    for (int i = 0; i < 50; ++i) t.insert({0.9 * rng.symmetric(), 0.9 * rng.symmetric()}, VertexKind::free);
    for (std::size_t k = 0; k < in.segments.size(); k += 3) {
      const auto chain = t.segment_chain(static_cast<SegmentId>(k));
      if (chain.size() >= 2) {
        const CornerId c = t.find_edge(chain[0], chain[1]);
        if (c != no_index) t.split(c, 1, 2);
      }
    }
    for (std::size_t k = 0; k < free.size(); k += 2) {
      try {
        t.remove(free[k]);
      } catch (const gq::Error&) {
        // A free vertex that happens to be on a constrained edge stays; the same in both runs.
      }
    }
    return snapshot(t, in.segments.size());
  };
  const Snapshot first = run(702);
  (void)run(703);
  const Snapshot second = run(702);
  BOOST_CHECK(first.triangles == second.triangles);
  BOOST_CHECK(first.points == second.points);
  BOOST_CHECK(first == second);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::test
