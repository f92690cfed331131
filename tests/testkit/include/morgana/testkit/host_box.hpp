#pragma once
// A host's own opaque geometry for the split-frame tests: an axis-aligned box drawn with the host's matrices
// between Renderer::record_scene and record_display, depth-tested against the depth morgana wrote.
#include <vulkan/vulkan.h>

#include <glm/glm.hpp>

#include "morgana/engine/context.hpp"
#include "morgana/engine/non_copyable.hpp"
#include "morgana/engine/pipeline.hpp"
#include "morgana/engine/resources.hpp"

namespace morgana::testkit {

struct HostBox {
  glm::dvec3 centre{0.0};       // world (m)
  glm::dvec3 half_extent{1.0};  // m
  glm::dvec3 radiance{0.0, 7.0, 0.0};  // written as is (the caller multiplies by the frame's pre-exposure)
};

class HostBoxPass : NonCopyable {
 public:
  explicit HostBoxPass(Context& ctx);
  ~HostBoxPass();

  // Draws into `hdr` (COLOR_ATTACHMENT_OPTIMAL) with `depth` (DEPTH_STENCIL_ATTACHMENT_OPTIMAL) loaded, tested
  // (LESS, or GREATER with reversed-Z) and written; the images stay in those layouts. `first`: the host's geometry
  // comes before the scene (SceneTarget::depth_holds_host_geometry): the images are taken from UNDEFINED and
  // cleared first (colour to 0, depth to the far value).
  void draw(VkCommandBuffer cmd, const ImageRef& hdr, const ImageRef& depth, const glm::dmat4& clip_from_world,
            const HostBox& box, bool reversed_z, bool first = false) const;

 private:
  Context& ctx_;
  Pipeline pipeline_;
};

}  // namespace morgana::testkit
