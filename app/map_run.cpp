#include "map_run.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/scenario_io.h"
#include "options.h"

namespace sidestep::app {

namespace {

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw UsageError{path + ": cannot open the scenario file"};
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

// A cell's scenario: overrides for parameter keys go through the scenario reader
// (so they are checked and named like --set, and a bad value fails the map);
// coordinates are set after reading, so that a cell whose geometry breaks a rule (a
// target on a start) is a cell without data.
Scenario cell_scenario(const std::string& text, const std::string& path,
                       std::vector<std::string> overrides, const GridAxis& x, double xv,
                       const GridAxis& y, double yv) {
  for (const auto* a : {&x, &y})
    if (!is_coordinate_key(a->key))
      overrides.push_back(a->key + "=" + number_text(a == &x ? xv : yv));
  const ScenarioLoad load = parse_scenario(text, path, overrides);
  if (!load.ok()) throw UsageError{load.error};
  Scenario s = load.scenario;
  for (const auto* a : {&x, &y})
    if (is_coordinate_key(a->key))
      if (const std::string e = set_coordinate(s, a->key, a == &x ? xv : yv); !e.empty())
        throw UsageError{e};
  return s;
}

}  // namespace

std::string axis_label(const Scenario& s, const std::string& key) {
  if (!is_coordinate_key(key)) return key;
  const std::size_t dot = key.find('.'), field = key.find('.', dot + 1) + 1;  // aircraft.N.FIELD
  const std::size_t i = std::stoul(key.substr(dot + 1, field - dot - 2));
  std::string what = key.substr(field);  // start_x, target_y, ...
  std::replace(what.begin(), what.end(), '_', ' ');
  return (i < s.aircraft.size() ? s.aircraft[i].name : "aircraft " + std::to_string(i)) + " " + what + " (m)";
}

MapResult compute_map(const std::string& path, const GridAxis& x, const GridAxis& y,
                      const std::vector<std::string>& overrides, int threads) {
  const std::string text = read_file(path);
  MapResult m;
  const ScenarioLoad base = parse_scenario(text, path, overrides);
  if (!base.ok()) throw UsageError{base.error};
  m.base = base.scenario, m.x = x, m.y = y;
  std::vector<Scenario> cells;
  std::vector<std::size_t> where;  // cell index of each valid scenario
  for (int iy = 0; iy < y.count; ++iy)
    for (int ix = 0; ix < x.count; ++ix) {
      Scenario s = cell_scenario(text, path, overrides, x, x.value(ix), y, y.value(iy));
      if (!validate_scenario(s).empty()) continue;  // e.g. a target on a start: no data
      where.push_back(static_cast<std::size_t>(iy) * x.count + ix);
      cells.push_back(std::move(s));
    }
  if (cells.empty()) throw UsageError{path + ": no cell of the grid is a valid scenario"};
  RunRecord none = fly_both(cells.front(), 0, 0);  // same shape, every value "no data"
  for (AircraftOutcome& a : none.aircraft)
    a.flight_filter = a.flight_opinion = a.blocking_filter = a.blocking_opinion = std::nan("");
  none.min_sep_filter = none.min_sep_opinion = std::nan("");
  m.cells.assign(static_cast<std::size_t>(x.count) * y.count, none);
  const std::vector<RunRecord> flown = fly_all(cells, threads);
  for (std::size_t k = 0; k < flown.size(); ++k) m.cells[where[k]] = flown[k];
  return m;
}

std::vector<double> metric_values(const MapResult& m, const std::string& metric) {
  std::vector<double> out;
  for (const RunRecord& r : m.cells) {
    double v = 0.0;
    if (metric == "blocking" || metric == "opinion_blocking") {
      for (const AircraftOutcome& a : r.aircraft) {
        const double b = metric == "blocking" ? a.blocking_filter : a.blocking_opinion;
        v = std::isnan(b) ? b : std::max(v, b);
        if (std::isnan(v)) break;
      }
    } else if (metric == "saving") {
      for (const AircraftOutcome& a : r.aircraft) v += saving(a);
      v = 100.0 * v / static_cast<double>(r.aircraft.size());
    } else if (metric == "min_separation") {
      v = r.min_sep_opinion;
    } else {
      v = r.min_sep_filter;
    }
    out.push_back(v);
  }
  return out;
}

chart::HeatMap map_chart(const MapResult& m, const std::string& metric) {
  chart::HeatMap h;
  h.nx = m.x.count, h.ny = m.y.count;
  h.x0 = m.x.from - m.x.spacing() / 2, h.x1 = m.x.to + m.x.spacing() / 2;
  h.y0 = m.y.from - m.y.spacing() / 2, h.y1 = m.y.to + m.y.spacing() / 2;
  h.values = metric_values(m, metric);
  h.x_label = axis_label(m.base, m.x.key);
  h.y_label = axis_label(m.base, m.y.key);
  const bool coords = is_coordinate_key(m.x.key) && is_coordinate_key(m.y.key);
  if (metric == "blocking") {
    h.title = "Filter only: longest time an aircraft spends blocking";
    h.value_label = "blocking time, filter only (s)";
  } else if (metric == "opinion_blocking") {
    h.title = "With opinions: longest time an aircraft spends blocking";
    h.value_label = "blocking time, with opinions (s)";
  } else if (metric == "saving") {
    h.title = "Flight time saved by opinions (mean over the aircraft)";
    h.value_label = "flight time saved (%; < 0: opinions cost time)";
    h.diverging = true;  // white at 0, gains and losses each on their own scale
  } else {
    h.title = metric == "min_separation" ? "With opinions: closest approach"
                                         : "Filter only: closest approach";
    h.value_label = "minimum separation (m)";
  }
  if (coords) {  // starts and fixed targets, for orientation
    for (std::size_t i = 0; i < m.base.aircraft.size(); ++i) {
      const AircraftDef& a = m.base.aircraft[i];
      auto in = [&](const Vec2& p) {
        return p[0] >= h.x0 && p[0] <= h.x1 && p[1] >= h.y0 && p[1] <= h.y1;
      };
      const chart::Rgb c = i == 0 ? chart::Rgb{255, 255, 255} : chart::Rgb{255, 140, 0};
      if (in(a.start)) h.marks.push_back({a.start[0], a.start[1], a.name + " start", c, chart::Shape::circle, 6});
      if (in(a.target)) h.marks.push_back({a.target[0], a.target[1], a.name + " target (file)", c, chart::Shape::square, 5});
    }
  }
  return h;
}

void write_map_csv(std::ostream& out, const MapResult& m) {
  out << "ix,iy," << m.x.key << "," << m.y.key;
  for (const std::string& metric : kMapMetrics) out << "," << metric;
  for (std::size_t i = 0; i < m.base.aircraft.size(); ++i)
    out << ",a" << i << "_flight_filter,a" << i << "_flight_opinion";
  out << "\n";
  std::vector<std::vector<double>> columns;
  for (const std::string& metric : kMapMetrics) columns.push_back(metric_values(m, metric));
  auto cell = [](double v) { return std::isnan(v) ? std::string() : number_text(v); };
  for (int iy = 0; iy < m.y.count; ++iy)
    for (int ix = 0; ix < m.x.count; ++ix) {
      const std::size_t k = static_cast<std::size_t>(iy) * m.x.count + ix;
      out << ix << "," << iy << "," << number_text(m.x.value(ix)) << "," << number_text(m.y.value(iy));
      for (const auto& col : columns) out << "," << cell(col[k]);
      for (const AircraftOutcome& a : m.cells[k].aircraft)
        out << "," << cell(a.flight_filter) << "," << cell(a.flight_opinion);
      out << "\n";
    }
}

}  // namespace sidestep::app
