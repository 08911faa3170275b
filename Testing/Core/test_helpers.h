// Helpers shared by Core's tests: the real meshes of ../shared/data/meshes (tests skip when
// the folder is absent) and simple mesh transforms.
#ifndef KCVT_TEST_HELPERS_H
#define KCVT_TEST_HELPERS_H

#include "kcvt/mesh.h"
#include "kcvt/mesh_io.h"

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace kcvt_test
{

//! Path of a shared mesh (KCVT_SHARED_MESHES comes from Testing/Core/CMakeLists.txt).
inline std::string shared_mesh_path(const std::string& name)
{
  return std::string(KCVT_SHARED_MESHES) + "/" + name;
}

inline bool file_exists(const std::string& path)
{
  return static_cast<bool>(std::ifstream(path));
}

//! The mesh with every point multiplied by s (exact in floating point for s = 2).
inline kcvt::TriangleMesh scaled(kcvt::TriangleMesh m, double s)
{
  for (kcvt::Vec3& p : m.points)
  {
    p *= s;
  }
  return m;
}

//! Labels a box's faces by the axis of their normal and its sign: 0..5 (-x, +x, -y, ...).
inline std::vector<int> label_by_normal(const kcvt::TriangleMesh& m)
{
  std::vector<int> label(m.n_faces());
  for (std::size_t f = 0; f < m.n_faces(); ++f)
  {
    const kcvt::Vec3 n = kcvt::face_normal(m, f);
    int axis = 0;
    for (int a = 1; a < 3; ++a)
    {
      axis = std::fabs(n[a]) > std::fabs(n[axis]) ? a : axis;
    }
    label[f] = 2 * axis + (n[axis] > 0 ? 1 : 0);
  }
  return label;
}

} // namespace kcvt_test

//! Reads the shared mesh \p name into \p var, or skips the test when it is not there.
#define KCVT_READ_SHARED_MESH_OR_SKIP(var, name)                                                   \
  const std::string var##_path = kcvt_test::shared_mesh_path(name);                                \
  if (!kcvt_test::file_exists(var##_path))                                                         \
  {                                                                                                \
    GTEST_SKIP() << var##_path << " not found";                                                    \
  }                                                                                                \
  const kcvt::TriangleMesh var = kcvt::read_off(var##_path)

#endif
