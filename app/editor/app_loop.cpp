#include "app_loop.h"

#include <unistd.h>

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

namespace sidestep::editor {

namespace {

constexpr float kLeftPanelWidth = 370.0f;  // px
constexpr float kRunBarHeight = 66.0f;     // px, run controls without plots
constexpr float kPlotsHeight = 230.0f;     // px, extra height for the plots
constexpr double kStepBudget = 0.010;      // s of wall time per frame for simulating

void glfw_error(int code, const char* text) { std::fprintf(stderr, "GLFW error %d: %s\n", code, text); }

std::string sidestep_binary() {
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("sidestep") : (self.parent_path() / "sidestep").string();
}

// Where the panels and the map go for a window of this size.
void lay_out(EditorState& e, const render::FontAtlas& font, ImVec2 display, float menu_height) {
  const float bottom = kRunBarHeight + (e.options.show_plots ? kPlotsHeight : 0.0f);
  set_map_area(e, font, kLeftPanelWidth, menu_height, std::max(1.0f, display.x - kLeftPanelWidth),
               std::max(1.0f, display.y - menu_height - bottom));
}

void panel_window(const char* name, ImVec2 pos, ImVec2 size) {
  ImGui::SetNextWindowPos(pos, ImGuiCond_Always);
  ImGui::SetNextWindowSize(size, ImGuiCond_Always);
  ImGui::Begin(name, nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_NoBringToFrontOnFocus);
}

void draw_help(bool& open) {
  if (!open) return;
  ImGui::SetNextWindowPos(ImVec2(420, 80), ImGuiCond_Appearing);
  if (ImGui::Begin("Keys and mouse (F1)", &open, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::TextUnformatted(
        "Map:   click an aircraft, start (circle) or target (square) to select it;\n"
        "       drag a start or a target to move it; drag empty space or right-drag to pan;\n"
        "       mouse wheel zooms.  A: add aircraft (click a start, then its target;\n"
        "       repeat for more; Esc stops).\n"
        "Keys:  Space play/pause   .  step   R restart   F fit   G ghost run\n"
        "       Del delete   Ctrl+D duplicate   Ctrl+Z undo   Ctrl+Y redo\n"
        "       Ctrl+S save   Ctrl+Shift+S save as   Ctrl+O open   Ctrl+N new   Ctrl+E export\n"
        "Editing while running: moving a start, adding or deleting an aircraft restarts\n"
        "the run; any other change continues from the moment shown.");
  }
  ImGui::End();
}

void draw_ui(EditorState& e, bool& help) {
  draw_menu_bar(e);
  const ImGuiIO& io = ImGui::GetIO();
  const float top = e.view.area_top;
  panel_window("Scenario", ImVec2(0, top), ImVec2(kLeftPanelWidth, io.DisplaySize.y - top));
  draw_tools(e);
  ImGui::Separator();
  draw_aircraft_panel(e);
  draw_params_panel(e);
  ImGui::Spacing();
  ImGui::TextDisabled("F1: keys and mouse");
  ImGui::End();

  const float bottom_top = e.view.area_top + e.view.area_height;
  panel_window("Run", ImVec2(kLeftPanelWidth, bottom_top),
               ImVec2(e.view.area_width, io.DisplaySize.y - bottom_top));
  draw_run_controls(e);
  if (e.options.show_plots) draw_plots(e);
  ImGui::End();
  draw_help(help);
  draw_dialogs(e);
}

// Script input replaces the (absent) real mouse and keyboard for its frames.
struct ScriptInput {
  ImVec2 mouse{-1, -1};
  int held_key = -1;
};

void apply_script_input(const ScriptFrame& f, const MapView& view, ScriptInput& s) {
  ImGuiIO& io = ImGui::GetIO();
  if (f.pointer.coord == Coord::world) {
    const ScreenPoint p = to_screen(view, {f.pointer.x, f.pointer.y});
    s.mouse = ImVec2(p.x, p.y);
  } else if (f.pointer.coord == Coord::screen) {
    s.mouse = ImVec2(static_cast<float>(f.pointer.x), static_cast<float>(f.pointer.y));
  }
  io.MousePos = s.mouse;
  for (int b = 0; b < 3; ++b) io.MouseDown[b] = f.pointer.down[b];
  io.MouseWheel += f.wheel;
  if (s.held_key >= 0) io.KeysDown[s.held_key] = false;
  s.held_key = f.key;
  if (f.key >= 0) io.KeysDown[f.key] = true;
  io.KeyCtrl = f.ctrl;
  io.KeyShift = f.shift;
}

std::string joined(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

// Runs a script command; returns false if an expectation failed (printed on stderr).
bool run_action(EditorState& e, const ScriptAction& a, std::string& screenshot) {
  const std::string arg = joined(a.args);
  if (a.verb == "set") {
    const std::string value = joined({a.args.begin() + 1, a.args.end()});
    if (std::string error = set_value(e, a.args[0], value); !error.empty()) set_error(e, error);
  } else if (a.verb == "open") {
    e.dialogs.pending = PendingAction::open;  // scripts never wait for the prompt
    e.dialogs.pending_path = arg;
    perform_pending(e);
  } else if (a.verb == "save") {
    save(e, arg);
  } else if (a.verb == "screenshot") {
    screenshot = arg;
  } else if (a.verb == "export") {
    if (std::string error = start_video_export(e.video, e.sidestep_binary, e.doc.scenario, arg, true);
        !error.empty())
      set_error(e, error);
  } else if (a.verb == "quit") {
    e.quit = true;
  } else if (a.verb == "expect") {
    const std::string& what = a.args[0];
    const std::string rest = joined({a.args.begin() + 1, a.args.end()});
    bool ok = false;
    std::string seen;
    if (what == "error") {
      ok = !e.dialogs.error.empty() && e.dialogs.error.find(rest) != std::string::npos;
      seen = e.dialogs.error.empty() ? "no error shown" : "error: " + e.dialogs.error;
    } else if (what == "no-error") {
      ok = e.dialogs.error.empty();
      seen = "error: " + e.dialogs.error;
    } else if (what == "aircraft") {
      ok = std::to_string(e.doc.scenario.aircraft.size()) == rest;
      seen = std::to_string(e.doc.scenario.aircraft.size()) + " aircraft";
    } else if (what == "prompt") {
      ok = e.dialogs.ask_unsaved;
      seen = "no unsaved-changes prompt";
    } else if (what == "dirty" || what == "clean") {
      ok = is_dirty(e.doc) == (what == "dirty");
      seen = is_dirty(e.doc) ? "unsaved changes" : "no unsaved changes";
    } else {
      seen = "unknown expectation '" + what + "'";
    }
    if (!ok) std::fprintf(stderr, "%s: expect %s failed (%s)\n", a.where.c_str(), arg.c_str(), seen.c_str());
    return ok;
  }
  return true;
}

void load_file(EditorState& e, const AppConfig& c, int& exit_code);

void load_initial(EditorState& e, const AppConfig& c, int& exit_code) {
  e.doc = new_document(default_scenario(), "");
  e.doc.scenario.name = "new scenario";
  if (c.scenario_path.empty()) return;
  load_file(e, c, exit_code);
  adapt_to_scenario(e);
}

void load_file(EditorState& e, const AppConfig& c, int& exit_code) {
  std::error_code ec;
  if (!std::filesystem::exists(c.scenario_path, ec)) {
    e.doc.path = c.scenario_path;
    e.status = "new file " + c.scenario_path + ": press A to add aircraft";
    return;
  }
  if (std::string error = open_file(e.doc, c.scenario_path); !error.empty()) {
    std::fprintf(stderr, "sidestep-editor: %s\n", error.c_str());
    if (c.headless) exit_code = 2;
    else set_error(e, "Could not open " + c.scenario_path + ":\n" + error);
  }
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

}  // namespace

int run_app(const AppConfig& c) {
  EditorState e;
  int exit_code = 0;
  load_initial(e, c, exit_code);
  if (exit_code) return exit_code;
  e.sidestep_binary = sidestep_binary();

  glfwSetErrorCallback(glfw_error);
  if (!glfwInit()) {
    std::fprintf(stderr, "sidestep-editor: cannot open a window (no display? try xvfb-run)\n");
    return 2;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  GLFWwindow* window = glfwCreateWindow(c.width, c.height, "sidestep-editor", nullptr, nullptr);
  if (!window) {
    std::fprintf(stderr, "sidestep-editor: cannot create an OpenGL 3.3 core window\n");
    glfwTerminate();
    return 2;
  }
  glfwMakeContextCurrent(window);
  glfwSwapInterval(c.headless ? 0 : 1);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // fixed layout: no imgui.ini left in the working folder
  ImGui::StyleColorsDark();
  ImGui_ImplGlfw_InitForOpenGL(window, true);
  ImGui_ImplOpenGL3_Init("#version 330 core");
  ImGuiStyle& style = ImGui::GetStyle();
  style.Colors[ImGuiCol_WindowBg].w = 1.0f;  // opaque panels: the map never shows through

  // The map is drawn by the project's renderer, loaded through GLFW's GL loader.
  std::string error;
  const std::vector<unsigned char> font = render::read_default_font(error);
  std::unique_ptr<render::Renderer> renderer;
  if (error.empty()) renderer = render::Renderer::create(glfwGetProcAddress, font, error);
  if (!renderer) {
    std::fprintf(stderr, "sidestep-editor: the renderer could not start: %s\n", error.c_str());
    ImGui_ImplOpenGL3_Shutdown();
    ImGui_ImplGlfw_Shutdown();
    ImGui::DestroyContext();
    glfwDestroyWindow(window);
    glfwTerminate();
    return 2;
  }

  e.run.generation = ~0ull;
  bool help = false;
  ScriptInput script_input;
  FrameStats stats;
  std::string title;
  while (!e.quit) {
    // Idle and paused: sleep until an event (or 0.25 s, for ImGui's timers) instead of
    // redrawing as fast as llvmpipe allows.
    if (!c.headless && !e.run.playing && !e.video.running) glfwWaitEventsTimeout(0.25);
    else glfwPollEvents();
    const auto frame_start = std::chrono::steady_clock::now();  // work only, not waiting
    if (glfwWindowShouldClose(window)) {
      glfwSetWindowShouldClose(window, GLFW_FALSE);
      if (c.headless) e.quit = true;
      else request_quit(e);
    }
    ImGui_ImplOpenGL3_NewFrame();
    ImGui_ImplGlfw_NewFrame();
    const std::size_t k = static_cast<std::size_t>(e.frame);
    const bool scripted = c.has_script && k < c.script.frames.size();
    if (c.has_script) apply_script_input(scripted ? c.script.frames[k] : ScriptFrame{}, e.view, script_input);
    ImGui::NewFrame();
    if (ImGui::IsKeyPressed(GLFW_KEY_F1, false)) help = !help;

    lay_out(e, renderer->font(), io.DisplaySize, ImGui::GetFrameHeight());
    if (e.options.fit_requested) {
      fit(e.view, e.doc.scenario);
      e.options.fit_requested = false;
    }
    std::string screenshot;
    if (scripted)
      for (const ScriptAction& a : c.script.frames[k].actions)
        if (!run_action(e, a, screenshot)) exit_code = 1;

    if (e.run.generation != e.doc.generation) {
      sync_scenario(e.run, e.doc.scenario);
      e.run.generation = e.doc.generation;
      if (c.play && e.frame == 0) set_playing(e.run, true);
    }
    auto t0 = std::chrono::steady_clock::now();
    advance(e.run, io.DeltaTime, kStepBudget);
    stats.simulate.push_back(ms_since(t0));
    std::string video_message;
    bool video_error = false;
    if (take_video_result(e.video, video_message, video_error)) {
      if (video_error) set_error(e, video_message);
      else e.status = video_message;
    }

    draw_ui(e, help);
    if (e.options.show_ghost && !e.run.ghost_on) {  // turned on for a crowd: from t = 0
      e.run.ghost_on = true;
      restart(e.run);
    }
    handle_map_mouse(e);
    handle_shortcuts(e);
    commit_when_idle(e, io.MouseDown[0] || io.MouseDown[1] || io.MouseDown[2], ImGui::IsAnyItemActive());
    clamp_selection(e);
    draw_map_overlays(e);

    ImGui::Render();
    int fb_w = 0, fb_h = 0;
    glfwGetFramebufferSize(window, &fb_w, &fb_h);
    t0 = std::chrono::steady_clock::now();
    draw_map(e, *renderer, fb_w, fb_h);
    stats.map.push_back(ms_since(t0));
    ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());

    ++e.frame;
    const bool last_frame = (c.frames > 0 && e.frame >= c.frames &&
                             (!c.has_script || e.frame >= static_cast<long long>(c.script.frames.size()))) ||
                            (c.has_script && c.frames <= 0 && e.frame > static_cast<long long>(c.script.frames.size()));
    if (last_frame && !c.screenshot_path.empty()) screenshot = c.screenshot_path;
    if (!screenshot.empty()) {
      if (std::string error = save_screenshot(renderer->gl(), screenshot, fb_w, fb_h); !error.empty()) {
        std::fprintf(stderr, "sidestep-editor: %s\n", error.c_str());
        exit_code = 2;
      }
    }
    t0 = std::chrono::steady_clock::now();
    glfwSwapBuffers(window);
    stats.swap.push_back(ms_since(t0));
    if (last_frame) e.quit = true;

    const double ms = ms_since(frame_start);
    stats.frame.push_back(ms);
    e.frame_ms = e.frame_ms == 0.0 ? ms : 0.95 * e.frame_ms + 0.05 * ms;
    const std::string want = "sidestep-editor - " +
                             (e.doc.path.empty() ? std::string("new scenario") : e.doc.path) +
                             (is_dirty(e.doc) ? " *" : "");
    if (want != title) glfwSetWindowTitle(window, (title = want).c_str());
  }
  if (c.stats) stats.print(e.doc.scenario.aircraft.size());
  if (e.video.worker.joinable()) e.video.worker.join();  // an export finishes before we leave
  std::string video_message;
  bool video_error = false;
  if (take_video_result(e.video, video_message, video_error) && video_error) {
    std::fprintf(stderr, "sidestep-editor: %s\n", video_message.c_str());
    if (c.headless) exit_code = 2;
  }

  renderer.reset();  // its GL objects go while the context is still current
  ImGui_ImplOpenGL3_Shutdown();
  ImGui_ImplGlfw_Shutdown();
  ImGui::DestroyContext();
  glfwDestroyWindow(window);
  glfwTerminate();
  return exit_code;
}

}  // namespace sidestep::editor
