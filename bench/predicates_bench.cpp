// gq_bench_predicates: ns per call of gqmesh's four predicates on four input categories, side by
// side with the plain double determinant (the floor) and CGAL's Epick kernel, measured in the same
// run on the same pre-generated inputs; plus sign agreement with CGAL on every case, the fraction
// of calls that get past the inline filter, and the cost of the out-of-line stages on those calls.
//
//   gq_bench_predicates [--n N] [--reps R] [--budget B] [--seed S] [--no-breakdown] [--pred P] [--category C]
//                       [--impl gq|plain|cgal] [--wall]
//
// Each timed loop runs over N cases (default 2^16); the three implementations are timed in turn,
// at least R times (default 9) and until each has run for B seconds (default 0.1, at most 1000
// times; cells whose loops take over 10 B in all stop after 3), and the minimum is reported (the
// median is used for the noise column). Loops are timed in the thread's CPU time (so that time
// slices lost to other processes on a shared machine are not counted), or with --wall in
// std::chrono::steady_clock time.
// --pred orient2d|incircle|orient3d|insphere and --category SUBSTRING (e.g. "near", "exactly",
// "subnormal") restrict the run to the matching cells, and --impl gq|plain|cgal times only one
// implementation: for profiling with perf or callgrind.
// Output: markdown tables on stdout, then pass/fail against the targets. Exit status 1 if gqmesh and
// CGAL disagree on any case (one of them would have a bug), 0 otherwise.
#include <algorithm>
#include <chrono>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <memory>
#include <string>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <time.h>
#endif

#include "cases.hpp"
#include "kernels.hpp"

