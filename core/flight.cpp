#include "flight.h"

#include <algorithm>
#include <cmath>

#include "angles.h"
#include "batch_math.h"
#include "params.h"
#if defined(__x86_64__)
#include "cpu_lanes.h"
#include "flight_avx.h"
#include "lanes_with_redo.h"
#endif

namespace sidestep {

namespace {

// One aircraft's new heading (E2/E3 and the noise): what the AVX lanes compute, lane by lane.
double turned(const Flight& f, double safe, double previous, double noise) {
  double h = safe;
  if (f.track) h = safe + wrap(previous - safe) * f.decay;  // no overshoot
  if (f.limit) h = previous + std::clamp(wrap(h - previous), -f.turn_limit, f.turn_limit);
  if (f.noise_std > 0.0) h += f.noise_std * noise;
  return wrap(h);
}

// Aircraft [b, n) one at a time.
void turn_scalar(const Flight& f, const double* safe, const double* noise,
                 const std::uint8_t* arrived, double* heading, std::size_t b, std::size_t n) {
  for (std::size_t q = b; q < n; ++q)
    if (!arrived[q]) heading[q] = turned(f, safe[q], heading[q], f.noise_std > 0.0 ? noise[q] : 0.0);
}

void fly_scalar(const Flight& f, const FlyArrays& a, double arrival_at, std::size_t b, std::size_t n) {
  for (std::size_t q = b; q < n; ++q) {
    if (a.arrived[q]) continue;
    const double v = a.speed[q];
    a.vx[q] = v * a.cos_heading[q], a.vy[q] = v * a.sin_heading[q];
    a.x[q] += f.dt * a.vx[q];
    a.y[q] += f.dt * a.vy[q];
    const double gx = a.target_x[q] - a.x[q], gy = a.target_y[q] - a.y[q];
    if (gx * gx + gy * gy <= f.goal_tolerance2) a.arrived[q] = 1, a.arrival_time[q] = arrival_at;
  }
}

}  // namespace

Flight flight(const Scenario& s) {
  const ModelParams& m = s.model;
  Flight f;
  f.dt = s.sim.dt;
  f.track = std::isfinite(m.heading_gain);
  if (f.track) f.decay = portable_exp(-m.heading_gain * f.dt);
  f.limit = std::isfinite(m.max_turn_rate);
  if (f.limit) f.turn_limit = m.max_turn_rate * f.dt;
  f.noise_std = m.noise_std * (m.noise_per_sqrt_time ? std::sqrt(f.dt) : 1.0);
  f.goal_tolerance2 = m.goal_tolerance * m.goal_tolerance;
  return f;
}

void turn_block(const Flight& f, const double* safe, const double* noise,
                const std::uint8_t* arrived, double* heading, std::size_t n) {
  std::size_t done = 0;
#if defined(__x86_64__)
  if (cpu_runs_avx())
    done = lanes_with_redo(
        n,
        [&](std::size_t b, std::size_t count, std::uint32_t* redo, std::size_t& redo_count) {
          return avx::turn(f, safe + b, noise + b, arrived + b, heading + b, count, redo, redo_count);
        },
        // the lanes it left kept their heading: the scalar code
        [&](std::size_t q) { turn_scalar(f, safe, noise, arrived, heading, q, q + 1); });
#endif
  turn_scalar(f, safe, noise, arrived, heading, done, n);
}

void fly_block(const Flight& f, const FlyArrays& a, double arrival_at, std::size_t n) {
  std::size_t done = 0;
#if defined(__x86_64__)
  if (cpu_runs_avx()) done = avx::fly(f, a, arrival_at, n);
#endif
  fly_scalar(f, a, arrival_at, done, n);
}

}  // namespace sidestep
