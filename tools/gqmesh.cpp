// gqmesh: the command-line face of the library.
//
// Triangle's command line for triangulating points and planar straight-line graphs
// (`gqmesh -p box.poly`, triangulate.cpp), the exact predicates (`gqmesh predicates FILE`) and the
// surface circumcenter (`gqmesh circumcenter SPEC ...`, surface_commands.cpp).
// Errors from the library (gq::Error) become one message on stderr and a non-zero exit status.
#include <gq/kernel/error.hpp>
#include <gq/mesher/version.hpp>

#include <cstdio>
#include <exception>
#include <fstream>
#include <iostream>
#include <string>
#include <string_view>
#include <vector>

#include "predicate_cases.hpp"
#include "surface_commands.hpp"
#include "triangulate.hpp"

namespace {

constexpr int exit_usage = 2;
constexpr int exit_input = 1;

void print_help(std::ostream& out) {
  out << "gqmesh " << gq::version() << ": exact geometric predicates and guaranteed-quality meshing\n"
         "\n"
         "Usage:\n"
      << gq::tools::triangulate_help()
      << "  gqmesh predicates FILE   evaluate the predicate cases in FILE and print their exact signs\n"
      << gq::tools::surface_help()
      << "  gqmesh --version         print the version\n"
         "  gqmesh --help            print this help\n"
         "\n"
         "predicates: FILE holds one case per line, 'NAME x1 y1 x2 y2 ...', NAME one of\n"
         "  orient2d  a b c      (2D points)  +1 counterclockwise, -1 clockwise, 0 collinear\n"
         "  incircle  a b c d    (2D points)  +1 d inside the circle of counterclockwise a b c\n"
         "  orient3d  a b c d    (3D points)  +1 d below the plane of a b c (counterclockwise from above)\n"
         "  insphere  a b c d e  (3D points)  +1 e inside the sphere of positively oriented a b c d\n"
         "Numbers are decimal or hexadecimal floats (0x1p-1074). '#' starts a comment. Each output line\n"
         "gives the line number, the predicate, the exact sign, the sign a plain double determinant\n"
         "computes (marked '!' where it is wrong) and the comment. Use '-' as FILE for standard input.\n"
         "\n"
         "Exit status: 0 on success, 1 for bad input (the message names the file, line and field),\n"
         "2 for a bad command line.\n";
}

int run_predicates(const std::string& path) {
  std::vector<gq::tools::PredicateCase> cases;
  if (path == "-") {
    cases = gq::tools::read_predicate_cases(std::cin, "<stdin>");
  } else {
    std::ifstream in(path);
    if (!in) throw gq::InputError(path, 0, "", "cannot open file");
    cases = gq::tools::read_predicate_cases(in, path);
  }
  int naive_wrong = 0;
  for (const auto& c : cases) {
    const int exact = gq::tools::exact_sign(c);
    const int naive = gq::tools::naive_sign(c);
    if (naive != exact) ++naive_wrong;
    std::printf("%4zu %-9s exact %+d  double %+d%s%s%s\n", c.line, c.name.c_str(), exact, naive,
                naive != exact ? " !" : "  ", c.comment.empty() ? "" : "  # ", c.comment.c_str());
  }
  std::printf("%zu cases; the plain double determinant gets %d of them wrong\n", cases.size(), naive_wrong);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  try {
    if (args.empty()) {
      print_help(std::cerr);
      return exit_usage;
    }
    if (args[0] == "--help" || args[0] == "-h") {
      print_help(std::cout);
      return 0;
    }
    if (args[0] == "--version") {
      std::cout << "gqmesh " << gq::version() << "\n";
      return 0;
    }
    if (args[0] == "predicates") {
      if (args.size() != 2) {
        std::cerr << "gqmesh: 'predicates' takes exactly one FILE (see gqmesh --help)\n";
        return exit_usage;
      }
      return run_predicates(std::string(args[1]));
    }
    if (args[0] == "surface") return gq::tools::run_surface({args.begin() + 1, args.end()});
    if (args[0] == "circumcenter") return gq::tools::run_circumcenter({args.begin() + 1, args.end()});
    if (args[0] == "incircle") return gq::tools::run_incircle({args.begin() + 1, args.end()});
    if (gq::tools::is_triangulate_command(args)) return gq::tools::run_triangulate(args);
    std::cerr << "gqmesh: unknown command or option '" << args[0] << "' (see gqmesh --help)\n";
    return exit_usage;
  } catch (const gq::Error& e) {
    std::cerr << "gqmesh: " << e.what() << "\n";
    return exit_input;
  } catch (const std::exception& e) {
    std::cerr << "gqmesh: internal error: " << e.what() << "\n";
    return 3;
  }
}
