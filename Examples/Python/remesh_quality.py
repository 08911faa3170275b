"""pvpython example: load the KappaCVT plugin and print Table 1 metrics of a remesh.

    pvpython Examples/Python/remesh_quality.py build/lib/paraview-5.11/plugins/KappaCVT/KappaCVT.so

Here the "remesh" is a coarse sphere and the reference a fine one.
"""
import sys

from paraview.simple import LoadPlugin, Sphere, servermanager

LoadPlugin(sys.argv[1], ns=globals())
reference = Sphere(ThetaResolution=96, PhiResolution=96)
remesh = Sphere(ThetaResolution=24, PhiResolution=24)
quality = RemeshQuality(Input=remesh, Reference=reference)  # noqa: F821
fd = servermanager.Fetch(quality).GetFieldData()
for name in ("errors", "Homeomorphic", "H_mean", "H_RMS", "Q_min", "Q_ave", "theta_min", "theta_min_ave"):
    print(f"{name:14s} {fd.GetArray(name).GetValue(0):.6g}")
assert fd.GetArray("Homeomorphic").GetValue(0) == 1
