// Storage, point location and point insertion (Chew's Build and Insert) of gq::Triangulation.
//
// A point inside a real triangle, on an edge between two, or outside the hull is inserted by
// splitting (inside: 3 triangles; on an edge: 4; outside: the ghosts it sees become triangles) and
// Lawson's flips (insert_by_flips), about half the in-circle tests of a cavity search. Otherwise
// (a point on a hull edge's line, exact crossing points, pending vertices) Bowyer-Watson with ghost
// triangles: the cavity of a new point p is the connected set of triangles whose (generalised)
// circumcircle contains p, grown from the triangle containing p without crossing a constrained
// edge; it is replaced by the fan of triangles joining p to the cavity's boundary. A depth-first
// search that handles each triangle's edges in counterclockwise order meets the boundary edges in
// counterclockwise order, so the fan links up in one pass.
#include <gq/kernel/error.hpp>
#include <gq/kernel/predicates.hpp>
#include <gq/mesher/triangulation.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <type_traits>
#include <unordered_map>

#if defined(__linux__)
#include <sys/mman.h>
#endif

#include "detail/triangulation_impl.hpp"

namespace gq {

using Impl = TriangulationImpl;

namespace {
// Asks the kernel for transparent huge pages for a large array that is about to be filled (Linux,
// where they are often given only on request): far fewer page faults while it fills, and fewer
// TLB misses in the scattered accesses of point location and insertion. Only a hint.
template <class T>
void advise_huge_pages(std::vector<T>& v) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  const std::size_t bytes = v.capacity() * sizeof(T);
  if (bytes < (8u << 20)) return;
  constexpr std::uintptr_t huge = std::uintptr_t{2} << 20;
  const auto begin = reinterpret_cast<std::uintptr_t>(v.data());
  const std::uintptr_t lo = (begin + huge - 1) & ~(huge - 1), hi = (begin + bytes) & ~(huge - 1);
  if (hi > lo) (void)madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
#else
  (void)v;
#endif
}
}  // namespace

// ---------------------------------------------------------------------------------------------
// Storage

TriangleId Impl::new_triangle(Tr& tr) {
  if (!tr.free_triangles_.empty()) {
    const TriangleId t = tr.free_triangles_.back();
    tr.free_triangles_.pop_back();
    return t;
  }
  const auto t = static_cast<TriangleId>(tr.tv_.size() / 3);
  if (tr.tv_.size() + 3 >= no_index - 3) throw Error("triangulation: too many triangles for 32-bit indices");
  tr.tv_.insert(tr.tv_.end(), 3, no_index);
  tr.opp_.insert(tr.opp_.end(), 3, no_index);
  if (has_labels(tr)) tr.edge_label_.insert(tr.edge_label_.end(), 3, no_index);
  return t;
}

void Impl::free_triangle(Tr& tr, TriangleId t) {
  if (!is_ghost(tr, t) && tr.tv_[3 * t] != no_index) --tr.real_triangles_;
  for (std::uint32_t i = 0; i < 3; ++i) {
    tr.tv_[3 * t + i] = no_index;
    tr.opp_[3 * t + i] = no_index;
    if (has_labels(tr)) tr.edge_label_[3 * t + i] = no_index;
  }
  tr.free_triangles_.push_back(t);
}

void Impl::set_triangle(Tr& tr, TriangleId t, VertexId a, VertexId b, VertexId c) {
  const bool was_real = tr.tv_[3 * t] != no_index && !is_ghost(tr, t);
  tr.tv_[3 * t] = a;
  tr.tv_[3 * t + 1] = b;
  tr.tv_[3 * t + 2] = c;
  if (a != infinite_vertex) tr.vertex_corner_[a] = 3 * t;
  if (b != infinite_vertex) tr.vertex_corner_[b] = 3 * t + 1;
  if (c != infinite_vertex) tr.vertex_corner_[c] = 3 * t + 2;
  const bool real = a != infinite_vertex && b != infinite_vertex && c != infinite_vertex;
  if (real && !was_real) ++tr.real_triangles_;
  if (!real && was_real) --tr.real_triangles_;
  if (tr.changed_ != nullptr) tr.changed_->push_back(t);
}

void Impl::ensure_labels(Tr& tr) {
  if (tr.edge_label_.size() != tr.tv_.size()) tr.edge_label_.resize(tr.tv_.size(), no_index);
}

std::uint32_t Impl::new_label(Tr& tr, std::vector<SegmentId> segments) {
  if (!tr.free_labels_.empty()) {
    const std::uint32_t l = tr.free_labels_.back();
    tr.free_labels_.pop_back();
    tr.labels_[l] = std::move(segments);
    return l;
  }
  tr.labels_.push_back(std::move(segments));
  return static_cast<std::uint32_t>(tr.labels_.size() - 1);
}

