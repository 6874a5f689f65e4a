// Stand-ins for gq_bench_surface_mesh's CGAL side when CGAL is not found: the bench then measures
// gqmesh alone (the CGAL columns read n/a).
#include "surface_mesh_cgal.hpp"

namespace gqbench::surface_mesh {

CgalRun cgal_surface_mesh(const CgalParams&, bool) {
  CgalRun r;
  r.error = "built without CGAL";
  return r;
}

const char* cgal_version() { return nullptr; }

}  // namespace gqbench::surface_mesh
