// assemble_dual(): the dual of the piece-restricted Voronoi partition, refined where the
// closed-ball property fails until it holds (DESIGN §20).
#include "kcvt/dual_assembly.h"

#include "kcvt/errors.h"
#include "kcvt/parallel.h"
#include "kcvt/rdt.h"
#include "kcvt/repair.h"
#include "kcvt/topology.h"

#include "cvt/border_cvt.h"
#include "cvt/piece_features.h"
#include "stitching/dual_partition.h"
#include "stitching/stitch_detail.h"
#include "stitching/surface_normals.h"
#include "util/timing.h"

#include <algorithm>
#include <cmath>
#include <exception>
#include <string>

namespace kcvt
{

using detail::SurfaceFeatures;
using dual_detail::Failure;
using dual_detail::PiecePartition;

namespace
{

// The state of the refinement: the pieces, their seeds, their partitions.
struct DualRun
{
  const TriangleMesh& surface;
  std::vector<int> labels; // per face of S: its piece (pieces are split as needed)
  const DualAssemblyParams& params;
  std::vector<SubMesh> pieces;
  std::vector<std::vector<double>> density; // per piece vertex (empty = uniform)
  std::vector<std::vector<Vec3>> seeds;
  std::vector<double> full_density; // per vertex of S (empty = uniform)
  std::vector<double> spacing;      // per piece: sqrt(area / seeds)
  std::vector<PiecePartition> parts;
  std::vector<std::uint8_t> dirty;
  dual_detail::SurfaceIndex index;
  std::vector<int> segment_of;             // per piece: the segment it was cut from
  std::vector<std::uint8_t> failed_before; // per piece: rounds in a row with components apart
  // preserve_boundary: S's border edges, and per piece its part of S's border
  std::vector<std::uint64_t> s_border_keys;
  std::vector<detail::BorderChains> chains;
  // S's feature lines and corners, and the piece that holds each (DESIGN §23.2)
  detail::SurfaceFeatures features;
  detail::SurfaceFeatures::Owners owners;
  // The dual of the last check when it had local failures: not certified whatever its
  // topology, which is judged only if that dual becomes the result (resolve_topology).
  bool topology_pending = false;
  TopologyReport unanalysed;
  std::size_t topology_message_at = 0; // where its message goes in the result's messages

