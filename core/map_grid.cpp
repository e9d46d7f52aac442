#include "map_grid.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <regex>
#include <thread>

namespace sidestep {

GridAxis parse_grid_axis(const std::string& text, std::string& error) {
  static const std::regex form(R"(([A-Za-z0-9_.]+)=([^:]+):([^:]+):([0-9]+))");
  std::smatch m;
  GridAxis a;
  error.clear();
  if (!std::regex_match(text, m, form)) {
    error = "'" + text + "': expected KEY=FROM:TO:COUNT, e.g. opinion.k1=0.5:4:8";
    return a;
  }
  a.key = m[1];
  char* end = nullptr;
  a.from = std::strtod(m[2].str().c_str(), &end);
  const bool from_ok = *end == '\0';
  a.to = std::strtod(m[3].str().c_str(), &end);
  const bool to_ok = *end == '\0';
  a.count = std::atoi(m[4].str().c_str());
  if (!from_ok || !to_ok || !std::isfinite(a.from) || !std::isfinite(a.to))
    error = "'" + text + "': FROM and TO must be numbers";
  else if (a.count < 2 || a.count > 1000)
    error = "'" + text + "': COUNT must be 2 to 1000";
  else if (a.from == a.to)
    error = "'" + text + "': FROM and TO must differ";
  return a;
}

namespace {

const std::regex& coordinate_form() {
  static const std::regex form(R"(aircraft\.([0-9]+)\.(start|target)_(x|y))");
  return form;
}

}  // namespace

bool is_coordinate_key(const std::string& key) {
  return std::regex_match(key, coordinate_form());
}

std::string set_coordinate(Scenario& s, const std::string& key, double value) {
  std::smatch m;
  if (!std::regex_match(key, m, coordinate_form())) return key + ": not a coordinate key";
  const std::size_t i = std::stoul(m[1]);
  if (i >= s.aircraft.size())
    return key + ": no such aircraft (the scenario has " + std::to_string(s.aircraft.size()) + ")";
  Vec2& p = m[2] == "start" ? s.aircraft[i].start : s.aircraft[i].target;
  p[m[3] == "x" ? 0 : 1] = value;
  return "";
}

std::vector<RunRecord> fly_all(const std::vector<Scenario>& cells, int threads) {
  std::vector<RunRecord> out(cells.size());
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < cells.size();)
      out[k] = fly_both(cells[k], static_cast<std::int64_t>(k), cells[k].sim.seed);
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < std::clamp<int>(threads, 1, static_cast<int>(cells.size())); ++i)
    pool.emplace_back(worker);
  worker();
  for (std::thread& t : pool) t.join();
  return out;
}

}  // namespace sidestep
