// Opinion and attention of each aircraft over time (u* as a dashed line) and a mode
// timeline per aircraft, drawn with ImGui's draw list (ImPlot is not in Debian 12).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "core/opinion.h"
#include "imgui.h"
#include "panels.h"
#include "render/palette.h"

namespace sidestep::editor {

namespace {

constexpr std::size_t kMaxSeries = 8;  // more aircraft: only the selected one is plotted

// The map's colours (render/palette.h), so that a line matches its aircraft's label:
// as they are on the white plot boxes, lightened for text on the dark panel.
ImU32 im_colour(render::Rgba c) { return IM_COL32(c.r, c.g, c.b, c.a); }
ImU32 series_colour(std::size_t i) { return im_colour(render::series_colour(i)); }
ImU32 mode_colour(Mode m) { return im_colour(render::mode_colour(m)); }
ImVec4 im_vec(render::Rgba t) { return ImVec4(t.r / 255.0f, t.g / 255.0f, t.b / 255.0f, 1.0f); }
ImVec4 on_panel(render::Rgba c) { return im_vec(render::legible_on(c, render::palette::dark_panel, render::kLabelContrast)); }
ImVec4 label_colour(std::size_t i) { return im_vec(render::series_colour_on_dark(i)); }
constexpr ImU32 kAxisText = IM_COL32(200, 200, 200, 255);  // on the dark panel: 11.7:1

std::vector<std::size_t> plotted_aircraft(const EditorState& e) {
  std::vector<std::size_t> ids;
  const std::size_t n = e.run.history.aircraft();
  if (n <= kMaxSeries) {
    for (std::size_t i = 0; i < n; ++i) ids.push_back(i);
  } else if (e.selected >= 0 && static_cast<std::size_t>(e.selected) < n) {
    ids.push_back(static_cast<std::size_t>(e.selected));
  }
  return ids;
}

struct PlotFrame {
  ImVec2 lo, hi;           // px, the plotting area
  double t_end = 1.0;      // s, right edge
  double y_min = -1, y_max = 1;
  float x(double t) const { return lo.x + static_cast<float>(t / t_end) * (hi.x - lo.x); }
  float y(double v) const {
    return hi.y - static_cast<float>((v - y_min) / (y_max - y_min)) * (hi.y - lo.y);
  }
};

PlotFrame begin_plot(const char* title, float width, float height, double t_end, double y_min,
                     double y_max, bool y_labels = true) {
  ImGui::BeginGroup();
  // The title, cut at the plot's width (a long one must not push the next plot away).
  const ImVec2 at = ImGui::GetCursorScreenPos();
  const float line_height = ImGui::GetTextLineHeight();
  ImGui::Dummy(ImVec2(width, line_height));
  ImDrawList* title_list = ImGui::GetWindowDrawList();
  title_list->PushClipRect(at, {at.x + width, at.y + line_height}, true);
  title_list->AddText(at, ImGui::GetColorU32(ImGuiCol_Text), title);
  title_list->PopClipRect();
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::Dummy(ImVec2(width, height));
  ImGui::EndGroup();
  // Room for the y labels on the left and the time labels below, in the font's size.
  const float line = ImGui::GetTextLineHeight(), left = ImGui::CalcTextSize("-0.00").x + 4;
  PlotFrame f{{p.x + left, p.y + 2}, {p.x + width - 4, p.y + height - line - 2}, t_end, y_min, y_max};
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->AddRectFilled(f.lo, f.hi, IM_COL32(255, 255, 255, 255));
  dl->AddRect(f.lo, f.hi, IM_COL32(150, 150, 150, 255));
  char text[32];
  if (y_labels) {
    std::snprintf(text, sizeof text, "%.2g", y_max);
    dl->AddText({p.x, f.lo.y - 2}, kAxisText, text);
    std::snprintf(text, sizeof text, "%.2g", y_min);
    dl->AddText({p.x, f.hi.y - line}, kAxisText, text);
  }
  std::snprintf(text, sizeof text, "%.0f s", t_end);
  dl->AddText({f.hi.x - ImGui::CalcTextSize(text).x, f.hi.y}, kAxisText, text);
  dl->AddText({f.lo.x, f.hi.y}, kAxisText, "0");
  return f;
}

// One line per plotted aircraft, at most one point per pixel column.
void plot_series(const PlotFrame& f, const RunHistory& h, const std::vector<float>& values,
                 const std::vector<std::size_t>& ids, std::size_t upto) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  dl->PushClipRect(f.lo, f.hi, true);
  const std::size_t n = h.aircraft();
  const std::size_t stride =
      std::max<std::size_t>(1, static_cast<std::size_t>((upto + 1) / std::max(1.0f, f.hi.x - f.lo.x)));
  std::vector<ImVec2> line;
  for (std::size_t c = 0; c < ids.size(); ++c) {
    line.clear();
    for (std::size_t k = 0; k <= upto; k += stride)
      line.push_back({f.x(h.live.time[k]), f.y(values[k * n + ids[c]])});
    line.push_back({f.x(h.live.time[upto]), f.y(values[upto * n + ids[c]])});
    dl->AddPolyline(line.data(), static_cast<int>(line.size()), series_colour(ids.size() == 1 && n > kMaxSeries ? 0 : ids[c]), 0, 1.5f);
  }
  dl->PopClipRect();
}

void cursor(const PlotFrame& f, double t) {
  ImGui::GetWindowDrawList()->AddLine({f.x(t), f.lo.y}, {f.x(t), f.hi.y}, IM_COL32(0, 0, 0, 120));
}

void dashed_hline(const PlotFrame& f, double v, ImU32 colour) {
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float y = f.y(v);
  for (float x = f.lo.x; x < f.hi.x; x += 8) dl->AddLine({x, y}, {std::min(x + 4, f.hi.x), y}, colour, 1.5f);
}

}  // namespace

