#include "kcvt/primitives.h"

#include "kcvt/errors.h"
#include "util/constants.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace kcvt
{

using detail::kPi;

TriangleMesh make_icosphere(int levels, double radius, Vec3 center)
{
  if (levels < 0 || levels > 9 || !(radius > 0))
  {
    throw InvalidInput("make_icosphere: levels must be in [0,9] and radius > 0");
  }
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleMesh m;
  m.points = { { -1, t, 0 },
    { 1, t, 0 },
    { -1, -t, 0 },
    { 1, -t, 0 },
    { 0, -1, t },
    { 0, 1, t },
    { 0, -1, -t },
    { 0, 1, -t },
    { t, 0, -1 },
    { t, 0, 1 },
    { -t, 0, -1 },
    { -t, 0, 1 } };
  m.triangles = { { 0, 11, 5 },
    { 0, 5, 1 },
    { 0, 1, 7 },
    { 0, 7, 10 },
    { 0, 10, 11 },
    { 1, 5, 9 },
    { 5, 11, 4 },
    { 11, 10, 2 },
    { 10, 7, 6 },
    { 7, 1, 8 },
    { 3, 9, 4 },
    { 3, 4, 2 },
    { 3, 2, 6 },
    { 3, 6, 8 },
    { 3, 8, 9 },
    { 4, 9, 5 },
    { 2, 4, 11 },
    { 6, 2, 10 },
    { 8, 6, 7 },
    { 9, 8, 1 } };
  for (auto& p : m.points)
  {
    p = normalized(p);
  }
  for (int l = 0; l < levels; ++l)
  {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> mid;
    auto midpoint = [&](std::uint32_t a, std::uint32_t b)
    {
      const auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end())
      {
        return it->second;
      }
      const auto id = static_cast<std::uint32_t>(m.points.size());
      m.points.push_back(normalized((m.points[a] + m.points[b]) * 0.5));
      mid.emplace(key, id);
      return id;
    };
    std::vector<Triangle> next;
    next.reserve(4 * m.triangles.size());
    for (const Triangle& tr : m.triangles)
    {
      const std::uint32_t a = midpoint(tr[0], tr[1]), b = midpoint(tr[1], tr[2]),
                          c = midpoint(tr[2], tr[0]);
      next.push_back({ tr[0], a, c });
      next.push_back({ tr[1], b, a });
      next.push_back({ tr[2], c, b });
      next.push_back({ a, b, c });
    }
    m.triangles.swap(next);
  }
  for (auto& p : m.points)
  {
    p = center + p * radius;
  }
  return m;
}

TriangleMesh make_torus(double R, double r, int nu, int nv)
{
  if (!(R > r) || !(r > 0) || nu < 3 || nv < 3)
  {
    throw InvalidInput("make_torus: need R > r > 0, nu >= 3, nv >= 3");
  }
  TriangleMesh m;
  for (int i = 0; i < nu; ++i)
  {
    const double u = 2 * kPi * i / nu;
    for (int j = 0; j < nv; ++j)
    {
      const double v = 2 * kPi * j / nv;
      m.points.push_back({ (R + r * std::cos(v)) * std::cos(u),
        (R + r * std::cos(v)) * std::sin(u),
        r * std::sin(v) });
    }
  }
  auto id = [&](int i, int j)
  { return static_cast<std::uint32_t>(((i + nu) % nu) * nv + (j + nv) % nv); };
  for (int i = 0; i < nu; ++i)
  {
    for (int j = 0; j < nv; ++j)
    {
      // Outward normals: (du x dv) points away from the tube's core.
      m.triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      m.triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return m;
}

TriangleMesh make_box(double lx, double ly, double lz, double h)
{
  if (!(lx > 0 && ly > 0 && lz > 0 && h > 0))
  {
    throw InvalidInput("make_box: sizes and h must be > 0");
  }
  const double L[3] = { lx, ly, lz };
  int n[3];
  for (int a = 0; a < 3; ++a)
  {
    n[a] = std::max(1, static_cast<int>(std::lround(L[a] / h)));
  }
  TriangleMesh m;
  // Points are welded on the integer lattice (i,j,k), so shared edges match exactly.
  std::map<std::tuple<int, int, int>, std::uint32_t> index;
  auto vertex = [&](int i, int j, int k)
  {
    const auto key = std::make_tuple(i, j, k);
    auto it = index.find(key);
    if (it != index.end())
    {
      return it->second;
    }
    const auto id = static_cast<std::uint32_t>(m.points.size());
    m.points.push_back({ lx * i / n[0], ly * j / n[1], lz * k / n[2] });
    index.emplace(key, id);
    return id;
  };
  // For each axis a and side s, a grid over the two other axes (b, c) with b x c = outward.
  for (int a = 0; a < 3; ++a)
  {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    for (int s = 0; s < 2; ++s)
    {
      for (int i = 0; i < n[b]; ++i)
      {
        for (int j = 0; j < n[c]; ++j)
        {
          std::uint32_t q[4];
          const int di[4] = { 0, 1, 1, 0 }, dj[4] = { 0, 0, 1, 1 };
          for (int k = 0; k < 4; ++k)
          {
            int idx[3];
            idx[a] = s * n[a];
            idx[b] = i + di[k];
            idx[c] = j + dj[k];
            q[k] = vertex(idx[0], idx[1], idx[2]);
          }
          if (s == 1)
          {
            m.triangles.push_back({ q[0], q[1], q[2] });
            m.triangles.push_back({ q[0], q[2], q[3] });
          }
          else
          {
            m.triangles.push_back({ q[0], q[2], q[1] });
            m.triangles.push_back({ q[0], q[3], q[2] });
          }
        }
      }
    }
  }
  return m;
}

TriangleMesh make_open_cylinder(double r, double height, int nu, int nh)
{
  if (!(r > 0 && height > 0) || nu < 3 || nh < 1)
  {
    throw InvalidInput("make_open_cylinder: need r, height > 0, nu >= 3, nh >= 1");
  }
  TriangleMesh m;
  for (int j = 0; j <= nh; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const double u = 2 * kPi * i / nu;
      m.points.push_back({ r * std::cos(u), r * std::sin(u), height * j / nh });
    }
  }
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * nu + (i % nu)); };
  for (int j = 0; j < nh; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      m.triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      m.triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return m;
}

TriangleMesh make_grid(int n, double size)
{
  if (n < 1 || !(size > 0))
  {
    throw InvalidInput("make_grid: need n >= 1 and size > 0");
  }
  TriangleMesh m;
  for (int j = 0; j <= n; ++j)
  {
    for (int i = 0; i <= n; ++i)
    {
      m.points.push_back({ size * i / n, size * j / n, 0 });
    }
  }
  auto id = [&](int i, int j) { return static_cast<std::uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      m.triangles.push_back({ id(i, j), id(i + 1, j), id(i + 1, j + 1) });
      m.triangles.push_back({ id(i, j), id(i + 1, j + 1), id(i, j + 1) });
    }
  }
  return m;
}

} // namespace kcvt
