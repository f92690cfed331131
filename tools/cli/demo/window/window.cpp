#include "window.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <optional>
#include <utility>

#include "morgana/engine/error.hpp"
#include "morgana/engine/vk_check.hpp"

namespace morgana::demo {

namespace {
std::string last_glfw_error;

void on_glfw_error(int, const char* description) { last_glfw_error = description ? description : ""; }

std::optional<Key> key_of(int glfw_key) {
  switch (glfw_key) {
    case GLFW_KEY_UP: return Key::sun_up;
    case GLFW_KEY_DOWN: return Key::sun_down;
    case GLFW_KEY_T: return Key::turbidity;
    case GLFW_KEY_P: return Key::profile;
    case GLFW_KEY_W: return Key::wind;
    case GLFW_KEY_M: return Key::tonemapper;
    case GLFW_KEY_E: return Key::exposure;
    case GLFW_KEY_A: return Key::auto_exposure;
    case GLFW_KEY_S:
    case GLFW_KEY_F12: return Key::screenshot;
    case GLFW_KEY_H: return Key::panel;
    case GLFW_KEY_ESCAPE: return Key::quit;
    default: return std::nullopt;
  }
}

// Held keys repeat only for the stepped parameters, not for cycles, toggles or screenshots.
bool repeats(Key key) {
  return key == Key::sun_up || key == Key::sun_down || key == Key::turbidity || key == Key::wind || key == Key::exposure;
}

void on_key(GLFWwindow* window, int glfw_key, int, int action, int mods) {
  const std::optional<Key> key = key_of(glfw_key);
  if (!key || action == GLFW_RELEASE || (action == GLFW_REPEAT && !repeats(*key))) return;
  static_cast<Window::Events*>(glfwGetWindowUserPointer(window))->presses.push_back({*key, (mods & GLFW_MOD_SHIFT) != 0});
}

void on_framebuffer_size(GLFWwindow* window, int, int) {
  static_cast<Window::Events*>(glfwGetWindowUserPointer(window))->resized = true;
}

[[noreturn]] void no_display(const std::string& why) {
  throw Error("no display: " + why +
              ". To render without a window use `morgana render --scene ... --out file.png`");
}
}  // namespace

Window::Window(VkExtent2D size, const std::string& title) {
  if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) no_display("neither DISPLAY nor WAYLAND_DISPLAY is set");
  glfwSetErrorCallback(on_glfw_error);
  if (!glfwInit()) no_display("GLFW could not connect to the window system (" + last_glfw_error + ")");
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    throw Error("GLFW finds no Vulkan loader or no surface support (" + last_glfw_error + ")");
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  window_ = glfwCreateWindow(int(size.width), int(size.height), title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    no_display("GLFW could not open a window (" + last_glfw_error + ")");
  }
  // The renderer needs at least 16×16 pixels (scene width/height range).
  glfwSetWindowSizeLimits(window_, 16, 16, GLFW_DONT_CARE, GLFW_DONT_CARE);
  glfwSetWindowUserPointer(window_, &events_);
  glfwSetKeyCallback(window_, on_key);
  glfwSetFramebufferSizeCallback(window_, on_framebuffer_size);
}

Window::~Window() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

std::vector<std::string> Window::required_instance_extensions() const {
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (!names) throw Error("GLFW: no Vulkan surface extensions for this window system (" + last_glfw_error + ")");
  return {names, names + count};
}

VkSurfaceKHR Window::create_surface(VkInstance instance) const {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VK_CHECK(glfwCreateWindowSurface(instance, window_, nullptr, &surface));
  return surface;
}

VkExtent2D Window::framebuffer_size() const {
  int width = 0, height = 0;
  glfwGetFramebufferSize(window_, &width, &height);
  return {uint32_t(width), uint32_t(height)};
}

void Window::request_size(VkExtent2D size) { glfwSetWindowSize(window_, int(size.width), int(size.height)); }
void Window::set_title(const std::string& title) { glfwSetWindowTitle(window_, title.c_str()); }
bool Window::should_close() const { return glfwWindowShouldClose(window_); }
void Window::poll_events() { glfwPollEvents(); }
void Window::wait_events() { glfwWaitEventsTimeout(0.1); }

std::vector<KeyPress> Window::take_key_presses() {
  std::vector<KeyPress> taken;
  taken.swap(events_.presses);
  return taken;
}

bool Window::take_resized() { return std::exchange(events_.resized, false); }

}  // namespace morgana::demo
