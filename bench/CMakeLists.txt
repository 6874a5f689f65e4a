# Side-by-side benchmarks. CGAL (header-only, libcgal-dev) is a bench-only dependency: when it is not
# found the comparators are replaced by stubs and the bench measures gqmesh against the plain floor.
#
#   cmake -S . -B build-bench -DCMAKE_BUILD_TYPE=Release -DGQ_BUILD_BENCH=ON
#   cmake --build build-bench --target gq_bench_predicates
#   build-bench/bench/gq_bench_predicates
#   cmake --build build-bench --target gq_bench_cdt gq_cgal_triangulate_node gqmesh   (CGAL only)
#   build-bench/bench/gq_bench_cdt; bench/cli_bench.sh
#   cmake --build build-bench --target gq_bench_surface_mesh
#   build-bench/bench/gq_bench_surface_mesh [--quick] [--reps 3] [--case torus/10k]
#
# See docs/performance.md for the results.

add_executable(gq_bench_predicates
  predicates_bench.cpp
  cases.cpp
  gq_loops.cpp
  plain.cpp
  filter_stats.cpp)
gq_target_options(gq_bench_predicates)
target_link_libraries(gq_bench_predicates PRIVATE gq::predicates)

# The floor is the scalar cost of one call: keep the compiler from vectorising the plain loops across
# calls (a mesher calls one predicate at a time), which it cannot do for the other two anyway.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  set_source_files_properties(plain.cpp PROPERTIES COMPILE_OPTIONS "-fno-tree-vectorize;-fno-tree-slp-vectorize")
endif()

find_package(CGAL QUIET)
if(CGAL_FOUND)
  message(STATUS "gqmesh bench: CGAL ${CGAL_VERSION} found, building the CGAL comparators")
  # A library of its own so that CGAL's compile options (-frounding-math) stay out of the gqmesh and
  # plain loops.
  add_library(gq_bench_cgal STATIC cgal_comparators.cpp)
  gq_target_options(gq_bench_cgal)
  target_link_libraries(gq_bench_cgal PRIVATE CGAL::CGAL)
  target_link_libraries(gq_bench_predicates PRIVATE gq_bench_cgal)

  # gq_bench_cdt: gq::Triangulation::build against CGAL's Delaunay and constrained Delaunay
  # triangulations. It exists only with CGAL (there is nothing to compare with otherwise); the CGAL
  # side is a library of its own for CGAL's flags, the gqmesh side is built with the project's.
  add_library(gq_bench_cdt_cgal STATIC cdt_cgal.cpp)
  gq_target_options(gq_bench_cdt_cgal)
  # CGAL's GMP setup finds the project's FindGMP (first on CMAKE_MODULE_PATH), which sets only the
  # imported targets, so CGAL's own link line lacks libgmp: name GMP and MPFR here.
  target_link_libraries(gq_bench_cdt_cgal PRIVATE CGAL::CGAL GMP::gmpxx MPFR::mpfr)
  add_executable(gq_bench_cdt cdt_bench.cpp)
  gq_target_options(gq_bench_cdt)
  target_link_libraries(gq_bench_cdt PRIVATE gq::mesher GMP::gmpxx MPFR::mpfr gq_bench_cdt_cgal)

  # The file-to-file peer of `gqmesh FILE.node` for bench/cli_bench.sh: CGAL's Delaunay
  # triangulation of a Triangle .node file, written as .1.node / .1.ele.
  add_executable(gq_cgal_triangulate_node cgal_triangulate_node.cpp)
  gq_target_options(gq_cgal_triangulate_node)
  target_link_libraries(gq_cgal_triangulate_node PRIVATE CGAL::CGAL GMP::gmpxx MPFR::mpfr)
else()
  message(STATUS "gqmesh bench: CGAL not found, the CGAL comparators are not built")
  target_sources(gq_bench_predicates PRIVATE no_cgal.cpp)
endif()

# gq_bench_refine: gq::refine (Chew's Algorithm A) against CGAL's 2D mesher (Delaunay_mesher_2).
# Built with or without CGAL: without it, no_refine_cgal.cpp stands in and the bench measures
# gqmesh alone (the CGAL columns read n/a). The CGAL side is a library of its own for CGAL's flags.
#   cmake --build build-bench --target gq_bench_refine
#   build-bench/bench/gq_bench_refine [--target-triangles 1000000] [--reps 3]
add_executable(gq_bench_refine refine_bench.cpp)
gq_target_options(gq_bench_refine)
target_link_libraries(gq_bench_refine PRIVATE gq::mesher)
if(CGAL_FOUND)
  add_library(gq_bench_refine_cgal STATIC refine_cgal.cpp)
  gq_target_options(gq_bench_refine_cgal)
  target_link_libraries(gq_bench_refine_cgal PRIVATE CGAL::CGAL GMP::gmpxx MPFR::mpfr)
  target_link_libraries(gq_bench_refine PRIVATE gq_bench_refine_cgal)
