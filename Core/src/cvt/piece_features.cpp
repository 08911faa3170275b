// S's feature lines and corners dealt to the pieces (DESIGN §23.2).
#include "cvt/piece_features.h"

#include "util/edge_key.h"

#include <algorithm>
#include <utility>

namespace kcvt::detail
{

SurfaceFeatures::SurfaceFeatures(const TriangleMesh& surface,
  const std::vector<MeshEdge>& edges,
  const std::vector<std::uint32_t>& corners)
  : edges_(edges)
  , corners_(corners)
{
  for (MeshEdge& e : edges_)
  {
    e = { std::min(e[0], e[1]), std::max(e[0], e[1]) };
  }
  std::sort(edges_.begin(), edges_.end());
  edges_.erase(std::unique(edges_.begin(), edges_.end()), edges_.end());
  std::sort(corners_.begin(), corners_.end());
  corners_.erase(std::unique(corners_.begin(), corners_.end()), corners_.end());
  std::vector<std::pair<std::uint64_t, std::uint32_t>> faces_of_edge; // (key, face)
  std::vector<std::pair<std::uint32_t, std::uint32_t>> faces_of_vertex;
  const std::vector<std::uint32_t>& sorted_corners = corners_;
  for (std::uint32_t f = 0; f < surface.n_faces(); ++f)
  {
    const Triangle& t = surface.triangles[f];
    for (int k = 0; k < 3; ++k)
    {
      faces_of_edge.push_back({ edge_key(t[k], t[(k + 1) % 3]), f });
      if (std::binary_search(sorted_corners.begin(), sorted_corners.end(), t[k]))
      {
        faces_of_vertex.push_back({ t[k], f });
      }
    }
  }
  std::sort(faces_of_edge.begin(), faces_of_edge.end());
  std::sort(faces_of_vertex.begin(), faces_of_vertex.end());
  for (const MeshEdge& e : edges_)
  {
    std::array<std::uint32_t, 2> two{ kNone, kNone };
    const std::uint64_t key = edge_key(e[0], e[1]);
    auto it = std::lower_bound(
      faces_of_edge.begin(), faces_of_edge.end(), std::make_pair(key, std::uint32_t(0)));
    for (int k = 0; k < 2 && it != faces_of_edge.end() && it->first == key; ++k, ++it)
    {
      two[k] = it->second;
    }
    edge_faces_.push_back(two);
  }
  // The edges in the order of their lines.
  ChainInput in;
  in.feature_edges.assign(edges_.begin(), edges_.end());
  in.corners = corners_;
  in.border = false;
  chains_ = BorderChains(surface, in);
  for (std::uint32_t c = 0; c < chains_.n_chains(); ++c)
  {
    if (chains_.kind(c) != BorderChains::Kind::Feature)
    {
      continue;
    }
    const std::vector<std::uint32_t>& v = chains_.vertices(c);
    std::vector<std::uint32_t> line;
    for (std::size_t k = 0; k + 1 < v.size(); ++k)
    {
      const MeshEdge e{ std::min(v[k], v[k + 1]), std::max(v[k], v[k + 1]) };
      line.push_back(static_cast<std::uint32_t>(
        std::lower_bound(edges_.begin(), edges_.end(), e) - edges_.begin()));
    }
    lines_.push_back(std::move(line));
  }
  corner_first_.push_back(0);
  for (std::uint32_t v : corners_)
  {
    for (auto it = std::lower_bound(
           faces_of_vertex.begin(), faces_of_vertex.end(), std::make_pair(v, std::uint32_t(0)));
         it != faces_of_vertex.end() && it->first == v;
         ++it)
    {
      corner_faces_.push_back(it->second);
    }
    corner_first_.push_back(static_cast<std::uint32_t>(corner_faces_.size()));
  }
}

SurfaceFeatures::Owners SurfaceFeatures::owners(const std::vector<int>& face_label,
  const std::vector<int>& rank) const
{
  const auto key = [&](std::uint32_t f)
  {
    const int l = face_label[f];
    const int r = rank.empty() || l < 0 ? l : rank[static_cast<std::size_t>(l)];
    return std::make_pair(r, l);
  };
  const auto lowest = [&](const std::uint32_t* first, const std::uint32_t* last)
  {
    int best = -1;
    std::pair<int, int> best_key{ 0, 0 };
    for (const std::uint32_t* f = first; f != last; ++f)
    {
      if (*f == kNone || face_label[*f] < 0)
      {
        continue;
      }
      if (best < 0 || key(*f) < best_key)
      {
        best_key = key(*f);
        best = face_label[*f];
      }
    }
    return best;
  };
  Owners o;
  for (const auto& two : edge_faces_)
  {
    o.edge.push_back(lowest(two.data(), two.data() + 2));
  }
  // Along each line, an edge between two pieces takes the piece of the nearest edge inside
  // one, if it is one of its two.
  const auto inside = [&](std::uint32_t e)
  {
    const auto& two = edge_faces_[e];
    return two[0] != kNone && two[1] != kNone && face_label[two[0]] == face_label[two[1]] &&
      face_label[two[0]] >= 0;
  };
  const auto touches = [&](std::uint32_t e, int l)
  {
    const auto& two = edge_faces_[e];
    return (two[0] != kNone && face_label[two[0]] == l) ||
      (two[1] != kNone && face_label[two[1]] == l);
  };
  for (const std::vector<std::uint32_t>& line : lines_)
  {
    const std::size_t n = line.size();
    std::vector<std::size_t> before(n, kNone), after(n, kNone); // nearest inside edge
    for (std::size_t k = 0, last = kNone; k < n; ++k)
    {
      last = inside(line[k]) ? k : last;
      before[k] = last;
    }
    for (std::size_t k = n, next = kNone; k-- > 0;)
    {
      next = inside(line[k]) ? k : next;
      after[k] = next;
    }
    for (std::size_t k = 0; k < n; ++k)
    {
      const std::uint32_t e = line[k];
      if (inside(e))
      {
        continue;
      }
      std::size_t from = before[k];
      if (from == kNone || (after[k] != kNone && after[k] - k < k - from))
      {
        from = after[k];
      }
      if (from != kNone && touches(e, o.edge[line[from]]))
      {
        o.edge[e] = o.edge[line[from]];
      }
    }
  }
  for (std::size_t c = 0; c < corners_.size(); ++c)
  {
    o.corner.push_back(
      lowest(corner_faces_.data() + corner_first_[c], corner_faces_.data() + corner_first_[c + 1]));
  }
  return o;
}

void SurfaceFeatures::of_piece(const Owners& owners,
  int label,
  const SubMesh& piece,
  std::vector<std::array<std::uint32_t, 2>>& edges,
  std::vector<std::uint32_t>& corners) const
{
  edges.clear();
  corners.clear();
  std::vector<std::pair<std::uint32_t, std::uint32_t>> local; // (parent, piece vertex)
  for (std::uint32_t v = 0; v < piece.vertex_to_parent.size(); ++v)
  {
    local.push_back({ piece.vertex_to_parent[v], v });
  }
  std::sort(local.begin(), local.end());
  const auto find = [&](std::uint32_t parent)
  {
    const auto it =
      std::lower_bound(local.begin(), local.end(), std::make_pair(parent, std::uint32_t(0)));
    return it != local.end() && it->first == parent ? it->second : kNone;
  };
  for (std::size_t e = 0; e < edges_.size(); ++e)
  {
    if (owners.edge[e] == label)
    {
      const std::uint32_t a = find(edges_[e][0]), b = find(edges_[e][1]);
      if (a != kNone && b != kNone)
      {
        edges.push_back({ a, b });
      }
    }
  }
  for (std::size_t c = 0; c < corners_.size(); ++c)
  {
    if (owners.corner[c] == label)
    {
      const std::uint32_t v = find(corners_[c]);
      if (v != kNone)
      {
        corners.push_back(v);
      }
    }
  }
}

int SurfaceFeatures::edge_owner(const Owners& owners, std::uint32_t a, std::uint32_t b) const
{
  const MeshEdge e{ std::min(a, b), std::max(a, b) };
  const auto it = std::lower_bound(edges_.begin(), edges_.end(), e);
  return it != edges_.end() && *it == e ? owners.edge[static_cast<std::size_t>(it - edges_.begin())]
                                        : -1;
}

int SurfaceFeatures::corner_owner(const Owners& owners, std::uint32_t v) const
{
  const auto it = std::lower_bound(corners_.begin(), corners_.end(), v);
  return it != corners_.end() && *it == v
    ? owners.corner[static_cast<std::size_t>(it - corners_.begin())]
    : -1;
}

} // namespace kcvt::detail
