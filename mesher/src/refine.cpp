// Chew's Algorithm A (see refine.hpp): grading, the priority queue of failing triangles, Travel
// toward the circumcenter, Insert or Split with the deletion of nearby circumcenter vertices.
//
// Every operation reports the triangle slots it wrote (Triangulation::record_changes); those are
// the only triangles to tag with their region and to grade again. An insertion of a free vertex,
// its flips and a deletion never cross a constrained edge, and region boundaries are constrained,
// so every triangle they write lies in the region of the triangle they started from; a split
// writes triangles on the two sides of the split edge, told apart by turning around each new vertex.
#include <gq/mesher/refine.hpp>

#include <gq/kernel/constructions.hpp>
#include <gq/kernel/error.hpp>
#include <gq/kernel/number_types.hpp>
#include <gq/kernel/predicates.hpp>

#include "detail/triangulation_impl.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <unordered_map>
#include <string>
#include <utility>
#include <vector>

namespace gq {

namespace {

using Tr = Triangulation;

inline CornerId next_corner(CornerId c) { return Tr::next(c); }
inline CornerId prev_corner(CornerId c) { return Tr::prev(c); }

// A region class: the attribute and area bound its triangles share.
struct RegionClass {
  double attribute = 0.0;
  double max_area = -1.0;
};

// A failing triangle waiting in the queue: the slot with its vertices when it was graded (stale
// when the slot holds other vertices now), and its circumradius.
struct Entry {
  double key;
  TriangleId t;
  std::array<VertexId, 3> v;
  std::uint32_t where = 0;  // the circumcenter's index along a Hilbert curve over the mesh's box
};

// The queue: largest circumcircle first, to within a factor 2^(1/8). A bucket per eighth of an
// octave of circumradius, first in first out within a bucket (triangles made one after the other
// lie next to each other, so the walks stay short), the largest bucket first. A
// binary heap would order exactly and cost a cache miss per level; the paper asks only that larger
// triangles go first, for the look of the mesh.
class BucketQueue {
 public:
  /// along_curve: each bucket is taken in the order of Entry::where (see pop()), else first in,
  /// first out.
  explicit BucketQueue(bool along_curve) : along_curve_(along_curve) {}
  void push(const Entry& e) {
    const std::size_t b = bucket(e.key);
    if (b >= buckets_.size()) buckets_.resize(b + 1);
    buckets_[b].items.push_back(e);
    if (size_ == 0 || b > top_) top_ = b;
    ++size_;
  }
  bool empty() const noexcept { return size_ == 0; }
  std::size_t size() const noexcept { return size_; }
  Entry pop() {
    while (buckets_[top_].head == buckets_[top_].items.size()) --top_;
    Bucket& q = buckets_[top_];
    if (along_curve_ && q.head == q.sorted) {
      // What has come in since the last sort, along the curve: consecutive triangles lie close
      // together, so their slots and points are mostly in cache. (A short tail, mostly the
      // triangles the last few operations made, is close together already: 5% less time.)
      if (q.items.size() - q.head >= 16)
        std::sort(q.items.begin() + static_cast<std::ptrdiff_t>(q.head), q.items.end(),
                  [](const Entry& x, const Entry& y) { return x.where < y.where; });
      q.sorted = q.items.size();
    }
    const Entry e = q.items[q.head++];
    if (q.head == q.items.size()) {
      q.items.clear();
      q.head = q.sorted = 0;
    }
    --size_;
    return e;
  }

 private:
  struct Bucket {
    std::vector<Entry> items;
    std::size_t head = 0, sorted = 0;  // items before `sorted` are in curve order from head on
  };
  static std::size_t bucket(double r) {
    if (!(r > 0)) return 0;
    if (!std::isfinite(r)) return 8 * 2200;
    int e = 0;
    const double m = std::frexp(r, &e);  // r = m 2^e, m in [0.5, 1)
    const auto eighth = static_cast<int>((m - 0.5) * 16);  // 0..7 (linear within the octave)
    return static_cast<std::size_t>(8 * (e + 1100) + std::clamp(eighth, 0, 7));
  }
  std::vector<Bucket> buckets_;
  std::size_t top_ = 0, size_ = 0;
  bool along_curve_;
};

// A protected corner: two segments meeting at input vertex `apex` at under 60 degrees.
struct Corner {
  VertexId apex;
  std::vector<SegmentId> first, second;  // the segments of the two edges at the apex
  double degrees;
};

// The circumcenter in doubles, for grading and the queue's order (the point inserted comes from the
// kernel's certified construction): offsets scaled by a power of two first, so that tiny and huge
// triangles neither underflow nor overflow. r receives the circumradius (infinite when degenerate).
Point2 circumcenter_plain(const Point2& a, const Point2& b, const Point2& c, double& r) {
  double bx = b.x - a.x, by = b.y - a.y, cx = c.x - a.x, cy = c.y - a.y;
  const double m = std::max({std::fabs(bx), std::fabs(by), std::fabs(cx), std::fabs(cy)});
  // Within [2^-400, 2^400] no product below under- or overflows: no scaling (e = 0).
  const int e = (m > 0x1p-400 && m < 0x1p400) || !(m > 0 && std::isfinite(m)) ? 0 : std::ilogb(m);
  if (e != 0) {
    bx = std::ldexp(bx, -e);
    by = std::ldexp(by, -e);
    cx = std::ldexp(cx, -e);
    cy = std::ldexp(cy, -e);
  }
  const double d = 2.0 * (bx * cy - by * cx);
  const double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  const double ux = (cy * b2 - by * c2) / d, uy = (bx * c2 - cx * b2) / d;
  if (!std::isfinite(ux) || !std::isfinite(uy)) {
    r = INFINITY;
    return a;
  }
  if (e == 0) {
    r = std::sqrt(ux * ux + uy * uy);
    return {a.x + ux, a.y + uy};
  }
  r = std::ldexp(std::hypot(ux, uy), e);
  return {a.x + std::ldexp(ux, e), a.y + std::ldexp(uy, e)};
}

double distance(const Point2& p, const Point2& q) { return std::hypot(p.x - q.x, p.y - q.y); }

// Whether the angle between the vectors u and w is under 60 degrees, exactly:
// u.w > 0 and 4 (u.w)^2 > |u|^2 |w|^2.
bool angle_below_60(const Point2& apex, const Point2& a, const Point2& b) {
  const Rational ux = to_rational(a.x) - to_rational(apex.x), uy = to_rational(a.y) - to_rational(apex.y);
  const Rational wx = to_rational(b.x) - to_rational(apex.x), wy = to_rational(b.y) - to_rational(apex.y);
  const Rational dot = ux * wx + uy * wy;
  if (dot <= 0) return false;
  return 4 * dot * dot > (ux * ux + uy * uy) * (wx * wx + wy * wy);
}

double angle_degrees(const Point2& apex, const Point2& a, const Point2& b) {
  double ux = a.x - apex.x, uy = a.y - apex.y, wx = b.x - apex.x, wy = b.y - apex.y;
  // Each vector scaled by its own power of two first (the angle does not change): the products
  // neither overflow nor underflow, even when one vector is subnormal and the other is not.
  const double mu = std::max(std::fabs(ux), std::fabs(uy)), mw = std::max(std::fabs(wx), std::fabs(wy));
  if (!(mu > 0) || !(mw > 0) || !std::isfinite(mu) || !std::isfinite(mw)) return 0.0;
  const int eu = std::ilogb(mu), ew = std::ilogb(mw);
  ux = std::ldexp(ux, -eu);
  uy = std::ldexp(uy, -eu);
  wx = std::ldexp(wx, -ew);
  wy = std::ldexp(wy, -ew);
  return std::atan2(std::fabs(ux * wy - uy * wx), ux * wx + uy * wy) * 180.0 / 3.14159265358979323846;
}

class Refiner {
 public:
  Refiner(Tr& tr, const Domain& domain, const QualityOptions& opt, RefineReport& report)
      : tr_(tr), domain_(domain), opt_(opt), rep_(report) {}

