// The renderer's cost at 1280x720: frames per second for drawing a frame and
// reading it back, and for drawing plus H.264 encoding through ffmpeg, beside
// a bare OSMesa clear plus readback measured in the same run (the floor any
// frame pays). Real time, not CPU time: ffmpeg works in another process.
// A one-minute recording at 30 frames/s renders faster than real time when
// render+encode exceeds 30 frames/s.
//
// The renderer's two savings can be switched off (argument `still`: the
// still background drawn once, 0 draws it every frame), and one variant
// switched on (`queued`: frames queued for the encoder's writer thread, so
// that the next frame is drawn while the last is converted and written; the
// default, 0, waits until each frame is in ffmpeg's pipe), so each one's
// worth is measured in the same run as the defaults. cpu_ms_per_frame adds
// the CPU time of every thread and of ffmpeg: on a loaded machine the
// frames per second measure the share of the cores the run got, while this
// stays what a frame costs (two idle cores give at most 2000 / it frames/s).
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <numbers>
#include <sys/resource.h>
#include <unistd.h>

#include "render/ffmpeg_encoder.h"
#include "render/frame_renderer.h"
#include "render/gl_renderer.h"
#include "render/mesh.h"
#include "render/recording.h"

namespace {

using namespace wiper::render;

constexpr int kWidth = 1280, kHeight = 720;

// Ten seconds of a puck flying parabolas between two arms on the thesis's
// sinusoid (9 deg, 1.1 pi rad/s), with a ghost and an impact every half period.
Recording ten_seconds() {
  Recording r;
  r.meta.frame_rate_hz = 30;
  r.meta.frames = 301;
  r.meta.end_time_s = 10;
  r.meta.ghost = "exact-planar";
  r.meta.geometry = {40 * std::numbers::pi / 180, 15 * std::numbers::pi / 180, 0.1, 0.6, 0.02, 0.03, 0.03, 0.01, 1.1, 0.8, -0.1};
  const double omega = 1.1 * std::numbers::pi, half_period = std::numbers::pi / omega, g = 2.539;
  for (int i = 0; i < r.meta.frames; ++i) {
    Frame f;
    f.index = i;
    f.t_s = i / 30.0;
    const double tau = std::fmod(f.t_s, half_period) - half_period / 2;  // a flight centred on its apex
    f.x_m = 0.1 * std::cos(omega * f.t_s);
    f.y_m = 0.35 - g * tau * tau / 2;
    f.spin_rad = 2 * f.t_s;
    f.arm[0] = 0.157 * std::sin(omega * f.t_s);
    f.arm[1] = 0.157 * std::sin(omega * f.t_s + std::numbers::pi);
    f.ghost_x_m = f.x_m + 0.01 * f.t_s;
    f.ghost_y_m = f.y_m;
    r.frames.push_back(f);
  }
  for (int k = 1; k * half_period < 10; ++k) {
    r.impacts.push_back({k, k * half_period, k % 2, 0.3});
    r.reference_flight_s.push_back(half_period);
  }
  return r;
}

// CPU seconds used so far by this process (all its threads) and by its
// finished children (ffmpeg): what a frame costs whatever else the machine runs.
double cpu_seconds() {
  double total = 0;
  for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage usage{};
    getrusage(who, &usage);
    for (const timeval& t : {usage.ru_utime, usage.ru_stime})
      total += static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6;
  }
  return total;
}

void BM_BareClearReadback(benchmark::State& state) {
  GlRenderer renderer({kWidth, kHeight, Antialiasing::kNone}, ModelSet{});
  Image image;
  for (auto _ : state) {
    renderer.clear_and_read(image);
    benchmark::DoNotOptimize(image.pixels.data());
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BareClearReadback)->Unit(benchmark::kMillisecond)->UseRealTime();

FrameRendererOptions renderer_options(Antialiasing antialiasing, bool still) {
  FrameRendererOptions options{kWidth, kHeight, "table", antialiasing, {}};
  options.cache_still_items = still;
  return options;
}

std::string label_of(Antialiasing antialiasing, bool still, bool queued) {
  return std::string(to_string(antialiasing)) + (still ? "" : ", no still background") +
         (queued ? ", frames queued" : "");
}

void BM_RenderReadback(benchmark::State& state) {
  const Recording recording = ten_seconds();
  const auto antialiasing = static_cast<Antialiasing>(state.range(0));
  const bool still = state.range(1) != 0;
  state.SetLabel(label_of(antialiasing, still, false));
  FrameRenderer renderer(recording, renderer_options(antialiasing, still));
  Image image;
  int frame = 0;
  for (auto _ : state) {
    renderer.render(frame, image);
    frame = (frame + 1) % recording.meta.frames;
    benchmark::DoNotOptimize(image.pixels.data());
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderReadback)
    ->Args({static_cast<int>(Antialiasing::kEdgeFilter), 1})
    ->Args({static_cast<int>(Antialiasing::kEdgeFilter), 0})
    ->Args({static_cast<int>(Antialiasing::kMultisample), 1})
    ->Args({static_cast<int>(Antialiasing::kNone), 1})
    ->ArgNames({"antialiasing", "still"})->Unit(benchmark::kMillisecond)->UseRealTime();

// One iteration: a whole 150-frame clip, from starting ffmpeg to its finished
// MP4, drawn and encoded as render_run_directory does.
void BM_RenderEncode(benchmark::State& state) {
  constexpr int kClipFrames = 150;
  const Recording recording = ten_seconds();
  const auto antialiasing = static_cast<Antialiasing>(state.range(0));
  const bool still = state.range(1) != 0, queued = state.range(2) != 0;
  state.SetLabel(label_of(antialiasing, still, queued));
  FrameRenderer renderer(recording, renderer_options(antialiasing, still));
  const auto video = std::filesystem::temp_directory_path() / ("wiper-render-bench-" + std::to_string(::getpid()) + ".mp4");
  Image image;
  const double cpu_start = cpu_seconds();
  for (auto _ : state) {
    FfmpegEncoder encoder({video, kWidth, kHeight, 30, "ffmpeg"});
    for (int frame = 0; frame < kClipFrames; ++frame) {
      renderer.render(frame, image);
      encoder.submit(image);
      if (!queued) encoder.drain();  // as render_run_directory does
    }
    encoder.finish();
  }
  const double frames = static_cast<double>(state.iterations() * kClipFrames);
  state.counters["cpu_ms_per_frame"] = 1e3 * (cpu_seconds() - cpu_start) / frames;
  std::filesystem::remove(video);
  state.counters["frames_per_s"] = benchmark::Counter(frames, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_RenderEncode)
    ->Args({static_cast<int>(Antialiasing::kEdgeFilter), 1, 0})
    ->Args({static_cast<int>(Antialiasing::kEdgeFilter), 1, 1})
    ->Args({static_cast<int>(Antialiasing::kEdgeFilter), 0, 0})
    ->Args({static_cast<int>(Antialiasing::kMultisample), 1, 0})
    ->ArgNames({"antialiasing", "still", "queued"})
    ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

}  // namespace
