#pragma once
// The colours: one per flight mode (the legend's), plus ink for text and markers, and
// the contrast rules that keep labels legible on the light map and the editor's dark
// panels (WCAG 2 contrast ratio; 4.5:1 is its minimum for text).
#include <cstdint>

#include "core/step_output.h"

namespace sidestep::render {

struct Rgba {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
};

inline constexpr Rgba with_alpha(Rgba c, std::uint8_t a) { return {c.r, c.g, c.b, a}; }

namespace palette {
inline constexpr Rgba background{250, 250, 247, 255};  // paper white
inline constexpr Rgba grid{226, 226, 220, 255};
inline constexpr Rgba ink{34, 34, 38, 255};             // text, markers
inline constexpr Rgba muted{110, 110, 118, 255};        // secondary text
inline constexpr Rgba panel{255, 255, 255, 230};        // legend and plot boxes
inline constexpr Rgba cruising{31, 119, 180, 255};      // blue
inline constexpr Rgba avoiding{242, 142, 43, 255};      // orange
inline constexpr Rgba blocking{214, 39, 40, 255};       // red
inline constexpr Rgba arrived{150, 150, 150, 255};      // grey
inline constexpr Rgba desired{120, 120, 120, 255};      // theta*, dashed grey arrow
inline constexpr Rgba nominal{148, 103, 189, 255};      // theta_n, opinion-guided, purple
inline constexpr Rgba safe{20, 20, 24, 255};            // theta_s, the filter's output
inline constexpr Rgba safe_arc{44, 160, 44, 255};       // green
inline constexpr Rgba unsafe_plus{230, 190, 30, 255};   // the + half of an unsafe arc, yellow
inline constexpr Rgba unsafe_minus{214, 39, 40, 255};   // the - half, red
inline constexpr Rgba pair_line{120, 120, 120, 255};    // dashed, opinions active
inline constexpr Rgba ghost{140, 140, 150, 255};
inline constexpr Rgba dark_panel{15, 15, 15, 255};  // the editor's panels (ImGui dark, WindowBg 0.06)
}  // namespace palette

inline constexpr double kLabelContrast = 4.5;  // minimum contrast ratio of any label

// WCAG 2 relative luminance (0 black .. 1 white) and contrast ratio (1 .. 21).
double relative_luminance(Rgba c);
double contrast_ratio(Rgba a, Rgba b);
// c mixed towards white (on a dark bg) or black (on a light one) just enough to reach
// `ratio` against bg; c itself when it already does. Alpha is kept.
Rgba legible_on(Rgba c, Rgba bg, double ratio);

inline Rgba mode_colour(Mode m) {
  switch (m) {
    case Mode::cruising: return palette::cruising;
    case Mode::avoiding: return palette::avoiding;
    case Mode::blocking: return palette::blocking;
    case Mode::arrived: return palette::arrived;
  }
  return palette::ink;
}

// Distinct colours per aircraft id (labels, start and target markers, opinion lines),
// each at least kLabelContrast against the map's paper white.
Rgba series_colour(std::size_t i);
// The same hue for text on the editor's dark panels: as legible there as on the map,
// and at least kLabelContrast.
Rgba series_colour_on_dark(std::size_t i);

}  // namespace sidestep::render
