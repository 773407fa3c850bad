#include "sim/render/overlay_2d.h"

#include <GL/gl.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace sws::sim {
namespace {

constexpr int kMarginPx = 8;        // legend distance from the image edges
constexpr int kPaddingPx = 8;       // legend inner padding
constexpr int kRowGapPx = 6;        // legend space between rows
constexpr int kSwatchGapPx = 8;     // legend space between swatch and text
constexpr int kLabelPaddingPx = 3;  // label box padding
constexpr int kLabelOffsetPx = 4;   // label distance from the marker's edge

// Printable ASCII kept, '\n' kept when `keep_newlines`; any other character becomes one '?'
// (UTF-8 continuation bytes are dropped so a multi-byte character gives a single '?').
std::string Printable(const std::string& text, bool keep_newlines) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if ((byte >= 32 && byte <= 126) || (keep_newlines && c == '\n')) {
      out += c;
    } else if (byte < 0x80 || byte >= 0xC0) {  // not a UTF-8 continuation byte
      out += '?';
    }
  }
  return out;
}

// Width of a character in pixels; MuJoCo's table covers codes 0..126.
int CharWidthPx(char c, const mjrContext& con) {
  return con.charWidth[std::min(static_cast<unsigned char>(c), static_cast<unsigned char>(126))];
}

int TextWidthPx(const std::string& text, const mjrContext& con) {
  int width = 0;
  for (const char c : text) width += CharWidthPx(c, con);
  return width;
}

// A filled rectangle in viewport pixels (origin bottom-left), blended by alpha.
void FillRect(const mjrRect& viewport, int left, int bottom, int width, int height, float r,
              float g, float b, float a) {
  mjr_rectangle(mjrRect{viewport.left + left, viewport.bottom + bottom, width, height}, r, g, b, a);
}

// Text whose character cells start at (left, bottom) in viewport pixels (origin bottom-left).
// mjr_text takes coordinates relative to the current GL viewport, so set that to ours first.
void DrawText(const mjrRect& viewport, const std::string& text, int left, int bottom, float r,
              float g, float b, const mjrContext& con) {
  glViewport(viewport.left, viewport.bottom, viewport.width, viewport.height);
  const float x = (static_cast<float>(left) + 0.25f) / static_cast<float>(viewport.width);
  const float y = (static_cast<float>(bottom) + 0.25f) / static_cast<float>(viewport.height);
  mjr_text(mjFONT_NORMAL, text.c_str(), &con, x, y, r, g, b);
}

// A box in viewport pixels, origin bottom-left.
struct PixelRect {
  int left = 0;
  int bottom = 0;
  int width = 0;
  int height = 0;
  bool Overlaps(const PixelRect& o) const {
    return left < o.left + o.width && o.left < left + width && bottom < o.bottom + o.height &&
           o.bottom < bottom + height;
  }
  bool Inside(const mjrRect& viewport) const {
    return left >= 0 && bottom >= 0 && left + width <= viewport.width &&
           bottom + height <= viewport.height;
  }
};

// Legend layout: where the box goes and its row metrics.
struct LegendLayout {
  PixelRect box;
  std::string title;
  int char_h = 0;
  int swatch = 0;
};

LegendLayout LayOutLegend(const Legend& legend, const mjrRect& viewport, const mjrContext& con) {
  LegendLayout layout;
  if (legend.title.empty() && legend.entries.empty()) return layout;
  layout.char_h = con.charHeight;
  layout.swatch = con.charHeight;
  layout.title = Printable(legend.title, /*keep_newlines=*/false);
  int content_w = TextWidthPx(layout.title, con);
  for (const auto& [text, rgba] : legend.entries) {
    content_w = std::max(content_w,
                         layout.swatch + kSwatchGapPx + TextWidthPx(Printable(text, false), con));
  }
  const int rows = static_cast<int>(legend.entries.size()) + (layout.title.empty() ? 0 : 1);
  layout.box.width = content_w + 2 * kPaddingPx;
  layout.box.height = rows * layout.char_h + (rows - 1) * kRowGapPx + 2 * kPaddingPx;
  layout.box.left = viewport.width - kMarginPx - layout.box.width;
  layout.box.bottom = viewport.height - kMarginPx - layout.box.height;
  return layout;
}

// The box mjr_overlay draws for `caption` at the bottom left (its layout in MuJoCo 2.2.2).
PixelRect CaptionRect(const std::string& caption, const mjrContext& con) {
  if (caption.empty()) return {};
  constexpr int kPad = 5;
  int lines = 1, line_w = 0, max_w = 0;
  for (const char c : Printable(caption, /*keep_newlines=*/true)) {
    if (c == '\n') {
      ++lines;
      line_w = 0;
    } else {
      line_w += CharWidthPx(c, con);
      max_w = std::max(max_w, line_w);
    }
  }
  const int height = kPad + lines * con.charHeight + (lines - 1) * kPad;
  return PixelRect{kPad, kPad, kPad + max_w + 8, height};
}

}  // namespace

