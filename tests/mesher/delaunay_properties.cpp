// Delaunay triangulations of point sets (Build without segments), checked exactly: validate(), and
// against the rational oracle every triangle counterclockwise, no point inside a circumcircle
// (brute force up to 400 points, per edge above), 2n - 2 - h triangles, the triangles' boundary the
// convex hull and their areas summing to its area. Inputs: random, integer grids (cocircular
// quadruples everywhere), exactly cocircular lattice points, near-circles, collinear runs, clusters,
// huge, tiny and subnormal coordinates, coordinates far from the origin, duplicates.
#include "mesher_oracle.hpp"

#include <numbers>

namespace gq::test {
namespace {

Triangulation build_points(const std::vector<Point2>& pts, BuildReport* report = nullptr) {
  return Triangulation::build(pts, {}, report);
}

// Exact checks; brute force for small inputs, per edge beyond.
void check_points(const std::vector<Point2>& pts, const std::string& what) {
  const Triangulation t = build_points(pts);
  ExactCheckOptions opt;
  opt.brute_force_delaunay = pts.size() <= 400;
  check_delaunay_exact(t, pts, what, opt);
  for (std::size_t i = 0; i < pts.size(); ++i)
    if (!(t.point(t.input_vertex(i)) == pts[i])) {
      BOOST_ERROR(what << ": input_vertex(" << i << ") is not at the input point");
      break;
    }
}

std::vector<Point2> random_points(Rng& rng, std::size_t n, double scale = 1.0, Point2 offset = {}) {
  std::vector<Point2> p(n);
  for (auto& x : p) x = {offset.x + scale * rng.symmetric(), offset.y + scale * rng.symmetric()};
  return p;
}

// Integer points on x^2 + y^2 = r^2.
std::vector<Point2> lattice_circle(std::int64_t r, double cx = 0.0, double cy = 0.0) {
  std::vector<Point2> p;
  for (std::int64_t x = -r; x <= r; ++x) {
    const std::int64_t y2 = r * r - x * x;
    const auto y = static_cast<std::int64_t>(std::llround(std::sqrt(static_cast<double>(y2))));
    for (const std::int64_t yy : {y - 1, y, y + 1})
      if (yy >= 0 && yy * yy == y2) {
        p.push_back({cx + static_cast<double>(x), cy + static_cast<double>(yy)});
        if (yy != 0) p.push_back({cx + static_cast<double>(x), cy - static_cast<double>(yy)});
      }
  }
  return distinct_points(p);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(delaunay_properties)

BOOST_AUTO_TEST_CASE(the_exact_oracle_matches_the_rational_definitions) {
  // The tests' filtered orientation and in-circle (mesher_oracle.hpp) against the textbook
  // determinants in mpq_class, on random, degenerate (grid, cocircular) and extreme inputs.
  Rng rng(100);
  auto pick = [&](int mode) -> Point2 {
    switch (mode) {
      case 0: return {rng.symmetric(), rng.symmetric()};
      case 1: return {static_cast<double>(rng.small(-3, 3)), static_cast<double>(rng.small(-3, 3))};
      case 2: return {1e300 * rng.symmetric(), 0x1p-1074 * rng.small(-5, 5)};
      case 3: return {0x1p-1070 * rng.small(-4, 4), 0x1p-1070 * rng.small(-4, 4)};
      case 4: return {1e9 + rng.small(0, 3) * 0x1p-23, -1e9 + rng.small(0, 3) * 0x1p-23};
      default: return {1.7e308 * rng.symmetric(), -1.7e308 * rng.unit()};
    }
  };
  std::size_t zeros = 0;
  for (int i = 0; i < 20000; ++i) {
    const int mode = i % 6, mix = rng.small(0, 5);
    const Point2 a = pick(mode), b = pick(mode), c = pick(i % 7 == 0 ? mix : mode), d = pick(mode);
    const int o = gq::testing::oracle_orient2d(a.data(), b.data(), c.data());
    const int r = gq::testing::oracle_incircle(a.data(), b.data(), c.data(), d.data());
    zeros += o == 0;
    if (q_orient(a, b, c) != o || z_orient(a, b, c) != o)
      BOOST_ERROR("orientation oracle differs for " << describe(a) << describe(b) << describe(c));
    if (q_incircle(a, b, c, d) != r || z_incircle(a, b, c, d) != r)
      BOOST_ERROR("in-circle oracle differs for " << describe(a) << describe(b) << describe(c) << describe(d));
  }
  BOOST_CHECK_GT(zeros, 100u);  // the degenerate modes produced degenerate cases
}

BOOST_AUTO_TEST_CASE(random_uniform_points_are_delaunay_exactly) {
  Rng rng(101);
  for (const std::size_t n : {3u, 4u, 5u, 6u, 8u, 16u, 50u, 128u, 400u})
    for (int rep = 0; rep < 3; ++rep) check_points(random_points(rng, n), "random n=" + std::to_string(n));
  const std::size_t big = sized(20000, 2000);
  check_points(random_points(rng, big), "random n=" + std::to_string(big));
}

BOOST_AUTO_TEST_CASE(integer_grids_with_cocircular_quadruples_and_collinear_rows) {
  for (int k = 2; k <= 20; ++k) {
    std::vector<Point2> p;
    for (int i = 0; i < k; ++i)
      for (int j = 0; j < k; ++j) p.push_back({static_cast<double>(i), static_cast<double>(j)});
    check_points(p, "grid " + std::to_string(k) + "x" + std::to_string(k));
  }
  // Rectangular grids, random subsets of a grid, and a grid in shuffled order.
  Rng rng(102);
  for (int rep = 0; rep < 6; ++rep) {
    std::vector<Point2> p;
    const int w = rng.small(1, 30), h = rng.small(2, 12);
    for (int i = 0; i < w; ++i)
      for (int j = 0; j < h; ++j)
        if (rep < 2 || rng.unit() < 0.6) p.push_back({static_cast<double>(i), static_cast<double>(j)});
    check_points(p, "grid subset " + std::to_string(w) + "x" + std::to_string(h));
  }
  const int side = static_cast<int>(std::sqrt(static_cast<double>(sized(20000, 2000))));
  std::vector<Point2> p;
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) p.push_back({static_cast<double>(i) * 0.25, static_cast<double>(j) * 0.25});
  check_points(p, "grid " + std::to_string(side) + "^2 step 1/4");
}

BOOST_AUTO_TEST_CASE(exactly_cocircular_lattice_points) {
  for (const std::int64_t r : {5, 25, 65, 325, 1105}) {
    const std::vector<Point2> p = lattice_circle(r);
    BOOST_TEST_MESSAGE("x^2 + y^2 = " << r << "^2: " << p.size() << " lattice points");
    check_points(p, "circle R=" + std::to_string(r));
    // With the center: a fan of n triangles (2(n + 1) - 2 - n).
    std::vector<Point2> c = p;
    c.push_back({0.0, 0.0});
    check_points(c, "circle R=" + std::to_string(r) + " with center");
    // Off the origin (the circle through integer points shifted by an exact offset).
    check_points(lattice_circle(r, 1000.5, -77.25), "circle R=" + std::to_string(r) + " shifted");
  }
  // Concentric lattice circles and a second circle crossing the first.
  std::vector<Point2> p = lattice_circle(25);
  for (const auto& x : lattice_circle(65)) p.push_back(x);
  for (const auto& x : lattice_circle(5)) p.push_back(x);
  for (const auto& x : lattice_circle(25, 25.0, 0.0)) p.push_back(x);
  check_points(p, "concentric and crossing lattice circles");
}

BOOST_AUTO_TEST_CASE(doubles_near_a_circle) {
  Rng rng(103);
  for (const double r : {1.0, 1e-3, 1e6, 3.0e15}) {
    for (const std::size_t n : {16u, 100u, 256u}) {
      std::vector<Point2> p;
      for (std::size_t k = 0; k < n; ++k) {
        const double a = 2.0 * std::numbers::pi * static_cast<double>(k) / static_cast<double>(n);
        p.push_back({r * std::cos(a), r * std::sin(a)});
      }
      check_points(p, "regular " + std::to_string(n) + "-gon r=" + std::to_string(r));
      std::vector<Point2> s;
      for (std::size_t k = 0; k < n; ++k) {
        const double a = 2.0 * std::numbers::pi * rng.unit();
        s.push_back({r * std::cos(a) + 0.5, r * std::sin(a) - 0.25});
      }
      s.push_back({0.5, -0.25});
      check_points(s, "random angles on circle r=" + std::to_string(r));
    }
  }
}

BOOST_AUTO_TEST_CASE(collinear_runs) {
  // All points collinear but one, the one in several positions.
  for (const Point2 apex : {Point2{50.0, 1.0}, Point2{-3.0, 0.5}, Point2{99.0, -7.0}, Point2{1e-9, 1e-12}}) {
    std::vector<Point2> p;
    for (int i = 0; i < 100; ++i) p.push_back({static_cast<double>(i), 0.0});
    p.push_back(apex);
    check_points(p, "collinear but one, apex " + describe(apex));
    // The same on a slanted line y = 2x + 1 (exact in doubles), the apex inserted first.
    std::vector<Point2> s{apex};
    for (int i = 0; i < 100; ++i) s.push_back({static_cast<double>(i), 2.0 * i + 1.0});
    check_points(s, "slanted collinear but one, apex first " + describe(apex));
  }
  // Long collinear lines inside a random cloud: y = x/2 + 1/4 at multiples of 1/64, and a vertical.
  Rng rng(104);
  for (int rep = 0; rep < 4; ++rep) {
    std::vector<Point2> p = random_points(rng, 150);
    for (int i = -64; i <= 64; ++i) {
      const double x = i / 64.0;
      p.push_back({x, 0.5 * x + 0.25});
      if (rep % 2 == 1) p.push_back({0.375, x});
    }
    check_points(p, "collinear lines in a cloud " + std::to_string(rep));
  }
  // Collinear points along the hull boundary (they are hull points for the formula).
  std::vector<Point2> p;
  for (int i = 0; i <= 40; ++i) {
    p.push_back({static_cast<double>(i), 0.0});
    p.push_back({static_cast<double>(i), 40.0});
    p.push_back({0.0, static_cast<double>(i)});
    p.push_back({40.0, static_cast<double>(i)});
  }
  Rng r2(105);
  for (int i = 0; i < 100; ++i) p.push_back({20.0 + 19.0 * r2.symmetric(), 20.0 + 19.0 * r2.symmetric()});
  check_points(p, "square boundary with collinear sides");
}

BOOST_AUTO_TEST_CASE(all_collinear_input_has_no_triangles) {
  for (const std::size_t n : {2u, 3u, 10u, 200u}) {
    std::vector<Point2> p;
    for (std::size_t i = 0; i < n; ++i) p.push_back({3.0 * static_cast<double>(i) - 7.0, -1.5 * static_cast<double>(i)});
    // Shuffle deterministically and add duplicates.
    Rng rng(106);
    for (std::size_t i = n - 1; i > 0; --i) std::swap(p[i], p[static_cast<std::size_t>(rng.integer(0, static_cast<std::int64_t>(i)))]);
    p.push_back(p[0]);
    Triangulation t = build_points(p);
    check_delaunay_exact(t, p, "collinear n=" + std::to_string(n));
    BOOST_CHECK_EQUAL(t.real_triangle_count(), 0u);
    BOOST_CHECK(t.triangles().empty());
    BOOST_CHECK_EQUAL(t.live_vertex_count(), n);
    BOOST_CHECK_EQUAL(t.input_vertex(n), t.input_vertex(0));
    BOOST_CHECK_THROW(t.insert_segment(t.input_vertex(0), t.input_vertex(1), 0), gq::Error);
    const SegmentList segs{{0, 1}};
    BOOST_CHECK_THROW((void)Triangulation::build(p, segs), gq::InputError);
    // One point off the line makes it a triangulation of all of them.
    const Point2 off{0.5, 10.0};
    t.insert(off);
    p.push_back(off);
    check_delaunay_exact(t, p, "collinear n=" + std::to_string(n) + " plus one");
  }
}

BOOST_AUTO_TEST_CASE(tiny_inputs) {
  for (const std::vector<Point2>& p : {std::vector<Point2>{}, std::vector<Point2>{{1.0, 2.0}},
                                       std::vector<Point2>{{1.0, 2.0}, {1.0, 2.0}},
                                       std::vector<Point2>{{0.0, 0.0}, {1.0, 0.0}, {0.0, 1.0}},
                                       std::vector<Point2>{{0.0, 0.0}, {0.0, 1.0}, {1.0, 0.0}}}) {
    const Triangulation t = build_points(p);
    check_delaunay_exact(t, p, "tiny n=" + std::to_string(p.size()));
  }
}

BOOST_AUTO_TEST_CASE(tight_gaussian_clusters) {
  Rng rng(107);
  for (const double sigma : {1e-3, 1e-9, 1e-14}) {
    std::vector<Point2> p;
    for (int c = 0; c < 8; ++c) {
      const Point2 center{rng.symmetric(), rng.symmetric()};
      for (int i = 0; i < 45; ++i) {
        const double u1 = 1.0 - rng.unit(), u2 = rng.unit();
        const double rad = sigma * std::sqrt(-2.0 * std::log(u1));
        p.push_back({center.x + rad * std::cos(2 * std::numbers::pi * u2), center.y + rad * std::sin(2 * std::numbers::pi * u2)});
      }
    }
    check_points(p, "clusters sigma=" + std::to_string(sigma));
  }
  // One big cluster inside a sparse cloud, larger.
  std::vector<Point2> p = random_points(rng, sized(4000, 400));
  for (std::size_t i = 0; i < sized(6000, 600); ++i) {
    const double u1 = 1.0 - rng.unit(), u2 = rng.unit();
    const double rad = 1e-10 * std::sqrt(-2.0 * std::log(u1));
    p.push_back({0.1 + rad * std::cos(2 * std::numbers::pi * u2), 0.2 + rad * std::sin(2 * std::numbers::pi * u2)});
  }
  check_points(p, "cluster in a cloud");
}

BOOST_AUTO_TEST_CASE(huge_coordinates) {
  Rng rng(108);
  for (const double scale : {1e300, 0x1p1000, 1.7e308}) {
    check_points(random_points(rng, 300, scale), "random at scale " + std::to_string(std::log10(scale)));
    // A grid at this scale (exact multiples of a power of two, cocircular quadruples).
    std::vector<Point2> g;
    const double step = std::ldexp(1.0, std::ilogb(scale) - 5);
    for (int i = -8; i <= 8; ++i)
      for (int j = -8; j <= 8; ++j) g.push_back({step * i, step * j});
    check_points(g, "grid at scale " + std::to_string(std::log10(scale)));
  }
  // The four extreme corners and the origin.
  const double m = std::numeric_limits<double>::max();
  check_points({{m, m}, {-m, m}, {-m, -m}, {m, -m}, {0.0, 0.0}, {m, 0.0}, {0.0, -m}}, "extreme corners");
}

BOOST_AUTO_TEST_CASE(tiny_and_subnormal_coordinates) {
  Rng rng(109);
  check_points(random_points(rng, 300, 1e-300), "random at scale 1e-300");
  check_points(random_points(rng, 300, 0x1p-1000), "random at scale 2^-1000");
  // Subnormals: multiples of 2^-1070 (a grid of 2^-1070 steps: cocircular) and random multiples
  // of 2^-1074.
  std::vector<Point2> g;
  for (int i = -6; i <= 6; ++i)
    for (int j = -6; j <= 6; ++j) g.push_back({0x1p-1070 * i, 0x1p-1070 * j});
  check_points(g, "subnormal grid 2^-1070");
  std::vector<Point2> s;
  for (int i = 0; i < 300; ++i)
    s.push_back({0x1p-1074 * static_cast<double>(rng.integer(-1 << 20, 1 << 20)),
                 0x1p-1074 * static_cast<double>(rng.integer(-1 << 20, 1 << 20))});
  check_points(s, "random subnormals");
  // Subnormals and normal points mixed.
  std::vector<Point2> mix = s;
  mix.push_back({1.0, 1.0});
  mix.push_back({-1.0, 1e-300});
  check_points(mix, "subnormals with normal points");
}

BOOST_AUTO_TEST_CASE(coordinates_far_from_the_origin) {
  Rng rng(110);
  // 1e9 plus offsets below 1e-3: the doubles there are 2^-23 apart, so offsets are quantised and
  // many points are collinear or cocircular.
  std::vector<Point2> p;
  for (int i = 0; i < 400; ++i) p.push_back({1e9 + 1e-3 * rng.unit(), 1e9 + 1e-3 * rng.unit()});
  check_points(p, "1e9 + small offsets");
  // 2^52 plus integer offsets: an integer lattice where the spacing is one ulp.
  std::vector<Point2> g;
  for (int i = 0; i < 400; ++i)
    g.push_back({0x1p52 + static_cast<double>(rng.integer(0, 60)), 0x1p52 + static_cast<double>(rng.integer(0, 60))});
  check_points(g, "2^52 + integer offsets");
  std::vector<Point2> h;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) h.push_back({-0x1p53 + 2.0 * i, 0x1p60 + 256.0 * j});
  check_points(h, "grid of ulps at 2^53 and 2^60");
  const std::size_t big = sized(20000, 2000);
  std::vector<Point2> b;
  for (std::size_t i = 0; i < big; ++i) b.push_back({1e9 + 1e-3 * rng.unit(), -1e9 + 1e-3 * rng.unit()});
  check_points(b, "1e9 + small offsets, n=" + std::to_string(big));
}

BOOST_AUTO_TEST_CASE(exact_duplicates_are_merged) {
  Rng rng(111);
  std::vector<Point2> base = random_points(rng, 120);
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) base.push_back({static_cast<double>(i), static_cast<double>(j)});
  std::vector<Point2> p = base;
  std::vector<std::size_t> first;  // p[base.size() + k] duplicates p[first[k]]
  for (int k = 0; k < 200; ++k) {
    const auto i = static_cast<std::size_t>(rng.integer(0, static_cast<std::int64_t>(p.size() - 1)));
    first.push_back(i);
    p.push_back(p[i]);
  }
  // Signed zero: -0.0 equals 0.0.
  p.push_back({-0.0, 0.0});
  p.push_back({0.0, -0.0});
  BuildReport rep;
  const Triangulation t = build_points(p, &rep);
  check_delaunay_exact(t, p, "duplicates");
  const std::size_t distinct = distinct_points(p).size();
  BOOST_CHECK_EQUAL(t.live_vertex_count(), distinct);
  BOOST_CHECK_EQUAL(rep.duplicate_vertices, p.size() - distinct);
  for (std::size_t k = 0; k < first.size(); ++k)
    BOOST_CHECK_EQUAL(t.input_vertex(base.size() + k), t.input_vertex(first[k]));
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j : {std::size_t{0}, i / 2})
      if (p[i] == p[j]) BOOST_CHECK_EQUAL(t.input_vertex(i), t.input_vertex(j));
  // The grid point (0, 0) is base[120].
  BOOST_CHECK_EQUAL(t.input_vertex(p.size() - 1), t.input_vertex(120));
  BOOST_CHECK_EQUAL(t.input_vertex(p.size() - 2), t.input_vertex(120));
  BOOST_CHECK(!rep.warnings.empty());
  // Every point duplicated many times, nothing else.
  std::vector<Point2> same(50, Point2{0.25, -0.5});
  const Triangulation one = build_points(same);
  BOOST_CHECK_EQUAL(one.live_vertex_count(), 1u);
  BOOST_CHECK_EQUAL(one.input_vertex(49), one.input_vertex(0));
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::test
