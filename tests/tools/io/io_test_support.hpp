// Helpers of the io suites: checking a thrown gq::InputError field by field, a scratch directory,
// and exact comparison of doubles (bit patterns, so -0.0 differs from 0.0).
#pragma once

#include <boost/test/unit_test.hpp>

#include <gq/io/mesh_data.hpp>
#include <gq/kernel/error.hpp>

#include <array>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include <test_rng.hpp>

// Printers for failure messages.
namespace gq::io {
inline std::ostream& operator<<(std::ostream& out, const IndexedEdge& e) {
  return out << "{" << e.a << ", " << e.b << ", marker " << e.marker << "}";
}
inline std::ostream& operator<<(std::ostream& out, const Region& r) {
  return out << "{(" << r.point.x << ", " << r.point.y << "), " << r.attribute << ", " << r.max_area << "}";
}
}  // namespace gq::io

template <class T, std::size_t N>
struct boost::test_tools::tt_detail::print_log_value<std::array<T, N>> {
  void operator()(std::ostream& out, const std::array<T, N>& a) {
    out << "{";
    for (std::size_t i = 0; i < N; ++i) out << (i == 0 ? "" : ", ") << a[i];
    out << "}";
  }
};

namespace gq::io::test {

// Doubles that are hard to print and read back: signed zeros, subnormals, extremes, decimals that
// are not binary fractions, large integers, and random bit patterns.
inline std::vector<double> awkward_doubles(std::size_t random_count) {
  std::vector<double> v = {0.0,
                           -0.0,
                           std::numeric_limits<double>::denorm_min(),
                           -std::numeric_limits<double>::denorm_min(),
                           std::numeric_limits<double>::min(),
                           std::numeric_limits<double>::max(),
                           -std::numeric_limits<double>::max(),
                           0.1,
                           1.0 / 3.0,
                           1e22,
                           1e23,
                           123456789012345680.0,
                           9007199254740993.0,
                           0x1.fffffffffffffp-1,
                           -2.5e-310};
  gq::test::Rng rng(20261213);
  while (v.size() < 15 + random_count) {
    const auto high = static_cast<std::uint64_t>(rng.integer(0, 0xffffffff));
    const std::uint64_t u = high << 32 | static_cast<std::uint64_t>(rng.integer(0, 0xffffffff));
    double x;
    std::memcpy(&x, &u, sizeof x);
    if (std::isfinite(x)) v.push_back(x);
  }
  return v;
}


/// Runs f, which must throw gq::InputError with this line and item and a message (what()) that
/// contains `message_part`.
template <class F>
void expect_input_error(F&& f, std::size_t line, const std::string& item, const std::string& message_part) {
  try {
    f();
    BOOST_ERROR("no gq::InputError thrown (expected line " << line << ", item '" << item << "')");
  } catch (const InputError& e) {
    BOOST_TEST_INFO("what(): " << e.what());
    BOOST_TEST(e.line() == line);
    BOOST_TEST_INFO("what(): " << e.what());
    BOOST_TEST(e.item() == item);
    BOOST_TEST_INFO("what(): " << e.what() << "; expected to contain: " << message_part);
    BOOST_TEST(std::string(e.what()).find(message_part) != std::string::npos);
  }
}

inline std::uint64_t bits(double x) {
  std::uint64_t u;
  std::memcpy(&u, &x, sizeof u);
  return u;
}

inline bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (bits(a[i]) != bits(b[i])) return false;
  return true;
}

inline bool same_bits(const std::vector<Point2>& a, const std::vector<Point2>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (bits(a[i].x) != bits(b[i].x) || bits(a[i].y) != bits(b[i].y)) return false;
  return true;
}

/// A fresh directory under the system's temporary directory, removed with everything in it at the
/// end of the scope.
class ScratchDir {
 public:
  ScratchDir();
  ~ScratchDir();
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  /// The names of the entries in the directory, sorted.
  std::vector<std::string> entries() const;
  void write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

/// The file's content (test helper; not the library's reader).
std::string slurp(const std::string& path);

}  // namespace gq::io::test