void Impl::release_label(Tr& tr, std::uint32_t label) {
  tr.labels_[label].clear();
  tr.free_labels_.push_back(label);
}

void Impl::set_edge_label(Tr& tr, CornerId c, std::uint32_t label) {
  ensure_labels(tr);
  tr.edge_label_[c] = label;
  tr.edge_label_[tr.opp_[c]] = label;
}

void Impl::clear_edge_label(Tr& tr, CornerId c) {
  if (!has_labels(tr)) return;
  const std::uint32_t l = tr.edge_label_[c];
  if (l == no_index) return;
  release_label(tr, l);
  tr.edge_label_[c] = no_index;
  tr.edge_label_[tr.opp_[c]] = no_index;
}

void Impl::add_segment_to_edge(Tr& tr, CornerId c, SegmentId s, BuildReport* report) {
  ensure_labels(tr);
  const std::uint32_t l = tr.edge_label_[c];
  if (l == no_index) {
    set_edge_label(tr, c, new_label(tr, {s}));
    return;
  }
  auto& list = tr.labels_[l];
  if (std::find(list.begin(), list.end(), s) != list.end()) return;
  list.push_back(s);
  std::sort(list.begin(), list.end());
  if (report != nullptr) ++report->overlapping_segments;
}

// ---------------------------------------------------------------------------------------------
// Geometric tests with ghosts

bool Impl::in_ghost_circle(const Tr& tr, VertexId a, VertexId b, VertexId c, PointRef2 p) {
  // Ghost (u, w, infinite) in counterclockwise order: its circle is the open half-plane left of
  // u -> w together with the open segment uw.
  VertexId u, w;
  if (a == infinite_vertex) {
    u = b;
    w = c;
  } else if (b == infinite_vertex) {
    u = c;
    w = a;
  } else {
    u = a;
    w = b;
  }
  const Sign o = orientation(ref(tr, u), ref(tr, w), p);
  if (o == Sign::positive) return true;
  return o == Sign::zero && strictly_between(ref(tr, u), p, ref(tr, w));
}

bool Impl::edge_is_illegal(const Tr& tr, CornerId c) {
  const CornerId o = tr.opp_[c];
  const TriangleId t = tri(c), u = tri(o);
  if (is_ghost(tr, t) || is_ghost(tr, u)) return false;
  return in_circle_sign(tr, tr.tv_[3 * t], tr.tv_[3 * t + 1], tr.tv_[3 * t + 2], tr.tv_[o]) == Sign::positive;
}

// ---------------------------------------------------------------------------------------------
// Flips

CornerId Impl::flip(Tr& tr, CornerId c) {
  const CornerId o = tr.opp_[c];
  const TriangleId t = tri(c), u = tri(o);
  const VertexId w1 = tr.tv_[c], x = tr.tv_[next(c)], y = tr.tv_[prev(c)], w2 = tr.tv_[o];
  const CornerId na = tr.opp_[next(c)], nb = tr.opp_[prev(c)], nc = tr.opp_[next(o)], nd = tr.opp_[prev(o)];
  std::uint32_t la = no_index, lb = no_index, lc = no_index, ld = no_index;
  if (has_labels(tr)) {
    la = tr.edge_label_[next(c)];
    lb = tr.edge_label_[prev(c)];
    lc = tr.edge_label_[next(o)];
    ld = tr.edge_label_[prev(o)];
  }
  // t becomes (w1, x, w2), u becomes (w2, y, w1).
  set_triangle(tr, t, w1, x, w2);
  set_triangle(tr, u, w2, y, w1);
  link(tr, 3 * t + 0, nc);
  link(tr, 3 * t + 1, 3 * u + 1);
  link(tr, 3 * t + 2, nb);
  link(tr, 3 * u + 0, na);
  link(tr, 3 * u + 2, nd);
  if (has_labels(tr)) {
    tr.edge_label_[3 * t + 0] = lc;
    tr.edge_label_[3 * t + 1] = no_index;
    tr.edge_label_[3 * t + 2] = lb;
    tr.edge_label_[3 * u + 0] = la;
    tr.edge_label_[3 * u + 1] = no_index;
    tr.edge_label_[3 * u + 2] = ld;
  }
  tr.hint_ = 3 * t;
  return 3 * t + 1;
}

void Impl::legalize(Tr& tr, std::vector<CornerId>& stack) {
  while (!stack.empty()) {
    const CornerId c = stack.back();
    stack.pop_back();
    if (tr.tv_[c] == no_index || tr.is_constrained(c)) continue;
    if (!edge_is_illegal(tr, c)) continue;
    const CornerId d = flip(tr, c);
    const TriangleId t = tri(d), u = tri(tr.opp_[d]);
    stack.push_back(3 * t + 0);
    stack.push_back(3 * t + 2);
    stack.push_back(3 * u + 0);
    stack.push_back(3 * u + 2);
  }
}

