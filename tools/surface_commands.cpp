// The curved-surface commands of the CLI (surface_commands.hpp).
#include "surface_commands.hpp"

#include <gq/io/surface_writers.hpp>
#include <gq/kernel/error.hpp>
#include <gq/kernel/expression.hpp>
#include <gq/mesher/surface_initial.hpp>
#include <gq/mesher/surface_refine.hpp>

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <numbers>

namespace gq::tools {

namespace {

// A number of a SPEC or of the command line: decimal or hexadecimal, the whole word, finite.
double parse_number(const std::string& word, const std::string& what) {
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(word.c_str(), &end);
  if (word.empty() || end != word.c_str() + word.size() || !std::isfinite(v))
    throw Error(what + ": '" + word + "' is not a finite number");
  return v;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t");
  return b == std::string::npos ? std::string() : s.substr(b, e - b + 1);
}

const char* status_word(CenterStatus s) {
  switch (s) {
    case CenterStatus::certified: return "certified";
    case CenterStatus::no_root: return "no_root";
    case CenterStatus::several_roots: return "several_roots";
    case CenterStatus::uncertain: return "uncertain";
  }
  return "?";
}

}  // namespace

SurfaceSpec parse_surface_mesh_spec(const std::string& spec) {
  const auto open = spec.find('(');
  if (open == std::string::npos || spec.back() != ')')
    throw Error("surface '" + spec + "': expected NAME(ARGS), e.g. sphere(1), ellipsoid(1,2,3), torus(2,0.5)");
  const std::string name = trim(spec.substr(0, open));
  const std::string inside = spec.substr(open + 1, spec.size() - open - 2);
  std::string rest = inside;
  std::string expression;
  if (name == "implicit") {
    // implicit("EXPR",xmin,ymin,zmin,xmax,ymax,zmax): the quoted expression, then the box.
    const auto q1 = inside.find('"'), q2 = inside.find('"', q1 == std::string::npos ? 0 : q1 + 1);
    if (q1 == std::string::npos || q2 == std::string::npos || trim(inside.substr(0, q1)) != "")
      throw Error("surface '" + spec + "': implicit takes a quoted expression and a box: implicit(\"EXPR\",xmin,ymin,zmin,xmax,ymax,zmax)");
    expression = inside.substr(q1 + 1, q2 - q1 - 1);
    rest = trim(inside.substr(q2 + 1));
    if (rest.empty() || rest[0] != ',')
      throw Error("surface '" + spec + "': implicit needs the box after the expression: implicit(\"EXPR\",xmin,ymin,zmin,xmax,ymax,zmax)");
    rest = rest.substr(1);
  }
  std::vector<double> v;
  std::string item;
  const std::string& inside_numbers = rest;
  for (std::size_t i = 0; i <= inside_numbers.size(); ++i) {
    if (i == inside_numbers.size() || inside_numbers[i] == ',') {
      v.push_back(parse_number(trim(item), "surface '" + spec + "'"));
      item.clear();
    } else {
      item += inside_numbers[i];
    }
  }
  auto want = [&](std::size_t n, const char* form) {
    if (v.size() != n) throw Error("surface '" + spec + "': " + name + " takes " + std::to_string(n) + " numbers: " + form);
  };
  // The box holds the surface with a margin; the cell of the marching-tetrahedra start resolves
  // its thinnest part with three cells or more.
  const auto box = [](double x, double y, double z) { return Box3{{-x, -y, -z}, {x, y, z}}; };
  if (name == "sphere") {
    want(1, "sphere(r)");
    auto s = sphere_surface(v[0]);
    return {s, box(1.25 * v[0], 1.25 * v[0], 1.25 * v[0]), v[0] / 2};
  }
  if (name == "ellipsoid") {
    want(3, "ellipsoid(a,b,c)");
    auto s = ellipsoid_surface(v[0], v[1], v[2]);
    return {s, box(1.25 * v[0], 1.25 * v[1], 1.25 * v[2]), std::min({v[0], v[1], v[2]}) / 3};
  }
  if (name == "torus") {
    want(2, "torus(R,r)");
    auto s = torus_surface(v[0], v[1]);
    const double out = v[0] + 1.25 * v[1];
    return {s, box(out, out, 1.25 * v[1]), v[1] / 3};
  }
  if (name == "implicit") {
    want(6, "implicit(\"EXPR\",xmin,ymin,zmin,xmax,ymax,zmax)");
    if (!(v[0] < v[3] && v[1] < v[4] && v[2] < v[5]))
      throw Error("surface '" + spec + "': the box's minimum must be below its maximum in each coordinate");
    const double thinnest = std::min({v[3] - v[0], v[4] - v[1], v[5] - v[2]});
    return {expression_surface(expression), Box3{{v[0], v[1], v[2]}, {v[3], v[4], v[5]}}, thinnest / 12};
  }
  if (name == "cap" || name == "wing")
    throw Error("surface '" + spec + "': " + name +
                " has a boundary curve, and the surface mesher does not mesh boundaries yet (closed surfaces "
                "only: sphere, ellipsoid, torus, implicit)");
  throw Error("surface '" + spec + "': unknown surface '" + name + "' (sphere, ellipsoid, torus, implicit)");
}

std::shared_ptr<const ImplicitSurface> parse_surface_spec(const std::string& spec) {
  return parse_surface_mesh_spec(spec).surface;
}

int run_surface(const std::vector<std::string_view>& args) {
  if (args.empty()) {
    std::cerr << "gqmesh: 'surface' takes a SPEC: gqmesh surface SPEC [--size H] [--angle DEG] [--distance EPS] "
                 "[--cell C] [--budget N] [-o FILE] [-V] (see gqmesh --help)\n";
    return 2;
  }
  const SurfaceSpec spec = parse_surface_mesh_spec(std::string(args[0]));
  SurfaceQuality q;
  double cell = spec.cell;
  std::string out;
  bool verbose = false;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string a(args[i]);
    const auto value = [&](const char* what) {
      if (i + 1 >= args.size()) throw Error("surface: " + a + " needs " + what);
      return std::string(args[++i]);
    };
    if (a == "--size") {
      q.max_radius = parse_number(value("a number"), "surface: --size");
    } else if (a == "--angle") {
      q.min_angle = parse_number(value("a number of degrees"), "surface: --angle");
    } else if (a == "--distance") {
      q.max_distance = parse_number(value("a number"), "surface: --distance");
    } else if (a == "--cell") {
      cell = parse_number(value("a number"), "surface: --cell");
    } else if (a == "--budget") {
      const double n = parse_number(value("a number of vertices"), "surface: --budget");
      if (!(n >= 0 && n <= 4e9 && n == std::floor(n))) throw Error("surface: --budget must be a whole number of vertices");
      q.max_insertions = static_cast<std::size_t>(n);
    } else if (a == "-o") {
      out = value("a FILE (.obj, .ply, .vtk, .msh or .off)");
    } else if (a == "--largest-first") {
      q.order = SurfaceOrder::largest_first;
    } else if (a == "-V") {
      verbose = true;
    } else {
      std::cerr << "gqmesh: surface: unknown option '" << a << "' (see gqmesh --help)\n";
      return 2;
    }
  }
  if (!(q.min_angle > 0 && q.min_angle <= 34)) throw Error("surface: --angle must lie in (0, 34] degrees");
  if (!(q.max_radius > 0)) throw Error("surface: --size must be positive");
  if (!(q.max_distance > 0)) throw Error("surface: --distance must be positive");
  if (!out.empty()) {
    const auto dot = out.rfind('.');
    const std::string ext = dot == std::string::npos ? "" : out.substr(dot);
    if (ext != ".obj" && ext != ".ply" && ext != ".vtk" && ext != ".msh" && ext != ".off")
      throw Error("surface: -o " + out + ": the file must end in .obj, .ply, .vtk, .msh or .off");
  }

