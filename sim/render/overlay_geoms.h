// Turns the 3D part of an Overlay (markers, polylines) into extra mjvScene geoms, appended
// after the model's geoms by the renderer.
#pragma once

#include <mujoco/mujoco.h>

#include "sim/render/overlay.h"

namespace sws::sim {

// Number of scene geoms AppendOverlayGeoms adds: one per marker, one per polyline segment
// (a polyline of n >= 2 points adds n - 1; fewer points add nothing).
int OverlayGeomCount(const Overlay& overlay);

// Appends the overlay's geoms to `scene` (decor category, no label, lightly emissive so their
// colours read close to their rgba under any lighting). The scene must have room for
// OverlayGeomCount(overlay) more geoms (checked).
void AppendOverlayGeoms(const Overlay& overlay, mjvScene* scene);

}  // namespace sws::sim
