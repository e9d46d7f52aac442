#include "param_widget.h"

#include <string>
#include <type_traits>
#include <variant>

#include "imgui.h"
#include "widgets.h"

namespace sidestep::editor {

bool edit_param(Document& doc, const Param& p, std::size_t aircraft) {
  Scenario& s = doc.scenario;
  const std::string label(p.key);
  std::string tooltip(p.help);
  if (!p.unit.empty() && p.unit != "-") tooltip.append(" (").append(p.unit).append(")");
  if (p.rule.is_restarting) tooltip += "; changing it restarts the run";
  const std::string format = p.unit.empty() || p.unit == "-" ? "%.4g" : "%.4g " + std::string(p.unit);
  const ValueRange range = valid_range(p, s, aircraft);
  return std::visit(
      [&](auto field) {
        using Field = decltype(field);
        const char* l = label.c_str();
        const char* tip = tooltip.c_str();
        if constexpr (std::is_same_v<Field, double*>) {
          if (p.rule.inf_ok)
            return edit_maybe_infinite(doc, l, *field, p.rule.finite_example, range, format.c_str(), tip);
          return edit_number(doc, l, *field, range, format.c_str(), tip);
        } else if constexpr (std::is_same_v<Field, std::optional<double>*>) {
          const double fallback = p.rule.absent_value ? p.rule.absent_value(s, aircraft) : 0.0;
          return edit_optional(doc, l, *field, fallback, range, format.c_str(), tip);
        } else if constexpr (std::is_same_v<Field, unsigned long long*>) {
          return edit_whole(doc, l, *field, tip);
        } else if constexpr (std::is_same_v<Field, bool*>) {
          return edit_flag(doc, l, *field, tip);
        } else if constexpr (std::is_same_v<Field, std::string*>) {
          return edit_text(doc, l, *field, tip);
        } else if constexpr (std::is_same_v<Field, Vec2*>) {
          return edit_point(doc, l, *field, range, format.c_str(), tip);
        } else {
          return edit_choice(doc, l, p.rule.choices, field, tip);
        }
      },
      p.field(s, aircraft));
}

void edit_section(Document& doc, Section section, std::size_t aircraft) {
  ImGui::PushID(static_cast<int>(section));  // model.speed and aircraft speed are two widgets
  for (const Param& p : params_of(section)) edit_param(doc, p, aircraft);
  ImGui::PopID();
}

}  // namespace sidestep::editor
