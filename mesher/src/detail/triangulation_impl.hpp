// The internals of gq::Triangulation shared by its source files: storage helpers, the geometric
// questions by vertex index, and the elementary operations (make/free triangles, flip, link).
// Never installed.
#pragma once

#include <gq/kernel/error.hpp>
#include <gq/kernel/exact_point.hpp>
#include <gq/kernel/predicates.hpp>
#include <gq/mesher/triangulation.hpp>

#include <cstdint>
#include <span>
#include <utility>
#include <vector>

namespace gq {

// Where a point lies relative to the triangulation (result of locate()).
struct Location {
  enum Kind : std::uint8_t { inside, on_edge, on_vertex, outside, empty } kind = empty;
  TriangleId triangle = no_index;  // inside / on_edge: a real triangle; outside: a ghost whose
                                   // open half-plane contains the point
  CornerId corner = no_index;      // on_edge: the corner facing that edge; on_vertex: the corner at it
};

struct TriangulationImpl {
  using Tr = Triangulation;

  static constexpr CornerId next(CornerId c) noexcept { return c % 3 == 2 ? c - 2 : c + 1; }
  static constexpr CornerId prev(CornerId c) noexcept { return c % 3 == 0 ? c + 2 : c - 1; }
  static constexpr TriangleId tri(CornerId c) noexcept { return c / 3; }

  // --- geometric questions by index (finite vertices only) ---------------------------------------
  // While no vertex is exact (the common case: no crossing, or every crossing a double), the plain
  // double predicates; otherwise the kernel's predicates on PointRef2, exact for any mix.
  static PointRef2 ref(const Tr& tr, VertexId v) {
    if (tr.exact_count_ != 0) {
      const std::uint32_t i = tr.exact_index_[v];
      if (i != no_index) return tr.exact_[i];
    }
    return tr.points_[v];
  }
  static Sign orient(const Tr& tr, VertexId a, VertexId b, VertexId c) {
    if (tr.exact_count_ == 0) [[likely]]
      return orientation(tr.points_[a], tr.points_[b], tr.points_[c]);
    return orientation(ref(tr, a), ref(tr, b), ref(tr, c));
  }
  static Sign orient(const Tr& tr, VertexId a, VertexId b, const Point2& p) {
    if (tr.exact_count_ == 0) [[likely]]
      return orientation(tr.points_[a], tr.points_[b], p);
    return orientation(ref(tr, a), ref(tr, b), PointRef2(p));
  }
  static Sign orient(const Tr& tr, VertexId a, VertexId b, const ExactPoint2& p) {
    return orientation(ref(tr, a), ref(tr, b), PointRef2(p));
  }
  static Sign in_circle_sign(const Tr& tr, VertexId a, VertexId b, VertexId c, const Point2& p) {
    if (tr.exact_count_ == 0) [[likely]]
      return incircle(tr.points_[a], tr.points_[b], tr.points_[c], p);
    return incircle(ref(tr, a), ref(tr, b), ref(tr, c), PointRef2(p));
  }
  static Sign in_circle_sign(const Tr& tr, VertexId a, VertexId b, VertexId c, const ExactPoint2& p) {
    return incircle(ref(tr, a), ref(tr, b), ref(tr, c), PointRef2(p));
  }
  static Sign in_circle_sign(const Tr& tr, VertexId a, VertexId b, VertexId c, VertexId d) {
    if (tr.exact_count_ == 0) [[likely]]
      return incircle(tr.points_[a], tr.points_[b], tr.points_[c], tr.points_[d]);
    return incircle(ref(tr, a), ref(tr, b), ref(tr, c), ref(tr, d));
  }
  // The generalised in-circle test of Bowyer-Watson with ghost triangles: is p strictly inside the
  // circumcircle of triangle t, where the "circle" of a ghost (a, b, infinite) is the open half-plane
  // left of a -> b plus the open segment ab? (P: Point2 or ExactPoint2.)
  template <class P>
  static bool in_circle(const Tr& tr, TriangleId t, const P& p) {
    const VertexId a = tr.tv_[3 * t], b = tr.tv_[3 * t + 1], c = tr.tv_[3 * t + 2];
    if (a != infinite_vertex && b != infinite_vertex && c != infinite_vertex) [[likely]]
      return in_circle_sign(tr, a, b, c, p) == Sign::positive;
    return in_ghost_circle(tr, a, b, c, PointRef2(p));
  }
  static bool in_ghost_circle(const Tr& tr, VertexId a, VertexId b, VertexId c, PointRef2 p);
  // The same for the vertex opposite the edge facing corner c: is vertex(opp[c]) inside the circle
  // of c's triangle? (Lawson's test; false when the opposite vertex is infinite.)
  static bool edge_is_illegal(const Tr& tr, CornerId c);

  // --- storage ----------------------------------------------------------------------------------
  static bool is_ghost(const Tr& tr, TriangleId t) {
    return tr.tv_[3 * t] == infinite_vertex || tr.tv_[3 * t + 1] == infinite_vertex ||
           tr.tv_[3 * t + 2] == infinite_vertex;
  }
  static TriangleId new_triangle(Tr& tr);
  static void free_triangle(Tr& tr, TriangleId t);
  // Sets the vertices of slot t (a, b, c counterclockwise) and their vertex_corner_ entries, keeping
  // real_triangles_ counted. Does not touch opp_ or labels.
  static void set_triangle(Tr& tr, TriangleId t, VertexId a, VertexId b, VertexId c);
  static void link(Tr& tr, CornerId a, CornerId b) {
    tr.opp_[a] = b;
    tr.opp_[b] = a;
  }
  static bool has_labels(const Tr& tr) { return !tr.edge_label_.empty(); }
  static void ensure_labels(Tr& tr);
  static std::uint32_t new_label(Tr& tr, std::vector<SegmentId> segments);
  static void release_label(Tr& tr, std::uint32_t label);
  // Labels both corners of the edge facing c with (a copy of) label `from` (no_index: unconstrained).
  static void set_edge_label(Tr& tr, CornerId c, std::uint32_t label);
  static void clear_edge_label(Tr& tr, CornerId c);
  static void add_segment_to_edge(Tr& tr, CornerId c, SegmentId s, BuildReport* report);

