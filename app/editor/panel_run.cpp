// Play, pause, step, restart, speed and the timeline over the recorded history.
#include <algorithm>
#include <cstdio>

#include "imgui.h"
#include "panels.h"
#include "ui_marks.h"

namespace sidestep::editor {

namespace {

constexpr double kSpeeds[] = {0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0};

bool button(const char* label, ImVec2 size = ImVec2(0, 0)) {
  const bool pressed = ImGui::Button(label, size);
  mark_item(label);
  return pressed;
}

// Ticks on the timeline where aircraft were moved by hand.
void move_ticks(const EditorState& e, ImVec2 lo, ImVec2 hi) {
  const RunHistory& h = e.run.history;
  if (e.doc.moves.empty() || h.samples() < 2) return;
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const float grab = ImGui::GetStyle().GrabMinSize;
  for (const Perturbation& p : e.doc.moves) {
    const auto at = std::lower_bound(h.step.begin(), h.step.end(), p.step);
    if (at == h.step.end()) continue;
    const float f = static_cast<float>(at - h.step.begin()) / static_cast<float>(h.samples() - 1);
    const float x = lo.x + grab / 2 + f * (hi.x - lo.x - grab);
    dl->AddTriangleFilled({x - 5 * e.ui_scale, lo.y}, {x + 5 * e.ui_scale, lo.y}, {x, lo.y + 7 * e.ui_scale},
                          IM_COL32(242, 142, 43, 255));
  }
}

}  // namespace

void draw_run_controls(EditorState& e) {
  LiveRun& r = e.run;
  if (!r.problem.empty()) {
    ImGui::TextColored(ImVec4(1.0f, 0.45f, 0.45f, 1), "Cannot run: %s", r.problem.c_str());
    mark_item("cannot run");
    return;
  }
  if (button(r.playing ? "Pause (Space)" : "Play (Space)", ImVec2(130 * e.ui_scale, 0)))
    set_playing(r, !r.playing);
  ImGui::SameLine();
  if (button("Step (.)")) {
    r.playing = false;
    step_once(r);
  }
  ImGui::SameLine();
  if (button("Restart (R)")) restart(r);
  ImGui::SameLine();
  if (button("Longest spell")) {  // where to look: scrub there and select whose it is
    const RecordedSpell spell = longest_recorded_spell(r.history);
    if (spell.aircraft < 0) {
      set_status(e, "no aircraft has blocked in the recorded run");
    } else {
      scrub_to(r, spell.first);
      e.selected = spell.aircraft;
      const double dt = r.scenario.sim.dt;  // s
      char text[160];
      std::snprintf(text, sizeof text, "longest spell: %s, %.2f s from %.2f s",
                    r.scenario.aircraft[static_cast<std::size_t>(spell.aircraft)].name.c_str(),
                    static_cast<double>(spell.samples) * r.history.steps_per_sample * dt,
                    static_cast<double>(r.history.step[spell.first]) * dt);
      set_status(e, text);
    }
  }
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("scrub to the longest blocking spell recorded so far and select its aircraft "
                      "(sidestep inspect --longest prints it step by step)");
  ImGui::SameLine();
  ImGui::SetNextItemWidth(80 * e.ui_scale);
  char speed_text[32];
  std::snprintf(speed_text, sizeof speed_text, "%gx", r.speed);
  if (ImGui::BeginCombo("speed", speed_text)) {
    for (double s : kSpeeds) {
      char t[32];
      std::snprintf(t, sizeof t, "%gx", s);
      if (ImGui::Selectable(t, s == r.speed)) r.speed = s;
      mark_item(std::string("speed ") + t);
    }
    ImGui::EndCombo();
  }
  mark_item("speed");
  ImGui::SameLine();
  ImGui::Checkbox("ghost: filter only", &e.options.show_ghost);
  mark_item("ghost: filter only");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("the same scenario with opinions off, drawn faintly: blocking vs resolution");
  ImGui::SameLine();
  const std::size_t shown = shown_sample(r);
  const RunHistory& h = r.history;
  const double t = shown_time(r);
  ImGui::Text("t = %.2f s", t);
  if (r.view >= 0 && r.playing) {
    ImGui::SameLine();
    ImGui::TextDisabled("(replaying the recording)");
  } else if (finished(r)) {
    ImGui::SameLine();
    ImGui::TextDisabled(all_arrived(r.state) ? "(all arrived: Space replays)"
                                             : "(time limit: Space replays)");
  }
  if (r.lagging) {
    ImGui::SameLine();
    ImGui::TextColored(ImVec4(1.0f, 0.65f, 0.3f, 1), "slower than %gx", r.speed);
  }

  // The timeline: drag to look back; Play replays from there, an edit continues from there.
  int sample = static_cast<int>(shown);
  const int last = std::max(0, static_cast<int>(h.samples()) - 1);
  char label[64];
  std::snprintf(label, sizeof label, "%.2f s of %.2f s", t, recorded_time(r));
  ImGui::SetNextItemWidth(-1);
  if (ImGui::SliderInt("##timeline", &sample, 0, last, label))
    scrub_to(r, static_cast<std::size_t>(sample));
  mark_item("timeline");
  move_ticks(e, ImGui::GetItemRectMin(), ImGui::GetItemRectMax());
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("recorded history: drag to scrub; Play replays from here, an edit continues "
                      "from here (orange ticks: aircraft moved by hand)");
}

}  // namespace sidestep::editor
