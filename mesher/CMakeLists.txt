add_library(gq_mesher
  src/mesher.cpp
  src/triangulation.cpp
  src/spatial_sort.cpp
  src/segments.cpp
  src/remove.cpp
  src/rounding.cpp
  src/travel.cpp
  src/validate.cpp
  src/domain.cpp
  src/surface_refine.cpp
  src/refine.cpp
  src/surface_initial.cpp)
add_library(gq::mesher ALIAS gq_mesher)
set_target_properties(gq_mesher PROPERTIES EXPORT_NAME mesher OUTPUT_NAME gq_mesher POSITION_INDEPENDENT_CODE ON)
target_include_directories(gq_mesher PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
find_package(Threads REQUIRED)
target_link_libraries(gq_mesher PUBLIC gq::kernel PRIVATE Threads::Threads)
gq_target_options(gq_mesher)
target_compile_definitions(gq_mesher PRIVATE GQ_VERSION_STRING="${PROJECT_VERSION}")
