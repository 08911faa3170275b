#include "kcvt/rdt.h"

#include "kcvt/errors.h"
#include "kcvt/parallel.h"
#include "kcvt/topology.h"

#include "mesh/triangle_distance_tree.h"
#include "util/edge_key.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace kcvt
{

namespace
{

struct Poly
{
  std::uint32_t seed;
  std::uint32_t facet;
  double area;
  Vec3 moment; // area * centroid
  // This polygon's share of the cell's Euler characteristic V - E + F: the face, minus its
  // cell-boundary edges and its interior edges counted once, plus each vertex divided by
  // the number of polygons of the cell that share it.
  double chi;
};

struct Link
{
  std::uint32_t seed, from, to; // cell seed continues from facet 'from' to facet 'to'
};

struct Tri
{
  std::array<std::uint32_t, 3> sorted;
  Triangle oriented;
  Vec3 voronoi_vertex;
};

struct ChunkData
{
  std::vector<Poly> polys;
  std::vector<Link> links;
  std::vector<Tri> tris;
};

// Cells are analysed in parallel chunks of this many seeds.
constexpr std::size_t kCellGrain = 512;

// Tiny union-find on local indices (a cell has few pieces). Not detail::UnionFind: here the
// root of a component must be its smallest piece index, since the components are visited
// in root order (the order of extra_component_centroids, the tie-break of the largest).
std::uint32_t find_root(std::vector<std::uint32_t>& parent, std::uint32_t x)
{
  while (parent[x] != x)
  {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}
void unite(std::vector<std::uint32_t>& parent, std::uint32_t a, std::uint32_t b)
{
  a = find_root(parent, a);
  b = find_root(parent, b);
  if (a != b)
  {
    parent[std::max(a, b)] = std::min(a, b);
  }
}

// Offsets of a counting sort by seed.
template <class T>
std::vector<std::uint32_t> seed_offsets(const std::vector<ChunkData>& chunks,
  std::size_t n,
  std::vector<T> ChunkData::*member)
{
  std::vector<std::uint32_t> off(n + 1, 0);
  for (const ChunkData& D : chunks)
  {
    for (const T& x : D.*member)
    {
      ++off[x.seed + 1];
    }
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    off[i + 1] += off[i];
  }
  return off;
}

// Stable counting sort by seed of one kind of record (chunk order kept within a seed).
template <class T>
std::vector<T> group_by_seed(const std::vector<ChunkData>& chunks,
  const std::vector<std::uint32_t>& off,
  std::vector<T> ChunkData::*member)
{
  std::vector<T> out(off.back());
  std::vector<std::uint32_t> cur(off.begin(), off.end() - 1);
  for (const ChunkData& D : chunks)
  {
    for (const T& x : D.*member)
    {
      out[cur[x.seed]++] = x;
    }
  }
  return out;
}

// What the per-polygon pass needs to know of the mesh and the seeds.
struct PolygonContext
{
  const RestrictedVoronoiDiagram& rvd;
  const TriangleMesh& m;
  const std::vector<Vec3>& x;
  std::vector<std::uint32_t> valence; // faces per mesh vertex
};

std::vector<std::uint32_t> vertex_valences(const TriangleMesh& m)
{
  std::vector<std::uint32_t> valence(m.n_vertices(), 0);
  for (const Triangle& t : m.triangles)
  {
    for (std::uint32_t v : t)
    {
      ++valence[v];
    }
  }
  return valence;
}

// Area and first moment of polygon P (fan from its vertex 0).
void add_area_and_moment(const RVDPolygon& P, Poly& poly)
{
  const RVDVertex* V = P.vertices;
  for (int k = 1; k + 1 < P.size; ++k)
  {
    const double a = 0.5 * norm(cross(V[k].point - V[0].point, V[k + 1].point - V[0].point));
    poly.area += a;
    poly.moment += (a / 3.0) * (V[0].point + V[k].point + V[k + 1].point);
  }
}

// Polygon P's share of its cell's Euler characteristic (see Poly::chi), and the links of
// the cell across the facet edges of P (recorded once, from the lower facet).
void add_chi_and_links(const PolygonContext& ctx, const RVDPolygon& P, Poly& poly, ChunkData& D)
{
  const std::uint32_t i = P.seed;
  const std::uint32_t f = P.facet;
  const Triangle& T = ctx.m.triangles[f];
  for (int k = 0; k < P.size; ++k)
  {
    const RVDVertex& v = P.vertices[k];
    // Edge k -> k+1.
    if (v.adj_seed == kNone && v.adj_facet != kNone)
    { // interior edge of the cell, shared with the polygon on the facet across
      if (f < v.adj_facet)
      {
        D.links.push_back(Link{ i, f, v.adj_facet });
        poly.chi -= 1.0;
      }
    }
    else
    { // bisector or mesh-border edge: the cell's boundary, in this polygon only
      poly.chi -= 1.0;
    }
    // Vertex k.
    if (v.bisectors[1] != kNone)
    {
      poly.chi += 1.0; // Voronoi vertex inside the facet
    }
    else if (v.bisectors[0] != kNone)
    { // bisector crossing a facet edge: shared with the facet across, if any
      poly.chi += (v.on_edge >= 0 && ctx.rvd.facet_across(f, v.on_edge) != kNone) ? 0.5 : 1.0;
    }
    else
    { // mesh vertex inside the cell: shared by all the facets around it
      poly.chi += 1.0 / ctx.valence[T[v.facet_edge >= 0 ? v.facet_edge : 0]];
    }
  }
}

// One RDT triangle per Voronoi vertex inside the facet, recorded by the cell of lowest
// index among its three, oriented by the facet's normal.
void add_triangles(const PolygonContext& ctx, const RVDPolygon& P, ChunkData& D)
{
  const std::uint32_t i = P.seed;
  const Triangle& T = ctx.m.triangles[P.facet];
  const std::vector<Vec3>& x = ctx.x;
  const Vec3 nf =
    cross(ctx.m.points[T[1]] - ctx.m.points[T[0]], ctx.m.points[T[2]] - ctx.m.points[T[0]]);
  for (int k = 0; k < P.size; ++k)
  {
    const RVDVertex& v = P.vertices[k];
    if (v.bisectors[1] != kNone && i < v.bisectors[0] && i < v.bisectors[1])
    {
      std::uint32_t j = v.bisectors[0];
      std::uint32_t l = v.bisectors[1];
      if (dot(cross(x[j] - x[i], x[l] - x[i]), nf) < 0)
      {
        std::swap(j, l);
      }
      Tri t;
      t.sorted = { i, std::min(j, l), std::max(j, l) };
      t.oriented = { i, j, l };
      t.voronoi_vertex = v.point;
      D.tris.push_back(t);
    }
  }
}

// Phase 1: every restricted Voronoi polygon becomes a Poly, its links and its triangles,
// in per-chunk storage (deterministic order within a chunk).
std::vector<ChunkData> collect_polygons(const PolygonContext& ctx, int threads)
{
  std::vector<ChunkData> chunks(ctx.rvd.n_chunks());
  const std::size_t per_chunk = ctx.m.n_faces() / chunks.size() + 1;
  ctx.rvd.for_each_polygon(
    [&](std::size_t c, const RVDPolygon& P)
    {
      ChunkData& D = chunks[c];
      if (D.polys.empty())
      { // typical counts per facet, to avoid regrowing
        D.polys.reserve(2 * per_chunk);
        D.links.reserve(4 * per_chunk);
        D.tris.reserve(per_chunk / 2);
      }
      Poly poly{ P.seed, P.facet, 0.0, Vec3{}, 1.0 };
      add_area_and_moment(P, poly);
      add_chi_and_links(ctx, P, poly, D);
      add_triangles(ctx, P, D);
      D.polys.push_back(poly);
    },
    threads);
  return chunks;
}

// The records of phase 1 grouped by seed (stable, so deterministic).
struct CellRecords
{
  std::vector<std::uint32_t> poly_off, link_off; // per seed, n + 1 offsets
  std::vector<Poly> polys;
  std::vector<Link> links;
  std::vector<Tri> tris; // all chunks', in chunk order
};

CellRecords group_records(std::vector<ChunkData>& chunks, std::size_t n)
{
  CellRecords C;
  C.poly_off = seed_offsets(chunks, n, &ChunkData::polys);
  C.link_off = seed_offsets(chunks, n, &ChunkData::links);
  C.polys = group_by_seed(chunks, C.poly_off, &ChunkData::polys);
  C.links = group_by_seed(chunks, C.link_off, &ChunkData::links);
  for (ChunkData& D : chunks)
  {
    C.tris.insert(C.tris.end(), D.tris.begin(), D.tris.end());
    D = ChunkData{};
  }
  return C;
}

// Scratch of the analysis of one cell (reused across the cells of a chunk), indexed by the
// cell's pieces 0..np-1; area, moment and chi are summed at each component's root.
struct CellScratch
{
  std::vector<std::pair<std::uint32_t, std::uint32_t>> facet_index; // (facet, piece), sorted
  std::vector<std::uint32_t> parent;
  std::vector<double> area;
  std::vector<Vec3> moment;
  std::vector<double> chi;
};

// Components of cell i: its pieces on facets, linked across shared facet edges. Fills the
// cell's area and the per-component sums; returns the number of components.
std::uint32_t cell_components(const CellRecords& C,
  std::size_t i,
  CellTopology& cell,
  CellScratch& S)
{
  const std::uint32_t p0 = C.poly_off[i];
  const std::uint32_t np = C.poly_off[i + 1] - p0;
  S.facet_index.clear();
  for (std::uint32_t p = 0; p < np; ++p)
  {
    S.facet_index.emplace_back(C.polys[p0 + p].facet, p);
    cell.area += C.polys[p0 + p].area;
  }
  std::sort(S.facet_index.begin(), S.facet_index.end());
  auto local = [&](std::uint32_t f)
  {
    auto it = std::lower_bound(
      S.facet_index.begin(), S.facet_index.end(), std::make_pair(f, std::uint32_t(0)));
    return (it != S.facet_index.end() && it->first == f) ? it->second : kNone;
  };
  S.parent.resize(np);
  std::iota(S.parent.begin(), S.parent.end(), 0u);
  for (std::uint32_t l = C.link_off[i]; l < C.link_off[i + 1]; ++l)
  {
    const std::uint32_t a = local(C.links[l].from);
    const std::uint32_t t = local(C.links[l].to);
    if (a != kNone && t != kNone)
    {
      unite(S.parent, a, t);
    }
  }
  S.area.assign(np, 0.0);
  S.moment.assign(np, Vec3{});
  S.chi.assign(np, 0.0);
  std::uint32_t ncomp = 0;
  for (std::uint32_t p = 0; p < np; ++p)
  {
    const std::uint32_t r = find_root(S.parent, p);
    ncomp += (r == p);
    S.area[r] += C.polys[p0 + p].area;
    S.moment[r] += C.polys[p0 + p].moment;
    S.chi[r] += C.polys[p0 + p].chi;
  }
  return ncomp;
}

// Where a connected cell that is not a disk (annulus, handle, whole surface) is split: the
// centroid of its piece farthest from its seed \p xi. False when no piece has an area.
bool farthest_piece_centroid(const CellRecords& C, std::size_t i, const Vec3& xi, Vec3& at)
{
  double far = -1;
  for (std::uint32_t p = C.poly_off[i]; p < C.poly_off[i + 1]; ++p)
  {
    const Poly& q = C.polys[p];
    if (q.area > 0)
    {
      const Vec3 g = q.moment / q.area;
      const double d = squared_distance(g, xi);
      if (d > far)
      {
        far = d;
        at = g;
      }
    }
  }
  return far >= 0;
}

// Topology of cell i, and where the repair would insert seeds into it (appended to extra
// and split).
void analyse_cell(const CellRecords& C,
  std::size_t i,
  const Vec3& xi,
  CellTopology& cell,
  CellScratch& S,
  std::vector<Vec3>& extra,
  std::vector<Vec3>& split)
{
  const std::uint32_t np = C.poly_off[i + 1] - C.poly_off[i];
  if (np == 0)
  {
    return;
  }
  const std::uint32_t ncomp = cell_components(C, i, cell, S);
  cell.components = ncomp;
  long long chi_cell = 0;
  std::uint32_t nloops = 0;
  std::uint32_t best = kNone;
  for (std::uint32_t p = 0; p < np; ++p)
  {
    if (S.parent[p] == p)
    {
      const long long c_chi = std::llround(S.chi[p]);
      chi_cell += c_chi;
      // A connected orientable surface of genus 0 with chi = 2 - b has b boundary loops.
      nloops += static_cast<std::uint32_t>(std::max(0LL, 2 - c_chi));
      if (best == kNone || S.area[p] > S.area[best])
      {
        best = p;
      }
    }
  }
  cell.euler_characteristic = static_cast<int>(chi_cell);
  cell.boundary_loops = nloops;
  if (ncomp > 1)
  { // every component but the largest gets a centroid (Yan et al. 2009)
    for (std::uint32_t p = 0; p < np; ++p)
    {
      if (S.parent[p] == p && p != best && S.area[p] > 0)
      {
        extra.push_back(S.moment[p] / S.area[p]);
      }
    }
  }
  else if (chi_cell != 1)
  {
    Vec3 at;
    if (farthest_piece_centroid(C, i, xi, at))
    {
      split.push_back(at);
    }
  }
}

// Phase 2: every cell on its own (parallel over seed chunks, results in chunk order).
void analyse_cells(const CellRecords& C, const std::vector<Vec3>& x, int threads, RDTResult& R)
{
  const std::size_t n = x.size();
  R.cells.assign(n, CellTopology{});
  std::vector<std::vector<Vec3>> extra(chunk_count(n, kCellGrain));
  std::vector<std::vector<Vec3>> split(extra.size());
  parallel_chunks(n,
    kCellGrain,
    threads,
    [&](std::size_t c, std::size_t b, std::size_t e)
    {
      CellScratch S;
      for (std::size_t i = b; i < e; ++i)
      {
        analyse_cell(C, i, x[i], R.cells[i], S, extra[c], split[c]);
      }
    });
  for (const auto& v : extra)
  {
    R.extra_component_centroids.insert(R.extra_component_centroids.end(), v.begin(), v.end());
  }
  for (const auto& v : split)
  {
    R.non_disk_split_points.insert(R.non_disk_split_points.end(), v.begin(), v.end());
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    const CellTopology& c = R.cells[i];
    if (c.components == 0)
    {
      ++R.n_empty_cells;
    }
    else if (!c.is_disk())
    {
      ++R.n_violating_cells;
    }
    if (c.components > 1)
    {
      ++R.n_multi_component_cells;
    }
  }
}

// Phase 3: one triangle per distinct triple, first occurrence kept (chunk order); returns
// the indices of the kept ones in increasing order.
std::vector<std::uint32_t> distinct_triangles(const std::vector<Tri>& tris, RDTResult& R)
{
  R.n_voronoi_vertices = tris.size();
  std::vector<std::uint32_t> order(tris.size());
  std::iota(order.begin(), order.end(), 0u);
  std::stable_sort(order.begin(),
    order.end(),
    [&](std::uint32_t a, std::uint32_t b) { return tris[a].sorted < tris[b].sorted; });
  std::vector<std::uint32_t> kept;
  for (std::size_t t = 0; t < order.size(); ++t)
  {
    if (t > 0 && tris[order[t]].sorted == tris[order[t - 1]].sorted)
    {
      ++R.n_duplicate_triangles;
      R.duplicate_voronoi_vertices.push_back(tris[order[t]].voronoi_vertex);
      continue;
    }
    kept.push_back(order[t]);
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

// Phase 4: RDT edges with more than two triangles: the Voronoi edge of their seeds crosses
// the surface in several arcs, which cell and triple checks alone do not see.
void crowded_edges(const std::vector<Tri>& tris,
  const std::vector<std::uint32_t>& kept,
  RDTResult& R)
{
  std::vector<std::pair<std::uint64_t, std::uint32_t>> edge_tri;
  edge_tri.reserve(3 * kept.size());
  for (std::uint32_t t : kept)
  {
    const auto& q = tris[t].sorted;
    const std::uint64_t e[3] = {
      detail::edge_key(q[0], q[1]), detail::edge_key(q[0], q[2]), detail::edge_key(q[1], q[2])
    };
    for (std::uint64_t k : e)
    {
      edge_tri.emplace_back(k, t);
    }
  }
  std::sort(edge_tri.begin(), edge_tri.end());
  std::vector<std::uint32_t> crowded;
  for (std::size_t b = 0; b < edge_tri.size();)
  {
    std::size_t e = b;
    while (e < edge_tri.size() && edge_tri[e].first == edge_tri[b].first)
    {
      ++e;
    }
    if (e - b > 2)
    {
      ++R.n_nonmanifold_edges;
      for (std::size_t k = b + 2; k < e; ++k)
      {
        crowded.push_back(edge_tri[k].second);
      }
    }
    b = e;
  }
  std::sort(crowded.begin(), crowded.end());
  crowded.erase(std::unique(crowded.begin(), crowded.end()), crowded.end());
  for (std::uint32_t t : crowded)
  {
    R.nonmanifold_edge_points.push_back(tris[t].voronoi_vertex);
  }
}

} // namespace

RDTResult compute_rdt(const RestrictedVoronoiDiagram& rvd, const RDTParams& params)
{
  const TriangleMesh& m = rvd.mesh();
  const std::vector<Vec3>& x = rvd.seeds();
  if (x.empty())
  {
    throw InvalidInput("restricted Delaunay triangulation: set_seeds() was not called");
  }
  const PolygonContext ctx{ rvd, m, x, vertex_valences(m) };
  std::vector<ChunkData> chunks = collect_polygons(ctx, params.threads);
  const CellRecords C = group_records(chunks, x.size());
  RDTResult R;
  analyse_cells(C, x, params.threads, R);
  const std::vector<std::uint32_t> kept = distinct_triangles(C.tris, R);
  crowded_edges(C.tris, kept, R);
  R.mesh.points = params.project_to_surface ? project_to_surface(m, x, params.threads) : x;
  R.mesh.triangles.reserve(kept.size());
  R.triangle_voronoi_vertex.reserve(kept.size());
  for (std::uint32_t t : kept)
  {
    R.mesh.triangles.push_back(C.tris[t].oriented);
    R.triangle_voronoi_vertex.push_back(C.tris[t].voronoi_vertex);
  }
  return R;
}

std::vector<Vec3> project_to_surface(const TriangleMesh& surface,
  const std::vector<Vec3>& points,
  int threads)
{
  require_valid_input(surface, "projection to the surface");
  using K = CGAL::Simple_cartesian<double>;
  using Tri3 = K::Triangle_3;
  using Iter = std::vector<Tri3>::const_iterator;
  using Primitive = CGAL::AABB_triangle_primitive<K, Iter>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, Primitive>>;
  const std::vector<Tri3> tris = detail::cgal_triangles(surface);
  Tree tree(tris.begin(), tris.end());
  tree.accelerate_distance_queries();
  std::vector<Vec3> out(points.size());
  parallel_for(points.size(),
    threads,
    [&](std::size_t i)
    {
      const K::Point_3 q = tree.closest_point(K::Point_3(points[i].x, points[i].y, points[i].z));
      out[i] = Vec3{ q.x(), q.y(), q.z() };
    });
  return out;
}

} // namespace kcvt
