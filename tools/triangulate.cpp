// `gqmesh [-switches] FILE`: Triangle's command line over gq::Triangulation.
//
// Reads FILE.node (points) or, with -p or a .poly name, FILE.poly (a planar straight-line graph),
// builds the constrained Delaunay triangulation, removes holes and the outside (Triangle's rules,
// mesher/domain.hpp) and writes Triangle's output files FILE.1.node, FILE.1.ele (and .poly, .edge,
// .neigh where Triangle would), plus SVG, VTK, Gmsh and OBJ on request. Every output file is written
// atomically; on an error the files of this run are removed again.
#include "triangulate.hpp"

#include "size_function.hpp"

#include <gq/io/files.hpp>
#include <gq/io/mesh_data.hpp>
#include <gq/io/triangle_format.hpp>
#include <gq/io/writers.hpp>
#include <gq/kernel/error.hpp>
#include <gq/mesher/domain.hpp>
#include <gq/mesher/refine.hpp>
#include <gq/mesher/triangulation.hpp>
#include <gq/mesher/validate.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <thread>
#include <unordered_map>

#include <unistd.h>
#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace gq::tools {

namespace {

struct Switches {
  bool poly = false;         // -p
  bool convex_hull = false;  // -c
  bool zero_based = false;   // -z
  bool quiet = false;        // -Q
  bool verbose = false;      // -V
  bool no_iteration = false; // -I
  bool edges = false;        // -e
  bool neighbors = false;    // -n
  bool regional = false;     // -A
  bool no_markers = false;   // -B
  bool no_poly = false;      // -P
  bool no_node = false;      // -N
  bool no_ele = false;       // -E
  bool check = false;        // --check
  bool stats = false;        // --stats
  bool quality = false;      // -q[angle]: refine (Chew's Algorithm A)
  double min_angle = 30.0;   // -q alone: 30 degrees
  bool area = false;         // -a[area]
  double max_area = 0.0;     // -a with a number
  bool regional_areas = false;  // -a without a number: the .poly's regional limits
  bool steiner_limit = false;   // -S<n>
  std::size_t max_steiner = 0;
  bool no_boundary_steiner = false;  // -Y
  bool off_centers = false;  // --offcenters
  bool coarsen = false;      // --coarsen
  double min_edge = 0.0;     // --min-edge X
  std::string size_spec;     // -u SPEC / --size SPEC: a size function (expression or background .node)
  std::string svg, vtk, msh, obj;
  std::string input;
  std::string command_line;
};

constexpr const char* supported_letters = "pczQVIenABPNEqaSYu";

bool usage_error(const std::string& message) {
  std::cerr << "gqmesh: " << message << " (see gqmesh --help)\n";
  return false;
}

bool parse(const std::vector<std::string_view>& args, Switches& sw) {
  sw.command_line = "gqmesh";
  for (const auto a : args) {
    sw.command_line += ' ';
    sw.command_line += a;
  }
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string_view a = args[i];
    if (a.size() > 2 && a.substr(0, 2) == "--") {
      const std::string_view name = a.substr(2);
      auto value = [&](std::string& out) {
        if (i + 1 >= args.size()) return usage_error("--" + std::string(name) + " needs a FILE");
        out = std::string(args[++i]);
        return true;
      };
      if (name == "svg") {
        if (!value(sw.svg)) return false;
      } else if (name == "vtk") {
        if (!value(sw.vtk)) return false;
      } else if (name == "msh") {
        if (!value(sw.msh)) return false;
      } else if (name == "obj") {
        if (!value(sw.obj)) return false;
      } else if (name == "check") {
        sw.check = true;
      } else if (name == "size") {
        if (!value(sw.size_spec)) return false;
      } else if (name == "offcenters") {
        sw.off_centers = true;
      } else if (name == "coarsen") {
        sw.coarsen = true;
      } else if (name == "min-edge") {
        std::string v;
        if (!value(v)) return false;
        char* end = nullptr;
        sw.min_edge = std::strtod(v.c_str(), &end);
        if (end == v.c_str() || *end != '\0' || !(sw.min_edge > 0) || !std::isfinite(sw.min_edge))
          return usage_error("--min-edge needs a positive length, not '" + v + "'");
      } else if (name == "stats") {
        sw.stats = true;
      } else {
        return usage_error("unknown option '" + std::string(a) + "'");
      }
      continue;
    }
    if (a.size() > 1 && a[0] == '-') {
      const std::string_view letters = a.substr(1);
      // The number that follows a switch letter (-q30, -a0.01, -S100), as Triangle reads it:
      // digits, '.', and an exponent; empty when none follows.
      std::size_t at = 0;
      auto number = [&]() {
        const std::size_t begin = at + 1;
        std::size_t end = begin;
        while (end < letters.size() &&
               ((letters[end] >= '0' && letters[end] <= '9') || letters[end] == '.' ||
                ((letters[end] == 'e' || letters[end] == 'E') && end > begin && end + 1 < letters.size() &&
                 ((letters[end + 1] >= '0' && letters[end + 1] <= '9') || letters[end + 1] == '-' || letters[end + 1] == '+')) ||
                ((letters[end] == '-' || letters[end] == '+') && end > begin && (letters[end - 1] == 'e' || letters[end - 1] == 'E'))))
          ++end;
        at = end - 1;
        return std::string(letters.substr(begin, end - begin));
      };
      for (; at < letters.size(); ++at) {
        const char ch = letters[at];
        switch (ch) {
          case 'q': {
            sw.quality = true;
            const std::string v = number();
            if (!v.empty()) {
              char* end = nullptr;
              sw.min_angle = std::strtod(v.c_str(), &end);
              if (*end != '\0' || !(sw.min_angle >= 1 && sw.min_angle <= 34))
                return usage_error("-q takes an angle from 1 to 34 degrees, not '" + v + "'");
            }
            break;
          }
          case 'a': {
            sw.area = true;
            const std::string v = number();
            if (v.empty()) {
              sw.regional_areas = true;
            } else {
              char* end = nullptr;
              sw.max_area = std::strtod(v.c_str(), &end);
              if (*end != '\0' || !(sw.max_area > 0) || !std::isfinite(sw.max_area))
                return usage_error("-a takes a positive area, not '" + v + "'");
            }
            break;
          }
          case 'S': {
            const std::string v = number();
            char* end = nullptr;
            const double n = std::strtod(v.c_str(), &end);
            if (v.empty() || *end != '\0' || !(n >= 0) || n != std::floor(n) || n > 4e9)
              return usage_error("-S takes a number of Steiner points, not '" + v + "'");
            sw.steiner_limit = true;
            sw.max_steiner = static_cast<std::size_t>(n);
            break;
          }
          case 'Y': sw.no_boundary_steiner = true; break;
          case 'u':
            // Triangle's -u calls a compiled-in test; here it takes the size function as the next
            // argument (an expression in x and y, or a background .node with sizes).
            if (i + 1 >= args.size()) return usage_error("-u needs a size function (an expression in x and y, or FILE.node)");
            sw.size_spec = std::string(args[++i]);
            break;
          case 'p': sw.poly = true; break;
          case 'c': sw.convex_hull = true; break;
          case 'z': sw.zero_based = true; break;
          case 'Q': sw.quiet = true; break;
          case 'V': sw.verbose = true; break;
          case 'I': sw.no_iteration = true; break;
          case 'e': sw.edges = true; break;
          case 'n': sw.neighbors = true; break;
          case 'A': sw.regional = true; break;
          case 'B': sw.no_markers = true; break;
          case 'P': sw.no_poly = true; break;
          case 'N': sw.no_node = true; break;
          case 'E': sw.no_ele = true; break;
          case 'r': case 'D': case 'o': case 'v':
          case 'g': case 'i': case 'F': case 'l': case 's': case 'C': case 'j': case 'X': case 'O': case 'L':
          case 'w': case 'W': case 'T':
            return usage_error(std::string("switch -") + ch + " is Triangle's but not supported yet; supported: -" +
                               supported_letters);
          default:
            if ((ch >= '0' && ch <= '9') || ch == '.')
              return usage_error(std::string("a number in '") + std::string(a) + "' follows no switch that takes one (-q, -a, -S)");
            return usage_error(std::string("unknown switch -") + ch);
        }
      }
      continue;
    }
    if (!sw.input.empty()) return usage_error("more than one input file ('" + sw.input + "', '" + std::string(a) + "')");
    sw.input = std::string(a);
  }
  if (sw.input.empty()) return usage_error("no input file");
  return true;
}

