// Delete and Split.
//
// Delete removes a free vertex v by lowering its degree with flips until three triangles remain,
// merging those into one, and restoring the CDT with Lawson's flips from the edges that changed. A
// spoke v - w can be flipped when its two triangles form a strictly convex quadrilateral; among those
// the one whose new triangle (the "ear" u, w, x) has no other neighbour of v in its circumcircle is
// preferred (such an ear is a Delaunay triangle of the star polygon, Devillers 1999), which usually
// leaves nothing for Lawson's flips to do.
//
// Split puts a vertex on a constrained edge at a fraction of its length (or at a given point) and
// makes both halves carry the edge's segments.
#include <gq/kernel/constructions.hpp>
#include <gq/kernel/error.hpp>
#include <gq/kernel/predicates.hpp>
#include <gq/mesher/triangulation.hpp>

#include <string>

#include "detail/triangulation_impl.hpp"

namespace gq {

using Impl = TriangulationImpl;

void Triangulation::remove(VertexId v) {
  if (v >= points_.size() || kinds_[v] != VertexKind::free)
    throw Error("remove: vertex " + std::to_string(v) + " is not a live free vertex");
  if (vertex_corner_[v] == no_index) {
    // Still pending (no triangle yet): just drop it from the pending list.
    std::erase(pending_, v);
    kinds_[v] = VertexKind::removed;
    --live_vertices_;
    return;
  }
  // The star of v: corners at v, counterclockwise; refuse hull vertices and constrained spokes.
  std::vector<CornerId> star;
  {
    const CornerId start = vertex_corner_[v];
    CornerId c = start;
    do {
      if (tv_[next(c)] == infinite_vertex || tv_[prev(c)] == infinite_vertex)
        throw Error("remove: vertex " + std::to_string(v) + " is on the convex hull");
      if (is_constrained(prev(c)) || is_constrained(next(c)))
        throw Error("remove: vertex " + std::to_string(v) + " is on a constrained edge");
      star.push_back(c);
      c = next(opp_[next(c)]);
    } while (c != start);
  }
  std::vector<std::pair<VertexId, VertexId>> changed;  // edges to check afterwards: the star's rim
  for (const CornerId c : star) changed.emplace_back(tv_[next(c)], tv_[prev(c)]);  // and the diagonals
  std::size_t spins = 0;
  while (star.size() > 3) {
    const std::size_t k = star.size();
    if (++spins > 4 * k * k + 64) throw Error("remove: degree reduction did not converge (internal error)");
    // Neighbours in counterclockwise order: w[i] = vertex(next(star[i])).
    std::vector<VertexId> w(k);
    for (std::size_t i = 0; i < k; ++i) w[i] = tv_[next(star[i])];
    std::size_t pick = k, fallback = k;
    for (std::size_t i = 0; i < k && pick == k; ++i) {
      const VertexId u = w[(i + k - 1) % k], m = w[i], x = w[(i + 1) % k];
      if (Impl::orient(*this, u, m, x) != Sign::positive) continue;
      if (Impl::orient(*this, v, u, x) != Sign::positive) continue;
      if (fallback == k) fallback = i;
      if (k > 24) break;  // large stars: any flippable ear, Lawson's flips finish the job
      bool empty = true;
      for (std::size_t j = 0; j < k && empty; ++j) {
        if (j == i || j == (i + 1) % k || j == (i + k - 1) % k) continue;
        empty = incircle(points_[u], points_[m], points_[x], points_[w[j]]) != Sign::positive;
      }
      if (empty) pick = i;
    }
    if (pick == k) pick = fallback;
    if (pick == k) throw Error("remove: no flippable spoke (internal error)");
    // The spoke v -> w[pick] is the edge facing next(star[pick]) ... in triangle (v, w[pick-1],
    // w[pick]) it is faced by corner at w[pick-1]: that triangle's corner at v is star[pick - 1].
    const CornerId before = star[(pick + k - 1) % k];
    const CornerId spoke = next(before);  // faces w[pick] -> v? vertex(next(spoke)) = w[pick], prev = v
    const VertexId u = w[(pick + k - 1) % k], x = w[(pick + 1) % k];
    Impl::flip(*this, spoke);
    changed.emplace_back(u, x);
    // Rebuild the star (two corners changed).
    star.clear();
    const CornerId start = vertex_corner_[v];
    CornerId c = start;
    do {
      star.push_back(c);
      c = next(opp_[next(c)]);
    } while (c != start);
  }
  // Three triangles (v, a, b), (v, b, c), (v, c, a): merge into (a, b, c).
  const CornerId c0 = star[0], c1 = star[1], c2 = star[2];
  const VertexId a = tv_[next(c0)], b = tv_[next(c1)], c = tv_[next(c2)];
  // Outer edges: in (v, a, b) the edge a -> b faces the corner at v.
  const CornerId oab = opp_[c0], obc = opp_[c1], oca = opp_[c2];
  std::uint32_t lab = no_index, lbc = no_index, lca = no_index;
  if (Impl::has_labels(*this)) {
    lab = edge_label_[c0];
    lbc = edge_label_[c1];
    lca = edge_label_[c2];
  }
  const TriangleId t = Impl::tri(c0);
  Impl::free_triangle(*this, Impl::tri(c1));
  Impl::free_triangle(*this, Impl::tri(c2));
  tv_[3 * t] = tv_[3 * t + 1] = tv_[3 * t + 2] = no_index;
  --real_triangles_;
  Impl::set_triangle(*this, t, a, b, c);
  // Edge a -> b faces c (corner 2), b -> c faces a (corner 0), c -> a faces b (corner 1).
  Impl::link(*this, 3 * t + 2, oab);
  Impl::link(*this, 3 * t + 0, obc);
  Impl::link(*this, 3 * t + 1, oca);
  if (Impl::has_labels(*this)) {
    edge_label_[3 * t + 2] = lab;
    edge_label_[3 * t + 0] = lbc;
    edge_label_[3 * t + 1] = lca;
  }
  vertex_corner_[v] = no_index;
  kinds_[v] = VertexKind::removed;
  --live_vertices_;
  hint_ = 3 * t;
  std::vector<CornerId> stack;
  stack.push_back(3 * t);
  stack.push_back(3 * t + 1);
  stack.push_back(3 * t + 2);
  for (const auto& [p, q] : changed) {
    const CornerId e = find_edge(p, q);
    if (e != no_index) stack.push_back(e);
  }
  Impl::legalize(*this, stack);
}

VertexId Triangulation::split(CornerId c, int num, int den) {
  if (c >= tv_.size() || tv_[c] == no_index || !is_constrained(c))
    throw Error("split: corner " + std::to_string(c) + " does not face a constrained edge");
  if (!(den > 0 && num > 0 && num < den)) throw Error("split: the fraction must lie strictly between 0 and 1");
  const VertexId a = tv_[next(c)], b = tv_[prev(c)];
  const Approx2 m = split_point(Segment2{points_[a], points_[b]}, num, den);
  return split_at(c, m.point);
}

VertexId Triangulation::split_at(CornerId c, const Point2& p) {
  if (c >= tv_.size() || tv_[c] == no_index || !is_constrained(c))
    throw Error("split_at: corner " + std::to_string(c) + " does not face a constrained edge");
  if (!is_finite(p)) throw InputError("<input>", 0, "split point", "non-finite coordinate (NaN or Inf)");
  const VertexId a = tv_[next(c)], b = tv_[prev(c)];
  if (p == points_[a] || p == points_[b])
    throw Error("split: the split point coincides with an endpoint (the edge is too short to split)");
  const std::vector<SegmentId> segs = labels_[edge_label_[c]];
  const VertexId v = Impl::insert_point(*this, p, VertexKind::split);
  // On the edge exactly: the insertion split it and both halves carry its segments. Otherwise the
  // edge is still there: reroute its segments through v.
  CornerId e = find_edge(a, b);
  if (e == no_index) e = find_edge(b, a);
  if (e != no_index && is_constrained(e)) {
    Impl::clear_edge_label(*this, e);
    {
      std::vector<CornerId> stack{e, opp_[e]};
      Impl::legalize(*this, stack);
    }
    for (const SegmentId s : segs) {
      Impl::insert_segment_pieces(*this, a, v, s, nullptr);
      Impl::insert_segment_pieces(*this, v, b, s, nullptr);
    }
  }
  return v;
}

}  // namespace gq
