// Stitcher, the pieces as the stitch starts from them (DESIGN §8.1, §8.5): degenerate
// pieces dropped and their regions merged into neighbours, the other pieces appended to the
// assembly (stray components dropped, bow-ties split, components consistently oriented),
// each compared with its M_i, and the spurious small holes of a remesh filled.
#include "stitching/stitch_detail.h"
#include "util/edge_key.h"
#include "util/union_find.h"

#include "kcvt/metrics.h"
#include "kcvt/submesh.h"

#include <algorithm>
#include <map>
#include <set>
#include <string>

namespace kcvt::stitch_detail
{

namespace
{

//! A chain of degenerate regions merges one step per round; this bounds the rounds.
constexpr int kMaxMergeRounds = 64;

//! The faces of the \p keep largest (by area) vertex-connected components of \p w: a piece
//! whose remesh has more components than the piece itself has stray bits (a thin strip or a
//! corner the seeds could not cover); they are dropped and their gap is stitched over.
TriangleMesh keep_largest_components(const TriangleMesh& w, std::size_t keep, std::size_t& dropped)
{
  detail::UnionFind uf(w.n_vertices());
  for (const Triangle& t : w.triangles)
  {
    uf.unite(t[0], t[1]);
    uf.unite(t[1], t[2]);
  }
  std::map<std::uint32_t, double> area;
  for (std::size_t f = 0; f < w.n_faces(); ++f)
  {
    area[uf.find(w.triangles[f][0])] += face_area(w, f);
  }
  if (area.size() <= keep)
  {
    return w;
  }
  std::vector<std::pair<double, std::uint32_t>> order;
  for (const auto& [root, a] : area)
  {
    order.push_back({ -a, root });
  }
  std::sort(order.begin(), order.end());
  std::set<std::uint32_t> kept;
  for (std::size_t i = 0; i < keep; ++i)
  {
    kept.insert(order[i].second);
  }
  TriangleMesh out;
  out.points = w.points;
  for (std::size_t f = 0; f < w.n_faces(); ++f)
  {
    if (kept.count(uf.find(w.triangles[f][0])))
    {
      out.triangles.push_back(w.triangles[f]);
    }
  }
  dropped += area.size() - keep;
  return out;
}

//! Merges labels of empty/degenerate pieces into the neighbour with the longest shared
//! boundary; returns the new per-face labels.
std::vector<std::uint32_t> merge_degenerate(const TriangleMesh& s,
  const FaceAdjacency& adj,
  std::vector<std::uint32_t> labels,
  std::vector<std::uint8_t> degenerate)
{
  for (int round = 0; round < kMaxMergeRounds; ++round)
  {
    std::map<std::pair<std::uint32_t, std::uint32_t>, double> shared;
    for (std::size_t f = 0; f < s.n_faces(); ++f)
    {
      for (int k = 0; k < 3; ++k)
      {
        const std::uint32_t g = adj.adjacent[3 * f + k];
        if (g != kNone && labels[g] != labels[f])
        {
          shared[{ labels[f], labels[g] }] += distance(s.corner(f, k), s.corner(f, (k + 1) % 3));
        }
      }
    }
    std::vector<std::uint32_t> target(degenerate.size(), kNone);
    std::vector<double> best(degenerate.size(), -1);
    for (const auto& [pr, len] : shared)
    {
      if (degenerate[pr.first] && !degenerate[pr.second] && len > best[pr.first])
      {
        best[pr.first] = len;
        target[pr.first] = pr.second;
      }
    }
    bool changed = false, left = false;
    for (auto& l : labels)
    {
      if (degenerate[l])
      {
        if (target[l] != kNone)
        {
          l = target[l];
          changed = true;
        }
        else
        {
          left = true;
        }
      }
    }
    if (!left || !changed)
    {
      break;
    }
  }
  return labels;
}

//! The faces of \p w without degenerate index triples, on the vertices they use (in order of
//! first use); their points in \p pts.
std::vector<Triangle> used_faces(const TriangleMesh& w, std::vector<Vec3>& pts)
{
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
  return tris;
}

//! Number of undirected edges with more than two faces.
std::size_t count_nonmanifold_edges(const std::vector<Triangle>& tris)
{
  std::size_t n = 0;
  detail::for_each_edge_count(
    tris, [&](std::uint64_t, std::size_t faces) { n += faces > 2 ? 1 : 0; });
  return n;
}

//! Whether faces ti and tj, both incident to v, share a vertex other than v.
bool share_second_vertex(const Triangle& ti, const Triangle& tj, std::size_t v)
{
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
  return share;
}

//! Gives every fan of faces around a vertex but the first its own copy of the vertex
//! (incident faces sharing a second vertex are in one fan); returns the copies made.
std::size_t split_bowtie_vertices(std::vector<Vec3>& pts, std::vector<Triangle>& tris)
{
  TriangleMesh tmp;
  tmp.points = pts;
  tmp.triangles = tris;
  const VertexFaces vf = compute_vertex_faces(tmp);
  const std::size_t nv = pts.size();
  std::size_t n_split = 0;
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
        if (share_second_vertex(tris[vf.faces[b + i]], tris[vf.faces[b + j]], v))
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
  return n_split;
}

//! Neighbours of every face through its two-face edges: (g, same direction?).
std::vector<std::vector<std::pair<std::uint32_t, bool>>> manifold_neighbours(
  const std::vector<Triangle>& tris)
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
      e.push_back({ detail::edge_key(a, b), f, a < b });
    }
  }
  std::sort(e.begin(), e.end());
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
  return nb;
}

