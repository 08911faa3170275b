// Stitcher, part 1: piece assembly with bow-tie splitting, boundary loops, labelling of
// boundary vertices by the nearest arc of their piece, junction wedges (DESIGN §8.1-8.2).
#include "stitching/stitch_detail.h"
#include "util/union_find.h"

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
std::uint64_t key(std::uint32_t u, std::uint32_t v)
{
  return (static_cast<std::uint64_t>(u) << 32) | v;
}

//! Makes every edge-connected component consistently oriented (BFS over two-face edges),
//! keeping the orientation of the majority of its faces; returns the faces flipped.
std::size_t reorient(std::vector<Triangle>& tris)
{
  struct E
  {
    std::uint64_t k;
    std::uint32_t f;
    bool forward;
    bool operator<(const E& o) const { return k < o.k || (k == o.k && f < o.f); }
  };
  std::vector<E> e;
  for (std::uint32_t f = 0; f < tris.size(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t a = tris[f][k], b = tris[f][(k + 1) % 3];
      e.push_back({ key(std::min(a, b), std::max(a, b)), f, a < b });
    }
  }
  std::sort(e.begin(), e.end());
  // Neighbours through manifold edges: (g, same direction?).
  std::vector<std::vector<std::pair<std::uint32_t, bool>>> nb(tris.size());
  for (std::size_t i = 0; i < e.size();)
  {
    std::size_t j = i;
    while (j < e.size() && e[j].k == e[i].k)
    {
      ++j;
    }
    if (j - i == 2)
    {
      const bool same = e[i].forward == e[i + 1].forward;
      nb[e[i].f].emplace_back(e[i + 1].f, same);
      nb[e[i + 1].f].emplace_back(e[i].f, same);
    }
    i = j;
  }
  std::vector<std::int8_t> flip(tris.size(), -1);
  std::size_t n_flipped = 0;
  for (std::uint32_t f0 = 0; f0 < tris.size(); ++f0)
  {
    if (flip[f0] >= 0)
    {
      continue;
    }
    std::vector<std::uint32_t> comp{ f0 };
    flip[f0] = 0;
    for (std::size_t q = 0; q < comp.size(); ++q)
    {
      const std::uint32_t f = comp[q];
      for (const auto& [g, same] : nb[f])
      {
        if (flip[g] < 0)
        {
          flip[g] = static_cast<std::int8_t>(flip[f] ^ (same ? 1 : 0));
          comp.push_back(g);
        }
      }
    }
    std::size_t n1 = 0;
    for (std::uint32_t f : comp)
    {
      n1 += flip[f] ? 1 : 0;
    }
    const bool invert = 2 * n1 > comp.size();
    for (std::uint32_t f : comp)
    {
      if ((flip[f] != 0) != invert)
      {
        std::swap(tris[f][1], tris[f][2]);
        ++n_flipped;
      }
    }
  }
  return n_flipped;
}

} // namespace

