// `morgana refraction table|summary|plot`: the apparent -> true altitude table of one profile at one wavelength.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "common/command.hpp"
#include "common/plot.hpp"
#include "morgana/atmosphere/gravity.hpp"
#include "morgana/atmosphere/profiles.hpp"
#include "morgana/atmosphere/table_accuracy.hpp"
#include "morgana/atmosphere/transfer_curve.hpp"
#include "morgana/engine/error.hpp"

namespace {

namespace atm = morgana::atmosphere;
constexpr double degree = M_PI / 180.0, arcmin = degree / 60.0;

struct Inputs {
  std::string profile = "standard";
  double observer_height_m = NAN;  // NaN: the profile's default
  double wavelength_nm = 550.0;
  double latitude_deg = NAN;  // NaN: the profile's (45 deg unless it says)
  double view_azimuth_deg = NAN;  // NaN: the fixed Earth radius; else the radius of curvature along this azimuth
  double from_deg = -1.0, to_deg = 10.0, step_arcmin = 1.0;
};

void add_common(CLI::App* cmd, Inputs& in) {
  cmd->add_option("--profile", in.profile, "built-in profile (standard, thesis-inferior, mock-mirage, duct) or JSON file")
      ->capture_default_str();
  cmd->add_option("--observer-height", in.observer_height_m, "observer height above the sea, m (default: the profile's)");
  cmd->add_option("--wavelength", in.wavelength_nm, "wavelength, nm")->capture_default_str();
  cmd->add_option("--latitude", in.latitude_deg, "geodetic latitude for the normal gravity, deg (default: the profile's)");
  cmd->add_option("--view-azimuth", in.view_azimuth_deg,
                  "trace with the Earth's radius of curvature along this azimuth (deg from north) at the latitude "
                  "instead of the fixed 6378120 m");
}

struct Built {
  atm::Profile profile;
  atm::RefractionTable table;
};

Built build(const Inputs& in) {
  Built b{atm::load_profile(in.profile), {}};
  if (!std::isnan(in.latitude_deg)) {
    morgana::require_range("--latitude", in.latitude_deg, atm::limits::latitude_lo_deg, atm::limits::latitude_hi_deg);
    b.profile.latitude_deg = in.latitude_deg;
  }
  atm::TableSettings settings;
  if (!std::isnan(in.view_azimuth_deg)) {
    morgana::require_range("--view-azimuth", in.view_azimuth_deg, 0.0, 360.0);
    settings.earth_radius_m = atm::radius_of_curvature(b.profile.latitude_deg, in.view_azimuth_deg);
  }
  settings.observer_height_m = std::isnan(in.observer_height_m) ? b.profile.default_observer_height_m : in.observer_height_m;
  morgana::require_range("--observer-height", settings.observer_height_m, atm::limits::observer_lo_m,
                         atm::limits::observer_hi_m);
  morgana::require_range("--wavelength", in.wavelength_nm, 300.0, 1690.0);
  settings.bands_nm = {in.wavelength_nm};
  b.table = atm::build_refraction_table(b.profile, settings);
  return b;
}

void check_range(const Inputs& in) {
  morgana::require_range("--from", in.from_deg, -10.0, 90.0);
  morgana::require_range("--to", in.to_deg, in.from_deg, 90.0);
  morgana::require_range("--step", in.step_arcmin, 0.001, 600.0);
  morgana::require_range("rows ((to - from) / step)", (in.to_deg - in.from_deg) * 60.0 / in.step_arcmin, 0, 1e6);
}

// CSV rows apparent_deg,true_deg,refraction_arcmin,status,airmass (true and refraction empty unless escaped).
void write_table(std::ostream& out, const atm::RefractionTable& table, const Inputs& in) {
  out << "apparent_deg,true_deg,refraction_arcmin,status,airmass\n";
  out.precision(10);
  const long rows = std::lround((in.to_deg - in.from_deg) * 60.0 / in.step_arcmin);
  for (long i = 0; i <= rows; ++i) {
    const double a = (in.from_deg + i * in.step_arcmin / 60.0) * degree;
    const atm::TableSample s = table.lookup(0, a);
    out << a / degree << ',';
    if (s.status == atm::RayStatus::escaped) out << s.true_altitude / degree << ',' << (a - s.true_altitude) / arcmin;
    else out << ',';
    out << ',' << atm::to_string(s.status) << ',' << s.air_mass << '\n';
  }
}

nlohmann::json summary(const Built& b) {
  const atm::RefractionTable& t = b.table;
  nlohmann::json j = {{"profile", b.profile.name}, {"observer_height_m", t.settings.observer_height_m},
      {"latitude_deg", b.profile.latitude_deg}, {"earth_radius_m", t.settings.earth_radius_m},
      {"wavelength_nm", t.bands_nm[0]}};
  const atm::TableSample horizon = t.lookup(0, 0.0);
  j["refraction_at_horizon_arcmin"] =
      horizon.status == atm::RayStatus::escaped ? nlohmann::json(-horizon.true_altitude / arcmin) : nlohmann::json();
  j["sea_horizon_arcmin"] = t.sea_horizon[0] / arcmin;
  j["folds"] = nlohmann::json::array();
  for (const auto& f : t.folds[0]) j["folds"].push_back({{"apparent_arcmin", f.apparent_altitude / arcmin}, {"true_arcmin", f.true_altitude / arcmin}});
  j["multiply_imaged"] = nlohmann::json::array();
  for (const auto& m : atm::multiply_imaged(t, 0))
    j["multiply_imaged"].push_back({{"true_from_arcmin", m.true_from / arcmin}, {"true_to_arcmin", m.true_to / arcmin}, {"images", m.images}});
  j["trapped"] = nlohmann::json::array();
  for (const auto& r : atm::trapped_ranges(t, 0))
    j["trapped"].push_back({{"apparent_from_arcmin", r.from / arcmin}, {"apparent_to_arcmin", r.to / arcmin}});
  j["flattening_at_horizon"] = atm::flattening(t, 0, 0.0, 32.0 * arcmin);
  j["bennett_switch_deg"] = t.settings.bennett_switch_deg;
  j["bennett_error_at_switch_arcmin"] = t.bennett_error_at_switch_arcmin[0];
  j["max_invariant_error"] = t.max_invariant_error;
  j["samples"] = t.axis.samples(0);
  j["max_lookup_error_arcmin"] = atm::measure_accuracy(b.profile, t).max_lookup_error_arcmin;
  j["build_ms"] = t.build_ms;
  return j;
}

void plot(const Built& b, Inputs in, const std::string& out_png) {
  const std::filesystem::path png(out_png), csv = std::filesystem::path(png).replace_extension(".csv"),
                              marks = std::filesystem::path(png).replace_extension(".marks.csv");
  if (!png.parent_path().empty()) std::filesystem::create_directories(png.parent_path());
  {
    std::ofstream out(csv);
    if (!out) throw morgana::InputError("--out: cannot write " + csv.string());
    write_table(out, b.table, in);
    std::ofstream m(marks);
    m << "x,y,label\n";
    for (const auto& f : b.table.folds[0]) m << f.true_altitude / degree << ',' << f.apparent_altitude / degree << ",fold\n";
    for (int i = 0; i < b.table.axis.samples(0); ++i) {  // the lowest escaped sample: the ray grazing the sea
      if (b.table.sample(0, i).status != atm::RayStatus::escaped) continue;
      m << b.table.sample(0, i).true_altitude / degree << ',' << b.table.axis.apparent(0, i) / degree << ",sea horizon\n";
      break;
    }
  }
  morgana::cli::Plot figure{.out = png, .x = "true_deg", .y = {"apparent_deg"}};
  figure.title = "transfer curve: " + b.profile.name + ", observer " +
                 std::to_string(static_cast<int>(std::lround(b.table.settings.observer_height_m))) + " m";
  figure.xlabel = "true altitude (deg)";
  figure.ylabel = "apparent altitude (deg)";
  figure.marks = marks;
  figure.csv = {csv};
  morgana::cli::plot(figure);
  std::cout << png.string() << "\n";
}

}  // namespace

