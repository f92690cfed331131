#pragma once
// morgana's front door: renders a scene into an image the caller owns, recording into the caller's command
// buffer (library mode, docs/design.md §4). Each frame assembles a render graph from the modules the scene
// needs; precomputation (refraction tables, ocean spectrum) re-runs only when its inputs change.
//
// The frame contract (docs/integration.md): record() never submits, waits or touches the queue. The host says
// which frame it records and how many have completed (FrameInfo); morgana keeps a copy of everything a frame
// writes per frame in flight and frees what it replaces once the frames that used it have completed. Teardown:
// the host waits for every frame it recorded, calls frames_completed() with the final count, then destroys the
// Renderer (which checks and reports a broken precondition through the error callback).
#include <vulkan/vulkan.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "morgana/engine/camera.hpp"
#include "morgana/engine/context.hpp"
#include "morgana/engine/export.hpp"
#include "morgana/engine/frame_loop.hpp"
#include "morgana/engine/non_copyable.hpp"
#include "morgana/engine/resources.hpp"
#include "morgana/engine/timing.hpp"
#include "morgana/scene/frame_lighting.hpp"
#include "morgana/scene/scene.hpp"
#include "morgana/tonemap/tonemapper.hpp"

namespace morgana::scene {

// The host's target: any colour-attachment-capable format (UNORM gets the sRGB curve in the shader, SRGB
// formats are encoded by the hardware, float formats receive linear HDR when `hdr_output`).
struct FrameTarget {
  ImageRef image;
  VkImageLayout layout_before = VK_IMAGE_LAYOUT_UNDEFINED;  // UNDEFINED: previous contents discarded
  VkImageLayout layout_after = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  VkPipelineStageFlags2 next_stage = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;  // the host's next use of the image
  VkAccessFlags2 next_access = VK_ACCESS_2_MEMORY_READ_BIT;
  bool hdr_output = false;  // write linear radiance x pre_exposure() (no tone mapping): for EXR output
  // The host's view (position, orientation, projection, jitter, depth convention; Camera::from_matrices takes its
  // matrices); none: the scene's camera at the target's size. Its aspect must be the target's.
  std::optional<morgana::Camera> camera;
};

// The split frame's first half (record_scene): sky, sun and sea as linear HDR radiance and depth, into the host's
// images, so that the host can draw its own geometry into them before record_display. HDR alpha is 0 on sea
// pixels, 1 on sky (a sea mask). Depth follows the camera's convention (near plane, far plane or infinite,
// reversed-Z): the sea's depth, the far value elsewhere, so host geometry drawn with the same matrices and a
// depth test is hidden where the sea is in front of it (its submerged part) and covers sky and sea elsewhere.
struct SceneTarget {
  ImageRef hdr;    // VK_FORMAT_R16G16B16A16_SFLOAT, usage COLOR_ATTACHMENT | SAMPLED
  ImageRef depth;  // VK_FORMAT_D32_SFLOAT, usage DEPTH_STENCIL_ATTACHMENT (| SAMPLED to read it), the same size
  VkImageLayout hdr_layout_before = VK_IMAGE_LAYOUT_UNDEFINED;    // previous contents are overwritten
  VkImageLayout depth_layout_before = VK_IMAGE_LAYOUT_UNDEFINED;
  // Left for the host's geometry pass: as attachments, visible to its colour and depth stages.
  VkImageLayout hdr_layout_after = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  VkImageLayout depth_layout_after = VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
  VkPipelineStageFlags2 next_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT |
                                     VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT |
                                     VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT;
  VkAccessFlags2 next_access = VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                               VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                               VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  std::optional<morgana::Camera> camera;  // as FrameTarget::camera
  // The host drew its opaque geometry into `hdr` and `depth` first (with the same camera; layouts_before: where it
  // left them, not UNDEFINED): the sky and the sun are drawn only where its depth holds the far value, the sea is
  // depth-tested against it, and its pixels keep their colour and alpha. The first such frame makes the sky's
  // depth-tested pipelines. The HDR radiance it writes is multiplied by Renderer::pre_exposure(), as after.
  bool depth_holds_host_geometry = false;
  // Optional (image VK_NULL_HANDLE: none), the foam AOV: VK_FORMAT_R8_UNORM (ocean::kFoamFormat), usage
  // COLOR_ATTACHMENT (| SAMPLED for the default layout after), the HDR image's size; its contents are overwritten
  // with the whitecap coverage (0..1) of every sea pixel, 0 elsewhere, and left in foam_layout_after for any stage.
  ImageRef foam;
  VkImageLayout foam_layout_after = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
};

// The split frame's second half (record_display): the HDR image record_scene wrote (and the host drew into),
// exposed and tone-mapped into a FrameTarget.
struct DisplaySource {
  ImageRef hdr;
  VkImageLayout layout_before = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  VkPipelineStageFlags2 stage_before = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;  // the host's last write
  VkAccessFlags2 access_before = VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT;
  VkImageLayout layout_after = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
};

// Refraction tables for a new eye height: built before the frame (deterministic; offline rendering, tests) or on
// a worker thread while the nearest finished one is used (real-time hosts: no hitch when the camera moves).
enum class TableBuilds { blocking, asynchronous };

struct RendererOptions {
  uint32_t frames_in_flight = 1;  // [1, 4]: frames recorded before the host waits for the oldest
  TableBuilds table_builds = TableBuilds::blocking;
  // Errors record() meets (the frame is then skipped: the target cleared to black and left as asked). Default:
  // written to stderr. Also told when the teardown precondition is broken.
  std::function<void(const std::string& message)> on_error;
};

struct FrameReport {
  std::vector<std::string> executed_passes;  // in order
  std::vector<std::string> culled_passes;
  std::vector<PassTime> timings;  // valid after the frame's command buffer completed and timings() was called
  bool rebuilt_refraction = false;
  bool rebuilt_sky_texture = false;
  bool rebuilt_ocean_spectrum = false;
  double sea_horizon_rad = 0.0;  // apparent altitude where the frame's sea meets the sky (0 without a sea)
  bool skipped = false;  // an error skipped the frame (its message went to on_error)
  std::string error;
};

// The scene's own camera (position, yaw, pitch, roll, field of view) at the scene's width and height.
MORGANA_API morgana::Camera scene_camera(const Scene& scene);

class MORGANA_API Renderer : NonCopyable {
 public:
  explicit Renderer(Context& ctx, const RendererOptions& options = {});
  ~Renderer();

