// The initial triangulation of a closed implicit surface (step 1 of Chew's Algorithm B,
// gq::initial_surface_mesh), checked on its output only, with no use of how it was built: every
// edge in exactly two triangles in opposite directions (closed, consistently oriented), one cycle
// of triangles around each vertex (a 2-manifold), no repeated vertex in a triangle, the Euler
// characteristic of the surface's genus, a positive enclosed volume near the true one (outward
// normals), every vertex on the surface (|F| / |grad F| tiny, apart from those reported kept) and
// the same arrays from the same call. The figures (sizes, smallest angle, kept vertices) are
// printed at --log_level=message.
#include <gq/kernel/error.hpp>
#include <gq/kernel/expression.hpp>
#include <gq/kernel/surface.hpp>
#include <gq/mesher/surface_initial.hpp>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

namespace gq::test {
namespace {

// What the oracle below finds in a mesh.
struct MeshFacts {
  std::vector<std::string> problems;
  long long euler = 0;
  double volume = 0.0;          // signed: positive for outward normals
  double smallest_angle = 0.0;  // degrees
  double worst_residual = 0.0;  // max |F| / |grad F| over the vertices not kept
  std::size_t against_gradient = 0;  // triangles whose normal points against grad F at their centroid
};

// The properties, recomputed from the arrays alone.
MeshFacts examine(const SurfaceMesh& m, const ImplicitSurface& s, const std::vector<std::uint32_t>& kept) {
  MeshFacts f;
  const auto problem = [&](const std::string& p) {
    if (f.problems.size() < 10) f.problems.push_back(p);
  };
  const std::size_t nv = m.vertices.size();
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> link(nv);  // around v: from -> to
  for (const auto& t : m.triangles) {
    if (t[0] >= nv || t[1] >= nv || t[2] >= nv) {
      problem("vertex index out of range");
      continue;
    }
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) problem("triangle with a repeated vertex");
    for (std::size_t i = 0; i < 3; ++i) {
      ++directed[{t[i], t[(i + 1) % 3]}];
      link[t[i]].push_back({t[(i + 1) % 3], t[(i + 2) % 3]});
    }
  }
  for (const auto& [e, count] : directed) {
    if (count != 1) problem("edge used twice in the same direction");
    const auto back = directed.find({e.second, e.first});
    if (back == directed.end()) problem("edge with no triangle on its other side (not closed)");
  }
  for (std::size_t v = 0; v < nv; ++v) {
    const auto& l = link[v];
    if (l.empty()) {
      problem("vertex in no triangle");
      continue;
    }
    std::map<std::uint32_t, std::uint32_t> next;
    for (const auto& [from, to] : l) next[from] = to;
    std::uint32_t at = l.front().first;
    std::size_t steps = 0;
    do {
      const auto it = next.find(at);
      if (it == next.end()) break;
      at = it->second;
      ++steps;
    } while (at != l.front().first && steps <= l.size());
    if (steps != l.size() || at != l.front().first) problem("vertex whose triangles are not one cycle");
  }
  const long long edges = static_cast<long long>(directed.size()) / 2;
  f.euler = static_cast<long long>(nv) - edges + static_cast<long long>(m.triangles.size());

