# The predicate layer's suites. The same test sources build into two executables:
#   test_predicates         the project's flags (what every user gets by default);
#   test_predicates_native  -O3 -march=native (-ffp-contract=fast where the compiler has it), so the
#                           inline filters of <gq/predicates.hpp>, compiled in these translation units,
#                           are checked under FMA contraction too.
# CTest runs each Boost.Test suite of each executable as its own test, named after the property.
include(CheckCXXCompilerFlag)

set(GQ_PREDICATE_TEST_SOURCES main.cpp oracle_agreement.cpp invariance.cpp conventions.cpp)

# Boost.Test suites, in the order the sources define them. Keep in step with the
# BOOST_AUTO_TEST_SUITE names there; a name with no suite makes its CTest test fail.
set(GQ_PREDICATE_SUITES
  exact_on_random_input
  exact_near_degeneracy
  exact_on_degenerate_lattices
  exact_at_extreme_scales
  exact_on_mixed_magnitudes
  sign_follows_permutation_parity
  invariant_under_power_of_two_scaling
  invariant_under_exact_translation
  documented_sign_conventions
  nonfinite_input_gives_zero)

function(gq_add_predicate_tests target prefix labels)
  target_link_libraries(${target} PRIVATE gq::predicates gq_test_support Boost::unit_test_framework)
  target_compile_definitions(${target} PRIVATE BOOST_TEST_DYN_LINK)
  gq_target_options(${target})
  foreach(suite IN LISTS ARGN)
    add_test(NAME ${prefix}.${suite} COMMAND ${target} --run_test=${suite} --log_level=message)
    set_tests_properties(${prefix}.${suite} PROPERTIES LABELS "${labels}" TIMEOUT 600)
  endforeach()
endfunction()

add_executable(test_predicates ${GQ_PREDICATE_TEST_SOURCES})
gq_add_predicate_tests(test_predicates predicates "unit;predicates" ${GQ_PREDICATE_SUITES})

add_executable(test_predicates_native ${GQ_PREDICATE_TEST_SOURCES} compile_flags.cpp)
target_compile_options(test_predicates_native PRIVATE -O3)
check_cxx_compiler_flag(-march=native GQ_CXX_HAS_MARCH_NATIVE)
if(GQ_CXX_HAS_MARCH_NATIVE)
  target_compile_options(test_predicates_native PRIVATE -march=native)
endif()
check_cxx_compiler_flag(-ffp-contract=fast GQ_CXX_HAS_FP_CONTRACT_FAST)
if(GQ_CXX_HAS_FP_CONTRACT_FAST)
  target_compile_options(test_predicates_native PRIVATE -ffp-contract=fast)
endif()
gq_add_predicate_tests(test_predicates_native predicates_native "unit;predicates;compiler_flags"
                       ${GQ_PREDICATE_SUITES} compiled_with_fma_contraction)

# The header refuses value-changing floating-point modes at compile time, with a clear message.
# -fsyntax-only: nothing is built, only the preprocessor and the parser run.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set(probe ${CMAKE_CURRENT_SOURCE_DIR}/fast_math_probe.cpp)
  set(probe_flags -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR}/predicates/include)
  add_test(NAME predicates.header_compiles_with_default_flags
           COMMAND ${CMAKE_CXX_COMPILER} ${probe_flags} ${probe})
  add_test(NAME predicates.header_rejects_fast_math
           COMMAND ${CMAKE_CXX_COMPILER} ${probe_flags} -ffast-math ${probe})
  add_test(NAME predicates.header_rejects_ofast
           COMMAND ${CMAKE_CXX_COMPILER} ${probe_flags} -Ofast ${probe})
  add_test(NAME predicates.header_rejects_finite_math_only
           COMMAND ${CMAKE_CXX_COMPILER} ${probe_flags} -ffinite-math-only ${probe})
  # An #error always fails the compilation; the expression checks it is the library's message.
  set_tests_properties(predicates.header_rejects_fast_math predicates.header_rejects_ofast PROPERTIES
                       PASS_REGULAR_EXPRESSION "cannot be compiled with -ffast-math")
  set_tests_properties(predicates.header_rejects_finite_math_only PROPERTIES
                       PASS_REGULAR_EXPRESSION "cannot be compiled with -ffinite-math-only")
  set_tests_properties(predicates.header_compiles_with_default_flags predicates.header_rejects_fast_math
                       predicates.header_rejects_ofast predicates.header_rejects_finite_math_only
                       PROPERTIES LABELS "unit;predicates;compiler_flags" TIMEOUT 120)
endif()