  InitialSurfaceReport start;
  const SurfaceMesh initial = initial_surface_mesh(*spec.surface, spec.box, cell, &start);
  SurfaceRefineReport r;
  const SurfaceMesh mesh = refine_surface(*spec.surface, initial, q, &r);
  if (!out.empty()) io::write_surface(out, mesh);

  const ImplicitSurface& s = *spec.surface;
  const auto distance = [&](const Point3& p) {  // |F| / |grad F|: the distance to first order
    const Vector3 g = s.gradient(p);
    return std::fabs(s.value(p)) / std::sqrt(dot(g, g));
  };
  double far_vertex = 0, far_triangle = 0, smallest = 180, mean_smallest = 0;
  std::array<std::size_t, 18> histogram{};  // 10-degree bins of every angle
  for (const Point3& p : mesh.vertices) far_vertex = std::max(far_vertex, distance(p));
  for (const auto& t : mesh.triangles) {
    const Point3 p[3] = {mesh.vertices[t[0]], mesh.vertices[t[1]], mesh.vertices[t[2]]};
    double least = 180;
    for (int i = 0; i < 3; ++i) {
      const Vector3 u = p[(i + 1) % 3] - p[i], w = p[(i + 2) % 3] - p[i];
      const Vector3 c = cross(u, w);
      const double angle = std::atan2(std::sqrt(dot(c, c)), dot(u, w)) * 180 / std::numbers::pi;
      least = std::min(least, angle);
      ++histogram[std::min<std::size_t>(17, static_cast<std::size_t>(angle / 10))];
      const Point3 mid{(p[i].x + p[(i + 1) % 3].x) / 2, (p[i].y + p[(i + 1) % 3].y) / 2, (p[i].z + p[(i + 1) % 3].z) / 2};
      far_triangle = std::max(far_triangle, distance(mid));
    }
    far_triangle = std::max(far_triangle, distance({(p[0].x + p[1].x + p[2].x) / 3, (p[0].y + p[1].y + p[2].y) / 3,
                                                    (p[0].z + p[1].z + p[2].z) / 3}));
    smallest = std::min(smallest, least);
    mean_smallest += least;
  }
  mean_smallest /= static_cast<double>(std::max<std::size_t>(1, mesh.triangles.size()));
  std::printf("%s: %zu vertices, %zu triangles; smallest angle %.4g degrees%s%s%s\n", s.describe().c_str(),
              mesh.vertices.size(), mesh.triangles.size(), smallest,
              r.all_pass ? "" : " (some triangles fail the criteria: see -V)", out.empty() ? "" : "; written to ",
              out.c_str());
  if (verbose) {
    std::printf("  start: marching tetrahedra, cell %.6g, grid %u x %u x %u: %zu vertices, %zu triangles\n", cell,
                start.cells[0], start.cells[1], start.cells[2], initial.vertices.size(), initial.triangles.size());
    std::printf("  refinement: %zu vertices inserted (%zu step 1 edge splits, %zu later edge splits), %zu flips "
                "(%zu at the start, %zu refused)\n",
                r.inserted, r.step1_splits, r.edge_splits, r.flips, r.initial_flips, r.refused_flips);
    std::printf("  criteria: angle %.6g degrees, size %.6g, distance %.6g; failing triangles left: %zu%s\n",
                q.min_angle, q.max_radius, q.max_distance, r.failing,
                r.budget_left > 0 ? " (the budget ran out)" : "");
    std::printf("  smallest angle %.6g degrees, mean smallest angle %.6g degrees\n", smallest, mean_smallest);
    std::printf("  proven angle bound %.10g degrees (section 5: centers within f R, f = %.3g)\n", r.proven_angle,
                r.largest_f);
    std::printf("  largest distance to the surface (|F| / |grad F|): vertices %.3g, triangles %.3g\n", far_vertex,
                far_triangle);
    std::printf("  angle histogram (every angle of every triangle):\n");
    for (std::size_t b = 0; b < histogram.size(); b += 2)
      std::printf("    %3zu - %3zu degrees: %10zu      %3zu - %3zu degrees: %10zu\n", 10 * b, 10 * b + 10, histogram[b],
                  10 * b + 10, 10 * b + 20, histogram[b + 1]);
  }
  return 0;
}

