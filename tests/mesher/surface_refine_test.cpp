// refine_surface (Chew's Algorithm B on closed implicit surfaces), checked on its output alone by
// the independent checkers of support/surface_mesh_checks.hpp: closed, consistently oriented
// manifold with the input's Euler characteristic, outward, every angle at least the bound (decided
// exactly), every circumradius within the size bound, every vertex on the surface, determinism.
#include <boost/test/unit_test.hpp>

#include <gq/kernel/error.hpp>
#include <gq/kernel/expression.hpp>
#include <gq/kernel/surface.hpp>
#include <gq/mesher/surface_initial.hpp>
#include <gq/mesher/surface_refine.hpp>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "surface_mesh_checks.hpp"

namespace gq::testing {
namespace {

SurfaceMesh icosahedron(double r) {
  const double p = (1 + std::sqrt(5.0)) / 2;
  SurfaceMesh m;
  m.vertices = {{-1, p, 0}, {1, p, 0}, {-1, -p, 0}, {1, -p, 0}, {0, -1, p}, {0, 1, p},
                {0, -1, -p}, {0, 1, -p}, {p, 0, -1}, {p, 0, 1}, {-p, 0, -1}, {-p, 0, 1}};
  for (Point3& q : m.vertices) {
    const double l = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z);
    q = {r * q.x / l, r * q.y / l, r * q.z / l};
  }
  m.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},  {0, 7, 10}, {0, 10, 11}, {1, 5, 9}, {5, 11, 4},
                 {11, 10, 2}, {10, 7, 6}, {7, 1, 8},  {3, 9, 4},  {3, 4, 2},   {3, 2, 6}, {3, 6, 8},
                 {3, 8, 9},  {4, 9, 5},  {2, 4, 11}, {6, 2, 10}, {8, 6, 7},   {9, 8, 1}};
  return m;
}

// The torus (R, r) from its parametrization: an nu x nv grid of quads, each cut in two.
SurfaceMesh torus_grid(double R, double r, int nu, int nv) {
  SurfaceMesh m;
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * std::numbers::pi * i / nu, v = 2 * std::numbers::pi * j / nv;
      m.vertices.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
    }
  const auto id = [&](int i, int j) { return static_cast<std::uint32_t>(((i + nu) % nu) * nv + (j + nv) % nv); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  return m;
}

double circumradius(const Point3& a, const Point3& b, const Point3& c) {
  const Vector3 B = b - a, C = c - a, D = c - b, n = cross(B, C);
  return std::sqrt(dot(B, B) * dot(C, C) * dot(D, D) / (4 * dot(n, n)));
}

void check_refined(const char* name, const ImplicitSurface& s, const BigSurface& big, const SurfaceMesh& initial,
                   long long chi, double size, SurfaceOrder order = SurfaceOrder::worst_shape_first) {
  SurfaceQuality q;
  q.max_radius = size;
  q.order = order;
  SurfaceRefineReport report;
  const SurfaceMesh m = refine_surface(s, initial, q, &report);
  BOOST_TEST_MESSAGE(name << " size " << size << ": " << m.vertices.size() << " vertices, " << m.triangles.size()
                          << " triangles, " << report.inserted << " inserted (" << report.step1_splits
                          << " step 1 splits, " << report.edge_splits << " edge splits), " << report.flips << " flips (" << report.refused_flips << " refused), smallest "
                          << report.smallest_angle << " degrees, largest f " << report.largest_f << ", proven angle "
                          << report.proven_angle);
  const TopologyReport t = check_topology(m);
  BOOST_TEST_INFO(topology_summary(t));
  BOOST_TEST(t.closed_manifold);
  BOOST_TEST(t.oriented);
  BOOST_TEST(t.euler_characteristic == chi);
  BOOST_TEST(signed_volume(m) > 0);
  std::size_t against = 0;
  BOOST_TEST(normals_agree_with_gradient(m, s, against));
  BOOST_TEST(count_below(m, 30.0) == 0u);
  BOOST_TEST(report.all_pass);
  BOOST_TEST(report.failing == 0u);
  BOOST_TEST(report.budget_left == 0u);
  double largest = 0;
  for (const auto& tri : m.triangles)
    largest = std::max(largest, circumradius(m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]]));
  BOOST_TEST(largest <= size);
  // Every vertex on the surface (the inserted ones are certified surface circumcenters, the
  // marching tetrahedra's certified feet; the hand-made starts are rounded to about an ulp): the
  // distance along the gradient, in MPFR, on a sample of them.
  double far = 0;
  for (std::size_t v = 0; v < m.vertices.size(); v += 1 + m.vertices.size() / 400)
    far = std::max(far, vertex_distance(m.vertices[v], big));
  BOOST_TEST(far <= 1e-14);
  // Every initial vertex kept, in place.
  for (std::size_t v = 0; v < initial.vertices.size(); ++v) BOOST_TEST((m.vertices[v] == initial.vertices[v]));
  // Determinism.
  const SurfaceMesh again = refine_surface(s, initial, q);
  BOOST_TEST((again.vertices == m.vertices));
  BOOST_TEST((again.triangles == m.triangles));
}

}  // namespace