// ---------------------------------------------------------------------------------------------
// Point location: a stochastic visibility walk (it terminates in every triangulation, Delaunay or
// not, with probability 1; the random source is a fixed-seed xorshift, so runs are reproducible).

template <class P>
Location Impl::locate(const Tr& tr, const P& p, CornerId start, std::uint64_t& rng) {
  Location loc;
  if (tr.real_triangles_ == 0) return loc;
  TriangleId t = start == no_index ? no_index : tri(start);
  if (t == no_index || t >= tr.triangle_slots() || tr.tv_[3 * t] == no_index) {
    t = 0;
    while (tr.tv_[3 * t] == no_index || is_ghost(tr, t)) ++t;
  }
  if (is_ghost(tr, t)) {
    for (std::uint32_t i = 0; i < 3; ++i)
      if (tr.tv_[3 * t + i] == infinite_vertex) {
        t = tri(tr.opp_[3 * t + i]);
        break;
      }
  }
  std::size_t steps = 0;
  const std::size_t limit = 64 * tr.tv_.size() + 1024;
  std::uint32_t entry = 3;  // the corner of t facing the edge the walk came through (3: none)
  std::uint32_t bits = 0, nbits = 0;
  for (;;) {
    if (++steps > limit) throw Error("triangulation: point location did not terminate (internal error)");
    // The edge just crossed has p on its left (strictly): skip it; test the other two in random order.
    std::uint32_t order[3];
    std::uint32_t count;
    if (nbits == 0) {
      bits = next_random(rng);
      nbits = 30;
    }
    if (entry == 3) {
      const std::uint32_t r = (bits & 3u) == 3u ? 0u : bits & 3u;
      bits >>= 2;
      nbits -= 2;
      order[0] = r;
      order[1] = (r + 1) % 3;
      order[2] = (r + 2) % 3;
      count = 3;
    } else {
      const std::uint32_t flip = bits & 1u;
      bits >>= 1;
      --nbits;
      order[0] = (entry + 1 + flip) % 3;
      order[1] = (entry + 2 - flip) % 3;
      count = 2;
    }
    bool moved = false;
    Sign s[3];
    if (entry != 3) s[entry] = Sign::positive;
    for (std::uint32_t k = 0; k < count; ++k) {
      const std::uint32_t i = order[k];
      const CornerId c = 3 * t + i;
      s[i] = orient(tr, tr.tv_[next(c)], tr.tv_[prev(c)], p);
      if (s[i] == Sign::negative) {
        const CornerId o = tr.opp_[c];
        const TriangleId n = tri(o);
        // Across a real triangle's edge, the triangle is a ghost exactly when its vertex facing
        // that edge is the infinite one.
        if (tr.tv_[o] == infinite_vertex) {
          loc.kind = Location::outside;
          loc.triangle = n;
          return loc;
        }
        t = n;
        entry = o % 3;
        moved = true;
        break;
      }
    }
    if (moved) continue;
    // p is in the closed triangle t.
    loc.triangle = t;
    int zeros = 0;
    CornerId zc = no_index;
    for (std::uint32_t i = 0; i < 3; ++i)
      if (s[i] == Sign::zero) {
        ++zeros;
        zc = 3 * t + i;
      }
    if (zeros == 0) {
      loc.kind = Location::inside;
    } else if (zeros == 1) {
      loc.kind = Location::on_edge;
      loc.corner = zc;
    } else {
      // Two zero orientations: p is the vertex shared by those two edges, the one whose own
      // orientation is not zero.
      loc.kind = Location::on_vertex;
      for (std::uint32_t i = 0; i < 3; ++i)
        if (s[i] != Sign::zero) loc.corner = 3 * t + i;
    }
    return loc;
  }
}

// ---------------------------------------------------------------------------------------------
// Insertion

VertexId Impl::add_vertex(Tr& tr, const Point2& p, VertexKind kind) {
  if (tr.points_.size() >= infinite_vertex - 1) throw Error("triangulation: too many vertices for 32-bit indices");
  tr.points_.push_back(p);
  if (!tr.exact_index_.empty()) tr.exact_index_.push_back(no_index);
  tr.kinds_.push_back(kind);
  tr.vertex_corner_.push_back(no_index);
  ++tr.live_vertices_;
  return static_cast<VertexId>(tr.points_.size() - 1);
}

void Impl::set_exact(Tr& tr, VertexId v, const ExactPoint2& p) {
  if (p.is_representable()) return;
  if (tr.exact_index_.empty()) tr.exact_index_.assign(tr.points_.size(), no_index);
  if (tr.exact_index_[v] != no_index) {
    tr.exact_[tr.exact_index_[v]] = p;
    return;
  }
  tr.exact_index_[v] = static_cast<std::uint32_t>(tr.exact_.size());
  tr.exact_.push_back(p);
  ++tr.exact_count_;
}