//! Makes every edge-connected component consistently oriented (BFS over two-face edges),
//! keeping the orientation of the majority of its faces; returns the faces flipped.
std::size_t reorient(std::vector<Triangle>& tris)
{
  const auto nb = manifold_neighbours(tris);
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
  std::vector<Vec3> pts;
  std::vector<Triangle> tris = used_faces(w, pts);
  n_nonmanifold_edges += count_nonmanifold_edges(tris); // counted, left as they are
  std::size_t n_split = 0;
  if (split_bowties && !tris.empty())
  {
    n_split = split_bowtie_vertices(pts, tris);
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
    out.add_face(t, label, StitchFaceKind::Piece);
  }
  return n_split;
}

void merge_degenerate_pieces(StitchState& s)
{
  const TriangleMesh& surface = s.surface;
  const int n_labels = s.n_labels();
  StitchResult& R = s.result;
  s.adjacency = compute_face_adjacency(surface);
  std::vector<double> area_m(n_labels, 0), area_w(n_labels, 0);
  for (std::size_t f = 0; f < surface.n_faces(); ++f)
  {
    area_m[s.face_label[f]] += face_area(surface, f);
  }
  s.degenerate.assign(n_labels, 0);
  for (int l = 0; l < n_labels; ++l)
  {
    if (area_m[l] <= 0)
    {
      continue;
    }
    if (s.piece_of_label[l] >= 0)
    {
      area_w[l] = surface_area(s.pieces[s.piece_of_label[l]].mesh);
    }
    if (area_w[l] < s.params.degenerate_area_ratio * area_m[l])
    {
      s.degenerate[l] = 1;
      ++R.n_empty_pieces;
      R.validation.messages.push_back("piece " + std::to_string(l) + " degenerate (remesh area " +
        std::to_string(area_w[l]) + " of " + std::to_string(area_m[l]) +
        "), merged into a neighbour");
    }
  }
  s.labels.assign(s.face_label.begin(), s.face_label.end());
  if (R.n_empty_pieces > 0)
  {
    s.labels = merge_degenerate(surface, s.adjacency, s.labels, s.degenerate);
  }
  s.segments = compute_segment_boundaries(surface, s.adjacency, s.labels);
  // Topology of each (merged) M_i, once: its remesh keeps at most M_i's number of
  // components, and check_pieces() compares loops and components.
  s.m_topology.assign(n_labels, TopologyReport{});
  const std::vector<int> merged(s.labels.begin(), s.labels.end());
  const std::vector<SubMesh> ms = split_by_label(surface, merged, n_labels);
  for (int l = 0; l < n_labels; ++l)
  {
    if (ms[l].mesh.n_faces() > 0)
    {
      s.m_topology[l] = analyse_topology(ms[l].mesh);
    }
  }
}

