// Independent checks of a surface mesh (gq::SurfaceMesh), for the tests of the curved-surface mesher
// (Chew's Algorithm B). They judge the OUTPUT only, the vertex and triangle arrays, and share nothing
// with the mesher: no bookkeeping of its own is read or trusted.
//
//   check_topology     indices, repeated and duplicate triangles, edge use, orientation, vertex fans,
//                      unused vertices, components, boundary loops, Euler characteristic, genus.
//   signed_volume      the sum of det(a, b, c) / 6 in exact integer arithmetic (GMP), so its sign is
//                      the true one: positive for a closed mesh oriented outward.
//   normals_agree_with_gradient  each triangle's normal against the surface's gradient at its
//                      centroid's projection onto the surface.
//   angle_stats, count_below, corner_angle_below  angles in each triangle's own plane; "below theta"
//                      is decided exactly (a double filter, then GMP rationals).
//   vertex_distance, max_distance_to_surface, max_distance_to_sphere  distances to an implicit
//                      surface in MPFR at 267 bits (Big of random_expressions.hpp).
//
// What is exact and what is measured: topology, the sign of the volume and the angle thresholds are
// exact (count_below's threshold is the angle whose cos^2 is a given double: exact for 30, 45, 60 and
// 90 degrees, within about 1e-14 cot(theta) degrees of theta otherwise). The angle values of
// angle_stats are measurements in long double. The distance of a point is the distance to the surface
// along the gradient line through it (exact for a sphere, whose gradient lines pass through the
// center; within O(d^2) of the Euclidean distance d elsewhere); the distance of a triangle is SAMPLED
// (vertices, edge midpoints, centroid and a barycentric grid) except for a sphere, where
// max_distance_to_sphere computes the true maximum.
#pragma once

#include <gq/kernel/big_interval.hpp>
#include <gq/kernel/surface.hpp>
#include <gq/mesher/surface_mesh.hpp>

#include <gmpxx.h>
#include <mpfr.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <numbers>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "random_expressions.hpp"

namespace gq::testing {

// ------------------------------------------------------------------------------------------------
// Topology
// ------------------------------------------------------------------------------------------------

/// What check_topology() found. Counts refer to the mesh as given; everything from `edges` on is
/// about the well-formed triangles (indices valid, three distinct vertices), duplicates included.
struct TopologyReport {
  std::size_t vertices = 0;              ///< mesh.vertices.size()
  std::size_t triangles = 0;             ///< mesh.triangles.size()
  std::size_t used_vertices = 0;         ///< vertices of at least one well-formed triangle
  std::size_t unused_vertices = 0;       ///< the others (reported as a problem, but no part of closed_manifold)
  std::size_t invalid_triangles = 0;     ///< an index >= vertices
  std::size_t degenerate_triangles = 0;  ///< a repeated vertex index
  std::size_t duplicate_triangles = 0;   ///< the vertex set of an earlier triangle, in either orientation
  std::size_t edges = 0;                 ///< distinct undirected edges
  std::size_t boundary_edges = 0;        ///< used by one triangle
  std::size_t nonmanifold_edges = 0;     ///< used by three triangles or more
  std::size_t misoriented_edges = 0;     ///< used by two triangles in the same direction
  std::size_t nonmanifold_vertices = 0;  ///< whose triangles do not form one fan
  std::size_t boundary_vertices = 0;     ///< whose triangles form one open fan
  /// Connected components of the graph of well-formed triangles' edges (two triangles meeting at a
  /// vertex only are in one component). Unused vertices belong to none.
  std::size_t components = 0;
  /// The boundary edges (used once) as (from, to) in their triangle's order.
  std::vector<std::array<std::uint32_t, 2>> boundary_edge_list;
  /// The boundary edges of each loop (a connected component of the boundary edges: a single loop
  /// wherever the mesh is a manifold with boundary).
  std::vector<std::size_t> boundary_loops;
  /// V - E + F with V the used vertices, E the edges, F the well-formed triangles.
  long long euler_characteristic = 0;
  std::vector<long long> component_euler;  ///< V - E + F of each component, in order of lowest vertex
  /// (2 - chi) / 2 of each component when closed_manifold and orientable; empty otherwise.
  std::vector<int> component_genus;
  int genus = -1;              ///< the sum of component_genus; -1 unless closed_manifold and orientable
  bool indices_valid = false;  ///< every index < vertices
  /// At least one triangle; none invalid, degenerate or duplicate; every edge used exactly twice;
  /// every vertex's triangles one closed fan. (Orientation is separate.)
  bool closed_manifold = false;
  /// No directed edge used twice: wherever two triangles share an edge they traverse it in opposite
  /// directions (so each interior edge appears once in each direction).
  bool oriented = false;
  /// The triangles could be reoriented consistently: no edge is used three times or more, and
  /// flipping triangles across edges used twice meets no contradiction.
  bool orientable = false;
  /// The first problems found (at most max_listed), described; problem_count counts them all. Every
  /// defect above is one, and so are unused vertices; boundary edges are not (a patch has them).
  std::vector<std::string> problems;
  std::size_t problem_count = 0;
  static constexpr std::size_t max_listed = 16;
};

namespace mesh_checks_detail {

class UnionFind {
 public:
  explicit UnionFind(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t{0}); }
  std::size_t find(std::size_t x) {
    while (parent_[x] != x) {
      parent_[x] = parent_[parent_[x]];
      x = parent_[x];
    }
    return x;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (a < b) std::swap(a, b);
    parent_[a] = b;  // the root is the smallest member
  }

 private:
  std::vector<std::size_t> parent_;
};

inline void note(TopologyReport& r, std::string what) {
  ++r.problem_count;
  if (r.problems.size() < TopologyReport::max_listed) r.problems.push_back(std::move(what));
}

inline std::string str(std::size_t n) { return std::to_string(n); }

inline std::string triangle_text(std::size_t t, const std::array<std::uint32_t, 3>& v) {
  return "triangle " + str(t) + " (" + str(v[0]) + ", " + str(v[1]) + ", " + str(v[2]) + ")";
}

// Whether b is a cyclic rotation of a (the same oriented triangle).
inline bool same_rotation(const std::array<std::uint32_t, 3>& a, const std::array<std::uint32_t, 3>& b) {
  for (std::size_t k = 0; k < 3; ++k)
    if (a[k] == b[0] && a[(k + 1) % 3] == b[1] && a[(k + 2) % 3] == b[2]) return true;
  return false;
}

// One use of an undirected edge lo < hi by triangle tri, traversed from `from`.
struct HalfEdge {
  std::uint32_t lo, hi, from;
  std::size_t tri;
};

}  // namespace mesh_checks_detail

