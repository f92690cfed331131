#include "morgana/scene/frame_lighting.hpp"

#include "frame_graph.hpp"
#include "morgana/ocean/ocean_surface_pass.hpp"
#include "morgana/sun/sun_bands.hpp"

namespace morgana::scene {

FrameLighting frame_lighting(const Scene& scene, const atmosphere::RefractionTable& table,
                             const sun::ApparentBox* sun_box) {
  validate(scene);
  const SunPosition sun = sun_position(scene);
  const std::vector<sun::SunBand> bands = sun::sun_bands(table.bands_nm, scene.sky.turbidity);
  FrameLighting out;
  out.sun = sun_box ? sun::sun_directional_light(table, bands, sun.elevation, sun.azimuth, *sun_box)
                    : sun::sun_directional_light(table, bands, sun.elevation, sun.azimuth);
  // The sky the frame cooks: centred on the disc that is seen (build_frame, SunPass::sky_sun_elevation).
  out.haze.sky = sky::cook(scene.sky.turbidity, scene.sky.albedo, out.sun.apparent_elevation);
  out.haze.sun_azimuth = sun.azimuth;
  out.haze.eye_height_m = scene.camera.height_m;
  out.haze.sea_level_extinction = sky::sea_level_extinction(scene.sky.turbidity);
  out.sky = sky::sky_sh9(out.haze.sky, sun.azimuth, {true, ocean::SurfaceFrame{}.sea_colour});
  return out;
}

FrameLighting frame_lighting(const Scene& scene) {
  const PreparedScene prepared = prepare(scene);
  atmosphere::TableSettings settings = prepared.table_settings;
  settings.observer_height_m = scene.camera.height_m;
  return frame_lighting(scene, atmosphere::build_refraction_table(prepared.profile, settings));
}

sky::Haze haze_to_point(const FrameLighting& lighting, const glm::dvec3& direction, double distance_m) {
  return sky::haze_to_point(lighting.haze.sky, lighting.haze.sun_azimuth, lighting.haze.eye_height_m, direction,
                            distance_m);
}

}  // namespace morgana::scene
