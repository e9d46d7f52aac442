#pragma once
// The window's back buffer as a PNG (glReadPixels + stb_image_write), written
// atomically. Call after drawing and before swapping buffers.
#include <string>

namespace sidestep::editor {

// Returns "" or an error message naming the path.
std::string save_screenshot(const std::string& path, int width, int height);

}  // namespace sidestep::editor
