// The constrained Delaunay triangulation (CDT) of a planar straight-line graph, with the five
// operations of Chew's 1993 paper: Build, Insert, Delete, Split and Travel.
//
// Layout (docs/data-structure.md has the pictures). Triangles are triples of corners in flat arrays:
// corner c = 3t + i is corner i of triangle t.
//
//            tv[3t+2]                  vertex(c)    = tv[c]
//              /\                       next(c)      = c + 1 in the same triangle (wrapping 2 -> 0)
//             /  \                      the edge of c = the edge facing corner c, from vertex(next(c))
//   opp[3t+1]/    \opp[3t+0]                            to vertex(prev(c)), counterclockwise
//           /  t   \                    opp[c]       = the corner facing the same edge from the other
//          /________\                                  triangle, so opp[opp[c]] == c
//   tv[3t+0]  opp[3t+2]  tv[3t+1]
//
// Every triangle is counterclockwise (exactly, in its double coordinates). The convex hull is closed
// by ghost triangles: each hull edge u -> v (interior on its left) has across it the ghost triangle
// (v, u, infinite_vertex), so every edge has two sides and there is no super-triangle with fake
// coordinates. Constrained edges carry the indices of the input segments they belong to; every input
// segment is at all times a chain of constrained edges from its first endpoint to its second.
//
// Exactness: every decision (orientation, in-circle, crossing, on-segment) is made with the exact
// predicates of gq::kernel. A crossing vertex is kept exactly (gq::ExactPoint2, rational
// coordinates) when its crossing point is not a double, so every piece of a segment lies exactly on
// that segment and every crossing is the exact crossing of two input segments; point() returns the
// nearest double. round_to_doubles() then moves every such vertex to a double, repairing the mesh
// where rounding would invert a triangle (RoundingReport). A split point is the double nearest to
// the exact point of the edge.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <gq/kernel/exact_point.hpp>
#include <gq/kernel/geometry.hpp>

namespace gq {

using VertexId = std::uint32_t;
using TriangleId = std::uint32_t;
using CornerId = std::uint32_t;
using SegmentId = std::uint32_t;

/// "None" for every index type.
inline constexpr std::uint32_t no_index = 0xffffffffu;
/// The vertex at infinity of the ghost triangles.
inline constexpr VertexId infinite_vertex = 0xfffffffeu;

/// How a vertex came to be, which decides whether Delete may remove it.
enum class VertexKind : std::uint8_t {
  input,     ///< given by the user (Build, or Insert with this kind): never removed
  crossing,  ///< the crossing point of two segments (exact until round_to_doubles()): never removed
  split,     ///< added on a constrained edge by Split: never removed
  free,      ///< added in the interior (a circumcenter): the only kind Delete removes
  removed,   ///< was free and has been removed; its id is not reused
};

/// Progress report and cancellation: called every few thousand elementary steps with the fraction
/// done (0..1, approximate); returning false stops the work with gq::Cancelled. The triangulation is
/// valid (validate() passes) after a cancellation, with the work done so far.
using ProgressCallback = std::function<bool(double fraction_done)>;

/// Limits for one operation.
struct Budget {
  /// Stop with gq::Cancelled when this many vertices would exist (0: no limit). Build checks it
  /// before each point and between segments (so a segment's own crossings complete).
  std::size_t max_vertices = 0;
  ProgressCallback progress;
  /// Threads a batch insertion may use (1: only the caller's). With 2 or more, the spatial sort of
  /// a large batch runs on two threads; the result is the same.
  unsigned threads = 1;
};

/// What Build did with the input beyond triangulating it. Every repair is counted here; nothing is
/// dropped silently.
struct BuildReport {
  std::size_t duplicate_vertices = 0;      ///< input vertices equal to an earlier one (merged)
  std::size_t zero_length_segments = 0;    ///< segments whose endpoints coincide (dropped)
  std::size_t duplicate_segments = 0;      ///< segments equal to an earlier one (merged)
  std::size_t vertices_on_segments = 0;    ///< input vertices found in a segment's interior (the segment
                                           ///< is split there), counted once per segment and vertex
  std::size_t overlapping_segments = 0;    ///< collinear overlaps (the shared part is one chain)
  std::size_t crossings = 0;               ///< crossing vertices inserted (exact crossings of two segments)
  std::vector<std::string> warnings;       ///< one line per dropped or merged item
};

/// What round_to_doubles() did. Each exact crossing vertex goes to the double nearest to it when
/// that keeps every triangle around it strictly counterclockwise (checked exactly); otherwise to the
/// nearest double within two ulps per coordinate that does (displaced); otherwise it is merged with
/// the crossing vertices around it that round to the same double (or one within a few ulps) into
/// one vertex whose star is re-triangulated, when some choice of that vertex keeps every triangle
/// counterclockwise. Lawson's flips then make the mesh Delaunay again in the doubles. When even that
/// fails (dozens of segments through one point to within an ulp), the whole mesh is snap rounded:
/// every vertex goes to its double (equal ones merge), every segment becomes the polyline through
/// the doubles of its vertices and of the crossing vertices whose rounding cell (the box of reals
/// that round to that double) it passes through, and the CDT is built again from those (vertex ids
/// change; input_vertex() and segment_chain() stay right).
struct RoundingReport {
  std::size_t rounded = 0;    ///< exact vertices moved to their nearest double
  std::size_t displaced = 0;  ///< moved to another double near it (the nearest would invert a triangle)
  std::size_t merged = 0;     ///< vertices that disappeared by merging into another
  std::size_t rebuilds = 0;   ///< times the whole mesh was snap rounded and built again
  /// The largest distance from a vertex's exact point to the double it went to (or the vertex it
  /// was merged into), and from a segment to a double its polyline was snapped through: how far a
  /// segment's chain can be from the segment.
  double max_displacement = 0.0;
};

/// Result of Travel: either the sight line from the source reaches the destination, in `triangle`
/// (the destination is inside it or on its boundary), or a constrained edge blocks it: `corner` is
/// the corner facing the first constrained edge the open sight line crosses at a point that is not
/// one of the edge's endpoints. When the destination lies outside the convex hull and nothing blocks
/// the way, `corner` faces the hull edge the sight line leaves through (from the inside), which
/// need not be constrained.
struct TravelResult {
  bool reached = false;
  TriangleId triangle = no_index;
  CornerId corner = no_index;
};

/// The constrained Delaunay triangulation. Not thread-safe for writing; const member functions may
/// be called concurrently.
class Triangulation {
 public:
  Triangulation() = default;

