// The parameters panel: every [opinion], [model] and [sim] key of the parameter table
// (core/params.h), each widget clamped to its rule.
#include "core/opinion.h"
#include "imgui.h"
#include "panels.h"
#include "param_widget.h"
#include "ui_marks.h"

namespace sidestep::editor {

namespace {

bool header(const char* name, ImGuiTreeNodeFlags flags = 0) {
  const bool open = ImGui::CollapsingHeader(name, flags);
  mark_item(name);
  return open;
}

}  // namespace

void draw_params_panel(EditorState& e) {
  Document& d = e.doc;
  ImGui::PushItemWidth(150 * e.ui_scale);
  if (header("Opinions", ImGuiTreeNodeFlags_DefaultOpen)) {
    edit_section(d, Section::opinion);
    ImGui::TextDisabled("critical attention u* = d/(a+|gamma|) = %.3f 1/s",
                        critical_attention(d.scenario.opinion));
  }
  if (header("Model", ImGuiTreeNodeFlags_DefaultOpen)) edit_section(d, Section::model);
  if (header("Simulation")) {
    edit_section(d, Section::top);
    edit_section(d, Section::sim);
  }
  ImGui::PopItemWidth();
}

}  // namespace sidestep::editor
