add_subdirectory(io)
add_executable(gqmesh gqmesh.cpp predicate_cases.cpp triangulate.cpp)
target_link_libraries(gqmesh PRIVATE gq::gqmesh gq_io)
gq_target_options(gqmesh)
