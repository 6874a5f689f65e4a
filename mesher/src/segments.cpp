// Constraints: inserting a segment as a chain of constrained edges, Build, and the chain queries.
//
// A segment a -> b is inserted piece by piece from a work list. From a, the triangle whose wedge at a
// holds the direction of b tells what comes next: b itself (the edge exists: label it), a vertex on
// the open segment (label that edge, continue from the vertex), or an edge crossed by the segment.
// The crossed edges are collected walking toward b until b or a vertex on the segment; if one of them
// is constrained, the two segments cross: their crossing point is inserted (rounded to the nearest
// double), and both are rerouted through it as new pieces of the work list. Otherwise the crossed
// edges are flipped away (Sloan 1993: flip any crossed edge whose quadrilateral is convex until none
// crosses), the new edge is labelled, and the edges the flips created are made Delaunay again by
// Lawson's flips. Every test is exact.
#include <gq/kernel/constructions.hpp>
#include <gq/kernel/error.hpp>
#include <gq/kernel/number_types.hpp>
#include <gq/kernel/predicates.hpp>
#include <gq/mesher/triangulation.hpp>

#include <algorithm>
#include <cmath>
#include <deque>
#include <map>
#include <set>
#include <string>
#include <unordered_map>

#include "detail/triangulation_impl.hpp"

