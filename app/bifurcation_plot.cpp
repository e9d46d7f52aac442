#include "bifurcation_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "core/opinion.h"

namespace sidestep::app {

chart::LineChart bifurcation_chart(const OpinionParams& p, const BifurcationDiagram& d) {
  chart::LineChart c;
  char title[160];
  std::snprintf(title, sizeof title, "Equilibria of E8, two agents, b = 0 (d = %g, a = %g, gamma = %g)",
                p.damping, p.self_weight, p.other_weight);
  c.title = title;
  c.x_label = "shared attention u (1/s)";
  c.y_label = "equilibrium opinion z1";
  c.legend = chart::Corner::bottom_left;
  bool stable_named = false, unstable_named = false;
  for (const Branch& b : d.branches) {
    // Several equilibria of one kind at one u: the k-th (by z1) goes to polyline k.
    std::map<double, std::vector<double>> by_u;
    for (const Equilibrium& e : b.points) by_u[e.u].push_back(e.z1);
    std::size_t lines = 0;
    for (auto& [u, zs] : by_u) std::sort(zs.begin(), zs.end()), lines = std::max(lines, zs.size());
    for (std::size_t k = 0; k < lines; ++k) {
      chart::Series s;
      s.colour = b.stable ? chart::Rgb{31, 119, 180} : chart::Rgb{214, 39, 40};
      s.dashed = !b.stable;
      s.width = 2.5;
      // The nonzero branches grow out of the bifurcation point: start them there.
      if ((b.sign1 || b.sign2) && std::isfinite(d.critical_attention) &&
          d.critical_attention < by_u.begin()->first)
        s.x.push_back(d.critical_attention), s.y.push_back(0.0);
      for (auto& [u, zs] : by_u) {
        s.x.push_back(u);
        s.y.push_back(k < zs.size() ? zs[k] : std::nan(""));
      }
      bool& named = b.stable ? stable_named : unstable_named;
      if (!named) s.label = b.stable ? "stable equilibria" : "unstable equilibria", named = true;
      if (s.x.size() == 1) s.marker = chart::Shape::circle;  // an isolated point
      c.series.push_back(std::move(s));
    }
  }
  char mark[96];
  std::snprintf(mark, sizeof mark, "u* = %.4f (numerical bifurcation point)", d.critical_attention);
  c.marks.push_back({d.critical_attention, 0.0, mark, {255, 165, 0}, chart::Shape::star, 9.0});
  return c;
}

}  // namespace sidestep::app
