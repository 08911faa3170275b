// The dual of the piece-restricted Voronoi partition of S and its closed-ball check
// (DESIGN §20). Inside a piece the dual is the piece's RDT; along a border between two
// pieces every change of cell on one side is a triangle with the cell across; at a mesh
// vertex where pieces meet, the cells around it in counter-clockwise order are a polygon.
#include "stitching/dual_partition.h"

#include "kcvt/stitching.h"
#include "kcvt/topology.h"

#include "util/edge_key.h"

#include <algorithm>
#include <unordered_map>
#include <unordered_set>

namespace kcvt::dual_detail
{

namespace
{

// Corner k of facet f is at which position of T[f] the vertex v sits.
int corner_of(const Triangle& t, std::uint32_t v)
{
  return t[0] == v ? 0 : t[1] == v ? 1 : 2;
}

// The faces on each undirected edge of a triangle list, as a sorted vector (the checks of
// the dual look edges up; a hash map cost more than the sort, DESIGN §20 costs).
class EdgeCounts
{
public:
  explicit EdgeCounts(const std::vector<Triangle>& triangles)
  {
    detail::for_each_edge_count(triangles,
      [&](std::uint64_t key, std::size_t n)
      {
        keys_.push_back(key);
        counts_.push_back(static_cast<int>(n));
      });
  }
  //! The faces on edge \p key (0 when it is no edge).
  int count(std::uint64_t key) const
  {
    const auto it = std::lower_bound(keys_.begin(), keys_.end(), key);
    return it != keys_.end() && *it == key ? counts_[static_cast<std::size_t>(it - keys_.begin())]
                                           : 0;
  }
  //! Calls f(key, count) for every edge, in increasing key order.
  template <typename F>
  void for_each(F&& f) const
  {
    for (std::size_t i = 0; i < keys_.size(); ++i)
    {
      f(keys_[i], counts_[i]);
    }
  }

private:
  std::vector<std::uint64_t> keys_;
  std::vector<int> counts_;
};

// The faces around v in counter-clockwise order (face f = (v, a, b) is followed by the face
// that starts at b); open when v is on the border (then the fan starts at a border edge).
void order_fan(const TriangleMesh& s,
  const VertexFaces& vf,
  std::uint32_t v,
  std::vector<std::uint32_t>& fan,
  bool& open)
{
  const std::uint32_t b0 = vf.offsets[v], b1 = vf.offsets[v + 1];
  std::vector<std::pair<std::uint32_t, std::uint32_t>> next_of; // (a, face)
  std::vector<std::uint32_t> prev_vertex;                       // b of each face
  for (std::uint32_t i = b0; i < b1; ++i)
  {
    const Triangle& t = s.triangles[vf.faces[i]];
    const int k = corner_of(t, v);
    next_of.push_back({ t[(k + 1) % 3], vf.faces[i] });
    prev_vertex.push_back(t[(k + 2) % 3]);
  }
  std::sort(next_of.begin(), next_of.end());
  // The start: a face whose a is no face's b (an open fan), else the first face.
  std::vector<std::uint32_t> bs = prev_vertex;
  std::sort(bs.begin(), bs.end());
  std::uint32_t start = vf.faces[b0];
  open = false;
  for (const auto& [a, f] : next_of)
  {
    if (!std::binary_search(bs.begin(), bs.end(), a))
    {
      start = f;
      open = true;
      break;
    }
  }
  fan.clear();
  std::uint32_t f = start;
  for (std::uint32_t guard = 0; guard < b1 - b0; ++guard)
  {
    fan.push_back(f);
    const Triangle& t = s.triangles[f];
    const std::uint32_t b = t[(corner_of(t, v) + 2) % 3];
    auto it = std::lower_bound(next_of.begin(), next_of.end(), std::make_pair(b, std::uint32_t(0)));
    if (it == next_of.end() || it->first != b || it->second == start)
    {
      break;
    }
    f = it->second;
  }
}

} // namespace

SurfaceIndex index_surface(const TriangleMesh& surface)
{
  SurfaceIndex index;
  const VertexFaces vf = compute_vertex_faces(surface);
  index.fan_offsets.push_back(0);
  index.fan_is_open.assign(surface.n_vertices(), 0);
  std::vector<std::uint32_t> fan;
  for (std::uint32_t v = 0; v < surface.n_vertices(); ++v)
  {
    bool open = false;
    if (vf.offsets[v + 1] > vf.offsets[v])
    {
      order_fan(surface, vf, v, fan, open);
      index.fan.insert(index.fan.end(), fan.begin(), fan.end());
    }
    index.fan_is_open[v] = open ? 1 : 0;
    index.fan_offsets.push_back(static_cast<std::uint32_t>(index.fan.size()));
  }
  // The border loops: each border edge a -> b (as its facet runs it) is followed by the
  // border edge that starts at b.
  const FaceAdjacency adj = compute_face_adjacency(surface);
  std::unordered_map<std::uint32_t, std::pair<std::uint32_t, int>> from; // a -> (facet, k)
  std::vector<std::pair<std::uint32_t, int>> edges;
  for (std::uint32_t f = 0; f < surface.n_faces(); ++f)
  {
    for (int k = 0; k < 3; ++k)
    {
      if (adj.across(f, k) == kNone)
      {
        from[surface.triangles[f][k]] = { f, k };
        edges.push_back({ f, k });
      }
    }
  }
  std::unordered_map<std::uint64_t, std::uint8_t> done;
  index.border_loop_offsets.push_back(0);
  for (const auto& [f0, k0] : edges)
  {
    std::uint32_t f = f0;
    int k = k0;
    while (true)
    {
      const Triangle& t = surface.triangles[f];
      const std::uint64_t key = detail::edge_key(t[k], t[(k + 1) % 3]);
      if (done[key]++)
      {
        break;
      }
      index.border_loop_edges.push_back(key);
      index.border_loop_facets.push_back(f);
      auto it = from.find(t[(k + 1) % 3]);
      if (it == from.end())
      {
        break;
      }
      f = it->second.first;
      k = it->second.second;
    }
    if (index.border_loop_edges.size() > index.border_loop_offsets.back())
    {
      index.border_loop_offsets.push_back(
        static_cast<std::uint32_t>(index.border_loop_edges.size()));
    }
  }
  return index;
}

namespace
{

// The partition being assembled.
struct Builder
{
  const TriangleMesh& s;
  const std::vector<int>& face_label;
  const SurfaceIndex& index;
  const std::vector<std::uint32_t>& first_seed;
  std::vector<BorderInterval> border;        // all pieces', global cells, sorted
  std::vector<std::uint32_t> corner_cell;    // 3 per facet
  std::vector<std::uint8_t> on_border;       // per global cell: it meets the border of S
  std::vector<std::uint8_t> empty;           // per global cell: it misses its piece
  std::vector<int> cell_label;               // per global cell: its piece
  const std::vector<Vec3>* points = nullptr; // per global cell: its seed
  // Per border loop of S with three runs or more: the cells along it, and a point of each
  // run (border_runs).
  std::vector<std::vector<std::pair<std::uint32_t, Vec3>>> loop_cells;
  DualMesh d;