/// The combinatorial checks of a triangle mesh (no geometry is read). Never throws on bad input:
/// every defect is counted and described in `problems`.
inline TopologyReport check_topology(const SurfaceMesh& mesh) {
  namespace d = mesh_checks_detail;
  using d::note;
  using d::str;
  TopologyReport r;
  const auto& tris = mesh.triangles;
  r.vertices = mesh.vertices.size();
  r.triangles = tris.size();
  const std::size_t nv = r.vertices, nt = r.triangles;

  // Well-formed triangles.
  std::vector<std::size_t> good;
  good.reserve(nt);
  for (std::size_t t = 0; t < nt; ++t) {
    const auto& v = tris[t];
    if (v[0] >= nv || v[1] >= nv || v[2] >= nv) {
      ++r.invalid_triangles;
      note(r, d::triangle_text(t, v) + " has an index beyond the " + str(nv) + " vertices");
    } else if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2]) {
      ++r.degenerate_triangles;
      note(r, d::triangle_text(t, v) + " repeats a vertex");
    } else {
      good.push_back(t);
    }
  }
  r.indices_valid = r.invalid_triangles == 0;
  if (good.empty()) note(r, "no well-formed triangles");

  // Duplicates: equal sorted vertex triples.
  {
    std::vector<std::pair<std::array<std::uint32_t, 3>, std::size_t>> keys;
    keys.reserve(good.size());
    for (const std::size_t t : good) {
      std::array<std::uint32_t, 3> k = tris[t];
      std::sort(k.begin(), k.end());
      keys.emplace_back(k, t);
    }
    std::sort(keys.begin(), keys.end());
    std::size_t first = 0;
    for (std::size_t i = 1; i < keys.size(); ++i) {
      if (keys[i].first != keys[first].first) {
        first = i;
        continue;
      }
      ++r.duplicate_triangles;
      const std::size_t t0 = keys[first].second, t = keys[i].second;
      note(r, d::triangle_text(t, tris[t]) + " duplicates " + d::triangle_text(t0, tris[t0]) +
                  (d::same_rotation(tris[t0], tris[t]) ? " (same orientation)" : " (opposite orientation)"));
    }
  }

  // Used vertices and components (union of the vertices of each triangle).
  std::vector<char> used(nv, 0);
  d::UnionFind comp(nv);
  for (const std::size_t t : good) {
    const auto& v = tris[t];
    used[v[0]] = used[v[1]] = used[v[2]] = 1;
    comp.unite(v[0], v[1]);
    comp.unite(v[1], v[2]);
  }
  std::size_t first_unused = nv;
  for (std::size_t i = 0; i < nv; ++i) {
    if (used[i]) {
      ++r.used_vertices;
    } else if (first_unused == nv) {
      first_unused = i;
    }
  }
  r.unused_vertices = nv - r.used_vertices;
  if (r.unused_vertices > 0)
    note(r, str(r.unused_vertices) + " vertices are used by no well-formed triangle (the first: vertex " +
                str(first_unused) + ")");
  constexpr std::size_t none = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> component_of_root(nv, none);
  for (std::size_t i = 0; i < nv; ++i) {
    if (!used[i]) continue;
    const std::size_t root = comp.find(i);
    if (component_of_root[root] == none) component_of_root[root] = r.components++;
  }
  std::vector<long long> cv(r.components, 0), ce(r.components, 0), cf(r.components, 0);
  for (std::size_t i = 0; i < nv; ++i)
    if (used[i]) ++cv[component_of_root[comp.find(i)]];
  for (const std::size_t t : good) ++cf[component_of_root[comp.find(tris[t][0])]];

  // Edges: the uses of each undirected edge, side by side after sorting.
  std::vector<d::HalfEdge> halves;
  halves.reserve(3 * good.size());
  for (const std::size_t t : good) {
    const auto& v = tris[t];
    for (std::size_t i = 0; i < 3; ++i) {
      const std::uint32_t u = v[i], w = v[(i + 1) % 3];
      halves.push_back({std::min(u, w), std::max(u, w), u, t});
    }
  }
  std::sort(halves.begin(), halves.end(), [](const d::HalfEdge& a, const d::HalfEdge& b) {
    return std::tie(a.lo, a.hi, a.from, a.tri) < std::tie(b.lo, b.hi, b.from, b.tri);
  });
  struct Adjacent {
    std::size_t other;
    bool same_direction;
  };
  std::vector<std::vector<Adjacent>> adjacent(nt);  // across edges used exactly twice
  bool directed_repeat = false;
  for (std::size_t i = 0; i < halves.size();) {
    std::size_t j = i;
    while (j < halves.size() && halves[j].lo == halves[i].lo && halves[j].hi == halves[i].hi) ++j;
    const std::size_t uses = j - i;
    const std::uint32_t lo = halves[i].lo, hi = halves[i].hi;
    std::size_t forward = 0;
    for (std::size_t k = i; k < j; ++k) forward += halves[k].from == lo ? std::size_t{1} : std::size_t{0};
    const std::size_t backward = uses - forward;
    if (forward > 1 || backward > 1) directed_repeat = true;
    ++r.edges;
    ++ce[component_of_root[comp.find(lo)]];
    const std::string edge = "edge " + str(lo) + "-" + str(hi);
    if (uses == 1) {
      ++r.boundary_edges;
      const std::uint32_t from = halves[i].from;
      r.boundary_edge_list.push_back({from, from == lo ? hi : lo});
    } else if (uses == 2) {
      const std::size_t t1 = halves[i].tri, t2 = halves[i + 1].tri;
      const bool same = forward != 1;
      if (same) {
        ++r.misoriented_edges;
        note(r, edge + " is traversed in the same direction by triangles " + str(t1) + " and " + str(t2) +
                    " (their orientations disagree)");
      }
      adjacent[t1].push_back({t2, same});
      adjacent[t2].push_back({t1, same});
    } else {
      ++r.nonmanifold_edges;
      std::string who;
      for (std::size_t k = i; k < j && k < i + 6; ++k) who += (k == i ? "" : ", ") + str(halves[k].tri);
      note(r, edge + " is used by " + str(uses) + " triangles (" + who + (uses > 6 ? ", ..." : "") + ")");
    }
    i = j;
  }

  // Vertex fans: the link of v (the edge opposite v in each of its triangles) must be one cycle
  // (an interior vertex) or one path (a boundary vertex).
  {
    std::vector<std::size_t> start(nv + 1, 0);
    for (const std::size_t t : good)
      for (const std::uint32_t v : tris[t]) ++start[std::size_t{v} + 1];
    std::partial_sum(start.begin(), start.end(), start.begin());
    std::vector<std::size_t> incident(start[nv]);
    {
      std::vector<std::size_t> fill(start.begin(), start.end() - 1);
      for (const std::size_t t : good)
        for (const std::uint32_t v : tris[t]) incident[fill[v]++] = t;
    }
    std::vector<std::uint32_t> ends;
    std::vector<std::array<std::uint32_t, 2>> link;
    std::vector<std::size_t> degree;
    for (std::size_t v = 0; v < nv; ++v) {
      if (start[v] == start[v + 1]) continue;
      ends.clear();
      link.clear();
      for (std::size_t k = start[v]; k < start[v + 1]; ++k) {
        const auto& tv = tris[incident[k]];
        const std::size_t at = tv[0] == v ? 0 : tv[1] == v ? 1 : 2;
        const std::uint32_t a = tv[(at + 1) % 3], b = tv[(at + 2) % 3];
        link.push_back({a, b});
        ends.push_back(a);
        ends.push_back(b);
      }
      std::sort(ends.begin(), ends.end());
      ends.erase(std::unique(ends.begin(), ends.end()), ends.end());
      auto local = [&](std::uint32_t x) {
        return static_cast<std::size_t>(std::lower_bound(ends.begin(), ends.end(), x) - ends.begin());
      };
      degree.assign(ends.size(), 0);
      d::UnionFind fans(ends.size());
      for (const auto& e : link) {
        const std::size_t a = local(e[0]), b = local(e[1]);
        ++degree[a];
        ++degree[b];
        fans.unite(a, b);
      }
      std::size_t pieces = 0, ones = 0, most = 0;
      for (std::size_t k = 0; k < ends.size(); ++k) {
        pieces += fans.find(k) == k ? std::size_t{1} : std::size_t{0};
        ones += degree[k] == 1 ? std::size_t{1} : std::size_t{0};
        most = std::max(most, degree[k]);
      }
      if (pieces == 1 && most <= 2) {
        if (ones == 2) ++r.boundary_vertices;
        continue;
      }
      ++r.nonmanifold_vertices;
      if (most > 2) {
        note(r, "vertex " + str(v) + ": an edge at it carries more than two of its triangles");
      } else {
        note(r, "vertex " + str(v) + ": its " + str(link.size()) + " triangles form " + str(pieces) + " separate fans");
      }
    }
  }

  // Boundary loops.
  {
    d::UnionFind loops(nv);
    for (const auto& e : r.boundary_edge_list) loops.unite(e[0], e[1]);
    std::vector<std::size_t> loop_of_root(nv, none);
    for (const auto& e : r.boundary_edge_list) {
      const std::size_t root = loops.find(e[0]);
      if (loop_of_root[root] == none) {
        loop_of_root[root] = r.boundary_loops.size();
        r.boundary_loops.push_back(0);
      }
      ++r.boundary_loops[loop_of_root[root]];
    }
  }

  // Orientability: a parity per triangle, flipped across every edge traversed twice the same way.
  {
    std::vector<int> parity(nt, -1);
    bool conflict = false;
    std::vector<std::size_t> stack;
    for (const std::size_t seed : good) {
      if (parity[seed] >= 0) continue;
      parity[seed] = 0;
      stack.push_back(seed);
      while (!stack.empty()) {
        const std::size_t t = stack.back();
        stack.pop_back();
        for (const Adjacent& a : adjacent[t]) {
          const int want = parity[t] ^ (a.same_direction ? 1 : 0);
          if (parity[a.other] < 0) {
            parity[a.other] = want;
            stack.push_back(a.other);
          } else if (parity[a.other] != want) {
            conflict = true;
          }
        }
      }
    }
    r.orientable = !conflict && r.nonmanifold_edges == 0;
    if (conflict) note(r, "the triangles cannot be oriented consistently (a Moebius band)");
  }

  r.euler_characteristic =
      static_cast<long long>(r.used_vertices) - static_cast<long long>(r.edges) + static_cast<long long>(good.size());
  for (std::size_t c = 0; c < r.components; ++c) r.component_euler.push_back(cv[c] - ce[c] + cf[c]);
  r.oriented = !directed_repeat;
  r.closed_manifold = !good.empty() && r.invalid_triangles == 0 && r.degenerate_triangles == 0 &&
                      r.duplicate_triangles == 0 && r.boundary_edges == 0 && r.nonmanifold_edges == 0 &&
                      r.nonmanifold_vertices == 0;
  if (r.closed_manifold && r.orientable) {
    r.genus = 0;
    for (std::size_t c = 0; c < r.components; ++c) {
      const long long chi = r.component_euler[c];
      if (chi > 2 || (2 - chi) % 2 != 0)
        note(r, "component " + str(c) + " has Euler characteristic " + std::to_string(chi) +
                    ", impossible for a closed orientable surface");
      const int g = static_cast<int>((2 - chi) / 2);
      r.component_genus.push_back(g);
      r.genus += g;
    }
  }
  return r;
}

