// The readers of Triangle's formats: every input feature of .node, .poly, .ele, .edge and .neigh
// files, read to concrete values.
#include <gq/io/files.hpp>
#include <gq/io/triangle_format.hpp>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "io_test_support.hpp"

namespace gq::io::test {
namespace {

const double denorm_min = std::numeric_limits<double>::denorm_min();

}  // namespace

BOOST_AUTO_TEST_SUITE(node_reader)

BOOST_AUTO_TEST_CASE(reads_points_attributes_markers_and_lines) {
  const PlanarInput in = parse_node(
      "4 2 2 1\n"
      "1 0 0 10 -1.5 7\n"
      "2 1 0 11 2.5 0\n"
      "3 1 1 12 3.5 -2\n"
      "4 0 1 13 4.5 1\n",
      "box.node");
  BOOST_TEST(in.points.size() == 4u);
  BOOST_TEST(in.points[2].x == 1.0);
  BOOST_TEST(in.points[2].y == 1.0);
  BOOST_TEST(in.points[3].x == 0.0);
  BOOST_TEST(in.points[3].y == 1.0);
  BOOST_TEST(in.attributes_per_point == 2u);
  BOOST_TEST(in.point_attributes == (std::vector<double>{10, -1.5, 11, 2.5, 12, 3.5, 13, 4.5}),
             boost::test_tools::per_element());
  BOOST_TEST(in.has_point_markers);
  BOOST_TEST(in.point_markers == (std::vector<int>{7, 0, -2, 1}), boost::test_tools::per_element());
  BOOST_TEST(in.first_index == 1);
  BOOST_TEST(in.point_lines == (std::vector<std::size_t>{2, 3, 4, 5}), boost::test_tools::per_element());
  BOOST_TEST(in.segments.empty());
  BOOST_TEST(in.source == "box.node");
  BOOST_TEST(in.points_source == "box.node");
}

// A big file is parsed in two halves on two threads: the result must be the one-pass result in
// every respect, and every error found and placed exactly as in one pass, wherever it is.
namespace big {
struct Text {
  std::string text;
  std::vector<Point2> points;
  std::vector<std::size_t> lines;
};
// n vertices numbered from `first`, with two attributes and a marker, comments and blank lines
// sprinkled in; line numbers of the vertex lines recorded.
Text make(std::size_t n, int first) {
  Text t;
  std::size_t line = 1;
  t.text = "# a big node file\n";
  ++line;
  t.text += std::to_string(n) + " 2 2 1\n";
  ++line;
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 997 == 0) {
      t.text += "\n   # comment\n";
      line += 2;
    }
    const double x = static_cast<double>(i) * 0.001 + 0.1, y = 1.0 / (static_cast<double>(i) + 3.0);
    char buf[160];
    std::snprintf(buf, sizeof buf, "%zu %.17g %.17g %zu -%zu.5 %d\n", i + static_cast<std::size_t>(first), x, y, i, i,
                  static_cast<int>(i % 3));
    t.text += buf;
    t.points.push_back({x, y});
    t.lines.push_back(line++);
  }
  return t;
}
// The line number and text of the line holding vertex i.
std::size_t line_of(const Text& t, std::size_t i) { return t.lines[i]; }
void replace_line(Text& t, std::size_t i, const std::string& with) {
  std::size_t pos = 0;
  for (std::size_t l = 1; l < t.lines[i]; ++l) pos = t.text.find('\n', pos) + 1;
  const std::size_t end = t.text.find('\n', pos);
  t.text.replace(pos, end - pos, with);
}
}  // namespace big

