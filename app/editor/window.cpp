#include "window.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#define GLFW_INCLUDE_NONE  // GL comes from render/gl_api.h
#include <GLFW/glfw3.h>

#include "imgui.h"
#include "imgui_impl_glfw.h"
#include "imgui_impl_opengl3.h"
#include "render/font_atlas.h"
#include "render/palette.h"

namespace sidestep::editor {

namespace {

constexpr float kFontPixels = 15.0f;  // px at scale 1: DejaVu Sans, readable at a glance

void glfw_error(int code, const char* text) { std::fprintf(stderr, "GLFW error %d: %s\n", code, text); }

WindowInbox& inbox_of(GLFWwindow* w) { return *static_cast<WindowInbox*>(glfwGetWindowUserPointer(w)); }

void on_drop(GLFWwindow* w, int count, const char** paths) {
  for (int k = 0; k < count; ++k) inbox_of(w).dropped.emplace_back(paths[k]);
}

// Installed before ImGui's, which calls these first and then updates io.
void on_key(GLFWwindow* w, int key, int, int action, int mods) {
  if (action == GLFW_PRESS && key >= 0) inbox_of(w).taps.push_back({key, mods});
  inbox_of(w).input = true;
}
void on_button(GLFWwindow* w, int button, int action, int) {
  if (button >= 0 && button < 3) inbox_of(w).buttons.push_back({button, action == GLFW_PRESS});
  inbox_of(w).input = true;
}
void on_scroll(GLFWwindow* w, double, double) { inbox_of(w).input = true; }
void on_char(GLFWwindow* w, unsigned) { inbox_of(w).input = true; }
void on_motion(GLFWwindow* w, double, double) { inbox_of(w).input = true; }

void style_for(float scale) {
  ImGui::StyleColorsDark();
  ImGuiStyle& style = ImGui::GetStyle();
  const render::Rgba bg = render::palette::dark_panel;  // the colour the label contrast is checked on
  style.Colors[ImGuiCol_WindowBg] = ImVec4(bg.r / 255.0f, bg.g / 255.0f, bg.b / 255.0f, 1.0f);
  style.ScaleAllSizes(scale);
}

}  // namespace

std::unique_ptr<AppWindow> AppWindow::open(const WindowOptions& o, std::string& error) {
  std::unique_ptr<AppWindow> w(new AppWindow);
  glfwSetErrorCallback(glfw_error);
  if (!(w->glfw_ = glfwInit())) {
    error = "cannot open a window (no display? try xvfb-run)";
    return nullptr;
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  // Without --size the window grows with the monitor's content scale, like its text.
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, o.exact_size ? GLFW_FALSE : GLFW_TRUE);
  w->window_ = glfwCreateWindow(o.width, o.height, "sidestep-editor", nullptr, nullptr);
  if (!w->window_) {
    error = "cannot create an OpenGL 3.3 core window";
    return nullptr;
  }
  glfwMakeContextCurrent(w->window_);
  glfwSwapInterval(o.vsync ? 1 : 0);
  glfwSetWindowUserPointer(w->window_, &w->inbox_);
  glfwSetDropCallback(w->window_, on_drop);
  glfwSetKeyCallback(w->window_, on_key);
  glfwSetMouseButtonCallback(w->window_, on_button);
  glfwSetScrollCallback(w->window_, on_scroll);
  glfwSetCharCallback(w->window_, on_char);
  glfwSetCursorPosCallback(w->window_, on_motion);

  // HiDPI: the content scale says how many pixels a UI unit wants (X11: Xft.dpi / 96);
  // where the framebuffer is already larger than the window (macOS), that part is the
  // framebuffer's and not ours.
  float sx = 1.0f, sy = 1.0f;
  glfwGetWindowContentScale(w->window_, &sx, &sy);
  int ww = 1, wh = 1, fw = 1, fh = 1;
  glfwGetWindowSize(w->window_, &ww, &wh);
  glfwGetFramebufferSize(w->window_, &fw, &fh);
  const float framebuffer_scale = ww > 0 ? static_cast<float>(fw) / static_cast<float>(ww) : 1.0f;
  w->ui_scale_ = o.ui_scale > 0 ? o.ui_scale : std::clamp(std::max(sx, sy) / framebuffer_scale, 1.0f, 4.0f);

  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  w->imgui_ = true;
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // fixed layout: no imgui.ini left in the working folder
  style_for(w->ui_scale_);
  w->font_ = render::read_default_font(error);
  if (!error.empty()) return nullptr;
  ImFontConfig config;
  config.FontDataOwnedByAtlas = false;  // font_ outlives the atlas
  if (!io.Fonts->AddFontFromMemoryTTF(w->font_.data(), static_cast<int>(w->font_.size()),
                                      std::round(kFontPixels * w->ui_scale_), &config)) {
    error = "ImGui could not load the font";
    return nullptr;
  }
  w->glfw_backend_ = ImGui_ImplGlfw_InitForOpenGL(w->window_, true);
  w->gl_backend_ = w->glfw_backend_ && ImGui_ImplOpenGL3_Init("#version 330 core");
  if (!w->gl_backend_) {
    error = "ImGui's GLFW/OpenGL 3 backends could not start";
    return nullptr;
  }
  return w;
}

AppWindow::~AppWindow() {
  if (gl_backend_) ImGui_ImplOpenGL3_Shutdown();
  if (glfw_backend_) ImGui_ImplGlfw_Shutdown();
  if (imgui_) ImGui::DestroyContext();
  if (window_) glfwDestroyWindow(window_);
  if (glfw_) glfwTerminate();
}

void AppWindow::apply_mouse_buttons() {
  ImGuiIO& io = ImGui::GetIO();
  bool seen[3] = {false, false, false};
  for (auto it = inbox_.buttons.begin(); it != inbox_.buttons.end();) {
    if (seen[it->button]) {
      ++it;
      continue;
    }
    seen[it->button] = true;
    io.MouseDown[it->button] = it->down;
    it = inbox_.buttons.erase(it);
  }
  // A double-click's second press reaches ImGui a frame or two late: allow for them.
  io.MouseDoubleClickTime = 0.30f + 2.0f * io.DeltaTime;
}

void AppWindow::apply_key_taps() {
  ImGuiIO& io = ImGui::GetIO();
  // Modifiers from the keys really down (a tap's modifiers last one frame).
  io.KeyCtrl = io.KeysDown[GLFW_KEY_LEFT_CONTROL] || io.KeysDown[GLFW_KEY_RIGHT_CONTROL];
  io.KeyShift = io.KeysDown[GLFW_KEY_LEFT_SHIFT] || io.KeysDown[GLFW_KEY_RIGHT_SHIFT];
  for (int key : inbox_.release_next)
    if (glfwGetKey(window_, key) != GLFW_PRESS) io.KeysDown[key] = false;
  inbox_.release_next.clear();
  for (const WindowInbox::Tap& t : inbox_.taps) {
    if (t.key >= IM_ARRAYSIZE(io.KeysDown)) continue;
    io.KeysDown[t.key] = true;
    io.KeyCtrl |= (t.mods & GLFW_MOD_CONTROL) != 0;
    io.KeyShift |= (t.mods & GLFW_MOD_SHIFT) != 0;
    if (glfwGetKey(window_, t.key) != GLFW_PRESS) inbox_.release_next.push_back(t.key);
  }
  inbox_.taps.clear();
}

std::vector<std::string> AppWindow::take_dropped() { return std::exchange(inbox_.dropped, {}); }

void AppWindow::wait_or_poll(bool busy, double timeout_s) {
  if (busy || eager_frames_ > 0 || !inbox_.buttons.empty()) {
    glfwPollEvents();
    --eager_frames_;
  } else {
    glfwWaitEventsTimeout(timeout_s);
  }
  if (std::exchange(inbox_.input, false)) eager_frames_ = 3;
}

}  // namespace sidestep::editor
