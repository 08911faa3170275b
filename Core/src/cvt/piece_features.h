// Private to Core: S's feature lines and corners dealt to the pieces of a segmentation, one
// piece each (DESIGN §23.2), so that a line on the border between two pieces gets one row
// of seeds, not two.
#ifndef KCVT_SRC_CVT_PIECE_FEATURES_H
#define KCVT_SRC_CVT_PIECE_FEATURES_H

#include "kcvt/features.h"
#include "kcvt/submesh.h"

#include <array>
#include <cstdint>
#include <vector>

namespace kcvt::detail
{

//! The feature edges and corners of S with the faces each touches.
class SurfaceFeatures
{
public:
  SurfaceFeatures() = default;
  //! \p edges: S's feature edges (vertex pairs); \p corners: S's corner vertices.
  SurfaceFeatures(const TriangleMesh& surface,
    const std::vector<MeshEdge>& edges,
    const std::vector<std::uint32_t>& corners);

  bool empty() const { return edges_.empty() && corners_.empty(); }
  const std::vector<MeshEdge>& edges() const { return edges_; }
  const std::vector<std::uint32_t>& corners() const { return corners_; }

  //! Which piece holds each edge and corner: of the pieces whose faces touch it, the one
  //! with the lowest (rank[label], label); \p rank empty = by label. \p face_label: per
  //! face of S.
  struct Owners
  {
    std::vector<int> edge, corner;
  };
  Owners owners(const std::vector<int>& face_label, const std::vector<int>& rank = {}) const;

  //! The edges and corners that piece \p label holds, in the piece's vertex indices.
  void of_piece(const Owners& owners,
    int label,
    const SubMesh& piece,
    std::vector<std::array<std::uint32_t, 2>>& edges,
    std::vector<std::uint32_t>& corners) const;

private:
  std::vector<MeshEdge> edges_;
  std::vector<std::array<std::uint32_t, 2>> edge_faces_; // kNone for a missing second face
  std::vector<std::uint32_t> corners_;
  std::vector<std::uint32_t> corner_first_, corner_faces_; // CSR: faces around each corner
};

} // namespace kcvt::detail

#endif
