// TOML -> Scenario, with every error naming the file (or --set), the line and the key.
#include <charconv>
#include <cstdio>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <span>
#include <sstream>
#include <toml++/toml.h>

#include "generators.h"
#include "param_io.h"
#include "param_table.h"
#include "scenario_check.h"
#include "scenario_io.h"
#include "toml_bounds.h"
#include "work_limits.h"

namespace sidestep {

namespace {

struct ReadError {
  std::string message;
};

// "FILE:LINE", or just "--set KEY=VALUE" for a value that came from the command line.
std::string where(const toml::source_region& src, const std::string& fallback) {
  std::ostringstream out;
  const std::string path = src.path ? *src.path : fallback;
  out << path;
  if (src.begin.line > 0 && path.rfind("--set ", 0) != 0) out << ":" << src.begin.line;
  return out.str();
}

bool from_option(const toml::source_region& src) {
  return src.path && src.path->rfind("--set ", 0) == 0;
}

// Where a value came from: a point whose coordinate came from --set is named by the option.
const toml::source_region& origin(const toml::node& n) {
  if (const toml::array* a = n.as_array())
    for (const toml::node& e : *a)
      if (from_option(e.source()) && !from_option(n.source())) return e.source();
  return n.source();
}

// What a missing required key should have been: "[x, y] in m".
std::string expectation(const Param& p) {
  const char* what[] = {"a number", "a number", "an integer", "true or false", "a string",
                        "[x, y]", "a string"};
  std::string out = what[static_cast<int>(p.kind)];
  if (!p.unit.empty() && p.unit != "-") out.append(" in ").append(p.unit);
  return out;
}

std::string toml_string_literal(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// Reads one scenario, remembering where each key came from for later messages.
class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const toml::source_region& src, const std::string& key,
                         const std::string& what) const {
    throw ReadError{where(src, source_) + ": " + key + ": " + what};
  }

  std::string located(const std::string& key, const std::string& what) const {
    auto it = places_.find(key);
    if (it == places_.end() && key.rfind('.') != std::string::npos)  // a generated aircraft
      it = places_.find(key.substr(0, key.rfind('.')));
    const std::string place = it != places_.end() ? it->second : source_;
    return place + ": " + key + ": " + what;
  }

