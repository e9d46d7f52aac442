// The [sweep] table of a sweep spec; the rest of the file goes to parse_scenario.
#include "sweep_spec.h"

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "param_io.h"
#include "scenario_check.h"
#include "scenario_io.h"
#include "toml_bounds.h"

namespace sidestep {

namespace {

struct SpecError {
  std::string message;
};

class SweepReader {
 public:
  explicit SweepReader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const toml::source_region& src, const std::string& key,
                         const std::string& what) const {
    std::ostringstream out;
    const std::string path = src.path ? *src.path : source_;
    out << path;
    if (src.begin.line > 0 && path.rfind("--set ", 0) != 0) out << ":" << src.begin.line;
    out << ": " << key << ": " << what;
    throw SpecError{out.str()};
  }

  void only_keys(const toml::table& t, const std::string& prefix,
                 const std::set<std::string>& allowed) const {
    for (auto&& [k, v] : t) {
      (void)v;
      if (allowed.count(std::string(k.str()))) continue;
      std::string list;
      for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(k.source(), prefix + std::string(k.str()),
           "unknown key (expected one of: " + list + ")");
    }
  }

  // An integer >= min, or nullopt when the key is absent.
  std::optional<std::int64_t> integer(const toml::table& t, const std::string& prefix,
                                      const std::string& key, std::int64_t min) const {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    if (!n->is_integer() || n->value<std::int64_t>().value() < min)
      fail(n->source(), prefix + key, "expected an integer >= " + std::to_string(min));
    return n->value<std::int64_t>().value();
  }

  std::optional<UniformRange> range(const toml::table& t, const std::string& prefix,
                                    const std::string& key) const {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    const toml::array* a = n->as_array();
    if (!a || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number())
      fail(n->source(), prefix + key, "expected [low, high] in m");
    const UniformRange r{number_of((*a)[0]), number_of((*a)[1])};
    if (!std::isfinite(r.low) || !std::isfinite(r.high) || r.low > r.high)
      fail(n->source(), prefix + key, "expected finite [low, high] with low <= high");
    if (std::abs(r.low) > kMaxCoordinate || std::abs(r.high) > kMaxCoordinate)
      fail(n->source(), prefix + key, kCoordinateRule);
    return r;
  }

 private:
  std::string source_;
};

AircraftDraw read_draw(const SweepReader& r, const toml::node& node, std::size_t index,
                       std::size_t aircraft_count) {
  const std::string key = "sweep.aircraft." + std::to_string(index), p = key + ".";
  const toml::table* t = node.as_table();
  if (!t) r.fail(node.source(), key, "expected a table [[sweep.aircraft]]");
  r.only_keys(*t, p, {"id", "start_x", "start_y", "target_x", "target_y"});
  const auto id = r.integer(*t, p, "id", 0);
  if (!id) r.fail(t->source(), p + "id", "missing required key (0-based aircraft index)");
  if (*id >= static_cast<std::int64_t>(aircraft_count))
    r.fail(t->get("id")->source(), p + "id",
           "no such aircraft (the file has " + std::to_string(aircraft_count) + ")");
  AircraftDraw d;
  d.id = static_cast<int>(*id);
  d.start_x = r.range(*t, p, "start_x");
  d.start_y = r.range(*t, p, "start_y");
  d.target_x = r.range(*t, p, "target_x");
  d.target_y = r.range(*t, p, "target_y");
  return d;
}

void read_sweep_table(const SweepReader& r, const toml::table& root, SweepSpec& spec) {
  const toml::node* n = root.get("sweep");
  if (!n) r.fail(root.source(), "sweep", "missing [sweep] table (how runs draw encounters)");
  const toml::table* t = n->as_table();
  if (!t) r.fail(n->source(), "sweep", "expected a table [sweep]");
  r.only_keys(*t, "sweep.", {"seed", "runs", "aircraft"});
  if (const auto seed = r.integer(*t, "sweep.", "seed", 0))
    spec.seed = static_cast<unsigned long long>(*seed);
  if (const auto runs = r.integer(*t, "sweep.", "runs", 1)) spec.runs = *runs;
  const toml::node* list = t->get("aircraft");
  if (!list) return;
  const toml::array* a = list->as_array();
  if (!a) r.fail(list->source(), "sweep.aircraft", "expected [[sweep.aircraft]] tables");
  std::set<int> seen;
  for (std::size_t i = 0; i < a->size(); ++i) {
    AircraftDraw d = read_draw(r, (*a)[i], i, spec.base.aircraft.size());
    if (!seen.insert(d.id).second)
      r.fail((*a)[i].source(), "sweep.aircraft." + std::to_string(i) + ".id",
             "aircraft " + std::to_string(d.id) + " is drawn twice");
    spec.draws.push_back(d);
  }
}

// --set sweep.KEY=VALUE: VALUE read as TOML into [sweep], where the [sweep] reader
// checks it like the file's own and names the option in its errors.
void apply_sweep_override(toml::table& root, const std::string& text) {
  const std::string origin = "--set " + text;
  const std::size_t eq = text.find('=');
  const std::string key = eq == std::string::npos ? "" : text.substr(6, eq - 6);
  if (key.empty() || key.find('.') != std::string::npos)
    throw SpecError{origin + ": expected sweep.KEY=VALUE (KEY: seed or runs)"};
  const std::string value = text.substr(eq + 1);
  if (const std::string problem = toml_bound_problem("v = " + value, origin); !problem.empty())
    throw SpecError{problem};
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value, origin);
  } catch (const toml::parse_error&) {
    throw SpecError{origin + ": the value is not a TOML value"};
  }
  toml::node& v = *parsed.get("v");
  const toml::key named(key, toml::source_region{v.source()});
  if (!root.get("sweep")) root.insert_or_assign(toml::key("sweep", v.source()), toml::table{});
  toml::table* sweep = root.get("sweep")->as_table();
  if (!sweep) throw SpecError{origin + ": sweep: is not a table"};
  sweep->insert_or_assign(named, std::move(v));
}

bool is_sweep_override(const std::string& text) { return text.rfind("sweep.", 0) == 0; }

}  // namespace

SweepSpecLoad parse_sweep_spec(const std::string& text, const std::string& source_name,
                               const std::vector<std::string>& overrides, double max_work) {
  SweepSpecLoad out;
  std::vector<std::string> scenario_overrides, sweep_overrides;
  for (const std::string& o : overrides)
    (is_sweep_override(o) ? sweep_overrides : scenario_overrides).push_back(o);
  const ScenarioLoad scenario =
      parse_scenario(text, source_name, scenario_overrides, {"sweep"}, max_work);
  if (!scenario.ok()) {
    out.error = scenario.error;
    return out;
  }
  out.spec.base = scenario.scenario;
  try {
    toml::table root = toml::parse(text, source_name);  // parsed fine just above
    for (const std::string& o : sweep_overrides) apply_sweep_override(root, o);
    read_sweep_table(SweepReader(source_name), root, out.spec);
  } catch (const SpecError& e) {
    out.error = e.message;
  } catch (const toml::parse_error& e) {
    out.error = source_name + ": TOML syntax error: " + std::string(e.description());
  }
  return out;
}

SweepSpecLoad load_sweep_spec(const std::string& path, const std::vector<std::string>& overrides,
                              double max_work) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {SweepSpec{}, path + ": cannot open the sweep spec"};
  std::stringstream buf;
  buf << in.rdbuf();
  return parse_sweep_spec(buf.str(), path, overrides, max_work);
}

}  // namespace sidestep
