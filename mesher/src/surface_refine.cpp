// Algorithm B on a closed implicit surface (see <gq/mesher/surface_refine.hpp>).
//
// The triangulation is a corner table, as the plane's (docs: "Core data structure"): tv[k] is the
// vertex at corner k (triangle k / 3, counterclockwise seen from outside), and opp[k] the corner
// facing k across the edge opposite k, that edge running from tv[next(k)] to tv[prev(k)]. A closed
// surface has no ghost triangles: every corner has an opposite.
//
//            a = tv[k]                          Flip of the edge opposite k (b, c), d = tv[opp[k]]:
//            /  \                               (a, b, c) and (d, c, b) become (a, b, d) and
//   next(k) b----c prev(k)                      (d, c, a), in the same two triangles' slots.
//            \  /
//             d = tv[opp[k]]
#include <gq/mesher/surface_refine.hpp>

#include <gq/kernel/error.hpp>
#include <gq/kernel/number_types.hpp>
#include <gq/predicates.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <queue>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

namespace gq {
namespace {

constexpr std::uint32_t none = 0xffffffffu;
std::uint32_t next(std::uint32_t k) { return k % 3 == 2 ? k - 2 : k + 1; }
std::uint32_t prev(std::uint32_t k) { return k % 3 == 0 ? k + 2 : k - 1; }

Vector3 sub(const Point3& a, const Point3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }

// The smallest angle of a b c (in their plane) below theta, decided exactly: the angle at a is
// below theta (< 90 degrees) iff B . C > 0 and (B . C)^2 > k |B|^2 |C|^2, B = b - a, C = c - a,
// k = cos^2 theta (3/4 for 30 degrees; otherwise cos^2 theta rounded to a double, the bound used).
// Doubles decide when the two sides differ by more than their rounding; else rationals.
bool angle_below(const Point3& a, const Point3& b, const Point3& c, double k) {
  const Vector3 B = sub(b, a), C = sub(c, a);
  const double dot = B.x * C.x + B.y * C.y + B.z * C.z;
  if (dot <= 0) {
    // (B . C <= 0 in doubles may still be a tiny positive value: decide its sign exactly when small.)
    if (dot < -1e-10 * (std::fabs(B.x * C.x) + std::fabs(B.y * C.y) + std::fabs(B.z * C.z))) return false;
  }
  const double lhs = dot * dot, rhs = k * (B.x * B.x + B.y * B.y + B.z * B.z) * (C.x * C.x + C.y * C.y + C.z * C.z);
  if (dot > 0 && std::fabs(lhs - rhs) > 1e-12 * (lhs + rhs)) return lhs > rhs;
  const Rational ax = to_rational(a.x), ay = to_rational(a.y), az = to_rational(a.z);
  const Rational bx = to_rational(b.x) - ax, by = to_rational(b.y) - ay, bz = to_rational(b.z) - az;
  const Rational cx = to_rational(c.x) - ax, cy = to_rational(c.y) - ay, cz = to_rational(c.z) - az;
  const Rational d = bx * cx + by * cy + bz * cz;
  if (d <= 0) return false;
  return d * d > to_rational(k) * (bx * bx + by * by + bz * bz) * (cx * cx + cy * cy + cz * cz);
}

double circumradius2(const Point3& a, const Point3& b, const Point3& c) {
  const Vector3 B = sub(b, a), C = sub(c, a), D = sub(c, b);
  const Vector3 n = cross(B, C);
  const double n2 = dot(n, n);
  return n2 > 0 ? dot(B, B) * dot(C, C) * dot(D, D) / (4 * n2) : std::numeric_limits<double>::infinity();
}

double smallest_angle_degrees(const Point3& a, const Point3& b, const Point3& c) {
  const auto angle = [](const Point3& p, const Point3& q, const Point3& r) {
    const Vector3 u = sub(q, p), v = sub(r, p);
    return std::atan2(std::sqrt(dot(cross(u, v), cross(u, v))), dot(u, v)) * 180 / std::numbers::pi;
  };
  return std::min({angle(a, b, c), angle(b, c, a), angle(c, a, b)});
}

// The surface circumcenter of t; a degenerate t (collinear, decided exactly) has none.
SurfaceCenter center_of(const ImplicitSurface& s, const Triangle3& t) {
  try {
    return surface_circumcenter(s, t);
  } catch (const Error&) {
    return {};
  }
}

// A certified surface point near the midpoint m of t's longest edge u v (facing t's corner k),
// equidistant from u and v up to the rounding of one point: the surface circumcenter of u, v and
// w = m + |uv| / 2 e, with e the unit vector normal to uv and to the surface's normal at m. The
// three are on the circle of radius |uv| / 2 about m (the angle at w is right), so their line of
// centers is the line through m along the surface normal, projected normal to uv.
SurfaceCenter edge_point(const ImplicitSurface& s, const Triangle3& t, std::uint32_t& k) {
  const Point3* p[3] = {&t.a, &t.b, &t.c};
  double longest = -1;
  k = 0;
  for (std::uint32_t i = 0; i < 3; ++i) {
    const Vector3 d = sub(*p[(i + 2) % 3], *p[(i + 1) % 3]);
    if (dot(d, d) > longest) longest = dot(d, d), k = i;
  }
  const Point3 &u = *p[(k + 1) % 3], &v = *p[(k + 2) % 3];
  const Vector3 d = sub(v, u);
  const Point3 m{(u.x + v.x) / 2, (u.y + v.y) / 2, (u.z + v.z) / 2};
  const Vector3 g = s.gradient(m);
  const Vector3 e = cross(g, d);
  const double len = std::sqrt(dot(e, e));
  if (!(len > 0 && std::isfinite(len))) return {};
  const double scale = 0.5 * std::sqrt(longest) / len;
  const Point3 w{m.x + scale * e.x, m.y + scale * e.y, m.z + scale * e.z};
  return center_of(s, {u, v, w});
}

// An edge by its two vertices, either way round.
std::uint64_t edge_key(std::uint32_t u, std::uint32_t v) {
  return u < v ? (std::uint64_t{u} << 32) | v : (std::uint64_t{v} << 32) | u;
}

// The edges one legalization pass removed: a few in a vector (after an insertion), many in a hash
// set (the initial pass).
class EdgeSet {
 public:
  bool contains(std::uint64_t e) const {
    return many_.empty() ? std::find(few_.begin(), few_.end(), e) != few_.end() : many_.count(e) != 0;
  }
  void add(std::uint64_t e) {
    if (many_.empty() && few_.size() < 32) {
      few_.push_back(e);
      return;
    }
    if (many_.empty()) many_.insert(few_.begin(), few_.end());
    many_.insert(e);
  }