  // Volume (relative to the vertices' centroid, to keep the rounding small), angles, normals.
  Point3 c{0, 0, 0};
  for (const Point3& p : m.vertices) c = {c.x + p.x / static_cast<double>(nv), c.y + p.y / static_cast<double>(nv), c.z + p.z / static_cast<double>(nv)};
  double smallest = 180.0;
  long double volume = 0;
  for (const auto& t : m.triangles) {
    if (t[0] >= nv || t[1] >= nv || t[2] >= nv) continue;
    const Point3 &a = m.vertices[t[0]], &b = m.vertices[t[1]], &d = m.vertices[t[2]];
    volume += dot(a - c, cross(b - c, d - c)) / 6.0;
    const std::array<Point3, 3> p{a, b, d};
    for (std::size_t i = 0; i < 3; ++i) {
      const Vector3 u = p[(i + 1) % 3] - p[i], w = p[(i + 2) % 3] - p[i];
      smallest = std::min(smallest, std::atan2(length(cross(u, w)), dot(u, w)) * 180.0 / std::numbers::pi);
    }
    const Point3 centroid{(a.x + b.x + d.x) / 3, (a.y + b.y + d.y) / 3, (a.z + b.z + d.z) / 3};
    if (dot(cross(b - a, d - a), s.gradient(centroid)) < 0) ++f.against_gradient;
  }
  f.volume = static_cast<double>(volume);
  f.smallest_angle = smallest;
  std::vector<bool> is_kept(nv, false);
  for (const std::uint32_t k : kept) {
    if (k < nv) is_kept[k] = true;
  }
  for (std::size_t v = 0; v < nv; ++v) {
    if (is_kept[v]) continue;
    const Point3& p = m.vertices[v];
    f.worst_residual = std::max(f.worst_residual, std::fabs(s.value(p)) / length(s.gradient(p)));
  }
  return f;
}

struct Case {
  std::string name;
  std::shared_ptr<const ImplicitSurface> surface;
  Box3 box;
  double cell;
  long long euler;
  double volume;  // the exact enclosed volume, 0 if not known
};

Box3 box(double x0, double y0, double z0, double x1, double y1, double z1) {
  Box3 b;
  b.lo = {x0, y0, z0};
  b.hi = {x1, y1, z1};
  return b;
}

// The genus-2 surface: (q(x) + y^2)^2 + z^2 = 0.03 with q(x) = x (x - 1)^2 (x - 2) thickens the
// figure eight y^2 = -q(x) (two loops over [0, 1] and [1, 2], meeting at x = 1) into a plate
// |q + y^2| <= sqrt(0.03) ~ 0.173 with two holes (where -q(x) - y^2 > 0.173: -q peaks at 0.25 at
// x = 1 -+ 1/sqrt(2), so the holes span about x in (0.12, 0.53) and (1.47, 1.88), |y| < 0.28),
// joined at the waist x = 1; its boundary is a closed surface of genus 2, Euler characteristic -2.
// It reaches |z| <= 0.173, |y| <= 0.65, x in (-0.073, 2.073).
const char* const genus2 = "(x*(x-1)^2*(x-2) + y^2)^2 + z^2 - 0.03";

std::vector<Case> cases() {
  const double pi = std::numbers::pi;
  return {
      {"sphere(1) cell 0.25", sphere_surface(1), box(-1.5, -1.5, -1.5, 1.5, 1.5, 1.5), 0.25, 2, 4 * pi / 3},
      {"sphere(1) cell 0.09", sphere_surface(1), box(-1.5, -1.5, -1.5, 1.5, 1.5, 1.5), 0.09, 2, 4 * pi / 3},
      {"ellipsoid(1,0.7,0.5) cell 0.25", ellipsoid_surface(1, 0.7, 0.5), box(-1.25, -1, -0.75, 1.25, 1, 0.75), 0.25, 2,
       4 * pi / 3 * 0.35},
      {"ellipsoid(1,0.7,0.5) cell 0.07", ellipsoid_surface(1, 0.7, 0.5), box(-1.2, -0.9, -0.7, 1.2, 0.9, 0.7), 0.07, 2,
       4 * pi / 3 * 0.35},
      {"torus(1,0.3) cell 0.1", torus_surface(1, 0.3), box(-1.5, -1.5, -0.5, 1.5, 1.5, 0.5), 0.1, 0, 2 * pi * pi * 0.09},
      {"torus(1,0.3) cell 0.045", torus_surface(1, 0.3), box(-1.4, -1.4, -0.4, 1.4, 1.4, 0.4), 0.045, 0,
       2 * pi * pi * 0.09},
      {"genus 2 cell 0.05", expression_surface(genus2), box(-0.25, -0.8, -0.3, 2.25, 0.8, 0.3), 0.05, -2, 0},
      {"genus 2 cell 0.023", expression_surface(genus2), box(-0.2, -0.75, -0.25, 2.2, 0.75, 0.25), 0.023, -2, 0},
  };
}

double box_size(const Box3& b) { return std::max({b.hi.x - b.lo.x, b.hi.y - b.lo.y, b.hi.z - b.lo.z}); }

}  // namespace

