// `morgana ocean stats`: statistics of a computed wave field against those of its spectrum (docs/design.md §9.1).
#include <cmath>
#include <iostream>
#include <limits>
#include <string>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "common/command.hpp"
#include "ocean/ocean.hpp"
#include "morgana/engine/context.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/testkit/gpu_wave_field.hpp"
#include "morgana/testkit/wave_statistics.hpp"

namespace {
using namespace morgana;

struct StatsOptions {
  std::string spectrum = "pm";
  double wind = 0;
  double fetch_km = std::numeric_limits<double>::quiet_NaN();
  std::uint32_t size = 256;
  double patch_m = std::numeric_limits<double>::quiet_NaN();
  std::uint64_t seed = 1;
};

ocean::SpectrumParams spectrum_params(const StatsOptions& options) {
  ocean::SpectrumParams params;
  params.wind_speed_mps = options.wind;
  params.kind = options.spectrum == "jonswap" ? ocean::SpectrumKind::jonswap : ocean::SpectrumKind::pierson_moskowitz;
  const bool has_fetch = !std::isnan(options.fetch_km);
  if (params.kind == ocean::SpectrumKind::jonswap && !has_fetch)
    throw InputError("--fetch KM is required with --spectrum jonswap");
  if (params.kind == ocean::SpectrumKind::pierson_moskowitz && has_fetch)
    throw InputError("--fetch applies to --spectrum jonswap only (Pierson-Moskowitz is fully developed)");
  if (has_fetch) params.fetch_km = options.fetch_km;
  return params;
}

// Default patch: 30 peak wavelengths, so that the peak spans ~30 grid steps and Hs is measured within a few %.
double patch_size(const StatsOptions& options, const ocean::Spectrum& spectrum) {
  if (!std::isnan(options.patch_m)) return options.patch_m;
  if (spectrum.flat()) return 1000;
  const double peak = spectrum.peak_angular_frequency();
  return std::max(1.0, 30 * 2 * ocean::pi * ocean::gravity / (peak * peak));
}

// The field the statistics are measured from, at t = 0: the GPU wave field (spectrum pass + FFT + output image)
// read back, for the cascade's single patch.
ocean::WaveField compute_field(const ocean::Spectrum& spectrum, const ocean::Cascade& cascade, std::uint64_t seed) {
  auto ctx = Context::create({});
  ocean::OceanWaves waves(*ctx);
  waves.set_amplitudes(spectrum, {cascade}, {ocean::initial_amplitudes(spectrum, cascade, seed)}, 1);
  return std::move(ocean::compute_gpu_wave_fields(*ctx, waves, 0).cascades.front());
}
constexpr const char* field_source = "gpu";

nlohmann::json stats_json(const StatsOptions& options, const ocean::Spectrum& spectrum, const ocean::Cascade& cascade,
                          const ocean::WaveField& field) {
  const ocean::FieldStatistics stats = ocean::measure_field(field, spectrum.params().depth_m);
  const double total_mss = spectrum.slope_variance().total();
  const double resolved_mss = ocean::resolved_slope_variance(spectrum, cascade).total();
  nlohmann::json out = {{"hs_m", stats.hs_m}, {"mean_square_slope", stats.mean_square_slope},
      {"peak_period_s", stats.peak_period_s}, {"min_jacobian", stats.min_jacobian},
      {"spectrum_hs_m", spectrum.significant_wave_height_m()}, {"spectrum_peak_period_s", spectrum.peak_period_s()}};
  out["spectrum_mean_square_slope"] = total_mss;             // gravity and short waves
  out["resolved_mean_square_slope"] = resolved_mss;          // the grid's share (expected value)
  out["unresolved_mean_square_slope"] = total_mss - resolved_mss;  // what the BRDF adds
  // What the BRDF sees (resolved + unresolved), along and across the wind: Cox & Munk's (1954) three numbers.
  const ocean::SlopeVariance wind_frame = spectrum.wind_slope_variance();
  out["total_mean_square_slope"] = wind_frame.total();
  out["upwind_mss"] = wind_frame.x;
  out["crosswind_mss"] = wind_frame.y;
  out["field_source"] = field_source;
  out["spectrum"] = options.spectrum;
  out["wind_mps"] = options.wind;
  if (spectrum.params().kind == ocean::SpectrumKind::jonswap) out["fetch_km"] = spectrum.params().fetch_km;
  out["size"] = cascade.size;
  out["patch_m"] = cascade.patch_m;
  out["seed"] = options.seed;
  return out;
}

void run_stats(const StatsOptions& options) {
  const ocean::Spectrum spectrum(spectrum_params(options));
  const ocean::Cascade cascade = ocean::single_cascade(options.size, patch_size(options, spectrum));
  std::cout << stats_json(options, spectrum, cascade, compute_field(spectrum, cascade, options.seed)).dump(2) << "\n";
}

}  // namespace

void morgana::cli::add_ocean_commands(CLI::App& root) {
  CLI::App& ocean = add_group(root, "ocean", "Ocean waves: spectrum and FFT wave field");
  CLI::App* stats = ocean.add_subcommand("stats", "Statistics (JSON) of a wave field against its spectrum's");
  auto options = std::make_shared<StatsOptions>();
  stats->add_option("--spectrum", options->spectrum, "pm (Pierson-Moskowitz) or jonswap")
      ->check(CLI::IsMember({"pm", "jonswap"}))
      ->capture_default_str();
  stats->add_option("--wind", options->wind, "wind speed, m/s [0, 50]")->required();
  stats->add_option("--fetch", options->fetch_km, "fetch, km (jonswap only; required there)");
  stats->add_option("--size", options->size, "FFT size: 64, 128, 256 or 512")->capture_default_str();
  stats->add_option("--patch", options->patch_m, "patch size, m [0.1, 1e5] (default: 30 peak wavelengths)");
  stats->add_option("--seed", options->seed, "random seed of the initial amplitudes")->capture_default_str();
  stats->callback([options] { run_stats(*options); });
  add_ocean_height_command(ocean);
}
