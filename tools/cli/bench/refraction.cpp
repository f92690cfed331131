// `morgana bench refraction`: build time of the full table (all bands, default resolution) and its error against
// a tight-tolerance reference. JSON on stdout.
#include <algorithm>
#include <cmath>
#include <ctime>
#include <vector>

#include <nlohmann/json.hpp>

#include "bench/bench.hpp"
#include "morgana/atmosphere/profiles.hpp"
#include "morgana/atmosphere/table_accuracy.hpp"
#include "morgana/engine/error.hpp"

namespace {

namespace atm = morgana::atmosphere;

struct Options {
  std::string profile = "standard";
  double observer_height_m = NAN;
  int runs = 9, threads = 2;
};

void run(const Options& o) {
  morgana::require_range("--runs", o.runs, 1, 1000);
  const atm::Profile profile = atm::load_profile(o.profile);
  atm::TableSettings settings;
  settings.observer_height_m = std::isnan(o.observer_height_m) ? profile.default_observer_height_m : o.observer_height_m;
  settings.threads = o.threads;
  std::vector<double> ms, cpu_ms;
  atm::RefractionTable table;
  for (int i = 0; i < o.runs; ++i) {
    const std::clock_t cpu = std::clock();  // process CPU time: the machine may be shared
    table = atm::build_refraction_table(profile, settings);
    cpu_ms.push_back(1000.0 * static_cast<double>(std::clock() - cpu) / CLOCKS_PER_SEC);
    ms.push_back(table.build_ms);
  }
  std::sort(ms.begin(), ms.end());
  std::sort(cpu_ms.begin(), cpu_ms.end());
  const atm::TableAccuracy accuracy = atm::measure_accuracy(profile, table);
  nlohmann::json j = {{"profile", profile.name}, {"observer_height_m", settings.observer_height_m},
      {"bands", table.bands_nm.size()}};
  int most = 0;
  for (std::size_t band = 0; band < table.bands_nm.size(); ++band) most = std::max(most, table.axis.samples(band));
  j["samples_per_band"] = most;
  j["traced_rays"] = table.traced_rays;
  j["threads"] = o.threads;
  j["runs"] = o.runs;
  j["build_ms_median"] = ms[ms.size() / 2];
  j["build_ms_min"] = ms.front();
  j["build_ms_max"] = ms.back();
  j["build_cpu_ms_median"] = cpu_ms[cpu_ms.size() / 2];
  j["tolerance"] = settings.trace.tolerance;
  j["reference_tolerance"] = 1e-13;
  j["max_error_arcmin"] = accuracy.max_sample_error_arcmin;
  j["max_lookup_error_arcmin"] = accuracy.max_lookup_error_arcmin;
  j["lookup_tolerance_arcmin"] = settings.lookup_tolerance_arcmin;
  j["bennett_switch_deg"] = settings.bennett_switch_deg;
  j["status_mismatches"] = accuracy.status_mismatches;
  j["max_invariant_error"] = table.max_invariant_error;
  j["mean_steps_per_ray"] = static_cast<double>(table.trace_steps) / static_cast<double>(table.traced_rays);
  morgana::cli::print_bench(j);
}

void declare(CLI::App& cmd, Options& o) {
  cmd.add_option("--profile", o.profile, "built-in profile or JSON file")->capture_default_str();
  cmd.add_option("--observer-height", o.observer_height_m, "observer height, m (default: the profile's)");
  cmd.add_option("--runs", o.runs, "builds to time")->capture_default_str();
  cmd.add_option("--threads", o.threads, "threads for the bands")->capture_default_str();
}

}  // namespace

void morgana::cli::add_bench_refraction_command(CLI::App& bench) {
  add_command<Options>(bench, "refraction", "Refraction table build time and error vs a tight reference", declare, run);
}
