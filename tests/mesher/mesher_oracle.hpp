// The mesher suites' exact oracle: triangulation properties recomputed from the definitions in GMP
// arithmetic, sharing no code with the library. The library's predicates are never called here.
// Orientation and in-circle signs go through a floating-point filter (a static error bound a
// thousand times the textbook one, used only in a range where nothing can overflow or underflow)
// and, when it cannot decide, exact GMP integer arithmetic on the doubles; both are checked against
// the mpq_class definitions of support/exact_oracle.hpp by a test case. Areas, crossings and
// distances are computed in mpq_class.
#pragma once

#include <gq/kernel/error.hpp>
#include <gq/mesher/triangulation.hpp>
#include <gq/mesher/validate.hpp>

#include <boost/test/unit_test.hpp>

#include <gmpxx.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <map>
#include <set>
#include <span>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "exact_oracle.hpp"
#include "test_rng.hpp"

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
#define GQ_MESHER_TEST_SANITIZED 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer) || __has_feature(thread_sanitizer) || __has_feature(memory_sanitizer)
#define GQ_MESHER_TEST_SANITIZED 1
#endif
#endif

namespace gq::test {

// ---------------------------------------------------------------------------------------------
// Sizes: property cases run up to 20k points in optimised builds, a tenth of that under the
// sanitizers or without optimisation (or when GQ_MESHER_TEST_SMALL=1 is set).

inline bool reduced_sizes() {
#if defined(GQ_MESHER_TEST_SANITIZED) || !defined(__OPTIMIZE__)
  return true;
#else
  const char* e = std::getenv("GQ_MESHER_TEST_SMALL");
  return e != nullptr && *e != '\0' && *e != '0';
#endif
}
inline std::size_t sized(std::size_t full, std::size_t reduced) { return reduced_sizes() ? reduced : full; }

// ---------------------------------------------------------------------------------------------
// Exact signs: a floating-point filter, then GMP integers. Every finite double is m 2^e with an
// integer m of at most 53 bits, so the coordinates of one predicate call, multiplied by a common
// power of two, are integers and the determinant is evaluated exactly in mpz_class (much faster
// than mpq_class, which reduces every intermediate fraction). The definitions in mpq_class of
// support/exact_oracle.hpp check these in delaunay_properties/the_exact_oracle_matches_the_rational_definitions.

namespace oracle_detail {
// out[i] = in[i] * 2^-emin, exactly, for the smallest exponent emin of the nonzero inputs.
template <std::size_t N>
void to_integers(const std::array<double, N>& in, std::array<mpz_class, N>& out) {
  int emin = std::numeric_limits<int>::max();
  for (const double v : in)
    if (v != 0.0) {
      int e = 0;
      (void)std::frexp(v, &e);
      emin = std::min(emin, e - 53);
    }
  for (std::size_t i = 0; i < N; ++i) {
    if (in[i] == 0.0) {
      out[i] = 0;
      continue;
    }
    int e = 0;
    const double f = std::frexp(in[i], &e);
    out[i] = static_cast<long>(std::ldexp(f, 53));
    mpz_mul_2exp(out[i].get_mpz_t(), out[i].get_mpz_t(), static_cast<mp_bitcnt_t>(e - 53 - emin));
  }
}
}  // namespace oracle_detail

inline int z_orient(const Point2& a, const Point2& b, const Point2& c) {
  std::array<mpz_class, 6> z;
  oracle_detail::to_integers(std::array<double, 6>{a.x, a.y, b.x, b.y, c.x, c.y}, z);
  const mpz_class acx = z[0] - z[4], acy = z[1] - z[5], bcx = z[2] - z[4], bcy = z[3] - z[5];
  return sgn(mpz_class(acx * bcy - acy * bcx));
}

inline int z_incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  std::array<mpz_class, 8> z;
  oracle_detail::to_integers(std::array<double, 8>{a.x, a.y, b.x, b.y, c.x, c.y, d.x, d.y}, z);
  const mpz_class adx = z[0] - z[6], ady = z[1] - z[7], bdx = z[2] - z[6], bdy = z[3] - z[7], cdx = z[4] - z[6],
                  cdy = z[5] - z[7];
  const mpz_class al = adx * adx + ady * ady, bl = bdx * bdx + bdy * bdy, cl = cdx * cdx + cdy * cdy;
  return sgn(mpz_class(al * (bdx * cdy - bdy * cdx) + bl * (cdx * ady - cdy * adx) + cl * (adx * bdy - ady * bdx)));
}

