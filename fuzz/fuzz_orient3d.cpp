// libFuzzer target: gq::orient3d (orientation of four points in space) against the exact GMP oracle.
// The decoding and the checks are shared by all targets: see decode.hpp and check.hpp.
#include <cstddef>
#include <cstdint>

#include <exact_oracle.hpp>
#include <gq/predicates.hpp>

#include "check.hpp"

namespace {

struct Orient3d {
  static constexpr const char* name = "orient3d";
  static constexpr std::size_t dim = 3;
  static constexpr std::size_t npoints = 4;
  static constexpr gq::fuzz::Shape shape = gq::fuzz::Shape::flat;
  using Pts = gq::fuzz::Points<dim, npoints>;

  static int predicate(const Pts& p) noexcept {
    return gq::orient3d(p[0].data(), p[1].data(), p[2].data(), p[3].data());
  }
  static int filter(const Pts& p) noexcept {
    return gq::orient3d_filter(p[0].data(), p[1].data(), p[2].data(), p[3].data());
  }
  static int exact(const Pts& p) noexcept {
    return gq::detail::orient3d_exact(p[0].data(), p[1].data(), p[2].data(), p[3].data());
  }
  static int oracle(const Pts& p) {
    return gq::testing::oracle_orient3d(p[0].data(), p[1].data(), p[2].data(), p[3].data());
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return gq::fuzz::run_one<Orient3d>(data, size);
}
