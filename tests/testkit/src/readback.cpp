#include "morgana/testkit/readback.hpp"

#include <cstring>

#include <glm/gtc/packing.hpp>

#include "morgana/engine/error.hpp"
#include "morgana/testkit/offline.hpp"

namespace morgana::testkit {

using namespace graph;

Readback::Readback(Context& ctx) : ctx_(ctx) {}
Readback::~Readback() { destroy(ctx_, host_); }

BufferHandle Readback::import_host(Graph& g, std::uint64_t size_bytes, const std::string& name) {
  if (size_bytes == 0) throw Error("readback '" + name + "': nothing to copy");
  if (!host_.buffer || host_.size != size_bytes) {
    destroy(ctx_, host_);
    host_ = create_buffer(ctx_, size_bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, Memory::host_visible);
  }
  handle_ = g.import_buffer(name, {size_bytes}, {}, {kLayoutUndefined, kStageHost, kAccessHostRead});
  return handle_;
}

void Readback::add(Graph& g, ImageHandle source, const ImageDesc& desc, const std::string& name) {
  const std::uint64_t size =
      std::uint64_t(desc.width) * desc.height * desc.layers * texel_size(VkFormat(desc.format));
  const BufferHandle host = import_host(g, size, name);
  g.add_pass(name, PassKind::Transfer,
             [&](PassBuilder& b) {
               b.read(source, Use::TransferSrc);
               b.write(host, Use::TransferDst);
             },
             [source, host, desc](const PassContext& pc) {
               VkBufferImageCopy copy{};
               const bool depth = desc.format == VK_FORMAT_D32_SFLOAT;
               copy.imageSubresource = {VkImageAspectFlags(depth ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT),
                                        0, 0, desc.layers};
               copy.imageExtent = {desc.width, desc.height, 1};
               vkCmdCopyImageToBuffer(recording(pc).cmd, image(pc, source).image,
                                      VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer(pc, host), 1, &copy);
             });
}

void Readback::add(Graph& g, BufferHandle source, std::uint64_t size_bytes, const std::string& name) {
  const BufferHandle host = import_host(g, size_bytes, name);
  g.add_pass(name, PassKind::Transfer,
             [&](PassBuilder& b) {
               b.read(source, Use::TransferSrc);
               b.write(host, Use::TransferDst);
             },
             [source, host, size_bytes](const PassContext& pc) {
               const VkBufferCopy copy{0, 0, size_bytes};
               vkCmdCopyBuffer(recording(pc).cmd, buffer(pc, source), buffer(pc, host), 1, &copy);
             });
}

void Readback::bind(Executor& executor) const { executor.bind(handle_, host_.buffer, host_.size); }

std::span<const std::uint8_t> Readback::bytes() const {
  return {static_cast<const std::uint8_t*>(host_.mapped), std::size_t(host_.size)};
}

std::vector<float> halves_to_floats(std::span<const std::uint8_t> bytes) {
  std::vector<float> values(bytes.size() / 2);
  for (std::size_t i = 0; i < values.size(); ++i) {
    std::uint16_t half;
    std::memcpy(&half, bytes.data() + 2 * i, 2);
    values[i] = glm::unpackHalf1x16(half);
  }
  return values;
}

std::vector<float> Readback::halves_as_floats() const { return halves_to_floats(bytes()); }

std::vector<std::uint8_t> Readback::read_image(Context& ctx, const ImageRef& src, VkImageLayout layout) {
  Graph g;
  const ImageDesc desc{src.extent.width, src.extent.height, std::uint32_t(src.format), src.mip_levels, src.layers};
  const ImageHandle source =
      g.import_image("readback source", desc, {std::uint32_t(layout), kStageAllCommands, kAccessMemoryWrite},
                     {std::uint32_t(layout), kStageAllCommands, kAccessMemoryRead | kAccessMemoryWrite});
  Readback readback(ctx);
  readback.add(g, source, desc);
  const Plan plan = g.compile();
  Executor executor(ctx);
  executor.bind(source, src);
  readback.bind(executor);
  run_graph(ctx, executor, g, plan);
  const std::span<const std::uint8_t> bytes = readback.bytes();
  return {bytes.begin(), bytes.end()};
}

}  // namespace morgana::testkit
