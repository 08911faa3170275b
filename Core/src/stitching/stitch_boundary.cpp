// Stitcher, the boundaries of the assembled pieces (DESIGN §8.1-8.2): their boundary loops, the
// labelling of every loop vertex by the nearest arc of its piece, and the wedges of the
// regions around every junction of S.
#include "stitching/stitch_detail.h"
#include "util/edge_key.h"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <utility>

namespace kcvt::stitch_detail
{

namespace
{

//! Bound of the walks around a junction vertex (a fan has far fewer faces).
constexpr std::uint32_t kMaxFanSteps = 1000;

using K = CGAL::Simple_cartesian<double>;

K::Point_3 to_point(const Vec3& p)
{
  return K::Point_3(p.x, p.y, p.z);
}

//! Boundary halfedges u->v of the assembly (no face has v->u), sorted, with the outgoing
//! ones of every vertex in CSR form.
struct BoundaryHalfedges
{
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  std::vector<std::uint32_t> offsets;
};

BoundaryHalfedges boundary_halfedges(const Assembly& out)
{
  const std::size_t nv = out.points.size();
  std::vector<std::uint64_t> directed;
  directed.reserve(3 * out.triangles.size());
  for (const Triangle& t : out.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      directed.push_back(detail::directed_edge_key(t[k], t[(k + 1) % 3]));
    }
  }
  std::sort(directed.begin(), directed.end());
  BoundaryHalfedges h;
  auto& bnd = h.edges;
  for (std::uint64_t e : directed)
  {
    const std::uint32_t u = detail::edge_key_first(e), v = detail::edge_key_second(e);
    if (!std::binary_search(directed.begin(), directed.end(), detail::directed_edge_key(v, u)))
    {
      bnd.emplace_back(u, v);
    }
  }
  bnd.erase(std::unique(bnd.begin(), bnd.end()), bnd.end());
  h.offsets.assign(nv + 1, 0);
  for (const auto& e : bnd)
  {
    ++h.offsets[e.first + 1];
  }
  for (std::size_t v = 0; v < nv; ++v)
  {
    h.offsets[v + 1] += h.offsets[v];
  }
  return h;
}

//! The loop that starts with boundary halfedge h0, each halfedge followed by the first
//! unused one out of its end; false when the walk gets stuck before closing.
bool walk_loop(const BoundaryHalfedges& bh,
  std::size_t h0,
  std::vector<std::uint8_t>& used,
  std::vector<std::uint32_t>& loop)
{
  const auto& bnd = bh.edges;
  std::size_t h = h0;
  while (true)
  {
    used[h] = 1;
    loop.push_back(bnd[h].first);
    const std::uint32_t v = bnd[h].second;
    if (v == bnd[h0].first)
    {
      return true;
    }
    std::size_t next = kNone;
    for (std::uint32_t i = bh.offsets[v]; i < bh.offsets[v + 1]; ++i)
    {
      if (!used[i])
      {
        next = i;
        break;
      }
    }
    if (next == kNone)
    {
      return false;
    }
    h = next;
  }
}

//! Labels the vertices of the loops of every piece by the nearest arc bounding the piece
//! (arc_of, arc_distance).
void label_by_nearest_arc(Boundaries& b,
  const Assembly& out,
  const TriangleMesh& surface,
  const SegmentBoundaries& sb)
{
  using Segment = K::Segment_3;
  using Iter = std::vector<Segment>::const_iterator;
  using Primitive = CGAL::AABB_segment_primitive<K, Iter>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  int max_label = -1;
  for (const Arc& a : sb.arcs)
  {
    max_label = std::max({ max_label, a.region_a, a.region_b });
  }
  for (int l : b.loop_piece)
  {
    max_label = std::max(max_label, l);
  }
  // One tree per piece over the segments of the arcs bounding it.
  for (int label = 0; label <= max_label; ++label)
  {
    std::vector<Segment> segs;
    std::vector<std::uint32_t> seg_arc;
    for (std::size_t ai = 0; ai < sb.arcs.size(); ++ai)
    {
      const Arc& a = sb.arcs[ai];
      if (a.region_a != label && a.region_b != label)
      {
        continue;
      }
      const std::size_t n = a.polyline.size();
      const std::size_t ns = a.closed ? n : n - 1;
      for (std::size_t i = 0; i < ns; ++i)
      {
        const Vec3& p = surface.points[a.polyline[i]];
        const Vec3& q = surface.points[a.polyline[(i + 1) % n]];
        segs.emplace_back(to_point(p), to_point(q));
        seg_arc.push_back(static_cast<std::uint32_t>(ai));
      }
    }
    if (segs.empty())
    {
      continue;
    }
    Tree tree(segs.cbegin(), segs.cend());
    tree.accelerate_distance_queries();
    for (std::size_t li = 0; li < b.loops.size(); ++li)
    {
      if (b.loop_piece[li] != label)
      {
        continue;
      }
      for (std::uint32_t v : b.loops[li])
      {
        const auto q = to_point(out.points[v]);
        const auto hit = tree.closest_point_and_primitive(q);
        b.arc_of[v] = seg_arc[static_cast<std::size_t>(hit.second - segs.cbegin())];
        b.arc_distance[v] = std::sqrt(CGAL::squared_distance(q, hit.first));
      }
    }
  }
}

//! 3-vertex majority filter of the arc labels along every loop, against flicker.
void smooth_arc_labels(Boundaries& b)
{
  for (const auto& loop : b.loops)
  {
    const std::size_t n = loop.size();
    if (n < 3)
    {
      continue;
    }
    std::vector<std::uint32_t> lab(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      lab[i] = b.arc_of[loop[i]];
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::uint32_t l = lab[(i + n - 1) % n], r = lab[(i + 1) % n];
      if (l == r && l != lab[i])
      {
        b.arc_of[loop[i]] = l;
      }
    }
  }
}

//! (junction vertex, next vertex along the arc) -> arc, for the ends of the open arcs.
class ArcEnds
{
public:
  explicit ArcEnds(const SegmentBoundaries& sb)
  {
    for (std::size_t ai = 0; ai < sb.arcs.size(); ++ai)
    {
      const Arc& a = sb.arcs[ai];
      if (a.closed || a.polyline.size() < 2)
      {
        continue;
      }
      const std::size_t n = a.polyline.size();
      const auto arc = static_cast<std::uint32_t>(ai);
      ends_.emplace_back(detail::directed_edge_key(a.polyline[0], a.polyline[1]), arc);
      ends_.emplace_back(detail::directed_edge_key(a.polyline[n - 1], a.polyline[n - 2]), arc);
    }
    std::sort(ends_.begin(), ends_.end());
  }
  //! The arc leaving junction vertex v towards w, kNone when none.
  std::uint32_t at(std::uint32_t v, std::uint32_t w) const
  {
    const std::uint64_t k = detail::directed_edge_key(v, w);
    auto it = std::lower_bound(ends_.begin(), ends_.end(), std::make_pair(k, std::uint32_t{ 0 }));
    return (it != ends_.end() && it->first == k) ? it->second : kNone;
  }

private:
  std::vector<std::pair<std::uint64_t, std::uint32_t>> ends_;
};

//! Index (0, 1, 2) of vertex v in face f.
int corner_of(const TriangleMesh& surface, std::uint32_t f, std::uint32_t v)
{
  const Triangle& t = surface.triangles[f];
  return t[0] == v ? 0 : (t[1] == v ? 1 : 2);
}

//! The faces around v in counter-clockwise order, starting at the border if v is on one
//! (then \p border is set).
std::vector<std::uint32_t> fan_around(const TriangleMesh& surface,
  const FaceAdjacency& adjacency,
  const VertexFaces& vf,
  std::uint32_t v,
  bool& border)
{
  // Walk clockwise to the border (if any), then counter-clockwise around v.
  std::uint32_t start = vf.faces[vf.offsets[v]];
  border = false;
  for (std::uint32_t f = start, steps = 0; steps < kMaxFanSteps; ++steps)
  {
    const std::uint32_t prev = adjacency.adjacent[3 * f + corner_of(surface, f, v)];
    if (prev == kNone)
    {
      start = f;
      border = true;
      break;
    }
    if (prev == start)
    {
      break;
    }
    f = prev;
  }
  std::vector<std::uint32_t> fan;
  for (std::uint32_t f = start, steps = 0; steps < kMaxFanSteps; ++steps)
  {
    fan.push_back(f);
    const std::uint32_t next = adjacency.adjacent[3 * f + (corner_of(surface, f, v) + 2) % 3];
    if (next == kNone || next == start)
    {
      break;
    }
    f = next;
  }
  return fan;
}

//! The wedges of the fan of junction vertex v: one per run of faces with one label.
JunctionWedges fan_wedges(const TriangleMesh& surface,
  const std::vector<std::uint32_t>& labels,
  const ArcEnds& arc_ends,
  std::uint32_t v,
  const std::vector<std::uint32_t>& fan,
  bool border)
{
  JunctionWedges jw;
  jw.on_border = border;
  // Transitions: after fan[i] (edge (v, T[fan[i]][c+2])) when the label changes.
  const std::size_t d = fan.size();
  std::vector<std::size_t> trans;
  for (std::size_t i = 0; i < d; ++i)
  {
    if (!border || i + 1 < d)
    {
      if (labels[fan[i]] != labels[fan[(i + 1) % d]])
      {
        trans.push_back(i);
      }
    }
  }
  auto ccw_edge_arc = [&](std::uint32_t f)
  { return arc_ends.at(v, surface.triangles[f][(corner_of(surface, f, v) + 2) % 3]); };
  if (border)
  {
    // Wedges: [0 .. trans[0]], ..., [trans.back()+1 .. d-1].
    std::uint32_t cw =
      arc_ends.at(v, surface.triangles[fan[0]][(corner_of(surface, fan[0], v) + 1) % 3]);
    std::size_t begin = 0;
    for (std::size_t k = 0; k <= trans.size(); ++k)
    {
      const std::size_t last = (k < trans.size()) ? trans[k] : d - 1;
      Wedge w;
      w.label = static_cast<int>(labels[fan[begin]]);
      w.arc_cw = cw;
      w.arc_ccw = ccw_edge_arc(fan[last]);
      jw.wedges.push_back(w);
      cw = w.arc_ccw;
      begin = last + 1;
    }
  }
  else if (!trans.empty())
  {
    const std::size_t nt = trans.size();
    for (std::size_t k = 0; k < nt; ++k)
    {
      Wedge w;
      w.label = static_cast<int>(labels[fan[(trans[k] + 1) % d]]);
      w.arc_cw = ccw_edge_arc(fan[trans[k]]);
      w.arc_ccw = ccw_edge_arc(fan[trans[(k + 1) % nt]]);
      jw.wedges.push_back(w);
    }
  }
  return jw;
}

} // namespace