else()
  target_sources(gq_bench_refine PRIVATE no_refine_cgal.cpp)
endif()

# With the tests on, a short run doubles as a cross-check: the exit status is 1 if gqmesh and CGAL
# disagree on any sign (both claim exactness, so one of them would have a bug).
if(GQ_BUILD_TESTS)
  add_test(NAME bench.predicates.agreement COMMAND gq_bench_predicates --n 1024 --reps 1 --budget 0)
  set_tests_properties(bench.predicates.agreement PROPERTIES LABELS "bench" TIMEOUT 300)
endif()

# The kernel's filtered wrapper against the bare predicate (the kernel as configured), and its stage
# counters (the copy with every stage counted).
add_executable(gq_bench_kernel kernel_bench.cpp cases.cpp)
gq_target_options(gq_bench_kernel)
target_link_libraries(gq_bench_kernel PRIVATE gq::kernel)
target_compile_definitions(gq_bench_kernel PRIVATE GQ_BENCH_STAGE_COUNTERS=0)
# Both timed loops start on a 64-byte boundary, so neither gains or loses from where the linker put it.
target_compile_options(gq_bench_kernel PRIVATE $<$<CXX_COMPILER_ID:GNU,Clang>:-falign-loops=64>)
add_executable(gq_bench_stage_counters kernel_bench.cpp cases.cpp)
gq_target_options(gq_bench_stage_counters)
target_link_libraries(gq_bench_stage_counters PRIVATE gq::kernel_counted)
target_compile_definitions(gq_bench_stage_counters PRIVATE GQ_BENCH_STAGE_COUNTERS=1)

# gq_bench_surface: the certified surface circumcenter (gq::surface_circumcenter on implicit surfaces
# and parametric patches) against plain double Newton on the same random triangles.
#   cmake --build build-bench --target gq_bench_surface
#   build-bench/bench/gq_bench_surface [--count 100000] [--reps 3] [--case NAME]
add_executable(gq_bench_surface bench_surface.cpp)
gq_target_options(gq_bench_surface)
target_link_libraries(gq_bench_surface PRIVATE gq::kernel)

# gq_bench_surface_mesh: gqmesh's curved-surface mesher (initial_surface_mesh + refine_surface,
# Chew's Algorithm B) against CGAL's Surface_mesher (make_surface_mesh on an Implicit_surface_3) on
# the sphere, a torus and a genus-2 surface, at about 10k and 200k triangles. Built with or without
# CGAL: without it, no_surface_mesh_cgal.cpp stands in and the bench measures gqmesh alone (the
# CGAL columns read n/a). The CGAL side is a library of its own for CGAL's flags.
#   cmake --build build-bench --target gq_bench_surface_mesh
#   build-bench/bench/gq_bench_surface_mesh [--quick] [--reps 3] [--case sphere|torus|genus2|NAME/10k|NAME/200k]
#       [--distance h10|inf] [--size H] [--cell C] [--budget N] [--cgal-error E] [--time-limit S] [--impl gq|cgal]
# Each run is in a child process (fork), killed if it hangs; about 3 minutes in all (--quick: seconds).
add_executable(gq_bench_surface_mesh surface_mesh_bench.cpp)
gq_target_options(gq_bench_surface_mesh)
target_link_libraries(gq_bench_surface_mesh PRIVATE gq::mesher)
if(CGAL_FOUND)
  add_library(gq_bench_surface_mesh_cgal STATIC surface_mesh_cgal.cpp)
  gq_target_options(gq_bench_surface_mesh_cgal)
  target_link_libraries(gq_bench_surface_mesh_cgal PRIVATE CGAL::CGAL GMP::gmpxx MPFR::mpfr)
  target_link_libraries(gq_bench_surface_mesh PRIVATE gq_bench_surface_mesh_cgal)
else()
  target_sources(gq_bench_surface_mesh PRIVATE no_surface_mesh_cgal.cpp)
endif()
