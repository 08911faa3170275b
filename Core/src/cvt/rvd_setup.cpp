// RestrictedVoronoiDiagram: construction (facet order, adjacency, chunks), seeds (kd-tree
// and k-nearest neighbours) and accessors. The clipping itself is in rvd.cpp.
#include "cvt/rvd_impl.h"
#include "cvt/rvd_morton.h"
#include "kcvt/errors.h"
#include "kcvt/parallel.h"
#include "kcvt/topology.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace kcvt
{

RestrictedVoronoiDiagram::RestrictedVoronoiDiagram(const TriangleMesh& mesh,
  std::vector<double> density)
  : impl_(std::make_unique<Impl>())
{
  require_valid_input(mesh, "restricted Voronoi diagram");
  if (!density.empty() && density.size() != mesh.n_vertices())
  {
    throw InvalidInput("restricted Voronoi diagram: density has " + std::to_string(density.size()) +
      " values but the mesh has " + std::to_string(mesh.n_vertices()) + " vertices");
  }
  for (std::size_t v = 0; v < density.size(); ++v)
  {
    if (!std::isfinite(density[v]) || !(density[v] > 0))
    {
      throw InvalidInput("restricted Voronoi diagram: density must be finite and > 0 (vertex " +
        std::to_string(v) + " has " + std::to_string(density[v]) + ")");
    }
  }
  Impl& I = *impl_;
  I.mesh = &mesh;
  I.rho = density.empty() ? std::vector<double>(mesh.n_vertices(), 1.0) : std::move(density);
  I.nf = mesh.n_faces();
  std::vector<Vec3> cent(I.nf);
  for (std::size_t f = 0; f < I.nf; ++f)
  {
    cent[f] = (mesh.corner(f, 0) + mesh.corner(f, 1) + mesh.corner(f, 2)) / 3.0;
  }
  I.original = detail::morton_order(cent);
  I.internal.resize(I.nf);
  std::vector<std::uint32_t>& internal = I.internal;
  for (std::size_t t = 0; t < I.nf; ++t)
  {
    internal[I.original[t]] = static_cast<std::uint32_t>(t);
  }
  const FaceAdjacency adj = compute_face_adjacency(mesh);
  I.corner.resize(3 * I.nf);
  I.corner_rho.resize(3 * I.nf);
  I.adj_int.resize(3 * I.nf);
  I.adj_orig.resize(3 * I.nf);
  I.centroid.resize(I.nf);
  for (std::size_t t = 0; t < I.nf; ++t)
  {
    const std::uint32_t f = I.original[t];
    for (int c = 0; c < 3; ++c)
    {
      I.corner[3 * t + c] = mesh.corner(f, c);
      I.corner_rho[3 * t + c] = I.rho[mesh.triangles[f][c]];
      const std::uint32_t g = adj.across(f, c);
      I.adj_orig[3 * t + c] = g;
      I.adj_int[3 * t + c] = g == kNone ? kNone : internal[g];
    }
    I.centroid[t] = cent[f];
  }
  // Chunks depend on the facet count only (determinism for any thread count).
  I.grain = std::clamp<std::size_t>(
    I.nf / detail::kFacetChunkDivisor, detail::kMinFacetGrain, detail::kMaxFacetGrain);
}

RestrictedVoronoiDiagram::~RestrictedVoronoiDiagram() = default;

void RestrictedVoronoiDiagram::set_seeds(const std::vector<Vec3>& seeds, int threads, int k)
{
  if (seeds.empty())
  {
    throw InvalidInput("restricted Voronoi diagram: no seeds");
  }
  for (const Vec3& s : seeds)
  {
    if (!is_finite(s))
    {
      throw InvalidInput("restricted Voronoi diagram: a seed is not finite");
    }
  }
  Impl& I = *impl_;
  I.seeds = seeds;
  I.cloud.pts = &I.seeds;
  I.tree = std::make_unique<detail::KDTree>(
    3, I.cloud, nanoflann::KDTreeSingleIndexAdaptorParams(detail::kKDTreeLeafSize));
  const std::size_t n = seeds.size();
  if (k <= 0)
  {
    k = I.default_k;
  }
  I.k = std::max(1, std::min<int>(k, static_cast<int>(n) - 1));
  const std::size_t kq = static_cast<std::size_t>(I.k) + 1;
  I.nbr.assign(n * I.k, kNone);
  I.nbr_d2.assign(n * I.k, 0.0);
  I.nbr_n.assign(n, 0);
  I.alias.resize(n);
  parallel_chunks(n,
    detail::kNeighborGrain,
    threads,
    [&](std::size_t, std::size_t b, std::size_t e)
    {
      std::vector<std::uint32_t> idx(kq);
      std::vector<double> d2(kq);
      for (std::size_t i = b; i < e; ++i)
      {
        const double q[3] = { I.seeds[i].x, I.seeds[i].y, I.seeds[i].z };
        const std::size_t got = I.tree->knnSearch(q, kq, idx.data(), d2.data());
        std::uint32_t c = 0;
        std::uint32_t lowest = static_cast<std::uint32_t>(i);
        for (std::size_t t = 0; t < got && c < static_cast<std::uint32_t>(I.k); ++t)
        {
          if (idx[t] == i)
          {
            continue;
          }
          if (d2[t] == 0)
          {
            lowest = std::min(lowest, idx[t]);
          }
          I.nbr[i * I.k + c] = idx[t];
          I.nbr_d2[i * I.k + c] = d2[t];
          ++c;
        }
        I.nbr_n[i] = c;
        I.alias[i] = lowest;
      }
    });
}

void RestrictedVoronoiDiagram::set_neighbor_count(int k)
{
  if (k < 1)
  {
    throw InvalidInput("restricted Voronoi diagram: the neighbour count must be >= 1");
  }
  impl_->default_k = k;
}

int RestrictedVoronoiDiagram::neighbor_count() const
{
  return impl_->default_k;
}

const std::vector<Vec3>& RestrictedVoronoiDiagram::seeds() const
{
  return impl_->seeds;
}

std::size_t RestrictedVoronoiDiagram::n_chunks() const
{
  return chunk_count(impl_->nf, impl_->grain);
}

std::uint32_t RestrictedVoronoiDiagram::nearest_seed(const Vec3& p) const
{
  if (!impl_->tree)
  {
    throw InvalidInput("restricted Voronoi diagram: set_seeds() was not called");
  }
  return impl_->nearest(p);
}

const TriangleMesh& RestrictedVoronoiDiagram::mesh() const
{
  return *impl_->mesh;
}

std::uint32_t RestrictedVoronoiDiagram::facet_across(std::uint32_t facet, int edge) const
{
  return impl_->adj_orig[3 * static_cast<std::size_t>(impl_->internal[facet]) + edge];
}

const std::vector<double>& RestrictedVoronoiDiagram::density() const
{
  return impl_->rho;
}

} // namespace kcvt
