// The size function of `gqmesh -u SPEC` (or --size SPEC): the largest circumradius allowed at a
// point, h(x, y) in Chew's paper. SPEC is either a background mesh, a Triangle .node file whose
// first attribute is the size at each vertex (interpolated linearly over its Delaunay
// triangulation; outside it, the size of the nearest vertex), or an expression in x and y in the
// grammar of <gq/kernel/expression.hpp>: numbers, x, y, pi, e, + - * / ^ (power,
// right-associative), unary minus, parentheses, and sqrt abs exp log sin cos tan floor ceil (one
// argument), min max pow hypot (two).
// For example "0.01 + 0.1 * hypot(x - 0.5, y - 0.5)".
#pragma once

#include <functional>
#include <string>

#include <gq/kernel/geometry.hpp>

namespace gq::tools {

/// The size function SPEC describes. Throws gq::InputError naming SPEC (and the position in an
/// expression, or the file and line of a .node) when it is malformed, and for a background mesh
/// without an attribute or with a size that is not finite and positive.
std::function<double(const Point2&)> make_size_function(const std::string& spec);

}  // namespace gq::tools
