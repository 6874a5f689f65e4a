// Constraints: inserting a segment as a chain of constrained edges, Build, and the chain queries.
//
// A segment a -> b is inserted piece by piece from a work list. From a, the triangle whose wedge at a
// holds the direction of b tells what comes next: b itself (the edge exists: label it), a vertex on
// the open segment (label that edge, continue from the vertex), or an edge crossed by the segment.
// The crossed edges are collected walking toward b until b or a vertex on the segment; if one of them
// is constrained, the two segments cross: their exact crossing point is inserted on that edge
// (which splits it), and the piece goes on from there. Crossing vertices are kept exactly (see
// rounding.cpp), so every piece lies exactly on its segment and each pair of segments crosses at
// most once: insertion always ends. Otherwise the crossed
// edges are flipped away (Sloan 1993: flip any crossed edge whose quadrilateral is convex until none
// crosses), the new edge is labelled, and the edges the flips created are made Delaunay again by
// Lawson's flips. Every test is exact.
#include <gq/kernel/error.hpp>
#include <gq/kernel/number_types.hpp>
#include <gq/kernel/predicates.hpp>
#include <gq/mesher/triangulation.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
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

// The crossing point of the lines a b and x y (pre: they cross), exactly:
// a + t (b - a) with t = cross(x - a, y - x) / cross(b - a, y - x).
ExactPoint2 crossing_point(PointRef2 a, PointRef2 b, PointRef2 x, PointRef2 y) {
  const Rational ax = a.rx(), ay = a.ry();
  const Rational dx = b.rx() - ax, dy = b.ry() - ay;
  const Rational ex = y.rx() - x.rx(), ey = y.ry() - x.ry();
  const Rational fx = x.rx() - ax, fy = x.ry() - ay;
  const Rational den = dx * ey - dy * ex;
  if (den == 0) throw Error("insert_segment: parallel pieces cross (internal error)");
  const Rational t = (fx * ey - fy * ex) / den;
  return ExactPoint2(ax + t * dx, ay + t * dy);
}

// v = mant 2^exp exactly, mant an integer (0 for v == 0).
void split_double(double v, std::int64_t& mant, int& exp) {
  if (v == 0) {
    mant = 0;
    exp = 0;
    return;
  }
  int e = 0;
  const double f = std::frexp(v, &e);  // v = f 2^e, 0.5 <= |f| < 1 (subnormals too)
  mant = static_cast<std::int64_t>(std::ldexp(f, 53));
  exp = e - 53;
}

