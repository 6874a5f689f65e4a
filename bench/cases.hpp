// Input generators for the predicate benchmark: arrays of pre-computed cases per predicate and
// input category, so that nothing but the predicate calls runs inside the timed loops.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace gqbench {

enum class Pred { orient2d, incircle, orient3d, insphere };
inline constexpr Pred all_preds[] = {Pred::orient2d, Pred::incircle, Pred::orient3d, Pred::insphere};

/// Number of points per call, coordinates per point and polynomial degree of the determinant.
constexpr int points_of(Pred p) { return p == Pred::orient2d ? 3 : p == Pred::insphere ? 5 : 4; }
constexpr int dim_of(Pred p) { return p == Pred::orient2d || p == Pred::incircle ? 2 : 3; }
constexpr int degree_of(Pred p) {
  return p == Pred::orient2d ? 2 : p == Pred::orient3d ? 3 : p == Pred::incircle ? 4 : 5;
}
constexpr std::size_t stride_of(Pred p) { return static_cast<std::size_t>(points_of(p) * dim_of(p)); }
const char* name_of(Pred p);

/// The four input categories of the issue, plus one harder than its "extreme scales": points whose
/// coordinates differ in exponent by up to 2000 (no common power-of-two rescaling fits them).
enum class Category { random, near_degenerate, exact_degenerate, extreme, mixed_exponents };
inline constexpr Category all_categories[] = {Category::random, Category::near_degenerate,
                                              Category::exact_degenerate, Category::extreme,
                                              Category::mixed_exponents};
const char* name_of(Category c);

/// The kinds of extreme-scale input: Category::extreme mixes (shuffles) the first two, which are the
/// issue's definition; Category::mixed_exponents the last two.
enum class Extreme {
  uniform_scale,  // a random / near / exact case scaled as a whole by 2^s, s in [-1000, 1000]
  subnormal,      // a case scaled so its largest coordinate is 2^-1023 .. 2^-1070 (all subnormal)
  mixed_scale,    // a random case, each point (or coordinate) scaled by its own 2^s, s in [-1000, 1000]
  tiny_offset,    // a degenerate lattice case through the origin at a huge scale (up to 2^1000),
                  // with the origin point moved off by a few multiples of 2^-1074 .. 2^-1000
};
inline constexpr Extreme all_extremes[] = {Extreme::uniform_scale, Extreme::subnormal,
                                           Extreme::mixed_scale, Extreme::tiny_offset};
const char* name_of(Extreme e);

/// n cases of one predicate, stored flat: case i is coords[i*stride .. (i+1)*stride), the points one
/// after the other, each dim_of(pred) doubles.
struct CaseSet {
  std::string name;
  Pred pred = Pred::orient2d;
  std::vector<double> coords;

  std::size_t stride() const { return stride_of(pred); }
  std::size_t size() const { return coords.size() / stride(); }
  const double* data() const { return coords.data(); }
  const double* operator[](std::size_t i) const { return coords.data() + i * stride(); }
};

/// n cases of category c for predicate p; deterministic in seed.
CaseSet make_cases(Pred p, Category c, std::size_t n, std::uint64_t seed);
/// n cases of one extreme kind (the breakdown of Category::extreme).
CaseSet make_extreme(Pred p, Extreme e, std::size_t n, std::uint64_t seed);
/// The cases of s selected by keep[i] != 0.
CaseSet subset(const CaseSet& s, const std::vector<std::uint8_t>& keep, std::string name);

}  // namespace gqbench
