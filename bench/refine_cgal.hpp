// The interface between the two translation units of gq_bench_refine: refine_bench.cpp (gqmesh,
// compiled with the project's flags) and refine_cgal.cpp (CGAL's 2D mesher, compiled with the flags
// CGAL asks for, among them -frounding-math, in a library of its own). Only plain types cross it.
// Without CGAL, no_refine_cgal.cpp stands in: make_cgal_mesher() returns nullptr and the bench
// measures gqmesh alone.
#pragma once

#include "bench_util.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace gqbench::refine {

/// A point as two doubles.
struct XY {
  double x = 0.0, y = 0.0;
};
/// A segment as two indices into the point array.
using Seg = std::array<std::uint32_t, 2>;


/// The smallest angle of triangle a b c in degrees (doubles, atan2 of the cross and dot products).
double smallest_angle_degrees(const XY& a, const XY& b, const XY& c);

/// What one CGAL run is asked for.
struct CgalParams {
  /// Delaunay_mesh_size_criteria_2's shape bound: the squared sine of the smallest angle
  /// (0.125 = CGAL's default, 20.7 degrees).
  double b = 0.125;
  /// Its size bound: the longest edge of a face (0: none).
  double s = 0.0;
  /// Stop refining once the triangulation has this many vertices (CGAL's refinement is not
  /// guaranteed to terminate above 20.7 degrees); the run is then reported as capped.
  std::size_t max_vertices = 0;
};

/// One timed CGAL run: the constrained Delaunay triangulation (insert_constraints) and the mesher
/// (seeds, Delaunay_mesher_2 refinement) are timed, the counts after it and the destruction are not.
struct CgalRun {
  double cpu_ms = 0.0, wall_ms = 0.0;                // CDT + mesher
  double refine_cpu_ms = 0.0, refine_wall_ms = 0.0;  // mesher alone (marking the domain, refinement)
  std::size_t vertices = 0;          ///< number_of_vertices()
  std::size_t faces_in_domain = 0;   ///< finite faces with is_in_domain()
  double smallest_angle = 60.0;      ///< degrees, over the faces in the domain
  std::size_t below_bound = 0;       ///< faces in the domain whose smallest angle is under the bound
  double longest_edge = 0.0;         ///< of the faces in the domain
  std::size_t rss_growth = 0;        ///< resident bytes after the run (before destruction) minus before
  bool capped = false;               ///< max_vertices reached: refinement stopped unfinished
  std::string error;                 ///< what() of an exception, empty when the run succeeded
};

/// A prepared CGAL input: the CGAL points are built once (untimed); run() meshes them.
class CgalMesher {
 public:
  virtual ~CgalMesher() = default;
  /// min_angle_degrees is only used for the below_bound count.
  virtual CgalRun run(const CgalParams& params, double min_angle_degrees) = 0;
  virtual std::string description() const = 0;
};

/// Constrained_Delaunay_triangulation_2<Epick, Tds with Delaunay_mesh_vertex_base_2 /
/// Delaunay_mesh_face_base_2>, Delaunay_mesher_2 with Delaunay_mesh_size_criteria_2, hole seeds
/// with mark = false. nullptr when the bench was built without CGAL.
std::unique_ptr<CgalMesher> make_cgal_mesher(const std::vector<XY>& points, const std::vector<Seg>& segs,
                                             const std::vector<XY>& hole_seeds);

/// "5.5.1", or nullptr when the bench was built without CGAL.
const char* cgal_version();

}  // namespace gqbench::refine
