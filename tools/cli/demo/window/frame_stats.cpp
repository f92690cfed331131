#include "frame_stats.hpp"

#include <algorithm>
#include <cstdio>

namespace morgana::demo {

void FrameStats::add_interval(double interval_ms) {
  ++frames_;
  interval_sum_ms_ += interval_ms;
}

void FrameStats::add_gpu(const std::vector<PassTime>& gpu) {
  if (gpu.empty()) return;
  ++timed_frames_;
  for (const PassTime& t : gpu) {
    if (t.name == "frame") {  // GpuTimer's last entry: first begin to last end
      gpu_sum_ms_ += t.ms;
      continue;
    }
    if (std::find(pass_order_.begin(), pass_order_.end(), t.name) == pass_order_.end()) pass_order_.push_back(t.name);
    pass_sum_ms_[t.name] += t.ms;
  }
}

std::string FrameStats::interval_summary() const {
  if (frames_ == 0) return "no frames";
  const double interval = interval_sum_ms_ / double(frames_);
  char text[64];
  std::snprintf(text, sizeof text, "%.1f ms (%.0f fps)", interval, interval > 0 ? 1000.0 / interval : 0.0);
  return text;
}

std::string FrameStats::summary() const {
  std::string line = interval_summary();
  if (timed_frames_ == 0) return line;
  char text[128];
  std::snprintf(text, sizeof text, " | GPU %.2f ms:", gpu_sum_ms_ / double(timed_frames_));
  line += text;
  for (size_t i = 0; i < pass_order_.size(); ++i) {
    std::snprintf(text, sizeof text, "%s %s %.2f", i ? "," : "", pass_order_[i].c_str(),
                  pass_sum_ms_.at(pass_order_[i]) / double(timed_frames_));
    line += text;
  }
  return line;
}

}  // namespace morgana::demo
