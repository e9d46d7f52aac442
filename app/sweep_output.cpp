#include "sweep_output.h"

#include <chrono>
#include <cmath>
#include <future>
#include <sstream>


namespace sidestep::app {

void print_sweep_summary(std::FILE* to, const SweepSummary& s) {
  std::fprintf(to, "sweep of %lld runs (seed %llu), each flown filter-only and with opinions\n",
               static_cast<long long>(s.runs), s.seed);
  std::fprintf(to, "  flight time saved per aircraft: mean %.1f %%, median %.1f %% (%lld counted)\n",
               100.0 * s.mean_saving, 100.0 * s.median_saving,
               static_cast<long long>(s.savings_counted));
  std::fprintf(to, "  mean saving in runs that block filter-only: %.1f %%\n",
               100.0 * s.mean_saving_blocked_runs);
  std::fprintf(to, "  blocked runs (>= %.0f s blocking): filter only %lld, with opinions %lld\n",
               kBlockedAfter, static_cast<long long>(s.blocked_runs_filter_only),
               static_cast<long long>(s.blocked_runs_with_opinion));
  std::fprintf(to, "  runs with separation lost: %lld (filter only %lld, opinions %lld)\n",
               static_cast<long long>(s.safety_violations),
               static_cast<long long>(s.safety_violations_filter_only),
               static_cast<long long>(s.safety_violations_with_opinion));
  std::fprintf(to, "  min separation: filter only %.3f m, opinions %.3f m\n",
               s.min_separation_filter_only, s.min_separation_with_opinion);
  if (s.unarrived_filter_only || s.unarrived_with_opinion)
    std::fprintf(to, "  aircraft that never arrived: filter only %lld, opinions %lld\n",
                 static_cast<long long>(s.unarrived_filter_only),
                 static_cast<long long>(s.unarrived_with_opinion));
}

std::vector<RunRecord> run_sweep_with_progress(const SweepSpec& spec, RunBlock block,
                                               int threads, const char* label, ProgressStyle style) {
  std::atomic<std::int64_t> done{0};
  if (style == ProgressStyle::off) return run_sweep(spec, block.first, block.last, threads, &done);
  const std::int64_t total = block.last - block.first;
  ProgressBar bar(std::string(label) + " runs", static_cast<long>(total), style);
  auto job = std::async(std::launch::async,
                        [&] { return run_sweep(spec, block.first, block.last, threads, &done); });
  while (job.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready)
    bar.update(static_cast<long>(done.load()));
  bar.update(static_cast<long>(done.load()));
  return job.get();
}

}  // namespace sidestep::app
