// The scene format's one table (see scene_schema.hpp). A row per key; the reader, validate_scene and the
// generated docs/scene-format.md follow it.
#include "morgana/scene/scene_schema.hpp"

#include <algorithm>
#include <sstream>

#include "morgana/engine/error.hpp"

namespace morgana::scene {

namespace {
// The member at the end of a chain of member pointers: member<&Scene::sun, &Sun::elevation_deg>.
template <auto... Path>
FieldRef member(Scene& s) {
  return &(s .* ... .* Path);
}

using Ref = FieldRef (*)(Scene&);

SceneField number(std::string_view key, Ref ref, double min, double max, std::string_view unit, std::string_view doc) {
  return {.key = key, .ref = ref, .min = min, .max = max, .unit = unit, .doc = doc};
}
SceneField integer(std::string_view key, Ref ref, double min, double max, std::string_view doc,
                   std::vector<double> values = {}) {
  return {.key = key, .ref = ref, .min = min, .max = max, .values = std::move(values), .doc = doc};
}
// A quality setting: 0 leaves it to the scene's quality preset.
SceneField preset_number(SceneField field) {
  field.zero_is_preset = true;
  return field;
}
SceneField flag(std::string_view key, Ref ref, std::string_view doc) { return {.key = key, .ref = ref, .doc = doc}; }
SceneField text(std::string_view key, Ref ref, std::string_view doc, std::vector<std::string> choices = {}) {
  return {.key = key, .ref = ref, .choices = std::move(choices), .doc = doc};
}
SceneField list(std::string_view key, Ref ref, size_t max_count, std::string_view entries, double min, double max,
                std::string_view unit, std::string_view doc) {
  return {.key = key, .ref = ref, .min = min, .max = max, .max_count = max_count, .entries = entries, .unit = unit,
          .doc = doc};
}

std::string fmt(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

template <typename T>
std::string joined(const std::vector<T>& items) {
  std::ostringstream s;
  for (size_t i = 0; i < items.size(); ++i) s << (i ? ", " : "") << items[i];
  return s.str();
}
}  // namespace

const std::vector<SceneField>& scene_schema() {
  static const std::vector<SceneField> table = {
      text("name", member<&Scene::name>, "Shown in reports and window titles."),
      text("quality", member<&Scene::quality>,
           "Quality preset for the settings marked \"preset\": auto (low on a CPU rasteriser, high on a GPU), low, "
           "high, reference (docs/quality.md). Absent: the program's default (`morgana render`: high; the demo and "
           "the library: auto); `--quality` on the command line beats it.",
           {"auto", "low", "high", "reference"}),
      integer("width", member<&Scene::width>, 16, 8192, "Picture width in pixels."),
      integer("height", member<&Scene::height>, 16, 8192, "Picture height in pixels."),
      number("time_s", member<&Scene::time_s>, 0.0, 1e9, "s",
             "Simulated time: the waves' phase, and the sun's clock when `sun.date_utc` is set."),

      number("sun.elevation_deg", member<&Scene::sun, &Sun::elevation_deg>, -18.0, 90.0, "deg",
             "True (unrefracted) elevation of the sun's centre."),
      number("sun.azimuth_deg", member<&Scene::sun, &Sun::azimuth_deg>, 0.0, 360.0, "deg",
             "Azimuth of the sun, clockwise from north."),
      number("sun.elevation_rate_deg_per_s", member<&Scene::sun, &Sun::elevation_rate_deg_per_s>, -1.0, 1.0,
             "deg/s", "For sequences without a date: the elevation at time t is elevation_deg + rate·t."),
      text("sun.date_utc", member<&Scene::sun, &Sun::date_utc>,
           "ISO 8601 date and time (\"2026-06-21T19:45:00Z\"): the sun's position from the solar-position "
           "algorithm at latitude_deg, longitude_deg. Give either this or elevation_deg/azimuth_deg."),
      number("sun.latitude_deg", member<&Scene::sun, &Sun::latitude_deg>, -90.0, 90.0, "deg",
             "Observer latitude, with date_utc."),
      number("sun.longitude_deg", member<&Scene::sun, &Sun::longitude_deg>, -180.0, 180.0, "deg",
             "Observer longitude, east positive, with date_utc."),

      number("sky.turbidity", member<&Scene::sky, &Sky::turbidity>, 1.0, 10.0, "",
             "Hosek-Wilkie turbidity (the model's fitted range)."),
      number("sky.albedo", member<&Scene::sky, &Sky::albedo>, 0.0, 1.0, "",
             "Ground (sea) albedo of the Hosek-Wilkie model."),
      text("sky.shading", member<&Scene::sky, &Sky::shading>,
           "How the sky is looked up: per dome cell, per pixel, or automatic (the dome unless it has too many "
           "cells); preset: the quality preset's.",
           {"preset", "automatic", "dome", "per-pixel"}),

      text("atmosphere.profile", member<&Scene::atmosphere, &Atmosphere::profile>,
           "A built-in temperature profile name or the path of a profile JSON file."),
      list("atmosphere.bands_nm", member<&Scene::atmosphere, &Atmosphere::bands_nm>, 16, "wavelengths", 380.0, 780.0,
           "nm", "Wavelengths of the refraction table's bands; absent: the atmosphere module's default bands."),
      number("atmosphere.latitude_deg", member<&Scene::atmosphere, &Atmosphere::latitude_deg>, -90.0, 90.0, "deg",
             "Latitude of the normal gravity (WGS 84) the air column is integrated with; sun.latitude_deg instead "
             "when the scene gives date_utc."),

      flag("ocean.enabled", member<&Scene::ocean, &Ocean::enabled>, "Draw the ocean (false: sky and sun only)."),
      text("ocean.spectrum", member<&Scene::ocean, &Ocean::spectrum>,
           "Wave spectrum; JONSWAP beyond the fully developed fetch is the Pierson-Moskowitz sea it grows into.",
           {"jonswap", "pm"}),
      number("ocean.wind_speed_mps", member<&Scene::ocean, &Ocean::wind_speed_mps>, 0.0, 40.0, "m/s",
             "Wind speed at 10 m."),
      number("ocean.wind_direction_deg", member<&Scene::ocean, &Ocean::wind_direction_deg>, 0.0, 360.0, "deg",
             "Direction the wind blows towards, clockwise from north."),
      number("ocean.fetch_km", member<&Scene::ocean, &Ocean::fetch_km>, 1.0, 10000.0, "km",
             "Distance the wind has blown over open water (JONSWAP)."),
      preset_number(integer("ocean.cascades", member<&Scene::ocean, &Ocean::cascades>, 1, 4,
                            "Number of FFT wave cascades; 0: the quality preset's.")),
      preset_number(integer("ocean.fft_size", member<&Scene::ocean, &Ocean::fft_size>, 64, 512,
                            "FFT grid size per cascade; 0: the quality preset's.", {64, 128, 256, 512})),
      integer("ocean.seed", member<&Scene::ocean, &Ocean::seed>, 0, 4294967295.0, "Random seed of the wave field."),
      preset_number(number("ocean.grid_cell_px", member<&Scene::ocean, &Ocean::grid_cell_px>, 2.0, 64.0, "px",
                           "Projected-grid cell size on screen; 0: the quality preset's.")),
      text("ocean.shading", member<&Scene::ocean, &Ocean::shading>,
           "Shade the sea per pixel (normals and BRDF from the slope and variance fields) or per grid vertex "
           "(~25x cheaper); preset: the quality preset's.",
           {"preset", "vertex", "pixel"}),
      preset_number(integer("ocean.sky_taps", member<&Scene::ocean, &Ocean::sky_taps>, 1, 16,
                            "Sky lookups per shading point across the waves' slope lobe (1: the mirror direction "
                            "alone); 0: the quality preset's.")),

      number("camera.height_m", member<&Scene::camera, &Camera::height_m>, 0.5, 2000.0, "m",
             "Eye above mean sea level; also the observer height of the refraction table."),
      number("camera.yaw_deg", member<&Scene::camera, &Camera::yaw_deg>, 0.0, 360.0, "deg",
             "View azimuth, clockwise from north."),
      number("camera.pitch_deg", member<&Scene::camera, &Camera::pitch_deg>, -89.0, 89.0, "deg",
             "View elevation of the image centre."),
      number("camera.fov_deg", member<&Scene::camera, &Camera::fov_deg>, 0.1, 120.0, "deg", "Vertical field of view."),
      number("camera.roll_deg", member<&Scene::camera, &Camera::roll_deg>, -180.0, 180.0, "deg",
             "Bank about the view axis; positive banks right (the horizon rises to the image's right)."),
      number("camera.x_m", member<&Scene::camera, &Camera::x_m>, -1e7, 1e7, "m",
             "Eye position east of the origin: the waves are fixed in the world, the sky and sun are not moved."),
      number("camera.y_m", member<&Scene::camera, &Camera::y_m>, -1e7, 1e7, "m", "Eye position north of the origin."),

      text("tonemap.operator", member<&Scene::tonemap, &Tonemap::op>,
           "Display transform; hue_preserving keeps the setting sun's hue (docs/tonemapping.md).",
           {"hue_preserving", "pbr_neutral", "uncharted2", "reinhard", "reinhard_white", "linear"}),
      flag("tonemap.auto_exposure", member<&Scene::tonemap, &Tonemap::auto_exposure>,
           "Adapt the exposure to the picture's luminance."),
      number("tonemap.ev", member<&Scene::tonemap, &Tonemap::ev>, -20.0, 20.0, "EV",
             "Manual exposure value (EV100), or the compensation when auto_exposure is on (then within [-10, 10])."),
      number("tonemap.tau_up_s", member<&Scene::tonemap, &Tonemap::tau_up_s>, 0.0, 600.0, "s",
             "Automatic exposure: adaptation time constant when the picture brightens."),
      number("tonemap.tau_down_s", member<&Scene::tonemap, &Tonemap::tau_down_s>, 0.0, 600.0, "s",
             "Automatic exposure: adaptation time constant when the picture darkens."),
      flag("tonemap.meter_excludes_sun", member<&Scene::tonemap, &Tonemap::meter_excludes_sun>,
           "Automatic exposure: leave the sun's disc out of the metered average."),
      text("tonemap.output", member<&Scene::tonemap, &Tonemap::output>,
           "Display signal: sdr, scrgb (a float target) or hdr10 (PQ, Rec. 2020; a 10-bit UNORM target).",
           {"sdr", "scrgb", "hdr10"}),
      number("tonemap.paper_white_nits", member<&Scene::tonemap, &Tonemap::paper_white_nits>, 40.0, 1000.0, "cd/m^2",
             "HDR output: the luminance of an exposed 1."),
      number("tonemap.white_point", member<&Scene::tonemap, &Tonemap::white_point>, 1.0, 100.0, "",
             "Linear value mapped to white (Uncharted 2, Reinhard with white)."),
      flag("tonemap.dither", member<&Scene::tonemap, &Tonemap::dither>, "Dither before 8-bit quantisation."),
      text("tonemap.white_balance", member<&Scene::tonemap, &Tonemap::white_balance>,
           "Chromatic adaptation to D65 (Bradford): none, kelvin (a blackbody of white_balance_k is shown white) or "
           "daylight (the scene's sun + sky light on a level surface is).",
           {"none", "kelvin", "daylight"}),
      number("tonemap.glare", member<&Scene::tonemap, &Tonemap::glare>, 0.0, 1.0, "",
             "Sun glare: the share of the eye's point-spread halo (Spencer et al. 1995) spread around bright pixels; "
             "1: the eye's, 0: none."),
      number("tonemap.white_balance_k", member<&Scene::tonemap, &Tonemap::white_balance_k>, 1667.0, 25000.0, "K",
             "With white_balance kelvin: the colour temperature shown white."),
  };
  return table;
}

const SceneField& scene_field(std::string_view key) {
  for (const SceneField& field : scene_schema())
    if (field.key == key) return field;
  throw Error("scene_field: no key '" + std::string(key) + "' in the scene table");
}

std::vector<std::string_view> scene_sections() {
  std::vector<std::string_view> sections;
  for (const SceneField& f : scene_schema()) {
    const size_t dot = f.key.find('.');
    if (dot == std::string_view::npos) continue;
    const std::string_view section = f.key.substr(0, dot);
    if (std::find(sections.begin(), sections.end(), section) == sections.end()) sections.push_back(section);
  }
  return sections;
}

std::string range_text(const SceneField& field) { return "[" + fmt(field.min) + ", " + fmt(field.max) + "]"; }
std::string choices_text(const SceneField& field) {
  return field.values.empty() ? joined(field.choices) : joined(field.values);
}

std::string value_problem(const SceneField& field, double value) {
  if (field.zero_is_preset && value == 0.0) return {};
  const std::string preset = field.zero_is_preset ? " (or 0: the quality preset's)" : "";
  if (!(value >= field.min && value <= field.max))
    return fmt(value) + " is outside the allowed range " + range_text(field) + preset;
  if (!field.values.empty() && std::find(field.values.begin(), field.values.end(), value) == field.values.end())
    return "must be one of " + choices_text(field) + preset;
  return {};
}

std::string choice_problem(const SceneField& field, const std::string& value) {
  if (field.choices.empty() || std::find(field.choices.begin(), field.choices.end(), value) != field.choices.end())
    return {};
  return "\"" + value + "\" is not one of " + choices_text(field);
}

std::string list_problem(const SceneField& field, size_t count) {
  if (count >= 1 && count <= field.max_count) return {};
  return "must be a list of 1 to " + std::to_string(field.max_count) + " " + std::string(field.entries) + " in " +
         std::string(field.unit);
}

void validate_scene(const Scene& scene) {
  Scene copy = scene;  // the table's references are to a mutable scene; this only reads
  for (const SceneField& field : scene_schema()) {
    std::string key(field.key), problem;
    std::visit(
        [&](auto* value) {
          using T = std::remove_pointer_t<decltype(value)>;
          if constexpr (std::is_same_v<T, double> || std::is_same_v<T, uint32_t> || std::is_same_v<T, uint64_t>) {
            problem = value_problem(field, double(*value));
          } else if constexpr (std::is_same_v<T, std::string>) {
            problem = choice_problem(field, *value);
          } else if constexpr (std::is_same_v<T, std::optional<std::string>>) {
            if (*value) problem = choice_problem(field, **value);
          } else if constexpr (std::is_same_v<T, std::vector<double>>) {
            if (!value->empty()) problem = list_problem(field, value->size());  // empty: the default bands
            for (size_t i = 0; i < value->size() && problem.empty(); ++i)
              if (problem = value_problem(field, (*value)[i]); !problem.empty()) key += "." + std::to_string(i);
          }
        },
        field.ref(copy));
    if (!problem.empty()) throw InputError(key + ": " + problem);
  }
}

}  // namespace morgana::scene
