#pragma once
// H.264 video through the ffmpeg executable: raw RGBA frames go down a pipe, ffmpeg
// writes a temporary file beside the output, renamed into place by finish().
#include <cstdint>
#include <string>
#include <vector>

namespace sidestep::outputs {

// The ffmpeg executable on PATH (or $SIDESTEP_FFMPEG), or "" if there is none.
std::string find_ffmpeg();

class VideoEncoder {
 public:
  VideoEncoder() = default;
  ~VideoEncoder();  // an unfinished video is abandoned: ffmpeg stopped, temp file removed
  VideoEncoder(const VideoEncoder&) = delete;
  VideoEncoder& operator=(const VideoEncoder&) = delete;

  // Starts ffmpeg; returns "" or an error naming the path.
  std::string start(const std::string& ffmpeg, const std::string& path, int width, int height,
                    double fps);
  // One frame, width * height * 4 bytes, rows top first.
  std::string write(const std::vector<std::uint8_t>& rgba);
  // Closes the pipe, waits for ffmpeg, renames the file into place.
  std::string finish();

 private:
  void abandon();
  std::string path_, tmp_;
  int pipe_ = -1;
  int pid_ = -1;
};

}  // namespace sidestep::outputs
