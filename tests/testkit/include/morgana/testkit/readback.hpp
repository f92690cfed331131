#pragma once
// The test kit's one readback: a transfer pass that copies an image (mip 0, all layers, tightly packed layer after
// layer) or a buffer into a host-visible buffer imported into the same graph, so the graph places the barriers
// (final state: host read). The host buffer is kept across frames of the same size.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "morgana/engine/context.hpp"
#include "morgana/engine/executor.hpp"
#include "morgana/engine/graph.hpp"
#include "morgana/engine/non_copyable.hpp"
#include "morgana/engine/resources.hpp"

namespace morgana::testkit {

// Bytes of an RGBA16F image as floats.
std::vector<float> halves_to_floats(std::span<const std::uint8_t> bytes);

class Readback : NonCopyable {
 public:
  explicit Readback(Context& ctx);
  ~Readback();

  // Adds the copy pass `name` reading `source` (described by `desc`, its format one of texel_size()'s); the copy
  // keeps the passes that write `source` alive. Bind with bind(), read after the frame has completed.
  void add(graph::Graph& g, graph::ImageHandle source, const graph::ImageDesc& desc,
           const std::string& name = "readback");
  void add(graph::Graph& g, graph::BufferHandle source, std::uint64_t size_bytes,
           const std::string& name = "readback");
  void bind(Executor& executor) const;

  std::span<const std::uint8_t> bytes() const;
  std::vector<float> halves_as_floats() const;  // the bytes as IEEE half floats (RGBA16F images), widened

  // A whole image outside any frame graph: `src` (mip 0, all layers) in `layout`, which it is left in. Submits and
  // waits (testkit::run_graph).
  static std::vector<std::uint8_t> read_image(Context& ctx, const ImageRef& src, VkImageLayout layout);

 private:
  graph::BufferHandle import_host(graph::Graph& g, std::uint64_t size_bytes, const std::string& name);
  Context& ctx_;
  Buffer host_{};
  graph::BufferHandle handle_{};
};

}  // namespace morgana::testkit