namespace gq {

using Impl = TriangulationImpl;

namespace {

struct Piece {
  VertexId a, b;
  SegmentId s;
};

// Whether p lies strictly between a and b in the direction of the segment A -> B (exact): its
// projection on that direction is strictly between theirs (a and b in either order).
bool strictly_ahead(const Point2& p, const Point2& a, const Point2& b, const Point2& A, const Point2& B) {
  const Rational dx = to_rational(B.x) - to_rational(A.x), dy = to_rational(B.y) - to_rational(A.y);
  const Rational px = to_rational(p.x), py = to_rational(p.y);
  const Rational from_a = (px - to_rational(a.x)) * dx + (py - to_rational(a.y)) * dy;
  const Rational from_b = (px - to_rational(b.x)) * dx + (py - to_rational(b.y)) * dy;
  return (from_a > 0 && from_b < 0) || (from_a < 0 && from_b > 0);
}


}  // namespace

void Impl::insert_segment_pieces(Tr& tr, VertexId a0, VertexId b0, SegmentId s0, BuildReport* report) {
  ensure_labels(tr);
  std::vector<Piece> work{{a0, b0, s0}};
  std::size_t guard = 0;
  const std::size_t limit = 1000000 + 64 * tr.points_.size();
  std::vector<std::pair<VertexId, VertexId>> crossed;
  std::deque<std::pair<VertexId, VertexId>> queue;
  std::vector<std::pair<VertexId, VertexId>> created;
  std::vector<CornerId> legal;
  // Segments that were routed through an existing vertex: only they can have a detour to remove.
  std::set<SegmentId> touched;

  while (!work.empty()) {
    if (++guard > limit)
      throw Error("insert_segment: segment " + std::to_string(s0) + " did not converge (internal error)");
    const Piece piece = work.back();
    work.pop_back();
    const VertexId a = piece.a, b = piece.b;
    const SegmentId s = piece.s;
    if (a == b) continue;
    const Point2& pa = tr.points_[a];
    const Point2& pb = tr.points_[b];

    // Step 1: the wedge at a that holds b.
    CornerId exit = no_index;  // the corner facing the first crossed edge
    bool done = false;
    {
      const CornerId start = tr.vertex_corner_[a];
      CornerId c = start;
      do {
        const VertexId x = tr.tv_[next(c)], y = tr.tv_[prev(c)];
        if (x != infinite_vertex && y != infinite_vertex) {
          if (x == b) {
            add_segment_to_edge(tr, prev(c), s, report);
            done = true;
            break;
          }
          if (y == b) {
            add_segment_to_edge(tr, next(c), s, report);
            done = true;
            break;
          }
          const Sign ox = orient(tr, a, x, b), oy = orient(tr, a, y, b);
          if (ox == Sign::zero && strictly_between(pa, tr.points_[x], pb)) {
            if (report != nullptr && s == s0 && tr.kinds_[x] == VertexKind::input) ++report->vertices_on_segments;
            add_segment_to_edge(tr, prev(c), s, report);
            work.push_back({x, b, s});
            done = true;
            break;
          }
          if (oy == Sign::zero && strictly_between(pa, tr.points_[y], pb)) {
            if (report != nullptr && s == s0 && tr.kinds_[y] == VertexKind::input) ++report->vertices_on_segments;
            add_segment_to_edge(tr, next(c), s, report);
            work.push_back({y, b, s});
            done = true;
            break;
          }
          if (ox == Sign::positive && oy == Sign::negative) {
            exit = c;
            break;
          }
        }
        c = next(tr.opp_[next(c)]);
      } while (c != start);
    }
    if (done) continue;
    if (exit == no_index)
      throw Error("insert_segment: no triangle at vertex " + std::to_string(a) + " faces vertex " +
                  std::to_string(b) + " (internal error)");

    // Step 2: walk across the crossed edges. x is right of a -> b, y left.
    crossed.clear();
    CornerId c = exit;
    VertexId end = no_index;
    bool crossing = false;
    for (;;) {
      const VertexId x = tr.tv_[next(c)], y = tr.tv_[prev(c)];
      if (tr.is_constrained(c)) {
        crossing = true;
        break;
      }
      crossed.emplace_back(x, y);
      const CornerId o = tr.opp_[c];
      const VertexId z = tr.tv_[o];
      if (z == infinite_vertex) throw Error("insert_segment: segment leaves the convex hull (internal error)");
      if (z == b) {
        end = b;
        break;
      }
      const Sign oz = orient(tr, a, b, z);
      if (oz == Sign::zero) {
        if (report != nullptr && s == s0 && tr.kinds_[z] == VertexKind::input) ++report->vertices_on_segments;
        end = z;
        break;
      }
      c = oz == Sign::positive ? next(o) : prev(o);
    }

    if (crossing) {
      // The piece a -> b crosses the constrained edge x - y. The new vertex is the double nearest to
      // the crossing of the two input segments, when they cross properly and that double is not a
      // vertex yet (so in general position every crossing vertex is the rounded exact crossing).
      // Otherwise it is the rounded crossing of the two pieces: an input crossing that rounds onto
      // an existing vertex may lie behind a piece, and rerouting through it would go back and forth
      // between nearly concurrent segments without end. The first rule applies at most once per pair
      // of segments, so it cannot cycle either.
      const VertexId x = tr.tv_[next(c)], y = tr.tv_[prev(c)];
      const std::vector<SegmentId> others = tr.labels_[tr.edge_label_[c]];
      std::optional<Approx2> cp;
      bool is_new = false;
      VertexId v = no_index;
      {
        const auto& es = tr.segment_ends_[s];
        const auto& et = tr.segment_ends_[others.front()];
        const Segment2 ss{tr.points_[es[0]], tr.points_[es[1]]}, st{tr.points_[et[0]], tr.points_[et[1]]};
        if (classify(ss, st).relation == SegmentRelation::proper_crossing) {
          cp = intersection(ss, st);
          // ... and strictly inside both pieces along their segments' directions, so the chains stay
          // in order along their segments.
          if (cp && strictly_ahead(cp->point, pa, pb, ss.a, ss.b) &&
              strictly_ahead(cp->point, tr.points_[x], tr.points_[y], st.a, st.b)) {
            const Location loc = locate(tr, cp->point, tr.hint_, tr.walk_rng_);
            if (loc.kind != Location::on_vertex && loc.kind != Location::outside) {
              v = insert_at(tr, cp->point, loc, VertexKind::crossing);
              is_new = true;
            }
          }
        }
      }
      if (v == no_index) {
        cp = intersection(Segment2{pa, pb}, Segment2{tr.points_[x], tr.points_[y]});
        if (!cp) throw Error("insert_segment: crossing without a crossing point (internal error)");
        v = insert_point(tr, cp->point, VertexKind::crossing, &is_new);
      }
      if (report != nullptr && is_new) {
        ++report->crossings;
        report->max_crossing_rounding = std::max(report->max_crossing_rounding, cp->error);
      }
      if (v != x && v != y) {
        CornerId e = tr.find_edge(x, y);
        if (e == no_index) e = tr.find_edge(y, x);
        if (e != no_index && tr.is_constrained(e)) {
          // v is off the edge: reroute the crossed constraint through v.
          const std::vector<SegmentId> segs = tr.labels_[tr.edge_label_[e]];
          clear_edge_label(tr, e);
          // The edge shielded its far side from v's insertion: restore the Delaunay property there.
          legal.assign({e, tr.opp_[e]});
          legalize(tr, legal);
          for (const SegmentId t : segs) {
            work.push_back({v, y, t});
            work.push_back({x, v, t});
            if (!is_new) touched.insert(t);
          }
        }
      }
      if (!is_new) {
        touched.insert(s);
        for (const SegmentId t : others) touched.insert(t);
      }
      work.push_back({v, b, s});
      work.push_back({a, v, s});
      continue;
    }

    // Step 3: flip the crossed edges away (Sloan).
    queue.assign(crossed.begin(), crossed.end());
    created.clear();
    std::size_t spins = 0;
    while (!queue.empty()) {
      if (++spins > 64 * (crossed.size() + 4) * (crossed.size() + 4))
        throw Error("insert_segment: edge recovery did not converge (internal error)");
      const auto [x, y] = queue.front();
      queue.pop_front();
      const CornerId e = tr.find_edge(x, y);
      if (e == no_index) throw Error("insert_segment: lost a crossed edge (internal error)");
      const VertexId w1 = tr.tv_[e], w2 = tr.tv_[tr.opp_[e]];
      if (orient(tr, w1, x, w2) == Sign::positive && orient(tr, w2, y, w1) == Sign::positive) {
        flip(tr, e);
        const Sign s1 = orient(tr, a, end, w1), s2 = orient(tr, a, end, w2);
        if ((s1 == Sign::positive && s2 == Sign::negative) || (s1 == Sign::negative && s2 == Sign::positive))
          queue.emplace_back(w1, w2);
        else
          created.emplace_back(w1, w2);
      } else {
        queue.emplace_back(x, y);
      }
    }
    const CornerId ae = tr.find_edge(a, end);
    if (ae == no_index) throw Error("insert_segment: edge recovery failed (internal error)");
    add_segment_to_edge(tr, ae, s, report);
    legal.clear();
    for (const auto& [u, w] : created) {
      if ((u == a && w == end) || (u == end && w == a)) continue;
      const CornerId k = tr.find_edge(u, w);
      if (k != no_index) legal.push_back(k);
    }
    legalize(tr, legal);
    if (end != b) work.push_back({end, b, s});
  }
  // Rerouting through rounded crossing points can leave a segment's labelled edges with a detour
  // that doubles back (a -> v -> w -> v -> b). Keep one simple path per segment.
  for (const SegmentId t : touched) simplify_chain(tr, t);
}

void Impl::simplify_chain(Tr& tr, SegmentId s) {
  const auto [a, b] = tr.segment_ends_[s];
  if (a == no_index) return;
  auto carries = [&](CornerId e) {
    if (!tr.is_constrained(e)) return false;
    const auto& segs = tr.labels_[tr.edge_label_[e]];
    return std::binary_search(segs.begin(), segs.end(), s);
  };
  // Breadth-first search from a over the edges carrying s.
  std::unordered_map<VertexId, VertexId> parent{{a, a}};
  std::vector<VertexId> queue{a};
  std::vector<std::pair<VertexId, VertexId>> edges;  // every edge carrying s, once
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const VertexId u = queue[head];
    const CornerId start = tr.vertex_corner_[u];
    CornerId c = start;
    do {
      const VertexId x = tr.tv_[next(c)];
      if (x != infinite_vertex && carries(prev(c))) {
        if (u < x || parent.count(x) == 0) edges.emplace_back(u, x);
        if (parent.emplace(x, u).second) queue.push_back(x);
      }
      c = next(tr.opp_[next(c)]);
    } while (c != start);
  }
  if (parent.count(b) == 0) return;  // validate() reports a broken chain
  std::set<std::pair<VertexId, VertexId>> keep;
  for (VertexId v = b; v != a; v = parent[v]) keep.insert({std::min(v, parent[v]), std::max(v, parent[v])});
  std::vector<CornerId> legal;
  for (const auto& [u, x] : edges) {
    if (keep.count({std::min(u, x), std::max(u, x)}) != 0) continue;
    const CornerId e = tr.find_edge(u, x);
    if (e == no_index || !carries(e)) continue;
    auto& segs = tr.labels_[tr.edge_label_[e]];
    segs.erase(std::find(segs.begin(), segs.end(), s));
    if (segs.empty()) {
      clear_edge_label(tr, e);
      legal.push_back(e);
      legal.push_back(tr.opp_[e]);
    }
  }
  legalize(tr, legal);
}