  void add(const Triangle& t, DualFaceKind kind, int label, int label2, const Vec3& at)
  {
    d.triangles.push_back(t);
    d.kind.push_back(kind);
    d.label.push_back(label);
    d.label2.push_back(label2);
    d.at.push_back(at);
  }
  Vec3 on_edge(std::uint64_t key, double t) const
  {
    const Vec3& a = s.points[detail::edge_key_first(key)];
    const Vec3& b = s.points[detail::edge_key_second(key)];
    return a + t * (b - a);
  }
  // The facet edge {lo, hi} runs lo -> hi in facet f.
  bool forward(std::uint32_t f, std::uint64_t key) const
  {
    const Triangle& t = s.triangles[f];
    const std::uint32_t lo = detail::edge_key_first(key);
    const int k = corner_of(t, lo);
    return t[(k + 1) % 3] == detail::edge_key_second(key);
  }
};

void gather_pieces(Builder& B, const std::vector<PiecePartition>& pieces)
{
  B.corner_cell.assign(3 * B.s.n_faces(), kNone);
  for (const PiecePartition& p : pieces)
  {
    if (p.label < 0)
    {
      continue;
    }
    const std::uint32_t off = B.first_seed[static_cast<std::size_t>(p.label)];
    for (std::size_t i = 0; i < p.triangles.size(); ++i)
    {
      const Triangle& t = p.triangles[i];
      B.add({ t[0] + off, t[1] + off, t[2] + off },
        DualFaceKind::VoronoiVertex,
        p.label,
        -1,
        p.triangle_at[i]);
    }
    for (BorderInterval b : p.border)
    {
      b.cell += off;
      B.border.push_back(b);
    }
    for (const CornerCell& c : p.corners)
    {
      B.corner_cell[3 * c.facet + static_cast<std::uint32_t>(c.corner)] = c.cell + off;
    }
    B.d.failures.insert(B.d.failures.end(), p.failures.begin(), p.failures.end());
    B.d.n_nondisk += p.n_nondisk;
  }
  std::sort(B.border.begin(),
    B.border.end(),
    [](const BorderInterval& a, const BorderInterval& b)
    {
      return a.edge != b.edge ? a.edge < b.edge
        : a.facet != b.facet  ? a.facet < b.facet
                              : a.t0 < b.t0;
    });
}

// The cells along one side of an edge in the direction of traversal, with the parameter s
// (in that direction) where each begins.
std::vector<std::pair<double, std::uint32_t>> side_sequence(const BorderInterval* b,
  const BorderInterval* e,
  bool ascending)
{
  std::vector<std::pair<double, std::uint32_t>> seq;
  for (const BorderInterval* it = b; it != e; ++it)
  {
    seq.push_back({ ascending ? it->t0 : 1.0 - it->t1, it->cell });
  }
  std::sort(seq.begin(), seq.end());
  return seq;
}

// Edge {lo, hi} between facet fa (piece la) and fb (piece lb): walking it the way fa runs
// it, a change a -> b of fa's cell with c across is the triangle (b, a, c); a change
// c -> d across with a on fa's side is (c, d, a).
void zip_edge(Builder& B,
  std::uint64_t key,
  const BorderInterval* a0,
  const BorderInterval* a1,
  const BorderInterval* b1)
{
  const std::uint32_t fa = a0->facet;
  const int la = B.face_label[fa], lb = B.face_label[a1->facet];
  const bool asc = B.forward(fa, key);
  const auto A = side_sequence(a0, a1, asc);
  const auto C = side_sequence(a1, b1, asc);
  std::size_t i = 1, j = 1;
  std::uint32_t ca = A.front().second, cc = C.front().second;
  while (i < A.size() || j < C.size())
  {
    const bool take_a = j >= C.size() || (i < A.size() && A[i].first <= C[j].first);
    const double s = take_a ? A[i].first : C[j].first;
    const Vec3 at = B.on_edge(key, asc ? s : 1.0 - s);
    if (take_a)
    {
      const std::uint32_t nb = A[i++].second;
      B.add({ nb, ca, cc }, DualFaceKind::Border, la, lb, at);
      ca = nb;
    }
    else
    {
      const std::uint32_t nd = C[j++].second;
      B.add({ cc, nd, ca }, DualFaceKind::Border, lb, la, at);
      cc = nd;
    }
  }
}

void zip_borders(Builder& B)
{
  const std::vector<BorderInterval>& all = B.border;
  for (std::size_t b = 0; b < all.size();)
  {
    std::size_t e = b;
    while (e < all.size() && all[e].edge == all[b].edge)
    {
      ++e;
    }
    std::size_t m = b;
    while (m < e && all[m].facet == all[b].facet)
    {
      ++m;
    }
    // Two sides of different pieces: a border between pieces (one side: S's border).
    if (m < e && B.face_label[all[b].facet] != B.face_label[all[m].facet])
    {
      zip_edge(B, all[b].edge, &all[b], &all[m], &all[e]);
    }
    b = e;
  }
}

// Where pieces meet at a mesh vertex, the cells around it (counter-clockwise, runs merged)
// are a polygon of the dual; a cell twice in it breaks the closed-ball property. The polygon
// is triangulated by triangulate_junction() against S's normal at the vertex.
void junction_polygons(Builder& B)
{
  // The edges of the triangles so far, and of the junction triangles added since.
  const EdgeCounts edges(B.d.triangles);
  std::unordered_set<std::uint64_t> added;
  const auto add_edges = [&added](const Triangle& t)
  {
    for (int k = 0; k < 3; ++k)
    {
      added.insert(detail::edge_key(t[k], t[(k + 1) % 3]));
    }
  };
  std::vector<Vec3> corners;
  std::vector<std::uint32_t> cells;
  std::vector<int> labels;
  for (std::uint32_t v = 0; v < B.s.n_vertices(); ++v)
  {
    const std::uint32_t f0 = B.index.fan_offsets[v], f1 = B.index.fan_offsets[v + 1];
    // Most vertices are inside a piece: their labels alone say so, before their cells are
    // read.
    bool several = false;
    for (std::uint32_t i = f0 + 1; i < f1 && !several; ++i)
    {
      several = B.face_label[B.index.fan[i]] != B.face_label[B.index.fan[f0]];
    }
    if (!several)
    {
      continue;
    }
    cells.clear();
    labels.clear();
    bool missing = false;
    for (std::uint32_t i = f0; i < f1; ++i)
    {
      const std::uint32_t f = B.index.fan[i];
      const std::uint32_t c =
        B.corner_cell[3 * f + static_cast<std::uint32_t>(corner_of(B.s.triangles[f], v))];
      missing = missing || c == kNone;
      if (cells.empty() || cells.back() != c)
      {
        cells.push_back(c);
        labels.push_back(B.face_label[f]);
      }
    }
    if (!B.index.fan_is_open[v] && cells.size() > 1 && cells.front() == cells.back())
    {
      cells.pop_back();
      labels.pop_back();
    }
    if (missing)
    {
      for (int l : labels)
      {
        B.d.failures.push_back({ l, B.s.points[v] });
      }
      continue;
    }
    if (cells.size() < 3)
    {
      continue;
    }
    std::vector<std::uint32_t> sorted = cells;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end())
    {
      ++B.d.n_degenerate;
      for (int l : labels)
      {
        B.d.failures.push_back({ l, B.s.points[v] });
      }
      continue;
    }
    Vec3 normal{};
    corners.clear();
    for (std::uint32_t i = f0; i < f1; ++i)
    {
      const Triangle& t = B.s.triangles[B.index.fan[i]];
      normal += cross(B.s.points[t[1]] - B.s.points[t[0]], B.s.points[t[2]] - B.s.points[t[0]]);
    }
    for (std::uint32_t c : cells)
    {
      // Without the seeds' positions every corner is v: the first fan of best quality.
      corners.push_back(B.points ? (*B.points)[c] : B.s.points[v]);
    }
    const auto exists = [&](std::size_t i, std::size_t j)
    {
      const std::uint64_t key = detail::edge_key(cells[i], cells[j]);
      return edges.count(key) > 0 || added.count(key) > 0;
    };
    for (const auto& [i, k, j] : triangulate_junction(corners, normal, exists))
    {
      const Triangle t{ cells[i], cells[k], cells[j] };
      B.add(t, DualFaceKind::Junction, labels[i], labels[k], B.s.points[v]);
      add_edges(t);
    }
  }
}

// Along the border of S a cell must appear in one run of one loop: a cell that touches the
// border twice spans a strip of S and its dual misses the triangles between. The seed for a
// second run goes to the middle of its interval farthest from the cell's seed, not to where
// the run begins: that point is on the bisector with the cell before, whose seed (on the
// border too) may be as close to it as the cell's own, so a seed there would be refused as
// a near-duplicate and the run would stay.
void border_runs(Builder& B)
{
  const SurfaceIndex& I = B.index;
  struct Run
  {
    std::uint32_t cell;
    int label;
    Vec3 at;
    double far = -1; // squared distance of at to the cell's seed
  };
  std::vector<BorderInterval> side;
  std::vector<std::uint32_t> loop_of(B.on_border.size(), kNone); // the first loop of a cell
  for (std::size_t l = 0; l + 1 < I.border_loop_offsets.size(); ++l)
  {
    std::vector<Run> runs;
    for (std::uint32_t e = I.border_loop_offsets[l]; e < I.border_loop_offsets[l + 1]; ++e)
    {
      const std::uint64_t key = I.border_loop_edges[e];
      const std::uint32_t f = I.border_loop_facets[e];
      BorderInterval probe;
      probe.edge = key;
      probe.facet = f;
      auto lo = std::lower_bound(B.border.begin(),
        B.border.end(),
        probe,
        [](const BorderInterval& a, const BorderInterval& b)
        { return a.edge != b.edge ? a.edge < b.edge : a.facet < b.facet; });
      auto hi = lo;
      while (hi != B.border.end() && hi->edge == key && hi->facet == f)
      {
        ++hi;
      }
      const bool asc = B.forward(f, key);
      side.assign(lo, hi);
      std::sort(side.begin(),
        side.end(),
        [asc](const BorderInterval& a, const BorderInterval& b)
        { return asc ? a.t0 < b.t0 : a.t1 > b.t1; });
      for (const BorderInterval& b : side)
      {
        B.on_border[b.cell] = 1;
        const Vec3 mid = B.on_edge(key, 0.5 * (b.t0 + b.t1));
        if (runs.empty() || runs.back().cell != b.cell)
        {
          runs.push_back({ b.cell, B.face_label[f], mid });
        }
        const double d2 = B.points ? squared_distance(mid, (*B.points)[b.cell]) : 0.0;
        if (d2 > runs.back().far)
        {
          runs.back().at = mid;
          runs.back().far = d2;
        }
      }
    }
    if (runs.size() > 1 && runs.front().cell == runs.back().cell)
    {
      runs.pop_back();
    }
    // A border loop of the dual needs three cells at least: fewer swallow the hole (a cell
    // around all of it is an annulus, two make a loop of two edges). Seeds at its thirds.
    const std::uint32_t e0 = I.border_loop_offsets[l], ne = I.border_loop_offsets[l + 1] - e0;
    if (runs.size() < 3 && ne > 0)
    {
      ++B.d.n_border_arcs;
      for (std::uint32_t k = 0; k < 3; ++k)
      {
        const std::uint32_t e = e0 + k * ne / 3;
        B.d.failures.push_back({ B.face_label[I.border_loop_facets[e]],
          B.on_edge(I.border_loop_edges[e], 0.5),
          false,
          true });
      }
    }
    if (runs.size() >= 3)
    {
      B.loop_cells.emplace_back();
      for (const Run& r : runs)
      {
        B.loop_cells.back().push_back({ r.cell, r.at });
      }
    }
    // A cell in two runs of this loop, or in runs of two loops, meets S's border in more
    // than one arc: its dual vertex has two fans.
    std::vector<std::uint32_t> seen;
    for (const Run& r : runs)
    {
      const bool again = std::find(seen.begin(), seen.end(), r.cell) != seen.end();
      if (again || (loop_of[r.cell] != kNone && loop_of[r.cell] != l))
      {
        ++B.d.n_border_arcs;
        B.d.failures.push_back({ r.label, r.at, false, true });
      }
      if (loop_of[r.cell] == kNone)
      {
        loop_of[r.cell] = static_cast<std::uint32_t>(l);
      }
      seen.push_back(r.cell);
    }
  }
}

// A triangle and its reverse are a fold of the dual, not a defect of the partition: where a
// border between pieces zigzags through the bisector of two cells of one side, the cells
// alternate along it (a, b, a, b with c across) and every second triangle undoes the one
// before. Removes such pairs (the earliest of each orientation first), keeping the order.
void cancel_folds(Builder& B)
{
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> by_key; // sorted triple
  std::vector<std::size_t> order;
  for (std::size_t f = 0; f < B.d.triangles.size(); ++f)
  {
    Triangle t = B.d.triangles[f];
    std::sort(t.begin(), t.end());
    const std::uint64_t key = (static_cast<std::uint64_t>(t[0]) * 0x9E3779B97F4A7C15ull) ^
      (static_cast<std::uint64_t>(t[1]) << 21) ^ t[2];
    by_key[key].push_back(f);
  }
  std::vector<std::uint8_t> drop(B.d.triangles.size(), 0);
  const auto is_even = [](const Triangle& t) { // the rotation class of t: (a, b, c) with a the
                                               // smallest, b < c means even
    const int k = t[0] < t[1] ? (t[0] < t[2] ? 0 : 2) : (t[1] < t[2] ? 1 : 2);
    return t[(k + 1) % 3] < t[(k + 2) % 3];
  };
  for (auto& [key, faces] : by_key)
  {
    if (faces.size() < 2)
    {
      continue;
    }
    std::sort(faces.begin(), faces.end());
    std::vector<std::size_t> even, odd;
    for (std::size_t f : faces)
    {
      Triangle s = B.d.triangles[f];
      Triangle t0 = B.d.triangles[faces[0]];
      std::sort(s.begin(), s.end());
      std::sort(t0.begin(), t0.end());
      if (s != t0)
      {
        continue; // a hash collision: different triples
      }
      (is_even(B.d.triangles[f]) ? even : odd).push_back(f);
    }
    for (std::size_t k = 0; k < std::min(even.size(), odd.size()); ++k)
    {
      drop[even[k]] = drop[odd[k]] = 1;
      ++B.d.n_folds;
      for (std::size_t f : { even[k], odd[k] })
      {
        B.d.fold_failures.push_back({ B.d.label[f], B.d.at[f] });
      }
    }
  }
  std::size_t w = 0;
  for (std::size_t f = 0; f < B.d.triangles.size(); ++f)
  {
    if (!drop[f])
    {
      B.d.triangles[w] = B.d.triangles[f];
      B.d.kind[w] = B.d.kind[f];
      B.d.label[w] = B.d.label[f];
      B.d.label2[w] = B.d.label2[f];
      B.d.at[w] = B.d.at[f];
      ++w;
    }
  }
  B.d.triangles.resize(w);
  B.d.kind.resize(w);
  B.d.label.resize(w);
  B.d.label2.resize(w);
  B.d.at.resize(w);
}

// A cell is a vertex of the dual with a closed fan around it, or an open one when it meets
// the border of S. A cell with no triangle (it meets its neighbours along a closed curve,
// or not at all) or on an edge of one triangle away from S's border (its neighbours are not
// all zipped to it) takes a seed at the centroid of its polygon farthest from it, or, when
// a seed is there already (a cell of one polygon centred on its seed: a piece of one facet
// and one seed), half way to its farthest corner.
void isolated_and_open_vertices(Builder& B,
  const EdgeCounts& edge_count,
  const std::vector<Vec3>& far_point,
  const std::vector<Vec3>& far_corner)
{
  std::vector<std::uint32_t> n_tris(far_point.size(), 0);
  for (const Triangle& t : B.d.triangles)
  {
    for (std::uint32_t c : t)
    {
      ++n_tris[c];
    }
  }
  std::vector<std::uint8_t> open(far_point.size(), 0);
  edge_count.for_each(
    [&](std::uint64_t key, int n)
    {
      if (n == 1)
      {
        open[detail::edge_key_first(key)] = open[detail::edge_key_second(key)] = 1;
      }
    });
  for (std::size_t c = 0; c < far_point.size(); ++c)
  {
    if (!B.empty[c] && (n_tris[c] == 0 || (open[c] && !B.on_border[c])))
    {
      ++B.d.n_open_cells;
      // The fallback only where it is farther from the seed than the polygon's centroid.
      const bool fallback = B.points &&
        squared_distance(far_corner[c], (*B.points)[c]) >
          squared_distance(far_point[c], (*B.points)[c]);
      B.d.failures.push_back(
        { B.cell_label[c], far_point[c], false, false, far_corner[c], fallback });
    }
  }
}

// Consecutive cells c, c' along a border loop of S meet in an arc that ends on the border:
// their dual edge is a border edge, of exactly one triangle. With two (a junction polygon
// or a Voronoi vertex joining cells across a hole narrower than they are) the dual closes
// the hole although every cell is in one run (each such loop counts as a border arc).
// Seeds at both runs, however close (a hole smaller than the spacing needs its own cells).
void closed_border_loops(Builder& B, const EdgeCounts& edge_count)
{
  for (const auto& cells : B.loop_cells)
  {
    bool closed = false;
    for (std::size_t k = 0; k < cells.size(); ++k)
    {
      const auto& a = cells[k];
      const auto& b = cells[(k + 1) % cells.size()];
      if (edge_count.count(detail::edge_key(a.first, b.first)) != 1)
      {
        closed = true;
        for (const auto* c : { &a, &b })
        {
          B.d.failures.push_back({ B.cell_label[c->first], c->second, false, true });
        }
      }
    }
    B.d.n_border_arcs += closed ? 1 : 0;
  }
}

// The dual's own defects take seeds. A face on an edge with more than two triangles (two
// cells that meet in more than one arc): at its point, on the side whose cell changes there
// (a seed on each side, at the same point of their border, would be two vertices at one
// place). A vertex whose triangles form more than one fan (its cell meets its neighbours in
// separate runs, e.g. twice along a border between pieces): in its own piece, at the middle
// face of each fan but the largest, so that the cell itself is split where its extra run is.
// Seeds on the other side would only refine the cells across and never split it.
void check_dual(Builder& B, const std::vector<Vec3>& far_point, const std::vector<Vec3>& far_corner)
{
  const std::size_t n_seeds = far_point.size();
  TriangleMesh m;
  m.points.assign(n_seeds, Vec3{});
  m.triangles = B.d.triangles;
  B.d.topology = analyse_topology(m);
  const TopologyReport& t = B.d.topology;
  B.d.n_nonmanifold_edges = t.n_nonmanifold_edges;
  B.d.n_nonmanifold_vertices = t.n_nonmanifold_vertices;
  B.d.n_duplicates = t.n_duplicate_faces;
  const EdgeCounts edge_count(m.triangles);
  closed_border_loops(B, edge_count);
  if (t.n_error_faces > 0)
  {
    for (std::size_t f = 0; f < m.triangles.size(); ++f)
    {
      const Triangle& tri = m.triangles[f];
      bool on_nonmanifold_edge = false;
      for (int k = 0; k < 3; ++k)
      {
        on_nonmanifold_edge =
          on_nonmanifold_edge || edge_count.count(detail::edge_key(tri[k], tri[(k + 1) % 3])) > 2;
      }
      if (on_nonmanifold_edge)
      {
        B.d.failures.push_back({ B.d.label[f], B.d.at[f] });
      }
    }
    const VertexFaces vf = compute_vertex_faces(m);
    for (std::size_t v = 0; v < n_seeds; ++v)
    {
      if (vf.offsets[v + 1] - vf.offsets[v] < 2)
      {
        continue;
      }
      const std::vector<std::uint32_t> fan = vertex_fans(m, vf, v);
      const std::uint32_t n_fans = *std::max_element(fan.begin(), fan.end()) + 1;
      if (n_fans < 2)
      {
        continue;
      }
      std::vector<std::vector<std::uint32_t>> faces(n_fans);
      for (std::size_t i = 0; i < fan.size(); ++i)
      {
        faces[fan[i]].push_back(vf.faces[vf.offsets[v] + i]);
      }
      std::size_t largest = 0;
      for (std::size_t k = 1; k < n_fans; ++k)
      {
        largest = faces[k].size() > faces[largest].size() ? k : largest;
      }
      for (std::size_t k = 0; k < n_fans; ++k)
      {
        if (k != largest)
        {
          const std::uint32_t mid = faces[k][faces[k].size() / 2];
          B.d.failures.push_back({ B.cell_label[v], B.d.at[mid] });
        }
      }
    }
  }
  isolated_and_open_vertices(B, edge_count, far_point, far_corner);
}

} // namespace