  // Flips the edge facing corner c (pre: unconstrained, both triangles real, the quadrilateral
  // strictly convex). Returns the corner facing the new edge in one of the new triangles
  // (vertex(c) is then the vertex of that corner... see the definition).
  static CornerId flip(Tr& tr, CornerId c);
  // Lawson's flips from the edges on the stack (corners) until every unconstrained edge reached is
  // locally Delaunay.
  static void legalize(Tr& tr, std::vector<CornerId>& stack);

  // --- point location and insertion --------------------------------------------------------------
  // (P: Point2 or ExactPoint2; instantiated for both in triangulation.cpp.)
  template <class P>
  static Location locate(const Tr& tr, const P& p, CornerId start, std::uint64_t& rng);
  // Inserts a vertex for p at loc (not on_vertex) by Bowyer-Watson and returns it: a new vertex, or
  // `existing` (a vertex already stored with coordinates p but not yet in any triangle).
  template <class P>
  static VertexId insert_at(Tr& tr, const P& p, const Location& loc, VertexKind kind, VertexId existing = no_index);
  // Inserts p inside a real triangle or on an edge between two real triangles by splitting it and
  // Lawson's flips (fewer in-circle tests than a cavity search); no_index (nothing done) for the
  // other locations, which insert_at handles.
  static VertexId insert_by_flips(Tr& tr, const Point2& p, const Location& loc, VertexKind kind);
  static VertexId insert_outside_by_flips(Tr& tr, const Point2& p, const Location& loc, VertexKind kind);
  // Lawson's flips from the corners on stack_ (all at v, facing the edges opposite v).
  static void flip_from(Tr& tr, VertexId v);
  static VertexId add_vertex(Tr& tr, const Point2& p, VertexKind kind);
  // Stores p as the exact point of v (nothing when p is a double: then it is points_[v] already).
  static void set_exact(Tr& tr, VertexId v, const ExactPoint2& p);
  static void clear_exact(Tr& tr, VertexId v);
  // Inserts p while the triangulation has no triangle yet (collects points until a non-collinear
  // triple exists). Returns the vertex.
  static VertexId insert_pending(Tr& tr, const Point2& p, VertexKind kind);
  static VertexId insert_point(Tr& tr, const Point2& p, VertexKind kind, bool* created = nullptr);

  // --- segments ---------------------------------------------------------------------------------
  static void insert_segment_pieces(Tr& tr, VertexId a, VertexId b, SegmentId s, BuildReport* report);
  // Leaves exactly one simple path of edges carrying s from its first endpoint to its second.
  static void simplify_chain(Tr& tr, SegmentId s);

  // --- rounding (rounding.cpp) ---------------------------------------------------------------------
  // Moves exact vertices to doubles one by one, or merges clusters of them; false if some are left.
  static bool round_locally(Tr& tr, RoundingReport& report);
  // Snap rounding of the whole arrangement: every vertex at its double (exact ones rounded, equal
  // ones merged), every segment a polyline through the doubles of the vertices on it and of the
  // crossing vertices whose rounding cell it passes through, built afresh. Vertex ids change.
  static void snap_rebuild(Tr& tr, RoundingReport& report);
  // Merges the exact vertex v, with every exact vertex joined to it by edges that rounds to the same
  // double (or within `reach` ulps of it), into one vertex (snap rounding); false, changing nothing, when no choice of the merged
  // vertex keeps every triangle strictly counterclockwise. The merged vertex goes to `touched`.
  static bool merge_cluster(Tr& tr, VertexId v, int reach, const std::vector<std::pair<VertexId, ExactPoint2>>& originals,
                            RoundingReport& report, std::vector<VertexId>& touched);
};

// Exact tests on points of either kind (plain doubles take the kernel's double predicates).
bool strictly_between(PointRef2 a, PointRef2 b, PointRef2 c);  // b in the open segment ac
bool between_on_line(PointRef2 a, PointRef2 b, PointRef2 c);   // the same, pre: a, b, c collinear
Sign dot_sign(PointRef2 a, PointRef2 b, PointRef2 c);           // sign of (a - b) . (c - b)
Sign compare_squared_distance(PointRef2 p, PointRef2 q, PointRef2 r, PointRef2 s);

// Deterministic xorshift for the stochastic walk.
inline std::uint32_t next_random(std::uint64_t& state) noexcept {
  state ^= state << 13;
  state ^= state >> 7;
  state ^= state << 17;
  return static_cast<std::uint32_t>(state >> 32);
}

// The index of cell (x, y) of the 2^16 x 2^16 grid along the Hilbert curve (spatial_sort.cpp).
std::uint32_t hilbert_cell_index(std::uint32_t x, std::uint32_t y);

// Spatial order for batch insertion (spatial_sort.cpp): a permutation of 0 .. points.size() - 1,
// rounds of a biased randomized insertion order, Hilbert-curve order inside each round.
// threads >= 2: on two threads for large inputs (the same permutation).
std::vector<std::uint32_t> spatial_order(std::span<const Point2> points, std::uint64_t seed, unsigned threads = 1);

}  // namespace gq
