#include "bench/bench.hpp"

#include "commands.hpp"

void morgana::cli::add_bench_commands(CLI::App& root) {
  CLI::App* bench = root.add_subcommand("bench", "Benchmarks (JSON on stdout)");
  bench->require_subcommand(1);
  add_bench_fft_command(*bench);
  add_bench_frame_command(*bench);
  add_bench_ocean_command(*bench);
  add_bench_ocean_query_command(*bench);
  add_bench_refraction_command(*bench);
  add_bench_sky_command(*bench);
  add_bench_sun_command(*bench);
  add_bench_tonemap_command(*bench);
}
