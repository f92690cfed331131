#include "frame_graph.hpp"

#include <cmath>
#include <glm/glm.hpp>

#include "morgana/atmosphere/profiles.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/engine/vk_dispatch.hpp"
#include "morgana/ocean/spectrum.hpp"
#include "morgana/ocean/surface_light.hpp"
#include "morgana/ocean/whitecaps.hpp"
#include "morgana/scene/scene_schema.hpp"
#include "morgana/scene/scene_waves.hpp"
#include "morgana/sun/solar_position.hpp"
#include "morgana/sky/hosek_wilkie.hpp"
#include "morgana/sky/solar.hpp"
#include "common/glsl_cpp.hpp"
#include "morgana/tonemap/settings.hpp"
#include "morgana/tonemap/white_balance.hpp"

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

// The scene's daylight on a level surface (what whitecaps are lit by, shaders/common/ocean_brdf.glsl): the white
// the `daylight` white balance shows neutral.
glm::dvec3 daylight_illuminant(const Scene& scene) {
  const SunPosition sun = sun_position(scene);
  const glm::dvec3 sky = ocean::sky_irradiance(sky::cook(scene.sky.turbidity, scene.sky.albedo, sun.elevation));
  const glm::dvec3 sun_radiance = ocean::disc_mean_radiance(ocean::sun_light(scene.sky.turbidity, sun.elevation));
  return glsl::ocean_level_irradiance(sky, sun_radiance, sky::kSolarRadius, std::sin(sun.elevation));
}

// The display reads pre-exposed radiance: its cd/m^2 per unit is luminance_scale / pre-exposure (the metering
// threshold is in cd/m^2, so it stays).
tonemap::Settings frame_tonemap_settings(const Scene& scene, double sun_true_elevation, double pre_exposure) {
  tonemap::Settings s = tonemap_settings(scene.tonemap);
  if (scene.tonemap.meter_excludes_sun && s.auto_exposure) {
    const glm::dvec3 disc = ocean::sun_light(scene.sky.turbidity, sun_true_elevation).radiance;
    s.meter_max_luminance = kSunMeterFraction * s.luminance_scale * glsl::luminance_rec709(disc);
  }
  if (scene.tonemap.white_balance == "kelvin")
    s.white_balance = tonemap::white_balance_matrix(tonemap::planckian_xy(scene.tonemap.white_balance_k));
  else if (scene.tonemap.white_balance == "daylight") {
    // Deep in twilight the light may be too faint to have a colour: then nothing is balanced.
    const glm::dvec3 daylight = daylight_illuminant(scene);
    if (daylight.r > 0.0 && daylight.g > 0.0 && daylight.b > 0.0)
      s.white_balance = tonemap::white_balance_matrix(tonemap::chromaticity_xy(daylight));
  }
  s.luminance_scale /= pre_exposure;
  return s;
}

// Half of RGBA16F's largest value: the disc's brightest band and the sky it is added to stay below it.
constexpr double kHdrHeadroom = 32752.0;

double frame_pre_exposure(const Scene& scene) {
  // A bound on the brightest image of the disc without its table: the disc's centre seen kBrightestLift higher than
  // its true elevation (less air on the way; refraction lifts the images of a setting sun by 0.5 degrees in the
  // standard atmosphere and up to ~1 degree in the built-in ducts and mirages).
  constexpr double kBrightestLift = 0.035;  // rad, 2 degrees
  const double elevation = std::min(sun_position(scene).elevation + kBrightestLift, glm::radians(90.0));
  const glm::dvec3 disc = ocean::sun_light(scene.sky.turbidity, elevation).radiance;
  const double brightest = std::max({disc.r, disc.g, disc.b});
  return brightest > kHdrHeadroom ? kHdrHeadroom / brightest : 1.0;
}

sun::SkyShading sky_shading(const std::string& name) {
  if (name == "dome") return sun::SkyShading::dome;
  if (name == "per-pixel") return sun::SkyShading::per_pixel;
  return sun::SkyShading::automatic;
}

}  // namespace

FrameModules::FrameModules(Context& c)
    : ctx(c), sky(c), sky_texture(c, sky), sun(c), waves(c), surface(c), tonemapper(c), tables_gpu(c) {}

void validate(const Scene& s) {
  validate_scene(s);
  tonemap::validate(tonemap_settings(s.tonemap));
  if (s.ocean.spectrum != "jonswap" && s.ocean.spectrum != "pm")
    throw InputError("ocean.spectrum = \"" + s.ocean.spectrum + "\" is not one of jonswap, pm");
}

