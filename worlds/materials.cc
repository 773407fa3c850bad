#include "worlds/materials.h"

#include "stack/common/error.h"

namespace sws::worlds {

const std::vector<Material>& MaterialPalette() {
  static const std::vector<Material> palette = {
      // ground
      {"asphalt", {0.23f, 0.24f, 0.26f, 1}, 0.05f, 0.1f, 0.12},
      {"sidewalk", {0.72f, 0.71f, 0.68f, 1}, 0.1f, 0.1f, 0.45},
      {"lot", {0.52f, 0.50f, 0.46f, 1}, 0.05f, 0.1f, 0.35},
      {"grass", {0.33f, 0.52f, 0.27f, 1}, 0.02f, 0.1f, 0.40},
      {"ramp", {0.80f, 0.74f, 0.55f, 1}, 0.1f, 0.1f, 0.45},
      {"path", {0.78f, 0.72f, 0.60f, 1}, 0.05f, 0.1f, 0.45},
      {"paint_white", {0.95f, 0.95f, 0.92f, 1}, 0.2f, 0.2f, 0.8},
      {"tree_pit", {0.36f, 0.26f, 0.18f, 1}, 0.0f, 0.1f, 0.2},
      // landmarks, named by surface class
      {"bark", {0.40f, 0.29f, 0.20f, 1}, 0.05f, 0.1f, 0.30},
      {"painted_metal", {0.30f, 0.36f, 0.42f, 1}, 0.5f, 0.5f, 0.45},
      {"dark_metal", {0.08f, 0.08f, 0.09f, 1}, 0.6f, 0.6f, 0.04},
      {"galvanized", {0.66f, 0.68f, 0.70f, 1}, 0.6f, 0.5f, 0.60},
      {"sign_face", {0.10f, 0.45f, 0.20f, 1}, 0.4f, 0.4f, 0.90},
      {"red_paint", {0.78f, 0.12f, 0.10f, 1}, 0.4f, 0.4f, 0.35},
      {"canopy", {0.20f, 0.45f, 0.18f, 0.85f}, 0.0f, 0.1f, 0.35},
      // structure
      {"brick", {0.62f, 0.33f, 0.25f, 1}, 0.05f, 0.1f, 0.35},
      {"stone", {0.78f, 0.74f, 0.64f, 1}, 0.05f, 0.1f, 0.50},
      {"stucco", {0.86f, 0.82f, 0.72f, 1}, 0.05f, 0.1f, 0.60},
      {"glass", {0.45f, 0.62f, 0.72f, 0.45f}, 0.9f, 0.9f, 0.05},
      {"mullion", {0.20f, 0.21f, 0.23f, 1}, 0.5f, 0.5f, 0.30},
      {"fence_post", {0.60f, 0.62f, 0.62f, 1}, 0.5f, 0.5f, 0.50},
      {"fence_mesh", {0.60f, 0.62f, 0.62f, 0.25f}, 0.3f, 0.3f, 0.05},
      {"wood", {0.55f, 0.40f, 0.24f, 1}, 0.1f, 0.1f, 0.40},
      {"bike_frame", {0.10f, 0.30f, 0.75f, 1}, 0.6f, 0.6f, 0.40},
      {"rubber", {0.05f, 0.05f, 0.05f, 1}, 0.1f, 0.1f, 0.05},
      {"bag", {0.85f, 0.75f, 0.10f, 1}, 0.1f, 0.1f, 0.60},
      // people
      {"skin", {0.85f, 0.67f, 0.52f, 1}, 0.1f, 0.2f, 0.45},
      {"cloth_red", {0.70f, 0.15f, 0.15f, 1}, 0.05f, 0.1f, 0.35},
      {"cloth_blue", {0.15f, 0.25f, 0.60f, 1}, 0.05f, 0.1f, 0.30},
      {"cloth_dark", {0.12f, 0.12f, 0.14f, 1}, 0.05f, 0.1f, 0.10},
      {"cloth_green", {0.20f, 0.45f, 0.25f, 1}, 0.05f, 0.1f, 0.30},
      {"cloth_tan", {0.70f, 0.60f, 0.42f, 1}, 0.05f, 0.1f, 0.45},
  };
  return palette;
}

const Material& FindMaterial(const std::string& name) {
  for (const Material& m : MaterialPalette()) {
    if (m.name == name) return m;
  }
  SWS_CHECK(false, "unknown material " + name);
  __builtin_unreachable();
}

}  // namespace sws::worlds
