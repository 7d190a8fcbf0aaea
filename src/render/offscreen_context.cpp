#include "render/offscreen_context.h"

#include <GL/osmesa.h>

#include <stdexcept>

namespace sticky::render {

OffscreenContext::OffscreenContext(int width, int height)
    : buffer_(static_cast<size_t>(width) * static_cast<size_t>(height) * 4) {
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (!ctx) throw std::runtime_error("OSMesa: cannot create a GL context");
  if (!OSMesaMakeCurrent(ctx, buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(ctx);
    throw std::runtime_error("OSMesa: cannot make the GL context current");
  }
  ctx_ = ctx;
}

OffscreenContext::~OffscreenContext() {
  if (ctx_) OSMesaDestroyContext(static_cast<OSMesaContext>(ctx_));
}

}  // namespace sticky::render
