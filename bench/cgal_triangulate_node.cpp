// gq_cgal_triangulate_node: the CGAL peer of `gqmesh FILE.node` for bench/cli_bench.sh. Reads a
// Triangle .node file, computes its Delaunay triangulation with CGAL's
// Delaunay_triangulation_2<Epick> (range insert, which spatially sorts), and writes FILE.1.node and
// FILE.1.ele the way Triangle does.
//
//   gq_cgal_triangulate_node [-Q] FILE[.node]
//
// Input: `<n> <dim = 2> [<attributes> [<markers 0|1>]]`, then n lines `<i> <x> <y> [attributes]
// [marker]`; '#' starts a comment; blank lines are skipped. The first vertex number (0 or 1) is
// the numbering of the output too. Written like a careful user would: the whole file read at once,
// numbers parsed with std::from_chars, the text freed before triangulating, the output formatted
// with std::to_chars into a buffer that is written out in 1 MiB pieces.
// Output (as Triangle without -B, -N, -E): FILE.1.node with every vertex, its attributes and a
// boundary marker (the input's when non-zero, else 1 on the convex hull and 0 inside; header
// `<n> 2 <attributes> 1`), and FILE.1.ele with `<ntri> 3 0` and `<i> <v1> <v2> <v3>`, counterclockwise.
// Coordinates are written as the shortest decimals that read back to the same doubles. A FILE.k.node
// input gives FILE.(k+1).* as Triangle does. Unless -Q, one line of statistics goes to stdout.
// Exit status 0 on success, 1 for unreadable or bad input (the message names file and line), 2 for
// a bad command line.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::uint32_t, K>;
using Tds = CGAL::Triangulation_data_structure_2<Vb>;
using DT = CGAL::Delaunay_triangulation_2<K, Tds>;

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// --- Reading -------------------------------------------------------------------------------------

std::string read_file(const std::string& path) {
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) throw InputError(path + ": cannot open file");
  std::string s;
  if (std::fseek(f, 0, SEEK_END) == 0) {
    const long size = std::ftell(f);
    if (size > 0) s.resize(static_cast<std::size_t>(size));
    std::rewind(f);
  }
  const std::size_t got = s.empty() ? 0 : std::fread(s.data(), 1, s.size(), f);
  std::fclose(f);
  if (got != s.size()) throw InputError(path + ": read error");
  return s;
}

// Line-oriented tokenizer over the file text: '#' comments, blank lines skipped.
class Lines {
 public:
  Lines(std::string_view text, std::string path) : t_(text), path_(std::move(path)) {}

  // Moves to the next line with a token on it; false at the end of the file.
  bool next_line() {
    for (;;) {
      if (p_ >= t_.size()) return false;
      if (started_) {  // skip the rest of the current line
        while (p_ < t_.size() && t_[p_] != '\n') ++p_;
        if (p_ < t_.size()) ++p_;
      }
      started_ = true;
      ++line_;
      skip_blanks();
      if (p_ < t_.size() && t_[p_] != '\n' && t_[p_] != '#') return true;
    }
  }

  // The next token on the current line, empty at its end.
  std::string_view token() {
    skip_blanks();
    const std::size_t b = p_;
    while (p_ < t_.size() && !is_blank(t_[p_]) && t_[p_] != '\n' && t_[p_] != '#') ++p_;
    return t_.substr(b, p_ - b);
  }

  double number(const char* what) {
    std::string_view s = token();
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    double v = 0.0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size())
      fail(std::string("expected a number for ") + what + (s.empty() ? ", found the end of the line" : ", found '" + std::string(s) + "'"));
    return v;
  }

  long long integer(const char* what) {
    std::string_view s = token();
    if (!s.empty() && s.front() == '+') s.remove_prefix(1);
    long long v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size())
      fail(std::string("expected an integer for ") + what + (s.empty() ? ", found the end of the line" : ", found '" + std::string(s) + "'"));
    return v;
  }

  bool at_end_of_line() {
    skip_blanks();
    return p_ >= t_.size() || t_[p_] == '\n' || t_[p_] == '#';
  }

  [[noreturn]] void fail(const std::string& msg) const {
    throw InputError(path_ + ":" + std::to_string(line_) + ": " + msg);
  }

 private:
  static bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }
  void skip_blanks() {
    while (p_ < t_.size() && is_blank(t_[p_])) ++p_;
  }

  std::string_view t_;
  std::string path_;
  std::size_t p_ = 0, line_ = 0;
  bool started_ = false;
};

