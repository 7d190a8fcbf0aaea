#include "live/window.h"

#include <cstdlib>
#include <cstring>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3native.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>

namespace sticky::live {

struct Window::Impl {
  GLFWwindow* win = nullptr;
  Display* display = nullptr;
  ::Window xwin = 0;
  GC gc = nullptr;
  XImage* image = nullptr;
  std::vector<std::uint32_t> pixels;  // (w·h) 0x00RRGGBB, the XImage's data
  int width = 0, height = 0;
  std::vector<InputEvent> events;
  double cx = 0, cy = 0;  // last cursor position, px
};

namespace {

Window::Impl* implOf(GLFWwindow* w) { return static_cast<Window::Impl*>(glfwGetWindowUserPointer(w)); }

void onKey(GLFWwindow* w, int key, int, int action, int mods) {
  Window::Impl* im = implOf(w);
  InputEvent e;
  e.kind = InputEvent::Kind::Key;
  e.key = key;
  e.down = action != GLFW_RELEASE;
  e.mods = mods;
  e.x = im->cx, e.y = im->cy;
  im->events.push_back(e);
}

void onButton(GLFWwindow* w, int button, int action, int mods) {
  Window::Impl* im = implOf(w);
  InputEvent e;
  e.kind = InputEvent::Kind::Button;
  e.button = button;
  e.down = action == GLFW_PRESS;
  e.mods = mods;
  glfwGetCursorPos(w, &im->cx, &im->cy);
  e.x = im->cx, e.y = im->cy;
  im->events.push_back(e);
}

void onMove(GLFWwindow* w, double x, double y) {
  Window::Impl* im = implOf(w);
  im->cx = x, im->cy = y;
  InputEvent e;
  e.kind = InputEvent::Kind::Move;
  e.x = x, e.y = y;
  im->events.push_back(e);
}

void onScroll(GLFWwindow* w, double, double dy) {
  Window::Impl* im = implOf(w);
  InputEvent e;
  e.kind = InputEvent::Kind::Scroll;
  e.scroll = dy;
  e.x = im->cx, e.y = im->cy;
  im->events.push_back(e);
}

}  // namespace

std::unique_ptr<Window> Window::open(const WindowSettings& s, std::string& why) {
  const char* d = std::getenv("DISPLAY");
  if (!d || !*d) {
    why = "DISPLAY is not set";
    return nullptr;
  }
  if (!glfwInit()) {
    why = std::string("cannot open display ") + d;
    return nullptr;
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  auto im = std::make_unique<Impl>();
  im->win = glfwCreateWindow(s.width, s.height, s.title.c_str(), nullptr, nullptr);
  if (!im->win) {
    glfwTerminate();
    why = "cannot create a window";
    return nullptr;
  }
  glfwSetWindowPos(im->win, 0, 0);
  im->display = glfwGetX11Display();
  im->xwin = glfwGetX11Window(im->win);
  im->gc = XCreateGC(im->display, im->xwin, 0, nullptr);
  im->width = s.width, im->height = s.height;
  im->pixels.assign(static_cast<size_t>(s.width) * static_cast<size_t>(s.height), 0);
  XWindowAttributes attr;
  XGetWindowAttributes(im->display, im->xwin, &attr);
  im->image = XCreateImage(im->display, attr.visual, static_cast<unsigned>(attr.depth), ZPixmap, 0,
                           reinterpret_cast<char*>(im->pixels.data()), static_cast<unsigned>(s.width),
                           static_cast<unsigned>(s.height), 32, 0);
  if (!im->image || attr.depth < 24) {
    glfwDestroyWindow(im->win);
    glfwTerminate();
    why = "the display is not a 24-bit TrueColor display";
    return nullptr;
  }
  glfwSetWindowUserPointer(im->win, im.get());
  glfwSetKeyCallback(im->win, onKey);
  glfwSetMouseButtonCallback(im->win, onButton);
  glfwSetCursorPosCallback(im->win, onMove);
  glfwSetScrollCallback(im->win, onScroll);
  return std::unique_ptr<Window>(new Window(std::move(im)));
}

Window::Window(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Window::~Window() {
  if (impl_->image) {
    impl_->image->data = nullptr;  // the pixels are ours, not Xlib's
    XDestroyImage(impl_->image);
  }
  if (impl_->gc) XFreeGC(impl_->display, impl_->gc);
  glfwDestroyWindow(impl_->win);
  glfwTerminate();
}

std::vector<InputEvent>& Window::poll() {
  impl_->events.clear();
  glfwPollEvents();
  return impl_->events;
}

bool Window::closeRequested() const { return glfwWindowShouldClose(impl_->win) != 0; }

void Window::present(const std::uint8_t* rgb, int width, int height) {
  Impl& im = *impl_;
  const int w = std::min(width, im.width), h = std::min(height, im.height);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* src = rgb + static_cast<size_t>(y) * static_cast<size_t>(width) * 3;
    std::uint32_t* dst = im.pixels.data() + static_cast<size_t>(y) * static_cast<size_t>(im.width);
    for (int x = 0; x < w; ++x, src += 3)
      dst[x] = (std::uint32_t{src[0]} << 16) | (std::uint32_t{src[1]} << 8) | std::uint32_t{src[2]};
  }
  XPutImage(im.display, im.xwin, im.gc, im.image, 0, 0, 0, 0, static_cast<unsigned>(w), static_cast<unsigned>(h));
  XSync(im.display, False);
}

}  // namespace sticky::live
