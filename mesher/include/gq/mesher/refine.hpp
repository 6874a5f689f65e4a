// Guaranteed-quality refinement of a constrained Delaunay triangulation: Chew's Algorithm A (1993,
// section 2), made practical.
//
// Every kept triangle is graded: it passes when it is well-shaped (its smallest angle is at least
// the bound, decided exactly by gq::smallest_angle_below) and well-sized (a size function, an area
// bound, the region's area bound, a user test). The largest failing triangle (largest circumcircle)
// is taken first (or the skinniest, RefineOrder): Travel from one of its vertices toward its circumcenter; if the circumcenter is
// reached it is inserted (a free vertex); if a constrained edge blocks the way, that edge is split
// (in halves; in thirds when its length lies in [2 sqrt(3) h, 4 h], h computed from the input as the
// paper defines it) and every free vertex closer to a new split vertex than the new edges are long
// (line of sight) is deleted. Input and split vertices are never deleted.
//
// Small input angles: an input vertex where two segments meet at less than 60 degrees is a protected
// corner. An edge at such a corner is split where a circle of power-of-two radius around the corner
// crosses it (concentric shells, Ruppert and Shewchuk), so the vertices on the two segments lie at
// equal distances from the corner, and a triangle below the bound whose shortest edge joins the two
// segments of such a corner (or the corner itself to one of them) is exempt: the input forces it.
// Only exempt triangles may stay below the bound; the report lists each with its corner.
#pragma once

#include <cstddef>
#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

#include <gq/kernel/geometry.hpp>
#include <gq/mesher/domain.hpp>
#include <gq/mesher/triangulation.hpp>

