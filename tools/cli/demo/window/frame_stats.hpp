#pragma once
// Frame times for the window title and the exit summary: the wall-clock interval between presents and the GPU
// time of each pass (the renderer's timestamps, of the frames whose times could be read), averaged.
#include <map>
#include <string>
#include <vector>

#include "morgana/engine/timing.hpp"

namespace morgana::demo {

class FrameStats {
 public:
  void add_interval(double interval_ms);
  void add_gpu(const std::vector<PassTime>& gpu);  // a frame's pass times, when they could be read
  uint64_t frames() const { return frames_; }
  // "12.3 ms (81 fps) | GPU 4.1 ms: sky 1.0, present 3.1" (means over the frames added since the last clear).
  std::string summary() const;
  std::string interval_summary() const;  // "12.3 ms (81 fps)"
  uint64_t timed_frames() const { return timed_frames_; }
  void clear() { *this = {}; }

 private:
  uint64_t frames_ = 0;
  uint64_t timed_frames_ = 0;
  double interval_sum_ms_ = 0.0;
  double gpu_sum_ms_ = 0.0;
  std::vector<std::string> pass_order_;  // first-seen order, so the title lists passes as the frame runs them
  std::map<std::string, double> pass_sum_ms_;
};

}  // namespace morgana::demo
