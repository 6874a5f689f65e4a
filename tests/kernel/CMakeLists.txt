# The kernel layer's suites, Boost.Test executables:
#   test_kernel_constructions  circumcenters, off-centers, segment crossings and splits
#   test_kernel_predicates     the kernel's predicates, conversions and intervals (kernel_predicates.cpp)
#   test_kernel_counters       the stage counters, against gq::kernel as configured and (a second
#                              executable from the same source) against gq::kernel_counted
#   test_kernel_surfaces       surfaces, expressions and the certified surface circumcenter
#   test_kernel_surface_random the surface circumcenter on random expression surfaces
#                              (tests/support/random_expressions.hpp) against an MPFR oracle
#                              (tests/support/surface_oracle.hpp)
# CTest runs each Boost.Test suite of each executable as its own test, named after the property.

# Boost.Test suites, in the order the sources define them. Keep in step with the
# BOOST_AUTO_TEST_SUITE names there; a name with no suite makes its CTest test fail. A suite is a
# namespace, so none may be named after a function it tests (off_center, split_point, ...).
set(GQ_KERNEL_CONSTRUCTION_SUITES
  circumcenter_2d
  circumradius_2d
  circumcenter_3d
  off_center_points
  segment_intersection
  split_points
  power_of_two_splits
  shell_exponents
  invalid_input_throws)

set(GQ_KERNEL_PREDICATE_SUITES
  kernel_predicates_match_rational_oracle
  segment_classification
  smallest_angle
  constructed_points
  number_conversions_and_intervals)

function(gq_add_kernel_tests target kernel prefix)
  target_link_libraries(${target} PRIVATE ${kernel} gq_test_support Boost::unit_test_framework)
  target_compile_definitions(${target} PRIVATE BOOST_TEST_DYN_LINK)
  gq_target_options(${target})
  foreach(suite IN LISTS ARGN)
    add_test(NAME ${prefix}.${suite} COMMAND ${target} --run_test=${suite} --log_level=message)
    set_tests_properties(${prefix}.${suite} PROPERTIES LABELS "unit;kernel" TIMEOUT 600)
  endforeach()
endfunction()

add_executable(test_kernel_constructions main.cpp circumcenters.cpp off_centers.cpp segments.cpp invalid_input.cpp)
gq_add_kernel_tests(test_kernel_constructions gq::kernel kernel ${GQ_KERNEL_CONSTRUCTION_SUITES})

add_executable(test_kernel_predicates kernel_predicates.cpp)
gq_add_kernel_tests(test_kernel_predicates gq::kernel kernel ${GQ_KERNEL_PREDICATE_SUITES})

add_executable(test_kernel_counters stage_counters.cpp)
gq_add_kernel_tests(test_kernel_counters gq::kernel kernel stage_counters)
add_executable(test_kernel_counters_compiled_in stage_counters.cpp)
gq_add_kernel_tests(test_kernel_counters_compiled_in gq::kernel_counted kernel_counted stage_counters)

add_executable(test_kernel_surfaces surfaces.cpp)
# surfaces.cpp also tests the solvers' internal upward-rounding intervals (kernel/src/detail/upward.hpp),
# which must be compiled as the kernel is: with -frounding-math.
target_include_directories(test_kernel_surfaces PRIVATE ${PROJECT_SOURCE_DIR}/kernel/src)
target_compile_options(test_kernel_surfaces PRIVATE -frounding-math)
gq_add_kernel_tests(test_kernel_surfaces gq::kernel kernel surface_circumcenter_contains_the_true_center
                    surface_circumcenter_statuses surface_incircle_test line_of_centers_bounds expressions)

add_executable(test_kernel_surface_random surface_random.cpp)
gq_add_kernel_tests(test_kernel_surface_random gq::kernel kernel random_surface_expressions_parse_back
                    random_expression_surfaces_contain_the_true_center)

add_executable(test_kernel_patches patches.cpp)
gq_add_kernel_tests(test_kernel_patches gq::kernel kernel patch_circumcenter_contains_the_true_center patch_statuses
                    equidistant_points)
