#include "size_function.hpp"

#include <gq/io/triangle_format.hpp>
#include <gq/kernel/error.hpp>
#include <gq/kernel/expression.hpp>
#include <gq/mesher/triangulation.hpp>

#include <cmath>
#include <cstddef>
#include <memory>
#include <string_view>
#include <vector>

namespace gq::tools {

namespace {

struct Background {
  Triangulation tr;
  std::vector<double> size;  // per vertex of tr
  std::vector<Point2> points;
  std::vector<double> point_size;
};

double interpolate(const Background& bg, const Point2& p, VertexId& last) {
  if (bg.tr.real_triangle_count() > 0) {
    const TravelResult r = bg.tr.travel(last, p);
    if (r.reached) {
      const TriangleId t = r.triangle;
      const VertexId a = bg.tr.vertex(3 * t), b = bg.tr.vertex(3 * t + 1), c = bg.tr.vertex(3 * t + 2);
      last = a;
      const Point2 &pa = bg.tr.point(a), &pb = bg.tr.point(b), &pc = bg.tr.point(c);
      const double area = (pb.x - pa.x) * (pc.y - pa.y) - (pb.y - pa.y) * (pc.x - pa.x);
      const double wa = ((pb.x - p.x) * (pc.y - p.y) - (pb.y - p.y) * (pc.x - p.x)) / area;
      const double wb = ((pc.x - p.x) * (pa.y - p.y) - (pc.y - p.y) * (pa.x - p.x)) / area;
      const double wc = 1.0 - wa - wb;
      return wa * bg.size[a] + wb * bg.size[b] + wc * bg.size[c];
    }
  }
  // Outside the background mesh: the nearest vertex's size.
  double best = INFINITY, value = bg.point_size.empty() ? 0.0 : bg.point_size[0];
  for (std::size_t i = 0; i < bg.points.size(); ++i) {
    const double d = std::hypot(bg.points[i].x - p.x, bg.points[i].y - p.y);
    if (d < best) {
      best = d;
      value = bg.point_size[i];
    }
  }
  return value;
}

}  // namespace

std::function<double(const Point2&)> make_size_function(const std::string& spec) {
  if (spec.size() > 5 && spec.compare(spec.size() - 5, 5, ".node") == 0) {
    const io::PlanarInput in = io::read_node(spec);
    if (in.attributes_per_point < 1)
      throw InputError(spec, 0, "", "a background mesh needs the size as the first attribute of each vertex");
    auto bg = std::make_shared<Background>();
    bg->points = in.points;
    for (std::size_t i = 0; i < in.points.size(); ++i) {
      const double h = in.point_attributes[i * in.attributes_per_point];
      if (!(h > 0) || !std::isfinite(h))
        throw InputError(spec, i < in.point_lines.size() ? in.point_lines[i] : 0, "vertex " + std::to_string(i),
                         "the size must be finite and positive");
      bg->point_size.push_back(h);
    }
    if (bg->points.empty()) throw InputError(spec, 0, "", "the background mesh has no vertex");
    bg->tr = Triangulation::build(bg->points, {});
    bg->size.assign(bg->tr.vertex_count(), 0.0);
    for (std::size_t i = 0; i < bg->points.size(); ++i) bg->size[bg->tr.input_vertex(i)] = bg->point_size[i];
    // One walk cache per function object; the refinement calls it from one thread.
    auto last = std::make_shared<VertexId>(0);
    return [bg, last](const Point2& p) { return interpolate(*bg, p, *last); };
  }
  // An expression in x and y: the kernel's (<gq/kernel/expression.hpp>), at z = 0.
  try {
    auto f = std::make_shared<const Expression>(Expression::parse(spec, "xy"));
    return [f](const Point2& p) { return f->value(Point3{p.x, p.y, 0.0}); };
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw InputError(spec, 0, "size expression", e.what());
  }
}

}  // namespace gq::tools
