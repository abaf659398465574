// fxr_bench_raster: Google Benchmark over the fixed corpus (corpus.hpp), Gouraud/flat + D16 +
// RGB565 native, depth test LESS, 320x240.
//
//   FullFrame/Gouraud, FullFrame/Flat   clear the frame, draw every triangle
//   Banded/Gouraud/<rows>               the same band by band (each band cleared and every
//                                       triangle set up again per band), 16 and 60 rows
//   SetupOnly                           the corpus moved below the frame: full setup, no pixel
//   Clear                               clearing colour and depth alone (to subtract)
//
// items_per_second counts triangles; covered_px / written_px are per frame (covered pixel
// centres scanned, and those that passed the depth test); px_per_second is covered pixels.
#include <benchmark/benchmark.h>

#include "corpus.hpp"

namespace {

using fxr_bench::BandBuffers;

void report(benchmark::State& state, const fxr::RasterStats& stats, uint32_t triangles) {
  const auto frames = static_cast<double>(state.iterations());
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * triangles);
  state.counters["covered_px"] = static_cast<double>(stats.fragments) / frames;
  state.counters["written_px"] = static_cast<double>(stats.written) / frames;
  state.counters["px_per_second"] =
      benchmark::Counter(static_cast<double>(stats.fragments), benchmark::Counter::kIsRate);
}

void render(benchmark::State& state, const fxr_bench::Corpus& corpus, int32_t band_rows,
            fxr::ShadeModel shade) {
  BandBuffers buffers(band_rows);
  fxr::RasterStats stats;
  for (auto _ : state) {
    fxr_bench::render_frame(corpus, buffers, shade, &stats);
    benchmark::DoNotOptimize(buffers.colour.data());
    benchmark::ClobberMemory();
  }
  report(state, stats, corpus.triangles());
}

void BM_FullFrame_Gouraud(benchmark::State& state) {
  render(state, fxr_bench::corpus(), fxr_bench::kFrameHeight, fxr::ShadeModel::kGouraud);
}
BENCHMARK(BM_FullFrame_Gouraud)->Unit(benchmark::kMicrosecond);

void BM_FullFrame_Flat(benchmark::State& state) {
  render(state, fxr_bench::corpus(), fxr_bench::kFrameHeight, fxr::ShadeModel::kFlat);
}
BENCHMARK(BM_FullFrame_Flat)->Unit(benchmark::kMicrosecond);

void BM_Banded_Gouraud(benchmark::State& state) {
  render(state, fxr_bench::corpus(), static_cast<int32_t>(state.range(0)),
         fxr::ShadeModel::kGouraud);
}
BENCHMARK(BM_Banded_Gouraud)->ArgName("rows")->Arg(16)->Arg(60)->Unit(benchmark::kMicrosecond);

void BM_SetupOnly(benchmark::State& state) {
  const fxr_bench::Corpus& corpus = fxr_bench::corpus_below_frame();
  BandBuffers buffers(fxr_bench::kFrameHeight);
  const fxr_bench::Target target = buffers.target(0);
  fxr::RasterStats stats;
  for (auto _ : state) {
    fxr_bench::draw_band(corpus, target, fxr::ShadeModel::kGouraud, &stats);
    benchmark::ClobberMemory();
  }
  report(state, stats, corpus.triangles());
}
BENCHMARK(BM_SetupOnly)->Unit(benchmark::kMicrosecond);

void BM_Clear(benchmark::State& state) {
  BandBuffers buffers(fxr_bench::kFrameHeight);
  const fxr_bench::Target target = buffers.target(0);
  for (auto _ : state) {
    fxr::clear_target(target, fxr::Rgb8{0, 0, 0});
    benchmark::DoNotOptimize(buffers.colour.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * fxr_bench::kFrameWidth *
                          fxr_bench::kFrameHeight);
}
BENCHMARK(BM_Clear)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
