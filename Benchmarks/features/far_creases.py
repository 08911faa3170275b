#!/usr/bin/env python3
"""Which sharp creases of a reference mesh a remesh leaves far, and why (issue 12, DESIGN §23.9).

  pvpython Benchmarks/features/far_creases.py REF.off OUT.vtp [-n N] [--angle 40] [--top 25]

Needs numpy and VTK's Python modules (pvpython, or /usr/bin/python3 with Debian's VTK).

1. The reference's sharp edges (two faces whose unit normals are more than --angle apart,
   as kcvt's detect_features, DESIGN §21.1), chained between corners (feature valence other
   than 2, or a turn above the angle) into polylines.
2. Every sharp edge is sampled (about 8 samples per spacing h0 = sqrt((2/sqrt 3) A / N), the
   uniform CVT's spacing, N the output's vertex count unless -n) and its mean distance to the
   remesh is measured (vtkStaticCellLocator); the sum of length x distance over the total
   length, over the diagonal, is the FeatureDistance_mean of kcvt eval to within the sampling.
3. An output vertex is a *line vertex* when it lies on a sharp edge (within 1e-6 of the
   diagonal, the .vtp stores float32): the remesh put a seed on that crease.
4. Per polyline: its length in spacings, the nearest other polyline (in spacings, the
   closest approach from its edges' midpoints: what thin_feature_lines compares with 0.3 h),
   how many output vertices lie on it, which fraction of its length output edges between
   two of them follow ("follow", 1 when the remesh's edges run along the whole line), and its share of FeatureDistance_mean. Its state:
     dropped   no output vertex on it (too short, thinned away, or a corner chain only);
     partial   vertices on part of it (a cut end, or a close line took the rest);
     kept      vertices along it: a far edge there is a chord (the remesh cuts across).
   Then the farthest edges, each with its distance, the nearest output vertex and whether
   that vertex is a line vertex.
"""
import argparse
import math
import os
import sys

import numpy as np
from vtkmodules.vtkCommonCore import mutable, vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray, vtkPolyData, vtkStaticCellLocator

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), "table1"))
from render_panels import read_off, read_vtp  # noqa: E402


def read_mesh(path):
    pts, tris = read_vtp(path) if path.endswith(".vtp") else read_off(path)
    return np.array(pts, dtype=float).reshape(-1, 3), np.array(tris, dtype=np.int64).reshape(-1, 3)


def polydata(pts, cells):
    p = vtkPoints()
    for x in pts:
        p.InsertNextPoint(*x)
    ca = vtkCellArray()
    for c in cells:
        ca.InsertNextCell(len(c))
        for i in c:
            ca.InsertCellPoint(int(i))
    pd = vtkPolyData()
    pd.SetPoints(p)
    if len(cells) and len(cells[0]) == 2:
        pd.SetLines(ca)
    else:
        pd.SetPolys(ca)
    return pd


def locator(pd):
    loc = vtkStaticCellLocator()
    loc.SetDataSet(pd)
    loc.BuildLocator()
    return loc


def closest(loc, x):
    c = [0.0, 0.0, 0.0]
    cid, sub, d2 = mutable(0), mutable(0), mutable(0.0)
    loc.FindClosestPoint(list(x), c, cid, sub, d2)
    return math.sqrt(float(d2)), int(cid)


def sharp_edges(pts, tris, angle):
    n = np.cross(pts[tris[:, 1]] - pts[tris[:, 0]], pts[tris[:, 2]] - pts[tris[:, 0]])
    ln = np.linalg.norm(n, axis=1)
    n = n / np.where(ln > 0, ln, 1)[:, None]
    faces = {}
    for f, t in enumerate(tris):
        for k in range(3):
            a, b = int(t[k]), int(t[(k + 1) % 3])
            faces.setdefault((min(a, b), max(a, b)), []).append((f, a < b))
    out = []
    for e, fs in faces.items():
        if len(fs) != 2:
            continue
        (f0, d0), (f1, d1) = fs
        n1 = n[f1] if d0 != d1 else -n[f1]
        if ln[f0] == 0 or ln[f1] == 0:
            continue
        a = math.degrees(math.atan2(np.linalg.norm(np.cross(n[f0], n1)), np.dot(n[f0], n1)))
        if a > angle:
            out.append(e)
    return sorted(out)


