#include "worlds/ground.h"

#include "worlds/street_layout.h"

#include <fmt/format.h>

#include <algorithm>
#include <set>

namespace sws::worlds {
namespace {

constexpr double kSlabThickness = 1.0;
constexpr double kMarkingLift = 0.004;  // paint sits this far above its surface (m)

// Breakpoints of the ground cells along one axis: bounds, curb lines and property lines.
std::vector<double> Breakpoints(double lo, double hi, const std::vector<Block>& blocks, bool x_axis, double sidewalk) {
  std::set<double> s = {lo, hi};
  for (const Block& b : blocks) {
    const double a = x_axis ? b.curb_box.min().x() : b.curb_box.min().y();
    const double c = x_axis ? b.curb_box.max().x() : b.curb_box.max().y();
    s.insert({a, a + sidewalk, c - sidewalk, c});
  }
  return {s.begin(), s.end()};
}

struct Cell {
  double x0, x1, y0, y1;
  double raise;
  std::string material;
};

// A sloped slab whose top is the terrain (plus `raise`) over the rectangle; the terrain is planar
// over it because cells never straddle a knot.
SceneGeom Slab(const World& world, const Cell& c, int index) {
  const Eigen::Vector2d mid((c.x0 + c.x1) / 2, (c.y0 + c.y1) / 2);
  const Eigen::Vector2d grad = world.terrain.Gradient(mid);
  const double hx = (c.x1 - c.x0) / 2, hy = (c.y1 - c.y0) / 2;
  SceneGeom g = BoxUnderTopFace(fmt::format("ground_{:04d}", index),
                                {mid.x(), mid.y(), world.terrain.Elevation(mid) + c.raise},
                                {hx, 0, grad.x() * hx}, {0, hy, grad.y() * hy}, kSlabThickness, kGroupGround,
                                c.material);
  g.collides = true;
  return g;
}

void AddSlabs(World& world) {
  const double sw = world.spec.grid.sidewalk_width_m;
  const std::vector<double> xs = Breakpoints(world.bounds.min().x(), world.bounds.max().x(), world.blocks, true, sw);
  const std::vector<double> ys = Breakpoints(world.bounds.min().y(), world.bounds.max().y(), world.blocks, false, sw);
  const double curb = world.spec.grid.curb_height_m;
  int index = 0;
  for (size_t j = 0; j + 1 < ys.size(); ++j) {
    std::vector<Cell> row;
    for (size_t i = 0; i + 1 < xs.size(); ++i) {
      const Eigen::Vector2d mid((xs[i] + xs[i + 1]) / 2, (ys[j] + ys[j + 1]) / 2);
      Cell c{xs[i], xs[i + 1], ys[j], ys[j + 1], 0.0, "asphalt"};
      if (const auto b = world.BlockAt(mid)) {
        const Block& block = world.blocks[*b];
        c.raise = curb;
        c.material = block.lot_box.contains(mid) ? (block.park ? "grass" : "lot") : "sidewalk";
      }
      // Merge with the previous cell when both are the same surface on the same plane.
      if (!row.empty()) {
        Cell& last = row.back();
        const double slope_last = world.terrain.Gradient({(last.x0 + last.x1) / 2, mid.y()}).x();
        const double slope_here = world.terrain.Gradient(mid).x();
        if (last.x1 == c.x0 && last.material == c.material && last.raise == c.raise && slope_last == slope_here) {
          last.x1 = c.x1;
          continue;
        }
      }
      row.push_back(c);
    }
    for (const Cell& c : row) world.geoms.push_back(Slab(world, c, index++));
  }
}

void AddRamps(World& world) {
  const double curb = world.spec.grid.curb_height_m;
  for (size_t k = 0; k < world.ramps.size(); ++k) {
    const Ramp& r = world.ramps[k];
    const Eigen::Vector2d along(-r.outward.y(), r.outward.x());
    const Eigen::Vector2d inner = r.curb_center, outer = r.curb_center + r.outward * r.length_m;
    const Eigen::Vector3d inner3(inner.x(), inner.y(), world.terrain.Elevation(inner) + curb);
    const Eigen::Vector3d outer3(outer.x(), outer.y(), world.terrain.Elevation(outer));
    const Eigen::Vector3d u = (outer3 - inner3) / 2;
    const Eigen::Vector2d side = r.curb_center + along * r.half_width_m;
    const double dz_side = world.terrain.Elevation(side) - world.terrain.Elevation(r.curb_center);
    const Eigen::Vector3d v(along.x() * r.half_width_m, along.y() * r.half_width_m, dz_side);
    SceneGeom g = BoxUnderTopFace(fmt::format("ramp_{:04d}", k), (inner3 + outer3) / 2, u, v, 0.5, kGroupGround, "ramp");
    g.collides = true;
    world.geoms.push_back(g);
  }
}

// Two painted lines along each crosswalk.
void AddCrosswalkPaint(World& world, const std::vector<Crossing>& crossings) {
  int index = 0;
  for (const Crossing& c : crossings) {
    const Eigen::Vector2d d = c.to_curb - c.from_curb;
    const Eigen::Vector2d dir = d.normalized(), normal(-dir.y(), dir.x());
    for (double side : {-1.3, 1.3}) {
      const Eigen::Vector2d mid = (c.from_curb + c.to_curb) / 2 + normal * side;
      const Eigen::Vector2d grad = world.terrain.Gradient(mid);
      const Eigen::Vector3d u(dir.x() * d.norm() / 2, dir.y() * d.norm() / 2, grad.dot(dir) * d.norm() / 2);
      const Eigen::Vector3d v(normal.x() * 0.1, normal.y() * 0.1, grad.dot(normal) * 0.1);
      world.geoms.push_back(BoxUnderTopFace(fmt::format("crosswalk_{:04d}", index++),
                                            {mid.x(), mid.y(), world.terrain.Elevation(mid) + kMarkingLift}, u, v,
                                            0.01, kGroupMarking, "paint_white"));
    }
  }
}

// The paved path of a custom (polygon) loop, painted on the block surface.
void AddPolygonPath(World& world) {
  const double half_width = world.spec.loop.path_width_m / 2;
  for (size_t k = 0; k < world.loop.size(); ++k) {
    const Eigen::Vector2d a = world.loop[k], b = world.loop[(k + 1) % world.loop.size()];
    const Eigen::Vector2d dir = (b - a).normalized(), normal(-dir.y(), dir.x());
    const Eigen::Vector2d mid = (a + b) / 2;
    const double half_len = (b - a).norm() / 2 + half_width;  // overlap at the corners
    const Eigen::Vector2d grad = world.terrain.Gradient(mid);
    const Eigen::Vector3d u(dir.x() * half_len, dir.y() * half_len, grad.dot(dir) * half_len);
    const Eigen::Vector3d v(normal.x() * half_width, normal.y() * half_width, grad.dot(normal) * half_width);
    world.geoms.push_back(BoxUnderTopFace(fmt::format("path_{:04d}", k),
                                          {mid.x(), mid.y(), world.SurfaceElevation(mid) + kMarkingLift * (k + 1)},
                                          u, v, 0.01, kGroupMarking, "path"));
  }
}

}  // namespace

void BuildGround(World& world) {
  AddSlabs(world);
  AddRamps(world);
  AddCrosswalkPaint(world, world.spec.route.coverage == "all" ? GridCrosswalks(world) : world.crossings);
  if (!world.spec.loop.polygon_m.empty()) AddPolygonPath(world);
}

}  // namespace sws::worlds
