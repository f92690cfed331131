// `morgana bench ocean-query`: CPU cost of ocean::SurfaceQuery per point (height, normal, velocity above (x, y)) for
// a batch of N points at one time, by each texel method and by the one `automatic` picks (median over repeats,
// each at its own time, so every repeat computes its spectra and texels afresh).
#include <chrono>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/bench.hpp"
#include "common/median.hpp"
#include "common/quality_option.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/ocean/surface_query.hpp"

namespace {
using namespace morgana;

struct Options {
  std::string scene = "default";
  std::uint32_t points = 1;
  std::uint32_t repeats = 5;
  std::optional<std::string> quality;
};

double microseconds_per_point(const ocean::SurfaceQuery& query, const std::vector<glm::dvec2>& xy,
                              ocean::TexelMethod method, std::uint32_t repeats) {
  std::vector<ocean::SurfaceSample> out(xy.size());
  std::vector<double> times;
  for (std::uint32_t r = 0; r < repeats; ++r) {
    const auto start = std::chrono::steady_clock::now();
    query.query(xy, 100.0 + 7.3 * r, out, method);
    times.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start).count());
  }
  return cli::median(times) / double(xy.size());
}

void run(const Options& o) {
  require_range("--points", o.points, 1, 1e6);
  require_range("--repeats", o.repeats, 1, 1000);
  const ocean::OceanWavesSettings settings = cli::rendered_waves(o.scene, o.quality);
  const ocean::SurfaceQuery query(settings);
  std::mt19937 random(1);
  std::uniform_real_distribution<double> coordinate(-1000, 1000);
  std::vector<glm::dvec2> xy(o.points);
  for (glm::dvec2& p : xy) p = {coordinate(random), coordinate(random)};
  nlohmann::json out = {{"scene", o.scene}, {"points", o.points}, {"fft_size", settings.size},
      {"cascades", settings.cascade_count}, {"modes", query.mode_count()},
      {"direct_sum_us_per_query", microseconds_per_point(query, xy, ocean::TexelMethod::direct_sum, o.repeats)},
      {"fft_us_per_query", microseconds_per_point(query, xy, ocean::TexelMethod::fft, o.repeats)},
      {"automatic_method", query.choose(o.points) == ocean::TexelMethod::fft ? "fft" : "direct_sum"},
      {"query_us", microseconds_per_point(query, xy, ocean::TexelMethod::automatic, o.repeats)}};
  cli::print_bench(out);
}

void declare(CLI::App& cmd, Options& o) {
  cmd.add_option("--scene", o.scene, "built-in scene name or JSON file")->capture_default_str();
  cmd.add_option("--points", o.points, "points per batch (one time), 1..1e6")->capture_default_str();
  cmd.add_option("--repeats", o.repeats, "timed batches, 1..1000")->capture_default_str();
  cli::add_quality_option(&cmd, o.quality, "high, as `morgana render`");
}

}  // namespace

void morgana::cli::add_bench_ocean_query_command(CLI::App& bench) {
  add_command<Options>(bench, "ocean-query",
                       "CPU µs per point of the ocean surface query (height, normal, velocity), per texel method",
                       declare, run);
}
