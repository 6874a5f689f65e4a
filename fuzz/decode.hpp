// Decoding fuzzer input bytes into predicate arguments, shared by every fuzz target.
//
// Input layout: one mode byte, then the mode's payload, then the bytes that choose the property
// checks (see check.hpp). A ByteReader yields zeros once the input is exhausted, so every byte string
// decodes to some valid call and short inputs are as useful as long ones.
//
// Mode byte: bits 0-2 select the decoding (taken modulo Mode::count), bit 3 replaces one coordinate
// by NaN or +-Inf afterwards ("poison"), so the non-finite contract is checked in every mode.
//
//   raw        each coordinate is 8 raw bytes (a bit pattern: any double, NaN and Inf included)
//   grid       small signed integers, offset by +-2^k (k < 53) and scaled by 2^e: exact, so exact
//              degeneracies (collinear, cocircular, ...) are frequent, at every scale
//   wide       a 14-bit mantissa times 2^e per coordinate, e from an exponent byte around a per-call
//              base and spread: subnormals down to 2^-1074, values near DBL_MAX, tiny mixed with huge
//   nudge      points built in double on the predicate's degenerate set (a line or plane through the
//              others, a circle or sphere), optionally rounded to few significant bits, then moved
//              by a few ulps with nextafter (or by a few steps of that coarser grid)
//   duplicate  another mode's points, with some points and some coordinates copied from others
#pragma once

#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>

