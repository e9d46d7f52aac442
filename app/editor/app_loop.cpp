#include "app_loop.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <numeric>
#include <vector>

#define GLFW_INCLUDE_NONE  // GL comes from render/gl_api.h
#include <GLFW/glfw3.h>

#include "core/scenario_io.h"
#include "editing.h"
#include "editor_state.h"
#include "imgui.h"
#include "imgui_impl_glfw.h"
#include "imgui_impl_opengl3.h"
#include "map_draw.h"
#include "map_input.h"
#include "panels.h"
#include "render/renderer.h"
#include "screenshot.h"
#include "shortcuts.h"
#include "window.h"

namespace sidestep::editor {

namespace {

constexpr float kLeftPanelWidth = 400.0f;  // px at scale 1
constexpr float kRunBarHeight = 74.0f;     // px at scale 1, run controls without plots
constexpr float kPlotsHeight = 230.0f;     // px at scale 1, extra height for the plots
constexpr double kStepBudget = 0.010;      // s of wall time per frame for simulating

std::string sidestep_binary() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("sidestep") : (self.parent_path() / "sidestep").string();
}

// The left panel's width: its design width, but never more than a third of a small
// window (a large scale on a small screen).
float left_width(const EditorState& e, ImVec2 display) {
  return std::min(kLeftPanelWidth * e.ui_scale, std::max(200.0f, display.x / 3));
}

// Where the panels and the map go for a window of this size.
void lay_out(EditorState& e, const render::FontAtlas& font, ImVec2 display, float menu_height) {
  const float s = e.ui_scale, left = left_width(e, display);
  const float plots = e.options.show_plots ? std::min(kPlotsHeight * s, display.y * 0.3f) : 0.0f;
  const float bottom = kRunBarHeight * s + plots;
  set_map_area(e, font, left, menu_height, std::max(1.0f, display.x - left),
               std::max(1.0f, display.y - menu_height - bottom));
}

void panel_window(const char* name, ImVec2 pos, ImVec2 size) {
  ImGui::SetNextWindowPos(pos, ImGuiCond_Always);
  ImGui::SetNextWindowSize(size, ImGuiCond_Always);
  ImGui::Begin(name, nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoBringToFrontOnFocus | ImGuiWindowFlags_NoScrollbar |
                   ImGuiWindowFlags_NoScrollWithMouse);
}

void draw_ui(EditorState& e) {
  draw_menu_bar(e);
  const ImGuiIO& io = ImGui::GetIO();
  const float top = e.view.area_top, left = left_width(e, io.DisplaySize);
  // Left: tools, the aircraft and the inspector, each of a fixed height, then the
  // parameters in a region of their own that scrolls: selecting moves nothing.
  panel_window("Scenario", ImVec2(0, top), ImVec2(left, io.DisplaySize.y - top));
  draw_tools(e);
  ImGui::Separator();
  draw_aircraft_panel(e);
  draw_inspector(e);
  ImGui::BeginChild("##parameters", ImVec2(0, -ImGui::GetTextLineHeightWithSpacing()), false);
  draw_params_panel(e);
  ImGui::EndChild();
  ImGui::TextDisabled("F1: keys and mouse");
  ImGui::End();

  const float bottom_top = e.view.area_top + e.view.area_height;
  panel_window("Run", ImVec2(left, bottom_top), ImVec2(e.view.area_width, io.DisplaySize.y - bottom_top));
  draw_run_controls(e);
  if (e.options.show_plots) draw_plots(e);
  ImGui::End();
  draw_help(e);
  draw_dialogs(e);
}

// The scenario named on the command line: a file that does not exist says so, and
// Save will write it there.
void load_initial(EditorState& e, const AppConfig& c, int& exit_code) {
  e.doc = new_document(default_scenario(), "");
  e.doc.scenario.name = "new scenario";
  if (c.scenario_path.empty()) return;
  std::error_code ec;
  if (!std::filesystem::exists(c.scenario_path, ec)) {
    e.doc.path = c.scenario_path;
    set_error(e,
              c.scenario_path + " does not exist.\n\nThis is a new, empty scenario: add aircraft "
                                "(press A) and Save writes it there. To open another file, use "
                                "File > Open (Ctrl+O).",
              "File not found");
    set_status(e, "new file " + c.scenario_path + ": press A to add aircraft");
  } else if (std::string error = open_file(e.doc, c.scenario_path); !error.empty()) {
    std::fprintf(stderr, "sidestep-editor: %s\n", error.c_str());
    if (c.headless) exit_code = 2;
    else set_error(e, "Could not open " + c.scenario_path + ":\n" + error);
  } else {
    remember(e.recent, c.scenario_path);
  }
  adapt_to_scenario(e);
}

// Wall time per frame and in its parts (ms), for --stats.
struct FrameStats {
  std::vector<double> frame, simulate, map, swap;
  static double mean(const std::vector<double>& v) {
    return v.size() <= 10 ? 0.0 : std::accumulate(v.begin() + 10, v.end(), 0.0) / static_cast<double>(v.size() - 10);
  }
  void print(std::size_t aircraft) const {
    if (frame.size() <= 10) return;
    std::vector<double> v(frame.begin() + 10, frame.end());  // skip the warm-up frames
    std::sort(v.begin(), v.end());
    const double m = mean(frame);
    std::printf("frames %zu, aircraft %zu: mean %.2f ms (%.1f fps), median %.2f ms, p95 %.2f ms; "
                "per frame: simulate %.2f ms, map %.2f ms, swap %.2f ms\n",
                v.size(), aircraft, m, 1000.0 / m, v[v.size() / 2], v[v.size() * 95 / 100],
                mean(simulate), mean(map), mean(swap));
  }
};

double ms_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

void save_window(const render::Renderer& renderer, const std::string& path, int w, int h, bool headless,
                 EditorState& e, int& exit_code) {
  if (std::string error = save_screenshot(renderer.gl(), path, w, h); !error.empty()) {
    std::fprintf(stderr, "sidestep-editor: %s\n", error.c_str());
    if (headless) exit_code = 2;
    else set_error(e, "Screenshot not saved:\n" + error);
  } else if (!headless) {
    set_status(e, "saved a screenshot: " + path);
  }
}

}  // namespace

