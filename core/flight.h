#pragma once
// Stage 5 for a block of aircraft: track the safe heading and add noise (E2/E3), fly the
// new heading (E1) and arrive. Plain arrays in and out; on CPUs with AVX four aircraft
// at a time (flight_avx.cpp), with the scalar code's bits.
#include <cstddef>
#include <cstdint>

namespace sidestep {

struct Scenario;

// What the integration needs from the parameters, the same for every aircraft of a step.
struct Flight {
  double dt = 0.0;               // s
  bool track = false;            // heading_gain finite: exact decay of the tracking error
  double decay = 0.0;            // exp(-heading_gain dt), used when track
  bool limit = false;            // max_turn_rate finite
  double turn_limit = 0.0;       // rad per step, used when limit
  double noise_std = 0.0;        // rad per step; the draws are read only when above 0
  double goal_tolerance2 = 0.0;  // m^2
};

Flight flight(const Scenario& s);

// The new heading (rad) of each aircraft [0, n) from its safe heading `safe` (rad) and a
// standard normal draw `noise`; an arrived aircraft keeps its heading.
void turn_block(const Flight& f, const double* safe, const double* noise,
                const std::uint8_t* arrived, double* heading, std::size_t n);

// One block's per-aircraft arrays, each from the block's first aircraft.
struct FlyArrays {
  const double* sin_heading;  // of the new heading
  const double* cos_heading;
  const double* speed;        // m/s
  const double* target_x;     // m
  const double* target_y;     // m
  double* x;                  // m
  double* y;                  // m
  double* vx;                 // m/s, the velocity flown (E1)
  double* vy;                 // m/s
  std::uint8_t* arrived;      // set to 1 within the goal tolerance
  double* arrival_time;       // s, written when it arrives
};

// Each aircraft [0, n) not yet arrived flies one step (E1); one that ends within the
// goal tolerance of its target arrives at `arrival_at` (s, the end of the step).
void fly_block(const Flight& f, const FlyArrays& a, double arrival_at, std::size_t n);

}  // namespace sidestep
