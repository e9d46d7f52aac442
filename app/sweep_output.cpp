#include "sweep_output.h"

#include <chrono>
#include <cmath>
#include <future>
#include <sstream>
#include <unistd.h>


namespace sidestep::app {

namespace {

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

void draw_bar(std::int64_t done, std::int64_t total, const char* label) {
  constexpr int kWidth = 40;
  const int filled = total ? static_cast<int>(kWidth * done / total) : kWidth;
  std::fprintf(stderr, "\r%s [%s%s] %lld/%lld runs", label, std::string(filled, '#').c_str(),
               std::string(kWidth - filled, '.').c_str(), static_cast<long long>(done),
               static_cast<long long>(total));
  std::fflush(stderr);
}

}  // namespace

nlohmann::json sweep_json(const SweepSummary& s) {
  return {{"runs", s.runs},
          {"seed", s.seed},
          {"mean_saving", number_or_null(s.mean_saving)},
          {"median_saving", number_or_null(s.median_saving)},
          {"mean_saving_blocked_runs", number_or_null(s.mean_saving_blocked_runs)},
          {"savings_counted", s.savings_counted},
          {"blocked_after", kBlockedAfter},
          {"blocked_runs_filter_only", s.blocked_runs_filter_only},
          {"blocked_runs_with_opinion", s.blocked_runs_with_opinion},
          {"max_blocking_with_opinion", s.max_blocking_with_opinion},
          {"safety_violations", s.safety_violations},
          {"safety_violations_filter_only", s.safety_violations_filter_only},
          {"safety_violations_with_opinion", s.safety_violations_with_opinion},
          {"min_separation", number_or_null(s.min_separation)},
          {"min_separation_filter_only", number_or_null(s.min_separation_filter_only)},
          {"min_separation_with_opinion", number_or_null(s.min_separation_with_opinion)},
          {"unarrived_filter_only", s.unarrived_filter_only},
          {"unarrived_with_opinion", s.unarrived_with_opinion}};
}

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
                                               int threads, const char* label) {
  std::atomic<std::int64_t> done{0};
  if (!isatty(fileno(stderr))) return run_sweep(spec, block.first, block.last, threads, &done);
  const std::int64_t total = block.last - block.first;
  auto job = std::async(std::launch::async,
                        [&] { return run_sweep(spec, block.first, block.last, threads, &done); });
  while (job.wait_for(std::chrono::milliseconds(100)) != std::future_status::ready)
    draw_bar(done.load(), total, label);
  draw_bar(done.load(), total, label);
  std::fputc('\n', stderr);
  return job.get();
}

}  // namespace sidestep::app
