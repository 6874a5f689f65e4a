// The `gqmesh predicates FILE` job: read predicate cases, one per line, and print their exact signs.
//
// File format: one case per line, `NAME c1 c2 ...` where NAME is orient2d (6 numbers), incircle (8),
// orient3d (12) or insphere (15), the coordinates of the points in order. Numbers are decimal or
// C99 hexadecimal floats (0x1p-1074), read with correct rounding. '#' starts a comment; blank lines
// are ignored.
#pragma once

#include <iosfwd>
#include <string>
#include <vector>

namespace gq::tools {

struct PredicateCase {
  std::string name;            // orient2d, incircle, orient3d or insphere
  std::vector<double> coords;  // 2 or 3 per point
  std::size_t line = 0;        // 1-based line in the source
  std::string comment;         // text after '#' on the same line, trimmed
};

/// Parses cases from `in`. Throws gq::InputError naming `source`, the line and the field for an
/// unknown predicate, a wrong number of coordinates, a malformed number, or NaN/Inf/overflow.
std::vector<PredicateCase> read_predicate_cases(std::istream& in, const std::string& source);

/// Evaluates the case with the exact predicate: +1, 0 or -1.
int exact_sign(const PredicateCase& c);

/// Evaluates the same determinant naively in double arithmetic (no filter): its sign, which can be
/// wrong; shown beside the exact one.
int naive_sign(const PredicateCase& c);

}  // namespace gq::tools
