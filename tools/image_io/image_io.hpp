#pragma once
// Image files for the tools and tests (OpenImageIO): PNG for tone-mapped pictures, EXR for linear HDR.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace morgana::io {

struct Image8 {  // RGBA8, rows top to bottom
  uint32_t width = 0, height = 0;
  std::vector<uint8_t> rgba;
};

struct ImageF {  // RGBA float, rows top to bottom
  uint32_t width = 0, height = 0;
  std::vector<float> rgba;
};

// Linear RGB (clamped to [0, 1]) to sRGB-encoded 8 bits (IEC 61966-2-1); alpha copied linearly.
Image8 encode_srgb8(const ImageF& linear);

// One more channel of an EXR (an AOV): a value per pixel, rows top to bottom, stored as 32-bit float.
struct Channel {
  std::string name;  // "Z", "sea", ...
  std::vector<float> values;
};

// Throws morgana::InputError naming the path when it can't be written / read.
void write_png(const std::string& path, const Image8& image);
// RGBA as half floats; with extra channels, everything as floats, and `attributes` (name, text) in the header.
void write_exr(const std::string& path, const ImageF& image, const std::vector<Channel>& extra = {},
               const std::vector<std::pair<std::string, std::string>>& attributes = {});
Image8 read_png(const std::string& path);
ImageF read_exr(const std::string& path);  // any channel count, as RGBA float
std::vector<float> read_exr_channel(const std::string& path, const std::string& name);  // InputError when absent
// Fails early with an error naming the path when `path`'s folder doesn't exist or can't be written.
void check_writable(const std::string& path);
// "png" or "exr" from the file name; InputError for anything else.
std::string image_kind(const std::string& path);

}  // namespace morgana::io
