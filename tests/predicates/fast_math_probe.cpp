// Compiled (-fsyntax-only) by CTest: with -ffast-math, -Ofast or -ffinite-math-only it must stop
// at the library's #error; with the project's usual flags it must compile.
#include <gq/predicates.hpp>

int probe(const double* a, const double* b, const double* c) { return gq::orient2d(a, b, c); }
