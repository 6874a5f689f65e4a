// The exchange formats: SVG (a picture), legacy VTK, Gmsh MSH 4.1 and Wavefront OBJ.
#include <gq/io/files.hpp>
#include <gq/io/writers.hpp>
#include <gq/kernel/constructions.hpp>

#include <gq/kernel/error.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "text_out.hpp"

namespace gq::io {

namespace {

using detail::max_int_chars;
using detail::max_real_chars;
using detail::put_char;
using detail::put_real;
using detail::put_text;
using detail::put_uint;
using detail::TextBuffer;

constexpr detail::Needs mesh_needs{.triangles = true};
constexpr detail::Needs svg_needs{.triangles = true, .edges = true, .segments = true};

// ---- SVG ----

// The picture's frame: the bounding box maps to [0, width] x [0, height], the longer side 1000 units
// long, y pointing down. Halved coordinates keep differences finite for any finite input.
class Frame {
 public:
  explicit Frame(const std::vector<Point2>& points) {
    if (points.empty()) return;
    Box2 box;
    for (const Point2& p : points) box.extend(p);
    lo_x_ = box.lo.x;
    hi_y_ = box.hi.y;
    const double half_w = box.hi.x / 2 - box.lo.x / 2, half_h = box.hi.y / 2 - box.lo.y / 2;
    half_ = std::max(half_w, half_h);
    width_ = map(half_w);
    height_ = map(half_h);
  }
  double width() const { return width_; }
  double height() const { return height_; }
  double x(const Point2& p) const { return map(p.x / 2 - lo_x_ / 2); }
  double y(const Point2& p) const { return map(hi_y_ / 2 - p.y / 2); }

 private:
  // A half-offset within [0, half_] to picture units; all points at one place map to 0.
  double map(double half_offset) const { return half_ > 0.0 ? half_offset / half_ * 1000.0 : 0.0; }

