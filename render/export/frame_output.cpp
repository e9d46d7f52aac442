#include "frame_output.h"

#include <cstdio>
#include <filesystem>
#include <system_error>
#include <unistd.h>

#include "core/atomic_file.h"
#include "core/temp_files.h"
#include "video_encoder.h"

namespace sidestep::outputs {

namespace fs = std::filesystem;

OutputKind output_kind(const std::string& path, std::string& error) {
  error.clear();
  std::error_code ec;
  const fs::path p(path);
  if (path.empty()) error = "empty output path";
  else if (fs::is_directory(p, ec) || path.back() == '/') return OutputKind::frames;
  else if (p.extension() == ".png") return OutputKind::png;
  else if (p.extension() == ".mp4") return OutputKind::mp4;
  else if (p.extension().empty()) return OutputKind::frames;
  else
    error = path + ": unknown extension '" + p.extension().string() +
            "' (use .mp4, .png, or a folder for numbered PNG frames)";
  return OutputKind::png;
}

namespace {

class PngOutput : public FrameOutput {
 public:
  explicit PngOutput(const std::string& path) : file_(path) {}
  bool ok() const { return file_.ok(); }
  std::string write(const render::Image& frame) override {
    const auto bytes = render::encode_png(frame);
    if (bytes.empty()) return file_.path() + ": cannot encode the PNG";
    file_.stream().write(reinterpret_cast<const char*>(bytes.data()),
                         static_cast<std::streamsize>(bytes.size()));
    return "";
  }
  std::string finish() override { return file_.commit(); }

 private:
  AtomicFile file_;
};

// Frames go to a temporary folder beside the target, which replaces it at the end
// (a target holding anything but frame_*.png files is refused up front).
class FolderOutput : public FrameOutput {
 public:
  FolderOutput(fs::path target) : target_(std::move(target)) {
    if (target_.filename().empty()) target_ = target_.parent_path();
    tmp_ = target_;
    tmp_ += ".tmp." + std::to_string(::getpid());
    register_temp_path(tmp_.c_str());
  }
  ~FolderOutput() override {
    std::error_code ec;
    if (!tmp_.empty()) fs::remove_all(tmp_, ec), unregister_temp_path(tmp_.c_str());
  }
  std::string open() {
    std::error_code ec;
    if (fs::exists(target_, ec)) {
      if (!fs::is_directory(target_, ec)) return target_.string() + ": exists and is not a folder";
      for (const auto& e : fs::directory_iterator(target_, ec))
        if (!is_frame(e.path()))
          return target_.string() + ": the folder holds other files than frame_*.png; "
                                    "give an empty or new folder";
    }
    if (!fs::create_directory(tmp_, ec) || ec)
      return target_.string() + ": cannot create the frame folder (" + ec.message() + ")";
    return "";
  }
  std::string write(const render::Image& frame) override {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", count_++);
    const auto bytes = render::encode_png(frame);
    const fs::path p = tmp_ / name;
    std::FILE* f = std::fopen(p.c_str(), "wb");
    const bool ok = f && !bytes.empty() && std::fwrite(bytes.data(), 1, bytes.size(), f) == bytes.size();
    if (f && std::fclose(f) != 0) return p.string() + ": write failed";
    return ok ? "" : p.string() + ": write failed";
  }
  std::string finish() override {
    std::error_code ec;
    if (fs::exists(target_, ec)) fs::remove_all(target_, ec);
    if (ec) return target_.string() + ": cannot replace the old frames (" + ec.message() + ")";
    fs::rename(tmp_, target_, ec);
    if (ec) return target_.string() + ": cannot move the frames into place (" + ec.message() + ")";
    unregister_temp_path(tmp_.c_str());
    tmp_.clear();
    return "";
  }

 private:
  static bool is_frame(const fs::path& p) {
    const std::string n = p.filename().string();
    return n.rfind("frame_", 0) == 0 && p.extension() == ".png";
  }
  fs::path target_, tmp_;
  int count_ = 0;
};

class VideoOutput : public FrameOutput {
 public:
  std::string open(const std::string& path, int w, int h, double fps) {
    const std::string ffmpeg = find_ffmpeg();
    if (ffmpeg.empty())
      return "cannot write " + path + ": the ffmpeg executable was not found on PATH "
             "(install it: scripts/setup, or apt-get install ffmpeg)";
    return encoder_.start(ffmpeg, path, w, h, fps);
  }
  std::string write(const render::Image& frame) override { return encoder_.write(frame.rgba); }
  std::string finish() override { return encoder_.finish(); }

 private:
  VideoEncoder encoder_;
};

}  // namespace

std::unique_ptr<FrameOutput> open_output(OutputKind kind, const std::string& path, int width,
                                         int height, double fps, std::string& error) {
  error.clear();
  switch (kind) {
    case OutputKind::png: {
      auto out = std::make_unique<PngOutput>(path);
      if (!out->ok()) error = path + ": cannot write the output file";
      return error.empty() ? std::move(out) : nullptr;
    }
    case OutputKind::frames: {
      auto out = std::make_unique<FolderOutput>(path);
      error = out->open();
      return error.empty() ? std::move(out) : nullptr;
    }
    case OutputKind::mp4: {
      auto out = std::make_unique<VideoOutput>();
      error = out->open(path, width, height, fps);
      return error.empty() ? std::move(out) : nullptr;
    }
  }
  return nullptr;
}

}  // namespace sidestep::outputs
