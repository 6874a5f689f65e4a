// The certified surface circumcenter on random user expressions: surfaces drawn by
// tests/support/random_expressions.hpp (a closed base surface, scaled, moved, perhaps rotated, with
// small smooth perturbations in sin, cos, exp, log, sqrt, hypot and pow), given to the library as
// text, and checked by the independent MPFR oracle of tests/support/surface_oracle.hpp.
//
//   random_surface_expressions_parse_back
//       the text the generator prints is the function it evaluates: the library's value in doubles
//       is close to the generator's, and its enclosure over a point box contains the generator's
//       MPFR value (250 surfaces, 20 points each)
//   random_expression_surfaces_contain_the_true_center
//       10^5 triangles in each size class 1e-6, 1e-3, 0.05, 0.3 (relative to the surface's size)
//       over the same 250 surfaces: every certified and several_roots answer contains the true
//       center (and certified has no second root, several_roots no nearer one, among sign changes
//       at 64 samples), every no_root answer has no sign change at 64 samples of the range
//
// Statuses are reported, not required: only containment (and no_root) must hold every time. Under
// AddressSanitizer the counts are a tenth.
#define BOOST_TEST_MODULE kernel_surface_random
#include <boost/test/unit_test.hpp>

#include <gq/kernel/error.hpp>
#include <gq/kernel/expression.hpp>
#include <gq/kernel/surface.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "random_expressions.hpp"
#include "surface_oracle.hpp"
#include "test_rng.hpp"

namespace gq::test {
namespace {

using testing::Big;
using testing::RandomSurface;

#if defined(__SANITIZE_ADDRESS__)
constexpr std::size_t count_divisor = 40;
#else
constexpr std::size_t count_divisor = 1;
#endif

constexpr std::size_t surface_count = 250;
constexpr std::size_t triangles_per_surface = 400;  // 10^5 per size class

struct Surfaces {
  std::vector<RandomSurface> random;
  std::vector<std::shared_ptr<const ImplicitSurface>> parsed;
};

// The same surfaces for every size class (generated once; parsing is the library's).
const Surfaces& surfaces() {
  static const Surfaces all = [] {
    Surfaces s;
    Rng rng(6001);
    for (std::size_t i = 0; i < surface_count; ++i) {
      s.random.push_back(testing::random_surface(rng));
      s.parsed.push_back(expression_surface(s.random.back().text));
    }
    return s;
  }();
  return all;
}

struct Tally {
  std::size_t triangles = 0, no_triangle = 0, threw = 0, failures = 0;
  std::size_t by_status[4] = {};
  std::size_t retried = 0;  // decided at more than 53 bits
  int max_precision = 0;
  std::size_t iterations = 0;    // the solver's Newton steps in doubles, summed
  std::vector<double> relative;  // bound / circumradius, certified and several_roots
  double most_used = 0;          // the largest distance to the true center / bound
  double seconds[3] = {};        // generating triangles, solving, checking

