#pragma once
// A whole frame offline (tools, tests, goldens): the renderer records into a new image of the scene's size, the
// test kit submits, waits and reads the image back.
#include <cstdint>
#include <optional>
#include <vector>

#include "morgana/engine/context.hpp"
#include "morgana/scene/renderer.hpp"

namespace morgana::scene {

struct OfflineFrame {
  uint32_t width = 0, height = 0;
  std::vector<float> rgba;  // linear HDR when hdr, else display-encoded values in [0, 1]
  FrameReport report;
};
// With `camera`, the host's view (FrameTarget::camera) instead of the scene's camera.
OfflineFrame render_offline(Context& ctx, Renderer& renderer, bool hdr,
                            const std::optional<morgana::Camera>& camera = std::nullopt);

}  // namespace morgana::scene
