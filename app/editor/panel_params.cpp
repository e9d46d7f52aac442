// The parameters panel: every model, opinion and simulation parameter of the file.
#include "core/opinion.h"
#include "imgui.h"
#include "imgui_stdlib.h"
#include "panels.h"
#include "widgets.h"

namespace sidestep::editor {

void draw_params_panel(EditorState& e) {
  Document& d = e.doc;
  Scenario& s = d.scenario;
  ImGui::PushItemWidth(150);
  if (ImGui::CollapsingHeader("Opinions", ImGuiTreeNodeFlags_DefaultOpen)) {
    OpinionParams& o = s.opinion;
    edit_flag(d, "opinions on", o.enabled, "off: the safety filter alone (the blocking baseline)");
    ImGui::SameLine();
    edit_flag(d, "communication", o.communication,
              "on: each aircraft knows the other's opinion; off: estimates it (E11)");
    edit_number(d, "d  damping", o.damping, 0.05, 0.0, 100.0, "%.3f 1/s", "d of E8");
    edit_number(d, "a  self weight", o.self_weight, 0.05, -100.0, 100.0, "%.3f",
                "a (the paper's alpha) of E8");
    edit_number(d, "gamma  other weight", o.other_weight, 0.05, -100.0, 100.0, "%.3f",
                "gamma of E8: weight of the other's opinion");
    edit_number(d, "k1  attention gain", o.k1, 0.05, 0.0, 100.0, "%.3f rad/s^2",
                "E9: u = k1 / (|beta_dot| + k2)");
    edit_number(d, "k2  attention offset", o.k2, 0.005, 1e-6, 100.0, "%.3f rad/s", "E9");
    edit_number(d, "kz  heading gain", o.kz, 0.1, 0.0, 1000.0, "%.2f",
                "E10: how strongly the opinion turns the nominal heading");
    edit_number(d, "estimate tau", o.estimate_tau, 0.005, 0.0, 100.0, "%.3f s",
                "low-pass time constant of the opinion estimate E11; 0: raw");
    ImGui::TextDisabled("critical attention u* = d/(a+|gamma|) = %.3f 1/s",
                        critical_attention(o));
  }
  if (ImGui::CollapsingHeader("Model", ImGuiTreeNodeFlags_DefaultOpen)) {
    ModelParams& m = s.model;
    edit_number(d, "r  safety radius", m.radius, 0.01, 0.01, 1e4, "%.3f m",
                "pairs must stay at least r apart");
    edit_number(d, "speed", m.speed, 0.01, 0.01, 1e4, "%.3f m/s", "v, default for every aircraft");
    edit_number(d, "CBF alpha", m.cbf_alpha, 0.01, 1e-3, 1e4, "%.3f 1/s", "class-K gain of the filter");
    edit_maybe_infinite(d, "heading gain", m.heading_gain, 5.0, 0.1, "%.2f 1/s",
                        "k of E2; inf: heading = safe heading every step (E3)");
    edit_number(d, "noise std", m.noise_std, 0.001, 0.0, 10.0, "%.4f rad",
                m.noise_per_sqrt_time ? "heading noise, rad/sqrt(s)" : "heading noise, rad per step");
    edit_number(d, "goal tolerance", m.goal_tolerance, 0.01, 1e-4, 1e4, "%.3f m",
                "arrival distance");
    edit_maybe_infinite(d, "max turn rate", m.max_turn_rate, 1.0, 0.05, "%.3f rad/s",
                        "heading-rate limit; unchecked: none");
    edit_maybe_infinite(d, "sensing radius", m.sensing_radius, 20.0, 0.5, "%.2f m",
                        "pairs farther apart do not interact; unchecked: all pairs");
  }
  if (ImGui::CollapsingHeader("Simulation")) {
    SimParams& p = s.sim;
    if (ImGui::InputText("name", &s.name)) note_change(d);
    edit_number(d, "dt", p.dt, 0.001, 1e-4, 1.0, "%.4f s", "integration step (restarts the run)");
    edit_number(d, "duration", p.duration, 1.0, 0.1, 1e6, "%.1f s",
                "stop even if not everyone has arrived");
    int seed = static_cast<int>(p.seed);
    if (ImGui::DragInt("seed", &seed, 1.0f, 0, 1 << 30)) {
      p.seed = static_cast<unsigned long long>(seed);
      note_change(d);
    }
  }
  ImGui::PopItemWidth();
}

}  // namespace sidestep::editor
