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
};

// The pieces of the range: each proven empty, proven to hold one root, or split. `u` is the
// double Newton point (NaN if none); `min_width` the narrowest piece that is still split.
template <class I, class F>
Roots<I> find_roots(const F& f, const I& range, double u, double min_width, std::size_t max_pieces) {
  Roots<I> r;
  const Interval outer = outward(range);
  if (std::isfinite(u) && outer.contains(u) && !zero_in(f.slope(range))) {
    // Monotone over the whole range: at most one root. Look for it next to Newton's point first.
    double w = std::max(std::fabs(u) * 0x1p-40, outer.width() * 0x1p-46);
    for (int k = 0; k < 12 && r.found.empty(); ++k, w *= 64) {
      I root;
      if (classify(f, padded(I(u), w, range), root) == Piece::one) r.found.push_back(std::move(root));
    }
    if (!r.found.empty()) return r;
  }
  std::vector<I> todo;
  todo.push_back(range);
  for (std::size_t pieces = 0; !todo.empty() && r.found.size() < 2; ++pieces) {
    if (pieces > max_pieces) {
      r.undecided = r.capped = true;
      break;
    }
    const I piece = std::move(todo.back());
    todo.pop_back();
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
          if (zero_in(f.slope(hull(root, k))))
            r.undecided = true;
          else
            k = common(k, root);
        }
      if (!known) r.found.push_back(std::move(root));
      continue;
    }
    // Unknown (or one root found where others may remain): split, unless too narrow to split.
    I left, right;
    if (width_of(piece) <= min_width || !halves(piece, left, right)) {
      r.undecided = true;
      continue;
    }
    todo.push_back(std::move(right));
    todo.push_back(std::move(left));
  }
  return r;
}

// Whether the roots decide an answer: two or more found (several), or none left unknown.
template <class I>
bool decided(const Roots<I>& r) {
  return r.found.size() >= 2 || !r.undecided;
}

}  // namespace gq::detail