 private:
  std::vector<std::uint64_t> few_;
  std::unordered_set<std::uint64_t> many_;
};

// A triangle in a queue, largest first (ties: the lower index), with the version it had when
// queued (stale entries are skipped). size: the squared longest edge (step 1) or circumradius.
struct Item {
  double size;
  std::uint32_t t, version;
  bool operator<(const Item& o) const { return size < o.size || (size == o.size && t > o.t); }
};

class Mesh {
 public:
  Mesh(const ImplicitSurface& s, const SurfaceMesh& m) : s_(s), pts_(m.vertices) {
    const std::size_t nt = m.triangles.size();
    if (nt == 0 || nt > (std::size_t{1} << 30)) throw Error("refine_surface: the initial mesh has no triangles or too many");
    tv_.resize(3 * nt);
    opp_.assign(3 * nt, none);
    std::unordered_map<std::uint64_t, std::uint32_t> edge;  // directed edge (from, to) -> corner facing it
    edge.reserve(3 * nt);
    const auto key = [](std::uint32_t u, std::uint32_t v) { return (std::uint64_t{u} << 32) | v; };
    for (std::size_t t = 0; t < nt; ++t) {
      for (std::size_t i = 0; i < 3; ++i) {
        const std::uint32_t v = m.triangles[t][i];
        if (v >= pts_.size()) throw Error("refine_surface: a triangle of the initial mesh names a vertex that does not exist");
        tv_[3 * t + i] = v;
      }
      if (tv_[3 * t] == tv_[3 * t + 1] || tv_[3 * t + 1] == tv_[3 * t + 2] || tv_[3 * t] == tv_[3 * t + 2])
        throw Error("refine_surface: a triangle of the initial mesh repeats a vertex");
    }
    for (std::uint32_t k = 0; k < 3 * nt; ++k)
      if (!edge.emplace(key(tv_[next(k)], tv_[prev(k)]), k).second)
        throw Error("refine_surface: the initial mesh is not a consistently oriented manifold (an edge is used twice in one direction)");
    for (std::uint32_t k = 0; k < 3 * nt; ++k) {
      const auto it = edge.find(key(tv_[prev(k)], tv_[next(k)]));
      if (it == edge.end()) throw Error("refine_surface: the initial mesh is not closed (an edge has one triangle)");
      opp_[k] = it->second;
    }
    for (const Point3& p : pts_)
      if (!is_finite(p)) throw Error("refine_surface: a vertex of the initial mesh is not finite");
    version_.assign(nt, 0);
    normal_.reserve(pts_.size());
    for (const Point3& p : pts_) normal_.push_back(unit_normal(p));
  }

  // The surface's unit normal at p (grad F / |grad F|; zero where the gradient is zero or not
  // finite). Each vertex keeps its own.
  Vector3 unit_normal(const Point3& p) const {
    const Vector3 g = s_.gradient(p);
    const double len = std::sqrt(dot(g, g));
    return len > 0 && std::isfinite(len) ? Vector3{g.x / len, g.y / len, g.z / len} : Vector3{0, 0, 0};
  }

  // Step 1's condition: the surface's normal varies by less than pi / 2 over triangle t's
  // circumcircle, judged at its vertices and its surface circumcenter, whose normal is nc (in
  // doubles: it chooses between inserting the center and splitting an edge, and either way is
  // safe).
  bool normals_agree(std::uint32_t t, const Vector3& nc) const {
    const Vector3 g[4] = {normal_[tv_[3 * t]], normal_[tv_[3 * t + 1]], normal_[tv_[3 * t + 2]], nc};
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j)
        if (!(dot(g[i], g[j]) > 0)) return false;
    return true;
  }

