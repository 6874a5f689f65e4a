# Test suites. Each layer has one Boost.Test executable; every test is registered with CTest with a
# label and a timeout. tests/support holds the exact oracles shared with fuzz/.
find_package(Boost 1.71 REQUIRED COMPONENTS unit_test_framework)

add_library(gq_test_support INTERFACE)
target_include_directories(gq_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(gq_test_support INTERFACE GMP::gmpxx)

add_subdirectory(predicates)
add_subdirectory(kernel)
add_subdirectory(mesher)
if(GQ_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
add_subdirectory(consumer)
