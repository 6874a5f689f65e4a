// The curved-surface commands of the CLI (surface_commands.hpp).
#include "surface_commands.hpp"

#include <gq/kernel/error.hpp>
#include <gq/kernel/expression.hpp>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>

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

std::shared_ptr<const ImplicitSurface> parse_surface_spec(const std::string& spec) {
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
  if (name == "sphere") {
    want(1, "sphere(r)");
    return sphere_surface(v[0]);
  }
  if (name == "ellipsoid") {
    want(3, "ellipsoid(a,b,c)");
    return ellipsoid_surface(v[0], v[1], v[2]);
  }
  if (name == "torus") {
    want(2, "torus(R,r)");
    return torus_surface(v[0], v[1]);
  }
  if (name == "implicit") {
    want(6, "implicit(\"EXPR\",xmin,ymin,zmin,xmax,ymax,zmax)");
    if (!(v[0] < v[3] && v[1] < v[4] && v[2] < v[5]))
      throw Error("surface '" + spec + "': the box's minimum must be below its maximum in each coordinate");
    return expression_surface(expression);
  }
  throw Error("surface '" + spec + "': unknown surface '" + name + "' (sphere, ellipsoid, torus, implicit)");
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
  return "  gqmesh circumcenter SPEC ax ay az bx by bz cx cy cz\n"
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
