// The interface between the two translation units of gq_bench_cdt: cdt_bench.cpp (gqmesh, compiled
// with the project's flags) and cdt_cgal.cpp (CGAL, compiled with the flags CGAL asks for, among
// them -frounding-math, in a library of its own). Only plain types cross it.
#pragma once

#include "bench_util.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace gqbench::cdt {

/// A point as two doubles (the layout of gq::Point2 and of the CGAL input arrays).
struct XY {
  double x = 0.0, y = 0.0;
};
/// A segment as two indices into the point array.
using Seg = std::array<std::uint32_t, 2>;
/// A triangle as three input indices, counterclockwise.
using Tri = std::array<std::uint32_t, 3>;

inline constexpr std::uint32_t not_input = 0xffffffffu;


/// One timed run of a CGAL triangulation: construction and insertion are timed, the queries after
/// it and the destruction are not.
struct CgalRun {
  double cpu_ms = 0.0, wall_ms = 0.0;
  std::size_t vertices = 0;   ///< number_of_vertices()
  std::size_t triangles = 0;  ///< number_of_faces() (finite faces)
  /// With want_triangles: the finite faces as input indices (not_input for a vertex CGAL
  /// constructed, i.e. a crossing point), each rotated so that its smallest index comes first, sorted.
  std::vector<Tri> tris;
  std::string error;  ///< what() of an exception, empty when the run succeeded
};

/// A prepared CGAL case: the CGAL points are built once (untimed); run() triangulates them.
class CgalCase {
 public:
  virtual ~CgalCase() = default;
  virtual CgalRun run(bool want_triangles) = 0;
  /// The kernel and insertion, e.g. "Delaunay_triangulation_2<Epick>, insert(range)".
  virtual std::string description() const = 0;
};

/// Delaunay_triangulation_2<Epick>, dt.insert(points.begin(), points.end()) (spatially sorted).
std::unique_ptr<CgalCase> make_cgal_delaunay(const std::vector<XY>& points);

enum class CdtKernel {
  /// Epick + No_constraint_intersection_requiring_constructions_tag: for constraints that do not cross.
  epick_no_constructions,
  /// Epeck + Exact_intersections_tag: crossings become exact constructed vertices.
  epeck_exact_intersections,
};

/// Constrained_Delaunay_triangulation_2 with the given kernel and intersection tag,
/// cdt.insert_constraints(points, indices) (all points spatially sorted and inserted, then the
/// constraints between them).
std::unique_ptr<CgalCase> make_cgal_cdt(CdtKernel kernel, const std::vector<XY>& points, const std::vector<Seg>& segs);

/// The edges (as index pairs, smaller first) of the Delaunay triangulation of the given points,
/// computed with CGAL (untimed; the bench uses it to make non-crossing constraints).
std::vector<Seg> cgal_delaunay_edges(const std::vector<XY>& points);

/// "5.5.1".
const char* cgal_version();

}  // namespace gqbench::cdt
