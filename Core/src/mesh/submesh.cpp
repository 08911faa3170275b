#include "kcvt/submesh.h"

#include "kcvt/errors.h"

#include <string>

namespace kcvt
{

SubMesh extract_faces(const TriangleMesh& parent, const std::vector<std::uint32_t>& faces)
{
  SubMesh piece;
  std::vector<std::uint32_t> local(parent.n_vertices(), kNone);
  std::vector<std::uint8_t> used(parent.n_vertices(), 0);
  for (std::uint32_t f : faces)
  {
    if (f >= parent.n_faces())
    {
      throw InvalidInput("extract_faces: face " + std::to_string(f) + " out of range");
    }
    for (std::uint32_t v : parent.triangles[f])
    {
      used[v] = 1;
    }
  }
  for (std::uint32_t v = 0; v < parent.n_vertices(); ++v)
  {
    if (used[v])
    {
      local[v] = static_cast<std::uint32_t>(piece.vertex_to_parent.size());
      piece.vertex_to_parent.push_back(v);
      piece.mesh.points.push_back(parent.points[v]);
    }
  }
  piece.face_to_parent = faces;
  piece.mesh.triangles.reserve(faces.size());
  for (std::uint32_t f : faces)
  {
    const Triangle& t = parent.triangles[f];
    piece.mesh.triangles.push_back({ local[t[0]], local[t[1]], local[t[2]] });
  }
  return piece;
}

std::vector<SubMesh> split_by_label(const TriangleMesh& parent,
  const std::vector<int>& face_label,
  int n_labels)
{
  if (face_label.size() != parent.n_faces())
  {
    throw InvalidInput("split_by_label: " + std::to_string(face_label.size()) + " labels for " +
      std::to_string(parent.n_faces()) + " faces");
  }
  std::vector<std::vector<std::uint32_t>> faces(static_cast<std::size_t>(std::max(n_labels, 0)));
  for (std::uint32_t f = 0; f < parent.n_faces(); ++f)
  {
    const int l = face_label[f];
    if (l >= 0 && l < n_labels)
    {
      faces[static_cast<std::size_t>(l)].push_back(f);
    }
  }
  std::vector<SubMesh> pieces;
  pieces.reserve(faces.size());
  for (const auto& fl : faces)
  {
    pieces.push_back(extract_faces(parent, fl));
  }
  return pieces;
}

std::vector<double> restrict_to(const SubMesh& piece, const std::vector<double>& parent_field)
{
  std::vector<double> out(piece.vertex_to_parent.size());
  for (std::size_t i = 0; i < out.size(); ++i)
  {
    out[i] = parent_field[piece.vertex_to_parent[i]];
  }
  return out;
}

} // namespace kcvt
