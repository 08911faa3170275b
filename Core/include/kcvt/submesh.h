#ifndef KCVT_SUBMESH_H
#define KCVT_SUBMESH_H
//! \file submesh.h
//! \brief Pieces M_i of a surface S with links back to S (DESIGN §1 SubMesh).

#include "kcvt/mesh.h"

#include <cstdint>
#include <vector>

namespace kcvt
{

//! A piece of a parent mesh: its own compact vertex and face numbering, and the parent's
//! index of each. Edges the piece shares with the rest of the parent are border edges of
//! the piece, so a restricted Voronoi diagram of the piece stops at them.
struct SubMesh
{
  TriangleMesh mesh;
  std::vector<std::uint32_t> vertex_to_parent;
  std::vector<std::uint32_t> face_to_parent;
};

//! The faces of \p parent listed in \p faces (in that order), with the vertices they use
//! (in increasing parent order). \pre face indices < parent.n_faces() (InvalidInput
//! otherwise).
SubMesh extract_faces(const TriangleMesh& parent, const std::vector<std::uint32_t>& faces);

//! One SubMesh per label 0..n_labels-1 (faces in increasing order); labels outside that
//! range are skipped. \pre face_label.size() == parent.n_faces() (InvalidInput otherwise).
std::vector<SubMesh> split_by_label(const TriangleMesh& parent,
  const std::vector<int>& face_label,
  int n_labels);

//! Values of a per-parent-vertex field on the piece's vertices.
//! \pre parent_field has a value per parent vertex (not checked).
std::vector<double> restrict_to(const SubMesh& piece, const std::vector<double>& parent_field);

} // namespace kcvt

#endif
