#pragma once
// The paper's published figures, quoted beside ours: the only numbers in the
// report that this run does not measure (docs/model.md cites the paper).
namespace sidestep::app::repro::paper {

// Sec. III: the parameters the paper fixes.
inline constexpr double kSpeed = 1.0;        // m/s, v
inline constexpr double kDamping = 3.0;      // 1/s, d
inline constexpr double kSelfWeight = 1.0;   // alpha of E8 (our a)
inline constexpr double kOtherWeight = 4.0;  // gamma
inline constexpr double kK1 = 2.0;           // rad/s^2
inline constexpr double kK2 = 0.1;           // rad/s
inline constexpr double kNoiseStd = 0.01;    // heading noise N(0, 0.01)

// Fig. 6a: flight time saved with opinions in the blocking encounter.
inline constexpr double kBlockingSavingA1 = 0.05;
inline constexpr double kBlockingSavingA2 = 0.223;

// Sec. V: the random encounters.
inline constexpr int kSweepRuns = 200;
inline constexpr double kSweepMeanSaving = 0.197;

// Fig. 4: the bifurcation point for d = alpha = gamma = 1, b = 0.
inline constexpr double kCriticalAttentionUnitGains = 0.5;  // 1/s

}  // namespace sidestep::app::repro::paper
