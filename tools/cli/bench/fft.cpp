// `morgana bench fft --size N --fields F`: the GPU ocean FFT against FFTW single precision (docs/design.md §9.2).

#include <nlohmann/json.hpp>

#include "bench/bench.hpp"
#include "morgana/engine/context.hpp"
#include "morgana/testkit/fft_benchmark.hpp"

namespace {

struct BenchOptions {
  std::uint32_t size = 256;
  std::uint32_t fields = 4;
  std::uint32_t runs = 50;
};

void run_bench(const BenchOptions& options) {
  auto ctx = morgana::Context::create({});
  const morgana::ocean::FftBenchmark b = morgana::ocean::benchmark_fft(*ctx, options.size, options.fields, options.runs);
  nlohmann::json out = {{"size", b.size}, {"fields", b.fields}, {"runs", b.runs}, {"gpu_ms", b.gpu_ms},
      {"fftw_ms", b.fftw_ms}, {"ratio", b.gpu_ms / b.fftw_ms}, {"rel_l2_error", b.rel_l2_error},
      {"max_field_rel_l2_error", b.max_field_rel_l2_error}, {"fftw_threads", b.fftw_threads},
      {"fftw_precision", "single"}, {"reference_precision", "double"}, {"input", "complex gaussian white noise (fp32)"},
      {"device", b.device}, {"driver", ctx->driver_string()}};
  morgana::cli::print_bench(out);
}

void declare(CLI::App& cmd, BenchOptions& options) {
  cmd.add_option("--size", options.size, "FFT size: 64, 128, 256 or 512")->capture_default_str();
  cmd.add_option("--fields", options.fields, "complex n x n fields transformed per run [1, 64]")->capture_default_str();
  cmd.add_option("--runs", options.runs, "timed runs; the median is reported [1, 1000]")->capture_default_str();
}

}  // namespace

void morgana::cli::add_bench_fft_command(CLI::App& bench) {
  add_command<BenchOptions>(bench, "fft", "GPU inverse 2D FFT vs FFTW single precision (same transform)", declare,
                            run_bench);
}
