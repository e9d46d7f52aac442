#include "crowd_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "printed.h"

namespace sidestep {

namespace {

constexpr double kSlack = 1e-9;  // s: a spell is a sum of dt (ten of 0.1 s fall short of 1 s)

bool bridged(const std::vector<CrowdRow>& rows) {
  return std::any_of(rows.begin(), rows.end(),
                     [](const CrowdRow& r) { return !std::isnan(r.merge_gap); });
}

}  // namespace

CrowdRow crowd_row(const std::string& case_name, const Scenario& s, const Summary& summary,
                   double wall) {
  CrowdRow r;
  r.case_name = case_name;
  r.opinion = summary.opinion;
  r.seed = s.sim.seed;
  r.aircraft = static_cast<int>(summary.aircraft.size());
  double last = 0.0, longest_straight = 0.0, ratio_sum = 0.0;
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

void add_bridged(CrowdRow& row, const BridgedSpells& spells, double dt) {
  row.merge_gap = static_cast<double>(spells.gap_steps) * dt;
  row.longest_blocking_bridged = 0.0, row.aircraft_blocking_1s_bridged = 0;
  for (double s : spells.longest) {
    row.longest_blocking_bridged = std::max(row.longest_blocking_bridged, s);
    row.aircraft_blocking_1s_bridged += s >= kLongSpell - kSlack ? 1 : 0;
  }
}

namespace {

bool several_seeds(const std::vector<CrowdRow>& rows) {
  return std::any_of(rows.begin(), rows.end(),
                     [&](const CrowdRow& r) { return r.seed != rows.front().seed; });
}

}  // namespace

std::string crowd_table_text(const std::vector<CrowdRow>& rows) {
  char line[512];
  std::string out;
  const bool seeds = several_seeds(rows), bridging = bridged(rows);
  std::snprintf(line, sizeof line, "%-11s %-8s %s%10s %9s %7s %8s %6s %8s %9s %6s %s%10s %8s %8s\n",
                "case", "model", seeds ? "    seed " : "", "arrived", "makespan", "mean", "loss st",
                "pairs", "closest", "blocking", ">= 1 s", bridging ? "  bridged >= 1 s " : "",
                "infeasible", "ns/ac-st", "wall s");
  out += line;
  for (const CrowdRow& r : rows) {
    const std::string arrived = std::to_string(r.arrived) + "/" + std::to_string(r.aircraft);
    char seed[32] = "";
    if (seeds) std::snprintf(seed, sizeof seed, "%8llu ", r.seed);
    char bridge[48] = "";  // the two bridged columns
    if (bridging) {
      const std::string count = r.aircraft_blocking_1s_bridged >= 0
                                    ? std::to_string(r.aircraft_blocking_1s_bridged) : "-";
      std::snprintf(bridge, sizeof bridge, "%9s %6s ",
                    printed("%.2f s", r.longest_blocking_bridged).c_str(), count.c_str());
    }
    std::snprintf(line, sizeof line,
                  "%-11s %-8s %s%10s %9s %7s %8lld %6lld %8s %9s %6d %s%10lld %8s %8s\n",
                  r.case_name.c_str(), r.opinion ? "opinions" : "filter", seed, arrived.c_str(),
                  printed("%.3fx", r.makespan_ratio).c_str(),
                  printed("%.3fx", r.mean_flight_ratio).c_str(),
                  static_cast<long long>(r.loss_steps), static_cast<long long>(r.loss_pairs),
                  printed("%.3f", r.closest).c_str(), printed("%.2f s", r.longest_blocking).c_str(),
                  r.aircraft_blocking_1s, bridge,
                  static_cast<long long>(r.infeasible), printed("%.0f", r.ns_per_aircraft_step).c_str(),
                  printed("%.1f", r.wall).c_str());
    out += line;
  }
  const auto shared = std::max_element(rows.begin(), rows.end(), [](const CrowdRow& a, const CrowdRow& b) {
    return a.runs_at_once < b.runs_at_once;
  });
  if (shared != rows.end() && shared->runs_at_once > 1)
    out += "(ns/ac-st and wall s measured with up to " + std::to_string(shared->runs_at_once) +
           " runs at once)\n";
  return out;
}

std::string crowd_seed_summary_text(const std::vector<CrowdRow>& rows) {
  if (!several_seeds(rows)) return "";
  struct Group {
    std::string case_name;
    bool opinion = true;
    std::vector<const CrowdRow*> runs;
  };
  std::vector<Group> groups;  // in the order of the rows
  for (const CrowdRow& r : rows) {
    auto g = std::find_if(groups.begin(), groups.end(), [&](const Group& x) {
      return x.case_name == r.case_name && x.opinion == r.opinion;
    });
    if (g == groups.end()) g = groups.insert(groups.end(), Group{r.case_name, r.opinion, {}});
    g->runs.push_back(&r);
  }
  // "lo-hi" of a value over the runs and its unit; a NaN (a run where someone never
  // arrived has no makespan) adds " and -".
  auto range = [](const Group& g, double CrowdRow::*field, const char* format, const char* unit) {
    double lo = kInf, hi = -kInf;
    bool undefined = false;
    for (const CrowdRow* r : g.runs) {
      const double v = r->*field;
      undefined |= std::isnan(v);
      if (!std::isnan(v)) lo = std::min(lo, v), hi = std::max(hi, v);
    }
    if (lo > hi) return std::string("-");
    const std::string out = printed(format, lo) + "-" + printed(format, hi) + unit;
    return undefined ? out + " and -" : out;
  };
  std::string out = "\nover the seeds, each case and model:\n";
  char line[512];
  for (const Group& g : groups) {
    int whole = 0, long_spells = 0, long_bridged = 0;
    std::int64_t most_loss = 0;
    double closest = kInf;
    const CrowdRow* longest = g.runs.front();
    for (const CrowdRow* r : g.runs) {
      whole += r->arrived == r->aircraft ? 1 : 0;
      long_spells += r->aircraft_blocking_1s > 0 ? 1 : 0;
      long_bridged += r->aircraft_blocking_1s_bridged > 0 ? 1 : 0;
      most_loss = std::max(most_loss, r->loss_steps);
      closest = std::min(closest, r->closest);
      if (r->longest_blocking > longest->longest_blocking) longest = r;
    }
    const int n = static_cast<int>(g.runs.size());
    std::snprintf(line, sizeof line,
                  "  %-11s %-8s %d runs: %d arrived whole, makespan %s, mean flight %s, loss steps "
                  "at most %lld, closest %s m, longest blocking %s (seed %llu), %d of %d with a "
                  "spell >= %g s\n",
                  g.case_name.c_str(), g.opinion ? "opinions" : "filter", n, whole,
                  range(g, &CrowdRow::makespan_ratio, "%.3f", "x").c_str(),
                  range(g, &CrowdRow::mean_flight_ratio, "%.3f", "x").c_str(),
                  static_cast<long long>(most_loss), printed("%.3f", closest).c_str(),
                  range(g, &CrowdRow::longest_blocking, "%.2f", " s").c_str(), longest->seed, long_spells,
                  n, kLongSpell);
    out += line;
    if (!std::isnan(g.runs.front()->merge_gap)) {
      std::snprintf(line, sizeof line,
                    "  %-11s %-8s bridged (breaks of at most %s): longest %s, %d of %d with a "
                    "spell >= %g s\n",
                    "", "", printed("%.2f s", g.runs.front()->merge_gap).c_str(),
                    range(g, &CrowdRow::longest_blocking_bridged, "%.2f", " s").c_str(),
                    long_bridged, n, kLongSpell);
      out += line;
    }
  }
  return out;
}

nlohmann::json crowd_rows_json(const std::vector<CrowdRow>& rows) {
  auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  nlohmann::json list = nlohmann::json::array();
  for (const CrowdRow& r : rows)
    list.push_back({{"name", r.case_name},
                    {"opinion", r.opinion},
                    {"seed", r.seed},
                    {"aircraft", r.aircraft},
                    {"arrived", r.arrived},
                    {"makespan_ratio", number(r.makespan_ratio)},
                    {"mean_flight_ratio", number(r.mean_flight_ratio)},
                    {"separation_losses", r.loss_steps},
                    {"separation_loss_pairs", r.loss_pairs},
                    {"min_separation", number(r.closest)},
                    {"longest_blocking", r.longest_blocking},
                    {"longest_blocking_aircraft", r.longest_blocking_aircraft >= 0
                                                      ? nlohmann::json(r.longest_blocking_aircraft)
                                                      : nlohmann::json(nullptr)},
                    {"longest_blocking_start", number(r.longest_blocking_start)},
                    {"aircraft_blocking_1s", r.aircraft_blocking_1s},
                    {"merge_gap", number(r.merge_gap)},
                    {"longest_blocking_bridged", number(r.longest_blocking_bridged)},
                    {"aircraft_blocking_1s_bridged", r.aircraft_blocking_1s_bridged >= 0
                                                         ? nlohmann::json(r.aircraft_blocking_1s_bridged)
                                                         : nlohmann::json(nullptr)},
                    {"infeasible_steps", r.infeasible},
                    {"time", r.time},
                    {"ns_per_aircraft_step", number(r.ns_per_aircraft_step)},
                    {"wall_seconds", r.wall},
                    {"runs_at_once", r.runs_at_once}});
  return {{"rows", list}};
}

}  // namespace sidestep
