// The timed loops. Each run_* function calls one implementation of one predicate on every case of a
// flat array (stride_of(pred) doubles per case) and returns the sum of the signs, so the calls cannot
// be elided; each signs_* function stores the signs instead (untimed, for the agreement checks).
// The loops live in separate translation units so that each is compiled with its own flags: the
// plain floor without auto-vectorisation (plain.cpp), gqmesh with the flags of an ordinary includer
// (gq_loops.cpp), CGAL with the flags CGAL asks for (cgal_comparators.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>

#include "cases.hpp"

namespace gqbench {

// The loop every run_* / signs_* function runs: call(case) on each case of the flat array.
template <class F>
std::int64_t run_loop(Pred p, const double* d, std::size_t n, F&& call) {
  const std::size_t st = stride_of(p);
  std::int64_t sum = 0;
  for (std::size_t i = 0; i < n; ++i) sum += call(d + i * st);
  return sum;
}

template <class F>
void run_signs(Pred p, const double* d, std::size_t n, std::int8_t* out, F&& call) {
  const std::size_t st = stride_of(p);
  for (std::size_t i = 0; i < n; ++i) out[i] = static_cast<std::int8_t>(call(d + i * st));
}

// gqmesh: the public inline predicates (filter + out-of-line exact stages).
std::int64_t run_gq(Pred p, const double* d, std::size_t n);
void signs_gq(Pred p, const double* d, std::size_t n, std::int8_t* out);
// gqmesh's out-of-line stages alone (gq::detail::*_exact), as called when the filter fails.
std::int64_t run_gq_exact(Pred p, const double* d, std::size_t n);

// The same determinant formula in plain double arithmetic, no filter: the floor (not exact).
std::int64_t run_plain(Pred p, const double* d, std::size_t n);
void signs_plain(Pred p, const double* d, std::size_t n, std::int8_t* out);

// gqmesh's inline filter stage alone (gq::orient2d_filter & co.): the sign it certifies, or 0 when
// the call goes on to the out-of-line stages.
int filter_sign(Pred p, const double* c);
// True when the out-of-line stages cannot rescale the case into their exponent window and go to
// GMP directly (a copy of the gate in predicates/src/range.hpp). Only meaningful when the filter
// fails.
bool goes_to_gmp(Pred p, const double* c);

// CGAL's Exact_predicates_inexact_constructions_kernel, on points built before timing. Signs are
// mapped to gqmesh's (Shewchuk's) conventions.
class CgalCases {
 public:
  virtual ~CgalCases() = default;
  virtual std::int64_t run() const = 0;
  virtual void signs(std::int8_t* out) const = 0;
};
// nullptr when the bench was built without CGAL.
std::unique_ptr<CgalCases> make_cgal_cases(Pred p, const double* d, std::size_t n);
// "5.5.1", or nullptr without CGAL.
const char* cgal_version();

}  // namespace gqbench
