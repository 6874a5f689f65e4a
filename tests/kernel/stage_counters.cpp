// The stage counters of <gq/kernel/filtered.hpp>. Built twice: test_kernel_counters links gq::kernel
// as configured (first-stage counting of the predicates-backed wrappers compiled out unless
// GQ_STAGE_COUNTERS=ON), test_kernel_counters_compiled_in links gq::kernel_counted. Each checks the
// counts its build must produce.
#define BOOST_TEST_MODULE gqmesh kernel stage counters
#include <boost/test/unit_test.hpp>

#include <gq/kernel/build_config.hpp>
#include <gq/kernel/exact_point.hpp>
#include <gq/kernel/filtered.hpp>
#include <gq/kernel/number_types.hpp>
#include <gq/kernel/predicates.hpp>

#include <cstdint>

#include "test_rng.hpp"

namespace {

using gq::Point2;

int si(gq::Sign s) { return gq::to_int(s); }

struct Counting {
  Counting() {
    gq::set_stage_counting(true);
    gq::reset_stage_counters();
  }
  ~Counting() { gq::set_stage_counting(false); }
};

}  // namespace

BOOST_AUTO_TEST_SUITE(stage_counters)

BOOST_FIXTURE_TEST_CASE(out_of_line_stages_record_every_call, Counting) {
  const auto& c = gq::counters::orient2d_constructed;
  BOOST_TEST(c.first_stage_counted());
  const gq::ExactPoint2 a(gq::Rational(1) / 3, gq::Rational(1) / 3), b(gq::Rational(2) / 3, gq::Rational(2) / 3);
  const gq::ExactPoint2 m(gq::Rational(1) / 2, gq::Rational(1) / 2);
  const Point2 up{0.5, 1.0};
  BOOST_TEST(si(gq::orientation(a, b, up)) == 1);  // decided by intervals
  BOOST_TEST(si(gq::orientation(a, b, m)) == 0);   // exactly collinear: only rationals can say so
  BOOST_TEST(c.total() == 2u);
  BOOST_TEST(c.decided(1) == 1u);
  BOOST_TEST(c.decided(2) == 1u);
  bool listed = false;
  for (const gq::StageCounters* s : gq::all_stage_counters()) listed = listed || s == &c;
  BOOST_TEST(listed);
  gq::set_stage_counting(false);  // off: calls are not counted
  BOOST_TEST(si(gq::orientation(a, b, m)) == 0);
  BOOST_TEST(c.total() == 2u);
}

BOOST_FIXTURE_TEST_CASE(predicate_wrappers_count_as_built, Counting) {
  // 1000 random triangles (decided by the inline filter) and 10 exactly collinear triples (decided by
  // the exact stages of <gq/predicates.hpp>).
  gq::test::Rng rng(7);
  int decided_by_filter = 0;
  for (int i = 0; i < 1000; ++i) {
    const Point2 a{rng.symmetric(), rng.symmetric()}, b{rng.symmetric(), rng.symmetric()},
        c{rng.symmetric(), rng.symmetric()};
    decided_by_filter += gq::orient2d_filter(a.data(), b.data(), c.data()) != 0;
    (void)gq::orientation(a, b, c);
  }
  for (int i = 0; i < 10; ++i) {
    const double t = i;
    BOOST_TEST(si(gq::orientation(Point2{t, 2 * t + 1}, Point2{t + 1, 2 * t + 3}, Point2{t + 3, 2 * t + 7})) == 0);
  }
  const auto& c = gq::counters::orient2d;
  BOOST_TEST(decided_by_filter > 990);
  BOOST_TEST(c.decided(1) == static_cast<std::uint64_t>(1000 - decided_by_filter + 10));
  BOOST_TEST(c.first_stage_counted() == static_cast<bool>(GQ_STAGE_COUNTERS));
  if (GQ_STAGE_COUNTERS) {
    BOOST_TEST(c.decided(0) == static_cast<std::uint64_t>(decided_by_filter));
    BOOST_TEST(c.total() == 1010u);
  } else {
    BOOST_TEST(c.decided(0) == 0u);  // compiled out: the fast path pays nothing
  }
}

BOOST_AUTO_TEST_SUITE_END()