/// For a test message: "V 6 E 12 F 8 chi 2 components 1 genus 0 closed manifold, oriented", the
/// boundary if any, then the problems listed one a line.
inline std::string topology_summary(const TopologyReport& r) {
  using mesh_checks_detail::str;
  std::string s = "V " + str(r.used_vertices) + " E " + str(r.edges) + " F " + str(r.triangles) + " chi " +
                  std::to_string(r.euler_characteristic) + " components " + str(r.components) + " genus " +
                  std::to_string(r.genus) + (r.closed_manifold ? " closed manifold" : " not a closed manifold") +
                  (r.oriented ? ", oriented" : ", not oriented");
  if (r.boundary_edges > 0) {
    s += ", " + str(r.boundary_edges) + " boundary edges in " + str(r.boundary_loops.size()) +
         " loops (the first edge " + str(r.boundary_edge_list.front()[0]) + "->" +
         str(r.boundary_edge_list.front()[1]) + ")";
  }
  if (r.problem_count > 0) {
    s += "; " + str(r.problem_count) + " problems:";
    for (const auto& p : r.problems) s += "\n  " + p;
    if (r.problem_count > r.problems.size()) s += "\n  ...";
  }
  return s;
}

// ------------------------------------------------------------------------------------------------
// Orientation against the volume and the surface
// ------------------------------------------------------------------------------------------------

namespace mesh_checks_detail {

inline void require_valid_indices(const SurfaceMesh& mesh) {
  const std::size_t nv = mesh.vertices.size();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (const std::uint32_t v : mesh.triangles[t])
      if (v >= nv) throw std::out_of_range(triangle_text(t, mesh.triangles[t]) + " has an index beyond the vertices");
}

}  // namespace mesh_checks_detail

/// The sum over triangles of det(a, b, c) / 6 (a, b, c the vertices as vectors from the origin): the
/// enclosed volume of a closed mesh, positive when it is oriented outward. The determinants and
/// their sum are exact (every double is an integer times 2^e for the smallest e in the mesh; GMP
/// integers), rounded once at the end: the result is within 2 ulps of the exact sum, whose sign it
/// has (unless its magnitude underflows). Throws std::out_of_range for an invalid index and
/// std::invalid_argument for a non-finite coordinate.
inline double signed_volume(const SurfaceMesh& mesh) {
  mesh_checks_detail::require_valid_indices(mesh);
  const std::size_t nv = mesh.vertices.size();
  int emin = INT_MAX;
  for (const Point3& p : mesh.vertices)
    for (const double x : {p.x, p.y, p.z}) {
      if (!std::isfinite(x)) throw std::invalid_argument("signed_volume: a vertex coordinate is not finite");
      if (x == 0) continue;
      int e = 0;
      std::frexp(x, &e);
      emin = std::min(emin, e - 53);
    }
  if (emin == INT_MAX) return 0.0;
  // Coordinate x = m 2^(e - 53) with m an integer below 2^53, so x / 2^emin = m 2^(e - 53 - emin).
  std::vector<mpz_class> c(3 * nv);
  for (std::size_t i = 0; i < nv; ++i) {
    const double* p = mesh.vertices[i].data();
    for (std::size_t j = 0; j < 3; ++j) {
      if (p[j] == 0) continue;
      int e = 0;
      const double f = std::frexp(p[j], &e);
      mpz_class& z = c[3 * i + j];
      z = std::ldexp(f, 53);  // an integer: exact
      mpz_mul_2exp(z.get_mpz_t(), z.get_mpz_t(), static_cast<mp_bitcnt_t>(e - 53 - emin));
    }
  }
  mpz_class sum = 0, t = 0;
  for (const auto& tri : mesh.triangles) {
    const mpz_class *a = &c[3 * std::size_t{tri[0]}], *b = &c[3 * std::size_t{tri[1]}],
                    *cc = &c[3 * std::size_t{tri[2]}];
    // det = ax (by cz - bz cy) + ay (bz cx - bx cz) + az (bx cy - by cx)
    mpz_mul(t.get_mpz_t(), b[1].get_mpz_t(), cc[2].get_mpz_t());
    mpz_submul(t.get_mpz_t(), b[2].get_mpz_t(), cc[1].get_mpz_t());
    mpz_addmul(sum.get_mpz_t(), a[0].get_mpz_t(), t.get_mpz_t());
    mpz_mul(t.get_mpz_t(), b[2].get_mpz_t(), cc[0].get_mpz_t());
    mpz_submul(t.get_mpz_t(), b[0].get_mpz_t(), cc[2].get_mpz_t());
    mpz_addmul(sum.get_mpz_t(), a[1].get_mpz_t(), t.get_mpz_t());
    mpz_mul(t.get_mpz_t(), b[0].get_mpz_t(), cc[1].get_mpz_t());
    mpz_submul(t.get_mpz_t(), b[1].get_mpz_t(), cc[0].get_mpz_t());
    mpz_addmul(sum.get_mpz_t(), a[2].get_mpz_t(), t.get_mpz_t());
  }
  if (sgn(sum) == 0) return 0.0;
  long exponent = 0;
  const double mantissa = mpz_get_d_2exp(&exponent, sum.get_mpz_t());  // |mantissa| in [1/2, 1), truncated
  return std::ldexp(mantissa / 6.0, static_cast<int>(exponent + 3L * emin));
}