int run_app(const AppConfig& c) {
  EditorState e;
  e.recent = load_recent(c.has_script || !c.headless ? default_recent_store() : "");
  int exit_code = 0;
  load_initial(e, c, exit_code);
  if (exit_code) return exit_code;
  e.sidestep_binary = sidestep_binary();

  std::string error;
  WindowOptions wo;
  wo.width = c.width, wo.height = c.height, wo.exact_size = c.exact_size;
  wo.ui_scale = c.ui_scale, wo.vsync = !c.headless;
  const std::unique_ptr<AppWindow> window = AppWindow::open(wo, error);
  // The map is drawn by the project's renderer, loaded through GLFW's GL loader.
  // Declared after the window, it goes first (its GL objects need the context).
  std::unique_ptr<render::Renderer> renderer;
  if (window) {
    const std::vector<unsigned char> font = render::read_default_font(error);
    if (error.empty()) renderer = render::Renderer::create(glfwGetProcAddress, font, error);
  }
  if (!renderer) {
    std::fprintf(stderr, "sidestep-editor: %s\n", error.c_str());
    return 2;
  }
  e.ui_scale = window->ui_scale();
  ImGuiIO& io = ImGui::GetIO();
  io.UserData = &e.marks;

  ScriptRunner script(c.has_script ? &c.script : nullptr);
  FrameStats stats;
  std::string title;
  while (!e.quit) {
    // Idle and paused: sleep until an event (or 0.25 s, for ImGui's timers) instead of
    // redrawing as fast as llvmpipe allows.
    window->wait_or_poll(c.headless || e.run.playing || e.video.running, 0.25);
    const auto frame_start = std::chrono::steady_clock::now();  // work only, not waiting
    if (glfwWindowShouldClose(window->glfw())) {
      glfwSetWindowShouldClose(window->glfw(), GLFW_FALSE);
      if (c.headless) e.quit = true;
      else request_quit(e);
    }
    if (const std::vector<std::string> dropped = window->take_dropped(); !dropped.empty())
      open_dropped(e, dropped);
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    window->apply_mouse_buttons();
    if (script.active()) script.feed_input(e, window->inbox());
    window->apply_key_taps();
    begin_marks(e.marks);
    ImGui::NewFrame();

    lay_out(e, renderer->font(), io.DisplaySize, ImGui::GetFrameHeight());
    if (e.options.fit_requested) {
      fit(e.view, e.doc.scenario);
      e.options.fit_requested = false;
    }
    std::string screenshot;
    script.run_actions(e, screenshot);

    if (e.run.generation != e.doc.generation) {
      sync_scenario(e.run, e.doc.scenario, e.doc.moves);
      e.run.generation = e.doc.generation;
      if (c.play && e.frame == 0) set_playing(e.run, true);
    }
    // The mouse acts on what the last frame showed (an aircraft under the cursor is
    // where the user saw it), then the run moves on.
    handle_map_mouse(e);
    auto t0 = std::chrono::steady_clock::now();
    if (e.map.drag != DragKind::aircraft) advance(e.run, io.DeltaTime, kStepBudget);
    stats.simulate.push_back(ms_since(t0));
    std::string video_message;
    bool video_error = false;
    if (take_video_result(e.video, video_message, video_error)) {
      if (video_error) set_error(e, video_message);
      else set_status(e, video_message);
    }

    draw_ui(e);
    if (e.options.show_ghost && !e.run.ghost_on) {  // turned on for a crowd: from t = 0
      e.run.ghost_on = true;
      restart(e.run);
    }
    handle_shortcuts(e);
    commit_when_idle(e, io.MouseDown[0] || io.MouseDown[1] || io.MouseDown[2], ImGui::IsAnyItemActive());
    clamp_selection(e);
    draw_map_overlays(e);

    ImGui::Render();
    int fb_w = 0, fb_h = 0;
    glfwGetFramebufferSize(window->glfw(), &fb_w, &fb_h);
    t0 = std::chrono::steady_clock::now();
    draw_map(e, *renderer, fb_w, fb_h, io.DisplayFramebufferScale.x);
    stats.map.push_back(ms_since(t0));
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    ++e.frame;
    script.end_frame();
    const bool last_frame = (c.frames > 0 && e.frame >= c.frames && script.done()) ||
                            (script.active() && c.frames <= 0 && script.done());
    if (last_frame && !c.screenshot_path.empty()) screenshot = c.screenshot_path;
    if (!screenshot.empty()) save_window(*renderer, screenshot, fb_w, fb_h, true, e, exit_code);
    if (!e.screenshot_request.empty() && e.screenshot_delay-- <= 0) {
      save_window(*renderer, e.screenshot_request, fb_w, fb_h, false, e, exit_code);
      e.screenshot_request.clear();
    }
    t0 = std::chrono::steady_clock::now();
    glfwSwapBuffers(window->glfw());
    stats.swap.push_back(ms_since(t0));
    if (last_frame) e.quit = true;

    const double ms = ms_since(frame_start);
    stats.frame.push_back(ms);
    e.frame_ms = e.frame_ms == 0.0 ? ms : 0.95 * e.frame_ms + 0.05 * ms;
    const std::string want = "sidestep-editor - " +
                             (e.doc.path.empty() ? std::string("new scenario") : e.doc.path) +
                             (is_dirty(e.doc) ? " *" : "");
    if (want != title) glfwSetWindowTitle(window->glfw(), (title = want).c_str());
  }
  if (c.stats) stats.print(e.doc.scenario.aircraft.size());
  if (e.video.worker.joinable()) e.video.worker.join();  // an export finishes before we leave
  std::string video_message;
  bool video_error = false;
  if (take_video_result(e.video, video_message, video_error) && video_error) {
    std::fprintf(stderr, "sidestep-editor: %s\n", video_message.c_str());
    if (c.headless) exit_code = 2;
  }
  if (script.failures() > 0 && exit_code == 0) exit_code = 1;
  renderer.reset();  // its GL objects go while the context is still current; the window after
  return exit_code;
}

}  // namespace sidestep::editor
