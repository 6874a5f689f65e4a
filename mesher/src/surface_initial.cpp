// The initial surface triangulation of Algorithm B (see surface_initial.hpp): marching tetrahedra
// on the Kuhn split of a cube grid, Newton projection onto the surface, and a repair that removes
// the degenerate triangles the projection can make while keeping the mesh a closed 2-manifold.
#include <gq/mesher/surface_initial.hpp>

#include <gq/kernel/error.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace gq {

namespace {

constexpr double epsilon = std::numeric_limits<double>::epsilon();
constexpr int newton_steps = 16;
constexpr int repair_rounds = 8;

[[noreturn]] void fail(const std::string& what) { throw Error("initial_surface_mesh: " + what); }

std::string text(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

std::string text(const Point3& p) {
  std::string s(1, '(');  // (appending, not "(" + ...: g++ 12 warns wrongly on that with -O3)
  s += text(p.x);
  s += ", ";
  s += text(p.y);
  s += ", ";
  s += text(p.z);
  s += ')';
  return s;
}

// ---- The case table -------------------------------------------------------------------------
//
// Cube corners are numbered by bits: bit 0 is +x, bit 1 is +y, bit 2 is +z. The six Kuhn
// tetrahedra are the chains 0 -> (1 << a) -> (1 << a) | (1 << b) -> 7 over the orders (a, b, c) of
// the axes; in a chain each corner's bits contain the previous corner's, so every edge joins a
// corner to one whose bits contain it.

// The surface's polygon in one tetrahedron for one sign pattern: its vertices as the grid edges
// they lie on, each edge given as (negative corner, positive corner), in counterclockwise order seen
// from the positive side.
struct Polygon {
  std::uint8_t size = 0;  // 0, 3 or 4
  std::array<std::array<std::uint8_t, 2>, 4> edge{};
};
using CaseTable = std::array<std::array<Polygon, 16>, 6>;  // [tetrahedron][mask of negative corners]

constexpr std::array<std::array<int, 4>, 6> kuhn_tetrahedra() {
  constexpr int orders[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  std::array<std::array<int, 4>, 6> t{};
  for (int i = 0; i < 6; ++i) {
    const int first = 1 << orders[i][0];
    t[static_cast<std::size_t>(i)] = {0, first, first | (1 << orders[i][1]), 7};
  }
  return t;
}

using Lattice = std::array<int, 3>;
constexpr Lattice lattice(int corner) { return {corner & 1, (corner >> 1) & 1, (corner >> 2) & 1}; }
constexpr Lattice minus(const Lattice& a, const Lattice& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
constexpr Lattice plus(const Lattice& a, const Lattice& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
constexpr Lattice cross_lattice(const Lattice& a, const Lattice& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
constexpr int dot_lattice(const Lattice& a, const Lattice& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Orientation from exact integer geometry. A triangle on the edges from a lone corner L to the
// other three o1, o2, o3 is an image of o1 o2 o3 under positive scalings along rays from L, so its
// normal points away from L exactly when det(o1 - L, o2 - L, o3 - L) > 0. A quadrilateral's normal
// is taken at the edge midpoints (where it is planar) against the direction from the negative
// edge's midpoint to the positive one's; the sign cannot change as the crossings move inside their
// edges, since the polygon never degenerates there.
constexpr CaseTable make_case_table() {
  CaseTable table{};
  const auto tets = kuhn_tetrahedra();
  for (std::size_t t = 0; t < 6; ++t) {
    for (int mask = 1; mask < 15; ++mask) {
      std::array<int, 4> neg{}, pos{};
      int nn = 0, np = 0;
      for (int i = 0; i < 4; ++i) {
        if ((mask >> i) & 1) {
          neg[static_cast<std::size_t>(nn++)] = tets[t][static_cast<std::size_t>(i)];
        } else {
          pos[static_cast<std::size_t>(np++)] = tets[t][static_cast<std::size_t>(i)];
        }
      }
      Polygon poly;
      if (nn == 1 || np == 1) {
        const bool lone_negative = nn == 1;
        const int lone = lone_negative ? neg[0] : pos[0];
        std::array<int, 3> other = lone_negative ? std::array<int, 3>{pos[0], pos[1], pos[2]}
                                                 : std::array<int, 3>{neg[0], neg[1], neg[2]};
        const Lattice l = lattice(lone);
        const int det = dot_lattice(minus(lattice(other[0]), l),
                                    cross_lattice(minus(lattice(other[1]), l), minus(lattice(other[2]), l)));
        // Normals point toward F > 0: away from a lone negative corner, toward a lone positive one.
        if ((det > 0) != lone_negative) std::swap(other[1], other[2]);
        poly.size = 3;
        for (std::size_t i = 0; i < 3; ++i) {
          poly.edge[i] = lone_negative
                             ? std::array<std::uint8_t, 2>{static_cast<std::uint8_t>(lone), static_cast<std::uint8_t>(other[i])}
                             : std::array<std::uint8_t, 2>{static_cast<std::uint8_t>(other[i]), static_cast<std::uint8_t>(lone)};
        }
      } else {
        const auto e = [](int a, int b) { return std::array<std::uint8_t, 2>{static_cast<std::uint8_t>(a), static_cast<std::uint8_t>(b)}; };
        // The cycle n1p1, n1p2, n2p2, n2p1: consecutive crossings share a corner.
        poly.size = 4;
        poly.edge = {e(neg[0], pos[0]), e(neg[0], pos[1]), e(neg[1], pos[1]), e(neg[1], pos[0])};
        const Lattice m1 = plus(lattice(neg[0]), lattice(pos[0]));
        const Lattice m2 = plus(lattice(neg[0]), lattice(pos[1]));
        const Lattice m3 = plus(lattice(neg[1]), lattice(pos[1]));
        const Lattice toward_positive =
            minus(plus(lattice(pos[0]), lattice(pos[1])), plus(lattice(neg[0]), lattice(neg[1])));
        if (dot_lattice(cross_lattice(minus(m2, m1), minus(m3, m1)), toward_positive) < 0) {
          std::swap(poly.edge[1], poly.edge[3]);
        }
      }
      table[t][static_cast<std::size_t>(mask)] = poly;
    }
  }
  return table;
}

constexpr CaseTable case_table = make_case_table();

// ---- Geometry helpers -----------------------------------------------------------------------

double distance(const Point3& a, const Point3& b) { return length(a - b); }

// The smallest altitude of triangle abc (0 for coincident or collinear vertices).
double smallest_altitude(const Point3& a, const Point3& b, const Point3& c) {
  const double longest = std::max({distance(a, b), distance(b, c), distance(c, a)});
  if (!(longest > 0)) return 0.0;
  return length(cross(b - a, c - a)) / longest;
}

// Newton's method along the gradient from `start`, then the certified foot near the point it
// reaches. Returns false (and leaves `out` alone) when it does not reach |F| / |g| <= tol within
// newton_steps, meets a zero or non-finite gradient, or strays farther than max_move from the start.
// A point of the surface within a proven distance of p (about 1e-16 of its coordinates), near p
// along the normal g: the certified surface circumcenter of an equilateral triangle of radius r
// about p in the plane normal to g, whose line of centers runs through p along g. p itself when
// that solve does not certify.
Point3 certified_foot(const ImplicitSurface& s, const Point3& p, const Vector3& g, double r) {
  const Vector3 axis = std::fabs(g.x) <= std::fabs(g.y) && std::fabs(g.x) <= std::fabs(g.z) ? Vector3{1, 0, 0}
                       : std::fabs(g.y) <= std::fabs(g.z)                               ? Vector3{0, 1, 0}
                                                                                         : Vector3{0, 0, 1};
  Vector3 e1 = cross(g, axis);
  e1 = (1 / length(e1)) * e1;
  Vector3 e2 = cross(g, e1);
  e2 = (1 / length(e2)) * e2;
  const double h = 0.8660254037844386;  // sqrt(3) / 2
  const Triangle3 t{p + r * e1, p + (-0.5 * r) * e1 + (h * r) * e2, p + (-0.5 * r) * e1 + (-h * r) * e2};
  try {
    const SurfaceCenter c = surface_circumcenter(s, t);
    if (c.status == CenterStatus::certified && distance(c.point, p) <= r) return c.point;
  } catch (const Error&) {
  }
  return p;
}

bool project(const ImplicitSurface& s, const Point3& start, double max_move, double tol, Point3& out) {
  Point3 p = start;
  for (int step = 0; step < newton_steps; ++step) {
    const double f = s.value(p);
    const Vector3 g = s.gradient(p);
    const double norm = length(g);
    if (!std::isfinite(f) || !std::isfinite(norm) || !(norm > 0)) return false;
    if (std::fabs(f) / norm <= tol) {
      out = certified_foot(s, p, g, std::max(0x1p-12 * max_move, 0x1p10 * tol));
      return true;
    }
    p = p + (-(f / norm) / norm) * g;
    if (!is_finite(p) || distance(p, start) > max_move) return false;
  }
  return false;
}

// ---- Marching tetrahedra --------------------------------------------------------------------

// Where a vertex came from: its grid edge (negative end a, positive end b) and the crossing
// parameter t of the linear interpolant (the crossing point is a + t (b - a)).
struct Crossing {
  Point3 a, b;
  double t = 0.0;
};

struct Grid {
  std::array<double, 3> origin{};
  std::array<std::uint32_t, 3> n{};  // cubes per axis
  double cell = 0.0;

  Point3 point(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
    return {origin[0] + static_cast<double>(i) * cell, origin[1] + static_cast<double>(j) * cell,
            origin[2] + static_cast<double>(k) * cell};
  }
  std::uint64_t index(std::uint32_t i, std::uint32_t j, std::uint32_t k) const {
    return (static_cast<std::uint64_t>(k) * (n[1] + 1ULL) + j) * (n[0] + 1ULL) + i;
  }
};

Grid make_grid(const Box3& bounds, double cell) {
  if (!(std::isfinite(cell) && cell > 0)) fail("the cell size must be positive and finite (got " + text(cell) + ")");
  if (!is_finite(bounds.lo) || !is_finite(bounds.hi) || bounds.empty()) {
    fail("the box " + text(bounds.lo) + " to " + text(bounds.hi) + " is empty or not finite");
  }
  const std::array<double, 3> lo{bounds.lo.x, bounds.lo.y, bounds.lo.z}, hi{bounds.hi.x, bounds.hi.y, bounds.hi.z};
  Grid g;
  g.cell = cell;
  std::array<double, 3> count{};
  for (std::size_t a = 0; a < 3; ++a) {
    const double extent = hi[a] - lo[a];
    if (!(extent > 0) || !std::isfinite(extent)) {
      fail("the box " + text(bounds.lo) + " to " + text(bounds.hi) + " is flat or too large");
    }
    count[a] = std::max(1.0, std::ceil(extent / cell));
    if (count[a] * cell < extent) count[a] += 1;  // (extent / cell rounded down onto an integer)
  }
  const double cells = count[0] * count[1] * count[2];
  if (!(cells <= max_initial_surface_cells)) {
    fail("the grid would have " + text(cells) + " cells (" + text(count[0]) + " x " + text(count[1]) + " x " +
         text(count[2]) + "), more than the limit of 2^24 = 16777216; use a larger cell");
  }
  for (std::size_t a = 0; a < 3; ++a) {
    g.n[a] = static_cast<std::uint32_t>(count[a]);
    g.origin[a] = lo[a] + (hi[a] - lo[a] - count[a] * cell) / 2;
    if (!std::isfinite(g.origin[a]) || !std::isfinite(g.origin[a] + count[a] * cell)) {
      fail("the grid over the box " + text(bounds.lo) + " to " + text(bounds.hi) + " is not finite");
    }
  }
  return g;
}

// The marching-tetrahedra mesh before projection: vertices with their crossings, triangles.
struct RawMesh {
  std::vector<Crossing> crossing;
  std::vector<Point3> point;  // the crossing points
  std::vector<std::array<std::uint32_t, 3>> triangles;
};

RawMesh march(const ImplicitSurface& s, const Grid& g) {
  const std::uint32_t nx = g.n[0], ny = g.n[1], nz = g.n[2];
  const std::size_t row = nx + std::size_t{1};
  const std::size_t layer_size = row * (ny + std::size_t{1});
  std::vector<double> below(layer_size), above(layer_size);

  bool any_negative = false, any_positive = false;
  bool boundary_negative = false, boundary_positive = false;
  Point3 where_negative{}, where_positive{};

  const auto sample = [&](std::uint32_t k, std::vector<double>& out) {
    for (std::uint32_t j = 0; j <= ny; ++j) {
      for (std::uint32_t i = 0; i <= nx; ++i) {
        const Point3 p = g.point(i, j, k);
        double f = s.value(p);
        if (!std::isfinite(f)) fail("F is not finite at the grid corner " + text(p) + " (" + s.describe() + ")");
        // Step 2's snap: a corner nearer the surface than a fraction of a cell (by F's linear
        // model) counts as on it, so that the crossings next to it merge into one vertex there.
        if (f != 0) {
          const Vector3 gr = s.gradient(p);
          if (std::fabs(f) < initial_surface_snap * g.cell * std::sqrt(dot(gr, gr))) f = 0;
        }
        out[j * row + i] = f;
        const bool negative = f < 0;
        (negative ? any_negative : any_positive) = true;
        if (i == 0 || i == nx || j == 0 || j == ny || k == 0 || k == nz) {
          if (negative && !boundary_negative) {
            boundary_negative = true;
            where_negative = p;
          } else if (!negative && !boundary_positive) {
            boundary_positive = true;
            where_positive = p;
          }
        }
      }
    }
  };

  RawMesh m;
  std::unordered_map<std::uint64_t, std::uint32_t> vertex_of_edge;
  // The vertex on the grid edge from corner cn to corner cp of cube (i, j, k), made on first use.
  const auto vertex = [&](std::uint32_t i, std::uint32_t j, std::uint32_t k, int cn, int cp, double fn,
                          double fp) -> std::uint32_t {
    const int low = cn & cp, high = cn | cp;  // one corner's bits contain the other's
    const auto bit = [](int c, int b) { return static_cast<std::uint32_t>((c >> b) & 1); };
    const std::uint64_t key =
        g.index(i + bit(low, 0), j + bit(low, 1), k + bit(low, 2)) * 8 + static_cast<std::uint64_t>(high ^ low);
    const auto [it, inserted] = vertex_of_edge.try_emplace(key, static_cast<std::uint32_t>(m.point.size()));
    if (inserted) {
      Crossing c;
      c.a = g.point(i + bit(cn, 0), j + bit(cn, 1), k + bit(cn, 2));
      c.b = g.point(i + bit(cp, 0), j + bit(cp, 1), k + bit(cp, 2));
      c.t = fn / (fn - fp);  // in (0, 1]: fn < 0 <= fp
      m.point.push_back(c.a + c.t * (c.b - c.a));
      m.crossing.push_back(c);
    }
    return it->second;
  };

  sample(0, below);
  for (std::uint32_t k = 0; k < nz; ++k) {
    sample(k + 1, above);
    for (std::uint32_t j = 0; j < ny; ++j) {
      for (std::uint32_t i = 0; i < nx; ++i) {
        std::array<double, 8> f{};
        int negatives = 0;
        for (int c = 0; c < 8; ++c) {
          const std::size_t at = (j + static_cast<std::size_t>((c >> 1) & 1)) * row + i + static_cast<std::size_t>(c & 1);
          f[static_cast<std::size_t>(c)] = ((c >> 2) & 1) ? above[at] : below[at];
          negatives |= (f[static_cast<std::size_t>(c)] < 0 ? 1 : 0) << c;
        }
        if (negatives == 0 || negatives == 0xff) continue;
        static constexpr auto tets = kuhn_tetrahedra();
        for (std::size_t t = 0; t < 6; ++t) {
          int mask = 0;
          for (std::size_t v = 0; v < 4; ++v) mask |= ((negatives >> tets[t][v]) & 1) << v;
          const Polygon& poly = case_table[t][static_cast<std::size_t>(mask)];
          if (poly.size == 0) continue;
          std::array<std::uint32_t, 4> q{};
          for (std::size_t v = 0; v < poly.size; ++v) {
            const int cn = poly.edge[v][0], cp = poly.edge[v][1];
            q[v] = vertex(i, j, k, cn, cp, f[static_cast<std::size_t>(cn)], f[static_cast<std::size_t>(cp)]);
          }
          if (poly.size == 3) {
            m.triangles.push_back({q[0], q[1], q[2]});
          } else if (distance(m.point[q[0]], m.point[q[2]]) <= distance(m.point[q[1]], m.point[q[3]])) {
            m.triangles.push_back({q[0], q[1], q[2]});
            m.triangles.push_back({q[0], q[2], q[3]});
          } else {
            m.triangles.push_back({q[1], q[2], q[3]});
            m.triangles.push_back({q[1], q[3], q[0]});
          }
        }
      }
    }
    std::swap(below, above);
  }

  if (!any_negative || !any_positive) {
    fail("no surface found: F " + std::string(any_negative ? "< 0" : ">= 0") + " at all grid corners (" +
         s.describe() + "; a surface smaller than a cell can be missed)");
  }
  if (boundary_negative && boundary_positive) {
    fail("the surface is not inside the box: F changes sign on the grid's boundary (F < 0 at " +
         text(where_negative) + ", F >= 0 at " + text(where_positive) + ")");
  }
  return m;
}

// ---- The repair -----------------------------------------------------------------------------

// Edge collapses and flips on a closed oriented manifold mesh, with the triangles around each
// vertex kept in a list (the meshes are small next to the grid, and repairs are rare).
class Repair {
 public:
  Repair(std::vector<Point3> position, std::vector<std::uint8_t> level, const std::vector<Crossing>& crossing,
         std::vector<std::array<std::uint32_t, 3>> triangles, double tol)
      : pos_(std::move(position)),
        level_(std::move(level)),
        crossing_(crossing),
        tri_(std::move(triangles)),
        tri_alive_(tri_.size(), 1),
        vertex_alive_(pos_.size(), 1),
        star_(pos_.size()),
        tol_(tol),
        live_vertices_(pos_.size()) {
    for (std::uint32_t t = 0; t < tri_.size(); ++t) {
      for (const std::uint32_t v : tri_[t]) star_[v].push_back(t);
    }
  }

  void run() {
    for (int round = 0; round < repair_rounds; ++round) {
      // Each collapse removes two triangles and each flip one degenerate triangle, so this ends.
      for (bool progress = true; progress;) {
        progress = false;
        for (std::uint32_t t = 0; t < tri_.size(); ++t) {
          if (tri_alive_[t] && degenerate(t) && fix(t)) progress = true;
        }
      }
      // What could not be fixed: move the vertices concerned back toward their grid edges.
      bool moved = false;
      for (std::uint32_t t = 0; t < tri_.size(); ++t) {
        if (!tri_alive_[t] || !degenerate(t)) continue;
        const auto [u, v] = shortest_edge(t);
        if (distance(pos_[u], pos_[v]) <= tol_) {
          moved |= retreat(u);
          moved |= retreat(v);
        } else {
          moved |= retreat(apex(t));
        }
      }
      if (!moved) break;
    }
    for (std::uint32_t t = 0; t < tri_.size(); ++t) {
      if (tri_alive_[t] && degenerate(t)) ++degenerate_;
    }
  }

  const std::vector<Point3>& positions() const { return pos_; }
  const std::vector<std::uint8_t>& levels() const { return level_; }
  const std::vector<std::array<std::uint32_t, 3>>& triangles() const { return tri_; }
  bool triangle_alive(std::uint32_t t) const { return tri_alive_[t] != 0; }
  bool vertex_alive(std::uint32_t v) const { return vertex_alive_[v] != 0; }
  std::size_t collapsed() const { return collapsed_; }
  std::size_t flipped() const { return flipped_; }
  std::size_t degenerate_left() const { return degenerate_; }

 private:
  bool degenerate(std::uint32_t t) const {
    const auto& v = tri_[t];
    return smallest_altitude(pos_[v[0]], pos_[v[1]], pos_[v[2]]) <= tol_;
  }

  std::pair<std::uint32_t, std::uint32_t> shortest_edge(std::uint32_t t) const {
    const auto& v = tri_[t];
    std::size_t best = 0;
    double best_length = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < 3; ++i) {
      const double d = distance(pos_[v[i]], pos_[v[(i + 1) % 3]]);
      if (d < best_length) {
        best_length = d;
        best = i;
      }
    }
    return {v[best], v[(best + 1) % 3]};
  }

  // The corner opposite the longest edge.
  std::uint32_t apex(std::uint32_t t) const {
    const auto& v = tri_[t];
    std::size_t best = 0;
    double best_length = -1;
    for (std::size_t i = 0; i < 3; ++i) {
      const double d = distance(pos_[v[(i + 1) % 3]], pos_[v[(i + 2) % 3]]);
      if (d > best_length) {
        best_length = d;
        best = i;
      }
    }
    return v[best];
  }

  bool fix(std::uint32_t t) {
    const auto [u, v] = shortest_edge(t);
    if (distance(pos_[u], pos_[v]) <= tol_) {
      if (!collapse(u, v)) return false;
      ++collapsed_;
      return true;
    }
    if (!flip_longest(t)) return false;
    ++flipped_;
    return true;
  }

  static bool has(const std::array<std::uint32_t, 3>& t, std::uint32_t v) { return t[0] == v || t[1] == v || t[2] == v; }

  std::vector<std::uint32_t> neighbours(std::uint32_t u) const {
    std::vector<std::uint32_t> n;
    for (const std::uint32_t t : star_[u]) {
      for (const std::uint32_t w : tri_[t]) {
        if (w != u) n.push_back(w);
      }
    }
    std::sort(n.begin(), n.end());
    n.erase(std::unique(n.begin(), n.end()), n.end());
    return n;
  }

  void unlink(std::uint32_t v, std::uint32_t t) {
    auto& s = star_[v];
    s.erase(std::find(s.begin(), s.end(), t));
  }

  // Merges u and v if the link condition holds: the vertices adjacent to both are exactly the
  // third corners of the two triangles on edge uv (anything else would pinch the surface).
  bool collapse(std::uint32_t u, std::uint32_t v) {
    if (live_vertices_ <= 4) return false;
    std::vector<std::uint32_t> shared;
    for (const std::uint32_t t : star_[u]) {
      if (has(tri_[t], v)) shared.push_back(t);
    }
    if (shared.size() != 2) return false;
    std::array<std::uint32_t, 2> third{};
    for (std::size_t i = 0; i < 2; ++i) {
      for (const std::uint32_t w : tri_[shared[i]]) {
        if (w != u && w != v) third[i] = w;
      }
    }
    if (third[0] == third[1]) return false;
    std::sort(third.begin(), third.end());
    const auto nu = neighbours(u), nv = neighbours(v);
    std::vector<std::uint32_t> common;
    std::set_intersection(nu.begin(), nu.end(), nv.begin(), nv.end(), std::back_inserter(common));
    if (common.size() != 2 || common[0] != third[0] || common[1] != third[1]) return false;

    // Keep the vertex nearer the surface (projected before moved back), else the lower index.
    std::uint32_t keep = u, gone = v;
    if (level_[v] < level_[u] || (level_[v] == level_[u] && v < u)) std::swap(keep, gone);
    for (const std::uint32_t t : shared) {
      tri_alive_[t] = 0;
      for (const std::uint32_t w : tri_[t]) unlink(w, t);
    }
    for (const std::uint32_t t : star_[gone]) {
      for (std::uint32_t& w : tri_[t]) {
        if (w == gone) w = keep;
      }
      star_[keep].push_back(t);
    }
    star_[gone].clear();
    vertex_alive_[gone] = 0;
    --live_vertices_;
    return true;
  }

  // Flips the longest edge ab of t = (a, b, c), its neighbour being (b, a, d), to cd, if cd is not
  // an edge yet and both new triangles are proper.
  bool flip_longest(std::uint32_t t) {
    const std::uint32_t c = apex(t);
    const auto& tv = tri_[t];
    const std::size_t ic = static_cast<std::size_t>(std::find(tv.begin(), tv.end(), c) - tv.begin());
    const std::uint32_t a = tv[(ic + 1) % 3], b = tv[(ic + 2) % 3];
    std::uint32_t t2 = 0, d = 0;
    bool found = false;
    for (const std::uint32_t s : star_[a]) {
      const auto& sv = tri_[s];
      for (std::size_t i = 0; i < 3; ++i) {
        if (sv[i] == b && sv[(i + 1) % 3] == a) {
          t2 = s;
          d = sv[(i + 2) % 3];
          found = true;
        }
      }
    }
    if (!found || d == c) return false;
    const auto nc = neighbours(c);
    if (std::binary_search(nc.begin(), nc.end(), d)) return false;
    if (smallest_altitude(pos_[c], pos_[a], pos_[d]) <= tol_ || smallest_altitude(pos_[d], pos_[b], pos_[c]) <= tol_) {
      return false;
    }
    tri_[t] = {c, a, d};
    tri_[t2] = {d, b, c};
    unlink(b, t);
    unlink(a, t2);
    star_[d].push_back(t);
    star_[c].push_back(t2);
    return true;
  }

  // Moves v one step back toward its grid edge: from the surface to the crossing point, from there
  // to the crossing pulled 1/64 of the edge away from the edge's ends. False if already there.
  bool retreat(std::uint32_t v) {
    const Crossing& c = crossing_[v];
    if (level_[v] == 0) {
      level_[v] = 1;
      pos_[v] = c.a + c.t * (c.b - c.a);
      return true;
    }
    if (level_[v] == 1) {
      level_[v] = 2;
      const double t = std::clamp(c.t, 1.0 / 64, 63.0 / 64);
      pos_[v] = c.a + t * (c.b - c.a);
      return true;
    }
    return false;
  }

  std::vector<Point3> pos_;
  std::vector<std::uint8_t> level_;  // 0 on the surface, 1 the crossing point, 2 the pulled-in crossing
  const std::vector<Crossing>& crossing_;
  std::vector<std::array<std::uint32_t, 3>> tri_;
  std::vector<std::uint8_t> tri_alive_, vertex_alive_;
  std::vector<std::vector<std::uint32_t>> star_;
  double tol_;
  std::size_t live_vertices_;
  std::size_t collapsed_ = 0, flipped_ = 0, degenerate_ = 0;
};

// The promise of the header, checked: every directed edge once and its reverse once, no repeated
// vertex, the triangles around each vertex one cycle. Throws gq::Error (an internal error) if not.
void check_closed_manifold(const SurfaceMesh& m) {
  struct Corner {
    std::uint32_t vertex, from, to;  // in the triangle (vertex, from, to)
  };
  std::vector<Corner> corners;
  corners.reserve(3 * m.triangles.size());
  for (const auto& t : m.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) fail("internal error: a triangle with a repeated vertex");
    for (std::size_t i = 0; i < 3; ++i) corners.push_back({t[i], t[(i + 1) % 3], t[(i + 2) % 3]});
  }
  const auto before = [](const Corner& x, const Corner& y) {
    return x.vertex != y.vertex ? x.vertex < y.vertex : x.from < y.from;
  };
  std::sort(corners.begin(), corners.end(), before);
  std::vector<std::uint8_t> seen(m.vertices.size(), 0);
  for (std::size_t lo = 0; lo < corners.size();) {
    std::size_t hi = lo;
    while (hi < corners.size() && corners[hi].vertex == corners[lo].vertex) ++hi;
    // Around one vertex: the edges from -> to must form a single cycle.
    const auto find_from = [&](std::uint32_t from) -> std::size_t {
      const Corner key{corners[lo].vertex, from, 0};
      const auto it = std::lower_bound(corners.begin() + static_cast<std::ptrdiff_t>(lo),
                                       corners.begin() + static_cast<std::ptrdiff_t>(hi), key, before);
      if (it == corners.begin() + static_cast<std::ptrdiff_t>(hi) || it->from != from) return hi;
      return static_cast<std::size_t>(it - corners.begin());
    };
    for (std::size_t i = lo + 1; i < hi; ++i) {
      if (corners[i].from == corners[i - 1].from) fail("internal error: an edge used twice in one direction");
    }
    std::size_t steps = 0;
    std::uint32_t at = corners[lo].from;
    do {
      const std::size_t c = find_from(at);
      if (c == hi) fail("internal error: the mesh is not closed");
      at = corners[c].to;
      ++steps;
    } while (at != corners[lo].from && steps <= hi - lo);
    if (steps != hi - lo) fail("internal error: the mesh is not a manifold at a vertex");
    seen[corners[lo].vertex] = 1;
    lo = hi;
  }
  if (std::find(seen.begin(), seen.end(), 0) != seen.end()) fail("internal error: a vertex in no triangle");
}

}  // namespace

SurfaceMesh initial_surface_mesh(const ImplicitSurface& s, const Box3& bounds, double cell, InitialSurfaceReport* report) {
  const Grid g = make_grid(bounds, cell);
  RawMesh raw = march(s, g);

  // Rounding level for Newton's stopping rule, and the repair's tolerance.
  double scale = 0.0;
  for (std::size_t a = 0; a < 3; ++a) {
    const double far = g.origin[a] + static_cast<double>(g.n[a]) * cell;
    scale = std::max({scale, std::fabs(g.origin[a]), std::fabs(far), far - g.origin[a]});
  }
  const double newton_tol = 64 * epsilon * scale;
  const double repair_tol = std::max(std::ldexp(cell, -30), 256 * epsilon * scale);

  std::vector<Point3> position(raw.point.size());
  std::vector<std::uint8_t> level(raw.point.size(), 0);
  for (std::size_t v = 0; v < raw.point.size(); ++v) {
    if (!project(s, raw.point[v], cell, newton_tol, position[v])) {
      position[v] = raw.point[v];
      level[v] = 1;
    }
  }

  Repair repair(std::move(position), std::move(level), raw.crossing, std::move(raw.triangles), repair_tol);
  repair.run();

  SurfaceMesh out;
  InitialSurfaceReport r;
  r.cells = g.n;
  r.grid.lo = g.point(0, 0, 0);
  r.grid.hi = g.point(g.n[0], g.n[1], g.n[2]);
  r.crossings = raw.point.size();
  r.collapsed = repair.collapsed();
  r.flipped = repair.flipped();
  r.degenerate = repair.degenerate_left();
  constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> renumber(raw.point.size(), none);
  for (std::uint32_t v = 0; v < raw.point.size(); ++v) {
    if (!repair.vertex_alive(v)) continue;
    renumber[v] = static_cast<std::uint32_t>(out.vertices.size());
    if (repair.levels()[v] != 0) r.kept.push_back(renumber[v]);
    out.vertices.push_back(repair.positions()[v]);
  }
  const auto& tris = repair.triangles();
  for (std::uint32_t t = 0; t < tris.size(); ++t) {
    if (!repair.triangle_alive(t)) continue;
    out.triangles.push_back({renumber[tris[t][0]], renumber[tris[t][1]], renumber[tris[t][2]]});
  }
  check_closed_manifold(out);
  if (report != nullptr) *report = std::move(r);
  return out;
}

}  // namespace gq
