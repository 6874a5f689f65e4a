// write_test_points FILE N: writes a Triangle .node file of N points (N >= 64) for the command-line
// tests of big point sets: random points in the unit square, points of a 256 x 256 grid (cocircular
// and collinear quadruples), a collinear run along the bottom of the hull, exact duplicates of
// earlier points, one attribute per point, and a boundary marker that is 7 for every eleventh point
// (else 0). The same N gives the same file.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: write_test_points FILE N\n");
    return 2;
  }
  const long n = std::strtol(argv[2], nullptr, 10);
  if (n < 64) {
    std::fprintf(stderr, "write_test_points: N must be at least 64\n");
    return 2;
  }
  std::uint64_t state = 0x243f6a8885a308d3ull;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return state >> 11;
  };
  auto unit = [&] { return static_cast<double>(next()) * 0x1p-53; };
  std::vector<double> xs, ys;
  for (long i = 0; i < n; ++i) {
    double x = 0, y = 0;
    const std::uint64_t kind = i < 32 ? 3 : next() % 50;
    if (kind < 30) {
      x = unit();
      y = unit();
    } else if (kind < 45) {
      x = static_cast<double>(next() % 256) / 256;
      y = static_cast<double>(next() % 256) / 256;
    } else if (kind < 48 || i < 32) {
      x = static_cast<double>(i % 1024) / 1024;  // on the bottom edge of the hull
      y = -0.5;
    } else {
      const std::size_t j = next() % xs.size();
      x = xs[j];
      y = ys[j];
    }
    xs.push_back(x);
    ys.push_back(y);
  }
  std::FILE* f = std::fopen(argv[1], "w");
  if (f == nullptr) {
    std::perror(argv[1]);
    return 1;
  }
  std::fprintf(f, "# write_test_points %ld\n%ld 2 1 1\n", n, n);
  for (std::size_t i = 0; i < xs.size(); ++i)
    std::fprintf(f, "%zu %.17g %.17g %.17g %d\n", i + 1, xs[i], ys[i], 0.5 * static_cast<double>(i), i % 11 == 0 ? 7 : 0);
  return std::fclose(f) == 0 ? 0 : 1;
}
