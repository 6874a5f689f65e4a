// The writers of triangle meshes in space (<gq/io/surface_writers.hpp>): the exact text of each format,
// exact round trips through strict parsers written here (one per format), the choice of format by
// extension, checked preconditions, determinism, and a mesh large enough for the two-thread sections.
#include <gq/io/surface_writers.hpp>

#include <test_rng.hpp>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "io_test_support.hpp"

namespace gq::io::test {
namespace {

using gq::test::Rng;
using Tri = std::array<std::uint32_t, 3>;

const double denorm_min = std::numeric_limits<double>::denorm_min();

// A tetrahedron with coordinates that are hard to print: decimals that are not binary fractions, a
// tiny normal, a subnormal, a signed zero, large magnitudes.
SurfaceMesh tetrahedron() {
  SurfaceMesh m;
  m.vertices = {{0.1, 1e-300, -2.5e17}, {1.0 / 3.0, -0.0, 1.0}, {-1.5, 2.0 / 3.0, denorm_min}, {1e22, 2.0, -3.0}};
  m.triangles = {Tri{0, 2, 1}, Tri{0, 1, 3}, Tri{1, 2, 3}, Tri{0, 3, 2}};
  return m;
}

// n vertices with awkward coordinates and m triangles of three distinct random vertices (n >= 3).
SurfaceMesh awkward_surface(std::size_t n, std::size_t m, std::uint64_t seed) {
  Rng rng(seed);
  SurfaceMesh s;
  s.vertices.reserve(n);
  const std::vector<double> d = awkward_doubles(3 * n);  // (io_test_support.hpp: the hard cases first)
  for (std::size_t i = 0; i < n; ++i) s.vertices.push_back({d[3 * i], d[3 * i + 1], d[3 * i + 2]});
  const auto pick = [&] { return static_cast<std::uint32_t>(rng.integer(0, static_cast<std::int64_t>(n) - 1)); };
  s.triangles.reserve(m);
  while (s.triangles.size() < m) {
    const Tri t{pick(), pick(), pick()};
    if (t[0] != t[1] && t[1] != t[2] && t[2] != t[0]) s.triangles.push_back(t);
  }
  return s;
}

// ---- Strict parsers: fields separated by exactly one space, every line ended by '\n'. ----

class Lines {
 public:
  Lines(std::string_view text, std::string format) : text_(text), format_(std::move(format)) {}

  bool done() const { return at_ == text_.size(); }

  std::string_view line() {
    if (done()) fail("unexpected end of text");
    const std::size_t end = text_.find('\n', at_);
    if (end == std::string_view::npos) fail("last line without a line break");
    const std::string_view l = text_.substr(at_, end - at_);
    at_ = end + 1;
    ++number_;
    return l;
  }

  std::vector<std::string_view> words() {
    const std::string_view l = line();
    std::vector<std::string_view> w;
    std::size_t start = 0;
    for (;;) {
      const std::size_t space = l.find(' ', start);
      const std::string_view word = l.substr(start, space == std::string_view::npos ? l.size() - start : space - start);
      if (word.empty()) fail({"empty field in '", l, "'"});
      w.push_back(word);
      if (space == std::string_view::npos) return w;
      start = space + 1;
    }
  }

  std::vector<std::string_view> words(std::size_t count) {
    std::vector<std::string_view> w = words();
    if (w.size() != count) fail({std::to_string(w.size()), " fields, not ", std::to_string(count)});
    return w;
  }

  void expect(std::string_view wanted) {
    const std::string_view l = line();
    if (l != wanted) fail({"'", l, "' where '", wanted, "' belongs"});
  }

  double real(std::string_view w) {
    double v = 0.0;
    const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
    if (r.ec != std::errc() || r.ptr != w.data() + w.size()) fail({"not a number: '", w, "'"});
    return v;
  }

