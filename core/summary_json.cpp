#include "summary_json.h"

#include <cmath>

namespace sidestep::outputs {

nlohmann::json summary_json(const Summary& s) {
  nlohmann::json j;
  j["scenario"] = s.scenario;
  j["seed"] = s.seed;
  j["opinion"] = s.opinion;
  j["dt"] = s.dt;
  j["steps"] = s.steps;
  j["time"] = s.time;
  j["radius"] = s.radius;
  j["min_separation"] = std::isfinite(s.min_separation) ? nlohmann::json(s.min_separation)
                                                        : nlohmann::json(nullptr);
  j["safety_violations"] = s.safety_violations;
  j["separation_tolerance"] = s.separation_tolerance;
  j["infeasible_steps"] = s.infeasible_steps;
  j["separation_loss_pairs"] = s.lost_pairs.size();
  j["longest_blocking"] = s.longest_blocking;
  // Whose spell it is and when it began (null when nobody blocked): where to look, with
  // sidestep inspect --longest or the editor.
  const int who = longest_spell_aircraft(s);
  j["longest_blocking_aircraft"] = who >= 0 ? nlohmann::json(s.aircraft[static_cast<std::size_t>(who)].id)
                                            : nlohmann::json(nullptr);
  j["longest_blocking_start"] =
      who >= 0 ? nlohmann::json(*s.aircraft[static_cast<std::size_t>(who)].longest_blocking_start)
               : nlohmann::json(nullptr);
  j["aircraft"] = nlohmann::json::array();
  for (const AircraftSummary& a : s.aircraft) {
    j["aircraft"].push_back({
        {"id", a.id},
        {"name", a.name},
        {"arrived", a.arrived},
        {"flight_time", a.flight_time ? nlohmann::json(*a.flight_time) : nlohmann::json(nullptr)},
        {"path_length", a.path_length},
        {"straight_distance", a.straight_distance},
        {"time_cruising", a.time_cruising},
        {"time_avoiding", a.time_avoiding},
        {"time_blocking", a.time_blocking},
        {"final_opinion", a.final_opinion},
        {"longest_blocking", a.longest_blocking},
        {"longest_blocking_start", a.longest_blocking_start ? nlohmann::json(*a.longest_blocking_start)
                                                            : nlohmann::json(nullptr)},
    });
  }
  j["warnings"] = s.warnings;
  return j;
}

}  // namespace sidestep::outputs
