// libFuzzer target: guaranteed-quality refinement (gq::refine, Chew's Algorithm A). The input decodes
// into a planar straight-line graph (mode byte below) and the options; the graph is built, rounded to
// doubles, classified (convex hull or not, a hole, a region with an area bound) and refined with a
// small Steiner budget (at most 2000 vertices, so that one execution stays fast). Then, aborting with
// the input on any violation:
//   1. validate() passes (exact);
//   2. every input vertex is still there, at its input point; the vertex counts add up
//      (vertices added = inserted + split_vertices, live ones less the deleted and those the final
//      rounding merged), so that the budget
//      below bounds the vertices really added;
//   3. every kept triangle that is neither exempt nor unrefined has its smallest angle at least the
//      bound: for 30 degrees exactly in GMP rationals (4 s2 cross^2 >= a2 b2 c2, s2 the smallest
//      squared edge length, cross twice the signed area), for the others in long double to 1e-9 degrees;
//   4. every exempt triangle is kept, its corner is a protected corner (report.corners) under 60
//      degrees, and it has a vertex on two different segments through that corner;
//   5. unrefined triangles only where the budget ran out (within 2: a split in thirds adds two) or for
//      edge_floor / not_representable / no_segment_split (the last only with split_segments = false),
//      or angle_unreachable above 30 degrees for a triangle whose smallest angle is at least 30 (exact),
//      or crossing_rounding only when crossing vertices were rounded more than four times
//      (report.roundings > 4: refine() refines what the first four roundings spoil);
//   6. inserted + split_vertices - reroute_crossings <= max_steiner.
// Any exception from build() other than gq::InputError, and any exception at all from rounding,
// classification or refine(), is a finding.
//
// Header (13 bytes, fixed, so that mutating the shape keeps the options):
//   0 mode   1 count   2 segments / variant   3 scale exponent (2^(s8 % 24))   4 offset (bit 7: 2^(k % 53))
//   5 domain: bit 0 convex hull off (set: Triangle's default, the segments enclose the domain),
//             bits 1-2 hole (0 none, 1 a seed between two points, 2 an inner square with a seed,
//             3 none), bit 3 a frame (box around everything), bit 4 a region seed with an area bound
//   6 quality: bits 0-2 angle from {30, 20, 25, 33, 34, 0}, bit 3 off-centers, bit 4 no segment
//             splits, bit 5 a global max_area, bit 6 coarsening, bit 7 the worst-shape order
//   7 area exponents (low nibble global, high nibble region)   8-9 budget: 2000 - (u16 % 2001)
//   10, 11 the points the hole / region seeds are placed between   12 inner square size, frame margin
// Mode (byte 0, modulo 10):
//   0 grid       small integers scaled by 2^e and offset: exact collinearities, vertices on segments
//   1 collinear  points on a few lines computed in double, nudged by a few ulps
//   2 crossings  points anywhere, long segments: crossings everywhere
//   3 duplicate  grid points with many exact duplicates (duplicate / zero-length segments)
//   4 extreme    one scale 2^e per input, e in [-1070, 1000], coordinates with few significant bits
//   5 fan        rays from one apex at tiny angles (2^-31 rad and up), some closed into thin wedges
//   6 star       a star polygon with thin spikes (inner radii down to 2^-23 of the outer)
//   7 comb       a comb of thin (possibly tilted) teeth with narrow gaps, widths down to 2^-23
//   8 touching   vertices a few ulps from segments, parallel segments a few ulps apart, near-duplicates
//   9 polygon    a star-shaped polygon with random radii and a few chords
// Modes 5 and 8 always get the frame (their features enclose nothing).
//
// GQ_FUZZ_REFINE_PRINT=1 in the environment prints the decoded case and what refine() did.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <numbers>
#include <set>
#include <string>
#include <vector>

#include <gmpxx.h>

#include <gq/kernel/error.hpp>
#include <gq/mesher/domain.hpp>
#include <gq/mesher/refine.hpp>
#include <gq/mesher/triangulation.hpp>
#include <gq/mesher/validate.hpp>

