#pragma once
// A scene holds everything one picture needs: sun, sky, atmosphere, ocean, camera, tone mapping and
// resolution. Scenes are JSON files or built-in names; every field has a default, unknown keys are errors.
// The members' defaults are here; their keys, units and allowed ranges are the table in scene_schema.hpp
// (docs/scene-format.md).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "morgana/engine/export.hpp"

namespace morgana::scene {

struct Sun {
  // Either the true (unrefracted) position directly...
  double elevation_deg = 0.25;
  double azimuth_deg = 270.0;  // clockwise from north
  double elevation_rate_deg_per_s = 0.0;  // for sequences without a date: elevation at time t = elevation + rate·t
  // ...or from a date, time and place (the sun module's solar-position algorithm).
  std::optional<std::string> date_utc;  // ISO 8601, e.g. "2026-06-21T19:45:00Z"
  double latitude_deg = 0.0;
  double longitude_deg = 0.0;  // east positive
};

struct Sky {
  double turbidity = 3.0;
  double albedo = 0.1;     // ground (sea) albedo of the Hosek-Wilkie model
  std::string shading = "preset";  // preset | automatic | dome | per-pixel (the sun pass's sky lookup)
};

struct Atmosphere {
  std::string profile = "standard";  // built-in name or a profile JSON file
  std::vector<double> bands_nm;      // empty: the atmosphere module's default bands
  double latitude_deg = 45.0;        // [-90, 90], for the normal gravity; sun.latitude_deg instead with a date_utc
};

struct Ocean {
  bool enabled = true;
  std::string spectrum = "jonswap";
  double wind_speed_mps = 7.0;       // at 10 m
  double wind_direction_deg = 270.0; // direction the wind blows towards, clockwise from north
  double fetch_km = 300.0;
  // Quality settings: 0 and "preset" take the scene's quality preset's value (quality.hpp).
  uint32_t cascades = 0;
  uint32_t fft_size = 0;
  uint64_t seed = 1;
  double grid_cell_px = 0.0;         // projected-grid cell size in pixels
  std::string shading = "preset";    // preset | vertex | pixel
  uint32_t sky_taps = 0;             // the shading's sky lookups across the slope lobe (1: the mirror ray)
};

struct Camera {
  double height_m = 10.0;   // above mean sea level; also the observer height of the refraction table
  double yaw_deg = 270.0;   // view azimuth, clockwise from north
  double pitch_deg = 2.0;   // view elevation of the image centre
  double fov_deg = 50.0;    // vertical field of view
  double roll_deg = 0.0;    // bank about the view axis, positive right
  double x_m = 0.0, y_m = 0.0;  // eye position east and north of the origin (the waves are fixed in the world)
};

struct Tonemap {
  // the key "operator": hue_preserving | pbr_neutral | uncharted2 | reinhard | reinhard_white | linear
  // (docs/tonemapping.md)
  std::string op = "hue_preserving";
  bool auto_exposure = true;
  double ev = 0.0;                // manual EV100, or the compensation in stops when automatic ([-10, 10])
  double tau_up_s = 0.5;          // automatic: adaptation time constants, brightening and darkening
  double tau_down_s = 2.0;
  bool meter_excludes_sun = false;  // automatic: the sun's disc is left out of the metered average
  std::string output = "sdr";       // sdr | scrgb (a float target) | hdr10 (a 10-bit UNORM target)
  double paper_white_nits = 200.0;  // HDR output: cd/m^2 of an exposed 1, [40, 1000]
  double white_point = 11.2;
  bool dither = false;
  // none | kelvin (a blackbody of white_balance_k is shown neutral) | daylight (the scene's sun + sky irradiance is)
  std::string white_balance = "none";
  double white_balance_k = 6504.0;  // [1667, 25000] K
  double glare = 0.0;  // [0, 1]: the share of the eye's glare halo (tonemap/glare.hpp); 0: none
};

struct Scene {
  std::string name = "default";
  // auto | low | high | reference (quality.hpp); none: the host's default (the library and the demo: auto,
  // `morgana render`: high).
  std::optional<std::string> quality;
  Sun sun;
  Sky sky;
  Atmosphere atmosphere;
  Ocean ocean;
  Camera camera;
  Tonemap tonemap;
  uint32_t width = 1280;
  uint32_t height = 720;
  double time_s = 0.0;  // simulated time (waves; the sun's clock when date_utc is set)
};

// Parses a scene from JSON text; `source` names the file in errors ("FILE:LINE: key: message").
MORGANA_API Scene parse_scene(const std::string& text, const std::string& source);
// A built-in name (see builtin_names()) or a path to a JSON file.
MORGANA_API Scene load_scene(const std::string& name_or_file);
MORGANA_API const std::vector<std::string>& builtin_names();
MORGANA_API Scene builtin_scene(const std::string& name);  // InputError for an unknown name

}  // namespace morgana::scene
