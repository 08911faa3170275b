// Curvature-dominant segmentation: the pipeline step of paper section 3 (DESIGN §4).
#include "kcvt/segmentation.h"

#include "kcvt/errors.h"
#include "kcvt/topology.h"
#include "util/timing.h"

#include <string>

namespace kcvt
{

namespace
{

using detail::Clock;
using detail::seconds_since;

// Valid input, no face repeating a vertex, no edge with more than two faces.
void check_segmentation_input(const TriangleMesh& mesh)
{
  require_valid_input(mesh, "segment_curvature_dominant");
  for (std::size_t f = 0; f < mesh.n_faces(); ++f)
  {
    const Triangle& t = mesh.triangles[f];
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
    {
      throw InvalidInput(
        "segment_curvature_dominant: face " + std::to_string(f) + " repeats a vertex");
    }
  }
  const TopologyReport topo = analyse_topology(mesh);
  if (topo.n_nonmanifold_edges > 0)
  {
    throw InvalidInput("segment_curvature_dominant: the mesh has " +
      std::to_string(topo.n_nonmanifold_edges) + " non-manifold edges (more than two faces)");
  }
}

} // namespace

SegmentationResult segment_curvature_dominant(const TriangleMesh& mesh,
  const std::vector<double>& lfs,
  const SegmentationParams& params)
{
  const auto t0 = Clock::now();
  SegmentationResult result;

  check_segmentation_input(mesh);
  report_progress(params.progress, 0.0, "segmentation");
  const FaceAdjacency adjacency = compute_face_adjacency(mesh);
  CompatibilityParams cp = params.compatibility;
  cp.threads = params.threads;
  if (params.progress)
  {
    cp.progress = sub_progress(params.progress, 0.02, 0.9);
  }
  result.face_radius = compute_face_radii(mesh, lfs, cp);
  result.timings.validation = seconds_since(t0);

  // Incompatibility table: candidates, sampled sets, per-sample BFS.
  IncompatibilityTable table = compute_incompatibility(mesh, adjacency, result.face_radius, cp);
  result.n_incompatible_pairs = table.n_pairs;
  result.n_sources = table.n_sources;
  result.timings.candidates = table.seconds_candidates;
  result.timings.raster_bfs = table.seconds_raster_bfs;

  // Region merging.
  const auto tm = Clock::now();
  MergeParams mp = params.merging;
  mp.threads = params.threads;
  if (params.progress)
  {
    mp.progress = sub_progress(params.progress, 0.9, 0.97);
  }
  RegionMerging merged = merge_compatible_regions(mesh, adjacency, table, mp);
  result.segment = std::move(merged.segment);
  result.n_segments = merged.n_segments;
  result.flagged = std::move(merged.flagged);
  result.timings.merging = seconds_since(tm);
  if (params.keep_incompatibility)
  {
    result.incompatibility = std::move(table);
  }

  // JUNCTIONS table and arcs.
  if (params.compute_boundaries)
  {
    const auto tj = Clock::now();
    result.boundaries = compute_segment_boundaries(mesh, adjacency, result.segment);
    result.timings.junctions = seconds_since(tj);
  }
  report_progress(params.progress, 1.0, "segmentation");
  result.timings.total = seconds_since(t0);
  return result;
}

} // namespace kcvt