  void run();

 private:
  using Reason = UnrefinedTriangle::Reason;

  void classify();
  void constrain_boundary();
  void find_corners();
  void compute_h();
  void grade(TriangleId t);
  void grade_changed();
  bool fails_shape(const Point2& a, const Point2& b, const Point2& c) const;
  bool fails_size(TriangleId t, const Point2& a, const Point2& b, const Point2& c) const;
  std::optional<std::size_t> exempt_corner(TriangleId t) const;
  bool on_segments(VertexId v, const std::vector<SegmentId>& segs) const;
  void refine_triangle(const Entry& e);
  bool split_edge(CornerId k, const Entry& e);
  void delete_near(VertexId s, double l);
  std::size_t coarsen();
  bool changed_pass() const;
  void work_off_queue();
  void reserve_for_area_bounds();
  Entry pop();
  // Off-centers are placed for the angle theta' whose half-angle cotangent is 0.95 of theta's.
  void set_off_bound() {
    if (!bound_) return;
    const double half = bound_->degrees() * (3.14159265358979323846 / 360.0);
    off_bound_.emplace(std::min(60.0, std::atan(std::tan(half) / 0.95) * (360.0 / 3.14159265358979323846)));
    off_half_sine_ = std::sin(off_bound_->degrees() * (3.14159265358979323846 / 360.0));
  }
  double off_half_sine_ = 1.0;  // sin(theta' / 2)
  void give_up(const Entry& e, Reason why) { give_up(e.v, why); }
  void give_up(const std::array<VertexId, 3>& v, Reason why);
  std::optional<Reason> given_up(const std::array<VertexId, 3>& v) const;
  bool current(const Entry& e) const;
  std::array<VertexId, 3> vertices(TriangleId t) const {
    return {tr_.vertex(3 * t), tr_.vertex(3 * t + 1), tr_.vertex(3 * t + 2)};
  }
  void tag_changed(std::uint32_t cls) {
    for (const TriangleId u : log_) tag(u, cls);
  }
  void tag(TriangleId u, std::uint32_t cls) {
    if (u >= cls_.size()) cls_.resize(tr_.triangle_slots(), no_index);
    cls_[u] = tr_.is_real(u) ? cls : no_index;
  }
  std::uint32_t cls_of(TriangleId u) const { return u < cls_.size() ? cls_[u] : no_index; }
  void settle();
  void round_crossings(bool last);
  void renumber(const Triangulation& before);
  bool finish();
  // The logged slots still tagged `pending` take the region of a neighbour across an unconstrained
  // edge, from the tagged ones outward (regions are bounded by constrained edges).
  static constexpr std::uint32_t pending = 0xfffffffdu;
  void flood_pending() {
    for (bool progress = true; progress;) {
      progress = false;
      for (const TriangleId u : log_) {
        if (cls_of(u) != pending) continue;
        for (CornerId c = 3 * u; c < 3 * u + 3; ++c) {
          if (tr_.is_constrained(c)) continue;
          const std::uint32_t other = cls_of(tr_.opposite(c) / 3);
          if (other == pending) continue;
          tag(u, other);
          progress = true;
          break;
        }
      }
    }
    for (const TriangleId u : log_)
      if (cls_of(u) == pending) tag(u, no_index);  // (not reached: enclosed by constrained and new edges)
  }

