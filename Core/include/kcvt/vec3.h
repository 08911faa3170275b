#ifndef KCVT_VEC3_H
#define KCVT_VEC3_H
//! \file vec3.h
//! \brief A small 3-vector for Core's public headers.
//!
//! Core's headers stay free of Eigen and CGAL (they live in the .cpp files), so the
//! public types use this plain aggregate. It is layout-compatible with double[3].

#include <cmath>

namespace kcvt
{

//! A point or vector in R^3.
struct Vec3
{
  double x = 0, y = 0, z = 0;

  constexpr Vec3() = default;
  constexpr Vec3(double a, double b, double c)
    : x(a)
    , y(b)
    , z(c)
  {
  }
  constexpr double operator[](int i) const { return i == 0 ? x : (i == 1 ? y : z); }
  double& operator[](int i) { return i == 0 ? x : (i == 1 ? y : z); }

  constexpr Vec3 operator+(const Vec3& o) const { return { x + o.x, y + o.y, z + o.z }; }
  constexpr Vec3 operator-(const Vec3& o) const { return { x - o.x, y - o.y, z - o.z }; }
  constexpr Vec3 operator-() const { return { -x, -y, -z }; }
  constexpr Vec3 operator*(double s) const { return { x * s, y * s, z * s }; }
  constexpr Vec3 operator/(double s) const { return { x / s, y / s, z / s }; }
  Vec3& operator+=(const Vec3& o)
  {
    x += o.x;
    y += o.y;
    z += o.z;
    return *this;
  }
  Vec3& operator-=(const Vec3& o)
  {
    x -= o.x;
    y -= o.y;
    z -= o.z;
    return *this;
  }
  Vec3& operator*=(double s)
  {
    x *= s;
    y *= s;
    z *= s;
    return *this;
  }
  constexpr bool operator==(const Vec3& o) const { return x == o.x && y == o.y && z == o.z; }
  constexpr bool operator!=(const Vec3& o) const { return !(*this == o); }
};

constexpr Vec3 operator*(double s, const Vec3& v)
{
  return v * s;
}
constexpr double dot(const Vec3& a, const Vec3& b)
{
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
constexpr Vec3 cross(const Vec3& a, const Vec3& b)
{
  return { a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x };
}
constexpr double squared_norm(const Vec3& a)
{
  return dot(a, a);
}
inline double norm(const Vec3& a)
{
  return std::sqrt(dot(a, a));
}
inline double distance(const Vec3& a, const Vec3& b)
{
  return norm(a - b);
}
constexpr double squared_distance(const Vec3& a, const Vec3& b)
{
  return squared_norm(a - b);
}
//! v / |v|, or the zero vector when |v| == 0.
inline Vec3 normalized(const Vec3& v)
{
  const double n = norm(v);
  return n > 0 ? v / n : Vec3{};
}
inline bool is_finite(const Vec3& v)
{
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

} // namespace kcvt

#endif
