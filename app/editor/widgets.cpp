#include "widgets.h"

#include <cmath>
#include <string>

#include "imgui.h"

namespace sidestep::editor {

void tooltip_for_last(const char* text) {
  if (text && *text && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

bool edit_number(Document& doc, const char* label, double& value, double step, double min,
                 double max, const char* format, const char* tooltip) {
  double v = value;
  const bool changed = ImGui::DragScalar(label, ImGuiDataType_Double, &v, static_cast<float>(step),
                                         &min, &max, format, ImGuiSliderFlags_AlwaysClamp);
  tooltip_for_last(tooltip);
  if (!changed || v == value || !std::isfinite(v)) return false;
  value = v;
  note_change(doc);
  return true;
}

bool edit_point(Document& doc, const char* label, Vec2& value, double step, const char* tooltip) {
  double v[2] = {value[0], value[1]};
  const double lo = -1e6, hi = 1e6;  // m
  const bool changed = ImGui::DragScalarN(label, ImGuiDataType_Double, v, 2,
                                          static_cast<float>(step), &lo, &hi, "%.2f m",
                                          ImGuiSliderFlags_AlwaysClamp);
  tooltip_for_last(tooltip);
  if (!changed || (v[0] == value[0] && v[1] == value[1])) return false;
  value = {v[0], v[1]};
  note_change(doc);
  return true;
}

bool edit_flag(Document& doc, const char* label, bool& value, const char* tooltip) {
  bool v = value;
  const bool changed = ImGui::Checkbox(label, &v);
  tooltip_for_last(tooltip);
  if (!changed) return false;
  value = v;
  note_change(doc);
  return true;
}

bool edit_maybe_infinite(Document& doc, const char* label, double& value, double finite_default,
                         double step, const char* format, const char* tooltip) {
  ImGui::PushID(label);
  bool finite = std::isfinite(value);
  bool changed = false;
  if (ImGui::Checkbox("##finite", &finite)) {
    value = finite ? finite_default : kInf;
    note_change(doc);
    changed = true;
  }
  tooltip_for_last("unchecked: infinite (off)");
  ImGui::SameLine();
  if (finite) {
    changed |= edit_number(doc, label, value, step, 1e-6, 1e6, format, tooltip);
  } else {
    ImGui::TextDisabled("inf");
    ImGui::SameLine();
    ImGui::TextUnformatted(label);
    tooltip_for_last(tooltip);
  }
  ImGui::PopID();
  return changed;
}

bool edit_optional(Document& doc, const char* label, std::optional<double>& value,
                   double default_value, double step, double min, double max, const char* format,
                   const char* tooltip) {
  ImGui::PushID(label);
  bool set = value.has_value();
  bool changed = false;
  if (ImGui::Checkbox("##set", &set)) {
    if (set) value = default_value;
    else value.reset();
    note_change(doc);
    changed = true;
  }
  tooltip_for_last("unchecked: the scenario's default");
  ImGui::SameLine();
  if (value) {
    changed |= edit_number(doc, label, *value, step, min, max, format, tooltip);
  } else {
    ImGui::TextDisabled("default");
    ImGui::SameLine();
    ImGui::TextUnformatted(label);
    tooltip_for_last(tooltip);
  }
  ImGui::PopID();
  return changed;
}

}  // namespace sidestep::editor
