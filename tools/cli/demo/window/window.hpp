#pragma once
// The demo's GLFW window: no client API (Vulkan draws into it through a surface), keys collected as plain
// KeyPress values so the scene mapping (controls.hpp) needs no window to test.
#include <vulkan/vulkan.h>

#include <string>
#include <vector>

#include "controls.hpp"
#include "morgana/engine/non_copyable.hpp"

struct GLFWwindow;

namespace morgana::demo {

class Window : NonCopyable {
 public:
  // Throws morgana::Error starting "no display:" when there is no display to open a window on.
  Window(VkExtent2D size, const std::string& title);
  ~Window();

  // The instance extensions GLFW needs for a surface on this window system (VK_KHR_surface + platform).
  std::vector<std::string> required_instance_extensions() const;
  VkSurfaceKHR create_surface(VkInstance instance) const;

  VkExtent2D framebuffer_size() const;  // in pixels; 0×0 while minimised
  void request_size(VkExtent2D size);   // the window system applies it asynchronously
  void set_title(const std::string& title);
  bool should_close() const;
  void poll_events();
  void wait_events();  // sleeps until an event or 0.1 s (while minimised)
  std::vector<KeyPress> take_key_presses();
  bool take_resized();  // whether the framebuffer changed size since the last call
  GLFWwindow* handle() const { return window_; }  // for Dear ImGui's GLFW backend

  // What GLFW's callbacks collect between polls.
  struct Events {
    std::vector<KeyPress> presses;
    bool resized = false;
  };

 private:
  GLFWwindow* window_ = nullptr;
  Events events_;
};

}  // namespace morgana::demo
