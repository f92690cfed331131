#pragma once
// `morgana bench <name>`: one file per benchmark, each adding its subcommand to the `bench` group. Timings are JSON
// on stdout; each reports the median of repeated runs (common/median.hpp).
#include <CLI/CLI.hpp>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>

#include "common/command.hpp"
#include "morgana/engine/error.hpp"

namespace morgana {
class Context;
}

namespace morgana::cli {

void add_bench_fft_command(CLI::App& bench);
void add_bench_frame_command(CLI::App& bench);
void add_bench_ocean_command(CLI::App& bench);
void add_bench_ocean_query_command(CLI::App& bench);
void add_bench_refraction_command(CLI::App& bench);
void add_bench_sky_command(CLI::App& bench);
void add_bench_sun_command(CLI::App& bench);
void add_bench_tonemap_command(CLI::App& bench);

// The size of the image a GPU benchmark times and how many frames: --width and --height in [min_size, max_size]
// (`image` names it in the help), --frames in [min_frames, max_frames].
struct ImageSize {
  std::uint32_t min_size, max_size;
  std::string image = "frame";
  std::uint32_t min_frames = 1, max_frames = 10000;
};
template <typename Size, typename Count>
void add_image_options(CLI::App& command, Size& width, Size& height, Count& frames, const ImageSize& range) {
  const auto interval = [](std::uint32_t lo, std::uint32_t hi) {
    return " [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  };
  const std::string pixels = " in pixels" + interval(range.min_size, range.max_size);
  command.add_option("--width", width, range.image + " width" + pixels)->capture_default_str();
  command.add_option("--height", height, range.image + " height" + pixels)->capture_default_str();
  command.add_option("--frames", frames, "timed frames" + interval(range.min_frames, range.max_frames))
      ->capture_default_str();
}
template <typename Size, typename Count>
void require_image_options(Size width, Size height, Count frames, const ImageSize& range) {
  require_range("--width", width, range.min_size, range.max_size);
  require_range("--height", height, range.min_size, range.max_size);
  require_range("--frames", frames, range.min_frames, range.max_frames);
}

// The first keys of a GPU benchmark's JSON: the device and driver it ran on, the image size it timed.
nlohmann::json gpu_bench_json(const Context& ctx, std::uint32_t width, std::uint32_t height);

// The benchmark's JSON on stdout.
void print_bench(const nlohmann::json& result);

}  // namespace morgana::cli