struct NodeFile {
  std::vector<std::pair<K::Point_2, std::uint32_t>> points;  // with their 0-based index
  std::size_t attributes = 0;
  bool markers = false;
  std::vector<double> attr;       // n * attributes
  std::vector<long long> marker;  // n, when markers
  long long first_number = 0;
};

NodeFile read_node(const std::string& path) {
  std::string text = read_file(path);
  NodeFile nf;
  {
    Lines in(text, path);
    if (!in.next_line()) in.fail("empty file: expected '<vertices> 2 <attributes> <markers>'");
    const long long n = in.integer("the number of vertices");
    const long long dim = in.at_end_of_line() ? 2 : in.integer("the dimension");
    const long long na = in.at_end_of_line() ? 0 : in.integer("the number of attributes");
    const long long nm = in.at_end_of_line() ? 0 : in.integer("the number of boundary markers");
    if (n < 3) in.fail("need at least 3 vertices, the header says " + std::to_string(n));
    if (n > 0xfffffff0ll) in.fail("too many vertices for 32-bit indices");
    if (dim != 2) in.fail("dimension must be 2, the header says " + std::to_string(dim));
    if (na < 0) in.fail("negative number of attributes");
    if (nm != 0 && nm != 1) in.fail("the number of boundary markers must be 0 or 1");
    const auto count = static_cast<std::size_t>(n);
    nf.attributes = static_cast<std::size_t>(na);
    nf.markers = nm == 1;
    nf.points.reserve(count);
    nf.attr.reserve(count * nf.attributes);
    if (nf.markers) nf.marker.reserve(count);
    for (std::size_t i = 0; i < count; ++i) {
      if (!in.next_line())
        in.fail("the header announces " + std::to_string(count) + " vertices, the file ends after " + std::to_string(i));
      const long long number = in.integer("the vertex number");
      if (i == 0) {
        if (number != 0 && number != 1) in.fail("the first vertex must be numbered 0 or 1");
        nf.first_number = number;
      } else if (number != nf.first_number + static_cast<long long>(i)) {
        in.fail("vertices must be numbered consecutively: expected " +
                std::to_string(nf.first_number + static_cast<long long>(i)) + ", found " + std::to_string(number));
      }
      const double x = in.number("x");
      const double y = in.number("y");
      if (!std::isfinite(x) || !std::isfinite(y)) in.fail("non-finite coordinate");
      nf.points.emplace_back(K::Point_2(x, y), static_cast<std::uint32_t>(i));
      for (std::size_t a = 0; a < nf.attributes; ++a) nf.attr.push_back(in.number("an attribute"));
      if (nf.markers) nf.marker.push_back(in.integer("the boundary marker"));
      if (!in.at_end_of_line()) in.fail("unexpected text after the vertex");
    }
  }
  std::string().swap(text);  // the text is not needed any more
  return nf;
}

// --- Writing ------------------------------------------------------------------------------------

class Writer {
 public:
  explicit Writer(const std::string& path) : path_(path), f_(std::fopen(path.c_str(), "wb")) {
    if (f_ == nullptr) throw InputError(path + ": cannot open for writing");
    buf_.resize(1 << 20);
  }
  ~Writer() {
    if (f_ != nullptr) std::fclose(f_);
  }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  template <class T>
  void put(T v) {
    reserve(40);
    used_ = static_cast<std::size_t>(std::to_chars(buf_.data() + used_, buf_.data() + buf_.size(), v).ptr - buf_.data());
  }
  void put(char c) {
    reserve(1);
    buf_[used_++] = c;
  }
  void put(const char* s) {
    const std::size_t n = std::strlen(s);
    reserve(n);
    std::memcpy(buf_.data() + used_, s, n);
    used_ += n;
  }
  void close() {
    flush();
    const bool err = std::ferror(f_) != 0;
    const bool ok = std::fclose(f_) == 0 && !err;
    f_ = nullptr;
    if (!ok) throw InputError(path_ + ": write error");
  }

 private:
  void reserve(std::size_t n) {
    if (buf_.size() - used_ < n) flush();
  }
  void flush() {
    if (used_ > 0) std::fwrite(buf_.data(), 1, used_, f_);
    used_ = 0;
  }

  std::string path_;
  std::FILE* f_;
  std::vector<char> buf_;
  std::size_t used_ = 0;
};