BOOST_AUTO_TEST_SUITE(surface_refine)

BOOST_AUTO_TEST_CASE(sphere_from_an_icosahedron) {
  const auto s = sphere_surface(1.0);
  for (const double size : {0.2, 0.05}) check_refined("sphere(1)", *s, big_sphere(1.0), icosahedron(1.0), 2, size);
}

BOOST_AUTO_TEST_CASE(torus_from_its_parameter_grid) {
  const auto s = torus_surface(1.0, 0.3);
  for (const double size : {0.1, 0.03}) check_refined("torus(1,0.3)", *s, big_torus(1.0, 0.3), torus_grid(1.0, 0.3, 24, 12), 0, size);
}

BOOST_AUTO_TEST_CASE(sphere_from_marching_tetrahedra) {
  const auto s = sphere_surface(1.0);
  const SurfaceMesh initial = initial_surface_mesh(*s, Box3{{-1.3, -1.3, -1.3}, {1.3, 1.3, 1.3}}, 0.5);
  check_refined("sphere(1) from marching tetrahedra", *s, big_sphere(1.0), initial, 2, 0.1);
}

// Marching tetrahedra's meshes of the torus and the genus-2 surface are crude (needles, steep
// triangles, circumcircles past the surface's features): the cases where a center lands away from
// its triangle, the surface in-circle test is not symmetric and a flip could make an edge twice.
BOOST_AUTO_TEST_CASE(torus_ellipsoid_and_genus_2_from_marching_tetrahedra) {
  const auto torus = torus_surface(1.0, 0.3);
  const SurfaceMesh t0 = initial_surface_mesh(*torus, Box3{{-1.4, -1.4, -0.4}, {1.4, 1.4, 0.4}}, 0.1);
  for (const double size : {0.1, 0.03}) check_refined("torus(1,0.3) from marching tetrahedra", *torus, big_torus(1.0, 0.3), t0, 0, size);
  check_refined("torus(1,0.3) from marching tetrahedra, largest first", *torus, big_torus(1.0, 0.3), t0, 0, 0.03,
                SurfaceOrder::largest_first);
  const auto ellipsoid = ellipsoid_surface(1.0, 0.7, 0.5);
  const SurfaceMesh e0 = initial_surface_mesh(*ellipsoid, Box3{{-1.2, -0.9, -0.7}, {1.2, 0.9, 0.7}}, 0.1);
  check_refined("ellipsoid(1,0.7,0.5) from marching tetrahedra", *ellipsoid, big_ellipsoid(1.0, 0.7, 0.5), e0, 2, 0.05);
  const auto genus2 = expression_surface("(x*(x-1)^2*(x-2) + y^2)^2 + z^2 - 0.03");
  const SurfaceMesh g0 = initial_surface_mesh(*genus2, Box3{{-0.25, -0.8, -0.3}, {2.25, 0.8, 0.3}}, 0.05);
  check_refined("genus 2 from marching tetrahedra", *genus2, big_surface(genus2), g0, -2, 0.05);
}

