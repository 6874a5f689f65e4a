# Fuzz targets: one per predicate, and one for the kernel's predicates and constructions, each
# differential against the exact oracles of tests/support; one for the certified surface
# circumcenter on random expression surfaces (fuzz_surface: against the MPFR oracle of
# tests/support/surface_oracle.hpp); one for the constrained Delaunay
# triangulation (fuzz_cdt: validate() after every operation); one for the quality refinement
# (fuzz_refine: gq::refine with a small Steiner budget, then validate(), the input vertices, the angle
# bound checked exactly in GMP rationals, exemptions and the reasons for unrefined triangles); and
# one for the Triangle-format readers of the tools (fuzz_poly_reader, built when the tools are: it
# needs gq_io).
#
# Each target builds two ways:
#   fuzz_<name>_replay  always, with any compiler: replay_main.cpp runs the target over files and
#                       directories; CTest runs it over the checked-in corpus/fuzz_<name>/.
#   fuzz_<name>         with GQ_BUILD_FUZZERS=ON (clang only): libFuzzer with AddressSanitizer and
#                       UndefinedBehaviorSanitizer, linked with a coverage-instrumented copy of the
#                       predicates so that libFuzzer sees their branches. fuzz/campaign runs these.

set(GQ_FUZZ_TARGETS fuzz_orient2d fuzz_incircle fuzz_orient3d fuzz_insphere fuzz_kernel fuzz_surface fuzz_cdt fuzz_refine)
if(TARGET gq_io)
  list(APPEND GQ_FUZZ_TARGETS fuzz_poly_reader)
endif()
# The library each target exercises (the kernel target needs the kernel, which brings the predicates;
# the reader target needs gq_io, which brings the kernel).
set(GQ_FUZZ_LIB_fuzz_kernel kernel)
set(GQ_FUZZ_LIB_fuzz_surface kernel)
set(GQ_FUZZ_LIB_fuzz_cdt mesher)
set(GQ_FUZZ_LIB_fuzz_refine mesher)
set(GQ_FUZZ_LIB_fuzz_poly_reader io)

# The oracle: tests/CMakeLists.txt defines gq_test_support when the tests are on; otherwise the same
# include directory and GMP's C++ interface are attached directly.
function(gq_fuzz_link_oracle target)
  if(TARGET gq_test_support)
    target_link_libraries(${target} PRIVATE gq_test_support)
  else()
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
    target_link_libraries(${target} PRIVATE GMP::gmpxx)
  endif()
endfunction()

# Works with or without GQ_BUILD_TESTS (ctest --test-dir <build>/fuzz in a fuzzers-only build).
enable_testing()

foreach(target IN LISTS GQ_FUZZ_TARGETS)
  add_executable(${target}_replay ${target}.cpp replay_main.cpp)
  if(DEFINED GQ_FUZZ_LIB_${target})
    target_link_libraries(${target}_replay PRIVATE gq::${GQ_FUZZ_LIB_${target}})
  else()
    target_link_libraries(${target}_replay PRIVATE gq::predicates)
  endif()
  gq_fuzz_link_oracle(${target}_replay)
  gq_target_options(${target}_replay)
  add_test(NAME ${target}_replay COMMAND ${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  set_tests_properties(${target}_replay PROPERTIES LABELS "fuzz;replay" TIMEOUT 120)
endforeach()

if(NOT GQ_BUILD_FUZZERS)
  return()
endif()

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR
    "GQ_BUILD_FUZZERS=ON needs clang (libFuzzer, -fsanitize=fuzzer), but the C++ compiler is "
    "${CMAKE_CXX_COMPILER_ID} (${CMAKE_CXX_COMPILER}). Configure a separate build directory with "
    "-DCMAKE_CXX_COMPILER=clang++, or turn GQ_BUILD_FUZZERS off (the replay programs need no clang).")
endif()

include(CheckCXXSourceCompiles)
set(CMAKE_REQUIRED_FLAGS "-fsanitize=fuzzer,address,undefined")
set(CMAKE_REQUIRED_LINK_OPTIONS "-fsanitize=fuzzer,address,undefined")
check_cxx_source_compiles([[
#include <cstddef>
#include <cstdint>
extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }
]] GQ_HAVE_LIBFUZZER)
unset(CMAKE_REQUIRED_FLAGS)
unset(CMAKE_REQUIRED_LINK_OPTIONS)
if(NOT GQ_HAVE_LIBFUZZER)
  message(FATAL_ERROR "GQ_BUILD_FUZZERS=ON: ${CMAKE_CXX_COMPILER} cannot link with "
                      "-fsanitize=fuzzer,address,undefined (is clang's compiler-rt / libFuzzer installed?)")