bool Triangulation::insert_segment(VertexId a, VertexId b, SegmentId segment, BuildReport* report) {
  if (!is_live(a) || !is_live(b)) throw Error("insert_segment: endpoint is not a live vertex");
  if (segment == no_index) throw Error("insert_segment: segment id no_index is reserved");
  if (a == b) return false;
  if (real_triangles_ == 0)
    throw Error("insert_segment: the triangulation has no triangle yet (all vertices collinear)");
  if (segment_ends_.size() <= segment) segment_ends_.resize(static_cast<std::size_t>(segment) + 1, {no_index, no_index});
  auto& ends = segment_ends_[segment];
  if (ends[0] != no_index && (ends[0] != a || ends[1] != b))
    throw Error("insert_segment: segment id " + std::to_string(segment) + " is already used for other endpoints");
  ends = {a, b};
  Impl::insert_segment_pieces(*this, a, b, segment, report);
  return true;
}

std::vector<VertexId> Triangulation::segment_chain(SegmentId s) const {
  std::vector<VertexId> chain;
  if (s >= segment_ends_.size() || segment_ends_[s][0] == no_index) return chain;
  const VertexId a = segment_ends_[s][0], b = segment_ends_[s][1];
  chain.push_back(a);
  VertexId u = a, from = no_index;
  while (u != b && chain.size() <= points_.size()) {
    const CornerId start = vertex_corner_[u];
    CornerId c = start;
    VertexId step = no_index;
    do {
      const CornerId e = prev(c);  // faces the edge u -> vertex(next(c))
      const VertexId x = tv_[next(c)];
      if (x != infinite_vertex && x != from && is_constrained(e)) {
        const auto& segs = labels_[edge_label_[e]];
        if (std::binary_search(segs.begin(), segs.end(), s)) {
          step = x;
          break;
        }
      }
      c = next(opp_[next(c)]);
    } while (c != start);
    if (step == no_index) break;  // broken chain: validate() reports it
    chain.push_back(step);
    from = u;
    u = step;
  }
  return chain;
}