namespace gqbench {
namespace {

struct Options {
  std::size_t n = std::size_t{1} << 16;
  int reps = 9;
  double budget_s = 0.1;  // fast cells repeat until each implementation has run this long
  int max_reps = 1000;
  bool wall_clock = false;  // steady_clock instead of the thread's CPU time
  std::uint64_t seed = 20240601;
  bool breakdown = true;
  std::string pred, category;  // when set, only the matching cells run (for profiling)
  std::string impl;            // when set (gq, plain or cgal), only that implementation is timed
};

bool timed(const Options& o, const char* impl) { return o.impl.empty() || o.impl == impl; }

bool selected(const Options& o, const std::string& pred, const std::string& category) {
  return (o.pred.empty() || pred == o.pred) &&
         (o.category.empty() || category.find(o.category) != std::string::npos);
}

volatile std::int64_t g_sink = 0;

struct Timing {
  std::vector<double> ns;  // ns per call, one per repetition
  double min() const { return ns.empty() ? 0.0 : *std::min_element(ns.begin(), ns.end()); }
  double median() const {
    if (ns.empty()) return 0.0;
    std::vector<double> v = ns;
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  }
};

// The thread's CPU time where POSIX offers it: on a shared machine a loop that is preempted by
// another process would otherwise be charged the other process's time slices. steady_clock with
// --wall, or where there is no thread CPU clock.
bool g_wall_clock = false;

double now_ns() {
#if defined(CLOCK_THREAD_CPUTIME_ID)
  if (!g_wall_clock) {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e9 + static_cast<double>(ts.tv_nsec);
  }
#endif
  return std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

const char* clock_name() {
#if defined(CLOCK_THREAD_CPUTIME_ID)
  if (!g_wall_clock) return "thread CPU time (clock_gettime(CLOCK_THREAD_CPUTIME_ID))";
#endif
  return "wall time (std::chrono::steady_clock)";
}

template <class F>
double time_once(F&& f, std::size_t n) {
  const double t0 = now_ns();
  const std::int64_t s = f();
  const double t1 = now_ns();
  g_sink = g_sink + s;
  return (t1 - t0) / static_cast<double>(n);
}

struct Row {
  std::string pred, category;
  std::size_t n = 0;
  Timing gq, plain, cgal;
  bool have_cgal = false;
  std::size_t agree = 0, plain_wrong = 0, filter_fail = 0, to_gmp = 0;
  bool filter_consistent = true, checksums_ok = true;
  // The calls that fail the filter, timed on their own.
  double exact_ns = 0.0, cgal_fail_ns = 0.0;
};

void print_case(const CaseSet& s, std::size_t i) {
  const double* c = s[i];
  const int np = points_of(s.pred), d = dim_of(s.pred);
  std::printf("    %s(", name_of(s.pred));
  for (int p = 0; p < np; ++p) {
    std::printf("%s{", p == 0 ? "" : ", ");
    for (int k = 0; k < d; ++k) std::printf("%s%a", k == 0 ? "" : ", ", c[p * d + k]);
    std::printf("}");
  }
  std::printf(")");
}

Row measure(const CaseSet& s, const Options& opt) {
  Row row;
  row.pred = name_of(s.pred);
  row.category = s.name;
  row.n = s.size();
  const Pred p = s.pred;
  const std::size_t n = s.size();
  const double* d = s.data();

  std::unique_ptr<CgalCases> cgal = make_cgal_cases(p, d, n);
  row.have_cgal = cgal != nullptr;

  // Correctness and instrumentation (untimed).
  std::vector<std::int8_t> sg(n), sp(n), sc(n);
  signs_gq(p, d, n, sg.data());
  signs_plain(p, d, n, sp.data());
  if (cgal) cgal->signs(sc.data());
  std::vector<std::uint8_t> fails(n, 0);
  std::int64_t sum_gq = 0, sum_cgal = 0;
  int reported = 0;
  for (std::size_t i = 0; i < n; ++i) {
    sum_gq += sg[i];
    sum_cgal += sc[i];
    if (sp[i] != sg[i]) ++row.plain_wrong;
    const int f = filter_sign(p, s[i]);
    if (f == 0) {
      fails[i] = 1;
      ++row.filter_fail;
      if (goes_to_gmp(p, s[i])) ++row.to_gmp;
    } else if (f != sg[i]) {
      row.filter_consistent = false;
    }
    if (cgal) {
      if (sc[i] == sg[i]) {
        ++row.agree;
      } else if (reported++ < 5) {
        std::printf("DISAGREEMENT %s / %s case %zu: gq %d, CGAL %d (in gq's convention)\n", row.pred.c_str(),
                    row.category.c_str(), i, sg[i], sc[i]);
        print_case(s, i);
        std::printf("\n");
      }
    }
  }
  if (run_gq(p, d, n) != sum_gq) row.checksums_ok = false;
  if (cgal && cgal->run() != sum_cgal) row.checksums_ok = false;

  // Timing: the implementations in turn, at least opt.reps times and until each has run for
  // opt.budget_s (so that the minimum of the fast cells is taken over hundreds of short loops, which
  // filters out the interference of other processes).
  const double budget_ns = opt.budget_s * 1e9 / static_cast<double>(n);
  double spent_gq = 0.0, spent_plain = 0.0, spent_cgal = 0.0;
  for (int r = 0; r < opt.max_reps; ++r) {
    if (timed(opt, "gq")) spent_gq += row.gq.ns.emplace_back(time_once([&] { return run_gq(p, d, n); }, n));
    if (timed(opt, "plain"))
      spent_plain += row.plain.ns.emplace_back(time_once([&] { return run_plain(p, d, n); }, n));
    if (cgal && timed(opt, "cgal")) spent_cgal += row.cgal.ns.emplace_back(time_once([&] { return cgal->run(); }, n));
    const bool enough = (spent_gq >= budget_ns || !timed(opt, "gq")) &&
                        (spent_plain >= budget_ns || !timed(opt, "plain")) &&
                        (spent_cgal >= budget_ns || !cgal || !timed(opt, "cgal"));
    // Slow cells (seconds per loop) stop after 3 repetitions: each loop is long enough to average
    // out short disturbances, and the minimum of three guards against long ones.
    const double slow_ns = 10.0 * budget_ns;
    const bool slow = spent_gq >= slow_ns || spent_cgal >= slow_ns;
    if (r + 1 >= opt.reps && enough) break;
    if (r + 1 >= 3 && slow) break;
  }

  // The slow path on its own: the out-of-line stages on the cases that fail the filter, and CGAL on
  // the same cases.
  if (row.filter_fail > 0) {
    const CaseSet hard = subset(s, fails, "hard");
    std::unique_ptr<CgalCases> cgal_hard = make_cgal_cases(p, hard.data(), hard.size());
    Timing te, tc;
    const std::size_t done = std::max({row.gq.ns.size(), row.cgal.ns.size(), std::size_t{1}});
    const int hard_reps = static_cast<int>(std::min(done, static_cast<std::size_t>(opt.reps)));
    for (int r = 0; r < hard_reps; ++r) {
      if (timed(opt, "gq"))
        te.ns.push_back(time_once([&] { return run_gq_exact(p, hard.data(), hard.size()); }, hard.size()));
      if (cgal_hard && timed(opt, "cgal")) tc.ns.push_back(time_once([&] { return cgal_hard->run(); }, hard.size()));
    }
    row.exact_ns = te.min();
    row.cgal_fail_ns = tc.min();
  }
  return row;
}

double pct(std::size_t k, std::size_t n) { return n == 0 ? 0.0 : 100.0 * static_cast<double>(k) / static_cast<double>(n); }

// max over the implementations of median/min - 1, in percent: how noisy the cell was.
double noise(const Row& r) {
  double w = 0.0;
  for (const Timing* t : {&r.gq, &r.plain, &r.cgal})
    if (!t->ns.empty() && t->min() > 0.0) w = std::max(w, t->median() / t->min() - 1.0);
  return 100.0 * w;
}

// ns with three significant digits or more (2.34, 23.4, 234).
std::string ns_str(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, v < 10.0 ? "%.2f" : v < 100.0 ? "%.1f" : "%.0f", v);
  return buf;
}

void print_main_table(const std::vector<Row>& rows, const char* title) {
  std::printf("\n### %s\n\n", title);
  std::printf("| predicate | category | gq ns | plain ns | CGAL ns | gq/plain | gq/CGAL | agree gq=CGAL "
              "| plain wrong | filter fails | too wide: GMP | noise |\n");
  std::printf("|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n");
  for (const Row& r : rows) {
    const double g = r.gq.min(), pl = r.plain.min(), c = r.cgal.min();
    std::string cgal_ns = "n/a";
    char ratio_c[32] = "n/a", agree[48] = "n/a";
    if (r.have_cgal) {
      cgal_ns = ns_str(c);
      std::snprintf(ratio_c, sizeof ratio_c, "%.2f", g / c);
      std::snprintf(agree, sizeof agree, "%zu/%zu", r.agree, r.n);
    }
    std::printf("| %s | %s | %s | %s | %s | %.2f | %s | %s | %.2f%% | %.2f%% | %.2f%% | %.0f%% |\n",
                r.pred.c_str(), r.category.c_str(), ns_str(g).c_str(), ns_str(pl).c_str(), cgal_ns.c_str(),
                g / pl, ratio_c, agree,
                pct(r.plain_wrong, r.n), pct(r.filter_fail, r.n), pct(r.to_gmp, r.n), noise(r));
  }
}

void print_slow_table(const std::vector<Row>& rows) {
  std::printf("\n### Where the time goes: the calls that fail the inline filter\n\n");
  std::printf("| predicate | category | filter fails | gq out-of-line stages ns/call | CGAL ns/call (same cases) "
              "| out-of-line/CGAL | share of gq time out of line |\n");
  std::printf("|---|---|--:|--:|--:|--:|--:|\n");
  for (const Row& r : rows) {
    if (r.filter_fail == 0) continue;
    const double share = pct(r.filter_fail, r.n) / 100.0 * r.exact_ns / r.gq.min();
    std::string cg = "n/a";
    char ratio[32] = "n/a";
    if (r.have_cgal) {
      cg = ns_str(r.cgal_fail_ns);
      std::snprintf(ratio, sizeof ratio, "%.2f", r.exact_ns / r.cgal_fail_ns);
    }
    std::printf("| %s | %s | %.2f%% | %s | %s | %s | %.0f%% |\n", r.pred.c_str(), r.category.c_str(),
                pct(r.filter_fail, r.n), ns_str(r.exact_ns).c_str(), cg.c_str(), ratio,
                100.0 * std::min(share, 1.0));
  }
}

struct Verdicts {
  int pass = 0, fail = 0;
  void check(bool ok, const std::string& what) {
    std::printf("- %s %s\n", ok ? "PASS" : "FAIL", what.c_str());
    (ok ? pass : fail)++;
  }
};

std::string fmt(const char* f, double a, double b) {
  char buf[256];
  std::snprintf(buf, sizeof buf, f, a, b);
  return buf;
}

void print_verdicts(const std::vector<Row>& rows, bool have_cgal) {
  std::printf("\n### Targets\n\n");
  Verdicts v;
  for (const Row& r : rows) {
    const std::string cell = r.pred + " / " + r.category;
    const double g = r.gq.min(), c = r.cgal.min();
    if (!r.filter_consistent) v.check(false, cell + ": gq::*_filter certified a sign gq::* does not return");
    if (!r.checksums_ok) v.check(false, cell + ": timed checksum differs from the signs");
    if (r.category == name_of(Category::random) && r.pred == "orient2d")
      v.check(g <= 1.3 * r.plain.min(), cell + fmt(": gq/plain = %.2f (target <= 1.3)%.0s", g / r.plain.min(), 0));
    if (!have_cgal) continue;
    if (r.category == name_of(Category::mixed_exponents)) {
      v.check(r.agree == r.n, cell + fmt(": gq and CGAL agree on %.0f of %.0f cases",
                                         static_cast<double>(r.agree), static_cast<double>(r.n)));
      std::printf("- info %s: gq/CGAL = %.2f (beyond the issue's categories: no speed target)\n", cell.c_str(),
                  g / c);
      continue;
    }
    v.check(r.agree == r.n, cell + fmt(": gq and CGAL agree on %.0f of %.0f cases", static_cast<double>(r.agree),
                                       static_cast<double>(r.n)));
    v.check(g <= c, cell + fmt(": gq/CGAL = %.2f (target <= 1.0)%.0s", g / c, 0));
    const bool degenerate = r.category == name_of(Category::near_degenerate) ||
                            r.category == name_of(Category::exact_degenerate);
    if (degenerate && (r.pred == "incircle" || r.pred == "insphere"))
      v.check(g <= 0.5 * c, cell + fmt(": gq/CGAL = %.2f (target <= 0.5)%.0s", g / c, 0));
  }
  std::printf("\n%d passed, %d failed\n", v.pass, v.fail);
}

// Exactly degenerate input must fail the filter (the filter never certifies a zero).
bool instrumentation_ok() {
  const double line[6] = {0, 0, 1, 1, 2, 2};
  const double circle[8] = {1, 0, 0, 1, -1, 0, 0, -1};
  const double plane[12] = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0};
  const double sphere[15] = {1, 0, 0, 0, 1, 0, 0, 0, 1, -1, 0, 0, 0, -1, 0};
  return filter_sign(Pred::orient2d, line) == 0 && filter_sign(Pred::incircle, circle) == 0 &&
         filter_sign(Pred::orient3d, plane) == 0 && filter_sign(Pred::insphere, sphere) == 0;
}

int run(const Options& opt) {
  const char* cv = cgal_version();
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof date, "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  std::printf("## gqmesh predicate benchmark\n\n");
  std::printf("- date: %s\n- compiler: %s\n", date, __VERSION__);
#if defined(__FMA__)
  std::printf("- FMA instructions: enabled (-march with FMA)\n");
#else
  std::printf("- FMA instructions: not enabled (default x86-64 target)\n");
#endif
  std::printf("- CGAL: %s\n", cv ? cv : "not found (CGAL columns n/a)");
  std::printf("- clock: %s\n", clock_name());
  std::printf("- %zu cases per cell; each loop timed at least %d times and for at least %.2f s (at most %d "
              "times); minimum reported; noise = max over the implementations of median/min - 1\n",
              opt.n, opt.reps, opt.budget_s, opt.max_reps);

  if (!instrumentation_ok())
    std::printf("\n**WARNING: gq::*_filter certified a sign for degenerate input; the filter-fail "
                "columns are wrong.**\n");
  std::vector<Row> rows, breakdown;
  std::uint64_t seed = opt.seed;
  for (Pred p : all_preds)
    for (Category c : all_categories) {
      if (!selected(opt, name_of(p), name_of(c))) continue;
      std::fprintf(stderr, "%s / %s ...\n", name_of(p), name_of(c));
      rows.push_back(measure(make_cases(p, c, opt.n, seed++), opt));
    }
  if (opt.breakdown)
    for (Pred p : all_preds)
      for (Extreme e : all_extremes) {
        if (!selected(opt, name_of(p), name_of(e))) continue;
        std::fprintf(stderr, "%s / %s ...\n", name_of(p), name_of(e));
        breakdown.push_back(measure(make_extreme(p, e, opt.n / 4, seed++), opt));
      }

  print_main_table(rows, "ns per call (minimum over repetitions)");
  print_slow_table(rows);
  if (opt.breakdown) {
    print_main_table(breakdown, "Extreme scales and mixed exponents, by kind (N/4 cases each)");
    print_slow_table(breakdown);
  }
  print_verdicts(rows, cv != nullptr);

  bool agree = true;
  for (const auto* set : {&rows, &breakdown})
    for (const Row& r : *set) agree = agree && (!r.have_cgal || r.agree == r.n);
  return agree ? 0 : 1;
}

}  // namespace
}  // namespace gqbench

