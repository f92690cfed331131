#include "image_io.hpp"

#include <OpenImageIO/imageio.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "morgana/engine/error.hpp"

namespace morgana::io {

namespace {
void write(const std::string& path, uint32_t width, uint32_t height, OIIO::TypeDesc type, const void* pixels) {
  check_writable(path);
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw InputError("cannot write " + path + ": " + OIIO::geterror());
  OIIO::ImageSpec spec(int(width), int(height), 4, type);
  if (type == OIIO::TypeDesc::HALF) spec.attribute("compression", "zip");
  if (!out->open(path, spec) || !out->write_image(type == OIIO::TypeDesc::HALF ? OIIO::TypeDesc::FLOAT : type, pixels) ||
      !out->close())
    throw InputError("cannot write " + path + ": " + out->geterror());
}
}  // namespace

std::string image_kind(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), ::tolower);
  if (ext == ".png") return "png";
  if (ext == ".exr") return "exr";
  throw InputError("output file " + path + ": the extension must be .png (tone-mapped) or .exr (linear HDR)");
}

void check_writable(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path parent = fs::absolute(fs::path(path)).parent_path();
  std::error_code ec;
  if (!fs::is_directory(parent, ec)) throw InputError("cannot write " + path + ": folder " + parent.string() + " does not exist");
  std::ofstream probe(path, std::ios::app);
  if (!probe) throw InputError("cannot write " + path + ": permission denied or not a file");
}

Image8 encode_srgb8(const ImageF& linear) {
  Image8 out{linear.width, linear.height, std::vector<uint8_t>(linear.rgba.size())};
  for (size_t i = 0; i < linear.rgba.size(); ++i) {
    float v = std::clamp(linear.rgba[i], 0.0f, 1.0f);  // NaN compares false: clamp keeps it, so guard below
    if (!(v >= 0.0f)) v = 0.0f;
    if (i % 4 != 3) v = v <= 0.0031308f ? 12.92f * v : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
    out.rgba[i] = uint8_t(std::lround(v * 255.0f));
  }
  return out;
}

void write_png(const std::string& path, const Image8& image) {
  write(path, image.width, image.height, OIIO::TypeDesc::UINT8, image.rgba.data());
}

void write_exr(const std::string& path, const ImageF& image, const std::vector<Channel>& extra,
               const std::vector<std::pair<std::string, std::string>>& attributes) {
  if (extra.empty()) return write(path, image.width, image.height, OIIO::TypeDesc::HALF, image.rgba.data());
  check_writable(path);
  const size_t pixels = size_t(image.width) * image.height, channels = 4 + extra.size();
  // Floats throughout: absolute radiance (the sun's disc) and distances overflow a half.
  OIIO::ImageSpec spec(int(image.width), int(image.height), int(channels), OIIO::TypeDesc::FLOAT);
  std::vector<float> interleaved(pixels * channels);
  for (size_t i = 0; i < pixels; ++i)
    for (size_t c = 0; c < 4; ++c) interleaved[i * channels + c] = image.rgba[4 * i + c];
  for (size_t e = 0; e < extra.size(); ++e) {
    if (extra[e].values.size() != pixels) throw Error("write_exr: channel " + extra[e].name + " has the wrong size");
    spec.channelnames[4 + e] = extra[e].name;
    for (size_t i = 0; i < pixels; ++i) interleaved[i * channels + 4 + e] = extra[e].values[i];
  }
  spec.attribute("compression", "zip");
  for (const auto& [name, text] : attributes) spec.attribute(name, text);
  auto out = OIIO::ImageOutput::create(path);
  if (!out) throw InputError("cannot write " + path + ": " + OIIO::geterror());
  if (!out->open(path, spec) || !out->write_image(OIIO::TypeDesc::FLOAT, interleaved.data()) || !out->close())
    throw InputError("cannot write " + path + ": " + out->geterror());
}

namespace {
// RGBA rows top to bottom in `T` (a missing alpha is `opaque`).
template <typename T>
std::vector<T> read_rgba(const std::string& path, OIIO::TypeDesc type, T opaque, uint32_t& width, uint32_t& height) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw InputError("cannot read " + path + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  width = uint32_t(spec.width);
  height = uint32_t(spec.height);
  std::vector<T> pixels(size_t(spec.width) * spec.height * spec.nchannels);
  if (!in->read_image(0, 0, 0, spec.nchannels, type, pixels.data()))
    throw InputError("cannot read " + path + ": " + in->geterror());
  std::vector<T> rgba(size_t(spec.width) * spec.height * 4, opaque);
  for (size_t i = 0; i < size_t(spec.width) * spec.height; ++i)
    for (int c = 0; c < std::min(spec.nchannels, 4); ++c) rgba[4 * i + c] = pixels[i * spec.nchannels + c];
  return rgba;
}
}  // namespace

Image8 read_png(const std::string& path) {
  Image8 image;
  image.rgba = read_rgba<uint8_t>(path, OIIO::TypeDesc::UINT8, 255, image.width, image.height);
  return image;
}

ImageF read_exr(const std::string& path) {
  ImageF image;
  image.rgba = read_rgba<float>(path, OIIO::TypeDesc::FLOAT, 1.0f, image.width, image.height);
  return image;
}

std::vector<float> read_exr_channel(const std::string& path, const std::string& name) {
  auto in = OIIO::ImageInput::open(path);
  if (!in) throw InputError("cannot read " + path + ": " + OIIO::geterror());
  const OIIO::ImageSpec& spec = in->spec();
  const int channel = spec.channelindex(name);
  if (channel < 0) throw InputError(path + ": no channel " + name);
  std::vector<float> values(size_t(spec.width) * spec.height);
  if (!in->read_image(0, 0, channel, channel + 1, OIIO::TypeDesc::FLOAT, values.data()))
    throw InputError("cannot read " + path + ": " + in->geterror());
  return values;
}

}  // namespace morgana::io