void Impl::clear_exact(Tr& tr, VertexId v) {
  if (tr.exact_index_.empty() || tr.exact_index_[v] == no_index) return;
  tr.exact_index_[v] = no_index;
  if (--tr.exact_count_ == 0) {
    tr.exact_index_.clear();
    tr.exact_.clear();
  }
}

template <class P>
VertexId Impl::insert_at(Tr& tr, const P& p, const Location& loc, VertexKind kind, VertexId existing) {
  // Seeds: the located triangle, and across the edge for a point on an edge.
  const TriangleId t0 = loc.triangle;
  CornerId split_corner = no_index;  // on a constrained edge: that edge is split, not a wall
  TriangleId forced = no_index;
  if (loc.kind == Location::on_edge) {
    forced = tri(tr.opp_[loc.corner]);
    if (tr.is_constrained(loc.corner)) split_corner = loc.corner;
  }
  if (tr.in_cavity_.size() < tr.triangle_slots()) tr.in_cavity_.resize(tr.triangle_slots() + 1024, 0);

  auto& cavity = tr.cavity_;
  auto& stack = tr.stack_;
  cavity.clear();
  stack.clear();
  auto& boundary = tr.boundary_;  // (members, not thread_local: no TLS lookup per insertion)
  boundary.clear();

  cavity.push_back(t0);
  tr.in_cavity_[t0] = 1;
  stack.push_back(3 * t0 + 2);
  stack.push_back(3 * t0 + 1);
  stack.push_back(3 * t0 + 0);
  std::uint32_t split_label = no_index;
  while (!stack.empty()) {
    const CornerId c = stack.back();
    stack.pop_back();
    const CornerId o = tr.opp_[c];
    const TriangleId n = tri(o);
    const bool constrained = tr.is_constrained(c);
    const bool crossable = !constrained || c == split_corner || o == split_corner;
    if (tr.in_cavity_[n]) continue;  // only the edge we came through (never taken twice)
    if (crossable && (n == forced || in_circle(tr, n, p))) {
      if (constrained) split_label = tr.edge_label_[c];
      tr.in_cavity_[n] = 1;
      cavity.push_back(n);
      stack.push_back(prev(o));
      stack.push_back(next(o));
      continue;
    }
    boundary.push_back({tr.tv_[next(c)], tr.tv_[prev(c)], o, constrained ? tr.edge_label_[c] : no_index});
  }
  // Remember the endpoints of a split constrained edge before the slots are overwritten.
  VertexId split_u = no_index, split_w = no_index;
  if (split_corner != no_index) {
    split_u = tr.tv_[next(split_corner)];
    split_w = tr.tv_[prev(split_corner)];
  }
  for (const TriangleId t : cavity) tr.in_cavity_[t] = 0;

  const std::size_t m = boundary.size();
  // (No % m in these loops: an integer division per edge cost a quarter of the insertion.)
  for (std::size_t j = 0; j < m; ++j)
    if (boundary[j].b != boundary[j + 1 == m ? 0 : j + 1].a)
      throw Error("triangulation: cavity is not a disk (internal error)");

  VertexId v = existing;
  if (v == no_index) {
    if constexpr (std::is_same_v<P, ExactPoint2>) {
      v = add_vertex(tr, p.rounded(), kind);
      set_exact(tr, v, p);
    } else {
      v = add_vertex(tr, p, kind);
    }
  }
  auto& slots = tr.slots_;
  slots.clear();
  for (std::size_t j = 0; j < m; ++j) {
    if (j < cavity.size()) {
      const TriangleId t = cavity[j];
      if (!is_ghost(tr, t)) --tr.real_triangles_;
      tr.tv_[3 * t] = tr.tv_[3 * t + 1] = tr.tv_[3 * t + 2] = no_index;  // now unset, reused below
      slots.push_back(t);
    } else {
      slots.push_back(new_triangle(tr));
    }
  }
  const bool labels = has_labels(tr);
  for (std::size_t j = 0; j < m; ++j) {
    const TriangleId t = slots[j];
    const auto& e = boundary[j];
    set_triangle(tr, t, v, e.a, e.b);
    link(tr, 3 * t, e.outer);
    if (labels) {
      tr.edge_label_[3 * t] = e.label;
      tr.edge_label_[3 * t + 1] = no_index;
      tr.edge_label_[3 * t + 2] = no_index;
    }
  }
  for (std::size_t j = 0; j < m; ++j) link(tr, 3 * slots[j] + 1, 3 * slots[j + 1 == m ? 0 : j + 1] + 2);
  tr.vertex_corner_[v] = 3 * slots[0];
  if (split_label != no_index) {
    // The two halves of the split edge: the spokes v -> split_u and v -> split_w.
    std::vector<SegmentId> segs = tr.labels_[split_label];
    bool first = true;
    for (std::size_t j = 0; j < m; ++j) {
      const TriangleId t = slots[j];
      const VertexId a = boundary[j].a;
      if (a != split_u && a != split_w) continue;
      // The edge v -> a is faced by corner 2 of (v, a, b).
      const std::uint32_t l = first ? split_label : new_label(tr, segs);
      first = false;
      tr.edge_label_[3 * t + 2] = l;
      tr.edge_label_[tr.opp_[3 * t + 2]] = l;
    }
  }
  // The next walk's start: a real triangle; on the hull, one next to the hull (points inserted in
  // spatial order outside the hull, as on a circle, then reach their hull edge in a step or two
  // instead of crossing the fan of long chords at v).
  tr.hint_ = 3 * slots[0];
  bool found_real = false;
  for (std::size_t j = 0; j < m; ++j) {
    if (is_ghost(tr, slots[j])) continue;
    if (!found_real) {
      tr.hint_ = 3 * slots[j];
      found_real = true;
    }
    if (is_ghost(tr, slots[j + 1 == m ? 0 : j + 1]) || is_ghost(tr, slots[j == 0 ? m - 1 : j - 1])) {
      tr.hint_ = 3 * slots[j];
      break;
    }
  }
  return v;
}