BOOST_AUTO_TEST_SUITE(surface_initial)

BOOST_AUTO_TEST_CASE(closed_oriented_manifold_of_the_right_genus_on_the_surface) {
  for (const Case& c : cases()) {
    BOOST_TEST_CONTEXT(c.name) {
      InitialSurfaceReport report;
      const SurfaceMesh m = initial_surface_mesh(*c.surface, c.box, c.cell, &report);
      const MeshFacts f = examine(m, *c.surface, report.kept);
      for (const auto& p : f.problems) BOOST_ERROR(p);
      BOOST_TEST(f.problems.empty());
      BOOST_TEST(f.euler == c.euler);
      BOOST_TEST(f.volume > 0);
      // (An inscribed polyhedron falls short by a share that grows as (cell / curvature radius)^2;
      // the coarse cases are two to four cells across their thinnest part.)
      if (c.volume > 0) BOOST_TEST(std::fabs(f.volume - c.volume) <= (c.cell >= 0.2 ? 0.1 : 0.05) * c.volume);
      BOOST_TEST(f.worst_residual <= 1e-14 * box_size(c.box));  // (certified feet: about 1e-16)
      BOOST_TEST(report.degenerate == 0u);
      BOOST_TEST(std::is_sorted(report.kept.begin(), report.kept.end()));
      BOOST_TEST(report.kept.size() <= m.vertices.size() / 100);
      BOOST_TEST(m.vertices.size() + report.collapsed == report.crossings);
      for (const Point3& p : m.vertices) BOOST_TEST_REQUIRE(report.grid.contains(p));
      BOOST_TEST(report.grid.lo.x <= c.box.lo.x);
      BOOST_TEST(report.grid.hi.z >= c.box.hi.z);
      char line[400];
      std::snprintf(line, sizeof line,
                    "%-32s grid %ux%ux%u: %zu vertices, %zu triangles, chi %lld, volume %.5f (exact %.5f), "
                    "smallest angle %.3g deg, worst |F|/|g| %.2g, kept %zu, collapsed %zu, flipped %zu, "
                    "normals against grad F %zu",
                    c.name.c_str(), report.cells[0], report.cells[1], report.cells[2], m.vertices.size(),
                    m.triangles.size(), f.euler, f.volume, c.volume, f.smallest_angle, f.worst_residual,
                    report.kept.size(), report.collapsed, report.flipped, f.against_gradient);
      BOOST_TEST_MESSAGE(line);
    }
  }
}

BOOST_AUTO_TEST_CASE(grid_corners_exactly_on_the_surface_are_merged) {
  // With cell 0.25 over [-1.5, 1.5]^3 the corners (+-1, 0, 0), (0, +-1, 0), (0, 0, +-1) have F = 0
  // exactly: zero counts as positive, so crossings land on those corners and must be merged.
  InitialSurfaceReport report;
  const auto s = sphere_surface(1);
  const SurfaceMesh m = initial_surface_mesh(*s, box(-1.5, -1.5, -1.5, 1.5, 1.5, 1.5), 0.25, &report);
  BOOST_TEST(report.collapsed > 0u);
  for (const Point3& p : std::vector<Point3>{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}) {
    BOOST_TEST(std::count(m.vertices.begin(), m.vertices.end(), p) == 1);
  }
  const MeshFacts f = examine(m, *s, report.kept);
  BOOST_TEST(f.problems.empty());
  BOOST_TEST(f.euler == 2);
}

