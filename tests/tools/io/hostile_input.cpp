// Bad input: one case per way a file can be wrong, each checked for the exception type, the line,
// the item and the gist of the message.
#include <gq/io/files.hpp>
#include <gq/io/triangle_format.hpp>

#include <chrono>
#include <string>

#include "io_test_support.hpp"

namespace gq::io::test {
namespace {

void node(const std::string& text) { parse_node(text, "bad.node"); }
void poly(const std::string& text) { parse_poly(text, "bad.poly"); }

}  // namespace

BOOST_AUTO_TEST_SUITE(hostile_input)

BOOST_AUTO_TEST_CASE(nan_coordinate_is_rejected) {
  expect_input_error([] { node("3 2 0 0\n1 0 0\n2 NaN 0\n3 1 1\n"); }, 3, "vertex 2",
                     "x coordinate is not finite (NaN or infinity): 'NaN'");
}

BOOST_AUTO_TEST_CASE(infinite_coordinate_is_rejected) {
  expect_input_error([] { node("2 2 0 0\n0 0 0\n1 1 -inf\n"); }, 3, "vertex 1",
                     "y coordinate is not finite (NaN or infinity): '-inf'");
}

BOOST_AUTO_TEST_CASE(overflowing_coordinate_is_rejected) {
  expect_input_error([] { node("1 2 0 0\n0 1e400 0\n"); }, 2, "vertex 0", "x coordinate overflows a double");
  expect_input_error([] { node("1 2 0 0\n0 0 -0x1p1024\n"); }, 2, "vertex 0", "y coordinate overflows a double");
}

BOOST_AUTO_TEST_CASE(nan_attribute_hole_and_region_values_are_rejected) {
  expect_input_error([] { node("1 2 2 0\n0 0 0 1 nan\n"); }, 2, "vertex 0", "attribute 2 is not finite");
  expect_input_error([] { poly("0 2 0 0\n0 0\n1\n1 inf 0\n"); }, 4, "hole 0", "x coordinate is not finite");
  expect_input_error([] { poly("0 2 0 0\n0 0\n0\n1\n1 0 0 1 nan\n"); }, 5, "region 0",
                     "maximum area is not finite");
}

BOOST_AUTO_TEST_CASE(truncated_vertex_section) {
  expect_input_error([] { node("4 2 0 0\n1 0 0\n2 1 0\n"); }, 4, "vertex 3",
                     "file ends after 2 of 4 vertices (the header on line 1 announces 4)");
  // Without a final line break the missing vertex is still on the line after the last.
  expect_input_error([] { node("# c\n3 2 0 0\n0 0 0\n1 1 1"); }, 5, "vertex 2", "file ends after 2 of 3 vertices");
}

BOOST_AUTO_TEST_CASE(truncated_poly_sections) {
  expect_input_error([] { poly("1 2 0 0\n0 0 0\n"); }, 3, "segment header", "file ends before the segment header");
  expect_input_error([] { poly("2 2 0 0\n0 0 0\n1 1 1\n2 0\n0 0 1\n"); }, 6, "segment 1",
                     "file ends after 1 of 2 segments (the header on line 4 announces 2)");
  expect_input_error([] { poly("2 2 0 0\n0 0 0\n1 1 1\n1 0\n0 0 1\n# no holes\n"); }, 7, "hole header",
                     "file ends before the hole header");
  expect_input_error([] { poly("0 2 0 0\n0 0\n2\n1 0 0\n"); }, 5, "hole 1", "file ends after 1 of 2 holes");
  expect_input_error([] { poly("0 2 0 0\n0 0\n0\n3\n1 0 0 1 1\n"); }, 6, "region 1", "file ends after 1 of 3 regions");
}

BOOST_AUTO_TEST_CASE(malformed_numbers) {
  expect_input_error([] { node("1 2 0 0\n0 0.2.5 0\n"); }, 2, "vertex 0", "x coordinate is not a number: '0.2.5'");
  expect_input_error([] { node("1 2 0 0\n0 1 abc\n"); }, 2, "vertex 0", "y coordinate is not a number: 'abc'");
  expect_input_error([] { node("1 2 0 0\n0 1e 0\n"); }, 2, "vertex 0", "x coordinate is not a number: '1e'");
  expect_input_error([] { node("1 2 0 0\n0 --1 0\n"); }, 2, "vertex 0", "not a number: '--1'");
  expect_input_error([] { node("1 2 0 0\n0 +-1 0\n"); }, 2, "vertex 0", "not a number: '+-1'");
  expect_input_error([] { node("1 2 0 0\n0 0x 0\n"); }, 2, "vertex 0", "not a number: '0x'");
  expect_input_error([] { node("1 2 0 0\n0 0x-1p3 0\n"); }, 2, "vertex 0", "not a number: '0x-1p3'");
  expect_input_error([] { node("1 2 0 0\n0 1,5 0\n"); }, 2, "vertex 0", "not a number: '1,5'");
  expect_input_error([] { node("x 2 0 0\n"); }, 1, "header", "vertex count is not an integer: 'x'");
}

BOOST_AUTO_TEST_CASE(integer_fields_must_be_integers) {
  expect_input_error([] { node("3.0 2 0 0\n"); }, 1, "header", "vertex count is not an integer: '3.0'");
  expect_input_error([] { node("1 2 0 1\n0 0 0 1.5\n"); }, 2, "vertex 0", "boundary marker is not an integer: '1.5'");
  expect_input_error([] { poly("2 2 0 0\n0 0 0\n1 1 1\n1 0\n0 0 1.0\n0\n"); }, 5, "segment 0",
                     "second endpoint is not an integer: '1.0'");
  expect_input_error([] { node("2 2 0 0\n0 0 0\n1e0 1 1\n"); }, 3, "vertex 1", "vertex number is not an integer: '1e0'");
  expect_input_error([] { node("1 2 0 1\n0 0 0 99999999999\n"); }, 2, "vertex 0",
                     "boundary marker must be in -2147483648..2147483647, not 99999999999");
  expect_input_error([] { node("99999999999999999999 2 0 0\n"); }, 1, "header", "vertex count is out of range");
  expect_input_error([] { poly("0 2 0 0\n9223372036854775808 0\n"); }, 2, "segment header",
                     "segment count is out of range: '9223372036854775808'");
  expect_input_error([] { node("1 2 0 1\n0 0 0 -2147483649\n"); }, 2, "vertex 0",
                     "boundary marker must be in -2147483648..2147483647, not -2147483649");
  expect_input_error([] { node("1 2 0 1\n0 0 0 -9223372036854775809\n"); }, 2, "vertex 0",
                     "boundary marker is out of range: '-9223372036854775809'");
  expect_input_error([] { node("1 2 0 1\n0 0 0 12x\n"); }, 2, "vertex 0", "boundary marker is not an integer: '12x'");
  expect_input_error([] { node("1 2 0 1\n0 0 0 -\n"); }, 2, "vertex 0", "boundary marker is not an integer: '-'");
}

BOOST_AUTO_TEST_CASE(missing_fields) {
  expect_input_error([] { node("1 2 0 0\n0 1\n"); }, 2, "vertex 0", "missing y coordinate");
  expect_input_error([] { node("2 2 0 0\n0 1 1\n1\n"); }, 3, "vertex 1", "missing x coordinate");
  expect_input_error([] { node("1 2 3 0\n0 1 1 7 8\n"); }, 2, "vertex 0", "missing attribute 3");
  expect_input_error([] { node("1 2 0 1\n1 1 1 # marker forgotten\n"); }, 2, "vertex 1", "missing boundary marker");
  expect_input_error([] { poly("2 2 0 0\n0 0 0\n1 1 1\n1 0\n0 0\n0\n"); }, 5, "segment 0", "missing second endpoint");
  expect_input_error([] { poly("2 2 0 0\n0 0 0\n1 1 1\n1 1\n0 0 1\n0\n"); }, 5, "segment 0", "missing boundary marker");
  expect_input_error([] { poly("0 2 0 0\n0 0\n1\n0 5\n"); }, 4, "hole 0", "missing y coordinate");
  expect_input_error([] { poly("0 2 0 0\n0 0\n0\n1\n0 5 5 1\n"); }, 5, "region 0", "missing maximum area");
}

BOOST_AUTO_TEST_CASE(negative_counts) {
  expect_input_error([] { node("-1 2 0 0\n"); }, 1, "header", "vertex count is negative: '-1'");
  expect_input_error([] { node("1 2 -2 0\n"); }, 1, "header", "attribute count is negative: '-2'");
  expect_input_error([] { poly("0 2 0 0\n-3 0\n0\n"); }, 2, "segment header", "segment count is negative: '-3'");
  expect_input_error([] { poly("0 2 0 0\n0 0\n-1\n"); }, 3, "hole header", "hole count is negative: '-1'");
  expect_input_error([] { poly("0 2 0 0\n0 0\n0\n-7\n"); }, 4, "region header", "region count is negative: '-7'");
}

BOOST_AUTO_TEST_CASE(absurd_counts_fail_fast_without_allocating_them) {
  const auto start = std::chrono::steady_clock::now();
  expect_input_error([] { node("1000000000000000000 2 0 0\n0 0 0\n"); }, 1, "header",
                     "vertex count '1000000000000000000' exceeds the limit 4294967295");
  // Within the 32-bit limit the count is honoured until the text runs out: no 4e9-element vectors.
  expect_input_error([] { node("4000000000 2 1000000 1\n0 0 0"); }, 2, "vertex 0", "missing attribute 1");
  expect_input_error([] { node("4000000000 2 0 0\n0 0 0\n"); }, 3, "vertex 1", "file ends after 1 of 4000000000 vertices");
  expect_input_error([] { poly("1 2 0 0\n0 0 0\n9223372036854775807 0\n0 0 0\n"); }, 5, "segment 1",
                     "file ends after 1 of 9223372036854775807 segments");
  expect_input_error([] { poly("0 2 0 0\n0 0\n9223372036854775807\n"); }, 4, "hole 0", "file ends after 0 of");
  expect_input_error([] { poly("0 2 0 0\n0 0\n0\n9223372036854775807\n"); }, 5, "region 0", "file ends after 0 of");
  expect_input_error([] { parse_ele("9223372036854775807 3 9223372036854775807\n", "e.ele", 3, 0); }, 2, "triangle 0",
                     "file ends after 0 of");
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  BOOST_TEST(seconds < 1.0);
}

BOOST_AUTO_TEST_CASE(index_out_of_range) {
  const std::string verts = "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n";
  expect_input_error([&] { poly(verts + "1 0\n1 4 5\n0\n"); }, 7, "segment 1",
                     "second endpoint 5 is not a vertex number (numbered 1 to 4)");
  expect_input_error([&] { poly(verts + "1 0\n1 0 1\n0\n"); }, 7, "segment 1",
                     "first endpoint 0 is not a vertex number (numbered 1 to 4)");
  expect_input_error([&] { poly(verts + "2 0\n1 1 2\n2 -1 2\n0\n"); }, 8, "segment 2",
                     "first endpoint -1 is not a vertex number");
  expect_input_error([] { poly("0 2 0 0\n1 0\n0 0 1\n0\n"); }, 3, "segment 0",
                     "first endpoint 0 is not a vertex number (there are none)");
  expect_input_error([] { parse_ele("1 3 0\n0 0 1 3\n", "e.ele", 3, 0); }, 2, "triangle 0",
                     "third corner 3 is not a vertex number (numbered 0 to 2)");
  expect_input_error([] { parse_edge("1 0\n1 1 -1\n", "v.edge", 3, 1); }, 2, "edge 1",
                     "second endpoint -1 is not a vertex number (numbered 1 to 3)");
  expect_input_error([] { parse_neigh("1 3\n1 -1 0 2\n", "n.neigh", 2, 1); }, 2, "triangle 1",
                     "second neighbor 0 is neither -1 nor a triangle number (numbered 1 to 2)");
  expect_input_error([] { parse_neigh("1 3\n0 -2 0 0\n", "n.neigh", 1, 0); }, 2, "triangle 0",
                     "first neighbor -2 is neither -1 nor a triangle number");
}

BOOST_AUTO_TEST_CASE(wrong_dimension) {
  expect_input_error([] { node("3 3 0 0\n"); }, 1, "header", "dimension must be 2, not 3");
  expect_input_error([] { poly("# c\n0 1 0 0\n0 0\n0\n"); }, 2, "header", "dimension must be 2, not 1");
}

BOOST_AUTO_TEST_CASE(wrong_marker_and_node_counts_in_headers) {
  expect_input_error([] { node("1 2 0 2\n"); }, 1, "header", "boundary marker count must be 0 or 1, not 2");
  expect_input_error([] { poly("0 2 0 0\n0 5\n"); }, 2, "segment header", "boundary marker count must be 0 or 1, not 5");
  expect_input_error([] { parse_ele("1 4 0\n", "e.ele", 3, 0); }, 1, "header", "nodes per triangle must be 3 or 6, not 4");
  expect_input_error([] { parse_neigh("1 4\n", "n.neigh", 1, 0); }, 1, "header",
                     "neighbors per triangle must be 3, not 4");
}

BOOST_AUTO_TEST_CASE(empty_file) {
  expect_input_error([] { node(""); }, 1, "header", "empty file: no header line");
  expect_input_error([] { poly(""); }, 1, "header", "empty file: no header line");
  expect_input_error([] { node("# only\n\n  # comments\n"); }, 4, "header",
                     "no header line: the file holds only comments and blank lines");
  expect_input_error([] { parse_ele("", "e.ele", 3, 0); }, 1, "header", "no header line");
}

BOOST_AUTO_TEST_CASE(missing_file_names_the_path_at_line_0) {
  const std::string path = "/nonexistent-gq-dir/none.node";
  expect_input_error([&] { read_node(path); }, 0, "", "cannot open: No such file or directory");
  try {
    read_node(path);
  } catch (const InputError& e) {
    BOOST_TEST(e.source() == path);
    BOOST_TEST(std::string(e.what()).find(path) == 0u);
  }
  const ScratchDir dir;
  expect_input_error([&] { read_node(dir.path().string()); }, 0, "", "it is a directory");
  expect_input_error([&] { read_poly(dir.file("none.poly")); }, 0, "", "cannot open");
}

BOOST_AUTO_TEST_CASE(vertex_numbering_must_start_at_0_or_1_and_be_consecutive) {
  expect_input_error([] { node("2 2 0 0\n2 0 0\n3 1 1\n"); }, 2, "vertex 2",
                     "the first vertex must be numbered 0 or 1, not '2'");
  expect_input_error([] { node("1 2 0 0\n-1 0 0\n"); }, 2, "vertex -1", "must be numbered 0 or 1");
  expect_input_error([] { node("3 2 0 0\n1 0 0\n2 1 1\n4 2 2\n"); }, 4, "vertex 3",
                     "numbered 4, expected 3 (vertices are numbered consecutively from 1)");
  expect_input_error([] { node("2 2 0 0\n0 0 0\n0 1 1\n"); }, 3, "vertex 1", "numbered 0, expected 1");
  expect_input_error([] { node("1 2 0 0\nv1 0 0\n"); }, 2, "vertex", "the first vertex must be numbered 0 or 1, not 'v1'");
}

BOOST_AUTO_TEST_CASE(binary_garbage_is_an_input_error) {
  const std::string nul("1 2 0 0\n0 1\0 2\n", 15);
  expect_input_error([&] { node(nul); }, 2, "vertex 0", "x coordinate is not a number: '1\\x00'");
  expect_input_error([] { node("\xff\xfe\x01 2 0 0\n"); }, 1, "header", "vertex count is not an integer: '\\xff\\xfe\\x01'");
  // Long fields are cut in the message.
  const std::string long_field(500, '7');
  expect_input_error([&] { node("1 2 0 0\n0 1 " + long_field + "x\n"); }, 2, "vertex 0",
                     "'" + std::string(40, '7') + "'...");
}

BOOST_AUTO_TEST_CASE(what_names_source_line_and_item) {
  try {
    parse_node("1 2 0 0\n0 nan 0\n", "where.node");
    BOOST_ERROR("no error");
  } catch (const InputError& e) {
    BOOST_TEST(std::string(e.what()) == "where.node:2: vertex 0: x coordinate is not finite (NaN or infinity): 'nan'");
    BOOST_TEST(e.source() == "where.node");
  }
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::io::test