  std::size_t triangles() const { return tv_.size() / 3; }
  const Point3& point(std::uint32_t v) const { return pts_[v]; }
  Triangle3 triangle(std::uint32_t t) const { return {pts_[tv_[3 * t]], pts_[tv_[3 * t + 1]], pts_[tv_[3 * t + 2]]}; }
  std::uint32_t version(std::uint32_t t) const { return version_[t]; }
  // The surface circumcenter of triangle t (none for a degenerate one), computed once per version
  // of the triangle: the flips test several points against it, and the refinement inserts it.
  const SurfaceCenter& center(std::uint32_t t) {
    if (center_.size() < version_.size()) {
      center_.resize(version_.size());
      center_version_.resize(version_.size(), 0);
    }
    if (center_version_[t] != version_[t] + 1) {
      center_[t] = center_of(s_, triangle(t));
      center_version_[t] = version_[t] + 1;
    }
    return center_[t];
  }
  std::size_t flips = 0;
  std::size_t refused_flips = 0;

  // Flips every edge that is not surface-Delaunay, starting from the corners in `todo`; every
  // triangle changed is appended to `changed`.
  void legalize(std::vector<std::uint32_t>& todo, std::vector<std::uint32_t>& changed) {
    EdgeSet removed;
    while (!todo.empty()) {
      const std::uint32_t k = todo.back();
      todo.pop_back();
      const std::uint32_t ko = opp_[k];
      const std::uint32_t a = tv_[k], b = tv_[next(k)], c = tv_[prev(k)], d = tv_[ko];
      if (a == d || outside_every_center(a, b, c, d)) continue;
      const SurfaceInCircle in = incircle(k / 3, d);
      // Without a certified center (a sliver, whose circle is larger than the surface's features),
      // the intrinsic criterion: the angles facing the edge sum to more than pi.
      if (in.how == InCircleHow::no_center ? !(opposite_angles(a, b, c, d) > std::numbers::pi * (1 + 0x1p-40))
                                           : !in.inside())
        continue;
      // Refused: a flip whose new edge a d exists already (elsewhere round a: possible on a
      // surface, not in the plane), which would make the mesh non-manifold; one that would turn a
      // triangle against the gradient; one that brings back an edge this pass removed (on a crude
      // mesh the surface in-circle test is not symmetric, each triangle having its own center, and
      // flips could cycle round a vertex; in the plane an edge once flipped away never returns).
      if (adjacent(k, d) || !flip_keeps_orientation(a, b, c, d) || removed.contains(edge_key(a, d))) {
        ++refused_flips;
        continue;
      }
      removed.add(edge_key(b, c));
      flip(k);
      changed.push_back(k / 3);
      changed.push_back(ko / 3);
      // (a, b, d) at k's corners and (d, c, a) at ko's: the quadrilateral's four sides, (b, d)
      // opposite k, (d, c) opposite prev(ko), (a, b) opposite prev(k), (c, a) opposite ko.
      todo.push_back(k);
      todo.push_back(prev(ko));
      todo.push_back(prev(k));
      todo.push_back(ko);
    }
  }

  // The initial pass: every edge.
  void make_delaunay() {
    std::vector<std::uint32_t> todo(tv_.size()), changed;
    for (std::uint32_t k = 0; k < tv_.size(); ++k) todo[k] = k;
    legalize(todo, changed);
  }

