#include "live/window.h"

#include <cstdlib>
#include <cstring>

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#define GLFW_EXPOSE_NATIVE_X11
#include <GLFW/glfw3native.h>
#include <X11/Xlib.h>
#include <X11/Xutil.h>
#include <X11/extensions/XShm.h>
#include <sys/ipc.h>
#include <sys/shm.h>

#include <algorithm>
#include <stdexcept>

namespace sticky::live {

struct Window::Impl {
  GLFWwindow* win = nullptr;
  Display* display = nullptr;
  ::Window xwin = 0;
  GC gc = nullptr;
  XImage* image = nullptr;
  std::vector<std::uint32_t> pixels;  // (w·h) 0x00RRGGBB, the XImage's data (without shared memory)
  XShmSegmentInfo shm{};              // MIT-SHM: the image's data is shared with the server
  bool use_shm = false;
  Visual* visual = nullptr;
  int depth = 0;
  int width = 0, height = 0;          // the image's size (the client area's when it was made)
  int want_width = 0, want_height = 0;  // the client area now (resizes come as events)
  std::vector<InputEvent> events;
  double cx = 0, cy = 0;  // last cursor position, px
};

namespace {

bool g_x_error = false;
int onXError(Display*, XErrorEvent*) {
  g_x_error = true;
  return 0;
}

// An XImage in shared memory (MIT-SHM), so a present copies the frame once into
// memory the X server reads, instead of through the socket. False (nothing left
// allocated) when the server has no MIT-SHM or cannot attach (a remote display).
bool makeShmImage(Window::Impl& im, Visual* visual, int depth) {
  if (!XShmQueryExtension(im.display)) return false;
  im.image = XShmCreateImage(im.display, visual, static_cast<unsigned>(depth), ZPixmap, nullptr, &im.shm,
                             static_cast<unsigned>(im.width), static_cast<unsigned>(im.height));
  if (!im.image) return false;
  im.shm.shmid = shmget(IPC_PRIVATE, static_cast<size_t>(im.image->bytes_per_line) * static_cast<size_t>(im.height),
                        IPC_CREAT | 0600);
  if (im.shm.shmid >= 0) im.shm.shmaddr = static_cast<char*>(shmat(im.shm.shmid, nullptr, 0));
  bool ok = im.shm.shmid >= 0 && im.shm.shmaddr != reinterpret_cast<char*>(-1);
  if (ok) {
    im.image->data = im.shm.shmaddr;
    im.shm.readOnly = False;
    g_x_error = false;
    XErrorHandler old = XSetErrorHandler(onXError);
    ok = XShmAttach(im.display, &im.shm) != 0;
    XSync(im.display, False);
    XSetErrorHandler(old);
    ok = ok && !g_x_error && im.image->bits_per_pixel == 32;
    if (!ok && !g_x_error) XShmDetach(im.display, &im.shm);
  }
  if (im.shm.shmid >= 0) shmctl(im.shm.shmid, IPC_RMID, nullptr);  // freed once both sides detach
  if (!ok) {
    if (im.shm.shmaddr && im.shm.shmaddr != reinterpret_cast<char*>(-1)) shmdt(im.shm.shmaddr);
    im.image->data = nullptr;
    XDestroyImage(im.image);
    im.image = nullptr;
    im.shm = XShmSegmentInfo{};
  }
  return ok;
}

// The image the frames go into, at im.width x im.height: in shared memory when the
// server allows, else our own pixels. False when neither can be made.
bool makeImage(Window::Impl& im) {
  im.use_shm = makeShmImage(im, im.visual, im.depth);
  if (!im.use_shm) {
    im.pixels.assign(static_cast<size_t>(im.width) * static_cast<size_t>(im.height), 0);
    im.image = XCreateImage(im.display, im.visual, static_cast<unsigned>(im.depth), ZPixmap, 0,
                            reinterpret_cast<char*>(im.pixels.data()), static_cast<unsigned>(im.width),
                            static_cast<unsigned>(im.height), 32, 0);
  }
  return im.image != nullptr;
}

void freeImage(Window::Impl& im) {
  if (im.use_shm) {
    XShmDetach(im.display, &im.shm);
    XSync(im.display, False);
    shmdt(im.shm.shmaddr);
    im.shm = XShmSegmentInfo{};
    im.use_shm = false;
  }
  if (im.image) {
    im.image->data = nullptr;  // the pixels are ours (or shared memory), not Xlib's
    XDestroyImage(im.image);
    im.image = nullptr;
  }
}

Window::Impl* implOf(GLFWwindow* w) { return static_cast<Window::Impl*>(glfwGetWindowUserPointer(w)); }

void onResize(GLFWwindow* w, int width, int height) {
  Window::Impl* im = implOf(w);
  im->want_width = std::max(16, width), im->want_height = std::max(16, height);
}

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
  glfwWindowHint(GLFW_RESIZABLE, s.resizable ? GLFW_TRUE : GLFW_FALSE);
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
  im->width = im->want_width = s.width, im->height = im->want_height = s.height;
  XWindowAttributes attr;
  XGetWindowAttributes(im->display, im->xwin, &attr);
  im->visual = attr.visual, im->depth = attr.depth;
  if (attr.depth < 24 || !makeImage(*im)) {
    freeImage(*im);
    XFreeGC(im->display, im->gc);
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
  glfwSetWindowSizeCallback(im->win, onResize);
  return std::unique_ptr<Window>(new Window(std::move(im)));
}

Window::Window(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Window::~Window() {
  freeImage(*impl_);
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

int Window::width() const { return impl_->want_width; }
int Window::height() const { return impl_->want_height; }

void Window::present(const std::uint8_t* rgb, int width, int height) {
  Impl& im = *impl_;
  if (im.width != im.want_width || im.height != im.want_height) {  // resized: an image of the new size
    freeImage(im);
    im.width = im.want_width, im.height = im.want_height;
    if (!makeImage(im)) throw std::runtime_error("live window: cannot make an image of the resized window");
  }
  // An integer factor k scales a smaller frame up (each pixel k x k) to the window.
  const int k = std::max(1, std::min(im.width / std::max(1, width), im.height / std::max(1, height)));
  const int w = std::min(width * k, im.width), h = std::min(height * k, im.height);
  const size_t stride = static_cast<size_t>(im.image->bytes_per_line) / 4;
  auto* base = reinterpret_cast<std::uint32_t*>(im.image->data);
  for (int y = 0; y < h; ++y) {
    std::uint32_t* dst = base + static_cast<size_t>(y) * stride;
    if (k > 1 && y % k != 0) {  // a repeated row
      std::copy(dst - stride, dst - stride + w, dst);
      continue;
    }
    const std::uint8_t* src = rgb + static_cast<size_t>(y / k) * static_cast<size_t>(width) * 3;
    for (int x = 0; x < w; x += k, src += 3) {
      const std::uint32_t v = (std::uint32_t{src[0]} << 16) | (std::uint32_t{src[1]} << 8) | std::uint32_t{src[2]};
      for (int j = 0; j < k && x + j < w; ++j) dst[x + j] = v;
    }
  }
  if (im.use_shm)
    XShmPutImage(im.display, im.xwin, im.gc, im.image, 0, 0, 0, 0, static_cast<unsigned>(w), static_cast<unsigned>(h), False);
  else
    XPutImage(im.display, im.xwin, im.gc, im.image, 0, 0, 0, 0, static_cast<unsigned>(w), static_cast<unsigned>(h));
  XSync(im.display, False);
}

bool Window::sharedMemory() const { return impl_->use_shm; }

}  // namespace sticky::live
