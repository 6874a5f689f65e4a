add_executable(gqmesh gqmesh.cpp predicate_cases.cpp)
target_link_libraries(gqmesh PRIVATE gq::gqmesh)
gq_target_options(gqmesh)
