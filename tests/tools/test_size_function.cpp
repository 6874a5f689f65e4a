// The size functions of `gqmesh -u SPEC`: expressions evaluated against the same formula written in
// C++, operator precedence and associativity, every function, malformed expressions refused with the
// position; background meshes interpolated linearly (exact at the vertices, the mean at a centroid,
// the nearest vertex's size outside), and bad background files refused.
#include <boost/test/unit_test.hpp>

#include <gq/kernel/error.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "size_function.hpp"

namespace {

using gq::Point2;
using gq::tools::make_size_function;

BOOST_AUTO_TEST_SUITE(size_functions)

BOOST_AUTO_TEST_CASE(expressions_evaluate_as_written) {
  const Point2 pts[] = {{0, 0}, {0.25, -3}, {2, 0.5}, {-1.5, 7}};
  for (const Point2& p : pts) {
    const double x = p.x, y = p.y;
    BOOST_TEST(make_size_function("0.01 + 0.1 * hypot(x - 0.5, y - 0.5)")(p) == 0.01 + 0.1 * std::hypot(x - 0.5, y - 0.5));
    BOOST_TEST(make_size_function("2^3^2")(p) == 512.0);  // right-associative
    BOOST_TEST(make_size_function("-2^2")(p) == -4.0);    // the power binds tighter than the sign
    BOOST_TEST(make_size_function("2^-1")(p) == 0.5);
    BOOST_TEST(make_size_function("1 - 2 - 3")(p) == -4.0);
    BOOST_TEST(make_size_function("8 / 4 / 2")(p) == 1.0);
    BOOST_TEST(make_size_function("(x+1)*(y-2)")(p) == (x + 1) * (y - 2));
    BOOST_TEST(make_size_function("sqrt(abs(x)) + exp(y/10) + log(2 + x*x) + sin(x) + cos(y) + tan(0.1*x)")(p) ==
               std::sqrt(std::fabs(x)) + std::exp(y / 10) + std::log(2 + x * x) + std::sin(x) + std::cos(y) + std::tan(0.1 * x));
    BOOST_TEST(make_size_function("min(x, y) + max(x, y) + pow(2, x) + floor(y) + ceil(x)")(p) ==
               std::fmin(x, y) + std::fmax(x, y) + std::pow(2, x) + std::floor(y) + std::ceil(x));
    BOOST_TEST(make_size_function("pi * e")(p) == 3.141592653589793 * 2.718281828459045);
    BOOST_TEST(make_size_function("1.5e-3")(p) == 1.5e-3);
  }
}

BOOST_AUTO_TEST_CASE(malformed_expressions_are_refused_with_their_position) {
  for (const char* bad : {"", "1 +", "(x", "x)", "foo(x)", "min(x)", "sqrt x", "2 ** 3", "x y", "1..2", "@"}) {
    BOOST_TEST_CONTEXT(bad) {
      try {
        (void)make_size_function(bad);
        BOOST_ERROR("accepted");
      } catch (const gq::InputError& e) {
        BOOST_TEST(std::string(e.what()).find("position") != std::string::npos);
      }
    }
  }
}

BOOST_AUTO_TEST_CASE(background_meshes_interpolate_linearly) {
  const auto dir = std::filesystem::temp_directory_path() / "gq_size_function_test";
  std::filesystem::create_directories(dir);
  const std::string node = (dir / "bg.node").string();
  {
    std::ofstream f(node);
    f << "# sizes at the corners of a square\n4 2 1 0\n1 0 0 1\n2 2 0 3\n3 2 2 5\n4 0 2 3\n";
  }
  const auto h = make_size_function(node);
  BOOST_TEST(h({0, 0}) == 1.0);
  BOOST_TEST(h({2, 2}) == 5.0);
  // The field 1 + x + y is linear, so every triangulation of the square interpolates it exactly.
  for (const Point2 p : {Point2{1, 1}, Point2{0.5, 1.5}, Point2{1.75, 0.25}, Point2{0.3, 0.3}})
    BOOST_TEST(std::fabs(h(p) - (1 + p.x + p.y)) < 1e-12);
  BOOST_TEST(h({10, 10}) == 5.0);   // outside: the nearest vertex
  BOOST_TEST(h({-5, 0.1}) == 1.0);
  // No attribute, a size that is not positive, a missing file.
  {
    std::ofstream f(dir / "noattr.node");
    f << "3 2 0 0\n1 0 0\n2 1 0\n3 0 1\n";
  }
  BOOST_CHECK_THROW(make_size_function((dir / "noattr.node").string()), gq::InputError);
  {
    std::ofstream f(dir / "zero.node");
    f << "3 2 1 0\n1 0 0 1\n2 1 0 0\n3 0 1 1\n";
  }
  try {
    (void)make_size_function((dir / "zero.node").string());
    BOOST_ERROR("a zero size was accepted");
  } catch (const gq::InputError& e) {
    BOOST_TEST(std::string(e.what()).find(":3:") != std::string::npos);  // the file's line
  }
  BOOST_CHECK_THROW(make_size_function((dir / "missing.node").string()), gq::InputError);
  std::filesystem::remove_all(dir);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace
