"""The stages as ParaView proxies: LFS Estimate -> Jet Fitting Curvature -> Curvature
Dominant Segmentation -> Restricted CVT (per segment) -> Remesh Quality, on a generated
thin slab read through the plugin's OFF reader."""
import os
import sys
import tempfile

from paraview.simple import LoadPlugin, servermanager

LoadPlugin(sys.argv[1], ns=globals())

# A closed 1 x 1 x 0.05 slab, 0.025 grid, written as OFF.
t, n = 0.05, 40
pts, index, tris = [], {}, []


def vid(i, j, k):
    key = (i, j, k)
    if key not in index:
        index[key] = len(pts)
        pts.append((i / n, j / n, k * t))
    return index[key]


for a in range(3):
    b, c = (a + 1) % 3, (a + 2) % 3
    N = [n, n, 1]
    for s in (0, 1):
        for i in range(N[b]):
            for j in range(N[c]):
                q = []
                for di, dj in ((0, 0), (1, 0), (1, 1), (0, 1)):
                    idx = [0, 0, 0]
                    idx[a], idx[b], idx[c] = s * N[a], i + di, j + dj
                    q.append(vid(*idx))
                if s:
                    tris += [(q[0], q[1], q[2]), (q[0], q[2], q[3])]
                else:
                    tris += [(q[0], q[2], q[1]), (q[0], q[3], q[2])]
path = os.path.join(tempfile.mkdtemp(), "slab.off")
with open(path, "w") as f:
    f.write(f"OFF\n{len(pts)} {len(tris)} 0\n")
    f.writelines(f"{x} {y} {z}\n" for x, y, z in pts)
    f.writelines(f"3 {p} {q} {r}\n" for p, q, r in tris)

slab = OFFReader(FileName=path)  # noqa: F821 (defined by LoadPlugin)
lfs = LFSEstimate(Input=slab, AddSurfaceSamples=1)  # noqa: F821
curv = JetFittingCurvature(Input=lfs)  # noqa: F821
seg = CurvatureDominantSegmentation(Input=curv, NumberOfSamples=300)  # noqa: F821
cvt = RestrictedCVT(Input=seg, NumberOfSamples=300, DensityMode="Sqrt Curvature", PerSegment=1)  # noqa: F821
quality = RemeshQuality(Input=cvt, Reference=slab)  # noqa: F821

segmented = servermanager.Fetch(seg)
fd = segmented.GetFieldData()
# Most points lie on the two sheets, where lfs is t/2 (the grid is as coarse as t/2, so the
# surface samples are needed for that).
median = fd.GetArray("LFSMedian").GetValue(0)
assert abs(median - t / 2) < 0.15 * t / 2, median
assert fd.GetArray("NumberOfSegments").GetValue(0) >= 2
assert segmented.GetPointData().GetArray("KappaMax") is not None

pieces = servermanager.Fetch(cvt)
assert pieces.GetCellData().GetArray("SegmentId") is not None
seeds = pieces.GetFieldData().GetArray("NumberOfSeeds").GetValue(0)
assert seeds >= 300 and pieces.GetNumberOfPoints() == seeds, (seeds, pieces.GetNumberOfPoints())

q = servermanager.Fetch(quality).GetFieldData()
# The pieces are not stitched yet: one component per segment, each manifold.
assert q.GetArray("errors").GetValue(0) == 0, q.GetArray("errors").GetValue(0)
assert q.GetArray("Components").GetValue(0) == fd.GetArray("NumberOfSegments").GetValue(0)
assert q.GetArray("H_mean").GetValue(0) < 0.01
print("1 passed, 0 failed")
