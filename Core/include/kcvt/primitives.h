#ifndef KCVT_PRIMITIVES_H
#define KCVT_PRIMITIVES_H
//! \file primitives.h
//! \brief Generated test shapes with known geometry (analytic curvature, lfs, topology).

#include "kcvt/mesh.h"

namespace kcvt
{

//! Icosahedron subdivided \p levels times, projected on the sphere (closed, genus 0,
//! 20*4^levels faces).
TriangleMesh make_icosphere(int levels, double radius = 1.0, Vec3 center = {});

//! Torus around the z axis: major radius R, minor radius r, nu x nv quads split in two
//! (closed, genus 1, 2*nu*nv faces).
TriangleMesh make_torus(double R, double r, int nu, int nv);

//! Closed box [0,lx]x[0,ly]x[0,lz] with a regular grid of edge about \p h on each side
//! (each side has at least one quad per direction). A thin slab is make_box(1,1,t,h).
TriangleMesh make_box(double lx, double ly, double lz, double h);

//! Open cylinder of radius r around z, z in [0,height], nu x nh quads split in two
//! (two boundary loops).
TriangleMesh make_open_cylinder(double r, double height, int nu, int nh);

//! Open square [0,size]^2 in the z=0 plane, n x n quads split in two (one boundary loop).
TriangleMesh make_grid(int n, double size = 1.0);

} // namespace kcvt

#endif
