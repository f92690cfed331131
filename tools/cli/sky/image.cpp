// `morgana sky image`: the GPU sky texture, sampled with sample_sky(), as a lat-long picture of the sky dome.
// Columns: azimuth from the sun, -180° (left) to 180° (right), the sun in the middle; rows: elevation from 90° (top)
// to 0° (bottom). EXR: linear radiance in the authors' RGB units. PNG: scaled so that the brightest pixel more than
// 5° from the sun is 1, then sRGB-encoded.
#include <algorithm>
#include <cmath>
#include <iostream>
#include <glm/glm.hpp>
#include <memory>

#include "common/command.hpp"
#include "sky/sky.hpp"
#include "image_io.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/sky/sky_sample_error.hpp"
#include "morgana/testkit/sky_texture_reader.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSunExclusionDeg = 5.0;  // the aureole around the sun is left out of the exposure

struct Options {
  double turbidity = 0, albedo = 0.1, sun_elevation_deg = 0;
  std::string out;
  uint32_t width = 512, height = 256;
  uint32_t texture_width = morgana::sky::kSkyTextureWidth, texture_height = morgana::sky::kSkyTextureHeight;
};

// The view direction of the centre of pixel (x, y) in the world frame of sky_sun_direction().
glm::dvec3 pixel_direction(uint32_t x, uint32_t y, uint32_t width, uint32_t height) {
  const double azimuth = kPi * (2.0 * (x + 0.5) / width - 1.0);
  const double elevation = 0.5 * kPi * (1.0 - (y + 0.5) / height);
  return {std::cos(elevation) * std::cos(azimuth), std::cos(elevation) * std::sin(azimuth), std::sin(elevation)};
}

void run(const Options& o) {
  morgana::require_range("--turbidity", o.turbidity, 1, 10);
  morgana::require_range("--albedo", o.albedo, 0, 1);
  morgana::require_range("--sun-elevation (degrees)", o.sun_elevation_deg, -90, 90);
  morgana::require_range("--width", o.width, 2, 8192);
  morgana::require_range("--height", o.height, 2, 8192);
  morgana::require_range("--texture-width", o.texture_width, 2, 4096);
  morgana::require_range("--texture-height", o.texture_height, 2, 4096);
  const bool png = morgana::io::image_kind(o.out) == "png";
  morgana::io::check_writable(o.out);

  const morgana::sky::CookedSky sky =
      morgana::sky::cook(o.turbidity, o.albedo, o.sun_elevation_deg * kPi / 180.0);
  std::vector<glm::vec3> directions(size_t(o.width) * o.height);
  for (uint32_t y = 0; y < o.height; ++y)
    for (uint32_t x = 0; x < o.width; ++x) directions[size_t(y) * o.width + x] = pixel_direction(x, y, o.width, o.height);

  auto ctx = morgana::Context::create({});
  morgana::sky::SkyTexturePass pass(*ctx);
  morgana::sky::SkyTextureReader reader(*ctx, pass);
  const std::vector<glm::vec3> radiance = reader.sample(sky, o.texture_width, o.texture_height, directions);

  double exposure = 1.0;
  if (png) {
    const glm::dvec3 sun = morgana::sky::sky_sun_direction(sky);
    double brightest = 0;
    for (size_t i = 0; i < radiance.size(); ++i)
      if (std::acos(std::clamp(glm::dot(glm::dvec3(directions[i]), sun), -1.0, 1.0)) > kSunExclusionDeg * kPi / 180.0)
        brightest = std::max({brightest, double(radiance[i].r), double(radiance[i].g), double(radiance[i].b)});
    exposure = brightest > 0 ? 1.0 / brightest : 1.0;
  }
  morgana::io::ImageF image{o.width, o.height, std::vector<float>(radiance.size() * 4)};
  for (size_t i = 0; i < radiance.size(); ++i) {
    for (int c = 0; c < 3; ++c) image.rgba[4 * i + c] = float(radiance[i][c] * exposure);
    image.rgba[4 * i + 3] = 1.0f;
  }
  if (png) morgana::io::write_png(o.out, morgana::io::encode_srgb8(image));
  else morgana::io::write_exr(o.out, image);
  std::cout << "wrote " << o.out << " (" << o.width << "x" << o.height << " lat-long, sky texture " << o.texture_width
            << "x" << o.texture_height << ", " << ctx->device_name() << ")";
  if (png) std::cout << ", exposure " << exposure;
  std::cout << "\n";
}

void declare(CLI::App& cmd, Options& o) {
  cmd.add_option("--turbidity", o.turbidity, "Turbidity, 1..10")->required();
  cmd.add_option("--albedo", o.albedo, "Ground albedo, 0..1")->capture_default_str();
  cmd.add_option("--sun-elevation", o.sun_elevation_deg, "Sun elevation, -90..90 deg")->required();
  cmd.add_option("--out", o.out, "Output file: .exr or .png")->required();
  cmd.add_option("--width", o.width, "Picture width in pixels, 2..8192")->capture_default_str();
  cmd.add_option("--height", o.height, "Picture height in pixels, 2..8192")->capture_default_str();
  cmd.add_option("--texture-width", o.texture_width, "Sky texture width, 2..4096")->capture_default_str();
  cmd.add_option("--texture-height", o.texture_height, "Sky texture height, 2..4096")->capture_default_str();
}

}  // namespace

void morgana::cli::add_sky_image_command(CLI::App& sky) {
  add_command<Options>(
      sky, "image",
      "Write the GPU sky texture as a lat-long picture of the sky dome (azimuth from the sun -180..180 deg left to "
      "right, elevation 90..0 deg top to bottom): .exr linear radiance (the authors' RGB units), .png scaled so the "
      "brightest pixel more than 5 deg from the sun is 1, sRGB",
      declare, run);
}