std::size_t append_piece(Assembly& out,
  const TriangleMesh& w,
  int label,
  bool split_bowties,
  std::size_t& n_nonmanifold_edges,
  std::size_t& n_reoriented)
{
  const std::uint32_t base = static_cast<std::uint32_t>(out.points.size());
  // Only vertices used by faces are kept.
  std::vector<std::uint32_t> remap(w.n_vertices(), kNone);
  std::vector<Triangle> tris;
  tris.reserve(w.n_faces());
  for (const Triangle& t : w.triangles)
  {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
    {
      continue; // degenerate index triple: dropped
    }
    tris.push_back(t);
  }
  std::vector<Vec3> pts;
  for (Triangle& t : tris)
  {
    for (auto& c : t)
    {
      if (remap[c] == kNone)
      {
        remap[c] = static_cast<std::uint32_t>(pts.size());
        pts.push_back(w.points[c]);
      }
      c = remap[c];
    }
  }
  // Non-manifold edges are counted (left as they are).
  {
    std::vector<std::uint64_t> edges;
    for (const Triangle& t : tris)
    {
      for (int k = 0; k < 3; ++k)
      {
        const std::uint32_t a = t[k], b = t[(k + 1) % 3];
        edges.push_back(key(std::min(a, b), std::max(a, b)));
      }
    }
    std::sort(edges.begin(), edges.end());
    for (std::size_t i = 0; i < edges.size();)
    {
      std::size_t j = i;
      while (j < edges.size() && edges[j] == edges[i])
      {
        ++j;
      }
      n_nonmanifold_edges += (j - i > 2) ? 1 : 0;
      i = j;
    }
  }
  std::size_t n_split = 0;
  if (split_bowties && !tris.empty())
  {
    // Fans around each vertex: incident faces sharing a second vertex are in one fan.
    TriangleMesh tmp;
    tmp.points = pts;
    tmp.triangles = tris;
    const VertexFaces vf = compute_vertex_faces(tmp);
    const std::size_t nv = pts.size();
    for (std::size_t v = 0; v < nv; ++v)
    {
      const std::uint32_t b = vf.offsets[v], e = vf.offsets[v + 1];
      const std::uint32_t d = e - b;
      if (d < 2)
      {
        continue;
      }
      detail::UnionFind uf(d);
      for (std::uint32_t i = 0; i < d; ++i)
      {
        for (std::uint32_t j = i + 1; j < d; ++j)
        {
          const Triangle& ti = tris[vf.faces[b + i]];
          const Triangle& tj = tris[vf.faces[b + j]];
          bool share = false;
          for (auto x : ti)
          {
            if (x == v)
            {
              continue;
            }
            for (auto y : tj)
            {
              share = share || (x == y);
            }
          }
          if (share)
          {
            uf.unite(i, j);
          }
        }
      }
      std::vector<std::uint32_t> root_copy(d, kNone);
      const std::uint32_t r0 = uf.find(0);
      root_copy[r0] = static_cast<std::uint32_t>(v);
      for (std::uint32_t i = 0; i < d; ++i)
      {
        const std::uint32_t r = uf.find(i);
        if (root_copy[r] == kNone)
        {
          root_copy[r] = static_cast<std::uint32_t>(pts.size());
          pts.push_back(pts[v]);
          ++n_split;
        }
        if (root_copy[r] != v)
        {
          for (auto& c : tris[vf.faces[b + i]])
          {
            if (c == v)
            {
              c = root_copy[r];
            }
          }
        }
      }
    }
  }
  n_reoriented += reorient(tris);
  for (const Vec3& p : pts)
  {
    out.points.push_back(p);
    out.vertex_piece.push_back(label);
  }
  for (Triangle t : tris)
  {
    for (auto& c : t)
    {
      c += base;
    }
    out.triangles.push_back(t);
    out.face_label.push_back(label);
    out.face_kind.push_back(StitchFaceKind::Piece);
  }
  return n_split;
}

Boundaries boundary_loops(const Assembly& out)
{
  Boundaries b;
  const std::size_t nv = out.points.size();
  std::vector<std::uint64_t> directed;
  directed.reserve(3 * out.triangles.size());
  for (const Triangle& t : out.triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      directed.push_back(key(t[k], t[(k + 1) % 3]));
    }
  }
  std::sort(directed.begin(), directed.end());
  // Boundary halfedges u->v: no face has v->u. Outgoing lists per vertex (CSR).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> bnd;
  for (std::uint64_t h : directed)
  {
    const std::uint32_t u = static_cast<std::uint32_t>(h >> 32), v = static_cast<std::uint32_t>(h);
    if (!std::binary_search(directed.begin(), directed.end(), key(v, u)))
    {
      bnd.emplace_back(u, v);
    }
  }
  bnd.erase(std::unique(bnd.begin(), bnd.end()), bnd.end());
  std::vector<std::uint32_t> off(nv + 1, 0);
  for (const auto& e : bnd)
  {
    ++off[e.first + 1];
  }
  for (std::size_t v = 0; v < nv; ++v)
  {
    off[v + 1] += off[v];
  }
  std::vector<std::uint8_t> used(bnd.size(), 0);
  b.loop_of.assign(nv, kNone);
  b.pos_in_loop.assign(nv, kNone);
  b.arc_of.assign(nv, kNone);
  b.arc_distance.assign(nv, 0.0);
  for (std::size_t h0 = 0; h0 < bnd.size(); ++h0)
  {
    if (used[h0])
    {
      continue;
    }
    std::vector<std::uint32_t> loop;
    std::size_t h = h0;
    bool ok = true;
    while (true)
    {
      used[h] = 1;
      loop.push_back(bnd[h].first);
      const std::uint32_t v = bnd[h].second;
      if (v == bnd[h0].first)
      {
        break;
      }
      std::size_t next = kNone;
      for (std::uint32_t i = off[v]; i < off[v + 1]; ++i)
      {
        if (!used[i])
        {
          next = i;
          break;
        }
      }
      if (next == kNone)
      {
        ok = false;
        break;
      }
      h = next;
    }
    if (!ok)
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
  using K = CGAL::Simple_cartesian<double>;
  using Segment = K::Segment_3;
  using Iter = std::vector<Segment>::const_iterator;
  using Primitive = CGAL::AABB_segment_primitive<K, Iter>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  auto pt = [](const Vec3& p) { return K::Point_3(p.x, p.y, p.z); };

  int max_label = -1;
  for (const Arc& a : sb.arcs)
  {
    max_label = std::max({ max_label, a.region_a, a.region_b });
  }
  for (int l : b.loop_piece)
  {
    max_label = std::max(max_label, l);
  }
  b.arc_vertices.assign(2 * sb.arcs.size(), {});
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
        segs.emplace_back(pt(p), pt(q));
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
        const auto q = pt(out.points[v]);
        const auto hit = tree.closest_point_and_primitive(q);
        b.arc_of[v] = seg_arc[static_cast<std::size_t>(hit.second - segs.cbegin())];
        b.arc_distance[v] = std::sqrt(CGAL::squared_distance(q, hit.first));
      }
    }
  }
  // 3-vertex majority filter against flicker.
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
  for (std::size_t li = 0; li < b.loops.size(); ++li)
  {
    for (std::uint32_t v : b.loops[li])
    {
      const std::uint32_t ai = b.arc_of[v];
      if (ai == kNone)
      {
        continue;
      }
      const int side = (sb.arcs[ai].region_a == b.loop_piece[li]) ? 0 : 1;
      b.arc_vertices[2 * ai + side].push_back(v);
    }
  }
}

