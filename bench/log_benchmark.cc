// Run-log (.swslog) write and read throughput: messages/s and MB/s of array payload, for the mix
// of a recorded run (a 40 Hz 1081-beam lidar, three 75 Hz 361-beam lidars, 100 Hz IMU and wheel
// ticks, 50 Hz ground truth, 20 Hz velocity commands, 4 Hz GPS) and for single streams. The
// counter `x_realtime` is simulated seconds written per wall-clock second; `s_per_30min` is the
// (projected, for sim_s < 1800) wall time to write a 30-minute run. Finish() (indexes, fsync, rename) is included.
// Run: build/bin/log_benchmark [--benchmark_filter=Run] (files go to $TMPDIR, deleted after)
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "stack/common/random.h"
#include "stack/io/swslog_reader.h"
#include "stack/io/swslog_writer.h"

namespace sws::io {
namespace {
namespace fs = std::filesystem;

fs::path BenchFile(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / "sws_log_benchmark";
  fs::create_directories(dir);
  return dir / (name + ".swslog");
}

msgs::LaserScan Scan(RandomStream& rng, const std::string& frame, int beams, bool intensities) {
  msgs::LaserScan s;
  s.frame_id = frame;
  s.angle_min_rad = -2.35619449;
  s.angle_increment_rad = 4.71238898 / (beams - 1);
  s.time_increment = Duration::Nanoseconds(17'361);
  s.range_min_m = 0.02;
  s.range_max_m = 30.0;
  s.ranges_m.resize(static_cast<size_t>(beams));
  for (float& r : s.ranges_m) r = rng.Bernoulli(0.15) ? msgs::LaserScan::kNoReturn : static_cast<float>(rng.Uniform(0.1, 30));
  if (intensities) {
    s.intensities.resize(s.ranges_m.size());
    for (float& v : s.intensities) v = static_cast<float>(rng.Uniform());
  }
  return s;
}

// One simulated second of the recorded-run mix, stamped from t0; messages in time order.
struct Second {
  std::vector<std::pair<std::string, LogMessage>> messages;
};

Second MakeSecond(bool intensities) {
  RandomStream rng(1, "log_benchmark");
  Second out;
  auto add = [&](const std::string& stream, LogMessage m) { out.messages.emplace_back(stream, std::move(m)); };
  for (int tick = 0; tick < 600; ++tick) {  // 600 Hz grid: every rate below divides it
    const Time t = Time::FromNanoseconds(int64_t{tick} * 1'000'000'000 / 600);
    auto at = [&](auto m) {
      m.stamp = t;
      return m;
    };
    if (tick % 15 == 0) add("lidar_front", at(Scan(rng, "lidar_front", 1081, intensities)));
    if (tick % 8 == 0) {
      add("lidar_left", at(Scan(rng, "lidar_left", 361, false)));
      add("lidar_right", at(Scan(rng, "lidar_right", 361, false)));
      add("lidar_rear", at(Scan(rng, "lidar_rear", 361, false)));
    }
    if (tick % 6 == 0) {
      msgs::Imu imu;
      imu.frame_id = "imu";
      imu.angular_velocity_radps = {rng.Normal(), rng.Normal(), rng.Normal()};
      imu.linear_acceleration_mps2 = {rng.Normal(), rng.Normal(), 9.81};
      add("imu", at(imu));
      add("wheel_ticks", at(msgs::WheelTicks{Time(), tick * 7, tick * 8, 16384}));
    }
    if (tick % 12 == 0) {
      msgs::PoseStamped p;
      p.parent_from_child = Rigid3d::FromRollPitchYaw({rng.Uniform(0, 500), rng.Uniform(0, 500), 0}, 0, 0, rng.Uniform(-3, 3));
      add("ground_truth", at(p));
    }
    if (tick % 30 == 0) add("cmd_vel", at(msgs::VelocityCommand{Time(), 1.0, 0.1}));
    if (tick % 150 == 0) add("gps", at(msgs::GpsFix{}));
  }
  return out;
}

void DeclareStreams(LogWriter& w) {
  w.AddStream("lidar_front", MessageType::kLaserScan, "lidar_front");
  w.AddStream("lidar_left", MessageType::kLaserScan, "lidar_left");
  w.AddStream("lidar_right", MessageType::kLaserScan, "lidar_right");
  w.AddStream("lidar_rear", MessageType::kLaserScan, "lidar_rear");
  w.AddStream("imu", MessageType::kImu, "imu");
  w.AddStream("wheel_ticks", MessageType::kWheelTicks, "base_link");
  w.AddStream("ground_truth", MessageType::kPoseStamped, "map", "base_link");
  w.AddStream("cmd_vel", MessageType::kVelocityCommand, "base_link");
  w.AddStream("gps", MessageType::kGpsFix, "gps");
}

LogMetadata BenchMetadata() {
  LogMetadata m;
  m.world = "bench";
  m.robot = "mix";
  m.created_by = "log_benchmark";
  return m;
}

// Writes `seconds` simulated seconds of the mix.
void WriteRun(const fs::path& file, const Second& second, int seconds, const LogWriterOptions& options,
              int64_t* messages, int64_t* payload) {
  LogWriter w(file, BenchMetadata(), options);
  DeclareStreams(w);
  for (int s = 0; s < seconds; ++s) {
    const Duration offset = Duration::Seconds(s);
    for (auto [stream, m] : second.messages) {
      std::visit([&](auto& msg) { msg.stamp += offset; }, m);
      w.Write(stream, m);
    }
  }
  *messages = w.message_count();
  *payload = w.payload_bytes();
  w.Finish();
}

// args: simulated seconds, page size, lidar_front intensities (0/1)
void BM_WriteRun(benchmark::State& state) {
  const int seconds = static_cast<int>(state.range(0));
  LogWriterOptions options;
  options.page_size = static_cast<int>(state.range(1));
  const Second second = MakeSecond(state.range(2) != 0);
  const fs::path file = BenchFile("write_run");
  int64_t messages = 0, payload = 0;
  for (auto _ : state) WriteRun(file, second, seconds, options, &messages, &payload);
  const double file_bytes = static_cast<double>(fs::file_size(file));
  state.SetItemsProcessed(state.iterations() * messages);
  state.SetBytesProcessed(state.iterations() * payload);
  state.counters["file_MB"] = file_bytes / 1e6;
  state.counters["file_MB_per_s"] =
      benchmark::Counter(file_bytes / 1e6 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["x_realtime"] =
      benchmark::Counter(static_cast<double>(seconds * state.iterations()), benchmark::Counter::kIsRate);
  // time / (iterations * sim_s / 1800): seconds of wall time per 30 simulated minutes.
  state.counters["s_per_30min"] = benchmark::Counter(static_cast<double>(state.iterations() * seconds) / 1800.0,
                                                       benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  fs::remove(file);
}
BENCHMARK(BM_WriteRun)
    ->ArgNames({"sim_s", "page", "intens"})
    ->Args({300, 65536, 0})
    ->Args({300, 16384, 0})
    ->Args({300, 4096, 0})
    ->Args({300, 65536, 1})
    ->Args({1800, 65536, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

// One stream of one message type, 20,000 messages.
template <class Make>
void WriteOneStream(benchmark::State& state, MessageType type, const std::string& frame, Make make) {
  const fs::path file = BenchFile("one_stream");
  constexpr int kMessages = 20'000;
  int64_t payload = 0;
  for (auto _ : state) {
    LogWriter w(file, BenchMetadata());
    w.AddStream("s", type, frame);
    auto m = make();
    for (int i = 0; i < kMessages; ++i) {
      m.stamp = Time::FromNanoseconds(int64_t{i} * 10'000'000);
      w.Write("s", m);
    }
    payload = w.payload_bytes();
    w.Finish();
  }
  state.SetItemsProcessed(state.iterations() * kMessages);
  state.SetBytesProcessed(state.iterations() * payload);
  fs::remove(file);
}

void BM_WriteScan1081(benchmark::State& state) {
  RandomStream rng(2, "scan");
  WriteOneStream(state, MessageType::kLaserScan, "lidar", [&] { return Scan(rng, "lidar", 1081, false); });
}
void BM_WriteScan361(benchmark::State& state) {
  RandomStream rng(3, "scan");
  WriteOneStream(state, MessageType::kLaserScan, "lidar", [&] { return Scan(rng, "lidar", 361, false); });
}
void BM_WriteImu(benchmark::State& state) {
  WriteOneStream(state, MessageType::kImu, "imu", [] {
    msgs::Imu m;
    m.frame_id = "imu";
    return m;
  });
}
BENCHMARK(BM_WriteScan1081)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WriteScan361)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WriteImu)->Unit(benchmark::kMillisecond)->UseRealTime();

// Reading back: all streams merged in time order (what replay does), 60 simulated seconds.
void BM_ReadRunMerged(benchmark::State& state) {
  const fs::path file = BenchFile("read_run");
  int64_t messages = 0, payload = 0;
  WriteRun(file, MakeSecond(false), 60, {}, &messages, &payload);
  for (auto _ : state) {
    LogReader log(file);
    LogCursor c = log.MergeAll();
    int64_t n = 0;
    while (std::optional<LogRecord> r = c.Next()) {
      benchmark::DoNotOptimize(r);
      ++n;
    }
    if (n != messages) state.SkipWithError("message count mismatch");
  }
  state.SetItemsProcessed(state.iterations() * messages);
  state.SetBytesProcessed(state.iterations() * payload);
  fs::remove(file);
}
BENCHMARK(BM_ReadRunMerged)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace sws::io

BENCHMARK_MAIN();
