#pragma once
// The GLFW window with its OpenGL 3.3 context and the Dear ImGui context on it: made
// in one place and torn down in one place (the destructor), whatever fails later.
// It also carries what GLFW reports between frames: files dropped on the window and
// keys tapped faster than a frame (ImGui 1.86 only sees keys still down at NewFrame).
#include <memory>
#include <string>
#include <vector>

struct GLFWwindow;

namespace sidestep::editor {

struct WindowOptions {
  int width = 1400, height = 900;  // px at scale 1
  bool exact_size = false;         // --size given: exactly these pixels, not scaled
  float ui_scale = 0.0f;           // 0: the window's content scale (HiDPI)
  bool vsync = true;
};

// What arrived through GLFW callbacks since the last frame.
struct WindowInbox {
  std::vector<std::string> dropped;  // paths dropped on the window
  struct Tap {
    int key = -1, mods = 0;
  };
  std::vector<Tap> taps;             // key presses, kept until the next frame sees them
  std::vector<int> release_next;     // keys held down for one frame only: release them
};

class AppWindow {
 public:
  // Null and error on failure (no display, no GL 3.3, no font).
  static std::unique_ptr<AppWindow> open(const WindowOptions& o, std::string& error);
  ~AppWindow();
  AppWindow(const AppWindow&) = delete;
  AppWindow& operator=(const AppWindow&) = delete;

  GLFWwindow* glfw() const { return window_; }
  float ui_scale() const { return ui_scale_; }  // fonts and widget sizes are multiplied by it
  WindowInbox& inbox() { return inbox_; }
  // Between ImGui_ImplGlfw_NewFrame and ImGui::NewFrame: keys tapped since the last
  // frame are down for this one (and let go in the next).
  void apply_key_taps();
  // The files dropped since the last call.
  std::vector<std::string> take_dropped();

 private:
  AppWindow() = default;
  GLFWwindow* window_ = nullptr;
  bool glfw_ = false, imgui_ = false, glfw_backend_ = false, gl_backend_ = false;
  float ui_scale_ = 1.0f;
  std::vector<unsigned char> font_;  // DejaVu Sans, used by ImGui's atlas (not owned by it)
  WindowInbox inbox_;
};

}  // namespace sidestep::editor
