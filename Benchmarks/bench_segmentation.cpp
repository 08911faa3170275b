// Curvature-dominant segmentation (DESIGN §4) on real meshes and a generated 100k-face thin
// slab. Target (DESIGN §9.2, brief): 100k triangles <= 20 s on one thread, <= 12 s on two.
//
// Arguments: mesh (0 toy_elk_vmas, 1 fish_vhacd, 2 casting_vhacd, 3 turbine_cgal, 4 generated
// slab 1 x 1 x 0.02 with ~100k faces and its analytic lfs t/2), threads, lfs source (0 = the
// crude stand-in below, 1 = estimate_lfs from lfs.h), n_samples for the radius cap (0 = paper
// mode, no cap).
//
// The stand-in lfs is NOT the pole lfs of DESIGN §3: for every vertex it takes half the
// distance to the nearest of its 48 nearest vertices that faces the other way (normals at
// more than ~107 degrees) and lies behind it, i.e. half the local thickness of a thin part,
// and the bbox diagonal when there is none. It exists so that this benchmark measures the
// segmentation whatever the state of lfs.h; real runs use estimate_lfs.
//
// With N > 0 the small-region pass is on too (regions with fewer than 8 of the N seeds
// predicted by area join a compatible neighbour or are flagged).
// Counters: segments, pairs (incompatible face pairs), flagged, junctions, arcs, per-step
// seconds (t_*), candidates per face, peak RSS of the process (MB, getrusage).
#include "kcvt/lfs.h"
#include "kcvt/mesh_io.h"
#include "kcvt/primitives.h"
#include "kcvt/segmentation.h"

#include <benchmark/benchmark.h>
#include <nanoflann.hpp>

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <string>

using namespace kcvt;

