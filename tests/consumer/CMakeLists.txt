# Consumer tests: prove that a downstream project can use gqmesh both ways DESIGN.md promises.
#   consumer_find_package     install this build to a scratch prefix, then build tests/consumer/project
#                             against it with find_package(gqmesh CONFIG), run it, and run the
#                             installed bin/gqmesh; also compile against the installed gqmesh.pc.
#   consumer_add_subdirectory build tests/consumer/project with add_subdirectory(<this source tree>).
set(work ${CMAKE_CURRENT_BINARY_DIR})
set(common -DGQ_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DGQ_BINARY_DIR=${PROJECT_BINARY_DIR}
           -DCONSUMER_SOURCE=${CMAKE_CURRENT_SOURCE_DIR}/project -DCXX=${CMAKE_CXX_COMPILER}
           -DBUILD_TYPE=${CMAKE_BUILD_TYPE})

add_test(NAME consumer_find_package
         COMMAND ${CMAKE_COMMAND} ${common} -DMODE=find_package -DWORK=${work}/find_package
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
add_test(NAME consumer_add_subdirectory
         COMMAND ${CMAKE_COMMAND} ${common} -DMODE=add_subdirectory -DWORK=${work}/add_subdirectory
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(consumer_find_package consumer_add_subdirectory PROPERTIES
                     LABELS "consumer" TIMEOUT 600 RUN_SERIAL TRUE)
