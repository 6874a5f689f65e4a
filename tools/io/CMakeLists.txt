# gq_io: the file formats of the gqmesh command line (Triangle's .node/.poly/.ele/.edge/.neigh readers
# and writers; SVG, VTK, Gmsh MSH and OBJ writers; OBJ, PLY, VTK, MSH and OFF writers of surface meshes). A
# static library of the tools, not installed.
add_library(gq_io STATIC
  src/files.cpp
  src/mesh_data.cpp
  src/text_scan.cpp
  src/triangle_readers.cpp
  src/triangle_writers.cpp
  src/exchange_writers.cpp
  src/surface_writers.cpp)
add_library(gq::io ALIAS gq_io)
target_include_directories(gq_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
find_package(Threads REQUIRED)
# gq::mesher for gq::SurfaceMesh (a header-only type) in the surface writers' interface.
target_link_libraries(gq_io PUBLIC gq::kernel gq::mesher PRIVATE Threads::Threads)
gq_target_options(gq_io)