#include <kernel_oracle.hpp>

#include "decode.hpp"
#include "plane_points.hpp"

namespace {

using gq::Point2;
using Segments = std::vector<std::array<std::uint32_t, 2>>;

constexpr std::size_t max_budget = 2000;
constexpr double angles[] = {30.0, 20.0, 25.0, 33.0, 34.0, 0.0};

const char* reason_name(gq::UnrefinedTriangle::Reason r) {
  switch (r) {
    case gq::UnrefinedTriangle::Reason::steiner_budget: return "steiner_budget";
    case gq::UnrefinedTriangle::Reason::edge_floor: return "edge_floor";
    case gq::UnrefinedTriangle::Reason::no_segment_split: return "no_segment_split";
    case gq::UnrefinedTriangle::Reason::not_representable: return "not_representable";
    case gq::UnrefinedTriangle::Reason::angle_unreachable: return "angle_unreachable";
    case gq::UnrefinedTriangle::Reason::crossing_rounding: return "crossing_rounding";
  }
  return "?";
}

// Everything a failure report prints.
struct Case {
  int mode = 0;
  std::vector<Point2> pts;
  Segments segs;
  gq::DomainOptions domain;
  gq::QualityOptions quality;
};

void print_case(const Case& k) {
  std::fprintf(stderr, "mode %d\npoints (%zu):\n", k.mode, k.pts.size());
  for (const Point2& p : k.pts) std::fprintf(stderr, "  {%a, %a},\n", p.x, p.y);
  std::fprintf(stderr, "segments (%zu):\n", k.segs.size());
  for (const auto& s : k.segs) std::fprintf(stderr, "  {%u, %u},\n", s[0], s[1]);
  std::fprintf(stderr, "domain: convex_hull %d, holes %zu, regions %zu\n", k.domain.convex_hull ? 1 : 0,
               k.domain.holes.size(), k.domain.regions.size());
  for (const Point2& h : k.domain.holes) std::fprintf(stderr, "  hole {%a, %a}\n", h.x, h.y);
  for (const gq::RegionSeed& r : k.domain.regions)
    std::fprintf(stderr, "  region {%a, %a} attribute %g max_area %a\n", r.point.x, r.point.y, r.attribute, r.max_area);
  std::fprintf(stderr,
               "quality: min_angle %g, max_area %a, off_centers %d, split_segments %d, max_steiner %zu, coarsen %d, "
               "order %d\n",
               k.quality.min_angle, k.quality.max_area, k.quality.off_centers ? 1 : 0, k.quality.split_segments ? 1 : 0,
               k.quality.max_steiner, k.quality.coarsen ? 1 : 0, static_cast<int>(k.quality.order));
}

[[noreturn]] void fail(const Case& k, const char* what, const std::string& detail) {
  std::fprintf(stderr, "fuzz_refine: %s\n%s\n", what, detail.c_str());
  print_case(k);
  std::fflush(stderr);
  std::abort();
}

using gq::fuzz::grid_value;
using gq::fuzz::detail::nudge_ulps;

std::uint32_t index_of(std::size_t i) { return static_cast<std::uint32_t>(i); }

// Appends a closed polygon through the given points.
void add_polygon(Case& k, const std::vector<Point2>& poly) {
  const std::size_t base = k.pts.size();
  k.pts.insert(k.pts.end(), poly.begin(), poly.end());
  for (std::size_t i = 0; i < poly.size(); ++i) k.segs.push_back({index_of(base + i), index_of(base + (i + 1) % poly.size())});
}

struct Box {
  double lo_x = INFINITY, lo_y = INFINITY, hi_x = -INFINITY, hi_y = -INFINITY;
  double size() const { return std::max(hi_x - lo_x, hi_y - lo_y); }
  double area() const { return (hi_x - lo_x) * (hi_y - lo_y); }
};

Box box_of(const std::vector<Point2>& pts) {
  Box b;
  for (const Point2& p : pts) {
    b.lo_x = std::min(b.lo_x, p.x);
    b.lo_y = std::min(b.lo_y, p.y);
    b.hi_x = std::max(b.hi_x, p.x);
    b.hi_y = std::max(b.hi_y, p.y);
  }
  return b;
}

Point2 midpoint(const Point2& a, const Point2& b) { return {a.x / 2 + b.x / 2, a.y / 2 + b.y / 2}; }

// The generators of fuzz_cdt (modes 0-4): n points, m random segments.
void decode_random(gq::fuzz::ByteReader& in, Case& k, int mode, std::size_t n, std::size_t m, double scale, double offset) {
  k.pts.resize(n);
  gq::fuzz::plane_points(in, k.pts, mode, scale, offset, offset);
  for (std::size_t i = 0; i < m; ++i) k.segs.push_back({index_of(in.u8() % n), index_of(in.u8() % n)});
}

// Rays from one apex at tiny angles; some consecutive endpoints joined (thin closed wedges).
void decode_fan(gq::fuzz::ByteReader& in, Case& k, std::size_t count, double scale, double offset) {
  const std::size_t rays = 2 + count % 5;
  const Point2 apex{grid_value(in, scale, offset), grid_value(in, scale, offset)};
  double theta = static_cast<double>(in.u16()) / 65536.0 * 2 * std::numbers::pi;
  const std::uint8_t close = in.u8();
  k.pts.push_back(apex);
  for (std::size_t i = 0; i < rays; ++i) {
    if (i > 0) {
      const double mantissa = 1.0 + static_cast<double>(in.u8()) / 256.0;
      theta += std::ldexp(mantissa, -static_cast<int>(in.u8() % 32));
    }
    const double len = scale * (1.0 + static_cast<double>(in.u8()) / 32.0);
    k.pts.push_back({apex.x + len * std::cos(theta), apex.y + len * std::sin(theta)});
    k.segs.push_back({0, index_of(k.pts.size() - 1)});
    if (i > 0 && (close & (1u << (i - 1))) != 0) k.segs.push_back({index_of(k.pts.size() - 2), index_of(k.pts.size() - 1)});
  }
}

// A star polygon: outer tips at radius ~scale, inner notches at 2^-(0..23) of that (thin spikes).
void decode_star(gq::fuzz::ByteReader& in, Case& k, std::size_t count, double scale, double offset) {
  const std::size_t spikes = 3 + count % 8;
  const Point2 c{grid_value(in, scale, offset), grid_value(in, scale, offset)};
  const double theta0 = static_cast<double>(in.u16()) / 65536.0 * 2 * std::numbers::pi;
  std::vector<Point2> poly;
  for (std::size_t i = 0; i < spikes; ++i) {
    const double outer = scale * (1.0 + static_cast<double>(in.u8()) / 64.0);
    const double mantissa = 1.0 + static_cast<double>(in.u8() % 16) / 16.0;
    const double inner = outer * std::ldexp(mantissa, -static_cast<int>(in.u8() % 24));
    const double a = theta0 + 2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(spikes);
    const double b = theta0 + 2 * std::numbers::pi * (static_cast<double>(i) + 0.5) / static_cast<double>(spikes);
    poly.push_back({c.x + outer * std::cos(a), c.y + outer * std::sin(a)});
    poly.push_back({c.x + inner * std::cos(b), c.y + inner * std::sin(b)});
  }
  add_polygon(k, poly);
}

// A comb: a backbone and `teeth` teeth of width w and gap g (down to 2^-23 of the scale), each of
// its own height and with its top shifted sideways (tilted teeth: small angles, near-touching tops).
void decode_comb(gq::fuzz::ByteReader& in, Case& k, std::size_t count, double scale, double offset) {
  const std::size_t teeth = 1 + count % 10;
  const double w = scale * std::ldexp(1.0, -static_cast<int>(in.u8() % 24));
  const double g = scale * std::ldexp(1.0, -static_cast<int>(in.u8() % 24));
  const double base = scale * std::ldexp(1.0, -static_cast<int>(in.u8() % 8));
  const double pitch = w + g;
  const double right = static_cast<double>(teeth) * pitch;
  std::vector<Point2> poly = {{offset, offset}, {offset + right, offset}};
  for (std::size_t i = 0; i < teeth; ++i) {
    const double x0 = right - static_cast<double>(i) * pitch;
    const double top = base + scale * (0.25 + static_cast<double>(in.u8()) / 64.0);
    const double tilt = static_cast<double>(in.s8()) / 64.0 * pitch;
    poly.push_back({offset + x0 + tilt, offset + top});
    poly.push_back({offset + x0 - w + tilt, offset + top});
    poly.push_back({offset + x0 - w, offset + base});
    if (i + 1 < teeth) poly.push_back({offset + x0 - pitch, offset + base});
  }
  poly.push_back({offset, offset + base});
  add_polygon(k, poly);
}

// Near-touching features on grid points: a vertex a few ulps from a segment (alone or starting a
// segment), a parallel segment a few ulps away, a vertex a few ulps from a vertex.
void decode_touching(gq::fuzz::ByteReader& in, Case& k, std::size_t count, double scale, double offset) {
  const std::size_t features = 1 + count % 4;
  for (std::size_t f = 0; f < features; ++f) {
    const std::uint8_t kind = in.u8();
    const Point2 p{grid_value(in, scale, offset), grid_value(in, scale, offset)};
    const Point2 q{grid_value(in, scale, offset), grid_value(in, scale, offset)};
    const auto ip = index_of(k.pts.size());
    k.pts.push_back(p);
    k.pts.push_back(q);
    k.segs.push_back({ip, ip + 1});
    switch (kind % 3) {
      case 0: {  // a vertex on (the double nearest to) a point of the segment, nudged
        const double t = static_cast<double>(in.u8()) / 256.0;
        const Point2 v{nudge_ulps(p.x + t * (q.x - p.x), in.s8() % 5), nudge_ulps(p.y + t * (q.y - p.y), in.s8() % 5)};
        k.pts.push_back(v);
        if ((kind & 0x10) != 0) {
          k.pts.push_back({grid_value(in, scale, offset), grid_value(in, scale, offset)});
          k.segs.push_back({ip + 2, ip + 3});
        }
        break;
      }
      case 1: {  // a parallel segment a few ulps away
        const Point2 p2{nudge_ulps(p.x, in.s8() % 5), nudge_ulps(p.y, in.s8() % 5)};
        const Point2 q2{nudge_ulps(q.x, in.s8() % 5), nudge_ulps(q.y, in.s8() % 5)};
        k.pts.push_back(p2);
        k.pts.push_back(q2);
        k.segs.push_back({ip + 2, ip + 3});
        break;
      }
      default: {  // a segment from a vertex a few ulps from p
        k.pts.push_back({nudge_ulps(p.x, in.s8() % 5), nudge_ulps(p.y, in.s8() % 5)});
        k.pts.push_back({grid_value(in, scale, offset), grid_value(in, scale, offset)});
        k.segs.push_back({ip + 2, ip + 3});
        break;
      }
    }
  }
}

// A star-shaped polygon (angles increasing, random radii) and a few chords between its vertices.
void decode_polygon(gq::fuzz::ByteReader& in, Case& k, std::size_t count, std::size_t chords, double scale, double offset) {
  const std::size_t n = 3 + count % 29;
  std::vector<double> steps(n);
  double total = 0;
  for (double& s : steps) total += (s = 1.0 + static_cast<double>(in.u8()));
  std::vector<Point2> poly;
  double theta = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double r = scale * (1.0 + static_cast<double>(in.u8())) / 64.0;
    poly.push_back({offset + r * std::cos(theta), offset + r * std::sin(theta)});
    theta += steps[i] / total * 2 * std::numbers::pi;
  }
  const std::size_t base = k.pts.size();
  add_polygon(k, poly);
  for (std::size_t i = 0; i < chords % 8; ++i)
    k.segs.push_back({index_of(base + in.u8() % n), index_of(base + in.u8() % n)});
}