  // The triangle whose region, seen along the surface normal g at p (unit), holds p, walking from
  // triangle t; with `edge` the corner facing the edge p lies on (none inside). False when the walk does not
  // arrive within max_walk steps (p lies within t's circumcircle, a few triangles away; far from
  // p the side tests, made against p's normal, can send a walk round in circles) or p is a vertex.
  static constexpr std::size_t max_walk = 1024;
  bool locate(std::uint32_t t, const Point3& p, const Vector3& g, std::uint32_t& found, std::uint32_t& edge) const {
    if (!(dot(g, g) > 0)) return false;
    const double scale = std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z), 1e-300}) * 0x1p-20;
    const double q[3] = {p.x + scale * g.x, p.y + scale * g.y, p.z + scale * g.z};  // above p (outward)
    const double pp[3] = {p.x, p.y, p.z};
    // (The predicate is exact and q the same throughout, so an edge's two sides agree: the walk
    // never goes back through the edge it came by.)
    for (std::size_t step = 0; step < max_walk; ++step) {
      std::uint32_t out = none, zero = none;
      int zeros = 0;
      for (std::uint32_t i = 0; i < 3; ++i) {
        const std::uint32_t k = 3 * t + i;
        const Point3 &u = pts_[tv_[next(k)]], &v = pts_[tv_[prev(k)]];
        const double uu[3] = {u.x, u.y, u.z}, vv[3] = {v.x, v.y, v.z};
        const int o = orient3d(uu, vv, pp, q);  // < 0: p on the inner side of the edge u -> v
        if (o > 0 && (out == none || ((step + i) & 1))) out = k;
        if (o == 0) {
          zero = k;
          ++zeros;
        }
      }
      if (out == none) {
        if (zeros >= 2) return false;  // p is a vertex (seen along the normal)
        // The normal line can pierce the surface more than once (a torus's tube): the triangle
        // found must face the way p's normal does and lie near p, within its own size.
        const Point3 &a = pts_[tv_[3 * t]], &b = pts_[tv_[3 * t + 1]], &c = pts_[tv_[3 * t + 2]];
        const Vector3 n = cross(sub(b, a), sub(c, a));
        const double size2 = std::max({dot(sub(b, a), sub(b, a)), dot(sub(c, b), sub(c, b)), dot(sub(a, c), sub(a, c))});
        const double h = dot(sub(p, a), n);
        if (!(dot(n, g) > 0) || h * h > size2 * dot(n, n)) return false;
        found = t;
        edge = zeros == 1 ? zero : none;
        return steepest_face(p, g, found, edge) > min_facing;
      }
      t = opp_[out] / 3;
    }
    return false;
  }

  // The new triangles must face along the surface's normal by at least this cosine (84 degrees),
  // or p is not inserted (the edge is not flipped).
  static constexpr double min_facing = 0.1;

  // How the new triangles of inserting p in t, or on one of its edges, face along p's normal: the
  // smallest cosine between their normals and g. p lies in t seen along g, but above or below it:
  // near an edge, the triangle it makes with that edge stands steep, and p then goes on the edge
  // (four triangles, the neighbour's apex included). Chooses, among the face and the three edges,
  // the shape whose steepest triangle is least steep, and returns that cosine (edge: the corner
  // facing the chosen edge, none for the face).
  double steepest_face(const Point3& p, const Vector3& g, std::uint32_t t, std::uint32_t& edge) const {
    const double glen = std::sqrt(dot(g, g));
    const auto facing = [&](std::uint32_t u, std::uint32_t v) {  // of the triangle (u, v, p)
      const Vector3 n = cross(sub(pts_[v], pts_[u]), sub(p, pts_[u]));
      const double len = std::sqrt(dot(n, n));
      return len > 0 ? dot(n, g) / (len * glen) : -1.0;
    };
    const std::uint32_t a = tv_[3 * t], b = tv_[3 * t + 1], c = tv_[3 * t + 2];
    double best = edge == none ? std::min({facing(a, b), facing(b, c), facing(c, a)}) : -2.0;
    std::uint32_t chosen = none;
    for (std::uint32_t i = 0; i < 3; ++i) {
      const double f = edge_facing(3 * t + i, p, g);
      if (f > best) best = f, chosen = 3 * t + i;
    }
    edge = chosen;
    return best;
  }

  // The same for inserting p on the edge (u, v) facing corner k (apex w; the neighbour's apex x):
  // the triangles (w, u, p), (v, w, p), (x, v, p) and (u, x, p), as insert() makes them. A p on a
  // vertex gives -1 (a triangle without area).
  double edge_facing(std::uint32_t k, const Point3& p, const Vector3& g) const {
    const double glen = std::sqrt(dot(g, g));
    const auto facing = [&](std::uint32_t u, std::uint32_t v) {
      const Vector3 n = cross(sub(pts_[v], pts_[u]), sub(p, pts_[u]));
      const double len = std::sqrt(dot(n, n));
      return len > 0 && glen > 0 ? dot(n, g) / (len * glen) : -1.0;
    };
    const std::uint32_t w = tv_[k], u = tv_[next(k)], v = tv_[prev(k)], x = tv_[opp_[k]];
    return std::min({facing(w, u), facing(v, w), facing(x, v), facing(u, x)});
  }

  // Inserts p (with its unit normal) in triangle t (edge == none) or on the edge facing corner `edge` of t; the new
  // triangles are appended to `changed`, and the edges to check are legalized (unless not asked:
  // step 1's subdivision).
  void insert(const Point3& p, const Vector3& normal, std::uint32_t t, std::uint32_t edge,
              std::vector<std::uint32_t>& changed, bool then_legalize = true) {
    const auto ip = static_cast<std::uint32_t>(pts_.size());
    pts_.push_back(p);
    normal_.push_back(normal);
    std::vector<std::uint32_t> todo;
    if (edge == none) {
      const std::uint32_t k0 = 3 * t, a = tv_[k0], b = tv_[k0 + 1], c = tv_[k0 + 2];
      const std::uint32_t x_bc = opp_[k0], x_ca = opp_[k0 + 1], x_ab = opp_[k0 + 2];
      const auto t1 = static_cast<std::uint32_t>(triangles()), t2 = t1 + 1;
      tv_.resize(tv_.size() + 6);
      opp_.resize(opp_.size() + 6);
      version_.resize(version_.size() + 2, 0);
      set(t, a, b, ip);   // opposite a: (b, p) | opposite b: (p, a) | opposite p: (a, b)
      set(t1, b, c, ip);  // (c, p) | (p, b) | (b, c)
      set(t2, c, a, ip);  // (a, p) | (p, c) | (c, a)
      link(3 * t, 3 * t1 + 1);
      link(3 * t + 1, 3 * t2);
      link(3 * t1, 3 * t2 + 1);
      link(3 * t + 2, x_ab);
      link(3 * t1 + 2, x_bc);
      link(3 * t2 + 2, x_ca);
      changed.insert(changed.end(), {t, t1, t2});
      todo = {3 * t + 2, 3 * t1 + 2, 3 * t2 + 2};
    } else {
      // The edge (b, c) facing corner ke = edge (apex a) and ko (apex d): (a, b, p), (a, p, c),
      // (d, c, p), (d, p, b).
      const std::uint32_t ke = edge, ko = opp_[ke];
      const std::uint32_t a = tv_[ke], b = tv_[next(ke)], c = tv_[prev(ke)], d = tv_[ko];
      const std::uint32_t x_ca = opp_[next(ke)], x_ab = opp_[prev(ke)], x_bd = opp_[next(ko)], x_dc = opp_[prev(ko)];
      const std::uint32_t t0 = ke / 3, t1 = ko / 3;
      const auto t2 = static_cast<std::uint32_t>(triangles()), t3 = t2 + 1;
      tv_.resize(tv_.size() + 6);
      opp_.resize(opp_.size() + 6);
      version_.resize(version_.size() + 2, 0);
      set(t0, a, b, ip);  // opposite a: (b, p) | b: (p, a) | p: (a, b)
      set(t2, a, ip, c);  // a: (p, c) | p: (c, a) | c: (a, p)
      set(t1, d, c, ip);  // d: (c, p) | c: (p, d) | p: (d, c)
      set(t3, d, ip, b);  // d: (p, b) | p: (b, d) | b: (d, p)
      link(3 * t0, 3 * t3);        // (b, p) and (p, b)
      link(3 * t0 + 1, 3 * t2 + 2);  // (p, a) and (a, p)
      link(3 * t2, 3 * t1);        // (p, c) and (c, p)
      link(3 * t1 + 1, 3 * t3 + 2);  // (p, d) and (d, p)
      link(3 * t0 + 2, x_ab);
      link(3 * t2 + 1, x_ca);
      link(3 * t1 + 2, x_dc);
      link(3 * t3 + 1, x_bd);
      changed.insert(changed.end(), {t0, t1, t2, t3});
      todo = {3 * t0 + 2, 3 * t2 + 1, 3 * t1 + 2, 3 * t3 + 1};
    }
    if (then_legalize) legalize(todo, changed);
  }

  SurfaceMesh output() const {
    SurfaceMesh m;
    m.vertices = pts_;
    m.triangles.resize(triangles());
    for (std::size_t t = 0; t < triangles(); ++t) m.triangles[t] = {tv_[3 * t], tv_[3 * t + 1], tv_[3 * t + 2]};
    return m;
  }

 private:
  void set(std::uint32_t t, std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    tv_[3 * t] = a;
    tv_[3 * t + 1] = b;
    tv_[3 * t + 2] = c;
    ++version_[t];
  }
  void link(std::uint32_t k, std::uint32_t ko) {
    opp_[k] = ko;
    opp_[ko] = k;
  }
  // Whether d is outside the sphere about every point of a b c's line of centers within the
  // solver's range (the circumcenter w plus t times the unit normal, |t| <= R): then it is outside
  // the surface circumcircle, wherever the surface center lies in range, and the edge stays
  // without a solve (most edges checked after an insertion). On that line |d - c|^2 - |a - c|^2 is
  // |d - w|^2 - R^2 - 2 t n.(d - a): the test asks its least value over the range to be positive
  // by a margin (1e-6 relative) far above the rounding of w in doubles; triangles with an angle
  // under 1e-4 radians, where w's rounding grows, go to the full test.
  bool outside_every_center(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const {
    const Vector3 B = sub(pts_[b], pts_[a]), C = sub(pts_[c], pts_[a]), D = sub(pts_[d], pts_[a]);
    const Vector3 n = cross(B, C);
    const double n2 = dot(n, n), b2 = dot(B, B), c2 = dot(C, C);
    if (!(n2 > 1e-8 * b2 * c2)) return false;
    const Vector3 u = cross(C, n), v = cross(n, B);
    const double k = 0.5 / n2;
    const Vector3 w{k * (b2 * u.x + c2 * v.x), k * (b2 * u.y + c2 * v.y), k * (b2 * u.z + c2 * v.z)};
    const double r2 = dot(w, w);
    const Vector3 dw = sub(Point3{D.x, D.y, D.z}, Point3{w.x, w.y, w.z});
    const double dw2 = dot(dw, dw);
    const double height = std::fabs(dot(n, D)) / std::sqrt(n2);  // of d over the plane of a b c
    return dw2 - r2 - 2 * std::sqrt(r2) * height > 1e-6 * (dw2 + r2);
  }

  // The surface in-circle test of d against triangle t, with t's center kept.
  SurfaceInCircle incircle(std::uint32_t t, std::uint32_t d) {
    return surface_incircle(s_, triangle(t), center(t), pts_[d]);
  }
  // Whether the vertex at corner k has d as a neighbour: a turn round it, triangle by triangle
  // (the corner of the same vertex in the triangle across the edge from it to tv[next(k)] is
  // prev(opp[prev(k)])).
  bool adjacent(std::uint32_t k, std::uint32_t d) const {
    std::uint32_t j = k;
    for (std::size_t turn = 0; turn < tv_.size(); ++turn) {
      if (tv_[next(j)] == d || tv_[prev(j)] == d) return true;
      j = prev(opp_[prev(j)]);
      if (j == k) return false;
    }
    return false;
  }
  // The angle at a in a b c plus the angle at d in d c b.
  double opposite_angles(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const {
    const auto angle = [&](std::uint32_t p, std::uint32_t q, std::uint32_t r) {
      const Vector3 u = sub(pts_[q], pts_[p]), v = sub(pts_[r], pts_[p]);
      const Vector3 w = cross(u, v);
      return std::atan2(std::sqrt(dot(w, w)), dot(u, v));
    };
    return angle(a, b, c) + angle(d, c, b);
  }
  // (a, b, d) and (d, c, a) both facing outward, along the mean of their vertices' normals by at
  // least min_facing, and not folded onto each other (their normals within pi / 2): a flip never
  // folds the mesh.
  bool flip_keeps_orientation(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const {
    const auto normal = [&](std::uint32_t x, std::uint32_t y, std::uint32_t z) {
      return cross(sub(pts_[y], pts_[x]), sub(pts_[z], pts_[x]));
    };
    const auto outward = [&](std::uint32_t x, std::uint32_t y, std::uint32_t z, const Vector3& n) {
      const Vector3 g = normal_[x] + normal_[y] + normal_[z];
      return dot(n, g) > min_facing * std::sqrt(dot(n, n) * dot(g, g));
    };
    const Vector3 n1 = normal(a, b, d), n2 = normal(d, c, a);
    return dot(n1, n2) > 0 && outward(a, b, d, n1) && outward(d, c, a, n2);
  }
  // The flip of the edge opposite corner k (see the picture at the top).
  void flip(std::uint32_t k) {
    const std::uint32_t ko = opp_[k];
    const std::uint32_t k1 = next(k), k2 = prev(k), o1 = next(ko), o2 = prev(ko);
    const std::uint32_t a = tv_[k], b = tv_[k1], c = tv_[k2], d = tv_[ko];
    const std::uint32_t x_ca = opp_[k1], x_ab = opp_[k2], x_bd = opp_[o1], x_dc = opp_[o2];
    tv_[k] = a, tv_[k1] = b, tv_[k2] = d;
    tv_[ko] = d, tv_[o1] = c, tv_[o2] = a;
    link(k, x_bd);
    link(k1, o1);
    link(k2, x_ab);
    link(ko, x_ca);
    link(o2, x_dc);
    ++version_[k / 3];
    ++version_[ko / 3];
    ++flips;
  }

  const ImplicitSurface& s_;
  std::vector<Point3> pts_;
  std::vector<std::uint32_t> tv_, opp_;
  std::vector<std::uint32_t> version_;
  std::vector<Vector3> normal_;  // per vertex: the surface's unit normal
  std::vector<SurfaceCenter> center_;
  std::vector<std::uint32_t> center_version_;  // version + 1 of the triangle center_ was made for; 0: none
};

}  // namespace

SurfaceMesh refine_surface(const ImplicitSurface& s, const SurfaceMesh& initial, const SurfaceQuality& quality,
                           SurfaceRefineReport* report) {
  if (!(quality.min_angle > 0 && quality.min_angle <= 34))
    throw Error("refine_surface: the angle bound must lie in (0, 34] degrees");
  if (!(quality.max_radius > 0) || !(quality.max_distance > 0))
    throw Error("refine_surface: the size and distance bounds must be positive");
  SurfaceRefineReport local;
  SurfaceRefineReport& r = report != nullptr ? *report : local;
  r = {};
  Mesh mesh(s, initial);
  {
    // Bounds below what the certified solver resolves (its bounds are about 1e-15 of the extent;
    // ten times that, rounded up) would refine without end.
    Box3 b{initial.vertices[0], initial.vertices[0]};
    for (const Point3& p : initial.vertices) {
      b.lo = {std::min(b.lo.x, p.x), std::min(b.lo.y, p.y), std::min(b.lo.z, p.z)};
      b.hi = {std::max(b.hi.x, p.x), std::max(b.hi.y, p.y), std::max(b.hi.z, p.z)};
    }
    const double extent = std::max({b.hi.x - b.lo.x, b.hi.y - b.lo.y, b.hi.z - b.lo.z});
    const double finest = 1e-13 * extent;
    if (quality.max_radius < finest || quality.max_distance < finest) {
      char text[160];
      std::snprintf(text, sizeof text, "a size or distance bound below %.3g (1e-13 of the mesh's extent %.6g)", finest,
                    extent);
      throw Error(std::string("refine_surface: ") + text +
                  " is finer than the certified surface circumcenters resolve; use a larger one");
    }
  }

  // Step 1: split the longest edge of every triangle over whose circumcircle the surface's normal
  // turns by pi / 2 or more (or that has no certified center), largest first, until none is left
  // (or the budget is spent, or no certified edge point is found); no flips meanwhile, as the
  // surface in-circle test means nothing on such triangles. Then flips make it surface-Delaunay.
  {
    std::priority_queue<Item> queue;
    const auto check = [&](std::uint32_t t) {
      const Triangle3 tri = mesh.triangle(t);
      const SurfaceCenter& c = mesh.center(t);
      if ((c.status == CenterStatus::certified || c.status == CenterStatus::several_roots) &&
          mesh.normals_agree(t, mesh.unit_normal(c.point)))
        return;
      const double longest = std::max({dot(sub(tri.b, tri.a), sub(tri.b, tri.a)), dot(sub(tri.c, tri.b), sub(tri.c, tri.b)),
                                       dot(sub(tri.a, tri.c), sub(tri.a, tri.c))});
      queue.push({longest, t, mesh.version(t)});
    };
    double longest_initial = 0;
    for (std::uint32_t t = 0; t < mesh.triangles(); ++t) {
      check(t);
      const Triangle3 tri = mesh.triangle(t);
      longest_initial = std::max({longest_initial, dot(sub(tri.b, tri.a), sub(tri.b, tri.a)),
                                  dot(sub(tri.c, tri.b), sub(tri.c, tri.b)), dot(sub(tri.a, tri.c), sub(tri.a, tri.c))});
    }
    // Twelve halvings of the longest initial edge, or 256 splits per initial triangle: a smooth
    // surface meshed with the right topology needs a few; where more do not help, the start is
    // wrong (edges that cut across the surface's features) or the surface is not smooth.
    const double shortest_split = longest_initial * 0x1p-24;  // (squared lengths)
    const std::size_t most_splits = 256 * mesh.triangles() + 1024;
    std::vector<std::uint32_t> changed;
    std::size_t left = 0;
    while (!queue.empty()) {
      const Item item = queue.top();
      queue.pop();
      if (item.version != mesh.version(item.t)) continue;
      if (item.size < shortest_split || r.step1_splits >= most_splits) {
        ++left;
        continue;
      }
      if (r.inserted >= quality.max_insertions) {
        ++r.budget_left;
        continue;
      }
      if (quality.progress && r.inserted % 1024 == 1023 && !quality.progress(0.0))
        throw Cancelled("refine_surface: cancelled");
      std::uint32_t corner = 0;
      const SurfaceCenter e = edge_point(s, mesh.triangle(item.t), corner);
      // The point must be certified and make four triangles that face the surface's normal (a
      // point that landed on another sheet, or on a vertex, does not); else step 1 cannot mend
      // this triangle.
      const bool certified = e.status == CenterStatus::certified || e.status == CenterStatus::several_roots;
      const Vector3 ne = certified ? mesh.unit_normal(e.point) : Vector3{0, 0, 0};
      if (!certified || !(mesh.edge_facing(3 * item.t + corner, e.point, ne) > Mesh::min_facing)) {
        ++left;
        continue;
      }
      changed.clear();
      mesh.insert(e.point, ne, item.t, 3 * item.t + corner, changed, false);
      ++r.inserted;
      ++r.step1_splits;
      for (const std::uint32_t t : changed) check(t);
    }
    if (left > 0)
      throw Error("refine_surface: the initial mesh is too crude for this surface: after " +
                  std::to_string(r.step1_splits) + " edge splits (step 1), " + std::to_string(left) +
                  " triangles still have the surface's normal turning by 90 degrees or more over their "
                  "circumcircles, or no certified center, and no edge point that mends them (edges that cut "
                  "across the surface's features, or a surface that is not smooth there); start from a finer "
                  "mesh");
  }
  mesh.make_delaunay();
  r.initial_flips = mesh.flips;

  const double k = quality.min_angle == 30.0 ? 0.75 : std::cos(quality.min_angle * std::numbers::pi / 180) *
                                                           std::cos(quality.min_angle * std::numbers::pi / 180);
  const double max_r2 = quality.max_radius * quality.max_radius;
  const auto far_from_surface = [&](const Triangle3& t) {
    if (!std::isfinite(quality.max_distance)) return false;
    const Point3 probes[4] = {{(t.a.x + t.b.x + t.c.x) / 3, (t.a.y + t.b.y + t.c.y) / 3, (t.a.z + t.b.z + t.c.z) / 3},
                              {(t.a.x + t.b.x) / 2, (t.a.y + t.b.y) / 2, (t.a.z + t.b.z) / 2},
                              {(t.b.x + t.c.x) / 2, (t.b.y + t.c.y) / 2, (t.b.z + t.c.z) / 2},
                              {(t.c.x + t.a.x) / 2, (t.c.y + t.a.y) / 2, (t.c.z + t.a.z) / 2}};
    for (const Point3& p : probes) {
      const Vector3 g = s.gradient(p);
      if (std::fabs(s.value(p)) > quality.max_distance * std::sqrt(dot(g, g))) return true;
    }
    return false;
  };
  const auto fails = [&](const Triangle3& t, double r2) {
    return r2 > max_r2 || angle_below(t.a, t.b, t.c, k) || angle_below(t.b, t.c, t.a, k) ||
           angle_below(t.c, t.a, t.b, k) || far_from_surface(t);
  };

  std::priority_queue<Item> queue;
  const auto grade = [&](std::uint32_t t) {
    const Triangle3 tri = mesh.triangle(t);
    const double r2 = circumradius2(tri.a, tri.b, tri.c);
    if (fails(tri, r2)) {
      // Worst shape first: the largest circumradius-to-shortest-edge ratio (the smallest angle).
      const double e2 = std::min({dot(sub(tri.b, tri.a), sub(tri.b, tri.a)), dot(sub(tri.c, tri.b), sub(tri.c, tri.b)),
                                  dot(sub(tri.a, tri.c), sub(tri.a, tri.c))});
      const double key = quality.order == SurfaceOrder::largest_first ? r2 : r2 / e2;
      queue.push({key, t, mesh.version(t)});
    }
  };
  for (std::uint32_t t = 0; t < mesh.triangles(); ++t) grade(t);

  std::vector<std::uint32_t> changed;
  std::size_t skipped = 0;
  // Locates p from triangle t and inserts it (false: not located, a vertex, or the budget spent);
  // the triangles changed are graded again.
  const auto try_insert = [&](std::uint32_t t, const Point3& p, const Vector3& normal) {
    std::uint32_t at = 0, edge = none;
    if (r.inserted >= quality.max_insertions || !mesh.locate(t, p, normal, at, edge)) return false;
    changed.clear();
    mesh.insert(p, normal, at, edge, changed);
    ++r.inserted;
    std::sort(changed.begin(), changed.end());
    changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
    for (const std::uint32_t u : changed) grade(u);
    return true;
  };
  while (!queue.empty()) {
    const Item item = queue.top();
    queue.pop();
    if (item.version != mesh.version(item.t)) continue;
    if (r.inserted >= quality.max_insertions) {
      ++r.budget_left;
      continue;
    }
    if (quality.progress && (r.inserted + skipped) % 1024 == 0 &&
        !quality.progress(static_cast<double>(r.inserted) / static_cast<double>(r.inserted + queue.size() + 1)))
      throw Cancelled("refine_surface: cancelled");
    const Triangle3 tri = mesh.triangle(item.t);
    // Insert the certified center; if there is none, it cannot be placed, or the triangle is still
    // standing after its insertion (a crude start: its circumcircle reaches past where the flips
    // around the center go), split the triangle's longest edge at a certified surface point instead
    // (the paper's step 1 subdivision). Whatever was inserted, a triangle still standing goes back
    // on the queue: its next try finds its center and the edge point taken (vertices), so each
    // triangle costs at most a few tries.
    bool placed = false;
    const SurfaceCenter c = mesh.center(item.t);
    const bool has_center = c.status == CenterStatus::certified || c.status == CenterStatus::several_roots;
    const Vector3 nc = has_center ? mesh.unit_normal(c.point) : Vector3{0, 0, 0};
    if (!has_center) {
      ++r.no_center;
    } else if (!mesh.normals_agree(item.t, nc)) {
      ++r.too_curved;
    } else if (try_insert(item.t, c.point, nc)) {
      placed = true;
      r.largest_f = std::max(r.largest_f, c.bound / std::sqrt(item.size));
    }
    if (mesh.version(item.t) == item.version) {
      std::uint32_t corner = 0;
      const SurfaceCenter e = edge_point(s, tri, corner);
      if (e.status == CenterStatus::certified || e.status == CenterStatus::several_roots) {
        if (try_insert(item.t, e.point, mesh.unit_normal(e.point))) {
          placed = true;
          ++r.edge_splits;
        }
      }
      if (mesh.version(item.t) == item.version && placed) queue.push(item);
    }
    if (!placed) {
      ++r.not_inserted;
      ++skipped;
    }
  }
  r.flips = mesh.flips;
  r.refused_flips = mesh.refused_flips;
  r.proven_angle = std::asin(std::max(0.0, (1 - r.largest_f) / 2)) * 180 / std::numbers::pi;
  SurfaceMesh out = mesh.output();
  r.smallest_angle = 60.0;
  for (std::uint32_t t = 0; t < mesh.triangles(); ++t) {
    const Triangle3 tri = mesh.triangle(t);
    r.smallest_angle = std::min(r.smallest_angle, smallest_angle_degrees(tri.a, tri.b, tri.c));
    if (fails(tri, circumradius2(tri.a, tri.b, tri.c))) ++r.failing;
  }
  r.all_pass = r.failing == 0;
  return out;
}

}  // namespace gq
