// refine_surface (Chew's Algorithm B on closed implicit surfaces), checked on its output alone by
// the independent checkers of support/surface_mesh_checks.hpp: closed, consistently oriented
// manifold with the input's Euler characteristic, outward, every angle at least the bound (decided
// exactly), every circumradius within the size bound, every vertex on the surface, determinism.
#include <boost/test/unit_test.hpp>

#include <gq/kernel/error.hpp>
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
                   long long chi, double size) {
  SurfaceQuality q;
  q.max_radius = size;
  SurfaceRefineReport report;
  const SurfaceMesh m = refine_surface(s, initial, q, &report);
  BOOST_TEST_MESSAGE(name << " size " << size << ": " << m.vertices.size() << " vertices, " << m.triangles.size()
                          << " triangles, " << report.inserted << " inserted, " << report.flips << " flips, smallest "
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
  BOOST_TEST(report.no_center + report.not_inserted + report.budget_left == 0u);
  double largest = 0;
  for (const auto& tri : m.triangles)
    largest = std::max(largest, circumradius(m.vertices[tri[0]], m.vertices[tri[1]], m.vertices[tri[2]]));
  BOOST_TEST(largest <= size);
  // Every vertex on the surface (the inserted ones are certified surface circumcenters, the
  // marching tetrahedra's are projected by Newton to about 64 ulps): the distance along the
  // gradient, in MPFR, on a sample of them.
  double far = 0;
  for (std::size_t v = 0; v < m.vertices.size(); v += 1 + m.vertices.size() / 400)
    far = std::max(far, vertex_distance(m.vertices[v], big));
  BOOST_TEST(far <= 1e-13);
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

BOOST_AUTO_TEST_CASE(bad_input) {
  const auto s = sphere_surface(1.0);
  SurfaceQuality q;
  q.min_angle = 40;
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
