// The checkers of tests/support/surface_mesh_checks.hpp on hand-built meshes, each check made to
// fail at least once: the octahedron and icosahedron (closed spheres), then a flipped, a removed and
// a duplicated triangle, two octahedra on one vertex, three triangles on one edge, a Moebius band,
// tori from quad grids and a double torus (their connected sum); angles of exact 60, 30-60-90, 45
// and 135 degree triangles against perturbed ones, the filter against an oracle near 30 degrees;
// distances to a sphere, an ellipsoid and a torus at known distances.
#include <gq/kernel/expression.hpp>
#include <gq/kernel/surface.hpp>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include <surface_mesh_checks.hpp>

namespace gq::testing {
namespace {

using Tri = std::array<std::uint32_t, 3>;

// 0: +x, 1: -x, 2: +y, 3: -y, 4: +z, 5: -z; the eight faces counterclockwise from outside.
SurfaceMesh octahedron(const Vector3& shift = {0, 0, 0}, double scale = 1.0) {
  SurfaceMesh m;
  m.vertices = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for (Point3& p : m.vertices) p = Point3{p.x * scale, p.y * scale, p.z * scale} + shift;
  for (std::uint32_t sx = 0; sx < 2; ++sx)
    for (std::uint32_t sy = 0; sy < 2; ++sy)
      for (std::uint32_t sz = 0; sz < 2; ++sz) {
        const std::uint32_t x = sx, y = 2 + sy, z = 4 + sz;
        if ((sx + sy + sz) % 2 == 0) {
          m.triangles.push_back({x, y, z});
        } else {
          m.triangles.push_back({x, z, y});
        }
      }
  return m;
}

// The twelve vertices (0, +-1, +-phi) and cyclic, on the unit sphere; the twenty faces outward.
SurfaceMesh icosahedron() {
  const double phi = (1 + std::sqrt(5.0)) / 2, s = 1 / std::sqrt(1 + phi * phi);
  SurfaceMesh m;
  for (const double a : {-1.0, 1.0})
    for (const double b : {-phi, phi}) {
      m.vertices.push_back({0, a * s, b * s});
      m.vertices.push_back({a * s, b * s, 0});
      m.vertices.push_back({b * s, 0, a * s});
    }
  const double edge2 = 4 * s * s;
  auto adjacent = [&](std::size_t i, std::size_t j) {
    const Vector3 d = m.vertices[i] - m.vertices[j];
    return std::fabs(dot(d, d) - edge2) < 1e-9;
  };
  for (std::uint32_t i = 0; i < 12; ++i)
    for (std::uint32_t j = i + 1; j < 12; ++j)
      for (std::uint32_t k = j + 1; k < 12; ++k) {
        if (!adjacent(i, j) || !adjacent(j, k) || !adjacent(i, k)) continue;
        const Point3 &a = m.vertices[i], &b = m.vertices[j], &c = m.vertices[k];
        const bool outward = dot(cross(b - a, c - a), Vector3{a.x, a.y, a.z}) > 0;
        m.triangles.push_back(outward ? Tri{i, j, k} : Tri{i, k, j});
      }
  return m;
}

// The torus around the z axis from an n x m grid of (u, v) angles, each quad split in two;
// (du x dv) points outward, so counterclockwise quads in (u, v) are counterclockwise from outside.
SurfaceMesh torus_grid(std::uint32_t n, std::uint32_t m, double big_r, double small_r) {
  SurfaceMesh t;
  auto id = [&](std::uint32_t i, std::uint32_t j) { return (i % n) * m + (j % m); };
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = 0; j < m; ++j) {
      const double u = 2 * std::numbers::pi * i / n, v = 2 * std::numbers::pi * j / m;
      const double rho = big_r + small_r * std::cos(v);
      t.vertices.push_back({rho * std::cos(u), rho * std::sin(u), small_r * std::sin(v)});
    }
  for (std::uint32_t i = 0; i < n; ++i)
    for (std::uint32_t j = 0; j < m; ++j) {
      const std::uint32_t p00 = id(i, j), p10 = id(i + 1, j), p11 = id(i + 1, j + 1), p01 = id(i, j + 1);
      t.triangles.push_back({p00, p10, p11});
      t.triangles.push_back({p00, p11, p01});
    }
  return t;
}

// Appends b to a, b's vertex `from` becoming a's vertex `to` for each pair in `identify`.
void append(SurfaceMesh& a, const SurfaceMesh& b,
            const std::vector<std::pair<std::uint32_t, std::uint32_t>>& identify = {}) {
  std::vector<std::uint32_t> map(b.vertices.size(), UINT32_MAX);
  for (const auto& [from, to] : identify) map[from] = to;
  for (std::uint32_t i = 0; i < b.vertices.size(); ++i) {
    if (map[i] != UINT32_MAX) continue;
    map[i] = static_cast<std::uint32_t>(a.vertices.size());
    a.vertices.push_back(b.vertices[i]);
  }
  for (const Tri& t : b.triangles) a.triangles.push_back({map[t[0]], map[t[1]], map[t[2]]});
}

SurfaceMesh reversed(SurfaceMesh m) {
  for (Tri& t : m.triangles) std::swap(t[1], t[2]);
  return m;
}

SurfaceMesh single(const Point3& a, const Point3& b, const Point3& c) {
  SurfaceMesh m;
  m.vertices = {a, b, c};
  m.triangles = {{0, 1, 2}};
  return m;
}

// ---- topology --------------------------------------------------------------------------------

void check_closed_sphere(const SurfaceMesh& m, std::size_t v, std::size_t e, std::size_t f) {
  const TopologyReport r = check_topology(m);
  BOOST_TEST_INFO(topology_summary(r));
  BOOST_TEST(r.closed_manifold);
  BOOST_TEST(r.oriented);
  BOOST_TEST(r.orientable);
  BOOST_TEST(r.indices_valid);
  BOOST_TEST(r.problems.empty());
  BOOST_TEST(r.problem_count == 0u);
  BOOST_TEST(r.used_vertices == v);
  BOOST_TEST(r.edges == e);
  BOOST_TEST(r.triangles == f);
  BOOST_TEST(r.euler_characteristic == 2);
  BOOST_TEST(r.components == 1u);
  BOOST_TEST(r.genus == 0);
  BOOST_TEST(r.component_genus == std::vector<int>{0});
  BOOST_TEST(r.boundary_edges == 0u);
  BOOST_TEST(r.boundary_loops.empty());
  BOOST_TEST(r.boundary_vertices == 0u);
}

BOOST_AUTO_TEST_SUITE(surface_mesh_checks)

BOOST_AUTO_TEST_CASE(octahedron_and_icosahedron_are_closed_oriented_spheres) {
  check_closed_sphere(octahedron(), 6, 12, 8);
  check_closed_sphere(icosahedron(), 12, 30, 20);
  // Reversed everywhere: still consistently oriented (inward), same topology.
  check_closed_sphere(reversed(icosahedron()), 12, 30, 20);
}

BOOST_AUTO_TEST_CASE(one_flipped_triangle_breaks_the_orientation_only) {
  SurfaceMesh m = octahedron();
  std::swap(m.triangles[3][1], m.triangles[3][2]);
  const TopologyReport r = check_topology(m);
  BOOST_TEST_INFO(topology_summary(r));
  BOOST_TEST(r.closed_manifold);
  BOOST_TEST(!r.oriented);
  BOOST_TEST(r.orientable);  // flipping it back would do
  BOOST_TEST(r.misoriented_edges == 3u);
  BOOST_TEST(r.problem_count == 3u);
  BOOST_TEST(r.genus == 0);
}

BOOST_AUTO_TEST_CASE(one_removed_triangle_leaves_a_boundary_loop_of_three) {
  SurfaceMesh m = icosahedron();
  m.triangles.erase(m.triangles.begin() + 7);
  const TopologyReport r = check_topology(m);
  BOOST_TEST_INFO(topology_summary(r));
  BOOST_TEST(!r.closed_manifold);
  BOOST_TEST(r.oriented);
  BOOST_TEST(r.orientable);
  BOOST_TEST(r.boundary_edges == 3u);
  BOOST_TEST(r.boundary_edge_list.size() == 3u);
  BOOST_TEST(r.boundary_loops == std::vector<std::size_t>{3});
  BOOST_TEST(r.boundary_vertices == 3u);
  BOOST_TEST(r.nonmanifold_vertices == 0u);
  BOOST_TEST(r.euler_characteristic == 1);
  BOOST_TEST(r.genus == -1);
  BOOST_TEST(r.component_genus.empty());
  BOOST_TEST(r.problems.empty());  // a boundary is no defect in itself
  // The listed boundary edges run opposite to the removed triangle's edges.
  const Tri gone = icosahedron().triangles[7];
  for (const auto& e : r.boundary_edge_list) {
    bool found = false;
    for (std::size_t i = 0; i < 3; ++i) found = found || (e[0] == gone[(i + 1) % 3] && e[1] == gone[i]);
    BOOST_TEST(found);
  }
}

BOOST_AUTO_TEST_CASE(an_open_square_with_an_unused_vertex) {
  SurfaceMesh m = octahedron();
  std::erase_if(m.triangles, [](const Tri& t) { return t[0] == 5 || t[1] == 5 || t[2] == 5; });
  const TopologyReport r = check_topology(m);
  BOOST_TEST_INFO(topology_summary(r));
  BOOST_TEST(m.triangles.size() == 4u);
  BOOST_TEST(r.unused_vertices == 1u);
  BOOST_TEST(r.used_vertices == 5u);
  BOOST_TEST(r.problem_count == 1u);  // the unused vertex
  BOOST_TEST(r.boundary_loops == std::vector<std::size_t>{4});
  BOOST_TEST(r.boundary_vertices == 4u);
  BOOST_TEST(r.euler_characteristic == 1);
  BOOST_TEST(r.oriented);
  BOOST_TEST(!r.closed_manifold);
}

BOOST_AUTO_TEST_CASE(duplicated_triangles_are_found_in_either_orientation) {
  for (const bool flip : {false, true}) {
    SurfaceMesh m = octahedron();
    Tri copy = m.triangles[2];
    if (flip) std::swap(copy[0], copy[1]);
    m.triangles.push_back(copy);
    const TopologyReport r = check_topology(m);
    BOOST_TEST_INFO(topology_summary(r));
    BOOST_TEST(r.duplicate_triangles == 1u);
    BOOST_TEST(r.nonmanifold_edges == 3u);  // each of its edges carries three triangles
    BOOST_TEST(!r.closed_manifold);
    BOOST_TEST(!r.oriented);
    BOOST_TEST(!r.orientable);
    BOOST_TEST(r.genus == -1);
    BOOST_TEST(!r.problems.empty());
  }
}

BOOST_AUTO_TEST_CASE(two_octahedra_on_one_vertex_are_not_vertex_manifold) {
  SurfaceMesh m = octahedron();
  append(m, octahedron({2, 0, 0}), {{1, 0}});  // the second's -x is the first's +x
  const TopologyReport r = check_topology(m);
  BOOST_TEST_INFO(topology_summary(r));
  BOOST_TEST(r.used_vertices == 11u);
  BOOST_TEST(r.boundary_edges == 0u);
  BOOST_TEST(r.nonmanifold_edges == 0u);  // every edge is used twice...
  BOOST_TEST(r.misoriented_edges == 0u);
  BOOST_TEST(r.oriented);
  BOOST_TEST(r.nonmanifold_vertices == 1u);  // ...but vertex 0 has two fans
  BOOST_TEST(!r.closed_manifold);
  BOOST_TEST(r.components == 1u);
  BOOST_TEST(r.euler_characteristic == 3);
  BOOST_TEST(r.genus == -1);
  BOOST_TEST(r.problem_count == 1u);
}

BOOST_AUTO_TEST_CASE(two_separate_spheres_are_two_components) {
  SurfaceMesh m = octahedron();
  append(m, icosahedron());
  const TopologyReport r = check_topology(m);
  BOOST_TEST_INFO(topology_summary(r));
  BOOST_TEST(r.closed_manifold);
  BOOST_TEST(r.components == 2u);
  BOOST_TEST(r.component_euler == (std::vector<long long>{2, 2}));
  BOOST_TEST(r.component_genus == (std::vector<int>{0, 0}));
  BOOST_TEST(r.euler_characteristic == 4);
  BOOST_TEST(r.genus == 0);
}

BOOST_AUTO_TEST_CASE(three_triangles_on_one_edge_make_it_nonmanifold) {
  SurfaceMesh m;
  m.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, -1, 0}};
  m.triangles = {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}};
  const TopologyReport r = check_topology(m);
  BOOST_TEST_INFO(topology_summary(r));
  BOOST_TEST(r.nonmanifold_edges == 1u);
  BOOST_TEST(r.nonmanifold_vertices == 2u);
  BOOST_TEST(r.boundary_edges == 6u);
  BOOST_TEST(!r.oriented);  // 0->1 is traversed twice
  BOOST_TEST(!r.orientable);
  BOOST_TEST(!r.closed_manifold);
}

