#pragma once
// The window's back buffer as a PNG (glReadPixels, encoded by render/image_io), written
// atomically. Call after drawing and before swapping buffers.
#include <string>

#include "render/gl_api.h"

namespace sidestep::editor {

// Returns "" or an error message naming the path.
// The read buffer of a double-buffered window is its back buffer.
std::string save_screenshot(const render::GlApi& gl, const std::string& path, int width,
                            int height);

}  // namespace sidestep::editor