  const detail::BorderChains* chains_of(std::size_t l) const
  {
    return l < chains.size() && !chains[l].empty() ? &chains[l] : nullptr;
  }
  void relax(std::size_t l, int iterations)
  {
    dual_detail::relax_piece(
      pieces[l], density[l], seeds[l], iterations, params.threads, chains_of(l));
  }
  // The chains of piece l (after the piece changed).
  void index_border(std::size_t l)
  {
    if (!params.preserve_boundary && features.empty())
    {
      return;
    }
    chains.resize(std::max(chains.size(), l + 1));
    detail::ChainInput in;
    if (params.preserve_boundary)
    {
      in.free_edges =
        detail::free_border_edges(pieces[l].mesh, pieces[l].vertex_to_parent, s_border_keys);
    }
    in.border = params.preserve_boundary;
    features.of_piece(owners, static_cast<int>(l), pieces[l], in.feature_edges, in.corners);
    chains[l] = detail::BorderChains(pieces[l].mesh, in);
    chains[l].set_end_margin(detail::kChainEndMargin *
      std::sqrt(surface_area(pieces[l].mesh) /
        static_cast<double>(std::max<std::size_t>(seeds[l].size(), 1))));
  }
  // Seeds of the pieces marked in \p which that lie on a feature line or corner another
  // piece holds go to that piece (a cut deals seeds by their nearest face, which on a line
  // between two clusters may be either): one row of seeds per line. Marks the pieces.
  void move_seeds_to_owners(std::vector<std::uint8_t>& which)
  {
    const detail::BorderChains& s_lines = features.lines();
    if (s_lines.empty())
    {
      return;
    }
    const double tol = detail::kOnBorderTolerance * s_lines.diagonal();
    for (std::size_t l = 0; l < which.size(); ++l)
    {
      if (!which[l])
      {
        continue;
      }
      std::vector<Vec3> keep;
      for (const Vec3& x : seeds[l])
      {
        const detail::ChainPosition p = s_lines.locate(x, tol);
        int owner = static_cast<int>(l);
        if (p.valid())
        {
          const std::array<std::uint32_t, 2> e = s_lines.edge_vertices(p);
          owner = s_lines.kind(p.chain) == detail::BorderChains::Kind::Corner
            ? features.corner_owner(owners, e[0])
            : features.edge_owner(owners, e[0], e[1]);
        }
        if (owner < 0 || owner == static_cast<int>(l))
        {
          keep.push_back(x);
          continue;
        }
        seeds[static_cast<std::size_t>(owner)].push_back(x);
        dirty[static_cast<std::size_t>(owner)] = 1;
        which.resize(std::max(which.size(), static_cast<std::size_t>(owner) + 1), 0);
      }
      seeds[l] = std::move(keep);
    }
  }
  // Who holds each feature edge and corner after pieces were cut (the lowest segment, then
  // the lowest piece); the pieces that lost or gained one are marked in \p changed.
  void update_owners(std::vector<std::uint8_t>& changed)
  {
    if (features.empty())
    {
      return;
    }
    const SurfaceFeatures::Owners now = features.owners(labels, segment_of);
    changed.resize(pieces.size(), 0);
    const auto mark = [&](const std::vector<int>& a, const std::vector<int>& b)
    {
      for (std::size_t i = 0; i < a.size(); ++i)
      {
        if (i >= b.size() || a[i] != b[i])
        {
          for (int l : { a[i], i < b.size() ? b[i] : -1 })
          {
            if (l >= 0 && static_cast<std::size_t>(l) < changed.size())
            {
              changed[static_cast<std::size_t>(l)] = 1;
            }
          }
        }
      }
    };
    mark(now.edge, owners.edge);
    mark(now.corner, owners.corner);
    owners = now;
  }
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
  if (params.max_rounds < 0 || params.lloyd_iterations < 0 || !(params.max_inserted_fraction >= 0))
  {
    throw InvalidInput(
      "dual assembly: max_rounds, lloyd_iterations and max_inserted_fraction must be >= 0");
  }
  require_feature_indices(surface, params.feature_edges, params.feature_corners, "dual assembly");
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

// One piece on all threads, several side by side on one thread each (a partition does not
// depend on the thread count, so neither does the result). A failure is rethrown as the
// serial loop would: the lowest piece's.
void partition_dirty_pieces(DualRun& run)
{
  std::vector<std::size_t> todo;
  for (std::size_t l = 0; l < run.pieces.size(); ++l)
  {
    if (run.dirty[l] && !run.seeds[l].empty())
    {
      todo.push_back(l);
    }
  }
  const int inner = todo.size() > 1 ? 1 : run.params.threads;
  std::vector<std::exception_ptr> error(todo.size());
  parallel_for(
    todo.size(),
    todo.size() > 1 ? run.params.threads : 1,
    [&](std::size_t i)
    {
      const std::size_t l = todo[i];
      try
      {
        run.parts[l] = dual_detail::partition_piece(
          run.pieces[l], static_cast<int>(l), run.seeds[l], run.density[l], inner);
      }
      catch (...)
      {
        error[i] = std::current_exception();
      }
    },
    1);
  std::fill(run.dirty.begin(), run.dirty.end(), 0);
  for (const std::exception_ptr& e : error)
  {
    if (e)
    {
      std::rethrow_exception(e);
    }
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
    const double r2 = std::pow((f.exact ? 1e-4 : 0.05) * run.spacing[l], 2);
    const auto free = [&](const Vec3& at)
    {
      const auto near = [&](const Vec3& p) { return squared_distance(p, at) <= r2; };
      return std::none_of(added[l].begin(), added[l].end(), near) &&
        std::none_of(run.seeds[l].begin(), run.seeds[l].end(), near);
    };
    if (free(f.at))
    {
      added[l].push_back(f.at);
    }
    else if (f.has_fallback && free(f.fallback))
    {
      added[l].push_back(f.fallback);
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

constexpr const char* kTopologyDiffers = "the dual's topology differs from the surface's";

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
    r.messages.push_back(kTopologyDiffers);
  }
}

// Topology-keeping clean-up of the dual's triangles (DESIGN §20.8), in rounds until nothing
// changes: a relaxation of every vertex (a move is kept where it raises the worst angle
// around and keeps Q, or leaves fewer triangles facing away from S), needle collapses, then
// flips, judged against S's normals so that pairs folded onto each other are undone.
void improve_triangles(stitch_detail::Assembly& A,
  const TriangleMesh& surface,
  const detail::BorderChains* slide,
  const detail::BorderChains& lines,
  std::size_t target_vertices,
  DualAssemblyResult& r)
{
  constexpr int kRounds = 4;
  const stitch_detail::SurfaceNormals normals(surface);
  const StitchParams sp;
  for (int round = 0; round < kRounds; ++round)
  {
    // A border vertex that could not go onto S's border (a face would have turned) may now:
    // the last round's moves changed its fan. Another round polishes where it went.
    const std::size_t onto_border = slide && round > 0
      ? stitch_detail::move_border_vertices_onto_border(*slide, A.points, A.triangles)
      : 0;
    r.n_border_vertices_moved += onto_border;
    // What stays off it between two vertices on it is a notch: fill it (a topological move:
    // any move of the vertex onto S's border would fold a face).
    const std::size_t notches = slide ? stitch_detail::fill_border_notches(*slide, normals, A) : 0;
    r.n_border_notches += notches;
    // Every vertex may move (the stitcher's relaxation moves those of stitch faces only).
    const std::vector<StitchFaceKind> before = A.face_kind;
    std::fill(A.face_kind.begin(), A.face_kind.end(), StitchFaceKind::Strip);
    stitch_detail::relax_stitch_vertices(A, surface, 3, slide, &normals, &lines);
    A.face_kind = before;
    stitch_detail::optimize_poor_fans(A, normals, &lines);
    // Caps along the lines only once the flips had their turn (a flip keeps the vertices).
    const std::size_t collapses = stitch_detail::collapse_needles(A, sp, true, round > 0);
    if (collapses > 0)
    {
      stitch_detail::lock_feature_vertices(lines, A); // the vertices were renumbered
    }
    // Below the count asked for (the refinement took fewer seeds than the budget loop
    // expected, or needles were collapsed): split the longest edges.
    const std::size_t splits = A.points.size() < target_vertices
      ? stitch_detail::split_long_edges(A, normals, target_vertices - A.points.size())
      : 0;
    const std::size_t flips = stitch_detail::flip_stitch_edges(A, sp, &normals);
    r.n_collapses += collapses;
    r.n_splits += splits;
    r.n_flips += flips;
    if (collapses + splits + flips + onto_border + notches == 0)
    {
      break;
    }
  }
  // The edges along the creases that the rounds' flips left crossed (DESIGN §23.9).
  r.n_line_edge_flips = stitch_detail::restore_line_edges(A, normals);
  // Last, the poor triangles left get their longest edge split where that makes them
  // better, and the fans are optimised again: neither step lowers the worst Q. (No flips
  // after them: a flip judged against S's normal near a crease may lower it, DESIGN §20.8.1.) They
  // may spend 1 % of the count asked for, never beyond the 2 % the count promises.
  if (target_vertices > 0)
  {
    const double n = static_cast<double>(target_vertices);
    const auto limit = std::min(A.points.size() + static_cast<std::size_t>(std::ceil(0.01 * n)),
      static_cast<std::size_t>(std::floor(1.02 * n)));
    if (limit > A.points.size())
    {
      const std::size_t splits =
        stitch_detail::split_poor_triangles(A, normals, lines, limit - A.points.size());
      if (splits > 0)
      {
        stitch_detail::optimize_poor_fans(A, normals, &lines);
      }
      r.n_quality_splits = splits;
    }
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
        A.vertex_piece.push_back(run.segment_of[static_cast<std::size_t>(label[v])]);
      }
      v = renumber[v];
    }
    A.add_face(t,
      run.segment_of[static_cast<std::size_t>(d.label[f])],
      d.kind[f] == DualFaceKind::VoronoiVertex ? StitchFaceKind::Piece
        : d.kind[f] == DualFaceKind::Border    ? StitchFaceKind::Strip
                                               : StitchFaceKind::Connector);
  }
  // preserve_boundary: a dual vertex on a border edge whose seed is not on S's border (a
  // seed inserted near it, whose cell reaches it) goes onto it, and the relaxation slides
  // the border vertices along S's border.
  const detail::BorderChains border = run.params.preserve_boundary
    ? detail::BorderChains(run.surface, detail::ChainInput{})
    : detail::BorderChains();
  const detail::BorderChains* slide = border.empty() ? nullptr : &border;
  r.n_border_vertices_moved =
    stitch_detail::move_border_vertices_onto_border(border, A.points, A.triangles);
  // The vertices on S's feature lines stay there (by position, lock_feature_vertices).
  const detail::BorderChains& lines = run.features.lines();
  A.s_knots = run.params.feature_knots;
  std::sort(A.s_knots.begin(), A.s_knots.end());
  stitch_detail::lock_feature_vertices(lines, A);
  if (run.params.improve_triangles)
  {
    // Splits keep the topology: they need the dual to be homeomorphic to S, not certified.
    improve_triangles(
      A, run.surface, slide, lines, r.topology_matches ? run.params.target_vertices : 0, r);
  }
  r.n_feature_vertices = static_cast<std::size_t>(
    std::count_if(A.locked.begin(), A.locked.end(), [](std::uint8_t k) { return k != 0; }));
  r.mesh.points = std::move(A.points);
  r.mesh.triangles = std::move(A.triangles);
  r.face_label = std::move(A.face_label);
  r.vertex_label = std::move(A.vertex_piece);
  for (std::uint8_t k : A.locked)
  {
    r.feature_vertex.push_back(k != 0 ? 1 : 0);
  }
  for (StitchFaceKind k : A.face_kind)
  {
    r.face_kind.push_back(k == StitchFaceKind::Piece ? DualFaceKind::VoronoiVertex
        : k == StitchFaceKind::Connector             ? DualFaceKind::Junction
                                                     : DualFaceKind::Border);
  }
}

// A piece whose cells have components apart has two
// sheets closer than its cells (each new cell reaches across again): it is cut into geodesic
// clusters (split_piece), each a piece of its own with the seeds on it, and its failures of this
// round are dropped (the cut is its refinement). Returns the pieces cut.
std::size_t split_failing_pieces(DualRun& run,
  std::vector<Failure>& failures,
  std::vector<std::uint8_t>& touched)
{
  const std::size_t n_pieces = run.pieces.size();
  std::vector<std::uint8_t> failing(n_pieces, 0);
  for (const Failure& f : failures)
  {
    failing[static_cast<std::size_t>(f.label)] |= f.apart ? 1 : 0;
  }
  std::vector<std::uint8_t> cut(n_pieces, 0);
  std::size_t n_cut = 0;
  for (std::size_t l = 0; l < n_pieces; ++l)
  {
    if (!failing[l] || run.pieces[l].mesh.n_faces() < 2 || run.params.seeds_per_cluster == 0)
    {
      continue;
    }
    const dual_detail::PieceSplit split =
      dual_detail::split_piece(run.pieces[l], run.seeds[l], run.params.seeds_per_cluster);
    if (split.n_clusters < 2)
    {
      continue;
    }
    cut[l] = 1;
    ++n_cut;
    const SubMesh old = std::move(run.pieces[l]);
    const std::vector<Vec3> old_seeds = std::move(run.seeds[l]);
    std::vector<int> label(static_cast<std::size_t>(split.n_clusters));
    label[0] = static_cast<int>(l);
    for (int k = 1; k < split.n_clusters; ++k)
    {
      label[static_cast<std::size_t>(k)] = static_cast<int>(run.pieces.size());
      run.pieces.emplace_back();
      run.seeds.emplace_back();
      run.density.emplace_back();
      run.parts.emplace_back();
      run.dirty.push_back(1);
      touched.push_back(1);
      run.segment_of.push_back(run.segment_of[l]);
    }
    std::vector<std::vector<std::uint32_t>> faces(label.size());
    for (std::size_t f = 0; f < old.mesh.n_faces(); ++f)
    {
      const auto k = static_cast<std::size_t>(split.face_cluster[f]);
      faces[k].push_back(old.face_to_parent[f]);
      run.labels[old.face_to_parent[f]] = label[k];
    }
    for (std::size_t i = 0; i < old_seeds.size(); ++i)
    {
      run.seeds[static_cast<std::size_t>(label[static_cast<std::size_t>(split.seed_cluster[i])])]
        .push_back(old_seeds[i]);
    }
    for (std::size_t k = 0; k < label.size(); ++k)
    {
      const auto nl = static_cast<std::size_t>(label[k]);
      run.pieces[nl] = extract_faces(run.surface, faces[k]);
      run.density[nl] = run.full_density.empty() ? std::vector<double>{}
                                                 : restrict_to(run.pieces[nl], run.full_density);
      run.dirty[nl] = touched[nl] = 1;
    }
  }
  // The chains of the clusters, and of the pieces that lost or gained a feature line.
  std::vector<std::uint8_t> reindex(run.pieces.size(), 0);
  for (std::size_t l = 0; l < run.pieces.size(); ++l)
  {
    reindex[l] = l >= n_pieces || cut[l] ? 1 : 0;
  }
  if (n_cut > 0)
  {
    run.update_owners(reindex);
    run.move_seeds_to_owners(reindex);
  }
  for (std::size_t l = 0; l < run.pieces.size(); ++l)
  {
    if (reindex[l])
    {
      run.index_border(l);
      run.dirty[l] = touched[l] = 1;
    }
  }
  // Rounds in a row with components apart, per piece (a cut piece starts again).
  run.failed_before.resize(run.pieces.size(), 0);
  for (std::size_t l = 0; l < run.pieces.size(); ++l)
  {
    const bool apart_now = l < n_pieces && failing[l] && !cut[l];
    run.failed_before[l] =
      apart_now ? static_cast<std::uint8_t>(std::min(run.failed_before[l] + 1, 100)) : 0;
  }
  failures.erase(std::remove_if(failures.begin(),
                   failures.end(),
                   [&](const Failure& f)
                   { return static_cast<std::size_t>(f.label) < n_pieces && cut[f.label]; }),
    failures.end());
  if (n_cut > 0)
  {
    seed_empty_pieces(run);
  }
  // A cluster along S's border may hold none of the piece's border seeds: its border cells'
  // seeds go onto the border (preserve_boundary), and onto the feature lines it holds.
  for (std::size_t l = 0; l < run.pieces.size(); ++l)
  {
    if (reindex[l] && run.chains_of(l))
    {
      run.relax(l, 1);
    }
  }
  return n_cut;
}

// Partitions the pieces whose seeds changed, builds the dual and checks it into r.
dual_detail::DualMesh check(DualRun& run, const TopologyReport& s_topology, DualAssemblyResult& r)
{
  update_spacing(run);
  partition_dirty_pieces(run);
  std::vector<Vec3> all_seeds;
  for (const std::vector<Vec3>& x : run.seeds)
  {
    all_seeds.insert(all_seeds.end(), x.begin(), x.end());
  }
  dual_detail::DualMesh d = dual_detail::build_dual(
    run.surface, run.labels, run.index, run.parts, seed_offsets(run), all_seeds);
  // The topology only decides between certified and the folds when nothing local failed;
  // else it is analysed only if this dual is the last (resolve_topology).
  run.topology_pending = !d.failures.empty();
  bool topology_ok = true;
  if (run.topology_pending)
  {
    run.unanalysed = d.topology;
  }
  else
  {
    topology_ok = homeomorphic(d.topology, s_topology);
  }
  record_failures(r, d, topology_ok);
  run.topology_message_at = r.messages.size();
  r.certified = topology_ok && d.failures.empty();
  if (!topology_ok && d.failures.empty())
  { // nothing local failed: suspect the folds (a handle thinner than the cells around it)
    d.failures = d.fold_failures;
  }
  return d;
}

// The topology of the last check's dual when check() left it for later: what
// record_failures() would have said, in the same place among the messages.
void resolve_topology(DualRun& run, const TopologyReport& s_topology, DualAssemblyResult& r)
{
  if (!run.topology_pending)
  {
    return;
  }
  run.topology_pending = false;
  r.topology_matches = homeomorphic(run.unanalysed, s_topology);
  if (!r.topology_matches)
  {
    r.messages.insert(
      r.messages.begin() + static_cast<std::ptrdiff_t>(run.topology_message_at), kTopologyDiffers);
  }
  run.unanalysed = TopologyReport();
}

// The certified state polish() goes back to when a relaxation breaks the property: the same
// seeds give the same partitions, so it is restored rather than checked again.
struct CertifiedState
{
  std::vector<std::size_t> pieces;
  std::vector<std::vector<Vec3>> seeds;
  std::vector<PiecePartition> parts;
  dual_detail::DualMesh d;
  DualAssemblyResult r;