int main(int argc, char** argv) {
  gqbench::Options opt;
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    const bool has_value = i + 1 < argc;
    if (std::strcmp(a, "--n") == 0 && has_value) {
      opt.n = std::strtoull(argv[++i], nullptr, 0);
    } else if (std::strcmp(a, "--reps") == 0 && has_value) {
      opt.reps = std::max(1, std::atoi(argv[++i]));
    } else if (std::strcmp(a, "--budget") == 0 && has_value) {
      opt.budget_s = std::atof(argv[++i]);
    } else if (std::strcmp(a, "--seed") == 0 && has_value) {
      opt.seed = std::strtoull(argv[++i], nullptr, 0);
    } else if (std::strcmp(a, "--pred") == 0 && has_value) {
      opt.pred = argv[++i];
    } else if (std::strcmp(a, "--category") == 0 && has_value) {
      opt.category = argv[++i];
    } else if (std::strcmp(a, "--impl") == 0 && has_value) {
      opt.impl = argv[++i];
    } else if (std::strcmp(a, "--wall") == 0) {
      opt.wall_clock = true;
    } else if (std::strcmp(a, "--no-breakdown") == 0) {
      opt.breakdown = false;
    } else {
      std::fprintf(stderr, "usage: %s [--n N] [--reps R] [--budget SECONDS] [--seed S] [--no-breakdown] [--pred P] [--category C] "
                   "[--impl gq|plain|cgal] [--wall]\n",
                   argv[0]);
      return 2;
    }
  }
  if (opt.n < 4) opt.n = 4;
  gqbench::g_wall_clock = opt.wall_clock;
  return gqbench::run(opt);
}