bool ends_with(const std::string& s, std::string_view suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// FILE.1 from FILE, FILE.N+1 from FILE.N (Triangle's iteration numbers), or FILE itself with -I.
std::string output_base(const std::string& base, bool no_iteration) {
  if (no_iteration) return base;
  const std::size_t dot = base.rfind('.');
  const std::size_t slash = base.find_last_of('/');
  if (dot != std::string::npos && (slash == std::string::npos || dot > slash) && dot + 1 < base.size() &&
      std::all_of(base.begin() + static_cast<std::ptrdiff_t>(dot) + 1, base.end(), [](char c) { return c >= '0' && c <= '9'; })) {
    const std::string digits = base.substr(dot + 1);
    if (digits.size() < 9) return base.substr(0, dot + 1) + std::to_string(std::stoi(digits) + 1);
  }
  return base + ".1";
}

// The files this run wrote so far, removed again if a later step fails.
class OutputFiles {
 public:
  ~OutputFiles() {
    if (committed_) return;
    for (const auto& p : written_) std::remove(p.c_str());
  }
  void add(const std::string& path) { written_.push_back(path); }
  void commit() { committed_ = true; }
  const std::vector<std::string>& paths() const { return written_; }

 private:
  std::vector<std::string> written_;
  bool committed_ = false;
};

std::string format_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", x);
  return buf;
}

std::string unrefined_summary(const RefineReport& r) {
  constexpr int reasons = 6;  // the UnrefinedTriangle::Reason enumerators, in order
  std::size_t n[reasons] = {};
  for (const auto& u : r.unrefined) ++n[static_cast<int>(u.reason)];
  static const char* names[reasons] = {"Steiner point budget", "edge length floor", "no Steiner points on segments",
                                       "point not representable", "angle bound (refinement would run away)",
                                       "rounding of segment crossings"};
  std::string out;
  for (int i = 0; i < reasons; ++i) {
    if (n[i] == 0) continue;
    if (!out.empty()) out += ", ";
    out += std::to_string(n[i]) + " by the " + names[i];
  }
  return out;
}

