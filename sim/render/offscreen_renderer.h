// Renders a MuJoCo model state from a free camera into an RGB image, off-screen (OSMesa), with
// an optional Overlay of markers, polylines, legend and caption. The scene and GL context are
// kept across calls, so rendering the frames of a clip reuses them.
//
// Not copyable, and one renderer per thread at a time (its GL context is made current on the
// calling thread at each Render). Several renderers may live in one thread.
#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <memory>
#include <vector>

#include "sim/render/camera_view.h"
#include "sim/plot/image.h"
#include "sim/render/overlay.h"

namespace sws::sim {

class OffscreenContext;  // offscreen_context.h; kept out of here so callers see no GL headers

struct RenderOptions {
  bool shadows = false;  // about 3x slower on llvmpipe
  bool skybox = true;    // no effect unless the model has a skybox texture
  std::array<bool, mjNGROUP> geom_groups = {true, true, true, true, true, true};  // shown groups
};

class OffscreenRenderer {
 public:
  // Makes the GL context and scene for `model`, for images of width x height pixels. Raises
  // model->vis.global.offwidth / offheight to that size when smaller (see OffscreenContext):
  // give them in the MJCF, or make renderers before sharing the model across threads. `model`
  // must outlive the renderer. Throws sws::InputError for a bad size, std::runtime_error when no
  // GL context can be made. `font_scale` (percent, 50..300 in steps of 50) sizes all text:
  // text rows are 28 px high at 150 (legible from 640x480 up), 18 px at 100 and 50, 37 at 200.
  OffscreenRenderer(mjModel* model, int width, int height, int font_scale = mjFONTSCALE_150);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Renders `data` (a state of the model) as seen from `view`, then `overlay`, and returns the
  // image (top row first). The view's fovy and clip planes (metres) are used as given: the GL
  // camera is set directly, so model->vis.global.fovy and vis.map.znear / zfar play no part
  // and neither the model nor `data` is written (MuJoCo's scene update takes a non-const
  // mjData, but writes it only to warn of a full scene, which the renderer prevents by sizing
  // the scene and undoes should its bound ever be exceeded). Renderers on other threads may
  // therefore read the same model and data at the same time, as long as nothing steps or
  // edits them. Throws sws::InputError for an invalid view.
  Image Render(const mjData& data, const CameraView& view, const Overlay& overlay = {},
               const RenderOptions& options = {});

  int width() const { return width_; }
  int height() const { return height_; }

 private:
  // Grows the scene so it holds the model's visual geoms plus `overlay_geoms` more.
  void ReserveScene(int overlay_geoms);
  // mjv_updateScene for `view`, leaving room for `overlay_geoms` more geoms.
  void UpdateScene(const mjData& data, const CameraView& view, int overlay_geoms);

  mjModel* model_;
  int width_;
  int height_;
  std::unique_ptr<OffscreenContext> context_;
  mjvScene scene_;
  int model_geom_capacity_;  // scene geoms reserved for the model's own visual elements
  mjvOption option_;
  mjvCamera camera_;             // mjCAMERA_USER: scene_.camera is set from the view at each Render
  std::vector<uint8_t> pixels_;  // bottom-up rows as read from GL
};

}  // namespace sws::sim
