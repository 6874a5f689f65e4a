// The certified 1D root search shared by the surface solvers (surface.cpp: the line of centers;
// patch.cpp: the equidistant point of a boundary curve), written once over the interval type I
// (gq::Interval or gq::BigInterval). F is a function of one variable with
//   I value(const I& u): an enclosure of f over u, and
//   I slope(const I& u): an enclosure of f' over u.
// Over an interval U (every enclosure outward rounded):
//   - 0 not in value(U): no root in U;
//   - 0 not in slope(U): f strictly monotone on U, at most one root;
//   - interval Newton N = m - value(m) / slope(U) strictly inside U: exactly one root in U, in N.
#pragma once

#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include "interval_face.hpp"

namespace gq::detail {

using namespace face;

// One interval Newton step on u (about a point near its middle); unbounded when the slope's
// enclosure holds 0.
template <class I, class F>
I newton_step(const F& f, const I& u) {
  const I m = middle_of(u);
  const I d = f.slope(u);
  if (zero_in(d)) return I::whole();
  return m - f.value(m) / d;
}

enum class Piece { none, one, unknown };

// What interval Newton proves about u: no root, exactly one (its enclosure in `root`), or unknown.
template <class I, class F>
Piece classify(const F& f, I u, I& root) {
  if (!zero_in(f.value(u))) return Piece::none;
  for (int k = 0; k < 8; ++k) {
    const I n = newton_step(f, u);
    if (unbounded(n)) return Piece::unknown;
    if (inside(n, u)) {
      // Proven; a few more steps tighten the enclosure (each stays proven: it is inside the last).
      root = n;
      for (int j = 0; j < 4; ++j) {
        const I next = newton_step(f, root);
        if (!overlap(next, root)) break;
        I both = common(next, root);
        if (!(width_of(both) < width_of(root))) break;
        root = std::move(both);
      }
      return Piece::one;
    }
    if (!overlap(n, u)) return Piece::none;
    I both = common(n, u);
    if (!(width_of(both) < width_of(u))) return Piece::unknown;
    u = std::move(both);
  }
  return Piece::unknown;
}

// The roots of g in the range, each in an enclosure that holds exactly one.
template <class I>
struct Roots {
  std::vector<I> found;
  bool undecided = false;  // a piece was left unknown
  bool capped = false;     // ... because the piece budget ran out (more precision will not help)
  // The distance from the center to the nearest piece left unknown (infinite: none), and the
  // largest distance from it to the nearest root's enclosure: with two roots found, the answer
  // stands when no unknown piece may hold a nearer root.
  double undecided_nearest = INFINITY;
  double best_far = INFINITY;
};

// The distances from c to the nearest and the farthest point of x (rounded down, up).
template <class I>
double near_to(const I& x, double c) {
  const Interval o = outward(x);
  if (o.contains(c)) return 0.0;
  return std::min(std::fabs(o.lo() - c), std::fabs(o.hi() - c)) * (1 - 0x1p-52);
}
template <class I>
double far_from(const I& x, double c) {
  const Interval o = outward(x);
  return next_up(std::max(std::fabs(o.lo() - c), std::fabs(o.hi() - c))) * (1 + 0x1p-52);
}

// The pieces of the range, nearest to `center` first: each proven empty, proven to hold one root,
// or split. `u` is the double Newton point (NaN if none); `min_width` the narrowest piece that is
// still split. With two roots found, pieces farther from the center than the nearest root are not
// examined: the answer is the nearest root, and `several` is already proven.
template <class I, class F>
Roots<I> find_roots(const F& f, const I& range, double u, double min_width, std::size_t max_pieces,
                    double center = 0.0) {
  Roots<I> r;
  const Interval outer = outward(range);
  if (std::isfinite(u) && outer.contains(u) && !zero_in(f.slope(range))) {
    // Monotone over the whole range: at most one root. Look for it next to Newton's point first:
    // one interval Newton step about u on a small interval around it, N = u - f(u) / f'(U), proves
    // the root when N lies strictly inside U (and is then about as tight as f(u)'s enclosure).
    double w = std::max(std::fabs(u) * 0x1p-40, outer.width() * 0x1p-46);
    for (int k = 0; k < 12 && r.found.empty(); ++k, w *= 64) {
      const I near = padded(I(u), w, range);
      const I d = f.slope(near);
      if (zero_in(d)) break;
      const I n = I(u) - f.value(I(u)) / d;
      if (inside(n, near)) {
        r.found.push_back(n);
        r.best_far = far_from(n, center);
        return r;
      }
    }
  }
  std::vector<I> todo;
  todo.push_back(range);
  std::size_t best = 0;  // the index of the nearest root found
  for (std::size_t pieces = 0; !todo.empty(); ++pieces) {
    // The nearest piece next.
    std::size_t next = 0;
    double key = INFINITY;
    for (std::size_t i = 0; i < todo.size(); ++i) {
      const double k = near_to(todo[i], center);
      if (k < key || i == 0) {
        key = k;
        next = i;
      }
    }
    if (r.found.size() >= 2 && key > r.best_far) break;  // the rest cannot hold a nearer root
    if (pieces > max_pieces) {
      r.undecided = r.capped = true;
      r.undecided_nearest = std::min(r.undecided_nearest, key);
      break;
    }
    const I piece = std::move(todo[next]);
    todo.erase(todo.begin() + static_cast<std::ptrdiff_t>(next));
    // Each piece is examined widened by 1/64 of its width on both sides (within the range), so
    // that a root on a split point is inside some piece; a root found twice is merged below.
    const I wide = padded(piece, width_of(piece) / 64, range);
    I root;
    const Piece p = classify(f, wide, root);
    if (p == Piece::none) continue;
    if (p == Piece::one && !zero_in(f.slope(wide))) {
      // An enclosure overlapping one found before holds the same root if g is monotone over both
      // (then the root is in their common part); otherwise this is left to more precision.
      bool known = false;
      for (I& k : r.found)
        if (overlap(root, k)) {
          known = true;
          if (zero_in(f.slope(hull(root, k)))) {
            r.undecided = true;
            r.undecided_nearest = std::min(r.undecided_nearest, near_to(root, center));
          } else {
            k = common(k, root);
          }
        }
      if (!known) r.found.push_back(std::move(root));
      for (std::size_t i = 0; i < r.found.size(); ++i)
        if (near_to(r.found[i], center) < near_to(r.found[best], center) || best >= r.found.size()) best = i;
      r.best_far = far_from(r.found[best], center);
      continue;
    }
    // Unknown (or one root found where others may remain): split, unless too narrow to split.
    I left, right;
    if (width_of(piece) <= min_width || !halves(piece, left, right)) {
      r.undecided = true;
      r.undecided_nearest = std::min(r.undecided_nearest, near_to(piece, center));
      continue;
    }
    todo.push_back(std::move(right));
    todo.push_back(std::move(left));
  }
  return r;
}

// Whether the roots decide an answer: with two or more found, when no unknown piece may hold a
// root nearer than the nearest found; with fewer, when no piece is unknown.
template <class I>
bool decided(const Roots<I>& r) {
  return r.found.size() >= 2 ? r.undecided_nearest > r.best_far : !r.undecided;
}

}  // namespace gq::detail
