#include "bifurcation_json.h"

#include <cmath>

#include "core/opinion.h"
#include "core/scenario_io.h"

namespace sidestep::outputs {

OpinionParams bifurcation_params(const std::vector<std::string>& sets, std::string& error) {
  error.clear();
  Scenario s = default_scenario();
  s.aircraft = {{"A1", {0, 0}, {1, 0}, 0.0, {}, {}}, {"A2", {0, 5}, {1, 5}, 0.0, {}, {}}};
  for (const std::string& set : sets)
    if (set.rfind("opinion.", 0) != 0) {
      error = "--set " + set + ": only opinion.KEY=VALUE applies here";
      return s.opinion;
    }
  const ScenarioLoad load = parse_scenario(to_toml(s), "the defaults", sets);
  if (!load.ok()) {
    error = load.error;
    return s.opinion;
  }
  const OpinionParams& p = load.scenario.opinion;
  if (!(p.damping > 0) || !(p.self_weight + std::abs(p.other_weight) > 0))
    error = "--set: need damping > 0 and self_weight + |other_weight| > 0";
  return p;
}

nlohmann::json bifurcation_json(const OpinionParams& p, const BifurcationDiagram& d,
                                double u_low, double u_high) {
  nlohmann::json branches = nlohmann::json::array();
  for (const Branch& b : d.branches) {
    nlohmann::json points = nlohmann::json::array();
    for (const Equilibrium& e : b.points)
      points.push_back({{"u", e.u}, {"z1", e.z1}, {"z2", e.z2},
                        {"max_real_eigenvalue", e.max_real_eigenvalue}});
    branches.push_back({{"sign_z1", b.sign1}, {"sign_z2", b.sign2}, {"stable", b.stable},
                        {"points", points}});
  }
  return {{"critical_attention", d.critical_attention},
          {"critical_attention_closed_form", critical_attention(p)},
          {"first_branch_u", d.first_branch_u},
          {"damping", p.damping},
          {"self_weight", p.self_weight},
          {"other_weight", p.other_weight},
          {"bias", 0.0},
          {"u_range", {u_low, u_high}},
          {"branches", branches}};
}

}  // namespace sidestep::outputs