void DrawMarkerLabels(const Overlay& overlay, const CameraView& view, const mjrRect& viewport,
                      const mjrContext& con) {
  const CameraFrame frame = CameraFrameOf(view);
  std::vector<PixelRect> taken;
  const LegendLayout legend = LayOutLegend(overlay.legend, viewport, con);
  if (legend.box.width > 0) taken.push_back(legend.box);
  const PixelRect caption = CaptionRect(overlay.caption, con);
  if (caption.width > 0) taken.push_back(caption);

  for (const Marker& marker : overlay.markers) {
    if (marker.label.empty()) continue;
    const auto center = ProjectToPixel(view, viewport.width, viewport.height, marker.position);
    if (!center || center->x() < 0 || center->y() < 0 || center->x() >= viewport.width ||
        center->y() >= viewport.height) {
      continue;
    }
    const auto edge = ProjectToPixel(view, viewport.width, viewport.height,
                                     marker.position + marker.radius_m * frame.right);
    const int radius_px = edge ? static_cast<int>(std::lround((*edge - *center).norm())) : 0;

    const std::string text = Printable(marker.label, /*keep_newlines=*/false);
    const int box_w = TextWidthPx(text, con) + 2 * kLabelPaddingPx;
    const int box_h = con.charHeight + 2 * kLabelPaddingPx;
    const int cx = static_cast<int>(std::lround(center->x()));
    const int cy = viewport.height - static_cast<int>(std::lround(center->y()));  // GL rows
    const int gap = radius_px + kLabelOffsetPx;
    // Right, left, above, below the marker: the first inside the image and clear of earlier
    // labels, the legend and the caption; failing that, the first inside the image.
    const PixelRect candidates[] = {
        {cx + gap, cy - box_h / 2, box_w, box_h},
        {cx - gap - box_w, cy - box_h / 2, box_w, box_h},
        {cx - box_w / 2, cy + gap, box_w, box_h},
        {cx - box_w / 2, cy - gap - box_h, box_w, box_h},
    };
    const PixelRect* chosen = nullptr;
    for (const PixelRect& candidate : candidates) {
      if (!candidate.Inside(viewport)) continue;
      const bool clear = std::none_of(taken.begin(), taken.end(),
                                      [&](const PixelRect& t) { return t.Overlaps(candidate); });
      if (clear) {
        chosen = &candidate;
        break;
      }
      if (chosen == nullptr) chosen = &candidate;  // fallback, unless a clear one follows
    }
    PixelRect box = chosen != nullptr ? *chosen : candidates[0];
    if (chosen == nullptr) {  // none fits inside (label wider than the image): clamp
      box.left = std::clamp(box.left, 0, std::max(0, viewport.width - box_w));
      box.bottom = std::clamp(box.bottom, 0, std::max(0, viewport.height - box_h));
    }
    taken.push_back(box);
    FillRect(viewport, box.left, box.bottom, box.width, box.height, 0.0f, 0.0f, 0.0f, 0.6f);
    DrawText(viewport, text, box.left + kLabelPaddingPx, box.bottom + kLabelPaddingPx, 1.0f, 1.0f,
             1.0f, con);
  }
}

void DrawLegend(const Legend& legend, const mjrRect& viewport, const mjrContext& con) {
  const LegendLayout layout = LayOutLegend(legend, viewport, con);
  if (layout.box.width == 0) return;
  const PixelRect& box = layout.box;
  FillRect(viewport, box.left - 1, box.bottom - 1, box.width + 2, box.height + 2, 0.15f, 0.15f,
           0.15f, 0.9f);
  FillRect(viewport, box.left, box.bottom, box.width, box.height, 1.0f, 1.0f, 1.0f, 0.88f);

  const int x = box.left + kPaddingPx;
  int row_bottom = box.bottom + box.height - kPaddingPx - layout.char_h;
  if (!layout.title.empty()) {
    DrawText(viewport, layout.title, x, row_bottom, 0.05f, 0.05f, 0.05f, con);
    row_bottom -= layout.char_h + kRowGapPx;
  }
  for (const auto& [text, rgba] : legend.entries) {
    FillRect(viewport, x, row_bottom, layout.swatch, layout.swatch, 0.15f, 0.15f, 0.15f, 1.0f);
    FillRect(viewport, x + 1, row_bottom + 1, layout.swatch - 2, layout.swatch - 2, rgba[0],
             rgba[1], rgba[2], 1.0f);
    DrawText(viewport, Printable(text, false), x + layout.swatch + kSwatchGapPx, row_bottom, 0.1f,
             0.1f, 0.1f, con);
    row_bottom -= layout.char_h + kRowGapPx;
  }
}

void DrawCaption(const std::string& caption, const mjrRect& viewport, const mjrContext& con) {
  if (caption.empty()) return;
  std::string text = Printable(caption, /*keep_newlines=*/true);
  if (text.size() >= static_cast<size_t>(mjMAXOVERLAY)) text.resize(mjMAXOVERLAY - 1);
  mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport, text.c_str(), nullptr, &con);
}

}  // namespace sws::sim