// Triangle's quality statistics (-V) over the written mesh, with the refinement's counts.
void print_refinement(std::ostream& os, const RefineReport& r, const io::MeshData& mesh) {
  os << "\n  Refinement (Chew's Algorithm A):\n"
     << "    Circumcenters inserted: " << r.inserted << "\n"
     << "    Vertices added on segments: " << r.split_vertices;
  if (r.reroute_crossings > 0)
    os << " (" << r.reroute_crossings << " of them crossings of rerouted segments, rounded to doubles in " << r.roundings
       << (r.roundings == 1 ? " round)" : " rounds)");
  os << "\n"
     << "    Circumcenters deleted near new segment vertices: " << r.deleted << "\n";
  if (r.coarsened > 0) os << "    Free vertices removed by coarsening: " << r.coarsened << "\n";
  if (r.hull_segments > 0) os << "    Convex hull edges made segments: " << r.hull_segments << "\n";
  os << "    h (the paper's bound from the input): " << r.h << ", edge length floor: " << r.min_edge << "\n"
     << "    Input corners under 60 degrees (protected): " << r.corners.size() << "\n"
     << "    Exempt triangles (below the bound inside such corners): " << r.exempt.size() << "\n"
     << "    Unrefined triangles: " << r.unrefined.size();
  if (!r.unrefined.empty()) os << " (" << unrefined_summary(r) << ")";
  os << "\n    Smallest angle outside protected corners: " << r.smallest_angle << " degrees\n";
  // Triangle's table: areas, edges, aspect ratios (longest edge / shortest altitude) and angles.
  double min_area = INFINITY, max_area = 0, min_edge = INFINITY, max_edge = 0, worst_aspect = 0;
  double min_angle = 180, max_angle = 0;
  static const double aspect_bins[] = {1.5, 2, 2.5, 3, 4, 6, 10, 15, 25, 50, 100, 300, 1000, 10000, 100000};
  std::size_t aspect[16] = {}, angles[18] = {};
  for (const auto& t : mesh.triangles) {
    const Point2 &a = mesh.points[t[0]], &b = mesh.points[t[1]], &c = mesh.points[t[2]];
    const double area = 0.5 * std::fabs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
    const double l[3] = {std::hypot(b.x - c.x, b.y - c.y), std::hypot(c.x - a.x, c.y - a.y), std::hypot(a.x - b.x, a.y - b.y)};
    const double lmax = std::max({l[0], l[1], l[2]});
    min_area = std::min(min_area, area);
    max_area = std::max(max_area, area);
    min_edge = std::min({min_edge, l[0], l[1], l[2]});
    max_edge = std::max(max_edge, lmax);
    const double ratio = area > 0 ? lmax * lmax / (2 * area) : INFINITY;
    worst_aspect = std::max(worst_aspect, ratio);
    std::size_t bin = 0;
    while (bin < 15 && ratio >= aspect_bins[bin]) ++bin;
    ++aspect[bin];
    for (int i = 0; i < 3; ++i) {
      const double opp = l[i], s1 = l[(i + 1) % 3], s2 = l[(i + 2) % 3];
      double cosv = (s1 * s1 + s2 * s2 - opp * opp) / (2 * s1 * s2);
      cosv = std::clamp(cosv, -1.0, 1.0);
      const double deg = std::acos(cosv) * 180.0 / 3.14159265358979323846;
      min_angle = std::min(min_angle, deg);
      max_angle = std::max(max_angle, deg);
      ++angles[std::min<std::size_t>(17, static_cast<std::size_t>(deg / 10))];
    }
  }
  if (mesh.triangles.empty()) return;
  char line[160];
  os << "\n  Mesh quality statistics:\n\n";
  std::snprintf(line, sizeof line, "  Smallest area: %16.5g   |  Largest area: %16.5g\n", min_area, max_area);
  os << line;
  std::snprintf(line, sizeof line, "  Shortest edge: %16.5g   |  Longest edge: %16.5g\n", min_edge, max_edge);
  os << line;
  std::snprintf(line, sizeof line, "  Largest aspect ratio: %9.5g   |  Smallest angle: %12.5g\n", worst_aspect, min_angle);
  os << line;
  std::snprintf(line, sizeof line, "                                   |  Largest angle: %13.5g\n\n", max_angle);
  os << line << "  Aspect ratio histogram:\n";
  for (int i = 0; i < 8; ++i) {
    const double lo1 = i == 0 ? 1 : aspect_bins[i - 1], hi1 = aspect_bins[i];
    const double lo2 = aspect_bins[i + 7];
    if (i < 7) {
      std::snprintf(line, sizeof line, "  %6g - %-6g: %10zu    |  %6g - %-6g: %10zu\n", lo1, hi1, aspect[i], lo2,
                    aspect_bins[i + 8], aspect[i + 8]);
    } else {
      std::snprintf(line, sizeof line, "  %6g - %-6g: %10zu    |  %6g -       : %10zu\n", lo1, hi1, aspect[i], lo2, aspect[15]);
    }
    os << line;
  }
  os << "  (Aspect ratio is longest edge divided by shortest altitude)\n\n  Angle histogram:\n";
  for (int i = 0; i < 9; ++i) {
    std::snprintf(line, sizeof line, "  %3d - %3d degrees: %10zu    |  %3d - %3d degrees: %10zu\n", 10 * i, 10 * i + 10,
                  angles[i], 10 * i + 90, 10 * i + 100, angles[i + 9]);
    os << line;
  }
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

bool is_triangulate_command(const std::vector<std::string_view>& args) {
  for (const auto a : args) {
    if (a.size() > 1 && a[0] == '-' && a[1] != '-') return true;
    const std::string s(a);
    if (ends_with(s, ".node") || ends_with(s, ".poly")) return true;
  }
  return !args.empty() && args[0].size() > 0 && args[0][0] != '-';
}

std::string triangulate_help() {
  return "  gqmesh [-pczQVIenABPNEqaSY] [--svg F] [--vtk F] [--msh F] [--obj F] [--check] [--stats] FILE\n"
         "      triangulate FILE.node (points) or, with -p or a .poly name, FILE.poly (a planar\n"
         "      straight-line graph: the constrained Delaunay triangulation), as Triangle does,\n"
         "      writing FILE.1.node and FILE.1.ele (and FILE.1.poly with -p, .edge with -e, .neigh\n"
         "      with -n). Exact throughout: duplicate vertices are merged, vertices on segments split\n"
         "      them, crossing segments are split at their crossing point.\n"
         "    -p  read a .poly file      -c  keep the convex hull (else remove what no segment encloses)\n"
         "    -q[deg]  quality mesh (Chew's Algorithm A): no angle below deg (default 30; 1 to 34) but where\n"
         "             the input has a corner under 60 degrees    -a[area]  maximum triangle area (without a\n"
         "             number: the .poly's regional limits)    -S<n>  at most n Steiner points\n"
         "    -Y  no Steiner points on segments    --offcenters  Ungor's off-centers (fewer triangles)\n"
         "    --coarsen  remove the free vertices the bounds do not need (fewer triangles)\n"
         "    --min-edge X  create no edge shorter than X\n"
         "    -u SPEC, --size SPEC  a size function: no circumradius above SPEC at the circumcenter, SPEC an\n"
         "             expression in x and y (\"0.01 + 0.1 * hypot(x, y)\") or a background FILE.node whose first\n"
         "             attribute is the size at each vertex (interpolated linearly)\n"
         "    -z  number from zero        -Q  quiet        -V  statistics       -I  no iteration number\n"
         "    -e  write .edge             -n  write .neigh -A  regional attributes per triangle\n"
         "    -B  no boundary markers     -P  no .poly     -N  no .node         -E  no .ele\n"
         "    --svg/--vtk/--msh/--obj F   also write the mesh as SVG, legacy VTK, Gmsh 4.1 or OBJ\n"
         "    --check  validate the triangulation exactly (exit 1 if it is not valid)\n"
         "    --stats  print counts and times\n";
}

int run_triangulate(const std::vector<std::string_view>& args) {
#if defined(__GLIBC__)
  // Big arrays straight from the system and back to it when freed: glibc otherwise raises its
  // mmap threshold after the first big free, and later big arrays stay resident after they are
  // freed (which decides the peak memory of a large run by several MB, depending on the order).
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
#endif
  Switches sw;
  if (!parse(args, sw)) return 2;
  // The size function first: a bad one is reported before any work.
  std::function<double(const Point2&)> size_function;
  if (!sw.size_spec.empty()) size_function = make_size_function(sw.size_spec);
  const auto t_start = std::chrono::steady_clock::now();
  std::string base = sw.input;
  if (ends_with(base, ".poly")) {
    base.resize(base.size() - 5);
    sw.poly = true;
  } else if (ends_with(base, ".node")) {
    base.resize(base.size() - 5);
  }
  const std::string in_path = base + (sw.poly ? ".poly" : ".node");
  auto say = [&](const std::string& line) {
    if (!sw.quiet) std::cout << line << '\n';
  };
  say("Opening " + in_path + ".");
  io::PlanarInput input = sw.poly ? io::read_poly(in_path) : io::read_node(in_path);
  const double t_read = seconds_since(t_start);
#if defined(__GLIBC__)
  // The reader's second thread freed its buffers into its own malloc arena: give them back to the
  // system before the big arrays of the triangulation are allocated (else they stay resident).
  malloc_trim(0);
#endif

  // Build.
  const auto t_build0 = std::chrono::steady_clock::now();
  std::vector<std::array<std::uint32_t, 2>> segments;
  segments.reserve(input.segments.size());
  for (const auto& s : input.segments) segments.push_back({s.a, s.b});
  BuildReport report;
  // The reader has rejected every bad coordinate and index, so nothing below needs the points' line
  // numbers: release them (8 bytes a point) before the triangulation's memory peak.
  std::vector<std::size_t>().swap(input.point_lines);
  const std::size_t n_in = input.points.size();
  io::WriteOptions wopt;
  wopt.first_index = sw.zero_based ? 0 : 1;
  wopt.generated_by = sw.command_line;
  const std::string out = output_base(base, sw.no_iteration);
  const bool markers = !sw.no_markers;

  // A point set's .node output is its input points with their markers, which change only where a
  // vertex without one lies on the hull (0 becomes 1). A big one is written on a second thread
  // while the triangulation is built; afterwards only the blocks of lines whose marker changed are
  // written again. `mesh` then holds the points from the start (the triangulation reads them).
  io::MeshData mesh;
  const bool refining = sw.quality || sw.area || !sw.size_spec.empty();
  const bool node_ahead = !sw.poly && !refining && !sw.no_node && n_in >= (std::size_t{1} << 16);
  std::optional<io::PendingNodeFile> pending_node;
  std::exception_ptr node_error;
  std::thread node_thread;
  struct Joiner {
    std::thread& t;
    ~Joiner() {
      if (t.joinable()) t.join();
    }
  } node_joiner{node_thread};
  if (node_ahead) {
    mesh.points = std::move(input.points);
    mesh.attributes_per_point = input.attributes_per_point;
    mesh.point_attributes = std::move(input.point_attributes);
    mesh.has_point_markers = markers;
    if (markers) {
      if (input.has_point_markers)
        mesh.point_markers = input.point_markers;
      else
        mesh.point_markers.assign(n_in, 0);
    }
    node_thread = std::thread([&] {
      try {
        pending_node.emplace(out + ".node", mesh, wopt);
      } catch (...) {
        node_error = std::current_exception();
      }
    });
  }
  const std::vector<Point2>& points = node_ahead ? mesh.points : input.points;
  say(sw.poly ? "Constructing constrained Delaunay triangulation." : "Constructing Delaunay triangulation.");
  Triangulation tr;
  // A progress bar on stderr for long work, when stderr is a terminal.
  Budget budget;
  budget.threads = 2;  // the spatial sort of a big input on two threads
  const bool bar = !sw.quiet && isatty(2) != 0 && n_in + 8 * input.segments.size() > 200000;
  if (bar) {
    budget.progress = [](double f) {
      const int width = 40, done = static_cast<int>(f * width + 0.5);
      std::fprintf(stderr, "\r  [%.*s%*s] %3d%%", done, "========================================", width - done, "",
                   static_cast<int>(f * 100 + 0.5));
      return true;
    };
  }
  try {
    tr = Triangulation::build(points, segments, &report, budget);
    if (bar) std::fprintf(stderr, "\r%60s\r", "");
  } catch (const InputError& e) {
    // Name the file and line: the library's errors say "<input>" and the item's index.
    const std::string item = e.item();
    std::size_t line = 0;
    std::string source = input.source;
    if (item.rfind("vertex ", 0) == 0) {
      const std::size_t i = std::stoul(item.substr(7));
      if (i < input.point_lines.size()) line = input.point_lines[i];
      source = input.points_source;
    } else if (item.rfind("segment ", 0) == 0) {
      const std::size_t i = std::stoul(item.substr(8));
      if (i < input.segment_lines.size()) line = input.segment_lines[i];
    }
    const std::string what = e.what();
    const std::size_t colon = what.rfind(": ");
    throw InputError(source, line, item, colon == std::string::npos ? what : what.substr(colon + 2));
  }
  const double t_build = seconds_since(t_build0);
  // What is written is doubles: exact crossing vertices go to doubles (repaired where needed).
  const auto t_round0 = std::chrono::steady_clock::now();
  const RoundingReport rounding = tr.round_to_doubles();
  const double t_round = seconds_since(t_round0);
  for (const auto& w : report.warnings) std::cerr << "gqmesh: warning: " << in_path << ": " << w << '\n';
  if (tr.real_triangle_count() == 0)
    std::cerr << "gqmesh: warning: " << in_path << ": all vertices are collinear (or fewer than three): no triangle\n";

  // Domain.
  DomainOptions dopt;
  dopt.convex_hull = sw.convex_hull || !sw.poly;
  if (sw.poly) {
    dopt.holes = input.holes;
    for (const auto& r : input.regions) dopt.regions.push_back({r.point, r.attribute, r.max_area});
  }
  Domain domain = classify_domain(tr, dopt);

  // Quality: Chew's Algorithm A on the kept triangles.
  RefineReport refined;
  double t_refine = 0.0;
  // The CDT before refinement, where the attributes of the vertices refinement puts inside the
  // domain are interpolated (only kept when there are attributes).
  std::optional<Triangulation> unrefined;
  if (refining) {
    if (input.attributes_per_point > 0) unrefined.emplace(tr);
    const auto t_refine0 = std::chrono::steady_clock::now();
    say("Refining the mesh (Chew's Algorithm A" +
        (sw.quality ? ", smallest angle " + format_number(sw.min_angle) + " degrees" : std::string()) + ").");
    QualityOptions q;
    q.min_angle = sw.quality ? sw.min_angle : 0.0;
    q.max_area = sw.max_area;
    q.region_areas = sw.regional_areas;
    if (sw.steiner_limit) q.max_steiner = sw.max_steiner;
    q.split_segments = !sw.no_boundary_steiner;
    q.off_centers = sw.off_centers;
    q.coarsen = sw.coarsen;
    q.min_edge = sw.min_edge;
    q.size = size_function;
    const bool refine_bar = !sw.quiet && isatty(2) != 0;
    if (refine_bar)
      q.progress = [](double f) {
        const int width = 40, done = static_cast<int>(f * width + 0.5);
        std::fprintf(stderr, "\r  [%.*s%*s] refining", done, "========================================", width - done, "");
        return true;
      };
    refined = refine(tr, domain, q);
    if (refine_bar) std::fprintf(stderr, "\r%60s\r", "");
    domain = std::move(refined.domain);
    t_refine = seconds_since(t_refine0);
    if (!refined.unrefined.empty())
      std::cerr << "gqmesh: warning: " << in_path << ": " << refined.unrefined.size()
                << " triangles left below the bounds (" << unrefined_summary(refined) << ")\n";
  }

  // Output numbering: input vertices keep their numbers (a merged duplicate keeps its line, with the
  // coordinates of the vertex it was merged into); constructed vertices follow in creation order.
  std::vector<std::uint32_t> out_index(tr.vertex_count(), no_index);
  for (std::size_t i = n_in; i-- > 0;) out_index[tr.input_vertex(i)] = static_cast<std::uint32_t>(i);
  std::vector<VertexId> constructed;
  for (VertexId v = 0; v < tr.vertex_count(); ++v)
    if (out_index[v] == no_index && tr.is_live(v)) {
      out_index[v] = static_cast<std::uint32_t>(n_in + constructed.size());
      constructed.push_back(v);
    }
  // The input points again, from the triangulation (the same doubles; a merged duplicate gets the
  // coordinates of the vertex it was merged into, which are equal): the input's copy is released
  // first, so that the two never coexist with the mesh data. (With the .node written ahead, a
  // point set: the mesh has them already, and there is no constructed vertex.)
  if (!node_ahead) {
    std::vector<Point2>().swap(input.points);
    mesh.points.reserve(n_in + constructed.size());
    for (std::size_t i = 0; i < n_in; ++i) mesh.points.push_back(tr.point(tr.input_vertex(i)));
    for (const VertexId v : constructed) mesh.points.push_back(tr.point(v));
    mesh.attributes_per_point = input.attributes_per_point;
    mesh.point_attributes = std::move(input.point_attributes);
  } else if (!constructed.empty()) {
    throw Error("internal: a point set's triangulation has constructed vertices");
  }
  // Constructed vertices: attributes interpolated linearly, along their first segment for those
  // on segments, else over the triangle of the CDT before refinement that holds them (Triangle
  // interpolates too, from the triangle each one went into).
  if (mesh.attributes_per_point > 0) {
    const std::size_t k = mesh.attributes_per_point;
    mesh.point_attributes.resize(mesh.points.size() * k, 0.0);
    std::vector<SegmentId> on_segment(tr.vertex_count(), no_index);  // a segment through each vertex
    for (const SegmentId s : tr.segment_ids())
      for (const VertexId v : tr.segment_chain(s))
        if (on_segment[v] == no_index) on_segment[v] = s;
    for (const VertexId v : constructed) {
      const SegmentId s = on_segment[v];
      if (s == no_index) continue;
      const auto ends = tr.segment_endpoints(s);
      const Point2 a = tr.point(ends[0]), b = tr.point(ends[1]), p = tr.point(v);
      const Vector2 ab = b - a;
      const double len2 = dot(ab, ab);
      const double f = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
      const std::size_t ia = out_index[ends[0]], ib = out_index[ends[1]], iv = out_index[v];
      for (std::size_t j = 0; j < k; ++j)
        mesh.point_attributes[iv * k + j] =
            (1 - f) * mesh.point_attributes[ia * k + j] + f * mesh.point_attributes[ib * k + j];
    }
    if (unrefined) {
      TriangleId near = no_index;
      for (const VertexId v : constructed) {
        if (on_segment[v] != no_index || tr.kind(v) != VertexKind::free) continue;
        const Point2 p = tr.point(v);
        const TriangleId t = unrefined->locate(p, near);
        if (t == no_index) continue;
        near = t;
        const VertexId c[3] = {unrefined->vertex(3 * t), unrefined->vertex(3 * t + 1), unrefined->vertex(3 * t + 2)};
        const Point2 a = unrefined->point(c[0]), b = unrefined->point(c[1]), d = unrefined->point(c[2]);
        const double whole = cross(b - a, d - a);
        double w[3] = {cross(b - p, d - p), cross(d - p, a - p), cross(a - p, b - p)};  // barycentric x whole
        bool known = whole != 0 && std::isfinite(whole);
        for (int i = 0; i < 3 && known; ++i) {
          w[i] = std::max(0.0, w[i] / whole);  // (p is in the closed triangle: a negative weight is rounding)
          known = c[i] < out_index.size() && out_index[c[i]] != no_index;
        }
        if (!known) continue;
        const double sum = w[0] + w[1] + w[2];
        const std::size_t iv = out_index[v];
        for (std::size_t j = 0; j < k; ++j) {
          double value = 0;
          for (int i = 0; i < 3; ++i) value += w[i] / sum * mesh.point_attributes[out_index[c[i]] * k + j];
          mesh.point_attributes[iv * k + j] = value;
        }
      }
    }
  }

  // Triangles (kept ones, in slot order), on a second thread while this one does the markers,
  // edges and segments below: both only read the triangulation and write their own members.
  std::exception_ptr triangles_error;
  std::thread triangles_thread([&] {
    try {
      std::vector<std::uint32_t> tri_index(sw.neighbors ? tr.triangle_slots() : 0, no_index);
      mesh.triangles.reserve(domain.kept);
      for (TriangleId t = 0; t < tr.triangle_slots(); ++t) {
        if (!domain.is_inside(t)) continue;
        if (sw.neighbors) tri_index[t] = static_cast<std::uint32_t>(mesh.triangles.size());
        mesh.triangles.push_back({out_index[tr.vertex(3 * t)], out_index[tr.vertex(3 * t + 1)], out_index[tr.vertex(3 * t + 2)]});
      }
      if (sw.regional && !dopt.regions.empty()) {
        mesh.attributes_per_triangle = 1;
        mesh.triangle_attributes.reserve(mesh.triangles.size());
        for (TriangleId t = 0; t < tr.triangle_slots(); ++t)
          if (domain.is_inside(t)) mesh.triangle_attributes.push_back(domain.attribute[t]);
      }
      if (sw.neighbors) {
        mesh.neighbors.reserve(mesh.triangles.size());
        for (TriangleId t = 0; t < tr.triangle_slots(); ++t) {
          if (!domain.is_inside(t)) continue;
          std::array<std::int64_t, 3> nb{};
          for (std::uint32_t i = 0; i < 3; ++i) {
            const TriangleId u = tr.opposite(3 * t + i) / 3;
            nb[i] = domain.is_inside(u) ? static_cast<std::int64_t>(tri_index[u]) : -1;
          }
          mesh.neighbors.push_back(nb);
        }
      }
    } catch (...) {
      triangles_error = std::current_exception();
    }
  });
  Joiner joiner{triangles_thread};

  // Markers: an input vertex's own marker; else the marker of a segment through it; else 1 on the
  // boundary of the mesh; else 0. A segment's marker; else 1 on the boundary. (Triangle's rules.)
  std::vector<int> seg_marker;
  for (const auto& s : input.segments) seg_marker.push_back(s.marker);
  auto edge_marker = [&](CornerId c) {
    int m = 0;
    for (const SegmentId s : tr.segments_of(c))
      if (s < seg_marker.size() && seg_marker[s] != 0) {
        m = seg_marker[s];
        break;
      }
    if (m == 0) {
      const bool in0 = domain.is_inside(c / 3), in1 = domain.is_inside(tr.opposite(c) / 3);
      if (in0 != in1) m = 1;
    }
    return m;
  };
  // The .node written ahead reads the markers: it is finished first (it took a fraction of the
  // triangulation's time).
  if (node_thread.joinable()) node_thread.join();
  if (node_error) std::rethrow_exception(node_error);
  std::vector<std::uint32_t> changed_markers;  // with the .node written ahead
  if (markers) {
    if (!node_ahead) {
      mesh.has_point_markers = true;
      mesh.point_markers.assign(mesh.points.size(), 0);
      if (input.has_point_markers)
        std::copy(input.point_markers.begin(), input.point_markers.end(), mesh.point_markers.begin());
    }
    // A vertex's own (nonzero) marker stays; otherwise it takes the markers of the boundary and
    // segment edges at it, a marker other than 1 winning over 1.
    std::vector<bool> own(mesh.points.size(), false);
    for (std::size_t i = 0; i < mesh.points.size(); ++i) own[i] = mesh.point_markers[i] != 0;
    for (TriangleId t = 0; t < tr.triangle_slots(); ++t) {
      if (!domain.is_inside(t)) continue;
      for (CornerId c = 3 * t; c < 3 * t + 3; ++c) {
        if (!tr.is_constrained(c) && domain.is_inside(tr.opposite(c) / 3)) continue;
        const int m = edge_marker(c);
        if (m == 0) continue;
        for (const VertexId v : {tr.vertex(Triangulation::next(c)), tr.vertex(Triangulation::prev(c))}) {
          const std::uint32_t i = out_index[v];
          int& d = mesh.point_markers[i];
          if (!own[i] && (d == 0 || (d == 1 && m != 1))) {
            d = m;
            if (node_ahead) changed_markers.push_back(i);
          }
        }
      }
    }
  }
  if (pending_node) pending_node->update_markers(mesh, changed_markers);
  // Edges and segments.
  if (sw.edges || (sw.poly && !sw.no_poly)) {
    for (TriangleId t = 0; t < tr.triangle_slots(); ++t) {
      if (!domain.is_inside(t)) continue;
      for (CornerId c = 3 * t; c < 3 * t + 3; ++c) {
        const CornerId o = tr.opposite(c);
        const bool other_kept = domain.is_inside(o / 3);
        if (other_kept && o < c) continue;  // once per edge
        const io::IndexedEdge e{out_index[tr.vertex(Triangulation::next(c))], out_index[tr.vertex(Triangulation::prev(c))],
                                markers ? edge_marker(c) : 0};
        if (sw.edges) mesh.edges.push_back(e);
        if (tr.is_constrained(c)) mesh.segments.push_back(e);
      }
    }
    mesh.has_edge_markers = markers;
    mesh.has_segment_markers = markers;
  }
  if (sw.poly) {
    mesh.holes = input.holes;
    mesh.regions = input.regions;
  }

  triangles_thread.join();
  if (triangles_error) std::rethrow_exception(triangles_error);
  if (sw.check) {
    const ValidationReport v = validate(tr);
    if (!v.ok()) throw Error("the triangulation failed validation:\n" + v.summary());
    say("Checked: the triangulation is valid (exact).");
  }
  // Everything to write is in `mesh` now: release the triangulation first (less memory at the peak).
  const std::size_t mesh_vertices = tr.live_vertex_count();
  tr = Triangulation();
  const double t_mesh = seconds_since(t_build0) - t_refine;

  // Write.
  const auto t_write0 = std::chrono::steady_clock::now();
  // One file after the other: each writer formats on two threads already (and two at once would
  // hold twice the buffers). On an error the files this run wrote are removed.
  std::vector<std::pair<std::string, std::function<void(const std::string&)>>> jobs;
  if (pending_node)
    jobs.emplace_back(out + ".node", [&](const std::string&) { pending_node->commit(); });
  else if (!sw.no_node)
    jobs.emplace_back(out + ".node", [&](const std::string& p) { io::write_node(p, mesh, wopt); });
  if (!sw.no_ele) jobs.emplace_back(out + ".ele", [&](const std::string& p) { io::write_ele(p, mesh, wopt); });
  if (sw.poly && !sw.no_poly) jobs.emplace_back(out + ".poly", [&](const std::string& p) { io::write_poly(p, mesh, wopt); });
  if (sw.edges) jobs.emplace_back(out + ".edge", [&](const std::string& p) { io::write_edge(p, mesh, wopt); });
  if (sw.neighbors) jobs.emplace_back(out + ".neigh", [&](const std::string& p) { io::write_neigh(p, mesh, wopt); });
  io::SvgOptions svg_options;
  svg_options.colour_by_angle = true;
  if (!sw.svg.empty()) jobs.emplace_back(sw.svg, [&](const std::string& p) { io::write_svg(p, mesh, svg_options); });
  if (!sw.vtk.empty()) jobs.emplace_back(sw.vtk, [&](const std::string& p) { io::write_vtk(p, mesh); });
  if (!sw.msh.empty()) jobs.emplace_back(sw.msh, [&](const std::string& p) { io::write_msh(p, mesh); });
  if (!sw.obj.empty()) jobs.emplace_back(sw.obj, [&](const std::string& p) { io::write_obj(p, mesh, sw.command_line); });
  OutputFiles files;
  for (const auto& [path, write] : jobs) {
    say("Writing " + path + ".");
    write(path);
    files.add(path);
  }
  files.commit();
  const double t_write = seconds_since(t_write0);

  if (sw.verbose || sw.stats) {
    std::cout << "\nStatistics:\n\n"
              << "  Input vertices: " << n_in << "\n"
              << "  Input segments: " << input.segments.size() << "\n"
              << "  Input holes: " << input.holes.size() << "\n\n"
              << "  Mesh vertices: " << mesh_vertices << "\n"
              << "  Mesh triangles: " << mesh.triangles.size() << "\n"
              << "  Constrained edges: " << mesh.segments.size() << "\n";
    if (report.duplicate_vertices > 0) std::cout << "  Duplicate vertices merged: " << report.duplicate_vertices << "\n";
    if (report.zero_length_segments > 0) std::cout << "  Zero-length segments dropped: " << report.zero_length_segments << "\n";
    if (report.duplicate_segments > 0) std::cout << "  Repeated segments: " << report.duplicate_segments << "\n";
    if (report.vertices_on_segments > 0) std::cout << "  Vertices on segments (segments split): " << report.vertices_on_segments << "\n";
    if (report.overlapping_segments > 0) std::cout << "  Edges shared by overlapping segments: " << report.overlapping_segments << "\n";
    if (report.crossings > 0) {
      std::cout << "  Segment crossings inserted: " << report.crossings << " (exact; " << rounding.rounded
                << " rounded to the nearest double, " << rounding.displaced << " to a double nearby, " << rounding.merged
                << " merged into a neighbour;\n    largest distance of a written crossing vertex from its exact point: "
                << rounding.max_displacement << ")\n";
    }
    if (refining) print_refinement(std::cout, refined, mesh);
    std::cout << "\n  Read: " << t_read << " s, triangulate: " << t_build << " s, round: " << t_round
              << " s, refine: " << t_refine << " s, output data: " << (t_mesh - t_build - t_round)
              << " s, write: " << t_write << " s, total: " << seconds_since(t_start) << " s\n";
  }
  return 0;
}

}  // namespace gq::tools
