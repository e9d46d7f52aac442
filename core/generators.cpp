#include "generators.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "angles.h"
#include "batch_math.h"
#include "grid.h"
#include "rng.h"

namespace sidestep {

std::vector<AircraftDef> ring_crowd(int count, double radius, Vec2 center,
                                    const std::string& prefix) {
  std::vector<AircraftDef> out(static_cast<std::size_t>(std::max(count, 0)));
  for (int k = 0; k < count; ++k) {
    const double a = 2.0 * kPi * k / count;
    AircraftDef& d = out[static_cast<std::size_t>(k)];
    d.name = prefix + std::to_string(k + 1);
    const SinCos u = batch_sincos_one(a);
    d.start = {center[0] + radius * u.cos, center[1] + radius * u.sin};
    d.target = {center[0] - radius * u.cos, center[1] - radius * u.sin};
  }
  return out;
}

namespace {

// Points at least `spacing` apart, found through a grid of spacing-sized cells.
class SpacedPoints {
 public:
  SpacedPoints(double spacing, std::size_t expected) : spacing_(spacing) { cells_.reserve(expected); }
  bool fits(Vec2 p) const {
    const long cx = cell(p[0]), cy = cell(p[1]);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find(grid_key(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (const Vec2& q : it->second)
          if (std::hypot(p[0] - q[0], p[1] - q[1]) < spacing_) return false;
      }
    return true;
  }
  void add(Vec2 p) { cells_[grid_key(cell(p[0]), cell(p[1]))].push_back(p); }

 private:
  long cell(double v) const { return grid_cell(v, spacing_); }
  double spacing_;
  std::unordered_map<std::uint64_t, std::vector<Vec2>> cells_;
};

}  // namespace

std::vector<AircraftDef> random_crowd(int count, Vec2 lower, Vec2 upper, double min_distance,
                                      std::uint64_t seed, const std::string& prefix) {
  std::vector<AircraftDef> out;
  out.reserve(static_cast<std::size_t>(std::max(count, 0)));
  const std::size_t expected = static_cast<std::size_t>(std::max(count, 0));
  SpacedPoints starts(min_distance, expected), targets(min_distance, expected);
  const std::uint64_t key = stream_key(seed, 0x63726f7764ULL);  // "crowd"
  std::uint64_t draw = 0;
  auto uniform_point = [&] {
    const double u = unit_uniform(splitmix64(key ^ draw++));
    const double v = unit_uniform(splitmix64(key ^ draw++));
    return Vec2{lower[0] + u * (upper[0] - lower[0]), lower[1] + v * (upper[1] - lower[1])};
  };
  const std::uint64_t max_tries = 1000 + 200ULL * static_cast<std::uint64_t>(count);
  for (std::uint64_t tries = 0; static_cast<int>(out.size()) < count; ++tries) {
    if (tries > max_tries) return {};
    const Vec2 a = uniform_point(), b = uniform_point();
    if (std::hypot(b[0] - a[0], b[1] - a[1]) <= min_distance) continue;
    if (!starts.fits(a) || !targets.fits(b)) continue;
    starts.add(a), targets.add(b);
    AircraftDef d;
    d.start = a, d.target = b;
    out.push_back(d);
  }
  // Numbered along a Z-order curve of the starts: aircraft near in space are near in
  // memory, so each thread's chunk of aircraft is one region of the crowd and few of
  // its pairs reach into what the other thread just wrote (100k aircraft: 2 threads
  // 1.9x one, against 1.1-1.4x in draw order; docs/scaling.md).
  std::vector<std::pair<std::uint64_t, std::size_t>> order(out.size());
  for (std::size_t k = 0; k < out.size(); ++k)
    order[k] = {z_order(out[k].start[0], out[k].start[1], lower[0], lower[1], upper[0], upper[1]), k};
  std::sort(order.begin(), order.end());
  std::vector<AircraftDef> sorted;
  sorted.reserve(out.size());
  for (const auto& [key, k] : order) {
    sorted.push_back(out[k]);
    sorted.back().name = prefix + std::to_string(sorted.size());
  }
  return sorted;
}

double filter_reach(const ModelParams& m, double speed) {
  const double q = 2.0 * speed / m.cbf_alpha;
  return q + std::sqrt(q * q + m.radius * m.radius);
}

double default_sensing_radius(const Scenario& s) {
  double fastest = s.model.speed;
  for (const AircraftDef& a : s.aircraft) fastest = std::max(fastest, a.speed.value_or(0.0));
  return 1.5 * filter_reach(s.model, fastest);
}

Scenario in_random_order(Scenario s, std::uint64_t seed) {
  for (std::size_t k = s.aircraft.size(); k > 1; --k) {
    const std::size_t pick = splitmix64(seed + k) % k;
    std::swap(s.aircraft[k - 1], s.aircraft[pick]);
  }
  return s;
}

Scenario benchmark_crowd(int count, std::uint64_t seed) {
  Scenario s = default_scenario();
  s.name = "benchmark crowd of " + std::to_string(count);
  const double side = 10.0 * std::sqrt(static_cast<double>(count));  // m
  s.aircraft = random_crowd(count, {0.0, 0.0}, {side, side}, 3.0, seed, "C");
  s.model.sensing_radius = default_sensing_radius(s);
  return s;
}

}  // namespace sidestep
