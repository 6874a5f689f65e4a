// Chew's Algorithm B (1993, section 4) on a closed implicit surface: surface-Delaunay refinement of
// a crude triangulation until every triangle is well-shaped and well-sized.
//
// The triangulation is kept surface-Delaunay: an edge bc between triangles abc and bcd is flipped
// when d is proven inside the surface circumcircle of abc (gq::surface_incircle: the sphere through
// a, b, c about their surface circumcenter; a tie is not inside, so flips terminate). A triangle
// passes when its smallest angle, measured in its own plane, is at least the bound (decided
// exactly), its circumradius (in space) is at most the size bound, and its distance to the surface
// is at most the distance bound. The failing triangle of the worst shape is taken first (or the
// largest, Chew's choice: SurfaceQuality::order): its certified surface circumcenter c
// (gq::surface_circumcenter) is located by walking from the triangle toward c (Travel; a closed
// surface has no source edges to stop the walk), inserted, and the edges around
// it are flipped until the triangulation is surface-Delaunay again.
//
// Section 5: centers within f R of the true ones still give angles above arcsin((1 - f) / 2). The
// report gives the largest f of the inserted centers (their proven bounds over the triangles'
// circumradii) and the angle bound that follows.
//
// Step 1: before any flip, the longest edge of every triangle over whose circumcircle the
// surface's normal turns by pi / 2 or more (judged at its vertices and its surface circumcenter),
// or that has no certified center, is split at a certified surface point near its midpoint,
// largest first, until no such triangle is left; then flips make the mesh surface-Delaunay. A flip
// is refused when its new edge exists already, when a new triangle would face away from the
// surface's normal (cosine below 0.1) or fold onto its neighbour, or when it would bring back an
// edge the same pass removed. A point is inserted on an edge instead of inside a triangle when
// that makes its triangles face the normal better, and not at all when neither faces it.
//
// A failing triangle whose center is not certified (larger than the surface's features), cannot be
// placed, or does not destroy the triangle (on a crude start) has its longest edge split at a
// certified surface point instead.
//
// Boundaries (Algorithm B's step 6, Split) are not part of this function: it meshes closed
// surfaces.
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include <gq/kernel/surface.hpp>
#include <gq/mesher/surface_mesh.hpp>
#include <gq/mesher/triangulation.hpp>

namespace gq {

/// Which failing triangle refine_surface() takes next. Chew (section 2) allows any: the largest
/// first is his choice ("more pleasing to the eye"); the worst shape first (the smallest angle,
/// the largest circumradius-to-shortest-edge ratio) gives a mean smallest angle 1 to 2 degrees
/// higher, at CGAL's (about 48.7 degrees at 200k triangles), with about 6% more triangles.
enum class SurfaceOrder { worst_shape_first, largest_first };

/// The criteria and the budget of refine_surface().
struct SurfaceQuality {
  /// The smallest angle, in degrees, in (0, 34].
  double min_angle = 30.0;
  /// The largest circumradius in space (the CLI's --size); infinite: no bound.
  double max_radius = std::numeric_limits<double>::infinity();
  /// The largest distance from a triangle to the surface (the CLI's --distance), measured at the
  /// triangle's centroid and edge midpoints as |F| / |grad F|; infinite: no bound.
  double max_distance = std::numeric_limits<double>::infinity();
  /// The order of the failing triangles.
  SurfaceOrder order = SurfaceOrder::worst_shape_first;
  /// The most vertices refine_surface() may add.
  std::size_t max_insertions = std::numeric_limits<std::size_t>::max();
  /// Progress and cancellation (gq::Cancelled).
  ProgressCallback progress;
};

/// What refine_surface() did.
struct SurfaceRefineReport {
  std::size_t inserted = 0;  ///< surface circumcenters inserted
  std::size_t flips = 0;     ///< edge flips (the initial surface-Delaunay pass included)
  std::size_t initial_flips = 0;
  /// Flips the in-circle test asked for but refused: they would have turned a triangle against the
  /// surface's gradient, or brought back an edge the same pass of flips removed (on a crude mesh
  /// the surface in-circle test is not symmetric and flips could cycle).
  std::size_t refused_flips = 0;
  /// Edge splits: a failing triangle without a certified center (no root or uncertain: a triangle
  /// larger than the surface's features), whose center could not be placed, or that was still
  /// standing after its center's insertion, has its longest edge split at a certified surface
  /// point near the edge's midpoint (the paper's step 1 subdivision). no_center counts the first
  /// kind.
  std::size_t edge_splits = 0, no_center = 0;
  /// Edges split by step 1 (before the first flip): those of triangles over whose circumcircle the
  /// surface's normal turns by pi / 2 or more, or that have no certified center.
  std::size_t step1_splits = 0;
  /// Failing triangles over whose circumcircle the surface's normal turns by pi / 2 or more (step
  /// 1's condition fails: the center is not inserted, an edge is split instead).
  std::size_t too_curved = 0;
  /// Tries where nothing could be inserted (the center and the edge point fall on vertices or are
  /// not certified), and failing triangles the budget left.
  std::size_t not_inserted = 0, budget_left = 0;
  /// Triangles of the output that fail the criteria (0 when all_pass).
  std::size_t failing = 0;
  /// The largest bound / circumradius of the inserted centers, and the angle bound of section 5 that
  /// follows from it: arcsin((1 - f) / 2), in degrees (30 for f = 0).
  double largest_f = 0.0;
  double proven_angle = 30.0;
  /// The smallest angle of the output (degrees, approximate) and whether every triangle passes.
  double smallest_angle = 60.0;
  bool all_pass = false;
};

/// Refines `initial`, a closed, consistently oriented triangle mesh of points on `s` (normals
/// outward), into a surface-Delaunay mesh whose triangles all pass `quality`, or as far as the
/// budget allows (the report says). Post: the result is a closed, consistently oriented manifold
/// with the same Euler characteristic, every vertex of `initial` kept. Throws gq::Error for bad
/// options (a size or distance bound below 1e-13 of the initial mesh's extent: finer than the
/// certified centers resolve), an initial mesh that is not a closed oriented manifold, or one that
/// step 1 cannot make fine enough (after 256 edge splits per initial triangle, at edges 4096 times shorter than the
/// longest initial one, or where no certified edge point makes triangles that face the normal,
/// triangles still have the normal turning by 90 degrees over their circumcircles: edges that cut
/// across the surface's features); gq::Cancelled from the progress callback.
SurfaceMesh refine_surface(const ImplicitSurface& s, const SurfaceMesh& initial, const SurfaceQuality& quality = {},
                           SurfaceRefineReport* report = nullptr);

}  // namespace gq
