// Frames per second of the offscreen renderer (OSMesa, llvmpipe) at 1280x720:
// the blocking encounter (2 aircraft) and a synthetic 1,000-aircraft recording,
// drawing and reading the pixels back as a video frame needs. Arg: supersampling
// scale (2: 2x2, what sidestep render uses; 1: none).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "app/keep_freed_memory.h"
#include "core/recording.h"
#include "core/scenario_io.h"
#include "render/offscreen/osmesa_context.h"
#include "render/frame_target.h"
#include "render/image_io.h"
#include "render/renderer.h"

namespace {

using namespace sidestep;

// n aircraft crossing a square, 300 frames of 0.1 s, modes cycling.
RecordedRun synthetic(Scenario& s, std::size_t n) {
  s = default_scenario();
  const double side = 30.0 * std::sqrt(static_cast<double>(n));
  RecordedRun out;
  Recording& r = out.recording;
  r.aircraft = n;
  r.pair_begin.push_back(0);
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2.399963 * static_cast<double>(i);  // golden angle spiral
    const double rad = 0.5 * side * std::sqrt((static_cast<double>(i) + 0.5) / static_cast<double>(n));
    AircraftDef d;
    d.name = std::to_string(i + 1);
    d.start = {rad * std::cos(a), rad * std::sin(a)};
    d.target = {-d.start[0], -d.start[1] + 1.0};
    s.aircraft.push_back(d);
  }
  for (int f = 0; f < 300; ++f) {
    r.time.push_back(0.1 * f);
    for (std::size_t i = 0; i < n; ++i) {
      const AircraftDef& d = s.aircraft[i];
      const double t = f / 299.0;
      const double h = std::atan2(d.target[1] - d.start[1], d.target[0] - d.start[0]);
      r.x.push_back(static_cast<float>(d.start[0] + t * (d.target[0] - d.start[0])));
      r.y.push_back(static_cast<float>(d.start[1] + t * (d.target[1] - d.start[1])));
      for (auto* v : {&r.heading, &r.desired, &r.nominal, &r.safe}) v->push_back(static_cast<float>(h));
      r.opinion.push_back(static_cast<float>(std::sin(0.05 * f + static_cast<double>(i))));
      r.mode.push_back(static_cast<Mode>((i + static_cast<std::size_t>(f) / 50) % 3));
    }
    r.pair_begin.push_back(0);
  }
  return out;
}

Scenario blocking() {
  const auto load = load_scenario_file(SIDESTEP_SCENARIOS "/blocking.toml");
  if (!load.ok()) throw std::runtime_error(load.error);
  return load.scenario;
}

void render_frames(benchmark::State& bench, const Scenario& s, const Recording& rec) {
  app::keep_freed_memory_mapped();  // as sidestep and the editor do
  constexpr int kW = 1280, kH = 720;
  std::string err;
  auto ctx = offscreen::OsmesaContext::create(kW, kH, err);
  if (!ctx) return bench.SkipWithError(err.c_str());
  const auto font = render::read_default_font(err);
  auto r = render::Renderer::create(ctx->get_proc(), font, err);
  if (!r) return bench.SkipWithError(err.c_str());
  render::FrameTarget target(r->gl(), kW, kH, static_cast<int>(bench.range(0)));  // scale
  target.bind();
  render::FrameInput in;
  in.scenario = &s;
  in.run = &rec;
  in.label = "benchmark";
  in.options.selected = 0;
  const render::Viewport vp{0, 0, kW, kH};
  const render::Camera cam = render::fit_run(s, &rec, r->scene_viewport(vp, in.options));
  std::vector<std::uint8_t> pixels;
  std::size_t k = 0;
  for (auto _ : bench) {
    in.time = rec.time[k++ % rec.frames()];
    r->begin_frame(kW, kH, target.scale());
    r->draw(in, vp, cam);
    target.read_rgba(pixels);
    benchmark::DoNotOptimize(pixels.data());
  }
  // SIDESTEP_BENCH_PNG=DIR: keep the last frame, to look at.
  if (const char* dir = std::getenv("SIDESTEP_BENCH_PNG"); dir && *dir) {
    const auto bytes = render::encode_png({kW, kH, pixels});
    const std::string name = std::to_string(s.aircraft.size()) + "_aircraft_scale" +
                             std::to_string(bench.range(0));
    if (std::FILE* f = std::fopen((std::string(dir) + "/" + name + ".png").c_str(), "wb")) {
      std::fwrite(bytes.data(), 1, bytes.size(), f);
      std::fclose(f);
    }
  }
  bench.counters["fps"] = benchmark::Counter(static_cast<double>(bench.iterations()),
                                             benchmark::Counter::kIsRate);
}

void BM_RenderBlocking(benchmark::State& bench) {
  const Scenario s = blocking();
  const RecordedRun run = record_run(s, 1.0 / 30.0);
  render_frames(bench, s, run.recording);
}

void BM_RenderMany(benchmark::State& bench) {
  Scenario s;
  const RecordedRun run = synthetic(s, static_cast<std::size_t>(bench.range(1)));
  render_frames(bench, s, run.recording);
}

}  // namespace

BENCHMARK(BM_RenderBlocking)->Arg(2)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderMany)
    ->Args({2, 1000})
    ->Args({1, 1000})
    ->Args({1, 10000})
    ->ArgNames({"scale", "aircraft"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
