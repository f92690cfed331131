#include "morgana/atmosphere/refraction_table.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <thread>

#include "morgana/engine/error.hpp"
#include "table_axis.hpp"

namespace morgana::atmosphere {

std::vector<double> default_bands_nm() { return {400, 440, 480, 520, 560, 600, 640, 680, 612, 549, 465}; }

namespace {

constexpr double degree = M_PI / 180.0, arcmin = degree / 60.0;

void validate(const TableSettings& s) {
  require_range("bennett_switch_deg", s.bennett_switch_deg, 1.0, 90.0);
  require_range("fine_step_arcmin", s.fine_step_arcmin, 0.001, 10.0);
  require_range("fine_top_deg", s.fine_top_deg, 0.05, std::min(s.bennett_switch_deg, 10.0));
  require_range("coarse_step_arcmin", s.coarse_step_arcmin, 0.01, 60.0);
  require_range("high_step_arcmin", s.high_step_arcmin, 0.1, 600.0);
  require_range("lookup_tolerance_arcmin", s.lookup_tolerance_arcmin, 1e-4, 60.0);
  require_range("min_step_arcmin", s.min_step_arcmin, 1e-5, s.fine_step_arcmin);
  require_range("max_samples", s.max_samples, 16, 16384);
  require_range("threads", s.threads, 1, 64);
  require_range("bands_nm (count)", static_cast<double>(s.bands_nm.size()), 1, 64);
  for (std::size_t i = 0; i < s.bands_nm.size(); ++i)
    require_range("bands_nm[" + std::to_string(i) + "]", s.bands_nm[i], 300.0, 1690.0);
}

// Lowest apparent altitude whose ray does not meet the sea. By Bouguer's invariant a ray going down from the
// observer reaches height h only if m(h) = n(h) (R + h) >= m(h0) cos a, so every ray with
// m(h0) cos a < min over [0, h0] of m reaches the sea.
double sea_horizon(const RefractiveColumn& column, double h0, double earth_radius) {
  if (h0 <= 0.0) return 0.0;
  auto m = [&](double h) { return column.refractive_index(h) * (earth_radius + h); };
  constexpr int samples = 4000;
  double best_h = 0.0, best = m(0.0);
  for (int i = 1; i <= samples; ++i) {
    const double h = h0 * i / samples;
    if (m(h) < best) best = m(h), best_h = h;
  }
  for (std::size_t l = 0; l < column.layer_count(); ++l)  // kinks, where a minimum can sit between samples
    if (column.layer_top(l) < h0 && m(column.layer_top(l)) < best) best = m(column.layer_top(l)), best_h = column.layer_top(l);
  double lo = std::max(0.0, best_h - h0 / samples), hi = std::min(h0, best_h + h0 / samples);
  for (int i = 0; i < 100 && hi - lo > 1e-9; ++i) {  // golden-section refinement of the minimum
    const double a = hi - 0.618034 * (hi - lo), b = lo + 0.618034 * (hi - lo);
    (m(a) < m(b) ? hi : lo) = m(a) < m(b) ? b : a;
  }
  best = std::min(best, m(0.5 * (lo + hi)));
  return -std::acos(std::min(1.0, best / m(h0)));
}

// Refines a fold bracketed by [lo, hi] (an extremum of the true altitude) by golden-section search on traced rays.
Fold refine_fold(const RayTracer& tracer, double lo, double hi, bool maximum) {
  auto value = [&](double a) {
    const Ray ray = tracer.trace(a);
    const double t = ray.status == RayStatus::escaped ? ray.true_altitude : NAN;
    return maximum ? -t : t;
  };
  double a = hi - 0.618034 * (hi - lo), b = lo + 0.618034 * (hi - lo), fa = value(a), fb = value(b);
  for (int i = 0; i < 24; ++i) {
    if (!(fa >= fb)) { hi = b; b = a; fb = fa; a = hi - 0.618034 * (hi - lo); fa = value(a); }
    else { lo = a; a = b; fa = fb; b = lo + 0.618034 * (hi - lo); fb = value(b); }
  }
  const double best = fa < fb ? a : b, extreme = std::min(fa, fb);
  return {best, maximum ? -extreme : extreme};
}

TableSample to_sample(const Ray& ray) { return {ray.true_altitude, ray.status, ray.air_mass, ray.minimum_height_m}; }

// Runs job(0 .. count - 1) on `threads` threads (jobs taken in chunks of 16 from a shared counter).
template <class Job>
void parallel_for(int count, int threads, const Job& job) {
  constexpr int chunk = 16;
  std::atomic<int> next{0};
  auto worker = [&] {
    for (int first; (first = next.fetch_add(chunk)) < count;)
      for (int i = first; i < std::min(count, first + chunk); ++i) job(i);
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(threads, (count + chunk - 1) / chunk); ++t) pool.emplace_back(worker);
  worker();
  for (auto& thread : pool) thread.join();
}

// An interval of one band's axis between two neighbouring samples, or a cell cut into equal parts: base cells
// [first_cell, first_cell + cells) and `parts` intervals (parts > 1 only when cells == 1). rays[j] is the ray at the
// lower end of part j (j = parts: the upper end).
struct Interval {
  int first_cell = 0, cells = 1, parts = 1;
  std::vector<Ray> rays;
  bool open = false;  // still to be checked
};
using Intervals = std::vector<Interval>;

// Midway lookup error (rad) of a sample pair against the ray traced midway; 0 unless all three escaped (across a
// status change the lookup takes the nearer sample whole, by design).
double midway_error(const Ray& lower, const Ray& mid, const Ray& upper) {
  if (lower.status != RayStatus::escaped || mid.status != RayStatus::escaped || upper.status != RayStatus::escaped)
    return 0.0;
  return std::abs(0.5 * (lower.true_altitude + upper.true_altitude) - mid.true_altitude);
}

// Refines each band's axis where its lookup is worse than the tolerance: the intervals flagged by the second
// differences of the first samples are split in two (a group of cells into halves, a cell into twice its parts)
// while the ray traced midway between two samples misses the lookup by more than the tolerance and the spacing
// stays above the floor. The rays traced for a check become the new samples, so nothing is traced twice. Returns
// the largest midway error of the checked intervals that were left as they are.
double refine(const TableAxis& axis, std::vector<Intervals>& bands, const std::vector<std::unique_ptr<RayTracer>>& tracers,
              const TableSettings& settings, long long& traced, long long& steps) {
  const double tolerance = settings.lookup_tolerance_arcmin * arcmin, floor = settings.min_step_arcmin * arcmin;
  // Flag: the midway error of a smooth curve is h^2 |f''| / 8, with f'' from the neighbouring samples.
  for (Intervals& intervals : bands) {
    for (std::size_t i = 1; i < intervals.size(); ++i) {
      Interval &left = intervals[i - 1], &right = intervals[i];
      const Ray &p = left.rays[0], &c = right.rays[0], &q = right.rays[1];
      if (p.status != RayStatus::escaped || c.status != RayStatus::escaped || q.status != RayStatus::escaped) continue;
      const double a0 = axis.base(left.first_cell), a1 = axis.base(right.first_cell),
                   a2 = axis.base(right.first_cell + right.cells), h1 = a1 - a0, h2 = a2 - a1;
      const double second =
          2.0 * ((q.true_altitude - c.true_altitude) / h2 - (c.true_altitude - p.true_altitude) / h1) / (h1 + h2);
      if (h1 * h1 * std::abs(second) / 8.0 > 0.25 * tolerance) left.open = true;
      if (h2 * h2 * std::abs(second) / 8.0 > 0.25 * tolerance) right.open = true;
    }
  }
  auto position = [&](const Interval& v, double part) {
    const double lo = axis.base(v.first_cell), hi = axis.base(v.first_cell + v.cells);
    return lo + (hi - lo) * part / v.parts;
  };
  double left_error = 0.0;
  std::vector<int> samples;
  for (const Intervals& intervals : bands) samples.push_back(static_cast<int>(intervals.size()) + 1);
  for (;;) {
    // Midway rays of every open interval.
    struct Job {
      std::size_t band, interval;
      int part;
    };
    std::vector<Job> jobs;
    std::vector<std::vector<char>> may_split(bands.size());
    for (std::size_t b = 0; b < bands.size(); ++b) {
      may_split[b].assign(bands[b].size(), 0);
      int grown = samples[b];
      for (std::size_t v = 0; v < bands[b].size(); ++v) {
        const Interval& interval = bands[b][v];
        if (!interval.open) continue;
        // At the floor or the sample limit the midway rays are still traced, to measure what is left.
        const double spacing = (position(interval, interval.parts) - position(interval, 0)) / interval.parts;
        may_split[b][v] = spacing / 2.0 >= floor && grown + interval.parts <= settings.max_samples;
        if (may_split[b][v]) grown += interval.parts;
        for (int j = 0; j < interval.parts; ++j) jobs.push_back({b, v, j});
      }
    }
    if (jobs.empty()) break;
    std::vector<Ray> mids(jobs.size());
    parallel_for(static_cast<int>(jobs.size()), settings.threads, [&](int k) {
      const Job& job = jobs[static_cast<std::size_t>(k)];
      const Interval& v = bands[job.band][job.interval];
      // A group of cells splits at a cell end (exactly the base axis' value there).
      const double a = v.cells > 1 ? axis.base(v.first_cell + v.cells / 2) : position(v, job.part + 0.5);
      mids[static_cast<std::size_t>(k)] = tracers[job.band]->trace(a);
    });
    traced += static_cast<long long>(jobs.size());
    for (const Ray& ray : mids) steps += ray.steps;
    // Per interval: the worst midway error; split it (the midway rays become samples) when too large.
    std::size_t k = 0;
    for (std::size_t b = 0; b < bands.size(); ++b) {
      Intervals next;
      next.reserve(bands[b].size() * 2);
      for (std::size_t v = 0; v < bands[b].size(); ++v) {
        Interval& interval = bands[b][v];
        if (!interval.open) {
          next.push_back(std::move(interval));
          continue;
        }
        const int m = interval.parts;
        double worst = 0.0;
        for (int j = 0; j < m; ++j)
          worst = std::max(worst, midway_error(interval.rays[static_cast<std::size_t>(j)], mids[k + static_cast<std::size_t>(j)],
                                               interval.rays[static_cast<std::size_t>(j + 1)]));
        if (worst <= tolerance || !may_split[b][v]) {
          interval.open = false;
          left_error = std::max(left_error, worst);
          next.push_back(std::move(interval));
        } else if (interval.cells > 1) {  // two halves of the group, each one interval
          const int half = interval.cells / 2;
          next.push_back({interval.first_cell, half, 1, {interval.rays[0], mids[k]}, true});
          next.push_back({interval.first_cell + half, half, 1, {mids[k], interval.rays[1]}, true});
          samples[b] += 1;
        } else {  // one cell in twice the parts
          std::vector<Ray> halved;
          for (int j = 0; j < m; ++j) halved.insert(halved.end(), {interval.rays[static_cast<std::size_t>(j)], mids[k + static_cast<std::size_t>(j)]});
          halved.push_back(interval.rays.back());
          interval.rays = std::move(halved);
          interval.parts = 2 * m;
          samples[b] += m;
          next.push_back(std::move(interval));
        }
        k += static_cast<std::size_t>(m);
      }
      bands[b] = std::move(next);
    }
  }
  return left_error;
}

// A band's map from cells to samples (refraction_table.glsl), as its intervals make it.
TableAxis::BandMap band_map(const TableAxis& axis, const Intervals& intervals) {
  TableAxis::BandMap map;
  map.cell_first.assign(static_cast<std::size_t>(axis.base_count - 1), 0.0);
  map.cell_samples.assign(static_cast<std::size_t>(axis.base_count - 1), 0.0);
  int sample = 0;
  for (const Interval& v : intervals) {
    const double per_cell = static_cast<double>(v.parts) / v.cells;
    for (int c = 0; c < v.cells; ++c) {
      map.cell_first[static_cast<std::size_t>(v.first_cell + c)] = sample + c * per_cell;
      map.cell_samples[static_cast<std::size_t>(v.first_cell + c)] = per_cell;
    }
    sample += v.parts;
  }
  map.sample_count = sample + 1;
  return map;
}

}  // namespace

RefractionTable build_refraction_table(const Profile& profile, const TableSettings& settings) {
  const auto started = std::chrono::steady_clock::now();
  validate(settings);
  RefractionTable table;
  table.settings = settings;
  table.bands_nm = settings.bands_nm;
  const AirColumn air(profile);
  const double h0 = settings.observer_height_m;
  std::vector<std::unique_ptr<RefractiveColumn>> columns;
  std::vector<std::unique_ptr<RayTracer>> tracers;
  for (double band : settings.bands_nm) {
    columns.push_back(std::make_unique<RefractiveColumn>(air, band));
    tracers.push_back(std::make_unique<RayTracer>(*columns.back(), h0, settings.earth_radius_m, settings.trace));
    table.sea_horizon.push_back(sea_horizon(*columns.back(), h0, settings.earth_radius_m));
  }
  const double lowest = *std::min_element(table.sea_horizon.begin(), table.sea_horizon.end());
  table.axis = detail::make_axis(lowest - 2.0 * settings.fine_step_arcmin * arcmin, settings);

  // First samples: every fine step in the fine segment (a group of cells), every cell elsewhere; traced in every
  // band, then each band refined where its lookup needs it.
  Intervals first_intervals;
  const TableAxis::Segment& fine = table.axis.segments.front();
  for (int c = 0; c + 1 < table.axis.base_count;) {
    const int cells = c < fine.first_texel + fine.count ? detail::cells_per_fine_step : 1;
    first_intervals.push_back({c, cells, 1, {}, false});
    c += cells;
  }
  const int first = static_cast<int>(first_intervals.size()) + 1, band_count = static_cast<int>(settings.bands_nm.size());
  std::vector<Ray> rays(static_cast<std::size_t>(first) * static_cast<std::size_t>(band_count));
  parallel_for(first * band_count, settings.threads, [&](int k) {
    const int i = k % first;
    const int cell = i + 1 < first ? first_intervals[static_cast<std::size_t>(i)].first_cell : table.axis.base_count - 1;
    rays[static_cast<std::size_t>(k)] = tracers[static_cast<std::size_t>(k / first)]->trace(table.axis.base(cell));
  });
  table.traced_rays = static_cast<long long>(rays.size());
  for (const Ray& ray : rays) table.trace_steps += ray.steps;
  std::vector<Intervals> bands(static_cast<std::size_t>(band_count), first_intervals);
  for (int band = 0; band < band_count; ++band)
    for (std::size_t i = 0; i < first_intervals.size(); ++i)
      bands[static_cast<std::size_t>(band)][i].rays = {rays[static_cast<std::size_t>(band * first) + i],
                                                       rays[static_cast<std::size_t>(band * first) + i + 1]};
  table.refined_lookup_error_arcmin = refine(table.axis, bands, tracers, settings, table.traced_rays, table.trace_steps) / arcmin;

  table.axis.columns = table.axis.base_count - 1;
  for (const Intervals& intervals : bands) {
    table.axis.maps.push_back(band_map(table.axis, intervals));
    table.axis.columns = std::max(table.axis.columns, table.axis.maps.back().sample_count);
  }
  const int n = table.axis.columns;
  table.samples.resize(static_cast<std::size_t>(n) * static_cast<std::size_t>(band_count));
  for (int band = 0; band < band_count; ++band) {
    int sample = 0;
    const Intervals& intervals = bands[static_cast<std::size_t>(band)];
    for (std::size_t i = 0; i < intervals.size(); ++i) {
      const Interval& v = intervals[i];
      for (int j = 0; j < v.parts + (i + 1 == intervals.size() ? 1 : 0); ++j) {
        const Ray& ray = v.rays[static_cast<std::size_t>(j)];
        table.samples[static_cast<std::size_t>(band * n + sample + j)] = to_sample(ray);
        table.max_invariant_error = std::max(table.max_invariant_error, ray.invariant_error);
      }
      sample += v.parts;
    }
  }

  table.observer_pressure_hpa = air.pressure_pa(h0) / 100.0;
  table.observer_temperature_c = profile.temperature_c(h0);
  for (std::size_t band = 0; band < bands.size(); ++band) {
    // Folds: local extrema of the true altitude among escaped samples, refined on traced rays.
    const int n = table.axis.samples(band);
    std::vector<Fold> folds;
    for (int i = 1; i + 1 < n; ++i) {
      const TableSample &p = table.sample(band, i - 1), &c = table.sample(band, i), &q = table.sample(band, i + 1);
      if (p.status != RayStatus::escaped || c.status != RayStatus::escaped || q.status != RayStatus::escaped) continue;
      const double before = c.true_altitude - p.true_altitude, after = q.true_altitude - c.true_altitude;
      if (before * after >= 0.0) continue;
      folds.push_back(
          refine_fold(*tracers[band], table.axis.apparent(band, i - 1), table.axis.apparent(band, i + 1), before > 0));
    }
    table.folds.push_back(folds);
    // Bennett above the switch, scaled so that it meets the traced sample at the switch.
    const TableSample& last = table.sample(band, n - 1);
    const double traced = table.axis.end - last.true_altitude;
    const double bennett = detail::bennett_refraction(table.axis.end, table.observer_pressure_hpa, table.observer_temperature_c);
    const bool usable = last.status == RayStatus::escaped && bennett > 0.0;
    table.bennett_scale.push_back(usable ? traced / bennett : 1.0);
    table.air_mass_scale.push_back(usable ? last.air_mass / detail::kasten_young_air_mass(last.true_altitude) : 1.0);
    table.bennett_error_at_switch_arcmin.push_back(usable ? (bennett - traced) / arcmin : 0.0);
  }
  table.texels = table.texels_rgba32f();
  table.imaging_blocks = table.imaging_blocks_from_samples();
  table.build_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  return table;
}

std::size_t RefractionTable::nearest_band(double nm) const {
  std::size_t best = 0;
  for (std::size_t b = 1; b < bands_nm.size(); ++b)
    if (std::abs(bands_nm[b] - nm) < std::abs(bands_nm[best] - nm)) best = b;
  return best;
}

TableSample RefractionTable::lookup(std::size_t band, double apparent_altitude) const {
  return detail::lookup_row(axis, band, &sample(band, 0), apparent_altitude,
                            {observer_pressure_hpa, observer_temperature_c, bennett_scale[band], air_mass_scale[band],
                             settings.observer_height_m});
}

std::vector<std::array<double, 2>> RefractionTable::apparent_intervals_imaging(std::size_t band, double true_lo,
                                                                                double true_hi) const {
  std::vector<std::array<double, 2>> out;
  auto add = [&](double a0, double a1) {
    if (!out.empty() && a0 <= out.back()[1] + 1e-12) out.back()[1] = std::max(out.back()[1], a1);
    else out.push_back({a0, a1});
  };
  auto inside = [&](double t) { return t >= true_lo && t <= true_hi; };
  const std::vector<TrueAltitudeRange>& blocks = imaging_blocks.at(band);
  for (int i = 0; i + 1 < axis.samples(band); ++i) {
    if (i % kImagingBlock == 0) {
      const TrueAltitudeRange& block = blocks[std::size_t(i / kImagingBlock)];
      if (block.lo > true_hi || block.hi < true_lo) {  // no ray of the block can image the range
        i += kImagingBlock - 1;
        continue;
      }
    }
    const TableSample &p = sample(band, i), &q = sample(band, i + 1);
    const double a0 = axis.apparent(band, i), a1 = axis.apparent(band, i + 1), mid = 0.5 * (a0 + a1);
    if (p.status != q.status) {  // the lookup takes the nearest sample whole
      if (p.status == RayStatus::escaped && inside(p.true_altitude)) add(a0, mid);
      if (q.status == RayStatus::escaped && inside(q.true_altitude)) add(mid, a1);
      continue;
    }
    if (p.status != RayStatus::escaped) continue;
    const double t0 = p.true_altitude, t1 = q.true_altitude;
    const double lo = std::max(true_lo, std::min(t0, t1)), hi = std::min(true_hi, std::max(t0, t1));
    if (lo > hi) continue;
    if (t0 == t1) { add(a0, a1); continue; }
    const double f_lo = (lo - t0) / (t1 - t0), f_hi = (hi - t0) / (t1 - t0);
    add(a0 + std::min(f_lo, f_hi) * (a1 - a0), a0 + std::max(f_lo, f_hi) * (a1 - a0));
  }
  // Above the switch the true altitude rises monotonically with the apparent one: bisect for both ends.
  if (axis.end < M_PI / 2) {
    auto true_at = [&](double a) { return lookup(band, a).true_altitude; };
    auto solve = [&](double t) {
      double lo = axis.end, hi = M_PI / 2;
      for (int i = 0; i < 60; ++i) ((true_at(0.5 * (lo + hi)) < t) ? lo : hi) = 0.5 * (lo + hi);
      return 0.5 * (lo + hi);
    };
    const double t_end = true_at(axis.end), t_top = true_at(M_PI / 2);
    if (true_hi >= t_end && true_lo <= t_top)
      add(true_lo <= t_end ? axis.end : solve(true_lo), true_hi >= t_top ? M_PI / 2 : solve(true_hi));
  }
  return out;
}

std::vector<std::vector<RefractionTable::TrueAltitudeRange>> RefractionTable::imaging_blocks_from_samples() const {
  std::vector<std::vector<TrueAltitudeRange>> out(bands_nm.size());
  for (std::size_t band = 0; band < bands_nm.size(); ++band) {
    const int n = axis.samples(band);
    for (int first = 0; first + 1 < n; first += kImagingBlock) {
      TrueAltitudeRange range{HUGE_VAL, -HUGE_VAL};
      for (int i = first; i <= std::min(first + kImagingBlock, n - 1); ++i)
        if (sample(band, i).status == RayStatus::escaped) {
          range.lo = std::min(range.lo, sample(band, i).true_altitude);
          range.hi = std::max(range.hi, sample(band, i).true_altitude);
        }
      out[band].push_back(range);
    }
  }
  return out;
}

std::vector<float> RefractionTable::texels_rgba32f() const {
  std::vector<float> texels;
  texels.reserve(static_cast<std::size_t>(texel_columns() * texel_rows()) * 4);
  for (std::size_t band = 0; band < bands_nm.size(); ++band) {
    for (int i = 0; i < axis.samples(band); ++i) {
      const TableSample& s = sample(band, i);
      texels.insert(texels.end(), {static_cast<float>(s.true_altitude), static_cast<float>(static_cast<int>(s.status)),
                                   static_cast<float>(s.air_mass), static_cast<float>(s.minimum_height_m)});
    }
    texels.resize(texels.size() + static_cast<std::size_t>(texel_columns() - axis.samples(band)) * 4, 0.0f);
  }
  // A row per band: its map from base cells to samples; zeros beyond the cells.
  for (const TableAxis::BandMap& map : axis.maps) {
    for (int c = 0; c < texel_columns(); ++c) {
      const bool cell = c + 1 < axis.base_count;
      texels.insert(texels.end(), {cell ? static_cast<float>(map.cell_first[static_cast<std::size_t>(c)]) : 0.0f,
                                   cell ? static_cast<float>(map.cell_samples[static_cast<std::size_t>(c)]) : 0.0f,
                                   0.0f, 0.0f});
    }
  }
  return texels;
}

}  // namespace morgana::atmosphere