  double lo_x_ = 0.0, hi_y_ = 0.0, half_ = 0.0, width_ = 0.0, height_ = 0.0;
};

// A picture coordinate: three decimals are plenty at 1000 units.
char* put_svg(char* p, double v) { return std::to_chars(p, p + max_real_chars, v, std::chars_format::fixed, 3).ptr; }

char* put_svg_point(char* p, const Frame& f, const Point2& q) {
  p = put_svg(p, f.x(q));
  p = put_char(p, ' ');
  return put_svg(p, f.y(q));
}

std::string xml_escaped(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string svg_number(double v) {
  char buf[64];
  return std::string(buf, put_svg(buf, v));
}

// ---- VTK ----

void put_scalars(TextBuffer& out, const std::string& name, const char* type, const double* values, std::size_t count,
                 std::size_t stride) {
  out.put("SCALARS " + name + " " + type + " 1\nLOOKUP_TABLE default\n");
  for (std::size_t i = 0; i < count; ++i) {
    char* p = out.room(max_real_chars + 1);
    out.commit(put_char(put_real(p, values[i * stride]), '\n'));
  }
}

void put_svg(TextBuffer& out, const MeshData& mesh, const SvgOptions& options) {
  const Frame f(mesh.points);
  const double margin = 20.0;
  const double density = 1000.0 / std::sqrt(static_cast<double>(std::max<std::size_t>(mesh.triangles.size(), 1)));
  const double thin = std::clamp(density / 20.0, 0.05, 1.0);
  const double thick = std::clamp(3.0 * thin, 0.3, 3.0);
  const double dot = std::clamp(4.0 * thin, 0.3, 5.0);

  const std::string w = svg_number(f.width() + 2 * margin), h = svg_number(f.height() + 2 * margin);
  out.put("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + w +
          "\" height=\"" + h + "\" viewBox=\"" + svg_number(-margin) + " " + svg_number(-margin) + " " + w + " " + h +
          "\">\n");
  if (!options.title.empty()) out.put("<title>" + xml_escaped(options.title) + "</title>\n");

  if (!mesh.triangles.empty()) {
    struct Band {
      const char* fill;
      const char* label;
    };
    static constexpr Band plain[] = {{"#dce6f2", ""}};
    static constexpr Band bands[] = {{"#e4572e", "below 20"}, {"#f3a712", "20 to 30"}, {"#b5d99c", "30 to 40"}, {"#a9c8e8", "40 and up"}};
    const std::size_t count = options.colour_by_angle ? 4 : 1;
    std::vector<std::uint8_t> band(mesh.triangles.size(), 0);
    std::size_t used[4] = {};
    if (options.colour_by_angle)
      for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        const auto& t = mesh.triangles[i];
        const double a = smallest_angle_degrees(Triangle2{mesh.points[t[0]], mesh.points[t[1]], mesh.points[t[2]]});
        band[i] = static_cast<std::uint8_t>(a < 20 ? 0 : a < 30 ? 1 : a < 40 ? 2 : 3);
        ++used[band[i]];
      }
    for (std::size_t b = 0; b < count; ++b) {
      if (options.colour_by_angle && used[b] == 0) continue;
      out.put(std::string("<path fill=\"") + (options.colour_by_angle ? bands[b].fill : plain[0].fill) +
              "\" stroke=\"#34507a\" stroke-width=\"" + svg_number(thin) + "\" stroke-linejoin=\"round\" d=\"");
      for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
        if (band[i] != b) continue;
        const auto& t = mesh.triangles[i];
        char* p = out.room(3 * (2 * max_real_chars + 2) + 2);
        p = put_svg_point(put_char(p, 'M'), f, mesh.points[t[0]]);
        p = put_svg_point(put_char(p, 'L'), f, mesh.points[t[1]]);
        p = put_svg_point(put_char(p, 'L'), f, mesh.points[t[2]]);
        out.commit(put_char(p, 'Z'));
      }
      out.put("\"/>\n");
    }
    if (options.colour_by_angle) {
      // The legend, in the top margin: a swatch and a count per colour used.
      double x = 0;
      for (std::size_t b = 0; b < 4; ++b) {
        if (used[b] == 0) continue;
        out.put("<rect x=\"" + svg_number(x) + "\" y=\"" + svg_number(-margin + 4) + "\" width=\"10\" height=\"10\" fill=\"" +
                bands[b].fill + "\" stroke=\"#34507a\" stroke-width=\"0.5\"/>\n<text x=\"" + svg_number(x + 14) + "\" y=\"" +
                svg_number(-margin + 13) + "\" font-family=\"sans-serif\" font-size=\"10\">smallest angle " + bands[b].label +
                " degrees: " + std::to_string(used[b]) + "</text>\n");
        x += 190;
      }
    }
  }

  // The constrained edges: the segments, or else the edges with a nonzero boundary marker.
  std::vector<IndexedEdge> marked;
  const std::vector<IndexedEdge>* thick_edges = &mesh.segments;
  if (mesh.segments.empty() && mesh.has_edge_markers) {
    for (const IndexedEdge& e : mesh.edges)
      if (e.marker != 0) marked.push_back(e);
    thick_edges = &marked;
  }
  if (!thick_edges->empty()) {
    out.put("<path fill=\"none\" stroke=\"#b3261e\" stroke-width=\"" + svg_number(thick) +
            "\" stroke-linecap=\"round\" d=\"");
    for (const IndexedEdge& e : *thick_edges) {
      char* p = out.room(2 * (2 * max_real_chars + 2));
      p = put_svg_point(put_char(p, 'M'), f, mesh.points[e.a]);
      out.commit(put_svg_point(put_char(p, 'L'), f, mesh.points[e.b]));
    }
    out.put("\"/>\n");
  }