inline int q_orient(const Point2& a, const Point2& b, const Point2& c) {
  const double lim = 1e100;
  if (std::fabs(a.x) < lim && std::fabs(a.y) < lim && std::fabs(b.x) < lim && std::fabs(b.y) < lim &&
      std::fabs(c.x) < lim && std::fabs(c.y) < lim) {
    const double t1 = (a.x - c.x) * (b.y - c.y), t2 = (a.y - c.y) * (b.x - c.x);
    const double det = t1 - t2, perm = std::fabs(t1) + std::fabs(t2);
    if (perm >= 1e-200 && std::fabs(det) > 1e-12 * perm) return det > 0 ? 1 : -1;
  }
  return z_orient(a, b, c);
}

/// +1 when d is strictly inside the circle through a, b, c (counterclockwise), 0 on it.
inline int q_incircle(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const double lim = 1e30;
  if (std::fabs(a.x) < lim && std::fabs(a.y) < lim && std::fabs(b.x) < lim && std::fabs(b.y) < lim &&
      std::fabs(c.x) < lim && std::fabs(c.y) < lim && std::fabs(d.x) < lim && std::fabs(d.y) < lim) {
    const double adx = a.x - d.x, ady = a.y - d.y, bdx = b.x - d.x, bdy = b.y - d.y, cdx = c.x - d.x,
                 cdy = c.y - d.y;
    const double al = adx * adx + ady * ady, bl = bdx * bdx + bdy * bdy, cl = cdx * cdx + cdy * cdy;
    const double det = al * (bdx * cdy - bdy * cdx) + bl * (cdx * ady - cdy * adx) + cl * (adx * bdy - ady * bdx);
    const double perm = al * (std::fabs(bdx * cdy) + std::fabs(bdy * cdx)) +
                        bl * (std::fabs(cdx * ady) + std::fabs(cdy * adx)) +
                        cl * (std::fabs(adx * bdy) + std::fabs(ady * bdx));
    if (perm >= 1e-150 && std::fabs(det) > 1e-12 * perm) return det > 0 ? 1 : -1;
  }
  return z_incircle(a, b, c, d);
}

inline mpq_class q(double v) { return mpq_class(v); }

/// Twice the signed area of abc, exactly.
inline mpq_class q_area2(const Point2& a, const Point2& b, const Point2& c) {
  return (q(b.x) - q(a.x)) * (q(c.y) - q(a.y)) - (q(b.y) - q(a.y)) * (q(c.x) - q(a.x));
}

/// Whether p lies strictly between a and b on the segment ab (exact; a != b).
inline bool q_strictly_between(const Point2& a, const Point2& p, const Point2& b) {
  if (q_orient(a, b, p) != 0) return false;
  const mpq_class d = (q(p.x) - q(a.x)) * (q(b.x) - q(a.x)) + (q(p.y) - q(a.y)) * (q(b.y) - q(a.y));
  const mpq_class l = (q(b.x) - q(a.x)) * (q(b.x) - q(a.x)) + (q(b.y) - q(a.y)) * (q(b.y) - q(a.y));
  return d > 0 && d < l;
}

/// Proper crossing of the closed segments ab and cd: the interiors meet in one point that is none
/// of the four endpoints.
inline bool q_proper_crossing(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const int o1 = q_orient(a, b, c), o2 = q_orient(a, b, d), o3 = q_orient(c, d, a), o4 = q_orient(c, d, b);
  return o1 * o2 < 0 && o3 * o4 < 0;
}

/// The crossing point of the lines ab and cd (pre: not parallel).
inline std::pair<mpq_class, mpq_class> q_line_crossing(const Point2& a, const Point2& b, const Point2& c,
                                                       const Point2& d) {
  const mpq_class rx = q(b.x) - q(a.x), ry = q(b.y) - q(a.y), sx = q(d.x) - q(c.x), sy = q(d.y) - q(c.y);
  const mpq_class den = rx * sy - ry * sx;
  const mpq_class t = ((q(c.x) - q(a.x)) * sy - (q(c.y) - q(a.y)) * sx) / den;
  return {q(a.x) + t * rx, q(a.y) + t * ry};
}

