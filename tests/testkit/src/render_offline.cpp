#include "morgana/testkit/render_offline.hpp"

#include <cstring>

#include "morgana/engine/error.hpp"
#include "morgana/engine/resources.hpp"
#include "morgana/testkit/offline.hpp"
#include "morgana/testkit/readback.hpp"

namespace morgana::scene {

OfflineFrame render_offline(Context& ctx, Renderer& renderer, bool hdr, const std::optional<morgana::Camera>& camera) {
  const Scene& s = renderer.scene();
  const VkFormat format = hdr ? VK_FORMAT_R32G32B32A32_SFLOAT : VK_FORMAT_R8G8B8A8_UNORM;
  Image image = create_image(ctx, {{s.width, s.height}, format, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT});
  FrameTarget target;
  target.image = image.ref;
  target.layout_after = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  target.next_stage = VK_PIPELINE_STAGE_2_TRANSFER_BIT;
  target.next_access = VK_ACCESS_2_TRANSFER_READ_BIT;
  target.hdr_output = hdr;
  target.camera = camera;
  testkit::submit_and_wait(ctx, [&](VkCommandBuffer cmd) { renderer.record(cmd, target, true); });
  OfflineFrame frame{s.width, s.height, {}, renderer.report(true)};
  if (frame.report.skipped) {
    destroy(ctx, image);
    throw Error(frame.report.error);  // offline callers want the error itself
  }
  const std::vector<uint8_t> bytes =
      testkit::Readback::read_image(ctx, image.ref, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  destroy(ctx, image);
  frame.rgba.resize(size_t(s.width) * s.height * 4);
  if (hdr)
    std::memcpy(frame.rgba.data(), bytes.data(), bytes.size());
  else
    for (size_t i = 0; i < frame.rgba.size(); ++i) frame.rgba[i] = float(bytes[i]) / 255.0f;
  return frame;
}

}  // namespace morgana::scene
