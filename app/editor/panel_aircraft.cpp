// Tools, the aircraft list and the inspector: the selected aircraft's properties and
// what it is doing at the moment shown. The inspector keeps one height whatever is
// selected, so that nothing below it moves.
#include <cmath>
#include <cstdio>

#include "core/opinion.h"
#include "editing.h"
#include "imgui.h"
#include "live_values.h"
#include "panels.h"
#include "param_widget.h"
#include "render/palette.h"
#include "ui_marks.h"
#include "widgets.h"

namespace sidestep::editor {

namespace {

constexpr double kPi = 3.14159265358979323846;

// rad -> degrees in [-180, 180).
double degrees(double rad) { return std::remainder(rad, 2 * kPi) * 180.0 / kPi; }

ImVec4 im_vec(render::Rgba c) { return ImVec4(c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f); }

ImVec4 on_panel(render::Rgba c) { return im_vec(render::legible_on(c, render::palette::dark_panel, render::kLabelContrast)); }

ImVec4 aircraft_colour(std::size_t i) { return im_vec(render::series_colour_on_dark(i)); }

int lines_of_inspector() { return 8; }  // text lines under the six fields (see live_readout)

void live_readout(const EditorState& e, std::size_t i) {
  const LiveValues v = live_values(e.run, i);
  if (!v.valid || !e.run.problem.empty()) {
    ImGui::TextDisabled("no run: nothing to read (%s)", e.run.problem.empty() ? "-" : "cannot run");
    return;
  }
  const auto& list = e.doc.scenario.aircraft;
  ImGui::Text("at t = %.2f s:", v.time);
  ImGui::SameLine();
  ImGui::TextColored(on_panel(render::mode_colour(v.mode)), "%s", mode_name(v.mode));
  mark_item("live mode");
  ImGui::Text("position  (%.2f, %.2f) m", v.position[0], v.position[1]);
  ImGui::Text("opinion z  %+.3f", v.opinion);
  mark_item("live opinion");
  const double u_star = critical_attention(e.run.scenario.opinion);
  ImGui::Text("attention u  %.3f 1/s  (%s u* = %.3f)", v.attention, v.attention > u_star ? "above" : "below",
              u_star);
  mark_item("live attention");
  ImGui::Text("heading  %.1f\xC2\xB0    safe  %.1f\xC2\xB0", degrees(v.heading), degrees(v.safe));
  mark_item("live heading");
  ImGui::TextDisabled("desired  %.1f\xC2\xB0    nominal  %.1f\xC2\xB0", degrees(v.desired), degrees(v.nominal));
  if (v.nearest >= 0) {
    const double r = e.run.scenario.model.radius;
    ImGui::Text("nearest");
    ImGui::SameLine();
    ImGui::TextColored(aircraft_colour(static_cast<std::size_t>(v.nearest)), "%s",
                       list[static_cast<std::size_t>(v.nearest)].name.c_str());
    ImGui::SameLine();
    ImGui::Text("at %.2f m  (%.2f m beyond r)", v.nearest_distance, v.nearest_distance - r);
    mark_item("live nearest");
  } else {
    ImGui::TextDisabled("nearest: no other aircraft flying");
  }
  std::size_t moves = 0;
  for (const Perturbation& p : e.doc.moves) moves += p.aircraft == i;
  if (moves) ImGui::TextDisabled("moved by hand %zu time%s (Edit > Clear moved aircraft)", moves, moves == 1 ? "" : "s");
  else ImGui::TextDisabled("drag it on the map while it flies to move it");
}

// Nothing selected: every aircraft's mode, opinion and attention at the moment shown.
void live_table(const EditorState& e) {
  const auto& list = e.doc.scenario.aircraft;
  if (list.empty()) {
    ImGui::TextDisabled("no aircraft yet: press A, click a start, then a target");
    return;
  }
  ImGui::TextDisabled("select an aircraft (on the map or in the list) to edit it");
  if (!e.run.problem.empty() || e.run.history.aircraft() != list.size()) return;
  ImGui::Text("at t = %.2f s:", shown_time(e.run));
  if (!ImGui::BeginTable("##live", 4, ImGuiTableFlags_SizingStretchProp | ImGuiTableFlags_ScrollY)) return;
  ImGui::TableSetupScrollFreeze(0, 1);
  ImGui::TableSetupColumn("aircraft");
  ImGui::TableSetupColumn("mode");
  ImGui::TableSetupColumn("z");
  ImGui::TableSetupColumn("u (1/s)");
  ImGui::TableHeadersRow();
  ImGuiListClipper clipper;
  clipper.Begin(static_cast<int>(list.size()));
  while (clipper.Step())
    for (int row = clipper.DisplayStart; row < clipper.DisplayEnd; ++row) {
      const std::size_t i = static_cast<std::size_t>(row);
      const LiveValues v = live_values(e.run, i);
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextColored(aircraft_colour(i), "%s", list[i].name.c_str());
      ImGui::TableNextColumn();
      ImGui::TextColored(on_panel(render::mode_colour(v.mode)), "%s", mode_name(v.mode));
      ImGui::TableNextColumn();
      ImGui::Text("%+.3f", v.opinion);
      ImGui::TableNextColumn();
      ImGui::Text("%.3f", v.attention);
    }
  ImGui::EndTable();
}

}  // namespace

void draw_tools(EditorState& e) {
  MapInteraction& m = e.map;
  const bool adding = m.tool == Tool::add_aircraft;
  if (ImGui::RadioButton("Select / drag", !adding)) m.tool = Tool::select, m.pending_start.reset();
  mark_item("Select / drag");
  tooltip_for_last("click an aircraft, its start (circle) or target (square); drag to move; "
                   "drag a flying aircraft to put it elsewhere; drag empty space or right-drag "
                   "to pan; wheel zooms");
  ImGui::SameLine();
  if (ImGui::RadioButton("Add aircraft (A)", adding)) m.tool = Tool::add_aircraft;
  mark_item("Add aircraft (A)");
  tooltip_for_last("click the start, then the target; repeat for more; Esc stops");
  ImGui::Checkbox("snap to grid", &m.snap);
  mark_item("snap to grid");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90 * e.ui_scale);
  const double lo = 0.01, hi = 1000.0;
  ImGui::DragScalar("grid", ImGuiDataType_Double, &m.grid, 0.05f, &lo, &hi, "%.2f m",
                    ImGuiSliderFlags_AlwaysClamp);
  mark_item("grid");
}

