# The file-format layer of the CLI (gq_io): readers and writers of Triangle's formats, the exchange
# formats, atomic output. One Boost.Test executable; CTest runs each suite as its own test. Keep the
# list in step with the BOOST_AUTO_TEST_SUITE names in the sources.
set(GQ_IO_SUITES
  node_reader
  poly_reader
  mesh_readers
  hostile_input
  triangle_writers
  round_trips
  exchange_formats
  writer_contracts
  atomic_writes
  surface_writers)

add_executable(test_io main.cpp readers.cpp hostile_input.cpp writers.cpp surface_writers.cpp)
target_link_libraries(test_io PRIVATE gq::io gq_test_support Boost::unit_test_framework)
target_compile_definitions(test_io PRIVATE BOOST_TEST_DYN_LINK)
gq_target_options(test_io)
foreach(suite IN LISTS GQ_IO_SUITES)
  add_test(NAME io.${suite} COMMAND test_io --run_test=${suite} --log_level=message)
  set_tests_properties(io.${suite} PROPERTIES LABELS "unit;io" TIMEOUT 120)
endforeach()

# Read and write speed of large files (not a CTest test: timings depend on the machine's load).
#   io_speed [DIR]   writes and reads a 1,000,000-vertex .node and a 2,000,000-triangle .ele in DIR
add_executable(io_speed io_speed.cpp)
target_link_libraries(io_speed PRIVATE gq::io)
gq_target_options(io_speed)
