// Every construction refuses what it cannot construct: non-finite coordinates (NaN, +-Inf, in
// every position) and degenerate input (collinear triangles, exactly, including nearly-equal
// points at subnormal and huge scales; degenerate segments where a length is needed).
#include "construction_oracles.hpp"

#include <functional>

namespace gq::test {
namespace {

const double nan = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();
const double non_finite[] = {nan, inf, -inf};

// Calls f with each coordinate of the 2n doubles replaced in turn by each non-finite value.
template <std::size_t N>
void each_non_finite(const std::array<double, N>& base, const std::function<void(const std::array<double, N>&)>& f) {
  for (std::size_t i = 0; i < N; ++i)
    for (const double v : non_finite) {
      std::array<double, N> x = base;
      x[i] = v;
      f(x);
    }
}

Triangle2 tri(const std::array<double, 6>& x) { return {{x[0], x[1]}, {x[2], x[3]}, {x[4], x[5]}}; }
Triangle3 tri3(const std::array<double, 9>& x) { return {{x[0], x[1], x[2]}, {x[3], x[4], x[5]}, {x[6], x[7], x[8]}}; }
Segment2 seg(const double* x) { return {{x[0], x[1]}, {x[2], x[3]}}; }

}  // namespace

BOOST_AUTO_TEST_SUITE(invalid_input_throws)

BOOST_AUTO_TEST_CASE(non_finite_coordinates_throw) {
  const AngleBound bound(30.0);
  long calls = 0;
  each_non_finite<6>({0, 0, 1, 0, 0, 1}, [&](const std::array<double, 6>& x) {
    BOOST_CHECK_THROW(circumcenter(tri(x)), Error);
    BOOST_CHECK_THROW(circumcenter_exact(tri(x)), Error);
    BOOST_CHECK_THROW(circumradius(tri(x)), Error);
    BOOST_CHECK_THROW(off_center(tri(x), bound), Error);
    ++calls;
  });
  each_non_finite<9>({0, 0, 0, 1, 0, 0, 0, 1, 0}, [&](const std::array<double, 9>& x) {
    BOOST_CHECK_THROW(circumcenter(tri3(x)), Error);
    BOOST_CHECK_THROW(circumradius(tri3(x)), Error);
    ++calls;
  });
  each_non_finite<8>({0, 0, 2, 2, 0, 2, 2, 0}, [&](const std::array<double, 8>& x) {
    BOOST_CHECK_THROW(intersection_exact(seg(x.data()), seg(x.data() + 4)), Error);
    BOOST_CHECK_THROW(intersection(seg(x.data()), seg(x.data() + 4)), Error);
    ++calls;
  });
  each_non_finite<4>({0, 0, 3, 1}, [&](const std::array<double, 4>& x) {
    BOOST_CHECK_THROW(split_point(seg(x.data()), 1, 2), Error);
    BOOST_CHECK_THROW(split_point_exact(seg(x.data()), 1, 3), Error);
    BOOST_CHECK_THROW(split_at_power_of_two(seg(x.data()), 0), Error);
    BOOST_CHECK_THROW(shell_exponent(seg(x.data())), Error);
    ++calls;
  });
  BOOST_TEST(calls == 3 * (6 + 9 + 8 + 4));
}

BOOST_AUTO_TEST_CASE(collinear_triangles_throw) {
  const double d = std::numeric_limits<double>::denorm_min(), big = 0x1p1000;
  const Triangle2 cases[] = {
      {{0, 0}, {1, 1}, {2, 2}},                      // on a line
      {{0, 0}, {2, 2}, {1, 1}},                      // the middle vertex last
      {{0.1, 0.1}, {0.7, 0.7}, {-3.3, -3.3}},        // on y = x, whatever the rounding
      {{1, 2}, {1, 2}, {3, 5}},                      // a repeated vertex
      {{1, 2}, {1, 2}, {1, 2}},                      // a point
      {{0, 0}, {d, d}, {1, 1}},                      // subnormal offset along the line
      {{0, 0}, {d, 0}, {2 * d, 0}},                  // subnormal extent
      {{-big, -big}, {big, big}, {3 * big, 3 * big}},  // huge
      {{0x1p40, 1}, {0x1p40 + 1, 1}, {0x1p40 + 2, 1}}};  // far from the origin
  const AngleBound bound(25.0);
  for (const Triangle2& t : cases) {
    BOOST_CHECK_THROW(circumcenter(t), Error);
    BOOST_CHECK_THROW(circumcenter_exact(t), Error);
    BOOST_CHECK_THROW(circumradius(t), Error);
    BOOST_CHECK_THROW(off_center(t, bound), Error);
  }
  // One ulp off the line is not degenerate.
  const Triangle2 nudged{{0, 0}, {1, 1}, {2, std::nextafter(2.0, 3.0)}};
  BOOST_CHECK_NO_THROW(circumcenter(nudged));
  BOOST_CHECK_NO_THROW(circumcenter_exact(nudged));
  BOOST_CHECK_NO_THROW(circumradius(nudged));
  BOOST_CHECK_NO_THROW(off_center(nudged, bound));
  const Triangle3 cases3[] = {{{0, 0, 0}, {1, 2, 3}, {2, 4, 6}},
                              {{1, 1, 1}, {1, 1, 1}, {5, 0, 2}},
                              {{0, 0, 0}, {d, d, d}, {1, 1, 1}},
                              {{big, 0, -big}, {2 * big, 0, -2 * big}, {-big, 0, big}}};
  for (const Triangle3& t : cases3) {
    BOOST_CHECK_THROW(circumcenter(t), Error);
    BOOST_CHECK_THROW(circumradius(t), Error);
  }
  // Collinear in every projection but one: not degenerate.
  const Triangle3 skew{{0, 0, 0}, {1, 1, 1}, {2, 2, std::nextafter(2.0, 3.0)}};
  BOOST_CHECK_NO_THROW(circumcenter(skew));
  BOOST_CHECK_NO_THROW(circumradius(skew));
}

BOOST_AUTO_TEST_CASE(degenerate_segments_throw_where_a_length_is_needed) {
  const Segment2 point{{1, 2}, {1, 2}};
  BOOST_CHECK_THROW(split_at_power_of_two(point, -10), Error);
  BOOST_CHECK_THROW(shell_exponent(point), Error);
  BOOST_CHECK_NO_THROW(split_point(point, 1, 2));
  // The messages say what went wrong.
  try {
    circumcenter(Triangle2{{0, 0}, {1, 1}, {2, 2}});
    BOOST_ERROR("no exception");
  } catch (const Error& e) {
    BOOST_TEST(std::string(e.what()).find("degenerate") != std::string::npos);
  }
  try {
    split_at_power_of_two({{0, 0}, {1, 0}}, 0);
    BOOST_ERROR("no exception");
  } catch (const Error& e) {
    BOOST_TEST(std::string(e.what()).find("2^0") != std::string::npos);
  }
}

// Results beyond the double range throw rather than return infinities.
BOOST_AUTO_TEST_CASE(results_beyond_the_double_range_throw) {
  const double m = std::numeric_limits<double>::max();
  // A flat triangle spanning the range: its circumcenter is far beyond DBL_MAX.
  const Triangle2 flat{{-m, 0}, {m, 0}, {0, 0x1p900}};
  BOOST_CHECK_THROW(circumcenter(flat), Error);
  BOOST_CHECK_THROW(circumradius(flat), Error);
  BOOST_CHECK_NO_THROW(circumcenter_exact(flat));
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::test