  // --- Build ------------------------------------------------------------------------------------

  /// The CDT of the given vertices and segments (pairs of indices into points). Exact duplicate
  /// vertices are merged (input_vertex() maps every input index to its vertex), a vertex in a
  /// segment's interior splits it, crossing segments are split at their exact crossing point (see
  /// round_to_doubles()), collinear overlaps share one chain, zero-length segments are dropped; report says what was done.
  /// Points are inserted in a spatial order (Hilbert curve within rounds of a biased randomized
  /// insertion order, deterministic). Throws gq::InputError for a non-finite coordinate or a segment
  /// index out of range (naming the item), gq::Cancelled when the budget runs out.
  static Triangulation build(std::span<const Point2> points, std::span<const std::array<std::uint32_t, 2>> segments,
                             BuildReport* report = nullptr, const Budget& budget = {});

  /// The vertex an input index of build() became (duplicates map to the first copy).
  VertexId input_vertex(std::size_t input_index) const { return input_map_.at(input_index); }

  // --- Insert -----------------------------------------------------------------------------------

  /// Inserts p and restores the CDT; returns its vertex, or the existing vertex equal to p. A p in
  /// the interior of a constrained edge splits that edge (both halves keep its segments). Throws
  /// gq::InputError for a non-finite p.
  VertexId insert(const Point2& p, VertexKind kind = VertexKind::input);
  /// The same, with point location starting at triangle `near` (one at or close to p, such as the
  /// one travel() reached), so that no walk crosses the mesh. Any slot is accepted.
  VertexId insert(const Point2& p, TriangleId near, VertexKind kind);

  /// Inserts many points in a spatial order; out[i] receives the vertex of points[i] when out is
  /// not empty (same size as points).
  void insert(std::span<const Point2> points, std::span<VertexId> out = {}, VertexKind kind = VertexKind::input,
              const Budget& budget = {});

