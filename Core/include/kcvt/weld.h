#ifndef KCVT_WELD_H
#define KCVT_WELD_H
//! \file weld.h
//! \brief Merging coincident points, before any stage (DESIGN §18).
//!
//! An STL file is a triangle soup, and an OBJ file with texture coordinates or normals is
//! read with its points split along the seams: every stage would see a surface cut into
//! many pieces. weld_points() merges the points that coincide (exactly, or within a
//! tolerance) into one, so that the triangles share them again.

#include "kcvt/mesh.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace kcvt
{

//! The welded mesh and how it maps back to the input.
struct WeldResult
{
  //! The welded mesh: its points in the order of their representatives, its triangles in
  //! input order, minus the dropped ones. Equal to the input when nothing was welded.
  TriangleMesh mesh;
  //! Input point -> welded point.
  std::vector<std::uint32_t> point_map;
  //! Welded point -> its representative: the lowest input index of its cluster, whose
  //! position it keeps.
  std::vector<std::uint32_t> representative;
  //! Welded triangle -> the input triangle it comes from.
  std::vector<std::uint32_t> face_origin;
  //! Input points merged into a lower-index point (input points - welded points).
  std::size_t welded_points = 0;
  //! Input triangles dropped because two of their corners are one welded point (those
  //! that had a repeated corner in the input included).
  std::size_t dropped_faces = 0;

  //! True when the welded mesh is the input mesh (nothing merged, nothing dropped).
  bool identity() const { return welded_points == 0 && dropped_faces == 0; }
};

/**
 * Merges coincident points.
 *
 * \p tolerance is relative to the diagonal of the bounding box of the finite points. With
 * 0 only points with equal coordinates merge (a hash of the coordinates; -0 equals +0).
 * With tolerance t > 0 clusters are formed by "snap to the first": the points are visited
 * in index order, and a point not yet in a cluster starts one and takes every point not
 * yet in a cluster within distance t * diagonal of it (a nanoflann radius search). So
 * every point moves by at most t * diagonal, and clusters do not chain along a line of
 * close points as single linkage would. The representative of a cluster is its lowest
 * input index, the result does not depend on anything but the input.
 *
 * Points with a NaN or infinite coordinate are never merged. A mesh whose triangles refer
 * to points that do not exist is returned unchanged (the stages report it).
 *
 * \throws InvalidInput when \p tolerance is negative or not finite.
 */
WeldResult weld_points(const TriangleMesh& mesh, double tolerance = 0.0);

} // namespace kcvt

#endif