/// Whether every triangle's normal (b - a) x (c - a) makes an angle below max_degrees with the
/// gradient of s at the projection of the triangle's centroid onto s (Newton along the gradient in
/// doubles, up to 20 steps; the centroid itself if that fails). The library's surfaces have F > 0
/// outside, so for them this checks outward orientation. A degenerate triangle (zero normal) or a
/// zero gradient disagrees. `disagreeing` receives the number of triangles that do not agree.
/// Throws std::out_of_range for an invalid index.
inline bool normals_agree_with_gradient(const SurfaceMesh& mesh, const ImplicitSurface& s, std::size_t& disagreeing,
                                        double max_degrees = 90.0) {
  mesh_checks_detail::require_valid_indices(mesh);
  const double cos_max = max_degrees == 90.0 ? 0.0 : std::cos(max_degrees * std::numbers::pi / 180.0);
  disagreeing = 0;
  for (const auto& tri : mesh.triangles) {
    const Point3 &a = mesh.vertices[tri[0]], &b = mesh.vertices[tri[1]], &c = mesh.vertices[tri[2]];
    const Vector3 n = cross(b - a, c - a);
    const Point3 m{(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3, (a.z + b.z + c.z) / 3};
    Point3 p = m;
    for (int k = 0; k < 20; ++k) {
      const double f = s.value(p);
      const Vector3 g = s.gradient(p);
      const double gg = dot(g, g);
      if (!(gg > 0) || !std::isfinite(f)) break;
      const double step = f / gg;
      p = p + (-step) * g;
      if (std::fabs(step) * std::sqrt(gg) <= 1e-15 * (std::fabs(p.x) + std::fabs(p.y) + std::fabs(p.z))) break;
    }
    if (!is_finite(p)) p = m;
    const Vector3 g = s.gradient(p);
    const double ln = length(n), lg = length(g);
    const bool agree = ln > 0 && lg > 0 && dot(n, g) > cos_max * ln * lg;
    disagreeing += agree ? std::size_t{0} : std::size_t{1};
  }
  return disagreeing == 0;
}

// ------------------------------------------------------------------------------------------------
// Angles
// ------------------------------------------------------------------------------------------------

/// Angles of the triangles in degrees, each measured in its triangle's own plane.
struct AngleStats {
  std::size_t triangles = 0;
  double min_angle = std::numeric_limits<double>::quiet_NaN();       ///< the smallest angle of all
  double mean_min_angle = std::numeric_limits<double>::quiet_NaN();  ///< mean of each triangle's smallest angle
  double max_angle = std::numeric_limits<double>::quiet_NaN();       ///< the largest angle of all
  std::size_t min_triangle = 0, max_triangle = 0;                    ///< where they are
  /// Triangles by smallest angle: bin k holds [5k, 5k + 5) degrees, the last [55, 60] (a smallest
  /// angle is at most 60). The bins are decided by the exact test of count_below (its thresholds),
  /// not by the measured angles: a triangle with an exact 30-degree smallest angle is in bin 6.
  std::array<std::size_t, 12> min_angle_histogram{};
};

/// The threshold count_below() uses for theta: cos^2 theta as a double, and the sign of cos theta.
struct AngleThreshold {
  double degrees = 0;
  double cos2 = 1;  ///< exactly 1, 3/4, 1/2, 1/4, 0 at 0, 30, 45, 60, 90 degrees (and 120 ... 180)
  int cos_sign = 1;
};

/// The threshold for theta in [0, 180] degrees (std::invalid_argument otherwise). For the angles of
/// the table the test is exact; for others cos2 is the double nearest to cos^2 theta (computed in
/// long double), and the exact test is against the angle theta' whose cos^2 is that double:
/// |theta' - theta| is at most about 1e-14 cot(theta) degrees (below 1e-12 for 1 <= theta <= 179).
inline AngleThreshold angle_threshold(double degrees) {
  if (!(degrees >= 0 && degrees <= 180)) throw std::invalid_argument("angle threshold outside [0, 180] degrees");
  AngleThreshold th;
  th.degrees = degrees;
  th.cos_sign = degrees < 90 ? 1 : degrees > 90 ? -1 : 0;
  static constexpr std::array<std::pair<double, double>, 9> table{
      {{0, 1.0}, {30, 0.75}, {45, 0.5}, {60, 0.25}, {90, 0.0}, {120, 0.25}, {135, 0.5}, {150, 0.75}, {180, 1.0}}};
  for (const auto& [deg, c2] : table)
    if (degrees == deg) {
      th.cos2 = c2;
      return th;
    }
  const long double c = std::cos(static_cast<long double>(degrees) * std::numbers::pi_v<long double> / 180);
  th.cos2 = static_cast<double>(c * c);
  return th;
}

namespace mesh_checks_detail {

// The angle at a of triangle a, b, c in degrees (atan2 of |u x v| and u . v in long double).
inline long double corner_angle(const Point3& a, const Point3& b, const Point3& c) {
  using L = long double;
  const L ux = L(b.x) - L(a.x), uy = L(b.y) - L(a.y), uz = L(b.z) - L(a.z);
  const L vx = L(c.x) - L(a.x), vy = L(c.y) - L(a.y), vz = L(c.z) - L(a.z);
  const L cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
  const L dotp = ux * vx + uy * vy + uz * vz;
  return std::atan2(std::hypot(cx, cy, cz), dotp) * 180 / std::numbers::pi_v<long double>;
}

// Is the angle at a below the threshold, given the signs of d = u . v and q = d^2 - cos2 |u|^2 |v|^2
// (u = b - a, v = c - a)? For theta < 90: d > 0 and q > 0; theta = 90: d > 0; theta > 90: d >= 0
// or q < 0.
inline bool below_from_signs(int sd, int sq, int cos_sign) {
  if (cos_sign > 0) return sd > 0 && sq > 0;
  if (cos_sign == 0) return sd > 0;
  return sd >= 0 || sq < 0;
}

// The same with signs that may be unknown (2): -1, 0, 1 when decided, -1 for "not below", 1 for
// "below", 2 for undecided.
inline int below_from_uncertain_signs(int sd, int sq, int cos_sign) {
  constexpr int unknown = 2;
  if (cos_sign > 0) {
    if (sd == -1 || sq == -1) return -1;
    if (sd == 1 && sq == 1) return 1;
    return unknown;
  }
  if (cos_sign == 0) return sd == unknown ? unknown : (sd > 0 ? 1 : -1);
  if (sd == 1 || sq == -1) return 1;
  if (sd == -1 && sq == 1) return -1;
  return unknown;
}

}  // namespace mesh_checks_detail

/// Whether the angle at a of triangle a, b, c is strictly below the threshold (exactly, for the
/// threshold's theta'; see angle_threshold). If a coincides with b or c the angle is undefined and
/// counts as below (for theta > 0). The double filter's bound: each of u = b - a, v = c - a is
/// rounded once, and q = d^2 - cos2 |u|^2 |v|^2 is at most 6 more roundings deep along any path, so
/// its error is below gamma_10 (|u||v| terms taken in absolute value), which 16 eps covers with the
/// bound's own rounding; d's is below gamma_5 (8 eps used). Components outside [2^-200, 2^200]
/// (possible underflow) skip the filter. Undecided cases are evaluated in GMP rationals, and
/// *exact_calls (when given) counts them.
inline bool corner_angle_below(const Point3& a, const Point3& b, const Point3& c, const AngleThreshold& th,
                               std::size_t* exact_calls = nullptr) {
  namespace d = mesh_checks_detail;
  if (th.degrees == 0) return false;
  if (a == b || a == c) return true;
  const double u[3] = {b.x - a.x, b.y - a.y, b.z - a.z}, v[3] = {c.x - a.x, c.y - a.y, c.z - a.z};
  bool in_range = true;
  for (const double w : {u[0], u[1], u[2], v[0], v[1], v[2]}) {
    const double m = std::fabs(w);
    if (m != 0 && !(m >= 0x1p-200 && m <= 0x1p200)) in_range = false;
  }
  if (in_range) {
    constexpr double eps = 0x1p-53;
    const double dotp = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
    const double dabs = std::fabs(u[0] * v[0]) + std::fabs(u[1] * v[1]) + std::fabs(u[2] * v[2]);
    const double l = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double q = dotp * dotp - th.cos2 * l;
    const double qerr = 16 * eps * (dabs * dabs + th.cos2 * l), derr = 8 * eps * dabs;
    const int sd = dotp > derr ? 1 : dotp < -derr ? -1 : 2;
    const int sq = q > qerr ? 1 : q < -qerr ? -1 : 2;
    const int decided = d::below_from_uncertain_signs(sd, sq, th.cos_sign);
    if (decided != 2) return decided > 0;
  }
  if (exact_calls) ++*exact_calls;
  const mpq_class ux = mpq_class(b.x) - mpq_class(a.x), uy = mpq_class(b.y) - mpq_class(a.y),
                  uz = mpq_class(b.z) - mpq_class(a.z);
  const mpq_class vx = mpq_class(c.x) - mpq_class(a.x), vy = mpq_class(c.y) - mpq_class(a.y),
                  vz = mpq_class(c.z) - mpq_class(a.z);
  const mpq_class dq = ux * vx + uy * vy + uz * vz;
  const mpq_class lq = (ux * ux + uy * uy + uz * uz) * (vx * vx + vy * vy + vz * vz);
  const mpq_class qq = dq * dq - mpq_class(th.cos2) * lq;
  return d::below_from_signs(sgn(dq), sgn(qq), th.cos_sign);
}

/// The same for theta in degrees.
inline bool corner_angle_below(const Point3& a, const Point3& b, const Point3& c, double degrees) {
  return corner_angle_below(a, b, c, angle_threshold(degrees));
}

/// Whether some angle of triangle a, b, c is below the threshold (exact, as corner_angle_below).
inline bool has_angle_below(const Point3& a, const Point3& b, const Point3& c, const AngleThreshold& th,
                            std::size_t* exact_calls = nullptr) {
  return corner_angle_below(a, b, c, th, exact_calls) || corner_angle_below(b, c, a, th, exact_calls) ||
         corner_angle_below(c, a, b, th, exact_calls);
}

/// The number of triangles with an angle strictly below `degrees` (in [0, 180]), decided exactly for
/// the threshold of angle_threshold(degrees) (exact at 30 degrees: cos^2 = 3/4). Above 60 degrees
/// every triangle counts (its smallest angle is at most 60). A triangle with a repeated vertex
/// position counts (for degrees > 0). *exact_calls (when given) receives the number of corners the
/// double filter left to GMP rationals. Throws std::out_of_range for an invalid index.
inline std::size_t count_below(const SurfaceMesh& mesh, double degrees, std::size_t* exact_calls = nullptr) {
  mesh_checks_detail::require_valid_indices(mesh);
  const AngleThreshold th = angle_threshold(degrees);
  if (exact_calls) *exact_calls = 0;
  std::size_t n = 0;
  for (const auto& t : mesh.triangles)
    if (has_angle_below(mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]], th, exact_calls)) ++n;
  return n;
}

