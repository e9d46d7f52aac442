#include "map_grid.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <optional>

#include "param_table.h"
#include "runs_at_once.h"

namespace sidestep {

namespace {

// The whole text as a finite double (strtod's syntax), or nothing.
std::optional<double> finite_number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (*end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

bool is_key_text(const std::string& key) {
  return !key.empty() && std::all_of(key.begin(), key.end(), [](unsigned char c) {
    return std::isalnum(c) || c == '_' || c == '.';
  });
}

}  // namespace

GridAxis parse_grid_axis(const std::string& text, std::string& error) {
  GridAxis a;
  error.clear();
  const std::size_t eq = text.find('=');
  const std::size_t c1 = text.find(':', eq == std::string::npos ? 0 : eq);
  const std::size_t c2 = c1 == std::string::npos ? c1 : text.find(':', c1 + 1);
  if (eq == std::string::npos || c2 == std::string::npos ||
      text.find(':', c2 + 1) != std::string::npos || !is_key_text(text.substr(0, eq))) {
    error = "'" + text + "': expected KEY=FROM:TO:COUNT, e.g. opinion.k1=0.5:4:8";
    return a;
  }
  a.key = text.substr(0, eq);
  const std::string from_text = text.substr(eq + 1, c1 - eq - 1);
  const std::string to_text = text.substr(c1 + 1, c2 - c1 - 1);
  const std::optional<double> from = finite_number(from_text), to = finite_number(to_text);
  const std::string count = text.substr(c2 + 1);  // owned: no pointer into a temporary
  long long n = 0;  // digits only; more than a long long holds fails like too many cells
  const auto [end, ec] = std::from_chars(count.data(), count.data() + count.size(), n);
  if (from_text.empty() || to_text.empty() || count.empty() ||
      end != count.data() + count.size() || count[0] == '-') {
    error = "'" + text + "': expected KEY=FROM:TO:COUNT, e.g. opinion.k1=0.5:4:8";
  } else if (!from || !to) {
    error = "'" + text + "': FROM and TO must be numbers";
  } else if (ec != std::errc{} || n < 2 || n > 1000) {
    error = "'" + text + "': COUNT must be 2 to 1000";
  } else if (*from == *to) {
    error = "'" + text + "': FROM and TO must differ";
  } else {
    a.from = *from, a.to = *to, a.count = static_cast<int>(n);
  }
  return a;
}

bool same_axis_key(const std::string& a, const std::string& b) {
  const auto pa = find_param(a), pb = find_param(b);
  return pa && pb ? pa->dotted() == pb->dotted() : a == b;
}

bool is_coordinate_key(const std::string& key) {
  const auto p = find_param(key);
  return p && p->component >= 0 && p->aircraft;
}

std::string set_coordinate(Scenario& s, const std::string& key, double value) {
  const auto p = find_param(key);
  if (!p || p->component < 0 || !p->aircraft) return key + ": not a coordinate key";
  if (*p->aircraft >= s.aircraft.size())
    return key + ": no such aircraft (the scenario has " + std::to_string(s.aircraft.size()) + ")";
  (*std::get<Vec2*>(p->param->field(s, *p->aircraft)))[static_cast<std::size_t>(p->component)] = value;
  return "";
}

std::vector<RunRecord> fly_all(const std::vector<Scenario>& cells, int threads) {
  std::vector<RunRecord> out(cells.size());
  run_at_once(cells.size(), threads, [&](std::size_t k) {
    out[k] = fly_both(cells[k], static_cast<std::int64_t>(k), cells[k].sim.seed);
  });
  return out;
}

}  // namespace sidestep
