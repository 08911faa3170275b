#ifndef KCVT_PRIMITIVES_H
#define KCVT_PRIMITIVES_H
//! \file primitives.h
//! \brief Generated test shapes with known geometry (analytic curvature, lfs, topology).

#include "kcvt/mesh.h"

namespace kcvt
{

//! Icosahedron subdivided \p levels times, projected on the sphere (closed, genus 0,
//! 20*4^levels faces). \pre 0 <= levels <= 9, radius > 0 (InvalidInput otherwise).
TriangleMesh make_icosphere(int levels, double radius = 1.0, Vec3 center = {});

//! Torus around the z axis: major radius R, minor radius r, nu x nv quads split in two
//! (closed, genus 1, 2*nu*nv faces). \pre R > r > 0, nu >= 3, nv >= 3.
TriangleMesh make_torus(double R, double r, int nu, int nv);

//! Closed box [0,lx]x[0,ly]x[0,lz] with a regular grid of edge about \p h on each side
//! (round(l / h) quads along a side of length l, at least one). A thin slab is
//! make_box(1,1,t,h). \pre sizes and h > 0.
TriangleMesh make_box(double lx, double ly, double lz, double h);

//! Open cylinder of radius r around z, z in [0,height], nu x nh quads split in two
//! (two boundary loops). \pre r, height > 0, nu >= 3, nh >= 1.
TriangleMesh make_open_cylinder(double r, double height, int nu, int nh);

//! Open square [0,size]^2 in the z=0 plane, n x n quads split in two (one boundary loop).
//! \pre n >= 1, size > 0. Every generator throws InvalidInput when its \pre fails.
TriangleMesh make_grid(int n, double size = 1.0);

} // namespace kcvt

#endif
