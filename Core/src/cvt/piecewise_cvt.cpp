#include "kcvt/piecewise_cvt.h"

#include "cvt/border_chains.h"
#include "cvt/loop_refinement.h"
#include "cvt/piece_features.h"
#include "kcvt/density.h"
#include "kcvt/errors.h"
#include "kcvt/parallel.h"
#include "kcvt/topology.h"
#include "util/timing.h"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <numeric>

namespace kcvt
{

std::vector<std::size_t> allocate_seeds(const std::vector<double>& weights,
  std::size_t n_total,
  std::size_t min_per_piece)
{
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  std::vector<std::size_t> n(weights.size(), 0);
  if (!(total > 0))
  {
    return n;
  }
  std::vector<std::pair<double, std::size_t>> remainder;
  std::size_t given = 0;
  for (std::size_t i = 0; i < weights.size(); ++i)
  {
    const double share = static_cast<double>(n_total) * weights[i] / total;
    n[i] = static_cast<std::size_t>(std::floor(share));
    given += n[i];
    remainder.push_back({ share - std::floor(share), i });
  }
  // Largest remainders first, lower index on ties: deterministic and sums to n_total.
  std::stable_sort(remainder.begin(),
    remainder.end(),
    [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t k = 0; given < n_total && k < remainder.size(); ++k, ++given)
  {
    ++n[remainder[k].second];
  }
  for (std::size_t i = 0; i < weights.size(); ++i)
  {
    if (weights[i] > 0)
    {
      n[i] = std::max(n[i], min_per_piece);
    }
  }
  return n;
}

std::vector<int> assign_pieces(const std::vector<std::size_t>& seeds_per_piece, int n_workers)
{
  std::vector<int> worker(seeds_per_piece.size(), -1);
  if (n_workers < 1)
  {
    throw InvalidInput("assign_pieces: need at least one worker");
  }
  std::vector<std::size_t> order(seeds_per_piece.size());
  std::iota(order.begin(), order.end(), std::size_t{ 0 });
  std::stable_sort(order.begin(),
    order.end(),
    [&](std::size_t a, std::size_t b) { return seeds_per_piece[a] > seeds_per_piece[b]; });
  std::vector<std::size_t> load(static_cast<std::size_t>(n_workers), 0);
  for (std::size_t p : order)
  {
    if (seeds_per_piece[p] == 0)
    {
      continue;
    }
    const auto w =
      static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    worker[p] = static_cast<int>(w);
    load[w] += seeds_per_piece[p];
  }
  return worker;
}

namespace
{

TopologyReport topology_of(const TriangleMesh& m)
{
  return m.triangles.empty() ? TopologyReport{} : analyse_topology(m);
}

// piece_topology_matches() on the two reports.
bool same_topology(const TopologyReport& tm, const TopologyReport& tw)
{
  if (tw.n_faces == 0)
  {
    return tm.n_faces == 0;
  }
  return tw.is_manifold() && tw.n_components == tm.n_components &&
    tw.n_boundary_loops == tm.n_boundary_loops &&
    tw.euler_characteristic == tm.euler_characteristic;
}

// Where a piece's remesh is visibly wrong: the centroids of its faces at non-manifold
// edges or vertices (from its topology report t) and the seeds of its non-disk cells.
std::vector<Vec3> remesh_defects(const CVTResult& r, const TopologyReport& t)
{
  std::vector<Vec3> at;
  for (std::size_t f = 0; f < t.error_face.size() && f < r.mesh.n_faces(); ++f)
  {
    if (t.error_face[f])
    {
      at.push_back((r.mesh.corner(f, 0) + r.mesh.corner(f, 1) + r.mesh.corner(f, 2)) / 3.0);
    }
  }
  for (std::size_t i = 0; i < r.cells.size() && i < r.seeds.size(); ++i)
  {
    if (r.cells[i].area > 0 && !r.cells[i].is_disk())
    {
      at.push_back(r.seeds[i]);
    }
  }
  return at;
}

} // namespace

bool piece_topology_matches(const TriangleMesh& m, const TriangleMesh& w)
{
  return same_topology(topology_of(m), topology_of(w));
}

namespace
{

void validate(const TriangleMesh& surface,
  const std::vector<int>& face_label,
  const std::vector<double>& rho,
  const PiecewiseCVTParams& params)
{
  require_valid_input(surface, "piecewise CVT");
  if (face_label.size() != surface.n_faces())
  {
    throw InvalidInput("piecewise CVT: " + std::to_string(face_label.size()) +
      " segment labels for " + std::to_string(surface.n_faces()) + " faces");
  }
  require_valid_density(surface, rho);
  if (params.topology_retries < 0 || (params.topology_retries > 0 && !(params.retry_growth > 1.0)))
  {
    throw InvalidInput("piecewise CVT: topology_retries must be >= 0 and retry_growth > 1");
  }
  if (params.refine_short_loops &&
    !(params.cells_per_loop > 0 && params.cells_across_band >= 0 && params.loop_gradation > 0 &&
      params.max_loop_seed_factor >= 1))
  {
    throw InvalidInput("piecewise CVT: cells_per_loop and loop_gradation must be > 0, "
                       "cells_across_band >= 0 and max_loop_seed_factor >= 1");
  }
  if (params.partition_count < 1 || params.partition_index < 0 ||
    params.partition_index >= params.partition_count)
  {
    throw InvalidInput("piecewise CVT: partition " + std::to_string(params.partition_index) +
      " of " + std::to_string(params.partition_count) + " does not exist");
  }
  require_feature_indices(surface, params.feature_edges, params.feature_corners, "piecewise CVT");
}

// The allocation integral over every piece: of rho, or of sqrt(rho) (SeedAllocation), the
// density being sampled on S and each piece integrating its own share (paper §3).
std::vector<double> piece_weights(const TriangleMesh& surface,
  const std::vector<int>& face_label,
  const std::vector<double>& rho,
  SeedAllocation allocation,
  int n_labels)
{
  std::vector<double> allocation_field = rho;
  if (allocation == SeedAllocation::SqrtDensity)
  {
    for (double& r : allocation_field)
    {
      r = std::sqrt(r);
    }
  }
  const std::vector<double> face_weight = face_integrals(surface, allocation_field);
  std::vector<double> weights(static_cast<std::size_t>(std::max(n_labels, 0)), 0.0);
  for (std::size_t f = 0; f < surface.n_faces(); ++f)
  {
    if (face_label[f] >= 0)
    {
      weights[static_cast<std::size_t>(face_label[f])] += face_weight[f];
    }
  }
  return weights;
}

// What the pieces' runs share: the split surface, the global allocation and the params.
struct PiecewiseRun
{
  PiecewiseRun(const PiecewiseCVTParams& p, const std::vector<double>& r)
    : params(p)
    , rho(r)
  {
  }
  const PiecewiseCVTParams& params;
  const std::vector<double>& rho;
  std::vector<double> weights;    // per label
  std::vector<std::size_t> seeds; // per label, the global allocation
  std::vector<SubMesh> pieces;    // per label
  std::vector<int> order;         // the labels remeshed here, largest first
  std::size_t total_seeds = 0;    // of the labels in order
  std::vector<PieceResult> slots; // per label
  std::vector<double> piece_progress;
  std::mutex progress_mutex;
  detail::LoopRefinementParams refinement;
  std::vector<std::uint64_t> s_border_keys; // S's border edges (preserve_boundary)
  detail::SurfaceFeatures features;         // S's feature lines and corners
  detail::SurfaceFeatures::Owners owners;   // the piece that holds each
};

// The non-empty pieces dealt to this worker (PiecewiseCVTParams::partition_index), sorted
// by decreasing seed count for the balance of the concurrent runs.
void select_pieces(PiecewiseRun& run, int n_labels)
{
  const PiecewiseCVTParams& params = run.params;
  std::vector<std::size_t> present(run.seeds.size(), 0);
  for (std::size_t l = 0; l < run.seeds.size(); ++l)
  {
    present[l] = run.pieces[l].mesh.triangles.empty() ? 0 : run.seeds[l];
  }
  const std::vector<int> worker = assign_pieces(present, params.partition_count);
  for (int l = 0; l < n_labels; ++l)
  {
    if (!run.pieces[static_cast<std::size_t>(l)].mesh.triangles.empty() &&
      worker[static_cast<std::size_t>(l)] == params.partition_index)
    {
      run.order.push_back(l);
      run.total_seeds += run.seeds[static_cast<std::size_t>(l)];
    }
  }
  std::stable_sort(run.order.begin(),
    run.order.end(),
    [&](int a, int b)
    { return run.seeds[static_cast<std::size_t>(a)] > run.seeds[static_cast<std::size_t>(b)]; });
}

// The CVT parameters of piece l: its share of the seeds, its part of the density (raised
// around its short loops and narrow bands when asked), its random seed and progress.
CVTParams piece_cvt_params(PiecewiseRun& run, int l)
{
  const PiecewiseCVTParams& params = run.params;
  const auto li = static_cast<std::size_t>(l);
  PieceResult& piece = run.slots[li];
  CVTParams cvt = params.cvt;
  cvt.n_samples = run.seeds[li];
  cvt.density = restrict_to(run.pieces[li], run.rho);
  cvt.initial_seeds.clear();
  if (cvt.preserve_boundary)
  { // a border between two pieces is not S's border: its cells stay free
    cvt.free_border_edges = detail::free_border_edges(
      run.pieces[li].mesh, run.pieces[li].vertex_to_parent, run.s_border_keys);
  }
  run.features.of_piece(run.owners, l, run.pieces[li], cvt.feature_edges, cvt.corner_vertices);
  if (params.refine_short_loops)
  {
    detail::LoopRefinement lr =
      detail::refine_short_loops(run.pieces[li].mesh, cvt.density, cvt.n_samples, run.refinement);
    piece.n_short_loops = lr.n_short_loops;
    piece.n_narrow_points = lr.n_narrow_points;
    piece.n_loop_seeds = lr.n_seeds - cvt.n_samples;
    cvt.density = std::move(lr.density);
    cvt.n_samples = lr.n_seeds;
  }
  cvt.random_seed = params.cvt.random_seed + static_cast<std::uint64_t>(l);
  if (params.cvt.progress)
  {
    // One caller at a time (VTK's progress is not thread safe); the fraction is the
    // seed-weighted mean over the pieces.
    cvt.progress = [&run, li](double f, const std::string& stage)
    {
      std::lock_guard<std::mutex> lock(run.progress_mutex);
      run.piece_progress[li] = std::max(run.piece_progress[li], f); // a bar never moves back
      double sum = 0;
      for (std::size_t k = 0; k < run.piece_progress.size(); ++k)
      {
        sum += run.piece_progress[k] * static_cast<double>(run.seeds[k]);
      }
      return run.params.cvt.progress(
        run.total_seeds ? sum / static_cast<double>(run.total_seeds) : f, stage);
    };
  }
  return cvt;
}

// What a topology retry learns from the last failed try.
struct FailedTry
{
  TopologyReport topology;
  std::vector<Vec3> defects; // remesh_defects()
  std::size_t n_seeds = 0;
};

// The parameters of the next retry (PiecewiseCVTParams::topology_retries): when the failed
// try has the piece's components and loops and shows a few defects (faces at non-manifold
// spots, cells that are not disks), refine around them. Otherwise (a loop lost without a
// trace, a band pinched into several components, defects all over) take retry_growth
// times more seeds.
void grow_for_retry(const PiecewiseRun& run,
  const SubMesh& piece,
  const TopologyReport& piece_topology,
  const FailedTry& failed,
  CVTParams& cvt)
{
  const PiecewiseCVTParams& params = run.params;
  if (!failed.defects.empty() &&
    params.retry_seeds_per_defect * failed.defects.size() <= failed.n_seeds &&
    failed.topology.n_components == piece_topology.n_components &&
    failed.topology.n_boundary_loops == piece_topology.n_boundary_loops)
  {
    detail::LoopRefinementParams around = run.refinement;
    around.max_seed_factor = params.retry_growth;
    detail::LoopRefinement lr = detail::refine_around_points(piece.mesh,
      cvt.density,
      cvt.n_samples,
      failed.defects,
      params.retry_defect_refinement,
      around);
    cvt.density = std::move(lr.density);
    cvt.n_samples = std::max(lr.n_seeds, cvt.n_samples + 1);
  }
  else
  {
    cvt.n_samples =
      static_cast<std::size_t>(std::ceil(static_cast<double>(cvt.n_samples) * params.retry_growth));
  }
}

// Remeshes piece l again from scratch while its RDT is not homeomorphic to it, up to
// topology_retries times; the first try that matches replaces piece.cvt.
void retry_topology(const PiecewiseRun& run,
  const SubMesh& submesh,
  const TopologyReport& piece_topology,
  CVTParams& cvt,
  PieceResult& piece)
{
  const PiecewiseCVTParams& params = run.params;
  FailedTry failed;
  failed.topology = topology_of(piece.cvt.mesh);
  piece.topology_matches = same_topology(piece_topology, failed.topology);
  failed.n_seeds = piece.cvt.seeds.size();
  if (!piece.topology_matches && params.topology_retries > 0)
  {
    failed.defects = remesh_defects(piece.cvt, failed.topology);
  }
  for (int k = 0; k < params.topology_retries && !piece.topology_matches; ++k)
  {
    grow_for_retry(run, submesh, piece_topology, failed, cvt);
    CVTResult retry = run_cvt(submesh.mesh, cvt);
    failed.topology = topology_of(retry.mesh);
    if (same_topology(piece_topology, failed.topology))
    {
      piece.cvt = std::move(retry);
      piece.topology_matches = true;
      piece.n_topology_retries = k + 1;
    }
    else
    {
      failed.defects = remesh_defects(retry, failed.topology);
      failed.n_seeds = retry.seeds.size();
    }
  }
}

// The CVT of piece l with its topology retries, into run.slots[l].
void run_piece(PiecewiseRun& run, int l)
{
  const auto li = static_cast<std::size_t>(l);
  PieceResult& piece = run.slots[li];
  piece.label = l;
  piece.n_seeds = run.seeds[li];
  piece.weight = run.weights[li];
  CVTParams cvt = piece_cvt_params(run, l);
  const TopologyReport piece_topology = topology_of(run.pieces[li].mesh);
  piece.cvt = run_cvt(run.pieces[li].mesh, cvt);
  retry_topology(run, run.pieces[li], piece_topology, cvt, piece);
  piece.piece = std::move(run.pieces[li]);
}

// The pieces' results in label order, their sums, and their RDTs side by side.
PiecewiseCVTResult gather(PiecewiseRun& run)
{
  PiecewiseCVTResult result;
  std::vector<int> order = run.order;
  std::sort(order.begin(), order.end());
  for (int l : order)
  {
    PieceResult& piece = run.slots[static_cast<std::size_t>(l)];
    result.n_seeds += piece.cvt.seeds.size();
    result.n_tbp_violations += piece.cvt.n_tbp_violations;
    result.n_duplicate_triangles += piece.cvt.n_duplicate_triangles;
    result.n_seeds_added += piece.cvt.n_seeds_added;
    if (piece.n_topology_retries > 0)
    {
      ++result.n_retried_pieces;
      result.n_retry_seeds +=
        piece.cvt.seeds.size() - piece.cvt.n_seeds_added - piece.n_seeds - piece.n_loop_seeds;
    }
    result.n_topology_mismatches += piece.topology_matches ? 0 : 1;
    result.n_short_loops += piece.n_short_loops;
    result.n_narrow_points += piece.n_narrow_points;
    result.n_loop_seeds += piece.n_loop_seeds;
    result.pieces.push_back(std::move(piece));
  }
  for (const PieceResult& p : result.pieces)
  {
    const auto offset = static_cast<std::uint32_t>(result.mesh.points.size());
    const TriangleMesh& m = p.cvt.mesh;
    result.mesh.points.insert(result.mesh.points.end(), m.points.begin(), m.points.end());
    for (const Triangle& t : m.triangles)
    {
      result.mesh.triangles.push_back({ t[0] + offset, t[1] + offset, t[2] + offset });
      result.face_label.push_back(p.label);
    }
  }
  return result;
}

} // namespace

PiecewiseCVTResult run_piecewise_cvt(const TriangleMesh& surface,
  const std::vector<int>& face_label,
  const std::vector<double>& density,
  const PiecewiseCVTParams& params)
{
  const auto start = detail::Clock::now();
  const std::vector<double> rho =
    density.empty() ? std::vector<double>(surface.n_vertices(), 1.0) : density;
  validate(surface, face_label, rho, params);
  const int n_labels =
    face_label.empty() ? 0 : *std::max_element(face_label.begin(), face_label.end()) + 1;

  PiecewiseRun run(params, rho);
  run.weights = piece_weights(surface, face_label, rho, params.allocation, n_labels);
  run.seeds = allocate_seeds(run.weights, params.cvt.n_samples, params.min_seeds_per_piece);
  run.pieces = split_by_label(surface, face_label, n_labels);
  if (params.cvt.preserve_boundary)
  {
    run.s_border_keys = detail::border_edge_keys(surface);
  }
  if (!params.feature_edges.empty() || !params.feature_corners.empty())
  {
    run.features = detail::SurfaceFeatures(surface, params.feature_edges, params.feature_corners);
    run.owners = run.features.owners(face_label);
  }
  select_pieces(run, n_labels);
  run.slots.resize(static_cast<std::size_t>(std::max(n_labels, 0)));
  run.piece_progress.assign(run.slots.size(), 0.0);
  run.refinement.cells_per_loop = params.cells_per_loop;
  run.refinement.cells_across_band = params.cells_across_band;
  run.refinement.gradation = params.loop_gradation;
  run.refinement.max_seed_factor = params.max_loop_seed_factor;

  // Pieces are independent: they run concurrently (largest first, for balance), each
  // with its own deterministic CVT, so the result does not depend on the scheduling.
  if (params.concurrent_pieces && run.order.size() > 1)
  {
    parallel_chunks(run.order.size(),
      1,
      params.cvt.threads,
      [&](std::size_t, std::size_t b, std::size_t) { run_piece(run, run.order[b]); });
  }
  else
  {
    for (int l : run.order)
    {
      run_piece(run, l);
    }
  }
  PiecewiseCVTResult result = gather(run);
  result.seconds = detail::seconds_since(start);
  return result;
}

} // namespace kcvt
