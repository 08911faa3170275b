"""Loads the built KappaCVT plugin by its path and runs Remesh Quality on two spheres."""
import math
import sys

from paraview.simple import LoadPlugin, Sphere, servermanager

plugin = sys.argv[1]
LoadPlugin(plugin, ns=globals())

coarse = Sphere(Radius=1.0, ThetaResolution=16, PhiResolution=16)
fine = Sphere(Radius=1.0, ThetaResolution=64, PhiResolution=64)
quality = RemeshQuality(Input=coarse, Reference=fine)  # noqa: F821 (defined by LoadPlugin)
quality.SamplesPerFace = 10
quality.UpdatePipeline()
out = servermanager.Fetch(quality)
fd = out.GetFieldData()


def value(name):
    return fd.GetArray(name).GetValue(0)


assert value("errors") == 0, value("errors")
assert value("Homeomorphic") == 1
assert value("EulerCharacteristic") == 2
assert value("Faces") == out.GetNumberOfPolys()
# Both spheres are inscribed in the unit sphere: a point of S is at most 1 - sqrt(1 - R^2)
# from W, R the largest circumradius of W's triangles.
def circumradius(pd, c):
    ids = pd.GetCell(c).GetPointIds()
    p = [pd.GetPoint(ids.GetId(k)) for k in range(3)]
    e = [math.dist(p[k], p[(k + 1) % 3]) for k in range(3)]
    s = sum(e) / 2
    area = math.sqrt(max(0.0, s * (s - e[0]) * (s - e[1]) * (s - e[2])))
    return e[0] * e[1] * e[2] / (4 * area)


coarse_pd = servermanager.Fetch(coarse)
R = max(circumradius(coarse_pd, c) for c in range(coarse_pd.GetNumberOfCells()))
bound = (1 - math.sqrt(1 - R * R)) / value("ReferenceDiagonal")
assert 0 < value("H_mean") <= value("H_RMS") <= value("H_max") <= bound, (value("H_max"), bound)
assert value("H_max") > 0.25 * bound
assert 0 < value("Q_min") <= value("Q_ave") <= 1
for name in ("Quality", "MinAngle", "NonManifold"):
    assert out.GetCellData().GetArray(name) is not None, name

# The OFF reader is registered too and reads a generated file.
import os, tempfile
path = os.path.join(tempfile.mkdtemp(), "tet.off")
with open(path, "w") as f:
    f.write("OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n")
reader = OFFReader(FileName=path)  # noqa: F821
reader.UpdatePipeline()
assert reader.GetDataInformation().GetNumberOfPoints() == 4
assert reader.GetDataInformation().GetNumberOfCells() == 4
print("1 passed, 0 failed")
