// The live window: GLFW for the window and its events, with no GL context of its own
// (GLFW_NO_API). Frames are rendered offscreen by the same SceneRenderer (OSMesa) as
// the videos and put into the window with XPutImage: one GL implementation in the
// process (no GLX next to OSMesa), and under Xvfb a capture of the window shows
// exactly the frame (tested with xwd).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace sticky::live {

// One window event, in the order they came. Pixel coordinates: x right, y down,
// from the window's top-left corner.
struct InputEvent {
  enum class Kind { Key, Button, Move, Scroll };
  Kind kind = Kind::Key;
  int key = 0;         // GLFW_KEY_* (Key)
  int button = 0;      // GLFW_MOUSE_BUTTON_* (Button)
  bool down = false;   // pressed (Key, Button); Key repeats come as down
  int mods = 0;        // GLFW_MOD_* held
  double x = 0, y = 0; // cursor position, px
  double scroll = 0;   // wheel steps, + = away from the user (Scroll)
};

struct WindowSettings {
  int width = 1280, height = 720;  // client area at the start, px
  bool resizable = true;           // the user may resize it (the picture follows)
  std::string title = "sticky live";
};

class Window {
 public:
  // Opens the window, or returns nullptr with `why` set when there is no display
  // (DISPLAY unset, or glfwInit or window creation fails).
  static std::unique_ptr<Window> open(const WindowSettings& s, std::string& why);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  // Handles pending window-system events (never waits) and returns them.
  std::vector<InputEvent>& poll();
  bool closeRequested() const;
  // Shows an RGB frame (top row first, width·height·3 bytes) and waits until the X
  // server has drawn it (XSync): when this returns the frame is on screen. A frame
  // an integer factor smaller than the window is scaled up by it (nearest pixel).
  // Through MIT-SHM shared memory when the server offers it, else XPutImage.
  void present(const std::uint8_t* rgb, int width, int height);
  bool sharedMemory() const;
  // The client area now, px (after the user's resizes; at least 16 x 16).
  int width() const;
  int height() const;

  struct Impl;

 private:
  explicit Window(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace sticky::live
