// Stage 5 for a block (core/flight.h): the new heading is E3's exact decay (or E2's lag
// of the turn rate limit), plus the noise, wrapped; the flight is E1; arrival is within
// the goal tolerance. The four-lane AVX path must give the scalar bits, whatever the block
// length, for headings far outside [-pi, pi) and NaN too, since the golden hashes hold on
// every CPU.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include "core/angles.h"
#include "core/flight.h"
#include "core/rng.h"

namespace {

using namespace sidestep;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

// The model written out: what the step computed per aircraft before the block functions.
double reference_heading(const Flight& f, double safe, double previous, double noise) {
  double h = safe;
  if (f.track) h = safe + wrap(previous - safe) * f.decay;
  if (f.limit) h = previous + std::clamp(wrap(h - previous), -f.turn_limit, f.turn_limit);
  if (f.noise_std > 0.0) h += f.noise_std * noise;
  return wrap(h);
}

struct Headings {
  std::vector<double> safe, heading, noise;
  std::vector<std::uint8_t> arrived;
};

// Mostly within a turn, some many turns out, a few NaN and infinite; a fifth arrived.
Headings headings(std::size_t n, std::uint64_t seed) {
  Headings h;
  const std::uint64_t key = stream_key(seed, 0);
  auto uniform = [&](std::uint64_t k) { return unit_uniform(splitmix64(key ^ k)); };
  for (std::size_t q = 0; q < n; ++q) {
    const double far = uniform(5 * q) < 0.1 ? 40.0 : 1.0;
    h.safe.push_back(far * kPi * (2.0 * uniform(5 * q + 1) - 1.0));
    h.heading.push_back(kPi * (2.0 * uniform(5 * q + 2) - 1.0));
    h.noise.push_back(6.0 * uniform(5 * q + 3) - 3.0);
    h.arrived.push_back(uniform(5 * q + 4) < 0.2 ? 1 : 0);
  }
  if (n > 9) {
    h.safe[3] = std::numeric_limits<double>::quiet_NaN();
    h.safe[7] = std::numeric_limits<double>::infinity();
    h.heading[9] = -kPi;  // the edge of wrap's range
  }
  return h;
}

std::vector<Flight> flights() {
  std::vector<Flight> all;
  for (int track = 0; track < 2; ++track)
    for (int limit = 0; limit < 2; ++limit)
      for (double noise_std : {0.0, 0.05}) {
        Flight f;
        f.dt = 0.01, f.track = track != 0, f.decay = 0.904837418035959573;
        f.limit = limit != 0, f.turn_limit = 0.2, f.noise_std = noise_std;
        all.push_back(f);
      }
  return all;
}

TEST(Flight, TurnGivesTheModelsBitsForEveryBlockLength) {
  for (const Flight& f : flights())
    for (std::size_t n : {1u, 3u, 4u, 7u, 64u, 257u, 600u}) {
      Headings h = headings(n, n + 1);
      const std::vector<double> before = h.heading;
      turn_block(f, h.safe.data(), h.noise.data(), h.arrived.data(), h.heading.data(), n);
      for (std::size_t q = 0; q < n; ++q) {
        const double want =
            h.arrived[q] ? before[q] : reference_heading(f, h.safe[q], before[q], h.noise[q]);
        ASSERT_TRUE(same_bits(h.heading[q], want))
            << "n " << n << " aircraft " << q << " track " << f.track << " limit " << f.limit
            << " noise " << f.noise_std << ": " << h.heading[q] << " against " << want;
      }
    }
}

// Clamped both ways, and the slow lanes (many turns out) among fast ones in one vector.
TEST(Flight, TurnLimitAndSlowLanesInOneVector) {
  Flight f;
  f.limit = true, f.turn_limit = 0.1;
  std::vector<double> safe = {1.0, -1.0, 0.05, 100.0, 2.0, -3.0, 3.1, -100.0};
  std::vector<double> heading(safe.size(), 0.0), noise(safe.size(), 0.0);
  std::vector<std::uint8_t> arrived(safe.size(), 0);
  turn_block(f, safe.data(), noise.data(), arrived.data(), heading.data(), safe.size());
  for (std::size_t q = 0; q < safe.size(); ++q)
    EXPECT_TRUE(same_bits(heading[q], reference_heading(f, safe[q], 0.0, 0.0))) << q;
  EXPECT_NEAR(heading[0], 0.1, 1e-15);  // wrap's (h + pi) - pi rounds
  EXPECT_NEAR(heading[1], -0.1, 1e-15);
  EXPECT_NEAR(heading[2], 0.05, 1e-15);
}

// wrap's range ends: a + pi exactly -2 pi, 0, 2 pi and 4 pi, where the fast path and
// fmod meet; with neither tracking nor a limit the new heading is wrap(safe).
TEST(Flight, TurnAtTheEndsOfWrapsRange) {
  const Flight f;
  std::vector<double> safe = {3.0 * kPi, -3.0 * kPi, kPi, -kPi, std::nextafter(3.0 * kPi, 0.0),
                              std::nextafter(-3.0 * kPi, 0.0), 0.0, -0.0};
  std::vector<double> heading(safe.size(), 1.0), noise(safe.size(), 0.0);
  std::vector<std::uint8_t> arrived(safe.size(), 0);
  turn_block(f, safe.data(), noise.data(), arrived.data(), heading.data(), safe.size());
  for (std::size_t q = 0; q < safe.size(); ++q)
    EXPECT_TRUE(same_bits(heading[q], wrap(safe[q]))) << q << ": " << heading[q];
}

struct Aircraft {
  std::vector<double> sin_h, cos_h, speed, tx, ty, x, y, vx, vy, arrival;
  std::vector<std::uint8_t> arrived;
  FlyArrays arrays() {
    return {sin_h.data(), cos_h.data(), speed.data(), tx.data(), ty.data(), x.data(), y.data(),
            vx.data(), vy.data(), arrived.data(), arrival.data()};
  }
};

// Targets from on the aircraft to 2 m away, so that some arrive within 0.5 m.
Aircraft aircraft(std::size_t n) {
  Aircraft a;
  const std::uint64_t key = stream_key(7, n);
  auto uniform = [&](std::uint64_t k) { return unit_uniform(splitmix64(key ^ k)); };
  for (std::size_t q = 0; q < n; ++q) {
    const double h = kPi * (2.0 * uniform(8 * q) - 1.0);
    a.sin_h.push_back(std::sin(h)), a.cos_h.push_back(std::cos(h));
    a.speed.push_back(0.5 + uniform(8 * q + 1));
    a.x.push_back(1000.0 * uniform(8 * q + 2)), a.y.push_back(-50.0 * uniform(8 * q + 3));
    a.tx.push_back(a.x.back() + 2.0 * uniform(8 * q + 4) - 1.0);
    a.ty.push_back(a.y.back() + 2.0 * uniform(8 * q + 5) - 1.0);
    a.vx.push_back(-7.0), a.vy.push_back(-8.0), a.arrival.push_back(-1.0);
    a.arrived.push_back(uniform(8 * q + 6) < 0.2 ? 1 : 0);
  }
  return a;
}

TEST(Flight, FlyGivesTheModelsBitsAndArrivesWithinTheTolerance) {
  Flight f;
  f.dt = 0.01, f.goal_tolerance2 = 0.25;
  for (std::size_t n : {1u, 3u, 4u, 9u, 256u, 301u}) {
    Aircraft a = aircraft(n);
    const Aircraft before = a;
    fly_block(f, a.arrays(), 12.34, n);
    std::size_t arrivals = 0;
    for (std::size_t q = 0; q < n; ++q) {
      if (before.arrived[q]) {  // untouched
        EXPECT_TRUE(same_bits(a.x[q], before.x[q]) && same_bits(a.vx[q], before.vx[q]));
        EXPECT_EQ(a.arrival[q], -1.0);
        continue;
      }
      const double vx = before.speed[q] * before.cos_h[q], vy = before.speed[q] * before.sin_h[q];
      const double x = before.x[q] + f.dt * vx, y = before.y[q] + f.dt * vy;
      ASSERT_TRUE(same_bits(a.vx[q], vx) && same_bits(a.vy[q], vy)) << "n " << n << " aircraft " << q;
      ASSERT_TRUE(same_bits(a.x[q], x) && same_bits(a.y[q], y)) << "n " << n << " aircraft " << q;
      const double gx = before.tx[q] - x, gy = before.ty[q] - y;
      const bool arrives = gx * gx + gy * gy <= f.goal_tolerance2;
      EXPECT_EQ(a.arrived[q], arrives ? 1 : 0) << "n " << n << " aircraft " << q;
      EXPECT_EQ(a.arrival[q], arrives ? 12.34 : -1.0) << "n " << n << " aircraft " << q;
      arrivals += arrives ? 1 : 0;
    }
    if (n > 100) {
      EXPECT_GT(arrivals, 10u) << "the test should see arrivals";
    }
  }
}

}  // namespace
