#include "viewer/window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <stdexcept>
#include <utility>
#include <string>

#include "gpu/error.h"

namespace specula::viewer {
namespace {

std::string glfw_error() {
  const char* description = nullptr;
  glfwGetError(&description);
  return description ? description : "unknown GLFW error";
}

Window* self(GLFWwindow* w) { return static_cast<Window*>(glfwGetWindowUserPointer(w)); }

}  // namespace

Window::Window(const std::string& title, uint32_t width, uint32_t height) {
  if (!glfwInit()) throw std::runtime_error("cannot open a window: " + glfw_error());
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    throw std::runtime_error("cannot open a window: GLFW found no Vulkan loader");
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  window_ = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
  if (!window_) {
    const std::string reason = glfw_error();
    glfwTerminate();
    throw std::runtime_error("cannot open a window: " + reason);
  }
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, [](GLFWwindow* w, int key, int, int action, int) {
    if (action == GLFW_PRESS || action == GLFW_REPEAT) self(w)->keys_.push_back(key);
  });
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double y) { self(w)->mouse_.scroll += y; });
}

Window::~Window() {
  glfwDestroyWindow(window_);
  glfwTerminate();
}

std::vector<std::string> Window::required_instance_extensions() const {
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  return {names, names + count};
}

VkSurfaceKHR Window::create_surface(VkInstance instance) const {
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  const VkResult result = glfwCreateWindowSurface(instance, window_, nullptr, &surface);
  if (result != VK_SUCCESS)
    throw gpu::Error(gpu::ErrorKind::Vulkan, "Surface", "window", "glfwCreateWindowSurface failed: " + glfw_error());
  return surface;
}

void Window::poll() {
  glfwPollEvents();
  double x = 0, y = 0;
  glfwGetCursorPos(window_, &x, &y);
  mouse_.left = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  mouse_.right = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  mouse_.middle = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_MIDDLE) == GLFW_PRESS;
  if (have_cursor_ && (mouse_.left || mouse_.right || mouse_.middle)) {
    mouse_.dx += x - last_x_;
    mouse_.dy += y - last_y_;
  }
  last_x_ = x;
  last_y_ = y;
  have_cursor_ = true;
}

std::vector<int> Window::take_keys() { return std::exchange(keys_, {}); }
MouseInput Window::take_mouse() {
  MouseInput m = mouse_;
  mouse_.dx = mouse_.dy = mouse_.scroll = 0;
  return m;
}
bool Window::should_close() const { return glfwWindowShouldClose(window_); }
bool Window::iconified() const { return glfwGetWindowAttrib(window_, GLFW_ICONIFIED); }
void Window::framebuffer_size(uint32_t& width, uint32_t& height) const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  width = uint32_t(std::max(w, 0));
  height = uint32_t(std::max(h, 0));
}
void Window::set_size(uint32_t width, uint32_t height) { glfwSetWindowSize(window_, int(width), int(height)); }
void Window::iconify() { glfwIconifyWindow(window_); }
void Window::restore() { glfwRestoreWindow(window_); }

}  // namespace specula::viewer