BOOST_AUTO_TEST_CASE(normals_point_toward_positive_F_for_either_sign_convention) {
  // F > 0 inside: the mesh is the same surface with normals pointing inward (negative volume).
  const auto inside_out = expression_surface("1 - x^2 - y^2 - z^2");
  InitialSurfaceReport report;
  const SurfaceMesh m = initial_surface_mesh(*inside_out, box(-1.3, -1.3, -1.3, 1.3, 1.3, 1.3), 0.13, &report);
  const MeshFacts f = examine(m, *inside_out, report.kept);
  BOOST_TEST(f.problems.empty());
  BOOST_TEST(f.euler == 2);
  BOOST_TEST(f.volume < 0);
  BOOST_TEST(std::fabs(-f.volume - 4 * std::numbers::pi / 3) <= 0.05 * 4 * std::numbers::pi / 3);
  BOOST_TEST(f.against_gradient == 0u);
}

BOOST_AUTO_TEST_CASE(vertices_newton_cannot_place_are_kept_and_reported) {
  // The unit sphere with a gradient that vanishes for x > 0: Newton cannot move those vertices, so
  // they keep their crossing points (inside the sphere: the interpolant cuts the chords) and are
  // reported; the others are projected, and the mesh is as valid as ever.
  const auto sphere = sphere_surface(1);
  ImplicitCallables f;
  f.value = [sphere](const Point3& p) { return sphere->value(p); };
  f.gradient = [sphere](const Point3& p) { return p.x > 0 ? Vector3{0, 0, 0} : sphere->gradient(p); };
  f.value_box = [sphere](const IntervalBox3& b) { return sphere->value(b); };
  f.gradient_box = [sphere](const IntervalBox3& b) { return sphere->gradient(b); };
  f.name = "sphere with a broken gradient";
  const auto broken = implicit_surface(f);
  InitialSurfaceReport report;
  const SurfaceMesh m = initial_surface_mesh(*broken, box(-1.5, -1.5, -1.5, 1.5, 1.5, 1.5), 0.11, &report);
  const MeshFacts facts = examine(m, *sphere, report.kept);
  BOOST_TEST(facts.problems.empty());
  BOOST_TEST(facts.euler == 2);
  BOOST_TEST(facts.worst_residual <= 1e-12 * 3);
  std::size_t right = 0;
  for (const Point3& p : m.vertices) right += p.x > 0 ? 1 : 0;
  BOOST_TEST(report.kept.size() == right);
  for (const std::uint32_t k : report.kept) {
    BOOST_TEST_REQUIRE(k < m.vertices.size());
    BOOST_TEST(m.vertices[k].x > 0);
    BOOST_TEST(sphere->value(m.vertices[k]) < 0);  // a crossing point strictly inside
  }
}

BOOST_AUTO_TEST_CASE(spheres_touching_at_a_grid_corner_stay_two_spheres) {
  // F = min of two unit spheres' functions, touching at the origin, a grid corner where F = 0.
  // Zero counts as positive, so the two balls' corners are not joined through it: two spheres
  // (Euler characteristic 4), each with its own vertex at the origin.
  const auto two = expression_surface("min((x+1)^2 + y^2 + z^2 - 1, (x-1)^2 + y^2 + z^2 - 1)");
  InitialSurfaceReport report;
  const SurfaceMesh m = initial_surface_mesh(*two, box(-2.5, -1.5, -1.5, 2.5, 1.5, 1.5), 0.25, &report);
  const MeshFacts f = examine(m, *two, report.kept);
  BOOST_TEST(f.problems.empty());
  BOOST_TEST(f.euler == 4);
  BOOST_TEST(std::fabs(f.volume - 8 * std::numbers::pi / 3) <= 0.05 * 8 * std::numbers::pi / 3);
  BOOST_TEST(std::count(m.vertices.begin(), m.vertices.end(), Point3{0, 0, 0}) == 2);
}

