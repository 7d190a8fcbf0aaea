// An OpenGL context without a window: OSMesa (Mesa's software rasteriser). MuJoCo's
// renderer draws into its own offscreen framebuffer inside it. One per thread.
#pragma once

#include <vector>

namespace sticky::render {

class OffscreenContext {
 public:
  // Creates the context and makes it current. Throws std::runtime_error on failure.
  // width/height size OSMesa's own buffer; MuJoCo's framebuffer is sized apart.
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

 private:
  void* ctx_ = nullptr;  // OSMesaContext
  std::vector<unsigned char> buffer_;
};

}  // namespace sticky::render
