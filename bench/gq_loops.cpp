// gqmesh's predicates, compiled as an ordinary includer of <gq/predicates.hpp> would compile them.
#include <gq/predicates.hpp>

#include "kernels.hpp"

namespace gqbench {

std::int64_t run_gq(Pred p, const double* d, std::size_t n) {
  switch (p) {
    case Pred::orient2d:
      return run_loop(p, d, n, [](const double* c) { return gq::orient2d(c, c + 2, c + 4); });
    case Pred::incircle:
      return run_loop(p, d, n, [](const double* c) { return gq::incircle(c, c + 2, c + 4, c + 6); });
    case Pred::orient3d:
      return run_loop(p, d, n, [](const double* c) { return gq::orient3d(c, c + 3, c + 6, c + 9); });
    case Pred::insphere:
      return run_loop(p, d, n, [](const double* c) { return gq::insphere(c, c + 3, c + 6, c + 9, c + 12); });
  }
  return 0;
}

void signs_gq(Pred p, const double* d, std::size_t n, std::int8_t* out) {
  switch (p) {
    case Pred::orient2d:
      return run_signs(p, d, n, out, [](const double* c) { return gq::orient2d(c, c + 2, c + 4); });
    case Pred::incircle:
      return run_signs(p, d, n, out, [](const double* c) { return gq::incircle(c, c + 2, c + 4, c + 6); });
    case Pred::orient3d:
      return run_signs(p, d, n, out, [](const double* c) { return gq::orient3d(c, c + 3, c + 6, c + 9); });
    case Pred::insphere:
      return run_signs(p, d, n, out,
                       [](const double* c) { return gq::insphere(c, c + 3, c + 6, c + 9, c + 12); });
  }
}

std::int64_t run_gq_exact(Pred p, const double* d, std::size_t n) {
  using namespace gq::detail;
  switch (p) {
    case Pred::orient2d: return run_loop(p, d, n, [](const double* c) { return orient2d_exact(c, c + 2, c + 4); });
    case Pred::incircle:
      return run_loop(p, d, n, [](const double* c) { return incircle_exact(c, c + 2, c + 4, c + 6); });
    case Pred::orient3d:
      return run_loop(p, d, n, [](const double* c) { return orient3d_exact(c, c + 3, c + 6, c + 9); });
    case Pred::insphere:
      return run_loop(p, d, n, [](const double* c) { return insphere_exact(c, c + 3, c + 6, c + 9, c + 12); });
  }
  return 0;
}

}  // namespace gqbench