/// The smallest, mean smallest and largest angles (measured, degrees) and the histogram of smallest
/// angles (decided exactly). NaN statistics for an empty mesh. Throws std::out_of_range for an
/// invalid index.
inline AngleStats angle_stats(const SurfaceMesh& mesh) {
  namespace d = mesh_checks_detail;
  d::require_valid_indices(mesh);
  AngleStats s;
  s.triangles = mesh.triangles.size();
  if (s.triangles == 0) return s;
  std::array<AngleThreshold, 13> bins;  // the bin edges 0, 5, ..., 60
  for (std::size_t k = 0; k < bins.size(); ++k) bins[k] = angle_threshold(5.0 * static_cast<double>(k));
  long double lowest = 1000, highest = -1, sum = 0;
  for (std::size_t t = 0; t < s.triangles; ++t) {
    const auto& tv = mesh.triangles[t];
    const Point3 &a = mesh.vertices[tv[0]], &b = mesh.vertices[tv[1]], &c = mesh.vertices[tv[2]];
    const long double x = d::corner_angle(a, b, c), y = d::corner_angle(b, c, a), z = d::corner_angle(c, a, b);
    const long double lo = std::min({x, y, z}), hi = std::max({x, y, z});
    sum += lo;
    if (lo < lowest) {
      lowest = lo;
      s.min_triangle = t;
    }
    if (hi > highest) {
      highest = hi;
      s.max_triangle = t;
    }
    // The bin from the measurement, then moved until the exact tests agree: no angle below its
    // lower edge, and (but for the last bin) some angle below its upper edge.
    long double guess = std::floor(lo / 5);
    std::size_t k = guess < 0 ? 0 : guess > 11 ? 11 : static_cast<std::size_t>(guess);
    while (k > 0 && has_angle_below(a, b, c, bins[k])) --k;
    while (k < 11 && !has_angle_below(a, b, c, bins[k + 1])) ++k;
    ++s.min_angle_histogram[k];
  }
  s.min_angle = static_cast<double>(lowest);
  s.max_angle = static_cast<double>(highest);
  s.mean_min_angle = static_cast<double>(sum / static_cast<long double>(s.triangles));
  return s;
}