namespace {
void require_eye_above_waves(const PreparedScene& prepared, double eye_height_m, const std::string& name) {
  const std::string problem =
      eye_among_the_crests(eye_height_m, prepared.lowest_eye_height_m, prepared.wave_spectrum.wind_speed_mps);
  if (!problem.empty()) throw InputError(name + ": " + problem);
}
}  // namespace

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
  // Hs costs a quadrature: kept while the sea does not change (set_scene may come every frame).
  ocean::SpectrumParams spectrum = wave_spectrum(s.ocean);
  if (!s.ocean.enabled) spectrum.wind_speed_mps = 0.0;
  const bool same_sea = previous && previous->wave_spectrum.kind == spectrum.kind &&
                        previous->wave_spectrum.wind_speed_mps == spectrum.wind_speed_mps &&
                        previous->wave_spectrum.fetch_km == spectrum.fetch_km;
  prepared.significant_wave_height_m =
      same_sea ? previous->significant_wave_height_m : significant_wave_height_m(s.ocean);
  prepared.lowest_eye_height_m = lowest_eye_height_m(prepared.significant_wave_height_m);
  prepared.wave_spectrum = spectrum;
  require_eye_above_waves(prepared, s.camera.height_m, "camera.height_m");
  prepared.pre_exposure = frame_pre_exposure(s);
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
  c.position = {s.camera.x_m, s.camera.y_m, s.camera.height_m};
  c.yaw = glm::radians(s.camera.yaw_deg);
  c.pitch = glm::radians(s.camera.pitch_deg);
  c.roll = glm::radians(s.camera.roll_deg);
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

morgana::Camera view_camera(const Scene& scene, const PreparedScene& prepared, VkExtent2D extent,
                            const std::optional<morgana::Camera>& host) {
  if (!host) {
    Scene framed = scene;
    framed.width = extent.width;
    framed.height = extent.height;
    return scene_camera(framed);
  }
  morgana::Camera camera = *host;
  const double aspect = double(extent.width) / double(extent.height);
  if (std::abs(camera.aspect / aspect - 1.0) > 1e-3)
    throw InputError("camera: aspect " + std::to_string(camera.aspect) + " is not the target's " +
                     std::to_string(extent.width) + "x" + std::to_string(extent.height) + " (" +
                     std::to_string(aspect) + ")");
  require_range("camera.position.z (m, eye above mean sea level)", camera.position.z, 0.5, 2000.0);
  require_eye_above_waves(prepared, camera.position.z, "camera.position.z");
  require_range("camera.fov_y (rad)", camera.fov_y, glm::radians(0.1), glm::radians(120.0));
  require_range("camera.near_m", camera.near_m, 1e-4, 1e4);
  if (camera.far_m != 0.0) require_range("camera.far_m (0: infinite)", camera.far_m, camera.near_m * 1.001, 1e9);
  require_range("camera.jitter_px.x", camera.jitter_px.x, -1.0, 1.0);
  require_range("camera.jitter_px.y", camera.jitter_px.y, -1.0, 1.0);
  camera.height_px = extent.height;
  return camera;
}

