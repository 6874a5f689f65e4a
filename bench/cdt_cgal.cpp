// The CGAL side of gq_bench_cdt. Built only when CGAL is found, with the compile options of the
// CGAL::CGAL target (-frounding-math), in a library of its own so that they stay out of the gqmesh
// translation unit.
//
//   Delaunay:  Delaunay_triangulation_2<Epick>, dt.insert(first, last): CGAL spatially sorts the
//              range (Hilbert order with BRIO rounds) and inserts with the previous vertex as hint.
//   CDT:       Constrained_Delaunay_triangulation_2<K, Default, Itag>,
//              cdt.insert_constraints(points..., index pairs...): spatially sorts and inserts every
//              point, then inserts the constraints between the vertex handles. K = Epick with
//              No_constraint_intersection_requiring_constructions_tag for constraints that do not
//              cross, K = Epeck with Exact_intersections_tag for crossing ones (CGAL's only
//              configuration that constructs crossing points exactly).
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/version.h>

#include <algorithm>
#include <bit>
#include <exception>
#include <unordered_map>
#include <utility>

#include "cdt_cgal.hpp"

namespace gqbench::cdt {

namespace {

using Epick = CGAL::Exact_predicates_inexact_constructions_kernel;
using Epeck = CGAL::Exact_predicates_exact_constructions_kernel;

// Input point -> input index (the first one for duplicates), to express CGAL's triangles in input
// indices. Keyed on the bit patterns of the doubles.
struct KeyHash {
  std::size_t operator()(const std::pair<std::uint64_t, std::uint64_t>& k) const noexcept {
    std::uint64_t h = k.first * 0x9e3779b97f4a7c15ull ^ (k.second + 0x632be59bd9b4e019ull + (k.first << 6));
    h ^= h >> 29;
    return static_cast<std::size_t>(h * 0xbf58476d1ce4e5b9ull);
  }
};
using IndexMap = std::unordered_map<std::pair<std::uint64_t, std::uint64_t>, std::uint32_t, KeyHash>;

IndexMap make_index_map(const std::vector<XY>& points) {
  IndexMap m;
  m.reserve(points.size() * 2);
  for (std::size_t i = 0; i < points.size(); ++i)
    m.emplace(std::pair{std::bit_cast<std::uint64_t>(points[i].x), std::bit_cast<std::uint64_t>(points[i].y)},
              static_cast<std::uint32_t>(i));
  return m;
}

std::uint32_t lookup(const IndexMap& m, double x, double y) {
  const auto it = m.find({std::bit_cast<std::uint64_t>(x), std::bit_cast<std::uint64_t>(y)});
  return it == m.end() ? not_input : it->second;
}

Tri canonical(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  if (b < a && b < c) return {b, c, a};
  if (c < a && c < b) return {c, a, b};
  return {a, b, c};
}

struct Timer {
  double c0 = now_cpu_ns(), w0 = now_wall_ns();
  void stop(CgalRun& r) const {
    r.cpu_ms = (now_cpu_ns() - c0) * 1e-6;
    r.wall_ms = (now_wall_ns() - w0) * 1e-6;
  }
};

// The finite faces of t in input indices, canonical and sorted.
template <class T>
std::vector<Tri> faces_of(const T& t, const IndexMap& m) {
  std::vector<Tri> out;
  out.reserve(t.number_of_faces());
  for (auto f = t.finite_faces_begin(); f != t.finite_faces_end(); ++f) {
    std::uint32_t v[3];
    for (int i = 0; i < 3; ++i) {
      const auto& p = f->vertex(i)->point();
      v[i] = lookup(m, CGAL::to_double(p.x()), CGAL::to_double(p.y()));
    }
    out.push_back(canonical(v[0], v[1], v[2]));
  }
  std::sort(out.begin(), out.end());
  return out;
}

class Delaunay final : public CgalCase {
 public:
  using DT = CGAL::Delaunay_triangulation_2<Epick>;

  explicit Delaunay(const std::vector<XY>& points) : index_(make_index_map(points)) {
    pts_.reserve(points.size());
    for (const XY& p : points) pts_.emplace_back(p.x, p.y);
  }

