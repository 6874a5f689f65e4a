// Delete and Split.
//
// Delete removes a free vertex v with its star and fills the star polygon by ear clipping, preferring
// ears whose circumcircle holds no other polygon vertex (Delaunay triangles of the polygon, Devillers
// 1999), then restores the CDT with Lawson's flips from the new and the rim edges. (Lowering v's
// degree by flips instead fails when v lies on a line between two neighbours, as at the centre of a
// square: no spoke there can be flipped.)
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
  // The star of v, counterclockwise: polygon vertex w[i] and the outer corner across the rim edge
  // w[i] -> w[i+1] (with that edge's label). Hull vertices and constrained spokes are refused.
  std::vector<VertexId> w;
  std::vector<CornerId> outer;
  std::vector<std::uint32_t> label;
  std::vector<TriangleId> star;
  {
    const CornerId start = vertex_corner_[v];
    CornerId c = start;
    do {
      if (tv_[next(c)] == infinite_vertex || tv_[prev(c)] == infinite_vertex)
        throw Error("remove: vertex " + std::to_string(v) + " is on the convex hull");
      if (is_constrained(prev(c)) || is_constrained(next(c)))
        throw Error("remove: vertex " + std::to_string(v) + " is on a constrained edge");
      w.push_back(tv_[next(c)]);
      outer.push_back(opp_[c]);  // c faces the rim edge vertex(next(c)) -> vertex(prev(c))
      label.push_back(Impl::has_labels(*this) ? edge_label_[c] : no_index);
      star.push_back(Impl::tri(c));
      c = next(opp_[next(c)]);
    } while (c != start);
  }
  for (const TriangleId t : star) Impl::free_triangle(*this, t);
  kinds_[v] = VertexKind::removed;
  vertex_corner_[v] = no_index;
  --live_vertices_;

  // Fill the star polygon by ear clipping. The polygon is star-shaped around v, so an ear exists
  // among its strictly convex corners whose triangle holds no other polygon vertex; an ear whose
  // circumcircle holds no other polygon vertex is a Delaunay triangle of the polygon (Devillers
  // 1999) and is preferred. Lawson's flips from the new and rim edges finish the CDT in every case.
  const std::size_t k0 = w.size();
  std::vector<std::size_t> nxt(k0), prv(k0);
  for (std::size_t i = 0; i < k0; ++i) {
    nxt[i] = (i + 1) % k0;
    prv[i] = (i + k0 - 1) % k0;
  }
  std::vector<CornerId> edge_outer = outer;  // for polygon edge i -> nxt[i]
  std::vector<std::uint32_t> edge_label = label;
  std::vector<CornerId> check;
  std::size_t remaining = k0, head = 0;
  auto inside_or_on = [&](VertexId a, VertexId b, VertexId c, VertexId p) {
    return Impl::orient(*this, a, b, p) != Sign::negative && Impl::orient(*this, b, c, p) != Sign::negative &&
           Impl::orient(*this, c, a, p) != Sign::negative;
  };
  // The ear (w[prv i], w[i], w[nxt i]) as triangle (a, b, c): corner 0 faces b -> c (polygon edge
  // i), corner 2 faces a -> b (polygon edge prv i), corner 1 faces c -> a: a new edge, or, for the
  // last triangle (close), polygon edge nxt i.
  auto make = [&](std::size_t i, bool close) {
    const std::size_t ip = prv[i], in = nxt[i];
    const TriangleId t = Impl::new_triangle(*this);
    Impl::set_triangle(*this, t, w[ip], w[i], w[in]);
    Impl::link(*this, 3 * t + 0, edge_outer[i]);
    Impl::link(*this, 3 * t + 2, edge_outer[ip]);
    if (close) Impl::link(*this, 3 * t + 1, edge_outer[in]);
    if (Impl::has_labels(*this)) {
      edge_label_[3 * t + 0] = edge_label[i];
      edge_label_[3 * t + 1] = close ? edge_label[in] : no_index;
      edge_label_[3 * t + 2] = edge_label[ip];
    }
    for (CornerId c = 3 * t; c < 3 * t + 3; ++c)
      if (close || c != 3 * t + 1) check.push_back(c);
    edge_outer[ip] = 3 * t + 1;  // the polygon edge ip -> in is now faced from inside by corner 1
    edge_label[ip] = no_index;
    nxt[ip] = in;
    prv[in] = ip;
    return t;
  };
  std::size_t spins = 0;
  while (remaining > 3) {
    if (++spins > 4 * k0 * k0 + 16) throw Error("remove: no ear found (internal error)");
    std::size_t pick = k0, fallback = k0;
    std::size_t i = head;
    for (std::size_t step = 0; step < remaining && pick == k0; ++step, i = nxt[i]) {
      const VertexId a = w[prv[i]], b = w[i], c = w[nxt[i]];
      if (Impl::orient(*this, a, b, c) != Sign::positive) continue;
      bool clear = true, empty = true;
      for (std::size_t j = nxt[nxt[i]]; j != prv[i] && clear; j = nxt[j]) {
        clear = !inside_or_on(a, b, c, w[j]);
        if (clear && empty && remaining <= 32)
          empty = Impl::in_circle_sign(*this, a, b, c, w[j]) != Sign::positive;
      }
      if (!clear) continue;
      if (fallback == k0) fallback = i;
      if (empty && remaining <= 32) pick = i;
    }
    if (pick == k0) pick = fallback;
    if (pick == k0) throw Error("remove: no ear found (internal error)");
    make(pick, false);
    head = prv[pick];
    --remaining;
  }
  // The last triangle closes the polygon.
  hint_ = 3 * make(head, true);
  Impl::legalize(*this, check);
}

