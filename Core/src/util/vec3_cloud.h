// Private to Core: nanoflann's dataset adaptor over a vector of Vec3, and its kd-tree.
#ifndef KCVT_SRC_UTIL_VEC3_CLOUD_H
#define KCVT_SRC_UTIL_VEC3_CLOUD_H

#include "kcvt/vec3.h"

#include <nanoflann.hpp>

#include <cstdint>
#include <vector>

namespace kcvt::detail
{

struct Vec3Cloud
{
  const std::vector<Vec3>* pts = nullptr;
  std::size_t kdtree_get_point_count() const { return pts->size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const
  {
    return (*pts)[i][static_cast<int>(d)];
  }
  template <class B>
  bool kdtree_get_bbox(B&) const
  {
    return false; // nanoflann computes it
  }
};

using Vec3Tree =
  nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, Vec3Cloud>,
    Vec3Cloud,
    3,
    std::uint32_t>;

} // namespace kcvt::detail

#endif