endif()

set(GQ_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -g)

# A library again, from the same sources and with the same settings, plus coverage instrumentation
# and the sanitizers, so that libFuzzer sees its branches: gq_fuzz_predicates from gq_predicates,
# gq_fuzz_kernel from gq_kernel (linked with gq_fuzz_predicates instead of gq_predicates) and gq_fuzz_io
# from gq_io (linked with gq_fuzz_kernel instead of gq_kernel).
function(gq_fuzz_instrumented_copy original copy)
  get_target_property(dir ${original} SOURCE_DIR)
  get_target_property(sources ${original} SOURCES)
  set(paths "")
  foreach(src IN LISTS sources)
    cmake_path(ABSOLUTE_PATH src BASE_DIRECTORY ${dir} OUTPUT_VARIABLE path)
    list(APPEND paths ${path})
  endforeach()
  add_library(${copy} STATIC ${paths})
  foreach(prop INCLUDE_DIRECTORIES COMPILE_DEFINITIONS COMPILE_OPTIONS)
    get_target_property(value ${original} ${prop})
    if(value)
      set_property(TARGET ${copy} PROPERTY ${prop} ${value})
    endif()
  endforeach()
  get_target_property(links ${original} LINK_LIBRARIES)
  if(links)
    list(TRANSFORM links REPLACE "^gq::predicates$" gq_fuzz_predicates)
    list(TRANSFORM links REPLACE "^gq::kernel$" gq_fuzz_kernel)
    list(TRANSFORM links REPLACE "^gq::mesher$" gq_fuzz_mesher)
    target_link_libraries(${copy} PUBLIC ${links})
  endif()
  get_target_property(interface_includes ${original} INTERFACE_INCLUDE_DIRECTORIES)
  target_include_directories(${copy} PUBLIC ${interface_includes})
  gq_target_options(${copy})
  gq_exact_fp(${copy})
  target_compile_options(${copy} PRIVATE -fsanitize=fuzzer-no-link ${GQ_FUZZ_SANITIZERS})
endfunction()
gq_fuzz_instrumented_copy(gq_predicates gq_fuzz_predicates)
gq_fuzz_instrumented_copy(gq_kernel gq_fuzz_kernel)
gq_fuzz_instrumented_copy(gq_mesher gq_fuzz_mesher)
if(TARGET gq_io)
  find_package(Threads REQUIRED)  # gq_io links Threads::Threads, an imported target local to each directory
  gq_fuzz_instrumented_copy(gq_io gq_fuzz_io)
endif()

foreach(target IN LISTS GQ_FUZZ_TARGETS)
  add_executable(${target} ${target}.cpp)
  if(DEFINED GQ_FUZZ_LIB_${target})
    target_link_libraries(${target} PRIVATE gq_fuzz_${GQ_FUZZ_LIB_${target}})
  else()
    target_link_libraries(${target} PRIVATE gq_fuzz_predicates)
  endif()
  gq_fuzz_link_oracle(${target})
  gq_target_options(${target})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer ${GQ_FUZZ_SANITIZERS})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  # The sanitized libFuzzer build over the same corpus (-runs=0: run the corpus, no fuzzing).
  add_test(NAME ${target}_sanitized COMMAND ${target} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  set_tests_properties(${target}_sanitized PROPERTIES LABELS "fuzz;sanitized" TIMEOUT 300)
endforeach()
