// Exact crossing vertices and round_to_doubles().
//
// A crossing vertex whose point is not a double is kept as an ExactPoint2 while segments are
// inserted, so every piece of a segment lies exactly on it and segment insertion always ends (each
// pair of segments crosses at most once). round_to_doubles() then moves each such vertex to a double:
// the nearest one when every triangle around the vertex stays strictly counterclockwise there;
// otherwise the nearest double within two ulps per coordinate that keeps them so; otherwise the
// vertex is merged into its nearest neighbour by contracting the edge between them, when that keeps
// every triangle counterclockwise (the snap-rounding repair: vertices closer than the doubles can
// tell apart become one). Every move is checked exactly against the current positions, so the mesh
// is valid after each one. Lawson's flips then make it Delaunay in the doubles.
#include <gq/kernel/error.hpp>
#include <gq/kernel/predicates.hpp>
#include <gq/mesher/triangulation.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <unordered_set>
#include <vector>

#include "detail/triangulation_impl.hpp"

namespace gq {

using Impl = TriangulationImpl;

// ---------------------------------------------------------------------------------------------
// Exact tests on points of either kind

bool strictly_between(PointRef2 a, PointRef2 b, PointRef2 c) {
  if (!a.is_exact() && !b.is_exact() && !c.is_exact()) return strictly_between(a.plain(), b.plain(), c.plain());
  if (orientation(a, b, c) != Sign::zero) return false;
  // Collinear: b strictly inside ac iff (b - a) . (c - b) > 0 (zero when b is an endpoint).
  const Rational d = (b.rx() - a.rx()) * (c.rx() - b.rx()) + (b.ry() - a.ry()) * (c.ry() - b.ry());
  return d > 0;
}

bool between_on_line(PointRef2 a, PointRef2 b, PointRef2 c) {
  if (!a.is_exact() && !b.is_exact() && !c.is_exact()) return strictly_between(a.plain(), b.plain(), c.plain());
  // (b - a) . (c - b) > 0, in intervals first.
  const Interval d = (b.ix() - a.ix()) * (c.ix() - b.ix()) + (b.iy() - a.iy()) * (c.iy() - b.iy());
  const UncertainSign s = d.sign();
  if (s == UncertainSign::positive) return true;
  if (s == UncertainSign::negative || s == UncertainSign::zero) return false;
  const Rational e = (b.rx() - a.rx()) * (c.rx() - b.rx()) + (b.ry() - a.ry()) * (c.ry() - b.ry());
  return e > 0;
}

Sign dot_sign(PointRef2 a, PointRef2 b, PointRef2 c) {
  if (!a.is_exact() && !b.is_exact() && !c.is_exact()) return dot_sign(a.plain(), b.plain(), c.plain());
  const Rational d = (a.rx() - b.rx()) * (c.rx() - b.rx()) + (a.ry() - b.ry()) * (c.ry() - b.ry());
  return d > 0 ? Sign::positive : d < 0 ? Sign::negative : Sign::zero;
}

Sign compare_squared_distance(PointRef2 p, PointRef2 q, PointRef2 r, PointRef2 s) {
  if (!p.is_exact() && !q.is_exact() && !r.is_exact() && !s.is_exact())
    return compare_squared_distance(p.plain(), q.plain(), r.plain(), s.plain());
  const Rational dx = p.rx() - q.rx(), dy = p.ry() - q.ry(), ex = r.rx() - s.rx(), ey = r.ry() - s.ry();
  const Rational d = dx * dx + dy * dy - ex * ex - ey * ey;
  return d > 0 ? Sign::positive : d < 0 ? Sign::negative : Sign::zero;
}

ExactPoint2 Triangulation::exact_point(VertexId v) const {
  if (exact_count_ != 0 && exact_index_[v] != no_index) return exact_[exact_index_[v]];
  return ExactPoint2(points_[v]);
}

// ---------------------------------------------------------------------------------------------
// round_to_doubles()

namespace {

// The Euclidean distance from an exact point to a double point (the differences exact, then in
// doubles: for the report and for ordering candidates).
double distance(const ExactPoint2& x, const Point2& p) {
  const Rational dx = x.x() - Rational(p.x), dy = x.y() - Rational(p.y);
  return std::hypot(dx.convert_to<double>(), dy.convert_to<double>());
}

double step(double x, int k) {
  for (int i = 0; i < std::abs(k); ++i) x = std::nextafter(x, k > 0 ? INFINITY : -INFINITY);
  return x;
}

}  // namespace

bool Impl::merge_cluster(Tr& tr, VertexId v, int reach, const std::vector<std::pair<VertexId, ExactPoint2>>& originals,
                         RoundingReport& rep, std::vector<VertexId>& touched) {
  const ExactPoint2 xv = tr.exact_[tr.exact_index_[v]];
  const Point2 r = xv.rounded();
  auto around = [&](VertexId u, auto&& f) {  // f(corner at u) for each triangle around u
    const CornerId start = tr.vertex_corner_[u];
    CornerId c = start;
    do {
      f(c);
      c = next(tr.opp_[next(c)]);
    } while (c != start);
  };
  const double ux = std::nextafter(std::fabs(r.x), INFINITY) - std::fabs(r.x);
  const double uy = std::nextafter(std::fabs(r.y), INFINITY) - std::fabs(r.y);
  // Crossing vertices near r (exact or already rounded): they may merge.
  auto near_r = [&](VertexId w) {
    if (w == infinite_vertex || tr.kinds_[w] != VertexKind::crossing) return false;
    const Point2 q = ref(tr, w).approx();
    return std::fabs(q.x - r.x) <= reach * ux && std::fabs(q.y - r.y) <= reach * uy;
  };
  // The cluster: crossing vertices joined to v by edges, all at r or rounding to r (with reach k:
  // at most k ulps from r in each coordinate).
  std::vector<VertexId> cluster{v};
  std::unordered_set<VertexId> members{v};
  auto in_cluster = [&](VertexId w) { return members.count(w) != 0; };
  auto join = [&](VertexId w) {
    if (members.insert(w).second) cluster.push_back(w);
  };
  // (Larger clusters go to snap_rebuild(), which handles them in linear time.)
  constexpr std::size_t max_cluster = 256;
  for (std::size_t i = 0; i < cluster.size() && cluster.size() <= max_cluster; ++i)
    around(cluster[i], [&](CornerId c) {
      const VertexId w = tr.tv_[next(c)];
      if (near_r(w)) join(w);
    });
  if (cluster.size() > max_cluster) return false;
  // Their triangles, and the boundary of their union: the edges with no cluster endpoint. A vertex
  // enclosed by the cluster (in the union but not on its boundary) joins it.
  struct Edge {
    VertexId x, y;
    CornerId outer;
    std::uint32_t label;
  };
  std::vector<TriangleId> tris;
  std::vector<Edge> edges;
  std::vector<std::uint32_t> dropped_labels;  // labels of edges at cluster vertices
  std::vector<std::pair<VertexId, SegmentId>> spoke;  // (boundary vertex, segment) of edges to the cluster
  std::vector<std::size_t> order;
  std::vector<VertexId> pinch;
  for (;;) {
    pinch.clear();
    tris.clear();
    for (const VertexId u : cluster) around(u, [&](CornerId c) { tris.push_back(tri(c)); });
    std::sort(tris.begin(), tris.end());
    tris.erase(std::unique(tris.begin(), tris.end()), tris.end());
    auto in_tris = [&](TriangleId t) { return std::binary_search(tris.begin(), tris.end(), t); };
    edges.clear();
    dropped_labels.clear();
    spoke.clear();
    for (const TriangleId t : tris) {
      if (is_ghost(tr, t)) return false;  // at the hull (does not happen: crossings are interior)
      for (CornerId k = 3 * t; k < 3 * t + 3; ++k) {
        const VertexId x = tr.tv_[next(k)], y = tr.tv_[prev(k)];
        const bool cx = in_cluster(x), cy = in_cluster(y);
        const std::uint32_t l = has_labels(tr) ? tr.edge_label_[k] : no_index;
        if (!cx && !cy) {
          if (in_tris(tri(tr.opp_[k]))) {
            // Cluster triangles on both sides: the union is pinched at this edge; its ends join.
            pinch.push_back(x);
            pinch.push_back(y);
          }
          edges.push_back({x, y, tr.opp_[k], l});
        } else if (l != no_index) {
          dropped_labels.push_back(l);
          if (cx != cy)
            for (const SegmentId s : tr.labels_[l]) spoke.emplace_back(cx ? y : x, s);
        }
      }
    }
    if (!pinch.empty()) {
      bool fine = true;
      for (const VertexId x : pinch) fine = fine && tr.kinds_[x] == VertexKind::crossing;
      if (!fine) return false;
      for (const VertexId x : pinch) join(x);
      if (cluster.size() > max_cluster) return false;
      continue;
    }
    if (edges.size() < 3) return false;
    // The boundary as one counterclockwise loop.
    order.clear();
    {
      std::vector<std::pair<VertexId, std::size_t>> from;
      for (std::size_t i = 0; i < edges.size(); ++i) from.emplace_back(edges[i].x, i);
      std::sort(from.begin(), from.end());
      for (std::size_t i = 1; i < from.size(); ++i)
        if (from[i].first == from[i - 1].first) return false;  // pinched
      std::size_t i = 0;
      do {
        order.push_back(i);
        const auto it = std::lower_bound(from.begin(), from.end(), std::pair{edges[i].y, std::size_t{0}});
        if (it == from.end() || it->first != edges[i].y) return false;
        i = it->second;
      } while (i != 0 && order.size() <= edges.size());
      if (order.size() != edges.size()) return false;  // more than one loop (a hole)
    }
    std::unordered_set<VertexId> on_boundary;
    for (const Edge& e : edges) on_boundary.insert(e.x);
    const std::size_t before = cluster.size();
    for (const TriangleId t : tris)
      for (CornerId k = 3 * t; k < 3 * t + 3; ++k)
        if (!in_cluster(tr.tv_[k]) && on_boundary.count(tr.tv_[k]) == 0) join(tr.tv_[k]);
    if (cluster.size() == before) break;
    if (cluster.size() > max_cluster) return false;
  }
  // A vertex of another kind in the cluster (an input or split vertex enclosed by it) stays where
  // it is and the others merge into it; two of them cannot merge.
  VertexId fixed = no_index;
  for (const VertexId u : cluster)
    if (tr.kinds_[u] != VertexKind::crossing) {
      if (fixed != no_index) return false;
      fixed = u;
    }
  // The merged vertex: that double vertex; else a boundary vertex at r; else v, moved to r; else the
  // boundary vertex nearest to v's exact point that sees the whole boundary.
  struct Center {
    VertexId id;
    Point2 at;
    bool on_boundary;
  };
  std::vector<Center> centers;
  if (fixed != no_index) {
    centers.push_back({fixed, tr.points_[fixed], false});
  } else {
    for (const Edge& e : edges)
      if ((tr.exact_index_.empty() || tr.exact_index_[e.x] == no_index) && tr.points_[e.x] == r)
        centers.push_back({e.x, r, true});
    if (centers.empty()) centers.push_back({v, r, false});
    // Or where another member of the cluster rounds to (nearest to r first).
    std::vector<std::pair<double, Point2>> spots;
    for (const VertexId u : cluster) {
      const Point2 q = ref(tr, u).approx();
      if (!(q == r)) spots.emplace_back(std::hypot(q.x - r.x, q.y - r.y), q);
    }
    std::stable_sort(spots.begin(), spots.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t i = 0; i < spots.size() && i < 64; ++i)
      if (i == 0 || !(spots[i].second == spots[i - 1].second)) centers.push_back({v, spots[i].second, false});
    std::vector<std::pair<double, VertexId>> rest;
    for (const Edge& e : edges)
      if (!(tr.points_[e.x] == r)) {
        rest.emplace_back(distance(xv, ref(tr, e.x).approx()), e.x);
      }
    std::stable_sort(rest.begin(), rest.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [d, b] : rest) centers.push_back({b, tr.points_[b], true});
  }
  const Center* chosen = nullptr;
  for (const Center& c : centers) {
    bool ok = true;
    for (const Edge& e : edges) {
      if (!c.on_boundary) {
        ok = orientation(PointRef2(c.at), ref(tr, e.x), ref(tr, e.y)) == Sign::positive;
      } else if (e.x != c.id && e.y != c.id) {
        ok = orient(tr, c.id, e.x, e.y) == Sign::positive;
      }
      if (!ok) break;
    }
    if (ok) {
      chosen = &c;
      break;
    }
  }
  if (chosen == nullptr) return false;

  // Apply. The report's distance: from each merged vertex's exact point to where it goes.
  const Point2 where = chosen->at;
  const VertexId R = chosen->id;
  const bool closed = !chosen->on_boundary;  // the fan goes all around R
  for (const VertexId u : cluster) {
    const auto it = std::lower_bound(originals.begin(), originals.end(), u,
                                     [](const auto& p, VertexId id) { return p.first < id; });
    if (it == originals.end() || it->first != u) continue;  // (a crossing that was a double from the start)
    rep.max_displacement = std::max(rep.max_displacement, distance(it->second, where));
  }
  rep.merged += closed ? cluster.size() - 1 : cluster.size();
  std::sort(dropped_labels.begin(), dropped_labels.end());
  dropped_labels.erase(std::unique(dropped_labels.begin(), dropped_labels.end()), dropped_labels.end());
  for (const std::uint32_t l : dropped_labels) release_label(tr, l);
  for (const TriangleId t : tris) free_triangle(tr, t);
  for (const VertexId u : cluster) {
    clear_exact(tr, u);
    if (u == R) continue;
    tr.kinds_[u] = VertexKind::removed;
    tr.vertex_corner_[u] = no_index;
    --tr.live_vertices_;
  }
  tr.points_[R] = where;
  // The fan: from R to every boundary edge not at R, in loop order starting after R (if on it).
  std::size_t first = 0;
  if (!closed)
    for (std::size_t i = 0; i < order.size(); ++i)
      if (edges[order[i]].x == R) first = i;
  std::vector<std::size_t> path;  // boundary edges to fan
  for (std::size_t i = 0; i < order.size(); ++i) {
    const Edge& e = edges[order[(first + i) % order.size()]];
    if (e.x != R && e.y != R) path.push_back(order[(first + i) % order.size()]);
  }
  std::vector<TriangleId> fan;
  for (const std::size_t j : path) {
    const Edge& e = edges[j];
    const TriangleId t = new_triangle(tr);
    if (has_labels(tr)) tr.edge_label_[3 * t] = tr.edge_label_[3 * t + 1] = tr.edge_label_[3 * t + 2] = no_index;
    set_triangle(tr, t, R, e.x, e.y);
    link(tr, 3 * t, e.outer);
    if (has_labels(tr)) tr.edge_label_[3 * t] = e.label;
    fan.push_back(t);
  }
  for (std::size_t j = 0; j + 1 < fan.size(); ++j) link(tr, 3 * fan[j] + 1, 3 * fan[j + 1] + 2);
  if (closed) {
    link(tr, 3 * fan.back() + 1, 3 * fan.front() + 2);
  } else {
    // The two boundary edges at R close the fan: R -> q before the first triangle, p -> R after
    // the last.
    for (const Edge& e : edges) {
      const CornerId c = e.x == R ? 3 * fan.front() + 2 : e.y == R ? 3 * fan.back() + 1 : no_index;
      if (c == no_index) continue;
      link(tr, c, e.outer);
      if (has_labels(tr)) tr.edge_label_[c] = e.label;
    }
  }
  // Spokes: R - x carries every segment of the cluster's edges to x (and, for the two boundary
  // edges at R, their own).
  if (has_labels(tr)) {
    std::sort(spoke.begin(), spoke.end());
    spoke.erase(std::unique(spoke.begin(), spoke.end()), spoke.end());
    for (std::size_t i = 0; i < spoke.size();) {
      const VertexId x = spoke[i].first;
      std::vector<SegmentId> segs;
      for (; i < spoke.size() && spoke[i].first == x; ++i) segs.push_back(spoke[i].second);
      if (x == R) continue;  // an edge inside the cluster's union now
      CornerId c = tr.find_edge(R, x);
      if (c == no_index) throw Error("round_to_doubles: a merged vertex lost a spoke (internal error)");
      const std::uint32_t l = tr.edge_label_[c];
      if (l != no_index) {
        auto& list = tr.labels_[l];
        list.insert(list.end(), segs.begin(), segs.end());
        std::sort(list.begin(), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
      } else {
        set_edge_label(tr, c, new_label(tr, segs));
      }
    }
    // A segment that left the cluster and came back now doubles back at R (R - x - R): count the
    // edges at R that carry each segment, and keep one simple path where there are too many.
    std::vector<SegmentId> at_r;
    around(R, [&](CornerId c) {
      const CornerId e = prev(c);  // the edge R -> vertex(next(c))
      if (tr.tv_[next(c)] != infinite_vertex && tr.is_constrained(e))
        at_r.insert(at_r.end(), tr.labels_[tr.edge_label_[e]].begin(), tr.labels_[tr.edge_label_[e]].end());
    });
    std::sort(at_r.begin(), at_r.end());
    for (std::size_t i = 0; i < at_r.size();) {
      std::size_t j = i;
      while (j < at_r.size() && at_r[j] == at_r[i]) ++j;
      const bool end = tr.segment_ends_[at_r[i]][0] == R || tr.segment_ends_[at_r[i]][1] == R;
      if (j - i > (end ? 1u : 2u)) simplify_chain(tr, at_r[i]);
      i = j;
    }
  }
  tr.hint_ = 3 * fan.front();
  touched.push_back(R);
  return true;
}

namespace {

// The closed box of reals that round to p (to nearest), exactly.
struct Cell {
  Rational x0, x1, y0, y1;
};
Cell cell_of(const Point2& p) {
  auto lo = [](double v) { return (Rational(v) + Rational(std::nextafter(v, -INFINITY))) / 2; };
  auto hi = [](double v) { return (Rational(v) + Rational(std::nextafter(v, INFINITY))) / 2; };
  return {lo(p.x), hi(p.x), lo(p.y), hi(p.y)};
}

// Whether the closed segment a b meets the closed box (exact).
bool meets(const Rational& ax, const Rational& ay, const Rational& bx, const Rational& by, const Cell& c) {
  if ((ax < c.x0 && bx < c.x0) || (ax > c.x1 && bx > c.x1) || (ay < c.y0 && by < c.y0) || (ay > c.y1 && by > c.y1))
    return false;
  const Rational dx = bx - ax, dy = by - ay;
  int pos = 0, neg = 0;
  for (const Rational* x : {&c.x0, &c.x1})
    for (const Rational* y : {&c.y0, &c.y1}) {
      const Rational cr = dx * (*y - ay) - dy * (*x - ax);
      if (cr > 0) ++pos;
      else if (cr < 0) ++neg;
      else return true;
    }
  return pos != 0 && neg != 0;
}

}  // namespace

void Impl::snap_rebuild(Tr& tr, RoundingReport& rep) {
  const std::size_t n = tr.points_.size();
  std::vector<Point2> pos(n);
  for (VertexId v = 0; v < n; ++v)
    if (tr.kinds_[v] != VertexKind::removed) pos[v] = ref(tr, v).approx();
  // Every segment as a polyline of old vertex ids (consecutive duplicates allowed).
  std::vector<std::vector<VertexId>> polylines(tr.segment_ends_.size());
  for (SegmentId s = 0; s < tr.segment_ends_.size(); ++s) {
    const auto [a, b] = tr.segment_ends_[s];
    if (a == no_index) continue;
    const std::vector<VertexId> chain = tr.segment_chain(s);
    if (chain.empty() || chain.back() != b) throw Error("round_to_doubles: a broken chain (internal error)");
    const PointRef2 A = ref(tr, a), B = ref(tr, b);
    const Rational ax = A.rx(), ay = A.ry(), dx = B.rx() - ax, dy = B.ry() - ay;
    std::vector<std::pair<Rational, VertexId>> items;
    auto param = [&](const Rational& x, const Rational& y) { return (x - ax) * dx + (y - ay) * dy; };
    for (const VertexId v : chain) items.emplace_back(param(ref(tr, v).rx(), ref(tr, v).ry()), v);
    // Crossing vertices next to the chain whose cell the segment passes through.
    std::vector<VertexId> extra;
    for (const VertexId v : chain) {
      const CornerId start = tr.vertex_corner_[v];
      CornerId c = start;
      do {
        const VertexId w = tr.tv_[next(c)];
        if (w != infinite_vertex && tr.kinds_[w] == VertexKind::crossing &&
            std::find(chain.begin(), chain.end(), w) == chain.end() && std::find(extra.begin(), extra.end(), w) == extra.end() &&
            meets(ax, ay, B.rx(), B.ry(), cell_of(pos[w])))
          extra.push_back(w);
        c = next(tr.opp_[next(c)]);
      } while (c != start);
    }
    for (const VertexId w : extra) {
      items.emplace_back(param(Rational(pos[w].x), Rational(pos[w].y)), w);
      // How far the polyline strays: the distance of that double from the segment's line.
      const Rational cr = dx * (Rational(pos[w].y) - ay) - dy * (Rational(pos[w].x) - ax);
      const double d = std::fabs(cr.convert_to<double>()) / std::sqrt(static_cast<Rational>(dx * dx + dy * dy).convert_to<double>());
      rep.max_displacement = std::max(rep.max_displacement, d);
    }
    std::stable_sort(items.begin(), items.end(), [](const auto& p, const auto& q) { return p.first < q.first; });
    for (const auto& it : items) polylines[s].push_back(it.second);
  }
  // The vertices at their doubles; those at one double become one (a vertex of another kind than
  // crossing keeps its kind).
  std::size_t before = tr.live_vertices_;
  for (VertexId v = 0; v < n; ++v)
    if (tr.kinds_[v] != VertexKind::removed && tr.exact_count_ != 0 && tr.exact_index_[v] != no_index) {
      rep.max_displacement = std::max(rep.max_displacement, distance(tr.exact_[tr.exact_index_[v]], pos[v]));
      ++rep.rounded;
    }
  std::map<std::pair<double, double>, std::uint32_t> where;
  std::vector<Point2> upts;
  std::vector<VertexKind> ukind;
  std::vector<std::uint32_t> uid(n, no_index);
  for (VertexId v = 0; v < n; ++v) {
    if (tr.kinds_[v] == VertexKind::removed) continue;
    const auto [it, fresh] = where.emplace(std::pair{pos[v].x, pos[v].y}, static_cast<std::uint32_t>(upts.size()));
    if (fresh) {
      upts.push_back(pos[v]);
      ukind.push_back(tr.kinds_[v]);
    } else if (tr.kinds_[v] != VertexKind::crossing) {
      ukind[it->second] = tr.kinds_[v];
    }
    uid[v] = it->second;
  }
  Tr t2;
  std::vector<VertexId> newid(upts.size(), no_index);
  for (const std::uint32_t i : spatial_order(upts, 0x5eed)) newid[i] = insert_point(t2, upts[i], ukind[i]);
  auto id = [&](VertexId v) { return newid[uid[v]]; };
  t2.input_map_.resize(tr.input_map_.size());
  for (std::size_t i = 0; i < tr.input_map_.size(); ++i) t2.input_map_[i] = id(tr.input_map_[i]);
  t2.segment_ends_.assign(tr.segment_ends_.size(), {no_index, no_index});
  t2.bent_.assign(tr.segment_ends_.size(), 1);  // polylines
  ensure_labels(t2);
  for (SegmentId s = 0; s < tr.segment_ends_.size(); ++s) {
    if (tr.segment_ends_[s][0] == no_index) continue;
    t2.segment_ends_[s] = {id(tr.segment_ends_[s][0]), id(tr.segment_ends_[s][1])};
    const auto& line = polylines[s];
    for (std::size_t k = 0; k + 1 < line.size(); ++k) {
      const VertexId p = id(line[k]), q = id(line[k + 1]);
      if (p != q) insert_segment_pieces(t2, p, q, s, nullptr);
    }
    // A polyline that doubles back (snapped through one double twice) keeps one simple path.
    if (t2.segment_chain(s).size() != line.size()) simplify_chain(t2, s);
  }
  rep.merged += before - t2.live_vertices_;
  ++rep.rebuilds;
  tr = std::move(t2);
}

RoundingReport Triangulation::round_to_doubles() {
  RoundingReport rep;
  if (exact_count_ != 0) std::fill(bent_.begin(), bent_.end(), std::uint8_t{1});  // vertices move off the lines
  // A rebuild can (in theory) meet new crossings, which are exact again: a few rounds.
  for (int round = 0; exact_count_ != 0; ++round) {
    if (round == 4) throw Error("round_to_doubles: crossings keep appearing after snap rounding (internal error)");
    if (!Impl::round_locally(*this, rep)) Impl::snap_rebuild(*this, rep);
  }
  return rep;
}

bool Impl::round_locally(Tr& tr, RoundingReport& rep) {
  auto& exact_index_ = tr.exact_index_;
  auto& exact_ = tr.exact_;
  auto& points_ = tr.points_;
  auto& kinds_ = tr.kinds_;
  auto& tv_ = tr.tv_;
  auto& opp_ = tr.opp_;
  auto& vertex_corner_ = tr.vertex_corner_;
  Tr& self = tr;
  std::vector<VertexId> todo;
  std::vector<std::pair<VertexId, ExactPoint2>> originals;  // by id
  for (VertexId v = 0; v < points_.size(); ++v)
    if (exact_index_[v] != no_index) {
      todo.push_back(v);
      originals.emplace_back(v, exact_[exact_index_[v]]);
    }

  // The triangles around v (corners at v, counterclockwise).
  std::vector<CornerId> star;
  auto gather = [&](VertexId v) {
    star.clear();
    const CornerId start = vertex_corner_[v];
    CornerId c = start;
    do {
      star.push_back(c);
      c = next(opp_[next(c)]);
    } while (c != start);
  };
  // Whether v can move to r: every triangle around it stays strictly counterclockwise.
  auto fits = [&](VertexId v, const Point2& r) {
    gather(v);
    for (const CornerId c : star) {
      const VertexId x = tv_[next(c)], y = tv_[prev(c)];
      if (x == infinite_vertex || y == infinite_vertex) return false;
      if (orientation(PointRef2(r), ref(self, x), ref(self, y)) != Sign::positive) return false;
    }
    return true;
  };
  std::vector<VertexId> touched;  // vertices whose stars changed: legalized at the end
  auto move = [&](VertexId v, const Point2& r) {
    rep.max_displacement = std::max(rep.max_displacement, distance(exact_[exact_index_[v]], r));
    points_[v] = r;
    clear_exact(self, v);
    touched.push_back(v);
  };
  // First every vertex that can go to its nearest double (repeated: a move can make room).
  for (bool progress = true; progress;) {
    progress = false;
    std::size_t kept = 0;
    for (const VertexId v : todo) {
      const Point2 r = exact_[exact_index_[v]].rounded();
      if (fits(v, r)) {
        move(v, r);
        ++rep.rounded;
        progress = true;
      } else {
        todo[kept++] = v;
      }
    }
    todo.resize(kept);
  }
  // Then the others: a double near it, or a merge.
  bool stuck = false;
  for (const VertexId v : todo) {
    if (kinds_[v] == VertexKind::removed || exact_index_.empty() || exact_index_[v] == no_index) continue;  // merged
    const ExactPoint2 x = self.exact_point(v);
    const Point2 r = x.rounded();
    struct Candidate {
      double d;
      Point2 p;
    };
    std::vector<Candidate> candidates;
    for (int i = -2; i <= 2; ++i)
      for (int j = -2; j <= 2; ++j) {
        if (i == 0 && j == 0) continue;
        const Point2 p{step(r.x, i), step(r.y, j)};
        candidates.push_back({distance(x, p), p});
      }
    std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.d < b.d; });
    bool done = false;
    for (const Candidate& c : candidates)
      if (fits(v, c.p)) {
        move(v, c.p);
        ++rep.displaced;
        done = true;
        break;
      }
    if (done) continue;
    for (const int reach : {0, 1, 2})
      if (merge_cluster(self, v, reach, originals, rep, touched)) {
        done = true;
        break;
      }
    if (done) continue;
    stuck = true;  // snap_rebuild() takes over, for all that are left
    break;
  }
  // Delaunay again in the doubles: Lawson's flips from every edge of the changed stars.
  std::vector<CornerId> legal;
  for (const VertexId v : touched) {
    if (kinds_[v] == VertexKind::removed) continue;
    gather(v);
    for (const CornerId c : star) {
      legal.push_back(c);
      legal.push_back(next(c));
      legal.push_back(prev(c));
    }
  }
  legalize(self, legal);
  return !stuck;
}

}  // namespace gq
