#include <gq/io/mesh_data.hpp>

#include <gq/kernel/error.hpp>

#include <cmath>
#include <string>

#include "text_out.hpp"

namespace gq::io {

MeshData to_mesh_data(const PlanarInput& input) {
  MeshData m;
  m.points = input.points;
  m.attributes_per_point = input.attributes_per_point;
  m.point_attributes = input.point_attributes;
  m.has_point_markers = input.has_point_markers;
  m.point_markers = input.point_markers;
  m.has_segment_markers = input.has_segment_markers;
  m.segments = input.segments;
  m.holes = input.holes;
  m.regions = input.regions;
  return m;
}

namespace detail {

void broken(const char* writer, const std::string& what) {
  throw Error(std::string(writer) + ": invalid mesh: " + what);
}

namespace {

// size == items * per, without overflow.
bool holds(std::size_t size, std::size_t items, std::size_t per) {
  return per == 0 ? size == 0 : size % per == 0 && size / per == items;
}

bool finite(const Point2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

void check_edges(const std::vector<IndexedEdge>& edges, std::size_t n, const char* name, const char* writer) {
  for (std::size_t i = 0; i < edges.size(); ++i)
    if (edges[i].a >= n || edges[i].b >= n)
      broken(writer, std::string(name) + " " + std::to_string(i) + " refers to vertex " +
                         std::to_string(edges[i].a >= n ? edges[i].a : edges[i].b) + " of " + std::to_string(n));
}

}  // namespace

void check_mesh(const MeshData& mesh, const Needs& needs, const char* writer) {
  const std::size_t n = mesh.points.size();
  for (std::size_t i = 0; i < n; ++i)
    if (!finite(mesh.points[i])) broken(writer, "point " + std::to_string(i) + " is not finite");
  if (!holds(mesh.point_attributes.size(), n, mesh.attributes_per_point))
    broken(writer, "point_attributes holds " + std::to_string(mesh.point_attributes.size()) + " values, not " +
                       std::to_string(n) + " x " + std::to_string(mesh.attributes_per_point));
  for (const double a : mesh.point_attributes)
    if (!std::isfinite(a)) broken(writer, "a point attribute is not finite");
  if (mesh.has_point_markers && mesh.point_markers.size() != n)
    broken(writer, "point_markers holds " + std::to_string(mesh.point_markers.size()) + " values for " +
                       std::to_string(n) + " points");
  for (const Point2& h : mesh.holes)
    if (!finite(h)) broken(writer, "a hole is not finite");
  for (const Region& r : mesh.regions)
    if (!finite(r.point) || !std::isfinite(r.attribute) || !std::isfinite(r.max_area))
      broken(writer, "a region is not finite");

  const std::size_t t = mesh.triangles.size();
  if (needs.triangles) {
    if (!holds(mesh.triangle_attributes.size(), t, mesh.attributes_per_triangle))
      broken(writer, "triangle_attributes holds " + std::to_string(mesh.triangle_attributes.size()) +
                         " values, not " + std::to_string(t) + " x " + std::to_string(mesh.attributes_per_triangle));
    for (const double a : mesh.triangle_attributes)
      if (!std::isfinite(a)) broken(writer, "a triangle attribute is not finite");
    for (std::size_t i = 0; i < t; ++i)
      for (const std::uint32_t v : mesh.triangles[i])
        if (v >= n)
          broken(writer, "triangle " + std::to_string(i) + " refers to vertex " + std::to_string(v) + " of " +
                             std::to_string(n));
  }
  if (needs.neighbors) {
    if (mesh.neighbors.size() != t)
      broken(writer, std::to_string(mesh.neighbors.size()) + " neighbor triples for " + std::to_string(t) +
                         " triangles");
    for (std::size_t i = 0; i < t; ++i)
      for (const std::int64_t v : mesh.neighbors[i])
        if (v < -1 || (v >= 0 && static_cast<std::uint64_t>(v) >= t))
          broken(writer, "triangle " + std::to_string(i) + " has neighbor " + std::to_string(v) + " of " +
                             std::to_string(t));
  }
  if (needs.edges) check_edges(mesh.edges, n, "edge", writer);
  if (needs.segments) check_edges(mesh.segments, n, "segment", writer);
}

std::string one_line(std::string_view text) {
  std::string s(text);
  for (char& c : s)
    if (c == '\n' || c == '\r') c = ' ';
  return s;
}

}  // namespace detail

}  // namespace gq::io
