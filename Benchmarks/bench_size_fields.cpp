// Size-field estimators (DESIGN §2, §3): jet-fitting curvature and lfs by poles, on a real
// scan (bunny, 37.7k vertices; skipped when absent) and an icosphere of level 6 (41k
// vertices), with 1 and 2 threads. Targets (DESIGN §9.2): each <= 2 s single-threaded.
#include "kcvt/curvature.h"
#include "kcvt/errors.h"
#include "kcvt/lfs.h"
#include "kcvt/mesh_io.h"
#include "kcvt/primitives.h"

#include <benchmark/benchmark.h>

#include <fstream>
#include <string>

namespace
{

const kcvt::TriangleMesh* bunny()
{
  static const kcvt::TriangleMesh* mesh = []
  {
    const std::string path = std::string(KCVT_SHARED_MESHES) + "/bunny_cgal.off";
    if (!std::ifstream(path))
    {
      return static_cast<kcvt::TriangleMesh*>(nullptr);
    }
    return new kcvt::TriangleMesh(kcvt::read_off(path));
  }();
  return mesh;
}

const kcvt::TriangleMesh* sphere()
{
  static const kcvt::TriangleMesh mesh = kcvt::make_icosphere(6);
  return &mesh;
}

const kcvt::TriangleMesh* pick(int which)
{
  return which == 0 ? bunny() : sphere();
}

void set_counters(benchmark::State& state, const kcvt::TriangleMesh& m)
{
  state.counters["vertices"] = static_cast<double>(m.n_vertices());
}

void BM_Curvature(benchmark::State& state)
{
  const kcvt::TriangleMesh* m = pick(static_cast<int>(state.range(0)));
  if (!m)
  {
    state.SkipWithError("bunny_cgal.off not found");
    return;
  }
  kcvt::CurvatureParams p;
  p.threads = static_cast<int>(state.range(1));
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(kcvt::estimate_curvature(*m, p));
  }
  set_counters(state, *m);
}

void BM_LFS(benchmark::State& state)
{
  const kcvt::TriangleMesh* m = pick(static_cast<int>(state.range(0)));
  if (!m)
  {
    state.SkipWithError("bunny_cgal.off not found");
    return;
  }
  kcvt::LFSParams p;
  p.threads = static_cast<int>(state.range(1));
  double delaunay = 0;
  for (auto _ : state)
  {
    const kcvt::LFSResult r = kcvt::estimate_lfs(*m, p);
    delaunay += r.seconds_delaunay;
    benchmark::DoNotOptimize(r.lfs.data());
  }
  set_counters(state, *m);
  state.counters["delaunay_s"] = benchmark::Counter(delaunay, benchmark::Counter::kAvgIterations);
}

// Args: {mesh (0 bunny, 1 icosphere 6), threads}.
BENCHMARK(BM_Curvature)
  ->ArgNames({ "mesh", "threads" })
  ->Args({ 0, 1 })
  ->Args({ 0, 2 })
  ->Args({ 1, 1 })
  ->Args({ 1, 2 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();
BENCHMARK(BM_LFS)
  ->ArgNames({ "mesh", "threads" })
  ->Args({ 0, 1 })
  ->Args({ 0, 2 })
  ->Args({ 1, 1 })
  ->Args({ 1, 2 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();

} // namespace

BENCHMARK_MAIN();
