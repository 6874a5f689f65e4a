// Compile-time guards for the exact predicates.
//
// The filters in <gq/predicates.hpp> are inline, so they are compiled with the includer's flags. Their
// error bounds assume IEEE-754 binary64 arithmetic, rounded to nearest, evaluated exactly as written.
// Flags that break that assumption are refused here, at compile time, rather than giving wrong signs.
#pragma once

#include <cfloat>
#include <limits>

#if defined(__FAST_MATH__)
#error "gqmesh: the exact predicates cannot be compiled with -ffast-math (it reorders and contracts \
floating-point operations and assumes no NaN/Inf, which voids their error bounds). Remove -ffast-math \
(or -Ofast) for translation units that include <gq/predicates.hpp>."
#endif

#if defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__
#error "gqmesh: the exact predicates cannot be compiled with -ffinite-math-only: they must see NaN and Inf \
to reject them."
#endif

#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0 && FLT_EVAL_METHOD != -1
#error "gqmesh: the exact predicates need double arithmetic evaluated in double (FLT_EVAL_METHOD == 0); \
on 32-bit x86 compile with -msse2 -mfpmath=sse."
#endif

static_assert(std::numeric_limits<double>::is_iec559, "gqmesh needs IEEE-754 binary64 doubles");
static_assert(std::numeric_limits<double>::digits == 53, "gqmesh needs 53-bit doubles");

// FMA contraction (GCC's default with -march=native) is allowed in the includer's translation unit:
// the filters' error bounds count one rounding per operation, and a fused multiply-add commits one
// rounding where the two operations it replaces commit two, so every bound still holds (and the
// tests build a copy of themselves with -O3 -march=native -ffp-contract=fast to check it). An
// earlier version forced each product to be rounded with an empty asm barrier; that cost up to a
// quarter of insphere's filter time and bought nothing.
