#include "sim/render/offscreen_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>

#include "sim/render/offscreen_context.h"
#include "sim/render/overlay_2d.h"
#include "sim/render/overlay_geoms.h"
#include "stack/common/error.h"

namespace sws::sim {
namespace {

// Upper bound on the geoms mjv_updateScene adds for `model` with default visual flags: one per
// geom and site, a few per tendon and wrap point, plus slack for other decor.
int ModelGeomCapacity(const mjModel& model) {
  return model.ngeom + model.nsite + 4 * (model.ntendon + model.nwrap) + model.nbody + 64;
}

// The GL camera for `view`, as mjv_updateCamera would make it for a free camera with zero
// interpupillary distance, but with clip planes and fovy taken from the view (metres, degrees).
mjvGLCamera GlCameraOf(const CameraView& view) {
  const CameraFrame frame = CameraFrameOf(view);
  mjvGLCamera camera{};
  for (int i = 0; i < 3; ++i) {
    camera.pos[i] = static_cast<float>(frame.position[i]);
    camera.forward[i] = static_cast<float>(frame.forward[i]);
    camera.up[i] = static_cast<float>(frame.up[i]);
  }
  camera.frustum_center = 0.0f;
  camera.frustum_top =
      static_cast<float>(view.znear_m * std::tan(0.5 * view.fovy_deg * std::numbers::pi / 180.0));
  camera.frustum_bottom = -camera.frustum_top;
  camera.frustum_near = static_cast<float>(view.znear_m);
  camera.frustum_far = static_cast<float>(view.zfar_m);
  return camera;
}

}  // namespace

OffscreenRenderer::OffscreenRenderer(mjModel* model, int width, int height, int font_scale)
    : model_(model), width_(width), height_(height) {
  SWS_CHECK(model_ != nullptr, "OffscreenRenderer: null model");
  context_ = std::make_unique<OffscreenContext>(model_, width_, height_, font_scale);
  mjv_defaultScene(&scene_);
  model_geom_capacity_ = ModelGeomCapacity(*model_);
  mjv_makeScene(model_, &scene_, model_geom_capacity_ + 256);
  mjv_defaultOption(&option_);
  mjv_defaultCamera(&camera_);
  camera_.type = mjCAMERA_USER;  // the renderer sets scene_.camera itself
  pixels_.resize(static_cast<size_t>(width_) * static_cast<size_t>(height_) * 3);
}

OffscreenRenderer::~OffscreenRenderer() { mjv_freeScene(&scene_); }

void OffscreenRenderer::ReserveScene(int overlay_geoms) {
  const int needed = model_geom_capacity_ + overlay_geoms;
  if (needed <= scene_.maxgeom) return;
  mjv_freeScene(&scene_);
  mjv_makeScene(model_, &scene_, std::max(needed, 2 * scene_.maxgeom));
}

void OffscreenRenderer::UpdateScene(const mjData& data, const CameraView& view, int overlay_geoms) {
  // mjv_updateScene takes a non-const mjData but only writes it to warn that the scene is full;
  // the scene is then grown and the update redone, and the warning undone.
  mjData* mutable_data = const_cast<mjData*>(&data);
  const mjWarningStat saved_warning = data.warning[mjWARN_VGEOMFULL];
  for (;;) {
    ReserveScene(overlay_geoms);  // may remake the scene, so the camera goes in after it
    // The camera goes in before the update: mjv_updateScene recentres infinite planes from
    // scene_.camera before it would update a non-user camera.
    scene_.camera[0] = GlCameraOf(view);
    scene_.camera[1] = scene_.camera[0];
    mjv_updateScene(model_, mutable_data, &option_, nullptr, &camera_, mjCAT_ALL, &scene_);
    if (scene_.ngeom + overlay_geoms < scene_.maxgeom) break;  // nothing was cut off
    model_geom_capacity_ = 2 * std::max(model_geom_capacity_, scene_.ngeom);
  }
  if (std::memcmp(&data.warning[mjWARN_VGEOMFULL], &saved_warning, sizeof(saved_warning)) != 0) {
    mutable_data->warning[mjWARN_VGEOMFULL] = saved_warning;
  }
}

Image OffscreenRenderer::Render(const mjData& data, const CameraView& view, const Overlay& overlay,
                                const RenderOptions& options) {
  ValidateCameraView(view);
  for (int i = 0; i < mjNGROUP; ++i) option_.geomgroup[i] = options.geom_groups[i] ? 1 : 0;
  const int overlay_geoms = OverlayGeomCount(overlay);
  UpdateScene(data, view, overlay_geoms);
  AppendOverlayGeoms(overlay, &scene_);
  scene_.flags[mjRND_SHADOW] = options.shadows ? 1 : 0;
  scene_.flags[mjRND_SKYBOX] = options.skybox ? 1 : 0;

  context_->MakeCurrent();
  const mjrRect viewport{0, 0, width_, height_};
  mjr_render(viewport, &scene_, &context_->mjr());
  DrawMarkerLabels(overlay, view, viewport, context_->mjr());
  DrawLegend(overlay.legend, viewport, context_->mjr());
  DrawCaption(overlay.caption, viewport, context_->mjr());
  mjr_readPixels(pixels_.data(), nullptr, viewport, &context_->mjr());

  // GL rows run bottom-up; Image rows run top-down.
  Image image;
  image.width = width_;
  image.height = height_;
  image.rgb.resize(pixels_.size());
  const size_t row_bytes = static_cast<size_t>(width_) * 3;
  for (int row = 0; row < height_; ++row) {
    std::memcpy(image.rgb.data() + static_cast<size_t>(row) * row_bytes,
                pixels_.data() + static_cast<size_t>(height_ - 1 - row) * row_bytes, row_bytes);
  }
  return image;
}

}  // namespace sws::sim
