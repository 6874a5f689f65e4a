// The filtered-predicate pattern, written once.
//
// A filtered predicate is a list of stages, cheapest first. Each stage but the last returns an
// UncertainSign; the first certain answer wins. The last stage is exact (exact rationals, or the
// exact predicates of <gq/predicates.hpp>) and returns a Sign. Every predicate owns a StageCounters
// that records which stage decided each call, so bench/ can print how often the filters fail:
//
//   static StageCounters counters("dot_sign", {"double filter", "rational"});
//   return filtered(counters, [&] { return double_filter(...); }, [&] { return exact(...); });
//
// Counting is off at start and costs a predictable branch then; set_stage_counting(true) turns it
// on. A count is a relaxed load and store (no locked instruction), so under concurrent calls from
// several threads some counts can be lost, never corrupted.
//
// One exception, for speed: the four predicates backed by <gq/predicates.hpp> (orientation and
// incircle on Point2, orientation and insphere on Point3) take 2 to 15 ns when their inline filter
// decides, and even the branch on the switch costs up to 10% of orient2d there. Their first stage is
// therefore counted only in a kernel built with the CMake option GQ_STAGE_COUNTERS=ON
// (gq/kernel/build_config.hpp says how this copy was built); otherwise their StageCounters report
// first_stage_counted() == false and count only the calls that reach the exact stages.
#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <initializer_list>
#include <utility>
#include <vector>

#include <gq/kernel/build_config.hpp>
#include <gq/kernel/interval.hpp>
#include <gq/predicates.hpp>

namespace gq {

/// How often each stage of one filtered predicate decided. Objects register themselves on
/// construction; all_stage_counters() lists them. Pre: at most max_stages stage names.
namespace detail {
extern std::atomic<bool> stage_counting;
}

/// Turns the counting of every StageCounters on or off (off at start). Thread-safe.
void set_stage_counting(bool on) noexcept;
/// Whether counting is on.
inline bool stage_counting() noexcept { return detail::stage_counting.load(std::memory_order_relaxed); }

class StageCounters {
 public:
  static constexpr int max_stages = 4;

  /// Whether stage 0 is an inline filter counted only with GQ_STAGE_COUNTERS (see above).
  enum class FirstStage { counted, inline_filter };

  StageCounters(const char* name, std::initializer_list<const char*> stage_names,
                FirstStage first = FirstStage::counted) noexcept;
  StageCounters(const StageCounters&) = delete;
  StageCounters& operator=(const StageCounters&) = delete;

  void count(int stage) noexcept {
    if (!stage_counting()) return;
    auto& c = decided_[static_cast<std::size_t>(stage)];
    c.store(c.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  }
  std::uint64_t decided(int stage) const noexcept {
    return decided_[static_cast<std::size_t>(stage)].load(std::memory_order_relaxed);
  }
  /// Whether decided(0) counts anything: false for an inline first stage in a kernel built without
  /// GQ_STAGE_COUNTERS. total() is then the number of calls that reached the later stages.
  bool first_stage_counted() const noexcept { return first_counted_; }
  std::uint64_t total() const noexcept;
  void reset() noexcept;
  const char* name() const noexcept { return name_; }
  int stages() const noexcept { return stages_; }
  const char* stage_name(int stage) const noexcept { return stage_names_[static_cast<std::size_t>(stage)]; }

 private:
  const char* name_;
  int stages_ = 0;
  bool first_counted_ = true;
  std::array<const char*, max_stages> stage_names_{};
  std::array<std::atomic<std::uint64_t>, max_stages> decided_{};
};

/// Every StageCounters constructed so far, in construction order.
std::vector<StageCounters*> all_stage_counters();

/// Resets every registered counter to zero.
void reset_stage_counters() noexcept;

namespace detail {
template <int I, class Stage, class... Rest>
Sign run_stages(StageCounters& counters, Stage&& stage, Rest&&... rest) {
  if constexpr (sizeof...(Rest) == 0) {
    const Sign s = std::forward<Stage>(stage)();
    counters.count(I);
    return s;
  } else {
    const UncertainSign s = std::forward<Stage>(stage)();
    if (s != UncertainSign::uncertain) {
      counters.count(I);
      return static_cast<Sign>(static_cast<int>(s));
    }
    return run_stages<I + 1>(counters, std::forward<Rest>(rest)...);
  }
}
}  // namespace detail

/// Runs the stages in order until one is certain; the last must return Sign (exact).
template <class... Stages>
Sign filtered(StageCounters& counters, Stages&&... stages) {
  static_assert(sizeof...(Stages) >= 1 && sizeof...(Stages) <= StageCounters::max_stages);
  return detail::run_stages<0>(counters, std::forward<Stages>(stages)...);
}

/// The same pattern when the first stage is one of the inline filters of <gq/predicates.hpp>, given
/// by its value (det and error bound): its sign when |det| > bound, else exact(det, bound). Written
/// out rather than through filtered() so that the fast path is exactly the bare predicate's (the
/// generic mapping through UncertainSign cost 15% of orient2d on random input); the fast path is
/// counted only when GQ_STAGE_COUNTERS is on (the counters' FirstStage::inline_filter).
template <class Exact>
Sign filtered_value(StageCounters& counters, const gq::detail::FilterValue& value, Exact&& exact) {
  if (value.decided()) [[likely]] {
#if GQ_STAGE_COUNTERS
    counters.count(0);
#endif
    return value.det > 0.0 ? Sign::positive : Sign::negative;
  }
  const Sign s = std::forward<Exact>(exact)(value.det, value.bound);
  counters.count(1);
  return s;
}

/// The UncertainSign of a double filter: the sign of value when |value| > bound, else uncertain.
/// (NaN compares false, so it is uncertain.)
inline UncertainSign sign_beyond(double value, double bound) noexcept {
  if (value > bound) return UncertainSign::positive;
  if (-value > bound) return UncertainSign::negative;
  return UncertainSign::uncertain;
}

}  // namespace gq
