#include "hdr_capture.hpp"

#include <cstring>

#include "image_io.hpp"
#include "screenshot.hpp"

namespace morgana::demo {

HdrCapture::HdrCapture(Context& ctx, VkExtent2D extent, std::string path) : ctx_(ctx), path_(std::move(path)) {
  io::check_writable(path_);
  // RGBA32F: the renderer blits its RGBA16F radiance into it, and the copy is the ImageF layout.
  image_ = create_image(ctx, {extent, VK_FORMAT_R32G32B32A32_SFLOAT, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT});
  pixels_ = create_buffer(ctx, VkDeviceSize(extent.width) * extent.height * 4 * sizeof(float),
                          VK_BUFFER_USAGE_TRANSFER_DST_BIT, Memory::host_visible);
}

HdrCapture::~HdrCapture() {
  destroy(ctx_, pixels_);
  destroy(ctx_, image_);
}

void HdrCapture::record(VkCommandBuffer cmd) { copy_to_host(cmd, image_.ref, pixels_); }

void HdrCapture::save() const {
  io::ImageF exr{image_.ref.extent.width, image_.ref.extent.height, {}};
  exr.rgba.resize(size_t(exr.width) * exr.height * 4);
  std::memcpy(exr.rgba.data(), pixels_.mapped, exr.rgba.size() * sizeof(float));
  io::write_exr(path_, exr);
}

}  // namespace morgana::demo
