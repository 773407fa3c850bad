// RAII owner of an OSMesa (software GL) context and the MuJoCo render context made in it, with
// MuJoCo's offscreen framebuffer selected. One per renderer; call MakeCurrent before any GL or
// mjr_* call on the thread that renders (a GL context is current per thread).
#pragma once

#include <GL/osmesa.h>
#include <mujoco/mujoco.h>

#include <vector>

namespace sws::sim {

class OffscreenContext {
 public:
  // Creates the contexts for `model` with an offscreen buffer of at least width x height
  // pixels: raises model->vis.global.offwidth / offheight to that size when smaller (the only
  // model fields ever written; not written when already large enough). MSAA follows
  // model->vis.quality.offsamples. `font_scale` is an mjtFontScale (50..300, percent). Throws
  // sws::InputError when the size or font scale is out of range, std::runtime_error when OSMesa
  // cannot make a context.
  OffscreenContext(mjModel* model, int width, int height, int font_scale = mjFONTSCALE_150);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Makes this context current on the calling thread and selects the offscreen framebuffer.
  void MakeCurrent();

  const mjrContext& mjr() const { return mjr_; }
  // Offscreen framebuffer size actually allocated (>= the requested size).
  int buffer_width() const { return mjr_.offWidth; }
  int buffer_height() const { return mjr_.offHeight; }

 private:
  OSMesaContext osmesa_ = nullptr;
  std::vector<unsigned char> osmesa_buffer_;  // RGBA, the default framebuffer (unused for output)
  int osmesa_width_ = 0;
  int osmesa_height_ = 0;
  mjrContext mjr_;
};

}  // namespace sws::sim
