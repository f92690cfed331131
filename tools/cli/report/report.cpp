// `morgana report all|sky|refraction|ocean|frame|quality --out DIR [--quick]`: error against run time for each quality
// setting, CSV + PNG into a folder.
#include <functional>
#include <iostream>
#include <memory>
#include <string>

#include "commands.hpp"
#include "common/command.hpp"
#include "morgana/engine/context.hpp"
#include "report/frame.hpp"
#include "report/ocean.hpp"
#include "report/quality.hpp"
#include "report/refraction.hpp"
#include "report/sky.hpp"

namespace {
using morgana::report::Sweep;
using Run = std::function<void(const std::string& out_dir, Sweep sweep)>;

// `report <name> --out DIR [--quick]`; --out is required where there is no default_out.
void add_report(CLI::App& report, const char* name, const char* description, const std::string& default_out,
                const char* out_help, Run run) {
  struct Options {
    std::string out;
    bool quick = false;
  };
  auto o = std::make_shared<Options>(Options{default_out});
  CLI::App* cmd = report.add_subcommand(name, description);
  CLI::Option* out = cmd->add_option("--out", o->out, out_help);
  if (default_out.empty()) out->required();
  else out->capture_default_str();
  cmd->add_flag("--quick", o->quick, "the two cheapest settings against a cheap reference, few runs (for tests)");
  cmd->callback([o, run] { run(o->out, o->quick ? Sweep::quick : Sweep::full); });
}
}  // namespace

void morgana::cli::add_report_commands(CLI::App& root) {
  CLI::App& report = add_group(root, "report", "Error against run time for each quality setting (CSV + PNG)");
  add_report(report, "all", "Every report: sky, refraction, ocean, frame and quality", "report", "output folder",
             [](const std::string& out, Sweep sweep) {
               auto ctx = Context::create({});
               morgana::report::sky_texture_resolution(*ctx, out, sweep);
               morgana::report::refraction(out, sweep);
               morgana::report::write_ocean_report(*ctx, out, sweep);
               morgana::report::frame(*ctx, out, sweep);
               morgana::report::quality(*ctx, out, sweep);
             });
  add_report(report, "sky",
             "Sky texture resolution: interpolation error of sample_sky against the CPU model vs GPU pass time", "",
             "Output folder (created)", [](const std::string& out, Sweep sweep) {
               auto ctx = Context::create({});
               morgana::report::sky_texture_resolution(*ctx, out, sweep);
             });
  add_report(report, "refraction", "Refraction table: max error vs build time (tolerance, resolution)", "report",
             "output folder", [](const std::string& out, Sweep sweep) { morgana::report::refraction(out, sweep); });
  add_report(report, "ocean", "FFT size and cascade count vs error in Hs and slope variance vs ms", "report",
             "output directory", [](const std::string& out, Sweep sweep) {
               auto ctx = Context::create({});
               for (const std::string& file : morgana::report::write_ocean_report(*ctx, out, sweep))
                 std::cout << "wrote " << file << "\n";
             });
  add_report(report, "frame", "Frame resolution and ocean grid resolution vs error vs frame ms", "report",
             "output folder", [](const std::string& out, Sweep sweep) {
               auto ctx = Context::create({});
               morgana::report::frame(*ctx, out, sweep);
             });
  add_report(report, "quality",
             "Quality presets (low, high) against reference: error, frame ms and flicker over the named scenes",
             "report", "output folder", [](const std::string& out, Sweep sweep) {
               auto ctx = Context::create({});
               morgana::report::quality(*ctx, out, sweep);
             });
}
