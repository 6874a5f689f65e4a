// CGAL comparators: Exact_predicates_inexact_constructions_kernel (semi-static filter, interval
// arithmetic, then exact arithmetic). Built only when CGAL is found; compiled with the flags CGAL's
// CMake target asks for (-frounding-math), which is why it is a library of its own.
//
// Sign conventions, mapped to gqmesh's (Shewchuk's):
//   CGAL::orientation(p,q,r)                  == gq::orient2d(p,q,r)   (LEFT_TURN = POSITIVE = ccw)
//   CGAL::side_of_oriented_circle(p,q,r,t)    == gq::incircle(p,q,r,t) (ON_POSITIVE_SIDE = inside for ccw)
//   CGAL::orientation(p,q,r,s)                == -gq::orient3d(p,q,r,s)
//       CGAL: sign of det[q-p, r-p, s-p], POSITIVE when s is on the side from which p,q,r appear
//       counterclockwise; Shewchuk: positive when d is on the side from which they appear clockwise.
//   CGAL::side_of_oriented_sphere(p,q,r,s,t)  == -gq::insphere(p,q,r,s,t)
//       both are "inside" for positively oriented p,q,r,s in their own orientation convention, and
//       the orientations are opposite.
// The agreement counts of the bench check these relations on every case.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/version.h>

#include <vector>

#include "kernels.hpp"

namespace gqbench {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P2 = K::Point_2;
using P3 = K::Point_3;

template <int Np, class Point, class Functor, int Mul>
class Impl final : public CgalCases {
 public:
  Impl(const double* d, std::size_t n, Functor f) : f_(f), n_(n) {
    constexpr int dim = std::is_same_v<Point, P2> ? 2 : 3;
    pts_.reserve(n * Np);
    for (std::size_t i = 0; i < n * Np; ++i) {
      const double* c = d + i * dim;
      if constexpr (dim == 2)
        pts_.emplace_back(c[0], c[1]);
      else
        pts_.emplace_back(c[0], c[1], c[2]);
    }
  }

  std::int64_t run() const override {
    std::int64_t sum = 0;
    const Point* p = pts_.data();
    for (std::size_t i = 0; i < n_; ++i, p += Np) sum += call(p);
    return Mul * sum;
  }

  void signs(std::int8_t* out) const override {
    const Point* p = pts_.data();
    for (std::size_t i = 0; i < n_; ++i, p += Np) out[i] = static_cast<std::int8_t>(Mul * call(p));
  }

 private:
  int call(const Point* p) const {
    if constexpr (Np == 3)
      return static_cast<int>(f_(p[0], p[1], p[2]));
    else if constexpr (Np == 4)
      return static_cast<int>(f_(p[0], p[1], p[2], p[3]));
    else
      return static_cast<int>(f_(p[0], p[1], p[2], p[3], p[4]));
  }

  Functor f_;
  std::size_t n_;
  std::vector<Point> pts_;
};

}  // namespace

std::unique_ptr<CgalCases> make_cgal_cases(Pred p, const double* d, std::size_t n) {
  const K k;
  switch (p) {
    case Pred::orient2d:
      return std::make_unique<Impl<3, P2, K::Orientation_2, 1>>(d, n, k.orientation_2_object());
    case Pred::incircle:
      return std::make_unique<Impl<4, P2, K::Side_of_oriented_circle_2, 1>>(
          d, n, k.side_of_oriented_circle_2_object());
    case Pred::orient3d:
      return std::make_unique<Impl<4, P3, K::Orientation_3, -1>>(d, n, k.orientation_3_object());
    case Pred::insphere:
      return std::make_unique<Impl<5, P3, K::Side_of_oriented_sphere_3, -1>>(
          d, n, k.side_of_oriented_sphere_3_object());
  }
  return nullptr;
}

const char* cgal_version() { return CGAL_VERSION_STR; }

}  // namespace gqbench
