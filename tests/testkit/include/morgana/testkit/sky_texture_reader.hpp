#pragma once
// The sky texture on its own, rendered and brought back to the host: for tools (`morgana sky image`, `bench sky`,
// `report sky`) and tests. A renderer does not need this; it reads the texture through the graph. The reader keeps
// its executor and host buffers across calls, like a frame loop.
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

#include "morgana/engine/context.hpp"
#include "morgana/engine/executor.hpp"
#include "morgana/engine/non_copyable.hpp"
#include "morgana/engine/resources.hpp"
#include "morgana/sky/sky_texture_pass.hpp"
#include "morgana/testkit/readback.hpp"

namespace morgana {
class GpuTimer;
}

namespace morgana::sky {

class SkyTextureReader : NonCopyable {
 public:
  SkyTextureReader(Context& ctx, SkyTexturePass& pass);
  ~SkyTextureReader();

  // The texture's texels as RGBA floats (from fp16), width x height, row 0 = horizon, column 0 = towards the sun.
  // With a timer, the passes ("sky_texture", "sky_readback") are timed.
  std::vector<float> texels(const CookedSky& sky, std::uint32_t width, std::uint32_t height, GpuTimer* timer = nullptr);

  // Median GPU time in ms of the "sky_texture" pass over `frames` frames (after one untimed warm-up frame).
  double median_pass_ms(const CookedSky& sky, std::uint32_t width, std::uint32_t height, std::uint32_t frames);

  // sample_sky() through a width x height texture along each direction (unit, world frame of sky_sun_direction()).
  std::vector<glm::vec3> sample(const CookedSky& sky, std::uint32_t width, std::uint32_t height,
                                std::span<const glm::vec3> directions);

 private:
  void ensure_host_buffer(Buffer& buffer, VkDeviceSize bytes, VkBufferUsageFlags usage);
  Context& ctx_;
  SkyTexturePass& pass_;
  Pipeline probe_;
  Executor executor_;
  testkit::Readback texels_;
  Buffer directions_, radiance_;
};

}  // namespace morgana::sky