// FILE.node -> FILE.1, FILE.k.node -> FILE.(k+1), as Triangle names its output.
std::string output_base(const std::string& input) {
  std::string base = input;
  if (base.size() > 5 && base.compare(base.size() - 5, 5, ".node") == 0) base.resize(base.size() - 5);
  const std::size_t dot = base.find_last_of("./");
  if (dot != std::string::npos && base[dot] == '.' && dot + 1 < base.size()) {
    bool digits = true;
    for (std::size_t i = dot + 1; i < base.size(); ++i) digits = digits && std::isdigit(static_cast<unsigned char>(base[i]));
    if (digits && base.size() - dot - 1 <= 9)
      return base.substr(0, dot + 1) + std::to_string(std::stol(base.substr(dot + 1)) + 1);
  }
  return base + ".1";
}

double ms_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

int run(const std::string& arg, bool quiet) {
  std::string path = arg;
  if (path.size() < 5 || path.compare(path.size() - 5, 5, ".node") != 0) {
    if (std::FILE* f = std::fopen((path + ".node").c_str(), "rb")) {
      std::fclose(f);
      path += ".node";
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  NodeFile nf = read_node(path);
  const double read_ms = ms_since(t0);
  const std::size_t n = nf.points.size();

  const auto t1 = std::chrono::steady_clock::now();
  DT dt;
  // The range insert with info spatially sorts the points; the vertices of duplicates are dropped
  // (each triangle refers to the copy CGAL kept).
  dt.insert(nf.points.begin(), nf.points.end());
  const double tri_ms = ms_since(t1);

  const auto t2 = std::chrono::steady_clock::now();
  // Markers: the input's when non-zero, else 1 for the vertices on the convex hull (Triangle's rule).
  std::vector<std::uint8_t> on_hull(n, 0);
  if (dt.dimension() == 2) {
    auto c = dt.incident_vertices(dt.infinite_vertex()), done = c;
    do {
      on_hull[c->info()] = 1;
    } while (++c != done);
  }
  const std::string base = output_base(path);
  {
    Writer w(base + ".node");
    w.put(n);
    w.put(" 2 ");
    w.put(nf.attributes);
    w.put(" 1\n");
    for (std::size_t i = 0; i < n; ++i) {
      w.put(static_cast<long long>(i) + nf.first_number);
      w.put(' ');
      w.put(nf.points[i].first.x());
      w.put(' ');
      w.put(nf.points[i].first.y());
      for (std::size_t a = 0; a < nf.attributes; ++a) {
        w.put(' ');
        w.put(nf.attr[i * nf.attributes + a]);
      }
      w.put(' ');
      const long long m = nf.markers ? nf.marker[i] : 0;
      w.put(m != 0 ? m : static_cast<long long>(on_hull[i]));
      w.put('\n');
    }
    w.close();
  }
  const std::size_t ntri = dt.dimension() == 2 ? dt.number_of_faces() : 0;
  {
    Writer w(base + ".ele");
    w.put(ntri);
    w.put(" 3 0\n");
    long long k = nf.first_number;
    if (ntri > 0)
      for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
        w.put(k++);
        for (int i = 0; i < 3; ++i) {
          w.put(' ');
          w.put(static_cast<long long>(f->vertex(i)->info()) + nf.first_number);
        }
        w.put('\n');
      }
    w.close();
  }
  const double write_ms = ms_since(t2);
  if (!quiet)
    std::printf("gq_cgal_triangulate_node: %zu vertices (%zu distinct), %zu triangles; read %.0f ms, triangulate %.0f "
                "ms, write %.0f ms; wrote %s.node, %s.ele\n",
                n, dt.number_of_vertices(), ntri, read_ms, tri_ms, write_ms, base.c_str(), base.c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  bool quiet = false;
  std::string file;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-Q") {
      quiet = true;
    } else if (!a.empty() && a[0] == '-') {
      std::fprintf(stderr, "usage: %s [-Q] FILE[.node]\n", argv[0]);
      return 2;
    } else if (file.empty()) {
      file = a;
    } else {
      std::fprintf(stderr, "usage: %s [-Q] FILE[.node]\n", argv[0]);
      return 2;
    }
  }
  if (file.empty()) {
    std::fprintf(stderr, "usage: %s [-Q] FILE[.node]\n", argv[0]);
    return 2;
  }
  try {
    return run(file, quiet);
  } catch (const InputError& e) {
    std::fprintf(stderr, "gq_cgal_triangulate_node: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gq_cgal_triangulate_node: %s\n", e.what());
    return 1;
  }
}
