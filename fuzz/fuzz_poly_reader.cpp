// libFuzzer target: the Triangle-format readers of gq_io (tools/io) on arbitrary bytes. The first
// byte picks the reader, the rest is the text:
//   byte % 4 == 0   parse_node
//               1   parse_poly (a .poly listing zero vertices has none: no loader)
//               2   parse_poly with a loader: the text splits at its first NUL byte into the .poly
//                   and the .node the loader parses
//               3   parse_ele, parse_edge and parse_neigh of the same text; the second byte gives the
//                   vertex (and triangle) count, the third the first index (its low bit)
// The only outcomes allowed are gq::InputError, or a result that keeps the invariants its type
// documents (indices in range, finite values, consistent sizes) and that comes back exactly the same
// after being written with the writers and read again. Anything else prints what and aborts.
#include <gq/io/mesh_data.hpp>
#include <gq/io/triangle_format.hpp>
#include <gq/io/writers.hpp>
#include <gq/kernel/error.hpp>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>
#include <string_view>

namespace {

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "\nfuzz_poly_reader: %s\n", what);
  std::fflush(stderr);
  std::abort();
}

void require(bool ok, const char* what) {
  if (!ok) fail(what);
}

bool same(double a, double b) {
  std::uint64_t x, y;
  std::memcpy(&x, &a, sizeof x);
  std::memcpy(&y, &b, sizeof y);
  return x == y;
}

bool same(const gq::Point2& a, const gq::Point2& b) { return same(a.x, b.x) && same(a.y, b.y); }

template <class T, class Eq>
bool same_vectors(const std::vector<T>& a, const std::vector<T>& b, Eq eq) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!eq(a[i], b[i])) return false;
  return true;
}

bool finite(const gq::Point2& p) { return std::isfinite(p.x) && std::isfinite(p.y); }

void check_invariants(const gq::io::PlanarInput& in) {
  const std::size_t n = in.points.size();
  for (const auto& p : in.points) require(finite(p), "a point is not finite");
  require(in.point_attributes.size() == n * in.attributes_per_point, "point_attributes has the wrong size");
  for (const double a : in.point_attributes) require(std::isfinite(a), "a point attribute is not finite");
  require(in.point_markers.size() == (in.has_point_markers ? n : 0), "point_markers has the wrong size");
  for (const auto& s : in.segments) require(s.a < n && s.b < n, "a segment endpoint is out of range");
  if (!in.has_segment_markers)
    for (const auto& s : in.segments) require(s.marker == 0, "a segment marker without a marker column");
  for (const auto& h : in.holes) require(finite(h), "a hole is not finite");
  for (const auto& r : in.regions)
    require(finite(r.point) && std::isfinite(r.attribute) && std::isfinite(r.max_area), "a region is not finite");
  require(in.first_index == 0 || in.first_index == 1, "first_index is neither 0 nor 1");
  require(in.point_lines.size() == n, "point_lines has the wrong size");
  require(in.segment_lines.size() == in.segments.size(), "segment_lines has the wrong size");
}

// Written with the file's own numbering and read back: exactly the same data.
void check_round_trip(const gq::io::PlanarInput& in, bool poly) {
  gq::io::WriteOptions options;
  options.first_index = in.first_index;
  options.poly_includes_points = true;
  options.generated_by = "fuzz_poly_reader";
  const gq::io::MeshData mesh = gq::io::to_mesh_data(in);
  const gq::io::PlanarInput back = poly ? gq::io::parse_poly(gq::io::format_poly(mesh, options), "again.poly")
                                        : gq::io::parse_node(gq::io::format_node(mesh, options), "again.node");
  const auto eq_point = [](const gq::Point2& a, const gq::Point2& b) { return same(a, b); };
  require(same_vectors(back.points, in.points, eq_point), "round trip: points differ");
  require(back.attributes_per_point == in.attributes_per_point, "round trip: attribute count differs");
  require(same_vectors(back.point_attributes, in.point_attributes, [](double a, double b) { return same(a, b); }),
          "round trip: point attributes differ");
  require(back.has_point_markers == in.has_point_markers && back.point_markers == in.point_markers,
          "round trip: point markers differ");
  if (!in.points.empty()) require(back.first_index == in.first_index, "round trip: numbering differs");
  if (!poly) return;
  require(back.has_segment_markers == in.has_segment_markers && back.segments == in.segments,
          "round trip: segments differ");
  require(same_vectors(back.holes, in.holes, eq_point), "round trip: holes differ");
  require(same_vectors(back.regions, in.regions,
                       [](const gq::io::Region& a, const gq::io::Region& b) {
                         return same(a.point, b.point) && same(a.attribute, b.attribute) &&
                                same(a.max_area, b.max_area);
                       }),
          "round trip: regions differ");
}

