// The CGAL side of gq_bench_refine: CGAL's 2D Delaunay mesher (Mesh_2). Built only when CGAL is
// found, with the compile options of the CGAL::CGAL target (-frounding-math), in a library of its
// own so that they stay out of the gqmesh translation unit.
//
//   CDT:     Constrained_Delaunay_triangulation_2<Epick, Tds>, Tds with Delaunay_mesh_vertex_base_2
//            and Delaunay_mesh_face_base_2; cdt.insert_constraints(points..., index pairs...)
//            (spatially sorted insertion of every point, then the constraints).
//   Mesher:  Delaunay_mesher_2<CDT, Delaunay_mesh_size_criteria_2<CDT>(B, S)>, set_seeds(hole seeds,
//            mark = false) as in CGAL's examples (the components of the seeds are outside the domain,
//            the rest inside), then the refinement: what refine_Delaunay_mesh_2 / refine_mesh() do,
//            one point at a time (step_by_step_refine_mesh()) so that a vertex cap can stop a run
//            that does not terminate. B bounds the squared sine of the smallest angle, S the longest
//            edge.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_mesh_face_base_2.h>
#include <CGAL/Delaunay_mesh_size_criteria_2.h>
#include <CGAL/Delaunay_mesh_vertex_base_2.h>
#include <CGAL/Delaunay_mesher_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/version.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <utility>

#include "refine_cgal.hpp"

namespace gqbench::refine {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Delaunay_mesh_vertex_base_2<K>;
using Fb = CGAL::Delaunay_mesh_face_base_2<K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds>;
using Criteria = CGAL::Delaunay_mesh_size_criteria_2<CDT>;
using Mesher = CGAL::Delaunay_mesher_2<CDT, Criteria>;

class Mesh2 final : public CgalMesher {
 public:
  Mesh2(const std::vector<XY>& points, const std::vector<Seg>& segs, const std::vector<XY>& seeds) {
    pts_.reserve(points.size());
    for (const XY& p : points) pts_.emplace_back(p.x, p.y);
    idx_.reserve(segs.size());
    for (const Seg& s : segs) idx_.emplace_back(s[0], s[1]);
    seeds_.reserve(seeds.size());
    for (const XY& p : seeds) seeds_.emplace_back(p.x, p.y);
  }

  CgalRun run(const CgalParams& prm, double min_angle_degrees) override {
    CgalRun r;
    try {
      const std::size_t rss0 = resident_bytes();
      const double c0 = now_cpu_ns(), w0 = now_wall_ns();
      auto cdt = std::make_unique<CDT>();
      cdt->insert_constraints(pts_.begin(), pts_.end(), idx_.begin(), idx_.end());
      const double c1 = now_cpu_ns(), w1 = now_wall_ns();
      {
        Mesher mesher(*cdt, Criteria(prm.b, prm.s));
        mesher.set_seeds(seeds_.begin(), seeds_.end(), false);
        mesher.init();
        if (prm.max_vertices == 0) {
          mesher.refine_mesh();
        } else {
          while (mesher.step_by_step_refine_mesh())
            if (cdt->number_of_vertices() >= prm.max_vertices) {
              r.capped = true;
              break;
            }
        }
      }
      const double c2 = now_cpu_ns(), w2 = now_wall_ns();
      r.cpu_ms = (c2 - c0) * 1e-6;
      r.wall_ms = (w2 - w0) * 1e-6;
      r.refine_cpu_ms = (c2 - c1) * 1e-6;
      r.refine_wall_ms = (w2 - w1) * 1e-6;
      const std::size_t rss1 = resident_bytes();
      r.rss_growth = rss1 > rss0 ? rss1 - rss0 : 0;
      r.vertices = cdt->number_of_vertices();
      double longest2 = 0.0;
      for (auto f = cdt->finite_faces_begin(); f != cdt->finite_faces_end(); ++f) {
        if (!f->is_in_domain()) continue;
        ++r.faces_in_domain;
        XY p[3];
        for (int i = 0; i < 3; ++i) p[i] = {f->vertex(i)->point().x(), f->vertex(i)->point().y()};
        const double a = smallest_angle_degrees(p[0], p[1], p[2]);
        r.smallest_angle = std::min(r.smallest_angle, a);
        if (a < min_angle_degrees) ++r.below_bound;
        for (int i = 0; i < 3; ++i) {
          const XY& u = p[i];
          const XY& v = p[(i + 1) % 3];
          longest2 = std::max(longest2, (u.x - v.x) * (u.x - v.x) + (u.y - v.y) * (u.y - v.y));
        }
      }
      r.longest_edge = std::sqrt(longest2);
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    return r;
  }

  std::string description() const override {
    return "Constrained_Delaunay_triangulation_2<Epick, Tds<Delaunay_mesh_vertex_base_2, "
           "Delaunay_mesh_face_base_2>>, insert_constraints; Delaunay_mesher_2 with "
           "Delaunay_mesh_size_criteria_2(B, S), set_seeds(holes, mark = false)";
  }

 private:
  std::vector<K::Point_2> pts_;
  std::vector<std::pair<std::size_t, std::size_t>> idx_;
  std::vector<K::Point_2> seeds_;
};

}  // namespace

std::unique_ptr<CgalMesher> make_cgal_mesher(const std::vector<XY>& points, const std::vector<Seg>& segs,
                                             const std::vector<XY>& hole_seeds) {
  return std::make_unique<Mesh2>(points, segs, hole_seeds);
}

const char* cgal_version() { return CGAL_VERSION_STR; }

}  // namespace gqbench::refine
