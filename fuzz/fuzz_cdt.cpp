// libFuzzer target: the constrained Delaunay triangulation. The input decodes into a planar
// straight-line graph (points and segments, mode byte below), which is built, and then into a
// sequence of operations; validate() (exact) runs after the build and after every operation, and any
// problem, any internal error and any exception other than the documented ones aborts.
//
// Mode byte (bits 0-2):
//   0 grid       small integers scaled by 2^e and offset by +-2^k: exact collinearities, cocircular
//                points, vertices exactly on segments, collinear overlaps
//   1 collinear  points on a few lines computed in double, then nudged by a few ulps
//   2 crossings  points anywhere, many long segments: crossings everywhere
//   3 duplicate  grid points with many exact duplicates (and duplicate / zero-length segments)
//   4 extreme    one scale 2^e per input, e in [-1070, 1000], coordinates with few significant bits
//   5 concurrent segments through nearly one point (endpoints around a circle)
//   6 raw        8 raw bytes per coordinate: NaN and Inf must give gq::InputError, nothing else
// Operations (one byte each, then their arguments): insert a free vertex, remove a free vertex, split
// a constrained edge (1/2, 1/3, 2/3), travel from a vertex to a point, locate a point.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <gq/kernel/error.hpp>
#include <gq/kernel/predicates.hpp>
#include <gq/mesher/triangulation.hpp>
#include <gq/mesher/validate.hpp>

#include "decode.hpp"
#include "plane_points.hpp"

