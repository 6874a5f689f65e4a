// The writers: exact text of Triangle-format output, exact round trips through the readers, the
// exchange formats parsed back, determinism, checked preconditions and atomic output.
#include <gq/io/files.hpp>
#include <gq/io/triangle_format.hpp>
#include <gq/io/writers.hpp>

#include <test_rng.hpp>

#include <charconv>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <limits>
#include <sstream>
#include <string_view>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#endif

#include "io_test_support.hpp"

namespace gq::io::test {
namespace {

using gq::test::Rng;
using Tri = std::array<std::uint32_t, 3>;

// Three points, one attribute and a marker each; one triangle with an attribute; two segments; one
// hole and one region; three edges.
MeshData small_mesh() {
  MeshData m;
  m.points = {{0.0, 0.0}, {1.5, -2.0}, {1e-300, 0.1}};
  m.attributes_per_point = 1;
  m.point_attributes = {7.0, -0.5, 1e22};
  m.has_point_markers = true;
  m.point_markers = {1, 0, -3};
  m.triangles = {Tri{0, 1, 2}};
  m.attributes_per_triangle = 1;
  m.triangle_attributes = {2.5};
  m.neighbors = {{-1, -1, -1}};
  m.has_edge_markers = true;
  m.edges = {{0, 1, 1}, {1, 2, 0}, {2, 0, 2}};
  m.has_segment_markers = true;
  m.segments = {{0, 1, 5}, {1, 2, 0}};
  m.holes = {{0.25, 0.5}};
  m.regions = {Region{{0.1, 0.2}, 3.0, -1.0}};
  return m;
}

// The unit square as two counterclockwise triangles.
MeshData square() {
  MeshData m;
  m.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  m.triangles = {Tri{0, 1, 2}, Tri{0, 2, 3}};
  m.neighbors = {{-1, 1, -1}, {-1, -1, 0}};
  m.segments = {{0, 1, 0}, {1, 2, 0}, {2, 3, 0}, {3, 0, 0}};
  return m;
}

WriteOptions one_based(const std::string& generated_by = "gqmesh -p box.poly") {
  WriteOptions o;
  o.first_index = 1;
  o.generated_by = generated_by;
  return o;
}

// Doubles that are hard to print and read back: signed zeros, subnormals, extremes, decimals that
// are not binary fractions, large integers, and random bit patterns.
std::vector<double> awkward_doubles(std::size_t random_count) {
  std::vector<double> v = {0.0,
                           -0.0,
                           std::numeric_limits<double>::denorm_min(),
                           -std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::max(),
                           -std::numeric_limits<double>::max(),
                           0.1,
                           1.0 / 3.0,
                           1e22,
                           1e23,
                           123456789012345680.0,
                           9007199254740993.0,
                           0x1.fffffffffffffp-1,
                           -2.5e-310};
  Rng rng(20261213);
  while (v.size() < 15 + random_count) {
    const auto high = static_cast<std::uint64_t>(rng.integer(0, 0xffffffff));
    const std::uint64_t u = high << 32 | static_cast<std::uint64_t>(rng.integer(0, 0xffffffff));
    double x;
    std::memcpy(&x, &u, sizeof x);
    if (std::isfinite(x)) v.push_back(x);
  }
  return v;
}

MeshData awkward_mesh(std::size_t n) {
  const std::vector<double> d = awkward_doubles(3 * n);
  MeshData m;
  Rng rng(7);
  for (std::size_t i = 0; i < n; ++i) m.points.push_back({d[(3 * i) % d.size()], d[(3 * i + 1) % d.size()]});
  m.attributes_per_point = 2;
  for (std::size_t i = 0; i < n; ++i) {
    m.point_attributes.push_back(d[(3 * i + 2) % d.size()]);
    m.point_attributes.push_back(static_cast<double>(i) * 0.1);
  }
  m.has_point_markers = true;
  for (std::size_t i = 0; i < n; ++i) m.point_markers.push_back(rng.small(-1000000, 1000000));
  const auto pick = [&] { return static_cast<std::uint32_t>(rng.integer(0, static_cast<std::int64_t>(n) - 1)); };
  for (std::size_t i = 0; i < n; ++i) {
    m.triangles.push_back(Tri{pick(), pick(), pick()});
    m.triangle_attributes.push_back(d[(5 * i) % d.size()]);
    m.neighbors.push_back({rng.integer(-1, static_cast<std::int64_t>(n) - 1), -1,
                           rng.integer(-1, static_cast<std::int64_t>(n) - 1)});
    m.edges.push_back({pick(), pick(), rng.small(-5, 5)});
    m.segments.push_back({pick(), pick(), rng.small(-5, 5)});
  }
  m.attributes_per_triangle = 1;
  m.has_edge_markers = true;
  m.has_segment_markers = true;
  m.holes = {{d[3], d[4]}, {-0.0, 1e-310}};
  m.regions = {Region{{d[5], d[6]}, d[7], 0.5}, Region{{1, 2}, -0.0, -1.0}};
  return m;
}

std::size_t count(std::string_view text, std::string_view what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string_view::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> w;
  std::istringstream in(line);
  for (std::string s; in >> s;) w.push_back(s);
  return w;
}

double number(const std::string& s) {
  double v = 0.0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  BOOST_TEST((r.ec == std::errc() && r.ptr == s.data() + s.size()), "not a number: " << s);
  return v;
}

std::uint64_t integer(const std::string& s) {
  std::uint64_t v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  BOOST_TEST((r.ec == std::errc() && r.ptr == s.data() + s.size()), "not an integer: " << s);
  return v;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(triangle_writers)

BOOST_AUTO_TEST_CASE(node_text) {
  BOOST_TEST(format_node(small_mesh(), one_based()) ==
             "3 2 1 1\n"
             "1 0 0 7 1\n"
             "2 1.5 -2 -0.5 0\n"
             "3 1e-300 0.1 1e+22 -3\n"
             "# Generated by gqmesh -p box.poly\n");
  MeshData plain = small_mesh();
  plain.attributes_per_point = 0;
  plain.point_attributes.clear();
  plain.has_point_markers = false;
  BOOST_TEST(format_node(plain) == "3 2 0 0\n0 0 0\n1 1.5 -2\n2 1e-300 0.1\n");
}

BOOST_AUTO_TEST_CASE(ele_text) {
  BOOST_TEST(format_ele(small_mesh(), one_based()) == "1 3 1\n1 1 2 3 2.5\n# Generated by gqmesh -p box.poly\n");
  BOOST_TEST(format_ele(square()) == "2 3 0\n0 0 1 2\n1 0 2 3\n");
}

BOOST_AUTO_TEST_CASE(poly_text_with_vertices_in_the_node_file) {
  BOOST_TEST(format_poly(small_mesh(), one_based()) ==
             "0 2 1 1\n"
             "2 1\n"
             "1 1 2 5\n"
             "2 2 3 0\n"
             "1\n"
             "1 0.25 0.5\n"
             "1\n"
             "1 0.1 0.2 3 -1\n"
             "# Generated by gqmesh -p box.poly\n");
}

BOOST_AUTO_TEST_CASE(poly_text_with_its_own_vertices_and_no_regions) {
  WriteOptions o;
  o.poly_includes_points = true;
  BOOST_TEST(format_poly(square(), o) ==
             "4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0 1\n4 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n0\n");
}

BOOST_AUTO_TEST_CASE(edge_text) {
  BOOST_TEST(format_edge(small_mesh()) == "3 1\n0 0 1 1\n1 1 2 0\n2 2 0 2\n");
  MeshData m = small_mesh();
  m.has_edge_markers = false;
  BOOST_TEST(format_edge(m, one_based("")) == "3 0\n1 1 2\n2 2 3\n3 3 1\n");
}

BOOST_AUTO_TEST_CASE(neigh_text) {
  BOOST_TEST(format_neigh(square(), one_based("gqmesh -n sq")) == "2 3\n1 -1 2 -1\n2 -1 -1 1\n# Generated by gqmesh -n sq\n");
  BOOST_TEST(format_neigh(square()) == "2 3\n0 -1 1 -1\n1 -1 -1 0\n");
}

BOOST_AUTO_TEST_CASE(generated_by_stays_on_one_line) {
  BOOST_TEST(format_ele(square(), one_based("a\nb\r\nc")) == "2 3 0\n1 1 2 3\n2 1 3 4\n# Generated by a b  c\n");
}

BOOST_AUTO_TEST_CASE(empty_mesh) {
  const MeshData m;
  BOOST_TEST(format_node(m) == "0 2 0 0\n");
  BOOST_TEST(format_ele(m) == "0 3 0\n");
  BOOST_TEST(format_poly(m) == "0 2 0 0\n0 0\n0\n");
  BOOST_TEST(format_edge(m) == "0 0\n");
  BOOST_TEST(format_neigh(m) == "0 3\n");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(round_trips)

BOOST_AUTO_TEST_CASE(node_round_trip_is_exact_0_and_1_based) {
  const MeshData m = awkward_mesh(400);
  for (const int first : {0, 1}) {
    BOOST_TEST_CONTEXT("first_index " << first) {
      WriteOptions o;
      o.first_index = first;
      o.generated_by = "gqmesh test";
      const PlanarInput in = parse_node(format_node(m, o), "rt.node");
      BOOST_TEST(in.first_index == first);
      BOOST_TEST(same_bits(in.points, m.points));
      BOOST_TEST(in.attributes_per_point == 2u);
      BOOST_TEST(same_bits(in.point_attributes, m.point_attributes));
      BOOST_TEST(in.has_point_markers);
      BOOST_TEST(in.point_markers == m.point_markers, boost::test_tools::per_element());
      BOOST_TEST(in.point_lines.back() == m.points.size() + 1);
    }
  }
}

BOOST_AUTO_TEST_CASE(poly_round_trip_is_exact_with_inline_vertices) {
  const MeshData m = awkward_mesh(300);
  for (const int first : {0, 1}) {
    BOOST_TEST_CONTEXT("first_index " << first) {
      WriteOptions o;
      o.first_index = first;
      o.poly_includes_points = true;
      const PlanarInput in = parse_poly(format_poly(m, o), "rt.poly");
      BOOST_TEST(same_bits(in.points, m.points));
      BOOST_TEST(same_bits(in.point_attributes, m.point_attributes));
      BOOST_TEST(in.point_markers == m.point_markers, boost::test_tools::per_element());
      BOOST_TEST(in.has_segment_markers);
      BOOST_TEST(in.segments == m.segments, boost::test_tools::per_element());
      BOOST_TEST(same_bits(in.holes, m.holes));
      BOOST_TEST(in.regions.size() == m.regions.size());
      for (std::size_t i = 0; i < in.regions.size(); ++i) {
        BOOST_TEST(bits(in.regions[i].point.x) == bits(m.regions[i].point.x));
        BOOST_TEST(bits(in.regions[i].point.y) == bits(m.regions[i].point.y));
        BOOST_TEST(bits(in.regions[i].attribute) == bits(m.regions[i].attribute));
        BOOST_TEST(bits(in.regions[i].max_area) == bits(m.regions[i].max_area));
      }
      // And back again: the same text.
      BOOST_TEST(format_poly(to_mesh_data(in), o) == format_poly(m, o));
    }
  }
}

BOOST_AUTO_TEST_CASE(poly_with_a_separate_node_file_round_trips_through_read_poly) {
  const ScratchDir dir;
  const MeshData m = awkward_mesh(50);
  for (const int first : {0, 1}) {
    BOOST_TEST_CONTEXT("first_index " << first) {
      WriteOptions o;
      o.first_index = first;
      write_node(dir.file("out.1.node"), m, o);
      write_poly(dir.file("out.1.poly"), m, o);
      const PlanarInput in = read_poly(dir.file("out.1.poly"));
      BOOST_TEST(in.first_index == first);
      BOOST_TEST(same_bits(in.points, m.points));
      BOOST_TEST(in.segments == m.segments, boost::test_tools::per_element());
      BOOST_TEST(in.points_source == dir.file("out.1.node"));
    }
  }
}

BOOST_AUTO_TEST_CASE(ele_edge_neigh_round_trips) {
  const MeshData m = awkward_mesh(200);
  for (const int first : {0, 1}) {
    BOOST_TEST_CONTEXT("first_index " << first) {
      WriteOptions o;
      o.first_index = first;
      const ElementList e = parse_ele(format_ele(m, o), "rt.ele", m.points.size(), first);
      BOOST_TEST(e.triangles == m.triangles, boost::test_tools::per_element());
      BOOST_TEST(same_bits(e.triangle_attributes, m.triangle_attributes));
      const EdgeList g = parse_edge(format_edge(m, o), "rt.edge", m.points.size(), first);
      BOOST_TEST(g.has_edge_markers);
      BOOST_TEST(g.edges == m.edges, boost::test_tools::per_element());
      const NeighborList n = parse_neigh(format_neigh(m, o), "rt.neigh", m.triangles.size(), first);
      BOOST_TEST(n.neighbors == m.neighbors, boost::test_tools::per_element());
    }
  }
}

BOOST_AUTO_TEST_CASE(large_sections_formatted_by_two_threads_round_trip_in_order) {
  // More than 4 blocks of 2^15 lines: the writers format these sections on two threads.
  const MeshData m = awkward_mesh(150001);
  const ScratchDir dir;
  for (const int first : {0, 1}) {
    BOOST_TEST_CONTEXT("first_index " << first) {
      WriteOptions o;
      o.first_index = first;
      const std::string node = format_node(m, o);
      const PlanarInput in = parse_node(node, "big.node");
      BOOST_TEST(same_bits(in.points, m.points));
      BOOST_TEST(same_bits(in.point_attributes, m.point_attributes));
      BOOST_TEST(in.point_markers == m.point_markers);
      const std::string ele = format_ele(m, o);
      const ElementList e = parse_ele(ele, "big.ele", m.points.size(), first);
      BOOST_TEST(e.triangles == m.triangles);
      BOOST_TEST(same_bits(e.triangle_attributes, m.triangle_attributes));
      // Streamed to a file in chunks: the same bytes.
      write_node(dir.file("big.node"), m, o);
      write_ele(dir.file("big.ele"), m, o);
      BOOST_TEST(slurp(dir.file("big.node")) == node);
      BOOST_TEST(slurp(dir.file("big.ele")) == ele);
    }
  }
}

BOOST_AUTO_TEST_CASE(read_then_write_then_read_is_the_identity) {
  const std::string text =
      "# hand-written\n4 2 1 1\n1 0 0 1.25 3\n2 1e-5 0 2 3\n3 1 1 3 3 # c\n4 0 0x1p-2 4 3\n"
      "4 1\n1 1 2 1\n2 2 3 1\n3 3 4 1\n4 4 1 1\n1\n1 0.5 0.5\n1\n1 0.1 0.1 2 0.01\n";
  const PlanarInput a = parse_poly(text, "hand.poly");
  WriteOptions o;
  o.first_index = a.first_index;
  o.poly_includes_points = true;
  const std::string written = format_poly(to_mesh_data(a), o);
  BOOST_TEST(written ==
             "4 2 1 1\n1 0 0 1.25 3\n2 1e-05 0 2 3\n3 1 1 3 3\n4 0 0.25 4 3\n"
             "4 1\n1 1 2 1\n2 2 3 1\n3 3 4 1\n4 4 1 1\n1\n1 0.5 0.5\n1\n1 0.1 0.1 2 0.01\n");
  const PlanarInput b = parse_poly(written, "again.poly");
  BOOST_TEST(same_bits(a.points, b.points));
  BOOST_TEST(a.segments == b.segments, boost::test_tools::per_element());
  BOOST_TEST(a.regions == b.regions, boost::test_tools::per_element());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(exchange_formats)

BOOST_AUTO_TEST_CASE(vtk_parses_back) {
  const MeshData m = small_mesh();
  const std::vector<std::string> l = lines_of(format_vtk(m, "a title"));
  BOOST_TEST_REQUIRE(l.size() >= 14u);
  BOOST_TEST(l[0] == "# vtk DataFile Version 3.0");
  BOOST_TEST(l[1] == "a title");
  BOOST_TEST(l[2] == "ASCII");
  BOOST_TEST(l[3] == "DATASET UNSTRUCTURED_GRID");
  BOOST_TEST(l[4] == "POINTS 3 double");
  for (std::size_t i = 0; i < 3; ++i) {
    const auto w = words(l[5 + i]);
    BOOST_TEST_REQUIRE(w.size() == 3u);
    BOOST_TEST(number(w[0]) == m.points[i].x);
    BOOST_TEST(number(w[1]) == m.points[i].y);
    BOOST_TEST(w[2] == "0");
  }
  BOOST_TEST(l[8] == "CELLS 1 4");
  BOOST_TEST(l[9] == "3 0 1 2");
  BOOST_TEST(l[10] == "CELL_TYPES 1");
  BOOST_TEST(l[11] == "5");
  BOOST_TEST(l[12] == "POINT_DATA 3");
  BOOST_TEST(l[13] == "SCALARS marker int 1");
  BOOST_TEST(l[14] == "LOOKUP_TABLE default");
  BOOST_TEST(l[15] == "1");
  BOOST_TEST(l[17] == "-3");
  BOOST_TEST(l[18] == "SCALARS attribute_1 double 1");
  BOOST_TEST(l[22] == "1e+22");
  BOOST_TEST(l[23] == "CELL_DATA 1");
  BOOST_TEST(l[26] == "2.5");
  BOOST_TEST(l.size() == 27u);
}

BOOST_AUTO_TEST_CASE(vtk_counts_of_a_larger_mesh) {
  const MeshData m = awkward_mesh(100);
  const std::string text = format_vtk(m, std::string(400, 't'));
  const std::vector<std::string> l = lines_of(text);
  BOOST_TEST(l[1].size() == 255u);
  BOOST_TEST(l[4] == "POINTS 100 double");
  BOOST_TEST(l[5 + 100] == "CELLS 100 400");
  BOOST_TEST(l[5 + 100 + 1 + 100] == "CELL_TYPES 100");
  BOOST_TEST(count(text, "\n5\n") >= 1u);
  for (std::size_t i = 0; i < 100; ++i) {
    const auto w = words(l[106 + i]);
    BOOST_TEST_REQUIRE(w.size() == 4u);
    BOOST_TEST(w[0] == "3");
    for (std::size_t k = 0; k < 3; ++k) BOOST_TEST(integer(w[k + 1]) == m.triangles[i][k]);
  }
}

BOOST_AUTO_TEST_CASE(msh_41_parses_back) {
  const MeshData m = square();
  const std::vector<std::string> l = lines_of(format_msh(m));
  const std::vector<std::string> expected = {"$MeshFormat", "4.1 0 8", "$EndMeshFormat", "$Entities", "0 0 1 0",
                                             "1 0 0 0 1 1 0 0 0", "$EndEntities", "$Nodes", "1 4 1 4", "2 1 0 4",
                                             "1", "2", "3", "4", "0 0 0", "1 0 0", "1 1 0", "0 1 0", "$EndNodes",
                                             "$Elements", "1 2 1 2", "2 1 2 2", "1 1 2 3", "2 1 3 4", "$EndElements"};
  BOOST_TEST(l == expected, boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(msh_41_block_structure_of_a_larger_mesh) {
  const MeshData m = awkward_mesh(60);
  const std::vector<std::string> l = lines_of(format_msh(m));
  std::size_t i = 0;
  while (i < l.size() && l[i] != "$Nodes") ++i;
  BOOST_TEST_REQUIRE(i + 2 < l.size());
  BOOST_TEST(l[i + 1] == "1 60 1 60");  // blocks, nodes, min tag, max tag
  BOOST_TEST(l[i + 2] == "2 1 0 60");   // entity dimension, tag, parametric, nodes in block
  for (std::size_t k = 0; k < 60; ++k) BOOST_TEST(integer(l[i + 3 + k]) == k + 1);
  for (std::size_t k = 0; k < 60; ++k) {
    const auto w = words(l[i + 63 + k]);
    BOOST_TEST_REQUIRE(w.size() == 3u);
    BOOST_TEST(bits(number(w[0])) == bits(m.points[k].x));
    BOOST_TEST(bits(number(w[1])) == bits(m.points[k].y));
  }
  BOOST_TEST(l[i + 123] == "$EndNodes");
  BOOST_TEST(l[i + 124] == "$Elements");
  BOOST_TEST(l[i + 125] == "1 60 1 60");
  BOOST_TEST(l[i + 126] == "2 1 2 60");
  for (std::size_t k = 0; k < 60; ++k) {
    const auto w = words(l[i + 127 + k]);
    BOOST_TEST_REQUIRE(w.size() == 4u);
    BOOST_TEST(integer(w[0]) == k + 1);
    for (std::size_t c = 0; c < 3; ++c) BOOST_TEST(integer(w[c + 1]) == m.triangles[k][c] + 1u);
  }
  BOOST_TEST(l[i + 187] == "$EndElements");
  BOOST_TEST(l.size() == i + 188);
}

BOOST_AUTO_TEST_CASE(msh_of_an_empty_mesh_has_empty_sections) {
  BOOST_TEST(format_msh(MeshData{}) ==
             "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n0 0 1 0\n1 0 0 0 0 0 0 0 0\n$EndEntities\n"
             "$Nodes\n0 0 0 0\n$EndNodes\n$Elements\n0 0 0 0\n$EndElements\n");
}

BOOST_AUTO_TEST_CASE(obj_parses_back) {
  BOOST_TEST(format_obj(square(), "gqmesh sq") ==
             "# Generated by gqmesh sq\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1 2 3\nf 1 3 4\n");
  const MeshData m = awkward_mesh(80);
  const std::vector<std::string> l = lines_of(format_obj(m));
  BOOST_TEST_REQUIRE(l.size() == 160u);
  for (std::size_t k = 0; k < 80; ++k) {
    const auto v = words(l[k]);
    BOOST_TEST_REQUIRE(v.size() == 4u);
    BOOST_TEST(v[0] == "v");
    BOOST_TEST(bits(number(v[1])) == bits(m.points[k].x));
    BOOST_TEST(v[3] == "0");
    const auto f = words(l[80 + k]);
    BOOST_TEST_REQUIRE(f.size() == 4u);
    BOOST_TEST(f[0] == "f");
    BOOST_TEST(integer(f[3]) == m.triangles[k][2] + 1u);
  }
}

BOOST_AUTO_TEST_CASE(svg_is_one_path_per_layer_upright_in_its_viewbox) {
  MeshData m;
  m.points = {{10, 5}, {12, 5}, {12, 6}, {10, 6}};  // 2 x 1
  m.triangles = {Tri{0, 1, 2}, Tri{0, 2, 3}};
  m.segments = {{0, 1, 0}};
  SvgOptions o;
  o.draw_vertices = true;
  o.title = "a <b> & \"c\"";
  const std::string svg = format_svg(m, o);
  BOOST_TEST(svg.rfind("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\"", 0) == 0u);
  BOOST_TEST(svg.find("viewBox=\"-20.000 -20.000 1040.000 540.000\"") != std::string::npos);
  BOOST_TEST(svg.find("<title>a &lt;b&gt; &amp; &quot;c&quot;</title>") != std::string::npos);
  BOOST_TEST(count(svg, "<path ") == 3u);
  BOOST_TEST(count(svg, "Z") == 2u);
  // y up: the point (10, 5), lowest, is drawn at the bottom (y = 500), (12, 6) at the top.
  BOOST_TEST(svg.find("d=\"M0.000 500.000L1000.000 500.000L1000.000 0.000Z") != std::string::npos);
  // The segment is its own, thicker path.
  BOOST_TEST(svg.find("d=\"M0.000 500.000L1000.000 500.000\"/>") != std::string::npos);
  BOOST_TEST(count(svg, "h0") == 4u);
  BOOST_TEST(svg.size() > 7u);
  BOOST_TEST(svg.substr(svg.size() - 7) == "</svg>\n");
  BOOST_TEST(count(svg, "<svg") == 1u);
}

BOOST_AUTO_TEST_CASE(svg_draws_marked_edges_when_there_are_no_segments) {
  MeshData m = square();
  m.segments.clear();
  m.has_edge_markers = true;
  m.edges = {{0, 1, 1}, {1, 2, 0}, {0, 2, 0}};
  const std::string svg = format_svg(m);
  BOOST_TEST(count(svg, "<path ") == 2u);
  BOOST_TEST(svg.find("d=\"M0.000 1000.000L1000.000 1000.000\"/>") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(svg_of_degenerate_and_huge_meshes) {
  const std::string empty = format_svg(MeshData{});
  BOOST_TEST(empty.find("viewBox=\"-20.000 -20.000 40.000 40.000\"") != std::string::npos);
  BOOST_TEST(count(empty, "<path") == 0u);
  MeshData huge;
  huge.points = {{-std::numeric_limits<double>::max(), 0}, {std::numeric_limits<double>::max(), 0}, {0, 1e308}};
  huge.triangles = {Tri{0, 1, 2}};
  const std::string svg = format_svg(huge);
  BOOST_TEST(svg.find("inf") == std::string::npos);
  BOOST_TEST(svg.find("nan") == std::string::npos);
  // Half the longer side is max: the x range maps to [0, 1000], y = 1e308 to the top.
  BOOST_TEST(svg.find("d=\"M0.000 278.134L1000.000 278.134L500.000 0.000Z") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(writer_contracts)

BOOST_AUTO_TEST_CASE(output_is_deterministic) {
  const MeshData a = awkward_mesh(500);
  const MeshData b = a;
  WriteOptions o;
  o.first_index = 1;
  o.generated_by = "gqmesh -pq";
  BOOST_TEST(format_node(a, o) == format_node(b, o));
  BOOST_TEST(format_ele(a, o) == format_ele(b, o));
  BOOST_TEST(format_poly(a, o) == format_poly(b, o));
  BOOST_TEST(format_edge(a, o) == format_edge(b, o));
  BOOST_TEST(format_neigh(a, o) == format_neigh(b, o));
  BOOST_TEST(format_vtk(a) == format_vtk(b));
  BOOST_TEST(format_msh(a) == format_msh(b));
  BOOST_TEST(format_obj(a) == format_obj(b));
  BOOST_TEST(format_svg(a) == format_svg(b));
  const ScratchDir dir;
  write_ele(dir.file("1.ele"), a, o);
  write_ele(dir.file("2.ele"), b, o);
  BOOST_TEST(slurp(dir.file("1.ele")) == slurp(dir.file("2.ele")));
  BOOST_TEST(slurp(dir.file("1.ele")) == format_ele(a, o));
}

BOOST_AUTO_TEST_CASE(broken_preconditions_throw_before_writing) {
  const ScratchDir dir;
  MeshData m = square();
  m.triangles[1][2] = 4;
  BOOST_CHECK_THROW(format_ele(m), Error);
  BOOST_CHECK_THROW(write_vtk(dir.file("x.vtk"), m), Error);
  BOOST_CHECK_THROW(format_msh(m), Error);
  BOOST_CHECK_THROW(format_obj(m), Error);
  BOOST_CHECK_THROW(format_svg(m), Error);
  m = square();
  m.points[2].y = std::numeric_limits<double>::quiet_NaN();
  BOOST_CHECK_THROW(write_node(dir.file("x.node"), m), Error);
  m = square();
  m.neighbors[0][1] = 2;
  BOOST_CHECK_THROW(format_neigh(m), Error);
  m.neighbors.pop_back();
  BOOST_CHECK_THROW(format_neigh(m), Error);
  m = square();
  m.segments[0].b = 9;
  BOOST_CHECK_THROW(format_poly(m), Error);
  m = square();
  m.attributes_per_point = 1;
  BOOST_CHECK_THROW(format_node(m), Error);
  m = square();
  m.has_point_markers = true;
  BOOST_CHECK_THROW(format_node(m), Error);
  m = square();
  WriteOptions o;
  o.first_index = 2;
  BOOST_CHECK_THROW(format_node(m, o), Error);
  BOOST_TEST(dir.entries().empty());
  try {
    MeshData bad = square();
    bad.edges = {{0, 7, 0}};
    format_edge(bad);
    BOOST_ERROR("no error");
  } catch (const Error& e) {
    BOOST_TEST(std::string(e.what()) == ".edge writer: invalid mesh: edge 0 refers to vertex 7 of 4");
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(atomic_writes)

// PendingNodeFile: written first with the old markers, then brought up to date; the result must be
// the text write_node gives for the final mesh, whether the changed markers keep their width (one
// block rewritten in place) or not (the whole file again), and nothing is left when it is dropped.
BOOST_AUTO_TEST_CASE(pending_node_file_ends_as_write_node_would_write_it) {
  const ScratchDir dir;
  MeshData m = awkward_mesh(20000);  // 20 blocks of lines
  for (std::size_t i = 0; i < m.points.size(); ++i) m.point_markers[i] = i % 3 == 0 ? 0 : m.point_markers[i];
  WriteOptions o;
  o.first_index = 1;
  o.generated_by = "pending test";
  struct Case {
    const char* name;
    std::vector<std::uint32_t> changed;
    int value;
  };
  const std::vector<Case> cases = {{"no change", {}, 0},
                                   {"0 becomes 1 in a few blocks (in place)", {3, 4998, 1500, 3, 2049, 19998}, 1},
                                   {"0 becomes 1 everywhere", {}, 1},
                                   {"0 becomes 123 (wider)", {6, 2100}, 123}};
  for (const Case& c : cases) {
    BOOST_TEST_CONTEXT(c.name) {
      MeshData final_mesh = m;
      std::vector<std::uint32_t> changed = c.changed;
      if (std::string(c.name) == "0 becomes 1 everywhere")
        for (std::uint32_t i = 0; i < m.points.size(); i += 3) changed.push_back(i);
      const std::string path = dir.file("p.1.node");
      std::filesystem::remove(path);
      {
        PendingNodeFile pending(path, m, o);
        BOOST_TEST(!std::filesystem::exists(path));  // not before commit()
        for (const std::uint32_t i : changed) {
          BOOST_REQUIRE(m.point_markers[i] == 0);
          final_mesh.point_markers[i] = c.value;
        }
        pending.update_markers(final_mesh, changed);
        pending.commit();
      }
      BOOST_TEST(slurp(path) == format_node(final_mesh, o));
      BOOST_TEST(dir.entries() == std::vector<std::string>{"p.1.node"}, boost::test_tools::per_element());
    }
  }
  // Markers dropped altogether: the whole file again.
  {
    const std::string path = dir.file("q.1.node");
    PendingNodeFile pending(path, m, o);
    MeshData no_markers = m;
    no_markers.has_point_markers = false;
    pending.update_markers(no_markers, {});
    pending.commit();
    BOOST_TEST(slurp(path) == format_node(no_markers, o));
  }
  // Other points: refused. Dropped before commit(): no file, no temporary.
  {
    PendingNodeFile pending(dir.file("r.1.node"), m, o);
    MeshData fewer = m;
    fewer.points.pop_back();
    fewer.point_attributes.resize(fewer.points.size() * 2);
    fewer.point_markers.pop_back();
    BOOST_CHECK_THROW(pending.update_markers(fewer, {}), gq::Error);
    const std::vector<std::uint32_t> out_of_range = {20000};
    BOOST_CHECK_THROW(pending.update_markers(m, out_of_range), gq::Error);
  }
  BOOST_TEST(!std::filesystem::exists(dir.file("r.1.node")));
  BOOST_TEST(dir.entries().size() == 2u);
}

BOOST_AUTO_TEST_CASE(success_leaves_exactly_the_target) {
  const ScratchDir dir;
  write_node(dir.file("a.node"), square());
  BOOST_TEST(slurp(dir.file("a.node")) == format_node(square()));
  BOOST_TEST(dir.entries() == std::vector<std::string>{"a.node"}, boost::test_tools::per_element());
  // Replacing an existing file.
  dir.write("b.ele", "old content\n");
  write_ele(dir.file("b.ele"), square());
  BOOST_TEST(slurp(dir.file("b.ele")) == "2 3 0\n0 0 1 2\n1 0 2 3\n");
  BOOST_TEST(dir.entries() == (std::vector<std::string>{"a.node", "b.ele"}), boost::test_tools::per_element());
  write_file_atomically(dir.file("empty"), "");
  BOOST_TEST(std::filesystem::file_size(dir.file("empty")) == 0u);
}

BOOST_AUTO_TEST_CASE(missing_directory_throws_and_leaves_nothing) {
  const ScratchDir dir;
  const std::string path = dir.file("no-such-dir/out.node");
  try {
    write_node(path, square());
    BOOST_ERROR("no error");
  } catch (const InputError&) {
    BOOST_ERROR("an output failure is not an input error");
  } catch (const Error& e) {
    BOOST_TEST(std::string(e.what()).find("cannot write " + path) == 0u);
    BOOST_TEST(std::string(e.what()).find("No such file or directory") != std::string::npos);
  }
  BOOST_TEST(dir.entries().empty());
}

BOOST_AUTO_TEST_CASE(unwritable_directory_throws_and_leaves_nothing) {
  // A regular file where a directory should be: unwritable even for root.
  const ScratchDir dir;
  dir.write("plain", "x");
  BOOST_CHECK_THROW(write_msh(dir.file("plain/out.msh"), square()), Error);
  BOOST_CHECK_THROW(write_obj("/proc/gq-io-test.obj", square()), Error);
  BOOST_TEST(!std::filesystem::exists("/proc/gq-io-test.obj"));
  BOOST_TEST(dir.entries() == std::vector<std::string>{"plain"}, boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(target_that_is_a_directory_throws_and_removes_the_temporary) {
  const ScratchDir dir;
  std::filesystem::create_directory(dir.path() / "out.svg");
  BOOST_CHECK_THROW(write_svg(dir.file("out.svg"), square()), Error);
  BOOST_TEST(dir.entries() == std::vector<std::string>{"out.svg"}, boost::test_tools::per_element());
  BOOST_TEST(std::filesystem::is_directory(dir.path() / "out.svg"));
  BOOST_CHECK_THROW(write_file_atomically(dir.path().string() + "/", "x"), Error);
}

#if defined(__unix__) || defined(__APPLE__)
BOOST_AUTO_TEST_CASE(full_disk_throws_keeps_the_old_file_and_removes_the_temporary) {
  // A file size limit makes write() fail with EFBIG part way, as a full disk fails with ENOSPC.
  const ScratchDir dir;
  dir.write("big.node", "old\n");
  const MeshData m = awkward_mesh(20000);  // about a megabyte of text
  rlimit old{};
  BOOST_TEST_REQUIRE(getrlimit(RLIMIT_FSIZE, &old) == 0);
  const auto old_handler = std::signal(SIGXFSZ, SIG_IGN);
  rlimit small = old;
  small.rlim_cur = 64 * 1024;
  BOOST_TEST_REQUIRE(setrlimit(RLIMIT_FSIZE, &small) == 0);
  std::string message;
  try {
    write_node(dir.file("big.node"), m);
  } catch (const Error& e) {
    message = e.what();
  }
  setrlimit(RLIMIT_FSIZE, &old);
  std::signal(SIGXFSZ, old_handler);
  BOOST_TEST(message.find("cannot write " + dir.file("big.node")) == 0u);
  BOOST_TEST(slurp(dir.file("big.node")) == "old\n");
  BOOST_TEST(dir.entries() == std::vector<std::string>{"big.node"}, boost::test_tools::per_element());
}
#endif

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::io::test
