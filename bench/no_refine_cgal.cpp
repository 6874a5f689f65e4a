// Stand-ins for gq_bench_refine's CGAL side when CGAL is not found: the bench then measures gqmesh
// alone (the CGAL columns read n/a, the size bounds are calibrated with gqmesh).
#include "refine_cgal.hpp"

namespace gqbench::refine {

std::unique_ptr<CgalMesher> make_cgal_mesher(const std::vector<XY>&, const std::vector<Seg>&, const std::vector<XY>&) {
  return nullptr;
}

const char* cgal_version() { return nullptr; }

}  // namespace gqbench::refine
