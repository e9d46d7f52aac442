// Play, pause, step, restart, speed and the timeline over the recorded history.
#include <algorithm>
#include <cstdio>

#include "imgui.h"
#include "panels.h"

namespace sidestep::editor {

namespace {

constexpr double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0};

}  // namespace

void draw_run_controls(EditorState& e) {
  LiveRun& r = e.run;
  if (!r.problem.empty()) {
    ImGui::TextColored(ImVec4(0.85f, 0.2f, 0.2f, 1), "Cannot run: %s", r.problem.c_str());
    return;
  }
  if (ImGui::Button(r.playing ? "Pause (Space)" : "Play (Space)", ImVec2(110, 0)))
    set_playing(r, !r.playing);
  ImGui::SameLine();
  if (ImGui::Button("Step (.)")) {
    r.playing = false;
    step_once(r);
  }
  ImGui::SameLine();
  if (ImGui::Button("Restart (R)")) restart(r);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80);
  char speed_text[32];
  std::snprintf(speed_text, sizeof speed_text, "%gx", r.speed);
  if (ImGui::BeginCombo("speed", speed_text)) {
    for (double s : kSpeeds) {
      char t[32];
      std::snprintf(t, sizeof t, "%gx", s);
      if (ImGui::Selectable(t, s == r.speed)) r.speed = s;
    }
    ImGui::EndCombo();
  }
  ImGui::SameLine();
  ImGui::Checkbox("ghost: filter only", &e.options.show_ghost);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the same scenario with opinions off, drawn faintly: blocking vs resolution");
  ImGui::SameLine();
  const std::size_t shown = shown_sample(r);
  const RunHistory& h = r.history;
  const double t = h.samples() ? h.live.time[shown] : 0.0;
  ImGui::Text("t = %.2f s", t);
  if (finished(r)) {
    ImGui::SameLine();
    ImGui::TextDisabled(all_arrived(r.state) ? "(all arrived)" : "(time limit)");
  }
  if (r.lagging) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(0.8f, 0.5f, 0.1f, 1), "slower than %gx", r.speed);
  }

  // The timeline: drag to look back; Play continues from the moment shown.
  int sample = static_cast<int>(shown);
  const int last = std::max(0, static_cast<int>(h.samples()) - 1);
  char label[64];
  std::snprintf(label, sizeof label, "%.2f s", t);
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderInt("##timeline", &sample, 0, last, label))
    scrub_to(r, static_cast<std::size_t>(sample));
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("recorded history: drag to scrub; Play or an edit continues from here");
}

}  // namespace sidestep::editor
