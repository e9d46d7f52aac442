#pragma once
// The GLFW window with its OpenGL 3.3 context and the Dear ImGui context on it: made
// in one place and torn down in one place (the destructor), whatever fails later.
// It also carries what GLFW reports between frames: files dropped on the window, and
// keys and mouse buttons faster than a frame, which ImGui 1.86 (no input queue) would
// miss: a key tapped between two frames, a double-click merged into one long press.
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
  struct Button {
    int button = 0;
    bool down = false;
  };
  std::vector<Button> buttons;       // mouse presses and releases, one per frame and button
  bool input = false;                // any key, button, wheel, text or pointer motion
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
  // Between ImGui_ImplGlfw_NewFrame and ImGui::NewFrame: queued mouse presses and
  // releases reach ImGui one per frame, so that each click has its own frames...
  void apply_mouse_buttons();
  // ... and keys tapped since the last frame are down for this one (let go in the next).
  void apply_key_taps();
  // The files dropped since the last call.
  std::vector<std::string> take_dropped();
  // Waits for input (at most timeout_s) when nothing is going on; after input, the next
  // frames come at once, so that ImGui sees a quick click's release (and a double-click)
  // in a frame of its own.
  void wait_or_poll(bool busy, double timeout_s);

 private:
  AppWindow() = default;
  GLFWwindow* window_ = nullptr;
  bool glfw_ = false, imgui_ = false, glfw_backend_ = false, gl_backend_ = false;
  float ui_scale_ = 1.0f;
  int eager_frames_ = 0;  // frames still to run without waiting, after input
  std::vector<unsigned char> font_;  // DejaVu Sans, used by ImGui's atlas (not owned by it)
  WindowInbox inbox_;
};

}  // namespace sidestep::editor
