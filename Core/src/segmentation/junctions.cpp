// JUNCTIONS table and boundary arcs between segments (DESIGN §4.6).
#include "kcvt/junctions.h"

#include "kcvt/errors.h"
#include "util/union_find.h"

#include <algorithm>
#include <map>
#include <utility>

namespace kcvt
{

namespace
{

int corner_of(const Triangle& t, std::uint32_t v)
{
  return t[0] == v ? 0 : (t[1] == v ? 1 : (t[2] == v ? 2 : -1));
}

// Slot j of face g holding the undirected edge {u, w} (-1 when none).
int slot_of_edge(const Triangle& t, std::uint32_t u, std::uint32_t w)
{
  for (int j = 0; j < 3; ++j)
  {
    const std::uint32_t a = t[j], b = t[(j + 1) % 3];
    if ((a == u && b == w) || (a == w && b == u))
    {
      return j;
    }
  }
  return -1;
}

// The slot of face t other than k that contains vertex v (-1 when v is not in t).
int other_slot(const Triangle& t, int k, std::uint32_t v)
{
  const int c = corner_of(t, v);
  if (c < 0)
  {
    return -1;
  }
  // Corner c lies on slots c (c -> c+1) and c+2 (c+2 -> c).
  const int s1 = c, s2 = (c + 2) % 3;
  return k == s1 ? s2 : s1;
}

std::uint32_t other_end(const Triangle& t, int k, std::uint32_t v)
{
  const std::uint32_t a = t[k], b = t[(k + 1) % 3];
  return a == v ? b : a;
}

class BoundaryBuilder
{
public:
  BoundaryBuilder(const TriangleMesh& mesh,
    const FaceAdjacency& adj,
    const std::vector<std::uint32_t>& labels)
    : mesh_(mesh)
    , adj_(adj)
    , labels_(labels)
  {
  }

  std::int32_t label(std::uint32_t f) const
  {
    return f == kNone ? kOutside : static_cast<std::int32_t>(labels_[f]);
  }

  // Label sequence around v over the fan containing face f0, counter-clockwise for f0's
  // orientation; marks the fan's faces in \p seen (by their position in v's face list).
  void fan_labels(std::uint32_t v,
    std::uint32_t f0,
    std::vector<std::int32_t>& seq,
    std::vector<std::uint32_t>& fan_faces) const
  {
    fan_faces.clear();
    // Backward (clockwise) to the border, if any: exit through slot c (v -> next).
    std::uint32_t f = f0;
    int exit = corner_of(mesh_.triangles[f], v);
    bool open = false;
    for (std::size_t guard = 0; guard < 4096; ++guard)
    {
      const std::uint32_t g = adj_.adjacent[3 * f + exit];
      if (g == kNone)
      {
        open = true;
        break;
      }
      if (g == f0)
      {
        break;
      }
      const Triangle& t = mesh_.triangles[f];
      const int enter = slot_of_edge(mesh_.triangles[g], t[exit], t[(exit + 1) % 3]);
      if (enter < 0)
      {
        break;
      }
      f = g;
      exit = other_slot(mesh_.triangles[g], enter, v);
    }
    // Forward from the start face: exit through the other slot around v.
    std::uint32_t start = open ? f : f0;
    int fwd =
      open ? other_slot(mesh_.triangles[f], exit, v) : (corner_of(mesh_.triangles[f0], v) + 2) % 3;
    seq.clear();
    if (open)
    {
      seq.push_back(kOutside);
    }
    f = start;
    for (std::size_t guard = 0; guard < 4096; ++guard)
    {
      fan_faces.push_back(f);
      seq.push_back(label(f));
      const std::uint32_t g = adj_.adjacent[3 * f + fwd];
      if (g == kNone || g == start)
      {
        break;
      }
      const Triangle& t = mesh_.triangles[f];
      const int enter = slot_of_edge(mesh_.triangles[g], t[fwd], t[(fwd + 1) % 3]);
      if (enter < 0)
      {
        break;
      }
      f = g;
      fwd = other_slot(mesh_.triangles[g], enter, v);
    }
  }

