// gq_bench_surface_mesh: gqmesh's curved-surface mesher (Chew's Algorithm B: marching tetrahedra,
// then refine_surface) side by side with CGAL's Surface_mesher, measured in the same run on the
// same implicit surfaces with the same criteria.
//
//   gq_bench_surface_mesh [--reps R] [--case NAME] [--quick] [--distance h10|inf] [--size H] [--cell C]
//                         [--budget N] [--cgal-error E] [--time-limit S] [--impl gq|cgal]
//
// Surfaces (both sides evaluate the same F, see surface_mesh_cgal.hpp):
//   sphere  the unit sphere, gq::sphere_surface(1)                                chi 2
//   torus   R = 1, r = 0.3 around the z axis, gq::torus_surface(1, 0.3)           chi 0
//   genus2  (x (x-1)^2 (x-2) + y^2)^2 + z^2 = 0.03, gq::expression_surface(...)   chi -2
//           (inside x in [-0.075, 2.075], |y| <= 0.651, |z| <= 0.174; two holes around x = 0.5
//           and 1.5, |y| < 0.12)
// Cases: each surface at two size bounds H, chosen so that both meshers give about 10k and about
// 200k triangles ("sphere/10k", ..., "genus2/200k"); --quick runs the 10k ones only. Both meshers
// get the smallest angle 30 degrees, the size bound H and the distance bound D = H / 10
// (--distance inf: none; CGAL's distance bound 0 switches its criterion off).
//
// gqmesh: gq::initial_surface_mesh(surface, box, cell) (marching tetrahedra on cubes of side
// `cell`: 0.5 for the sphere, 0.14 for the torus, 0.1 for genus2, coarse but enough for the right
// topology; --cell overrides; not 0.15 for the torus: that puts grid planes at z = +-0.3, tangent
// to it, a special case kept out of the timing), then gq::refine_surface(surface, initial,
// SurfaceQuality{30, H, D, budget}); "init ms" and "refine ms" are the two, "total ms" both.
// SurfaceQuality::max_radius bounds the triangles' circumradii, max_distance the distance
// |F| / |grad F| at their centroids and edge midpoints. The insertion budget is 10 x the case's
// nominal triangle count (about 20 x the vertex count; --budget overrides it). A run also stops
// (gq::Cancelled, from the progress callback) after --time-limit seconds of CPU time in
// refine_surface (default 45), and is then reported as cancelled; as the callback is only called
// between insertions, each run is in a child process of its own, killed after 1.5 x that + 10 s of
// wall time (then the table says in which phase, and when the callback was last called).
// CGAL: see surface_mesh_cgal.cpp. Surface_mesh_default_criteria_3(30, H, D) bounds the radii of
// the surface Delaunay balls (at least the circumradii) and the distance from a facet's
// circumcenter to its ball's center; Implicit_surface_3's error bound is --cgal-error (default
// 1e-6, relative to the bounding sphere's radius). CGAL's default, 1e-3, puts the vertices up to
// 1e-3 of the radius off the surface, more than the finer distance bounds here, and CGAL then
// refines further (sphere/200k: 5% more triangles and 1.4 x the time).
//
// Time: the thread's CPU time (CLOCK_THREAD_CPUTIME_ID; both meshers run on one thread), the
// minimum over R repetitions (default 3), gqmesh and CGAL alternating, each run in a fresh child
// process (fork). "us/tri" is that time over the triangles of the mesher's own output, "gq/CGAL"
// the ratio of the two (the target: at most 0.2). A run that fails is not repeated.
//
// Quality, measured on the first repetition (untimed), the same way for both outputs and
// independently of either mesher:
//   angles       each triangle's smallest angle in space (long double atan2 of |u x v| and u . v):
//                the smallest over the mesh, the mean over the triangles, the count below 30
//   size         the largest circumradius, over H
//   distance     the distance to the exact surface (the F of the double constants), in long double:
//                exact formulas for the sphere and the torus; for genus2 the foot point by Newton
//                steps along the gradient and tangential corrections until p - q is normal to the
//                surface at q. "vertex dist" is the largest over the vertices (for gqmesh also
//                apart: the marching tetrahedra's, projected by Newton to 64 ulps, and the inserted
//                ones), "tri dist" over the triangles' centroids and edge midpoints (gqmesh's
//                distance probes), "> D" counts the triangles whose probes are farther than D
//   topology     closed (every edge in exactly two triangles), oriented (each directed edge once,
//                its reverse once), manifold (the triangles around each vertex form one cycle),
//                connected components, the Euler characteristic V - E + F against the surface's
//
// Output: markdown tables on stdout, then PASS/FAIL/info lines. Exit status 1 if gqmesh threw or
// its output failed a check (topology, angle, size, distance) on any case, 0 otherwise.
#include <gq/kernel/error.hpp>
#include <gq/kernel/expression.hpp>
#include <gq/kernel/surface.hpp>
#include <gq/mesher/surface_initial.hpp>
#include <gq/mesher/surface_mesh.hpp>
#include <gq/mesher/surface_refine.hpp>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <functional>
#include <limits>
#include <memory>
#include <new>
#include <numbers>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <signal.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>
#endif

#include "bench_util.hpp"
#include "surface_mesh_cgal.hpp"

