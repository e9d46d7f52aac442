#include "report_figures.h"

#include <cmath>

#include "../bifurcation_plot.h"
#include "figure_files.h"
#include "paper.h"
#include "report_format.h"

namespace sidestep::app::repro {

chart::LineChart opinions_with_inset(const Scenario& s, const std::string& title, const Trace& every_step,
                                     const OpinionTransient& transient) {
  chart::LineChart c = opinion_chart(s, title, every_step);
  if (!transient.formed) return c;
  chart::LineChart inset = opinion_chart(s, "the first second, every step", every_step);
  inset.y_label = std::string("z"), inset.x_label = std::string("t (s)");  // not = "z": GCC 12 -Wrestrict false alarm
  for (chart::Series& line : inset.series) line.label.clear(), line.width = 1.6;
  const double lead = 0.05;  // s before the first opinion, to show it start from 0
  inset.x_range = chart::Range{transient.opinion_from - lead, transient.opinion_from + 1.0 - lead};
  c.insets.push_back(std::move(inset));
  return c;
}

std::vector<Figure> report_figures(const ReproductionResults& r, const chart::Font& font) {
  std::vector<Figure> out;
  auto line = [&](const std::string& file, const chart::LineChart& c, int w = 900, int h = 600) {
    out.push_back({file, chart::draw_line_chart(c, font, w, h)});
  };
  auto heat = [&](const std::string& file, const chart::HeatMap& m) {
    out.push_back({file, chart::draw_heat_map(m, font)});
  };
  const SymmetricResult& sym = r.symmetric;
  for (const SymmetricRun& run : sym.shown) {
    const std::string sense = run.anticlockwise ? "anticlockwise" : "clockwise";
    line(figure_files::symmetric_swap(run.anticlockwise),
         trajectory_chart(sym.scenario, "Symmetric crossing, seed " + std::to_string(run.seed) + ": " + sense + " swap",
                          &run.filter_only, &run.with_opinion));
  }
  if (!sym.shown.empty()) {
    const SymmetricRun& run = sym.shown.front();
    line(figure_files::kSymmetricOpinions,
         opinions_with_inset(sym.scenario,
                             "Symmetric crossing: opinions (" +
                                 std::string(run.anticlockwise ? "anticlockwise" : "clockwise") + " swap, seed " +
                                 std::to_string(run.seed) + ")",
                             run.with_opinion_every_step, run.transient));
  }
  const BlockingResult& b = r.blocking;
  line(figure_files::kBlockingTrajectories,
       trajectory_chart(b.scenario, "Blocking encounter", &b.filter_only, &b.with_opinion));
  line(figure_files::kBlockingOpinions, opinion_chart(b.scenario, "Blocking encounter: opinions", b.with_opinion));
  const BiasedResult& bi = r.biased;
  line(figure_files::kBiasedTrajectories,
       trajectory_chart(bi.scenario, "Biased encounter (b1 = " + general(bi.bias) + ")", &bi.filter_only,
                        &bi.with_opinion));
  line(figure_files::kBiasedOpinions, opinion_chart(bi.scenario, "Biased encounter: opinions", bi.with_opinion));
  line(figure_files::kEightTrajectories,
       trajectory_chart(r.eight.scenario, "Eight aircraft, with opinions", nullptr, &r.eight.with_opinion), 840, 700);

  const SweepsResult& sw = r.sweeps;
  chart::LineChart c;
  c.title = "Flight time saved per aircraft, " + sw.paper.front().name + " (sorted)";
  c.x_label = "fraction of aircraft-runs with at most this saving";
  c.y_label = "flight time saved by opinions (%)";
  c.zero_lines_y = {0.0};
  chart::Series sv;
  const std::vector<double>& s = sw.first_sweep_savings;
  for (std::size_t i = 0; i < s.size(); ++i)
    sv.x.push_back((i + 0.5) / s.size()), sv.y.push_back(100.0 * s[i]);
  sv.label = "our runs (mean " + percent(sw.paper.front().summary.mean_saving) + ")";
  c.series.push_back(sv);
  const double paper_mean = 100.0 * paper::kSweepMeanSaving;
  c.series.push_back({"paper's mean, " + percent(paper::kSweepMeanSaving), {0.0, 1.0}, {paper_mean, paper_mean},
                      {214, 39, 40}, 1.5, true, chart::Shape::none, 4.0});
  c.legend = chart::Corner::top_left;
  line(figure_files::kSweepSavings, c);

  line(figure_files::kBifurcation, bifurcation_chart(r.bifurcation.unit, r.bifurcation.diagram));

  const MapResult& m = r.target_map.map;
  heat(figure_files::kMapBlocking, map_chart(m, "blocking"));
  heat(figure_files::kMapSaving, map_chart(m, "saving"));
  heat(figure_files::kMapOpinionBlocking, map_chart(m, "opinion_blocking"));
  for (const char* metric : {"saving", "opinion_blocking"}) {
    chart::HeatMap h = map_chart(r.gains.map, metric);
    h.x_label = "gamma (" + r.gains.map.x.key + ")";
    h.y_label = "k1 (" + r.gains.map.y.key + ", rad/s^2)";
    heat(metric == std::string("saving") ? figure_files::kGainsSaving : figure_files::kGainsOpinionBlocking, h);
  }
  return out;
}

}  // namespace sidestep::app::repro
