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

// Guard of the walks around one vertex: a fan of more faces than this is cut short (no
// real mesh has one; it stops a walk on a corrupt adjacency).
constexpr std::size_t kMaxFanFaces = 4096;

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
    for (std::size_t guard = 0; guard < kMaxFanFaces; ++guard)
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
    for (std::size_t guard = 0; guard < kMaxFanFaces; ++guard)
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
    for (std::size_t guard = 0; guard < kMaxFanFaces; ++guard)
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

// The state of one compute_segment_boundaries() run, handed from phase to phase.
struct BoundaryState
{
  BoundaryState(const TriangleMesh& m,
    const FaceAdjacency& a,
    const std::vector<std::uint32_t>& labels)
    : mesh(m)
    , adjacency(a)
    , bb(m, a, labels)
    , junction_of(m.n_vertices(), kNone)
  {
  }
  const TriangleMesh& mesh;
  const FaceAdjacency& adjacency;
  BoundaryBuilder bb;
  std::vector<std::uint32_t> junction_of; // per vertex: its junction, kNone if none
  SegmentBoundaries out;
};

void check_boundary_inputs(const TriangleMesh& mesh,
  const FaceAdjacency& adjacency,
  const std::vector<std::uint32_t>& labels)
{
  if (labels.size() != mesh.n_faces() || adjacency.adjacent.size() != 3 * mesh.n_faces())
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
}

// The vertices of region-boundary edges (mesh border edges included): only they can be
// junctions.
std::vector<std::uint8_t> boundary_vertices(const BoundaryState& s)
{
  std::vector<std::uint8_t> on_boundary(s.mesh.n_vertices(), 0);
  for (std::size_t f = 0; f < s.mesh.n_faces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t g = s.adjacency.adjacent[3 * f + k];
      if (s.bb.label(g) != s.bb.label(static_cast<std::uint32_t>(f)))
      {
        on_boundary[s.mesh.triangles[f][k]] = 1;
        on_boundary[s.mesh.triangles[f][(k + 1) % 3]] = 1;
      }
    }
  }
  return on_boundary;
}

// Scratch of junction_at(), reused from vertex to vertex.
struct FanScratch
{
  std::vector<std::int32_t> seq, all;
  std::vector<std::uint32_t> fan_faces, fan_seen;
};

// Adds vertex v to the JUNCTIONS table when the labels around it change at least 3 times
// (cyclically), or when it joins several fans (a non-manifold vertex) and sees 2 labels.
void junction_at(BoundaryState& s, const VertexFaces& vf, std::uint32_t v, FanScratch& w)
{
  w.fan_seen.clear();
  w.all.clear();
  std::size_t n_fans = 0;
  bool border = false;
  for (std::uint32_t i = vf.offsets[v]; i < vf.offsets[v + 1]; ++i)
  {
    const std::uint32_t f = vf.faces[i];
    if (std::find(w.fan_seen.begin(), w.fan_seen.end(), f) != w.fan_seen.end())
    {
      continue;
    }
    s.bb.fan_labels(v, f, w.seq, w.fan_faces);
    w.fan_seen.insert(w.fan_seen.end(), w.fan_faces.begin(), w.fan_faces.end());
    border = border || (!w.seq.empty() && w.seq.front() == kOutside);
    collapse_cyclic(w.seq);
    w.all.insert(w.all.end(), w.seq.begin(), w.seq.end());
    ++n_fans;
  }
  std::vector<std::int32_t> collapsed = w.all;
  collapse_cyclic(collapsed);
  if (collapsed.size() >= 3 || (n_fans > 1 && collapsed.size() >= 2))
  {
    Junction j;
    j.vertex = v;
    j.position = s.mesh.points[v];
    j.labels = n_fans > 1 ? w.all : collapsed;
    j.on_border = border;
    s.junction_of[v] = static_cast<std::uint32_t>(s.out.junctions.size());
    s.out.junctions.push_back(std::move(j));
  }
}

// The JUNCTIONS table, by increasing vertex id.
void find_junctions(BoundaryState& s)
{
  const VertexFaces vf = compute_vertex_faces(s.mesh);
  const std::vector<std::uint8_t> on_boundary = boundary_vertices(s);
  FanScratch scratch;
  for (std::uint32_t v = 0; v < s.mesh.n_vertices(); ++v)
  {
    if (on_boundary[v])
    {
      junction_at(s, vf, v, scratch);
    }
  }
}