int run_circumcenter(const std::vector<std::string_view>& args) {
  if (args.size() != 10) {
    std::cerr << "gqmesh: 'circumcenter' takes a SPEC and nine numbers: SPEC ax ay az bx by bz cx cy cz "
                 "(see gqmesh --help)\n";
    return 2;
  }
  const auto surface = parse_surface_spec(std::string(args[0]));
  double c[9];
  for (std::size_t i = 0; i < 9; ++i)
    c[i] = parse_number(std::string(args[1 + i]), "circumcenter: coordinate " + std::to_string(i + 1));
  const SurfaceCenter r = surface_circumcenter(*surface, {{c[0], c[1], c[2]}, {c[3], c[4], c[5]}, {c[6], c[7], c[8]}});
  std::printf("%.17g %.17g %.17g %.17g %s\n", r.point.x, r.point.y, r.point.z, r.bound, status_word(r.status));
  return 0;
}

int run_incircle(const std::vector<std::string_view>& args) {
  if (args.size() != 13) {
    std::cerr << "gqmesh: 'incircle' takes a SPEC and twelve numbers: SPEC ax ay az bx by bz cx cy cz dx dy dz "
                 "(see gqmesh --help)\n";
    return 2;
  }
  const auto surface = parse_surface_spec(std::string(args[0]));
  double c[12];
  for (std::size_t i = 0; i < 12; ++i)
    c[i] = parse_number(std::string(args[1 + i]), "incircle: coordinate " + std::to_string(i + 1));
  const SurfaceInCircle r =
      surface_incircle(*surface, {c[0], c[1], c[2]}, {c[3], c[4], c[5]}, {c[6], c[7], c[8]}, {c[9], c[10], c[11]});
  const char* how = "no_center";
  switch (r.how) {
    case InCircleHow::doubles: how = "doubles"; break;
    case InCircleHow::mpfr: how = "mpfr"; break;
    case InCircleHow::tie: how = "tie"; break;
    case InCircleHow::no_center: how = "no_center"; break;
  }
  const char* word = r.sign == Sign::positive ? "inside" : r.sign == Sign::negative ? "outside" : "undecided";
  if (r.how == InCircleHow::tie) word = "on";
  std::printf("%+d %s %s %d", to_int(r.sign), word, how, r.precision);
  if (r.how == InCircleHow::no_center) std::printf(" %s", status_word(r.center.status));
  std::printf("\n");
  return 0;
}

