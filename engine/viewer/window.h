#pragma once
// A GLFW window for Vulkan (no GL context): the instance extensions it needs, its surface, its
// framebuffer size, and the keys and mouse motion it received since the last poll.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

struct GLFWwindow;

namespace specula::viewer {

struct MouseInput {
  double dx = 0, dy = 0;   // cursor motion in pixels while a button is held
  bool left = false, right = false, middle = false;
  double scroll = 0;       // wheel steps
};

class Window {
 public:
  // Throws std::runtime_error with GLFW's reason when there is no display or no Vulkan loader.
  Window(const std::string& title, uint32_t width, uint32_t height);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // VK_KHR_surface and the platform's surface extension (xcb, xlib or wayland).
  std::vector<std::string> required_instance_extensions() const;
  VkSurfaceKHR create_surface(VkInstance instance) const;

  // Processes window events; keys pressed since the last call are returned by take_keys.
  void poll();
  std::vector<int> take_keys();  // GLFW key codes
  MouseInput take_mouse();
  bool should_close() const;
  bool iconified() const;
  void framebuffer_size(uint32_t& width, uint32_t& height) const;
  void set_size(uint32_t width, uint32_t height);
  void iconify();
  void restore();
  GLFWwindow* handle() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
  std::vector<int> keys_;
  MouseInput mouse_;
  double last_x_ = 0, last_y_ = 0;
  bool have_cursor_ = false;
};

}  // namespace specula::viewer
