#ifndef KCVT_ATTRIBUTE_TRANSFER_H
#define KCVT_ATTRIBUTE_TRANSFER_H
//! \file attribute_transfer.h
//! \brief Where each point and face of a remesh comes from on the input, to carry the
//! input's data over (DESIGN §18).
//!
//! A remesh has new points and faces; the data the input carried (a simulation field, a
//! colour, a material id) is resampled onto them: a point takes the barycentric
//! interpolation of the values at the corners of the input triangle closest to it (or the
//! value of the nearest of those corners, for labels), and a face takes the value of the
//! input triangle closest to its centroid.

#include "kcvt/mesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace kcvt
{

//! For each target point and face, its source on the input mesh.
struct AttributeTransfer
{
  //! Per target point: the source triangle holding its closest source point.
  std::vector<std::uint32_t> point_face;
  //! Per target point: the barycentric coordinates of that closest point on the corners
  //! of point_face, in the triangle's corner order (each >= 0, summing to 1).
  std::vector<std::array<double, 3>> point_weights;
  //! Per target face: the source triangle closest to the face's centroid.
  std::vector<std::uint32_t> face_face;

  //! The corner (0..2) of point_face[i] with the largest weight (the first on a tie): the
  //! corner whose value an integer array takes.
  int nearest_corner(std::size_t i) const;
};

/**
 * The source of every point and face of \p target on \p source, by closest points from a
 * CGAL AABB tree over the source triangles (DESIGN §18). Multithreaded over fixed chunks:
 * the result does not depend on \p threads (0 = all cores). A target point equally close
 * to several source triangles (on a shared edge, say) gets one of them, always the same.
 *
 * \pre source passes require_valid_input; target's triangles refer to its points.
 * \throws InvalidInput otherwise.
 */
AttributeTransfer transfer_attributes(const TriangleMesh& source,
  const TriangleMesh& target,
  int threads = 0);

/**
 * Interpolates per-source-point values (\p components numbers per point, point after
 * point) onto the target points: barycentric with \p transfer's weights, or when
 * \p nearest the value at the nearest corner. Returns components numbers per target point.
 *
 * \throws InvalidInput when values.size() != components * source.n_vertices().
 */
std::vector<double> interpolate_point_values(const AttributeTransfer& transfer,
  const TriangleMesh& source,
  const std::vector<double>& values,
  int components = 1,
  bool nearest = false);

} // namespace kcvt

#endif