BOOST_AUTO_TEST_CASE(a_moebius_band_is_not_orientable) {
  // Five vertices, triangles (i, i+1, i+2): the edges (i, i+1) are shared, traversed the same way.
  SurfaceMesh m;
  for (int i = 0; i < 5; ++i) m.vertices.push_back({std::cos(i * 1.25), std::sin(i * 1.25), 0});
  for (std::uint32_t i = 0; i < 5; ++i) m.triangles.push_back({i, (i + 1) % 5, (i + 2) % 5});
  const TopologyReport r = check_topology(m);
  BOOST_TEST_INFO(topology_summary(r));
  BOOST_TEST(!r.orientable);
  BOOST_TEST(!r.oriented);
  BOOST_TEST(r.misoriented_edges == 5u);
  BOOST_TEST(r.boundary_loops == std::vector<std::size_t>{5});
  BOOST_TEST(r.boundary_vertices == 5u);
  BOOST_TEST(r.nonmanifold_vertices == 0u);
  BOOST_TEST(r.euler_characteristic == 0);
}

BOOST_AUTO_TEST_CASE(invalid_and_degenerate_triangles_are_reported_and_left_out) {
  SurfaceMesh m = octahedron();
  m.vertices.push_back({7, 7, 7});  // unused
  m.triangles.push_back({0, 1, 99});
  m.triangles.push_back({2, 2, 3});
  const TopologyReport r = check_topology(m);
  BOOST_TEST_INFO(topology_summary(r));
  BOOST_TEST(!r.indices_valid);
  BOOST_TEST(r.invalid_triangles == 1u);
  BOOST_TEST(r.degenerate_triangles == 1u);
  BOOST_TEST(r.unused_vertices == 1u);
  BOOST_TEST(r.problem_count == 3u);
  BOOST_TEST(!r.closed_manifold);
  BOOST_TEST(r.euler_characteristic == 2);  // of the eight good triangles
  BOOST_TEST(r.oriented);
  BOOST_TEST(check_topology(SurfaceMesh{}).problem_count == 1u);  // no triangles
  BOOST_TEST(!check_topology(SurfaceMesh{}).closed_manifold);
}

