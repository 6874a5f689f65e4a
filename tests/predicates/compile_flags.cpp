// Built into the native-flags executable only: shows that this translation unit, which includes
// <gq/predicates.hpp> and so compiles its inline filters, really does contract a * b + c into a
// fused multiply-add. Without that the "exact under -ffp-contract=fast" run would prove nothing.
#include <boost/test/unit_test.hpp>

namespace {

[[gnu::noinline]] double multiply_add(double a, double b, double c) { return a * b + c; }

}  // namespace

BOOST_AUTO_TEST_SUITE(compiled_with_fma_contraction)

BOOST_AUTO_TEST_CASE(includer_translation_unit_contracts_multiply_add) {
#if defined(__FMA__)
  // (1 + 2^-27)^2 = 1 + 2^-26 + 2^-54 exactly. Rounded first, the product loses the 2^-54 (a quarter
  // ulp) and the sum is 0; fused, the sum is 2^-54.
  volatile double a = 1.0 + 0x1p-27;
  BOOST_TEST(multiply_add(a, a, -(1.0 + 0x1p-26)) == 0x1p-54);
#else
  BOOST_TEST_MESSAGE("this target has no FMA: the native build checks -O3 -ffp-contract=fast only");
  BOOST_TEST(true);
#endif
}

BOOST_AUTO_TEST_SUITE_END()