VertexId Impl::insert_by_flips(Tr& tr, const Point2& p, const Location& loc, VertexKind kind) {
  // Applies to a point inside a real triangle, on an edge between two real triangles, or outside
  // the hull (not on the line of a hull edge).
  CornerId c0 = no_index, o = no_index;
  if (loc.kind == Location::outside) return insert_outside_by_flips(tr, p, loc, kind);
  if (loc.kind == Location::on_edge) {
    c0 = loc.corner;
    o = tr.opp_[c0];
    if (tr.tv_[o] == infinite_vertex || tr.tv_[c0] == infinite_vertex) return no_index;
  } else if (loc.kind != Location::inside) {
    return no_index;
  }
  const bool labels = has_labels(tr);
  auto label_of = [&](CornerId c) { return labels ? tr.edge_label_[c] : no_index; };
  auto& stack = tr.stack_;
  stack.clear();
  // The closed fan of triangles (v, a_i, b_i) around v, counterclockwise (b_i == a_{i+1}), each
  // across its rim edge from `outer` with that edge's label; their rim corners go on the stack.
  struct Rim {
    TriangleId t;
    VertexId a, b;
    CornerId outer;
    std::uint32_t label;
  };
  auto fan = [&](VertexId v, std::initializer_list<Rim> rims) {
    for (const Rim& r : rims) {
      set_triangle(tr, r.t, v, r.a, r.b);
      link(tr, 3 * r.t, r.outer);
      if (labels) {
        tr.edge_label_[3 * r.t] = r.label;
        tr.edge_label_[3 * r.t + 1] = tr.edge_label_[3 * r.t + 2] = no_index;
      }
      stack.push_back(3 * r.t);
    }
    const Rim* prev_rim = rims.end() - 1;
    for (const Rim& r : rims) {
      link(tr, 3 * prev_rim->t + 1, 3 * r.t + 2);  // the spoke v - a
      prev_rim = &r;
    }
  };
  VertexId v = no_index;
  if (c0 == no_index) {
    // Inside t = (a, b, c): the fan (v, b, c), (v, c, a), (v, a, b).
    const TriangleId t = loc.triangle;
    const VertexId a = tr.tv_[3 * t], b = tr.tv_[3 * t + 1], c = tr.tv_[3 * t + 2];
    const CornerId na = tr.opp_[3 * t], nb = tr.opp_[3 * t + 1], nc = tr.opp_[3 * t + 2];
    const std::uint32_t la = label_of(3 * t), lb = label_of(3 * t + 1), lc = label_of(3 * t + 2);
    const TriangleId t1 = new_triangle(tr), t2 = new_triangle(tr);
    v = add_vertex(tr, p, kind);
    fan(v, {{t, b, c, na, la}, {t1, c, a, nb, lb}, {t2, a, b, nc, lc}});
  } else {
    // On the edge x -> y between (w1, x, y) and (w2, y, x): (v, y, w1), (v, w1, x), (v, x, w2),
    // (v, w2, y); a constrained edge's segments go to both halves.
    const VertexId w1 = tr.tv_[c0], x = tr.tv_[next(c0)], y = tr.tv_[prev(c0)], w2 = tr.tv_[o];
    const CornerId oa = tr.opp_[next(c0)], ob = tr.opp_[prev(c0)], oc = tr.opp_[next(o)], od = tr.opp_[prev(o)];
    const std::uint32_t la = label_of(next(c0)), lb = label_of(prev(c0)), lc = label_of(next(o)), ld = label_of(prev(o));
    const std::uint32_t split = label_of(c0);
    const TriangleId A = tri(c0), C = tri(o), B = new_triangle(tr), D = new_triangle(tr);
    v = add_vertex(tr, p, kind);
    fan(v, {{A, y, w1, oa, la}, {B, w1, x, ob, lb}, {C, x, w2, oc, lc}, {D, w2, y, od, ld}});
    if (split != no_index) {
      tr.edge_label_[3 * D + 1] = tr.edge_label_[3 * A + 2] = split;
      const std::uint32_t other = new_label(tr, tr.labels_[split]);
      tr.edge_label_[3 * B + 1] = tr.edge_label_[3 * C + 2] = other;
    }
  }
  flip_from(tr, v);
  tr.hint_ = tr.vertex_corner_[v];
  return v;
}