std::string surface_help() {
  return "  gqmesh surface SPEC [--size H] [--angle DEG] [--distance EPS] [-o FILE] [-V]\n"
         "      meshes the closed surface SPEC (sphere(r), ellipsoid(a,b,c), torus(R,r),\n"
         "      implicit(\"EXPR\",xmin,ymin,zmin,xmax,ymax,zmax)) by Chew's Algorithm B: every angle at\n"
         "      least DEG (default 30, at most 34), every circumradius at most H, every triangle within\n"
         "      EPS of the surface. FILE ends in .obj, .ply, .vtk, .msh or .off. --cell C sets the cell of\n"
         "      the marching-tetrahedra start (it must resolve the surface), --budget N the most vertices\n"
         "      to add, --largest-first takes the largest failing triangle first (Chew's order; the\n"
         "      default takes the worst-shaped); -V prints the counts, the angle histogram, the\n"
         "      distances and the proven angle.\n"
         "  gqmesh circumcenter SPEC ax ay az bx by bz cx cy cz\n"
         "      the surface circumcenter of the triangle a b c on SPEC (sphere(r), ellipsoid(a,b,c),\n"
         "      torus(R,r), implicit(\"EXPR\",xmin,ymin,zmin,xmax,ymax,zmax) with EXPR in x, y, z using\n"
         "      + - * / ^ sqrt sin cos exp log abs pi e): where the line of sphere centers meets the\n"
         "      surface, found by Newton's method\n"
         "      and proven by interval Newton. Prints 'x y z bound status' (17 digits): bound is a proven\n"
         "      distance to the exact center; status certified, no_root, several_roots or uncertain.\n"
         "  gqmesh incircle SPEC ax ay az bx by bz cx cy cz dx dy dz\n"
         "      is d inside the surface circumcircle of a b c on SPEC (nearer their certified surface\n"
         "      circumcenter than a)? Prints 'SIGN WORD HOW BITS': +1 inside, -1 outside, 0 on (a tie that\n"
         "      1024 bits cannot decide; the flip rule reads it as not inside) or 0 undecided (no\n"
         "      certified center: then the center's status follows); HOW doubles, mpfr, tie or\n"
         "      no_center; BITS the precision that decided it.\n";
}

}  // namespace gq::tools
