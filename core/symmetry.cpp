#include "symmetry.h"

#include <cmath>

namespace sidestep {

static bool near(Vec2 a, Vec2 b, double scale) {
  return std::hypot(a[0] - b[0], a[1] - b[1]) <= 1e-9 * scale;
}

bool mirror_symmetric_pair(const Scenario& s) {
  if (s.aircraft.size() != 2) return false;
  const AircraftDef &a = s.aircraft[0], &b = s.aircraft[1];
  const double len = std::hypot(b.start[0] - a.start[0], b.start[1] - a.start[1]);
  if (len <= 0.0) return false;
  // The only reflection that swaps the starts is the one across their bisector.
  const Vec2 n{(b.start[0] - a.start[0]) / len, (b.start[1] - a.start[1]) / len};
  const Vec2 c{0.5 * (a.start[0] + b.start[0]), 0.5 * (a.start[1] + b.start[1])};
  auto reflect = [&](Vec2 p) {
    const double d = (p[0] - c[0]) * n[0] + (p[1] - c[1]) * n[1];
    return Vec2{p[0] - 2.0 * d * n[0], p[1] - 2.0 * d * n[1]};
  };
  const double scale = len + std::hypot(a.target[0] - a.start[0], a.target[1] - a.start[1]);
  if (!near(reflect(a.target), b.target, scale)) return false;
  auto heading_of = [](const AircraftDef& d) {
    return d.heading.value_or(std::atan2(d.target[1] - d.start[1], d.target[0] - d.start[0]));
  };
  const double ha = heading_of(a), hb = heading_of(b);
  const Vec2 dir_a = reflect({c[0] + std::cos(ha), c[1] + std::sin(ha)});
  const Vec2 dir_b{c[0] + std::cos(hb), c[1] + std::sin(hb)};
  return near(dir_a, dir_b, 1.0) && a.bias == b.bias && a.speed == b.speed;
}

}  // namespace sidestep
