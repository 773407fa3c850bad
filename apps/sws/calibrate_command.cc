// `sws calibrate`: a range-bearing robot's sensor and odometry description fitted from a log with
// ground truth (docs/range-bearing.md), for `sws import range-bearing --sensor` or `sws localize
// --sensor`.
#include <cstdio>
#include <memory>
#include <optional>

#include "apps/sws/commands.h"
#include "scenarios/range_bearing_calibration.h"
#include "stack/common/config.h"
#include "stack/io/output_files.h"

namespace sws::app {

void AddCalibrateCommand(CLI::App& app) {
  struct Options {
    scenarios::CalibrationOptions run;
    std::string out, sensor;
    double from_s = 0, to_s = 0;
  };
  auto o = std::make_shared<Options>();
  CLI::App* c = app.add_subcommand(
      "calibrate", "Fit a range-bearing robot's sensor noise, range limits, field of view and odometry errors from a log with "
                   "ground truth (sws import range-bearing --groundtruth)");
  c->add_option("log", o->run.log_file, "Range-bearing log (.swslog) with ground truth")->required();
  c->add_option("--out", o->out, "Output sensor description YAML (for --sensor of sws import range-bearing or sws localize)")
      ->required();
  c->add_option("--window", o->run.window_s, "Odometry windows (s): increments compared with the truth's")->capture_default_str();
  CLI::Option* from = c->add_option("--from", o->from_s, "Fit on the log from this time (s from its start)");
  CLI::Option* to = c->add_option("--to", o->to_s, "... up to this time (s from its start)");
  c->add_option("--sensor", o->sensor, "Description to start from (the mount's x and y are kept); the log's own when absent");
  c->callback([o, from, to] {
    if (from->count() > 0) o->run.from_s = o->from_s;
    if (to->count() > 0) o->run.to_s = o->to_s;
    if (!o->sensor.empty()) o->run.start = LoadConfigFile<localization::RangeBearingRobot>(o->sensor);
    const scenarios::CalibrationResult r = scenarios::CalibrateRangeBearing(o->run);
    io::WriteFileAtomically(o->out, ToYaml(JsonArchive::ToJson(r.robot), "Sensor and odometry description fitted by " + r.robot.source));
    const localization::RangeBearingRobot& b = r.robot;
    const auto& n = b.odometry.noise;
    std::printf("calibrated %s -> %s\n", o->run.log_file.c_str(), o->out.c_str());
    std::printf("  sensor: range sigma %.3f m, bearing sigma %.4f rad (%.2f deg), range %.2f .. %.2f m, field of view %.2f rad, "
                "mount yaw %.4f rad\n", b.sensor.range_sigma_m, b.sensor.bearing_sigma_rad, b.sensor.bearing_sigma_rad * 180 / M_PI,
                b.sensor.min_range_m, b.sensor.max_range_m, b.sensor.field_of_view_rad, b.sensor.mount_yaw_rad);
    std::printf("  odometry: speed scale %.4f, turn-rate scale %.4f, bias %.5f rad/s; noise a1..a4 %.3g %.3g %.3g %.3g per %.3f s\n",
                b.odometry.v_scale, b.odometry.w_scale, b.odometry.w_bias_radps, n.a1, n.a2, n.a3, n.a4, n.noise_period_s);
    std::printf("%s\n", r.report.dump().c_str());
  });
}

}  // namespace sws::app
