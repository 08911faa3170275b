"""Writes a torus (R = 1, r = 0.4, 40 x 16 quads split in two) as the files a user brings,
to test welding (DESIGN §18): PREFIX.off (indexed, the reference), PREFIX.stl (ASCII STL: a
triangle soup by definition), PREFIX.ply (every triangle with its own three vertices) and
PREFIX.obj (shared positions, but every face corner with its own texture coordinate and
normal, so that an OBJ reader splits every corner: the extreme case of texture seams).

    python3 make_soup.py PREFIX

Prints the vertex and triangle counts of the torus.
"""
import math
import sys


def torus(R=1.0, r=0.4, nu=40, nv=16):
    points, tris = [], []
    for i in range(nu):
        for j in range(nv):
            u, v = 2 * math.pi * i / nu, 2 * math.pi * j / nv
            points.append(((R + r * math.cos(v)) * math.cos(u), (R + r * math.cos(v)) * math.sin(u),
                           r * math.sin(v)))
    for i in range(nu):
        for j in range(nv):
            a, b = i * nv + j, ((i + 1) % nu) * nv + j
            c, d = ((i + 1) % nu) * nv + (j + 1) % nv, i * nv + (j + 1) % nv
            tris += [(a, b, c), (a, c, d)]
    return points, tris


def fmt(p):
    return " ".join(repr(x) for x in p)


def main(prefix):
    points, tris = torus()
    with open(prefix + ".off", "w") as f:
        f.write("OFF\n%d %d 0\n" % (len(points), len(tris)))
        f.writelines(fmt(p) + "\n" for p in points)
        f.writelines("3 %d %d %d\n" % t for t in tris)
    with open(prefix + ".stl", "w") as f:
        f.write("solid torus\n")
        for t in tris:
            f.write("facet normal 0 0 0\nouter loop\n")
            f.writelines("vertex %s\n" % fmt(points[v]) for v in t)
            f.write("endloop\nendfacet\n")
        f.write("endsolid torus\n")
    with open(prefix + ".ply", "w") as f:
        f.write("ply\nformat ascii 1.0\nelement vertex %d\nproperty double x\nproperty double y\n"
                "property double z\nelement face %d\nproperty list uchar int vertex_indices\n"
                "end_header\n" % (3 * len(tris), len(tris)))
        f.writelines(fmt(points[v]) + "\n" for t in tris for v in t)
        f.writelines("3 %d %d %d\n" % (3 * k, 3 * k + 1, 3 * k + 2) for k in range(len(tris)))
    with open(prefix + ".obj", "w") as f:
        f.writelines("v %s\n" % fmt(p) for p in points)
        for k, t in enumerate(tris):
            for c, v in enumerate(t):
                f.write("vt %r %r\n" % ((k + 0.25 * c) / len(tris), c / 3.0))
                f.write("vn %s\n" % fmt(points[v]))
        for k, t in enumerate(tris):
            f.write("f " + " ".join("%d/%d/%d" % (v + 1, 3 * k + c + 1, 3 * k + c + 1)
                                    for c, v in enumerate(t)) + "\n")
    print(len(points), len(tris))


if __name__ == "__main__":
    main(sys.argv[1])