BOOST_AUTO_TEST_CASE(big_files_parse_in_two_halves_exactly_as_in_one_pass) {
  for (const int first : {0, 1}) {
    const big::Text t = big::make(120000, first);
    BOOST_REQUIRE_GT(t.text.size(), 2u << 20);
    const PlanarInput in = parse_node(t.text, "big.node");
    BOOST_TEST(in.first_index == first);
    BOOST_REQUIRE_EQUAL(in.points.size(), t.points.size());
    bool same = true;
    for (std::size_t i = 0; i < t.points.size() && same; ++i) same = in.points[i] == t.points[i];
    BOOST_TEST(same);
    BOOST_TEST(in.point_lines == t.lines, boost::test_tools::per_element());
    BOOST_REQUIRE_EQUAL(in.point_attributes.size(), 2 * t.points.size());
    BOOST_TEST(in.point_attributes[2 * 100000] == 100000.0);
    BOOST_TEST(in.point_attributes[2 * 100000 + 1] == -100000.5);
    BOOST_TEST(in.point_markers[100001] == static_cast<int>(100001 % 3));
  }
}

BOOST_AUTO_TEST_CASE(big_files_report_errors_in_either_half_at_their_line) {
  const std::size_t n = 120000;
  struct Bad {
    std::size_t vertex;
    std::string line;
    std::string expect;  // in the message
  };
  const std::vector<Bad> cases{
      {10, "11 0.5 zz 1 2 0", "zz"},                        // first half: malformed number
      {90000, "90001 0.5 zz 1 2 0", "zz"},                  // second half: malformed number
      {90000, "90005 0.5 0.5 1 2 0", "expected 90001"},     // second half: numbering
      {n - 1, std::to_string(n) + " 0.5 0.5 1 2", "marker"},  // the very last line: missing marker
  };
  for (const Bad& b : cases) {
    big::Text t = big::make(n, 1);
    big::replace_line(t, b.vertex, b.line);
    try {
      (void)parse_node(t.text, "big.node");
      BOOST_ERROR("no error for a bad vertex " << b.vertex);
    } catch (const InputError& e) {
      BOOST_TEST_MESSAGE(e.what());
      BOOST_TEST(e.line() == big::line_of(t, b.vertex));
      BOOST_TEST(std::string(e.what()).find(b.expect) != std::string::npos, e.what());
    }
  }
  // Cut short in the second half: "file ends after 110000 of 120000 vertices".
  big::Text t = big::make(n, 1);
  std::size_t pos = 0;
  for (std::size_t l = 1; l < t.lines[110000]; ++l) pos = t.text.find('\n', pos) + 1;
  t.text.resize(pos);
  try {
    (void)parse_node(t.text, "big.node");
    BOOST_ERROR("no error for a truncated big file");
  } catch (const InputError& e) {
    BOOST_TEST(std::string(e.what()).find("110000 of 120000") != std::string::npos, e.what());
  }
  // Text after the section is not read, in one pass or in two.
  big::Text u = big::make(n, 1);
  u.text += "garbage that is not a vertex line\n";
  BOOST_TEST(parse_node(u.text, "big.node").points.size() == n);
}

BOOST_AUTO_TEST_CASE(zero_based_numbering_is_taken_from_the_first_vertex) {
  const PlanarInput in = parse_node("3 2 0 0\n0 5 6\n1 7 8\n2 9 10\n", "z.node");
  BOOST_TEST(in.first_index == 0);
  BOOST_TEST(in.points.size() == 3u);
  BOOST_TEST(in.points[0].x == 5.0);
  BOOST_TEST(in.points[2].y == 10.0);
  BOOST_TEST(!in.has_point_markers);
  BOOST_TEST(in.point_markers.empty());
  BOOST_TEST(in.point_attributes.empty());
}

