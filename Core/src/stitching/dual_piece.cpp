// One piece's share of the dual assembly (DESIGN §20): its restricted Voronoi partition
// read off the exact RVD, as RDT triangles, the cells along its border edges and at the
// corners of its facets, and its cells that are not disks.
#include "stitching/dual_partition.h"

#include "cvt/border_cvt.h"
#include "kcvt/cvt.h"
#include "kcvt/rdt.h"
#include "kcvt/rvd.h"

#include "util/edge_key.h"

#include <algorithm>
#include <cmath>

namespace kcvt::dual_detail
{

namespace
{

// Per-chunk records of the polygon pass.
struct ChunkRecords
{
  std::vector<BorderInterval> border;
  std::vector<CornerCell> corners;
  // (seed, squared distance, polygon centroid) of the polygons, to keep the farthest.
  std::vector<std::pair<std::uint32_t, std::pair<double, Vec3>>> far;
  // (seed, squared distance, polygon corner) of each polygon's corner farthest from the seed.
  std::vector<std::pair<std::uint32_t, std::pair<double, Vec3>>> far_corner;
};

// Keeps, per cell, the record of greatest squared distance.
void keep_farthest(const std::vector<std::pair<std::uint32_t, std::pair<double, Vec3>>>& records,
  std::vector<double>& best_d2,
  std::vector<Vec3>& best)
{
  for (const auto& [cell, f] : records)
  {
    if (f.first > best_d2[cell])
    {
      best_d2[cell] = f.first;
      best[cell] = f.second;
    }
  }
}

Vec3 polygon_centroid(const RVDPolygon& P)
{
  Vec3 c;
  for (int k = 0; k < P.size; ++k)
  {
    c += P.vertices[k].point;
  }
  return c / static_cast<double>(std::max(P.size, 1));
}

// The parameter of x along the S edge {a, b}, from the lower index to the higher.
double edge_parameter(const Vec3& x, const Vec3& pa, const Vec3& pb, bool reversed)
{
  const Vec3 d = pb - pa;
  const double l2 = dot(d, d);
  double t = l2 > 0 ? dot(x - pa, d) / l2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return reversed ? 1.0 - t : t;
}

void record_polygon(const SubMesh& piece,
  const RestrictedVoronoiDiagram& rvd,
  std::uint32_t first_seed,
  const RVDPolygon& P,
  ChunkRecords& out)
{
  const TriangleMesh& m = piece.mesh;
  const Triangle& T = m.triangles[P.facet];
  const std::uint32_t sf = piece.face_to_parent[P.facet];
  const std::uint32_t cell = first_seed + P.seed;
  for (int k = 0; k < P.size; ++k)
  {
    const RVDVertex& v = P.vertices[k];
    if (v.bisectors[0] == kNone && v.on_edge < 0 && v.facet_edge >= 0)
    { // a corner of the facet (its outgoing edge runs along facet edge facet_edge)
      out.corners.push_back({ sf, v.facet_edge, cell });
    }
    if (v.facet_edge >= 0 && v.adj_seed == kNone &&
      rvd.facet_across(P.facet, v.facet_edge) == kNone)
    { // this edge of the polygon lies on a border edge of the piece
      const std::uint32_t a = piece.vertex_to_parent[T[v.facet_edge]];
      const std::uint32_t b = piece.vertex_to_parent[T[(v.facet_edge + 1) % 3]];
      const Vec3& pa = m.points[T[v.facet_edge]];
      const Vec3& pb = m.points[T[(v.facet_edge + 1) % 3]];
      const double s0 = edge_parameter(v.point, pa, pb, a > b);
      const double s1 = edge_parameter(P.vertices[(k + 1) % P.size].point, pa, pb, a > b);
      if (s0 != s1)
      {
        out.border.push_back(
          { detail::edge_key(a, b), sf, cell, std::min(s0, s1), std::max(s0, s1) });
      }
    }
  }
  const Vec3& x = rvd.seeds()[P.seed];
  const Vec3 c = polygon_centroid(P);
  out.far.push_back({ cell, { squared_distance(c, x), c } });
  std::pair<double, Vec3> corner{ -1.0, x };
  for (int k = 0; k < P.size; ++k)
  {
    const double d2 = squared_distance(P.vertices[k].point, x);
    corner = d2 > corner.first ? std::make_pair(d2, P.vertices[k].point) : corner;
  }
  out.far_corner.push_back({ cell, corner });
}

} // namespace

PiecePartition partition_piece(const SubMesh& piece,
  int label,
  const std::vector<Vec3>& seeds,
  const std::vector<double>& density,
  int threads)
{
  constexpr std::uint32_t first_seed = 0; // local indices; build_dual() offsets them
  PiecePartition out;
  out.label = label;
  RestrictedVoronoiDiagram rvd(piece.mesh, density);
  rvd.set_seeds(seeds, threads);
  const RDTResult rdt = compute_rdt(rvd, RDTParams{ false, threads });
  for (std::size_t k = 0; k < rdt.mesh.n_faces(); ++k)
  {
    const Triangle& t = rdt.mesh.triangles[k];
    out.triangles.push_back({ first_seed + t[0], first_seed + t[1], first_seed + t[2] });
    out.triangle_at.push_back(rdt.triangle_voronoi_vertex[k]);
  }
  out.empty.assign(seeds.size(), 0);
  for (std::size_t i = 0; i < seeds.size(); ++i)
  {
    const CellTopology& c = rdt.cells[i];
    out.empty[i] = c.area > 0 ? 0 : 1;
    out.n_nondisk += (c.area > 0 && !c.is_disk()) ? 1 : 0;
  }
  for (const Vec3& p : rdt.extra_component_centroids)
  {
    out.failures.push_back({ label, p, true });
  }
  for (const auto* points :
    { &rdt.non_disk_split_points, &rdt.duplicate_voronoi_vertices, &rdt.nonmanifold_edge_points })
  {
    for (const Vec3& p : *points)
    {
      out.failures.push_back({ label, p, false });
    }
  }

  std::vector<ChunkRecords> chunks(rvd.n_chunks());
  rvd.for_each_polygon([&](std::size_t c, const RVDPolygon& P)
    { record_polygon(piece, rvd, first_seed, P, chunks[c]); },
    threads);
  static_assert(first_seed == 0, "the records hold local seed indices");
  std::vector<double> far_d2(seeds.size(), -1.0), corner_d2(seeds.size(), -1.0);
  out.far_point = seeds;
  out.far_corner = seeds;
  for (const ChunkRecords& r : chunks)
  {
    out.border.insert(out.border.end(), r.border.begin(), r.border.end());
    out.corners.insert(out.corners.end(), r.corners.begin(), r.corners.end());
    keep_farthest(r.far, far_d2, out.far_point);
    keep_farthest(r.far_corner, corner_d2, out.far_corner);
  }
  for (std::size_t i = 0; i < seeds.size(); ++i)
  {
    out.far_corner[i] = 0.5 * (seeds[i] + out.far_corner[i]);
  }
  return out;
}

void relax_piece(const SubMesh& piece,
  const std::vector<double>& density,
  std::vector<Vec3>& seeds,
  int iterations,
  int threads,
  const detail::BorderChains* chains)
{
  if (iterations <= 0 || seeds.size() < 2)
  {
    return;
  }
  RestrictedVoronoiDiagram rvd(piece.mesh, density);
  std::vector<detail::ChainPosition> on_border;
  if (chains && !chains->empty())
  { // free seeds whose cells reach S's border go onto it first (DESIGN §22)
    on_border = detail::locate_seeds(*chains, seeds);
    rvd.set_seeds(seeds, threads);
    detail::snap_border_cells(rvd, *chains, seeds, on_border, threads);
  }
  else
  {
    chains = nullptr;
  }
  detail::constrained_lloyd(rvd, chains, seeds, on_border, iterations, true, threads);
}

} // namespace kcvt::dual_detail