// Where the arc through eligible halfedge h starts: walking back from h to the first
// halfedge whose tail is a junction, or around a loop back to h (closed = true, start h).
std::uint32_t arc_start(const BoundaryState& s, std::uint32_t h, bool& closed)
{
  const std::size_t guard_max = 3 * s.mesh.n_faces() + 1;
  closed = false;
  std::uint32_t cur = h;
  std::uint32_t tail = s.mesh.triangles[h / 3][h % 3];
  for (std::size_t guard = 0; guard < guard_max; ++guard)
  {
    if (s.junction_of[tail] != kNone)
    {
      return cur;
    }
    const std::uint32_t prev = s.bb.step(cur / 3, static_cast<int>(cur % 3), tail);
    if (prev == h)
    {
      closed = true;
      return h;
    }
    tail = other_end(s.mesh.triangles[prev / 3], static_cast<int>(prev % 3), tail);
    cur = prev;
  }
  return h;
}

// The arc from halfedge \p start to the next junction (or around its loop), marking its
// halfedges in \p visited.
Arc trace_arc(const BoundaryState& s,
  std::uint32_t h,
  std::uint32_t start,
  bool closed,
  std::vector<std::uint8_t>& visited)
{
  const std::size_t guard_max = 3 * s.mesh.n_faces() + 1;
  Arc arc;
  arc.region_a = s.bb.label(h / 3);
  arc.region_b = s.bb.label(s.adjacency.adjacent[h]);
  const Triangle& ts = s.mesh.triangles[start / 3];
  // Direction of travel: the start halfedge's corner order when its tail is the junction
  // (or for loops); otherwise the walk-back found the junction at its other end.
  std::uint32_t tail = ts[start % 3];
  std::uint32_t head = ts[(start % 3 + 1) % 3];
  if (!closed && s.junction_of[tail] == kNone)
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
    if (!closed && s.junction_of[head] != kNone)
    {
      break;
    }
    const std::uint32_t next = s.bb.step(cur / 3, static_cast<int>(cur % 3), head);
    if (next == start || visited[next])
    {
      break;
    }
    head = other_end(s.mesh.triangles[next / 3], static_cast<int>(next % 3), head);
    cur = next;
  }
  if (closed && arc.polyline.size() > 1 && arc.polyline.back() == arc.polyline.front())
  {
    arc.polyline.pop_back();
  }
  arc.closed = closed;
  if (!closed)
  {
    arc.junction_begin = s.junction_of[arc.polyline.front()];
    arc.junction_end = s.junction_of[arc.polyline.back()];
  }
  return arc;
}

// Arcs: chains of eligible halfedges (region a's side, a < b or b outside), found in
// halfedge order.
void trace_arcs(BoundaryState& s)
{
  const std::size_t n_halfedges = 3 * s.mesh.n_faces();
  std::vector<std::uint8_t> visited(n_halfedges, 0);
  std::map<std::pair<std::int32_t, std::int32_t>, std::uint32_t> n_components;
  for (std::uint32_t h = 0; h < n_halfedges; ++h)
  {
    if (visited[h] || !s.bb.eligible(h))
    {
      continue;
    }
    bool closed = false;
    const std::uint32_t start = arc_start(s, h, closed);
    Arc arc = trace_arc(s, h, start, closed, visited);
    arc.component = n_components[{ arc.region_a, arc.region_b }]++;
    s.out.arcs.push_back(std::move(arc));
  }
}

// Clusters: junctions joined by a one-edge arc and carrying the same label set, numbered
// by their first junction.
void cluster_junctions(SegmentBoundaries& out)
{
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
}

} // namespace

SegmentBoundaries compute_segment_boundaries(const TriangleMesh& mesh,
  const FaceAdjacency& adjacency,
  const std::vector<std::uint32_t>& labels)
{
  check_boundary_inputs(mesh, adjacency, labels);
  BoundaryState s(mesh, adjacency, labels);
  find_junctions(s);
  trace_arcs(s);
  cluster_junctions(s.out);
  return std::move(s.out);
}

} // namespace kcvt
