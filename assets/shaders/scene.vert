#version 330 core
layout(location = 0) in vec2 position;  // pixels, y down
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 colour;
uniform vec2 framebuffer_size;
out vec2 v_uv;
out vec4 v_colour;
void main() {
  vec2 ndc = position / framebuffer_size * 2.0 - 1.0;
  gl_Position = vec4(ndc.x, -ndc.y, 0.0, 1.0);
  v_uv = uv;
  v_colour = colour;
}
