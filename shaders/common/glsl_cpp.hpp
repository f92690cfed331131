#pragma once
// The shared formulas compiled as C++ (docs/design.md §11), so a CPU reference runs the very formula its shader
// runs. The one wrapper around shaders/common/*.glsl for modules and tests alike; the precision is the namespace:
//   morgana::glsl      `real` = double, vecN = dvecN: the CPU references (physics in double precision);
//   morgana::glsl_f32  `real` = float, as the shaders run: emulations of a GPU pass that must round like it
//                      (the ocean FFT and spectrum update). Only files whose literals are valid in fp32 C++
//                      (no double literal next to a float argument) are compiled here.
// Internal linkage: the GLSL has no `inline`, so every translation unit gets its own copy of what it uses.
// A new shared file goes into the list of each precision that calls it.
#include <cmath>
#include <cstdint>
#include <glm/glm.hpp>

#include "morgana/engine/camera.hpp"

// The parameter qualifiers of the subset (glsl_prelude.glsl gives their GLSL meaning).
#define IN(T) const T&
#define OUT(T) T&
#define INOUT(T) T&
// GLSL's scalar and vector names at one precision.
#define MORGANA_GLSL_TYPES(real_type)                                                                                \
  using namespace glm;                                                                                               \
  using real = real_type;                                                                                            \
  using uint = std::uint32_t; /* the shaders' 32-bit unsigned integer */                                             \
  using vec2 = glm::vec<2, real>;                                                                                    \
  using vec3 = glm::vec<3, real>;                                                                                    \
  using vec4 = glm::vec<4, real>;                                                                                    \
  using mat3 = glm::mat<3, 3, real>;

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wunused-variable"

namespace morgana::glsl {
MORGANA_GLSL_TYPES(double)
namespace {
#include "common/camera.glsl"
#include "common/hosek_wilkie.glsl"
#include "common/hosek_wilkie_sun.glsl"
#include "common/refraction_table.glsl"
#include "common/sky_texture.glsl"
#include "common/sky_dome.glsl"
#include "common/sun_sky_lookup.glsl"
#include "common/sun_image.glsl"
#include "common/ocean_brdf.glsl"
#include "common/ocean_phase.glsl"
#include "common/ocean_spectrum_update.glsl"
#include "common/ocean_surface.glsl"
#include "common/tonemap.glsl"
#include "common/aerial_perspective.glsl"
}  // namespace

// The float block the host uploads, widened for the shared camera formulas.
inline CameraGpu camera_gpu(const morgana::CameraGpu& c) {
  return {vec4(c.right), vec4(c.up), vec4(c.centre_ray), vec4(c.position)};
}
}  // namespace morgana::glsl

namespace morgana::glsl_f32 {
MORGANA_GLSL_TYPES(float)
namespace {
#include "common/ocean_fft_radix.glsl"
#include "common/ocean_phase.glsl"
#include "common/ocean_spectrum_update.glsl"
}  // namespace
}  // namespace morgana::glsl_f32

#undef MORGANA_GLSL_TYPES
#pragma GCC diagnostic pop