namespace gqbench::surface_mesh {
namespace {

using Real = long double;

// --- The exact surfaces: distances in long double ------------------------------------------------

struct P3 {
  Real x = 0, y = 0, z = 0;
};
P3 operator+(const P3& a, const P3& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
P3 operator-(const P3& a, const P3& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
P3 operator*(Real s, const P3& a) { return {s * a.x, s * a.y, s * a.z}; }
Real dot(const P3& a, const P3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
Real norm(const P3& a) { return std::sqrt(dot(a, a)); }
P3 cross(const P3& a, const P3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

template <class P>
P3 to_p3(const P& p) {
  return {static_cast<Real>(p.x), static_cast<Real>(p.y), static_cast<Real>(p.z)};
}

// The distance from a point to the exact surface (the constants are the doubles both meshers use).
using DistanceFn = Real (*)(const P3&);

Real sphere_distance(const P3& p) { return std::fabs(norm(p) - 1); }

Real torus_distance(const P3& p) {
  const Real R = 1, r = static_cast<Real>(0.3);
  const Real rho = std::sqrt(p.x * p.x + p.y * p.y);
  return std::fabs(std::sqrt((rho - R) * (rho - R) + p.z * p.z) - r);
}

// genus2: F = (g(x) + y^2)^2 + z^2 - c, g(x) = x (x - 1)^2 (x - 2), c the double 0.03.
Real genus2_value(const P3& p) {
  const Real g = p.x * (p.x - 1) * (p.x - 1) * (p.x - 2) + p.y * p.y;
  return g * g + p.z * p.z - static_cast<Real>(0.03);
}
P3 genus2_gradient(const P3& p) {
  const Real x = p.x;
  const Real g = x * (x - 1) * (x - 1) * (x - 2) + p.y * p.y;
  const Real dg = (x - 1) * (x - 1) * (x - 2) + 2 * x * (x - 1) * (x - 2) + x * (x - 1) * (x - 1);
  return {2 * g * dg, 4 * g * p.y, 2 * p.z};
}

// Newton along the gradient onto F = 0: q <- q - F(q) grad / |grad|^2, until the step is at the
// rounding level of long double.
P3 genus2_project(P3 q) {
  for (int i = 0; i < 60; ++i) {
    const P3 g = genus2_gradient(q);
    const Real gg = dot(g, g);
    if (!(gg > 0)) break;
    const P3 step = (genus2_value(q) / gg) * g;
    q = q - step;
    if (norm(step) <= 1e-18L * (1 + norm(q))) break;
  }
  return q;
}

// The foot point: project, then move along the tangential part of p - q and project again, until
// p - q is normal at q (then |p - q| is the distance, to second order in the tangential residual).
Real genus2_distance(const P3& p) {
  P3 q = genus2_project(p);
  for (int i = 0; i < 30; ++i) {
    const P3 d = p - q;
    const P3 g = genus2_gradient(q);
    const Real gn = norm(g);
    if (!(gn > 0)) break;
    const P3 n = (1 / gn) * g;
    const P3 t = d - dot(d, n) * n;
    if (norm(t) <= 1e-7L * norm(d) || norm(t) <= 1e-30L) break;
    q = genus2_project(q + t);
  }
  return norm(p - q);
}

// --- The surfaces and cases ----------------------------------------------------------------------

struct Surface {
  const char* name;
  SurfaceKind kind;
  std::shared_ptr<const gq::ImplicitSurface> (*make)();
  gq::Box3 box;   // for the marching tetrahedra
  double cell;    // their cube side
  long long chi;  // the Euler characteristic of the surface
  XYZ cgal_center;
  double cgal_radius;  // CGAL's bounding sphere
  DistanceFn distance;
  double h10k, h200k;  // the size bounds H of the two cases
};

constexpr const char* genus2_text = "(x*(x-1)^2*(x-2)+y^2)^2+z^2-0.03";

// The grid boxes hold the surfaces with a margin of 0.1 or more (F > 0 on the grid's boundary);
// CGAL's bounding spheres are centered where F < 0 (Implicit_surface_3 needs it: its initial points
// are where rays from the center cross the surface). The size bounds were calibrated with CGAL
// (triangles ~ 1 / H^2) so that its meshes have about 10,000 and 200,000 triangles; gqmesh's
// meshes of the sphere come out 5% smaller at the same H.
std::vector<Surface> surfaces() {
  return {
      {"sphere", SurfaceKind::sphere, [] { return gq::sphere_surface(1.0); }, gq::Box3{{-1.3, -1.3, -1.3}, {1.3, 1.3, 1.3}},
       0.5, 2, {0, 0, 0}, 1.5, sphere_distance, 0.042, 0.0093},
      {"torus", SurfaceKind::torus, [] { return gq::torus_surface(1.0, 0.3); },
       gq::Box3{{-1.4, -1.4, -0.4}, {1.4, 1.4, 0.4}}, 0.14, 0, {1, 0, 0}, 2.5, torus_distance, 0.041, 0.009},
      {"genus2", SurfaceKind::genus2, [] { return gq::expression_surface(genus2_text); },
       gq::Box3{{-0.3, -0.8, -0.3}, {2.3, 0.8, 0.3}}, 0.1, -2, {1, 0, 0}, 1.6, genus2_distance, 0.029, 0.0064},
  };
}

struct Case {
  const Surface* surface;
  std::string name;        // "sphere/10k"
  std::size_t nominal;     // 10,000 or 200,000
  double h, d;             // the size and distance bounds
};

// --- Independent measurements --------------------------------------------------------------------

struct Measures {
  std::size_t triangles = 0, vertices = 0;  // vertices used by a triangle
  double smallest_angle = 180, mean_smallest_angle = 0;
  std::size_t below_30 = 0;
  double largest_radius = 0;
  std::size_t over_h = 0;
  double vertex_distance = 0, triangle_distance = 0;
  double new_vertex_distance = 0;  // over the vertices from index first_new on (gqmesh: the inserted ones)
  std::size_t over_d = 0;
  std::size_t degenerate = 0;  // triangles with a repeated vertex
  bool closed = false, oriented = false, manifold = false;
  std::size_t components = 0;
  long long chi = 0;
};

// The smallest angle of a b c in degrees.
Real smallest_angle(const P3& a, const P3& b, const P3& c) {
  const auto at = [](const P3& o, const P3& u, const P3& v) {
    const P3 p = u - o, q = v - o;
    return std::atan2(norm(cross(p, q)), dot(p, q));
  };
  return std::min({at(a, b, c), at(b, c, a), at(c, a, b)}) * 180 / std::numbers::pi_v<Real>;
}

Real circumradius(const P3& a, const P3& b, const P3& c) {
  const P3 B = b - a, C = c - a, D = c - b;
  const Real n = norm(cross(B, C));
  return n > 0 ? norm(B) * norm(C) * norm(D) / (2 * n) : std::numeric_limits<Real>::infinity();
}

std::uint64_t key(std::uint32_t u, std::uint32_t v) { return (std::uint64_t{u} << 32) | v; }

// Closed, oriented, manifold, components, Euler characteristic.
void measure_topology(std::size_t nv, const std::vector<Tri>& tris, Measures& m) {
  std::vector<std::uint64_t> directed, undirected;
  directed.reserve(3 * tris.size());
  undirected.reserve(3 * tris.size());
  std::vector<char> used(nv, 0);
  for (const Tri& t : tris)
    for (std::size_t i = 0; i < 3; ++i) {
      const std::uint32_t u = t[i], v = t[(i + 1) % 3];
      directed.push_back(key(u, v));
      undirected.push_back(key(std::min(u, v), std::max(u, v)));
      used[u] = 1;
    }
  std::sort(directed.begin(), directed.end());
  std::sort(undirected.begin(), undirected.end());
  // Closed: every undirected edge exactly twice.
  m.closed = !tris.empty();
  std::size_t edges = 0;
  for (std::size_t i = 0; i < undirected.size();) {
    std::size_t j = i;
    while (j < undirected.size() && undirected[j] == undirected[i]) ++j;
    if (j - i != 2) m.closed = false;
    ++edges;
    i = j;
  }
  // Oriented: every directed edge once, and its reverse present.
  m.oriented = m.closed && std::adjacent_find(directed.begin(), directed.end()) == directed.end();
  if (m.oriented)
    for (const std::uint64_t e : directed)
      if (!std::binary_search(directed.begin(), directed.end(),
                              key(static_cast<std::uint32_t>(e), static_cast<std::uint32_t>(e >> 32)))) {
        m.oriented = false;
        break;
      }
  // Manifold: around each vertex u, the triangles (u, v, w) map v to w; on an oriented closed mesh
  // that is a permutation of u's neighbours, and the link is one cycle when it is a single orbit.
  m.manifold = false;
  if (m.oriented) {
    struct Corner {
      std::uint32_t u, v, w;
      bool operator<(const Corner& o) const { return u < o.u || (u == o.u && v < o.v); }
    };
    std::vector<Corner> corners;
    corners.reserve(3 * tris.size());
    for (const Tri& t : tris)
      for (std::size_t i = 0; i < 3; ++i) corners.push_back({t[i], t[(i + 1) % 3], t[(i + 2) % 3]});
    std::sort(corners.begin(), corners.end());
    m.manifold = true;
    for (std::size_t i = 0; i < corners.size() && m.manifold;) {
      std::size_t j = i;
      while (j < corners.size() && corners[j].u == corners[i].u) ++j;
      const auto first = corners.begin() + static_cast<std::ptrdiff_t>(i);
      const auto last = corners.begin() + static_cast<std::ptrdiff_t>(j);
      std::uint32_t v = corners[i].v;
      std::size_t steps = 0;
      do {
        const auto it = std::lower_bound(first, last, Corner{corners[i].u, v, 0});
        if (it == last || it->v != v) {
          m.manifold = false;
          break;
        }
        v = it->w;
        ++steps;
      } while (v != corners[i].v && steps <= j - i);
      if (steps != j - i) m.manifold = false;
      i = j;
    }
  }
  // Components: union-find over the vertices of each triangle.
  std::vector<std::uint32_t> parent(nv);
  for (std::uint32_t i = 0; i < nv; ++i) parent[i] = i;
  const auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  for (const Tri& t : tris) {
    parent[find(t[1])] = find(t[0]);
    parent[find(t[2])] = find(t[0]);
  }
  std::size_t vertices = 0;
  m.components = 0;
  for (std::uint32_t i = 0; i < nv; ++i)
    if (used[i] != 0) {
      ++vertices;
      if (find(i) == i) ++m.components;
    }
  m.vertices = vertices;
  m.chi = static_cast<long long>(vertices) - static_cast<long long>(edges) + static_cast<long long>(tris.size());
}

template <class P>
Measures measure(const std::vector<P>& pts, const std::vector<Tri>& tris, const Surface& s, double h, double d,
                 std::size_t first_new) {
  Measures m;
  m.triangles = tris.size();
  std::vector<char> used(pts.size(), 0);
  Real angle_sum = 0;
  for (const Tri& t : tris) {
    if (t[0] == t[1] || t[1] == t[2] || t[2] == t[0]) ++m.degenerate;
    const P3 a = to_p3(pts[t[0]]), b = to_p3(pts[t[1]]), c = to_p3(pts[t[2]]);
    const Real angle = smallest_angle(a, b, c);
    angle_sum += angle;
    m.smallest_angle = std::min(m.smallest_angle, static_cast<double>(angle));
    if (angle < 30) ++m.below_30;
    const Real radius = circumradius(a, b, c);
    m.largest_radius = std::max(m.largest_radius, static_cast<double>(radius));
    if (radius > h) ++m.over_h;
    const P3 probes[4] = {(Real{1} / 3) * (a + b + c), Real{0.5} * (a + b), Real{0.5} * (b + c), Real{0.5} * (c + a)};
    Real far = 0;
    for (const P3& q : probes) far = std::max(far, s.distance(q));
    m.triangle_distance = std::max(m.triangle_distance, static_cast<double>(far));
    if (far > d) ++m.over_d;
    for (const std::uint32_t v : t) used[v] = 1;
  }
  m.mean_smallest_angle = tris.empty() ? 0 : static_cast<double>(angle_sum / static_cast<Real>(tris.size()));
  for (std::size_t v = 0; v < pts.size(); ++v) {
    if (used[v] == 0) continue;
    const double far = static_cast<double>(s.distance(to_p3(pts[v])));
    m.vertex_distance = std::max(m.vertex_distance, far);
    if (v >= first_new) m.new_vertex_distance = std::max(m.new_vertex_distance, far);
  }
  measure_topology(pts.size(), tris, m);
  return m;
}

// --- Running a mesher in a child process ---------------------------------------------------------

// What a child reports while it runs, in memory shared with the parent, so that a run killed at
// its deadline still tells where it was.
struct Heartbeat {
  int phase = 0;                   // 1 initial_surface_mesh, 2 refine_surface or make_surface_mesh, 3 the checks, 4 done
  double phase_cpu_s = 0;          // the child's CPU time when the phase began
  std::size_t progress_calls = 0;  // calls of refine_surface's progress callback
  double fraction = 0;             // the fraction done it last reported
  double last_call_cpu_s = 0;      // the child's CPU time at that call
  double end_cpu_s = 0;            // set by the parent: the child's CPU time when it ended (rusage)
};

const char* phase_name(int phase, bool gq) {
  switch (phase) {
    case 1: return "initial_surface_mesh";
    case 2: return gq ? "refine_surface" : "make_surface_mesh";
    case 3: return "the checks";
    case 4: return "done";
  }
  return "start";
}

template <std::size_t N>
void set_text(std::array<char, N>& to, const std::string& from) {
  const std::size_t n = std::min(from.size(), N - 1);
  std::memcpy(to.data(), from.data(), n);
  to[n] = '\0';
}

template <class T>
struct Shared {
  Heartbeat beat;
  T result;
  int done = 0;
};

// Runs f(heartbeat) in a child process (fork) and copies back what it returns, a trivially copyable
// T, through shared memory; kills the child if it has not finished after `seconds` of wall time. So
// a mesher that hangs costs one deadline and the bench goes on, and every run starts from the same
// fresh heap. Returns false (with the reason in `why`) when the child was killed or died; `beat` is
// the child's last heartbeat either way. Without fork (not POSIX), f runs in this process.
template <class T, class F>
bool in_child(double seconds, const F& f, T& out, Heartbeat& beat, std::string& why) {
  static_assert(std::is_trivially_copyable_v<T>);
#if defined(__unix__) || defined(__APPLE__)
  void* mem = mmap(nullptr, sizeof(Shared<T>), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (mem == MAP_FAILED) throw gq::Error("mmap failed");
  auto* shared = new (mem) Shared<T>{};
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = fork();
  if (pid < 0) throw gq::Error("fork failed");
  if (pid == 0) {
    shared->result = f(shared->beat);
    shared->done = 1;
    std::fflush(stderr);
    _exit(0);
  }
  const double deadline = now_wall_ns() + seconds * 1e9;
  int status = 0;
  rusage usage{};
  bool killed = false;
  for (;;) {
    const pid_t w = wait4(pid, &status, WNOHANG, &usage);
    if (w == pid || (w < 0 && errno != EINTR)) break;
    if (now_wall_ns() > deadline) {
      kill(pid, SIGKILL);
      wait4(pid, &status, 0, &usage);
      killed = true;
      break;
    }
    const timespec pause{0, 20000000};  // 20 ms
    nanosleep(&pause, nullptr);
  }
  beat = shared->beat;
  beat.end_cpu_s = static_cast<double>(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
                   static_cast<double>(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec) * 1e-6;
  const bool ok = !killed && shared->done == 1;
  if (ok) {
    std::memcpy(&out, &shared->result, sizeof(T));
  } else if (killed) {
    why = "killed after " + std::to_string(static_cast<long>(seconds)) + " s wall time";
  } else if (WIFSIGNALED(status)) {
    why = "died of signal " + std::to_string(WTERMSIG(status));
  } else {
    why = "exited with status " + std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + " without a result";
  }
  munmap(mem, sizeof(Shared<T>));
  return ok;
#else
  (void)seconds;
  (void)why;
  out = f(beat);
  return true;
#endif
}

// --- The runs ------------------------------------------------------------------------------------

// One gqmesh run, as the child reports it (plain data).
struct GqRun {
  double initial_ms = 0, refine_ms = 0, total_ms = 0, wall_ms = 0;  // CPU (wall_ms: wall) time
  // initial_surface_mesh's report, and the initial mesh measured (first repetition)
  std::array<std::uint32_t, 3> cells{};
  std::size_t initial_triangles = 0, collapsed = 0, flipped = 0, degenerate = 0, kept = 0;
  Measures initial_m;
  // refine_surface's report
  std::size_t inserted = 0, flips = 0, initial_flips = 0, refused_flips = 0, edge_splits = 0, no_center = 0,
              too_curved = 0, not_inserted = 0, budget_left = 0, failing = 0;
  double largest_f = 0, proven_angle = 0, report_smallest_angle = 0;
  bool all_pass = false;
  std::size_t triangles = 0;
  bool cancelled = false;           // stopped by the progress callback at the time limit
  std::array<char, 320> error{};    // what() of an exception, empty when none
  Measures m;  // the output measured (first repetition)
};

// One CGAL run, as the child reports it.
struct CgalResult {
  double cpu_ms = 0, wall_ms = 0;
  std::size_t facets = 0, tr_vertices = 0;
  std::array<char, 320> error{};
  Measures m;
};

struct Options {
  int reps = 3;
  std::string only;
  bool quick = false;
  bool distance_inf = false;
  double size = 0;  // 0: the cases' own H
  double cell = 0;  // 0: the surfaces' own marching-tetrahedra cell
  std::size_t budget = 0;  // refine_surface's max_insertions; 0: 10 x the nominal triangle count
  double cgal_error = 1e-6;
  double time_limit = 45;  // CPU seconds for refine_surface; the child is killed at 1.5 x + 10 s wall
  std::string impl;        // "", "gq" or "cgal"
};

double kill_after(const Options& opt) { return 1.5 * opt.time_limit + 10; }

double cpu_s() { return now_cpu_ns() * 1e-9; }

GqRun run_gq(const Case& c, const Options& opt, bool check, Heartbeat& beat) {
  GqRun r;
  const Surface& s = *c.surface;
  try {
    const auto surface = s.make();
    beat.phase = 1;
    beat.phase_cpu_s = cpu_s();
    const double c0 = now_cpu_ns(), w0 = now_wall_ns();
    gq::InitialSurfaceReport ir;
    const gq::SurfaceMesh initial = gq::initial_surface_mesh(*surface, s.box, opt.cell > 0 ? opt.cell : s.cell, &ir);
    const double c1 = now_cpu_ns();
    beat.phase = 2;
    beat.phase_cpu_s = cpu_s();
    gq::SurfaceQuality q;
    q.min_angle = 30;
    q.max_radius = c.h;
    q.max_distance = c.d;
    q.max_insertions = opt.budget > 0 ? opt.budget : 10 * c.nominal;
    q.progress = [&](double fraction) {
      const double t = now_cpu_ns();
      ++beat.progress_calls;
      beat.fraction = fraction;
      beat.last_call_cpu_s = t * 1e-9;
      return (t - c1) * 1e-9 < opt.time_limit;
    };
    gq::SurfaceRefineReport rr;
    gq::SurfaceMesh out;
    try {
      out = gq::refine_surface(*surface, initial, q, &rr);
    } catch (const gq::Cancelled&) {
      r.cancelled = true;
    }
    const double c2 = now_cpu_ns(), w2 = now_wall_ns();
    r.initial_ms = (c1 - c0) * 1e-6;
    r.refine_ms = (c2 - c1) * 1e-6;
    r.total_ms = (c2 - c0) * 1e-6;
    r.wall_ms = (w2 - w0) * 1e-6;
    r.cells = ir.cells;
    r.initial_triangles = initial.triangles.size();
    r.collapsed = ir.collapsed;
    r.flipped = ir.flipped;
    r.degenerate = ir.degenerate;
    r.kept = ir.kept.size();
    r.inserted = rr.inserted;
    r.flips = rr.flips;
    r.initial_flips = rr.initial_flips;
    r.refused_flips = rr.refused_flips;
    r.edge_splits = rr.edge_splits;
    r.no_center = rr.no_center;
    r.too_curved = rr.too_curved;
    r.not_inserted = rr.not_inserted;
    r.budget_left = rr.budget_left;
    r.failing = rr.failing;
    r.largest_f = rr.largest_f;
    r.proven_angle = rr.proven_angle;
    r.report_smallest_angle = rr.smallest_angle;
    r.all_pass = rr.all_pass;
    r.triangles = out.triangles.size();
    if (check) {
      beat.phase = 3;
      beat.phase_cpu_s = cpu_s();
      r.initial_m = measure(initial.vertices, initial.triangles, s, c.h, c.d, initial.vertices.size());
      if (!r.cancelled) r.m = measure(out.vertices, out.triangles, s, c.h, c.d, initial.vertices.size());
    }
  } catch (const std::exception& e) {
    set_text(r.error, e.what());
  }
  beat.phase = 4;
  return r;
}

CgalResult run_cgal(const Case& c, const Options& opt, bool check, Heartbeat& beat) {
  const Surface& s = *c.surface;
  CgalParams p;
  p.kind = s.kind;
  p.angle = 30;
  p.radius = c.h;
  p.distance = std::isfinite(c.d) ? c.d : 0.0;  // 0 switches CGAL's distance criterion off
  p.error_bound = opt.cgal_error;
  p.center = s.cgal_center;
  p.bounding_radius = s.cgal_radius;
  beat.phase = 2;
  beat.phase_cpu_s = cpu_s();
  const CgalRun run = cgal_surface_mesh(p, check);
  CgalResult r;
  r.cpu_ms = run.cpu_ms;
  r.wall_ms = run.wall_ms;
  r.facets = run.facets;
  r.tr_vertices = run.tr_vertices;
  set_text(r.error, run.error);
  if (check && run.error.empty()) {
    beat.phase = 3;
    beat.phase_cpu_s = cpu_s();
    r.m = measure(run.vertices, run.triangles, s, c.h, c.d, 0);
  }
  beat.phase = 4;
  return r;
}

// --- Output --------------------------------------------------------------------------------------

std::string num(double v, const char* fmt) {
  char buf[48];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}
std::string sci(double v) { return std::isfinite(v) ? num(v, "%.1e") : "inf"; }
// 12,345,678
std::string count(std::size_t n) {
  const std::string digits = std::to_string(n);
  std::string s;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) s += ',';
    s += digits[i];
  }
  return s;
}
std::string topology(const Measures& m, long long chi) {
  std::string s = m.closed ? "closed" : "OPEN";
  if (m.closed) s += m.oriented ? (m.manifold ? ", manifold" : ", NOT MANIFOLD") : ", NOT ORIENTED";
  if (m.components != 1) s += ", " + std::to_string(m.components) + " components";
  s += ", chi " + std::to_string(m.chi);
  if (m.chi != chi) s += " (WRONG, expected " + std::to_string(chi) + ")";
  if (m.degenerate > 0) s += ", " + std::to_string(m.degenerate) + " degenerate";
  return s;
}

// Closes a table cell and adds n empty ones (a failure's text stands in the first cell of a row's rest).
std::string empty_cells(std::size_t n) { return " |" + std::string(n, '|'); }

struct Row {
  const Case* c = nullptr;
  // gqmesh: ran at all; a result came back, without an exception and not cancelled. The times are
  // the minimum over the repetitions (each separately), the rest is from the first.
  bool gq_ran = false, gq_ok = false;
  GqRun gq;
  Heartbeat gq_beat;
  std::string gq_failure;  // what went wrong when not ok
  bool cgal_ran = false, cgal_ok = false;
  CgalResult cgal;
  std::string cgal_failure;
};

double us_per_triangle(double ms, std::size_t triangles) {
  return triangles > 0 ? ms * 1e3 / static_cast<double>(triangles) : 0;
}

// "killed after 77 s wall time in refine_surface, 75 s CPU into it; its progress callback was last
// called 70 s before the kill (fraction 0.31, 12 calls)".
std::string failure_text(const std::string& why, const Heartbeat& b) {
  const double cpu_at_end = b.end_cpu_s;
  std::string s = why + " in " + phase_name(b.phase, true);
  if (b.phase == 2 && cpu_at_end > 0) s += ", " + num(cpu_at_end - b.phase_cpu_s, "%.0f") + " s CPU into it";
  if (b.phase == 2 && b.progress_calls > 0)
    s += "; its progress callback was last called " + num(cpu_at_end - b.last_call_cpu_s, "%.0f") + " s CPU before (fraction " +
         num(b.fraction, "%.2f") + ", " + count(b.progress_calls) + " calls)";
  else if (b.phase == 2)
    s += "; its progress callback was never called";
  return s;
}

void print_tables(const std::vector<Row>& rows, const Options& opt) {
  std::printf("\n### Time and quality\n\n");
  std::printf("| case | H | D | mesher | triangles | init ms | refine ms | total ms | us/tri | gq/CGAL | min angle | "
              "mean min angle | < 30 deg | max R / H | vertex dist | tri dist | > D | topology |\n");
  std::printf("|---|--:|--:|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|---|\n");
  for (const Row& row : rows) {
    const Case& c = *row.c;
    const Surface& s = *c.surface;
    const double gq_us = row.gq_ok ? us_per_triangle(row.gq.total_ms, row.gq.triangles) : 0;
    const double cgal_us = row.cgal_ok ? us_per_triangle(row.cgal.cpu_ms, row.cgal.facets) : 0;
    const auto quality = [&](const Measures& m) {
      return num(m.smallest_angle, "%.2f") + " | " + num(m.mean_smallest_angle, "%.2f") + " | " + count(m.below_30) + " | " +
             num(m.largest_radius / c.h, "%.3f") + " | " + sci(m.vertex_distance) + " | " + sci(m.triangle_distance) + " | " +
             count(m.over_d) + " | " + topology(m, s.chi);
    };
    const std::string head = "| " + c.name + " | " + num(c.h, "%.4g") + " | " + (std::isfinite(c.d) ? num(c.d, "%.4g") : "inf");
    if (!row.gq_ran) {
      std::printf("%s | gqmesh | not run%s\n", head.c_str(), empty_cells(13).c_str());
    } else if (!row.gq_ok) {
      std::printf("%s | gqmesh | **%s**%s\n", head.c_str(), row.gq_failure.c_str(), empty_cells(13).c_str());
    } else {
      std::printf("%s | gqmesh | %s | %s | %s | %s | %s | %s | %s |\n", head.c_str(), count(row.gq.triangles).c_str(),
                  ms_str(row.gq.initial_ms).c_str(), ms_str(row.gq.refine_ms).c_str(), ms_str(row.gq.total_ms).c_str(),
                  num(gq_us, "%.2f").c_str(), ratio_str(gq_us, cgal_us, 3).c_str(), quality(row.gq.m).c_str());
    }
    if (!row.cgal_ran) {
      std::printf("%s | CGAL | n/a | n/a | n/a | n/a | n/a | - | n/a | n/a | n/a | n/a | n/a | n/a | n/a | n/a |\n",
                  head.c_str());
    } else if (!row.cgal_ok) {
      std::printf("%s | CGAL | **%s**%s\n", head.c_str(), row.cgal_failure.c_str(), empty_cells(13).c_str());
    } else {
      std::printf("%s | CGAL | %s | - | %s | %s | %s | - | %s |\n", head.c_str(), count(row.cgal.facets).c_str(),
                  ms_str(row.cgal.cpu_ms).c_str(), ms_str(row.cgal.cpu_ms).c_str(), num(cgal_us, "%.2f").c_str(),
                  quality(row.cgal.m).c_str());
    }
  }

  std::printf("\n### gqmesh's reports (first repetition)\n\n");
  std::printf("| case | grid (cell) | MT triangles | MT topology | MT min angle | collapsed / flipped / degenerate / kept | "
              "MT vertex dist | inserted | inserted vertex dist | flips (initial) | refused flips | edge splits | no center | "
              "too curved | not inserted | budget left | failing | largest f | proven angle | report min angle | all_pass |\n");
  std::printf("|---|---|--:|---|--:|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|---|\n");
  for (const Row& row : rows) {
    if (!row.gq_ran) continue;
    const GqRun& g = row.gq;
    if (!row.gq_ok && g.error[0] == '\0' && !g.cancelled) {
      std::printf("| %s | no report: %s%s\n", row.c->name.c_str(), row.gq_failure.c_str(), empty_cells(19).c_str());
      continue;
    }
    const std::string head = "| " + row.c->name + " | " + std::to_string(g.cells[0]) + "x" + std::to_string(g.cells[1]) + "x" +
                             std::to_string(g.cells[2]) + " (" +
                             num(opt.cell > 0 ? opt.cell : row.c->surface->cell, "%g") + ") | " +
                             count(g.initial_triangles) + " | " + topology(g.initial_m, row.c->surface->chi) + " | " +
                             num(g.initial_m.smallest_angle, "%.2f") + " | " + std::to_string(g.collapsed) + " / " +
                             std::to_string(g.flipped) + " / " + std::to_string(g.degenerate) + " / " + std::to_string(g.kept) +
                             " | " + sci(g.initial_m.vertex_distance) + " | " + count(g.inserted);
    if (g.cancelled) {
      std::printf("%s | cancelled at the time limit: the rest of the report is not filled in%s\n", head.c_str(),
                  empty_cells(12).c_str());
      continue;
    }
    std::printf("%s | %s | %s (%s) | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", head.c_str(),
                sci(g.m.new_vertex_distance).c_str(), count(g.flips).c_str(), count(g.initial_flips).c_str(),
                count(g.refused_flips).c_str(), count(g.edge_splits).c_str(), count(g.no_center).c_str(),
                count(g.too_curved).c_str(),
                count(g.not_inserted).c_str(), count(g.budget_left).c_str(), count(g.failing).c_str(),
                sci(g.largest_f).c_str(), num(g.proven_angle, "%.6f").c_str(),
                num(g.report_smallest_angle, "%.2f").c_str(), g.all_pass ? "yes" : "**no**");
  }

  std::printf("\n### CGAL's counts (first repetition)\n\n| case | facets | vertices of the complex | vertices of the 3D "
              "triangulation | wall ms |\n|---|--:|--:|--:|--:|\n");
  for (const Row& row : rows) {
    if (!row.cgal_ok) continue;
    std::printf("| %s | %s | %s | %s | %s |\n", row.c->name.c_str(), count(row.cgal.facets).c_str(),
                count(row.cgal.m.vertices).c_str(),
                count(row.cgal.tr_vertices).c_str(), ms_str(row.cgal.wall_ms).c_str());
  }
}

// Runs gqmesh on case c once (in a child process) and folds the result into the row.
void gq_repetition(Row& row, const Options& opt, int rep) {
  const Case& c = *row.c;
  const bool first = rep == 0;
  GqRun g;
  Heartbeat beat;
  std::string why;
  const bool came_back = in_child(
      kill_after(opt), [&](Heartbeat& b) { return run_gq(c, opt, first, b); }, g, beat, why);
  std::string failure;
  if (!came_back) {
    failure = failure_text(why, beat);
  } else if (g.error[0] != '\0') {
    failure = std::string("threw: ") + g.error.data();
  } else if (g.cancelled) {
    failure = "cancelled at the " + num(opt.time_limit, "%g") + " s CPU limit by the progress callback (" + count(g.inserted) +
              " inserted, MT " + ms_str(g.initial_ms) + " ms)";
  }
  const std::string line =
      failure.empty() ? ms_str(g.initial_ms) + " + " + ms_str(g.refine_ms) + " ms, " + count(g.triangles) + " triangles"
                      : failure;
  std::fprintf(stderr, "%s rep %d: gqmesh %s\n", c.name.c_str(), rep, line.c_str());
  if (first) {
    row.gq_ran = true;
    row.gq_ok = failure.empty();
    row.gq = g;
    row.gq_beat = beat;
    row.gq_failure = failure;
  } else if (failure.empty() && row.gq_ok) {
    row.gq.initial_ms = std::min(row.gq.initial_ms, g.initial_ms);
    row.gq.refine_ms = std::min(row.gq.refine_ms, g.refine_ms);
    row.gq.total_ms = std::min(row.gq.total_ms, g.total_ms);
    row.gq.wall_ms = std::min(row.gq.wall_ms, g.wall_ms);
  }
}

void cgal_repetition(Row& row, const Options& opt, int rep) {
  const Case& c = *row.c;
  const bool first = rep == 0;
  CgalResult r;
  Heartbeat beat;
  std::string why;
  const bool came_back = in_child(
      std::max(300.0, kill_after(opt)), [&](Heartbeat& b) { return run_cgal(c, opt, first, b); }, r, beat, why);
  std::string failure;
  if (!came_back)
    failure = why + " in " + phase_name(beat.phase, false);
  else if (r.error[0] != '\0')
    failure = std::string("threw: ") + r.error.data();
  std::fprintf(stderr, "%s rep %d: CGAL %s\n", c.name.c_str(), rep,
               failure.empty() ? (ms_str(r.cpu_ms) + " ms, " + count(r.facets) + " facets").c_str() : failure.c_str());
  if (first) {
    row.cgal_ran = true;
    row.cgal_ok = failure.empty();
    row.cgal = r;
    row.cgal_failure = failure;
  } else if (failure.empty() && row.cgal_ok) {
    row.cgal.cpu_ms = std::min(row.cgal.cpu_ms, r.cpu_ms);
    row.cgal.wall_ms = std::min(row.cgal.wall_ms, r.wall_ms);
  }
}

int run(const Options& opt) {
  const bool with_cgal = cgal_version() != nullptr && opt.impl != "gq";
  const bool with_gq = opt.impl != "cgal";
  const std::vector<Surface> all = surfaces();
  std::vector<Case> cases;
  for (const Surface& s : all)
    for (const bool big : {false, true}) {
      if (big && opt.quick) continue;
      Case c{&s, std::string(s.name) + (big ? "/200k" : "/10k"), big ? 200000u : 10000u, big ? s.h200k : s.h10k, 0};
      if (opt.size > 0) c.h = opt.size;
      c.d = opt.distance_inf ? std::numeric_limits<double>::infinity() : c.h / 10;
      if (!opt.only.empty() && c.name != opt.only && opt.only != s.name) continue;
      cases.push_back(c);
    }
  if (cases.empty()) throw gq::Error("no case matches '" + opt.only + "'");

  std::printf("## Curved-surface meshing: gqmesh (Algorithm B) against CGAL's Surface_mesher\n\n");
  const std::time_t now = std::time(nullptr);
  char date[64];
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  std::printf("- %s, %s; CGAL %s; thread CPU time, the minimum of %d repetitions (gqmesh and CGAL alternating, each run "
              "in a child process of its own)\n",
              date, machine().c_str(), cgal_version() != nullptr ? cgal_version() : "not built (n/a)", opt.reps);
  std::printf("- both: smallest angle 30 degrees, size bound H, distance bound D = %s\n", opt.distance_inf ? "none" : "H / 10");
  std::printf("- gqmesh: initial_surface_mesh (marching tetrahedra, the cell per surface below) + "
              "refine_surface(SurfaceQuality{30, H, D, max_insertions = %s}); stopped by its progress callback after %g s "
              "CPU, killed after %g s wall\n",
              opt.budget > 0 ? count(opt.budget).c_str() : "10 x the nominal triangle count", opt.time_limit, kill_after(opt));
  if (cgal_version() != nullptr)
    std::printf("- CGAL: make_surface_mesh(Implicit_surface_3(F, bounding sphere, error bound %g x its radius), "
                "Surface_mesh_default_criteria_3(30, H, %s), Manifold_tag, 20 initial points)\n",
                opt.cgal_error, opt.distance_inf ? "0 (off)" : "D");
  else
    std::printf("- CGAL: not found when the bench was built, its columns read n/a\n");
  std::printf("- quality measured independently, in long double (see the top of bench/surface_mesh_bench.cpp)\n");

  std::vector<Row> rows;
  for (const Case& c : cases) {
    Row row;
    row.c = &c;
    for (int rep = 0; rep < opt.reps; ++rep) {
      // A run that failed is not repeated.
      if (with_gq && (rep == 0 || row.gq_ok)) gq_repetition(row, opt, rep);
      if (with_cgal && (rep == 0 || row.cgal_ok)) cgal_repetition(row, opt, rep);
    }
    rows.push_back(std::move(row));
  }

  std::printf("\n### Surfaces\n\n| surface | F | gqmesh grid box, cell | CGAL bounding sphere | chi |\n|---|---|---|---|--:|\n");
  for (const Surface& s : all)
    std::printf("| %s | %s | [%g, %g] x [%g, %g] x [%g, %g], %g | center (%g, %g, %g), radius %g | %lld |\n", s.name,
                s.kind == SurfaceKind::sphere ? "x^2+y^2+z^2-1"
                : s.kind == SurfaceKind::torus ? "(x^2+y^2+z^2+1-0.09)^2-4(x^2+y^2)"
                                               : genus2_text,
                s.box.lo.x, s.box.hi.x, s.box.lo.y, s.box.hi.y, s.box.lo.z, s.box.hi.z, s.cell, s.cgal_center.x, s.cgal_center.y,
                s.cgal_center.z, s.cgal_radius, s.chi);
  print_tables(rows, opt);

  std::printf("\n### Verdicts\n\n");
  Verdicts v;
  bool gq_ok = true;
  for (const Row& row : rows) {
    const Case& c = *row.c;
    if (!row.gq_ran) continue;
    if (!row.gq_ok) {
      v.check(false, c.name + ": gqmesh " + row.gq_failure);
      gq_ok = false;
      continue;
    }
    const GqRun& g = row.gq;
    const Measures& m = g.m;
    const bool topo = m.closed && m.oriented && m.manifold && m.components == 1 && m.chi == c.surface->chi && m.degenerate == 0;
    const bool quality = m.below_30 == 0 && m.over_h == 0 && m.over_d == 0 && g.all_pass;
    v.check(topo, c.name + ": gqmesh output " + topology(m, c.surface->chi));
    v.check(quality, c.name + ": gqmesh all_pass = " + (g.all_pass ? "true" : "false") + ", " + count(m.below_30) +
                         " triangles below 30 degrees (smallest " + num(m.smallest_angle, "%.2f") + "), " + count(m.over_h) +
                         " with R > H, " + count(m.over_d) + " farther than D");
    gq_ok = gq_ok && topo && quality;
    if (row.cgal_ok) {
      const double gq_us = us_per_triangle(g.total_ms, g.triangles);
      const double cgal_us = us_per_triangle(row.cgal.cpu_ms, row.cgal.facets);
      v.check(gq_us <= 0.2 * cgal_us, c.name + ": gqmesh / CGAL time per triangle " + ratio_str(gq_us, cgal_us, 3) +
                                          " (target <= 0.2; " + num(gq_us, "%.2f") + " us vs " + num(cgal_us, "%.2f") + " us)");
    }
  }
  for (const Row& row : rows) {
    if (!row.cgal_ran) continue;
    const Case& c = *row.c;
    if (!row.cgal_ok) {
      Verdicts::info(c.name + ": CGAL " + row.cgal_failure);
      continue;
    }
    const Measures& cm = row.cgal.m;
    Verdicts::info(c.name + ": CGAL output " + topology(cm, c.surface->chi) + ", smallest angle " +
                   num(cm.smallest_angle, "%.2f") + ", " + count(cm.below_30) + " below 30 degrees");
  }
  return gq_ok ? 0 : 1;
}

}  // namespace
}  // namespace gqbench::surface_mesh

int main(int argc, char** argv) {
  gqbench::surface_mesh::Options opt;
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    const bool has_value = i + 1 < argc;
    if (std::strcmp(a, "--reps") == 0 && has_value) {
      opt.reps = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(a, "--case") == 0 && has_value) {
      opt.only = argv[++i];
    } else if (std::strcmp(a, "--quick") == 0) {
      opt.quick = true;
    } else if (std::strcmp(a, "--distance") == 0 && has_value) {
      const std::string d = argv[++i];
      if (d != "h10" && d != "inf") {
        std::fprintf(stderr, "gq_bench_surface_mesh: --distance takes h10 or inf\n");
        return 2;
      }
      opt.distance_inf = d == "inf";
    } else if (std::strcmp(a, "--size") == 0 && has_value) {
      opt.size = std::strtod(argv[++i], nullptr);
    } else if (std::strcmp(a, "--budget") == 0 && has_value) {
      opt.budget = std::strtoull(argv[++i], nullptr, 0);
    } else if (std::strcmp(a, "--cell") == 0 && has_value) {
      opt.cell = std::strtod(argv[++i], nullptr);
    } else if (std::strcmp(a, "--cgal-error") == 0 && has_value) {
      opt.cgal_error = std::strtod(argv[++i], nullptr);
    } else if (std::strcmp(a, "--time-limit") == 0 && has_value) {
      opt.time_limit = std::strtod(argv[++i], nullptr);
    } else if (std::strcmp(a, "--impl") == 0 && has_value) {
      opt.impl = argv[++i];
      if (opt.impl != "gq" && opt.impl != "cgal") {
        std::fprintf(stderr, "gq_bench_surface_mesh: --impl takes gq or cgal\n");
        return 2;
      }
    } else {
      std::fprintf(stderr,
                   "usage: %s [--reps R] [--case NAME] [--quick] [--distance h10|inf] [--size H] [--cell C] "
                   "[--budget N] [--cgal-error E] [--time-limit S] [--impl gq|cgal]\n"
                   "cases: sphere torus genus2, or one size of one: sphere/10k ... genus2/200k\n",
                   argv[0]);
      return 2;
    }
  }
  try {
    return gqbench::surface_mesh::run(opt);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gq_bench_surface_mesh: %s\n", e.what());
    return 1;
  }
}
