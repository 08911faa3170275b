// Stitching (DESIGN §8) of real meshes segmented with segment_curvature_dominant (pole lfs
// of lfs.h, radius cap for N seeds) and remeshed with run_piecewise_cvt (density
// sqrt(kappa)). Only stitch_pieces() is timed; segmentation and remeshing run once per
// (mesh, N) in the set-up. Target: stitching <= 1 s.
//
// Arguments: mesh (0 toy_elk_vmas, 1 fish_vhacd, 2 casting_vhacd), N, threads of the set-up.
// Counters: homeomorphic (1/0), errors (faces touching a non-manifold edge or vertex),
// open_holes, chi and chi_S, segments, pieces with degenerate remeshes, connectors, strips,
// cyclic strips, fallback fills, unmatched chains, inconsistent loops, pieces whose remesh
// has other loop or component counts than M_i (piece_mismatch), Q_min / theta_min of
// the stitch faces before and after the relaxation and of the whole result, the unstitched
// pieces' own errors and the set-up time.
#include "kcvt/curvature.h"
#include "kcvt/density.h"
#include "kcvt/lfs.h"
#include "kcvt/mesh_io.h"
#include "kcvt/metrics.h"
#include "kcvt/piecewise_cvt.h"
#include "kcvt/segmentation.h"
#include "kcvt/stitching.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <string>

using namespace kcvt;

namespace
{

const char* const kMeshes[] = { "toy_elk_vmas", "fish_vhacd", "casting_vhacd" };

struct Prepared
{
  TriangleMesh mesh;
  PiecewiseCVTResult remeshed;
  std::size_t n_segments = 0;
  double setup_seconds = 0;
  bool ok = false;
};

const Prepared& prepare(int mesh, std::size_t n, int threads)
{
  static std::map<std::pair<int, std::size_t>, Prepared> cache;
  auto it = cache.find({ mesh, n });
  if (it != cache.end())
  {
    return it->second;
  }
  Prepared& p = cache[{ mesh, n }];
  const std::string path = std::string(KCVT_SHARED_MESHES) + "/" + kMeshes[mesh] + ".off";
  if (!std::ifstream(path).good())
  {
    return p;
  }
  const auto t0 = std::chrono::steady_clock::now();
  p.mesh = read_off(path);
  const std::vector<double> lfs = estimate_lfs(p.mesh).lfs;
  SegmentationParams sp;
  sp.threads = threads;
  sp.compatibility.cap_radius = true;
  sp.compatibility.n_samples = n;
  sp.merging.n_samples = n;
  const SegmentationResult seg = segment_curvature_dominant(p.mesh, lfs, sp);
  p.n_segments = seg.n_segments;
  CurvatureParams cp;
  const std::vector<double> rho =
    sqrt_curvature_density(p.mesh, estimate_curvature(p.mesh, cp).kappa_max);
  PiecewiseCVTParams pp;
  pp.cvt.n_samples = n;
  pp.cvt.threads = threads;
  const std::vector<int> label(seg.segment.begin(), seg.segment.end());
  p.remeshed = run_piecewise_cvt(p.mesh, label, rho, pp);
  p.setup_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  p.ok = true;
  return p;
}

void BM_Stitch(benchmark::State& state)
{
  const int mesh = int(state.range(0));
  const Prepared& p = prepare(mesh, std::size_t(state.range(1)), int(state.range(2)));
  if (!p.ok)
  {
    state.SkipWithError("mesh not found");
    return;
  }
  state.SetLabel(kMeshes[mesh]);
  StitchResult r;
  for (auto _ : state)
  {
    r = stitch_pieces(p.mesh, p.remeshed);
    benchmark::DoNotOptimize(r.mesh.triangles.data());
  }
  const TopologyReport& t = r.validation.topology;
  double q = 1, th = 60;
  for (std::size_t f = 0; f < r.mesh.n_faces(); ++f)
  {
    const Vec3 &a = r.mesh.corner(f, 0), &b = r.mesh.corner(f, 1), &c = r.mesh.corner(f, 2);
    q = std::min(q, triangle_quality(a, b, c));
    th = std::min(th, triangle_min_angle_deg(a, b, c));
  }
  state.counters["homeomorphic"] = r.validation.homeomorphic ? 1 : 0;
  state.counters["errors"] = double(t.n_error_faces);
  state.counters["nm_edges"] = double(t.n_nonmanifold_edges);
  state.counters["nm_vertices"] = double(t.n_nonmanifold_vertices);
  state.counters["open_holes"] = double(r.n_open_holes);
  state.counters["oriented"] = t.consistently_oriented ? 1 : 0;
  state.counters["chi"] = double(t.euler_characteristic);
  state.counters["chi_S"] = double(r.validation.surface_euler_characteristic);
  state.counters["faces"] = double(r.mesh.n_faces());
  state.counters["segments"] = double(p.n_segments);
  state.counters["degenerate"] = double(r.n_empty_pieces);
  state.counters["connectors"] = double(r.n_connectors);
  state.counters["strips"] = double(r.n_strips);
  state.counters["cyclic"] = double(r.n_cyclic_strips);
  state.counters["fallback"] = double(r.n_fallback_holes);
  state.counters["unmatched"] = double(r.n_unmatched_chains);
  state.counters["inconsistent"] = double(r.n_inconsistent_loops);
  state.counters["piece_mismatch"] = double(r.n_piece_mismatches);
  state.counters["piece_nm_edges"] = double(r.n_nonmanifold_piece_edges);
  state.counters["bowties"] = double(r.n_bowties_split);
  state.counters["Qmin_stitch0"] = r.stitch_q_min_before_relax;
  state.counters["Qmin_stitch"] = r.stitch_q_min;
  state.counters["thmin_stitch0"] = r.stitch_theta_min_before_relax_deg;
  state.counters["thmin_stitch"] = r.stitch_theta_min_deg;
  state.counters["Qmin"] = q;
  state.counters["thmin"] = th;
  state.counters["t_relax"] = r.seconds_relax;
  state.counters["t_validation"] = r.seconds_validation;
  state.counters["setup_s"] = p.setup_seconds;
}

BENCHMARK(BM_Stitch)
  ->ArgNames({ "mesh", "N", "threads" })
  ->Args({ 0, 2000, 2 })
  ->Args({ 0, 8000, 2 })
  ->Args({ 1, 1000, 2 })
  ->Args({ 1, 4000, 2 })
  ->Args({ 2, 1000, 2 })
  ->Args({ 2, 2000, 2 })
  ->Unit(benchmark::kMillisecond)
  ->Iterations(3)
  ->UseRealTime();

} // namespace

BENCHMARK_MAIN();