  double median() {
    if (relative.empty()) return 0;
    const auto mid = relative.begin() + static_cast<std::ptrdiff_t>(relative.size() / 2);
    std::nth_element(relative.begin(), mid, relative.end());
    return *mid;
  }
  double fraction(std::size_t k) const {
    return triangles == 0 ? 0.0 : static_cast<double>(k) / static_cast<double>(triangles);
  }
};

void run_size_class(double size, std::uint64_t seed) {
  const Surfaces& all = surfaces();
  const auto start = std::chrono::steady_clock::now();
  Tally tally;
  const std::size_t per_surface = triangles_per_surface / count_divisor;
  for (std::size_t i = 0; i < all.random.size(); ++i) {
    const RandomSurface& s = all.random[i];
    Rng rng(seed * 1000003 + i);
    for (std::size_t k = 0; k < per_surface; ++k) {
      auto clock = std::chrono::steady_clock::now();
      auto lap = [&](int phase) {
        const auto now = std::chrono::steady_clock::now();
        tally.seconds[phase] += std::chrono::duration<double>(now - clock).count();
        clock = now;
      };
      const std::optional<Triangle3> t = testing::random_triangle(s, rng, size);
      lap(0);
      if (!t) {
        ++tally.no_triangle;
        continue;
      }
      ++tally.triangles;
      SurfaceCenter c;
      try {
        c = surface_circumcenter(*all.parsed[i], *t);
      } catch (const Error&) {
        ++tally.threw;  // collinear after rounding (or too flat for doubles)
        continue;
      }
      lap(1);
      tally.iterations += static_cast<std::size_t>(c.iterations);
      ++tally.by_status[static_cast<int>(c.status)];
      tally.max_precision = std::max(tally.max_precision, c.precision);
      if (c.precision > 53) ++tally.retried;
      const testing::Verdict v = testing::check_surface_center(s, *t, c, 1.0);
      lap(2);
      if (!v.ok) {
        if (++tally.failures <= 5)
          BOOST_ERROR("size " << size << ", surface " << i << ": " << v.problem << "\n" << testing::describe_case(s, *t, c, 1.0));
        continue;
      }
      if (c.status == CenterStatus::certified || c.status == CenterStatus::several_roots) {
        tally.relative.push_back(v.relative_bound);
        tally.most_used = std::max(tally.most_used, v.used);
      }
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  BOOST_TEST_MESSAGE("size " << size << ": " << tally.triangles << " triangles on " << all.random.size()
                             << " surfaces (" << tally.no_triangle << " not generated), " << tally.threw
                             << " degenerate; certified " << tally.fraction(tally.by_status[0]) << ", no root "
                             << tally.fraction(tally.by_status[1]) << ", several roots "
                             << tally.fraction(tally.by_status[2]) << ", uncertain "
                             << tally.fraction(tally.by_status[3]) << "; median bound / circumradius " << tally.median()
                             << ", largest distance to the true center / bound " << tally.most_used
                             << "; decided above 53 bits " << tally.retried << ", max precision "
                             << tally.max_precision << "; mean solver iterations "
                             << static_cast<double>(tally.iterations) / static_cast<double>(std::max<std::size_t>(tally.triangles, 1))
                             << "; " << seconds << " s (generating " << tally.seconds[0] << ", solving "
                             << tally.seconds[1] << ", checking " << tally.seconds[2] << ")");
  BOOST_TEST(tally.failures == 0u, "size " << size << ": " << tally.failures << " wrong answers");
  // The generator must work (this is about the test, not the solver), and the check must have had
  // something to check.
  BOOST_TEST(tally.triangles * 20 >= 19 * per_surface * all.random.size(), "size " << size);
  BOOST_TEST(tally.relative.size() > 0u, "size " << size);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(random_surface_expressions_parse_back)

BOOST_AUTO_TEST_CASE(library_and_generator_evaluate_the_same_function) {
  const Surfaces& all = surfaces();
  Rng rng(6002);
  std::size_t far = 0, outside = 0, points = 0;
  for (std::size_t i = 0; i < all.random.size(); ++i) {
    const RandomSurface& s = all.random[i];
    const Expression f = Expression::parse(s.text);
    for (int k = 0; k < 20; ++k) {
      // Near the surface and away from it (the base point, moved by up to the surface's size).
      const Point3 b = s.base_point(rng);
      const Point3 p{b.x + s.size * 0.5 * rng.symmetric(), b.y + s.size * 0.5 * rng.symmetric(),
                     b.z + s.size * 0.5 * rng.symmetric()};
      ++points;
      const Big exact = s.at(std::array<testing::Jet<Big, 0>, 3>{{{Big(p.x), {}}, {Big(p.y), {}}, {Big(p.z), {}}}}).v;
      const Interval box = f.value(IntervalBox3{Interval(p.x), Interval(p.y), Interval(p.z)});
      if (!(Big(box.lo()) <= exact && exact <= Big(box.hi()))) {
        if (++outside <= 3)
          BOOST_ERROR("surface " << i << ": the library's enclosure [" << box.lo() << ", " << box.hi()
                                 << "] misses the generator's value " << static_cast<double>(exact) << "\n  F = " << s.text);
      }
      // In doubles the two evaluations differ by rounding only.
      const double mine = s.value(p), theirs = f.value(p);
      const double scale = std::max(1.0, std::fabs(static_cast<double>(exact)));
      if (!(std::fabs(mine - theirs) <= 1e-9 * scale)) {
        if (++far <= 3) BOOST_ERROR("surface " << i << ": " << mine << " here, " << theirs << " in the library\n  F = " << s.text);
      }
    }
  }
  BOOST_TEST_MESSAGE(all.random.size() << " surfaces, " << points << " points: " << outside << " outside the enclosure, "
                                       << far << " far in doubles");
  BOOST_TEST(outside == 0u);
  BOOST_TEST(far == 0u);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(random_expression_surfaces_contain_the_true_center)

BOOST_AUTO_TEST_CASE(size_1e_6) { run_size_class(1e-6, 1); }
BOOST_AUTO_TEST_CASE(size_1e_3) { run_size_class(1e-3, 2); }
BOOST_AUTO_TEST_CASE(size_0_05) { run_size_class(0.05, 3); }
BOOST_AUTO_TEST_CASE(size_0_3) { run_size_class(0.3, 4); }

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::test
