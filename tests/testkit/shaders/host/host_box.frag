#version 450
layout(location = 0) flat in vec3 face_radiance;
layout(location = 0) out vec4 colour;

void main() { colour = vec4(face_radiance, 1.0); }
