#include "trace_charts.h"

#include <cmath>

namespace sidestep::app {

Trace record_trace(const Scenario& s, int every) {
  Trace tr;
  const std::size_t n = s.aircraft.size();
  tr.x.resize(n), tr.y.resize(n), tr.z.resize(n), tr.u.resize(n), tr.mode.resize(n);
  std::int64_t k = 0;
  auto keep = [&](const State& st, const Commands* c) {
    tr.t.push_back(st.time);
    for (std::size_t i = 0; i < n; ++i) {
      tr.x[i].push_back(st.x[i]);
      tr.y[i].push_back(st.y[i]);
      const bool flying = c && c->mode[i] != Mode::arrived;
      tr.z[i].push_back(flying ? c->opinion[i] : std::nan(""));
      tr.u[i].push_back(flying ? c->attention[i] : std::nan(""));
      const Mode last = tr.mode[i].empty() ? Mode::cruising : tr.mode[i].back();
      tr.mode[i].push_back(c ? c->mode[i] : last);  // the final state has no command
    }
  };
  RunResult r = run(s, [&](const State& before, const StepOutput& out) {
    if (k++ % every == 0) keep(before, &out.commands);
  });
  keep(r.final_state, nullptr);
  tr.summary = r.summary;
  return tr;
}

chart::LineChart trajectory_chart(const Scenario& s, const std::string& title,
                                  const Trace* filter_only, const Trace* with_opinion) {
  chart::LineChart c;
  c.title = title;
  c.x_label = "x (m)";
  c.y_label = "y (m)";
  c.equal_aspect = true;
  c.legend = chart::Corner::outside_right;
  const bool both = filter_only && with_opinion;
  for (std::size_t i = 0; i < s.aircraft.size(); ++i) {
    const chart::Rgb colour = chart::palette(static_cast<int>(i));
    for (const Trace* t : {filter_only, with_opinion}) {
      if (!t) continue;
      chart::Series line;
      line.x = t->x[i], line.y = t->y[i], line.colour = colour;
      line.dashed = t == filter_only;
      line.width = t == filter_only ? 1.8 : 2.5;
      line.label = s.aircraft[i].name + (!both ? "" : t == filter_only ? ", filter only" : ", with opinions");
      c.series.push_back(std::move(line));
    }
    c.marks.push_back({s.aircraft[i].start[0], s.aircraft[i].start[1], i == 0 ? "start" : "",
                       colour, chart::Shape::circle, 6});
    c.marks.push_back({s.aircraft[i].target[0], s.aircraft[i].target[1], i == 0 ? "target" : "",
                       colour, chart::Shape::square, 5});
  }
  return c;
}

chart::LineChart opinion_chart(const Scenario& s, const std::string& title, const Trace& trace) {
  chart::LineChart c;
  c.title = title;
  c.x_label = "time t (s)";
  c.y_label = "opinion z (> 0: pass on one side, < 0: the other)";
  c.zero_lines_y = {0.0};
  c.legend = chart::Corner::quietest;
  for (std::size_t i = 0; i < s.aircraft.size(); ++i) {
    chart::Series line;
    line.x = trace.t, line.y = trace.z[i];
    line.colour = chart::palette(static_cast<int>(i));
    line.label = s.aircraft[i].name + " opinion";
    c.series.push_back(std::move(line));
  }
  return c;
}

}  // namespace sidestep::app
