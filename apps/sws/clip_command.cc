// sws clip
#include <cstdio>
#include <memory>

#include "apps/sws/commands.h"
#include "apps/sws/progress_bar.h"
#include "sim/clip/log_clip.h"

namespace sws::app {

void AddClipCommand(CLI::App& app) {
  auto o = std::make_shared<sim::ClipOptions>();
  CLI::App* clip = app.add_subcommand("clip", "Render an MP4 clip of a logged run, off-screen (OSMesa + ffmpeg H.264)");
  clip->add_option("log", o->log, "The .swslog of the run")->required();
  clip->add_option("--out", o->out, "Output MP4")->required();
  clip->add_option("--camera", o->camera, "chase or top")->check(CLI::IsMember({"chase", "top"}))->capture_default_str();
  clip->add_option("--overlay", o->overlay, "none or lidar (hits drawn as markers)")
      ->check(CLI::IsMember({"none", "lidar"}))
      ->capture_default_str();
  clip->add_option("--width", o->width, "Frame width")->check(CLI::Range(64, 3840))->capture_default_str();
  clip->add_option("--height", o->height, "Frame height")->check(CLI::Range(64, 2160))->capture_default_str();
  clip->add_option("--fps", o->fps, "Video frame rate")->check(CLI::Range(1.0, 120.0))->capture_default_str();
  clip->add_option("--start", o->start_s, "Clip start (s from the log's start)")->check(CLI::NonNegativeNumber);
  clip->add_option("--duration", o->duration_s, "Clip length (s; default: to the end)")->check(CLI::NonNegativeNumber);
  clip->callback([o] {
    sim::ClipResult r;
    {
      ProgressBar bar("clip", "frames");
      r = sim::RenderClip(*o, [&](double done, double total) { bar.Update(done, total); });
    }
    std::printf("clip %s: %d frames, %.1f s of video, rendered at %.1f fps\n", o->out.string().c_str(), r.frames, r.video_s,
                r.render_fps);
    std::printf("{\"frames\":%d,\"video_s\":%.3f,\"wall_s\":%.3f,\"render_fps\":%.2f}\n", r.frames, r.video_s, r.wall_s, r.render_fps);
  });
}

}  // namespace sws::app
