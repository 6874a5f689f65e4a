// The kernel's filtered-predicate wrapper against the bare predicate, and the kernel's stage
// counters per input category.
//
//   gq_bench_kernel [--n N] [--reps R]
//
// Part 1 times gq::orientation / gq::incircle on Point2 (filtered(): the predicates' filter, then
// their exact stages, counting which decided) against gq::orient2d / gq::incircle on the same doubles,
// on random input, both reading the same Point2 arrays, in thread CPU time, minimum of R repetitions.
// Target: at most 1.1x.
// Part 2 runs every kernel predicate once over each input category of bench/cases.hpp and prints
// how often each stage decided (the StageCounters of <gq/kernel/filtered.hpp>), as markdown.
#include <gq/kernel/predicates.hpp>
#include <gq/predicates.hpp>

#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "cases.hpp"

namespace {

double now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e9 + static_cast<double>(ts.tv_nsec);
}

template <class F>
double time_per_call(std::size_t n, int reps, F&& f, long& sink) {
  double best = 1e300;
  for (int r = 0; r < reps; ++r) {
    const double t0 = now_ns();
    long s = 0;
    for (std::size_t i = 0; i < n; ++i) s += f(i);
    const double t1 = now_ns();
    sink += s;
    best = std::min(best, (t1 - t0) / static_cast<double>(n));
  }
  return best;
}

std::vector<gq::Point2> as_points(const gqbench::CaseSet& s) {
  std::vector<gq::Point2> out(s.coords.size() / 2);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {s.coords[2 * i], s.coords[2 * i + 1]};
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 1u << 16;
  int reps = 25;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--n") == 0) n = static_cast<std::size_t>(std::atol(argv[i + 1]));
    if (std::strcmp(argv[i], "--reps") == 0) reps = std::atoi(argv[i + 1]);
  }
  long sink = 0;

  std::printf("## Filtered wrapper against the bare predicate (random input, %zu cases, min of %d)\n\n", n, reps);
  std::printf("| predicate | stage counting | bare ns | kernel wrapper ns | ratio |\n|---|---|--:|--:|--:|\n");
  for (const bool counting : {false, true}) {
  gq::set_stage_counting(counting);
  {
    const gqbench::CaseSet s = gqbench::make_cases(gqbench::Pred::orient2d, gqbench::Category::random, n, 1);
    const std::vector<gq::Point2> p = as_points(s);
    const double bare = time_per_call(n, reps, [&](std::size_t i) { return gq::orient2d(p[3 * i].data(), p[3 * i + 1].data(), p[3 * i + 2].data()); }, sink);
    const double wrapped = time_per_call(n, reps, [&](std::size_t i) { return gq::to_int(gq::orientation(p[3 * i], p[3 * i + 1], p[3 * i + 2])); }, sink);
    std::printf("| orient2d | %s | %.2f | %.2f | %.3f |\n", counting ? "on" : "off", bare, wrapped, wrapped / bare);
  }
  {
    const gqbench::CaseSet s = gqbench::make_cases(gqbench::Pred::incircle, gqbench::Category::random, n, 2);
    const std::vector<gq::Point2> p = as_points(s);
    const double bare = time_per_call(n, reps, [&](std::size_t i) { return gq::incircle(p[4 * i].data(), p[4 * i + 1].data(), p[4 * i + 2].data(), p[4 * i + 3].data()); }, sink);
    const double wrapped = time_per_call(n, reps, [&](std::size_t i) { return gq::to_int(gq::incircle(p[4 * i], p[4 * i + 1], p[4 * i + 2], p[4 * i + 3])); }, sink);
    std::printf("| incircle | %s | %.2f | %.2f | %.3f |\n", counting ? "on" : "off", bare, wrapped, wrapped / bare);
  }
  }
  gq::set_stage_counting(true);

  std::printf("\n## Stage counters: share of calls each stage decided, per input category (%zu cases)\n\n", n);
  std::printf("| predicate | category | calls | stage 1 | stage 2 | stage 3 |\n|---|---|--:|---|---|---|\n");
  const gqbench::Category cats[] = {gqbench::Category::random, gqbench::Category::near_degenerate,
                                    gqbench::Category::exact_degenerate, gqbench::Category::extreme};
  for (const gqbench::Category cat : cats) {
    const gqbench::CaseSet s3 = gqbench::make_cases(gqbench::Pred::orient2d, cat, n, 3);
    const gqbench::CaseSet s4 = gqbench::make_cases(gqbench::Pred::incircle, cat, n, 4);
    const std::vector<gq::Point2> p3 = as_points(s3), p4 = as_points(s4);
    gq::reset_stage_counters();
    for (std::size_t i = 0; i < s3.size(); ++i) {
      const gq::Point2 &a = p3[3 * i], &b = p3[3 * i + 1], &c = p3[3 * i + 2];
      sink += gq::to_int(gq::orientation(a, b, c)) + gq::to_int(gq::dot_sign(a, b, c)) +
              static_cast<long>(gq::smallest_angle_below({a, b, c}, gq::AngleBound(30.0)));
    }
    for (std::size_t i = 0; i < s4.size(); ++i) {
      const gq::Point2 &a = p4[4 * i], &b = p4[4 * i + 1], &c = p4[4 * i + 2], &d = p4[4 * i + 3];
      sink += gq::to_int(gq::incircle(a, b, c, d)) + gq::to_int(gq::compare_squared_distance(a, b, c, d));
    }
    for (const gq::StageCounters* c : gq::all_stage_counters()) {
      const std::uint64_t total = c->total();
      if (total == 0) continue;
      std::printf("| %s | %s | %llu |", c->name(), gqbench::name_of(cat), static_cast<unsigned long long>(total));
      for (int k = 0; k < 3; ++k) {
        if (k < c->stages()) {
          std::printf(" %s %.2f%% |", c->stage_name(k), 100.0 * static_cast<double>(c->decided(k)) / static_cast<double>(total));
        } else {
          std::printf(" |");
        }
      }
      std::printf("\n");
    }
  }
  std::fprintf(stderr, "(checksum %ld)\n", sink);
  return 0;
}