VertexId Triangulation::split(CornerId c, int num, int den) {
  if (c >= tv_.size() || tv_[c] == no_index || !is_constrained(c))
    throw Error("split: corner " + std::to_string(c) + " does not face a constrained edge");
  if (!(den > 0 && num > 0 && num < den)) throw Error("split: the fraction must lie strictly between 0 and 1");
  const VertexId a = tv_[next(c)], b = tv_[prev(c)];
  const PointRef2 pa = Impl::ref(*this, a), pb = Impl::ref(*this, b);
  if (!pa.is_exact() && !pb.is_exact()) return split_at(c, split_point(Segment2{points_[a], points_[b]}, num, den).point);
  // An exact endpoint (a crossing): the double nearest to the exact point of the edge.
  const Rational f = Rational(num) / Rational(den);
  const ExactPoint2 m(pa.rx() + f * (pb.rx() - pa.rx()), pa.ry() + f * (pb.ry() - pa.ry()));
  return split_at(c, m.rounded());
}

VertexId Triangulation::split_at(CornerId c, const Point2& p) {
  if (c >= tv_.size() || tv_[c] == no_index || !is_constrained(c))
    throw Error("split_at: corner " + std::to_string(c) + " does not face a constrained edge");
  if (!is_finite(p)) throw InputError("<input>", 0, "split point", "non-finite coordinate (NaN or Inf)");
  const VertexId a = tv_[next(c)], b = tv_[prev(c)];
  if ((!Impl::ref(*this, a).is_exact() && p == points_[a]) || (!Impl::ref(*this, b).is_exact() && p == points_[b]))
    throw Error("split: the split point coincides with an endpoint (the edge is too short to split)");
  const std::vector<SegmentId> segs = labels_[edge_label_[c]];
  hint_ = c;  // point location starts at the edge (the split point lies next to it)
  // A split point that is a vertex already (an edge of an ulp or so, between crossing vertices):
  // refused like one that is an endpoint.
  if (Impl::locate(*this, p, hint_, walk_rng_).kind == Location::on_vertex)
    throw Error("split: the split point is an existing vertex (the edge is too short to split)");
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
      bent_[s] = 1;  // v is off the segment's line
      Impl::insert_segment_pieces(*this, a, v, s, nullptr);
      Impl::insert_segment_pieces(*this, v, b, s, nullptr);
    }
  }
  return v;
}

}  // namespace gq
