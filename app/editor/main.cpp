// sidestep-editor: place aircraft, tune gains live, watch blocking resolve.
#include <cstdio>
#include <string>

#include "app_loop.h"
#include "keep_freed_memory.h"
#include "options.h"

namespace {

constexpr const char* kUsage =
    "usage: sidestep-editor [SCENARIO] [options]\n\n"
    "Opens SCENARIO (a TOML file; a path that does not exist yet starts a new scenario\n"
    "saved there) in an interactive window. Press F1 in the window for the keys.\n\n"
    "options:\n"
    "  --screenshot FILE   after --frames frames (default 5), save the window as PNG, exit\n"
    "  --frames N          render N frames, then exit\n"
    "  --script FILE       play timed input events (docs/editor.md), then exit\n"
    "  --size WxH          window size in pixels (default 1400x900 times the scale)\n"
    "  --scale S           size of text and widgets (default: the screen's content scale,\n"
    "                      e.g. 2 for Xft.dpi 192; 1 to 4)\n"
    "  --play              start the simulation at once\n"
    "  --stats             print frame-time statistics at exit\n"
    "  --help, --version\n\n"
    "Without a display, run it under xvfb-run -a -s \"-screen 0 1600x1000x24\".\n";

bool parse_size(const std::string& text, int& w, int& h) {
  return std::sscanf(text.c_str(), "%dx%d", &w, &h) == 2 && w >= 200 && h >= 200 && w <= 16384 &&
         h <= 16384;
}

}  // namespace

int main(int argc, char** argv) {
  sidestep::app::keep_freed_memory_mapped();
  using sidestep::app::Options;
  using sidestep::app::UsageError;
  sidestep::editor::AppConfig config;
  try {
    const Options o({argv + 1, argv + argc}, {"--help", "-h", "--version", "--play", "--stats"},
                    {"--screenshot", "--frames", "--script", "--size", "--scale"});
    if (o.has("--help") || o.has("-h")) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (o.has("--version")) {
      std::printf("sidestep-editor %s\n", SIDESTEP_VERSION);
      return 0;
    }
    if (o.positionals().size() > 1) throw UsageError{"expected at most one SCENARIO"};
    if (!o.positionals().empty()) config.scenario_path = o.positionals()[0];
    config.screenshot_path = o.value("--screenshot").value_or("");
    if (const auto n = o.integer("--frames", 1)) config.frames = *n;
    else if (!config.screenshot_path.empty()) config.frames = 5;
    if (const auto size = o.value("--size"); size && !parse_size(*size, config.width, config.height))
      throw UsageError{"--size: expected WIDTHxHEIGHT, e.g. 1400x900 (200 to 16384 each)"};
    config.exact_size = o.has("--size");
    if (const auto scale = o.number("--scale", 1.0)) {
      if (*scale > 4.0) throw UsageError{"--scale: at most 4"};
      config.ui_scale = static_cast<float>(*scale);
    }
    if (const auto script = o.value("--script")) {
      if (std::string error = sidestep::editor::load_script(*script, config.script); !error.empty())
        throw UsageError{error};
      config.has_script = true;
    }
    config.play = o.has("--play");
    config.stats = o.has("--stats");
    config.headless = config.has_script || !config.screenshot_path.empty() || config.frames > 0;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sidestep-editor: %s\n\n%s", e.message.c_str(), kUsage);
    return 2;
  }
  return sidestep::editor::run_app(config);
}
