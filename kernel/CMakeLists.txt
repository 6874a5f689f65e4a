set(GQ_KERNEL_SOURCES src/kernel.cpp src/number_types.cpp src/predicates.cpp src/exact_point.cpp src/constructions.cpp
                      src/surface.cpp src/expression.cpp src/big_interval.cpp src/patch.cpp)

# gq/kernel/build_config.hpp for a kernel library built with first-stage counting on (1) or off (0),
# in DIR/include.
function(gq_kernel_build_config dir counting)
  set(GQ_STAGE_COUNTERS_VALUE ${counting})
  configure_file(config/build_config.hpp.in "${dir}/include/gq/kernel/build_config.hpp" @ONLY)
endfunction()

# One kernel library from the shared sources, with its own build_config.hpp.
function(gq_add_kernel_library target counting)
  set(config_dir "${CMAKE_CURRENT_BINARY_DIR}/${target}")
  gq_kernel_build_config("${config_dir}" ${counting})
  add_library(${target} ${ARGN} ${GQ_KERNEL_SOURCES})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${config_dir}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # The kernel's number types (Boost.Multiprecision over GMP and MPFR) are part of its public face.
  target_link_libraries(${target} PUBLIC gq::predicates Boost::headers GMP::gmpxx MPFR::mpfr)
  set_target_properties(${target} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  gq_target_options(${target})
  gq_exact_fp(${target})
  # The certified surface solvers switch the rounding mode upward for their fast path
  # (src/detail/upward.hpp): no floating-point operation may be folded or moved across the switch.
  # -fno-math-errno: sqrt is one instruction (the kernel never reads errno; results are unchanged).
  target_compile_options(${target} PRIVATE -frounding-math -fno-math-errno)
endfunction()

if(GQ_STAGE_COUNTERS)
  set(GQ_KERNEL_COUNTING 1)
else()
  set(GQ_KERNEL_COUNTING 0)
endif()
gq_add_kernel_library(gq_kernel ${GQ_KERNEL_COUNTING})
add_library(gq::kernel ALIAS gq_kernel)
set_target_properties(gq_kernel PROPERTIES EXPORT_NAME kernel OUTPUT_NAME gq_kernel)
set(GQ_KERNEL_CONFIG_INCLUDE "${CMAKE_CURRENT_BINARY_DIR}/gq_kernel/include" PARENT_SCOPE)

# A second copy with every stage counted, for the benchmarks' stage-counter table and the tests of
# the counters; never installed. (The same sources, so a distinct library, not an ODR clash: a
# program links one or the other.)
if((GQ_BUILD_TESTS OR GQ_BUILD_BENCH) AND NOT GQ_STAGE_COUNTERS)
  gq_add_kernel_library(gq_kernel_counted 1 STATIC EXCLUDE_FROM_ALL)
  add_library(gq::kernel_counted ALIAS gq_kernel_counted)
elseif(GQ_BUILD_TESTS OR GQ_BUILD_BENCH)
  add_library(gq::kernel_counted ALIAS gq_kernel)
endif()