def polylines(pts, edges, angle):
    adj = {}
    for i, (a, b) in enumerate(edges):
        adj.setdefault(a, []).append((b, i))
        adj.setdefault(b, []).append((a, i))

    def turn(v):
        (u, _), (w, _) = adj[v]
        d0, d1 = pts[v] - pts[u], pts[w] - pts[v]
        return math.degrees(math.atan2(np.linalg.norm(np.cross(d0, d1)), np.dot(d0, d1)))

    corner = {v for v, nb in adj.items() if len(nb) != 2 or turn(v) > angle}
    seen, lines = set(), []

    def walk(v, w, e):
        line, edges_of = [v], []
        while True:
            seen.add(e)
            edges_of.append(e)
            line.append(w)
            if w in corner or w == line[0]:
                return line, edges_of
            nxt = [(x, f) for x, f in adj[w] if f not in seen]
            if not nxt:
                return line, edges_of
            w, e = nxt[0][0], nxt[0][1]
            v = line[-1]

    for c in sorted(corner):
        for w, e in sorted(adj[c]):
            if e not in seen:
                lines.append(walk(c, w, e))
    for i, (a, b) in enumerate(edges):
        if i not in seen:
            lines.append(walk(a, b, i))
    return lines, corner


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("ref")
    ap.add_argument("out")
    ap.add_argument("-n", type=int, default=0, help="N for the spacing (default: output vertices)")
    ap.add_argument("--angle", type=float, default=40)
    ap.add_argument("--top", type=int, default=25)
    args = ap.parse_args()

    P, T = read_mesh(args.ref)
    Q, U = read_mesh(args.out)
    diag = float(np.linalg.norm(P.max(0) - P.min(0)))
    area = 0.5 * float(np.linalg.norm(np.cross(P[T[:, 1]] - P[T[:, 0]], P[T[:, 2]] - P[T[:, 0]]), axis=1).sum())
    N = args.n or len(Q)
    h = math.sqrt(2 / math.sqrt(3) * area / N)
    E = sharp_edges(P, T, args.angle)
    if not E:
        print("no sharp edge at", args.angle)
        return
    lines, corners = polylines(P, E, args.angle)
    E = np.array(E)
    L = np.linalg.norm(P[E[:, 1]] - P[E[:, 0]], axis=1)
    line_of = np.zeros(len(E), dtype=np.int64)
    for li, (_, es) in enumerate(lines):
        line_of[es] = li

    out_loc = locator(polydata(Q, U))
    edge_loc = locator(polydata(P, E))
    # Mean distance of each sharp edge to the remesh.
    dist = np.zeros(len(E))
    for i, (a, b) in enumerate(E):
        k = max(1, int(math.ceil(8 * L[i] / h)))
        s = [closest(out_loc, P[a] + (j + 0.5) / k * (P[b] - P[a]))[0] for j in range(k)]
        dist[i] = sum(s) / k
    total = float(L.sum())
    fd_mean = float((L * dist).sum()) / total / diag
    # Output vertices on a sharp edge, and on which line.
    on_line = np.full(len(Q), -1, dtype=np.int64)
    for v in range(len(Q)):
        d, c = closest(edge_loc, Q[v])
        if d <= 1e-6 * diag:
            on_line[v] = line_of[c]
    verts_on = np.bincount(on_line[on_line >= 0], minlength=len(lines))
    # Output edges between two vertices of one line: the length of the line they follow.
    out_edges = set()
    for t in U:
        for k in range(3):
            a, b = int(t[k]), int(t[(k + 1) % 3])
            out_edges.add((min(a, b), max(a, b)))
    followed = np.zeros(len(lines))
    for a, b in out_edges:
        if on_line[a] >= 0 and on_line[a] == on_line[b]:
            followed[on_line[a]] += float(np.linalg.norm(Q[a] - Q[b]))
    # Nearest output vertex per edge midpoint.
    mids = 0.5 * (P[E[:, 0]] + P[E[:, 1]])
    near_v = np.array([int(np.argmin(np.linalg.norm(Q - m, axis=1))) for m in mids])
    # Closest approach of another line (from the edge midpoints), in spacings.
    other = np.full(len(lines), np.inf)
    for li, (_, es) in enumerate(lines):
        mask = line_of != li
        if not mask.any():
            continue
        A, B = P[E[mask, 0]], P[E[mask, 1]]
        D = B - A
        l2 = np.maximum((D * D).sum(1), 1e-300)
        for e in es:
            t = np.clip(((mids[e] - A) * D).sum(1) / l2, 0, 1)
            other[li] = min(other[li], float(np.linalg.norm(A + t[:, None] * D - mids[e], axis=1).min()))
    print(f"{args.ref}: {len(E)} sharp edges in {len(lines)} lines, {len(corners)} corners; "
          f"h0 = {h:.4g} ({h / diag:.4f} diag); FeatureDistance_mean ~ {fd_mean * 1e3:.3f}e-3; "
          f"{int((on_line >= 0).sum())} of {len(Q)} output vertices on a sharp edge")
    rows = []
    for li, (vs, es) in enumerate(lines):
        length = float(L[es].sum())
        share = float((L[es] * dist[es]).sum()) / total / diag
        n_far = len(es)
        state = "dropped" if verts_on[li] == 0 else (
            "kept" if verts_on[li] + 1 >= length / h * 0.7 else "partial")
        rows.append((share, li, length / h, other[li] / h, int(verts_on[li]), min(followed[li] / length, 9.99), state,
                     float((L[es] * dist[es]).sum() / max(length, 1e-300)) / diag))
    rows.sort(reverse=True)
    by_state = {}
    for r in rows:
        by_state[r[6]] = by_state.get(r[6], 0) + r[0]
    print("share of FeatureDistance_mean by state (x1e3):",
          ", ".join(f"{k} {v * 1e3:.3f}" for k, v in sorted(by_state.items())))
    short = sum(r[0] for r in rows if r[2] < 2)
    close = sum(r[0] for r in rows if r[2] >= 2 and r[3] < 0.5)
    print(f"  of it lines shorter than 2 h: {short * 1e3:.3f}; lines >= 2 h with another line "
          f"within 0.5 h: {close * 1e3:.3f}")
    print(f"\n{'line':>5} {'share':>7} {'len/h':>6} {'other/h':>7} {'verts':>5} {'follow':>6} "
          f"{'state':>8} {'mean d/diag':>11}")
    for share, li, lh, oh, nv, ne, st, md in rows[:args.top]:
        print(f"{li:5d} {share * 1e3:7.3f} {lh:6.2f} {oh:7.2f} {nv:5d} {ne:6.2f} {st:>8} {md * 1e3:11.3f}")
    order = np.argsort(-dist)
    print(f"\n{'edge':>6} {'line':>5} {'d/diag':>8} {'len/h':>6} {'nearest v':>9} {'v dist/h':>8} {'v on line':>9}")
    for i in order[:args.top]:
        v = near_v[i]
        print(f"{i:6d} {line_of[i]:5d} {dist[i] / diag * 1e3:8.3f} {L[i] / h:6.2f} {v:9d} "
              f"{np.linalg.norm(Q[v] - mids[i]) / h:8.2f} {('line %d' % on_line[v]) if on_line[v] >= 0 else 'no':>9}")


if __name__ == "__main__":
    sys.exit(main())
