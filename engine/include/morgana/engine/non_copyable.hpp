#pragma once
// The base of the classes that own Vulkan objects or threads: copying one would free them twice.

namespace morgana {

class NonCopyable {
 public:
  NonCopyable(const NonCopyable&) = delete;
  NonCopyable& operator=(const NonCopyable&) = delete;

 protected:
  NonCopyable() = default;
  ~NonCopyable() = default;
};

}  // namespace morgana
