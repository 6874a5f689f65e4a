add_library(gq_predicates
  src/adaptive.cpp
  src/expansion.cpp
  src/exact_gmp.cpp)
add_library(gq::predicates ALIAS gq_predicates)
set_target_properties(gq_predicates PROPERTIES EXPORT_NAME predicates OUTPUT_NAME gq_predicates
                                               POSITION_INDEPENDENT_CODE ON)
target_include_directories(gq_predicates PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(gq_predicates PRIVATE GMP::gmp)
gq_target_options(gq_predicates)
gq_exact_fp(gq_predicates)
