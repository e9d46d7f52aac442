#include "summary_output.h"

#include <iostream>

#include "core/scenario_io.h"

namespace sidestep::app {

void print_summary(std::FILE* to, const Summary& s) {
  std::fprintf(to, "%s: %s, seed %llu, dt %g s, stopped at %.2f s\n", s.scenario.c_str(),
               s.opinion ? "opinion-guided filter" : "filter only", s.seed, s.dt, s.time);
  std::fprintf(to, "  %-10s %8s %9s %9s %9s %9s %9s %8s\n", "aircraft", "flight", "path",
               "straight", "cruising", "avoiding", "blocking", "opinion");
  for (const AircraftSummary& a : s.aircraft) {
    char flight[32];
    if (a.flight_time) std::snprintf(flight, sizeof flight, "%.2f s", *a.flight_time);
    else std::snprintf(flight, sizeof flight, "%s", "never");
    std::fprintf(to, "  %-10s %8s %7.2f m %7.2f m %7.2f s %7.2f s %7.2f s %8.3f\n",
                 a.name.c_str(), flight, a.path_length, a.straight_distance, a.time_cruising,
                 a.time_avoiding, a.time_blocking, a.final_opinion);
  }
  std::fprintf(to, "  min separation %.3f m (radius %g m), safety violations %lld\n",
               s.min_separation, s.radius, static_cast<long long>(s.safety_violations));
  std::size_t arrived = 0;
  for (const AircraftSummary& a : s.aircraft) arrived += a.arrived ? 1 : 0;
  std::fprintf(to, "  arrived %zu of %zu, longest blocking spell %.2f s, pairs that lost separation %zu, "
               "infeasible aircraft-steps %lld\n", arrived, s.aircraft.size(), s.longest_blocking,
               s.lost_pairs.size(), static_cast<long long>(s.infeasible_steps));
  if (const int who = longest_spell_aircraft(s); who >= 0) {  // where to look closer
    const AircraftSummary& a = s.aircraft[static_cast<std::size_t>(who)];
    std::fprintf(to, "  the longest spell: %s (aircraft %d) from %.2f s (sidestep inspect --longest)\n",
                 a.name.c_str(), a.id, a.longest_blocking_start.value_or(0.0));
  }
  if (arrived < s.aircraft.size())
    std::fprintf(to, "  NOT FINISHED: %zu aircraft still flying when sim.duration stopped the run at "
                 "%.2f s (a jam, or too short a duration)\n", s.aircraft.size() - arrived, s.time);
  for (const std::string& w : s.warnings) std::fprintf(to, "  warning: %s\n", w.c_str());
}

void print_comparison(std::FILE* to, const Summary& base, const Summary& with) {
  std::fprintf(to, "flight time saved by opinions:\n");
  for (std::size_t i = 0; i < base.aircraft.size() && i < with.aircraft.size(); ++i) {
    const AircraftSummary &a = base.aircraft[i], &b = with.aircraft[i];
    if (a.flight_time && b.flight_time)
      std::fprintf(to, "  %-10s %7.2f s -> %7.2f s  (%+.1f %%)\n", a.name.c_str(),
                   *a.flight_time, *b.flight_time,
                   100.0 * flight_time_saving(*a.flight_time, *b.flight_time));
    else
      std::fprintf(to, "  %-10s %s -> %s\n", a.name.c_str(),
                   a.flight_time ? "arrived" : "never arrived",
                   b.flight_time ? "arrived" : "never arrived");
  }
}

std::string write_json(const std::string& path, const nlohmann::json& j) {
  const std::string text = j.dump(2) + "\n";
  if (path == "-") {
    std::cout << text << std::flush;
    return "";
  }
  return write_file_atomically(path, text);
}

}  // namespace sidestep::app
