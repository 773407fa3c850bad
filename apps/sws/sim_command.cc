// sws sim record: a robot's drive through a world; sws sim range-bearing: a synthetic range-bearing
// dataset (docs/range-bearing.md).
#include <cstdio>
#include <memory>

#include "apps/sws/commands.h"
#include "apps/sws/progress_bar.h"
#include "scenarios/record_run.h"
#include "sim/range_bearing/arena_dataset.h"

namespace sws::app {

void AddSimCommand(CLI::App& app) {
  CLI::App* sim = app.add_subcommand("sim", "Simulate robots in worlds");
  sim->require_subcommand(1);
  auto o = std::make_shared<scenarios::RecordOptions>();
  CLI::App* rec = sim->add_subcommand("record", "Drive a robot around a world with every sensor on; write a .swslog");
  rec->add_option("--world", o->world_file, "World spec YAML")->required();
  rec->add_option("--robot", o->robot, "trike, wheelchair, or a robot YAML")->required();
  rec->add_option("--route", o->route, "loop, or A:B between destination numbers or names")->capture_default_str();
  rec->add_option("--laps", o->laps, "Laps of the loop")->check(CLI::Range(1, 1000))->capture_default_str();
  rec->add_option("--overlap", o->overlap_m, "A loop: metres driven on past the start at the end, so the map closes the loop")
      ->check(CLI::Range(0.0, 10000.0))
      ->capture_default_str();
  rec->add_flag("--reverse", o->reverse, "Drive the loop clockwise (or the route backwards)");
  rec->add_option("--without", o->sensors_off, "Lidars or ToF cameras not to simulate, by name (e.g. tof_left,tof_right)")
      ->delimiter(',');
  rec->add_option("--world-seed", o->world_seed, "World seed: the layout of poles, buildings and walkers (default: the spec's seed)");
  rec->add_option("--seed", o->seed, "Run seed: sensor noise and the driver's wander (not the world: --world-seed)")->required();
  rec->add_option("--out", o->out, "Output log (.swslog); written only when complete")->required();
  rec->callback([o] {
    scenarios::RecordResult r;
    {
      ProgressBar bar("record", "m");
      r = scenarios::RecordRun(*o, [&](double done, double total) { bar.Update(done, total); });
    }
    std::printf("recorded %.0f s (%.0f m) of %s, world seed %llu, run seed %llu, in %.1f s -> %s\n", r.sim_s, r.distance_m,
                o->robot.c_str(), static_cast<unsigned long long>(r.world_seed), static_cast<unsigned long long>(o->seed), r.wall_s,
                o->out.string().c_str());
    std::printf("%s\n", r.ToJson().dump().c_str());
  });

  auto rb = std::make_shared<sim::ArenaDatasetSpec>();
  auto rb_out = std::make_shared<std::string>();
  CLI::App* arena = sim->add_subcommand(
      "range-bearing", "A synthetic indoor range-bearing dataset (15 landmarks in an 8 x 6 m arena, a robot whose odometry is "
                       "10-40 % off in turn rate, a 60 degree camera that reads ids, blackouts, other robots): the files of "
                       "`sws import range-bearing` and truth.yaml");
  arena->add_option("--seed", rb->seed, "Dataset seed: the landmarks and the robots' odometry errors")->required();
  arena->add_option("--robot", rb->robot, "Which robot drives (1..5): its drive, its odometry errors")->capture_default_str();
  arena->add_option("--duration", rb->duration_s, "Duration (s)")->capture_default_str();
  arena->add_option("--out", *rb_out, "Output folder: odometry.txt, observations.txt, landmarks.txt, groundtruth.txt, truth.yaml")
      ->required();
  arena->callback([rb, rb_out] {
    const sim::ArenaDataset d = sim::GenerateArenaDataset(*rb);
    sim::WriteArenaDataset(d, *rb_out);
    std::printf("range-bearing dataset seed %llu robot %d: %.0f s, %zu odometry rows, %zu sightings (%d of other robots; camera "
                "dark %.0f s), %zu landmarks; turn-rate scale %.3f, speed scale %.3f -> %s/\n",
                static_cast<unsigned long long>(rb->seed), rb->robot, rb->duration_s, d.odometry.size(), d.sightings.size(),
                d.other_robot_sightings, d.blackout_s, d.landmarks.size(), d.robot.odometry.w_scale, d.robot.odometry.v_scale,
                rb_out->c_str());
  });
}

}  // namespace sws::app
