#include "sim/render/offscreen_context.h"

#include <GL/gl.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "stack/common/error.h"

namespace sws::sim {

OffscreenContext::OffscreenContext(mjModel* model, int width, int height, int font_scale) {
  SWS_CHECK(model != nullptr, "OffscreenContext: null model");
  mjr_defaultContext(&mjr_);

  osmesa_ = OSMesaCreateContextExt(OSMESA_RGBA, /*depthBits=*/24, /*stencilBits=*/8,
                                   /*accumBits=*/0, /*sharelist=*/nullptr);
  if (osmesa_ == nullptr) {
    throw std::runtime_error(
        "off-screen rendering: OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0) failed; is Mesa's "
        "libOSMesa (libosmesa6) installed and linked before any other libGL?");
  }
  // A small default framebuffer: MuJoCo renders into its own offscreen framebuffer object.
  osmesa_width_ = 64;
  osmesa_height_ = 64;
  osmesa_buffer_.assign(static_cast<size_t>(osmesa_width_) * osmesa_height_ * 4, 0);
  if (!OSMesaMakeCurrent(osmesa_, osmesa_buffer_.data(), GL_UNSIGNED_BYTE, osmesa_width_,
                         osmesa_height_)) {
    OSMesaDestroyContext(osmesa_);
    throw std::runtime_error("off-screen rendering: OSMesaMakeCurrent failed");
  }

  // Check the size before MuJoCo sees it: mjr_makeContext exits the process on failure.
  GLint max_renderbuffer = 0;
  glGetIntegerv(0x84E8 /*GL_MAX_RENDERBUFFER_SIZE*/, &max_renderbuffer);
  if (max_renderbuffer <= 0) max_renderbuffer = 4096;
  if (width < 1 || height < 1 || width > max_renderbuffer || height > max_renderbuffer) {
    OSMesaDestroyContext(osmesa_);
    throw InputError("off-screen rendering: image size " + std::to_string(width) + "x" +
                     std::to_string(height) + " is out of range (1.." +
                     std::to_string(max_renderbuffer) + " per side)");
  }

  if (font_scale % 50 != 0 || font_scale < mjFONTSCALE_50 || font_scale > mjFONTSCALE_300) {
    OSMesaDestroyContext(osmesa_);
    throw InputError("off-screen rendering: font scale " + std::to_string(font_scale) +
                     " is not one of 50, 100, 150, 200, 250, 300");
  }

  // Written only when too small, so a model whose MJCF asks for enough is only read.
  if (model->vis.global.offwidth < width) model->vis.global.offwidth = width;
  if (model->vis.global.offheight < height) model->vis.global.offheight = height;
  mjr_makeContext(model, &mjr_, font_scale);
  mjr_setBuffer(mjFB_OFFSCREEN, &mjr_);
  if (mjr_.currentBuffer != mjFB_OFFSCREEN) {
    mjr_freeContext(&mjr_);
    OSMesaDestroyContext(osmesa_);
    throw std::runtime_error("off-screen rendering: MuJoCo offscreen framebuffer not available");
  }
}

OffscreenContext::~OffscreenContext() {
  OSMesaMakeCurrent(osmesa_, osmesa_buffer_.data(), GL_UNSIGNED_BYTE, osmesa_width_,
                    osmesa_height_);
  mjr_freeContext(&mjr_);
  OSMesaDestroyContext(osmesa_);
}

void OffscreenContext::MakeCurrent() {
  // Always rebind (cheap): a check against OSMesaGetCurrentContext could be fooled by a
  // destroyed context whose address was reused.
  const bool ok = OSMesaMakeCurrent(osmesa_, osmesa_buffer_.data(), GL_UNSIGNED_BYTE, osmesa_width_,
                                    osmesa_height_);
  SWS_CHECK(ok, "OSMesaMakeCurrent failed");
  mjr_setBuffer(mjFB_OFFSCREEN, &mjr_);
}

}  // namespace sws::sim
