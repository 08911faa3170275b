// RVD / CVT engine benchmarks. Targets (DESIGN §9.2, PEERS.md, geogram single thread):
// one RVD pass at 10k seeds on a 100k-facet torus ~77 ms; 5 Lloyd + 30 L-BFGS on the elk
// 0.96 s (N=2000) and 2.00 s (N=8000); uniform quality at N=8000 Q_ave 0.923.
// Counters: Q_ave, theta_min_ave (degrees), theta_min, errors (faces on non-manifold
// elements of the raw RDT), tbp (non-disk cells), evals (energy evaluations).
#include "kcvt/cvt.h"
#include "kcvt/mesh_io.h"
#include "kcvt/primitives.h"
#include "kcvt/rvd.h"
#include "kcvt/sampling.h"
#include "kcvt/topology.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

using namespace kcvt;

namespace
{

const TriangleMesh& torus100k()
{
  static const TriangleMesh m = make_torus(1, 0.3, 316, 158); // 99 856 facets
  return m;
}

const TriangleMesh* elk()
{
  static const std::string path = std::string(KCVT_SHARED_MESHES) + "/toy_elk_vmas.off";
  static const TriangleMesh m = std::ifstream(path).good() ? read_off(path) : TriangleMesh{};
  return m.n_faces() > 0 ? &m : nullptr;
}

// Q = 6/sqrt(3) r_in / h_max, and the smallest angle, per triangle.
void quality(const TriangleMesh& m, benchmark::State& state)
{
  double q_sum = 0, a_sum = 0, a_min = 180;
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    const Vec3 p[3] = { m.corner(f, 0), m.corner(f, 1), m.corner(f, 2) };
    const double l[3] = { distance(p[1], p[2]), distance(p[0], p[2]), distance(p[0], p[1]) };
    const double area = 0.5 * norm(cross(p[1] - p[0], p[2] - p[0]));
    q_sum +=
      6.0 / std::sqrt(3.0) * (2 * area / (l[0] + l[1] + l[2])) / std::max({ l[0], l[1], l[2] });
    double amin = 180;
    for (int k = 0; k < 3; ++k)
    {
      const Vec3 u = p[(k + 1) % 3] - p[k], v = p[(k + 2) % 3] - p[k];
      amin = std::min(amin, std::atan2(norm(cross(u, v)), dot(u, v)) * 180.0 / M_PI);
    }
    a_sum += amin;
    a_min = std::min(a_min, amin);
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, m.n_faces()));
  state.counters["Q_ave"] = q_sum / n;
  state.counters["theta_min_ave"] = a_sum / n;
  state.counters["theta_min"] = a_min;
}

} // namespace

// One energy + gradient evaluation (kd-tree, kNN and exact clipping included).
static void BM_RVDEnergyGradient(benchmark::State& state)
{
  const TriangleMesh& m = torus100k();
  std::vector<Vec3> seeds = sample_surface(m, static_cast<std::size_t>(state.range(0)), {}, 1);
  RestrictedVoronoiDiagram rvd(m);
  const int threads = static_cast<int>(state.range(1));
  if (state.range(2))
  { // optimized seeds, as in the L-BFGS phase
    lloyd_iterations(rvd, seeds, 5, 0);
  }
  RVDIntegrals out;
  for (auto _ : state)
  {
    rvd.set_seeds(seeds, threads);
    rvd.integrate(out, true, threads);
    benchmark::DoNotOptimize(out.energy);
  }
}
BENCHMARK(BM_RVDEnergyGradient)
  ->ArgNames({ "seeds", "threads", "lloyd5" })
  ->Args({ 10000, 1, 0 })
  ->Args({ 10000, 1, 1 })
  ->Args({ 10000, 2, 1 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();

// Full uniform CVT (5 Lloyd + 30 L-BFGS + RDT) on the toy elk.
static void BM_CVTElk(benchmark::State& state)
{
  const TriangleMesh* m = elk();
  if (!m)
  {
    state.SkipWithError("toy_elk_vmas.off not found");
    return;
  }
  CVTParams p;
  p.n_samples = static_cast<std::size_t>(state.range(0));
  p.threads = static_cast<int>(state.range(1));
  CVTResult r;
  for (auto _ : state)
  {
    r = run_cvt(*m, p);
  }
  quality(r.mesh, state);
  const TopologyReport t = analyse_topology(r.mesh);
  state.counters["errors"] = static_cast<double>(t.n_error_faces);
  state.counters["chi"] = static_cast<double>(t.euler_characteristic);
  state.counters["tbp"] = static_cast<double>(r.n_tbp_violations);
  state.counters["evals"] = static_cast<double>(r.history.n_evaluations);
  state.counters["lloyd_s"] = r.time_lloyd;
  state.counters["lbfgs_s"] = r.time_lbfgs;
  state.counters["rdt_s"] = r.time_rdt;
}
BENCHMARK(BM_CVTElk)
  ->ArgNames({ "N", "threads" })
  ->Args({ 2000, 1 })
  ->Args({ 2000, 2 })
  ->Args({ 8000, 1 })
  ->Args({ 8000, 2 })
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();

// Full uniform CVT on the 100k-facet torus at 10k seeds (geogram: 3.1-3.5 s total, Q_ave 0.93).
static void BM_CVTTorus10k(benchmark::State& state)
{
  CVTParams p;
  p.n_samples = 10000;
  p.threads = static_cast<int>(state.range(0));
  CVTResult r;
  for (auto _ : state)
  {
    r = run_cvt(torus100k(), p);
  }
  quality(r.mesh, state);
  state.counters["errors"] = static_cast<double>(analyse_topology(r.mesh).n_error_faces);
  state.counters["lloyd_s"] = r.time_lloyd;
  state.counters["lbfgs_s"] = r.time_lbfgs;
}
BENCHMARK(BM_CVTTorus10k)
  ->ArgNames({ "threads" })
  ->Arg(1)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime()
  ->Iterations(1);

BENCHMARK_MAIN();
