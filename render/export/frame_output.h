#pragma once
// Where rendered frames go: one PNG, a folder of numbered PNGs, or an H.264 video.
// Every kind appears whole or not at all (temporary file or folder, then a rename).
#include <memory>
#include <string>

#include "render/image_io.h"

namespace sidestep::outputs {

enum class OutputKind { png, frames, mp4 };

// The kind from the path: .png, .mp4, or a folder (an existing directory, a path
// ending in '/', or a name without an extension). Empty error on success.
OutputKind output_kind(const std::string& path, std::string& error);

class FrameOutput {
 public:
  virtual ~FrameOutput() = default;
  virtual std::string write(const render::Image& frame) = 0;
  virtual std::string finish() = 0;  // "" once the output is in place
};

// Opens the output (checks it can be written); null and error on failure. An .mp4
// needs an even width and height (H.264, yuv420p).
std::unique_ptr<FrameOutput> open_output(OutputKind kind, const std::string& path, int width,
                                         int height, double fps, std::string& error);

}  // namespace sidestep::outputs