std::vector<JunctionWedges> junction_wedges(const TriangleMesh& surface,
  const FaceAdjacency& adjacency,
  const std::vector<std::uint32_t>& labels,
  const SegmentBoundaries& sb)
{
  // (junction vertex, next vertex along the arc) -> arc.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> ends;
  for (std::size_t ai = 0; ai < sb.arcs.size(); ++ai)
  {
    const Arc& a = sb.arcs[ai];
    if (a.closed || a.polyline.size() < 2)
    {
      continue;
    }
    const std::size_t n = a.polyline.size();
    ends.emplace_back(key(a.polyline[0], a.polyline[1]), static_cast<std::uint32_t>(ai));
    ends.emplace_back(key(a.polyline[n - 1], a.polyline[n - 2]), static_cast<std::uint32_t>(ai));
  }
  std::sort(ends.begin(), ends.end());
  auto arc_at = [&](std::uint32_t v, std::uint32_t w) -> std::uint32_t
  {
    auto it =
      std::lower_bound(ends.begin(), ends.end(), std::make_pair(key(v, w), std::uint32_t{ 0 }));
    return (it != ends.end() && it->first == key(v, w)) ? it->second : kNone;
  };
  const VertexFaces vf = compute_vertex_faces(surface);
  std::vector<JunctionWedges> result(sb.junctions.size());
  for (std::size_t ji = 0; ji < sb.junctions.size(); ++ji)
  {
    const std::uint32_t v = sb.junctions[ji].vertex;
    if (vf.offsets[v] == vf.offsets[v + 1])
    {
      continue;
    }
    auto corner = [&](std::uint32_t f)
    {
      const Triangle& t = surface.triangles[f];
      return t[0] == v ? 0 : (t[1] == v ? 1 : 2);
    };
    // Walk clockwise to the border (if any), then counter-clockwise around v.
    std::uint32_t start = vf.faces[vf.offsets[v]];
    bool border = false;
    for (std::uint32_t f = start, steps = 0; steps < 1000; ++steps)
    {
      const std::uint32_t prev = adjacency.adjacent[3 * f + corner(f)];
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
    for (std::uint32_t f = start, steps = 0; steps < 1000; ++steps)
    {
      fan.push_back(f);
      const std::uint32_t next = adjacency.adjacent[3 * f + (corner(f) + 2) % 3];
      if (next == kNone || next == start)
      {
        break;
      }
      f = next;
    }
    JunctionWedges& jw = result[ji];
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
    { return arc_at(v, surface.triangles[f][(corner(f) + 2) % 3]); };
    if (border)
    {
      // Wedges: [0 .. trans[0]], ..., [trans.back()+1 .. d-1].
      std::uint32_t cw = arc_at(v, surface.triangles[fan[0]][(corner(fan[0]) + 1) % 3]);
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
  }
  return result;
}

} // namespace kcvt::stitch_detail
