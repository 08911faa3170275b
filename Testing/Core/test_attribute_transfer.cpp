// Attribute transfer (attribute_transfer.h, DESIGN §18): an analytic field on a sphere
// carried onto another sampling of it, cell values from the closest face, exactness on the
// source's own vertices, determinism.
#include "kcvt/attribute_transfer.h"
#include "kcvt/errors.h"
#include "kcvt/primitives.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace kcvt;

namespace
{
//! The mesh rotated by \p a radians about the axis (1, 2, 3) (Rodrigues).
TriangleMesh rotated(TriangleMesh m, double a)
{
  const double l = std::sqrt(14.0);
  const Vec3 k{ 1 / l, 2 / l, 3 / l };
  for (Vec3& p : m.points)
  {
    const Vec3 kxp{ k.y * p.z - k.z * p.y, k.z * p.x - k.x * p.z, k.x * p.y - k.y * p.x };
    const double kp = k.x * p.x + k.y * p.y + k.z * p.z;
    p = p * std::cos(a) + kxp * std::sin(a) + k * (kp * (1 - std::cos(a)));
  }
  return m;
}

std::vector<double> elevation(const TriangleMesh& m)
{
  std::vector<double> z;
  for (const Vec3& p : m.points)
  {
    z.push_back(p.z);
  }
  return z;
}

//! Max |value - z| over the target points, relative to the range of z on the sphere (2).
double max_relative_error(const TriangleMesh& target, const std::vector<double>& v)
{
  double e = 0;
  for (std::size_t i = 0; i < target.n_vertices(); ++i)
  {
    e = std::max(e, std::fabs(v[i] - target.points[i].z));
  }
  return e / 2.0;
}
} // namespace

TEST(AttributeTransfer, ElevationOnASphereIsInterpolatedWithinTheChordError)
{
  const TriangleMesh source = make_icosphere(4); // edge ~0.08
  const TriangleMesh target = rotated(make_icosphere(3), 0.3);
  const AttributeTransfer t = transfer_attributes(source, target);
  ASSERT_EQ(t.point_face.size(), target.n_vertices());
  const double interpolated =
    max_relative_error(target, interpolate_point_values(t, source, elevation(source)));
  const double nearest =
    max_relative_error(target, interpolate_point_values(t, source, elevation(source), 1, true));
  // Linear in space, so exact at the closest point; what is left is the distance from
  // the sphere to the chords (~h^2/8 = 0.0008).
  EXPECT_LT(interpolated, 0.001);
  EXPECT_LT(interpolated, 0.02); // the target
  // The nearest corner is up to half an edge away: much worse.
  EXPECT_GT(nearest, 5 * interpolated);
}

TEST(AttributeTransfer, WeightsAreConvexAndExactOnTheSourceVertices)
{
  const TriangleMesh source = make_torus(1.0, 0.3, 24, 12);
  const AttributeTransfer t = transfer_attributes(source, source);
  for (std::size_t i = 0; i < source.n_vertices(); ++i)
  {
    const auto& w = t.point_weights[i];
    EXPECT_NEAR(w[0] + w[1] + w[2], 1.0, 1e-12);
    EXPECT_GE(std::min({ w[0], w[1], w[2] }), 0.0);
    // A source vertex lies on a corner of its closest face, with weight 1.
    EXPECT_EQ(source.triangles[t.point_face[i]][t.nearest_corner(i)], i);
    EXPECT_NEAR(w[t.nearest_corner(i)], 1.0, 1e-9);
  }
  // Three components, each point's own values back.
  std::vector<double> v;
  for (const Vec3& p : source.points)
  {
    v.insert(v.end(), { p.x, p.y, p.z });
  }
  const std::vector<double> back = interpolate_point_values(t, source, v, 3);
  for (std::size_t i = 0; i < v.size(); ++i)
  {
    EXPECT_NEAR(back[i], v[i], 1e-9);
  }
  for (std::size_t f = 0; f < source.n_faces(); ++f)
  {
    EXPECT_EQ(t.face_face[f], f); // a face's centroid is on that face only
  }
}

