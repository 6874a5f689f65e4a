add_library(gq_kernel src/kernel.cpp src/number_types.cpp src/predicates.cpp src/exact_point.cpp src/constructions.cpp)
add_library(gq::kernel ALIAS gq_kernel)
set_target_properties(gq_kernel PROPERTIES EXPORT_NAME kernel OUTPUT_NAME gq_kernel POSITION_INDEPENDENT_CODE ON)
target_include_directories(gq_kernel PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# The kernel's number types (Boost.Multiprecision over GMP and MPFR) are part of its public face.
target_link_libraries(gq_kernel PUBLIC gq::predicates Boost::headers GMP::gmpxx MPFR::mpfr)
gq_target_options(gq_kernel)
gq_exact_fp(gq_kernel)
