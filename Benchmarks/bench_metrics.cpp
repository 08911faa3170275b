// evaluate_remesh on the paper's Toy Elk (DESIGN §9.1, target: metrics <= 3 s for 100k
// facets; here S = toy_elk_vmas.off, 48k faces). W = toy_elk_vhacd.off (10k faces), the
// same elk in its original units, mapped onto the vmas frame (vmas = (p - min) / extent_y).
//   bench_metrics --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Time is wall time; CPU is the whole process (all threads), so CPU / Time shows the
// parallel efficiency, or the machine's load when it stays below the thread count.
#include "kcvt/errors.h"
#include "kcvt/mesh_io.h"
#include "kcvt/metrics.h"

#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

namespace
{

const std::string kMeshes = KCVT_SHARED_MESHES;

bool exists(const std::string& path)
{
  return std::ifstream(path).good();
}

struct ElkPair
{
  kcvt::TriangleMesh reference, result;
  bool ok = false;
};

const ElkPair& elk_pair()
{
  static const ElkPair pair = []
  {
    ElkPair p;
    const std::string s = kMeshes + "/toy_elk_vmas.off", w = kMeshes + "/toy_elk_vhacd.off";
    if (!exists(s) || !exists(w))
    {
      return p;
    }
    p.reference = kcvt::read_off(s);
    p.result = kcvt::read_off(w);
    const kcvt::BoundingBox box = kcvt::bounding_box(p.result);
    const double extent = box.max.y - box.min.y;
    for (kcvt::Vec3& v : p.result.points)
    {
      v = (v - box.min) / extent;
    }
    p.ok = true;
    return p;
  }();
  return pair;
}

void BM_EvaluateRemeshElk(benchmark::State& state)
{
  const ElkPair& elk = elk_pair();
  if (!elk.ok)
  {
    state.SkipWithError("toy_elk_vmas.off / toy_elk_vhacd.off not found");
    return;
  }
  kcvt::MetricsParams params;
  params.threads = static_cast<int>(state.range(0));
  kcvt::RemeshMetrics m;
  for (auto _ : state)
  {
    m = kcvt::evaluate_remesh(elk.result, elk.reference, params);
    benchmark::DoNotOptimize(m.q_ave);
  }
  state.counters["samples_SW"] = static_cast<double>(m.reference_to_result.n_samples);
  state.counters["samples_WS"] = static_cast<double>(m.result_to_reference.n_samples);
  state.counters["H_mean_SW"] = m.reference_to_result.mean;
  state.counters["H_max_SW"] = m.reference_to_result.max;
  state.counters["Q_ave"] = m.q_ave;
}
BENCHMARK(BM_EvaluateRemeshElk)
  ->Arg(1)
  ->Arg(2)
  ->Unit(benchmark::kMillisecond)
  ->Iterations(1)
  ->MeasureProcessCPUTime()
  ->UseRealTime();

// One direction only (S -> W), absolute units: the cost of the sampled distance alone.
void BM_OneWayDistanceElk(benchmark::State& state)
{
  const ElkPair& elk = elk_pair();
  if (!elk.ok)
  {
    state.SkipWithError("toy_elk_vmas.off / toy_elk_vhacd.off not found");
    return;
  }
  const std::size_t target = 10 * elk.reference.n_faces();
  kcvt::DistanceStats d;
  for (auto _ : state)
  {
    d = kcvt::one_way_distance(elk.reference, elk.result, target, static_cast<int>(state.range(0)));
    benchmark::DoNotOptimize(d.mean);
  }
  state.counters["samples"] = static_cast<double>(d.n_samples);
  state.counters["time_per_sample"] = benchmark::Counter(static_cast<double>(d.n_samples),
    benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_OneWayDistanceElk)
  ->Arg(1)
  ->Arg(2)
  ->Unit(benchmark::kMillisecond)
  ->Iterations(1)
  ->MeasureProcessCPUTime()
  ->UseRealTime();

} // namespace

BENCHMARK_MAIN();