/// The parameter along a -> b of the crossing of the lines ab and cd (pre: not parallel).
inline mpq_class q_crossing_parameter(const Point2& a, const Point2& b, const Point2& c, const Point2& d) {
  const mpq_class rx = q(b.x) - q(a.x), ry = q(b.y) - q(a.y), sx = q(d.x) - q(c.x), sy = q(d.y) - q(c.y);
  const mpq_class den = rx * sy - ry * sx;
  return ((q(c.x) - q(a.x)) * sy - (q(c.y) - q(a.y)) * sx) / den;
}

/// The double nearest to the rational v (ties to even), for v within the double range.
inline double nearest_double(const mpq_class& v) {
  const double d = v.get_d();  // truncates toward zero
  double best = d;
  mpq_class err = abs(mpq_class(d) - v);
  for (const double c : {std::nextafter(d, -std::numeric_limits<double>::infinity()),
                         std::nextafter(d, std::numeric_limits<double>::infinity())}) {
    if (!std::isfinite(c)) continue;
    const mpq_class e = abs(mpq_class(c) - v);
    if (e < err || (e == err && (std::bit_cast<std::uint64_t>(c) & 1u) == 0)) {
      best = c;
      err = e;
    }
  }
  return best;
}

/// One unit in the last place at x (the gap above |x|).
inline double ulp(double x) {
  const double a = std::fabs(x);
  return std::nextafter(a, std::numeric_limits<double>::infinity()) - a;
}

/// The distance from p to the closed segment ab, as a double (rounded from the exact square).
inline double q_distance_to_segment(const Point2& p, const Point2& a, const Point2& b) {
  const mpq_class dx = q(b.x) - q(a.x), dy = q(b.y) - q(a.y);
  const mpq_class px = q(p.x) - q(a.x), py = q(p.y) - q(a.y);
  const mpq_class l2 = dx * dx + dy * dy;
  mpq_class t = l2 == 0 ? mpq_class(0) : (px * dx + py * dy) / l2;
  if (t < 0) t = 0;
  if (t > 1) t = 1;
  const mpq_class ex = px - t * dx, ey = py - t * dy;
  const mpq_class d2 = ex * ex + ey * ey;
  // sqrt of a rational as a double: scale to avoid underflow/overflow of the square.
  if (d2 == 0) return 0.0;
  // d2 = num / den; sqrt via long double logarithms is enough for a reported distance.
  const mpz_class& num = d2.get_num();
  const mpz_class& den = d2.get_den();
  long en = 0, ed = 0;
  const double mn = mpz_get_d_2exp(&en, num.get_mpz_t());
  const double md = mpz_get_d_2exp(&ed, den.get_mpz_t());
  const long e = en - ed;
  double m = mn / md;  // in (0.5, 2)
  const long half = e / 2;
  if (e % 2 != 0) {
    m *= e > 0 ? 2.0 : 0.5;
  }
  return std::ldexp(std::sqrt(m), static_cast<int>(half));
}

// ---------------------------------------------------------------------------------------------
// Point sets

