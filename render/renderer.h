#pragma once
// The renderer: draws a recorded run (or a live one, recorded as it goes) into the
// GL context that is current. It never creates a context: the entry point does
// (OSMesa offscreen in `sidestep render`, a GLFW window in the editor), then creates
// a Renderer and calls begin_frame / draw / draw_figure each frame.
//
//   auto r = Renderer::create(get_proc, read_default_font(err), err);
//   r->begin_frame(width, height);
//   Viewport vp{0, 0, width, height};
//   Camera cam = fit_run(scenario, recording, scene_viewport(vp, in.options));
//   r->draw(in, vp, cam);
#include <cmath>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "camera.h"
#include "core/bounded_recording.h"
#include "core/params.h"
#include "core/recording.h"
#include "draw_list.h"
#include "font_atlas.h"
#include "gl_api.h"
#include "palette.h"

namespace sidestep::render {

struct DrawOptions {
  bool trails = true;         // the path flown so far, coloured by mode
  bool markers = true;        // start circles and target squares
  bool headings = true;       // desired, opinion-guided and safe heading arrows
  bool safety_radius = true;  // a faint circle of radius r around each aircraft
  bool pair_lines = true;     // dashed line between aircraft whose opinions are active
  bool labels = true;         // aircraft names (few aircraft only)
  bool aircraft = true;       // the aircraft glyphs (figures leave them out)
  bool legend = true;
  bool header = true;         // label, note and clock above the scene
  bool opinion_plot = true;   // strip below the scene: each aircraft's z over time
  int selected = -1;          // aircraft whose filter arcs are drawn; -1: none
  double plot_time_span = 0.0;  // s, x axis of the opinion plot; 0: the run's end
  double plot_z_limit = 0.0;    // y axis of the opinion plot is +-this; 0: from the run
};

// One frame to draw: a run at a time, optionally with a faint ghost run beside it.
struct FrameInput {
  const Scenario* scenario = nullptr;
  const Recording* run = nullptr;
  double time = 0.0;                 // s; the frame drawn is run->frame_at(time)
  const Recording* ghost = nullptr;  // e.g. the filter-only run behind the live one
  std::string label;                 // header, e.g. "with opinions"
  std::string note;                  // second header line, e.g. flight times
  DrawOptions options;
};

// The paper-style figure: trajectories of a whole run, opinions over time below.
struct FigureInput {
  const Scenario* scenario = nullptr;
  const Recording* run = nullptr;
  std::string title;
  std::string subtitle;     // e.g. the flight times
  Bounds bounds;            // the world shown; empty: the run's
  double time_span = 0.0;   // s, the opinion plot's x axis; 0: the run's end
  double z_limit = 0.0;     // the opinion plot's y axis; 0: from the run
  bool legend = true;
  int arrows = 4;  // opinion-guided heading arrows drawn along each path
};

// The least share of a frame's height the map keeps, %: decorations that would leave it
// less are not drawn.
inline constexpr int kLeastSceneShare = 40;
// The decorations drawn in vp: the options, less the legend, then the opinion plot,
// then the header, while the scene would keep under kLeastSceneShare of vp's height
// (small frames and side-by-side panels keep their map).
DrawOptions fit_decorations(const Viewport& vp, const DrawOptions& options, const FontAtlas& font);
// The part of vp where the world is drawn: below the header, above the legend strip
// and the opinion plot, of the decorations that fit (Renderer::scene_viewport passes
// the font).
Viewport scene_viewport(const Viewport& vp, const DrawOptions& options, const FontAtlas& font);

class Renderer {
 public:
  // Needs a current GL 3.3-core context. Returns null with `error` set on failure.
  static std::unique_ptr<Renderer> create(GetProcAddress get_proc,
                                          std::span<const unsigned char> font_ttf,
                                          std::string& error);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Sets the size of the bound framebuffer and clears it to the background. Width and
  // height are in drawing pixels; pixel_ratio framebuffer pixels make one (HiDPI
  // windows, supersampled offscreen targets).
  void begin_frame(int framebuffer_width, int framebuffer_height, float pixel_ratio = 1.0f);
  // Draws the frame into vp (pixels, origin at the framebuffer's top left).
  void draw(const FrameInput& in, const Viewport& vp, const Camera& cam);
  void draw_figure(const FigureInput& in, const Viewport& vp);
  // Anything else (editor overlays): shapes in framebuffer pixels, drawn at once.
  DrawList& scratch() { return *list_; }
  void submit(const DrawList& list);

  Viewport scene_viewport(const Viewport& vp, const DrawOptions& options) const {
    return render::scene_viewport(vp, options, *font_);
  }
  // The legend alone, in a strip of the given width (e.g. under side-by-side panels).
  int legend_height(int width, const DrawOptions& options) const;
  void draw_legend(const Viewport& strip, const DrawOptions& options);
  const GlApi& gl() const { return gl_; }
  const FontAtlas& font() const { return *font_; }

 private:
  Renderer() = default;
  std::string init(GetProcAddress get_proc, std::span<const unsigned char> font_ttf);
  int physical(int pixels) const { return static_cast<int>(std::lround(pixels * pixel_ratio_)); }
  GlApi gl_;
  std::unique_ptr<FontAtlas> font_;
  std::unique_ptr<DrawList> list_;
  // One vertex buffer per submit within a frame: refilling a buffer the frame already
  // drew from makes llvmpipe finish that drawing first (a stall per panel).
  struct Batch {
    unsigned vao = 0, vbo = 0;
  };
  Batch make_batch();
  std::vector<Batch> batches_;
  std::size_t next_batch_ = 0;
  unsigned program_ = 0, texture_ = 0;
  int size_uniform_ = -1;
  int fb_width_ = 0, fb_height_ = 0;
  float pixel_ratio_ = 1.0f;
};

// The starts, targets and every recorded position of the run (if any).
Bounds run_bounds(const Scenario& s, const Recording* run);
// The same for a streamed run: every position it sampled, kept or thinned away.
Bounds run_bounds(const Scenario& s, const RunExtent& extent);
// The camera that shows the starts, targets and every recorded position in vp.
Camera fit_run(const Scenario& s, const Recording* run, const Viewport& scene_vp);

}  // namespace sidestep::render
