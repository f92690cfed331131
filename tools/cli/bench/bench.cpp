#include "bench/bench.hpp"

#include <iostream>

#include "commands.hpp"
#include "morgana/engine/context.hpp"

void morgana::cli::add_bench_commands(CLI::App& root) {
  CLI::App& bench = add_group(root, "bench", "Benchmarks (JSON on stdout)");
  add_bench_fft_command(bench);
  add_bench_frame_command(bench);
  add_bench_ocean_command(bench);
  add_bench_ocean_query_command(bench);
  add_bench_refraction_command(bench);
  add_bench_sky_command(bench);
  add_bench_sun_command(bench);
  add_bench_tonemap_command(bench);
}

nlohmann::json morgana::cli::gpu_bench_json(const Context& ctx, std::uint32_t width, std::uint32_t height) {
  return {{"device", ctx.device_name()}, {"driver", ctx.driver_string()}, {"width", width}, {"height", height}};
}

void morgana::cli::print_bench(const nlohmann::json& result) { std::cout << result.dump(2) << "\n"; }