  CertifiedState(const DualRun& run,
    std::vector<std::size_t> which,
    const dual_detail::DualMesh& dual,
    const DualAssemblyResult& result)
    : pieces(std::move(which))
    , d(dual)
    , r(result)
  {
    for (std::size_t l : pieces)
    {
      seeds.push_back(run.seeds[l]);
      parts.push_back(run.parts[l]);
    }
  }
  void restore(DualRun& run, dual_detail::DualMesh& dual, DualAssemblyResult& result) const
  {
    for (std::size_t i = 0; i < pieces.size(); ++i)
    {
      run.seeds[pieces[i]] = seeds[i];
      run.parts[pieces[i]] = parts[i];
      run.dirty[pieces[i]] = 0;
    }
    run.topology_pending = false;
    dual = d;
    result = r;
  }
};

// Relaxes the pieces \p which from \p from (their seeds in a CertifiedState) by \p iterations
// and checks; the dual and the result are the check's. Returns whether it is certified.
bool relax_and_check(DualRun& run,
  const CertifiedState& from,
  int iterations,
  const TopologyReport& s_topology,
  DualAssemblyResult& r,
  dual_detail::DualMesh& d)
{
  for (std::size_t i = 0; i < from.pieces.size(); ++i)
  {
    const std::size_t l = from.pieces[i];
    run.seeds[l] = from.seeds[i];
    run.relax(l, iterations);
    run.dirty[l] = 1;
  }
  d = check(run, s_topology, r);
  return r.certified;
}

// The pieces polish() relaxes together before it tries them one at a time (DESIGN §20.3).
constexpr std::size_t kPolishGroup = 4;

// The inserted seeds sit where the property failed, not at their cells' centroids: relax
// the pieces that got seeds (Lloyd) and keep the relaxed seeds only if the dual stays
// certified. A group of kPolishGroup pieces is relaxed at once first: most relaxations keep
// the property (ChineseDragon-10kv: 385 of 420), so one check does for the group; when it
// fails, each piece of the group is tried alone, as the group's pieces would be without it.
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
  std::vector<std::size_t> todo;
  for (std::size_t l = 0; l < run.pieces.size(); ++l)
  {
    if (touched[l])
    {
      todo.push_back(l);
    }
  }
  for (std::size_t g = 0; g < todo.size(); g += kPolishGroup)
  {
    const std::vector<std::size_t> group(todo.begin() + static_cast<std::ptrdiff_t>(g),
      todo.begin() + static_cast<std::ptrdiff_t>(std::min(todo.size(), g + kPolishGroup)));
    if (group.size() > 1)
    {
      const CertifiedState before(run, group, d, r);
      if (relax_and_check(run, before, run.params.lloyd_iterations, s_topology, r, d))
      {
        r.relaxed = true;
        continue;
      }
      before.restore(run, d, r);
    }
    // One piece at a time, so that a piece whose relaxation breaks the property does not
    // keep the others from being relaxed: the full relaxation, else a single iteration,
    // else none.
    for (std::size_t l : group)
    {
      const CertifiedState before(run, { l }, d, r);
      if (relax_and_check(run, before, run.params.lloyd_iterations, s_topology, r, d) ||
        (run.params.lloyd_iterations != 1 && relax_and_check(run, before, 1, s_topology, r, d)))
      {
        r.relaxed = true;
        continue;
      }
      before.restore(run, d, r);
    }
  }
}

// The seeds the refinement may insert: max_inserted_fraction of those given, and with
// budget_up_to_input at least as many as S has vertices beyond them (a dual with more
// vertices than S is no coarser than S itself; below that, a surface with more handles or
// components than N seeds can carry gets the seeds it needs, reported as MinimumSamples).
double insertion_budget(const TriangleMesh& surface,
  const DualAssemblyResult& r,
  const DualAssemblyParams& params)
{
  const double given = static_cast<double>(r.n_input_seeds);
  const double fraction = params.max_inserted_fraction * given;
  return params.budget_up_to_input
    ? std::max(fraction, static_cast<double>(surface.n_vertices()) - given)
    : fraction;
}

// Rounds go on up to max_rounds, and beyond while they make progress: fewer failures than
// kProgressWindow rounds before, up to kRoundsCap times max_rounds (cheese at N = 3000 was
// one handle short after 30 rounds). The insertion budget still bounds them.
bool more_rounds(const DualAssemblyParams& params,
  int round,
  const std::vector<std::size_t>& failures_per_round)
{
  constexpr std::size_t kProgressWindow = 10;
  constexpr int kRoundsCap = 4;
  if (round < params.max_rounds)
  {
    return true;
  }
  const std::size_t n = failures_per_round.size();
  return round < kRoundsCap * params.max_rounds && n > kProgressWindow &&
    failures_per_round[n - 1] < failures_per_round[n - 1 - kProgressWindow];
}

// One refinement from the given seeds; split: cut pieces whose cells reach another sheet
// (§20.4) instead of inserting seeds there.
DualAssemblyResult refine(const TriangleMesh& surface,
  const std::vector<int>& face_label,
  const std::vector<double>& density,
  std::vector<std::vector<Vec3>> seeds,
  const DualAssemblyParams& params,
  const TopologyReport& s_topology,
  const dual_detail::SurfaceIndex& index)
{
  DualRun run{ surface,
    face_label,
    params,
    {},
    {},
    std::move(seeds),
    {},
    {},
    {},
    {},
    index,
    {},
    {},
    {},
    {},
    {},
    {},
    false,
    {},
    0 };
  const int n_labels = static_cast<int>(run.seeds.size());
  run.full_density = density;
  run.pieces = split_by_label(surface, face_label, n_labels);
  for (const SubMesh& p : run.pieces)
  {
    run.density.push_back(density.empty() ? std::vector<double>{} : restrict_to(p, density));
  }
  if (params.preserve_boundary)
  {
    run.s_border_keys = detail::border_edge_keys(surface);
  }
  if (!params.feature_edges.empty() || !params.feature_corners.empty())
  {
    run.features = SurfaceFeatures(surface, params.feature_edges, params.feature_corners);
    run.owners = run.features.owners(run.labels); // the same as PiecewiseCVTParams' owners
  }
  for (std::size_t l = 0; l < run.pieces.size(); ++l)
  {
    run.index_border(l);
  }
  DualAssemblyResult r;
  for (const auto& s : run.seeds)
  {
    r.n_input_seeds += s.size();
  }
  seed_empty_pieces(run);
  run.parts.resize(run.pieces.size());
  run.dirty.assign(run.pieces.size(), 1);
  run.segment_of.resize(run.pieces.size());
  for (std::size_t l = 0; l < run.pieces.size(); ++l)
  {
    run.segment_of[l] = static_cast<int>(l);
  }
  run.failed_before.assign(run.pieces.size(), 0);
  const auto t_refine = detail::Clock::now();
  std::vector<std::uint8_t> touched(run.pieces.size(), 0);
  dual_detail::DualMesh d = check(run, s_topology, r);
  std::vector<std::size_t> failures_per_round{ d.failures.size() };
  for (int round = 0;
       !r.certified && !d.failures.empty() && more_rounds(params, round, failures_per_round);
       ++round)
  {
    report_progress(params.progress, 0.1 + 0.05 * round, "dual assembly: closed-ball refinement");
    if (static_cast<double>(r.n_inserted_seeds) > insertion_budget(surface, r, params))
    {
      r.messages.push_back("the refinement stopped at its budget of " +
        std::to_string(r.n_inserted_seeds) +
        " inserted seeds (max_inserted_fraction, or the input's vertex count)");
      break;
    }
    // What finish() needs of the last checked state, should the next check fail.
    const std::vector<std::vector<Vec3>> checked_seeds = run.seeds;
    const std::vector<int> checked_segment_of = run.segment_of;
    std::vector<Failure> failures = d.failures;
    const std::size_t n_split = split_failing_pieces(run, failures, touched);
    r.n_split_pieces += n_split;
    const std::size_t n = insert_seeds(run, failures, touched);
    if (n == 0 && n_split == 0)
    { // every failure sits on a seed already: move the seeds of those pieces instead
      if (params.lloyd_iterations == 0)
      {
        break;
      }
      for (const Failure& f : d.failures)
      {
        const auto l = static_cast<std::size_t>(f.label);
        if (!run.dirty[l])
        {
          run.relax(l, 1);
          run.dirty[l] = touched[l] = 1;
        }
      }
    }
    r.n_inserted_seeds += n;
    ++r.n_rounds;
    if (params.relax_during_refinement)
    {
      for (std::size_t l = 0; l < run.pieces.size(); ++l)
      {
        if (run.dirty[l])
        {
          run.relax(l, 1);
        }
      }
    }
    try
    {
      d = check(run, s_topology, r);
      failures_per_round.push_back(d.failures.size());
    }
    catch (const Aborted&)
    {
      throw;
    }
    catch (const Error& e)
    { // an error of the partition (degenerate seeds): keep the last checked state
      run.seeds = checked_seeds;
      run.segment_of = checked_segment_of;
      r.certified = false;
      r.messages.push_back(std::string("the refinement stopped: ") + e.what());
      break;
    }
  }
  resolve_topology(run, s_topology, r);
  if (r.certified && r.n_inserted_seeds > 0)
  {
    polish(run, touched, s_topology, r, d);
  }
  r.seconds_refinement = detail::seconds_since(t_refine);
  finish(run, d, r);
  return r;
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
  const TopologyReport s_topology = analyse_topology(surface);
  const dual_detail::SurfaceIndex index = dual_detail::index_surface(surface);
  // Inserting seeds first; where that is not certified and cutting is on, again from the
  // same seeds with the cuts of §20.4, and the better of the two (certified, else
  // homeomorphic, else the first).
  // The first attempt keeps to max_inserted_fraction, so that a piece that needs cutting is
  // cut rather than filled with seeds; the last one may go up to S's vertex count.
  DualAssemblyParams no_cut = params;
  no_cut.seeds_per_cluster = 0;
  no_cut.budget_up_to_input = params.budget_up_to_input && params.seeds_per_cluster == 0;
  DualAssemblyResult r = refine(surface, face_label, density, seeds, no_cut, s_topology, index);
  if (!r.certified && params.seeds_per_cluster > 0)
  {
    DualAssemblyResult cut =
      refine(surface, face_label, density, std::move(seeds), params, s_topology, index);
    const bool cut_homeo = homeomorphic(analyse_topology(cut.mesh), s_topology);
    const bool r_homeo = homeomorphic(analyse_topology(r.mesh), s_topology);
    if (cut.certified || (cut_homeo && !r_homeo))
    {
      cut.seconds_refinement += r.seconds_refinement;
      r = std::move(cut);
    }
  }
  r.seconds = detail::seconds_since(t0);
  return r;
}

} // namespace kcvt
