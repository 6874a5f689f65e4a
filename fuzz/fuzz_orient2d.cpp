// libFuzzer target: gq::orient2d (orientation of three points in the plane) against the exact GMP oracle.
// The decoding and the checks are shared by all targets: see decode.hpp and check.hpp.
#include <cstddef>
#include <cstdint>

#include <exact_oracle.hpp>
#include <gq/predicates.hpp>

#include "check.hpp"

namespace {

struct Orient2d {
  static constexpr const char* name = "orient2d";
  static constexpr std::size_t dim = 2;
  static constexpr std::size_t npoints = 3;
  static constexpr gq::fuzz::Shape shape = gq::fuzz::Shape::flat;
  using Pts = gq::fuzz::Points<dim, npoints>;

  static int predicate(const Pts& p) noexcept {
    return gq::orient2d(p[0].data(), p[1].data(), p[2].data());
  }
  static int filter(const Pts& p) noexcept {
    return gq::orient2d_filter(p[0].data(), p[1].data(), p[2].data());
  }
  static int exact(const Pts& p) noexcept {
    return gq::detail::orient2d_exact(p[0].data(), p[1].data(), p[2].data());
  }
  static int oracle(const Pts& p) {
    return gq::testing::oracle_orient2d(p[0].data(), p[1].data(), p[2].data());
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return gq::fuzz::run_one<Orient2d>(data, size);
}