  // Next boundary halfedge of f's region after halfedge (f, k), turning around \p pivot
  // (one endpoint of the edge) inside the region. Returns 3g+j.
  std::uint32_t step(std::uint32_t f, int k, std::uint32_t pivot) const
  {
    const std::int32_t la = label(f);
    for (std::size_t guard = 0; guard < 4096; ++guard)
    {
      const Triangle& t = mesh_.triangles[f];
      const int j = other_slot(t, k, pivot);
      const std::uint32_t g = adj_.adjacent[3 * f + j];
      if (g == kNone || g == f || label(g) != la)
      {
        return 3 * f + static_cast<std::uint32_t>(j);
      }
      const int enter = slot_of_edge(mesh_.triangles[g], t[j], t[(j + 1) % 3]);
      if (enter < 0)
      {
        return 3 * f + static_cast<std::uint32_t>(j);
      }
      f = g;
      k = enter;
    }
    return 3 * f + static_cast<std::uint32_t>(k);
  }

  bool eligible(std::uint32_t h) const
  {
    const std::int32_t la = label(h / 3), lb = label(adj_.adjacent[h]);
    return lb != la && (lb == kOutside || la < lb);
  }

private:
  const TriangleMesh& mesh_;
  const FaceAdjacency& adj_;
  const std::vector<std::uint32_t>& labels_;
};

void collapse_cyclic(std::vector<std::int32_t>& s)
{
  s.erase(std::unique(s.begin(), s.end()), s.end());
  while (s.size() > 1 && s.front() == s.back())
  {
    s.pop_back();
  }
}

} // namespace

SegmentBoundaries compute_segment_boundaries(const TriangleMesh& mesh,
  const FaceAdjacency& adjacency,
  const std::vector<std::uint32_t>& labels)
{
  const std::size_t nf = mesh.n_faces(), nv = mesh.n_vertices();
  if (labels.size() != nf || adjacency.adjacent.size() != 3 * nf)
  {
    throw InvalidInput("compute_segment_boundaries: labels/adjacency do not match the mesh");
  }
  for (std::uint32_t l : labels)
  {
    if (l > 0x7fffffffu)
    {
      throw InvalidInput("compute_segment_boundaries: labels must be >= 0 and < 2^31");
    }
  }
  SegmentBoundaries out;
  BoundaryBuilder bb(mesh, adjacency, labels);
  const VertexFaces vf = compute_vertex_faces(mesh);

  // Only vertices of region-boundary edges can be junctions.
  std::vector<std::uint8_t> on_boundary(nv, 0);
  for (std::size_t f = 0; f < nf; ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t g = adjacency.adjacent[3 * f + k];
      if (bb.label(g) != bb.label(static_cast<std::uint32_t>(f)))
      {
        on_boundary[mesh.triangles[f][k]] = 1;
        on_boundary[mesh.triangles[f][(k + 1) % 3]] = 1;
      }
    }
  }

  std::vector<std::uint32_t> junction_of(nv, kNone);
  std::vector<std::int32_t> seq, all;
  std::vector<std::uint32_t> fan_faces, fan_seen;
  for (std::uint32_t v = 0; v < nv; ++v)
  {
    if (!on_boundary[v])
    {
      continue;
    }
    const std::uint32_t b = vf.offsets[v], e = vf.offsets[v + 1];
    fan_seen.clear();
    all.clear();
    std::size_t n_fans = 0;
    bool border = false;
    for (std::uint32_t i = b; i < e; ++i)
    {
      const std::uint32_t f = vf.faces[i];
      if (std::find(fan_seen.begin(), fan_seen.end(), f) != fan_seen.end())
      {
        continue;
      }
      bb.fan_labels(v, f, seq, fan_faces);
      fan_seen.insert(fan_seen.end(), fan_faces.begin(), fan_faces.end());
      border = border || (!seq.empty() && seq.front() == kOutside);
      collapse_cyclic(seq);
      all.insert(all.end(), seq.begin(), seq.end());
      ++n_fans;
    }
    std::vector<std::int32_t> collapsed = all;
    collapse_cyclic(collapsed);
    if (collapsed.size() >= 3 || (n_fans > 1 && collapsed.size() >= 2))
    {
      Junction j;
      j.vertex = v;
      j.position = mesh.points[v];
      j.labels = n_fans > 1 ? all : collapsed;
      j.on_border = border;
      junction_of[v] = static_cast<std::uint32_t>(out.junctions.size());
      out.junctions.push_back(std::move(j));
    }
  }