namespace
{

const char* const kMeshes[] = { "toy_elk_vmas", "fish_vhacd", "casting_vhacd", "turbine_cgal" };
constexpr double kSlabT = 0.02;

struct Cloud
{
  const std::vector<Vec3>& pts;
  std::size_t kdtree_get_point_count() const { return pts.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return pts[i][int(d)]; }
  template <class B>
  bool kdtree_get_bbox(B&) const
  {
    return false;
  }
};
using KdTree = nanoflann::
  KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 3, std::uint32_t>;

// Crude stand-in for the lfs (see the file comment).
std::vector<double> standin_lfs(const TriangleMesh& m)
{
  const std::vector<Vec3> n = vertex_normals(m);
  const double diag = bounding_box(m).diagonal();
  const double floor = 0.1 * mean_edge_length(m);
  Cloud cloud{ m.points };
  KdTree tree(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  std::vector<double> lfs(m.n_vertices(), diag);
  const std::size_t k = std::min<std::size_t>(48, m.n_vertices());
  std::vector<std::uint32_t> idx(k);
  std::vector<double> d2(k);
  for (std::size_t v = 0; v < m.n_vertices(); ++v)
  {
    const std::size_t found = tree.knnSearch(&m.points[v].x, k, idx.data(), d2.data());
    for (std::size_t i = 0; i < found; ++i)
    {
      const Vec3& w = m.points[idx[i]];
      if (dot(n[v], n[idx[i]]) < -0.3 && dot(w - m.points[v], n[v]) < 0 && d2[i] > 0)
      {
        lfs[v] = std::max(floor, 0.5 * std::sqrt(d2[i]));
        break;
      }
    }
  }
  return lfs;
}

struct Input
{
  TriangleMesh mesh;
  std::vector<double> lfs;
};

const Input* input(int mesh, int lfs_source)
{
  static std::map<std::pair<int, int>, Input> cache;
  const auto key = std::make_pair(mesh, lfs_source);
  auto it = cache.find(key);
  if (it != cache.end())
  {
    return it->second.mesh.n_faces() ? &it->second : nullptr;
  }
  Input& in = cache[key];
  if (mesh == 4)
  {
    in.mesh = make_box(1, 1, kSlabT, 0.0063); // 2*2*159^2 + rim: ~103k faces
    in.lfs.assign(in.mesh.n_vertices(), kSlabT / 2);
    return &in;
  }
  const std::string path = std::string(KCVT_SHARED_MESHES) + "/" + kMeshes[mesh] + ".off";
  if (!std::ifstream(path).good())
  {
    return nullptr;
  }
  in.mesh = read_off(path);
  in.lfs = lfs_source == 1 ? estimate_lfs(in.mesh).lfs : standin_lfs(in.mesh);
  return &in;
}

double peak_rss_mb()
{
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.0; // Linux: kilobytes
}

void BM_Segmentation(benchmark::State& state)
{
  const int mesh = int(state.range(0));
  const Input* in = input(mesh, int(state.range(2)));
  if (!in)
  {
    state.SkipWithError("mesh not found");
    return;
  }
  state.SetLabel(mesh == 4 ? "slab100k" : kMeshes[mesh]);
  SegmentationParams p;
  p.threads = int(state.range(1));
  if (state.range(3) > 0)
  {
    p.compatibility.cap_radius = true;
    p.compatibility.n_samples = std::size_t(state.range(3));
    p.merging.n_samples = std::size_t(state.range(3)); // small regions: < 8 predicted seeds
  }
  SegmentationResult r;
  for (auto _ : state)
  {
    r = segment_curvature_dominant(in->mesh, in->lfs, p);
    benchmark::DoNotOptimize(r.segment.data());
  }
  state.counters["faces"] = double(in->mesh.n_faces());
  state.counters["segments"] = double(r.n_segments);
  state.counters["pairs"] = double(r.n_incompatible_pairs);
  state.counters["flagged"] = double(r.flagged.size());
  state.counters["junctions"] = double(r.boundaries.junctions.size());
  state.counters["arcs"] = double(r.boundaries.arcs.size());
  state.counters["t_validation"] = r.timings.validation;
  state.counters["t_candidates"] = r.timings.candidates;
  state.counters["t_raster_bfs"] = r.timings.raster_bfs;
  state.counters["t_merging"] = r.timings.merging;
  state.counters["t_junctions"] = r.timings.junctions;
  state.counters["peak_rss_MB"] = peak_rss_mb();
  std::size_t biggest = 0;
  std::vector<std::size_t> size(r.n_segments, 0);
  for (std::uint32_t s : r.segment)
  {
    biggest = std::max(biggest, ++size[s]);
  }
  state.counters["largest_segment_faces"] = double(biggest);
}

// Real meshes: stand-in lfs, cap at N = 10000 seeds, 1 and 2 threads.
BENCHMARK(BM_Segmentation)
  ->ArgNames({ "mesh", "threads", "lfs", "N" })
  ->Args({ 0, 1, 0, 10000 })
  ->Args({ 0, 2, 0, 10000 })
  ->Args({ 1, 1, 0, 10000 })
  ->Args({ 1, 2, 0, 10000 })
  ->Args({ 2, 1, 0, 10000 })
  ->Args({ 2, 2, 0, 10000 })
  ->Args({ 3, 1, 0, 10000 })
  ->Args({ 3, 2, 0, 10000 })
  // Real meshes with the pole lfs of lfs.h.
  ->Args({ 0, 1, 1, 10000 })
  ->Args({ 1, 1, 1, 10000 })
  ->Args({ 2, 1, 1, 10000 })
  ->Args({ 3, 1, 1, 10000 })
  ->Args({ 0, 2, 1, 10000 })
  ->Args({ 1, 2, 1, 10000 })
  ->Args({ 2, 2, 1, 10000 })
  ->Args({ 3, 2, 1, 10000 })
  // The 100k-face thin slab in paper mode (no cap): the timing target.
  ->Args({ 4, 1, 0, 0 })
  ->Args({ 4, 2, 0, 0 })
  ->Unit(benchmark::kSecond)
  ->Iterations(1)
  ->UseRealTime();

} // namespace

BENCHMARK_MAIN();