inline std::vector<Point2> distinct_points(std::vector<Point2> p) {
  std::sort(p.begin(), p.end(), [](const Point2& a, const Point2& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  p.erase(std::unique(p.begin(), p.end()), p.end());
  return p;
}

inline bool all_collinear(const std::vector<Point2>& d) {
  for (std::size_t i = 2; i < d.size(); ++i)
    if (q_orient(d[0], d[1], d[i]) != 0) return false;
  return true;
}

struct Hull {
  std::vector<Point2> corners;   ///< strictly convex corners, counterclockwise
  std::vector<Point2> boundary;  ///< every input point on the boundary, counterclockwise
  mpq_class area2;               ///< twice the area
};

/// The convex hull of distinct, not all collinear points, exactly (Andrew's monotone chain).
/// boundary keeps the points on the hull's edges (they are vertices of any triangulation).
inline Hull exact_hull(const std::vector<Point2>& d) {
  auto chain = [&](bool keep_collinear) {
    std::vector<Point2> h(2 * d.size() + 1);
    std::size_t k = 0;
    auto bad = [&](const Point2& a, const Point2& b, const Point2& c) {
      const int o = q_orient(a, b, c);
      return keep_collinear ? o < 0 : o <= 0;
    };
    for (std::size_t i = 0; i < d.size(); ++i) {
      while (k >= 2 && bad(h[k - 2], h[k - 1], d[i])) --k;
      h[k++] = d[i];
    }
    for (std::size_t i = d.size() - 1, t = k + 1; i > 0; --i) {
      while (k >= t && bad(h[k - 2], h[k - 1], d[i - 1])) --k;
      h[k++] = d[i - 1];
    }
    h.resize(k - 1);
    return h;
  };
  Hull h;
  h.corners = chain(false);
  h.boundary = chain(true);
  h.area2 = 0;
  for (std::size_t i = 0; i < h.corners.size(); ++i) {
    const Point2& a = h.corners[i];
    const Point2& b = h.corners[(i + 1) % h.corners.size()];
    h.area2 += q(a.x) * q(b.y) - q(b.x) * q(a.y);
  }
  return h;
}

// ---------------------------------------------------------------------------------------------
// Checks on a triangulation

inline std::string describe(const Point2& p) {
  std::ostringstream s;
  s.precision(17);
  s << "(" << p.x << ", " << p.y << ")";
  return s.str();
}

/// validate(t) with its summary on failure.
inline bool check_valid(const Triangulation& t, const std::string& what) {
  const ValidationReport r = validate(t);
  BOOST_CHECK_MESSAGE(r.ok(), what << ": validate() failed:\n" << r.summary());
  return r.ok();
}

/// A map from coordinates to the live vertex with them; fails the test on two live vertices with
/// the same coordinates.
inline std::map<std::pair<double, double>, VertexId> vertex_map(const Triangulation& t, const std::string& what) {
  std::map<std::pair<double, double>, VertexId> m;
  for (VertexId v = 0; v < t.vertex_count(); ++v) {
    if (!t.is_live(v)) continue;
    const Point2& p = t.point(v);
    if (!m.emplace(std::make_pair(p.x, p.y), v).second)
      BOOST_ERROR(what << ": two live vertices at " << describe(p));
  }
  return m;
}

/// A power of two 2^k that brings the largest coordinate of the points near 1 without rounding any
/// coordinate (0 when no such k exists). Orientation and in-circle signs do not change under the
/// exact scaling, and the filters above then apply to huge and tiny inputs too.
inline int exact_scale_exponent(const std::vector<Point2>& p) {
  double big = 0.0;
  for (const Point2& x : p) big = std::max({big, std::fabs(x.x), std::fabs(x.y)});
  if (big == 0.0 || (big > 1e-30 && big < 1e30)) return 0;
  const int k = -std::ilogb(big);
  for (const Point2& x : p)
    for (const double c : {x.x, x.y}) {
      const double y = std::ldexp(c, k);
      if (std::ldexp(y, -k) != c) return 0;
    }
  return k;
}

inline std::uint64_t edge_key(VertexId a, VertexId b) { return (static_cast<std::uint64_t>(a) << 32) | b; }

struct ExactCheckOptions {
  bool brute_force_delaunay = true;  ///< no input point strictly inside any circumcircle (O(n t))
  bool local_delaunay = true;        ///< every interior edge locally Delaunay (O(t))
};

/// The exact checks of a Delaunay triangulation (no constraints) of the given points: every real
/// triangle counterclockwise; every distinct point a vertex; 2n - 2 - h triangles; each directed edge
/// used once, and the unpaired ones exactly the hull boundary's; the triangles' area sum equal to the
/// hull's; and the Delaunay property (brute force or per edge). For all-collinear input: no triangle
/// and every distinct point a live vertex.
inline void check_delaunay_exact(const Triangulation& t, const std::vector<Point2>& input, const std::string& what,
                                 ExactCheckOptions opt = {}) {
  check_valid(t, what);
  const std::vector<Point2> d0 = distinct_points(input);
  const std::size_t n = d0.size();
  BOOST_CHECK_MESSAGE(t.live_vertex_count() == n,
                      what << ": live_vertex_count() " << t.live_vertex_count() << ", distinct points " << n);
  const auto vmap = vertex_map(t, what);
  for (const Point2& p : d0)
    if (vmap.find({p.x, p.y}) == vmap.end()) BOOST_ERROR(what << ": input point " << describe(p) << " is no vertex");
  const auto tris = t.triangles();
  BOOST_CHECK_EQUAL(tris.size(), t.real_triangle_count());
  // From here on, the geometry on exactly scaled copies (same signs, faster filters).
  const int k = exact_scale_exponent(d0);
  std::vector<Point2> d = d0, sp(t.vertex_count());
  for (Point2& p : d) p = {std::ldexp(p.x, k), std::ldexp(p.y, k)};
  for (VertexId v = 0; v < t.vertex_count(); ++v) sp[v] = {std::ldexp(t.point(v).x, k), std::ldexp(t.point(v).y, k)};
  if (n < 3 || all_collinear(d)) {
    BOOST_CHECK_MESSAGE(tris.empty(), what << ": collinear input has " << tris.size() << " triangles");
    return;
  }
  const Hull hull = exact_hull(d);
  const std::size_t h = hull.boundary.size();
  BOOST_CHECK_MESSAGE(tris.size() == 2 * n - 2 - h, what << ": " << tris.size() << " triangles, expected 2n - 2 - h = "
                                                         << 2 * n - 2 - h << " (n " << n << ", h " << h << ")");
  std::set<std::uint64_t> directed;
  mpq_class area2 = 0;
  std::size_t bad_orientation = 0;
  for (const auto& tr : tris) {
    const Point2 &a = sp[tr[0]], &b = sp[tr[1]], &c = sp[tr[2]];
    if (q_orient(a, b, c) <= 0 && ++bad_orientation <= 5)
      BOOST_ERROR(what << ": triangle " << describe(a) << describe(b) << describe(c) << " is not counterclockwise");
    area2 += q_area2(a, b, c);
    for (int i = 0; i < 3; ++i)
      if (!directed.insert(edge_key(tr[static_cast<std::size_t>(i)], tr[static_cast<std::size_t>((i + 1) % 3)])).second)
        BOOST_ERROR(what << ": directed edge " << tr[static_cast<std::size_t>(i)] << " -> "
                         << tr[static_cast<std::size_t>((i + 1) % 3)] << " used twice");
  }
  if (k != 0) BOOST_TEST_MESSAGE(what << ": exact checks on the points scaled by 2^" << k);
  BOOST_CHECK_MESSAGE(area2 == hull.area2, what << ": triangles cover area " << area2.get_d() / 2 << ", hull "
                                                << hull.area2.get_d() / 2);
  // Unpaired directed edges: exactly the hull boundary, counterclockwise.
  std::set<std::uint64_t> expected_boundary;
  for (std::size_t i = 0; i < h; ++i) {
    const Point2 &pa = hull.boundary[i], &pb = hull.boundary[(i + 1) % h];
    const auto a = vmap.find({std::ldexp(pa.x, -k), std::ldexp(pa.y, -k)});
    const auto b = vmap.find({std::ldexp(pb.x, -k), std::ldexp(pb.y, -k)});
    if (a != vmap.end() && b != vmap.end()) expected_boundary.insert(edge_key(a->second, b->second));
  }
  std::set<std::uint64_t> boundary;
  for (const std::uint64_t e : directed) {
    const auto a = static_cast<VertexId>(e >> 32), b = static_cast<VertexId>(e & 0xffffffffu);
    if (directed.count(edge_key(b, a)) == 0) boundary.insert(e);
  }
  BOOST_CHECK_MESSAGE(boundary == expected_boundary, what << ": the triangulation's boundary (" << boundary.size()
                                                          << " edges) is not the convex hull's ("
                                                          << expected_boundary.size() << " edges)");
  std::size_t violations = 0;
  if (opt.brute_force_delaunay) {
    for (const auto& tr : tris) {
      const Point2 &a = sp[tr[0]], &b = sp[tr[1]], &c = sp[tr[2]];
      for (const Point2& p : d)
        if (q_incircle(a, b, c, p) > 0 && ++violations <= 5)
          BOOST_ERROR(what << ": point " << describe(p) << " is inside the circumcircle of " << describe(a)
                           << describe(b) << describe(c));
    }
  } else if (opt.local_delaunay) {
    // Per edge: the vertex across each interior edge is not inside the triangle's circle.
    std::map<std::uint64_t, VertexId> apex;  // directed edge a -> b: the third vertex of its triangle
    for (const auto& tr : tris)
      for (std::size_t i = 0; i < 3; ++i) apex[edge_key(tr[i], tr[(i + 1) % 3])] = tr[(i + 2) % 3];
    for (const auto& tr : tris)
      for (std::size_t i = 0; i < 3; ++i) {
        const auto it = apex.find(edge_key(tr[(i + 1) % 3], tr[i]));
        if (it == apex.end()) continue;
        if (q_incircle(sp[tr[0]], sp[tr[1]], sp[tr[2]], sp[it->second]) > 0 && ++violations <= 5)
          BOOST_ERROR(what << ": edge " << tr[i] << "-" << tr[(i + 1) % 3] << " is not locally Delaunay");
      }
  }
  BOOST_CHECK_MESSAGE(violations == 0, what << ": " << violations << " Delaunay violations");
}

// ---------------------------------------------------------------------------------------------
// Constrained triangulations

using SegmentList = std::vector<std::array<std::uint32_t, 2>>;

/// The largest deviation seen of a chain vertex from its input segment, in ulps of the segment's
/// largest coordinate magnitude (reported at the end of the run).
struct ChainDeviation {
  double max_ulps = 0.0;
  double max_absolute = 0.0;
  std::string where;
  static ChainDeviation& global() {
    static ChainDeviation d;
    return d;
  }
  void add(double ulps, double absolute, const std::string& w) {
    if (ulps > max_ulps) {
      max_ulps = ulps;
      max_absolute = absolute;
      where = w;
    }
  }
};

/// Checks every segment's chain: it starts and ends at the segment's endpoints, consecutive vertices
/// are joined by a constrained edge whose segments_of() contains the id (both directions), and each
/// chain vertex is within `tolerance_ulps` ulps (of the segment's largest coordinate) of the segment.
/// Returns the largest deviation in ulps.
inline double check_chains(const Triangulation& t, std::span<const Point2> points, const SegmentList& segs,
                           const std::string& what, double tolerance_ulps = 4.0) {
  double worst = 0.0;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const auto s = static_cast<SegmentId>(i);
    const VertexId a = t.input_vertex(segs[i][0]), b = t.input_vertex(segs[i][1]);
    const std::vector<VertexId> chain = t.segment_chain(s);
    if (a == b) {
      BOOST_CHECK_MESSAGE(chain.empty(), what << ": zero-length segment " << i << " has a chain");
      continue;
    }
    if (chain.size() < 2 || chain.front() != a || chain.back() != b) {
      BOOST_ERROR(what << ": segment " << i << " chain does not run from vertex " << a << " to " << b << " (length "
                       << chain.size() << ")");
      continue;
    }
    const Point2 pa = points[segs[i][0]], pb = points[segs[i][1]];
    const double mag = std::max({std::fabs(pa.x), std::fabs(pa.y), std::fabs(pb.x), std::fabs(pb.y)});
    const double unit = std::max(ulp(mag), std::numeric_limits<double>::denorm_min());
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      for (const auto& [u, w] : {std::pair{chain[k], chain[k + 1]}, std::pair{chain[k + 1], chain[k]}}) {
        const CornerId c = t.find_edge(u, w);
        if (c == no_index) {
          BOOST_ERROR(what << ": segment " << i << ": no edge " << u << " -> " << w);
          continue;
        }
        if (!t.is_constrained(c)) BOOST_ERROR(what << ": segment " << i << ": edge " << u << "-" << w << " not constrained");
        const auto so = t.segments_of(c);
        if (std::find(so.begin(), so.end(), s) == so.end())
          BOOST_ERROR(what << ": segment " << i << ": edge " << u << "-" << w << " does not carry it");
      }
    }
    for (const VertexId v : chain) {
      const double dist = q_distance_to_segment(t.point(v), pa, pb);
      const double ulps = dist / unit;
      worst = std::max(worst, ulps);
      if (tolerance_ulps <= 64) ChainDeviation::global().add(ulps, dist, what + ", segment " + std::to_string(i));
      if (!(ulps <= tolerance_ulps))
        BOOST_ERROR(what << ": segment " << i << ": chain vertex " << v << " at " << describe(t.point(v)) << " is "
                         << dist << " (" << ulps << " ulps) from the segment");
    }
    // The chain's vertices are in order along the segment: each projection beyond the previous one,
    // except that inside a cluster of rounded crossings (nearly concurrent segments) a vertex may
    // lie behind the previous one by at most the chain tolerance (the chain is still a simple path
    // of constrained edges; only the order of points an ulp apart is not kept).
    mpq_class last = -1;
    const mpq_class dx = q(pb.x) - q(pa.x), dy = q(pb.y) - q(pa.y);
    const mpq_class len2 = dx * dx + dy * dy;
    const mpq_class slack = mpq_class(tolerance_ulps * unit);
    bool first = true;
    for (const VertexId v : chain) {
      const mpq_class proj = (q(t.point(v).x) - q(pa.x)) * dx + (q(t.point(v).y) - q(pa.y)) * dy;
      if (!first && !(proj > last)) {
        // proj / |d| >= last / |d| - slack  <=>  (last - proj)^2 <= slack^2 |d|^2 (last >= proj here)
        const mpq_class back = last - proj;
        if (back * back > slack * slack * len2)
          BOOST_ERROR(what << ": segment " << i << ": chain goes backward at vertex " << v << " by more than "
                           << tolerance_ulps << " ulps");
      }
      first = false;
      last = proj > last ? proj : last;
    }
  }
  return worst;
}