VertexId Impl::insert_outside_by_flips(Tr& tr, const Point2& p, const Location& loc, VertexKind kind) {
  // The ghost triangles whose hull edge p sees (strictly), in order along the hull: from loc's
  // ghost one way, then the other. A hull edge on p's line: the cavity search handles it.
  auto infinite_corner = [&](TriangleId g) {
    CornerId k = 3 * g;
    while (tr.tv_[k] != infinite_vertex) ++k;
    return k;
  };
  // The finite edge of ghost g runs u = vertex(next(k)) -> w = vertex(prev(k)) (outside on its left).
  auto sees = [&](TriangleId g) {
    const CornerId k = infinite_corner(g);
    return orient(tr, tr.tv_[next(k)], tr.tv_[prev(k)], p);
  };
  auto& ghosts = tr.cavity_;
  ghosts.clear();
  ghosts.push_back(loc.triangle);
  // From loc's ghost along the hull, appending the visible ghosts; returns the first unseen one, or
  // no_index for a hull edge on p's line. Forward: across the edge (w, infinite), faced by the
  // corner at u (the ghost after w); backward: across (infinite, u), faced by the corner at w.
  auto walk = [&](bool forward) -> TriangleId {
    for (TriangleId g = loc.triangle;;) {
      const CornerId k = infinite_corner(g);
      const TriangleId h = tri(tr.opp_[forward ? next(k) : prev(k)]);
      const Sign sd = sees(h);
      if (sd == Sign::zero) return no_index;
      if (sd == Sign::negative) return h;
      ghosts.push_back(h);
      g = h;
      if (ghosts.size() > tr.triangle_slots()) return no_index;  // (cannot happen: p sees no whole hull)
    }
  };
  const TriangleId after = walk(true);
  if (after == no_index) return no_index;
  std::reverse(ghosts.begin(), ghosts.end());
  const TriangleId before = walk(false);
  if (before == no_index) return no_index;
  // ghosts is now ordered from the one next to `after` to the one next to `before`.
  const TriangleId h1 = new_triangle(tr), h2 = new_triangle(tr);
  const VertexId v = add_vertex(tr, p, kind);
  auto& stack = tr.stack_;
  stack.clear();
  // Each visible ghost becomes a real triangle: its infinite vertex becomes v.
  for (const TriangleId g : ghosts) {
    const CornerId k = infinite_corner(g);
    CornerId t0 = 3 * g;
    VertexId q[3] = {tr.tv_[t0], tr.tv_[t0 + 1], tr.tv_[t0 + 2]};
    q[k - t0] = v;
    set_triangle(tr, g, q[0], q[1], q[2]);
    stack.push_back(k);  // at v, facing the old hull edge
  }
  // Two new ghosts close the hull at the ends: across the edge between v and the end vertex of
  // the first and of the last visible ghost, linked to the unseen ghost beyond and to each other.
  auto close = [&](TriangleId g, TriangleId h, TriangleId unseen) {
    // The corner of g facing its edge to v that was linked to `unseen`.
    for (CornerId c = 3 * g; c < 3 * g + 3; ++c) {
      const CornerId oc = tr.opp_[c];
      if (tri(oc) != unseen) continue;
      const VertexId a = tr.tv_[next(c)], b = tr.tv_[prev(c)];
      set_triangle(tr, h, b, a, infinite_vertex);  // across a -> b; its corner 2 faces b -> a
      link(tr, 3 * h + 2, c);
      if (has_labels(tr)) tr.edge_label_[3 * h] = tr.edge_label_[3 * h + 1] = tr.edge_label_[3 * h + 2] = no_index;
      // The edge (end vertex, infinite) goes to the unseen ghost; (v, infinite) to the other new ghost.
      const VertexId end = a == v ? b : a;
      // corner 0 (at b) faces a -> infinite; corner 1 (at a) faces infinite -> b.
      link(tr, end == a ? 3 * h + 0 : 3 * h + 1, oc);
      return end == a ? 3 * h + 1 : 3 * h + 0;  // the corner facing the edge (v, infinite)
    }
    throw Error("triangulation: hull insertion lost a ghost (internal error)");
  };
  const CornerId e1 = close(ghosts.front(), h1, after), e2 = close(ghosts.back(), h2, before);
  link(tr, e1, e2);
  flip_from(tr, v);
  tr.hint_ = tr.opp_[3 * h1 + 2];  // the real triangle on a new hull edge at v
  return v;
}

