#include "report/rendered.hpp"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "common/median.hpp"
#include "common/plot.hpp"
#include "morgana/engine/error.hpp"
#include "morgana/scene/renderer.hpp"

namespace morgana::report {

Rendered render(Context& ctx, const scene::Scene& s, int frames) {
  scene::Renderer renderer(ctx);
  std::vector<double> times;
  Rendered r;
  for (int i = 0; i < frames; ++i) {
    renderer.set_scene(s);
    const auto begin = std::chrono::steady_clock::now();
    r.frame = scene::render_offline(ctx, renderer, true);
    times.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count());
  }
  r.ms = cli::median(times);
  return r;
}

double luminance(const std::vector<float>& rgba, size_t pixel) {
  return 0.2126 * rgba[4 * pixel] + 0.7152 * rgba[4 * pixel + 1] + 0.0722 * rgba[4 * pixel + 2];
}

void write_error_table(const std::string& out_dir, const std::string& name, const std::string& key,
                       const std::vector<std::string>& settings, const std::vector<double>& errors,
                       const std::vector<double>& ms, const std::string& title, const std::string& error_label) {
  const std::string csv = out_dir + "/" + name + ".csv", png = out_dir + "/" + name + ".png";
  std::ofstream out(csv);
  if (!out) throw InputError("--out: cannot write " + csv);
  out << key << ",error,ms\n";
  const std::string marks_path = out_dir + "/" + name + ".marks.csv";
  std::ofstream marks(marks_path);
  marks << "x,y,label\n";
  for (size_t i = 0; i < settings.size(); ++i) {
    out << settings[i] << "," << errors[i] << "," << ms[i] << "\n";
    marks << ms[i] << "," << std::max(errors[i], 1e-6) << "," << settings[i] << "\n";
  }
  out.close();
  marks.close();
  cli::Plot figure{.out = png, .x = "ms", .y = {"error"}, .logy = true, .title = title};
  figure.xlabel = "frame ms (submit to completion)";
  figure.ylabel = error_label;
  figure.marks = marks_path;
  figure.csv = {csv};
  cli::plot(figure);
  std::filesystem::remove(marks_path);
  std::cout << "wrote " << csv << " and " << png << "\n";
}

}  // namespace morgana::report