SceneImages build_scene(graph::Graph& g, Executor& executor, FrameModules& m, const Scene& scene,
                        const PreparedScene& prepared,
                        const std::shared_ptr<const atmosphere::RefractionTable>& table,
                        const morgana::Camera& camera, SceneImages images, FrameReport& report) {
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
  const double pre_exposure = prepared.pre_exposure;
  // The sea's pass (its grid and the underlay) writes every pixel below the sea horizon: no sky is drawn there.
  const sun::SunFrame sun_frame{camera.gpu(), sun_true.elevation, sun_true.azimuth, scene.sky.turbidity,
                                sky_shading(scene.sky.shading), pre_exposure, camera.reversed_z, scene.ocean.enabled};
  images.hdr = m.sun.add(g, table_image, sky_texture, m.sky.sampler(), images.hdr, sun_frame,
                         images.host_geometry ? images.depth : graph::ImageHandle{});

  if (scene.ocean.enabled) {
    report.rebuilt_ocean_spectrum = m.waves.set(waves_settings(scene.ocean));
    const ocean::OceanWavesOutputs waves = m.waves.add(g, scene.time_s);
    m.waves.bind(executor);
    ocean::SurfaceFrame surface;
    surface.camera = camera.gpu();
    surface.eye_position = camera.position;
    surface.depth_projection = camera.depth_projection();
    surface.reversed_z = camera.reversed_z;
    surface.sun_direction = direction_from_angles(sun_true.azimuth, sun_true.elevation);
    surface.sun = ocean::sun_light(scene.sky.turbidity, sun_true.elevation);
    surface.sky_irradiance = ocean::sky_irradiance(cooked);
    surface.haze_turbidity = scene.sky.turbidity;
    surface.pre_exposure = pre_exposure;
    surface.grid_cell_px = scene.ocean.grid_cell_px;
    surface.per_pixel_shading = scene.ocean.shading == "pixel";
    surface.sky_taps = scene.ocean.sky_taps;
    surface.wave_height_m = prepared.significant_wave_height_m;
    surface.depth_holds_host_geometry = images.host_geometry;
    double resolved_mss = 0.0;
    for (const ocean::SlopeVariance& cascade : waves.resolved_slope_variance) resolved_mss += cascade.total();
    surface.foam_jacobian = ocean::foam_jacobian_threshold(ocean::whitecap_coverage(scene.ocean.wind_speed_mps),
                                                           surface.choppiness, resolved_mss);
    const ocean::SurfaceOutputs sea = m.surface.add(g, executor, waves, table_image, sky_texture, m.sky.sampler(),
                                                    *table, images.hdr, images.depth, surface, images.foam);
    images.hdr = sea.hdr;
    images.depth = sea.depth;
    images.foam = sea.foam;
    report.sea_horizon_rad = sea.sea_horizon;
  }
  if (!scene.ocean.enabled && images.foam.valid()) {
    // No sea: no foam.
    g.add_pass("clear foam", graph::PassKind::Transfer,
               [&](graph::PassBuilder& b) { images.foam = b.write(images.foam, graph::Use::TransferDst); },
               [foam = images.foam](const graph::PassContext& pc) {
                 const VkClearColorValue zero{};
                 const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
                 vkCmdClearColorImage(recording(pc).cmd, image(pc, foam).image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                      &zero, 1, &range);
               });
  }
  if (!scene.ocean.enabled && images.depth_wanted && !images.host_geometry) {
    // No sea: the host still gets a depth image, all at the far value.
    const float far_value = camera.reversed_z ? 0.0f : 1.0f;
    g.add_pass("clear depth", graph::PassKind::Transfer,
               [&](graph::PassBuilder& b) { images.depth = b.write(images.depth, graph::Use::TransferDst); },
               [depth = images.depth, far_value](const graph::PassContext& pc) {
                 const VkClearDepthStencilValue value{far_value, 0};
                 const VkImageSubresourceRange range{VK_IMAGE_ASPECT_DEPTH_BIT, 0, 1, 0, 1};
                 vkCmdClearDepthStencilImage(recording(pc).cmd, image(pc, depth).image,
                                             VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &value, 1, &range);
               });
  }
  return images;
}

void build_display(graph::Graph& g, Executor& executor, FrameModules& m, const Scene& scene,
                   const PreparedScene& prepared, graph::ImageHandle hdr,
                   graph::ImageHandle output, const FrameTarget& target) {
  const uint32_t width = target.image.extent.width, height = target.image.extent.height;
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
    const SunPosition sun_true = sun_position(scene);
    const double frame_seconds = m.last_time_s ? std::max(0.0, scene.time_s - *m.last_time_s) : 0.0;
    tonemap::Settings settings = frame_tonemap_settings(scene, sun_true.elevation, prepared.pre_exposure);
    settings.glare = scene.tonemap.glare;
    // The glare kernel is in pixels of the HDR image it spreads (smaller than the target at a render scale < 1).
    settings.pixel_angle_rad =
        (target.camera ? target.camera->fov_y : glm::radians(scene.camera.fov_deg)) / g.image_desc(hdr).height;
    m.tonemapper.add_passes(g, executor, hdr, output, settings, frame_seconds);
  }
  m.last_time_s = scene.time_s;
}

SceneImages transient_scene_images(graph::Graph& g, VkExtent2D extent) {
  SceneImages images;
  images.hdr = g.create_image("hdr", {extent.width, extent.height, uint32_t(kHdrFormat)});
  images.depth = g.create_image("depth", {extent.width, extent.height, uint32_t(ocean::kSurfaceDepthFormat)});
  return images;
}

}  // namespace morgana::scene