void assemble_pieces(StitchState& s)
{
  StitchResult& R = s.result;
  for (int l = 0; l < s.n_labels(); ++l)
  {
    if (s.piece_of_label[l] < 0 || s.degenerate[l])
    {
      continue;
    }
    std::size_t dropped = 0;
    const TriangleMesh w = keep_largest_components(s.pieces[s.piece_of_label[l]].mesh,
      std::max<std::size_t>(1, s.m_topology[l].n_components),
      dropped);
    if (dropped > 0)
    {
      R.validation.messages.push_back("piece " + std::to_string(l) + ": " +
        std::to_string(dropped) + " stray component(s) of its remesh dropped (M_i has " +
        std::to_string(s.m_topology[l].n_components) + ")");
    }
    R.n_bowties_split += append_piece(s.assembly,
      w,
      l,
      s.params.split_bowties,
      R.n_nonmanifold_piece_edges,
      R.n_reoriented_piece_faces);
  }
}

void check_pieces(StitchState& s)
{
  StitchResult& R = s.result;
  std::vector<std::size_t> w_loops(s.n_labels(), 0);
  for (int l : s.boundaries.loop_piece)
  {
    ++w_loops[l];
  }
  for (int l = 0; l < s.n_labels(); ++l)
  {
    PieceCheck c;
    c.label = l;
    c.degenerate = s.degenerate[l] != 0;
    if (!c.degenerate && s.m_topology[l].n_faces > 0)
    {
      const TopologyReport& tm = s.m_topology[l];
      c.m_loops = tm.n_boundary_loops;
      c.m_components = tm.n_components;
      c.w_loops = w_loops[l];
      if (s.piece_of_label[l] >= 0)
      {
        c.w_components = analyse_topology(s.pieces[s.piece_of_label[l]].mesh).n_components;
      }
      if (c.w_loops != c.m_loops || c.w_components != c.m_components)
      {
        ++R.n_piece_mismatches;
        R.validation.messages.push_back("piece " + std::to_string(l) + ": remesh has " +
          std::to_string(c.w_loops) + " loops / " + std::to_string(c.w_components) +
          " components, M_i has " + std::to_string(c.m_loops) + " / " +
          std::to_string(c.m_components));
      }
    }
    R.piece_checks.push_back(c);
  }
}

void prefill_spurious_holes(StitchState& s)
{
  // A remesh with more loops than M_i has spurious holes (TBP violations): its smallest
  // extra loops are filled before matching, so that they neither attract connectors nor
  // split the loop along a closed arc.
  Assembly& A = s.assembly;
  const Boundaries& B = s.boundaries;
  StitchResult& R = s.result;
  EdgeSet edges(A.triangles);
  auto exists = [&](std::uint32_t u, std::uint32_t v) { return edges.contains(u, v); };
  bool filled = false;
  for (const PieceCheck& c : R.piece_checks)
  {
    if (c.degenerate || c.w_loops <= c.m_loops)
    {
      continue;
    }
    std::vector<std::pair<std::size_t, std::size_t>> by_size;
    for (std::size_t li = 0; li < B.loops.size(); ++li)
    {
      if (B.loop_piece[li] == c.label)
      {
        by_size.emplace_back(B.loops[li].size(), li);
      }
    }
    std::sort(by_size.begin(), by_size.end());
    for (std::size_t k = 0;
         k < c.w_loops - c.m_loops && by_size[k].first <= s.params.prefill_max_loop_size;
         ++k)
    {
      const auto& loop = B.loops[by_size[k].second];
      const std::vector<std::uint32_t> rev(loop.rbegin(), loop.rend());
      for (const Triangle& t : triangulate_polygon(A.points, rev, s.params.gamma, exists))
      {
        edges.insert(t);
        A.add_face(t, c.label, StitchFaceKind::Fallback);
        filled = true;
      }
      ++R.n_prefilled_holes;
    }
  }
  if (filled)
  {
    find_boundaries(s);
  }
}

} // namespace kcvt::stitch_detail
