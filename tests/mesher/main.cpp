// The mesher layer's Boost.Test executable for the constrained Delaunay triangulation
// gq::Triangulation. CTest runs each suite as its own test; see CMakeLists.txt.
#define BOOST_TEST_MODULE mesher_cdt
#include <boost/test/unit_test.hpp>

#include <cstdio>

#include "mesher_oracle.hpp"

// Reports the largest distance seen between a segment chain's vertex and its input segment.
struct ReportChainDeviation {
  ReportChainDeviation() = default;
  ReportChainDeviation(const ReportChainDeviation&) = delete;
  ReportChainDeviation& operator=(const ReportChainDeviation&) = delete;
  ~ReportChainDeviation() {
    const auto& d = gq::test::ChainDeviation::global();
    if (d.where.empty()) return;
    std::printf("largest chain vertex deviation from its input segment: %.3g ulps (%.3g absolute) in %s\n",
                d.max_ulps, d.max_absolute, d.where.c_str());
  }
};
BOOST_TEST_GLOBAL_FIXTURE(ReportChainDeviation);
