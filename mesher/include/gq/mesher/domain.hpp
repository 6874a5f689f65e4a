// The meshing domain: which triangles of a CDT are kept (Triangle's rules for holes and the convex
// hull) and the regional attributes and area bounds of the kept ones.
#pragma once

#include <cstdint>
#include <vector>

#include <gq/kernel/geometry.hpp>
#include <gq/mesher/triangulation.hpp>

namespace gq {

/// A region seed: every triangle reachable from the triangle containing `point` without crossing a
/// constrained edge gets `attribute` and, when max_area > 0, that area bound.
struct RegionSeed {
  Point2 point;
  double attribute = 0.0;
  double max_area = -1.0;  ///< <= 0: no bound
};

/// Triangle's rules, with its switch names.
struct DomainOptions {
  /// -c: keep every triangle of the convex hull (its unconstrained hull edges become boundary).
  /// Otherwise (Triangle's default for a PSLG) triangles reachable from the hull through
  /// unconstrained edges are removed: the domain is what the segments enclose.
  bool convex_hull = false;
  /// Hole seeds: the triangles reachable from each without crossing a constrained edge are removed.
  /// A seed outside the triangulation or in an already removed part does nothing.
  std::vector<Point2> holes;
  /// Region seeds (-A attributes, -a area bounds). Later seeds win where regions overlap, as in
  /// Triangle. Seeds in removed parts do nothing.
  std::vector<RegionSeed> regions;
};

/// The classification of a triangulation's slots.
struct Domain {
  std::vector<std::uint8_t> inside;   ///< per triangle slot: 1 for a kept real triangle
  std::vector<double> attribute;      ///< per slot: regional attribute (0 when no region reached it);
                                      ///< empty when there are no region seeds
  std::vector<double> max_area;       ///< per slot: area bound (<= 0 when none); empty likewise
  std::size_t kept = 0;               ///< number of kept triangles
  bool is_inside(TriangleId t) const { return t < inside.size() && inside[t] != 0; }
};

/// Classifies the triangles of t by the options. Deterministic; every walk is exact.
Domain classify_domain(const Triangulation& t, const DomainOptions& options);

}  // namespace gq
