"""The stages as ParaView proxies: LFS Estimate -> Jet Fitting Curvature -> Curvature
Dominant Segmentation -> Restricted CVT (per segment) -> Segment Stitcher -> Remesh
Quality, and the same in one KappaCVT Remesh, on a generated thin slab read through the
plugin's OFF reader."""
import os
import sys
import tempfile

from paraview.simple import LoadPlugin, servermanager

LoadPlugin(sys.argv[1], ns=globals())

# A closed 1 x 1 x 0.05 slab on a 0.025 grid (Testing/Data/make_slab.py, passed as argv[2]).
sys.path.insert(0, sys.argv[2])
from make_slab import write_slab  # noqa: E402

t = 0.05
path = os.path.join(tempfile.mkdtemp(), "slab.off")
write_slab(path, t, 0.025)

slab = OFFReader(FileName=path)  # noqa: F821 (defined by LoadPlugin)
lfs = LFSEstimate(Input=slab, AddSurfaceSamples=1)  # noqa: F821
curv = JetFittingCurvature(Input=lfs)  # noqa: F821
seg = CurvatureDominantSegmentation(Input=curv, NumberOfSamples=300)  # noqa: F821
cvt = RestrictedCVT(Input=seg, NumberOfSamples=300, DensityMode="Sqrt Curvature", PerSegment=1)  # noqa: F821
stitched = SegmentStitcher(Input=cvt, Surface=seg)  # noqa: F821
quality = RemeshQuality(Input=stitched, Reference=slab)  # noqa: F821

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
# Stitched: one closed manifold of genus 0, like the slab.
for name, want in (("errors", 0), ("Homeomorphic", 1), ("Components", 1), ("EulerCharacteristic", 2),
                   ("BoundaryEdges", 0)):
    assert q.GetArray(name).GetValue(0) == want, (name, q.GetArray(name).GetValue(0))
assert q.GetArray("H_mean").GetValue(0) < 0.01

# The same in one filter, and the uniform baseline that breaks the slab's topology.
k = KappaCVTRemesh(Input=slab, NumberOfSamples=300)  # noqa: F821
kfd = servermanager.Fetch(k).GetFieldData()
assert kfd.GetArray("Homeomorphic").GetValue(0) == 1 and kfd.GetArray("errors").GetValue(0) == 0
for stage in ("LFSSeconds", "CurvatureSeconds", "SegmentationSeconds", "CVTSeconds", "DualSeconds"):
    assert kfd.GetArray(stage).GetValue(0) > 0, stage
u = KappaCVTRemesh(Input=slab, NumberOfSamples=300, Method="Uniform CVT")  # noqa: F821
assert servermanager.Fetch(u).GetFieldData().GetArray("Homeomorphic").GetValue(0) == 0
print("1 passed, 0 failed")