BOOST_AUTO_TEST_CASE(a_cone_point_at_a_grid_corner_still_gives_a_closed_manifold) {
  // The unit ball less the double cone x^2 > y^2 + z^2: F = 0 at the apex, the origin, a grid
  // corner where the gradient vanishes. Zero counts as positive, so the two conical holes join at
  // the apex into a tunnel through the ball: a torus. Newton fails next to the apex and the
  // crossings there round onto it, so the repair must move vertices back and report them kept.
  const auto drilled = expression_surface("max(x^2 - y^2 - z^2, x^2 + y^2 + z^2 - 1)");
  InitialSurfaceReport report;
  const SurfaceMesh m = initial_surface_mesh(*drilled, box(-1.5, -1.5, -1.5, 1.5, 1.5, 1.5), 0.25, &report);
  const MeshFacts f = examine(m, *drilled, report.kept);
  for (const auto& p : f.problems) BOOST_ERROR(p);
  BOOST_TEST(f.euler == 0);
  BOOST_TEST(f.volume > 0);
  BOOST_TEST(!report.kept.empty());
  BOOST_TEST(report.degenerate == 0u);
  BOOST_TEST(f.worst_residual <= 1e-12 * 3);
}

BOOST_AUTO_TEST_CASE(same_call_same_arrays) {
  for (const Case& c : cases()) {
    BOOST_TEST_CONTEXT(c.name) {
      const SurfaceMesh a = initial_surface_mesh(*c.surface, c.box, c.cell);
      const SurfaceMesh b = initial_surface_mesh(*c.surface, c.box, c.cell);
      BOOST_TEST(a.vertices.size() == b.vertices.size());
      BOOST_TEST((a.vertices == b.vertices));
      BOOST_TEST((a.triangles == b.triangles));
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_arguments_are_errors_that_say_why) {
  const auto s = sphere_surface(1);
  const Box3 good = box(-1.5, -1.5, -1.5, 1.5, 1.5, 1.5);
  const auto fails_with = [&](const std::function<void()>& call, const std::string& words) {
    try {
      call();
      BOOST_ERROR("no error; expected one about: " + words);
    } catch (const Error& e) {
      const std::string what = e.what();
      BOOST_TEST_INFO("message: " << what);
      BOOST_TEST(what.find(words) != std::string::npos);
    }
  };
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  for (const double cell : {0.0, -0.1, -0.0, inf, nan}) {
    fails_with([&] { (void)initial_surface_mesh(*s, good, cell); }, "cell size");
  }
  fails_with([&] { (void)initial_surface_mesh(*s, Box3{}, 0.1); }, "empty");
  fails_with([&] { (void)initial_surface_mesh(*s, box(1, -1, -1, -1, 1, 1), 0.1); }, "empty");
  fails_with([&] { (void)initial_surface_mesh(*s, box(nan, -1, -1, 1, 1, 1), 0.1); }, "empty or not finite");
  fails_with([&] { (void)initial_surface_mesh(*s, box(-1, -1, 0, 1, 1, 0), 0.1); }, "flat");
  fails_with([&] { (void)initial_surface_mesh(*s, box(-1e308, -1, -1, 1e308, 1, 1), 1); }, "flat or too large");
  fails_with([&] { (void)initial_surface_mesh(*s, good, 1e-3); }, "2^24");
  // 256^3 = 2^24 cubes is the limit: allowed; 257^3 is not.
  fails_with([&] { (void)initial_surface_mesh(*s, box(-2, -2, -2, 2, 2, 2), 4.0 / 257); }, "2^24");
  BOOST_CHECK_NO_THROW((void)initial_surface_mesh(*s, box(-2, -2, -2, 2, 2, 2), 4.0 / 256));
  fails_with([&] { (void)initial_surface_mesh(*s, box(5, 5, 5, 6, 6, 6), 0.1); }, "no surface found");
  fails_with([&] { (void)initial_surface_mesh(*s, box(-0.3, -0.3, -0.3, 0.3, 0.3, 0.3), 0.1); }, "no surface found");
  // A sphere between the grid's corners is missed.
  fails_with([&] { (void)initial_surface_mesh(*sphere_surface(0.01, {0.1, 0.1, 0.1}), good, 0.25); },
             "no surface found");
  fails_with([&] { (void)initial_surface_mesh(*s, box(0, -1.5, -1.5, 1.5, 1.5, 1.5), 0.1); }, "not inside the box");
  fails_with([&] { (void)initial_surface_mesh(*expression_surface("1/x + 2"), good, 0.25); }, "not finite");
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::test
