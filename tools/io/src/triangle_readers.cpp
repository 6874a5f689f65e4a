// The readers of Triangle's formats. Each file is one pass over its lines (text_scan.hpp); every
// section loop is bounded by its count and stops at the end of the text, and every reservation is
// capped by what the rest of the text could hold, so that no header can make a reader allocate more
// than the file's size, or loop past it.
#include <gq/io/files.hpp>
#include <gq/io/triangle_format.hpp>

#include <algorithm>
#include <array>
#include <cstdint>
#include <limits>
#include <string>
#include <cstring>
#include <thread>
#include <utility>
#include <vector>

#include "text_scan.hpp"

namespace gq::io {

namespace {

using detail::Item;
using detail::Line;
using detail::LineParser;
using detail::LineReader;

constexpr std::int64_t no_limit = std::numeric_limits<std::int64_t>::max();
// Vertex indices are 32-bit, so a file holds at most 2^32 - 1 vertices.
constexpr std::int64_t max_vertices = std::numeric_limits<std::uint32_t>::max();

// How many of `count` items (each on a line of at least `min_line` bytes) the rest of the text could
// hold: what a reader may reserve before it has seen them.
std::size_t reservable(std::size_t count, const LineReader& lines, std::size_t min_line) {
  return std::min(count, lines.remaining() / min_line + 1);
}

// The same for count * per_item values on those lines (at least 2 bytes a value: a digit and a blank).
std::size_t reservable_values(std::size_t count, std::size_t per_item, const LineReader& lines) {
  if (per_item == 0) return 0;
  const std::size_t cap = lines.remaining() / 2 + 1;
  return count > cap / per_item ? cap : count * per_item;
}

// The next line of a section, or an error at the end of the text: "file ends after 2 of 5 segments".
Line section_line(LineReader& lines, const std::string& source, Item item, std::size_t done, std::size_t count,
                  const char* plural_name, std::size_t header_line) {
  Line line;
  if (!lines.next(line))
    throw InputError(source, lines.next_line_number(), item.text(),
                     "file ends after " + std::to_string(done) + " of " + std::to_string(count) + " " + plural_name +
                         " (the header on line " + std::to_string(header_line) + " announces " +
                         std::to_string(count) + ")");
  return line;
}

// The next line, which must be a section header ("segment header"), or an error at the end.
Line header_line(LineReader& lines, const std::string& source, const char* item, const char* what_follows) {
  Line line;
  if (!lines.next(line))
    throw InputError(source, lines.next_line_number(), item,
                     std::string("file ends before the ") + item + " (expected after " + what_follows + ")");
  return line;
}

// A header's marker-column count: 0 or 1.
bool read_marker_flag(LineParser& f) {
  const std::int64_t m = f.count("boundary marker count", 0, no_limit);
  if (m > 1) f.fail("boundary marker count must be 0 or 1, not " + std::to_string(m));
  return m == 1;
}

int read_marker(LineParser& f) {
  return static_cast<int>(f.integer_in("boundary marker", std::numeric_limits<int>::min(),
                                       std::numeric_limits<int>::max()));
}

// A vertex (or triangle) reference in the file's numbering [first, first + count), as a 0-based index.
std::uint32_t read_index(LineParser& f, const char* what, int first, std::size_t count, const char* plural_name) {
  const std::int64_t v = f.integer(what);
  const std::int64_t n = static_cast<std::int64_t>(std::min<std::size_t>(count, static_cast<std::size_t>(max_vertices)));
  if (v < first || v - first >= n) {
    const std::string range = n == 0 ? std::string("there are none")
                                     : "numbered " + std::to_string(first) + " to " + std::to_string(first + n - 1);
    f.fail(std::string(what) + " " + std::to_string(v) + " is not a " + plural_name + " number (" + range + ")");
  }
  return static_cast<std::uint32_t>(v - first);
}

void check_first_index(int first_index, const char* function) {
  if (first_index != 0 && first_index != 1)
    throw Error(std::string("gq::io::") + function + ": first_index must be 0 or 1, not " + std::to_string(first_index));
}

struct VertexHeader {
  std::size_t count = 0;
  std::size_t attributes = 0;
  bool markers = false;
  std::size_t line = 0;
};

VertexHeader read_vertex_header(LineReader& lines, const std::string& source) {
  Line line;
  if (!lines.next(line)) {
    const bool empty = lines.next_line_number() == 1;
    throw InputError(source, lines.next_line_number(), "header",
                     empty ? "empty file: no header line"
                           : "no header line: the file holds only comments and blank lines");
  }
  LineParser f(line, source, Item::named("header"));
  VertexHeader h;
  h.line = line.number;
  h.count = static_cast<std::size_t>(f.count("vertex count", 0, max_vertices));
  const std::int64_t dimension = f.count("dimension", 2, no_limit);
  if (dimension != 2) f.fail("dimension must be 2, not " + std::to_string(dimension));
  h.attributes = static_cast<std::size_t>(f.count("attribute count", 0, no_limit));
  h.markers = read_marker_flag(f);
  return h;
}

// One vertex line from its coordinates on (the number has been read): x, y, attributes, marker.
void read_vertex_fields(LineParser& f, const VertexHeader& h, PlanarInput& out) {
  const double x = f.real("x coordinate");
  const double y = f.real("y coordinate");
  out.points.push_back({x, y});
  for (std::size_t a = 0; a < h.attributes; ++a) out.point_attributes.push_back(f.real("attribute", a + 1));
  if (h.markers) out.point_markers.push_back(read_marker(f));
}

// Vertex lines k0, k0 + 1, ... of the section announced by `h`, appended to `out`, until `h.count`
// or, when `stop_at_end`, the end of the text (no error there). Returns the next k.
std::size_t read_vertex_lines(LineReader& lines, const std::string& source, const VertexHeader& h, PlanarInput& out,
                              std::size_t k0, bool stop_at_end) {
  std::int64_t first = out.first_index;
  std::size_t k = k0;
  for (; k < h.count; ++k) {
    const std::int64_t number = first + static_cast<std::int64_t>(k);
    Line line;
    if (stop_at_end) {
      if (!lines.next(line)) break;
    } else {
      line = section_line(lines, source, Item::of("vertex", number), k, h.count, "vertices", h.line);
    }
    LineParser f(line, source, Item::of("vertex", number));
    if (k == 0) {
      // The first vertex's number decides the numbering, as in Triangle.
      const std::string_view field = f.field("vertex number");
      std::int64_t v = -1;
      const bool integer = detail::parse_integer(field, v) == detail::NumberStatus::ok;
      if (!integer || (v != 0 && v != 1))
        throw InputError(source, line.number, integer ? Item::of("vertex", v).text() : "vertex",
                         "the first vertex must be numbered 0 or 1, not " + detail::quoted(field));
      first = v;
      out.first_index = static_cast<int>(first);
      f.set_item(Item::of("vertex", first));
    } else {
      const std::int64_t v = f.integer("vertex number");
      if (v != first + static_cast<std::int64_t>(k))
        f.fail("numbered " + std::to_string(v) + ", expected " + std::to_string(first + static_cast<std::int64_t>(k)) +
               " (vertices are numbered consecutively from " + std::to_string(first) + ")");
    }
    read_vertex_fields(f, h, out);
    out.point_lines.push_back(line.number);
  }
  return k;
}

void reserve_vertices(const LineReader& lines, const VertexHeader& h, PlanarInput& out) {
  out.attributes_per_point = h.attributes;
  out.has_point_markers = h.markers;
  // The shortest vertex line is "0 0 0" and a line break.
  const std::size_t reserve = reservable(h.count, lines, 6);
  out.points.reserve(reserve);
  out.point_lines.reserve(reserve);
  out.point_attributes.reserve(reservable_values(h.count, h.attributes, lines));
  if (h.markers) out.point_markers.reserve(reserve);
}

// The vertex lines announced by `h`, appended to `out` (which has none yet).
void read_vertices(LineReader& lines, const std::string& source, const VertexHeader& h, PlanarInput& out) {
  reserve_vertices(lines, h, out);
  out.first_index = 0;
  read_vertex_lines(lines, source, h, out, 0, false);
}

// The same for a text that ends with the vertex section (a .node file), parsed in two halves at
// once: this thread reads the first half as usual, a second thread the vertex lines of the second
// half on speculation (their numbers are checked afterwards). Any irregularity there (a bad line,
// a wrong number, too few lines) makes this return false with `out` untouched, and the caller
// parses the whole section again in one pass, which finds and reports it exactly as always.
bool read_vertices_in_halves(const LineReader& lines, const std::string& source, const VertexHeader& h, PlanarInput& out,
                             std::string_view rest) {
  const char* mid = rest.data() + rest.size() / 2;
  const auto* nl = static_cast<const char*>(std::memchr(mid, '\n', static_cast<std::size_t>(rest.data() + rest.size() - mid)));
  if (nl == nullptr) return false;
  const std::string_view a(rest.data(), static_cast<std::size_t>(nl + 1 - rest.data()));
  const std::string_view b(nl + 1, static_cast<std::size_t>(rest.data() + rest.size() - (nl + 1)));

  struct Half {
    PlanarInput data;
    std::vector<std::int64_t> numbers;  // of the complete lines
  } second;
  std::thread helper([&] {
    try {
      LineReader lb(b);
      second.data.attributes_per_point = h.attributes;
      second.data.has_point_markers = h.markers;
      Line line;
      while (lb.next(line)) {
        LineParser f(line, source, Item::named("vertex"));
        const std::int64_t number = f.integer("vertex number");
        read_vertex_fields(f, h, second.data);
        second.numbers.push_back(number);
        second.data.point_lines.push_back(line.number);
      }
    } catch (...) {
      // Lines from the failing one on are not read; whether that matters is decided below.
    }
  });
  PlanarInput first;
  std::size_t k = 0;
  bool ok = true;
  std::size_t lines_in_a = 0;
  try {
    LineReader la(a);
    reserve_vertices(lines, h, first);
    first.first_index = 0;
    k = read_vertex_lines(la, source, h, first, 0, true);
    lines_in_a = la.next_line_number() - 1;
  } catch (...) {
    ok = false;
  }
  helper.join();
  if (!ok || k == 0 || k == h.count) return false;
  const std::size_t need = h.count - k;
  // Fewer complete lines than needed (a bad line among them, or the file ends): the one-pass parse
  // reports it. A bad line after the needed ones is text after the section, which the one-pass
  // parse does not read either.
  if (second.numbers.size() < need) return false;
  for (std::size_t j = 0; j < need; ++j)
    if (second.numbers[j] != first.first_index + static_cast<std::int64_t>(k + j)) return false;
  // Line numbers: the first half's count from the line after the header, the second half's from
  // the line after the first half.
  const std::size_t base = lines.next_line_number() - 1;
  for (std::size_t& n : first.point_lines) n += base;
  const std::size_t offset = base + lines_in_a;
  first.points.insert(first.points.end(), second.data.points.begin(), second.data.points.begin() + static_cast<std::ptrdiff_t>(need));
  const std::size_t na = h.attributes * need;
  first.point_attributes.insert(first.point_attributes.end(), second.data.point_attributes.begin(),
                                second.data.point_attributes.begin() + static_cast<std::ptrdiff_t>(na));
  if (h.markers)
    first.point_markers.insert(first.point_markers.end(), second.data.point_markers.begin(),
                               second.data.point_markers.begin() + static_cast<std::ptrdiff_t>(need));
  for (std::size_t j = 0; j < need; ++j) first.point_lines.push_back(second.data.point_lines[j] + offset);
  out.points = std::move(first.points);
  out.point_attributes = std::move(first.point_attributes);
  out.point_markers = std::move(first.point_markers);
  out.point_lines = std::move(first.point_lines);
  out.attributes_per_point = h.attributes;
  out.has_point_markers = h.markers;
  out.first_index = first.first_index;
  return true;
}

void read_segments(LineReader& lines, const std::string& source, PlanarInput& out) {
  const Line head = header_line(lines, source, "segment header", "the vertices");
  LineParser hf(head, source, Item::named("segment header"));
  const auto count = static_cast<std::size_t>(hf.count("segment count", 0, no_limit));
  out.has_segment_markers = read_marker_flag(hf);
  // The shortest segment line is "0 0 0" and a line break.
  const std::size_t reserve = reservable(count, lines, 6);
  out.segments.reserve(reserve);
  out.segment_lines.reserve(reserve);
  for (std::size_t k = 0; k < count; ++k) {
    const Item item = Item::of("segment", out.first_index + static_cast<std::int64_t>(k));
    const Line line = section_line(lines, source, item, k, count, "segments", head.number);
    LineParser f(line, source, item);
    f.integer("segment number");
    PlanarInput::Segment s;
    s.a = read_index(f, "first endpoint", out.first_index, out.points.size(), "vertex");
    s.b = read_index(f, "second endpoint", out.first_index, out.points.size(), "vertex");
    if (out.has_segment_markers) s.marker = read_marker(f);
    out.segments.push_back(s);
    out.segment_lines.push_back(line.number);
  }
}

void read_holes(LineReader& lines, const std::string& source, PlanarInput& out) {
  const Line head = header_line(lines, source, "hole header", "the segments");
  LineParser hf(head, source, Item::named("hole header"));
  const auto count = static_cast<std::size_t>(hf.count("hole count", 0, no_limit));
  out.holes.reserve(reservable(count, lines, 6));
  for (std::size_t k = 0; k < count; ++k) {
    const Item item = Item::of("hole", out.first_index + static_cast<std::int64_t>(k));
    LineParser f(section_line(lines, source, item, k, count, "holes", head.number), source, item);
    f.integer("hole number");
    const double x = f.real("x coordinate");
    const double y = f.real("y coordinate");
    out.holes.push_back({x, y});
  }
}

// The optional region section: nothing at all after the holes means no regions.
void read_regions(LineReader& lines, const std::string& source, PlanarInput& out) {
  Line head;
  if (!lines.next(head)) return;
  LineParser hf(head, source, Item::named("region header"));
  const auto count = static_cast<std::size_t>(hf.count("region count", 0, no_limit));
  // The shortest region line is "0 0 0 0 0" and a line break.
  out.regions.reserve(reservable(count, lines, 10));
  for (std::size_t k = 0; k < count; ++k) {
    const Item item = Item::of("region", out.first_index + static_cast<std::int64_t>(k));
    LineParser f(section_line(lines, source, item, k, count, "regions", head.number), source, item);
    f.integer("region number");
    Region r;
    r.point.x = f.real("x coordinate");
    r.point.y = f.real("y coordinate");
    r.attribute = f.real("regional attribute");
    r.max_area = f.real("maximum area");
    out.regions.push_back(r);
  }
}

}  // namespace

PlanarInput parse_node(std::string_view text, const std::string& source) {
  LineReader lines(text);
  PlanarInput out;
  out.source = source;
  out.points_source = source;
  const VertexHeader h = read_vertex_header(lines, source);
  // A big file (nothing follows its vertices) is parsed in two halves on two threads.
  constexpr std::size_t two_threads_from = 1u << 20;  // bytes
  if (lines.remaining() >= two_threads_from && h.count >= 4096 &&
      read_vertices_in_halves(lines, source, h, out, text.substr(text.size() - lines.remaining())))
    return out;
  read_vertices(lines, source, h, out);
  return out;
}

PlanarInput parse_poly(std::string_view text, const std::string& source, const NodeLoader& load_node) {
  LineReader lines(text);
  PlanarInput out;
  out.source = source;
  out.points_source = source;
  const VertexHeader h = read_vertex_header(lines, source);
  if (h.count > 0) {
    read_vertices(lines, source, h, out);
  } else if (load_node) {
    PlanarInput nodes = load_node();
    out.points = std::move(nodes.points);
    out.attributes_per_point = nodes.attributes_per_point;
    out.point_attributes = std::move(nodes.point_attributes);
    out.has_point_markers = nodes.has_point_markers;
    out.point_markers = std::move(nodes.point_markers);
    out.first_index = nodes.first_index;
    out.point_lines = std::move(nodes.point_lines);
    out.points_source = std::move(nodes.points_source);
  } else {
    out.attributes_per_point = h.attributes;
    out.has_point_markers = h.markers;
  }
  read_segments(lines, source, out);
  read_holes(lines, source, out);
  read_regions(lines, source, out);
  return out;
}

ElementList parse_ele(std::string_view text, const std::string& source, std::size_t vertex_count, int first_index) {
  check_first_index(first_index, "parse_ele");
  LineReader lines(text);
  Line head;
  if (!lines.next(head))
    throw InputError(source, lines.next_line_number(), "header", "no header line: the file is empty or all comments");
  LineParser hf(head, source, Item::named("header"));
  ElementList out;
  const auto count = static_cast<std::size_t>(hf.count("triangle count", 0, no_limit));
  const std::int64_t nodes = hf.count("nodes per triangle", 3, no_limit);
  if (nodes != 3 && nodes != 6) hf.fail("nodes per triangle must be 3 or 6, not " + std::to_string(nodes));
  out.nodes_per_triangle = static_cast<std::size_t>(nodes);
  out.attributes_per_triangle = static_cast<std::size_t>(hf.count("attribute count", 0, no_limit));
  // The shortest triangle line is "0 0 0 0" and a line break.
  const std::size_t reserve = reservable(count, lines, 8);
  out.triangles.reserve(reserve);
  out.triangle_lines.reserve(reserve);
  out.triangle_attributes.reserve(reservable_values(count, out.attributes_per_triangle, lines));
  static const char* const node_names[] = {"first corner", "second corner", "third corner",
                                           "first midpoint", "second midpoint", "third midpoint"};
  for (std::size_t k = 0; k < count; ++k) {
    const Item item = Item::of("triangle", first_index + static_cast<std::int64_t>(k));
    const Line line = section_line(lines, source, item, k, count, "triangles", head.number);
    LineParser f(line, source, item);
    f.integer("triangle number");
    std::array<std::uint32_t, 3> t{};
    for (std::size_t i = 0; i < out.nodes_per_triangle; ++i) {
      const std::uint32_t v = read_index(f, node_names[i], first_index, vertex_count, "vertex");
      if (i < 3) t[i] = v;
    }
    out.triangles.push_back(t);
    for (std::size_t a = 0; a < out.attributes_per_triangle; ++a)
      out.triangle_attributes.push_back(f.real("attribute", a + 1));
    out.triangle_lines.push_back(line.number);
  }
  return out;
}

EdgeList parse_edge(std::string_view text, const std::string& source, std::size_t vertex_count, int first_index) {
  check_first_index(first_index, "parse_edge");
  LineReader lines(text);
  Line head;
  if (!lines.next(head))
    throw InputError(source, lines.next_line_number(), "header", "no header line: the file is empty or all comments");
  LineParser hf(head, source, Item::named("header"));
  EdgeList out;
  const auto count = static_cast<std::size_t>(hf.count("edge count", 0, no_limit));
  out.has_edge_markers = read_marker_flag(hf);
  const std::size_t reserve = reservable(count, lines, 6);
  out.edges.reserve(reserve);
  out.edge_lines.reserve(reserve);
  for (std::size_t k = 0; k < count; ++k) {
    const Item item = Item::of("edge", first_index + static_cast<std::int64_t>(k));
    const Line line = section_line(lines, source, item, k, count, "edges", head.number);
    LineParser f(line, source, item);
    f.integer("edge number");
    IndexedEdge e;
    e.a = read_index(f, "first endpoint", first_index, vertex_count, "vertex");
    e.b = read_index(f, "second endpoint", first_index, vertex_count, "vertex");
    if (out.has_edge_markers) e.marker = read_marker(f);
    out.edges.push_back(e);
    out.edge_lines.push_back(line.number);
  }
  return out;
}

NeighborList parse_neigh(std::string_view text, const std::string& source, std::size_t triangle_count,
                         int first_index) {
  check_first_index(first_index, "parse_neigh");
  LineReader lines(text);
  Line head;
  if (!lines.next(head))
    throw InputError(source, lines.next_line_number(), "header", "no header line: the file is empty or all comments");
  LineParser hf(head, source, Item::named("header"));
  NeighborList out;
  const auto count = static_cast<std::size_t>(hf.count("triangle count", 0, no_limit));
  const std::int64_t per = hf.count("neighbors per triangle", 3, no_limit);
  if (per != 3) hf.fail("neighbors per triangle must be 3, not " + std::to_string(per));
  const std::size_t reserve = reservable(count, lines, 8);
  out.neighbors.reserve(reserve);
  out.neighbor_lines.reserve(reserve);
  static const char* const names[] = {"first neighbor", "second neighbor", "third neighbor"};
  const auto n = static_cast<std::int64_t>(std::min<std::size_t>(triangle_count, static_cast<std::size_t>(no_limit) / 2));
  for (std::size_t k = 0; k < count; ++k) {
    const Item item = Item::of("triangle", first_index + static_cast<std::int64_t>(k));
    const Line line = section_line(lines, source, item, k, count, "triangles", head.number);
    LineParser f(line, source, item);
    f.integer("triangle number");
    std::array<std::int64_t, 3> nb{};
    for (std::size_t i = 0; i < 3; ++i) {
      const std::int64_t v = f.integer(names[i]);
      if (v == -1) {
        nb[i] = -1;
      } else if (v >= first_index && v - first_index < n) {
        nb[i] = v - first_index;
      } else {
        f.fail(std::string(names[i]) + " " + std::to_string(v) + " is neither -1 nor a triangle number (" +
               (n == 0 ? std::string("there are none")
                       : "numbered " + std::to_string(first_index) + " to " + std::to_string(first_index + n - 1)) +
               ")");
      }
    }
    out.neighbors.push_back(nb);
    out.neighbor_lines.push_back(line.number);
  }
  return out;
}

PlanarInput read_node(const std::string& path) { return parse_node(read_file_text(path).view(), path); }

std::string node_path_for_poly(const std::string& poly_path) {
  constexpr std::string_view ext = ".poly";
  std::string_view base = poly_path;
  if (base.size() >= ext.size() && base.substr(base.size() - ext.size()) == ext) base.remove_suffix(ext.size());
  return std::string(base) + ".node";
}

PlanarInput read_poly(const std::string& path) {
  return parse_poly(read_file_text(path).view(), path, [&path] { return read_node(node_path_for_poly(path)); });
}

ElementList read_ele(const std::string& path, std::size_t vertex_count, int first_index) {
  return parse_ele(read_file_text(path).view(), path, vertex_count, first_index);
}

EdgeList read_edge(const std::string& path, std::size_t vertex_count, int first_index) {
  return parse_edge(read_file(path), path, vertex_count, first_index);
}

NeighborList read_neigh(const std::string& path, std::size_t triangle_count, int first_index) {
  return parse_neigh(read_file(path), path, triangle_count, first_index);
}

}  // namespace gq::io