namespace {

using gq::Point2;

[[noreturn]] void fail(const char* what, const std::string& detail, const std::vector<Point2>& pts,
                       const std::vector<std::array<std::uint32_t, 2>>& segs) {
  std::fprintf(stderr, "fuzz_cdt: %s\n%s\n", what, detail.c_str());
  std::fprintf(stderr, "points (%zu):\n", pts.size());
  for (const Point2& p : pts) std::fprintf(stderr, "  {%a, %a},\n", p.x, p.y);
  std::fprintf(stderr, "segments (%zu):\n", segs.size());
  for (const auto& s : segs) std::fprintf(stderr, "  {%u, %u},\n", s[0], s[1]);
  std::abort();
}

// Orientation of two mesh vertices (exact points: crossings may be rational) and a double point.
gq::Sign orient_at(const gq::Triangulation& t, gq::VertexId a, gq::VertexId b, const Point2& p) {
  const gq::ExactPoint2 ea = t.exact_point(a), eb = t.exact_point(b);
  return gq::orientation(gq::PointRef2(ea), gq::PointRef2(eb), gq::PointRef2(p));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  gq::fuzz::ByteReader in(data, size);
  const std::uint8_t mode = in.u8() % 7;
  const std::size_t n = 3 + in.u8() % 48;
  const std::size_t m = in.u8() % 24;
  std::vector<Point2> pts(n);
  std::vector<std::array<std::uint32_t, 2>> segs(m);
  const int e = in.s8() % 24;
  const double scale = std::ldexp(1.0, e);
  const double offset = (in.u8() & 1) != 0 ? std::ldexp(1.0, in.u8() % 53) : 0.0;
  switch (mode) {
    case 0:
    case 1:
    case 2:
    case 3:
    case 4: gq::fuzz::plane_points(in, pts, mode, scale, offset, 0.0); break;
    case 5: {
      const Point2 c{0.3, 0.7};
      for (std::size_t i = 0; i < n; ++i) {
        const double angle = static_cast<double>(in.u16()) / 65536.0 * 6.283185307179586;
        pts[i] = {c.x + std::cos(angle), c.y + std::sin(angle)};
      }
      break;
    }
    default:
      for (auto& p : pts) {
        std::uint64_t bx = in.u64(), by = in.u64();
        double x, y;
        std::memcpy(&x, &bx, sizeof x);
        std::memcpy(&y, &by, sizeof y);
        p = {x, y};
      }
      break;
  }
  for (std::size_t i = 0; i < m; ++i) {
    if (mode == 5 && 2 * i + 1 < n) {
      segs[i] = {static_cast<std::uint32_t>(2 * i), static_cast<std::uint32_t>(2 * i + 1)};
      // Move the second endpoint to the antipode (rounded): all segments pass near the center.
      pts[2 * i + 1] = {0.6 - pts[2 * i].x, 1.4 - pts[2 * i].y};
    } else {
      segs[i] = {static_cast<std::uint32_t>(in.u8() % n), static_cast<std::uint32_t>(in.u8() % n)};
    }
  }
  bool finite = true;
  for (const Point2& p : pts) finite = finite && gq::is_finite(p);

  gq::BuildReport report;
  gq::Triangulation t;
  try {
    t = gq::Triangulation::build(pts, segs, &report);
  } catch (const gq::InputError& err) {
    // Documented: a non-finite coordinate; segments when all vertices are collinear.
    if (!finite) return 0;
    std::vector<Point2> distinct;
    for (const Point2& p : pts)
      if (std::find(distinct.begin(), distinct.end(), p) == distinct.end()) distinct.push_back(p);
    bool collinear = true;
    for (std::size_t i = 2; i < distinct.size() && collinear; ++i)
      collinear = gq::orientation(distinct[0], distinct[1], distinct[i]) == gq::Sign::zero;
    if (!collinear || m == 0) fail("InputError for valid input", err.what(), pts, segs);
    return 0;
  } catch (const std::exception& err) {
    fail("build threw", err.what(), pts, segs);
  }
  if (!finite) fail("build accepted a non-finite coordinate", "", pts, segs);
  {
    const gq::ValidationReport v = gq::validate(t);
    if (!v.ok()) fail("invalid after build", v.summary(), pts, segs);
  }
  if (t.real_triangle_count() == 0) return 0;

  // Every input vertex present; every segment's chain joins its endpoints.
  for (std::size_t i = 0; i < m; ++i) {
    const auto chain = t.segment_chain(static_cast<gq::SegmentId>(i));
    const gq::VertexId a = t.input_vertex(segs[i][0]), b = t.input_vertex(segs[i][1]);
    if (a == b) {
      if (!chain.empty()) fail("zero-length segment has a chain", "", pts, segs);
      continue;
    }
    if (chain.size() < 2 || chain.front() != a || chain.back() != b) fail("segment chain broken", "", pts, segs);
  }

  std::vector<gq::VertexId> free_vertices;
  for (int step = 0; step < 24; ++step) {
    const std::uint8_t op = in.u8();
    if (op == 0 && step > 0) break;
    std::string what;
    try {
      switch (op % 5) {
        case 0: {  // insert a free vertex near an existing point
          const Point2& base = pts[in.u8() % n];
          const Point2 q{base.x + (static_cast<double>(in.s8()) / 64.0) * scale,
                         base.y + (static_cast<double>(in.s8()) / 64.0) * scale};
          if (!gq::is_finite(q)) break;
          const std::size_t before = t.vertex_count();
          const gq::VertexId v = t.insert(q, gq::VertexKind::free);
          if (t.vertex_count() != before) free_vertices.push_back(v);
          what = "insert";
          break;
        }
        case 1: {  // remove a free vertex (interior ones; hull and constrained ones must refuse)
          if (free_vertices.empty()) break;
          const std::size_t k = in.u8() % free_vertices.size();
          const gq::VertexId v = free_vertices[k];
          bool removable = true;
          const gq::CornerId start = t.corner_of(v);
          gq::CornerId c = start;
          do {
            const gq::CornerId nx = gq::Triangulation::next(c), pv = gq::Triangulation::prev(c);
            if (t.vertex(nx) == gq::infinite_vertex || t.vertex(pv) == gq::infinite_vertex || t.is_constrained(nx) ||
                t.is_constrained(pv))
              removable = false;
            c = gq::Triangulation::next(t.opposite(gq::Triangulation::next(c)));
          } while (c != start);
          if (!removable) {
            bool refused = false;
            try {
              t.remove(v);
            } catch (const gq::Error&) {
              refused = true;
            }
            if (!refused) fail("remove accepted a hull or constrained vertex", "", pts, segs);
            free_vertices.erase(free_vertices.begin() + static_cast<std::ptrdiff_t>(k));
            break;
          }
          t.remove(v);
          free_vertices.erase(free_vertices.begin() + static_cast<std::ptrdiff_t>(k));
          what = "remove";
          break;
        }
        case 2: {  // split a constrained edge
          std::vector<gq::CornerId> constrained;
          for (gq::CornerId c = 0; c < 3 * t.triangle_slots(); ++c)
            if (t.is_real(c / 3) && t.is_constrained(c)) constrained.push_back(c);
          if (constrained.empty()) break;
          const gq::CornerId c = constrained[in.u8() % constrained.size()];
          const int which = in.u8() % 3;
          try {
            (void)t.split(c, which == 2 ? 2 : 1, which == 0 ? 2 : 3);
          } catch (const gq::Error& err) {
            // Documented refusal: the split point rounds onto an endpoint (an edge of a few ulps).
            const std::string msg = err.what();
            if (msg.find("too short") == std::string::npos) throw;
          }
          what = "split";
          break;
        }
        case 3: {  // travel
          const gq::VertexId s = t.input_vertex(in.u8() % n);
          const Point2& base = pts[in.u8() % n];
          const Point2 d{base.x + (static_cast<double>(in.s8()) / 32.0) * scale, base.y + (static_cast<double>(in.s8()) / 32.0) * scale};
          if (!gq::is_finite(d)) break;
          const gq::TravelResult r = t.travel(s, d);
          if (r.reached) {
            if (!t.is_real(r.triangle)) fail("travel reached a non-triangle", "", pts, segs);
            const gq::TriangleId tr = r.triangle;
            for (gq::CornerId c = 3 * tr; c < 3 * tr + 3; ++c)
              if (orient_at(t, t.vertex(gq::Triangulation::next(c)), t.vertex(gq::Triangulation::prev(c)), d) == gq::Sign::negative)
                fail("travel's triangle does not contain the destination", "", pts, segs);
          } else {
            if (r.corner == gq::no_index || !t.is_real(r.corner / 3)) fail("travel blocked without an edge", "", pts, segs);
            // The blocking edge separates the destination from the triangle's side, or d is beyond it.
            const gq::Sign sd =
                orient_at(t, t.vertex(gq::Triangulation::next(r.corner)), t.vertex(gq::Triangulation::prev(r.corner)), d);
            if (sd != gq::Sign::negative) fail("travel blocked by an edge the destination is not beyond", "", pts, segs);
          }
          what = "travel";
          break;
        }
        default: {  // locate
          const Point2& base = pts[in.u8() % n];
          const Point2 q{base.x + (static_cast<double>(in.s8()) / 16.0) * scale, base.y};
          if (!gq::is_finite(q)) break;
          const gq::TriangleId tr = t.locate(q);
          if (tr != gq::no_index) {
            for (gq::CornerId c = 3 * tr; c < 3 * tr + 3; ++c)
              if (orient_at(t, t.vertex(gq::Triangulation::next(c)), t.vertex(gq::Triangulation::prev(c)), q) == gq::Sign::negative)
                fail("locate's triangle does not contain the point", "", pts, segs);
          }
          what = "locate";
          break;
        }
      }
    } catch (const std::exception& err) {
      fail("operation threw", err.what(), pts, segs);
    }
    if (!what.empty()) {
      const gq::ValidationReport v = gq::validate(t);
      if (!v.ok()) fail(("invalid after " + what).c_str(), v.summary(), pts, segs);
    }
  }

  // What would be written: every vertex a double, still a valid CDT, nothing lost.
  try {
    const gq::RoundingReport r = t.round_to_doubles();
    if (t.has_exact_vertices()) fail("exact vertices left after round_to_doubles", "", pts, segs);
    const gq::ValidationReport v = gq::validate(t);
    if (!v.ok()) fail("invalid after round_to_doubles", v.summary(), pts, segs);
    for (std::size_t i = 0; i < n; ++i) {
      const gq::VertexId u = t.input_vertex(i);
      if (!t.is_live(u) || !(t.point(u) == pts[i])) fail("an input vertex moved or vanished in rounding", "", pts, segs);
    }
    for (std::size_t i = 0; i < m; ++i) {
      const gq::VertexId a = t.input_vertex(segs[i][0]), b = t.input_vertex(segs[i][1]);
      if (a == b) continue;
      const auto chain = t.segment_chain(static_cast<gq::SegmentId>(i));
      if (chain.size() < 2 || chain.front() != a || chain.back() != b) fail("segment chain broken by rounding", "", pts, segs);
    }
    (void)r;
  } catch (const std::exception& err) {
    fail("round_to_doubles threw", err.what(), pts, segs);
  }
  return 0;
}
