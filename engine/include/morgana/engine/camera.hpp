#pragma once
// A pinhole camera in morgana's world frame (x east, y north, z up, metres), and its GPU block
// (shaders/common/camera.glsl). Azimuths are clockwise from north, elevations above the horizontal.
// Two ways to set it: yaw/pitch/roll and a field of view (scenes), or the host's view and projection matrices
// (from_matrices). Either way a sub-pixel jitter (TAA) and the depth convention of the host's depth buffer
// (near plane, optional far plane, reversed-Z) complete it.
#include <glm/glm.hpp>

#include "morgana/engine/export.hpp"

namespace morgana {

struct CameraGpu {
  glm::vec4 right, up, centre_ray, position;
};
static_assert(sizeof(CameraGpu) == 64);

struct MORGANA_API Camera {
  glm::dvec3 position{0.0, 0.0, 10.0};
  double yaw = 0.0;    // rad, view azimuth
  double pitch = 0.0;  // rad
  double roll = 0.0;   // rad, about the view axis; positive banks right (the horizon rises to the image's right)
  double fov_y = 0.87; // rad
  double aspect = 16.0 / 9.0;
  uint32_t height_px = 720;
  glm::dvec2 principal_ndc{0.0};  // where the view axis meets the image (NDC, y down): an off-centre projection
  glm::dvec2 jitter_px{0.0};      // sub-pixel offset of the image content (x right, y down), e.g. a TAA sequence
  // The depth buffer's convention, as the host's projection (depth_projection(): z_ndc = A + B / view depth).
  double near_m = 0.05;
  double far_m = 0.0;      // 0: infinite far plane
  bool reversed_z = false;  // near -> 1, far -> 0 (compare GREATER)

  glm::dvec3 forward() const;  // the view axis
  glm::dvec3 right() const;
  glm::dvec3 up() const;
  // The same ray as camera_ray() in camera.glsl, in double (CPU references, tests).
  glm::dvec3 ray(glm::dvec2 uv) const;
  CameraGpu gpu() const;
  // (A, B) with z_clip = A w + B for a point at view depth w (w = clip w): the host's depth mapping.
  glm::dvec2 depth_projection() const;

  // From the host's matrices in GLM's convention: view space right-handed, looking down -z, y up;
  // clip_from_view a perspective projection to Vulkan's depth range [0, 1] (glm::perspectiveRH_ZO or
  // glm::infinitePerspective with depth 0..1, reversed or not; y up in NDC, or already flipped for Vulkan's y-down
  // framebuffer: a negative [1][1] is taken as flipped). Throws InputError for a projection that is not a pinhole
  // perspective (orthographic, skewed, non-square pixels, non-finite) or a view matrix with scale or shear.
  static Camera from_matrices(const glm::dmat4& view_from_world, const glm::dmat4& clip_from_view,
                              uint32_t height_px);

 private:
  struct Pinhole {
    glm::dvec3 right, up, centre_ray;  // CameraGpu's vectors in double
  };
  Pinhole pinhole() const;
};

// Unit direction of an azimuth (clockwise from north) and elevation, both in rad.
MORGANA_API glm::dvec3 direction_from_angles(double azimuth, double elevation);

}  // namespace morgana