namespace gq::fuzz {

/// Sequential reader over the input; returns zeros past the end.
class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) noexcept : data_(data), size_(size) {}

  std::uint8_t u8() noexcept { return pos_ < size_ ? data_[pos_++] : std::uint8_t{0}; }
  std::int8_t s8() noexcept { return static_cast<std::int8_t>(u8()); }
  std::uint16_t u16() noexcept {
    const auto lo = static_cast<unsigned>(u8());
    return static_cast<std::uint16_t>(lo | (static_cast<unsigned>(u8()) << 8));
  }
  std::uint64_t u64() noexcept {
    std::uint64_t v = 0;
    for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(u8()) << (8 * i);
    return v;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

enum class Mode : std::uint8_t { raw, grid, wide, nudge, duplicate, count };

inline constexpr std::uint8_t poison_bit = 0x08;

inline const char* mode_name(Mode m) noexcept {
  switch (m) {
    case Mode::raw: return "raw";
    case Mode::grid: return "grid";
    case Mode::wide: return "wide";
    case Mode::nudge: return "nudge";
    case Mode::duplicate: return "duplicate";
    case Mode::count: break;
  }
  return "?";
}

/// The degenerate set of a predicate, where the nudge mode puts its points: a line or plane through
/// the other points (orient2d, orient3d) or a circle or sphere (incircle, insphere).
enum class Shape { flat, round };

/// N points of Dim coordinates each.
template <std::size_t Dim, std::size_t N>
using Points = std::array<std::array<double, Dim>, N>;

template <std::size_t Dim, std::size_t N>
bool all_finite(const Points<Dim, N>& p) noexcept {
  for (const auto& q : p)
    for (double x : q)
      if (!std::isfinite(x)) return false;
  return true;
}

namespace detail {

// Maps a byte linearly onto the exponents [lo, hi].
inline int exponent_from_byte(std::uint8_t b, int lo, int hi) noexcept {
  return lo + (static_cast<int>(b) * (hi - lo)) / 255;
}

template <std::size_t Dim, std::size_t N>
void decode_raw(ByteReader& in, Points<Dim, N>& p) noexcept {
  for (auto& q : p)
    for (double& x : q) {
      const std::uint64_t bits = in.u64();
      std::memcpy(&x, &bits, sizeof x);
    }
}

// header: width byte, scale byte, offset byte; then one byte per coordinate.
template <std::size_t Dim, std::size_t N>
void decode_grid(ByteReader& in, Points<Dim, N>& p) noexcept {
  const std::uint8_t width_byte = in.u8();
  static constexpr int widths[4] = {2, 3, 4, 8};
  const int width = widths[width_byte & 3];
  // Scaled integers stay exact from 2^-1074 (the offset integer is below 2^53) to below DBL_MAX.
  const int scale = exponent_from_byte(in.u8(), -1074, 1023 - 54);
  const std::uint8_t offset_byte = in.u8();
  double offset = 0.0;
  if (offset_byte & 0x80) {
    offset = std::ldexp((offset_byte & 0x40) ? -1.0 : 1.0, (offset_byte & 0x3f) % 53);
  }
  const int half = 1 << (width - 1);
  for (auto& q : p)
    for (double& x : q) {
      const int raw = static_cast<int>(in.u8()) & ((1 << width) - 1);
      const int value = raw >= half ? raw - 2 * half : raw;  // sign-extend the low bits
      x = std::ldexp(offset + static_cast<double>(value), scale);
    }
}

// Special values the wide mode can pick instead of mantissa * 2^e.
inline double wide_special(std::uint8_t b) noexcept {
  constexpr double table[] = {
      0.0,
      -0.0,
      std::numeric_limits<double>::denorm_min(),
      std::numeric_limits<double>::min(),  // smallest normal
      0x0.fffffffffffffp-1022,              // largest subnormal
      std::numeric_limits<double>::max(),
      0x1.ffffffffffffep+1023,              // the double below DBL_MAX
      0x1p+1023,
      0x1p-1022 * 3.0,
      1.0,
  };
  constexpr std::size_t n = sizeof table / sizeof table[0];
  return table[b % n];
}

// header: base exponent byte, spread byte. Per coordinate: exponent byte, flags+mantissa (2 bytes).
template <std::size_t Dim, std::size_t N>
void decode_wide(ByteReader& in, Points<Dim, N>& p) noexcept {
  constexpr int lo = -1074, hi = 1023 - 14;  // a 14-bit mantissa times 2^hi stays below DBL_MAX
  const int base = exponent_from_byte(in.u8(), lo, hi);
  const int spread = in.u8();
  for (auto& q : p)
    for (double& x : q) {
      const int delta = ((static_cast<int>(in.u8()) - 128) * spread) / 16;  // up to +-2040
      const std::uint16_t m = in.u16();
      const bool negative = (m & 0x8000) != 0;
      double v;
      if (m & 0x4000) {
        v = wide_special(static_cast<std::uint8_t>(m & 0xff));
      } else {
        int e = base + delta;
        e = e < lo ? lo : (e > hi ? hi : e);
        v = std::ldexp(static_cast<double>(m & 0x3fff), e);
      }
      x = negative ? -v : v;
    }
}

// A point of the unit circle or sphere from small rational parameters (inverse stereographic
// projection), evaluated in double.
template <std::size_t Dim>
std::array<double, Dim> unit_round_point(ByteReader& in) noexcept {
  std::array<double, Dim> u{};
  if constexpr (Dim == 2) {
    const double t = static_cast<double>(in.s8()) / 32.0;
    const double den = 1.0 + t * t;
    u[0] = (1.0 - t * t) / den;
    u[1] = 2.0 * t / den;
  } else {
    const double s = static_cast<double>(in.s8()) / 32.0, t = static_cast<double>(in.s8()) / 32.0;
    const double den = 1.0 + s * s + t * t;
    u[0] = 2.0 * s / den;
    u[1] = 2.0 * t / den;
    u[2] = (1.0 - s * s - t * t) / den;
  }
  // Mirror some points so that every octant is reached.
  const std::uint8_t mirror = in.u8();
  for (std::size_t j = 0; j < Dim; ++j)
    if (mirror & (1u << j)) u[j] = -u[j];
  return u;
}

// Moves x by n ulps (n may be negative).
inline double nudge_ulps(double x, int n) noexcept {
  const double inf = std::numeric_limits<double>::infinity();
  const double toward = n < 0 ? -inf : inf;
  for (int i = 0; i < (n < 0 ? -n : n); ++i) x = std::nextafter(x, toward);
  return x;
}

// The largest exponent among the nonzero coordinates (frexp convention: |x| < 2^e), or INT_MIN.
template <std::size_t Dim, std::size_t N>
int top_exponent(const Points<Dim, N>& p) noexcept {
  int top = std::numeric_limits<int>::min();
  for (const auto& q : p)
    for (double x : q)
      if (x != 0.0) {
        int e = 0;
        std::frexp(x, &e);
        if (e > top) top = e;
      }
  return top;
}

// header: centre exponent byte, radius exponent byte, precision byte, centre mantissas (2 bytes
// per axis); then per point the shape parameters; then one nudge byte per coordinate.
//
// The precision byte can round every coordinate to a common grid of 2^g with `bits` significant
// bits for the largest: the exact determinant is then a small multiple of 2^(degree * g) while the
// terms are up to 2^(degree * bits) times larger, which is where an exact-zero certificate or a
// bound that is slightly too small would give a wrong sign.
template <std::size_t Dim, std::size_t N>
void decode_nudge(ByteReader& in, Points<Dim, N>& p, Shape shape) noexcept {
  const int ce = exponent_from_byte(in.u8(), -1074, 1008);
  // Usually a radius a little above the centre's ulp and up to its size, where rounding matters;
  // otherwise any.
  const std::uint8_t rb = in.u8();
  int re = (rb & 0x80) ? ce + 8 - (rb & 0x7f) % 69
                       : exponent_from_byte(static_cast<std::uint8_t>(2 * (rb & 0x7f)), -1074, 1008);
  re = re < -1074 ? -1074 : (re > 1008 ? 1008 : re);
  const std::uint8_t precision = in.u8();
  std::array<double, Dim> centre{};
  for (double& c : centre) c = std::ldexp(static_cast<double>(static_cast<std::int16_t>(in.u16())), ce - 15);
  const double radius = std::ldexp(1.0, re);
  if (shape == Shape::round) {
    for (auto& q : p) {
      const std::array<double, Dim> u = unit_round_point<Dim>(in);
      for (std::size_t j = 0; j < Dim; ++j) q[j] = centre[j] + radius * u[j];
    }
  } else {
    // The first N-1 points around the centre, the last one an affine combination of them (N = Dim + 1).
    for (std::size_t i = 0; i + 1 < N; ++i)
      for (std::size_t j = 0; j < Dim; ++j)
        p[i][j] = centre[j] + radius * (static_cast<double>(in.s8()) / 8.0);
    std::array<double, Dim> last = p[0];
    for (std::size_t k = 1; k + 1 < N; ++k) {
      const double t = static_cast<double>(in.s8()) / 16.0;
      for (std::size_t j = 0; j < Dim; ++j) last[j] += t * (p[k][j] - p[0][j]);
    }
    p[N - 1] = last;
  }
  int grid = -1074;  // the unit of the grid step nudges below
  const int top = top_exponent<Dim, N>(p);
  if ((precision & 0x80) && top != std::numeric_limits<int>::min()) {
    const int bits = 1 + (precision & 0x3f) % 53;
    grid = top - bits < -1074 ? -1074 : top - bits;
    for (auto& q : p)
      for (double& x : q) x = std::ldexp(std::nearbyint(std::ldexp(x, -grid)), grid);  // exact steps
  }
  // About half the coordinates move by -3 ... +4 ulps (nextafter) or, with bit 6, grid steps.
  for (auto& q : p)
    for (double& x : q) {
      const std::uint8_t b = in.u8();
      if (!(b & 0x80)) continue;
      const int n = static_cast<int>(b & 7) - 3;
      if (b & 0x40) {
        x += std::ldexp(static_cast<double>(n), grid);
      } else {
        x = nudge_ulps(x, n);
      }
    }
}

template <std::size_t Dim, std::size_t N>
void decode_mode(Mode mode, ByteReader& in, Points<Dim, N>& p, Shape shape) noexcept;

// header: point-copy mask, source selector, coordinate-copy mask (2 bytes), base mode; then the
// base mode's payload.
template <std::size_t Dim, std::size_t N>
void decode_duplicate(ByteReader& in, Points<Dim, N>& p, Shape shape) noexcept {
  const std::uint8_t point_mask = in.u8();
  const std::uint8_t selector = in.u8();
  const std::uint16_t coord_mask = in.u16();
  const auto base = static_cast<Mode>(in.u8() % static_cast<std::uint8_t>(Mode::duplicate));
  decode_mode<Dim, N>(base, in, p, shape);
  bool copied = false;
  for (std::size_t i = 1; i < N; ++i) {
    if (point_mask & (1u << i)) {
      p[i] = p[((selector >> (2 * (i - 1))) & 3u) % i];
      copied = true;
    }
  }
  if (!copied) p[N - 1] = p[0];
  // Shared coordinates: coordinate j of point i copied from the next point.
  for (std::size_t i = 0; i < N; ++i)
    for (std::size_t j = 0; j < Dim; ++j)
      if (coord_mask & (1u << ((i * Dim + j) % 16)))
        p[i][j] = p[(i + 1) % N][j];
}

template <std::size_t Dim, std::size_t N>
void decode_mode(Mode mode, ByteReader& in, Points<Dim, N>& p, Shape shape) noexcept {
  switch (mode) {
    case Mode::raw: decode_raw<Dim, N>(in, p); return;
    case Mode::grid: decode_grid<Dim, N>(in, p); return;
    case Mode::wide: decode_wide<Dim, N>(in, p); return;
    case Mode::nudge: decode_nudge<Dim, N>(in, p, shape); return;
    case Mode::duplicate: decode_duplicate<Dim, N>(in, p, shape); return;
    case Mode::count: break;
  }
}

// Replaces one coordinate by NaN, +Inf, -Inf or a NaN with sign and payload.
template <std::size_t Dim, std::size_t N>
void poison(ByteReader& in, Points<Dim, N>& p) noexcept {
  constexpr std::size_t n = Dim * N;
  const std::uint8_t b = in.u8();
  const std::size_t k = b % n;
  double v;
  switch ((b / n) % 4) {
    case 0: v = std::numeric_limits<double>::quiet_NaN(); break;
    case 1: v = std::numeric_limits<double>::infinity(); break;
    case 2: v = -std::numeric_limits<double>::infinity(); break;
    default: {
      const std::uint64_t bits = 0xfff4000000000123u;  // negative signalling-pattern NaN with a payload
      std::memcpy(&v, &bits, sizeof v);
      break;
    }
  }
  p[k / Dim][k % Dim] = v;
}

}  // namespace detail

/// The decoded call: the mode it came from and the points.
template <std::size_t Dim, std::size_t N>
struct Decoded {
  Mode mode;
  bool poisoned;
  Points<Dim, N> points;
};

/// Decodes the mode byte and the mode's payload from in. Pre: N, Dim as the predicate takes them.
template <std::size_t Dim, std::size_t N>
Decoded<Dim, N> decode(ByteReader& in, Shape shape) noexcept {
  const std::uint8_t mode_byte = in.u8();
  Decoded<Dim, N> d{static_cast<Mode>((mode_byte & 7u) % static_cast<unsigned>(Mode::count)),
                    (mode_byte & poison_bit) != 0, {}};
  detail::decode_mode<Dim, N>(d.mode, in, d.points, shape);
  if (d.poisoned) detail::poison<Dim, N>(in, d.points);
  return d;
}

}  // namespace gq::fuzz
