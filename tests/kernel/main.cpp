// The kernel layer's Boost.Test executable for constructions (circumcenters, off-centers, segment
// crossings and splits). CTest runs each suite as its own test; see CMakeLists.txt.
#define BOOST_TEST_MODULE kernel_constructions
#include <boost/test/unit_test.hpp>

#include <gq/kernel/filtered.hpp>

// Some suites check which stage decided (StageCounters): counting is off by default, so turn it on.
struct CountStages {
  CountStages() { gq::set_stage_counting(true); }
};
BOOST_TEST_GLOBAL_FIXTURE(CountStages);
