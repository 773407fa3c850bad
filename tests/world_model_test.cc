// Generated worlds as MuJoCo sees them: they load and step without a warning, every pole can be
// seen from the sidewalk, and the terrain's grades are the spec's.
#include <gtest/gtest.h>

#include <filesystem>

#include "sim/model/model_loader.h"
#include "worlds/mjcf_writer.h"
#include "worlds/world_files.h"
#include "worlds/world_generator.h"

namespace sws {
namespace {

using worlds::World;

World Generate(const std::string& name) { return worlds::LoadAndGenerateWorld(worlds::WorldSpecPath(name)); }

// First geom hit by a ray among the given groups, with its distance; -1 when nothing is hit.
std::pair<int, double> Ray(const mjModel* m, mjData* d, const Eigen::Vector3d& from, const Eigen::Vector3d& dir,
                           std::array<mjtByte, mjNGROUP> groups) {
  mjtNum pnt[3] = {from.x(), from.y(), from.z()};
  mjtNum vec[3] = {dir.x(), dir.y(), dir.z()};
  int geom = -1;
  const double dist = mj_ray(m, d, pnt, vec, groups.data(), 1, -1, &geom);
  return {geom, dist};
}

}  // namespace

TEST(WorldModel, EveryShippedWorldLoadsAndStepsWithoutWarnings) {
  for (const auto& entry : std::filesystem::directory_iterator(std::string(SWS_SOURCE_DIR) + "/worlds")) {
    if (entry.path().extension() != ".yaml") continue;
    SCOPED_TRACE(entry.path().string());
    const auto spec = worlds::LoadWorldSpec(entry.path());
    const World w = worlds::GenerateWorld(spec, spec.seed);
    sim::LoadedModel loaded = sim::LoadModelFromString(worlds::WorldToMjcf(w), spec.name + ".xml");
    EXPECT_TRUE(loaded.warnings.empty()) << loaded.warnings.front();
    EXPECT_EQ(loaded.model->ngeom, worlds::GeomCount(w));
    EXPECT_EQ(loaded.model->nmocap, static_cast<int>(w.pedestrians.size()));
    sim::DataPtr data(mj_makeData(loaded.model.get()));
    sim::WarningCapture capture;
    for (int i = 0; i < 50; ++i) mj_step(loaded.model.get(), data.get());
    EXPECT_TRUE(capture.Take().empty());
    for (int i = 0; i < mjNWARNING; ++i) EXPECT_EQ(data->warning[i].number, 0) << "warning " << i;
  }
}

TEST(WorldModel, EveryPoleIsInLineOfSightFromTheSidewalkWithin8m) {
  for (const char* name : {"lehigh_loop", "second_block", "gps_triangle", "tiny"}) {
    SCOPED_TRACE(name);
    const World w = Generate(name);
    sim::LoadedModel loaded = sim::LoadModelFromString(worlds::WorldToMjcf(w));
    const mjModel* m = loaded.model.get();
    sim::DataPtr d(mj_makeData(m));
    mj_forward(m, d.get());
    // Ground, landmarks, structure: what hides a pole from a sensor on the sidewalk (people move).
    const std::array<mjtByte, mjNGROUP> groups = {1, 1, 1, 0, 0, 0};
    for (const worlds::Pole& p : w.poles) {
      const std::string prefix = "pole_" + std::string(4 - std::min<size_t>(4, std::to_string(p.id).size()), '0') + std::to_string(p.id);
      const Eigen::Vector3d target(p.position.x(), p.position.y(), p.base_elevation_m + std::min(0.5, p.height_m / 2));
      bool seen = false;
      for (double s = 0; s < w.loop_length_m && !seen; s += 0.5) {
        const Eigen::Vector2d xy = w.LoopPoint(s);
        if ((xy - p.position).norm() > 8.0) continue;
        const Eigen::Vector3d eye(xy.x(), xy.y(), w.SurfaceElevation(xy) + 0.9);
        const auto [geom, dist] = Ray(m, d.get(), eye, (target - eye).normalized(), groups);
        if (geom < 0) continue;
        const char* geom_name = mj_id2name(m, mjOBJ_GEOM, geom);
        seen = geom_name && std::string(geom_name).rfind(prefix, 0) == 0;
      }
      EXPECT_TRUE(seen) << "pole " << p.id << " (" << worlds::PoleTypeName(p.type) << ") is hidden from the loop";
    }
  }
}

TEST(WorldModel, MeasuredGradesMatchTheSpecWithinHalfAPercent) {
  for (const char* name : {"lehigh_loop", "second_block", "city"}) {
    SCOPED_TRACE(name);
    const World w = Generate(name);
    sim::LoadedModel loaded = sim::LoadModelFromString(worlds::WorldToMjcf(w));
    const mjModel* m = loaded.model.get();
    sim::DataPtr d(mj_makeData(m));
    mj_forward(m, d.get());
    const std::array<mjtByte, mjNGROUP> ground = {1, 0, 0, 0, 0, 0};
    int checked = 0;
    for (const worlds::Block& b : w.blocks) {
      const double grade = b.row < static_cast<int>(w.spec.terrain.row_grades.size()) ? w.spec.terrain.row_grades[b.row] : 0.0;
      // Along the block's west sidewalk, between its property lines, where the spec's grade holds.
      const double x = b.curb_box.min().x() + w.spec.grid.sidewalk_width_m / 2;
      const double y0 = b.lot_box.min().y() + 1.0, y1 = b.lot_box.max().y() - 1.0;
      double sy = 0, sz = 0, syy = 0, syz = 0;
      const int n = 40;
      for (int k = 0; k < n; ++k) {
        const double y = y0 + (y1 - y0) * k / (n - 1);
        const auto [geom, dist] = Ray(m, d.get(), {x, y, 1000.0}, {0, 0, -1}, ground);
        ASSERT_GE(geom, 0);
        const double z = 1000.0 - dist;
        sy += y, sz += z, syy += y * y, syz += y * z;
      }
      const double slope = (n * syz - sy * sz) / (n * syy - sy * sy);
      EXPECT_NEAR(slope, grade, 0.005) << "block " << b.column << "," << b.row;
      ++checked;
    }
    EXPECT_GT(checked, 0);
  }
}

}  // namespace sws
