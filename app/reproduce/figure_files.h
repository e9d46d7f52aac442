#pragma once
// The report's figure files: named once, for the text that embeds them and the
// code that draws them.
#include <string>

namespace sidestep::app::repro::figure_files {

inline std::string symmetric_swap(bool anticlockwise) {
  return anticlockwise ? "symmetric-anticlockwise.png" : "symmetric-clockwise.png";
}
inline constexpr const char* kSymmetricOpinions = "symmetric-opinions.png";
inline constexpr const char* kBlockingTrajectories = "blocking-trajectories.png";
inline constexpr const char* kBlockingOpinions = "blocking-opinions.png";
inline constexpr const char* kBiasedTrajectories = "biased-trajectories.png";
inline constexpr const char* kBiasedOpinions = "biased-opinions.png";
inline constexpr const char* kEightTrajectories = "eight-trajectories.png";
inline constexpr const char* kSweepSavings = "sweep-savings.png";
inline constexpr const char* kBifurcation = "bifurcation.png";
inline constexpr const char* kMapBlocking = "map-blocking.png";
inline constexpr const char* kMapSaving = "map-saving.png";
inline constexpr const char* kMapOpinionBlocking = "map-opinion-blocking.png";
inline constexpr const char* kGainsSaving = "gains-saving.png";
inline constexpr const char* kGainsOpinionBlocking = "gains-opinion-blocking.png";

}  // namespace sidestep::app::repro::figure_files