/// The same checks in the doubles of point() (for a triangulation without exact vertices).
inline void check_cdt_doubles(const Triangulation& t, std::span<const Point2> points, const SegmentList& segs,
                              const std::string& what, double tolerance_ulps);

/// mpq from the library's rational type.
inline mpq_class q(const Rational& r) { return mpq_class(r.backend().data()); }

/// With exact crossing vertices: every chain vertex lies exactly on its segment (mpq), strictly
/// in order from the first endpoint to the second.
inline void check_exact_chains(const Triangulation& t, std::span<const Point2> points, const SegmentList& segs,
                               const std::string& what) {
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const auto chain = t.segment_chain(static_cast<SegmentId>(i));
    if (chain.size() < 2) continue;  // check_chains() reports it
    const Point2 pa = points[segs[i][0]], pb = points[segs[i][1]];
    const mpq_class dx = q(pb.x) - q(pa.x), dy = q(pb.y) - q(pa.y);
    mpq_class last = -1;
    for (const VertexId v : chain) {
      const ExactPoint2 e = t.exact_point(v);
      const mpq_class ex = q(e.x()) - q(pa.x), ey = q(e.y()) - q(pa.y);
      if (dx * ey - dy * ex != 0) BOOST_ERROR(what << ": segment " << i << ": chain vertex " << v << " is not exactly on it");
      const mpq_class proj = ex * dx + ey * dy;
      if (!(proj > last)) BOOST_ERROR(what << ": segment " << i << ": chain not strictly in order at vertex " << v);
      last = proj;
    }
  }
}