// ------------------------------------------------------------------------------------------------
// Distances to an implicit surface, in MPFR (Big: 80 decimal digits, 267 bits)
// ------------------------------------------------------------------------------------------------

/// F(x, y, z) and its gradient in Big.
using BigValueFunction = std::function<Big(const Big&, const Big&, const Big&)>;
using BigGradientFunction = std::function<std::array<Big, 3>(const Big&, const Big&, const Big&)>;

/// An implicit surface F = 0 evaluated in Big, for the distance measurements.
struct BigSurface {
  BigValueFunction value;
  BigGradientFunction gradient;
  std::string name = "surface";
};

/// |p - center|^2 - r^2 (the library's sphere_surface).
inline BigSurface big_sphere(double r, const Point3& center = {0, 0, 0}) {
  const Big r2 = Big(r) * Big(r), cx(center.x), cy(center.y), cz(center.z);
  BigSurface s;
  s.value = [=](const Big& x, const Big& y, const Big& z) {
    const Big dx = x - cx, dy = y - cy, dz = z - cz;
    return dx * dx + dy * dy + dz * dz - r2;
  };
  s.gradient = [=](const Big& x, const Big& y, const Big& z) {
    return std::array<Big, 3>{2 * (x - cx), 2 * (y - cy), 2 * (z - cz)};
  };
  s.name = "sphere(" + std::to_string(r) + ")";
  return s;
}

/// x^2/a^2 + y^2/b^2 + z^2/c^2 - 1 (the library's ellipsoid_surface).
inline BigSurface big_ellipsoid(double a, double b, double c) {
  const Big wa = 1 / (Big(a) * Big(a)), wb = 1 / (Big(b) * Big(b)), wc = 1 / (Big(c) * Big(c));
  BigSurface s;
  s.value = [=](const Big& x, const Big& y, const Big& z) { return wa * x * x + wb * y * y + wc * z * z - 1; };
  s.gradient = [=](const Big& x, const Big& y, const Big& z) {
    return std::array<Big, 3>{2 * wa * x, 2 * wb * y, 2 * wc * z};
  };
  s.name = "ellipsoid(" + std::to_string(a) + ", " + std::to_string(b) + ", " + std::to_string(c) + ")";
  return s;
}

/// (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + y^2) (the library's torus_surface).
inline BigSurface big_torus(double big_r, double small_r) {
  const Big r2 = Big(big_r) * Big(big_r), k = r2 - Big(small_r) * Big(small_r);
  BigSurface s;
  s.value = [=](const Big& x, const Big& y, const Big& z) {
    const Big w = x * x + y * y + z * z + k;
    return w * w - 4 * r2 * (x * x + y * y);
  };
  s.gradient = [=](const Big& x, const Big& y, const Big& z) {
    const Big w = x * x + y * y + z * z + k;
    return std::array<Big, 3>{4 * w * x - 8 * r2 * x, 4 * w * y - 8 * r2 * y, 4 * w * z};
  };
  s.name = "torus(" + std::to_string(big_r) + ", " + std::to_string(small_r) + ")";
  return s;
}

/// A RandomSurface (random_expressions.hpp) in Big, by its own forward differentiation (no library
/// code). `s` must outlive the result.
inline BigSurface big_surface(const RandomSurface& s) {
  BigSurface b;
  const RandomSurface* p = &s;
  b.value = [p](const Big& x, const Big& y, const Big& z) {
    return p->at(std::array<Jet<Big, 0>, 3>{{{x, {}}, {y, {}}, {z, {}}}}).v;
  };
  b.gradient = [p](const Big& x, const Big& y, const Big& z) {
    const Big one(1), zero(0);
    return p->at(std::array<Jet<Big, 3>, 3>{{{x, {one, zero, zero}}, {y, {zero, one, zero}}, {z, {zero, zero, one}}}})
        .d;
  };
  b.name = s.name;
  return b;
}

namespace mesh_checks_detail {

// x as an MPFR interval at the working precision: the sum of the doubles of its expansion (the
// nearest double, then the nearest to the rest, ...), so about 318 bits of x are kept.
inline BigInterval to_big_interval(const Big& x) {
  BigInterval acc(0.0);
  Big rest = x;
  for (int k = 0; k < 6; ++k) {
    const double d = static_cast<double>(rest);
    if (d == 0 || !std::isfinite(d)) break;
    acc = acc + BigInterval(d);
    rest -= Big(d);
  }
  return acc;
}

inline Big big_nan() { return std::numeric_limits<Big>::quiet_NaN(); }

// The middle of an MPFR interval, NaN unless both bounds are finite.
inline Big big_midpoint(const BigInterval& v) {
  if (!mpfr_number_p(v.lo()) || !mpfr_number_p(v.hi())) return big_nan();
  Big m(0);
  mpfr_add(m.backend().data(), v.lo(), v.hi(), MPFR_RNDN);
  return m / 2;
}

inline BigSurface big_from_enclosures(std::shared_ptr<const ImplicitSurface> keep, const ImplicitSurface* s) {
  if (!s->has_big_enclosures())
    throw std::invalid_argument("big_surface: " + s->describe() + " has no MPFR enclosures");
  constexpr int bits = 300;
  BigSurface b;
  b.value = [keep, s](const Big& x, const Big& y, const Big& z) {
    const BigInterval::Precision precision(bits);
    const BigIntervalBox3 box{to_big_interval(x), to_big_interval(y), to_big_interval(z)};
    return big_midpoint(s->value(box));
  };
  b.gradient = [keep, s](const Big& x, const Big& y, const Big& z) {
    const BigInterval::Precision precision(bits);
    const BigIntervalBox3 box{to_big_interval(x), to_big_interval(y), to_big_interval(z)};
    const std::array<BigInterval, 3> g = s->gradient(box);
    return std::array<Big, 3>{big_midpoint(g[0]), big_midpoint(g[1]), big_midpoint(g[2])};
  };
  b.name = s->describe();
  return b;
}

}  // namespace mesh_checks_detail

/// A library surface in Big through its MPFR enclosures (at 300 bits, over the point's box; their
/// midpoints): handy for expression surfaces, but it relies on the library's evaluation, unlike the
/// closed forms above. `s` must outlive the result (the shared_ptr overload keeps it alive).
/// Throws std::invalid_argument unless s.has_big_enclosures().
inline BigSurface big_surface(const ImplicitSurface& s) { return mesh_checks_detail::big_from_enclosures(nullptr, &s); }
inline BigSurface big_surface(std::shared_ptr<const ImplicitSurface> s) {
  const ImplicitSurface* raw = s.get();
  return mesh_checks_detail::big_from_enclosures(std::move(s), raw);
}

/// A point in Big.
struct BigPoint3 {
  Big x, y, z;
};

/// Where the gradient line through a point meets the surface: foot = p + s dir, dir = grad F(p) / |grad F(p)|.
struct GradientFoot {
  bool ok = false;  ///< Newton converged and F changes sign across the foot
  Big s, dir[3];
  BigPoint3 foot;
};

