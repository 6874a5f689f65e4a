// Uses one thing from each layer, so a missing header, library or dependency fails the build or run.
#include <gq/kernel/error.hpp>
#include <gq/mesher/version.hpp>
#include <gq/predicates.hpp>

#include <cstdio>
#include <cstring>

int main() {
  const double a[2] = {0.0, 0.0}, b[2] = {1.0, 0.0}, c[2] = {0.0, 1.0};
  // 0x1p-1074 scaled points: products underflow, the exact answer is still counterclockwise.
  const double ta[2] = {0.0, 0.0}, tb[2] = {0x1p-1074, 0.0}, tc[2] = {0.0, 0x1p-1074};
  if (gq::orient2d(a, b, c) != 1 || gq::orient2d(ta, tb, tc) != 1) {
    std::puts("wrong orientation");
    return 1;
  }
  try {
    throw gq::InputError("in.node", 3, "vertex 2", "not a number");
  } catch (const gq::Error& e) {
    if (std::strcmp(e.what(), "in.node:3: vertex 2: not a number") != 0) {
      std::printf("unexpected message: %s\n", e.what());
      return 1;
    }
  }
  std::printf("gqmesh %s ok\n", gq::version());
  return 0;
}
