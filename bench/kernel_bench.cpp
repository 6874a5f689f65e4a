// The kernel's filtered-predicate wrapper against the bare predicate (gq_bench_kernel), and the
// kernel's stage counters per input category (gq_bench_stage_counters). One source, built twice:
// gq_bench_kernel links the kernel as installed (GQ_STAGE_COUNTERS off unless configured on), and
// gq_bench_stage_counters links gq::kernel_counted, the copy with every stage counted.
//
//   gq_bench_kernel [--n N] [--reps R]
//   gq_bench_stage_counters [--n N]
//
// gq_bench_kernel times gq::orientation / gq::incircle on Point2 (filtered_value(): the predicates'
// filter, then their exact stages) against gq::orient2d / gq::incircle on the same doubles, on random
// input, both reading the same Point2 arrays, in thread CPU time. The two loops alternate, R times
// each, and each reports its minimum: a VM's slow periods then hit both alike. Target: at most 1.1x.
// gq_bench_stage_counters runs every kernel predicate once over each input category of
// bench/cases.hpp and prints how often each stage decided (the StageCounters of
// <gq/kernel/filtered.hpp>), as markdown.
#include <gq/kernel/predicates.hpp>
#include <gq/predicates.hpp>

#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "cases.hpp"

namespace {

#if !GQ_BENCH_STAGE_COUNTERS
double now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) * 1e9 + static_cast<double>(ts.tv_nsec);
}

template <class F>
double time_once(std::size_t n, F&& f, long& sink) {
  const double t0 = now_ns();
  long s = 0;
  for (std::size_t i = 0; i < n; ++i) s += f(i);
  const double t1 = now_ns();
  sink += s;
  return (t1 - t0) / static_cast<double>(n);
}

// Minimum ns per call of each of two loops, run alternately reps times each.
template <class F, class G>
std::pair<double, double> time_pair(std::size_t n, int reps, F&& f, G&& g, long& sink) {
  double best_f = 1e300, best_g = 1e300;
  for (int r = 0; r < reps; ++r) {
    best_f = std::min(best_f, time_once(n, f, sink));
    best_g = std::min(best_g, time_once(n, g, sink));
  }
  return {best_f, best_g};
}

#endif

std::vector<gq::Point2> as_points(const gqbench::CaseSet& s) {
  std::vector<gq::Point2> out(s.coords.size() / 2);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {s.coords[2 * i], s.coords[2 * i + 1]};
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t n = 1u << 16;
  int reps = 200;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--n") == 0) n = static_cast<std::size_t>(std::atol(argv[i + 1]));
    if (std::strcmp(argv[i], "--reps") == 0) reps = std::atoi(argv[i + 1]);
  }
  long sink = 0;

#if !GQ_BENCH_STAGE_COUNTERS
  std::printf("## Filtered wrapper against the bare predicate (random input, %zu cases, min of %d alternating runs; "
              "first-stage counting %s)\n\n",
              n, reps, GQ_STAGE_COUNTERS ? "compiled in and on" : "compiled out (GQ_STAGE_COUNTERS=OFF)");
  gq::set_stage_counting(true);  // the out-of-line stages count; random input rarely reaches them
  std::printf("| predicate | bare ns | kernel wrapper ns | ratio |\n|---|--:|--:|--:|\n");
  {
    const gqbench::CaseSet s = gqbench::make_cases(gqbench::Pred::orient2d, gqbench::Category::random, n, 1);
    const std::vector<gq::Point2> p = as_points(s);
    const auto [bare, wrapped] = time_pair(
        n, reps, [&](std::size_t i) { return gq::orient2d(p[3 * i].data(), p[3 * i + 1].data(), p[3 * i + 2].data()); },
        [&](std::size_t i) { return gq::to_int(gq::orientation(p[3 * i], p[3 * i + 1], p[3 * i + 2])); }, sink);
    std::printf("| orient2d | %.2f | %.2f | %.3f |\n", bare, wrapped, wrapped / bare);
  }
  {
    const gqbench::CaseSet s = gqbench::make_cases(gqbench::Pred::incircle, gqbench::Category::random, n, 2);
    const std::vector<gq::Point2> p = as_points(s);
    const auto [bare, wrapped] = time_pair(
        n, reps,
        [&](std::size_t i) { return gq::incircle(p[4 * i].data(), p[4 * i + 1].data(), p[4 * i + 2].data(), p[4 * i + 3].data()); },
        [&](std::size_t i) { return gq::to_int(gq::incircle(p[4 * i], p[4 * i + 1], p[4 * i + 2], p[4 * i + 3])); }, sink);
    std::printf("| incircle | %.2f | %.2f | %.3f |\n", bare, wrapped, wrapped / bare);
  }
#else
  static_assert(GQ_STAGE_COUNTERS, "gq_bench_stage_counters must link gq::kernel_counted");
  (void)reps;
  gq::set_stage_counting(true);
  std::printf("## Stage counters: share of calls each stage decided, per input category (%zu cases)\n\n", n);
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
#endif
  std::fprintf(stderr, "(checksum %ld)\n", sink);
  return 0;
}