  Tr& tr_;
  const Domain& domain_;
  const QualityOptions& opt_;
  RefineReport& rep_;
  std::optional<AngleBound> bound_;
  std::optional<AngleBound> off_bound_;  // where off-centers are placed (a little above bound_)
  bool worst_first_ = false;             // RefineOrder::worst_shape in effect
  // Above 30 degrees, the second phase: the mesh the first (30 degrees) left, and per vertex of it
  // the shortest edge at it; a triangle's scale is the least of those at the vertices of the
  // first-phase triangle holding its centroid.
  bool phase_two_ = false;
  const AngleBound thirty_{30.0};  // the bound the second phase never leaves a triangle below
  std::optional<Triangulation> phase_one_;
  std::vector<double> scale_;
  TriangleId scale_hint_ = no_index;
  double scale_at(const Point2& p) {
    const TriangleId t = phase_one_->locate(p, scale_hint_);
    if (t == no_index) return INFINITY;
    scale_hint_ = t;
    return std::min({scale_[phase_one_->vertex(3 * t)], scale_[phase_one_->vertex(3 * t + 1)],
                     scale_[phase_one_->vertex(3 * t + 2)]});
  }
  std::vector<RegionClass> classes_;
  std::vector<std::uint32_t> cls_;  // per slot: region class, or no_index (not kept)
  std::vector<TriangleId> log_;
  // The Hilbert curve index of a point, over the box of the mesh's vertices (outside: clamped).
  double box_x_ = 0, box_y_ = 0, box_scale_ = 0;
  std::uint32_t curve_index(const Point2& p) const {
    auto cell = [this](double v, double lo) {
      const double c = (v - lo) * box_scale_;
      return c > 0 ? static_cast<std::uint32_t>(std::min(c, 65535.0)) : 0u;  // (NaN: 0)
    };
    return hilbert_cell_index(cell(p.x, box_x_), cell(p.y, box_y_));
  }
  // The failing triangles (worst_first_: those failing on size only), along the curve in each
  // bucket; with worst_first_ those failing on shape, by circumradius / shortest edge, first in
  // first out in each bucket (which gives off-centers 5% fewer triangles than the curve's order).
  BucketQueue queue_{true};
  BucketQueue shape_queue_{false};
  std::vector<Corner> corners_;
  std::vector<std::uint8_t> apex_;  // per vertex: a protected corner
  std::map<std::array<VertexId, 3>, Reason> given_up_;  // sorted vertex triples
  // Curved boundaries: per segment id the curve (no_index: straight), per vertex its parameter on
  // the curve it was placed on (vertices on a curved segment's chain).
  // A vertex can have two parameters on one curve (the seam of a closed curve: 0 and 2 pi), so an
  // edge takes, for each end, the parameter within its segment's range.
  std::vector<std::uint32_t> segment_curve_;
  std::vector<std::array<double, 2>> segment_range_;  // per segment id: t_begin, t_end
  std::unordered_multimap<VertexId, std::pair<std::uint32_t, double>> parameter_;
  std::optional<double> parameter_in(VertexId v, std::uint32_t curve, const std::array<double, 2>& range) const {
    const double lo = std::min(range[0], range[1]), hi = std::max(range[0], range[1]);
    const double slack = 1e-12 * (hi - lo);
    const auto [b, e] = parameter_.equal_range(v);
    for (auto it = b; it != e; ++it)
      if (it->second.first == curve && it->second.second >= lo - slack && it->second.second <= hi + slack)
        return it->second.second;
    return std::nullopt;
  }
  double floor_ = 0.0;
  std::size_t added_ = 0;  // vertices added (inserted + split)
  // Roundings of crossing vertices after which the triangles they spoil are refined again (see
  // settle()); after more, those triangles are given up (Reason::crossing_rounding).
  static constexpr std::size_t refined_roundings = 4;
  std::size_t steps_ = 0;
};

void Refiner::classify() {
  cls_.assign(tr_.triangle_slots(), no_index);
  std::map<std::pair<double, double>, std::uint32_t> ids;
  for (TriangleId t = 0; t < tr_.triangle_slots(); ++t) {
    if (!domain_.is_inside(t) || !tr_.is_real(t)) continue;
    RegionClass c;
    if (t < domain_.attribute.size()) c.attribute = domain_.attribute[t];
    if (t < domain_.max_area.size()) c.max_area = domain_.max_area[t];
    const auto [it, fresh] = ids.emplace(std::make_pair(c.attribute, c.max_area), static_cast<std::uint32_t>(classes_.size()));
    if (fresh) classes_.push_back(c);
    cls_[t] = it->second;
  }
}

// Every edge between a kept triangle and anything else must be constrained (the hull edges of a
// convex-hull domain are not yet): Travel then never leaves the domain.
void Refiner::constrain_boundary() {
  SegmentId next_id = 0;
  for (const SegmentId s : tr_.segment_ids()) next_id = std::max(next_id, s + 1);
  std::vector<std::array<VertexId, 2>> open;
  for (TriangleId t = 0; t < tr_.triangle_slots(); ++t) {
    if (cls_of(t) == no_index) continue;
    for (CornerId c = 3 * t; c < 3 * t + 3; ++c) {
      if (tr_.is_constrained(c)) continue;
      if (cls_of(tr_.opposite(c) / 3) != no_index) continue;
      open.push_back({tr_.vertex(next_corner(c)), tr_.vertex(prev_corner(c))});
    }
  }
  for (const auto& e : open) {
    if (tr_.insert_segment(e[0], e[1], next_id)) {
      ++next_id;
      ++rep_.hull_segments;
    }
  }
}

// Which segments pass through v: the labels of the constrained edges at v.
std::vector<SegmentId> segments_through(const Tr& tr, VertexId v) {
  std::vector<SegmentId> out;
  const CornerId start = tr.corner_of(v);
  if (start == no_index) return out;
  CornerId c = start;
  do {
    // Triangle (v, x, y) with c at v: the edge v -> x is faced by prev(c).
    if (tr.is_constrained(prev_corner(c)))
      for (const SegmentId s : tr.segments_of(prev_corner(c))) out.push_back(s);
    c = next_corner(tr.opposite(next_corner(c)));
  } while (c != start);
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

void Refiner::find_corners() {
  apex_.assign(tr_.vertex_count(), 0);
  for (VertexId v = 0; v < tr_.vertex_count(); ++v) {
    // Input vertices and crossings (two segments crossing at a small angle force it as much).
    if (!tr_.is_live(v) || (tr_.kind(v) != VertexKind::input && tr_.kind(v) != VertexKind::crossing) ||
        tr_.corner_of(v) == no_index)
      continue;
    // The constrained edges at v in counterclockwise order: corner prev(c) faces edge v -> x.
    std::vector<CornerId> edges;
    const CornerId start = tr_.corner_of(v);
    CornerId c = start;
    do {
      if (tr_.is_constrained(prev_corner(c))) edges.push_back(c);
      c = next_corner(tr_.opposite(next_corner(c)));
    } while (c != start);
    if (edges.size() < 2) continue;
    for (std::size_t i = 0; i < edges.size(); ++i) {
      const CornerId ci = edges[i], cj = edges[(i + 1) % edges.size()];
      // The wedge from edge v -> x_i counterclockwise to v -> x_j; kept when its first triangle is.
      if (cls_of(ci / 3) == no_index) continue;
      const VertexId xi = tr_.vertex(next_corner(ci)), xj = tr_.vertex(next_corner(cj));
      if (xi == infinite_vertex || xj == infinite_vertex || xi == xj) continue;
      const Point2 &pv = tr_.point(v), &pi = tr_.point(xi), &pj = tr_.point(xj);
      if (orientation(pv, pi, pj) != Sign::positive) continue;  // a wedge of 180 degrees or more
      if (!angle_below_60(pv, pi, pj)) continue;
      corners_.push_back({v, tr_.segments_of(prev_corner(ci)), tr_.segments_of(prev_corner(cj)), angle_degrees(pv, pi, pj)});
      apex_[v] = 1;
    }
  }
  for (const Corner& k : corners_)
    if (rep_.corners.empty() || rep_.corners.back() != k.apex) rep_.corners.push_back(k.apex);
}

// The paper's h: the smallest of the line-of-sight distances between sources that do not meet
// and half the shortest source edge, taken over the CDT (nearest visible pairs are its edges, and
// a vertex's nearest point on a segment it sees lies in a triangle on that segment).
void Refiner::compute_h() {
  double h = INFINITY;
  for (TriangleId t = 0; t < tr_.triangle_slots(); ++t) {
    if (!tr_.is_real(t)) continue;
    for (CornerId c = 3 * t; c < 3 * t + 3; ++c) {
      const Point2 &w = tr_.point(tr_.vertex(c)), &p = tr_.point(tr_.vertex(next_corner(c))),
                   &q = tr_.point(tr_.vertex(prev_corner(c)));
      const double len = distance(p, q);
      if (!(len > 0)) continue;
      if (!tr_.is_constrained(c)) {
        h = std::min(h, len);
        continue;
      }
      h = std::min(h, len / 2);
      // The distance from the opposite vertex to the edge, where its foot lies inside the edge.
      const double ex = (q.x - p.x) / len, ey = (q.y - p.y) / len;
      const double along = (w.x - p.x) * ex + (w.y - p.y) * ey;
      if (along > 0 && along < len) {
        const double height = std::fabs(ex * (w.y - p.y) - ey * (w.x - p.x));
        if (height > 0) h = std::min(h, height);
      }
    }
  }
  rep_.h = std::isfinite(h) ? h : 0.0;
}

bool Refiner::fails_shape(const Point2& a, const Point2& b, const Point2& c) const {
  return bound_ && smallest_angle_below(Triangle2{a, b, c}, *bound_);
}

bool Refiner::fails_size(TriangleId t, const Point2& a, const Point2& b, const Point2& c) const {
  const double area = 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
  if (opt_.max_area > 0 && area > opt_.max_area) return true;
  if (opt_.region_areas) {
    const double m = classes_[cls_[t]].max_area;
    if (m > 0 && area > m) return true;
  }
  if (opt_.size) {
    double r = 0;
    const Point2 cc = circumcenter_plain(a, b, c, r);
    const double hh = opt_.size(cc);
    if (hh > 0 && r > hh) return true;
  }
  if (opt_.too_big && opt_.too_big(a, b, c)) return true;
  return false;
}

bool Refiner::on_segments(VertexId v, const std::vector<SegmentId>& segs) const {
  const std::vector<SegmentId> through = segments_through(tr_, v);
  for (const SegmentId s : segs)
    if (std::binary_search(through.begin(), through.end(), s)) return true;
  return false;
}

// The corner that forces triangle t below the bound, if any: its shortest edge joins the two
// segments of a protected corner, or the apex to one of them while the third vertex lies on the other.
std::optional<std::size_t> Refiner::exempt_corner(TriangleId t) const {
  if (corners_.empty()) return std::nullopt;
  const auto v = vertices(t);
  double best = INFINITY;
  std::uint32_t k = 0;  // the shortest edge faces corner k
  for (std::uint32_t i = 0; i < 3; ++i) {
    const double l = distance(tr_.point(v[(i + 1) % 3]), tr_.point(v[(i + 2) % 3]));
    if (l < best) {
      best = l;
      k = i;
    }
  }
  const VertexId p = v[(k + 1) % 3], q = v[(k + 2) % 3], r = v[k];
  for (std::size_t i = 0; i < corners_.size(); ++i) {
    const Corner& cn = corners_[i];
    for (const bool swap : {false, true}) {
      const VertexId x = swap ? q : p, y = swap ? p : q;
      const bool x_ok = x == cn.apex || on_segments(x, cn.first);
      if (!x_ok) continue;
      const bool y_ok = y == cn.apex || on_segments(y, cn.second);
      if (!y_ok) continue;
      // The corner and a vertex on one segment: the third vertex must lie on the other one.
      if (x == cn.apex && !on_segments(r, cn.first)) continue;
      if (y == cn.apex && !on_segments(r, cn.second)) continue;
      return i;
    }
  }
  return std::nullopt;
}

void Refiner::grade(TriangleId t) {
  // (A slot freed since it was tagged keeps its tag: the second phase grades every slot.)
  if (cls_of(t) == no_index || !tr_.is_real(t)) return;
  const auto v = vertices(t);
  const Point2 &a = tr_.point(v[0]), &b = tr_.point(v[1]), &c = tr_.point(v[2]);
  const bool shape = fails_shape(a, b, c) && !exempt_corner(t);
  if (!shape && !fails_size(t, a, b, c)) return;
  if (!given_up_.empty() && given_up(v)) return;
  double r = 0;
  const Point2 center = circumcenter_plain(a, b, c, r);
  const std::uint32_t where = curve_index(center);
  if (worst_first_ && shape) {
    const double l = std::min({distance(a, b), distance(b, c), distance(c, a)});
    shape_queue_.push({r / l, t, v, where});  // (a NaN or infinite ratio goes first or last; either terminates)
    return;
  }
  queue_.push({r, t, v, where});
}

Entry Refiner::pop() { return shape_queue_.empty() ? queue_.pop() : shape_queue_.pop(); }

void Refiner::grade_changed() {
  // A slot may be written several times by one operation: grade each once, in slot order.
  std::sort(log_.begin(), log_.end());
  log_.erase(std::unique(log_.begin(), log_.end()), log_.end());
  for (const TriangleId u : log_) grade(u);
  log_.clear();
}

bool Refiner::current(const Entry& e) const {
  return e.t < tr_.triangle_slots() && vertices(e.t) == e.v && cls_of(e.t) != no_index;
}

void Refiner::give_up(const std::array<VertexId, 3>& v, Reason why) {
  auto sorted = v;
  std::sort(sorted.begin(), sorted.end());
  given_up_.emplace(sorted, why);
}

std::optional<UnrefinedTriangle::Reason> Refiner::given_up(const std::array<VertexId, 3>& v) const {
  auto sorted = v;
  std::sort(sorted.begin(), sorted.end());
  const auto it = given_up_.find(sorted);
  if (it == given_up_.end()) return std::nullopt;
  return it->second;
}

void Refiner::refine_triangle(const Entry& e) {
  const Point2 &a = tr_.point(e.v[0]), &b = tr_.point(e.v[1]), &c = tr_.point(e.v[2]);
  const Triangle2 tri{a, b, c};
  // The point to insert: any point near the circumcenter serves (Chew, section 5), so doubles do,
  // unless the triangle is so flat that they lose the center; then the kernel's construction.
  Point2 target;
  double rr = 0;
  const Point2 plain = circumcenter_plain(a, b, c, rr);
  const double lengths[3] = {distance(b, c), distance(c, a), distance(a, b)};  // facing a, b, c
  const std::uint32_t far = lengths[0] >= lengths[1] && lengths[0] >= lengths[2] ? 0 : lengths[1] >= lengths[2] ? 1 : 2;
  // Off-centers differ from the circumcenter only where the smallest angle is under theta' / 2
  // (sin(alpha) = shortest / 2r): elsewhere the circumcenter is what off_center() would return,
  // and the doubles' one does as well (either choice near the limit is a valid point).
  const double shortest = std::min({lengths[0], lengths[1], lengths[2]});
  const bool off = opt_.off_centers && bound_ && !(shortest >= 2 * rr * off_half_sine_ * (1 + 0x1p-20));
  const bool use_plain = !off && std::isfinite(rr) && rr < 1e6 * lengths[far];
  if (use_plain) {
    target = plain;
  } else {
    try {
      target = off ? off_center(tri, *off_bound_).point : circumcenter(tri).point;
    } catch (const Error&) {
      give_up(e, Reason::not_representable);
      return;
    }
  }
  const double r = use_plain ? rr : distance(target, a);
  if (!(r >= floor_)) {
    give_up(e, Reason::edge_floor);
    return;
  }
  // The second phase leaves a triangle that is small for its place in the first phase's mesh, has
  // its smallest angle at least 30 degrees and fails on shape only.
  if (phase_two_ && rr < scale_at({(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3}) / 4 &&
      !smallest_angle_below(tri, thirty_) && !fails_size(e.t, a, b, c)) {
    give_up(e, Reason::angle_unreachable);
    return;
  }
  // Travel from a vertex whose wedge holds the target strictly, so that the sight line starts into
  // the triangle (from a vertex on a segment it could otherwise leave on the segment's other side
  // without crossing it). The vertex facing the longest edge always qualifies for a circumcenter.
  VertexId source = use_plain ? e.v[far] : no_index;
  for (std::uint32_t i = 0; i < 3 && source == no_index; ++i) {
    const Point2 &pi = tr_.point(e.v[i]), &pj = tr_.point(e.v[(i + 1) % 3]), &pk = tr_.point(e.v[(i + 2) % 3]);
    if (orientation(pi, pj, target) == Sign::positive && orientation(pi, target, pk) == Sign::positive) source = e.v[i];
  }
  if (source == no_index) {
    // No vertex sees the point through the triangle (an off-center behind a vertex, or a center on
    // an edge's line): the circumcenter instead, which the vertex facing the longest edge sees.
    try {
      target = circumcenter(tri).point;
    } catch (const Error&) {
      give_up(e, Reason::not_representable);
      return;
    }
    source = e.v[far];
  }
  // A target strictly inside the triangle itself (most well-shaped triangles, refined for size):
  // reached, no walk.
  TravelResult path;
  if (orientation(a, b, target) == Sign::positive && orientation(b, c, target) == Sign::positive &&
      orientation(c, a, target) == Sign::positive) {
    path.reached = true;
    path.triangle = e.t;
  } else {
    path = tr_.travel(source, target);
  }
  CornerId blocked = no_index;
  if (path.reached) {
    const TriangleId t = path.triangle;
    if (cls_of(t) == no_index) {  // (cannot happen: the domain's boundary is constrained)
      give_up(e, Reason::not_representable);
      return;
    }
    // The target on a constrained edge of its triangle: that edge blocks it. (A target equal to a
    // vertex is found by the insertion, which then adds nothing.)
    for (CornerId k = 3 * t; k < 3 * t + 3; ++k)
      if (tr_.is_constrained(k) &&
          orientation(tr_.point(tr_.vertex(next_corner(k))), tr_.point(tr_.vertex(prev_corner(k))), target) == Sign::zero)
        blocked = k;
    if (blocked == no_index) {
      if (added_ >= opt_.max_steiner) {
        give_up(e, Reason::steiner_budget);
        return;
      }
      const std::uint32_t cls = cls_of(t);
      const std::size_t before = tr_.vertex_count();
      tr_.insert(target, t, VertexKind::free);
      if (tr_.vertex_count() == before) {
        log_.clear();
        give_up(e, Reason::not_representable);
        return;
      }
      ++added_;
      ++rep_.inserted;
      tag_changed(cls);
      grade_changed();
      // Still there: the point went in but not into the triangle's circumcircle (a center rounded
      // far off, for a triangle with an edge of a few ulps). Trying again would add the same point.
      if (current(e)) give_up(e, Reason::not_representable);
      return;
    }
  } else {
    blocked = path.corner;
  }
  if (blocked == no_index || !tr_.is_constrained(blocked)) {
    give_up(e, Reason::not_representable);
    return;
  }
  if (!opt_.split_segments) {
    give_up(e, Reason::no_segment_split);
    return;
  }
  if (!split_edge(blocked, e)) return;
  // The triangle may still be there (the split vertex outside its circumcircle): try it again.
  if (current(e)) queue_.push(e);
}

// Splits the constrained edge facing corner k (halves, thirds, or a concentric shell at a protected
// corner), tags and grades what changed, and deletes the free vertices near the new vertices.
bool Refiner::split_edge(CornerId k, const Entry& e) {
  const VertexId p = tr_.vertex(next_corner(k)), q = tr_.vertex(prev_corner(k));
  const Point2 pp = tr_.point(p), pq = tr_.point(q);
  const double len = distance(pp, pq);
  const std::uint32_t left = cls_of(k / 3), right = cls_of(tr_.opposite(k) / 3);
  const bool apex_p = p < apex_.size() && apex_[p] != 0, apex_q = q < apex_.size() && apex_[q] != 0;
  enum { halves, thirds, shell, curved } how = halves;
  // A piece of a curve: its point at the mean parameter, when both ends' parameters are known.
  Point2 curve_point{};
  double curve_t = 0;
  std::uint32_t curve = no_index;
  if (!segment_curve_.empty()) {
    for (const SegmentId sg : tr_.segments_of(k)) {
      if (sg >= segment_curve_.size() || segment_curve_[sg] == no_index) continue;
      const std::optional<double> tp = parameter_in(p, segment_curve_[sg], segment_range_[sg]),
                                  tq = parameter_in(q, segment_curve_[sg], segment_range_[sg]);
      if (!tp || !tq) continue;
      curve = segment_curve_[sg];
      curve_t = 0.5 * (*tp + *tq);
      curve_point = opt_.curves[curve].point(curve_t);
      const Point2 mid{0.5 * (pp.x + pq.x), 0.5 * (pp.y + pq.y)};
      if (is_finite(curve_point) && distance(curve_point, mid) < 0.5 * len) how = curved;
      break;
    }
  }
  if (how == curved) {
    // (the curve's point, below)
  } else if (apex_p != apex_q)
    how = shell;
  else if (len >= 2 * std::sqrt(3.0) * rep_.h && len <= 4 * rep_.h)
    how = thirds;
  const std::size_t count = how == thirds ? 2 : 1;
  double l = how == thirds ? len / 3 : len / 2;
  Point2 shell_point{};
  if (how == curved) l = std::min(distance(curve_point, pp), distance(curve_point, pq));
  if (how == shell) {
    const Segment2 s = apex_p ? Segment2{pp, pq} : Segment2{pq, pp};
    try {
      shell_point = split_at_power_of_two(s, shell_exponent(s)).point;
    } catch (const Error&) {
      give_up(e, Reason::not_representable);
      return false;
    }
    l = std::min(distance(shell_point, pp), distance(shell_point, pq));
  }
  if (!(l >= floor_)) {
    give_up(e, Reason::edge_floor);
    return false;
  }
  if (added_ + count > opt_.max_steiner || added_ + count < added_) {
    give_up(e, Reason::steiner_budget);
    return false;
  }
  std::vector<VertexId> made;
  const std::size_t vertices_before = tr_.vertex_count();
  try {
    if (how == curved) {
      made.push_back(tr_.split_at(k, curve_point));
      parameter_.emplace(made.back(), std::make_pair(curve, curve_t));
    } else if (how == shell) {
      made.push_back(tr_.split_at(k, shell_point));
    } else if (how == halves) {
      made.push_back(tr_.split(k, 1, 2));
    } else {
      const VertexId s1 = tr_.split(k, 1, 3);
      made.push_back(s1);
      const CornerId rest = tr_.find_edge(s1, q);
      if (rest != no_index && tr_.is_constrained(rest)) made.push_back(tr_.split(rest, 1, 2));
    }
  } catch (const Error&) {
    // Too short to split (the point rounds onto a vertex): what was made stays.
    if (made.empty()) {
      log_.clear();
      give_up(e, Reason::not_representable);
      return false;
    }
  }
  // A split point off the edge's line reroutes the edge's segments through it; when another segment
  // passes within an ulp or so, the new pieces cross it and make crossing vertices too (rounded at
  // the end). No budget can foresee them: they are counted apart, not against max_steiner.
  const std::size_t new_vertices = tr_.vertex_count() - vertices_before;
  added_ += made.size();
  rep_.split_vertices += new_vertices;
  rep_.reroute_crossings += new_vertices - made.size();
  // Tag. Turning counterclockwise around a new vertex s from its edge toward q, the triangles are on
  // the left of p -> q until the edge toward p, then on the right. A split point off the edge's
  // line (a rounded one) also re-triangulates next to the old edge, away from s: those triangles
  // take the region of a neighbour across an unconstrained edge, from the tagged ones outward.
  for (const TriangleId u : log_) tag(u, pending);
  for (std::size_t i = 0; i < made.size(); ++i) {
    const VertexId s = made[i];
    const VertexId toward_q = i + 1 < made.size() ? made[i + 1] : q;
    const VertexId toward_p = i > 0 ? made[i - 1] : p;
    const CornerId c0 = tr_.find_edge(s, toward_q);  // triangle (s, toward_q, y) on the left
    if (c0 == no_index) continue;
    CornerId c = next_corner(c0);  // at s
    bool on_left = true;
    const CornerId start = c;
    do {
      if (tr_.vertex(next_corner(c)) == toward_p) on_left = false;
      tag(c / 3, on_left ? left : right);
      c = next_corner(tr_.opposite(next_corner(c)));
    } while (c != start);
  }
  flood_pending();
  grade_changed();
  for (const VertexId s : made) delete_near(s, l);
  return true;
}

// Deletes every free vertex closer to s than l that s sees: a search over unconstrained edges
// that stays within the distance.
void Refiner::delete_near(VertexId s, double l) {
  const Point2 ps = tr_.point(s);
  std::vector<VertexId> todo{s}, found;
  std::vector<VertexId> seen{s};
  while (!todo.empty()) {
    const VertexId u = todo.back();
    todo.pop_back();
    const CornerId start = tr_.corner_of(u);
    if (start == no_index) continue;
    CornerId c = start;
    do {
      const VertexId x = tr_.vertex(next_corner(c));
      if (x != infinite_vertex && !tr_.is_constrained(prev_corner(c)) &&
          std::find(seen.begin(), seen.end(), x) == seen.end()) {
        seen.push_back(x);
        if (distance(tr_.point(x), ps) < l) {
          todo.push_back(x);
          if (tr_.kind(x) == VertexKind::free) found.push_back(x);
        }
      }
      c = next_corner(tr_.opposite(next_corner(c)));
    } while (c != start);
  }
  for (const VertexId v : found) {
    if (!tr_.is_live(v) || tr_.kind(v) != VertexKind::free) continue;
    const std::uint32_t cls = cls_of(tr_.corner_of(v) / 3);
    try {
      tr_.remove(v);
    } catch (const Error&) {
      log_.clear();
      continue;
    }
    ++rep_.deleted;
    tag_changed(cls);
    grade_changed();
  }
}

// Whether every kept triangle the last operation made passes.
bool Refiner::changed_pass() const {
  for (const TriangleId u : log_) {
    if (cls_of(u) == no_index || !tr_.is_real(u)) continue;
    const auto v = vertices(u);
    const Point2 &a = tr_.point(v[0]), &b = tr_.point(v[1]), &c = tr_.point(v[2]);
    if ((fails_shape(a, b, c) && !exempt_corner(u)) || fails_size(u, a, b, c)) return false;
  }
  return true;
}

// One coarsening pass: each free vertex (of those there now) is removed, and put back unless every
// triangle the removal made passes. Returns the number removed.
std::size_t Refiner::coarsen() {
  std::size_t removed = 0;
  const auto n = static_cast<VertexId>(tr_.vertex_count());
  for (VertexId v = 0; v < n; ++v) {
    if (opt_.progress && v % 4096 == 4095 && !opt_.progress(1.0))
      throw Cancelled("refine: cancelled by the progress callback");
    if (!tr_.is_live(v) || tr_.kind(v) != VertexKind::free) continue;
    const std::uint32_t cls = cls_of(tr_.corner_of(v) / 3);
    const Point2 p = tr_.point(v);
    log_.clear();
    try {
      tr_.remove(v);
    } catch (const Error&) {
      log_.clear();
      continue;
    }
    tag_changed(cls);
    if (changed_pass()) {
      ++removed;
      log_.clear();
      continue;
    }
    // Put back: the same Delaunay triangulation again, up to the diagonals of cocircular points.
    // So the slots the removal wrote stay in the log with those the insertion writes, and all of
    // them are graded again (some of the removal's triangles may survive).
    TriangleId near = no_index;
    for (const TriangleId u : log_)
      if (tr_.is_real(u)) {
        near = u;
        break;
      }
    tr_.insert(p, near, VertexKind::free);
    ++rep_.restored;
    tag_changed(cls);
    grade_changed();
  }
  return removed;
}

// With area bounds the final size is known roughly (a refined triangle has about half its bound's
// area): room for it up front, so that the arrays grow without copies (capped at 2^24 triangles,
// and by the Steiner budget).
void Refiner::reserve_for_area_bounds() {
  double expected = 0;
  for (TriangleId t = 0; t < tr_.triangle_slots(); ++t) {
    const std::uint32_t c = cls_of(t);
    if (c == no_index) continue;
    double bound = opt_.max_area > 0 ? opt_.max_area : INFINITY;
    if (opt_.region_areas && classes_[c].max_area > 0) bound = std::min(bound, classes_[c].max_area);
    if (!std::isfinite(bound)) continue;
    const auto v = vertices(t);
    const Point2 &a = tr_.point(v[0]), &b = tr_.point(v[1]), &p = tr_.point(v[2]);
    expected += std::fabs((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x)) / bound;  // 2 area / bound
  }
  const double budget = opt_.max_steiner < (std::size_t{1} << 24) ? 2.0 * static_cast<double>(opt_.max_steiner) : INFINITY;
  const double more = std::min({expected * 1.125, budget, 16777216.0});
  if (!(more >= 1024)) return;
  const auto triangles = static_cast<std::size_t>(more);
  tr_.reserve(triangles / 2, triangles);
  cls_.reserve(tr_.triangle_slots() + triangles);
}

void Refiner::work_off_queue() {
  while (!queue_.empty() || !shape_queue_.empty()) {
    if (opt_.progress && ++steps_ % 1024 == 0) {
      // The fraction done is not known in advance: report the share of the queue worked off.
      const double f = static_cast<double>(added_) /
                       static_cast<double>(added_ + queue_.size() + shape_queue_.size() + 1);
      if (!opt_.progress(f)) throw Cancelled("refine: cancelled by the progress callback");
    }
    const Entry e = pop();
    if (!current(e)) continue;
    refine_triangle(e);
    log_.clear();
  }
}

// Works off the queue; then, while refinement has left crossing vertices (exact), rounds them
// (round_crossings()) and works off what the rounding spoiled, which may make crossings again.
void Refiner::settle() {
  work_off_queue();
  while (tr_.has_exact_vertices()) {
    round_crossings(rep_.roundings >= refined_roundings);
    ++rep_.roundings;
    work_off_queue();
  }
}

// Crossings made by rerouted segments are exact: to doubles, as everything written must be. The
// rounding moves some vertices off the nearest double that grading saw (a displaced vertex, a
// merge) and flips edges, so it can leave triangles failing: those are graded again and queued,
// or with `last` given up (Reason::crossing_rounding) unless they were given up before. When the
// rounding has to rebuild the mesh (slots and vertex ids change), each new triangle takes the
// region of the old triangle holding its centroid, and everything is graded again.
void Refiner::round_crossings(bool last) {
  std::vector<VertexId> exact;  // the vertices that may move
  for (VertexId v = 0; v < tr_.vertex_count(); ++v)
    if (tr_.is_live(v) && tr_.kind(v) == VertexKind::crossing && !tr_.exact_point(v).is_representable()) exact.push_back(v);
  const Triangulation before = tr_;
  const std::vector<std::uint32_t> old_cls = cls_;
  log_.clear();
  const RoundingReport rounding = tr_.round_to_doubles();
  tr_.record_changes(&log_);  // (a rebuild replaces the triangulation, and its recording with it)
  rep_.rounding.rounded += rounding.rounded;
  rep_.rounding.displaced += rounding.displaced;
  rep_.rounding.merged += rounding.merged;
  rep_.rounding.rebuilds += rounding.rebuilds;
  rep_.rounding.max_displacement = std::max(rep_.rounding.max_displacement, rounding.max_displacement);
  std::vector<TriangleId> changed;
  if (rounding.rebuilds > 0) {
    cls_.assign(tr_.triangle_slots(), no_index);
    for (TriangleId t = 0; t < tr_.triangle_slots(); ++t) {
      if (!tr_.is_real(t)) continue;
      const Point2 &a = tr_.point(tr_.vertex(3 * t)), &b = tr_.point(tr_.vertex(3 * t + 1)), &c = tr_.point(tr_.vertex(3 * t + 2));
      const TriangleId old = before.locate({(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3});
      cls_[t] = old != no_index && old < old_cls.size() ? old_cls[old] : no_index;
      changed.push_back(t);
    }
    renumber(before);
  } else {
    // What was written takes the region of a neighbour across an unconstrained edge; the
    // triangles around a moved vertex keep their slots (and regions) but not their shapes.
    for (const TriangleId u : log_) tag(u, pending);
    flood_pending();
    changed = log_;
    for (const VertexId v : exact) {
      if (!tr_.is_live(v)) continue;  // (merged)
      const CornerId start = tr_.corner_of(v);
      CornerId c = start;
      do {
        changed.push_back(c / 3);
        c = next_corner(tr_.opposite(next_corner(c)));
      } while (c != start);
    }
  }
  log_.clear();
  std::sort(changed.begin(), changed.end());
  changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
  for (const TriangleId t : changed) {
    if (cls_of(t) == no_index || !tr_.is_real(t)) continue;
    const auto v = vertices(t);
    if (last) {
      if (given_up(v)) continue;  // (its reason stands)
      const Point2 &a = tr_.point(v[0]), &b = tr_.point(v[1]), &c = tr_.point(v[2]);
      if ((fails_shape(a, b, c) && !exempt_corner(t)) || fails_size(t, a, b, c)) give_up(v, Reason::crossing_rounding);
    } else {
      // A reason found for the triangle before the rounding need not hold now: try it again.
      auto sorted = v;
      std::sort(sorted.begin(), sorted.end());
      given_up_.erase(sorted);
      grade(t);
    }
  }
}

// After a rebuild (new vertex ids, the same doubles): the per-vertex state follows the points.
void Refiner::renumber(const Triangulation& before) {
  std::map<std::pair<double, double>, VertexId> at;
  for (VertexId v = 0; v < tr_.vertex_count(); ++v)
    if (tr_.is_live(v)) at.emplace(std::make_pair(tr_.point(v).x, tr_.point(v).y), v);
  auto id = [&](VertexId old) {
    if (old == infinite_vertex || !before.is_live(old)) return no_index;
    const auto it = at.find({before.point(old).x, before.point(old).y});
    return it != at.end() ? it->second : no_index;
  };
  std::map<std::array<VertexId, 3>, Reason> given_up;
  for (const auto& [v, why] : given_up_) {
    std::array<VertexId, 3> w = {id(v[0]), id(v[1]), id(v[2])};
    if (w[0] == no_index || w[1] == no_index || w[2] == no_index) continue;
    std::sort(w.begin(), w.end());
    given_up.emplace(w, why);
  }
  given_up_ = std::move(given_up);
  apex_.assign(tr_.vertex_count(), 0);
  for (Corner& k : corners_) {
    k.apex = id(k.apex);
    if (k.apex != no_index) apex_[k.apex] = 1;
  }
  std::unordered_multimap<VertexId, std::pair<std::uint32_t, double>> parameter;
  for (const auto& [v, p] : parameter_)
    if (const VertexId w = id(v); w != no_index) parameter.emplace(w, p);
  parameter_ = std::move(parameter);
  for (VertexId& v : rep_.corners) v = id(v);
}

// The report: the kept triangles, the smallest angles, the exempt and unrefined triangles. Every
// unrefined one was given up, for its reason: a failing triangle that was not (none, as every loop
// grades the triangles it writes) is queued instead, and false returned for run() to go on.
bool Refiner::finish() {
  Domain& d = rep_.domain;
  const std::size_t n = tr_.triangle_slots();
  d.inside.assign(n, 0);
  d.kept = 0;
  rep_.exempt.clear();
  rep_.unrefined.clear();
  bool settled = true;
  const bool attributes = !domain_.attribute.empty(), areas = !domain_.max_area.empty();
  if (attributes) d.attribute.assign(n, 0.0);
  if (areas) d.max_area.assign(n, -1.0);
  rep_.smallest_angle = rep_.smallest_angle_all = 60.0;
  // The smallest angles in degrees cost an atan2 each: in doubles first, sin^2 of the smallest
  // angle (cross^2 over the two longer squared edges), and the angle only for a new smallest
  // (or where the doubles under- or overflow).
  double least_all = INFINITY, least = INFINITY;
  auto sin2_smallest = [](const Point2& a, const Point2& b, const Point2& c) {
    const double ab = (b.x - a.x) * (b.x - a.x) + (b.y - a.y) * (b.y - a.y);
    const double bc = (c.x - b.x) * (c.x - b.x) + (c.y - b.y) * (c.y - b.y);
    const double ca = (a.x - c.x) * (a.x - c.x) + (a.y - c.y) * (a.y - c.y);
    const double cross = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
    const double product = ab * bc * ca / std::min({ab, bc, ca});
    const double s2 = cross * cross / product;
    return product > 0x1p-900 && product < 0x1p900 && std::isfinite(s2) ? s2 : -1.0;
  };
  for (TriangleId t = 0; t < n; ++t) {
    const std::uint32_t c = cls_of(t);
    if (c == no_index || !tr_.is_real(t)) continue;
    d.inside[t] = 1;
    ++d.kept;
    if (attributes) d.attribute[t] = classes_[c].attribute;
    if (areas) d.max_area[t] = classes_[c].max_area;
    const auto v = vertices(t);
    const Point2 &a = tr_.point(v[0]), &b = tr_.point(v[1]), &cc = tr_.point(v[2]);
    const double s2 = sin2_smallest(a, b, cc);
    const bool shape = fails_shape(a, b, cc);
    const std::optional<std::size_t> corner = shape ? exempt_corner(t) : std::nullopt;
    const bool failing = !corner && (shape || fails_size(t, a, b, cc));
    const bool new_least = s2 < 0 || s2 <= least_all || (!corner && s2 <= least);
    const double angle = corner || failing || new_least ? smallest_angle_degrees(Triangle2{a, b, cc}) : 60.0;
    if (new_least) {
      if (s2 >= 0) least_all = std::min(least_all, s2);
      rep_.smallest_angle_all = std::min(rep_.smallest_angle_all, angle);
    }
    if (corner) {
      const Corner& k = corners_[*corner];
      rep_.smallest_angle_all = std::min(rep_.smallest_angle_all, angle);
      rep_.exempt.push_back({t, k.apex, k.degrees, angle});
      continue;
    }
    if (new_least || failing) {
      if (s2 >= 0) least = std::min(least, s2);
      rep_.smallest_angle = std::min(rep_.smallest_angle, angle);
    }
    if (failing) {
      if (const std::optional<Reason> why = given_up(v)) {
        rep_.unrefined.push_back({t, *why, angle});
      } else {
        grade(t);
        settled = false;
      }
    }
  }
  return settled;
}

void Refiner::run() {
  if (!(opt_.min_angle == 0 || (opt_.min_angle >= 1 && opt_.min_angle <= 34)))
    throw Error("refine: the angle bound must be 0 or from 1 to 34 degrees, not " + std::to_string(opt_.min_angle));
  if (!(opt_.max_area >= 0) || !(opt_.min_edge >= 0)) throw Error("refine: max_area and min_edge must be >= 0");
  // Above 30 degrees the first phase refines to 30 (see QualityOptions::min_angle).
  if (opt_.min_angle > 0) bound_.emplace(std::min(opt_.min_angle, 30.0));
  worst_first_ = opt_.order == RefineOrder::worst_shape || (opt_.order == RefineOrder::automatic && opt_.off_centers);
  classify();
  struct Recording {
    Tr& tr;
    ~Recording() { tr.record_changes(nullptr); }
  } recording{tr_};
  tr_.record_changes(&log_);
  constrain_boundary();
  log_.clear();
  find_corners();
  compute_h();
  for (const CurvedSegment& c : opt_.curved_segments) {
    if (c.curve >= opt_.curves.size() || !opt_.curves[c.curve].point)
      throw Error("refine: curved segment " + std::to_string(c.segment) + " names curve " + std::to_string(c.curve) +
                  ", which is not given");
    const std::vector<VertexId> chain = tr_.segment_chain(c.segment);
    if (chain.size() < 2) continue;  // dropped (zero length) or not inserted
    if (segment_curve_.size() <= c.segment) {
      segment_curve_.resize(c.segment + 1, no_index);
      segment_range_.resize(c.segment + 1);
    }
    segment_curve_[c.segment] = static_cast<std::uint32_t>(c.curve);
    segment_range_[c.segment] = {c.t_begin, c.t_end};
    const auto curve = static_cast<std::uint32_t>(c.curve);
    parameter_.emplace(chain.front(), std::make_pair(curve, c.t_begin));
    parameter_.emplace(chain.back(), std::make_pair(curve, c.t_end));
  }
  // The default floor: h / 4096, but not below 2^-40 of the mesh's extent (its size, or its
  // distance from the origin where that is larger): finer edges than that cannot be placed in
  // doubles with any accuracy (a vertex a few ulps from a segment makes h tiny).
  double extent = 0.0;
  {
    double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
    for (VertexId v = 0; v < tr_.vertex_count(); ++v) {
      if (!tr_.is_live(v)) continue;
      const Point2& p = tr_.point(v);
      lo_x = std::min(lo_x, p.x);
      lo_y = std::min(lo_y, p.y);
      hi_x = std::max(hi_x, p.x);
      hi_y = std::max(hi_y, p.y);
    }
    if (lo_x <= hi_x) {
      extent = std::max({hi_x - lo_x, hi_y - lo_y, std::fabs(lo_x), std::fabs(hi_x), std::fabs(lo_y), std::fabs(hi_y)});
      box_x_ = lo_x;
      box_y_ = lo_y;
      const double side = std::max(hi_x / 2 - lo_x / 2, hi_y / 2 - lo_y / 2);  // (half: no overflow)
      box_scale_ = side > 0 ? 32767.5 / side : 0.0;
      if (!std::isfinite(box_scale_)) box_scale_ = 0.0;  // (a box of subnormal size: one cell)
    }
  }
  floor_ = opt_.min_edge > 0 ? opt_.min_edge : std::max(rep_.h / 4096, std::ldexp(extent, -40));
  rep_.min_edge = floor_;
  set_off_bound();
  reserve_for_area_bounds();
  for (TriangleId t = 0; t < tr_.triangle_slots(); ++t) grade(t);
  work_off_queue();
  if (bound_ && opt_.min_angle > bound_->degrees()) {
    // The second phase: each vertex's scale is the shortest edge at it now.
    scale_.assign(tr_.vertex_count(), INFINITY);
    for (TriangleId t = 0; t < tr_.triangle_slots(); ++t) {
      if (!tr_.is_real(t)) continue;
      const auto v = vertices(t);
      for (std::uint32_t i = 0; i < 3; ++i) {
        const double l = distance(tr_.point(v[i]), tr_.point(v[(i + 1) % 3]));
        scale_[v[i]] = std::min(scale_[v[i]], l);
        scale_[v[(i + 1) % 3]] = std::min(scale_[v[(i + 1) % 3]], l);
      }
    }
    phase_one_.emplace(tr_);
    phase_two_ = true;
    bound_.emplace(opt_.min_angle);
    set_off_bound();
    for (TriangleId t = 0; t < tr_.triangle_slots(); ++t) grade(t);
    work_off_queue();
  }
  if (opt_.coarsen) {
    for (int pass = 0; pass < 4; ++pass) {
      const std::size_t k = coarsen();
      rep_.coarsened += k;
      work_off_queue();
      if (k == 0) break;
    }
  }
  // The report queues a failing triangle that was never given up (none is left so, as the loops
  // grade all they write) and asks for another round.
  settle();
  while (!finish()) settle();
}

}  // namespace

Curve circular_arc(const Point2& center, double radius) {
  return {[center, radius](double t) { return Point2{center.x + radius * std::cos(t), center.y + radius * std::sin(t)}; }};
}

void add_curve(std::vector<Point2>& points, std::vector<std::array<std::uint32_t, 2>>& segments,
               std::vector<CurvedSegment>& curved, std::size_t curve_index, const Curve& curve, double t0, double t1,
               std::size_t n, bool closed) {
  if (n < (closed ? 3u : 1u)) throw Error("add_curve: too few pieces");
  const auto first = static_cast<std::uint32_t>(points.size());
  const std::size_t count = closed ? n : n + 1;
  for (std::size_t i = 0; i < count; ++i)
    points.push_back(curve.point(t0 + (t1 - t0) * static_cast<double>(i) / static_cast<double>(n)));
  for (std::size_t i = 0; i < n; ++i) {
    const auto a = static_cast<std::uint32_t>(first + i);
    const auto b = static_cast<std::uint32_t>(closed && i + 1 == n ? first : first + i + 1);
    curved.push_back({static_cast<SegmentId>(segments.size()), curve_index,
                      t0 + (t1 - t0) * static_cast<double>(i) / static_cast<double>(n),
                      t0 + (t1 - t0) * static_cast<double>(i + 1) / static_cast<double>(n)});
    segments.push_back({a, b});
  }
}

RefineReport refine(Triangulation& tr, const Domain& domain, const QualityOptions& options) {
  RefineReport report;
  Refiner(tr, domain, options, report).run();
  return report;
}

}  // namespace gq
