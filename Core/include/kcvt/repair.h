#ifndef KCVT_REPAIR_H
#define KCVT_REPAIR_H
//! \file repair.h
//! \brief Optional repair of a broken input with CGAL Polygon Mesh Processing (DESIGN §19):
//! remove degenerate faces, cut non-manifold edges and vertices apart, stitch coincident
//! borders, orient every component consistently and closed ones outward.

#include "kcvt/mesh.h"
#include "kcvt/report.h"

#include <cstddef>
#include <string>

namespace kcvt
{

//! What repair_mesh() changed. Each count is exact for its step.
struct RepairCounts
{
  std::size_t degenerate_faces = 0;      //!< faces removed: a repeated corner or zero area
  std::size_t nonmanifold_edges = 0;     //!< edges with more than two faces, cut apart
  std::size_t nonmanifold_vertices = 0;  //!< pinched vertices (several fans), split
  std::size_t duplicated_vertices = 0;   //!< vertices added by those cuts and splits
  std::size_t stitched_edges = 0;        //!< pairs of coincident border edges glued
  std::size_t reversed_faces = 0;        //!< faces flipped to agree with their neighbours
  std::size_t reoriented_components = 0; //!< closed components turned outward
  double seconds = 0;
};

//! Output of repair_mesh().
struct RepairResult
{
  TriangleMesh mesh; //!< manifold, orientable; unreferenced input points are dropped
  RepairCounts counts;
};

//! Repairs \p mesh, in this order: (1) faces with a repeated corner are removed; (2)
//! PMP::orient_polygon_soup orients the faces consistently and duplicates the points of
//! non-manifold edges and vertices (so two tetrahedra sharing an edge become two); (3)
//! PMP::stitch_borders glues border edges whose endpoints coincide; (4)
//! PMP::duplicate_non_manifold_vertices splits the pinches stitching may make; (5)
//! PMP::remove_degenerate_faces removes zero-area faces by edge collapses and flips; (6)
//! every closed component with a negative signed volume is reversed. The input is not
//! modified. Deterministic. \pre require_valid_input (finite points, valid indices).
//! Throws InvalidInput when CGAL cannot build a mesh from the result.
RepairResult repair_mesh(const TriangleMesh& mesh);

//! RepairDegenerateFaces, RepairNonManifoldEdges, RepairNonManifoldVertices,
//! RepairDuplicatedVertices, RepairStitchedEdges, RepairReversedFaces,
//! RepairReorientedComponents, RepairSeconds.
void add_to_report(Report& report, const RepairCounts& counts);

//! Throws InvalidInput when \p mesh has non-manifold edges or vertices, with their counts
//! and the hint to repair it (RepairInput, kcvt --repair). \p what starts the message.
void require_manifold(const TriangleMesh& mesh, const std::string& what);

} // namespace kcvt

#endif
