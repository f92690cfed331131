#version 450
// The reference pass of `morgana bench frame`: one RGBA16F texture sampled into the target, nothing else.
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 colour;
layout(set = 0, binding = 0) uniform sampler2D source;
void main() { colour = texture(source, uv); }
