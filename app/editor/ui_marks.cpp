#include "ui_marks.h"

#include "imgui.h"

namespace sidestep::editor {

void begin_marks(UiMarks& m) {
  m.shown = std::move(m.drawing);
  m.drawing.clear();
}

std::string mark_name(std::string_view label) {
  if (const auto hashes = label.find("##"); hashes != std::string_view::npos) label = label.substr(0, hashes);
  std::string out;
  for (char c : label) {
    if (c == ' ' && (out.empty() || out.back() == ' ')) continue;
    out += c;
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

void mark_item(std::string_view label) {
  auto* marks = static_cast<UiMarks*>(ImGui::GetIO().UserData);
  if (!marks || !ImGui::IsItemVisible()) return;
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  marks->drawing[mark_name(label)] = {lo.x, lo.y, hi.x, hi.y};
}

std::optional<ScreenPoint> find_mark(const UiMarks& m, std::string_view name) {
  const auto it = m.shown.find(mark_name(name));
  if (it == m.shown.end()) return std::nullopt;
  const MarkRect& r = it->second;
  return ScreenPoint{(r.x0 + r.x1) / 2, (r.y0 + r.y1) / 2};
}

}  // namespace sidestep::editor