/// The exact checks of a CDT: validate(); every real triangle counterclockwise (mpq); every live
/// vertex in a triangle; every unconstrained interior edge locally Delaunay (mpq); every constrained
/// edge part of some segment's chain; every input point a vertex at its coordinates. A triangulation
/// with exact crossing vertices is validated as it is, its chains checked to lie exactly on their
/// segments, and the checks in doubles run on a copy after round_to_doubles().
inline void check_cdt_exact(const Triangulation& t, std::span<const Point2> points, const SegmentList& segs,
                            const std::string& what, double tolerance_ulps = 4.0) {
  if (!t.has_exact_vertices()) {
    check_cdt_doubles(t, points, segs, what, tolerance_ulps);
    return;
  }
  check_valid(t, what + " (exact)");
  check_exact_chains(t, points, segs, what + " (exact)");
  Triangulation r = t;
  r.round_to_doubles();
  BOOST_CHECK(!r.has_exact_vertices());
  check_cdt_doubles(r, points, segs, what + " (rounded)", tolerance_ulps);
}

inline void check_cdt_doubles(const Triangulation& t, std::span<const Point2> points, const SegmentList& segs,
                              const std::string& what, double tolerance_ulps) {
  check_valid(t, what);
  for (std::size_t i = 0; i < points.size(); ++i) {
    const VertexId v = t.input_vertex(i);
    if (!(t.is_live(v) && t.point(v) == points[i])) BOOST_ERROR(what << ": input vertex " << i << " is misplaced");
  }
  const auto tris = t.triangles();
  std::map<std::uint64_t, VertexId> apex;
  std::set<VertexId> used;
  std::size_t errors = 0;
  for (const auto& tr : tris) {
    if (q_orient(t.point(tr[0]), t.point(tr[1]), t.point(tr[2])) <= 0 && ++errors <= 5)
      BOOST_ERROR(what << ": triangle " << tr[0] << "," << tr[1] << "," << tr[2] << " is not counterclockwise");
    for (std::size_t i = 0; i < 3; ++i) {
      if (!apex.emplace(edge_key(tr[i], tr[(i + 1) % 3]), tr[(i + 2) % 3]).second && ++errors <= 5)
        BOOST_ERROR(what << ": directed edge used twice");
      used.insert(tr[i]);
    }
  }
  if (!tris.empty())
    for (VertexId v = 0; v < t.vertex_count(); ++v)
      if (t.is_live(v) && used.count(v) == 0 && ++errors <= 5) BOOST_ERROR(what << ": live vertex " << v << " in no triangle");
  // Constrained edges: each on some chain.
  std::set<std::uint64_t> chain_edges;
  for (std::size_t i = 0; i < segs.size(); ++i) {
    const auto chain = t.segment_chain(static_cast<SegmentId>(i));
    for (std::size_t k = 0; k + 1 < chain.size(); ++k) {
      chain_edges.insert(edge_key(chain[k], chain[k + 1]));
      chain_edges.insert(edge_key(chain[k + 1], chain[k]));
    }
  }
  for (const auto& tr : tris)
    for (std::size_t i = 0; i < 3; ++i) {
      const VertexId a = tr[i], b = tr[(i + 1) % 3];
      const CornerId c = t.find_edge(a, b);
      if (c == no_index) {
        if (++errors <= 5) BOOST_ERROR(what << ": find_edge misses triangle edge " << a << " -> " << b);
        continue;
      }
      if (t.is_constrained(c)) {
        if (chain_edges.count(edge_key(a, b)) == 0 && ++errors <= 5)
          BOOST_ERROR(what << ": constrained edge " << a << "-" << b << " is on no segment's chain");
        continue;
      }
      const auto it = apex.find(edge_key(b, a));
      if (it == apex.end()) continue;
      if (q_incircle(t.point(tr[0]), t.point(tr[1]), t.point(tr[2]), t.point(it->second)) > 0 && ++errors <= 5)
        BOOST_ERROR(what << ": unconstrained edge " << a << "-" << b << " is not locally Delaunay");
    }
  check_chains(t, points, segs, what, tolerance_ulps);
}

/// The real triangles as coordinate triples rotated to start at the smallest point (to compare
/// triangulations whose vertex ids differ).
inline std::set<std::array<std::pair<double, double>, 3>> triangle_set(const Triangulation& t) {
  std::set<std::array<std::pair<double, double>, 3>> out;
  for (const auto& tr : t.triangles()) {
    std::array<std::pair<double, double>, 3> p;
    for (std::size_t i = 0; i < 3; ++i) p[i] = {t.point(tr[i]).x, t.point(tr[i]).y};
    const auto m = static_cast<std::size_t>(std::min_element(p.begin(), p.end()) - p.begin());
    std::rotate(p.begin(), p.begin() + static_cast<std::ptrdiff_t>(m), p.end());
    out.insert(p);
  }
  return out;
}

/// A corner of a real triangle at v's constrained edge to w (v -> w with the triangle on the left,
/// else w -> v).
inline CornerId real_corner_of_edge(const Triangulation& t, VertexId v, VertexId w) {
  CornerId c = t.find_edge(v, w);
  if (c != no_index && t.is_real(c / 3)) return c;
  c = t.find_edge(w, v);
  if (c != no_index && t.is_real(c / 3)) return c;
  return no_index;
}

}  // namespace gq::test
