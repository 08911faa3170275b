#ifndef KCVT_REFINE_H
#define KCVT_REFINE_H
//! \file refine.h
//! \brief Geometry-preserving refinement of coarse inputs (DESIGN §19).
//!
//! A surface with fewer vertices than the output it is asked for cannot carry the fields
//! (lfs, curvature, the segmentation's face labels) at the output's resolution: a
//! 12-triangle cube asked for 500 vertices has its curvature at 8 corners only, and a
//! tetrahedron has too few vertices for a jet fit. remesh() then runs its whole pipeline on
//! a linear subdivision of the input (every edge longer than the predicted spacing split at
//! its midpoint, CGAL's PMP::split_long_edges): the same surface, point for point, with
//! enough vertices. The output is still measured against the original input.

#include "kcvt/mesh.h"

#include <cstddef>

namespace kcvt
{

//! Edge length of a regular triangulation of the mesh's area with \p n_vertices vertices
//! (2 n triangles of area sqrt(3)/4 h^2): h = sqrt(2 A / (sqrt(3) n)). 0 for n = 0.
double predicted_spacing(const TriangleMesh& mesh, std::size_t n_vertices);

//! Parameters of refine_coarse_input().
struct CoarseRefineParams
{
  //! The output's vertex count N (remesh()'s n_samples).
  std::size_t n_samples = 2000;
  //! The fields' own need: the input is refined while it has fewer referenced vertices
  //! than max(n_samples, min_vertices) (remesh() passes the jet fit's min_points).
  std::size_t min_vertices = 20;
};

//! What refine_coarse_input() did.
struct CoarseRefinement
{
  TriangleMesh mesh;          //!< the refined surface (a copy of the input when not refined)
  bool refined = false;       //!< the input was coarse and got subdivided
  double max_edge_length = 0; //!< the split threshold (0 when not refined)
  std::size_t n_input_vertices = 0;
  double seconds = 0;
};

//! Splits every edge longer than \p max_edge_length at its midpoint until none is (the
//! faces are bisected through the new vertex; CGAL PMP::split_long_edges). The input's
//! vertices keep their indices and come first; the new ones follow. The geometry is that
//! of the input. \pre the mesh is a manifold, orientable triangle mesh (else it is returned
//! unchanged), max_edge_length > 0.
TriangleMesh split_long_edges(const TriangleMesh& mesh, double max_edge_length);

//! The input when it has at least n = max(n_samples, min_vertices) referenced vertices;
//! otherwise split_long_edges() at predicted_spacing(mesh, n): no triangle is then larger
//! than the equilateral one of that spacing, so there are at least 2n of them (DESIGN §19).
//! Deterministic. A non-manifold or non-orientable input is returned unchanged (the stages
//! then report it).
CoarseRefinement refine_coarse_input(const TriangleMesh& mesh, const CoarseRefineParams& params);

} // namespace kcvt

#endif
