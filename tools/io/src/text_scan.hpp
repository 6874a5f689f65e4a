// Scanning the text of Triangle's formats: data lines (comments and blank lines skipped), the fields
// of a line, and numbers. No allocation on the way; an error message is built only when it is thrown.
#pragma once

#include <gq/kernel/error.hpp>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>

namespace gq::io::detail {

/// Space, tab and carriage return separate fields (CR so that CRLF line ends need no special case).
inline bool is_blank(char c) noexcept { return c == ' ' || c == '\t' || c == '\r'; }

/// A line with at least one field: [begin, end) starts at the first field and stops before the line
/// break (a comment is still in it: Fields stops at '#').
struct Line {
  const char* begin = nullptr;
  const char* end = nullptr;
  std::size_t number = 0;  // 1-based
};

/// Walks the lines of a text, skipping those without a field.
class LineReader {
 public:
  explicit LineReader(std::string_view text) noexcept : p_(text.data()), end_(text.data() + text.size()) {}

  /// Post: true and `line` is the next line with a field, or false at the end of the text.
  bool next(Line& line) noexcept {
    while (p_ != end_) {
      const auto* nl = static_cast<const char*>(std::memchr(p_, '\n', static_cast<std::size_t>(end_ - p_)));
      const char* eol = nl ? nl : end_;
      const char* q = p_;
      while (q != eol && is_blank(*q)) ++q;
      const std::size_t number = line_++;
      p_ = nl ? nl + 1 : end_;
      if (q != eol && *q != '#') {
        line = {q, eol, number};
        return true;
      }
    }
    return false;
  }

  /// The number the next line would have: after the last line, one more than the line count.
  std::size_t next_line_number() const noexcept { return line_; }
  /// Bytes not read yet: an upper bound for anything the rest of the text can hold.
  std::size_t remaining() const noexcept { return static_cast<std::size_t>(end_ - p_); }

 private:
  const char* p_;
  const char* end_;
  std::size_t line_ = 1;
};

/// The fields of one line, up to a '#'.
class Fields {
 public:
  explicit Fields(const Line& line) noexcept : p_(line.begin), end_(line.end) {}

  /// Post: true and `field` is the next field, or false when none is left.
  bool next(std::string_view& field) noexcept {
    const char* b = start();
    if (b == nullptr) return false;
    field = field_from(b);
    p_ = b + field.size();
    return true;
  }

  /// The start of the next field, or nullptr when none is left. A number can be read from there in
  /// place (it must end where ends_field() says), and resume() continues after it.
  const char* start() noexcept {
    while (p_ != end_ && is_blank(*p_)) ++p_;
    if (p_ == end_ || *p_ == '#') {
      p_ = end_;
      return nullptr;
    }
    return p_;
  }
  const char* end() const noexcept { return end_; }
  bool ends_field(const char* q) const noexcept { return q == end_ || is_blank(*q) || *q == '#'; }
  std::string_view field_from(const char* b) const noexcept {
    const char* q = b;
    while (q != end_ && !is_blank(*q) && *q != '#') ++q;
    return std::string_view(b, static_cast<std::size_t>(q - b));
  }
  void resume(const char* q) noexcept { p_ = q; }

 private:
  const char* p_;
  const char* end_;
};

enum class NumberStatus { ok, malformed, overflow, not_finite };

/// A real in strtod's C-locale syntax (sign, decimal or 0x hexadecimal, inf, nan) at the start of
/// [p, end). Post: `stop` is where the longest such prefix ends, and the result is ok with `value`
/// the correctly rounded value (an underflow gives the subnormal or zero), or malformed (no number),
/// overflow (a finite literal beyond the doubles) or not_finite (a NaN or infinity literal).
NumberStatus scan_real(const char* p, const char* end, double& value, const char*& stop) noexcept;

/// A decimal integer with optional sign at the start of [p, end). Post: `stop` is where its digits
/// end; ok with `value`, malformed (no digits) or overflow (outside int64).
NumberStatus scan_integer(const char* p, const char* end, std::int64_t& value, const char*& stop) noexcept;

/// scan_real and scan_integer over a whole field: malformed unless the number is all of it.
NumberStatus parse_real(std::string_view field, double& value) noexcept;
NumberStatus parse_integer(std::string_view field, std::int64_t& value) noexcept;

/// The field, quoted for a message: at most 40 characters, control and non-ASCII bytes as \xHH.
std::string quoted(std::string_view field);

/// What a line is about: "header", or "vertex 17" (kind and number); built into text on error only.
struct Item {
  const char* kind;
  std::int64_t number = 0;
  bool numbered = false;

