# A downstream project, as a user would write it. CONSUMER_MODE picks how it finds gqmesh.
cmake_minimum_required(VERSION 3.20)
project(gqmesh_consumer LANGUAGES CXX)

if(CONSUMER_MODE STREQUAL "add_subdirectory")
  add_subdirectory(${GQ_SOURCE_DIR} gqmesh)
  if(TARGET gqmesh OR TARGET gq_test_support)
    message(FATAL_ERROR "add_subdirectory should give only the libraries, not tools or tests")
  endif()
else()
  find_package(gqmesh 0.1 CONFIG REQUIRED)
endif()

foreach(t gq::predicates gq::kernel gq::mesher gq::gqmesh)
  if(NOT TARGET ${t})
    message(FATAL_ERROR "${t} is not defined")
  endif()
endforeach()

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE gq::gqmesh)