/// Newton's method on phi(s) = F(p + s dir) from s = 0 (at most 100 steps), stopped when a step
/// is below 1e-17 of |s| or 1e-70 of the largest coordinate of p (by quadratic convergence s is then
/// good to about 1e-30 of itself, far beyond a double); accepted when F changes sign between
/// s -+ eta, eta = max(1e-26 |s|, 1e-66 max |p_i|), which proves a root there. Meant for points near
/// the surface (closer than its feature size); from far away Newton may find another root or none
/// (ok = false).
inline GradientFoot gradient_foot(const BigPoint3& p, const BigValueFunction& f, const BigGradientFunction& g) {
  GradientFoot r;
  const std::array<Big, 3> g0 = g(p.x, p.y, p.z);
  const Big len = sqrt(g0[0] * g0[0] + g0[1] * g0[1] + g0[2] * g0[2]);
  if (!(len > 0)) return r;  // also NaN
  for (std::size_t i = 0; i < 3; ++i) r.dir[i] = g0[i] / len;
  const Big pmax = std::max({abs(p.x), abs(p.y), abs(p.z)});
  auto at = [&](const Big& s) { return f(p.x + s * r.dir[0], p.y + s * r.dir[1], p.z + s * r.dir[2]); };
  Big s(0);
  bool converged = false;
  for (int k = 0; k < 100 && !converged; ++k) {
    const Big qx = p.x + s * r.dir[0], qy = p.y + s * r.dir[1], qz = p.z + s * r.dir[2];
    const Big fv = f(qx, qy, qz);
    if (isnan(fv)) return r;
    if (fv == 0) {
      converged = true;
      break;
    }
    Big slope = len;  // at s = 0 the gradient is g0
    if (k > 0) {
      const std::array<Big, 3> gq = g(qx, qy, qz);
      slope = gq[0] * r.dir[0] + gq[1] * r.dir[1] + gq[2] * r.dir[2];
    }
    if (isnan(slope) || slope == 0) return r;
    const Big step = fv / slope;
    s -= step;
    converged = abs(step) <= abs(s) * Big(1e-17) || abs(step) <= pmax * Big(1e-70);
  }
  if (!converged) return r;
  const Big eta = std::max(abs(s) * Big(1e-26), pmax * Big(1e-66));
  if (eta > 0) {
    const Big below = at(s - eta), above = at(s + eta);
    if (!((below <= 0 && above >= 0) || (below >= 0 && above <= 0))) return r;
  }
  r.ok = true;
  r.s = s;
  r.foot = {p.x + s * r.dir[0], p.y + s * r.dir[1], p.z + s * r.dir[2]};
  return r;
}

/// The distance from p to the surface along the gradient line through p (gradient_foot): for a
/// sphere the true distance | |p - c| - r |; elsewhere within O(d^2) of the Euclidean distance d.
/// NaN when gradient_foot fails (a zero gradient at p, no convergence, no sign change).
inline Big vertex_distance_big(const BigPoint3& p, const BigValueFunction& f, const BigGradientFunction& g) {
  const GradientFoot r = gradient_foot(p, f, g);
  return r.ok ? abs(r.s) : mesh_checks_detail::big_nan();
}
inline double vertex_distance(const Point3& p, const BigValueFunction& f, const BigGradientFunction& g) {
  return static_cast<double>(vertex_distance_big({Big(p.x), Big(p.y), Big(p.z)}, f, g));
}
inline double vertex_distance(const Point3& p, const BigSurface& s) { return vertex_distance(p, s.value, s.gradient); }
/// Through the surface's MPFR enclosures (big_surface(s)); throws as big_surface does.
inline double vertex_distance(const Point3& p, const ImplicitSurface& s) { return vertex_distance(p, big_surface(s)); }

/// The largest vertex_distance over sample points of every triangle: for grid n >= 1 the
/// barycentric points (i a + j b + k c) / n with i + j + k = n (the vertices among them), plus the
/// edge midpoints and the centroid when the grid lacks them (n = 6, the default, has both), formed in
/// Big; the samples of a vertex or an edge are measured once, however many triangles share it. A
/// SAMPLED measurement of the "distance from the triangle to the surface" criterion: the true
/// maximum over a triangle may exceed it (for a sphere use max_distance_to_sphere). NaN if some
/// sample fails (a zero gradient, no convergence); 0 for no triangles. *worst_triangle (when given)
/// receives a triangle holding the maximum (or the failed sample). Cost: about 15 us per sample
/// (a torus), some 18 samples per triangle of a closed mesh at n = 6. Throws std::out_of_range for an invalid index,
/// std::invalid_argument for grid < 1.
inline double max_distance_to_surface(const SurfaceMesh& mesh, const BigValueFunction& f, const BigGradientFunction& g,
                                      int grid = 6, std::size_t* worst_triangle = nullptr) {
  mesh_checks_detail::require_valid_indices(mesh);
  if (grid < 1) throw std::invalid_argument("max_distance_to_surface: grid < 1");
  // Barycentric weights (wa, wb, wc) / den of a triangle's interior samples, and (w_lo, w_hi) / den
  // of an edge's (from its lower vertex index, so that both triangles form the same point).
  std::vector<std::array<int, 4>> inner;
  for (int i = 1; i < grid; ++i)
    for (int j = 1; i + j < grid; ++j) inner.push_back({i, j, grid - i - j, grid});
  if (grid % 3 != 0) inner.push_back({1, 1, 1, 3});
  std::vector<std::array<int, 3>> along;
  for (int i = 1; i < grid; ++i) along.push_back({grid - i, i, grid});
  if (grid % 2 != 0) along.push_back({1, 1, 2});

  double best = 0;
  std::size_t where = 0;
  bool failed = false;
  auto consider = [&](const BigPoint3& p, std::size_t t) {
    const double dist = static_cast<double>(vertex_distance_big(p, f, g));
    if (std::isnan(dist)) {
      failed = true;
      best = dist;
      where = t;
    } else if (dist > best) {
      best = dist;
      where = t;
    }
  };
  auto big_of = [](const Point3& p) { return BigPoint3{Big(p.x), Big(p.y), Big(p.z)}; };
  // Vertices, then edges (each with a triangle of its own), then the triangles' interiors.
  const std::size_t nv = mesh.vertices.size();
  std::vector<std::size_t> vertex_triangle(nv, std::numeric_limits<std::size_t>::max());
  std::vector<std::tuple<std::uint32_t, std::uint32_t, std::size_t>> edges;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tv = mesh.triangles[t];
    for (std::size_t i = 0; i < 3; ++i) {
      vertex_triangle[tv[i]] = std::min(vertex_triangle[tv[i]], t);
      const std::uint32_t u = tv[i], w = tv[(i + 1) % 3];
      edges.emplace_back(std::min(u, w), std::max(u, w), t);
    }
  }
  for (std::size_t v = 0; v < nv && !failed; ++v)
    if (vertex_triangle[v] != std::numeric_limits<std::size_t>::max())
      consider(big_of(mesh.vertices[v]), vertex_triangle[v]);
  std::sort(edges.begin(), edges.end());
  for (std::size_t e = 0; e < edges.size() && !failed; ++e) {
    const auto& [lo, hi, t] = edges[e];
    if (e > 0 && std::get<0>(edges[e - 1]) == lo && std::get<1>(edges[e - 1]) == hi) continue;
    const BigPoint3 a = big_of(mesh.vertices[lo]), b = big_of(mesh.vertices[hi]);
    for (std::size_t k = 0; k < along.size() && !failed; ++k) {
      const Big wa(along[k][0]), wb(along[k][1]), den(along[k][2]);
      consider({(wa * a.x + wb * b.x) / den, (wa * a.y + wb * b.y) / den, (wa * a.z + wb * b.z) / den}, t);
    }
  }
  for (std::size_t t = 0; t < mesh.triangles.size() && !failed; ++t) {
    const auto& tv = mesh.triangles[t];
    const BigPoint3 a = big_of(mesh.vertices[tv[0]]), b = big_of(mesh.vertices[tv[1]]),
                    c = big_of(mesh.vertices[tv[2]]);
    for (std::size_t k = 0; k < inner.size() && !failed; ++k) {
      const Big wa(inner[k][0]), wb(inner[k][1]), wc(inner[k][2]), den(inner[k][3]);
      consider({(wa * a.x + wb * b.x + wc * c.x) / den, (wa * a.y + wb * b.y + wc * c.y) / den,
                (wa * a.z + wb * b.z + wc * c.z) / den},
               t);
    }
  }
  if (worst_triangle) *worst_triangle = where;
  return best;
}
inline double max_distance_to_surface(const SurfaceMesh& mesh, const BigSurface& s, int grid = 6,
                                      std::size_t* worst_triangle = nullptr) {
  return max_distance_to_surface(mesh, s.value, s.gradient, grid, worst_triangle);
}

