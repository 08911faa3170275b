"""Writes a closed thin slab lx x ly x t as an OFF file: a regular grid of spacing h on
each side (the paper's motivating shape: two flat sheets a thickness t apart).

    python3 make_slab.py OUT.off [t] [h]      (defaults: t = 0.05, h = 0.025)

Also importable: write_slab(path, t, h).
"""
import sys


def write_slab(path, t=0.05, h=0.025, lx=1.0, ly=1.0):
    L = (lx, ly, t)
    n = [max(1, round(L[a] / h)) for a in range(3)]
    points, index, tris = [], {}, []

    def vid(i, j, k):
        key = (i, j, k)
        if key not in index:
            index[key] = len(points)
            points.append((lx * i / n[0], ly * j / n[1], t * k / n[2]))
        return index[key]

    for a in range(3):
        b, c = (a + 1) % 3, (a + 2) % 3
        for s in (0, 1):
            for i in range(n[b]):
                for j in range(n[c]):
                    q = []
                    for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        idx = [0, 0, 0]
                        idx[a], idx[b], idx[c] = s * n[a], i + di, j + dj
                        q.append(vid(*idx))
                    if s:
                        tris += [(q[0], q[1], q[2]), (q[0], q[2], q[3])]
                    else:
                        tris += [(q[0], q[2], q[1]), (q[0], q[3], q[2])]
    with open(path, "w") as f:
        f.write(f"OFF\n{len(points)} {len(tris)} 0\n")
        f.writelines(f"{x!r} {y!r} {z!r}\n" for x, y, z in points)
        f.writelines(f"3 {p} {q} {r}\n" for p, q, r in tris)
    return len(points), len(tris)


if __name__ == "__main__":
    args = sys.argv[1:]
    if not args:
        sys.exit(__doc__)
    write_slab(args[0], *(float(a) for a in args[1:3]))