Boundaries boundary_loops(const Assembly& out)
{
  Boundaries b;
  const std::size_t nv = out.points.size();
  const BoundaryHalfedges bh = boundary_halfedges(out);
  std::vector<std::uint8_t> used(bh.edges.size(), 0);
  b.loop_of.assign(nv, kNone);
  b.pos_in_loop.assign(nv, kNone);
  b.arc_of.assign(nv, kNone);
  b.arc_distance.assign(nv, 0.0);
  for (std::size_t h0 = 0; h0 < bh.edges.size(); ++h0)
  {
    if (used[h0])
    {
      continue;
    }
    std::vector<std::uint32_t> loop;
    if (!walk_loop(bh, h0, used, loop))
    {
      ++b.n_broken_walks;
      continue;
    }
    const std::uint32_t id = static_cast<std::uint32_t>(b.loops.size());
    for (std::size_t i = 0; i < loop.size(); ++i)
    {
      if (b.loop_of[loop[i]] != kNone)
      {
        ++b.n_shared_vertices; // on two loops (pinched): the first loop keeps it
        continue;
      }
      b.loop_of[loop[i]] = id;
      b.pos_in_loop[loop[i]] = static_cast<std::uint32_t>(i);
    }
    b.loop_piece.push_back(out.vertex_piece[loop[0]]);
    b.loops.push_back(std::move(loop));
  }
  return b;
}