BOOST_AUTO_TEST_CASE(tori_from_quad_grids_have_genus_one) {
  for (const auto& [n, m] : {std::pair<std::uint32_t, std::uint32_t>{3, 3}, {8, 5}, {16, 9}}) {
    const SurfaceMesh t = torus_grid(n, m, 2.0, 0.5);
    const TopologyReport r = check_topology(t);
    BOOST_TEST_INFO(n << " x " << m << ": " << topology_summary(r));
    BOOST_TEST(r.closed_manifold);
    BOOST_TEST(r.oriented);
    BOOST_TEST(r.problems.empty());
    BOOST_TEST(r.edges == 3u * n * m);
    BOOST_TEST(r.euler_characteristic == 0);
    BOOST_TEST(r.genus == 1);
    BOOST_TEST(r.component_genus == std::vector<int>{1});
  }
}

BOOST_AUTO_TEST_CASE(the_connected_sum_of_two_tori_has_genus_two) {
  // Remove the quad (0, 0) from each torus and glue the two square holes, reversing one.
  SurfaceMesh a = torus_grid(6, 4, 2.0, 0.5), b = torus_grid(5, 4, 2.0, 0.5);
  for (Point3& p : b.vertices) p.x += 10;
  a.triangles.erase(a.triangles.begin(), a.triangles.begin() + 2);
  b.triangles.erase(b.triangles.begin(), b.triangles.begin() + 2);
  // (i, j) is i * 4 + j in both: p00 = 0, p10 = 4, p11 = 5, p01 = 1.
  append(a, b, {{0, 0}, {1, 4}, {5, 5}, {4, 1}});
  const TopologyReport r = check_topology(a);
  BOOST_TEST_INFO(topology_summary(r));
  BOOST_TEST(r.closed_manifold);
  BOOST_TEST(r.oriented);
  BOOST_TEST(r.used_vertices == 40u);
  BOOST_TEST(r.euler_characteristic == -2);
  BOOST_TEST(r.genus == 2);
}

