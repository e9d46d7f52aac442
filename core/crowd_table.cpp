#include "crowd_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "printed.h"

namespace sidestep {

CrowdRow crowd_row(const std::string& case_name, const Scenario& s, const Summary& summary,
                   double wall) {
  CrowdRow r;
  r.case_name = case_name;
  r.opinion = summary.opinion;
  r.aircraft = static_cast<int>(summary.aircraft.size());
  double last = 0.0, longest_straight = 0.0, ratio_sum = 0.0;
  constexpr double kSlack = 1e-9;  // s: a spell is a sum of dt (ten of 0.1 s fall short of 1 s)
  for (std::size_t i = 0; i < summary.aircraft.size(); ++i) {
    const AircraftSummary& a = summary.aircraft[i];
    r.aircraft_blocking_1s += a.longest_blocking >= kLongSpell - kSlack ? 1 : 0;
    const double straight = a.straight_distance / aircraft_speed(s, i);  // s
    longest_straight = std::max(longest_straight, straight);
    if (!a.flight_time) continue;
    ++r.arrived;
    last = std::max(last, *a.flight_time);
    ratio_sum += *a.flight_time / straight;
  }
  const double nan = std::nan("");
  r.makespan_ratio = r.arrived == r.aircraft && longest_straight > 0.0 ? last / longest_straight : nan;
  r.mean_flight_ratio = r.arrived > 0 ? ratio_sum / r.arrived : nan;
  r.loss_steps = summary.safety_violations;
  r.loss_pairs = static_cast<std::int64_t>(summary.lost_pairs.size());
  r.closest = summary.min_separation;
  r.longest_blocking = summary.longest_blocking;
  r.longest_blocking_aircraft = longest_spell_aircraft(summary);
  r.longest_blocking_start =
      r.longest_blocking_aircraft >= 0
          ? *summary.aircraft[static_cast<std::size_t>(r.longest_blocking_aircraft)].longest_blocking_start
          : nan;
  r.infeasible = summary.infeasible_steps;
  r.time = summary.time;
  r.wall = wall;
  const double aircraft_steps = static_cast<double>(r.aircraft) * static_cast<double>(summary.steps);
  r.ns_per_aircraft_step = aircraft_steps > 0.0 ? wall * 1e9 / aircraft_steps : nan;
  return r;
}

std::string crowd_table_text(const std::vector<CrowdRow>& rows) {
  char line[512];
  std::string out;
  std::snprintf(line, sizeof line, "%-11s %-8s %10s %9s %7s %8s %6s %8s %9s %6s %10s %8s %8s\n",
                "case", "model", "arrived", "makespan", "mean", "loss st", "pairs", "closest",
                "blocking", ">= 1 s", "infeasible", "ns/ac-st", "wall s");
  out += line;
  for (const CrowdRow& r : rows) {
    const std::string arrived = std::to_string(r.arrived) + "/" + std::to_string(r.aircraft);
    std::snprintf(line, sizeof line, "%-11s %-8s %10s %9s %7s %8lld %6lld %8s %9s %6d %10lld %8s %8s\n",
                  r.case_name.c_str(), r.opinion ? "opinions" : "filter", arrived.c_str(),
                  printed("%.3fx", r.makespan_ratio).c_str(),
                  printed("%.3fx", r.mean_flight_ratio).c_str(),
                  static_cast<long long>(r.loss_steps), static_cast<long long>(r.loss_pairs),
                  printed("%.3f", r.closest).c_str(), printed("%.2f s", r.longest_blocking).c_str(),
                  r.aircraft_blocking_1s,
                  static_cast<long long>(r.infeasible), printed("%.0f", r.ns_per_aircraft_step).c_str(),
                  printed("%.1f", r.wall).c_str());
    out += line;
  }
  return out;
}

nlohmann::json crowd_rows_json(const std::vector<CrowdRow>& rows) {
  auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json list = nlohmann::json::array();
  for (const CrowdRow& r : rows)
    list.push_back({{"case", r.case_name},
                    {"opinion", r.opinion},
                    {"aircraft", r.aircraft},
                    {"arrived", r.arrived},
                    {"makespan_ratio", number(r.makespan_ratio)},
                    {"mean_flight_ratio", number(r.mean_flight_ratio)},
                    {"separation_loss_steps", r.loss_steps},
                    {"separation_loss_pairs", r.loss_pairs},
                    {"min_separation", number(r.closest)},
                    {"longest_blocking", r.longest_blocking},
                    {"longest_blocking_aircraft", r.longest_blocking_aircraft >= 0
                                                      ? nlohmann::json(r.longest_blocking_aircraft)
                                                      : nlohmann::json(nullptr)},
                    {"longest_blocking_start", number(r.longest_blocking_start)},
                    {"aircraft_blocking_1s", r.aircraft_blocking_1s},
                    {"infeasible_steps", r.infeasible},
                    {"time", r.time},
                    {"ns_per_aircraft_step", number(r.ns_per_aircraft_step)},
                    {"wall", r.wall}});
  return {{"rows", list}};
}

}  // namespace sidestep