  static Item named(const char* kind) noexcept { return {kind, 0, false}; }
  static Item of(const char* kind, std::int64_t number) noexcept { return {kind, number, true}; }
  std::string text() const;
};

/// The fields of one data line, read in order, with the errors of a missing or bad field thrown as
/// gq::InputError(source, line, item, ...). `what` names a field ("x coordinate"); `index`, when not
/// zero, is appended ("attribute 2").
class LineParser {
 public:
  LineParser(const Line& line, const std::string& source, Item item) noexcept
      : fields_(line), line_(line.number), source_(source), item_(item) {}

  /// The next field as a finite real. Throws when missing, malformed, overflowing or not finite.
  double real(const char* what, std::size_t index = 0) {
    const char* p = fields_.start();
    if (p == nullptr) missing(what, index);
    double v = 0.0;
    const char* stop = p;
    NumberStatus s = scan_real(p, fields_.end(), v, stop);
    if (!fields_.ends_field(stop)) s = NumberStatus::malformed;
    if (s != NumberStatus::ok) bad_real(what, index, fields_.field_from(p), s);
    fields_.resume(stop);
    return v;
  }

  /// The next field as an integer. Throws when missing or not an integer in int64.
  std::int64_t integer(const char* what, std::size_t index = 0) {
    const char* p = fields_.start();
    if (p == nullptr) missing(what, index);
    std::int64_t v = 0;
    const char* stop = p;
    NumberStatus s = scan_integer(p, fields_.end(), v, stop);
    if (!fields_.ends_field(stop)) s = NumberStatus::malformed;
    if (s != NumberStatus::ok) bad_integer(what, index, fields_.field_from(p), s);
    fields_.resume(stop);
    return v;
  }

  /// The next field as an integer in [lo, hi]: throws when missing, malformed or outside.
  std::int64_t integer_in(const char* what, std::int64_t lo, std::int64_t hi) {
    const std::int64_t v = integer(what);
    if (v < lo || v > hi) out_of_range(what, v, lo, hi);
    return v;
  }

  /// A header count: the next field, non-negative, at most `limit`; `fallback` when the line has no
  /// more fields (Triangle's defaults for headers).
  std::int64_t count(const char* what, std::int64_t fallback, std::int64_t limit) {
    std::string_view f;
    if (!fields_.next(f)) return fallback;
    const std::int64_t v = to_integer(f, what, 0);
    if (v < 0) fail(std::string(what) + " is negative: " + quoted(f));
    if (v > limit) fail(std::string(what) + " " + quoted(f) + " exceeds the limit " + std::to_string(limit));
    return v;
  }

  /// The next field as text (it must be there). Throws when missing.
  std::string_view field(const char* what) {
    std::string_view f;
    if (!fields_.next(f)) missing(what, 0);
    return f;
  }

  std::size_t line() const noexcept { return line_; }
  const std::string& source() const noexcept { return source_; }
  const Item& item() const noexcept { return item_; }
  void set_item(Item item) noexcept { item_ = item; }

  [[noreturn]] void fail(const std::string& message) const;

 private:
  std::int64_t to_integer(std::string_view f, const char* what, std::size_t index) {
    std::int64_t v;
    const NumberStatus s = parse_integer(f, v);
    if (s != NumberStatus::ok) bad_integer(what, index, f, s);
    return v;
  }

  [[noreturn]] void missing(const char* what, std::size_t index) const;
  [[noreturn]] void bad_real(const char* what, std::size_t index, std::string_view f, NumberStatus s) const;
  [[noreturn]] void bad_integer(const char* what, std::size_t index, std::string_view f, NumberStatus s) const;
  [[noreturn]] void out_of_range(const char* what, std::int64_t v, std::int64_t lo, std::int64_t hi) const;

  Fields fields_;
  std::size_t line_;
  const std::string& source_;
  Item item_;
};

}  // namespace gq::io::detail