std::vector<SegmentId> Triangulation::segment_ids() const {
  std::vector<SegmentId> ids;
  for (std::size_t s = 0; s < segment_ends_.size(); ++s)
    if (segment_ends_[s][0] != no_index) ids.push_back(static_cast<SegmentId>(s));
  return ids;
}

std::array<VertexId, 2> Triangulation::segment_endpoints(SegmentId s) const {
  if (s >= segment_ends_.size()) return {no_index, no_index};
  return segment_ends_[s];
}

Triangulation Triangulation::build(std::span<const Point2> points, std::span<const std::array<std::uint32_t, 2>> segments,
                                   BuildReport* report, const Budget& budget) {
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!is_finite(points[i]))
      throw InputError("<input>", 0, "vertex " + std::to_string(i), "non-finite coordinate (NaN or Inf)");
  for (std::size_t i = 0; i < segments.size(); ++i)
    for (const std::uint32_t e : segments[i])
      if (e >= points.size())
        throw InputError("<input>", 0, "segment " + std::to_string(i),
                         "endpoint " + std::to_string(e) + " is not a vertex (there are " +
                             std::to_string(points.size()) + ")");
  BuildReport local;
  BuildReport& rep = report != nullptr ? *report : local;
  Triangulation tr;
  tr.input_map_.assign(points.size(), no_index);
  tr.insert(points, tr.input_map_, VertexKind::input, budget);
  constexpr std::size_t max_warnings = 20;
  auto warn = [&](std::string line) {
    if (rep.warnings.size() < max_warnings) rep.warnings.push_back(std::move(line));
  };
  {
    // Duplicates: an input index whose vertex was created for an earlier index.
    std::vector<std::uint32_t> first(points.size() == 0 ? 0 : tr.points_.size(), no_index);
    for (std::size_t i = 0; i < points.size(); ++i) {
      const VertexId v = tr.input_map_[i];
      if (first[v] == no_index) {
        first[v] = static_cast<std::uint32_t>(i);
      } else {
        ++rep.duplicate_vertices;
        warn("vertex " + std::to_string(i) + " duplicates vertex " + std::to_string(first[v]) + ": merged");
      }
    }
  }
  if (!segments.empty() && tr.real_triangles_ == 0 && tr.points_.size() >= 2) {
    throw InputError("<input>", 0, "segments",
                     "all vertices are collinear: there is no triangle to carry the segments");
  }
  std::map<std::pair<VertexId, VertexId>, SegmentId> seen;  // endpoints (sorted) -> first segment
  const std::size_t check_every = 256;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (budget.progress && i % check_every == 0 && !budget.progress(1.0))
      throw Cancelled("Triangulation::build: cancelled by the progress callback");
    // Checked between segments, so every inserted segment is complete (a segment's own crossings can
    // take the count past the limit by the number of crossings on it).
    if (budget.max_vertices != 0 && tr.points_.size() >= budget.max_vertices)
      throw Cancelled("Triangulation::build: the vertex budget (" + std::to_string(budget.max_vertices) +
                      ") ran out while inserting segments");
    const VertexId a = tr.input_map_[segments[i][0]], b = tr.input_map_[segments[i][1]];
    if (a == b) {
      ++rep.zero_length_segments;
      warn("segment " + std::to_string(i) + " has zero length: dropped");
      continue;
    }
    const auto [it, first] = seen.emplace(std::pair{std::min(a, b), std::max(a, b)}, static_cast<SegmentId>(i));
    if (!first) {
      ++rep.duplicate_segments;
      warn("segment " + std::to_string(i) + " repeats segment " + std::to_string(it->second) + ": both share one chain");
      // Label the earlier segment's chain, not a second walk along it: that chain may bend by an ulp
      // at rounded crossings, and a new walk would cross it again and again.
      const std::vector<VertexId> chain = tr.segment_chain(it->second);
      if (chain.size() >= 2 && chain.back() == tr.segment_ends_[it->second][1]) {
        const auto id = static_cast<SegmentId>(i);
        if (tr.segment_ends_.size() <= id) tr.segment_ends_.resize(static_cast<std::size_t>(id) + 1, {no_index, no_index});
        tr.segment_ends_[id] = {a, b};
        for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
          CornerId e = tr.find_edge(chain[k], chain[k + 1]);
          if (e == no_index) e = tr.find_edge(chain[k + 1], chain[k]);
          Impl::add_segment_to_edge(tr, e, id, nullptr);
        }
        continue;
      }
    }
    tr.insert_segment(a, b, static_cast<SegmentId>(i), &rep);
  }
  // How far the chains stray from their segments: the rounding of crossing points, compounded where a
  // piece that was already rerouted is crossed again.
  for (const SegmentId s : tr.segment_ids()) {
    const auto [a, b] = tr.segment_ends_[s];
    const Point2 pa = tr.points_[a], pb = tr.points_[b];
    const Vector2 ab = pb - pa;
    const double len = length(ab);
    for (const VertexId v : tr.segment_chain(s)) {
      if (tr.kinds_[v] == VertexKind::input) continue;
      const double dist = std::fabs(cross(ab, tr.points_[v] - pa)) / len;
      rep.max_chain_deviation = std::max(rep.max_chain_deviation, dist);
    }
  }
  const std::size_t total = rep.duplicate_vertices + rep.zero_length_segments + rep.duplicate_segments;
  if (total > rep.warnings.size() && rep.warnings.size() == max_warnings)
    rep.warnings.push_back("... and more (see the counts)");
  return tr;
}

}  // namespace gq
