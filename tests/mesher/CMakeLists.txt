# The mesher layer's suites: one Boost.Test executable for the constrained Delaunay triangulation
# gq::Triangulation (Build, Insert, Delete, Split, Travel and validate()), checked against an exact
# oracle in GMP rationals that shares no code with the library (support/exact_oracle.hpp and
# mesher_oracle.hpp here). CTest runs each Boost.Test suite as its own test, named after the
# property it checks.

# Boost.Test suites, in the order the sources define them. Keep in step with the
# BOOST_AUTO_TEST_SUITE names there; a name with no suite makes its CTest test fail.
set(GQ_MESHER_CDT_SUITES
  delaunay_properties
  insertion_api
  segment_constraints
  delete_vertices
  split_edges
  travel_sight_lines
  determinism)

add_executable(test_mesher_cdt
  main.cpp
  delaunay_properties.cpp
  insertion_api.cpp
  segment_constraints.cpp
  delete_vertices.cpp
  split_edges.cpp
  travel_sight_lines.cpp
  determinism.cpp)
target_link_libraries(test_mesher_cdt PRIVATE gq::mesher gq_test_support Boost::unit_test_framework)
target_compile_definitions(test_mesher_cdt PRIVATE BOOST_TEST_DYN_LINK)
gq_target_options(test_mesher_cdt)
# Refinement (Chew's Algorithm A).
set(GQ_MESHER_REFINE_SUITES refine_quality refine_size_and_budget)
add_executable(test_mesher_refine main.cpp refine_quality.cpp)
target_link_libraries(test_mesher_refine PRIVATE gq::mesher gq_test_support Boost::unit_test_framework)
target_compile_definitions(test_mesher_refine PRIVATE BOOST_TEST_DYN_LINK)
gq_target_options(test_mesher_refine)
foreach(suite IN LISTS GQ_MESHER_REFINE_SUITES)
  add_test(NAME mesher.${suite} COMMAND test_mesher_refine --run_test=${suite} --log_level=message)
  set_tests_properties(mesher.${suite} PROPERTIES LABELS "unit;mesher" TIMEOUT 600)
endforeach()

# Curved surfaces (Chew's Algorithm B): the initial triangulation of an implicit surface, and the
# independent checkers of a surface mesh (support/surface_mesh_checks.hpp) on hand-built meshes, and
# refine_surface checked by them.
set(GQ_MESHER_SURFACE_SUITES surface_initial surface_mesh_checks surface_refine)
add_executable(test_mesher_surface main.cpp surface_initial_test.cpp surface_mesh_checks_test.cpp surface_refine_test.cpp)
target_link_libraries(test_mesher_surface PRIVATE gq::mesher gq_test_support Boost::unit_test_framework)
target_compile_definitions(test_mesher_surface PRIVATE BOOST_TEST_DYN_LINK)
gq_target_options(test_mesher_surface)
foreach(suite IN LISTS GQ_MESHER_SURFACE_SUITES)
  add_test(NAME mesher.${suite} COMMAND test_mesher_surface --run_test=${suite} --log_level=message)
  set_tests_properties(mesher.${suite} PROPERTIES LABELS "unit;mesher" TIMEOUT 600)
endforeach()

foreach(suite IN LISTS GQ_MESHER_CDT_SUITES)
  add_test(NAME mesher.${suite} COMMAND test_mesher_cdt --run_test=${suite} --log_level=message)
  set_tests_properties(mesher.${suite} PROPERTIES LABELS "unit;mesher" TIMEOUT 600)
endforeach()
