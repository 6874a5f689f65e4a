// The interface between the two translation units of gq_bench_surface_mesh: surface_mesh_bench.cpp
// (gqmesh, compiled with the project's flags) and surface_mesh_cgal.cpp (CGAL's Surface_mesher,
// compiled with the flags CGAL asks for, among them -frounding-math, in a library of its own). Only
// plain types cross it. Without CGAL, no_surface_mesh_cgal.cpp stands in: cgal_version() returns
// nullptr and the bench measures gqmesh alone (the CGAL columns read n/a).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gqbench::surface_mesh {

/// A point in space as three doubles.
struct XYZ {
  double x = 0.0, y = 0.0, z = 0.0;
};
/// A triangle as three vertex indices.
using Tri = std::array<std::uint32_t, 3>;

/// The surfaces of the bench. Both sides evaluate the same F, written out in the same order:
///   sphere  x^2 + y^2 + z^2 - 1
///   torus   (x^2 + y^2 + z^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + y^2), R = 1, r = 0.3 (gq::torus_surface)
///   genus2  (x (x - 1)^2 (x - 2) + y^2)^2 + z^2 - 0.03
enum class SurfaceKind { sphere, torus, genus2 };

/// What one CGAL run is asked for.
struct CgalParams {
  SurfaceKind kind = SurfaceKind::sphere;
  /// Surface_mesh_default_criteria_3(angle, radius, distance): the smallest angle in degrees, the
  /// largest radius of a surface Delaunay ball, the largest distance from a facet's circumcenter
  /// to the center of its surface Delaunay ball.
  double angle = 30.0, radius = 0.1, distance = 0.01;
  /// Implicit_surface_3's error bound, relative to the radius of the bounding sphere (CGAL's
  /// default is 1e-3): its bisection stops once the segment is shorter than this times the radius.
  double error_bound = 1e-3;
  /// The bounding sphere: F < 0 at its center, the surface strictly inside.
  XYZ center;
  double bounding_radius = 2.0;
  /// make_surface_mesh's initial_number_of_points (CGAL's default 20).
  int initial_points = 20;
  /// Manifold_with_boundary_tag instead of Manifold_tag.
  bool with_boundary = false;
  /// The seed CGAL's default random generator gets before the run (it picks the initial points).
  unsigned seed = 1;
};

/// One timed CGAL run: make_surface_mesh() is timed (thread CPU and wall); the export of the mesh
/// (facets_in_complex_2_to_triangle_mesh, which orients the facets) and the destruction are not.
struct CgalRun {
  double cpu_ms = 0.0, wall_ms = 0.0;
  std::size_t facets = 0;       ///< c2t3.number_of_facets()
  std::size_t tr_vertices = 0;  ///< the 3D triangulation's number_of_vertices()
  /// The exported mesh (vertices of the complex only; triangles oriented by CGAL's exporter).
  std::vector<XYZ> vertices;
  std::vector<Tri> triangles;
  std::string error;  ///< what() of an exception, empty when the run succeeded
};

/// CGAL::make_surface_mesh(c2t3, Implicit_surface_3(F, bounding sphere, error bound),
/// Surface_mesh_default_criteria_3(angle, radius, distance), Manifold_tag or
/// Manifold_with_boundary_tag, initial points), on Surface_mesh_default_triangulation_3.
/// Pre: built with CGAL (cgal_version() != nullptr).
CgalRun cgal_surface_mesh(const CgalParams& params, bool want_mesh);

/// "5.5.1", or nullptr when the bench was built without CGAL.
const char* cgal_version();

}  // namespace gqbench::surface_mesh