void Impl::flip_from(Tr& tr, VertexId v) {
  // Lawson's flips of the edges opposite v (each corner on the stack is at v).
  auto& stack = tr.stack_;
  const bool labels = has_labels(tr);
  while (!stack.empty()) {
    const CornerId c = stack.back();
    stack.pop_back();
    if (labels && tr.edge_label_[c] != no_index) continue;
    const CornerId oc = tr.opp_[c];
    const VertexId z = tr.tv_[oc];
    if (z == infinite_vertex) continue;
    if (in_circle_sign(tr, v, tr.tv_[next(c)], tr.tv_[prev(c)], z) != Sign::positive) continue;
    // (v, x, y) and (z, y, x) become (v, x, z) and (z, y, v).
    const TriangleId t = tri(c), u = tri(oc);
    flip(tr, c);
    stack.push_back(3 * t);      // faces x - z
    stack.push_back(3 * u + 2);  // faces z - y
  }
}

template Location Impl::locate<Point2>(const Tr&, const Point2&, CornerId, std::uint64_t&);
template Location Impl::locate<ExactPoint2>(const Tr&, const ExactPoint2&, CornerId, std::uint64_t&);
template VertexId Impl::insert_at<Point2>(Tr&, const Point2&, const Location&, VertexKind, VertexId);
template VertexId Impl::insert_at<ExactPoint2>(Tr&, const ExactPoint2&, const Location&, VertexKind, VertexId);

VertexId Impl::insert_pending(Tr& tr, const Point2& p, VertexKind kind) {
  // Duplicates among the pending points.
  for (const VertexId q : tr.pending_)
    if (tr.points_[q].x == p.x && tr.points_[q].y == p.y) return q;
  const VertexId v = add_vertex(tr, p, kind);
  tr.pending_.push_back(v);
  // A non-collinear triple: the first two pending points and p (every earlier pending point is on
  // the line of the first two, else the triangle would exist already).
  if (tr.pending_.size() < 3) return v;
  const VertexId a = tr.pending_[0], b = tr.pending_[1];
  const Sign o = orient(tr, a, b, v);
  if (o == Sign::zero) return v;
  const VertexId c = v;
  const VertexId x = o == Sign::positive ? a : b, y = o == Sign::positive ? b : a;
  // The first triangle (x, y, c) and its three ghosts.
  const TriangleId t = new_triangle(tr), g0 = new_triangle(tr), g1 = new_triangle(tr), g2 = new_triangle(tr);
  set_triangle(tr, t, x, y, c);
  set_triangle(tr, g0, y, x, infinite_vertex);  // across x -> y
  set_triangle(tr, g1, c, y, infinite_vertex);  // across y -> c
  set_triangle(tr, g2, x, c, infinite_vertex);  // across c -> x
  link(tr, 3 * t + 2, 3 * g0 + 2);
  link(tr, 3 * t + 0, 3 * g1 + 2);
  link(tr, 3 * t + 1, 3 * g2 + 2);
  link(tr, 3 * g0 + 0, 3 * g2 + 1);  // edge x - infinite
  link(tr, 3 * g0 + 1, 3 * g1 + 0);  // edge y - infinite
  link(tr, 3 * g1 + 1, 3 * g2 + 0);  // edge c - infinite
  if (has_labels(tr)) ensure_labels(tr);
  tr.hint_ = 3 * t;
  // The other pending points (collinear with a and b) go in normally.
  std::vector<VertexId> rest;
  for (const VertexId q : tr.pending_)
    if (q != x && q != y && q != c) rest.push_back(q);
  tr.pending_.clear();
  for (const VertexId q : rest) insert_at(tr, tr.points_[q], locate(tr, tr.points_[q], tr.hint_, tr.walk_rng_), tr.kinds_[q], q);
  return v;
}

VertexId Impl::insert_point(Tr& tr, const Point2& p, VertexKind kind, bool* created) {
  if (!is_finite(p)) throw InputError("<input>", 0, "point", "non-finite coordinate (NaN or Inf)");
  if (created != nullptr) *created = false;
  if (tr.real_triangles_ == 0) {
    const std::size_t before = tr.points_.size();
    const VertexId v = insert_pending(tr, p, kind);
    if (created != nullptr) *created = tr.points_.size() != before;
    return v;
  }
  const Location loc = locate(tr, p, tr.hint_, tr.walk_rng_);
  if (loc.kind == Location::on_vertex) return tr.tv_[loc.corner];
  if (created != nullptr) *created = true;
  const VertexId v = insert_by_flips(tr, p, loc, kind);
  return v != no_index ? v : insert_at(tr, p, loc, kind);
}