// ---- volume and normals ------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(signed_volume_is_exact_and_positive_outward) {
  BOOST_TEST(signed_volume(octahedron()) == 4.0 / 3.0);
  BOOST_TEST(signed_volume(reversed(octahedron())) == -4.0 / 3.0);
  // Far from the origin the sum cancels massively; exact arithmetic does not mind.
  BOOST_TEST(signed_volume(octahedron({0x1p40, -3 * 0x1p20, 0.5})) == 4.0 / 3.0);
  BOOST_TEST(signed_volume(octahedron({0, 0, 0}, 0x1p-300)) == std::ldexp(4.0 / 3.0, -900));
  SurfaceMesh flipped = octahedron();
  std::swap(flipped.triangles[0][1], flipped.triangles[0][2]);
  BOOST_TEST(signed_volume(flipped) == 1.0);
  // Icosahedron of circumradius 1: edge a = 4 / sqrt(10 + 2 sqrt 5), volume 5 (3 + sqrt 5) a^3 / 12.
  const double a = 4 / std::sqrt(10 + 2 * std::sqrt(5.0));
  BOOST_TEST(signed_volume(icosahedron()) == 5 * (3 + std::sqrt(5.0)) * a * a * a / 12,
             boost::test_tools::tolerance(1e-14));
  const double torus = signed_volume(torus_grid(32, 16, 2.0, 0.5));
  BOOST_TEST(torus > 0);
  BOOST_TEST(torus == 2 * std::numbers::pi * std::numbers::pi * 2.0 * 0.25, boost::test_tools::tolerance(0.05));
  BOOST_TEST(signed_volume(SurfaceMesh{}) == 0.0);
}

