#pragma once
// Small ImGui widgets bound to scenario fields: each notes the change in the document
// so that a drag of a slider becomes one undo step and the live run follows it.
#include <optional>

#include "document.h"

namespace sidestep::editor {

// A number with a unit shown after it; min/max clamp what the user can enter.
bool edit_number(Document& doc, const char* label, double& value, double step, double min,
                 double max, const char* format, const char* tooltip);
bool edit_point(Document& doc, const char* label, Vec2& value, double step, const char* tooltip);
bool edit_flag(Document& doc, const char* label, bool& value, const char* tooltip);
// A value that may be infinite (off): a checkbox for "finite" and the number.
bool edit_maybe_infinite(Document& doc, const char* label, double& value, double finite_default,
                         double step, const char* format, const char* tooltip);
// An optional value: a checkbox, then the number when set.
bool edit_optional(Document& doc, const char* label, std::optional<double>& value,
                   double default_value, double step, double min, double max, const char* format,
                   const char* tooltip);
void tooltip_for_last(const char* text);

}  // namespace sidestep::editor
