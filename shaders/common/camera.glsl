// The view camera every screen pass shares (world frame: x east, y north, z up; metres). The host fills the
// block from morgana::CameraGpu (engine/include/morgana/engine/camera.hpp), 64 bytes, std140/std430 identical.
// A general pinhole: the ray through NDC (x, y) (y down) is centre_ray + x right - y up, where right and up are
// orthogonal to the view axis and centre_ray may lean off it (sub-pixel jitter, an off-centre projection).
// Also compiled as C++ (shaders/common/glsl_cpp.hpp; no swizzles): the CPU's culling uses the same projection.
#ifndef MORGANA_CAMERA_GLSL
#define MORGANA_CAMERA_GLSL

struct CameraGpu {
  vec4 right;       // xyz: right axis * tan(fov_x / 2)
  vec4 up;          // xyz: up axis * tan(fov_y / 2)
  vec4 centre_ray;  // xyz: the ray through the image centre; its component along the view axis is 1
  vec4 position;    // xyz: eye position (z = height above mean sea level), w: pixel angular size (rad)
};

// World-space unit view ray through uv in [0,1]^2 (v = 0 at the top row).
vec3 camera_ray(IN(CameraGpu) camera, vec2 uv) {
  vec2 ndc = uv * 2.0 - 1.0;
  return normalize(vec3(camera.centre_ray) + ndc.x * vec3(camera.right) - ndc.y * vec3(camera.up));
}

// The unit view axis (depth is measured along it): up x right for a right-handed frame.
vec3 camera_axis(IN(CameraGpu) camera) { return normalize(cross(vec3(camera.up), vec3(camera.right))); }

// The inverse of camera_ray for an eye-relative point or a direction: (ndc.x w, ndc.y w, w), w its depth along the
// view axis (clip coordinates without z; ndc = xy / w).
vec3 camera_project(IN(CameraGpu) camera, IN(vec3) relative) {
  vec3 right = vec3(camera.right), up = vec3(camera.up), centre = vec3(camera.centre_ray);
  real right2 = dot(right, right), up2 = dot(up, up);
  real w = dot(relative, camera_axis(camera));
  return vec3((dot(relative, right) - w * dot(centre, right)) / right2,
              (w * dot(centre, up) - dot(relative, up)) / up2, w);
}

#endif
