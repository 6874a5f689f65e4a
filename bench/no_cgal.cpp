// Stand-ins for the CGAL comparators when CGAL is not found: the bench then measures gqmesh against
// the plain floor only.
#include "kernels.hpp"

namespace gqbench {

std::unique_ptr<CgalCases> make_cgal_cases(Pred, const double*, std::size_t) { return nullptr; }

const char* cgal_version() { return nullptr; }

}  // namespace gqbench
