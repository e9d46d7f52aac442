#version 330 core
in vec2 v_uv;
in vec4 v_colour;
uniform sampler2D atlas;  // coverage in red; white where shapes sample it
out vec4 frag;
void main() { frag = vec4(v_colour.rgb, v_colour.a * texture(atlas, v_uv).r); }
