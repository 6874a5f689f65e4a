cmake_minimum_required(VERSION 3.20)
project(gqmesh VERSION 0.1.0 DESCRIPTION "Exact geometric predicates and guaranteed-quality triangular meshing" LANGUAGES CXX)

# Top-level builds get the tools and tests by default; a parent project that adds us with
# add_subdirectory gets only the libraries unless it asks for more.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(GQ_TOP_LEVEL ON)
else()
  set(GQ_TOP_LEVEL OFF)
endif()

option(GQ_BUILD_TOOLS "Build the gqmesh command-line tool" ${GQ_TOP_LEVEL})
option(GQ_BUILD_TESTS "Build the Boost.Test suites and register them with CTest" OFF)
option(GQ_BUILD_FUZZERS "Build the libFuzzer targets (needs clang)" OFF)
option(GQ_BUILD_BENCH "Build the side-by-side benchmarks (CGAL comparators when CGAL is found)" OFF)
option(GQ_WARNINGS_AS_ERRORS "Treat compiler warnings as errors in gqmesh's own targets" OFF)
set(GQ_SANITIZE "" CACHE STRING "Sanitizers for gqmesh's own targets, e.g. address,undefined")
option(GQ_INSTALL "Generate the install rules" ${GQ_TOP_LEVEL})
option(GQ_STAGE_COUNTERS "Count the inline first stage of the kernel's filtered predicates (costs up to 10% on orient2d)" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES AND GQ_TOP_LEVEL)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")
include(GqTargetOptions)
include(GNUInstallDirs)

find_package(GMP REQUIRED)
find_package(MPFR REQUIRED)
find_package(Boost 1.71 REQUIRED)

add_subdirectory(predicates)
add_subdirectory(kernel)
add_subdirectory(mesher)

# The umbrella: link gq::gqmesh to get every layer.
add_library(gq_gqmesh INTERFACE)
add_library(gq::gqmesh ALIAS gq_gqmesh)
set_target_properties(gq_gqmesh PROPERTIES EXPORT_NAME gqmesh)
target_link_libraries(gq_gqmesh INTERFACE gq::predicates gq::kernel gq::mesher)

if(GQ_BUILD_TOOLS)
  add_subdirectory(tools)
endif()

if(GQ_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# Fuzz targets always build as replay programs when the tests are on (CTest runs them over the corpus);
# GQ_BUILD_FUZZERS adds the libFuzzer builds.
if(GQ_BUILD_TESTS OR GQ_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(GQ_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(GQ_INSTALL)
  include(GqInstall)
endif()