  if (options.draw_vertices && !mesh.points.empty()) {
    // A zero-length subpath with round caps is drawn as a dot.
    out.put("<path fill=\"none\" stroke=\"#111111\" stroke-width=\"" + svg_number(dot) +
            "\" stroke-linecap=\"round\" d=\"");
    for (const Point2& q : mesh.points) {
      char* p = out.room(2 * max_real_chars + 6);
      p = put_svg_point(put_char(p, 'M'), f, q);
      out.commit(put_text(p, "h0"));
    }
    out.put("\"/>\n");
  }
  out.put("</svg>\n");
}

void put_vtk(TextBuffer& out, const MeshData& mesh, const std::string& title) {
  const std::size_t n = mesh.points.size(), m = mesh.triangles.size();
  std::string head = detail::one_line(title);
  if (head.size() > 255) head.resize(255);
  out.put("# vtk DataFile Version 3.0\n" + head + "\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS " + std::to_string(n) +
          " double\n");
  for (const Point2& q : mesh.points) {
    char* p = put_real(out.room(2 * max_real_chars + 4), q.x);
    p = put_real(put_char(p, ' '), q.y);
    out.commit(put_text(p, " 0\n"));
  }
  out.put("CELLS " + std::to_string(m) + " " + std::to_string(4 * m) + "\n");
  for (const auto& t : mesh.triangles) {
    char* p = put_char(out.room(4 * max_int_chars + 1), '3');
    for (const std::uint32_t v : t) p = put_uint(put_char(p, ' '), v);
    out.commit(put_char(p, '\n'));
  }
  out.put("CELL_TYPES " + std::to_string(m) + "\n");
  for (std::size_t i = 0; i < m; ++i) out.put("5\n");

  if (n > 0 && (mesh.has_point_markers || mesh.attributes_per_point > 0)) {
    out.put("POINT_DATA " + std::to_string(n) + "\n");
    if (mesh.has_point_markers) {
      out.put("SCALARS marker int 1\nLOOKUP_TABLE default\n");
      for (const int marker : mesh.point_markers) {
        char* p = out.room(max_int_chars + 1);
        out.commit(put_char(detail::put_int(p, marker), '\n'));
      }
    }
    for (std::size_t a = 0; a < mesh.attributes_per_point; ++a)
      put_scalars(out, "attribute_" + std::to_string(a + 1), "double", mesh.point_attributes.data() + a, n,
                  mesh.attributes_per_point);
  }
  if (m > 0 && mesh.attributes_per_triangle > 0) {
    out.put("CELL_DATA " + std::to_string(m) + "\n");
    for (std::size_t a = 0; a < mesh.attributes_per_triangle; ++a)
      put_scalars(out, "attribute_" + std::to_string(a + 1), "double", mesh.triangle_attributes.data() + a, m,
                  mesh.attributes_per_triangle);
  }
}

void put_msh(TextBuffer& out, const MeshData& mesh) {
  const std::size_t n = mesh.points.size(), m = mesh.triangles.size();
  out.put("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");

  // One discrete surface, tag 1, with its bounding box, no physical tags and no bounding curves.
  Box2 box;
  for (const Point2& q : mesh.points) box.extend(q);
  if (box.empty()) box = Box2{{0.0, 0.0}, {0.0, 0.0}};
  out.put("$Entities\n0 0 1 0\n1 ");
  {
    char* p = put_real(out.room(4 * max_real_chars + 16), box.lo.x);
    p = put_real(put_char(p, ' '), box.lo.y);
    p = put_text(p, " 0 ");
    p = put_real(p, box.hi.x);
    p = put_real(put_char(p, ' '), box.hi.y);
    out.commit(put_text(p, " 0 0 0\n"));
  }
  out.put("$EndEntities\n");

  // Nodes: one block on surface 1 (not parametric), tags 1..n, then the coordinates.
  out.put("$Nodes\n");
  if (n == 0) {
    out.put("0 0 0 0\n");
  } else {
    out.put("1 " + std::to_string(n) + " 1 " + std::to_string(n) + "\n2 1 0 " + std::to_string(n) + "\n");
    for (std::size_t i = 0; i < n; ++i) {
      char* p = out.room(max_int_chars + 1);
      out.commit(put_char(put_uint(p, i + 1), '\n'));
    }
    for (const Point2& q : mesh.points) {
      char* p = put_real(out.room(2 * max_real_chars + 4), q.x);
      p = put_real(put_char(p, ' '), q.y);
      out.commit(put_text(p, " 0\n"));
    }
  }
  out.put("$EndNodes\n");

  // Elements: one block of 3-node triangles (type 2) on surface 1, tags 1..m.
  out.put("$Elements\n");
  if (m == 0) {
    out.put("0 0 0 0\n");
  } else {
    out.put("1 " + std::to_string(m) + " 1 " + std::to_string(m) + "\n2 1 2 " + std::to_string(m) + "\n");
    for (std::size_t i = 0; i < m; ++i) {
      char* p = put_uint(out.room(4 * max_int_chars + 1), i + 1);
      for (const std::uint32_t v : mesh.triangles[i]) p = put_uint(put_char(p, ' '), std::uint64_t{v} + 1);
      out.commit(put_char(p, '\n'));
    }
  }
  out.put("$EndElements\n");
}

void put_obj(TextBuffer& out, const MeshData& mesh, const std::string& generated_by) {
  if (!generated_by.empty()) out.put("# Generated by " + detail::one_line(generated_by) + "\n");
  for (const Point2& q : mesh.points) {
    char* p = put_real(put_text(out.room(2 * max_real_chars + 6), "v "), q.x);
    p = put_real(put_char(p, ' '), q.y);
    out.commit(put_text(p, " 0\n"));
  }
  for (const auto& t : mesh.triangles) {
    char* p = put_char(out.room(3 * max_int_chars + 2), 'f');
    for (const std::uint32_t v : t) p = put_uint(put_char(p, ' '), std::uint64_t{v} + 1);
    out.commit(put_char(p, '\n'));
  }
}

}  // namespace

