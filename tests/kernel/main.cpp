// The kernel layer's Boost.Test executable for constructions (circumcenters, off-centers, segment
// crossings and splits). CTest runs each suite as its own test; see CMakeLists.txt.
#define BOOST_TEST_MODULE kernel_constructions
#include <boost/test/unit_test.hpp>
