#pragma once
// Per-pass GPU timing with timestamp queries: begin(name)/end() around recorded work, results after the
// submission completes.
#include <vulkan/vulkan.h>

#include <string>
#include <vector>

#include "morgana/engine/export.hpp"
#include "morgana/engine/non_copyable.hpp"

namespace morgana {

class Context;

struct PassTime {
  std::string name;
  double ms = 0.0;
};

class MORGANA_API GpuTimer : NonCopyable {
 public:
  GpuTimer(Context& ctx, uint32_t max_passes = 64);
  ~GpuTimer();

  void reset(VkCommandBuffer cmd);  // record before the first begin() of a frame
  void begin(VkCommandBuffer cmd, const std::string& name);
  void end(VkCommandBuffer cmd);
  // Valid once the command buffer has completed. The last entry is "frame" (first begin to last end).
  std::vector<PassTime> results() const;

 private:
  Context& ctx_;
  VkQueryPool pool_ = VK_NULL_HANDLE;
  uint32_t capacity_;
  std::vector<std::string> names_;
  double period_ns_;
};

}  // namespace morgana
