// assemble_dual(): the dual of the piece-restricted Voronoi partition, refined where the
// closed-ball property fails until it holds (DESIGN §20).
#include "kcvt/dual_assembly.h"

#include "kcvt/errors.h"
#include "kcvt/rdt.h"
#include "kcvt/repair.h"
#include "kcvt/topology.h"

#include "stitching/dual_partition.h"
#include "stitching/stitch_detail.h"
#include "util/timing.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace kcvt
{

using dual_detail::Failure;
using dual_detail::PiecePartition;

namespace
{

// The state of the refinement: the pieces, their seeds, their partitions.
struct DualRun
{
  const TriangleMesh& surface;
  const std::vector<int>& face_label;
  const DualAssemblyParams& params;
  std::vector<SubMesh> pieces;
  std::vector<std::vector<double>> density; // per piece vertex (empty = uniform)
  std::vector<std::vector<Vec3>> seeds;
  std::vector<double> spacing; // per piece: sqrt(area / seeds)
  std::vector<PiecePartition> parts;
  std::vector<std::uint8_t> dirty;
  dual_detail::SurfaceIndex index;
};

void validate(const TriangleMesh& surface,
  const std::vector<int>& face_label,
  const std::vector<double>& density,
  const std::vector<std::vector<Vec3>>& seeds,
  const DualAssemblyParams& params)
{
  require_valid_input(surface, "dual assembly");
  if (face_label.size() != surface.n_faces())
  {
    throw InvalidInput("dual assembly: " + std::to_string(face_label.size()) +
      " piece labels for " + std::to_string(surface.n_faces()) + " faces");
  }
  for (int l : face_label)
  {
    if (l < 0 || static_cast<std::size_t>(l) >= seeds.size())
    {
      throw InvalidInput("dual assembly: piece label " + std::to_string(l) + " has no seed list (" +
        std::to_string(seeds.size()) + " given)");
    }
  }
  if (!density.empty() && density.size() != surface.n_vertices())
  {
    throw InvalidInput("dual assembly: the density has " + std::to_string(density.size()) +
      " values for " + std::to_string(surface.n_vertices()) + " vertices");
  }
  if (params.max_rounds < 0 || params.lloyd_iterations < 0)
  {
    throw InvalidInput("dual assembly: max_rounds and lloyd_iterations must be >= 0");
  }
}

// A piece without seeds gets one at the centroid of its face nearest to its own centroid.
void seed_empty_pieces(DualRun& run)
{
  for (std::size_t l = 0; l < run.pieces.size(); ++l)
  {
    const TriangleMesh& m = run.pieces[l].mesh;
    if (!run.seeds[l].empty() || m.triangles.empty())
    {
      continue;
    }
    Vec3 c;
    double area = 0;
    for (std::size_t f = 0; f < m.n_faces(); ++f)
    {
      const double a = face_area(m, f);
      c += a * (m.corner(f, 0) + m.corner(f, 1) + m.corner(f, 2)) / 3.0;
      area += a;
    }
    c = area > 0 ? c / area : m.corner(0, 0);
    Vec3 best = m.corner(0, 0);
    double best_d = -1;
    for (std::size_t f = 0; f < m.n_faces(); ++f)
    {
      const Vec3 g = (m.corner(f, 0) + m.corner(f, 1) + m.corner(f, 2)) / 3.0;
      if (best_d < 0 || squared_distance(g, c) < best_d)
      {
        best_d = squared_distance(g, c);
        best = g;
      }
    }
    run.seeds[l].push_back(best);
  }
}

void update_spacing(DualRun& run)
{
  run.spacing.assign(run.pieces.size(), 0.0);
  for (std::size_t l = 0; l < run.pieces.size(); ++l)
  {
    if (!run.seeds[l].empty())
    {
      run.spacing[l] =
        std::sqrt(surface_area(run.pieces[l].mesh) / static_cast<double>(run.seeds[l].size()));
    }
  }
}

std::vector<std::uint32_t> seed_offsets(const DualRun& run)
{
  std::vector<std::uint32_t> first(run.seeds.size() + 1, 0);
  for (std::size_t l = 0; l < run.seeds.size(); ++l)
  {
    first[l + 1] = first[l] + static_cast<std::uint32_t>(run.seeds[l].size());
  }
  return first;
}

void partition_dirty_pieces(DualRun& run)
{
  for (std::size_t l = 0; l < run.pieces.size(); ++l)
  {
    if (run.dirty[l] && !run.seeds[l].empty())
    {
      run.parts[l] = dual_detail::partition_piece(
        run.pieces[l], static_cast<int>(l), run.seeds[l], run.density[l], run.params.threads);
    }
    run.dirty[l] = 0;
  }
}

// Inserts a seed at every failure (one per piece within a twentieth of its spacing of another
// new or old seed) and nothing else moves: the cells only get smaller, so the refinement
// converges. Marks the pieces that got seeds in \p touched. Returns the seeds inserted.
std::size_t insert_seeds(DualRun& run,
  const std::vector<Failure>& failures,
  std::vector<std::uint8_t>& touched)
{
  std::vector<std::vector<Vec3>> added(run.pieces.size());
  for (const Failure& f : failures)
  {
    const auto l = static_cast<std::size_t>(f.label);
    const double r2 = std::pow(0.05 * run.spacing[l], 2);
    const auto near = [&](const Vec3& p) { return squared_distance(p, f.at) < r2; };
    if (std::none_of(added[l].begin(), added[l].end(), near) &&
      std::none_of(run.seeds[l].begin(), run.seeds[l].end(), near))
    {
      added[l].push_back(f.at);
    }
  }
  std::size_t n = 0;
  for (std::size_t l = 0; l < added.size(); ++l)
  {
    if (!added[l].empty())
    {
      n += added[l].size();
      run.seeds[l].insert(run.seeds[l].end(), added[l].begin(), added[l].end());
      run.dirty[l] = touched[l] = 1;
    }
  }
  return n;
}

TriangleMesh dual_mesh(const DualRun& run, const dual_detail::DualMesh& d)
{
  TriangleMesh m;
  for (const std::vector<Vec3>& s : run.seeds)
  {
    m.points.insert(m.points.end(), s.begin(), s.end());
  }
  m.triangles = d.triangles;
  return m;
}

void record_failures(DualAssemblyResult& r, const dual_detail::DualMesh& d, bool topology_ok)
{
  r.n_nondisk_cells = d.n_nondisk;
  r.n_border_arcs = d.n_border_arcs;
  r.n_nonmanifold_edges = d.n_nonmanifold_edges;
  r.n_nonmanifold_vertices = d.n_nonmanifold_vertices;
  r.n_duplicate_triangles = d.n_duplicates;
  r.n_degenerate_polygons = d.n_degenerate;
  r.n_open_cells = d.n_open_cells;
  r.topology_matches = topology_ok;
  r.messages.clear();
  const auto say = [&](std::size_t n, const char* what)
  {
    if (n > 0)
    {
      r.messages.push_back(std::to_string(n) + " " + what);
    }
  };
  say(d.n_nondisk, "restricted Voronoi cells that are not disks");
  say(d.n_border_arcs, "cells that meet the border of the surface more than once");
  say(d.n_nonmanifold_edges, "non-manifold edges in the dual");
  say(d.n_nonmanifold_vertices, "non-manifold vertices in the dual");
  say(d.n_degenerate, "junctions where a cell appears twice");
  say(d.n_open_cells, "cells not closed off by the dual's triangles");
  if (!topology_ok)
  {
    r.messages.push_back("the dual's topology differs from the surface's");
  }
}

// The certified (or last) dual as the output: vertices projected to S, seeds without a
// triangle dropped, then flips and collapses of poor triangles (the topology is kept).
void finish(DualRun& run, const dual_detail::DualMesh& d, DualAssemblyResult& r)
{
  std::vector<Vec3> seeds;
  std::vector<int> label;
  for (std::size_t l = 0; l < run.seeds.size(); ++l)
  {
    seeds.insert(seeds.end(), run.seeds[l].begin(), run.seeds[l].end());
    label.insert(label.end(), run.seeds[l].size(), static_cast<int>(l));
  }
  const std::vector<Vec3> projected = project_to_surface(run.surface, seeds, run.params.threads);
  std::vector<std::uint32_t> renumber(seeds.size(), kNone);
  stitch_detail::Assembly A;
  for (std::size_t f = 0; f < d.triangles.size(); ++f)
  {
    Triangle t = d.triangles[f];
    for (std::uint32_t& v : t)
    {
      if (renumber[v] == kNone)
      {
        renumber[v] = static_cast<std::uint32_t>(A.points.size());
        A.points.push_back(projected[v]);
        A.vertex_piece.push_back(label[v]);
      }
      v = renumber[v];
    }
    A.add_face(t,
      d.label[f],
      d.kind[f] == DualFaceKind::VoronoiVertex ? StitchFaceKind::Piece
        : d.kind[f] == DualFaceKind::Border    ? StitchFaceKind::Strip
                                               : StitchFaceKind::Connector);
  }
  if (run.params.improve_triangles && r.certified)
  {
    StitchParams sp;
    r.n_collapses = stitch_detail::collapse_needles(A, sp);
    r.n_flips = stitch_detail::flip_stitch_edges(A, sp);
  }
  r.mesh.points = std::move(A.points);
  r.mesh.triangles = std::move(A.triangles);
  r.face_label = std::move(A.face_label);
  r.vertex_label = std::move(A.vertex_piece);
  for (StitchFaceKind k : A.face_kind)
  {
    r.face_kind.push_back(k == StitchFaceKind::Piece ? DualFaceKind::VoronoiVertex
        : k == StitchFaceKind::Connector             ? DualFaceKind::Junction
                                                     : DualFaceKind::Border);
  }
}

// Partitions the pieces whose seeds changed, builds the dual and checks it into r.
dual_detail::DualMesh check(DualRun& run, const TopologyReport& s_topology, DualAssemblyResult& r)
{
  update_spacing(run);
  partition_dirty_pieces(run);
  dual_detail::DualMesh d =
    dual_detail::build_dual(run.surface, run.face_label, run.index, run.parts, seed_offsets(run));
  const bool topology_ok = homeomorphic(analyse_topology(dual_mesh(run, d)), s_topology);
  record_failures(r, d, topology_ok);
  r.certified = topology_ok && d.failures.empty();
  if (std::getenv("KCVT_DUAL_DEBUG2"))
  {
    for (const Failure& f : d.failures)
    {
      std::fprintf(stderr, "  failure piece %d at %g %g %g\n", f.label, f.at.x, f.at.y, f.at.z);
    }
  }
  if (std::getenv("KCVT_DUAL_DEBUG"))
  {
    std::fprintf(stderr,
      "check: %zu failures, nondisk %zu arcs %zu nme %zu nmv %zu open %zu deg %zu topo %d\n",
      d.failures.size(),
      d.n_nondisk,
      d.n_border_arcs,
      d.n_nonmanifold_edges,
      d.n_nonmanifold_vertices,
      d.n_open_cells,
      d.n_degenerate,
      topology_ok ? 1 : 0);
  }
  return d;
}

// The inserted seeds sit where the property failed, not at their cells' centroids: relax
// the pieces that got seeds (Lloyd) and keep the relaxed seeds only if the dual stays
// certified.
void polish(DualRun& run,
  const std::vector<std::uint8_t>& touched,
  const TopologyReport& s_topology,
  DualAssemblyResult& r,
  dual_detail::DualMesh& d)
{
  if (run.params.lloyd_iterations <= 0)
  {
    return;
  }
  const std::vector<std::vector<Vec3>> before = run.seeds;
  for (std::size_t l = 0; l < run.pieces.size(); ++l)
  {
    if (touched[l])
    {
      dual_detail::relax_piece(run.pieces[l],
        run.density[l],
        run.seeds[l],
        run.params.lloyd_iterations,
        run.params.threads);
      run.dirty[l] = 1;
    }
  }
  d = check(run, s_topology, r);
  if (!r.certified)
  {
    run.seeds = before;
    for (std::size_t l = 0; l < run.pieces.size(); ++l)
    {
      run.dirty[l] = run.dirty[l] || touched[l];
    }
    d = check(run, s_topology, r);
  }
  else
  {
    r.relaxed = true;
  }
}

} // namespace

DualAssemblyResult assemble_dual(const TriangleMesh& surface,
  const std::vector<int>& face_label,
  const std::vector<double>& density,
  std::vector<std::vector<Vec3>> seeds,
  const DualAssemblyParams& params)
{
  const auto t0 = detail::Clock::now();
  validate(surface, face_label, density, seeds, params);
  require_manifold(surface, "dual assembly");
  DualRun run{ surface, face_label, params, {}, {}, std::move(seeds), {}, {}, {}, {} };
  const int n_labels = static_cast<int>(run.seeds.size());
  run.pieces = split_by_label(surface, face_label, n_labels);
  for (const SubMesh& p : run.pieces)
  {
    run.density.push_back(density.empty() ? std::vector<double>{} : restrict_to(p, density));
  }
  DualAssemblyResult r;
  for (const auto& s : run.seeds)
  {
    r.n_input_seeds += s.size();
  }
  seed_empty_pieces(run);
  run.index = dual_detail::index_surface(surface);
  if (std::getenv("KCVT_DUAL_DEBUG"))
  {
    for (std::size_t l = 0; l < run.pieces.size(); ++l)
    {
      const TopologyReport t = analyse_topology(run.pieces[l].mesh);
      std::fprintf(stderr,
        "piece %zu: %zu faces, %zu seeds, chi %lld, loops %zu, nmv %zu\n",
        l,
        run.pieces[l].mesh.n_faces(),
        run.seeds[l].size(),
        t.euler_characteristic,
        t.n_boundary_loops,
        t.n_nonmanifold_vertices);
    }
  }
  run.parts.resize(run.pieces.size());
  run.dirty.assign(run.pieces.size(), 1);
  const TopologyReport s_topology = analyse_topology(surface);
  const auto t_refine = detail::Clock::now();
  std::vector<std::uint8_t> touched(run.pieces.size(), 0);
  dual_detail::DualMesh d = check(run, s_topology, r);
  for (int round = 0; !r.certified && round < params.max_rounds && !d.failures.empty(); ++round)
  {
    report_progress(params.progress, 0.1 + 0.05 * round, "dual assembly: closed-ball refinement");
    const std::size_t n = insert_seeds(run, d.failures, touched);
    if (n == 0)
    {
      break;
    }
    r.n_inserted_seeds += n;
    ++r.n_rounds;
    d = check(run, s_topology, r);
  }
  if (r.certified && r.n_inserted_seeds > 0)
  {
    polish(run, touched, s_topology, r, d);
  }
  r.seconds_refinement = detail::seconds_since(t_refine);
  finish(run, d, r);
  r.seconds = detail::seconds_since(t0);
  return r;
}

} // namespace kcvt