  // Validates everything the scene names (ranges, enums, the date, the profile file, which is read here once)
  // and takes it; throws InputError naming the bad parameter. Cheap when nothing changed.
  // The scene's quality preset (`quality`, auto: by the device, quality.hpp) fills the settings it leaves open.
  void set_scene(const Scene& scene);
  const Scene& scene() const;        // as set
  const Scene& drawn_scene() const;  // with its quality preset applied: what record() draws

  // Records one view of frame `frame.index` at the scene's time into `cmd` (several calls per frame: several
  // views). Never throws once it has begun recording: errors go to on_error and the frame is skipped. With
  // `time`, timestamps are written for each pass (per frame in flight).
  void record(VkCommandBuffer cmd, const FrameTarget& target, const FrameInfo& frame, bool time = false);
  // The same for a caller that waits for each frame before recording the next (offline rendering): each call is
  // a new frame, all earlier ones completed (two views in one frame need the FrameInfo overload).
  void record(VkCommandBuffer cmd, const FrameTarget& target, bool time = false);
  // The split frame: record_scene (sky, sun, sea into the host's HDR and depth), the host's own drawing, then
  // record_display (exposure, tone mapping) — same frame index, in this order, in one or two command buffers
  // submitted in order. Like record(), they never throw once recording began: errors skip the frame.
  void record_scene(VkCommandBuffer cmd, const SceneTarget& target, const FrameInfo& frame, bool time = false);
  void record_display(VkCommandBuffer cmd, const DisplaySource& source, const FrameTarget& target,
                      const FrameInfo& frame, bool time = false);
  // The factor morgana's radiance is multiplied by before it is written to the HDR image (RGBA16F): 1, or less
  // when the scene's sun disc would come within a factor 2 of 65504, so that nothing clips. Host radiance written
  // between record_scene and record_display must be multiplied by it too; divide the HDR image by it for radiance
  // in the sky model's units (W m^-2 sr^-1 per linear Rec. 709 channel; x 683 lm/W: cd/m^2). For the scene as set
  // (its time included), the same for every view of the frame (docs/integration.md).
  double pre_exposure() const;
  // The exposure in use (EV100, the exposure scale, the metered luminance): as the GPU last wrote it, so after
  // the frames you have waited for; read without waiting. Before any completed frame: zeros.
  tonemap::Stats exposure() const;
  // The light of the last recorded view's frame for the host's own objects (the sun as a directional light, sky
  // and sea as SH9, haze to a point: frame_lighting.hpp), from the same table and sun the frame was drawn with.
  // Computed on the calling thread (~1-2 ms); before any recorded frame, from the scene's camera (builds a table).
  FrameLighting lighting() const;

  // The host has waited for frames 0 .. count - 1 (after its last fence at teardown).
  void frames_completed(uint64_t count);
  // Blocks until the refraction table of the scene's eye height is built (asynchronous mode).
  void wait_ready();
  // The last recorded frame's report; with read_timings, its pass times when its frame has completed (else the
  // timings stay empty: nothing waits).
  const FrameReport& report(bool read_timings = false);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace morgana::scene