// ---------------------------------------------------------------------------------------------
// Public members

VertexId Triangulation::insert(const Point2& p, VertexKind kind) { return Impl::insert_point(*this, p, kind); }

VertexId Triangulation::insert(const Point2& p, TriangleId near, VertexKind kind) {
  if (near < triangle_slots() && !is_free_slot(near)) hint_ = 3 * near;
  return Impl::insert_point(*this, p, kind);
}

void Triangulation::insert(std::span<const Point2> points, std::span<VertexId> out, VertexKind kind,
                           const Budget& budget) {
  if (!out.empty() && out.size() != points.size())
    throw Error("Triangulation::insert: the output span must be empty or as long as the points");
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!is_finite(points[i]))
      throw InputError("<input>", 0, "vertex " + std::to_string(i), "non-finite coordinate (NaN or Inf)");
  const std::vector<std::uint32_t> order = spatial_order(points, 0x5eed, budget.threads);
  points_.reserve(points_.size() + points.size());
  kinds_.reserve(kinds_.size() + points.size());
  vertex_corner_.reserve(vertex_corner_.size() + points.size());
  tv_.reserve(tv_.size() + 6 * points.size() + 12);
  opp_.reserve(opp_.size() + 6 * points.size() + 12);
  advise_huge_pages(points_);
  advise_huge_pages(vertex_corner_);
  advise_huge_pages(tv_);
  advise_huge_pages(opp_);
  const std::size_t report_every = 1u << 14;
  // The points are read in spatial order, so from all over the input array: fetch each a few
  // insertions ahead (a cache miss inside the insertion would stall it; prefetched, they overlap).
  constexpr std::size_t ahead = 16;
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::uint32_t i = order[k];
#if defined(__GNUC__)
    if (k + ahead < order.size()) __builtin_prefetch(&points[order[k + ahead]]);
#endif
    if (budget.max_vertices != 0 && points_.size() >= budget.max_vertices)
      throw Cancelled("Triangulation::insert: the vertex budget (" + std::to_string(budget.max_vertices) +
                      ") ran out");
    if (budget.progress && k % report_every == 0 &&
        !budget.progress(static_cast<double>(k) / static_cast<double>(order.size())))
      throw Cancelled("Triangulation::insert: cancelled by the progress callback");
    const VertexId v = Impl::insert_point(*this, points[i], kind);
    if (!out.empty()) out[i] = v;
  }
}

std::vector<SegmentId> Triangulation::segments_of(CornerId c) const {
  if (!is_constrained(c)) return {};
  return labels_[edge_label_[c]];
}

CornerId Triangulation::find_edge(VertexId a, VertexId b) const {
  if (a >= points_.size() || vertex_corner_[a] == no_index) return no_index;
  const CornerId start = vertex_corner_[a];
  CornerId c = start;
  do {
    // Triangle (a, x, y) with c at a: the edge a -> x is faced by prev(c).
    if (tv_[next(c)] == b) return prev(c);
    c = next(opp_[next(c)]);
  } while (c != start);
  return no_index;
}

void Triangulation::reserve(std::size_t more_vertices, std::size_t more_triangles) {
  points_.reserve(points_.size() + more_vertices);
  kinds_.reserve(kinds_.size() + more_vertices);
  vertex_corner_.reserve(vertex_corner_.size() + more_vertices);
  tv_.reserve(tv_.size() + 3 * more_triangles);
  opp_.reserve(opp_.size() + 3 * more_triangles);
  if (!edge_label_.empty()) edge_label_.reserve(edge_label_.size() + 3 * more_triangles);
}

TriangleId Triangulation::locate(const Point2& p) const { return locate(p, no_index); }

TriangleId Triangulation::locate(const Point2& p, TriangleId near) const {
  if (!is_finite(p) || real_triangles_ == 0) return no_index;
  const CornerId start = near < triangle_slots() && !is_free_slot(near) ? 3 * near : hint_;
  std::uint64_t rng = walk_rng_;  // a local copy: the walk only reads the triangulation
  const Location loc = Impl::locate(*this, p, start, rng);
  return loc.kind == Location::outside ? no_index : loc.triangle;
}

std::vector<std::array<VertexId, 3>> Triangulation::triangles() const {
  std::vector<std::array<VertexId, 3>> out;
  out.reserve(real_triangles_);
  for (TriangleId t = 0; t < triangle_slots(); ++t)
    if (is_real(t)) out.push_back({tv_[3 * t], tv_[3 * t + 1], tv_[3 * t + 2]});
  return out;
}

}  // namespace gq