namespace gq {

/// A curve of the boundary, given by its points: point(t) for the parameters its segments use.
struct Curve {
  std::function<Point2(double t)> point;
};

/// The circle around `center` of radius `radius`: point(t) = center + radius (cos t, sin t).
Curve circular_arc(const Point2& center, double radius);

/// An input segment that stands for a piece of a curve: segment id `segment` (as given to Build)
/// runs from curves[curve].point(t_begin) to curves[curve].point(t_end), its endpoints being those
/// points (rounded). Splitting a constrained edge of it puts the new vertex at the curve's point
/// for the mean of the edge's end parameters, so the mesh follows the curve as it is refined.
struct CurvedSegment {
  SegmentId segment = 0;
  std::size_t curve = 0;
  double t_begin = 0.0, t_end = 1.0;
};

/// The points and segments of a polyline along a curve, n pieces from t0 to t1 (appended to
/// `points` and `segments`, segment ids the segments' indices), and their CurvedSegment records
/// (appended to `curved`). With closed = true (t1 the end of a closed curve) the last point is the
/// first one again. Pre: n >= 1 (n >= 3 when closed).
void add_curve(std::vector<Point2>& points, std::vector<std::array<std::uint32_t, 2>>& segments,
               std::vector<CurvedSegment>& curved, std::size_t curve_index, const Curve& curve, double t0, double t1,
               std::size_t n, bool closed);

/// The order refine() takes failing triangles in. Chew allows any order (the guarantee does not
/// depend on it); the paper takes the largest first "for the look of the mesh".
enum class RefineOrder {
  automatic,             ///< largest_circumcircle with circumcenters, worst_shape with off-centers
  largest_circumcircle,  ///< the paper's: the largest circumcircle first (to within 2^(1/8))
  /// The skinniest first (largest circumradius over shortest edge, to within 2^(1/8)), then the
  /// triangles that fail on size only, largest first. With off-centers this is the order that
  /// gives the fewest triangles (Üngör's analysis; measured in bench/refine_bench.cpp).
  worst_shape,
};

/// What refine() aims for and the limits it works within.
struct QualityOptions {
  /// The smallest angle a triangle may have, in degrees: 0 for none, else in [1, 34] (gq::Error
  /// otherwise). 30 is decided exactly. Chew's proof covers 30 degrees. Above 30 refinement runs in
  /// two phases: first to 30 degrees (which terminates), then to the bound. In the second, a
  /// triangle that fails on shape only, has its smallest angle at least 30 degrees and a
  /// circumradius under 1/4 of the first phase's local edge length (the shortest edge at the
  /// vertices of the first-phase triangle holding its centroid) is not refined further but
  /// reported (UnrefinedTriangle::Reason::angle_unreachable): the bound cannot be met there
  /// without refining on and on (which happens at 34 degrees near some boundaries). Nothing ends
  /// below 30 degrees by this rule (only exempt or otherwise unrefined triangles can be).
  double min_angle = 30.0;
  /// > 0: triangles of larger area fail (Triangle's -a with a number).
  double max_area = 0.0;
  /// Use the per-triangle area bounds of the domain (region seeds with max_area > 0; Triangle's -a
  /// without a number).
  bool region_areas = true;
  /// When set, a triangle fails when its circumradius exceeds size(circumcenter) (h(x, y) of the
  /// paper; values <= 0 or NaN count as no bound there).
  std::function<double(const Point2&)> size;
  /// When set, a triangle (counterclockwise a, b, c) fails when this returns true: any grading
  /// function. It must accept every small enough well-shaped triangle, or refinement goes on until
  /// the budget stops it.
  std::function<bool(const Point2& a, const Point2& b, const Point2& c)> too_big;
  /// Insert Üngör's off-centers instead of circumcenters for skinny triangles: the point on the
  /// bisector of the shortest edge pq where the triangle with pq has its apex angle a little above
  /// the bound (0.95 of the distance where it would be exactly the bound, so that rounding does not
  /// leave the new triangle failing), or the circumcenter when that is nearer. Fewer triangles at
  /// the same bound, with RefineOrder::worst_shape (the automatic order): see docs/performance.md.
  bool off_centers = false;
  /// The order failing triangles are taken in.
  RefineOrder order = RefineOrder::automatic;
  /// After refinement, try removing each free vertex (in order of insertion): a removal is kept
  /// when every triangle it changes passes (shape and size, decided as in refinement), else the
  /// vertex is put back. Passes repeat while they remove vertices (at most 4). Fewer triangles at
  /// the same bounds, for about the time of a second refinement.
  bool coarsen = false;
  /// false (Triangle's -Y): no vertex is added on a segment; a triangle whose circumcenter lies
  /// beyond a segment is then left unrefined (reported).
  bool split_segments = true;
  /// The most vertices refine() may add (Triangle's -S; 0: none at all), not counting the rare
  /// RefineReport::reroute_crossings. The default is no limit.
  std::size_t max_steiner = std::numeric_limits<std::size_t>::max();
  /// No edge shorter than this is created: an insertion or split that would is not made and the
  /// triangle is left unrefined (reported). 0: h / 4096, h the paper's bound from the input (which
  /// no edge falls below on an input without corners under 60 degrees), but at least 2^-40 of the
  /// mesh's extent (the larger of its size and its largest coordinate).
  double min_edge = 0.0;
  /// Progress and cancellation (gq::Cancelled; the triangulation is then a valid CDT).
  ProgressCallback progress;
  /// Curved boundaries: the curves, and which segments stand for pieces of them. An edge of such a
  /// segment is split at its point on the curve (in halves of the parameter interval) when that
  /// point lies within half the edge's length of the edge's midpoint, else at the midpoint.
  std::vector<Curve> curves;
  std::vector<CurvedSegment> curved_segments;
};

/// A triangle below the angle bound that the input forces: its shortest edge joins the two segments
/// of a protected corner (an input angle under 60 degrees), or that corner to one of them.
struct ExemptTriangle {
  TriangleId triangle = no_index;
  VertexId corner = no_index;       ///< the apex of the small input angle
  double corner_degrees = 0.0;      ///< that angle (approximate)
  double smallest_degrees = 0.0;    ///< the triangle's smallest angle (approximate)
};

/// A failing triangle refine() left as it is, and why.
struct UnrefinedTriangle {
  enum class Reason {
    steiner_budget,  ///< QualityOptions::max_steiner reached
    edge_floor,      ///< the new edges would be shorter than the floor (for example a vertex one ulp from a segment)
    no_segment_split,  ///< the circumcenter lies beyond a segment and split_segments is false
    not_representable,  ///< the point to insert rounds onto a vertex or an edge it may not lie on
    angle_unreachable,  ///< above 30 degrees: refining this triangle would run away (see min_angle)
    /// Spoiled by rounding the crossing vertices of rerouted segments to doubles (see
    /// RefineReport::rounding) when refinement had already gone on after four such roundings
    /// (RefineReport::roundings is then at least 5): each time, it can make crossings to round again.
    crossing_rounding,
  };
  TriangleId triangle = no_index;
  Reason reason = Reason::edge_floor;
  double smallest_degrees = 0.0;
};

/// What refine() did.
struct RefineReport {
  std::size_t inserted = 0;   ///< circumcenters (or off-centers) inserted
  std::size_t split_vertices = 0;  ///< vertices added on segments
  /// Of split_vertices: crossing vertices made when a split point off its edge's line (rounded)
  /// rerouted the segment across another one passing within an ulp or so. They are not counted
  /// against max_steiner (no budget can foresee them); the rounding may merge them.
  std::size_t reroute_crossings = 0;
  std::size_t deleted = 0;    ///< free vertices deleted near new split vertices
  std::size_t coarsened = 0;  ///< free vertices removed by QualityOptions::coarsen
  /// Removals coarsening undid: the vertex went back in under a new id (the old id is not live).
  std::size_t restored = 0;
  std::size_t hull_segments = 0;  ///< convex hull edges made constrained (a domain with convex_hull)
  /// The round_to_doubles() of crossing vertices that refinement made (a rerouted split segment
  /// crossing another within an ulp or so), summed over `roundings` rounds: a rounding can spoil
  /// triangles (moving a vertex off the double grading saw, flipping edges), which are then refined
  /// like any other, and that can make crossings to round again. After four roundings, what the
  /// next one spoils is left (Reason::crossing_rounding). Its merged vertices are no longer live.
  RoundingReport rounding;
  std::size_t roundings = 0;  ///< how many times (0: no exact vertex was left to round)
  double h = 0.0;             ///< the paper's h, from the input
  double min_edge = 0.0;      ///< the edge floor used
  /// The smallest angle of any kept triangle that is not exempt, in degrees (approximate; 60 for
  /// no triangle), and of all kept triangles.
  double smallest_angle = 60.0;
  double smallest_angle_all = 60.0;
  std::vector<ExemptTriangle> exempt;
  std::vector<UnrefinedTriangle> unrefined;
  /// The protected corners: input vertices where segments meet at under 60 degrees.
  std::vector<VertexId> corners;
  /// Which triangles of the refined triangulation are kept, with their attributes and area bounds.
  Domain domain;
};

/// Refines the kept triangles of `tr` (those `domain` marks inside) until every one passes or is
/// exempt, or the budget stops it. Hull edges of kept triangles are made constrained first (new
/// segment ids after the largest in use). Post: tr is a valid CDT with every input vertex and
/// segment (validate() passes); the report's domain classifies its slots. Throws gq::Error for bad
/// options, gq::Cancelled from the progress callback.
RefineReport refine(Triangulation& tr, const Domain& domain, const QualityOptions& options = {});

}  // namespace gq