void draw_plots(EditorState& e) {
  const RunHistory& h = e.run.history;
  if (!e.run.problem.empty() || h.samples() == 0 || h.aircraft() != e.doc.scenario.aircraft.size() ||
      h.attention.size() != h.live.opinion.size()) {
    ImGui::TextDisabled("no run to plot");
    return;
  }
  const std::vector<std::size_t> ids = plotted_aircraft(e);
  if (ids.empty()) {
    ImGui::TextDisabled("%zu aircraft: select one to plot its opinion, attention and modes",
                        h.aircraft());
    return;
  }
  const std::size_t upto = h.samples() - 1, shown = shown_sample(e.run);
  const std::size_t n = h.aircraft();
  const double t_end = std::max(1.0, h.live.time[upto]), t_shown = h.live.time[shown];
  double z_max = 1.0, u_max = 0.0;
  for (std::size_t k = 0; k <= upto; ++k) {
    for (std::size_t i : ids) {
      z_max = std::max(z_max, static_cast<double>(std::abs(h.live.opinion[k * n + i])));
      u_max = std::max(u_max, static_cast<double>(h.attention[k * n + i]));
    }
  }
  const double u_star = critical_attention(e.run.scenario.opinion);
  // Attention peaks at k1 / k2 (20 1/s by default) but what matters is u against u*:
  // show up to 4 u*, clipping the peaks.
  u_max = std::min(std::max(u_max, u_star) * 1.15, 4.0 * u_star);

  const float avail = ImGui::GetContentRegionAvail().x;
  const float w = (avail - 2 * ImGui::GetStyle().ItemSpacing.x) / 3.0f;
  // Room for the title line above each plot and the legend line below them.
  const float height = std::max(
      60.0f, ImGui::GetContentRegionAvail().y - 2 * ImGui::GetTextLineHeightWithSpacing() - 6);

  PlotFrame z = begin_plot("opinion z", w, height, t_end, -z_max, z_max);
  dashed_hline(z, 0.0, IM_COL32(160, 160, 160, 255));
  plot_series(z, h, h.live.opinion, ids, upto);
  cursor(z, t_shown);
  ImGui::SameLine();

  PlotFrame u = begin_plot("attention u (- - u*; up to 4u*)", w, height, t_end, 0.0, u_max);
  dashed_hline(u, u_star, IM_COL32(90, 90, 90, 255));
  plot_series(u, h, h.attention, ids, upto);
  cursor(u, t_shown);
  ImGui::SameLine();

  // Modes: one bar per aircraft, coloured cruising / avoiding / blocking / arrived.
  PlotFrame m = begin_plot("modes", w, height, t_end, 0.0, 1.0, false);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float row = (m.hi.y - m.lo.y) / static_cast<float>(ids.size());
  const std::size_t columns = static_cast<std::size_t>(std::max(1.0f, m.hi.x - m.lo.x));
  for (std::size_t c = 0; c < ids.size(); ++c) {
    const float y0 = m.lo.y + row * static_cast<float>(c) + 1, y1 = y0 + row - 2;
    for (std::size_t px = 0; px < columns; ++px) {
      const double t0 = t_end * static_cast<double>(px) / static_cast<double>(columns);
      if (t0 > h.live.time[upto]) break;
      // The sample at this column's time (history times are evenly spaced).
      const std::size_t k = std::min(
          upto, static_cast<std::size_t>(t0 / std::max(1e-9, h.live.time[upto]) * static_cast<double>(upto)));
      const float x0 = m.lo.x + static_cast<float>(px);
      dl->AddRectFilled({x0, y0}, {x0 + 1, y1}, mode_colour(h.live.mode[k * n + ids[c]]));
    }
    // The name on a dark chip: legible on every mode colour of the bar.
    const std::string& name = e.doc.scenario.aircraft[ids[c]].name;
    const ImVec2 size = ImGui::CalcTextSize(name.c_str());
    if (row >= size.y) {
      const render::Rgba bg = render::palette::dark_panel;
      dl->AddRectFilled({m.lo.x + 2, y0 + 1}, {m.lo.x + size.x + 8, y0 + size.y + 1}, IM_COL32(bg.r, bg.g, bg.b, 215), 3.0f);
      dl->AddText({m.lo.x + 5, y0 + 1}, ImGui::ColorConvertFloat4ToU32(label_colour(n > kMaxSeries ? 0 : ids[c])),
                  name.c_str());
    }
  }
  cursor(m, t_shown);

  // Legend: which colour is which aircraft and which mode.
  for (std::size_t c = 0; c < ids.size() && c < kMaxSeries; ++c) {
    ImGui::TextColored(label_colour(n > kMaxSeries ? 0 : ids[c]), "%s",
                       e.doc.scenario.aircraft[ids[c]].name.c_str());
    ImGui::SameLine();
  }
  ImGui::TextDisabled("  modes:");
  for (Mode md : {Mode::cruising, Mode::avoiding, Mode::blocking, Mode::arrived}) {
    ImGui::SameLine();
    ImGui::TextColored(on_panel(render::mode_colour(md)), "%s", mode_name(md));
  }
}

}  // namespace sidestep::editor
