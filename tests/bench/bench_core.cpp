// Google Benchmark micro-benchmarks of the core algorithms on procedural scenes (so they run on
// a fresh clone). Whole-program figures on real scenes come from `accelscope bench`.
#include "assets/procedural.h"
#include "core/bvh/build.h"
#include "core/bvh/traverse_stack.h"
#include "core/render/ray_gen.h"

#include <benchmark/benchmark.h>

using namespace accelscope;

namespace {

const Scene& default_scene() {
    static const Scene s = make_default_scene();
    return s;
}

void BM_BuildBvh(benchmark::State& state) {
    BvhBuildParams p;
    p.builder = static_cast<BvhBuilder>(state.range(0));
    p.parallel = state.range(1) != 0;
    const Scene& s = default_scene();
    for (auto _ : state) benchmark::DoNotOptimize(build_bvh(s, p).nodes.data());
    state.SetLabel(std::string(builder_name(p.builder)) + (p.parallel ? " parallel" : " 1-thread"));
    state.counters["tris/s"] =
        benchmark::Counter(double(s.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_BuildBvh)
    ->ArgsProduct({{int(BvhBuilder::MedianSpatial), int(BvhBuilder::MedianObject),
                    int(BvhBuilder::SweepSah), int(BvhBuilder::BinnedSah)},
                   {0, 1}})
    ->Unit(benchmark::kMillisecond);

void BM_TraverseClosest(benchmark::State& state) {
    const Scene& s = default_scene();
    const Bvh bvh = build_bvh(s, BvhBuildParams{});
    const std::vector<Ray> primary = make_primary_rays(Camera::benchmark(s.bounds), 320, 200);
    const std::vector<Ray> rays = state.range(0) ? make_diffuse_rays(s, bvh, primary) : primary;
    for (auto _ : state) {
        uint32_t hits = 0;
        for (const Ray& r : rays) {
            Hit h;
            hits += intersect_closest(bvh, s.triangles.data(), r, h);
        }
        benchmark::DoNotOptimize(hits);
    }
    state.SetLabel(state.range(0) ? "diffuse" : "primary");
    state.counters["rays/s"] =
        benchmark::Counter(double(rays.size()), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_TraverseClosest)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