  void only_keys(const toml::table& t, const std::string& prefix,
                 const std::set<std::string>& allowed) const {
    for (auto&& [k, v] : t) {
      if (!allowed.count(std::string(k.str()))) {
        std::string list;
        for (const std::string& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(k.source(), prefix + std::string(k.str()), "unknown key (expected one of: " + list + ")");
      }
      (void)v;
    }
  }

  const toml::table* table(const toml::table& t, const std::string& key) {
    const toml::node* n = t.get(key);
    if (!n) return nullptr;
    if (!n->is_table()) fail(n->source(), key, "expected a table [" + key + "]");
    return n->as_table();
  }

  // t[key] into the field, nothing when absent; an error names the key and its line.
  void read(const toml::table& t, const std::string& prefix, const std::string& key,
            FieldRef field, std::span<const std::string_view> choices = {}) {
    const toml::node* n = t.get(key);
    if (!n) return;
    remember(prefix + key, *n);
    if (const std::string e = read_value(*n, field, choices); !e.empty())
      fail(origin(*n), prefix + key, e);
  }

  void remember(const std::string& key, const toml::node& n) {
    places_[key] = where(origin(n), source_);
  }
  void remember_table(const std::string& key, const toml::source_region& src) {
    places_[key] = where(src, source_);
  }

 private:
  std::string source_;
  std::map<std::string, std::string> places_;
};

// The keys of one section (or one [[aircraft]] table) into their fields, as the
// parameter table says: each key checked for its kind, its place remembered.
void read_section(Reader& r, const toml::table& t, Section section, const std::string& prefix,
                  Scenario& s, std::size_t aircraft = 0) {
  for (const Param& p : params_of(section)) {
    const std::string key(p.key);
    if (p.rule.is_required && !t.get(key))
      r.fail(t.source(), prefix + key, "missing required key (expected " + expectation(p) + ")");
    r.read(t, prefix, key, p.field(s, aircraft), p.rule.choices);
  }
}

// A section's keys for only_keys.
std::set<std::string> keys_of(Section section) {
  std::set<std::string> out;
  for (const Param& p : params_of(section)) out.emplace(p.key);
  return out;
}

void read_table(Reader& r, const toml::table& root, Section section, Scenario& s) {
  const std::string name(section_name(section));
  const toml::table* t = r.table(root, name);
  if (!t) return;
  r.only_keys(*t, name + ".", keys_of(section));
  read_section(r, *t, section, name + ".", s);
}

// The tables of an array of tables [[name]], each with its key "name.N"; absent: none.
std::vector<std::pair<std::string, const toml::table*>> table_array(const Reader& r,
                                                                    const toml::table& root,
                                                                    const std::string& name) {
  std::vector<std::pair<std::string, const toml::table*>> out;
  const toml::node* n = root.get(name);
  if (!n) return out;
  const toml::array* list = n->as_array();
  if (!list) r.fail(n->source(), name, "expected [[" + name + "]] tables");
  for (std::size_t i = 0; i < list->size(); ++i) {
    const std::string key = name + "." + std::to_string(i);
    const toml::table* t = (*list)[i].as_table();
    if (!t) r.fail((*list)[i].source(), key, "expected a table");
    out.emplace_back(key, t);
  }
  return out;
}

void read_aircraft(Reader& r, const toml::table& root, Scenario& s) {
  const auto tables = table_array(r, root, "aircraft");
  // "needs at least two aircraft" points at the last [[aircraft]], or the file's start.
  r.remember_table("aircraft", tables.empty() ? root.source() : tables.back().second->source());
  for (std::size_t i = 0; i < tables.size(); ++i) {
    const auto& [key, t] = tables[i];
    r.remember_table(key, t->source());
    r.only_keys(*t, key + ".", keys_of(Section::aircraft));
    s.aircraft.push_back(default_aircraft(i));
    read_section(r, *t, Section::aircraft, key + ".", s, i);
  }
}

// One [[generate]] table, read and checked but not yet made: the whole scenario is
// checked before a crowd of millions is built.
struct CrowdPlan {
  std::string key;                 // "generate.K"
  toml::source_region at;          // the table, for errors in its aircraft
  const toml::node* count_node = nullptr;
  std::int64_t count = 0;
  std::function<std::vector<AircraftDef>()> make;
};

// The largest number of points at least d apart in a w x h box: discs of diameter d
// around them pack the box grown by d at most as densely as a hexagonal packing.
double packing_bound(double w, double h, double d) {
  return (w + d) * (h + d) / (std::sqrt(3.0) / 2.0 * d * d);
}

// [[generate]] tables: crowds appended after the [[aircraft]] (core/generators.h).
std::vector<CrowdPlan> read_generate(Reader& r, const toml::table& root, const Scenario& s) {
  std::vector<CrowdPlan> plans;
  for (const auto& [key, t] : table_array(r, root, "generate")) {
    const std::string p = key + ".";
    CrowdPlan plan;
    plan.key = key, plan.at = t->source();
    std::string kind;
    r.read(*t, p, "kind", &kind);
    const toml::node* count_node = t->get("count");
    if (!count_node) r.fail(t->source(), p + "count", "missing required key (number of aircraft)");
    // is_integer first: toml++ converts a float node to an integer by a plain cast, which
    // is undefined beyond the integer's range (the fuzzer's count = 1.1e20).
    if (!count_node->is_integer())
      r.fail(count_node->source(), p + "count", "expected an integer from 1 to 10000000");
    const auto count = count_node->value<std::int64_t>();
    if (*count < 1 || *count > 10'000'000)
      r.fail(count_node->source(), p + "count", "expected an integer from 1 to 10000000");
    plan.count_node = count_node, plan.count = *count;
    std::string prefix = kind;
    r.read(*t, p, "name", &prefix);
    const int n = static_cast<int>(*count);
    if (kind == "ring") {
      r.only_keys(*t, p, {"kind", "count", "name", "radius", "center"});
      double radius = 0.0;
      Vec2 center{0.0, 0.0};
      if (!t->get("radius")) r.fail(t->source(), p + "radius", "missing required key (m)");
      r.read(*t, p, "radius", &radius);
      if (!(radius > 0.0) || !std::isfinite(radius))
        r.fail(t->get("radius")->source(), p + "radius", "must be a finite number > 0");
      r.read(*t, p, "center", &center);
      if (!(std::abs(center[0]) + radius <= kMaxCoordinate &&
            std::abs(center[1]) + radius <= kMaxCoordinate))
        r.fail(t->get("radius")->source(), p + "radius",
               std::string("the ring ") + kCoordinateRule);
      plan.make = [=] { return ring_crowd(n, radius, center, prefix); };
    } else if (kind == "random") {
      r.only_keys(*t, p, {"kind", "count", "name", "box", "min_distance", "seed"});
      const toml::node* box = t->get("box");
      const toml::array* corners = box ? box->as_array() : nullptr;
      if (!box) r.fail(t->source(), p + "box", "missing required key (expected [[x0, y0], [x1, y1]] in m)");
      if (!corners || corners->size() != 2 || !(*corners)[0].is_array() || !(*corners)[1].is_array())
        r.fail(box->source(), p + "box", "expected two corners [[x0, y0], [x1, y1]]");
      const toml::source_region& at = box->source();
      auto corner = [&](std::size_t c) {
        const toml::array* xy = (*corners)[c].as_array();
        if (xy->size() != 2 || !(*xy)[0].is_number() || !(*xy)[1].is_number())
          r.fail(at, p + "box", "expected two corners [[x0, y0], [x1, y1]] of numbers");
        return Vec2{number_of((*xy)[0]), number_of((*xy)[1])};
      };
      const Vec2 lower = corner(0), upper = corner(1);
      if (!(lower[0] < upper[0] && lower[1] < upper[1]) || !std::isfinite(upper[0] - lower[0]) ||
          !std::isfinite(upper[1] - lower[1]))
        r.fail(at, p + "box", "expected finite corners with x0 < x1 and y0 < y1");
      for (double v : {lower[0], lower[1], upper[0], upper[1]})
        if (std::abs(v) > kMaxCoordinate) r.fail(at, p + "box", std::string("corners ") + kCoordinateRule);
      double min_distance = 2.0 * s.model.radius;
      r.read(*t, p, "min_distance", &min_distance);
      if (!(min_distance >= s.model.radius) || !std::isfinite(min_distance))
        r.fail(t->get("min_distance") ? t->get("min_distance")->source() : t->source(),
               p + "min_distance", "must be finite and at least model.radius");
      std::uint64_t seed = 1;
      if (const toml::node* sn = t->get("seed")) {
        if (!sn->is_integer() || *sn->value<std::int64_t>() < 0)
          r.fail(sn->source(), p + "seed", "expected a non-negative integer");
        seed = static_cast<std::uint64_t>(*sn->value<std::int64_t>());
      }
      const double fits = packing_bound(upper[0] - lower[0], upper[1] - lower[1], min_distance);
      if (static_cast<double>(n) > fits)
        r.fail(count_node->source(), p + "count",
               "cannot place this many aircraft min_distance apart in the box: even a "
               "hexagonal packing holds at most " + std::to_string(static_cast<long long>(fits)) +
               " (use a bigger box or a smaller min_distance)");
      plan.make = [=] { return random_crowd(n, lower, upper, min_distance, seed, prefix); };
    } else {
      r.fail(t->get("kind") ? t->get("kind")->source() : t->source(), p + "kind",
             "expected \"ring\" or \"random\"");
    }
    plans.push_back(std::move(plan));
  }
  return plans;
}

// Estimated before any crowd is made: aircraft x steps within the work limit, naming
// the count of the largest crowd when aircraft outnumber steps, else sim.duration.
void check_work(const Reader& r, const Scenario& s, const std::vector<CrowdPlan>& plans,
                double max_work) {
  double aircraft = static_cast<double>(s.aircraft.size());
  const CrowdPlan* largest = nullptr;
  for (const CrowdPlan& p : plans) {
    aircraft += static_cast<double>(p.count);
    if (!largest || p.count > largest->count) largest = &p;
  }
  const double steps = step_bound(s);
  char detail[160];
  std::snprintf(detail, sizeof detail, "%.0f aircraft x %.0f steps", aircraft, steps);
  const std::string problem =
      over_limit("one flight", aircraft * steps, max_work, "aircraft-steps", detail, aircraft * steps);
  if (problem.empty()) return;
  if (largest && aircraft >= steps) r.fail(largest->count_node->source(), largest->key + ".count", problem);
  throw ReadError{r.located("sim.duration", problem)};
}

void make_crowds(Reader& r, const std::vector<CrowdPlan>& plans, Scenario& s) {
  if (plans.empty()) return;  // no crowd: the sensing radius stays as the file says
  for (const CrowdPlan& plan : plans) {
    const std::vector<AircraftDef> made = plan.make();
    if (made.empty())
      r.fail(plan.count_node->source(), plan.key + ".count",
             "cannot place this many aircraft min_distance apart in the box (use a bigger "
             "box or a smaller min_distance)");
    for (std::size_t k = 0; k < made.size(); ++k)
      r.remember_table("aircraft." + std::to_string(s.aircraft.size() + k), plan.at);
    s.aircraft.insert(s.aircraft.end(), made.begin(), made.end());
  }
  // A crowd needs a finite sensing radius; without one, derive it from the filter's reach.
  if (s.model.sensing_radius == kInf) s.model.sensing_radius = default_sensing_radius(s);
}

// t[key] = v, where `path` is the whole --set key; a coordinate KEY_x or KEY_y of a
// point [x, y] (aircraft.1.start_x) replaces that number of the point. A point that is
// missing or malformed is left for the reader to report.
void assign(toml::table& t, const std::string& path, toml::key key, toml::node& v) {
  if (const auto p = find_param(path); p && p->component >= 0) {
    toml::node* point = t.get(std::string(p->param->key));
    toml::array* xy = point ? point->as_array() : nullptr;
    if (xy && xy->size() == 2) xy->replace(xy->cbegin() + p->component, std::move(v));
    return;
  }
  t.insert_or_assign(std::move(key), std::move(v));
}

// "model.noise_std=0" -> path {"model", "noise_std"} and the value parsed as TOML
// (a bare word that is not TOML, such as a name, is taken as a string).
void apply_override(toml::table& root, const std::string& text) {
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ReadError{"--set " + text + ": expected SECTION.KEY=VALUE"};
  const std::string path = text.substr(0, eq), value = text.substr(eq + 1);
  const std::string origin = "--set " + text;
  if (const std::string problem = toml_bound_problem("v = " + value, origin); !problem.empty())
    throw ReadError{problem};
  toml::table parsed;
  try {
    parsed = toml::parse("v = " + value, origin);
  } catch (const toml::parse_error&) {
    try {
      parsed = toml::parse("v = " + toml_string_literal(value), origin);
    } catch (const toml::parse_error&) {
      throw ReadError{origin + ": the value is neither TOML nor a plain string"};
    }
  }
  std::vector<std::string> parts;
  std::stringstream ss(path);
  for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
  toml::node& v = *parsed.get("v");
  // The key carries the --set text as its source, so errors about it name the option.
  const auto key = [&](const std::string& name) {
    return toml::key(name, toml::source_region{v.source()});
  };
  if (parts.size() == 1) {
    assign(root, path, key(parts[0]), v);
  } else if (parts.size() == 2) {
    toml::node* sect = root.get(parts[0]);
    if (!sect) root.insert_or_assign(key(parts[0]), toml::table{}), sect = root.get(parts[0]);
    if (!sect->is_table())
      throw ReadError{origin + ": " + parts[0] + ": is not a table"};
    assign(*sect->as_table(), path, key(parts[1]), v);
  } else if (parts.size() == 3 && parts[0] == "aircraft") {
    toml::array* list = root.get("aircraft") ? root.get("aircraft")->as_array() : nullptr;
    std::size_t index = 0;
    const auto [ptr, ec] =
        std::from_chars(parts[1].data(), parts[1].data() + parts[1].size(), index);
    if (ec != std::errc{} || ptr != parts[1].data() + parts[1].size())
      throw ReadError{origin + ": aircraft." + parts[1] + ": expected an aircraft index"};
    if (!list || index >= list->size() || !(*list)[index].is_table())
      throw ReadError{origin + ": aircraft." + parts[1] + ": no such aircraft (the file has " +
                      std::to_string(list ? list->size() : 0) + ")"};
    assign(*(*list)[index].as_table(), path, key(parts[2]), v);
  } else {
    throw ReadError{origin + ": expected SECTION.KEY=VALUE or aircraft.N.KEY=VALUE"};
  }
}

}  // namespace

ScenarioLoad parse_scenario(std::string_view text, const std::string& source_name,
                            const std::vector<std::string>& overrides,
                            const std::vector<std::string>& extra_tables, double max_work) {
  ScenarioLoad out;
  if (std::string problem = toml_bound_problem(text, source_name); !problem.empty()) {
    out.error = problem;
    return out;
  }
  toml::table root;
  try {
    root = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    out.error = where(e.source(), source_name) + ": TOML syntax error: " +
                std::string(e.description());
    return out;
  }
  Reader r(source_name);
  try {
    for (const std::string& o : overrides) apply_override(root, o);
    std::set<std::string> top_level = keys_of(Section::top);
    top_level.insert({"sim", "model", "opinion", "aircraft", "generate"});
    top_level.insert(extra_tables.begin(), extra_tables.end());
    r.only_keys(root, "", top_level);
    Scenario s = default_scenario();
    read_section(r, root, Section::top, "", s);
    for (Section section : {Section::sim, Section::model, Section::opinion})
      read_table(r, root, section, s);
    read_aircraft(r, root, s);
    const std::vector<CrowdPlan> crowds = read_generate(r, root, s);
    if (const auto problem = find_parameter_problem(s)) {
      out.error = r.located(problem->key, problem->what);
      return out;
    }
    check_work(r, s, crowds, max_work);
    make_crowds(r, crowds, s);
    if (const auto problem = find_problem(s)) {
      out.error = r.located(problem->key, problem->what);
      return out;
    }
    out.scenario = std::move(s);
  } catch (const ReadError& e) {
    out.error = e.message;
  }
  return out;
}

ScenarioLoad load_scenario_file(const std::string& path,
                                const std::vector<std::string>& overrides,
                                const std::vector<std::string>& extra_tables, double max_work) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {Scenario{}, path + ": cannot open the scenario file"};
  std::stringstream buf;
  buf << in.rdbuf();
  return parse_scenario(buf.str(), path, overrides, extra_tables, max_work);
}

std::string validate_scenario(const Scenario& s) {
  const auto problem = find_problem(s);
  return problem ? problem->key + ": " + problem->what : std::string();
}

}  // namespace sidestep
