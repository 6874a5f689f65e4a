// The predicate layer's Boost.Test executable. The same sources build twice (see CMakeLists.txt):
// with the project's flags, and with -O3 -march=native -ffp-contract=fast, so that the inline filters
// of <gq/predicates.hpp> are also checked as compiled with FMA contraction in the includer's TU.
#define BOOST_TEST_MODULE predicates
#include <boost/test/unit_test.hpp>