// The oracles of tests/support: 30 degrees exactly in rationals (the shortest edge at least the
// circumradius), other bounds in long double.
bool at_least_30_exact(const Point2& a, const Point2& b, const Point2& c) {
  using namespace gq::testing;
  return !oracle_below_30(qpoint(a.data()), qpoint(b.data()), qpoint(c.data()));
}
long double smallest_angle(const Point2& a, const Point2& b, const Point2& c) {
  return gq::testing::smallest_angle_long(a.data(), b.data(), c.data());
}

std::string describe_triangle(const gq::Triangulation& tr, gq::TriangleId t) {
  char buf[256];
  const Point2 a = tr.point(tr.vertex(3 * t)), b = tr.point(tr.vertex(3 * t + 1)), c = tr.point(tr.vertex(3 * t + 2));
  std::snprintf(buf, sizeof buf, "triangle %u: {%a, %a} {%a, %a} {%a, %a}, smallest angle %.17Lg degrees", t, a.x, a.y, b.x,
                b.y, c.x, c.y, smallest_angle(a, b, c));
  return buf;
}

void check_refined(const Case& k, const gq::Triangulation& tr, const gq::RefineReport& rep, std::size_t vertices_before,
                   std::size_t live_before) {
  const gq::QualityOptions& q = k.quality;
  // 1. A valid CDT.
  {
    const gq::ValidationReport v = gq::validate(tr);
    if (!v.ok()) fail(k, "invalid after refine", v.summary());
  }
  // 6. The budget, and the vertex counts.
  const std::size_t added = rep.inserted + rep.split_vertices;
  if (rep.reroute_crossings > rep.split_vertices || added - rep.reroute_crossings > q.max_steiner)
    fail(k, "refine exceeded max_steiner", std::to_string(rep.inserted) + " inserted + " + std::to_string(rep.split_vertices) +
                                               " split, " + std::to_string(rep.reroute_crossings) + " of them crossings");
  if (tr.vertex_count() != vertices_before + added + rep.restored ||
      tr.live_vertex_count() + rep.deleted + rep.coarsened + rep.rounding.merged != live_before + added ||
      (!q.coarsen && rep.coarsened + rep.restored != 0)) {
    std::size_t by_kind[5] = {};  // input, crossing, split, free, removed: of the vertices added
    for (gq::VertexId u = static_cast<gq::VertexId>(vertices_before); u < tr.vertex_count(); ++u)
      ++by_kind[static_cast<int>(tr.kind(u))];
    fail(k, "vertex counts do not add up",
         "vertices " + std::to_string(vertices_before) + " -> " + std::to_string(tr.vertex_count()) + ", live " +
             std::to_string(live_before) + " -> " + std::to_string(tr.live_vertex_count()) + "; report: inserted " +
             std::to_string(rep.inserted) + ", split " + std::to_string(rep.split_vertices) + ", deleted " +
             std::to_string(rep.deleted) + ", coarsened " + std::to_string(rep.coarsened) + ", restored " +
             std::to_string(rep.restored) + ", merged by rounding " + std::to_string(rep.rounding.merged) + "; the new vertices: " + std::to_string(by_kind[0]) + " input, " +
             std::to_string(by_kind[1]) + " crossing, " + std::to_string(by_kind[2]) + " split, " +
             std::to_string(by_kind[3]) + " free, " + std::to_string(by_kind[4]) + " removed");
  }
  // 2. Every input vertex, at its point.
  for (std::size_t i = 0; i < k.pts.size(); ++i) {
    const gq::VertexId u = tr.input_vertex(i);
    if (!tr.is_live(u) || !(tr.point(u) == k.pts[i]))
      fail(k, "an input vertex moved or vanished in refinement", "input " + std::to_string(i));
  }
  // The report's domain: kept triangles are real, and it classifies every slot.
  const gq::Domain& d = rep.domain;
  if (d.inside.size() != tr.triangle_slots()) fail(k, "report.domain does not cover the slots", "");
  std::size_t kept = 0;
  for (gq::TriangleId t = 0; t < tr.triangle_slots(); ++t) {
    if (!d.is_inside(t)) continue;
    ++kept;
    if (!tr.is_real(t)) fail(k, "report.domain keeps a slot that is not a real triangle", std::to_string(t));
  }
  if (kept != d.kept) fail(k, "report.domain.kept is wrong", std::to_string(kept) + " vs " + std::to_string(d.kept));

  // 4. Exempt triangles: kept, at a protected corner under 60 degrees, with vertices on two segments through it.
  const std::set<gq::VertexId> corners(rep.corners.begin(), rep.corners.end());
  std::set<gq::TriangleId> exempt, unrefined;
  std::vector<std::vector<gq::VertexId>> chains;
  if (!rep.exempt.empty())
    for (const gq::SegmentId s : tr.segment_ids()) chains.push_back(tr.segment_chain(s));
  for (const gq::ExemptTriangle& e : rep.exempt) {
    if (!d.is_inside(e.triangle)) fail(k, "an exempt triangle is not kept", std::to_string(e.triangle));
    exempt.insert(e.triangle);
    if (corners.count(e.corner) == 0)
      fail(k, "an exempt triangle's corner is not a protected corner", describe_triangle(tr, e.triangle));
    if (!(e.corner_degrees < 60.0))
      fail(k, "an exempt triangle's corner is not under 60 degrees",
           describe_triangle(tr, e.triangle) + ", corner " + std::to_string(e.corner_degrees));
    const std::array<gq::VertexId, 3> v = {tr.vertex(3 * e.triangle), tr.vertex(3 * e.triangle + 1), tr.vertex(3 * e.triangle + 2)};
    std::vector<std::array<int, 3>> on;  // per chain through the corner: which triangle vertices lie on it
    for (const auto& chain : chains) {
      if (std::find(chain.begin(), chain.end(), e.corner) == chain.end()) continue;
      std::array<int, 3> o{};
      for (std::size_t j = 0; j < 3; ++j)
        o[j] = v[j] != e.corner && std::find(chain.begin(), chain.end(), v[j]) != chain.end() ? 1 : 0;
      on.push_back(o);
    }
    bool found = false;
    for (std::size_t i = 0; i < on.size() && !found; ++i)
      for (std::size_t j = 0; j < on.size() && !found; ++j)
        if (i != j)
          for (std::size_t x = 0; x < 3 && !found; ++x)
            for (std::size_t y = 0; y < 3 && !found; ++y) found = x != y && on[i][x] != 0 && on[j][y] != 0;
    if (!found) {
      const gq::TriangleId t = e.triangle;
      std::string where = describe_triangle(tr, t) + "\nthe segments (by chain) through";
      const std::vector<gq::SegmentId> ids = tr.segment_ids();
      for (const gq::VertexId x : {e.corner, v[0], v[1], v[2]}) {
        char line[96];
        std::snprintf(line, sizeof line, "\n  vertex %u%s (kind %d):", x, x == e.corner ? " (the corner)" : "",
                      static_cast<int>(tr.kind(x)));
        where.append(line);
        for (std::size_t i = 0; i < ids.size(); ++i)
          if (std::find(chains[i].begin(), chains[i].end(), x) != chains[i].end()) {
            std::snprintf(line, sizeof line, " %u", ids[i]);
            where.append(line);
          }
      }
      fail(k, "an exempt triangle has no vertices on two segments through its corner", where);
    }
  }

  // 5. Why triangles were left unrefined.
  const bool budget_hit = added - rep.reroute_crossings + 2 >= q.max_steiner;
  for (const gq::UnrefinedTriangle& u : rep.unrefined) {
    if (!d.is_inside(u.triangle)) fail(k, "an unrefined triangle is not kept", std::to_string(u.triangle));
    unrefined.insert(u.triangle);
    using Reason = gq::UnrefinedTriangle::Reason;
    const bool ok = u.reason == Reason::edge_floor || u.reason == Reason::not_representable ||
                    (u.reason == Reason::no_segment_split && !q.split_segments) ||
                    (u.reason == Reason::steiner_budget && budget_hit) ||
                    (u.reason == Reason::crossing_rounding && rep.roundings > 4) ||
                    (u.reason == Reason::angle_unreachable && q.min_angle > 30.0 &&
                     at_least_30_exact(tr.point(tr.vertex(3 * u.triangle)), tr.point(tr.vertex(3 * u.triangle + 1)),
                                       tr.point(tr.vertex(3 * u.triangle + 2))));
    if (!ok)
      fail(k, "a triangle left unrefined for no good reason",
           describe_triangle(tr, u.triangle) + ", reason " + reason_name(u.reason) + ", added " + std::to_string(added) +
               " of " + std::to_string(q.max_steiner) + ", roundings of crossings " + std::to_string(rep.roundings));
  }

  // 3. The angle bound on the rest.
  if (q.min_angle <= 0) return;
  for (gq::TriangleId t = 0; t < tr.triangle_slots(); ++t) {
    if (!d.is_inside(t) || exempt.count(t) != 0 || unrefined.count(t) != 0) continue;
    const Point2 a = tr.point(tr.vertex(3 * t)), b = tr.point(tr.vertex(3 * t + 1)), c = tr.point(tr.vertex(3 * t + 2));
    const bool ok = q.min_angle == 30.0 ? at_least_30_exact(a, b, c)
                                        : smallest_angle(a, b, c) >= static_cast<long double>(q.min_angle) - 1e-9L;
    if (!ok)
      fail(k, "a kept triangle is below the angle bound and neither exempt nor unrefined",
           describe_triangle(tr, t) + ", bound " + std::to_string(q.min_angle));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gq::fuzz::ByteReader in(data, size);
  Case k;
  k.mode = in.u8() % 10;
  const std::uint8_t count = in.u8(), second = in.u8();
  const double scale = std::ldexp(1.0, in.s8() % 24);
  const std::uint8_t offset_byte = in.u8();
  const double offset = (offset_byte & 0x80) != 0 ? std::ldexp(1.0, (offset_byte & 0x7f) % 53) : 0.0;
  const std::uint8_t domain_byte = in.u8(), quality_byte = in.u8(), area_byte = in.u8();
  const std::uint16_t budget = in.u16();
  const std::uint8_t seed_a = in.u8(), seed_b = in.u8(), size_byte = in.u8();

  switch (k.mode) {
    case 5: decode_fan(in, k, count, scale, offset); break;
    case 6: decode_star(in, k, count, scale, offset); break;
    case 7: decode_comb(in, k, count, scale, offset); break;
    case 8: decode_touching(in, k, count, scale, offset); break;
    case 9: decode_polygon(in, k, count, second, scale, offset); break;
    default: decode_random(in, k, k.mode, 3 + count % 32, second % 24, scale, offset); break;
  }

  // The frame, the hole and the region.
  Box box = box_of(k.pts);
  if (k.mode == 5 || k.mode == 8 || (domain_byte & 0x08) != 0) {
    double margin = std::ldexp(box.size(), -static_cast<int>(size_byte % 4));
    if (!(margin > 0)) margin = scale;
    add_polygon(k, {{box.lo_x - margin, box.lo_y - margin},
                    {box.hi_x + margin, box.lo_y - margin},
                    {box.hi_x + margin, box.hi_y + margin},
                    {box.lo_x - margin, box.hi_y + margin}});
    box = box_of(k.pts);
  }
  k.domain.convex_hull = (domain_byte & 0x01) == 0;
  const Point2 seed = midpoint(k.pts[seed_a % k.pts.size()], k.pts[seed_b % k.pts.size()]);
  switch ((domain_byte >> 1) & 3) {
    case 1: k.domain.holes.push_back(seed); break;
    case 2: {
      const double h = std::ldexp(box.size(), -2 - static_cast<int>((size_byte >> 2) % 8));
      add_polygon(k, {{seed.x - h, seed.y - h}, {seed.x + h, seed.y - h}, {seed.x + h, seed.y + h}, {seed.x - h, seed.y + h}});
      k.domain.holes.push_back(seed);
      break;
    }
    default: break;
  }
  if ((domain_byte & 0x10) != 0) {
    const Point2 r = midpoint(k.pts[(seed_a + 1u) % k.pts.size()], k.pts[(seed_b + 2u) % k.pts.size()]);
    k.domain.regions.push_back({r, 1.0, std::ldexp(box.area(), -3 - (area_byte >> 4))});
  }

  gq::QualityOptions& q = k.quality;
  q.min_angle = angles[(quality_byte & 7) % 6];
  q.off_centers = (quality_byte & 0x08) != 0;
  q.split_segments = (quality_byte & 0x10) == 0;
  q.coarsen = (quality_byte & 0x40) != 0;
  if ((quality_byte & 0x80) != 0) q.order = gq::RefineOrder::worst_shape;
  if ((quality_byte & 0x20) != 0) q.max_area = std::ldexp(box.area(), -2 - (area_byte & 15));
  if (!(q.max_area >= 0) || !std::isfinite(q.max_area)) q.max_area = 0;
  for (gq::RegionSeed& r : k.domain.regions)
    if (!std::isfinite(r.max_area)) r.max_area = -1;
  q.max_steiner = max_budget - budget % (max_budget + 1);

  bool finite = true;
  for (const Point2& p : k.pts) finite = finite && gq::is_finite(p);
  for (const Point2& p : k.domain.holes) finite = finite && gq::is_finite(p);
  for (const gq::RegionSeed& r : k.domain.regions) finite = finite && gq::is_finite(r.point);
  if (!finite) return 0;  // (the frame or a seed overflowed: fuzz_cdt covers non-finite input)

  gq::Triangulation tr;
  try {
    tr = gq::Triangulation::build(k.pts, k.segs);
  } catch (const gq::InputError&) {
    return 0;  // documented: e.g. segments when every vertex is collinear
  } catch (const std::exception& err) {
    fail(k, "build threw", err.what());
  }
  gq::Domain domain;
  try {
    (void)tr.round_to_doubles();
    const gq::ValidationReport v = gq::validate(tr);
    if (!v.ok()) fail(k, "invalid after build and round_to_doubles", v.summary());
    domain = gq::classify_domain(tr, k.domain);
  } catch (const std::exception& err) {
    fail(k, "round_to_doubles or classify_domain threw", err.what());
  }

  const std::size_t vertices_before = tr.vertex_count(), live_before = tr.live_vertex_count();
  gq::RefineReport report;
  try {
    report = gq::refine(tr, domain, q);
  } catch (const std::exception& err) {
    fail(k, "refine threw", err.what());
  }
  if (std::getenv("GQ_FUZZ_REFINE_PRINT") != nullptr) {  // describe the case (for reproducing findings)
    print_case(k);
    std::fprintf(stderr, "refined: %zu kept, %zu inserted, %zu split, %zu deleted, %zu exempt, %zu unrefined, %zu corners, "
                 "smallest angle %g (all %g), h %a, min_edge %a, roundings of crossings %zu, exact vertices left: %s\n",
                 report.domain.kept, report.inserted, report.split_vertices, report.deleted, report.exempt.size(),
                 report.unrefined.size(), report.corners.size(), report.smallest_angle, report.smallest_angle_all, report.h,
                 report.min_edge, report.roundings, tr.has_exact_vertices() ? "yes" : "no");
  }
  check_refined(k, tr, report, vertices_before, live_before);
  return 0;
}
