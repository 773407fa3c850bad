// Draws the 2D part of an Overlay (marker labels, legend, caption) over an already rendered
// scene, in pixels of `viewport`, with MuJoCo's bitmap fonts. The GL context must be current.
// Text is printable ASCII only, as MuJoCo's fonts have no more: any other character (a UTF-8
// sequence counts as one) is drawn as '?'.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "sim/render/camera_view.h"
#include "sim/render/overlay.h"

namespace sws::sim {

// Each labelled marker's text, white on a dark box, beside the marker as seen from `view`:
// right of it, else left, above or below, whichever first stays inside the image and clear of
// earlier labels, the legend and the caption (overlapping only when none is clear). Markers
// whose centre is off the image get no label.
void DrawMarkerLabels(const Overlay& overlay, const CameraView& view, const mjrRect& viewport,
                      const mjrContext& con);

// The legend as a light box with a dark border in the top-right corner.
void DrawLegend(const Legend& legend, const mjrRect& viewport, const mjrContext& con);

// The caption, white on a dark box in the bottom-left corner (MuJoCo's mjr_overlay).
void DrawCaption(const std::string& caption, const mjrRect& viewport, const mjrContext& con);

}  // namespace sws::sim
