#pragma once
// The 2D table apparent altitude x wavelength band -> true altitude, status, air mass (docs/design.md §7.5), built by
// tracing rays, laid out for upload as a texture (see shaders/common/refraction_table.glsl for the texel layout
// and the lookup both sides share).
#include <array>
#include <vector>

#include "morgana/atmosphere/profile.hpp"
#include "morgana/atmosphere/ray_tracer.hpp"
#include "morgana/engine/export.hpp"

namespace morgana::atmosphere {

// Wavelength bands: the 8 Hosek-Wilkie solar bands inside 400..700 nm (400, 440, ..., 680 nm; the sun pass weights
// each refracted image by the solar radiance at exactly that wavelength) plus representative wavelengths of the
// sRGB primaries (R 612, G 549, B 465 nm) for an RGB-only path. Between neighbouring 40 nm bands the horizon
// refraction differs by ~0.12', well under the sun's 32' disc and a pixel of a typical view, so the coloured
// rims of the green flash are resolved band by band.
MORGANA_API std::vector<double> default_bands_nm();

struct TableSettings {
  double observer_height_m = 0.0;
  double earth_radius_m = default_earth_radius_m;
  std::vector<double> bands_nm = default_bands_nm();
  double bennett_switch_deg = 90.0;   // traced below, Bennett above ([Zhang 2015] switched at 4.26); 90 = trace everything
  double fine_step_arcmin = 0.1;      // base spacing from below the sea horizon up to fine_top_deg
  double fine_top_deg = 0.5;
  double coarse_step_arcmin = 1.0;    // from fine_top_deg to min(switch, 10 deg)
  double high_step_arcmin = 15.0;     // above 10 deg (only when the switch is above 10 deg)
  // Refinement: a base cell is halved again and again while the lookup midway between its samples misses the
  // traced ray's true altitude by more than this, in any band ...
  double lookup_tolerance_arcmin = 0.03;
  double min_step_arcmin = 1e-5;      // ... down to this spacing (the floor)
  int max_samples = 8192;             // per band (the texture's width); refinement stops there
  TraceSettings trace{};
  int threads = 2;                    // bands are traced in parallel
};

// A per-band sample, as in the texture.
struct TableSample {
  double true_altitude = 0.0;  // rad (see Ray::true_altitude)
  RayStatus status = RayStatus::escaped;
  double air_mass = 0.0;
  double minimum_height_m = 0.0;
};

struct Fold {
  double apparent_altitude;  // rad: where d(true)/d(apparent) = 0
  double true_altitude;      // rad: the extreme true altitude there
};

// Two levels (refraction_table.glsl): a piecewise-uniform axis of base cells shared by all bands (fine_step / 8 in
// the fine segment, the nominal step elsewhere) and, per band, a linear map from each cell to the sample index: a
// sample every 8, 4, 2 cells or 1, 2, 4, ... samples per cell, finer where that band's lookup needs it.
struct MORGANA_API TableAxis {
  struct Segment {
    double start, step;  // rad
    int first_texel, count;  // base cells: count = number of cells (base texels first_texel .. first_texel + count)
  };
  struct BandMap {
    std::vector<double> cell_first;    // per base cell: the sample index (fractional) at its lower end
    std::vector<double> cell_samples;  // per base cell: samples per cell (1/8 .. 2^k)
    int sample_count = 0;
  };
  std::vector<Segment> segments;  // 1..4
  double end = 0.0;               // rad, the last sample
  int base_count = 0;             // base texels (cell ends); base cell c lies between base texels c and c + 1
  std::vector<BandMap> maps;      // per band
  int columns = 0;                // texture width: the most samples of a band, at least the cells
  double base(int base_texel) const;  // apparent altitude (rad) of a cell end
  int samples(std::size_t band) const { return maps[band].sample_count; }
  double apparent(std::size_t band, int texel) const;  // apparent altitude (rad) of a band's sample
};

struct MORGANA_API RefractionTable {
  TableSettings settings;
  TableAxis axis;
  std::vector<double> bands_nm;
  std::vector<TableSample> samples;  // [band * axis.columns + texel], texel < axis.samples(band)
  std::vector<double> sea_horizon;   // per band: apparent altitude (rad) below which every ray meets the sea
  std::vector<std::vector<Fold>> folds;  // per band, by apparent altitude
  // Bennett above the switch: the observer's pressure/temperature and per-band scales fitted at the switch.
  double observer_pressure_hpa = 0.0, observer_temperature_c = 0.0;
  std::vector<double> bennett_scale, air_mass_scale;
  std::vector<double> bennett_error_at_switch_arcmin;  // raw Bennett minus traced refraction at the switch
  // The refinement's own check: the largest midway lookup error it left (cells at the floor or the sample limit),
  // against rays of the table's tolerance; table_accuracy.hpp measures against a tight reference.
  double refined_lookup_error_arcmin = 0.0;
  double max_invariant_error = 0.0;
  long long traced_rays = 0, trace_steps = 0;
  double build_ms = 0.0;

  const TableSample& sample(std::size_t band, int texel) const {
    return samples[band * static_cast<std::size_t>(axis.columns) + static_cast<std::size_t>(texel)];
  }
  // The band whose wavelength is nearest `nm` (the first of equals).
  std::size_t nearest_band(double nm) const;
  // The band nearest 549 nm (the green band): its sea horizon is where the picture's sea meets the sky, for the
  // sun pass's mask and the ocean's grid alike.
  std::size_t green_band() const { return nearest_band(549.0); }
  // Interpolated sample at an apparent altitude (the shader's lookup; Bennett above the switch).
  TableSample lookup(std::size_t band, double apparent_altitude) const;
  // Apparent-altitude intervals (rad) whose rays escape with a true altitude in [true_lo, true_hi]; the sun pass
  // restricts its work to them (pass the sun's disc plus a margin). Follows the table's linear interpolation.
  std::vector<std::array<double, 2>> apparent_intervals_imaging(std::size_t band, double true_lo, double true_hi) const;
  // Texture data: RGBA32F texels, texel_columns() x texel_rows(): a row of samples per band, then a row per band
  // for its axis map (see refraction_table.glsl). Made by build_refraction_table from the fields above, on the
  // building thread, so that an upload from the render thread only copies them.
  std::vector<float> texels;
  std::vector<float> texels_rgba32f() const;
  // Per band, per block of kImagingBlock samples (and the first of the next): the range of true altitudes its
  // escaped rays reach, so that apparent_intervals_imaging, asked every frame for the sun's narrow range, scans only
  // the blocks that can image it. Made by build_refraction_table, like `texels`.
  static constexpr int kImagingBlock = 64;
  struct TrueAltitudeRange {
    double lo, hi;  // rad; lo > hi when no ray of the block escapes
  };
  std::vector<std::vector<TrueAltitudeRange>> imaging_blocks;
  std::vector<std::vector<TrueAltitudeRange>> imaging_blocks_from_samples() const;
  int texel_columns() const { return axis.columns; }
  int texel_rows() const { return 2 * static_cast<int>(bands_nm.size()); }
};

// Traces the table; throws InputError for unusable settings. Rebuild only on change: see RefractionTableCache.
MORGANA_API RefractionTable build_refraction_table(const Profile& profile, const TableSettings& settings);

}  // namespace morgana::atmosphere
