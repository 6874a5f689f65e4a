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
#include <numbers>
#include <queue>
#include <string>
#include <unordered_map>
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
  }

  std::size_t triangles() const { return tv_.size() / 3; }
  const Point3& point(std::uint32_t v) const { return pts_[v]; }
  Triangle3 triangle(std::uint32_t t) const { return {pts_[tv_[3 * t]], pts_[tv_[3 * t + 1]], pts_[tv_[3 * t + 2]]}; }
  std::uint32_t version(std::uint32_t t) const { return version_[t]; }
  std::size_t flips = 0;
  std::size_t refused_flips = 0;

  // Flips every edge that is not surface-Delaunay, starting from the corners in `todo`; every
  // triangle changed is appended to `changed`.
  void legalize(std::vector<std::uint32_t>& todo, std::vector<std::uint32_t>& changed) {
    while (!todo.empty()) {
      const std::uint32_t k = todo.back();
      todo.pop_back();
      const std::uint32_t ko = opp_[k];
      const std::uint32_t a = tv_[k], b = tv_[next(k)], c = tv_[prev(k)], d = tv_[ko];
      if (a == d) continue;
      const SurfaceInCircle in = surface_incircle(s_, pts_[a], pts_[b], pts_[c], pts_[d]);
      // Without a certified center (a sliver, whose circle is larger than the surface's features),
      // the intrinsic criterion: the angles facing the edge sum to more than pi.
      if (in.how == InCircleHow::no_center ? !(opposite_angles(a, b, c, d) > std::numbers::pi * (1 + 0x1p-40))
                                           : !in.inside())
        continue;
      if (!flip_keeps_orientation(a, b, c, d)) {
        ++refused_flips;
        continue;
      }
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

  // The triangle whose region, seen along the surface normal at p, holds p, walking from triangle
  // t; with `edge` the corner facing the edge p lies on (none inside). False when the walk does not
  // arrive (a budget of steps) or p is a vertex.
  bool locate(std::uint32_t t, const Point3& p, std::uint32_t& found, std::uint32_t& edge) const {
    const Vector3 g = s_.gradient(p);
    const double len = std::sqrt(dot(g, g));
    if (!(len > 0 && std::isfinite(len))) return false;
    const double scale = std::max({std::fabs(p.x), std::fabs(p.y), std::fabs(p.z), 1e-300}) * 0x1p-20 / len;
    const double q[3] = {p.x + scale * g.x, p.y + scale * g.y, p.z + scale * g.z};  // above p (outward)
    const double pp[3] = {p.x, p.y, p.z};
    // (The predicate is exact and q the same throughout, so an edge's two sides agree: the walk
    // never goes back through the edge it came by.)
    for (std::size_t step = 0; step < 4 * tv_.size() + 16; ++step) {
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
        found = t;
        edge = zeros == 1 ? zero : none;
        return true;
      }
      t = opp_[out] / 3;
    }
    return false;
  }

  // Inserts p in triangle t (edge == none) or on the edge facing corner `edge` of t; the new
  // triangles are appended to `changed`, and the edges to check are legalized.
  void insert(const Point3& p, std::uint32_t t, std::uint32_t edge, std::vector<std::uint32_t>& changed) {
    const auto ip = static_cast<std::uint32_t>(pts_.size());
    pts_.push_back(p);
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
    legalize(todo, changed);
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
  // The angle at a in a b c plus the angle at d in d c b.
  double opposite_angles(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const {
    const auto angle = [&](std::uint32_t p, std::uint32_t q, std::uint32_t r) {
      const Vector3 u = sub(pts_[q], pts_[p]), v = sub(pts_[r], pts_[p]);
      const Vector3 w = cross(u, v);
      return std::atan2(std::sqrt(dot(w, w)), dot(u, v));
    };
    return angle(a, b, c) + angle(d, c, b);
  }
  // (a, b, d) and (d, c, a) both facing outward (their normals along the gradient at their
  // centroids): a flip never folds the mesh.
  bool flip_keeps_orientation(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const {
    const auto outward = [&](std::uint32_t x, std::uint32_t y, std::uint32_t z) {
      const Point3 &p = pts_[x], &q = pts_[y], &r = pts_[z];
      const Vector3 n = cross(sub(q, p), sub(r, p));
      const Point3 m{(p.x + q.x + r.x) / 3, (p.y + q.y + r.y) / 3, (p.z + q.z + r.z) / 3};
      return dot(n, s_.gradient(m)) > 0;
    };
    return outward(a, b, d) && outward(d, c, a);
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

  struct Item {
    double r2;
    std::uint32_t t, version;
    bool operator<(const Item& o) const { return r2 < o.r2 || (r2 == o.r2 && t > o.t); }
  };
  std::priority_queue<Item> queue;
  const auto grade = [&](std::uint32_t t) {
    const Triangle3 tri = mesh.triangle(t);
    const double r2 = circumradius2(tri.a, tri.b, tri.c);
    if (fails(tri, r2)) queue.push({r2, t, mesh.version(t)});
  };
  for (std::uint32_t t = 0; t < mesh.triangles(); ++t) grade(t);

  std::vector<std::uint32_t> changed;
  std::size_t skipped = 0;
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
    const SurfaceCenter c = surface_circumcenter(s, tri);
    if (c.status != CenterStatus::certified && c.status != CenterStatus::several_roots) {
      ++r.no_center;
      ++skipped;
      continue;
    }
    std::uint32_t at = 0, edge = none;
    if (!mesh.locate(item.t, c.point, at, edge)) {
      ++r.not_inserted;
      ++skipped;
      continue;
    }
    r.largest_f = std::max(r.largest_f, c.bound / std::sqrt(item.r2));
    changed.clear();
    mesh.insert(c.point, at, edge, changed);
    ++r.inserted;
    std::sort(changed.begin(), changed.end());
    changed.erase(std::unique(changed.begin(), changed.end()), changed.end());
    for (const std::uint32_t t : changed) grade(t);
  }
  r.flips = mesh.flips;
  r.refused_flips = mesh.refused_flips;
  r.proven_angle = std::asin(std::max(0.0, (1 - r.largest_f) / 2)) * 180 / std::numbers::pi;
  SurfaceMesh out = mesh.output();
  r.smallest_angle = 60.0;
  r.all_pass = true;
  for (std::uint32_t t = 0; t < mesh.triangles(); ++t) {
    const Triangle3 tri = mesh.triangle(t);
    r.smallest_angle = std::min(r.smallest_angle, smallest_angle_degrees(tri.a, tri.b, tri.c));
    if (fails(tri, circumradius2(tri.a, tri.b, tri.c))) r.all_pass = false;
  }
  return out;
}

}  // namespace gq