  /// Makes the segment from a to b a chain of constrained edges belonging to input segment `segment`
  /// (any id the caller chooses; segment_chain() returns the chain by id). Vertices in its interior
  /// split it, constrained edges it crosses are split at the exact crossing point (an exact vertex,
  /// see round_to_doubles()), collinear overlaps are shared. Returns false (and does nothing) when
  /// a == b. Pre: a, b live vertices.
  bool insert_segment(VertexId a, VertexId b, SegmentId segment, BuildReport* report = nullptr);

  // --- Delete -----------------------------------------------------------------------------------

  /// Removes a VertexKind::free vertex and re-triangulates its star so the result is again the CDT.
  /// Throws gq::Error if v is not a live free vertex.
  void remove(VertexId v);

  // --- Split ------------------------------------------------------------------------------------

  /// Splits the constrained edge facing corner c at the fraction num/den from its first endpoint
  /// (vertex(next(c))): 1/2 for halves, 1/3 or 2/3 for thirds. The new vertex (VertexKind::split) is
  /// the double nearest to the exact point; both new edges carry the edge's segments. Returns it.
  /// Throws gq::Error if the edge is not constrained or the fraction is not in (0, 1), and (changing
  /// nothing) if the rounded point is an endpoint or another vertex: the edge is too short to split.
  VertexId split(CornerId c, int num, int den);

  /// Splits the constrained edge facing corner c at the given point (which should lie close to the
  /// edge, e.g. a concentric-shell split point). Returns the new vertex.
  VertexId split_at(CornerId c, const Point2& p);

  // --- Travel -----------------------------------------------------------------------------------

  /// Walks from vertex s toward the point d: the triangle containing d when the sight line from s to
  /// d crosses no constrained edge at a non-endpoint, else the first constrained edge it crosses.
  /// A sight line through a vertex continues beyond it. Pre: s live, d finite.
  TravelResult travel(VertexId s, const Point2& d) const;

  // --- Rounding --------------------------------------------------------------------------------

  /// Whether some vertex is a crossing point that is not a double (kept exactly).
  bool has_exact_vertices() const noexcept { return exact_count_ != 0; }
  /// The exact point of vertex v (the double point itself for every vertex but exact crossings).
  ExactPoint2 exact_point(VertexId v) const;
  /// Moves every exact vertex to a double (see RoundingReport), so that the mesh in the doubles of
  /// point() is itself a valid constrained Delaunay triangulation with every segment a chain. Throws
  /// gq::Error if a vertex can be neither rounded nor merged (not known to happen).
  RoundingReport round_to_doubles();

  // --- Queries ----------------------------------------------------------------------------------

  /// Vertex ids are 0 .. vertex_count() - 1 (removed vertices keep their id, is_live() false).
  std::size_t vertex_count() const noexcept { return points_.size(); }
  /// The vertex's coordinates; for an exact crossing vertex, the nearest double.
  const Point2& point(VertexId v) const { return points_[v]; }
  VertexKind kind(VertexId v) const { return kinds_[v]; }
  bool is_live(VertexId v) const { return v < points_.size() && kinds_[v] != VertexKind::removed; }
  /// Live vertices.
  std::size_t live_vertex_count() const noexcept { return live_vertices_; }

  /// Triangle ids are 0 .. triangle_slots() - 1; a slot holds a real triangle, a ghost or nothing.
  std::size_t triangle_slots() const noexcept { return tv_.size() / 3; }
  bool is_free_slot(TriangleId t) const { return tv_[3 * t] == no_index; }
  bool is_ghost(TriangleId t) const {
    return tv_[3 * t] == infinite_vertex || tv_[3 * t + 1] == infinite_vertex || tv_[3 * t + 2] == infinite_vertex;
  }
  /// A slot with a real (finite, counterclockwise) triangle.
  bool is_real(TriangleId t) const { return !is_free_slot(t) && !is_ghost(t); }
  std::size_t real_triangle_count() const noexcept { return real_triangles_; }

  VertexId vertex(CornerId c) const { return tv_[c]; }
  CornerId opposite(CornerId c) const { return opp_[c]; }
  static CornerId next(CornerId c) noexcept { return c % 3 == 2 ? c - 2 : c + 1; }
  static CornerId prev(CornerId c) noexcept { return c % 3 == 0 ? c + 2 : c - 1; }
  /// Whether the edge facing corner c is constrained.
  bool is_constrained(CornerId c) const { return !edge_label_.empty() && edge_label_[c] != no_index; }
  /// The input segments the edge facing corner c belongs to (empty when unconstrained).
  std::vector<SegmentId> segments_of(CornerId c) const;
  /// A corner of a triangle (real or ghost) at v, or no_index while the triangulation has no
  /// triangle (all vertices so far collinear). Pre: is_live(v).
  CornerId corner_of(VertexId v) const { return vertex_corner_[v]; }
  /// The corner c with vertex(next(c)) == a and vertex(prev(c)) == b (the edge a -> b, with its
  /// triangle on the left), or no_index when there is no such edge.
  CornerId find_edge(VertexId a, VertexId b) const;