BOOST_AUTO_TEST_CASE(normals_agree_with_the_gradient_outward) {
  std::size_t bad = 99;
  const auto sphere = sphere_surface(1.0);
  BOOST_TEST(normals_agree_with_gradient(octahedron(), *sphere, bad));
  BOOST_TEST(bad == 0u);
  BOOST_TEST(normals_agree_with_gradient(icosahedron(), big_sphere(1.0), bad));
  BOOST_TEST(bad == 0u);
  SurfaceMesh flipped = icosahedron();
  std::swap(flipped.triangles[4][1], flipped.triangles[4][2]);
  BOOST_TEST(!normals_agree_with_gradient(flipped, *sphere, bad));
  BOOST_TEST(bad == 1u);
  BOOST_TEST(!normals_agree_with_gradient(flipped, big_sphere(1.0), bad));
  BOOST_TEST(bad == 1u);

  const SurfaceMesh t = torus_grid(24, 12, 2.0, 0.5);
  BOOST_TEST(normals_agree_with_gradient(t, *torus_surface(2.0, 0.5), bad));
  BOOST_TEST(bad == 0u);
  BOOST_TEST(normals_agree_with_gradient(t, big_torus(2.0, 0.5), bad));
  BOOST_TEST(bad == 0u);
  BOOST_TEST(!normals_agree_with_gradient(reversed(t), *torus_surface(2.0, 0.5), bad));
  BOOST_TEST(bad == t.triangles.size());
  // A tight angle bound: the octahedron's face normals are 54.7 degrees off the sphere's gradient at
  // the vertices but parallel to it at the centroids' projections.
  BOOST_TEST(normals_agree_with_gradient(octahedron(), *sphere, bad, 1e-3));
  // The torus grid's normals deviate by a few degrees.
  BOOST_TEST(normals_agree_with_gradient(t, big_torus(2.0, 0.5), bad, 30.0));
  BOOST_TEST(!normals_agree_with_gradient(t, big_torus(2.0, 0.5), bad, 0.01));
  BOOST_TEST(bad > 0u);
}

// ---- angles ----------------------------------------------------------------------------------