  CgalRun run(bool want_triangles) override {
    CgalRun r;
    try {
      const Timer timer;
      auto dt = std::make_unique<DT>();
      dt->insert(pts_.begin(), pts_.end());
      timer.stop(r);
      r.vertices = dt->number_of_vertices();
      r.triangles = dt->number_of_faces();
      if (want_triangles) r.tris = faces_of(*dt, index_);
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    return r;
  }

  std::string description() const override { return "Delaunay_triangulation_2<Epick>, dt.insert(first, last)"; }

 private:
  std::vector<Epick::Point_2> pts_;
  IndexMap index_;
};

template <class K, class Itag>
class Cdt final : public CgalCase {
 public:
  using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, CGAL::Default, Itag>;

  Cdt(const std::vector<XY>& points, const std::vector<Seg>& segs, std::string name)
      : index_(make_index_map(points)), name_(std::move(name)) {
    pts_.reserve(points.size());
    for (const XY& p : points) pts_.emplace_back(p.x, p.y);
    idx_.reserve(segs.size());
    for (const Seg& s : segs) idx_.emplace_back(s[0], s[1]);
  }

  CgalRun run(bool want_triangles) override {
    CgalRun r;
    try {
      const Timer timer;
      auto cdt = std::make_unique<CDT>();
      cdt->insert_constraints(pts_.begin(), pts_.end(), idx_.begin(), idx_.end());
      timer.stop(r);
      r.vertices = cdt->number_of_vertices();
      r.triangles = cdt->number_of_faces();
      if (want_triangles) r.tris = faces_of(*cdt, index_);
    } catch (const std::exception& e) {
      r.error = e.what();
    }
    return r;
  }

  std::string description() const override { return name_; }

 private:
  std::vector<typename K::Point_2> pts_;
  std::vector<std::pair<std::size_t, std::size_t>> idx_;
  IndexMap index_;
  std::string name_;
};

}  // namespace

std::unique_ptr<CgalCase> make_cgal_delaunay(const std::vector<XY>& points) {
  return std::make_unique<Delaunay>(points);
}

std::unique_ptr<CgalCase> make_cgal_cdt(CdtKernel kernel, const std::vector<XY>& points, const std::vector<Seg>& segs) {
  switch (kernel) {
    case CdtKernel::epick_no_constructions:
      return std::make_unique<Cdt<Epick, CGAL::No_constraint_intersection_requiring_constructions_tag>>(
          points, segs,
          "Constrained_Delaunay_triangulation_2<Epick, Default, "
          "No_constraint_intersection_requiring_constructions_tag>, insert_constraints(points, indices)");
    case CdtKernel::epeck_exact_intersections:
      return std::make_unique<Cdt<Epeck, CGAL::Exact_intersections_tag>>(
          points, segs,
          "Constrained_Delaunay_triangulation_2<Epeck, Default, Exact_intersections_tag>, "
          "insert_constraints(points, indices)");
  }
  return nullptr;
}

std::vector<Seg> cgal_delaunay_edges(const std::vector<XY>& points) {
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, Epick>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb>;
  using DT = CGAL::Delaunay_triangulation_2<Epick, Tds>;
  std::vector<std::pair<Epick::Point_2, std::uint32_t>> in;
  in.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    in.emplace_back(Epick::Point_2(points[i].x, points[i].y), static_cast<std::uint32_t>(i));
  DT dt;
  dt.insert(in.begin(), in.end());
  std::vector<Seg> edges;
  edges.reserve(3 * points.size());
  for (auto e = dt.finite_edges_begin(); e != dt.finite_edges_end(); ++e) {
    const std::uint32_t a = e->first->vertex(DT::cw(e->second))->info();
    const std::uint32_t b = e->first->vertex(DT::ccw(e->second))->info();
    edges.push_back({std::min(a, b), std::max(a, b)});
  }
  std::sort(edges.begin(), edges.end());
  return edges;
}

const char* cgal_version() { return CGAL_VERSION_STR; }

}  // namespace gqbench::cdt
