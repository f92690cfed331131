#include "frame_graph.hpp"

#include <cmath>
#include <glm/glm.hpp>

#include "morgana/atmosphere/profiles.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/engine/vk_dispatch.hpp"
#include "morgana/ocean/spectrum.hpp"
#include "morgana/ocean/surface_light.hpp"
#include "morgana/scene/scene_schema.hpp"
#include "morgana/scene/scene_waves.hpp"
#include "morgana/sun/solar_position.hpp"
#include "morgana/sky/hosek_wilkie.hpp"
#include "common/glsl_cpp.hpp"
#include "morgana/tonemap/settings.hpp"

namespace morgana::scene {

namespace {
constexpr VkFormat kHdrFormat = VK_FORMAT_R16G16B16A16_SFLOAT;

tonemap::Settings tonemap_settings(const Tonemap& t) {
  tonemap::Settings s;
  s.op = tonemap::operator_from_name(t.op);
  s.auto_exposure = t.auto_exposure;
  if (t.auto_exposure)
    s.ev_compensation = t.ev;
  else
    s.ev100 = t.ev;
  s.tau_up_s = t.tau_up_s;
  s.tau_down_s = t.tau_down_s;
  s.white_point = t.white_point;
  s.output = tonemap::output_from_name(t.output);
  s.paper_white_nits = t.paper_white_nits;
  s.dither = t.dither;
  return s;
}

// The sun-excluding meter leaves out pixels brighter than this fraction of the disc's luminance (at its
// reference air mass): a mirage's lower rows are dimmer than the disc but still far above the sky around it.
constexpr double kSunMeterFraction = 1.0 / 64.0;

tonemap::Settings frame_tonemap_settings(const Scene& scene, double sun_true_elevation) {
  tonemap::Settings s = tonemap_settings(scene.tonemap);
  if (scene.tonemap.meter_excludes_sun && s.auto_exposure) {
    const glm::dvec3 disc = ocean::sun_light(scene.sky.turbidity, sun_true_elevation).radiance;
    s.meter_max_luminance = kSunMeterFraction * s.luminance_scale * glsl::luminance_rec709(disc);
  }
  return s;
}

}  // namespace

FrameModules::FrameModules(Context& c)
    : ctx(c), sky(c), sky_texture(c, sky), sun(c), waves(c), surface(c), tonemapper(c), tables_gpu(c) {}

void validate(const Scene& s) {
  validate_scene(s);
  tonemap::validate(tonemap_settings(s.tonemap));
  if (s.ocean.spectrum != "jonswap" && s.ocean.spectrum != "pm")
    throw InputError("ocean.spectrum = \"" + s.ocean.spectrum + "\" is not one of jonswap, pm");
  if (s.ocean.fft_size < 64 || s.ocean.fft_size > 512 || (s.ocean.fft_size & (s.ocean.fft_size - 1)))
    throw InputError("ocean.fft_size = " + std::to_string(s.ocean.fft_size) + " is not one of 64, 128, 256, 512");
}

PreparedScene prepare(const Scene& s, const PreparedScene* previous) {
  validate(s);
  if (s.sun.date_utc) {
    sun::parse_iso8601(*s.sun.date_utc, "sun.date_utc");
    require_range("sun.latitude_deg", s.sun.latitude_deg, -90.0, 90.0);
    require_range("sun.longitude_deg", s.sun.longitude_deg, -180.0, 180.0);
  }
  // A profile file is read once: a scene naming the same profile again reuses it.
  PreparedScene prepared = previous && previous->profile_name == s.atmosphere.profile
                               ? *previous
                               : PreparedScene{s.atmosphere.profile, atmosphere::load_profile(s.atmosphere.profile), {}};
  // Gravity at the scene's place: the sun's when the scene gives a date and place.
  prepared.profile.latitude_deg = s.sun.date_utc ? s.sun.latitude_deg : s.atmosphere.latitude_deg;
  prepared.table_settings = {};
  if (!s.atmosphere.bands_nm.empty()) prepared.table_settings.bands_nm = s.atmosphere.bands_nm;
  return prepared;
}

graph::ImageHandle import_target(graph::Graph& g, const FrameTarget& target) {
  return g.import_image(
      "target", {target.image.extent.width, target.image.extent.height, uint32_t(target.image.format)},
      {uint32_t(target.layout_before), graph::kStageAllCommands,
       target.layout_before == VK_IMAGE_LAYOUT_UNDEFINED ? graph::kAccessNone : graph::kAccessMemoryWrite},
      {uint32_t(target.layout_after), target.next_stage, target.next_access});
}

morgana::Camera scene_camera(const Scene& s) {
  morgana::Camera c;
  c.position = {0.0, 0.0, s.camera.height_m};
  c.yaw = glm::radians(s.camera.yaw_deg);
  c.pitch = glm::radians(s.camera.pitch_deg);
  c.fov_y = glm::radians(s.camera.fov_deg);
  c.aspect = double(s.width) / double(s.height);
  c.height_px = s.height;
  return c;
}

SunPosition sun_position(const Scene& s) {
  if (s.sun.date_utc) {
    const double julian_day = sun::parse_iso8601(*s.sun.date_utc, "sun.date_utc") + s.time_s / 86400.0;
    const sun::SolarPosition p = sun::solar_position(julian_day, s.sun.latitude_deg, s.sun.longitude_deg);
    return {p.elevation, p.azimuth};
  }
  const double degrees = s.sun.elevation_deg + s.sun.elevation_rate_deg_per_s * s.time_s;
  return {glm::radians(std::clamp(degrees, -18.0, 90.0)), glm::radians(s.sun.azimuth_deg)};
}

void build_frame(graph::Graph& g, Executor& executor, FrameModules& m, const Scene& scene,
                 const PreparedScene&, const std::shared_ptr<const atmosphere::RefractionTable>& table,
                 graph::ImageHandle output, const FrameTarget& target, FrameReport& report) {
  const uint32_t width = target.image.extent.width, height = target.image.extent.height;
  Scene framed = scene;
  framed.width = width;
  framed.height = height;
  const morgana::Camera camera = scene_camera(framed);
  const SunPosition sun_true = sun_position(scene);

  // The refraction table for the eye height (TableLibrary: built once per height step), uploaded when new.
  report.rebuilt_refraction = table != m.table;
  m.table = table;
  m.sun.set_table(table);
  const graph::ImageHandle table_image = m.tables_gpu.add(g, executor, table);

  // The sky's circumsolar glow is centred on the disc that is seen (its apparent elevation).
  const sky::CookedSky cooked =
      sky::cook(scene.sky.turbidity, scene.sky.albedo, m.sun.sky_sun_elevation(sun_true.elevation));
  const graph::ImageHandle sky_texture = m.sky_texture.add(g, cooked);
  m.sky_texture.bind(executor);
  report.rebuilt_sky_texture = m.sky_texture.rewritten();
  graph::ImageHandle hdr = g.create_image("hdr", {width, height, uint32_t(kHdrFormat)});
  const sun::SunFrame sun_frame{camera.gpu(), sun_true.elevation, sun_true.azimuth, scene.sky.turbidity};
  hdr = m.sun.add(g, table_image, sky_texture, m.sky.sampler(), hdr, sun_frame);


  if (scene.ocean.enabled) {
    report.rebuilt_ocean_spectrum = m.waves.set(waves_settings(scene.ocean));
    const ocean::OceanWavesOutputs waves = m.waves.add(g, scene.time_s);
    m.waves.bind(executor);
    ocean::SurfaceFrame surface;
    surface.camera = camera.gpu();
    surface.sun_direction = direction_from_angles(sun_true.azimuth, sun_true.elevation);
    surface.sun = ocean::sun_light(scene.sky.turbidity, sun_true.elevation);
    surface.sky_irradiance = ocean::sky_irradiance(cooked);
    surface.grid_cell_px = scene.ocean.grid_cell_px;
    const graph::ImageHandle depth = g.create_image("depth", {width, height, uint32_t(ocean::kSurfaceDepthFormat)});
    hdr = m.surface.add(g, executor, waves, table_image, sky_texture, m.sky.sampler(), *table, hdr, depth, surface).hdr;
  }

  if (target.hdr_output) {
    // Linear radiance for EXR: a blit converts RGBA16F to the target's float format.
    g.add_pass("hdr_output", graph::PassKind::Transfer,
               [&](graph::PassBuilder& b) {
                 b.read(hdr, graph::Use::TransferSrc);
                 output = b.write(output, graph::Use::TransferDst);
               },
               [hdr, output, width, height](const graph::PassContext& pc) {
                 VkImageBlit blit{};
                 blit.srcSubresource = blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
                 blit.srcOffsets[1] = blit.dstOffsets[1] = {int32_t(width), int32_t(height), 1};
                 vkCmdBlitImage(recording(pc).cmd, image(pc, hdr).image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                image(pc, output).image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit, VK_FILTER_NEAREST);
               });
  } else {
    const double frame_seconds = m.last_time_s ? std::max(0.0, scene.time_s - *m.last_time_s) : 0.0;
    m.tonemapper.add_passes(g, executor, hdr, output, frame_tonemap_settings(scene, sun_true.elevation),
                            frame_seconds);
  }
  m.last_time_s = scene.time_s;
}

}  // namespace morgana::scene
