#include "morgana/atmosphere/refraction_table_gpu.hpp"

#include <algorithm>

#include "morgana/engine/context.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/engine/frame_loop.hpp"
#include "morgana/engine/vk_dispatch.hpp"

namespace morgana::atmosphere {

namespace {

constexpr VkFormat kRefractionTableFormat = VK_FORMAT_R32G32B32A32_SFLOAT;  // the texels of RefractionTable::texels

// Images made at once when the pool is empty: 3 frames in flight x 2 views, plus the two a new table needs, so a
// moving camera allocates nothing after its first frame.
constexpr size_t kPoolImages = 8;
constexpr uint32_t kSampleQuantum = 8192;  // the refinement's most samples per band: one capacity for every table
constexpr uint64_t kReaders = graph::kStageVertexShader | graph::kStageFragmentShader | graph::kStageComputeShader;
constexpr graph::ImportState kResident{graph::kLayoutShaderReadOnly, kReaders, graph::kAccessShaderSampledRead};
// Left for later frames only: the upload is culled when no pass of this frame samples the table.
constexpr graph::ImportState kLeftResident{graph::kLayoutShaderReadOnly, kReaders, graph::kAccessShaderSampledRead,
                                           false};
// An image is rewritten only when no frame in flight reads it, so its old contents and their reads are done.
constexpr graph::ImportState kRewritten{graph::kLayoutUndefined, graph::kStageNone, graph::kAccessNone};
}  // namespace

RefractionTableGpu::RefractionTableGpu(Context& ctx) : ctx_(ctx) {
  sampler_ = create_sampler(ctx, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE);
}

RefractionTableGpu::~RefractionTableGpu() {
  for (Entry& e : entries_) destroy(ctx_, e.image);
  destroy(ctx_, sampler_);
}

graph::ImageHandle RefractionTableGpu::add(graph::Graph& graph, Executor& executor,
                                           const std::shared_ptr<const RefractionTable>& table) {
  if (!table || table->texel_columns() < 2 || table->bands_nm.empty() ||
      table->texels.size() != size_t(table->texel_columns()) * size_t(table->texel_rows()) * 4)
    throw Error("RefractionTableGpu::add: an empty refraction table");
  const FrameLoop& frames = ctx_.frames();
  const uint64_t now = frames.frame().index;
  // Rows: the bands' samples, then their axis maps from half the image's height (refraction_table.glsl), so the
  // capacity holds twice the most bands seen.
  const uint32_t bands = uint32_t(table->bands_nm.size());
  const VkExtent2D needed{uint32_t(table->texel_columns()), 2 * bands};
  if (needed.width > capacity_.width || needed.height > capacity_.height) {
    // A larger table than any before: a new capacity; the old images go once their frames have completed.
    capacity_ = {std::max(capacity_.width, (needed.width + kSampleQuantum - 1) / kSampleQuantum * kSampleQuantum),
                 std::max(capacity_.height, needed.height)};
    for (Entry& e : entries_) ctx_.frames().release_later([ctx = &ctx_, image = e.image]() mutable { destroy(*ctx, image); });
    entries_.clear();
  }
  auto entry = std::find_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.table == table; });
  if (entry != entries_.end() && !entry->written && !frames.completed(entry->last_frame)) {
    entry->table.reset();  // its upload was culled or given up; a frame in flight may still transition it
    entry = entries_.end();
  }
  const bool resident = entry != entries_.end() && entry->written;
  if (entry == entries_.end()) {
    // The least recently used image that no frame in flight reads, or a new one.
    entry = entries_.end();
    for (auto e = entries_.begin(); e != entries_.end(); ++e)
      if (frames.completed(e->last_frame) && (entry == entries_.end() || e->last_frame < entry->last_frame)) entry = e;
    if (entry == entries_.end()) {
      const size_t first_new = entries_.size();
      for (size_t n = entries_.empty() ? kPoolImages : 1; n > 0; --n)
        entries_.push_back({create_image(ctx_, {capacity_, kRefractionTableFormat,
                                                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT})});
      entry = entries_.begin() + ptrdiff_t(first_new);
    }
    entry->table = table;
    entry->written = false;
  }
  entry->last_frame = now;
  const graph::ImageDesc desc{capacity_.width, capacity_.height, uint32_t(kRefractionTableFormat)};
  graph::ImageHandle handle = graph.import_image("refraction table", desc, resident ? kResident : kRewritten, kLeftResident);
  executor.bind(handle, entry->image.ref);
  if (resident) return handle;

  ++uploads_;
  graph::ImageHandle written;
  const size_t index = size_t(entry - entries_.begin());
  graph.add_pass(
      "refraction table upload", graph::PassKind::Transfer,
      [&](graph::PassBuilder& b) { written = b.write(handle, graph::Use::TransferDst); },
      [this, index, table, handle, needed, bands, map_row = capacity_.height / 2](const graph::PassContext& pc) {
        const std::vector<float>& texels = table->texels;
        const StagingSlice staged = ctx_.frames().stage(
            {reinterpret_cast<const uint8_t*>(texels.data()), texels.size() * sizeof(float)});
        VkBufferImageCopy copies[2]{};  // the samples at row 0, the maps at row map_row
        for (uint32_t part = 0; part < 2; ++part) {
          copies[part].bufferOffset = staged.offset + VkDeviceSize(part) * bands * needed.width * 4 * sizeof(float);
          copies[part].imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
          copies[part].imageOffset = {0, int32_t(part * map_row), 0};
          copies[part].imageExtent = {needed.width, bands, 1};
        }
        vkCmdCopyBufferToImage(recording(pc).cmd, staged.buffer, image(pc, handle).image,
                               VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 2, copies);
        entries_[index].written = true;  // resident from the frame that records the copy
      });
  return written;
}

}  // namespace morgana::atmosphere