void morgana::cli::add_refraction_commands(CLI::App& root) {
  CLI::App& group = add_group(root, "refraction", "Astronomical refraction and mirages (atmosphere module)");

  auto table_in = std::make_shared<Inputs>();
  CLI::App* table = group.add_subcommand("table", "CSV: apparent_deg,true_deg,refraction_arcmin,status,airmass");
  add_common(table, *table_in);
  table->add_option("--from", table_in->from_deg, "first apparent altitude, deg")->capture_default_str();
  table->add_option("--to", table_in->to_deg, "last apparent altitude, deg")->capture_default_str();
  table->add_option("--step", table_in->step_arcmin, "apparent altitude step, arcmin")->capture_default_str();
  table->callback([table_in] {
    check_range(*table_in);
    write_table(std::cout, build(*table_in).table, *table_in);
  });

  auto summary_in = std::make_shared<Inputs>();
  CLI::App* sum = group.add_subcommand("summary", "JSON: horizon refraction, sea horizon, folds, images, trapped rays");
  add_common(sum, *summary_in);
  sum->callback([summary_in] { std::cout << summary(build(*summary_in)).dump(2) << "\n"; });

  auto plot_in = std::make_shared<Inputs>();
  auto out = std::make_shared<std::string>("curve.png");
  CLI::App* pl = group.add_subcommand("plot", "PNG of the transfer curve with folds and the sea horizon marked");
  add_common(pl, *plot_in);
  pl->add_option("--out", *out, "PNG file (the CSV data is written next to it)")->capture_default_str();
  pl->callback([plot_in, out] {
    Built b = build(*plot_in);
    Inputs range = *plot_in;
    range.from_deg = b.table.sea_horizon[0] / degree - 0.1;
    range.to_deg = 1.0;
    range.step_arcmin = 0.05;
    plot(b, range, *out);
  });
}
