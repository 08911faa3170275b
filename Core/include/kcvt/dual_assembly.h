#ifndef KCVT_DUAL_ASSEMBLY_H
#define KCVT_DUAL_ASSEMBLY_H
//! \file dual_assembly.h
//! \brief The remeshed pieces as one surface without stitching: the dual of the
//! piece-restricted Voronoi partition of S, refined until it has the closed-ball property
//! (DESIGN §20).
//!
//! Every seed belongs to one piece M_i and owns the points of M_i nearer to it than to the
//! other seeds of M_i. These cells partition the whole surface S. Their dual has a vertex
//! per seed, a triangle per point where three cells meet (a Voronoi vertex inside a piece,
//! a bisector of one piece crossing its border with another piece) and a polygon per mesh
//! vertex where more cells meet (a junction of pieces). When the partition has the
//! closed-ball property (every cell a closed disk, two cells meet in one arc or not at all,
//! a cell meets the border of S in one arc or not at all: Edelsbrunner and Shah 1997, in
//! its cell-complex form), this dual is homeomorphic to S. Where the property fails, a seed
//! is inserted at the failure, the piece is relaxed (Lloyd) and the dual is rebuilt, until
//! it holds or the round budget is spent; the result says which.

#include "kcvt/features.h"
#include "kcvt/mesh.h"
#include "kcvt/progress.h"

#include <cstdint>
#include <string>
#include <vector>

