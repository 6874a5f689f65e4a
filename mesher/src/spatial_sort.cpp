// The insertion order of batch insertion: a biased randomized insertion order (BRIO: Amenta, Choi
// and Rote 2003) whose rounds are each sorted along a Hilbert curve. The rounds keep the expected
// work of a random order; the curve keeps consecutive points close, so the walk from the previous
// insertion is short. Deterministic for a given seed.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <span>
#include <thread>
#include <vector>

#include "detail/triangulation_impl.hpp"

namespace gq {

namespace {

constexpr int hilbert_order = 16;  // 2^16 cells per axis: 32-bit curve index, round above it

// Index of cell (x, y) along the Hilbert curve of a 2^order x 2^order grid, as a state machine:
// the state is the transform (complement both coordinates, swap them) the curve applies to the
// lower levels, and each level reads one bit of x and y and emits two bits of the index. The table is
// the one of the classic xy2d algorithm: digit (3 rx) ^ ry, then complement when (rx, ry) == (1, 0)
// and swap when ry == 0.
struct HilbertTable {
  std::uint8_t digit[4][4];  // [state][2 bx + by]
  std::uint8_t next[4][4];
  constexpr HilbertTable() : digit(), next() {
    for (unsigned state = 0; state < 4; ++state) {
      const unsigned comp = state & 1u, swap = state >> 1;
      for (unsigned q = 0; q < 4; ++q) {
        const unsigned bx = (q >> 1) ^ comp, by = (q & 1u) ^ comp;
        const unsigned rx = swap ? by : bx, ry = swap ? bx : by;
        digit[state][q] = static_cast<std::uint8_t>((3u * rx) ^ ry);
        unsigned c = comp, sw = swap;
        if (ry == 0) {
          if (rx == 1) c ^= 1u;
          sw ^= 1u;
        }
        next[state][q] = static_cast<std::uint8_t>(c | (sw << 1));
      }
    }
  }
};
constexpr HilbertTable hilbert_table;

// Two levels per step: the same machine composed with itself, indexed by the state and two bits
// of x and of y, giving four bits of the index and the next state.
struct HilbertTable2 {
  std::uint8_t digits[4][16];  // [state][(x bits << 2) | y bits]
  std::uint8_t next[4][16];
  constexpr HilbertTable2() : digits(), next() {
    for (unsigned state = 0; state < 4; ++state)
      for (unsigned xb = 0; xb < 4; ++xb)
        for (unsigned yb = 0; yb < 4; ++yb) {
          const unsigned q1 = ((xb >> 1) << 1) | (yb >> 1), q0 = ((xb & 1u) << 1) | (yb & 1u);
          const unsigned s1 = hilbert_table.next[state][q1];
          digits[state][(xb << 2) | yb] =
              static_cast<std::uint8_t>((hilbert_table.digit[state][q1] << 2) | hilbert_table.digit[s1][q0]);
          next[state][(xb << 2) | yb] = hilbert_table.next[s1][q0];
        }
  }
};
constexpr HilbertTable2 hilbert_table2;

std::uint64_t hilbert_index(std::uint32_t x, std::uint32_t y) {
  static_assert(hilbert_order % 2 == 0);
  std::uint64_t d = 0;
  unsigned state = 0;
  for (int level = hilbert_order - 2; level >= 0; level -= 2) {
    const unsigned q = (((x >> level) & 3u) << 2) | ((y >> level) & 3u);
    d = (d << 4) | hilbert_table2.digits[state][q];
    state = hilbert_table2.next[state][q];
  }
  return d;
}

// Cell coordinate of v in [lo, hi] (finite): 0 .. 2^order - 1, without overflow for any doubles.
// scale = (2^order - 1) / (2 half_width), precomputed (a multiplication, not a division, per
// coordinate; the rounding only moves a point between neighbouring cells).
std::uint32_t cell(double v, double lo, double scale, double half_width) {
  const double f = (v / 2 - lo / 2);
  // A tiny half width makes the scale overflow: divide instead.
  const double c = std::floor(std::isfinite(2 * scale) ? f * 2 * scale
                                                       : f / half_width * static_cast<double>((1u << hilbert_order) - 1));
  if (!(c > 0.0)) return 0;
  const double top = static_cast<double>((1u << hilbert_order) - 1);
  return static_cast<std::uint32_t>(std::min(c, top));
}

// Sorts the n (key, value) pairs at k, v by key, stably, by 12-bit radix passes up to the highest
// key bit (4096 counters fit the first-level cache; a pass whose digit is the same for every key is
// skipped), using sk, sv (n each) as scratch. The result is at k, v.
void radix_sort(std::uint64_t* k, std::uint32_t* v, std::uint64_t* sk, std::uint32_t* sv, std::size_t n) {
  if (n < 2) return;
  std::uint64_t all = 0;
  for (std::size_t i = 0; i < n; ++i) all |= k[i];
  const int bits = static_cast<int>(std::bit_width(all));
  constexpr int digit = 12;
  constexpr std::uint64_t mask = (1u << digit) - 1;
  std::uint32_t count[1u << digit];
  std::uint64_t* from_k = k;
  std::uint32_t* from_v = v;
  std::uint64_t* to_k = sk;
  std::uint32_t* to_v = sv;
  for (int shift = 0; shift < bits; shift += digit) {
    std::fill(std::begin(count), std::end(count), 0u);
    for (std::size_t i = 0; i < n; ++i) ++count[(from_k[i] >> shift) & mask];
    if (count[(from_k[0] >> shift) & mask] == n) continue;
    std::uint32_t sum = 0;
    for (auto& c : count) {
      const std::uint32_t here = c;
      c = sum;
      sum += here;
    }
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint32_t slot = count[(from_k[i] >> shift) & mask]++;
      to_k[slot] = from_k[i];
      to_v[slot] = from_v[i];
    }
    std::swap(from_k, to_k);
    std::swap(from_v, to_v);
  }
  if (from_k != k) {
    std::copy(from_k, from_k + n, k);
    std::copy(from_v, from_v + n, v);
  }
}

void radix_sort(std::vector<std::uint64_t>& keys, std::vector<std::uint32_t>& values) {
  std::vector<std::uint64_t> k2(keys.size());
  std::vector<std::uint32_t> v2(keys.size());
  radix_sort(keys.data(), values.data(), k2.data(), v2.data(), keys.size());
}

// The same order as radix_sort over the whole keys, on two threads: a stable counting pass by
// round (the bits above the Hilbert index), then each round sorted by its Hilbert index, the last
// (largest, about half of the points) round on one thread and the others on the other.
void radix_sort_by_rounds(std::vector<std::uint64_t>& keys, std::vector<std::uint32_t>& values) {
  const std::size_t n = keys.size();
  const int low = 2 * hilbert_order;
  std::uint64_t top = 0;
  for (const std::uint64_t k : keys) top = std::max(top, k >> low);
  std::vector<std::size_t> start(static_cast<std::size_t>(top) + 2, 0);
  for (const std::uint64_t k : keys) ++start[static_cast<std::size_t>(k >> low) + 1];
  for (std::size_t r = 1; r < start.size(); ++r) start[r] += start[r - 1];
  std::vector<std::uint64_t> k2(n);
  std::vector<std::uint32_t> v2(n);
  {
    std::vector<std::size_t> at(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t slot = at[static_cast<std::size_t>(keys[i] >> low)]++;
      k2[slot] = keys[i];
      v2[slot] = values[i];
    }
  }
  // Each round in place, with the same range of the first arrays (free now) as scratch.
  auto sort_rounds = [&](std::size_t r0, std::size_t r1) {
    for (std::size_t r = r0; r < r1; ++r) {
      const std::size_t b = start[r], e = start[r + 1];
      radix_sort(k2.data() + b, v2.data() + b, keys.data() + b, values.data() + b, e - b);
    }
  };
  const std::size_t rounds = start.size() - 1;
  {
    std::thread last([&] { sort_rounds(rounds - 1, rounds); });
    sort_rounds(0, rounds - 1);
    last.join();
  }
  keys.swap(k2);
  values.swap(v2);
}

}  // namespace

