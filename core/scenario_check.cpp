#include "scenario_check.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <sstream>
#include <unordered_map>
#include <utility>
#include <vector>

#include "param_table.h"

#include "grid.h"

namespace sidestep {

namespace {

// The first aircraft i (by id) whose start is closer than radius to an earlier one,
// and the earliest such j < i. A grid of radius-sized cells keeps it linear in N.
std::optional<std::pair<std::size_t, std::size_t>> first_close_starts(
    const std::vector<AircraftDef>& aircraft, double radius) {
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> cells;
  cells.reserve(aircraft.size());
  for (std::size_t i = 0; i < aircraft.size(); ++i) {
    const Vec2 a = aircraft[i].start;
    const long cx = grid_cell(a[0], radius), cy = grid_cell(a[1], radius);
    std::optional<std::size_t> earliest;
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) {
        const auto it = cells.find(grid_key(cx + dx, cy + dy));
        if (it == cells.end()) continue;
        for (std::size_t j : it->second) {
          const Vec2 b = aircraft[j].start;
          if (std::hypot(a[0] - b[0], a[1] - b[1]) < radius && (!earliest || j < *earliest))
            earliest = j;
        }
      }
    if (earliest) return std::make_pair(i, *earliest);
    cells[grid_key(cx, cy)].push_back(i);
  }
  return std::nullopt;
}

struct Rules {
  std::optional<ScenarioProblem> problem;

  void fail(const std::string& key, const std::string& what) {
    if (!problem) problem = ScenarioProblem{key, what};
  }
  // A number against p's rule: finite (or inf where the rule allows it) and above the
  // rule's bound; the bounded rules say what they got. The key is made only on failure.
  void number(const Param& p, std::size_t i, double v) {
    const Rule& rule = p.rule;
    if (rule.bound == Rule::Bound::none) {
      if (!std::isfinite(v) && !(rule.inf_ok && v == kInf)) fail(p.dotted(i), "must be a finite number");
      return;
    }
    const bool at_least = rule.bound == Rule::Bound::at_least;
    if (std::isnan(v) || (std::isinf(v) && !rule.inf_ok))
      fail(p.dotted(i), "must be a finite number" + got(v));
    else if (rule.high < kInf && (v < rule.low || v > rule.high))
      fail(p.dotted(i), "must be from " + text(rule.low) + " to " + text(rule.high) + got(v));
    else if (at_least ? v < rule.low : v <= rule.low)
      fail(p.dotted(i), (at_least ? "must be >= " : "must be > ") + text(rule.low) + got(v));
  }
  static std::string text(double v) {
    std::ostringstream out;
    out << v;
    return out.str();
  }
  static std::string got(double v) { return " (got " + text(v) + ")"; }
  // Every value of one section (aircraft i's for aircraft keys), then their relations.
  void section(const Scenario& s, Section section, std::size_t i = 0) {
    if (problem) return;  // the first problem is the one reported
    for (const Param& p : params_of(section)) {
      const ConstFieldRef field = p.const_field(s, i);
      if (const auto* v = std::get_if<const double*>(&field)) number(p, i, **v);
      if (const auto* v = std::get_if<const std::optional<double>*>(&field); v && **v)
        number(p, i, ***v);
      if (const auto* v = std::get_if<const Vec2*>(&field))
        for (double c : **v) number(p, i, c);
    }
    for (const Param& p : params_of(section)) {
      if (p.rule.greater_than.empty()) continue;
      const ConstFieldRef mine = p.const_field(s, i);
      const ConstFieldRef theirs = find_param(p.rule.greater_than)->param->const_field(s, i);
      if (!(*std::get<const double*>(mine) > *std::get<const double*>(theirs)))
        fail(p.dotted(i), "must be larger than " + std::string(p.rule.greater_than));
    }
    for (const Param& p : params_of(section)) {
      if (!p.rule.at_most_value) continue;
      const ConstFieldRef field = p.const_field(s, i);
      double value = 0.0;
      if (const auto* v = std::get_if<const double*>(&field)) value = **v;
      else if (const auto* o = std::get_if<const std::optional<double>*>(&field); o && **o) value = ***o;
      else continue;  // an absent optional value: the value it stands for is checked itself
      const double most = p.rule.at_most_value(s, i);
      if (value > most)
        fail(p.dotted(i), "must be at most " + std::string(p.rule.at_most_text) + " = " +
                              text(most) + got(value));
    }
  }
};

}  // namespace

std::optional<ScenarioProblem> find_parameter_problem(const Scenario& s) {
  Rules r;
  for (Section section : {Section::top, Section::sim, Section::model, Section::opinion})
    r.section(s, section);
  return r.problem;
}

std::optional<ScenarioProblem> find_problem(const Scenario& s) {
  if (auto problem = find_parameter_problem(s)) return problem;
  Rules r;
  if (s.aircraft.size() < 2)
    r.fail("aircraft", "a scenario needs at least two aircraft (found " +
                           std::to_string(s.aircraft.size()) + ")");
  const ModelParams& m = s.model;
  for (std::size_t i = 0; i < s.aircraft.size(); ++i) {
    const AircraftDef& a = s.aircraft[i];
    r.section(s, Section::aircraft, i);
    const double to_go = std::hypot(a.target[0] - a.start[0], a.target[1] - a.start[1]);
    if (to_go <= m.goal_tolerance)
      r.fail("aircraft." + std::to_string(i) + ".target",
             "must be farther than model.goal_tolerance from start");
  }
  // Two starts closer than r: the CBF would begin outside its safe set.
  if (!r.problem) {
    if (const auto clash = first_close_starts(s.aircraft, m.radius))
      r.fail("aircraft." + std::to_string(clash->first) + ".start",
             "starts closer than model.radius to aircraft " + std::to_string(clash->second));
  }
  return r.problem;
}

}  // namespace sidestep
