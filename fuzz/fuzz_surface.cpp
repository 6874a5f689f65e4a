// libFuzzer target: the certified surface circumcenter (gq::surface_circumcenter) on random
// expression surfaces, against the MPFR oracle of tests/support/surface_oracle.hpp.
//
// The input drives the generator of tests/support/random_expressions.hpp: the surface's base shape,
// map, perturbations and constants, then a triangle of three points projected onto it, all come
// from the bytes (ByteSource below). Layout:
//   byte 0   options: bits 0-2 the range factor (1, 0.5, 2, 4, 0.25, 1, 8, 16); bit 3: move every
//            vertex coordinate by a few ulps afterwards (one signed byte each, after the generator's
//            bytes), so that the points are off the surface
//   byte 1   the triangle's size relative to the surface: 2^-(byte % 41), 1 down to 2^-40
//   rest     the generator's random source: unit() from 3 bytes, small() and sign() from one
// (past the end every byte reads as zero, so every input decodes to some surface and triangle).
// The surface is given to the library as text (gq::expression_surface); the oracle checks that a
// certified or several_roots answer contains the true center and that a no_root answer has no
// sign change along the range. A wrong answer prints the case and aborts; a parse error of the
// generator's text is a finding too (it escapes as an exception).
// GQ_FUZZ_SURFACE_PRINT=1 build/fuzz/fuzz_surface_replay FILE prints the decoded case and the answer.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include <gq/kernel/error.hpp>
#include <gq/kernel/expression.hpp>
#include <gq/kernel/surface.hpp>
#include <random_expressions.hpp>
#include <surface_oracle.hpp>

#include "decode.hpp"

namespace {

// The generator's random source over the input bytes.
class ByteSource {
 public:
  explicit ByteSource(gq::fuzz::ByteReader& in) noexcept : in_(in) {}
  double unit() noexcept {
    const std::uint32_t b0 = in_.u8(), b1 = in_.u8(), b2 = in_.u8();  // (in this order)
    return static_cast<double>(b0 | b1 << 8 | b2 << 16) * 0x1p-24;
  }
  double symmetric() noexcept { return 2 * unit() - 1; }
  int small(int lo, int hi) noexcept { return lo + in_.u8() % (hi - lo + 1); }
  double sign() noexcept { return (in_.u8() & 1) != 0 ? 1.0 : -1.0; }

 private:
  gq::fuzz::ByteReader& in_;
};

double nudge(double x, int ulps) {
  for (; ulps > 0; --ulps) x = std::nextafter(x, INFINITY);
  for (; ulps < 0; ++ulps) x = std::nextafter(x, -INFINITY);
  return x;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gq::fuzz::ByteReader in(data, size);
  const std::uint8_t options = in.u8();
  constexpr double factors[] = {1, 0.5, 2, 4, 0.25, 1, 8, 16};
  const double range_factor = factors[options & 7];
  const double relative_size = std::ldexp(1.0, -(in.u8() % 41));
  ByteSource source(in);
  const gq::testing::RandomSurface s = gq::testing::random_surface(source);
  const std::optional<gq::Triangle3> generated = gq::testing::random_triangle(s, source, relative_size);
  if (!generated) return 0;
  gq::Triangle3 t = *generated;
  if ((options & 0x08) != 0)
    for (gq::Point3* p : {&t.a, &t.b, &t.c}) {
      p->x = nudge(p->x, in.s8() / 16);
      p->y = nudge(p->y, in.s8() / 16);
      p->z = nudge(p->z, in.s8() / 16);
    }

  const auto surface = gq::expression_surface(s.text);
  gq::SurfaceCenter c;
  try {
    c = gq::surface_circumcenter(*surface, t, range_factor);
  } catch (const gq::Error&) {
    return 0;  // collinear after rounding, or too flat for doubles: documented refusals
  }
  const gq::testing::Verdict v = gq::testing::check_surface_center(s, t, c, range_factor);
  static const bool print = std::getenv("GQ_FUZZ_SURFACE_PRINT") != nullptr;
  if (print) std::fprintf(stderr, "%s", gq::testing::describe_case(s, t, c, range_factor).c_str());
  if (!v.ok) {
    std::fprintf(stderr, "fuzz_surface: %s\n%s", v.problem.c_str(),
                 gq::testing::describe_case(s, t, c, range_factor).c_str());
    std::abort();
  }
  return 0;
}
