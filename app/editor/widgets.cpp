#include "widgets.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "imgui.h"
#include "imgui_stdlib.h"
#include "ui_marks.h"

namespace sidestep::editor {

namespace {

// Values shown with a few significant digits must not be rounded to them: a rounded
// 0.0004 would be 0, below a rule's bound.
constexpr ImGuiSliderFlags kClamped = ImGuiSliderFlags_AlwaysClamp | ImGuiSliderFlags_NoRoundToFormat;

// Per pixel: half a percent of the value, so that small and large values drag alike;
// an unbounded value (bias, weights) at least 0.01, a bounded one at least 0.001.
float drag_speed(double value, ValueRange range) {
  const double floor = range.lo == -std::numeric_limits<double>::max() ? 0.01 : 0.001;
  return static_cast<float>(std::max(0.005 * std::abs(value), floor));
}

}  // namespace

void tooltip_for_last(const char* text) {
  if (text && *text && ImGui::IsItemHovered()) ImGui::SetTooltip("%s", text);
}

bool edit_number(Document& doc, const char* label, double& value, ValueRange range,
                 const char* format, const char* tooltip) {
  double v = value;
  const bool changed = ImGui::DragScalar(label, ImGuiDataType_Double, &v, drag_speed(value, range),
                                         &range.lo, &range.hi, format, kClamped);
  mark_item(label);
  tooltip_for_last(tooltip);
  if (!changed || v == value || !std::isfinite(v)) return false;
  value = std::clamp(v, range.lo, range.hi);
  note_change(doc);
  return true;
}

bool edit_point(Document& doc, const char* label, Vec2& value, ValueRange range,
                const char* format, const char* tooltip) {
  double v[2] = {value[0], value[1]};
  const float speed = drag_speed(std::max(std::abs(value[0]), std::abs(value[1])), range);
  const bool changed = ImGui::DragScalarN(label, ImGuiDataType_Double, v, 2, speed, &range.lo,
                                          &range.hi, format, kClamped);
  mark_item(label);
  tooltip_for_last(tooltip);
  if (!changed || (v[0] == value[0] && v[1] == value[1]) || !std::isfinite(v[0]) ||
      !std::isfinite(v[1]))
    return false;
  value = {std::clamp(v[0], range.lo, range.hi), std::clamp(v[1], range.lo, range.hi)};
  note_change(doc);
  return true;
}

bool edit_flag(Document& doc, const char* label, bool& value, const char* tooltip) {
  bool v = value;
  const bool changed = ImGui::Checkbox(label, &v);
  mark_item(label);
  tooltip_for_last(tooltip);
  if (!changed) return false;
  value = v;
  note_change(doc);
  return true;
}

bool edit_whole(Document& doc, const char* label, unsigned long long& value, const char* tooltip) {
  static_assert(sizeof(unsigned long long) == sizeof(ImU64));
  ImU64 v = value;
  const ImU64 lo = 0, hi = std::numeric_limits<ImU64>::max();
  const bool changed = ImGui::DragScalar(label, ImGuiDataType_U64, &v, 1.0f, &lo, &hi, "%llu",
                                         ImGuiSliderFlags_AlwaysClamp);
  mark_item(label);
  tooltip_for_last(tooltip);
  if (!changed || v == value) return false;
  value = v;
  note_change(doc);
  return true;
}

bool edit_text(Document& doc, const char* label, std::string& value, const char* tooltip) {
  const bool changed = ImGui::InputText(label, &value);
  mark_item(label);
  tooltip_for_last(tooltip);
  if (changed) note_change(doc);
  return changed;
}

bool edit_choice(Document& doc, const char* label, std::span<const std::string_view> names,
                 ChoiceRefT<false> field, const char* tooltip) {
  bool changed = false;
  int index = field.get(field.field);
  const std::string shown(names[static_cast<std::size_t>(index)]);
  if (ImGui::BeginCombo(label, shown.c_str())) {
    for (std::size_t k = 0; k < names.size(); ++k) {
      const std::string name(names[k]);
      if (ImGui::Selectable(name.c_str(), static_cast<int>(k) == index) &&
          static_cast<int>(k) != index) {
        index = static_cast<int>(k);
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  mark_item(label);
  tooltip_for_last(tooltip);
  if (!changed) return false;
  field.set(field.field, index);
  note_change(doc);
  return true;
}

bool edit_maybe_infinite(Document& doc, const char* label, double& value, double finite_default,
                         ValueRange range, const char* format, const char* tooltip) {
  ImGui::PushID(label);
  bool finite = std::isfinite(value);
  bool changed = false;
  const bool toggled = ImGui::Checkbox("##finite", &finite);
  mark_item(std::string(label) + " finite");
  if (toggled) {
    value = finite ? std::clamp(finite_default, range.lo, range.hi) : kInf;
    note_change(doc);
    changed = true;
  }
  tooltip_for_last("unchecked: infinite (off)");
  ImGui::SameLine();
  if (finite) {
    changed |= edit_number(doc, label, value, range, format, tooltip);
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
                   double default_value, ValueRange range, const char* format,
                   const char* tooltip) {
  ImGui::PushID(label);
  bool set = value.has_value();
  bool changed = false;
  const bool toggled = ImGui::Checkbox("##set", &set);
  mark_item(std::string(label) + " set");
  if (toggled) {
    if (set) value = std::clamp(default_value, range.lo, range.hi);
    else value.reset();
    note_change(doc);
    changed = true;
  }
  tooltip_for_last("unchecked: the scenario's default");
  ImGui::SameLine();
  if (value) {
    changed |= edit_number(doc, label, *value, range, format, tooltip);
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