// Starts too crude for step 1 (the normal turns by more than pi / 2 over a circumcircle): a
// tetrahedron inscribed in the sphere, the torus from a 6 x 3 grid. Edges are split until the
// centers can be used.
BOOST_AUTO_TEST_CASE(starts_too_crude_for_step_1) {
  const auto sphere = sphere_surface(1.0);
  SurfaceMesh tetrahedron;
  const double k = 1 / std::sqrt(3.0);
  tetrahedron.vertices = {{k, k, k}, {k, -k, -k}, {-k, k, -k}, {-k, -k, k}};
  tetrahedron.triangles = {{0, 1, 2}, {0, 3, 1}, {0, 2, 3}, {1, 3, 2}};
  check_refined("sphere(1) from a tetrahedron", *sphere, big_sphere(1.0), tetrahedron, 2, 0.1);
  const auto torus = torus_surface(1.0, 0.3);
  check_refined("torus(1,0.3) from a 6 x 3 grid", *torus, big_torus(1.0, 0.3), torus_grid(1.0, 0.3, 6, 3), 0, 0.05);
  check_refined("torus(1,0.3) from an 8 x 4 grid", *torus, big_torus(1.0, 0.3), torus_grid(1.0, 0.3, 8, 4), 0, 0.05);
}

// A 3 x 3 or 4 x 3 grid of the torus is a torus, but its edges cut across the hole: subdivision
// cannot make it fine enough, and step 1 says so (a gq::Error, in bounded time) instead of
// refining without end.
BOOST_AUTO_TEST_CASE(a_start_that_cuts_across_the_surface_is_refused) {
  const auto torus = torus_surface(1.0, 0.3);
  SurfaceQuality q;
  q.max_radius = 0.05;
  for (const int nu : {3, 4}) BOOST_CHECK_THROW(refine_surface(*torus, torus_grid(1.0, 0.3, nu, 3), q), Error);
}

// A budget stops the refinement with a valid mesh and says so.
BOOST_AUTO_TEST_CASE(budget) {
  const auto s = torus_surface(1.0, 0.3);
  const SurfaceMesh initial = initial_surface_mesh(*s, Box3{{-1.4, -1.4, -0.4}, {1.4, 1.4, 0.4}}, 0.1);
  SurfaceQuality q;
  q.max_radius = 0.03;
  q.max_insertions = 100;
  SurfaceRefineReport report;
  const SurfaceMesh m = refine_surface(*s, initial, q, &report);
  BOOST_TEST(report.inserted == 100u);
  BOOST_TEST(m.vertices.size() == initial.vertices.size() + 100);
  BOOST_TEST(report.budget_left > 0u);
  BOOST_TEST(report.failing > 0u);
  BOOST_TEST(!report.all_pass);
  const TopologyReport t = check_topology(m);
  BOOST_TEST(t.closed_manifold);
  BOOST_TEST(t.oriented);
  BOOST_TEST(t.euler_characteristic == 0);
}

BOOST_AUTO_TEST_CASE(bad_input) {
  const auto s = sphere_surface(1.0);
  SurfaceQuality q;
  q.min_angle = 40;
  BOOST_CHECK_THROW(refine_surface(*s, icosahedron(1.0), q), Error);
  q.min_angle = 30;
  q.max_radius = 1e-15;  // finer than the certified centers resolve
  BOOST_CHECK_THROW(refine_surface(*s, icosahedron(1.0), q), Error);
  q.max_radius = 1.0;
  q.max_distance = 1e-14;
  BOOST_CHECK_THROW(refine_surface(*s, icosahedron(1.0), q), Error);
  SurfaceMesh open = icosahedron(1.0);
  open.triangles.pop_back();
  BOOST_CHECK_THROW(refine_surface(*s, open), Error);
  SurfaceMesh bad = icosahedron(1.0);
  bad.triangles[0][1] = 99;
  BOOST_CHECK_THROW(refine_surface(*s, bad), Error);
  SurfaceMesh flipped = icosahedron(1.0);
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  BOOST_CHECK_THROW(refine_surface(*s, flipped), Error);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::testing
