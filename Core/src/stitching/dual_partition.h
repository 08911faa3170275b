// Private interface of the dual assembly (DESIGN §20): one piece's restricted Voronoi
// partition (dual_piece.cpp), the dual of the whole partition and its closed-ball check
// (dual_partition.cpp); assemble_dual() (dual_assembly.cpp) refines until the check holds.
#ifndef KCVT_DUAL_PARTITION_H
#define KCVT_DUAL_PARTITION_H

#include "cvt/border_chains.h"
#include "kcvt/dual_assembly.h"
#include "kcvt/submesh.h"
#include "kcvt/topology.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace kcvt::dual_detail
{

//! A stretch [t0, t1] of an edge of S that is a border of a piece, owned by one cell; t
//! runs from the edge's lower S vertex to its higher one.
struct BorderInterval
{
  std::uint64_t edge = 0;  //!< edge_key of the S vertices
  std::uint32_t facet = 0; //!< the S facet the cell lies on
  std::uint32_t cell = 0;  //!< global seed index
  double t0 = 0, t1 = 0;
};

//! The cell holding corner k of an S facet.
struct CornerCell
{
  std::uint32_t facet = 0;
  int corner = 0;
  std::uint32_t cell = 0;
};

//! A point where the closed-ball property fails, and the piece a seed goes into there.
struct Failure
{
  int label = 0;
  Vec3 at;
  //! A component of a cell apart from its main one: the piece holds two sheets closer than
  //! its cells (what cutting the piece cures; inserting seeds only cures it slowly).
  bool apart = false;
  //! Needed where it is however close to other seeds (a hole smaller than the spacing
  //! needs three cells around it).
  bool exact = false;
  //! Where the seed goes instead when one is already within the refusal radius of \p at (a
  //! cell whose farthest polygon is centred on its own seed).
  Vec3 fallback{};
  bool has_fallback = false;
};

//! What one piece's partition contributes, in the piece's own seed indices.
struct PiecePartition
{
  int label = -1;
  std::vector<Triangle> triangles;    //!< the piece's RDT (Voronoi vertices inside it)
  std::vector<Vec3> triangle_at;      //!< the Voronoi vertex of each
  std::vector<BorderInterval> border; //!< intervals on the piece's border edges
  std::vector<CornerCell> corners;
  std::vector<Vec3> far_point;     //!< per seed: its cell's polygon farthest from it
  std::vector<Vec3> far_corner;    //!< per seed: half way to its cell's farthest corner
  std::vector<std::uint8_t> empty; //!< per seed: its cell misses the piece
  std::vector<Failure> failures;   //!< non-disk cells, duplicated triples, split edges
  std::size_t n_nondisk = 0;
};

//! The restricted Voronoi partition of one piece by its seeds. \p density per piece
//! vertex (empty = uniform).
PiecePartition partition_piece(const SubMesh& piece,
  int label,
  const std::vector<Vec3>& seeds,
  const std::vector<double>& density,
  int threads);

//! Lloyd iterations of a piece's seeds (exact cells); with \p chains (S's border in the
//! piece, may be null), the free seeds whose cells reach S's border are first put on it and
//! the seeds on it slide along it (DESIGN §22).
void relax_piece(const SubMesh& piece,
  const std::vector<double>& density,
  std::vector<Vec3>& seeds,
  int iterations,
  int threads,
  const detail::BorderChains* chains = nullptr);

//! The triangles (corner indices, counter-clockwise) of the junction polygon \p corners
//! (counter-clockwise about \p normal, S's normal at the junction) that maximise the worst
//! triangle's quality, triangles facing away from \p normal and diagonals for which
//! \p edge_exists holds counting as worse than any other (dual_junction.cpp).
std::vector<std::array<std::size_t, 3>> triangulate_junction(const std::vector<Vec3>& corners,
  const Vec3& normal,
  const std::function<bool(std::size_t, std::size_t)>& edge_exists);

//! A piece cut into geodesic clusters (dual_split.cpp).
struct PieceSplit
{
  int n_clusters = 1;
  std::vector<int> face_cluster; //!< per face of the piece
  std::vector<int> seed_cluster; //!< per seed: the cluster of its nearest face
};
//! Cuts \p piece into about seeds / seeds_per_cluster clusters (at least 2 when it has two
//! faces): farthest-point centres, each face to its nearest centre along the surface.
PieceSplit split_piece(const SubMesh& piece,
  const std::vector<Vec3>& seeds,
  std::size_t seeds_per_cluster);

//! What the whole partition's check needs of S, computed once.
struct SurfaceIndex
{
  std::vector<std::uint32_t> fan_offsets, fan;   //!< per vertex: its faces, counter-clockwise
  std::vector<std::uint8_t> fan_is_open;         //!< the vertex is on the border of S
  std::vector<std::uint64_t> border_loop_edges;  //!< S's border edges, loop by loop, in order
  std::vector<std::uint32_t> border_loop_facets; //!< the facet of each
  std::vector<std::uint32_t> border_loop_offsets;
};
SurfaceIndex index_surface(const TriangleMesh& surface);

//! The dual of the partition and what is wrong with it.
struct DualMesh
{
  std::vector<Triangle> triangles;
  std::vector<DualFaceKind> kind;
  std::vector<int> label;  //!< the piece of the point a triangle stands for
  std::vector<int> label2; //!< the other piece at a border point (-1: none)
  std::vector<Vec3> at;    //!< that point
  std::vector<Failure> failures;
  //! Where folds were cancelled: a fold can also be two arcs of one pair of cells around a
  //! handle thinner than a cell, so when the dual's topology differs from S's and nothing
  //! else failed, seeds go there.
  std::vector<Failure> fold_failures;
  std::size_t n_nondisk = 0, n_border_arcs = 0, n_nonmanifold_edges = 0, n_nonmanifold_vertices = 0,
              n_duplicates = 0, n_degenerate = 0, n_open_cells = 0, n_folds = 0;
  //! analyse_topology() of the triangles over the seeds, as the check found it: its
  //! combinatorial counts (components, loops, Euler characteristic, manifold, orientable)
  //! are the dual's whatever the points; the counts that read points (degenerate faces) are
  //! of all points at the origin. The assembly's homeomorphism test reads it instead of
  //! analysing the same triangles again (DESIGN §20, costs).
  TopologyReport topology;
};

//! Assembles the pieces' partitions (pieces[l] of label l, its seeds numbered from
//! first_seed[l] in the dual, at \p seeds) into the dual of the partition of S, and checks it.
DualMesh build_dual(const TriangleMesh& surface,
  const std::vector<int>& face_label,
  const SurfaceIndex& index,
  const std::vector<PiecePartition>& pieces,
  const std::vector<std::uint32_t>& first_seed,
  const std::vector<Vec3>& seeds);

} // namespace kcvt::dual_detail

#endif