DualMesh build_dual(const TriangleMesh& surface,
  const std::vector<int>& face_label,
  const SurfaceIndex& index,
  const std::vector<PiecePartition>& pieces,
  const std::vector<std::uint32_t>& first_seed,
  const std::vector<Vec3>& seeds)
{
  Builder B{ surface, face_label, index, first_seed, {}, {}, {}, {}, {}, {}, {}, {} };
  const std::size_t n_seeds = first_seed.empty() ? 0 : first_seed.back();
  B.points = seeds.size() == n_seeds ? &seeds : nullptr;
  std::vector<Vec3> far_point(n_seeds), far_corner(n_seeds);
  B.on_border.assign(n_seeds, 0);
  B.empty.assign(n_seeds, 1);
  B.cell_label.assign(n_seeds, -1);
  for (const PiecePartition& p : pieces)
  {
    if (p.label >= 0)
    {
      const std::uint32_t off = first_seed[static_cast<std::size_t>(p.label)];
      for (std::size_t i = 0; i < p.far_point.size(); ++i)
      {
        far_point[off + i] = p.far_point[i];
        far_corner[off + i] = p.far_corner[i];
        B.empty[off + i] = p.empty[i];
        B.cell_label[off + i] = p.label;
      }
    }
  }
  gather_pieces(B, pieces);
  zip_borders(B);
  junction_polygons(B);
  border_runs(B);
  cancel_folds(B);
  check_dual(B, far_point, far_corner);
  return std::move(B.d);
}

} // namespace kcvt::dual_detail
