// Private to Core: S's feature lines and corners dealt to the pieces of a segmentation, one
// piece each (DESIGN §23.2), so that a line on the border between two pieces gets one row
// of seeds, not two.
#ifndef KCVT_SRC_CVT_PIECE_FEATURES_H
#define KCVT_SRC_CVT_PIECE_FEATURES_H

#include "cvt/border_chains.h"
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
  //! The lines and corners as chains of S (no border chains).
  const BorderChains& lines() const { return chains_; }

  //! Which piece holds each edge and corner. An edge inside a piece is that piece's; an edge
  //! between two pieces goes, along its line, to the piece that holds the nearest edge of
  //! the line inside a piece, when that piece is one of its two (a line that runs inside a
  //! piece and then along its border stays that piece's: its seeds stay one row, in one
  //! piece); otherwise, and for corners, to the piece with the lowest (rank[label], label)
  //! of those whose faces touch it. \p rank empty = by label. \p face_label: per face of S.
  struct Owners
  {
    std::vector<int> edge, corner;
  };
  Owners owners(const std::vector<int>& face_label, const std::vector<int>& rank = {}) const;

  //! The piece that holds S's edge (a, b), or corner v; -1 when it is none of them.
  int edge_owner(const Owners& owners, std::uint32_t a, std::uint32_t b) const;
  int corner_owner(const Owners& owners, std::uint32_t v) const;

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
  BorderChains chains_;                                    // corners and lines of S
  std::vector<std::vector<std::uint32_t>> lines_;          // edge indices along each line
};

} // namespace kcvt::detail

#endif