std::uint32_t hilbert_cell_index(std::uint32_t x, std::uint32_t y) {
  return static_cast<std::uint32_t>(hilbert_index(x & 0xffffu, y & 0xffffu));
}

std::vector<std::uint32_t> spatial_order(std::span<const Point2> points, std::uint64_t seed, unsigned threads) {
  const std::size_t n = points.size();
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  if (n < 2) return order;
  double lx = points[0].x, hx = lx, ly = points[0].y, hy = ly;
  for (const Point2& p : points) {
    lx = std::min(lx, p.x);
    hx = std::max(hx, p.x);
    ly = std::min(ly, p.y);
    hy = std::max(hy, p.y);
  }
  // One scale for both axes, so the curve follows the points' shape.
  const double half_width = std::max(hx / 2 - lx / 2, hy / 2 - ly / 2);
  // (v / 2 - lo / 2) * 2 * scale with scale = (2^order - 1) / (2 half_width) is in [0, 2^order - 1].
  const double scale = half_width > 0.0 ? static_cast<double>((1u << hilbert_order) - 1) / 2 / half_width : 0.0;
  // BRIO rounds: each point draws its round independently, the last round with probability 1/2,
  // the one before with 1/4, and so on (the first 64-odd points form round 0), from a fixed-seed
  // generator; inside a round, Hilbert order. Sequential over the input, so no cache misses here.
  const int rounds = std::max(1, static_cast<int>(std::bit_width(n)) - 6);
  std::vector<std::uint64_t> keys(n);
  std::uint64_t state = seed | 1;
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t r = next_random(state) | 1u;  // never 0: countr_zero <= 31
    const int from_last = std::countr_zero(r);
    const auto round = static_cast<std::uint64_t>(std::max(0, rounds - 1 - from_last));
    const Point2& p = points[i];
    keys[i] = (round << (2 * hilbert_order)) | hilbert_index(cell(p.x, lx, scale, half_width), cell(p.y, ly, scale, half_width));
  }
  if (threads >= 2 && n >= (std::size_t{1} << 16))
    radix_sort_by_rounds(keys, order);
  else
    radix_sort(keys, order);
  return order;
}

}  // namespace gq
