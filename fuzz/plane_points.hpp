// The planar point generators fuzz_cdt and fuzz_refine share.
#pragma once

#include <cstddef>
#include <vector>

#include <gq/kernel/geometry.hpp>

#include "decode.hpp"

namespace gq::fuzz {

/// A grid coordinate: (s8 % 16 + offset) * scale.
inline double grid_value(ByteReader& in, double scale, double offset) {
  return (static_cast<double>(in.s8() % 16) + offset) * scale;
}

/// Fills `pts` by one of five generators (mode 0 to 4):
///   0  grid points, (s8 % 16 + offset) * scale;
///   3  the same, some of them repeating an earlier point;
///   1  points on a few lines through grid points, computed in doubles (so a little off the line)
///      and nudged by up to 3 ulps, times scale, plus `shift`;
///   2  uniform in [0, scale)^2, plus `shift`;
///   4  small integers times one power of two from 2^-1070 to 2^1000.
/// fuzz_cdt passes shift 0, fuzz_refine its offset.
inline void plane_points(ByteReader& in, std::vector<Point2>& pts, int mode, double scale, double offset,
                         double shift) {
  switch (mode) {
    case 0:
    case 3:
      for (auto& p : pts) p = {grid_value(in, scale, offset), grid_value(in, scale, offset)};
      if (mode == 3)
        for (std::size_t i = 1; i < pts.size(); ++i)
          if (in.u8() % 3 == 0) pts[i] = pts[in.u8() % i];
      break;
    case 1: {
      Point2 a{grid_value(in, 1.0, 0.0), grid_value(in, 1.0, 0.0)}, b{grid_value(in, 1.0, 0.0) + 0.5, grid_value(in, 1.0, 0.0)};
      for (auto& p : pts) {
        if (in.u8() % 8 == 0) {
          a = {grid_value(in, 1.0, 0.0), grid_value(in, 1.0, 0.0)};
          b = {grid_value(in, 1.0, 0.0) + 0.25, grid_value(in, 1.0, 0.0) - 0.25};
        }
        const double t = static_cast<double>(in.u8()) / 37.0 - 3.0;
        p = {detail::nudge_ulps((a.x + t * (b.x - a.x)) * scale + shift, in.s8() % 4),
             detail::nudge_ulps((a.y + t * (b.y - a.y)) * scale + shift, in.s8() % 4)};
      }
      break;
    }
    case 2:
      for (auto& p : pts)
        p = {static_cast<double>(in.u16()) / 65536.0 * scale + shift, static_cast<double>(in.u16()) / 65536.0 * scale + shift};
      break;
    default: {
      const int big = static_cast<int>(in.u16() % 2071) - 1070;
      for (auto& p : pts) p = {std::ldexp(static_cast<double>(in.s8()), big), std::ldexp(static_cast<double>(in.s8()), big)};
      break;
    }
  }
}

}  // namespace gq::fuzz
