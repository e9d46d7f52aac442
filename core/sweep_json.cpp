#include "sweep_json.h"

#include <cmath>
#include <string>

namespace sidestep::outputs {

namespace {

nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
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

nlohmann::json sweep_shard_json(const SweepSummary& s, const SweepSpec& spec, int k, int n) {
  nlohmann::json json = sweep_json(s);
  json["seed"] = spec.seed;
  if (n > 1) {
    json["shard"] = std::to_string(k) + "/" + std::to_string(n);
    json["runs_total"] = spec.runs;
  }
  return json;
}

}  // namespace sidestep::outputs