TEST(AttributeTransfer, PointsInsideAFaceGetTheirBarycentricCoordinates)
{
  // One target point per source face at 0.2 a + 0.3 b + 0.5 c: on that face only.
  const TriangleMesh source = make_torus(1.0, 0.3, 24, 12);
  TriangleMesh target;
  for (std::size_t f = 0; f < source.n_faces(); ++f)
  {
    target.points.push_back(
      source.corner(f, 0) * 0.2 + source.corner(f, 1) * 0.3 + source.corner(f, 2) * 0.5);
  }
  const AttributeTransfer t = transfer_attributes(source, target);
  for (std::size_t f = 0; f < source.n_faces(); ++f)
  {
    ASSERT_EQ(t.point_face[f], f);
    EXPECT_NEAR(t.point_weights[f][0], 0.2, 1e-9);
    EXPECT_NEAR(t.point_weights[f][1], 0.3, 1e-9);
    EXPECT_NEAR(t.point_weights[f][2], 0.5, 1e-9);
    EXPECT_EQ(t.nearest_corner(f), 2);
  }
}

TEST(AttributeTransfer, FacesTakeTheClosestSourceFace)
{
  const TriangleMesh source = make_icosphere(2);
  const TriangleMesh target = rotated(make_icosphere(1, 1.05), 0.7);
  const AttributeTransfer t = transfer_attributes(source, target);
  ASSERT_EQ(t.face_face.size(), target.n_faces());
  const auto sq_dist_to_centroid = [&](std::size_t g, const Vec3& c)
  {
    // Distance to the source face's plane region, bounded below by the distance to its
    // corners' plane: brute force over dense barycentric samples.
    double best = std::numeric_limits<double>::max();
    for (int a = 0; a <= 20; ++a)
    {
      for (int b = 0; a + b <= 20; ++b)
      {
        const Vec3 p = source.corner(g, 0) * (a / 20.0) + source.corner(g, 1) * (b / 20.0) +
          source.corner(g, 2) * ((20 - a - b) / 20.0);
        const Vec3 d = p - c;
        best = std::min(best, d.x * d.x + d.y * d.y + d.z * d.z);
      }
    }
    return best;
  };
  for (std::size_t f = 0; f < target.n_faces(); ++f)
  {
    const Vec3 c = (target.corner(f, 0) + target.corner(f, 1) + target.corner(f, 2)) / 3.0;
    const double chosen = sq_dist_to_centroid(t.face_face[f], c);
    for (std::size_t g = 0; g < source.n_faces(); ++g)
    {
      EXPECT_LE(std::sqrt(chosen), std::sqrt(sq_dist_to_centroid(g, c)) + 0.01);
    }
  }
}

TEST(AttributeTransfer, DoesNotDependOnTheThreadCount)
{
  const TriangleMesh source = make_icosphere(3);
  const TriangleMesh target = rotated(make_icosphere(4), 1.1);
  const AttributeTransfer a = transfer_attributes(source, target, 1);
  const AttributeTransfer b = transfer_attributes(source, target, 4);
  EXPECT_EQ(a.point_face, b.point_face);
  EXPECT_EQ(a.point_weights, b.point_weights);
  EXPECT_EQ(a.face_face, b.face_face);
}

TEST(AttributeTransfer, RejectsBadInput)
{
  const TriangleMesh source = make_icosphere(1);
  EXPECT_THROW(transfer_attributes(TriangleMesh{}, source), InvalidInput);
  TriangleMesh broken = source;
  broken.triangles[0][1] = 9999;
  EXPECT_THROW(transfer_attributes(source, broken), InvalidInput);
  const AttributeTransfer t = transfer_attributes(source, source);
  EXPECT_THROW(interpolate_point_values(t, source, { 1.0, 2.0 }), InvalidInput);
}