void run_planar(std::string_view text, int mode) {
  if (mode == 0) {
    const gq::io::PlanarInput in = gq::io::parse_node(text, "fuzz.node");
    require(in.segments.empty() && in.holes.empty() && in.regions.empty(), "a .node gave segments, holes or regions");
    check_invariants(in);
    check_round_trip(in, false);
    return;
  }
  gq::io::PlanarInput in;
  if (mode == 1) {
    in = gq::io::parse_poly(text, "fuzz.poly");
  } else {
    const std::size_t nul = text.find('\0');
    const std::string_view poly = text.substr(0, nul);
    const std::string_view node = nul == std::string_view::npos ? std::string_view() : text.substr(nul + 1);
    int calls = 0;
    in = gq::io::parse_poly(poly, "fuzz.poly", [&] {
      ++calls;
      return gq::io::parse_node(node, "fuzz.node");
    });
    require(calls <= 1, "the loader ran more than once");
  }
  check_invariants(in);
  check_round_trip(in, true);
}

void run_mesh_files(std::string_view text, std::size_t vertices, int first) {
  using gq::io::MeshData;
  try {
    const gq::io::ElementList e = gq::io::parse_ele(text, "fuzz.ele", vertices, first);
    require(e.triangle_lines.size() == e.triangles.size(), "triangle_lines has the wrong size");
    require(e.triangle_attributes.size() == e.triangles.size() * e.attributes_per_triangle,
            "triangle_attributes has the wrong size");
    for (const auto& t : e.triangles)
      for (const std::uint32_t v : t) require(v < vertices, "a corner is out of range");
    MeshData m;
    m.points.assign(vertices, gq::Point2{});
    m.triangles = e.triangles;
    m.attributes_per_triangle = e.attributes_per_triangle;
    m.triangle_attributes = e.triangle_attributes;
    gq::io::WriteOptions o;
    o.first_index = first;
    const gq::io::ElementList back = gq::io::parse_ele(gq::io::format_ele(m, o), "again.ele", vertices, first);
    require(back.triangles == e.triangles, "ele round trip: triangles differ");
    require(same_vectors(back.triangle_attributes, e.triangle_attributes, [](double a, double b) { return same(a, b); }),
            "ele round trip: attributes differ");
  } catch (const gq::InputError&) {
  }
  try {
    const gq::io::EdgeList e = gq::io::parse_edge(text, "fuzz.edge", vertices, first);
    require(e.edge_lines.size() == e.edges.size(), "edge_lines has the wrong size");
    for (const auto& g : e.edges) require(g.a < vertices && g.b < vertices, "an edge endpoint is out of range");
    MeshData m;
    m.points.assign(vertices, gq::Point2{});
    m.edges = e.edges;
    m.has_edge_markers = e.has_edge_markers;
    gq::io::WriteOptions o;
    o.first_index = first;
    const gq::io::EdgeList back = gq::io::parse_edge(gq::io::format_edge(m, o), "again.edge", vertices, first);
    require(back.edges == e.edges && back.has_edge_markers == e.has_edge_markers, "edge round trip: edges differ");
  } catch (const gq::InputError&) {
  }
  const gq::io::NeighborList n = gq::io::parse_neigh(text, "fuzz.neigh", vertices, first);
  require(n.neighbor_lines.size() == n.neighbors.size(), "neighbor_lines has the wrong size");
  for (const auto& t : n.neighbors)
    for (const std::int64_t v : t)
      require(v == -1 || (v >= 0 && static_cast<std::uint64_t>(v) < vertices), "a neighbor is out of range");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int mode = data[0] % 4;
  try {
    if (mode < 3) {
      run_planar(std::string_view(reinterpret_cast<const char*>(data + 1), size - 1), mode);
    } else if (size >= 3) {
      run_mesh_files(std::string_view(reinterpret_cast<const char*>(data + 3), size - 3), data[1], data[2] & 1);
    }
  } catch (const gq::InputError&) {
    // The expected answer to bad input.
  } catch (const gq::Error& e) {
    std::fprintf(stderr, "\nfuzz_poly_reader: gq::Error that is not an InputError: %s\n", e.what());
    std::abort();
  } catch (const std::bad_alloc&) {
    throw;  // libFuzzer reports it as out-of-memory
  } catch (const std::exception& e) {
    std::fprintf(stderr, "\nfuzz_poly_reader: unexpected exception: %s\n", e.what());
    std::abort();
  }
  return 0;
}
