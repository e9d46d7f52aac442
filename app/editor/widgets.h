#pragma once
// Small ImGui widgets bound to scenario fields: each notes the change in the document
// so that a drag of a slider becomes one undo step and the live run follows it. The
// ranges clamp every drag and typed value (core/param_table.h's valid_range).
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "core/param_table.h"
#include "document.h"

namespace sidestep::editor {

// format: printf for the number with its unit, e.g. "%.4g m/s".
bool edit_number(Document& doc, const char* label, double& value, ValueRange range,
                 const char* format, const char* tooltip);
bool edit_point(Document& doc, const char* label, Vec2& value, ValueRange range,
                const char* format, const char* tooltip);
bool edit_flag(Document& doc, const char* label, bool& value, const char* tooltip);
bool edit_whole(Document& doc, const char* label, unsigned long long& value, const char* tooltip);
bool edit_text(Document& doc, const char* label, std::string& value, const char* tooltip);
// One of names, for an enum field.
bool edit_choice(Document& doc, const char* label, std::span<const std::string_view> names,
                 ChoiceRefT<false> field, const char* tooltip);
// A value that may be infinite (off): a checkbox for "finite" and the number.
bool edit_maybe_infinite(Document& doc, const char* label, double& value, double finite_default,
                         ValueRange range, const char* format, const char* tooltip);
// An optional value: a checkbox, then the number when set.
bool edit_optional(Document& doc, const char* label, std::optional<double>& value,
                   double default_value, ValueRange range, const char* format,
                   const char* tooltip);
void tooltip_for_last(const char* text);

}  // namespace sidestep::editor
