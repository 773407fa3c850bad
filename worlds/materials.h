// The material palette of generated worlds: how a surface looks in renders and how much laser
// light it returns (the albedo that makes dark lamp posts drop lidar returns, as in the paper).
#pragma once

#include <array>
#include <string>
#include <vector>

namespace sws::worlds {

struct Material {
  std::string name;
  std::array<float, 4> rgba;
  float specular = 0.2f;
  float shininess = 0.2f;
  double lidar_albedo = 0.5;  // diffuse reflectance at 905 nm, 0..1
};

// Every material a world may use, in a fixed order.
const std::vector<Material>& MaterialPalette();
// The material of that name; aborts on an unknown name (a programming error).
const Material& FindMaterial(const std::string& name);

}  // namespace sws::worlds
