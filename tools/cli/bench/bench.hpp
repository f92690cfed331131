#pragma once
// `morgana bench <name>`: one file per benchmark, each adding its subcommand to the `bench` group. Timings are JSON
// on stdout; each reports the median of repeated runs (common/median.hpp).
#include <CLI/CLI.hpp>

namespace morgana::cli {

void add_bench_fft_command(CLI::App& bench);
void add_bench_frame_command(CLI::App& bench);
void add_bench_ocean_command(CLI::App& bench);
void add_bench_ocean_query_command(CLI::App& bench);
void add_bench_refraction_command(CLI::App& bench);
void add_bench_sky_command(CLI::App& bench);
void add_bench_sun_command(CLI::App& bench);
void add_bench_tonemap_command(CLI::App& bench);

}  // namespace morgana::cli
