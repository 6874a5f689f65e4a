#include "text_scan.hpp"

#include <charconv>
#include <cmath>
#include <limits>
#include <system_error>

namespace gq::io::detail {

namespace {

// For a literal that std::from_chars found out of range: true when it is tiny (an underflow, whose
// correctly rounded value is zero), false when it is huge (an overflow). Out-of-range literals are
// at least 10^300 away from 1, so the decimal (or binary) order of magnitude read off the digits and
// the exponent, right to within one, decides. [p, e) is the literal without sign and 0x prefix.
bool underflows(const char* p, const char* e, bool hex) noexcept {
  const char lower = hex ? 'p' : 'e', upper = hex ? 'P' : 'E';
  std::int64_t int_digits = 0;   // significant digits before the point
  std::int64_t lead_zeros = 0;   // zeros after the point before the first nonzero digit
  bool point = false, nonzero = false;
  for (; p != e && *p != lower && *p != upper; ++p) {
    if (*p == '.') {
      point = true;
    } else if (!point) {
      if (nonzero || *p != '0') {
        nonzero = true;
        ++int_digits;
      }
    } else if (!nonzero) {
      if (*p == '0') {
        ++lead_zeros;
      } else {
        nonzero = true;
      }
    }
  }
  std::int64_t exponent = 0;
  if (p != e) {
    ++p;
    bool negative = false;
    if (p != e && (*p == '+' || *p == '-')) negative = *p++ == '-';
    for (; p != e && *p >= '0' && *p <= '9'; ++p)
      if (exponent < (std::int64_t{1} << 50)) exponent = exponent * 10 + (*p - '0');
    if (negative) exponent = -exponent;
  }
  const std::int64_t digits = int_digits > 0 ? int_digits : -lead_zeros;
  return (hex ? 4 * digits : digits) + exponent < 0;
}

bool is_digit(char c) noexcept { return c >= '0' && c <= '9'; }

std::string field_name(const char* what, std::size_t index) {
  std::string s = what;
  if (index != 0) {
    s += ' ';
    s += std::to_string(index);
  }
  return s;
}

}  // namespace

NumberStatus scan_real(const char* p, const char* end, double& value, const char*& stop) noexcept {
  bool negative = false;
  if (p != end && (*p == '+' || *p == '-')) negative = *p++ == '-';
  stop = p;
  // from_chars takes no '+' and no 0x prefix but would take a second '-': the sign is ours alone.
  if (p == end || *p == '+' || *p == '-') return NumberStatus::malformed;
  std::chars_format format = std::chars_format::general;
  if (end - p > 2 && p[0] == '0' && (p[1] == 'x' || p[1] == 'X')) {
    p += 2;
    stop = p;
    if (*p == '+' || *p == '-') return NumberStatus::malformed;
    format = std::chars_format::hex;
  }
  double v = 0.0;
  const auto [last, ec] = std::from_chars(p, end, v, format);
  stop = last;
  if (ec == std::errc::result_out_of_range) {
    if (!underflows(p, last, format == std::chars_format::hex)) return NumberStatus::overflow;
    v = 0.0;  // below half the smallest subnormal: rounds to zero
  } else if (ec != std::errc()) {
    return NumberStatus::malformed;
  }
  if (!std::isfinite(v)) return NumberStatus::not_finite;
  value = negative ? -v : v;
  return NumberStatus::ok;
}

NumberStatus scan_integer(const char* p, const char* end, std::int64_t& value, const char*& stop) noexcept {
  bool negative = false;
  if (p != end && (*p == '+' || *p == '-')) negative = *p++ == '-';
  stop = p;
  if (p == end || !is_digit(*p)) return NumberStatus::malformed;
  // A digit loop is faster than from_chars for the short numbers of these files. Up to 18 digits
  // cannot overflow; longer numbers (leading zeros included) are read again with checks.
  const char* const digits = p;
  std::uint64_t u = 0;
  for (; p != end; ++p) {
    const unsigned d = static_cast<unsigned char>(*p) - static_cast<unsigned>('0');
    if (d > 9) break;
    u = u * 10 + d;  // wraps harmlessly past 19 digits: then recomputed below
  }
  constexpr std::uint64_t two_63 = std::uint64_t{1} << 63;
  bool overflow = false;
  if (p - digits > 18) {
    // Accumulate up to 2^63, the magnitude of the most negative int64.
    constexpr std::uint64_t tenth = two_63 / 10;
    constexpr unsigned last = static_cast<unsigned>(two_63 % 10);
    u = 0;
    for (const char* q = digits; q != p && !overflow; ++q) {
      const unsigned d = static_cast<unsigned char>(*q) - static_cast<unsigned>('0');
      if (u > tenth || (u == tenth && d > last)) overflow = true;
      u = u * 10 + d;
    }
  }
  stop = p;
  if (overflow || (!negative && u == two_63)) return NumberStatus::overflow;
  // -2^63 has no positive counterpart in int64: negate in unsigned arithmetic.
  value = negative ? static_cast<std::int64_t>(0 - u) : static_cast<std::int64_t>(u);
  return NumberStatus::ok;
}

NumberStatus parse_real(std::string_view field, double& value) noexcept {
  const char* stop = nullptr;
  const NumberStatus s = scan_real(field.data(), field.data() + field.size(), value, stop);
  return stop == field.data() + field.size() ? s : NumberStatus::malformed;
}

NumberStatus parse_integer(std::string_view field, std::int64_t& value) noexcept {
  const char* stop = nullptr;
  const NumberStatus s = scan_integer(field.data(), field.data() + field.size(), value, stop);
  return stop == field.data() + field.size() ? s : NumberStatus::malformed;
}

std::string quoted(std::string_view field) {
  constexpr std::size_t max_shown = 40;
  static constexpr char hex_digits[] = "0123456789abcdef";
  std::string out = "'";
  for (std::size_t i = 0; i < field.size() && i < max_shown; ++i) {
    const auto c = static_cast<unsigned char>(field[i]);
    if (c >= 0x20 && c < 0x7f && c != '\\') {
      out += static_cast<char>(c);
    } else {
      out += "\\x";
      out += hex_digits[c >> 4];
      out += hex_digits[c & 15];
    }
  }
  out += field.size() > max_shown ? "'..." : "'";
  return out;
}

std::string Item::text() const {
  std::string s = kind;
  if (numbered) {
    s += ' ';
    s += std::to_string(number);
  }
  return s;
}

void LineParser::fail(const std::string& message) const { throw InputError(source_, line_, item_.text(), message); }

void LineParser::missing(const char* what, std::size_t index) const { fail("missing " + field_name(what, index)); }

void LineParser::bad_real(const char* what, std::size_t index, std::string_view f, NumberStatus s) const {
  const std::string name = field_name(what, index);
  switch (s) {
    case NumberStatus::not_finite:
      fail(name + " is not finite (NaN or infinity): " + quoted(f));
    case NumberStatus::overflow:
      fail(name + " overflows a double (not finite): " + quoted(f));
    default:
      fail(name + " is not a number: " + quoted(f));
  }
}

void LineParser::bad_integer(const char* what, std::size_t index, std::string_view f, NumberStatus s) const {
  const std::string name = field_name(what, index);
  if (s == NumberStatus::overflow) fail(name + " is out of range: " + quoted(f));
  fail(name + " is not an integer: " + quoted(f));
}

void LineParser::out_of_range(const char* what, std::int64_t v, std::int64_t lo, std::int64_t hi) const {
  fail(std::string(what) + " must be " + (hi == lo + 1 ? std::to_string(lo) + " or " + std::to_string(hi)
                                                          : "in " + std::to_string(lo) + ".." + std::to_string(hi)) +
       ", not " + std::to_string(v));
}

}  // namespace gq::io::detail