// The crossing point of the lines AB and CD (pre: not parallel) from double points, exactly: every
// coordinate scaled to an integer by one common power of two, Cramer's rule in integers, and one
// reduction per coordinate at the end.
ExactPoint2 line_crossing(const Point2& A, const Point2& B, const Point2& C, const Point2& D) {
  const double v[8] = {A.x, A.y, B.x, B.y, C.x, C.y, D.x, D.y};
  std::int64_t m[8];
  int e[8];
  int emin = std::numeric_limits<int>::max();
  for (int i = 0; i < 8; ++i) {
    split_double(v[i], m[i], e[i]);
    if (m[i] != 0) emin = std::min(emin, e[i]);
  }
  Integer I[8];
  for (int i = 0; i < 8; ++i) {
    I[i] = m[i];
    if (m[i] != 0) I[i] <<= static_cast<unsigned>(e[i] - emin);
  }
  const Integer rx = I[2] - I[0], ry = I[3] - I[1], qx = I[6] - I[4], qy = I[7] - I[5];
  const Integer wx = I[4] - I[0], wy = I[5] - I[1];
  Integer den = rx * qy - ry * qx;
  const Integer num = wx * qy - wy * qx;
  if (den == 0) throw Error("insert_segment: parallel segments cross (internal error)");
  Integer xn = I[0] * den + num * rx, yn = I[1] * den + num * ry;
  if (den < 0) {
    den = -den;
    xn = -xn;
    yn = -yn;
  }
  // Undo the scaling: times 2^emin.
  if (emin >= 0) {
    xn <<= static_cast<unsigned>(emin);
    yn <<= static_cast<unsigned>(emin);
  } else {
    den <<= static_cast<unsigned>(-emin);
  }
  return ExactPoint2(Rational(xn, den), Rational(yn, den));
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

  while (!work.empty()) {
    if (++guard > limit)
      throw Error("insert_segment: segment " + std::to_string(s0) + " did not converge (internal error)");
    const Piece piece = work.back();
    work.pop_back();
    const VertexId a = piece.a, b = piece.b;
    const SegmentId s = piece.s;
    if (a == b) continue;

    // Step 1: the wedge at a that holds b. Each neighbour's side of a -> b is found once (it is
    // the second vertex of one triangle and the first of the next); a neighbour joined to a by an
    // edge carrying s is on the segment's line: zero without an exact test (a zero is the costliest
    // answer for an exact vertex; the neighbour behind a on the chain is the usual one).
    CornerId exit = no_index;  // the corner facing the first crossed edge
    bool done = false;
    {
      // (Only while s is straight: a bent chain's edges leave a at other angles.)
      const bool straight = s < tr.bent_.size() && tr.bent_[s] == 0;
      auto carries_s = [&](CornerId e) {
        if (!straight || !tr.is_constrained(e)) return false;
        const auto& segs = tr.labels_[tr.edge_label_[e]];
        return std::binary_search(segs.begin(), segs.end(), s);
      };
      VertexId known = no_index;  // the vertex whose side is `known_side`
      Sign known_side = Sign::zero;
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
          // The edge a -> x is faced by prev(c), the edge y -> a by next(c).
          Sign ox;
          if (x == known) {
            ox = known_side;
          } else {
            ox = carries_s(prev(c)) ? Sign::zero : orient(tr, a, x, b);
          }
          const Sign oy = carries_s(next(c)) ? Sign::zero : orient(tr, a, y, b);
          known = y;
          known_side = oy;
          if (ox == Sign::zero && between_on_line(ref(tr, a), ref(tr, x), ref(tr, b))) {
            if (report != nullptr && s == s0 && tr.kinds_[x] == VertexKind::input) ++report->vertices_on_segments;
            add_segment_to_edge(tr, prev(c), s, report);
            work.push_back({x, b, s});
            done = true;
            break;
          }
          if (oy == Sign::zero && between_on_line(ref(tr, a), ref(tr, y), ref(tr, b))) {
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
      // The piece a -> b crosses the constrained edge x - y at a point inside both (x and y are on
      // either side of a -> b, and the walk from a met x - y before b). Every piece lies exactly on
      // its segment, so this is the exact crossing of the two segments; it becomes a vertex (exact,
      // see round_to_doubles()) on the edge, which insert_at splits with its labels.
      const VertexId x = tr.tv_[next(c)], y = tr.tv_[prev(c)];
      // While both segments are straight (every piece on the line through the segment's
      // endpoints), that is the crossing of the two segments' lines, from their (double) endpoints:
      // small integers. Otherwise the crossing of the piece and the edge themselves.
      auto plain_straight = [&](SegmentId u) {
        if (u >= tr.bent_.size() || tr.bent_[u] != 0) return false;
        const auto& ends = tr.segment_ends_[u];
        return !ref(tr, ends[0]).is_exact() && !ref(tr, ends[1]).is_exact();
      };
      SegmentId t = no_index;
      for (const SegmentId u : tr.labels_[tr.edge_label_[c]])
        if (plain_straight(u)) {
          t = u;
          break;
        }
      const ExactPoint2 cp =
          t != no_index && plain_straight(s)
              ? line_crossing(tr.points_[tr.segment_ends_[s][0]], tr.points_[tr.segment_ends_[s][1]],
                              tr.points_[tr.segment_ends_[t][0]], tr.points_[tr.segment_ends_[t][1]])
              : crossing_point(ref(tr, a), ref(tr, b), ref(tr, x), ref(tr, y));
      Location loc;
      loc.kind = Location::on_edge;
      loc.triangle = tri(c);
      loc.corner = c;
      const VertexId v = insert_at(tr, cp, loc, VertexKind::crossing);
      if (report != nullptr) ++report->crossings;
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
  if (bent_.size() < segment_ends_.size()) bent_.resize(segment_ends_.size(), 0);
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
      // Label the earlier segment's chain (no second walk along it).
      const std::vector<VertexId> chain = tr.segment_chain(it->second);
      if (chain.size() >= 2 && chain.back() == tr.segment_ends_[it->second][1]) {
        const auto id = static_cast<SegmentId>(i);
        if (tr.segment_ends_.size() <= id) tr.segment_ends_.resize(static_cast<std::size_t>(id) + 1, {no_index, no_index});
        if (tr.bent_.size() < tr.segment_ends_.size()) tr.bent_.resize(tr.segment_ends_.size(), 0);
        tr.segment_ends_[id] = {a, b};
        tr.bent_[id] = tr.bent_[it->second];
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
  const std::size_t total = rep.duplicate_vertices + rep.zero_length_segments + rep.duplicate_segments;
  if (total > rep.warnings.size() && rep.warnings.size() == max_warnings)
    rep.warnings.push_back("... and more (see the counts)");
  return tr;
}

}  // namespace gq
