// Helpers shared by Core's tests: the real meshes of ../shared/data/meshes (tests skip when
// the folder is absent) and simple mesh transforms.
#ifndef KCVT_TEST_HELPERS_H
#define KCVT_TEST_HELPERS_H

#include "kcvt/mesh.h"
#include "kcvt/mesh_io.h"
#include "kcvt/names.h"
#include "kcvt/report.h"

#include <gtest/gtest.h>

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

//! remesh()'s attempt counters agree with what it did (names.h): a budget other than N or
//! the creases dropped took a re-run, the re-runs took AimSeconds, and the stage times,
//! summed over all attempts, fit inside PipelineSeconds (the stages run one after another).
inline void expect_consistent_attempts(const kcvt::Report& r, std::size_t n)
{
  namespace names = kcvt::names;
  const double attempts = r.value(names::AimAttempts, -1);
  const double rerun = r.value(names::AimSeconds, -1);
  const double pipeline = r.value(names::PipelineSeconds, -1);
  // The budget loop runs at most three more times, once with and once without the creases.
  EXPECT_GE(attempts, 1.0);
  EXPECT_LE(attempts, 8.0);
  EXPECT_EQ(attempts == 1.0, rerun == 0.0) << attempts << " attempts, " << rerun << " s";
  if (r.value(names::SeedBudget, static_cast<double>(n)) != static_cast<double>(n) ||
    r.value(names::FeaturesDropped, 0) > 0)
  {
    EXPECT_GE(attempts, 2.0);
  }
  double stages = 0;
  for (const char* stage : { names::RepairSeconds,
         names::RefineSeconds,
         names::LFSSeconds,
         names::CurvatureSeconds,
         names::SegmentationSeconds,
         names::CVTSeconds,
         names::StitchSeconds,
         names::DualSeconds,
         names::FitSeconds })
  {
    stages += r.value(stage, 0.0);
  }
  EXPECT_LE(stages, pipeline);
  EXPECT_LE(rerun, pipeline);
  EXPECT_LE(r.value(names::DualRefinementSeconds, 0.0), r.value(names::DualSeconds, 0.0));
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
