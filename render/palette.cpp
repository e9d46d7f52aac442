#include "palette.h"

#include <iterator>

namespace sidestep::render {

namespace {
// Chosen apart from the mode colours (blue, orange, red, grey) they sit beside.
constexpr Rgba kSeries[] = {{34, 34, 38, 255},   {140, 86, 75, 255}, {207, 89, 174, 255},
                            {23, 166, 181, 255}, {158, 159, 24, 255}, {128, 83, 169, 255},
                            {44, 140, 44, 255},  {96, 96, 96, 255}};
}  // namespace

Rgba series_colour(std::size_t i) { return kSeries[i % std::size(kSeries)]; }

}  // namespace sidestep::render
