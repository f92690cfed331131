#pragma once
// The sky and sun passes (docs/design.md §8) as render-graph passes.
// One graph pass, "sun.sky" or, when the sun's disc is drawn too, "sun.sky+disc" (one rendering: on lavapipe a
// pass boundary costs ~0.4 ms).
//   sky   full screen: the sky texture's radiance at each view direction, interpolated over a mesh of its texel
//         centres (the dome, sky_dome.hpp), alpha 1 = sky; below the green band's sea horizon alpha 0 (the
//         ocean's) with the horizon's sky as a defined colour. Views whose dome has more than kDomeMaxCells cells
//         (wide angles) take one bilinear sample per pixel instead: on lavapipe a dome cell costs ~1 us and a
//         texture sample per pixel ~9 ms at 1280x720 (`morgana bench sun --sky dome|per-pixel`).
//         With a sea that covers everything below its horizon (SunFrame::sea_covers_below_horizon), only the
//         rectangle of pixels at or above it (sky_rect) is drawn.
//   disc  only inside the screen rectangle bounding the sun's apparent images: per band the refraction-table
//         lookup -> true direction -> inside the disc? -> Hosek-Wilkie 2013 solar radiance x limb darkening x
//         Beer-Lambert extinction along the bent ray (sun_bands.hpp) -> CIE weights to linear sRGB, added to the
//         target. Not drawn at all when no band images the disc or the rectangle is off screen.
#include <glm/vec4.hpp>
#include <memory>
#include <vector>

#include "morgana/atmosphere/refraction_table.hpp"
#include "morgana/engine/camera.hpp"
#include "morgana/engine/export.hpp"
#include "morgana/engine/graph.hpp"
#include "morgana/engine/non_copyable.hpp"
#include "morgana/engine/pipeline.hpp"
#include "morgana/engine/resources.hpp"
#include "morgana/sun/sun_bands.hpp"
#include "morgana/sun/sun_extent.hpp"
#include "morgana/sun/view_extent.hpp"

namespace morgana {
class Context;
}

namespace morgana::sun {

inline constexpr std::size_t kDomeMaxCells = 6000;  // measured parity with the per-pixel pass: ~6-7k cells

// How sun.sky reads the sky texture: `automatic` takes the dome unless it has more than kDomeMaxCells cells.
enum class SkyShading { automatic, dome, per_pixel };

struct SunFrame {
  CameraGpu camera;              // camera.position.w: pixel angular size (rad), as Camera::gpu() fills it
  double sun_elevation = 0.0;    // rad, true (unrefracted), [-pi/2, pi/2]
  double sun_azimuth = 0.0;      // rad, clockwise from north
  double turbidity = 3.0;        // [1, 10], the sky's
  SkyShading sky_shading = SkyShading::automatic;
  double pre_exposure = 1.0;     // every radiance written is multiplied by it (Renderer::pre_exposure), (0, 1]
  bool reversed_z = false;       // the host depth's convention (add()'s host_depth): far is 0
  // A later pass (the sea) writes every pixel more than a pixel below the green band's sea horizon: the pass draws
  // only the rectangle of pixels at or above 2 pixels below it (sky_rect), the rest is left as it was.
  bool sea_covers_below_horizon = false;
};

class MORGANA_API SunPass : NonCopyable {
 public:
  explicit SunPass(Context& ctx);
  ~SunPass();

  // The CPU table the pass plans with (bands, the sun's apparent box, the sea horizon); its GPU copy comes to
  // add() from atmosphere::RefractionTableGpu. The copy overload keeps the current table when equal.
  void set_table(std::shared_ptr<const atmosphere::RefractionTable> table);
  void set_table(const atmosphere::RefractionTable& table);
  bool has_table() const { return table_ != nullptr; }
  const std::shared_ptr<const atmosphere::RefractionTable>& table() const { return table_; }

  // The pixels the sky pass draws: all of a width x height target, or with frame.sea_covers_below_horizon the
  // rectangle of those whose ray is at or above 2 pixels below the sea horizon (empty: the sea fills the view).
  PixelRect sky_rect(const SunFrame& frame, std::uint32_t width, std::uint32_t height) const;
  // Whether any band images any part of the sun's disc (false: below the sea horizon in every band).
  bool visible(const SunFrame& frame) const;
  // The bounding box of the sun's apparent images (the sun pass's work area; the ocean's glitter can use it).
  ApparentBox apparent_extent(const SunFrame& frame) const;

  // Adds "sun.sky" (with the disc, when visible on screen: "sun.sky+disc"). refraction_table: the set table's
  // GPU copy (RefractionTableGpu::add); sky_texture: the sky module's RGBA16F texture (sampled with sky_sampler,
  // linear + clamp); hdr_target: RGBA16F colour attachment. Returns the new version of hdr_target. The band
  // block goes through the staging ring each frame (no buffer is rewritten under a frame in flight).
  // host_depth (D32, valid when the host drew opaque geometry into hdr_target first): sky and disc are drawn only
  // where it holds the far value (it is tested, not written). The first such add() makes three depth-tested
  // pipelines.
  graph::ImageHandle add(graph::Graph& graph, graph::ImageHandle refraction_table, graph::ImageHandle sky_texture,
                         VkSampler sky_sampler, graph::ImageHandle hdr_target, const SunFrame& frame,
                         graph::ImageHandle host_depth = {});

  // The sky's Hosek-Wilkie parameters should be cooked for this elevation so the circumsolar glow centres on the
  // disc that is seen: the apparent elevation of the disc centre in the green band (the highest image), else (sun
  // below the sea horizon) the true elevation plus the refraction at the green band's sea horizon.
  double sky_sun_elevation(double true_elevation) const;

 private:
  struct Pipelines {
    Pipeline sky, dome, disc;  // the per-pixel sky, the dome mesh, the disc
  };
  Pipelines make_pipelines(VkFormat depth_format);
  const Pipelines& pipelines(bool depth_tested);
  void update_bands(double turbidity);
  Context& ctx_;
  Pipelines colour_only_, depth_tested_;
  VkSampler table_sampler_ = VK_NULL_HANDLE;
  std::shared_ptr<const atmosphere::RefractionTable> table_;
  std::vector<SunBand> bands_;
  double bands_turbidity_ = -1.0;
};

}  // namespace morgana::sun
