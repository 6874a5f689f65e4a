// libFuzzer target: gq::incircle (in-circle test) against the exact GMP oracle.
// The decoding and the checks are shared by all targets: see decode.hpp and check.hpp.
#include <cstddef>
#include <cstdint>

#include <exact_oracle.hpp>
#include <gq/predicates.hpp>

#include "check.hpp"

namespace {

struct Incircle {
  static constexpr const char* name = "incircle";
  static constexpr std::size_t dim = 2;
  static constexpr std::size_t npoints = 4;
  static constexpr gq::fuzz::Shape shape = gq::fuzz::Shape::round;
  using Pts = gq::fuzz::Points<dim, npoints>;

  static int predicate(const Pts& p) noexcept {
    return gq::incircle(p[0].data(), p[1].data(), p[2].data(), p[3].data());
  }
  static int filter(const Pts& p) noexcept {
    return gq::incircle_filter(p[0].data(), p[1].data(), p[2].data(), p[3].data());
  }
  static int exact(const Pts& p) noexcept {
    return gq::detail::incircle_exact(p[0].data(), p[1].data(), p[2].data(), p[3].data());
  }
  static int oracle(const Pts& p) {
    return gq::testing::oracle_incircle(p[0].data(), p[1].data(), p[2].data(), p[3].data());
  }
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return gq::fuzz::run_one<Incircle>(data, size);
}