BOOST_AUTO_TEST_CASE(comments_blank_lines_and_tabs_anywhere) {
  const PlanarInput in = parse_node(
      "# a leading comment\n"
      "\n"
      "   \t \n"
      "3\t2 0 1   # header comment\n"
      "# between vertices\n"
      "1 0.5 0.25 4#glued comment\n"
      "\n"
      "2\t\t-1\t 2 5   \n"
      "   3 3 4 6 # trailing\n"
      "# after the last vertex\n",
      "c.node");
  BOOST_TEST(in.points.size() == 3u);
  BOOST_TEST(in.points[0].x == 0.5);
  BOOST_TEST(in.points[0].y == 0.25);
  BOOST_TEST(in.points[1].x == -1.0);
  BOOST_TEST(in.points[1].y == 2.0);
  BOOST_TEST(in.point_markers == (std::vector<int>{4, 5, 6}), boost::test_tools::per_element());
  BOOST_TEST(in.point_lines == (std::vector<std::size_t>{6, 8, 9}), boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(crlf_line_ends) {
  const PlanarInput in = parse_node("2 2 1 1\r\n0 1 2 3 4\r\n# c\r\n\r\n1 5 6 7 8\r\n", "crlf.node");
  BOOST_TEST(in.points.size() == 2u);
  BOOST_TEST(in.points[1].x == 5.0);
  BOOST_TEST(in.points[1].y == 6.0);
  BOOST_TEST(in.point_attributes == (std::vector<double>{3, 7}), boost::test_tools::per_element());
  BOOST_TEST(in.point_markers == (std::vector<int>{4, 8}), boost::test_tools::per_element());
  BOOST_TEST(in.point_lines == (std::vector<std::size_t>{2, 5}), boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(header_fields_default_as_in_triangle) {
  // "<n>" alone means dimension 2, no attributes, no markers.
  const PlanarInput in = parse_node("2\n1 0 0\n2 1 1\n", "short.node");
  BOOST_TEST(in.points.size() == 2u);
  BOOST_TEST(in.attributes_per_point == 0u);
  BOOST_TEST(!in.has_point_markers);
  const PlanarInput in2 = parse_node("1 2\n0 3 4\n", "short2.node");
  BOOST_TEST(in2.points.size() == 1u);
  BOOST_TEST(in2.points[0].y == 4.0);
}

BOOST_AUTO_TEST_CASE(extra_fields_and_trailing_lines_are_ignored) {
  const PlanarInput in = parse_node("2 2 0 0 extra header fields\n0 1 2 99 junk\n1 3 4\n2 5 6\nmore junk\n", "x.node");
  BOOST_TEST(in.points.size() == 2u);
  BOOST_TEST(in.points[1].x == 3.0);
  BOOST_TEST(in.points[1].y == 4.0);
}

BOOST_AUTO_TEST_CASE(last_line_without_line_break) {
  const PlanarInput in = parse_node("1 2 0 1\n0 -3 -4 9", "eof.node");
  BOOST_TEST(in.points.size() == 1u);
  BOOST_TEST(in.points[0].x == -3.0);
  BOOST_TEST(in.point_markers[0] == 9);
}

BOOST_AUTO_TEST_CASE(zero_vertices) {
  const PlanarInput in = parse_node("0 2 1 1\n", "none.node");
  BOOST_TEST(in.points.empty());
  BOOST_TEST(in.attributes_per_point == 1u);
  BOOST_TEST(in.has_point_markers);
  BOOST_TEST(in.point_markers.empty());
}

BOOST_AUTO_TEST_CASE(numbers_read_like_strtod) {
  const PlanarInput in = parse_node(
      "7 2 0 0\n"
      "0 +1.5 -.5\n"
      "1 5. 1e-300\n"
      "2 0x1p-3 -0X1.8P1\n"
      "3 1e-320 2.4703282292062328e-324\n"
      "4 1e-400 -1e-400\n"
      "5 -0 1.7976931348623157e308\n"
      "6 0x1p-1080 1E+2\n",
      "num.node");
  BOOST_TEST(in.points[0].x == 1.5);
  BOOST_TEST(in.points[0].y == -0.5);
  BOOST_TEST(in.points[1].x == 5.0);
  BOOST_TEST(in.points[1].y == 1e-300);
  BOOST_TEST(in.points[2].x == 0.125);
  BOOST_TEST(in.points[2].y == -3.0);
  BOOST_TEST(in.points[3].x == 1e-320);  // a subnormal, exactly as strtod rounds it
  BOOST_TEST(in.points[3].y == denorm_min);  // just above half the smallest subnormal: rounds up
  BOOST_TEST(bits(in.points[4].x) == bits(0.0));  // underflow to +0
  BOOST_TEST(bits(in.points[4].y) == bits(-0.0));  // and to -0
  BOOST_TEST(bits(in.points[5].x) == bits(-0.0));
  BOOST_TEST(in.points[5].y == std::numeric_limits<double>::max());
  BOOST_TEST(bits(in.points[6].x) == bits(0.0));
  BOOST_TEST(in.points[6].y == 100.0);
}

BOOST_AUTO_TEST_CASE(integers_with_signs_and_leading_zeros) {
  const PlanarInput in = parse_node(
      "+2 2 0 1\n"
      "0000000000000000000000001 0 0 -2147483648\n"
      "+2 1 1 2147483647\n",
      "int.node");
  BOOST_TEST(in.first_index == 1);
  BOOST_TEST(in.points.size() == 2u);
  BOOST_TEST(in.point_markers == (std::vector<int>{-2147483647 - 1, 2147483647}), boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(read_node_reads_a_file) {
  const ScratchDir dir;
  dir.write("a.node", "2 2 0 0\n1 0.1 0.2\n2 0.3 0.4\n");
  const PlanarInput in = read_node(dir.file("a.node"));
  BOOST_TEST(in.points.size() == 2u);
  BOOST_TEST(in.points[1].x == 0.3);
  BOOST_TEST(in.points[1].y == 0.4);
  BOOST_TEST(in.source == dir.file("a.node"));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(poly_reader)

const char* const square_with_hole =
    "# a square with a square hole\n"
    "8 2 1 1\n"
    "1 0 0 0.5 1\n"
    "2 4 0 0.5 1\n"
    "3 4 4 0.5 1\n"
    "4 0 4 0.5 1\n"
    "5 1 1 0.5 2\n"
    "6 3 1 0.5 2\n"
    "7 3 3 0.5 2\n"
    "8 1 3 0.5 2\n"
    "8 1\n"
    "1 1 2 5\n"
    "2 2 3 5\n"
    "3 3 4 5\n"
    "4 4 1 5\n"
    "5 5 6 6\n"
    "6 6 7 6\n"
    "7 7 8 6\n"
    "8 8 5 6\n"
    "1\n"
    "1 2 2\n"
    "2\n"
    "1 0.5 0.5 10 0.25\n"
    "2 3.5 3.5 20 -1\n";

BOOST_AUTO_TEST_CASE(reads_vertices_segments_holes_and_regions) {
  const PlanarInput in = parse_poly(square_with_hole, "sq.poly");
  BOOST_TEST(in.points.size() == 8u);
  BOOST_TEST(in.first_index == 1);
  BOOST_TEST(in.points[6].x == 3.0);
  BOOST_TEST(in.points[6].y == 3.0);
  BOOST_TEST(in.point_markers[4] == 2);
  BOOST_TEST(in.has_segment_markers);
  BOOST_TEST(in.segments.size() == 8u);
  // File numbers 4 -> 1 become 0-based 3 -> 0.
  BOOST_TEST(in.segments[3].a == 3u);
  BOOST_TEST(in.segments[3].b == 0u);
  BOOST_TEST(in.segments[3].marker == 5);
  BOOST_TEST(in.segments[7].a == 7u);
  BOOST_TEST(in.segments[7].b == 4u);
  BOOST_TEST(in.segments[7].marker == 6);
  BOOST_TEST(in.segment_lines.front() == 12u);
  BOOST_TEST(in.segment_lines.back() == 19u);
  BOOST_TEST(in.holes.size() == 1u);
  BOOST_TEST(in.holes[0].x == 2.0);
  BOOST_TEST(in.holes[0].y == 2.0);
  BOOST_TEST(in.regions.size() == 2u);
  BOOST_TEST(in.regions[0].point.x == 0.5);
  BOOST_TEST(in.regions[0].attribute == 10.0);
  BOOST_TEST(in.regions[0].max_area == 0.25);
  BOOST_TEST(in.regions[1].point.y == 3.5);
  BOOST_TEST(in.regions[1].attribute == 20.0);
  BOOST_TEST(in.regions[1].max_area == -1.0);
}

BOOST_AUTO_TEST_CASE(region_section_may_be_absent) {
  const PlanarInput in = parse_poly("3 2 0 0\n0 0 0\n1 1 0\n2 0 1\n3 0\n0 0 1\n1 1 2\n2 2 0\n0\n", "tri.poly");
  BOOST_TEST(in.points.size() == 3u);
  BOOST_TEST(in.first_index == 0);
  BOOST_TEST(!in.has_segment_markers);
  BOOST_TEST(in.segments.size() == 3u);
  BOOST_TEST(in.segments[2].a == 2u);
  BOOST_TEST(in.segments[2].b == 0u);
  BOOST_TEST(in.segments[2].marker == 0);
  BOOST_TEST(in.holes.empty());
  BOOST_TEST(in.regions.empty());
}

BOOST_AUTO_TEST_CASE(region_section_with_zero_regions_and_trailing_comments) {
  const PlanarInput in = parse_poly("2 2 0 0\n1 0 0\n2 1 0\n1\n1 1 2\n0\n0\n# the end\n", "r.poly");
  BOOST_TEST(in.segments.size() == 1u);
  BOOST_TEST(in.segments[0].a == 0u);
  BOOST_TEST(in.segments[0].b == 1u);
  BOOST_TEST(in.regions.empty());
}

BOOST_AUTO_TEST_CASE(segment_header_without_marker_field) {
  const PlanarInput in = parse_poly("2 2 0 0\n0 0 0\n1 1 1\n1\n0 1 0 # reversed\n0\n", "s.poly");
  BOOST_TEST(!in.has_segment_markers);
  BOOST_TEST(in.segments.size() == 1u);
  BOOST_TEST(in.segments[0].a == 1u);
  BOOST_TEST(in.segments[0].b == 0u);
}

BOOST_AUTO_TEST_CASE(degenerate_segment_is_kept) {
  const PlanarInput in = parse_poly("2 2 0 0\n0 0 0\n1 1 1\n1 0\n0 1 1\n0\n", "d.poly");
  BOOST_TEST(in.segments.size() == 1u);
  BOOST_TEST(in.segments[0].a == 1u);
  BOOST_TEST(in.segments[0].b == 1u);
}

BOOST_AUTO_TEST_CASE(comments_crlf_and_blank_lines_in_every_section) {
  const PlanarInput in = parse_poly(
      "3 2 0 1 # vertices\r\n\r\n1 0 0 1\r\n2 1 0 1 # c\r\n3 0 1 1\r\n"
      "# segments\r\n3 1\r\n1 1 2 3\r\n\r\n2 2 3 3\r\n3 3 1 3\r\n"
      "  # holes\r\n1\r\n1 0.1 0.1 # a hole\r\n"
      "# regions\r\n1\r\n1 0.2 0.2 7 0.5\r\n",
      "crlf.poly");
  BOOST_TEST(in.points.size() == 3u);
  BOOST_TEST(in.segments.size() == 3u);
  BOOST_TEST(in.segments[1].a == 1u);
  BOOST_TEST(in.segments[1].b == 2u);
  BOOST_TEST(in.segments[1].marker == 3);
  BOOST_TEST(in.segment_lines == (std::vector<std::size_t>{8, 10, 11}), boost::test_tools::per_element());
  BOOST_TEST(in.holes.size() == 1u);
  BOOST_TEST(in.holes[0].y == 0.1);
  BOOST_TEST(in.regions.size() == 1u);
  BOOST_TEST(in.regions[0].attribute == 7.0);
  BOOST_TEST(in.regions[0].max_area == 0.5);
}

BOOST_AUTO_TEST_CASE(zero_vertices_take_the_loaders_node) {
  int calls = 0;
  const NodeLoader loader = [&calls] {
    ++calls;
    return parse_node("3 2 1 1\n1 0 0 9 4\n2 2 0 8 4\n3 0 2 7 4\n", "outside.node");
  };
  const PlanarInput in = parse_poly("0 2 1 1\n2 1\n1 1 2 3\n2 2 3 3\n0\n", "inside.poly", loader);
  BOOST_TEST(calls == 1);
  BOOST_TEST(in.points.size() == 3u);
  BOOST_TEST(in.points[1].x == 2.0);
  BOOST_TEST(in.point_attributes == (std::vector<double>{9, 8, 7}), boost::test_tools::per_element());
  BOOST_TEST(in.point_markers == (std::vector<int>{4, 4, 4}), boost::test_tools::per_element());
  BOOST_TEST(in.first_index == 1);
  BOOST_TEST(in.points_source == "outside.node");
  BOOST_TEST(in.source == "inside.poly");
  BOOST_TEST(in.point_lines == (std::vector<std::size_t>{2, 3, 4}), boost::test_tools::per_element());
  BOOST_TEST(in.segments.size() == 2u);
  BOOST_TEST(in.segments[1].a == 1u);
  BOOST_TEST(in.segments[1].b == 2u);
  BOOST_TEST(in.segment_lines == (std::vector<std::size_t>{3, 4}), boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(loader_is_not_called_when_the_poly_has_vertices) {
  int calls = 0;
  const PlanarInput in = parse_poly("1 2 0 0\n0 0 0\n0 0\n0\n", "p.poly", [&calls] {
    ++calls;
    return PlanarInput{};
  });
  BOOST_TEST(calls == 0);
  BOOST_TEST(in.points.size() == 1u);
}

BOOST_AUTO_TEST_CASE(read_poly_loads_the_node_file_of_the_same_base_name) {
  const ScratchDir dir;
  dir.write("shape.node", "4 2 0 0\n0 0 0\n1 1 0\n2 1 1\n3 0 1\n");
  dir.write("shape.poly", "0 2 0 0\n4 0\n0 0 1\n1 1 2\n2 2 3\n3 3 0\n1\n0 0.5 0.5\n");
  const PlanarInput in = read_poly(dir.file("shape.poly"));
  BOOST_TEST(in.points.size() == 4u);
  BOOST_TEST(in.points[2].x == 1.0);
  BOOST_TEST(in.points[2].y == 1.0);
  BOOST_TEST(in.first_index == 0);
  BOOST_TEST(in.segments.size() == 4u);
  BOOST_TEST(in.segments[3].a == 3u);
  BOOST_TEST(in.segments[3].b == 0u);
  BOOST_TEST(in.holes.size() == 1u);
  BOOST_TEST(in.points_source == dir.file("shape.node"));
  BOOST_TEST(in.source == dir.file("shape.poly"));
  BOOST_TEST(node_path_for_poly("a/b.poly") == "a/b.node");
  BOOST_TEST(node_path_for_poly("a/b") == "a/b.node");
}

BOOST_AUTO_TEST_CASE(read_poly_reports_a_missing_node_file) {
  const ScratchDir dir;
  dir.write("lonely.poly", "0 2 0 0\n0 0\n0\n");
  const std::string node = dir.file("lonely.node");
  expect_input_error([&] { read_poly(dir.file("lonely.poly")); }, 0, "", "cannot open");
  try {
    read_poly(dir.file("lonely.poly"));
  } catch (const InputError& e) {
    BOOST_TEST(e.source() == node);
  }
}

BOOST_AUTO_TEST_CASE(errors_in_the_node_file_name_the_node_file) {
  const ScratchDir dir;
  dir.write("bad.node", "2 2 0 0\n0 0 0\n1 nan 0\n");
  dir.write("bad.poly", "0 2 0 0\n0 0\n0\n");
  try {
    read_poly(dir.file("bad.poly"));
    BOOST_ERROR("no error");
  } catch (const InputError& e) {
    BOOST_TEST(e.source() == dir.file("bad.node"));
    BOOST_TEST(e.line() == 3u);
    BOOST_TEST(e.item() == "vertex 1");
  }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(mesh_readers)

BOOST_AUTO_TEST_CASE(ele_triangles_and_attributes) {
  const ElementList e = parse_ele("2 3 1\n1 1 2 3 0.5\n# c\n2 3 4 1 -2\n", "m.ele", 4, 1);
  BOOST_TEST(e.triangles.size() == 2u);
  BOOST_TEST((e.triangles[0] == std::array<std::uint32_t, 3>{0, 1, 2}));
  BOOST_TEST((e.triangles[1] == std::array<std::uint32_t, 3>{2, 3, 0}));
  BOOST_TEST(e.attributes_per_triangle == 1u);
  BOOST_TEST(e.triangle_attributes == (std::vector<double>{0.5, -2}), boost::test_tools::per_element());
  BOOST_TEST(e.triangle_lines == (std::vector<std::size_t>{2, 4}), boost::test_tools::per_element());
  BOOST_TEST(e.nodes_per_triangle == 3u);
}

BOOST_AUTO_TEST_CASE(ele_quadratic_triangles_keep_the_corners) {
  const ElementList e = parse_ele("1 6 0\n0 0 1 2 3 4 5\n", "q.ele", 6, 0);
  BOOST_TEST(e.nodes_per_triangle == 6u);
  BOOST_TEST((e.triangles[0] == std::array<std::uint32_t, 3>{0, 1, 2}));
  expect_input_error([] { parse_ele("1 6 0\n0 0 1 2 3 4 6\n", "q.ele", 6, 0); }, 2, "triangle 0",
                     "third midpoint 6 is not a vertex number (numbered 0 to 5)");
}

BOOST_AUTO_TEST_CASE(edge_endpoints_and_markers) {
  const EdgeList e = parse_edge("3 1\n1 1 2 1\n2 2 3 0\n3 3 1 -4\n", "m.edge", 3, 1);
  BOOST_TEST(e.has_edge_markers);
  BOOST_TEST(e.edges.size() == 3u);
  BOOST_TEST(e.edges[2].a == 2u);
  BOOST_TEST(e.edges[2].b == 0u);
  BOOST_TEST(e.edges[2].marker == -4);
  BOOST_TEST(e.edge_lines == (std::vector<std::size_t>{2, 3, 4}), boost::test_tools::per_element());
  const EdgeList plain = parse_edge("1 0\n0 0 1\n", "p.edge", 2, 0);
  BOOST_TEST(!plain.has_edge_markers);
  BOOST_TEST(plain.edges[0].b == 1u);
  BOOST_TEST(plain.edges[0].marker == 0);
}

BOOST_AUTO_TEST_CASE(neigh_minus_one_is_no_neighbor) {
  const NeighborList n = parse_neigh("2 3\n1 -1 2 -1\n2 1 -1 -1\n", "m.neigh", 2, 1);
  BOOST_TEST(n.neighbors.size() == 2u);
  BOOST_TEST((n.neighbors[0] == std::array<std::int64_t, 3>{-1, 1, -1}));
  BOOST_TEST((n.neighbors[1] == std::array<std::int64_t, 3>{0, -1, -1}));
  const NeighborList z = parse_neigh("1 3\n0 -1 -1 0\n", "z.neigh", 1, 0);
  BOOST_TEST((z.neighbors[0] == std::array<std::int64_t, 3>{-1, -1, 0}));
}

BOOST_AUTO_TEST_CASE(first_index_must_be_0_or_1) {
  BOOST_CHECK_THROW(parse_ele("0 3 0\n", "x", 0, 2), Error);
  BOOST_CHECK_THROW(parse_edge("0 0\n", "x", 0, -1), Error);
  BOOST_CHECK_THROW(parse_neigh("0 3\n", "x", 0, 5), Error);
}

BOOST_AUTO_TEST_CASE(read_ele_edge_neigh_from_files) {
  const ScratchDir dir;
  dir.write("m.ele", "1 3 0\n1 1 2 3\n");
  dir.write("m.edge", "1 0\n1 3 1\n");
  dir.write("m.neigh", "1 3\n1 -1 -1 -1\n");
  BOOST_TEST(read_ele(dir.file("m.ele"), 3, 1).triangles[0][2] == 2u);
  BOOST_TEST(read_edge(dir.file("m.edge"), 3, 1).edges[0].a == 2u);
  BOOST_TEST(read_neigh(dir.file("m.neigh"), 1, 1).neighbors[0][0] == -1);
  expect_input_error([&] { read_ele(dir.file("none.ele"), 3, 1); }, 0, "", "cannot open");
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::io::test
