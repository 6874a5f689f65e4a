// A triangle mesh in space: the output of the curved-surface mesher (Chew's Algorithm B) and the
// input of its writers and checkers.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include <gq/kernel/geometry.hpp>

namespace gq {

/// Vertices in space and triangles by vertex index. On a closed surface every triangle is listed
/// counterclockwise seen from outside (its normal (b - a) x (c - a) points outward); on a region with
/// a boundary the same holds for the side the surface's normal points to.
struct SurfaceMesh {
  std::vector<Point3> vertices;
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

}  // namespace gq
