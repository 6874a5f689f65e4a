// validate(): see validate.hpp.
#include <gq/kernel/predicates.hpp>
#include <gq/mesher/validate.hpp>

#include <algorithm>
#include <sstream>
#include <string>
#include <unordered_map>
#include <unordered_set>

#include "detail/triangulation_impl.hpp"

namespace gq {

class TriangulationAccess {
 public:
  static ValidationReport run(const Triangulation& tr, const ValidateOptions& opt);
};

std::string ValidationReport::summary() const {
  if (problems.empty()) return "valid";
  std::string s;
  for (const auto& p : problems) {
    s += p;
    s += '\n';
  }
  return s;
}

namespace {
struct PairHash {
  std::size_t operator()(std::uint64_t k) const noexcept { return static_cast<std::size_t>(k * 0x9e3779b97f4a7c15ull >> 16); }
};
std::uint64_t key(VertexId a, VertexId b) {
  if (a > b) std::swap(a, b);
  return (static_cast<std::uint64_t>(a) << 32) | b;
}
}  // namespace

ValidationReport TriangulationAccess::run(const Triangulation& tr, const ValidateOptions& opt) {
  using Impl = TriangulationImpl;
  ValidationReport rep;
  auto problem = [&](const std::string& s) {
    if (rep.problems.size() < opt.max_problems) rep.problems.push_back(s);
  };
  auto str = [](auto v) { return std::to_string(v); };
  const std::size_t n = tr.points_.size();
  const std::size_t slots = tr.tv_.size() / 3;
  if (tr.tv_.size() % 3 != 0 || tr.opp_.size() != tr.tv_.size() ||
      (!tr.edge_label_.empty() && tr.edge_label_.size() != tr.tv_.size()) || tr.kinds_.size() != n ||
      tr.vertex_corner_.size() != n) {
    problem("storage arrays have inconsistent sizes");
    return rep;
  }
  if (tr.exact_count_ != 0) {
    if (tr.exact_index_.size() != n) {
      problem("the exact-point index has " + str(tr.exact_index_.size()) + " entries for " + str(n) + " vertices");
      return rep;
    }
    std::size_t exact = 0;
    for (std::size_t v = 0; v < n; ++v) {
      const std::uint32_t i = tr.exact_index_[v];
      if (i == no_index) continue;
      ++exact;
      if (i >= tr.exact_.size()) {
        problem("vertex " + str(v) + " has a bad exact-point index");
        continue;
      }
      if (tr.kinds_[v] != VertexKind::crossing) problem("vertex " + str(v) + " is exact but not a crossing vertex");
      if (tr.exact_[i].is_representable() || !(tr.exact_[i].rounded() == tr.points_[v]))
        problem("exact vertex " + str(v) + ": its double is not the rounded exact point, or it is a double");
    }
    if (exact != tr.exact_count_) problem("exact vertex count " + str(tr.exact_count_) + " but " + str(exact) + " found");
  } else if (!tr.exact_index_.empty() || !tr.exact_.empty()) {
    problem("no exact vertex counted but exact storage is not empty");
  }
  std::size_t live = 0;
  for (std::size_t v = 0; v < n; ++v) live += tr.kinds_[v] != VertexKind::removed;
  if (live != tr.live_vertices_) problem("live vertex count " + str(tr.live_vertices_) + " but " + str(live) + " live vertices");

  // Triangles and links.
  std::size_t real = 0, ghosts = 0, corners = 0;
  std::vector<std::uint8_t> seen(n, 0);
  for (TriangleId t = 0; t < slots; ++t) {
    if (tr.tv_[3 * t] == no_index) continue;
    int infinite = 0;
    bool bad = false;
    for (std::uint32_t i = 0; i < 3; ++i) {
      const VertexId v = tr.tv_[3 * t + i];
      if (v == infinite_vertex) {
        ++infinite;
      } else if (v >= n || tr.kinds_[v] == VertexKind::removed) {
        problem("triangle " + str(t) + " uses vertex " + str(v) + ", which is not live");
        bad = true;
      } else {
        seen[v] = 1;
      }
    }
    if (bad) continue;
    if (infinite > 1) {
      problem("triangle " + str(t) + " has " + str(infinite) + " infinite vertices");
      continue;
    }
    (infinite == 0 ? real : ghosts)++;
    corners += 3;
    if (infinite == 0 && Impl::orient(tr, tr.tv_[3 * t], tr.tv_[3 * t + 1], tr.tv_[3 * t + 2]) != Sign::positive)
      problem("triangle " + str(t) + " is not strictly counterclockwise");
    for (CornerId c = 3 * t; c < 3 * t + 3; ++c) {
      const CornerId o = tr.opp_[c];
      if (o >= tr.tv_.size() || tr.tv_[3 * (o / 3)] == no_index) {
        problem("corner " + str(c) + " has no neighbour");
        continue;
      }
      if (tr.opp_[o] != c) problem("corners " + str(c) + " and " + str(o) + " are not mutual neighbours");
      if (tr.tv_[Impl::next(o)] != tr.tv_[Impl::prev(c)] || tr.tv_[Impl::prev(o)] != tr.tv_[Impl::next(c)])
        problem("corners " + str(c) + " and " + str(o) + " face different edges");
      if (!tr.edge_label_.empty() && tr.edge_label_[c] != tr.edge_label_[o])
        problem("the edge of corner " + str(c) + " is labelled differently on its two sides");
    }
  }
  if (real != tr.real_triangles_) problem("real triangle count " + str(tr.real_triangles_) + " but " + str(real) + " found");
  rep.triangles = real;
  rep.vertices = live;

  // Vertices: each live vertex is in a triangle, or pending while there is none.
  if (real > 0 && !tr.pending_.empty()) problem(str(tr.pending_.size()) + " vertices still pending with triangles present");
  for (std::size_t v = 0; v < n; ++v) {
    if (tr.kinds_[v] == VertexKind::removed) {
      if (tr.vertex_corner_[v] != no_index) problem("removed vertex " + str(v) + " still has a corner");
      continue;
    }
    if (real == 0) continue;
    const CornerId c = tr.vertex_corner_[v];
    if (c == no_index || c >= tr.tv_.size() || tr.tv_[c] != static_cast<VertexId>(v))
      problem("vertex " + str(v) + " has a wrong corner pointer");
    if (!seen[v]) problem("vertex " + str(v) + " is in no triangle");
  }
  for (std::size_t i = 0; i < tr.input_map_.size(); ++i) {
    const VertexId v = tr.input_map_[i];
    if (v >= n || tr.kinds_[v] == VertexKind::removed) problem("input vertex " + str(i) + " is missing");
  }

  // Edges: one per vertex pair; Delaunay; labels.
  std::unordered_set<std::uint64_t, PairHash> pairs;
  pairs.reserve(corners / 2 + 1);
  std::size_t edges = 0, constrained = 0;
  std::unordered_map<SegmentId, std::size_t> edges_of_segment;
  for (TriangleId t = 0; t < slots; ++t) {
    if (tr.tv_[3 * t] == no_index) continue;
    for (CornerId c = 3 * t; c < 3 * t + 3; ++c) {
      const CornerId o = tr.opp_[c];
      if (o >= tr.tv_.size() || c > o) continue;
      ++edges;
      const VertexId a = tr.tv_[Impl::next(c)], b = tr.tv_[Impl::prev(c)];
      if (!pairs.insert(key(a, b)).second) problem("vertices " + str(a) + " and " + str(b) + " are joined by two edges");
      if (tr.is_constrained(c)) {
        ++constrained;
        if (a == infinite_vertex || b == infinite_vertex) problem("an edge to infinity is constrained");
        const auto& segs = tr.labels_[tr.edge_label_[c]];
        if (segs.empty()) problem("constrained edge " + str(a) + "-" + str(b) + " carries no segment");
        if (!std::is_sorted(segs.begin(), segs.end())) problem("segment list of edge " + str(a) + "-" + str(b) + " unsorted");
        for (const SegmentId s : segs) ++edges_of_segment[s];
      } else if (opt.delaunay && Impl::edge_is_illegal(tr, c)) {
        problem("edge " + str(a) + "-" + str(b) + " is not locally Delaunay");
      }
    }
  }
  rep.edges = edges;
  rep.constrained_edges = constrained;

  // Euler characteristic of the sphere, and the hull's convexity.
  if (real > 0) {
    const long long V = static_cast<long long>(live) + 1, E = static_cast<long long>(edges),
                    F = static_cast<long long>(real + ghosts);
    if (V - E + F != 2) problem("Euler characteristic V - E + F = " + str(V - E + F) + ", not 2");
    for (TriangleId t = 0; t < slots; ++t) {
      if (tr.tv_[3 * t] == no_index || !Impl::is_ghost(tr, t)) continue;
      // Rotate to the corner k at infinity: the ghost is (infinite, u, w) with u = vertex(next(k)),
      // its finite edge u -> w has the outside on its left, so the hull (interior on the left) runs
      // w -> u. The ghost across the edge infinity - u, faced by the corner at w, is (after, u,
      // infinite): the hull goes on u -> after. Convex: no right turn at u.
      CornerId k = 3 * t;
      while (tr.tv_[k] != infinite_vertex) k = Impl::next(k);
      const VertexId u = tr.tv_[Impl::next(k)], w = tr.tv_[Impl::prev(k)];
      const VertexId after = tr.tv_[tr.opp_[Impl::prev(k)]];
      if (after == infinite_vertex || after >= n) {
        problem("ghost triangle " + str(t) + " is not followed by a ghost along the hull");
        continue;
      }
      if (Impl::orient(tr, w, u, after) == Sign::negative) problem("the hull is not convex at vertex " + str(u));
    }
  }

  // Segments.
  if (opt.segments) {
    for (SegmentId s = 0; s < tr.segment_ends_.size(); ++s) {
      const auto [a, b] = tr.segment_ends_[s];
      if (a == no_index) continue;
      const std::vector<VertexId> chain = tr.segment_chain(s);
      if (chain.empty() || chain.back() != b) {
        problem("segment " + str(s) + " is not a chain of constrained edges from " + str(a) + " to " + str(b));
        continue;
      }
      const auto it = edges_of_segment.find(s);
      const std::size_t labelled = it == edges_of_segment.end() ? 0 : it->second;
      if (labelled != chain.size() - 1)
        problem("segment " + str(s) + " labels " + str(labelled) + " edges but its chain has " + str(chain.size() - 1));
    }
    for (const auto& [s, count] : edges_of_segment)
      if (s >= tr.segment_ends_.size() || tr.segment_ends_[s][0] == no_index)
        problem(str(count) + " edges carry segment " + str(s) + ", which was never inserted");
  }
  return rep;
}

ValidationReport validate(const Triangulation& t, const ValidateOptions& options) {
  return TriangulationAccess::run(t, options);
}

}  // namespace gq