void draw_aircraft_panel(EditorState& e) {
  Scenario& s = e.doc.scenario;
  char header[64];
  std::snprintf(header, sizeof header, "Aircraft (%zu)###aircraft", s.aircraft.size());
  if (!ImGui::CollapsingHeader(header, ImGuiTreeNodeFlags_DefaultOpen)) return;
  const float rows = 5.0f;  // fixed, so that adding aircraft moves nothing below
  if (ImGui::BeginListBox("##list", ImVec2(-1, (rows + 0.3f) * ImGui::GetTextLineHeightWithSpacing()))) {
    ImGuiListClipper clipper;
    clipper.Begin(static_cast<int>(s.aircraft.size()));
    while (clipper.Step()) {
      for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
        const std::size_t k = static_cast<std::size_t>(i);
        ImGui::PushID(i);
        ImGui::PushStyleColor(ImGuiCol_Text, aircraft_colour(k));
        if (ImGui::Selectable(s.aircraft[k].name.c_str(), e.selected == i)) e.selected = i;
        ImGui::PopStyleColor();
        mark_item("list " + s.aircraft[k].name);
        ImGui::PopID();
      }
    }
    ImGui::EndListBox();
  }
  if (ImGui::Button("Add (A)")) e.map.tool = Tool::add_aircraft;
  mark_item("Add (A)");
  ImGui::SameLine();
  ImGui::BeginDisabled(e.selected < 0);
  if (ImGui::Button("Duplicate (Ctrl+D)")) duplicate_selected(e);
  mark_item("Duplicate (Ctrl+D)");
  ImGui::SameLine();
  if (ImGui::Button("Delete (Del)")) delete_selected(e);
  mark_item("Delete (Del)");
  ImGui::EndDisabled();
}

float inspector_height() {
  const ImGuiStyle& style = ImGui::GetStyle();
  const float fields = static_cast<float>(params_of(Section::aircraft).size());
  return fields * ImGui::GetFrameHeightWithSpacing() +
         static_cast<float>(lines_of_inspector() + 1) * ImGui::GetTextLineHeightWithSpacing() +
         style.ItemSpacing.y + 2 * style.WindowPadding.y;
}

void draw_inspector(EditorState& e) {
  ImGui::BeginChild("##inspector", ImVec2(0, inspector_height()), true);
  const Scenario& s = e.doc.scenario;
  if (e.selected < 0 || static_cast<std::size_t>(e.selected) >= s.aircraft.size()) {
    live_table(e);
    ImGui::EndChild();
    return;
  }
  const std::size_t i = static_cast<std::size_t>(e.selected);
  ImGui::PushItemWidth(-ImGui::CalcTextSize("heading  ").x - ImGui::GetFrameHeight() - 8 * e.ui_scale);
  edit_section(e.doc, Section::aircraft, i);  // the rows of [[aircraft]], each clamped to its rule
  ImGui::PopItemWidth();
  ImGui::Separator();
  live_readout(e, i);
  ImGui::EndChild();
}

}  // namespace sidestep::editor