  /// The chain of vertices of input segment s from its first endpoint to its second (empty if the
  /// segment was never inserted or was dropped).
  std::vector<VertexId> segment_chain(SegmentId s) const;
  /// Ids of the segments inserted so far (in increasing order).
  std::vector<SegmentId> segment_ids() const;
  /// The endpoints a segment was inserted with.
  std::array<VertexId, 2> segment_endpoints(SegmentId s) const;

  /// Room for this many more vertices and triangle slots without reallocation (a hint: refinement
  /// that knows roughly how large the mesh will be).
  void reserve(std::size_t more_vertices, std::size_t more_triangles);

  /// The real triangle containing p (inside or on its boundary), or no_index when p lies outside
  /// the convex hull or there is no triangle. Exact; does not modify the triangulation.
  TriangleId locate(const Point2& p) const;
  /// The same, walking from slot `near` (any slot; a near one makes the walk short).
  TriangleId locate(const Point2& p, TriangleId near) const;

  /// The real triangles as vertex triples (counterclockwise), in slot order.
  std::vector<std::array<VertexId, 3>> triangles() const;

  // --- Change log -------------------------------------------------------------------------------

  /// From now on, appends to *log the slot of every triangle (real or ghost) that an operation
  /// writes, created or changed, possibly more than once; nullptr stops it. For an algorithm that
  /// re-examines only what changed (a refinement loop). A slot freed and not written again is not
  /// reported: check is_free_slot(). The log must outlive the recording.
  void record_changes(std::vector<TriangleId>* log) noexcept { changed_ = log; }

 private:
  friend class TriangulationAccess;  // validate() and the tests' white-box checks

  // Storage (see the diagram above).
  std::vector<Point2> points_;
  // Exact crossing vertices: exact_index_[v] indexes exact_ (no_index for double vertices); both are
  // empty until the first one, then exact_index_ has one entry per vertex.
  std::vector<std::uint32_t> exact_index_;
  std::vector<ExactPoint2> exact_;
  std::size_t exact_count_ = 0;  // vertices whose exact_index_ is set
  std::vector<VertexKind> kinds_;
  std::vector<CornerId> vertex_corner_;  // a corner at the vertex, no_index when removed/not yet placed
  std::vector<VertexId> tv_;
  std::vector<CornerId> opp_;
  std::vector<std::uint32_t> edge_label_;  // per corner: no_index, or index into labels_ (empty until a segment)
  std::vector<std::vector<SegmentId>> labels_;  // the segments of each constrained edge (shared by both corners)
  std::vector<std::uint32_t> free_labels_;
  std::vector<TriangleId> free_triangles_;
  std::vector<std::array<VertexId, 2>> segment_ends_;  // per SegmentId; {no_index, no_index} when unused
  // Per SegmentId: 1 once a vertex of its chain may lie off the segment's line (a split point off the
  // edge, or rounding); while 0, every piece lies on the line through the segment's endpoints.
  std::vector<std::uint8_t> bent_;
  std::vector<VertexId> input_map_;
  std::vector<VertexId> pending_;  // vertices waiting for a first non-collinear triple
  std::size_t live_vertices_ = 0;
  std::size_t real_triangles_ = 0;
  CornerId hint_ = no_index;  // where point location starts
  std::vector<TriangleId>* changed_ = nullptr;  // record_changes()
  std::uint64_t walk_rng_ = 0x9e3779b97f4a7c15ull;

  // Scratch (kept to avoid reallocation).
  struct CavityEdge {
    VertexId a, b;
    CornerId outer;
    std::uint32_t label;
  };
  std::vector<std::uint32_t> stack_, cavity_, slots_;
  std::vector<CavityEdge> boundary_;
  std::vector<std::uint8_t> in_cavity_;

  friend struct TriangulationImpl;
};

}  // namespace gq
