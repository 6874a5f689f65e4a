// Step 1 of Chew's Algorithm B (1993, section 4): a crude initial triangulation of a closed implicit
// surface F = 0, for the curved-surface CDT to start from.
//
// Method: marching tetrahedra.
//  1. Grid. The box is covered by a regular grid of cubes of side `cell`: ceil(extent / cell) cubes
//     (at least one) along each axis, the grid centered on the box, so it reaches at most half a
//     cell past each face. F is sampled in doubles at the grid corners.
//  2. Signs. A corner nearer the surface than initial_surface_snap cells by F's linear model
//     (|F| < 0.3 cell |grad F|) is snapped onto it: its F is taken as 0. Without the snap the
//     crossings next to such a corner lie a sliver apart, and those short edges would stay in
//     every refinement of the mesh (its vertices are kept), forcing it many times finer there
//     than the size asked for. A corner is negative when F < 0 and positive when F >= 0: an exact
//     zero (snapped or not) counts as positive. This is the sign of F + e for an infinitesimal
//     e > 0, so no sample is zero and the zero set of the piecewise-linear interpolant is a closed
//     2-manifold separating the negative corners from the positive ones (each crossing lies
//     strictly inside its edge, even where it rounds onto the positive corner).
//  3. Tetrahedra. Each cube is cut into the six tetrahedra of the Kuhn (Freudenthal) split: for
//     each order of the three axes, the path 000 -> one axis -> two axes -> 111. Every cube is cut
//     alike, so the faces of neighbouring cubes are cut along the same diagonals.
//  4. Triangles. A tetrahedron with one corner of one sign gets a triangle, one with two of each a
//     quadrilateral cut along its shorter diagonal. Their vertices are the crossings of F's linear
//     interpolant with the tetrahedron's edges, one vertex per grid edge (looked up by the edge), so
//     neighbouring tetrahedra share them. Each triangle is listed counterclockwise seen from the
//     positive side: its normal (b - a) x (c - a) points toward F > 0 (decided from the lattice, not
//     from rounded coordinates).
//  5. Projection. Each vertex p goes onto the surface by Newton's method along the gradient,
//     p <- p - F(p) g / |g|^2 (g = grad F(p)), at most 16 steps, until |F| / |g| is at rounding
//     level: at most 64 epsilon scale, scale the larger of the grid's largest extent and its largest
//     coordinate magnitude (epsilon = 2^-52). If the iteration does not get there, meets a zero
//     gradient or moves the point farther than `cell`, the crossing point is kept (reported in
//     InitialSurfaceReport::kept). Where it gets there, the vertex is then replaced by a certified
//     surface point next to it: the certified surface circumcenter (gq::surface_circumcenter) of a
//     small equilateral triangle about it normal to the gradient (radius 2^-12 cell), which lies
//     within a proven distance of the exact surface, about 1e-16 of its coordinates (unless that
//     solve does not certify; then Newton's point stays).
//  6. Repair. The projection, and crossings that round onto a grid corner (all those next to a
//     corner where F = 0 land on it), can make vertices coincide and triangles degenerate. A triangle is degenerate when its smallest altitude is at
//     most tol = max(2^-30 cell, 256 epsilon scale): then its shortest edge, when no longer than
//     tol, is collapsed (the vertex on the surface kept, else the lower index), but only when the
//     collapse keeps the mesh a closed 2-manifold (the link condition: the two endpoints share
//     exactly the two neighbours across the edge); a degenerate triangle with no short edge (three
//     nearly collinear, distinct vertices) has its longest edge flipped. Where neither is allowed,
//     the vertices involved are moved back to their crossing points (and, if these coincide too,
//     pulled 1/64 of the grid edge away from its end), are reported as kept, and the repair runs
//     again.
//
// The output is then a closed, consistently oriented 2-manifold (checked before returning). Its
// topology is that of the sampled function's zero set: features thinner than a cell, or closer
// than a cell to each other, can be lost or joined, so `cell` must resolve the surface. Where the
// surface touches itself at a grid corner (F = 0 there with F < 0 on both sides: not a smooth
// surface), the two sheets stay apart, each with its own vertex at that corner. Quality is not
// sought here (marching tetrahedra makes small angles and short edges); later steps refine.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <gq/kernel/geometry.hpp>
#include <gq/kernel/surface.hpp>
#include <gq/mesher/surface_mesh.hpp>

namespace gq {

/// The snap of step 2 above, in cells.
inline constexpr double initial_surface_snap = 0.3;

/// The most grid cubes initial_surface_mesh() accepts: 2^24.
inline constexpr double max_initial_surface_cells = 16777216.0;

/// What initial_surface_mesh() did, for callers that want to know.
struct InitialSurfaceReport {
  std::array<std::uint32_t, 3> cells{};  ///< grid cubes along x, y and z
  Box3 grid;                             ///< the box the grid covers (the bounds, up to rounding)
  std::size_t crossings = 0;             ///< marching-tetrahedra vertices, before the repair
  std::size_t collapsed = 0;             ///< edges collapsed by the repair (vertices merged)
  std::size_t flipped = 0;               ///< edges flipped by the repair
  std::size_t degenerate = 0;            ///< triangles still degenerate after the repair (normally 0)
  /// The output vertices left off the surface (Newton failed, or the repair moved them back to
  /// their crossing points), in increasing order.
  std::vector<std::uint32_t> kept;
};

/// A crude triangulation of the closed surface F = 0 of `s` that lies inside `bounds`, by marching
/// tetrahedra on a grid of cubes of side `cell` (see the comment at the top of this header).
///
/// Pre: F is finite at every grid corner; the surface lies inside the box, so that F has one sign on
/// the grid's boundary (F > 0 outside, as for the built-in surfaces, gives outward normals; F < 0
/// outside gives inward ones: normals always point toward F > 0).
/// Post: a closed, consistently oriented 2-manifold (every edge in exactly two triangles, in opposite
/// directions; the triangles around each vertex form one cycle); no triangle has a repeated vertex;
/// every vertex not listed in report->kept satisfies |F| / |grad F| <= 64 epsilon scale (step 5 above;
/// F and its gradient as computed in doubles); deterministic (the same call gives the same arrays). If `report` is not null it
/// is filled in.
/// Throws gq::Error if cell is not positive and finite, the box is empty, flat or not finite, the
/// grid would have more than max_initial_surface_cells cubes, F is not finite at a grid corner, F
/// has the same sign at every grid corner (no surface found), or F takes both signs on the grid's
/// boundary (the surface is not inside the box).
SurfaceMesh initial_surface_mesh(const ImplicitSurface& s, const Box3& bounds, double cell,
                                 InitialSurfaceReport* report = nullptr);

}  // namespace gq
