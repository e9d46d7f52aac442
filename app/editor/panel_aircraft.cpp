// Tools, the aircraft list and the properties of the selected aircraft.
#include <algorithm>
#include <cstdio>

#include "editing.h"
#include "imgui.h"
#include "panels.h"
#include "param_widget.h"
#include "widgets.h"

namespace sidestep::editor {

void draw_tools(EditorState& e) {
  MapInteraction& m = e.map;
  const bool adding = m.tool == Tool::add_aircraft;
  if (ImGui::RadioButton("Select / drag", !adding)) m.tool = Tool::select, m.pending_start.reset();
  tooltip_for_last("click an aircraft, its start (circle) or target (square); drag to move; "
                   "drag empty space or right-drag to pan; wheel zooms");
  ImGui::SameLine();
  if (ImGui::RadioButton("Add aircraft (A)", adding)) m.tool = Tool::add_aircraft;
  tooltip_for_last("click the start, then the target; repeat for more; Esc stops");
  ImGui::Checkbox("snap to grid", &m.snap);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(90);
  const double lo = 0.01, hi = 1000.0;
  ImGui::DragScalar("grid", ImGuiDataType_Double, &m.grid, 0.05f, &lo, &hi, "%.2f m",
                    ImGuiSliderFlags_AlwaysClamp);
}

void draw_aircraft_panel(EditorState& e) {
  Scenario& s = e.doc.scenario;
  char header[64];
  std::snprintf(header, sizeof header, "Aircraft (%zu)###aircraft", s.aircraft.size());
  if (!ImGui::CollapsingHeader(header, ImGuiTreeNodeFlags_DefaultOpen)) return;
  const float rows = static_cast<float>(std::min<std::size_t>(s.aircraft.size(), 6));
  if (ImGui::BeginListBox("##list", ImVec2(-1, (rows + 0.3f) * ImGui::GetTextLineHeightWithSpacing()))) {
    ImGuiListClipper clipper;
    clipper.Begin(static_cast<int>(s.aircraft.size()));
    while (clipper.Step()) {
      for (int i = clipper.DisplayStart; i < clipper.DisplayEnd; ++i) {
        ImGui::PushID(i);
        if (ImGui::Selectable(s.aircraft[static_cast<std::size_t>(i)].name.c_str(), e.selected == i))
          e.selected = i;
        ImGui::PopID();
      }
    }
    ImGui::EndListBox();
  }
  if (ImGui::Button("Add (A)")) e.map.tool = Tool::add_aircraft;
  ImGui::SameLine();
  ImGui::BeginDisabled(e.selected < 0);
  if (ImGui::Button("Duplicate (Ctrl+D)")) duplicate_selected(e);
  ImGui::SameLine();
  if (ImGui::Button("Delete (Del)")) delete_selected(e);
  ImGui::EndDisabled();

  if (e.selected < 0) {
    ImGui::TextDisabled("select an aircraft to edit it");
    return;
  }
  ImGui::PushItemWidth(170);
  edit_section(e.doc, Section::aircraft, static_cast<std::size_t>(e.selected));
  ImGui::PopItemWidth();
}

}  // namespace sidestep::editor
