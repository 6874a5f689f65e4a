// The CGAL side of gq_bench_surface_mesh: CGAL's Surface_mesher (Boissonnat and Oudot's Delaunay
// refinement of a restricted Delaunay triangulation) on an implicit surface. Built only when CGAL
// is found, with the compile options of the CGAL::CGAL target (-frounding-math), in a library of
// its own so that they stay out of the gqmesh translation unit.
//
//   Triangulation: Surface_mesh_default_triangulation_3 (a Delaunay_triangulation_3 on Epick with
//                  Robust_circumcenter_traits_3), in a Complex_2_in_triangulation_3.
//   Surface:       Implicit_surface_3<GT, F>(F, bounding sphere, error bound): F in doubles, a
//                  compiled function object (the same formula as gqmesh's, see the header);
//                  intersections with the surface by bisection to the error bound.
//   Mesher:        make_surface_mesh(c2t3, surface, Surface_mesh_default_criteria_3(angle, radius,
//                  distance), Manifold_tag (or Manifold_with_boundary_tag), initial points).
// CGAL's default random generator picks the initial points on rays from the bounding sphere's
// center; it is seeded before each run so that the runs repeat.
#include <CGAL/Complex_2_in_triangulation_3.h>
#include <CGAL/IO/facets_in_complex_2_to_triangle_mesh.h>
#include <CGAL/Implicit_surface_3.h>
#include <CGAL/Random.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_default_criteria_3.h>
#include <CGAL/Surface_mesh_default_triangulation_3.h>
#include <CGAL/make_surface_mesh.h>
#include <CGAL/version.h>

#include <cmath>
#include <exception>
#include <memory>

#include "bench_util.hpp"
#include "surface_mesh_cgal.hpp"

namespace gqbench::surface_mesh {

namespace {

using Tr = CGAL::Surface_mesh_default_triangulation_3;
using C2t3 = CGAL::Complex_2_in_triangulation_3<Tr>;
using GT = Tr::Geom_traits;
using Point_3 = GT::Point_3;
using Sphere_3 = GT::Sphere_3;
using FT = GT::FT;
using Criteria = CGAL::Surface_mesh_default_criteria_3<Tr>;
using Mesh = CGAL::Surface_mesh<Point_3>;

// The three functions, in the same order of operations as gqmesh's (torus_surface's formula, the
// expression's postfix program).
struct SphereF {
  FT operator()(const Point_3& p) const { return p.x() * p.x() + p.y() * p.y() + p.z() * p.z() - 1.0; }
};
struct TorusF {
  static constexpr double R = 1.0, r = 0.3;
  FT operator()(const Point_3& p) const {
    const double xy = p.x() * p.x() + p.y() * p.y();
    const double s = xy + p.z() * p.z() + R * R - r * r;
    return s * s - 4.0 * R * R * xy;
  }
};
struct Genus2F {
  FT operator()(const Point_3& p) const {
    const double x = p.x(), y = p.y(), z = p.z();
    const double g = x * ((x - 1.0) * (x - 1.0)) * (x - 2.0) + y * y;
    return g * g + z * z - 0.03;
  }
};

template <class F, class Tag>
CgalRun run(const CgalParams& prm, bool want_mesh) {
  using Surface = CGAL::Implicit_surface_3<GT, F>;
  CgalRun r;
  CGAL::get_default_random() = CGAL::Random(prm.seed);
  const Sphere_3 bounding(Point_3(prm.center.x, prm.center.y, prm.center.z), prm.bounding_radius * prm.bounding_radius);
  const Surface surface(F(), bounding, prm.error_bound);
  const Criteria criteria(prm.angle, prm.radius, prm.distance);
  auto tr = std::make_unique<Tr>();
  auto c2t3 = std::make_unique<C2t3>(*tr);
  const double c0 = now_cpu_ns(), w0 = now_wall_ns();
  CGAL::make_surface_mesh(*c2t3, surface, criteria, Tag(), prm.initial_points);
  r.cpu_ms = (now_cpu_ns() - c0) * 1e-6;
  r.wall_ms = (now_wall_ns() - w0) * 1e-6;
  r.facets = c2t3->number_of_facets();
  r.tr_vertices = tr->number_of_vertices();
  if (want_mesh && r.facets > 0) {
    Mesh mesh;
    CGAL::facets_in_complex_2_to_triangle_mesh(*c2t3, mesh);
    r.vertices.reserve(mesh.number_of_vertices());
    for (const Mesh::Vertex_index v : mesh.vertices()) {
      const Point_3& p = mesh.point(v);
      r.vertices.push_back({p.x(), p.y(), p.z()});
    }
    r.triangles.reserve(mesh.number_of_faces());
    for (const Mesh::Face_index f : mesh.faces()) {
      Tri t{};
      int i = 0;
      for (const Mesh::Vertex_index v : CGAL::vertices_around_face(mesh.halfedge(f), mesh))
        if (i < 3) t[static_cast<std::size_t>(i++)] = static_cast<std::uint32_t>(v);
      r.triangles.push_back(t);
    }
  }
  return r;
}

template <class F>
CgalRun run_tagged(const CgalParams& prm, bool want_mesh) {
  return prm.with_boundary ? run<F, CGAL::Manifold_with_boundary_tag>(prm, want_mesh)
                           : run<F, CGAL::Manifold_tag>(prm, want_mesh);
}

}  // namespace

CgalRun cgal_surface_mesh(const CgalParams& prm, bool want_mesh) {
  try {
    switch (prm.kind) {
      case SurfaceKind::sphere: return run_tagged<SphereF>(prm, want_mesh);
      case SurfaceKind::torus: return run_tagged<TorusF>(prm, want_mesh);
      case SurfaceKind::genus2: return run_tagged<Genus2F>(prm, want_mesh);
    }
  } catch (const std::exception& e) {
    CgalRun r;
    r.error = e.what();
    return r;
  }
  return {};
}

const char* cgal_version() { return CGAL_VERSION_STR; }

}  // namespace gqbench::surface_mesh
