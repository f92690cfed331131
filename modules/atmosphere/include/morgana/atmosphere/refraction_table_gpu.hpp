#pragma once
// The refraction tables on the GPU, one copy each, read by the sun pass and the ocean through
// shaders/common/refraction_table.glsl (RGBA32F: a row of samples per band, the bands' axis maps from half the
// image's height). Images come from a small pool of one
// capacity: a table not resident is uploaded into an image no frame in flight reads, from the staging ring, by a
// transfer pass of the frame's graph. Once the pool has grown to the frames in flight (and views) no new eye
// height allocates, and nothing waits: an image's old table is simply overwritten once its last frame completed.
#include <vulkan/vulkan.h>

#include <memory>
#include <vector>

#include "morgana/atmosphere/refraction_table.hpp"
#include "morgana/engine/executor.hpp"
#include "morgana/engine/export.hpp"
#include "morgana/engine/graph.hpp"
#include "morgana/engine/non_copyable.hpp"
#include "morgana/engine/resources.hpp"

namespace morgana::atmosphere {

class MORGANA_API RefractionTableGpu : NonCopyable {
 public:
  explicit RefractionTableGpu(Context& ctx);
  ~RefractionTableGpu();

  // Imports the image that holds `table` into the graph, with its upload pass first when the table is not
  // resident, and binds it on `executor`. Readers sample the returned handle (vertex or fragment) with sampler().
  // A table is known by its object: the same shared_ptr is resident, another one is uploaded.
  graph::ImageHandle add(graph::Graph& graph, Executor& executor, const std::shared_ptr<const RefractionTable>& table);
  VkSampler sampler() const { return sampler_; }

  size_t images() const { return entries_.size(); }
  int uploads() const { return uploads_; }

 private:
  struct Entry {
    Image image;
    std::shared_ptr<const RefractionTable> table;
    uint64_t last_frame = 0;
    bool written = false;  // holds `table` in SHADER_READ_ONLY layout
  };
  Context& ctx_;
  VkSampler sampler_ = VK_NULL_HANDLE;
  VkExtent2D capacity_{};
  std::vector<Entry> entries_;
  int uploads_ = 0;
};

}  // namespace morgana::atmosphere