void label_boundary(Boundaries& b,
  const Assembly& out,
  const TriangleMesh& surface,
  const SegmentBoundaries& sb)
{
  b.arc_vertices.assign(2 * sb.arcs.size(), {});
  label_by_nearest_arc(b, out, surface, sb);
  smooth_arc_labels(b);
  for (std::size_t li = 0; li < b.loops.size(); ++li)
  {
    for (std::uint32_t v : b.loops[li])
    {
      const std::uint32_t ai = b.arc_of[v];
      if (ai == kNone)
      {
        continue;
      }
      b.arc_vertices[2 * ai + arc_side(sb, ai, b.loop_piece[li])].push_back(v);
    }
  }
}

std::vector<JunctionWedges> junction_wedges(const TriangleMesh& surface,
  const FaceAdjacency& adjacency,
  const std::vector<std::uint32_t>& labels,
  const SegmentBoundaries& sb)
{
  const ArcEnds arc_ends(sb);
  const VertexFaces vf = compute_vertex_faces(surface);
  std::vector<JunctionWedges> result(sb.junctions.size());
  for (std::size_t ji = 0; ji < sb.junctions.size(); ++ji)
  {
    const std::uint32_t v = sb.junctions[ji].vertex;
    if (vf.offsets[v] == vf.offsets[v + 1])
    {
      continue;
    }
    bool border = false;
    const std::vector<std::uint32_t> fan = fan_around(surface, adjacency, vf, v, border);
    result[ji] = fan_wedges(surface, labels, arc_ends, v, fan, border);
  }
  return result;
}

void find_boundaries(StitchState& s)
{
  s.boundaries = boundary_loops(s.assembly);
  label_boundary(s.boundaries, s.assembly, s.surface, s.segments);
}

void find_junction_wedges(StitchState& s)
{
  s.wedges = junction_wedges(s.surface, s.adjacency, s.labels, s.segments);
}

} // namespace kcvt::stitch_detail
