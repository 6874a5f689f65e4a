# The kernel layer's suites, two Boost.Test executables:
#   test_kernel_constructions  circumcenters, off-centers, segment crossings and splits
#   test_kernel_predicates     the kernel's predicates, conversions and intervals (kernel_predicates.cpp)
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

function(gq_add_kernel_tests target)
  target_link_libraries(${target} PRIVATE gq::kernel gq_test_support Boost::unit_test_framework)
  target_compile_definitions(${target} PRIVATE BOOST_TEST_DYN_LINK)
  gq_target_options(${target})
  foreach(suite IN LISTS ARGN)
    add_test(NAME kernel.${suite} COMMAND ${target} --run_test=${suite} --log_level=message)
    set_tests_properties(kernel.${suite} PROPERTIES LABELS "unit;kernel" TIMEOUT 600)
  endforeach()
endfunction()

add_executable(test_kernel_constructions main.cpp circumcenters.cpp off_centers.cpp segments.cpp invalid_input.cpp)
gq_add_kernel_tests(test_kernel_constructions ${GQ_KERNEL_CONSTRUCTION_SUITES})

add_executable(test_kernel_predicates kernel_predicates.cpp)
gq_add_kernel_tests(test_kernel_predicates ${GQ_KERNEL_PREDICATE_SUITES})
