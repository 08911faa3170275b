#ifndef KCVT_SURFACE_FIT_H
#define KCVT_SURFACE_FIT_H
//! \file surface_fit.h
//! \brief Moves the vertices of a remesh along their normals so that the remesh
//! approximates the reference surface in the least-squares sense, after the RDT (DESIGN §7).
//!
//! A remesh whose vertices lie on a curved surface has all its triangles on one side of it
//! (chords), so the distance from the surface to the remesh is one-signed. Offsetting each
//! vertex along its normal so that the vertices and the triangle centroids are, in the
//! least-squares sense, on the surface makes the triangles straddle it and halves the
//! input-to-remesh distance on smooth parts. This is what geogram's `remesh_smooth` does
//! after its CVT (`mesh_adjust_surface`); the formulation here is our own.
//!
//! The connectivity never changes, so neither does the topology.

#include "kcvt/mesh.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace kcvt
{

//! Options of fit_to_surface().
struct SurfaceFitParams
{
  //! Farthest the target of a vertex or centroid may be along its normal, as a fraction of
  //! the mean length of the edges around it; farther hits are ignored (they belong to
  //! another sheet of the surface). Default 0.5 (geogram's). \pre > 0.
  double max_offset = 0.5;
  //! Least-squares passes (each one re-targets from the moved vertices). Default 1.
  //! \pre >= 1.
  int iterations = 1;
  //! Border vertices of the remesh (and the vertices of its non-manifold edges) stay where
  //! they are (they lie on the border of the reference surface). Default true.
  bool fix_border = true;
  //! Per remesh vertex, when not empty: 1 = it stays where it is (the vertices on the
  //! input's feature lines, DESIGN §23). \pre empty or one flag per vertex.
  std::vector<std::uint8_t> fixed_vertices;
  int threads = 0; //!< Worker threads (0 = all); the result does not depend on it.
};

//! What fit_to_surface() did.
struct SurfaceFitReport
{
  std::size_t n_moved = 0; //!< vertices whose position changed
  //! vertices put back because a triangle around them flipped, or got a Q or smallest
  //! angle more than 5 % below the worst of the mesh before the fit (DESIGN §7)
  std::size_t n_reverted = 0;
  double max_displacement = 0; //!< largest vertex move, absolute units
};

//! Offsets the vertices of \p remesh along their normals to fit \p reference (see the file
//! comment): minimises sum_v |lambda_v - t_v|^2 + sum_f |(1/3) sum_{v in f} lambda_v N_v -
//! t_f D_f|^2 over the offsets lambda of the free vertices, where t_v (t_f) is the signed
//! distance along the vertex normal N_v (along D_f, the normalised sum of the corners'
//! normals, from the centroid) to the nearest crossing of the reference within reach; the
//! terms without a crossing are left out (a vertex without one gets 1e-6 lambda_v^2 to keep
//! it at rest). Each offset is clamped to max_offset times the local edge length. After
//! each pass, every moved vertex of a triangle whose normal is turned by 90 degrees or more
//! from its normal before the fit (or has become degenerate) is put back where it was
//! before that pass (repeated until nothing changes); n_reverted counts those put-backs.
//! \pre both meshes valid (InvalidInput otherwise), params as documented.
SurfaceFitReport fit_to_surface(TriangleMesh& remesh,
  const TriangleMesh& reference,
  const SurfaceFitParams& params = {});

} // namespace kcvt

#endif