std::string format_svg(const MeshData& mesh, const SvgOptions& options) {
  detail::check_mesh(mesh, svg_needs, "SVG writer");
  return detail::format_text(mesh.triangles.size() * 56 + mesh.segments.size() * 36 + 1024,
                             [&](TextBuffer& out) { put_svg(out, mesh, options); });
}
std::string format_vtk(const MeshData& mesh, const std::string& title) {
  detail::check_mesh(mesh, mesh_needs, "VTK writer");
  return detail::format_text(mesh.points.size() * 48 + mesh.triangles.size() * 40 + 1024,
                             [&](TextBuffer& out) { put_vtk(out, mesh, title); });
}
std::string format_msh(const MeshData& mesh) {
  detail::check_mesh(mesh, mesh_needs, "MSH writer");
  return detail::format_text(mesh.points.size() * 56 + mesh.triangles.size() * 48 + 1024,
                             [&](TextBuffer& out) { put_msh(out, mesh); });
}
std::string format_obj(const MeshData& mesh, const std::string& generated_by) {
  detail::check_mesh(mesh, mesh_needs, "OBJ writer");
  return detail::format_text(mesh.points.size() * 48 + mesh.triangles.size() * 32 + 256,
                             [&](TextBuffer& out) { put_obj(out, mesh, generated_by); });
}

void write_svg(const std::string& path, const MeshData& mesh, const SvgOptions& options) {
  detail::check_mesh(mesh, svg_needs, "SVG writer");
  detail::write_text(path, [&](TextBuffer& out) { put_svg(out, mesh, options); });
}
void write_vtk(const std::string& path, const MeshData& mesh, const std::string& title) {
  detail::check_mesh(mesh, mesh_needs, "VTK writer");
  detail::write_text(path, [&](TextBuffer& out) { put_vtk(out, mesh, title); });
}
void write_msh(const std::string& path, const MeshData& mesh) {
  detail::check_mesh(mesh, mesh_needs, "MSH writer");
  detail::write_text(path, [&](TextBuffer& out) { put_msh(out, mesh); });
}
void write_obj(const std::string& path, const MeshData& mesh, const std::string& generated_by) {
  detail::check_mesh(mesh, mesh_needs, "OBJ writer");
  detail::write_text(path, [&](TextBuffer& out) { put_obj(out, mesh, generated_by); });
}

}  // namespace gq::io
