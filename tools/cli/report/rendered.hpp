#pragma once
// What the frame reports (`report frame`, `report quality`) share: timed offline renders, luminance, and the
// error-against-time table and plot.
#include <string>
#include <vector>

#include "morgana/engine/context.hpp"
#include "morgana/scene/scene.hpp"
#include "morgana/testkit/render_offline.hpp"

namespace morgana::report {

struct Rendered {
  scene::OfflineFrame frame;  // linear HDR
  double ms = 0;              // median submit-to-complete over the frames
};
// `frames` frames of `s` with one renderer (the first builds what the scene needs; the median hides it).
Rendered render(Context& ctx, const scene::Scene& s, int frames);

double luminance(const std::vector<float>& rgba, size_t pixel);  // Rec. 709 of linear RGBA

// OUT_DIR/NAME.csv with the header "KEY,error,ms" (one row per setting) and its plot NAME.png (error, log scale,
// against ms, each point labelled).
void write_error_table(const std::string& out_dir, const std::string& name, const std::string& key,
                       const std::vector<std::string>& settings, const std::vector<double>& errors,
                       const std::vector<double>& ms, const std::string& title, const std::string& error_label);

}  // namespace morgana::report