  // Arcs: chains of eligible halfedges (region a's side, a < b or b outside).
  std::vector<std::uint8_t> visited(3 * nf, 0);
  std::map<std::pair<std::int32_t, std::int32_t>, std::uint32_t> n_components;
  const std::size_t guard_max = 3 * nf + 1;
  for (std::uint32_t h = 0; h < 3 * nf; ++h)
  {
    if (visited[h] || !bb.eligible(h))
    {
      continue;
    }
    // Walk back to the arc's first halfedge (a junction at its tail), or around a loop.
    std::uint32_t start = h;
    bool closed = false;
    {
      std::uint32_t cur = h;
      std::uint32_t tail = mesh.triangles[h / 3][h % 3];
      for (std::size_t guard = 0; guard < guard_max; ++guard)
      {
        if (junction_of[tail] != kNone)
        {
          start = cur;
          break;
        }
        const std::uint32_t prev = bb.step(cur / 3, static_cast<int>(cur % 3), tail);
        if (prev == h)
        {
          closed = true;
          start = h;
          break;
        }
        tail = other_end(mesh.triangles[prev / 3], static_cast<int>(prev % 3), tail);
        cur = prev;
      }
    }
    Arc arc;
    arc.region_a = bb.label(h / 3);
    arc.region_b = bb.label(adjacency.adjacent[h]);
    const Triangle& ts = mesh.triangles[start / 3];
    // Direction of travel: the start halfedge's corner order when its tail is the junction
    // (or for loops); otherwise the walk-back found the junction at its other end.
    std::uint32_t tail = ts[start % 3];
    std::uint32_t head = ts[(start % 3 + 1) % 3];
    if (!closed && junction_of[tail] == kNone)
    {
      std::swap(tail, head);
    }
    arc.polyline.push_back(tail);
    std::uint32_t cur = start;
    for (std::size_t guard = 0; guard < guard_max; ++guard)
    {
      visited[cur] = 1;
      arc.halfedges.push_back(cur);
      arc.polyline.push_back(head);
      if (!closed && junction_of[head] != kNone)
      {
        break;
      }
      const std::uint32_t next = bb.step(cur / 3, static_cast<int>(cur % 3), head);
      if (next == start || visited[next])
      {
        break;
      }
      head = other_end(mesh.triangles[next / 3], static_cast<int>(next % 3), head);
      cur = next;
    }
    if (closed && arc.polyline.size() > 1 && arc.polyline.back() == arc.polyline.front())
    {
      arc.polyline.pop_back();
    }
    arc.closed = closed;
    if (!closed)
    {
      arc.junction_begin = junction_of[arc.polyline.front()];
      arc.junction_end = junction_of[arc.polyline.back()];
    }
    arc.component = n_components[{ arc.region_a, arc.region_b }]++;
    out.arcs.push_back(std::move(arc));
  }

  // Clusters: junctions joined by a one-edge arc and carrying the same label set.
  detail::UnionFind uf(out.junctions.size());
  auto label_set = [&](const Junction& j)
  {
    std::vector<std::int32_t> s = j.labels;
    std::sort(s.begin(), s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());
    return s;
  };
  for (const Arc& a : out.arcs)
  {
    if (!a.closed && a.polyline.size() == 2 && a.junction_begin != a.junction_end &&
      label_set(out.junctions[a.junction_begin]) == label_set(out.junctions[a.junction_end]))
    {
      uf.unite(a.junction_begin, a.junction_end);
    }
  }
  std::vector<std::uint32_t> cluster_of(out.junctions.size(), kNone);
  for (std::uint32_t i = 0; i < out.junctions.size(); ++i)
  {
    const std::uint32_t r = uf.find(i);
    if (cluster_of[r] == kNone)
    {
      cluster_of[r] = static_cast<std::uint32_t>(out.n_clusters++);
    }
    out.junctions[i].cluster = cluster_of[r];
  }
  return out;
}

} // namespace kcvt