namespace mesh_checks_detail {

inline BigPoint3 big_of(const Point3& p) { return {Big(p.x), Big(p.y), Big(p.z)}; }
inline BigPoint3 minus(const BigPoint3& a, const BigPoint3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline BigPoint3 plus_scaled(const BigPoint3& a, const Big& s, const BigPoint3& v) {
  return {a.x + s * v.x, a.y + s * v.y, a.z + s * v.z};
}
inline Big dot3(const BigPoint3& a, const BigPoint3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }

// The point of segment ab nearest p.
inline BigPoint3 nearest_on_segment(const BigPoint3& p, const BigPoint3& a, const BigPoint3& b) {
  const BigPoint3 ab = minus(b, a);
  const Big l2 = dot3(ab, ab);
  if (l2 == 0) return a;
  const Big t = std::clamp(Big(dot3(minus(p, a), ab) / l2), Big(0), Big(1));
  return plus_scaled(a, t, ab);
}

// The point of triangle abc nearest p, by the Voronoi regions of its vertices and edges (Ericson,
// Real-Time Collision Detection, 5.1.5); a degenerate triangle by its edges.
inline BigPoint3 nearest_on_triangle(const BigPoint3& p, const BigPoint3& a, const BigPoint3& b, const BigPoint3& c) {
  const BigPoint3 ab = minus(b, a), ac = minus(c, a), ap = minus(p, a);
  const Big d1 = dot3(ab, ap), d2 = dot3(ac, ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const BigPoint3 bp = minus(p, b);
  const Big d3 = dot3(ab, bp), d4 = dot3(ac, bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const Big vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return nearest_on_segment(p, a, b);
  const BigPoint3 cp = minus(p, c);
  const Big d5 = dot3(ab, cp), d6 = dot3(ac, cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const Big vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return nearest_on_segment(p, a, c);
  const Big va = d3 * d6 - d5 * d4;
  if (va <= 0 && d4 - d3 >= 0 && d5 - d6 >= 0) return nearest_on_segment(p, b, c);
  const Big sum = va + vb + vc;
  if (!(sum > 0)) {  // collinear vertices: the nearest of the edges' nearest points
    BigPoint3 best = nearest_on_segment(p, a, b);
    for (const BigPoint3& q : {nearest_on_segment(p, b, c), nearest_on_segment(p, a, c)}) {
      const BigPoint3 dq = minus(q, p), db = minus(best, p);
      if (dot3(dq, dq) < dot3(db, db)) best = q;
    }
    return best;
  }
  return plus_scaled(plus_scaled(a, vb / sum, ab), vc / sum, ac);
}

}  // namespace mesh_checks_detail

/// The largest distance from a point of a triangle to the sphere |p - center| = r, over all
/// triangles, computed rather than sampled: over a triangle |p - center| ranges over [dmin, dmax],
/// dmax at a vertex (the distance is convex) and dmin at the triangle's point nearest the center, so
/// the largest | |p - center| - r | is max(|dmin - r|, |dmax - r|). Evaluated in Big (exact up to
/// 267-bit rounding). 0 for no triangles; *worst_triangle (when given) receives where it is.
/// Throws std::out_of_range for an invalid index.
inline double max_distance_to_sphere(const SurfaceMesh& mesh, double r, const Point3& center = {0, 0, 0},
                                     std::size_t* worst_triangle = nullptr) {
  namespace d = mesh_checks_detail;
  d::require_valid_indices(mesh);
  const BigPoint3 o = d::big_of(center);
  const Big radius(r);
  Big best(0);
  std::size_t where = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tv = mesh.triangles[t];
    const BigPoint3 a = d::big_of(mesh.vertices[tv[0]]), b = d::big_of(mesh.vertices[tv[1]]),
                    c = d::big_of(mesh.vertices[tv[2]]);
    Big dmax(0);
    for (const BigPoint3* v : {&a, &b, &c}) {
      const BigPoint3 w = d::minus(*v, o);
      dmax = std::max(dmax, Big(sqrt(d::dot3(w, w))));
    }
    const BigPoint3 w = d::minus(d::nearest_on_triangle(o, a, b, c), o);
    const Big dmin = sqrt(d::dot3(w, w));
    const Big here = std::max(abs(dmin - radius), abs(dmax - radius));
    if (here > best) {
      best = here;
      where = t;
    }
  }
  if (worst_triangle) *worst_triangle = where;
  return static_cast<double>(best);
}

/// normals_agree_with_gradient through a BigSurface: each centroid is projected along the gradient
/// line (gradient_foot; the centroid itself if that fails) and the normal compared with the gradient
/// there, in Big.
inline bool normals_agree_with_gradient(const SurfaceMesh& mesh, const BigSurface& s, std::size_t& disagreeing,
                                        double max_degrees = 90.0) {
  namespace d = mesh_checks_detail;
  d::require_valid_indices(mesh);
  const Big cos_max = max_degrees == 90.0 ? Big(0) : Big(std::cos(max_degrees * std::numbers::pi / 180.0));
  disagreeing = 0;
  for (const auto& tv : mesh.triangles) {
    const BigPoint3 a = d::big_of(mesh.vertices[tv[0]]), b = d::big_of(mesh.vertices[tv[1]]),
                    c = d::big_of(mesh.vertices[tv[2]]);
    const BigPoint3 u = d::minus(b, a), v = d::minus(c, a);
    const BigPoint3 n{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
    const BigPoint3 m{(a.x + b.x + c.x) / 3, (a.y + b.y + c.y) / 3, (a.z + b.z + c.z) / 3};
    const GradientFoot foot = gradient_foot(m, s.value, s.gradient);
    const BigPoint3& p = foot.ok ? foot.foot : m;
    const std::array<Big, 3> g = s.gradient(p.x, p.y, p.z);
    const BigPoint3 gv{g[0], g[1], g[2]};
    const Big ln = sqrt(d::dot3(n, n)), lg = sqrt(d::dot3(gv, gv));
    const bool agree = ln > 0 && lg > 0 && d::dot3(n, gv) > cos_max * ln * lg;
    disagreeing += agree ? std::size_t{0} : std::size_t{1};
  }
  return disagreeing == 0;
}

}  // namespace gq::testing
