# Fuzz targets: one per predicate, differential against the GMP oracle of tests/support.
#
# Each target builds two ways:
#   fuzz_<name>_replay  always, with any compiler: replay_main.cpp runs the target over files and
#                       directories; CTest runs it over the checked-in corpus/fuzz_<name>/.
#   fuzz_<name>         with GQ_BUILD_FUZZERS=ON (clang only): libFuzzer with AddressSanitizer and
#                       UndefinedBehaviorSanitizer, linked with a coverage-instrumented copy of the
#                       predicates so that libFuzzer sees their branches. fuzz/campaign runs these.

set(GQ_FUZZ_TARGETS fuzz_orient2d fuzz_incircle fuzz_orient3d fuzz_insphere)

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
  target_link_libraries(${target}_replay PRIVATE gq::predicates)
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

# The predicates again, from the same sources and with the same settings as gq_predicates, plus
# coverage instrumentation and the sanitizers.
get_target_property(pred_dir gq_predicates SOURCE_DIR)
get_target_property(pred_sources gq_predicates SOURCES)
set(pred_paths "")
foreach(src IN LISTS pred_sources)
  cmake_path(ABSOLUTE_PATH src BASE_DIRECTORY ${pred_dir} OUTPUT_VARIABLE path)
  list(APPEND pred_paths ${path})
endforeach()
add_library(gq_fuzz_predicates STATIC ${pred_paths})
foreach(prop INCLUDE_DIRECTORIES COMPILE_DEFINITIONS COMPILE_OPTIONS)
  get_target_property(value gq_predicates ${prop})
  if(value)
    set_property(TARGET gq_fuzz_predicates PROPERTY ${prop} ${value})
  endif()
endforeach()
get_target_property(pred_links gq_predicates LINK_LIBRARIES)
if(pred_links)
  target_link_libraries(gq_fuzz_predicates PRIVATE ${pred_links})
endif()
get_target_property(pred_interface_includes gq_predicates INTERFACE_INCLUDE_DIRECTORIES)
target_include_directories(gq_fuzz_predicates PUBLIC ${pred_interface_includes})
gq_target_options(gq_fuzz_predicates)
gq_exact_fp(gq_fuzz_predicates)
target_compile_options(gq_fuzz_predicates PRIVATE -fsanitize=fuzzer-no-link ${GQ_FUZZ_SANITIZERS})

foreach(target IN LISTS GQ_FUZZ_TARGETS)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE gq_fuzz_predicates)
  gq_fuzz_link_oracle(${target})
  gq_target_options(${target})
  target_compile_options(${target} PRIVATE -fsanitize=fuzzer ${GQ_FUZZ_SANITIZERS})
  target_link_options(${target} PRIVATE -fsanitize=fuzzer,address,undefined)
  # The sanitized libFuzzer build over the same corpus (-runs=0: run the corpus, no fuzzing).
  add_test(NAME ${target}_sanitized COMMAND ${target} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  set_tests_properties(${target}_sanitized PROPERTIES LABELS "fuzz;sanitized" TIMEOUT 300)
endforeach()
