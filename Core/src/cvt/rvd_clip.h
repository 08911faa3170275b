#ifndef KCVT_SRC_RVD_CLIP_H
#define KCVT_SRC_RVD_CLIP_H
// Private to rvd.cpp: polygons with inline storage, Sutherland-Hodgman clipping by one
// bisector and the closed-form integrals of DESIGN §5.2 and §5.4. The inner loop of the
// whole CVT: no heap allocation unless a polygon outgrows its inline storage.

#include "kcvt/rvd.h"

#include <algorithm>
#include <memory>

namespace kcvt
{
namespace detail
{

// Inline capacity of a polygon: a triangle clipped by m planes has at most 3 + m vertices,
// and a Voronoi cell on one facet almost never needs more than 64 (geogram's fixed
// capacity is 32). A larger polygon (seeds packed around a point of one facet) moves to the
// heap once per thread and stays there: any size works.
constexpr int kInlinePolygon = 64;

// An array of T with \p Inline elements in place and a heap fallback. Not copyable: it
// lives in per-thread scratch and points into itself.
template <class T, int Inline>
class InlineBuffer
{
public:
  InlineBuffer() = default;
  InlineBuffer(const InlineBuffer&) = delete;
  InlineBuffer& operator=(const InlineBuffer&) = delete;

  T& operator[](int k) { return p_[k]; }
  const T& operator[](int k) const { return p_[k]; }
  T* data() { return p_; }
  const T* data() const { return p_; }
  int capacity() const { return cap_; }

  //! At least \p c elements, the first \p keep kept.
  void reserve(int c, int keep)
  {
    if (c > cap_)
    {
      grow(c, keep);
    }
  }

private:
  void grow(int c, int keep)
  {
    const int cap = std::max(c, 2 * cap_);
    std::unique_ptr<T[]> h(new T[static_cast<std::size_t>(cap)]);
    std::copy(p_, p_ + keep, h.get());
    heap_ = std::move(h);
    p_ = heap_.get();
    cap_ = cap;
  }

  T inline_[Inline];
  std::unique_ptr<T[]> heap_;
  T* p_ = inline_;
  int cap_ = Inline;
};

// Polygon in seed-local coordinates (point = y - x_i), so the half-space test keeps its
// digits far from the origin.
struct ClipPolygon
{
  int n = 0;
  InlineBuffer<RVDVertex, kInlinePolygon> v;
};

// Scratch of the signed distances of one clipping.
using ClipDistances = InlineBuffer<double, kInlinePolygon>;

enum class ClipResult
{
  unchanged,
  clipped,
  empty
};

// Clips \p in by the half-space of points closer to x_i than to x_j, with e = x_j - x_i
// (seed-local coordinates): s(y) = |e|^2 - 2 y.e > 0 inside. \p s is scratch. \p out
// gets room for 2 n vertices, which bounds the output even when rounding makes \p in
// slightly non-convex (one vertex per input vertex and one per sign change).
inline ClipResult clip_by_bisector(const ClipPolygon& in,
  ClipPolygon& out,
  const Vec3& e,
  std::uint32_t j,
  ClipDistances& s)
{
  const double e2 = dot(e, e);
  const int n = in.n;
  s.reserve(n, 0);
  bool all_in = true;
  bool all_out = true;
  for (int k = 0; k < n; ++k)
  {
    s[k] = e2 - 2.0 * dot(in.v[k].point, e);
    if (s[k] > 0)
    {
      all_out = false;
    }
    else
    {
      all_in = false;
    }
  }
  if (all_in)
  {
    return ClipResult::unchanged;
  }
  if (all_out)
  {
    out.n = 0;
    return ClipResult::empty;
  }
  out.v.reserve(2 * n, 0);
  int m = 0;
  for (int k = 0; k < n; ++k)
  {
    const int kb = (k + 1 == n) ? 0 : k + 1;
    const RVDVertex& a = in.v[k];
    const double sa = s[k];
    const double sb = s[kb];
    if (sa > 0)
    {
      out.v[m++] = a; // keeps its outgoing tag: a->I is a part of a->b
    }
    if ((sa > 0) != (sb > 0))
    {
      const RVDVertex& b = in.v[kb];
      RVDVertex& I = out.v[m++];
      const double t = sa / (sa - sb);
      I.point = a.point + t * (b.point - a.point);
      I.rho = a.rho + t * (b.rho - a.rho);
      if (sa > 0)
      { // leaving: the edge starting at I is the new bisector
        I.adj_seed = j;
        I.adj_facet = kNone;
        I.facet_edge = -1;
      }
      else
      { // entering: I->b lies on a->b
        I.adj_seed = a.adj_seed;
        I.adj_facet = a.adj_facet;
        I.facet_edge = a.facet_edge;
      }
      if (a.adj_seed != kNone)
      { // a->b is bisector(i, a.adj_seed): I is a Voronoi vertex
        I.on_edge = -1;
        I.bisectors[0] = a.adj_seed;
        I.bisectors[1] = j;
      }
      else
      {
        I.on_edge = a.facet_edge;
        I.bisectors[0] = j;
        I.bisectors[1] = kNone;
      }
    }
  }
  out.n = m;
  return m >= 3 ? ClipResult::clipped : (out.n = 0, ClipResult::empty);
}

// Largest squared distance of a vertex to the seed (the polygon is seed-local).
inline double max_squared_radius(const ClipPolygon& p)
{
  double r2 = 0;
  for (int k = 0; k < p.n; ++k)
  {
    const double d = squared_norm(p.v[k].point);
    r2 = d > r2 ? d : r2;
  }
  return r2;
}

// Closed-form integrals over a seed-local polygon, fan-triangulated from vertex 0 (§5.4):
// mass += int rho, mloc += int rho (y - x_i), energy += int rho |y - x_i|^2.
inline void integrate_polygon(const ClipPolygon& p, double& mass, Vec3& mloc, double& energy)
{
  const Vec3 q0 = p.v[0].point;
  const double r0 = p.v[0].rho;
  const double q00 = squared_norm(q0);
  for (int k = 1; k + 1 < p.n; ++k)
  {
    const Vec3& q1 = p.v[k].point;
    const Vec3& q2 = p.v[k + 1].point;
    const double r1 = p.v[k].rho;
    const double r2 = p.v[k + 1].rho;
    const double area = 0.5 * norm(cross(q1 - q0, q2 - q0));
    const double rs = r0 + r1 + r2;
    const double a0 = rs + r0, a1 = rs + r1, a2 = rs + r2;
    mass += area * rs / 3.0;
    mloc += (area / 12.0) * (a0 * q0 + a1 * q1 + a2 * q2);
    energy += (area / 30.0) *
      ((a0 + r0) * q00 + (a1 + r1) * squared_norm(q1) + (a2 + r2) * squared_norm(q2) +
        (rs + r0 + r1) * dot(q0, q1) + (rs + r0 + r2) * dot(q0, q2) + (rs + r1 + r2) * dot(q1, q2));
  }
}

} // namespace detail
} // namespace kcvt

#endif