namespace kcvt
{

//! Parameters of assemble_dual().
struct DualAssemblyParams
{
  //! Refinement rounds at most (each inserts a seed at every failure found, or cuts the
  //! piece, see seeds_per_cluster), and beyond while the failures keep falling (fewer than
  //! 10 rounds before), up to 4 times this. Default 30. \pre >= 0.
  int max_rounds = 30;
  //! A piece where a cell has a component apart from its main one (two sheets of the piece
  //! are closer than its cells: a seed inserted there would reach across again) is cut, in
  //! place of inserting seeds there, into geodesic clusters
  //! of about this many seeds, each then a piece of its own: no cell can reach a sheet that
  //! is near in space but far along the surface. 0 = never cut. Default 8.
  std::size_t seeds_per_cluster = 8;
  //! The refinement stops (uncertified, and says so) before it inserts more than this
  //! fraction of the seeds given (but see budget_up_to_input). Default 1. \pre >= 0.
  double max_inserted_fraction = 1.0;
  //! The budget of the last attempt (the one that cuts pieces, or the only one when
  //! seeds_per_cluster is 0) is at least S's vertex count minus the seeds given: a surface
  //! with more handles or components than the seeds can carry gets the seeds it needs, up
  //! to a dual as fine as S itself. Default true.
  bool budget_up_to_input = true;
  //! The refinement only inserts seeds (nothing moves, so the cells only shrink and it
  //! converges); once certified, the pieces that got seeds are relaxed by this many Lloyd
  //! iterations, kept only if the dual stays certified. Default 3. \pre >= 0.
  int lloyd_iterations = 3;
  //! One Lloyd iteration of the pieces that got seeds after each round (the refinement may
  //! then oscillate; without it, inserted seeds can sit in awkward places). Default false.
  bool relax_during_refinement = false;
  //! Improve the triangles of the dual, topology kept (DESIGN §20.8): rounds of relaxation,
  //! needle collapses, splits up to target_vertices and edge flips, judged against S's
  //! normals (folded pairs are undone). Default true.
  bool improve_triangles = true;
  //! With improve_triangles, a dual homeomorphic to S (certified or not) with fewer vertices than
  //! this has its longest edges split (midpoints projected onto S; the topology does not change)
  //! until it has this many. 0 = off (the default); remesh() sets it to N.
  std::size_t target_vertices = 0;
  //! Keep the input's border (DESIGN §22): seeds on S's border stay on it when pieces are
  //! relaxed (they slide along it), and a dual vertex on a border edge whose seed is not on
  //! S's border is moved to the nearest point of it. Default true.
  bool preserve_boundary = true;
  //! Sharp creases and corners of S to keep (DESIGN §23), in S's vertex indices, as given to
  //! the pieces' CVT (PiecewiseCVTParams::feature_edges): each goes to one piece (of those
  //! whose faces touch it, the lowest segment), whose seeds on it slide along it only when
  //! the piece is relaxed; the dual's vertices on them stay there through the clean-up
  //! (no relaxation, collapse onto them only, no flip or split of an edge between two of
  //! them). Default none.
  std::vector<MeshEdge> feature_edges;
  std::vector<std::uint32_t> feature_corners;
  //! The corners of feature_corners that are knots (FeatureSet::knots, bends of a line,
  //! DESIGN §23.10): never moved, like a corner, but the clean-up may merge them away like
  //! any vertex on a line. Default none.
  std::vector<std::uint32_t> feature_knots;
  int threads = 0; //!< Worker threads (0 = all); the result does not depend on it.
  ProgressCallback progress;
};

//! What kind of point of the partition a dual triangle stands for.
enum class DualFaceKind : std::uint8_t
{
  VoronoiVertex = 0, //!< three cells of one piece meet inside it
  Border = 1,        //!< a bisector of one piece meets the border with another piece
  Junction = 2       //!< a mesh vertex where pieces meet (a polygon, triangulated)
};

//! Result of assemble_dual().
struct DualAssemblyResult
{
  //! The dual, its vertices the seeds projected to S (seeds whose cell is empty left out).
  TriangleMesh mesh;
  std::vector<int> face_label;         //!< a piece of each face (its first cell's)
  std::vector<DualFaceKind> face_kind; //!< per face
  std::vector<int> vertex_label;       //!< the piece of each vertex
  bool certified = false;              //!< the closed-ball property held in the last round
  int n_rounds = 0;                    //!< refinement rounds that inserted seeds
  bool relaxed = false;                //!< the relaxation after the refinement was kept
  std::size_t n_input_seeds = 0;       //!< seeds given
  std::size_t n_inserted_seeds = 0;    //!< seeds the refinement inserted
  std::size_t n_split_pieces = 0;      //!< pieces the refinement cut into clusters
  std::size_t n_splits = 0;            //!< edges split to reach target_vertices
  std::size_t n_quality_splits = 0;    //!< edges of poor triangles split (DESIGN §20.8.3)
  std::size_t n_border_notches = 0;    //!< faces added in notches of the border (§22.5)
  //! Failures of the last round (all 0 when certified).
  std::size_t n_nondisk_cells = 0;     //!< cells that are not disks (in their piece)
  std::size_t n_border_arcs = 0;       //!< extra arcs of cells along the border of S
  std::size_t n_nonmanifold_edges = 0; //!< dual edges with more than two triangles
  std::size_t n_nonmanifold_vertices = 0;
  std::size_t n_duplicate_triangles = 0;
  std::size_t n_degenerate_polygons = 0; //!< junctions where a cell appears twice
  //! Cells without a triangle, or on a dual edge of one triangle away from S's border.
  std::size_t n_open_cells = 0;
  bool topology_matches = false;            //!< the dual's invariants equal S's
  std::size_t n_flips = 0, n_collapses = 0; //!< improve_triangles (see also n_splits)
  //! Border vertices of the dual moved onto S's border (preserve_boundary).
  std::size_t n_border_vertices_moved = 0;
  //! Vertices of the result on S's feature lines and corners (feature_edges, _corners).
  std::size_t n_feature_vertices = 0;
  //! Flips after the clean-up that gave two consecutive vertices of a feature line their
  //! edge along it (DESIGN §23.9).
  std::size_t n_line_edge_flips = 0;
  //! Per vertex of mesh, when there are features: 1 on S's feature lines and corners.
  std::vector<std::uint8_t> feature_vertex;
  std::vector<std::string> messages; //!< what the last round found, one line each
  double seconds = 0, seconds_refinement = 0;
};

//! The dual of the piece-restricted Voronoi partition of \p surface (pieces by
//! \p face_label, 0..n-1), with seeds[l] the seeds of piece l (the pieces' CVT result),
//! refined to the closed-ball property. \p density: rho per vertex of S (empty = uniform),
//! used by the relaxation. A piece without seeds gets one (at its face nearest to its
//! centroid). \pre surface valid and manifold, face_label one label >= 0 per face,
//! seeds.size() > max label; InvalidInput otherwise.
DualAssemblyResult assemble_dual(const TriangleMesh& surface,
  const std::vector<int>& face_label,
  const std::vector<double>& density,
  std::vector<std::vector<Vec3>> seeds,
  const DualAssemblyParams& params = {});

} // namespace kcvt

#endif