// The oracle: the angle at a below theta, straight from the definition in rationals.
bool oracle_corner_below(const Point3& a, const Point3& b, const Point3& c, double cos2, int cos_sign) {
  const mpq_class u[3] = {mpq_class(b.x) - a.x, mpq_class(b.y) - a.y, mpq_class(b.z) - a.z};
  const mpq_class v[3] = {mpq_class(c.x) - a.x, mpq_class(c.y) - a.y, mpq_class(c.z) - a.z};
  const mpq_class d = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  const mpq_class l = (u[0] * u[0] + u[1] * u[1] + u[2] * u[2]) * (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  // cos(angle) > cos(theta): d / sqrt(l) > sign * sqrt(cos2).
  const mpq_class lhs = d * d, rhs = mpq_class(cos2) * l;
  if (cos_sign > 0) return d > 0 && lhs > rhs;
  if (cos_sign == 0) return d > 0;
  return d >= 0 || lhs < rhs;
}

BOOST_AUTO_TEST_CASE(an_equilateral_triangle_has_three_sixty_degree_angles) {
  const SurfaceMesh m = single({1, 0, 0}, {0, 1, 0}, {0, 0, 1});
  const AngleStats s = angle_stats(m);
  BOOST_TEST(s.triangles == 1u);
  BOOST_TEST(s.min_angle == 60.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(s.max_angle == 60.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(s.mean_min_angle == 60.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(s.min_angle_histogram[11] == 1u);
  std::size_t exact = 0;
  BOOST_TEST(count_below(m, 60.0, &exact) == 0u);  // exactly 60: not below
  BOOST_TEST(exact == 3u);                         // every corner is a tie for the filter
  BOOST_TEST(count_below(m, 60.000001) == 1u);
  BOOST_TEST(count_below(m, 59.999999) == 0u);
  BOOST_TEST(count_below(m, 30.0) == 0u);
  // The octahedron: eight of them.
  const AngleStats o = angle_stats(octahedron());
  BOOST_TEST(o.min_angle == 60.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(o.min_angle_histogram[11] == 8u);
  BOOST_TEST(count_below(octahedron(), 60.0) == 0u);
}

BOOST_AUTO_TEST_CASE(an_exact_thirty_degree_angle_is_not_below_thirty) {
  // u = (2, 1, 1), v = (2, 2, 0): u . v = |u|^2 = 6, |v|^2 = 8, so cos^2 = 36 / 48 = 3/4 at a, and
  // a right angle at b: a 30-60-90 triangle with integer vertices.
  for (const Vector3 shift : {Vector3{0, 0, 0}, Vector3{0.5, -3, 1024}, Vector3{0x1p30, 0x1p-20, -7}}) {
    const Point3 a = Point3{0, 0, 0} + shift, b = Point3{2, 1, 1} + shift, c = Point3{2, 2, 0} + shift;
    const SurfaceMesh m = single(a, b, c);
    std::size_t exact = 0;
    BOOST_TEST(count_below(m, 30.0, &exact) == 0u);
    BOOST_TEST(exact >= 1u);
    const AngleStats s = angle_stats(m);
    BOOST_TEST(s.min_angle == 30.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(s.max_angle == 90.0, boost::test_tools::tolerance(1e-9));
    BOOST_TEST(s.min_angle_histogram[6] == 1u);  // [30, 35), decided exactly
    // c moved by 2^-20 u (exact in doubles): a slightly smaller angle at a (and obtuse at b); by
    // -2^-20 u: larger.
    const double e = 0x1p-20;
    const Point3 closer = c + e * (b - a), farther = c + (-e) * (b - a);
    BOOST_TEST(count_below(single(a, b, closer), 30.0) == 1u);
    BOOST_TEST(count_below(single(a, b, farther), 30.0) == 0u);
    BOOST_TEST(angle_stats(single(a, b, closer)).min_angle_histogram[5] == 1u);
    // The right angle at b, and the branches theta = 90 and theta > 90.
    BOOST_TEST(!corner_angle_below(b, c, a, 90.0));
    BOOST_TEST(corner_angle_below(b, c, a, 90.000001));
    BOOST_TEST(!corner_angle_below(b, c, a, 89.999999));
    BOOST_TEST(!corner_angle_below(b, closer, a, 90.0));  // obtuse
    BOOST_TEST(corner_angle_below(b, farther, a, 90.0));  // acute
    BOOST_TEST(corner_angle_below(b, closer, a, 90.001));
    BOOST_TEST(corner_angle_below(b, c, a, 120.0));
    BOOST_TEST(corner_angle_below(c, a, b, 60.000001));
    BOOST_TEST(!corner_angle_below(c, a, b, 60.0));
  }
}

BOOST_AUTO_TEST_CASE(the_table_angles_are_exact_at_45_and_135) {
  const Point3 o{0, 0, 0}, x{1, 0, 0}, d{1, 1, 0}, back{-1, 1, 0};
  BOOST_TEST(!corner_angle_below(o, x, d, 45.0));
  BOOST_TEST(corner_angle_below(o, x, d, 45.000001));
  BOOST_TEST(!corner_angle_below(o, x, back, 135.0));
  BOOST_TEST(corner_angle_below(o, x, back, 135.000001));
  BOOST_TEST(!corner_angle_below(o, x, back, 134.999999));
  BOOST_TEST(angle_threshold(30).cos2 == 0.75);
  BOOST_TEST(angle_threshold(150).cos_sign == -1);
  BOOST_TEST(
      angle_threshold(20.7).cos2 == std::cos(20.7 * std::numbers::pi / 180) * std::cos(20.7 * std::numbers::pi / 180),
      boost::test_tools::tolerance(1e-15));
  BOOST_CHECK_THROW(angle_threshold(-1), std::invalid_argument);
  BOOST_CHECK_THROW(angle_threshold(180.5), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(degenerate_triangles_have_angles_zero_and_one_eighty) {
  const SurfaceMesh collinear = single({0, 0, 0}, {1, 0, 0}, {3, 0, 0});
  const AngleStats s = angle_stats(collinear);
  BOOST_TEST(s.min_angle == 0.0);
  BOOST_TEST(s.max_angle == 180.0, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(s.min_angle_histogram[0] == 1u);
  BOOST_TEST(count_below(collinear, 0.001) == 1u);
  const SurfaceMesh repeated = single({0, 0, 0}, {0, 0, 0}, {1, 0, 0});
  BOOST_TEST(count_below(repeated, 1.0) == 1u);
  BOOST_TEST(count_below(repeated, 0.0) == 0u);
  BOOST_TEST(angle_stats(repeated).min_angle_histogram[0] == 1u);
  BOOST_TEST(std::isnan(angle_stats(SurfaceMesh{}).min_angle));
}

BOOST_AUTO_TEST_CASE(the_angle_filter_agrees_with_exact_rationals) {
  // Against the oracle above: random triangles; 30-60-90 triangles translated by random doubles
  // (their differences are exact, their angles exact or within ulps of 30, 60 and 90); and 30-60-90
  // triangles in a random frame, rounded (angles within about 1e-16 of 30, 60 and 90, differences
  // inexact): the filter's hard cases.
  std::mt19937_64 rng(20260113);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  auto random_unit = [&] {
    for (;;) {
      const Vector3 v{unit(rng), unit(rng), unit(rng)};
      const double l = length(v);
      if (l > 0.1 && l < 1) return (1 / l) * v;
    }
  };
  std::size_t exact_total = 0, cases = 0;
  for (int k = 0; k < 6000; ++k) {
    Point3 a, b, c;
    if (k % 3 == 0) {
      a = {unit(rng), unit(rng), unit(rng)};
      b = {unit(rng), unit(rng), unit(rng)};
      c = {unit(rng), unit(rng), unit(rng)};
    } else if (k % 3 == 1) {
      const double scale = std::ldexp(1.0, static_cast<int>(rng() % 40) - 20);
      const Vector3 t{unit(rng) * scale * 8, unit(rng) * scale * 8, unit(rng) * scale * 8};
      a = Point3{0, 0, 0} + t;
      b = Point3{2 * scale, scale, scale} + t;
      c = Point3{2 * scale, 2 * scale, 0} + t;
    } else {
      const Vector3 e1 = random_unit(), r = random_unit();
      const Vector3 e2 = (1 / length(r + (-dot(r, e1)) * e1)) * (r + (-dot(r, e1)) * e1);
      const double s = std::ldexp(1.0 + unit(rng) / 2, static_cast<int>(rng() % 20) - 10);
      a = {unit(rng), unit(rng), unit(rng)};
      b = a + (std::sqrt(3.0) * s) * e1;
      c = a + (std::sqrt(3.0) * s) * e1 + s * e2;
    }
    for (const double degrees : {30.0, 20.7, 60.0, 90.0, 135.0}) {
      const AngleThreshold th = angle_threshold(degrees);
      for (int corner = 0; corner < 3; ++corner) {
        const Point3 p[3] = {a, b, c};
        const Point3 &x = p[corner], &y = p[(corner + 1) % 3], &z = p[(corner + 2) % 3];
        ++cases;
        if (corner_angle_below(x, y, z, th, &exact_total) != oracle_corner_below(x, y, z, th.cos2, th.cos_sign)) {
          BOOST_ERROR("filter and oracle disagree at corner " << corner << " of triangle " << k << " for " << degrees);
        }
      }
    }
  }
  BOOST_TEST_MESSAGE("angle filter: " << exact_total << " of " << cases << " corners decided in rationals");
  BOOST_TEST(exact_total > 0u);
  BOOST_TEST(exact_total < cases / 3);
}

// ---- distances -------------------------------------------------------------------------------

BOOST_AUTO_TEST_CASE(distances_to_a_sphere_are_exact) {
  const BigSurface unit = big_sphere(1.0);
  BOOST_TEST(vertex_distance({1.5, 0, 0}, unit) == 0.5);
  BOOST_TEST(vertex_distance({0, 0, -0.25}, unit) == 0.75);
  BOOST_TEST(vertex_distance({2, 3, 6}, unit) == 6.0);  // |p| = 7
  BOOST_TEST(vertex_distance({1, 0, 0}, unit) == 0.0);
  BOOST_TEST(vertex_distance({0.5, 0.5, 0.5}, unit) == 1 - std::sqrt(0.75), boost::test_tools::tolerance(1e-15));
  BOOST_TEST(vertex_distance({3, 1, 1}, big_sphere(2.0, {1, 1, 1})) == 0.0);
  BOOST_TEST(std::isnan(vertex_distance({1, 1, 1}, big_sphere(2.0, {1, 1, 1}))));  // no gradient at the center
  // Through the library's MPFR enclosures: the same numbers.
  const auto lib = big_surface(sphere_surface(1.0));
  for (const Point3 p : {Point3{1.5, 0, 0}, Point3{2, 3, 6}, Point3{0.3, -0.4, 0.5}, Point3{0.6, 0.8, 1e-9}})
    BOOST_TEST(vertex_distance(p, lib) == vertex_distance(p, unit), boost::test_tools::tolerance(1e-15));
  BOOST_TEST(vertex_distance({0.3, 0.2, 0.1}, *sphere_surface(1.0)) == vertex_distance({0.3, 0.2, 0.1}, unit),
             boost::test_tools::tolerance(1e-15));
  // Vertices rounded onto the sphere are within an ulp or so.
  for (const Point3& v : icosahedron().vertices) BOOST_TEST(vertex_distance(v, unit) < 1e-15);
}

BOOST_AUTO_TEST_CASE(distances_to_an_ellipsoid_and_a_torus) {
  const BigSurface e = big_ellipsoid(1, 2, 3);
  BOOST_TEST(vertex_distance({0, 2.5, 0}, e) == 0.5, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(vertex_distance({0, 0, 2}, e) == 1.0, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(vertex_distance({1.25, 0, 0}, e) == 0.25, boost::test_tools::tolerance(1e-15));
  const auto text = big_surface(expression_surface("x^2 + y^2/4 + z^2/9 - 1"));
  BOOST_TEST(vertex_distance({0, 2.5, 0}, text) == 0.5, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(vertex_distance({0.3, 1.1, -2.2}, text) == vertex_distance({0.3, 1.1, -2.2}, e),
             boost::test_tools::tolerance(1e-14));

  // Torus R = 2, r = 0.5: on the x and y axes the gradient line is the axis.
  const BigSurface t = big_torus(2.0, 0.5);
  BOOST_TEST(vertex_distance({2.75, 0, 0}, t) == 0.25, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(vertex_distance({1.25, 0, 0}, t) == 0.25, boost::test_tools::tolerance(1e-15));  // in the hole
  BOOST_TEST(vertex_distance({1.75, 0, 0}, t) == 0.25, boost::test_tools::tolerance(1e-15));  // inside the tube
  BOOST_TEST(vertex_distance({0, -2.5625, 0}, t) == 0.0625, boost::test_tools::tolerance(1e-15));
  // Off the axes the gradient line is tilted a little: within O(d^2) of the Euclidean distance d.
  for (const double d : {1e-3, 1e-5}) {
    const double v = 0.7, rr = 0.5 + d;
    const Point3 p{2 + rr * std::cos(v), 0, rr * std::sin(v)};
    BOOST_TEST(std::fabs(vertex_distance(p, t) - d) < 10 * d * d);
  }
  const auto lib = big_surface(torus_surface(2.0, 0.5));
  BOOST_TEST(vertex_distance({1.3, 1.2, 0.3}, lib) == vertex_distance({1.3, 1.2, 0.3}, t),
             boost::test_tools::tolerance(1e-14));
  // Grid vertices rounded onto the torus.
  double worst = 0;
  for (const Point3& p : torus_grid(16, 9, 2.0, 0.5).vertices) worst = std::max(worst, vertex_distance(p, t));
  BOOST_TEST(worst < 1e-15);
}

BOOST_AUTO_TEST_CASE(triangle_distances_sampled_and_exact_for_the_sphere) {
  // Octahedron and icosahedron on the unit sphere: the farthest point of a face is its centroid,
  // at 1 - (inradius / circumradius), which the samples include.
  const double octa = 1 - 1 / std::sqrt(3.0);
  BOOST_TEST(max_distance_to_sphere(octahedron(), 1.0) == octa, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(max_distance_to_surface(octahedron(), big_sphere(1.0)) == octa, boost::test_tools::tolerance(1e-15));
  BOOST_TEST(max_distance_to_surface(octahedron(), big_sphere(1.0), 1) == octa, boost::test_tools::tolerance(1e-15));
  const double ico = 1 - std::sqrt((5 + 2 * std::sqrt(5.0)) / 15);
  std::size_t where = 99;
  BOOST_TEST(max_distance_to_sphere(icosahedron(), 1.0, {0, 0, 0}, &where) == ico, boost::test_tools::tolerance(1e-14));
  BOOST_TEST(where < 20u);
  BOOST_TEST(max_distance_to_surface(icosahedron(), big_sphere(1.0), 6, &where) == ico,
             boost::test_tools::tolerance(1e-14));
  // Shifted sphere and mesh together.
  BOOST_TEST(max_distance_to_sphere(octahedron({5, -2, 1}), 1.0, {5, -2, 1}) == octa,
             boost::test_tools::tolerance(1e-14));

  // A triangle through the center: the exact maximum is r (at the center); the samples miss it,
  // since none lands on the center (where the gradient vanishes anyway).
  const SurfaceMesh across = single({-1, -1, 0}, {1, -1, 0}, {0, 1, 0});
  BOOST_TEST(max_distance_to_sphere(across, 1.0) == 1.0);
  const double sampled = max_distance_to_surface(across, big_sphere(1.0));
  BOOST_TEST(sampled < 1.0);
  BOOST_TEST(sampled > 0.5);
  // A triangle outside the sphere: vertices at 3, 4 and sqrt(10) from the center.
  const SurfaceMesh outside = single({3, 0, 0}, {4, 0, 0}, {3, 1, 0});
  BOOST_TEST(max_distance_to_sphere(outside, 1.0) == 3.0);
  BOOST_TEST(max_distance_to_surface(outside, big_sphere(1.0)) == 3.0);

  // A torus grid: sampled, so a finer grid (a superset of the points) never reports less.
  const SurfaceMesh t = torus_grid(16, 9, 2.0, 0.5);
  const BigSurface torus = big_torus(2.0, 0.5);
  const double d6 = max_distance_to_surface(t, torus, 6), d2 = max_distance_to_surface(t, torus, 2),
               d12 = max_distance_to_surface(t, torus, 12);
  BOOST_TEST_MESSAGE("torus 16 x 9: sampled distance " << d2 << " (grid 2), " << d6 << " (6), " << d12 << " (12)");
  BOOST_TEST(d2 > 0.0);
  BOOST_TEST(d6 >= d2 - 1e-15);
  BOOST_TEST(d12 >= d6 - 1e-15);
  BOOST_TEST(d12 < 0.1);
  BOOST_TEST(max_distance_to_surface(t, big_surface(torus_surface(2.0, 0.5)), 2) == d2,
             boost::test_tools::tolerance(1e-12));
  BOOST_TEST(max_distance_to_surface(SurfaceMesh{}, torus) == 0.0);
  BOOST_CHECK_THROW(max_distance_to_surface(t, torus, 0), std::invalid_argument);
  SurfaceMesh broken = octahedron();
  broken.triangles.push_back({0, 1, 6});
  BOOST_CHECK_THROW(max_distance_to_sphere(broken, 1.0), std::out_of_range);
  BOOST_CHECK_THROW(angle_stats(broken), std::out_of_range);
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace
}  // namespace gq::testing
