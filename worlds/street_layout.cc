#include "worlds/street_layout.h"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>

namespace sws::worlds {
namespace {

struct Interval {
  double lo, hi;
};

// Block intervals along one axis: street, block, street, ..., block, street from 0.
std::vector<Interval> BlockIntervals(const std::vector<double>& sizes, double street_width) {
  std::vector<Interval> out;
  double cursor = street_width;
  for (double s : sizes) {
    out.push_back({cursor, cursor + s});
    cursor += s + street_width;
  }
  return out;
}

std::vector<double> Sizes(int count, double uniform, const std::vector<double>& given) {
  return given.empty() ? std::vector<double>(count, uniform) : given;
}

// Piecewise-linear profile rising by grade[k] across each block's interior (property line to
// property line), level elsewhere.
PiecewiseLinear GradeProfile(const std::vector<Interval>& blocks, double sidewalk, const std::vector<double>& grades) {
  std::vector<double> pos, val;
  double level = 0.0;
  for (size_t k = 0; k < blocks.size(); ++k) {
    const double lo = blocks[k].lo + sidewalk, hi = blocks[k].hi - sidewalk;
    const double g = k < grades.size() ? grades[k] : 0.0;
    pos.push_back(lo);
    val.push_back(level);
    level += g * (hi - lo);
    pos.push_back(hi);
    val.push_back(level);
  }
  return PiecewiseLinear(pos, val);
}

std::string StreetName(const std::vector<std::string>& names, size_t i, const char* fallback) {
  return i < names.size() ? names[i] : fmt::format("{} {}", fallback, i + 1);
}

}  // namespace

void AddRampsFor(const Crossing& crossing, std::vector<Ramp>& ramps) {
  const Eigen::Vector2d d = (crossing.to_curb - crossing.from_curb).normalized();
  ramps.push_back(Ramp{crossing.from_curb, d});
  ramps.push_back(Ramp{crossing.to_curb, -d});
}

void LayOutStreets(World& world) {
  const WorldSpec& spec = world.spec;
  const GridSpec& g = spec.grid;
  const std::vector<Interval> cols = BlockIntervals(Sizes(g.blocks_x, g.block_width_m, g.block_widths_m), g.street_width_m);
  const std::vector<Interval> rows = BlockIntervals(Sizes(g.blocks_y, g.block_depth_m, g.block_depths_m), g.street_width_m);

  // Shift so the loop's blocks are centred on the map origin.
  const auto& fb = spec.loop.first_block;
  const auto& lb = spec.loop.last_block;
  const Eigen::Vector2d shift(-(cols[fb[0]].lo + cols[lb[0]].hi) / 2, -(rows[fb[1]].lo + rows[lb[1]].hi) / 2);
  auto shifted = [](std::vector<Interval> v, double s) {
    for (auto& i : v) i = {i.lo + s, i.hi + s};
    return v;
  };
  const std::vector<Interval> xs = shifted(cols, shift.x());
  const std::vector<Interval> ys = shifted(rows, shift.y());

  world.bounds = AlignedBox2d(Eigen::Vector2d(shift.x() - g.margin_m, shift.y() - g.margin_m),
                              Eigen::Vector2d(xs.back().hi + g.street_width_m + g.margin_m,
                                              ys.back().hi + g.street_width_m + g.margin_m));
  world.terrain = Terrain(spec.terrain.base_elevation_m,
                          GradeProfile(xs, g.sidewalk_width_m, spec.terrain.column_grades),
                          GradeProfile(ys, g.sidewalk_width_m, spec.terrain.row_grades));

  const Eigen::Vector2d inset(g.sidewalk_width_m, g.sidewalk_width_m);
  for (int j = 0; j < g.blocks_y; ++j) {
    for (int i = 0; i < g.blocks_x; ++i) {
      Block b;
      b.column = i;
      b.row = j;
      b.curb_box = AlignedBox2d(Eigen::Vector2d(xs[i].lo, ys[j].lo), Eigen::Vector2d(xs[i].hi, ys[j].hi));
      b.lot_box = AlignedBox2d(b.curb_box.min() + inset, b.curb_box.max() - inset);
      for (const auto& p : g.park_blocks) b.park = b.park || (p[0] == i && p[1] == j);
      world.blocks.push_back(b);
    }
  }

  const bool polygon_loop = !spec.loop.polygon_m.empty();
  for (size_t bi = 0; bi < world.blocks.size(); ++bi) {
    const Block& b = world.blocks[bi];
    const Eigen::Vector2d lo = b.curb_box.min(), hi = b.curb_box.max();
    const Eigen::Vector2d corners[4] = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
    const Eigen::Vector2d inward[4] = {{0, 1}, {-1, 0}, {0, -1}, {1, 0}};
    const std::string streets[4] = {StreetName(g.ew_street_names, b.row, "Avenue"),
                                     StreetName(g.ns_street_names, b.column + 1, "Street"),
                                     StreetName(g.ew_street_names, b.row + 1, "Avenue"),
                                     StreetName(g.ns_street_names, b.column, "Street")};
    const bool on_loop[4] = {b.row == fb[1], b.column == lb[0], b.row == lb[1], b.column == fb[0]};
    const bool in_region = b.column >= fb[0] && b.column <= lb[0] && b.row >= fb[1] && b.row <= lb[1];
    for (int s = 0; s < 4; ++s) {
      CurbSide side;
      side.block = static_cast<int>(bi);
      side.side = s;
      side.start = corners[s];
      side.end = corners[(s + 1) % 4];
      side.inward = inward[s];
      side.street = streets[s];
      side.on_loop = !polygon_loop && in_region && on_loop[s];
      world.curb_sides.push_back(side);
    }
  }

  if (polygon_loop) {
    for (const auto& v : spec.loop.polygon_m) world.loop.emplace_back(v[0], v[1]);
  } else {
    const double off = spec.loop.offset_from_curb_m;
    const Eigen::Vector2d lo(xs[fb[0]].lo + off, ys[fb[1]].lo + off);
    const Eigen::Vector2d hi(xs[lb[0]].hi - off, ys[lb[1]].hi - off);
    world.loop = {lo, {hi.x(), lo.y()}, hi, {lo.x(), hi.y()}};
    // Crossings where the loop's sides pass over the streets between its blocks.
    const double y_south = lo.y(), y_north = hi.y(), x_west = lo.x(), x_east = hi.x();
    for (int i = fb[0]; i < lb[0]; ++i) {
      const double x0 = xs[i].hi, x1 = xs[i + 1].lo;
      const std::string name = StreetName(g.ns_street_names, i + 1, "Street");
      world.crossings.push_back({{x0, y_south}, {x1, y_south}, name});
      world.crossings.push_back({{x1, y_north}, {x0, y_north}, name});
    }
    for (int j = fb[1]; j < lb[1]; ++j) {
      const double y0 = ys[j].hi, y1 = ys[j + 1].lo;
      const std::string name = StreetName(g.ew_street_names, j + 1, "Avenue");
      world.crossings.push_back({{x_east, y0}, {x_east, y1}, name});
      world.crossings.push_back({{x_west, y1}, {x_west, y0}, name});
    }
  }
  world.loop_length_m = 0.0;
  for (size_t k = 0; k < world.loop.size(); ++k) {
    world.loop_length_m += (world.loop[(k + 1) % world.loop.size()] - world.loop[k]).norm();
  }

  const std::vector<Crossing> ramp_crossings =
      spec.route.coverage == "all" ? GridCrosswalks(world) : world.crossings;
  for (const Crossing& c : ramp_crossings) AddRampsFor(c, world.ramps);
}

std::vector<Crossing> GridCrosswalks(const World& world) {
  const GridSpec& g = world.spec.grid;
  const double off = world.spec.loop.offset_from_curb_m;
  std::vector<Crossing> out;
  auto block = [&](int i, int j) -> const Block& { return world.blocks[j * g.blocks_x + i]; };
  for (int j = 0; j < g.blocks_y; ++j) {
    for (int i = 0; i < g.blocks_x; ++i) {
      const AlignedBox2d& a = block(i, j).curb_box;
      if (i + 1 < g.blocks_x) {  // across the street to the east, near both corners
        const AlignedBox2d& b = block(i + 1, j).curb_box;
        const std::string name = StreetName(g.ns_street_names, i + 1, "Street");
        out.push_back({{a.max().x(), a.min().y() + off}, {b.min().x(), a.min().y() + off}, name});
        out.push_back({{a.max().x(), a.max().y() - off}, {b.min().x(), a.max().y() - off}, name});
      }
      if (j + 1 < g.blocks_y) {  // across the street to the north
        const AlignedBox2d& b = block(i, j + 1).curb_box;
        const std::string name = StreetName(g.ew_street_names, j + 1, "Avenue");
        out.push_back({{a.min().x() + off, a.max().y()}, {a.min().x() + off, b.min().y()}, name});
        out.push_back({{a.max().x() - off, a.max().y()}, {a.max().x() - off, b.min().y()}, name});
      }
    }
  }
  return out;
}

}  // namespace sws::worlds