  std::uint64_t integer(std::string_view w) {
    std::uint64_t v = 0;
    const auto r = std::from_chars(w.data(), w.data() + w.size(), v);
    if (r.ec != std::errc() || r.ptr != w.data() + w.size()) fail({"not an integer: '", w, "'"});
    return v;
  }

  // A vertex number counted from `first`, as an index.
  std::uint32_t index(std::string_view w, std::uint64_t first) {
    const std::uint64_t v = integer(w);
    if (v < first || v - first > std::numeric_limits<std::uint32_t>::max()) fail({"bad index ", w});
    return static_cast<std::uint32_t>(v - first);
  }

  Point3 point(const std::vector<std::string_view>& w, std::size_t from) {
    return {real(w[from]), real(w[from + 1]), real(w[from + 2])};
  }

  // Throws std::runtime_error "<format> line <n>: <the parts>".
  [[noreturn]] void fail(std::initializer_list<std::string_view> why) const {
    std::string message = format_ + " line " + std::to_string(number_) + ": ";
    for (const std::string_view part : why) message += part;
    throw std::runtime_error(message);
  }
  [[noreturn]] void fail(std::string_view why) const { fail({why}); }

 private:
  std::string_view text_;
  std::string format_;
  std::size_t at_ = 0, number_ = 0;
};

// `count` lines of `<x> <y> <z>`.
void read_points(Lines& in, std::size_t count, SurfaceMesh& m) {
  for (std::size_t i = 0; i < count; ++i) m.vertices.push_back(in.point(in.words(3), 0));
}

// `count` lines of `3 <a> <b> <c>`, 0-based.
void read_triangles(Lines& in, std::size_t count, SurfaceMesh& m) {
  for (std::size_t i = 0; i < count; ++i) {
    const auto w = in.words(4);
    if (w[0] != "3") in.fail({"a polygon of ", w[0], " vertices"});
    m.triangles.push_back(Tri{in.index(w[1], 0), in.index(w[2], 0), in.index(w[3], 0)});
  }
}

SurfaceMesh parse_obj(std::string_view text) {
  Lines in(text, "OBJ");
  SurfaceMesh m;
  while (!in.done()) {
    const auto w = in.words();
    if (w[0] == "#") continue;
    if (w[0] == "v" && w.size() == 4) {
      m.vertices.push_back(in.point(w, 1));
    } else if (w[0] == "f" && w.size() == 4) {
      m.triangles.push_back(Tri{in.index(w[1], 1), in.index(w[2], 1), in.index(w[3], 1)});
    } else {
      in.fail({"unexpected line starting with '", w[0], "'"});
    }
  }
  return m;
}

SurfaceMesh parse_off(std::string_view text) {
  Lines in(text, "OFF");
  in.expect("OFF");
  const auto counts = in.words(3);
  if (counts[2] != "0") in.fail({"edge count ", counts[2]});
  SurfaceMesh m;
  read_points(in, in.integer(counts[0]), m);
  read_triangles(in, in.integer(counts[1]), m);
  if (!in.done()) in.fail("text after the faces");
  return m;
}

SurfaceMesh parse_ply(std::string_view text) {
  Lines in(text, "PLY");
  in.expect("ply");
  in.expect("format ascii 1.0");
  auto w = in.words();
  while (w[0] == "comment") w = in.words();
  if (w.size() != 3 || w[0] != "element" || w[1] != "vertex") in.fail("no vertex element");
  const std::uint64_t n = in.integer(w[2]);
  in.expect("property double x");
  in.expect("property double y");
  in.expect("property double z");
  w = in.words(3);
  if (w[0] != "element" || w[1] != "face") in.fail("no face element");
  const std::uint64_t f = in.integer(w[2]);
  in.expect("property list uchar int vertex_indices");
  in.expect("end_header");
  SurfaceMesh m;
  read_points(in, n, m);
  read_triangles(in, f, m);
  if (!in.done()) in.fail("text after the faces");
  return m;
}

SurfaceMesh parse_vtk(std::string_view text) {
  Lines in(text, "VTK");
  in.expect("# vtk DataFile Version 3.0");
  in.line();  // the title
  in.expect("ASCII");
  in.expect("DATASET POLYDATA");
  auto w = in.words(3);
  if (w[0] != "POINTS" || w[2] != "double") in.fail("no POINTS");
  SurfaceMesh m;
  read_points(in, in.integer(w[1]), m);
  w = in.words(3);
  if (w[0] != "POLYGONS") in.fail("no POLYGONS");
  const std::uint64_t f = in.integer(w[1]);
  if (in.integer(w[2]) != 4 * f) in.fail("POLYGONS size is not 4 per triangle");
  read_triangles(in, f, m);
  if (!in.done()) in.fail("text after the polygons");
  return m;
}

// Gmsh 4.1 as the writer lays it out: one surface entity, one node block, one element block.
SurfaceMesh parse_msh(std::string_view text) {
  Lines in(text, "MSH");
  in.expect("$MeshFormat");
  in.expect("4.1 0 8");
  in.expect("$EndMeshFormat");
  in.expect("$Entities");
  in.expect("0 0 1 0");
  const auto e = in.words(9);
  if (e[0] != "1" || e[7] != "0" || e[8] != "0") in.fail("not surface 1 without tags and curves");
  const Point3 lo = in.point(e, 1), hi = in.point(e, 4);
  in.expect("$EndEntities");
  in.expect("$Nodes");
  SurfaceMesh m;
  auto w = in.words(4);
  if (w[0] == "1") {
    const std::uint64_t n = in.integer(w[1]);
    if (w[2] != "1" || in.integer(w[3]) != n) in.fail("node tags are not 1..n");
    in.expect("2 1 0 " + std::to_string(n));
    for (std::uint64_t i = 0; i < n; ++i)
      if (in.integer(in.words(1)[0]) != i + 1) in.fail("node tag out of order");
    read_points(in, n, m);
  } else if (w[0] != "0" || w[1] != "0" || w[2] != "0" || w[3] != "0") {
    in.fail("bad $Nodes header");
  }
  in.expect("$EndNodes");
  in.expect("$Elements");
  w = in.words(4);
  if (w[0] == "1") {
    const std::uint64_t f = in.integer(w[1]);
    if (w[2] != "1" || in.integer(w[3]) != f) in.fail("element tags are not 1..m");
    in.expect("2 1 2 " + std::to_string(f));
    for (std::uint64_t i = 0; i < f; ++i) {
      const auto t = in.words(4);
      if (in.integer(t[0]) != i + 1) in.fail("element tag out of order");
      m.triangles.push_back(Tri{in.index(t[1], 1), in.index(t[2], 1), in.index(t[3], 1)});
    }
  } else if (w[0] != "0" || w[1] != "0" || w[2] != "0" || w[3] != "0") {
    in.fail("bad $Elements header");
  }
  in.expect("$EndElements");
  if (!in.done()) in.fail("text after $EndElements");
  // The entity's box is the bounding box of the nodes (all zero when there are none).
  Point3 box_lo{0, 0, 0}, box_hi{0, 0, 0};
  if (!m.vertices.empty()) {
    box_lo = box_hi = m.vertices[0];
    for (const Point3& q : m.vertices) {
      box_lo = {std::min(box_lo.x, q.x), std::min(box_lo.y, q.y), std::min(box_lo.z, q.z)};
      box_hi = {std::max(box_hi.x, q.x), std::max(box_hi.y, q.y), std::max(box_hi.z, q.z)};
    }
  }
  if (!(lo == box_lo && hi == box_hi)) in.fail("the entity's box is not the nodes' bounding box");
  return m;
}

// The first difference between two meshes ("" when they are the same, coordinates compared bit for bit).
std::string first_difference(const SurfaceMesh& got, const SurfaceMesh& want) {
  if (got.vertices.size() != want.vertices.size())
    return std::to_string(got.vertices.size()) + " vertices, not " + std::to_string(want.vertices.size());
  if (got.triangles.size() != want.triangles.size())
    return std::to_string(got.triangles.size()) + " triangles, not " + std::to_string(want.triangles.size());
  for (std::size_t i = 0; i < got.vertices.size(); ++i) {
    const Point3 &a = got.vertices[i], &b = want.vertices[i];
    if (bits(a.x) != bits(b.x) || bits(a.y) != bits(b.y) || bits(a.z) != bits(b.z))
      return "vertex " + std::to_string(i) + " differs";
  }
  for (std::size_t i = 0; i < got.triangles.size(); ++i)
    if (got.triangles[i] != want.triangles[i]) return "triangle " + std::to_string(i) + " differs";
  return "";
}

// Each format: its name, extension, formatter and parser.
struct Format {
  const char* name;
  const char* extension;
  std::function<std::string(const SurfaceMesh&)> format;
  std::function<void(const std::string&, const SurfaceMesh&)> write;
  SurfaceMesh (*parse)(std::string_view);
  const char* first_line;
};

const std::vector<Format>& formats() {
  static const std::vector<Format> all = {
      {"OBJ", ".obj", [](const SurfaceMesh& m) { return format_surface_obj(m); },
       [](const std::string& p, const SurfaceMesh& m) { write_surface_obj(p, m); }, parse_obj, "# Generated by gqmesh"},
      {"PLY", ".ply", [](const SurfaceMesh& m) { return format_surface_ply(m); },
       [](const std::string& p, const SurfaceMesh& m) { write_surface_ply(p, m); }, parse_ply, "ply"},
      {"VTK", ".vtk", [](const SurfaceMesh& m) { return format_surface_vtk(m); },
       [](const std::string& p, const SurfaceMesh& m) { write_surface_vtk(p, m); }, parse_vtk,
       "# vtk DataFile Version 3.0"},
      {"MSH", ".msh", format_surface_msh, write_surface_msh, parse_msh, "$MeshFormat"},
      {"OFF", ".off", format_surface_off, write_surface_off, parse_off, "OFF"},
  };
  return all;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no gq::Error";
}

}  // namespace

BOOST_AUTO_TEST_SUITE(surface_writers)

BOOST_AUTO_TEST_CASE(obj_text_of_a_tetrahedron) {
  BOOST_TEST(format_surface_obj(tetrahedron(), "gqmesh surface tetra") ==
             "# Generated by gqmesh surface tetra\n"
             "v 0.1 1e-300 -2.5e+17\n"
             "v 0.3333333333333333 -0 1\n"
             "v -1.5 0.6666666666666666 5e-324\n"
             "v 1e+22 2 -3\n"
             "f 1 3 2\n"
             "f 1 2 4\n"
             "f 2 3 4\n"
             "f 1 4 3\n");
  // The default comment, none, and one kept on one line.
  BOOST_TEST(format_surface_obj(tetrahedron()).substr(0, 22) == "# Generated by gqmesh\n");
  BOOST_TEST(format_surface_obj(tetrahedron(), "").substr(0, 6) == "v 0.1 ");
  BOOST_TEST(format_surface_obj(tetrahedron(), "a\nb\r\nc").substr(0, 22) == "# Generated by a b  c\n");
}

BOOST_AUTO_TEST_CASE(ply_text_of_a_tetrahedron) {
  BOOST_TEST(format_surface_ply(tetrahedron()) ==
             "ply\n"
             "format ascii 1.0\n"
             "comment Generated by gqmesh\n"
             "element vertex 4\n"
             "property double x\n"
             "property double y\n"
             "property double z\n"
             "element face 4\n"
             "property list uchar int vertex_indices\n"
             "end_header\n"
             "0.1 1e-300 -2.5e+17\n"
             "0.3333333333333333 -0 1\n"
             "-1.5 0.6666666666666666 5e-324\n"
             "1e+22 2 -3\n"
             "3 0 2 1\n"
             "3 0 1 3\n"
             "3 1 2 3\n"
             "3 0 3 2\n");
  const std::string plain = format_surface_ply(tetrahedron(), "");
  BOOST_TEST(plain.substr(0, 38) == "ply\nformat ascii 1.0\nelement vertex 4\n");
}

BOOST_AUTO_TEST_CASE(vtk_text_of_a_tetrahedron) {
  BOOST_TEST(format_surface_vtk(tetrahedron(), "tetra") ==
             "# vtk DataFile Version 3.0\n"
             "tetra\n"
             "ASCII\n"
             "DATASET POLYDATA\n"
             "POINTS 4 double\n"
             "0.1 1e-300 -2.5e+17\n"
             "0.3333333333333333 -0 1\n"
             "-1.5 0.6666666666666666 5e-324\n"
             "1e+22 2 -3\n"
             "POLYGONS 4 16\n"
             "3 0 2 1\n"
             "3 0 1 3\n"
             "3 1 2 3\n"
             "3 0 3 2\n");
  // The title: "gqmesh" by default, one line, at most 255 characters.
  BOOST_TEST(format_surface_vtk(tetrahedron()).substr(27, 7) == "gqmesh\n");
  std::string title = "x\n", cut = "x ";
  title.append(400, 't');
  cut.append(253, 't');
  BOOST_TEST(format_surface_vtk(tetrahedron(), title).substr(27, 257) == cut + "\nA");
}

BOOST_AUTO_TEST_CASE(msh_text_of_a_tetrahedron) {
  // The entity's box: x from -1.5 to 1e22, y from -0 (below 1e-300) to 2, z from -2.5e17 to 1.
  BOOST_TEST(format_surface_msh(tetrahedron()) ==
             "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n"
             "$Entities\n"
             "0 0 1 0\n"
             "1 -1.5 -0 -2.5e+17 1e+22 2 1 0 0\n"
             "$EndEntities\n"
             "$Nodes\n"
             "1 4 1 4\n"
             "2 1 0 4\n"
             "1\n2\n3\n4\n"
             "0.1 1e-300 -2.5e+17\n"
             "0.3333333333333333 -0 1\n"
             "-1.5 0.6666666666666666 5e-324\n"
             "1e+22 2 -3\n"
             "$EndNodes\n"
             "$Elements\n"
             "1 4 1 4\n"
             "2 1 2 4\n"
             "1 1 3 2\n"
             "2 1 2 4\n"
             "3 2 3 4\n"
             "4 1 4 3\n"
             "$EndElements\n");
}

BOOST_AUTO_TEST_CASE(off_text_of_a_tetrahedron) {
  BOOST_TEST(format_surface_off(tetrahedron()) ==
             "OFF\n"
             "4 4 0\n"
             "0.1 1e-300 -2.5e+17\n"
             "0.3333333333333333 -0 1\n"
             "-1.5 0.6666666666666666 5e-324\n"
             "1e+22 2 -3\n"
             "3 0 2 1\n"
             "3 0 1 3\n"
             "3 1 2 3\n"
             "3 0 3 2\n");
}

BOOST_AUTO_TEST_CASE(empty_mesh_texts) {
  const SurfaceMesh m;
  BOOST_TEST(format_surface_obj(m) == "# Generated by gqmesh\n");
  BOOST_TEST(format_surface_ply(m, "") ==
             "ply\nformat ascii 1.0\nelement vertex 0\nproperty double x\nproperty double y\nproperty double z\n"
             "element face 0\nproperty list uchar int vertex_indices\nend_header\n");
  BOOST_TEST(format_surface_vtk(m) == "# vtk DataFile Version 3.0\ngqmesh\nASCII\nDATASET POLYDATA\nPOINTS 0 double\n"
                                      "POLYGONS 0 0\n");
  BOOST_TEST(format_surface_msh(m) ==
             "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Entities\n0 0 1 0\n1 0 0 0 0 0 0 0 0\n$EndEntities\n"
             "$Nodes\n0 0 0 0\n$EndNodes\n$Elements\n0 0 0 0\n$EndElements\n");
  BOOST_TEST(format_surface_off(m) == "OFF\n0 0 0\n");
  for (const Format& f : formats()) {
    BOOST_TEST_CONTEXT(f.name) { BOOST_TEST(first_difference(f.parse(f.format(m)), m) == ""); }
  }
}

BOOST_AUTO_TEST_CASE(every_format_reads_back_bit_exact) {
  const SurfaceMesh tetra = tetrahedron();
  const SurfaceMesh awkward = awkward_surface(3000, 6000, 20261214);
  for (const Format& f : formats()) {
    BOOST_TEST_CONTEXT(f.name) {
      BOOST_TEST(first_difference(f.parse(f.format(tetra)), tetra) == "");
      BOOST_TEST(first_difference(f.parse(f.format(awkward)), awkward) == "");
    }
  }
  // The signed zero and the subnormal survive (bits compares -0 and 0 as different).
  const SurfaceMesh back = parse_off(format_surface_off(tetra));
  BOOST_TEST(std::signbit(back.vertices[1].y));
  BOOST_TEST(back.vertices[2].z == denorm_min);
}

BOOST_AUTO_TEST_CASE(write_surface_picks_the_format_by_extension) {
  const ScratchDir dir;
  const SurfaceMesh m = tetrahedron();
  const std::vector<std::string> names = {"a.obj", "b.PLY", "c.Vtk", "d.msh", "e.OFF"};
  for (std::size_t i = 0; i < names.size(); ++i) {
    const Format& f = formats()[i];
    BOOST_TEST_CONTEXT(names[i]) {
      write_surface(dir.file(names[i]), m);
      const std::string text = slurp(dir.file(names[i]));
      BOOST_TEST(text.substr(0, text.find('\n')) == f.first_line);
      BOOST_TEST(text == f.format(m));
      BOOST_TEST(first_difference(f.parse(text), m) == "");
    }
  }
  BOOST_TEST(dir.entries() == names, boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(write_surface_rejects_other_extensions) {
  const ScratchDir dir;
  const SurfaceMesh m = tetrahedron();
  for (const std::string name : {"x.stl", "noextension", "x.obj.gz", "x.objx", "x.", "sub.obj/x"}) {
    BOOST_TEST_CONTEXT(name) {
      const std::string path = dir.file(name);
      const std::string what = error_of([&] { write_surface(path, m); });
      BOOST_TEST(what.find("cannot write " + path + ": ") == 0u);
      BOOST_TEST(what.find(".obj, .ply, .vtk, .msh or .off") != std::string::npos);
    }
  }
  BOOST_TEST(error_of([&] { write_surface(dir.file("x.stl"), m); }).find(", not .stl") != std::string::npos);
  BOOST_TEST(dir.entries().empty());
}

BOOST_AUTO_TEST_CASE(broken_preconditions_throw_and_create_no_file) {
  const ScratchDir dir;
  struct Case {
    const char* name;
    std::function<void(SurfaceMesh&)> spoil;
    const char* message;  // after "<writer>: invalid mesh: "
  };
  const std::vector<Case> cases = {
      {"NaN coordinate", [](SurfaceMesh& m) { m.vertices[2].z = std::numeric_limits<double>::quiet_NaN(); },
       "vertex 2 is not finite"},
      {"infinite coordinate", [](SurfaceMesh& m) { m.vertices[3].x = -std::numeric_limits<double>::infinity(); },
       "vertex 3 is not finite"},
      {"index out of range", [](SurfaceMesh& m) { m.triangles[1][2] = 4; }, "triangle 1 refers to vertex 4 of 4"},
      {"huge index", [](SurfaceMesh& m) { m.triangles[0][0] = 0xffffffffu; },
       "triangle 0 refers to vertex 4294967295 of 4"},
      {"repeated index", [](SurfaceMesh& m) { m.triangles[3] = Tri{0, 3, 0}; }, "triangle 3 repeats vertex 0"},
      {"degenerate triangle", [](SurfaceMesh& m) { m.triangles[2] = Tri{2, 2, 2}; }, "triangle 2 repeats vertex 2"},
      {"repeat in the last two", [](SurfaceMesh& m) { m.triangles[2] = Tri{1, 3, 3}; }, "triangle 2 repeats vertex 3"},
  };
  for (const Case& c : cases) {
    SurfaceMesh m = tetrahedron();
    c.spoil(m);
    for (const Format& f : formats()) {
      BOOST_TEST_CONTEXT(c.name << ", " << f.name) {
        const std::string message = std::string("surface ") + f.name + " writer: invalid mesh: " + c.message;
        BOOST_TEST(error_of([&] { f.format(m); }) == message);
        const std::string path = dir.file(std::string("out") + f.extension);
        BOOST_TEST(error_of([&] { f.write(path, m); }) == message);
        BOOST_TEST(error_of([&] { write_surface(path, m); }) == message);
      }
    }
  }
  BOOST_TEST(dir.entries().empty());
  // A failed write leaves an existing file as it was.
  dir.write("keep.off", "old\n");
  SurfaceMesh m = tetrahedron();
  m.triangles[0][1] = 9;
  BOOST_CHECK_THROW(write_surface(dir.file("keep.off"), m), Error);
  BOOST_TEST(slurp(dir.file("keep.off")) == "old\n");
  BOOST_TEST(dir.entries() == std::vector<std::string>{"keep.off"}, boost::test_tools::per_element());
}

BOOST_AUTO_TEST_CASE(output_is_deterministic) {
  const ScratchDir dir;
  const SurfaceMesh a = awkward_surface(2000, 4000, 5);
  const SurfaceMesh b = awkward_surface(2000, 4000, 5);  // built again, not copied
  SurfaceMesh moved = a;
  moved.vertices.back().z = std::nextafter(moved.vertices.back().z, 0.0);
  for (const Format& f : formats()) {
    BOOST_TEST_CONTEXT(f.name) {
      const std::string text = f.format(a);
      // (Double parentheses: the texts are too long to print on failure.)
      BOOST_TEST((f.format(b) == text));
      BOOST_TEST((f.format(a) == text));
      f.write(dir.file(std::string("1") + f.extension), a);
      f.write(dir.file(std::string("2") + f.extension), b);
      BOOST_TEST((slurp(dir.file(std::string("1") + f.extension)) == text));
      BOOST_TEST((slurp(dir.file(std::string("2") + f.extension)) == text));
      // And the text depends on the mesh: one ulp in one coordinate shows.
      BOOST_TEST((f.format(moved) != text));
    }
  }
}

BOOST_AUTO_TEST_CASE(large_mesh_writes_and_reads_back) {
  // Enough vertices and triangles that put_lines formats both sections on two threads and the
  // streamed files span many chunks.
  const std::size_t n = 230000, m = 200000;
  const SurfaceMesh big = awkward_surface(n, m, 99);
  const ScratchDir dir;
  for (const Format& f : formats()) {
    BOOST_TEST_CONTEXT(f.name) {
      const std::string path = dir.file(std::string("big") + f.extension);
      write_surface(path, big);
      const std::string text = slurp(path);
      const SurfaceMesh back = f.parse(text);
      BOOST_TEST(back.vertices.size() == n);
      BOOST_TEST(back.triangles.size() == m);
      BOOST_TEST(first_difference(back, big) == "");
      BOOST_TEST((f.format(big) == text));  // collected and streamed: the same bytes
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()

}  // namespace gq::io::test
